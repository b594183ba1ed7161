//! The results on the page: the charts (plotters on canvas, the sweep's curves cached off
//! screen), the tables, the messages, the view controls and the status line. Each part remembers
//! what it shows (`Shown`) and redraws only what changed.

use super::{add_option, by_id, document, el, now_ms, set_attr, set_text, text};
use crate::canvas::Canvas;
use crate::chart::{ChartSpec, PixelMap};
use crate::state::{App, Measure};
use crate::views::{self, Table};
use plinth_solver::error::joined;
use plotters_backend::DrawingBackend;
use wasm_bindgen::{JsCast, JsValue};
use web_sys::{Document, Element, HtmlCanvasElement, HtmlInputElement, HtmlSelectElement};

type LoadKey = (
    Option<serde_json::Value>,
    usize,
    bool,
    crate::units::UnitSystem,
);
type PlanKey = (
    [Option<serde_json::Value>; 3],
    Option<plinth_solver::report::MassPropertiesReport>,
);
/// The sweep chart's spec without its markers: its points are the sweep's, so it alone decides the
/// image (the sweep itself is not cloned and compared at every G move).
type SweepKey = ChartSpec;
type TableShape = Vec<(String, Vec<String>, Vec<usize>)>;

/// What the outputs show now, so that a redraw skips what did not change.
#[derive(Default)]
pub(super) struct Shown {
    /// The tables' titles, headers and row lengths, and every cell's text and text node.
    tables: Option<(TableShape, Vec<(String, web_sys::Node)>)>,
    /// The sweep chart without its markers, drawn off screen, and how it maps values to pixels.
    sweep: Option<(SweepKey, HtmlCanvasElement, PixelMap)>,
    /// What the load chart and the load previews were drawn from.
    loads: Option<LoadKey>,
    /// What the plan view was drawn from.
    plan: Option<PlanKey>,
    /// The efficiency chart drawn (`Some(None)`: none to draw).
    efficiency: Option<Option<ChartSpec>>,
    /// How the time chart, drawn without its cursor (which moves every frame), maps values to
    /// pixels.
    pub(super) time: Option<PixelMap>,
    /// The 3-D view's scene and its controls.
    pub(super) scene: super::scene3d::Shown3d,
    /// The message list.
    messages: Vec<(bool, String)>,
    /// The checks' summary.
    checks: Vec<(bool, String)>,
    /// The view controls' options and state.
    controls: String,
    /// Each chart's width (px) from its figure's room, read once: reading the room after any
    /// change of the page forces a layout, which cost 1.8 ms of every G-slider move (a CPU
    /// profile in Chromium). The figures change width only with the window, whose resize
    /// starts anew ([`Shown::resized`]).
    widths: Vec<(String, u32)>,
    /// The field problems the form shows.
    pub(super) problems: super::form::ProblemsShown,
    /// The soil-model comparison shown.
    comparison: Option<views::Comparison>,
    /// The request whose band over the soil G range the time chart and the resonance picture
    /// were last drawn for, and whether they had it.
    band: Option<(u64, bool)>,
    /// The assumption explorer shown.
    explorer: Option<views::Explorer>,
    paper: Option<views::PaperView>,
}

impl Shown {
    /// The window was resized: every chart is drawn again at its figure's new width (the form
    /// and its problems stay as they are, and what is in view).
    pub(super) fn resized(&mut self) {
        let problems = std::mem::take(&mut self.problems);
        let visible = self.scene.visible;
        *self = Shown {
            problems,
            ..Shown::default()
        };
        self.scene.visible = visible;
    }

    /// The form was rebuilt: it holds the load preview canvases, new ones that must be drawn, and
    /// new, empty problem spans.
    pub(super) fn form_rebuilt(&mut self) {
        self.loads = None;
        self.problems = Default::default();
    }
}

/// The sweep curves do not depend on the current G: they are drawn once into an off-screen
/// canvas, and a G change only copies that image and draws the current-G marker on it.
fn draw_sweep(app: &App, shown: &mut Shown) {
    let Some(spec) = views::sweep_chart(app) else {
        draw_chart("chart-sweep", None, &mut shown.widths);
        return;
    };
    draw_layered("chart-sweep", spec, &mut shown.sweep, &mut shown.widths);
}

