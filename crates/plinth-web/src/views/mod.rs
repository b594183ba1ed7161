//! What the page shows, computed from the state: chart specs and tables (pure, no web-sys).

pub mod checks;
mod compare;
pub mod explain;
mod explore;
mod export;
pub mod frame;
mod machines;
mod motion;
mod paper;
pub mod scene;
pub mod sections;
pub mod slider;
mod sweep;
#[cfg(test)]
mod tests;
mod time;

pub use compare::{compared_dof, soil_comparison, Comparison};
pub use explore::{explorer, Explorer};
pub use export::results_csv;
pub use machines::{campbell_chart, speed_chart};
pub use motion::{amplitude_table, amplitude_view, dof_label, dof_symbol, time_note};
pub use paper::{caption as figure_caption, paper_view, PaperView};
use sweep::{band_series, mark_current_g, shown_names, sweep_bands, sweep_curves};
pub use sweep::{sweep_chart, sweep_note};
pub use time::{range_envelope, time_chart, time_cursor};
use time::{shown_history, shown_state};

use crate::chart::{ChartSpec, Series, Style};
use crate::state::App;
use crate::units::{format_number, DisplayUnits as _, Quantity};
use plinth_solver::case::law::LawSpec;
use plinth_solver::fourier::table_spectrum;
use plinth_solver::load::TimeLaw;
use plinth_solver::warning::Warning;
use serde_json::Value;

/// Points of the time-history chart over one period.
pub const TIME_POINTS: usize = 512;

/// A table for the page: title, header, rows of text.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    /// Caption.
    pub title: String,
    /// Column headers.
    pub header: Vec<String>,
    /// Rows of cells.
    pub rows: Vec<Vec<String>>,
}

/// Scale and unit of one response quantity: rigid-body translations in µm, rotations in µrad,
/// general DOFs in the model's own units.
pub fn response_scale(dof: &str) -> (f64, &'static str) {
    match dof {
        "p" | "q" | "r" => (1e6, "µm"),
        d if d.starts_with("theta") => (1e6, "µrad"),
        _ => (1.0, ""),
    }
}

fn axis_label(dofs: &[String]) -> String {
    let has_t = dofs.iter().any(|d| response_scale(d).1 == "µm");
    let has_r = dofs.iter().any(|d| response_scale(d).1 == "µrad");
    match (has_t, has_r) {
        (true, true) => "displacement (µm) / rotation (µrad)".into(),
        (true, false) => "displacement (µm)".into(),
        (false, true) => "rotation (µrad)".into(),
        _ => "response (model units)".into(),
    }
}

/// The rows of the selected point's motion (`p` … `theta_z` for a rigid-body point).
fn point_rows(map_rows: usize) -> Vec<String> {
    plinth_solver::rigid::RIGID_DOF_NAMES
        .iter()
        .take(map_rows)
        .map(|s| s.to_string())
        .collect()
}

/// The names of the series the time chart can show (its check boxes): the C.G. DOFs, or the rows
/// of the selected point's motion.
pub fn series_names(app: &App) -> Vec<String> {
    let Some(results) = &app.results else {
        return Vec::new();
    };
    match &app.view.point {
        Some(name) => results
            .points
            .iter()
            .find(|p| &p.name == name)
            .map(|p| point_rows(p.map.nrows()))
            .unwrap_or_default(),
        None => results.analysis.steady_state.dof_names.clone(),
    }
}

