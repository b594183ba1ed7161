//! The case outside the page: the first case (share link, else the autosaved one, else the
//! default preset), autosave to local storage (with the kept "Your edits"), the share link (gone
//! from the address bar once the case is edited), import from a file, and the downloads
//! (case JSON, results CSV, chart PNG).

use super::{by_id, document, DEFAULT_PRESET};
use crate::state::{self, App, Msg};
use crate::views;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::{JsCast, JsValue};
use web_sys::{Element, HtmlCanvasElement, HtmlInputElement};

const STORAGE_KEY: &str = "plinth-case-v1";
/// The kept "Your edits" ([`App::kept`]), beside the case.
const KEPT_KEY: &str = "plinth-kept-v1";

/// The case a share link in the address bar holds (`#case=`), as JSON text.
fn linked_case() -> Option<String> {
    web_sys::window()?
        .location()
        .hash()
        .ok()?
        .strip_prefix("#case=")
        .and_then(|enc| js_sys::decode_uri_component(enc).ok())?
        .as_string()
}

fn saved(key: &str) -> Option<String> {
    web_sys::window()?
        .local_storage()
        .ok()??
        .get_item(key)
        .ok()?
}

/// From a share link (`#case=`), else the autosaved case, else the default preset. A share link
/// is followed on purpose, so it wins; the autosaved case it replaces (the only place it was) is
/// kept as "Your edits". Once the case is edited the link is dropped (`drop_link`), so a reload
/// then opens the newer autosave.
pub(super) fn initial_app() -> App {
    let mut app = App::new(DEFAULT_PRESET);
    let msg = match (linked_case(), saved(STORAGE_KEY)) {
        (Some(case), previous) => Msg::Restore {
            case,
            kept: previous,
        },
        (None, Some(case)) => Msg::Restore {
            case,
            kept: saved(KEPT_KEY),
        },
        (None, None) => return app,
    };
    state::update(&mut app, msg);
    app
}

/// Keep the case and the kept edits in this browser's storage (after every message).
pub(super) fn autosave(app: &App) {
    if let Some(storage) = web_sys::window().and_then(|w| w.local_storage().ok().flatten()) {
        let _ = storage.set_item(STORAGE_KEY, &app.case_json());
        // No kept edits: an empty text, which reads as none.
        let kept = app.kept.as_ref().map(|k| crate::json_text::compact(&k.doc));
        let _ = storage.set_item(KEPT_KEY, kept.as_deref().unwrap_or(""));
    }
}

/// The address bar never holds a case older than the page's: after an edit of the case, a share
/// link is removed from it (`history.replaceState`, so neither a reload nor the back button
/// brings it back), and a reload opens the autosaved edit.
pub(super) fn drop_link() {
    if let Some(w) = web_sys::window() {
        let location = w.location();
        // "." is this page without its fragment (and without a file name, which the server
        // gives the same page for).
        if location.hash().is_ok_and(|h| !h.is_empty()) {
            if let Ok(history) = w.history() {
                let _ = history.replace_state_with_url(&JsValue::NULL, "", Some("."));
            }
        }
    }
}

pub(super) fn share_link(app: &App) {
    let compact = crate::json_text::compact(&app.doc);
    let encoded: String = js_sys::encode_uri_component(&compact).into();
    if let Some(w) = web_sys::window() {
        let _ = w.location().set_hash(&format!("case={encoded}"));
    }
    if let Some(status) = by_id("status") {
        status.set_text_content(Some(
            "Share link: the address bar now holds the whole case; copy it.",
        ));
    }
}

pub(super) fn export_case(app: &App) {
    download("plinth-case.json", "application/json", &app.case_json());
}

pub(super) fn export_results(app: &App) {
    match views::results_csv(app) {
        Ok(csv) => download("plinth-results.csv", "text/csv", &csv),
        Err(why) => {
            if let Some(status) = by_id("status") {
                status.set_text_content(Some(&why));
            }
        }
    }
}

fn download(filename: &str, mime: &str, content: &str) {
    let parts = js_sys::Array::of1(&JsValue::from_str(content));
    let bag = web_sys::BlobPropertyBag::new();
    bag.set_type(mime);
    let Ok(blob) = web_sys::Blob::new_with_str_sequence_and_options(&parts, &bag) else {
        return;
    };
    let Ok(url) = web_sys::Url::create_object_url_with_blob(&blob) else {
        return;
    };
    click_link(&url, filename);
    let _ = web_sys::Url::revoke_object_url(&url);
}

fn click_link(href: &str, filename: &str) {
    let doc = document();
    if let Ok(a) = doc
        .create_element("a")
        .map(|a| a.unchecked_into::<web_sys::HtmlAnchorElement>())
    {
        a.set_href(href);
        a.set_download(filename);
        a.click();
    }
}

pub(super) fn export_png(id: &str) {
    if let Some(canvas) = by_id(id).and_then(|c| c.dyn_into::<HtmlCanvasElement>().ok()) {
        if let Ok(url) = canvas.to_data_url() {
            click_link(&url, &format!("plinth-{id}.png"));
        }
    }
}

/// Read the file chosen in the input `target` as text, then hand it to `on_text`.
pub(super) fn read_file(target: &Element, on_text: impl FnOnce(String) + 'static) {
    let Some(input) = target.dyn_ref::<HtmlInputElement>() else {
        return;
    };
    let Some(file) = input.files().and_then(|f| f.get(0)) else {
        return;
    };
    let Ok(reader) = web_sys::FileReader::new() else {
        return;
    };
    let r2 = reader.clone();
    let onload = Closure::once_into_js(move || {
        if let Some(text) = r2.result().ok().and_then(|v| v.as_string()) {
            on_text(text);
        }
    });
    reader.set_onload(Some(onload.unchecked_ref()));
    let _ = reader.read_as_text(&file);
}
