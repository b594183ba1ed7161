//! Built-in cases (the seed paper's examples), embedded as JSON case files.
//!
//! Each preset is a case file under `crates/plinth-solver/presets/`, included at compile time so
//! the solver stays free of I/O. Add a line to [`PRESETS`] to register one.

/// `(name, title, JSON text)` of every built-in case, in the order `plinth presets` lists them.
/// The name (a slug) is the case's `name` field and what files and links carry; the title is what
/// people read in the page's case picker, a one-line summary of the case's `description`.
const PRESETS: &[(&str, &str, &str)] = &[
    (
        "paper-3dof",
        "Seed paper Eq. 14: a 3-DOF system under loads of three frequencies",
        include_str!("../presets/paper-3dof.json"),
    ),
    (
        "paper-block-1.5m",
        "Seed paper: engine on a 1.5 m block on soil",
        include_str!("../presets/paper-block-1.5m.json"),
    ),
    (
        "paper-block-0.3m",
        "Seed paper: engine on a 0.3 m block on soil",
        include_str!("../presets/paper-block-0.3m.json"),
    ),
    (
        "paper-piles",
        "Seed paper: engine on a 1.5 m block on four piles",
        include_str!("../presets/paper-piles.json"),
    ),
    (
        "two-machines",
        "Illustrative: a fan and a compressor at their own speeds on one block on soil",
        include_str!("../presets/two-machines.json"),
    ),
];

/// Names of the built-in cases.
pub fn names() -> Vec<&'static str> {
    PRESETS.iter().map(|(n, _, _)| *n).collect()
}

/// The JSON text of a built-in case, or `None` for an unknown name.
pub fn get(name: &str) -> Option<&'static str> {
    PRESETS
        .iter()
        .find(|(n, _, _)| *n == name)
        .map(|(_, _, j)| *j)
}

/// The title people read for a built-in case (e.g. "Seed paper: engine on a 1.5 m block on
/// soil"), or `None` for an unknown name.
pub fn title(name: &str) -> Option<&'static str> {
    PRESETS
        .iter()
        .find(|(n, _, _)| *n == name)
        .map(|(_, t, _)| *t)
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
        assert_eq!(title("no-such-case"), None);
    }

    /// Each title is drawn from its case's description: every number in it (a depth, a count in
    /// figures) and its pile or soil support are said there too, and no two titles are alike.
    #[test]
    fn every_title_summarises_its_description() {
        let words = [
            "block", "soil", "piles", "3-DOF", "Eq. 14", "1.5 m", "0.3 m", "engine",
        ];
        let mut titles = Vec::new();
        for name in names() {
            let title = title(name).unwrap();
            let doc: serde_json::Value = serde_json::from_str(get(name).unwrap()).unwrap();
            let description = doc["description"].as_str().unwrap();
            for word in words.iter().filter(|w| title.contains(**w)) {
                let said = match *word {
                    "engine" => "Kirloskar",
                    "piles" => "piles",
                    w => w,
                };
                assert!(
                    description.contains(said),
                    "{name}: `{word}` is not in its description"
                );
            }
            assert!(
                title.starts_with("Seed paper") || title.starts_with("Illustrative"),
                "{name}: {title}"
            );
            titles.push(title);
        }
        titles.sort_unstable();
        titles.dedup();
        assert_eq!(titles.len(), names().len(), "two presets share a title");
    }
}
