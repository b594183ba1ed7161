//! Amplitude statistics of periodic (or quasi-periodic) signals: mean, extrema, RMS.
//!
//! A signal is `mean + Σ Re(c_k e^{iω_k t})` (one DOF of a [`crate::steady_state::SteadyState`]).
//! Its extrema are bracketed on a grid (an inverse FFT when periodic, from
//! [`crate::fourier`]'s plan cache) and refined by Newton's method; the RMS is exact (Parseval).

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// Amplitude statistics of one DOF over the period (or window).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AmplitudeStats {
    /// DOF name.
    pub dof: String,
    /// Mean (m or rad): the static part.
    pub mean: f64,
    /// Minimum over the period (m or rad), located to ~1e-12 relative by Newton refinement.
    pub min: f64,
    /// Maximum over the period (m or rad).
    pub max: f64,
    /// `max(|min|, |max|)` (m or rad).
    pub max_abs: f64,
    /// `(max − min) / 2` (m or rad).
    pub half_peak_to_peak: f64,
    /// Root mean square `√(mean² + Σ |X_k|²/2)` (m or rad): exact over the common period by
    /// orthogonality (Parseval), and the long-time RMS of a quasi-periodic response.
    pub rms: f64,
    /// Time of the minimum (s).
    pub t_min_s: f64,
    /// Time of the maximum (s).
    pub t_max_s: f64,
}

impl AmplitudeStats {
    /// The statistics of this signal plus `other` when their relative phase is free: the parts
    /// of two machines that are not synchronised (docs/theory.md §15.3). For speeds that are not
    /// rational multiples of each other the phases come arbitrarily close to any pair of values
    /// over time (Kronecker's theorem), so the sum comes arbitrarily close to `max + other.max`
    /// and to `min + other.min`; for speeds that are, these are the sum's extremes at the worst
    /// relative phase. The mean square adds the two parts' oscillating mean squares: their cross
    /// terms average to zero over time, or over the relative phase where a frequency is shared.
    /// The times are this signal's: the sum reaches its extremes when `other` is at its own.
    pub fn plus_free_phase(&self, other: &AmplitudeStats) -> AmplitudeStats {
        let mean = self.mean + other.mean;
        let (min, max) = (self.min + other.min, self.max + other.max);
        let oscillating = |s: &AmplitudeStats| (s.rms * s.rms - s.mean * s.mean).max(0.0);
        AmplitudeStats {
            dof: self.dof.clone(),
            mean,
            min,
            max,
            max_abs: min.abs().max(max.abs()),
            half_peak_to_peak: 0.5 * (max - min),
            rms: (mean * mean + oscillating(self) + oscillating(other)).sqrt(),
            t_min_s: self.t_min_s,
            t_max_s: self.t_max_s,
        }
    }
}

/// Largest gap in the multiples of a periodic signal bridged by stepping the rotation `e^{iω0t}`
/// (one complex product per step, about the cost of one `from_polar`'s sine and cosine over 16).
const ROTATION_STEPS_MAX: u64 = 16;

/// Value, first and second time derivative of one DOF at `t` from its harmonics.
pub(crate) struct Evaluator<'a> {
    pub(crate) mean: f64,
    pub(crate) coeffs: &'a [Complex64],
    pub(crate) omegas: &'a [f64],
    pub(crate) multiples: Option<&'a [u64]>,
    pub(crate) fundamental: f64,
}

/// One harmonic of a periodic signal as [`Series::eval`] reaches it: the rotation `e^{iω₀t}`
/// restarted at multiple `reset` (after a gap in the multiples), then stepped `steps` times.
#[derive(Clone, Copy)]
struct Term {
    c: Complex64,
    w: f64,
    w2: f64,
    reset: Option<f64>,
    steps: u64,
}

/// An [`Evaluator`] ready for the many evaluations of the extremum refinement: a periodic
/// signal's harmonics laid out once as [`Term`]s (`ω²` multiplied once, the steps between
/// multiples counted once, and the harmonics whose amplitude is zero — most of them for a DOF
/// that only a short-period load moves — left out, their steps carried to the next).
struct Series<'a> {
    ev: &'a Evaluator<'a>,
    terms: Vec<Term>,
}

