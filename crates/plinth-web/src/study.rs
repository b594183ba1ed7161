//! The page's studies of the case as it is (the soil models side by side, the assumption explorer) as jobs for the worker thread: what comes back, and the run that makes it one analysis at a time.
//!
//! A study is a handful of whole analyses of the case edited (four soil models; one per modelling
//! choice), too many for an edit on the main thread (BENCHMARKS.md): it is asked for in the
//! sweeps' request ([`crate::sweep_job::SweepRequest::studies`]) once the user opens it, and
//! computed again for every revision of the case while it is open, between the sweeps' stages,
//! one analysis per step, so a newer edit abandons it between two analyses. What crosses back
//! is [`Study`]: the numbers the page shows, not the solver's analyses.

use crate::packed::{Packed, Reader};
use crate::paper::Paper;
use plinth_solver::analysis::Analysis;
use plinth_solver::block::SoilModel;
use plinth_solver::compare::soil_model_row;
use plinth_solver::explore::{self, ExploreOptions, Row, Variant};
use plinth_solver::seed_figures::SeedFiguresRun;
use plinth_solver::signal::AmplitudeStats;
use plinth_solver::sweep::PointFailure;
use serde_json::Value;

/// Which study.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StudyKey {
    /// The block case under every soil model (`plinth_solver::compare`).
    SoilModels,
    /// Each modelling choice switched on its own (`plinth_solver::explore`).
    Assumptions,
    /// The seed's figures (`plinth_solver::seed_figures`): of the built-in cases, the same for
    /// every revision.
    Paper,
}

impl StudyKey {
    /// Every study, in the order of their numbers when packed.
    pub const ALL: [StudyKey; 3] = [StudyKey::SoilModels, StudyKey::Assumptions, StudyKey::Paper];
}

/// Each DOF's name, half peak-to-peak and max |x| (m or rad) at one place.
pub type DofAmplitudes = Vec<(String, f64, f64)>;

/// One soil model's row of the comparison.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelSummary {
    /// The model.
    pub model: SoilModel,
    /// Its natural frequencies, lowest first (Hz); `None`: the case cannot be solved with it.
    pub frequencies_hz: Option<Vec<f64>>,
    /// Every output point (the combined C.G. first): its name, and each DOF's name, half
    /// peak-to-peak and max |x| (m or rad).
    pub points: Vec<(String, DofAmplitudes)>,
}

/// One choice of the explorer, switched.
#[derive(Clone, Debug, PartialEq)]
pub struct ExploredRow {
    /// The choice, in words.
    pub title: String,
    /// As the case sets it.
    pub as_set: String,
    /// What it is switched to.
    pub switched: String,
    /// What it changes, or why the switched case cannot be solved (in words).
    pub effects: Result<Effects, String>,
}

/// What one switched choice changes, in per cent of the case as set (`None`: not defined, the
/// case as set hardly moves there).
#[derive(Clone, Debug, PartialEq)]
pub struct Effects {
    /// Each DOF's half peak-to-peak amplitude.
    pub half_peak_to_peak: Vec<Option<f64>>,
    /// Each DOF's max |x|.
    pub max_abs: Vec<Option<f64>>,
    /// Each natural frequency, lowest first.
    pub frequencies: Vec<Option<f64>>,
    /// Free vibrations decay (`None`: not known).
    pub stable: Option<bool>,
}

/// The explorer's answer: the DOFs, and a row per choice, the largest effect first.
#[derive(Clone, Debug, PartialEq)]
pub struct Explored {
    /// The DOFs of the amplitudes.
    pub dofs: Vec<String>,
    /// The rows.
    pub rows: Vec<ExploredRow>,
}

/// A study's answer.
#[derive(Clone, Debug, PartialEq)]
pub enum Study {
    /// A row per soil model, in the page's order ([`SoilModel::ALL`]); empty for a case that is
    /// not a block on soil.
    SoilModels(Vec<ModelSummary>),
    /// The explorer, or why the case as set cannot be explored (in words).
    Assumptions(Result<Explored, String>),
    /// The seed's figures computed so far.
    Paper(Paper),
}

impl Study {
    /// Which study this answers.
    pub fn key(&self) -> StudyKey {
        match self {
            Study::SoilModels(_) => StudyKey::SoilModels,
            Study::Assumptions(_) => StudyKey::Assumptions,
            Study::Paper(_) => StudyKey::Paper,
        }
    }
}

