//! The Campbell diagram against the crossings recomputed from the modes (`60 f_n / order`), and a
//! machine's load chart at its speed against the law's own formula.

use super::*;
use crate::units::DisplayUnits as _;

/// The preset solved at its inputs, its sweeps not computed.
fn at_point(preset: &str) -> App {
    let app = App::new(preset);
    assert!(app.results.is_some() && !app.stale, "{preset}");
    app
}

#[test]
fn the_campbell_chart_draws_every_order_and_crossing_of_the_modes() {
    let app = at_point("two-machines");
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
    assert!(campbell_chart(&at_point("paper-block-1.5m")).is_none());
}

#[test]
fn a_load_following_its_machine_is_drawn_at_the_machine_speed() {
    let app = at_point("two-machines");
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

#[test]
fn the_speed_chart_is_the_solve_at_each_speed() {
    // The compressor switched off: the fan alone, periodic at every speed (the quasi-periodic
    // windows of both machines cost a debug build a minute).
    let mut app = App::new("two-machines");
    update(
        &mut app,
        Msg::SetBool {
            path: "machines[1].running".into(),
            value: false,
        },
    );
    crate::state::complete_sweep(&mut app);
    let spec = speed_chart(&app).expect("the speed sweep answered");
    let sweep = app.sweeps.get(crate::state::SweepKey::Speed).unwrap();
    // At least 200 speeds from 0.1× to 1.5× the fan's 1480 rpm, more near the peaks.
    assert!(sweep.values.len() > 200, "{}", sweep.values.len());
    assert_close("from", sweep.values[0], 148.0, Tol::rel(1e-12));
    assert_close("to", *sweep.values.last().unwrap(), 2220.0, Tol::rel(1e-12));
    let doc = app.doc.clone();
    let measure = app.view.measure;
    for j in [0, 37, 150, sweep.values.len() - 1] {
        let s = sweep.values[j];
        let mut at = doc.clone();
        at["machines"][0]["speed_rpm"] = serde_json::json!(s);
        let case = plinth_solver::case::case_from_value(&at).unwrap();
        let assembled = case.assemble().unwrap();
        let a = plinth_solver::analysis::analyze_assembled(
            &assembled,
            &plinth_solver::analysis::AnalysisOptions::full(),
        )
        .unwrap();
        for (series, stats) in spec.series.iter().zip(a.amplitudes.as_ref().unwrap()) {
            let (scale, _) = response_scale(&stats.dof);
            let point = series
                .points
                .iter()
                .find(|p| p.0 == s)
                .expect("the speed is drawn");
            // The same case solved the same way (the sweep skips the eigen-analysis only).
            assert_close(
                &format!("{s} rpm {}", stats.dof),
                point.1,
                measure.of(stats) * scale,
                Tol::rel(1e-12),
            );
        }
    }
    assert!(spec
        .markers
        .iter()
        .any(|m| m.0 == 1480.0 && m.1 == "running 1480 rpm"));
}
