//! The sweep, resonance, load and plan charts against the sweep's statistics, the load
//! harmonics and modes, the case's own samples and laws, and the pile layout about the C.G.

use super::*;

/// The sweep chart plots the sweep's amplitudes with the chosen measure against G in the chosen
/// units (the seed's ranges: Fig. 4, 0.1e7…1e7 kgf/m² on soil; Fig. 6, 0.05e7…2e7 on piles),
/// max |x| never below half peak-to-peak; the marker is at the current G and a slide moves it
/// without touching the curves.
#[test]
fn sweep_chart_plots_the_chosen_measure_against_g_with_the_current_g_marked() {
    use crate::units::UnitSystem::{Kgf, Si};
    const KGF: f64 = 9.80665;
    for (preset, range_kgf) in [
        ("paper-block-1.5m", (0.1e7, 1e7)),
        ("paper-piles", (0.05e7, 2e7)),
    ] {
        let mut app = solved(preset);
        let sweep = app.sweep().cloned().expect("a sweep");
        let names: Vec<String> = sweep.stats[0].iter().map(|s| s.dof.clone()).collect();
        let mut by_measure = Vec::new();
        for (measure, units, unit, factor) in [
            (Measure::MaxAbs, Si, "MPa", 1e6),
            (Measure::HalfPeakToPeak, Si, "MPa", 1e6),
            (Measure::HalfPeakToPeak, Kgf, "kgf/m²", KGF),
        ] {
            update(&mut app, Msg::SetMeasure(measure));
            update(&mut app, Msg::SetUnits(units));
            let spec = sweep_chart(&app).unwrap();
            let what = format!("{preset} {measure:?} {units:?}");
            assert_eq!(
                spec.title,
                format!("Steady-state amplitude vs soil G: {}", measure.label()),
                "{what}"
            );
            assert_eq!(spec.x_label, format!("G ({unit})"), "{what}");
            for (i, name) in names.iter().enumerate() {
                let (scale, _) = response_scale(name);
                let Some(s) = spec.series.iter().find(|s| s.label == label_of(name)) else {
                    // Zero by symmetry: labelled so, not drawn.
                    let zero = series(&spec, &format!("{} ≡ 0", label_of(name)));
                    assert!(zero.points.is_empty(), "{what} {name}");
                    continue;
                };
                assert_eq!(s.points.len(), sweep.values.len(), "{what} {name}");
                for (k, (&(x, y), g)) in s.points.iter().zip(&sweep.values).enumerate() {
                    // The same quotient and product as the view's: round-off only.
                    assert_close(&format!("{what} G[{k}]"), x, g / factor, Tol::rel(1e-15));
                    let v = measure.of(&sweep.stats[k][i]) * scale;
                    assert_close(&format!("{what} {name}[{k}]"), y, v, Tol::rel(1e-15));
                }
                if units == Kgf {
                    // The range from Pa back to kgf/m²: two roundings.
                    let (first, last) = (s.points[0].0, s.points.last().unwrap().0);
                    assert_close(
                        &format!("{what} G from"),
                        first,
                        range_kgf.0,
                        Tol::rel(1e-12),
                    );
                    assert_close(&format!("{what} G to"), last, range_kgf.1, Tol::rel(1e-12));
                }
            }
            // The seed's G = 0.5e7 kgf/m² = 49.03325 MPa.
            let g = if units == Kgf { 0.5e7 } else { 49.03325 };
            assert_eq!(spec.markers.len(), 1, "{what}");
            assert_close(
                &format!("{what} marker"),
                spec.markers[0].0,
                g,
                Tol::rel(1e-12),
            );
            assert_eq!(
                spec.markers[0].1,
                format!("current G = {} {unit}", format_number(g)),
                "{what}"
            );
            if units == Si {
                by_measure.push(spec);
            }
        }
        let (max_abs, half_pp) = (&by_measure[0], &by_measure[1]);
        for (a, b) in max_abs.series.iter().zip(&half_pp.series) {
            for (pa, pb) in a.points.iter().zip(&b.points) {
                // max |x| ≥ (max − min)/2 for any signal: an inequality, no tolerance.
                assert!(pa.1 >= pb.1, "{preset} {}: {pa:?} < {pb:?}", a.label);
            }
        }
        // A slide of G moves the marker only.
        update(&mut app, Msg::SetUnits(Si));
        let before = sweep_chart(&app).unwrap();
        update(
            &mut app,
            Msg::Slide {
                path: crate::form::SHEAR_MODULUS_PATH.into(),
                si: 3e7,
            },
        );
        let after = sweep_chart(&app).unwrap();
        assert_eq!(after.series, before.series, "{preset}: curves kept");
        assert_close(
            "marker after the slide",
            after.markers[0].0,
            30.0,
            Tol::rel(1e-15),
        );
    }
}

