//! The analysis layer: stability classes, undamped modes and their labels, resonance and ill-conditioning warnings, and the output points' statistics (their rotations the C.G.'s).

use plinth_solver::analysis::{analyze_assembled, AnalysisOptions};
use plinth_solver::load::LoadComponent;
use plinth_solver::stability::{stability, undamped_modes, Modes, StabilityClass};
use plinth_solver::system::Assembled;
use plinth_solver::system::LinearSystem;
use plinth_solver::tolerance::{assert_close, Tol};
use plinth_solver::warning::Warning;
use plinth_tests::model::{harmonics, load_on, system};
use std::f64::consts::TAU;

/// `cos ωt` (unit amplitude) on DOF `d` of `n`.
fn is_resonance(w: &Warning) -> bool {
    matches!(w, Warning::Resonance { .. })
}

fn harmonic_on(n: usize, d: usize, omega_rad_s: f64) -> LoadComponent {
    load_on(n, d, "F", harmonics(&[(omega_rad_s, 1.0, 0.0)]))
}

fn assembled(system: LinearSystem, loads: Vec<LoadComponent>) -> Assembled {
    Assembled {
        system,
        frequency_dependent: None,
        loads,
        points: Vec::new(),
        inputs: plinth_solver::range::Inputs::none(),
        case_warnings: Vec::new(),
    }
}

#[test]
fn stability_classes() {
    // Damped: stable; undamped: marginal (λ = ±i√(k/m)); negative damping: unstable with growth
    // rate −c/2m (closed form of the SDOF characteristic roots).
    let cases = [
        (0.4, StabilityClass::Stable, -0.1),
        (0.0, StabilityClass::Marginal, 0.0),
        (-0.4, StabilityClass::Unstable, 0.1),
    ];
    for (c, class, growth) in cases {
        let s = stability(&system(&[2.0], &[c], &[200.0], &["x1"])).unwrap();
        assert_eq!(s.class, class, "c = {c}");
        // QR eigenvalues: backward stable, 1e-12 absolute on O(10) eigenvalues.
        assert_close("growth rate", s.growth_rate_per_s, growth, Tol::abs(1e-12));
    }
    let marginal = stability(&system(&[2.0], &[0.0], &[200.0], &["x1"])).unwrap();
    assert!(marginal.describe().contains("not reached from rest"));
}

#[test]
fn two_dof_chain_modes_and_labels() {
    // Fixed–free chain, m = 1, k = 1: K = [[2, −1], [−1, 1]], ω² = (3 ∓ √5)/2 (closed form).
    let sys = system(
        &[1.0, 0.0, 0.0, 1.0],
        &[0.0; 4],
        &[2.0, -1.0, -1.0, 1.0],
        &["a", "b"],
    );
    let Modes::Found {
        modes,
        non_positive,
    } = undamped_modes(&sys)
    else {
        panic!("symmetric system has modes")
    };
    assert_eq!(non_positive, 0);
    let w1 = ((3.0 - 5f64.sqrt()) / 2.0).sqrt();
    let w2 = ((3.0 + 5f64.sqrt()) / 2.0).sqrt();
    // Symmetric eigensolver: round-off only.
    assert_close("w1", modes[0].omega_rad_s, w1, Tol::rel(1e-13));
    assert_close("w2", modes[1].omega_rad_s, w2, Tol::rel(1e-13));
    assert_close("f1", modes[0].freq_hz, w1 / TAU, Tol::rel(1e-13));
    // First mode: b moves φ_b/φ_a = 2 − ω1² = (1 + √5)/2 times a, so b dominates; the second
    // mode is dominated by a.
    assert_eq!(modes[0].dominant_dof, "b");
    assert_eq!(modes[1].dominant_dof, "a");
    assert_close(
        "shape ratio",
        modes[0].shape[0] / modes[0].shape[1],
        2.0 / (1.0 + 5f64.sqrt()),
        Tol::rel(1e-12),
    );
    // Non-symmetric K: no undamped modes by the symmetric theory.
    let skew = system(
        &[1.0, 0.0, 0.0, 1.0],
        &[0.0; 4],
        &[2.0, -1.0, -0.5, 1.0],
        &["a", "b"],
    );
    assert_eq!(undamped_modes(&skew), Modes::NotSymmetric);
}

#[test]
fn resonance_warning_follows_the_band() {
    // SDOF with f_n = 10 Hz; a load at 11 Hz is 10 % away.
    let wn = TAU * 10.0;
    let sys = system(&[1.0], &[0.5], &[wn * wn], &["x1"]);
    let run = |band: f64| {
        let mut opts = AnalysisOptions::full();
        opts.resonance_band = band;
        let a = assembled(sys.clone(), vec![harmonic_on(1, 0, TAU * 11.0)]);
        analyze_assembled(&a, &opts).unwrap().warnings
    };
    // The mode named is the 10 Hz one (to the 4 decimals the warning prints).
    assert!(run(0.2).iter().any(|w| matches!(w,
        Warning::Resonance { mode_freq_hz, .. } if (mode_freq_hz - 10.0).abs() < 5e-5)));
    assert!(!run(0.05).iter().any(is_resonance));
}

