//! Physical laws and load handling of the steady-state solver: superposition, energy balance, merging of the seed's engine tables, common period, errors.

use nalgebra::{DMatrix, DVector};
use plinth_solver::error::SolveError;
use plinth_solver::fourier::load_spectrum;
use plinth_solver::load::{LoadComponent, SampledPeriod, TimeLaw};
use plinth_solver::steady_state::{
    steady_state_linear, PeriodKind, SteadyState, SteadyStateOptions,
};
use plinth_solver::system::LinearSystem;
use plinth_solver::tolerance::{assert_close, Tol};
use plinth_solver::warning::Warning;
use plinth_tests::data;
use plinth_tests::model::{harmonics, load_on};
use std::f64::consts::TAU;

fn three_dof(c_skew: f64) -> LinearSystem {
    // Symmetric positive-definite M and K; C = symmetric positive definite + a skew part.
    LinearSystem {
        dof_names: vec!["x1".into(), "x2".into(), "x3".into()],
        mass: DMatrix::from_row_slice(3, 3, &[4.0, 0.5, 0.0, 0.5, 3.0, 0.2, 0.0, 0.2, 2.0]),
        damping: DMatrix::from_row_slice(
            3,
            3,
            &[
                60.0,
                -10.0 + c_skew,
                0.0,
                -10.0 - c_skew,
                45.0,
                -5.0,
                0.0,
                -5.0,
                30.0,
            ],
        ),
        stiffness: DMatrix::from_row_slice(
            3,
            3,
            &[
                5.0e4, -1.5e4, 0.0, -1.5e4, 4.0e4, -1.0e4, 0.0, -1.0e4, 2.5e4,
            ],
        ),
    }
}

fn mixed_loads() -> Vec<LoadComponent> {
    let table: Vec<f64> = (0..12)
        .map(|j| 100.0 * ((j as f64) * 0.9).sin() + 20.0 * (j as f64 - 5.0).abs())
        .collect();
    vec![
        load_on(3, 0, "mean", TimeLaw::Constant(300.0)),
        load_on(
            3,
            1,
            "table",
            TimeLaw::Table(SampledPeriod {
                period_s: 0.3,
                samples: table,
            }),
        ),
        load_on(
            3,
            2,
            "harmonics",
            harmonics(&[(TAU * 5.0, 40.0, -25.0), (TAU * 7.5, 0.0, 60.0)]),
        ),
        load_on(3, 0, "same frequency", harmonics(&[(TAU * 5.0, 10.0, 0.0)])),
    ]
}

fn solve(sys: &LinearSystem, loads: &[LoadComponent]) -> SteadyState {
    steady_state_linear(sys, loads, &SteadyStateOptions::standard()).unwrap()
}

/// Direct evaluation of the load at time t (independent of the merged spectrum): constants and
/// terms by their definition, tables by their trigonometric interpolant.
fn load_at(loads: &[LoadComponent], t: f64) -> DVector<f64> {
    let mut f = DVector::zeros(loads[0].pattern.len());
    for l in loads {
        let v = match &l.law {
            TimeLaw::Constant(v) => *v,
            TimeLaw::Harmonics(h) => h
                .iter()
                .map(|h| h.cos * (h.omega_rad_s * t).cos() + h.sin * (h.omega_rad_s * t).sin())
                .sum(),
            TimeLaw::Table(tab) => plinth_solver::fourier::table_spectrum(tab).value_at(t, None),
        };
        f += &l.pattern * v;
    }
    f
}

#[test]
fn superposition_of_components_with_different_periods() {
    let sys = three_dof(3.0);
    let loads = mixed_loads();
    let all = solve(&sys, &loads);
    // Common period: LCM of 0.3 s, 0.2 s and 1/7.5 s. In units of 1/30 s these are 9, 6 and 4,
    // whose LCM is 36: 1.2 s.
    assert_eq!(all.period.kind, PeriodKind::Periodic);
    assert_close("period", all.period.period_s, 1.2, Tol::rel(1e-12));
    let parts: Vec<SteadyState> = loads
        .iter()
        .map(|l| solve(&sys, std::slice::from_ref(l)))
        .collect();
    let scale = all
        .amplitudes()
        .iter()
        .map(|a| a.max_abs)
        .fold(0.0, f64::max);
    for j in 0..97 {
        let t = j as f64 * 0.0137;
        let x = all.displacement(t);
        let sum = parts
            .iter()
            .fold(DVector::zeros(3), |acc, p| acc + p.displacement(t));
        for d in 0..3 {
            // Linear algebra on the same matrices: round-off only (1e-12 of the response scale).
            assert_close("superposition", x[d], sum[d], Tol::abs(1e-12 * scale));
        }
    }
}

