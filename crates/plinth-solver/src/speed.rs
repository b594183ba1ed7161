//! Response against a machine's speed (the speed sweep) and the Campbell diagram's crossings.
//!
//! The speed sweep is [`crate::sweep::speed_sweep`] over `machines[i].speed_rpm`: each speed is
//! the case re-read at that speed, so a crank-angle table, the orders and the unbalance
//! amplitudes (∝ speed², docs/theory.md §15.1) all follow, and frequency-dependent soil or piles
//! are evaluated at every harmonic of every speed as in any solve; other loads (another
//! machine's) are solved apart and added at their worst relative phase ([`crate::free_phase`],
//! docs/theory.md §15.4). Its plan ([`speed_values`]) is a uniform grid with points added near
//! each speed where a load order meets a natural frequency.
//!
//! The Campbell diagram (docs/theory.md §15.4) draws the natural frequencies against speed and
//! each load order's line `f = order · speed / 60`; a crossing is where a line meets a natural
//! frequency, at `speed = 60 · f_n / order`. The natural frequencies are the undamped modes at
//! the current inputs: constant against speed (for frequency-dependent soil, taken at its
//! reference frequency, as the modes are).

use crate::analysis::{Analysis, AnalysisOptions};
use crate::case::machines::{load_orders, MachineSpec};
use crate::case::path::Step;
use crate::case::Case;
use crate::free_phase::{motions_of, PlaceMotion};
use crate::stability::{undamped_modes, Modes};
use crate::sweep::{PathError, PointFailure};
use crate::system::LinearSystem;
use serde::Serialize;
use serde_json::Value;

/// The default speed range as fractions of the running speed: 0.1× to 1.5× (issue 15's
/// run-up question; an engineering choice, not a standard's).
pub const DEFAULT_RANGE: (f64, f64) = (0.1, 1.5);

/// The default number of uniformly spaced speeds.
pub const DEFAULT_SPEEDS: usize = 200;

/// Points added on each side of a crossing speed, at relative steps of [`CROSSING_STEP`]: a
/// resonance peak of damping ratio ζ is about 2ζ wide (docs/theory.md §15.4), so steps of
/// 0.5 % resolve ζ ≥ 2.5 % with several points.
pub const CROSSING_POINTS: usize = 8;

/// Relative spacing of the points added near a crossing speed.
pub const CROSSING_STEP: f64 = 0.005;

/// The machine `index` of the case's JSON document and its path to sweep.
pub fn machine_path(index: usize) -> String {
    format!("machines[{index}].speed_rpm")
}

/// The machine whose speed `path` names (`machines[i].speed_rpm`, in any spelling the one path
/// parser reads, e.g. `machines.0.speed_rpm`), or `None` for any other path.
pub fn machine_of_path(path: &str) -> Option<usize> {
    match crate::case::path::parse(path)?.as_slice() {
        [Step::Key(list), index, Step::Key(field)]
            if list == "machines" && field == "speed_rpm" =>
        {
            match index {
                Step::Index(i) => Some(*i),
                // A list index written after a dot, as the path's lookup reads it.
                Step::Key(k) => k.parse().ok(),
            }
        }
        _ => None,
    }
}

/// The default speeds (rpm) of the machine `machine` of `case`: [`speed_values`] over
/// [`DEFAULT_RANGE`] of its running speed, [`DEFAULT_SPEEDS`] uniform and more near every
/// crossing of its load orders with the undamped natural frequencies of `system` (none where
/// the modes are not defined). `None` when the case has no such machine.
pub fn default_speeds(case: &Case, system: &LinearSystem, machine: usize) -> Option<Vec<f64>> {
    let (machines, loads) = machines_of(case);
    let m = machines.get(machine)?;
    let orders = load_orders(&m.name, loads.into_iter());
    let natural: Vec<f64> = match undamped_modes(system) {
        Modes::Found { modes, .. } => modes.iter().map(|m| m.freq_hz).collect(),
        _ => Vec::new(),
    };
    let (a, b) = DEFAULT_RANGE;
    Some(speed_values(
        a * m.speed_rpm,
        b * m.speed_rpm,
        DEFAULT_SPEEDS,
        &natural,
        &orders,
    ))
}

