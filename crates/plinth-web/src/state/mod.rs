//! The page's state and its one `update` function: messages in, new state out (pure, no web-sys).
//!
//! The case being edited is kept as its JSON document (always SI, the same format as the CLI's
//! case files); each field is a dotted path into it. An edit keeps the text as typed, parses it in
//! the chosen units, writes the SI value into the document, and re-solves. Invalid text or an
//! invalid case leaves the last valid results on screen, marked stale, with the problem next to
//! its field.

use crate::form::{self, FieldKind};
use crate::json_path;
use crate::units::UnitSystem;
use edits::{checked_import, clear_under, pile_grid};
pub use msg::{BlockInput, Msg};
use plinth_solver::analysis::Analysis;
use plinth_solver::case::entries::added_entry;
use plinth_solver::integrate::Verification;
use plinth_solver::report::Sections;
use plinth_solver::signal::AmplitudeStats;
use plinth_solver::system::ResponsePoint;
use serde_json::Value;
use std::rc::Rc;
pub use text_map::{TextMap, TextSet};

mod edits;
mod history;
pub mod motion;
mod msg;
mod solve;
mod sweep;
#[cfg(test)]
mod tests;
mod text_map;

pub use crate::sweep_job::{PerSweep, SweepKey};
pub use edits::{resize_general, MAX_GENERAL_DOFS};
pub use history::{edits_label, CaseState, History, EDITS_CHOICE, HISTORY_STEPS};
pub use solve::{complete_head_forces, cross_check, page_options, solve};
pub use sweep::{complete_sweep, sweep_orders, SweepJob};

/// Which amplitude the charts and tables show (always labelled).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Measure {
    /// `max |x|` over the period: includes the static offset from mean loads.
    MaxAbs,
    /// `(max − min)/2`: the vibration about the mean, without the static offset.
    HalfPeakToPeak,
}

impl Measure {
    /// Label used on axes and table headers.
    pub fn label(self) -> &'static str {
        match self {
            Measure::MaxAbs => "max |x| (includes static offset)",
            Measure::HalfPeakToPeak => "half peak-to-peak (about the mean)",
        }
    }

    /// The measure's value in a row of amplitude statistics.
    pub fn of(self, stats: &AmplitudeStats) -> f64 {
        match self {
            Measure::MaxAbs => stats.max_abs,
            Measure::HalfPeakToPeak => stats.half_peak_to_peak,
        }
    }
}

/// View choices that do not change the model.
#[derive(Clone, Debug, PartialEq)]
pub struct View {
    /// Amplitude measure of the sweep chart and the amplitude table.
    pub measure: Measure,
    /// DOF (or point row) names hidden from the time-history chart.
    pub hidden: TextSet,
    /// Show the response at this named point instead of the DOFs at the C.G.
    pub point: Option<String>,
    /// Which load component's preview chart is shown.
    pub load_index: usize,
    /// Overlay the built-in time integration on the time history.
    pub overlay_integration: bool,
    /// Soil G range of the sweep chart (Pa).
    pub sweep_range_pa: (f64, f64),
    /// The value a slider drag started from (its field's path, the value in SI): a machine
    /// speed's slider keeps its range laid around it while the drag moves the speed
    /// (`views::slider::scale`). Cleared by a typed edit and when the form is rebuilt.
    pub slider_from: Option<(String, f64)>,
    /// The studies opened (computed on the worker for every revision of the case).
    pub studies: Vec<crate::study::StudyKey>,
    /// The seed's figure that the Paper view shows.
    pub paper_figure: plinth_solver::seed_figures::Figure,
    /// The DOF of the soil-model comparison's chart (`None`: the translation that moves most).
    pub compare_dof: Option<String>,
    /// The 3-D view: its time (the time chart's cursor), animation, camera.
    pub motion: motion::MotionView,
}