#[test]
fn energy_balance_over_a_period() {
    // Over one period of the steady state, ∫ Fᵀẋ dt = ∫ ẋᵀCẋ dt when M and K are symmetric
    // (kinetic and strain energy return to their start); the skew part of C does no work.
    let sys = three_dof(7.0);
    let loads = mixed_loads();
    let ss = solve(&sys, &loads);
    let period = ss.period.period_s;
    // Period 1.2 s. Highest load frequency: the 0.3 s table's 6th harmonic, 20 Hz, multiple 24 of
    // the fundamental. Products of two such series have multiples ≤ 48, and the periodic
    // trapezoid rule with N > 48 points integrates them exactly; 512 points.
    let n = 512;
    let (mut w_in, mut w_diss) = (0.0, 0.0);
    for j in 0..n {
        let t = j as f64 * period / n as f64;
        let v = ss.velocity(t);
        let f = load_at(&loads, t);
        w_in += f.dot(&v);
        w_diss += v.dot(&(&sys.damping * &v));
    }
    w_in *= period / n as f64;
    w_diss *= period / n as f64;
    assert!(w_diss > 0.0);
    // Exact quadrature; round-off only.
    assert_close(
        "work of the loads = energy dissipated",
        w_in,
        w_diss,
        Tol::rel(1e-10),
    );
}

#[test]
fn seed_engine_tables_merge_into_72_distinct_harmonics() {
    // Seed Appendix 3: F_ex over 90° and M_ez over 720°, 5° steps at 1000 rpm, closing rows
    // repeated (dropped here as the case format does).
    let f_ex = data::csv("block/seed_table_a3_2.csv").f64_column("f_ex_kgf");
    let m_ez = data::csv("block/seed_table_a3_3.csv").f64_column("m_ez_kgf_m");
    assert_eq!((f_ex.len(), m_ez.len()), (19, 145));
    let seconds_per_degree = 60.0 / (1000.0 * 360.0);
    let loads = vec![
        load_on(
            6,
            0,
            "F_ex",
            TimeLaw::Table(SampledPeriod {
                period_s: 90.0 * seconds_per_degree,
                samples: f_ex[..18].to_vec(),
            }),
        ),
        load_on(
            6,
            5,
            "M_ez",
            TimeLaw::Table(SampledPeriod {
                period_s: 720.0 * seconds_per_degree,
                samples: m_ez[..144].to_vec(),
            }),
        ),
    ];
    let spec = load_spectrum(&loads, 6, None, 1e-9).unwrap();
    // 144 samples support 72 harmonics of 500 cpm; the 9 harmonics of the 90° table (4000 cpm)
    // fall on harmonics 8, 16, …, 72 and merge.
    assert_eq!(spec.harmonics.len(), 72);
    for (k, h) in spec.harmonics.iter().enumerate() {
        // k·2π/0.12 s; products of exact values, round-off only.
        assert_close(
            "frequency",
            h.omega_rad_s,
            (k + 1) as f64 * TAU / 0.12,
            Tol::rel(1e-12),
        );
        let on_p = h.force[0].norm() > 0.0;
        assert_eq!(on_p, (k + 1) % 8 == 0, "F_ex only at multiples of 8");
    }
    let sys = LinearSystem {
        dof_names: (1..=6).map(|i| format!("x{i}")).collect(),
        mass: DMatrix::identity(6, 6) * 1.0e4,
        damping: DMatrix::identity(6, 6) * 2.0e5,
        stiffness: DMatrix::identity(6, 6) * 1.0e9,
    };
    let ss = solve(&sys, &loads);
    assert_close("common period", ss.period.period_s, 0.12, Tol::rel(1e-12));
}

