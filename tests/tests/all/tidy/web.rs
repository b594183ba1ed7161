//! What the page does not do itself: solve (it calls the solver's analysis and sweep), or read
//! the dotted field paths (it calls the solver's `case::path`, re-exported by `json_path.rs`).

use super::{check, in_tests_folder, sources, Source};

const WEB: &str = "crates/plinth-web";

/// The solver's harmonic solve, below the analysis: its functions and its stiffness type.
const SOLVE_FUNCTIONS: [&str; 4] = [
    "solve_spectrum",
    "steady_state",
    "steady_state_linear",
    "load_spectrum",
];

#[test]
fn the_page_does_not_call_the_harmonic_solve() {
    let mut findings = Vec::new();
    for source in sources(WEB) {
        for u in source.use_paths() {
            let s = &u.segments;
            let item = s.last().map(String::as_str).unwrap_or_default();
            let module = s.len().checked_sub(2).map_or("", |k| s[k].as_str());
            let solve = match module {
                "steady_state" => SOLVE_FUNCTIONS.contains(&item) || item == "Stiffness",
                "fourier" => item == "load_spectrum",
                _ => false,
            };
            if solve {
                findings.push(format!("{}: imports `{}`", source.loc(u.at), s.join("::")));
            }
        }
        for name in SOLVE_FUNCTIONS {
            for at in source.calls(name, 0, source.bare.len()) {
                findings.push(format!("{}: calls `{name}`", source.loc(at)));
            }
        }
        for at in source.words("Stiffness") {
            if source.bare[at + "Stiffness".len()..].starts_with(&[':', ':']) {
                findings.push(format!("{}: uses `Stiffness::`", source.loc(at)));
            }
        }
    }
    findings.dedup();
    check(
        "plinth-web does not call the solver's harmonic solve (`solve_spectrum`, \
         `steady_state::steady_state`, `steady_state_linear`, `load_spectrum`, `Stiffness::`): \
         it solves through `analysis` and `sweep` only",
        &findings,
    );
}

/// String methods that can take a path apart.
const STR_METHODS: [&str; 25] = [
    "split",
    "rsplit",
    "split_once",
    "rsplit_once",
    "splitn",
    "rsplitn",
    "split_terminator",
    "rsplit_terminator",
    "split_inclusive",
    "find",
    "rfind",
    "match_indices",
    "rmatch_indices",
    "matches",
    "rmatches",
    "strip_prefix",
    "strip_suffix",
    "trim_start_matches",
    "trim_end_matches",
    "trim_matches",
    "starts_with",
    "ends_with",
    "contains",
    "replace",
    "replacen",
];

/// Of [`STR_METHODS`], those that cut a text at a pattern or find it: with `'.'` they split a
/// path into keys (with `'.'` elsewhere, a number is trimmed or tested: `units.rs`).
const CUTTING: [&str; 13] = [
    "split",
    "rsplit",
    "split_once",
    "rsplit_once",
    "splitn",
    "rsplitn",
    "split_terminator",
    "rsplit_terminator",
    "split_inclusive",
    "find",
    "rfind",
    "match_indices",
    "rmatch_indices",
];

/// The literal arguments of the call whose `(` is at `open`: each char literal's or string
/// literal's text (inside an array too), with its offset. Closures and variables are not read.
fn literal_args(source: &Source, open: usize) -> Vec<(char, String, usize)> {
    let Some(close) = source.matching(open) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    let mut i = open + 1;
    let mut depth = 0;
    while i < close {
        let c = source.bare[i];
        match c {
            '(' | '{' => depth += 1,
            ')' | '}' => depth -= 1,
            '|' if depth == 0 => break, // a closure: not a literal pattern
            '\'' | '"' if depth == 0 => {
                let end = (i + 1..close)
                    .find(|&k| source.bare[k] == c)
                    .unwrap_or(close);
                out.push((c, source.code[i + 1..end].iter().collect(), i));
                i = end;
            }
            _ => {}
        }
        i += 1;
    }
    out
}

/// Whether a string literal reads as a piece of a dotted path: a bracket, or a dot next to a
/// key's letter (`.values`, `piles.layout[`); `0.` or `1.5` are not.
fn path_like(text: &str) -> bool {
    let chars: Vec<char> = text.chars().collect();
    let key = |c: Option<&char>| c.is_some_and(|c| c.is_ascii_alphabetic() || *c == '_');
    chars.iter().any(|c| *c == '[' || *c == ']')
        || (0..chars.len()).any(|k| {
            chars[k] == '.'
                && (key(chars.get(k + 1)) || key(k.checked_sub(1).and_then(|p| chars.get(p))))
        })
}

