//! Issue 16: the animated 3-D view in a real browser: play, pause, scrub (the time chart's
//! cursor, on its own canvas over the chart, follows), a click on the time chart, a mode clicked
//! in its table, rotation by keys, drag and presets; screenshots of its canvas differ over time
//! and are not blank; a frame's draw time (the page's own timer, median over a played period)
//! under 4 ms.

use super::driver::{canvas, no_error_banner, open_fresh, value_of, wait_for, Driver};
use super::Scenario;
use serde_json::{json, Value};
use std::time::Duration;

/// The scenarios, in the order they run.
pub(super) const SCENARIOS: &[(&str, Scenario)] = &[
    (
        "the 3-D view plays, pauses, scrubs with the time chart's cursor, animates a clicked mode and turns",
        play_pause_scrub_mode_rotate,
    ),
    (
        "the 3-D view draws a frame in under 4 ms (median over a played period)",
        frame_time,
    ),
];

/// The performance bound for one frame of the 3-D view (ms).
const FRAME_BUDGET_MS: f64 = 4.0;

/// A PNG of the 3-D canvas's region of the screen (CDP `Page.captureScreenshot` with a clip).
fn shot(driver: &Driver) -> Result<String, String> {
    let r = driver.exec(
        "const r = document.getElementById('scene3d').getBoundingClientRect();
         return [r.left + window.scrollX, r.top + window.scrollY, r.width, r.height];",
        json!([]),
    )?;
    let n = |i: usize| r.get(i).and_then(Value::as_f64).unwrap_or(0.0);
    let v = driver.cdp(
        "Page.captureScreenshot",
        json!({"format": "png", "clip": {"x": n(0), "y": n(1), "width": n(2), "height": n(3), "scale": 1}}),
    )?;
    v.get("data")
        .and_then(Value::as_str)
        .map(str::to_string)
        .ok_or_else(|| format!("the screenshot reply holds no image: {v}"))
}

/// Click the element matching `css` (a user's click: the page's delegated listeners see it).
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

fn time_value(driver: &Driver) -> Result<f64, String> {
    let v = value_of(driver, "#motion-time")?;
    v.parse()
        .map_err(|_| format!("the time scrubber's value `{v}` is not a number"))
}

fn open_view(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    // Out of view it is not drawn: scrolled into view (again while the results above it are
    // laid out), it is drawn in the next frame.
    wait_for("the 3-D view has no scene", || {
        let v = driver.exec(
            "const c = document.getElementById('scene3d'); c.scrollIntoView({block: 'center'});
             return document.getElementById('scene3d-figure').dataset.hasScene",
            json!([]),
        )?;
        Ok(v == json!("1"))
    })?;
    wait_for("the 3-D view is not drawn once in view", || {
        Ok(canvas(driver, "#scene3d")?.0 >= 2000)
    })
}

