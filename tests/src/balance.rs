//! The rigid cap's equilibrium with its piles' head forces: the check that both the single-pile and the interaction tests make.

use nalgebra::{Matrix6, Vector6};
use num_complex::Complex64;
use plinth_solver::analysis::Analysis;
use plinth_solver::case::piles::PileCase;
use plinth_solver::tolerance::{assert_close, Tol};

/// The pile case `p`, analysed as `a`, is in equilibrium with its head forces: `F̄ = Σ Tᵢᵀ F̄_head,i`
/// for the static part and `F(ω) = −ω² M X + Σ Tᵢᵀ F_head,i` for its first `harmonics`
/// harmonics, against the load spectrum (an independent path through the solver). Tolerances:
/// 1e-9 of the largest static load, 1e-8 of each harmonic's largest (the round-off of the head
/// forces' transfers and of the solve, a few hundred operations on values of that size).
pub fn assert_cap_balance(what: &str, p: &PileCase, a: &Analysis, harmonics: usize) {
    let assembled = p.assemble().unwrap();
    let forces = p.pile_head_forces(&a.steady_state).unwrap();
    let group = p.pile_group().unwrap();
    let m = Matrix6::from_fn(|i, j| Complex64::from(assembled.system.mass[(i, j)]));
    let spectrum = plinth_solver::fourier::load_spectrum(&assembled.loads, 6, None, 1e-9).unwrap();
    let mut total = Vector6::zeros();
    for ((_, f), h) in forces.iter().zip(group.heads()) {
        total +=
            h.transform.transpose() * Vector6::from_iterator(f.static_response.iter().copied());
    }
    let f0 = Vector6::from_iterator(spectrum.mean.iter().copied());
    for i in 0..6 {
        let tol = Tol::abs(1e-9 * f0.amax());
        assert_close(&format!("{what}: static balance"), total[i], f0[i], tol);
    }
    for (k, h) in a.steady_state.harmonics.iter().enumerate().take(harmonics) {
        let w = h.omega_rad_s;
        let x = Vector6::from_iterator(h.response.iter().copied());
        let mut sum = -(m * Complex64::from(w * w)) * x;
        for ((_, f), head) in forces.iter().zip(group.heads()) {
            let t = head.transform.map(Complex64::from);
            sum += t.transpose() * Vector6::from_iterator(f.harmonics[k].response.iter().copied());
        }
        let load = spectrum
            .harmonics
            .iter()
            .find(|l| (l.omega_rad_s / w - 1.0).abs() < 1e-12)
            .expect("the harmonic is in the load spectrum");
        let scale = load.force.iter().map(|z| z.norm()).fold(0.0, f64::max);
        for i in 0..6 {
            let tol = Tol::abs(1e-8 * scale);
            assert_close(
                &format!("{what}: Re balance"),
                sum[i].re,
                load.force[i].re,
                tol,
            );
            assert_close(
                &format!("{what}: Im balance"),
                sum[i].im,
                load.force[i].im,
                tol,
            );
        }
    }
}
