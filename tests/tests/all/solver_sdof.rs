//! Steady-state solver against closed forms: SDOF magnification and phase, one harmonic for a pure sinusoid, the static limit.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use plinth_solver::fourier::{harmonics_needed, table_spectrum};
use plinth_solver::load::{HarmonicTerm, SampledPeriod, TimeLaw};
use plinth_solver::steady_state::{steady_state_linear, SteadyStateOptions};
use plinth_solver::system::LinearSystem;
use plinth_solver::tolerance::{assert_close, Tol};
use plinth_tests::model::{harmonics, load_on, system};
use std::f64::consts::TAU;

fn sdof(m: f64, c: f64, k: f64) -> LinearSystem {
    system(&[m], &[c], &[k], &["x1"])
}

fn cosine(omega_rad_s: f64, amplitude: f64) -> TimeLaw {
    harmonics(&[(omega_rad_s, amplitude, 0.0)])
}

/// Check the response to `F0 cos ωt` against `x = (F0/k) · D · cos(ωt − φ)` with
/// `D = 1/√((1−r²)² + (2ζr)²)` and `tan φ = 2ζr/(1−r²)` (docs/theory.md §1.3; Richart et al. 1970
/// ch. 10; any vibration text).
#[track_caller]
fn check_sdof(r: f64, zeta: f64) {
    let (m, k, f0): (f64, f64, f64) = (250.0, 4.0e6, 1.0e3);
    let wn = (k / m).sqrt();
    let c = 2.0 * zeta * (k * m).sqrt();
    let w = r * wn;
    let sys = sdof(m, c, k);
    let ss = steady_state_linear(
        &sys,
        &[load_on(1, 0, "F0", cosine(w, f0))],
        &SteadyStateOptions::standard(),
    )
    .unwrap();
    assert_eq!(ss.harmonics.len(), 1);
    let x = ss.harmonics[0].response[0];
    let d = 1.0 / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt();
    let phi = (2.0 * zeta * r).atan2(1.0 - r * r);
    // The solver does one 1×1 complex division: agreement to round-off (1e-13 relative leaves
    // room for the ~1e-16·(1/(1−r²)) cancellation near resonance).
    let what = format!("r = {r}, zeta = {zeta}");
    assert_close(
        &format!("{what}: magnification"),
        x.norm() * k / f0,
        d,
        Tol::rel(1e-12),
    );
    assert_close(
        &format!("{what}: phase lag"),
        -x.arg(),
        phi,
        Tol::abs(1e-12),
    );
    // The amplitude statistics see the same: max |x| = (F0/k) D, RMS = that / √2.
    let a = &ss.amplitudes()[0];
    assert_close(&format!("{what}: max"), a.max, f0 / k * d, Tol::rel(1e-11));
    assert_close(&format!("{what}: min"), a.min, -f0 / k * d, Tol::rel(1e-11));
    assert_close(
        &format!("{what}: rms"),
        a.rms,
        f0 / k * d / 2f64.sqrt(),
        Tol::rel(1e-12),
    );
    // The maximum of cos(ωt − φ) is at t = φ/ω (mod the period).
    let period = TAU / w;
    let t_expected = (phi / w).rem_euclid(period);
    let dt = (a.t_max_s - t_expected).rem_euclid(period);
    let dt = dt.min(period - dt);
    // Newton stops at |Δt| ≤ 1e-13 of the period; near a flat maximum the time is less
    // determined than the value (error ~ √ε of the period), so 1e-6 of the period.
    assert!(dt <= 1e-6 * period, "{what}: t_max off by {dt:e} s");
}

#[test]
fn sdof_magnification_and_phase_over_frequency_ratio_and_damping() {
    for zeta in [0.01, 0.05, 0.2, 0.7, 1.5] {
        for r in [0.05, 0.3, 0.7, 0.95, 1.0, 1.05, 1.5, 3.0, 10.0] {
            check_sdof(r, zeta);
        }
    }
}

#[test]
fn sdof_resonant_peak_matches_closed_form() {
    // Peak of D over r: D_max = 1/(2ζ√(1−ζ²)) at r = √(1−2ζ²) (docs/theory.md §1.3).
    for zeta in [0.02_f64, 0.1, 0.3] {
        let r_peak = (1.0_f64 - 2.0 * zeta * zeta).sqrt();
        let (m, k) = (1.0, 1.0);
        let c = 2.0 * zeta;
        let ss = steady_state_linear(
            &sdof(m, c, k),
            &[load_on(1, 0, "F0", cosine(r_peak, 1.0))],
            &SteadyStateOptions::standard(),
        )
        .unwrap();
        let d_max = 1.0 / (2.0 * zeta * (1.0_f64 - zeta * zeta).sqrt());
        // Round-off only.
        assert_close(
            &format!("zeta {zeta}"),
            ss.harmonics[0].response[0].norm(),
            d_max,
            Tol::rel(1e-13),
        );
    }
}

