//! Plane-strain soil reactions S_w, S_u, S_t on a rigid disk (Novak 1974; Novak, Nogami & Aboul-Ella 1978).
//!
//! A rigid, massless disk of radius `r0` in an infinite plane-strain viscoelastic medium moves
//! harmonically with time factor `e^{iωt}`. Its reaction per unit length of pile is
//! `G · S · (displacement)` for vertical (`S_w`) and horizontal (`S_u`) motion and
//! `G r0² · S_t · (rotation)` for torsion. `S = S_1 + i S_2` is dimensionless; `S_1` is the
//! stiffness and `S_2` the (radiation plus material) damping part. The argument is the
//! dimensionless frequency `a0 = ω r0 / V_s`, `V_s = √(G/ρ)`.
//!
//! Formulas (docs/theory.md §2.2, re-derived there from the wave potentials; Novak 1974,
//! *Can. Geotech. J.* 11:574–598; Novak, Nogami & Aboul-Ella 1978, *J. Eng. Mech. Div.* ASCE
//! 104(EM4):953–959), with `H_n = H_n^(2)`, hysteretic damping ratio `D`, `G* = G(1+2iD)`,
//! `a = a0* = a0/√(1+2iD)`, `η = V_p/V_s = √((2−2ν)/(1−2ν))` and `b = a/η`:
//!
//! ```text
//! S_w = (1+2iD) · 2π a H1(a)/H0(a)
//! S_t = (1+2iD) · 2π a H2(a)/H1(a)
//! S_u = (1+2iD) · π a² [4 H1(b)H1(a) − a H0(a)H1(b) − b H0(b)H1(a)]
//!                     / [a H0(a)H1(b) + b H0(b)H1(a) − a b H0(a)H0(b)]
//! ```
//!
//! Every term of these ratios holds the same number of Hankel factors of each argument, so the
//! exponentially scaled Hankel values of [`crate::bessel`] are used: no underflow at large `a0`
//! or large `D`.
//!
//! At `a0 = 0` the functions return the limits: `S_w = S_u = 0` (there is no static
//! plane-strain stiffness; the approach is logarithmic, docs/theory.md §2.2) and
//! `S_t = 4π(1+2iD)` (the exact static torsion of a cylinder).

use crate::bessel::{self, BesselError};
use num_complex::Complex64;
use std::f64::consts::PI;
use std::fmt;

/// Why a plane-strain reaction could not be evaluated.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum ReactionError {
    /// A parameter is outside its physical range; the message names it and its value.
    InvalidInput(String),
    /// The Bessel/Hankel evaluation failed (argument out of range).
    Bessel(BesselError),
}

impl fmt::Display for ReactionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReactionError::InvalidInput(m) => write!(f, "{m}"),
            ReactionError::Bessel(e) => write!(f, "plane-strain soil reaction: {e}"),
        }
    }
}

impl std::error::Error for ReactionError {}

impl From<BesselError> for ReactionError {
    fn from(e: BesselError) -> Self {
        ReactionError::Bessel(e)
    }
}

fn check_common(a0: f64, damping_ratio: f64) -> Result<(), ReactionError> {
    if !(a0.is_finite() && a0 >= 0.0) {
        return Err(ReactionError::InvalidInput(format!(
            "dimensionless frequency a0 must be finite and >= 0 (got {a0})"
        )));
    }
    if !(damping_ratio.is_finite() && damping_ratio >= 0.0) {
        return Err(ReactionError::InvalidInput(format!(
            "soil hysteretic damping ratio D must be finite and >= 0 (got {})",
            crate::number::short(damping_ratio)
        )));
    }
    Ok(())
}

/// `1 + 2iD`: the complex modulus factor of hysteretic damping (dimensionless).
fn complex_modulus(damping_ratio: f64) -> Complex64 {
    Complex64::new(1.0, 2.0 * damping_ratio)
}

/// `a0* = a0/√(1+2iD)` (dimensionless), in the fourth quadrant.
fn damped_argument(a0: f64, damping_ratio: f64) -> Complex64 {
    Complex64::new(a0, 0.0) / complex_modulus(damping_ratio).sqrt()
}

/// Ratio of P-wave to S-wave velocity `η = √((2−2ν)/(1−2ν))` (dimensionless), for `0 ≤ ν < 0.5`.
pub fn wave_speed_ratio(poisson_ratio: f64) -> f64 {
    ((2.0 - 2.0 * poisson_ratio) / (1.0 - 2.0 * poisson_ratio)).sqrt()
}

/// Vertical (antiplane) reaction `S_w(a0, D)` (dimensionless); the force per unit length is
/// `G S_w w`.
pub fn vertical(a0: f64, damping_ratio: f64) -> Result<Complex64, ReactionError> {
    check_common(a0, damping_ratio)?;
    if a0 == 0.0 {
        return Ok(Complex64::new(0.0, 0.0));
    }
    let a = damped_argument(a0, damping_ratio);
    let h = bessel::hankel2_012_scaled(a)?;
    Ok(complex_modulus(damping_ratio) * 2.0 * PI * a * h[1] / h[0])
}

