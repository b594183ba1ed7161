//! Dotted paths into a case's JSON (`soil.shear_modulus`, `units[2].mass`): the one parser of them.
//!
//! The same paths name the field of every [`crate::error::InputProblem`], address the page's form
//! fields, and, with their list indices wildcarded (`units[].mass`), the entries of the case's
//! field schema ([`super::schema`]).

use serde_json::Value;

/// One step of a path: an object key or an array index.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Step {
    /// `.key`
    Key(String),
    /// `[index]`
    Index(usize),
}

/// Why a text is not a dotted path.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SyntaxError {
    /// A `[` without its `]`.
    Unclosed {
        /// The whole path.
        path: String,
    },
    /// A part that is neither `key`, `key[i]…` nor (first) `[i]…` with whole-number indices.
    Unreadable {
        /// The whole path.
        path: String,
        /// The part between dots that cannot be read.
        part: String,
    },
    /// An empty name: two dots together, or a dot at either end (`soil..shear_modulus`).
    EmptyName {
        /// The whole path.
        path: String,
    },
}

impl std::fmt::Display for SyntaxError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SyntaxError::Unclosed { path } => write!(f, "`{path}`: a `[` without its `]`"),
            SyntaxError::Unreadable { path, part } => write!(
                f,
                "`{path}`: cannot read `{part}`: a list index in [ ] is a whole number and a field name follows a dot, as in units[0].mass"
            ),
            SyntaxError::EmptyName { path } => write!(
                f,
                "`{path}`: an empty field name (two dots together, or a dot at an end); write names joined by single dots, as in soil.shear_modulus"
            ),
        }
    }
}

/// Split `a.b[2].c` into steps (`""` is the root: no steps), or say what is wrong. Strict: every
/// name between dots is non-empty, and a part starts with `[` only at the start of the path.
pub fn parse_checked(path: &str) -> Result<Vec<Step>, SyntaxError> {
    let mut steps = Vec::new();
    if path.is_empty() {
        return Ok(steps);
    }
    for (n, part) in path.split('.').enumerate() {
        if part.is_empty() {
            return Err(SyntaxError::EmptyName {
                path: path.to_string(),
            });
        }
        let unreadable = || SyntaxError::Unreadable {
            path: path.to_string(),
            part: part.to_string(),
        };
        let (key, mut rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if key.is_empty() && n > 0 {
            return Err(unreadable());
        }
        if !key.is_empty() {
            steps.push(Step::Key(key.to_string()));
        }
        while let Some(stripped) = rest.strip_prefix('[') {
            let end = stripped.find(']').ok_or_else(|| SyntaxError::Unclosed {
                path: path.to_string(),
            })?;
            steps.push(Step::Index(
                stripped[..end].parse().map_err(|_| unreadable())?,
            ));
            rest = &stripped[end + 1..];
        }
        if !rest.is_empty() {
            return Err(unreadable());
        }
    }
    Ok(steps)
}

/// Split `a.b[2].c` into steps; `None` for a malformed path.
pub fn parse(path: &str) -> Option<Vec<Step>> {
    parse_checked(path).ok()
}

/// The canonical text of `steps` (`units[2].mass`).
pub fn display(steps: &[Step]) -> String {
    let mut out = String::new();
    for step in steps {
        match step {
            Step::Key(k) => out = child_key(&out, k),
            Step::Index(i) => out = child_index(&out, *i),
        }
    }
    out
}

/// The path up to its last step, and that step (`loads[0].law.table.values[3]` →
/// (`loads[0].law.table.values`, index 3)); `None` for the root or a malformed path.
pub fn split_last(path: &str) -> Option<(String, Step)> {
    let mut steps = parse(path)?;
    let last = steps.pop()?;
    Some((display(&steps), last))
}

/// The path of the member `key` of the object at `parent` (`""` is the root).
pub fn child_key(parent: &str, key: &str) -> String {
    if parent.is_empty() {
        key.to_string()
    } else {
        format!("{parent}.{key}")
    }
}

/// The path of item `index` of the list at `parent`.
pub fn child_index(parent: &str, index: usize) -> String {
    format!("{parent}[{index}]")
}

/// One step down from `v`: a key of an object, an index of a list (also written as a key of
/// digits, `units.2.mass`, as the command line accepts).
fn step_into<'a>(v: &'a Value, step: &Step) -> Option<&'a Value> {
    match (step, v) {
        (Step::Key(k), Value::Array(items)) => k.parse::<usize>().ok().and_then(|i| items.get(i)),
        (Step::Key(k), _) => v.get(k),
        (Step::Index(i), _) => v.get(*i),
    }
}

