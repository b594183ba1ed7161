//! The form: which fields a case has, their labels, units, help, and parsing/formatting (pure).
//!
//! The form is derived from the case JSON itself, so every field of every case kind is editable:
//! objects become groups, lists of flat records become tables with add/remove/move, lists of
//! numbers become pasteable tables, lists of lists become matrices. Labels, quantities, help and
//! the choices of every enumeration come from the case format's field schema
//! ([`plinth_solver::case::schema`]); a field it does not have (which the solver refuses as
//! unknown) keeps its key as its label and is a plain number without a unit.

use crate::json_path::{self, Step};
use crate::units::{format_number, parse_number, DisplayUnits, Quantity, UnitSystem};
use plinth_solver::case::entries::new_entry;
use plinth_solver::case::law::CLOSING_WITHOUT_STEP_REL_TOL;
use plinth_solver::case::schema::{self, Choice, Kind};
use plinth_solver::error::joined;
use serde_json::Value;

/// Path of the soil shear modulus (Pa): the slider's field and the sweep's parameter.
pub use plinth_solver::sweep::SHEAR_MODULUS_PATH;

/// How a field is edited.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FieldKind {
    /// A number with a physical quantity.
    Number(Quantity),
    /// Free text.
    Text,
    /// A check box.
    Bool,
    /// One of fixed JSON string values (each with its label in words).
    Choice(&'static [Choice]),
    /// One of the case's own numbers, by its path: the input a range is taken over
    /// (`checks.range.path`; the choices are the solver's `rangeable_inputs` of the case).
    InputPath,
    /// A list of numbers, edited as lines (paste CSV or spreadsheet columns).
    Table,
    /// A list of names (e.g. the DOF names of a general system), edited as comma-separated text.
    Names,
}

/// One node of the form.
#[derive(Clone, Debug, PartialEq)]
pub enum Node {
    /// A titled group of nodes.
    Group {
        /// Path of the object (`""` for the root).
        path: String,
        /// Title.
        title: String,
        /// Short help: what it is and where its formula comes from.
        help: Option<&'static str>,
        /// Children.
        children: Vec<Node>,
    },
    /// One input.
    Field(Field),
    /// A list of flat records shown as a table.
    Rows {
        /// Path of the list.
        path: String,
        /// Title.
        title: String,
        /// Help text.
        help: Option<&'static str>,
        /// Column keys (a `[x, y, z]` entry expands to three columns `key[0..3]`).
        columns: Vec<(String, String, FieldKind)>,
        /// Number of rows.
        n_rows: usize,
    },
    /// A list of records too rich for a table: one sub-group per item.
    Items {
        /// Path of the list.
        path: String,
        /// Title.
        title: String,
        /// Help text.
        help: Option<&'static str>,
        /// One group per item.
        items: Vec<Node>,
    },
    /// A square (or rectangular) matrix of numbers.
    Matrix {
        /// Path of the list of rows.
        path: String,
        /// Title.
        title: String,
        /// Rows × columns.
        shape: (usize, usize),
    },
}

/// One input field.
#[derive(Clone, Debug, PartialEq)]
pub struct Field {
    /// Dotted path in the case JSON.
    pub path: String,
    /// Label (without unit).
    pub label: String,
    /// How it is edited.
    pub kind: FieldKind,
    /// The schema's help, shown under the input and tied to it (`aria-describedby`).
    pub help: Option<&'static str>,
}

impl FieldKind {
    /// The unit label in `system` (empty for dimensionless text).
    pub fn unit(self, system: UnitSystem) -> &'static str {
        match self {
            FieldKind::Number(q) => q.unit(system).0,
            _ => "",
        }
    }
}

impl Field {
    /// The unit label in `system` (empty for dimensionless text).
    pub fn unit(&self, system: UnitSystem) -> &'static str {
        self.kind.unit(system)
    }
}

/// Order of the top-level groups in the form: what the case is, the system, then its loads.
const TOP_LEVEL_ORDER: &[&str] = &[
    "name",
    "description",
    "dof_names",
    "mass",
    "damping",
    "stiffness",
    "units",
    "block",
    "soil",
    "piles",
    "neglect_products_of_inertia",
    "machines",
    "loads",
    "points",
];

/// Keys never shown as fields (structure, not data).
const HIDDEN_KEYS: &[&str] = &["kind", "version"];

