//! Criterion benches of the soil models: what one point of the page's G sweep costs under each
//! model, with constant and with frequency-dependent impedances, on the seed's 1.5 m block. A
//! point is `sweep::sweep` at one G with the page's options (the DOFs' amplitudes, shortcuts on:
//! Richart–Lysmer's constants scale exactly with G, every other model is assembled again at
//! each G). Run with `cargo bench -p plinth-solver --bench soil_models`; figures go to
//! BENCHMARKS.md.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use plinth_solver::analysis::AnalysisOptions;
use plinth_solver::assemble::assemble;
use plinth_solver::block::SoilModel;
use plinth_solver::case::{case_from_value, validate};
use plinth_solver::presets;
use plinth_solver::sweep::{sweep, SweepOptions, SHEAR_MODULUS_PATH};
use serde_json::Value;
use std::time::Duration;

fn sweep_point(c: &mut Criterion) {
    let mut g = c.benchmark_group("one G sweep point, the 1.5 m block");
    g.measurement_time(Duration::from_secs(4));
    let text = presets::get("paper-block-1.5m").expect("the preset is registered");
    let options = SweepOptions {
        analysis: AnalysisOptions::sweep_dofs_only(),
        shortcuts: true,
    };
    for model in SoilModel::ALL {
        for impedance in ["constant", "frequency_dependent"] {
            let mut doc: Value = serde_json::from_str(text).expect("the preset is JSON");
            doc["soil"]["model"] = model.key().into();
            doc["soil"]["impedance"] = impedance.into();
            let Ok(valid) = case_from_value(&doc)
                .map_err(|_| ())
                .and_then(|c| validate(&c).map_err(|_| ()))
            else {
                continue; // a model without this impedance mode
            };
            let assembled = assemble(&valid).expect("the case assembles");
            // Away from the case's own G, as a sweep's points are.
            let g_pa = 2.0e7;
            let point = sweep(
                &doc,
                Some(&assembled),
                SHEAR_MODULUS_PATH,
                &[g_pa],
                &options,
            );
            if point.map(|p| p[0].outcome.is_err()).unwrap_or(true) {
                continue;
            }
            g.bench_function(format!("{}, {impedance}", model.key()), |b| {
                b.iter(|| {
                    sweep(
                        black_box(&doc),
                        Some(&assembled),
                        SHEAR_MODULUS_PATH,
                        &[g_pa],
                        &options,
                    )
                    .unwrap()
                })
            });
        }
    }
    g.finish();
}

criterion_group!(benches, sweep_point);
criterion_main!(benches);