#[test]
fn incommensurate_periods_are_quasi_periodic_with_a_warning() {
    let sys = three_dof(0.0);
    let loads = vec![
        load_on(3, 0, "a", harmonics(&[(10.0, 1.0, 0.0)])),
        load_on(3, 1, "b", harmonics(&[(10.0 * 2f64.sqrt(), 1.0, 0.0)])),
    ];
    let ss = solve(&sys, &loads);
    assert_eq!(ss.period.kind, PeriodKind::QuasiPeriodic);
    assert!(ss
        .warnings
        .iter()
        .any(|w| matches!(w, Warning::QuasiPeriodic { .. })));
    // Default window: 20 × the longest period 2π/10 s.
    assert_close(
        "window",
        ss.period.period_s,
        20.0 * TAU / 10.0,
        Tol::rel(1e-12),
    );
    // A user window is honoured.
    let mut opts = SteadyStateOptions::standard();
    opts.window_s = Some(3.0);
    let ss = steady_state_linear(&sys, &loads, &opts).unwrap();
    assert_close("window", ss.period.period_s, 3.0, Tol::rel(0.0));
    // Extremes over the window never exceed the triangle bound and are attained by sampling.
    for (d, a) in ss.amplitudes().iter().enumerate() {
        let bound: f64 = ss.harmonics.iter().map(|h| h.response[d].norm()).sum();
        assert!(a.max_abs <= bound * (1.0 + 1e-12));
        let dense = (0..=30_000)
            .map(|j| ss.displacement(3.0 * j as f64 / 30_000.0)[d])
            .fold(f64::NEG_INFINITY, f64::max);
        // The refined maximum is at least the dense sample maximum (it is a true maximum of the
        // same function), and within 1e-4 relative of it (the dense grid's own shortfall is
        // ~(π/30 000·3·14)²/2 ≈ 1e-5).
        assert!(a.max >= dense - 1e-15 * bound, "{} < {dense}", a.max);
        assert_close("max vs dense sampling", a.max, dense, Tol::rel(1e-4));
    }
}

#[test]
fn singular_stiffness_with_a_mean_load_names_the_cause() {
    let mut sys = three_dof(0.0);
    // x3 unrestrained.
    for i in 0..3 {
        sys.stiffness[(2, i)] = 0.0;
        sys.stiffness[(i, 2)] = 0.0;
    }
    let err = steady_state_linear(
        &sys,
        &[load_on(3, 0, "mean", TimeLaw::Constant(10.0))],
        &SteadyStateOptions::standard(),
    )
    .unwrap_err();
    let SolveError::SingularStatic { detail } = &err else {
        panic!("expected SingularStatic, got {err:?}")
    };
    assert!(detail.contains("rank 2 of 3"), "{detail}");
    assert!(
        detail.contains("x1") && detail.contains("mostly x3"),
        "{detail}"
    );
    // Without a mean load the same system has a steady state.
    let ok = steady_state_linear(
        &sys,
        &[load_on(3, 0, "h", harmonics(&[(3.0, 1.0, 0.0)]))],
        &SteadyStateOptions::standard(),
    );
    assert!(ok.is_ok());
}

/// The singular-K diagnosis on stiffnesses whose rank and null direction are known by hand:
/// non-symmetric, at the ends of the solver's range of magnitudes, a null direction that is no
/// DOF's alone.
#[test]
fn a_singular_stiffness_is_diagnosed_with_its_rank_and_null_direction() {
    // (name, K row by row, rank, the DOF the null direction moves most)
    let cases: &[(&str, &[&[f64]], usize, &str)] = &[
        // Rows 2 and 1 in proportion 3: null direction (2, −1)/√5.
        ("non-symmetric rank 1", &[&[1.0, 2.0], &[3.0, 6.0]], 1, "x1"),
        // 14 I − v vᵀ with v = (1, 2, 3): K v = 0, a mechanism moving every DOF, x3 most.
        (
            "mechanism",
            &[&[13.0, -2.0, -3.0], &[-2.0, 10.0, -6.0], &[-3.0, -6.0, 5.0]],
            2,
            "x3",
        ),
        (
            "tiny magnitudes",
            &[&[1e-140, 2e-140], &[2e-140, 4e-140]],
            1,
            "x1",
        ),
        (
            "huge magnitudes",
            &[&[1e140, 2e140], &[2e140, 4e140]],
            1,
            "x1",
        ),
    ];
    for (name, rows, rank, mostly) in cases {
        let n = rows.len();
        let names: Vec<String> = (1..=n).map(|i| format!("x{i}")).collect();
        let sys = LinearSystem {
            dof_names: names,
            mass: DMatrix::identity(n, n),
            damping: DMatrix::identity(n, n),
            stiffness: DMatrix::from_fn(n, n, |i, j| rows[i][j]),
        };
        let err = steady_state_linear(
            &sys,
            &[load_on(n, 0, "mean", TimeLaw::Constant(10.0))],
            &SteadyStateOptions::standard(),
        )
        .unwrap_err();
        let SolveError::SingularStatic { detail } = &err else {
            panic!("{name}: expected SingularStatic, got {err}")
        };
        assert!(
            detail.contains(&format!("rank {rank} of {n}")),
            "{name}: {detail}"
        );
        assert!(
            detail.contains(&format!("mostly {mostly}")),
            "{name}: {detail}"
        );
    }
}

