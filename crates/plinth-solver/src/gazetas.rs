//! Gazetas (1991): impedances of a rigid rectangular surface base on a homogeneous half-space.
//!
//! Static stiffness of the six modes from the base's own half-sides L ≥ B, area, second moments
//! and polar moment (Gazetas 1991, Table 1), dynamic stiffness coefficients `k(a0)` and radiation
//! dashpot coefficients `c̃(a0)` with `a0 = ωB/V_s` (Table 1's closed forms and its charts, read
//! through the digitised points of eng-tools/geofound); docs/theory.md §1.6 gives every formula,
//! the second sources checked and the decisions taken where they disagree.
//!
//! Gazetas' x runs along the long side. The case's block may have its long side along y: the
//! modes are mapped by geometry ([`Rectangle`]), never by name. Beyond the charts' `a0 = 2` every
//! coefficient is held at its `a0 = 2` value ([`A0_MAX`], docs/theory.md §1.6).

use crate::soil::Soil;
use std::f64::consts::PI;

/// The largest `a0 = ωB/V_s` the source covers (its charts stop there); coefficients beyond are
/// held at their values at `A0_MAX`.
pub const A0_MAX: f64 = 2.0;

/// A base in Gazetas' own axes: half-sides `l ≥ b` (m), area (m²), second moments about his x
/// (the long axis) and y (m⁴). A rectangle's come from [`Rectangle`]; any shape may be given
/// (Table 1 is written for an arbitrary base circumscribed by the rectangle 2L × 2B).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Base {
    /// Half the long side L (m).
    pub l_m: f64,
    /// Half the short side B (m).
    pub b_m: f64,
    /// Area A_b (m²).
    pub area_m2: f64,
    /// Second moment of the area about the long axis x, I_bx (m⁴).
    pub i_bx_m4: f64,
    /// Second moment of the area about the short axis y, I_by (m⁴).
    pub i_by_m4: f64,
}

/// A rectangular base of the case, `size_x × size_y` (m), in Gazetas' axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rectangle {
    /// The base in Gazetas' axes.
    pub base: Base,
    /// Whether his x (the long side) is the case's x (else the case's y).
    pub long_along_x: bool,
}

impl Rectangle {
    /// The rectangle `size_x × size_y` (m), both > 0.
    pub fn new(size_x_m: f64, size_y_m: f64) -> Self {
        let long_along_x = size_x_m >= size_y_m;
        let (long, short) = if long_along_x {
            (size_x_m, size_y_m)
        } else {
            (size_y_m, size_x_m)
        };
        Rectangle {
            base: Base {
                l_m: long / 2.0,
                b_m: short / 2.0,
                area_m2: long * short,
                i_bx_m4: long * short.powi(3) / 12.0,
                i_by_m4: short * long.powi(3) / 12.0,
            },
            long_along_x,
        }
    }

    /// Gazetas' six values (x, y, z, rx, ry, t in his axes) in the case's DOF order
    /// `p q r θx θy θz`: with the long side along the case's y, his x is the case's y and his
    /// rocking about the long axis is the case's rocking about y.
    pub fn to_case(&self, g: [f64; 6]) -> [f64; 6] {
        if self.long_along_x {
            g
        } else {
            [g[1], g[0], g[2], g[4], g[3], g[5]]
        }
    }
}

/// Static stiffness in Gazetas' axes, `[K_x, K_y, K_z, K_rx, K_ry, K_t]` (N/m, N·m/rad):
/// Table 1 (docs/theory.md §1.6).
pub fn static_stiffness(soil: &Soil, base: &Base) -> [f64; 6] {
    let (g, nu) = (soil.shear_modulus_pa, soil.poisson_ratio);
    let (l, b) = (base.l_m, base.b_m);
    let chi = base.area_m2 / (4.0 * l * l);
    let k_y = 2.0 * g * l / (2.0 - nu) * (2.0 + 2.5 * chi.powf(0.85));
    [
        k_y - 0.2 / (0.75 - nu) * g * l * (1.0 - b / l),
        k_y,
        2.0 * g * l / (1.0 - nu) * (0.73 + 1.54 * chi.powf(0.75)),
        g / (1.0 - nu) * base.i_bx_m4.powf(0.75) * (l / b).powf(0.25) * (2.4 + 0.5 * b / l),
        g / (1.0 - nu) * base.i_by_m4.powf(0.75) * 3.0 * (l / b).powf(0.15),
        g * (base.i_bx_m4 + base.i_by_m4).powf(0.75) * (4.0 + 11.0 * (1.0 - b / l).powi(10)),
    ]
}

