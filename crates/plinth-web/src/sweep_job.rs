//! The page's sweeps as a job for the worker thread or for the main thread's idle time: the request the page sends, the replies it gets, and the run that turns one into the other.
//!
//! The same [`SweepRun`] runs on both (one crate, one code path): the worker steps it between
//! its messages, the fallback between frames. Requests and replies cross between the threads
//! packed ([`SweepRequest::pack`], [`SweepReply::pack`]: a list of numbers and one of texts,
//! `Packed::to_js`; read by serde-wasm-bindgen as typed values they cost the page 7.5 KB
//! gzipped, BENCHMARKS.md); the case crosses as its JSON text, the case file itself.
//! One request asks for every sweep the page shows, each named by a [`SweepKey`]; which sweeps
//! a case has and how each is swept is [`sweep_orders`], read from the case itself on either
//! thread (only the keys cross, not the orders: typed orders cost the page about 3 KB gzipped). They are computed stage by stage across all of them (every coarse
//! grid first), so each chart gets its first curve early.

use crate::packed::{Packed, Reader};
use crate::state::Sweep;
use crate::study::{StudyKey, StudyRun};
use plinth_solver::assemble::assembled_from_value;
use plinth_solver::case::path;
use plinth_solver::progressive::{PlaceAmplitudes, ProgressiveSweep, Stage, SweepPlan};
use plinth_solver::signal::AmplitudeStats;
use plinth_solver::sweep::SHEAR_MODULUS_PATH;
use serde_json::Value;

/// Which of the page's sweeps an order asks for and an answer carries (each is drawn by its own
/// chart or curve).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SweepKey {
    /// Amplitudes against the soil's G, the case as it is (seed Figs. 4 and 6).
    ShearModulus,
    /// Amplitudes against the first machine's speed, 0.1× to 1.5× its running speed (issue 15).
    Speed,
}

impl SweepKey {
    /// Every key, in the order of their numbers when packed.
    pub const ALL: [SweepKey; 2] = [SweepKey::ShearModulus, SweepKey::Speed];
}

/// The index of `item` in `all`, as a packed number (0 when absent, which no caller passes).
fn index_of<T: PartialEq>(all: &[T], item: &T) -> f64 {
    all.iter().position(|x| x == item).unwrap_or(0) as f64
}

/// The item of `all` at the packed number `n`.
fn item_at<T: Copy>(all: &[T], n: f64) -> Option<T> {
    (n >= 0.0).then(|| all.get(n as usize).copied()).flatten()
}

/// The stages in the order of their numbers when packed.
const STAGES: [Stage; 4] = [Stage::Coarse, Stage::Uniform, Stage::Peaks, Stage::Done];

/// A value per sweep of the page. A handful of keys: a list, not a map (a `BTreeMap`'s code for
/// new key and value types costs the page about 4 KB gzipped).
#[derive(Clone, Debug, PartialEq)]
pub struct PerSweep<T>(Vec<(SweepKey, T)>);

impl<T> Default for PerSweep<T> {
    fn default() -> Self {
        Self(Vec::new())
    }
}

impl<T> PerSweep<T> {
    /// The value of `key`.
    pub fn get(&self, key: SweepKey) -> Option<&T> {
        self.0.iter().find(|(k, _)| *k == key).map(|(_, v)| v)
    }

    /// Set the value of `key`.
    pub fn insert(&mut self, key: SweepKey, value: T) {
        match self.0.iter_mut().find(|(k, _)| *k == key) {
            Some(slot) => slot.1 = value,
            None => self.0.push((key, value)),
        }
    }

    /// Keep only the keys `keep` says.
    pub fn retain(&mut self, mut keep: impl FnMut(SweepKey) -> bool) {
        self.0.retain(|(k, _)| keep(*k));
    }

    /// Every key and its value, in the order they came.
    pub fn iter(&self) -> impl Iterator<Item = (SweepKey, &T)> {
        self.0.iter().map(|(k, v)| (*k, v))
    }
}

