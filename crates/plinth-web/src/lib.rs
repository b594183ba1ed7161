//! Plinth's browser front end: builds the page from Rust, keeps the state, draws the charts.
//!
//! Pure modules (`units`, `json_path`, `chart`, ...) are tested natively; only `dom` (the page)
//! and `canvas` (the charts' drawing backend) touch web-sys.

pub mod chart;
pub mod form;
pub mod json_path;
pub mod json_text;
pub mod packed;
pub mod paper;
pub mod state;
pub mod study;
pub mod sweep_job;
pub mod units;
pub mod views;

#[cfg(target_arch = "wasm32")]
pub mod canvas;
#[cfg(target_arch = "wasm32")]
mod dom;
#[cfg(target_arch = "wasm32")]
pub mod worker;

/// Entry point called by the generated JS glue once the wasm module is loaded: mounts the page,
/// except in the sweep's worker thread (no window), where `worker::SweepWorker` is all it runs.
#[cfg(target_arch = "wasm32")]
#[wasm_bindgen::prelude::wasm_bindgen(start)]
pub fn start() {
    dom::start();
}
