//! End-to-end tests: serve the built `dist/` on loopback under a sub-path and drive it in real
//! headless Chromium through chromedriver (W3C WebDriver over HTTP).

use crate::run::{root, step};
use crate::setup::Toolchain;
use serde_json::{json, Value};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// W3C WebDriver's key for element references.
const ELEMENT_KEY: &str = "element-6066-11e4-a52e-4f735466cecf";

/// The size budget of the page's WebAssembly, gzipped (`gzip -9`), in bytes. Issue 6 set 300 KB;
/// issue 12's hardening (finite-range checks naming the input, the case format read strictly,
/// every serde message rewritten in words, resource limits) added 17 KB, measured, none of which
/// the page can do without. 320 KB leaves about 1 % for what comes next while a size review
/// looks for the 17 KB elsewhere (docs/setup.md §6.3).
const WASM_GZIP_BUDGET_BYTES: u64 = 320_000;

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
    let scenarios: &[(&str, Scenario)] = &[
        ("page loads and plots the engine case", loads_and_plots),
        ("editing an input redraws the chart", edit_redraws),
        ("every preset loads and plots", each_preset_loads),
        ("moving the G slider redraws the plots", slider_moves_plots),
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
    for (name, scenario) in scenarios {
        let start = Instant::now();
        match scenario(&driver, &server.url) {
            Ok(()) => println!("    ok   {name} ({:.1} s)", start.elapsed().as_secs_f64()),
            Err(e) => {
                println!("    FAIL {name}: {e}");
                failures.push(format!("{name}: {e}"));
            }
        }
    }
    let start = Instant::now();
    match share_link_opens_in_a_fresh_profile(&driver, &server.url, tc) {
        Ok(()) => println!(
            "    ok   a share link opens the same case in a fresh profile ({:.1} s)",
            start.elapsed().as_secs_f64()
        ),
        Err(e) => {
            println!("    FAIL share link: {e}");
            failures.push(format!("share link: {e}"));
        }
    }
    match measure_edit_timings(&driver, &server.url, &artifacts.join("timings.json")) {
        Ok(t) => println!("    live-edit timings (reported, not asserted): {t}"),
        Err(e) => failures.push(format!("timings: {e}")),
    }
    // The screenshot shows the engine case as it opens.
    let _ = driver.exec("localStorage.clear()", json!([]));
    let _ = driver.goto(&server.url).and_then(|()| wait_ready(&driver));
    match driver.screenshot() {
        Ok(png) => {
            let file = artifacts.join("plinth.png");
            std::fs::write(&file, png).map_err(|e| e.to_string())?;
            println!("    screenshot: {}", file.display());
        }
        Err(e) => failures.push(format!("screenshot: {e}")),
    }
    driver.quit();
    if failures.is_empty() {
        Ok(())
    } else {
        Err(format!("end-to-end failures:\n  {}", failures.join("\n  ")))
    }
}

type Scenario = fn(&Driver, &str) -> Result<(), String>;

