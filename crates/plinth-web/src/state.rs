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
use plinth_solver::analysis::{analyze_assembled, Analysis, AnalysisOptions};
use plinth_solver::assemble::assemble;
use plinth_solver::case::piles::GridSpec;
use plinth_solver::case::{case_from_value, validate};
use plinth_solver::error::SolveError;
use plinth_solver::integrate::{verify, IntegratorOptions, Verification};
use plinth_solver::report::Sections;
use plinth_solver::signal::AmplitudeStats;
use plinth_solver::sweep::{sweep, SweepOptions};
use plinth_solver::system::ResponsePoint;
use serde_json::Value;
use std::collections::{BTreeMap, BTreeSet};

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
    pub hidden: BTreeSet<String>,
    /// Show the response at this named point instead of the DOFs at the C.G.
    pub point: Option<String>,
    /// Which load component's preview chart is shown.
    pub load_index: usize,
    /// Overlay the built-in time integration on the time history.
    pub overlay_integration: bool,
    /// Soil G range of the sweep chart (Pa).
    pub sweep_range_pa: (f64, f64),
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

/// Amplitudes against soil shear modulus (seed Figs. 4 and 6).
#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    /// Shear modulus of each point (Pa).
    pub g_pa: Vec<f64>,
    /// `stats[i]` are the DOF amplitudes at `g_pa[i]`.
    pub stats: Vec<Vec<AmplitudeStats>>,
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
    pub drafts: BTreeMap<String, String>,
    /// Problems shown next to fields, by path.
    pub field_problems: BTreeMap<String, String>,
    /// Problems with no field on the page, and solve errors.
    pub case_problems: Vec<String>,
    /// View choices.
    pub view: View,
    /// Last valid results.
    pub results: Option<Results>,
    /// The results are not those of the current input.
    pub stale: bool,
    /// Last valid sweep (block and pile cases).
    pub sweep: Option<Sweep>,
    /// Timings of the last update.
    pub timings: Timings,
    /// What is wrong with the grid generator's inputs, if anything.
    pub grid_problem: Option<String>,
    /// Why the last DOF-count change of a general system was refused.
    pub dof_problem: Option<String>,
    /// The time-integration cross-check, when asked for (cleared by any edit of the model).
    pub cross_check: Option<CrossCheck>,
}

/// Every way the page can change.
#[derive(Clone, Debug, PartialEq)]
pub enum Msg {
    /// Replace the case by a built-in one.
    LoadPreset(String),
    /// A number or text field was typed into.
    Edit {
        /// Dotted path of the field.
        path: String,
        /// The text as typed.
        text: String,
    },
    /// A slider moved (value in SI).
    Slide {
        /// Dotted path of the field.
        path: String,
        /// New value (SI).
        si: f64,
    },
    /// A check box changed.
    SetBool {
        /// Dotted path of the field.
        path: String,
        /// New state.
        value: bool,
    },
    /// A choice (select) changed.
    SetChoice {
        /// Dotted path of the field.
        path: String,
        /// The chosen JSON value's text.
        value: String,
    },
    /// A table of numbers was edited or pasted (one value per line, CSV/TSV columns accepted).
    EditTable {
        /// Dotted path of the number list.
        path: String,
        /// The text as typed or pasted.
        text: String,
    },
    /// Append a row to a list (a copy of its last row).
    AddRow {
        /// Dotted path of the list.
        path: String,
    },
    /// Remove row `index` of a list.
    RemoveRow {
        /// Dotted path of the list.
        path: String,
        /// Row index.
        index: usize,
    },
    /// Move row `index` of a list one place up (or down).
    MoveRow {
        /// Dotted path of the list.
        path: String,
        /// Row index.
        index: usize,
        /// Towards the start of the list.
        up: bool,
    },
    /// Switch display units.
    SetUnits(UnitSystem),
    /// Switch the amplitude measure.
    SetMeasure(Measure),
    /// Show or hide a series of the time-history chart.
    ToggleSeries(String),
    /// Show a named point (or the C.G. DOFs with `None`).
    SelectPoint(Option<String>),
    /// Show the preview of load component `index`.
    SelectLoad(usize),
    /// Overlay the built-in time integration. Ticking it solves the case again (the same
    /// result), so that the page can time the Fourier solve beside the integration.
    SetOverlay(bool),
    /// The time-integration cross-check the page ran (`cross_check`) and timed; kept while the
    /// overlay is on.
    CrossChecked(CrossCheck),
    /// Replace the case by imported JSON text.
    Import(String),
    /// Replace the pile layout by a rows × columns grid (texts as typed).
    GeneratePileGrid {
        /// Rows along y.
        rows: String,
        /// Columns along x.
        columns: String,
        /// Spacing along x (m).
        spacing_x: String,
        /// Spacing along y (m).
        spacing_y: String,
    },
    /// Give a machine unit its own inertia tensor (a zero tensor to edit), or remove it (a point
    /// mass again).
    ToggleInertia {
        /// The list (`units`).
        path: String,
        /// The unit's index.
        index: usize,
    },
    /// Resize a general system to this many DOFs (text as typed).
    SetDofCount(String),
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
    /// Load tables shown two ways (grid and pasteable text) whose other view must follow an edit.
    pub refresh_tables: Vec<String>,
}