#[test]
fn resonance_warning_needs_the_load_to_excite_the_mode() {
    // Two uncoupled DOFs at 10 Hz and 30 Hz; a 10 Hz load on the 30 Hz DOF does no work on the
    // 10 Hz mode and is 67 % away from the other: no warning. On the 10 Hz DOF: a warning.
    let (w1, w2) = (TAU * 10.0, TAU * 30.0);
    let sys = system(
        &[1.0, 0.0, 0.0, 1.0],
        &[0.5, 0.0, 0.0, 0.5],
        &[w1 * w1, 0.0, 0.0, w2 * w2],
        &["a", "b"],
    );
    let warn = |d: usize| {
        let a = assembled(sys.clone(), vec![harmonic_on(2, d, TAU * 10.5)]);
        analyze_assembled(&a, &AnalysisOptions::full())
            .unwrap()
            .warnings
    };
    assert!(warn(0).iter().any(is_resonance));
    assert!(!warn(1).iter().any(is_resonance));
}

#[test]
fn near_singular_harmonic_solve_warns_about_conditioning() {
    // For 1 DOF rcond is exactly 1, so use 2 uncoupled DOFs: one driven at its natural frequency
    // with damping 1e-10 of critical (|Z11| = 2e-10 ωn², as k − ω²m cancels exactly), one stiff
    // (|Z22| ≈ 99 ωn²): rcond = |Z11| / |Z22| ≈ 2e-10 / 99, below the 1e-8 warning level.
    let wn = TAU * 10.0;
    let sys = system(
        &[1.0, 0.0, 0.0, 1.0],
        &[2.0e-10 * wn, 0.0, 0.0, 1.0],
        &[wn * wn, 0.0, 0.0, 100.0 * wn * wn],
        &["a", "b"],
    );
    let a = assembled(sys, vec![harmonic_on(2, 0, wn)]);
    let out = analyze_assembled(&a, &AnalysisOptions::full()).unwrap();
    assert!(
        out.warnings
            .iter()
            .any(|w| matches!(w, Warning::IllConditionedHarmonics { .. })),
        "{:?}",
        out.warnings
    );
    let rcond = out.steady_state.harmonics[0].rcond.unwrap();
    // |Z11| = 2e-10 ωn², ‖Z‖₁ = 99 ωn², ‖Z⁻¹‖₁ = 1/|Z11|: rcond = 2e-10/99 (closed form).
    assert_close("rcond", rcond, 2.0e-10 / 99.0, Tol::rel(1e-6));
}

#[test]
fn a_points_statistics_given_by_the_cg_equal_its_own_computed_afresh() {
    // Each output point's displacement and velocity statistics as the analysis and the speed
    // sweep give them (the rows that copy a C.G. row, its rotations, take the C.G.'s numbers)
    // against the point's own steady state's statistics, every row computed: the same signal,
    // grids paired differently, so equal to the refinement's round-off (1e-12 of the row's
    // largest |x|). The engine case (72 harmonics), the machines (one or two harmonics a part).
    for name in ["paper-block-1.5m", "paper-piles", "two-machines"] {
        let case = plinth_tests::cases::preset(name);
        let assembled = case.assemble().expect("the preset assembles");
        let a = analyze_assembled(&assembled, &AnalysisOptions::sweep()).expect("it solves");
        let cg = &a.amplitudes.as_ref().expect("amplitudes")[3..];
        let motions = plinth_solver::free_phase::motions_of(&a);
        assert_eq!(motions.len(), 1 + a.points.len(), "{name}");
        for (p, m) in a.points.iter().zip(&motions[1..]) {
            let fresh = [
                p.steady_state.amplitudes(),
                p.steady_state.derivative(1).amplitudes(),
            ];
            for (given, fresh) in [&m.displacement, &m.velocity].into_iter().zip(&fresh) {
                assert_eq!(given.len(), 6, "{name} {}", p.name);
                for (g, f) in given.iter().zip(fresh) {
                    let what = format!("{name} {} {}", p.name, g.dof);
                    assert_eq!(g.dof, f.dof, "{what}");
                    let tol = Tol::abs(1e-12 * f.max_abs.max(f64::MIN_POSITIVE));
                    for (x, y) in [(g.max, f.max), (g.min, f.min), (g.mean, f.mean)] {
                        assert_close(&what, x, y, tol);
                    }
                    assert_close(&what, g.rms, f.rms, tol);
                }
            }
            // The rotations are the C.G.'s, exactly.
            for (g, c) in m.displacement[3..].iter().zip(cg) {
                assert_eq!(
                    (g.max, g.min, g.rms),
                    (c.max, c.min, c.rms),
                    "{name} {}",
                    p.name
                );
            }
        }
    }
}
