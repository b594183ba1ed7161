//! Machines: their running speed and switch, and the loads that follow a machine's speed.
//!
//! A case may list `machines: [{"name": "fan", "speed_rpm": 1480, "running": true}]`; a load
//! that names one (`"machine": "fan"`) has its time law read at that machine's speed
//! (docs/theory.md §15.1):
//! * a crank-angle table (`period_deg`) takes the machine's speed as its `speed_rpm`;
//! * a harmonic term may give its frequency as an `order` of the running speed, `ω = order · Ω`
//!   with `Ω = 2π · speed_rpm / 60`;
//! * its size as an unbalance `unbalance_kg_m` = m·e, amplitude `m·e·Ω²`, or as an amplitude
//!   (or `cos`/`sin`) at a `rated_speed_rpm`, scaled by `(speed_rpm / rated_speed_rpm)²`.
//!
//! [`law_at_machine`] rewrites such a law into the plain form at the machine's speed, so that
//! [`super::law::LawSpec::to_time_law`] checks and converts it as any other law, naming the same
//! fields. A machine that is not `running` keeps its loads valid but contributes none of them.

use super::law::{HarmonicSpec, LawSpec};
use crate::error::InputProblem;
use crate::number::short;
use serde::Serialize;
use std::f64::consts::TAU;

/// One machine of a case.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MachineSpec {
    /// Unique name (e.g. `fan`), which loads name in their `machine`.
    pub name: String,
    /// Running speed (revolutions per minute), > 0.
    pub speed_rpm: f64,
    /// Whether it runs (default true: [`super::read`]); the loads of a machine that does not
    /// run contribute nothing.
    pub running: bool,
}

/// The running speed Ω (rad/s) of `speed_rpm` revolutions per minute: one revolution is 2π rad
/// and a minute 60 s.
pub fn omega_of_rpm(speed_rpm: f64) -> f64 {
    speed_rpm * TAU / 60.0
}

/// Check the machines' names and speeds (every problem at once).
pub fn check_machines(machines: &[MachineSpec], problems: &mut Vec<InputProblem>) {
    for (i, m) in machines.iter().enumerate() {
        if m.name.trim().is_empty() {
            problems.push(InputProblem::new(
                format!("machines[{i}].name"),
                "must not be empty",
            ));
        } else if machines[..i].iter().any(|o| o.name == m.name) {
            problems.push(InputProblem::new(
                format!("machines[{i}].name"),
                format!(
                    "the machine name \"{}\" is used twice",
                    crate::error::clip(&m.name)
                ),
            ));
        }
        // Positive, and within the range the solver computes in: a speed valid by itself can
        // overflow what follows from it (the speed sweep's 1.5×, its loads' frequencies).
        if !(m.speed_rpm > 0.0 && crate::range::in_range(m.speed_rpm)) {
            problems.push(InputProblem::new(
                format!("machines[{i}].speed_rpm"),
                format!(
                    "must be between 1e-150 and 1e150 rpm (got {} rpm)",
                    short(m.speed_rpm)
                ),
            ));
        }
    }
}

/// The time law of load `field` (e.g. `loads[2]`) that names `machine` (or none): its law as
/// given for no machine, rewritten at the machine's speed for a running machine, `Ok(None)` for
/// a machine that is not running (its law still checked), or the problems.
pub fn law_at_machine(
    law: &LawSpec,
    machine: Option<&str>,
    machines: &[MachineSpec],
    field: &str,
) -> Result<Option<crate::load::TimeLaw>, Vec<InputProblem>> {
    let law_field = format!("{field}.law");
    let Some(name) = machine else {
        return law.to_time_law(&law_field).map(Some);
    };
    let Some(m) = machines.iter().find(|m| m.name == name) else {
        let known: Vec<&str> = machines.iter().map(|m| m.name.as_str()).collect();
        return Err(vec![InputProblem::new(
            format!("{field}.machine"),
            if known.is_empty() {
                format!(
                    "no machine is named \"{}\": the case lists no machines",
                    crate::error::clip(name)
                )
            } else {
                format!(
                    "no machine is named \"{}\" (machines: {})",
                    crate::error::clip(name),
                    crate::error::clip(&crate::error::joined(&known, ", "))
                )
            },
        )]);
    };
    // An invalid speed (not positive, or outside the solver's range) is reported at the
    // machine; the law is checked at a stand-in speed.
    let rpm = if m.speed_rpm > 0.0 && crate::range::in_range(m.speed_rpm) {
        m.speed_rpm
    } else {
        1.0
    };
    let mut problems = Vec::new();
    let at_speed = rewrite(law, rpm, &law_field, &mut problems);
    let converted = at_speed.to_time_law(&law_field);
    match converted {
        Ok(l) if problems.is_empty() => Ok(m.running.then_some(l)),
        Ok(_) => Err(problems),
        Err(p) => {
            problems.extend(p);
            Err(problems)
        }
    }
}

/// `law` in its plain form at `rpm`.
fn rewrite(law: &LawSpec, rpm: f64, field: &str, problems: &mut Vec<InputProblem>) -> LawSpec {
    match law {
        LawSpec::Constant(_) => law.clone(),
        LawSpec::Table(t) => {
            let mut t = t.clone();
            if t.period_deg.is_some() {
                if t.speed_rpm.is_some() {
                    problems.push(InputProblem::new(
                        format!("{field}.table.speed_rpm"),
                        "the load's machine sets the speed: leave `speed_rpm` out",
                    ));
                }
                t.speed_rpm = Some(rpm);
            }
            LawSpec::Table(t)
        }
        LawSpec::Harmonics(terms) => LawSpec::Harmonics(
            terms
                .iter()
                .enumerate()
                .map(|(i, h)| term_at(h, rpm, &format!("{field}.harmonics[{i}]"), problems))
                .collect(),
        ),
    }
}

