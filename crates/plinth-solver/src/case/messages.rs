//! Reading case text strictly, and every reading error in an engineer's words.
//!
//! serde and serde_json describe what they expected in Rust's terms (`f64`, `u32`, `struct
//! TableSpec`, `untagged enum PointRef`); [`problem`] rewrites each of their messages from the
//! field's entry in the [`super::schema`]: what the field must hold, in words and units. The text
//! of a case is read by [`document`], which refuses a key given twice in one object (serde_json's
//! `Value` keeps the last silently), and [`positional_object`] refuses an object written as a
//! list (serde's derive would read `"soil": [5e7, 0.3, 1700]` as its fields in order).

use super::path;
use super::schema::{self, Bound, Bounds, Kind, Quantity};
use crate::error::{clip, InputProblem};
use crate::limits::{MAX_CASE_DEPTH, MAX_CASE_TEXT_BYTES};
use serde_json::Value;

/// The JSON text of a case as a value, refusing duplicate keys; a syntax error names its line and
/// column and says what is wrong in words.
///
/// serde_json reads the value; [`duplicate_key`] then scans the text (one pass, no generic code:
/// the page's wasm carries this).
pub fn document(text: &str) -> Result<Value, InputProblem> {
    if text.len() > MAX_CASE_TEXT_BYTES {
        return Err(InputProblem::new(
            "(case)",
            format!(
                "the case text is larger than the {} MB a case may be (the largest tables and pile layouts the solver accepts take under 2 MB)",
                MAX_CASE_TEXT_BYTES / 1_000_000
            ),
        ));
    }
    let value: Value = serde_json::from_str(text).map_err(|e| {
        InputProblem::new(
            format!("line {} column {}", e.line(), e.column()),
            syntax_words(&e),
        )
    })?;
    if let Some(at) = too_deep(&value, 0, "") {
        return Err(InputProblem::new(
            at,
            format!(
                "is nested more than {MAX_CASE_DEPTH} levels deep; no field of a case is (the deepest, a table's value, is 5)"
            ),
        ));
    }
    let (keys, duplicate) = duplicate_key(text);
    match duplicate {
        Some(field) => Err(InputProblem::new(
            field,
            "is given twice in the same object: give each field once",
        )),
        // The same key written in two ways (`"a"` and `"\u0061"`): the value has fewer keys.
        None if keys != key_count(&value) => Err(InputProblem::new(
            "(case)",
            "a field is given twice in one object (written once with escapes): give each field once",
        )),
        None => Ok(value),
    }
}

/// The path of the first value below `v` (itself at `depth`, path `at`) nested deeper than
/// [`MAX_CASE_DEPTH`], if any: found before anything lays the case out by paths, whose cost
/// grows with depth times size (a 4 MB case nested 122 deep had taken 1.6 GB).
fn too_deep(v: &Value, depth: usize, at: &str) -> Option<String> {
    if depth > MAX_CASE_DEPTH {
        return Some(if at.is_empty() {
            "(case)".into()
        } else {
            at.to_string()
        });
    }
    match v {
        Value::Array(items) => items
            .iter()
            .enumerate()
            .filter(|(_, item)| item.is_array() || item.is_object() || depth == MAX_CASE_DEPTH)
            .find_map(|(i, item)| too_deep(item, depth + 1, &path::child_index(at, i))),
        Value::Object(map) => map
            .iter()
            .filter(|(_, item)| item.is_array() || item.is_object() || depth == MAX_CASE_DEPTH)
            .find_map(|(k, item)| too_deep(item, depth + 1, &path::child_key(at, k))),
        _ => None,
    }
}

/// How many object keys `v` holds, at every depth.
fn key_count(v: &Value) -> usize {
    match v {
        Value::Object(map) => map.len() + map.values().map(key_count).sum::<usize>(),
        Value::Array(items) => items.iter().map(key_count).sum(),
        _ => 0,
    }
}

/// One open container while scanning.
enum Open<'a> {
    /// An object: its keys so far (as written; the first 1 000 are compared), the last one.
    Object(Vec<&'a str>, &'a str),
    /// A list: the index of its current item.
    List(usize),
}

