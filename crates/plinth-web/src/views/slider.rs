//! The G slider's scale: its range and step laid through the current G, and its tick labels in the chosen units.

use crate::state::App;
use crate::units::{DisplayUnits, Quantity};

/// Steps across the sweep's range.
const STEPS: f64 = 400.0;
/// Tick labels under the slider: its two ends and three between.
const TICKS: usize = 5;

/// Where the G slider is: the sweep's range (Pa) in [`STEPS`] steps, widened to take a G typed
/// outside it, with its grid laid through the current G, so that an arrow key moves G by exactly
/// one step from the value typed (issue 18, point 3: typing 25 MPa left the thumb near 49, and
/// one arrow key then replaced 25 by 48.86).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SliderScale {
    /// The left end (Pa).
    pub min: f64,
    /// The right end (Pa).
    pub max: f64,
    /// One step (Pa).
    pub step: f64,
    /// The thumb: the case's G (Pa), or the left end without one.
    pub value: f64,
}

/// The G slider's scale for the case and sweep range of `app`.
pub fn g_slider(app: &App) -> SliderScale {
    let (lo, hi) = app.view.sweep_range_pa;
    let step = (hi - lo) / STEPS;
    let g = app
        .shear_modulus_pa()
        .filter(|g| g.is_finite())
        .unwrap_or(lo);
    SliderScale {
        min: g - ((g - lo) / step).ceil().max(0.0) * step,
        max: hi.max(g),
        step,
        value: g,
    }
}

/// The slider's tick labels: (where, from 0 at the left end to 1 at the right, the G there in
/// the chosen units to 3 significant digits), the last with its unit.
pub fn g_slider_ticks(app: &App) -> Vec<(f64, String)> {
    let s = g_slider(app);
    let (unit, factor) = Quantity::Modulus.unit(app.units);
    (0..TICKS)
        .map(|i| {
            let at = i as f64 / (TICKS - 1) as f64;
            let g = s.min + at * (s.max - s.min);
            let mut text = plinth_solver::number::significant(g / factor, 3, 1e-3..1e6);
            if i + 1 == TICKS {
                text = format!("{text} {unit}");
            }
            (at, text)
        })
        .collect()
}