#[test]
fn pure_sinusoid_gives_one_harmonic_whether_given_as_term_or_table() {
    let sys = sdof(10.0, 30.0, 4.0e4);
    let w = TAU * 5.0;
    // As a harmonic term.
    let term = TimeLaw::Harmonics(vec![HarmonicTerm {
        omega_rad_s: w,
        cos: 0.0,
        sin: 80.0,
    }]);
    let a = steady_state_linear(
        &sys,
        &[load_on(1, 0, "F0", term)],
        &SteadyStateOptions::standard(),
    )
    .unwrap();
    assert_eq!(a.harmonics.len(), 1);
    // As a 36-sample table over one period of 0.2 s.
    let samples: Vec<f64> = (0..36)
        .map(|j| 80.0 * (TAU * j as f64 / 36.0).sin())
        .collect();
    let table = SampledPeriod {
        period_s: 0.2,
        samples: samples.clone(),
    };
    let spec = table_spectrum(&table);
    assert_eq!(harmonics_needed(&spec, &samples, 1e-12), 1);
    let b = steady_state_linear(
        &sys,
        &[load_on(1, 0, "F0", TimeLaw::Table(table))],
        &SteadyStateOptions::standard(),
    )
    .unwrap();
    // Other harmonics of the table are FFT round-off (~1e-14 of 80 N), not exactly zero: the one
    // that matters carries everything.
    let main = b
        .harmonics
        .iter()
        .find(|h| (h.omega_rad_s - w).abs() < 1e-9 * w)
        .expect("5 Hz harmonic present");
    for h in &b.harmonics {
        if h.omega_rad_s != main.omega_rad_s {
            assert!(h.response[0].norm() < 1e-14 * main.response[0].norm());
        }
    }
    // Same response either way; FFT round-off on the coefficient only.
    let (x, y) = (a.harmonics[0].response[0], main.response[0]);
    assert_close("re", y.re, x.re, Tol::abs(1e-13 * x.norm()));
    assert_close("im", y.im, x.im, Tol::abs(1e-13 * x.norm()));
}

#[test]
fn static_limit_of_a_slow_harmonic_is_k_inverse_f() {
    // 3-DOF, non-symmetric, with a very slow harmonic: Z(ω) = K + O(ω), so X → K⁻¹ F.
    let sys = LinearSystem {
        dof_names: vec!["a".into(), "b".into(), "c".into()],
        mass: DMatrix::from_row_slice(3, 3, &[3.0, 0.2, 0.0, 0.1, 2.0, 0.3, 0.0, 0.4, 1.0]),
        damping: DMatrix::from_row_slice(3, 3, &[5.0, -1.0, 0.0, 1.0, 4.0, 0.5, 0.0, 0.2, 3.0]),
        stiffness: DMatrix::from_row_slice(
            3,
            3,
            &[
                9.0e4, -2.0e4, 0.0, -1.0e4, 7.0e4, -3.0e4, 0.0, -3.0e4, 5.0e4,
            ],
        ),
    };
    let w = 1e-7;
    let loads = vec![
        load_on(3, 0, "F0", cosine(w, 100.0)),
        load_on(3, 2, "F2", cosine(w, -40.0)),
        load_on(3, 1, "F1", TimeLaw::Constant(250.0)),
    ];
    let ss = steady_state_linear(&sys, &loads, &SteadyStateOptions::standard()).unwrap();
    let k_inv = sys.stiffness.clone().try_inverse().unwrap();
    let x_static = &k_inv * DVector::from_vec(vec![100.0, 0.0, -40.0]);
    let a0 = &k_inv * DVector::from_vec(vec![0.0, 250.0, 0.0]);
    for d in 0..3 {
        let x: Complex64 = ss.harmonics[0].response[d];
        // Relative deviation of Z from K is O(ω c/k) ≈ 1e-10, so 1e-9 relative.
        assert_close("harmonic → static", x.re, x_static[d], Tol::rel(1e-9));
        assert_close("imag → 0", x.im, 0.0, Tol::abs(1e-9 * x_static.amax()));
        assert_close("static part", ss.static_response[d], a0[d], Tol::rel(1e-13));
    }
}