/// The last valid results.
#[derive(Clone, Debug)]
pub struct Results {
    /// Everything the solver computed for the current case.
    pub analysis: Analysis,
    /// Kind-specific report sections (mass properties, soil or pile constants, head forces).
    pub sections: Sections,
    /// The case's named output points (their response is mapped from the DOFs when shown).
    pub points: Vec<ResponsePoint>,
    /// The design checks of the current point.
    pub checks: Option<plinth_solver::checks::Checks>,
    /// The pile group's efficiency against frequency (Hz), with interaction on (else empty).
    pub efficiency: Vec<(f64, plinth_solver::interaction::Efficiency)>,
    /// The pile group whose head forces (`sections.pile_head_forces`) are still to compute: a
    /// slider's move leaves them, most of a pile case's sections, for after the charts
    /// ([`complete_head_forces`]); `None` once computed, and for a block.
    pub head_forces_of: Option<Box<plinth_solver::piles::PileGroup>>,
}

/// The built-in time integration run against the Fourier result (the seed's comparison).
#[derive(Clone, Debug, PartialEq)]
pub struct CrossCheck {
    /// The comparison, or why it could not be made.
    pub result: Result<Verification, String>,
    /// Time of the Fourier solve of the same case (ms), measured by the page.
    pub fourier_ms: f64,
    /// Time of the integration (ms), measured by the page.
    pub integration_ms: f64,
}

/// Amplitudes against a swept field: the soil's G (seed Figs. 4 and 6), or any other sweep the
/// page shows ([`SweepKey`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    /// The swept field's value at each point (SI: Pa for G).
    pub values: Vec<f64>,
    /// `stats[i]` are the DOF amplitudes at `values[i]`.
    pub stats: Vec<Vec<AmplitudeStats>>,
    /// `places[i]`: the amplitudes and velocity at the C.G., then at every output point, at
    /// `values[i]` (the speed sweep's; empty for the others).
    pub places: Vec<Vec<plinth_solver::progressive::PlaceAmplitudes>>,
}

/// Time spent by the last update (ms), shown in the status line and read by benchmarks.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Timings {
    /// Solving (analysis and sweep).
    pub solve_ms: f64,
    /// Drawing charts and tables.
    pub draw_ms: f64,
}

/// The whole page state.
#[derive(Clone, Debug)]
pub struct App {
    /// Name of the preset the case came from (or `imported`).
    pub preset: String,
    /// The case JSON being edited (SI).
    pub doc: Value,
    /// Units the fields are shown in.
    pub units: UnitSystem,
    /// Text as typed for fields whose text is not (yet) a valid value, by path.
    pub drafts: TextMap,
    /// Problems shown next to fields, by path.
    pub field_problems: TextMap,
    /// Problems with no field on the page, and solve errors.
    pub case_problems: Vec<String>,
    /// View choices.
    pub view: View,
    /// Last valid results.
    pub results: Option<Results>,
    /// The results are not those of the current input.
    pub stale: bool,
    /// The last valid sweeps, each as far as it is computed (the G sweep: block and pile cases).
    pub sweeps: PerSweep<Sweep>,
    /// Where the sweep of the current case is (computed off the edits: a worker thread).
    pub sweep_job: SweepJob,
    /// Timings of the last update.
    pub timings: Timings,
    /// What is wrong with the grid generator's inputs, if anything.
    pub grid_problem: Option<String>,
    /// Why the last DOF-count change of a general system was refused.
    pub dof_problem: Option<String>,
    /// The time-integration cross-check, when asked for (cleared by any edit of the model).
    pub cross_check: Option<CrossCheck>,
    /// The last answer of each study opened ([`Msg::CompareSoilModels`],
    /// [`Msg::ExploreAssumptions`]): of the case as it is once `sweep_job.studied` says so, else
    /// of an earlier revision, shown as updating.
    pub studies: Vec<crate::study::Study>,
    /// The sweeps and studies are computed on the main thread in idle time, in slices of a few
    /// milliseconds (no worker thread could be started): the seed's figures, whose steps take
    /// longer, are then not computed.
    pub sweeps_on_main_thread: bool,
    /// The case as it was loaded: the built-in case named `preset`, else the file or saved case
    /// as it came in. The case is *modified* while `doc` differs from it ([`App::modified`]).
    pub base: Rc<Value>,
    /// An edited case that choosing another case replaced, offered back in the case picker as
    /// "Your edits" ([`EDITS_CHOICE`], [`Msg::RecallEdits`]) and kept across reloads.
    pub kept: Option<Rc<CaseState>>,
    /// The undo and redo steps of the case.
    pub history: History,
}

