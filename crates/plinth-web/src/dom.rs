//! The only module that touches the DOM: builds the page, delegates events to `state::update`,
//! renders the form, the charts (plotters on canvas) and the tables. No `innerHTML` anywhere:
//! user text only ever reaches the page as text nodes and input values.

use crate::canvas::Canvas;
use crate::form::{self, Field, FieldKind, Node, SHEAR_MODULUS_PATH};
use crate::json_path::dom_id;
use crate::state::{self, App, Measure, Msg};
use crate::units::{Quantity, UnitSystem};
use crate::views::{self, Table};
use plotters_backend::DrawingBackend;
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::{JsCast, JsValue};
use web_sys::{
    Document, Element, HtmlCanvasElement, HtmlElement, HtmlInputElement, HtmlSelectElement,
};

/// The preset the page opens with: the seed's Kirloskar engine case on the 1.5 m block.
pub const DEFAULT_PRESET: &str = "paper-block-1.5m";
const STORAGE_KEY: &str = "plinth-case-v1";

thread_local! {
    static APP: RefCell<Option<Rc<RefCell<App>>>> = const { RefCell::new(None) };
}

fn document() -> Document {
    web_sys::window()
        .and_then(|w| w.document())
        .expect("a browser document")
}

fn el(doc: &Document, tag: &str, class: &str) -> Element {
    let e = doc.create_element(tag).expect("valid tag");
    if !class.is_empty() {
        e.set_class_name(class);
    }
    e
}

fn text(doc: &Document, tag: &str, class: &str, content: &str) -> Element {
    let e = el(doc, tag, class);
    e.set_text_content(Some(content));
    e
}

fn by_id(id: &str) -> Option<Element> {
    document().get_element_by_id(id)
}

fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map(|p| p.now())
        .unwrap_or(0.0)
}

/// Build the page, restore or load the case, solve and draw.
pub fn mount() {
    std::panic::set_hook(Box::new(|info| {
        let message = info.to_string();
        web_sys::console::error_1(&JsValue::from_str(&message));
        if let Some(banner) = by_id("panic-banner") {
            banner.set_text_content(Some(&format!(
                "Plinth hit an internal error (a bug; your case is kept in this browser's storage). Reload the page to continue. Details: {message}"
            )));
            let _ = banner.remove_attribute("hidden");
        }
    }));
    let doc = document();
    let body = doc.body().expect("a body");
    build_skeleton(&doc, &body);
    let app = initial_app();
    let app = Rc::new(RefCell::new(app));
    APP.with(|a| *a.borrow_mut() = Some(app.clone()));
    install_listeners(&doc);
    let t0 = now_ms();
    render_form(&app.borrow());
    render_outputs(&app.borrow(), false);
    set_status(&app.borrow(), 0.0, now_ms() - t0);
    // performance.now() counts from navigation start: the time to the first plot.
    if let Some(status) = by_id("status") {
        let _ = status.set_attribute("data-first-plot-ms", &format!("{:.1}", now_ms()));
    }
}

/// From a share link (`#case=`), else the autosaved case, else the default preset.
fn initial_app() -> App {
    let window = web_sys::window().expect("a window");
    let mut app = App::new(DEFAULT_PRESET);
    let from_hash = window
        .location()
        .hash()
        .ok()
        .and_then(|h| h.strip_prefix("#case=").map(str::to_string))
        .and_then(|enc| js_sys::decode_uri_component(&enc).ok())
        .and_then(|s| s.as_string());
    let saved = || {
        window
            .local_storage()
            .ok()
            .flatten()
            .and_then(|s| s.get_item(STORAGE_KEY).ok().flatten())
    };
    if let Some(json) = from_hash.or_else(saved) {
        state::update(&mut app, Msg::Import(json));
    }
    app
}

