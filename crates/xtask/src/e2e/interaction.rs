//! Issue 17: pile–soil–pile interaction switched on the page: the efficiency chart appears, drawn, and goes again with the interaction.

use super::driver::{canvas, choose, no_error_banner, open_fresh, Driver};
use super::Scenario;
use serde_json::json;
use std::time::{Duration, Instant};

/// The scenarios, in the order they run.
pub(super) const SCENARIOS: &[(&str, Scenario)] = &[(
    "switching pile interaction to dynamic shows the group efficiency chart, and none hides it",
    efficiency_chart,
)];

/// Whether the efficiency chart's figure is shown.
fn shown(driver: &Driver) -> Result<bool, String> {
    let v = driver.exec(
        "const f = document.getElementById('chart-efficiency-figure'); return !!f && !f.hidden;",
        json!([]),
    )?;
    Ok(v == json!(true))
}

/// Wait up to 10 s for the figure to be `want` (shown or hidden).
fn wait_shown(driver: &Driver, want: bool) -> Result<(), String> {
    let deadline = Instant::now() + Duration::from_secs(10);
    while shown(driver)? != want {
        if Instant::now() > deadline {
            return Err(format!(
                "the pile group efficiency chart is {} after 10 s",
                if want { "still hidden" } else { "still shown" }
            ));
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    Ok(())
}

fn efficiency_chart(driver: &Driver, url: &str) -> Result<(), String> {
    open_fresh(driver, url)?;
    choose(driver, "preset", "paper-piles")?;
    wait_shown(driver, false)?;
    choose(driver, "field-piles-interaction", "dynamic")?;
    wait_shown(driver, true)?;
    let (ink, _) = canvas(driver, "#chart-efficiency")?;
    if ink < 1000 {
        return Err(format!("the efficiency chart looks blank ({ink} pixels)"));
    }
    let label = driver.exec(
        "return document.getElementById('chart-efficiency').getAttribute('aria-label')",
        json!([]),
    )?;
    if label != json!("Pile group efficiency") {
        return Err(format!("the efficiency chart is labelled {label}"));
    }
    choose(driver, "field-piles-interaction", "none")?;
    wait_shown(driver, false)?;
    no_error_banner(driver)
}
