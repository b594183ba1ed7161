//! End-to-end tests: serve the built `dist/` on loopback under a sub-path and drive it in real
//! headless Chromium through chromedriver (W3C WebDriver over HTTP).
//!
//! - `driver`: the WebDriver client and the page probes every scenario uses;
//! - `basics`: the page loads, plots, edits, keeps a reload and a share link, fits the window;
//! - `access`: the accessibility check (axe-core inside the page);
//! - `student`: issue 18 as a student meets the page (the block, pile heads, slider, typing, form);
//! - `readable`: issue 18's results a person can read (units, amplitudes at any point, the CSV,
//!   symbols defined);
//! - `work_kept`: issue 18's nothing lost (undo, presets, import, share link);
//! - `worker`: issue 13's sweep off the main thread (stages, superseded and stale answers, progress,
//!   the idle-time fallback);
//! - `form_details`: issue 11's leftovers (the schema's help on its field, empty lists as tables);
//! - one module per later subject, each with its own `SCENARIOS` list.

mod access;
mod basics;
mod checks;
mod driver;
mod explorer;
mod form_details;
mod interaction;
mod machines;
mod motion3d;
mod paper;
mod readable;
mod soil_models;
mod student;
mod work_kept;
mod worker;

use crate::run::{root, step};
use crate::setup::Toolchain;
use driver::Driver;
use serde_json::json;
use std::process::{Command, Stdio};
use std::time::Instant;

/// Every subject's scenarios, run in this order.
const SUBJECTS: &[&[(&str, Scenario)]] = &[
    basics::SCENARIOS,
    student::SCENARIOS,
    readable::SCENARIOS,
    work_kept::SCENARIOS,
    worker::SCENARIOS,
    form_details::SCENARIOS,
    soil_models::SCENARIOS,
    explorer::SCENARIOS,
    paper::SCENARIOS,
    machines::SCENARIOS,
    checks::SCENARIOS,
    interaction::SCENARIOS,
    motion3d::SCENARIOS,
];

/// One scenario: a driver and the page's URL; `Err` says what a user would have seen.
pub(crate) type Scenario = fn(&Driver, &str) -> Result<(), String>;

/// The size budget of the page's WebAssembly, gzipped (`gzip -9`), in bytes: issue 13's 400 KB
/// for the main thread's and the worker's wasm together. They are one file: the worker runs the
/// page's own module (`dom/sweeper.rs` hands it the compiled module), so the one `*_bg.wasm` is
/// all that is downloaded. The history: issue 6 set 300 KB; issue 12's hardening made it 320 KB,
/// issue 18's page 340 KB (BENCHMARKS.md, "Page size").
const WASM_GZIP_BUDGET_BYTES: u64 = 400_000;