impl<'a> Series<'a> {
    fn new(ev: &'a Evaluator<'a>) -> Self {
        let mut terms = Vec::new();
        if let Some(mults) = ev.multiples {
            let (mut m_cur, mut reset, mut steps) = (0u64, None, 0u64);
            for ((c, &w), &m) in ev.coeffs.iter().zip(ev.omegas).zip(mults) {
                if m - m_cur.min(m) > ROTATION_STEPS_MAX {
                    // A gap in the multiples: one direct evaluation instead of stepping, so an
                    // evaluation costs in proportion to the harmonics, not the multiples.
                    (reset, steps) = (Some(m as f64), 0);
                } else {
                    steps += m.saturating_sub(m_cur);
                }
                m_cur = m_cur.max(m);
                if c.re != 0.0 || c.im != 0.0 {
                    let (reset, w2) = (reset.take(), w * w);
                    terms.push(Term {
                        c: *c,
                        w,
                        w2,
                        reset,
                        steps,
                    });
                    steps = 0;
                }
            }
        }
        Series { ev, terms }
    }

    /// Value, first and second time derivative at `t`: the sums of `Re(c_k e^{iω_k t})` and its
    /// derivatives, in the order of the harmonics (a periodic signal's rotations by steps of
    /// `e^{iω₀t}`; the same products whether or not the zero harmonics are left out).
    fn eval(&self, t: f64) -> (f64, f64, f64) {
        let ev = self.ev;
        let (mut x, mut v, mut a) = (ev.mean, 0.0, 0.0);
        if ev.multiples.is_some() {
            let step = Complex64::from_polar(1.0, ev.fundamental * t);
            let mut rot = Complex64::new(1.0, 0.0);
            for term in &self.terms {
                if let Some(m) = term.reset {
                    rot = Complex64::from_polar(1.0, ev.fundamental * t * m);
                }
                for _ in 0..term.steps {
                    rot *= step;
                }
                let e = term.c * rot;
                x += e.re;
                v -= term.w * e.im;
                a -= term.w2 * e.re;
            }
        } else {
            for (c, &w) in ev.coeffs.iter().zip(ev.omegas) {
                let e = c * Complex64::from_polar(1.0, w * t);
                x += e.re;
                v -= w * e.im;
                a -= w * w * e.re;
            }
        }
        (x, v, a)
    }
}

/// The FFT size of a periodic grid of about `n` points: the power of two nearest to `n` by ratio
/// (within a factor √2 either way), the length the solver's radix-4 FFT takes directly
/// ([`crate::fourier`]). Any size gives exact samples (each harmonic goes to bin `m mod size`), and
/// the extrema are refined from whatever grid is used; the size only trades grid cost against
/// clusters to refine.
fn grid_fft_size(n: usize) -> usize {
    let up = n.max(1).next_power_of_two();
    if up as f64 > std::f64::consts::SQRT_2 * n as f64 {
        up / 2
    } else {
        up
    }
}

/// Most grid points per period of the highest harmonic used to bracket extrema before refining
/// them, before rounding to a power of two (finer grids gain nothing: the refinement is exact).
const GRID_POINTS_PER_SHORTEST_PERIOD: usize = 8;

/// The bound on a grid's shortfall below the true extremum is kept at or below this fraction of
/// the signal's oscillating RMS when choosing the grid (dimensionless). Smaller means a finer grid
/// and fewer clusters to refine; 2 % keeps both cheap.
const GRID_SHORTFALL_FRACTION: f64 = 0.02;
/// Fewest grid points over a period or window.
const MIN_GRID: usize = 16;
/// Most grid points over a period (FFT) or a window (direct sums).
const MAX_GRID: usize = 1 << 17;
/// Most grid points × harmonics of a quasi-periodic signal's grid (direct sums, one complex
/// product each): 2²⁴ products take about 0.05 s per DOF on the reference machine (measured in
/// a release build, BENCHMARKS.md "Limits"), so a 6-DOF block stays well under a second.
const QUASI_GRID_WORK: usize = 1 << 22;
/// Most clusters refined per extremum (each costs a few evaluations).
const MAX_CLUSTERS: usize = 64;
/// Relative size of a Newton step's predicted gain below which an extremum's value is converged:
/// a few units of f64 round-off (2.2e-16) in the sum of harmonics.
const VALUE_ROUND_OFF: f64 = 1e-15;