/// One sweep to compute: the field swept, over which values, in the case changed by `overrides`
/// first (e.g. another soil model).
#[derive(Clone, Debug, PartialEq)]
pub struct SweepOrder {
    /// What it is drawn as.
    pub key: SweepKey,
    /// The dotted path of the numeric field swept.
    pub path: String,
    /// The values: a range, its uniform grid and the peaks' refinement.
    pub plan: SweepPlan,
    /// Fields set in the case before sweeping: (dotted path, value).
    pub overrides: Vec<(String, Value)>,
}

impl SweepOrder {
    /// The sweep of the field at `path` over `plan`'s range, the case as it is.
    pub fn new(key: SweepKey, path: &str, plan: SweepPlan) -> Self {
        Self {
            key,
            path: path.to_string(),
            plan,
            overrides: Vec::new(),
        }
    }
}

impl SweepOrder {
    /// The sweep of the case `doc` this order asks for, ready to step; or why not, in words.
    pub fn start(self, doc: &Value) -> Result<ProgressiveSweep, String> {
        let mut doc = doc.clone();
        for (field, value) in self.overrides {
            if !path::set(&mut doc, &field, value) {
                return Err(format!("the case has no field {field} to set"));
            }
        }
        // A case that is not valid as a whole may still be at some values (the plain way).
        let assembled = assembled_from_value(&doc).ok();
        ProgressiveSweep::new(doc, assembled, &self.path, self.plan).map_err(|e| e.to_string())
    }
}

/// Every sweep the page shows for the case `doc`, the soil's G swept over `range_pa`: the G
/// sweep where the case has soil, the speed sweep where it has a machine (the first).
pub fn sweep_orders(doc: &Value, range_pa: (f64, f64)) -> Vec<SweepOrder> {
    let mut orders = Vec::new();
    if path::get(doc, SHEAR_MODULUS_PATH).is_some_and(Value::is_number) {
        orders.push(SweepOrder::new(
            SweepKey::ShearModulus,
            SHEAR_MODULUS_PATH,
            SweepPlan::page(range_pa),
        ));
    }
    let speed = plinth_solver::speed::machine_path(0);
    if let Some(rpm) = path::get(doc, &speed)
        .and_then(Value::as_f64)
        .filter(|r| *r > 0.0)
    {
        let (a, b) = plinth_solver::speed::DEFAULT_RANGE;
        let mut plan = SweepPlan::page((a * rpm, b * rpm));
        // At least the speeds asked for; the peaks' refinement adds points near the resonances.
        plan.uniform_points = plinth_solver::speed::DEFAULT_SPEEDS + 1;
        // The C.G. and every output point, displacement and velocity (issue 15).
        plan.places = true;
        orders.push(SweepOrder::new(SweepKey::Speed, &speed, plan));
    }
    orders
}

/// What the page asks for: the sweeps of one revision of the case, or nothing (older work is
/// dropped either way).
#[derive(Clone, Debug, PartialEq)]
pub struct SweepRequest {
    /// The page's count of sweep requests; a reply names the one it answers.
    pub revision: u64,
    /// The case's JSON text, valid when sent; `None`: nothing to compute (the case has a
    /// problem, or nothing to sweep).
    pub case: Option<String>,
    /// The range of soil G swept (Pa).
    pub range_pa: (f64, f64),
    /// The sweeps to compute, of the case's [`sweep_orders`].
    pub keys: Vec<SweepKey>,
    /// The studies to compute for the case as it is (`crate::study`), between the sweeps'
    /// stages.
    pub studies: Vec<StudyKey>,
}

/// What comes back.
#[derive(Clone, Debug, PartialEq)]
pub enum SweepReply {
    /// Values solved so far, of values planned so far, over all the request's sweeps.
    Progress {
        /// The request answered.
        revision: u64,
        /// Values solved.
        solved: usize,
        /// Values planned (grows while the peaks are refined).
        planned: usize,
        /// Parts of the studies done, and in all (an analysis, a sweep, a time integration).
        parts: (usize, usize),
    },
    /// One sweep so far: after its coarse grid, after its uniform grid, and complete.
    Answer {
        /// The request answered.
        revision: u64,
        /// The sweep answered.
        key: SweepKey,
        /// The stage of that sweep just completed.
        stage: Stage,
        /// That sweep is complete.
        finished: bool,
        /// Nothing more will come for this request (every sweep is complete).
        complete: bool,
        /// The points so far (none: no value could be solved), packed ([`Sweep::unpack`]).
        sweep: Packed,
    },
    /// A study, complete.
    Studied {
        /// The request answered.
        revision: u64,
        /// Which study.
        key: StudyKey,
        /// Its answer, packed ([`crate::study::Study::unpack`]).
        study: Packed,
        /// Nothing more will come for this request.
        complete: bool,
    },
    /// The request could not be run (a bug: the page sends only valid cases).
    Failed {
        /// The request answered.
        revision: u64,
        /// Why, in words.
        message: String,
    },
}

