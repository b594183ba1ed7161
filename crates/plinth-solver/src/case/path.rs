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

/// Split `a.b[2].c` into steps; `None` for a malformed path.
pub fn parse(path: &str) -> Option<Vec<Step>> {
    let mut steps = Vec::new();
    for part in path.split('.') {
        let (key, mut rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if !key.is_empty() {
            steps.push(Step::Key(key.to_string()));
        }
        while let Some(stripped) = rest.strip_prefix('[') {
            let end = stripped.find(']')?;
            steps.push(Step::Index(stripped[..end].parse().ok()?));
            rest = &stripped[end + 1..];
        }
        if !rest.is_empty() {
            return None;
        }
    }
    Some(steps)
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
    parse(path)?.iter().try_fold(root, |v, step| match step {
        Step::Key(k) => v.get(k),
        Step::Index(i) => v.get(*i),
    })
}

/// Set the value at `path`, creating missing object keys; `false` when the path does not fit.
pub fn set(root: &mut Value, path: &str, new: Value) -> bool {
    let Some(steps) = parse(path) else {
        return false;
    };
    let mut v = root;
    for step in &steps {
        v = match step {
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
