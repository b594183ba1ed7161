//! The block case format (issue 4): presets against the seed's tables, `plinth report` extras
//! against the independent reference, options, output points, and validation messages.

use plinth_solver::analysis::{analyze, AnalysisOptions};
use plinth_solver::block::SoilInertiaAxes;
use plinth_solver::case::{parse_case, Case};
use plinth_solver::tolerance::{assert_close, Tol};
use plinth_tests::cases::{block_case, preset_json};
use plinth_tests::data;
use plinth_tests::report::report_sections;
use serde_json::{json, Value};
use std::collections::HashMap;

/// Round-off only: both sides evaluate the same closed forms in double precision.
const SAME_FORMULA: Tol = Tol {
    rel: 1e-9,
    abs: 1e-9,
};

#[test]
fn presets_hold_the_seed_tables_as_printed() {
    // tests/data/block/seed_table_a3_*.csv were extracted from the seed's text (Tables A3.2 and
    // A3.3, closing rows included, issue 4's two readings applied); the presets must hold exactly
    // those values in kgf / kgf·m, at 5° steps, 1000 rpm, periods 90° and 720°.
    let a32 = data::csv("block/seed_table_a3_2.csv");
    let a33 = data::csv("block/seed_table_a3_3.csv");
    assert_eq!(a32.len(), 19);
    assert_eq!(a33.len(), 145);
    let (f_ex, m_ey) = (a32.f64_column("f_ex_kgf"), a32.f64_column("m_ey_kgf_m"));
    let m_ez = a33.f64_column("m_ez_kgf_m");
    for name in ["paper-block-1.5m", "paper-block-0.3m"] {
        let v = preset_json(name);
        let loads = v["loads"].as_array().unwrap();
        let expect = [
            ("F_ex", "fx", 90.0, &f_ex),
            ("M_ey", "my", 90.0, &m_ey),
            ("M_ez", "mz", 720.0, &m_ez),
        ];
        assert_eq!(loads.len(), 3);
        for (l, (lname, dir, period, values)) in loads.iter().zip(expect) {
            assert_eq!(l["name"], lname);
            assert_eq!(l["direction"], dir);
            assert_eq!(l["point"], "engine");
            let t = &l["law"]["table"];
            assert_eq!(t["period_deg"].as_f64(), Some(period));
            assert_eq!(t["step_deg"].as_f64(), Some(5.0));
            assert_eq!(t["speed_rpm"].as_f64(), Some(1000.0));
            assert_eq!(t["unit"], "kgf");
            let got: Vec<f64> = t["values"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect();
            assert_eq!(&got, values, "{name} {lname}");
        }
        // seed Appendix 3: G = 0.5e7 kgf/m² in Pa, ν = 0.3, ρ = 1700 kg/m³
        assert_close(
            "G",
            v["soil"]["shear_modulus"].as_f64().unwrap(),
            0.5e7 * 9.80665,
            Tol::rel(1e-15),
        );
        assert_eq!(v["neglect_products_of_inertia"], true);
    }
}

#[test]
fn report_extras_match_the_reference_constants() {
    // tests/data/block/reference_constants.csv from tests/reference/block_reference.py: explicit
    // sums for the mass properties and Table A1.1 typed again for the soil constants.
    let mut reference: HashMap<(String, String), f64> = HashMap::new();
    for row in data::csv("block/reference_constants.csv").rows() {
        reference.insert(
            (row.str("preset").into(), row.str("quantity").into()),
            row.f64("value"),
        );
    }
    for name in ["paper-block-1.5m", "paper-block-0.3m"] {
        let r = |q: &str| reference[&(name.to_string(), q.to_string())];
        let extras = report_sections(&Case::Block(block_case(&preset_json(name))), None);
        let mp = &extras["mass_properties"];
        assert_close(
            "total mass",
            mp["total_mass_kg"].as_f64().unwrap(),
            r("total_mass"),
            SAME_FORMULA,
        );
        for (i, axis) in ["x", "y", "z"].iter().enumerate() {
            let got = mp["cg_m"][i].as_f64().unwrap();
            assert_close(
                &format!("cg {axis}"),
                got,
                r(&format!("cg_{axis}")),
                SAME_FORMULA,
            );
        }
        let axes = ["x", "y", "z"];
        for a in 0..3 {
            for b in a..3 {
                let q = format!("J_{}{}", axes[a], axes[b]);
                let full = mp["inertia_tensor_kg_m2"][a][b].as_f64().unwrap();
                assert_close(&format!("{name} {q}"), full, r(&q), SAME_FORMULA);
                let sym = mp["inertia_tensor_kg_m2"][b][a].as_f64().unwrap();
                assert_close(&format!("{name} {q} symmetric"), sym, r(&q), SAME_FORMULA);
                // the preset neglects the products in its mass matrix
                let used = mp["mass_matrix_inertia_kg_m2"][a][b].as_f64().unwrap();
                let expect = if a == b { r(&q) } else { 0.0 };
                assert_close(&format!("{name} {q} used"), used, expect, SAME_FORMULA);
            }
        }
        assert_eq!(mp["products_of_inertia"], "neglected");
        let soil = extras["soil_constants"].as_array().unwrap();
        for (mode, key) in soil.iter().zip(["x", "y", "z", "rx", "ry", "rz"]) {
            for (field, q) in [
                ("equivalent_radius_m", "r0"),
                ("stiffness", "k"),
                ("mass_ratio", "B"),
                ("damping_ratio", "D"),
                ("dashpot", "c"),
            ] {
                let got = mode[field].as_f64().unwrap();
                assert_close(
                    &format!("{name} {key} {field}"),
                    got,
                    r(&format!("{key}_{q}")),
                    SAME_FORMULA,
                );
            }
        }
        assert_eq!(extras["soil_inertia_axes"], "combined_cg");
    }
}

#[test]
fn the_1_5m_block_product_of_inertia_and_its_effect_on_p_o() {
    // Issue 4: "I_yz ≈ −3.9e3 kg·m², and keeping it changes the steady-state p_o amplitude by
    // about 20 %". J_yz = −Σ m y z about the combined C.G., here typed from Appendix 3's table.
    let (m, y, z) = (
        [3603.0, 2445.0, 1500.0, 43092.0],
        [0.0, 2.545, 0.125, 0.425],
        [0.0, -0.300, -0.721, -1.846],
    );
    let mt: f64 = m.iter().sum();
    let yc = m.iter().zip(&y).map(|(a, b)| a * b).sum::<f64>() / mt;
    let zc = m.iter().zip(&z).map(|(a, b)| a * b).sum::<f64>() / mt;
    let jyz: f64 = -(0..4)
        .map(|i| m[i] * (y[i] - yc) * (z[i] - zc))
        .sum::<f64>();
    let base = preset_json("paper-block-1.5m");
    let asm = block_case(&base).block_assembly().unwrap();
    assert_close(
        "J_yz",
        asm.mass_properties.inertia_kg_m2[(1, 2)],
        jyz,
        SAME_FORMULA,
    );
    assert!((jyz + 3.9e3).abs() < 0.05e3, "issue's value: {jyz}");

    let p_o = |neglect: bool| {
        let mut v = base.clone();
        v["neglect_products_of_inertia"] = Value::from(neglect);
        let a = analyze(&Case::Block(block_case(&v)), &AnalysisOptions::sweep()).unwrap();
        a.amplitudes
            .unwrap()
            .into_iter()
            .find(|s| s.dof == "p")
            .unwrap()
    };
    let (neglected, kept) = (p_o(true), p_o(false));
    let ratio = kept.half_peak_to_peak / neglected.half_peak_to_peak;
    eprintln!(
        "p_o half peak-to-peak: neglected {:.4e} m, kept {:.4e} m (ratio {ratio:.4}); max |p_o|: {:.4e} m, {:.4e} m",
        neglected.half_peak_to_peak, kept.half_peak_to_peak, neglected.max_abs, kept.max_abs
    );
    // "about 20 %" read as 15–25 %; the independent reference gives 1.2053 (block_reference.rs).
    assert!((1.15..1.25).contains(&ratio), "ratio {ratio}");
    // the static part does not depend on the mass matrix
    assert_close("mean", kept.mean, neglected.mean, SAME_FORMULA);
}

#[test]
fn richart_base_axes_add_m_d_squared_to_the_soil_inertias() {
    // docs/theory.md §1.2: Richart's inertia is about the rocking axis through the base,
    // I_0 = I_cg + m d² (parallel-axis theorem). Springs do not change; B and D do.
    let mut v = preset_json("paper-block-1.5m");
    let cg_axes = block_case(&v).block_assembly().unwrap();
    v["soil"]["inertia_axes"] = Value::from("base");
    let base_axes = block_case(&v).block_assembly().unwrap();
    assert_eq!(base_axes.soil_inertia_axes, SoilInertiaAxes::Base);
    let m = cg_axes.mass_properties.total_mass_kg;
    let a = cg_axes.base_from_cg_m;
    let j = cg_axes.mass_properties.inertia_kg_m2;
    let expect = [
        j[(0, 0)] + m * (a.y * a.y + a.z * a.z),
        j[(1, 1)] + m * (a.x * a.x + a.z * a.z),
        j[(2, 2)] + m * (a.x * a.x + a.y * a.y),
    ];
    for (i, e) in expect.iter().enumerate() {
        let c = &base_axes.soil_constants[3 + i];
        assert_close("I_0", c.inertia, *e, SAME_FORMULA);
        assert_close(
            "k unchanged",
            c.stiffness,
            cg_axes.soil_constants[3 + i].stiffness,
            SAME_FORMULA,
        );
    }
    assert!(base_axes.soil_constants[3].mass_ratio > cg_axes.soil_constants[3].mass_ratio);
    // and the mass matrix itself stays about the C.G.
    assert_eq!(base_axes.system.mass, cg_axes.system.mass);
}

#[test]
fn output_points_follow_eq_1() {
    // Seed Eq. 1 typed out: p_A = p − y θz + z θy, q_A = q + x θz − z θx, r_A = r − x θy + y θx,
    // checked on the static part and on every harmonic of each named point.
    let mut v = preset_json("paper-block-0.3m");
    v["neglect_products_of_inertia"] = Value::from(false);
    v["points"] = json!([{"name": "bearing 1", "position": [0.3, 1.2, 0.1]}]);
    let case = Case::Block(block_case(&v));
    let a = analyze(&case, &AnalysisOptions::sweep()).unwrap();
    let names: Vec<&str> = a.points.iter().map(|p| p.name.as_str()).collect();
    for expected in [
        "combined C.G.",
        "engine",
        "alternator",
        "base plate",
        "block C.G.",
        "base centre A",
        "block top corner (+x,+y)",
        "block base corner (-x,-y)",
        "bearing 1",
    ] {
        assert!(names.contains(&expected), "{expected} in {names:?}");
    }
    assert_eq!(names.len(), 1 + 3 + 2 + 8 + 1);
    let cg = &a.steady_state;
    for p in &a.points {
        let [x, y, z] = p.position_m;
        // translations by Eq. 1, rotations unchanged
        let eq1 = |d: &dyn Fn(usize) -> f64| {
            [
                d(0) - y * d(5) + z * d(4),
                d(1) + x * d(5) - z * d(3),
                d(2) - x * d(4) + y * d(3),
                d(3),
                d(4),
                d(5),
            ]
        };
        // round-off of a 3-term sum of values of ~1e-5
        let tol = Tol {
            rel: 1e-12,
            abs: 1e-20,
        };
        let s = eq1(&|i| cg.static_response[i]);
        for (k, expected) in s.iter().enumerate() {
            let got = p.steady_state.static_response[k];
            assert_close(&p.name, got, *expected, tol);
        }
        for (h, hp) in cg.harmonics.iter().zip(&p.steady_state.harmonics) {
            let re = eq1(&|i| h.response[i].re);
            let im = eq1(&|i| h.response[i].im);
            for k in 0..6 {
                assert_close(&p.name, hp.response[k].re, re[k], tol);
                assert_close(&p.name, hp.response[k].im, im[k], tol);
            }
        }
        assert_eq!(cg.harmonics.len(), p.steady_state.harmonics.len());
    }
    // the engine is the origin of the case coordinates: its position relative to the C.G. is −cg
    let engine = a.points.iter().find(|p| p.name == "engine").unwrap();
    let extras = report_sections(&case, None);
    for i in 0..3 {
        let cg_i = extras["mass_properties"]["cg_m"][i].as_f64().unwrap();
        assert_close(
            "engine offset",
            engine.position_m[i],
            -cg_i,
            Tol::abs(1e-15),
        );
    }
}

#[test]
fn block_mass_from_density_or_default() {
    // Mass = density × volume; the default density is 2400 kg/m³ (the seed's blocks:
    // 2 × 5.985 × 1.5 × 2400 = 43092 kg).
    let mut v = preset_json("paper-block-1.5m");
    let given = block_case(&v).block_assembly().unwrap().mass_properties;
    v["block"].as_object_mut().unwrap().remove("mass");
    let default = block_case(&v).block_assembly().unwrap().mass_properties;
    assert_close(
        "default density",
        default.total_mass_kg,
        given.total_mass_kg,
        SAME_FORMULA,
    );
    v["block"]["density"] = Value::from(2500.0);
    let denser = block_case(&v).block_assembly().unwrap().mass_properties;
    assert_close(
        "density 2500",
        denser.total_mass_kg,
        3603.0 + 2445.0 + 1500.0 + 2.0 * 5.985 * 1.5 * 2500.0,
        SAME_FORMULA,
    );
}

#[test]
fn validation_names_every_bad_field_at_once() {
    let v = json!({
        "kind": "block", "version": 7, "name": "bad",
        "units": [
            {"name": "a", "mass": -1.0, "position": [0.0, 0.0, 0.0]},
            {"name": "a", "mass": 10.0, "position": [0.0, 0.0, 0.0],
             "inertia": [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 5.0]]}
        ],
        "block": {"size_x": 0.0, "size_y": 2.0, "depth": 1.0, "centre": [0.0, 0.0, -0.5],
                  "mass": 100.0, "density": 2400.0},
        "soil": {"shear_modulus": -3.0e6, "poisson_ratio": 0.5, "density": 1700.0},
        "loads": [
            {"point": "nobody", "direction": "fx", "law": {"constant": 1.0}},
            {"direction": "mz", "law": {"table": {"period_s": -1.0, "values": [1.0, 2.0]}}}
        ]
    });
    let problems = match block_case(&v).assemble() {
        Err(p) => p,
        Ok(_) => panic!("invalid case accepted"),
    };
    let fields: Vec<&str> = problems.iter().map(|p| p.field.as_str()).collect();
    for expected in [
        "version",
        "units[0].mass",
        "units[1].name",
        "units[1].inertia",
        "block.size_x",
        "block.density",
        "soil.shear_modulus",
        "soil.poisson_ratio",
        "loads[0].point",
    ] {
        assert!(
            fields.contains(&expected),
            "{expected} missing from {fields:?}"
        );
    }
    assert!(
        fields.iter().any(|f| f.starts_with("loads[1].law")),
        "{fields:?}"
    );
    // an unknown field is refused by name
    let mut w = preset_json("paper-block-0.3m");
    w["soil"]["shear_modulos"] = Value::from(1.0);
    let err = parse_case(&w.to_string()).unwrap_err();
    assert!(err.message.contains("shear_modulos"), "{err}");
    // the report of an invalid case has no block extras
    assert!(report_sections(&Case::Block(block_case(&v)), None).is_empty());
}

