//! A light reading of Rust source for the tidy rules: the text with its comments blanked (and, for
//! reading paths and braces, the insides of its string and char literals blanked too), at the same
//! offsets, so that every finding keeps its line; `use` trees expanded into full paths; inline
//! modules, functions, loops and test code found by their braces.
//!
//! Not a parser: enough for this workspace's code, which rustfmt keeps regular. Offsets are in
//! `char`s.

use std::path::Path;

/// One source file, read.
pub struct Source {
    /// Its path from the workspace root, with `/` separators (for messages).
    pub rel: String,
    /// The text with comments blanked; string and char literals kept.
    pub code: Vec<char>,
    /// The text with comments and the insides of string and char literals blanked (the quotes
    /// stay).
    pub bare: Vec<char>,
    line_starts: Vec<usize>,
    test_spans: Vec<(usize, usize)>,
    inline_mods: Vec<(String, usize, usize)>,
    use_spans: Vec<(usize, usize)>,
}

/// A full path named by a `use` declaration (`use a::{b, c::d}` names `a::b` and `a::c::d`;
/// `a::{self}` names `a`; a glob ends in `*`), with the offset of its last segment.
pub struct UsePath {
    pub segments: Vec<String>,
    pub at: usize,
}

/// A function item: its name, where the name is, and its body's braces (inclusive).
pub struct FnItem {
    pub name: String,
    pub at: usize,
    pub body: (usize, usize),
}

/// A reference to a module of a crate: `top` is the crate's top-level module named (`analysis`
/// for `crate::analysis::analyze`), `at` where the path is.
pub struct ModuleRef {
    pub top: String,
    pub path: String,
    pub at: usize,
}

pub fn is_ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

impl Source {
    /// Read `file`, naming it by its path from `root`.
    pub fn read(root: &Path, file: &Path) -> Source {
        let text = plinth_tests::data::read(file);
        let rel = file
            .strip_prefix(root)
            .unwrap_or(file)
            .components()
            .map(|c| c.as_os_str().to_string_lossy().into_owned())
            .collect::<Vec<_>>()
            .join("/");
        Source::new(rel, &text)
    }

    /// A source from its text (`rel` names it in messages).
    pub fn new(rel: String, text: &str) -> Source {
        let chars: Vec<char> = text.chars().collect();
        let (code, bare) = blank(&chars);
        let mut line_starts = vec![0];
        for (i, c) in chars.iter().enumerate() {
            if *c == '\n' {
                line_starts.push(i + 1);
            }
        }
        let mut s = Source {
            rel,
            code,
            bare,
            line_starts,
            test_spans: Vec::new(),
            inline_mods: Vec::new(),
            use_spans: Vec::new(),
        };
        s.test_spans = s.find_test_spans();
        s.inline_mods = s.find_inline_mods();
        s.use_spans = s.find_use_spans();
        s
    }

    /// The 1-based line of offset `at`.
    pub fn line(&self, at: usize) -> usize {
        self.line_starts.partition_point(|&s| s <= at)
    }

    /// `rel:line` of offset `at`, for messages.
    pub fn loc(&self, at: usize) -> String {
        format!("{}:{}", self.rel, self.line(at))
    }

    /// Whether offset `at` is in test code: an item under `#[cfg(test)]` or `#[test]`.
    pub fn in_test(&self, at: usize) -> bool {
        self.test_spans.iter().any(|&(a, b)| a <= at && at <= b)
    }

    /// Whether the word `word` (whole identifier) starts at `i` of the blanked text.
    pub fn word_at(&self, i: usize, word: &str) -> bool {
        let w: Vec<char> = word.chars().collect();
        let b = &self.bare;
        i + w.len() <= b.len()
            && b[i..i + w.len()] == w[..]
            && (i == 0 || !is_ident(b[i - 1]))
            && b.get(i + w.len()).is_none_or(|c| !is_ident(*c))
    }

    /// Every offset where the word `word` starts (comments and literals excluded).
    pub fn words(&self, word: &str) -> Vec<usize> {
        let first = word.chars().next().expect("a word");
        (0..self.bare.len())
            .filter(|&i| self.bare[i] == first && self.word_at(i, word))
            .collect()
    }

