//! The repository as files: source files small enough to read, and a repository that stands on
//! its own (no reference to the project's former sibling folders or files, and every
//! `docs/….md §N` citation naming a numbered heading of that document).

use super::{check, in_tests_folder, rust_files};
use plinth_tests::data::{read, workspace};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

const MAX_LINES: usize = 900;

#[test]
fn no_source_file_is_over_900_lines() {
    let root = workspace();
    let mut findings = Vec::new();
    let mut files = rust_files(&root.join("crates"));
    files.sort();
    for file in files {
        let rel = rel(&root, &file);
        if in_tests_folder(&rel) {
            continue;
        }
        let lines = read(&file).lines().count();
        if lines > MAX_LINES {
            findings.push(format!(
                "{rel}:{}: the file goes on to line {lines}",
                MAX_LINES + 1
            ));
        }
    }
    check(
        "no source file under crates/ is over 900 lines (its inline `#[cfg(test)] mod tests` \
         included; files under a `tests/` folder excepted): split it by job",
        &findings,
    );
}

/// `file` from the workspace root, with `/` separators.
fn rel(root: &Path, file: &Path) -> String {
    let inside = file.strip_prefix(root).unwrap_or(file);
    let parts: Vec<String> = inside
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    parts.join("/")
}

/// The files git tracks (`git ls-files`), from the workspace root; without git (a source
/// archive), every file but build output and hidden folders.
fn tracked_files() -> Vec<String> {
    let root = workspace();
    let listed = std::process::Command::new("git")
        .arg("-C")
        .arg(&root)
        .args(["ls-files", "-z"])
        .output();
    if let Ok(out) = listed {
        if out.status.success() {
            return String::from_utf8_lossy(&out.stdout)
                .split('\0')
                .filter(|f| !f.is_empty())
                .map(str::to_string)
                .collect();
        }
    }
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for entry in std::fs::read_dir(dir).into_iter().flatten().flatten() {
            let path = entry.path();
            let name = entry.file_name().to_string_lossy().into_owned();
            if path.is_dir() {
                if name != "target" && name != "dist" && !name.starts_with('.') {
                    walk(&path, out);
                }
            } else {
                out.push(path);
            }
        }
    }
    let mut files = Vec::new();
    walk(&root, &mut files);
    let mut files: Vec<String> = files.iter().map(|f| rel(&root, f)).collect();
    files.sort();
    files
}

/// The tracked files but Cargo.lock, with their text (lossy for bytes that are not UTF-8; files
/// deleted from the work tree are left out).
fn tracked_texts() -> Vec<(String, String)> {
    let root = workspace();
    tracked_files()
        .into_iter()
        .filter(|f| f != "Cargo.lock")
        .filter_map(|f| {
            let bytes = std::fs::read(root.join(&f)).ok()?;
            Some((f, String::from_utf8_lossy(&bytes).into_owned()))
        })
        .collect()
}

#[test]
fn no_tracked_file_refers_to_what_lies_outside_the_repository() {
    // Spelled in two pieces, so that this file does not refer to them itself.
    let outside = [
        concat!("..", "/shared"),
        concat!("FORMULAS", ".md"),
        concat!("TOOLCHAIN", ".md"),
    ];
    let mut findings = Vec::new();
    for (file, text) in tracked_texts() {
        for (n, line) in text.lines().enumerate() {
            for name in outside {
                if line.contains(name) {
                    findings.push(format!("{file}:{}: refers to `{name}`", n + 1));
                }
            }
        }
    }
    let rule = format!(
        "the repository stands on its own: no tracked file (Cargo.lock aside) refers to `{}`, \
         `{}` or `{}`, which lie outside it; docs/ holds what they held",
        outside[0], outside[1], outside[2]
    );
    check(&rule, &findings);
}

/// The section numbers of a document's headings: `## 2. Choosing` → `2`, `### 2.3 Pile-head
/// constants` → `2.3`, `#### 2.5.1 …` → `2.5.1`.
fn section_numbers(text: &str) -> Vec<String> {
    text.lines()
        .filter_map(|line| {
            let title = line.strip_prefix('#')?.trim_start_matches('#');
            let first = title.strip_prefix(' ')?.split_whitespace().next()?;
            let number = first.strip_suffix('.').unwrap_or(first);
            let numbered = !number.is_empty()
                && number
                    .split('.')
                    .all(|p| !p.is_empty() && p.chars().all(|c| c.is_ascii_digit()));
            numbered.then(|| number.to_string())
        })
        .collect()
}

