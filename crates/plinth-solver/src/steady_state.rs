//! The periodic steady state: static part, one complex solve per distinct harmonic, common period,
//! time history, and the response mapped to points.
//!
//! Seed Eqs. 8–13: with the load written as a Fourier series, the steady state of
//! `M x'' + C x' + K x = F(t)` is `x(t) = A0 + Σ Re(X_k e^{iω_k t})` where `K A0 = F0` (the mean
//! load) and `(K − ω_k² M + iω_k C) X_k = F_k` for every distinct load frequency ω_k. Eq. 13 writes
//! the same solve as a real 2n×2n system in the cosine and sine coefficients; the n×n complex form
//! used here is equivalent (`X = A − iB`) and half the size. Frequency-dependent supports supply
//! `Z(ω)` directly through [`DynamicStiffness`].
//!
//! The solves use the LU of `crate::complex_lu`; the amplitude statistics of the response are
//! computed by [`crate::signal`].

use crate::complex_lu::{inverse_norm1, lu_factor, lu_solve, norm1};
use crate::error::{InputProblem, SolveError};
use crate::fourier::{common_fundamental, load_spectrum, LoadSpectrum};
use crate::harmonic_solves::{solve_harmonics, Filler};
use crate::load::LoadComponent;
use crate::range::{self, OutOfRange, Quantity};
use crate::signal::{amplitude_stats, AmplitudeStats, Evaluator};
use crate::system::{DynamicStiffness, LinearSystem};
use crate::warning::Warning;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use serde::Serialize;
use std::f64::consts::TAU;

/// Reciprocal condition number (1-norm) below which a matrix is singular to working precision
/// (the LAPACK `xGECON`/`xGESVX` convention: `rcond < ε`).
pub const SINGULAR_RCOND: f64 = f64::EPSILON;

/// Largest multiple of the common fundamental kept as "periodic": beyond it (a common period of
/// more than 2²⁴ ≈ 16.8 million cycles of the fundamental) the response is described over a
/// window as if quasi-periodic, with a warning that says so. Nothing in the periodic path costs
/// in proportion to the multiple (the grids are FFTs of at most 2¹⁷ points, harmonic `m` in bin
/// `m mod n`; the extremum refinement evaluates `e^{i m ω0 t}` directly), so the cap only keeps
/// the multiples exact integers far below 2⁵³ with room for `m · ω0 · t`. It was 8192, which
/// made a table of 16 386 samples (8193 harmonics) or loads at 1 and 9000 rad/s quasi-periodic,
/// 5 s to 85 s of direct sums (issue 12).
pub const MAX_PERIODIC_MULTIPLE: u64 = 1 << 24;

/// Most distinct harmonics of a quasi-periodic response. Its statistics are direct sums (no FFT
/// applies to a window that is not a period), each extremum refinement evaluates every harmonic:
/// measured on the 1.5 m block with its 15 output points (release build, this machine),
/// `plinth amplitudes` takes 0.35 s with 512 harmonics, 1.4 s with 2048 and 6.6 s with 8192.
/// A periodic response has no such limit (its grids are FFTs).
pub const QUASI_MAX_HARMONICS: usize = 2048;

/// Up to this many harmonics a time history is summed directly; above it an inverse FFT is
/// faster. Measured (BENCHMARKS.md, "Solver"): 1024 points, 3 harmonics on 3 DOFs: direct 13 µs,
/// FFT 18 µs; 72 harmonics on 6 DOFs: direct 513 µs, FFT 39 µs; the costs per DOF are about
/// 1.4 ns × points × harmonics (direct) and 6 ns × points (FFT), which cross at 4 to 5 harmonics.
pub const DIRECT_SUM_MAX_HARMONICS: usize = 4;

/// Iteration cap of the eigen-decomposition of KᵀK that diagnoses a singular K (docs/theory.md
/// §5.3): nalgebra's implicit symmetric QR steps converge in a few per eigenvalue (Golub & Van
/// Loan, *Matrix Computations*, 4th ed., §8.3); 1000 is far above that for the solver's sizes and
/// bounds a pathological input.
const EIGEN_MAX_ITERATIONS: usize = 1000;

/// Options of a steady-state solve. There is no `Default`: the caller decides;
/// [`SteadyStateOptions::standard`] gives documented sensible values.
#[derive(Clone, Debug, PartialEq)]
pub struct SteadyStateOptions {
    /// Keep at most this many harmonics of each table (`None`: all the table supports, ⌊N/2⌋).
    pub max_table_harmonics: Option<usize>,
    /// Harmonics whose frequencies agree within this relative difference are merged (dimensionless).
    pub merge_rel_tol: f64,
    /// Two periods are rational multiples when their ratio matches `p/q` within this relative
    /// difference (dimensionless).
    pub commensurate_rel_tol: f64,
    /// Largest denominator `q` accepted in a period ratio `p/q` (dimensionless).
    pub max_period_denominator: u64,
    /// Time window (s) over which a quasi-periodic (or purely static) response is described;
    /// `None`: 20 times the longest component period (1 s for a static load).
    pub window_s: Option<f64>,
    /// Estimate the condition number of every harmonic solve (costs about one more solve per
    /// harmonic; needed for ill-conditioning warnings and to detect numerically singular solves).
    pub check_conditioning: bool,
    /// Warn when a solve's reciprocal condition number (1-norm) is below this (dimensionless).
    pub ill_conditioning_rcond: f64,
}

