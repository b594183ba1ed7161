//! Pais & Kausel (1988) and Veletsos & Verbic (1973) soil under a block, and material damping: printed checks, the source's table, hand values, limits, orientation, the steady state against a direct solve and the time integrator, the sweep over `soil.model`.

use nalgebra::{DMatrix, DVector, Matrix6, Vector6};
use num_complex::Complex64;
use plinth_solver::analysis::{analyze_assembled, AnalysisOptions};
use plinth_solver::assemble::{assemble_case, AssembledCase, Foundation};
use plinth_solver::block::SoilModel;
use plinth_solver::case::case_from_value;
use plinth_solver::integrate::{verify, IntegratorOptions};
use plinth_solver::rigid::point_transform;
use plinth_solver::soil::{equivalent_radius_m, soil_constants, Soil, SoilMode};
use plinth_solver::stability::stability;
use plinth_solver::sweep::{sweep_values, SweepValue};
use plinth_solver::tolerance::{assert_close, Tol};
use plinth_solver::{pais_kausel, veletsos_verbic};
use plinth_tests::cases::{block_on_model, preset_json, three_harmonics};
use plinth_tests::data;
use plinth_tests::model::seed_soil;
use serde_json::{json, Value};
use std::f64::consts::PI;

/// Round-off of a few floating-point operations.
const EXACT: Tol = Tol::rel(1e-12);
const MODES: [&str; 6] = ["x", "y", "z", "xx", "yy", "zz"];

fn assemble(doc: &Value) -> AssembledCase {
    assemble_case(&case_from_value(doc).unwrap()).unwrap()
}

/// The seed's 1.5 m block on `model`'s soil with material damping `d`, with these loads.
fn model_case(model: &str, impedance: &str, d: f64, loads: Option<Value>) -> Value {
    let mut v = block_on_model(model, impedance, loads);
    v["soil"]["damping_ratio"] = json!(d);
    v
}

#[test]
fn pais_kausel_square_footing_matches_the_printed_check() {
    // The square-footing check of docs/theory.md §1.7 (the SASSI-type benchmark note), ν = 1/3,
    // in units of G·B and G·B³, B the half-side, printed to 5 digits: tolerance 1e-4 relative.
    let s = seed_soil(1.0 / 3.0);
    let (g, b) = (s.shear_modulus_pa, 1.5);
    let k = pais_kausel::static_stiffness(&s, b, b);
    let printed = Tol::rel(1e-4);
    assert_close("K_z", k[2] / (g * b), 7.05, printed);
    assert_close("K_y", k[1] / (g * b), 5.52, printed);
    assert_close("K_x = K_y (L = B)", k[0], k[1], EXACT);
    assert_close("K_zz", k[5] / (g * b.powi(3)), 8.31, printed);
    assert_close("K_yy", k[4] / (g * b.powi(3)), 6.00, printed);
    assert_close("K_xx = K_yy (L = B)", k[3], k[4], EXACT);
}

#[test]
fn pais_kausel_coefficients_match_the_hand_values() {
    // tests/reference/pais_kausel_1988.py: the table's damping ratios β typed afresh and turned
    // into c = 2αβ/a0 there; the same arithmetic in another order: 1e-12 relative.
    let table = data::csv("soil/pais_kausel_1988_hand_values.csv");
    assert_eq!(table.len(), 72);
    for row in table.rows() {
        let (lb, nu, a0) = (row.f64("l_over_b"), row.f64("nu"), row.f64("a0"));
        let i = MODES.iter().position(|m| *m == row.str("mode")).unwrap();
        let what = format!("L/B {lb}, ν {nu}, a0 {a0}, {}", MODES[i]);
        let n = pais_kausel::normalised_static_stiffness(lb, nu);
        let co = pais_kausel::coefficients(lb, nu, a0);
        assert_close(&format!("{what}: static"), n[i], row.f64("static"), EXACT);
        assert_close(&format!("{what}: α"), co.k[i], row.f64("alpha"), EXACT);
        assert_close(&format!("{what}: c"), co.c[i], row.f64("c"), EXACT);
    }
}

