//! The keyboard inside a grid of controls (arrow keys between cells) and the focus kept across a
//! redraw that rebuilds the focused control.

use super::document;
use wasm_bindgen::JsCast;
use web_sys::{Element, HtmlInputElement};

/// A grid of controls (a load table's samples, a row table, a matrix: `form::make_grid`) is one
/// stop of the Tab order; inside it the arrow keys move: ↓ ↑ to the same column of the next or
/// previous row (Page Down / Page Up ten rows; not in a select, whose ↓ ↑ choose), → ← to the
/// next or previous cell of the row once the caret is at the end or start of the text,
/// Ctrl+Home / Ctrl+End to the first and last cell. The cell left last is where Tab comes back.
pub(super) fn grid_key(e: web_sys::Event) {
    let k = e.unchecked_ref::<web_sys::KeyboardEvent>();
    let Some(target) = e.target().and_then(|t| t.dyn_into::<Element>().ok()) else {
        return;
    };
    let Some(grid) = target.closest("[role=grid]").ok().flatten() else {
        return;
    };
    let select = target.tag_name() == "SELECT";
    // Where the caret is in a text field: (at its start, at its end); elsewhere both.
    let (at_start, at_end) = match target.dyn_ref::<HtmlInputElement>() {
        Some(i) if i.type_() == "text" => {
            let len = i.value().encode_utf16().count() as u32;
            let (a, b) = (
                i.selection_start().ok().flatten(),
                i.selection_end().ok().flatten(),
            );
            (
                a == Some(0) && b == Some(0),
                a == Some(len) && b == Some(len),
            )
        }
        _ => (true, true),
    };
    let (dr, dc): (isize, isize) = match (k.key().as_str(), k.ctrl_key()) {
        ("ArrowDown", _) if !select => (1, 0),
        ("ArrowUp", _) if !select => (-1, 0),
        ("PageDown", _) => (10, 0),
        ("PageUp", _) => (-10, 0),
        ("ArrowRight", false) if at_end => (0, 1),
        ("ArrowLeft", false) if at_start => (0, -1),
        ("End", true) => (isize::MAX / 2, isize::MAX / 2),
        ("Home", true) => (-(isize::MAX / 2), -(isize::MAX / 2)),
        _ => return,
    };
    // The grid's controls, row by row.
    let mut rows: Vec<Vec<Element>> = Vec::new();
    if let Ok(trs) = grid.query_selector_all("tr") {
        for r in 0..trs.length() {
            let Some(tr) = trs.item(r).and_then(|t| t.dyn_into::<Element>().ok()) else {
                continue;
            };
            let cells: Vec<Element> = tr
                .query_selector_all("input, select, button")
                .map(|l| {
                    (0..l.length())
                        .filter_map(|c| l.item(c).and_then(|c| c.dyn_into::<Element>().ok()))
                        .collect()
                })
                .unwrap_or_default();
            if !cells.is_empty() {
                rows.push(cells);
            }
        }
    }
    let Some((r, c)) = rows
        .iter()
        .enumerate()
        .find_map(|(r, cells)| cells.iter().position(|x| *x == target).map(|c| (r, c)))
    else {
        return;
    };
    let last_row = rows.len() as isize - 1;
    let r2 = (r as isize).saturating_add(dr).clamp(0, last_row) as usize;
    let width = rows[r2].len() as isize - 1;
    let c2 = if dc == 0 {
        (c as isize).min(width)
    } else {
        (c as isize).saturating_add(dc).clamp(0, width)
    } as usize;
    if (r2, c2) == (r, c) {
        return;
    }
    if let Some(next) = rows[r2][c2].dyn_ref::<web_sys::HtmlElement>() {
        e.prevent_default();
        let _ = target.set_attribute("tabindex", "-1");
        let _ = next.set_attribute("tabindex", "0");
        let _ = next.focus();
    }
}

/// Where the focus is, as CSS selectors to find it again after a redraw rebuilt it (issue 18,
/// point 14: changing a select, toggling a series or removing a row lost the focus): its id;
/// for a row button, which has none, its list, action and row, then the row before (a removed
/// last row); for a series switch, its series.
pub(super) fn focus_selectors() -> Vec<String> {
    let Some(active) = document().active_element() else {
        return Vec::new();
    };
    let id = active.id();
    if !id.is_empty() {
        return vec![format!("#{id}")];
    }
    if let Some(series) = active.get_attribute("data-series") {
        return vec![format!("[data-series=\"{series}\"]")];
    }
    match (
        active.get_attribute("data-list"),
        active.get_attribute("data-row-action"),
        active
            .get_attribute("data-index")
            .and_then(|i| i.parse::<usize>().ok()),
    ) {
        (Some(list), Some(action), Some(index)) => {
            let at = |i: usize| {
                format!("[data-list=\"{list}\"][data-row-action=\"{action}\"][data-index=\"{i}\"]")
            };
            let mut s = vec![at(index)];
            if index > 0 {
                s.push(at(index - 1));
            }
            s.push(format!("[data-list=\"{list}\"][data-row-action=\"add\"]"));
            s
        }
        _ => Vec::new(),
    }
}

/// Give the focus back to the first of `selectors` found, if a redraw took it away.
pub(super) fn restore_focus(selectors: &[String]) {
    let doc = document();
    let lost = doc
        .active_element()
        .is_none_or(|a| doc.body().is_some_and(|b| a == *b.as_ref()));
    if !lost {
        return;
    }
    for s in selectors {
        if let Some(e) = doc
            .query_selector(s)
            .ok()
            .flatten()
            .and_then(|e| e.dyn_into::<web_sys::HtmlElement>().ok())
        {
            let _ = e.focus();
            return;
        }
    }
}