/// What the view must redraw after an update.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Redraw {
    /// The form's structure changed (rows, case kind, units): rebuild it.
    pub form: bool,
    /// Results, problems or view changed: redraw outputs.
    pub outputs: bool,
    /// Only the soil G changed: charts that do not depend on it (loads, plan) stay as drawn.
    pub only_g: bool,
    /// Without `outputs`: only the G sweep's chart and status changed (a reply of the worker).
    pub sweep: bool,
    /// Load tables shown two ways (grid and pasteable text) whose other view must follow an edit.
    pub refresh_tables: Vec<String>,
    /// Fields whose value an edit of another field changed (a load naming a renamed unit).
    pub refresh_fields: Vec<String>,
    /// The 3-D view and the time chart's cursor.
    pub motion: bool,
    /// A slider's move: the result tables are drawn in the idle time after its charts, and on
    /// a pile case the head forces they show are computed then ([`complete_head_forces`]).
    pub tables_later: bool,
}

impl Redraw {
    /// Only the sweep's chart and status.
    pub fn sweep_only() -> Self {
        Redraw {
            sweep: true,
            ..Redraw::default()
        }
    }
}

/// Blank cases of each kind, starting points for a new machine (`crates/plinth-web/cases/`):
/// name, title (from its description), JSON.
const BLANK_CASES: &[(&str, &str, &str)] = &[
    (
        "blank-block",
        "Blank: a machine on a block on soil",
        include_str!("../../cases/blank-block.json"),
    ),
    (
        "blank-piles",
        "Blank: a machine on a block on four piles",
        include_str!("../../cases/blank-piles.json"),
    ),
    (
        "blank-general",
        "Blank: any linear system M x'' + C x' + K x = F(t)",
        include_str!("../../cases/blank-general.json"),
    ),
];

/// Every case the picker offers: the seed's presets, then a blank case of each kind.
pub fn case_names() -> Vec<&'static str> {
    let mut names = plinth_solver::presets::names();
    names.extend(BLANK_CASES.iter().map(|(n, _, _)| *n));
    names
}

fn blank(name: &str) -> Option<&'static (&'static str, &'static str, &'static str)> {
    BLANK_CASES.iter().find(|(n, _, _)| *n == name)
}

/// The JSON of a built-in case or blank case.
pub fn case_json(name: &str) -> Option<&'static str> {
    plinth_solver::presets::get(name).or_else(|| blank(name).map(|(_, _, j)| *j))
}

/// The title people read for a case name: a built-in case's title, else the name itself (an
/// imported case's own `name`). Files and links keep the name.
pub fn case_title(name: &str) -> &str {
    plinth_solver::presets::title(name)
        .or_else(|| blank(name).map(|(_, t, _)| *t))
        .unwrap_or(name)
}