fn build_skeleton(doc: &Document, body: &HtmlElement) {
    let banner = el(doc, "div", "banner");
    banner.set_id("panic-banner");
    let _ = banner.set_attribute("hidden", "");
    let _ = banner.set_attribute("role", "alert");
    let _ = body.append_child(&banner);

    let header = el(doc, "header", "top");
    let _ = header.append_child(&text(doc, "h1", "", "Plinth"));
    let _ = header.append_child(&text(
        doc,
        "span",
        "tagline",
        "steady-state vibration of machine foundations (Fourier method)",
    ));
    let controls = el(doc, "div", "controls");
    let preset = select(doc, "preset", "Case");
    for name in state::case_names() {
        add_option(doc, &preset.1, name, name);
    }
    let _ = controls.append_child(&preset.0);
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
    let _ = inputs.set_attribute("aria-label", "Inputs");
    let form_box = el(doc, "div", "");
    form_box.set_id("form");
    let _ = inputs.append_child(&form_box);
    let outputs = el(doc, "section", "outputs");
    let _ = outputs.set_attribute("aria-label", "Results");
    let messages = el(doc, "ul", "messages");
    messages.set_id("messages");
    let _ = outputs.append_child(&messages);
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
    for (id, title, height) in [
        ("chart-time", "Response vs time", 360),
        ("chart-sweep", "Amplitude vs soil G", 320),
        ("chart-resonance", "Resonance picture", 260),
        ("chart-load", "Load component and its Fourier series", 240),
        ("chart-plan", "Plan view", 420),
    ] {
        let figure = el(doc, "figure", "chart");
        figure.set_id(&format!("{id}-figure"));
        let canvas: HtmlCanvasElement = el(doc, "canvas", "").dyn_into().expect("canvas");
        canvas.set_id(id);
        canvas.set_width(if id == "chart-plan" { 420 } else { 760 });
        canvas.set_height(height);
        let _ = canvas.set_attribute("role", "img");
        let _ = canvas.set_attribute("aria-label", title);
        let _ = figure.append_child(&canvas);
        let caption = el(doc, "figcaption", "");
        if id == "chart-load" {
            let load = select(doc, "load", "Load component");
            let _ = caption.append_child(&load.0);
        }
        let png = text(doc, "button", "small", "PNG");
        let _ = png.set_attribute("type", "button");
        let _ = png.set_attribute("data-png", id);
        let _ = png.set_attribute("aria-label", &format!("Export {title} as PNG"));
        let _ = caption.append_child(&png);
        let _ = figure.append_child(&caption);
        let _ = outputs.append_child(&figure);
    }
    let tables = el(doc, "div", "tables");
    tables.set_id("tables");
    let _ = outputs.append_child(&tables);
    let _ = main.append_child(&inputs);
    let _ = main.append_child(&outputs);
    let _ = body.append_child(&main);
}

fn select(doc: &Document, id: &str, label: &str) -> (Element, HtmlSelectElement) {
    let wrap = el(doc, "label", "inline");
    let _ = wrap.append_child(&text(doc, "span", "", label));
    let s: HtmlSelectElement = el(doc, "select", "").dyn_into().expect("select");
    s.set_id(id);
    let _ = wrap.append_child(&s);
    (wrap, s)
}

fn add_option(doc: &Document, s: &HtmlSelectElement, value: &str, label: &str) {
    let o = text(doc, "option", "", label);
    let _ = o.set_attribute("value", value);
    let _ = s.append_child(&o);
}

/// Apply a message and redraw what it needs; timings go to the status line.
fn dispatch(msg: Msg) {
    dispatch_timed(msg);
}

/// `dispatch`, returning the time `update` took (ms).
fn dispatch_timed(msg: Msg) -> f64 {
    let Some(app) = APP.with(|a| a.borrow().clone()) else {
        return 0.0;
    };
    let t0 = now_ms();
    let redraw = state::update(&mut app.borrow_mut(), msg);
    let t1 = now_ms();
    let app = app.borrow();
    if redraw.form {
        render_form(&app);
    } else {
        for table in &redraw.refresh_tables {
            refresh_table(&app, table);
        }
    }
    render_problems(&app);
    if redraw.outputs {
        render_outputs(&app, redraw.only_g);
    }
    let t2 = now_ms();
    LAST_COST_MS.set(t2 - t0);
    set_status(&app, t1 - t0, t2 - t1);
    if let Some(storage) = web_sys::window().and_then(|w| w.local_storage().ok().flatten()) {
        let _ = storage.set_item(STORAGE_KEY, &app.case_json());
    }
    t1 - t0
}

fn set_status(app: &App, solve_ms: f64, draw_ms: f64) {
    let Some(status) = by_id("status") else {
        return;
    };
    let state = if app.stale {
        "stale: showing the last valid result"
    } else {
        "up to date"
    };
    status.set_text_content(Some(&format!(
        "{} — {state}. Last edit: solve {solve_ms:.1} ms, draw {draw_ms:.1} ms.",
        app.preset
    )));
    let _ = status.set_attribute("data-solve-ms", &format!("{solve_ms:.3}"));
    let _ = status.set_attribute("data-draw-ms", &format!("{draw_ms:.3}"));
    let _ = status.set_attribute("data-stale", if app.stale { "1" } else { "0" });
}

