//! The machines' views: the Campbell diagram (natural frequencies and the load orders' lines
//! against speed), and a load's time law read at its machine's speed.

use crate::chart::{ChartSpec, Series, Style};
use crate::state::{App, Measure};
use crate::units::format_number;
use plinth_solver::case::law::LawSpec;
use plinth_solver::case::machines::law_at_machine;
use plinth_solver::error::joined;
use plinth_solver::load::TimeLaw;
use serde_json::Value;

/// The time law of `load` (its JSON) at its machine's speed, as the solver reads it; a machine
/// switched off still shows its law. The machines are read from the case as the solver parses it
/// (no reader of their own: each typed read of JSON is code in the page's wasm).
pub fn load_law(doc: &Value, load: &Value, spec: &LawSpec) -> Option<TimeLaw> {
    let Some(machine) = load.get("machine").and_then(Value::as_str) else {
        return spec.to_time_law("law").ok();
    };
    let case = plinth_solver::case::case_from_value(doc).ok()?;
    let mut machines = plinth_solver::speed::machines_of(&case).0.to_vec();
    for m in &mut machines {
        m.running = true;
    }
    law_at_machine(spec, Some(machine), &machines, "load").ok()?
}

/// The Campbell diagram of the case's machines at the current results' natural frequencies:
/// `None` without machines or results.
pub fn campbell_chart(app: &App) -> Option<ChartSpec> {
    let results = app.results.as_ref()?;
    app.doc
        .get("machines")?
        .as_array()
        .filter(|m| !m.is_empty())?;
    let case = plinth_solver::case::case_from_value(&app.doc).ok()?;
    let natural: Vec<f64> = results
        .analysis
        .modes
        .iter()
        .flatten()
        .map(|m| m.freq_hz)
        .collect();
    let diagrams = plinth_solver::speed::campbell(&case, &natural);
    if diagrams.is_empty() {
        return None;
    }
    let mut spec = ChartSpec::new(
        "Campbell diagram: natural frequencies (flat lines) and each machine's load orders (order × speed); dots where they cross",
        "machine speed (rpm)",
        "frequency (Hz)",
    );
    let hi = diagrams.iter().map(|d| d.to_rpm).fold(0.0, f64::max);
    // Over the checks' range: where each natural frequency lies across it, a flat band.
    if let (Some(e), Some(range)) = (
        super::time::range_envelope(app),
        super::checks::range_name(app),
    ) {
        for (i, &[a, b]) in e.frequencies_hz.iter().enumerate() {
            spec.series.push(Series {
                label: if i == 0 {
                    format!("natural frequencies over {range}")
                } else {
                    String::new()
                },
                points: vec![(0.0, a), (hi, a), (hi, b), (0.0, b)],
                color: 6,
                style: Style::Band,
            });
        }
    }
    for (i, f) in natural.iter().enumerate() {
        spec.series.push(Series {
            label: format!("f{} = {} Hz", i + 1, format_number(*f)),
            points: vec![(0.0, *f), (hi, *f)],
            color: 6,
            style: Style::Dashed,
        });
    }
    let mut dots = Vec::new();
    for (k, d) in diagrams.iter().enumerate() {
        for o in &d.orders {
            spec.series.push(Series {
                label: format!("{} {}×", d.machine, format_number(*o)),
                points: vec![
                    (d.from_rpm, o * d.from_rpm / 60.0),
                    (d.to_rpm, o * d.to_rpm / 60.0),
                ],
                color: k,
                style: Style::Line,
            });
        }
        dots.extend(
            d.crossings
                .iter()
                .map(|c| (c.speed_rpm, c.natural_frequency_hz)),
        );
        let state = if d.running { "running" } else { "switched off" };
        spec.markers.push((
            d.running_speed_rpm,
            format!(
                "{} {} rpm ({state})",
                d.machine,
                format_number(d.running_speed_rpm)
            ),
        ));
    }
    spec.series.push(Series {
        label: "crossings".into(),
        points: dots,
        color: 3,
        style: Style::Dots,
    });
    spec.stale = app.stale;
    Some(spec)
}