/// Each DOF's name, half peak-to-peak and max |x|.
fn dof_amplitudes(stats: Option<&[AmplitudeStats]>) -> DofAmplitudes {
    let each = stats.unwrap_or_default().iter();
    each.map(|s| (s.dof.clone(), s.half_peak_to_peak, s.max_abs))
        .collect()
}

impl Study {
    /// The study as it crosses to the page ([`Study::unpack`] reads it back).
    pub fn pack(&self) -> Packed {
        let mut n: Vec<f64> = Vec::new();
        let mut t: Vec<String> = Vec::new();
        let maybe = |x: &Option<f64>| x.unwrap_or(f64::NAN);
        match self {
            Study::SoilModels(rows) => {
                n.push(rows.len() as f64);
                for r in rows {
                    let model = SoilModel::ALL.iter().position(|m| *m == r.model);
                    n.push(model.unwrap_or(0) as f64);
                    match &r.frequencies_hz {
                        Some(f) => {
                            n.push(f.len() as f64);
                            n.extend(f);
                        }
                        None => n.push(-1.0),
                    }
                    n.push(r.points.len() as f64);
                    for (name, dofs) in &r.points {
                        t.push(name.clone());
                        n.push(dofs.len() as f64);
                        for (dof, half, max) in dofs {
                            t.push(dof.clone());
                            n.extend([*half, *max]);
                        }
                    }
                }
            }
            Study::Paper(p) => p.pack_into(&mut n, &mut t),
            Study::Assumptions(Err(why)) => {
                n.push(-1.0);
                t.push(why.clone());
            }
            Study::Assumptions(Ok(e)) => {
                n.extend([e.dofs.len() as f64, e.rows.len() as f64]);
                t.extend(e.dofs.iter().cloned());
                for r in &e.rows {
                    t.extend([r.title.clone(), r.as_set.clone(), r.switched.clone()]);
                    match &r.effects {
                        Err(why) => {
                            n.push(-1.0);
                            t.push(why.clone());
                        }
                        Ok(fx) => {
                            let stable = fx.stable.map_or(-2.0, |s| f64::from(u8::from(s)));
                            n.extend([fx.frequencies.len() as f64, stable]);
                            for (h, m) in fx.half_peak_to_peak.iter().zip(&fx.max_abs) {
                                n.extend([maybe(h), maybe(m)]);
                            }
                            n.extend(fx.frequencies.iter().map(maybe));
                        }
                    }
                }
            }
        }
        Packed {
            numbers: n,
            texts: t,
        }
    }

    /// The study `key` back from what [`Study::pack`] wrote; `None` for lists of another shape.
    pub fn unpack(key: StudyKey, packed: Packed) -> Option<Study> {
        let mut reader = Reader::new(packed);
        let u = &mut reader;
        let study = match key {
            StudyKey::SoilModels => {
                let mut rows = Vec::new();
                for _ in 0..u.count().unwrap_or(0) {
                    let m = u.number();
                    let model = (m >= 0.0)
                        .then(|| SoilModel::ALL.get(m as usize))
                        .flatten()
                        .copied();
                    if model.is_none() {
                        u.refuse();
                    }
                    let frequencies_hz = u.count().map(|k| (0..k).map(|_| u.number()).collect());
                    let mut points = Vec::new();
                    for _ in 0..u.count().unwrap_or(0) {
                        let name = u.text();
                        let dofs = (0..u.count().unwrap_or(0))
                            .map(|_| (u.text(), u.number(), u.number()))
                            .collect();
                        points.push((name, dofs));
                    }
                    rows.push(ModelSummary {
                        model: model.unwrap_or_default(),
                        frequencies_hz,
                        points,
                    });
                }
                Study::SoilModels(rows)
            }
            StudyKey::Assumptions => match u.count() {
                None => Study::Assumptions(Err(u.text())),
                Some(n_dofs) => {
                    let n_rows = u.count().unwrap_or(0);
                    let dofs = (0..n_dofs).map(|_| u.text()).collect();
                    let mut rows = Vec::new();
                    for _ in 0..n_rows {
                        let (title, as_set, switched) = (u.text(), u.text(), u.text());
                        let effects = match u.count() {
                            None => Err(u.text()),
                            Some(n_freq) => {
                                let stable = match u.number() {
                                    s if s < -1.0 => None,
                                    s => Some(s > 0.5),
                                };
                                let (mut half, mut max) = (Vec::new(), Vec::new());
                                for _ in 0..n_dofs {
                                    half.push(u.maybe());
                                    max.push(u.maybe());
                                }
                                Ok(Effects {
                                    half_peak_to_peak: half,
                                    max_abs: max,
                                    frequencies: (0..n_freq).map(|_| u.maybe()).collect(),
                                    stable,
                                })
                            }
                        };
                        rows.push(ExploredRow {
                            title,
                            as_set,
                            switched,
                            effects,
                        });
                    }
                    Study::Assumptions(Ok(Explored { dofs, rows }))
                }
            },
            StudyKey::Paper => Study::Paper(Paper::unpack(u)),
        };
        // Every number and text read, none missing: lists of another shape are not this study.
        reader.finish(study)
    }
}
/// Why an analysis has no result, in words.
pub fn failure(f: &PointFailure) -> String {
    match f {
        PointFailure::Invalid(p) => match p.first() {
            Some(p) => format!("not allowed here: {p}"),
            None => "not allowed here".into(),
        },
        PointFailure::Solve(e) => format!("cannot be solved: {e}"),
    }
}

