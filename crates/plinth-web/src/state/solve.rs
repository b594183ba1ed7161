//! Re-solving the current document: the analysis at the current inputs, the request for its G sweep, the time-integration cross-check.

use super::{App, Results};
use crate::json_path;
use plinth_solver::analysis::{analyze_assembled, AnalysisOptions};
use plinth_solver::assemble::{assemble, Foundation};
use plinth_solver::case::{case_from_value, validate};
use plinth_solver::error::SolveError;
use plinth_solver::integrate::{verify, IntegratorOptions, Verification};
use plinth_solver::report::head_forces;

/// What the page computes for the current case: everything but the output points, whose
/// response is mapped from the DOFs only for the point on show.
pub fn page_options() -> AnalysisOptions {
    let mut options = AnalysisOptions::full();
    options.points = false;
    options.time_history_points = Some(crate::views::TIME_POINTS);
    options
}

/// Re-solve the current document; on failure keep the last results and mark them stale.
/// `with_sweep`: the edit changes the G sweep's curve, which is then asked for again (computed off
/// the edit: [`super::SweepJob`]); any problem drops the sweep being computed.
pub fn solve(app: &mut App, with_sweep: bool) {
    if !app.drafts.is_empty() {
        // A field still holds invalid text: the document is not what the user sees.
        mark_stale(app);
        return;
    }
    app.case_problems.clear();
    app.field_problems.clear();
    let case = match case_from_value(&app.doc) {
        Ok(case) => case,
        Err(problem) => {
            app.case_problems
                .push(format!("the case is not valid: {}", problem.message));
            mark_stale(app);
            return;
        }
    };
    // Validated and assembled once per edit.
    let assembled = match validate(&case).and_then(|valid| assemble(&valid)) {
        Ok(a) => a,
        Err(problems) => {
            record_error(app, SolveError::Invalid(problems));
            mark_stale(app);
            return;
        }
    };
    match analyze_assembled(&assembled.assembled, &page_options()) {
        Ok(analysis) => {
            // The design checks of the current point (a limit at an unknown point is a problem
            // at its field).
            // Over a G range the checks cost 22 more analyses, beyond an edit's budget: the
            // worker makes them (`study::soil_range`), these are the current G's meanwhile.
            let checks = match plinth_solver::checks::checks(&case, &assembled, &analysis) {
                Ok(c) => c,
                Err(err) => {
                    record_error(app, err);
                    mark_stale(app);
                    return;
                }
            };
            super::sweep::request_sweeps(app, with_sweep);
            let sections = plinth_solver::report::sections_but_head_forces(&assembled);
            let efficiency =
                plinth_solver::interaction::efficiency_curve(&assembled, &analysis.steady_state);
            let head_forces_of = match assembled.foundation {
                Foundation::Piles(p) => Some(Box::new(p.group)),
                _ => None,
            };
            app.results = Some(Results {
                sections,
                efficiency,
                analysis,
                points: assembled.assembled.points,
                checks: Some(checks),
                head_forces_of,
            });
            app.stale = false;
        }
        Err(err) => {
            record_error(app, err);
            mark_stale(app);
        }
    }
}

/// Compute the pile head forces the last solve left for later (after a slider's move, the page
/// draws its charts first); whether there were any to compute.
pub fn complete_head_forces(app: &mut App) -> bool {
    let Some(r) = app.results.as_mut() else {
        return false;
    };
    let Some(group) = r.head_forces_of.take() else {
        return false;
    };
    r.sections.pile_head_forces = Some(head_forces(&group, &r.analysis.steady_state));
    true
}

/// The results shown are not those of the document: marked stale, and the sweep being computed
/// for an earlier document dropped (its replies will be too).
fn mark_stale(app: &mut App) {
    app.stale = true;
    app.sweep_job.cancel(false);
}

fn record_error(app: &mut App, err: SolveError) {
    match err {
        SolveError::Invalid(problems) => {
            for p in problems {
                if json_path::get(&app.doc, &p.field).is_some() {
                    app.field_problems.insert(p.field, p.message);
                } else {
                    // Each once: a property every pile inherits is checked once per pile.
                    let line = p.to_string();
                    if !app.case_problems.contains(&line) {
                        app.case_problems.push(line);
                    }
                }
            }
        }
        other => app.case_problems.push(other.to_string()),
    }
}

/// Integrator settings of the page: relative tolerance 1e-9 per step (agreement with the
/// Fourier result to about 1e-7 of the amplitude: far below what a chart shows, and 10–100× fewer
/// steps than the CLI's 1e-11), 256 comparison points over the period.
fn page_integrator_options() -> IntegratorOptions {
    let mut options = IntegratorOptions::standard();
    options.rel_tol = 1e-9;
    options.abs_tol_fraction = 1e-10;
    options.compare_points = 256;
    options
}

/// Run the built-in time integration on the current case and compare it with the Fourier
/// result; the caller measures the run times and records all in `Msg::CrossChecked`.
pub fn cross_check(app: &App) -> Result<Verification, String> {
    if app.stale {
        return Err("the input has problems; correct them first".into());
    }
    let case = case_from_value(&app.doc).map_err(|p| p.to_string())?;
    let assembled = case
        .assemble()
        .map_err(|p| SolveError::Invalid(p).to_string())?;
    if assembled.frequency_dependent.is_some() {
        return Err("the supports are frequency dependent (Novak's impedances, or the dynamic pile interaction, at every harmonic): a time integrator cannot represent them; set the pile impedance to constant and the interaction to none or static to compare".into());
    }
    let results = app
        .results
        .as_ref()
        .ok_or("there is no result to compare with")?;
    verify(
        &assembled.system,
        &assembled.loads,
        &results.analysis.steady_state,
        &page_integrator_options(),
    )
    .map_err(|e| e.to_string())
}
