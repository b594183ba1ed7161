//! Criterion benches of the steady-state solver (one 6-DOF, 72-harmonic solve; a 100-point sweep) and of the time integrator at equal accuracy.
//!
//! The case is the seed's engine on a 1.5 m block (`paper-block-1.5m`): 6 coupled DOFs, loads
//! from the 90° and 720° crank-angle tables, 72 distinct harmonics of 500 cpm. Run with
//! `cargo bench -p plinth-solver --bench steady_state`; figures go to BENCHMARKS.md.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use plinth_solver::analysis::{analyze_assembled, AnalysisOptions};
use plinth_solver::case::{parse_case, Case};
use plinth_solver::fourier::load_spectrum;
use plinth_solver::integrate::{verify, IntegrationMode, IntegratorOptions};
use plinth_solver::presets;
use plinth_solver::steady_state::{
    solve_spectrum, steady_state_linear, SteadyState, SteadyStateOptions, Stiffness,
};
use plinth_solver::sweep::{SweepOptions, SHEAR_MODULUS_PATH};
use plinth_solver::system::Assembled;
use std::time::Duration;

const CASE: &str = "paper-block-1.5m";

fn case() -> (Case, Assembled) {
    let case = parse_case(presets::get(CASE).expect("the block preset is registered"))
        .expect("the preset parses");
    let assembled = case.assemble().expect("the preset assembles");
    (case, assembled)
}

fn fast_options() -> SteadyStateOptions {
    let mut o = SteadyStateOptions::standard();
    o.check_conditioning = false;
    o
}

fn steady(c: &mut Criterion) {
    let (_, a) = case();
    let spectrum = load_spectrum(&a.loads, 6, None, 1e-9).unwrap();
    assert_eq!(spectrum.harmonics.len(), 72, "72 distinct harmonics");
    let names = a.system.dof_names.clone();
    let mut g = c.benchmark_group("steady_state_6dof_72_harmonics");
    g.bench_function("solve (prepared loads, no conditioning estimate)", |b| {
        b.iter(|| {
            solve_spectrum(
                Stiffness::Linear(black_box(&a.system)),
                &names,
                &spectrum,
                &fast_options(),
            )
            .unwrap()
        })
    });
    g.bench_function("solve (prepared loads, with conditioning estimate)", |b| {
        b.iter(|| {
            solve_spectrum(
                Stiffness::Linear(black_box(&a.system)),
                &names,
                &spectrum,
                &SteadyStateOptions::standard(),
            )
            .unwrap()
        })
    });
    g.bench_function("load spectrum (FFT of both tables, merging)", |b| {
        b.iter(|| load_spectrum(black_box(&a.loads), 6, None, 1e-9).unwrap())
    });
    g.bench_function("load spectrum + solve", |b| {
        b.iter(|| steady_state_linear(black_box(&a.system), &a.loads, &fast_options()).unwrap())
    });
    let ss: SteadyState = steady_state_linear(&a.system, &a.loads, &fast_options()).unwrap();
    g.bench_function("amplitudes (6 DOFs, refined extrema)", |b| {
        b.iter(|| black_box(&ss).amplitudes())
    });
    g.bench_function("time history 1024 points, inverse FFT", |b| {
        b.iter(|| black_box(&ss).time_history_fft(1024))
    });
    g.bench_function("time history 1024 points, direct sum", |b| {
        b.iter(|| black_box(&ss).time_history_direct(1024))
    });
    g.bench_function(
        "analysis for a sweep point (assembled case, DOFs only)",
        |b| {
            b.iter(|| {
                analyze_assembled(black_box(&a), &AnalysisOptions::sweep_dofs_only()).unwrap()
            })
        },
    );
    let with_points = AnalysisOptions::sweep();
    g.bench_function(
        "analysis for a sweep point (assembled case, DOFs + 14 points)",
        |b| b.iter(|| analyze_assembled(black_box(&a), &with_points).unwrap()),
    );
    g.bench_function(
        "full analysis (eigen, modes, amplitudes, 1024-point history)",
        |b| b.iter(|| analyze_assembled(black_box(&a), &AnalysisOptions::full()).unwrap()),
    );
    g.finish();
}