/// Reused buffers of the amplitude statistics.
#[derive(Default)]
struct GridWork {
    buf: Vec<Complex64>,
    grid: Vec<f64>,
    grid_b: Vec<f64>,
    refine: RefineWork,
}

/// Reused buffers of [`refine_extremum`]: the grid's clusters and the parts of a cluster's
/// search interval still to search.
#[derive(Default)]
struct RefineWork {
    clusters: Vec<(f64, usize, usize, usize)>,
    pending: Vec<(f64, f64, f64)>,
}

/// The [`AmplitudeStats`] of every signal of `evaluators` over `[0, span)`, named `names` (one
/// per signal), those `stats` gives already as given; the method is described at
/// [`crate::steady_state::SteadyState::amplitudes`].
pub(crate) fn amplitude_stats(
    evaluators: &[Evaluator<'_>],
    names: &[String],
    span: f64,
    mut given: Vec<Option<AmplitudeStats>>,
) -> Vec<AmplitudeStats> {
    let mut moments = Vec::with_capacity(evaluators.len());
    for (d, ev) in evaluators.iter().enumerate() {
        if given[d].is_none() {
            given[d] = one_harmonic_stats(ev, span, &names[d]);
        }
        // A signal given or in closed form needs no grid.
        moments.push(given[d].is_none().then(|| grid_moments(ev, span)).flatten());
    }
    let mut work = GridWork::default();
    let mut stats = Vec::with_capacity(evaluators.len());
    let mut d = 0;
    while d < evaluators.len() {
        if let Some(s) = given[d].take() {
            stats.push(s);
            d += 1;
            continue;
        }
        let name = |d: usize| names[d].clone();
        // Two periodic signals share one complex inverse FFT (the second as the imaginary
        // part): half the transforms of one per DOF.
        if let (Some(ma), Some(Some(mb))) = (moments[d], moments.get(d + 1).copied()) {
            let (a, b) = (&evaluators[d], &evaluators[d + 1]);
            if let (Some(na), Some(nb)) = (periodic_grid_len(a, ma), periodic_grid_len(b, mb)) {
                let n = na.max(nb);
                periodic_grids(a, Some(b), n, &mut work);
                let h = span / n as f64;
                let refine = &mut work.refine;
                stats.push(stats_on_grid(
                    a,
                    Some(ma),
                    &work.grid,
                    h,
                    span,
                    name(d),
                    refine,
                ));
                stats.push(stats_on_grid(
                    b,
                    Some(mb),
                    &work.grid_b,
                    h,
                    span,
                    name(d + 1),
                    refine,
                ));
                d += 2;
                continue;
            }
        }
        stats.push(signal_stats(
            &evaluators[d],
            moments[d],
            span,
            &mut work,
            name(d),
        ));
        d += 1;
    }
    stats
}

/// The statistics of a signal of one harmonic that moves, `mean + |c| cos(ωt + arg c)`, over a
/// span of at least its period, in closed form: the extremes `mean ± |c|` at `ωt ≡ −arg c` and
/// half a period later (a machine's unbalance alone); `None` for any other signal.
fn one_harmonic_stats(ev: &Evaluator<'_>, span: f64, name: &str) -> Option<AmplitudeStats> {
    let mut moving = ev
        .coeffs
        .iter()
        .zip(ev.omegas)
        .filter(|(c, _)| c.re != 0.0 || c.im != 0.0);
    let (c, &w) = moving.next()?;
    // A periodic signal's span is a whole number of the harmonic's periods, to round-off.
    let turns = w * span / std::f64::consts::TAU;
    if moving.next().is_some() || turns.is_nan() || turns < 1.0 - 1e-12 {
        return None;
    }
    let (amplitude, period) = (c.norm(), std::f64::consts::TAU / w);
    let (mean, t_max) = (ev.mean, (-c.arg() / w).rem_euclid(period));
    let (max, min) = (mean + amplitude, mean - amplitude);
    (amplitude.is_finite() && max.is_finite() && min.is_finite()).then(|| AmplitudeStats {
        dof: name.to_string(),
        mean,
        min,
        max,
        max_abs: max.abs().max(min.abs()),
        half_peak_to_peak: amplitude,
        rms: rms(mean, ev.coeffs),
        t_min_s: (t_max + period / 2.0).rem_euclid(period),
        t_max_s: t_max,
    })
}

/// What sets a signal's grid, in scaled form so that nothing overflows or underflows (a
/// response of 1e-20 m at ω = 1e-100 rad/s has `|X| ω² = 1e-220`, of 1e200 m a square of 1e400):
/// amplitudes relative to the largest, `ĉ_k = c_k / c_max`, and frequencies relative to the span,
/// `ω̂_k = ω_k · span`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Moments {
    /// The oscillating mean square relative to `c_max²`, `Σ|ĉ_k|²/2`.
    osc_ms: f64,
    /// `Σ|ĉ_k| ω̂_k²`: the bound on `|x''|` times `span² / c_max`.
    m2: f64,
    /// `Σ|ĉ_k|`, `Σ|ĉ_k| ω̂_k` and `Σ|ĉ_k| ω̂_k³`: the bounds on `|x − mean|`, `|x'|` and `|x'''|`
    /// in the same scaling (for the round-off of an evaluation and a cluster's bound in
    /// [`refine_extremum`]).
    m0: f64,
    m1: f64,
    m3: f64,
    /// The largest `|c_k|` (m or rad).
    c_max: f64,
}