#[test]
fn pais_kausel_at_high_frequency_radiates_plane_waves() {
    // Far above the base's own frequencies a rigid base radiates plane waves: C → ρ V A for
    // sliding, ρ V_La A for the vertical and ρ V_La I for rocking (Gazetas 1991's normalisation,
    // docs/theory.md §1.6), with Pais & Kausel's V_La = ψ V_s. Exact algebra of the formulas
    // (their c at a0 → ∞): 1e-9 relative at a0 = 1e4.
    let s = seed_soil(0.3);
    let (lx, ly) = (3.0, 8.0);
    let (l, b) = (ly / 2.0, lx / 2.0);
    let vs = (s.shear_modulus_pa / s.density_kg_m3).sqrt();
    let w = 1e4 * vs / b;
    let z = pais_kausel::impedance(&s, lx, ly, 0.0, w);
    let psi = (2.0 * 0.7 / 0.4f64).sqrt();
    let rho = s.density_kg_m3;
    let area = 4.0 * l * b;
    // the case's x is the short side (his y), rocking about the case's y is his rocking about
    // the short axis (I = B·L³·4/3)
    let tol = Tol::rel(1e-6);
    assert_close("C_x", z.dashpot[0], rho * vs * area, EXACT);
    assert_close("C_y", z.dashpot[1], rho * vs * area, EXACT);
    assert_close("C_z", z.dashpot[2], rho * psi * vs * area, EXACT);
    let i_long = 4.0 / 3.0 * l * b.powi(3);
    let i_short = 4.0 / 3.0 * b * l.powi(3);
    assert_close(
        "C about the case y, the long axis",
        z.dashpot[4],
        rho * psi * vs * i_long,
        tol,
    );
    assert_close(
        "C about the case x, the short axis",
        z.dashpot[3],
        rho * psi * vs * i_short,
        tol,
    );
}

#[test]
fn veletsos_verbic_coefficients_are_the_sources_table() {
    // The table in tests/data at each of its ν columns: the interpolation ends on the columns.
    let names = [
        "alpha1", "beta1", "beta2", "beta3", "gamma1", "gamma2", "gamma3", "gamma4",
    ];
    let table = data::csv("soil/veletsos_verbic_1973.csv");
    for row in table.rows() {
        let i = names
            .iter()
            .position(|n| *n == row.str("coefficient"))
            .unwrap();
        let nu = row.f64("nu");
        let ours = veletsos_verbic::table(nu)[i];
        assert_close(
            &format!("{} at ν {nu}", names[i]),
            ours,
            row.f64("value"),
            EXACT,
        );
    }
    // between columns, linear in ν
    let mid = veletsos_verbic::table(0.4);
    let s = (0.4 - 1.0 / 3.0) / (0.45 - 1.0 / 3.0);
    assert_close("α1 at 0.4", mid[0], 0.65 + s * (0.60 - 0.65), EXACT);
    let v = (0.4 - 1.0 / 3.0) / (0.5 - 1.0 / 3.0);
    assert_close("γ4 at 0.4", mid[7], 0.75 + v * (0.85 - 0.75), EXACT);
}

#[test]
fn veletsos_verbic_at_high_frequency_approach_plane_waves() {
    // A rigid disk at a0 → ∞ radiates plane waves (the physical limit, independent of the fits):
    // sliding C → ρ V_s πR², so c → π(2−ν)/8; vertical C → ρ V_p πR², c → (V_p/V_s) π(1−ν)/4;
    // rocking C → ρ V_p πR⁴/4, c → (V_p/V_s) 3π(1−ν)/32. The closed forms' asymptotes
    // (α1, γ4 + γ1γ2, β1β2) are fits: they agree within 2 % where V_p is finite and P waves
    // carry the radiation (ν ≤ 1/3; at ν → 1/2 V_p → ∞ and the source's rocking and vertical
    // fits stay finite, so only sliding is checked there).
    let fit = Tol::rel(0.02);
    for nu in [0.0, 1.0 / 3.0, 0.45, 0.499] {
        let (_, c) = veletsos_verbic::coefficients(SoilMode::HorizontalX, nu, 1e3);
        assert_close(
            &format!("sliding c at ν {nu}"),
            c,
            PI * (2.0 - nu) / 8.0,
            fit,
        );
    }
    for nu in [0.0f64, 1.0 / 3.0] {
        let vp = (2.0 * (1.0 - nu) / (1.0 - 2.0 * nu)).sqrt();
        let (_, cz) = veletsos_verbic::coefficients(SoilMode::Vertical, nu, 1e3);
        assert_close(
            &format!("vertical c at ν {nu}"),
            cz,
            vp * PI * (1.0 - nu) / 4.0,
            fit,
        );
        let (_, cr) = veletsos_verbic::coefficients(SoilMode::RockingX, nu, 1e3);
        let rocking = vp * 3.0 * PI * (1.0 - nu) / 32.0;
        assert_close(&format!("rocking c at ν {nu}"), cr, rocking, fit);
    }
}

