//! Bessel and Hankel functions of complex argument, as needed by the plane-strain soil reactions.
//!
//! The soil reactions of FORMULAS.md §2.2 need `J_0, J_1, Y_0, Y_1` and the Hankel functions of
//! the second kind `H_0^(2), H_1^(2), H_2^(2)` at `a0* = a0/√(1+2iD)`, i.e. in the fourth quadrant
//! close to the positive real axis. All values are dimensionless.
//!
//! The numbers come from the `complex-bessel` crate, a pure-Rust port of D. E. Amos,
//! *Algorithm 644*, ACM TOMS 12 (1986) 265–273 (no C or Fortran, builds for wasm32). This module
//! only fixes the orders we need, turns the crate's errors into [`BesselError`], and offers the
//! exponentially scaled Hankel values that the reaction *ratios* need (the scale factor cancels,
//! so large hysteretic damping or large `a0` cannot underflow).
//!
//! Tests: Abramowitz & Stegun (1964) Table 9.1 (real argument) and Table 9.8 (`J_n(ix) = iⁿ I_n(x)`),
//! the Wronskian `J_1 Y_0 − J_0 Y_1 = 2/(πz)` (A&S 9.1.16) and the recurrence
//! `H_2 = (2/z) H_1 − H_0` (A&S 9.1.27) at complex `z`, and an independent power series
//! (A&S 9.1.10) written in the test.

use num_complex::Complex64;
use std::fmt;

/// Why a Bessel or Hankel value could not be computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum BesselError {
    /// The argument is zero, where `Y_n` and `H_n` are infinite.
    ZeroArgument,
    /// The argument is NaN or infinite.
    NotFinite,
    /// `|z|` is too small or too large for a finite, meaningful result (Amos' overflow or
    /// total-precision-loss limits, `|z|` beyond about 1e9).
    OutOfRange,
    /// Amos' series or recurrence did not converge (documented as rare; never seen here).
    NoConvergence,
}

impl fmt::Display for BesselError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BesselError::ZeroArgument => write!(f, "Bessel/Hankel function at zero argument"),
            BesselError::NotFinite => write!(f, "Bessel/Hankel function of a non-finite argument"),
            BesselError::OutOfRange => write!(f, "Bessel/Hankel argument out of range"),
            BesselError::NoConvergence => write!(f, "Bessel/Hankel evaluation did not converge"),
        }
    }
}

impl std::error::Error for BesselError {}

fn check(z: Complex64, singular_at_zero: bool) -> Result<(), BesselError> {
    if !z.re.is_finite() || !z.im.is_finite() {
        return Err(BesselError::NotFinite);
    }
    if singular_at_zero && z.re == 0.0 && z.im == 0.0 {
        return Err(BesselError::ZeroArgument);
    }
    Ok(())
}

fn map_err(e: complex_bessel::Error) -> BesselError {
    match e {
        complex_bessel::Error::InvalidInput => BesselError::NotFinite,
        complex_bessel::Error::Overflow | complex_bessel::Error::TotalPrecisionLoss => {
            BesselError::OutOfRange
        }
        complex_bessel::Error::ConvergenceFailure => BesselError::NoConvergence,
    }
}

/// `J_0(z)`, Bessel function of the first kind of order 0 (dimensionless).
pub fn j0(z: Complex64) -> Result<Complex64, BesselError> {
    check(z, false)?;
    complex_bessel::besselj(0.0, z).map_err(map_err)
}

/// `J_1(z)`, Bessel function of the first kind of order 1 (dimensionless).
pub fn j1(z: Complex64) -> Result<Complex64, BesselError> {
    check(z, false)?;
    complex_bessel::besselj(1.0, z).map_err(map_err)
}

/// `Y_0(z)`, Bessel function of the second kind of order 0 (dimensionless; `z ≠ 0`).
pub fn y0(z: Complex64) -> Result<Complex64, BesselError> {
    check(z, true)?;
    complex_bessel::bessely(0.0, z).map_err(map_err)
}