impl SteadyStateOptions {
    /// Sensible values: every table harmonic kept, frequencies merged and periods matched within
    /// 1e-9 relative, period denominators up to 10 000, the default window, conditioning checked,
    /// a warning below rcond 1e-8 (a solve then loses about 8 of its 16 significant digits).
    pub fn standard() -> Self {
        Self {
            max_table_harmonics: None,
            merge_rel_tol: 1e-9,
            commensurate_rel_tol: 1e-9,
            max_period_denominator: 10_000,
            window_s: None,
            check_conditioning: true,
            ill_conditioning_rcond: 1e-8,
        }
    }
}

/// Whether the response repeats.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PeriodKind {
    /// All component periods are rational multiples: the response repeats with the common period.
    Periodic,
    /// Some periods are incommensurate: the response never exactly repeats; it is described over a
    /// window.
    QuasiPeriodic,
    /// No periodic component: the response is constant.
    Static,
}

/// The time span over which the response is described.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CommonPeriod {
    /// Length (s): the common period (least common multiple of the component periods) when
    /// periodic, else the window.
    pub period_s: f64,
    /// Periodic, quasi-periodic or static.
    pub kind: PeriodKind,
    /// `2π / period_s` when periodic (rad/s).
    pub fundamental_omega_rad_s: Option<f64>,
}

/// The response to one distinct load frequency.
#[derive(Clone, Debug, PartialEq)]
pub struct HarmonicResponse {
    /// Circular frequency (rad/s), > 0.
    pub omega_rad_s: f64,
    /// `omega_rad_s = multiple · fundamental` when the response is periodic.
    pub multiple: Option<u64>,
    /// Complex amplitude per DOF (m or rad): `x(t) ∋ Re(response · e^{iωt})`.
    pub response: DVector<Complex64>,
    /// Reciprocal condition number (1-norm) of `Z(ω)` when checked (dimensionless).
    pub rcond: Option<f64>,
}

/// The periodic steady state `x(t) = static_response + Σ Re(X_k e^{iω_k t})`.
#[derive(Clone, Debug, PartialEq)]
pub struct SteadyState {
    /// One name per DOF (or per output row after [`SteadyState::map`]).
    pub dof_names: Vec<String>,
    /// Static part `A0 = K⁻¹ F0` (m or rad).
    pub static_response: DVector<f64>,
    /// Distinct harmonics in increasing frequency.
    pub harmonics: Vec<HarmonicResponse>,
    /// Common period or window.
    pub period: CommonPeriod,
    /// Warnings (quasi-periodic load, ill-conditioned solves).
    pub warnings: Vec<Warning>,
}

/// Samples of the response over the period (or window).
#[derive(Clone, Debug, PartialEq)]
pub struct TimeHistory {
    /// Sample times (s): `t_j = j · period / n`, `j = 0 … n−1` (the closing point `t = period` is
    /// not repeated).
    pub t_s: Vec<f64>,
    /// DOF names, one per series.
    pub dof_names: Vec<String>,
    /// `values[d][j]` is DOF `d` at `t_s[j]` (m or rad).
    pub values: Vec<Vec<f64>>,
}

/// Where the dynamic stiffness comes from.
#[derive(Clone, Copy)]
pub enum Stiffness<'a> {
    /// `K − ω²M + iωC` of constant matrices (fast path: no allocation per frequency).
    Linear(&'a LinearSystem),
    /// Any `Z(ω)`, e.g. frequency-dependent pile impedances.
    Dynamic(&'a dyn DynamicStiffness),
}

impl Stiffness<'_> {
    fn n_dof(&self) -> usize {
        match self {
            Stiffness::Linear(s) => s.n_dof(),
            Stiffness::Dynamic(z) => z.n_dof(),
        }
    }
}

/// Steady state of any `Z(ω)` under the given loads; DOFs are named `x1 … xn`.
pub fn steady_state(
    z: &dyn DynamicStiffness,
    loads: &[LoadComponent],
    options: &SteadyStateOptions,
) -> Result<SteadyState, SolveError> {
    let names: Vec<String> = (1..=z.n_dof()).map(|i| format!("x{i}")).collect();
    let spectrum = load_spectrum(
        loads,
        z.n_dof(),
        options.max_table_harmonics,
        options.merge_rel_tol,
    )?;
    solve_spectrum(Stiffness::Dynamic(z), &names, &spectrum, options)
}