/// Scan valid JSON `text`: the number of object keys, and the path of the first key given twice
/// in one object (compared as written).
fn duplicate_key(text: &str) -> (usize, Option<String>) {
    let bytes = text.as_bytes();
    let mut open: Vec<Open<'_>> = Vec::new();
    let mut keys = 0;
    let mut i = 0;
    while let Some(&b) = bytes.get(i) {
        match b {
            b'"' => {
                let start = i + 1;
                i = start;
                while let Some(&c) = bytes.get(i) {
                    match c {
                        b'\\' => i += 2,
                        b'"' => break,
                        _ => i += 1,
                    }
                }
                let s = text.get(start..i).unwrap_or("");
                let mut j = i + 1;
                while bytes.get(j).is_some_and(|c| c.is_ascii_whitespace()) {
                    j += 1;
                }
                if bytes.get(j) == Some(&b':') {
                    if let Some(Open::Object(seen, last)) = open.last_mut() {
                        keys += 1;
                        *last = s;
                        // A linear search keeps the page's wasm small (no set type); objects
                        // of the format have at most a few dozen keys.
                        let duplicate = seen.contains(&s);
                        if seen.len() < 1000 {
                            seen.push(s);
                        }
                        if duplicate {
                            let mut at = String::new();
                            for o in &open {
                                at = match o {
                                    Open::Object(_, k) => path::child_key(&at, k),
                                    Open::List(n) => path::child_index(&at, *n),
                                };
                            }
                            return (keys, Some(at));
                        }
                    }
                }
            }
            b'{' => open.push(Open::Object(Vec::new(), "")),
            b'[' => open.push(Open::List(0)),
            b'}' | b']' => {
                open.pop();
            }
            b',' => {
                if let Some(Open::List(n)) = open.last_mut() {
                    *n += 1;
                }
            }
            _ => {}
        }
        i += 1;
    }
    (keys, None)
}

/// serde_json's syntax message in words, without its position.
fn syntax_words(e: &serde_json::Error) -> String {
    let full = e.to_string();
    let at = format!(" at line {} column {}", e.line(), e.column());
    let m = full.strip_suffix(&at).unwrap_or(&full);
    // The rest of serde_json's syntax messages are in words already ("expected `,` or `}`",
    // "key must be a string", "invalid number", "recursion limit exceeded").
    let words = match m {
        "expected value" => {
            "a value was expected here: a number, \"text\", true, false, null, a list [...] or an object {...}"
        }
        "trailing characters" => "there is more text after the end of the case",
        "number out of range" => "this number is beyond what a 64-bit float holds (magnitude at most about 1.8e308)",
        _ if m.starts_with("EOF while parsing") => {
            "the text ends before the case is complete (a value, `]` or `}` is missing)"
        }
        other => other,
    };
    words.to_string()
}

/// The first object of the case format written as a list (`"soil": [5e7, 0.3, 1700]`): a
/// problem naming it, or `None`. A field is an object when the schema has fields below it
/// (`soil.shear_modulus`) and no list items (`units[]`).
pub fn positional_object(doc: &Value) -> Option<InputProblem> {
    fn walk(v: &Value, at: &str, pattern: &str) -> Option<InputProblem> {
        match v {
            Value::Array(items) => {
                if !pattern.is_empty() && is_object(pattern) {
                    let what = schema::field(at).map_or("", |f| f.label);
                    return Some(InputProblem::new(
                        at,
                        format!(
                            "must be an object of named fields {{\"name\": value, ...}}{}, not a list of values",
                            if what.is_empty() { String::new() } else { format!(" ({what})") }
                        ),
                    ));
                }
                let below = format!("{pattern}[]");
                items
                    .iter()
                    .enumerate()
                    .filter(|(_, item)| item.is_array() || item.is_object())
                    .find_map(|(i, item)| walk(item, &path::child_index(at, i), &below))
            }
            Value::Object(map) => map
                .iter()
                .filter(|(_, item)| item.is_array() || item.is_object())
                .find_map(|(k, item)| {
                    walk(item, &path::child_key(at, k), &path::child_key(pattern, k))
                }),
            _ => None,
        }
    }
    walk(doc, "", "")
}

/// Whether the schema's `pattern` is an object: fields below it, no list items.
fn is_object(pattern: &str) -> bool {
    let fields = || super::schema::fields().map(|f| f.path);
    let dotted = format!("{pattern}.");
    let listed = format!("{pattern}[]");
    fields().any(|p| p.starts_with(&dotted)) && !fields().any(|p| p.starts_with(&listed))
}

