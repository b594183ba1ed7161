//! Issue 13: the G sweep off the main thread, in a Web Worker: drawn in stages, a newer edit supersedes older work, a stale answer is never drawn, long work shows its progress, and a page whose worker cannot start computes in idle time.

use super::driver::{canvas, no_error_banner, open_fresh, text_of, wait_ready, Driver};
use super::Scenario;
use serde_json::{json, Value};
use std::time::{Duration, Instant};

/// The scenarios, in the order they run.
pub(super) const SCENARIOS: &[(&str, Scenario)] = &[
    (
        "the G sweep is computed by a worker thread and drawn complete",
        worker_draws_the_sweep,
    ),
    (
        "a burst of edits computes only the last sweep fully",
        burst_computes_only_the_last,
    ),
    (
        "an edit during a long sweep shows its progress, discards the old answer and draws the new one",
        edit_during_a_long_sweep,
    ),
    (
        "a sweep answer arriving after the case became invalid is not drawn, and the problem is shown",
        answer_after_invalid_is_not_drawn,
    ),
    (
        "without a worker the sweep is computed in idle time",
        fallback_without_a_worker,
    ),
];

/// The page's sweep attributes on the status line.
struct SweepState {
    engine: String,
    revision: u64,
    running: bool,
    stage: String,
    discarded: u64,
    completed: Vec<u64>,
}

fn sweep_state(driver: &Driver) -> Result<SweepState, String> {
    let v = driver.exec(
        "const d = document.getElementById('status').dataset;
         return [d.sweepEngine || '', d.sweepRevision || '0', d.sweepRunning || '1', d.sweepStage || '',
                 d.sweepDiscarded || '0', d.sweepCompleted || ''];",
        json!([]),
    )?;
    let s = |i: usize| v[i].as_str().unwrap_or_default().to_string();
    Ok(SweepState {
        engine: s(0),
        revision: s(1).parse().unwrap_or(0),
        running: s(2) == "1",
        stage: s(3),
        discarded: s(4).parse().unwrap_or(0),
        completed: s(5)
            .split_whitespace()
            .filter_map(|r| r.parse().ok())
            .collect(),
    })
}

