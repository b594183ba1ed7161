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
use crate::error::InputProblem;
use serde::de::{self, DeserializeSeed, MapAccess, SeqAccess, Visitor};
use serde_json::{Map, Value};
use std::cell::RefCell;
use std::fmt;

/// The JSON text of a case as a value, refusing duplicate keys; a syntax error names its line and
/// column and says what is wrong in words.
pub fn document(text: &str) -> Result<Value, InputProblem> {
    let duplicate = RefCell::new(None);
    let mut de = serde_json::Deserializer::from_str(text);
    let read = Strict {
        at: &At::Root,
        duplicate: &duplicate,
    }
    .deserialize(&mut de)
    .and_then(|v| de.end().map(|()| v));
    read.map_err(|e| {
        if let Some(field) = duplicate.into_inner() {
            return InputProblem::new(
                field,
                "is given twice in the same object: give each field once",
            );
        }
        InputProblem::new(
            format!("line {} column {}", e.line(), e.column()),
            syntax_words(&e),
        )
    })
}

/// Where the reader is, as a chain up to the root (the path is only written out for an error).
enum At<'a> {
    Root,
    Key(&'a At<'a>, &'a str),
    Index(&'a At<'a>, usize),
}

impl At<'_> {
    fn path(&self) -> String {
        match self {
            At::Root => String::new(),
            At::Key(up, k) => path::child_key(&up.path(), k),
            At::Index(up, i) => path::child_index(&up.path(), *i),
        }
    }
}

/// A JSON value read with its position, refusing duplicate keys.
struct Strict<'a> {
    at: &'a At<'a>,
    duplicate: &'a RefCell<Option<String>>,
}

impl<'de> DeserializeSeed<'de> for Strict<'_> {
    type Value = Value;
    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<Value, D::Error> {
        d.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for Strict<'_> {
    type Value = Value;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a JSON value")
    }
    fn visit_bool<E>(self, v: bool) -> Result<Value, E> {
        Ok(Value::Bool(v))
    }
    fn visit_i64<E>(self, v: i64) -> Result<Value, E> {
        Ok(Value::from(v))
    }
    fn visit_u64<E>(self, v: u64) -> Result<Value, E> {
        Ok(Value::from(v))
    }
    fn visit_f64<E>(self, v: f64) -> Result<Value, E> {
        Ok(Value::from(v))
    }
    fn visit_str<E>(self, v: &str) -> Result<Value, E> {
        Ok(Value::String(v.to_string()))
    }
    fn visit_string<E>(self, v: String) -> Result<Value, E> {
        Ok(Value::String(v))
    }
    fn visit_unit<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        let mut items = Vec::new();
        loop {
            let at = At::Index(self.at, items.len());
            let seed = Strict {
                at: &at,
                duplicate: self.duplicate,
            };
            match seq.next_element_seed(seed)? {
                Some(v) => items.push(v),
                None => return Ok(Value::Array(items)),
            }
        }
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        let mut object = Map::new();
        while let Some(key) = map.next_key::<String>()? {
            let at = At::Key(self.at, &key);
            if object.contains_key(&key) {
                *self.duplicate.borrow_mut() = Some(at.path());
                return Err(de::Error::custom("duplicate key"));
            }
            let value = map.next_value_seed(Strict {
                at: &at,
                duplicate: self.duplicate,
            })?;
            object.insert(key, value);
        }
        Ok(Value::Object(object))
    }
}

