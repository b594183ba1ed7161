//! The page's fixed frame as HTML text, built once at mount: the panic banner, the skip links, the header with the case and unit pickers and the file buttons, the status line, the form's box, and the outputs (messages, view controls, one figure per chart, the 3-D view, the studies, the tables' box).
//!
//! Written as text and handed to the browser in one call (`dom/skeleton.rs`): built element by
//! element through web-sys, the same frame was 13.8 KB of code in the page's wasm, about one
//! DOM call per attribute (BENCHMARKS.md, "Page size"). The renders fill it in by id.

use super::explain::{self, Figure};
use crate::state::{self, Measure};

/// An element's attributes: (name, value); a value of "" is written as the bare name.
type Attrs = &'static [(&'static str, &'static str)];

/// The scene canvas's attributes.
const SCENE_CANVAS: Attrs = &[
    ("tabindex", "0"),
    ("role", "img"),
    ("data-natural-width", "760"),
    ("aria-label", "3-D view of the block, machine units, piles and ground: drag or use the arrow keys to turn it, + and − to zoom, 0 to reset"),
];

/// The 3-D view's controls under its canvas: tag, id, its text (a button's) or label (the
/// others'), and attributes.
const SCENE_CONTROLS: [(&str, &str, &str, Attrs); 14] = [
    ("button", "motion-play", "Play", &[]),
    (
        "input",
        "motion-time",
        "Time t",
        &[
            ("type", "range"),
            ("min", "0"),
            ("max", "1"),
            ("step", "any"),
        ],
    ),
    ("output", "motion-time-text", "", &[]),
    (
        "input",
        "motion-slowdown",
        "Slowdown ×",
        &[("type", "number"), ("min", "1"), ("placeholder", "auto")],
    ),
    (
        "input",
        "motion-exaggeration",
        "Exaggeration ×",
        &[("type", "number"), ("min", "0"), ("placeholder", "auto")],
    ),
    ("select", "motion-mode", "Animate", &[]),
    ("select", "motion-trace", "Trace the orbit of", &[]),
    ("button", "motion-view-plan", "Plan", &[]),
    (
        "button",
        "motion-view-front",
        "Elevation from −y (x–z)",
        &[],
    ),
    ("button", "motion-view-side", "Elevation from +x (y–z)", &[]),
    ("button", "motion-view-iso", "Isometric", &[]),
    (
        "button",
        "motion-zoom-in",
        "+",
        &[("aria-label", "Zoom in")],
    ),
    (
        "button",
        "motion-zoom-out",
        "−",
        &[("aria-label", "Zoom out")],
    ),
    ("button", "motion-reset", "Reset view", &[]),
];

/// HTML text written element by element; text and attribute values escaped.
#[derive(Default)]
struct Html(String);

impl Html {
    /// `s` with `&`, `<`, `>` and `"` escaped.
    fn escaped(&mut self, s: &str) {
        for c in s.chars() {
            match c {
                '&' => self.0.push_str("&amp;"),
                '<' => self.0.push_str("&lt;"),
                '>' => self.0.push_str("&gt;"),
                '"' => self.0.push_str("&quot;"),
                c => self.0.push(c),
            }
        }
    }

    /// An opening tag with its class (none when empty), id (none when empty) and attributes
    /// (a value of "" is written as the bare name, a boolean attribute).
    fn open(&mut self, tag: &str, class: &str, id: &str, attrs: &[(&str, &str)]) {
        self.0.push('<');
        self.0.push_str(tag);
        let named = [("class", class), ("id", id)];
        for (k, v) in named.iter().filter(|(_, v)| !v.is_empty()).chain(attrs) {
            self.0.push(' ');
            self.0.push_str(k);
            if !v.is_empty() {
                self.0.push_str("=\"");
                self.escaped(v);
                self.0.push('"');
            }
        }
        self.0.push('>');
    }

