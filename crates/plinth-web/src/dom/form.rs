//! The form, rebuilt from the case whenever its structure changes: groups, fields with their
//! units, the G slider, row tables, item lists with their load previews, matrices, load tables
//! (a grid of samples and the pasteable text), row buttons, the pile grid generator and the DOF
//! resizer; and the problems shown next to the fields.

use super::{add_option, by_id, document, el, input_value, set_text, text};
use crate::form::{Field, FieldKind, Node};
use crate::json_path::dom_id;
use crate::state::{self, App, Msg};
use crate::units::{Quantity, UnitSystem};
use crate::views::slider::{scale, slider_id, slider_quantity};
use plinth_solver::error::joined;
use wasm_bindgen::JsCast;
use web_sys::{Document, Element, HtmlCanvasElement, HtmlInputElement, HtmlSelectElement};

/// Rebuild the form (the caller tells the outputs that its load previews are new), and set the
/// case and unit pickers to the state's.
pub(super) fn render(app: &App, problems: &mut ProblemsShown) {
    let doc = document();
    let Some(form_box) = by_id("form") else {
        return;
    };
    form_box.set_text_content(None);
    let root = crate::form::build(&app.doc);
    let _ = form_box.append_child(&render_node(&doc, app, &root, 0));
    if let Some(s) = by_id("units").and_then(|s| s.dyn_into::<HtmlSelectElement>().ok()) {
        s.set_value(if app.units == UnitSystem::Kgf {
            "kgf"
        } else {
            "si"
        });
    }
    *problems = ProblemsShown::default();
    render_problems(app, problems);
}