#[test]
fn at_zero_frequency_each_model_gives_its_static_stiffness() {
    // a0 → 0: k = 1 for every mode, K = K̄; Veletsos–Verbic's K̄ are the disk's closed forms
    // (Bycroft/Reissner: 4GR/(1−ν), 8GR/(2−ν), 8GR³/(3(1−ν)), 16GR³/3) on each mode's disk.
    let s = seed_soil(0.3);
    let (g, nu) = (s.shear_modulus_pa, s.poisson_ratio);
    let (sx, sy) = (2.0, 5.985);
    let seed = soil_constants(&s, sx, sy, 5e4, [2e5, 4e4, 2.2e5]);
    for model in [SoilModel::PaisKausel1988, SoilModel::VeletsosVerbic1973] {
        let z = model.impedance(&s, [sx, sy], 0.0, &seed);
        for i in 0..6 {
            assert_close("k(0)", z.dynamic_factor[i], 1.0, EXACT);
            assert_close("K(0) = K̄", z.stiffness[i], z.static_stiffness[i], EXACT);
        }
        let small = model.impedance(&s, [sx, sy], 0.5, &seed);
        for i in 0..6 {
            let what = format!("{model:?} K(a0 → 0), mode {i}");
            assert_close(&what, small.stiffness[i], z.stiffness[i], Tol::rel(1e-4));
        }
    }
    let z = SoilModel::VeletsosVerbic1973.impedance(&s, [sx, sy], 0.0, &seed);
    let r = |m| equivalent_radius_m(m, sx, sy);
    let disk = [
        8.0 * g * r(SoilMode::HorizontalX) / (2.0 - nu),
        8.0 * g * r(SoilMode::HorizontalY) / (2.0 - nu),
        4.0 * g * r(SoilMode::Vertical) / (1.0 - nu),
        8.0 * g * r(SoilMode::RockingX).powi(3) / (3.0 * (1.0 - nu)),
        8.0 * g * r(SoilMode::RockingY).powi(3) / (3.0 * (1.0 - nu)),
        16.0 * g * r(SoilMode::Torsion).powi(3) / 3.0,
    ];
    for (i, k) in disk.iter().enumerate() {
        assert_close(&format!("disk K̄ {i}"), z.static_stiffness[i], *k, EXACT);
    }
}

