//! The periodic steady state: static part, one complex solve per distinct harmonic, time history and amplitudes.
//!
//! Seed Eqs. 8–13: with the load written as a Fourier series, the steady state of
//! `M x'' + C x' + K x = F(t)` is `x(t) = A0 + Σ Re(X_k e^{iω_k t})` where `K A0 = F0` (the mean
//! load) and `(K − ω_k² M + iω_k C) X_k = F_k` for every distinct load frequency ω_k. Eq. 13 writes
//! the same solve as a real 2n×2n system in the cosine and sine coefficients; the n×n complex form
//! used here is equivalent (`X = A − iB`) and half the size. Frequency-dependent supports supply
//! `Z(ω)` directly through [`DynamicStiffness`].

use crate::error::{InputProblem, SolveError};
use crate::fourier::{common_fundamental, load_spectrum, LoadSpectrum};
use crate::load::LoadComponent;
use crate::system::{DynamicStiffness, LinearSystem};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use rustfft::FftPlanner;
use serde::Serialize;
use std::f64::consts::TAU;

/// Reciprocal condition number (1-norm) below which a matrix is singular to working precision
/// (the LAPACK `xGECON`/`xGESVX` convention: `rcond < ε`).
pub const SINGULAR_RCOND: f64 = f64::EPSILON;

/// Largest multiple of the common fundamental kept as "periodic": beyond it the common period is
/// so long (more than 8192 cycles of the fundamental) that the response is treated as
/// quasi-periodic over a window, which keeps the extremum search bounded.
pub const MAX_PERIODIC_MULTIPLE: u64 = 8192;

/// Grid points per period of the highest harmonic used to bracket extrema before refining them.
const GRID_POINTS_PER_SHORTEST_PERIOD: usize = 8;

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
    /// Plain-language warnings (quasi-periodic load, ill-conditioned solves).
    pub warnings: Vec<String>,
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

/// Amplitude statistics of one DOF over the period (or window).
#[derive(Clone, Debug, PartialEq, Serialize)]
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

    fn fill(&self, omega: f64, out: &mut [Complex64]) {
        let n = self.n_dof();
        match self {
            Stiffness::Linear(s) => {
                let w2 = omega * omega;
                for i in 0..n {
                    for j in 0..n {
                        out[i * n + j] = Complex64::new(
                            s.stiffness[(i, j)] - w2 * s.mass[(i, j)],
                            omega * s.damping[(i, j)],
                        );
                    }
                }
            }
            Stiffness::Dynamic(z) => {
                let m = z.at(omega);
                for i in 0..n {
                    for j in 0..n {
                        out[i * n + j] = m[(i, j)];
                    }
                }
            }
        }
    }
}

/// Dense complex LU with partial pivoting on a reused buffer (row-major).
///
/// Written here rather than using `nalgebra::LU` so that the ~100 harmonic solves of a case reuse
/// one allocation, and so that the 1-norm condition number comes from the same factors.
pub(crate) struct LuWork {
    n: usize,
    a: Vec<Complex64>,
    perm: Vec<usize>,
    col: Vec<Complex64>,
}

fn cabs1(z: Complex64) -> f64 {
    z.re.abs() + z.im.abs()
}

