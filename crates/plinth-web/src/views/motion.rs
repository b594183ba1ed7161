//! The motion in words: each DOF's symbol and meaning ("p — translation along x (µm)"), the
//! amplitude table of displacement, velocity and acceleration at the C.G. or any point, and the
//! line under the time chart that says why its curves sit off zero (the static offset).

use super::{response_scale, shown_state, Table};
use crate::state::App;
use crate::units::format_number;
use plinth_solver::signal::AmplitudeStats;

pub use plinth_solver::rigid::dof_symbol;

/// A DOF defined where it appears: "p — translation along x (µm)"; a general system's DOF as
/// named (its units are the model's).
pub fn dof_label(dof: &str) -> String {
    let (symbol, meaning) = dof_symbol(dof);
    match (meaning, response_scale(dof).1) {
        ("", _) | (_, "") => symbol.to_string(),
        (meaning, unit) => format!("{symbol} — {meaning} ({unit})"),
    }
}

/// [`dof_label`] of the `order`-th time derivative, in its unit ([`rate_scale`]): "p —
/// translation along x (mm/s)".
pub fn rate_label(dof: &str, order: u32) -> String {
    match dof_symbol(dof) {
        (symbol, "") => symbol.to_string(),
        (symbol, meaning) => format!("{symbol} — {meaning} ({})", rate_scale(dof, order).1),
    }
}

/// Which amplitude is which, said wherever amplitudes are shown.
pub(super) const AMPLITUDE_NOTE: &str =
    "(max |x| includes the static offset; half peak-to-peak does not)";

/// Scale and unit of the `order`-th time derivative shown on the page: velocity in mm/s
/// (mrad/s), acceleration in m/s² (rad/s²); a general DOF's in its model units per s, per s².
pub(super) fn rate_scale(dof: &str, order: u32) -> (f64, &'static str) {
    match (response_scale(dof).1, order) {
        ("µm", 1) => (1e3, "mm/s"),
        ("µm", _) => (1.0, "m/s²"),
        ("µrad", 1) => (1e3, "mrad/s"),
        ("µrad", _) => (1.0, "rad/s²"),
        (_, 1) => (1.0, "/s"),
        _ => (1.0, "/s²"),
    }
}

/// The statistics of what the time chart shows and of its velocity and acceleration, with the
/// place's words ("at the combined C.G.", "at pile 3 head").
#[inline(never)]
pub(super) fn shown_stats(app: &App) -> Option<(String, [Vec<AmplitudeStats>; 3])> {
    let (at, state) = shown_state(app)?;
    // The analysis' own statistics for the C.G. DOFs; a point's motion is mapped from the DOFs
    // on demand (the page does not compute the points' results), as the time chart maps it.
    let x = match (&app.view.point, &app.results.as_ref()?.analysis.amplitudes) {
        (None, Some(a)) => a.clone(),
        _ => state.amplitudes(),
    };
    let v = state.derivative(1).amplitudes();
    let a = state.derivative(2).amplitudes();
    let at = if at.is_empty() {
        "of the DOFs".into()
    } else {
        at
    };
    Some((at, [x, v, a]))
}

/// Amplitude statistics of what the time chart shows (the C.G. DOFs or a point's motion), with
/// the peak velocity and acceleration (max |v|, max |a|: their mean is zero) beside the
/// displacement.
pub fn amplitude_table(app: &App) -> Option<Table> {
    amplitude_view(app).map(|v| v.0)
}

/// The line under the time chart ([`amplitude_view`]).
pub fn time_note(app: &App) -> Option<String> {
    amplitude_view(app)?.1
}

/// The amplitude table and the line under the time chart, from one computation of the
/// statistics (the page shows both on every redraw).
pub fn amplitude_view(app: &App) -> Option<(Table, Option<String>)> {
    let (at, [x, v, a]) = shown_stats(app)?;
    let note = note(app, &x);
    let mut rows = Vec::new();
    for ((s, v), a) in x.iter().zip(&v).zip(&a) {
        let (scale, _) = response_scale(&s.dof);
        let f = |v: f64| format_number(v * scale);
        let rate = |s: &AmplitudeStats, order| {
            let (scale, unit) = rate_scale(&s.dof, order);
            format!("{} {unit}", format_number(s.max_abs * scale))
        };
        rows.push(vec![
            dof_label(&s.dof),
            f(s.mean),
            f(s.min),
            f(s.max),
            f(s.max_abs),
            f(s.half_peak_to_peak),
            f(s.rms),
            rate(v, 1),
            rate(a, 2),
        ]);
    }
    let table = Table {
        title: format!("Amplitudes over the period {at} {AMPLITUDE_NOTE}"),
        header: [
            "motion",
            "mean (static offset)",
            "min",
            "max",
            "max |x|",
            "half peak-to-peak",
            "RMS",
            "peak velocity, max |v|",
            "peak acceleration, max |a|",
        ]
        .map(String::from)
        .to_vec(),
        rows,
    };
    Some((table, note))
}

/// One line under the time chart: why its curves sit off zero. The mean of each curve is the
/// static response to the mean load (`K⁻¹F₀`); the vibration is about it. Said of the shown DOF
/// with the largest mean, from the results.
fn note(app: &App, x: &[AmplitudeStats]) -> Option<String> {
    // Means below round-off of the largest motion are zeros.
    let mut size = 1e-9 * x.iter().map(|s| s.max_abs).fold(0.0, f64::max);
    let mut biggest = None;
    for s in x {
        let (scale, unit) = response_scale(&s.dof);
        if !app.view.hidden.contains(&s.dof) && s.mean.abs() * scale > size {
            size = s.mean.abs() * scale;
            biggest = Some((s, scale, unit));
        }
    }
    // No mean load: the curves vibrate about zero, nothing to explain.
    let (s, scale, unit) = biggest?;
    Some(format!(
        "The curves sit at the static offset (the response to the mean load, K⁻¹F₀) and vibrate about it: {} has a mean of {} {unit} and a half peak-to-peak of {} {unit}.",
        dof_symbol(&s.dof).0,
        format_number(s.mean * scale),
        format_number(s.half_peak_to_peak * scale),
    ))
}
