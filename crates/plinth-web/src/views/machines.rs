//! The machines' views: the Campbell diagram (natural frequencies and the load orders' lines
//! against speed), and a load's time law read at its machine's speed.

use crate::chart::{ChartSpec, Series, Style};
use crate::state::App;
use crate::units::format_number;
use plinth_solver::case::law::LawSpec;
use plinth_solver::case::machines::law_at_machine;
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

/// The steady-state amplitudes at the C.G. against the first machine's speed (the worker's
/// speed sweep, 0.1× to 1.5× its running speed), its running speed and the speeds where it runs
/// at a natural frequency (1 × speed / 60 = f_n) marked. `None` until the sweep answers.
pub fn speed_chart(app: &App) -> Option<ChartSpec> {
    let sweep = app.sweeps.get(crate::state::SweepKey::Speed)?;
    let mut spec = super::amplitude_against(
        app,
        sweep,
        "the first machine's speed",
        "speed (rpm)".into(),
        1.0,
    )?;
    let (lo, hi) = (sweep.values.first()?, sweep.values.last()?);
    for (i, m) in app
        .results
        .iter()
        .flat_map(|r| r.analysis.modes.iter().flatten())
        .enumerate()
    {
        let s = 60.0 * m.freq_hz;
        if s >= *lo && s <= *hi {
            spec.markers.push((s, format!("f{} at 1×", i + 1)));
        }
    }
    if let Some(rpm) = app
        .doc
        .pointer("/machines/0/speed_rpm")
        .and_then(Value::as_f64)
    {
        spec.markers
            .push((rpm, format!("running {} rpm", format_number(rpm))));
    }
    Some(spec)
}
