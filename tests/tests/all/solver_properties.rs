//! Property tests of the steady-state solver over random well-posed (not necessarily symmetric) systems.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use plinth_solver::load::{HarmonicTerm, LoadComponent, TimeLaw};
use plinth_solver::steady_state::{steady_state_linear, SteadyStateOptions};
use plinth_solver::system::{DynamicStiffness, LinearSystem};
use plinth_solver::tolerance::{assert_close, Tol};
use proptest::prelude::*;

/// A random system with diagonally dominant K (so K is invertible) and arbitrary, non-symmetric
/// M and C; harmonics where `Z(ω)` happens to be near-singular are rare and are solved anyway.
fn system(n: usize) -> impl Strategy<Value = LinearSystem> {
    (
        prop::collection::vec(-1.0..1.0f64, n * n),
        prop::collection::vec(-1.0..1.0f64, n * n),
        prop::collection::vec(-1.0..1.0f64, n * n),
    )
        .prop_map(move |(m, c, k)| {
            let m = DMatrix::from_row_slice(n, n, &m) + DMatrix::identity(n, n) * 2.0 * n as f64;
            let c = DMatrix::from_row_slice(n, n, &c) * 5.0;
            let k = (DMatrix::from_row_slice(n, n, &k) + DMatrix::identity(n, n) * 2.0 * n as f64)
                * 1.0e3;
            LinearSystem {
                dof_names: (1..=n).map(|i| format!("x{i}")).collect(),
                mass: m,
                damping: c,
                stiffness: k,
            }
        })
}

fn loads(n: usize) -> impl Strategy<Value = Vec<LoadComponent>> {
    prop::collection::vec(
        (
            0..n,
            1u32..6,
            -100.0..100.0f64,
            -100.0..100.0f64,
            -50.0..50.0f64,
        ),
        1..5,
    )
    .prop_map(move |items| {
        items
            .into_iter()
            .enumerate()
            .map(|(i, (d, mult, c, s, mean))| {
                let mut pattern = DVector::zeros(n);
                pattern[d] = 1.0;
                let law = if i % 3 == 2 {
                    TimeLaw::Constant(mean)
                } else {
                    TimeLaw::Harmonics(vec![HarmonicTerm {
                        omega_rad_s: 7.0 * mult as f64,
                        cos: c,
                        sin: s,
                    }])
                };
                LoadComponent {
                    machine: None,
                    name: format!("F{i}"),
                    pattern,
                    law,
                }
            })
            .collect()
    })
}