#[test]
fn richart_lysmer_and_veletsos_verbic_agree_at_low_frequency_as_their_sources_explain() {
    // Same equivalent disks. Static: vertical, rocking and torsion are the same closed forms;
    // sliding differs by Hall's 32(1−ν)/(7−8ν) against Bycroft's 8/(2−ν) (both for a disk;
    // 2.6 % at ν = 1/3, docs/theory.md §1.2 and §1.5): that ratio exactly. Vertical dashpot: Lysmer's analog
    // 3.4 r0²√(ρG)/(1−ν) is a frequency-independent fit; it lies between Veletsos–Verbic's at
    // a0 = 0 (4γ4) and at a0 → ∞ (4(γ4 + γ1γ2)) where the table has vertical columns (ν ≤ 1/3;
    // at ν = 0.45, between its 1/3 and 1/2 columns, Lysmer's 3.4 is 0.6 % above the range).
    for nu in [0.0, 0.25, 1.0 / 3.0] {
        let s = seed_soil(nu);
        let seed = soil_constants(&s, 2.0, 5.985, 5e4, [2e5, 4e4, 2.2e5]);
        let vv = SoilModel::VeletsosVerbic1973.impedance(&s, [2.0, 5.985], 0.0, &seed);
        for i in [2, 3, 4, 5] {
            assert_close(
                &format!("ν {nu}, mode {i}"),
                vv.stiffness[i],
                seed[i].stiffness,
                EXACT,
            );
        }
        let hall_over_bycroft = 4.0 * (1.0 - nu) * (2.0 - nu) / (7.0 - 8.0 * nu);
        assert_close(
            "sliding",
            seed[0].stiffness / vv.stiffness[0],
            hall_over_bycroft,
            EXACT,
        );
        let t = veletsos_verbic::table(nu);
        let lysmer = seed[2].dashpot;
        let per_unit = vv.dashpot[2] / (4.0 * t[7]); // the dashpot over 4γ4 at a0 = 0
        assert!(
            4.0 * t[7] * per_unit <= lysmer * 1.0001
                && lysmer <= 4.0 * (t[7] + t[4] * t[5]) * per_unit,
            "ν {nu}: Lysmer's c_z {lysmer} outside Veletsos–Verbic's range"
        );
    }
    assert_close(
        "2.6 % at ν = 1/3",
        4.0 * (2.0 / 3.0) * (5.0 / 3.0) / (7.0 - 8.0 / 3.0),
        1.0256,
        Tol::rel(1e-4),
    );
}

#[test]
fn a_square_turned_by_90_degrees_is_the_same_and_a_rectangle_swaps() {
    let s = seed_soil(0.3);
    for model in [SoilModel::PaisKausel1988, SoilModel::VeletsosVerbic1973] {
        for omega in [0.0, 60.0, 400.0] {
            let seed_y = soil_constants(&s, 2.0, 5.985, 5e4, [2e5, 4e4, 2.2e5]);
            let seed_x = soil_constants(&s, 5.985, 2.0, 5e4, [4e4, 2e5, 2.2e5]);
            let along_y = model.impedance(&s, [2.0, 5.985], omega, &seed_y);
            let along_x = model.impedance(&s, [5.985, 2.0], omega, &seed_x);
            for (i, j) in [(0, 1), (1, 0), (2, 2), (3, 4), (4, 3), (5, 5)] {
                let what = format!("{model:?} at {omega}: {i}/{j}");
                assert_close(&what, along_x.stiffness[i], along_y.stiffness[j], EXACT);
                assert_close(&what, along_x.dashpot[i], along_y.dashpot[j], EXACT);
            }
            let seed_sq = soil_constants(&s, 3.0, 3.0, 5e4, [2e5, 2e5, 2.2e5]);
            let sq = model.impedance(&s, [3.0, 3.0], omega, &seed_sq);
            for (i, j) in [(0, 1), (3, 4)] {
                assert_close("square", sq.stiffness[i], sq.stiffness[j], EXACT);
                assert_close("square", sq.dashpot[i], sq.dashpot[j], EXACT);
            }
        }
    }
}

/// Solve `Z(ω) X = F` for each load harmonic directly: the model's impedance at the base centre
/// with the material damping as `K(1 + 2iD)`, moved to the C.G. by `Tᵀ K T`, minus `ω² M`.
fn direct_solve(doc: &Value, model: SoilModel, d: f64) -> Vec<(f64, DVector<Complex64>)> {
    let a = assemble(doc);
    let Foundation::Block(b) = &a.foundation else {
        panic!("a block")
    };
    let s = seed_soil(0.3);
    let s = Soil {
        shear_modulus_pa: doc["soil"]["shear_modulus"].as_f64().unwrap(),
        ..s
    };
    let inertias = b.soil_constants.map(|c| c.inertia);
    let seed = soil_constants(
        &s,
        2.0,
        5.985,
        inertias[0],
        [inertias[3], inertias[4], inertias[5]],
    );
    let t = point_transform(b.base_from_cg_m);
    let m = &a.assembled.system.mass;
    let mut out = Vec::new();
    for load in &a.assembled.loads {
        let plinth_solver::load::TimeLaw::Harmonics(terms) = &load.law else {
            panic!("harmonic loads")
        };
        for term in terms {
            let w = term.omega_rad_s;
            let z = model.impedance(&s, [2.0, 5.985], w, &seed);
            let kd = Matrix6::from_diagonal(&Vector6::from(z.stiffness));
            let imag = Vector6::from_fn(|i, _| w * z.dashpot[i] + 2.0 * d * z.stiffness[i].abs());
            let (k, c) = (
                t.transpose() * kd * t,
                t.transpose() * Matrix6::from_diagonal(&imag) * t,
            );
            let zm = DMatrix::from_fn(6, 6, |i, j| {
                Complex64::new(k[(i, j)] - w * w * m[(i, j)], c[(i, j)])
            });
            let f = load
                .pattern
                .map(|p| p * Complex64::new(term.cos, -term.sin));
            out.push((w, zm.lu().solve(&f).expect("regular")));
        }
    }
    out
}

