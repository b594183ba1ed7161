//! Fourier coefficients of periodic time laws (FFT of tables, exact harmonics) and merging of equal frequencies.
//!
//! Seed Eq. 7 writes a periodic load as `a0/2 + Σ (a_k cos kωt + b_k sin kωt)` with the
//! coefficients as integrals over one period. For a table sampled uniformly over its period the
//! integrals are taken **exactly for the table's trigonometric interpolant**, the unique
//! trigonometric polynomial of degree ≤ N/2 through the N samples: its coefficients are the discrete
//! Fourier transform of the samples, `c_k = (1/N) Σ_j f_j e^{−2πi jk/N}` (Briggs & Henson, *The
//! DFT*, SIAM 1995, §2.3; trapezoidal rule on a periodic function). In the complex-amplitude
//! convention of this crate (`a cos ωt + b sin ωt = Re(X e^{iωt})`, `X = a − i b`) harmonic `k`
//! has `X_k = 2 c_k` for `0 < k < N/2`. For even N the Nyquist term `k = N/2` is `c_{N/2} cos(N/2 · ωt)`
//! (its sine part vanishes at every sample and is taken as zero, the usual symmetric choice), so
//! `X_{N/2} = c_{N/2}`, real.
//!
//! The DFT is [`crate::fft`]'s (radix-2, and Bluestein's algorithm for other lengths). Harmonic terms are taken as given; a constant adds to the mean.

use crate::error::{InputProblem, SolveError};
use crate::load::{LoadComponent, LoadSelection, SampledPeriod, TimeLaw};
use crate::range::{OutOfRange, Quantity};
use nalgebra::DVector;
use num_complex::Complex64;
use std::f64::consts::TAU;

/// The Fourier series of one table: mean and complex amplitudes of harmonics `1..=K`.
#[derive(Clone, Debug, PartialEq)]
pub struct TableSpectrum {
    /// Period τ of the table (s).
    pub period_s: f64,
    /// Mean value `a0/2` (N or N·m).
    pub mean: f64,
    /// `coefficients[k-1]` is `X_k` of harmonic `k` (circular frequency `k · 2π/τ` rad/s), in the
    /// crate's complex-amplitude convention (N or N·m). `K = ⌊N/2⌋`.
    pub coefficients: Vec<Complex64>,
}

impl TableSpectrum {
    /// Circular frequency of harmonic `k` (rad/s).
    pub fn omega_rad_s(&self, k: usize) -> f64 {
        k as f64 * TAU / self.period_s
    }

    /// Value of the trigonometric interpolant (truncated to the first `max_harmonics` harmonics
    /// when given) at time `t_s` (s), by direct summation (N or N·m).
    pub fn value_at(&self, t_s: f64, max_harmonics: Option<usize>) -> f64 {
        let k_max = max_harmonics
            .unwrap_or(usize::MAX)
            .min(self.coefficients.len());
        let w = TAU / self.period_s;
        let step = Complex64::from_polar(1.0, w * t_s);
        let mut rot = step;
        let mut sum = self.mean;
        for x in &self.coefficients[..k_max] {
            sum += (x * rot).re;
            rot *= step;
        }
        sum
    }
}

/// Fourier series of a uniformly sampled period: the exact coefficients of its trigonometric
/// interpolant (module doc), computed by FFT. The table must have ≥ 1 sample and a positive period
/// (guaranteed by [`crate::case::law`]); an empty table gives a zero series.
pub fn table_spectrum(table: &SampledPeriod) -> TableSpectrum {
    let n = table.samples.len();
    if n == 0 {
        return TableSpectrum {
            period_s: table.period_s,
            mean: 0.0,
            coefficients: Vec::new(),
        };
    }
    let mut buf: Vec<Complex64> = table
        .samples
        .iter()
        .map(|&v| Complex64::new(v, 0.0))
        .collect();
    crate::fft::forward(n).process(&mut buf);
    let inv_n = 1.0 / n as f64;
    let k_max = n / 2;
    let coefficients = (1..=k_max)
        .map(|k| {
            let c = buf[k] * inv_n;
            if 2 * k == n {
                // Nyquist term: cos only, coefficient c_{N/2} (real for real samples).
                Complex64::new(c.re, 0.0)
            } else {
                2.0 * c
            }
        })
        .collect();
    TableSpectrum {
        period_s: table.period_s,
        mean: buf[0].re * inv_n,
        coefficients,
    }
}

