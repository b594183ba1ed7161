//! Stability of the first-order system, undamped natural frequencies and modes, resonance checks.
//!
//! `M x'' + C x' + K x = 0` written for `y = (x, x')` is `y' = A y` with
//! `A = [[0, I], [−M⁻¹K, −M⁻¹C]]` (any vibration text, e.g. Meirovitch, *Principles and Techniques
//! of Vibrations*, 1997, §4.10). Free motion decays when every eigenvalue of `A` has a negative real
//! part; the largest real part is the growth rate (1/s). Undamped natural frequencies solve the
//! symmetric-definite problem `K φ = ω² M φ` when M and K are symmetric and M positive definite
//! (Cholesky reduction `L⁻¹ K L⁻ᵀ`, Golub & Van Loan, *Matrix Computations*, 4th ed., §8.7.2).

use crate::system::LinearSystem;
use nalgebra::DMatrix;
use num_complex::Complex64;
use serde::Serialize;
use std::f64::consts::TAU;

/// Relative tolerance for "the real part is zero" of a first-order eigenvalue, relative to the
/// largest eigenvalue magnitude (dimensionless). The QR eigenvalue algorithm is backward stable, so
/// eigenvalue errors are of order `ε ‖A‖`; 1e-9 leaves ample room above round-off.
pub const MARGINAL_REL_TOL: f64 = 1e-9;

/// Relative tolerance for "M and K are symmetric" (dimensionless, on the largest entry).
pub const SYMMETRY_REL_TOL: f64 = 1e-12;

/// Whether free vibrations decay.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StabilityClass {
    /// Every first-order eigenvalue has a negative real part.
    Stable,
    /// The largest real part is zero (within [`MARGINAL_REL_TOL`]): free vibrations neither grow nor decay.
    Marginal,
    /// Some eigenvalue has a positive real part: free vibrations grow.
    Unstable,
}

/// The first-order eigen-analysis.
#[derive(Clone, Debug, PartialEq)]
pub struct Stability {
    /// Eigenvalues λ of `A` (1/s), sorted by decreasing real part.
    pub eigenvalues: Vec<Complex64>,
    /// Largest real part (1/s): the growth rate of free vibrations (negative: decay rate).
    pub growth_rate_per_s: f64,
    /// Stable, marginal or unstable.
    pub class: StabilityClass,
}

impl Stability {
    /// Whether free vibrations decay (the steady state is reached from rest).
    pub fn is_stable(&self) -> bool {
        self.class == StabilityClass::Stable
    }

    /// A sentence for the engineer.
    pub fn describe(&self) -> String {
        match self.class {
            StabilityClass::Stable => format!(
                "stable: free vibrations decay (slowest decay rate {} 1/s)",
                crate::number::short(-self.growth_rate_per_s)
            ),
            StabilityClass::Marginal => "marginally stable: some free vibration neither grows nor decays (an eigenvalue of the first-order system lies on the imaginary axis); the periodic solution exists but is not reached from rest".to_string(),
            StabilityClass::Unstable => format!(
                "unstable: free vibrations grow at {} 1/s (first-order eigenvalue with positive real part); the periodic solution exists but is not reached from rest",
                crate::number::short(self.growth_rate_per_s)
            ),
        }
    }
}

/// Why the eigen-analysis could not be done.
#[derive(Clone, Debug, PartialEq)]
pub enum StabilityError {
    /// M is singular: the first-order form does not exist.
    SingularMass,
    /// The eigenvalue iteration did not converge or met a non-finite value.
    NoConvergence,
}

/// The first-order matrix `A = [[0, I], [−M⁻¹K, −M⁻¹C]]` (1/s and 1/s²), or `None` when M is singular.
pub fn first_order_matrix(system: &LinearSystem) -> Option<DMatrix<f64>> {
    let n = system.n_dof();
    let lu = system.mass.clone().lu();
    let mk = lu.solve(&system.stiffness)?;
    let mc = lu.solve(&system.damping)?;
    if mk.iter().chain(mc.iter()).any(|v| !v.is_finite()) {
        return None;
    }
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
        for j in 0..n {
            a[(n + i, j)] = -mk[(i, j)];
            a[(n + i, n + j)] = -mc[(i, j)];
        }
    }
    Some(a)
}

