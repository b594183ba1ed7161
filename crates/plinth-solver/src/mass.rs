//! Mass properties of a rigid assembly: total mass, combined C.G. and the full inertia tensor.
//!
//! The assembly is a set of rigid parts (machine units, the concrete block), each with its mass,
//! the position of its own C.G. and its own inertia tensor about that C.G. (zero for a point mass).
//! The combined tensor about the combined C.G. follows from the parallel-axis (Huygens–Steiner)
//! theorem in tensor form, `J = Σ [J_i + m_i (|d_i|² 1 − d_i d_iᵀ)]`, `d_i = r_i − r_cg`
//! (Goldstein, *Classical Mechanics*, 3rd ed., §5.3).
//!
//! Sign convention: the inertia **tensor** `J` has `J_xx = Σ m (y² + z²)` on the diagonal and
//! `J_yz = −Σ m y z` off it (so the seed's 1.5 m block has `J_yz ≈ −3.9e3 kg·m²`); the angular
//! momentum is `H = J ω`, so `J` is the rotational block of the 6×6 mass matrix.

use nalgebra::{Matrix3, Matrix6, Vector3};

/// Concrete density used when a block gives neither its mass nor its density (kg/m³).
///
/// 2400 kg/m³ is the usual value for plain/reinforced concrete (Eurocode 1, EN 1991-1-1 Table A.1
/// gives 24 kN/m³ for normal-weight concrete); the seed's block masses equal
/// `2 m × 5.985 m × depth × 2400 kg/m³` (Appendix 3, Table 3).
pub const DEFAULT_CONCRETE_DENSITY_KG_M3: f64 = 2400.0;

/// One rigid part of the assembly.
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    /// Label (e.g. `engine`, `block`).
    pub name: String,
    /// Mass (kg), > 0.
    pub mass_kg: f64,
    /// Position of the part's own C.G. in the case coordinates (m).
    pub position_m: Vector3<f64>,
    /// The part's own inertia tensor about its own C.G., case axes (kg·m²); zero for a point mass.
    pub inertia_kg_m2: Matrix3<f64>,
}

impl Part {
    /// A point mass: no inertia of its own (the seed's model of every machine unit).
    pub fn point(name: impl Into<String>, mass_kg: f64, position_m: Vector3<f64>) -> Self {
        Self {
            name: name.into(),
            mass_kg,
            position_m,
            inertia_kg_m2: Matrix3::zeros(),
        }
    }
}

/// Centroidal inertia tensor of a homogeneous rectangular prism with edges along the axes (kg·m²).
///
/// `J_xx = m (b² + d²)/12` etc. for edges `a, b, d` along x, y, z (any dynamics text, e.g.
/// Meriam & Kraige, *Engineering Mechanics: Dynamics*, Table D/4). The tensor is diagonal.
pub fn prism_inertia(mass_kg: f64, size_m: [f64; 3]) -> Matrix3<f64> {
    let [a, b, d] = size_m;
    Matrix3::from_diagonal(&Vector3::new(
        mass_kg * (b * b + d * d) / 12.0,
        mass_kg * (a * a + d * d) / 12.0,
        mass_kg * (a * a + b * b) / 12.0,
    ))
}

/// The inertia tensor of a point mass `m` at offset `d` from the reference point (kg·m²):
/// `m (|d|² 1 − d dᵀ)` (parallel-axis theorem in tensor form).
pub fn point_inertia(mass_kg: f64, offset_m: Vector3<f64>) -> Matrix3<f64> {
    mass_kg * (Matrix3::identity() * offset_m.norm_squared() - offset_m * offset_m.transpose())
}

/// Total mass, combined C.G. and inertia tensor about the combined C.G.
#[derive(Clone, Debug, PartialEq)]
pub struct MassProperties {
    /// Total mass (kg).
    pub total_mass_kg: f64,
    /// Combined C.G. in the case coordinates (m).
    pub cg_m: Vector3<f64>,
    /// Full inertia tensor about axes through the combined C.G., parallel to the case axes
    /// (kg·m²), products of inertia included (`J_yz = −Σ m y z`).
    pub inertia_kg_m2: Matrix3<f64>,
}

impl MassProperties {
    /// Combine rigid parts. Returns `None` when the total mass is not positive and finite.
    pub fn of_parts(parts: &[Part]) -> Option<Self> {
        let total: f64 = parts.iter().map(|p| p.mass_kg).sum();
        if !(total.is_finite() && total > 0.0) {
            return None;
        }
        let cg = parts
            .iter()
            .fold(Vector3::zeros(), |acc, p| acc + p.position_m * p.mass_kg)
            / total;
        let inertia = parts.iter().fold(Matrix3::zeros(), |acc, p| {
            acc + p.inertia_kg_m2 + point_inertia(p.mass_kg, p.position_m - cg)
        });
        Some(Self {
            total_mass_kg: total,
            cg_m: cg,
            inertia_kg_m2: inertia,
        })
    }

    /// The same properties with the products of inertia set to zero: the seed's diagonal
    /// `diag(m, m, m, I_x, I_y, I_z)` mass matrix (seed Eq. 5, with its `I_y` typo corrected).
    pub fn without_products(&self) -> Self {
        Self {
            inertia_kg_m2: Matrix3::from_diagonal(&self.inertia_kg_m2.diagonal()),
            ..self.clone()
        }
    }