#[test]
fn undamped_resonance_is_a_singular_harmonic() {
    let sys = LinearSystem {
        dof_names: vec!["x1".into()],
        mass: DMatrix::from_element(1, 1, 1.0),
        damping: DMatrix::from_element(1, 1, 0.0),
        stiffness: DMatrix::from_element(1, 1, 4.0),
    };
    let err = steady_state_linear(
        &sys,
        &[load_on(1, 0, "h", harmonics(&[(2.0, 1.0, 0.0)]))],
        &SteadyStateOptions::standard(),
    )
    .unwrap_err();
    assert_eq!(err, SolveError::SingularHarmonic { omega_rad_s: 2.0 });
}

#[test]
fn time_histories_by_fft_and_direct_sum_agree_with_pointwise_evaluation() {
    let sys = three_dof(2.0);
    let ss = solve(&sys, &mixed_loads());
    for n in [7usize, 64, 100, 1000] {
        let f = ss.time_history_fft(n);
        let d = ss.time_history_direct(n);
        for j in (0..n).step_by(n / 7) {
            let x = ss.displacement(f.t_s[j]);
            for k in 0..3 {
                // Round-off of the FFT (~1e-16 · Σ|X| · log n) and of the recurrences.
                let scale = 1e-13 * ss.amplitudes()[k].max_abs;
                assert_close("fft", f.values[k][j], x[k], Tol::abs(scale));
                assert_close("direct", d.values[k][j], x[k], Tol::abs(scale));
            }
        }
    }
}

#[test]
fn paired_dofs_have_the_statistics_each_has_alone() {
    // The amplitude statistics transform two periodic DOFs with one complex inverse FFT (the
    // second as the imaginary part). Each DOF mapped out alone takes the one-signal path; the
    // refined extrema are exact to round-off on either grid, so they agree to round-off. Three
    // DOFs: a pair and a single one. Loads with 1–9 harmonics of 10 rad/s and a mean.
    let sys = three_dof(3.0);
    let loads = vec![
        load_on(3, 0, "mean", TimeLaw::Constant(200.0)),
        load_on(
            3,
            0,
            "a",
            harmonics(&[(10.0, 100.0, 30.0), (30.0, 0.0, 60.0), (90.0, 20.0, 0.0)]),
        ),
        load_on(
            3,
            1,
            "b",
            harmonics(&[(20.0, -80.0, 10.0), (50.0, 5.0, 40.0)]),
        ),
        load_on(3, 2, "c", harmonics(&[(70.0, 0.0, 90.0)])),
    ];
    let ss = solve(&sys, &loads);
    assert_eq!(ss.period.kind, PeriodKind::Periodic);
    let together = ss.amplitudes();
    for (d, t) in together.iter().enumerate() {
        let mut row = DMatrix::zeros(1, 3);
        row[(0, d)] = 1.0;
        let alone = &ss.map(&row, vec![t.dof.clone()]).unwrap().amplitudes()[0];
        let tol = Tol::abs(1e-12 * t.max_abs);
        for (name, a, b) in [
            ("max", t.max, alone.max),
            ("min", t.min, alone.min),
            ("half p-p", t.half_peak_to_peak, alone.half_peak_to_peak),
            ("rms", t.rms, alone.rms),
        ] {
            assert_close(&format!("{} {name}", t.dof), a, b, tol);
        }
    }
}