/// Steady state of a constant-matrix system under the given loads, with its DOF names (fast path).
pub fn steady_state_linear(
    system: &LinearSystem,
    loads: &[LoadComponent],
    options: &SteadyStateOptions,
) -> Result<SteadyState, SolveError> {
    let spectrum = load_spectrum(
        loads,
        system.n_dof(),
        options.max_table_harmonics,
        options.merge_rel_tol,
    )?;
    solve_spectrum(
        Stiffness::Linear(system),
        &system.dof_names,
        &spectrum,
        options,
    )
}

/// The longest default window of a quasi-periodic response, in periods of its slowest component:
/// a beat longer than that is described in part (the warning says so). An engineering choice of
/// cost: the statistics over a window are direct sums over a grid that grows with it (BENCHMARKS.md,
/// "Machines").
pub const MAX_BEAT_WINDOW_PERIODS: f64 = 1000.0;

/// The beat period `2π / Δω` (s) of the two closest distinct component fundamentals (sorted, each
/// once), the slowest beat of the loads' components (docs/theory.md §15.3); `None` for fewer
/// than two.
pub fn beat_period_s(fundamentals: &[f64]) -> Option<f64> {
    let gap = fundamentals
        .windows(2)
        .map(|w| w[1] - w[0])
        .filter(|g| *g > 0.0)
        .fold(f64::INFINITY, f64::min);
    (gap.is_finite()).then(|| TAU / gap)
}

/// The common period of a load spectrum (see [`CommonPeriod`]) and a warning when quasi-periodic.
pub fn common_period(
    spectrum: &LoadSpectrum,
    options: &SteadyStateOptions,
) -> (CommonPeriod, Option<Warning>) {
    let mut fundamentals = spectrum.fundamentals_rad_s.clone();
    crate::order::sort_by_f64_key(&mut fundamentals, |&f| f);
    fundamentals.dedup_by(|a, b| (*a - *b).abs() <= options.merge_rel_tol * a.abs());
    if fundamentals.is_empty() {
        return (
            CommonPeriod {
                period_s: options.window_s.unwrap_or(1.0),
                kind: PeriodKind::Static,
                fundamental_omega_rad_s: None,
            },
            None,
        );
    }
    let longest_s = TAU / fundamentals[0];
    let commensurate = common_fundamental(
        &fundamentals,
        options.commensurate_rel_tol,
        options.max_period_denominator,
    );
    let w0 = commensurate.filter(|w0| {
        spectrum.harmonics.iter().all(|h| {
            let m = (h.omega_rad_s / w0).round();
            m >= 1.0
                && m <= MAX_PERIODIC_MULTIPLE as f64
                && (h.omega_rad_s - m * w0).abs() <= options.commensurate_rel_tol * h.omega_rad_s
        })
    });
    match w0 {
        Some(w0) => (
            CommonPeriod {
                period_s: TAU / w0,
                kind: PeriodKind::Periodic,
                fundamental_omega_rad_s: Some(w0),
            },
            None,
        ),
        None => {
            let beat_period_s = beat_period_s(&fundamentals);
            let window = options.window_s.unwrap_or_else(|| {
                let beat = beat_period_s.map_or(0.0, |b| b + longest_s);
                (20.0 * longest_s).max(beat.min(MAX_BEAT_WINDOW_PERIODS * longest_s))
            });
            (
                CommonPeriod {
                    period_s: window,
                    kind: PeriodKind::QuasiPeriodic,
                    fundamental_omega_rad_s: None,
                },
                Some(Warning::QuasiPeriodic {
                    commensurate_rel_tol: options.commensurate_rel_tol,
                    max_denominator: options.max_period_denominator,
                    max_multiple: MAX_PERIODIC_MULTIPLE,
                    common_period_too_long: commensurate.is_some(),
                    window_s: window,
                    window_given: options.window_s.is_some(),
                    beat_period_s,
                }),
            )
        }
    }
}

