//! The only module that touches the DOM: mounts the page, routes every event to `state::update`
//! and redraws what the update says. No `innerHTML` anywhere: user text only ever reaches the page as
//! text nodes and input values.
//!
//! All the page keeps between events lives in one `Page` behind one `Rc<RefCell<_>>` handle:
//! the `App`, what the outputs show now (so a redraw skips what did not change), and the
//! coalescing of costly typing. The event listeners, the animation-frame callback and the file
//! reader each hold a clone of the handle; there is no `thread_local`. The submodules draw and
//! read the page; only this one dispatches messages:
//!
//! - `skeleton`: the page's fixed frame (header controls, status line, figures);
//! - `form`: the inputs derived from the case, and the problems next to them;
//! - `outputs`: charts, tables, messages, view controls and the status line;
//! - `storage`: autosave, share link, the first case, import, export and downloads;
//! - `sweeper`: the G sweep off the edits (a Web Worker, or idle time where none starts);
//! - `scene3d`: the animated 3-D view and its frame loop;
//! - `focus`: the arrow keys inside a grid, the focus kept across a redraw.

mod focus;
mod form;
mod outputs;
mod readout;
mod scene3d;
mod skeleton;
mod storage;
mod sweeper;

use crate::json_path::dom_id;
use crate::state::{self, App, BlockInput, CrossCheck, Measure, Msg};
use crate::units::{DisplayUnits as _, Quantity, UnitSystem};
use crate::views::slider::slider_quantity;
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::{JsCast, JsValue};
use web_sys::{Document, Element, HtmlInputElement, HtmlSelectElement};

/// The preset the page opens with: the seed's Kirloskar engine case on the 1.5 m block.
pub const DEFAULT_PRESET: &str = "paper-block-1.5m";

/// An edit longer than this (ms, one frame at 60 Hz) makes the next slider moves coalesce.
const FRAME_MS: f64 = 16.0;

/// Text typed into a field is solved when the typing pauses this long (ms), or when the field is
/// committed (Enter, or leaving it), never at every keystroke: typing "1500" into a speed would
/// otherwise solve 1 rpm on the way, thousands of harmonics (issue 18, point 9). 300 ms is
/// about the pause between bursts of typing; the slider stays live.
const TYPING_PAUSE_MS: i32 = 300;

/// A slider's moves are autosaved once it rests this long (ms), and at once when the page is
/// left or hidden: writing the case to local storage at every move cost 0.8 ms of each (a CPU
/// profile in Chromium: `setItem` and the case's JSON text), a fifth of the slider's budget.
const SLIDE_SAVE_PAUSE_MS: i32 = 250;

/// Everything the page keeps between events.
struct Page {
    /// The state: the case, its results and the view choices.
    app: App,
    /// What the outputs show now.
    shown: outputs::Shown,
    /// Cost (solve + draw, ms) of the last dispatched message.
    last_cost_ms: f64,
    /// The latest slider message waiting for the next animation frame.
    pending: Option<Msg>,
    /// Text typed into a field, waiting for the typing to pause, and the timer that applies it.
    typed: Option<(Msg, i32)>,
    /// Messages applied so far.
    updates: u64,
    /// Where the sweeps are computed, and the request under way.
    sweeper: sweeper::Sweeper,
    /// The timer of an autosave put off while a slider moves ([`SLIDE_SAVE_PAUSE_MS`]).
    save_timer: Option<i32>,
    /// The 3-D view's frame loop.
    anim: scene3d::Anim,
    /// The result tables a slider's move left are to be drawn in the next idle time.
    tables_queued: bool,
}

/// The one handle to the page, cloned into every callback that needs it.
#[derive(Clone)]
struct Handle(Rc<RefCell<Page>>);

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

/// A box that scrolls its content (a wide or long table): a named region in the tab order, so
/// that a keyboard can scroll it too (axe-core's `scrollable-region-focusable`).
fn scroll_box(doc: &Document, class: &str, label: &str) -> Element {
    let e = el(doc, "div", class);
    let _ = e.set_attribute("tabindex", "0");
    let _ = e.set_attribute("role", "region");
    let _ = e.set_attribute("aria-label", label);
    e
}

