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

/// The preset `two-machines` with the compressor switched off: the fan alone, periodic at every
/// speed (the quasi-periodic windows of both machines cost a debug build a minute).
fn fan_alone() -> App {
    let mut app = App::new("two-machines");
    update(
        &mut app,
        Msg::SetBool {
            path: "machines[1].running".into(),
            value: false,
        },
    );
    app
}

#[test]
fn the_speed_charts_are_the_solve_at_each_speed_at_the_cg_and_at_a_point() {
    let mut app = fan_alone();
    crate::state::complete_sweep(&mut app);
    let sweep = app
        .sweeps
        .get(crate::state::SweepKey::Speed)
        .unwrap()
        .clone();
    // At least 200 speeds from 0.1× to 1.5× the fan's 1480 rpm, more near the peaks.
    assert!(sweep.values.len() > 200, "{}", sweep.values.len());
    assert_close("from", sweep.values[0], 148.0, Tol::rel(1e-12));
    assert_close("to", *sweep.values.last().unwrap(), 2220.0, Tol::rel(1e-12));
    let speeds = [0, 37, 150, sweep.values.len() - 1].map(|j| sweep.values[j]);
    // Each checked speed solved on its own, as a whole analysis with the points.
    let solves: Vec<plinth_solver::analysis::Analysis> = speeds
        .iter()
        .map(|s| {
            let mut at = app.doc.clone();
            at["machines"][0]["speed_rpm"] = serde_json::json!(s);
            let case = plinth_solver::case::case_from_value(&at).unwrap();
            plinth_solver::analysis::analyze_assembled(
                &case.assemble().unwrap(),
                &plinth_solver::analysis::AnalysisOptions::full(),
            )
            .unwrap()
        })
        .collect();
    // Round-off of the ~1e-6 m motion where the loads leave a DOF still.
    let tol = Tol {
        rel: 1e-9,
        abs: 1e-12,
    };
    for point in [None, Some("fan bearing")] {
        update(&mut app, Msg::SelectPoint(point.map(String::from)));
        let x = speed_chart(&app, false).expect("the speed sweep answered");
        let v = speed_chart(&app, true).expect("and its velocity");
        assert!(x.title.contains(point.unwrap_or("C.G.")), "{}", x.title);
        for (s, a) in speeds.iter().zip(&solves) {
            let stats = match point {
                None => a.amplitudes.clone().unwrap(),
                Some(name) => {
                    let p = a.points.iter().find(|p| p.name == name).unwrap();
                    p.amplitudes.clone().unwrap()
                }
            };
            // One harmonic at Ω: max |v| = Ω · half peak-to-peak, in mm/s for µm.
            let omega = s * std::f64::consts::TAU / 60.0;
            for ((xs, vs), st) in x.series.iter().zip(&v.series).zip(&stats) {
                let (scale, _) = response_scale(&st.dof);
                let at = |series: &crate::chart::Series| {
                    series.points.iter().find(|p| p.0 == *s).expect("drawn").1
                };
                let what = format!("{point:?} {s} rpm {}", st.dof);
                assert_close(&what, at(xs), app.view.measure.of(st) * scale, tol);
                assert_close(
                    &what,
                    at(vs),
                    omega * st.half_peak_to_peak * scale / 1e3,
                    tol,
                );
            }
        }
    }
    // Marked: the running speed, and 60 f_n / order for the fan's one order (1×) within range.
    let x = speed_chart(&app, false).unwrap();
    assert!(x
        .markers
        .iter()
        .any(|m| m.0 == 1480.0 && m.1 == "running 1480 rpm"));
    for (i, m) in app
        .results
        .as_ref()
        .unwrap()
        .analysis
        .modes
        .iter()
        .flatten()
        .enumerate()
    {
        let s = 60.0 * m.freq_hz;
        if (148.0..=2220.0).contains(&s) {
            let label = format!("f{} at 1×", i + 1);
            assert!(
                x.markers
                    .iter()
                    .any(|k| k.1 == label && (k.0 - s).abs() < 1e-9 * s),
                "{label}"
            );
        }
    }
}

