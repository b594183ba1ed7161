//! The page's fixed frame put into the body once at mount (its text is `views::frame`'s), and kept as the state says: the header's case picker, its "modified" mark, undo and redo, the page's title.

use super::{by_id, el, set_attr, set_text, text};
use crate::state::{self, App};
use crate::views;
use wasm_bindgen::JsCast;
use web_sys::{Document, Element, HtmlElement, HtmlSelectElement};

/// Build the frame into `body` (after what the page's HTML holds: its `<noscript>`) from
/// `views::frame`'s text, in one call; the form's box and the outputs are filled in by the
/// renders.
pub(super) fn build(body: &HtmlElement) {
    let _ = body.insert_adjacent_html("beforeend", &views::frame::frame_html());
}

/// A chart's "What is this?": one click away, closed at first (`views::explain`).
pub(super) fn explain(doc: &Document, figure: &Element, about: &str) {
    let details = el(doc, "details", "explain");
    let _ = details.append_child(&text(doc, "summary", "", "What is this?"));
    let _ = details.append_child(&text(doc, "p", "", about));
    let _ = figure.append_child(&details);
}

/// The header as the state says: the case picker's own entries (an imported case by its own
/// name, the kept "Your edits"), its choice and its "modified" mark, whether undo and redo can do
/// anything, and the page's title (the case's title, marked when modified).
pub(super) fn sync_header(app: &App) {
    let own = state::case_json(&app.preset).is_none();
    let edits = state::edits_label(app);
    for (id, value, label) in [
        (
            "case-own",
            own.then_some(app.preset.as_str()),
            own.then_some(app.preset.as_str()),
        ),
        (
            "case-edits",
            edits.as_ref().map(|_| state::EDITS_CHOICE),
            edits.as_deref(),
        ),
    ] {
        if let Some(o) = by_id(id) {
            set_attr(&o, "value", value.unwrap_or(""));
            set_text(&o, label);
            flag(&o, "hidden", value.is_none());
            flag(&o, "disabled", value.is_none());
        }
    }
    if let Some(s) = by_id("preset").and_then(|s| s.dyn_into::<HtmlSelectElement>().ok()) {
        if s.value() != app.preset {
            s.set_value(&app.preset);
        }
    }
    let modified = app.modified();
    for (id, attribute, on) in [
        ("case-modified", "hidden", !modified),
        ("undo", "disabled", !app.history.can_undo()),
        ("redo", "disabled", !app.history.can_redo()),
    ] {
        if let Some(e) = by_id(id) {
            flag(&e, attribute, on);
        }
    }
    let mut title = state::case_title(&app.preset).to_string();
    if modified {
        title.push_str(" — modified");
    }
    title.push_str(" · Plinth");
    let doc = super::document();
    if doc.title() != title {
        doc.set_title(&title);
    }
}

/// Set or remove a boolean attribute.
fn flag(e: &Element, attribute: &str, on: bool) {
    if e.has_attribute(attribute) != on {
        let _ = if on {
            e.set_attribute(attribute, "")
        } else {
            e.remove_attribute(attribute)
        };
    }
}