/// `Y_1(z)`, Bessel function of the second kind of order 1 (dimensionless; `z ≠ 0`).
pub fn y1(z: Complex64) -> Result<Complex64, BesselError> {
    check(z, true)?;
    complex_bessel::bessely(1.0, z).map_err(map_err)
}

/// `[H_0^(2)(z), H_1^(2)(z), H_2^(2)(z)]`, Hankel functions of the second kind
/// `H_n^(2) = J_n − i Y_n` (dimensionless; `z ≠ 0`).
///
/// With the time factor `e^{iωt}` these are the outgoing waves of FORMULAS.md §2.2.
pub fn hankel2_012(z: Complex64) -> Result<[Complex64; 3], BesselError> {
    hankel2_seq(z, complex_bessel::Scaling::Unscaled)
}

/// `e^{iz} · [H_0^(2)(z), H_1^(2)(z), H_2^(2)(z)]` (dimensionless; `z ≠ 0`).
///
/// The common factor `e^{iz}` removes the exponential decay of `H^(2)` in the lower half-plane,
/// so ratios such as `H_1/H_0` are accurate for any `|z|` the crate accepts.
pub fn hankel2_012_scaled(z: Complex64) -> Result<[Complex64; 3], BesselError> {
    hankel2_seq(z, complex_bessel::Scaling::Exponential)
}