    /// The offset of the first character at or after `i` that is not white space.
    pub fn skip_ws(&self, mut i: usize) -> usize {
        while i < self.bare.len() && self.bare[i].is_whitespace() {
            i += 1;
        }
        i
    }

    /// The identifier starting at `i` (after white space), and the offset after it.
    pub fn ident(&self, i: usize) -> Option<(String, usize)> {
        let i = self.skip_ws(i);
        let mut j = i;
        while j < self.bare.len() && is_ident(self.bare[j]) {
            j += 1;
        }
        (j > i).then(|| (self.bare[i..j].iter().collect(), j))
    }

    /// The offset of the bracket closing the one at `open` (`(`, `[` or `{`).
    pub fn matching(&self, open: usize) -> Option<usize> {
        let mut depth = 0usize;
        for (k, &c) in self.bare.iter().enumerate().skip(open) {
            match c {
                '(' | '[' | '{' => depth += 1,
                ')' | ']' | '}' => {
                    depth = depth.checked_sub(1)?;
                    if depth == 0 {
                        return Some(k);
                    }
                }
                _ => {}
            }
        }
        None
    }

    /// The first `{` (returned as `Ok`) or `;` (as `Err`) at or after `i`, outside parentheses and
    /// square brackets: the start of the body of the item or expression head at `i`.
    fn body_start(&self, mut i: usize) -> Option<Result<usize, usize>> {
        while i < self.bare.len() {
            match self.bare[i] {
                '{' => return Some(Ok(i)),
                ';' => return Some(Err(i)),
                '(' | '[' => i = self.matching(i)?,
                _ => {}
            }
            i += 1;
        }
        None
    }

    /// Items under `#[cfg(test)]` or `#[test]`: from the attribute to the end of the item.
    fn find_test_spans(&self) -> Vec<(usize, usize)> {
        let mut spans = Vec::new();
        for (i, _) in self.bare.iter().enumerate().filter(|(_, c)| **c == '#') {
            let open = self.skip_ws(i + 1);
            if self.bare.get(open) != Some(&'[') {
                continue;
            }
            let Some(close) = self.matching(open) else {
                continue;
            };
            let attr: String = self.bare[open + 1..close]
                .iter()
                .filter(|c| !c.is_whitespace())
                .collect();
            if attr != "test" && attr != "cfg(test)" {
                continue;
            }
            let end = match self.body_start(close + 1) {
                Some(Ok(brace)) => self.matching(brace),
                Some(Err(semi)) => Some(semi),
                None => None,
            };
            spans.push((i, end.unwrap_or(self.bare.len())));
        }
        spans
    }

    /// Inline modules `mod name { … }`: their names and braces.
    fn find_inline_mods(&self) -> Vec<(String, usize, usize)> {
        let mut mods = Vec::new();
        for at in self.words("mod") {
            let Some((name, after)) = self.ident(at + 3) else {
                continue;
            };
            let brace = self.skip_ws(after);
            if self.bare.get(brace) == Some(&'{') {
                if let Some(end) = self.matching(brace) {
                    mods.push((name, brace, end));
                }
            }
        }
        mods
    }

    /// `use` declarations: from the keyword to their `;`.
    fn find_use_spans(&self) -> Vec<(usize, usize)> {
        self.words("use")
            .into_iter()
            .filter_map(|at| {
                let end = (at..self.bare.len()).find(|&k| self.bare[k] == ';')?;
                Some((at, end))
            })
            .collect()
    }

    /// Every path named by a `use` declaration.
    pub fn use_paths(&self) -> Vec<UsePath> {
        let mut out = Vec::new();
        for &(at, end) in &self.use_spans {
            let tokens = self.tokens(at + 3, end);
            let mut k = 0;
            use_tree(&tokens, &mut k, &[], &mut out);
        }
        out
    }

    /// Tokens of a `use` tree between `from` and `to`: identifiers and `::`, `{`, `}`, `,`, `*`.
    fn tokens(&self, from: usize, to: usize) -> Vec<(String, usize)> {
        let mut tokens = Vec::new();
        let mut i = from;
        while i < to {
            let c = self.bare[i];
            if is_ident(c) || c == '$' {
                let start = i;
                i += 1;
                while i < to && is_ident(self.bare[i]) {
                    i += 1;
                }
                tokens.push((self.bare[start..i].iter().collect(), start));
                continue;
            }
            if c == ':' && self.bare.get(i + 1) == Some(&':') {
                tokens.push(("::".into(), i));
                i += 2;
                continue;
            }
            if "{},*".contains(c) {
                tokens.push((c.to_string(), i));
            }
            i += 1;
        }
        tokens
    }

