//! The sweeps' bookkeeping on the page: which request is current, what its replies change, and that a stale reply is never drawn as current.
//!
//! The sweeps are computed away from the edits (a worker thread, or idle time): an edit that changes
//! the curve makes a new request ([`request_sweeps`]), numbered by a revision; the sweep drawn
//! stays until the new one answers, marked as updating. A reply for any other revision is counted
//! and dropped ([`receive`]).

use super::{App, Redraw, Sweep};
use crate::form::SHEAR_MODULUS_PATH;
use crate::study::{Study, StudyKey};
use crate::sweep_job::{PerSweep, SweepKey, SweepOrder, SweepReply, SweepRequest, SweepRun};
use plinth_solver::progressive::Stage;
use serde_json::Value;

#[cfg(test)]
mod tests;

/// Every sweep the page shows for the case as it is.
pub fn sweep_orders(app: &App) -> Vec<SweepOrder> {
    crate::sweep_job::sweep_orders(&app.doc, app.view.sweep_range_pa)
}

/// Where the sweeps of the current case are.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SweepJob {
    /// The current request's revision (every request and every cancel counts one).
    pub revision: u64,
    /// The current request has not answered completely yet.
    pub running: bool,
    /// The last stage each sweep answered for the case as it is (none yet: not there), and
    /// whether that sweep is complete.
    pub stages: PerSweep<(Stage, bool)>,
    /// Values solved and planned by the current request.
    pub progress: (usize, usize),
    /// Parts of the studies done and in all, in the current request.
    pub parts: (usize, usize),
    /// The studies answered for the case as it is.
    pub studied: Vec<StudyKey>,
    /// Replies to older requests, dropped.
    pub discarded: u64,
    /// The drawn sweeps (or their absence) are those of the case as it is now.
    pub current: bool,
    /// The request to send, until the page takes it.
    outbox: Option<SweepRequest>,
}

impl SweepJob {
    /// Ask for `orders` on `doc`: drops any older work. `keep`: the sweeps (complete for the
    /// case as it is) that this request leaves as they are.
    fn send(
        &mut self,
        doc: &Value,
        range_pa: (f64, f64),
        keys: Vec<SweepKey>,
        keep: &[SweepKey],
        studies: &[StudyKey],
    ) {
        self.revision += 1;
        self.running = true;
        self.stages.retain(|key| keep.contains(&key));
        self.studied.clear();
        self.progress = (0, 0);
        self.parts = (0, 0);
        self.current = true;
        self.outbox = Some(SweepRequest {
            revision: self.revision,
            case: Some(crate::json_text::compact(doc)),
            range_pa,
            keys,
            studies: studies.to_vec(),
        });
    }

    /// The study `key` answered for the case as it is.
    pub fn studied(&self, key: StudyKey) -> bool {
        self.studied.contains(&key)
    }

    /// The last stage the sweep `key` answered for the case as it is.
    pub fn stage(&self, key: SweepKey) -> Option<Stage> {
        self.stages.get(key).map(|s| s.0)
    }

    /// The G sweep is being computed for the case as it is (the request may go on with the
    /// studies after it is complete).
    pub fn sweeping(&self) -> bool {
        self.running && !self.finished(SweepKey::ShearModulus)
    }

    /// The sweep `key` is complete for the case as it is.
    pub fn finished(&self, key: SweepKey) -> bool {
        self.stages.get(key).is_some_and(|s| s.1)
    }

    /// Nothing to sweep now (the case has a problem, or no soil): older work is dropped and
    /// its replies will be.
    pub(super) fn cancel(&mut self, current: bool) {
        self.revision += 1;
        self.running = false;
        self.stages = PerSweep::default();
        self.studied.clear();
        self.current = current;
        self.outbox = Some(SweepRequest {
            revision: self.revision,
            case: None,
            range_pa: (0.0, 0.0),
            keys: Vec::new(),
            studies: Vec::new(),
        });
    }

    /// The request to send to the worker (or the idle-time fallback), once.
    pub fn take_request(&mut self) -> Option<SweepRequest> {
        self.outbox.take()
    }
}

/// Ask for the sweeps of the case as it is, after an edit. `changed`: the edit changes every
/// sweep (any edit but a move of the soil's G). A G move leaves the sweeps over G as they are
/// (G is their variable; one under way goes on) and asks again only for the others, which were
/// computed at the old G.
pub(super) fn request_sweeps(app: &mut App, changed: bool) {
    let orders = sweep_orders(app);
    // The studies open depend on every field, G too: asked for again at every edit.
    let studies = studies_to_ask(app);
    if changed || !app.sweep_job.current {
        app.sweeps.retain(|key| orders.iter().any(|o| o.key == key));
        if orders.is_empty() && studies.is_empty() {
            app.sweep_job.cancel(true);
        } else {
            let keys = orders.iter().map(|o| o.key).collect();
            app.sweep_job
                .send(&app.doc, app.view.sweep_range_pa, keys, &[], &studies);
        }
        return;
    }
    let job = &app.sweep_job;
    let asked = after_g_move(orders.clone(), job).or_else(|| {
        // Every sweep is over G, and none needs asking again, but the studies open do (they are
        // at the current G): the G sweeps complete are kept, one under way is asked for again.
        (!studies.is_empty()).then(|| {
            let (keep, again): (Vec<SweepOrder>, Vec<SweepOrder>) =
                orders.into_iter().partition(|o| job.finished(o.key));
            (again, keep.iter().map(|o| o.key).collect())
        })
    });
    if let Some((again, keep)) = asked {
        let keys = again.iter().map(|o| o.key).collect();
        app.sweep_job
            .send(&app.doc, app.view.sweep_range_pa, keys, &keep, &studies);
    }
}