/// How the field at `path` is edited: from the schema, and for lists (names or numbers) and
/// fields the schema does not have, from the current value.
pub fn kind_of(doc: &Value, path: &str) -> FieldKind {
    if path == RANGE_PATH {
        return FieldKind::InputPath;
    }
    match schema::field(path).map(|f| f.kind) {
        Some(Kind::Number(q)) => return FieldKind::Number(q),
        Some(Kind::Choice(choices)) => return FieldKind::Choice(choices),
        Some(Kind::Bool) => return FieldKind::Bool,
        Some(Kind::Text) => return FieldKind::Text,
        Some(Kind::Group) if entry_kind(path) == Some(Kind::Text) => return FieldKind::Names,
        Some(Kind::Group) | None => {}
    }
    match json_path::get(doc, path) {
        Some(Value::Bool(_)) => FieldKind::Bool,
        Some(Value::String(_)) => FieldKind::Text,
        Some(Value::Array(items)) if !items.is_empty() && items.iter().all(Value::is_string) => {
            FieldKind::Names
        }
        Some(Value::Array(_)) => FieldKind::Table,
        // Not a field of the case format (the solver names it): shown as typed, no unit.
        _ => FieldKind::Number(Quantity::Plain),
    }
}

/// What the entries of the list at `path` hold, by the schema.
fn entry_kind(path: &str) -> Option<Kind> {
    schema::field(&format!("{path}[0]")).map(|f| f.kind)
}

/// The schema's label of the field at `path`, else its key.
fn label_of(path: &str, key: &str) -> String {
    schema::field(path).map_or_else(|| humanize(key), |f| f.label.to_string())
}

/// Parse typed text for a field of `kind` into its JSON value (SI), or say what is wrong.
pub fn parse_value(text: &str, kind: FieldKind, units: UnitSystem) -> Result<Value, String> {
    match kind {
        FieldKind::Number(q) => {
            let v = q.parse(text, units)?;
            Ok(if q == Quantity::Count {
                Value::from(v as u64)
            } else {
                Value::from(v)
            })
        }
        FieldKind::Text | FieldKind::Choice(_) | FieldKind::InputPath => {
            Ok(Value::String(text.to_string()))
        }
        FieldKind::Bool => Ok(Value::Bool(matches!(
            text.trim(),
            "true" | "1" | "on" | "yes"
        ))),
        FieldKind::Table => parse_table(text).map(Value::from),
        FieldKind::Names => parse_names(text).map(Value::from),
    }
}

/// Names separated by commas, semicolons or line breaks; each non-empty and without spaces at the
/// ends, no two alike.
pub fn parse_names(text: &str) -> Result<Vec<String>, String> {
    let names: Vec<String> = text
        .split([',', ';', '\n'])
        .map(|n| n.trim().to_string())
        .filter(|n| !n.is_empty())
        .collect();
    if names.is_empty() {
        return Err("give at least one name, separated by commas".into());
    }
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) {
            return Err(format!("the name `{n}` appears twice; each must be unique"));
        }
    }
    Ok(names)
}

/// The text a field shows for its JSON value.
pub fn format_value(value: Option<&Value>, kind: FieldKind, units: UnitSystem) -> String {
    match (value, kind) {
        (Some(Value::Number(n)), FieldKind::Number(q)) => {
            q.format(n.as_f64().unwrap_or(0.0), units)
        }
        (Some(Value::Array(values)), FieldKind::Table) => joined(
            &values
                .iter()
                .map(|v| v.as_f64().map(format_number).unwrap_or_default())
                .collect::<Vec<_>>(),
            "\n",
        ),
        (Some(Value::Array(names)), FieldKind::Names) => joined(
            &names.iter().filter_map(Value::as_str).collect::<Vec<_>>(),
            ", ",
        ),
        (Some(Value::String(s)), _) => s.clone(),
        (Some(Value::Bool(b)), _) => b.to_string(),
        (Some(Value::Number(n)), _) => n.to_string(),
        _ => String::new(),
    }
}