    fn close(&mut self, tag: &str) {
        self.0.push_str("</");
        self.0.push_str(tag);
        self.0.push('>');
    }

    /// A whole element holding only `words`.
    fn leaf(&mut self, tag: &str, class: &str, id: &str, attrs: &[(&str, &str)], words: &str) {
        self.open(tag, class, id, attrs);
        self.escaped(words);
        self.close(tag);
    }

    /// A button of `class` that does nothing by itself (`type="button"`).
    fn button(&mut self, class: &str, id: &str, attrs: &[(&str, &str)], words: &str) {
        let mut all = vec![("type", "button")];
        all.extend_from_slice(attrs);
        self.leaf("button", class, id, &all, words);
    }

    /// A labelled select: `<label class="inline"><span>label</span><select id>options</select>`,
    /// the label left open for what follows it inside (closed by the caller).
    fn select_open(&mut self, wrap_id: &str, wrap_attrs: &[(&str, &str)], id: &str, label: &str) {
        self.open("label", "inline", wrap_id, wrap_attrs);
        self.leaf("span", "", "", &[], label);
        self.open("select", "", id, &[]);
    }

    fn option(&mut self, value: &str, label: &str) {
        self.leaf("option", "", "", &[("value", value)], label);
    }

    /// A chart's canvas `id`, `width` × `height` pixels at most (narrower figures draw it at
    /// their width), labelled `title`.
    fn canvas(&mut self, id: &str, width: &str, height: &str, title: &str, more: &[(&str, &str)]) {
        let mut attrs = vec![
            ("width", width),
            ("data-natural-width", width),
            ("height", height),
            ("role", "img"),
            ("aria-label", title),
        ];
        attrs.extend_from_slice(more);
        self.leaf("canvas", "", id, &attrs, "");
    }

    /// The button that exports the chart `id` as a PNG.
    fn png_button(&mut self, id: &str, title: &str) {
        let label = format!("Export {title} as PNG");
        self.button(
            "small",
            "",
            &[("data-png", id), ("aria-label", &label)],
            "PNG",
        );
    }

    /// A chart's "What is this?": one click away, closed at first.
    fn explain(&mut self, about: &str) {
        self.open("details", "explain", "", &[]);
        self.leaf("summary", "", "", &[], "What is this?");
        self.leaf("p", "", "", &[], about);
        self.close("details");
    }

    /// A note and a hidden progress bar: what a long computation shows while it runs.
    fn note_and_progress(&mut self, (class, note_id): (&str, &str), (bar_id, label): (&str, &str)) {
        self.leaf("p", class, note_id, &[], "");
        self.leaf(
            "progress",
            "",
            bar_id,
            &[("aria-label", label), ("hidden", "")],
            "",
        );
    }

    /// A study's section `id` with the button `button` (labelled `words`) that opens it; left
    /// open for its content.
    fn study_open(&mut self, id: &str, button: &str, words: &str) {
        self.open("div", "comparison", id, &[]);
        self.button("", button, &[], words);
    }

    /// A study's chart `f`: hidden until drawn, its PNG button and "What is this?" (the
    /// soil models' with the choice of the DOF it shows).
    fn study_chart(&mut self, f: Figure) {
        let figure_id = format!("{}-figure", f.id);
        self.open("figure", "chart", &figure_id, &[("hidden", "")]);
        // The comparison's curves are read at the cursor as the results' charts are.
        let readout = f.id == explain::COMPARE.id;
        let focus: &[(&str, &str)] = if readout { &[("tabindex", "0")] } else { &[] };
        self.canvas(f.id, "760", &f.height.to_string(), f.title, focus);
        self.open("figcaption", "", "", &[]);
        if readout {
            self.select_open("", &[], "compare-dof", "Motion compared");
            self.option("", "the translation that moves most");
            for dof in plinth_solver::rigid::RIGID_DOF_NAMES {
                self.option(dof, &super::dof_label(dof));
            }
            self.close("select");
            self.close("label");
        }
        self.png_button(f.id, f.title);
        self.close("figcaption");
        if readout {
            self.leaf(
                "p",
                "chart-note readout",
                &format!("{}-readout", f.id),
                &[("aria-live", "polite")],
                "Point at the chart, or focus it and press ← →, for its values there.",
            );
        }
        self.explain(f.about);
        self.close("figure");
    }

