//! The page's basics in real Chromium: it loads and plots every case, edits redraw, tables and
//! matrices are edited, a reload and a share link keep the case, keyboard and narrow screens work.

use super::driver::{
    canvas, choose, no_error_banner, open_fresh, wait_for, wait_ready, Driver, KEY_ARROW_RIGHT,
    KEY_TAB,
};
use super::Scenario;
use crate::run::root;
use crate::setup::Toolchain;
use serde_json::json;
use std::time::{Duration, Instant};

/// The scenarios, in the order they run.
pub(super) const SCENARIOS: &[(&str, Scenario)] = &[
    ("page loads and plots the engine case", loads_and_plots),
    ("editing an input redraws the chart", edit_redraws),
    ("every preset loads and plots", each_preset_loads),
    ("moving the G slider redraws the plots, and the result tables after them (the head forces on piles)", slider_moves_plots),
    (
        "a malformed table is named next to its field and kept",
        malformed_table_is_named_and_kept,
    ),
    (
        "a load table cell edit updates the text view and the load plot",
        table_cell_edit,
    ),
    (
        "a unit's own inertia is added, and a non-physical tensor is named",
        unit_inertia,
    ),
    (
        "a general system is resized, and a bad DOF count is named",
        general_resize,
    ),
    ("a reload restores the edit", reload_restores_the_edit),
    (
        "the time-integration overlay shows both run times",
        integration_overlay,
    ),
    (
        "every control is labelled (with its unit) and reachable by keyboard",
        keyboard_and_labels,
    ),
    (
        "readable at 1280×800 (two columns) and on a narrow screen (one column)",
        layout_wide_and_narrow,
    ),
];

fn each_preset_loads(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    let names = driver.exec(
        "return [...document.querySelectorAll('#preset option:enabled')].map(o => o.value)",
        json!([]),
    )?;
    let names: Vec<String> = names
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(|v| v.as_str().map(str::to_string))
        .collect();
    if names.len() < 4 {
        return Err(format!("the preset picker lists {names:?}"));
    }
    for name in &names {
        driver.exec(
            "const s = document.getElementById('preset'); s.value = arguments[0]; s.dispatchEvent(new Event('change', {bubbles: true}));",
            json!([name]),
        )?;
        let status = driver.exec(
            "return document.getElementById('status').innerText",
            json!([]),
        )?;
        if !status.as_str().unwrap_or("").contains(name.as_str()) {
            return Err(format!("after picking {name} the status says {status}"));
        }
        let (ink, _) = canvas(driver, "#chart-time")?;
        if ink < 1500 {
            return Err(format!("{name}: the time chart looks blank ({ink} pixels)"));
        }
        no_error_banner(driver).map_err(|e| format!("{name}: {e}"))?;
    }
    Ok(())
}

fn slider_moves_plots(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    let time_before = canvas(driver, "#chart-time")?;
    let sweep_before = canvas(driver, "#chart-sweep")?;
    driver.exec(
        "const s = document.getElementById('g-slider'); s.value = String(Number(s.min) + 0.8 * (Number(s.max) - Number(s.min))); s.dispatchEvent(new Event('input', {bubbles: true}));",
        json!([]),
    )?;
    // A move is applied in the next animation frame, and the sweep's marker with it.
    wait_for(
        "moving the G slider did not redraw the time and sweep charts",
        || {
            let time_after = canvas(driver, "#chart-time")?;
            let sweep_after = canvas(driver, "#chart-sweep")?;
            Ok(time_after.1 != time_before.1 && sweep_after.1 != sweep_before.1)
        },
    )?;
    let field = driver.exec(
        "return document.getElementById('field-soil-shear_modulus').value",
        json!([]),
    )?;
    if field.as_str().unwrap_or("").is_empty() {
        return Err("the G number field did not follow the slider".into());
    }
    // The result tables follow in the idle time after the charts, on piles with their head
    // forces: each move's tables are those of the G it set, and no longer said to be updating.
    choose(driver, "preset", "paper-piles")?;
    for at in [0.3, 0.7] {
        let tables = |d: &Driver| -> Result<(String, String), String> {
            let v = d.exec(
                "const t = document.getElementById('tables');
                 return [t.textContent, t.getAttribute('aria-busy') || ''];",
                json!([]),
            )?;
            let s = |i: usize| v[i].as_str().unwrap_or("").to_string();
            Ok((s(0), s(1)))
        };
        let before = tables(driver)?.0;
        driver.exec(
            "const s = document.getElementById('g-slider'); s.value = String(Number(s.min) + arguments[0] * (Number(s.max) - Number(s.min))); s.dispatchEvent(new Event('input', {bubbles: true}));",
            json!([at]),
        )?;
        wait_for(
            "the result tables did not follow a G slider move on piles",
            || {
                let (text, busy) = tables(driver)?;
                Ok(text != before && busy != "true" && text.contains("Pile head forces"))
            },
        )?;
    }
    no_error_banner(driver)
}

