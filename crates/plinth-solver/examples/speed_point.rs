//! What one point of the page's speed sweep costs, for callgrind (`BENCHMARKS.md`, "Machines").
//!
//! `cargo build --release -p plinth-solver --example speed_point`, then `valgrind
//! --tool=callgrind <binary>` and `valgrind --tool=callgrind <binary> 0`: the first runs the
//! speed sweep of the `two-machines` preset's first machine at 100 speeds as the page's worker
//! does (every place, DOF amplitudes off, the two machines apart at their worst relative phase),
//! the second everything but the sweep; the difference of the two counts over 100 is one speed.

use plinth_solver::analysis::AnalysisOptions;
use plinth_solver::presets;
use plinth_solver::sweep::speed_sweep;

fn main() {
    let doc: serde_json::Value =
        serde_json::from_str(presets::get("two-machines").expect("the preset")).expect("JSON");
    let rpm = doc["machines"][0]["speed_rpm"].as_f64().expect("a speed");
    let n: usize = std::env::args()
        .nth(1)
        .map_or(100, |a| a.parse().expect("a number of speeds"));
    if n == 0 {
        return;
    }
    let speeds: Vec<f64> = (0..n)
        .map(|i| rpm * (0.1 + 1.4 * i as f64 / (n - 1).max(1) as f64))
        .collect();
    let options = AnalysisOptions {
        points: true,
        ..AnalysisOptions::sweep_dofs_only()
    };
    let points = speed_sweep(&doc, 0, &speeds, &options).expect("a machine");
    // A digest of every result, so that a change to the solver shows if it moves any number.
    // FNV-1a over the bits of every statistic: equal digests, equal results bit for bit.
    let mut digest = 0xcbf2_9ce4_8422_2325u64;
    for p in &points {
        let r = p.outcome.as_ref().expect("every speed solves");
        for place in &r.places {
            for s in place.displacement.iter().chain(&place.velocity) {
                for x in [s.mean, s.min, s.max, s.rms] {
                    digest = (digest ^ x.to_bits()).wrapping_mul(0x100_0000_01b3);
                }
            }
        }
    }
    println!("{} speeds, digest {digest:016x}", points.len());
}