#[test]
fn the_documented_block_example_runs() {
    // docs/case-format.md, section "Kind `block`": its JSON example must parse, assemble and solve.
    let doc = data::workspace_text("docs/case-format.md");
    let section = &doc[doc.find("## Kind `block`").expect("block section")..];
    let start = section.find("```json\n").unwrap() + "```json\n".len();
    let end = start + section[start..].find("```").unwrap();
    let case = parse_case(&section[start..end]).unwrap_or_else(|e| panic!("{e}"));
    let a = analyze(&case, &AnalysisOptions::full()).unwrap();
    assert!(a.stable() == Some(true));
    assert_eq!(a.modes.as_ref().map(Vec::len), Some(6));
    assert!(a.points.iter().any(|p| p.name == "bearing"));
}

/// `R diag(d) Rᵀ` for R the rotation by `angle` about the axis (1, 1, 1)/√3: a tensor whose
/// principal moments are `d` but whose entries are all non-zero.
fn rotated_inertia(d: [f64; 3], angle: f64) -> [[f64; 3]; 3] {
    let k = 1.0 / 3f64.sqrt();
    let (c, s) = (angle.cos(), angle.sin());
    let kx = [[0.0, -k, k], [k, 0.0, -k], [-k, k, 0.0]];
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            // Rodrigues: R = I + sin θ K + (1 − cos θ) K².
            let k2: f64 = (0..3).map(|m| kx[i][m] * kx[m][j]).sum();
            r[i][j] = f64::from(u8::from(i == j)) + s * kx[i][j] + (1.0 - c) * k2;
        }
    }
    let mut out = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = (0..3).map(|m| r[i][m] * d[m] * r[j][m]).sum();
        }
    }
    out
}

