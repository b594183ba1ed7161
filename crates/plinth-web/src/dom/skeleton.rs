//! The page's fixed frame, built once at mount: the panic banner, the header with the case and
//! unit pickers and the file buttons, the status line, the form's box, and the outputs (messages,
//! view controls, one figure per chart, the tables' box).

use super::{add_option, by_id, el, set_attr, set_text, text};
use crate::state::{self, App, Measure};
use crate::views;
use wasm_bindgen::JsCast;
use web_sys::{
    Document, Element, HtmlCanvasElement, HtmlElement, HtmlInputElement, HtmlSelectElement,
};

/// Build the frame into `body`; the form's box and the outputs are filled in by the renders.
pub(super) fn build(doc: &Document, body: &HtmlElement) {
    let banner = el(doc, "div", "banner");
    banner.set_id("panic-banner");
    let _ = banner.set_attribute("hidden", "");
    let _ = banner.set_attribute("role", "alert");
    let _ = body.append_child(&banner);

    // Skip links, the first stops of the tab order (shown when focused): past the form's
    // hundreds of fields to the results, or back to the inputs.
    let skip = el(doc, "nav", "skip");
    let _ = skip.set_attribute("aria-label", "Skip links");
    for (target, words) in [
        ("results", "Skip to the results"),
        ("inputs", "Skip to the inputs"),
    ] {
        let a = text(doc, "a", "", words);
        let _ = a.set_attribute("href", &format!("#{target}"));
        let _ = skip.append_child(&a);
    }
    let _ = body.append_child(&skip);

    let header = el(doc, "header", "top");
    let _ = header.append_child(&text(doc, "h1", "", "Plinth"));
    let _ = header.append_child(&text(
        doc,
        "span",
        "tagline",
        "steady-state vibration of machine foundations (Fourier method)",
    ));
    let controls = el(doc, "div", "controls");
    // Every case by its title, then an imported case's and the kept edits' entries, shown by
    // `sync_header` when there is one.
    let preset = select(doc, "preset", "Case");
    for name in state::case_names() {
        add_option(doc, &preset.1, name, state::case_title(name));
    }
    for id in ["case-own", "case-edits"] {
        let o = text(doc, "option", "", "");
        o.set_id(id);
        let _ = preset.1.append_child(&o);
    }
    // Inside the picker's label, so its accessible name says it too.
    let modified = text(doc, "span", "modified", "modified");
    modified.set_id("case-modified");
    let _ = modified.set_attribute("hidden", "");
    let _ = preset.0.append_child(&modified);
    let _ = controls.append_child(&preset.0);
    for (id, label, keys, title) in [
        (
            "undo",
            "Undo",
            "Control+Z",
            "Undo the last edit of the case (Ctrl+Z)",
        ),
        (
            "redo",
            "Redo",
            "Control+Shift+Z Control+Y",
            "Redo the last undone edit (Ctrl+Shift+Z or Ctrl+Y)",
        ),
    ] {
        let b = text(doc, "button", "", label);
        b.set_id(id);
        for (name, value) in [
            ("type", "button"),
            ("aria-keyshortcuts", keys),
            ("title", title),
            ("disabled", ""),
        ] {
            let _ = b.set_attribute(name, value);
        }
        let _ = controls.append_child(&b);
    }
    let units = select(doc, "units", "Units");
    add_option(doc, &units.1, "si", "SI (N, kN, Pa, MPa, kg, m)");
    add_option(doc, &units.1, "kgf", "seed (kgf, kgf·m, kgf/m²)");
    let _ = controls.append_child(&units.0);
    for (id, label) in [
        ("share", "Share link"),
        ("export-json", "Export case JSON"),
        ("export-csv", "Export results CSV"),
    ] {
        let b = text(doc, "button", "", label);
        b.set_id(id);
        let _ = b.set_attribute("type", "button");
        let _ = controls.append_child(&b);
    }
    let import_label = text(doc, "label", "button-like", "Import case JSON");
    let import: HtmlInputElement = el(doc, "input", "").dyn_into().expect("input");
    import.set_type("file");
    import.set_id("import");
    import.set_accept("application/json,.json");
    let _ = import_label.append_child(&import);
    let _ = controls.append_child(&import_label);
    let _ = header.append_child(&controls);
    let _ = body.append_child(&header);

    let status = el(doc, "div", "status");
    status.set_id("status");
    let _ = status.set_attribute("role", "status");
    let _ = body.append_child(&status);

    let main = el(doc, "main", "layout");
    let inputs = el(doc, "section", "inputs");
    inputs.set_id("inputs");
    let _ = inputs.set_attribute("tabindex", "-1");
    let _ = inputs.set_attribute("aria-label", "Inputs");
    let form_box = el(doc, "div", "");
    form_box.set_id("form");
    let _ = inputs.append_child(&form_box);
    let outputs = el(doc, "section", "outputs");
    outputs.set_id("results");
    let _ = outputs.set_attribute("tabindex", "-1");
    let _ = outputs.set_attribute("aria-label", "Results");
    let messages = el(doc, "ul", "messages");
    messages.set_id("messages");
    let _ = outputs.append_child(&messages);
    let checks = el(doc, "ul", "messages checks");
    checks.set_id("checks");
    let _ = checks.set_attribute("aria-label", "Design checks");
    let _ = outputs.append_child(&checks);
    let view = el(doc, "div", "view-controls");
    let measure = select(doc, "measure", "Amplitude measure");
    add_option(doc, &measure.1, "hpp", Measure::HalfPeakToPeak.label());
    add_option(doc, &measure.1, "max", Measure::MaxAbs.label());
    let _ = view.append_child(&measure.0);
    let point = select(doc, "point", "Response at");
    let _ = view.append_child(&point.0);
    let overlay_label = el(doc, "label", "inline");
    if let Ok(overlay) = el(doc, "input", "").dyn_into::<HtmlInputElement>() {
        overlay.set_type("checkbox");
        overlay.set_id("overlay");
        let _ = overlay_label.append_child(&overlay);
    }
    let _ = overlay_label.append_child(&text(
        doc,
        "span",
        "",
        "Overlay the built-in time integration",
    ));
    let _ = view.append_child(&overlay_label);
    let series = el(doc, "div", "series");
    series.set_id("series");
    let _ = view.append_child(&series);
    let _ = outputs.append_child(&view);
    for &views::explain::Figure {
        id,
        title,
        height,
        about,
    } in views::explain::FIGURES
    {
        let width = if id == "chart-plan" { 420 } else { 760 };
        let (figure, canvas) = chart_figure(doc, id, title, width, height);
        if id == "chart-time" {
            // The cursor on a canvas of its own over the curves (`outputs::draw_time`).
            let layers = el(doc, "div", "layers");
            let _ = layers.append_child(&canvas);
            if let Ok(cursor) = canvas.clone_node() {
                let cursor: Element = cursor.unchecked_into();
                cursor.set_id("chart-time-cursor");
                let _ = cursor.set_attribute("aria-hidden", "true");
                let _ = layers.append_child(&cursor);
            }
            let _ = figure.append_child(&layers);
            // Why the curves sit off zero (the static offset), from the results.
            let note = el(doc, "p", "chart-note");
            note.set_id("chart-time-note");
            let _ = figure.append_child(&note);
        }
        if id == "chart-sweep" {
            // While the sweep is recomputed (`outputs::set_sweep_status`): a quiet note, and the
            // progress of a long one.
            note_and_progress(
                doc,
                &figure,
                ("chart-note sweep-note", "sweep-note"),
                ("sweep-progress", "Progress of the G sweep"),
            );
        }
        let caption = el(doc, "figcaption", "");
        if id == "chart-load" {
            let load = select(doc, "load", "Load component");
            let _ = caption.append_child(&load.0);
        }
        let _ = caption.append_child(&png_button(doc, id, title));
        let _ = figure.append_child(&caption);
        if !matches!(id, "chart-plan" | "chart-resonance") {
            // The value at the cursor: the pointer, or the arrow keys once the chart has the
            // focus (`dom/readout.rs`).
            let _ = canvas.set_attribute("tabindex", "0");
            let line = text(
                doc,
                "p",
                "chart-note readout",
                "Point at the chart, or focus it and press ← →, for its values there.",
            );
            line.set_id(&format!("{id}-readout"));
            let _ = line.set_attribute("aria-live", "polite");
            let _ = figure.append_child(&line);
        }
        explain(doc, &figure, about);
        if id == "chart-plan" {
            // The plan's positions in words and numbers (filled by `outputs`).
            let details = el(doc, "details", "");
            let _ = details.append_child(&text(doc, "summary", "", "Plan view as a table"));
            let table = el(doc, "div", "");
            table.set_id("plan-table");
            let _ = details.append_child(&table);
            let _ = figure.append_child(&details);
        }
        let _ = outputs.append_child(&figure);
        if id == "chart-time" {
            super::scene3d::build(doc, &outputs);
        }
    }
    // The soil models side by side (block cases; a study on the worker once opened).
    let compare = study(
        doc,
        "soil-comparison",
        "compare-soil",
        "Compare soil models",
    );
    let holder = el(doc, "div", "");
    holder.set_id("soil-comparison-tables");
    let _ = compare.append_child(&holder);
    let _ = outputs.append_child(&compare);
    explorer(doc, &outputs);
    paper(doc, &outputs);
    let tables = el(doc, "div", "tables");
    tables.set_id("tables");
    let _ = outputs.append_child(&tables);
    let _ = main.append_child(&inputs);
    let _ = main.append_child(&outputs);
    let _ = body.append_child(&main);
}

