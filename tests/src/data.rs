//! The test data files, found from this crate's own directory (`CARGO_MANIFEST_DIR`, i.e.
//! `tests/`) whatever the working directory, and read at run time; every failure names the file.

use crate::csv::Csv;
use serde_json::Value;
use std::path::{Path, PathBuf};

/// The workspace root (the parent of `tests/`).
pub fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ sits in the workspace")
        .to_path_buf()
}

/// The path of `tests/data/<name>`, e.g. `data::path("block/seed_table_a3_2.csv")`.
pub fn path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("data")
        .join(name)
}

/// The text of any file, or a panic naming it.
#[track_caller]
pub fn read(path: &Path) -> String {
    match std::fs::read_to_string(path) {
        Ok(text) => text,
        Err(e) => panic!("{}: {e}", path.display()),
    }
}

/// The text of `tests/data/<name>`.
#[track_caller]
pub fn text(name: &str) -> String {
    read(&path(name))
}

/// The text of a file of the workspace, by its path from the root (`docs/case-format.md`).
#[track_caller]
pub fn workspace_text(name: &str) -> String {
    read(&workspace().join(name))
}

/// `tests/data/<name>` as a CSV table (see [`crate::csv`]).
#[track_caller]
pub fn csv(name: &str) -> Csv {
    let path = path(name);
    match Csv::parse(&path.display().to_string(), &read(&path)) {
        Ok(csv) => csv,
        Err(e) => panic!("{e}"),
    }
}

/// `tests/data/<name>` as a JSON value.
#[track_caller]
pub fn json(name: &str) -> Value {
    let path = path(name);
    match serde_json::from_str(&read(&path)) {
        Ok(v) => v,
        Err(e) => panic!("{}: {e}", path.display()),
    }
}