/// Blank cases of each kind, starting points for a new machine (`crates/plinth-web/cases/`).
const BLANK_CASES: &[(&str, &str)] = &[
    ("blank-block", include_str!("../cases/blank-block.json")),
    ("blank-piles", include_str!("../cases/blank-piles.json")),
    ("blank-general", include_str!("../cases/blank-general.json")),
];

/// Every case the picker offers: the seed's presets, then a blank case of each kind.
pub fn case_names() -> Vec<&'static str> {
    let mut names = plinth_solver::presets::names();
    names.extend(BLANK_CASES.iter().map(|(n, _)| *n));
    names
}

/// The JSON of a built-in case or blank case.
pub fn case_json(name: &str) -> Option<&'static str> {
    plinth_solver::presets::get(name).or_else(|| {
        BLANK_CASES
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, j)| *j)
    })
}

/// Number of G values in the sweep chart.
pub const SWEEP_POINTS: usize = 100;

impl App {
    /// The page as it opens: a preset (the seed's engine case by default), solved.
    pub fn new(preset: &str) -> App {
        let mut app = App {
            preset: String::new(),
            doc: Value::Null,
            units: UnitSystem::Si,
            drafts: BTreeMap::new(),
            field_problems: BTreeMap::new(),
            case_problems: Vec::new(),
            view: View {
                measure: Measure::HalfPeakToPeak,
                hidden: BTreeSet::new(),
                point: None,
                load_index: 0,
                overlay_integration: false,
                sweep_range_pa: default_sweep_range(preset),
            },
            results: None,
            stale: false,
            sweep: None,
            timings: Timings::default(),
            grid_problem: None,
            dof_problem: None,
            cross_check: None,
        };
        update(&mut app, Msg::LoadPreset(preset.to_string()));
        app
    }

    /// The case JSON as it is now (pretty), for export, autosave and share links.
    pub fn case_json(&self) -> String {
        serde_json::to_string_pretty(&self.doc).unwrap_or_default()
    }

    /// The text a field shows: as typed when there is a draft, else its value formatted.
    pub fn field_text(&self, path: &str, kind: FieldKind) -> String {
        if let Some(text) = self.drafts.get(path) {
            return text.clone();
        }
        let value = json_path::get(&self.doc, path);
        form::format_value(value, kind, self.units)
    }

    /// The current soil shear modulus (Pa), when the case has soil.
    pub fn shear_modulus_pa(&self) -> Option<f64> {
        json_path::get(&self.doc, form::SHEAR_MODULUS_PATH).and_then(Value::as_f64)
    }