/// Set an attribute only when it changes: a write, even of the same value, invalidates the
/// style or layout of the page, which the next chart then pays for in a forced layout of the
/// whole form (several hundred inputs).
fn set_attr(e: &Element, key: &str, value: &str) {
    if e.get_attribute(key).as_deref() != Some(value) {
        let _ = e.set_attribute(key, value);
    }
}

/// Set an element's text only when it changes (see [`set_attr`]).
fn set_text(e: &Element, text: Option<&str>) {
    if e.text_content().as_deref().unwrap_or("") != text.unwrap_or("") {
        e.set_text_content(text);
    }
}

fn by_id(id: &str) -> Option<Element> {
    document().get_element_by_id(id)
}

/// The value typed into the text input `id` (empty if there is none).
fn input_value(id: &str) -> String {
    by_id(id)
        .and_then(|e| e.dyn_into::<HtmlInputElement>().ok())
        .map(|i| i.value())
        .unwrap_or_default()
}

fn add_option(doc: &Document, s: &HtmlSelectElement, value: &str, label: &str) {
    let o = text(doc, "option", "", label);
    let _ = o.set_attribute("value", value);
    let _ = s.append_child(&o);
}

/// Call `f` in the main thread's next idle time (`requestIdleCallback`), or, in a browser
/// without it, from a timer.
fn when_idle(f: &JsValue) {
    let Some(window) = web_sys::window() else {
        return;
    };
    let asked = js_sys::Reflect::has(&window, &"requestIdleCallback".into()).unwrap_or(false)
        && window.request_idle_callback(f.unchecked_ref()).is_ok();
    if !asked {
        let _ = window.set_timeout_with_callback(f.unchecked_ref());
    }
}

fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map(|p| p.now())
        .unwrap_or(0.0)
}

/// Mount the page, unless this is the sweep's worker thread (no window): there the worker's
/// script drives `crate::worker::SweepWorker` alone.
pub fn start() {
    if web_sys::window().is_some() {
        mount();
    }
}

/// Build the page, restore or load the case, solve and draw.
fn mount() {
    // performance.now() counts from navigation start: when the wasm starts (its download,
    // compilation and instantiation done), then the first solve and the first draw.
    let started = now_ms();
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
    skeleton::build(&body);
    let t_solve = now_ms();
    let app = storage::initial_app();
    let solved = now_ms();
    let page = Handle(Rc::new(RefCell::new(Page {
        app,
        shown: outputs::Shown::default(),
        last_cost_ms: 0.0,
        pending: None,
        typed: None,
        updates: 0,
        sweeper: sweeper::Sweeper::default(),
        save_timer: None,
        anim: scene3d::Anim::default(),
        tables_queued: false,
    })));
    page.install_listeners(&doc);
    page.start_sweeper();
    // The response first, then the rest of the results and the form in the next task: the
    // browser shows the time history while the form's several hundred inputs, the tables and the
    // other charts are built (BENCHMARKS.md, "First plot").
    let t0 = now_ms();
    {
        let mut p = page.0.borrow_mut();
        let Page { app, shown, .. } = &mut *p;
        skeleton::sync_header(app);
        outputs::render_first_plot(app, shown);
    }
    let plotted = now_ms();
    page.send_pending_sweep();
    let rest = page.clone();
    let build_form = Closure::once_into_js(move || {
        let t1 = now_ms();
        let mut p = rest.0.borrow_mut();
        let Page { app, shown, .. } = &mut *p;
        shown.form_rebuilt();
        form::render(app, &mut shown.problems);
        // Every chart and table (the load previews live in the form, drawn now that it is there).
        outputs::render(app, shown, false, false);
        let end = now_ms();
        outputs::set_status(app, 0.0, (plotted - t0) + (end - t1));
        // The time to the first plot and its parts (BENCHMARKS.md, "First plot").
        if let Some(status) = by_id("status") {
            for (key, ms) in [
                ("data-first-plot-ms", plotted),
                ("data-wasm-start-ms", started),
                ("data-first-solve-ms", solved - t_solve),
                ("data-first-draw-ms", plotted - t0),
                ("data-form-ready-ms", end),
            ] {
                let _ = status.set_attribute(key, &format!("{ms:.1}"));
            }
        }
    });
    if let Some(w) = web_sys::window() {
        let _ = w.set_timeout_with_callback(build_form.unchecked_ref());
    }
}

