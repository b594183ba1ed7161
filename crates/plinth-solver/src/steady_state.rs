//! The periodic steady state: static part, one complex solve per distinct harmonic, time history and amplitudes.
//!
//! Seed Eqs. 8–13: with the load written as a Fourier series, the steady state of
//! `M x'' + C x' + K x = F(t)` is `x(t) = A0 + Σ Re(X_k e^{iω_k t})` where `K A0 = F0` (the mean
//! load) and `(K − ω_k² M + iω_k C) X_k = F_k` for every distinct load frequency ω_k. Eq. 13 writes
//! the same solve as a real 2n×2n system in the cosine and sine coefficients; the n×n complex form
//! used here is equivalent (`X = A − iB`) and half the size. Frequency-dependent supports supply
//! `Z(ω)` directly through [`DynamicStiffness`].

use crate::error::{InputProblem, SolveError};
use crate::fourier::{common_fundamental, fft_inverse, load_spectrum, LoadSpectrum};
use crate::load::LoadComponent;
use crate::system::{DynamicStiffness, LinearSystem};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use serde::Serialize;
use std::f64::consts::TAU;

/// Reciprocal condition number (1-norm) below which a matrix is singular to working precision
/// (the LAPACK `xGECON`/`xGESVX` convention: `rcond < ε`).
pub const SINGULAR_RCOND: f64 = f64::EPSILON;

/// Largest multiple of the common fundamental kept as "periodic": beyond it the common period is
/// so long (more than 8192 cycles of the fundamental) that the response is treated as
/// quasi-periodic over a window, which keeps the extremum search bounded.
pub const MAX_PERIODIC_MULTIPLE: u64 = 8192;

/// Up to this many harmonics a time history is summed directly; above it an inverse FFT is
/// faster. Measured (BENCHMARKS.md, "Solver"): 1024 points, 3 harmonics on 3 DOFs: direct 13 µs,
/// FFT 18 µs; 72 harmonics on 6 DOFs: direct 513 µs, FFT 39 µs; the costs per DOF are about
/// 1.4 ns × points × harmonics (direct) and 6 ns × points (FFT), which cross at 4 to 5 harmonics.
pub const DIRECT_SUM_MAX_HARMONICS: usize = 4;

/// Most grid points per period of the highest harmonic used to bracket extrema before refining
/// them, before rounding to a power of two (finer grids gain nothing: the refinement is exact).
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
}

/// `Z(ω)` ready to be written row-major into a buffer: constant matrices are copied once into
/// flat row-major arrays so that filling is a tight loop.
enum Filler<'a> {
    Linear {
        k: Vec<f64>,
        m: Vec<f64>,
        c: Vec<f64>,
    },
    Dynamic(&'a dyn DynamicStiffness),
}

impl<'a> Filler<'a> {
    fn new(z: Stiffness<'a>) -> Self {
        match z {
            Stiffness::Linear(s) => {
                let flat = |a: &DMatrix<f64>| {
                    let n = a.nrows();
                    (0..n * n).map(|ij| a[(ij / n, ij % n)]).collect()
                };
                Filler::Linear {
                    k: flat(&s.stiffness),
                    m: flat(&s.mass),
                    c: flat(&s.damping),
                }
            }
            Stiffness::Dynamic(d) => Filler::Dynamic(d),
        }
    }

