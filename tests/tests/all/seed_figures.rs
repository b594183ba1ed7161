//! The seed's figures as the Paper view draws them (`plinth_solver::seed_figures`): every curve is what `plinth sweep` prints for the same case, every time integration agrees with the Fourier steady state, Fig. 3 states Eq. 14's instability.

use plinth_solver::analysis::AnalysisOptions;
use plinth_solver::progressive::SweptPoint;
use plinth_solver::seed_figures::{
    integrator_options, CaseCurves, Figure, Group, GroupFigures, SeedFiguresRun,
};
use plinth_solver::sweep::{sweep, SweepOptions, SHEAR_MODULUS_PATH};
use plinth_solver::tolerance::{assert_close, Tol};
use plinth_tests::cases::{preset_json, set_path};
use std::sync::OnceLock;

type Answered = Vec<(Group, Result<GroupFigures, String>)>;

/// Every group, computed once for all the tests of this file, and the run's progress then.
fn run() -> &'static ((usize, usize), Answered) {
    static FIGURES: OnceLock<((usize, usize), Answered)> = OnceLock::new();
    FIGURES.get_or_init(|| {
        let mut run = SeedFiguresRun::new();
        let answered = run.finish().to_vec();
        (run.progress(), answered)
    })
}

fn figures() -> &'static [(Group, Result<GroupFigures, String>)] {
    &run().1
}

fn against_g(group: Group) -> &'static [CaseCurves] {
    let (_, figures) = figures().iter().find(|(g, _)| *g == group).unwrap();
    match figures {
        Ok(GroupFigures::AgainstG(cases)) => cases,
        other => panic!("{group:?}: {other:?}"),
    }
}

/// `plinth sweep PRESET --param soil.shear_modulus --values …` (the command line, in-process),
/// as (value, dof) → (half peak-to-peak, max |x|).
fn cli_sweep(doc: &serde_json::Value, values: &[f64]) -> Vec<(f64, String, f64, f64)> {
    let list: Vec<String> = values.iter().map(|v| format!("{v:?}")).collect();
    let args: Vec<String> = [
        "sweep",
        "-",
        "--param",
        SHEAR_MODULUS_PATH,
        "--values",
        &list.join(","),
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let out = plinth_cli::run(&args, &mut doc.to_string().as_bytes());
    assert_eq!(out.code, 0, "{}", out.stderr);
    let mut lines = out.stdout.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (v, d, h, m) = (
        col("value"),
        col("dof"),
        col("half_peak_to_peak"),
        col("max_abs"),
    );
    lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let num = |i: usize| f[i].parse::<f64>().unwrap();
            (num(v), f[d].to_string(), num(h), num(m))
        })
        .collect()
}

#[test]
fn the_groups_come_in_the_seeds_order_and_each_figure_has_its_dof() {
    let groups: Vec<Group> = figures().iter().map(|(g, _)| *g).collect();
    assert_eq!(groups, Group::ALL);
    let numbers: Vec<&str> = Figure::ALL.iter().map(|f| f.number()).collect();
    assert_eq!(numbers, ["3", "4a", "4b", "4c", "6a", "6b", "6c"]);
    // The seed's captions: (a) p_o, (b) θ_y, (c) θ_z.
    let names = ["p", "q", "r", "theta_x", "theta_y", "theta_z"];
    for f in Figure::ALL.into_iter().skip(1) {
        let dof = names[f.dof().unwrap()];
        let want = match &f.number()[1..] {
            "a" => "p",
            "b" => "theta_y",
            _ => "theta_z",
        };
        assert_eq!(dof, want, "Fig. {}", f.number());
    }
    // Fig. 3; two sweeps and six integrations for each of the three cases of Figs. 4 and 6.
    assert_eq!(SeedFiguresRun::new().progress(), (0, 25));
    assert_eq!(run().0, (25, 25));
}

#[test]
fn fig_3_is_the_periodic_solution_of_an_unstable_system_and_shooting_follows_it() {
    let (_, fig) = &figures()[0];
    let Ok(GroupFigures::Time(t)) = fig else {
        panic!("{fig:?}");
    };
    // Eq. 14 is unstable (growth ≈ +6.66 1/s: tests/tests/all/solver_paper_3dof.rs), so the
    // periodic response is reached only by shooting.
    assert!(t.shooting);
    assert_close(
        "growth rate",
        t.growth_rate_per_s.unwrap(),
        6.66,
        Tol::abs(0.005),
    );
    assert_eq!(t.steady.dof_names, ["x1", "x2", "x3"]);
    assert_eq!(t.steady.t_s.len(), 512);
    // The integration (1024 samples) at the steady state's own times (every other sample):
    // DOPRI5 at a relative tolerance of 1e-8 keeps to about 1e-6 of each DOF's range.
    let integrated = t.integrated.as_ref().unwrap();
    for (d, steady) in t.steady.values.iter().enumerate() {
        let scale = steady.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        for (j, v) in steady.iter().enumerate() {
            assert_close(
                &format!("x{} at sample {j}", d + 1),
                integrated.values[d][2 * j],
                *v,
                Tol::abs(1e-6 * scale),
            );
        }
    }
}