impl Handle {
    /// Apply a message, after any typed text still waiting for its pause (so that nothing typed
    /// is dropped or applied out of order), and redraw what it needs; timings go to the status
    /// line. Returns the time `update` took (ms).
    fn dispatch(&self, msg: Msg) -> f64 {
        self.flush_typed();
        self.dispatch_now(msg)
    }

    /// Apply typed text waiting for its pause now (the field was committed, or something else
    /// happens).
    fn flush_typed(&self) {
        // Removing a focused field while the form is rebuilt fires its `change` inside a
        // dispatch, which has applied any typed text already: nothing to do then.
        let Ok(mut page) = self.0.try_borrow_mut() else {
            return;
        };
        let typed = page.typed.take();
        drop(page);
        if let Some((msg, timer)) = typed {
            if let Some(w) = web_sys::window() {
                w.clear_timeout_with_handle(timer);
            }
            self.dispatch_now(msg);
            set_pending_flag(self.0.borrow().pending.is_some());
        }
    }

    /// Keep typed text until the typing pauses ([`TYPING_PAUSE_MS`]); text typed into another
    /// field first applies the earlier field's.
    fn submit_typed(&self, msg: Msg) {
        let earlier = {
            let mut page = self.0.borrow_mut();
            let other = page
                .typed
                .as_ref()
                .is_some_and(|(old, _)| msg_path(old) != msg_path(&msg));
            if other {
                page.typed.take()
            } else {
                if let (Some((_, timer)), Some(w)) = (page.typed.take(), web_sys::window()) {
                    w.clear_timeout_with_handle(timer);
                }
                None
            }
        };
        if let Some((old, timer)) = earlier {
            if let Some(w) = web_sys::window() {
                w.clear_timeout_with_handle(timer);
            }
            self.dispatch_now(old);
        }
        let page = self.clone();
        let cb = Closure::once_into_js(move || {
            let typed = page.0.borrow_mut().typed.take();
            if let Some((msg, _)) = typed {
                page.dispatch_now(msg);
            }
            set_pending_flag(page.0.borrow().pending.is_some());
        });
        let timer = web_sys::window().and_then(|w| {
            w.set_timeout_with_callback_and_timeout_and_arguments_0(
                cb.unchecked_ref(),
                TYPING_PAUSE_MS,
            )
            .ok()
        });
        match timer {
            Some(timer) => {
                self.0.borrow_mut().typed = Some((msg, timer));
                set_pending_flag(true);
            }
            None => {
                self.dispatch_now(msg);
            }
        }
    }