fn install_listeners(doc: &Document) {
    let on = |target: &Element, event: &str, f: Box<dyn FnMut(web_sys::Event)>| {
        let cb = Closure::wrap(f);
        let _ = target.add_event_listener_with_callback(event, cb.as_ref().unchecked_ref());
        cb.forget();
    };
    let form_box = by_id("form").expect("form");
    on(&form_box, "input", Box::new(|e| form_event(&e, false)));
    on(&form_box, "change", Box::new(|e| form_event(&e, true)));
    on(&form_box, "click", Box::new(|e| form_click(&e)));
    let body: Element = doc.body().expect("body").into();
    on(
        &body,
        "click",
        Box::new(|e| {
            let Some(target) = e.target().and_then(|t| t.dyn_into::<Element>().ok()) else {
                return;
            };
            if let Some(id) = target.get_attribute("data-png") {
                export_png(&id);
                return;
            }
            match target.id().as_str() {
                "share" => share_link(),
                "grid-generate" => generate_grid(),
                "dof-resize" => {
                    let text = by_id("dof-count")
                        .and_then(|e| e.dyn_into::<HtmlInputElement>().ok())
                        .map(|i| i.value())
                        .unwrap_or_default();
                    dispatch(Msg::SetDofCount(text));
                }
                "export-json" => with_app(|app| {
                    download("plinth-case.json", "application/json", &app.case_json())
                }),
                "export-csv" => with_app(|app| {
                    if let Some(csv) = views::results_csv(app) {
                        download("plinth-results.csv", "text/csv", &csv);
                    }
                }),
                _ => {}
            }
        }),
    );
    on(
        &body,
        "change",
        Box::new(|e| {
            let Some(target) = e.target().and_then(|t| t.dyn_into::<Element>().ok()) else {
                return;
            };
            let value = target.dyn_ref::<HtmlSelectElement>().map(|s| s.value());
            match (target.id().as_str(), value) {
                ("preset", Some(v)) => dispatch(Msg::LoadPreset(v)),
                ("units", Some(v)) => dispatch(Msg::SetUnits(if v == "kgf" {
                    UnitSystem::Kgf
                } else {
                    UnitSystem::Si
                })),
                ("measure", Some(v)) => dispatch(Msg::SetMeasure(if v == "max" {
                    Measure::MaxAbs
                } else {
                    Measure::HalfPeakToPeak
                })),
                ("point", Some(v)) => dispatch(Msg::SelectPoint((!v.is_empty()).then_some(v))),
                ("load", Some(v)) => dispatch(Msg::SelectLoad(v.parse().unwrap_or(0))),
                ("import", _) => import_file(&target),
                ("overlay", _) => {
                    let on = target
                        .dyn_ref::<HtmlInputElement>()
                        .is_some_and(|i| i.checked());
                    run_overlay(on);
                }
                _ => {
                    if let Some(name) = target.get_attribute("data-series") {
                        dispatch(Msg::ToggleSeries(name));
                    }
                }
            }
        }),
    );
}

/// Tick: the update solves by Fourier again, then the page integrates in time, both timed,
/// and hands the comparison to the state, which shows the overlay and the table.
fn run_overlay(on: bool) {
    let fourier_ms = dispatch_timed(Msg::SetOverlay(on));
    if !on {
        return;
    }
    let Some(app) = APP.with(|a| a.borrow().clone()) else {
        return;
    };
    let t0 = now_ms();
    let result = state::cross_check(&app.borrow());
    let integration_ms = now_ms() - t0;
    dispatch(Msg::CrossChecked(state::CrossCheck {
        result,
        fourier_ms,
        integration_ms,
    }));
}

fn with_app(f: impl FnOnce(&App)) {
    if let Some(app) = APP.with(|a| a.borrow().clone()) {
        f(&app.borrow());
    }
}

/// Form inputs carry `data-path` and `data-action`; one delegated listener serves them all.
fn form_event(e: &web_sys::Event, is_change: bool) {
    let Some(target) = e.target().and_then(|t| t.dyn_into::<Element>().ok()) else {
        return;
    };
    let (Some(path), Some(action)) = (
        target.get_attribute("data-path"),
        target.get_attribute("data-action"),
    ) else {
        return;
    };
    let value = if let Some(i) = target.dyn_ref::<HtmlInputElement>() {
        if action == "bool" {
            i.checked().to_string()
        } else {
            i.value()
        }
    } else if let Some(t) = target.dyn_ref::<web_sys::HtmlTextAreaElement>() {
        t.value()
    } else if let Some(s) = target.dyn_ref::<HtmlSelectElement>() {
        s.value()
    } else {
        return;
    };
    let msg = match (action.as_str(), is_change) {
        ("edit", false) => Msg::Edit { path, text: value },
        ("table", false) => Msg::EditTable { path, text: value },
        ("slide", false) => match value.parse::<f64>() {
            Ok(si) => {
                // Keep the number field in step with the slider.
                with_app(|app| {
                    if let Some(field) =
                        by_id(&dom_id(&path)).and_then(|f| f.dyn_into::<HtmlInputElement>().ok())
                    {
                        field.set_value(&Quantity::Modulus.format(si, app.units));
                    }
                });
                Msg::Slide { path, si }
            }
            Err(_) => return,
        },
        ("bool", true) => Msg::SetBool {
            path,
            value: value == "true",
        },
        ("choice", true) => Msg::SetChoice { path, value },
        _ => return,
    };
    submit_typing(msg);
}

/// An edit longer than this (ms, one frame at 60 Hz) makes the next typing coalesce.
const FRAME_MS: f64 = 16.0;

