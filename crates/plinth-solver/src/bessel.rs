//! Hankel functions of the second kind of complex argument, as needed by the plane-strain soil reactions.
//!
//! The soil reactions of docs/theory.md §2.2 need `H_0^(2), H_1^(2), H_2^(2)` at `a0* = a0/√(1+2iD)`
//! (times a real wave-speed ratio), i.e. in the fourth quadrant close to the positive real axis.
//! All values are dimensionless. Two methods, each where it is accurate to a few units of the last
//! digit (checked against the Amos TOMS 644 port `complex-bessel` in the tests):
//!
//! - `|z| ≤ 2`: the ascending series of `J_0, J_1` (A&S 9.1.10) and `Y_0, Y_1` (A&S 9.1.11 with
//!   `ψ(k+1) = −γ + H_k`, A&S 6.3.2), combined as `H^(2) = J − iY` (A&S 9.1.4). Every term is at
//!   most `(|z|/2)^{2k}/(k!)² ≤ 1`, so nothing cancels; the loss in `J − iY` is `e^{2|Im z|} ≤ e⁴`.
//! - `|z| > 2`: the Laplace-type integral of `K_ν` (DLMF 10.32.8, `Re ν > −½`, `|ph w| < π`)
//!   `K_ν(w) = √(π/(2w)) e^{−w}/Γ(ν+½) ∫₀^∞ e^{−u} u^{ν−½} (1 + u/(2w))^{ν−½} du`,
//!   taken to `H^(2)_ν(z) = (2i/π) e^{iνπ/2} K_ν(iz)` (DLMF 10.27.8). With `u = t²` the integrand
//!   is an even, Gaussian-damped analytic function of `t` whose nearest singularity
//!   (`t² = −2iz`) lies at distance `≥ √|z| > √2` from the real axis for `z` in the fourth quadrant,
//!   so the trapezoidal rule converges geometrically (Trefethen & Weideman, SIAM Review 56 (2014)
//!   385–458, Thm 5.1: error `~ e^{d² − 2πd/h}` for a strip of half-width `d`). Step `h = 1/4`
//!   and 26 nodes give `e^{2 − 35.5} ≈ 3e-15` at `|z| = 2`, smaller beyond; the Gaussian is below
//!   `1e-16` past `t = 6.25`. No overflow, no loss of precision for any `|z|`.
//!
//! `H_2` follows from the recurrence `H_2 = (2/z) H_1 − H_0` (A&S 9.1.27).
//!
//! Why our own code: these are two fixed orders on one quadrant; the general Amos port
//! (arbitrary order, all quadrants, Airy functions) was a tenth of the page's WebAssembly.

use num_complex::Complex64;
use std::f64::consts::PI;
use std::fmt;

/// Why a Hankel value could not be computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum BesselError {
    /// The argument is zero, where `H_n^(2)` is infinite.
    ZeroArgument,
    /// The argument is NaN or infinite.
    NotFinite,
    /// The argument is outside the closed fourth quadrant (`Re z ≥ 0`, `Im z ≤ 0`), where the
    /// soil's damped wavenumbers lie and where the method is accurate.
    OutsideFourthQuadrant,
    /// `|z|` is so small that `H_1^(2)(z) ~ 2i/(πz)` overflows (below about 1e-308).
    OutOfRange,
}

impl fmt::Display for BesselError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BesselError::ZeroArgument => write!(f, "Hankel function at zero argument"),
            BesselError::NotFinite => write!(f, "Hankel function of a non-finite argument"),
            BesselError::OutsideFourthQuadrant => write!(
                f,
                "Hankel function argument outside the fourth quadrant (needs Re ≥ 0, Im ≤ 0)"
            ),
            BesselError::OutOfRange => write!(f, "Hankel function argument too small"),
        }
    }
}

impl std::error::Error for BesselError {}

/// Euler's constant γ (A&S 6.1.3).
const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// Below this modulus the ascending series is used, above it the trapezoidal integral (see the
/// module documentation for the error of each on its side).
const SERIES_RADIUS: f64 = 2.0;

/// Trapezoidal step in `t` and number of nodes `t = 0, h, …, 25h` of the integral.
const STEP: f64 = 0.25;
const NODES: usize = 26;

