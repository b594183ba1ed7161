//! The page's sliders, the soil's G and each machine's speed: their range and step laid through the current value, and their tick labels in the chosen units.

use crate::form::SHEAR_MODULUS_PATH;
use crate::json_path;
use crate::state::App;
use crate::units::{DisplayUnits, Quantity};
use plinth_solver::speed;
use serde_json::Value;

/// Steps across a slider's range.
const STEPS: f64 = 400.0;
/// Tick labels under a slider: its two ends and three between.
const TICKS: usize = 5;

/// Where a slider is: its range in [`STEPS`] steps, widened to take a value typed outside it,
/// with its grid laid through the current value, so that an arrow key moves the value by exactly
/// one step from the value typed (issue 18, point 3: typing 25 MPa left the thumb near 49, and
/// one arrow key then replaced 25 by 48.86).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SliderScale {
    /// The left end (SI).
    pub min: f64,
    /// The right end (SI).
    pub max: f64,
    /// One step (SI).
    pub step: f64,
    /// The thumb: the case's value (SI), or the left end without one.
    pub value: f64,
}

/// What the slider of the field at `path` moves: the soil's G, a machine's speed, or `None`
/// (the field has no slider).
pub fn slider_quantity(path: &str) -> Option<Quantity> {
    // By the schema's entry: every machine's `machines[i].speed_rpm`.
    match plinth_solver::case::schema::field(path)?.path {
        SHEAR_MODULUS_PATH => Some(Quantity::Modulus),
        "machines[].speed_rpm" => Some(Quantity::SpeedRpm),
        _ => None,
    }
}

/// The element id of the slider of the field at `path` (its tick labels: the id and `-ticks`).
pub fn slider_id(path: &str) -> String {
    if path == SHEAR_MODULUS_PATH {
        "g-slider".into()
    } else {
        format!("{}-slider", json_path::dom_id(path))
    }
}

/// The scale of the slider at `path`. G's range is the G sweep's; a machine's speed's is the
/// speed sweep's, [`speed::DEFAULT_RANGE`] of the speed a drag started from (so that the range
/// stays put under the pointer; `View::slider_from`) or else of the speed as it is. `None`
/// without a positive speed.
pub fn scale(app: &App, path: &str) -> Option<SliderScale> {
    let value = json_path::get(&app.doc, path)
        .and_then(Value::as_f64)
        .filter(|v| v.is_finite());
    let (lo, hi) = if path == SHEAR_MODULUS_PATH {
        app.view.sweep_range_pa
    } else {
        let reference = match &app.view.slider_from {
            Some((p, rpm)) if p == path => *rpm,
            _ => value?,
        };
        if reference <= 0.0 {
            return None;
        }
        let (a, b) = speed::DEFAULT_RANGE;
        (a * reference, b * reference)
    };
    let step = (hi - lo) / STEPS;
    let v = value.unwrap_or(lo);
    Some(SliderScale {
        min: v - ((v - lo) / step).ceil().max(0.0) * step,
        max: hi.max(v),
        step,
        value: v,
    })
}

/// The tick labels of the slider at `path`: (where, from 0 at the left end to 1 at the right,
/// the value there in the chosen units to 3 significant digits), the last with its unit.
pub fn ticks(app: &App, path: &str) -> Vec<(f64, String)> {
    let (Some(s), Some(quantity)) = (scale(app, path), slider_quantity(path)) else {
        return Vec::new();
    };
    let (unit, factor) = quantity.unit(app.units);
    (0..TICKS)
        .map(|i| {
            let at = i as f64 / (TICKS - 1) as f64;
            let v = s.min + at * (s.max - s.min);
            let mut text = plinth_solver::number::significant(v / factor, 3, 1e-3..1e6);
            if i + 1 == TICKS {
                text = format!("{text} {unit}");
            }
            (at, text)
        })
        .collect()
}