/// The time-integration cross-check: differences and both run times (the seed's comparison).
pub fn cross_check_table(app: &App) -> Option<Table> {
    let check = app.cross_check.as_ref()?;
    let mut rows = Vec::new();
    match &check.result {
        Ok(v) => {
            rows.push(vec![
                "method".into(),
                match v.method {
                    plinth_solver::integrate::VerificationMethod::FromRest => {
                        "from rest, once the transient has decayed"
                    }
                    plinth_solver::integrate::VerificationMethod::Shooting => {
                        "shooting (the periodic initial state)"
                    }
                }
                .to_string()
                    + " (adaptive Dormand–Prince 5(4))",
            ]);
            rows.push(vec![
                "largest difference / amplitude".into(),
                format!("{:.2e}", v.max_rel_difference),
            ]);
            for (d, e) in v
                .integrated
                .dof_names
                .iter()
                .zip(&v.per_dof_max_abs_difference)
            {
                let (scale, unit) = response_scale(d);
                rows.push(vec![
                    format!("largest difference in {}", dof_symbol(d).0),
                    format!("{} {unit}", format_number(e * scale)),
                ]);
            }
            rows.push(vec!["integration steps".into(), v.steps.to_string()]);
            rows.push(vec![
                "simulated time".into(),
                format!("{} s", format_number(v.simulated_s)),
            ]);
        }
        Err(e) => rows.push(vec!["not possible".into(), e.clone()]),
    }
    rows.push(vec![
        "Fourier solve (this page)".into(),
        format!("{:.1} ms", check.fourier_ms),
    ]);
    rows.push(vec![
        "time integration (this page)".into(),
        format!("{:.1} ms", check.integration_ms),
    ]);
    if check.result.is_ok() && check.fourier_ms > 0.0 {
        rows.push(vec![
            "ratio".into(),
            format!("{:.0}×", check.integration_ms / check.fourier_ms),
        ]);
    }
    Some(Table {
        title: "Built-in time integration vs the Fourier steady state".into(),
        header: vec!["".into(), "".into()],
        rows,
    })
}

/// Series that are identically zero (e.g. q, r, θx of a symmetric layout, which carry no load)
/// keep their legend entry, labelled "≡ 0", but are not drawn: a flat line adds nothing and
/// costs drawing time.
fn mark_zero_series(spec: &mut ChartSpec) {
    let peak = spec
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1.abs()))
        .fold(0.0, f64::max);
    for s in &mut spec.series {
        let own = s.points.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
        if !s.points.is_empty() && own <= 1e-9 * peak {
            s.points.clear();
            s.label.push_str(" ≡ 0");
        }
    }
}

/// Natural frequencies against the load harmonics: the resonance picture.
pub fn resonance_chart(app: &App) -> ChartSpec {
    // A general system's DOFs are in its own units: not scaled, and not labelled µm.
    let model_units = app.results.as_ref().is_some_and(|r| {
        r.analysis
            .steady_state
            .dof_names
            .iter()
            .any(|d| response_scale(d).1.is_empty())
    });
    let mut spec = ChartSpec::new(
        "Load harmonics (largest DOF response each causes) and undamped natural frequencies (grey lines)",
        "frequency (Hz)",
        if model_units {
            "|X| of the harmonic (model units)"
        } else {
            "|X| of the harmonic (µm, µrad)"
        },
    );
    let Some(results) = &app.results else {
        return spec;
    };
    let state = &results.analysis.steady_state;
    let points = state
        .harmonics
        .iter()
        .map(|h| {
            let biggest = h
                .response
                .iter()
                .zip(&state.dof_names)
                .map(|(x, d)| x.norm() * response_scale(d).0)
                .fold(0.0, f64::max);
            (h.omega_rad_s / std::f64::consts::TAU, biggest)
        })
        .collect();
    spec.series.push(Series {
        label: "load harmonics".into(),
        points,
        color: 0,
        style: Style::Stems,
    });
    if let Some(modes) = &results.analysis.modes {
        for (i, m) in modes.iter().enumerate() {
            spec.markers.push((
                m.freq_hz,
                format!(
                    "f{} = {} Hz ({})",
                    i + 1,
                    format_number(m.freq_hz),
                    dof_symbol(&m.dominant_dof).0
                ),
            ));
        }
    }
    // Over a range (of G or another input): each natural frequency's span, shaded up to the
    // tallest stem.
    if let Some(e) = range_envelope(app) {
        let top = spec.series[0]
            .points
            .iter()
            .map(|p| p.1)
            .fold(0.0, f64::max);
        let mut spans: Vec<Series> = e
            .frequencies_hz
            .iter()
            .map(|&[a, b]| Series {
                label: String::new(),
                points: vec![(a, 0.0), (b, 0.0), (b, top), (a, top)],
                color: 6,
                style: Style::Band,
            })
            .collect();
        if let (Some(s), Some(range)) = (spans.first_mut(), checks::range_name(app)) {
            s.label = format!("natural frequencies over {range}");
        }
        spec.series.splice(0..0, spans);
    }
    spec.stale = app.stale;
    spec
}