/// Parse a pasted or typed table: one row per line, cells separated by tabs, semicolons, commas or
/// spaces; a header line of text is skipped; the last column is the
/// value. Tabs or semicolons separate cells when present (a comma is then a decimal comma), else
/// commas do. Every bad line is named.
pub fn parse_table(text: &str) -> Result<Vec<f64>, String> {
    let mut values = Vec::new();
    let mut bad = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        // Tabs or semicolons separate cells (a comma is then a decimal comma); else commas do.
        let cells: Vec<&str> = if line.contains('\t') {
            line.split('\t').collect()
        } else if line.contains(';') {
            line.split(';').collect()
        } else if line.contains(',') {
            line.split(',').collect()
        } else {
            line.split_whitespace().collect()
        };
        let cells: Vec<&str> = cells
            .iter()
            .map(|c| c.trim())
            .filter(|c| !c.is_empty())
            .collect();
        let Some(last) = cells.last() else { continue };
        match parse_number(last) {
            Ok(v) => values.push(v),
            Err(_)
                if values.is_empty()
                    && bad.is_empty()
                    && cells.iter().any(|c| parse_number(c).is_err()) =>
            {
                // A header line such as "angle, F_ex": skipped.
            }
            Err(e) => bad.push(format!("line {}: {e}", i + 1)),
        }
    }
    if !bad.is_empty() {
        let more = if bad.len() > 3 {
            format!(" (and {} more)", bad.len() - 3)
        } else {
            String::new()
        };
        return Err(format!(
            "{}{more}",
            joined(&bad.into_iter().take(3).collect::<Vec<_>>(), "; ")
        ));
    }
    if values.len() < 2 {
        return Err(format!(
            "a table needs at least 2 values over the period (got {})",
            values.len()
        ));
    }
    Ok(values)
}

/// The row labels of a load table's grid: the abscissa of each sample (crank angle in degrees, or
/// time in seconds) from the table's step, or from its period and the closing-row rule of
/// `plinth_solver::case::law` (without a step the last value closes the period when it equals
/// the first); sample numbers 1, 2, … when the table has neither.
pub fn table_axis(doc: &Value, table_path: &str) -> (&'static str, Vec<f64>) {
    let values = json_path::get(doc, table_path)
        .and_then(Value::as_array)
        .map_or(&[][..], Vec::as_slice);
    let n = values.len();
    let spec = table_spec_path(table_path).and_then(|spec| json_path::get(doc, &spec));
    let number = |key: &str| spec.and_then(|s| s.get(key)).and_then(Value::as_f64);
    let first = values.first().and_then(Value::as_f64);
    let last = values.last().and_then(Value::as_f64);
    let largest = values
        .iter()
        .filter_map(Value::as_f64)
        .fold(0.0_f64, |m, v| m.max(v.abs()));
    let closes = n >= 3
        && matches!((first, last), (Some(a), Some(b)) if (a - b).abs() <= CLOSING_WITHOUT_STEP_REL_TOL * largest);
    let samples = if closes { n - 1 } else { n };
    let spacing = |step: Option<f64>, period: Option<f64>| {
        step.or_else(|| period.map(|p| p / samples.max(1) as f64))
    };
    let (label, step) = if let Some(step) = spacing(number("step_deg"), number("period_deg")) {
        ("crank angle (°)", step)
    } else if let Some(step) = spacing(number("step_s"), number("period_s")) {
        ("t (s)", step)
    } else {
        return ("sample", (1..=n).map(|i| i as f64).collect());
    };
    (label, (0..n).map(|i| i as f64 * step).collect())
}

/// The unit of a load table's values: the law's `unit` (SI or kgf) for a force or a moment, from
/// the load's `direction`; empty for a general system's loads (the model's own units).
pub fn table_value_unit(doc: &Value, table_path: &str) -> &'static str {
    let kgf = table_spec_path(table_path)
        .and_then(|spec| json_path::get(doc, &json_path::child_key(&spec, "unit")))
        .and_then(Value::as_str)
        == Some("kgf");
    // The nearest enclosing object with a `direction` (the load component).
    let direction = std::iter::successors(json_path::parent(table_path), |p| json_path::parent(p))
        .find_map(|p| json_path::get(doc, p)?.get("direction")?.as_str());
    match (direction.map(|d| d.starts_with('m')), kgf) {
        (None, _) => "",
        (Some(false), false) => "N",
        (Some(true), false) => "N·m",
        (Some(false), true) => "kgf",
        (Some(true), true) => "kgf·m",
    }
}

/// The table holding the cell at `path` and the cell's index (`…values[3]` → (`…values`, 3)),
/// when `path` is an entry of a list of numbers.
pub fn table_of_cell(doc: &Value, path: &str) -> Option<(String, usize)> {
    let (table, Step::Index(index)) = json_path::split_last(path)? else {
        return None;
    };
    (kind_of(doc, &table) == FieldKind::Table).then_some((table, index))
}