fn singular_static_detail(k: &DMatrix<f64>, mean: &DVector<f64>, names: &[String]) -> String {
    let n = k.nrows();
    let loaded: Vec<&str> = mean
        .iter()
        .zip(names)
        .filter(|(f, _)| **f != 0.0)
        .map(|(_, n)| n.as_str())
        .collect();
    // K's singular values σᵢ = √λᵢ and right singular vectors from the symmetric eigen-
    // decomposition of KᵀK (K scaled to a largest entry of 1 first, so KᵀK neither overflows nor
    // underflows), the decomposition the modes use: no SVD in the page (docs/theory.md §5.3). It
    // resolves σ down to about √(n ε) σ_max (λ's round-off is ~n ε λ_max), so the rank counted is
    // at that tolerance: a K this solve refuses has rcond < ε, far below it. K is finite here
    // (checked by the caller), and the iterations are capped: the diagnosis ends on any matrix.
    let scale = k.amax();
    let ks = if scale > 0.0 { k / scale } else { k.clone() };
    let ktk = ks.transpose() * &ks;
    let Some(eig) = nalgebra::SymmetricEigen::try_new(ktk, f64::EPSILON, EIGEN_MAX_ITERATIONS)
    else {
        return format!(
            "the mean load acts on {}; the rank of K could not be found",
            crate::error::joined(&loaded, ", ")
        );
    };
    let lambda_max = eig.eigenvalues.max();
    let tol = n as f64 * f64::EPSILON * lambda_max;
    let rank = eig.eigenvalues.iter().filter(|l| **l > tol).count();
    let mut detail = format!(
        "K has numerical rank {rank} of {n}; the mean load acts on {}",
        crate::error::joined(&loaded, ", ")
    );
    let (imin, _) = eig
        .eigenvalues
        .iter()
        .enumerate()
        .fold(
            (0, f64::INFINITY),
            |b, (i, l)| if *l < b.1 { (i, *l) } else { b },
        );
    let v = eig.eigenvectors.column(imin);
    let (jmax, _) =
        v.iter().enumerate().fold(
            (0, 0.0),
            |b, (j, x)| if x.abs() > b.1 { (j, x.abs()) } else { b },
        );
    detail.push_str(&format!(
        "; the unrestrained motion is mostly {}",
        names.get(jmax).map(String::as_str).unwrap_or("?")
    ));
    detail
}

/// Solve the steady state for a prepared load spectrum (lets a sweep reuse the load's Fourier
/// analysis). `dof_names` must have one name per DOF.
pub fn solve_spectrum(
    z: Stiffness<'_>,
    dof_names: &[String],
    spectrum: &LoadSpectrum,
    options: &SteadyStateOptions,
) -> Result<SteadyState, SolveError> {
    let n = z.n_dof();
    if dof_names.len() != n || spectrum.mean.len() != n {
        return Err(SolveError::Invalid(vec![InputProblem::new(
            "dof_names",
            format!(
                "the system has {n} DOFs but {} names and a load on {} DOFs",
                dof_names.len(),
                spectrum.mean.len()
            ),
        )]));
    }
    let mut warnings = Vec::new();
    let (period, warning) = common_period(spectrum, options);
    if !(range::in_range(period.period_s) && period.period_s > 0.0) {
        // ω = 1e-308 rad/s: a period of 6e308 s, infinite in f64.
        return Err(OutOfRange::new(Quantity::Period).into());
    }
    if period.kind == PeriodKind::QuasiPeriodic && spectrum.harmonics.len() > QUASI_MAX_HARMONICS {
        return Err(SolveError::Invalid(vec![InputProblem::new(
            "loads",
            format!(
                "the load periods are not rational multiples of each other, and a response that never repeats can be described with at most {QUASI_MAX_HARMONICS} distinct harmonics (these loads have {}): keep fewer harmonics of each table, or give periods that are rational multiples",
                spectrum.harmonics.len()
            ),
        )]));
    }
    let work = (spectrum.harmonics.len() as u64).saturating_mul((n as u64).pow(3));
    if work > crate::limits::MAX_SOLVE_WORK {
        return Err(SolveError::Invalid(vec![InputProblem::new(
            "loads",
            format!(
                "{} load harmonics on {n} DOFs need too many complex solves (harmonics × DOFs³ may be at most {}); keep fewer table harmonics",
                spectrum.harmonics.len(),
                crate::limits::MAX_SOLVE_WORK
            ),
        )]));
    }
    if let Stiffness::Dynamic(d) = z {
        let mut elements = 0usize;
        for h in &spectrum.harmonics {
            elements = elements.saturating_add(d.evaluation_cost(h.omega_rad_s));
            if elements > crate::novak::FE_MAX_TOTAL_ELEMENTS {
                return Err(SolveError::Invalid(vec![InputProblem::new(
                    "piles.impedance",
                    format!(
                        "frequency-dependent impedances at the {} load harmonics need more than {} finite elements of the piles in all; use constant impedances, fewer table harmonics, or shorter piles",
                        spectrum.harmonics.len(),
                        crate::novak::FE_MAX_TOTAL_ELEMENTS
                    ),
                )]));
            }
        }
    }
    warnings.extend(warning);
    let zero = Complex64::new(0.0, 0.0);
    let mut a = vec![zero; n * n];
    let mut perm = vec![0usize; n];
    let (mut rhs, mut col, mut tmp) = (vec![zero; n], vec![zero; n], vec![zero; n]);

    // Static part K A0 = F0 (seed Eq. 13, first block).
    let static_response = if spectrum.mean.iter().all(|f| *f == 0.0) {
        DVector::zeros(n)
    } else {
        let k_real = match z {
            Stiffness::Linear(s) => s.stiffness.clone(),
            Stiffness::Dynamic(d) => d.at(0.0).map(|c| c.re),
        };
        for i in 0..n {
            for j in 0..n {
                a[i * n + j] = Complex64::new(k_real[(i, j)], 0.0);
            }
        }
        if !range::scale_in_range(k_real.iter()) {
            return Err(OutOfRange::new(Quantity::Stiffness).into());
        }
        let norm = norm1(&a, n);
        let ok = lu_factor(&mut a, &mut perm, n);
        let rcond = if ok {
            1.0 / (norm * inverse_norm1(&a, &perm, n, &mut col, &mut tmp))
        } else {
            0.0
        };
        if rcond.is_nan() || rcond < SINGULAR_RCOND {
            return Err(SolveError::SingularStatic {
                detail: singular_static_detail(&k_real, &spectrum.mean, dof_names),
            });
        }
        if rcond < options.ill_conditioning_rcond {
            warnings.push(Warning::IllConditionedStatic { rcond });
        }
        for (r, f) in rhs.iter_mut().zip(spectrum.mean.iter()) {
            *r = Complex64::new(*f, 0.0);
        }
        lu_solve(&a, &perm, n, &mut rhs, &mut tmp);
        let x = DVector::from_iterator(n, rhs.iter().map(|c| c.re));
        if !range::scale_in_range(x.iter()) {
            return Err(OutOfRange::new(Quantity::StaticResponse).into());
        }
        x
    };

    let w0 = period.fundamental_omega_rad_s;
    let filler = Filler::new(z);
    let (harmonics, ill) = solve_harmonics(&filler, spectrum, options, w0, n)?;
    if !ill.is_empty() {
        let worst = ill
            .iter()
            .fold(ill[0], |b, x| if x.1 < b.1 { *x } else { b });
        warnings.push(Warning::IllConditionedHarmonics {
            count: ill.len(),
            threshold: options.ill_conditioning_rcond,
            worst_omega_rad_s: worst.0,
            worst_rcond: worst.1,
        });
    }
    Ok(SteadyState {
        dof_names: dof_names.to_vec(),
        static_response,
        harmonics,
        period,
        warnings,
    })
}