    /// The module path of the code at `at`: the file's own (`file_module`, e.g. `["case",
    /// "block"]` for `src/case/block.rs`) and the inline modules around `at`.
    fn module_at(&self, file_module: &[String], at: usize) -> Vec<String> {
        let mut path = file_module.to_vec();
        let mut around: Vec<&(String, usize, usize)> = self
            .inline_mods
            .iter()
            .filter(|(_, a, b)| *a < at && at < *b)
            .collect();
        around.sort_by_key(|m| m.1);
        path.extend(around.into_iter().map(|m| m.0.clone()));
        path
    }

    /// The references this file makes to the top-level modules of its own crate (through
    /// `crate::`, `super::` or `self::` paths, in `use` declarations or in code) when it is the
    /// crate's module `file_module`, and to those of the crate `external` (a `plinth_solver::…`
    /// path) when given. Comments and literals are not read.
    pub fn module_refs(
        &self,
        file_module: Option<&[String]>,
        external: Option<&str>,
    ) -> Vec<ModuleRef> {
        let mut paths: Vec<(Vec<String>, usize)> = self
            .use_paths()
            .into_iter()
            .map(|u| (u.segments, u.at))
            .collect();
        // Paths in code, outside `use` declarations (which `use_paths` read with their groups).
        for (i, &c) in self.bare.iter().enumerate() {
            if !is_ident(c) || (i > 0 && (is_ident(self.bare[i - 1]) || self.bare[i - 1] == ':')) {
                continue;
            }
            if self.use_spans.iter().any(|&(a, b)| a <= i && i <= b) {
                continue;
            }
            let mut segments = Vec::new();
            let mut j = i;
            while let Some((seg, after)) = self.ident(j) {
                segments.push(seg);
                if self.bare.get(after) == Some(&':') && self.bare.get(after + 1) == Some(&':') {
                    j = after + 2;
                } else {
                    break;
                }
            }
            if segments.len() > 1 {
                paths.push((segments, i));
            }
        }
        let mut refs = Vec::new();
        for (segments, at) in paths {
            let absolute = match (segments[0].as_str(), file_module) {
                ("crate", Some(_)) => Some(segments[1..].to_vec()),
                ("super" | "self", Some(module)) => {
                    let mut base = self.module_at(module, at);
                    let mut rest = &segments[..];
                    while rest.first().is_some_and(|s| s == "super") {
                        base.pop();
                        rest = &rest[1..];
                    }
                    if rest.first().is_some_and(|s| s == "self") {
                        rest = &rest[1..];
                    }
                    base.extend(rest.iter().cloned());
                    Some(base)
                }
                (name, _) if Some(name) == external => Some(segments[1..].to_vec()),
                _ => None,
            };
            if let Some(top) = absolute.as_ref().and_then(|p| p.first()) {
                refs.push(ModuleRef {
                    top: top.clone(),
                    path: segments.join("::"),
                    at,
                });
            }
        }
        refs.sort_by_key(|r| r.at);
        refs
    }

    /// Every function item, with its body (functions without one, in traits, are left out).
    pub fn functions(&self) -> Vec<FnItem> {
        let mut out = Vec::new();
        for at in self.words("fn") {
            let Some((name, after)) = self.ident(at + 2) else {
                continue; // `fn(…)`, a function pointer type
            };
            if let Some(Ok(brace)) = self.body_start(after) {
                if let Some(end) = self.matching(brace) {
                    out.push(FnItem {
                        name,
                        at: self.skip_ws(at + 2),
                        body: (brace, end),
                    });
                }
            }
        }
        out
    }