/// The [`Moments`] of a signal; `None` for a signal that does not move (or an empty span).
fn grid_moments(ev: &Evaluator<'_>, span: f64) -> Option<Moments> {
    let c_max = ev
        .coeffs
        .iter()
        .map(|c| c.re.abs().max(c.im.abs()))
        .fold(0.0, f64::max);
    if !(c_max > 0.0 && c_max.is_finite() && span > 0.0 && span.is_finite()) {
        return None;
    }
    // |ĉ| as √(re² + im²), not `norm` (hypot, several times slower): scaled, its square cannot
    // overflow, and a term whose square underflows is negligible beside the largest.
    let scaled = |c: &Complex64| (c / c_max).norm_sqr();
    let osc_ms: f64 = ev.coeffs.iter().map(scaled).sum::<f64>() / 2.0;
    let (mut m0, mut m1, mut m2, mut m3) = (0.0, 0.0, 0.0, 0.0);
    for (c, w) in ev.coeffs.iter().zip(ev.omegas) {
        let a = scaled(c).sqrt();
        let w = w * span;
        m0 += a;
        m1 += a * w;
        m2 += a * w * w;
        m3 += a * w * w * w;
    }
    (osc_ms > 0.0 && m2 > 0.0).then_some(Moments {
        osc_ms,
        m2,
        c_max,
        m0,
        m1,
        m3,
    })
}

/// The RMS `√(mean² + Σ|c_k|²/2)`, scaled by the largest magnitude so that it neither overflows
/// (amplitudes above ~1e154) nor underflows.
fn rms(mean: f64, coeffs: &[Complex64]) -> f64 {
    let s = coeffs
        .iter()
        .map(|c| c.re.abs().max(c.im.abs()))
        .fold(mean.abs(), f64::max);
    if s == 0.0 || !s.is_finite() {
        return s;
    }
    let m = mean / s;
    s * (m * m + coeffs.iter().map(|c| (c / s).norm_sqr()).sum::<f64>() / 2.0).sqrt()
}

/// Grid points over the span that keep a grid value's shortfall below a nearby extremum within
/// [`GRID_SHORTFALL_FRACTION`] of the oscillating RMS (`h²/8 · m2 ≤ fraction · RMS`; in the
/// scaled [`Moments`], `n = √(m̂2 / (8 · fraction · √osĉ))`).
fn target_grid_len(mo: Moments) -> usize {
    let n = (mo.m2 / (8.0 * GRID_SHORTFALL_FRACTION * mo.osc_ms.sqrt())).sqrt();
    n.ceil().min(MAX_GRID as f64) as usize
}

/// The FFT size of a periodic signal's grid, from its [`grid_moments`]; `None` when it is not
/// periodic.
fn periodic_grid_len(ev: &Evaluator<'_>, mo: Moments) -> Option<usize> {
    let mults = ev.multiples?;
    let k_max = *mults.last().unwrap_or(&1) as usize;
    Some(grid_fft_size(
        target_grid_len(mo)
            .min(GRID_POINTS_PER_SHORTEST_PERIOD * k_max)
            .clamp(MIN_GRID, MAX_GRID),
    ))
}