/// Sweeps of [`balance`] at most. It converges in a few sweeps on the matrices of a foundation
/// (each sweep moves a row/column pair's norms within a factor 2 of each other); the cap only
/// stops the rare input whose scales never settle. Balancing is an aid to accuracy, exact
/// whenever it stops, so stopping early costs nothing but that aid.
const MAX_BALANCING_SWEEPS: usize = 100;

/// The 2-norm of `xs` without overflow or underflow of the squares (scaled by the largest
/// magnitude).
fn norm2(xs: impl Iterator<Item = f64> + Clone) -> f64 {
    let largest = xs.clone().fold(0.0_f64, |m, x| m.max(x.abs()));
    if largest == 0.0 || !largest.is_finite() {
        return largest;
    }
    largest * xs.map(|x| (x / largest).powi(2)).sum::<f64>().sqrt()
}

/// Parlett–Reinsch balancing in place, `A ← D⁻¹ A D` with `D` diagonal of powers of 2 (exact in
/// binary arithmetic), as LAPACK's xGEBAL without its permutations and as nalgebra's
/// `balance_parlett_reinsch` (the 2-norms of each column and row, the diagonal included, brought
/// within a factor 2 when that lowers their squares' sum by 5 %). Unlike nalgebra's, whose loop
/// runs until convergence and never ends on some inputs with entries 300 decades apart, the
/// norms are scaled, the factors bounded and the sweeps capped, so it ends on any input.
fn balance(a: &mut DMatrix<f64>) {
    let n = a.nrows();
    for _ in 0..MAX_BALANCING_SWEEPS {
        let mut converged = true;
        for i in 0..n {
            let c = norm2(a.column(i).iter().copied());
            let r = norm2(a.row(i).iter().copied());
            if c == 0.0 || r == 0.0 || !c.is_finite() || !r.is_finite() {
                continue;
            }
            let (mut cc, mut rr, mut f) = (c, r, 1.0_f64);
            while cc < rr / 2.0 && f < 1e300 {
                cc *= 2.0;
                rr /= 2.0;
                f *= 2.0;
            }
            while cc >= rr * 2.0 && f > 1e-300 {
                cc /= 2.0;
                rr *= 2.0;
                f /= 2.0;
            }
            let s = c.max(r);
            let before = (c / s).powi(2) + (r / s).powi(2);
            let after = (cc / s).powi(2) + (rr / s).powi(2);
            if after < 0.95 * before {
                converged = false;
                a.column_mut(i).scale_mut(f);
                a.row_mut(i).unscale_mut(f);
            }
        }
        if converged {
            break;
        }
    }
}

/// Eigenvalues of the first-order system and the stability class.
pub fn stability(system: &LinearSystem) -> Result<Stability, StabilityError> {
    let mut a = first_order_matrix(system).ok_or(StabilityError::SingularMass)?;
    // Balanced first (a diagonal similarity, exact in binary: LAPACK xGEBAL's Parlett–Reinsch
    // scaling): the blocks of A differ in scale by ‖M⁻¹K‖ (1e28 for a mass of 1e-20 kg on
    // soil), and the eigenvalues' round-off ε‖A‖ shrinks with the norm.
    balance(&mut a);
    let schur = nalgebra::linalg::Schur::try_new(a, f64::EPSILON, 10_000)
        .ok_or(StabilityError::NoConvergence)?;
    let mut eigenvalues: Vec<Complex64> = schur.complex_eigenvalues().iter().copied().collect();
    if eigenvalues
        .iter()
        .any(|l| !(l.re.is_finite() && l.im.is_finite()))
    {
        return Err(StabilityError::NoConvergence);
    }
    // Largest real part first, then largest imaginary part: two stable passes, the minor key first.
    crate::order::sort_by_f64_key(&mut eigenvalues, |l| -l.im);
    crate::order::sort_by_f64_key(&mut eigenvalues, |l| -l.re);
    let growth = eigenvalues
        .first()
        .map(|l| l.re)
        .unwrap_or(f64::NEG_INFINITY);
    let scale = eigenvalues.iter().map(|l| l.norm()).fold(0.0, f64::max);
    if energy_decays(system) {
        // Symmetric M, C, K, all positive definite: the energy ½(x'ᵀMx' + xᵀKx) falls at the
        // rate x'ᵀCx' > 0, so every free motion decays (Meirovitch, *Principles and Techniques
        // of Vibrations*, 1997, §4.10), whatever the scales; eigenvalues computed with a
        // non-negative real part are round-off of widely spread magnitudes, left out of the rate.
        let slowest = eigenvalues
            .iter()
            .map(|l| l.re)
            .filter(|re| *re < 0.0)
            .fold(f64::NEG_INFINITY, f64::max);
        // No eigenvalue came out with a negative real part (all round-off): the rate is unknown
        // but not positive; 0 rather than -inf, which no report could print.
        let slowest = if slowest.is_finite() { slowest } else { 0.0 };
        return Ok(Stability {
            eigenvalues,
            growth_rate_per_s: slowest,
            class: StabilityClass::Stable,
        });
    }
    let class = if growth > MARGINAL_REL_TOL * scale {
        StabilityClass::Unstable
    } else if growth >= -MARGINAL_REL_TOL * scale {
        StabilityClass::Marginal
    } else {
        StabilityClass::Stable
    };
    Ok(Stability {
        eigenvalues,
        growth_rate_per_s: growth,
        class,
    })
}