/// The path of the table law holding the sample list at `table_path` (`….table.values` →
/// `….table`), when it is one.
fn table_spec_path(table_path: &str) -> Option<String> {
    match json_path::split_last(table_path)? {
        (spec, Step::Key(key)) if key == "values" => Some(spec),
        _ => None,
    }
}

/// Build the form of a case document.
pub fn build(doc: &Value) -> Node {
    let mut children = Vec::new();
    if let Some(map) = doc.as_object() {
        // The order an engineer fills a case in; keys not listed follow, alphabetically.
        let rank = |k: &str| {
            TOP_LEVEL_ORDER
                .iter()
                .position(|o| *o == k)
                .unwrap_or(usize::MAX)
        };
        let mut keys: Vec<&String> = map.keys().collect();
        plinth_solver::order::sort_by_f64_key(&mut keys, |k| rank(k) as f64);
        for key in keys {
            if HIDDEN_KEYS.contains(&key.as_str()) {
                continue;
            }
            children.push(node(key, key, &map[key], doc));
        }
        // A case without design checks still offers their optional fields (the ranges): the
        // section is written when one of them is typed.
        if !map.contains_key("checks") {
            let empty = Value::Object(serde_json::Map::new());
            children.push(node("checks", "checks", &empty, doc));
        }
    }
    Node::Group {
        path: String::new(),
        title: "Case".into(),
        help: None,
        children,
    }
}

fn title_and_help(path: &str, key: &str) -> (String, Option<&'static str>) {
    match schema::field(path) {
        Some(f) => (f.label.to_string(), f.help),
        None => (humanize(key), None),
    }
}

fn node(path: &str, key: &str, value: &Value, doc: &Value) -> Node {
    match value {
        Value::Object(map) => {
            let (title, help) = title_and_help(path, key);
            let mut children: Vec<Node> = map
                .iter()
                .filter(|(k, _)| !HIDDEN_KEYS.contains(&k.as_str()))
                .map(|(k, v)| node(&format!("{path}.{k}"), k, v, doc))
                .collect();
            // The optional fields the case leaves out whose nearest group it has is this one:
            // empty fields to fill in.
            for field in schema::optional_fields(doc) {
                let below = field
                    .strip_prefix(path)
                    .is_some_and(|rest| rest.starts_with('.'));
                let here = nearest_group(doc, field) == path || json_path::get(doc, path).is_none();
                if below && here && json_path::get(doc, field).is_none() {
                    children.push(Node::Field(Field {
                        kind: kind_of(doc, field),
                        path: field.to_string(),
                        label: label_of(field, ""),
                        help: schema::field(field).and_then(|f| f.help),
                    }));
                }
            }
            Node::Group {
                path: path.to_string(),
                title,
                help,
                children,
            }
        }
        Value::Array(items) if is_point(path, items) => {
            let (title, help) = title_and_help(path, key);
            Node::Group {
                path: path.to_string(),
                title,
                help,
                children: ["x", "y", "z"]
                    .iter()
                    .take(items.len())
                    .enumerate()
                    .map(|(i, axis)| {
                        let path = format!("{path}[{i}]");
                        Node::Field(Field {
                            kind: kind_of(doc, &path),
                            path,
                            label: axis.to_string(),
                            help: None,
                        })
                    })
                    .collect(),
            }
        }
        // An empty list is edited as one with entries: the table or item list that the solver's
        // new entry of the list gives, without its rows ("+ Add" puts that entry in); an empty
        // matrix is a matrix of no rows.
        Value::Array(items) if items.is_empty() => match new_entry(doc, path) {
            Some(entry) => {
                let mut list = node(path, key, &Value::Array(vec![entry]), doc);
                match &mut list {
                    Node::Rows { n_rows, .. } => *n_rows = 0,
                    Node::Items { items, .. } => items.clear(),
                    _ => {}
                }
                list
            }
            None if schema::field(&format!("{path}[0][0]")).is_some() => Node::Matrix {
                path: path.to_string(),
                title: label_of(path, key),
                shape: (0, 0),
            },
            None => field(path, key, doc),
        },
        Value::Array(items) if !items.is_empty() && items.iter().all(Value::is_array) => {
            Node::Matrix {
                path: path.to_string(),
                title: label_of(path, key),
                shape: (
                    items.len(),
                    items
                        .iter()
                        .map(|r| r.as_array().map_or(0, Vec::len))
                        .max()
                        .unwrap_or(0),
                ),
            }
        }
        Value::Array(items) if !items.is_empty() && items.iter().all(Value::is_object) => {
            let (title, help) = title_and_help(path, key);
            if let Some(columns) = flat_columns(path, items, doc) {
                Node::Rows {
                    path: path.to_string(),
                    title,
                    help,
                    columns,
                    n_rows: items.len(),
                }
            } else {
                let items = items
                    .iter()
                    .enumerate()
                    .map(|(i, item)| {
                        let name = item.get("name").and_then(Value::as_str).map(str::to_string);
                        let item_path = format!("{path}[{i}]");
                        let mut n = node(&item_path, key, item, doc);
                        if let Node::Group { title, help, .. } = &mut n {
                            *title = name.unwrap_or_else(|| {
                                format!("{} {}", label_of(&item_path, key), i + 1)
                            });
                            // The list's help is shown once, above its items.
                            *help = None;
                        }
                        n
                    })
                    .collect();
                Node::Items {
                    path: path.to_string(),
                    title,
                    help,
                    items,
                }
            }
        }
        _ => field(path, key, doc),
    }
}

