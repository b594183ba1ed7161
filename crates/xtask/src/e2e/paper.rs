//! Issue 16: the Paper view (the seed's Figs. 3, 4a–c and 6a–c computed on the worker once asked for, each beside the time integration, with a note of what Plinth finds that differs).

use super::driver::{canvas, choose, no_error_banner, open_fresh, text_of, wait_for, Driver};
use super::Scenario;
use serde_json::json;
use std::time::{Duration, Instant};

/// The scenarios, in the order they run.
pub(super) const SCENARIOS: &[(&str, Scenario)] = &[(
    "paper: the seed's figures, asked for, are computed on the worker: Fig. 3 first with its instability, then every figure against G with its integration",
    seed_figures,
)];

/// The longest the whole set may take on the worker (about two dozen time integrations; the
/// time it took is printed and reported in BENCHMARKS.md).
const ALL_FIGURES_WITHIN: Duration = Duration::from_secs(180);

fn seed_figures(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    let hidden = driver.exec(
        "return [document.getElementById('chart-paper-figure').hidden,
                 document.getElementById('paper-figure-choice').hidden]",
        json!([]),
    )?;
    if hidden != json!([true, true]) {
        return Err(format!(
            "the Paper view shows before it is asked for: {hidden}"
        ));
    }
    let asked = Instant::now();
    driver.exec(
        "document.getElementById('show-seed-figures').click()",
        json!([]),
    )?;
    // Fig. 3 is one step: drawn within seconds, its instability stated (the chart's frame may
    // be drawn while the note still says it is computing: both are waited for).
    wait_for("Fig. 3 was not drawn", || {
        Ok(canvas(driver, "#chart-paper")?.0 > 1000
            && !text_of(driver, "#paper-note")?.starts_with("Computing"))
    })?;
    let note = text_of(driver, "#paper-note")?;
    if !note.contains("unstable") || !note.contains("shooting") {
        return Err(format!("Fig. 3's note reads '{note}'"));
    }
    let fig3 = canvas(driver, "#chart-paper")?;
    // Every figure against G, once its group is computed: each drawn, each its own picture.
    let mut drawn = vec![fig3];
    for figure in ["4a", "4b", "4c", "6a", "6b", "6c"] {
        choose(driver, "paper-figure", figure)?;
        loop {
            let note = text_of(driver, "#paper-note")?;
            let ink = canvas(driver, "#chart-paper")?;
            if note.contains("agrees with it") && ink.0 > 1000 {
                if !note.contains("products of inertia") {
                    return Err(format!("Fig. {figure}'s note reads '{note}'"));
                }
                if drawn.contains(&ink) {
                    return Err(format!("Fig. {figure} is drawn as an earlier figure"));
                }
                drawn.push(ink);
                break;
            }
            if !note.starts_with("Computing") {
                return Err(format!("Fig. {figure}: the note reads '{note}'"));
            }
            if asked.elapsed() > ALL_FIGURES_WITHIN {
                return Err(format!(
                    "Fig. {figure} was not computed within {} s",
                    ALL_FIGURES_WITHIN.as_secs()
                ));
            }
            std::thread::sleep(Duration::from_millis(200));
        }
    }
    println!(
        "      the seed's figures, all computed {:.1} s after they were asked for",
        asked.elapsed().as_secs_f64()
    );
    // Complete: no progress bar, and an edit of the case does not compute them again.
    let bar_hidden = driver.exec(
        "return document.getElementById('paper-progress').hidden",
        json!([]),
    )?;
    if bar_hidden != json!(true) {
        return Err("the progress bar stays after the figures are complete".into());
    }
    driver.retype("#field-soil-poisson_ratio", "0.35")?;
    std::thread::sleep(Duration::from_millis(300));
    if canvas(driver, "#chart-paper")? != *drawn.last().unwrap() {
        return Err("an edit of the case redrew the seed's Fig. 6c".into());
    }
    no_error_banner(driver)
}