/// Over a soil G range (the fan alone, as above): the Campbell diagram shades each natural
/// frequency's span across the range (the worker's band: `envelope.rs`), and the speed charts
/// shade the speeds where the fan's order runs inside a span, `60 f / order` at both ends,
/// clipped to the swept speeds, each written out here from the band's spans, and under each
/// curve the worker's speed band at its place, DOF and measure.
#[test]
fn over_a_range_the_campbell_diagram_and_the_speed_charts_shade_the_resonances() {
    let mut app = fan_alone();
    app.doc["checks"] = serde_json::json!({"shear_modulus_from": 0.5, "shear_modulus_to": 1.5});
    crate::state::solve(&mut app, false);
    crate::state::complete_sweep(&mut app);
    let e = crate::views::time::range_envelope(&app)
        .expect("the band over the range")
        .clone();
    let campbell = campbell_chart(&app).unwrap();
    let flat: Vec<&Series> = campbell
        .series
        .iter()
        .filter(|s| s.style == Style::Band)
        .collect();
    assert_eq!(flat.len(), e.frequencies_hz.len());
    assert_eq!(flat[0].label, "natural frequencies over the soil G range");
    for (band, [a, b]) in flat.iter().zip(&e.frequencies_hz) {
        let ys: Vec<f64> = band.points.iter().map(|p| p.1).collect();
        assert_eq!(ys, [*a, *a, *b, *b]);
    }
    let first = plinth_solver::speed::campbell(
        &plinth_solver::case::case_from_value(&app.doc).unwrap(),
        &[],
    )
    .remove(0);
    let mut want = Vec::new();
    for o in &first.orders {
        for [a, b] in &e.frequencies_hz {
            let (lo, hi) = (
                (60.0 * a / o).max(first.from_rpm),
                (60.0 * b / o).min(first.to_rpm),
            );
            if lo < hi {
                want.push((lo, hi));
            }
        }
    }
    assert!(!want.is_empty(), "some resonance inside the swept speeds");
    for velocity in [false, true] {
        let spec = speed_chart(&app, velocity).unwrap();
        // The resonance speeds' shading (colour 6), under the amplitude bands (below).
        let got: Vec<(f64, f64)> = spec
            .series
            .iter()
            .filter(|s| s.style == Style::Band && s.color == 6)
            .map(|s| (s.points[0].0, s.points[1].0))
            .collect();
        assert_eq!(got, want);
        assert_eq!(
            spec.series[0].label,
            "resonance speeds over the soil G range"
        );
        // Under each curve its band over the range: the solver's speed band at the curve's
        // place, DOF and measure, the upper bound along the speeds and the lower back.
        let b = match app.study(crate::study::StudyKey::SoilRange) {
            Some((crate::study::Study::SoilRange(r), true)) => r.speed_band.clone(),
            _ => None,
        }
        .expect("the speed band");
        let curves = super::of_style(&spec, Style::Line);
        let mut bands = super::of_style(&spec, Style::Band);
        bands.retain(|b| b.color != 6);
        assert_eq!(bands.len(), curves.len());
        assert!(
            bands.iter().all(|b| b.label.is_empty()),
            "read out, not in the legend"
        );
        // Each curve named in its chart's unit: the velocity's in mm/s or mrad/s.
        for c in &curves {
            let unit = c.label.rsplit('(').next().unwrap_or("");
            let want = if velocity {
                ["mm/s)", "mrad/s)"]
            } else {
                ["µm)", "µrad)"]
            };
            assert!(want.contains(&unit), "{}", c.label);
        }
        let read = crate::chart::readout(&spec, b.swept[100]).expect("a readout");
        assert!(read.contains(" (over the range "), "{read}");
        let measure = if velocity { 2 } else { 0 };
        for (band, curve) in bands.iter().zip(&curves) {
            let d = curve.color;
            let name = &b_names(&app)[d];
            let scale = if velocity {
                crate::views::motion::rate_scale(name, 1).0
            } else {
                crate::views::response_scale(name).0
            };
            let k = b.at(0, d, measure);
            let n = b.swept.len();
            assert_eq!(band.points.len(), 2 * n);
            for (s, speed) in b.swept.iter().enumerate() {
                assert_eq!(band.points[s], (*speed, b.upper[s][k] * scale));
                assert_eq!(band.points[2 * n - 1 - s], (*speed, b.lower[s][k] * scale));
            }
        }
    }
}

/// The C.G.'s DOF names of the case's speed sweep.
fn b_names(app: &App) -> Vec<String> {
    app.sweeps.get(crate::state::SweepKey::Speed).unwrap().stats[0]
        .iter()
        .map(|s| s.dof.clone())
        .collect()
}
