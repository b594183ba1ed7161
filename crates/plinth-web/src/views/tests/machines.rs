//! The Campbell diagram against the crossings recomputed from the modes (`60 f_n / order`), and a
//! machine's load chart at its speed against the law's own formula.

use super::*;
use crate::units::DisplayUnits as _;

#[test]
fn the_campbell_chart_draws_every_order_and_crossing_of_the_modes() {
    let app = solved("two-machines");
    let spec = campbell_chart(&app).expect("a case with machines has one");
    let modes: Vec<f64> = app
        .results
        .as_ref()
        .unwrap()
        .analysis
        .modes
        .iter()
        .flatten()
        .map(|m| m.freq_hz)
        .collect();
    // One flat line per mode, one line per machine order (fan 1×, compressor 1× and 2×).
    let flat = spec
        .series
        .iter()
        .filter(|s| s.style == Style::Dashed)
        .count();
    assert_eq!(flat, modes.len());
    let lines: Vec<&str> = spec
        .series
        .iter()
        .filter(|s| s.style == Style::Line)
        .map(|s| s.label.as_str())
        .collect();
    assert_eq!(lines, ["fan 1×", "compressor 1×", "compressor 2×"]);
    // The crossings: every (order, mode) with 60 f / order within 0.1× to 1.5× the running speed.
    let mut expected = Vec::new();
    for (rpm, orders) in [(1480.0, vec![1.0]), (990.0, vec![1.0, 2.0])] {
        for o in orders {
            for f in &modes {
                let s = 60.0 * f / o;
                if (0.1 * rpm..=1.5 * rpm).contains(&s) {
                    expected.push((s, *f));
                }
            }
        }
    }
    let dots = &spec
        .series
        .iter()
        .find(|s| s.label == "crossings")
        .unwrap()
        .points;
    assert_eq!(dots.len(), expected.len());
    for (s, f) in expected {
        assert!(
            dots.iter()
                .any(|d| Tol::rel(1e-12).accepts(d.0, s) && d.1 == f),
            "no crossing at {s} rpm"
        );
    }
    // The running speeds are marked; a case without machines has no diagram.
    assert_eq!(spec.markers.len(), 2);
    assert!(spec.markers[0].1.starts_with("fan 1480 rpm"));
    assert!(campbell_chart(&solved("paper-block-1.5m")).is_none());
}

#[test]
fn a_load_following_its_machine_is_drawn_at_the_machine_speed() {
    let app = solved("two-machines");
    // Load 2: the compressor's 3000 N (1×) and 800 N (2×) at 990 rpm, its rated speed.
    let spec = load_chart(&app, 2).expect("drawn");
    let w = 990.0 * std::f64::consts::TAU / 60.0;
    let (unit_label, factor) = crate::units::Quantity::Force.unit(app.units);
    assert!(spec.y_label.contains(unit_label));
    for &(t, v) in &spec.series[0].points {
        let f = 3000.0 * (w * t).cos() + 800.0 * (2.0 * w * t).cos();
        assert_close("load", v, f / factor, Tol::abs(1e-9 * 3800.0 / factor));
    }
}
