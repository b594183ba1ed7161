//! The seed paper's own figures computed again: Fig. 3 (the 3-DOF system of Eq. 14 against time) and Figs. 4a–c and 6a–c (the engine's amplitudes against soil G on the two blocks and on piles), each beside the built-in time integration, as the seed set its curves beside Runge–Kutta.
//!
//! Every curve is the plain analysis of a built-in case ([`crate::presets`]): Fig. 3 is
//! `paper-3dof`'s steady state over its common period; Figs. 4 and 6 are the progressive G sweep
//! the page draws ([`crate::progressive`], the one sweep, [`crate::sweep::sweep`], which
//! `plinth sweep` runs too) of `paper-block-1.5m` and `paper-block-0.3m`, and of `paper-piles`,
//! over the seed's ranges of G. Beside each:
//! * the **time integration** ([`crate::integrate::verify`]), from rest where the transient
//!   decays, else by shooting: for Fig. 3 over the period (Eq. 14 is unstable, so only shooting
//!   reaches its periodic solution); for Figs. 4 and 6 at a few values of G, its amplitudes read
//!   from the integrated history;
//! * for Figs. 4 and 6, the same sweep with the **products of inertia kept**, which the seed
//!   drops and Plinth keeps by default (the presets keep the seed's choice).
//!
//! The computation is long for one frame (about two dozen time integrations), so it runs in
//! steps ([`SeedFiguresRun::step`]: one sweep stage or one integration each) and answers each of
//! the three groups of figures as soon as it is complete.

use crate::analysis::{Analysis, AnalysisOptions};
use crate::assemble::AssembledCase;
use crate::case::path;
use crate::error::SolveError;
use crate::integrate::{verify, IntegratorOptions, VerificationMethod};
use crate::progressive::{ProgressiveSweep, Stage, SweepPlan, SweptPoint};
use crate::signal::AmplitudeStats;
use crate::steady_state::TimeHistory;
use crate::sweep::SHEAR_MODULUS_PATH;
use serde_json::Value;

/// 1 kgf in N (the seed's unit of force; exact by definition).
const KGF_N: f64 = 9.80665;

/// The seed's figures that Plinth computes (Figs. 1, 2 and 5 are drawings of the foundation).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Figure {
    /// Responses of the three-degrees-of-freedom system (Eq. 14) against time.
    Fig3,
    /// Steady-state amplitude of p_o (translation along x) against G, block foundation.
    Fig4a,
    /// θ_y against G, block foundation.
    Fig4b,
    /// θ_z against G, block foundation.
    Fig4c,
    /// p_o against G, pile foundation.
    Fig6a,
    /// θ_y against G, pile foundation.
    Fig6b,
    /// θ_z against G, pile foundation.
    Fig6c,
}

impl Figure {
    /// Every figure, in the seed's order.
    pub const ALL: [Figure; 7] = [
        Figure::Fig3,
        Figure::Fig4a,
        Figure::Fig4b,
        Figure::Fig4c,
        Figure::Fig6a,
        Figure::Fig6b,
        Figure::Fig6c,
    ];

    /// Its number in the seed ("4a").
    pub fn number(self) -> &'static str {
        match self {
            Figure::Fig3 => "3",
            Figure::Fig4a => "4a",
            Figure::Fig4b => "4b",
            Figure::Fig4c => "4c",
            Figure::Fig6a => "6a",
            Figure::Fig6b => "6b",
            Figure::Fig6c => "6c",
        }
    }

    /// The group of cases it is drawn from.
    pub fn group(self) -> Group {
        match self {
            Figure::Fig3 => Group::ThreeDof,
            Figure::Fig4a | Figure::Fig4b | Figure::Fig4c => Group::Block,
            Figure::Fig6a | Figure::Fig6b | Figure::Fig6c => Group::Piles,
        }
    }

    /// The DOF plotted against G (its index among p, q, r, θx, θy, θz); `None` for Fig. 3,
    /// which plots every DOF against time.
    pub fn dof(self) -> Option<usize> {
        match self {
            Figure::Fig3 => None,
            Figure::Fig4a | Figure::Fig6a => Some(0),
            Figure::Fig4b | Figure::Fig6b => Some(4),
            Figure::Fig4c | Figure::Fig6c => Some(5),
        }
    }
}

/// A group of figures computed from the same cases.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    /// Fig. 3: `paper-3dof`.
    ThreeDof,
    /// Figs. 4a–c: the engine on the 1.5 m and the 0.3 m block on soil.
    Block,
    /// Figs. 6a–c: the engine on four piles.
    Piles,
}

impl Group {
    /// Every group, in the order they are computed.
    pub const ALL: [Group; 3] = [Group::ThreeDof, Group::Block, Group::Piles];