/// The coefficients of one frequency in Gazetas' axes: `k` (dimensionless, K(ω) = K̄·k) and `c̃`
/// (dimensionless, the dashpot over its reference `ρ V A`, see [`dashpots`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients {
    /// `k_x, k_y, k_z, k_rx, k_ry, k_t`.
    pub k: [f64; 6],
    /// `c̃_x, c̃_y, c̃_z, c̃_rx, c̃_ry, c̃_t`.
    pub c: [f64; 6],
}

/// `k(a0)` and `c̃(a0)` of a base of aspect `l_over_b` ≥ 1 on soil of Poisson's ratio `nu`
/// (docs/theory.md §1.6). `a0` is clamped to `[0, A0_MAX]`; `l_over_b` to the charts' 1…1000.
pub fn coefficients(l_over_b: f64, nu: f64, a0: f64) -> Coefficients {
    let a0 = a0.clamp(0.0, A0_MAX);
    let chi = 1.0 / l_over_b.clamp(1.0, 1000.0);
    let at = |chart: &Chart| chart.at(chi, a0);
    // Between the charts' ν ≤ 0.4 and ν = 0.5, linear in ν (docs/theory.md §1.6).
    let half = ((nu - 0.4) / 0.1).clamp(0.0, 1.0);
    let k_z = at(&KZ) + half * (at(&KZ_HALF) - at(&KZ));
    let c_z = at(&CZ) * (1.0 + half * (at(&CZ_HALF_FACTOR) - 1.0));
    let c_y = at(&CY) + ((nu - 0.3) / 0.2).clamp(0.0, 1.0) * (at(&CY_HALF) - at(&CY));
    let k_ry = if nu < 0.45 {
        1.0 - 0.26 * a0
    } else {
        1.0 - 0.26 * a0 * l_over_b.powf(0.3)
    };
    Coefficients {
        k: [1.0, at(&KY), k_z, 1.0 - 0.20 * a0, k_ry, 1.0 - 0.14 * a0],
        c: [1.0, c_y, c_z, at(&CRX), at(&CRY), at(&CT)],
    }
}

/// Radiation dashpots in Gazetas' axes (N·s/m, N·m·s/rad) from the coefficients `c̃`:
/// `C_x = ρV_sA`, `C_y = ρV_sA c̃_y`, `C_z = ρV_LaA c̃_z`, `C_rx = ρV_La I_bx c̃_rx`,
/// `C_ry = ρV_La I_by c̃_ry`, `C_t = ρV_s J_t c̃_t`, Lysmer's analog `V_La = 3.4V_s/(π(1−ν))`.
pub fn dashpots(soil: &Soil, base: &Base, c: &[f64; 6]) -> [f64; 6] {
    let rho = soil.density_kg_m3;
    let vs = shear_wave_velocity(soil);
    let vla = 3.4 * vs / (PI * (1.0 - soil.poisson_ratio));
    let refs = [
        vs * base.area_m2,
        vs * base.area_m2,
        vla * base.area_m2,
        vla * base.i_bx_m4,
        vla * base.i_by_m4,
        vs * (base.i_bx_m4 + base.i_by_m4),
    ];
    std::array::from_fn(|i| rho * refs[i] * c[i])
}

/// `V_s = √(G/ρ)` (m/s).
pub fn shear_wave_velocity(soil: &Soil) -> f64 {
    (soil.shear_modulus_pa / soil.density_kg_m3).sqrt()
}

