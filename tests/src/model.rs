//! Hand-built linear systems and loads for the solver-level tests: matrices typed row by row, a
//! load on one DOF, harmonic terms from (ω, cos, sin) triples.

use nalgebra::{DMatrix, DVector};
use plinth_solver::load::{HarmonicTerm, LoadComponent, TimeLaw};
use plinth_solver::system::LinearSystem;

/// `M ẍ + C ẋ + K x = f` with the matrices given row by row (`n × n` for `n` DOF names).
pub fn system(mass: &[f64], damping: &[f64], stiffness: &[f64], names: &[&str]) -> LinearSystem {
    let n = names.len();
    LinearSystem {
        dof_names: names.iter().map(|s| s.to_string()).collect(),
        mass: DMatrix::from_row_slice(n, n, mass),
        damping: DMatrix::from_row_slice(n, n, damping),
        stiffness: DMatrix::from_row_slice(n, n, stiffness),
    }
}

/// A load named `name` with time law `law` acting on DOF `dof` alone, of `n`.
pub fn load_on(n: usize, dof: usize, name: &str, law: TimeLaw) -> LoadComponent {
    let mut pattern = DVector::zeros(n);
    pattern[dof] = 1.0;
    LoadComponent {
        name: name.into(),
        pattern,
        law,
    }
}

/// `Σ cos·cos ωt + sin·sin ωt` from `(ω [rad/s], cos, sin)` triples.
pub fn harmonics(terms: &[(f64, f64, f64)]) -> TimeLaw {
    TimeLaw::Harmonics(
        terms
            .iter()
            .map(|&(omega_rad_s, cos, sin)| HarmonicTerm {
                omega_rad_s,
                cos,
                sin,
            })
            .collect(),
    )
}