    #[inline(always)]
    fn fill(&self, omega: f64, n: usize, out: &mut [Complex64]) {
        match self {
            Filler::Linear { k, m, c } => {
                let w2 = omega * omega;
                for (((o, k), m), c) in out[..n * n].iter_mut().zip(k).zip(m).zip(c) {
                    *o = Complex64::new(k - w2 * m, omega * c);
                }
            }
            Filler::Dynamic(z) => {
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

fn cabs1(z: Complex64) -> f64 {
    z.re.abs() + z.im.abs()
}

// Dense complex LU with partial pivoting (Golub & Van Loan, *Matrix Computations*, 4th ed.,
// Alg. 3.4.1) on a row-major buffer. Written here rather than using `nalgebra::LU` so that the
// ~100 harmonic solves of a case reuse stack buffers (no allocation per frequency), so that the
// 6-DOF rigid block gets a size-specialised copy (see `solve_harmonics`), and so that the 1-norm
// condition number comes from the same factors.

/// 1-norm of the `n×n` row-major matrix in `a`.
#[inline(always)]
fn norm1(a: &[Complex64], n: usize) -> f64 {
    let mut best = 0.0_f64;
    for j in 0..n {
        let mut s = 0.0;
        for i in 0..n {
            s += a[i * n + j].norm();
        }
        best = best.max(s);
    }
    best
}

/// Factor `a` in place (`P A = L U`: unit L below the diagonal, U above it, and the reciprocals
/// of U's diagonal on the diagonal); `false` when a pivot is exactly zero or not finite.
#[inline(always)]
fn lu_factor(a: &mut [Complex64], perm: &mut [usize], n: usize) -> bool {
    let a = &mut a[..n * n];
    for (i, p) in perm[..n].iter_mut().enumerate() {
        *p = i;
    }
    for k in 0..n {
        let mut piv = k;
        let mut best = cabs1(a[k * n + k]);
        for i in k + 1..n {
            let v = cabs1(a[i * n + k]);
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
                a.swap(k * n + j, piv * n + j);
            }
            perm.swap(k, piv);
        }
        let inv = 1.0 / a[k * n + k];
        // Keep the reciprocal pivot on the diagonal: the solves then multiply instead of divide.
        a[k * n + k] = inv;
        // Plain indices rather than row slices: in the size-optimised browser build a sub-slice
        // is a function call, an index only a compare.
        for i in k + 1..n {
            let l = a[i * n + k] * inv;
            a[i * n + k] = l;
            if l.re != 0.0 || l.im != 0.0 {
                for j in k + 1..n {
                    let u = a[k * n + j];
                    a[i * n + j] -= l * u;
                }
            }
        }
    }
    true
}

/// Solve `A x = b` with the factors; `b` is overwritten by `x` (`tmp` is scratch of length n).
#[inline(always)]
fn lu_solve(a: &[Complex64], perm: &[usize], n: usize, b: &mut [Complex64], tmp: &mut [Complex64]) {
    let (a, b, tmp) = (&a[..n * n], &mut b[..n], &mut tmp[..n]);
    for i in 0..n {
        tmp[i] = b[perm[i]];
    }
    for i in 0..n {
        let mut s = tmp[i];
        for j in 0..i {
            s -= a[i * n + j] * tmp[j];
        }
        tmp[i] = s;
    }
    for i in (0..n).rev() {
        let mut s = tmp[i];
        for j in i + 1..n {
            s -= a[i * n + j] * tmp[j];
        }
        tmp[i] = s * a[i * n + i];
    }
    b.copy_from_slice(tmp);
}

/// `‖A⁻¹‖₁` from the factors, column by column (exact; n solves).
#[inline(always)]
fn inverse_norm1(
    a: &[Complex64],
    perm: &[usize],
    n: usize,
    col: &mut [Complex64],
    tmp: &mut [Complex64],
) -> f64 {
    let mut best = 0.0_f64;
    for j in 0..n {
        for (i, s) in col[..n].iter_mut().enumerate() {
            *s = Complex64::new(if i == j { 1.0 } else { 0.0 }, 0.0);
        }
        lu_solve(a, perm, n, col, tmp);
        best = best.max(col[..n].iter().map(|z| z.norm()).sum::<f64>());
    }
    best
}

/// Result of the loop over harmonics: responses and `(ω, rcond)` of ill-conditioned solves.
type HarmonicsOut = (Vec<HarmonicResponse>, Vec<(f64, f64)>);

/// One factorisation and solve per distinct harmonic, on caller-provided buffers of size ≥ n²
/// and ≥ n. Inlined into the size-specialised caller so that the 6-DOF block runs with known bounds.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn harmonics_loop(
    filler: &Filler<'_>,
    spectrum: &LoadSpectrum,
    options: &SteadyStateOptions,
    w0: Option<f64>,
    n: usize,
    a: &mut [Complex64],
    perm: &mut [usize],
    rhs: &mut [Complex64],
    col: &mut [Complex64],
    tmp: &mut [Complex64],
) -> Result<HarmonicsOut, SolveError> {
    let mut harmonics = Vec::with_capacity(spectrum.harmonics.len());
    let mut ill = Vec::new();
    for h in &spectrum.harmonics {
        let w = h.omega_rad_s;
        filler.fill(w, n, a);
        let norm = if options.check_conditioning {
            norm1(a, n)
        } else {
            0.0
        };
        if !lu_factor(a, perm, n) {
            return Err(SolveError::SingularHarmonic { omega_rad_s: w });
        }
        let rcond = if options.check_conditioning {
            let r = 1.0 / (norm * inverse_norm1(a, perm, n, col, tmp));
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
        rhs[..n].copy_from_slice(h.force.as_slice());
        lu_solve(a, perm, n, rhs, tmp);
        if rhs[..n]
            .iter()
            .any(|c| !(c.re.is_finite() && c.im.is_finite()))
        {
            return Err(SolveError::SingularHarmonic { omega_rad_s: w });
        }
        harmonics.push(HarmonicResponse {
            omega_rad_s: w,
            multiple: w0.map(|w0| (w / w0).round() as u64),
            response: DVector::from_column_slice(&rhs[..n]),
            rcond,
        });
    }
    Ok((harmonics, ill))
}

/// [`harmonics_loop`] on stack buffers for a compile-time size `N`.
fn harmonics_fixed<const N: usize>(
    filler: &Filler<'_>,
    spectrum: &LoadSpectrum,
    options: &SteadyStateOptions,
    w0: Option<f64>,
) -> Result<HarmonicsOut, SolveError> {
    let zero = Complex64::new(0.0, 0.0);
    let mut a = [[zero; N]; N];
    let mut perm = [0usize; N];
    let (mut rhs, mut col, mut tmp) = ([zero; N], [zero; N], [zero; N]);
    harmonics_loop(
        filler,
        spectrum,
        options,
        w0,
        N,
        a.as_flattened_mut(),
        &mut perm,
        &mut rhs,
        &mut col,
        &mut tmp,
    )
}

/// All harmonic solves: size-specialised for the rigid block's 6 DOFs (on soil or piles: the
/// models that are swept over G, a hundred solves per edit), heap buffers otherwise. Each
/// specialisation is about 9 KB of the browser build, so the other sizes, solved once per edit,
/// take the general loop.
fn solve_harmonics(
    filler: &Filler<'_>,
    spectrum: &LoadSpectrum,
    options: &SteadyStateOptions,
    w0: Option<f64>,
    n: usize,
) -> Result<HarmonicsOut, SolveError> {
    match n {
        6 => harmonics_fixed::<6>(filler, spectrum, options, w0),
        _ => {
            let zero = Complex64::new(0.0, 0.0);
            let mut a = vec![zero; n * n];
            let mut perm = vec![0usize; n];
            let (mut rhs, mut col, mut tmp) = (vec![zero; n], vec![zero; n], vec![zero; n]);
            harmonics_loop(
                filler, spectrum, options, w0, n, &mut a, &mut perm, &mut rhs, &mut col, &mut tmp,
            )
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

/// The common period of a load spectrum (see [`CommonPeriod`]) and a warning when quasi-periodic.
pub fn common_period(
    spectrum: &LoadSpectrum,
    options: &SteadyStateOptions,
) -> (CommonPeriod, Option<String>) {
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
                    "the load periods are not rational multiples of each other (within {:.0e}, denominators up to {}, common period at most {MAX_PERIODIC_MULTIPLE} cycles of the fundamental), so the response is quasi-periodic: it never repeats exactly; it is described over a window of {window:.6} s{}",
                    options.commensurate_rel_tol,
                    options.max_period_denominator,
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
            warnings.push(format!(
                "the static solve K A0 = F0 is ill-conditioned (reciprocal condition number {rcond:.1e}): the static response may carry large round-off errors"
            ));
        }
        for (r, f) in rhs.iter_mut().zip(spectrum.mean.iter()) {
            *r = Complex64::new(*f, 0.0);
        }
        lu_solve(&a, &perm, n, &mut rhs, &mut tmp);
        DVector::from_iterator(n, rhs.iter().map(|c| c.re))
    };

    let w0 = period.fundamental_omega_rad_s;
    let filler = Filler::new(z);
    let (harmonics, ill) = solve_harmonics(&filler, spectrum, options, w0, n)?;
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
    coeffs: &'a [Complex64],
    omegas: &'a [f64],
    multiples: Option<&'a [u64]>,
    fundamental: f64,
}

impl Evaluator<'_> {
    fn eval(&self, t: f64) -> (f64, f64, f64) {
        let (mut x, mut v, mut a) = (self.mean, 0.0, 0.0);
        match self.multiples {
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
        let fft = fft_inverse(n);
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
        let omegas: Vec<f64> = self.harmonics.iter().map(|h| h.omega_rad_s).collect();
        let multiples: Option<Vec<u64>> = if self.period.kind == PeriodKind::Periodic {
            self.harmonics.iter().map(|h| h.multiple).collect()
        } else {
            None
        };
        let coeffs: Vec<Vec<Complex64>> = (0..self.n_dof())
            .map(|d| self.harmonics.iter().map(|h| h.response[d]).collect())
            .collect();
        let evaluators: Vec<Evaluator<'_>> = coeffs
            .iter()
            .enumerate()
            .map(|(d, c)| Evaluator {
                mean: self.static_response[d],
                coeffs: c,
                omegas: &omegas,
                multiples: multiples.as_deref(),
                fundamental: self.period.fundamental_omega_rad_s.unwrap_or(0.0),
            })
            .collect();
        let span = self.period.period_s;
        let moments: Vec<Option<(f64, f64)>> =
            evaluators.iter().map(|ev| grid_moments(ev, span)).collect();
        let mut work = GridWork::default();
        let mut stats = Vec::with_capacity(self.n_dof());
        let mut d = 0;
        while d < self.n_dof() {
            let name = |d: usize| self.dof_names[d].clone();
            // Two periodic signals share one complex inverse FFT (the second as the imaginary
            // part): half the transforms of one per DOF.
            if let (Some(ma), Some(Some(mb))) = (moments[d], moments.get(d + 1).copied()) {
                let (a, b) = (&evaluators[d], &evaluators[d + 1]);
                if let (Some(na), Some(nb)) = (
                    periodic_grid_len(a, ma, span),
                    periodic_grid_len(b, mb, span),
                ) {
                    let n = na.max(nb);
                    periodic_grids(a, Some(b), n, &mut work);
                    let h = span / n as f64;
                    stats.push(stats_on_grid(a, Some(ma), &work.grid, h, span, name(d)));
                    stats.push(stats_on_grid(
                        b,
                        Some(mb),
                        &work.grid_b,
                        h,
                        span,
                        name(d + 1),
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

/// The bound on a grid's shortfall below the true extremum is kept at or below this fraction of
/// the signal's oscillating RMS when choosing the grid (dimensionless). Smaller means a finer grid
/// and fewer clusters to refine; 2 % keeps both cheap.
const GRID_SHORTFALL_FRACTION: f64 = 0.02;
/// Fewest grid points over a period or window.
const MIN_GRID: usize = 16;
/// Most grid points over a period (FFT) or a window (direct sums).
const MAX_GRID: usize = 1 << 17;
/// Most clusters refined per extremum (each costs a few evaluations).
const MAX_CLUSTERS: usize = 64;
/// Relative size of a Newton step's predicted gain below which an extremum's value is converged:
/// a few units of f64 round-off (2.2e-16) in the sum of harmonics.
const VALUE_ROUND_OFF: f64 = 1e-15;

/// Reused buffers of the amplitude statistics.
#[derive(Default)]
struct GridWork {
    buf: Vec<Complex64>,
    scratch: Vec<Complex64>,
    grid: Vec<f64>,
    grid_b: Vec<f64>,
}

/// The oscillating mean square `Σ|X_k|²/2` of a signal and `Σ|X_k| ω_k²`, the bound on `|x''|`
/// that sets its grid; `None` for a signal that does not move (or an empty span).
fn grid_moments(ev: &Evaluator<'_>, span: f64) -> Option<(f64, f64)> {
    let osc_ms: f64 = ev.coeffs.iter().map(|c| c.norm_sqr()).sum::<f64>() / 2.0;
    // |X| as √(re² + im²), not `norm` (hypot, several times slower): responses in metres and
    // radians are far from where their squares could overflow or underflow.
    let m2: f64 = ev
        .coeffs
        .iter()
        .zip(ev.omegas)
        .map(|(c, w)| c.norm_sqr().sqrt() * w * w)
        .sum();
    (osc_ms > 0.0 && m2 > 0.0 && span > 0.0).then_some((osc_ms, m2))
}

/// Grid points over `span` that keep a grid value's shortfall below a nearby extremum within
/// [`GRID_SHORTFALL_FRACTION`] of the oscillating RMS (`h²/8 · m2 ≤ fraction · RMS`).
fn target_grid_len(osc_ms: f64, m2: f64, span: f64) -> usize {
    let h_target = (8.0 * GRID_SHORTFALL_FRACTION * osc_ms.sqrt() / m2).sqrt();
    (span / h_target).ceil().min(MAX_GRID as f64) as usize
}

/// The FFT size of a periodic signal's grid, from its [`grid_moments`]; `None` when it is not
/// periodic.
fn periodic_grid_len(ev: &Evaluator<'_>, (osc_ms, m2): (f64, f64), span: f64) -> Option<usize> {
    let mults = ev.multiples?;
    let k_max = *mults.last().unwrap_or(&1) as usize;
    Some(grid_fft_size(
        target_grid_len(osc_ms, m2, span)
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
    let zero = Complex64::new(0.0, 0.0);
    let fft = fft_inverse(work.buf.len());
    work.scratch.clear();
    work.scratch.resize(fft.get_inplace_scratch_len(), zero);
    fft.process_with_scratch(&mut work.buf, &mut work.scratch);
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
    moments: Option<(f64, f64)>,
    span: f64,
    work: &mut GridWork,
    name: String,
) -> AmplitudeStats {
    let Some((osc_ms, m2)) = moments else {
        return stats_on_grid(ev, None, &[], 0.0, span, name);
    };
    let (h, grid): (f64, &[f64]) = match periodic_grid_len(ev, (osc_ms, m2), span) {
        Some(n) => {
            periodic_grids(ev, None, n, work);
            (span / n as f64, &work.grid)
        }
        None => {
            let n = target_grid_len(osc_ms, m2, span).clamp(MIN_GRID, MAX_GRID);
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
    stats_on_grid(ev, moments, grid, h, span, name)
}

/// The statistics of a signal from its samples `grid[j] = x(j h)` (periodic when the evaluator
/// has multiples), extrema refined; `moments` are its [`grid_moments`], `None` when it does not
/// move (the grid is then not read).
fn stats_on_grid(
    ev: &Evaluator<'_>,
    moments: Option<(f64, f64)>,
    grid: &[f64],
    h: f64,
    span: f64,
    name: String,
) -> AmplitudeStats {
    let mean = ev.mean;
    let rms = (mean * mean + ev.coeffs.iter().map(|c| c.norm_sqr()).sum::<f64>() / 2.0).sqrt();
    let Some((_, m2)) = moments.filter(|_| !grid.is_empty()) else {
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
    let periodic = ev.multiples.is_some();
    let shortfall = h * h / 8.0 * m2;
    let (t_max, max) = refine_extremum(ev, grid, h, periodic, span, shortfall, 1.0);
    let (t_min, min_neg) = refine_extremum(ev, grid, h, periodic, span, shortfall, -1.0);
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

/// Refine the largest value of `sign · x(t)` from grid samples `grid[j] = x(j h)`; returns
/// `(t, sign · x)`.
///
/// A true maximum at `t*` has a grid point within `h/2`, whose value is at least
/// `x(t*) − shortfall`; so only clusters of consecutive grid values within `shortfall` of the
/// grid maximum can hold it, and a cluster whose best value plus `shortfall` does not beat the
/// best refined value so far is skipped (branch and bound).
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
    let threshold = v_best - shortfall;
    // Clusters: runs of consecutive grid points at or above the threshold, as
    // (best value, best index, first index, last index); a run may wrap when periodic.
    let mut clusters: Vec<(f64, usize, usize, usize)> = Vec::new();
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
    // Best first.
    crate::order::sort_by_f64_key(&mut clusters, |c| -c.0);
    clusters.truncate(MAX_CLUSTERS);
    for (bv, bi, first, last) in clusters {
        if bv + shortfall <= best.1 {
            continue;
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
        t = t.clamp(lo, hi);
        for _ in 0..12 {
            let (x, v, a) = ev.eval(t);
            let (x, v, a) = (sign * x, sign * v, sign * a);
            if x > best.1 {
                best = (t, x);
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