thread_local! {
    /// Cost (solve + draw, ms) of the last dispatched edit.
    static LAST_COST_MS: std::cell::Cell<f64> = const { std::cell::Cell::new(0.0) };
    /// The latest typing or slider message waiting for the next animation frame.
    static PENDING: RefCell<Option<Msg>> = const { RefCell::new(None) };
}

fn msg_path(msg: &Msg) -> Option<&str> {
    match msg {
        Msg::Edit { path, .. } | Msg::Slide { path, .. } | Msg::EditTable { path, .. } => {
            Some(path)
        }
        _ => None,
    }
}

/// Typing and slider moves are solved and drawn synchronously while an edit costs less than a
/// frame; once one costs more, the following ones coalesce into one `requestAnimationFrame`, so
/// only the latest state is solved. A pending edit of another field is applied first: nothing
/// typed is dropped.
fn submit_typing(msg: Msg) {
    let pending = PENDING.with(|p| p.borrow().is_some());
    if LAST_COST_MS.get() <= FRAME_MS && !pending {
        dispatch(msg);
        return;
    }
    let previous = PENDING.with(|p| {
        let mut p = p.borrow_mut();
        let differs = p
            .as_ref()
            .is_some_and(|old| msg_path(old) != msg_path(&msg));
        let previous = if differs { p.take() } else { None };
        *p = Some(msg);
        previous
    });
    if let Some(previous) = previous {
        dispatch(previous);
    }
    if !pending {
        set_pending_flag(true);
        let cb = Closure::once_into_js(|| {
            if let Some(msg) = PENDING.with(|p| p.borrow_mut().take()) {
                dispatch(msg);
            }
            set_pending_flag(false);
        });
        if let Some(w) = web_sys::window() {
            let _ = w.request_animation_frame(cb.unchecked_ref());
        }
    }
}

fn set_pending_flag(on: bool) {
    if let Some(status) = by_id("status") {
        let _ = status.set_attribute("data-pending", if on { "1" } else { "0" });
    }
}

fn form_click(e: &web_sys::Event) {
    let Some(target) = e.target().and_then(|t| t.dyn_into::<Element>().ok()) else {
        return;
    };
    let (Some(path), Some(action)) = (
        target.get_attribute("data-list"),
        target.get_attribute("data-row-action"),
    ) else {
        return;
    };
    let index = target
        .get_attribute("data-index")
        .and_then(|i| i.parse().ok())
        .unwrap_or(0);
    dispatch(match action.as_str() {
        "add" => Msg::AddRow { path },
        "inertia" => Msg::ToggleInertia { path, index },
        "remove" => Msg::RemoveRow { path, index },
        "up" => Msg::MoveRow {
            path,
            index,
            up: true,
        },
        "down" => Msg::MoveRow {
            path,
            index,
            up: false,
        },
        _ => return,
    });
}

fn render_form(app: &App) {
    // The form holds the load preview canvases: new ones must be drawn.
    SHOWN_LOADS.with(|k| *k.borrow_mut() = None);
    let doc = document();
    let Some(form_box) = by_id("form") else {
        return;
    };
    form_box.set_text_content(None);
    let root = form::build(&app.doc);
    let _ = form_box.append_child(&render_node(&doc, app, &root, 0));
    if let Some(s) = by_id("preset").and_then(|s| s.dyn_into::<HtmlSelectElement>().ok()) {
        s.set_value(&app.preset);
    }
    if let Some(s) = by_id("units").and_then(|s| s.dyn_into::<HtmlSelectElement>().ok()) {
        s.set_value(if app.units == UnitSystem::Kgf {
            "kgf"
        } else {
            "si"
        });
    }
    render_problems(app);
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
                let _ = fs.append_child(&text(doc, "p", "help", help));
            }
            if depth == 0 && app.doc.get("kind").and_then(|k| k.as_str()) == Some("general") {
                let _ = fs.append_child(&dof_resizer(doc, app));
            }
            for child in children {
                let _ = fs.append_child(&render_node(doc, app, child, depth + 1));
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
                let _ = fs.append_child(&text(doc, "p", "help", help));
            }
            let wrap = el(doc, "div", "table-wrap");
            let table = el(doc, "table", "rows");
            let head = el(doc, "tr", "");
            for (key, label, kind) in columns {
                let f = Field {
                    path: format!("{path}[0].{key}"),
                    label: label.clone(),
                    kind: *kind,
                };
                let unit = f.unit(app.units);
                let _ = head.append_child(&text(doc, "th", "", &with_unit(label, unit)));
                let _ = key;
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
            let _ = wrap.append_child(&table);
            let _ = fs.append_child(&wrap);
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
                let _ = fs.append_child(&text(doc, "p", "help", help));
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
                    };
                    let _ = td.append_child(&input_for(doc, app, &f));
                    let _ = tr.append_child(&td);
                }
                let _ = table.append_child(&tr);
            }
            let _ = wrap.append_child(&table);
            let _ = fs.append_child(&wrap);
            let _ = fs.append_child(&problem_span(doc, path));
            fs
        }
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

