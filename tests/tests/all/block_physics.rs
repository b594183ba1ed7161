//! Block on soil (issue 4) against physical laws and closed forms: static settlement W/k_z,
//! uncoupled vertical frequency √(k_z/m), the classical sliding–rocking frequency equation,
//! symmetry and definiteness of K and C, invariance under a shift of the origin, decoupling of a
//! symmetric layout, the time integrator, and the scaling of the static response with G.

use plinth_solver::analysis::{analyze, AnalysisOptions};
use plinth_solver::case::Case;
use plinth_solver::integrate::{verify, IntegratorOptions};
use plinth_solver::stability::{undamped_modes, Modes};
use plinth_solver::steady_state::{steady_state_linear, SteadyStateOptions};
use plinth_solver::tolerance::{assert_close, Tol};
use plinth_tests::cases::{parse, preset, preset_json};
use proptest::prelude::*;
use serde_json::{json, Value};
use std::f64::consts::PI;

/// Standard gravity (m/s², CGPM 1901), for weights.
const G_N: f64 = 9.80665;

/// Round-off only: a 6×6 solve of well-conditioned matrices (condition number < 1e6).
const SOLVE: Tol = Tol {
    rel: 1e-9,
    abs: 1e-18,
};

/// An asymmetric layout: units off the block's axes, one with its own inertia tensor.
fn asymmetric(loads: Value) -> Value {
    json!({
        "kind": "block", "version": 1, "name": "asymmetric",
        "units": [
            {"name": "motor", "mass": 2500.0, "position": [0.4, -0.7, 0.6]},
            {"name": "pump", "mass": 1800.0, "position": [-0.5, 1.1, 0.4],
             "inertia": [[300.0, 20.0, -10.0], [20.0, 250.0, 15.0], [-10.0, 15.0, 320.0]]}
        ],
        "block": {"size_x": 2.4, "size_y": 3.6, "depth": 1.2, "centre": [0.1, 0.2, -0.6]},
        "soil": {"shear_modulus": 3.0e7, "poisson_ratio": 0.35, "density": 1800.0},
        "loads": loads
    })
}

#[test]
fn static_settlement_under_the_weight_is_w_over_kz() {
    // Each part's weight at its own C.G.: the soil's only vertical force is k_z r_A, so
    // r_A = −W/k_z whatever the eccentricity (vertical equilibrium). k_z = 4 G r0/(1−ν) with
    // r0 = √(ab/π) (seed Table A1.1, docs/theory.md §1.1), typed here again.
    let block_mass = 2400.0 * 2.4 * 3.6 * 1.2;
    let loads = json!([
        {"point": "motor", "direction": "fz", "law": {"constant": -2500.0 * G_N}},
        {"point": "pump", "direction": "fz", "law": {"constant": -1800.0 * G_N}},
        {"point": [0.1, 0.2, -0.6], "direction": "fz", "law": {"constant": -block_mass * G_N}}
    ]);
    let c = parse(&asymmetric(loads));
    let a = analyze(&c, &AnalysisOptions::sweep()).unwrap();
    let base = a.points.iter().find(|p| p.name == "base centre A").unwrap();
    let r_a = base.steady_state.static_response[2];
    let w = (2500.0 + 1800.0 + block_mass) * G_N;
    let r0 = (2.4_f64 * 3.6 / PI).sqrt();
    let kz = 4.0 * 3.0e7 * r0 / (1.0 - 0.35);
    assert_close("r at A", r_a, -w / kz, SOLVE);
}

/// A layout symmetric about both vertical planes through the base centre.
fn symmetric(g_pa: f64) -> Value {
    json!({
        "kind": "block", "version": 1, "name": "symmetric",
        "units": [{"name": "machine", "mass": 5000.0, "position": [0.0, 0.0, 0.8]}],
        "block": {"size_x": 3.0, "size_y": 4.0, "depth": 1.5, "centre": [0.0, 0.0, -0.75]},
        "soil": {"shear_modulus": g_pa, "poisson_ratio": 0.3, "density": 1700.0},
        "loads": [{"direction": "fx", "law": {"harmonics": [{"freq_hz": 25.0, "amplitude": 1.0e4}]}}]
    })
}

