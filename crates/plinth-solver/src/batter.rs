//! Battered (raked) piles: a pile's head impedance, given in its own axes, turned into the case
//! axes (docs/theory.md §14).
//!
//! A pile with batter `β` (the angle of its axis from the vertical) leaning towards the plan
//! azimuth `φ` (from +x towards +y: the direction in which its tip lies from its head) has the
//! unit axis, pointing from tip to head, `u = (−sin β cos φ, −sin β sin φ, cos β)`. Its head
//! impedance in its own axes (local z along `u`) is the vertical pile's of §2 (Novak's pattern,
//! which is the same in every pair of local axes normal to `u`). `R` turns the case's z axis
//! into `u` (a rotation by `β` about the horizontal axis `k = (sin φ, −cos φ, 0)`), and since
//! forces, moments, displacements and rotations all turn with `R`, the head impedance in the
//! case axes is `Q Z Qᵀ`, `Q = diag(R, R)`: the coordinate transformation of a stiffness matrix.

use nalgebra::{Matrix3, Matrix6, Rotation3, Unit, Vector3};
use num_complex::Complex64;
use serde::Serialize;

/// A pile's batter: its axis's angle from the vertical and the plan direction it leans to.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Batter {
    /// Angle of the pile's axis from the vertical (rad), in `[0, π/2)`; 0 for a vertical pile.
    pub angle_rad: f64,
    /// Plan direction from the head towards the tip, from +x towards +y (rad).
    pub azimuth_rad: f64,
}

impl Batter {
    /// `true` for a vertical pile (angle 0).
    pub fn is_vertical(&self) -> bool {
        self.angle_rad == 0.0
    }

    /// The pile's axis from tip to head, a unit vector in the case axes.
    pub fn axis(&self) -> Vector3<f64> {
        let (sb, cb) = self.angle_rad.sin_cos();
        let (sp, cp) = self.azimuth_rad.sin_cos();
        Vector3::new(-sb * cp, -sb * sp, cb)
    }

    /// `R`: the case's z axis turned into [`Batter::axis`]; exactly the identity for a vertical pile.
    pub fn rotation(&self) -> Matrix3<f64> {
        if self.is_vertical() {
            return Matrix3::identity();
        }
        let (sp, cp) = self.azimuth_rad.sin_cos();
        let k = Unit::new_normalize(Vector3::new(sp, -cp, 0.0));
        Rotation3::from_axis_angle(&k, self.angle_rad).into_inner()
    }

    /// `Q Z Qᵀ` of a complex head impedance in the pile's axes (module doc).
    pub fn to_case_axes(&self, z: &Matrix6<Complex64>) -> Matrix6<Complex64> {
        if self.is_vertical() {
            return *z;
        }
        let q = self.block_rotation().map(|v| Complex64::new(v, 0.0));
        q * z * q.transpose()
    }

    /// `Q Z Qᵀ` of a real head matrix (stiffness or damping) in the pile's axes.
    pub fn to_case_axes_real(&self, z: &Matrix6<f64>) -> Matrix6<f64> {
        if self.is_vertical() {
            return *z;
        }
        let q = self.block_rotation();
        q * z * q.transpose()
    }

    fn block_rotation(&self) -> Matrix6<f64> {
        let r = self.rotation();
        let mut q = Matrix6::zeros();
        q.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
        q.fixed_view_mut::<3, 3>(3, 3).copy_from(&r);
        q
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tolerance::{assert_close, Tol};

    #[test]
    fn the_rotation_turns_z_into_the_axis_and_is_orthogonal() {
        for (b, p) in [(0.2, 0.0), (0.3, 1.0), (1.2, -2.5), (0.0, 0.7)] {
            let batter = Batter {
                angle_rad: b,
                azimuth_rad: p,
            };
            let r = batter.rotation();
            let z = r * Vector3::z();
            let u = batter.axis();
            for i in 0..3 {
                assert_close("R e_z = u", z[i], u[i], Tol::abs(1e-15));
            }
            let e = r.transpose() * r - Matrix3::identity();
            assert!(e.abs().max() < 1e-15, "RᵀR = I");
            assert_close("a proper rotation", r.determinant(), 1.0, Tol::abs(1e-14));
            // The tip lies towards the azimuth: −u has the plan direction (cos φ, sin φ).
            if b > 0.0 {
                let plan = (-u.y).atan2(-u.x);
                assert_close("the plan direction of the tip", plan, p, Tol::abs(1e-14));
            }
        }
    }
}
