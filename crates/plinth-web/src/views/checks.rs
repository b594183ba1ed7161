//! The design checks for people: a summary in words at the top of the results, and the detail table.

use super::Table;
use crate::state::App;
use plinth_solver::checks::{CheckRow, Criterion};
use plinth_solver::number::significant;

/// A value in the unit people read it in: displacement µm, velocity mm/s, force kN, a
/// separation in %.
fn shown(row: &CheckRow, v: f64) -> String {
    let (scale, unit) = match row.criterion {
        Criterion::FrequencySeparation => (100.0, " %"),
        Criterion::Displacement => (1e6, " µm"),
        Criterion::PileAxialForce | Criterion::PileLateralForce => (1e-3, " kN"),
        _ => (1e3, " mm/s"),
    };
    let mut s = significant(v * scale, 4, 1e-3..1e7);
    s.push_str(unit);
    s
}

fn margin(row: &CheckRow) -> String {
    let mut s = significant(row.margin * 100.0, 3, 1e-3..1e7);
    s.push_str(" %");
    s
}

/// `passes` or `FAILS`, with the zone of a severity row.
fn verdict(row: &CheckRow) -> String {
    let mut s = String::from(if row.pass { "passes" } else { "FAILS" });
    if let Some(z) = row.zone {
        s.push_str(" (zone ");
        s.push_str(z.letter());
        s.push(')');
    }
    s
}

/// One sentence on a row: what, where, the value against the limit, pass or fail, the margin.
pub fn sentence(row: &CheckRow) -> String {
    let bound = if row.criterion == Criterion::FrequencySeparation {
        "at least"
    } else {
        "at most"
    };
    format!(
        "{} at {}: {} against {bound} {} — {}, margin {}",
        row.criterion.label(),
        row.subject,
        shown(row, row.value),
        shown(row, row.limit),
        verdict(row),
        margin(row)
    )
}

/// The summary lines, `(failing, text)`: how many pass, the governing check, what was not
/// checked. Empty without results.
pub fn summary(app: &App) -> Vec<(bool, String)> {
    let Some(checks) = app.results.as_ref().and_then(|r| r.checks.as_ref()) else {
        return Vec::new();
    };
    let n = checks.criteria.len();
    let failing = checks.criteria.iter().filter(|r| !r.pass).count();
    let mut out = vec![(
        failing > 0,
        if failing == 0 {
            format!("Design checks: all {n} pass.")
        } else {
            format!("Design checks: {failing} of {n} FAIL.")
        },
    )];
    if let Some(g) = checks.governing_row() {
        out.push((!g.pass, format!("Governing: {}.", sentence(g))));
    }
    for why in &checks.not_checked {
        out.push((false, format!("Not checked: {why}.")));
    }
    out
}

/// Every check: criterion, where, value, limit, margin, result, source.
pub fn table(app: &App) -> Option<Table> {
    let checks = app.results.as_ref()?.checks.as_ref()?;
    Some(Table {
        title: "Design checks (margin: distance to the limit as a share of the limit, positive on the safe side; docs/theory.md §12)".into(),
        header: ["criterion", "where", "value", "limit", "margin", "result", "source"]
            .map(String::from)
            .to_vec(),
        rows: checks
            .criteria
            .iter()
            .map(|r| {
                vec![
                    r.criterion.label().to_string(),
                    r.subject.clone(),
                    shown(r, r.value),
                    shown(r, r.limit),
                    margin(r),
                    verdict(r),
                    r.source.to_string(),
                ]
            })
            .collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::solve;
    use serde_json::json;

    /// The blank block with a displacement limit at its machine of `factor` × its response.
    fn with_limit(factor: f64) -> App {
        let mut app = App::new("blank-block");
        let x = {
            let r = app.results.as_ref().expect("solved");
            let p = r.points.iter().find(|p| p.name == "machine").unwrap();
            let names = plinth_solver::rigid::RIGID_DOF_NAMES
                .map(String::from)
                .to_vec();
            let m = r.analysis.steady_state.map(&p.map, names).unwrap();
            m.amplitudes()[..3]
                .iter()
                .map(|s| s.half_peak_to_peak)
                .fold(0.0, f64::max)
        };
        app.doc["checks"]["displacement_limits"] =
            json!([{"point": "machine", "limit": factor * x}]);
        solve(&mut app, false);
        assert!(!app.stale, "{:?}", app.field_problems);
        app
    }

    #[test]
    fn the_summary_says_pass_or_fail_the_governing_check_and_its_margin_in_words_and_units() {
        // At twice the response the margin is (2x − x)/2x = 50 %; at half, (x/2 − x)/(x/2) = −100 %.
        let app = with_limit(0.5);
        let lines = summary(&app);
        let checks = app.results.as_ref().unwrap().checks.as_ref().unwrap();
        let failing = checks.criteria.iter().filter(|r| !r.pass).count();
        assert!(failing >= 1);
        let n = checks.criteria.len();
        assert_eq!(
            lines[0],
            (true, format!("Design checks: {failing} of {n} FAIL."))
        );
        assert!(
            lines[1]
                .1
                .starts_with("Governing: displacement at machine: ")
                && lines[1].1.contains("— FAILS, margin -100 %"),
            "{:?}",
            lines[1]
        );
        let row = &checks.criteria[checks.governing.unwrap()];
        let um = significant(row.value * 1e6, 4, 1e-3..1e7);
        assert!(
            lines[1].1.contains(&format!(": {um} µm against at most")),
            "{}",
            lines[1].1
        );
        let app = with_limit(2.0);
        let t = table(&app).unwrap();
        let row = t.rows.iter().find(|r| r[0] == "displacement").unwrap();
        assert_eq!(
            (row[1].as_str(), row[4].as_str(), row[5].as_str()),
            ("machine", "50 %", "passes")
        );
        assert!(row[6].contains("docs/theory.md §12.2"));
    }

    #[test]
    fn a_limit_at_an_unknown_point_is_a_problem_at_its_field() {
        let mut app = App::new("blank-block");
        app.doc["checks"]["velocity_limits"] = json!([{"point": "nowhere", "limit": 1.0}]);
        solve(&mut app, false);
        assert!(app.stale);
        let p = &app.field_problems["checks.velocity_limits[0].point"];
        assert!(p.contains("no point is named `nowhere`"), "{p}");
    }

    #[test]
    fn a_soil_range_is_said_to_be_checked_by_the_report_not_the_page() {
        let mut app = App::new("blank-block");
        app.doc["checks"]["shear_modulus_from"] = json!(0.5);
        app.doc["checks"]["shear_modulus_to"] = json!(1.5);
        solve(&mut app, false);
        assert!(!app.stale, "{:?}", app.field_problems);
        let lines = summary(&app);
        assert!(
            lines
                .iter()
                .any(|(_, l)| l.starts_with("Not checked: the soil G range")),
            "{lines:?}"
        );
    }
}
