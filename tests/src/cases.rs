//! Cases for the tests: the built-in presets as cases or as JSON values to patch, patched values
//! parsed back into cases (through their JSON text, as a case file is read), and a dotted-path
//! edit. Every failure names the preset, the field or the problem.

use plinth_solver::case::block::BlockCase;
use plinth_solver::case::piles::PileCase;
use plinth_solver::case::{parse_case, Case};
use plinth_solver::presets;
use serde_json::Value;

/// The JSON text of the built-in preset `name`.
#[track_caller]
pub fn preset_text(name: &str) -> &'static str {
    match presets::get(name) {
        Some(text) => text,
        None => panic!("no preset `{name}`"),
    }
}

/// The preset `name`, parsed from its own text.
#[track_caller]
pub fn preset(name: &str) -> Case {
    match parse_case(preset_text(name)) {
        Ok(case) => case,
        Err(e) => panic!("preset `{name}`: {e}"),
    }
}

/// The preset `name` as a JSON value, to patch before [`parse`].
#[track_caller]
pub fn preset_json(name: &str) -> Value {
    match serde_json::from_str(preset_text(name)) {
        Ok(v) => v,
        Err(e) => panic!("preset `{name}`: {e}"),
    }
}

/// A case from its JSON value, written out and parsed as a case file is; panics with the
/// problem (which names the field).
#[track_caller]
pub fn parse(v: &Value) -> Case {
    match parse_case(&v.to_string()) {
        Ok(case) => case,
        Err(e) => panic!("{e}"),
    }
}

/// The block case inside `case` (panics for another kind).
#[track_caller]
pub fn into_block(case: Case) -> BlockCase {
    match case {
        Case::Block(b) => b,
        _ => panic!("not a block case"),
    }
}

/// The pile case inside `case` (panics for another kind).
#[track_caller]
pub fn into_piles(case: Case) -> PileCase {
    match case {
        Case::Piles(p) => *p,
        _ => panic!("not a pile case"),
    }
}

/// [`parse`] of a block case.
#[track_caller]
pub fn block_case(v: &Value) -> BlockCase {
    into_block(parse(v))
}

/// [`parse`] of a pile case.
#[track_caller]
pub fn pile_case(v: &Value) -> PileCase {
    into_piles(parse(v))
}

/// Set a dotted path (`soil.shear_modulus`) in a JSON value, as the CLI's `sweep` edits a case;
/// every key on the path must exist.
#[track_caller]
pub fn set_path(v: &mut Value, path: &str, new: Value) {
    use plinth_solver::case::path;
    assert!(path::get(v, path).is_some(), "no field {path}");
    path::set(v, path, new);
}

/// The seed's 1.5 m block on the soil model `model` with impedances `impedance` (`constant` or
/// `frequency_dependent`), with these loads (or the seed's).
pub fn block_on_model(model: &str, impedance: &str, loads: Option<Value>) -> Value {
    let mut v = preset_json("paper-block-1.5m");
    v["soil"]["model"] = Value::from(model);
    v["soil"]["impedance"] = Value::from(impedance);
    if let Some(l) = loads {
        v["loads"] = l;
    }
    v
}

/// Three harmonic loads on the engine at 5, 15 and 40 Hz (a0 from 0.18 to 1.5 on the seed's
/// soil).
pub fn three_harmonics() -> Value {
    serde_json::json!([
        {"direction": "fx", "law": {"harmonics": [{"freq_hz": 5, "amplitude": 2000}]}},
        {"direction": "fz", "law": {"harmonics": [{"freq_hz": 15, "amplitude": 3000, "phase_rad": 0.4}]}},
        {"direction": "my", "law": {"harmonics": [{"freq_hz": 40, "amplitude": 1500}]}}
    ])
}