fn generate_grid() {
    let read = |id: &str| {
        by_id(id)
            .and_then(|e| e.dyn_into::<HtmlInputElement>().ok())
            .map(|i| i.value())
            .unwrap_or_default()
    };
    let msg = Msg::GeneratePileGrid {
        rows: read("grid-rows"),
        columns: read("grid-columns"),
        spacing_x: read("grid-spacing-x"),
        spacing_y: read("grid-spacing-y"),
    };
    dispatch(msg);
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
    let _ = row.append_child(&input_for(doc, app, field));
    if field.path == SHEAR_MODULUS_PATH {
        let slider: HtmlInputElement = el(doc, "input", "slider").dyn_into().expect("input");
        slider.set_type("range");
        slider.set_id("g-slider");
        let (lo, hi) = app.view.sweep_range_pa;
        slider.set_min(&lo.to_string());
        slider.set_max(&hi.to_string());
        slider.set_step(&((hi - lo) / 400.0).to_string());
        slider.set_value(&app.shear_modulus_pa().unwrap_or(lo).to_string());
        let _ = slider.set_attribute("data-path", &field.path);
        let _ = slider.set_attribute("data-action", "slide");
        let _ = slider.set_attribute("aria-label", "Soil shear modulus G (slider)");
        let _ = row.append_child(&slider);
    }
    let _ = row.append_child(&problem_span(doc, &field.path));
    row
}

/// A load table: a grid of its samples (crank angle or time against value, one input per value)
/// and, folded below it, the whole table as text, for pasting CSV or spreadsheet columns.
fn render_table_field(doc: &Document, app: &App, field: &Field) -> Element {
    let row = el(doc, "div", "field table-field");
    let unit = form::table_value_unit(&app.doc, &field.path);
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
    let wrap = el(doc, "div", "samples-wrap");
    wrap.set_id(&format!("{}-grid", dom_id(path)));
    let (axis, xs) = form::table_axis(&app.doc, path);
    let unit = form::table_value_unit(&app.doc, path);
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
        };
        let _ = td.append_child(&input_for(doc, app, &cell));
        let _ = tr.append_child(&td);
        let _ = table.append_child(&tr);
    }
    let _ = wrap.append_child(&table);
    wrap
}