/// Open the study `key` (it stays open, computed again for every revision of the case) and ask
/// for it with the sweeps of the case as it is.
pub(super) fn open_study(app: &mut App, key: StudyKey) {
    if !app.view.studies.contains(&key) {
        app.view.studies.push(key);
    }
    if app.stale || !app.sweep_job.current {
        return;
    }
    // The sweeps complete for the case as it is are kept; the others go on with the studies.
    let (keep, again): (Vec<SweepOrder>, Vec<SweepOrder>) = sweep_orders(app)
        .into_iter()
        .partition(|o| app.sweep_job.finished(o.key));
    let keep: Vec<SweepKey> = keep.iter().map(|o| o.key).collect();
    let keys = again.iter().map(|o| o.key).collect();
    let studies = studies_to_ask(app);
    app.sweep_job
        .send(&app.doc, app.view.sweep_range_pa, keys, &keep, &studies);
}

/// The studies open that the worker is to compute: all but the seed's figures once they are
/// complete (they are of the built-in cases, not of the case edited), or on the main thread;
/// and the checks over the case's soil G range when it gives one.
fn studies_to_ask(app: &App) -> Vec<StudyKey> {
    let paper_done = app.sweeps_on_main_thread
        || app
            .studies
            .iter()
            .any(|s| matches!(s, Study::Paper(p) if p.complete()));
    let mut studies = app.view.studies.clone();
    studies.retain(|k| *k != StudyKey::Paper || !paper_done);
    // The checks across the case's G range, whenever it gives one.
    if crate::study::has_range(&app.doc) {
        studies.push(StudyKey::SoilRange);
    }
    studies
}

/// The seed's figures from any request, current or not: they hold for every case. The figures
/// the page has that the answer lacks are kept.
fn receive_paper(app: &mut App, packed: crate::packed::Packed) {
    let Some(Study::Paper(paper)) = Study::unpack(StudyKey::Paper, packed) else {
        app.case_problems
            .push("the seed's figures came back unreadable from the worker".into());
        return;
    };
    let old = app.studies.iter().position(|s| s.key() == StudyKey::Paper);
    let paper = match old.map(|i| app.studies.remove(i)) {
        Some(Study::Paper(older)) => paper.merged(&older),
        _ => paper,
    };
    app.studies.push(Study::Paper(paper));
}

/// After a move of G: the orders to send again and the sweeps kept as they are, or `None` when
/// nothing needs asking (every sweep is over G).
fn after_g_move(
    orders: Vec<SweepOrder>,
    job: &SweepJob,
) -> Option<(Vec<SweepOrder>, Vec<SweepKey>)> {
    if orders.iter().all(|o| o.path == SHEAR_MODULUS_PATH) {
        return None;
    }
    let (keep, again): (Vec<SweepOrder>, Vec<SweepOrder>) = orders
        .into_iter()
        .partition(|o| o.path == SHEAR_MODULUS_PATH && job.finished(o.key));
    Some((again, keep.iter().map(|o| o.key).collect()))
}

/// A reply from the worker: the current request's replace the drawn sweep or its progress; any
/// other is counted and dropped (nothing redrawn).
pub(super) fn receive(app: &mut App, reply: SweepReply) -> Redraw {
    let mut redraw = Redraw::sweep_only();
    let job = &mut app.sweep_job;
    let current = reply.revision() == job.revision && job.running;
    if let SweepReply::Studied {
        key: StudyKey::Paper,
        study,
        complete,
        ..
    } = reply
    {
        if current {
            job.studied.push(StudyKey::Paper);
            job.running = !complete;
        }
        receive_paper(app, study);
        return redraw;
    }
    if !current {
        job.discarded += 1;
        redraw.sweep = false;
        return redraw;
    }
    match reply {
        SweepReply::Progress {
            solved,
            planned,
            parts,
            ..
        } => {
            job.progress = (solved, planned);
            job.parts = parts;
        }
        SweepReply::Answer {
            key,
            stage,
            finished,
            complete,
            sweep,
            ..
        } => {
            job.stages.insert(key, (stage, finished));
            job.running = !complete;
            match Sweep::unpack(sweep) {
                Some(s) if !s.values.is_empty() => app.sweeps.insert(key, s),
                Some(_) => app.sweeps.retain(|k| k != key),
                None => app
                    .case_problems
                    .push("a sweep came back unreadable from the worker".into()),
            }
        }
        SweepReply::Studied {
            key,
            study,
            complete,
            ..
        } => {
            job.studied.push(key);
            job.running = !complete;
            app.studies.retain(|s| s.key() != key);
            match crate::study::Study::unpack(key, study) {
                Some(study) => app.studies.push(study),
                None => app
                    .case_problems
                    .push("a study came back unreadable from the worker".into()),
            }
        }
        SweepReply::Failed { message, .. } => {
            job.running = false;
            app.case_problems
                .push(format!("the sweeps could not be computed: {message}"));
        }
    }
    redraw
}

/// Compute the current request at once and take in its replies: what the worker would send, in
/// order (native tests, examples and benchmarks; the page never waits for a whole sweep).
pub fn complete_sweep(app: &mut App) {
    if let Some(request) = app.sweep_job.take_request() {
        for reply in SweepRun::replies(&request) {
            receive(app, reply);
        }
    }
}
