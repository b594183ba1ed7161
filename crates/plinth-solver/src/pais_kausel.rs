//! Pais & Kausel (1988): impedances of a rigid rectangular surface base on a homogeneous half-space.
//!
//! Static stiffness of the six modes from the half-sides L ≥ B, dynamic stiffness modifiers
//! `α(a0)` and radiation damping ratios `β(a0)` with `a0 = ωB/V_s`, as NIST GCR 12-917-21
//! (2012), Table 2-3a, prints them (docs/theory.md §1.7: the formulas, the second sources read
//! and the decisions where they disagree). The dashpot is `C = 2 K̄ α β/ω`, written here as
//! `C = K̄ c B/V_s` with `c = 2αβ/a0`, which stays finite at `a0 = 0`.
//!
//! A base embedded to the depth `D` (`block.embedment.depth`) has its static stiffness multiplied
//! by Pais & Kausel's embedment factors `η(L/B, D/B)` ([`embedment_factors`]); the dynamic
//! modifiers are the surface ones, and the dashpots stay the surface base's (the side walls'
//! radiation is left out: docs/theory.md §1.7, "Embedment").
//!
//! Like Gazetas', the formulas put x along the long side: the modes are mapped by geometry with
//! [`crate::gazetas::Rectangle`]. The source states no range of `a0` for its fits, none could be
//! read, so none is imposed (docs/theory.md §1.7).

use crate::gazetas::{shear_wave_velocity, Coefficients, Impedance, Rectangle};
use crate::soil::Soil;

/// The static stiffness in its own axes `[K_x, K_y, K_z, K_xx, K_yy, K_zz]` over `G B` (the
/// translations) and `G B³` (the rotations), of aspect `r = L/B` ≥ 1 and Poisson's ratio `nu`.
pub fn normalised_static_stiffness(r: f64, nu: f64) -> [f64; 6] {
    let k_h = 6.8 * r.powf(0.65);
    [
        (k_h + 2.4) / (2.0 - nu),
        (k_h + 0.8 * r + 1.6) / (2.0 - nu),
        (3.1 * r.powf(0.75) + 1.6) / (1.0 - nu),
        (3.2 * r + 0.8) / (1.0 - nu),
        (3.73 * r.powf(2.4) + 0.27) / (1.0 - nu),
        4.25 * r.powf(2.45) + 4.06,
    ]
}

/// The static stiffness in its own axes (N/m, N·m/rad) of the half-sides `l_m` ≥ `b_m` (m).
pub fn static_stiffness(soil: &Soil, l_m: f64, b_m: f64) -> [f64; 6] {
    let n = normalised_static_stiffness(l_m / b_m, soil.poisson_ratio);
    let g = soil.shear_modulus_pa;
    std::array::from_fn(|i| n[i] * g * if i < 3 { b_m } else { b_m.powi(3) })
}

/// Pais & Kausel's embedment factors `[η_x, η_y, η_z, η_xx, η_yy, η_zz]` of the static stiffness,
/// in its own axes, of aspect `r = L/B` ≥ 1 and relative embedment `e = D/B` ≥ 0 (NIST GCR
/// 12-917-21 Table 2-3a, docs/theory.md §1.7): 1 at the surface, and growing with `D`.
pub fn embedment_factors(r: f64, e: f64) -> [f64; 6] {
    let h = 1.0 + (0.33 + 1.34 / (1.0 + r)) * e.powf(0.8);
    [
        h,
        h,
        1.0 + (0.25 + 0.25 / r) * e.powf(0.8),
        1.0 + e + 1.6 / (0.35 + r) * e * e,
        1.0 + e + 1.6 / (0.35 + r.powi(4)) * e * e,
        1.0 + (1.3 + 1.32 / r) * e.powf(0.9),
    ]
}

/// `α(a0)` (dimensionless, `K = K̄ α`) and `c = 2αβ/a0` (dimensionless, `C = K̄ c B/V_s`) of
/// aspect `r = L/B` ≥ 1 on soil of Poisson's ratio `nu`, in its own axes.
pub fn coefficients(r: f64, nu: f64, a0: f64) -> Coefficients {
    let n = normalised_static_stiffness(r, nu);
    let psi = (2.0 * (1.0 - nu) / (1.0 - 2.0 * nu)).sqrt().min(2.5);
    let a2 = a0 * a0;
    let e = (r - 1.0).max(0.0);
    let r3 = r.powi(3);
    let k = [
        1.0,
        1.0,
        1.0 - (0.4 + 0.2 / r) * a2 / (10.0 / (1.0 + 3.0 * e) + a2),
        1.0 - (0.55 + 0.01 * e.sqrt()) * a2 / (2.4 - 0.4 / r3 + a2),
        1.0 - 0.55 * a2 / (0.6 + 1.4 / r3 + a2),
        1.0 - (0.33 - 0.03 * e.sqrt()) * a2 / (0.8 / (1.0 + 0.33 * e) + a2),
    ];
    let c = [
        4.0 * r / n[0],
        4.0 * r / n[1],
        4.0 * psi * r / n[2],
        4.0 * psi / 3.0 * r * a2 / (n[3] * (2.2 - 0.4 / r3 + a2)),
        4.0 * psi / 3.0 * r3 * a2 / (n[4] * (1.8 / (1.0 + 1.75 * e) + a2)),
        4.0 / 3.0 * (r3 + r) * a2 / (n[5] * (1.4 / (1.0 + 3.0 * e.powf(0.7)) + a2)),
    ];
    Coefficients { k, c }
}

/// Pais & Kausel's impedance of the base `size_x × size_y` (m), embedded `embedment_m` ≥ 0 (m;
/// 0 at the surface), at `omega_rad_s` ≥ 0, in the case's DOF order: the embedded static
/// stiffness `η K̄`, its dynamic modifiers, and the surface base's dashpots, so that
/// `dashpot = static_stiffness · dashpot_factor · B/V_s` holds with `dashpot_factor = c/η`.
pub fn impedance(
    soil: &Soil,
    size_x_m: f64,
    size_y_m: f64,
    embedment_m: f64,
    omega_rad_s: f64,
) -> Impedance {
    let rect = Rectangle::new(size_x_m, size_y_m);
    let (l, b) = (rect.base.l_m, rect.base.b_m);
    let vs = shear_wave_velocity(soil);
    let a0 = omega_rad_s * b / vs;
    let co = coefficients(l / b, soil.poisson_ratio, a0);
    let surface = static_stiffness(soil, l, b);
    let eta = embedment_factors(l / b, embedment_m / b);
    let (mut k0, mut k, mut c, mut cf) = ([0.0; 6], [0.0; 6], [0.0; 6], [0.0; 6]);
    for i in 0..6 {
        k0[i] = surface[i] * eta[i];
        k[i] = k0[i] * co.k[i];
        c[i] = surface[i] * co.c[i] * b / vs;
        cf[i] = co.c[i] / eta[i];
    }
    Impedance {
        a0: [a0; 6],
        static_stiffness: rect.to_case(k0),
        embedment_factor: rect.to_case(eta),
        dynamic_factor: rect.to_case(co.k),
        dashpot_factor: rect.to_case(cf),
        stiffness: rect.to_case(k),
        dashpot: rect.to_case(c),
    }
}