/// The pile group's efficiency against frequency (docs/theory.md §13.4): stiffness (lines) and
/// damping (dashed) of the modes interaction changes, the load harmonics as stems of height 1.
pub fn efficiency_chart(app: &App) -> Option<ChartSpec> {
    let results = app.results.as_ref()?;
    let curve = &results.efficiency;
    if curve.is_empty() {
        return None;
    }
    let mut spec = ChartSpec::new(
        "Pile group efficiency: group ÷ sum of single piles (sliding and torsion stay 1)",
        "frequency (Hz)",
        "efficiency (–)",
    );
    for (color, (mode, pick)) in [
        ("vertical", 2),
        ("rocking about x", 3),
        ("rocking about y", 4),
    ]
    .into_iter()
    .enumerate()
    {
        for (part, style) in [("stiffness", Style::Line), ("damping", Style::Dashed)] {
            let points = curve
                .iter()
                .map(|(f, e)| {
                    let m = e.modes()[pick];
                    (
                        *f,
                        if style == Style::Line {
                            m.stiffness
                        } else {
                            m.damping
                        },
                    )
                })
                .collect();
            spec.series.push(Series {
                label: format!("{mode}, {part}"),
                points,
                color,
                style,
            });
        }
    }
    let f_max = curve.last().map_or(0.0, |p| p.0);
    spec.series.push(Series {
        label: "load harmonics".into(),
        points: results
            .analysis
            .steady_state
            .harmonics
            .iter()
            .map(|h| (h.omega_rad_s / std::f64::consts::TAU, 1.0))
            .filter(|p| p.0 <= f_max)
            .collect(),
        color: 6,
        style: Style::Stems,
    });
    spec.stale = app.stale;
    Some(spec)
}

/// The selected load component: its samples and its Fourier reconstruction.
pub fn load_chart(app: &App, index: usize) -> Option<ChartSpec> {
    let loads = app.doc.get("loads")?.as_array()?;
    let index = index.min(loads.len().checked_sub(1)?);
    let load = &loads[index];
    let law_value = load.get("law")?;
    let name = load
        .get("name")
        .and_then(Value::as_str)
        .map(str::to_string)
        .unwrap_or(format!("load {}", index + 1));
    let spec_law: LawSpec = plinth_solver::case::read::law(law_value, "law").ok()?;
    let law = machines::load_law(&app.doc, load, &spec_law)?;
    // Shown in the chosen set (a force or a moment, from the load's direction); a general
    // system's loads are in the model's own units. A table's own unit is the form's.
    let quantity = match load.get("direction").and_then(Value::as_str) {
        Some(d) if d.starts_with('m') => Quantity::Moment,
        Some(_) => Quantity::Force,
        None => Quantity::Plain,
    };
    let (unit, factor) = quantity.unit(app.units);
    let per = 1.0 / factor;
    let mut spec = ChartSpec::new(
        format!("{name}: samples and Fourier series"),
        "t (s)",
        if unit.is_empty() {
            "load (model units)".to_string()
        } else {
            format!("load ({unit})")
        },
    );
    match &law {
        TimeLaw::Table(table) => {
            let n = table.samples.len();
            let dt = table.period_s / n as f64;
            spec.series.push(Series {
                label: "table".into(),
                points: table
                    .samples
                    .iter()
                    .enumerate()
                    .map(|(j, v)| (j as f64 * dt, v * per))
                    .collect(),
                color: 1,
                style: Style::Dots,
            });
            let s = table_spectrum(table);
            spec.series.push(Series {
                label: format!("Fourier series ({} harmonics)", s.coefficients.len()),
                points: (0..=400)
                    .map(|j| {
                        let t = table.period_s * j as f64 / 400.0;
                        (t, s.value_at(t, None) * per)
                    })
                    .collect(),
                color: 0,
                style: Style::Line,
            });
        }
        TimeLaw::Harmonics(terms) => {
            let w_min = terms
                .iter()
                .map(|t| t.omega_rad_s)
                .fold(f64::INFINITY, f64::min);
            let period = if w_min.is_finite() {
                std::f64::consts::TAU / w_min
            } else {
                1.0
            };
            spec.series.push(Series {
                label: "sum of harmonic terms".into(),
                points: (0..=400)
                    .map(|j| {
                        let t = period * j as f64 / 400.0;
                        (
                            t,
                            terms
                                .iter()
                                .map(|h| {
                                    h.cos * (h.omega_rad_s * t).cos()
                                        + h.sin * (h.omega_rad_s * t).sin()
                                })
                                .sum::<f64>()
                                * per,
                        )
                    })
                    .collect(),
                color: 0,
                style: Style::Line,
            });
        }
        TimeLaw::Constant(v) => spec.series.push(Series {
            label: "constant".into(),
            points: vec![(0.0, v * per), (1.0, v * per)],
            color: 0,
            style: Style::Line,
        }),
    }
    Some(spec)
}