/// The machines of a case and its loads' `(machine, law)` pairs.
pub fn machines_of(
    case: &Case,
) -> (
    &[MachineSpec],
    Vec<(Option<&str>, &crate::case::law::LawSpec)>,
) {
    match case {
        Case::General(c) => (
            &c.machines,
            c.loads
                .iter()
                .map(|l| (l.machine.as_deref(), &l.law))
                .collect(),
        ),
        Case::Block(c) => (
            &c.machines,
            c.loads
                .iter()
                .map(|l| (l.machine.as_deref(), &l.law))
                .collect(),
        ),
        Case::Piles(c) => (
            &c.machines,
            c.loads
                .iter()
                .map(|l| (l.machine.as_deref(), &l.law))
                .collect(),
        ),
    }
}

/// The speeds (rpm) of a sweep from `from_rpm` to `to_rpm`: `count` uniformly spaced, and
/// [`CROSSING_POINTS`] on each side of every crossing speed `60 · f_n / order` inside the range,
/// sorted, each once.
pub fn speed_values(
    from_rpm: f64,
    to_rpm: f64,
    count: usize,
    natural_hz: &[f64],
    orders: &[f64],
) -> Vec<f64> {
    let n = count.max(2);
    let mut v: Vec<f64> = (0..n)
        .map(|i| from_rpm + (to_rpm - from_rpm) * i as f64 / (n - 1) as f64)
        .collect();
    for c in crossings(from_rpm, to_rpm, natural_hz, orders) {
        for k in 1..=CROSSING_POINTS {
            let d = CROSSING_STEP * k as f64;
            v.extend([
                c.speed_rpm * (1.0 - d),
                c.speed_rpm * (1.0 + d),
                c.speed_rpm,
            ]);
        }
    }
    let (lo, hi) = (from_rpm.min(to_rpm), from_rpm.max(to_rpm));
    v.retain(|s| s.is_finite() && *s >= lo && *s <= hi && *s > 0.0);
    crate::order::sort_by_f64_key(&mut v, |&s| s);
    v.dedup_by(|a, b| (*a - *b).abs() <= 1e-9 * a.abs());
    v
}

/// Where a load order's line meets a natural frequency.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Crossing {
    /// The order (multiple of the running speed).
    pub order: f64,
    /// The mode's number, 1 for the lowest.
    pub mode: usize,
    /// Its natural frequency (Hz).
    pub natural_frequency_hz: f64,
    /// The speed at which the order's frequency equals it (rpm).
    pub speed_rpm: f64,
}

/// The crossings of every order's line with every natural frequency between `from_rpm` and
/// `to_rpm`, by speed.
pub fn crossings(from_rpm: f64, to_rpm: f64, natural_hz: &[f64], orders: &[f64]) -> Vec<Crossing> {
    let (lo, hi) = (from_rpm.min(to_rpm), from_rpm.max(to_rpm));
    let mut out = Vec::new();
    for &order in orders {
        for (i, &f) in natural_hz.iter().enumerate() {
            let speed_rpm = 60.0 * f / order;
            if speed_rpm.is_finite() && speed_rpm >= lo && speed_rpm <= hi {
                out.push(Crossing {
                    order,
                    mode: i + 1,
                    natural_frequency_hz: f,
                    speed_rpm,
                });
            }
        }
    }
    crate::order::sort_by_f64_key(&mut out, |c| c.speed_rpm);
    out
}