impl SteadyState {
    /// Number of DOFs (or output rows).
    pub fn n_dof(&self) -> usize {
        self.dof_names.len()
    }

    /// The response `x(t)` at `t_s` (s), by direct summation (m or rad).
    pub fn displacement(&self, t_s: f64) -> DVector<f64> {
        let mut x = self.static_response.clone();
        for h in &self.harmonics {
            let e = Complex64::from_polar(1.0, h.omega_rad_s * t_s);
            for (xi, c) in x.iter_mut().zip(h.response.iter()) {
                *xi += (c * e).re;
            }
        }
        x
    }

    /// The velocity `x'(t)` at `t_s` (s), by direct summation (m/s or rad/s).
    pub fn velocity(&self, t_s: f64) -> DVector<f64> {
        let mut v = DVector::zeros(self.n_dof());
        for h in &self.harmonics {
            let e = Complex64::new(0.0, h.omega_rad_s)
                * Complex64::from_polar(1.0, h.omega_rad_s * t_s);
            for (vi, c) in v.iter_mut().zip(h.response.iter()) {
                *vi += (c * e).re;
            }
        }
        v
    }

    /// The response at `n_points` times `j · period / n_points` over the period (or window).
    ///
    /// A periodic response with more than [`DIRECT_SUM_MAX_HARMONICS`] harmonics is evaluated by
    /// one inverse FFT of size `n_points` per DOF (harmonic `m` of the fundamental goes to bin
    /// `m mod n_points`, which is exact at the grid times for any size); otherwise, and for a
    /// quasi-periodic response, by direct summation with rotation recurrences.
    pub fn time_history(&self, n_points: usize) -> TimeHistory {
        match self.period.kind {
            PeriodKind::Periodic if self.harmonics.len() > DIRECT_SUM_MAX_HARMONICS => {
                self.time_history_fft(n_points)
            }
            _ => self.time_history_direct(n_points),
        }
    }

    /// [`SteadyState::time_history`] by inverse FFT (periodic responses only; otherwise direct).
    pub fn time_history_fft(&self, n_points: usize) -> TimeHistory {
        let n = n_points;
        let t_s: Vec<f64> = (0..n)
            .map(|j| j as f64 * self.period.period_s / n as f64)
            .collect();
        if self.period.kind != PeriodKind::Periodic || n == 0 {
            return self.time_history_direct(n_points);
        }
        let fft = crate::fft::inverse(n);
        let mut buf = vec![Complex64::new(0.0, 0.0); n];
        let mut values = Vec::with_capacity(self.n_dof());
        for d in 0..self.n_dof() {
            self.fill_bins(d, &mut buf);
            fft.process(&mut buf);
            values.push(buf.iter().map(|c| c.re).collect());
        }
        TimeHistory {
            t_s,
            dof_names: self.dof_names.clone(),
            values,
        }
    }

