//! Regression cases of issue 12's numeric failures (hangs, panics, inf/NaN printed as results,
//! wrong messages): every file of `tests/data/robustness/numerics/` is a preset with fields set
//! (or a whole case) and what must come out, solved under a time budget.
//!
//! A file holds `failure` (the number), `about`, `preset` or `case`, `set` (dotted path →
//! JSON value) and `expect`: `error_field` (the first problem's field; `problems`, their count)
//! or `amplitude` (`dof`, `min`, `max`, `rms`, compared to 1e-9 relative) or `periodic` (the
//! response found periodic, no quasi-periodic warning) or `no_warning_containing` (a word no
//! warning may contain). `generate_table` (`path`, `samples`,
//! `period_s`) puts a long generated table at `path`; `repeat_first_load` (a count) replaces the
//! loads by that many copies of the first, `repeat_first_unit` the machine units likewise;
//! `budget_s` overrides the time budget.

use plinth_solver::analysis::{analyze_assembled, AnalysisOptions};
use plinth_solver::assemble::assemble;
use plinth_solver::case::path::Step;
use plinth_solver::case::{case_from_value, validate};
use plinth_solver::error::SolveError;
use plinth_solver::steady_state::PeriodKind;
use plinth_solver::tolerance::{assert_close, Tol};
use plinth_solver::warning::Warning;
use plinth_tests::budget::within;
use plinth_tests::cases::{preset_json, set_path};
use plinth_tests::data;
use serde_json::Value;
use std::f64::consts::TAU;

/// Seconds each case may take (the slowest finishes in well under 0.1 s in a debug build).
const BUDGET_S: f64 = 20.0;

/// What a case gave: the problems' fields and messages, or the amplitudes `(dof, min, max, rms)`
/// and whether the response was found periodic.
type Outcome = Result<(Vec<(String, f64, f64, f64)>, bool, Vec<String>), Vec<(String, String)>>;

/// Set the field at `path`, adding it to its object when absent (an optional field).
fn set_or_add(doc: &mut Value, path: &str, value: Value) {
    if plinth_solver::case::path::get(doc, path).is_some() {
        return set_path(doc, path, value);
    }
    let (parent, key) = path.rsplit_once('.').unwrap_or(("", path));
    let object = if parent.is_empty() {
        Some(&mut *doc)
    } else {
        plinth_solver::case::path::parse(parent)
            .and_then(|steps| pointer(&steps))
            .and_then(|p| doc.pointer_mut(&p))
    };
    match object.and_then(Value::as_object_mut) {
        Some(o) => {
            o.insert(key.to_string(), value);
        }
        None => panic!("no object at {parent} for {path}"),
    }
}

/// The JSON pointer of a parsed path.
fn pointer(steps: &[Step]) -> Option<String> {
    Some(
        steps
            .iter()
            .map(|s| match s {
                Step::Key(k) => format!("/{k}"),
                Step::Index(i) => format!("/{i}"),
            })
            .collect(),
    )
}

fn run(doc: Value) -> Outcome {
    let problems = |p: Vec<plinth_solver::error::InputProblem>| {
        p.into_iter()
            .map(|p| (p.field, p.message))
            .collect::<Vec<_>>()
    };
    let case = case_from_value(&doc).map_err(|p| problems(vec![p]))?;
    let valid = validate(&case).map_err(problems)?;
    let assembled = assemble(&valid).map_err(problems)?;
    match analyze_assembled(&assembled.assembled, &AnalysisOptions::full()) {
        Ok(a) => Ok((
            a.amplitudes
                .expect("full analysis computes amplitudes")
                .into_iter()
                .map(|s| (s.dof, s.min, s.max, s.rms))
                .collect(),
            a.steady_state.period.kind == PeriodKind::Periodic
                && !a
                    .warnings
                    .iter()
                    .any(|w| matches!(w, Warning::QuasiPeriodic { .. })),
            a.warnings.iter().map(|w| w.to_string()).collect(),
        )),
        Err(SolveError::Invalid(p)) => Err(problems(p)),
        Err(SolveError::OutOfRange(e)) => Err(vec![(e.field(), e.message())]),
        Err(other) => Err(vec![("(solve)".into(), other.to_string())]),
    }
}