/// After an edit of a load table in one of its two views, bring the other up to date; the element
/// that has the focus is never rewritten under the user's cursor.
fn refresh_table(app: &App, path: &str) {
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
                add_option(doc, &s, o, o);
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

fn render_problems(app: &App) {
    let doc = document();
    if let Ok(spans) = doc.query_selector_all(".problem") {
        for i in 0..spans.length() {
            if let Some(node) = spans.item(i) {
                node.set_text_content(None);
            }
        }
    }
    if let Ok(invalid) = doc.query_selector_all("[aria-invalid]") {
        for i in 0..invalid.length() {
            if let Some(e) = invalid.item(i).and_then(|n| n.dyn_into::<Element>().ok()) {
                let _ = e.remove_attribute("aria-invalid");
            }
        }
    }
    if let Some(span) = by_id("grid-problem") {
        span.set_text_content(app.grid_problem.as_deref());
    }
    if let Some(span) = by_id("dof-problem") {
        span.set_text_content(app.dof_problem.as_deref());
    }
    for (path, message) in &app.field_problems {
        let id = dom_id(path);
        // The field's own message span, else the nearest enclosing group's (a grid cell, a matrix
        // entry, a problem the solver names at a list), the message then saying where.
        let mut at = path.as_str();
        let span = loop {
            if let Some(span) = by_id(&format!("{}-problem", dom_id(at))) {
                break Some(span);
            }
            match crate::json_path::parent(at) {
                Some(up) => at = up,
                None => break None,
            }
        };
        if let Some(span) = span {
            let line = if at == path {
                message.clone()
            } else if let Some((_, i)) = form::table_of_cell(&app.doc, path) {
                format!("value {}: {message}", i + 1)
            } else {
                format!(
                    "{}: {message}",
                    crate::json_path::describe_below(&path[at.len()..])
                )
            };
            let before = span.text_content().unwrap_or_default();
            span.set_text_content(Some(&if before.is_empty() {
                line
            } else {
                format!("{before}; {line}")
            }));
        }
        if let Some(input) = by_id(&id) {
            let _ = input.set_attribute("aria-invalid", "true");
        }
    }
}

/// The sweep curves do not depend on the current G: they are drawn once into an off-screen
/// canvas, and a G change only copies that image and draws the current-G marker on it.
fn draw_sweep(app: &App) {
    let Some(mut spec) = views::sweep_chart(app) else {
        draw_chart("chart-sweep", None);
        return;
    };
    let Some(canvas) = by_id("chart-sweep").and_then(|c| c.dyn_into::<HtmlCanvasElement>().ok())
    else {
        return;
    };
    let markers = std::mem::take(&mut spec.markers);
    let key = (app.sweep.clone(), spec.clone());
    let cached = SWEEP_CACHE.with(|c| {
        c.borrow()
            .as_ref()
            .filter(|(k, _, _)| *k == key)
            .map(|(_, image, map)| (image.clone(), *map))
    });
    let (image, map) = match cached {
        Some(hit) => hit,
        None => {
            let Some(image) = document()
                .create_element("canvas")
                .ok()
                .and_then(|c| c.dyn_into::<HtmlCanvasElement>().ok())
            else {
                return;
            };
            image.set_width(canvas.width());
            image.set_height(canvas.height());
            let Some(mut backend) = Canvas::new(image.clone()) else {
                return;
            };
            let map = match crate::chart::draw(&mut backend, &spec) {
                Ok(map) => map,
                Err(e) => {
                    web_sys::console::warn_1(&JsValue::from_str(&e));
                    return;
                }
            };
            let _ = backend.present();
            SWEEP_CACHE.with(|c| *c.borrow_mut() = Some((key, image.clone(), map)));
            (image, map)
        }
    };
    if let Some(f) = by_id("chart-sweep-figure") {
        let _ = f.remove_attribute("hidden");
    }
    let Some(ctx) = canvas
        .get_context("2d")
        .ok()
        .flatten()
        .and_then(|c| c.dyn_into::<web_sys::CanvasRenderingContext2d>().ok())
    else {
        return;
    };
    let _ = ctx.draw_image_with_html_canvas_element(&image, 0.0, 0.0);
    for (x, label) in markers {
        let px = map.x_px(x);
        let (top, bottom) = map.top_bottom();
        let (top, bottom) = (f64::from(top), f64::from(bottom));
        ctx.save();
        ctx.set_stroke_style_str("rgb(90,90,90)");
        ctx.set_line_width(1.0);
        let dash = js_sys::Array::of2(&JsValue::from_f64(4.0), &JsValue::from_f64(3.0));
        let _ = ctx.set_line_dash(&dash);
        ctx.begin_path();
        ctx.move_to(px, top);
        ctx.line_to(px, bottom);
        ctx.stroke();
        ctx.set_fill_style_str("rgb(60,60,60)");
        ctx.set_font("12px sans-serif");
        let right = px > (map.x[0].1 + map.x[1].1) as f64 / 2.0;
        ctx.set_text_align(if right { "right" } else { "left" });
        let _ = ctx.fill_text(
            &label,
            if right { px - 4.0 } else { px + 4.0 },
            bottom - 6.0,
        );
        ctx.restore();
    }
}

fn draw_chart(id: &str, spec: Option<&crate::chart::ChartSpec>) {
    let Some(canvas) = by_id(id).and_then(|c| c.dyn_into::<HtmlCanvasElement>().ok()) else {
        return;
    };
    let figure = by_id(&format!("{id}-figure"));
    let Some(spec) = spec else {
        if let Some(f) = figure {
            let _ = f.set_attribute("hidden", "");
        }
        return;
    };
    if let Some(f) = figure {
        let _ = f.remove_attribute("hidden");
    }
    let Some(mut backend) = Canvas::new(canvas) else {
        return;
    };
    if let Err(e) = crate::chart::draw(&mut backend, spec) {
        web_sys::console::warn_1(&JsValue::from_str(&e));
    }
    let _ = backend.present();
}

/// Redraw the results; with `only_g`, the charts that cannot depend on the soil G stay.
fn render_outputs(app: &App, only_g: bool) {
    let doc = document();
    let mut parts: Vec<(&str, f64)> = Vec::new();
    let mut mark = now_ms();
    let mut lap = |name: &'static str, parts: &mut Vec<(&str, f64)>| {
        let t = now_ms();
        parts.push((name, t - mark));
        mark = t;
    };
    // Charts first: the DOM updates below invalidate style and layout, which the first canvas
    // call after them would otherwise pay for synchronously.
    draw_chart("chart-time", Some(&views::time_chart(app)));
    lap("time", &mut parts);
    draw_sweep(app);
    lap("sweep", &mut parts);
    draw_chart("chart-resonance", Some(&views::resonance_chart(app)));
    lap("resonance", &mut parts);
    // The load and plan charts depend on a few parts of the case only: redraw them when those
    // changed (never on a G edit).
    let load_key = (
        app.doc.get("loads").cloned(),
        app.view.load_index,
        app.stale,
    );
    let plan_key = (
        ["block", "units", "piles"].map(|k| app.doc.get(k).cloned()),
        app.results
            .as_ref()
            .and_then(|r| r.extras.get("mass_properties").cloned()),
    );
    if !only_g && SHOWN_LOADS.with(|k| *k.borrow() != Some(load_key.clone())) {
        draw_chart(
            "chart-load",
            views::load_chart(app, app.view.load_index).as_ref(),
        );
        let n_loads = app
            .doc
            .get("loads")
            .and_then(|l| l.as_array())
            .map_or(0, Vec::len);
        for i in 0..n_loads {
            draw_chart(
                &format!("load-preview-{i}"),
                views::load_chart(app, i).as_ref(),
            );
        }
        SHOWN_LOADS.with(|k| *k.borrow_mut() = Some(load_key));
    }
    if !only_g && SHOWN_PLAN.with(|k| *k.borrow() != Some(plan_key.clone())) {
        draw_chart("chart-plan", views::plan_chart(app).as_ref());
        SHOWN_PLAN.with(|k| *k.borrow_mut() = Some(plan_key));
    }
    lap("loads+plan", &mut parts);
    if let Some(tables) = by_id("tables") {
        let mut all = Vec::new();
        all.extend(views::cross_check_table(app));
        all.extend(views::amplitude_table(app));
        all.extend(views::modes_table(app));
        all.extend(views::extra_tables(app));
        all.extend(views::matrix_tables(app));
        render_tables(&doc, &tables, &all);
    }
    lap("tables", &mut parts);
    render_messages(&doc, app);
    render_view_controls(&doc, app);
    lap("controls", &mut parts);
    if let Some(status) = by_id("status") {
        let text: Vec<String> = parts.iter().map(|(n, ms)| format!("{n}:{ms:.1}")).collect();
        let _ = status.set_attribute("data-draw-parts", &text.join(" "));
    }
}