fn malformed_table_is_named_and_kept(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    let reply = driver.exec(
        "const t = document.querySelector('textarea.table-input'); if (!t) return null;
         t.value = '-375\\n-685\\nnot-a-number\\n-1398'; t.dispatchEvent(new InputEvent('input', {bubbles: true, inputType: 'insertFromPaste'}));
         const p = document.getElementById(t.id + '-problem');
         return [t.value, p ? p.innerText : '', document.getElementById('status').dataset.stale];",
        json!([]),
    )?;
    let Some(parts) = reply.as_array() else {
        return Err("the engine case shows no load table".into());
    };
    let kept = parts[0].as_str().unwrap_or("");
    let message = parts[1].as_str().unwrap_or("");
    if !kept.contains("not-a-number") {
        return Err(format!("the pasted text was not kept: {kept:?}"));
    }
    if !message.contains("line 3") {
        return Err(format!(
            "the message does not name the bad line: {message:?}"
        ));
    }
    if parts[2].as_str() != Some("1") {
        return Err("the results are not marked stale".into());
    }
    no_error_banner(driver)
}

fn table_cell_edit(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    let before = canvas(driver, "#load-preview-0")?;
    // The second sample (5°): the first is also the closing row at 90°, which must match it.
    driver.retype(".samples tr:nth-child(3) input", "-2000")?;
    let text = driver.exec(
        "return document.querySelector('textarea.table-input').value.split('\\n')[1]",
        json!([]),
    )?;
    if text.as_str() != Some("-2000") {
        return Err(format!(
            "the table's text view shows {text} second, not -2000"
        ));
    }
    let after = canvas(driver, "#load-preview-0")?;
    if after.1 == before.1 {
        return Err("the load plot did not change after editing a table cell".into());
    }
    let heads = driver.exec(
        "return [...document.querySelectorAll('.samples th')].slice(0, 4).map(h => h.innerText)",
        json!([]),
    )?;
    if !heads.to_string().contains("crank angle") {
        return Err(format!(
            "the grid's rows are not labelled by crank angle: {heads}"
        ));
    }
    no_error_banner(driver)
}

fn unit_inertia(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    driver.exec(
        "document.querySelector('button[data-row-action=inertia][data-index=\"0\"]').click()",
        json!([]),
    )?;
    driver.retype("#field-units-0-inertia-0-0", "500")?;
    let reply = driver.exec(
        "return [document.getElementById('field-units-0-inertia-problem').innerText, document.getElementById('status').dataset.stale]",
        json!([]),
    )?;
    let message = reply[0].as_str().unwrap_or("");
    if !message.contains("not a physical inertia tensor") || reply[1].as_str() != Some("1") {
        return Err(format!("a one-entry inertia tensor gives {reply}"));
    }
    for d in 1..3 {
        driver.retype(&format!("#field-units-0-inertia-{d}-{d}"), "500")?;
    }
    let stale = driver.exec(
        "return document.getElementById('status').dataset.stale",
        json!([]),
    )?;
    if stale.as_str() != Some("0") {
        return Err("a valid own inertia left the results stale".into());
    }
    no_error_banner(driver)
}