    /// One chart of the results (`explain::FIGURES`), with what belongs to it.
    fn figure(&mut self, f: &Figure) {
        let Figure {
            id,
            title,
            height,
            about,
        } = *f;
        let width = if id == "chart-plan" { "420" } else { "760" };
        let height = height.to_string();
        // The value at the cursor: the pointer, or the arrow keys once the chart has the focus
        // (`dom/readout.rs`); not on the plan and the resonance picture.
        let readout = !matches!(id, "chart-plan" | "chart-resonance");
        let focus: &[(&str, &str)] = if readout { &[("tabindex", "0")] } else { &[] };
        self.open("figure", "chart", &format!("{id}-figure"), &[]);
        if id == "chart-time" {
            // The cursor on a canvas of its own over the curves (`outputs::draw_time`).
            self.open("div", "layers", "", &[]);
            self.canvas(id, width, &height, title, focus);
            let cursor = [("aria-hidden", "true")];
            self.canvas("chart-time-cursor", width, &height, title, &cursor);
            self.close("div");
            // Why the curves sit off zero (the static offset), from the results.
            self.leaf("p", "chart-note", "chart-time-note", &[], "");
        } else {
            self.canvas(id, width, &height, title, focus);
        }
        if id == "chart-sweep" {
            // While the sweep is recomputed (`outputs::set_sweep_status`).
            self.note_and_progress(
                ("chart-note sweep-note", "sweep-note"),
                ("sweep-progress", "Progress of the G sweep"),
            );
        }
        self.open("figcaption", "", "", &[]);
        if id == "chart-load" {
            self.select_open("", &[], "load", "Load component");
            self.close("select");
            self.close("label");
        }
        self.png_button(id, title);
        self.close("figcaption");
        if readout {
            self.leaf(
                "p",
                "chart-note readout",
                &format!("{id}-readout"),
                &[("aria-live", "polite")],
                "Point at the chart, or focus it and press ← →, for its values there.",
            );
        }
        self.explain(about);
        if id == "chart-plan" {
            // The plan's positions in words and numbers (filled by `outputs`).
            self.open("details", "", "", &[]);
            self.leaf("summary", "", "", &[], "Plan view as a table");
            self.leaf("div", "", "plan-table", &[], "");
            self.close("details");
        }
        self.close("figure");
        if id == "chart-time" {
            self.scene();
        }
    }

    /// The 3-D view (`dom/scene3d.rs`): its canvas, its controls and its caption, after the
    /// time chart.
    fn scene(&mut self) {
        self.open("figure", "chart scene3d", "scene3d-figure", &[]);
        let mut attrs = vec![("width", "760"), ("height", "420")];
        attrs.extend_from_slice(SCENE_CANVAS);
        self.leaf("canvas", "", "scene3d", &attrs, "");
        self.open("div", "scene3d-controls", "", &[]);
        for (tag, id, words, attrs) in SCENE_CONTROLS {
            if tag == "button" {
                self.button("small", id, attrs, words);
            } else {
                self.open("label", "inline", "", &[]);
                self.escaped(words);
                if tag == "input" {
                    self.open(tag, "", id, attrs);
                } else {
                    self.leaf(tag, "", id, attrs, "");
                }
                self.close("label");
            }
        }
        self.close("div");
        self.leaf("figcaption", "", "scene3d-caption", &[], "");
        self.explain(explain::SCENE);
        self.close("figure");
    }

