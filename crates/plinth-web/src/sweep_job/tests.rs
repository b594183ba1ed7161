//! The sweep job's tests: whole runs and their replies, the studies between the sweeps' stages, the seed's figures carried from one request to the next, and the messages' packing.

use super::*;
use crate::state::App;

fn request(preset: &str, revision: u64) -> SweepRequest {
    let app = App::new(preset);
    SweepRequest {
        revision,
        case: Some(app.doc.to_string()),
        range_pa: app.view.sweep_range_pa,
        keys: vec![SweepKey::ShearModulus],
        studies: Vec::new(),
    }
}

/// The replies of a whole run: the coarse grid (26 values), then the uniform grid, last the
/// complete sweep, with progress between; every reply names its request.
#[test]
fn a_run_answers_coarse_then_uniform_then_complete() {
    let replies = SweepRun::replies(&request("paper-piles", 7));
    let answers: Vec<(Stage, bool, usize)> = replies
        .iter()
        .filter_map(|r| match r {
            SweepReply::Answer {
                stage,
                complete,
                sweep,
                ..
            } => Some((
                *stage,
                *complete,
                Sweep::unpack(sweep.clone()).unwrap().values.len(),
            )),
            _ => None,
        })
        .collect();
    assert_eq!(answers[0], (Stage::Coarse, false, 26));
    assert_eq!(answers[1].0, Stage::Uniform);
    assert_eq!(answers[1].2, 101);
    assert!(answers.last().unwrap().1, "the last answer is complete");
    assert_eq!(answers.iter().filter(|a| a.1).count(), 1);
    assert!(replies.iter().all(|r| r.revision() == 7));
}

/// Studies come once every sweep has its uniform grid, before the peaks' refinement: each
/// study's table first (the soil models' rows, the explorer), then the soil models' G sweeps,
/// an answer as each completes; the last reply says the request is complete; a request of
/// studies alone runs them; their numbers are the solver's.
#[test]
fn studies_come_after_the_uniform_grids_and_are_the_solvers() {
    use crate::study::{Study, StudyKey};
    let mut req = request("paper-block-1.5m", 9);
    req.studies = vec![StudyKey::SoilModels, StudyKey::Assumptions];
    let replies = SweepRun::replies(&req);
    let order: Vec<String> = replies
        .iter()
        .filter_map(|r| match r {
            SweepReply::Answer { stage, .. } => Some(format!("{stage:?}")),
            SweepReply::Studied { key, .. } => Some(format!("{key:?}")),
            _ => None,
        })
        .collect();
    assert_eq!(
        &order[..7],
        [
            "Coarse",
            "Uniform",
            "SoilModels",
            "Assumptions",
            "SoilModels",
            "SoilModels",
            "SoilModels"
        ],
        "{order:?}"
    );
    let complete = |r: &SweepReply| {
        matches!(
            r,
            SweepReply::Answer { complete: true, .. } | SweepReply::Studied { complete: true, .. }
        )
    };
    assert_eq!(replies.iter().filter(|r| complete(r)).count(), 1);
    assert!(complete(replies.last().unwrap()));
    req.keys.clear();
    let alone = SweepRun::replies(&req);
    let studies: Vec<Study> = alone
        .iter()
        .filter_map(|r| match r {
            SweepReply::Studied { key, study, .. } => Study::unpack(*key, study.clone()),
            _ => None,
        })
        .collect();
    assert_eq!(
        studies.len(),
        5,
        "the rows, the explorer, three models' sweeps"
    );
    let Study::SoilModels(rows) = &studies[0] else {
        panic!("{:?}", studies[0]);
    };
    let doc: Value = serde_json::from_str(req.case.as_deref().unwrap()).unwrap();
    let solver = plinth_solver::compare::soil_models(&doc).unwrap();
    assert_eq!(rows.len(), solver.len());
    for (row, s) in rows.iter().zip(&solver) {
        let modes = s.outcome.as_ref().unwrap().modes.as_ref().unwrap();
        let f: Vec<f64> = modes.iter().map(|m| m.freq_hz).collect();
        assert_eq!(
            (row.model, row.frequencies_hz.as_ref()),
            (s.model, Some(&f))
        );
    }
    let Study::Assumptions(Ok(explored)) = &studies[1] else {
        panic!("{:?}", studies[1]);
    };
    let e =
        plinth_solver::explore::explore(&doc, &plinth_solver::explore::ExploreOptions::standard())
            .unwrap();
    assert_eq!(explored.dofs, e.dofs);
    for (row, s) in explored.rows.iter().zip(&e.rows) {
        assert_eq!(row.switched, s.variant.switched);
        let fx = row.effects.as_ref().unwrap();
        let sx = s.outcome.as_ref().unwrap();
        let p: Vec<Option<f64>> = sx.max_abs.iter().map(|c| c.percent).collect();
        assert_eq!(fx.max_abs, p);
    }
}