    /// The built-in cases it is drawn from (preset names).
    pub fn presets(self) -> &'static [&'static str] {
        match self {
            Group::ThreeDof => &["paper-3dof"],
            Group::Block => &["paper-block-1.5m", "paper-block-0.3m"],
            Group::Piles => &["paper-piles"],
        }
    }

    /// The range of soil G of the figures (Pa): the seed's, 0.1e7–1e7 kgf/m² on soil ("Analysis
    /// of Machine-Foundation-Soil System") and 0.05e7–2e7 kgf/m² on piles (its next section).
    pub fn g_range_pa(self) -> Option<(f64, f64)> {
        match self {
            Group::ThreeDof => None,
            Group::Block => Some((0.1e7 * KGF_N, 1e7 * KGF_N)),
            Group::Piles => Some((0.05e7 * KGF_N, 2e7 * KGF_N)),
        }
    }

    /// The values of G at which the equations are integrated in time (Pa): six across each
    /// range, both ends included (the seed's own integration points cannot be read from its
    /// figures, so these are Plinth's choice).
    pub fn integration_g_pa(self) -> Vec<f64> {
        let in_1e6_kgf: &[f64] = match self {
            Group::ThreeDof => &[],
            Group::Block => &[1.0, 2.0, 4.0, 6.0, 8.0, 10.0],
            Group::Piles => &[0.5, 2.0, 5.0, 10.0, 15.0, 20.0],
        };
        in_1e6_kgf.iter().map(|g| g * 1e6 * KGF_N).collect()
    }
}

/// The integrator's settings for the figures: [`IntegratorOptions::standard`] but a relative
/// tolerance of 1e-8 (the seed's own comparison agreed to 10 %; 1e-8 keeps the integration
/// within about 1e-6 of the Fourier result, far under a pixel, at about a quarter of the steps
/// of the standard 1e-11, DOPRI5's steps growing as tol^(-1/5)), and 1024 samples a period, so
/// that the amplitudes read from the integrated samples are within about 1e-4 of the true
/// extrema (a sample's error at a smooth extremum is about (π f Δt)²/2 of the amplitude of the
/// harmonic f there: see the tests).
pub fn integrator_options() -> IntegratorOptions {
    IntegratorOptions {
        rel_tol: 1e-8,
        abs_tol_fraction: 1e-9,
        compare_points: 1024,
        ..IntegratorOptions::standard()
    }
}

/// Each DOF's amplitude statistics read from the samples of `history` (m or rad): the extremes
/// and their times are those of the samples (not refined between them), the mean and the RMS
/// the samples' (over a period of uniform samples, exact for a trigonometric polynomial of
/// fewer harmonics than half the samples).
pub fn sampled_amplitudes(history: &TimeHistory) -> Vec<AmplitudeStats> {
    let each = history.dof_names.iter().zip(&history.values);
    each.map(|(dof, x)| {
        let (mut lo, mut hi) = (0, 0);
        for (j, v) in x.iter().enumerate() {
            if *v < x[lo] {
                lo = j;
            }
            if *v > x[hi] {
                hi = j;
            }
        }
        let n = x.len().max(1) as f64;
        let (min, max) = (
            x.get(lo).copied().unwrap_or(0.0),
            x.get(hi).copied().unwrap_or(0.0),
        );
        let at = |j: usize| history.t_s.get(j).copied().unwrap_or(0.0);
        AmplitudeStats {
            dof: dof.clone(),
            mean: x.iter().sum::<f64>() / n,
            min,
            max,
            max_abs: min.abs().max(max.abs()),
            half_peak_to_peak: (max - min) / 2.0,
            rms: (x.iter().map(|v| v * v).sum::<f64>() / n).sqrt(),
            t_min_s: at(lo),
            t_max_s: at(hi),
        }
    })
    .collect()
}

/// The time integration at one value of G.
#[derive(Clone, Debug, PartialEq)]
pub struct IntegratedPoint {
    /// Soil G (Pa).
    pub g_pa: f64,
    /// Each DOF's amplitudes from the integrated history, or why it could not be integrated (in
    /// words).
    pub amplitudes: Result<Vec<AmplitudeStats>, String>,
}

/// One case of Figs. 4 or 6 against G.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseCurves {
    /// The built-in case.
    pub preset: &'static str,
    /// The case as the seed sets it (products of inertia neglected), sorted by G.
    pub seed: Vec<SweptPoint>,
    /// The same with the products of inertia kept, sorted by G.
    pub full_tensor: Vec<SweptPoint>,
    /// The time integration of the case as the seed sets it.
    pub integrated: Vec<IntegratedPoint>,
    /// The largest difference between the integrated history and the Fourier steady state over
    /// every integration, relative to each DOF's max |x| (dimensionless).
    pub max_rel_difference: f64,
}