/// The time chart: its curves drawn (once per result), its cursor (the 3-D view's `t`) on a
/// transparent canvas over them (`chart-time-cursor`), so that a cursor move redraws one line
/// (copying an off-screen image of the curves, as the sweep chart does, made the browser
/// rasterise the fresh curves inside the edit: 4 ms of a G-slider move).
fn draw_time(app: &App, shown: &mut Shown) {
    let mut spec = views::time_chart(app);
    spec.markers.clear();
    shown.time = draw_chart("chart-time", Some(&spec), &mut shown.widths);
    draw_time_cursor(app, shown);
}

/// The time chart's cursor moved (a frame of the 3-D view, the scrubber): drawn alone on its
/// canvas, as wide as the chart's.
pub(super) fn draw_time_cursor(app: &App, shown: &Shown) {
    let (Some(map), Some(chart), Some(c)) = (
        shown.time,
        canvas("chart-time"),
        canvas("chart-time-cursor"),
    ) else {
        return;
    };
    if c.width() != chart.width() {
        c.set_width(chart.width());
    }
    overlay(&c, None, map, vec![views::time_cursor(app)]);
}

/// Where the time chart puts `px` (a pixel column) in time (s), if it is drawn.
pub(super) fn time_at(shown: &Shown, px: f64) -> Option<f64> {
    let [(t0, p0), (t1, p1)] = shown.time?.x;
    Some(t0 + (px - f64::from(p0)) / f64::from(p1 - p0) * (t1 - t0))
}

/// The canvas `id`, if the page has it.
fn canvas(id: &str) -> Option<HtmlCanvasElement> {
    by_id(id).and_then(|c| c.dyn_into().ok())
}

/// A chart whose markers move more often than its curves: the curves drawn into an off-screen
/// canvas kept in `cache` (redrawn when the spec less its markers changes), the markers on top.
fn draw_layered(
    id: &str,
    mut spec: ChartSpec,
    cache: &mut Option<(SweepKey, HtmlCanvasElement, PixelMap)>,
    widths: &mut Vec<(String, u32)>,
) {
    let Some(canvas) = canvas(id) else {
        return;
    };
    let figure = by_id(&format!("{id}-figure"));
    if let Some(f) = &figure {
        fit_to_figure(&canvas, f, id, widths);
    }
    let markers = std::mem::take(&mut spec.markers);
    let key = spec.clone();
    let cached = cache
        .as_ref()
        .filter(|(k, image, _)| *k == key && image.width() == canvas.width())
        .map(|(_, image, map)| (image.clone(), *map));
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
            *cache = Some((key, image.clone(), map));
            (image, map)
        }
    };
    if let Some(f) = figure {
        let _ = f.remove_attribute("hidden");
    }
    super::readout::remember(&canvas, &map);
    overlay(&canvas, Some(&image), map, markers);
}