#[test]
fn frequency_dependent_steady_state_equals_a_direct_solve_at_each_harmonic() {
    // Each harmonic of the steady state equals the direct solve of Z(ω) X = F, for both new
    // models and the seed's with material damping. 1e-9 relative to the largest component: two
    // LU solves of the same 6×6 system in different orders.
    for (model, d) in [
        (SoilModel::PaisKausel1988, 0.0),
        (SoilModel::PaisKausel1988, 0.05),
        (SoilModel::VeletsosVerbic1973, 0.0),
        (SoilModel::VeletsosVerbic1973, 0.05),
        (SoilModel::RichartLysmer, 0.05),
        (SoilModel::Gazetas1991, 0.05),
    ] {
        let doc = model_case(
            model.key(),
            "frequency_dependent",
            d,
            Some(three_harmonics()),
        );
        let a = assemble(&doc);
        assert!(a.assembled.frequency_dependent.is_some());
        let analysis = analyze_assembled(&a.assembled, &AnalysisOptions::sweep()).unwrap();
        for (w, x) in direct_solve(&doc, model, d) {
            let h = analysis
                .steady_state
                .harmonics
                .iter()
                .find(|h| (h.omega_rad_s - w).abs() < 1e-9 * w)
                .expect("the harmonic is solved");
            let scale = x.iter().map(|v| v.norm()).fold(0.0, f64::max);
            for i in 0..6 {
                let tol = Tol::abs(1e-9 * scale);
                let what = format!("{model:?} D {d}: x{i} at {w}");
                assert_close(&what, h.response[i].re, x[i].re, tol);
                assert_close(&what, h.response[i].im, x[i].im, tol);
            }
        }
    }
}

#[test]
fn constant_steady_state_matches_the_time_integrator() {
    // The seed's loads (6 harmonics) on each model's soil at the reference frequency, with and
    // without material damping: DOPRI5 on the same M, C, K (tolerances as in soil_gazetas).
    for model in [SoilModel::PaisKausel1988, SoilModel::VeletsosVerbic1973] {
        for d in [0.0, 0.05] {
            let a = assemble(&model_case(model.key(), "constant", d, None));
            assert!(a.assembled.frequency_dependent.is_none());
            let mut options = AnalysisOptions::sweep();
            options.steady_state.max_table_harmonics = Some(6);
            let analysis = analyze_assembled(&a.assembled, &options).unwrap();
            let mut io = IntegratorOptions::standard();
            io.max_table_harmonics = Some(6);
            io.rel_tol = 1e-10;
            let v = verify(
                &a.assembled.system,
                &a.assembled.loads,
                &analysis.steady_state,
                &io,
            )
            .unwrap();
            assert!(v.max_rel_difference < 1e-8, "{model:?} D {d}: {v:?}");
        }
    }
}