fn general_resize(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    let reply = driver.exec(
        "const s = document.getElementById('preset'); s.value = 'paper-3dof'; s.dispatchEvent(new Event('change', {bubbles: true}));
         const n = document.getElementById('dof-count'); n.value = '4';
         document.getElementById('dof-resize').click();
         const cells = document.querySelectorAll('[data-path^=\"stiffness[\"]').length;
         document.getElementById('dof-count').value = 'four';
         document.getElementById('dof-resize').click();
         return [cells, document.getElementById('dof-problem').innerText,
                 document.querySelectorAll('[data-path^=\"stiffness[\"]').length];",
        json!([]),
    )?;
    if reply[0].as_u64() != Some(16) {
        return Err(format!(
            "after resizing to 4 DOFs K has {} fields, not 16",
            reply[0]
        ));
    }
    if !reply[1].as_str().unwrap_or("").contains("number of DOFs") || reply[2].as_u64() != Some(16)
    {
        return Err(format!("a bad DOF count gives {reply}"));
    }
    let (ink, _) = canvas(driver, "#chart-time")?;
    if ink < 1500 {
        return Err("the 4-DOF system's time chart looks blank".into());
    }
    no_error_banner(driver)
}

fn integration_overlay(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    let before = canvas(driver, "#chart-time")?;
    let reply = driver.exec(
        "const o = document.getElementById('overlay'); o.checked = true; o.dispatchEvent(new Event('change', {bubbles: true}));
         const cap = [...document.querySelectorAll('#tables caption')].find(c => c.textContent.includes('time integration'));
         return cap ? cap.closest('table').textContent : null;",
        json!([]),
    )?;
    let table = reply
        .as_str()
        .ok_or("no cross-check table after ticking the overlay")?;
    for needle in [
        "largest difference",
        "Fourier solve",
        "time integration (this page)",
        "ratio",
    ] {
        if !table.contains(needle) {
            return Err(format!("the cross-check table lacks `{needle}`: {table}"));
        }
    }
    let after = canvas(driver, "#chart-time")?;
    if after.1 == before.1 {
        return Err("the time chart did not change with the overlay".into());
    }
    no_error_banner(driver)
}