/// The smallest number of harmonics `K` such that dropping all harmonics above `K` changes the
/// series by at most `rel_accuracy` times the largest sample magnitude at any time.
///
/// The bound used is the tail sum `Σ_{k>K} |X_k| ≥ max_t |f(t) − f_K(t)|` (triangle inequality),
/// so the count is conservative.
pub fn harmonics_needed(spectrum: &TableSpectrum, samples: &[f64], rel_accuracy: f64) -> usize {
    let peak = samples.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let allowed = rel_accuracy.max(0.0) * peak;
    let mut tail: f64 = spectrum.coefficients.iter().map(|x| x.norm()).sum();
    for (k, x) in spectrum.coefficients.iter().enumerate() {
        if tail <= allowed {
            return k;
        }
        tail -= x.norm();
    }
    spectrum.coefficients.len()
}

/// The spectrum of one scalar time law: mean, harmonic terms, and its periods for the common period.
#[derive(Clone, Debug, PartialEq)]
pub struct LawSpectrum {
    /// Mean value (N or N·m).
    pub mean: f64,
    /// `(omega_rad_s, X)` pairs: circular frequency (rad/s) > 0 and complex amplitude (N or N·m).
    pub terms: Vec<(f64, Complex64)>,
    /// The fundamental circular frequencies (rad/s) whose common period is the law's period:
    /// `2π/τ` for a table, every term's ω for harmonic terms, none for a constant.
    pub fundamentals_rad_s: Vec<f64>,
}

/// The spectrum of a time law; tables keep at most `max_harmonics` harmonics when given.
pub fn law_spectrum(law: &TimeLaw, max_harmonics: Option<usize>) -> LawSpectrum {
    match law {
        TimeLaw::Constant(v) => LawSpectrum {
            mean: *v,
            terms: Vec::new(),
            fundamentals_rad_s: Vec::new(),
        },
        TimeLaw::Harmonics(terms) => LawSpectrum {
            mean: 0.0,
            terms: terms
                .iter()
                .map(|t| (t.omega_rad_s, Complex64::new(t.cos, -t.sin)))
                .collect(),
            fundamentals_rad_s: terms.iter().map(|t| t.omega_rad_s).collect(),
        },
        TimeLaw::Table(table) => {
            let s = table_spectrum(table);
            let k_max = max_harmonics
                .unwrap_or(usize::MAX)
                .min(s.coefficients.len());
            LawSpectrum {
                mean: s.mean,
                terms: (1..=k_max)
                    .map(|k| (s.omega_rad_s(k), s.coefficients[k - 1]))
                    .collect(),
                fundamentals_rad_s: vec![TAU / table.period_s],
            }
        }
    }
}

/// One distinct load frequency with the load vector on all DOFs.
#[derive(Clone, Debug, PartialEq)]
pub struct LoadHarmonic {
    /// Circular frequency (rad/s), > 0.
    pub omega_rad_s: f64,
    /// Complex load amplitude per DOF (N or N·m), `F(t) = Re(force · e^{iωt})`.
    pub force: DVector<Complex64>,
}

/// The whole load as a Fourier series on the DOFs: mean vector and merged distinct harmonics.
#[derive(Clone, Debug, PartialEq)]
pub struct LoadSpectrum {
    /// Mean load per DOF (N or N·m).
    pub mean: DVector<f64>,
    /// Distinct harmonics in increasing frequency, coincident ones merged.
    pub harmonics: Vec<LoadHarmonic>,
    /// Fundamental circular frequencies of all components (rad/s), for the common period.
    pub fundamentals_rad_s: Vec<f64>,
}

/// Merge the components' spectra into one [`LoadSpectrum`] on `n_dof` DOFs.
///
/// Harmonics whose frequencies agree within `merge_rel_tol` (relative) are one frequency (the
/// lowest of the group is kept); harmonics whose load vector is exactly zero are dropped. Tables
/// keep at most `max_harmonics` harmonics when given. A pattern of the wrong length or a
/// non-finite value is an [`SolveError::Invalid`] naming `loads[i]`.
pub fn load_spectrum(
    loads: &[LoadComponent],
    n_dof: usize,
    max_harmonics: Option<usize>,
    merge_rel_tol: f64,
) -> Result<LoadSpectrum, SolveError> {
    selected_load_spectrum(
        loads,
        LoadSelection::All,
        n_dof,
        max_harmonics,
        merge_rel_tol,
    )
}

