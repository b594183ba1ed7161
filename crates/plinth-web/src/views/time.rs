//! The time chart for people: the steady state over one common period at the combined C.G. or at a named point, the time integration beside it, the band of the motion over the checks' range under the curves, and the cursor the 3-D view shares.

use super::{
    axis_label, dof_label, dof_symbol, mark_zero_series, point_rows, response_scale, TIME_POINTS,
};
use crate::chart::{ChartSpec, Series, Style};
use crate::state::App;
use crate::units::format_number;
use plinth_solver::steady_state::SteadyState;

/// The steady state shown in the time chart: the C.G. DOFs, or the selected point's (seed Eq. 1,
/// mapped from the DOFs on demand).
#[inline(never)]
pub(super) fn shown_state(app: &App) -> Option<(String, std::borrow::Cow<'_, SteadyState>)> {
    let results = app.results.as_ref()?;
    if let Some(name) = &app.view.point {
        if let Some(p) = results.points.iter().find(|p| &p.name == name) {
            if let Ok(state) = results
                .analysis
                .steady_state
                .map(&p.map, point_rows(p.map.nrows()))
            {
                return Some((format!("at {}", p.name), std::borrow::Cow::Owned(state)));
            }
        }
    }
    let at = if results.analysis.system.n_dof() == 6 {
        "at the combined C.G."
    } else {
        ""
    };
    Some((
        at.to_string(),
        std::borrow::Cow::Borrowed(&results.analysis.steady_state),
    ))
}

/// The time history of what is shown: the analysis' own samples for the DOFs.
#[inline(never)]
pub(super) fn shown_history(
    app: &App,
    state: &SteadyState,
) -> plinth_solver::steady_state::TimeHistory {
    match (
        &app.view.point,
        app.results
            .as_ref()
            .and_then(|r| r.analysis.time_history.as_ref()),
    ) {
        (None, Some(h)) if h.t_s.len() == TIME_POINTS => h.clone(),
        _ => state.time_history(TIME_POINTS),
    }
}

/// Response against time over the common period (seed Fig. 3 style).
pub fn time_chart(app: &App) -> ChartSpec {
    let Some((at, state)) = shown_state(app) else {
        return ChartSpec::new("Response vs time", "t (s)", "response");
    };
    let history = shown_history(app, &state);
    let shown: Vec<String> = history
        .dof_names
        .iter()
        .filter(|d| !app.view.hidden.contains(d))
        .cloned()
        .collect();
    let mut spec = ChartSpec::new(
        format!(
            "Steady-state response{}{at} over one period ({} s)",
            if at.is_empty() { "" } else { " " },
            format_number(state.period.period_s)
        ),
        "t (s)",
        axis_label(&shown),
    );
    for (i, name) in history.dof_names.iter().enumerate() {
        if app.view.hidden.contains(name) {
            continue;
        }
        let (scale, _) = response_scale(name);
        let mut points: Vec<(f64, f64)> = history
            .t_s
            .iter()
            .zip(&history.values[i])
            .map(|(&t, &v)| (t, v * scale))
            .collect();
        // Close the period so the curve spans [0, T].
        if let Some(&(_, v0)) = points.first() {
            points.push((state.period.period_s, v0));
        }
        spec.series.push(Series {
            label: dof_label(name),
            points,
            color: i,
            style: Style::Line,
        });
    }
    mark_zero_series(&mut spec);
    if app.view.point.is_none() {
        time_bands(app, &mut spec, state.period.period_s);
    }
    spec.markers.push(time_cursor(app));
    if let (None, Some(Ok(v))) = (&app.view.point, app.cross_check.as_ref().map(|c| &c.result)) {
        for (i, name) in v.integrated.dof_names.iter().enumerate() {
            let zero = spec
                .series
                .iter()
                .any(|s| s.label.starts_with(&dof_label(name)) && s.points.is_empty());
            if app.view.hidden.contains(name) || zero {
                continue;
            }
            let (scale, _) = response_scale(name);
            spec.series.push(Series {
                label: format!("{}: time integration", dof_symbol(name).0),
                points: v
                    .integrated
                    .t_s
                    .iter()
                    .zip(&v.integrated.values[i])
                    .map(|(&t, &x)| (t, x * scale))
                    .collect(),
                color: i,
                style: Style::Dots,
            });
        }
    }
    spec.stale = app.stale;
    spec
}

/// The band of the motion at the combined C.G. over the range of the checks (once the worker has
/// it for the case as it is), under each DOF's curve drawn (issue 15's envelope bands), sample
/// by sample over the period (a ranged machine speed changes the period, not the samples in it).
fn time_bands(app: &App, spec: &mut ChartSpec, period_s: f64) {
    let Some(e) = range_envelope(app) else {
        return;
    };
    let mut bands = Vec::new();
    for (d, name) in e.dof_names.iter().enumerate() {
        // A DOF hidden, or at rest (its curve cleared), has no band either.
        let label = dof_label(name);
        if !spec
            .series
            .iter()
            .any(|s| s.label == label && !s.points.is_empty())
        {
            continue;
        }
        let scale = response_scale(name).0;
        // The upper bound from 0 to the period (closed as the curves are), the lower back.
        let n = e.t_s.len();
        let at = |j: usize, v: &[f64]| (period_s * j as f64 / n as f64, v[j % v.len()] * scale);
        let mut outline: Vec<(f64, f64)> = (0..=n).map(|j| at(j, &e.upper[d])).collect();
        outline.extend((0..=n).rev().map(|j| at(j, &e.lower[d])));
        bands.push(Series {
            label: String::new(),
            points: outline,
            color: d,
            style: Style::Band,
        });
    }
    // Under the curves.
    bands.append(&mut spec.series);
    spec.series = bands;
}

/// The worker's answer across the range of the checks, when it is of the case as it is (the
/// bands every chart shades come from it).
pub fn range_study(app: &App) -> Option<&crate::study::RangeStudy> {
    match app.study(crate::study::StudyKey::SoilRange)? {
        (crate::study::Study::SoilRange(r), true) => Some(r),
        _ => None,
    }
}

/// The band of the motion over the range of the checks, when the worker has computed it for the
/// case as it is.
pub fn range_envelope(app: &App) -> Option<&plinth_solver::envelope::Envelope> {
    range_study(app)?.envelope.as_ref()
}

/// The time chart's cursor: the 3-D view's time (one `t` for both), and its label.
pub fn time_cursor(app: &App) -> (f64, String) {
    let t = app.view.motion.t_s;
    (t, format!("t = {} s", format_number(t)))
}