/// Torsional reaction `S_t(a0, D)` (dimensionless); the moment per unit length is
/// `G r0² S_t φ`.
pub fn torsion(a0: f64, damping_ratio: f64) -> Result<Complex64, ReactionError> {
    check_common(a0, damping_ratio)?;
    let g = complex_modulus(damping_ratio);
    if a0 == 0.0 {
        return Ok(g * 4.0 * PI);
    }
    let a = damped_argument(a0, damping_ratio);
    let h = bessel::hankel2_012_scaled(a)?;
    Ok(g * 2.0 * PI * a * h[2] / h[1])
}

/// Horizontal reaction `S_u(a0, ν, D)` (dimensionless); the force per unit length is `G S_u u`.
/// Needs `0 ≤ ν < 0.5` (at ν = 0.5 the P-wave speed is infinite).
pub fn horizontal(
    a0: f64,
    poisson_ratio: f64,
    damping_ratio: f64,
) -> Result<Complex64, ReactionError> {
    check_common(a0, damping_ratio)?;
    if !(poisson_ratio.is_finite() && (0.0..0.5).contains(&poisson_ratio)) {
        return Err(ReactionError::InvalidInput(format!(
            "soil Poisson's ratio must be in [0, 0.5) for the plane-strain reaction (got {})",
            crate::number::short(poisson_ratio)
        )));
    }
    if a0 == 0.0 {
        return Ok(Complex64::new(0.0, 0.0));
    }
    let a = damped_argument(a0, damping_ratio);
    let b = a / wave_speed_ratio(poisson_ratio);
    let ha = bessel::hankel2_012_scaled(a)?;
    let hb = bessel::hankel2_012_scaled(b)?;
    let num = 4.0 * hb[1] * ha[1] - a * ha[0] * hb[1] - b * hb[0] * ha[1];
    let den = a * ha[0] * hb[1] + b * hb[0] * ha[1] - a * b * ha[0] * hb[0];
    Ok(complex_modulus(damping_ratio) * PI * a * a * num / den)
}

/// The three reactions at one depth, sharing their Hankel evaluations (dimensionless).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reactions {
    /// Vertical reaction `S_w` (force per length per displacement, in units of G).
    pub vertical: Complex64,
    /// Horizontal reaction `S_u` (force per length per displacement, in units of G).
    pub horizontal: Complex64,
    /// Torsional reaction `S_t` (moment per length per rotation, in units of G r0²).
    pub torsion: Complex64,
}