fn render_node(doc: &Document, app: &App, node: &Node, depth: usize) -> Element {
    match node {
        Node::Group {
            path,
            title,
            help,
            children,
        } => {
            let fs = el(doc, if depth == 0 { "div" } else { "fieldset" }, "group");
            if depth > 0 {
                let _ = fs.append_child(&text(doc, "legend", "", title));
            }
            if let Some(help) = help {
                let _ = fs.append_child(&help_line(doc, &fs, path, help));
            }
            if depth == 0 && app.doc.get("kind").and_then(|k| k.as_str()) == Some("general") {
                let _ = fs.append_child(&dof_resizer(doc, app));
            }
            if path == "block" {
                block_switches(doc, app, &fs);
            }
            for child in children {
                let _ = fs.append_child(&render_node(doc, app, child, depth + 1));
            }
            if path == "block" {
                // What the inputs give (mass, centre), kept current by `render_problems`.
                let p = el(doc, "p", "derived");
                p.set_id("block-derived");
                let _ = p.set_attribute("aria-live", "polite");
                let _ = fs.append_child(&p);
            }
            if path == "piles" {
                let _ = fs.append_child(&grid_generator(doc));
            }
            // Problems the solver names at this group (or below it, where nothing shows them).
            let _ = fs.append_child(&problem_span(doc, path));
            fs
        }
        Node::Field(field) => render_field(doc, app, field),
        Node::Rows {
            path,
            title,
            help,
            columns,
            n_rows,
        } => {
            let fs = el(doc, "fieldset", "group");
            let _ = fs.append_child(&text(doc, "legend", "", title));
            if let Some(help) = help {
                let _ = fs.append_child(&help_line(doc, &fs, path, help));
            }
            // Not a stop of its own: the grid's first cell is (`make_grid`).
            let wrap = el(doc, "div", "table-wrap");
            let table = el(doc, "table", "rows");
            let head = el(doc, "tr", "");
            for (_, label, kind) in columns {
                let unit = kind.unit(app.units);
                let _ = head.append_child(&text(doc, "th", "", &with_unit(label, unit)));
            }
            let _ = head.append_child(&text(doc, "th", "", ""));
            let _ = table.append_child(&head);
            for i in 0..*n_rows {
                let tr = el(doc, "tr", "");
                for (key, label, kind) in columns {
                    let td = el(doc, "td", "");
                    let f = Field {
                        path: format!("{path}[{i}].{key}"),
                        label: format!("{label}, row {}", i + 1),
                        kind: *kind,
                        help: None,
                    };
                    let _ = td.append_child(&input_for(doc, app, &f));
                    let _ = td.append_child(&problem_span(doc, &f.path));
                    let _ = tr.append_child(&td);
                }
                let td = el(doc, "td", "row-buttons");
                for (action, label, aria) in [
                    ("up", "↑", "Move up"),
                    ("down", "↓", "Move down"),
                    ("remove", "✕", "Remove"),
                ] {
                    let _ = td.append_child(&row_button(
                        doc,
                        path,
                        action,
                        i,
                        label,
                        &format!("{aria} row {}", i + 1),
                    ));
                }
                if path == "units" {
                    let _ = td.append_child(&row_button(
                        doc,
                        path,
                        "inertia",
                        i,
                        "+ inertia",
                        &format!(
                            "Give unit {} its own inertia tensor (else a point mass)",
                            i + 1
                        ),
                    ));
                }
                let _ = tr.append_child(&td);
                let _ = table.append_child(&tr);
            }
            make_grid(&table, title);
            let _ = wrap.append_child(&table);
            let _ = fs.append_child(&wrap);
            // Each machine's speed on a slider too, under the table (its arrow keys are the
            // slider's, not the grid's), labelled as its cell.
            let speed = columns.iter().find(|(key, _, _)| key == "speed_rpm");
            if let Some((key, label, kind)) = speed.filter(|_| path == "machines") {
                for i in 0..*n_rows {
                    let row = el(doc, "div", "field");
                    let cell = format!("{label}, row {}", i + 1);
                    let slider_path = format!("{path}[{i}].{key}");
                    let l = text(doc, "label", "", &with_unit(&cell, kind.unit(app.units)));
                    let _ = l.set_attribute("for", &slider_id(&slider_path));
                    let _ = row.append_child(&l);
                    append_slider(doc, app, &row, &slider_path, &cell);
                    let _ = fs.append_child(&row);
                }
            }
            let _ = fs.append_child(&row_button(doc, path, "add", 0, "+ Add row", "Add a row"));
            let _ = fs.append_child(&problem_span(doc, path));
            fs
        }
        Node::Items {
            path,
            title,
            help,
            items,
        } => {
            let fs = el(doc, "fieldset", "group");
            let _ = fs.append_child(&text(doc, "legend", "", title));
            if let Some(help) = help {
                let _ = fs.append_child(&help_line(doc, &fs, path, help));
            }
            for (i, item) in items.iter().enumerate() {
                let sub = render_node(doc, app, item, depth + 1);
                if path == "loads" {
                    // A small plot of each load and of its Fourier series, drawn with the outputs.
                    if let Ok(canvas) =
                        el(doc, "canvas", "load-preview").dyn_into::<HtmlCanvasElement>()
                    {
                        canvas.set_id(&format!("load-preview-{i}"));
                        canvas.set_width(380);
                        canvas.set_height(170);
                        let _ = canvas.set_attribute("role", "img");
                        let _ =
                            canvas.set_attribute("aria-label", "Load samples and Fourier series");
                        let _ = sub.append_child(&canvas);
                    }
                }
                let buttons = el(doc, "div", "row-buttons");
                for (action, label, aria) in [
                    ("up", "↑", "Move up"),
                    ("down", "↓", "Move down"),
                    ("remove", "✕ Remove", "Remove"),
                ] {
                    let _ = buttons.append_child(&row_button(
                        doc,
                        path,
                        action,
                        i,
                        label,
                        &format!("{aria} item {}", i + 1),
                    ));
                }
                if path == "units" {
                    let has = app.doc["units"][i].get("inertia").is_some();
                    let _ = buttons.append_child(&row_button(
                        doc,
                        path,
                        "inertia",
                        i,
                        if has {
                            "Make a point mass"
                        } else {
                            "+ own inertia"
                        },
                        &if has {
                            format!("Remove the own inertia of unit {} (a point mass)", i + 1)
                        } else {
                            format!("Give unit {} its own inertia tensor", i + 1)
                        },
                    ));
                }
                let _ = sub.append_child(&buttons);
                let _ = fs.append_child(&sub);
            }
            let _ = fs.append_child(&row_button(doc, path, "add", 0, "+ Add", "Add an item"));
            let _ = fs.append_child(&problem_span(doc, path));
            fs
        }
        Node::Matrix { path, title, shape } => {
            let fs = el(doc, "fieldset", "group");
            let _ = fs.append_child(&text(doc, "legend", "", title));
            let wrap = el(doc, "div", "table-wrap");
            let table = el(doc, "table", "matrix");
            for i in 0..shape.0 {
                let tr = el(doc, "tr", "");
                for j in 0..shape.1 {
                    let td = el(doc, "td", "");
                    let f = Field {
                        path: format!("{path}[{i}][{j}]"),
                        label: format!("{title} row {} column {}", i + 1, j + 1),
                        kind: FieldKind::Number(Quantity::Plain),
                        help: None,
                    };
                    let _ = td.append_child(&input_for(doc, app, &f));
                    let _ = tr.append_child(&td);
                }
                let _ = table.append_child(&tr);
            }
            make_grid(&table, title);
            let _ = wrap.append_child(&table);
            let _ = fs.append_child(&wrap);
            let _ = fs.append_child(&problem_span(doc, path));
            fs
        }
    }
}