/// serde_json's syntax message in words, without its position.
fn syntax_words(e: &serde_json::Error) -> String {
    let full = e.to_string();
    let at = format!(" at line {} column {}", e.line(), e.column());
    let m = full.strip_suffix(&at).unwrap_or(&full);
    let words = match m {
        _ if m.starts_with("EOF while parsing") => {
            "the text ends before the case is complete (a value, `]` or `}` is missing)"
        }
        "expected value" => {
            "a value was expected here: a number, \"text\", true, false, null, a list [...] or an object {...}"
        }
        "expected ident" => "this is not a value: write true, false or null in lower case, and text in double quotes",
        "expected `,` or `]`" => "a `,` before the next item or the `]` that closes the list was expected here",
        "expected `,` or `}`" => "a `,` before the next field or the `}` that closes the object was expected here",
        "expected `:`" => "a `:` between the field's name and its value was expected here",
        "key must be a string" => "a field's name must be text in double quotes (\"name\")",
        "trailing characters" => "there is more text after the end of the case",
        "trailing comma" => "a `,` right before a closing bracket: remove it",
        "invalid number" => "this is not a number as JSON writes them (e.g. 12, -0.5, 4.9e7)",
        "number out of range" => {
            "this number is beyond what a 64-bit float holds (magnitude at most about 1.8e308)"
        }
        "recursion limit exceeded" => "the case is nested more than 128 levels deep",
        _ if m.contains("control character") => {
            "a line break or control character inside quoted text: write it as \\n or remove it"
        }
        _ if m.contains("escape") || m.contains("surrogate") || m.contains("unicode") => {
            "an invalid escape (a backslash sequence) inside quoted text"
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
    let fields = || schema::FIELDS.iter().map(|f| f.path);
    let dotted = format!("{pattern}.");
    let listed = format!("{pattern}[]");
    fields().any(|p| p.starts_with(&dotted)) && !fields().any(|p| p.starts_with(&listed))
}

/// A problem from serde's message `message` about the field at `field` (`(case)` for the whole
/// case), rewritten in words from the schema.
pub fn problem(field: &str, message: &str) -> InputProblem {
    let case_field = if field == "(case)" { "" } else { field };
    if let Some(name) = between(message, "missing field `", "`") {
        let at = path::child_key(case_field, name);
        let what = must_hold(&at).unwrap_or_else(|| "a value".to_string());
        return InputProblem::new(at, format!("is missing: it must hold {what}"));
    }
    if let Some(rest) = message.strip_prefix("unknown field `") {
        let name = rest.split('`').next().unwrap_or("");
        let known: Vec<&str> = rest.split('`').skip(2).step_by(2).collect();
        let parent = path::parent(field).unwrap_or("");
        let inside =
            schema::field(parent).map_or("the case".to_string(), |f| f.label.to_lowercase());
        let list = if known.is_empty() {
            "it has no fields".to_string()
        } else {
            format!("its fields are {}", known.join(", "))
        };
        return InputProblem::new(
            field,
            format!("`{name}` is not a field of {inside} ({list}); check the spelling"),
        );
    }
    if let Some(rest) = message.strip_prefix("unknown variant `") {
        let name = rest.split('`').next().unwrap_or("");
        let known: Vec<&str> = rest.split('`').skip(2).step_by(2).collect();
        let parent = path::parent(field).unwrap_or("");
        // An externally tagged enum (a load's law) reports the key, a unit enum its own field.
        if schema::field(field).is_none()
            && schema::field(parent).is_some_and(|f| f.path.ends_with(".law"))
        {
            return InputProblem::new(
                parent,
                format!(
                    "`{name}` is not a time law: a law is one of {}",
                    known.join(", ")
                ),
            );
        }
        // A choice given as an object (`{"a": 1}`) reports its key: the field is its parent.
        let at = if schema::field(field).is_none()
            && schema::field(parent).is_some_and(|f| !f.choices().is_empty())
        {
            parent
        } else {
            field
        };
        let what = must_hold(at).unwrap_or_else(|| format!("one of {}", known.join(", ")));
        if at != field {
            return InputProblem::new(at, format!("must be {what}, not an object {{...}}"));
        }
        return InputProblem::new(
            at,
            format!("`{name}` is not one of the choices: it must be {what}"),
        );
    }
    if message.starts_with("data did not match any variant") {
        let what = if field.ends_with(".point")
            || schema::field(field).is_some_and(|f| f.path == "loads[].point")
        {
            "the name of a unit or output point (text), or a position [x, y, z] in m".to_string()
        } else {
            must_hold(field).unwrap_or_else(|| "one of the forms this field takes".to_string())
        };
        return InputProblem::new(field, format!("must be {what}"));
    }
    if message == "expected value" {
        // A value of the wrong form where an enumeration's text was expected.
        let what = must_hold(field).unwrap_or_else(|| "a value of another form".to_string());
        return InputProblem::new(field, format!("must be {what}"));
    }
    if message == "trailing characters" {
        // A fixed-size list with an entry too many: the error is at that entry.
        if let Some((list, path::Step::Index(n))) = path::split_last(field) {
            return InputProblem::new(
                list,
                format!("has more than {n} entries: it must hold exactly {n}"),
            );
        }
    }
    if let Some(rest) = message.strip_prefix("invalid length ") {
        let got = rest.split(',').next().unwrap_or("?");
        let want = between(rest, "length ", " ")
            .or_else(|| rest.rsplit("length ").next())
            .unwrap_or("")
            .trim();
        let want = if want.chars().all(|c| c.is_ascii_digit()) && !want.is_empty() {
            format!("exactly {want}")
        } else {
            "a different number of".to_string()
        };
        return InputProblem::new(field, format!("has {got} entries: it must hold {want}"));
    }
    for prefix in ["invalid type: ", "invalid value: "] {
        if let Some(rest) = message.strip_prefix(prefix) {
            let found = rest.rsplit_once(", expected ").map_or(rest, |(f, _)| f);
            let expected = rest.rsplit_once(", expected ").map_or("", |(_, e)| e);
            let what = must_hold(field).unwrap_or_else(|| rust_words(expected).to_string());
            return InputProblem::new(field, format!("must be {what}, not {}", found_words(found)));
        }
    }
    InputProblem::new(field, message.to_string())
}

/// The text between `start` and the next `end` in `s`.
fn between<'a>(s: &'a str, start: &str, end: &str) -> Option<&'a str> {
    let from = s.find(start)? + start.len();
    let len = s[from..].find(end)?;
    Some(&s[from..from + len])
}