impl SweepReply {
    /// The request this answers.
    pub fn revision(&self) -> u64 {
        match self {
            SweepReply::Progress { revision, .. }
            | SweepReply::Answer { revision, .. }
            | SweepReply::Studied { revision, .. }
            | SweepReply::Failed { revision, .. } => *revision,
        }
    }
}

impl SweepRequest {
    /// The request as it crosses to the worker ([`SweepRequest::unpack`] reads it back).
    pub fn pack(&self) -> Packed {
        let mut n = vec![self.revision as f64, self.range_pa.0, self.range_pa.1];
        n.push(self.keys.len() as f64);
        n.extend(self.keys.iter().map(|k| index_of(&SweepKey::ALL, k)));
        n.push(self.studies.len() as f64);
        n.extend(self.studies.iter().map(|k| index_of(&StudyKey::ALL, k)));
        Packed {
            numbers: n,
            texts: self.case.iter().cloned().collect(),
        }
    }

    /// The request back from what [`SweepRequest::pack`] wrote; `None` for lists of another
    /// shape.
    pub fn unpack(packed: Packed) -> Option<SweepRequest> {
        let has_case = !packed.texts.is_empty();
        let mut u = Reader::new(packed);
        let revision = u.number() as u64;
        let range_pa = (u.number(), u.number());
        let keys = (0..u.count()?).map(|_| item_at(&SweepKey::ALL, u.number()));
        let keys = keys.collect::<Option<Vec<_>>>()?;
        let studies = (0..u.count()?).map(|_| item_at(&StudyKey::ALL, u.number()));
        let studies = studies.collect::<Option<Vec<_>>>()?;
        let case = has_case.then(|| u.text());
        u.finish(SweepRequest {
            revision,
            case,
            range_pa,
            keys,
            studies,
        })
    }
}

impl SweepReply {
    /// The reply as it crosses to the page ([`SweepReply::unpack`] reads it back): a tag and
    /// the reply's own numbers, then those of the sweep or the study it carries.
    pub fn pack(&self) -> Packed {
        let flag = |b: bool| f64::from(u8::from(b));
        let (mut n, inner, texts) = match self {
            SweepReply::Progress {
                revision,
                solved,
                planned,
                parts,
            } => (
                vec![
                    0.0,
                    *revision as f64,
                    *solved as f64,
                    *planned as f64,
                    parts.0 as f64,
                    parts.1 as f64,
                ],
                None,
                Vec::new(),
            ),
            SweepReply::Answer {
                revision,
                key,
                stage,
                finished,
                complete,
                sweep,
            } => (
                vec![
                    1.0,
                    *revision as f64,
                    index_of(&SweepKey::ALL, key),
                    index_of(&STAGES, stage),
                    flag(*finished),
                    flag(*complete),
                ],
                Some(sweep),
                Vec::new(),
            ),
            SweepReply::Studied {
                revision,
                key,
                study,
                complete,
            } => (
                vec![
                    2.0,
                    *revision as f64,
                    index_of(&StudyKey::ALL, key),
                    flag(*complete),
                ],
                Some(study),
                Vec::new(),
            ),
            SweepReply::Failed { revision, message } => {
                (vec![3.0, *revision as f64], None, vec![message.clone()])
            }
        };
        let mut texts = texts;
        if let Some(inner) = inner {
            n.extend(&inner.numbers);
            texts.extend(inner.texts.iter().cloned());
        }
        Packed { numbers: n, texts }
    }