#[test]
fn uncoupled_vertical_and_torsional_frequencies() {
    // A directly under the C.G.: vertical and torsion decouple, ω_z = √(k_z/m) and
    // ω_θ = √(s_z/I_z) (Richart et al. 1970 ch. 10; seed Table A1.1 springs typed again).
    let g = 4.0e7;
    let c = parse(&symmetric(g));
    let asm = c.assemble().unwrap();
    let Modes::Found { modes, .. } = undamped_modes(&asm.system) else {
        panic!("modes")
    };
    let m = 5000.0 + 2400.0 * 3.0 * 4.0 * 1.5;
    let r0 = (3.0_f64 * 4.0 / PI).sqrt();
    let kz = 4.0 * g * r0 / 0.7;
    let vertical = modes.iter().find(|md| md.dominant_dof == "r").unwrap();
    assert_close("ω_z", vertical.omega_rad_s, (kz / m).sqrt(), SOLVE);
    // I_z about the C.G.: block prism m(a²+b²)/12 (the machine sits on the axis)
    let iz = 2400.0 * 18.0 * (9.0 + 16.0) / 12.0;
    let rt = (3.0_f64 * 4.0 * (9.0 + 16.0) / (6.0 * PI)).powf(0.25);
    let sz = 16.0 * g * rt.powi(3) / 3.0;
    let torsion = modes
        .iter()
        .find(|md| md.dominant_dof == "theta_z")
        .unwrap();
    assert_close("ω_θz", torsion.omega_rad_s, (sz / iz).sqrt(), SOLVE);
}

#[test]
fn sliding_rocking_frequencies_solve_the_classical_equation() {
    // docs/theory.md §1.8 (Richart et al. 1970 §10; Prakash & Puri 1988): the coupled x–θy modes
    // satisfy ω⁴ − ω²(ω_x² + ω_ψ²)/γ + ω_x² ω_ψ²/γ = 0 with ω_x² = k_x/m, ω_ψ² = k_ψ/I_0,
    // I_0 = I_cg + m z_c², γ = I_cg/I_0.
    let c = parse(&symmetric(4.0e7));
    let Case::Block(b) = &c else { panic!() };
    let asm = b.block_assembly().unwrap();
    let m = asm.mass_properties.total_mass_kg;
    let i_cg = asm.mass_properties.inertia_kg_m2[(1, 1)];
    let zc = -asm.base_from_cg_m.z;
    let kx = asm.soil_constants[0].stiffness;
    let kpsi = asm.soil_constants[4].stiffness;
    let i0 = i_cg + m * zc * zc;
    let (wx2, wp2, gamma) = (kx / m, kpsi / i0, i_cg / i0);
    let sum = (wx2 + wp2) / gamma;
    let prod = wx2 * wp2 / gamma;
    let disc = (sum * sum - 4.0 * prod).sqrt();
    let roots = [((sum - disc) / 2.0).sqrt(), ((sum + disc) / 2.0).sqrt()];
    let Modes::Found { modes, .. } = undamped_modes(&asm.system) else {
        panic!("modes")
    };
    for w in roots {
        let nearest = modes
            .iter()
            .map(|md| md.omega_rad_s)
            .min_by(|a, b| (a - w).abs().total_cmp(&(b - w).abs()))
            .unwrap();
        assert_close("coupled ω", nearest, w, SOLVE);
    }
}

#[test]
fn symmetric_layout_leaves_q_r_theta_x_unloaded() {
    // The seed's presets: everything at x = 0 and loads F_ex, M_ey, M_ez only, so the set
    // (p, θy, θz) decouples from (q, r, θx) in M, C and K, and the latter carry no response.
    for name in ["paper-block-1.5m", "paper-block-0.3m"] {
        let c = preset(name);
        let asm = c.assemble().unwrap();
        let (a_set, b_set) = ([0usize, 4, 5], [1usize, 2, 3]);
        for i in a_set {
            for j in b_set {
                for (what, m) in [
                    ("M", &asm.system.mass),
                    ("C", &asm.system.damping),
                    ("K", &asm.system.stiffness),
                ] {
                    assert_eq!(m[(i, j)], 0.0, "{name} {what}[{i}][{j}]");
                    assert_eq!(m[(j, i)], 0.0, "{name} {what}[{j}][{i}]");
                }
            }
        }
        let a = analyze(&c, &AnalysisOptions::sweep()).unwrap();
        for amp in a.amplitudes.unwrap() {
            if ["q", "r", "theta_x"].contains(&amp.dof.as_str()) {
                assert_eq!(amp.max_abs, 0.0, "{name} {}", amp.dof);
            } else {
                assert!(amp.max_abs > 1e-7, "{name} {} is loaded", amp.dof);
            }
        }
    }
}