fn keyboard_and_labels(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    // Every control has an accessible name and a place in the tab order (undo and redo are
    // disabled while there is nothing to undo or redo; a grid (samples, a row table, a matrix)
    // is one stop, its first cell, and the arrow keys reach the others).
    let bad = driver.exec(
        "const name = e => (e.getAttribute('aria-label') || '').trim()
           || [...(e.labels || [])].map(l => l.innerText).join('').trim() || (e.innerText || '').trim();
         const inGrid = e => { const g = e.closest('[role=grid]');
           return g && [...g.querySelectorAll('input, select, button')].filter(c => c.tabIndex >= 0).length === 1; };
         return [...document.querySelectorAll('input, select, textarea, button')]
           .filter(e => !name(e) || (e.tabIndex < 0 && !inGrid(e)) || (e.disabled && !['undo', 'redo'].includes(e.id)))
           .map(e => e.id || e.outerHTML.slice(0, 100));",
        json!([]),
    )?;
    if bad.as_array().is_some_and(|a| !a.is_empty()) {
        return Err(format!(
            "controls without a name or out of the tab order: {bad}"
        ));
    }
    // Quantities carry their unit in the label and the accessible name, in either unit system.
    for (system, unit) in [("si", "(MPa)"), ("kgf", "(kgf/m²)")] {
        let names = driver.exec(
            "const u = document.getElementById('units'); u.value = arguments[0]; u.dispatchEvent(new Event('change', {bubbles: true}));
             const f = document.getElementById('field-soil-shear_modulus');
             return [f.getAttribute('aria-label'), [...f.labels].map(l => l.innerText).join('')];",
            json!([system]),
        )?;
        let text = names.to_string();
        if names
            .as_array()
            .is_none_or(|a| a.iter().any(|n| !n.as_str().unwrap_or("").contains(unit)))
        {
            return Err(format!(
                "in {system} units the G field is named {text}, without {unit}"
            ));
        }
    }
    open_fresh(driver, url)?;
    // Tab moves the focus from one control to the next.
    driver.exec("document.getElementById('preset').focus()", json!([]))?;
    driver.keys(KEY_TAB)?;
    let focused = driver.exec(
        "return document.activeElement ? document.activeElement.id : ''",
        json!([]),
    )?;
    if focused
        .as_str()
        .is_none_or(|id| id.is_empty() || id == "preset")
    {
        return Err(format!("Tab from the case picker focused {focused}"));
    }
    // The G slider moves with the arrow keys, and the plots follow.
    let before = canvas(driver, "#chart-time")?;
    let g_before = driver.exec(
        "return document.getElementById('field-soil-shear_modulus').value",
        json!([]),
    )?;
    let slider = driver.find("#g-slider")?;
    driver.send_keys(&slider, &KEY_ARROW_RIGHT.repeat(20))?;
    let g_after = driver.exec(
        "return document.getElementById('field-soil-shear_modulus').value",
        json!([]),
    )?;
    let after = canvas(driver, "#chart-time")?;
    if g_after == g_before || after.1 == before.1 {
        return Err(format!(
            "arrow keys on the G slider: G {g_before} -> {g_after}, chart changed: {}",
            after.1 != before.1
        ));
    }
    no_error_banner(driver)
}

/// The page at a laptop size and at a phone width: the inputs and results side by side, then in
/// one column, and never wider than the window (charts scale down; wide tables scroll in place).
fn layout_wide_and_narrow(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    let probe = "return {columns: getComputedStyle(document.querySelector('.layout')).gridTemplateColumns.split(' ').length,
                         overflow: document.documentElement.scrollWidth - window.innerWidth,
                         wide: [...document.querySelectorAll('canvas, fieldset, table')]
                            .filter(e => e.getBoundingClientRect().right > window.innerWidth + 1 && !e.closest('.table-wrap'))
                            .map(e => e.id || e.tagName).slice(0, 5),
                         width: window.innerWidth}";
    let result = (|| {
        for (width, height, columns) in [(1280, 800, 2), (400, 800, 1)] {
            driver.set_window(width, height)?;
            let v = driver.exec(probe, json!([]))?;
            if v["columns"].as_u64() != Some(columns) {
                return Err(format!(
                    "at {width}×{height} the layout has {} columns, not {columns}",
                    v["columns"]
                ));
            }
            if v["overflow"].as_i64().unwrap_or(1) > 0 {
                return Err(format!(
                    "at {width}×{height} the page is wider than the window: {v}"
                ));
            }
            if v["wide"].as_array().is_some_and(|a| !a.is_empty()) {
                return Err(format!(
                    "at {width}×{height} these stick out of the window: {}",
                    v["wide"]
                ));
            }
            let (ink, _) = canvas(driver, "#chart-time")?;
            if ink < 1500 {
                return Err(format!("at {width}×{height} the time chart looks blank"));
            }
            if let Ok(png) = driver.screenshot() {
                let file = root()
                    .join("target")
                    .join("e2e")
                    .join(format!("plinth-{width}x{height}.png"));
                let _ = std::fs::write(file, png);
            }
        }
        Ok(())
    })();
    driver.set_window(1280, 900)?;
    result?;
    no_error_banner(driver)
}