/// Wait until the current request's sweep is complete (at most `seconds`).
fn wait_complete(driver: &Driver, seconds: u64) -> Result<SweepState, String> {
    let deadline = Instant::now() + Duration::from_secs(seconds);
    loop {
        let state = sweep_state(driver)?;
        if !state.running && state.completed.contains(&state.revision) {
            return Ok(state);
        }
        if Instant::now() > deadline {
            return Err(format!(
                "the sweep did not complete within {seconds} s (engine {}, revision {}, stage '{}', completed {:?})",
                state.engine, state.revision, state.stage, state.completed
            ));
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// Choose `value` in the select `id` and wait until the page has applied it: after a costly edit
/// the next one waits for an animation frame (`data-pending`), and the revision read before that
/// would be the previous edit's.
fn choose_applied(driver: &Driver, id: &str, value: &str) -> Result<(), String> {
    super::driver::choose(driver, id, value)?;
    let deadline = Instant::now() + Duration::from_secs(20);
    loop {
        let pending = driver.exec(
            "return document.getElementById('status').dataset.pending === '1'",
            json!([]),
        )?;
        if pending != Value::Bool(true) {
            return Ok(());
        }
        if Instant::now() > deadline {
            return Err(format!(
                "choosing {value} in #{id} was not applied within 20 s"
            ));
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Set the field `id` to `value` and commit it, as typing and Enter do, inside the page.
pub(super) const EDIT: &str = "const edit = (id, value) => { const e = document.getElementById(id);
  e.value = value; e.dispatchEvent(new Event('input', {bubbles: true}));
  e.dispatchEvent(new Event('change', {bubbles: true})); };";

fn worker_draws_the_sweep(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    let state = wait_complete(driver, 20)?;
    if state.engine != "worker" {
        return Err(format!(
            "the sweep engine is '{}', not the worker",
            state.engine
        ));
    }
    let (ink, _) = canvas(driver, "#chart-sweep")?;
    if ink < 2000 {
        return Err(format!("the sweep chart looks blank ({ink} drawn pixels)"));
    }
    let note = text_of(driver, "#sweep-note")?;
    if !note.is_empty() {
        return Err(format!("a complete sweep still says '{note}'"));
    }
    let busy = driver.exec(
        "return document.getElementById('chart-sweep-figure').getAttribute('aria-busy')",
        json!([]),
    )?;
    if busy != json!("false") {
        return Err(format!("the complete sweep's figure is aria-busy={busy}"));
    }
    no_error_banner(driver)
}

fn burst_computes_only_the_last(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    choose_applied(driver, "preset", "paper-piles")?;
    // Novak's impedances at every harmonic: a sweep of about a tenth of a second, longer than
    // the frame between two edits of a burst.
    choose_applied(driver, "field-piles-impedance", "frequency_dependent")?;
    let before = wait_complete(driver, 30)?;
    // Five edits, one per animation frame, as a quick succession of typed values delivers them.
    driver.exec_async(
        &format!(
            "const done = arguments[arguments.length - 1]; {EDIT}
             const frame = () => new Promise(r => requestAnimationFrame(() => setTimeout(r, 0)));
             (async () => {{
               for (const v of ['0.26', '0.27', '0.29', '0.31', '0.33']) {{
                 await frame(); edit('field-soil-poisson_ratio', v);
               }}
               done(null);
             }})();"
        ),
        json!([]),
    )?;
    let after = wait_complete(driver, 30)?;
    if after.revision < before.revision + 5 {
        return Err(format!(
            "five edits made {} requests",
            after.revision - before.revision
        ));
    }
    let older: Vec<u64> = after
        .completed
        .iter()
        .copied()
        .filter(|r| *r > before.revision && *r < after.revision)
        .collect();
    if !older.is_empty() {
        return Err(format!(
            "superseded requests {older:?} were computed to the end"
        ));
    }
    no_error_banner(driver)
}

fn edit_during_a_long_sweep(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    choose_applied(driver, "preset", "paper-piles")?;
    wait_complete(driver, 20)?;
    // Novak's impedances at every harmonic, over the parabolic profile's finite elements: tens of
    // milliseconds a value, seconds for the sweep.
    choose_applied(driver, "field-piles-impedance", "frequency_dependent")?;
    wait_complete(driver, 30)?;
    choose_applied(driver, "field-piles-soil_profile", "parabolic")?;
    let long = sweep_state(driver)?;
    let deadline = Instant::now() + Duration::from_secs(20);
    let shown = loop {
        let v = driver.exec(
            "const p = document.getElementById('sweep-progress');
             return p.hidden ? null : [p.value, p.max, document.getElementById('sweep-note').innerText];",
            json!([]),
        )?;
        if !v.is_null() {
            break v;
        }
        if Instant::now() > deadline {
            return Err("a sweep running for seconds shows no progress bar".into());
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    let note = shown[2].as_str().unwrap_or_default();
    if !note.contains("Updating the sweep") || !note.contains(" of ") {
        return Err(format!("the long sweep's note says '{note}'"));
    }
    let (ink, _) = canvas(driver, "#chart-sweep")?;
    if ink < 2000 {
        return Err(format!(
            "the sweep chart is blank while it updates ({ink} drawn pixels)"
        ));
    }
    // The edit during the long sweep: back to constant impedances.
    choose_applied(driver, "field-piles-impedance", "constant")?;
    let after = wait_complete(driver, 20)?;
    if after.completed.contains(&long.revision) {
        return Err("the superseded long sweep was computed to the end".into());
    }
    if after.discarded == long.discarded {
        return Err("no reply of the superseded sweep was discarded".into());
    }
    let hidden = driver.exec(
        "return document.getElementById('sweep-progress').hidden",
        json!([]),
    )?;
    if hidden != Value::Bool(true) {
        return Err("the progress bar stays after the sweep completed".into());
    }
    no_error_banner(driver)
}

fn answer_after_invalid_is_not_drawn(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    wait_complete(driver, 20)?;
    let draws = || {
        driver
            .exec(
                "return document.getElementById('status').dataset.sweepDraws || '0'",
                json!([]),
            )
            .map(|v| v.as_str().unwrap_or("0").to_string())
    };
    let drawn = draws()?;
    // A valid edit (a new request), then at once an impossible Poisson's ratio: the first
    // request's answers arrive after the case became invalid.
    driver.exec(
        &format!(
            "{EDIT} edit('field-soil-poisson_ratio', '0.31'); edit('field-soil-poisson_ratio', '0.7');"
        ),
        json!([]),
    )?;
    std::thread::sleep(Duration::from_millis(1500));
    let state = sweep_state(driver)?;
    if state.running {
        return Err("a sweep is still running for an invalid case".into());
    }
    let problem = text_of(driver, "#field-soil-poisson_ratio-problem").unwrap_or_default();
    if problem.is_empty() {
        return Err("the invalid Poisson's ratio shows no problem next to its field".into());
    }
    let title_stale = driver.exec(
        "return document.getElementById('status').dataset.stale",
        json!([]),
    )?;
    if title_stale != json!("1") {
        return Err("the results are not marked stale".into());
    }
    let now = draws()?;
    if now != drawn {
        return Err(format!(
            "replies of the sweep were drawn after the case became invalid ({drawn} draws before, {now} after)"
        ));
    }
    no_error_banner(driver)
}

fn fallback_without_a_worker(driver: &Driver, url: &str) -> Result<(), String> {
    // Before any script of the page runs, workers become impossible to start.
    let id = driver.cdp(
        "Page.addScriptToEvaluateOnNewDocument",
        json!({"source": "window.Worker = function () { throw new Error('workers are blocked'); };"}),
    )?;
    let result = (|| {
        open_fresh(driver, url)?;
        let state = wait_complete(driver, 30)?;
        if state.engine != "main thread" {
            return Err(format!("the engine is '{}' without workers", state.engine));
        }
        let (ink, _) = canvas(driver, "#chart-sweep")?;
        if ink < 2000 {
            return Err(format!("the sweep chart looks blank ({ink} drawn pixels)"));
        }
        driver.exec(
            &format!("{EDIT} edit('field-soil-poisson_ratio', '0.3');"),
            json!([]),
        )?;
        wait_complete(driver, 30)?;
        no_error_banner(driver)
    })();
    let identifier = id["identifier"].clone();
    driver.cdp(
        "Page.removeScriptToEvaluateOnNewDocument",
        json!({ "identifier": identifier }),
    )?;
    driver.goto(url)?;
    wait_ready(driver)?;
    result
}

/// Issue 13's budgets, measured (reported, not asserted): the time from an edit to its sweep
/// complete (`data-sweep-ms`: the request sent to the complete answer drawn), seven edits each
/// on the block and the pile case; and the main thread's long tasks (> 50 ms, a
/// PerformanceObserver) during a 5 s drag of the G slider, one move per frame, on each case.
pub(super) fn measure_sweep_timings(
    driver: &Driver,
    url: &str,
    out: &std::path::Path,
) -> Result<String, String> {
    open_fresh(driver, url)?;
    wait_complete(driver, 20)?;
    let script = format!(
        "const done = arguments[arguments.length - 1]; {EDIT}
const status = document.getElementById('status');
const med = xs => {{ const a = [...xs].sort((p, q) => p - q); return a[Math.floor(a.length / 2)]; }};
const frame = () => new Promise(r => requestAnimationFrame(() => setTimeout(r, 0)));
const complete = () => new Promise(r => {{
  const check = () => (status.dataset.sweepRunning === '0'
      && (status.dataset.sweepCompleted || '').split(' ').includes(status.dataset.sweepRevision))
      ? r() : setTimeout(check, 1);
  check();
}});
const sweeps = async (n) => {{
  const ms = [];
  for (let i = 0; i < n; i++) {{
    await frame();
    edit('field-soil-poisson_ratio', String(0.28 + 0.002 * (i % 5)));
    await complete();
    ms.push(Number(status.dataset.sweepMs));
  }}
  return ms;
}};
const drag = async (seconds) => {{
  const long = [];
  const observer = new PerformanceObserver(list => list.getEntries().forEach(e => long.push(e.duration)));
  observer.observe({{type: 'longtask'}});
  const end = performance.now() + 1000 * seconds;
  let i = 0, costliest = 0;
  while (performance.now() < end) {{
    await new Promise(r => requestAnimationFrame(r));
    const el = document.getElementById('g-slider');
    el.value = String(Number(el.min) + ((i++ % 40) + 1) / 41 * (Number(el.max) - Number(el.min)));
    el.dispatchEvent(new Event('input', {{bubbles: true}}));
    // The edit applied in the frame before (slider moves are applied at the next frame); the
    // first reading is the edit before the drag.
    if (i > 1) costliest = Math.max(costliest, Number(status.dataset.solveMs) + Number(status.dataset.drawMs));
  }}
  await frame();
  observer.disconnect();
  return {{moves: i, long_tasks: long.length, longest_ms: long.length ? Math.max(...long) : 0,
           costliest_edit_ms: costliest}};
}};
(async () => {{
  const block = await sweeps(7);
  const block_drag = await drag(5);
  const preset = document.getElementById('preset');
  preset.value = 'paper-piles';
  preset.dispatchEvent(new Event('change', {{bubbles: true}}));
  await complete();
  const piles = await sweeps(7);
  const piles_drag = await drag(5);
  done({{engine: status.dataset.sweepEngine, block_sweep_ms: block, block_sweep_median_ms: med(block),
         piles_sweep_ms: piles, piles_sweep_median_ms: med(piles), block_drag, piles_drag}});
}})();"
    );
    let v = driver.exec_async(&script, json!([]))?;
    std::fs::write(out, serde_json::to_string_pretty(&v).unwrap_or_default())
        .map_err(|e| e.to_string())?;
    Ok(v.to_string())
}