/// A sweep comes back as it was packed: the G sweep (no places) and the speed sweep (the
/// C.G. and every output point, with velocities); lists cut short or too long are refused.
#[test]
fn a_sweep_comes_back_as_it_was_packed() {
    let app = App::new("two-machines");
    let orders = sweep_orders(&app.doc, app.view.sweep_range_pa);
    assert_eq!(orders.len(), 2, "the G sweep and the speed sweep");
    for order in orders {
        // A few speeds only: each speed of two machines is solved over its beat window.
        let mut plan = order.plan;
        plan.uniform_points = 4;
        plan.max_peak_points = 0;
        let small = SweepOrder { plan, ..order };
        let replies =
            SweepRun::replies_of(SweepRun::start_orders(1, &app.doc, std::iter::once(small)));
        let Some(SweepReply::Answer { sweep, .. }) = replies.last() else {
            panic!("{replies:?}");
        };
        let whole = Sweep::unpack(sweep.clone()).unwrap();
        assert!(!whole.values.is_empty());
        assert_eq!(whole.pack(), *sweep);
        let mut short = sweep.clone();
        short.numbers.pop();
        assert_eq!(Sweep::unpack(short), None);
        let mut long = sweep.clone();
        long.texts.push("x".into());
        assert_eq!(Sweep::unpack(long), None);
    }
    assert_eq!(
        Sweep::unpack(
            Sweep {
                values: vec![],
                stats: vec![],
                places: vec![]
            }
            .pack()
        ),
        Some(Sweep {
            values: vec![],
            stats: vec![],
            places: vec![]
        })
    );
}

/// A request for nothing starts nothing; text that is not a case is refused in words.
#[test]
fn a_cancel_starts_nothing_and_garbage_is_refused() {
    let mut cancel = request("paper-block-1.5m", 3);
    cancel.case = None;
    assert!(SweepRun::start(&cancel).unwrap().is_none());
    let mut garbage = request("paper-block-1.5m", 4);
    garbage.case = Some("{ not json".into());
    match SweepRun::start(&garbage) {
        Err(SweepReply::Failed {
            revision: 4,
            message,
        }) => assert!(!message.is_empty()),
        _ => panic!("garbage must be refused"),
    }
}

/// `run_for` stops once its budget is spent (on a clock that advances 1 ms a reading, a
/// 10 ms budget is three batches, not the run), ends with the progress, and slices run to
/// the end give the same sweep as one run at once.
#[test]
fn slices_stop_at_their_budget_and_add_up_to_the_whole_run() {
    let req = request("paper-block-1.5m", 1);
    let whole = SweepRun::replies(&req);
    let mut run = SweepRun::start(&req).unwrap().unwrap();
    let mut t = 0.0;
    let mut clock = || {
        t += 1.0;
        t
    };
    let first = run.run_for(10.0, &mut clock);
    assert!(!run.done(), "a 10 ms slice is not the whole sweep");
    assert!(matches!(first.last(), Some(SweepReply::Progress { .. })));
    let mut sliced = first;
    let mut slices = 1;
    while !run.done() {
        sliced.extend(run.run_for(10.0, &mut clock));
        slices += 1;
    }
    assert!(slices >= 2, "{slices} slices");
    let last_answer = |replies: &[SweepReply]| {
        replies
            .iter()
            .rev()
            .find_map(|r| match r {
                SweepReply::Answer { sweep, .. } => Sweep::unpack(sweep.clone()),
                _ => None,
            })
            .unwrap()
    };
    assert_eq!(last_answer(&sliced), last_answer(&whole));
}