    /// The bodies of loops: `for … in … { }`, `while … { }`, `loop { }`, and the argument lists of
    /// the iterator adaptors that run a closure per item (`.map(…)`, `.for_each(…)`, …). Each is
    /// (where the loop starts, its first and last offset).
    pub fn loops(&self) -> Vec<(usize, usize, usize)> {
        let mut out = Vec::new();
        for at in self.words("for") {
            // `impl Trait for Type {` and `for<'a>` have no `in` before their brace.
            let Some(Ok(brace)) = self.body_start(at + 3) else {
                continue;
            };
            if (at + 3..brace).any(|k| self.word_at(k, "in")) {
                if let Some(end) = self.matching(brace) {
                    out.push((at, brace, end));
                }
            }
        }
        for keyword in ["while", "loop"] {
            for at in self.words(keyword) {
                if let Some(Ok(brace)) = self.body_start(at + keyword.len()) {
                    if let Some(end) = self.matching(brace) {
                        out.push((at, brace, end));
                    }
                }
            }
        }
        for adaptor in [
            "map",
            "for_each",
            "try_for_each",
            "filter_map",
            "flat_map",
            "find_map",
            "fold",
            "try_fold",
            "scan",
        ] {
            for at in self.words(adaptor) {
                let paren = self.skip_ws(at + adaptor.len());
                if at > 0 && self.bare[at - 1] == '.' && self.bare.get(paren) == Some(&'(') {
                    if let Some(end) = self.matching(paren) {
                        out.push((at, paren, end));
                    }
                }
            }
        }
        out
    }

    /// Calls of the free function (or path-qualified function) `name` in `from..=to`: the word
    /// followed by `(`, not a method (`.name(`) and not its definition (`fn name(`).
    pub fn calls(&self, name: &str, from: usize, to: usize) -> Vec<usize> {
        self.words(name)
            .into_iter()
            .filter(|&at| from <= at && at <= to)
            .filter(|&at| {
                let next = self.skip_ws(at + name.chars().count());
                let mut before = at;
                while before > 0 && self.bare[before - 1].is_whitespace() {
                    before -= 1;
                }
                let method = before > 0 && self.bare[before - 1] == '.';
                let definition = before >= 2 && self.word_at(before - 2, "fn");
                self.bare.get(next) == Some(&'(') && !method && !definition
            })
            .collect()
    }
}

/// Read one use tree at `tokens[*k]` below `prefix` into `out`.
fn use_tree(tokens: &[(String, usize)], k: &mut usize, prefix: &[String], out: &mut Vec<UsePath>) {
    let mut path = prefix.to_vec();
    if tokens.get(*k).is_some_and(|t| t.0 == "::") {
        *k += 1; // `use ::std::…`
    }
    while let Some((token, at)) = tokens.get(*k) {
        match token.as_str() {
            "{" => {
                *k += 1;
                while tokens.get(*k).is_some_and(|t| t.0 != "}") {
                    use_tree(tokens, k, &path, out);
                    if tokens.get(*k).is_some_and(|t| t.0 == ",") {
                        *k += 1;
                    }
                }
                *k += 1;
                return;
            }
            "*" => {
                path.push("*".into());
                out.push(UsePath {
                    segments: path,
                    at: *at,
                });
                *k += 1;
                return;
            }
            "}" | "," | "::" => return,
            _ => {
                if token != "self" || path.is_empty() {
                    path.push(token.clone());
                }
                *k += 1;
                if tokens.get(*k).is_some_and(|t| t.0 == "::") {
                    *k += 1;
                    continue;
                }
                if tokens.get(*k).is_some_and(|t| t.0 == "as") {
                    *k += 2;
                }
                out.push(UsePath {
                    segments: path,
                    at: *at,
                });
                return;
            }
        }
    }
}