/// Series terms: at `|z| ≤ 2` the `k`-th term is below `1/(k!)²`, under 1e-17 from `k = 12`.
const SERIES_TERMS: u32 = 14;

/// `[H_0^(2)(z), H_1^(2)(z), H_2^(2)(z)]`, Hankel functions of the second kind
/// `H_n^(2) = J_n − i Y_n` (dimensionless; `z ≠ 0` in the fourth quadrant).
///
/// With the time factor `e^{iωt}` these are the outgoing waves of docs/theory.md §2.2.
pub fn hankel2_012(z: Complex64) -> Result<[Complex64; 3], BesselError> {
    let scale = (-Complex64::i() * z).exp();
    let h = hankel2_012_scaled(z)?;
    let out = h.map(|v| v * scale);
    finite(out)
}

/// `e^{iz} · [H_0^(2)(z), H_1^(2)(z), H_2^(2)(z)]` (dimensionless; `z ≠ 0` in the fourth quadrant).
///
/// The common factor `e^{iz}` removes the exponential decay of `H^(2)` in the lower half-plane,
/// so ratios such as `H_1/H_0` are accurate for any `|z|`.
pub fn hankel2_012_scaled(z: Complex64) -> Result<[Complex64; 3], BesselError> {
    if !z.re.is_finite() || !z.im.is_finite() {
        return Err(BesselError::NotFinite);
    }
    if z.re == 0.0 && z.im == 0.0 {
        return Err(BesselError::ZeroArgument);
    }
    if z.re < 0.0 || z.im > 0.0 {
        return Err(BesselError::OutsideFourthQuadrant);
    }
    let [h0, h1] = if z.norm() <= SERIES_RADIUS {
        scaled_by_series(z)
    } else {
        scaled_by_integral(z)
    };
    finite([h0, h1, 2.0 / z * h1 - h0])
}

fn finite(h: [Complex64; 3]) -> Result<[Complex64; 3], BesselError> {
    if h.iter().all(|v| v.re.is_finite() && v.im.is_finite()) {
        Ok(h)
    } else {
        Err(BesselError::OutOfRange)
    }
}

/// `e^{iz} [H_0^(2), H_1^(2)]` from the ascending series of `J` and `Y` (A&S 9.1.10, 9.1.11).
fn scaled_by_series(z: Complex64) -> [Complex64; 2] {
    let minus_q = -z * z / 4.0;
    // k-th terms (−q)^k/(k!)² and (−q)^k/(k!(k+1)!), and the harmonic number H_k.
    let (mut t0, mut t1, mut harmonic) = (Complex64::new(1.0, 0.0), Complex64::new(1.0, 0.0), 0.0);
    let (mut j0, mut j1) = (t0, t1);
    // Σ (−1)^{k+1} H_k q^k/(k!)² (A&S 9.1.13) and Σ (ψ(k+1)+ψ(k+2)) (−q)^k/(k!(k+1)!).
    let mut y0_sum = Complex64::new(0.0, 0.0);
    let mut y1_sum = t1 * (1.0 - 2.0 * EULER_GAMMA);
    for k in 1..=SERIES_TERMS {
        let k = f64::from(k);
        harmonic += 1.0 / k;
        t0 *= minus_q / (k * k);
        t1 *= minus_q / (k * (k + 1.0));
        j0 += t0;
        j1 += t1;
        y0_sum -= t0 * harmonic;
        y1_sum += t1 * (2.0 * (harmonic - EULER_GAMMA) + 1.0 / (k + 1.0));
    }
    let half = z / 2.0;
    let log_half = half.ln();
    let j1 = half * j1;
    let y0 = 2.0 / PI * ((log_half + EULER_GAMMA) * j0 + y0_sum);
    let y1 = -2.0 / (PI * z) + 2.0 / PI * log_half * j1 - half / PI * y1_sum;
    let scale = (Complex64::i() * z).exp();
    let i = Complex64::i();
    [scale * (j0 - i * y0), scale * (j1 - i * y1)]
}