impl App {
    /// The page as it opens: a preset (the seed's engine case by default), solved.
    pub fn new(preset: &str) -> App {
        let mut app = App {
            preset: String::new(),
            doc: Value::Null,
            units: UnitSystem::Si,
            drafts: TextMap::new(),
            field_problems: TextMap::new(),
            case_problems: Vec::new(),
            view: View {
                measure: Measure::HalfPeakToPeak,
                hidden: TextSet::new(),
                point: None,
                load_index: 0,
                overlay_integration: false,
                sweep_range_pa: default_sweep_range(preset),
                slider_from: None,
                studies: Vec::new(),
                paper_figure: plinth_solver::seed_figures::Figure::Fig3,
                compare_dof: None,
                motion: motion::MotionView::default(),
            },
            results: None,
            stale: false,
            sweeps: PerSweep::default(),
            sweep_job: SweepJob::default(),
            timings: Timings::default(),
            grid_problem: None,
            dof_problem: None,
            cross_check: None,
            studies: Vec::new(),
            sweeps_on_main_thread: false,
            base: Rc::new(Value::Null),
            kept: None,
            history: History::default(),
        };
        update(&mut app, Msg::LoadPreset(preset.to_string()));
        app.history = History::default();
        app
    }

    /// The case differs from the one that was loaded (marked "modified" in the picker and the
    /// page title).
    pub fn modified(&self) -> bool {
        *self.base != self.doc
    }

    /// The case JSON as it is now (pretty), for export, autosave and share links.
    pub fn case_json(&self) -> String {
        edits::pretty(&crate::json_text::compact(&self.doc))
    }

    /// The text a field shows: as typed when there is a draft, else its value formatted.
    pub fn field_text(&self, path: &str, kind: FieldKind) -> String {
        if let Some(text) = self.drafts.get(path) {
            return text.clone();
        }
        let value = json_path::get(&self.doc, path);
        form::format_value(value, kind, self.units)
    }

    /// The drawn G sweep, if any.
    pub fn sweep(&self) -> Option<&Sweep> {
        self.sweeps.get(SweepKey::ShearModulus)
    }

    /// The current soil shear modulus (Pa), when the case has soil.
    pub fn shear_modulus_pa(&self) -> Option<f64> {
        json_path::get(&self.doc, form::SHEAR_MODULUS_PATH).and_then(Value::as_f64)
    }

    /// Replace the case; its base is the built-in case of that name, else the case as given.
    fn set_doc(&mut self, doc: Value, preset: &str) {
        self.base = base_of(&doc, preset);
        self.doc = doc;
        self.preset = preset.to_string();
        self.drafts.clear();
        self.field_problems.clear();
        self.view.hidden.clear();
        self.view.point = None;
        self.view.load_index = 0;
        self.view.sweep_range_pa = default_sweep_range(preset);
        self.view.slider_from = None;
        self.view.motion.mode = None;
        self.view.motion.trace = None;
        self.results = None;
        self.sweeps = PerSweep::default();
    }
}

/// What a case named `preset` is compared with to say it is modified: the built-in case of that
/// name, else the case itself as it came in.
pub(super) fn base_of(doc: &Value, preset: &str) -> Rc<Value> {
    Rc::new(
        case_json(preset)
            .and_then(|j| serde_json::from_str(j).ok())
            .unwrap_or_else(|| doc.clone()),
    )
}

/// A case's own `name` (`imported` if it has none).
pub(super) fn name_of(doc: &Value) -> String {
    doc.get("name")
        .and_then(Value::as_str)
        .unwrap_or("imported")
        .to_string()
}

/// Seed Fig. 4 (block): G = 0.1e7…1e7 kgf/m²; Fig. 6 (piles): 0.05e7…2e7 kgf/m² (Pa here).
fn default_sweep_range(preset: &str) -> (f64, f64) {
    const KGF: f64 = plinth_solver::case::law::KGF_N;
    if preset.contains("pile") {
        (0.05e7 * KGF, 2e7 * KGF)
    } else {
        (0.1e7 * KGF, 1e7 * KGF)
    }
}

/// Apply one message; say what to redraw. An edit of the case is recorded for undo.
pub fn update(app: &mut App, msg: Msg) -> Redraw {
    // A slider moves many times a second: its charts first, the head forces after them.
    let slide = matches!(msg, Msg::Slide { .. });
    let mut redraw = match msg {
        Msg::Undo => history::step(app, true),
        Msg::Redo => history::step(app, false),
        msg if msg.edits_case() => history::recorded(app, msg),
        msg => apply(app, msg),
    };
    if redraw.form {
        // A rebuilt form lays each speed slider around the speed as it is.
        app.view.slider_from = None;
    }
    if !slide {
        complete_head_forces(app);
    }
    redraw.tables_later = slide && redraw.outputs;
    redraw
}