/// The resonance chart's stems are the load harmonics, at multiples of 1/period (the seed's
/// loads: of 1/0.12 s; the 3-DOF case: at its loads' 10, 40, 50 rad/s), each as tall as the
/// largest DOF response it causes, in µm and µrad on a rigid body and in the model's own units
/// on a general system (as its axis says); the grey lines are the modes.
#[test]
fn resonance_chart_stems_are_the_load_harmonics_and_markers_the_modes() {
    for (preset, omegas, unit) in [
        ("paper-block-1.5m", None, "µm, µrad"),
        ("paper-piles", None, "µm, µrad"),
        ("paper-3dof", Some([10.0, 40.0, 50.0]), "model units"),
    ] {
        let app = solved(preset);
        let spec = resonance_chart(&app);
        assert_eq!(
            spec.y_label,
            format!("|X| of the harmonic ({unit})"),
            "{preset}"
        );
        let state = &results(&app).analysis.steady_state;
        assert_eq!(spec.series.len(), 1);
        let stems = &spec.series[0];
        assert_eq!(stems.style, Style::Stems);
        assert_eq!(stems.points.len(), state.harmonics.len(), "{preset}");
        let period = state.period.period_s;
        for (k, (&(f, height), h)) in stems.points.iter().zip(&state.harmonics).enumerate() {
            // A harmonic of the common period: f·T is a whole number, to round-off.
            let cycles = f * period;
            assert_close(
                &format!("{preset} f[{k}]·T"),
                cycles,
                cycles.round(),
                Tol::abs(1e-9),
            );
            let biggest = state
                .dof_names
                .iter()
                .zip(h.response.iter())
                .map(|(d, x)| x.norm() * response_scale(d).0)
                .fold(0.0, f64::max);
            assert_close(
                &format!("{preset} stem {k}"),
                height,
                biggest,
                Tol::rel(1e-15),
            );
        }
        if let Some(omegas) = omegas {
            let mut f: Vec<f64> = stems.points.iter().map(|p| p.0).collect();
            f.sort_by(f64::total_cmp);
            assert_eq!(f.len(), 3);
            for (got, w) in f.iter().zip(omegas) {
                assert_close(
                    "3-DOF load frequency",
                    *got,
                    w / std::f64::consts::TAU,
                    Tol::rel(1e-12),
                );
            }
        }
        let modes = results(&app).analysis.modes.as_deref().unwrap_or_default();
        assert_eq!(spec.markers.len(), modes.len(), "{preset}");
        for (i, ((x, label), m)) in spec.markers.iter().zip(modes).enumerate() {
            assert_eq!(*x, m.freq_hz);
            assert!(label.starts_with(&format!("f{} = ", i + 1)), "{label}");
            assert!(
                label.ends_with(&format!("Hz ({})", dof_symbol(&m.dominant_dof).0)),
                "{label}"
            );
        }
    }
}