/// A block whose one unit sits on the base's vertical axis: the vertical DOF is uncoupled, an SDOF.
fn sdof_case(d: f64, reference_hz: Option<f64>) -> Value {
    let mut v = preset_json("paper-block-1.5m");
    v["units"] = json!([{"name": "engine", "mass": 3603, "position": [0.0, 0.425, 0.0]}]);
    v["loads"] =
        json!([{"direction": "fz", "law": {"harmonics": [{"freq_hz": 12, "amplitude": 1000}]}}]);
    v["soil"]["damping_ratio"] = json!(d);
    if let Some(f) = reference_hz {
        v["soil"]["reference_frequency_hz"] = json!(f);
    }
    v
}

#[test]
fn material_damping_adds_d_to_the_damping_ratio_at_the_reference_frequency() {
    // Closed form of an SDOF: a dashpot 2Dk/ω_ref adds 2Dk/(ω_ref · 2√(km)) = D ω_n/ω_ref to the
    // damping ratio ζ = c/(2√(km)) = −Re λ/|λ| of its eigenvalue λ. With ω_ref = ω_n: exactly D.
    // 1e-9: the eigenvalue solver's round-off on a 12×12 first-order matrix.
    let z_dof = 2;
    let undamped = assemble(&sdof_case(0.0, None));
    let sys = &undamped.assembled.system;
    for j in 0..6 {
        if j != z_dof {
            assert_eq!(sys.stiffness[(z_dof, j)], 0.0, "uncoupled vertical");
        }
    }
    let (k, m, c) = (sys.stiffness[(2, 2)], sys.mass[(2, 2)], sys.damping[(2, 2)]);
    let wn = (k / m).sqrt();
    let zeta0 = c / (2.0 * (k * m).sqrt());
    for (d, ratio) in [(0.05, 1.0), (0.02, 0.5), (0.1, 2.0)] {
        let a = assemble(&sdof_case(d, Some(wn / ratio / (2.0 * PI))));
        let lambda = stability(&a.assembled.system).unwrap().eigenvalues;
        let l = lambda
            .iter()
            .min_by(|a, b| (a.norm() - wn).abs().total_cmp(&(b.norm() - wn).abs()))
            .unwrap();
        let zeta = -l.re / l.norm();
        assert_close(
            &format!("ζ with D {d}"),
            zeta,
            zeta0 + d * ratio,
            Tol::abs(1e-9),
        );
    }
}

#[test]
fn no_material_damping_is_the_undamped_model() {
    // D = 0 given is the case without the field, bit for bit; D → 0 tends to it.
    for model in SoilModel::ALL {
        for mode in ["constant", "frequency_dependent"] {
            let mut without = model_case(model.key(), mode, 0.0, Some(three_harmonics()));
            let zero = assemble(&without);
            without["soil"]
                .as_object_mut()
                .unwrap()
                .remove("damping_ratio");
            let absent = assemble(&without);
            assert_eq!(
                zero.assembled.system, absent.assembled.system,
                "{model:?} {mode}"
            );
            let tiny = assemble(&model_case(
                model.key(),
                mode,
                1e-12,
                Some(three_harmonics()),
            ));
            let (a, b) = (
                &tiny.assembled.system.damping,
                &absent.assembled.system.damping,
            );
            assert!((a - b).norm() <= 1e-9 * b.norm(), "{model:?} {mode}");
        }
    }
}

#[test]
fn the_sweep_over_soil_model_equals_each_model_assembled() {
    // `plinth sweep --param soil.model --values …`: each point is the case with that model, bit
    // for bit; an unknown name is the case format's error listing the valid ones.
    let doc = model_case("richart_lysmer", "constant", 0.0, Some(three_harmonics()));
    let options = plinth_solver::sweep::SweepOptions {
        analysis: AnalysisOptions::sweep(),
        shortcuts: false,
    };
    let values: Vec<SweepValue> = SoilModel::ALL
        .iter()
        .map(|m| SweepValue::Text(m.key().into()))
        .chain([SweepValue::Text("kelvin".into())])
        .collect();
    let points = sweep_values(&doc, "soil.model", &values, &options).unwrap();
    for (p, model) in points.iter().zip(SoilModel::ALL) {
        let mut at = doc.clone();
        at["soil"]["model"] = json!(model.key());
        let own = analyze_assembled(&assemble(&at).assembled, &options.analysis).unwrap();
        let swept = p.outcome.as_ref().expect("solved");
        assert_eq!(swept.system, own.system, "{model:?}");
    }
    let Err(plinth_solver::sweep::PointFailure::Invalid(problems)) = &points[4].outcome else {
        panic!("kelvin is not a model")
    };
    assert!(
        problems[0].to_string().contains("veletsos_verbic_1973"),
        "{problems:?}"
    );
}