/// Add `scale · x` to the `n`-bin spectrum `buf` of the periodic signal `x` (mean in bin 0, each
/// harmonic split between bins `m` and `n − m`), so an inverse FFT gives `scale · x(j span/n)`.
fn add_spectrum(ev: &Evaluator<'_>, scale: Complex64, buf: &mut [Complex64]) {
    let n = buf.len();
    buf[0] += scale * ev.mean;
    for (c, &m) in ev.coeffs.iter().zip(ev.multiples.unwrap_or(&[])) {
        let m = (m % n as u64) as usize;
        let half = c * 0.5;
        buf[m] += scale * half;
        buf[(n - m) % n] += scale * half.conj();
    }
}

/// The inverse FFT of `buf` in place.
fn inverse_fft_in_place(work: &mut GridWork) {
    crate::fft::inverse(work.buf.len()).process(&mut work.buf);
}

/// The `n`-point grid of the real periodic signal `a` into `work.grid`, and of `b`, if given,
/// into `work.grid_b`, from one inverse FFT of `X_a + i X_b`: its real part is `a`, its imaginary
/// part `b`.
fn periodic_grids(a: &Evaluator<'_>, b: Option<&Evaluator<'_>>, n: usize, work: &mut GridWork) {
    work.buf.clear();
    work.buf.resize(n, Complex64::new(0.0, 0.0));
    add_spectrum(a, Complex64::new(1.0, 0.0), &mut work.buf);
    if let Some(b) = b {
        add_spectrum(b, Complex64::new(0.0, 1.0), &mut work.buf);
    }
    inverse_fft_in_place(work);
    work.grid.clear();
    work.grid.extend(work.buf.iter().map(|c| c.re));
    if b.is_some() {
        work.grid_b.clear();
        work.grid_b.extend(work.buf.iter().map(|c| c.im));
    }
}

/// Statistics of one signal `mean + Σ Re(c_k e^{iω_k t})` over `[0, span)`, whose
/// [`grid_moments`] are `moments`.
fn signal_stats(
    ev: &Evaluator<'_>,
    moments: Option<Moments>,
    span: f64,
    work: &mut GridWork,
    name: String,
) -> AmplitudeStats {
    let Some(mo) = moments else {
        return stats_on_grid(ev, None, &[], 0.0, span, name, &mut work.refine);
    };
    let (h, grid): (f64, &[f64]) = match periodic_grid_len(ev, mo) {
        Some(n) => {
            periodic_grids(ev, None, n, work);
            (span / n as f64, &work.grid)
        }
        None => {
            // Direct sums cost grid points × harmonics: bounded by QUASI_GRID_WORK (a coarser
            // grid only means more clusters to refine, not a less exact extremum within them).
            let n = target_grid_len(mo)
                .min(QUASI_GRID_WORK / ev.coeffs.len().max(1))
                .clamp(MIN_GRID, MAX_GRID);
            let dt = span / (n - 1) as f64;
            work.grid.clear();
            work.grid.resize(n, ev.mean);
            for (c, &w) in ev.coeffs.iter().zip(ev.omegas) {
                let step = Complex64::from_polar(1.0, w * dt);
                let mut rot = Complex64::new(1.0, 0.0);
                for (j, g) in work.grid.iter_mut().enumerate() {
                    if j % 64 == 0 {
                        // Re-anchor the recurrence to keep round-off at the 1e-15 level.
                        rot = Complex64::from_polar(1.0, w * j as f64 * dt);
                    }
                    *g += (c * rot).re;
                    rot *= step;
                }
            }
            (dt, &work.grid)
        }
    };
    stats_on_grid(ev, moments, grid, h, span, name, &mut work.refine)
}