    /// [`Handle::dispatch`] without applying waiting typed text first.
    fn dispatch_now(&self, msg: Msg) -> f64 {
        let mut page = self.0.borrow_mut();
        let Page {
            app,
            shown,
            last_cost_ms,
            updates,
            ..
        } = &mut *page;
        let t0 = now_ms();
        let focused = focus::focus_selectors();
        let edits_case = msg.edits_case();
        let slide = matches!(msg, Msg::Slide { .. });
        let redraw = state::update(app, msg);
        if edits_case {
            storage::drop_link();
        }
        let t1 = now_ms();
        if redraw.form {
            shown.form_rebuilt();
            form::render(app, &mut shown.problems);
        } else {
            for table in &redraw.refresh_tables {
                form::refresh_table(app, table);
            }
            for path in &redraw.refresh_fields {
                let field =
                    by_id(&dom_id(path)).and_then(|f| f.dyn_into::<HtmlInputElement>().ok());
                if let Some(field) = field {
                    let kind = crate::form::kind_of(&app.doc, path);
                    field.set_value(&app.field_text(path, kind));
                }
            }
        }
        form::render_problems(app, &mut shown.problems);
        skeleton::sync_header(app);
        let t_form = now_ms();
        if redraw.outputs {
            outputs::render(app, shown, redraw.only_g, redraw.tables_later);
        } else if redraw.motion {
            scene3d::draw(app, shown);
        }
        let t_outputs = now_ms();
        focus::restore_focus(&focused);
        let t2 = now_ms();
        // Where the draw time goes beyond the outputs' own parts (`data-draw-parts`).
        if let Some(status) = by_id("status") {
            let _ = status.set_attribute(
                "data-frame-parts",
                &format!(
                    "form:{:.1} outputs:{:.1} focus:{:.1}",
                    t_form - t1,
                    t_outputs - t_form,
                    t2 - t_outputs
                ),
            );
        }
        *last_cost_ms = t2 - t0;
        outputs::set_status(app, t1 - t0, t2 - t1);
        // How many messages the page has applied: the end-to-end tests count the solves that
        // typing causes by it.
        *updates += 1;
        if let Some(status) = by_id("status") {
            let _ = status.set_attribute("data-updates", &updates.to_string());
        }
        let timer = page.save_timer.take();
        if let (Some(timer), Some(w)) = (timer, web_sys::window()) {
            w.clear_timeout_with_handle(timer);
        }
        if slide {
            page.save_timer = self.save_later();
        } else {
            storage::autosave(&page.app);
        }
        drop(page);
        if redraw.tables_later {
            self.tables_when_idle();
        }
        self.send_pending_sweep();
        t1 - t0
    }

    /// The head forces and the result tables a slider's move left for after its charts, in the
    /// next idle time; how long they took goes to the status line's `data-tables-ms`.
    fn tables_when_idle(&self) {
        if std::mem::replace(&mut self.0.borrow_mut().tables_queued, true) {
            return;
        }
        // Until then the tables hold the last values drawn: say they are being updated.
        let tables = by_id("tables");
        if let Some(t) = &tables {
            set_attr(t, "aria-busy", "true");
        }
        let page = self.clone();
        when_idle(&Closure::once_into_js(move || {
            let mut p = page.0.borrow_mut();
            let Page {
                app,
                shown,
                tables_queued,
                ..
            } = &mut *p;
            *tables_queued = false;
            let t0 = now_ms();
            state::complete_head_forces(app);
            outputs::render_tables_later(app, shown);
            if let Some(t) = &tables {
                set_attr(t, "aria-busy", "false");
            }
            if let Some(status) = by_id("status") {
                let ms = format!("{:.1}", now_ms() - t0);
                let _ = status.set_attribute("data-tables-ms", &ms);
            }
        }));
    }

    /// Autosave after [`SLIDE_SAVE_PAUSE_MS`]; the timer, or `None` (then saved at once).
    fn save_later(&self) -> Option<i32> {
        let page = self.clone();
        let cb = Closure::once_into_js(move || page.save_now());
        let timer = web_sys::window().and_then(|w| {
            w.set_timeout_with_callback_and_timeout_and_arguments_0(
                cb.unchecked_ref(),
                SLIDE_SAVE_PAUSE_MS,
            )
            .ok()
        });
        if timer.is_none() {
            storage::autosave(&self.0.borrow().app);
        }
        timer
    }

    /// An autosave put off is done now.
    fn save_now(&self) {
        if let Ok(mut page) = self.0.try_borrow_mut() {
            if let Some(timer) = page.save_timer.take() {
                if let Some(w) = web_sys::window() {
                    w.clear_timeout_with_handle(timer);
                }
                storage::autosave(&page.app);
            }
        }
    }

    fn with_app(&self, f: impl FnOnce(&App)) {
        f(&self.0.borrow().app);
    }

