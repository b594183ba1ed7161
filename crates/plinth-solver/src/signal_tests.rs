//! Tests of the amplitude statistics: the series' evaluation, Taylor's bound of a cluster, the refined extremes against dense samples (near-equal extremes within one run of the grid), and the closed form of one harmonic against the refinement.

use super::*;
use crate::tolerance::{assert_close, Tol};

/// Multiples with gaps (one over [`ROTATION_STEPS_MAX`]) and zero amplitudes among them.
const MULTIPLES: [u64; 10] = [1, 2, 3, 5, 8, 9, 30, 31, 48, 72];

fn coeffs() -> Vec<Complex64> {
    MULTIPLES
        .iter()
        .map(|&m| match m {
            2 | 9 | 30 => Complex64::new(0.0, 0.0),
            _ => Complex64::new(1e-6 / m as f64, -3e-7 * (m % 7) as f64 / m as f64),
        })
        .collect()
}

/// The sum the refinement had evaluated before [`Series`]: every harmonic, stepping the
/// rotation through each multiple.
fn stepped_sum(ev: &Evaluator<'_>, t: f64) -> (f64, f64, f64) {
    let (mut x, mut v, mut a) = (ev.mean, 0.0, 0.0);
    let step = Complex64::from_polar(1.0, ev.fundamental * t);
    let (mut rot, mut m_cur) = (Complex64::new(1.0, 0.0), 0u64);
    for ((c, &w), &m) in ev.coeffs.iter().zip(ev.omegas).zip(ev.multiples.unwrap()) {
        if m - m_cur.min(m) > ROTATION_STEPS_MAX {
            rot = Complex64::from_polar(1.0, ev.fundamental * t * m as f64);
            m_cur = m;
        }
        while m_cur < m {
            rot *= step;
            m_cur += 1;
        }
        let e = c * rot;
        x += e.re;
        v -= w * e.im;
        a -= w * w * e.re;
    }
    (x, v, a)
}