/// How the block's mass and centre are given: following its dimensions (a density; the centre
/// of its top face) or directly. A change keeps the block as it is (`Msg::SetBlockGiven`).
fn block_switches(doc: &Document, app: &App, fs: &Element) {
    let block = app.doc.get("block");
    let has = |key: &str| block.and_then(|b| b.get(key)).is_some();
    for (id, label, options, current) in [
        (
            "block-mass-given",
            "Mass",
            [
                ("density", "from the dimensions and a density"),
                ("given", "given directly"),
            ],
            if has("mass") { "given" } else { "density" },
        ),
        (
            "block-centre-given",
            "Position",
            [
                ("top", "by the centre of its top face"),
                ("given", "by its centre, given directly"),
            ],
            if has("centre") { "given" } else { "top" },
        ),
    ] {
        let row = el(doc, "div", "field wide-choice");
        let l = text(doc, "label", "", label);
        let _ = l.set_attribute("for", id);
        let _ = row.append_child(&l);
        let s: HtmlSelectElement = el(doc, "select", "").dyn_into().expect("select");
        s.set_id(id);
        for (value, words) in options {
            add_option(doc, &s, value, words);
        }
        s.set_value(current);
        let _ = row.append_child(&s);
        let _ = fs.append_child(&row);
    }
}

/// Rows × columns × spacing: replaces the pile layout by a grid centred on the layout origin.
fn grid_generator(doc: &Document) -> Element {
    command_box(
        doc,
        "Generate a grid layout",
        "Replaces the pile list by rows (along y) × columns (along x) piles at the given spacings, centred on the layout origin.",
        &[
            ("grid-rows", "Rows (along y)", "2".into()),
            ("grid-columns", "Columns (along x)", "2".into()),
            ("grid-spacing-x", "Spacing along x (m)", "1.3".into()),
            ("grid-spacing-y", "Spacing along y (m)", "5.285".into()),
        ],
        ("grid-generate", "Replace the layout by this grid"),
        "grid-problem",
    )
}

/// The number of DOFs of a general system, applied by a button (not while typing: passing through
/// "1" on the way to "12" must not cut the matrices).
fn dof_resizer(doc: &Document, app: &App) -> Element {
    let n = app
        .doc
        .get("stiffness")
        .and_then(|k| k.as_array())
        .map_or(0, Vec::len);
    command_box(
        doc,
        "Degrees of freedom",
        &format!("Resizes M, C and K (1 to {}); entries that remain are kept, a new DOF gets the last diagonal entries and no coupling.", state::MAX_GENERAL_DOFS),
        &[("dof-count", "Number of DOFs n", n.to_string())],
        ("dof-resize", "Resize the matrices"),
        "dof-problem",
    )
}

/// A group of inputs `(id, label, initial text)` that one button applies (their text is read when
/// it is pressed), with a message span for what it refuses.
fn command_box(
    doc: &Document,
    legend: &str,
    help: &str,
    inputs: &[(&str, &str, String)],
    (button_id, button_label): (&str, &str),
    problem_id: &str,
) -> Element {
    let fs = el(doc, "fieldset", "group");
    let _ = fs.append_child(&text(doc, "legend", "", legend));
    let _ = fs.append_child(&text(doc, "p", "help", help));
    for (id, label, value) in inputs {
        let row = el(doc, "div", "field");
        let l = text(doc, "label", "", label);
        let _ = l.set_attribute("for", id);
        let _ = row.append_child(&l);
        if let Ok(i) = el(doc, "input", "").dyn_into::<HtmlInputElement>() {
            i.set_type("text");
            i.set_id(id);
            i.set_value(value);
            let _ = i.set_attribute("inputmode", "decimal");
            let _ = row.append_child(&i);
        }
        let _ = fs.append_child(&row);
    }
    let b = text(doc, "button", "", button_label);
    b.set_id(button_id);
    let _ = b.set_attribute("type", "button");
    let _ = fs.append_child(&b);
    let problem = el(doc, "span", "problem");
    problem.set_id(problem_id);
    let _ = fs.append_child(&problem);
    fs
}

