//! The design checks across the case's soil G range (issue 15's soil uncertainty) as a study for the worker: each check at its worst over the range, computed by the solver, packed for the page and read back.
//!
//! Over a range the checks cost [`plinth_solver::checks::RANGE_SAMPLES`] more analyses
//! (docs/theory.md §12.6), beyond an edit's budget on the main thread: the page shows the
//! current G's checks until this study answers for the case as it is.

use crate::packed::Reader;
use plinth_solver::case::checks::Zone;
use plinth_solver::checks::{checks_over_range_of, CheckRow, Checks, Criterion};
use serde_json::Value;

/// The case `doc` gives a soil G range to check over (both ends numbers).
pub fn has_range(doc: &Value) -> bool {
    let c = &doc["checks"];
    c["shear_modulus_from"].is_number() && c["shear_modulus_to"].is_number()
}

/// The checks of `doc` at its worst over its G range, or why they cannot be made (in words).
pub fn range_checks(doc: &Value) -> Result<Checks, String> {
    let first = |p: Vec<plinth_solver::error::InputProblem>| {
        p.first()
            .map_or_else(|| "not valid".into(), |p| p.to_string())
    };
    let case = plinth_solver::case::case_from_value(doc).map_err(|p| p.to_string())?;
    let valid = plinth_solver::case::validate(&case).map_err(first)?;
    let assembled = plinth_solver::assemble::assemble(&valid).map_err(first)?;
    let options = crate::state::page_options();
    let a = plinth_solver::analysis::analyze_assembled(&assembled.assembled, &options)
        .map_err(|e| e.to_string())?;
    checks_over_range_of(doc, &case, &assembled, &a).map_err(|e| e.to_string())
}

/// The zones, in the order of their numbers when packed.
const ZONES: [Zone; 4] = [Zone::A, Zone::B, Zone::C, Zone::D];

/// `checks` onto the end of `n` and `t`: the range, the governing row, the count of rows and of
/// what was not checked; per row its criterion, value, limit, zone and G, and its subject; then
/// what was not checked. Why there are none: −1 and the reason.
pub fn pack_into(checks: &Result<Checks, String>, n: &mut Vec<f64>, t: &mut Vec<String>) {
    let c = match checks {
        Ok(c) => c,
        Err(why) => {
            n.push(-1.0);
            t.push(why.clone());
            return;
        }
    };
    let [from, to] = c.shear_modulus_range.unwrap_or([f64::NAN; 2]);
    let governing = c.governing.map_or(-1.0, |g| g as f64);
    n.extend([c.criteria.len() as f64, from, to, governing]);
    n.push(c.not_checked.len() as f64);
    for r in &c.criteria {
        let criterion = Criterion::ALL.iter().position(|x| *x == r.criterion);
        let zone = r.zone.and_then(|z| ZONES.iter().position(|x| *x == z));
        n.extend([
            criterion.map_or(-1.0, |i| i as f64),
            r.value,
            r.limit,
            zone.map_or(-1.0, |i| i as f64),
            r.shear_modulus.unwrap_or(f64::NAN),
        ]);
        t.push(r.subject.clone());
    }
    t.extend(c.not_checked.iter().cloned());
}

/// The checks back from what [`pack_into`] wrote (`u` notes lists of another shape).
pub fn unpack_from(u: &mut Reader) -> Result<Checks, String> {
    let Some(rows) = u.count() else {
        return Err(u.text());
    };
    let range = [u.number(), u.number()];
    let governing = u.count();
    let not_checked = u.count().unwrap_or(0);
    let mut criteria = Vec::with_capacity(rows);
    for _ in 0..rows {
        let criterion = u.count().and_then(|i| Criterion::ALL.get(i).copied());
        let (value, limit) = (u.number(), u.number());
        let zone = u.count().and_then(|i| ZONES.get(i).copied());
        let g = u.maybe();
        let Some(criterion) = criterion else {
            u.refuse();
            continue;
        };
        let mut row = CheckRow::of(criterion, u.text(), value, limit);
        row.zone = zone;
        row.shear_modulus = g;
        criteria.push(row);
    }
    Ok(Checks {
        criteria,
        governing,
        not_checked: (0..not_checked).map(|_| u.text()).collect(),
        shear_modulus_range: (!range[0].is_nan()).then_some(range),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::packed::Packed;

    fn packed(c: &Result<Checks, String>) -> Packed {
        let mut p = Packed::default();
        pack_into(c, &mut p.numbers, &mut p.texts);
        p
    }

    #[test]
    fn the_checks_over_a_range_are_the_solvers_and_come_back_as_packed() {
        // The seed's engine block with a displacement limit, a severity zone check and the
        // range 0.5× to 1.5× of its G: the study's answer is the solver's `checks_over_range`
        // (tests/all/design_checks checks that against the rows at each G), read back whole;
        // every row's margin recomputed from its value and limit is the solver's.
        let mut doc: Value =
            serde_json::from_str(plinth_solver::presets::get("paper-block-1.5m").unwrap()).unwrap();
        doc["checks"] = serde_json::json!({
            "displacement_limits": [{"point": "engine", "limit": 5e-5}],
            "severity_class": "iso10816_1_class_ii",
            "shear_modulus_from": 0.5,
            "shear_modulus_to": 1.5
        });
        assert!(has_range(&doc));
        let checks = range_checks(&doc);
        let c = checks.as_ref().expect("checked");
        let g = doc["soil"]["shear_modulus"].as_f64().unwrap();
        assert_eq!(c.shear_modulus_range, Some([0.5 * g, 1.5 * g]));
        assert!(c.criteria.len() >= 3, "{c:?}");
        assert!(c.criteria.iter().all(|r| r.shear_modulus.is_some()));
        assert!(
            c.criteria.iter().any(|r| r.zone.is_some()),
            "a severity row"
        );
        let back = unpack_from(&mut Reader::new(packed(&checks))).expect("read back");
        // Every field people see (a row's place among its case's rows is the solver's own).
        let seen = |c: &Checks| {
            let rows: Vec<_> = (c.criteria.iter())
                .map(|r| {
                    let zone = r.zone.map(|z| z.letter());
                    let numbers = (r.value, r.limit, r.margin, r.pass, r.shear_modulus);
                    (
                        r.criterion,
                        r.subject.clone(),
                        r.unit,
                        r.source,
                        zone,
                        numbers,
                    )
                })
                .collect();
            (
                rows,
                c.governing,
                c.not_checked.clone(),
                c.shear_modulus_range,
            )
        };
        assert_eq!(seen(&back), seen(c));
        let why: Result<Checks, String> = Err("the case is not valid".into());
        assert_eq!(unpack_from(&mut Reader::new(packed(&why))), why);
        doc["checks"]
            .as_object_mut()
            .unwrap()
            .remove("shear_modulus_to");
        assert!(!has_range(&doc));
    }
}
