//! An embedded base (`block.embedment`, Pais & Kausel's factors, docs/theory.md §1.7): the factors against a second transcription, the surface as the limit, stiffer with depth, the same dashpots, and the case's checks.

use plinth_solver::analysis::{analyze_assembled, AnalysisOptions};
use plinth_solver::assemble::{assemble_case, AssembledCase, Foundation};
use plinth_solver::block::BlockAssembly;
use plinth_solver::case::{case_from_value, validate};
use plinth_solver::pais_kausel;
use plinth_solver::tolerance::{assert_close, Tol};
use plinth_tests::cases::{block_on_model, three_harmonics};
use plinth_tests::data;
use serde_json::{json, Value};

const MODES: [&str; 6] = ["x", "y", "z", "xx", "yy", "zz"];

fn assemble(doc: &Value) -> AssembledCase {
    assemble_case(&case_from_value(doc).unwrap()).unwrap()
}

fn block(a: &AssembledCase) -> &BlockAssembly {
    match &a.foundation {
        Foundation::Block(b) => b,
        _ => panic!("a block on soil"),
    }
}

/// The seed's 1.5 m block on Pais & Kausel's soil, its base `d` m below the ground.
fn embedded(impedance: &str, d: f64) -> Value {
    let mut v = block_on_model("pais_kausel_1988", impedance, Some(three_harmonics()));
    v["block"]["embedment"] = json!({"depth": d});
    v
}

/// The fields with problems when `doc` is validated.
fn refused_at(doc: &Value) -> Vec<String> {
    match validate(&case_from_value(doc).unwrap()) {
        Ok(_) => Vec::new(),
        Err(problems) => problems.into_iter().map(|p| p.field).collect(),
    }
}

#[test]
fn the_factors_match_a_second_transcription_of_the_table() {
    // tests/reference/pais_kausel_1988_embedment.py types NIST GCR 12-917-21 Table 2-3a's
    // factors afresh; both evaluate the same powers in another order: 1e-11 relative (the CSV
    // keeps 12 digits).
    let table = data::csv("soil/pais_kausel_1988_embedment.csv");
    assert_eq!(table.len(), 6);
    for row in table.rows() {
        let (r, e) = (row.f64("l_over_b"), row.f64("d_over_b"));
        let eta = pais_kausel::embedment_factors(r, e);
        for (i, mode) in MODES.iter().enumerate() {
            let want = row.f64(&format!("eta_{mode}"));
            assert_close(
                &format!("L/B {r}, D/B {e}, {mode}"),
                eta[i],
                want,
                Tol::rel(1e-11),
            );
        }
    }
}

#[test]
fn a_base_at_the_surface_is_the_surface_model_exactly() {
    // D = 0 gives every factor 1: the case analyses to the same numbers as without the field.
    for impedance in ["constant", "frequency_dependent"] {
        let plain = block_on_model("pais_kausel_1988", impedance, Some(three_harmonics()));
        let at_surface = embedded(impedance, 0.0);
        let options = AnalysisOptions::full();
        let a = analyze_assembled(&assemble(&plain).assembled, &options).unwrap();
        let b = analyze_assembled(&assemble(&at_surface).assembled, &options).unwrap();
        assert_eq!(a.amplitudes, b.amplitudes, "{impedance}");
        assert_eq!(a.modes, b.modes, "{impedance}");
    }
}

