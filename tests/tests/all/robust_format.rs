//! Issue 12, the format's share: case files the format does not define are refused, each with
//! one message in an engineer's words naming the field; sweep paths are strict and integer
//! fields sweepable. The cases are files under `tests/data/robustness/format/`.

use plinth_solver::analysis::AnalysisOptions;
use plinth_solver::case::parse_case;
use plinth_solver::sweep::{sweep, PathError, SweepOptions};
use plinth_tests::data;

/// Words of serde and Rust that no message may show an engineer.
const RUST_WORDS: [&str; 12] = [
    "invalid type",
    "invalid length",
    "expected f64",
    "u32",
    "usize",
    "untagged",
    "struct ",
    "variant",
    "trailing characters",
    "expected value",
    "sequence",
    "map",
];

#[test]
fn malformed_cases_are_refused_in_words_naming_the_field() {
    // (file, failure of issue 12, the field named, the message). Before the fix: the first two
    // were accepted (read as the fields in order) or "invalid length 6, expected struct TableSpec
    // with 7 elements"; the duplicate key was accepted (the last won); the others were serde's
    // words ("trailing characters", "data did not match any variant of untagged enum PointRef",
    // "invalid type: string \"deep\", expected f64", "missing field `size_x`" under `block`,
    // "expected value").
    let table: [(&str, u8, &str, &str); 9] = [
        ("soil-as-a-list.json", 7, "soil",
         "must be an object of named fields {\"name\": value, ...} (Soil), not a list of values"),
        ("table-as-a-list.json", 7, "loads[0].law.table",
         "must be an object of named fields {\"name\": value, ...} (Table), not a list of values"),
        ("duplicate-key.json", 7, "soil.density",
         "is given twice in the same object: give each field once"),
        ("centre-with-four-entries.json", 6, "block.centre",
         "has more than 3 entries: it must hold exactly 3"),
        ("point-neither-name-nor-position.json", 6, "loads[0].point",
         "must be the name of a unit or output point (text), or a position [x, y, z] in m"),
        ("depth-as-text.json", 6, "block.depth",
         "must be a number in m above 0, not the text \"deep\""),
        ("missing-size-x.json", 6, "block.size_x",
         "is missing: it must hold a number in m above 0"),
        ("choice-as-a-number.json", 6, "soil.inertia_axes",
         "must be one of \"combined_cg\", \"base\""),
        ("syntax-expected-value.json", 6, "line 1 column 27",
         "a value was expected here: a number, \"text\", true, false, null, a list [...] or an object {...}"),
    ];
    for (file, failure, field, message) in table {
        let text = data::text(&format!("robustness/format/{file}"));
        let problem = parse_case(&text).expect_err(file);
        assert_eq!(
            problem.field, field,
            "{file} (failure {failure}): {problem}"
        );
        assert_eq!(problem.message, message, "{file} (failure {failure})");
        for words in RUST_WORDS {
            assert!(
                !problem.message.contains(words),
                "{file}: `{words}` in {problem}"
            );
        }
    }
}

fn options() -> SweepOptions {
    SweepOptions {
        analysis: AnalysisOptions::sweep_dofs_only(),
        shortcuts: false,
    }
}

#[test]
fn sweep_paths_are_strict() {
    // Issue 12, failure 7: `soil..shear_modulus` was read as `soil.shear_modulus`.
    let doc = data::json("robustness/format/piles-on-a-grid.json");
    for path in [
        "soil..shear_modulus",
        "units[0][mass]",
        ".soil",
        "soil.",
        "piles.[0]",
    ] {
        match sweep(&doc, None, path, &[1.0], &options()) {
            Err(PathError::Malformed(e)) => {
                assert!(e.to_string().starts_with(&format!("`{path}`: ")), "{e}")
            }
            other => panic!("{path}: {:?}", other.map(|p| p.len())),
        }
    }
}

#[test]
fn an_integer_field_can_be_swept() {
    // Issue 12, failure 7: every swept value was written as a float, which `piles.grid.rows`
    // refused ("expected u32"); a whole value is now written as an integer for a count.
    let doc = data::json("robustness/format/piles-on-a-grid.json");
    let points = sweep(&doc, None, "piles.grid.rows", &[1.0, 2.0, 2.5], &options()).unwrap();
    for p in &points[..2] {
        assert!(
            p.outcome.is_ok(),
            "rows = {}: {:?}",
            p.value,
            p.outcome.as_ref().err()
        );
    }
    let Err(plinth_solver::sweep::PointFailure::Invalid(problems)) = &points[2].outcome else {
        panic!("rows = 2.5 is not a count");
    };
    assert_eq!(problems[0].field, "piles.grid.rows");
    assert_eq!(
        problems[0].message,
        "must be a whole number of at least 1, not 2.5"
    );
}