/// `f` of the periodic signal of [`coeffs`] at [`MULTIPLES`] of 52.36 rad/s (mean 2e-7) and its
/// fundamental.
fn with_sample_signal<R>(f: impl FnOnce(&Evaluator<'_>, f64) -> R) -> R {
    let (w0, c) = (52.36, coeffs());
    let omegas: Vec<f64> = MULTIPLES.iter().map(|&m| w0 * m as f64).collect();
    let ev = Evaluator {
        mean: 2e-7,
        coeffs: &c,
        omegas: &omegas,
        multiples: Some(&MULTIPLES),
        fundamental: w0,
    };
    f(&ev, w0)
}

#[test]
fn a_series_evaluates_as_the_stepped_sum_to_the_bit() {
    with_sample_signal(|ev, _| {
        let series = Series::new(ev);
        assert_eq!(
            series.terms.len(),
            7,
            "the three zero harmonics are left out"
        );
        for j in 0..200 {
            let t = -0.01 + 0.13 * j as f64 / 199.0;
            let (a, b) = (series.eval(t), stepped_sum(ev, t));
            for (p, q) in [(a.0, b.0), (a.1, b.1), (a.2, b.2)] {
                assert_eq!(p.to_bits(), q.to_bits(), "at t = {t} s");
            }
        }
    });
}

#[test]
fn a_cluster_bound_bounds_the_signal_within_its_reach() {
    with_sample_signal(|ev, w0| {
        let span = std::f64::consts::TAU / w0;
        let mo = grid_moments(ev, span).unwrap();
        let series = Series::new(ev);
        for j in 0..100 {
            let t = span * j as f64 / 100.0;
            for reach in [span / 400.0, span / 100.0, span / 20.0] {
                for sign in [1.0, -1.0] {
                    let (x, v, a) = series.eval(t);
                    let bound =
                        cluster_bound(ev.mean, mo, span, sign * x, sign * v, sign * a, reach);
                    let largest = (0..=200)
                        .map(|k| sign * series.eval(t - reach + 2.0 * reach * k as f64 / 200.0).0)
                        .fold(f64::NEG_INFINITY, f64::max);
                    assert!(largest <= bound, "t {t} reach {reach}: {largest} > {bound}");
                }
            }
        }
    });
}

/// The extremes of the periodic signal `c` (harmonics at `multiples` of `w0`) by
/// [`amplitude_stats`], and its least and largest value over `samples` points of a period.
fn refined_and_sampled(
    w0: f64,
    c: &[Complex64],
    multiples: &[u64],
    samples: usize,
) -> (AmplitudeStats, f64, f64) {
    let omegas: Vec<f64> = multiples.iter().map(|&m| w0 * m as f64).collect();
    let ev = Evaluator {
        mean: 0.0,
        coeffs: c,
        omegas: &omegas,
        multiples: Some(multiples),
        fundamental: w0,
    };
    let span = std::f64::consts::TAU / w0;
    let stats = amplitude_stats(
        std::slice::from_ref(&ev),
        &["x".to_string()],
        span,
        vec![None],
    );
    let series = Series::new(&ev);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for j in 0..samples {
        let x = series.eval(span * j as f64 / samples as f64).0;
        lo = lo.min(x);
        hi = hi.max(x);
    }
    (stats.into_iter().next().unwrap(), lo, hi)
}

#[test]
fn two_near_equal_minima_within_one_cluster_are_both_refined() {
    // The compressor of the two-machine preset alone at 99 rpm (1× and 2× of its speed):
    // two minima 0.07 s apart, 0.15 % apart in value, on a grid of 16 points a period, so
    // one run of the grid held both and the search of one found the other's.
    let c = [
        Complex64::new(6.256000358239778e-8, -7.254045007763651e-9),
        Complex64::new(1.643840425679298e-8, -3.9165718274067374e-9),
    ];
    let (stats, lo, hi) = refined_and_sampled(10.367255756846317, &c, &[1, 2], 400_000);
    // The samples fall short of an extreme by at most h²/8 · Σ|c|ω² (h = T/400 000): 1e-18.
    let scale: f64 = c.iter().map(|c| c.norm()).sum();
    assert!(
        stats.min <= lo + 1e-15 * scale && lo - stats.min < 1e-9 * scale,
        "{stats:?} {lo}"
    );
    assert!(
        stats.max >= hi - 1e-15 * scale && stats.max - hi < 1e-9 * scale,
        "{stats:?} {hi}"
    );
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(512))]
    /// A signal of a fundamental and a second or third harmonic of about a quarter of its size
    /// near a symmetric phase (cos θ + r cos 2θ has two minima at cos θ = −1/4r for r > 1/4:
    /// near-equal, a grid step or two apart) reaches its refined
    /// extremes and no sample passes them: the samples over 20 000 points of a period fall
    /// short of an extreme by at most h²/8 · Σ|c_k|ω_k² (h = T/20 000, orders ≤ 3: 1.1e-7 of
    /// Σ|c_k|), so 2e-7 of Σ|c_k| is their allowance.
    #[test]
    fn the_refined_extremes_bound_and_meet_the_samples(
        r in 0.25..0.35f64,
        skew in -0.05..0.05f64,
        flip in proptest::bool::ANY,
        third in proptest::bool::ANY,
        shift in 0.0..std::f64::consts::TAU,
    ) {
        let m: Vec<u64> = vec![1, if third { 3 } else { 2 }];
        // Shifted in time by `shift` radians of the fundamental, off the grid's points.
        let phase = skew + if flip { std::f64::consts::PI } else { 0.0 } + m[1] as f64 * shift;
        let c = [Complex64::from_polar(1.0, shift), Complex64::from_polar(r, phase)];
        let scale = 1.0 + r;
        let (stats, lo, hi) = refined_and_sampled(3.0, &c, &m, 20_000);
        proptest::prop_assert!(stats.max >= hi - 1e-14 * scale, "{:?} below {}", stats, hi);
        proptest::prop_assert!(stats.min <= lo + 1e-14 * scale, "{:?} above {}", stats, lo);
        proptest::prop_assert!(stats.max - hi <= 2e-7 * scale, "{:?} vs {}", stats, hi);
        proptest::prop_assert!(lo - stats.min <= 2e-7 * scale, "{:?} vs {}", stats, lo);
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(256))]
    /// A signal of one harmonic (any amplitude, phase, mean and multiple of the fundamental,
    /// zero harmonics around it, periodic or over a window) is given in closed form, and that
    /// form agrees with the grid and Newton refinement every other signal gets: the extremes to
    /// 1e-14 of the amplitude (both exact to round-off), the times to where the signal reaches
    /// them (the value there within 1e-12 of the amplitude: near an extreme the value moves as
    /// the square of the time's error), each time within the span.
    #[test]
    fn one_harmonic_in_closed_form_agrees_with_the_refinement(
        magnitude_exp in -12.0..3.0f64,
        phase in -std::f64::consts::PI..std::f64::consts::PI,
        mean_ratio in -2.0..2.0f64,
        multiple in 1u64..6,
        periodic in proptest::bool::ANY,
    ) {
        let w0 = 7.3;
        let amplitude = 10f64.powf(magnitude_exp);
        let multiples = [multiple, multiple + 1];
        let c = [Complex64::from_polar(amplitude, phase), Complex64::new(0.0, 0.0)];
        let omegas: Vec<f64> = multiples.iter().map(|&m| w0 * m as f64).collect();
        let ev = Evaluator {
            mean: mean_ratio * amplitude,
            coeffs: &c,
            omegas: &omegas,
            multiples: periodic.then_some(&multiples[..]),
            fundamental: w0,
        };
        // A window (quasi-periodic) of 1.37 fundamental periods, else one period.
        let span = std::f64::consts::TAU / w0 * if periodic { 1.0 } else { 1.37 };
        let closed = one_harmonic_stats(&ev, span, "x").expect("one harmonic");
        let refined = signal_stats(
            &ev,
            grid_moments(&ev, span),
            span,
            &mut GridWork::default(),
            "x".to_string(),
        );
        let tol = Tol::abs(1e-14 * amplitude);
        assert_close("max", closed.max, refined.max, tol);
        assert_close("min", closed.min, refined.min, tol);
        assert_close("½ p-p", closed.half_peak_to_peak, refined.half_peak_to_peak, tol);
        proptest::prop_assert_eq!(closed.rms, refined.rms);
        let series = Series::new(&ev);
        for (t, value) in [(closed.t_max_s, closed.max), (closed.t_min_s, closed.min)] {
            proptest::prop_assert!((0.0..span).contains(&t), "{} outside [0, {})", t, span);
            assert_close("x(t)", series.eval(t).0, value, Tol::abs(1e-12 * amplitude));
        }
    }
}

#[test]
fn two_harmonics_or_a_span_shorter_than_the_period_are_not_in_closed_form() {
    let (c, omegas) = (
        [Complex64::new(1.0, 0.5), Complex64::new(0.1, 0.0)],
        [2.0, 4.0],
    );
    let ev = |coeffs| Evaluator {
        mean: 0.0,
        coeffs,
        omegas: &omegas,
        multiples: None,
        fundamental: 2.0,
    };
    let period = std::f64::consts::TAU / 2.0;
    assert!(one_harmonic_stats(&ev(&c), period, "x").is_none());
    assert!(one_harmonic_stats(&ev(&c[..1]), 0.9 * period, "x").is_none());
    assert!(one_harmonic_stats(&ev(&c[..1]), period, "x").is_some());
}
