//! Issue 15: machines on the page: a switch and a speed per machine, and the response and the Campbell diagram follow them.

use super::driver::{canvas, choose, no_error_banner, open_fresh, value_of, Driver};
use super::Scenario;
use serde_json::json;
use std::time::{Duration, Instant};

/// The scenarios, in the order they run.
pub(super) const SCENARIOS: &[(&str, Scenario)] = &[(
    "switching a machine off and changing a machine's speed redraw the response, the charts against speed and the Campbell diagram",
    switch_and_speed,
)];

/// The charts a machine changes: the response in time, against speed (amplitude and velocity),
/// and the Campbell diagram.
const MACHINE_CHARTS: [&str; 4] = [
    "#chart-time",
    "#chart-speed",
    "#chart-speed-velocity",
    "#chart-campbell",
];

/// The charts once each differs from `before` (the later charts are drawn in a later task than
/// the edit's, the speed chart when the worker's sweep answers), or as they are after 60 s.
fn charts_changed(driver: &Driver, before: &[(u64, u64)]) -> Result<Vec<(u64, u64)>, String> {
    let deadline = Instant::now() + Duration::from_secs(60);
    loop {
        let now: Vec<(u64, u64)> = MACHINE_CHARTS
            .iter()
            .map(|c| canvas(driver, c))
            .collect::<Result<_, _>>()?;
        let all = now.iter().zip(before).all(|(n, b)| n.1 != b.1);
        if all || Instant::now() > deadline {
            for ((name, b), n) in MACHINE_CHARTS.iter().zip(before).zip(&now) {
                if b.1 == n.1 {
                    return Err(format!("{name} did not change"));
                }
                if n.0 < 1000 {
                    return Err(format!("{name} looks blank ({} pixels)", n.0));
                }
            }
            return Ok(now);
        }
        std::thread::sleep(Duration::from_millis(100));
    }
}

fn campbell_shown(driver: &Driver) -> Result<bool, String> {
    let hidden = driver.exec(
        "const f = document.getElementById('chart-campbell-figure'); return f ? f.hidden : null",
        json!([]),
    )?;
    Ok(hidden == json!(false))
}

fn switch_and_speed(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    // The engine case has no machines, so no Campbell diagram.
    if campbell_shown(driver)? {
        return Err("the engine case, which has no machines, shows a Campbell diagram".into());
    }
    choose(driver, "preset", "two-machines")?;
    let deadline = Instant::now() + Duration::from_secs(10);
    while !campbell_shown(driver)? {
        if Instant::now() > deadline {
            return Err("the two-machines case shows no Campbell diagram".into());
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    let shown = Instant::now() + Duration::from_secs(60);
    while driver.exec(
        "const f = document.getElementById('chart-speed-figure'); return f ? f.hidden : true",
        json!([]),
    )? != json!(false)
    {
        if Instant::now() > shown {
            return Err("the two-machines case shows no chart against speed".into());
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    let before: Vec<(u64, u64)> = MACHINE_CHARTS
        .iter()
        .map(|c| canvas(driver, c))
        .collect::<Result<_, _>>()?;
    // The compressor's switch: a check box in words.
    let label = driver.exec(
        "const c = document.getElementById('field-machines-1-running');
         if (!c) return null;
         const l = c.closest('label') || document.querySelector(`label[for='${c.id}']`);
         return [c.type, c.checked, l ? l.innerText : (c.getAttribute('aria-label') || '')];",
        json!([]),
    )?;
    if label[0] != "checkbox" || label[1] != true {
        return Err(format!(
            "the compressor's switch is not a ticked check box: {label}"
        ));
    }
    driver.exec(
        "document.getElementById('field-machines-1-running').click()",
        json!([]),
    )?;
    let off = charts_changed(driver, &before)?;
    let checked = driver.exec(
        "return document.getElementById('field-machines-1-running').checked",
        json!([]),
    )?;
    if checked != json!(false) {
        return Err("the compressor's switch did not turn off".into());
    }
    no_error_banner(driver)?;
    // The fan's speed, typed.
    if value_of(driver, "#field-machines-0-speed_rpm")? != "1480" {
        return Err("the fan's speed does not read 1480".into());
    }
    driver.retype("#field-machines-0-speed_rpm", "1200")?;
    charts_changed(driver, &off)?;
    no_error_banner(driver)?;
    let page = driver.exec("return document.body.innerText", json!([]))?;
    let page = page.as_str().unwrap_or("");
    if !page.contains("Running speed") {
        return Err("the page does not say `Running speed`".into());
    }
    Ok(())
}
