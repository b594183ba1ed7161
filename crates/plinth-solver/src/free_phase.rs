//! Machines whose relative phase is free: the response to one machine's loads and to the rest, solved apart and added at their worst relative phase.
//!
//! Two machines on one foundation are not synchronised: at speeds that are not rational
//! multiples of each other the response never repeats, and over time the two parts' phases come
//! arbitrarily close to any pair of values (Kronecker's theorem, docs/theory.md §15.3). The
//! largest value the sum reaches is then the sum of the parts' largest values, and likewise the
//! least: the top of the beat envelope, which a window of the response approaches from below as
//! it grows. A speed sweep asks for it at every speed ([`crate::sweep::speed_sweep`]): each part is
//! periodic on its own (the swept machine's loads at its speed, the others at theirs), so each
//! costs a periodic solve, where the sum needs a window of many beats or a common period of
//! thousands of turns (docs/theory.md §15.4). At speeds that are rational multiples the same
//! sums are the extremes at the worst relative phase, which is what an unsynchronised pair of
//! machines reaches when it drifts.

use crate::analysis::Analysis;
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
    /// The place whose steady state is `ss`, its displacement statistics `known` when computed.
    pub fn of(
        point: Option<&str>,
        ss: &SteadyState,
        known: Option<&Vec<AmplitudeStats>>,
    ) -> PlaceMotion {
        PlaceMotion {
            point: point.map(str::to_string),
            displacement: known.cloned().unwrap_or_else(|| ss.amplitudes()),
            velocity: ss.derivative(1).amplitudes(),
        }
    }

    /// This place's motion plus `other`'s (the same place under the other loads), their relative
    /// phase free ([`AmplitudeStats::plus_free_phase`]).
    pub fn plus_free_phase(&self, other: &PlaceMotion) -> PlaceMotion {
        let add = |a: &[AmplitudeStats], b: &[AmplitudeStats]| {
            a.iter().zip(b).map(|(a, b)| a.plus_free_phase(b)).collect()
        };
        PlaceMotion {
            point: self.point.clone(),
            displacement: add(&self.displacement, &other.displacement),
            velocity: add(&self.velocity, &other.velocity),
        }
    }
}

/// The motion of every place of an analysis: the C.G., then every output point it computed.
pub fn motions_of(a: &Analysis) -> Vec<PlaceMotion> {
    std::iter::once(PlaceMotion::of(
        None,
        &a.steady_state,
        a.amplitudes.as_ref(),
    ))
    .chain(
        a.points
            .iter()
            .map(|p| PlaceMotion::of(Some(&p.name), &p.steady_state, p.amplitudes.as_ref())),
    )
    .collect()
}

/// The motions `own` plus `others` place by place, their relative phase free.
pub fn plus_free_phase(own: &[PlaceMotion], others: &[PlaceMotion]) -> Vec<PlaceMotion> {
    own.iter()
        .zip(others)
        .map(|(a, b)| a.plus_free_phase(b))
        .collect()
}