/// One harmonic term in its plain form at `rpm`.
fn term_at(
    h: &HarmonicSpec,
    rpm: f64,
    field: &str,
    problems: &mut Vec<InputProblem>,
) -> HarmonicSpec {
    let mut out = h.clone();
    let omega = omega_of_rpm(rpm);
    if let Some(order) = h.order {
        if h.omega_rad_s.is_some() || h.freq_hz.is_some() {
            problems.push(InputProblem::new(
                field,
                "give the frequency as one of `order`, `omega_rad_s` or `freq_hz`, not two",
            ));
        }
        if !(order.is_finite() && order > 0.0) {
            problems.push(InputProblem::new(
                format!("{field}.order"),
                format!("must be positive (got {})", short(order)),
            ));
        }
        out.order = None;
        out.omega_rad_s = Some(order * omega);
    }
    if let Some(me) = h.unbalance_kg_m {
        if h.amplitude.is_some() || h.cos.is_some() || h.sin.is_some() || h.unit.is_some() {
            problems.push(InputProblem::new(
                field,
                "give the size as the unbalance `unbalance_kg_m` or as `amplitude` or `cos`/`sin`, not both",
            ));
        }
        if h.rated_speed_rpm.is_some() {
            problems.push(InputProblem::new(
                format!("{field}.rated_speed_rpm"),
                "only goes with `amplitude` or `cos`/`sin`: an unbalance scales with the speed by itself",
            ));
        }
        if !(me.is_finite() && me >= 0.0) {
            problems.push(InputProblem::new(
                format!("{field}.unbalance_kg_m"),
                format!("must be zero or positive (got {} kg·m)", short(me)),
            ));
        }
        // Rotating unbalance: F = m·e·Ω² (docs/theory.md §15.1).
        out.unbalance_kg_m = None;
        out.amplitude = Some(me * omega * omega);
    }
    if let Some(rated) = h.rated_speed_rpm.filter(|_| h.unbalance_kg_m.is_none()) {
        out.rated_speed_rpm = None;
        if rated.is_finite() && rated > 0.0 {
            let s = (rpm / rated) * (rpm / rated);
            out.amplitude = h.amplitude.map(|a| a * s);
            out.cos = h.cos.map(|c| c * s);
            out.sin = h.sin.map(|c| c * s);
        } else {
            problems.push(InputProblem::new(
                format!("{field}.rated_speed_rpm"),
                format!("must be positive (got {} rpm)", short(rated)),
            ));
        }
    }
    // What the speed made of the inputs must be finite: else the field the user gave is named
    // (a speed of 1e300 rpm squared), not the one the rewrite filled in.
    let made = [
        ("order", h.order.and(out.omega_rad_s)),
        ("unbalance_kg_m", h.unbalance_kg_m.and(out.amplitude)),
        (
            "rated_speed_rpm",
            h.rated_speed_rpm.and(out.amplitude.or(out.cos).or(out.sin)),
        ),
    ];
    for (key, v) in made {
        if let Some(v) = v.filter(|v| !v.is_finite()) {
            problems.push(InputProblem::new(
                format!("{field}.{key}"),
                format!(
                    "at the machine's {} rpm this gives {}, beyond the numbers the solver computes with",
                    short(rpm),
                    short(v)
                ),
            ));
        }
    }
    // … once: the stand-in 1 keeps the plain law's check from naming it again.
    let finite_or_one = |v: Option<f64>| v.map(|v| if v.is_finite() { v } else { 1.0 });
    out.omega_rad_s = finite_or_one(out.omega_rad_s);
    out.amplitude = finite_or_one(out.amplitude);
    out.cos = finite_or_one(out.cos);
    out.sin = finite_or_one(out.sin);
    out
}

/// The orders (multiples of the running speed) of the harmonics a machine's loads carry: every
/// harmonic term's `order`, and for a crank-angle table of period P degrees its first
/// [`TABLE_ORDERS`] harmonics `k · 360 / P` (docs/theory.md §15.4), sorted, each once.
pub fn load_orders<'a>(
    machine: &str,
    loads: impl Iterator<Item = (Option<&'a str>, &'a LawSpec)>,
) -> Vec<f64> {
    let mut orders = Vec::new();
    for (m, law) in loads {
        if m != Some(machine) {
            continue;
        }
        match law {
            LawSpec::Harmonics(terms) => orders.extend(terms.iter().filter_map(|t| t.order)),
            LawSpec::Table(t) => {
                if let Some(p) = t.period_deg.filter(|p| p.is_finite() && *p > 0.0) {
                    orders.extend((1..=TABLE_ORDERS).map(|k| k as f64 * 360.0 / p));
                }
            }
            LawSpec::Constant(_) => {}
        }
    }
    orders.retain(|o| o.is_finite() && *o > 0.0);
    crate::order::sort_by_f64_key(&mut orders, |&o| o);
    orders.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * a.abs());
    orders
}

/// How many harmonics of a crank-angle table the Campbell diagram draws: the first four, as the
/// frequency-separation rule of thumb quoted for machine foundations checks the running speed
/// and its first four harmonics (docs/theory.md §15.4).
pub const TABLE_ORDERS: usize = 4;