/// The page's row of a solver's explorer row.
fn explored_row(row: &Row) -> ExploredRow {
    let percents = |c: &[explore::Change]| c.iter().map(|c| c.percent).collect();
    let v = &row.variant;
    ExploredRow {
        title: v.assumption.title().to_string(),
        as_set: v.as_set.clone(),
        switched: v.switched.clone(),
        effects: match &row.outcome {
            Ok(e) => Ok(Effects {
                half_peak_to_peak: percents(&e.half_peak_to_peak),
                max_abs: percents(&e.max_abs),
                frequencies: percents(&e.frequencies),
                stable: e.stable,
            }),
            Err(f) => Err(failure(f)),
        },
    }
}

/// A study being computed, one analysis per step.
pub enum StudyRun {
    /// The soil models, the next one to analyse.
    SoilModels {
        doc: Value,
        next: usize,
        rows: Vec<ModelSummary>,
    },
    /// The explorer: the case as set first, then each choice.
    Assumptions {
        doc: Value,
        variants: Vec<Variant>,
        as_set: Option<Box<Analysis>>,
        rows: Vec<Row>,
        failed: Option<String>,
    },
    /// The seed's figures, and how many of the groups answered this request has sent.
    Paper {
        run: Box<SeedFiguresRun>,
        sent: usize,
    },
}

impl StudyRun {
    /// Start `key` on the case `doc` (valid when sent).
    pub fn start(key: StudyKey, doc: &Value) -> StudyRun {
        match key {
            StudyKey::SoilModels => StudyRun::SoilModels {
                doc: doc.clone(),
                // Only a block on soil is compared.
                next: if doc["kind"] == "block" {
                    0
                } else {
                    SoilModel::ALL.len()
                },
                rows: Vec::new(),
            },
            StudyKey::Assumptions => {
                let (variants, failed) = match explore::variants(doc, &ExploreOptions::standard()) {
                    Ok(v) => (v, None),
                    Err(f) => (Vec::new(), Some(failure(&f))),
                };
                StudyRun::Assumptions {
                    doc: doc.clone(),
                    variants,
                    as_set: None,
                    rows: Vec::new(),
                    failed,
                }
            }
            StudyKey::Paper => StudyRun::Paper {
                run: Box::default(),
                sent: 0,
            },
        }
    }

    /// The study this computes.
    pub fn key(&self) -> StudyKey {
        match self {
            StudyRun::SoilModels { .. } => StudyKey::SoilModels,
            StudyRun::Assumptions { .. } => StudyKey::Assumptions,
            StudyRun::Paper { .. } => StudyKey::Paper,
        }
    }

    /// The seed's figures hold for every case: a newer request takes over the computation of
    /// an older one (`older`), which then sends again what it has at its next step.
    pub fn carry_over(&mut self, older: StudyRun) {
        if let (StudyRun::Paper { run, sent }, StudyRun::Paper { run: older, .. }) = (self, older) {
            *run = older;
            *sent = 0;
        }
    }

    /// Parts done and parts in all.
    pub fn progress(&self) -> (usize, usize) {
        match self {
            StudyRun::SoilModels { next, .. } => (*next, SoilModel::ALL.len()),
            StudyRun::Assumptions {
                variants,
                rows,
                as_set,
                ..
            } => (
                rows.len() + usize::from(as_set.is_some()),
                variants.len() + 1,
            ),
            StudyRun::Paper { run, .. } => run.progress(),
        }
    }

    /// Nothing is left to compute.
    pub fn done(&self) -> bool {
        match self {
            StudyRun::SoilModels { next, .. } => *next >= SoilModel::ALL.len(),
            StudyRun::Assumptions {
                variants,
                rows,
                failed,
                as_set,
                ..
            } => failed.is_some() || (as_set.is_some() && rows.len() == variants.len()),
            StudyRun::Paper { run, sent } => run.done() && *sent == run.answered().len(),
        }
    }