/// A problem from serde's message `message` about the field at `field` (`(case)` for the whole
/// case), rewritten in words from the schema. (Written with few generic helpers: the page's wasm
/// carries it.)
pub fn problem(field: &str, message: &str) -> InputProblem {
    // serde quotes names in backticks: `name`, then the known ones.
    let ticked: Vec<&str> = message.split('`').skip(1).step_by(2).collect();
    let name = clip(ticked.first().copied().unwrap_or(""));
    let known = crate::error::joined(ticked.get(1..).unwrap_or(&[]), ", ");
    let parent = path::parent(field).unwrap_or("");
    let (at, words) = if message.starts_with("missing field") {
        let at = path::child_key(if field == "(case)" { "" } else { field }, &name);
        let words = format!("is missing: it must hold {}", hold(&at, ""));
        (at, words)
    } else if message.starts_with("unknown field") {
        let inside = if parent.is_empty() {
            "the case"
        } else {
            parent
        };
        let list = if known.is_empty() {
            "it has no fields".to_string()
        } else {
            format!("its fields are {known}")
        };
        (
            field.to_string(),
            format!("`{name}` is not a field of {inside} ({list}); check the spelling"),
        )
    } else if message.starts_with("unknown variant") && schema::field(field).is_none() {
        // An externally tagged enum (a load's law) or a choice written as an object reports the
        // object's key: the field is its parent.
        let words = if parent.ends_with(".law") {
            format!("`{name}` is not a time law: a law is one of {known}")
        } else {
            format!("must be {}, not an object {{...}}", hold(parent, ""))
        };
        (parent.to_string(), words)
    } else if message.starts_with("unknown variant") {
        (
            field.to_string(),
            format!(
                "`{name}` is not one of the choices: it must be {}",
                hold(field, "")
            ),
        )
    } else if message.starts_with("data did not match") || message == "expected value" {
        (field.to_string(), format!("must be {}", hold(field, "")))
    } else if let (true, Some((list, path::Step::Index(n)))) =
        (message == "trailing characters", path::split_last(field))
    {
        // A fixed-size list with an entry too many: serde stops at that entry.
        (
            list,
            format!("has more than {n} entries: it must hold exactly {n}"),
        )
    } else if let Some(rest) = message.strip_prefix("invalid length ") {
        let got = rest.split(',').next().unwrap_or("?");
        let want = rest.rsplit(' ').next().unwrap_or("");
        let want = if want.parse::<usize>().is_ok() {
            format!("exactly {want}")
        } else {
            "another number of entries".into()
        };
        (
            field.to_string(),
            format!("has {got} entries: it must hold {want}"),
        )
    } else if let Some((found, expected)) = message
        .strip_prefix("invalid type: ")
        .or_else(|| message.strip_prefix("invalid value: "))
        .and_then(|rest| {
            // The last ", expected " (a quoted value may hold one), found by the forward search
            // the page has anyway: `rsplit_once` cost it a reverse one (565 B).
            const SEP: &str = ", expected ";
            let (at, _) = rest.match_indices(SEP).last()?;
            Some((&rest[..at], &rest[at + SEP.len()..]))
        })
    {
        (
            field.to_string(),
            format!(
                "must be {}, not {}",
                hold(field, expected),
                found_words(found)
            ),
        )
    } else {
        (field.to_string(), message.to_string())
    };
    InputProblem::new(at, words)
}

/// What serde says it found, in words: `string "deep"` → the text "deep", `map` → an object.
fn found_words(found: &str) -> String {
    if let Some(text) = found.strip_prefix("string ") {
        return format!("the text {}", clip(text));
    }
    match found {
        "map" => "an object {...}".into(),
        "sequence" => "a list [...]".into(),
        "unit value" => "null".into(),
        // `floating point `2.5``, `integer `5``, `boolean `true``: the value itself.
        _ => found.split('`').nth(1).unwrap_or(found).into(),
    }
}

/// What the field at `path` must hold ([`must_hold`]), else in words from serde's `expected`.
fn hold(path: &str, expected: &str) -> String {
    must_hold(path).unwrap_or_else(|| {
        if expected == "f64" {
            "a number"
        } else if expected.contains("sequence") || expected.contains("array") {
            "a list [...]"
        } else {
            "a value of another form"
        }
        .into()
    })
}