    /// The reply back from what [`SweepReply::pack`] wrote; `None` for lists of another shape.
    pub fn unpack(mut packed: Packed) -> Option<SweepReply> {
        let head = |n: usize, p: &mut Packed| -> Option<Vec<f64>> {
            (p.numbers.len() >= n).then(|| p.numbers.drain(..n).collect())
        };
        let tag = *packed.numbers.first()?;
        let yes = |x: f64| x > 0.5;
        Some(match tag as i64 {
            0 => {
                let h = head(6, &mut packed)?;
                if !packed.numbers.is_empty() || !packed.texts.is_empty() {
                    return None;
                }
                SweepReply::Progress {
                    revision: h[1] as u64,
                    solved: h[2] as usize,
                    planned: h[3] as usize,
                    parts: (h[4] as usize, h[5] as usize),
                }
            }
            1 => {
                let h = head(6, &mut packed)?;
                SweepReply::Answer {
                    revision: h[1] as u64,
                    key: item_at(&SweepKey::ALL, h[2])?,
                    stage: item_at(&STAGES, h[3])?,
                    finished: yes(h[4]),
                    complete: yes(h[5]),
                    sweep: packed,
                }
            }
            2 => {
                let h = head(4, &mut packed)?;
                SweepReply::Studied {
                    revision: h[1] as u64,
                    key: item_at(&StudyKey::ALL, h[2])?,
                    complete: yes(h[3]),
                    study: packed,
                }
            }
            3 => {
                let h = head(2, &mut packed)?;
                let mut texts = packed.texts.into_iter();
                let message = texts.next()?;
                if !packed.numbers.is_empty() || texts.next().is_some() {
                    return None;
                }
                SweepReply::Failed {
                    revision: h[1] as u64,
                    message,
                }
            }
            _ => return None,
        })
    }
}

/// One request being computed.
pub struct SweepRun {
    revision: u64,
    sweeps: Vec<(SweepKey, ProgressiveSweep)>,
    studies: Vec<StudyRun>,
}

impl SweepRun {
    /// Start on `request`; `Ok(None)` when it asks for nothing.
    pub fn start(request: &SweepRequest) -> Result<Option<SweepRun>, SweepReply> {
        let Some(text) = &request.case else {
            return Ok(None);
        };
        let failed = |message: String| SweepReply::Failed {
            revision: request.revision,
            message,
        };
        let doc: Value = serde_json::from_str(text).map_err(|e| failed(e.to_string()))?;
        let orders = sweep_orders(&doc, request.range_pa);
        let run = Self::start_orders(
            request.revision,
            &doc,
            orders.into_iter().filter(|o| request.keys.contains(&o.key)),
        )?;
        if request.studies.is_empty() {
            return Ok(run);
        }
        let mut run = run.unwrap_or(SweepRun {
            revision: request.revision,
            sweeps: Vec::new(),
            studies: Vec::new(),
        });
        for &key in &request.studies {
            run.studies
                .push(StudyRun::start(key, &doc, request.range_pa));
        }
        Ok(Some(run))
    }

    /// Start on `orders` of the case `doc`; `Ok(None)` when there are none.
    pub fn start_orders(
        revision: u64,
        doc: &Value,
        orders: impl Iterator<Item = SweepOrder>,
    ) -> Result<Option<SweepRun>, SweepReply> {
        let mut sweeps = Vec::new();
        for order in orders {
            let key = order.key;
            let sweep = order
                .start(doc)
                .map_err(|message| SweepReply::Failed { revision, message })?;
            sweeps.push((key, sweep));
        }
        if sweeps.is_empty() {
            return Ok(None);
        }
        Ok(Some(SweepRun {
            revision,
            sweeps,
            studies: Vec::new(),
        }))
    }

    /// The request this runs.
    pub fn revision(&self) -> u64 {
        self.revision
    }

    /// Nothing is left to compute.
    pub fn done(&self) -> bool {
        self.sweeps.iter().all(|(_, s)| s.stage() == Stage::Done)
            && self.studies.iter().all(StudyRun::done)
    }

