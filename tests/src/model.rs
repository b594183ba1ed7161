//! Hand-built linear systems, loads and piles for the solver-level tests: matrices typed row by row, a
//! load on one DOF, harmonic terms from (ω, cos, sin) triples, the seed's pile at any head, and
//! the comparison of two 6×6 complex matrices.

use nalgebra::{DMatrix, DVector, Matrix6, Vector3};
use num_complex::Complex64;
use plinth_solver::batter::Batter;
use plinth_solver::load::{HarmonicTerm, LoadComponent, TimeLaw};
use plinth_solver::novak::AxialTip;
use plinth_solver::piles::{Pile, PileTip};
use plinth_solver::soil::Soil;
use plinth_solver::system::LinearSystem;
use plinth_solver::tolerance::{assert_close, Tol};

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
        machine: None,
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

/// The seed's pile (Appendix 2: r0 = 0.2 m, L = 6 m, E_p = 1.373e10 Pa, ν_p = 0.25, 2400 kg/m³,
/// hinged, floating) of radius `radius_m`, its head at (`x`, `y`, −1 m), raked by `batter`.
pub fn seed_pile(x: f64, y: f64, radius_m: f64, batter: Batter) -> Pile {
    Pile {
        name: format!("({x}, {y})"),
        head_m: Vector3::new(x, y, -1.0),
        radius_m,
        length_m: 6.0,
        youngs_modulus_pa: 1.373e10,
        poisson_ratio: 0.25,
        density_kg_m3: 2400.0,
        tip: PileTip::Hinged,
        axial_tip: AxialTip::Floating,
        batter,
    }
}

/// Every entry of `got` equals `want`'s, real and imaginary parts, within `rel` times the
/// largest magnitude in `want` (the scale of the round-off of sums of such entries).
pub fn assert_matrix6(what: &str, got: &Matrix6<Complex64>, want: &Matrix6<Complex64>, rel: f64) {
    let scale = want.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let tol = Tol::abs(rel * scale);
    for r in 0..6 {
        for c in 0..6 {
            let (g, w) = (got[(r, c)], want[(r, c)]);
            assert_close(&format!("{what} Re[{r},{c}]"), g.re, w.re, tol);
            assert_close(&format!("{what} Im[{r},{c}]"), g.im, w.im, tol);
        }
    }
}

/// The seed's soil (G = 500 kgf/cm² = 4.9e7 Pa, 1700 kg/m³) with Poisson's ratio `nu`.
pub fn seed_soil(nu: f64) -> Soil {
    Soil {
        shear_modulus_pa: 4.9e7,
        poisson_ratio: nu,
        density_kg_m3: 1700.0,
    }
}

/// The steady state of `assembled` (its load tables cut to their first 6 harmonics) against the
/// built-in DOPRI5 integration of the same M, C, K at relative tolerance 1e-10: their largest
/// relative difference, below 1e-8 (measured 8.5e-12 on the seed's piles; the margin is for
/// other platforms' rounding).
pub fn assert_matches_the_integrator(assembled: &plinth_solver::system::Assembled) {
    use plinth_solver::analysis::{analyze_assembled, AnalysisOptions};
    use plinth_solver::integrate::{verify, IntegratorOptions};
    let mut options = AnalysisOptions::sweep();
    options.steady_state.max_table_harmonics = Some(6);
    let a = analyze_assembled(assembled, &options).unwrap();
    let mut io = IntegratorOptions::standard();
    io.max_table_harmonics = Some(6);
    io.rel_tol = 1e-10;
    let v = verify(&assembled.system, &assembled.loads, &a.steady_state, &io).unwrap();
    assert!(v.max_rel_difference < 1e-8, "integrator vs Fourier: {v:?}");
}
