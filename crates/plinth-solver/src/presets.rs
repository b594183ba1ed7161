//! Built-in cases (the seed paper's examples), embedded as JSON case files.
//!
//! Each preset is a case file under `crates/plinth-solver/presets/`, included at compile time so
//! the solver stays free of I/O. Add a line to [`PRESETS`] to register one.

/// `(name, JSON text)` of every built-in case, in the order `plinth presets` lists them.
const PRESETS: &[(&str, &str)] = &[
    ("paper-3dof", include_str!("../presets/paper-3dof.json")),
    (
        "paper-block-1.5m",
        include_str!("../presets/paper-block-1.5m.json"),
    ),
    (
        "paper-block-0.3m",
        include_str!("../presets/paper-block-0.3m.json"),
    ),
    ("paper-piles", include_str!("../presets/paper-piles.json")),
];

/// Names of the built-in cases.
pub fn names() -> Vec<&'static str> {
    PRESETS.iter().map(|(n, _)| *n).collect()
}

/// The JSON text of a built-in case, or `None` for an unknown name.
pub fn get(name: &str) -> Option<&'static str> {
    PRESETS.iter().find(|(n, _)| *n == name).map(|(_, j)| *j)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_parses_assembles_and_is_named_as_registered() {
        for name in names() {
            let case = crate::case::parse_case(get(name).unwrap()).unwrap();
            assert_eq!(case.name(), name);
            if let Err(p) = case.assemble() {
                // Kinds still being built report that; anything else is a broken preset.
                assert!(
                    p.iter()
                        .all(|p| p.message.contains("cannot be assembled yet")),
                    "{name}: {p:?}"
                );
            }
        }
        assert_eq!(get("no-such-case"), None);
    }
}