    /// One analysis; the study's answer once it is complete (the seed's figures: each group as
    /// it is complete, with those before it).
    pub fn step(&mut self) -> Option<Study> {
        match self {
            StudyRun::Paper { run, sent } => {
                if *sent == run.answered().len() {
                    run.step();
                }
                let answered = run.answered();
                (*sent < answered.len()).then(|| {
                    *sent = answered.len();
                    Study::Paper(Paper::of(answered))
                })
            }
            StudyRun::SoilModels { doc, next, rows } => {
                if let Some(&model) = SoilModel::ALL.get(*next) {
                    *next += 1;
                    if let Some(row) = soil_model_row(doc, model) {
                        let a = row.outcome.as_ref().ok();
                        rows.push(ModelSummary {
                            model,
                            frequencies_hz: a
                                .map(|a| a.modes.iter().flatten().map(|m| m.freq_hz).collect()),
                            points: a
                                .map(|a| {
                                    let each = a.points.iter();
                                    each.map(|p| {
                                        (p.name.clone(), dof_amplitudes(p.amplitudes.as_deref()))
                                    })
                                    .collect()
                                })
                                .unwrap_or_default(),
                        });
                    }
                }
                (*next >= SoilModel::ALL.len()).then(|| Study::SoilModels(std::mem::take(rows)))
            }
            StudyRun::Assumptions {
                doc,
                variants,
                as_set,
                rows,
                failed,
            } => {
                if failed.is_none() {
                    match as_set {
                        None => match explore::as_set(doc) {
                            Ok(a) => *as_set = Some(Box::new(a)),
                            Err(f) => *failed = Some(failure(&f)),
                        },
                        Some(base) => {
                            if let Some(v) = variants.get(rows.len()) {
                                rows.push(explore::explore_variant(doc, v, base));
                            }
                        }
                    }
                }
                if !self.done() {
                    return None;
                }
                let StudyRun::Assumptions {
                    as_set,
                    rows,
                    failed,
                    ..
                } = self
                else {
                    return None;
                };
                Some(Study::Assumptions(match failed.take() {
                    Some(why) => Err(why),
                    None => {
                        explore::sort_rows(rows);
                        let dofs = as_set
                            .as_ref()
                            .and_then(|a| a.amplitudes.as_ref())
                            .map(|s| s.iter().map(|s| s.dof.clone()).collect())
                            .unwrap_or_default();
                        Ok(Explored {
                            dofs,
                            rows: rows.iter().map(explored_row).collect(),
                        })
                    }
                }))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(key: StudyKey, doc: &Value) -> Study {
        let mut r = StudyRun::start(key, doc);
        loop {
            if let Some(s) = r.step() {
                return s;
            }
        }
    }

    #[test]
    fn a_study_comes_back_as_it_was_packed() {
        // Every shape: the four models of a block; an explorer with a row that cannot be solved
        // (an embedded base under a surface-only model) and DOFs at rest (no per cent: NaN);
        // a case that cannot be explored; a case with no choice; lists cut short are refused.
        let mut embedded: Value =
            serde_json::from_str(plinth_solver::presets::get("paper-block-1.5m").unwrap()).unwrap();
        embedded["soil"]["model"] = "pais_kausel_1988".into();
        embedded["block"]["embedment"] = serde_json::json!({"depth": 0.5});
        let general: Value =
            serde_json::from_str(plinth_solver::presets::get("paper-3dof").unwrap()).unwrap();
        let studies = [
            run(StudyKey::SoilModels, &embedded),
            run(StudyKey::Assumptions, &embedded),
            run(StudyKey::Assumptions, &general),
            Study::Assumptions(Err("the case is not valid".into())),
        ];
        let Study::Assumptions(Ok(e)) = &studies[1] else {
            panic!("{:?}", studies[1]);
        };
        assert!(
            e.rows.iter().any(|r| r.effects.is_err()),
            "a row that cannot be solved"
        );
        let ok = e.rows.iter().find_map(|r| r.effects.as_ref().ok()).unwrap();
        assert!(ok.half_peak_to_peak.contains(&None), "a DOF at rest");
        for s in &studies {
            let packed = s.pack();
            assert_eq!(Study::unpack(s.key(), packed.clone()).as_ref(), Some(s));
            let mut short = packed;
            if short.numbers.pop().is_some() && !short.numbers.is_empty() {
                assert_eq!(Study::unpack(s.key(), short), None, "{:?}", s.key());
            }
        }
    }
}