/// The grid generator's inputs as typed, as the message its button sends.
pub(super) fn grid_message() -> Msg {
    Msg::GeneratePileGrid {
        rows: input_value("grid-rows"),
        columns: input_value("grid-columns"),
        spacing_x: input_value("grid-spacing-x"),
        spacing_y: input_value("grid-spacing-y"),
    }
}

fn row_button(
    doc: &Document,
    list: &str,
    action: &str,
    index: usize,
    label: &str,
    aria: &str,
) -> Element {
    let b = text(doc, "button", "small", label);
    let _ = b.set_attribute("type", "button");
    let _ = b.set_attribute("data-list", list);
    let _ = b.set_attribute("data-row-action", action);
    let _ = b.set_attribute("data-index", &index.to_string());
    let _ = b.set_attribute("aria-label", aria);
    b
}

fn problem_span(doc: &Document, path: &str) -> Element {
    let span = el(doc, "span", "problem");
    span.set_id(&format!("{}-problem", dom_id(path)));
    let _ = span.set_attribute("aria-live", "polite");
    span
}

fn render_field(doc: &Document, app: &App, field: &Field) -> Element {
    if field.kind == FieldKind::Table {
        return render_table_field(doc, app, field);
    }
    let row = el(doc, "div", "field");
    let label = el(doc, "label", "");
    let _ = label.set_attribute("for", &dom_id(&field.path));
    label.set_text_content(Some(&labelled_with_unit(app, field)));
    let _ = row.append_child(&label);
    let input = input_for(doc, app, field);
    let _ = row.append_child(&input);
    if slider_quantity(&field.path).is_some() {
        append_slider(doc, app, &row, &field.path, &field.label);
    }
    if let Some(help) = field.help {
        let _ = row.append_child(&help_line(doc, &input, &field.path, help));
    }
    let _ = row.append_child(&problem_span(doc, &field.path));
    row
}

/// The slider of the field at `path` (G, a machine's speed; [`slider_quantity`]) and its tick
/// labels, appended to `row`; `label` names the field it moves.
fn append_slider(doc: &Document, app: &App, row: &Element, path: &str, label: &str) {
    let slider: HtmlInputElement = el(doc, "input", "slider").dyn_into().expect("input");
    slider.set_type("range");
    let id = slider_id(path);
    slider.set_id(&id);
    let _ = slider.set_attribute("data-path", path);
    let _ = slider.set_attribute("data-action", "slide");
    let _ = slider.set_attribute("aria-label", &format!("{label} (slider)"));
    let _ = row.append_child(&slider);
    // Its scale in words for the eye; the slider itself tells a screen reader its value. Right
    // after the slider (`render_problems` finds it there).
    let ticks = el(doc, "div", "slider-ticks");
    let _ = ticks.set_attribute("aria-hidden", "true");
    sync_slider(app, path, &slider, Some(ticks.clone()));
    let _ = row.append_child(&ticks);
}

/// The schema's help of the field or group at `path`: a line under its label that `owner` (its
/// input, or its fieldset) names as its description, so a screen reader reads it after the name.
fn help_line(doc: &Document, owner: &Element, path: &str, help: &str) -> Element {
    let id = format!("{}-help", dom_id(path));
    let p = text(doc, "p", "help", help);
    p.set_id(&id);
    let _ = owner.set_attribute("aria-describedby", &id);
    p
}