#[test]
fn embedment_stiffens_every_mode_by_its_factor_and_keeps_the_base_dashpots() {
    // The seed's base: 5.985 m × 2 m, so L/B = 2.9925 with B = 1 m, x along the short side, so
    // the source's x (along L) is the case's y. The springs at the base are η K̄ α and the dashpots
    // the surface base's (docs/theory.md §1.7): the ratios to the surface case are η and 1, to
    // round-off (1e-12).
    let surface = assemble(&embedded("constant", 0.0));
    let surface = block(&surface);
    for d in [0.25, 0.75, 1.5] {
        let deep = assemble(&embedded("constant", d));
        let deep = block(&deep);
        let eta = pais_kausel::embedment_factors(5.985 / 2.0, d / 1.0);
        // The source's axes (x along L = the case's y) to the case's.
        let eta_case = [eta[1], eta[0], eta[2], eta[4], eta[3], eta[5]];
        for (i, mode) in ["x", "y", "z", "θx", "θy", "θz"].iter().enumerate() {
            let (k0, k) = (
                surface.soil_constants[i].stiffness,
                deep.soil_constants[i].stiffness,
            );
            let (c0, c) = (
                surface.soil_constants[i].dashpot,
                deep.soil_constants[i].dashpot,
            );
            let what = format!("D = {d} m, {mode}");
            assert_close(
                &format!("{what}: K ratio"),
                k / k0,
                eta_case[i],
                Tol::rel(1e-12),
            );
            assert_close(&format!("{what}: C ratio"), c / c0, 1.0, Tol::rel(1e-12));
        }
    }
}

#[test]
fn a_deeper_base_is_never_softer() {
    // Every factor grows with D/B (the powers and squares of a non-negative D/B with positive
    // coefficients): checked over a grid of aspects and depths.
    for r in [1.0, 1.5, 2.9925, 6.0] {
        let mut last = [1.0; 6];
        for k in 1..=40 {
            let eta = pais_kausel::embedment_factors(r, k as f64 * 0.05);
            for i in 0..6 {
                assert!(
                    eta[i] >= last[i],
                    "L/B {r}, D/B {}, {}",
                    k as f64 * 0.05,
                    MODES[i]
                );
            }
            last = eta;
        }
    }
}

#[test]
fn the_case_refuses_an_embedment_it_cannot_model() {
    // Negative, deeper than the block is tall (1.5 m), with a model of surface bases only, or under
    // a pile cap (its side soil is not modelled).
    let mut gazetas = block_on_model("gazetas_1991", "constant", None);
    gazetas["block"]["embedment"] = json!({"depth": 0.5});
    let mut cap = plinth_tests::cases::preset_json("paper-piles");
    cap["block"]["embedment"] = json!({"depth": 0.5});
    let cases = [
        (embedded("constant", -0.1), true),
        (embedded("constant", 1.6), true),
        (gazetas, true),
        (cap, true),
        (embedded("constant", 1.5), false),
        (embedded("frequency_dependent", 0.5), false),
    ];
    for (doc, refused) in cases {
        let fields = refused_at(&doc);
        let d = &doc["block"]["embedment"]["depth"];
        assert_eq!(
            fields.iter().any(|f| f.starts_with("block.embedment")),
            refused,
            "{d}: {fields:?}"
        );
    }
}

#[test]
fn the_report_gives_each_modes_embedment_factor() {
    // `plinth report`'s soil_constants: η beside the embedded static stiffness, only for an
    // embedded base; the same numbers as the factors themselves (the case's x is the source's y).
    let report = |doc: &Value| {
        let case = case_from_value(doc).unwrap();
        let a = assemble_case(&case).unwrap();
        let analysis = analyze_assembled(&a.assembled, &AnalysisOptions::full()).unwrap();
        let r = plinth_solver::report::report(&case, &a, &analysis, 1e-3, None);
        serde_json::to_value(r).unwrap()
    };
    let surface = report(&embedded("constant", 0.0));
    let rows = surface["soil_constants"].as_array().unwrap();
    assert!(rows.iter().all(|r| r.get("embedment_factor").is_none()));
    let deep = report(&embedded("constant", 0.75));
    let eta = pais_kausel::embedment_factors(5.985 / 2.0, 0.75);
    let eta_case = [eta[1], eta[0], eta[2], eta[4], eta[3], eta[5]];
    for (row, want) in deep["soil_constants"]
        .as_array()
        .unwrap()
        .iter()
        .zip(eta_case)
    {
        let got = row["embedment_factor"].as_f64().unwrap();
        assert_close(&format!("{}", row["mode"]), got, want, Tol::rel(1e-15));
    }
}
