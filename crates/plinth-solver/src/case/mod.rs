//! The versioned JSON case format shared by the CLI, the page and the tests, and its assembly.
//!
//! A case is one JSON object whose `kind` says which model it holds (`general`, `block`,
//! `piles`). Units are SI throughout. Unknown fields are errors that name the field.
//! Each kind lives in its own module and turns into an [`crate::system::Assembled`] problem for the solver.

pub mod block;
pub mod block_derived;
pub mod checks;
pub mod entries;
pub mod general;
pub mod law;
pub mod machines;
pub mod messages;
pub mod path;
pub mod piles;
pub mod read;
pub mod schema;
pub mod schema_machines;
pub mod soil_layers;

use crate::error::InputProblem;
use serde::Serialize;

/// Current version of the case format; written by every export and checked on import.
pub const FORMAT_VERSION: u32 = 1;

/// A case of any kind, tagged by its `kind` field.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Case {
    /// A general n-DOF system given by its matrices (seed Eq. 8, 14).
    General(general::GeneralCase),
    /// A rigid block on soil (seed Eqs. 1–5, Appendix 1).
    Block(block::BlockCase),
    /// A rigid block on piles (seed Eq. 6, Appendix 2); boxed, being twice the size of the others.
    Piles(Box<piles::PileCase>),
}

/// Parse a case from JSON text, with errors that name the field.
///
/// JSON syntax errors give their line and column; a key given twice in one object is an error
/// naming it ([`messages::document`]). Everything else names the dotted path of the
/// offending field (e.g. `stiffness[2][1]`, `loads[0].law.table.period_s`): the `kind` tag is read
/// first, then the kind's own fields by [`read`].
pub fn parse_case(json: &str) -> Result<Case, InputProblem> {
    case_from_value(&messages::document(json)?)
}

/// [`parse_case`] for a case already parsed as JSON (the page keeps its document as a value):
/// the same checks and messages, without writing it out and reading it back first.
pub fn case_from_value(value: &serde_json::Value) -> Result<Case, InputProblem> {
    use serde_json::Value;
    let Value::Object(case) = value else {
        return Err(InputProblem::new(
            "(case)",
            "a case must be a JSON object {\"kind\": ..., ...}",
        ));
    };
    if let Some(problem) = messages::positional_object(value) {
        return Err(problem);
    }
    let kind = match case.get("kind") {
        Some(Value::String(k)) => k,
        Some(_) => {
            return Err(InputProblem::new(
                "kind",
                "must be one of \"general\", \"block\" or \"piles\" (text in double quotes)",
            ))
        }
        None => {
            return Err(InputProblem::new(
                "kind",
                "is missing: every case says its kind (general, block or piles)",
            ))
        }
    };
    let mut read = match kind.as_str() {
        "general" => read::general_case(value).map(Case::General),
        "block" => read::block_case(value).map(Case::Block),
        "piles" => read::pile_case(value).map(|c| Case::Piles(Box::new(c))),
        other => Err(InputProblem::new(
            "kind",
            format!(
                "unknown kind `{}`: expected general, block or piles",
                crate::error::clip(other)
            ),
        )),
    };
    if let Ok(c) = &mut read {
        let slot = match c {
            Case::General(c) => &mut c.checks,
            Case::Block(c) => &mut c.checks,
            Case::Piles(c) => &mut c.checks,
        };
        *slot = case.get("checks").cloned();
    }
    read
}

impl Case {
    /// The case's name.
    pub fn name(&self) -> &str {
        match self {
            Case::General(c) => &c.name,
            Case::Block(c) => &c.name,
            Case::Piles(c) => &c.name,
        }
    }

    /// Its design checks' settings (the defaults when the case has none), or their problems.
    pub fn checks(&self) -> Result<checks::ChecksSpec, Vec<InputProblem>> {
        let v = match self {
            Case::General(c) => &c.checks,
            Case::Block(c) => &c.checks,
            Case::Piles(c) => &c.checks,
        };
        checks::read(
            v.as_ref(),
            matches!(self, Case::Piles(_)),
            !matches!(self, Case::General(_)),
        )
    }

    /// Its machines, to set one's speed (the speed sweep's points).
    pub fn machines_mut(&mut self) -> &mut Vec<machines::MachineSpec> {
        match self {
            Case::General(c) => &mut c.machines,
            Case::Block(c) => &mut c.machines,
            Case::Piles(c) => &mut c.machines,
        }
    }

    /// Check every field, or list every problem at once: [`validate`].
    pub fn validate(&self) -> Result<ValidCase, Vec<InputProblem>> {
        validate(self)
    }
}