/// Put the slider of the field at `path` where the typed value is, on its scale
/// ([`crate::views::slider::scale`]), and its tick labels under it.
fn sync_slider(app: &App, path: &str, slider: &HtmlInputElement, ticks: Option<Element>) {
    let Some(s) = scale(app, path) else {
        return;
    };
    // Only what changed (`set_attr`): during a drag the value is the slider's own already.
    let (min, max, step, value) = (
        s.min.to_string(),
        s.max.to_string(),
        s.step.to_string(),
        s.value.to_string(),
    );
    if slider.min() != min {
        slider.set_min(&min);
    }
    if slider.max() != max {
        slider.set_max(&max);
    }
    if slider.step() != step {
        slider.set_step(&step);
    }
    if slider.value() != value {
        slider.set_value(&value);
    }
    if let Some(ticks) = ticks {
        let labels = crate::views::slider::ticks(app, path);
        let text: Vec<&str> = labels.iter().map(|(_, t)| t.as_str()).collect();
        let text = joined(&text, " ");
        // Rebuilt only when the labels change (a G move inside the range keeps them).
        if ticks.get_attribute("data-labels").as_deref() != Some(text.as_str()) {
            let _ = ticks.set_attribute("data-labels", &text);
            ticks.set_text_content(None);
            let doc = document();
            for (at, label) in labels {
                let span = el(&doc, "span", "");
                span.set_text_content(Some(&label));
                let _ = span.set_attribute("style", &format!("left: {:.2}%", at * 100.0));
                let _ = ticks.append_child(&span);
            }
        }
    }
}

/// A load table: a grid of its samples (crank angle or time against value, one input per value)
/// and, folded below it, the whole table as text, for pasting CSV or spreadsheet columns.
fn render_table_field(doc: &Document, app: &App, field: &Field) -> Element {
    let row = el(doc, "div", "field table-field");
    let unit = crate::form::table_value_unit(&app.doc, &field.path);
    let _ = row.append_child(&text(
        doc,
        "div",
        "table-title",
        &with_unit(&field.label, unit),
    ));
    let _ = row.append_child(&sample_grid(doc, app, &field.path));
    let details = el(doc, "details", "paste");
    if app.drafts.contains_key(&field.path) {
        // Text that does not parse stays open in front of the user.
        let _ = details.set_attribute("open", "");
    }
    let _ = details.append_child(&text(doc, "summary", "", "Paste or type the whole table"));
    let label = text(
        doc,
        "label",
        "help",
        "One value per line; CSV or spreadsheet columns with an optional header line (the last column is used).",
    );
    let _ = label.set_attribute("for", &dom_id(&field.path));
    let _ = details.append_child(&label);
    let _ = details.append_child(&input_for(doc, app, field));
    let _ = row.append_child(&details);
    let _ = row.append_child(&problem_span(doc, &field.path));
    row
}

/// The grid of a load table's samples: row labels from its step (or period), one input per value.
fn sample_grid(doc: &Document, app: &App, path: &str) -> Element {
    // Not a stop of its own: its cells are one (the grid pattern, `grid_key`).
    let wrap = el(doc, "div", "samples-wrap");
    wrap.set_id(&format!("{}-grid", dom_id(path)));
    let (axis, xs) = crate::form::table_axis(&app.doc, path);
    let unit = crate::form::table_value_unit(&app.doc, path);
    let table = el(doc, "table", "samples");
    let head = el(doc, "tr", "");
    let _ = head.append_child(&text(doc, "th", "", axis));
    let _ = head.append_child(&text(doc, "th", "", &with_unit("value", unit)));
    let _ = table.append_child(&head);
    for (i, x) in xs.iter().enumerate() {
        let tr = el(doc, "tr", "");
        let x = crate::units::format_number(*x);
        let th = text(doc, "th", "", &x);
        let _ = th.set_attribute("scope", "row");
        let _ = tr.append_child(&th);
        let td = el(doc, "td", "");
        let cell = Field {
            path: format!("{path}[{i}]"),
            label: format!("{} at {axis} = {x}", with_unit("value", unit)),
            kind: FieldKind::Number(Quantity::Plain),
            help: None,
        };
        let _ = td.append_child(&input_for(doc, app, &cell));
        let _ = tr.append_child(&td);
        let _ = table.append_child(&tr);
    }
    make_grid(&table, &format!("Samples: {axis} and value"));
    let _ = wrap.append_child(&table);
    wrap
}

/// A table of controls as one stop of the Tab order, its first control (the grid pattern,
/// issue 18, point 14: every load-table sample, row input and matrix entry had been one, 267 Tab
/// presses to the results); the arrow keys move inside it (`grid_key` in `dom/focus.rs`).
fn make_grid(table: &Element, label: &str) {
    let _ = table.set_attribute("role", "grid");
    let _ = table.set_attribute("aria-label", label);
    if let Ok(cells) = table.query_selector_all("input, select, button") {
        for i in 0..cells.length() {
            if let Some(cell) = cells.item(i).and_then(|c| c.dyn_into::<Element>().ok()) {
                let _ = cell.set_attribute("tabindex", if i == 0 { "0" } else { "-1" });
            }
        }
    }
}