fn sweep(c: &mut Criterion) {
    let (case, _) = case();
    let mut g = c.benchmark_group("sweep_100_points");
    g.sample_size(20);
    // The page's G sweep: 100 soil shear moduli through the solver's one sweep, each point solved
    // as its own case (what the CLI does), and with the exact shortcut (what the page does: one
    // assembly, K and C scaled as G scales them, springs ∝ G and dashpots ∝ √G).
    let doc = serde_json::to_value(&case).unwrap();
    let first = plinth_solver::assemble::assemble_case(&case).unwrap();
    let g0 = doc["soil"]["shear_modulus"].as_f64().unwrap();
    let gs: Vec<f64> = (0..100).map(|i| g0 * (0.2 + 0.02 * i as f64)).collect();
    for (name, shortcuts) in [
        (
            "100 points, each its own case (validate, assemble, analyse)",
            false,
        ),
        (
            "100 points with the shortcut (one assembly, matrices scaled)",
            true,
        ),
    ] {
        let options = SweepOptions {
            analysis: AnalysisOptions::sweep_dofs_only(),
            shortcuts,
        };
        g.bench_function(name, |b| {
            b.iter(|| {
                black_box(
                    plinth_solver::sweep::sweep(
                        &doc,
                        Some(&first),
                        SHEAR_MODULUS_PATH,
                        &gs,
                        &options,
                    )
                    .unwrap(),
                )
            })
        });
    }
    g.finish();
}

fn integrator(c: &mut Criterion) {
    let (_, a) = case();
    let ss = steady_state_linear(&a.system, &a.loads, &SteadyStateOptions::standard()).unwrap();
    let mut g = c.benchmark_group("time_integration_equal_accuracy");
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(10));
    for (label, mode, rtol) in [
        (
            "DOPRI5 shooting, rtol 1e-9",
            IntegrationMode::Shooting,
            1e-9,
        ),
        (
            "DOPRI5 shooting, rtol 1e-11",
            IntegrationMode::Shooting,
            1e-11,
        ),
        (
            "DOPRI5 from rest, rtol 1e-9",
            IntegrationMode::FromRest,
            1e-9,
        ),
        (
            "DOPRI5 from rest, rtol 1e-11",
            IntegrationMode::FromRest,
            1e-11,
        ),
    ] {
        let mut opts = IntegratorOptions::standard();
        opts.mode = mode;
        opts.rel_tol = rtol;
        opts.abs_tol_fraction = rtol * 1e-1;
        opts.compare_points = 64;
        let v = verify(&a.system, &a.loads, &ss, &opts).unwrap();
        eprintln!(
            "{label}: max difference from Fourier {:.2e} relative, {} steps, {:.3} s simulated",
            v.max_rel_difference, v.steps, v.simulated_s
        );
        g.bench_function(label, |b| {
            b.iter(|| verify(&a.system, &a.loads, black_box(&ss), &opts).unwrap())
        });
    }
    g.finish();
}

fn few_harmonics(c: &mut Criterion) {
    // paper-3dof: 3 harmonics, 3 DOFs — where direct summation is cheapest relative to the FFT.
    let case = parse_case(presets::get("paper-3dof").unwrap()).unwrap();
    let a = case.assemble().unwrap();
    let ss = steady_state_linear(&a.system, &a.loads, &fast_options()).unwrap();
    let mut g = c.benchmark_group("paper_3dof");
    g.bench_function("steady state", |b| {
        b.iter(|| steady_state_linear(black_box(&a.system), &a.loads, &fast_options()).unwrap())
    });
    g.bench_function("amplitudes", |b| b.iter(|| black_box(&ss).amplitudes()));
    for n in [64usize, 1024] {
        g.bench_function(format!("time history {n} points, inverse FFT"), |b| {
            b.iter(|| black_box(&ss).time_history_fft(n))
        });
        g.bench_function(format!("time history {n} points, direct sum"), |b| {
            b.iter(|| black_box(&ss).time_history_direct(n))
        });
    }
    g.finish();
}

criterion_group!(benches, steady, few_harmonics, sweep, integrator);
criterion_main!(benches);