/// Copy `image` onto `canvas` (without one, clear it) and draw the marker lines on it.
fn overlay(
    canvas: &HtmlCanvasElement,
    image: Option<&HtmlCanvasElement>,
    map: PixelMap,
    markers: Vec<(f64, String)>,
) {
    let Some(ctx) = canvas
        .get_context("2d")
        .ok()
        .flatten()
        .and_then(|c| c.dyn_into::<web_sys::CanvasRenderingContext2d>().ok())
    else {
        return;
    };
    match image {
        Some(image) => {
            let _ = ctx.draw_image_with_html_canvas_element(image, 0.0, 0.0);
        }
        None => ctx.clear_rect(
            0.0,
            0.0,
            f64::from(canvas.width()),
            f64::from(canvas.height()),
        ),
    }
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

/// Draw `spec` on the canvas `id` (without one, hide its figure); how it maps values to pixels.
fn draw_chart(
    id: &str,
    spec: Option<&ChartSpec>,
    widths: &mut Vec<(String, u32)>,
) -> Option<PixelMap> {
    let canvas = canvas(id)?;
    let figure = by_id(&format!("{id}-figure"));
    let Some(spec) = spec else {
        if let Some(f) = figure {
            let _ = f.set_attribute("hidden", "");
        }
        return None;
    };
    if let Some(f) = &figure {
        if f.has_attribute("hidden") {
            let _ = f.remove_attribute("hidden");
        }
        fit_to_figure(&canvas, f, id, widths);
    }
    let mut backend = Canvas::new(canvas.clone())?;
    let map = crate::chart::draw(&mut backend, spec)
        .map_err(|e| web_sys::console::warn_1(&JsValue::from_str(&e)))
        .ok();
    let _ = backend.present();
    if let Some(m) = &map {
        super::readout::remember(&canvas, m);
    }
    map
}

/// Draw a chart at the width its figure shows it, never wider than its own (the skeleton's
/// `data-natural-width`): on a phone a 760 px chart scaled to 370 px had its text at half size
/// (issue 18, point 15). Charts below 240 px keep their own width (scaled down instead). The
/// width is found once per figure (`widths`); a figure with no room yet (hidden, or in a closed
/// section) is measured again at its next draw.
fn fit_to_figure(
    canvas: &HtmlCanvasElement,
    figure: &Element,
    id: &str,
    widths: &mut Vec<(String, u32)>,
) {
    let width = match widths.iter().find(|(k, _)| k == id) {
        Some(&(_, width)) => width,
        None => {
            let Some(natural) = canvas
                .get_attribute("data-natural-width")
                .and_then(|w| w.parse::<u32>().ok())
            else {
                return;
            };
            // The figure's padding (0.3 rem each side) and border.
            let room = u32::try_from(figure.client_width() - 12).unwrap_or(0);
            if room < 240 {
                natural
            } else {
                widths.push((id.to_string(), room.min(natural)));
                room.min(natural)
            }
        }
    };
    if canvas.width() != width {
        canvas.set_width(width);
    }
}

/// The first thing the page draws: the time history of the response (the rest follows in the
/// next task, `render`).
pub(super) fn render_first_plot(app: &App, shown: &mut Shown) {
    draw_time(app, shown);
}

/// Redraw the results; with `only_g`, the charts that cannot depend on the soil G stay; with
/// `tables_later`, the result tables wait for [`render_tables_later`].
pub(super) fn render(app: &App, shown: &mut Shown, only_g: bool, tables_later: bool) {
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
    draw_time(app, shown);
    let (amplitudes, note) = views::amplitude_view(app).unzip();
    if let Some(p) = by_id("chart-time-note") {
        set_text(&p, note.flatten().as_deref());
    }
    lap("time", &mut parts);
    draw_sweep(app, shown);
    // A G move asks for the speed sweep again: its charts are redrawn when it answers.
    if !only_g {
        draw_speed(app, shown);
    }
    lap("sweep", &mut parts);
    draw_frequency_charts(app, shown);
    lap("resonance", &mut parts);
    // The load and plan charts depend on a few parts of the case only: redraw them when those
    // changed (never on a G edit).
    let load_key = (
        app.doc.get("loads").cloned(),
        app.view.load_index,
        app.stale,
        // The load chart is drawn in the chosen units.
        app.units,
    );
    let plan_key = (
        ["block", "units", "piles"].map(|k| app.doc.get(k).cloned()),
        app.results
            .as_ref()
            .and_then(|r| r.sections.mass_properties.clone()),
    );
    if !only_g && shown.loads.as_ref() != Some(&load_key) {
        draw_chart(
            "chart-load",
            views::load_chart(app, app.view.load_index).as_ref(),
            &mut shown.widths,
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
                &mut shown.widths,
            );
        }
        shown.loads = Some(load_key);
    }
    if !only_g && shown.plan.as_ref() != Some(&plan_key) {
        draw_chart(
            "chart-plan",
            views::plan_chart(app).as_ref(),
            &mut shown.widths,
        );
        if let Some(holder) = by_id("plan-table") {
            holder.set_text_content(None);
            if let Some(t) = views::plan_table(app) {
                let _ = holder.append_child(&render_table(&document(), &t));
            }
        }
        shown.plan = Some(plan_key);
    }
    // Redrawn only when it changes: without interaction it is none, and with it a G move
    // changes it (the factors depend on V_s) but most other edits do not.
    let efficiency = views::efficiency_chart(app);
    if shown.efficiency.as_ref() != Some(&efficiency) {
        draw_chart("chart-efficiency", efficiency.as_ref(), &mut shown.widths);
        shown.efficiency = Some(efficiency);
    }
    lap("loads+plan", &mut parts);
    set_sweep_status(app, false);
    if !tables_later {
        render_result_tables(&doc, app, amplitudes, shown);
    }
    lap("tables", &mut parts);
    render_comparison(&doc, app, &mut shown.comparison, &mut shown.widths);
    render_explorer(&doc, app, shown);
    render_paper(app, shown);
    render_list(&doc, "messages", views::messages(app), &mut shown.messages);
    render_list(
        &doc,
        "checks",
        views::checks::summary(app),
        &mut shown.checks,
    );
    render_view_controls(&doc, app, &mut shown.controls);
    lap("controls", &mut parts);
    super::scene3d::render(app, shown);
    lap("3-D", &mut parts);
    if let Some(status) = by_id("status") {
        let text: Vec<String> = parts.iter().map(|(n, ms)| format!("{n}:{ms:.1}")).collect();
        let _ = status.set_attribute("data-draw-parts", &joined(&text, " "));
    }
}