#[test]
fn numeric_regressions_give_an_error_naming_the_field_or_finite_exact_results() {
    let dir = data::path("robustness/numerics");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("tests/data/robustness/numerics")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    files.sort();
    assert!(files.len() >= 20, "{} regression files", files.len());
    for file in files {
        let name = file.display().to_string();
        let spec: Value = serde_json::from_str(&data::read(&file)).expect(&name);
        let mut doc = match (&spec["preset"], &spec["case"]) {
            (Value::String(p), _) => preset_json(p),
            (_, c) if c.is_object() => c.clone(),
            _ => panic!("{name}: needs `preset` or `case`"),
        };
        for (path, value) in spec["set"].as_object().expect("set").iter() {
            set_or_add(&mut doc, path, value.clone());
        }
        if let Some(t) = spec.get("generate_table") {
            // A long table, generated rather than stored: a smooth wave plus one spike.
            let n = t["samples"].as_u64().expect("samples") as usize;
            let values: Vec<f64> = (0..n)
                .map(|j| {
                    let x = TAU * j as f64 / n as f64;
                    1e4 * (x.sin() + 0.3 * (7.0 * x).cos()) + if j == 5 { 1e3 } else { 0.0 }
                })
                .collect();
            let law = serde_json::json!({"table": {"period_s": t["period_s"], "values": values}});
            set_or_add(&mut doc, t["path"].as_str().expect("path"), law);
        }
        if let Some(n) = spec["repeat_first_load"].as_u64() {
            // Many load components: copies of the first.
            let first = doc["loads"][0].clone();
            doc["loads"] = Value::Array(vec![first; n as usize]);
        }
        if let Some(n) = spec["repeat_first_unit"].as_u64() {
            // Many machine units: copies of the first (each name then used again).
            let first = doc["units"][0].clone();
            doc["units"] = Value::Array(vec![first; n as usize]);
        }
        let budget = spec["budget_s"].as_f64().unwrap_or(BUDGET_S);
        let outcome = within(budget, move || run(doc))
            .unwrap_or_else(|| panic!("{name}: still running after {budget} s"));
        let expect = &spec["expect"];
        if let Some(field) = expect["error_field"].as_str() {
            let problems = match &outcome {
                Err(p) => p,
                Ok(a) => panic!("{name}: expected an error at {field}, got results {a:?}"),
            };
            assert_eq!(problems[0].0, field, "{name}: {problems:?}");
            for (f, m) in problems {
                assert!(
                    !m.contains("singular") && !m.contains("NaN") && !m.contains("inf"),
                    "{name}: {f}: {m}"
                );
            }
            if let Some(n) = expect["problems"].as_u64() {
                assert_eq!(problems.len() as u64, n, "{name}: {problems:?}");
            }
        }
        if let Some(word) = expect["no_warning_containing"].as_str() {
            let (_, _, warnings) = outcome.as_ref().unwrap_or_else(|p| panic!("{name}: {p:?}"));
            assert!(
                warnings.iter().all(|w| !w.contains(word)),
                "{name}: {warnings:?}"
            );
        }
        if let Some(periodic) = expect["periodic"].as_bool() {
            let (_, got, _) = outcome.as_ref().unwrap_or_else(|p| panic!("{name}: {p:?}"));
            assert_eq!(*got, periodic, "{name}: periodic");
        }
        if let Some(a) = expect["amplitude"].as_object() {
            let (stats, _, _) = outcome.unwrap_or_else(|p| panic!("{name}: {p:?}"));
            let dof = a["dof"].as_str().expect("dof");
            let s = stats.iter().find(|s| s.0 == dof).expect("the DOF");
            for (what, got) in [("min", s.1), ("max", s.2), ("rms", s.3)] {
                let want = a[what].as_f64().expect(what);
                assert_close(&format!("{name}: {what}"), got, want, Tol::rel(1e-9));
            }
        }
    }
}

/// Issue 12, failure 8: `--verify`'s step budget held per run, so shooting (the particular run,
/// 2n homogeneous runs and the comparison run) could take 2n + 2 times it (one case 230 M steps).
/// The seed's 3-DOF case takes about 7 200 steps in all; with a budget of 3 000 the old code
/// passed (under 1 000 per run), the budget now holds for the whole verification.
#[test]
fn the_verification_budget_holds_for_all_runs_together() {
    use plinth_solver::integrate::{verify, IntegratorOptions};
    let case = plinth_tests::cases::preset("paper-3dof");
    let assembled = case.assemble().expect("valid");
    let a = analyze_assembled(&assembled, &AnalysisOptions::full()).expect("solves");
    for max_steps in [3_000, 100_000] {
        let options = IntegratorOptions {
            max_steps,
            ..IntegratorOptions::standard()
        };
        match verify(
            &assembled.system,
            &assembled.loads,
            &a.steady_state,
            &options,
        ) {
            Ok(v) => assert!(v.steps <= max_steps, "{} steps > {max_steps}", v.steps),
            Err(e) => {
                assert!(max_steps < 7_000, "budget {max_steps}: {e}");
                assert!(e.to_string().contains("budget"), "{e}");
            }
        }
    }
}