#[test]
fn the_comparison_is_the_case_under_each_model() {
    // Each row equals the case analysed with that model (the same path: bit for bit), natural
    // frequencies, C.G. amplitudes and every named point; not a block case: no comparison.
    let doc = model_case(
        "gazetas_1991",
        "frequency_dependent",
        0.02,
        Some(three_harmonics()),
    );
    let rows = plinth_solver::compare::soil_models(&doc).unwrap();
    assert_eq!(rows.len(), 4);
    for row in &rows {
        let mut at = doc.clone();
        at["soil"]["model"] = json!(row.model.key());
        let mut options = AnalysisOptions::sweep();
        options.eigen = true;
        let own = analyze_assembled(&assemble(&at).assembled, &options).unwrap();
        let s = row.outcome.as_ref().expect("solved");
        assert_eq!(s.modes, own.modes, "{:?}", row.model);
        assert_eq!(s.amplitudes, own.amplitudes, "{:?}", row.model);
        assert_eq!(s.points, own.points, "{:?}", row.model);
        assert_eq!(s.points[0].name, "combined C.G.");
        assert_eq!(
            s.points[0].amplitudes, own.amplitudes,
            "the C.G. point is the DOFs"
        );
    }
    // the models differ (the comparison has something to show)
    let max = |r: &plinth_solver::compare::ModelRow| {
        r.outcome.as_ref().unwrap().amplitudes.as_ref().unwrap()[2].max_abs
    };
    assert!((max(&rows[0]) - max(&rows[2])).abs() > 1e-3 * max(&rows[0]));
    assert!(plinth_solver::compare::soil_models(&preset_json("paper-3dof")).is_none());
}

#[test]
fn the_report_gives_each_models_soil_rows() {
    // `plinth report`'s soil rows: the model, static stiffness with its unit, the factors, a0 and
    // the source, equal to the model's impedance at the reference frequency; `dashpot` adds the
    // material damping 2D|k|/ω there.
    for model in [SoilModel::PaisKausel1988, SoilModel::VeletsosVerbic1973] {
        let doc = model_case(model.key(), "constant", 0.03, Some(three_harmonics()));
        let a = assemble(&doc);
        let steady = analyze_assembled(&a.assembled, &AnalysisOptions::sweep()).unwrap();
        let sections = plinth_solver::report::sections(&a, &steady.steady_state);
        let v = serde_json::to_value(sections).unwrap();
        let rows = v["soil_constants"].as_array().expect("soil rows").clone();
        let Foundation::Block(b) = &a.foundation else {
            panic!("a block")
        };
        let (f, _, z) = b.impedance.unwrap();
        assert_close("reference 5 Hz", f, 5.0, EXACT);
        for (i, row) in rows.iter().enumerate() {
            assert_eq!(row["model"], json!(model.key()));
            assert_close(
                "K̄",
                row["static_stiffness"].as_f64().unwrap(),
                z.static_stiffness[i],
                EXACT,
            );
            assert_eq!(row["static_stiffness_unit"], row["stiffness_unit"]);
            assert_close(
                "k",
                row["dynamic_factor"].as_f64().unwrap(),
                z.dynamic_factor[i],
                EXACT,
            );
            assert_close(
                "c",
                row["dashpot_factor"].as_f64().unwrap(),
                z.dashpot_factor[i],
                EXACT,
            );
            assert_close("a0", row["a0"].as_f64().unwrap(), z.a0[i], EXACT);
            let c = z.dashpot[i] + 2.0 * 0.03 * z.stiffness[i].abs() / (2.0 * PI * 5.0);
            assert_close("dashpot", row["dashpot"].as_f64().unwrap(), c, EXACT);
            assert!(row["source"]
                .as_str()
                .unwrap()
                .contains("docs/theory.md §1."));
        }
    }
}