/// The value at `steps`, or how many steps were found before the first missing one.
pub fn find<'a>(root: &'a Value, steps: &[Step]) -> Result<&'a Value, usize> {
    let mut v = root;
    for (depth, step) in steps.iter().enumerate() {
        v = step_into(v, step).ok_or(depth)?;
    }
    Ok(v)
}

/// The pattern of a path: its list indices wildcarded, `units[2].position[0]` →
/// `units[].position[]`; `None` for a malformed path.
pub fn pattern(path: &str) -> Option<String> {
    let mut out = String::with_capacity(path.len());
    for step in parse(path)? {
        match step {
            Step::Key(k) => {
                if !out.is_empty() {
                    out.push('.');
                }
                out.push_str(&k);
            }
            Step::Index(_) => out.push_str("[]"),
        }
    }
    Some(out)
}

/// The value at `path`, if present.
pub fn get<'a>(root: &'a Value, path: &str) -> Option<&'a Value> {
    find(root, &parse(path)?).ok()
}

/// Set the value at `path`, creating missing object keys; `false` when the path does not fit.
pub fn set(root: &mut Value, path: &str, new: Value) -> bool {
    let Some(steps) = parse(path) else {
        return false;
    };
    let mut v = root;
    for step in &steps {
        v = match step {
            Step::Key(k) if v.is_array() => {
                match k.parse::<usize>().ok().and_then(|i| v.get_mut(i)) {
                    Some(item) => item,
                    None => return false,
                }
            }
            Step::Key(k) => {
                if v.is_null() {
                    *v = Value::Object(Default::default());
                }
                match v.as_object_mut() {
                    Some(map) => map.entry(k.clone()).or_insert(Value::Null),
                    None => return false,
                }
            }
            Step::Index(i) => match v.get_mut(*i) {
                Some(item) => item,
                None => return false,
            },
        };
    }
    *v = new;
    true
}

/// The path one step up (`loads[0].law` → `loads[0]` → `loads` → ``), `None` above the root.
pub fn parent(path: &str) -> Option<&str> {
    if path.is_empty() {
        return None;
    }
    let cut = if path.ends_with(']') {
        path.rfind('[')
    } else {
        path.rfind('.')
    };
    Some(cut.map_or("", |i| &path[..i]))
}

