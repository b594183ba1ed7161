//! Issue 15: machines on the page: a switch and a speed per machine, and the response and the Campbell diagram follow them.

use super::driver::{
    canvas, choose, no_error_banner, open_fresh, readout_at_middle, value_of, wait_within, Driver,
};
use super::Scenario;
use serde_json::json;
use std::time::{Duration, Instant};

/// The scenarios, in the order they run.
pub(super) const SCENARIOS: &[(&str, Scenario)] = &[
    (
        "machines: switching one off and changing one's speed redraw the response, the charts against speed and the Campbell diagram",
        switch_and_speed,
    ),
    (
        "machines: each machine's speed has a slider with tick labels in rpm; moving it sets the speed, redraws and changes the checks",
        speed_slider,
    ),
    (
        "machines: over a soil G range typed in the form, both charts against speed read each curve's band over the range at the pointer, once the worker has it",
        speed_band,
    ),
];

fn speed_band(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    choose(driver, "preset", "two-machines")?;
    wait_within(
        60,
        "the two-machines case shows no chart against speed",
        || Ok(readout_at_middle(driver, "chart-speed")?.starts_with("speed (rpm): ")),
    )?;
    let before = readout_at_middle(driver, "chart-speed")?;
    if before.contains("over the range") {
        return Err(format!("without a range the speed chart reads '{before}'"));
    }
    driver.retype("#field-checks-shear_modulus_from", "0.5")?;
    driver.retype("#field-checks-shear_modulus_to", "1.5")?;
    // The worker's band after the checks and the time chart's: 22 speed sweeps of 201 speeds.
    let typed = Instant::now();
    for chart in ["chart-speed", "chart-speed-velocity"] {
        wait_within(
            120,
            &format!("{chart} reads no band over the range"),
            || Ok(readout_at_middle(driver, chart)?.contains(" (over the range ")),
        )?;
    }
    println!(
        "    the speed band over the G range read out {:.1} s after the range was typed",
        typed.elapsed().as_secs_f64()
    );
    let read = readout_at_middle(driver, "chart-speed-velocity")?;
    if !read.starts_with("speed (rpm): ") || !read.contains("mm/s") {
        return Err(format!("the velocity chart reads '{read}'"));
    }
    no_error_banner(driver)
}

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

/// The two machines' speed sliders under the machines table: each named for its cell, its five
/// tick labels spanning 0.1x to 1.5x its speed (the speed sweep's range) with "rpm" on the last;
/// moving the fan's slider to three quarters of its range puts that speed in its number field,
/// redraws the charts and changes the design checks' summary.
fn speed_slider(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    choose(driver, "preset", "two-machines")?;
    let deadline = Instant::now() + Duration::from_secs(10);
    let sliders = loop {
        let found = driver.exec(
            "return ['field-machines-0-speed_rpm-slider', 'field-machines-1-speed_rpm-slider'].map(id => {
               const s = document.getElementById(id);
               if (!s) return null;
               const t = s.nextElementSibling;
               const l = document.querySelector(`label[for='${id}']`);
               return {type: s.type, min: Number(s.min), max: Number(s.max), value: Number(s.value),
                       aria: s.getAttribute('aria-label'), label: l ? l.innerText : null,
                       ticks: t && t.classList.contains('slider-ticks')
                         ? [...t.children].map(c => c.textContent) : null};
             })",
            json!([]),
        )?;
        if found
            .as_array()
            .is_some_and(|a| a.iter().all(|s| !s.is_null()))
        {
            break found;
        }
        if Instant::now() > deadline {
            return Err(format!(
                "the machines' speed sliders are not both there: {found}"
            ));
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    for (slider, rpm) in sliders.as_array().unwrap().iter().zip([1480.0, 990.0]) {
        let num = |k: &str| slider[k].as_f64().unwrap_or(f64::NAN);
        let ticks: Vec<&str> = slider["ticks"]
            .as_array()
            .map(|t| t.iter().filter_map(|x| x.as_str()).collect())
            .unwrap_or_default();
        // The ends on the grid through the speed (up to one step of 1.4x/400 below 0.1x).
        let step = 1.4 * rpm / 400.0;
        let ends = num("min") <= 0.1 * rpm
            && 0.1 * rpm < num("min") + step
            && (num("max") - 1.5 * rpm).abs() < 1e-9 * rpm
            && num("value") == rpm;
        let first: f64 = ticks
            .first()
            .and_then(|t| t.parse().ok())
            .unwrap_or(f64::NAN);
        let last_ok = ticks.last().is_some_and(|t| t.ends_with(" rpm"));
        if slider["type"] != "range"
            || !ends
            || ticks.len() != 5
            || (first - 0.1 * rpm).abs() > 0.01 * rpm
            || !last_ok
            || !slider["aria"]
                .as_str()
                .is_some_and(|a| a.ends_with("(slider)"))
            || !slider["label"].as_str().is_some_and(|l| l.contains("rpm"))
        {
            return Err(format!(
                "the speed slider of the machine at {rpm} rpm: {slider}"
            ));
        }
    }
    let before: Vec<(u64, u64)> = MACHINE_CHARTS
        .iter()
        .map(|c| canvas(driver, c))
        .collect::<Result<_, _>>()?;
    let checks = super::checks::summary_after(driver, "")?;
    let set = driver.exec(
        "const s = document.getElementById('field-machines-0-speed_rpm-slider');
         s.value = String(Number(s.min) + 0.75 * (Number(s.max) - Number(s.min)));
         s.dispatchEvent(new Event('input', {bubbles: true}));
         return Number(s.value);",
        json!([]),
    )?;
    let set = set.as_f64().unwrap_or(f64::NAN);
    charts_changed(driver, &before)?;
    // The design checks follow the speed too (its harmonics against the natural frequencies).
    super::checks::summary_after(driver, &checks)?;
    let typed: f64 = value_of(driver, "#field-machines-0-speed_rpm")?
        .parse()
        .unwrap_or(f64::NAN);
    // The number field shows the speed to 6 significant digits.
    let follows = (typed - set).abs() <= 1e-5 * set;
    if !follows || (set - 1480.0).abs() < 1.0 {
        return Err(format!(
            "the fan's number field reads {typed} rpm after its slider moved to {set} rpm"
        ));
    }
    no_error_banner(driver)
}