#[test]
fn static_response_scales_as_one_over_g() {
    // K ∝ G (every spring of Table A1.1 is linear in G) and M does not depend on G, so the
    // static part K⁻¹F₀ ∝ 1/G exactly: mean · G is the same over the seed's sweep 0.1e7–1e7 kgf/m².
    let mut json = preset_json("paper-block-1.5m");
    let mut reference: Option<Vec<f64>> = None;
    for g_kgf in [0.1e7, 0.2e7, 0.4e7, 0.6e7, 0.8e7, 1.0e7] {
        json["soil"]["shear_modulus"] = Value::from(g_kgf * G_N);
        let a = analyze(&parse(&json), &AnalysisOptions::sweep()).unwrap();
        let scaled: Vec<f64> = a
            .amplitudes
            .unwrap()
            .iter()
            .map(|s| s.mean * g_kgf)
            .collect();
        match &reference {
            None => reference = Some(scaled),
            Some(r) => {
                for (x, y) in scaled.iter().zip(r) {
                    assert_close("mean · G", *x, *y, SOLVE);
                }
            }
        }
    }
}

#[test]
fn preset_steady_state_agrees_with_the_time_integrator() {
    // Issue 3's DOPRI5 integrator (from rest or shooting) against the Fourier steady state of both
    // presets with products of inertia kept (the fully coupled (p, θy, θz) set). Both solve the
    // same ODE with the tables' trigonometric interpolants as the loads. With the integrator's
    // local rel_tol 1e-9 the measured difference is ~4e-10 of the amplitude; 1e-7 leaves margin
    // for the accumulation of local errors over the settling time.
    for name in ["paper-block-1.5m", "paper-block-0.3m"] {
        let mut json = preset_json(name);
        json["neglect_products_of_inertia"] = Value::from(false);
        let asm = parse(&json).assemble().unwrap();
        let steady =
            steady_state_linear(&asm.system, &asm.loads, &SteadyStateOptions::standard()).unwrap();
        let mut opts = IntegratorOptions::standard();
        opts.rel_tol = 1e-9;
        let v = verify(&asm.system, &asm.loads, &steady, &opts).unwrap();
        eprintln!(
            "{name} integrator: {:?}, {} steps, max relative difference {:.3e}",
            v.method, v.steps, v.max_rel_difference
        );
        assert!(v.max_rel_difference < 1e-7, "{name}: {v:?}");
    }
}

