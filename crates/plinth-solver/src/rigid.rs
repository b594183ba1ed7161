//! Rigid-body kinematics (seed Eq. 1): the 6×6 transform from C.G. motion to motion at a point.
//!
//! DOF order everywhere: `p, q, r, theta_x, theta_y, theta_z` (translations along and rotations
//! about x, y, z; z up; right-hand rule).

use nalgebra::{Matrix6, Vector3};

/// DOF names of a rigid body, in the seed's symbols.
pub const RIGID_DOF_NAMES: [&str; 6] = ["p", "q", "r", "theta_x", "theta_y", "theta_z"];

/// A rigid-body DOF's symbol and what it is, in words: `theta_z` → (`θz`, "rotation about z");
/// any other name (a general system's DOF) as it is, with no words.
pub fn dof_symbol(dof: &str) -> (&str, &'static str) {
    match dof {
        "p" => ("p", "translation along x"),
        "q" => ("q", "translation along y"),
        "r" => ("r", "translation along z"),
        "theta_x" => ("θx", "rotation about x"),
        "theta_y" => ("θy", "rotation about y"),
        "theta_z" => ("θz", "rotation about z"),
        _ => (dof, ""),
    }
}

/// `T(a)` such that the displacement at point `a` (relative to the C.G., m) is `T · X_cg`.
///
/// Seed Eq. 1: `p_A = p − y_A θz + z_A θy`, `q_A = q + x_A θz − z_A θx`,
/// `r_A = r − x_A θy + y_A θx`, rotations unchanged. A support with 6×6 stiffness `K_A` at `a`
/// contributes `Tᵀ K_A T` at the C.G.; a load `(F, M)` at `a` contributes `Tᵀ (F, M)`, i.e. the same
/// force and `M + a × F`.
pub fn point_transform(a: Vector3<f64>) -> Matrix6<f64> {
    let (x, y, z) = (a.x, a.y, a.z);
    #[rustfmt::skip]
    let t = Matrix6::new(
        1.0, 0.0, 0.0, 0.0,   z,  -y,
        0.0, 1.0, 0.0,  -z, 0.0,   x,
        0.0, 0.0, 1.0,   y,  -x, 0.0,
        0.0, 0.0, 0.0, 1.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 1.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    );
    t
}

/// The displacement (m) of a body point at `a` from the C.G. (m) when the C.G. moves by `x`
/// (`p, q, r` in m, `θx, θy, θz` in rad): the translation rows of [`point_transform`] (seed
/// Eq. 1, `docs/theory.md §11.1`), written out because the page's 3-D view moves every drawn
/// vertex by it each frame.
pub fn point_displacement(a: [f64; 3], x: &[f64; 6]) -> [f64; 3] {
    let [ax, ay, az] = a;
    [
        x[0] - ay * x[5] + az * x[4],
        x[1] + ax * x[5] - az * x[3],
        x[2] - ax * x[4] + ay * x[3],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn point_displacement_is_the_translation_rows_of_t() {
        let a = [0.3, -1.2, 2.0];
        let x = [1e-4, -2e-4, 3e-5, 1e-5, -4e-5, 2e-5];
        let full = point_transform(Vector3::from(a)) * nalgebra::Vector6::from(x);
        let u = point_displacement(a, &x);
        for i in 0..3 {
            assert!((u[i] - full[i]).abs() <= 1e-15 * full[i].abs().max(1e-12));
        }
    }

    #[test]
    fn load_transfer_is_force_plus_lever_moment() {
        let a = Vector3::new(0.3, -1.2, 2.0);
        let f = Vector3::new(10.0, -4.0, 7.0);
        let load_at_a = nalgebra::Vector6::new(f.x, f.y, f.z, 0.0, 0.0, 0.0);
        let at_cg = point_transform(a).transpose() * load_at_a;
        let m = a.cross(&f);
        let expected = nalgebra::Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z);
        assert!((at_cg - expected).norm() < 1e-12);
    }
}
