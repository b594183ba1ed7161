//! The built-in time integrator agrees with the Fourier steady state on random stable systems, from rest and by shooting.

use nalgebra::{DMatrix, DVector};
use plinth_solver::integrate::{verify, IntegrationMode, IntegratorOptions, VerificationMethod};
use plinth_solver::load::{HarmonicTerm, LoadComponent, SampledPeriod, TimeLaw};
use plinth_solver::stability::stability;
use plinth_solver::steady_state::{steady_state_linear, SteadyStateOptions};
use plinth_solver::system::LinearSystem;
use std::f64::consts::TAU;

/// SplitMix64 (Steele, Lea & Flood, OOPSLA 2014): a reproducible stream for random test systems.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn sym(&mut self) -> f64 {
        2.0 * self.next() - 1.0
    }
}

/// A random stable system: M, K symmetric positive definite, C a symmetric positive definite
/// part plus a skew (gyroscopic) part. Energy `½ẋᵀMẋ + ½xᵀKx` then decays at rate `ẋᵀ C_sym ẋ > 0`, so every
/// first-order eigenvalue has a negative real part (Meirovitch 1997, §4.10).
fn random_stable(rng: &mut Rng, n: usize) -> LinearSystem {
    let spd = |rng: &mut Rng, scale: f64| {
        let a = DMatrix::from_fn(n, n, |_, _| rng.sym());
        (a.transpose() * &a + DMatrix::identity(n, n) * (0.5 * n as f64)) * scale
    };
    let mass = spd(rng, 100.0);
    let stiffness = spd(rng, 4.0e5);
    let skew = DMatrix::from_fn(n, n, |_, _| rng.sym());
    let skew = (&skew - skew.transpose()) * 50.0;
    let damping = &mass * 4.0 + &stiffness * 1.0e-3 + skew;
    LinearSystem {
        dof_names: (1..=n).map(|i| format!("x{i}")).collect(),
        mass,
        damping,
        stiffness,
    }
}

fn random_loads(rng: &mut Rng, n: usize) -> Vec<LoadComponent> {
    let unit = |d: usize| {
        let mut p = DVector::zeros(n);
        p[d % n] = 1.0;
        p
    };
    // Base frequency 2π·10 rad/s; the table's period is 3/2 of the harmonic's period (rational).
    let w = TAU * 10.0;
    let samples: Vec<f64> = (0..8).map(|_| 100.0 * rng.sym()).collect();
    vec![
        LoadComponent {
            machine: None,
            name: "mean".into(),
            pattern: unit(0),
            law: TimeLaw::Constant(500.0 * rng.sym()),
        },
        LoadComponent {
            machine: None,
            name: "harmonic".into(),
            pattern: unit(1),
            law: TimeLaw::Harmonics(vec![
                HarmonicTerm {
                    omega_rad_s: w,
                    cos: 200.0 * rng.sym(),
                    sin: 200.0 * rng.sym(),
                },
                HarmonicTerm {
                    omega_rad_s: 3.0 * w,
                    cos: 50.0 * rng.sym(),
                    sin: 0.0,
                },
            ]),
        },
        LoadComponent {
            machine: None,
            name: "table".into(),
            pattern: unit(2),
            law: TimeLaw::Table(SampledPeriod {
                period_s: 1.5 * TAU / w,
                samples,
            }),
        },
    ]
}

#[test]
fn integrator_agrees_with_fourier_on_random_stable_systems() {
    let mut rng = Rng(20_240_601);
    for (case, n) in [1usize, 2, 3, 4, 6].into_iter().enumerate() {
        let sys = random_stable(&mut rng, n);
        assert!(
            stability(&sys).unwrap().is_stable(),
            "case {case}: not stable"
        );
        let loads = random_loads(&mut rng, n);
        let ss = steady_state_linear(&sys, &loads, &SteadyStateOptions::standard()).unwrap();
        for mode in [IntegrationMode::FromRest, IntegrationMode::Shooting] {
            let mut opts = IntegratorOptions::standard();
            opts.mode = mode;
            // rtol 1e-9 keeps the debug-build test fast; DOPRI5's global error at that setting is
            // ~1e-8 of the response here, so agreement within 1e-6 relative is a firm check
            // that still catches any modelling error (which would show at the 1e-2 level).
            opts.rel_tol = 1e-9;
            opts.abs_tol_fraction = 1e-10;
            opts.compare_points = 64;
            let v = verify(&sys, &loads, &ss, &opts).unwrap();
            let expected = match mode {
                IntegrationMode::Shooting => VerificationMethod::Shooting,
                _ => VerificationMethod::FromRest,
            };
            assert_eq!(v.method, expected);
            assert!(
                v.max_rel_difference <= 1e-6,
                "case {case} (n = {n}, {mode:?}): integrator differs by {:.3e} relative",
                v.max_rel_difference
            );
        }
    }
}

