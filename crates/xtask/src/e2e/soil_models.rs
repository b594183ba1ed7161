//! Issue 14: the soil model under the block, switched on the page: the schema's select, every chart that depends on the soil redrawn, no error; the comparison of the four models and its buttons.

use super::driver::{
    canvas, choose, no_error_banner, open_fresh, table_rows, value_of, wait_within, Driver,
};
use super::Scenario;
use serde_json::json;
use std::time::{Duration, Instant};

/// The scenarios, in the order they run.
pub(super) const SCENARIOS: &[(&str, Scenario)] = &[
    (
        "switching the soil model to Gazetas redraws every soil chart, in both impedance modes",
        switch_model,
    ),
    (
        "every soil model redraws the soil charts; the comparison fills for all four, draws every model's G sweep of the DOF chosen, and a model's button switches the case to it",
        compare_models,
    ),
    (
        "each soil model's G sweep completes on the worker, in both impedance modes (timed)",
        time_models,
    ),
];

/// Each model's G sweep on the worker (101 values and the peaks), its page timer
/// (`data-sweep-ms`, the request sent to the complete answer drawn), three edits each: the cost
/// of each model in the page (BENCHMARKS.md, issue 14).
fn time_models(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    let mut report = Vec::new();
    for (model, _) in MODELS {
        choose(driver, "field-soil-model", model)?;
        for impedance in ["constant", "frequency_dependent"] {
            choose(driver, "field-soil-impedance", impedance)?;
            // A choice may rebuild the form: its sweep complete first, then each edit made in
            // one script (no element held across a rebuild).
            wait_sweep(driver)?;
            let mut times = Vec::new();
            for poisson in ["0.31", "0.32", "0.3"] {
                driver.exec(
                    "const f = document.getElementById('field-soil-poisson_ratio'); f.value = arguments[0];
                     f.dispatchEvent(new Event('input', {bubbles: true}));
                     f.dispatchEvent(new Event('change', {bubbles: true}));",
                    json!([poisson]),
                )?;
                // The edit is applied in the next frame; then its request is the current one.
                std::thread::sleep(Duration::from_millis(100));
                wait_sweep(driver)?;
                let ms = driver.exec(
                    "return document.getElementById('status').dataset.sweepMs",
                    json!([]),
                )?;
                times.push(ms.as_str().unwrap_or("?").to_string());
            }
            report.push(format!("{model} {impedance}: {} ms", times.join(", ")));
        }
    }
    println!(
        "      G sweep complete on the worker: {}",
        report.join("; ")
    );
    no_error_banner(driver)
}

/// The models in the page's order, with the names the comparison shows.
const MODELS: [(&str, &str); 4] = [
    ("richart_lysmer", "Richart–Lysmer"),
    ("gazetas_1991", "Gazetas (1991)"),
    ("pais_kausel_1988", "Pais & Kausel (1988)"),
    ("veletsos_verbic_1973", "Veletsos & Verbic (1973)"),
];

/// The comparison's first table: each row's cells' text (the header row first), by textContent
/// (a table out of view is not rendered).
fn comparison_rows(driver: &Driver) -> Result<Vec<Vec<String>>, String> {
    table_rows(driver, "#soil-comparison-tables")
}

/// The comparison once `done` holds of it, or an error after 20 s.
fn comparison_when(
    driver: &Driver,
    what: &str,
    done: impl Fn(&[Vec<String>]) -> bool,
) -> Result<Vec<Vec<String>>, String> {
    let deadline = Instant::now() + Duration::from_secs(20);
    loop {
        let rows = comparison_rows(driver)?;
        if done(&rows) {
            return Ok(rows);
        }
        if Instant::now() > deadline {
            return Err(format!(
                "the soil-model comparison: {what} (rows: {rows:?})"
            ));
        }
        std::thread::sleep(Duration::from_millis(100));
    }
}

fn click(driver: &Driver, css: &str) -> Result<(), String> {
    let ok = driver.exec(
        "const e = document.querySelector(arguments[0]); if (!e) return false; e.click(); return true;",
        json!([css]),
    )?;
    if ok == json!(true) {
        Ok(())
    } else {
        Err(format!("no `{css}` to click"))
    }
}