    fn install_listeners(&self, doc: &Document) {
        let on = |target: &Element, event: &str, f: Box<dyn FnMut(web_sys::Event)>| {
            let cb = Closure::wrap(f);
            let _ = target.add_event_listener_with_callback(event, cb.as_ref().unchecked_ref());
            cb.forget();
        };
        // Leaving the page (a reload, a closed tab) applies and autosaves text still waiting for
        // its typing pause: nothing typed is lost.
        if let Some(w) = web_sys::window() {
            let page = self.clone();
            let cb = Closure::wrap(Box::new(move |_: web_sys::Event| {
                page.flush_typed();
                page.save_now();
            }) as Box<dyn FnMut(_)>);
            let _ = w.add_event_listener_with_callback("pagehide", cb.as_ref().unchecked_ref());
            cb.forget();
            // A phone may end a hidden page without a `pagehide`: hiding it saves too.
            let page = self.clone();
            let cb = Closure::wrap(Box::new(move |_: web_sys::Event| {
                if document().hidden() {
                    page.flush_typed();
                    page.save_now();
                }
            }) as Box<dyn FnMut(_)>);
            let _ = doc
                .add_event_listener_with_callback("visibilitychange", cb.as_ref().unchecked_ref());
            cb.forget();
        }
        // A window resized (a phone turned): the charts are drawn again at their new width, once
        // per animation frame however many resize events come.
        if let Some(w) = web_sys::window() {
            let page = self.clone();
            let queued = Rc::new(std::cell::Cell::new(false));
            let cb = Closure::wrap(Box::new(move |_: web_sys::Event| {
                if queued.replace(true) {
                    return;
                }
                let (page, queued) = (page.clone(), queued.clone());
                let frame = Closure::once_into_js(move || {
                    queued.set(false);
                    if let Ok(mut p) = page.0.try_borrow_mut() {
                        let Page { app, shown, .. } = &mut *p;
                        shown.resized();
                        outputs::render(app, shown, false, false);
                    }
                });
                if let Some(w) = web_sys::window() {
                    let _ = w.request_animation_frame(frame.unchecked_ref());
                }
            }) as Box<dyn FnMut(web_sys::Event)>);
            let _ = w.add_event_listener_with_callback("resize", cb.as_ref().unchecked_ref());
            cb.forget();
        }
        let form_box = by_id("form").expect("form");
        let page = self.clone();
        on(
            &form_box,
            "input",
            Box::new(move |e| page.form_event(&e, false)),
        );
        let page = self.clone();
        on(
            &form_box,
            "change",
            Box::new(move |e| page.form_event(&e, true)),
        );
        let page = self.clone();
        on(&form_box, "click", Box::new(move |e| page.form_click(&e)));
        let body: Element = doc.body().expect("body").into();
        let page = self.clone();
        on(&body, "click", Box::new(move |e| page.body_click(&e)));
        let page = self.clone();
        on(&body, "change", Box::new(move |e| page.body_change(&e)));
        let page = self.clone();
        on(&body, "keydown", Box::new(move |e| page.undo_key(&e)));
        let page = self.clone();
        on(&body, "keydown", Box::new(move |e| readout::key(&page, &e)));
        let page = self.clone();
        on(
            &body,
            "pointermove",
            Box::new(move |e| readout::pointer(&page, &e)),
        );
        on(&form_box, "keydown", Box::new(focus::grid_key));
        scene3d::install(self);
    }

    /// Ctrl+Z (⌘Z) undoes an edit of the case, Ctrl+Shift+Z and Ctrl+Y redo it, wherever the
    /// focus is: in a text field too, instead of the browser's own undo of that field's text
    /// (the field is drawn again with the restored value, and keeps the focus).
    fn undo_key(&self, e: &web_sys::Event) {
        // Only `keydown` events come here.
        let k = e.unchecked_ref::<web_sys::KeyboardEvent>();
        if !(k.ctrl_key() || k.meta_key()) {
            return;
        }
        let msg = match k.key().as_str() {
            "z" | "Z" if k.shift_key() => Msg::Redo,
            "z" | "Z" => Msg::Undo,
            "y" | "Y" => Msg::Redo,
            _ => return,
        };
        e.prevent_default();
        let focused = document().active_element().map(|a| a.id());
        self.undo_or_redo(msg);
        if let Some(field) = focused.and_then(|id| by_id(&id)) {
            let _ = field.unchecked_ref::<web_sys::HtmlElement>().focus();
        }
    }

