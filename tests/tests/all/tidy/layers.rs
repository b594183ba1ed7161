//! The solver's layers (ARCHITECTURE.md, codemap): the domain modules (the physics and the
//! numerics) know nothing of the case format or of the analysis built on them; the case format
//! knows nothing of its assembly, the analysis, the sweep or the report; the report sits on top.
//!
//! A module "imports" another when its code names it by a path: `use crate::…` (any group of a
//! `use` tree), `crate::x::…`, `super::…` or `self::…` resolved from where it is written, and, in
//! the benches, `plinth_solver::x::…`. Comments, doc links and string literals do not count.

use super::{check, sources, Source};

const SOLVER_SRC: &str = "crates/plinth-solver/src";

/// The domain modules: what the case format, the assembly and the analysis are built from.
const DOMAIN: [&str; 18] = [
    "batter",
    "block",
    "piles",
    "soil",
    "mass",
    "novak",
    "plane_strain",
    "rigid",
    "bessel",
    "stability",
    "fourier",
    "steady_state",
    "signal",
    "complex_lu",
    "integrate",
    "load",
    "system",
    "number",
];

/// The solver's module of a file under its `src/`: `case/block.rs` → `case::block`, `case/mod.rs`
/// → `case`, `lib.rs` → the root; `None` outside `src/` (benches).
fn module_of(source: &Source) -> Option<Vec<String>> {
    let inside = source.rel.strip_prefix(SOLVER_SRC)?.strip_prefix('/')?;
    let mut parts: Vec<String> = inside
        .trim_end_matches(".rs")
        .split('/')
        .map(str::to_string)
        .collect();
    if parts.last().is_some_and(|p| p == "mod" || p == "lib") {
        parts.pop();
    }
    Some(parts)
}

/// Every reference from a solver file to a top-level module of the solver among `banned`, as
/// `file:line: names `path``.
fn imports_of(source: &Source, banned: &[&str]) -> Vec<String> {
    let module = module_of(source);
    source
        .module_refs(module.as_deref(), Some("plinth_solver"))
        .into_iter()
        .filter(|r| banned.contains(&r.top.as_str()))
        .map(|r| format!("{}: names `{}`", source.loc(r.at), r.path))
        .collect()
}

#[test]
fn the_case_format_does_not_import_what_is_built_on_it() {
    let mut findings = Vec::new();
    for source in sources(&format!("{SOLVER_SRC}/case")) {
        findings.extend(imports_of(
            &source,
            &["analysis", "sweep", "report", "assemble"],
        ));
    }
    check(
        "nothing under crates/plinth-solver/src/case/ imports `analysis`, `sweep`, `report` or \
         `assemble`: the case format is read and validated without the layers built on it",
        &findings,
    );
}

#[test]
fn the_domain_modules_do_not_import_the_case_format_or_the_analysis() {
    let solver = sources(SOLVER_SRC);
    let mut findings = Vec::new();
    for name in DOMAIN {
        let file = format!("{SOLVER_SRC}/{name}.rs");
        let folder = format!("{SOLVER_SRC}/{name}/");
        let files: Vec<&Source> = solver
            .iter()
            .filter(|s| s.rel == file || s.rel.starts_with(&folder))
            .collect();
        assert!(
            !files.is_empty(),
            "the domain module `{name}` is neither {file} nor {folder}: update this rule's list"
        );
        for source in files {
            findings.extend(imports_of(
                source,
                &["case", "assemble", "analysis", "sweep", "report"],
            ));
        }
    }
    check(
        "the solver's domain modules (block, piles, soil, mass, novak, plane_strain, rigid, \
         bessel, stability, fourier, steady_state, signal, complex_lu, integrate, load, system) \
         do not import `case`, `assemble`, `analysis`, `sweep` or `report`: they are what those \
         are built from",
        &findings,
    );
}

#[test]
fn nothing_in_the_solver_imports_the_report() {
    let mut findings = Vec::new();
    for dir in [SOLVER_SRC, "crates/plinth-solver/benches"] {
        for source in sources(dir) {
            if source.rel != format!("{SOLVER_SRC}/report.rs") {
                findings.extend(imports_of(&source, &["report"]));
            }
        }
    }
    check(
        "nothing in plinth-solver imports `report` but report.rs itself: the report sits on top \
         of the solver (the CLI and the page call it)",
        &findings,
    );
}