    /// Solve at most `points` more values of the least advanced sweep (the first such in the
    /// request's order); the reply to send: that sweep when a stage that changes its picture
    /// ends (the coarse grid, the uniform grid, the last), else the progress. Once every sweep
    /// has its uniform grid, the studies come before the peaks' refinement: one analysis of the
    /// first study not done, and its answer once complete.
    pub fn step(&mut self, points: usize) -> SweepReply {
        let least = (0..self.sweeps.len()).min_by_key(|&i| self.sweeps[i].1.stage());
        let refining = least.is_none_or(|i| self.sweeps[i].1.stage() >= Stage::Peaks);
        // The studies' tables first, then the soil models' long G sweeps.
        let next = (self.studies.iter().position(|s| !s.done() && !s.sweeping()))
            .or_else(|| self.studies.iter().position(|s| !s.done()));
        if let Some(study) = next.filter(|_| refining).map(|i| &mut self.studies[i]) {
            return match study.step() {
                Some(packed) => SweepReply::Studied {
                    revision: self.revision,
                    key: study.key(),
                    study: packed,
                    complete: self.done(),
                },
                None => self.progress(),
            };
        }
        let Some(index) = least else {
            return self.progress();
        };
        let finished = self.sweeps[index].1.step(points);
        let own_done = self.sweeps[index].1.stage() == Stage::Done;
        match finished {
            Some(stage) if stage != Stage::Peaks || own_done => SweepReply::Answer {
                revision: self.revision,
                key: self.sweeps[index].0,
                stage,
                finished: own_done,
                complete: self.done(),
                sweep: snapshot(&self.sweeps[index].1).pack(),
            },
            _ => self.progress(),
        }
    }

    fn progress(&self) -> SweepReply {
        let (solved, planned) = self.sweeps.iter().fold((0, 0), |(a, b), (_, s)| {
            let (x, y) = s.progress();
            (a + x, b + y)
        });
        SweepReply::Progress {
            revision: self.revision,
            solved,
            planned,
            parts: self.studies.iter().fold((0, 0), |(a, b), s| {
                let (x, y) = s.progress();
                (a + x, b + y)
            }),
        }
    }

    /// Take over from `older` (the request this one replaces, under way or done) what does not
    /// depend on the edit: the seed's figures; the other soil models' G sweeps when the case
    /// changed only in its G (`StudyRun::carry_over`).
    pub fn carry_over(&mut self, older: SweepRun) {
        for old in older.studies {
            if let Some(s) = self.studies.iter_mut().find(|s| s.key() == old.key()) {
                s.carry_over(old);
            }
        }
    }

    /// Compute for about `budget_ms` by `clock` (ms), in batches sized by the time a point has
    /// taken so far (one point first, at most 32); the replies to post: every answer, and the
    /// progress at the end. A batch is never split, so one point that takes longer than the
    /// budget still completes (the worker then looks for newer requests after it).
    pub fn run_for(&mut self, budget_ms: f64, clock: &mut dyn FnMut() -> f64) -> Vec<SweepReply> {
        let start = clock();
        let mut replies = Vec::new();
        let mut progress = None;
        let mut batch = 1;
        while !self.done() {
            let t0 = clock();
            match self.step(batch) {
                answer @ (SweepReply::Answer { .. } | SweepReply::Studied { .. }) => {
                    progress = None;
                    replies.push(answer);
                }
                other => progress = Some(other),
            }
            let now = clock();
            let left = budget_ms - (now - start);
            if left <= 0.0 {
                break;
            }
            let per_point = (now - t0) / batch as f64;
            batch = if per_point > 0.0 {
                ((left / per_point) as usize).clamp(1, 32)
            } else {
                32
            };
        }
        replies.extend(progress);
        replies
    }

    /// Run `request` to the end at once: its replies in order (native tests and benchmarks; the
    /// page never blocks on a whole sweep).
    pub fn replies(request: &SweepRequest) -> Vec<SweepReply> {
        Self::replies_of(SweepRun::start(request))
    }

    /// Run what [`Self::start`] or [`Self::start_orders`] started to the end at once.
    pub fn replies_of(started: Result<Option<SweepRun>, SweepReply>) -> Vec<SweepReply> {
        match started {
            Err(reply) => vec![reply],
            Ok(None) => Vec::new(),
            Ok(Some(mut run)) => {
                let mut replies = Vec::new();
                while !run.done() {
                    replies.push(run.step(usize::MAX));
                }
                replies
            }
        }
    }
}

impl Sweep {
    /// The sweep as it crosses to the page ([`Sweep::unpack`] reads it back): the count of
    /// values, the values; per value the count of DOFs, each DOF's name and its eight statistics,
    /// then the count of places, each with its count of DOFs and their three amplitudes.
    pub fn pack(&self) -> Packed {
        let mut p = Packed::default();
        self.pack_into(&mut p.numbers, &mut p.texts);
        p
    }