    fn set_doc(&mut self, doc: Value, preset: &str) {
        self.doc = doc;
        self.preset = preset.to_string();
        self.drafts.clear();
        self.field_problems.clear();
        self.view.hidden.clear();
        self.view.point = None;
        self.view.load_index = 0;
        self.view.sweep_range_pa = default_sweep_range(preset);
        self.results = None;
        self.sweep = None;
    }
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

/// Apply one message; say what to redraw.
pub fn update(app: &mut App, msg: Msg) -> Redraw {
    let mut redraw = Redraw {
        form: false,
        outputs: true,
        only_g: false,
        refresh_tables: Vec::new(),
    };
    // Does the edit change the sweep curve (everything but the current G does)?
    let mut sweep_changes = true;
    match msg {
        Msg::LoadPreset(name) => match case_json(&name) {
            Some(json) => match serde_json::from_str::<Value>(json) {
                Ok(doc) => {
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
        Msg::Import(text) => match serde_json::from_str::<Value>(&text) {
            Ok(doc) => {
                let preset = doc
                    .get("name")
                    .and_then(Value::as_str)
                    .unwrap_or("imported")
                    .to_string();
                app.set_doc(doc, &preset);
                redraw.form = true;
            }
            Err(e) => {
                app.case_problems = vec![format!(
                    "the imported file is not JSON (line {}, column {}): {e}; the current case is kept",
                    e.line(),
                    e.column()
                )];
                return redraw;
            }
        },
        Msg::Edit { path, text } => {
            let kind = form::kind_of(&app.doc, &path);
            app.drafts.insert(path.clone(), text.clone());
            match form::parse_value(&text, kind, app.units) {
                Ok(value) => {
                    app.drafts.remove(&path);
                    app.field_problems.remove(&path);
                    json_path::set(&mut app.doc, &path, value);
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
            json_path::set(&mut app.doc, &path, Value::from(si));
            sweep_changes = path != form::SHEAR_MODULUS_PATH;
        }
        Msg::SetBool { path, value } => {
            json_path::set(&mut app.doc, &path, Value::Bool(value));
        }
        Msg::SetChoice { path, value } => {
            let v = serde_json::from_str(&value).unwrap_or(Value::String(value));
            json_path::set(&mut app.doc, &path, v);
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
                let mut row = rows.last().cloned().unwrap_or(Value::Null);
                if let Some(name) = row.get_mut("name") {
                    *name = Value::String(format!("row {}", rows.len() + 1));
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
            if unit.remove("inertia").is_none() {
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
        Msg::SetOverlay(on) => {
            app.view.overlay_integration = on;
            if on {
                solve(app, false);
            } else {
                app.cross_check = None;
            }
            return redraw;
        }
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
    solve(app, sweep_changes || app.sweep.is_none());
    redraw
}

/// What the page computes for the current case: everything but the output points, whose
/// response is mapped from the DOFs only for the point on show.
fn page_options() -> AnalysisOptions {
    let mut options = AnalysisOptions::full();
    options.points = false;
    options.time_history_points = Some(crate::views::TIME_POINTS);
    options
}

/// Largest DOF count the page's matrix editor offers (3 matrices of n × n fields).
pub const MAX_GENERAL_DOFS: usize = 30;

/// A general system resized to `text` DOFs: M, C and K keep their top-left entries; each new DOF
/// gets the last diagonal entry of each matrix on its diagonal (so a well-posed system stays well
/// posed) and zeros elsewhere, and a name `x{k}`. Loads are kept as they are; one on a removed DOF
/// is then reported by the solver, naming the load.
pub fn resize_general(doc: &Value, text: &str) -> Result<Value, String> {
    let n: usize = text
        .trim()
        .parse()
        .ok()
        .filter(|n| (1..=MAX_GENERAL_DOFS).contains(n))
        .ok_or_else(|| {
            format!(
                "number of DOFs: `{}` is not a whole number from 1 to {MAX_GENERAL_DOFS}",
                text.trim()
            )
        })?;
    if doc.get("kind").and_then(Value::as_str) != Some("general") {
        return Err("only a general system's DOFs can be changed; a block always has six".into());
    }
    let mut doc = doc.clone();
    for key in ["mass", "damping", "stiffness"] {
        let old: Vec<Vec<Value>> = doc
            .get(key)
            .and_then(Value::as_array)
            .map(|rows| {
                rows.iter()
                    .map(|r| r.as_array().cloned().unwrap_or_default())
                    .collect()
            })
            .unwrap_or_default();
        let last_diag = old
            .len()
            .checked_sub(1)
            .and_then(|i| old[i].get(i).cloned())
            .unwrap_or(Value::from(if key == "damping" { 0.0 } else { 1.0 }));
        let resized: Vec<Value> = (0..n)
            .map(|i| {
                Value::Array(
                    (0..n)
                        .map(|j| match old.get(i).and_then(|r| r.get(j)) {
                            Some(v) if i < old.len() && j < old.len() => v.clone(),
                            _ if i == j => last_diag.clone(),
                            _ => Value::from(0.0),
                        })
                        .collect(),
                )
            })
            .collect();
        doc[key] = Value::Array(resized);
    }
    let mut names: Vec<Value> = doc
        .get("dof_names")
        .and_then(Value::as_array)
        .cloned()
        .unwrap_or_default();
    names.truncate(n);
    while names.len() < n {
        let mut k = names.len() + 1;
        while names.iter().any(|v| v.as_str() == Some(&format!("x{k}"))) {
            k += 1;
        }
        names.push(Value::String(format!("x{k}")));
    }
    doc["dof_names"] = Value::Array(names);
    Ok(doc)
}

/// Pile heads of a rows × columns grid centred on the layout origin, row by row (m): the
/// solver's grid ([`GridSpec::positions`], with its limits), written out as a layout.
fn pile_grid(rows: &str, columns: &str, spacing_x: &str, spacing_y: &str) -> Result<Value, String> {
    // Each text read on its own, so that every problem is said at once: a text that is not a
    // number is named here, the solver's rules name the rest.
    let mut problems: Vec<String> = Vec::new();
    let mut count = |text: &str, what: &str| -> u32 {
        match crate::units::parse_number(text) {
            Ok(v) if v >= 0.0 && v.fract() == 0.0 && v <= f64::from(u32::MAX) => v as u32,
            Ok(v) => {
                problems.push(format!("{what} must be a whole number (got {v})"));
                1
            }
            Err(e) => {
                problems.push(format!("{what} {e}"));
                1
            }
        }
    };
    let (rows, columns) = (count(rows, "rows"), count(columns, "columns"));
    let mut spacing = |text: &str, what: &str| -> f64 {
        crate::units::parse_number(text).unwrap_or_else(|e| {
            problems.push(format!("{what} {e}"));
            1.0
        })
    };
    let (spacing_x, spacing_y) = (
        spacing(spacing_x, "spacing along x"),
        spacing(spacing_y, "spacing along y"),
    );
    let grid = GridSpec {
        rows,
        columns,
        spacing_x,
        spacing_y,
        centre: [0.0, 0.0],
    };
    let mut rules = Vec::new();
    let positions = grid.positions(&mut rules);
    let words = |field: &str| match field {
        "piles.grid.rows" => "rows",
        "piles.grid.columns" => "columns",
        "piles.grid.spacing_x" => "spacing along x",
        "piles.grid.spacing_y" => "spacing along y",
        _ => "the grid",
    };
    problems.extend(
        rules
            .iter()
            .map(|p| format!("{}: {}", words(&p.field), p.message)),
    );
    if !problems.is_empty() {
        return Err(problems.join("; "));
    }
    Ok(Value::Array(
        positions
            .into_iter()
            .map(|position| serde_json::json!({ "position": position }))
            .collect(),
    ))
}

/// Drafts and problems under a list whose rows moved no longer belong to their paths.
fn clear_under(app: &mut App, path: &str) {
    let prefix = format!("{path}[");
    app.drafts.retain(|p, _| !p.starts_with(&prefix));
    app.field_problems.retain(|p, _| !p.starts_with(&prefix));
}

/// Re-solve the current document; on failure keep the last results and mark them stale.
pub fn solve(app: &mut App, with_sweep: bool) {
    if !app.drafts.is_empty() {
        // A field still holds invalid text: the document is not what the user sees.
        app.stale = true;
        return;
    }
    app.case_problems.clear();
    app.field_problems.clear();
    let case = match case_from_value(&app.doc) {
        Ok(case) => case,
        Err(problem) => {
            app.case_problems
                .push(format!("the case is not valid: {}", problem.message));
            app.stale = true;
            return;
        }
    };
    // Validated once per edit; the analysis and the sweep start from it.
    let assembled = match validate(&case).and_then(|valid| Ok((assemble(&valid)?, valid))) {
        Ok(a) => a,
        Err(problems) => {
            record_error(app, SolveError::Invalid(problems));
            app.stale = true;
            return;
        }
    };
    let (assembled, valid) = assembled;
    match analyze_assembled(&assembled.assembled, &page_options()) {
        Ok(analysis) => {
            app.results = Some(Results {
                sections: plinth_solver::report::sections(&assembled, &analysis.steady_state),
                analysis,
                points: assembled.assembled.points,
            });
            app.stale = false;
        }
        Err(err) => {
            record_error(app, err);
            app.stale = true;
            return;
        }
    }
    if with_sweep {
        app.sweep = g_sweep(&app.doc, &valid, app.view.sweep_range_pa, true);
    }
}

fn record_error(app: &mut App, err: SolveError) {
    match err {
        SolveError::Invalid(problems) => {
            for p in problems {
                if json_path::get(&app.doc, &p.field).is_some() {
                    app.field_problems.insert(p.field, p.message);
                } else {
                    app.case_problems.push(p.to_string());
                }
            }
        }
        other => app.case_problems.push(other.to_string()),
    }
}

/// Integrator settings of the page: relative tolerance 1e-9 per step (agreement with the
/// Fourier result to about 1e-7 of the amplitude: far below what a chart shows, and 10–100× fewer
/// steps than the CLI's 1e-11), 256 comparison points over the period.
fn page_integrator_options() -> IntegratorOptions {
    let mut options = IntegratorOptions::standard();
    options.rel_tol = 1e-9;
    options.abs_tol_fraction = 1e-10;
    options.compare_points = 256;
    options
}

/// Run the built-in time integration on the current case and compare it with the Fourier
/// result; the caller measures the run times and records all in `Msg::CrossChecked`.
pub fn cross_check(app: &App) -> Result<Verification, String> {
    if app.stale {
        return Err("the input has problems; correct them first".into());
    }
    let case = case_from_value(&app.doc).map_err(|p| p.to_string())?;
    let assembled = case
        .assemble()
        .map_err(|p| SolveError::Invalid(p).to_string())?;
    if assembled.frequency_dependent.is_some() {
        return Err("the supports are frequency dependent (Novak's impedances at every harmonic): a time integrator cannot represent them; switch the pile impedance to constant to compare".into());
    }
    let results = app
        .results
        .as_ref()
        .ok_or("there is no result to compare with")?;
    verify(
        &assembled.system,
        &assembled.loads,
        &results.analysis.steady_state,
        &page_integrator_options(),
    )
    .map_err(|e| e.to_string())
}

/// Amplitudes of the DOFs at `SWEEP_POINTS` values of soil G over `range` (Pa), for cases with
/// soil (the solver's sweep, with its exact shortcuts when `shortcuts`). The curve does not depend
/// on the current G, so the slider never recomputes it. Points that cannot be solved are left out.
fn g_sweep(
    doc: &Value,
    valid: &plinth_solver::case::ValidCase,
    range: (f64, f64),
    shortcuts: bool,
) -> Option<Sweep> {
    let gs: Vec<f64> = (0..SWEEP_POINTS)
        .map(|i| range.0 + (range.1 - range.0) * i as f64 / (SWEEP_POINTS - 1) as f64)
        .collect();
    let options = SweepOptions {
        analysis: AnalysisOptions::sweep_dofs_only(),
        shortcuts,
    };
    let points = sweep(doc, Some(valid), form::SHEAR_MODULUS_PATH, &gs, &options).ok()?;
    let mut g_pa = Vec::with_capacity(points.len());
    let mut stats = Vec::with_capacity(points.len());
    for p in points {
        if let Ok(Some(amplitudes)) = p.outcome.map(|a| a.amplitudes) {
            g_pa.push(p.value);
            stats.push(amplitudes);
        }
    }
    (!g_pa.is_empty()).then_some(Sweep { g_pa, stats })
}

#[cfg(test)]
mod tests {
    use super::*;
    use plinth_solver::tolerance::{assert_close, Tol};

    #[test]
    fn every_case_in_the_picker_solves() {
        for name in case_names() {
            let app = App::new(name);
            assert!(
                app.results.is_some(),
                "{name}: {:?} {:?}",
                app.case_problems,
                app.field_problems
            );
            assert!(!app.stale, "{name}");
            assert_eq!(app.preset, name);
        }
        assert!(case_names().iter().any(|n| n.starts_with("blank-piles")));
    }

    #[test]
    fn a_unit_gets_and_loses_its_own_inertia() {
        let mut app = App::new("paper-block-1.5m");
        let tensor = |app: &App| {
            let sections = &app.results.as_ref().unwrap().sections;
            sections
                .mass_properties
                .as_ref()
                .unwrap()
                .inertia_tensor_kg_m2
        };
        let before = tensor(&app);
        update(
            &mut app,
            Msg::ToggleInertia {
                path: "units".into(),
                index: 0,
            },
        );
        // A zero own tensor is a point mass: nothing changes until it is edited.
        assert_eq!(tensor(&app), before);
        // One diagonal entry alone is not a physical tensor (named, results kept)…
        update(
            &mut app,
            Msg::Edit {
                path: "units[0].inertia[0][0]".into(),
                text: "500".into(),
            },
        );
        assert!(app.stale);
        assert!(
            app.field_problems.contains_key("units[0].inertia"),
            "{:?}",
            app.field_problems
        );
        // …all three (a solid sphere's) are.
        for d in 1..3 {
            update(
                &mut app,
                Msg::Edit {
                    path: format!("units[0].inertia[{d}][{d}]"),
                    text: "500".into(),
                },
            );
        }
        assert!(!app.stale, "{:?}", app.field_problems);
        let after = tensor(&app);
        let ixx = |t: &[[f64; 3]; 3]| t[0][0];
        assert_close(
            "I_xx grows by the unit's own",
            ixx(&after) - ixx(&before),
            500.0,
            Tol::rel(1e-9),
        );
        update(
            &mut app,
            Msg::ToggleInertia {
                path: "units".into(),
                index: 0,
            },
        );
        assert!(app.doc["units"][0].get("inertia").is_none());
        assert_eq!(tensor(&app), before);
    }

    #[test]
    fn general_systems_resize_keeping_entries_and_refuse_bad_counts() {
        let mut app = App::new("paper-3dof");
        let k_before = app.doc["stiffness"].clone();
        update(&mut app, Msg::SetDofCount("5".into()));
        assert_eq!(app.dof_problem, None);
        let k = &app.doc["stiffness"];
        assert_eq!(k.as_array().unwrap().len(), 5);
        for i in 0..3 {
            for j in 0..3 {
                assert_eq!(k[i][j], k_before[i][j], "K[{i}][{j}] kept");
            }
        }
        // New DOFs repeat the last diagonal entry and are uncoupled.
        assert_eq!(k[4][4], k_before[2][2]);
        assert_eq!(k[3][0], 0.0);
        assert_eq!(app.doc["dof_names"].as_array().unwrap().len(), 5);
        assert!(app.results.is_some(), "the resized system solves");
        assert_eq!(app.results.as_ref().unwrap().analysis.system.n_dof(), 5);
        // Back to 3: the seed's system again.
        update(&mut app, Msg::SetDofCount("3".into()));
        assert_eq!(app.doc["stiffness"], k_before);
        for bad in ["0", "31", "two", "-1"] {
            update(&mut app, Msg::SetDofCount(bad.into()));
            let problem = app.dof_problem.clone().unwrap_or_default();
            assert!(problem.contains("number of DOFs"), "{bad}: {problem}");
            assert_eq!(app.doc["stiffness"], k_before, "{bad} leaves the case");
        }
        let mut block = App::new("paper-block-1.5m");
        update(&mut block, Msg::SetDofCount("4".into()));
        assert!(block.dof_problem.as_deref().unwrap().contains("six"));
    }

    #[test]
    fn the_seed_3dof_case_is_said_to_be_unstable_once() {
        let app = App::new("paper-3dof");
        let messages = crate::views::messages(&app);
        let unstable: Vec<_> = messages
            .iter()
            .filter(|(_, m)| m.contains("unstable"))
            .collect();
        assert_eq!(unstable.len(), 1, "{messages:?}");
        assert!(unstable[0].0, "shown as a warning");
        assert!(unstable[0].1.contains("not reached from rest"));
    }

    #[test]
    fn a_load_table_edits_cell_by_cell_or_as_pasted_text() {
        let mut app = App::new("paper-block-1.5m");
        let table = "loads[0].law.table.values";
        let cell = format!("{table}[3]");
        let r = update(
            &mut app,
            Msg::Edit {
                path: cell.clone(),
                text: "-1400".into(),
            },
        );
        assert_eq!(r.refresh_tables, vec![table.to_string()]);
        assert_eq!(json_path::get(&app.doc, &cell), Some(&Value::from(-1400.0)));
        assert!(!app.stale);
        // A bad cell is kept as typed and named; the results go stale.
        update(
            &mut app,
            Msg::Edit {
                path: cell.clone(),
                text: "-14o0".into(),
            },
        );
        assert_eq!(
            app.field_text(&cell, form::kind_of(&app.doc, &cell)),
            "-14o0"
        );
        assert!(app.field_problems.contains_key(&cell));
        assert!(app.stale);
        // Pasting the whole table replaces it and clears the cell's draft.
        // 90° in 5° steps: 18 samples, here with the closing row at 90°, as spreadsheet columns.
        let pasted: String = std::iter::once("angle\tF_ex\n".to_string())
            .chain((0..=18).map(|i| format!("{}\t{}\n", 5 * i, (i % 18) as f64 * 10.0 - 50.0)))
            .collect();
        let r = update(
            &mut app,
            Msg::EditTable {
                path: table.into(),
                text: pasted,
            },
        );
        assert_eq!(r.refresh_tables, vec![table.to_string()]);
        assert!(
            app.field_problems.is_empty() && app.drafts.is_empty(),
            "{:?}",
            app.field_problems
        );
        assert!(!app.stale, "{:?}", app.case_problems);
        // Too few rows for the step: the solver's message is shown at the table.
        update(
            &mut app,
            Msg::EditTable {
                path: table.into(),
                text: "1\n2\n3".into(),
            },
        );
        assert!(
            app.field_problems[table].contains("18 values"),
            "{:?}",
            app.field_problems
        );
    }

    /// The seed's 4-pile layout (±0.65 m, ±2.6425 m about the C.G.) is a 2 × 2 grid at
    /// 1.3 m × 5.285 m: regenerating it must leave the results unchanged (same matrices).
    #[test]
    fn grid_generator_reproduces_the_seed_layout_and_names_bad_input() {
        let mut app = App::new("paper-piles");
        let before = app
            .results
            .as_ref()
            .unwrap()
            .analysis
            .system
            .stiffness
            .clone();
        update(
            &mut app,
            Msg::GeneratePileGrid {
                rows: "2".into(),
                columns: "2".into(),
                spacing_x: "1.3".into(),
                spacing_y: "5.285".into(),
            },
        );
        let after = &app.results.as_ref().unwrap().analysis.system.stiffness;
        for (a, b) in after.iter().zip(before.iter()) {
            assert_close(
                "K entry",
                *a,
                *b,
                Tol {
                    rel: 1e-12,
                    abs: 1e-3,
                },
            );
        }
        update(
            &mut app,
            Msg::GeneratePileGrid {
                rows: "0".into(),
                columns: "2".into(),
                spacing_x: "1".into(),
                spacing_y: "x".into(),
            },
        );
        assert!(app.grid_problem.as_deref().unwrap().contains("rows"));
    }

    /// The page's cross-check on the seed's block case: the integration reaches the Fourier
    /// steady state to 1e-5 of the amplitude (page tolerance 1e-9 per step; the CLI's tighter
    /// settings give ~1e-10, see block_physics), and any edit clears it.
    #[test]
    fn cross_check_agrees_on_the_engine_case_and_an_edit_clears_it() {
        let mut app = App::new("paper-block-0.3m");
        update(&mut app, Msg::SetOverlay(true));
        let v = cross_check(&app).expect("the block case integrates");
        assert!(v.max_rel_difference < 1e-5, "{:.3e}", v.max_rel_difference);
        let check = CrossCheck {
            result: Ok(v),
            fourier_ms: 1.0,
            integration_ms: 2.0,
        };
        update(&mut app, Msg::CrossChecked(check.clone()));
        assert_eq!(app.cross_check.as_ref(), Some(&check));
        update(
            &mut app,
            Msg::Edit {
                path: "soil.poisson_ratio".into(),
                text: "0.31".into(),
            },
        );
        assert!(app.cross_check.is_none() && !app.view.overlay_integration);
    }

    /// The page runs and times the cross-check, then sends it: kept while the overlay is on (a
    /// view change keeps it), dropped when the overlay is off, cleared by unticking or an edit.
    #[test]
    fn a_cross_checked_message_is_kept_with_the_overlay_until_an_edit() {
        let mut app = App::new("paper-block-0.3m");
        let check = CrossCheck {
            result: Err("not run in this test".into()),
            fourier_ms: 1.5,
            integration_ms: 40.0,
        };
        update(&mut app, Msg::CrossChecked(check.clone()));
        assert!(app.cross_check.is_none(), "no overlay, no cross-check");
        update(&mut app, Msg::SetOverlay(true));
        assert!(app.results.is_some() && !app.stale);
        let redraw = update(&mut app, Msg::CrossChecked(check.clone()));
        assert!(redraw.outputs && !redraw.form);
        assert_eq!(app.cross_check.as_ref(), Some(&check));
        update(&mut app, Msg::SetMeasure(Measure::MaxAbs));
        assert_eq!(app.cross_check.as_ref(), Some(&check));
        update(&mut app, Msg::SetOverlay(false));
        assert!(app.cross_check.is_none());
        update(&mut app, Msg::SetOverlay(true));
        update(&mut app, Msg::CrossChecked(check));
        update(
            &mut app,
            Msg::Edit {
                path: "soil.poisson_ratio".into(),
                text: "0.31".into(),
            },
        );
        assert!(app.cross_check.is_none() && !app.view.overlay_integration);
    }

    #[test]
    fn opens_with_the_engine_case_solved_and_a_sweep() {
        let app = App::new("paper-block-1.5m");
        assert!(app.results.is_some() && !app.stale);
        let sweep = app.sweep.as_ref().expect("block cases have a G sweep");
        assert_eq!(sweep.g_pa.len(), SWEEP_POINTS);
    }

    /// The sweep point at the current G equals the full analysis at that G (same solver, two
    /// paths through the state): 1e-9 relative is round-off of the refined extrema.
    #[test]
    fn the_shortcut_sweeps_equal_assembling_at_every_g() {
        // The pile case's shortcut (validated once, pile group and base soil per G) likewise.
        for preset in ["paper-block-1.5m", "paper-block-0.3m", "paper-piles"] {
            let app = App::new(preset);
            let case = case_from_value(&app.doc).unwrap();
            let valid = validate(&case).unwrap();
            let scaled = g_sweep(&app.doc, &valid, app.view.sweep_range_pa, true).unwrap();
            let assembled = g_sweep(&app.doc, &valid, app.view.sweep_range_pa, false).unwrap();
            assert_eq!(scaled.g_pa, assembled.g_pa);
            for (a, b) in scaled
                .stats
                .iter()
                .flatten()
                .zip(assembled.stats.iter().flatten())
            {
                // Round-off only: the scaling is exact algebra on the same matrices.
                let tol = Tol {
                    rel: 1e-10,
                    abs: 1e-14 * b.max_abs.max(1e-12),
                };
                assert_close(
                    &format!("{preset} {} max|x|", b.dof),
                    a.max_abs,
                    b.max_abs,
                    tol,
                );
                assert_close(
                    &format!("{preset} {} half p-p", b.dof),
                    a.half_peak_to_peak,
                    b.half_peak_to_peak,
                    tol,
                );
            }
        }
    }

    #[test]
    fn sweep_agrees_with_the_full_analysis_at_the_same_g() {
        let mut app = App::new("paper-block-1.5m");
        let g = app.sweep.as_ref().unwrap().g_pa[37];
        update(
            &mut app,
            Msg::Slide {
                path: form::SHEAR_MODULUS_PATH.into(),
                si: g,
            },
        );
        let full = app
            .results
            .as_ref()
            .unwrap()
            .analysis
            .amplitudes
            .clone()
            .unwrap();
        let swept = &app.sweep.as_ref().unwrap().stats[37];
        for (a, b) in full.iter().zip(swept) {
            assert_close(
                &format!("{} half p-p", a.dof),
                b.half_peak_to_peak,
                a.half_peak_to_peak,
                Tol {
                    rel: 1e-9,
                    abs: 1e-18,
                },
            );
            assert_close(
                &format!("{} max |x|", a.dof),
                b.max_abs,
                a.max_abs,
                Tol {
                    rel: 1e-9,
                    abs: 1e-18,
                },
            );
        }
    }

    #[test]
    fn bad_text_is_kept_named_and_leaves_stale_results() {
        let mut app = App::new("paper-block-1.5m");
        let before = app.results.as_ref().unwrap().analysis.amplitudes.clone();
        update(
            &mut app,
            Msg::Edit {
                path: form::SHEAR_MODULUS_PATH.into(),
                text: "-3".into(),
            },
        );
        // A negative modulus parses, then the solver names the field.
        assert!(
            app.field_problems.contains_key(form::SHEAR_MODULUS_PATH),
            "{:?}",
            app.field_problems
        );
        assert!(app.stale);
        assert_eq!(
            app.results.as_ref().unwrap().analysis.amplitudes,
            before,
            "last valid results kept"
        );
        update(
            &mut app,
            Msg::Edit {
                path: "units[0].mass".into(),
                text: "12x".into(),
            },
        );
        assert_eq!(
            app.field_text("units[0].mass", form::kind_of(&app.doc, "units[0].mass")),
            "12x"
        );
        assert!(app.field_problems["units[0].mass"].contains("12x"));
    }

    #[test]
    fn unit_switch_converts_values_not_the_model() {
        let mut app = App::new("paper-block-1.5m");
        let doc = app.doc.clone();
        update(&mut app, Msg::SetUnits(UnitSystem::Kgf));
        assert_eq!(app.doc, doc);
        let kind = form::kind_of(&app.doc, form::SHEAR_MODULUS_PATH);
        assert_eq!(
            app.field_text(form::SHEAR_MODULUS_PATH, kind),
            "5000000",
            "seed: G = 0.5e7 kgf/m²"
        );
    }

    #[test]
    fn rows_add_move_remove_and_garbage_import_keeps_the_case() {
        let mut app = App::new("paper-block-1.5m");
        let n = app.doc["units"].as_array().unwrap().len();
        update(
            &mut app,
            Msg::AddRow {
                path: "units".into(),
            },
        );
        assert_eq!(app.doc["units"].as_array().unwrap().len(), n + 1);
        update(
            &mut app,
            Msg::MoveRow {
                path: "units".into(),
                index: n,
                up: true,
            },
        );
        update(
            &mut app,
            Msg::RemoveRow {
                path: "units".into(),
                index: n - 1,
            },
        );
        assert_eq!(app.doc["units"].as_array().unwrap().len(), n);
        let doc = app.doc.clone();
        update(&mut app, Msg::Import("this is not json".into()));
        assert_eq!(app.doc, doc);
        assert!(app.case_problems[0].contains("not JSON"));
    }
}
