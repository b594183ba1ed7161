//! Edits that reshape the case document: a general system resized, a pile grid written out as a
//! layout, the block's mass or centre given directly or from its dimensions, drafts under rows
//! that moved, an imported file read completely, the case written out for people.

use super::{App, BlockInput};
use crate::json_path;
use plinth_solver::case::block::BlockSpec;
use plinth_solver::case::piles::GridSpec;
use plinth_solver::case::{messages, valid_from_value};
use plinth_solver::error::joined;
use serde_json::Value;

/// The piles' soil layers (the layered profile's).
const SOIL_LAYERS: &str = "piles.soil_layers";

/// A choice set to `value` at `path` ("none" for the input of the checks' range takes the range
/// out). The layered soil profile chosen in a case without layers
/// gets its first one, the solver's new layer (the soil below, as deep as the piles are long,
/// so nothing changes until it is edited), for the form to show the table of layers at once.
pub fn set_choice(doc: &mut Value, path: &str, value: Value) {
    if path == crate::form::RANGE_PATH && value == "" {
        // "none": the case without the range.
        remove_field(doc, "checks.range");
        return;
    }
    let layered = path == "piles.soil_profile" && value == "layered";
    json_path::set(doc, path, value);
    let empty = json_path::get(doc, SOIL_LAYERS)
        .and_then(Value::as_array)
        .is_none_or(Vec::is_empty);
    if layered && empty {
        if let Some(layer) = plinth_solver::case::entries::new_entry(doc, SOIL_LAYERS) {
            json_path::set(doc, SOIL_LAYERS, Value::Array(vec![layer]));
        }
    }
}

/// Largest DOF count the page's matrix editor offers (3 matrices of n × n fields).
pub const MAX_GENERAL_DOFS: usize = 30;

/// A general system resized to `text` DOFs: M, C and K keep their top-left entries; each new DOF
/// gets the last diagonal entry of each matrix on its diagonal (so a well-posed system stays well
/// posed) and zeros elsewhere, and a name `x{k}`. Loads are kept as they are; one on a removed DOF
/// is then reported by the solver, naming the load.
pub fn resize_general(doc: &Value, text: &str) -> Result<Value, String> {
    let n: usize = text
        .trim()
        .parse()
        .ok()
        .filter(|n| (1..=MAX_GENERAL_DOFS).contains(n))
        .ok_or_else(|| {
            format!(
                "number of DOFs: `{}` is not a whole number from 1 to {MAX_GENERAL_DOFS}",
                text.trim()
            )
        })?;
    if doc.get("kind").and_then(Value::as_str) != Some("general") {
        return Err("only a general system's DOFs can be changed; a block always has six".into());
    }
    let mut doc = doc.clone();
    for key in ["mass", "damping", "stiffness"] {
        let old: Vec<Vec<Value>> = doc
            .get(key)
            .and_then(Value::as_array)
            .map(|rows| {
                rows.iter()
                    .map(|r| r.as_array().cloned().unwrap_or_default())
                    .collect()
            })
            .unwrap_or_default();
        let last_diag = old
            .len()
            .checked_sub(1)
            .and_then(|i| old[i].get(i).cloned())
            .unwrap_or(Value::from(if key == "damping" { 0.0 } else { 1.0 }));
        let resized: Vec<Value> = (0..n)
            .map(|i| {
                Value::Array(
                    (0..n)
                        .map(|j| match old.get(i).and_then(|r| r.get(j)) {
                            Some(v) if i < old.len() && j < old.len() => v.clone(),
                            _ if i == j => last_diag.clone(),
                            _ => Value::from(0.0),
                        })
                        .collect(),
                )
            })
            .collect();
        doc[key] = Value::Array(resized);
    }
    let mut names: Vec<Value> = doc
        .get("dof_names")
        .and_then(Value::as_array)
        .cloned()
        .unwrap_or_default();
    names.truncate(n);
    while names.len() < n {
        let mut k = names.len() + 1;
        while names.iter().any(|v| v.as_str() == Some(&format!("x{k}"))) {
            k += 1;
        }
        names.push(Value::String(format!("x{k}")));
    }
    doc["dof_names"] = Value::Array(names);
    Ok(doc)
}