#[test]
fn auto_mode_integrates_stable_systems_from_rest() {
    let mut rng = Rng(7);
    let sys = random_stable(&mut rng, 2);
    let loads = random_loads(&mut rng, 2);
    let ss = steady_state_linear(&sys, &loads, &SteadyStateOptions::standard()).unwrap();
    let mut opts = IntegratorOptions::standard();
    opts.rel_tol = 1e-9;
    opts.abs_tol_fraction = 1e-10;
    let v = verify(&sys, &loads, &ss, &opts).unwrap();
    assert_eq!(v.method, VerificationMethod::FromRest);
    // Same justification as above.
    assert!(v.max_rel_difference <= 1e-6, "{:.3e}", v.max_rel_difference);
}

#[test]
fn a_wrong_steady_state_is_caught() {
    // The check must fail loudly when the Fourier result is wrong: perturb one harmonic by 1 %.
    let mut rng = Rng(99);
    let sys = random_stable(&mut rng, 3);
    let loads = random_loads(&mut rng, 3);
    let mut ss = steady_state_linear(&sys, &loads, &SteadyStateOptions::standard()).unwrap();
    let h = ss
        .harmonics
        .iter_mut()
        .max_by(|a, b| a.response.norm().total_cmp(&b.response.norm()))
        .unwrap();
    h.response *= num_complex::Complex64::new(1.01, 0.0);
    let mut opts = IntegratorOptions::standard();
    opts.rel_tol = 1e-9;
    opts.mode = IntegrationMode::Shooting;
    let v = verify(&sys, &loads, &ss, &opts).unwrap();
    assert!(v.max_rel_difference > 1e-3, "{:.3e}", v.max_rel_difference);
}

/// The integrated samples the page overlays are the integrator's own states, timed from the
/// start of the compared period: at each sample they differ from the Fourier displacement at the
/// same time by no more than the reported maximum difference (which is itself ≤ 1e-6 of the
/// amplitude, as above), both from rest and by shooting.
#[test]
fn integrated_samples_overlay_the_fourier_history() {
    let mut rng = Rng(11);
    let sys = random_stable(&mut rng, 3);
    let loads = random_loads(&mut rng, 3);
    let ss = steady_state_linear(&sys, &loads, &SteadyStateOptions::standard()).unwrap();
    let amplitude: Vec<f64> = ss.amplitudes().iter().map(|a| a.max_abs).collect();
    for mode in [IntegrationMode::FromRest, IntegrationMode::Shooting] {
        let mut opts = IntegratorOptions::standard();
        opts.rel_tol = 1e-9;
        opts.abs_tol_fraction = 1e-10;
        opts.mode = mode;
        let v = verify(&sys, &loads, &ss, &opts).unwrap();
        let h = &v.integrated;
        assert_eq!(h.values.len(), 3);
        assert_eq!(h.t_s.len(), opts.compare_points);
        assert!(h.t_s[0].abs() < 1e-12 && *h.t_s.last().unwrap() < ss.period.period_s);
        for (j, &t) in h.t_s.iter().enumerate() {
            let x = ss.displacement(t);
            for d in 0..3 {
                let diff = (h.values[d][j] - x[d]).abs();
                assert!(
                    diff <= v.per_dof_max_abs_difference[d] + 1e-9 * amplitude[d],
                    "{mode:?} dof {d} t {t}: {diff:.3e} > {:.3e}",
                    v.per_dof_max_abs_difference[d]
                );
            }
        }
        assert!(v.max_rel_difference <= 1e-6, "{:.3e}", v.max_rel_difference);
    }
}