/// Whether M, C and K are symmetric and positive definite (Cholesky succeeds on each), so that
/// free vibrations decay by the energy argument.
fn energy_decays(system: &LinearSystem) -> bool {
    [&system.mass, &system.damping, &system.stiffness]
        .iter()
        .all(|m| m.is_square() && is_symmetric(m) && (*m).clone().cholesky().is_some())
}

/// One undamped mode.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Mode {
    /// Natural frequency (Hz).
    pub freq_hz: f64,
    /// Natural circular frequency (rad/s).
    pub omega_rad_s: f64,
    /// Mode shape (m or rad per DOF), scaled so that its largest-magnitude entry is +1.
    pub shape: Vec<f64>,
    /// The DOF holding the largest share of the mode's kinetic energy `φᵢ (M φ)ᵢ`.
    pub dominant_dof: String,
    /// That share (0…1, dimensionless).
    pub dominant_share: f64,
}

/// The undamped modes, or why they are not defined.
#[derive(Clone, Debug, PartialEq)]
pub enum Modes {
    /// Modes sorted by increasing frequency; `negative_stiffness_modes` counts eigenvalues
    /// `ω² < 0` (K indefinite: statically unstable directions), which have no natural frequency.
    Found {
        /// The modes with `ω² > 0`.
        modes: Vec<Mode>,
        /// Number of modes with `ω² ≤ 0`.
        non_positive: usize,
    },
    /// M or K is not symmetric, so undamped modes are not defined by the symmetric theory.
    NotSymmetric,
    /// M is not positive definite.
    MassNotPositiveDefinite,
}

fn is_symmetric(m: &DMatrix<f64>) -> bool {
    let scale = m.iter().fold(0.0_f64, |s, v| s.max(v.abs()));
    (0..m.nrows())
        .all(|i| (0..i).all(|j| (m[(i, j)] - m[(j, i)]).abs() <= SYMMETRY_REL_TOL * scale))
}