    /// Undo or redo, after the typing still waiting for its animation frame (itself a step).
    fn undo_or_redo(&self, msg: Msg) {
        let pending = self.0.borrow_mut().pending.take();
        if let Some(typed) = pending {
            self.dispatch(typed);
        }
        self.dispatch(msg);
    }

    /// Buttons outside the form: PNG export, share link, the grid generator, the DOF resizer,
    /// the exports.
    fn body_click(&self, e: &web_sys::Event) {
        let Some(target) = e.target().and_then(|t| t.dyn_into::<Element>().ok()) else {
            return;
        };
        if let Some(id) = target.get_attribute("data-png") {
            storage::export_png(&id);
            return;
        }
        match target.id().as_str() {
            "share" => self.with_app(storage::share_link),
            "undo" => self.undo_or_redo(Msg::Undo),
            "redo" => self.undo_or_redo(Msg::Redo),
            "grid-generate" => {
                self.dispatch(form::grid_message());
            }
            "dof-resize" => {
                self.dispatch(Msg::SetDofCount(input_value("dof-count")));
            }
            "export-json" => self.with_app(storage::export_case),
            "export-csv" => self.with_app(storage::export_results),
            "compare-soil" => {
                self.dispatch(Msg::CompareSoilModels);
            }
            "explore-assumptions" => {
                self.dispatch(Msg::ExploreAssumptions);
            }
            "show-seed-figures" => {
                self.dispatch(Msg::ShowSeedFigures);
            }
            _ => {
                if let Some(model) = target.get_attribute("data-soil-model") {
                    self.dispatch(Msg::SetChoice {
                        path: "soil.model".into(),
                        value: model,
                    });
                }
            }
        }
    }

    /// The case and unit pickers, the view controls, import.
    fn body_change(&self, e: &web_sys::Event) {
        let Some(target) = e.target().and_then(|t| t.dyn_into::<Element>().ok()) else {
            return;
        };
        let value = target.dyn_ref::<HtmlSelectElement>().map(|s| s.value());
        let msg = match (target.id().as_str(), value) {
            ("preset", Some(v)) if v == state::EDITS_CHOICE => Msg::RecallEdits,
            ("preset", Some(v)) => Msg::LoadPreset(v),
            ("units", Some(v)) => Msg::SetUnits(if v == "kgf" {
                UnitSystem::Kgf
            } else {
                UnitSystem::Si
            }),
            ("measure", Some(v)) => Msg::SetMeasure(if v == "max" {
                Measure::MaxAbs
            } else {
                Measure::HalfPeakToPeak
            }),
            ("point", Some(v)) => Msg::SelectPoint((!v.is_empty()).then_some(v)),
            ("compare-dof", Some(v)) => Msg::CompareDof((!v.is_empty()).then_some(v)),
            ("block-mass-given", Some(v)) => Msg::SetBlockGiven {
                what: BlockInput::Mass,
                directly: v == "given",
            },
            ("block-centre-given", Some(v)) => Msg::SetBlockGiven {
                what: BlockInput::Centre,
                directly: v == "given",
            },
            ("load", Some(v)) => Msg::SelectLoad(v.parse().unwrap_or(0)),
            ("paper-figure", Some(v)) => {
                let all = plinth_solver::seed_figures::Figure::ALL;
                match all.into_iter().find(|f| f.number() == v) {
                    Some(f) => Msg::ShowFigure(f),
                    None => return,
                }
            }
            ("import", _) => {
                let page = self.clone();
                storage::read_file(&target, move |text| {
                    page.dispatch(Msg::Import(text));
                });
                return;
            }
            ("overlay", _) => {
                let on = target
                    .dyn_ref::<HtmlInputElement>()
                    .is_some_and(|i| i.checked());
                self.run_overlay(on);
                return;
            }
            _ => match target.get_attribute("data-series") {
                Some(name) => Msg::ToggleSeries(name),
                None => return,
            },
        };
        self.dispatch(msg);
    }