/// A machine's Campbell diagram over a speed range.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Campbell {
    /// The machine's name.
    pub machine: String,
    /// Its running speed (rpm).
    pub running_speed_rpm: f64,
    /// Whether it runs.
    pub running: bool,
    /// The range's lowest speed (rpm).
    pub from_rpm: f64,
    /// The range's highest speed (rpm).
    pub to_rpm: f64,
    /// The orders of its loads' harmonics.
    pub orders: Vec<f64>,
    /// The natural frequencies (Hz), constant against speed.
    pub natural_frequencies_hz: Vec<f64>,
    /// Where an order's line meets a natural frequency within the range.
    pub crossings: Vec<Crossing>,
}

/// The Campbell diagram of every machine of `case` over its default range ([`DEFAULT_RANGE`]),
/// with the natural frequencies `natural_hz` (Hz) of the case's modes.
pub fn campbell(case: &Case, natural_hz: &[f64]) -> Vec<Campbell> {
    let (machines, loads) = machines_of(case);
    machines
        .iter()
        .map(|m| {
            let orders = load_orders(&m.name, loads.iter().copied());
            let (from_rpm, to_rpm) = (DEFAULT_RANGE.0 * m.speed_rpm, DEFAULT_RANGE.1 * m.speed_rpm);
            Campbell {
                machine: m.name.clone(),
                running_speed_rpm: m.speed_rpm,
                running: m.running,
                from_rpm,
                to_rpm,
                crossings: crossings(from_rpm, to_rpm, natural_hz, &orders),
                orders,
                natural_frequencies_hz: natural_hz.to_vec(),
            }
        })
        .collect()
}

/// The amplitudes of one DOF at one place, at one speed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SpeedAmplitude {
    /// Where: `None` for the C.G. (the reference point), else the output point's name.
    pub point: Option<String>,
    /// The DOF's name.
    pub dof: String,
    /// Half the peak-to-peak displacement (m or rad).
    pub half_peak_to_peak: f64,
    /// The largest |displacement| (m or rad), static part included.
    pub max_abs: f64,
    /// The largest |velocity| (m/s or rad/s).
    pub velocity_max_abs: f64,
}

/// One speed of a speed sweep.
#[derive(Clone, Debug)]
pub struct SpeedPoint {
    /// The machine's speed (rpm).
    pub speed_rpm: f64,
    /// The amplitudes at the C.G. and at every output point, or why there are none.
    pub outcome: Result<Vec<SpeedAmplitude>, PointFailure>,
}

/// The amplitudes of every place's motion, in order: each DOF's half peak-to-peak and max |x|
/// of displacement and max |velocity|.
pub fn amplitudes_of_motions(places: &[PlaceMotion]) -> Vec<SpeedAmplitude> {
    places
        .iter()
        .flat_map(|p| {
            p.displacement
                .iter()
                .zip(&p.velocity)
                .map(|(d, v)| SpeedAmplitude {
                    point: p.point.clone(),
                    dof: d.dof.clone(),
                    half_peak_to_peak: d.half_peak_to_peak,
                    max_abs: d.max_abs,
                    velocity_max_abs: v.max_abs,
                })
        })
        .collect()
}

/// The amplitudes of an analysis: every DOF at the C.G., then every DOF of every output point.
pub fn amplitudes_of(a: &Analysis) -> Vec<SpeedAmplitude> {
    amplitudes_of_motions(&motions_of(a))
}

/// The response of the case of document `doc` at each of `speeds_rpm` of its machine `machine`
/// (an index into `machines`), everything else as given: each speed solved as its own case, the
/// machine's loads and the others' apart at their worst relative phase where both act
/// ([`crate::sweep::speed_sweep`]).
pub fn speed_sweep(
    doc: &Value,
    machine: usize,
    speeds_rpm: &[f64],
) -> Result<Vec<SpeedPoint>, PathError> {
    let mut analysis = AnalysisOptions::sweep();
    analysis.amplitudes = false;
    let points = crate::sweep::speed_sweep(doc, machine, speeds_rpm, &analysis)?;
    Ok(points
        .into_iter()
        .map(|p| SpeedPoint {
            speed_rpm: p.value,
            outcome: p.outcome.map(|r| amplitudes_of_motions(&r.places)),
        })
        .collect())
}