impl App {
    /// The last answer of the study `key`, if it is open, and whether it is of the case as it
    /// is (else it is being computed again).
    pub fn study(&self, key: crate::study::StudyKey) -> Option<(&crate::study::Study, bool)> {
        let range = key == crate::study::StudyKey::SoilRange && crate::study::has_range(&self.doc);
        if !self.view.studies.contains(&key) && !range {
            return None;
        }
        let s = self.studies.iter().find(|s| s.key() == key)?;
        // The seed's figures are of the built-in cases: current whatever the case is.
        let of_case = key != crate::study::StudyKey::Paper;
        Some((s, !of_case || (self.sweep_job.studied(key) && !self.stale)))
    }
}

fn apply(app: &mut App, msg: Msg) -> Redraw {
    let mut redraw = Redraw {
        form: false,
        outputs: true,
        only_g: false,
        sweep: false,
        refresh_tables: Vec::new(),
        refresh_fields: Vec::new(),
        motion: false,
        tables_later: false,
    };
    // Does the edit change the sweep curve (everything but the current G does)?
    let mut sweep_changes = true;
    match msg {
        Msg::LoadPreset(name) => match case_json(&name) {
            Some(json) => match serde_json::from_str::<Value>(json) {
                Ok(doc) => {
                    if app.modified() {
                        app.kept = Some(Rc::new(CaseState::of(app, None)));
                    }
                    app.set_doc(doc, &name);
                    redraw.form = true;
                }
                Err(e) => app.case_problems = vec![format!("preset {name}: {e}")],
            },
            None => {
                app.case_problems = vec![format!("there is no built-in case named `{name}`")];
                return redraw;
            }
        },
        Msg::RecallEdits => {
            let Some(kept) = app.kept.take() else {
                return redraw;
            };
            if app.modified() {
                app.kept = Some(Rc::new(CaseState::of(app, None)));
            }
            history::put(app, &kept);
            redraw.form = true;
        }
        Msg::Import(text) => match checked_import(&text) {
            Ok(doc) => {
                let name = name_of(&doc);
                app.set_doc(doc, &name);
                redraw.form = true;
            }
            Err(problem) => {
                app.case_problems = vec![problem];
                return redraw;
            }
        },
        Msg::Restore { case, kept } => {
            match history::loaded(&case) {
                Ok(state) => history::put(app, &state),
                Err(problem) => {
                    app.case_problems = vec![format!(
                        "the saved case could not be read ({problem}); the page opened a built-in case"
                    )];
                    return redraw;
                }
            }
            // Kept only while it is work of its own: modified, and not the case now open.
            app.kept = kept
                .and_then(|k| history::loaded(&k).ok())
                .filter(|k| *k.base != k.doc && k.doc != app.doc)
                .map(Rc::new);
            redraw.form = true;
        }
        Msg::Edit { path, text } if text.trim().is_empty() && edits::optional(&path) => {
            // An optional number cleared: the case without it.
            app.drafts.remove(&path);
            app.field_problems.remove(&path);
            edits::remove_field(&mut app.doc, &path);
            sweep_changes = true;
        }
        Msg::Edit { path, text } => {
            let kind = form::kind_of(&app.doc, &path);
            app.drafts.insert(path.clone(), text.clone());
            match form::parse_value(&text, kind, app.units) {
                Ok(value) => {
                    app.drafts.remove(&path);
                    app.field_problems.remove(&path);
                    app.view.slider_from = None;
                    let old = json_path::get(&app.doc, &path).cloned();
                    json_path::set(&mut app.doc, &path, value);
                    // The loads that named a renamed unit follow, and their fields show it (the
                    // form is not rebuilt: the user may still be typing the name).
                    redraw.refresh_fields = edits::carry_rename(&mut app.doc, &path, old.as_ref());
                    sweep_changes = path != form::SHEAR_MODULUS_PATH;
                    if let Some((table, _)) = form::table_of_cell(&app.doc, &path) {
                        redraw.refresh_tables.push(table);
                    }
                }
                Err(message) => {
                    app.field_problems.insert(path, message);
                    app.stale = true;
                    return redraw;
                }
            }
        }
        Msg::Slide { path, si } => {
            app.drafts.remove(&path);
            app.field_problems.remove(&path);
            if app
                .view
                .slider_from
                .as_ref()
                .is_none_or(|(p, _)| *p != path)
            {
                let from = json_path::get(&app.doc, &path).and_then(Value::as_f64);
                app.view.slider_from = from.map(|v| (path.clone(), v));
            }
            json_path::set(&mut app.doc, &path, Value::from(si));
            sweep_changes = path != form::SHEAR_MODULUS_PATH;
        }
        Msg::SetBool { path, value } => {
            json_path::set(&mut app.doc, &path, Value::Bool(value));
        }
        Msg::SetChoice { path, value } => {
            let v = serde_json::from_str(&value).unwrap_or(Value::String(value));
            edits::set_choice(&mut app.doc, &path, v);
            redraw.form = true;
        }
        Msg::EditTable { path, text } => {
            app.drafts.insert(path.clone(), text.clone());
            match form::parse_table(&text) {
                Ok(values) => {
                    app.drafts.remove(&path);
                    app.field_problems.remove(&path);
                    clear_under(app, &path);
                    json_path::set(&mut app.doc, &path, Value::from(values));
                    redraw.refresh_tables.push(path);
                }
                Err(message) => {
                    app.field_problems.insert(path, message);
                    app.stale = true;
                    return redraw;
                }
            }
        }
        Msg::AddRow { path } => {
            if let Some(Value::Array(rows)) = json_path::get(&app.doc, &path).cloned() {
                let mut rows = rows;
                // A copy of the last row under a fresh name; in an empty list, the new entry.
                let mut row = added_entry(&app.doc, &path).unwrap_or(Value::Null);
                if path == "piles.layout" {
                    let cg = app
                        .results
                        .as_ref()
                        .and_then(|r| r.sections.mass_properties.as_ref().map(|m| m.cg_m));
                    edits::place_new_pile(&app.doc, &mut row, cg);
                }
                rows.push(row);
                json_path::set(&mut app.doc, &path, Value::Array(rows));
                clear_under(app, &path);
                redraw.form = true;
            }
        }
        Msg::RemoveRow { path, index } => {
            if let Some(Value::Array(mut rows)) = json_path::get(&app.doc, &path).cloned() {
                if index < rows.len() {
                    rows.remove(index);
                    json_path::set(&mut app.doc, &path, Value::Array(rows));
                    clear_under(app, &path);
                    redraw.form = true;
                }
            }
        }
        Msg::MoveRow { path, index, up } => {
            if let Some(Value::Array(mut rows)) = json_path::get(&app.doc, &path).cloned() {
                let other = if up {
                    index.checked_sub(1)
                } else {
                    Some(index + 1)
                };
                if let Some(other) = other.filter(|&o| o < rows.len() && index < rows.len()) {
                    rows.swap(index, other);
                    json_path::set(&mut app.doc, &path, Value::Array(rows));
                    clear_under(app, &path);
                    redraw.form = true;
                }
            }
        }
        Msg::SetUnits(units) => {
            app.units = units;
            // Drafts are text in the old units; valid values re-display converted.
            app.drafts
                .retain(|path, _| app.field_problems.contains_key(path));
            redraw.form = true;
            return redraw;
        }
        Msg::SetMeasure(measure) => {
            app.view.measure = measure;
            return redraw;
        }
        Msg::ToggleSeries(name) => {
            if !app.view.hidden.remove(&name) {
                app.view.hidden.insert(name);
            }
            return redraw;
        }
        Msg::SelectPoint(point) => {
            app.view.point = point;
            app.view.hidden.clear();
            return redraw;
        }
        Msg::SelectLoad(index) => {
            app.view.load_index = index;
            return redraw;
        }
        Msg::GeneratePileGrid {
            rows,
            columns,
            spacing_x,
            spacing_y,
        } => match pile_grid(&rows, &columns, &spacing_x, &spacing_y) {
            Ok(layout) => {
                app.grid_problem = None;
                if !json_path::set(&mut app.doc, "piles.layout", layout) {
                    app.grid_problem = Some("this case has no piles".into());
                    return redraw;
                }
                clear_under(app, "piles.layout");
                redraw.form = true;
            }
            Err(message) => {
                app.grid_problem = Some(message);
                return redraw;
            }
        },
        Msg::ToggleInertia { path, index } => {
            let unit_path = format!("{path}[{index}]");
            let Some(Value::Object(mut unit)) = json_path::get(&app.doc, &unit_path).cloned()
            else {
                return redraw;
            };
            if edits::remove_key(&mut unit, "inertia").is_none() {
                unit.insert(
                    "inertia".into(),
                    serde_json::json!([[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]),
                );
            }
            json_path::set(&mut app.doc, &unit_path, Value::Object(unit));
            clear_under(app, &path);
            redraw.form = true;
        }
        Msg::SetDofCount(text) => match resize_general(&app.doc, &text) {
            Ok(doc) => {
                app.dof_problem = None;
                app.doc = doc;
                for key in ["dof_names", "mass", "damping", "stiffness"] {
                    clear_under(app, key);
                }
                redraw.form = true;
            }
            Err(message) => {
                app.dof_problem = Some(message);
                return redraw;
            }
        },
        Msg::SetBlockGiven { what, directly } => {
            match edits::block_given(&app.doc, what, directly) {
                Ok(doc) => {
                    app.doc = doc;
                    app.drafts.retain(|p, _| !edits::in_block(p));
                    redraw.form = true;
                }
                Err(message) => {
                    app.case_problems = vec![message];
                    return redraw;
                }
            }
        }
        Msg::Undo => return history::step(app, true),
        Msg::Redo => return history::step(app, false),
        Msg::SetOverlay(on) => {
            app.view.overlay_integration = on;
            if on {
                solve(app, false);
            } else {
                app.cross_check = None;
            }
            return redraw;
        }
        Msg::Swept(reply) => return sweep::receive(app, reply),
        Msg::CompareSoilModels => {
            sweep::open_study(app, crate::study::StudyKey::SoilModels);
            return redraw;
        }
        Msg::ExploreAssumptions => {
            sweep::open_study(app, crate::study::StudyKey::Assumptions);
            return redraw;
        }
        Msg::ShowSeedFigures => {
            sweep::open_study(app, crate::study::StudyKey::Paper);
            return redraw;
        }
        Msg::ShowFigure(figure) => {
            app.view.paper_figure = figure;
            return redraw;
        }
        Msg::CompareDof(dof) => {
            app.view.compare_dof = dof;
            return redraw;
        }
        Msg::SweepsOnMainThread => {
            app.sweeps_on_main_thread = true;
            return redraw;
        }
        Msg::Motion(m) => return motion::apply(app, m),
        Msg::CrossChecked(check) => {
            if app.view.overlay_integration {
                app.cross_check = Some(check);
            }
            return redraw;
        }
    }
    redraw.only_g = !sweep_changes && !redraw.form;
    // The cross-check belongs to the model it was run on: an edit clears it (ticking the box again
    // re-runs it; integrating on every keystroke would make editing slow).
    if app.view.overlay_integration {
        app.view.overlay_integration = false;
        app.cross_check = None;
    }
    solve(app, sweep_changes);
    redraw
}