/// After an edit of a load table in one of its two views, bring the other up to date; the element
/// that has the focus is never rewritten under the user's cursor.
pub(super) fn refresh_table(app: &App, path: &str) {
    let doc = document();
    let focused = doc.active_element();
    let is_focused = |e: &Element| focused.as_ref().is_some_and(|f| f == e);
    if let Some(t) =
        by_id(&dom_id(path)).and_then(|e| e.dyn_into::<web_sys::HtmlTextAreaElement>().ok())
    {
        if !is_focused(&t) {
            t.set_value(&app.field_text(path, FieldKind::Table));
        }
    }
    let Some(grid) = by_id(&format!("{}-grid", dom_id(path))) else {
        return;
    };
    if focused.as_ref().is_some_and(|f| grid.contains(Some(f))) {
        // A cell is being typed in: the row count is unchanged, refresh the other cells only.
        let n = json_path_len(app, path);
        for i in 0..n {
            let cell_path = format!("{path}[{i}]");
            if let Some(input) =
                by_id(&dom_id(&cell_path)).and_then(|e| e.dyn_into::<HtmlInputElement>().ok())
            {
                if !is_focused(&input) {
                    input
                        .set_value(&app.field_text(&cell_path, FieldKind::Number(Quantity::Plain)));
                }
            }
        }
    } else {
        let _ = grid.replace_with_with_node_1(&sample_grid(&doc, app, path));
    }
}

fn json_path_len(app: &App, path: &str) -> usize {
    crate::json_path::get(&app.doc, path)
        .and_then(|v| v.as_array())
        .map_or(0, Vec::len)
}

fn input_for(doc: &Document, app: &App, field: &Field) -> Element {
    let id = dom_id(&field.path);
    let value = app.field_text(&field.path, field.kind);
    let e: Element = match field.kind {
        FieldKind::Table => {
            let t = el(doc, "textarea", "table-input");
            let _ = t.set_attribute("rows", "8");
            let _ = t.set_attribute("data-action", "table");
            let _ = t.set_attribute("spellcheck", "false");
            t.set_text_content(Some(&value));
            t
        }
        FieldKind::Choice(options) => {
            let s: HtmlSelectElement = el(doc, "select", "").dyn_into().expect("select");
            for o in options {
                add_option(doc, &s, o.value, o.label);
            }
            s.set_value(&value);
            let _ = s.set_attribute("data-action", "choice");
            s.into()
        }
        FieldKind::InputPath => {
            // The case's own numbers, by their words; "none" takes the range out.
            let s: HtmlSelectElement = el(doc, "select", "").dyn_into().expect("select");
            add_option(doc, &s, "", "none");
            for (path, words) in plinth_solver::case::checks::rangeable_inputs(&app.doc) {
                add_option(doc, &s, &path, &words);
            }
            s.set_value(&value);
            let _ = s.set_attribute("data-action", "choice");
            s.into()
        }
        FieldKind::Bool => {
            let i: HtmlInputElement = el(doc, "input", "").dyn_into().expect("input");
            i.set_type("checkbox");
            i.set_checked(value == "true");
            let _ = i.set_attribute("data-action", "bool");
            i.into()
        }
        FieldKind::Number(_) | FieldKind::Text | FieldKind::Names => {
            let i: HtmlInputElement = el(doc, "input", "").dyn_into().expect("input");
            i.set_type("text");
            if matches!(field.kind, FieldKind::Number(_)) {
                let _ = i.set_attribute("inputmode", "decimal");
            }
            i.set_value(&value);
            let _ = i.set_attribute("data-action", "edit");
            i.into()
        }
    };
    e.set_id(&id);
    let _ = e.set_attribute("data-path", &field.path);
    let _ = e.set_attribute("aria-label", &labelled_with_unit(app, field));
    e
}

/// A field's label with its unit in the current system, e.g. "Shear modulus G (MPa)": the visible
/// label and the accessible name, so a screen reader says the unit too.
fn labelled_with_unit(app: &App, field: &Field) -> String {
    match field.unit(app.units) {
        "–" => field.label.clone(),
        unit => with_unit(&field.label, unit),
    }
}