/// What the block's inputs give, in words beside them: its volume and mass (from a density, or
/// given directly and compared with the dimensions), its centre and top face. `None` when the
/// case has no block or its fields do not read as one.
pub fn block_readout(app: &App) -> Option<String> {
    let block = plinth_solver::case::read::block(app.doc.get("block")?, "block").ok()?;
    let d = block.derived();
    let n = |v: f64| format_number(v);
    let (rho_unit, _) = Quantity::Density.unit(app.units);
    let rho = |v: f64| Quantity::Density.format(v, app.units);
    let size = format!(
        "{} × {} × {} m = {} m³",
        n(block.size_x),
        n(block.size_y),
        n(block.depth),
        n(d.volume_m3)
    );
    let mass = if d.mass_given {
        let from_dimensions = d.volume_m3 * plinth_solver::mass::DEFAULT_CONCRETE_DENSITY_KG_M3;
        format!(
            "mass {} kg, given directly (a density of {} {rho_unit}; at {} {rho_unit} these dimensions weigh {} kg)",
            n(d.mass_kg),
            rho(d.density_kg_m3),
            rho(plinth_solver::mass::DEFAULT_CONCRETE_DENSITY_KG_M3),
            n(from_dimensions)
        )
    } else {
        format!(
            "at {} {rho_unit}: mass {} kg",
            rho(d.density_kg_m3),
            n(d.mass_kg)
        )
    };
    let [x, y, z] = d.centre_m;
    let centre = if d.centre_given {
        format!(
            "Centre ({}, {}, {}) m, given directly; top face at z = {} m.",
            n(x),
            n(y),
            n(z),
            n(d.top_centre_m[2])
        )
    } else {
        format!(
            "Centre ({}, {}, {}) m, half the depth below the top face at z = {} m.",
            n(x),
            n(y),
            n(z),
            n(d.top_centre_m[2])
        )
    };
    Some(format!("{size} {mass}. {centre}"))
}

/// What the plan view shows, each with its name and where it is in plan (case coordinates, m):
/// the block's corners, the units' C.G.s, the pile heads where the model puts them (the assembled
/// group's: grid included, positions relative to the C.G. resolved) and the combined C.G. of the
/// mass properties. The chart draws these; the table under it lists them.
fn plan_items(app: &App) -> Option<Vec<(&'static str, String, f64, f64)>> {
    // The block as the solver reads it (its centre given, or half its depth below its top face).
    let block = plinth_solver::case::read::block(app.doc.get("block")?, "block").ok()?;
    let (hx, hy) = (block.size_x / 2.0, block.size_y / 2.0);
    let [cx, cy, _] = block.centre_m();
    let mut items = Vec::new();
    for (sx, sy, corner) in [
        (-1.0, -1.0, "−x, −y"),
        (1.0, -1.0, "+x, −y"),
        (1.0, 1.0, "+x, +y"),
        (-1.0, 1.0, "−x, +y"),
    ] {
        items.push((
            "block",
            format!("block corner ({corner})"),
            cx + sx * hx,
            cy + sy * hy,
        ));
    }
    for u in app
        .doc
        .get("units")
        .and_then(Value::as_array)
        .into_iter()
        .flatten()
    {
        let p = u.get("position").and_then(Value::as_array);
        let xy = p.and_then(|p| Some((p.first()?.as_f64()?, p.get(1)?.as_f64()?)));
        if let Some((x, y)) = xy {
            let name = u.get("name").and_then(Value::as_str).unwrap_or("unit");
            items.push(("machine units", name.to_string(), x, y));
        }
    }
    let sections = app.results.as_ref().map(|r| &r.sections);
    for p in sections
        .and_then(|s| s.pile_constants.as_ref())
        .into_iter()
        .flatten()
    {
        items.push((
            "pile heads",
            format!("{} head", p.name),
            p.head_m[0],
            p.head_m[1],
        ));
    }
    if let Some(mp) = sections.and_then(|s| s.mass_properties.as_ref()) {
        items.push((
            "combined C.G.",
            "combined C.G.".into(),
            mp.cg_m[0],
            mp.cg_m[1],
        ));
    }
    Some(items)
}

