//! Veletsos & Verbic (1973): a rigid disk on a half-space, with frequency-dependent springs and dashpots.
//!
//! Each mode's disk is the seed's equivalent disk of that mode ([`crate::soil::equivalent_radius_m`],
//! docs/theory.md §1.1). Its impedance is `K = K₀ (k(a0) + i a0 c(a0))`, `a0 = ω r₀/V_s`, with
//! Veletsos & Verbic's closed-form k and c for the horizontal, vertical and rocking modes and
//! their coefficients, linear in ν between the columns of their table (docs/theory.md §1.5).
//! The source has no torsion: there the seed's Richart–Lysmer constants (k = 16 G r₀³/3, its
//! dashpot) are kept, frequency independent. No range of `a0` for the closed forms could be
//! read, so none is imposed (docs/theory.md §1.5).

use crate::gazetas::{shear_wave_velocity, Impedance};
use crate::soil::{equivalent_radius_m, Soil, SoilMode};

/// The columns of the coefficient table: Poisson's ratio ν.
const NU: [f64; 4] = [0.0, 1.0 / 3.0, 0.45, 0.5];
/// Horizontal α₁, rocking β₁, β₂, β₃ at each ν of [`NU`].
const HORIZONTAL_ROCKING: [[f64; 4]; 4] = [
    [0.775, 0.65, 0.60, 0.60],
    [0.8, 0.8, 0.8, 0.8],
    [0.525, 0.5, 0.45, 0.4],
    [0.0, 0.0, 0.023, 0.027],
];
/// Vertical γ₁…γ₄ at ν = 0, 1/3 and 1/2 (the table has no ν = 0.45 column for them).
const VERTICAL: [[f64; 3]; 4] = [
    [0.25, 0.35, 0.0],
    [1.0, 0.8, 0.0],
    [0.0, 0.0, 0.17],
    [0.85, 0.75, 0.85],
];

/// Linear in ν between the table's columns `nus` (held outside them).
fn at_nu(nus: &[f64], values: &[f64], nu: f64) -> f64 {
    let j = (1..nus.len())
        .find(|&j| nu <= nus[j])
        .unwrap_or(nus.len() - 1);
    let s = ((nu - nus[j - 1]) / (nus[j] - nus[j - 1])).clamp(0.0, 1.0);
    values[j - 1] + s * (values[j] - values[j - 1])
}

/// The coefficients at Poisson's ratio `nu`: `[α₁, β₁, β₂, β₃, γ₁, γ₂, γ₃, γ₄]`.
pub fn table(nu: f64) -> [f64; 8] {
    let vnu = [NU[0], NU[1], NU[3]];
    std::array::from_fn(|i| {
        if i < 4 {
            at_nu(&NU, &HORIZONTAL_ROCKING[i], nu)
        } else {
            at_nu(&vnu, &VERTICAL[i - 4], nu)
        }
    })
}

/// `(k, c)` of `mode` at `a0` on soil of Poisson's ratio `nu`; torsion, which the source does not
/// cover, is `(1, 0)` here (its dashpot is the seed's).
pub fn coefficients(mode: SoilMode, nu: f64, a0: f64) -> (f64, f64) {
    let t = table(nu);
    let lag = |g1: f64, g2: f64| g1 * (g2 * a0).powi(2) / (1.0 + (g2 * a0).powi(2));
    match mode {
        SoilMode::HorizontalX | SoilMode::HorizontalY => (1.0, t[0]),
        SoilMode::RockingX | SoilMode::RockingY => {
            let f = lag(t[1], t[2]);
            (1.0 - f - t[3] * a0 * a0, t[2] * f)
        }
        SoilMode::Vertical => {
            let f = lag(t[4], t[5]);
            (1.0 - f - t[6] * a0 * a0, t[7] + t[5] * f)
        }
        SoilMode::Torsion => (1.0, 0.0),
    }
}

/// The disk's static stiffness K₀ (N/m, N·m/rad) of `mode`, radius `r_m` (m).
pub fn static_stiffness(mode: SoilMode, soil: &Soil, r_m: f64) -> f64 {
    let (g, nu) = (soil.shear_modulus_pa, soil.poisson_ratio);
    match mode {
        SoilMode::HorizontalX | SoilMode::HorizontalY => 8.0 * g * r_m / (2.0 - nu),
        SoilMode::Vertical => 4.0 * g * r_m / (1.0 - nu),
        SoilMode::RockingX | SoilMode::RockingY => 8.0 * g * r_m.powi(3) / (3.0 * (1.0 - nu)),
        SoilMode::Torsion => 16.0 * g * r_m.powi(3) / 3.0,
    }
}

/// The impedance of the base `size_x × size_y` (m) at `omega_rad_s` ≥ 0 in the case's DOF
/// order; `torsion_dashpot` (N·m·s/rad) is the seed's torsion dashpot.
pub fn impedance(
    soil: &Soil,
    size_x_m: f64,
    size_y_m: f64,
    omega_rad_s: f64,
    torsion_dashpot: f64,
) -> Impedance {
    let vs = shear_wave_velocity(soil);
    let mut z = Impedance {
        a0: [0.0; 6],
        static_stiffness: [0.0; 6],
        embedment_factor: [1.0; 6],
        dynamic_factor: [0.0; 6],
        dashpot_factor: [0.0; 6],
        stiffness: [0.0; 6],
        dashpot: [0.0; 6],
    };
    for (i, mode) in SoilMode::ALL.into_iter().enumerate() {
        let r = equivalent_radius_m(mode, size_x_m, size_y_m);
        let a0 = omega_rad_s * r / vs;
        let k0 = static_stiffness(mode, soil, r);
        let (k, mut c) = coefficients(mode, soil.poisson_ratio, a0);
        let mut dashpot = k0 * c * r / vs;
        if mode == SoilMode::Torsion {
            dashpot = torsion_dashpot;
            c = torsion_dashpot * vs / (k0 * r);
        }
        z.a0[i] = a0;
        z.static_stiffness[i] = k0;
        z.dynamic_factor[i] = k;
        z.dashpot_factor[i] = c;
        z.stiffness[i] = k0 * k;
        z.dashpot[i] = dashpot;
    }
    z
}
