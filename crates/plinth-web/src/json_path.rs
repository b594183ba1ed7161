//! Dotted paths into the case JSON (`soil.shear_modulus`, `units[2].mass`): the page's field ids,
//! and the `field` of the solver's input problems.
//!
//! Paths are parsed, read and written by the solver's [`plinth_solver::case::path`] (re-exported
//! here, with the parent of a path and where below a path a problem is, in words); this module
//! adds what only the page needs: the DOM ids.

pub use plinth_solver::case::path::{
    child_key, describe_below, get, parent, parse, set, split_last, Step,
};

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

    #[test]
    fn dom_ids_are_the_path_with_dashes() {
        assert_eq!(dom_id("units[2].mass"), "field-units-2-mass");
        assert_eq!(dom_id("soil.shear_modulus"), "field-soil-shear_modulus");
    }
}