/// The highest value of any point of `spec`'s series (0 at least): how tall a band under them is.
pub(crate) fn highest(spec: &ChartSpec) -> f64 {
    spec.series
        .iter()
        .flat_map(|s| &s.points)
        .map(|p| p.1)
        .fold(0.0, f64::max)
}

/// Plan view to scale: block outline, units' C.G.s, piles and the combined C.G.
pub fn plan_chart(app: &App) -> Option<ChartSpec> {
    let items = plan_items(app)?;
    let mut spec = ChartSpec::new("Plan view (to scale)", "x (m)", "y (m)");
    for (kind, color, style) in [
        ("block", 6, Style::Line),
        ("machine units", 1, Style::Dots),
        ("pile heads", 0, Style::Dots),
        ("combined C.G.", 2, Style::Dots),
    ] {
        let mut points: Vec<(f64, f64)> = items
            .iter()
            .filter(|i| i.0 == kind)
            .map(|i| (i.2, i.3))
            .collect();
        if points.is_empty() && kind != "machine units" {
            continue;
        }
        if kind == "block" {
            points.push(points[0]);
        }
        spec.series.push(Series {
            label: kind.into(),
            points,
            color,
            style,
        });
    }
    raked_piles_in_plan(app, &mut spec);
    // Equal scale on both axes, with a margin round the layout; the chart widens the axis
    // with more pixels per metre to the other's scale.
    let ((x0, x1), (y0, y1)) = spec.bounds();
    let margin = 0.04 * (x1 - x0).max(y1 - y0);
    spec.fixed_bounds = Some(((x0 - margin, x1 + margin), (y0 - margin, y1 + margin)));
    spec.equal_scale = true;
    spec.stale = app.stale;
    Some(spec)
}

/// Each raked pile's axis seen from above: a line from its head to its tip's plan position,
/// `L sin β` towards its batter's direction (the solver's axis, docs/theory.md §14); one legend
/// entry for them all.
fn raked_piles_in_plan(app: &App, spec: &mut ChartSpec) {
    let piles = app
        .results
        .as_ref()
        .and_then(|r| r.sections.pile_constants.as_ref());
    for p in piles.into_iter().flatten() {
        let Some([angle, azimuth]) = p.batter_deg.filter(|[angle, _]| *angle > 0.0) else {
            continue;
        };
        let axis = plinth_solver::batter::Batter {
            angle_rad: angle.to_radians(),
            azimuth_rad: azimuth.to_radians(),
        }
        .axis();
        let tip = (
            p.head_m[0] - p.length_m * axis.x,
            p.head_m[1] - p.length_m * axis.y,
        );
        let first = !spec.series.iter().any(|s| s.label == RAKED);
        spec.series.push(Series {
            label: if first { RAKED.into() } else { String::new() },
            points: vec![(p.head_m[0], p.head_m[1]), tip],
            color: 0,
            style: Style::Line,
        });
    }
}

/// The legend of the raked piles' axes in the plan view.
const RAKED: &str = "raked piles: head to tip";

/// The plan view as a table (for reading exact positions, and for screen readers): every item
/// the chart draws, by name, in case coordinates.
pub fn plan_table(app: &App) -> Option<Table> {
    Some(Table {
        title: "Plan view as a table (case coordinates)".into(),
        header: vec!["item".into(), "x (m)".into(), "y (m)".into()],
        rows: plan_items(app)?
            .into_iter()
            .map(|(_, name, x, y)| vec![name, format_number(x), format_number(y)])
            .collect(),
    })
}