/// Fig. 3: Eq. 14's periodic response.
#[derive(Clone, Debug, PartialEq)]
pub struct TimeFigure {
    /// The Fourier steady state over the common period.
    pub steady: TimeHistory,
    /// The time integration over the same period (shooting for an unstable system).
    pub integrated: Result<TimeHistory, String>,
    /// The integration started on the periodic solution (shooting), not from rest.
    pub shooting: bool,
    /// The largest rate at which free vibrations grow (1/s; positive: unstable), if known.
    pub growth_rate_per_s: Option<f64>,
}

/// One group's figures.
#[derive(Clone, Debug, PartialEq)]
pub enum GroupFigures {
    /// Fig. 3.
    Time(TimeFigure),
    /// Figs. 4 or 6: each case of the group.
    AgainstG(Vec<CaseCurves>),
}

/// Why a figure cannot be computed: a built-in case that does not analyse (a bug).
fn failed(what: impl std::fmt::Display) -> String {
    format!("the built-in case could not be analysed: {what}")
}

/// The built-in case `preset` as a document.
fn preset_doc(preset: &str) -> Result<Value, String> {
    let text = crate::presets::get(preset).ok_or_else(|| failed(preset))?;
    serde_json::from_str(text).map_err(failed)
}

/// The case of `doc` validated and assembled.
fn assembled(doc: &Value) -> Result<AssembledCase, String> {
    crate::assemble::assembled_from_value(doc).map_err(|p| failed(&p[0]))
}

/// The time integration of the case `doc` against its own Fourier steady state.
fn integrate(
    doc: &Value,
    options: &AnalysisOptions,
) -> Result<(Analysis, crate::integrate::Verification), String> {
    let a = assembled(doc)?;
    let analysis =
        crate::analysis::analyze_assembled(&a.assembled, options).map_err(|e| failed(&e))?;
    let v = verify(
        &a.assembled.system,
        &a.assembled.loads,
        &analysis.steady_state,
        &integrator_options(),
    )
    .map_err(|e: SolveError| format!("the time integration failed: {e}"))?;
    Ok((analysis, v))
}

/// Fig. 3, at once (one analysis and one integration).
fn time_figure() -> Result<TimeFigure, String> {
    let doc = preset_doc(Group::ThreeDof.presets()[0])?;
    let mut options = AnalysisOptions::full();
    options.time_history_points = Some(512);
    let (analysis, v) = integrate(&doc, &options)?;
    let steady = analysis
        .time_history
        .clone()
        .ok_or_else(|| failed("no time history"))?;
    Ok(TimeFigure {
        steady,
        shooting: v.method == VerificationMethod::Shooting,
        integrated: Ok(v.integrated),
        growth_rate_per_s: analysis.stability.map(|s| s.growth_rate_per_s),
    })
}

/// What is left to compute of one case against G.
struct CaseRun {
    doc: Value,
    /// The sweep under way: false for the seed's choice, true with the products kept.
    sweep: Option<(bool, ProgressiveSweep)>,
    curves: CaseCurves,
    /// Values of G still to integrate (from the end).
    to_integrate: Vec<f64>,
}

impl CaseRun {
    fn new(preset: &'static str, group: Group) -> Result<CaseRun, String> {
        let doc = preset_doc(preset)?;
        let mut to_integrate = group.integration_g_pa();
        to_integrate.reverse();
        let mut run = CaseRun {
            doc,
            sweep: None,
            curves: CaseCurves {
                preset,
                seed: Vec::new(),
                full_tensor: Vec::new(),
                integrated: Vec::new(),
                max_rel_difference: 0.0,
            },
            to_integrate,
        };
        run.sweep = Some((false, run.sweep_of(false, group)?));
        Ok(run)
    }

    /// The page's progressive sweep of G over the group's range, the products of inertia
    /// `kept` or as the preset sets them (neglected, as the seed).
    fn sweep_of(&self, kept: bool, group: Group) -> Result<ProgressiveSweep, String> {
        let mut doc = self.doc.clone();
        if kept {
            path::set(&mut doc, "neglect_products_of_inertia", Value::Bool(false));
        }
        let range = group.g_range_pa().ok_or_else(|| failed("no range of G"))?;
        let a = assembled(&doc)?;
        ProgressiveSweep::new(doc, Some(a), SHEAR_MODULUS_PATH, SweepPlan::page(range))
            .map_err(failed)
    }