/// A section number at the start of `rest` (`2.3` of `2.3, …`; `5` of `5.`), and its length in
/// bytes.
fn number_at(rest: &str) -> Option<(String, usize)> {
    let mut end = 0;
    let bytes = rest.as_bytes();
    loop {
        let start = end;
        while end < bytes.len() && bytes[end].is_ascii_digit() {
            end += 1;
        }
        if end == start {
            return None; // no digit (`§X`), or a dot not followed by one
        }
        if end + 1 < bytes.len() && bytes[end] == b'.' && bytes[end + 1].is_ascii_digit() {
            end += 1;
        } else {
            return Some((rest[..end].to_string(), end));
        }
    }
}

/// The citations `docs/<name>.md §N` in a line: the document and the section numbers cited (a
/// range `§3.2–3.3` gives both ends; `§1.2, §1.8` and `§2.3 and §2.5` cite each).
fn citations(line: &str) -> Vec<(String, Vec<String>)> {
    let mut out = Vec::new();
    for (at, _) in line.match_indices("docs/") {
        let rest = &line[at..];
        let name_len = rest
            .find(|c: char| !(c.is_ascii_alphanumeric() || "-_./".contains(c)))
            .unwrap_or(rest.len());
        let doc = rest[..name_len].trim_end_matches('.');
        if !doc.ends_with(".md") {
            continue;
        }
        let mut rest = rest[doc.len()..]
            .trim_start_matches('`')
            .trim_start_matches(' ');
        let mut sections = Vec::new();
        while let Some(after) = rest.strip_prefix('§') {
            let Some((number, len)) = number_at(after) else {
                break;
            };
            sections.push(number);
            rest = &after[len..];
            if let Some(end) = rest.strip_prefix('–').or_else(|| rest.strip_prefix('-')) {
                if let Some((number, len)) = number_at(end) {
                    sections.push(number);
                    rest = &end[len..];
                }
            }
            rest = [", ", "; ", " and ", ","]
                .iter()
                .find_map(|sep| rest.strip_prefix(sep).filter(|r| r.starts_with('§')))
                .unwrap_or(rest);
        }
        if !sections.is_empty() {
            out.push((doc.to_string(), sections));
        }
    }
    out
}

#[test]
fn every_docs_section_cited_is_a_heading_of_that_doc() {
    let root = workspace();
    let mut headings: HashMap<String, Option<Vec<String>>> = HashMap::new();
    let mut findings = Vec::new();
    let mut cited = 0;
    for (file, text) in tracked_texts() {
        for (n, line) in text.lines().enumerate() {
            for (doc, sections) in citations(line) {
                let numbers = headings.entry(doc.clone()).or_insert_with(|| {
                    let text = std::fs::read_to_string(root.join(&doc)).ok()?;
                    Some(section_numbers(&text))
                });
                for section in sections {
                    cited += 1;
                    match numbers {
                        None => findings.push(format!(
                            "{file}:{}: cites `{doc} §{section}`, but there is no {doc}",
                            n + 1
                        )),
                        Some(numbers) if !numbers.contains(&section) => findings.push(format!(
                            "{file}:{}: cites `{doc} §{section}`, but {doc} has no heading \
                                 numbered {section}",
                            n + 1
                        )),
                        Some(_) => {}
                    }
                }
            }
        }
    }
    assert!(
        cited > 50,
        "only {cited} `docs/….md §N` citations found: has the citation style changed?"
    );
    check(
        "every `docs/<doc>.md §N` citation names a numbered heading of that document (`## 2. …`, \
         `### 2.3 …`)",
        &findings,
    );
}

#[test]
fn citations_and_headings_are_read_as_written() {
    let cited = citations(
        "see docs/theory.md §1.2, §1.8 and `docs/setup.md` §3.2–3.3; docs/theory.md §2.2. \
         docs/theory.md §X, docs/setup.md §5).",
    );
    let expected = [
        ("docs/theory.md", &["1.2", "1.8"][..]),
        ("docs/setup.md", &["3.2", "3.3"]),
        ("docs/theory.md", &["2.2"]),
        ("docs/setup.md", &["5"]),
    ];
    let expected: Vec<(String, Vec<String>)> = expected
        .iter()
        .map(|(d, s)| (d.to_string(), s.iter().map(|x| x.to_string()).collect()))
        .collect();
    assert_eq!(cited, expected);
    assert_eq!(
        section_numbers("# Title\n## 0. Conventions\n### Units\n### 2.3 Pile\n#### 2.5.1 T [U]\n"),
        ["0", "2.3", "2.5.1"]
    );
}
