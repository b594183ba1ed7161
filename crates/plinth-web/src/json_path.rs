//! Dotted paths into the case JSON (`soil.shear_modulus`, `units[2].mass`): the page's field ids,
//! and the `field` of the solver's input problems.
//!
//! Paths are parsed, read and written by the solver's [`plinth_solver::case::path`] (re-exported
//! here, with the parent of a path and where below a path a problem is, in words); this module
//! adds what only the page needs: the DOM ids.

pub use plinth_solver::case::path::{describe_below, get, parent, parse, set, Step};

/// A DOM-safe id for a path: `soil.shear_modulus` → `field-soil-shear_modulus`,
/// `units[2].mass` → `field-units-2-mass`.
pub fn dom_id(path: &str) -> String {
    let mut id = String::from("field-");
    for c in path.chars() {
        match c {
            '.' | '[' => id.push('-'),
            ']' => {}
            c => id.push(c),
        }
    }
    id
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
        assert_eq!(dom_id("units[2].mass"), "field-units-2-mass");
        assert_eq!(dom_id("soil.shear_modulus"), "field-soil-shear_modulus");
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
}