fn compare_models(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    let start = charts(driver)?;
    let mut before = start.clone();
    for (key, _) in &MODELS[1..] {
        choose(driver, "field-soil-model", key)?;
        let changed = |now: &[(u64, u64)]| now.iter().zip(&before).all(|(n, b)| n.1 != b.1);
        let now = charts_when(driver, changed)?;
        for ((name, b), n) in SOIL_CHARTS.iter().zip(&before).zip(&now) {
            if b.1 == n.1 || n.0 < 1000 {
                return Err(format!(
                    "{name} did not change to {key}, or is blank ({} pixels)",
                    n.0
                ));
            }
        }
        no_error_banner(driver)?;
        before = now;
    }
    choose(driver, "field-soil-model", "richart_lysmer")?;
    charts_when(driver, |now| {
        now.iter().zip(&start).all(|(n, b)| n.1 == b.1)
    })?;
    // On demand: the four models side by side, the case's marked, six frequencies each.
    click(driver, "#compare-soil")?;
    let clicked = Instant::now();
    let filled = |rows: &[Vec<String>]| {
        rows.len() == 5
            && MODELS.iter().zip(&rows[1..]).all(|((_, title), r)| {
                r[0].starts_with(title) && r[1].split(", ").count() == 6 && r.len() == 2
            })
    };
    let rows = comparison_when(driver, "not filled for the four models", filled)?;
    // What the comparison cost the main thread (the page's own timer of that update): on demand,
    // never per edit (BENCHMARKS.md, issue 14).
    let cost = driver.exec(
        "return document.getElementById('status').dataset.solveMs",
        json!([]),
    )?;
    println!("    soil-model comparison: {cost} ms on the main thread (the click; computed on the worker)");
    let own_button = driver.exec(
        "return document.querySelector(\"button[data-soil-model='richart_lysmer']\") !== null",
        json!([]),
    )?;
    if !rows[1][0].contains("(this case)") || own_button == json!(true) {
        return Err(format!(
            "Richart–Lysmer is not marked as the case's model: {:?}",
            rows[1]
        ));
    }
    if rows[1][1] == rows[3][1] {
        return Err("Richart–Lysmer and Pais & Kausel show the same frequencies".into());
    }
    // The named points' motion: the combined C.G. first, a row per model, six DOFs each.
    let points = driver.exec(
        "const t = document.querySelectorAll('#soil-comparison-tables table')[1];
         return t ? [...t.querySelectorAll('tr')].slice(1, 5).map(r => [...r.children].map(c => c.textContent)) : [];",
        json!([]),
    )?;
    let points: Vec<Vec<String>> = serde_json::from_value(points).map_err(|e| e.to_string())?;
    let cg_rows = points.len() == 4
        && points.iter().zip(&MODELS).all(|(r, (_, title))| {
            r.len() == 8 && r[0] == "combined C.G." && r[1] == *title && r[2].contains(" / ")
        });
    if !cg_rows || points[0][2..] == points[2][2..] {
        return Err(format!(
            "the named points' table does not compare the models: {points:?}"
        ));
    }
    // Every model's G sweep of one DOF, the other models' from the worker after the table; the
    // DOF chosen in its caption redraws it.
    let swept = compare_chart_when(driver, "not drawn", |_| true)?;
    println!(
        "    soil-model comparison: its G sweep chart first drawn {:.2} s after the click (wall clock)",
        clicked.elapsed().as_secs_f64()
    );
    choose(driver, "compare-dof", "theta_y")?;
    let rotation = compare_chart_when(driver, "not redrawn for θy", |c| c.1 != swept.1)?;
    // One click on Pais & Kausel's row makes it the case's model; undo brings the seed's back.
    click(driver, "button[data-soil-model='pais_kausel_1988']")?;
    compare_chart_when(driver, "not redrawn for Pais & Kausel's case", |c| {
        c.1 != rotation.1
    })?;
    comparison_when(
        driver,
        "Pais & Kausel not marked after its button",
        |rows| rows.len() == 5 && rows[3][0].contains("(this case)"),
    )?;
    let model = value_of(driver, "#field-soil-model")?;
    if model != "pais_kausel_1988" {
        return Err(format!("after its button the soil model reads '{model}'"));
    }
    click(driver, "#undo")?;
    comparison_when(driver, "Richart–Lysmer not marked after undo", |rows| {
        rows.len() == 5 && rows[1][0].contains("(this case)")
    })?;
    no_error_banner(driver)
}