/// The response against the first machine's speed (the worker's speed sweep, 0.1× to 1.5× its
/// running speed) at the place the time chart shows (the C.G. or a named point): each DOF's
/// chosen amplitude measure, or with `velocity` its largest |velocity|. Marked: the running speed
/// and every speed where one of its load orders runs at a natural frequency (the Campbell
/// crossings). `None` until the sweep answers.
pub fn speed_chart(app: &App, velocity: bool) -> Option<ChartSpec> {
    let sweep = app.sweeps.get(crate::state::SweepKey::Speed)?;
    let results = app.results.as_ref()?;
    let point = app
        .view
        .point
        .as_ref()
        .and_then(|name| results.points.iter().position(|p| &p.name == name));
    let (place, at, names) = match point {
        Some(k) => (
            k + 1,
            format!("at {}", results.points[k].name),
            super::point_rows(results.points[k].map.nrows()),
        ),
        None => (
            0,
            "at the C.G.".into(),
            sweep.stats.first()?.iter().map(|s| s.dof.clone()).collect(),
        ),
    };
    let measure = app.view.measure;
    let shown = super::shown_names(app, &names);
    let mut spec = if velocity {
        let mut units: Vec<&str> = shown
            .iter()
            .map(|d| super::motion::rate_scale(d, 1).1)
            .collect();
        units.dedup();
        ChartSpec::new(
            format!("Peak velocity, max |v|, vs the first machine's speed {at}"),
            "speed (rpm)",
            format!("max |v| ({})", joined(&units, ", ")),
        )
    } else {
        ChartSpec::new(
            format!(
                "Steady-state amplitude vs the first machine's speed {at}: {}",
                measure.label()
            ),
            "speed (rpm)",
            super::axis_label(&shown),
        )
    };
    let places = &sweep.places;
    places.iter().all(|p| p.len() > place).then_some(())?;
    super::sweep_curves(app, &mut spec, &sweep.values, 1.0, &names, |i, d| {
        let a = &places[i][place];
        let (v, scale) = if velocity {
            (
                a.velocity_max_abs[d],
                super::motion::rate_scale(&names[d], 1).0,
            )
        } else {
            let x = match measure {
                Measure::MaxAbs => a.max_abs[d],
                Measure::HalfPeakToPeak => a.half_peak_to_peak[d],
            };
            (x, super::response_scale(&names[d]).0)
        };
        v * scale
    });
    if velocity {
        // The curves' names in the velocity's unit, as the axis (the legend and the readout).
        for s in spec.series.iter_mut().filter(|s| s.style == Style::Line) {
            s.label = super::motion::rate_label(&names[s.color], 1);
        }
    }
    speed_bands(app, &mut spec, &names, place, velocity);
    let natural: Vec<f64> = results
        .analysis
        .modes
        .iter()
        .flatten()
        .map(|m| m.freq_hz)
        .collect();
    let case = plinth_solver::case::case_from_value(&app.doc).ok()?;
    let first = plinth_solver::speed::campbell(&case, &natural)
        .into_iter()
        .next()?;
    for c in &first.crossings {
        spec.markers.push((
            c.speed_rpm,
            format!("f{} at {}×", c.mode, format_number(c.order)),
        ));
    }
    spec.markers.push((
        first.running_speed_rpm,
        format!("running {} rpm", format_number(first.running_speed_rpm)),
    ));
    resonance_speed_bands(app, &mut spec, &first);
    Some(spec)
}

/// Over the checks' range (once the worker has it, `plinth_solver::envelope::SweepBand`): under
/// each curve drawn, the band from the least to the largest of its amplitude over the range's
/// values at each speed of the sweep's uniform grid (issue 15's envelope bands).
fn speed_bands(app: &App, spec: &mut ChartSpec, names: &[String], place: usize, velocity: bool) {
    let Some(b) = super::time::range_study(app).and_then(|r| r.speed_band.as_ref()) else {
        return;
    };
    let measure = match (velocity, app.view.measure) {
        (true, _) => 2,
        (false, Measure::HalfPeakToPeak) => 0,
        (false, Measure::MaxAbs) => 1,
    };
    let scale = |name: &str| {
        if velocity {
            super::motion::rate_scale(name, 1).0
        } else {
            super::response_scale(name).0
        }
    };
    super::sweep_bands(app, spec, b, names, (place, measure), 1.0, scale);
}

/// Over the checks' range (once the worker has its band): the speeds at which one of the first
/// machine's load orders runs at some value of a natural frequency across the range, `60 f / order`
/// for `f` in each frequency's span, shaded under the curves (within the swept speeds).
fn resonance_speed_bands(app: &App, spec: &mut ChartSpec, first: &plinth_solver::speed::Campbell) {
    let (Some(e), Some(range)) = (
        super::time::range_envelope(app),
        super::checks::range_name(app),
    ) else {
        return;
    };
    let top = super::highest(spec);
    let mut bands = Vec::new();
    for o in first.orders.iter().filter(|o| **o > 0.0) {
        for &[a, b] in &e.frequencies_hz {
            let (lo, hi) = (
                (60.0 * a / o).max(first.from_rpm),
                (60.0 * b / o).min(first.to_rpm),
            );
            if lo < hi {
                bands.push(Series {
                    label: String::new(),
                    points: vec![(lo, 0.0), (hi, 0.0), (hi, top), (lo, top)],
                    color: 6,
                    style: Style::Band,
                });
            }
        }
    }
    if let Some(b) = bands.first_mut() {
        b.label = format!("resonance speeds over {range}");
    }
    bands.append(&mut spec.series);
    spec.series = bands;
}