/// The load chart shows a table's samples in the chosen units (the case's kgf in the seed's set,
/// kN and kN·m in SI) at `j · T/n` (90° at 1000 rpm:
/// T = 0.015 s), and a Fourier series through them; harmonic terms are summed as the case states
/// them; a constant is flat.
#[test]
fn load_chart_shows_the_cases_samples_and_laws() {
    let mut app = solved("paper-block-1.5m");
    // In SI: the kgf table in kN (a force) and kN·m (a moment), 1 kgf = 9.80665 N.
    let si = load_chart(&app, 0).unwrap();
    assert_eq!(si.title, "F_ex: samples and Fourier series");
    assert_eq!(si.y_label, "load (kN)");
    assert_eq!(load_chart(&app, 1).unwrap().y_label, "load (kN·m)");
    let first = app.doc["loads"][0]["law"]["table"]["values"][1]
        .as_f64()
        .unwrap();
    assert_close(
        "F_ex[1] in kN",
        series(&si, "table").points[1].1,
        first * plinth_solver::case::law::KGF_N / 1e3,
        Tol::rel(1e-12),
    );
    update(&mut app, Msg::SetUnits(crate::units::UnitSystem::Kgf));
    assert_eq!(load_chart(&app, 1).unwrap().y_label, "load (kgf·m)");
    let spec = load_chart(&app, 0).unwrap();
    assert_eq!(spec.y_label, "load (kgf)");
    let given: Vec<f64> = app.doc["loads"][0]["law"]["table"]["values"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    // The 19th value closes the period (equal to the first): 18 samples.
    let samples = &given[..18];
    let dots = series(&spec, "table");
    assert_eq!(dots.style, Style::Dots);
    assert_eq!(dots.points.len(), 18);
    let period = 90.0 / (1000.0 * 6.0);
    for (j, (&(t, v), &x)) in dots.points.iter().zip(samples).enumerate() {
        // kgf → N → kgf and j·T/n: a few roundings.
        assert_close(
            &format!("t[{j}]"),
            t,
            j as f64 * period / 18.0,
            Tol::abs(1e-15),
        );
        assert_close(&format!("F_ex[{j}]"), v, x, Tol::rel(1e-12));
    }
    let line = spec
        .series
        .iter()
        .find(|s| s.label.starts_with("Fourier series ("))
        .expect("the Fourier series");
    assert_eq!(line.points.len(), 401);
    assert_close(
        "line ends at T",
        line.points[400].0,
        period,
        Tol::rel(1e-12),
    );
    // t = 0 and t = T/2 are sample times (0 and 9 of 18): trigonometric interpolation passes
    // through the samples, to round-off of a few dozen terms of O(1e3).
    for (j, sample) in [(0, 0), (200, 9)] {
        assert_close(
            &format!("Fourier series at sample {sample}"),
            line.points[j].1,
            samples[sample],
            Tol::abs(1e-9),
        );
    }
    // An index past the end shows the last load (M_ez: 144 samples over 720°, 0.12 s).
    let last = load_chart(&app, 99).unwrap();
    assert!(last.title.starts_with("M_ez:"), "{}", last.title);
    assert_eq!(series(&last, "table").points.len(), 144);

    // The 3-DOF case: 30 cos 50t + 20 sin 10t over 2π/10 s, in its own units; F1 mean = 10.
    let app = solved("paper-3dof");
    let spec = load_chart(&app, 1).unwrap();
    assert_eq!(spec.y_label, "load (model units)");
    let sum = series(&spec, "sum of harmonic terms");
    for &(t, v) in sum.points.iter().step_by(37) {
        let expected = 30.0 * (50.0 * t).cos() + 20.0 * (10.0 * t).sin();
        assert_close(&format!("F1 at {t}"), v, expected, Tol::abs(1e-12));
    }
    assert_close(
        "F1 spans 2π/10",
        sum.points[400].0,
        std::f64::consts::TAU / 10.0,
        Tol::rel(1e-15),
    );
    let constant = load_chart(&app, 0).unwrap();
    assert_eq!(
        series(&constant, "constant").points,
        vec![(0.0, 10.0), (1.0, 10.0)]
    );
}

/// The plan's pile heads, sorted (for layouts whose order the test does not fix).
fn heads(spec: &ChartSpec) -> Vec<(f64, f64)> {
    let mut h = series(spec, "pile heads").points.clone();
    h.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    h
}

/// Each of `got` at the C.G. plus the matching offset of `offsets` (sorted alike), and inside the
/// block outline. Round-off of the C.G. sums: 1e-12 m.
fn assert_heads(spec: &ChartSpec, cg: [f64; 3], offsets: &[(f64, f64)]) {
    let mut expected: Vec<(f64, f64)> = offsets
        .iter()
        .map(|(dx, dy)| (cg[0] + dx, cg[1] + dy))
        .collect();
    expected.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let got = heads(spec);
    assert_eq!(got.len(), expected.len(), "{got:?}");
    let outline = &series(spec, "block").points;
    let (x0, x1) = (outline[0].0, outline[2].0);
    let (y0, y1) = (outline[0].1, outline[2].1);
    for (g, e) in got.iter().zip(&expected) {
        assert_close("head x", g.0, e.0, Tol::abs(1e-12));
        assert_close("head y", g.1, e.1, Tol::abs(1e-12));
        assert!(
            x0 < g.0 && g.0 < x1 && y0 < g.1 && g.1 < y1,
            "{g:?} outside the block"
        );
    }
}

/// The plan draws the pile heads where the model puts them: on `paper-piles` the layout is given
/// about the combined C.G. (±0.65 m, ±2.6425 m), so every head is at C.G. + offset, inside the
/// block; a pile added as a row or a generated grid appears; both axes have one scale.
#[test]
fn plan_chart_draws_pile_heads_about_the_cg_inside_the_block() {
    let mut app = solved("paper-piles");
    assert_eq!(app.doc["piles"]["layout_origin"], "combined_cg");
    let cg = cg_of(&app.doc);
    // The seed's C.G. in plan: y = Σ m y / Σ m = 24724.125 / 50640 m.
    assert_close("C.G. y", cg[1], 24724.125 / 50640.0, Tol::rel(1e-15));
    let seed = [
        (0.65, 2.6425),
        (-0.65, 2.6425),
        (-0.65, -2.6425),
        (0.65, -2.6425),
    ];
    let spec = plan_chart(&app).unwrap();
    assert_eq!(spec.title, "Plan view (to scale)");
    assert!(spec.equal_scale);
    assert_heads(&spec, cg, &seed);
    // In the layout's order too.
    for (h, (dx, dy)) in series(&spec, "pile heads").points.iter().zip(seed) {
        assert_close("head x in order", h.0, cg[0] + dx, Tol::abs(1e-12));
        assert_close("head y in order", h.1, cg[1] + dy, Tol::abs(1e-12));
    }
    let c = series(&spec, "combined C.G.").points[0];
    assert_close("C.G. dot x", c.0, cg[0], Tol::abs(1e-12));
    assert_close("C.G. dot y", c.1, cg[1], Tol::abs(1e-12));
    assert_eq!(
        series(&spec, "machine units").points,
        vec![(0.0, 0.0), (0.0, 2.545), (0.0, 0.125)]
    );
    // The outline is the block's: centre (0, 0.425), 2 m × 5.985 m.
    let outline = &series(&spec, "block").points;
    assert_close("outline x0", outline[0].0, -1.0, Tol::abs(1e-15));
    assert_close(
        "outline y1",
        outline[2].1,
        0.425 + 5.985 / 2.0,
        Tol::abs(1e-15),
    );
    // Every drawn point lies inside the fixed bounds.
    let ((bx0, bx1), (by0, by1)) = spec.fixed_bounds.expect("bounds with a margin");
    for p in spec.series.iter().flat_map(|s| &s.points) {
        assert!(bx0 < p.0 && p.0 < bx1 && by0 < p.1 && p.1 < by1, "{p:?}");
    }

    // A row added (a copy of the last), then moved to the C.G.
    update(
        &mut app,
        Msg::AddRow {
            path: "piles.layout".into(),
        },
    );
    for axis in 0..2 {
        update(
            &mut app,
            Msg::Edit {
                path: format!("piles.layout[4].position[{axis}]"),
                text: "0".into(),
            },
        );
    }
    assert!(
        !app.stale,
        "{:?} {:?}",
        app.case_problems, app.field_problems
    );
    let mut five = seed.to_vec();
    five.push((0.0, 0.0));
    assert_heads(&plan_chart(&app).unwrap(), cg, &five);

    // A 3 × 2 grid at 1.3 m × 2.5 m, centred on the layout origin (the C.G.).
    update(
        &mut app,
        Msg::GeneratePileGrid {
            rows: "3".into(),
            columns: "2".into(),
            spacing_x: "1.3".into(),
            spacing_y: "2.5".into(),
        },
    );
    assert!(
        !app.stale && app.grid_problem.is_none(),
        "{:?}",
        app.grid_problem
    );
    let grid: Vec<(f64, f64)> = [-2.5, 0.0, 2.5]
        .iter()
        .flat_map(|&y| [(-0.65, y), (0.65, y)])
        .collect();
    assert_heads(&plan_chart(&app).unwrap(), cg, &grid);

    // On soil: no piles, the C.G. dot; a general system has no plan.
    let block = solved("paper-block-1.5m");
    let spec = plan_chart(&block).unwrap();
    assert!(spec.series.iter().all(|s| s.label != "pile heads"));
    let c = series(&spec, "combined C.G.").points[0];
    assert_close("block C.G. y", c.1, cg_of(&block.doc)[1], Tol::abs(1e-12));
    assert!(plan_chart(&solved("paper-3dof")).is_none());
}

/// A raked pile is drawn in plan from its head to its tip's plan position: with the seed's piles
/// (6 m) battered 20° towards 90° (+y), each line runs 6 sin 20° = 2.052 m along +y from its
/// head, written out here by hand; one legend entry for the four. Vertical piles draw none.
#[test]
fn plan_chart_draws_each_raked_pile_from_its_head_to_its_tip() {
    let mut app = solved("paper-piles");
    let raked = |spec: &ChartSpec| -> Vec<Series> {
        let lines = spec
            .series
            .iter()
            .filter(|s| s.style == Style::Line && s.color == 0);
        lines.cloned().collect()
    };
    assert!(raked(&plan_chart(&app).unwrap()).is_empty());
    for (path, text) in [
        ("piles.properties.batter", "20"),
        ("piles.properties.batter_azimuth", "90"),
    ] {
        update(
            &mut app,
            Msg::Edit {
                path: path.into(),
                text: text.into(),
            },
        );
    }
    assert!(!app.stale, "{:?}", app.case_problems);
    let spec = plan_chart(&app).unwrap();
    let lines = raked(&spec);
    let heads = &series(&spec, "pile heads").points;
    assert_eq!(lines.len(), 4);
    assert_eq!(
        lines.iter().filter(|s| !s.label.is_empty()).count(),
        1,
        "one legend entry"
    );
    let reach = 6.0 * 20f64.to_radians().sin();
    for (line, head) in lines.iter().zip(heads) {
        assert_eq!(line.points[0], *head);
        assert_close("tip x", line.points[1].0, head.0, Tol::abs(1e-12));
        assert_close("tip y", line.points[1].1, head.1 + reach, Tol::abs(1e-12));
    }
}

#[test]
fn efficiency_chart_shows_the_group_over_the_sum_of_single_piles() {
    // The seed's four piles at the corners of a 1.3 m × 5.285 m rectangle: uniform settlement is
    // an eigenvector of α with eigenvalue 1 + a_x + a_y + a_d (the neighbours across x, across y
    // and across the diagonal), so the vertical stiffness efficiency is
    // Re(4z/(1 + a_x + a_y + a_d)) / Re(4z), z the single pile's vertical impedance at ω and each
    // a the Dobry & Gazetas factor written out here (docs/theory.md §13.2–13.3).
    let mut app = solved("paper-piles");
    assert!(efficiency_chart(&app).is_none(), "no interaction, no chart");
    for (path, value) in [
        ("piles.interaction", "dynamic"),
        ("piles.soil_damping_ratio", "0.05"),
    ] {
        update(
            &mut app,
            Msg::SetChoice {
                path: path.into(),
                value: value.into(),
            },
        );
    }
    assert!(
        !app.stale,
        "{:?} {:?}",
        app.case_problems, app.field_problems
    );
    let spec = efficiency_chart(&app).expect("a chart with interaction");
    let stiffness = &series(&spec, "vertical, stiffness").points;
    assert_eq!(stiffness.len(), plinth_solver::interaction::CURVE_POINTS);
    let doc = &app.doc;
    let g = doc["soil"]["shear_modulus"].as_f64().unwrap();
    let vs = (g / doc["soil"]["density"].as_f64().unwrap()).sqrt();
    let case = plinth_solver::case::case_from_value(doc).unwrap();
    let assembled = plinth_solver::assemble::assemble_case(&case).unwrap();
    let plinth_solver::assemble::Foundation::Piles(p) = &assembled.foundation else {
        panic!("a pile case")
    };
    let heads: Vec<_> = p.group.piles().iter().map(|p| p.head_m).collect();
    let (sx, sy) = (
        (heads[0].x - heads[1].x)
            .abs()
            .max((heads[0].x - heads[2].x).abs()),
        (heads[0].y - heads[1].y)
            .abs()
            .max((heads[0].y - heads[2].y).abs()),
    );
    for &(f, got) in stiffness.iter().step_by(7) {
        let w = std::f64::consts::TAU * f;
        let a = |s: f64| {
            let t = w * s / vs;
            num_complex::Complex64::from_polar((0.2 / s).sqrt() * (-0.05 * t).exp(), -t)
        };
        let z = p.group.head_impedances(w).unwrap()[0][(2, 2)];
        let want = (4.0 * z / (1.0 + a(sx) + a(sy) + a(sx.hypot(sy)))).re / (4.0 * z.re);
        assert_close(
            &format!("vertical efficiency at {f} Hz"),
            got,
            want,
            Tol::rel(1e-9),
        );
    }
    // The load harmonics are marked as stems of height 1, within the curve's range.
    let stems = series(&spec, "load harmonics");
    assert!(!stems.points.is_empty() && stems.points.iter().all(|p| p.1 == 1.0));
    assert!(stems.points.last().unwrap().0 <= stiffness.last().unwrap().0);
}

/// The soil-model comparison's chart: one DOF against G under every model, the case's own model
/// solid (the page's G sweep itself), the others dashed, each point the case solved with that
/// model at that G (analysed here as the page analyses its current point), in the chosen
/// measure and units; the DOF by default the translation that moves most, or the one chosen.
#[test]
fn the_soil_model_comparison_chart_is_each_models_g_sweep_of_one_dof() {
    use plinth_solver::block::SoilModel;
    let mut app = App::new("paper-block-1.5m");
    crate::state::complete_sweep(&mut app);
    update(&mut app, Msg::CompareSoilModels);
    crate::state::complete_sweep(&mut app);
    let c = soil_comparison(&app).expect("computed");
    let spec = c.chart.expect("every model swept");
    // The translation with the largest half peak-to-peak amplitude at the current inputs.
    let stats = app
        .results
        .as_ref()
        .unwrap()
        .analysis
        .amplitudes
        .clone()
        .unwrap();
    let most = stats[..3]
        .iter()
        .max_by(|a, b| a.half_peak_to_peak.total_cmp(&b.half_peak_to_peak))
        .unwrap();
    let dof = most.dof.clone();
    assert_eq!(compared_dof(&app), dof);
    assert!(spec.title.starts_with(&dof_label(&dof)), "{}", spec.title);
    assert_eq!(spec.x_label, "G (MPa)");
    assert_eq!(spec.series.len(), 4);
    for (s, model) in spec.series.iter().zip(SoilModel::ALL) {
        assert!(s.label.starts_with(model.title()), "{}", s.label);
        let own = model == SoilModel::RichartLysmer;
        assert_eq!(s.style, if own { Style::Line } else { Style::Dashed });
        assert_eq!(s.label.ends_with("(this case)"), own);
        assert!(s.points.len() >= 101, "{}", s.label);
        if own {
            let sweep = app.sweep().unwrap();
            let d = sweep.stats[0].iter().position(|s| s.dof == dof).unwrap();
            for (p, (g, st)) in s.points.iter().zip(sweep.values.iter().zip(&sweep.stats)) {
                assert_eq!(*p, (g / 1e6, st[d].half_peak_to_peak * 1e6));
            }
            continue;
        }
        for &(g_mpa, micrometres) in [s.points[0], s.points[60], *s.points.last().unwrap()].iter() {
            let mut case = app.doc.clone();
            case["soil"]["model"] = model.key().into();
            case["soil"]["shear_modulus"] = (g_mpa * 1e6).into();
            let assembled = plinth_solver::assemble::assembled_from_value(&case).unwrap();
            let options = crate::state::page_options();
            let a =
                plinth_solver::analysis::analyze_assembled(&assembled.assembled, &options).unwrap();
            let direct = a.amplitudes.unwrap();
            let x = direct.iter().find(|s| s.dof == dof).unwrap();
            // The same chain (validate, assemble, analyse) at that G: to round-off.
            assert_close(
                &format!("{} half p-p at {g_mpa} MPa (µm)", model.title()),
                micrometres,
                x.half_peak_to_peak * 1e6,
                Tol::rel(1e-9),
            );
        }
    }
    let g = app.shear_modulus_pa().unwrap();
    assert_eq!(spec.markers.len(), 1);
    assert_close("marker (MPa)", spec.markers[0].0, g / 1e6, Tol::rel(1e-12));
    // Another DOF and the other measure: rotations in µrad, max |x|.
    update(&mut app, Msg::CompareDof(Some("theta_y".into())));
    update(&mut app, Msg::SetMeasure(Measure::MaxAbs));
    let spec = soil_comparison(&app).unwrap().chart.unwrap();
    assert!(spec.title.starts_with(&dof_label("theta_y")));
    assert!(spec.title.ends_with(Measure::MaxAbs.label()));
    assert_eq!(spec.y_label, "amplitude (µrad)");
    let sweep = app.sweep().unwrap();
    let d = sweep.stats[0]
        .iter()
        .position(|s| s.dof == "theta_y")
        .unwrap();
    assert_eq!(spec.series[0].points[5].1, sweep.stats[5][d].max_abs * 1e6);
    update(&mut app, Msg::CompareDof(None));
    assert_eq!(compared_dof(&app), dof);
}

/// Over a soil G range (issue 15's envelope bands): once the worker's band is of the case as it
/// is, the time chart has under each moving DOF's curve its band (the solver's envelope, closed
/// over the period as the curves are), the resonance picture each natural frequency's span, and
/// the G sweep the range itself shaded; none without a range, or before the band comes.
#[test]
fn a_soil_g_range_shades_the_band_of_the_motion_the_frequencies_spans_and_the_range() {
    let mut app = App::new("paper-block-1.5m");
    crate::state::complete_sweep(&mut app);
    let bands = |spec: &ChartSpec| {
        spec.series
            .iter()
            .filter(|s| s.style == Style::Band)
            .count()
    };
    assert_eq!(bands(&time_chart(&app)), 0);
    assert_eq!(bands(&resonance_chart(&app)), 0);
    assert_eq!(bands(&sweep_chart(&app).unwrap()), 0);
    app.doc["checks"] = serde_json::json!({"shear_modulus_from": 0.5, "shear_modulus_to": 1.5});
    crate::state::solve(&mut app, false);
    assert_eq!(bands(&time_chart(&app)), 0, "not before the worker's band");
    crate::state::complete_sweep(&mut app);
    let e = range_envelope(&app).expect("the band").clone();
    let g = app.shear_modulus_pa().unwrap();
    let spec = time_chart(&app);
    let lines: Vec<&Series> = spec
        .series
        .iter()
        .filter(|s| s.style == Style::Line && !s.points.is_empty())
        .collect();
    assert_eq!(bands(&spec), lines.len(), "a band per moving DOF");
    for (band, line) in spec.series.iter().zip(&lines) {
        assert_eq!(band.style, Style::Band, "the bands first, under the curves");
        assert_eq!(band.color, line.color);
        let d = e
            .dof_names
            .iter()
            .position(|n| dof_label(n) == line.label)
            .unwrap();
        let scale = response_scale(&e.dof_names[d]).0;
        let n = e.t_s.len();
        assert_eq!(band.points.len(), 2 * (n + 1));
        assert_eq!(band.points[0], (0.0, e.upper[d][0] * scale));
        assert_eq!(
            band.points[n].1,
            e.upper[d][0] * scale,
            "closed at the period"
        );
        assert_eq!(band.points[n + 1].1, e.lower[d][0] * scale);
        assert_eq!(band.points[2 * n + 1], (0.0, e.lower[d][0] * scale));
    }
    let r = resonance_chart(&app);
    assert_eq!(bands(&r), e.frequencies_hz.len());
    let spans: Vec<(f64, f64)> = r
        .series
        .iter()
        .filter(|s| s.style == Style::Band)
        .map(|s| (s.points[0].0, s.points[1].0))
        .collect();
    for (span, [a, b]) in spans.iter().zip(&e.frequencies_hz) {
        assert_eq!(*span, (*a, *b));
    }
    let s = sweep_chart(&app).unwrap();
    let band = s.series.iter().find(|s| s.style == Style::Band).unwrap();
    assert_close(
        "range from (MPa)",
        band.points[0].0,
        0.5 * g / 1e6,
        Tol::rel(1e-12),
    );
    assert_close(
        "range to (MPa)",
        band.points[1].0,
        1.5 * g / 1e6,
        Tol::rel(1e-12),
    );
}

/// Over a range of another input (the engine's mass, 0.9× to 1.1×): once the worker's band is of
/// the case as it is, the G sweep chart has under each curve its band over the range (the
/// solver's G sweep band at the uniform grid, in the chart's units, for the measure shown), and
/// no G range shaded (the range is not of G).
#[test]
fn a_range_of_another_input_shades_each_g_sweep_curve_with_its_band() {
    let mut app = App::new("paper-block-1.5m");
    app.doc["checks"] =
        serde_json::json!({"range": {"path": "units[0].mass", "from": 0.9, "to": 1.1}});
    crate::state::solve(&mut app, true);
    crate::state::complete_sweep(&mut app);
    let b = match app.study(crate::study::StudyKey::SoilRange) {
        Some((crate::study::Study::SoilRange(r), true)) => r.g_band.clone().expect("a band"),
        _ => panic!("the range study answered"),
    };
    for (measure, m) in [(Measure::HalfPeakToPeak, 0), (Measure::MaxAbs, 1)] {
        update(&mut app, Msg::SetMeasure(measure));
        let spec = sweep_chart(&app).unwrap();
        let (lines, bands) = (of_style(&spec, Style::Line), of_style(&spec, Style::Band));
        assert_eq!(bands.len(), lines.len(), "a band per curve, no G range");
        let names: Vec<String> = app.sweep().unwrap().stats[0]
            .iter()
            .map(|s| s.dof.clone())
            .collect();
        let n = b.swept.len();
        for (band, line) in bands.iter().zip(&lines) {
            assert_eq!(band.color, line.color);
            assert!(band.label.is_empty(), "unlabelled, as the time chart's");
            let d = line.color;
            let scale = response_scale(&names[d]).0;
            let k = b.at(0, d, m);
            assert_eq!(band.points.len(), 2 * n);
            for (i, g) in b.swept.iter().enumerate() {
                assert_eq!(band.points[i], (g / 1e6, b.upper[i][k] * scale));
                assert_eq!(band.points[2 * n - 1 - i], (g / 1e6, b.lower[i][k] * scale));
            }
        }
    }
}

/// Over a range of another input (the engine's mass, 0.9× to 1.1×), the soil-model comparison's
/// chart shades each model's curve with its band over the range: the case's own model's from the
/// range study, each other's from the comparison study, each the solver's G sweep band of the
/// case with that model at the uniform grid of the page's G sweep, at the DOF compared (the
/// first two models checked so).
#[test]
fn over_a_range_of_another_input_each_soil_models_curve_has_its_band() {
    use plinth_solver::block::SoilModel;
    let mut app = App::new("paper-block-1.5m");
    app.doc["checks"] =
        serde_json::json!({"range": {"path": "units[0].mass", "from": 0.9, "to": 1.1}});
    crate::state::solve(&mut app, true);
    update(&mut app, Msg::CompareSoilModels);
    crate::state::complete_sweep(&mut app);
    let spec = soil_comparison(&app)
        .unwrap()
        .chart
        .expect("every model swept");
    let bands = of_style(&spec, Style::Band);
    let curves = spec
        .series
        .iter()
        .filter(|s| s.style != Style::Band && !s.points.is_empty());
    assert_eq!(bands.len(), curves.count(), "a band per model's curve");
    let dof = compared_dof(&app);
    let d = plinth_solver::rigid::RIGID_DOF_NAMES
        .iter()
        .position(|n| *n == dof)
        .unwrap();
    let options = plinth_solver::analysis::AnalysisOptions::sweep_dofs_only();
    let grid = plinth_solver::progressive::SweepPlan::page(app.view.sweep_range_pa).uniform_grid();
    // Two of them checked against the solver (the case's own, Richart–Lysmer, and one other):
    // each band costs 22 G sweeps.
    for band in bands.into_iter().filter(|b| b.color < 2) {
        let model = SoilModel::ALL[band.color];
        let mut doc = app.doc.clone();
        doc["soil"]["model"] = model.key().into();
        let b = plinth_solver::envelope::shear_modulus_band(&doc, &grid, &options).unwrap();
        let k = b.at(0, d, 0);
        let scale = response_scale(dof).0;
        let n = grid.len();
        assert_eq!(band.points.len(), 2 * n, "{}", model.title());
        for (i, g) in grid.iter().enumerate() {
            assert_eq!(band.points[i], (g / 1e6, b.upper[i][k] * scale));
        }
    }
}
