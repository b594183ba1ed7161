//! The harmonic solves of a steady state: `Z(ω_k) X_k = F_k` for every distinct load harmonic,
//! one LU factorisation each (`crate::complex_lu`), size-specialised for the 6-DOF rigid block;
//! every response checked for the representable range before it is returned.

use crate::complex_lu::{inverse_norm1, lu_factor, lu_solve, norm1};
use crate::error::SolveError;
use crate::fourier::LoadSpectrum;
use crate::range::{self, OutOfRange, Quantity};
use crate::steady_state::{HarmonicResponse, SteadyStateOptions, Stiffness, SINGULAR_RCOND};
use crate::system::DynamicStiffness;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// `Z(ω)` ready to be written row-major into a buffer: constant matrices are copied once into
/// flat row-major arrays so that filling is a tight loop.
pub(crate) enum Filler<'a> {
    Linear {
        k: Vec<f64>,
        m: Vec<f64>,
        c: Vec<f64>,
    },
    Dynamic(&'a dyn DynamicStiffness),
}

impl<'a> Filler<'a> {
    pub(crate) fn new(z: Stiffness<'a>) -> Self {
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

/// Result of the loop over harmonics: responses and `(ω, rcond)` of ill-conditioned solves.
pub(crate) type HarmonicsOut = (Vec<HarmonicResponse>, Vec<(f64, f64)>);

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
            return Err(diagnose_response_out_of_range(
                filler,
                w,
                n,
                Some(0.0),
                a,
                perm,
                col,
                tmp,
            ));
        }
        let rcond = if options.check_conditioning {
            let r = 1.0 / (norm * inverse_norm1(a, perm, n, col, tmp));
            if r.is_infinite() || r.is_nan() || r < SINGULAR_RCOND {
                // ‖Z‖·‖Z⁻¹‖ underflowed or overflowed, or Z is singular.
                return Err(diagnose_response_out_of_range(
                    filler,
                    w,
                    n,
                    Some(if r.is_infinite() { 1.0 } else { 0.0 }),
                    a,
                    perm,
                    col,
                    tmp,
                ));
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
        if !response_in_range(&rhs[..n]) {
            return Err(diagnose_response_out_of_range(
                filler, w, n, rcond, a, perm, col, tmp,
            ));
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

/// Why a harmonic's solve failed or its response left the range: `Z(ω)` itself not finite (`ω² M`
/// or the supports' impedance overflowed: out of range, not a resonance), else singular (a
/// resonance) or well conditioned with a response out of range, told apart by the condition
/// number `rcond` (estimated here if the options skipped it). Rare, so kept out of line: the
/// common path then scans nothing more than the solve itself.
#[inline(never)]
#[cold]
#[allow(clippy::too_many_arguments)]
fn diagnose_response_out_of_range(
    filler: &Filler<'_>,
    w: f64,
    n: usize,
    rcond: Option<f64>,
    a: &mut [Complex64],
    perm: &mut [usize],
    col: &mut [Complex64],
    tmp: &mut [Complex64],
) -> SolveError {
    filler.fill(w, n, a);
    if a[..n * n]
        .iter()
        .any(|c| !(c.re.is_finite() && c.im.is_finite()))
    {
        return OutOfRange::new(Quantity::HarmonicResponse).into();
    }
    let r = match rcond {
        Some(r) => r,
        None => {
            let norm = norm1(a, n);
            if lu_factor(a, perm, n) {
                1.0 / (norm * inverse_norm1(a, perm, n, col, tmp))
            } else {
                0.0
            }
        }
    };
    if r >= SINGULAR_RCOND {
        OutOfRange::new(Quantity::HarmonicResponse).into()
    } else {
        SolveError::SingularHarmonic { omega_rad_s: w }
    }
}

/// Whether a complex response is finite with a scale in range ([`crate::range`]).
fn response_in_range(x: &[Complex64]) -> bool {
    let largest = x
        .iter()
        .map(|c| c.re.abs().max(c.im.abs()))
        .fold(
            0.0,
            |a: f64, b| if b.is_nan() { f64::NAN } else { a.max(b) },
        );
    range::in_range(largest)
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
pub(crate) fn solve_harmonics(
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