#[test]
fn figs_4_and_6_are_what_plinth_sweep_prints_for_the_same_cases() {
    for group in [Group::Block, Group::Piles] {
        let cases = against_g(group);
        assert_eq!(
            cases.iter().map(|c| c.preset).collect::<Vec<_>>(),
            group.presets()
        );
        let (lo, hi) = group.g_range_pa().unwrap();
        for c in cases {
            for (kept, curve) in [(false, &c.seed), (true, &c.full_tensor)] {
                let what = format!("{} (products kept: {kept})", c.preset);
                // The seed's range, ends included, the uniform grid of 101 and the peaks.
                assert!(curve.len() >= 101, "{what}: {} points", curve.len());
                assert_eq!(curve[0].value, lo);
                assert_eq!(curve.last().unwrap().value, hi);
                assert!(curve.windows(2).all(|w| w[0].value < w[1].value), "{what}");
                let mut doc = preset_json(c.preset);
                set_path(
                    &mut doc,
                    "neglect_products_of_inertia",
                    serde_json::Value::Bool(!kept),
                );
                // Every tenth point, against the command line, which prints each number's
                // shortest exact form. The command line assembles the case again at each G; the
                // sweep scales K ∝ G and C ∝ √G of the case assembled once (exact in theory):
                // they differ by round-off, a few units in the last place (1e-10 leaves room for
                // the solve's conditioning, about 1e3 here).
                let picked: Vec<&SweptPoint> = curve.iter().step_by(10).collect();
                let values: Vec<f64> = picked.iter().map(|p| p.value).collect();
                let cli = cli_sweep(&doc, &values);
                for p in &picked {
                    for a in &p.amplitudes {
                        let row = cli
                            .iter()
                            .find(|r| r.0 == p.value && r.1 == a.dof)
                            .unwrap_or_else(|| panic!("{what}: {} at {}", a.dof, p.value));
                        let what = format!("{what}: {} at G = {:e}", a.dof, p.value);
                        assert_close(&what, row.2, a.half_peak_to_peak, Tol::rel(1e-10));
                        assert_close(&what, row.3, a.max_abs, Tol::rel(1e-10));
                    }
                }
            }
        }
    }
}

#[test]
fn keeping_the_products_of_inertia_moves_p_o_as_the_guide_says() {
    // The seed drops the products of inertia; on its own block case that changes p_o by about
    // 20 % (docs/theory.md, the products of inertia). Here: the largest change of p_o's half
    // peak-to-peak over the range is over 5 %, so the two curves are told apart on the figure.
    for c in against_g(Group::Block) {
        let largest = c
            .seed
            .iter()
            .zip(&c.full_tensor)
            .map(|(s, f)| {
                assert_eq!(s.value, f.value);
                let (a, b) = (
                    s.amplitudes[0].half_peak_to_peak,
                    f.amplitudes[0].half_peak_to_peak,
                );
                (b - a).abs() / a
            })
            .fold(0.0_f64, f64::max);
        assert!(largest > 0.05, "{}: {largest}", c.preset);
    }
}

#[test]
fn each_integration_agrees_with_the_fourier_amplitude_at_its_g() {
    for group in [Group::Block, Group::Piles] {
        for c in against_g(group) {
            assert_eq!(
                c.integrated.iter().map(|p| p.g_pa).collect::<Vec<_>>(),
                group.integration_g_pa()
            );
            let doc = preset_json(c.preset);
            let values: Vec<f64> = c.integrated.iter().map(|p| p.g_pa).collect();
            let fourier = sweep(
                &doc,
                None,
                SHEAR_MODULUS_PATH,
                &values,
                &SweepOptions {
                    analysis: AnalysisOptions::full(),
                    shortcuts: false,
                },
            )
            .unwrap();
            let n = integrator_options().compare_points as f64;
            for (p, f) in c.integrated.iter().zip(&fourier) {
                let analysis = f.outcome.as_ref().unwrap();
                let sampled = p.amplitudes.as_ref().unwrap();
                // The integration's own error (1e-6 of each DOF's max |x|, the relative tolerance
                // 1e-8 and its growth over the run) plus the error of reading an extremum from
                // samples Δt = T/n apart: within Δt/2 of the true one, so at most
                // max|x''| (Δt/2)² / 2 below it (Taylor at the extremum, x' = 0).
                let dt = analysis.steady_state.period.period_s / n;
                let accel = analysis.steady_state.derivative(2).amplitudes();
                for ((s, exact), acc) in sampled
                    .iter()
                    .zip(analysis.amplitudes.as_ref().unwrap())
                    .zip(&accel)
                {
                    let tol = 1e-6 * exact.max_abs + acc.max_abs * (dt / 2.0).powi(2) / 2.0;
                    let what = format!("{} at G = {:.4e}: {}", c.preset, p.g_pa, exact.dof);
                    assert_close(&what, s.max_abs, exact.max_abs, Tol::abs(tol));
                    assert_close(
                        &what,
                        s.half_peak_to_peak,
                        exact.half_peak_to_peak,
                        Tol::abs(tol),
                    );
                }
            }
            assert!(c.max_rel_difference < 1e-5, "{}", c.max_rel_difference);
        }
    }
}
