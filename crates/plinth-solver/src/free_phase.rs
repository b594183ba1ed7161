//! Machines whose relative phase is free: the response to each machine's loads (and to those of no machine) solved apart and added at their worst relative phase.
//!
//! Two machines on one foundation are not synchronised: at speeds that are not rational
//! multiples of each other the response never repeats, and over time the two parts' phases come
//! arbitrarily close to any pair of values (Kronecker's theorem, docs/theory.md §15.3). The
//! largest value the sum reaches is then the sum of the parts' largest values, and likewise the
//! least: the top of the beat envelope, which a window of the response approaches from below as
//! it grows. A speed sweep asks for it at every speed ([`crate::sweep::speed_sweep`]) and the design
//! checks at the current point ([`crate::checks`]): each part is periodic on its own (a machine's
//! loads at its speed; the loads of no machine as the case gives them), so each
//! costs a periodic solve, where the sum needs a window of many beats or a common period of
//! thousands of turns (docs/theory.md §15.4). At speeds that are rational multiples the same
//! sums are the extremes at the worst relative phase, which is what an unsynchronised pair of
//! machines reaches when it drifts.

use crate::analysis::Analysis;
use crate::error::SolveError;
use crate::load::{LoadComponent, LoadSelection};
use crate::signal::AmplitudeStats;
use crate::steady_state::SteadyState;
use serde::{Deserialize, Serialize};

/// The motion of one place: the statistics of each DOF's displacement and velocity.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlaceMotion {
    /// Where: `None` for the C.G. (the reference point), else the output point's name.
    pub point: Option<String>,
    /// Each DOF's displacement (m or rad).
    pub displacement: Vec<AmplitudeStats>,
    /// Each DOF's velocity (m/s or rad/s).
    pub velocity: Vec<AmplitudeStats>,
}

impl PlaceMotion {
    /// This place's motion plus `other`'s (the same place under the other loads), their relative
    /// phase free ([`AmplitudeStats::plus_free_phase`]).
    pub fn plus_free_phase(&self, other: &PlaceMotion) -> PlaceMotion {
        PlaceMotion {
            point: self.point.clone(),
            displacement: stats_plus_free_phase(&self.displacement, &other.displacement),
            velocity: stats_plus_free_phase(&self.velocity, &other.velocity),
        }
    }
}

/// The motion of every place of an analysis: the C.G., then every output point it computed (a
/// point's rows that copy the C.G.'s, its rotations, given the C.G.'s statistics).
pub fn motions_of(a: &Analysis) -> Vec<PlaceMotion> {
    let velocity = a.steady_state.derivative(1);
    let cg = PlaceMotion {
        point: None,
        displacement: a
            .amplitudes
            .clone()
            .unwrap_or_else(|| a.steady_state.amplitudes()),
        velocity: velocity.amplitudes(),
    };
    let mut places = Vec::with_capacity(1 + a.points.len());
    places.push(cg);
    for p in &a.points {
        let cg = &places[0];
        let displacement = match &p.amplitudes {
            Some(known) => known.clone(),
            None => p
                .steady_state
                .amplitudes_reusing(&a.steady_state, &cg.displacement),
        };
        let velocity = p
            .steady_state
            .derivative(1)
            .amplitudes_reusing(&velocity, &cg.velocity);
        places.push(PlaceMotion {
            point: Some(p.name.clone()),
            displacement,
            velocity,
        });
    }
    places
}

/// The motion of every place (as [`motions_of`]) of the sum of `parts`, the analyses of the parts
/// of one case (`crate::sweep::analysed_apart`), added at their worst relative phase.
pub fn motions_at_worst_phase(parts: &[Analysis]) -> Vec<PlaceMotion> {
    let mut places: Vec<PlaceMotion> = Vec::new();
    for part in parts {
        let motions = motions_of(part);
        places = if places.is_empty() {
            motions
        } else {
            plus_free_phase(&places, &motions)
        };
    }
    places
}

/// The motions `own` plus `others` place by place, their relative phase free.
pub fn plus_free_phase(own: &[PlaceMotion], others: &[PlaceMotion]) -> Vec<PlaceMotion> {
    own.iter()
        .zip(others)
        .map(|(a, b)| a.plus_free_phase(b))
        .collect()
}

/// The parts of a case's loads whose relative phase is free: the loads of each machine, in the
/// order the loads first name it, then those of no machine (at their own frequencies, with the
/// phases the case gives them); a single [`LoadSelection::All`] when the loads make one part (or
/// none), so that the response is the case's as given.
pub fn parts(loads: &[LoadComponent]) -> Vec<LoadSelection> {
    let mut parts: Vec<LoadSelection> = Vec::new();
    let mut none = false;
    for l in loads {
        let part = LoadSelection::Machine(l.machine);
        none |= l.machine.is_none();
        if l.machine.is_some() && !parts.contains(&part) {
            parts.push(part);
        }
    }
    // Those of no machine last: a machine's part is named first.
    if none {
        parts.push(LoadSelection::Machine(None));
    }
    if parts.len() < 2 {
        return vec![LoadSelection::All];
    }
    parts
}

/// Statistics `own` plus `others`, DOF by DOF, their relative phase free.
pub fn stats_plus_free_phase(
    own: &[AmplitudeStats],
    others: &[AmplitudeStats],
) -> Vec<AmplitudeStats> {
    own.iter()
        .zip(others)
        .map(|(a, b)| a.plus_free_phase(b))
        .collect()
}

/// The statistics `stats` gives of each of `states` (the steady states of a case's parts), added
/// at their worst relative phase.
pub fn stats_at_worst_phase(
    states: &[&SteadyState],
    stats: &dyn Fn(&SteadyState) -> Result<Vec<AmplitudeStats>, SolveError>,
) -> Result<Vec<AmplitudeStats>, SolveError> {
    let mut out: Vec<AmplitudeStats> = Vec::new();
    for ss in states {
        let part = stats(ss)?;
        out = if out.is_empty() {
            part
        } else {
            stats_plus_free_phase(&out, &part)
        };
    }
    Ok(out)
}

/// The parts of `loads` whose relative phase is free ([`parts`]) in words:
/// each machine's name, `loads of no machine`.
pub fn part_names(case: &crate::case::Case, loads: &[LoadComponent]) -> Vec<String> {
    let (machines, _) = crate::speed::machines_of(case);
    parts(loads)
        .into_iter()
        .map(|part| match part {
            LoadSelection::Machine(Some(i)) => machines
                .get(i)
                .map_or_else(|| format!("machine {}", i + 1), |m| m.name.clone()),
            _ => "loads of no machine".to_string(),
        })
        .collect()
}