    fn fill_bins(&self, d: usize, buf: &mut [Complex64]) {
        let n = buf.len();
        buf.iter_mut().for_each(|c| *c = Complex64::new(0.0, 0.0));
        buf[0] += self.static_response[d];
        for h in &self.harmonics {
            let m = (h.multiple.unwrap_or(0) % n as u64) as usize;
            let c = h.response[d] * 0.5;
            buf[m] += c;
            buf[(n - m) % n] += c.conj();
        }
    }

    /// [`SteadyState::time_history`] by direct summation with rotation recurrences.
    pub fn time_history_direct(&self, n_points: usize) -> TimeHistory {
        let n = n_points;
        let dt = if n == 0 {
            0.0
        } else {
            self.period.period_s / n as f64
        };
        let t_s: Vec<f64> = (0..n).map(|j| j as f64 * dt).collect();
        let mut values: Vec<Vec<f64>> = (0..self.n_dof())
            .map(|d| vec![self.static_response[d]; n])
            .collect();
        for h in &self.harmonics {
            let step = Complex64::from_polar(1.0, h.omega_rad_s * dt);
            let mut rot = Complex64::new(1.0, 0.0);
            for j in 0..n {
                if j % 64 == 0 {
                    // Re-anchor the recurrence to keep round-off at the 1e-15 level.
                    rot = Complex64::from_polar(1.0, h.omega_rad_s * t_s[j]);
                }
                for (d, series) in values.iter_mut().enumerate() {
                    series[j] += (h.response[d] * rot).re;
                }
                rot *= step;
            }
        }
        TimeHistory {
            t_s,
            dof_names: self.dof_names.clone(),
            values,
        }
    }

    /// Mean, min, max, max |x|, half peak-to-peak and RMS of every DOF over the period (or window).
    ///
    /// Extrema are bracketed on a grid (inverse FFT for a periodic response) fine enough that the
    /// bound `h²/8 · Σ|X_k| ω_k²` on how far a grid value can fall below a nearby extremum is a
    /// few per cent of the signal; every cluster of grid values within that bound of the best is
    /// refined by Newton's method on `x'(t) = 0` unless the bound shows it cannot win, so extrema
    /// are exact to round-off rather than to the grid.
    pub fn amplitudes(&self) -> Vec<AmplitudeStats> {
        self.amplitudes_reusing(self, &[])
    }

    /// [`SteadyState::amplitudes`], each row that is the same signal as a row `j` of `reference`
    /// (the same period, harmonics and coefficients: a rigid body's point turns as its C.G. does,
    /// so the rows θx, θy, θz of a point's map copy the C.G.'s) given `known[j]`, the statistics
    /// of that row, under its own name: the same numbers, not computed again.
    pub fn amplitudes_reusing(
        &self,
        reference: &SteadyState,
        known: &[AmplitudeStats],
    ) -> Vec<AmplitudeStats> {
        let omegas: Vec<f64> = self.harmonics.iter().map(|h| h.omega_rad_s).collect();
        let multiples: Option<Vec<u64>> = if self.period.kind == PeriodKind::Periodic {
            self.harmonics.iter().map(|h| h.multiple).collect()
        } else {
            None
        };
        let (n, count) = (self.n_dof(), self.harmonics.len());
        // Every row's coefficients in one buffer (row `d` at `d·count..`): one allocation.
        let mut coeffs = Vec::with_capacity(n * count);
        let mut given = Vec::with_capacity(n);
        for d in 0..n {
            coeffs.extend(self.harmonics.iter().map(|h| h.response[d]));
            given.push(
                (0..known.len())
                    .find(|&j| self.same_signal(d, reference, j))
                    .map(|j| AmplitudeStats {
                        dof: self.dof_names[d].clone(),
                        ..known[j].clone()
                    }),
            );
        }
        let mut evaluators = Vec::with_capacity(n);
        for d in 0..n {
            evaluators.push(Evaluator {
                mean: self.static_response[d],
                coeffs: &coeffs[d * count..(d + 1) * count],
                omegas: &omegas,
                multiples: multiples.as_deref(),
                fundamental: self.period.fundamental_omega_rad_s.unwrap_or(0.0),
            });
        }
        amplitude_stats(&evaluators, &self.dof_names, self.period.period_s, given)
    }

    /// Whether row `d` of this steady state and row `j` of `other` are one signal: the same
    /// span and harmonics, and equal coefficients.
    fn same_signal(&self, d: usize, other: &SteadyState, j: usize) -> bool {
        j < other.n_dof()
            && self.period == other.period
            && self.static_response[d] == other.static_response[j]
            && self.harmonics.len() == other.harmonics.len()
            && self.harmonics.iter().zip(&other.harmonics).all(|(a, b)| {
                a.omega_rad_s == b.omega_rad_s
                    && a.multiple == b.multiple
                    && a.response[d] == b.response[j]
            })
    }