    /// [`Sweep::pack`] onto the end of `n` and `t` (a sweep inside a larger result).
    pub fn pack_into(&self, n: &mut Vec<f64>, t: &mut Vec<String>) {
        n.push(self.values.len() as f64);
        n.extend(&self.values);
        for (i, _) in self.values.iter().enumerate() {
            let stats = self.stats.get(i).map(Vec::as_slice).unwrap_or_default();
            n.push(stats.len() as f64);
            for s in stats {
                t.push(s.dof.clone());
                n.extend([
                    s.mean,
                    s.min,
                    s.max,
                    s.max_abs,
                    s.half_peak_to_peak,
                    s.rms,
                    s.t_min_s,
                    s.t_max_s,
                ]);
            }
            let places = self.places.get(i).map(Vec::as_slice).unwrap_or_default();
            n.push(places.len() as f64);
            for p in places {
                n.push(p.half_peak_to_peak.len() as f64);
                for k in 0..p.half_peak_to_peak.len() {
                    let at = |v: &[f64]| v.get(k).copied().unwrap_or(f64::NAN);
                    n.extend([
                        p.half_peak_to_peak[k],
                        at(&p.max_abs),
                        at(&p.velocity_max_abs),
                    ]);
                }
            }
        }
    }

    /// The sweep back from what [`Sweep::pack`] wrote; `None` for lists of another shape.
    pub fn unpack(packed: Packed) -> Option<Sweep> {
        let mut reader = Reader::new(packed);
        let sweep = Sweep::unpack_from(&mut reader);
        reader.finish(sweep)
    }

    /// A sweep read from `u`, as [`Sweep::pack_into`] wrote it (`u` notes lists cut short).
    pub fn unpack_from(u: &mut Reader) -> Sweep {
        let count = u.count().unwrap_or(0);
        let values: Vec<f64> = (0..count).map(|_| u.number()).collect();
        let mut stats = Vec::with_capacity(count);
        let mut places = Vec::with_capacity(count);
        let mut any_places = false;
        for _ in 0..count {
            let dofs = (0..u.count().unwrap_or(0))
                .map(|_| AmplitudeStats {
                    dof: u.text(),
                    mean: u.number(),
                    min: u.number(),
                    max: u.number(),
                    max_abs: u.number(),
                    half_peak_to_peak: u.number(),
                    rms: u.number(),
                    t_min_s: u.number(),
                    t_max_s: u.number(),
                })
                .collect();
            stats.push(dofs);
            let here: Vec<PlaceAmplitudes> = (0..u.count().unwrap_or(0))
                .map(|_| {
                    let k = u.count().unwrap_or(0);
                    let mut p = PlaceAmplitudes {
                        half_peak_to_peak: Vec::with_capacity(k),
                        max_abs: Vec::with_capacity(k),
                        velocity_max_abs: Vec::with_capacity(k),
                    };
                    for _ in 0..k {
                        p.half_peak_to_peak.push(u.number());
                        p.max_abs.push(u.number());
                        p.velocity_max_abs.push(u.number());
                    }
                    p
                })
                .collect();
            any_places |= !here.is_empty();
            places.push(here);
        }
        // A sweep without places has none at any value (as the solver's).
        if !any_places {
            places.clear();
        }
        Sweep {
            values,
            stats,
            places,
        }
    }

    /// The sweep of the solved `points`.
    pub fn of_points(points: &[plinth_solver::progressive::SweptPoint]) -> Sweep {
        let mut places: Vec<_> = points.iter().map(|p| p.places.clone()).collect();
        // A sweep without places has none at any value (as it comes back from its packing).
        if places.iter().all(Vec::is_empty) {
            places.clear();
        }
        Sweep {
            values: points.iter().map(|p| p.value).collect(),
            stats: points.iter().map(|p| p.amplitudes.clone()).collect(),
            places,
        }
    }
}

/// The points of `sweep` so far.
fn snapshot(sweep: &ProgressiveSweep) -> Sweep {
    Sweep::of_points(sweep.points())
}

#[cfg(test)]
mod tests;
