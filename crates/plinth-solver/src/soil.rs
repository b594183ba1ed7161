//! Soil springs and dashpots under a rigid rectangular block (seed Appendix 1, Table A1.1).
//!
//! The base is replaced by the rigid circular footing of equivalent radius `r0` for each mode
//! (Richart, Hall & Woods 1970, ch. 10; docs/theory.md §1.1) and each mode gets the lumped spring,
//! mass ratio, damping ratio and dashpot of the seed's Table A1.1 (after Kameswara Rao 1977:
//! Lysmer & Richart 1966 for vertical, Hall 1967 for sliding and rocking, Reissner–Sagoci and
//! Richart et al. 1970 for torsion; docs/theory.md §1.2).
//!
//! Mass ratios use the mass density ρ (kg/m³): the seed's `m g / γ` with γ a unit weight is
//! `m / ρ` in SI (docs/theory.md §0). The dashpot is defined through the damping ratio,
//! `c = D · 2√(k m)` (translation) or `D · 2√(s I)` (rotation), seed Appendix 1 ("c_c = 2(km)^½,
//! 2(kI)^½").

use serde::Serialize;

/// Soil properties of an elastic half-space (SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Soil {
    /// Shear modulus G (Pa), > 0.
    pub shear_modulus_pa: f64,
    /// Poisson's ratio ν (dimensionless), 0 ≤ ν < 0.5.
    pub poisson_ratio: f64,
    /// Mass density ρ (kg/m³), > 0.
    pub density_kg_m3: f64,
}

/// The six modes of a rigid block on soil, in the rigid-body DOF order `p q r θx θy θz`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SoilMode {
    /// Sliding along x (spring `k_x`, N/m).
    HorizontalX,
    /// Sliding along y (spring `k_y`, N/m).
    HorizontalY,
    /// Vertical along z (spring `k_z`, N/m).
    Vertical,
    /// Rocking about x (spring `s_x`, N·m/rad).
    RockingX,
    /// Rocking about y (spring `s_y`, N·m/rad).
    RockingY,
    /// Torsion about z (spring `s_z`, N·m/rad).
    Torsion,
}

impl SoilMode {
    /// All six, in DOF order.
    pub const ALL: [SoilMode; 6] = [
        SoilMode::HorizontalX,
        SoilMode::HorizontalY,
        SoilMode::Vertical,
        SoilMode::RockingX,
        SoilMode::RockingY,
        SoilMode::Torsion,
    ];
}

/// The equivalent radius of a rectangular base `size_x_m × size_y_m` for one mode (m).
///
/// docs/theory.md §1.1 (Richart, Hall & Woods 1970, ch. 10), with `a` the side in the plane of
/// rotation and `b` the side along the axis of rotation:
/// translation `√(ab/π)` (equal area); rocking `(b a³/(3π))^¼` (equal second moment of area
/// about the rocking axis); torsion `(ab(a² + b²)/(6π))^¼` (equal polar moment).
/// Rocking about x rotates in the y–z plane, so there `a = size_y`, `b = size_x`.
pub fn equivalent_radius_m(mode: SoilMode, size_x_m: f64, size_y_m: f64) -> f64 {
    use std::f64::consts::PI;
    let (lx, ly) = (size_x_m, size_y_m);
    match mode {
        SoilMode::HorizontalX | SoilMode::HorizontalY | SoilMode::Vertical => (lx * ly / PI).sqrt(),
        SoilMode::RockingX => (lx * ly.powi(3) / (3.0 * PI)).powf(0.25),
        SoilMode::RockingY => (ly * lx.powi(3) / (3.0 * PI)).powf(0.25),
        SoilMode::Torsion => (lx * ly * (lx * lx + ly * ly) / (6.0 * PI)).powf(0.25),
    }
}

/// The lumped constants of one mode.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ModeConstants {
    /// Which mode.
    pub mode: SoilMode,
    /// Equivalent radius r0 (m).
    pub equivalent_radius_m: f64,
    /// The mass (kg, translation) or the mass moment of inertia (kg·m², rotation) used in the
    /// mass ratio and in the critical damping.
    pub inertia: f64,
    /// Spring k (N/m) or s (N·m/rad).
    pub stiffness: f64,
    /// Mass (inertia) ratio B (dimensionless).
    pub mass_ratio: f64,
    /// Damping ratio D = c/c_c (dimensionless).
    pub damping_ratio: f64,
    /// Dashpot c (N·s/m) or h (N·m·s/rad).
    pub dashpot: f64,
}