/// The symbols of the rigid-body DOFs, defined where a table uses them.
pub(crate) const RIGID_SYMBOLS: &str =
    "; p, q, r: translations along x, y, z; θx, θy, θz: rotations about x, y, z";

/// Whether the DOFs are the rigid block's six at the C.G. (`p` … `theta_z`).
fn rigid(names: &[String]) -> bool {
    names
        .iter()
        .eq(plinth_solver::rigid::RIGID_DOF_NAMES.iter())
}

/// Natural frequencies and modes.
pub fn modes_table(app: &App) -> Option<Table> {
    let results = app.results.as_ref()?;
    let modes = results.analysis.modes.as_ref()?;
    let names = &results.analysis.system.dof_names;
    let mut header = vec![
        "mode".to_string(),
        "f (Hz)".into(),
        "dominant motion".into(),
        "its share of the kinetic energy".into(),
    ];
    header.extend(names.iter().map(|d| dof_symbol(d).0.to_string()));
    Some(Table {
        title: format!(
            "Undamped natural frequencies and mode shapes (largest entry +1){}",
            if rigid(names) { RIGID_SYMBOLS } else { "" }
        ),
        header,
        rows: modes
            .iter()
            .enumerate()
            .map(|(i, m)| {
                let mut row = vec![
                    (i + 1).to_string(),
                    format_number(m.freq_hz),
                    dof_symbol(&m.dominant_dof).0.to_string(),
                    format!("{:.0} %", m.dominant_share * 100.0),
                ];
                row.extend(m.shape.iter().map(|v| format!("{v:.3}")));
                row
            })
            .collect(),
    })
}

/// M, C and K as tables: the rigid block's in the chosen units (each entry in the unit of its
/// row's and column's kinds), a general system's in its own units.
pub fn matrix_tables(app: &App) -> Vec<Table> {
    let Some(results) = &app.results else {
        return Vec::new();
    };
    let sys = &results.analysis.system;
    let names = &sys.dof_names;
    [
        ("Mass matrix M", &sys.mass, sections::MASS),
        ("Damping matrix C", &sys.damping, sections::DAMPING),
        ("Stiffness matrix K", &sys.stiffness, sections::STIFFNESS),
    ]
    .into_iter()
    .map(|(title, m, kinds)| {
        if rigid(names) {
            let mut t = sections::matrix6(
                &format!("{title} at the combined C.G."),
                &std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)])),
                kinds,
                app.units,
            );
            t.title.push_str(RIGID_SYMBOLS);
            return t;
        }
        Table {
            title: format!("{title} (the model's own units)"),
            header: std::iter::once(String::new())
                .chain(names.iter().cloned())
                .collect(),
            rows: (0..m.nrows())
                .map(|i| {
                    std::iter::once(names[i].clone())
                        .chain((0..m.ncols()).map(|j| format_number(m[(i, j)])))
                        .collect()
                })
                .collect(),
        }
    })
    .collect()
}

/// Kind-specific report sections (mass properties, soil or pile constants, pile-head forces) as
/// tables for people ([`sections`]).
pub fn extra_tables(app: &App) -> Vec<Table> {
    app.results
        .as_ref()
        .map(|r| sections::tables(&r.sections, app.units))
        .unwrap_or_default()
}

/// Stability and warnings in plain words, most important first.
pub fn messages(app: &App) -> Vec<(bool, String)> {
    let mut out: Vec<(bool, String)> = app
        .case_problems
        .iter()
        .map(|p| (true, p.clone()))
        .collect();
    if let Some(results) = &app.results {
        let stability_said = results.analysis.stability.as_ref().map(|s| {
            out.push((!s.is_stable(), s.describe()));
        });
        out.extend(
            results
                .analysis
                .warnings
                .iter()
                // An unstable system is said once, by the stability line above.
                .filter(|w| !(stability_said.is_some() && matches!(w, Warning::Unstable { .. })))
                .map(|w| (true, w.to_string())),
        );
    }
    if app.stale {
        out.insert(0, (true, "The results shown are from the last valid input (stale): correct the marked fields.".into()));
    }
    out
}
