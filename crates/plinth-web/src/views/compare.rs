//! The soil-model comparison laid out for people: a row per model (its natural frequencies), a row per named point and model (its motion), and one DOF's amplitude against the soil's G under every model.

use super::{dof_label, dof_symbol, response_scale, Table};
use crate::chart::{ChartSpec, Series, Style};
use crate::state::App;
use crate::study::{case_model, Study, StudyKey};
use crate::units::{format_number, DisplayUnits as _, Quantity};
use plinth_solver::block::SoilModel;
use plinth_solver::error::joined;
use plinth_solver::rigid::RIGID_DOF_NAMES;

/// The comparison: the models' table, each row's model, and the named points' table.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// One row per model: its name and natural frequencies.
    pub table: Table,
    /// Each row's model (its case-file name) and whether it is the case's own.
    pub models: Vec<(&'static str, bool)>,
    /// The motion at every named point (the combined C.G. first), a row per point and model:
    /// half peak-to-peak and max |x| of each DOF in µm or µrad.
    pub points: Table,
    /// The numbers are of an earlier revision of the case, being computed again.
    pub updating: bool,
    /// One DOF's amplitude against G under every model swept so far (`None` before any).
    pub chart: Option<ChartSpec>,
}

/// The comparison of the current case, once asked for and answered (a block case only).
pub fn soil_comparison(app: &App) -> Option<Comparison> {
    let (Study::SoilModels(rows), current) = app.study(StudyKey::SoilModels)? else {
        return None;
    };
    if app.doc["kind"] != "block" {
        return None;
    }
    let selected = case_model(&app.doc);
    let first = rows.iter().find(|r| r.frequencies_hz.is_some())?;
    let mut table = Table {
        title: "Soil models compared".into(),
        header: vec!["soil model".into(), "natural frequencies (Hz)".into()],
        rows: Vec::new(),
    };
    let mut header = vec!["point".to_string(), "soil model".to_string()];
    let first_point = first.points.first().map(|p| p.1.as_slice());
    for (dof, _, _) in first_point.unwrap_or_default() {
        let (symbol, unit) = (dof_symbol(dof).0, response_scale(dof).1);
        header.push(symbol.to_string() + " half p-p / max |x| (" + unit + ")");
    }
    let mut points = Table {
        title: "Soil models compared at the named points".into(),
        header,
        rows: Vec::new(),
    };
    let mut models = Vec::new();
    for row in rows {
        let key = row.model.key();
        let mut name = row.model.title().to_string();
        if key == selected {
            name += " (this case)";
        }
        models.push((key, key == selected));
        let f = match &row.frequencies_hz {
            Some(f) => {
                let f: Vec<String> = f.iter().map(|f| format_number(*f)).collect();
                joined(&f, ", ")
            }
            None => "cannot be solved with this model".into(),
        };
        table.rows.push(vec![name, f]);
    }
    for (i, (point, _)) in first.points.iter().enumerate() {
        for row in rows {
            let Some((_, amplitudes)) = row.points.get(i) else {
                continue;
            };
            let mut r = vec![point.clone(), row.model.title().to_string()];
            for (dof, half, max) in amplitudes {
                let k = response_scale(dof).0;
                r.push(format_number(half * k) + " / " + &format_number(max * k));
            }
            points.rows.push(r);
        }
    }
    Some(Comparison {
        table,
        models,
        points,
        updating: !current,
        chart: sweeps_chart(app, rows, selected),
    })
}

/// The DOF the comparison's chart shows: the one chosen, else the translation at the combined
/// C.G. with the largest half peak-to-peak amplitude at the current inputs (`p` without results).
pub fn compared_dof(app: &App) -> &str {
    if let Some(d) = &app.view.compare_dof {
        return d;
    }
    let stats = app
        .results
        .as_ref()
        .and_then(|r| r.analysis.amplitudes.as_ref());
    let translations = stats
        .into_iter()
        .flatten()
        .filter(|s| RIGID_DOF_NAMES[..3].contains(&s.dof.as_str()));
    let most = translations.max_by(|a, b| a.half_peak_to_peak.total_cmp(&b.half_peak_to_peak));
    let name = most.map_or("p", |s| s.dof.as_str());
    RIGID_DOF_NAMES
        .iter()
        .find(|d| **d == name)
        .copied()
        .unwrap_or("p")
}

/// One DOF's amplitude at the combined C.G. against the soil's G under every soil model: the
/// case's own model solid (the page's G sweep), each other model dashed (its sweep in the study
/// `rows`), in the measure chosen, the current G marked; `None` until some other model's sweep
/// has come.
fn sweeps_chart(
    app: &App,
    rows: &[crate::study::ModelSummary],
    selected: &str,
) -> Option<ChartSpec> {
    rows.iter().find(|r| r.sweep.is_some())?;
    let dof = compared_dof(app);
    let (unit, factor) = Quantity::Modulus.unit(app.units);
    let measure = app.view.measure;
    let mut spec = ChartSpec::new(
        format!("{}, each soil model: {}", dof_label(dof), measure.label()),
        format!("G ({unit})"),
        format!("amplitude ({})", response_scale(dof).1),
    );
    // Over a range of another input the checks give: each model's band (the case's own from the
    // range study, the others' from this one), unlabelled under the curves.
    let own_band = super::time::range_study(app).and_then(|r| r.g_band.as_ref());
    let m = usize::from(measure == crate::state::Measure::MaxAbs);
    let mut bands = Vec::new();
    for (color, model) in SoilModel::ALL.iter().enumerate() {
        let own = model.key() == selected;
        let row = rows.iter().find(|r| r.model == *model);
        let (sweep, band) = if own {
            (app.sweep(), own_band)
        } else {
            (
                row.and_then(|r| r.sweep.as_ref()),
                row.and_then(|r| r.band.as_ref()),
            )
        };
        let Some(sweep) = sweep else {
            continue;
        };
        let d = sweep
            .stats
            .first()
            .and_then(|s| s.iter().position(|s| s.dof == dof));
        if let (Some(b), Some(d)) = (band, d) {
            if d < b.dofs {
                let scale = response_scale(dof).0;
                bands.push(super::band_series(b, (0, d, m), color, factor, scale));
            }
        }
        let points = sweep
            .values
            .iter()
            .zip(&sweep.stats)
            .filter_map(|(v, stats)| {
                let s = stats.iter().find(|s| s.dof == dof)?;
                Some((v / factor, measure.of(s) * response_scale(dof).0))
            });
        let mut label = model.title().to_string();
        if own {
            label += " (this case)";
        }
        spec.series.push(Series {
            label,
            points: points.collect(),
            color,
            style: if own { Style::Line } else { Style::Dashed },
        });
    }
    bands.append(&mut spec.series);
    spec.series = bands;
    super::mark_current_g(app, &mut spec);
    spec.stale = app.stale;
    Some(spec)
}