/// Spring, mass ratio, damping ratio and dashpot of one mode (seed Table A1.1; docs/theory.md §1.2).
///
/// `inertia` is the total mass `m` (kg) for the translations and the mass moment of inertia
/// about the mode's axis (kg·m²) for rocking and torsion.
///
/// | mode | k | B | D |
/// |---|---|---|---|
/// | x, y | `32(1−ν) G r0/(7−8ν)` | `(7−8ν) m/(32(1−ν) ρ r0³)` | `0.288/√B` |
/// | z | `4 G r0/(1−ν)` | `(1−ν) m/(4 ρ r0³)` | `0.425/√B` |
/// | rocking | `8 G r0³/(3(1−ν))` | `3(1−ν) I/(8 ρ r0⁵)` | `0.15/((1+B)√B)` |
/// | torsion | `16 G r0³/3` | `I/(ρ r0⁵)` | `0.50/(1+2B)` |
///
/// The seed prints 0.288 for sliding; the exact ratio implied by Hall's dashpot `18.4(1−ν)…`
/// is 0.2875 (docs/theory.md §1.2). The seed's value is used.
pub fn mode_constants(
    mode: SoilMode,
    soil: &Soil,
    size_x_m: f64,
    size_y_m: f64,
    inertia: f64,
) -> ModeConstants {
    let (g, nu, rho) = (
        soil.shear_modulus_pa,
        soil.poisson_ratio,
        soil.density_kg_m3,
    );
    let r0 = equivalent_radius_m(mode, size_x_m, size_y_m);
    let (k, b, d) = match mode {
        SoilMode::HorizontalX | SoilMode::HorizontalY => {
            let b = (7.0 - 8.0 * nu) * inertia / (32.0 * (1.0 - nu) * rho * r0.powi(3));
            (
                32.0 * (1.0 - nu) * g * r0 / (7.0 - 8.0 * nu),
                b,
                0.288 / b.sqrt(),
            )
        }
        SoilMode::Vertical => {
            let b = (1.0 - nu) * inertia / (4.0 * rho * r0.powi(3));
            (4.0 * g * r0 / (1.0 - nu), b, 0.425 / b.sqrt())
        }
        SoilMode::RockingX | SoilMode::RockingY => {
            let b = 3.0 * (1.0 - nu) * inertia / (8.0 * rho * r0.powi(5));
            (
                8.0 * g * r0.powi(3) / (3.0 * (1.0 - nu)),
                b,
                0.15 / ((1.0 + b) * b.sqrt()),
            )
        }
        SoilMode::Torsion => {
            let b = inertia / (rho * r0.powi(5));
            (16.0 * g * r0.powi(3) / 3.0, b, 0.50 / (1.0 + 2.0 * b))
        }
    };
    ModeConstants {
        mode,
        equivalent_radius_m: r0,
        inertia,
        stiffness: k,
        mass_ratio: b,
        damping_ratio: d,
        dashpot: d * 2.0 * (k * inertia).sqrt(),
    }
}