/// The statistics of a signal from its samples `grid[j] = x(j h)` (periodic when the evaluator
/// has multiples), extrema refined; `moments` are its [`grid_moments`], `None` when it does not
/// move (the grid is then not read).
fn stats_on_grid(
    ev: &Evaluator<'_>,
    moments: Option<Moments>,
    grid: &[f64],
    h: f64,
    span: f64,
    name: String,
    work: &mut RefineWork,
) -> AmplitudeStats {
    let mean = ev.mean;
    let rms = rms(mean, ev.coeffs);
    let Some(mo) = moments.filter(|_| !grid.is_empty()) else {
        return AmplitudeStats {
            dof: name,
            mean,
            min: mean,
            max: mean,
            max_abs: mean.abs(),
            half_peak_to_peak: 0.0,
            rms,
            t_min_s: 0.0,
            t_max_s: 0.0,
        };
    };
    let series = Series::new(ev);
    let (t_max, max) = refine_extremum(&series, grid, (h, span), mo, 1.0, work);
    let (t_min, min_neg) = refine_extremum(&series, grid, (h, span), mo, -1.0, work);
    let min = -min_neg;
    AmplitudeStats {
        dof: name,
        mean,
        min,
        max,
        max_abs: max.abs().max(min.abs()),
        half_peak_to_peak: (max - min) / 2.0,
        rms,
        t_min_s: t_min,
        t_max_s: t_max,
    }
}

/// Relative round-off allowed for in an evaluation's value and derivatives, against the sums of
/// magnitudes they are made of (dimensionless): 72 harmonics by stepped rotations are a few
/// 1e-14; ten times more keeps [`cluster_bound`] a bound.
const EVAL_ROUND_OFF: f64 = 1e-12;

/// An upper bound of `x` within `reach` (s) of a time where the evaluation gave `x`, `v`, `a`
/// (value, first and second derivative; all of one sign, `mo` the signal's [`grid_moments`] and
/// `mean` its mean): for `|s| ≤ S`, `x(t + s) ≤ x + v s + q s²` with `q = a/2 + B₃ S/6` and
/// `B₃ = Σ|c_k| ω_k³ ≥ |x'''|`, whose largest value over `|s| ≤ S` is `v²/(−4q)` above `x` when
/// `q < 0` and its vertex `|v|/(−2q)` is within `S`, else `|v| S + q S²`; plus the evaluation's
/// round-off. Anything not finite compares as not below a value (no cluster is then left).
fn cluster_bound(mean: f64, mo: Moments, span: f64, x: f64, v: f64, a: f64, reach: f64) -> f64 {
    let r = reach / span;
    let q = 0.5 * a + mo.c_max * mo.m3 * (r * r * r) / 6.0 / (reach * reach);
    // The parabola's vertex, where it lies within the reach; else its value at the reach's end.
    let gain = if q < 0.0 && v.abs() <= -2.0 * q * reach {
        v * v / (-4.0 * q)
    } else {
        (v.abs() + q * reach) * reach
    };
    let bound = x + gain + round_off(mean, mo, span, reach);
    if bound.is_nan() {
        f64::INFINITY
    } else {
        bound
    }
}

/// The round-off of an evaluation and of Taylor's bound over `reach` (s) of a signal of mean
/// `mean` and [`grid_moments`] `mo` over `span`.
fn round_off(mean: f64, mo: Moments, span: f64, reach: f64) -> f64 {
    let r = reach / span;
    EVAL_ROUND_OFF * (mean.abs() + mo.c_max * (mo.m0 + r * (mo.m1 + r * mo.m2)))
}

/// Most evaluations of one extremum's refinement: the bound of a pathological signal's cost (a
/// refinement of a few clusters takes a few tens).
const MAX_EVALUATIONS: usize = 400;

/// What a [`newton_search`] found.
struct Searched {
    /// The best `(t, sign · x)` it evaluated.
    best: (f64, f64),
    /// Its evaluations.
    evaluations: usize,
    /// `None`: nothing in the interval beats the best known (Taylor's bound); else where the
    /// search stopped, `(t, x, v, a)` (sign applied), the rest of the interval not yet covered.
    open: Option<(f64, f64, f64, f64)>,
}

