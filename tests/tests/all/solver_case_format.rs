//! The general case format: a case file solved against its closed form, and invalid cases whose errors must name their fields.

use num_complex::Complex64;
use plinth_solver::analysis::{analyze, AnalysisOptions};
use plinth_solver::case::{parse_case, Case};
use plinth_solver::error::SolveError;
use plinth_solver::steady_state::PeriodKind;
use plinth_solver::tolerance::{assert_close, Tol};
use plinth_tests::data;
use serde_json::Value;
use std::f64::consts::{PI, TAU};

#[test]
fn crank_angle_table_case_matches_its_closed_form() {
    let case = parse_case(&data::text("general/sdof_crank_table.json")).unwrap();
    assert!(matches!(case, Case::General(_)));
    let a = analyze(&case, &AnalysisOptions::full()).unwrap();
    let (m, c, k) = (1000.0, 2.0e4, 4.0e7);
    let z = |w: f64| Complex64::new(k - m * w * w, c * w);
    // The 3-sample table (100, −50, −50) kgf over 90° at 1000 rpm (0.015 s, closing row dropped)
    // is exactly 100 cos(2π t/0.015) kgf: its DFT has c1 = 50, so X1 = 100 kgf = 980.665 N.
    let w1 = TAU / 0.015;
    let x1 = Complex64::new(980.665, 0.0) / z(w1);
    // 800 cos(2π·25 t − 0.5): X = 800 e^{−0.5 i}.
    let w2 = 50.0 * PI;
    let x2 = Complex64::from_polar(800.0, -0.5) / z(w2);
    let ss = &a.steady_state;
    assert_eq!(ss.harmonics.len(), 2);
    // Round-off only (one FFT of 3 samples, one complex division).
    assert_close(
        "static",
        ss.static_response[0],
        9806.65 / k,
        Tol::rel(1e-14),
    );
    assert_close("w 25 Hz", ss.harmonics[0].omega_rad_s, w2, Tol::rel(1e-15));
    assert_close("w table", ss.harmonics[1].omega_rad_s, w1, Tol::rel(1e-15));
    for (h, x) in [(&ss.harmonics[0], x2), (&ss.harmonics[1], x1)] {
        assert_close("re", h.response[0].re, x.re, Tol::abs(1e-13 * x.norm()));
        assert_close("im", h.response[0].im, x.im, Tol::abs(1e-13 * x.norm()));
    }
    // LCM of 0.015 s and 0.04 s: in units of 5 ms, 3 and 8 → 24 → 0.12 s.
    assert_eq!(ss.period.kind, PeriodKind::Periodic);
    assert_close("period", ss.period.period_s, 0.12, Tol::rel(1e-12));
    // The case round-trips through its serialised form.
    let text = serde_json::to_string(&case).unwrap();
    assert_eq!(parse_case(&text).unwrap(), case);
}

#[test]
fn invalid_cases_name_their_fields() {
    let spec = data::json("general/invalid_cases.json");
    let base = spec["base"].as_object().unwrap().clone();
    // The base case itself is valid.
    let ok = parse_case(&Value::Object(base.clone()).to_string()).unwrap();
    assert!(ok.assemble().is_ok());
    for item in spec["cases"].as_array().unwrap() {
        let name = item["name"].as_str().unwrap();
        let mut case = base.clone();
        for (k, v) in item["patch"].as_object().unwrap() {
            case.insert(k.clone(), v.clone());
        }
        let expected: Vec<&str> = item["fields"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| f.as_str().unwrap())
            .collect();
        let fields: Vec<String> = match parse_case(&Value::Object(case).to_string()) {
            Err(p) => vec![p.field],
            Ok(c) => match analyze(&c, &AnalysisOptions::full()) {
                Err(SolveError::Invalid(problems)) => {
                    problems.into_iter().map(|p| p.field).collect()
                }
                other => panic!("{name}: expected an input error, got {other:?}"),
            },
        };
        assert_eq!(fields, expected, "{name}");
    }
}

#[test]
fn dof_names_default_to_x1_to_xn() {
    let case = parse_case(&data::text("general/sdof_crank_table.json")).unwrap();
    let Case::General(g) = &case else {
        panic!("general")
    };
    assert_eq!(g.names(), vec!["x1".to_string()]);
}