    /// One step: a stage of a sweep, or one integration; whether it completed a part (a sweep,
    /// an integration) and whether the case is complete.
    fn step(&mut self, group: Group) -> Result<(bool, bool), String> {
        if let Some((kept, sweep)) = &mut self.sweep {
            sweep.step(usize::MAX);
            if sweep.stage() == Stage::Done {
                let points = sweep.points().to_vec();
                if *kept {
                    self.curves.full_tensor = points;
                    self.sweep = None;
                } else {
                    self.curves.seed = points;
                    self.sweep = Some((true, self.sweep_of(true, group)?));
                }
                return Ok((true, false));
            }
            return Ok((false, false));
        }
        let Some(g) = self.to_integrate.pop() else {
            return Ok((false, true));
        };
        let mut doc = self.doc.clone();
        path::set(&mut doc, SHEAR_MODULUS_PATH, Value::from(g));
        let amplitudes = integrate(&doc, &AnalysisOptions::sweep_dofs_only()).map(|(_, v)| {
            let d = &mut self.curves.max_rel_difference;
            *d = d.max(v.max_rel_difference);
            sampled_amplitudes(&v.integrated)
        });
        self.curves.integrated.push(IntegratedPoint {
            g_pa: g,
            amplitudes,
        });
        Ok((true, self.to_integrate.is_empty()))
    }
}

/// The seed's figures being computed, one step at a time.
pub struct SeedFiguresRun {
    /// The group under way and its cases (the case under way first).
    group: usize,
    cases: Vec<CaseRun>,
    done: Vec<CaseCurves>,
    /// Every group answered so far, in [`Group::ALL`]'s order.
    answered: Vec<(Group, Result<GroupFigures, String>)>,
    /// Parts complete ([`Self::progress`]).
    completed: usize,
    /// The groups to compute end before this index of [`Group::ALL`].
    end: usize,
}

impl Default for SeedFiguresRun {
    fn default() -> Self {
        Self::new()
    }
}

impl SeedFiguresRun {
    /// Nothing computed yet.
    pub fn new() -> Self {
        Self {
            group: 0,
            cases: Vec::new(),
            done: Vec::new(),
            answered: Vec::new(),
            completed: 0,
            end: Group::ALL.len(),
        }
    }

    /// Only `group` to compute (the command line's `plinth paper`).
    pub fn only(group: Group) -> Self {
        let at = Group::ALL.iter().position(|g| *g == group).unwrap_or(0);
        Self {
            group: at,
            end: at + 1,
            ..Self::new()
        }
    }

    /// Every group is answered.
    pub fn done(&self) -> bool {
        self.group >= self.end
    }

    /// The groups answered so far.
    pub fn answered(&self) -> &[(Group, Result<GroupFigures, String>)] {
        &self.answered
    }

    /// Parts complete and parts in all: Fig. 3, and each sweep and each integration of Figs. 4
    /// and 6 (the bar of the page's progress).
    pub fn progress(&self) -> (usize, usize) {
        let per_case = |g: Group| 2 + g.integration_g_pa().len();
        let planned = 1 + 2 * per_case(Group::Block) + per_case(Group::Piles);
        (self.completed.min(planned), planned)
    }

    /// One step (a sweep stage or one time integration); `true` when it completed a group
    /// (then [`Self::answered`] has one more).
    pub fn step(&mut self) -> bool {
        let Some(&group) = Group::ALL.get(self.group).filter(|_| !self.done()) else {
            return false;
        };
        if group == Group::ThreeDof {
            self.completed += 1;
            self.answer(group, time_figure().map(GroupFigures::Time));
            return true;
        }
        if self.cases.is_empty() && self.done.is_empty() {
            let cases: Result<Vec<CaseRun>, String> = group
                .presets()
                .iter()
                .map(|p| CaseRun::new(p, group))
                .collect();
            match cases {
                Ok(c) => self.cases = c,
                Err(why) => {
                    self.answer(group, Err(why));
                    return true;
                }
            }
        }
        let Some(case) = self.cases.first_mut() else {
            return false;
        };
        let step = case.step(group);
        if let Ok((true, _)) = step {
            self.completed += 1;
        }
        match step {
            Ok((_, false)) => false,
            Ok((_, true)) => {
                let case = self.cases.remove(0);
                self.done.push(case.curves);
                if !self.cases.is_empty() {
                    return false;
                }
                let curves = std::mem::take(&mut self.done);
                self.answer(group, Ok(GroupFigures::AgainstG(curves)));
                true
            }
            Err(why) => {
                self.cases.clear();
                self.done.clear();
                self.answer(group, Err(why));
                true
            }
        }
    }

    fn answer(&mut self, group: Group, figures: Result<GroupFigures, String>) {
        self.answered.push((group, figures));
        self.group += 1;
    }

    /// Compute everything that is left.
    pub fn finish(&mut self) -> &[(Group, Result<GroupFigures, String>)] {
        while !self.done() {
            self.step();
        }
        &self.answered
    }
}