type LoadKey = (Option<serde_json::Value>, usize, bool);
type PlanKey = ([Option<serde_json::Value>; 3], Option<serde_json::Value>);

type SweepKey = (Option<state::Sweep>, crate::chart::ChartSpec);

type TableShape = Vec<(String, Vec<String>, Vec<usize>)>;

thread_local! {
    static SHOWN_TABLES: RefCell<Option<(TableShape, Vec<String>)>> = const { RefCell::new(None) };
    static SWEEP_CACHE: RefCell<Option<(SweepKey, HtmlCanvasElement, crate::chart::PixelMap)>> = const { RefCell::new(None) };
    static SHOWN_LOADS: RefCell<Option<LoadKey>> = const { RefCell::new(None) };
    static SHOWN_PLAN: RefCell<Option<PlanKey>> = const { RefCell::new(None) };
    static SHOWN_MESSAGES: RefCell<Vec<(bool, String)>> = const { RefCell::new(Vec::new()) };
    static SHOWN_CONTROLS: RefCell<String> = const { RefCell::new(String::new()) };
}

/// Stability, warnings and problems; the list is rebuilt only when its text changed.
fn render_messages(doc: &Document, app: &App) {
    let messages = views::messages(app);
    if SHOWN_MESSAGES.with(|m| *m.borrow() == messages) {
        return;
    }
    if let Some(list) = by_id("messages") {
        list.set_text_content(None);
        for (warn, message) in &messages {
            let _ = list.append_child(&text(doc, "li", if *warn { "warn" } else { "ok" }, message));
        }
    }
    SHOWN_MESSAGES.with(|m| *m.borrow_mut() = messages);
}

/// The view controls, rebuilt only when their options or state changed.
fn render_view_controls(doc: &Document, app: &App) {
    let signature = format!(
        "{}|{:?}|{:?}|{:?}|{}|{:?}|{:?}",
        app.view.overlay_integration,
        app.view.measure,
        app.view.point,
        app.view.hidden,
        app.view.load_index,
        app.results.as_ref().map(|r| (
            r.points.iter().map(|p| p.name.clone()).collect::<Vec<_>>(),
            r.analysis.steady_state.dof_names.clone()
        )),
        app.doc
            .get("loads")
            .and_then(|l| l.as_array())
            .map(|l| l.iter().map(|x| x.get("name").cloned()).collect::<Vec<_>>()),
    );
    if SHOWN_CONTROLS.with(|c| *c.borrow() == signature) {
        return;
    }
    SHOWN_CONTROLS.with(|c| *c.borrow_mut() = signature);
    if let Some(o) = by_id("overlay").and_then(|o| o.dyn_into::<HtmlInputElement>().ok()) {
        o.set_checked(app.view.overlay_integration);
    }
    if let Some(s) = by_id("measure").and_then(|s| s.dyn_into::<HtmlSelectElement>().ok()) {
        s.set_value(if app.view.measure == Measure::MaxAbs {
            "max"
        } else {
            "hpp"
        });
    }
    if let Some(s) = by_id("point").and_then(|s| s.dyn_into::<HtmlSelectElement>().ok()) {
        s.set_text_content(None);
        let centre = if app
            .results
            .as_ref()
            .is_some_and(|r| r.analysis.system.n_dof() == 6)
        {
            "combined C.G. (DOFs)"
        } else {
            "DOFs"
        };
        add_option(doc, &s, "", centre);
        if let Some(r) = &app.results {
            for p in &r.points {
                add_option(doc, &s, &p.name, &p.name);
            }
        }
        s.set_value(app.view.point.as_deref().unwrap_or(""));
    }
    if let Some(s) = by_id("load").and_then(|s| s.dyn_into::<HtmlSelectElement>().ok()) {
        s.set_text_content(None);
        if let Some(loads) = app.doc.get("loads").and_then(|l| l.as_array()) {
            for (i, l) in loads.iter().enumerate() {
                let name = l
                    .get("name")
                    .and_then(|n| n.as_str())
                    .map(str::to_string)
                    .unwrap_or(format!("load {}", i + 1));
                add_option(doc, &s, &i.to_string(), &name);
            }
        }
        s.set_value(&app.view.load_index.to_string());
    }
    if let Some(series) = by_id("series") {
        series.set_text_content(None);
        let names: Vec<String> = app
            .results
            .as_ref()
            .map(|r| match &app.view.point {
                Some(p) => r
                    .analysis
                    .points
                    .iter()
                    .find(|x| &x.name == p)
                    .map(|x| x.steady_state.dof_names.clone())
                    .unwrap_or_default(),
                None => r.analysis.steady_state.dof_names.clone(),
            })
            .unwrap_or_default();
        for name in names {
            let label = el(doc, "label", "inline");
            let cb: HtmlInputElement = el(doc, "input", "").dyn_into().expect("input");
            cb.set_type("checkbox");
            cb.set_checked(!app.view.hidden.contains(&name));
            let _ = cb.set_attribute("data-series", &name);
            let _ = label.append_child(&cb);
            let _ = label.append_child(&text(doc, "span", "", &name));
            let _ = series.append_child(&label);
        }
    }
}

