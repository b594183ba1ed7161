//! Nothing a student does to the case is lost: undo and redo over every edit, the edited case
//! kept as "Your edits" when another case replaces it, and the case picker's entries that say so.
//!
//! What a student can expect:
//!
//! - Every edit of the case is one undo step: a typed value, a slider, a select, a check box, a
//!   row added, removed or moved, a table pasted, a pile grid, a DOF count, a preset chosen, a
//!   file imported. Typing into one field (or moving its slider) is one step however many keys it
//!   took, until another field or another kind of edit is touched. Undo and redo change the case
//!   only: the units, the amplitude measure, the point on show stay as they are (the point and
//!   the hidden series are reset only when the undo goes back to another case). The fields then
//!   show the restored values, and the results are solved again.
//! - At most [`HISTORY_STEPS`] steps are kept; the oldest go first.
//! - Choosing a case in the picker never loses a modified case: it stays in the picker as "Your
//!   edits to …", which brings it back (the case it replaces, if modified, is kept in its turn),
//!   and it is saved beside the autosaved case, so a reload keeps it too. Undo also brings it
//!   back. Only one such case is kept; an older one is still reached by undo.
//! - The case that differs from the one loaded (the built-in case of its name, or the file as
//!   imported) is marked "modified" beside the picker and in the page's title.

use super::{case_title, solve, App, Msg, Redraw};
use plinth_solver::error::InputProblem;
use serde_json::Value;
use std::rc::Rc;

/// How many undo (and redo) steps are kept.
pub const HISTORY_STEPS: usize = 200;

/// The picker's value of the kept "Your edits" entry (no case name holds a space and a colon).
pub const EDITS_CHOICE: &str = ": your edits";

/// One state of the case: what undo, redo and "Your edits" bring back.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseState {
    /// The case JSON (SI).
    pub doc: Value,
    /// Its name ([`App::preset`]).
    pub preset: String,
    /// What it is compared with to say it is modified ([`App::base`]).
    pub base: Rc<Value>,
    /// The kept edits at that time ([`App::kept`]).
    pub kept: Option<Rc<CaseState>>,
}

impl CaseState {
    /// The case of `app` now, with `kept` as its kept edits.
    pub(super) fn of(app: &App, kept: Option<Rc<CaseState>>) -> CaseState {
        CaseState {
            doc: app.doc.clone(),
            preset: app.preset.clone(),
            base: app.base.clone(),
            kept,
        }
    }

    fn is_now(&self, app: &App) -> bool {
        let same_kept = match (&self.kept, &app.kept) {
            (None, None) => true,
            (Some(a), Some(b)) => Rc::ptr_eq(a, b),
            _ => false,
        };
        same_kept && self.preset == app.preset && self.doc == app.doc
    }
}

/// The undo and redo steps (each the case before, or after, one edit).
#[derive(Clone, Debug, Default)]
pub struct History {
    undo: Vec<CaseState>,
    redo: Vec<CaseState>,
    /// The field being typed into by the last step: more typing there extends that step.
    typing: Option<String>,
}

impl History {
    /// There is an edit to undo.
    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }

    /// There is an undone edit to redo.
    pub fn can_redo(&self) -> bool {
        !self.redo.is_empty()
    }
}

fn push(steps: &mut Vec<CaseState>, state: CaseState) {
    if steps.len() == HISTORY_STEPS {
        steps.remove(0);
    }
    steps.push(state);
}

/// The field a typing message edits (typed text, its slider, a pasted table).
fn typing_path(msg: &Msg) -> Option<&str> {
    match msg {
        Msg::Edit { path, .. } | Msg::Slide { path, .. } | Msg::EditTable { path, .. } => {
            Some(path)
        }
        _ => None,
    }
}

/// Apply an edit of the case and record the case before it as an undo step, if it changed
/// anything (text that does not parse changes only a draft).
pub(super) fn recorded(app: &mut App, msg: Msg) -> Redraw {
    let typing = typing_path(&msg).map(str::to_string);
    if typing.is_some() && typing == app.history.typing {
        return super::apply(app, msg);
    }
    let before = CaseState::of(app, app.kept.clone());
    let redraw = super::apply(app, msg);
    if !before.is_now(app) {
        push(&mut app.history.undo, before);
        app.history.redo.clear();
        app.history.typing = typing;
    }
    redraw
}

/// Undo (`back`) or redo one step; nothing to do redraws nothing.
pub(super) fn step(app: &mut App, back: bool) -> Redraw {
    let now = CaseState::of(app, app.kept.clone());
    let history = &mut app.history;
    let (from, to) = if back {
        (&mut history.undo, &mut history.redo)
    } else {
        (&mut history.redo, &mut history.undo)
    };
    let Some(state) = from.pop() else {
        return Redraw::default();
    };
    push(to, now);
    app.history.typing = None;
    put(app, &state);
    app.kept = state.kept;
    app.view.overlay_integration = false;
    app.cross_check = None;
    solve(app, true);
    Redraw {
        form: true,
        outputs: true,
        ..Redraw::default()
    }
}

/// A case read as the page wrote it (JSON, read strictly but not checked against the rules),
/// with its name and what it is compared with.
pub(super) fn loaded(text: &str) -> Result<CaseState, InputProblem> {
    let doc = plinth_solver::case::messages::document(text)?;
    let preset = super::name_of(&doc);
    Ok(CaseState {
        base: super::base_of(&doc, &preset),
        doc,
        preset,
        kept: None,
    })
}

/// Put a case state's case in place (not its kept edits); drafts and problems of the case
/// replaced go, the view stays unless the case is another one.
pub(super) fn put(app: &mut App, state: &CaseState) {
    if state.preset != app.preset {
        app.set_doc(state.doc.clone(), &state.preset);
    } else {
        app.doc = state.doc.clone();
        app.drafts.clear();
        app.field_problems.clear();
    }
    app.base = state.base.clone();
    app.grid_problem = None;
    app.dof_problem = None;
}

/// What the picker's "Your edits" entry reads, while an edited case is kept.
pub fn edits_label(app: &App) -> Option<String> {
    let kept = app.kept.as_ref()?;
    Some(String::from("Your edits to ") + case_title(&kept.preset))
}

impl super::Msg {
    /// The message changes the case (or the kept edits): an undo step, or undo and redo
    /// themselves; view choices, results and the restored first case do not.
    pub fn edits_case(&self) -> bool {
        !matches!(
            self,
            Msg::SetUnits(_)
                | Msg::SetMeasure(_)
                | Msg::ToggleSeries(_)
                | Msg::SelectPoint(_)
                | Msg::SelectLoad(_)
                | Msg::SetOverlay(_)
                | Msg::CrossChecked(_)
                | Msg::CompareSoilModels
                | Msg::ExploreAssumptions
                | Msg::ShowSeedFigures
                | Msg::ShowFigure(_)
                | Msg::CompareDof(_)
                | Msg::SweepsOnMainThread
                | Msg::Swept(_)
                | Msg::Motion(_)
                | Msg::Restore { .. }
        )
    }
}

#[cfg(test)]
mod tests;