#[test]
fn an_inertia_tensor_is_checked_by_its_principal_moments() {
    // (principal moments, what the check says: `None` for a valid tensor)
    let table: [([f64; 3], Option<&str>); 4] = [
        ([1.0, 2.0, 2.5], None),
        (
            [1.0, 2.0, 3.5],
            Some("(1.000000e0, 2.000000e0, 3.500000e0) kg·m², least first"),
        ),
        (
            [3.5, 1.0, 2.0],
            Some("(1.000000e0, 2.000000e0, 3.500000e0) kg·m², least first"),
        ),
        (
            [-1.0, 2.0, 2.5],
            Some("(-1.000000e0, 2.000000e0, 2.500000e0) kg·m², least first"),
        ),
    ];
    for (d, expected) in table {
        let mut v = preset_json("paper-block-1.5m");
        v["units"][0]["inertia"] = json!(rotated_inertia(d, 0.7));
        let problems = match block_case(&v).assemble() {
            Err(p) => p,
            Ok(_) => Vec::new(),
        };
        let at: Vec<_> = problems
            .iter()
            .filter(|p| p.field == "units[0].inertia")
            .collect();
        match expected {
            None => assert!(at.is_empty(), "{d:?}: {at:?}"),
            Some(words) => {
                assert_eq!(at.len(), 1, "{d:?}: {problems:?}");
                assert!(at[0].message.contains(words), "{d:?}: {}", at[0].message);
            }
        }
    }
    // Not symmetric: said so, before any principal moment.
    let mut v = preset_json("paper-block-1.5m");
    v["units"][0]["inertia"] = json!([[1.0, 0.5, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    let Err(problems) = block_case(&v).assemble() else {
        panic!("a tensor that is not symmetric accepted")
    };
    assert!(
        problems[0].message.contains("must be symmetric"),
        "{problems:?}"
    );
}