/// The text with comments blanked, and a copy with string and char literals' insides blanked
/// too (line breaks are kept in both).
fn blank(src: &[char]) -> (Vec<char>, Vec<char>) {
    fn clear(v: &mut [char], from: usize, to: usize) {
        let to = to.min(v.len());
        for c in &mut v[from.min(to)..to] {
            if *c != '\n' {
                *c = ' ';
            }
        }
    }
    let mut code = src.to_vec();
    let mut bare = src.to_vec();
    let n = src.len();
    let at = |k: usize| src.get(k).copied().unwrap_or('\0');
    let mut i = 0;
    while i < n {
        let c = src[i];
        if c == '/' && at(i + 1) == '/' {
            let end = (i..n).find(|&k| src[k] == '\n').unwrap_or(n);
            clear(&mut code, i, end);
            clear(&mut bare, i, end);
            i = end;
        } else if c == '/' && at(i + 1) == '*' {
            let (mut depth, mut k) = (0usize, i);
            while k < n {
                if src[k] == '/' && at(k + 1) == '*' {
                    depth += 1;
                    k += 2;
                } else if src[k] == '*' && at(k + 1) == '/' {
                    depth -= 1;
                    k += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    k += 1;
                }
            }
            clear(&mut code, i, k);
            clear(&mut bare, i, k);
            i = k;
        } else if c == '"' {
            let mut k = i + 1;
            while k < n && src[k] != '"' {
                k += if src[k] == '\\' { 2 } else { 1 };
            }
            clear(&mut bare, i + 1, k);
            i = k + 1;
        } else if c == '\'' {
            // A char literal (`'x'`, `'\n'`, `'\u{b7}'`) or a lifetime (`'a`).
            let end = if at(i + 1) == '\\' {
                (i + 3..n).find(|&k| src[k] == '\'')
            } else if at(i + 2) == '\'' {
                Some(i + 2)
            } else {
                None
            };
            if let Some(end) = end {
                clear(&mut bare, i + 1, end);
                i = end + 1;
            } else {
                i += 1;
            }
        } else if is_ident(c) {
            let start = i;
            while i < n && is_ident(src[i]) {
                i += 1;
            }
            let word: String = src[start..i].iter().collect();
            // Raw strings `r"…"`, `r#"…"#`, `br"…"` (a raw identifier `r#x` is left as it is).
            if word == "r" || word == "br" {
                let mut hashes = 0;
                while at(i + hashes) == '#' {
                    hashes += 1;
                }
                if at(i + hashes) == '"' {
                    let open = i + hashes;
                    let close = (open + 1..n)
                        .find(|&k| src[k] == '"' && (1..=hashes).all(|h| at(k + h) == '#'));
                    let close = close.unwrap_or(n);
                    clear(&mut bare, open + 1, close);
                    i = close + 1 + hashes;
                }
            }
            // `b"…"` and `b'x'` are read as the literals that follow.
        } else {
            i += 1;
        }
    }
    (code, bare)
}

#[test]
fn the_reader_blanks_comments_and_literals_and_expands_use_trees() {
    let s = Source::new(
        "x.rs".into(),
        "//! doc crate::report\nuse crate::{analysis, case::{self, path::Step as S}};\n\
         fn f<'a>(x: &'a str) { let c = '{'; let s = \"crate::sweep }\"; crate::assemble::g(); }\n\
         #[cfg(test)]\nmod tests { use super::super::report;\n\
         fn sweep_it() { for v in xs { analyze(v); } } }\n",
    );
    let uses: Vec<String> = s
        .use_paths()
        .iter()
        .map(|u| u.segments.join("::"))
        .collect();
    assert_eq!(
        uses,
        [
            "crate::analysis",
            "crate::case",
            "crate::case::path::Step",
            "super::super::report"
        ]
    );
    let refs: Vec<(String, usize)> = s
        .module_refs(Some(&["a".to_string()]), None)
        .iter()
        .map(|r| (r.top.clone(), s.line(r.at)))
        .collect();
    let expected = [
        ("analysis", 2),
        ("case", 2),
        ("case", 2),
        ("assemble", 3),
        ("report", 5),
    ];
    let expected: Vec<(String, usize)> =
        expected.iter().map(|(m, l)| (m.to_string(), *l)).collect();
    assert_eq!(refs, expected);
    let code: String = s.code.iter().collect();
    let bare: String = s.bare.iter().collect();
    assert!(!code.contains("doc crate::report") && code.contains("\"crate::sweep }\""));
    assert!(!bare.contains("crate::sweep") && bare.contains("let c = ' ';"));
    let fns = s.functions();
    let names: Vec<&str> = fns.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(names, ["f", "sweep_it"]);
    assert!(!s.in_test(fns[0].at) && s.in_test(fns[1].at));
    let loops = s.loops();
    assert_eq!(loops.len(), 1);
    assert!(fns[1].body.0 < loops[0].0 && loops[0].2 < fns[1].body.1);
    assert_eq!(s.calls("analyze", loops[0].1, loops[0].2).len(), 1);
}