/// A case that passed validation: its model in SI, ready to assemble ([`crate::assemble`]).
#[derive(Clone, Debug, PartialEq)]
pub enum ValidCase {
    /// A general n-DOF system.
    General(general::ValidGeneral),
    /// A rigid block on soil.
    Block(block::ValidBlock),
    /// A rigid block on piles.
    Piles(piles::ValidPiles),
}

/// The case the JSON document `doc` holds, read ([`case_from_value`]) and validated
/// ([`validate`]): the first problem of the format, or every problem of the rules.
pub fn valid_from_value(doc: &serde_json::Value) -> Result<ValidCase, Vec<InputProblem>> {
    validate(&case_from_value(doc).map_err(|p| vec![p])?)
}

/// Check every field of `case` and build its model in SI, or list every problem at once, each
/// naming its field. A page edit or a CLI command validates its case once, here.
pub fn validate(case: &Case) -> Result<ValidCase, Vec<InputProblem>> {
    let mut problems = case.checks().err().unwrap_or_default();
    let valid = match case {
        Case::General(c) => c.validate().map(ValidCase::General),
        Case::Block(c) => c.validate().map(ValidCase::Block),
        Case::Piles(c) => c.validate().map(ValidCase::Piles),
    };
    match valid {
        Ok(v) if problems.is_empty() => Ok(v),
        Ok(_) => Err(problems),
        Err(mut p) => {
            p.append(&mut problems);
            Err(p)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::{json, Value};

    /// The seed's block case with `patch` applied at the JSON pointer `at`; `None` removes it.
    fn block_with(at: &str, patch: Option<Value>) -> String {
        preset_with("paper-block-1.5m", at, patch)
    }

    /// The preset `name` with `patch` applied at the JSON pointer `at`; `None` removes it.
    fn preset_with(name: &str, at: &str, patch: Option<Value>) -> String {
        let mut case: Value =
            serde_json::from_str(crate::presets::get(name).unwrap()).expect("preset is JSON");
        let (parent, key) = at.rsplit_once('/').unwrap();
        let parent = case.pointer_mut(parent).unwrap();
        match (parent, patch) {
            (Value::Object(m), Some(v)) => {
                m.insert(key.to_string(), v);
            }
            (Value::Object(m), None) => {
                m.remove(key);
            }
            (Value::Array(a), Some(v)) => a[key.parse::<usize>().unwrap()] = v,
            (Value::Array(a), None) => {
                a.remove(key.parse::<usize>().unwrap());
            }
            _ => unreachable!("patch inside a container"),
        }
        case.to_string()
    }

    #[test]
    fn every_kind_of_parse_error_names_its_field_in_words() {
        // (what, JSON pointer, patch, expected field, the message). Issue 12, failure 6: these
        // were serde's words ("invalid type: string \"deep\", expected f64", "data did not match
        // any variant of untagged enum PointRef", "trailing characters", ...).
        let table: [(&str, &str, Option<Value>, &str, &str); 14] = [
            ("wrong type", "/block/depth", Some(json!("deep")), "block.depth",
             "must be a number in m above 0, not the text \"deep\""),
            ("null in an array", "/block/top_centre/1", Some(Value::Null), "block.top_centre[1]",
             "must be a number in m, not null"),
            ("short array", "/units/0/position", Some(json!([0, 1])), "units[0].position",
             "has 2 entries: it must hold exactly 3"),
            ("long array", "/block/top_centre", Some(json!([0, 1, 2, 3])), "block.top_centre",
             "has more than 3 entries: it must hold exactly 3"),
            ("unknown field", "/soil/shear_modulus_mpa", Some(json!(49)), "soil.shear_modulus_mpa",
             "`shear_modulus_mpa` is not a field of soil (its fields are shear_modulus, poisson_ratio, density, inertia_axes, model, impedance, reference_frequency_hz, damping_ratio); check the spelling"),
            ("missing field", "/block/size_x", None, "block.size_x",
             "is missing: it must hold a number in m above 0"),
            ("no untagged variant", "/loads/0/point", Some(json!(7)), "loads[0].point",
             "must be the name of a unit or output point (text), or a position [x, y, z] in m"),
            ("unknown law", "/loads/1/law", Some(json!({"sawtooth": 1})), "loads[1].law",
             "`sawtooth` is not a time law: a law is one of constant, harmonics, table"),
            ("missing top-level field", "/soil", None, "soil",
             "is missing: it must hold an object {...} (Soil)"),
            ("choice of the wrong type", "/soil/inertia_axes", Some(json!(5)), "soil.inertia_axes",
             "must be one of \"combined_cg\", \"base\""),
            ("flag as text", "/neglect_products_of_inertia", Some(json!("yes")),
             "neglect_products_of_inertia", "must be true or false, not the text \"yes\""),
            ("object as a list", "/soil", Some(json!([5e7, 0.3, 1700])), "soil",
             "must be an object of named fields {\"name\": value, ...} (Soil), not a list of values"),
            ("table as a list", "/loads/0/law/table", Some(json!([1, 2, 3, 4, 5, 6])), "loads[0].law.table",
             "must be an object of named fields {\"name\": value, ...} (Table), not a list of values"),
            ("version not whole", "/version", Some(json!(1.5)), "version",
             "must be a whole number equal to 1, not 1.5"),
        ];
        for (what, at, patch, field, message) in table.into_iter().chain([
            (
                "unknown choice",
                "/soil/inertia_axes",
                Some(json!("middle")),
                "soil.inertia_axes",
                "`middle` is not one of the choices: it must be one of \"combined_cg\", \"base\"",
            ),
            (
                "unknown soil model",
                "/soil/model",
                Some(json!("kelvin")),
                "soil.model",
                "`kelvin` is not one of the choices: it must be one of \"richart_lysmer\", \"gazetas_1991\", \"pais_kausel_1988\", \"veletsos_verbic_1973\"",
            ),
            (
                "choice as an object",
                "/soil/inertia_axes",
                Some(json!({"a": 1})),
                "soil.inertia_axes",
                "must be one of \"combined_cg\", \"base\", not an object {...}",
            ),
        ]) {
            let problem = parse_case(&block_with(at, patch)).expect_err(what);
            assert_eq!(problem.field, field, "{what}: {problem}");
            assert_eq!(problem.message, message, "{what}");
        }
    }

    #[test]
    fn every_kind_of_parse_error_in_machines_names_its_field_in_words() {
        // (preset, JSON pointer, patch, expected field, the message): the fields of issue 15's
        // machines and of the loads that follow them (case/machines.rs).
        let table: [(&str, &str, Option<Value>, &str, &str); 13] = [
            ("two-machines", "/machines/0/rpm", Some(json!(1480)), "machines[0].rpm",
             "`rpm` is not a field of machines[0] (its fields are name, speed_rpm, running); check the spelling"),
            ("two-machines", "/machines/1/speed_rpm", None, "machines[1].speed_rpm",
             "is missing: it must hold a number in rpm above 0"),
            ("two-machines", "/machines/0/name", None, "machines[0].name",
             "is missing: it must hold text in double quotes"),
            ("two-machines", "/machines/0/speed_rpm", Some(json!("fast")), "machines[0].speed_rpm",
             "must be a number in rpm above 0, not the text \"fast\""),
            ("two-machines", "/machines/1/running", Some(json!("yes")), "machines[1].running",
             "must be true or false, not the text \"yes\""),
            ("two-machines", "/machines", Some(json!({"fan": 1480})), "machines",
             "must be a list of objects [{...}, ...] (Machines), not an object {...}"),
            ("two-machines", "/loads/0/machine", Some(json!(5)), "loads[0].machine",
             "must be text in double quotes, not 5"),
            ("two-machines", "/loads/0/law/harmonics/0/order", Some(json!("1x")),
             "loads[0].law.harmonics[0].order", "must be a number above 0, not the text \"1x\""),
            ("two-machines", "/loads/1/law/harmonics/0/unbalance_kg_m", Some(json!([0.02])),
             "loads[1].law.harmonics[0].unbalance_kg_m",
             "must be a number of at least 0, not a list [...]"),
            ("two-machines", "/loads/2/law/harmonics/1/rated_speed_rpm", Some(json!(true)),
             "loads[2].law.harmonics[1].rated_speed_rpm",
             "must be a number in rpm above 0, not true"),
            ("two-machines", "/loads/2/law/harmonics/0/ordr", Some(json!(1)),
             "loads[2].law.harmonics[0].ordr",
             "`ordr` is not a field of loads[2].law.harmonics[0] (its fields are omega_rad_s, freq_hz, cos, sin, amplitude, phase_rad, unit, order, unbalance_kg_m, rated_speed_rpm); check the spelling"),
            ("two-machines", "/machine", Some(json!([])), "machine",
             "`machine` is not a field of the case (its fields are version, name, description, units, block, soil, neglect_products_of_inertia, loads, points, machines); check the spelling"),
            ("paper-piles", "/machines", Some(json!([{"name": "fan"}])), "machines[0].speed_rpm",
             "is missing: it must hold a number in rpm above 0"),
        ];
        for (preset, at, patch, field, message) in table {
            let problem = parse_case(&preset_with(preset, at, patch)).expect_err(at);
            assert_eq!(problem.field, field, "{preset} {at}: {problem}");
            assert_eq!(problem.message, message, "{preset} {at}");
        }
        // A general case's machines are read as a block's.
        let general = crate::presets::names()
            .into_iter()
            .find(|n| preset_with(n, "/x", None).contains("\"kind\":\"general\""))
            .expect("a general preset");
        let problem = parse_case(&preset_with(
            general,
            "/machines",
            Some(json!([{"speed_rpm": 60}])),
        ))
        .unwrap_err();
        assert_eq!(problem.field, "machines[0].name", "{problem}");
    }

    #[test]
    fn a_machine_runs_unless_it_says_not_and_a_load_follows_no_machine_unless_it_names_one() {
        let without = preset_with("two-machines", "/machines/0/running", None);
        let Ok(Case::Block(c)) = parse_case(&without) else {
            panic!("reads")
        };
        assert!(c.machines[0].running);
        let off = preset_with("two-machines", "/machines/0/running", Some(json!(false)));
        let Ok(Case::Block(c)) = parse_case(&off) else {
            panic!("reads")
        };
        assert!(!c.machines[0].running && c.machines[1].running);
        assert_eq!(c.loads[0].machine.as_deref(), Some("fan"));
        for patch in [None, Some(Value::Null)] {
            let Ok(Case::Block(c)) =
                parse_case(&preset_with("two-machines", "/loads/0/machine", patch))
            else {
                panic!("reads")
            };
            assert_eq!(c.loads[0].machine, None);
        }
        // Without machines the key is left out when written, as it was read.
        let Ok(case) = parse_case(crate::presets::get("paper-block-1.5m").unwrap()) else {
            panic!("reads")
        };
        assert!(serde_json::to_value(&case)
            .unwrap()
            .get("machines")
            .is_none());
        // A case written out reads back the same, machines and all.
        let case = parse_case(crate::presets::get("two-machines").unwrap()).unwrap();
        let written = serde_json::to_string(&case).unwrap();
        assert_eq!(parse_case(&written).unwrap(), case);
    }

    #[test]
    fn a_key_given_twice_is_an_error_naming_it() {
        // Issue 12, failure 7: serde_json's Value kept the last of two equal keys silently.
        let text = block_with("/soil/density", Some(json!(1700))).replacen(
            "\"density\":1700",
            "\"density\":1800,\"density\":1700",
            1,
        );
        assert!(text.contains("\"density\":1800,\"density\":1700"), "{text}");
        let problem = parse_case(&text).unwrap_err();
        assert_eq!(problem.field, "soil.density");
        assert!(problem.message.contains("given twice"), "{problem}");
        let problem = parse_case(r#"{"kind": "block", "kind": "piles"}"#).unwrap_err();
        assert_eq!(problem.field, "kind");
        let problem = parse_case(r#"{"loads": [{"a": 1, "a": 2}]}"#).unwrap_err();
        assert_eq!(problem.field, "loads[0].a");
        let problem =
            parse_case(r#"{"x": [[], {"b": "{[,\"", "c": [1, {"d": 1, "d": 2}]}]}"#).unwrap_err();
        assert_eq!(problem.field, "x[1].c[1].d");
        let problem = parse_case(r#"{"kind": "block", "\u006bind": "block"}"#).unwrap_err();
        assert_eq!(problem.field, "(case)");
        assert!(problem.message.contains("given twice"), "{problem}");
        // The same key in two objects is no duplicate.
        let problem = parse_case(r#"{"a": {"k": 1}, "b": {"k": 1}}"#).unwrap_err();
        assert_eq!(problem.field, "kind");
    }

    #[test]
    fn syntax_errors_give_the_position_and_say_what_is_wrong_in_words() {
        for (text, at, words) in [
            (
                r#"{"kind": }"#,
                "line 1 column 10",
                "a value was expected here",
            ),
            (
                r#"{"kind": "block"} x"#,
                "line 1 column 19",
                "more text after the end",
            ),
            (
                r#"{"kind": "block""#,
                "line 1 column 16",
                "the text ends before",
            ),
            (
                r#"{"a": 1e400}"#,
                "line 1 column 11",
                "beyond what a 64-bit float holds",
            ),
            ("{\"a\": [1,]}", "line 1 column 10", "trailing comma"),
        ] {
            let problem = parse_case(text).unwrap_err();
            assert_eq!(problem.field, at, "{text}");
            assert!(problem.message.contains(words), "{text}: {problem}");
        }
    }
}