/// The input a range of the design checks is taken over.
pub const RANGE_PATH: &str = "checks.range.path";

/// The nearest group above `field` that the case `doc` has (`checks` for `checks.range.from`
/// while the case has no `checks.range`).
fn nearest_group(doc: &Value, field: &str) -> String {
    let mut at = json_path::parent(field).unwrap_or_default();
    while !at.is_empty() && json_path::get(doc, at).is_none() {
        at = json_path::parent(at).unwrap_or_default();
    }
    at.to_string()
}

/// The input of the field at `path`, with its schema label and help.
fn field(path: &str, key: &str, doc: &Value) -> Node {
    let (label, help) = title_and_help(path, key);
    Node::Field(Field {
        path: path.to_string(),
        label,
        kind: kind_of(doc, path),
        help,
    })
}

/// Whether the list at `path` is a point: `[x, y]` or `[x, y, z]`, whose entries the schema says
/// are lengths (coordinates).
fn is_point(path: &str, items: &[Value]) -> bool {
    matches!(items.len(), 2 | 3)
        && items.iter().all(Value::is_number)
        && entry_kind(path) == Some(Kind::Number(Quantity::Length))
}

/// Columns of a list of flat records (scalars and `[x, y, z]` points only), or `None`.
fn flat_columns(
    path: &str,
    items: &[Value],
    doc: &Value,
) -> Option<Vec<(String, String, FieldKind)>> {
    let first = items[0].as_object()?;
    let mut columns = Vec::new();
    // In the schema's order (a layer's thickness first, a unit's name first), not the
    // alphabetical order of the JSON object's keys; keys the schema lacks last.
    let mut keys: Vec<(&String, &Value)> = first.iter().collect();
    let rank = |k: &str| {
        let at = format!("{path}[0].{k}");
        schema::field(&at)
            .and_then(|f| schema::fields().position(|g| std::ptr::eq(g, f)))
            .map_or(f64::INFINITY, |i| i as f64)
    };
    plinth_solver::order::sort_by_f64_key(&mut keys, |(k, _)| rank(k));
    for (k, v) in keys {
        let at = format!("{path}[0].{k}");
        match v {
            Value::Array(xs) if is_point(&at, xs) => {
                for (i, axis) in ["x", "y", "z"].iter().take(xs.len()).enumerate() {
                    columns.push((
                        format!("{k}[{i}]"),
                        format!("{} {axis}", label_of(&at, k)),
                        kind_of(doc, &format!("{at}[{i}]")),
                    ));
                }
            }
            Value::Object(_) | Value::Array(_) => return None,
            _ => columns.push((k.clone(), label_of(&at, k), kind_of(doc, &at))),
        }
    }
    // Every row must have the same keys for a table.
    items
        .iter()
        .all(|it| {
            it.as_object()
                .is_some_and(|o| o.len() == first.len() && first.keys().all(|k| o.contains_key(k)))
        })
        .then_some(columns)
}

/// `shear_modulus` → `Shear modulus`.
pub fn humanize(key: &str) -> String {
    let mut s = key.replace('_', " ");
    // Keys are ASCII identifiers: no Unicode case tables needed (they are 4 KB of the wasm).
    if let Some(first) = s.get_mut(0..1) {
        first.make_ascii_uppercase();
    }
    s
}

#[cfg(test)]
mod tests;