/// Newton's method for the largest `sign · x` within `[lo, hi]` from `t0`, at most 12 steps
/// bounded by the grid step `h` (`shortfall`: the grid's, for the convergence test), beside the
/// best value known so far `known`.
fn newton_search(
    series: &Series<'_>,
    mo: Moments,
    span: f64,
    (h, shortfall, sign): (f64, f64, f64),
    (lo, hi): (f64, f64),
    t0: f64,
    known: f64,
) -> Searched {
    let mut out = Searched {
        best: (t0, f64::NEG_INFINITY),
        evaluations: 0,
        open: None,
    };
    let mut t = t0;
    for _ in 0..12 {
        let (x, v, a) = series.eval(t);
        let (x, v, a) = (sign * x, sign * v, sign * a);
        out.evaluations += 1;
        out.open = Some((t, x, v, a));
        if x > out.best.1 {
            out.best = (t, x);
        }
        let best = out.best.1.max(known);
        if cluster_bound(series.ev.mean, mo, span, x, v, a, (t - lo).max(hi - t)) <= best {
            out.open = None;
            break;
        }
        let step = if a < 0.0 {
            -v / a
        } else {
            0.25 * h * v.signum()
        };
        // Near the peak a Newton step gains about v²/(2|a|): once that is below round-off of
        // the value, further steps cannot change it (the time is then known to ~1e-8 of the
        // span, far inside what any output needs).
        if a < 0.0 && 0.5 * v * step <= VALUE_ROUND_OFF * (x.abs() + shortfall) {
            break;
        }
        let t_new = (t + step.clamp(-h, h)).clamp(lo, hi);
        if (t_new - t).abs() <= 1e-13 * span {
            break;
        }
        t = t_new;
    }
    out
}

