//! Where a result holds a number that is not finite: the first NaN or infinity of any serializable
//! value, by its path (`amplitudes[2].rms`).

use ciborium::Value;
use serde::Serialize;

/// The path of the first non-finite number in `value` (its serialized form), or `None`; a value
/// that cannot be serialized at all is reported as such.
pub fn first_non_finite<T: Serialize + ?Sized>(value: &T) -> Option<String> {
    match Value::serialized(value) {
        Ok(tree) => find(&tree, String::new()),
        Err(e) => Some(format!("(not serializable: {e})")),
    }
}

fn find(v: &Value, at: String) -> Option<String> {
    match v {
        Value::Float(x) if !x.is_finite() => {
            Some(if at.is_empty() { "(value)".into() } else { at })
        }
        Value::Array(items) => items
            .iter()
            .enumerate()
            .find_map(|(i, item)| find(item, format!("{at}[{i}]"))),
        Value::Map(entries) => entries.iter().find_map(|(k, item)| {
            let key = match k {
                Value::Text(t) => t.clone(),
                other => format!("{other:?}"),
            };
            let path = if at.is_empty() {
                key
            } else {
                format!("{at}.{key}")
            };
            find(item, path)
        }),
        Value::Tag(_, inner) => find(inner, at),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Serialize)]
    struct Row {
        name: &'static str,
        values: Vec<f64>,
        maybe: Option<f64>,
    }

    #[test]
    fn finds_the_path_of_a_nan_and_ignores_absent_options() {
        let ok = vec![Row {
            name: "a",
            values: vec![1.0, 2.0],
            maybe: None,
        }];
        assert_eq!(first_non_finite(&ok), None);
        let bad = vec![
            Row {
                name: "a",
                values: vec![1.0],
                maybe: Some(3.0),
            },
            Row {
                name: "b",
                values: vec![1.0, f64::NAN],
                maybe: None,
            },
        ];
        assert_eq!(first_non_finite(&bad).as_deref(), Some("[1].values[1]"));
        assert_eq!(first_non_finite(&f64::INFINITY).as_deref(), Some("(value)"));
    }
}
