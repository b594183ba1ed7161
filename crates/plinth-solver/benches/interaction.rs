//! Criterion benches of pile–soil–pile interaction: one full analysis (`AnalysisOptions::full`,
//! assembly included) of the seed's 4-pile case and of 25- and 100-pile groups, dynamic factors
//! at every load harmonic, against the same cases without interaction. Run with
//! `cargo bench -p plinth-solver --bench interaction`; figures go to BENCHMARKS.md.

use criterion::measurement::WallTime;
use criterion::{black_box, criterion_group, criterion_main, BenchmarkGroup, Criterion};
use plinth_solver::analysis::{analyze, AnalysisOptions};
use plinth_solver::case::{parse_case, Case};
use plinth_solver::presets;
use serde_json::{json, Value};
use std::time::Duration;

/// The seed's pile case with `interaction` and frequency-dependent impedances, D = 0.05; with
/// `grid`, its four piles replaced by a square grid of `grid × grid` piles: 25 at 0.45 m, 100 at
/// 0.18 m with r0 = 0.05 m (100 piles of r0 = 0.2 m do not fit the cap without overlapping).
fn case(interaction: &str, grid: Option<u32>) -> Case {
    let text = presets::get("paper-piles").expect("the pile preset is registered");
    let mut v: Value = serde_json::from_str(text).expect("the preset is JSON");
    v["piles"]["interaction"] = interaction.into();
    v["piles"]["impedance"] = "frequency_dependent".into();
    v["piles"]["soil_damping_ratio"] = json!(0.05);
    if let Some(n) = grid {
        let spacing = if n > 5 { 0.18 } else { 0.45 };
        if n > 5 {
            v["piles"]["properties"]["radius"] = json!(0.05);
        }
        v["piles"]["layout"] = json!([]);
        v["piles"]["grid"] =
            json!({"rows": n, "columns": n, "spacing_x": spacing, "spacing_y": spacing});
    }
    parse_case(&v.to_string()).expect("the case parses")
}

fn one(g: &mut BenchmarkGroup<'_, WallTime>, label: &str, interaction: &str, grid: Option<u32>) {
    let case = case(interaction, grid);
    analyze(&case, &AnalysisOptions::full()).expect("the case solves");
    g.bench_function(format!("{label}, interaction {interaction}"), |b| {
        b.iter(|| analyze(black_box(&case), &AnalysisOptions::full()).unwrap())
    });
}

fn full_analysis(c: &mut Criterion) {
    let mut g = c.benchmark_group("pile interaction, one full analysis");
    g.measurement_time(Duration::from_secs(5));
    one(&mut g, "4 piles", "none", None);
    one(&mut g, "4 piles", "dynamic", None);
    one(&mut g, "25 piles", "none", Some(5));
    one(&mut g, "25 piles", "dynamic", Some(5));
    g.sample_size(10);
    one(&mut g, "100 piles", "none", Some(10));
    one(&mut g, "100 piles", "dynamic", Some(10));
    g.finish();
}

criterion_group!(benches, full_analysis);
criterion_main!(benches);