/// `label (unit)`, or the bare label when there is no unit.
fn with_unit(label: &str, unit: &str) -> String {
    if unit.is_empty() {
        label.to_string()
    } else {
        format!("{label} ({unit})")
    }
}

/// The field problems the form shows: each message span's id and text, and the inputs marked
/// invalid. Kept so that an edit writes only what changed: clearing and rewriting the spans at
/// every edit (a query over the several hundred of the form and a read of each) cost 0.4 ms of
/// each G-slider move (a CPU profile in Chromium).
#[derive(Default)]
pub(super) struct ProblemsShown {
    spans: Vec<(String, String)>,
    invalid: Vec<String>,
}

/// The problems next to their fields (or the nearest group that shows them), and the fields
/// marked invalid; what was shown before (`shown`) and is no longer a problem cleared.
pub(super) fn render_problems(app: &App, shown: &mut ProblemsShown) {
    let (spans, invalid) = problem_spans(app);
    for (id, _) in &shown.spans {
        if !spans.iter().any(|(k, _)| k == id) {
            if let Some(span) = by_id(id) {
                span.set_text_content(None);
            }
        }
    }
    // Read back, not taken from `shown`: a table refreshed since has new, empty spans.
    for (id, text) in &spans {
        if let Some(span) = by_id(id) {
            if span.text_content().as_deref() != Some(text.as_str()) {
                span.set_text_content(Some(text));
            }
        }
    }
    for id in &shown.invalid {
        if !invalid.contains(id) {
            if let Some(input) = by_id(id) {
                let _ = input.remove_attribute("aria-invalid");
            }
        }
    }
    for id in &invalid {
        if let Some(input) = by_id(id) {
            if !input.has_attribute("aria-invalid") {
                let _ = input.set_attribute("aria-invalid", "true");
            }
        }
    }
    *shown = ProblemsShown { spans, invalid };
    if let Some(span) = by_id("grid-problem") {
        set_text(&span, app.grid_problem.as_deref());
    }
    if let Some(span) = by_id("dof-problem") {
        set_text(&span, app.dof_problem.as_deref());
    }
    // Every slider the form has (G, each machine's speed), its tick labels right after it.
    if let Ok(sliders) = document().query_selector_all("input.slider") {
        for i in 0..sliders.length() {
            let Some(slider) = sliders
                .item(i)
                .and_then(|n| n.dyn_into::<HtmlInputElement>().ok())
            else {
                continue;
            };
            if let Some(path) = slider.get_attribute("data-path") {
                sync_slider(app, &path, &slider, slider.next_element_sibling());
            }
        }
    }
    if let Some(p) = by_id("block-derived") {
        set_text(&p, crate::views::block_readout(app).as_deref());
    }
}

/// Where each field problem is shown: (message span id, its text), the messages of one span
/// joined; and the ids of the inputs to mark invalid.
fn problem_spans(app: &App) -> (Vec<(String, String)>, Vec<String>) {
    let mut spans: Vec<(String, String)> = Vec::new();
    let mut invalid = Vec::new();
    for (path, message) in &app.field_problems {
        let id = dom_id(path);
        // The field's own message span, else the nearest enclosing group's (a grid cell, a matrix
        // entry, a problem the solver names at a list), the message then saying where.
        let mut at = path.as_str();
        let span = loop {
            let span_id = format!("{}-problem", dom_id(at));
            if by_id(&span_id).is_some() {
                break Some(span_id);
            }
            match crate::json_path::parent(at) {
                Some(up) => at = up,
                None => break None,
            }
        };
        if let Some(span_id) = span {
            let line = if at == path {
                message.clone()
            } else if let Some((_, i)) = crate::form::table_of_cell(&app.doc, path) {
                format!("value {}: {message}", i + 1)
            } else {
                format!(
                    "{}: {message}",
                    crate::json_path::describe_below(&path[at.len()..])
                )
            };
            match spans.iter_mut().find(|(k, _)| *k == span_id) {
                Some((_, text)) => *text = format!("{text}; {line}"),
                None => spans.push((span_id, line)),
            }
        }
        if by_id(&id).is_some() {
            invalid.push(id);
        }
    }
    (spans, invalid)
}
