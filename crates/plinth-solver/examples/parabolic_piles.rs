//! What one full analysis of the seed's pile case with frequency-dependent parabolic-profile
//! piles costs, for callgrind (`BENCHMARKS.md`, "Piles in their soil").
//!
//! `cargo build --release -p plinth-solver --example parabolic_piles`, then `valgrind
//! --tool=callgrind <binary>` and `valgrind --tool=callgrind <binary> 0`: the first runs 10
//! analyses (`AnalysisOptions::full`, assembly included) of `paper-piles` with the piles'
//! impedances at every load harmonic (D = 0.05) in the parabolic profile, the second everything
//! but them; the difference over 10 is one analysis.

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
    let n: usize = std::env::args()
        .nth(1)
        .map_or(10, |a| a.parse().expect("a number of analyses"));
    let mut digest = 0xcbf2_9ce4_8422_2325u64;
    for _ in 0..n {
        let a = analyze(&case, &AnalysisOptions::full()).expect("the case solves");
        for s in a.amplitudes.as_deref().unwrap_or(&[]) {
            for x in [s.mean, s.min, s.max, s.rms] {
                digest = (digest ^ x.to_bits()).wrapping_mul(0x100_0000_01b3);
            }
        }
    }
    println!("{n} analyses, digest {digest:016x}");
}