    /// Moment of inertia about the axis along unit vector `axis` through the point `point_m`
    /// (case coordinates) (kg·m²): `nᵀ J n + m (|d|² − (n·d)²)`, `d = point − C.G.`.
    pub fn moment_about_axis(&self, axis: Vector3<f64>, point_m: Vector3<f64>) -> f64 {
        let n = axis.normalize();
        let d = point_m - self.cg_m;
        (n.transpose() * self.inertia_kg_m2 * n)[(0, 0)]
            + self.total_mass_kg * (d.norm_squared() - n.dot(&d).powi(2))
    }

    /// The 6×6 rigid-body mass matrix about the C.G. in the DOF order `p q r θx θy θz`
    /// (kg, kg·m²): `diag(m, m, m)` and the inertia tensor.
    pub fn mass_matrix(&self) -> Matrix6<f64> {
        let mut m = Matrix6::zeros();
        for i in 0..3 {
            m[(i, i)] = self.total_mass_kg;
        }
        m.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&self.inertia_kg_m2);
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tolerance::{assert_close, Tol};

    /// Round-off only: every value below is a short sum of products of exact inputs.
    const EXACT: Tol = Tol {
        rel: 1e-12,
        abs: 1e-9,
    };

    #[test]
    fn two_point_masses_on_a_line() {
        // Closed form: masses m1, m2 at distance L have I = m1 m2 L² / (m1 + m2) about their C.G.
        let parts = [
            Part::point("a", 2.0, Vector3::new(0.0, 0.0, 0.0)),
            Part::point("b", 6.0, Vector3::new(0.0, 4.0, 0.0)),
        ];
        let mp = MassProperties::of_parts(&parts).unwrap();
        assert_close("mass", mp.total_mass_kg, 8.0, EXACT);
        assert_close("cg y", mp.cg_m.y, 3.0, EXACT);
        let i = 2.0 * 6.0 * 16.0 / 8.0;
        assert_close("J_xx", mp.inertia_kg_m2[(0, 0)], i, EXACT);
        assert_close("J_zz", mp.inertia_kg_m2[(2, 2)], i, EXACT);
        assert_close("J_yy", mp.inertia_kg_m2[(1, 1)], 0.0, EXACT);
    }

    #[test]
    fn product_of_inertia_sign() {
        // Two equal masses at (0, 1, 1) and (0, −1, −1): Σ m y z = 2 m, so J_yz = −2 m.
        let parts = [
            Part::point("a", 3.0, Vector3::new(0.0, 1.0, 1.0)),
            Part::point("b", 3.0, Vector3::new(0.0, -1.0, -1.0)),
        ];
        let mp = MassProperties::of_parts(&parts).unwrap();
        assert_close("J_yz", mp.inertia_kg_m2[(1, 2)], -6.0, EXACT);
        assert_close("J_zy", mp.inertia_kg_m2[(2, 1)], -6.0, EXACT);
        assert_close("J_xx", mp.inertia_kg_m2[(0, 0)], 12.0, EXACT);
        let diag = mp.without_products();
        assert_close("J_yz neglected", diag.inertia_kg_m2[(1, 2)], 0.0, EXACT);
        assert_close("J_xx kept", diag.inertia_kg_m2[(0, 0)], 12.0, EXACT);
    }

    #[test]
    fn prism_tensor_equals_a_grid_of_point_masses() {
        // n³ equal point masses at the cell centres of an a × b × d prism: Σ x²/n = a²(1 − 1/n²)/12
        // per axis (midpoint sum of x² in closed form), so J_xx = m (b² + d²)(1 − 1/n²)/12.
        let (m, size, n) = (30.0, [2.0, 5.985, 1.5], 8usize);
        let mut parts = Vec::new();
        for i in 0..n {
            for j in 0..n {
                for k in 0..n {
                    let c = |idx: usize, len: f64| (idx as f64 + 0.5) / n as f64 * len;
                    let pos = Vector3::new(c(i, size[0]), c(j, size[1]), c(k, size[2]));
                    parts.push(Part::point("cell", m / (n * n * n) as f64, pos));
                }
            }
        }
        let grid = MassProperties::of_parts(&parts).unwrap();
        let shrink = 1.0 - 1.0 / (n * n) as f64;
        let exact = prism_inertia(m, size);
        for a in 0..3 {
            assert_close(
                "grid J_aa",
                grid.inertia_kg_m2[(a, a)],
                exact[(a, a)] * shrink,
                EXACT,
            );
            for b in 0..3 {
                if a != b {
                    assert_close("grid product", grid.inertia_kg_m2[(a, b)], 0.0, EXACT);
                }
            }
        }
    }

    #[test]
    fn prism_moment_about_a_shifted_axis() {
        // The moment about a parallel axis through the base centre adds m · (distance)².
        let m = 12.0;
        let p = Part {
            name: "block".into(),
            mass_kg: m,
            position_m: Vector3::new(1.0, 2.0, 3.0),
            inertia_kg_m2: prism_inertia(m, [2.0, 4.0, 6.0]),
        };
        let mp = MassProperties::of_parts(std::slice::from_ref(&p)).unwrap();
        assert_close(
            "J_xx",
            mp.inertia_kg_m2[(0, 0)],
            m * (16.0 + 36.0) / 12.0,
            EXACT,
        );
        // axis along x through the bottom face centre (1, 2, 0): + m · 3²
        let ib = mp.moment_about_axis(Vector3::x(), Vector3::new(1.0, 2.0, 0.0));
        assert_close("J_x base", ib, m * 52.0 / 12.0 + m * 9.0, EXACT);
    }

    #[test]
    fn zero_mass_is_refused() {
        assert!(MassProperties::of_parts(&[]).is_none());
    }
}