/// [`load_spectrum`] of the loads `selection` takes (the others left out, as if zero; a
/// problem still names a load by its place in `loads`).
pub fn selected_load_spectrum(
    loads: &[LoadComponent],
    selection: LoadSelection,
    n_dof: usize,
    max_harmonics: Option<usize>,
    merge_rel_tol: f64,
) -> Result<LoadSpectrum, SolveError> {
    let mut problems = Vec::new();
    let mut mean = DVector::<f64>::zeros(n_dof);
    let mut raw: Vec<(f64, usize, Complex64)> = Vec::new();
    let mut fundamentals = Vec::new();
    let mut spectra = Vec::with_capacity(loads.len());
    for (i, load) in loads.iter().enumerate() {
        if !selection.includes(load) {
            continue;
        }
        if load.pattern.len() != n_dof {
            problems.push(InputProblem::new(
                format!("loads[{i}]"),
                format!(
                    "load `{}` acts on {} DOFs but the system has {n_dof}",
                    load.name,
                    load.pattern.len()
                ),
            ));
            continue;
        }
        if load.pattern.iter().any(|v| !v.is_finite()) {
            problems.push(InputProblem::new(
                format!("loads[{i}]"),
                format!("load `{}` has a non-finite pattern", load.name),
            ));
            continue;
        }
        let s = law_spectrum(&load.law, max_harmonics);
        if !s.mean.is_finite()
            || s.terms
                .iter()
                .any(|(w, x)| !(w.is_finite() && *w > 0.0 && x.re.is_finite() && x.im.is_finite()))
        {
            problems.push(InputProblem::new(
                format!("loads[{i}]"),
                format!(
                    "load `{}` has a non-finite value or a non-positive frequency",
                    load.name
                ),
            ));
            continue;
        }
        spectra.push((i, s));
    }
    if !problems.is_empty() {
        return Err(SolveError::Invalid(problems));
    }
    for (i, s) in &spectra {
        let pattern = &loads[*i].pattern;
        mean.axpy(s.mean, pattern, 1.0);
        for &(w, x) in &s.terms {
            raw.push((w, *i, x));
        }
        fundamentals.extend_from_slice(&s.fundamentals_rad_s);
    }
    crate::order::sort_by_f64_key(&mut raw, |r| r.0);
    let mut harmonics: Vec<LoadHarmonic> = Vec::new();
    let mut group_start = f64::NAN;
    for (w, i, x) in raw {
        let pattern = &loads[i].pattern;
        let same = harmonics.last().is_some() && (w - group_start).abs() <= merge_rel_tol * w;
        if !same {
            group_start = w;
            harmonics.push(LoadHarmonic {
                omega_rad_s: w,
                force: DVector::zeros(n_dof),
            });
        }
        let h = harmonics.last_mut().expect("pushed above");
        for (f, p) in h.force.iter_mut().zip(pattern.iter()) {
            *f += x * *p;
        }
    }
    harmonics.retain(|h| h.force.iter().any(|f| f.re != 0.0 || f.im != 0.0));
    // Loads valid one by one can overflow when summed (two constant loads of 1e308 N), and a
    // sum out of range overflows the response (crate::range).
    let in_range =
        |h: &LoadHarmonic| crate::range::scale_in_range(h.force.iter().flat_map(|f| [f.re, f.im]));
    if !crate::range::scale_in_range(mean.iter()) || !harmonics.iter().all(in_range) {
        return Err(OutOfRange::new(Quantity::LoadSum).into());
    }
    Ok(LoadSpectrum {
        mean,
        harmonics,
        fundamentals_rad_s: fundamentals,
    })
}

/// The best rational approximation `p/q` of `x > 0` with `q ≤ max_den` and
/// `|x − p/q| ≤ rel_tol · x`, from the continued-fraction convergents (Khinchin, *Continued
/// Fractions*, 1964, Thm. 9: convergents are best approximations).
pub fn rational_approximation(x: f64, rel_tol: f64, max_den: u64) -> Option<(u64, u64)> {
    if !(x.is_finite() && x > 0.0) {
        return None;
    }
    let (mut p0, mut q0, mut p1, mut q1) = (0u128, 1u128, 1u128, 0u128);
    let mut r = x;
    for _ in 0..64 {
        let a = r.floor();
        if a > 1e18 {
            return None;
        }
        let a = a as u128;
        let p2 = a.checked_mul(p1)?.checked_add(p0)?;
        let q2 = a.checked_mul(q1)?.checked_add(q0)?;
        if q2 > max_den as u128 {
            return None;
        }
        if (x - p2 as f64 / q2 as f64).abs() <= rel_tol * x {
            return Some((p2 as u64, q2 as u64));
        }
        (p0, q0, p1, q1) = (p1, q1, p2, q2);
        let frac = r - a as f64;
        if frac <= 0.0 {
            return None;
        }
        r = 1.0 / frac;
    }
    None
}

fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

/// The largest circular frequency ω0 (rad/s) of which every given frequency is an integer
/// multiple, each ratio matched within `rel_tol`, or `None` when the frequencies are not rational
/// multiples of each other with denominators ≤ `max_den` (the load is then quasi-periodic).
/// The common period is `2π/ω0`, the least common multiple of the periods `2π/ω_i`.
pub fn common_fundamental(omegas_rad_s: &[f64], rel_tol: f64, max_den: u64) -> Option<f64> {
    let w_ref = *omegas_rad_s.first()?;
    let mut g_num = 0u64;
    let mut l_den = 1u64;
    for &w in omegas_rad_s {
        let (p, q) = rational_approximation(w / w_ref, rel_tol, max_den)?;
        let g = gcd(p, q);
        let (p, q) = (p / g, q / g);
        g_num = gcd(g_num, p);
        l_den = (l_den / gcd(l_den, q)).checked_mul(q)?;
        if l_den > max_den {
            return None;
        }
    }
    Some(w_ref * g_num as f64 / l_den as f64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tolerance::{assert_close, Tol};

    #[test]
    fn interpolant_reproduces_samples_odd_and_even() {
        for n in [5usize, 8, 18, 144] {
            let samples: Vec<f64> = (0..n)
                .map(|j| (j as f64 * 0.7).sin() + (j as f64).powi(2) / 50.0)
                .collect();
            let s = table_spectrum(&SampledPeriod {
                period_s: 0.12,
                samples: samples.clone(),
            });
            for (j, v) in samples.iter().enumerate() {
                // Interpolation is exact; 1e-11 absolute allows FFT and summation round-off on values up
                // to ~400 (144 terms of ~1e-16 relative error each).
                let t = j as f64 * 0.12 / n as f64;
                assert_close("sample", s.value_at(t, None), *v, Tol::abs(1e-11));
            }
        }
    }

    #[test]
    fn pure_cosine_table_has_one_harmonic() {
        let n = 16;
        let samples: Vec<f64> = (0..n)
            .map(|j| 3.0 * (TAU * 2.0 * j as f64 / n as f64 - 0.4).cos())
            .collect();
        let s = table_spectrum(&SampledPeriod {
            period_s: 1.0,
            samples: samples.clone(),
        });
        // 3 cos(2ωt − 0.4) has X_2 = 3 e^{−0.4 i}; round-off only.
        assert_close(
            "re",
            s.coefficients[1].re,
            3.0 * 0.4_f64.cos(),
            Tol::abs(1e-14),
        );
        assert_close(
            "im",
            s.coefficients[1].im,
            -3.0 * 0.4_f64.sin(),
            Tol::abs(1e-14),
        );
        for (k, x) in s.coefficients.iter().enumerate() {
            if k != 1 {
                assert!(x.norm() < 1e-14, "harmonic {} = {x}", k + 1);
            }
        }
        assert_eq!(harmonics_needed(&s, &samples, 1e-6), 2);
    }

    #[test]
    fn nyquist_term_is_cos_only() {
        // (+1, −1, +1, −1) is cos(2 · 2π t/τ) sampled at 4 points.
        let s = table_spectrum(&SampledPeriod {
            period_s: 1.0,
            samples: vec![1.0, -1.0, 1.0, -1.0],
        });
        assert_eq!(s.coefficients.len(), 2);
        assert_close("X2", s.coefficients[1].re, 1.0, Tol::abs(1e-15));
        assert_eq!(s.coefficients[1].im, 0.0);
    }

    #[test]
    fn common_fundamental_of_the_seed_loads() {
        // Eq. 14: 10, 50, 40 rad/s → 10 rad/s; engine: 90° and 720° at 1000 rpm → 0.12 s.
        let w = common_fundamental(&[10.0, 50.0, 40.0], 1e-9, 10_000).unwrap();
        assert_close("w0", w, 10.0, Tol::rel(1e-15));
        let w = common_fundamental(&[TAU / 0.015, TAU / 0.12], 1e-9, 10_000).unwrap();
        assert_close("w0", w, TAU / 0.12, Tol::rel(1e-14));
        assert_eq!(
            common_fundamental(&[1.0, std::f64::consts::SQRT_2], 1e-9, 10_000),
            None
        );
    }
}
