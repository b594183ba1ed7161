//! What one full analysis of the seed's pile case with frequency-dependent parabolic-profile
//! piles costs, for callgrind (`BENCHMARKS.md`, "Piles in their soil").
//!
//! `cargo build --release -p plinth-solver --example parabolic_piles`, then `valgrind
//! --tool=callgrind <binary>` and `valgrind --tool=callgrind <binary> 0`: the first runs one
//! analysis (`AnalysisOptions::full`, assembly included) of `paper-piles` with the piles'
//! impedances at every load harmonic (D = 0.05) in the parabolic profile, the second everything
//! but it; the difference is one analysis.

use plinth_solver::analysis::{analyze, AnalysisOptions};
use plinth_solver::case::parse_case;
use plinth_solver::presets;
use serde_json::{json, Value};

fn main() {
    let text = presets::get("paper-piles").expect("the pile preset is registered");
    let mut v: Value = serde_json::from_str(text).expect("the preset is JSON");
    v["piles"]["impedance"] = "frequency_dependent".into();
    v["piles"]["soil_damping_ratio"] = json!(0.05);
    v["piles"]["soil_profile"] = "parabolic".into();
    let case = parse_case(&v.to_string()).expect("the case parses");
    if std::env::args().nth(1).as_deref() == Some("0") {
        return;
    }
    let a = analyze(&case, &AnalysisOptions::full()).expect("the case solves");
    // A digest of every statistic, so that a change to the solver shows if it moves any number.
    let mut digest = 0xcbf2_9ce4_8422_2325u64;
    for s in a.amplitudes.as_deref().unwrap_or(&[]) {
        for x in [s.mean, s.min, s.max, s.rms] {
            digest = (digest ^ x.to_bits()).wrapping_mul(0x100_0000_01b3);
        }
    }
    println!("one analysis, digest {digest:016x}");
}