fn hankel2_seq(
    z: Complex64,
    scaling: complex_bessel::Scaling,
) -> Result<[Complex64; 3], BesselError> {
    check(z, true)?;
    let mut out = [Complex64::new(0.0, 0.0); 3];
    complex_bessel::hankel2_seq_into(0.0, z, scaling, &mut out).map_err(map_err)?;
    Ok(out)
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
        let tol = Tol::abs(1.5e-10);
        for row in AS_TABLE_9_1 {
            let z = c(row[0], 0.0);
            assert_close("J0", j0(z).unwrap().re, row[1], tol);
            assert_close("J1", j1(z).unwrap().re, row[2], tol);
            assert_close("Y0", y0(z).unwrap().re, row[3], tol);
            assert_close("Y1", y1(z).unwrap().re, row[4], tol);
            // H^(2) = J − iY on the real axis (A&S 9.1.4).
            let h = hankel2_012(z).unwrap();
            assert_close("Re H0", h[0].re, row[1], tol);
            assert_close("Im H0", h[0].im, -row[3], tol);
            assert_close("Re H1", h[1].re, row[2], tol);
            assert_close("Im H1", h[1].im, -row[4], tol);
        }
    }

    #[test]
    fn imaginary_argument_gives_modified_bessel_table_9_8() {
        // J_0(ix) = I_0(x), J_1(ix) = i I_1(x) (A&S 9.6.3); I_0(1), I_1(1), I_0(2), I_1(2) from
        // A&S Table 9.8 (10 digits).
        let tol = Tol::abs(1.5e-10);
        for (x, i0, i1) in [
            (1.0, 1.266_065_877_8, 0.565_159_104_0),
            (2.0, 2.279_585_302_3, 1.590_636_854_6),
        ] {
            let z = c(0.0, x);
            let a = j0(z).unwrap();
            let b = j1(z).unwrap();
            assert_close("Re J0(ix)", a.re, i0, tol);
            assert_close("Im J0(ix)", a.im, 0.0, tol);
            assert_close("Re J1(ix)", b.re, 0.0, tol);
            assert_close("Im J1(ix)", b.im, i1, tol);
        }
    }

    /// Arguments like the soil's a0* = a0/√(1+2iD): fourth quadrant, small to large modulus.
    fn soil_like_arguments() -> Vec<Complex64> {
        let mut zs = Vec::new();
        for a0 in [0.01, 0.1, 0.3, 1.0, 3.0, 8.0, 20.0, 60.0] {
            for d in [0.0, 0.05, 0.2, 0.5] {
                zs.push(c(a0, 0.0) / c(1.0, 2.0 * d).sqrt());
            }
        }
        zs.push(c(2.0, 1.5));
        zs.push(c(-1.5, 0.7));
        zs
    }

    #[test]
    fn wronskian_holds_at_complex_arguments() {
        // A&S 9.1.16: J_1 Y_0 − J_0 Y_1 = 2/(πz). Amos is accurate normwise, so compare with a
        // relative tolerance scaled by the sizes of the products involved.
        for z in soil_like_arguments() {
            let (a0, a1, b0, b1) = (
                j0(z).unwrap(),
                j1(z).unwrap(),
                y0(z).unwrap(),
                y1(z).unwrap(),
            );
            let w = a1 * b0 - a0 * b1;
            let expected = 2.0 / (PI * z);
            let scale = (a1 * b0).norm() + (a0 * b1).norm();
            let tol = Tol::abs(1e-13 * scale);
            assert_close("Re W", w.re, expected.re, tol);
            assert_close("Im W", w.im, expected.im, tol);
        }
    }

    #[test]
    fn hankel_is_j_minus_i_y_and_obeys_recurrence() {
        for z in soil_like_arguments() {
            let h = hankel2_012(z).unwrap();
            let i = c(0.0, 1.0);
            let h0 = j0(z).unwrap() - i * y0(z).unwrap();
            let h1 = j1(z).unwrap() - i * y1(z).unwrap();
            let tol0 = Tol::abs(1e-13 * (h[0].norm() + y0(z).unwrap().norm()));
            let tol1 = Tol::abs(1e-13 * (h[1].norm() + y1(z).unwrap().norm()));
            assert_close("Re H0", h[0].re, h0.re, tol0);
            assert_close("Im H0", h[0].im, h0.im, tol0);
            assert_close("Re H1", h[1].re, h1.re, tol1);
            assert_close("Im H1", h[1].im, h1.im, tol1);
            // A&S 9.1.27: H_2 = (2/z) H_1 − H_0.
            let rec = 2.0 / z * h[1] - h[0];
            let tol2 = Tol::abs(1e-13 * (rec.norm() + h[0].norm()));
            assert_close("Re H2", h[2].re, rec.re, tol2);
            assert_close("Im H2", h[2].im, rec.im, tol2);
            // Scaled values differ by exactly e^{iz}.
            let s = hankel2_012_scaled(z).unwrap();
            let f = (i * z).exp();
            for n in 0..3 {
                let tol = Tol::abs(1e-13 * s[n].norm());
                assert_close("Re scaled", s[n].re, (f * h[n]).re, tol);
                assert_close("Im scaled", s[n].im, (f * h[n]).im, tol);
            }
        }
    }

    #[test]
    fn small_argument_agrees_with_independent_power_series() {
        // A&S 9.1.10: J_n(z) = (z/2)^n Σ_k (−z²/4)^k / (k! (n+k)!), summed here to 40 terms,
        // which converges to machine precision for |z| ≤ 3.
        fn series(n: i32, z: Complex64) -> Complex64 {
            let q = -z * z / 4.0;
            let mut term = (z / 2.0).powi(n) / (1..=n).map(f64::from).product::<f64>();
            let mut sum = term;
            for k in 1..40 {
                term = term * q / (f64::from(k) * f64::from(n + k));
                sum += term;
            }
            sum
        }
        for z in [c(0.3, -0.1), c(1.0, -0.4), c(2.5, -1.0), c(3.0, 0.0)] {
            let tol = Tol::abs(1e-14);
            assert_close("Re J0", j0(z).unwrap().re, series(0, z).re, tol);
            assert_close("Im J0", j0(z).unwrap().im, series(0, z).im, tol);
            assert_close("Re J1", j1(z).unwrap().re, series(1, z).re, tol);
            assert_close("Im J1", j1(z).unwrap().im, series(1, z).im, tol);
        }
    }

    #[test]
    fn zero_and_non_finite_arguments_are_errors_not_panics() {
        assert_eq!(y0(c(0.0, 0.0)), Err(BesselError::ZeroArgument));
        assert_eq!(hankel2_012(c(0.0, 0.0)), Err(BesselError::ZeroArgument));
        assert_eq!(j0(c(f64::NAN, 0.0)), Err(BesselError::NotFinite));
        assert_close("J0(0)", j0(c(0.0, 0.0)).unwrap().re, 1.0, Tol::abs(0.0));
    }
}