/// The result tables, each cell's text written only where it changed (`render_tables`).
fn render_result_tables(
    doc: &Document,
    app: &App,
    amplitudes: Option<views::Table>,
    shown: &mut Shown,
) {
    // After a slider's move the tables wait for the head forces: drawn with them
    // (`render_tables_later`), not without them in between.
    if app
        .results
        .as_ref()
        .is_some_and(|r| r.head_forces_of.is_some())
    {
        return;
    }
    if let Some(tables) = by_id("tables") {
        let mut all = Vec::new();
        all.extend(views::checks::table(app));
        all.extend(views::cross_check_table(app));
        all.extend(amplitudes);
        all.extend(views::modes_table(app));
        all.extend(views::extra_tables(app));
        all.extend(views::matrix_tables(app));
        render_tables(doc, &tables, &all, &mut shown.tables);
    }
}

/// The result tables a slider's move left for after its charts (with the head forces, once
/// computed).
pub(super) fn render_tables_later(app: &App, shown: &mut Shown) {
    render_result_tables(
        &document(),
        app,
        views::amplitude_view(app).unzip().0,
        shown,
    );
}

/// A list of lines (stability, warnings and problems; the checks' summary), rebuilt only when its
/// text changed.
fn render_list(
    doc: &Document,
    id: &str,
    messages: Vec<(bool, String)>,
    shown: &mut Vec<(bool, String)>,
) {
    if *shown == messages {
        return;
    }
    if let Some(list) = by_id(id) {
        list.set_text_content(None);
        for (warn, message) in &messages {
            let _ = list.append_child(&text(doc, "li", if *warn { "warn" } else { "ok" }, message));
        }
    }
    *shown = messages;
}