/// Undamped natural frequencies and modes (`K φ = ω² M φ`) when M, K are symmetric and M is
/// positive definite.
pub fn undamped_modes(system: &LinearSystem) -> Modes {
    if !(system.mass.is_square() && is_symmetric(&system.mass) && is_symmetric(&system.stiffness)) {
        return Modes::NotSymmetric;
    }
    let m = (&system.mass + system.mass.transpose()) * 0.5;
    let k = (&system.stiffness + system.stiffness.transpose()) * 0.5;
    let Some(chol) = m.clone().cholesky() else {
        return Modes::MassNotPositiveDefinite;
    };
    let l = chol.l();
    // B = L⁻¹ K L⁻ᵀ.
    let Some(x) = l.solve_lower_triangular(&k) else {
        return Modes::MassNotPositiveDefinite;
    };
    let Some(bt) = l.solve_lower_triangular(&x.transpose()) else {
        return Modes::MassNotPositiveDefinite;
    };
    let b = (&bt + bt.transpose()) * 0.5;
    let eig = b.symmetric_eigen();
    let order = crate::order::argsort(eig.eigenvalues.as_slice());
    let lt = l.transpose();
    let mut modes = Vec::new();
    let mut non_positive = 0;
    for i in order {
        let w2 = eig.eigenvalues[i];
        if w2.is_nan() || w2 <= 0.0 {
            non_positive += 1;
            continue;
        }
        let y = eig.eigenvectors.column(i).into_owned();
        let Some(mut phi) = lt.solve_upper_triangular(&y) else {
            continue;
        };
        let (imax, _) =
            phi.iter().enumerate().fold(
                (0, 0.0),
                |b, (j, v)| if v.abs() > b.1 { (j, v.abs()) } else { b },
            );
        let s = phi[imax];
        if s != 0.0 {
            phi /= s;
        }
        let mphi = &m * &phi;
        let energy: Vec<f64> = phi.iter().zip(mphi.iter()).map(|(a, b)| a * b).collect();
        let total: f64 = energy.iter().sum();
        let (jdom, edom) = energy
            .iter()
            .enumerate()
            .fold(
                (0, f64::NEG_INFINITY),
                |b, (j, e)| if *e > b.1 { (j, *e) } else { b },
            );
        let omega = w2.sqrt();
        modes.push(Mode {
            freq_hz: omega / TAU,
            omega_rad_s: omega,
            shape: phi.iter().copied().collect(),
            dominant_dof: system.dof_names.get(jdom).cloned().unwrap_or_default(),
            dominant_share: if total > 0.0 { edom / total } else { 0.0 },
        });
    }
    Modes::Found {
        modes,
        non_positive,
    }
}

#[cfg(test)]
mod balancing_tests {
    use super::*;

    #[test]
    fn balancing_keeps_the_eigenvalues_and_ends_on_extreme_scales() {
        // A similarity: the eigenvalues stay (a 2×2 with eigenvalues 1 and 3, badly scaled).
        let mut a = DMatrix::from_row_slice(2, 2, &[2.0, 1e6, 1e-6, 2.0]);
        balance(&mut a);
        let eig = a.complex_eigenvalues();
        let mut re: Vec<f64> = eig.iter().map(|l| l.re).collect();
        re.sort_by(f64::total_cmp);
        crate::tolerance::assert_close(
            "eigenvalue 1",
            re[0],
            1.0,
            crate::tolerance::Tol::rel(1e-12),
        );
        crate::tolerance::assert_close(
            "eigenvalue 3",
            re[1],
            3.0,
            crate::tolerance::Tol::rel(1e-12),
        );
        assert!(a[(0, 1)].abs() < 1e2 && a[(1, 0)].abs() > 1e-2, "{a}");
        // Entries 300 decades apart (the fuzzer's case that kept nalgebra's loop running).
        let mut b = DMatrix::from_row_slice(
            3,
            3,
            &[0.0, 1.0, 0.0, 1e-300, 0.0, 1e155, 1e300, 1e-300, 1.0],
        );
        balance(&mut b);
        assert!(b.iter().all(|x| !x.is_nan()));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tolerance::{assert_close, Tol};

    #[test]
    fn sdof_eigenvalues_and_frequency() {
        // m = 2, c = 0.4, k = 200: λ = −c/2m ± i √(k/m − (c/2m)²).
        let sys = LinearSystem {
            dof_names: vec!["x1".into()],
            mass: DMatrix::from_element(1, 1, 2.0),
            damping: DMatrix::from_element(1, 1, 0.4),
            stiffness: DMatrix::from_element(1, 1, 200.0),
        };
        let s = stability(&sys).unwrap();
        assert_eq!(s.class, StabilityClass::Stable);
        // Backward-stable QR: eigenvalues to ~1e-14 relative.
        assert_close("re", s.eigenvalues[0].re, -0.1, Tol::rel(1e-12));
        assert_close(
            "im",
            s.eigenvalues[0].im.abs(),
            (100.0_f64 - 0.01).sqrt(),
            Tol::rel(1e-12),
        );
        let Modes::Found { modes, .. } = undamped_modes(&sys) else {
            panic!("no modes")
        };
        assert_close("f", modes[0].freq_hz, 10.0 / TAU, Tol::rel(1e-14));
    }
}