/// What the field at `path` must hold, in words and units, from its schema entry; `None` for a
/// field the schema does not have.
pub fn must_hold(path: &str) -> Option<String> {
    let f = schema::field(path)?;
    let listed = format!("{}[]", f.path);
    let item = super::schema::fields().find(|e| e.path == listed);
    Some(match f.kind {
        Kind::Number(Quantity::Count) => format!("a whole number{}", bounds_words(f.bounds)),
        Kind::Number(q) => {
            let unit = si_unit(q);
            let unit = if unit.is_empty() {
                String::new()
            } else {
                format!(" in {unit}")
            };
            format!("a number{unit}{}", bounds_words(f.bounds))
        }
        // A load's point: a name or a position (an untagged enum: text or a list).
        Kind::Text if item.is_some() => {
            "the name of a unit or output point (text), or a position [x, y, z] in m".into()
        }
        Kind::Text => "text in double quotes".into(),
        Kind::Bool => "true or false".into(),
        Kind::Choice(choices) => {
            let mut s = String::from("one of ");
            for (i, c) in choices.iter().enumerate() {
                s.push_str(if i == 0 { "\"" } else { ", \"" });
                s.push_str(c.value);
                s.push('"');
            }
            s
        }
        Kind::Group => match item.map(|i| ((), i.kind)) {
            None if super::schema::fields().any(|e| e.path == format!("{listed}[]")) => {
                "a matrix: a list of rows, each a list of numbers".into()
            }
            None => format!("an object {{...}} ({})", f.label),
            Some((_, Kind::Number(q)))
                if f.path.ends_with("position") || f.path.ends_with("centre") =>
            {
                format!("three coordinates [x, y, z] in {}", si_unit(q))
            }
            Some((_, Kind::Number(_))) => "a list of numbers [...]".into(),
            Some((_, Kind::Text)) => "a list of texts [\"...\", ...]".into(),
            // (No `to_lowercase`: its Unicode tables cost the page's wasm 2.9 KB gzipped.)
            Some(_) => format!(
                "a list of objects [{{...}}, ...] ({}s)",
                item.map_or("", |i| i.label)
            ),
        },
    })
}

/// ` above 0`, ` from 0 to below 0.5`, or nothing.
fn bounds_words(bounds: Option<&Bounds>) -> String {
    let Some(b) = bounds else {
        return String::new();
    };
    let n = |b: &Bound| crate::number::short(b.value);
    match (&b.lower, &b.upper) {
        (Some(l), Some(u)) if l.value == u.value => format!(" equal to {}", n(l)),
        (Some(l), Some(u)) => format!(
            " from {}{} to {}{}",
            if l.inclusive { "" } else { "above " },
            n(l),
            if u.inclusive { "" } else { "below " },
            n(u)
        ),
        (Some(l), None) if l.inclusive => format!(" of at least {}", n(l)),
        (Some(l), None) => format!(" above {}", n(l)),
        (None, Some(u)) if u.inclusive => format!(" of at most {}", n(u)),
        (None, Some(u)) => format!(" below {}", n(u)),
        (None, None) => String::new(),
    }
}

/// The SI unit of an input quantity, as the case file holds it.
fn si_unit(q: Quantity) -> &'static str {
    use Quantity::*;
    match q {
        Length => "m",
        Mass => "kg",
        Inertia => "kg·m²",
        Modulus | Pressure => "Pa",
        Density => "kg/m³",
        Force => "N",
        Moment => "N·m",
        AngleDeg => "degrees",
        AngleRad => "rad",
        SpeedRpm => "rpm",
        Time => "s",
        OmegaRadS => "rad/s",
        Hz => "Hz",
        Stiffness => "N/m",
        RotationalStiffness => "N·m/rad",
        CouplingStiffness => "N/rad",
        Dashpot => "N·s/m",
        RotationalDashpot => "N·m·s/rad",
        CouplingDashpot => "N·s/rad",
        Velocity => "m/s",
        Ratio | Count | Plain => "",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_case_nested_too_deep_is_refused_at_its_first_deep_value() {
        // Issue 12's fuzzer: 122 levels (serde_json reads 128) with a long list inside had taken
        // 1.6 GB to explain; now the depth is refused before anything is laid out by paths.
        let deep = format!("{}1{}", "[".repeat(20), "]".repeat(20));
        let text = format!(r#"{{"kind": "block", "name": {deep}}}"#);
        let p = document(&text).expect_err("too deep");
        assert!(p.field.starts_with("name[0][0]"), "{p}");
        assert!(p.message.contains("more than 16 levels"), "{p}");
        let shallow = format!(
            r#"{{"kind": "block", "name": {}1{}}}"#,
            "[".repeat(15),
            "]".repeat(15)
        );
        assert!(document(&shallow).is_ok());
    }

    #[test]
    fn a_case_text_over_the_limit_is_refused_unread() {
        let text = format!("[{}]", "0,".repeat(MAX_CASE_TEXT_BYTES / 2) + "0");
        let p = document(&text).expect_err("too large");
        assert_eq!(p.field, "(case)");
        assert!(p.message.contains("larger than the 4 MB"), "{p}");
    }
}