/// The rectangle's impedance at `omega_rad_s` in the case's DOF order: springs `K̄·k(a0)` and
/// dashpots, with what they are made of.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Impedance {
    /// Each mode's `a0 = ωB/V_s` (dimensionless, before clamping; one B for a rectangle, the
    /// mode's disk radius for [`crate::veletsos_verbic`]).
    pub a0: [f64; 6],
    /// Static stiffness K̄ (N/m, N·m/rad), the embedment factor included.
    pub static_stiffness: [f64; 6],
    /// The embedment factor η in `static_stiffness` (1 for a surface base).
    pub embedment_factor: [f64; 6],
    /// Dynamic stiffness coefficients k (dimensionless).
    pub dynamic_factor: [f64; 6],
    /// Dashpot coefficients c̃ (dimensionless).
    pub dashpot_factor: [f64; 6],
    /// Springs K̄·k (N/m, N·m/rad).
    pub stiffness: [f64; 6],
    /// Dashpots (N·s/m, N·m·s/rad).
    pub dashpot: [f64; 6],
}

/// Gazetas' impedance of the base `size_x × size_y` (m) at `omega_rad_s` ≥ 0.
pub fn impedance(soil: &Soil, size_x_m: f64, size_y_m: f64, omega_rad_s: f64) -> Impedance {
    let r = Rectangle::new(size_x_m, size_y_m);
    let b = &r.base;
    let a0 = omega_rad_s * b.b_m / shear_wave_velocity(soil);
    let co = coefficients(b.l_m / b.b_m, soil.poisson_ratio, a0);
    let k0 = static_stiffness(soil, b);
    Impedance {
        a0: [a0; 6],
        static_stiffness: r.to_case(k0),
        embedment_factor: [1.0; 6],
        dynamic_factor: r.to_case(co.k),
        dashpot_factor: r.to_case(co.c),
        stiffness: r.to_case(std::array::from_fn(|i| k0[i] * co.k[i])),
        dashpot: r.to_case(dashpots(soil, b, &co.c)),
    }
}

/// One chart: curves at decreasing `B/L`, each at `a0 = 0, 2/9, …, 2` (values × 10⁴).
struct Chart {
    b_over_l: &'static [f64],
    curves: &'static [[i16; 10]],
}

impl Chart {
    /// Linear in `a0` along each curve and linear in `B/L` between curves (held outside).
    fn at(&self, chi: f64, a0: f64) -> f64 {
        let t = (a0 / A0_MAX * 9.0).clamp(0.0, 9.0);
        let i = (t as usize).min(8);
        let along = |c: &[i16; 10]| {
            let (y0, y1) = (f64::from(c[i]), f64::from(c[i + 1]));
            (y0 + (t - i as f64) * (y1 - y0)) * 1e-4
        };
        let x = self.b_over_l;
        let n = x.len();
        let j = (1..n).find(|&j| chi >= x[j]).unwrap_or(n - 1);
        let s = ((x[j - 1] - chi) / (x[j - 1] - x[j])).clamp(0.0, 1.0);
        let (v0, v1) = (along(&self.curves[j - 1]), along(&self.curves[j]));
        v0 + s * (v1 - v0)
    }
}