fn reload_restores_the_edit(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    driver.retype("#field-soil-shear_modulus", "33.5")?;
    // Open the page again (same profile): the autosaved case must come back.
    driver.goto(url)?;
    wait_ready(driver)?;
    let value = driver.exec(
        "return document.getElementById('field-soil-shear_modulus').value",
        json!([]),
    )?;
    if value.as_str() != Some("33.5") {
        return Err(format!(
            "after a reload G shows {value}, not the edited 33.5"
        ));
    }
    Ok(())
}

pub(super) fn share_link_opens_in_a_fresh_profile(
    driver: &Driver,
    url: &str,
    tc: &Toolchain,
) -> Result<(), String> {
    open_fresh(driver, url)?;
    driver.retype("#field-soil-shear_modulus", "27.25")?;
    driver.exec("document.getElementById('share').click()", json!([]))?;
    let link = driver.exec("return location.href", json!([]))?;
    let link = link.as_str().unwrap_or("").to_string();
    if !link.contains("#case=") {
        return Err(format!("the share link holds no case: {link}"));
    }
    let fresh = Driver::start(tc, "profile-fresh")?;
    let result = (|| {
        fresh.goto(&link)?;
        // A Chromium started a moment ago on a loaded machine has twice in many runs shown
        // nothing for 30 s (the same link then opens in 3 s): one more try before it counts.
        if let Err(first) = wait_ready(&fresh) {
            fresh.goto(&link)?;
            wait_ready(&fresh).map_err(|e| format!("{e} (after a first try: {first})"))?;
        }
        let value = fresh.exec(
            "return document.getElementById('field-soil-shear_modulus').value",
            json!([]),
        )?;
        if value.as_str() != Some("27.25") {
            return Err(format!("the shared case opens with G = {value}, not 27.25"));
        }
        no_error_banner(&fresh)
    })();
    fresh.quit();
    result
}