/// Pile heads of a rows × columns grid centred on the layout origin, row by row (m): the
/// solver's grid ([`GridSpec::positions`], with its limits), written out as a layout.
pub(super) fn pile_grid(
    rows: &str,
    columns: &str,
    spacing_x: &str,
    spacing_y: &str,
) -> Result<Value, String> {
    // Each text read on its own, so that every problem is said at once: a text that is not a
    // number is named here, the solver's rules name the rest.
    let mut problems: Vec<String> = Vec::new();
    let mut count = |text: &str, what: &str| -> u32 {
        match crate::units::parse_number(text) {
            Ok(v) if v >= 0.0 && v.fract() == 0.0 && v <= f64::from(u32::MAX) => v as u32,
            Ok(v) => {
                problems.push(format!("{what} must be a whole number (got {v})"));
                1
            }
            Err(e) => {
                problems.push(format!("{what} {e}"));
                1
            }
        }
    };
    let (rows, columns) = (count(rows, "rows"), count(columns, "columns"));
    let mut spacing = |text: &str, what: &str| -> f64 {
        crate::units::parse_number(text).unwrap_or_else(|e| {
            problems.push(format!("{what} {e}"));
            1.0
        })
    };
    let (spacing_x, spacing_y) = (
        spacing(spacing_x, "spacing along x"),
        spacing(spacing_y, "spacing along y"),
    );
    let grid = GridSpec {
        rows,
        columns,
        spacing_x,
        spacing_y,
        centre: [0.0, 0.0],
    };
    let mut rules = Vec::new();
    let positions = grid.positions(&mut rules);
    let words = |field: &str| match field {
        "piles.grid.rows" => "rows",
        "piles.grid.columns" => "columns",
        "piles.grid.spacing_x" => "spacing along x",
        "piles.grid.spacing_y" => "spacing along y",
        _ => "the grid",
    };
    problems.extend(
        rules
            .iter()
            .map(|p| format!("{}: {}", words(&p.field), p.message)),
    );
    if !problems.is_empty() {
        return Err(joined(&problems, "; "));
    }
    Ok(Value::Array(
        positions
            .into_iter()
            .map(|position| serde_json::json!({ "position": position }))
            .collect(),
    ))
}

/// The case with the block's mass (or centre) given directly, or following its dimensions, the
/// block staying as it is (the solver's conversions, `case::block_derived`).
pub(super) fn block_given(doc: &Value, what: BlockInput, directly: bool) -> Result<Value, String> {
    let block: BlockSpec = doc
        .get("block")
        .and_then(|b| plinth_solver::case::read::block(b, "block").ok())
        .ok_or("correct the block's fields first: its mass and centre can then be switched")?;
    let switched = match (what, directly) {
        (BlockInput::Mass, true) => block.with_mass_given(),
        (BlockInput::Mass, false) => block.with_mass_from_density(),
        (BlockInput::Centre, true) => block.with_centre_given(),
        (BlockInput::Centre, false) => block.with_centre_from_top(),
    };
    if !(switched.mass_kg().is_finite() && switched.centre_m().iter().all(|v| v.is_finite())) {
        return Err(
            "correct the block's dimensions first: they give no finite mass or centre".into(),
        );
    }
    // The block's other fields stay as written; only these four change.
    let mut doc = doc.clone();
    if let Some(b) = doc.get_mut("block").and_then(Value::as_object_mut) {
        let mut put = |key: &str, v: Option<Value>| match v {
            Some(v) => {
                b.insert(key.into(), v);
            }
            None => {
                remove_key(b, key);
            }
        };
        put("mass", switched.mass.map(Value::from));
        put("density", switched.density.map(Value::from));
        put("centre", switched.centre.map(|c| serde_json::json!(c)));
        put(
            "top_centre",
            switched.top_centre.map(|c| serde_json::json!(c)),
        );
    }
    Ok(doc)
}

/// A pile row added to `piles.layout` goes where no pile is (the solver's
/// [`free_head_position`](plinth_solver::case::piles::free_head_position)), in the layout's own
/// coordinates (about the combined C.G. `cg` when the layout says so), and is named `pile N`
/// when the layout names its piles. Issue 18, point 13: a copy of the last row was at once an
/// error (two piles at one head).
pub(super) fn place_new_pile(doc: &Value, row: &mut Value, cg: Option<[f64; 3]>) {
    let Some(block) = doc
        .get("block")
        .and_then(|b| plinth_solver::case::read::block(b, "block").ok())
    else {
        return;
    };
    let piles = doc.get("piles");
    let origin = match piles
        .and_then(|p| p.get("layout_origin"))
        .and_then(Value::as_str)
    {
        Some("combined_cg") => cg.map_or([0.0, 0.0], |c| [c[0], c[1]]),
        _ => [0.0, 0.0],
    };
    let layout = piles
        .and_then(|p| p.get("layout"))
        .and_then(Value::as_array)
        .cloned()
        .unwrap_or_default();
    let xy = |v: &Value| -> Option<[f64; 2]> {
        let p = v.get("position")?.as_array()?;
        Some([p.first()?.as_f64()?, p.get(1)?.as_f64()?])
    };
    let heads: Vec<[f64; 2]> = layout.iter().filter_map(xy).collect();
    let radius = row
        .get("radius")
        .or_else(|| piles?.get("properties")?.get("radius"))
        .and_then(Value::as_f64)
        .unwrap_or(0.0);
    let at = plinth_solver::case::piles::free_head_position(&block, origin, &heads, radius);
    if let Some(obj) = row.as_object_mut() {
        obj.insert("position".into(), serde_json::json!(at));
        if obj.contains_key("name") {
            obj.insert(
                "name".into(),
                Value::String(format!("pile {}", layout.len() + 1)),
            );
        }
    }
}

