//! Plinth's browser front end: builds the page from Rust, keeps the state, draws the charts.

#[cfg(target_arch = "wasm32")]
mod dom;

/// Entry point called by the generated JS glue once the wasm module is loaded.
#[cfg(target_arch = "wasm32")]
#[wasm_bindgen::prelude::wasm_bindgen(start)]
pub fn start() {
    dom::mount();
}