/// Live-edit timings on the block case (seed engine, 100-point G sweep shown), then on the pile
/// case, as the page reports them in `data-solve-ms` / `data-draw-ms`. Measured and reported,
/// never asserted.
pub(super) fn measure_edit_timings(
    driver: &Driver,
    url: &str,
    out: &std::path::Path,
) -> Result<String, String> {
    open_fresh(driver, url)?;
    // One edit per animation frame, as a user's drag delivers them: the layout and paint of
    // the previous edit happen in the frame between, not inside the next edit's timing.
    let script = "
const done = arguments[arguments.length - 1];
const status = document.getElementById('status');
const med = xs => { const a = [...xs].sort((p, q) => p - q); return a[Math.floor(a.length / 2)]; };
// Each named part's median over the edits (`name:ms` pairs of data-draw-parts and -frame-parts).
const partMedians = parts => {
  const by = {};
  for (const p of parts) for (const [k, v] of p.split(/[ |]+/).filter(x => x.includes(':')).map(x => x.split(':'))) (by[k] = by[k] || []).push(Number(v));
  const m = {};
  for (const k in by) m[k] = med(by[k]);
  return m;
};
const frame = () => new Promise(r => requestAnimationFrame(() => setTimeout(r, 0)));
// `count` edits of the element `id`, the i-th to `value(el, i)`, one per frame; per edit the
// total (solve + draw), the solve and the draw parts. The element is looked up at each edit,
// since a preset change rebuilds the form.
const edits = async (id, count, value) => {
  const total = [], solve = [], parts = [], later = [];
  for (let i = 0; i < count; i++) {
    await frame();
    const el = document.getElementById(id);
    el.value = value(el, i);
    el.dispatchEvent(new Event('input', {bubbles: true}));
    // A text field is solved when it is committed (or the typing pauses); a slider at once.
    if (el.type !== 'range') el.dispatchEvent(new Event('change', {bubbles: true}));
    // A slider move is applied in the next animation frame: its timings are read after it.
    await frame();
    total.push(Number(status.dataset.solveMs) + Number(status.dataset.drawMs));
    solve.push(Number(status.dataset.solveMs));
    parts.push(status.dataset.drawParts + ' | ' + status.dataset.frameParts);
    // A slider's move on piles leaves the head forces and tables for the idle time after it.
    if (status.dataset.tablesMs) later.push(Number(status.dataset.tablesMs));
  }
  return {total, solve, parts, later, medians: partMedians(parts)};
};
const slide = (el, i) => String(Number(el.min) + (i % 20 + 1) / 21 * (Number(el.max) - Number(el.min)));
const poisson = (el, i) => String(0.28 + 0.002 * (i % 5));
(async () => {
  // The first plot's parts: the wasm's download (resource timing), its compilation and start,
  // the first solve and the first draw (the page's own timers, from navigation start).
  const wasm = performance.getEntriesByType('resource').find(e => e.name.endsWith('.wasm'));
  const first = {wasm_download_end_ms: wasm ? wasm.responseEnd : null, wasm_bytes: wasm ? wasm.transferSize : null,
                 wasm_start_ms: Number(status.dataset.wasmStartMs), first_solve_ms: Number(status.dataset.firstSolveMs),
                 first_draw_ms: Number(status.dataset.firstDrawMs), first_plot_ms: Number(status.dataset.firstPlotMs),
                 form_ready_ms: Number(status.dataset.formReadyMs)};
  const s = await edits('g-slider', 41, slide);
  const o = await edits('field-soil-poisson_ratio', 11, poisson);
  // The same edits on the pile case (heavier: Novak's constants of every pile at every G).
  const preset = document.getElementById('preset');
  preset.value = 'paper-piles';
  preset.dispatchEvent(new Event('change', {bubbles: true}));
  const ps = await edits('g-slider', 21, slide);
  const po = await edits('field-soil-poisson_ratio', 11, poisson);
  done({slider_median_ms: med(s.total), slider_solve_median_ms: med(s.solve), other_edit_median_ms: med(o.total),
        other_edit_solve_median_ms: med(o.solve), slider_samples: s.total.length, other_samples: o.total.length,
        first_plot_ms: Number(status.dataset.firstPlotMs),
        first_plot_parts: first, slider_draw_parts_sample: s.parts[20],
        last_draw_parts: o.parts[o.parts.length - 1], piles_slider_median_ms: med(ps.total),
        piles_other_edit_median_ms: med(po.total), slider_part_medians_ms: s.medians,
        other_edit_part_medians_ms: o.medians, piles_slider_part_medians_ms: ps.medians,
        piles_slider_tables_after_ms: ps.later.length ? med(ps.later) : null});
})();";
    let v = driver.exec_async(script, json!([]))?;
    std::fs::write(out, serde_json::to_string_pretty(&v).unwrap_or_default())
        .map_err(|e| e.to_string())?;
    Ok(v.to_string())
}

fn loads_and_plots(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    let (ink, _) = canvas(driver, "#chart-time")?;
    if ink < 2000 {
        return Err(format!(
            "the time-history chart looks blank ({ink} drawn pixels)"
        ));
    }
    let title = driver.exec("return document.title", json!([]))?;
    if !title.as_str().unwrap_or("").contains("Plinth") {
        return Err(format!("unexpected page title {title}"));
    }
    let foreign = driver.exec(
        "return performance.getEntriesByType('resource').map(e => e.name).filter(n => !n.startsWith(location.origin))",
        json!([]),
    )?;
    if foreign.as_array().is_some_and(|a| !a.is_empty()) {
        return Err(format!(
            "the page made requests to other origins: {foreign}"
        ));
    }
    no_error_banner(driver)
}

fn edit_redraws(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    let before = canvas(driver, "#chart-time")?;
    driver.retype("#field-soil-shear_modulus", "20")?;
    let deadline = Instant::now() + Duration::from_secs(10);
    loop {
        let after = canvas(driver, "#chart-time")?;
        if after.1 != before.1 && after.0 > 2000 {
            break;
        }
        if Instant::now() > deadline {
            return Err(format!("the chart did not change after typing a new G (before {before:?}, after {after:?})"));
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    no_error_banner(driver)
}