/// The constants of all six modes, in DOF order `p q r θx θy θz`.
///
/// `mass_kg` is the total mass; `inertia_kg_m2` the moments of inertia about the x, y, z axes
/// chosen for the mass ratios (through the combined C.G. per the seed's Appendix 1, or Richart's
/// axes through the base; the caller decides).
pub fn soil_constants(
    soil: &Soil,
    size_x_m: f64,
    size_y_m: f64,
    mass_kg: f64,
    inertia_kg_m2: [f64; 3],
) -> [ModeConstants; 6] {
    SoilMode::ALL.map(|mode| {
        let inertia = match mode {
            SoilMode::HorizontalX | SoilMode::HorizontalY | SoilMode::Vertical => mass_kg,
            SoilMode::RockingX => inertia_kg_m2[0],
            SoilMode::RockingY => inertia_kg_m2[1],
            SoilMode::Torsion => inertia_kg_m2[2],
        };
        mode_constants(mode, soil, size_x_m, size_y_m, inertia)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tolerance::{assert_close, Tol};
    use std::f64::consts::PI;

    /// Round-off of a few floating-point operations.
    const EXACT: Tol = Tol::rel(1e-12);

    const SOIL: Soil = Soil {
        shear_modulus_pa: 4.9e7,
        poisson_ratio: 0.3,
        density_kg_m3: 1700.0,
    };

    #[test]
    fn square_base_radii() {
        // docs/theory.md §1.1 check: a square of side B gives 0.5642 B (translation) and 0.5707 B
        // (rocking and torsion, which coincide for a square); four printed digits.
        let b = 3.0;
        let four_digits = Tol::rel(1e-4);
        let r = |m| equivalent_radius_m(m, b, b) / b;
        assert_close("translation", r(SoilMode::Vertical), 0.5642, four_digits);
        assert_close("rocking x", r(SoilMode::RockingX), 0.5707, four_digits);
        assert_close("rocking y", r(SoilMode::RockingY), 0.5707, four_digits);
        assert_close("torsion", r(SoilMode::Torsion), 0.5707, four_digits);
    }

    #[test]
    fn rectangle_radii_reproduce_area_and_second_moments() {
        // A disk of radius r has area π r², second moment π r⁴/4 and polar moment π r⁴/2.
        let (lx, ly) = (2.0, 5.985);
        let r = |m| equivalent_radius_m(m, lx, ly);
        assert_close("area", PI * r(SoilMode::Vertical).powi(2), lx * ly, EXACT);
        let ix = lx * ly.powi(3) / 12.0; // about the x axis
        let iy = ly * lx.powi(3) / 12.0;
        assert_close(
            "I about x",
            PI * r(SoilMode::RockingX).powi(4) / 4.0,
            ix,
            EXACT,
        );
        assert_close(
            "I about y",
            PI * r(SoilMode::RockingY).powi(4) / 4.0,
            iy,
            EXACT,
        );
        assert_close(
            "polar",
            PI * r(SoilMode::Torsion).powi(4) / 2.0,
            ix + iy,
            EXACT,
        );
    }

    #[test]
    fn dashpots_match_the_closed_forms_of_richart() {
        // docs/theory.md §1.2: defining c through D reproduces Lysmer's c_z = 3.4 r0² √(ρG)/(1−ν)
        // exactly, Hall's c_x = 18.4(1−ν) r0² √(ρG)/(7−8ν) up to the table's rounding of
        // 0.2875 to 0.288 (0.17 %), and c_ψ = 0.80 r0⁴ √(ρG)/((1−ν)(1+B)) exactly.
        let (lx, ly, m, ix) = (2.0, 5.985, 50_640.0, 2.0e5);
        let nu = SOIL.poisson_ratio;
        let rho_g = (SOIL.density_kg_m3 * SOIL.shear_modulus_pa).sqrt();
        let z = mode_constants(SoilMode::Vertical, &SOIL, lx, ly, m);
        let r = z.equivalent_radius_m;
        assert_close("c_z", z.dashpot, 3.4 * r * r * rho_g / (1.0 - nu), EXACT);
        let x = mode_constants(SoilMode::HorizontalX, &SOIL, lx, ly, m);
        let hall = 18.4 * (1.0 - nu) * r * r * rho_g / (7.0 - 8.0 * nu);
        assert_close("c_x", x.dashpot, hall * 0.288 / 0.2875, EXACT);
        let rx = mode_constants(SoilMode::RockingX, &SOIL, lx, ly, ix);
        let r = rx.equivalent_radius_m;
        let c_psi = 0.80 * r.powi(4) * rho_g / ((1.0 - nu) * (1.0 + rx.mass_ratio));
        assert_close("c_psi", rx.dashpot, c_psi, EXACT);
    }

    #[test]
    fn damping_ratio_is_c_over_critical() {
        let all = soil_constants(&SOIL, 2.0, 5.985, 50_640.0, [2.0e5, 4.0e4, 2.2e5]);
        for c in all {
            let critical = 2.0 * (c.stiffness * c.inertia).sqrt();
            assert_close("D = c / c_c", c.dashpot / critical, c.damping_ratio, EXACT);
        }
        // springs grow linearly with G
        let stiffer = Soil {
            shear_modulus_pa: 2.0 * SOIL.shear_modulus_pa,
            ..SOIL
        };
        let all2 = soil_constants(&stiffer, 2.0, 5.985, 50_640.0, [2.0e5, 4.0e4, 2.2e5]);
        for (a, b) in all.iter().zip(all2.iter()) {
            assert_close("k ∝ G", b.stiffness, 2.0 * a.stiffness, EXACT);
        }
    }
}