fn case() -> impl Strategy<Value = (LinearSystem, Vec<LoadComponent>)> {
    (1usize..=6).prop_flat_map(|n| (system(n), loads(n)))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Every harmonic solve satisfies `Z(ω) X = F` (backward error of LU with partial pivoting is
    /// O(n ε ‖Z‖ ‖X‖), Higham 2002 Thm. 9.4; 1e-12 leaves a wide margin for n ≤ 6).
    #[test]
    fn every_harmonic_solve_has_a_small_residual((sys, loads) in case()) {
        let ss = steady_state_linear(&sys, &loads, &SteadyStateOptions::standard()).unwrap();
        let spec = plinth_solver::fourier::load_spectrum(&loads, sys.n_dof(), None, 1e-9).unwrap();
        prop_assert_eq!(ss.harmonics.len(), spec.harmonics.len());
        for (h, f) in ss.harmonics.iter().zip(&spec.harmonics) {
            let z = sys.at(h.omega_rad_s);
            let r: DVector<Complex64> = &z * &h.response - &f.force;
            let scale = z.norm() * h.response.norm() + f.force.norm();
            prop_assert!(r.norm() <= 1e-12 * scale, "residual {} vs scale {}", r.norm(), scale);
        }
        // Static part: K A0 = F0.
        let r = &sys.stiffness * &ss.static_response - &spec.mean;
        prop_assert!(r.norm() <= 1e-12 * (sys.stiffness.norm() * ss.static_response.norm() + spec.mean.norm()));
    }

    /// Scaling every load by λ scales the response by λ (linearity); exact up to round-off.
    #[test]
    fn response_is_linear_in_the_load((sys, loads) in case(), lambda in -5.0..5.0f64) {
        let a = steady_state_linear(&sys, &loads, &SteadyStateOptions::standard()).unwrap();
        let scaled: Vec<LoadComponent> = loads.iter().map(|l| LoadComponent {
            pattern: &l.pattern * lambda,
            ..l.clone()
        }).collect();
        let b = steady_state_linear(&sys, &scaled, &SteadyStateOptions::standard()).unwrap();
        // Round-off is relative to the terms summed, not to their sum, which may cancel (two
        // harmonics of 0.04 summed to 8e-6 once): the bound is the sum of their magnitudes.
        let terms = a.static_response.amax()
            + a.harmonics.iter().map(|h| h.response.camax()).sum::<f64>();
        for t in [0.0, 0.013, 0.41] {
            let (xa, xb) = (a.displacement(t), b.displacement(t));
            let scale = 1e-12 * (terms.max(xa.amax()) * lambda.abs()).max(1e-300);
            for d in 0..sys.n_dof() {
                assert_close("λ·x", xb[d], lambda * xa[d], Tol::abs(scale));
            }
        }
    }

    /// A load delayed by τ gives the response delayed by τ (time invariance): the delayed
    /// term `c cos ω(t−τ) + s sin ω(t−τ)` is written back in cos/sin form.
    #[test]
    fn delayed_load_gives_delayed_response((sys, loads) in case(), tau in 0.0..0.5f64) {
        let a = steady_state_linear(&sys, &loads, &SteadyStateOptions::standard()).unwrap();
        let delayed: Vec<LoadComponent> = loads.iter().map(|l| {
            let law = match &l.law {
                TimeLaw::Harmonics(h) => TimeLaw::Harmonics(h.iter().map(|h| {
                    let (sn, cs) = (h.omega_rad_s * tau).sin_cos();
                    HarmonicTerm {
                        omega_rad_s: h.omega_rad_s,
                        cos: h.cos * cs - h.sin * sn,
                        sin: h.cos * sn + h.sin * cs,
                    }
                }).collect()),
                other => other.clone(),
            };
            LoadComponent { law, ..l.clone() }
        }).collect();
        let b = steady_state_linear(&sys, &delayed, &SteadyStateOptions::standard()).unwrap();
        let scale = 1e-11 * a.amplitudes().iter().map(|s| s.max_abs).fold(1e-300, f64::max);
        for t in [0.0, 0.2, 0.77] {
            let (xa, xb) = (a.displacement(t), b.displacement(t + tau));
            for d in 0..sys.n_dof() {
                assert_close("x(t) = x_delayed(t + τ)", xb[d], xa[d], Tol::abs(scale));
            }
        }
    }

    /// Amplitude statistics are consistent with each other and with dense sampling: refined
    /// extrema bound every sample (they are true extrema of the same function) and sit within
    /// the dense grid's own shortfall of the dense sample extrema: ≤ h²/8 · ω_max² · Σ|X| with
    /// h = (2π/7 s)/20 000 and ω_max = 35 rad/s, about 3e-7 Σ|X|, so 1e-6 of Σ|X| + |mean|.
    /// (It was 1e-4 of the range, which let a refinement that missed one of two near-equal
    /// extremes in one run of its grid, 5e-4 of the range, pass: `signal.rs`'s tests.)
    #[test]
    fn amplitude_statistics_are_consistent((sys, loads) in case()) {
        let ss = steady_state_linear(&sys, &loads, &SteadyStateOptions::standard()).unwrap();
        let stats = ss.amplitudes();
        let dense = ss.time_history_direct(20_000);
        for (d, a) in stats.iter().enumerate() {
            let bound: f64 = a.mean.abs() + ss.harmonics.iter().map(|h| h.response[d].norm()).sum::<f64>();
            let slack = 1e-13 * bound.max(1e-300);
            prop_assert!(a.min <= a.mean + slack && a.mean <= a.max + slack);
            prop_assert_eq!(a.max_abs, a.max.abs().max(a.min.abs()));
            prop_assert!((a.half_peak_to_peak - (a.max - a.min) / 2.0).abs() <= slack);
            prop_assert!(a.rms <= a.max_abs + slack && a.rms + slack >= a.mean.abs());
            let s_max = dense.values[d].iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let s_min = dense.values[d].iter().copied().fold(f64::INFINITY, f64::min);
            prop_assert!(a.max + slack >= s_max && a.min - slack <= s_min);
            prop_assert!(a.max - s_max <= 1e-6 * bound, "max {} vs dense {}", a.max, s_max);
            prop_assert!(s_min - a.min <= 1e-6 * bound, "min {} vs dense {}", a.min, s_min);
        }
    }

    /// The identity map reproduces the response; a combination map gives the combination.
    #[test]
    fn mapping_is_the_linear_combination((sys, loads) in case()) {
        let n = sys.n_dof();
        let ss = steady_state_linear(&sys, &loads, &SteadyStateOptions::standard()).unwrap();
        let map = DMatrix::from_fn(2, n, |i, j| if i == 0 { 1.0 } else { (j as f64) - 0.5 });
        let m = ss.map(&map, vec!["sum".into(), "weighted".into()]).unwrap();
        for t in [0.0, 0.3] {
            let x = ss.displacement(t);
            let y = m.displacement(t);
            let expected = &map * &x;
            for r in 0..2 {
                assert_close("map", y[r], expected[r], Tol::abs(1e-12 * x.amax().max(1e-300) * n as f64));
            }
        }
        prop_assert!(ss.map(&DMatrix::zeros(2, n + 1), vec!["a".into(), "b".into()]).is_err());
    }
}