    /// The header: the case picker (every case by its title, then an imported case's and the
    /// kept edits' entries, shown by `sync_header` when there is one), undo and redo, the
    /// units, the file buttons.
    fn header(&mut self) {
        self.open("header", "top", "", &[]);
        self.leaf("h1", "", "", &[], "Plinth");
        self.leaf(
            "span",
            "tagline",
            "",
            &[],
            "steady-state vibration of machine foundations (Fourier method)",
        );
        self.open("div", "controls", "", &[]);
        self.select_open("", &[], "preset", "Case");
        for name in state::case_names() {
            self.option(name, state::case_title(name));
        }
        for id in ["case-own", "case-edits"] {
            self.leaf("option", "", id, &[], "");
        }
        self.close("select");
        // Inside the picker's label, so its accessible name says it too.
        self.leaf(
            "span",
            "modified",
            "case-modified",
            &[("hidden", "")],
            "modified",
        );
        self.close("label");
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
            let attrs = [
                ("aria-keyshortcuts", keys),
                ("title", title),
                ("disabled", ""),
            ];
            self.button("", id, &attrs, label);
        }
        self.select_open("", &[], "units", "Units");
        self.option("si", "SI (N, kN, Pa, MPa, kg, m)");
        self.option("kgf", "seed (kgf, kgf·m, kgf/m²)");
        self.close("select");
        self.close("label");
        for (id, label) in [
            ("share", "Share link"),
            ("export-json", "Export case JSON"),
            ("export-csv", "Export results CSV"),
        ] {
            self.button("", id, &[], label);
        }
        self.open("label", "button-like", "", &[]);
        self.escaped("Import case JSON");
        let accept = [("type", "file"), ("accept", "application/json,.json")];
        self.open("input", "", "import", &accept);
        self.close("label");
        self.close("div");
        self.close("header");
    }

    /// The view controls above the charts: the amplitude measure, the place, the overlay of
    /// the time integration, the series shown.
    fn view_controls(&mut self) {
        self.open("div", "view-controls", "", &[]);
        self.select_open("", &[], "measure", "Amplitude measure");
        self.option("hpp", Measure::HalfPeakToPeak.label());
        self.option("max", Measure::MaxAbs.label());
        self.close("select");
        self.close("label");
        self.select_open("", &[], "point", "Response at");
        self.close("select");
        self.close("label");
        self.open("label", "inline", "", &[]);
        self.open("input", "", "overlay", &[("type", "checkbox")]);
        self.leaf("span", "", "", &[], "Overlay the built-in time integration");
        self.close("label");
        self.leaf("div", "series", "series", &[], "");
        self.close("div");
    }

    /// The studies (each on the worker once opened): the soil models side by side, the
    /// assumption explorer, the seed's figures.
    fn studies(&mut self) {
        self.study_open("soil-comparison", "compare-soil", "Compare soil models");
        self.leaf("div", "", "soil-comparison-tables", &[], "");
        // Its chart: one DOF against G under every model, the DOF chosen in its caption.
        self.study_chart(explain::COMPARE);
        self.close("div");

        self.study_open(
            "assumption-explorer",
            "explore-assumptions",
            "Explore the assumptions",
        );
        self.leaf("p", "chart-note", "explore-note", &[], "");
        self.leaf("div", "", "explore-table", &[], "");
        self.study_chart(explain::EXPLORER);
        self.close("div");

        self.study_open(
            "seed-figures",
            "show-seed-figures",
            "Show the seed paper's figures",
        );
        self.select_open(
            "paper-figure-choice",
            &[("hidden", "")],
            "paper-figure",
            "Figure",
        );
        for f in plinth_solver::seed_figures::Figure::ALL {
            self.option(f.number(), super::figure_caption(f));
        }
        self.close("select");
        self.close("label");
        self.note_and_progress(
            ("chart-note", "paper-note"),
            ("paper-progress", "Computing the seed's figures"),
        );
        self.study_chart(explain::PAPER);
        self.close("div");
    }
}