/// Rebuild the tables when their titles or shapes changed; otherwise only change the text of the
/// cells whose value changed (far less DOM work on every edit).
fn render_tables(doc: &Document, container: &Element, tables: &[Table]) {
    let shape: Vec<(String, Vec<String>, Vec<usize>)> = tables
        .iter()
        .map(|t| {
            (
                t.title.clone(),
                t.header.clone(),
                t.rows.iter().map(Vec::len).collect(),
            )
        })
        .collect();
    let same_shape =
        SHOWN_TABLES.with(|s| s.borrow().as_ref().map(|(shape0, _)| shape0) == Some(&shape));
    if !same_shape {
        container.set_text_content(None);
        for t in tables {
            let _ = container.append_child(&render_table(doc, t));
        }
        let cells = tables
            .iter()
            .flat_map(|t| t.rows.iter().flatten().cloned())
            .collect();
        SHOWN_TABLES.with(|s| *s.borrow_mut() = Some((shape, cells)));
        return;
    }
    let Ok(tds) = container.query_selector_all("td") else {
        return;
    };
    SHOWN_TABLES.with(|s| {
        let mut s = s.borrow_mut();
        let Some((_, shown)) = s.as_mut() else { return };
        for (i, cell) in tables
            .iter()
            .flat_map(|t| t.rows.iter().flatten())
            .enumerate()
        {
            if shown.get(i) != Some(cell) {
                if let Some(td) = tds.item(i as u32) {
                    td.set_text_content(Some(cell));
                }
                if let Some(slot) = shown.get_mut(i) {
                    slot.clone_from(cell);
                }
            }
        }
    });
}

fn render_table(doc: &Document, t: &Table) -> Element {
    let wrap = el(doc, "div", "table-wrap");
    let table = el(doc, "table", "out");
    let _ = table.append_child(&text(doc, "caption", "", &t.title));
    let head = el(doc, "tr", "");
    for h in &t.header {
        let _ = head.append_child(&text(doc, "th", "", h));
    }
    let _ = table.append_child(&head);
    for row in &t.rows {
        let tr = el(doc, "tr", "");
        for c in row {
            let _ = tr.append_child(&text(doc, "td", "", c));
        }
        let _ = table.append_child(&tr);
    }
    let _ = wrap.append_child(&table);
    wrap
}

fn share_link() {
    with_app(|app| {
        let compact = app.doc.to_string();
        let encoded: String = js_sys::encode_uri_component(&compact).into();
        if let Some(w) = web_sys::window() {
            let _ = w.location().set_hash(&format!("case={encoded}"));
        }
        if let Some(status) = by_id("status") {
            status.set_text_content(Some(
                "Share link: the address bar now holds the whole case; copy it.",
            ));
        }
    });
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

fn export_png(id: &str) {
    if let Some(canvas) = by_id(id).and_then(|c| c.dyn_into::<HtmlCanvasElement>().ok()) {
        if let Ok(url) = canvas.to_data_url() {
            click_link(&url, &format!("plinth-{id}.png"));
        }
    }
}

fn import_file(target: &Element) {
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
            dispatch(Msg::Import(text));
        }
    });
    reader.set_onload(Some(onload.unchecked_ref()));
    let _ = reader.read_as_text(&file);
}