/// A random rigid block with 1–3 units on random soil, and a harmonic and a constant load.
fn random_case() -> impl Strategy<Value = (Value, [f64; 3])> {
    let unit = (
        100.0..5000.0_f64,
        -1.0..1.0_f64,
        -1.5..1.5_f64,
        0.0..1.0_f64,
        0.0..200.0_f64,
    );
    (
        prop::collection::vec(unit, 1..4),
        (1.0..4.0_f64, 1.0..6.0_f64, 0.3..2.0_f64),
        (1.0e6..1.0e8_f64, 0.0..0.45_f64, 1400.0..2200.0_f64),
        any::<bool>(),
        (-50.0..50.0_f64, -50.0..50.0_f64, -20.0..20.0_f64),
    )
        .prop_map(|(units, (sx, sy, d), (g, nu, rho), neglect, shift)| {
            let units: Vec<Value> = units
                .iter()
                .enumerate()
                .map(|(i, (m, x, y, z, j))| {
                    json!({
                        "name": format!("u{i}"), "mass": m, "position": [x, y, z],
                        "inertia": [[*j, 0.1 * j, 0.0], [0.1 * j, *j, 0.0], [0.0, 0.0, 1.5 * j]]
                    })
                })
                .collect();
            let v = json!({
                "kind": "block", "version": 1, "name": "random",
                "units": units,
                "block": {"size_x": sx, "size_y": sy, "depth": d, "centre": [0.1, -0.2, -d / 2.0]},
                "soil": {"shear_modulus": g, "poisson_ratio": nu, "density": rho},
                "neglect_products_of_inertia": neglect,
                "loads": [
                    {"name": "F", "point": "u0", "direction": "fy",
                     "law": {"harmonics": [{"freq_hz": 17.0, "cos": 3.0e3, "sin": -1.0e3}]}},
                    {"name": "M", "point": [0.3, 0.2, 0.5], "direction": "mx",
                     "law": {"harmonics": [{"freq_hz": 8.0, "amplitude": 2.0e3, "phase_rad": 0.4}]}},
                    {"name": "W", "point": [0.5, -0.3, 0.2], "direction": "fz", "law": {"constant": -1.0e4}}
                ],
                "points": [{"name": "bearing", "position": [0.7, 0.9, 0.8]}]
            });
            (v, [shift.0, shift.1, shift.2])
        })
}

/// Translate every position in a block case by `d` (m).
fn shifted(v: &Value, d: [f64; 3]) -> Value {
    let mut v = v.clone();
    let add = |p: &mut Value| {
        for (k, dk) in d.iter().enumerate() {
            p[k] = Value::from(p[k].as_f64().unwrap() + dk);
        }
    };
    for u in v["units"].as_array_mut().unwrap() {
        add(&mut u["position"]);
    }
    add(&mut v["block"]["centre"]);
    for l in v["loads"].as_array_mut().unwrap() {
        if l["point"].is_array() {
            add(&mut l["point"]);
        }
    }
    for p in v["points"].as_array_mut().unwrap() {
        add(&mut p["position"]);
    }
    v
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn k_and_c_symmetric_k_and_m_positive_definite((v, _shift) in random_case()) {
        // Tᵀ K_A T with diagonal positive K_A, C_A: symmetric, K and C positive definite
        // (T is invertible); M is positive definite for positive masses.
        let asm = parse(&v).assemble().unwrap();
        for (what, m) in [("K", &asm.system.stiffness), ("C", &asm.system.damping), ("M", &asm.system.mass)] {
            let scale = m.amax();
            for i in 0..6 {
                for j in 0..6 {
                    prop_assert!((m[(i, j)] - m[(j, i)]).abs() <= 1e-12 * scale, "{what} not symmetric");
                }
            }
            prop_assert!(m.clone().cholesky().is_some(), "{what} not positive definite");
        }
    }

    #[test]
    fn response_does_not_depend_on_the_origin((v, shift) in random_case()) {
        // Moving every position by the same vector moves the C.G. with it; the motion of the
        // C.G. and of every named point is unchanged. Tolerance: a shift of up to 55 m against
        // block sizes of ~1 m loses ~2 digits of the 16 in the C.G. and lever arms.
        let tol = Tol { rel: 1e-9, abs: 1e-16 };
        let a = analyze(&parse(&v), &AnalysisOptions::sweep()).unwrap();
        let b = analyze(&parse(&shifted(&v, shift)), &AnalysisOptions::sweep()).unwrap();
        let (aa, ba) = (a.amplitudes.unwrap(), b.amplitudes.unwrap());
        for (x, y) in aa.iter().zip(&ba) {
            assert_close(&format!("{} max_abs", x.dof), y.max_abs, x.max_abs, tol);
            assert_close(&format!("{} mean", x.dof), y.mean, x.mean, tol);
        }
        prop_assert_eq!(a.points.len(), b.points.len());
        for (p, q) in a.points.iter().zip(&b.points) {
            prop_assert_eq!(&p.name, &q.name);
            for (x, y) in p.amplitudes.as_ref().unwrap().iter().zip(q.amplitudes.as_ref().unwrap()) {
                assert_close(&format!("{} {} max_abs", p.name, x.dof), y.max_abs, x.max_abs, tol);
            }
        }
    }
}