#[test]
fn the_page_reads_paths_only_through_the_solvers_parser() {
    let mut findings = Vec::new();
    for source in sources(WEB) {
        if in_tests_folder(&source.rel) {
            continue;
        }
        let json_path = source.rel == format!("{WEB}/src/json_path.rs");
        // A bracket as a char: the path's index syntax (json_path.rs derives DOM ids from it).
        for i in 0..source.bare.len().saturating_sub(2) {
            let quoted = source.bare[i] == '\'' && source.bare[i + 2] == '\'';
            if quoted && matches!(source.code[i + 1], '[' | ']') && !json_path && !source.in_test(i)
            {
                findings.push(format!(
                    "{}: the char `{}` (path index syntax)",
                    source.loc(i),
                    source.code[i + 1]
                ));
            }
        }
        // A string method given a piece of path syntax.
        for method in STR_METHODS {
            for at in source.words(method) {
                let open = source.skip_ws(at + method.len());
                let is_method = at > 0 && source.bare[at - 1] == '.';
                if !is_method || source.bare.get(open) != Some(&'(') || source.in_test(at) {
                    continue;
                }
                for (quote, text, lit) in literal_args(&source, open) {
                    let dot = text == "." && CUTTING.contains(&method);
                    let bracket = quote == '\'' && (text == "[" || text == "]");
                    let path = quote == '"' && path_like(&text);
                    if (dot || path) && !bracket {
                        let q = quote;
                        findings.push(format!(
                            "{}: `.{method}({q}{text}{q})` (takes a path apart by hand)",
                            source.loc(lit)
                        ));
                    }
                }
            }
        }
        if json_path {
            for f in source.functions() {
                if f.name != "dom_id" && !source.in_test(f.at) {
                    findings.push(format!(
                        "{}: json_path.rs defines `{}` (it only re-exports the solver's \
                         `case::path` and derives DOM ids: `dom_id`)",
                        source.loc(f.at),
                        f.name
                    ));
                }
            }
            for u in source.use_paths() {
                let from_solver = u.segments.starts_with(&[
                    "plinth_solver".to_string(),
                    "case".to_string(),
                    "path".to_string(),
                ]);
                if !from_solver && !source.in_test(u.at) {
                    findings.push(format!(
                        "{}: json_path.rs uses `{}` (it only re-exports the solver's `case::path`)",
                        source.loc(u.at),
                        u.segments.join("::")
                    ));
                }
            }
        }
    }
    check(
        "plinth-web has no dotted-path parser of its own: outside tests, no `'['`/`']'` (but \
         json_path.rs's DOM ids), no `split('.')`/`find('.')` and the like, no string method \
         given path text (`\"piles.layout[\"`, `\".values\"`); it reads paths with \
         `plinth_solver::case::path` (re-exported by json_path.rs, which adds only `dom_id`)",
        &findings,
    );
}

/// The page's wasm is built with `-Zfmt-debug=none` (`cargo xtask`'s `WASM_RUSTFLAGS`): a `{:?}`
/// there writes nothing. So no code that reaches the page formats with `Debug` outside tests:
/// what it shows is words, and what it compares (a signature of the view) is built by hand.
#[test]
fn the_page_and_the_solver_never_format_with_debug_outside_tests() {
    let mut findings = Vec::new();
    for dir in [WEB, "crates/plinth-solver"] {
        for source in sources(dir) {
            let file = source.rel.rsplit('/').next().unwrap_or_default();
            let test_file = file == "tests.rs" || file.ends_with("_tests.rs");
            // Only what is compiled into the page: the crates' `src/` (not examples or benches).
            if in_tests_folder(&source.rel) || test_file || !source.rel.contains("/src/") {
                continue;
            }
            let code = &source.code;
            for i in 0..code.len() {
                let debug = code[i..].starts_with(&[':', '?', '}'])
                    || code[i..].starts_with(&[':', '#', '?', '}']);
                if debug && !source.in_test(i) {
                    findings.push(format!("{}: formats with `{{:?}}`", source.loc(i)));
                }
            }
        }
    }
    check(
        "plinth-web and plinth-solver format nothing with `{:?}` outside tests (the page's \
         wasm is built with -Zfmt-debug=none, so it would show nothing)",
        &findings,
    );
}
