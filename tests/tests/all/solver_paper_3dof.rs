//! The seed paper's 3-DOF example (Eq. 14), built in as `paper-3dof`: static part, instability, and agreement with shooting.

use plinth_solver::analysis::{analyze, AnalysisOptions};
use plinth_solver::integrate::{verify, IntegrationMode, IntegratorOptions, VerificationMethod};
use plinth_solver::stability::StabilityClass;
use plinth_solver::tolerance::{assert_close, Tol};
use plinth_solver::warning::Warning;
use plinth_tests::cases::preset;

fn paper() -> plinth_solver::analysis::Analysis {
    let case = preset("paper-3dof");
    analyze(&case, &AnalysisOptions::full()).expect("analysis runs")
}

#[test]
fn static_part_matches_the_hand_solution() {
    // K A0 = (10, 75, 0) solved by hand: x3 = −x2/4, 5000 x1 + 1000 x2 = 10,
    // 3000 x1 + 250 x2 = 75 → x2 = −69/350, x1 = 14.5/350, x3 = 69/1400. Round-off only.
    let a = paper();
    let s = &a.steady_state.static_response;
    assert_close("x1", s[0], 14.5 / 350.0, Tol::rel(1e-13));
    assert_close("x2", s[1], -69.0 / 350.0, Tol::rel(1e-13));
    assert_close("x3", s[2], 69.0 / 1400.0, Tol::rel(1e-13));
}

#[test]
fn instability_is_reported_with_its_growth_rate() {
    let a = paper();
    let st = a.stability.as_ref().expect("M is invertible");
    assert_eq!(st.class, StabilityClass::Unstable);
    assert_eq!(a.stable(), Some(false));
    // Issue 3 quotes a real eigenvalue ≈ +6.66 1/s; the tolerance covers the quoted rounding.
    let lead = st.eigenvalues[0];
    assert_close("growth rate", lead.re, 6.66, Tol::abs(0.005));
    assert_close("imaginary part", lead.im, 0.0, Tol::abs(1e-9));
    assert!(a.warnings.iter().any(|w| matches!(w,
        Warning::Unstable { description }
            if description.contains("unstable") && description.contains("not reached from rest"))));
}

#[test]
fn harmonics_are_the_three_load_frequencies() {
    let a = paper();
    let w: Vec<f64> = a
        .steady_state
        .harmonics
        .iter()
        .map(|h| h.omega_rad_s)
        .collect();
    assert_eq!(w, vec![10.0, 40.0, 50.0]);
    // Common period 2π/10 s (LCM of 2π/10, 2π/40, 2π/50); exact up to round-off.
    assert_close(
        "period",
        a.steady_state.period.period_s,
        std::f64::consts::TAU / 10.0,
        Tol::rel(1e-14),
    );
}

#[test]
fn periodic_solution_agrees_with_shooting() {
    let case = preset("paper-3dof");
    let assembled = case.assemble().unwrap();
    let a = paper();
    let mut opts = IntegratorOptions::standard();
    opts.mode = IntegrationMode::Auto;
    let v = verify(&assembled.system, &assembled.loads, &a.steady_state, &opts).unwrap();
    // Unstable, so Auto must shoot.
    assert_eq!(v.method, VerificationMethod::Shooting);
    // Issue 3 requires ≤ 1e-8 relative; DOPRI5 at rtol 1e-11 and the 65× growth over one period
    // (e^{6.66·0.628}) leave the integration error well inside it.
    assert!(
        v.max_rel_difference <= 1e-8,
        "shooting differs from the Fourier result by {:.3e} relative",
        v.max_rel_difference
    );
}