/// The view controls, rebuilt only when their options or state changed.
fn render_view_controls(doc: &Document, app: &App, shown: &mut String) {
    // Everything the controls show, each part after a separator no name holds.
    let mut signature = format!(
        "{}\u{1f}{}\u{1f}{}",
        app.view.overlay_integration,
        app.view.measure.label(),
        app.view.load_index
    );
    let mut part = |tag: &str, text: &str| {
        signature.push('\u{1f}');
        signature.push_str(tag);
        signature.push_str(text);
    };
    part("at ", app.view.point.as_deref().unwrap_or(""));
    for h in app.view.hidden.iter() {
        part("hidden ", h);
    }
    if let Some(r) = &app.results {
        for p in &r.points {
            part("point ", &p.name);
        }
        for d in &r.analysis.steady_state.dof_names {
            part("dof ", d);
        }
    }
    let loads = app.doc.get("loads").and_then(|l| l.as_array());
    for l in loads.into_iter().flatten() {
        part(
            "load ",
            &l.get("name")
                .map(crate::json_text::compact)
                .unwrap_or_default(),
        );
    }
    if *shown == signature {
        return;
    }
    *shown = signature;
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
        for name in views::series_names(app) {
            let label = el(doc, "label", "inline");
            let cb: HtmlInputElement = el(doc, "input", "").dyn_into().expect("input");
            cb.set_type("checkbox");
            cb.set_checked(!app.view.hidden.contains(&name));
            let _ = cb.set_attribute("data-series", &name);
            let _ = label.append_child(&cb);
            let _ = label.append_child(&text(doc, "span", "", &views::dof_label(&name)));
            let _ = series.append_child(&label);
        }
    }
}

/// Rebuild the tables when their titles or shapes changed; otherwise only change the text of the
/// cells whose value changed (far less DOM work on every edit): the data of their text nodes, kept
/// from the rebuild (no new node, no query of the cells per edit).
fn render_tables(
    doc: &Document,
    container: &Element,
    tables: &[Table],
    shown: &mut Option<(TableShape, Vec<(String, web_sys::Node)>)>,
) {
    let shape: TableShape = tables
        .iter()
        .map(|t| {
            (
                t.title.clone(),
                t.header.clone(),
                t.rows.iter().map(Vec::len).collect(),
            )
        })
        .collect();
    let rebuilt = shown.as_ref().map(|(shape0, _)| shape0) != Some(&shape);
    let mut tds = None;
    if rebuilt {
        container.set_text_content(None);
        for t in tables {
            let _ = container.append_child(&render_table(doc, t));
        }
        tds = container.query_selector_all("td").ok();
        *shown = Some((shape, Vec::new()));
    }
    let Some((_, shown)) = shown.as_mut() else {
        return;
    };
    for (i, cell) in tables
        .iter()
        .flat_map(|t| t.rows.iter().flatten())
        .enumerate()
    {
        let td = tds.as_ref().and_then(|tds| tds.item(i as u32));
        if let Some(node) = td.and_then(|td| td.first_child()) {
            shown.push((cell.clone(), node));
        } else if let Some((text, node)) = shown.get_mut(i) {
            if text != cell {
                node.set_node_value(Some(cell));
                text.clone_from(cell);
            }
        }
    }
}

fn render_table(doc: &Document, t: &Table) -> Element {
    let wrap = super::scroll_box(doc, "table-wrap", &t.title);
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
            // A text node even when empty: an edit changes its data (`render_tables`).
            let td = el(doc, "td", "");
            let _ = td.append_child(&doc.create_text_node(c));
            let _ = tr.append_child(&td);
        }
        let _ = table.append_child(&tr);
    }
    let _ = wrap.append_child(&table);
    if let Some(about) = views::explain::table(&t.title) {
        super::skeleton::explain(doc, &wrap, about);
    }
    wrap
}

/// The soil-model comparison (block cases only): its tables once computed for this case, and for
/// each model but the case's a button making it the case's model (`data-soil-model`, an
/// undoable edit).
fn render_comparison(
    doc: &Document,
    app: &App,
    shown: &mut Option<views::Comparison>,
    widths: &mut Vec<(String, u32)>,
) {
    if let Some(section) = by_id("soil-comparison") {
        let block = app.doc.get("kind").and_then(|k| k.as_str()) == Some("block");
        let _ = section.toggle_attribute_with_force("hidden", !block);
    }
    let c = views::soil_comparison(app);
    if *shown == c {
        return;
    }
    // Its chart (its select, in the chart's caption, changes only by the user); the tables only
    // when they changed (a G move changes the chart's marker alone).
    let chart = c.as_ref().and_then(|c| c.chart.as_ref());
    draw_chart("chart-compare", chart, widths);
    if same_tables(shown.as_ref(), c.as_ref()) {
        *shown = c;
        return;
    }
    let Some(holder) = by_id("soil-comparison-tables") else {
        return;
    };
    let busy = c.as_ref().is_some_and(|c| c.updating);
    set_attr(&holder, "aria-busy", if busy { "true" } else { "false" });
    holder.set_text_content(None);
    if let Some(c) = &c {
        let _ = holder.append_child(&render_table(doc, &c.table));
        let buttons = el(doc, "p", "");
        for ((key, mine), row) in c.models.iter().zip(&c.table.rows) {
            if !mine {
                let b = text(doc, "button", "small", &format!("Use {}", row[0]));
                let _ = b.set_attribute("type", "button");
                let _ = b.set_attribute("data-soil-model", key);
                let _ = buttons.append_child(&b);
            }
        }
        let _ = holder.append_child(&buttons);
        let _ = holder.append_child(&render_table(doc, &c.points));
    }
    *shown = c;
}