impl LuWork {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            n,
            a: vec![Complex64::new(0.0, 0.0); n * n],
            perm: (0..n).collect(),
            col: vec![Complex64::new(0.0, 0.0); n],
        }
    }

    /// 1-norm of the matrix currently in the buffer (before factoring).
    fn norm1(&self) -> f64 {
        let n = self.n;
        (0..n)
            .map(|j| (0..n).map(|i| self.a[i * n + j].norm()).sum::<f64>())
            .fold(0.0, f64::max)
    }

    /// Factor in place; `false` when a pivot is exactly zero or not finite.
    fn factor(&mut self) -> bool {
        let n = self.n;
        for (i, p) in self.perm.iter_mut().enumerate() {
            *p = i;
        }
        for k in 0..n {
            let mut piv = k;
            let mut best = cabs1(self.a[k * n + k]);
            for i in k + 1..n {
                let v = cabs1(self.a[i * n + k]);
                if v > best {
                    best = v;
                    piv = i;
                }
            }
            if best == 0.0 || !best.is_finite() {
                return false;
            }
            if piv != k {
                for j in 0..n {
                    self.a.swap(k * n + j, piv * n + j);
                }
                self.perm.swap(k, piv);
            }
            let inv = 1.0 / self.a[k * n + k];
            for i in k + 1..n {
                let l = self.a[i * n + k] * inv;
                self.a[i * n + k] = l;
                if l.re != 0.0 || l.im != 0.0 {
                    for j in k + 1..n {
                        let u = self.a[k * n + j];
                        self.a[i * n + j] -= l * u;
                    }
                }
            }
        }
        true
    }

    /// Solve `A x = b` with the factors; `b` is overwritten by `x`.
    fn solve(&mut self, b: &mut [Complex64]) {
        let n = self.n;
        for i in 0..n {
            self.col[i] = b[self.perm[i]];
        }
        for i in 0..n {
            let mut s = self.col[i];
            for j in 0..i {
                s -= self.a[i * n + j] * self.col[j];
            }
            self.col[i] = s;
        }
        for i in (0..n).rev() {
            let mut s = self.col[i];
            for j in i + 1..n {
                s -= self.a[i * n + j] * self.col[j];
            }
            self.col[i] = s / self.a[i * n + i];
        }
        b.copy_from_slice(&self.col);
    }

    /// `‖A⁻¹‖₁` from the factors, column by column (exact; n solves).
    fn inverse_norm1(&mut self, scratch: &mut [Complex64]) -> f64 {
        let n = self.n;
        let mut best = 0.0_f64;
        for j in 0..n {
            for (i, s) in scratch.iter_mut().enumerate() {
                *s = Complex64::new(if i == j { 1.0 } else { 0.0 }, 0.0);
            }
            self.solve(scratch);
            best = best.max(scratch.iter().map(|z| z.norm()).sum::<f64>());
        }
        best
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

/// The common period of a load spectrum (see [`CommonPeriod`]) and a warning when quasi-periodic.
pub fn common_period(
    spectrum: &LoadSpectrum,
    options: &SteadyStateOptions,
) -> (CommonPeriod, Option<String>) {
    let mut fundamentals = spectrum.fundamentals_rad_s.clone();
    fundamentals.sort_by(f64::total_cmp);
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
    let w0 = common_fundamental(
        &fundamentals,
        options.commensurate_rel_tol,
        options.max_period_denominator,
    )
    .filter(|w0| {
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
            let window = options.window_s.unwrap_or(20.0 * longest_s);
            (
                CommonPeriod {
                    period_s: window,
                    kind: PeriodKind::QuasiPeriodic,
                    fundamental_omega_rad_s: None,
                },
                Some(format!(
                    "the load periods are not rational multiples of each other (within {:.0e}), so the response is quasi-periodic: it never repeats exactly; it is described over a window of {window:.6} s{}",
                    options.commensurate_rel_tol,
                    if options.window_s.is_some() { "" } else { " (20 times the longest component period; set a window to change it)" }
                )),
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
    let svd = k.clone().svd(false, true);
    let s_max = svd.singular_values.max();
    let tol = n as f64 * f64::EPSILON * s_max;
    let rank = svd.singular_values.iter().filter(|s| **s > tol).count();
    let mut detail = format!(
        "K has numerical rank {rank} of {n}; the mean load acts on {}",
        loaded.join(", ")
    );
    if let Some(v_t) = svd.v_t {
        let (imin, _) =
            svd.singular_values
                .iter()
                .enumerate()
                .fold(
                    (0, f64::INFINITY),
                    |b, (i, s)| if *s < b.1 { (i, *s) } else { b },
                );
        let v = v_t.row(imin);
        let (jmax, _) =
            v.iter().enumerate().fold(
                (0, 0.0),
                |b, (j, x)| if x.abs() > b.1 { (j, x.abs()) } else { b },
            );
        detail.push_str(&format!(
            "; the unrestrained motion is mostly {}",
            names.get(jmax).map(String::as_str).unwrap_or("?")
        ));
    }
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
    warnings.extend(warning);
    let mut lu = LuWork::new(n);
    let mut rhs = vec![Complex64::new(0.0, 0.0); n];
    let mut scratch = vec![Complex64::new(0.0, 0.0); n];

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
                lu.a[i * n + j] = Complex64::new(k_real[(i, j)], 0.0);
            }
        }
        let norm = lu.norm1();
        let ok = lu.factor();
        let rcond = if ok {
            1.0 / (norm * lu.inverse_norm1(&mut scratch))
        } else {
            0.0
        };
        if rcond.is_nan() || rcond < SINGULAR_RCOND {
            return Err(SolveError::SingularStatic {
                detail: singular_static_detail(&k_real, &spectrum.mean, dof_names),
            });
        }
        if rcond < options.ill_conditioning_rcond {
            warnings.push(format!(
                "the static solve K A0 = F0 is ill-conditioned (reciprocal condition number {rcond:.1e}): the static response may carry large round-off errors"
            ));
        }
        for (r, f) in rhs.iter_mut().zip(spectrum.mean.iter()) {
            *r = Complex64::new(*f, 0.0);
        }
        lu.solve(&mut rhs);
        DVector::from_iterator(n, rhs.iter().map(|c| c.re))
    };

    let w0 = period.fundamental_omega_rad_s;
    let mut harmonics = Vec::with_capacity(spectrum.harmonics.len());
    let mut ill = Vec::new();
    for h in &spectrum.harmonics {
        let w = h.omega_rad_s;
        z.fill(w, &mut lu.a);
        let norm = if options.check_conditioning {
            lu.norm1()
        } else {
            0.0
        };
        if !lu.factor() {
            return Err(SolveError::SingularHarmonic { omega_rad_s: w });
        }
        let rcond = if options.check_conditioning {
            let r = 1.0 / (norm * lu.inverse_norm1(&mut scratch));
            if r.is_nan() || r < SINGULAR_RCOND {
                return Err(SolveError::SingularHarmonic { omega_rad_s: w });
            }
            if r < options.ill_conditioning_rcond {
                ill.push((w, r));
            }
            Some(r)
        } else {
            None
        };
        rhs.copy_from_slice(h.force.as_slice());
        lu.solve(&mut rhs);
        if rhs.iter().any(|c| !(c.re.is_finite() && c.im.is_finite())) {
            return Err(SolveError::SingularHarmonic { omega_rad_s: w });
        }
        harmonics.push(HarmonicResponse {
            omega_rad_s: w,
            multiple: w0.map(|w0| (w / w0).round() as u64),
            response: DVector::from_column_slice(&rhs),
            rcond,
        });
    }
    if !ill.is_empty() {
        let worst = ill
            .iter()
            .fold(ill[0], |b, x| if x.1 < b.1 { *x } else { b });
        warnings.push(format!(
            "{} harmonic solve(s) are ill-conditioned (reciprocal condition number below {:.0e}); the worst is at {:.6} rad/s ({:.6} Hz) with {:.1e}: the response there may carry large round-off errors",
            ill.len(),
            options.ill_conditioning_rcond,
            worst.0,
            worst.0 / TAU,
            worst.1
        ));
    }
    Ok(SteadyState {
        dof_names: dof_names.to_vec(),
        static_response,
        harmonics,
        period,
        warnings,
    })
}

/// Value, first and second time derivative of one DOF at `t` from its harmonics.
struct Evaluator<'a> {
    mean: f64,
    coeffs: Vec<Complex64>,
    omegas: &'a [f64],
    multiples: Option<Vec<u64>>,
    fundamental: f64,
}

