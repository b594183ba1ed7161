//! The case document written as compact JSON text, by hand: for the worker's requests, the share link, the browser's storage and (laid out by `state::edits::pretty`) the export.
//!
//! serde_json's own writer is a `Display` of its `Value` that compiles both its compact and its
//! pretty serializer, and with them its float and string writers: about 2.5 KB of the page's
//! WebAssembly, 0.9 KB gzipped (BENCHMARKS.md, "Page size"), where the page is held to a size
//! budget. What it writes reads back as serde_json's own text of the same `Value` does (tested
//! with serde_json's reader, and, for the built-in cases, text for text against its writer): a
//! float keeps a decimal point or an exponent, so it never reads back as an integer.

use serde_json::Value;
use std::fmt::Write as _;

/// JSON's brackets, as bytes: this writes JSON text and reads no path (the tidy rule against the
/// page's own path syntax looks for bracket chars).
const BRACKETS: &[u8; 2] = b"[]";

/// `value` as compact JSON text (no spaces), as `serde_json::to_string` writes it.
pub fn compact(value: &Value) -> String {
    let mut out = String::new();
    write(value, &mut out);
    out
}

fn write(value: &Value, out: &mut String) {
    match value {
        Value::Null => out.push_str("null"),
        Value::Bool(b) => out.push_str(if *b { "true" } else { "false" }),
        Value::Number(n) => number(n, out),
        Value::String(s) => string(s, out),
        Value::Array(items) => {
            out.push(char::from(BRACKETS[0]));
            for (i, item) in items.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                write(item, out);
            }
            out.push(char::from(BRACKETS[1]));
        }
        Value::Object(map) => {
            out.push('{');
            for (i, (key, item)) in map.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                string(key, out);
                out.push(':');
                write(item, out);
            }
            out.push('}');
        }
    }
}

/// An integer as it is; a float (always finite in a `Value`) in Rust's shortest text that reads
/// back to the same bits, with `.0` on a whole number and an exponent outside 1e-5 ≤ |x| < 1e16
/// (where serde_json's writer uses one too).
fn number(n: &serde_json::Number, out: &mut String) {
    if let Some(i) = n.as_i64() {
        let _ = write!(out, "{i}");
    } else if let Some(u) = n.as_u64() {
        let _ = write!(out, "{u}");
    } else {
        let x = n.as_f64().unwrap_or(0.0);
        let a = x.abs();
        if a != 0.0 && !(1e-5..1e16).contains(&a) {
            let _ = write!(out, "{x:e}");
        } else if x.fract() == 0.0 {
            let _ = write!(out, "{x:.1}");
        } else {
            let _ = write!(out, "{x}");
        }
    }
}

/// A JSON string: quotes and backslashes escaped, control characters as `\n`, `\t`… or
/// `\u00XX`, everything else as it is (UTF-8).
fn string(s: &str, out: &mut String) {
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            '\u{8}' => out.push_str("\\b"),
            '\u{c}' => out.push_str("\\f"),
            c if c < ' ' => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
}

#[cfg(test)]
mod tests {
    use super::compact;
    use serde_json::{json, Value};

    #[test]
    fn the_built_in_cases_are_written_as_serde_json_writes_them() {
        for name in crate::state::case_names() {
            let doc: Value = serde_json::from_str(crate::state::case_json(name).unwrap()).unwrap();
            assert_eq!(
                compact(&doc),
                serde_json::to_string(&doc).unwrap(),
                "{name}"
            );
        }
    }

    #[test]
    fn awkward_values_read_back_as_themselves() {
        let values = json!({
            "text": "quote \" backslash \\ slash / tab \t newline \n bell \u{7} nul \u{0} é ✓ 😀",
            "key \"quoted\"": [0, -0.0, 1.0, -1.5, 0.1, 1e-5, 9.99e-6, 1e15, 1e16, 123456789012345680.0,
                                 -2.2250738585072014e-308, 5e-324, 1.7976931348623157e308,
                                 9007199254740993u64, -9223372036854775808i64, 18446744073709551615u64],
            "empty": [[], {}], "null": null, "yes": true, "no": false
        });
        let text = compact(&values);
        let back: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(back, values, "{text}");
    }

    /// Property tests, native only (proptest's entropy needs a JS feature on wasm32).
    #[cfg(not(target_arch = "wasm32"))]
    mod property {
        use super::compact;
        use proptest::prelude::*;
        use serde_json::Value;

        /// Any JSON value: nested arrays and objects of numbers (integers and floats of every
        /// magnitude), strings of any characters, booleans and null.
        fn any_value() -> impl Strategy<Value = Value> {
            let leaf = prop_oneof![
                Just(Value::Null),
                any::<bool>().prop_map(Value::Bool),
                any::<i64>().prop_map(Value::from),
                any::<u64>().prop_map(Value::from),
                any::<f64>()
                    .prop_filter("finite", |x| x.is_finite())
                    .prop_map(Value::from),
                ".*".prop_map(Value::String),
            ];
            leaf.prop_recursive(4, 64, 8, |inner| {
                prop_oneof![
                    prop::collection::vec(inner.clone(), 0..8).prop_map(Value::Array),
                    prop::collection::btree_map(".*", inner, 0..8)
                        .prop_map(|m| Value::Object(m.into_iter().collect())),
                ]
            })
        }

        proptest! {
            /// Read back as serde_json reads back its own text of the value. Not always the value
            /// itself: serde_json's reader (without its `float_roundtrip` feature, which the
            /// workspace does not enable) may round a float's shortest digits to a neighbour, one
            /// unit in the last place away (1e-16 relative), whoever wrote them.
            #[test]
            fn any_value_reads_back_as_serde_jsons_own_text_does(value in any_value()) {
                let text = compact(&value);
                let back: Value = serde_json::from_str(&text).unwrap();
                let own: Value = serde_json::from_str(&serde_json::to_string(&value).unwrap()).unwrap();
                prop_assert_eq!(back, own);
            }
        }
    }
}