/// The assumption explorer (a study on the worker once opened: one analysis per choice): its
/// button, its note, its table and its bar chart (`outputs::render_explorer`).
fn explorer(doc: &Document, outputs: &Element) {
    let section = study(
        doc,
        "assumption-explorer",
        "explore-assumptions",
        "Explore the assumptions",
    );
    let note = el(doc, "p", "chart-note");
    note.set_id("explore-note");
    let _ = section.append_child(&note);
    let holder = el(doc, "div", "");
    holder.set_id("explore-table");
    let _ = section.append_child(&holder);
    study_chart(doc, &section, views::explain::EXPLORER);
    let _ = outputs.append_child(&section);
}

/// A note (`class`, `id`) and a hidden progress bar (`id`, its label) under `parent`: what a long
/// computation shows while it runs (`outputs::set_sweep_status`, `outputs::render_paper`).
fn note_and_progress(
    doc: &Document,
    parent: &Element,
    (class, note_id): (&str, &str),
    (bar_id, label): (&str, &str),
) {
    let note = el(doc, "p", class);
    note.set_id(note_id);
    let _ = parent.append_child(&note);
    let bar = el(doc, "progress", "");
    bar.set_id(bar_id);
    let _ = bar.set_attribute("aria-label", label);
    let _ = bar.set_attribute("hidden", "");
    let _ = parent.append_child(&bar);
}