/// The comparisons `a` and `b` have the same tables (and the same updating state).
fn same_tables(a: Option<&views::Comparison>, b: Option<&views::Comparison>) -> bool {
    match (a, b) {
        (Some(a), Some(b)) => {
            (&a.table, &a.models, &a.points, a.updating)
                == (&b.table, &b.models, &b.points, b.updating)
        }
        (a, b) => a.is_none() && b.is_none(),
    }
}

/// The assumption explorer: its note, table and chart once made for this case, nothing (the
/// button alone) otherwise.
fn render_explorer(doc: &Document, app: &App, shown: &mut Shown) {
    let e = views::explorer(app);
    if shown.explorer == e {
        return;
    }
    if let Some(note) = by_id("explore-note") {
        let text = e.as_ref().map(|e| {
            if e.updating {
                "Updating for the case as it is now… ".to_string() + &e.note
            } else {
                e.note.clone()
            }
        });
        set_text(&note, text.as_deref());
    }
    if let Some(holder) = by_id("explore-table") {
        let busy = e.as_ref().is_some_and(|e| e.updating);
        set_attr(&holder, "aria-busy", if busy { "true" } else { "false" });
        holder.set_text_content(None);
        if let Some(table) = e.as_ref().and_then(|e| e.table.as_ref()) {
            let _ = holder.append_child(&render_table(doc, table));
        }
    }
    let chart = e.as_ref().and_then(|e| e.chart.as_ref());
    draw_chart("chart-explore", chart, &mut shown.widths);
    shown.explorer = e;
}

/// The Paper view: once opened, the figure's choice, its note, the progress while the figures
/// are computed, and the figure once its group is.
fn render_paper(app: &App, shown: &mut Shown) {
    let p = views::paper_view(app);
    if shown.paper == p {
        return;
    }
    if let Some(wrap) = by_id("paper-figure-choice") {
        if p.is_some() && wrap.has_attribute("hidden") {
            let _ = wrap.remove_attribute("hidden");
        }
    }
    if let (Some(select), Some(p)) = (by_id("paper-figure"), &p) {
        if let Some(s) = select.dyn_ref::<web_sys::HtmlSelectElement>() {
            if s.value() != p.figure.number() {
                s.set_value(p.figure.number());
            }
        }
    }
    if let Some(note) = by_id("paper-note") {
        set_text(&note, p.as_ref().map(|p| p.note.as_str()));
    }
    if let Some(bar) = by_id("paper-progress") {
        match p.as_ref().and_then(|p| p.progress) {
            Some((done, all)) => {
                set_attr(&bar, "max", &all.to_string());
                set_attr(&bar, "value", &done.to_string());
                if bar.has_attribute("hidden") {
                    let _ = bar.remove_attribute("hidden");
                }
            }
            None => set_attr(&bar, "hidden", ""),
        }
    }
    let chart = p.as_ref().and_then(|p| p.chart.as_ref());
    draw_chart("chart-paper", chart, &mut shown.widths);
    shown.paper = p;
}