/// Raw and `gzip -9` sizes of the page's wasm in `dist/` (the one `*_bg.wasm` trunk wrote).
fn wasm_size(dist: &std::path::Path) -> Result<(u64, u64), String> {
    let wasm = std::fs::read_dir(dist)
        .map_err(|e| format!("cannot list {}: {e}", dist.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .find(|p| p.to_string_lossy().ends_with("_bg.wasm"))
        .ok_or("dist/ holds no *_bg.wasm")?;
    let raw = std::fs::metadata(&wasm).map_err(|e| e.to_string())?.len();
    let out = Command::new("gzip")
        .args(["-9", "-c"])
        .arg(&wasm)
        .stderr(Stdio::inherit())
        .output()
        .map_err(|e| format!("gzip: {e}"))?;
    if !out.status.success() {
        return Err("gzip -9 failed".into());
    }
    Ok((raw, out.stdout.len() as u64))
}

/// Run every scenario against `dist/` (which `trunk build` must have produced).
pub fn run_all(tc: &Toolchain) -> Result<(), String> {
    step("end-to-end tests (dist/ on loopback, headless Chromium via chromedriver)");
    let dist = root().join("dist");
    if !dist.join("index.html").is_file() {
        return Err("dist/index.html is missing: run `cargo xtask dist` first".into());
    }
    let artifacts = root().join("target").join("e2e");
    std::fs::create_dir_all(&artifacts).map_err(|e| e.to_string())?;
    let mut failures = Vec::new();
    let size = wasm_size(&dist).and_then(|(raw, gz)| {
        let line = format!(
            "the page's wasm is {raw} B, {gz} B gzipped (budget {WASM_GZIP_BUDGET_BYTES} B)"
        );
        if gz <= WASM_GZIP_BUDGET_BYTES {
            Ok(line)
        } else {
            Err(format!("{line}: over budget"))
        }
    });
    match size {
        Ok(line) => println!("    ok   {line}"),
        Err(e) => {
            println!("    FAIL wasm size: {e}");
            failures.push(format!("wasm size: {e}"));
        }
    }
    // A sub-path proves the site uses relative URLs only.
    let server = crate::static_server::start(&dist, 0, "/plinth/")?;
    let driver = Driver::start(tc, "profile")?;
    // `PLINTH_E2E_ONLY=words` runs only the scenarios whose name holds them (while developing
    // one); CI runs them all.
    let only = std::env::var("PLINTH_E2E_ONLY")
        .ok()
        .filter(|s| !s.is_empty());
    for (name, scenario) in SUBJECTS.iter().flat_map(|s| s.iter()) {
        if only.as_ref().is_some_and(|o| !name.contains(o.as_str())) {
            continue;
        }
        let start = Instant::now();
        match scenario(&driver, &server.url) {
            Ok(()) => println!("    ok   {name} ({:.1} s)", start.elapsed().as_secs_f64()),
            Err(e) => {
                println!("    FAIL {name}: {e}");
                failures.push(format!("{name}: {e}"));
            }
        }
    }
    if only
        .as_ref()
        .is_none_or(|o| access::NAME.contains(o.as_str()))
    {
        let start = Instant::now();
        match access::passes_axe(&driver, &server.url, &tc.axe_js) {
            Ok(()) => println!(
                "    ok   {} ({:.1} s)",
                access::NAME,
                start.elapsed().as_secs_f64()
            ),
            Err(e) => {
                println!("    FAIL {}: {e}", access::NAME);
                failures.push(format!("{}: {e}", access::NAME));
            }
        }
    }
    // `PLINTH_E2E_ONLY=timings` runs the benchmarks alone (BENCHMARKS.md's runs);
    // `PLINTH_E2E_ONLY=edit-timings` the edits' and the G sweeps' alone, without the speed
    // sweep's five minutes (for the five runs issue 13's budgets are medians of).
    let edit_timings_only = only.as_deref() == Some("edit-timings");
    let timings_only = only.as_deref() == Some("timings") || edit_timings_only;
    if only.is_some() && !timings_only {
        driver.quit();
        return finish(failures);
    }
    if !timings_only {
        let start = Instant::now();
        match basics::share_link_opens_in_a_fresh_profile(&driver, &server.url, tc) {
            Ok(()) => println!(
                "    ok   a share link opens the same case in a fresh profile ({:.1} s)",
                start.elapsed().as_secs_f64()
            ),
            Err(e) => {
                println!("    FAIL share link: {e}");
                failures.push(format!("share link: {e}"));
            }
        }
    }
    match basics::measure_edit_timings(&driver, &server.url, &artifacts.join("timings.json")) {
        Ok(t) => println!("    live-edit timings (reported, not asserted): {t}"),
        Err(e) => failures.push(format!("timings: {e}")),
    }
    match worker::measure_sweep_timings(&driver, &server.url, &artifacts.join("sweep_timings.json"))
    {
        Ok(t) => println!("    sweep timings (reported, not asserted): {t}"),
        Err(e) => failures.push(format!("sweep timings: {e}")),
    }
    let speed_timings = artifacts.join("speed_sweep_timings.json");
    if !edit_timings_only {
        match machines::measure_speed_sweep_timings(&driver, &server.url, &speed_timings) {
            Ok(t) => println!("    speed sweep timings (reported, not asserted): {t}"),
            Err(e) => failures.push(format!("speed sweep timings: {e}")),
        }
    }
    // The screenshot shows the engine case as it opens.
    let _ = driver.exec("localStorage.clear()", json!([]));
    let _ = driver
        .goto(&server.url)
        .and_then(|()| driver::wait_ready(&driver));
    match driver.screenshot() {
        Ok(png) => {
            let file = artifacts.join("plinth.png");
            std::fs::write(&file, png).map_err(|e| e.to_string())?;
            println!("    screenshot: {}", file.display());
        }
        Err(e) => failures.push(format!("screenshot: {e}")),
    }
    driver.quit();
    finish(failures)
}

fn finish(failures: Vec<String>) -> Result<(), String> {
    if failures.is_empty() {
        Ok(())
    } else {
        Err(format!("end-to-end failures:\n  {}", failures.join("\n  ")))
    }
}