/// Several sweeps in one request are computed stage by stage across all of them (every
/// coarse grid before any full grid), and only the last answer is complete; each sweep ends
/// as it would alone, its overrides applied to the case first.
#[test]
fn several_sweeps_go_stage_by_stage_and_each_ends_as_alone() {
    let app = App::new("paper-block-1.5m");
    let plain = sweep_orders(&app.doc, app.view.sweep_range_pa).remove(0);
    let mut overridden = plain.clone();
    overridden
        .overrides
        .push(("soil.poisson_ratio".into(), serde_json::json!(0.4)));
    let run = |orders: Vec<SweepOrder>| {
        SweepRun::replies_of(SweepRun::start_orders(5, &app.doc, orders.into_iter()))
    };
    let answers: Vec<(Stage, bool, Sweep)> = run(vec![plain.clone(), overridden.clone()])
        .into_iter()
        .filter_map(|r| match r {
            SweepReply::Answer {
                stage,
                complete,
                sweep,
                ..
            } => Some((stage, complete, Sweep::unpack(sweep).unwrap())),
            _ => None,
        })
        .collect();
    let stages: Vec<Stage> = answers.iter().map(|a| a.0).collect();
    assert_eq!(
        &stages[..4],
        &[Stage::Coarse, Stage::Coarse, Stage::Uniform, Stage::Uniform]
    );
    assert_eq!(answers.iter().filter(|a| a.1).count(), 1);
    assert!(answers.last().unwrap().1, "the last answer is complete");
    let last = |order: &SweepOrder| match run(vec![order.clone()]).pop() {
        Some(SweepReply::Answer { sweep, .. }) => Sweep::unpack(sweep).unwrap(),
        other => panic!("{other:?}"),
    };
    let drawn: Vec<&Sweep> = answers.iter().map(|a| &a.2).collect();
    assert!(drawn.contains(&&last(&plain)) && drawn.contains(&&last(&overridden)));
    assert_ne!(
        last(&plain),
        last(&overridden),
        "the override changes the sweep"
    );
    // An override of a field the case cannot have is refused in words.
    let mut wrong = plain;
    wrong
        .overrides
        .push(("soil.shear_modulus.x".into(), serde_json::json!(1)));
    assert!(matches!(
        SweepRun::start_orders(5, &app.doc, std::iter::once(wrong)),
        Err(SweepReply::Failed { revision: 5, .. })
    ));
}

/// The seed's figures are of the built-in cases: a newer request takes over their
/// computation from the older one, and answers at once what the older had computed.
#[test]
fn a_newer_request_carries_the_seeds_figures_over() {
    use crate::study::{Study, StudyKey};
    let mut req = request("paper-block-1.5m", 1);
    req.keys.clear();
    req.studies = vec![StudyKey::Paper];
    let mut older = SweepRun::start(&req).unwrap().unwrap();
    let first = older.step(1);
    let SweepReply::Studied {
        revision: 1,
        key: StudyKey::Paper,
        study,
        complete: false,
    } = first
    else {
        panic!("{first:?}");
    };
    let Some(Study::Paper(fig3)) = Study::unpack(StudyKey::Paper, study) else {
        panic!()
    };
    assert_eq!(fig3.groups.len(), 1, "Fig. 3 is the first step");
    older.step(1); // the first sweep of Figs. 4 under way
    let done_before = older.progress();
    req.revision = 2;
    let mut newer = SweepRun::start(&req).unwrap().unwrap();
    newer.carry_over(older);
    let SweepReply::Progress { parts, .. } = newer.progress() else {
        panic!()
    };
    let SweepReply::Progress { parts: before, .. } = done_before else {
        panic!()
    };
    assert_eq!(parts, before, "nothing computed again");
    match newer.step(1) {
        SweepReply::Studied {
            revision: 2, study, ..
        } => assert_eq!(
            Study::unpack(StudyKey::Paper, study),
            Some(Study::Paper(fig3))
        ),
        other => panic!("{other:?}"),
    }
}

/// Requests and replies cross the threads packed: each comes back as it was, and lists of
/// another shape are refused.
#[test]
fn messages_come_back_as_they_were_packed() {
    let mut req = request("two-machines", 9);
    req.keys = vec![SweepKey::Speed, SweepKey::ShearModulus];
    req.studies = StudyKey::ALL.to_vec();
    let nothing = SweepRequest {
        case: None,
        ..req.clone()
    };
    for r in [&req, &nothing] {
        assert_eq!(SweepRequest::unpack(r.pack()).as_ref(), Some(r));
    }
    let mut short = req.pack();
    short.numbers.pop();
    assert_eq!(SweepRequest::unpack(short), None);
    let inner = Packed {
        numbers: vec![1.5, f64::NAN, 3.0],
        texts: vec!["a".into()],
    };
    let replies = [
        SweepReply::Progress {
            revision: 3,
            solved: 4,
            planned: 101,
            parts: (2, 25),
        },
        SweepReply::Answer {
            revision: 3,
            key: SweepKey::Speed,
            stage: Stage::Peaks,
            finished: true,
            complete: false,
            sweep: inner.clone(),
        },
        SweepReply::Studied {
            revision: 4,
            key: StudyKey::Paper,
            study: inner,
            complete: true,
        },
        SweepReply::Failed {
            revision: 5,
            message: "why".into(),
        },
    ];
    for r in &replies {
        let back = SweepReply::unpack(r.pack()).unwrap();
        // NaN is not equal to itself: compare the packed forms.
        assert_eq!(format!("{:?}", back.pack()), format!("{:?}", r.pack()));
        assert_eq!(back.revision(), r.revision());
    }
    let mut extra = replies[0].pack();
    extra.numbers.push(1.0);
    assert_eq!(SweepReply::unpack(extra), None);
    let mut unknown = replies[3].pack();
    unknown.numbers[0] = 7.0;
    assert_eq!(SweepReply::unpack(unknown), None);
}