/// What serde says it found, in words: `string "deep"` → the text "deep", `map` → an object.
fn found_words(found: &str) -> String {
    let quoted = |s: &str| s.split('`').nth(1).unwrap_or(s).to_string();
    match found {
        "null" => "null".into(),
        "map" => "an object {...}".into(),
        "sequence" => "a list [...]".into(),
        "unit value" => "null".into(),
        _ if found.starts_with("string ") => format!("the text {}", &found["string ".len()..]),
        _ if found.starts_with("floating point ") || found.starts_with("integer ") => quoted(found),
        _ if found.starts_with("boolean ") => quoted(found),
        other => other.into(),
    }
}

/// serde's Rust words for what it expected, for a field the schema does not describe.
fn rust_words(expected: &str) -> &'static str {
    match expected {
        "f64" | "f32" => "a number",
        e if e.starts_with('u') || e.starts_with('i') && e.len() <= 5 => "a whole number",
        "a string" => "text in double quotes",
        "a boolean" => "true or false",
        e if e.contains("sequence") || e.contains("array") || e.contains("tuple") => "a list [...]",
        e if e.contains("struct") || e.contains("map") => "an object {...}",
        _ => "a value of another form",
    }
}

/// What the field at `path` must hold, in words and units, from its schema entry; `None` for a
/// field the schema does not have.
pub fn must_hold(path: &str) -> Option<String> {
    let f = schema::field(path)?;
    Some(match f.kind {
        Kind::Number(Quantity::Count) => {
            format!("a whole number{}", bounds_words(f.bounds))
        }
        Kind::Number(q) => {
            let unit = si_unit(q);
            let unit = if unit.is_empty() {
                String::new()
            } else {
                format!(" in {unit}")
            };
            format!("a number{unit}{}", bounds_words(f.bounds))
        }
        Kind::Text => "text in double quotes".into(),
        Kind::Bool => "true or false".into(),
        Kind::Choice(choices) => format!(
            "one of {}",
            choices
                .iter()
                .map(|c| format!("\"{}\"", c.value))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        Kind::Group => {
            let listed = format!("{}[]", f.path);
            if schema::FIELDS
                .iter()
                .any(|e| e.path == format!("{listed}[]"))
            {
                "a matrix: a list of rows, each a list of numbers".into()
            } else if let Some(item) = schema::FIELDS.iter().find(|e| e.path == listed) {
                match item.kind {
                    Kind::Number(q)
                        if f.path.ends_with("position") || f.path.ends_with("centre") =>
                    {
                        format!("three coordinates [x, y, z] in {}", si_unit(q))
                    }
                    Kind::Number(_) => "a list of numbers [...]".into(),
                    Kind::Text => "a list of texts [\"...\", ...]".into(),
                    _ => format!(
                        "a list of {} objects [{{...}}, ...]",
                        item.label.to_lowercase()
                    ),
                }
            } else {
                format!("an object {{...}} ({})", f.label)
            }
        }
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
        Modulus => "Pa",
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
