//! The assumption explorer laid out for people: a row per modelling choice switched (the largest effect first), the change of every amplitude and natural frequency in per cent, and a bar chart of each row's largest changes.

use super::{dof_symbol, Table};
use crate::chart::{ChartSpec, Series, Style};
use crate::state::App;
use crate::study::{Explored, Study, StudyKey};
use plinth_solver::error::joined;

/// The explorer of the current case, once made for it.
#[derive(Clone, Debug, PartialEq)]
pub struct Explorer {
    /// What the explorer is and how to read it, or why it could not be made.
    pub note: String,
    /// A row per choice switched; `None` when it could not be made or the case has no choice.
    pub table: Option<Table>,
    /// Each row's largest amplitude change and largest natural-frequency change.
    pub chart: Option<ChartSpec>,
    /// The numbers are of an earlier revision of the case, being computed again.
    pub updating: bool,
}

/// A change in per cent, signed, to 3 significant digits (at least one decimal); "—" where the
/// case as set hardly moves (no per cent is defined).
pub fn percent(p: &Option<f64>) -> String {
    match *p {
        None => "—".into(),
        Some(p) => {
            let p = if p.abs() < 5e-4 { 0.0 } else { p };
            let digits = if p.abs() >= 100.0 {
                0
            } else if p.abs() >= 10.0 {
                1
            } else {
                2
            };
            let s = format!("{:+.*}", digits, p);
            match s.strip_prefix('-') {
                Some(rest) => "−".to_string() + rest,
                None => s,
            }
        }
    }
}

/// The signed change of largest magnitude among `changes` (0 when none is defined).
fn largest<'a>(changes: impl Iterator<Item = &'a Option<f64>>) -> f64 {
    changes
        .flatten()
        .fold(0.0, |m: f64, &p| if p.abs() > m.abs() { p } else { m })
}

/// The explorer's table and chart from `e`.
fn lay_out(e: &Explored) -> (Table, ChartSpec) {
    let mut header = vec![
        "#".to_string(),
        "choice".to_string(),
        "as set".to_string(),
        "switched to".to_string(),
    ];
    for d in &e.dofs {
        header.push(dof_symbol(d).0.to_string() + " half p-p / max |x| (%)");
    }
    header.push("natural frequencies, lowest first (%)".into());
    header.push("free vibrations".into());
    let mut table = Table {
        title: "What each modelling choice moves (change from the case as set)".into(),
        header,
        rows: Vec::new(),
    };
    let mut chart = ChartSpec::new(
        "Largest change each choice makes",
        "choice (row # of the table)",
        "change from the case as set (%)",
    );
    let mut amplitude = Vec::new();
    let mut frequency = Vec::new();
    for (i, row) in e.rows.iter().enumerate() {
        let mut cells = vec![
            (i + 1).to_string(),
            row.title.clone(),
            row.as_set.clone(),
            row.switched.clone(),
        ];
        match &row.effects {
            Ok(fx) => {
                for (h, m) in fx.half_peak_to_peak.iter().zip(&fx.max_abs) {
                    cells.push(percent(h) + " / " + &percent(m));
                }
                let f: Vec<String> = fx.frequencies.iter().map(percent).collect();
                cells.push(joined(&f, ", "));
                cells.push(match fx.stable {
                    Some(true) => "decay".into(),
                    Some(false) => "grow: unstable".into(),
                    None => "not known".into(),
                });
                let x = (i + 1) as f64;
                let amp = fx.half_peak_to_peak.iter().chain(&fx.max_abs);
                amplitude.push((x - 0.15, largest(amp)));
                frequency.push((x + 0.15, largest(fx.frequencies.iter())));
            }
            Err(why) => {
                cells.push(why.clone());
                cells.resize(table.header.len(), String::new());
            }
        }
        table.rows.push(cells);
    }
    let n = e.rows.len().max(1) as f64;
    let (lo, hi) = amplitude
        .iter()
        .chain(&frequency)
        .fold((0.0f64, 0.0f64), |(lo, hi), &(_, y)| (lo.min(y), hi.max(y)));
    let pad = ((hi - lo) * 0.08).max(1.0);
    chart.whole_x = true;
    chart.fixed_bounds = Some((
        (0.5, n + 0.5),
        (lo - if lo < 0.0 { pad } else { 0.0 }, hi + pad),
    ));
    chart.series = vec![
        Series {
            label: "largest amplitude change".into(),
            points: amplitude,
            color: 0,
            style: Style::Bars,
        },
        Series {
            label: "largest natural-frequency change".into(),
            points: frequency,
            color: 1,
            style: Style::Bars,
        },
    ];
    (table, chart)
}

/// The explorer of the current case, once asked for and answered.
pub fn explorer(app: &App) -> Option<Explorer> {
    let (Study::Assumptions(made), current) = app.study(StudyKey::Assumptions)? else {
        return None;
    };
    let updating = !current;
    let e = match made {
        Ok(e) => e,
        Err(why) => {
            return Some(Explorer {
                note: format!("The case as set cannot be explored: {why}"),
                table: None,
                chart: None,
                updating,
            })
        }
    };
    if e.rows.is_empty() {
        return Some(Explorer {
            note: "This case has no modelling choice to switch: it is given by its matrices, and its loads hold no table.".into(),
            table: None,
            chart: None,
            updating,
        });
    }
    let (table, chart) = lay_out(e);
    Some(Explorer {
        note: "Each choice switched on its own, everything else as set: the change of each amplitude at the combined C.G. (half peak-to-peak / max |x|; — where the case as set hardly moves) and natural frequency.".into(),
        table: Some(table),
        chart: Some(chart),
        updating,
    })
}