/// `e^{iz} [H_0^(2), H_1^(2)]` from DLMF 10.32.8 by the trapezoidal rule in `t = √u`.
fn scaled_by_integral(z: Complex64) -> [Complex64; 2] {
    let w = Complex64::i() * z;
    let inv_2w = 1.0 / (2.0 * w);
    let (mut s0, mut s1) = (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0));
    for k in 0..NODES {
        let t = STEP * k as f64;
        let t2 = t * t;
        let weight = if k == 0 { 0.5 } else { 1.0 } * (-t2).exp();
        let root = (1.0 + t2 * inv_2w).sqrt();
        s0 += weight / root;
        s1 += weight * t2 * root;
    }
    // ∫₀^∞ = h Σ'; the factor 2 is du = 2t dt; Γ(½) = √π, Γ(3/2) = √π/2.
    let common = 2.0 * STEP * Complex64::new(0.0, 2.0 / PI) * (PI / (2.0 * w)).sqrt() / PI.sqrt();
    [common * s0, common * Complex64::i() * 2.0 * s1]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tolerance::{assert_close, Tol};
    use std::f64::consts::PI;

    fn c(re: f64, im: f64) -> Complex64 {
        Complex64::new(re, im)
    }

    /// Abramowitz & Stegun (1964), Table 9.1, rounded to 10 decimals (the digits were re-checked
    /// with mpmath 1.3 at 20 digits).
    /// Columns: x, J0, J1, Y0, Y1.
    const AS_TABLE_9_1: [[f64; 5]; 6] = [
        [
            0.5,
            0.938_469_807_2,
            0.242_268_457_7,
            -0.444_518_733_5,
            -1.471_472_392_7,
        ],
        [
            1.0,
            0.765_197_686_6,
            0.440_050_585_7,
            0.088_256_964_2,
            -0.781_212_821_3,
        ],
        [
            2.0,
            0.223_890_779_1,
            0.576_724_807_8,
            0.510_375_672_6,
            -0.107_032_431_5,
        ],
        [
            5.0,
            -0.177_596_771_3,
            -0.327_579_137_6,
            -0.308_517_625_2,
            0.147_863_143_4,
        ],
        [
            10.0,
            -0.245_935_764_5,
            0.043_472_746_2,
            0.055_671_167_3,
            0.249_015_424_2,
        ],
        [
            15.0,
            -0.014_224_472_8,
            0.205_104_038_6,
            0.205_464_296_0,
            0.021_073_628_0,
        ],
    ];

    #[test]
    fn real_argument_matches_abramowitz_stegun_table_9_1() {
        // The table is printed to 10 digits after the point: 1e-10 absolute is its rounding.
        // On the real axis H^(2) = J − iY (A&S 9.1.4).
        let tol = Tol::abs(1.5e-10);
        for row in AS_TABLE_9_1 {
            let h = hankel2_012(c(row[0], 0.0)).unwrap();
            assert_close("J0 = Re H0", h[0].re, row[1], tol);
            assert_close("Y0 = -Im H0", -h[0].im, row[3], tol);
            assert_close("J1 = Re H1", h[1].re, row[2], tol);
            assert_close("Y1 = -Im H1", -h[1].im, row[4], tol);
        }
    }

    #[test]
    fn negative_imaginary_axis_gives_modified_bessel_k_of_table_9_8() {
        // H_0^(2)(−ix) = (2i/π) K_0(x), H_1^(2)(−ix) = −(2/π) K_1(x) (DLMF 10.27.8);
        // K_0, K_1 at x = 1, 2 from A&S Table 9.8 and at x = 5 from e^x K_n(x) there
        // (10 digits; re-checked with mpmath 1.3). 1e-10 relative is the table's rounding.
        for (x, k0, k1) in [
            (1.0, 0.421_024_438_2, 0.601_907_230_2),
            (2.0, 0.113_893_872_7, 0.139_865_881_8),
            (5.0, 0.003_691_098_334, 0.004_044_613_445),
        ] {
            let h = hankel2_012(c(0.0, -x)).unwrap();
            let tol0 = Tol {
                rel: 1e-9,
                abs: 1e-12,
            };
            assert_close("Re H0(-ix)", h[0].re, 0.0, Tol::abs(1e-12));
            assert_close("Im H0(-ix)", h[0].im, 2.0 / PI * k0, tol0);
            assert_close("Re H1(-ix)", h[1].re, -2.0 / PI * k1, tol0);
            assert_close("Im H1(-ix)", h[1].im, 0.0, Tol::abs(1e-12));
        }
    }

    /// Arguments like the soil's a0* = a0/√(1+2iD), times the wave-speed ratios 1 and 1/η,
    /// from very small to very large modulus, plus the two edges of the quadrant.
    fn soil_like_arguments() -> Vec<Complex64> {
        let mut zs = Vec::new();
        for a0 in [
            1e-4, 0.01, 0.1, 0.3, 1.0, 1.9, 2.1, 3.0, 8.0, 20.0, 60.0, 400.0, 1e4,
        ] {
            for d in [0.0, 0.02, 0.05, 0.2, 0.5, 2.0] {
                for ratio in [1.0, 0.5] {
                    zs.push(c(a0 * ratio, 0.0) / c(1.0, 2.0 * d).sqrt());
                }
            }
            zs.push(c(0.0, -a0));
            zs.push(Complex64::from_polar(a0, -1.2));
        }
        zs
    }

    #[test]
    fn scaled_values_agree_with_the_amos_algorithm() {
        // complex-bessel is a port of D. E. Amos, ACM TOMS 644 (1986): an independent method
        // (uniform asymptotic expansions, Miller recurrence, Wronskian normalisation). Both are
        // accurate to about 1e-15 relative here; 1e-13 allows for Amos' own stated precision.
        let scaled = complex_bessel::Scaling::Exponential;
        for z in soil_like_arguments() {
            let mut amos = [Complex64::new(0.0, 0.0); 3];
            complex_bessel::hankel2_seq_into(0.0, z, scaled, &mut amos).unwrap();
            let ours = hankel2_012_scaled(z).unwrap();
            for n in 0..3 {
                let tol = Tol {
                    rel: 1e-13,
                    abs: 1e-13 * amos[n].norm(),
                };
                let name = format!("H{n}(z = {z})");
                assert_close(&format!("Re {name}"), ours[n].re, amos[n].re, tol);
                assert_close(&format!("Im {name}"), ours[n].im, amos[n].im, tol);
            }
        }
    }

    #[test]
    fn series_and_integral_agree_where_they_meet() {
        // The two methods are independent formulas (A&S 9.1.10-11 vs DLMF 10.32.8). From the
        // switch |z| = 2 to 3 both are valid (14 series terms reach 1e-17 at |z| = 3); the series
        // loses up to e^{2|Im z|} to cancellation in J − iY, the integral ~1e-15.
        for r in [2.0, 2.5, 3.0] {
            for phase in [0.0, -0.3, -0.8, -1.3, -PI / 2.0] {
                let z = Complex64::from_polar(r, phase);
                let (s, i) = (scaled_by_series(z), scaled_by_integral(z));
                for n in 0..2 {
                    let tol = Tol::abs(2e-14 * (2.0 * z.im.abs()).exp() * i[n].norm());
                    assert_close("Re", s[n].re, i[n].re, tol);
                    assert_close("Im", s[n].im, i[n].im, tol);
                }
            }
        }
    }

    #[test]
    fn unscaled_values_differ_by_exactly_the_scale_factor() {
        for z in [c(0.5, -0.1), c(3.0, -0.4), c(12.0, -1.0)] {
            let (h, s) = (hankel2_012(z).unwrap(), hankel2_012_scaled(z).unwrap());
            let f = (Complex64::i() * z).exp();
            for n in 0..3 {
                let tol = Tol::abs(1e-14 * s[n].norm());
                assert_close("Re", (f * h[n]).re, s[n].re, tol);
                assert_close("Im", (f * h[n]).im, s[n].im, tol);
            }
        }
    }

    #[test]
    fn bad_arguments_are_errors_not_panics() {
        assert_eq!(hankel2_012(c(0.0, 0.0)), Err(BesselError::ZeroArgument));
        assert_eq!(
            hankel2_012_scaled(c(f64::NAN, 0.0)),
            Err(BesselError::NotFinite)
        );
        assert_eq!(
            hankel2_012_scaled(c(1.0, f64::INFINITY)),
            Err(BesselError::NotFinite)
        );
        assert_eq!(
            hankel2_012_scaled(c(1.0, 0.5)),
            Err(BesselError::OutsideFourthQuadrant)
        );
        assert_eq!(
            hankel2_012_scaled(c(-1.0, -0.5)),
            Err(BesselError::OutsideFourthQuadrant)
        );
        assert_eq!(
            hankel2_012_scaled(c(1e-310, 0.0)),
            Err(BesselError::OutOfRange)
        );
    }
}
