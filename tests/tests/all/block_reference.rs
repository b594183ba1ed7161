//! The seed's block presets against the independent numpy implementation (issue 4: within 0.5 %).
//!
//! `tests/reference/block_reference.py` computes the same formulas (seed Eqs. 1–5, Table A1.1,
//! Appendix 3) by its own code path and wrote `tests/data/block/reference_amplitudes.csv`. Here
//! each row (preset, G, products of inertia kept or neglected, DOF) is recomputed through the
//! case JSON (dotted-path edits `soil.shear_modulus` and `neglect_products_of_inertia`, as a CLI
//! `sweep` does) and `plinth_solver::analysis::analyze`.

use plinth_solver::analysis::{analyze, AnalysisOptions};
use plinth_solver::tolerance::{assert_close, Tol};
use plinth_tests::cases::{parse, preset_json, set_path};
use plinth_tests::data;
use serde_json::Value;

/// 1 kgf in N (CGPM 1901), to turn the CSV's kgf/m² moduli into Pa.
const KGF_N: f64 = 9.80665;

/// Issue 4's acceptance: the seed's presets agree with an independent implementation to 0.5 %.
/// The two codes evaluate the same formulas, so the only expected difference is where each finds
/// the extremum of the time history (the reference takes the best of 14 400 samples per 0.12 s,
/// about 1e-4 relative; the solver refines it). `abs` covers the DOFs that carry no load
/// (q, r, θx are exactly 0 in the reference; round-off leaves < 1e-18 m here).
const REFERENCE: Tol = Tol {
    rel: 5e-3,
    abs: 1e-15,
};

struct Row {
    preset: String,
    g_kgf_m2: f64,
    products_kept: bool,
    dof: String,
    max_abs: f64,
    half_peak_to_peak: f64,
    mean: f64,
}

fn reference_rows() -> Vec<Row> {
    data::csv("block/reference_amplitudes.csv")
        .rows()
        .map(|r| Row {
            preset: r.str("preset").to_string(),
            g_kgf_m2: r.f64("shear_modulus_kgf_m2"),
            products_kept: r.str("products_of_inertia") == "kept",
            dof: r.str("dof").to_string(),
            max_abs: r.f64("peak"),
            half_peak_to_peak: r.f64("half_range"),
            mean: r.f64("mean"),
        })
        .collect()
}

#[test]
fn presets_agree_with_the_independent_reference() {
    let rows = reference_rows();
    assert_eq!(rows.len(), 2 * 4 * 2 * 6, "reference CSV rows");
    let mut worst = 0.0_f64;
    let mut i = 0;
    while i < rows.len() {
        let r = &rows[i];
        let mut json = preset_json(&r.preset);
        set_path(
            &mut json,
            "soil.shear_modulus",
            Value::from(r.g_kgf_m2 * KGF_N),
        );
        set_path(
            &mut json,
            "neglect_products_of_inertia",
            Value::from(!r.products_kept),
        );
        let case = parse(&json);
        let analysis = analyze(&case, &AnalysisOptions::sweep()).unwrap();
        let amps = analysis.amplitudes.unwrap();
        for r in &rows[i..i + 6] {
            let a = amps.iter().find(|a| a.dof == r.dof).unwrap();
            let what = format!(
                "{} G={} products {} {}",
                r.preset,
                r.g_kgf_m2,
                if r.products_kept { "kept" } else { "neglected" },
                r.dof
            );
            assert_close(&format!("{what} max_abs"), a.max_abs, r.max_abs, REFERENCE);
            assert_close(
                &format!("{what} half_peak_to_peak"),
                a.half_peak_to_peak,
                r.half_peak_to_peak,
                REFERENCE,
            );
            assert_close(&format!("{what} mean"), a.mean, r.mean, REFERENCE);
            if r.max_abs > 0.0 {
                worst = worst
                    .max(((a.max_abs - r.max_abs) / r.max_abs).abs())
                    .max(((a.half_peak_to_peak - r.half_peak_to_peak) / r.half_peak_to_peak).abs());
            }
        }
        i += 6;
    }
    eprintln!("largest relative difference from the reference: {worst:.3e}");
}