    /// Tick: the update solves by Fourier again, then the page integrates in time, both timed,
    /// and hands the comparison to the state, which shows the overlay and the table.
    fn run_overlay(&self, on: bool) {
        let fourier_ms = self.dispatch(Msg::SetOverlay(on));
        if !on {
            return;
        }
        let t0 = now_ms();
        let result = state::cross_check(&self.0.borrow().app);
        let integration_ms = now_ms() - t0;
        self.dispatch(Msg::CrossChecked(CrossCheck {
            result,
            fourier_ms,
            integration_ms,
        }));
    }

    /// Form inputs carry `data-path` and `data-action`; one delegated listener serves them all.
    fn form_event(&self, e: &web_sys::Event, is_change: bool) {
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
        // A paste or a drop is a whole value at once: applied now, not at the typing's pause.
        let pasted = e
            .dyn_ref::<web_sys::InputEvent>()
            .is_some_and(|i| i.input_type().starts_with("insertFrom"));
        let msg = match (action.as_str(), is_change) {
            ("edit", false) if pasted => Msg::Edit { path, text: value },
            ("table", false) if pasted => Msg::EditTable { path, text: value },
            ("edit", false) => {
                self.submit_typed(Msg::Edit { path, text: value });
                return;
            }
            ("table", false) => {
                self.submit_typed(Msg::EditTable { path, text: value });
                return;
            }
            // Enter or leaving the field commits what was typed.
            ("edit" | "table", true) => {
                self.flush_typed();
                return;
            }
            ("slide", false) => match value.parse::<f64>() {
                Ok(si) => {
                    // Keep the number field in step with the slider.
                    self.with_app(|app| {
                        if let Some(field) = by_id(&dom_id(&path))
                            .and_then(|f| f.dyn_into::<HtmlInputElement>().ok())
                        {
                            let quantity = slider_quantity(&path).unwrap_or(Quantity::Modulus);
                            field.set_value(&quantity.format(si, app.units));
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
        self.submit_typing(msg);
    }

    /// Typing and slider moves are solved and drawn synchronously while an edit costs less than a
    /// frame; once one costs more, the following ones coalesce into one `requestAnimationFrame`,
    /// so only the latest state is solved. A pending edit of another field is applied first:
    /// nothing typed is dropped.
    fn submit_typing(&self, msg: Msg) {
        self.flush_typed();
        let mut page = self.0.borrow_mut();
        let was_pending = page.pending.is_some();
        if page.last_cost_ms <= FRAME_MS && !was_pending {
            drop(page);
            self.dispatch(msg);
            return;
        }
        let differs = page
            .pending
            .as_ref()
            .is_some_and(|old| msg_path(old) != msg_path(&msg));
        let previous = if differs { page.pending.take() } else { None };
        page.pending = Some(msg);
        drop(page);
        if let Some(previous) = previous {
            self.dispatch(previous);
        }
        if !was_pending {
            set_pending_flag(true);
            let page = self.clone();
            let cb = Closure::once_into_js(move || {
                let msg = page.0.borrow_mut().pending.take();
                if let Some(msg) = msg {
                    page.dispatch(msg);
                }
                set_pending_flag(false);
            });
            if let Some(w) = web_sys::window() {
                let _ = w.request_animation_frame(cb.unchecked_ref());
            }
        }
    }

    /// The row buttons of the form's lists (add, move, remove, own inertia).
    fn form_click(&self, e: &web_sys::Event) {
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
        self.dispatch(match action.as_str() {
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
}

fn msg_path(msg: &Msg) -> Option<&str> {
    match msg {
        Msg::Edit { path, .. } | Msg::Slide { path, .. } | Msg::EditTable { path, .. } => {
            Some(path)
        }
        _ => None,
    }
}

fn set_pending_flag(on: bool) {
    if let Some(status) = by_id("status") {
        let _ = status.set_attribute("data-pending", if on { "1" } else { "0" });
    }
}