/// `S_w`, `S_u` and `S_t` at once (same formulas as [`vertical`], [`horizontal`], [`torsion`]),
/// with two Hankel evaluations instead of four.
pub fn reactions(
    a0: f64,
    poisson_ratio: f64,
    damping_ratio: f64,
) -> Result<Reactions, ReactionError> {
    check_common(a0, damping_ratio)?;
    if !(poisson_ratio.is_finite() && (0.0..0.5).contains(&poisson_ratio)) {
        return Err(ReactionError::InvalidInput(format!(
            "soil Poisson's ratio must be in [0, 0.5) for the plane-strain reaction (got {})",
            crate::number::short(poisson_ratio)
        )));
    }
    let g = complex_modulus(damping_ratio);
    if a0 == 0.0 {
        let zero = Complex64::new(0.0, 0.0);
        return Ok(Reactions {
            vertical: zero,
            horizontal: zero,
            torsion: g * 4.0 * PI,
        });
    }
    let a = damped_argument(a0, damping_ratio);
    let b = a / wave_speed_ratio(poisson_ratio);
    let ha = bessel::hankel2_012_scaled(a)?;
    let hb = bessel::hankel2_012_scaled(b)?;
    let num = 4.0 * hb[1] * ha[1] - a * ha[0] * hb[1] - b * hb[0] * ha[1];
    let den = a * ha[0] * hb[1] + b * hb[0] * ha[1] - a * b * ha[0] * hb[0];
    Ok(Reactions {
        vertical: g * 2.0 * PI * a * ha[1] / ha[0],
        horizontal: g * PI * a * a * num / den,
        torsion: g * 2.0 * PI * a * ha[2] / ha[1],
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tolerance::{assert_close, Tol};

    #[test]
    fn elastic_vertical_matches_the_real_form_with_j_and_y() {
        // docs/theory.md §2.2 elastic form: S_w1 = 2π a0 (J1J0 + Y1Y0)/(J0² + Y0²),
        // S_w2 = 4/(J0² + Y0²); it uses J and Y from the Amos TOMS 644 port (complex-bessel), an
        // independent method. 1e-12 relative: both are double-precision evaluations of the same number.
        for a0 in [0.05, 0.3, 1.0, 2.5, 7.0] {
            let z = Complex64::new(a0, 0.0);
            let (j0, j1, y0, y1) = (
                complex_bessel::besselj(0.0, z).unwrap().re,
                complex_bessel::besselj(1.0, z).unwrap().re,
                complex_bessel::bessely(0.0, z).unwrap().re,
                complex_bessel::bessely(1.0, z).unwrap().re,
            );
            let den = j0 * j0 + y0 * y0;
            let s = vertical(a0, 0.0).unwrap();
            assert_close(
                "S_w1",
                s.re,
                2.0 * PI * a0 * (j1 * j0 + y1 * y0) / den,
                Tol::rel(1e-12),
            );
            assert_close("S_w2", s.im, 4.0 / den, Tol::rel(1e-12));
        }
    }

    #[test]
    fn high_frequency_dashpot_asymptotes() {
        // docs/theory.md §2.2: S_w2/a0 → 2π, S_t2/a0 → 2π, S_u2/a0 → π(1+η). The Hankel expansion
        // (A&S 9.2.7–9.2.10) gives corrections of order 1/a0² in the ratios, so at a0 = 400 they
        // are below 1e-5; 1e-4 relative leaves room.
        let a0 = 400.0;
        let tol = Tol::rel(1e-4);
        assert_close("S_w2/a0", vertical(a0, 0.0).unwrap().im / a0, 2.0 * PI, tol);
        assert_close("S_t2/a0", torsion(a0, 0.0).unwrap().im / a0, 2.0 * PI, tol);
        for (nu, expected) in [(0.25, 8.5832), (0.4, 10.8374)] {
            let eta = wave_speed_ratio(nu);
            let s = horizontal(a0, nu, 0.0).unwrap();
            assert_close("S_u2/a0", s.im / a0, PI * (1.0 + eta), tol);
            // The numbers printed in docs/theory.md (8.58, 10.84) to their 3 significant digits.
            assert_close("π(1+η) printed", PI * (1.0 + eta), expected, Tol::rel(5e-4));
        }
    }

    #[test]
    fn static_torsion_is_four_pi_times_complex_modulus() {
        // Exact static torsion of a cylinder in an infinite medium: 4π G r0² (docs/theory.md §2.2);
        // the a0² correction at a0 = 1e-4 is ~1e-8 relative.
        for d in [0.0, 0.05, 0.3] {
            let s = torsion(1e-4, d).unwrap();
            assert_close("Re S_t", s.re, 4.0 * PI, Tol::rel(1e-6));
            assert_close("Im S_t", s.im, 4.0 * PI * 2.0 * d, Tol::abs(1e-6));
            let s0 = torsion(0.0, d).unwrap();
            assert_close("Im S_t(0)", s0.im, 8.0 * PI * d, Tol::abs(1e-15));
        }
    }

    #[test]
    fn hysteretic_damping_gives_the_complex_dashpot_at_high_frequency() {
        // With G* = G(1+2iD) and H1/H0 = i + 1/(2a) + O(1/a²) (A&S 9.2.7–9.2.8):
        // S_w = (1+2iD)(2π i a0* + π) + O(1/a0). At a0 = 2000 the rest is ~1e-4 absolute.
        let (a0, d) = (2000.0, 0.1);
        let s = vertical(a0, d).unwrap();
        let g = Complex64::new(1.0, 2.0 * d);
        let expected = g * (Complex64::new(0.0, 2.0 * PI) * damped_argument(a0, d) + PI);
        assert_close("Re S_w", s.re, expected.re, Tol::abs(1e-3));
        assert_close("Im S_w", s.im, expected.im, Tol::abs(1e-3));
    }

    #[test]
    fn combined_evaluation_equals_the_single_ones() {
        for (a0, nu, d) in [(0.3, 0.3, 0.0), (1.7, 0.45, 0.05), (12.0, 0.1, 0.2)] {
            let r = reactions(a0, nu, d).unwrap();
            assert_eq!(r.vertical, vertical(a0, d).unwrap());
            assert_eq!(r.horizontal, horizontal(a0, nu, d).unwrap());
            assert_eq!(r.torsion, torsion(a0, d).unwrap());
        }
    }

    #[test]
    fn reactions_vanish_at_zero_frequency_and_reject_bad_input() {
        assert_eq!(vertical(0.0, 0.05).unwrap(), Complex64::new(0.0, 0.0));
        assert_eq!(
            horizontal(0.0, 0.3, 0.05).unwrap(),
            Complex64::new(0.0, 0.0)
        );
        assert!(matches!(
            vertical(-1.0, 0.0),
            Err(ReactionError::InvalidInput(_))
        ));
        assert!(matches!(
            horizontal(0.3, 0.5, 0.0),
            Err(ReactionError::InvalidInput(_))
        ));
        assert!(matches!(
            torsion(0.3, f64::NAN),
            Err(ReactionError::InvalidInput(_))
        ));
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]
        /// A passive medium dissipates energy: Im S ≥ 0 for every a0 > 0, ν, D ≥ 0.
        #[test]
        fn the_medium_is_passive(a0 in 0.01f64..20.0, nu in 0.0f64..0.49, d in 0.0f64..0.3) {
            proptest::prop_assert!(vertical(a0, d).unwrap().im > 0.0);
            proptest::prop_assert!(torsion(a0, d).unwrap().im > 0.0);
            proptest::prop_assert!(horizontal(a0, nu, d).unwrap().im > 0.0);
        }
    }
}