/// Redraw the G sweep's chart alone (a reply of the sweep's engine).
pub(super) fn render_sweep(app: &App, shown: &mut Shown) {
    draw_sweep(app, shown);
    draw_speed(app, shown);
    let doc = document();
    // The band over the checks' range comes from the worker: the charts it shades (the speed
    // charts are drawn again above in any case).
    // (Only when a band comes or goes: a reply of a case without one redraws nothing more.)
    let band = Some((app.sweep_job.revision, views::range_envelope(app).is_some()));
    let had = shown.band.is_some_and(|b| b.1);
    if shown.band != band && (had || band.is_some_and(|b| b.1)) {
        shown.band = band;
        draw_time(app, shown);
        draw_frequency_charts(app, shown);
    }
    // The checks across the soil G range come from the worker: their summary and table.
    let summary = views::checks::summary(app);
    if summary != shown.checks {
        render_list(&doc, "checks", summary, &mut shown.checks);
        render_result_tables(&doc, app, views::amplitude_view(app).unzip().0, shown);
    }
    render_comparison(&doc, app, &mut shown.comparison, &mut shown.widths);
    render_explorer(&doc, app, shown);
    render_paper(app, shown);
}

/// The charts against the first machine's speed: amplitude and velocity.
/// The charts against frequency that the natural frequencies (and their spans over a range)
/// mark: the resonance picture and the Campbell diagram.
fn draw_frequency_charts(app: &App, shown: &mut Shown) {
    draw_chart(
        "chart-resonance",
        Some(&views::resonance_chart(app)),
        &mut shown.widths,
    );
    draw_chart(
        "chart-campbell",
        views::campbell_chart(app).as_ref(),
        &mut shown.widths,
    );
}

fn draw_speed(app: &App, shown: &mut Shown) {
    for (id, velocity) in [("chart-speed", false), ("chart-speed-velocity", true)] {
        draw_chart(
            id,
            views::speed_chart(app, velocity).as_ref(),
            &mut shown.widths,
        );
    }
}

/// The sweep's note while it is recomputed ("updating", the stage shown so far), its progress bar
/// when `long` (it has run long enough to show one), and `aria-busy` on its figure.
pub(super) fn set_sweep_status(app: &App, long: bool) {
    let job = &app.sweep_job;
    if let Some(note) = by_id("sweep-note") {
        set_text(&note, views::sweep_note(app).as_deref());
    }
    if let Some(figure) = by_id("chart-sweep-figure") {
        set_attr(
            &figure,
            "aria-busy",
            if job.sweeping() { "true" } else { "false" },
        );
    }
    if let Some(bar) = by_id("sweep-progress") {
        let (solved, planned) = job.progress;
        if job.sweeping() && long && planned > 0 {
            set_attr(&bar, "max", &planned.to_string());
            set_attr(&bar, "value", &solved.to_string());
            if bar.has_attribute("hidden") {
                let _ = bar.remove_attribute("hidden");
            }
        } else {
            set_attr(&bar, "hidden", "");
        }
    }
    if let Some(status) = by_id("status") {
        let stage = job
            .stage(crate::state::SweepKey::ShearModulus)
            .map_or("", |s| s.label());
        for (key, value) in [
            ("data-sweep-revision", job.revision.to_string()),
            ("data-sweep-stage", stage.to_string()),
            ("data-sweep-running", u8::from(job.running).to_string()),
        ] {
            set_attr(&status, key, &value);
        }
    }
}

/// The status line: the case, whether the results are stale, and what the last message cost.
pub(super) fn set_status(app: &App, solve_ms: f64, draw_ms: f64) {
    let Some(status) = by_id("status") else {
        return;
    };
    let state = if app.stale {
        "stale: showing the last valid result"
    } else {
        "up to date"
    };
    let modified = if app.modified() { " (modified)" } else { "" };
    status.set_text_content(Some(&format!(
        "{}{modified} — {state}. Last edit: solve {solve_ms:.1} ms, draw {draw_ms:.1} ms.",
        app.preset
    )));
    let _ = status.set_attribute("data-solve-ms", &format!("{solve_ms:.3}"));
    let _ = status.set_attribute("data-draw-ms", &format!("{draw_ms:.3}"));
    let _ = status.set_attribute("data-stale", if app.stale { "1" } else { "0" });
}