// The charts of Gazetas (1991), Figs. 1–2 of Table 1, as digitised by eng-tools/geofound
// (`tables_of_dyn_coefficients.py`, MIT licence): docs/theory.md §1.6. The curve of k_z (ν ≤ 0.4)
// labelled L/B = 1.2 there stands for the chart's "L/B = 1–2" curve and serves both.
/// k_z (nu<=0.4): L/B = 1, 2, 4, 6, 10, ∞ (1000).
const KZ: Chart = Chart {
    b_over_l: &[1.0, 0.5, 0.25, 0.16666666666666666, 0.1, 0.001],
    curves: &[
        [10000, 10000, 9885, 9677, 9216, 8732, 8147, 7504, 6791, 6001],
        [10000, 10000, 9885, 9677, 9216, 8732, 8147, 7504, 6791, 6001],
        [
            10000, 10120, 10320, 10420, 10230, 9860, 9348, 8665, 7861, 6985,
        ],
        [
            10000, 10690, 11420, 11990, 11960, 11350, 10430, 9441, 8508, 7575,
        ],
        [
            10000, 11240, 12250, 12750, 12520, 11840, 10940, 9916, 8906, 8016,
        ],
        [
            10000, 12310, 13480, 13560, 13090, 12330, 11430, 10470, 9523, 8579,
        ],
    ],
};
/// k_z (nu>0.4): L/B = 1, 6, ∞ (1000).
const KZ_HALF: Chart = Chart {
    b_over_l: &[1.0, 0.16666666666666666, 0.001],
    curves: &[
        [10000, 10070, 9804, 9235, 8530, 7575, 6508, 5295, 3859, 2301],
        [
            10000, 10300, 10430, 9886, 8232, 5670, 2662, -1174, -5485, -5485,
        ],
        [
            10000, 12270, 12660, 11170, 8050, 3359, -2942, -7138, -7138, -7138,
        ],
    ],
};
/// k_y: L/B = 1, 2, 4, 6, 10, ∞ (1000).
const KY: Chart = Chart {
    b_over_l: &[1.0, 0.5, 0.25, 0.16666666666666666, 0.1, 0.001],
    curves: &[
        [
            10000, 10330, 10350, 10140, 9868, 9596, 9346, 9174, 9025, 8892,
        ],
        [
            10000, 10500, 10870, 10900, 10900, 10880, 10830, 10810, 10830, 10920,
        ],
        [
            10000, 10990, 11650, 12140, 12480, 12720, 12800, 12750, 12640, 12630,
        ],
        [
            10000, 11420, 12450, 13170, 13660, 14000, 14180, 14230, 14230, 14210,
        ],
        [
            10000, 11930, 13440, 14700, 15390, 15640, 15720, 15770, 15750, 15730,
        ],
        [
            10000, 12370, 14850, 16310, 16990, 17230, 17260, 17290, 17280, 17250,
        ],
    ],
};
/// c~_z (nu<=0.4): L/B = 1, 2, 4, 6, 10, ∞ (1000).
const CZ: Chart = Chart {
    b_over_l: &[1.0, 0.5, 0.25, 0.16666666666666666, 0.1, 0.001],
    curves: &[
        [9178, 9252, 9327, 9402, 9478, 9555, 9633, 9711, 9856, 10010],
        [
            9716, 9784, 9852, 9921, 9988, 10050, 10110, 10170, 10250, 10370,
        ],
        [
            11090, 11020, 10950, 10880, 10800, 10700, 10610, 10570, 10590, 10610,
        ],
        [
            14860, 12900, 11740, 11140, 10850, 10720, 10630, 10600, 10600, 10610,
        ],
        [
            17730, 14160, 12520, 11760, 11430, 11210, 11060, 10960, 10920, 10880,
        ],
        [
            20030, 15790, 13440, 12350, 11830, 11520, 11320, 11220, 11170, 11150,
        ],
    ],
};
/// c~_z factor (nu>0.4, multiplies c~_z): L/B = 1, 2, 4, 6, ∞ (1000).
const CZ_HALF_FACTOR: Chart = Chart {
    b_over_l: &[1.0, 0.5, 0.25, 0.16666666666666666, 0.001],
    curves: &[
        [
            10380, 10300, 10220, 10150, 10090, 10060, 10030, 10030, 10040, 10040,
        ],
        [
            10380, 10300, 10220, 10150, 10090, 10060, 10030, 10030, 10040, 10040,
        ],
        [
            10770, 10610, 10470, 10350, 10280, 10230, 10190, 10170, 10170, 10170,
        ],
        [
            11200, 10960, 10770, 10620, 10520, 10450, 10400, 10360, 10340, 10360,
        ],
        [
            12230, 11580, 11100, 10780, 10620, 10530, 10470, 10460, 10460, 10490,
        ],
    ],
};
/// c~_y (nu=0.3): L/B = 1, 2, 4, 6, 10, ∞ (1000).
const CY: Chart = Chart {
    b_over_l: &[1.0, 0.5, 0.25, 0.16666666666666666, 0.1, 0.001],
    curves: &[
        [8670, 8230, 7952, 7786, 7699, 7627, 7586, 7624, 7748, 8119],
        [9977, 9977, 9963, 9901, 9632, 9317, 8953, 8737, 8619, 8601],
        [
            11900, 11850, 11640, 11030, 10380, 9992, 9608, 9327, 9090, 9220,
        ],
        [
            13690, 13370, 12550, 11020, 10200, 9654, 9254, 8997, 8900, 8876,
        ],
        [
            18990, 15370, 12890, 11120, 10290, 9787, 9361, 9051, 8951, 8945,
        ],
        [
            24220, 17870, 13980, 11790, 10640, 9984, 9547, 9207, 9022, 9151,
        ],
    ],
};
/// c~_y (nu=0.5): L/B = 1, 2, 4, 6, 10, ∞ (1000).
const CY_HALF: Chart = Chart {
    b_over_l: &[1.0, 0.5, 0.25, 0.16666666666666666, 0.1, 0.001],
    curves: &[
        [8670, 8230, 7952, 7786, 7699, 7627, 7586, 7624, 7748, 8119],
        [9977, 9977, 9963, 9901, 9632, 9317, 8953, 8737, 8619, 8601],
        [
            11900, 11850, 11640, 11030, 10380, 9992, 9608, 9327, 9090, 9220,
        ],
        [
            13690, 13370, 12550, 11020, 10200, 9654, 9254, 8997, 8900, 8876,
        ],
        [
            18990, 15370, 12890, 11120, 10290, 9787, 9361, 9051, 8951, 8945,
        ],
        [
            30070, 21480, 15700, 12920, 11500, 10620, 10230, 9965, 9647, 9358,
        ],
    ],
};
/// c~_rx: L/B = 1, 2, 4, 6, 10.
const CRX: Chart = Chart {
    b_over_l: &[1.0, 0.5, 0.25, 0.16666666666666666, 0.1],
    curves: &[
        [10, 470, 1070, 1845, 2618, 3281, 3844, 4283, 4682, 5073],
        [10, 729, 1533, 2436, 3237, 3839, 4322, 4749, 5138, 5523],
        [10, 958, 1920, 2875, 3575, 4117, 4584, 4976, 5355, 5814],
        [10, 1211, 2245, 3158, 3921, 4433, 4834, 5230, 5611, 6017],
        [10, 1527, 2606, 3435, 4129, 4700, 5168, 5536, 5930, 6308],
    ],
};
/// c~_ry: L/B = 1, 2, 4, 6, 10, ∞ (1000).
const CRY: Chart = Chart {
    b_over_l: &[1.0, 0.5, 0.25, 0.16666666666666666, 0.1, 0.001],
    curves: &[
        [-22, 427, 1082, 1805, 2693, 3460, 4115, 4635, 5075, 5493],
        [56, 1354, 2878, 4248, 5328, 6157, 6876, 7459, 7954, 8386],
        [90, 5096, 7022, 7836, 8182, 8500, 8825, 9124, 9444, 9798],
        [224, 7210, 9050, 9614, 9652, 9741, 9849, 9965, 9982, 10000],
        [
            202, 8797, 9786, 9983, 10000, 10000, 10000, 10000, 10000, 10000,
        ],
        [
            10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000,
        ],
    ],
};
/// c~_t: L/B = 1, 2, 3, 4, 6, ∞ (1000).
const CT: Chart = Chart {
    b_over_l: &[
        1.0,
        0.5,
        0.3333333333333333,
        0.25,
        0.16666666666666666,
        0.001,
    ],
    curves: &[
        [10, 385, 938, 1696, 2560, 3491, 4404, 5306, 6210, 7171],
        [10, 912, 2596, 4182, 5407, 6424, 7191, 7833, 8374, 8866],
        [10, 1896, 4323, 6588, 7840, 8414, 8719, 8898, 9095, 9309],
        [10, 3115, 6502, 8543, 9193, 9532, 9651, 9658, 9677, 9713],
        [
            10, 5007, 8530, 9474, 9834, 10000, 10000, 10000, 10000, 10000,
        ],
        [
            10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000,
        ],
    ],
};
