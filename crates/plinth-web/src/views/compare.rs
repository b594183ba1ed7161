//! The soil-model comparison laid out for people: a row per model (its natural frequencies), a row per named point and model (its motion).

use super::{dof_symbol, response_scale, Table};
use crate::state::App;
use crate::units::format_number;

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
}

/// The comparison of the current case, if one was computed for it.
pub fn soil_comparison(app: &App) -> Option<Comparison> {
    let rows = app.comparison()?;
    let selected = app.doc["soil"]["model"]
        .as_str()
        .unwrap_or("richart_lysmer");
    let first = rows.iter().find_map(|r| r.outcome.as_ref().ok())?;
    let mut table = Table {
        title: "Soil models compared".into(),
        header: vec!["soil model".into(), "natural frequencies (Hz)".into()],
        rows: Vec::new(),
    };
    let mut header = vec!["point".to_string(), "soil model".to_string()];
    for s in first.amplitudes.as_deref().unwrap_or_default() {
        let (symbol, unit) = (dof_symbol(&s.dof).0, response_scale(&s.dof).1);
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
        let f = match &row.outcome {
            Ok(s) => {
                let f: Vec<String> = s
                    .modes
                    .iter()
                    .flatten()
                    .map(|m| format_number(m.freq_hz))
                    .collect();
                f.join(", ")
            }
            Err(_) => "cannot be solved with this model".into(),
        };
        table.rows.push(vec![name, f]);
    }
    for (i, point) in first.points.iter().enumerate() {
        for row in rows {
            let Some(p) = row.outcome.as_ref().ok().and_then(|s| s.points.get(i)) else {
                continue;
            };
            let mut r = vec![point.name.clone(), row.model.title().to_string()];
            for s in p.amplitudes.as_deref().unwrap_or_default() {
                let k = response_scale(&s.dof).0;
                r.push(
                    format_number(s.half_peak_to_peak * k) + " / " + &format_number(s.max_abs * k),
                );
            }
            points.rows.push(r);
        }
    }
    Some(Comparison {
        table,
        models,
        points,
    })
}