/// A study's chart `f` in its section: hidden until drawn, its PNG button and "What is this?".
fn study_chart(doc: &Document, section: &Element, f: views::explain::Figure) {
    let (figure, _) = chart_figure(doc, f.id, f.title, 760, f.height);
    let _ = figure.set_attribute("hidden", "");
    let caption = el(doc, "figcaption", "");
    let _ = caption.append_child(&png_button(doc, f.id, f.title));
    let _ = figure.append_child(&caption);
    explain(doc, &figure, f.about);
    let _ = section.append_child(&figure);
}

/// The seed's figures (a study on the worker once opened): its button, the figure's choice, its
/// note, its progress and its chart (`outputs::render_paper`).
fn paper(doc: &Document, outputs: &Element) {
    let section = study(
        doc,
        "seed-figures",
        "show-seed-figures",
        "Show the seed paper's figures",
    );
    let (wrap, choice) = select(doc, "paper-figure", "Figure");
    for f in plinth_solver::seed_figures::Figure::ALL {
        add_option(doc, &choice, f.number(), views::figure_caption(f));
    }
    wrap.set_id("paper-figure-choice");
    let _ = wrap.set_attribute("hidden", "");
    let _ = section.append_child(&wrap);
    note_and_progress(
        doc,
        &section,
        ("chart-note", "paper-note"),
        ("paper-progress", "Computing the seed's figures"),
    );
    study_chart(doc, &section, views::explain::PAPER);
    let _ = outputs.append_child(&section);
}

/// A study's section `id` with the button `button` (labelled `words`) that opens it.
fn study(doc: &Document, id: &str, button: &str, words: &str) -> Element {
    let section = el(doc, "div", "comparison");
    section.set_id(id);
    let b = text(doc, "button", "", words);
    b.set_id(button);
    let _ = b.set_attribute("type", "button");
    let _ = section.append_child(&b);
    section
}

/// A chart's figure (`<id>-figure`) holding its canvas `id`, `width` × `height` pixels at most
/// (narrower figures draw it at their width: `outputs`), labelled `title`.
fn chart_figure(
    doc: &Document,
    id: &str,
    title: &str,
    width: u32,
    height: u32,
) -> (Element, HtmlCanvasElement) {
    let figure = el(doc, "figure", "chart");
    figure.set_id(&format!("{id}-figure"));
    let canvas: HtmlCanvasElement = el(doc, "canvas", "").dyn_into().expect("canvas");
    canvas.set_id(id);
    canvas.set_width(width);
    let _ = canvas.set_attribute("data-natural-width", &width.to_string());
    canvas.set_height(height);
    let _ = canvas.set_attribute("role", "img");
    let _ = canvas.set_attribute("aria-label", title);
    let _ = figure.append_child(&canvas);
    (figure, canvas)
}

/// The button that exports the chart `id` as a PNG.
fn png_button(doc: &Document, id: &str, title: &str) -> Element {
    let png = text(doc, "button", "small", "PNG");
    let _ = png.set_attribute("type", "button");
    let _ = png.set_attribute("data-png", id);
    let _ = png.set_attribute("aria-label", &format!("Export {title} as PNG"));
    png
}

/// A chart's "What is this?": one click away, closed at first (`views::explain`).
pub(super) fn explain(doc: &Document, figure: &Element, about: &str) {
    let details = el(doc, "details", "explain");
    let _ = details.append_child(&text(doc, "summary", "", "What is this?"));
    let _ = details.append_child(&text(doc, "p", "", about));
    let _ = figure.append_child(&details);
}

fn select(doc: &Document, id: &str, label: &str) -> (Element, HtmlSelectElement) {
    let wrap = el(doc, "label", "inline");
    let _ = wrap.append_child(&text(doc, "span", "", label));
    let s: HtmlSelectElement = el(doc, "select", "").dyn_into().expect("select");
    s.set_id(id);
    let _ = wrap.append_child(&s);
    (wrap, s)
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