/// Whether `path` is the name of a unit or an output point (`units[i].name`, `points[i].name`).
fn names_a_unit_or_point(path: &str) -> bool {
    use crate::json_path::Step;
    match crate::json_path::parse(path).as_deref() {
        Some([Step::Key(list), Step::Index(_), Step::Key(name)]) => {
            (list == "units" || list == "points") && name == "name"
        }
        _ => false,
    }
}

/// Whether `path` lies inside the block (`block.…`).
pub(super) fn in_block(path: &str) -> bool {
    let steps = crate::json_path::parse(path);
    matches!(steps.as_deref(), Some([crate::json_path::Step::Key(k), _, ..]) if k == "block")
}

/// A unit, output point or DOF renamed: the loads that named it follow (issue 18, point 13).
/// `path` is the edited field, `old` its value before the edit. Returns the fields that changed.
pub(super) fn carry_rename(doc: &mut Value, path: &str, old: Option<&Value>) -> Vec<String> {
    let renamed: Vec<(String, String)> = if path == "dof_names" {
        let names = |v: Option<&Value>| -> Vec<String> {
            v.and_then(Value::as_array)
                .map(|a| {
                    a.iter()
                        .filter_map(|n| n.as_str().map(str::to_string))
                        .collect()
                })
                .unwrap_or_default()
        };
        let (before, after) = (names(old), names(doc.get("dof_names")));
        if before.len() != after.len() {
            return Vec::new(); // a DOF added or removed, not renamed
        }
        before
            .into_iter()
            .zip(after)
            .filter(|(a, b)| a != b)
            .collect()
    } else if names_a_unit_or_point(path) {
        match (
            old.and_then(Value::as_str),
            crate::json_path::get(doc, path).and_then(Value::as_str),
        ) {
            (Some(a), Some(b)) if a != b => vec![(a.to_string(), b.to_string())],
            _ => return Vec::new(),
        }
    } else {
        return Vec::new();
    };
    let key = if path == "dof_names" { "dof" } else { "point" };
    let Some(loads) = doc.get_mut("loads").and_then(Value::as_array_mut) else {
        return Vec::new();
    };
    let mut changed = Vec::new();
    for (i, load) in loads.iter_mut().enumerate() {
        if let Some(Value::String(name)) = load.get_mut(key) {
            if let Some((_, new)) = renamed.iter().find(|(old, _)| old == name) {
                *name = new.clone();
                changed.push(format!("loads[{i}].{key}"));
            }
        }
    }
    changed
}

/// Drafts and problems under a list whose rows moved no longer belong to their paths.
pub(super) fn clear_under(app: &mut App, path: &str) {
    let prefix = format!("{path}[");
    app.drafts.retain(|p, _| !p.starts_with(&prefix));
    app.field_problems.retain(|p, _| !p.starts_with(&prefix));
}

/// An imported file's case, read completely by the solver before anything is replaced: JSON read
/// strictly (a key given twice is named), the case's shape (`kind`, every field and its type),
/// then every rule. Otherwise what is wrong, each problem naming its field (at most 5 said).
pub(super) fn checked_import(text: &str) -> Result<Value, String> {
    let doc = messages::document(text).map_err(|problem| {
        format!(
            "the imported file is not a readable JSON case ({problem}); the current case is kept"
        )
    })?;
    let Err(problems) = valid_from_value(&doc) else {
        return Ok(doc);
    };
    let mut said = String::from("the imported file was not loaded, the current case is kept: ");
    for (i, problem) in problems.iter().enumerate().take(5) {
        if i > 0 {
            said.push_str("; ");
        }
        said.push_str(&problem.to_string());
    }
    if problems.len() > 5 {
        said.push_str("; and more");
    }
    Err(said)
}

/// A field the case may leave out (`plinth_solver::case::schema::OPTIONAL_FIELDS`).
pub(super) fn optional(path: &str) -> bool {
    plinth_solver::case::schema::OPTIONAL_FIELDS.contains(&path)
}