/// The speed sweep's cost in the page (reported, not asserted; BENCHMARKS.md, "Machines"), on the
/// preset `two-machines`, by the page's own timers: `data-sweep-ms` (the request sent to the
/// complete answer drawn) of seven edits of the soil's Poisson's ratio (the G sweep and the speed
/// sweep both asked for again) and of seven moves of the G slider, each waited for (the speed
/// sweep alone: a G move keeps the G sweep); every answer's `data-sweep-draw-ms` (the main
/// thread taking in an answer and drawing it), each edit's `data-solve-ms` + `data-draw-ms`; and
/// the main thread's long tasks (> 50 ms) over all of it and during a 5 s drag of the G slider.
pub(super) fn measure_speed_sweep_timings(
    driver: &Driver,
    url: &str,
    out: &std::path::Path,
) -> Result<String, String> {
    open_fresh(driver, url)?;
    choose(driver, "preset", "two-machines")?;
    let script = format!(
        "{edit}
const status = document.getElementById('status');
const med = xs => {{ const a = [...xs].sort((p, q) => p - q); return a[Math.floor(a.length / 2)]; }};
const frame = () => new Promise(r => requestAnimationFrame(() => setTimeout(r, 0)));
const sleep = ms => new Promise(r => setTimeout(r, ms));
const complete = async (before) => {{
  const end = performance.now() + 120000;
  while (performance.now() < end) {{
    const rev = status.dataset.sweepRevision;
    if (rev !== before && status.dataset.pending !== '1' && status.dataset.sweepRunning === '0'
        && (status.dataset.sweepCompleted || '').split(' ').includes(rev)) return true;
    await sleep(2);
  }}
  return false;
}};
const draws = [];
new MutationObserver(() => draws.push(Number(status.dataset.sweepDrawMs)))
  .observe(status, {{attributes: true, attributeFilter: ['data-sweep-draw-ms']}});
const long = [];
new PerformanceObserver(list => list.getEntries().forEach(e => long.push(e.duration)))
  .observe({{type: 'longtask'}});
const slider = f => {{
  const el = document.getElementById('g-slider');
  el.value = String(Number(el.min) + f * (Number(el.max) - Number(el.min)));
  el.dispatchEvent(new Event('input', {{bubbles: true}}));
}};
const runs = async (n, change) => {{
  const sweep = [], edit_ms = [], d0 = draws.length, l0 = long.length;
  for (let i = 0; i < n; i++) {{
    await frame();
    const before = status.dataset.sweepRevision;
    change(i);
    if (!await complete(before)) return {{error: 'a sweep did not complete in 120 s'}};
    sweep.push(Number(status.dataset.sweepMs));
    edit_ms.push(Number(status.dataset.solveMs) + Number(status.dataset.drawMs));
  }}
  const answers = draws.slice(d0);
  return {{sweep_ms: sweep, sweep_median_ms: med(sweep), edit_ms, edit_median_ms: med(edit_ms),
           answers: answers.length, answer_draw_median_ms: med(answers),
           answer_draw_max_ms: Math.max(...answers), long_tasks: long.slice(l0)}};
}};
const drag = async (seconds) => {{
  const l0 = long.length;
  const end = performance.now() + 1000 * seconds;
  let i = 0, costliest = 0;
  while (performance.now() < end) {{
    await new Promise(r => requestAnimationFrame(r));
    slider(((i++ % 40) + 1) / 41);
    if (i > 1) costliest = Math.max(costliest, Number(status.dataset.solveMs) + Number(status.dataset.drawMs));
  }}
  await frame();
  return {{moves: i, long_tasks: long.slice(l0), costliest_edit_ms: costliest}};
}};
(async () => {{
  await complete(undefined);
  const both = await runs(7, i => edit('field-soil-poisson_ratio', String(0.33 + 0.002 * (i % 5))));
  const speed_only = await runs(7, i => slider((i + 1) / 9));
  const during_drag = await drag(5);
  window.plinthSpeedTimings = {{engine: status.dataset.sweepEngine, both_sweeps: both,
                                speed_sweep_alone: speed_only, drag: during_drag}};
}})();",
        edit = super::worker::EDIT
    );
    // Run in the page, then polled: the whole takes longer than a script's 30 s time-out.
    driver.exec(&script, json!([]))?;
    let deadline = Instant::now() + Duration::from_secs(900);
    let v = loop {
        let v = driver.exec("return window.plinthSpeedTimings || null", json!([]))?;
        if !v.is_null() {
            break v;
        }
        if Instant::now() > deadline {
            return Err("the speed sweep timings did not finish within 15 minutes".into());
        }
        std::thread::sleep(Duration::from_millis(500));
    };
    std::fs::write(out, serde_json::to_string_pretty(&v).unwrap_or_default())
        .map_err(|e| e.to_string())?;
    Ok(v.to_string())
}