fn each_preset_loads(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    let names = driver.exec(
        "return [...document.querySelectorAll('#preset option')].map(o => o.value)",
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
    let time_after = canvas(driver, "#chart-time")?;
    let sweep_after = canvas(driver, "#chart-sweep")?;
    if time_after.1 == time_before.1 || sweep_after.1 == sweep_before.1 {
        return Err("moving the G slider did not redraw the time and sweep charts".into());
    }
    let field = driver.exec(
        "return document.getElementById('field-soil-shear_modulus').value",
        json!([]),
    )?;
    if field.as_str().unwrap_or("").is_empty() {
        return Err("the G number field did not follow the slider".into());
    }
    no_error_banner(driver)
}

fn malformed_table_is_named_and_kept(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    let reply = driver.exec(
        "const t = document.querySelector('textarea.table-input'); if (!t) return null;
         t.value = '-375\\n-685\\nnot-a-number\\n-1398'; t.dispatchEvent(new Event('input', {bubbles: true}));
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
         const cap = [...document.querySelectorAll('#tables caption')].find(c => c.innerText.includes('time integration'));
         return cap ? cap.closest('table').innerText : null;",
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

/// WebDriver's codes for special keys (W3C WebDriver, "keyboard actions").
const KEY_TAB: &str = "\u{E004}";
const KEY_ARROW_RIGHT: &str = "\u{E014}";

fn keyboard_and_labels(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    // Every control has an accessible name and a place in the tab order.
    let bad = driver.exec(
        "const name = e => (e.getAttribute('aria-label') || '').trim()
           || [...(e.labels || [])].map(l => l.innerText).join('').trim() || (e.innerText || '').trim();
         return [...document.querySelectorAll('input, select, textarea, button')]
           .filter(e => !name(e) || e.tabIndex < 0 || e.disabled)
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

fn share_link_opens_in_a_fresh_profile(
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
        wait_ready(&fresh)?;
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
fn measure_edit_timings(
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
const frame = () => new Promise(r => requestAnimationFrame(() => setTimeout(r, 0)));
// `count` edits of the element `id`, the i-th to `value(el, i)`, one per frame; per edit the
// total (solve + draw), the solve and the draw parts. The element is looked up at each edit,
// since a preset change rebuilds the form.
const edits = async (id, count, value) => {
  const total = [], solve = [], parts = [];
  for (let i = 0; i < count; i++) {
    await frame();
    const el = document.getElementById(id);
    el.value = value(el, i);
    el.dispatchEvent(new Event('input', {bubbles: true}));
    total.push(Number(status.dataset.solveMs) + Number(status.dataset.drawMs));
    solve.push(Number(status.dataset.solveMs));
    parts.push(status.dataset.drawParts);
  }
  return {total, solve, parts};
};
const slide = (el, i) => String(Number(el.min) + (i % 20 + 1) / 21 * (Number(el.max) - Number(el.min)));
const poisson = (el, i) => String(0.28 + 0.002 * (i % 5));
(async () => {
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
        first_plot_ms: Number(status.dataset.firstPlotMs), slider_draw_parts_sample: s.parts[20],
        last_draw_parts: o.parts[o.parts.length - 1], piles_slider_median_ms: med(ps.total),
        piles_other_edit_median_ms: med(po.total)});
})();";
    let v = driver.exec_async(script, json!([]))?;
    std::fs::write(out, serde_json::to_string_pretty(&v).unwrap_or_default())
        .map_err(|e| e.to_string())?;
    Ok(v.to_string())
}

/// Counts non-white pixels of a canvas and hashes its pixels, so "not blank" and "changed" are
/// checked on what was really drawn.
const CANVAS_PROBE: &str = "
const c = document.querySelector(arguments[0]);
if (!c) return null;
const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
let ink = 0, h = 2166136261;
for (let i = 0; i < d.length; i += 4) {
  if (d[i] < 250 || d[i+1] < 250 || d[i+2] < 250) ink++;
  h = Math.imul(h ^ (d[i] | (d[i+1] << 8) | (d[i+2] << 16)), 16777619) >>> 0;
}
return [ink, h];";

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

/// Open the page as a first-time visitor: no autosaved case from an earlier scenario.
fn open_fresh(driver: &Driver, url: &str) -> Result<(), String> {
    driver.goto(url)?;
    driver.exec("localStorage.clear()", json!([]))?;
    driver.goto(url)?;
    wait_ready(driver)
}

fn wait_ready(driver: &Driver) -> Result<(), String> {
    let deadline = Instant::now() + Duration::from_secs(30);
    loop {
        let ready = driver.exec(
            "const s = document.getElementById('status'); return s ? (s.dataset.solveMs || null) : null",
            json!([]),
        )?;
        if !ready.is_null() {
            return Ok(());
        }
        if Instant::now() > deadline {
            let body = driver.exec("return document.body.innerText.slice(0, 500)", json!([]))?;
            return Err(format!(
                "the page never reported a first solve (body text: {body})"
            ));
        }
        std::thread::sleep(Duration::from_millis(100));
    }
}

fn canvas(driver: &Driver, selector: &str) -> Result<(u64, u64), String> {
    let v = driver.exec(CANVAS_PROBE, json!([selector]))?;
    match (
        v.get(0).and_then(Value::as_u64),
        v.get(1).and_then(Value::as_u64),
    ) {
        (Some(ink), Some(hash)) => Ok((ink, hash)),
        _ => Err(format!("no canvas `{selector}` on the page")),
    }
}

fn no_error_banner(driver: &Driver) -> Result<(), String> {
    let banner = driver.exec(
        "const b = document.getElementById('panic-banner'); return b && !b.hidden ? b.innerText : null",
        json!([]),
    )?;
    match banner.as_str() {
        Some(text) => Err(format!("the page shows an error banner: {text}")),
        None => Ok(()),
    }
}

/// A chromedriver process and one browser session.
pub struct Driver {
    base: String,
    child: std::cell::RefCell<Child>,
}

impl Driver {
    fn start(tc: &Toolchain, profile: &str) -> Result<Driver, String> {
        let port = std::net::TcpListener::bind("127.0.0.1:0")
            .and_then(|l| l.local_addr())
            .map_err(|e| format!("no free port for chromedriver: {e}"))?
            .port();
        let child = Command::new(&tc.chromedriver)
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .map_err(|e| format!("cannot start {}: {e}", tc.chromedriver.display()))?;
        let server = format!("http://127.0.0.1:{port}");
        let deadline = Instant::now() + Duration::from_secs(30);
        while ureq::get(&format!("{server}/status")).call().is_err() {
            if Instant::now() > deadline {
                return Err("chromedriver did not answer within 30 s".into());
            }
            std::thread::sleep(Duration::from_millis(100));
        }
        let user_dir = root().join("target").join("e2e").join(profile);
        let _ = std::fs::remove_dir_all(&user_dir);
        let caps = json!({"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": {
                "binary": tc.chromium.to_string_lossy(),
                "args": [
                    "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                    "--disable-quic", "--no-first-run", "--disable-background-networking",
                    "--disable-component-update", "--disable-sync", "--window-size=1280,900",
                    format!("--user-data-dir={}", user_dir.display()),
                ]
            }
        }}});
        let reply = post(&format!("{server}/session"), caps)?;
        let session = reply["sessionId"]
            .as_str()
            .ok_or_else(|| format!("chromedriver gave no session: {reply}"))?;
        Ok(Driver {
            base: format!("{server}/session/{session}"),
            child: std::cell::RefCell::new(child),
        })
    }

    fn goto(&self, url: &str) -> Result<(), String> {
        post(&format!("{}/url", self.base), json!({ "url": url })).map(|_| ())
    }

    fn exec(&self, script: &str, args: Value) -> Result<Value, String> {
        post(
            &format!("{}/execute/sync", self.base),
            json!({ "script": script, "args": args }),
        )
    }

    fn exec_async(&self, script: &str, args: Value) -> Result<Value, String> {
        post(
            &format!("{}/execute/async", self.base),
            json!({ "script": script, "args": args }),
        )
    }

    fn find(&self, css: &str) -> Result<String, String> {
        let v = post(
            &format!("{}/element", self.base),
            json!({ "using": "css selector", "value": css }),
        )
        .map_err(|e| format!("no element `{css}`: {e}"))?;
        v[ELEMENT_KEY]
            .as_str()
            .map(str::to_string)
            .ok_or_else(|| format!("no element `{css}` (WebDriver said {v})"))
    }

    /// Clear the input matching `css` and type `text` into it, as a user replaces a value.
    fn retype(&self, css: &str, text: &str) -> Result<(), String> {
        let element = self.find(css)?;
        self.clear(&element)?;
        self.send_keys(&element, text)
    }

    fn clear(&self, element: &str) -> Result<(), String> {
        post(&format!("{}/element/{element}/clear", self.base), json!({})).map(|_| ())
    }

    /// Real key events, so the page sees `input` events as a user's typing; returns once the page
    /// has applied them (a costly edit makes the next keys coalesce into an animation frame).
    fn send_keys(&self, element: &str, text: &str) -> Result<(), String> {
        post(
            &format!("{}/element/{element}/value", self.base),
            json!({ "text": text }),
        )?;
        let deadline = Instant::now() + Duration::from_secs(10);
        loop {
            let pending = self.exec(
                "const s = document.getElementById('status'); return s ? s.dataset.pending === '1' : false",
                json!([]),
            )?;
            if pending != Value::Bool(true) {
                return Ok(());
            }
            if Instant::now() > deadline {
                return Err("the page still holds a coalesced edit after 10 s".into());
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    /// Key presses to whatever has the focus (W3C WebDriver key actions).
    fn keys(&self, text: &str) -> Result<(), String> {
        let mut actions = Vec::new();
        for c in text.chars() {
            actions.push(json!({"type": "keyDown", "value": c.to_string()}));
            actions.push(json!({"type": "keyUp", "value": c.to_string()}));
        }
        post(
            &format!("{}/actions", self.base),
            json!({"actions": [{"type": "key", "id": "keyboard", "actions": actions}]}),
        )
        .map(|_| ())
    }

    fn set_window(&self, width: u32, height: u32) -> Result<(), String> {
        post(
            &format!("{}/window/rect", self.base),
            json!({"width": width, "height": height}),
        )
        .map(|_| ())
    }

    fn screenshot(&self) -> Result<Vec<u8>, String> {
        use base64::Engine as _;
        let v = get(&format!("{}/screenshot", self.base))?;
        let b64 = v.as_str().ok_or("the screenshot reply holds no image")?;
        base64::engine::general_purpose::STANDARD
            .decode(b64)
            .map_err(|e| format!("screenshot is not base64: {e}"))
    }

    fn quit(&self) {
        let _ = ureq::delete(&self.base).call();
        let _ = self.child.borrow_mut().kill();
        let _ = self.child.borrow_mut().wait();
    }
}

fn post(url: &str, body: Value) -> Result<Value, String> {
    reply(ureq::post(url).send_json(body))
}

fn get(url: &str) -> Result<Value, String> {
    reply(ureq::get(url).call())
}

fn reply(result: Result<ureq::Response, ureq::Error>) -> Result<Value, String> {
    match result {
        Ok(resp) => {
            let v: Value = resp
                .into_json()
                .map_err(|e| format!("bad WebDriver reply: {e}"))?;
            Ok(v["value"].clone())
        }
        Err(ureq::Error::Status(code, resp)) => {
            let v: Value = resp.into_json().unwrap_or(Value::Null);
            Err(format!(
                "WebDriver error {code}: {}",
                v["value"]["message"].as_str().unwrap_or("(no message)")
            ))
        }
        Err(e) => Err(format!("WebDriver request failed: {e}")),
    }
}