    /// Per DOF, how many of the lowest distinct harmonics are needed so that dropping all higher
    /// ones changes `x(t)` by at most `rel_accuracy · max|x|` at every time, and so changes every
    /// amplitude statistic (mean excepted, which is exact) by at most that much. The bound is the
    /// tail sum `Σ_{k>K} |X_k| ≥ max_t |Δx(t)|` (triangle inequality), so the counts are
    /// conservative. `stats` are this steady state's [`SteadyState::amplitudes`].
    pub fn harmonics_needed(&self, rel_accuracy: f64, stats: &[AmplitudeStats]) -> Vec<usize> {
        (0..self.n_dof())
            .map(|d| {
                let allowed = rel_accuracy.max(0.0) * stats.get(d).map_or(0.0, |s| s.max_abs);
                let mut tail: f64 = self.harmonics.iter().map(|h| h.response[d].norm()).sum();
                for (k, h) in self.harmonics.iter().enumerate() {
                    if tail <= allowed {
                        return k;
                    }
                    tail -= h.response[d].norm();
                }
                self.harmonics.len()
            })
            .collect()
    }

    /// The `order`-th time derivative of the steady state: velocity (1, m/s or rad/s) or
    /// acceleration (2, m/s² or rad/s²). Each harmonic's amplitude is multiplied by `(iω)^order`
    /// (`iω X`, `−ω² X`) and the static part, constant in time, drops out.
    pub fn derivative(&self, order: u32) -> SteadyState {
        SteadyState {
            dof_names: self.dof_names.clone(),
            static_response: DVector::zeros(self.n_dof()),
            harmonics: self
                .harmonics
                .iter()
                .map(|h| HarmonicResponse {
                    response: &h.response * Complex64::new(0.0, h.omega_rad_s).powu(order),
                    ..*h
                })
                .collect(),
            period: self.period,
            warnings: Vec::new(),
        }
    }

