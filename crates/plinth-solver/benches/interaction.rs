//! Criterion benches of pile–soil–pile interaction: one full analysis (`AnalysisOptions::full`,
//! assembly included) of the seed's 4-pile case and of 25- and 400-pile groups, dynamic factors
//! at every load harmonic, against the same cases without interaction. Run with
//! `cargo bench -p plinth-solver --bench interaction`; figures go to BENCHMARKS.md.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use plinth_solver::analysis::{analyze, AnalysisOptions};
use plinth_solver::case::{parse_case, Case};
use plinth_solver::presets;
use serde_json::{json, Value};
use std::time::Duration;

/// The seed's pile case with `interaction` and frequency-dependent impedances, D = 0.05; with
/// `grid`, its four piles replaced by a square grid of `grid × grid` piles: 25 at 0.45 m, 400 at
/// 0.09 m with r0 = 0.04 m (400 piles of r0 = 0.2 m do not fit the cap without overlapping).
fn case(interaction: &str, grid: Option<u32>) -> Case {
    let text = presets::get("paper-piles").expect("the pile preset is registered");
    let mut v: Value = serde_json::from_str(text).expect("the preset is JSON");
    v["piles"]["interaction"] = interaction.into();
    v["piles"]["impedance"] = "frequency_dependent".into();
    v["piles"]["soil_damping_ratio"] = json!(0.05);
    if let Some(n) = grid {
        let spacing = if n > 5 { 0.09 } else { 0.45 };
        if n > 5 {
            v["piles"]["properties"]["radius"] = json!(0.04);
        }
        v["piles"]["layout"] = json!([]);
        v["piles"]["grid"] = json!({"rows": n, "columns": n, "spacing_x": spacing, "spacing_y": spacing});
    }
    parse_case(&v.to_string()).expect("the case parses")
}

fn full_analysis(c: &mut Criterion) {
    let mut g = c.benchmark_group("pile interaction, one full analysis");
    g.measurement_time(Duration::from_secs(5));
    for (label, grid) in [("4 piles", None), ("25 piles", Some(5)), ("400 piles", Some(20))] {
        for interaction in ["none", "dynamic"] {
            let case = case(interaction, grid);
            analyze(&case, &AnalysisOptions::full()).expect("the case solves");
            if grid == Some(20) {
                g.sample_size(10);
            }
            g.bench_function(format!("{label}, interaction {interaction}"), |b| {
                b.iter(|| analyze(black_box(&case), &AnalysisOptions::full()).unwrap())
            });
        }
    }
    g.finish();
}

criterion_group!(benches, full_analysis);
criterion_main!(benches);