/// Refine the largest value of `sign · x(t)` from grid samples `grid[j] = x(j h)`; returns
/// `(t, sign · x)`. `mo` are the signal's [`grid_moments`].
///
/// A true maximum at `t*` has a grid point within `h/2`, whose value is at least
/// `x(t*) − shortfall` (`shortfall = h²/8 · max|x''|`); so only clusters of consecutive grid
/// values within `shortfall` of the grid maximum can hold it, and a cluster whose best value plus
/// `shortfall` does not beat the best refined value so far is skipped (branch and bound). Once
/// a cluster has been evaluated at `t`, Taylor's bound with `|x'''| ≤ Σ|c_k| ω_k³` caps
/// everything within its search interval (`cluster_bound`); when that cap does not beat the best
/// value found either, the cluster is left: near-equal peaks (a response dominated by one
/// harmonic has as many as its order) cost one evaluation each instead of a full refinement.
/// A cluster may hold two peaks (near-equal ones a grid step or two apart, with a shallow dip
/// between them that the grid does not show): a Newton search finds one, so what its peak's
/// Taylor bound does not cover of the interval is searched again, and an interval that a search
/// cannot reduce is halved, until every part is covered; the result is the largest value to the
/// round-off of an evaluation and Newton's convergence test (`VALUE_ROUND_OFF`).
fn refine_extremum(
    series: &Series<'_>,
    grid: &[f64],
    (h, span): (f64, f64),
    mo: Moments,
    sign: f64,
    work: &mut RefineWork,
) -> (f64, f64) {
    let shortfall = (h / span) * (h / span) / 8.0 * mo.m2 * mo.c_max;
    let periodic = series.ev.multiples.is_some();
    let n = grid.len();
    let g = |j: usize| sign * grid[j];
    let (mut j_best, mut v_best) = (0usize, f64::NEG_INFINITY);
    for j in 0..n {
        if g(j) > v_best {
            v_best = g(j);
            j_best = j;
        }
    }
    let mut best = (j_best as f64 * h, v_best);
    if n < 3 {
        return best;
    }
    let threshold = v_best - shortfall;
    // Clusters: runs of consecutive grid points at or above the threshold, as
    // (best value, best index, first index, last index); a run may wrap when periodic.
    let clusters = &mut work.clusters;
    clusters.clear();
    let start = if periodic {
        // Start scanning just after a point below the threshold so no run is split.
        (0..n).find(|&j| g(j) < threshold).map_or(0, |j| j + 1)
    } else {
        0
    };
    // `start + j` wrapped into 0..n (start ≤ n, j < n): a subtraction, not a division per point.
    let at = |j: usize| {
        let i = start + j;
        if i >= n {
            i - n
        } else {
            i
        }
    };
    let mut j = 0;
    while j < n {
        let idx = at(j);
        if g(idx) >= threshold {
            let first = idx;
            let (mut bv, mut bi, mut last) = (g(idx), idx, idx);
            j += 1;
            while j < n && g(at(j)) >= threshold {
                let k = at(j);
                if g(k) > bv {
                    bv = g(k);
                    bi = k;
                }
                last = k;
                j += 1;
            }
            clusters.push((bv, bi, first, last));
        } else {
            j += 1;
        }
    }
    let mut evaluations = 0;
    // The parts of a cluster's search interval still to search (one buffer for every cluster).
    let pending = &mut work.pending;
    // Best first, ties in the order found, at most MAX_CLUSTERS: each the largest of those left
    // (a selection, not a sort: a sort cost four allocations a call, and the first cluster that
    // cannot beat the best ends the search, so few are ever selected).
    for _ in 0..clusters.len().min(MAX_CLUSTERS) {
        let mut k = 0;
        for i in 1..clusters.len() {
            if clusters[i].0 > clusters[k].0 {
                k = i;
            }
        }
        let (bv, bi, first, last) = clusters.remove(k);
        // The grid's values are finite, so every cluster left is at most as good as this one.
        if bv + shortfall <= best.1 {
            break;
        }
        // Search interval: the cluster widened by one step (unwrapped times when periodic).
        let t_first = first as f64 * h;
        let mut t_last = last as f64 * h;
        if t_last < t_first {
            t_last += span;
        }
        let mut t_b = bi as f64 * h;
        if t_b < t_first {
            t_b += span;
        }
        let (lo, hi) = if periodic {
            (t_first - h, t_last + h)
        } else {
            ((t_first - h).max(0.0), (t_last + h).min(span))
        };
        // Start at the vertex of the parabola through the best point and its neighbours.
        let mut t = t_b;
        let (l, r) = if periodic {
            (Some((bi + n - 1) % n), Some((bi + 1) % n))
        } else {
            (bi.checked_sub(1), (bi + 1 < n).then_some(bi + 1))
        };
        if let (Some(l), Some(r)) = (l, r) {
            let denom = g(l) - 2.0 * g(bi) + g(r);
            if denom < 0.0 {
                t += (0.5 * h * (g(l) - g(r)) / denom).clamp(-h, h);
            }
        }
        // The parts of the search interval not yet shown to hold nothing above the best: a
        // cluster may hold several peaks (two near-equal ones within a grid step or two), and a
        // Newton search finds one of them.
        pending.clear();
        pending.push((lo, hi, t.clamp(lo, hi)));
        while let Some((lo, hi, t0)) = pending.pop() {
            if evaluations >= MAX_EVALUATIONS {
                break;
            }
            let searched =
                newton_search(series, mo, span, (h, shortfall, sign), (lo, hi), t0, best.1);
            evaluations += searched.evaluations;
            if searched.best.1 > best.1 {
                best = searched.best;
            }
            let Some((t, x, v, a)) = searched.open else {
                continue;
            };
            // Around a converged peak Taylor's bound covers |s| ≤ R = 2.5|x''|/B₃ (there
            // `q = a/2 + B₃R/6 = a/12 < 0`, and v ≈ 0 gains 3v²/|a|); what is left of the
            // interval is searched again from its middle, and an interval the search cannot
            // reduce is halved.
            let b3 = mo.c_max * mo.m3 / (span * span * span);
            let mut reach = if a < 0.0 && b3 > 0.0 {
                (-2.5 * a / b3).min(hi - lo)
            } else {
                0.0
            };
            // Within the round-off of the value and Newton's convergence test: nothing there can
            // beat the best by more than the refinement resolves anyway.
            let slack = round_off(series.ev.mean, mo, span, reach)
                + VALUE_ROUND_OFF * (x.abs() + shortfall);
            if reach > 0.0
                && cluster_bound(series.ev.mean, mo, span, x, v, a, reach) > best.1 + slack
            {
                reach = 0.0;
            }
            let min_width = 1e-12 * span;
            let (left, right) = if reach > 0.0 {
                ((lo, t - reach), (t + reach, hi))
            } else {
                let mid = 0.5 * (lo + hi);
                ((lo, mid), (mid, hi))
            };
            for (a, b) in [left, right] {
                if b - a > min_width {
                    pending.push((a, b, 0.5 * (a + b)));
                }
            }
        }
    }
    if periodic {
        best.0 = best.0.rem_euclid(span);
    }
    best
}

#[cfg(test)]
#[path = "signal_tests.rs"]
mod tests;