/// The field at `path` (a key of an object) taken out of the case.
pub(super) fn remove_field(doc: &mut Value, path: &str) {
    use crate::json_path::{get, set, split_last, Step};
    let Some((group, Step::Key(key))) = split_last(path) else {
        return;
    };
    if let Some(Value::Object(map)) = get(doc, &group) {
        let mut map = map.clone();
        remove_key(&mut map, &key);
        set(doc, &group, Value::Object(map));
    }
}

/// `map` without `key`, and the value it held: the map rebuilt from its other entries rather
/// than `Map::remove`, whose B-tree rebalancing (merging and stealing between nodes) would be
/// the only removal from a JSON object in the page's WebAssembly (about 4.5 KB of code, 1.7 KB
/// gzipped, measured; BENCHMARKS.md, "Page size"). Objects here hold a handful of keys.
pub(super) fn remove_key(map: &mut serde_json::Map<String, Value>, key: &str) -> Option<Value> {
    let mut removed = None;
    for (k, v) in std::mem::take(map) {
        if k == key {
            removed = Some(v);
        } else {
            map.insert(k, v);
        }
    }
    removed
}

/// Compact JSON laid out as serde_json's pretty printer does (two spaces a level, one value a
/// line, `"key": value`), by hand: the pretty serializer would be a second copy of the
/// serializer in the page's wasm (about 2 KB).
pub(super) fn pretty(compact: &str) -> String {
    // JSON's brackets as byte strings: this lays out JSON text and reads no path (the tidy rule
    // against the page's own path syntax looks for bracket chars).
    const OPEN: &[u8] = b"{[";
    const CLOSE: &[u8] = b"}]";
    let bytes = compact.as_bytes();
    let mut out: Vec<u8> = Vec::with_capacity(bytes.len() * 2);
    let (mut depth, mut in_text, mut escaped) = (0usize, false, false);
    for (i, &c) in bytes.iter().enumerate() {
        let next = bytes.get(i + 1).copied().unwrap_or(0);
        if in_text {
            out.push(c);
            (in_text, escaped) = (escaped || c != b'"', !escaped && c == b'\\');
            continue;
        }
        // What goes before `c`, then after it: a line break at the level of what follows.
        let mut after = None;
        match c {
            b'"' => in_text = true,
            c if OPEN.contains(&c) && !CLOSE.contains(&next) => {
                depth += 1;
                after = Some(depth);
            }
            c if CLOSE.contains(&c) && !out.last().is_some_and(|l| OPEN.contains(l)) => {
                depth = depth.saturating_sub(1);
                out.push(b'\n');
                out.extend(std::iter::repeat_n(b' ', 2 * depth));
            }
            b',' => after = Some(depth),
            _ => {}
        }
        out.push(c);
        if c == b':' {
            out.push(b' ');
        }
        if let Some(level) = after {
            out.push(b'\n');
            out.extend(std::iter::repeat_n(b' ', 2 * level));
        }
    }
    String::from_utf8(out).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    /// Removing a key by rebuilding the map is `Map::remove`: the same map left and the same
    /// value returned, for a key first, in the middle, last, absent, and in an empty map.
    #[test]
    fn remove_key_is_maps_remove() {
        let doc = serde_json::json!({"a": 1, "inertia": [[1.0]], "mass": 2.5, "z": {"k": null}});
        let serde_json::Value::Object(full) = doc else {
            unreachable!()
        };
        for key in ["a", "inertia", "mass", "z", "absent"] {
            let (mut mine, mut theirs) = (full.clone(), full.clone());
            assert_eq!(
                super::remove_key(&mut mine, key),
                theirs.remove(key),
                "{key}"
            );
            assert_eq!(mine, theirs, "{key}");
        }
        let mut empty = serde_json::Map::new();
        assert_eq!(super::remove_key(&mut empty, "a"), None);
        assert!(empty.is_empty());
    }

    /// The hand-made layout is serde_json's pretty one, for every built-in case and for text
    /// holding the characters the layout acts on.
    #[test]
    fn pretty_is_serde_jsons_pretty_layout() {
        let mut docs: Vec<serde_json::Value> = crate::state::case_names()
            .iter()
            .map(|n| serde_json::from_str(crate::state::case_json(n).unwrap()).unwrap())
            .collect();
        docs.push(serde_json::json!({
            "a": "x: {[,]} \"quoted\" back\\slash\\", "b": [], "c": {}, "d": [1, {"e": null, "f": [[]]}],
            "g": "\\", "h": -1.5e-300
        }));
        for doc in docs {
            let want = serde_json::to_string_pretty(&doc).unwrap();
            assert_eq!(super::pretty(&crate::json_text::compact(&doc)), want);
        }
    }
}