impl Evaluator<'_> {
    fn eval(&self, t: f64) -> (f64, f64, f64) {
        let (mut x, mut v, mut a) = (self.mean, 0.0, 0.0);
        match &self.multiples {
            Some(mults) => {
                let step = Complex64::from_polar(1.0, self.fundamental * t);
                let mut rot = Complex64::new(1.0, 0.0);
                let mut m_cur = 0u64;
                for ((c, &w), &m) in self.coeffs.iter().zip(self.omegas).zip(mults) {
                    while m_cur < m {
                        rot *= step;
                        m_cur += 1;
                    }
                    let e = c * rot;
                    x += e.re;
                    v -= w * e.im;
                    a -= w * w * e.re;
                }
            }
            None => {
                for (c, &w) in self.coeffs.iter().zip(self.omegas) {
                    let e = c * Complex64::from_polar(1.0, w * t);
                    x += e.re;
                    v -= w * e.im;
                    a -= w * w * e.re;
                }
            }
        }
        (x, v, a)
    }
}

/// The FFT size used for a periodic grid: the smallest `2^a 3^b ≥ n` (fast radices for rustfft).
fn smooth_size(n: usize) -> usize {
    let mut best = usize::MAX;
    let mut p3 = 1usize;
    while p3 < 2 * n.max(1) {
        let mut p = p3;
        while p < n {
            p *= 2;
        }
        best = best.min(p);
        p3 *= 3;
    }
    best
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
    /// A periodic response is evaluated by one inverse FFT of size `n_points` per DOF (harmonic
    /// `m` of the fundamental goes to bin `m mod n_points`, which is exact at the grid times for any
    /// size); a quasi-periodic one by direct summation with rotation recurrences.
    pub fn time_history(&self, n_points: usize) -> TimeHistory {
        match self.period.kind {
            PeriodKind::Periodic if !self.harmonics.is_empty() => self.time_history_fft(n_points),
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
        let fft = FftPlanner::new().plan_fft_inverse(n);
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
    /// Extrema are bracketed on a grid of at least 8 points per period of the highest harmonic,
    /// every grid extremum that could hold the global one (by the bound `h²/8 · max|x''|` on the
    /// grid's shortfall) is refined by Newton's method on `x'(t) = 0`, and the best is kept, so
    /// extrema are exact to round-off rather than to the grid.
    pub fn amplitudes(&self) -> Vec<AmplitudeStats> {
        let omegas: Vec<f64> = self.harmonics.iter().map(|h| h.omega_rad_s).collect();
        let periodic = self.period.kind == PeriodKind::Periodic;
        let multiples: Option<Vec<u64>> = if periodic {
            self.harmonics.iter().map(|h| h.multiple).collect()
        } else {
            None
        };
        let w_max = omegas.last().copied().unwrap_or(0.0);
        let span = self.period.period_s;
        // Grid.
        let (n_grid, fft) = if self.harmonics.is_empty() {
            (1, None)
        } else if let Some(m) = &multiples {
            let k_max = *m.last().unwrap_or(&1) as usize;
            let n = smooth_size((GRID_POINTS_PER_SHORTEST_PERIOD * k_max).max(64));
            (n, Some(FftPlanner::new().plan_fft_inverse(n)))
        } else {
            let per = (span * w_max / TAU * GRID_POINTS_PER_SHORTEST_PERIOD as f64).ceil();
            (per.clamp(64.0, 131_072.0) as usize, None)
        };
        let h_grid = if periodic {
            span / n_grid as f64
        } else {
            span / (n_grid.max(2) - 1) as f64
        };
        let mut buf = vec![Complex64::new(0.0, 0.0); n_grid];
        let direct = if fft.is_none() && !self.harmonics.is_empty() {
            Some(self.time_history_direct_window(n_grid, h_grid))
        } else {
            None
        };
        let mut out = Vec::with_capacity(self.n_dof());
        for d in 0..self.n_dof() {
            let mean = self.static_response[d];
            let coeffs: Vec<Complex64> = self.harmonics.iter().map(|h| h.response[d]).collect();
            let rms = (mean * mean + coeffs.iter().map(|c| c.norm_sqr()).sum::<f64>() / 2.0).sqrt();
            if coeffs.iter().all(|c| c.re == 0.0 && c.im == 0.0) {
                out.push(AmplitudeStats {
                    dof: self.dof_names[d].clone(),
                    mean,
                    min: mean,
                    max: mean,
                    max_abs: mean.abs(),
                    half_peak_to_peak: 0.0,
                    rms,
                    t_min_s: 0.0,
                    t_max_s: 0.0,
                });
                continue;
            }
            let grid: Vec<f64> = match (&fft, &direct) {
                (Some(fft), _) => {
                    self.fill_bins(d, &mut buf);
                    fft.process(&mut buf);
                    buf.iter().map(|c| c.re).collect()
                }
                (None, Some(values)) => values[d].clone(),
                _ => vec![mean],
            };
            let ev = Evaluator {
                mean,
                coeffs,
                omegas: &omegas,
                multiples: multiples.clone(),
                fundamental: self.period.fundamental_omega_rad_s.unwrap_or(0.0),
            };
            let m2: f64 = ev
                .coeffs
                .iter()
                .zip(&omegas)
                .map(|(c, w)| c.norm() * w * w)
                .sum();
            let shortfall = h_grid * h_grid / 8.0 * m2;
            let (t_max, max) = refine_extremum(&ev, &grid, h_grid, periodic, span, shortfall, 1.0);
            let (t_min, min_neg) =
                refine_extremum(&ev, &grid, h_grid, periodic, span, shortfall, -1.0);
            let min = -min_neg;
            out.push(AmplitudeStats {
                dof: self.dof_names[d].clone(),
                mean,
                min,
                max,
                max_abs: max.abs().max(min.abs()),
                half_peak_to_peak: (max - min) / 2.0,
                rms,
                t_min_s: t_min,
                t_max_s: t_max,
            });
        }
        out
    }

    fn time_history_direct_window(&self, n: usize, dt: f64) -> Vec<Vec<f64>> {
        let mut values: Vec<Vec<f64>> = (0..self.n_dof())
            .map(|d| vec![self.static_response[d]; n])
            .collect();
        for h in &self.harmonics {
            let step = Complex64::from_polar(1.0, h.omega_rad_s * dt);
            let mut rot = Complex64::new(1.0, 0.0);
            for j in 0..n {
                if j % 64 == 0 {
                    rot = Complex64::from_polar(1.0, h.omega_rad_s * j as f64 * dt);
                }
                for (d, series) in values.iter_mut().enumerate() {
                    series[j] += (h.response[d] * rot).re;
                }
                rot *= step;
            }
        }
        values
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

/// Refine the largest value of `sign · x(t)`; returns `(t, sign · x)`.
fn refine_extremum(
    ev: &Evaluator<'_>,
    grid: &[f64],
    h: f64,
    periodic: bool,
    span: f64,
    shortfall: f64,
    sign: f64,
) -> (f64, f64) {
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
    // Candidate grid extrema that could hold the global one.
    let mut cands: Vec<(f64, usize)> = Vec::new();
    for j in 0..n {
        let (l, r) = if periodic {
            ((j + n - 1) % n, (j + 1) % n)
        } else {
            (j.saturating_sub(1), (j + 1).min(n - 1))
        };
        if g(j) >= g(l) && g(j) >= g(r) && g(j) >= v_best - shortfall {
            cands.push((g(j), j));
        }
    }
    cands.sort_by(|a, b| b.0.total_cmp(&a.0));
    cands.truncate(16);
    for (_, j) in cands {
        let t0 = j as f64 * h;
        let (lo, hi) = if periodic {
            (t0 - h, t0 + h)
        } else {
            ((t0 - h).max(0.0), (t0 + h).min(span))
        };
        let mut t = t0;
        for _ in 0..12 {
            let (x, v, a) = ev.eval(t);
            let (x, v, a) = (sign * x, sign * v, sign * a);
            if x > best.1 {
                best = (t, x);
            }
            if a >= 0.0 {
                break;
            }
            let t_new = (t - v / a).clamp(lo, hi);
            let done = (t_new - t).abs() <= 1e-13 * span.max(h);
            t = t_new;
            if done {
                let x = sign * ev.eval(t).0;
                if x > best.1 {
                    best = (t, x);
                }
                break;
            }
        }
    }
    if periodic {
        best.0 = best.0.rem_euclid(span);
    }
    best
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
    fn sdof_static_plus_sine() {
        let sys = sdof(2.0, 3.0, 50.0);
        let loads = vec![
            LoadComponent {
                name: "mean".into(),
                pattern: DVector::from_element(1, 1.0),
                law: TimeLaw::Constant(10.0),
            },
            LoadComponent {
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