fn play_pause_scrub_mode_rotate(driver: &Driver, url: &str) -> Result<(), String> {
    open_view(driver, url)?;
    let (ink, paused_hash) = canvas(driver, "#scene3d")?;
    if ink < 2000 {
        return Err(format!("the 3-D view is nearly blank ({ink} inked pixels)"));
    }
    if text(driver, "#motion-play")? != "Play" {
        return Err("the 3-D view does not open paused".into());
    }
    // Play: the time moves, the picture and the time chart's cursor with it.
    let first = shot(driver)?;
    let (_, chart0) = canvas(driver, "#chart-time-cursor")?;
    click(driver, "#motion-play")?;
    let t0 = time_value(driver)?;
    std::thread::sleep(Duration::from_millis(600));
    let t1 = time_value(driver)?;
    if t1 == t0 {
        return Err(format!("playing for 0.6 s left t at {t0} s"));
    }
    let second = shot(driver)?;
    if second == first {
        return Err("two screenshots of the playing view 0.6 s apart are the same".into());
    }
    if canvas(driver, "#chart-time-cursor")?.1 == chart0 {
        return Err("the time chart's cursor did not move while playing".into());
    }
    // Pause: nothing moves.
    click(driver, "#motion-play")?;
    std::thread::sleep(Duration::from_millis(100));
    let (t2, h2) = (time_value(driver)?, canvas(driver, "#scene3d")?.1);
    std::thread::sleep(Duration::from_millis(400));
    if time_value(driver)? != t2 || canvas(driver, "#scene3d")?.1 != h2 {
        return Err("the paused view still moves".into());
    }
    if h2 == paused_hash {
        return Err("the view after playing is the view at t = 0".into());
    }
    // Scrub to half the period: the cursor of the time chart and the 3-D view move there.
    let chart1 = canvas(driver, "#chart-time-cursor")?.1;
    let half = driver.exec(
        "const i = document.getElementById('motion-time'); const t = Number(i.max) / 2;
         i.value = t; i.dispatchEvent(new Event('input', {bubbles: true})); return t;",
        json!([]),
    )?;
    let half = half.as_f64().ok_or("the scrubber has no max")?;
    if (time_value(driver)? - half).abs() > 1e-9 * half.max(1.0) {
        return Err(format!("the scrubber did not keep t = {half} s"));
    }
    if canvas(driver, "#chart-time-cursor")?.1 == chart1 {
        return Err("scrubbing did not move the time chart's cursor".into());
    }
    if canvas(driver, "#scene3d")?.1 == h2 {
        return Err("scrubbing did not move the 3-D view".into());
    }
    let said = text(driver, "#motion-time-text")?;
    if !said.starts_with("t = ") || !said.ends_with(" s") {
        return Err(format!("the time is said as `{said}`"));
    }
    // A click on the time chart, a quarter of the way along, moves the scrubber (one `t`).
    driver.exec(
        "const c = document.getElementById('chart-time'); const r = c.getBoundingClientRect();
         c.dispatchEvent(new MouseEvent('click', {bubbles: true,
           clientX: r.left + 0.3 * r.width, clientY: r.top + r.height / 2}));",
        json!([]),
    )?;
    let t3 = time_value(driver)?;
    if (t3 - half).abs() < 1e-12 {
        return Err("a click on the time chart did not move the 3-D view's time".into());
    }
    // A click on the first row of the modes table animates mode 1, playing.
    driver.exec(
        "document.getElementById('scene3d').scrollIntoView({block: 'center'});
         const t = [...document.querySelectorAll('#tables table')]
           .find(t => t.querySelector('caption').textContent.startsWith('Undamped natural'));
         t.querySelectorAll('tr')[1].querySelector('td').click();",
        json!([]),
    )?;
    if value_of(driver, "#motion-mode")? != "0" {
        return Err("clicking mode 1's row did not choose it in the view".into());
    }
    let caption = text(driver, "#scene3d-caption")?;
    if !caption.starts_with("Mode 1 alone: ") || !caption.contains(" Hz, mostly ") {
        return Err(format!("the mode is captioned `{caption}`"));
    }
    let a = shot(driver)?;
    std::thread::sleep(Duration::from_millis(400));
    if shot(driver)? == a {
        return Err("the animated mode does not move".into());
    }
    click(driver, "#motion-play")?;
    // Turn: arrow keys on the focused canvas, a drag, a preset; each changes the picture.
    let mut seen = vec![canvas(driver, "#scene3d")?.1];
    driver.exec("document.getElementById('scene3d').focus()", json!([]))?;
    driver.keys("\u{E012}\u{E012}\u{E013}")?; // ← ← ↑
    seen.push(canvas(driver, "#scene3d")?.1);
    driver.exec(
        "const c = document.getElementById('scene3d'); const r = c.getBoundingClientRect();
         const at = (type, dx, b) => (type === 'mousedown' ? c : window).dispatchEvent(new MouseEvent(type,
           {bubbles: true, buttons: b, clientX: r.left + 100 + dx, clientY: r.top + 100}));
         at('mousedown', 0, 1); at('mousemove', 40, 1); at('mousemove', 80, 1); at('mouseup', 80, 0);",
        json!([]),
    )?;
    seen.push(canvas(driver, "#scene3d")?.1);
    click(driver, "#motion-view-plan")?;
    seen.push(canvas(driver, "#scene3d")?.1);
    driver.keys("+")?;
    seen.push(canvas(driver, "#scene3d")?.1);
    for w in seen.windows(2) {
        if w[0] == w[1] {
            return Err(format!(
                "a turn or zoom left the picture as it was ({seen:?})"
            ));
        }
    }
    no_error_banner(driver)
}

fn text(driver: &Driver, css: &str) -> Result<String, String> {
    let v = driver.exec(
        "const e = document.querySelector(arguments[0]); return e ? e.textContent : null",
        json!([css]),
    )?;
    v.as_str()
        .map(str::to_string)
        .ok_or_else(|| format!("no `{css}` on the page"))
}

fn frame_time(driver: &Driver, url: &str) -> Result<(), String> {
    open_view(driver, url)?;
    // A trace too, so the frame draws everything it can.
    driver.exec(
        "const s = document.getElementById('motion-trace'); s.value = s.options[1].value;
         s.dispatchEvent(new Event('change', {bubbles: true}));",
        json!([]),
    )?;
    click(driver, "#motion-play")?;
    let mut median = Value::Null;
    wait_for("no period was played (no frame median)", || {
        median = driver.exec(
            "const c = document.getElementById('scene3d');
             return c.dataset.frameMedianMs ? [Number(c.dataset.frameMedianMs), Number(c.dataset.frameCount)] : null",
            json!([]),
        )?;
        Ok(!median.is_null())
    })?;
    click(driver, "#motion-play")?;
    // The view as it stopped, for people to look at (target/e2e/scene3d.png).
    {
        use base64::Engine as _;
        let png = base64::engine::general_purpose::STANDARD
            .decode(shot(driver)?)
            .map_err(|e| format!("the screenshot is not base64: {e}"))?;
        let file = crate::run::root().join("target/e2e/scene3d.png");
        std::fs::write(&file, png).map_err(|e| format!("{}: {e}", file.display()))?;
    }
    let ms = median[0].as_f64().unwrap_or(f64::NAN);
    let frames = median[1].as_u64().unwrap_or(0);
    println!("    3-D view: median frame draw {ms:.3} ms over a played period ({frames} frames)");
    if frames < 30 {
        return Err(format!("a played period had only {frames} frames"));
    }
    if ms.is_nan() || ms >= FRAME_BUDGET_MS {
        return Err(format!(
            "a frame of the 3-D view takes {ms} ms (median), over {FRAME_BUDGET_MS} ms"
        ));
    }
    no_error_banner(driver)
}
