//! The messages the page sends its state: every way the case or the view can change.

use super::{motion, CrossCheck, Measure};
use crate::units::UnitSystem;

/// Every way the page can change.
#[derive(Clone, Debug, PartialEq)]
pub enum Msg {
    /// Replace the case by a built-in one. A modified case is not lost: it becomes the kept
    /// "Your edits" ([`App::kept`], replacing an older one, which undo still reaches), and undo
    /// brings it back in place.
    LoadPreset(String),
    /// Bring back the kept "Your edits"; the case it replaces, if modified, is kept in its turn.
    RecallEdits,
    /// Undo the last edit of the case (a preset or an import included); the view stays as it is.
    Undo,
    /// Redo the last undone edit.
    Redo,
    /// Open the case the page had (a share link or the autosaved case), with the kept edits the
    /// page had saved beside it. Read leniently, as the page wrote it: an autosaved case with a
    /// problem in it is the student's work and is opened with the problem shown. Not an undo step.
    Restore {
        /// The case's JSON text.
        case: String,
        /// The kept "Your edits", as JSON text.
        kept: Option<String>,
    },
    /// A number or text field was typed into.
    Edit {
        /// Dotted path of the field.
        path: String,
        /// The text as typed.
        text: String,
    },
    /// A slider moved (value in SI).
    Slide {
        /// Dotted path of the field.
        path: String,
        /// New value (SI).
        si: f64,
    },
    /// A check box changed.
    SetBool {
        /// Dotted path of the field.
        path: String,
        /// New state.
        value: bool,
    },
    /// A choice (select) changed.
    SetChoice {
        /// Dotted path of the field.
        path: String,
        /// The chosen JSON value's text.
        value: String,
    },
    /// A table of numbers was edited or pasted (one value per line, CSV/TSV columns accepted).
    EditTable {
        /// Dotted path of the number list.
        path: String,
        /// The text as typed or pasted.
        text: String,
    },
    /// Append a row to a list (a copy of its last row).
    AddRow {
        /// Dotted path of the list.
        path: String,
    },
    /// Remove row `index` of a list.
    RemoveRow {
        /// Dotted path of the list.
        path: String,
        /// Row index.
        index: usize,
    },
    /// Move row `index` of a list one place up (or down).
    MoveRow {
        /// Dotted path of the list.
        path: String,
        /// Row index.
        index: usize,
        /// Towards the start of the list.
        up: bool,
    },
    /// Switch display units.
    SetUnits(UnitSystem),
    /// Switch the amplitude measure.
    SetMeasure(Measure),
    /// Show or hide a series of the time-history chart.
    ToggleSeries(String),
    /// Show a named point (or the C.G. DOFs with `None`).
    SelectPoint(Option<String>),
    /// Show the preview of load component `index`.
    SelectLoad(usize),
    /// Overlay the built-in time integration. Ticking it solves the case again (the same
    /// result), so that the page can time the Fourier solve beside the integration.
    SetOverlay(bool),
    /// The time-integration cross-check the page ran (`cross_check`) and timed; kept while the
    /// overlay is on.
    CrossChecked(CrossCheck),
    /// A reply to a G sweep request, from the worker thread or the idle-time fallback: drawn
    /// when it answers the current request, else dropped.
    Swept(crate::sweep_job::SweepReply),
    /// Replace the case by imported JSON text, once the solver has read it completely
    /// (`messages::document`, `case_from_value`, `validate`); on any problem the current case is
    /// kept and the problems are said, each naming its field.
    Import(String),
    /// Replace the pile layout by a rows × columns grid (texts as typed).
    GeneratePileGrid {
        /// Rows along y.
        rows: String,
        /// Columns along x.
        columns: String,
        /// Spacing along x (m).
        spacing_x: String,
        /// Spacing along y (m).
        spacing_y: String,
    },
    /// Give a machine unit its own inertia tensor (a zero tensor to edit), or remove it (a point
    /// mass again).
    ToggleInertia {
        /// The list (`units`).
        path: String,
        /// The unit's index.
        index: usize,
    },
    /// Analyse the block case under every soil model, side by side (on demand: four analyses).
    CompareSoilModels,
    /// Switch each modelling choice of the case on its own and show what each moves (on
    /// demand: one analysis per choice; `plinth_solver::explore`).
    ExploreAssumptions,
    /// Compute the seed's figures (on demand: about two dozen time integrations, on the worker).
    ShowSeedFigures,
    /// Show this one of the seed's figures.
    ShowFigure(plinth_solver::seed_figures::Figure),
    /// Show this DOF on the soil-model comparison's chart (`None`: the one that moves most).
    CompareDof(Option<String>),
    /// The sweeps are computed on the main thread, in idle time (no worker thread started).
    SweepsOnMainThread,
    /// Resize a general system to this many DOFs (text as typed).
    SetDofCount(String),
    /// A control of the 3-D view (its time is also the time chart's cursor).
    Motion(motion::MotionMsg),
    /// Give the block's mass (or its centre) directly, or let it follow the dimensions (from a
    /// density; from the centre of the top face), keeping the block as it is now.
    SetBlockGiven {
        /// Which of the block's inputs.
        what: BlockInput,
        /// Given directly (else it follows the dimensions).
        directly: bool,
    },
}

/// The block's inputs that can be given directly or follow its dimensions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BlockInput {
    /// Its mass (directly, or from a density).
    Mass,
    /// Its centre (directly, or from the centre of its top face).
    Centre,
}
