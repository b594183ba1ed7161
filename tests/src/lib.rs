//! Workspace-level test harness: what the tests in `tests/tests/all` share. The tolerance helper
//! is not here: it is `plinth_solver::tolerance::{assert_close, Tol}`, for every test.
//!
//! * [`budget`]: a time budget for work that used to hang.
//! * [`data`]: the files under `tests/data` (and the workspace's own files), by path.
//! * [`csv`]: a small CSV reader for the reference tables, by column name.
//! * [`cases`]: the presets as cases or as JSON to patch, patched JSON parsed back.
//! * [`model`]: hand-built linear systems, loads and piles for the solver-level tests.
//! * [`balance`]: the rigid cap's equilibrium with its piles' head forces.

pub mod balance;
pub mod budget;
pub mod cases;
pub mod csv;
pub mod data;
pub mod model;
pub mod report;