    /// The response of the linear combinations `map · x` (e.g. the motion at a point, seed Eq. 1),
    /// named `names` (one per row of `map`). `map` must have one column per DOF.
    pub fn map(&self, map: &DMatrix<f64>, names: Vec<String>) -> Result<SteadyState, SolveError> {
        if map.ncols() != self.n_dof() || names.len() != map.nrows() {
            return Err(SolveError::Invalid(vec![InputProblem::new(
                "points",
                format!(
                    "an output map of {}×{} with {} names does not fit {} DOFs",
                    map.nrows(),
                    map.ncols(),
                    names.len(),
                    self.n_dof()
                ),
            )]));
        }
        let cmap = map.map(|v| Complex64::new(v, 0.0));
        Ok(SteadyState {
            dof_names: names,
            static_response: map * &self.static_response,
            harmonics: self
                .harmonics
                .iter()
                .map(|h| HarmonicResponse {
                    omega_rad_s: h.omega_rad_s,
                    multiple: h.multiple,
                    response: &cmap * &h.response,
                    rcond: h.rcond,
                })
                .collect(),
            period: self.period,
            warnings: Vec::new(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::load::{HarmonicTerm, TimeLaw};
    use crate::tolerance::{assert_close, Tol};

    fn sdof(m: f64, c: f64, k: f64) -> LinearSystem {
        LinearSystem {
            dof_names: vec!["x1".into()],
            mass: DMatrix::from_element(1, 1, m),
            damping: DMatrix::from_element(1, 1, c),
            stiffness: DMatrix::from_element(1, 1, k),
        }
    }

    #[test]
    fn velocity_and_acceleration_of_one_harmonic_are_omega_and_omega_squared_times_x() {
        // x(t) = 0.2 + Re(X e^{iωt}): |v| = ω|X|, |a| = ω²|X| (closed form), no static part.
        let sys = sdof(2.0, 3.0, 50.0);
        let loads = vec![
            LoadComponent {
                machine: None,
                name: "mean".into(),
                pattern: DVector::from_element(1, 1.0),
                law: TimeLaw::Constant(10.0),
            },
            LoadComponent {
                machine: None,
                name: "sine".into(),
                pattern: DVector::from_element(1, 1.0),
                law: TimeLaw::Harmonics(vec![HarmonicTerm {
                    omega_rad_s: 4.0,
                    cos: 1.0,
                    sin: 7.0,
                }]),
            },
        ];
        let ss = steady_state_linear(&sys, &loads, &SteadyStateOptions::standard()).unwrap();
        let x = ss.amplitudes()[0].half_peak_to_peak;
        for (order, factor) in [(1, 4.0), (2, 16.0)] {
            let a = &ss.derivative(order).amplitudes()[0];
            assert_close("hpp", a.half_peak_to_peak, factor * x, Tol::rel(1e-12));
            assert_close("max", a.max_abs, factor * x, Tol::rel(1e-12));
            assert_close("mean", a.mean, 0.0, Tol::abs(1e-15 * factor * x));
        }
        // The velocity agrees with SteadyState::velocity at any time.
        let v = ss.derivative(1);
        for t in [0.0, 0.3, 1.1] {
            assert_close(
                "v(t)",
                v.displacement(t)[0],
                ss.velocity(t)[0],
                Tol::abs(1e-15),
            );
        }
    }

    #[test]
    fn velocity_and_acceleration_match_a_finite_difference_of_the_time_history() {
        // Three harmonics of a 2-DOF system (incommensurate components excluded: one period).
        let sys = LinearSystem {
            dof_names: vec!["a".into(), "b".into()],
            mass: DMatrix::from_row_slice(2, 2, &[2.0, 0.0, 0.0, 1.0]),
            damping: DMatrix::from_row_slice(2, 2, &[0.4, -0.1, -0.1, 0.3]),
            stiffness: DMatrix::from_row_slice(2, 2, &[60.0, -20.0, -20.0, 30.0]),
        };
        let law = TimeLaw::Harmonics(
            [(3.0, 1.0, 0.5), (6.0, -0.4, 0.8), (9.0, 0.2, 0.1)]
                .map(|(w, c, s)| HarmonicTerm {
                    omega_rad_s: w,
                    cos: c,
                    sin: s,
                })
                .to_vec(),
        );
        let loads = vec![LoadComponent {
            machine: None,
            name: "f".into(),
            pattern: DVector::from_row_slice(&[1.0, 0.5]),
            law,
        }];
        let ss = steady_state_linear(&sys, &loads, &SteadyStateOptions::standard()).unwrap();
        let n = 4096;
        let h = ss.period.period_s / n as f64;
        let x = ss.time_history(n);
        let (v, a) = (
            ss.derivative(1).time_history(n),
            ss.derivative(2).time_history(n),
        );
        for d in 0..2 {
            let xs = &x.values[d];
            let scale_v = v.values[d].iter().fold(0.0_f64, |m, y| m.max(y.abs()));
            let scale_a = a.values[d].iter().fold(0.0_f64, |m, y| m.max(y.abs()));
            for j in 0..n {
                let (prev, next) = (xs[(j + n - 1) % n], xs[(j + 1) % n]);
                // Central differences, error O(h²): about 1e-5 of the signal here.
                let fd_v = (next - prev) / (2.0 * h);
                let fd_a = (next - 2.0 * xs[j] + prev) / (h * h);
                assert_close("v", v.values[d][j], fd_v, Tol::abs(1e-5 * scale_v));
                assert_close("a", a.values[d][j], fd_a, Tol::abs(1e-5 * scale_a));
            }
        }
    }

    #[test]
    fn sdof_static_plus_sine() {
        let sys = sdof(2.0, 3.0, 50.0);
        let loads = vec![
            LoadComponent {
                machine: None,
                name: "mean".into(),
                pattern: DVector::from_element(1, 1.0),
                law: TimeLaw::Constant(10.0),
            },
            LoadComponent {
                machine: None,
                name: "sine".into(),
                pattern: DVector::from_element(1, 1.0),
                law: TimeLaw::Harmonics(vec![HarmonicTerm {
                    omega_rad_s: 4.0,
                    cos: 0.0,
                    sin: 7.0,
                }]),
            },
        ];
        let ss = steady_state_linear(&sys, &loads, &SteadyStateOptions::standard()).unwrap();
        // Closed form: A0 = 10/50; X = −7i / (50 − 32 + 12 i). Round-off only.
        assert_close("static", ss.static_response[0], 0.2, Tol::rel(1e-14));
        let x = Complex64::new(0.0, -7.0) / Complex64::new(18.0, 12.0);
        assert_close("re", ss.harmonics[0].response[0].re, x.re, Tol::rel(1e-14));
        assert_close("im", ss.harmonics[0].response[0].im, x.im, Tol::rel(1e-14));
        let a = ss.amplitudes();
        // One harmonic: extremes are mean ± |X| exactly; Newton refinement to round-off.
        assert_close("max", a[0].max, 0.2 + x.norm(), Tol::rel(1e-12));
        assert_close("min", a[0].min, 0.2 - x.norm(), Tol::rel(1e-12));
        assert_close(
            "rms",
            a[0].rms,
            (0.04 + x.norm_sqr() / 2.0).sqrt(),
            Tol::rel(1e-14),
        );
        // FFT and direct time histories agree to round-off.
        let f = ss.time_history_fft(37);
        let d = ss.time_history_direct(37);
        for (a, b) in f.values[0].iter().zip(&d.values[0]) {
            assert_close("history", *a, *b, Tol::abs(1e-14));
        }
    }
}