/// The whole frame, as the HTML text of the body's children.
pub fn frame_html() -> String {
    let mut h = Html::default();
    h.leaf(
        "div",
        "banner",
        "panic-banner",
        &[("hidden", ""), ("role", "alert")],
        "",
    );
    // Skip links, the first stops of the tab order (shown when focused): past the form's
    // hundreds of fields to the results, or back to the inputs.
    h.open("nav", "skip", "", &[("aria-label", "Skip links")]);
    h.leaf("a", "", "", &[("href", "#results")], "Skip to the results");
    h.leaf("a", "", "", &[("href", "#inputs")], "Skip to the inputs");
    h.close("nav");
    h.header();
    h.leaf("div", "status", "status", &[("role", "status")], "");
    h.open("main", "layout", "", &[]);
    let region = |label| [("tabindex", "-1"), ("aria-label", label)];
    h.open("section", "inputs", "inputs", &region("Inputs"));
    h.leaf("div", "", "form", &[], "");
    h.close("section");
    h.open("section", "outputs", "results", &region("Results"));
    h.leaf("ul", "messages", "messages", &[], "");
    let checks = [("aria-label", "Design checks")];
    h.leaf("ul", "messages checks", "checks", &checks, "");
    h.view_controls();
    for f in explain::FIGURES {
        h.figure(f);
    }
    h.studies();
    h.leaf("div", "tables", "tables", &[], "");
    h.close("section");
    h.close("main");
    h.0
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tags of `html` in order: (name, closing), attributes dropped.
    fn tags(html: &str) -> Vec<(String, bool)> {
        let mut out = Vec::new();
        for piece in html.split('<').skip(1) {
            let tag = piece.split('>').next().unwrap_or_default();
            let closing = tag.starts_with('/');
            let name = tag
                .trim_start_matches('/')
                .split(' ')
                .next()
                .unwrap_or_default();
            out.push((name.to_string(), closing));
        }
        out
    }

    #[test]
    fn the_frame_is_well_formed_with_every_id_once() {
        let html = frame_html();
        let mut open = Vec::new();
        for (name, closing) in tags(&html) {
            if closing {
                assert_eq!(open.pop().as_deref(), Some(name.as_str()), "{name} closed");
            } else if name != "input" {
                open.push(name);
            }
        }
        assert!(open.is_empty(), "left open: {open:?}");
        let ids: Vec<&str> = html
            .split(" id=\"")
            .skip(1)
            .map(|s| s.split('"').next().unwrap_or_default())
            .collect();
        let mut unique = ids.clone();
        unique.sort_unstable();
        unique.dedup();
        assert_eq!(unique.len(), ids.len(), "an id twice");
        let figures = explain::FIGURES
            .iter()
            .chain([&explain::EXPLORER, &explain::PAPER]);
        for f in figures {
            for id in [f.id.to_string(), format!("{}-figure", f.id)] {
                assert!(ids.contains(&id.as_str()), "{id}");
            }
        }
        for id in [
            "panic-banner",
            "preset",
            "units",
            "form",
            "tables",
            "scene3d",
            "motion-play",
        ] {
            assert!(ids.contains(&id), "{id}");
        }
        // Every case in the picker, the seed's engine block by its title.
        for name in state::case_names() {
            assert!(
                html.contains(&format!("<option value=\"{name}\">")),
                "{name}"
            );
        }
    }

    #[test]
    fn text_and_values_are_escaped() {
        let mut h = Html::default();
        h.leaf(
            "p",
            "a",
            "",
            &[("title", "\"x\" & <y>")],
            "Pais & Kausel <1988>",
        );
        assert_eq!(
            h.0,
            "<p class=\"a\" title=\"&quot;x&quot; &amp; &lt;y&gt;\">Pais &amp; Kausel &lt;1988&gt;</p>"
        );
    }
}