/// Where below a path a problem is, in words, from the rest of its path: `[1][2]` → "row 2,
/// column 3" (a matrix entry), `[4]` → "item 5", `.law.unit` → "law.unit".
pub fn describe_below(rest: &str) -> String {
    let indices: Vec<usize> = rest
        .split(['[', ']'])
        .filter(|p| !p.is_empty())
        .map(str::parse)
        .collect::<Result<_, _>>()
        .unwrap_or_default();
    match indices.as_slice() {
        [i, j] if rest.starts_with('[') => format!("row {}, column {}", i + 1, j + 1),
        [i] if rest.starts_with('[') && rest.ends_with(']') => format!("item {}", i + 1),
        _ => rest.trim_start_matches('.').to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn get_and_set_follow_keys_and_indices() {
        let mut v = json!({"soil": {"shear_modulus": 1.0}, "units": [{"mass": 1}, {"mass": 2}]});
        assert_eq!(get(&v, "units[1].mass"), Some(&json!(2)));
        assert!(set(&mut v, "units[0].mass", json!(5.5)));
        assert_eq!(v["units"][0]["mass"], json!(5.5));
        assert!(set(&mut v, "soil.new_key", json!(true)));
        assert!(!set(&mut v, "units[9].mass", json!(1)));
        assert!(parse("a[x]").is_none());
        assert!(parse("a[1]b").is_none());
        // A list index may be written as a key of digits, as the command line accepts.
        assert_eq!(get(&v, "units.1.mass"), Some(&json!(2)));
        assert!(set(&mut v, "units.1.mass", json!(7)));
        assert_eq!(v["units"][1]["mass"], json!(7));
    }

    #[test]
    fn malformed_paths_say_what_is_wrong_and_paths_print_canonically() {
        let unreadable = ": a list index in [ ] is a whole number and a field name follows a dot, as in units[0].mass";
        let empty = ": an empty field name (two dots together, or a dot at an end); write names joined by single dots, as in soil.shear_modulus";
        for (path, message) in [
            ("a[2", "`a[2`: a `[` without its `]`".to_string()),
            (
                "a[x].b",
                format!("`a[x].b`: cannot read `a[x]`{unreadable}"),
            ),
            ("a[1]b", format!("`a[1]b`: cannot read `a[1]b`{unreadable}")),
            // Issue 12, failure 7: these two were accepted (an empty name was skipped).
            (
                "soil..shear_modulus",
                format!("`soil..shear_modulus`{empty}"),
            ),
            (
                "units[0][mass]",
                format!("`units[0][mass]`: cannot read `units[0][mass]`{unreadable}"),
            ),
            (".soil", format!("`.soil`{empty}")),
            ("soil.", format!("`soil.`{empty}")),
            (
                "units.[0]",
                format!("`units.[0]`: cannot read `[0]`{unreadable}"),
            ),
        ] {
            assert_eq!(parse_checked(path).unwrap_err().to_string(), message);
        }
        assert_eq!(
            parse_checked("[1][2]"),
            Ok(vec![Step::Index(1), Step::Index(2)])
        );
        let steps = parse("units.2.position[1]").unwrap();
        assert_eq!(display(&steps), "units.2.position[1]");
        assert_eq!(
            display(&parse("stiffness[0][1]").unwrap()),
            "stiffness[0][1]"
        );
        let v = json!({"units": [{"mass": 1}]});
        assert_eq!(find(&v, &parse("units[0].nothing.deeper").unwrap()), Err(2));
        assert_eq!(parse_checked(""), Ok(Vec::new()));
        assert_eq!(
            split_last("loads[0].law.table.values[3]"),
            Some(("loads[0].law.table.values".to_string(), Step::Index(3)))
        );
        assert_eq!(
            split_last("loads[0].law.table.values"),
            Some(("loads[0].law.table".to_string(), Step::Key("values".into())))
        );
        assert_eq!(split_last(""), None);
    }

    #[test]
    fn parents_and_what_lies_below_a_path() {
        assert_eq!(
            parent("loads[0].law.values[3]"),
            Some("loads[0].law.values")
        );
        assert_eq!(parent("loads[0].law"), Some("loads[0]"));
        assert_eq!(parent("loads[0]"), Some("loads"));
        assert_eq!(parent("loads"), Some(""));
        assert_eq!(parent(""), None);
        assert_eq!(describe_below("[1][2]"), "row 2, column 3");
        assert_eq!(describe_below("[4]"), "item 5");
        assert_eq!(describe_below(".law.unit"), "law.unit");
        assert_eq!(describe_below("[0].mass"), "[0].mass");
    }

    #[test]
    fn patterns_wildcard_every_index() {
        assert_eq!(
            pattern("soil.shear_modulus").as_deref(),
            Some("soil.shear_modulus")
        );
        assert_eq!(
            pattern("units[2].position[0]").as_deref(),
            Some("units[].position[]")
        );
        assert_eq!(pattern("stiffness[1][2]").as_deref(), Some("stiffness[][]"));
        assert_eq!(
            pattern("loads[0].law.table.values[17]").as_deref(),
            Some("loads[].law.table.values[]")
        );
        assert_eq!(pattern("").as_deref(), Some(""));
        // A pattern is not a path: `[]` has no index.
        assert_eq!(pattern("units[].mass"), None);
    }
}