/// The comparison's chart (ink, hash) once it is shown with ink and `done` holds of it, or an
/// error after 30 s.
fn compare_chart_when(
    driver: &Driver,
    what: &str,
    done: impl Fn((u64, u64)) -> bool,
) -> Result<(u64, u64), String> {
    let mut now = (0, 0);
    let what = format!("the soil models' G sweep chart: {what}");
    wait_within(30, &what, || {
        let shown = driver.exec(
            "const f = document.getElementById('chart-compare-figure'); return !!f && !f.hidden;",
            json!([]),
        )?;
        now = canvas(driver, "#chart-compare")?;
        Ok(shown == json!(true) && now.0 > 1000 && done(now))
    })?;
    Ok(now)
}

/// The charts the soil changes: the response in time, the G sweep, the resonance picture.
const SOIL_CHARTS: [&str; 3] = ["#chart-time", "#chart-sweep", "#chart-resonance"];

/// Wait until the sweep of the current revision is complete (the worker's status attributes).
fn wait_sweep(driver: &Driver) -> Result<(), String> {
    let deadline = Instant::now() + Duration::from_secs(60);
    loop {
        let done = driver.exec(
            "const d = document.getElementById('status').dataset;
             return d.sweepRunning === '0' && (d.sweepCompleted || '').split(' ').includes(d.sweepRevision);",
            json!([]),
        )?;
        if done == json!(true) {
            return Ok(());
        }
        if Instant::now() > deadline {
            return Err("the G sweep did not complete within 60 s".into());
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn charts(driver: &Driver) -> Result<Vec<(u64, u64)>, String> {
    wait_sweep(driver)?;
    SOIL_CHARTS.iter().map(|c| canvas(driver, c)).collect()
}

/// The soil charts once `done` holds of them (the charts after the first are drawn in a later
/// task than the edit's), or as they are after 10 s.
fn charts_when(
    driver: &Driver,
    done: impl Fn(&[(u64, u64)]) -> bool,
) -> Result<Vec<(u64, u64)>, String> {
    let deadline = Instant::now() + Duration::from_secs(10);
    loop {
        let now = charts(driver)?;
        if done(&now) || Instant::now() > deadline {
            return Ok(now);
        }
        std::thread::sleep(Duration::from_millis(100));
    }
}

fn switch_model(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    let model = value_of(driver, "#field-soil-model")?;
    if model != "richart_lysmer" {
        return Err(format!("the engine case's soil model reads '{model}'"));
    }
    let before = charts(driver)?;
    let (load, plan) = (
        canvas(driver, "#chart-load")?,
        canvas(driver, "#chart-plan")?,
    );
    choose(driver, "field-soil-model", "gazetas_1991")?;
    let changed = |now: &[(u64, u64)]| now.iter().zip(&before).all(|(n, b)| n.1 != b.1);
    let gazetas = charts_when(driver, changed)?;
    for ((name, b), g) in SOIL_CHARTS.iter().zip(&before).zip(&gazetas) {
        if b.1 == g.1 {
            return Err(format!("{name} did not change with the soil model"));
        }
        if g.0 < 1000 {
            return Err(format!(
                "{name} looks blank on Gazetas' soil ({} pixels)",
                g.0
            ));
        }
    }
    // The load and the plan do not depend on the soil.
    if canvas(driver, "#chart-load")? != load || canvas(driver, "#chart-plan")? != plan {
        return Err("the load or plan chart changed with the soil model".into());
    }
    no_error_banner(driver)?;
    choose(driver, "field-soil-impedance", "frequency_dependent")?;
    let every_harmonic = charts_when(driver, |now| now[0].1 != gazetas[0].1)?;
    if every_harmonic[0].1 == gazetas[0].1 {
        return Err("the time chart did not change with frequency-dependent impedances".into());
    }
    no_error_banner(driver)?;
    // The engine's harmonics reach a0 ≈ 22 on the seed's soil: both warnings are shown.
    let page = driver.exec("return document.body.innerText", json!([]))?;
    let page = page.as_str().unwrap_or("");
    if !(page.contains("at the reference frequency") && page.contains("beyond a0 = 2")) {
        return Err("the page does not say that Gazetas' soil is taken at a reference frequency or beyond its charts".into());
    }
    // And back: the seed's charts again.
    choose(driver, "field-soil-impedance", "constant")?;
    choose(driver, "field-soil-model", "richart_lysmer")?;
    let same = |now: &[(u64, u64)]| now.iter().zip(&before).all(|(n, b)| n.1 == b.1);
    let back = charts_when(driver, same)?;
    if back.iter().map(|c| c.1).ne(before.iter().map(|c| c.1)) {
        return Err("back on Richart–Lysmer, the charts are not those of the start".into());
    }
    no_error_banner(driver)
}
