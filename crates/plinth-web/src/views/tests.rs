//! Tests of the page's charts and tables against what they show: the solver's results recomputed
//! or re-derived by another route (seed Eq. 1, the case's own numbers, sums and bounds).
//!
//! Cells are text: a number shown by `format_number` has 6 significant digits, so it is compared
//! with [`printed`]`(6)`; the matrices (`{:.4e}`) with `printed(5)`, the CSV (`{:.9e}`) with
//! `printed(10)`. Chart points are numbers and are compared with round-off tolerances.
//!
//! Here: the time chart (C.G. and points), the CSV, the messages and the cross-check; in
//! `tests/charts.rs` the sweep, resonance, load and plan charts; in `tests/tables.rs` the
//! amplitude, modes and matrix tables; the section tables (`sections.rs`) in `sections/tests.rs`.
//! The helpers here are shared by all four.

use super::*;
use crate::chart::Style;
use crate::state::{cross_check, update, CrossCheck, Measure, Msg, Results};
use plinth_solver::rigid::point_transform;
use plinth_solver::steady_state::TimeHistory;
use plinth_solver::tolerance::{assert_close, Tol};

mod charts;
mod machines;
mod scene;
mod slider;
mod tables;

/// A value printed with `digits` significant digits is within half a unit of its last digit:
/// at most `0.5 · 10^(1 − digits)` of the value. The factor 1.001 covers the binary–decimal
/// round-off of printing and parsing (~1e-16), far below the rounding itself.
pub(super) fn printed(digits: i32) -> Tol {
    Tol::rel(0.5 * 10f64.powi(1 - digits) * 1.001)
}

/// The number in a cell (`"-52.1446"`, `"1.36836e7"`, `"0.0012 µm"`: the first word).
pub(super) fn num(cell: &str) -> f64 {
    let word = cell.split_whitespace().next().unwrap_or_default();
    word.parse()
        .unwrap_or_else(|_| panic!("cell `{cell}` is not a number"))
}

/// The page state on a preset, solved.
pub(super) fn solved(preset: &str) -> App {
    let mut app = App::new(preset);
    crate::state::complete_sweep(&mut app);
    assert!(
        app.results.is_some() && !app.stale,
        "{preset}: {:?} {:?}",
        app.case_problems,
        app.field_problems
    );
    app
}

pub(super) fn results(app: &App) -> &Results {
    app.results.as_ref().expect("solved")
}

/// The table whose title starts with `start`.
pub(super) fn table<'a>(tables: &'a [Table], start: &str) -> &'a Table {
    tables
        .iter()
        .find(|t| t.title.starts_with(start))
        .unwrap_or_else(|| {
            let titles: Vec<_> = tables.iter().map(|t| &t.title).collect();
            panic!("no table `{start}…` among {titles:?}")
        })
}

/// The index of the column headed `header`.
pub(super) fn column(t: &Table, header: &str) -> usize {
    t.header
        .iter()
        .position(|h| h == header)
        .unwrap_or_else(|| panic!("`{}` has no column `{header}`: {:?}", t.title, t.header))
}

/// The combined C.G. of a block or pile case from its own numbers: `Σ m·x / Σ m` over the units
/// and the block (seed Eq. 4), without the solver.
pub(super) fn cg_of(doc: &Value) -> [f64; 3] {
    let mut parts: Vec<(f64, [f64; 3])> = doc["units"]
        .as_array()
        .unwrap()
        .iter()
        .map(|u| (u["mass"].as_f64().unwrap(), xyz(&u["position"])))
        .collect();
    parts.push((block_mass(&doc["block"]), block_centre(&doc["block"])));
    let m: f64 = parts.iter().map(|p| p.0).sum();
    std::array::from_fn(|i| parts.iter().map(|(mi, x)| mi * x[i]).sum::<f64>() / m)
}

/// A block's centre from its own numbers: `centre`, or `depth / 2` below `top_centre`.
pub(super) fn block_centre(b: &Value) -> [f64; 3] {
    if b.get("centre").is_some() {
        return xyz(&b["centre"]);
    }
    let [x, y, z] = xyz(&b["top_centre"]);
    [x, y, z - b["depth"].as_f64().unwrap() / 2.0]
}

/// A block's mass from its own numbers: `mass`, or `size_x · size_y · depth · density` (2400
/// kg/m³ when neither is given).
pub(super) fn block_mass(b: &Value) -> f64 {
    let f = |k: &str| b[k].as_f64().unwrap();
    b["mass"].as_f64().unwrap_or_else(|| {
        f("size_x") * f("size_y") * f("depth") * b["density"].as_f64().unwrap_or(2400.0)
    })
}

fn xyz(v: &Value) -> [f64; 3] {
    std::array::from_fn(|i| v[i].as_f64().unwrap())
}

/// The series of `spec` drawn in `style`, in their order.
pub(super) fn of_style(spec: &ChartSpec, style: Style) -> Vec<&Series> {
    spec.series.iter().filter(|s| s.style == style).collect()
}

fn series<'a>(spec: &'a ChartSpec, label: &str) -> &'a Series {
    spec.series
        .iter()
        .find(|s| s.label == label)
        .unwrap_or_else(|| {
            let labels: Vec<_> = spec.series.iter().map(|s| &s.label).collect();
            panic!("`{}` has no series `{label}`: {labels:?}", spec.title)
        })
}

/// The label a DOF's curve has: `p — translation along x (µm)`, `θy — rotation about y (µrad)`,
/// `x1`.
fn label_of(dof: &str) -> String {
    dof_label(dof)
}

/// The C.G. history by direct summation: another route than the analysis' (an inverse FFT for
/// the seed's many harmonics).
fn direct_history(app: &App) -> TimeHistory {
    results(app)
        .analysis
        .steady_state
        .time_history_direct(TIME_POINTS)
}

/// Every curve of `spec` equals `expected` (rows per name, SI) scaled to µm/µrad at the times
/// `t_s`, closed at `period`; a curve labelled `≡ 0` is one whose values are negligible.
/// Tolerance: 1e-10 of the chart's largest value, well above the round-off (~1e-14) of summing
/// the seed's ~100 harmonics two ways (direct sum, inverse FFT), far below any wrong scale, sign
/// or shift.
fn assert_curves(
    spec: &ChartSpec,
    names: &[String],
    t_s: &[f64],
    expected: &[Vec<f64>],
    period: f64,
) {
    let peak = expected
        .iter()
        .flatten()
        .map(|v| v.abs())
        .fold(0.0, f64::max);
    for (i, name) in names.iter().enumerate() {
        let (scale, _) = response_scale(name);
        let own = expected[i].iter().map(|v| v.abs()).fold(0.0, f64::max);
        if let Some(s) = spec
            .series
            .iter()
            .find(|s| s.label == format!("{} ≡ 0", label_of(name)))
        {
            assert!(s.points.is_empty());
            assert!(own <= 2e-9 * peak, "{name} drawn as ≡ 0 but is {own:e}");
            continue;
        }
        let s = series(spec, &label_of(name));
        assert_eq!(s.style, Style::Line);
        assert_eq!(s.color, i, "{name}: a DOF keeps its colour");
        assert_eq!(
            s.points.len(),
            t_s.len() + 1,
            "{name}: the samples and the closing point"
        );
        let tol = Tol::abs(1e-10 * peak * scale);
        for (j, (&t, &v)) in t_s.iter().zip(&expected[i]).enumerate() {
            assert_close(&format!("{name} t[{j}]"), s.points[j].0, t, Tol::abs(1e-12));
            assert_close(&format!("{name} x[{j}]"), s.points[j].1, v * scale, tol);
        }
        let last = s.points[t_s.len()];
        assert_eq!(
            last,
            (period, s.points[0].1),
            "{name}: closed at the period"
        );
    }
}

/// The time chart on every preset is the C.G. history (direct summation) in µm and µrad, over the
/// period the title names: the seed's loads repeat every 720° at 1000 rpm, 0.12 s.
#[test]
fn time_chart_is_the_history_in_micrometres_over_the_named_period() {
    for (preset, period_s, at, y_label) in [
        (
            "paper-block-1.5m",
            Some(0.12),
            "at the combined C.G.",
            "displacement (µm) / rotation (µrad)",
        ),
        (
            "paper-block-0.3m",
            Some(0.12),
            "at the combined C.G.",
            "displacement (µm) / rotation (µrad)",
        ),
        (
            "paper-piles",
            Some(0.12),
            "at the combined C.G.",
            "displacement (µm) / rotation (µrad)",
        ),
        // The 3-DOF system: ω = 10, 40, 50 rad/s, common period 2π/10 s; no units of its own.
        (
            "paper-3dof",
            Some(std::f64::consts::TAU / 10.0),
            "",
            "response (model units)",
        ),
    ] {
        let app = solved(preset);
        let spec = time_chart(&app);
        let state = &results(&app).analysis.steady_state;
        if let Some(t) = period_s {
            // The common period is found from rational frequency ratios: exact but for round-off.
            assert_close(
                &format!("{preset} period"),
                state.period.period_s,
                t,
                Tol::rel(1e-12),
            );
        }
        let expected_title = format!(
            "Steady-state response{}{at} over one period ({} s)",
            if at.is_empty() { "" } else { " " },
            format_number(state.period.period_s)
        );
        assert_eq!(spec.title, expected_title, "{preset}");
        assert_eq!(spec.y_label, y_label, "{preset}");
        assert_eq!(spec.x_label, "t (s)");
        assert!(!spec.stale);
        let h = direct_history(&app);
        assert_eq!(h.t_s.len(), TIME_POINTS);
        assert_eq!(
            spec.series.len(),
            h.dof_names.len(),
            "{preset}: one per DOF"
        );
        assert_curves(
            &spec,
            &h.dof_names,
            &h.t_s,
            &h.values,
            state.period.period_s,
        );
    }
}

/// Hidden series are absent (the others keep their colours) and the axis names what is left;
/// showing a series again brings it back.
#[test]
fn hidden_series_are_left_out_of_the_time_chart() {
    let mut app = solved("paper-block-1.5m");
    let all: Vec<String> = results(&app).analysis.steady_state.dof_names.clone();
    for (hide, y_label) in [
        (&["theta_y"][..], "displacement (µm) / rotation (µrad)"),
        (&["theta_x", "theta_y", "theta_z"][..], "displacement (µm)"),
        (&["p", "q", "r"][..], "rotation (µrad)"),
    ] {
        for name in hide {
            update(&mut app, Msg::ToggleSeries(name.to_string()));
        }
        let spec = time_chart(&app);
        assert_eq!(spec.y_label, y_label, "{hide:?}");
        for (i, name) in all.iter().enumerate() {
            let shown = spec
                .series
                .iter()
                .find(|s| s.label.starts_with(&label_of(name)));
            if hide.contains(&name.as_str()) {
                assert!(shown.is_none(), "{name} hidden: {:?}", spec.series);
            } else {
                assert_eq!(shown.map(|s| s.color), Some(i), "{name} shown");
            }
        }
        // The sweep chart hides the same series.
        let sweep = sweep_chart(&app).unwrap();
        assert_eq!(sweep.series.len(), all.len() - hide.len(), "{hide:?}");
        for name in hide {
            update(&mut app, Msg::ToggleSeries(name.to_string()));
        }
        assert_eq!(time_chart(&app).series.len(), all.len(), "shown again");
    }
}

/// The points the point tests select: a unit, a block corner, a pile head.
const POINTS: [(&str, &str); 3] = [
    ("paper-block-1.5m", "engine"),
    ("paper-block-1.5m", "block top corner (+x,+y)"),
    ("paper-piles", "pile 3 head"),
];

/// A point's motion by seed Eq. 1 from the case's own numbers: `T(a)` with `a` the point less the
/// C.G., and `T(a) · X_cg(t)` over the C.G. history (direct summation), rows `p … theta_z`.
struct PointMotion {
    t: [[f64; 6]; 6],
    t_s: Vec<f64>,
    values: Vec<Vec<f64>>,
    names: Vec<String>,
}

fn point_motion(app: &App, point: &str) -> PointMotion {
    let p = results(app)
        .points
        .iter()
        .find(|p| p.name == point)
        .unwrap_or_else(|| panic!("{} has a point `{point}`", app.preset));
    let cg = cg_of(&app.doc);
    let position = expected_position(&app.doc, point);
    let a: [f64; 3] = std::array::from_fn(|i| position[i] - cg[i]);
    for (i, (&solver, &ours)) in p.position_m.iter().zip(&a).enumerate() {
        // The solver's own offset, against the case's numbers: round-off of a few sums.
        assert_close(&format!("{point} a[{i}]"), solver, ours, Tol::abs(1e-12));
    }
    let transform = point_transform(a.into());
    let t: [[f64; 6]; 6] = std::array::from_fn(|i| std::array::from_fn(|k| transform[(i, k)]));
    let h = direct_history(app);
    let values = (0..6)
        .map(|i| {
            (0..TIME_POINTS)
                .map(|j| (0..6).map(|k| t[i][k] * h.values[k][j]).sum())
                .collect()
        })
        .collect();
    PointMotion {
        t,
        t_s: h.t_s,
        values,
        names: plinth_solver::rigid::RIGID_DOF_NAMES
            .map(String::from)
            .to_vec(),
    }
}

/// A selected point's chart is seed Eq. 1 applied to the C.G. history, titled with the point.
#[test]
fn a_selected_points_chart_is_seed_eq_1_applied_to_the_cg_motion() {
    for (preset, point) in POINTS {
        let mut app = solved(preset);
        let motion = point_motion(&app, point);
        update(&mut app, Msg::SelectPoint(Some(point.to_string())));
        let spec = time_chart(&app);
        assert!(
            spec.title.contains(&format!("at {point} over one period")),
            "{}",
            spec.title
        );
        let period = results(&app).analysis.steady_state.period.period_s;
        assert_curves(&spec, &motion.names, &motion.t_s, &motion.values, period);
        update(&mut app, Msg::SelectPoint(None));
        assert!(time_chart(&app).title.contains("at the combined C.G."));
    }
}

/// A selected point's amplitude table is that point's motion (the page maps it on demand; the
/// table once looked for the analysis' point results, which the page does not compute, and
/// vanished): its mean is `T(a)` times the C.G. means (the static part maps linearly), no sample
/// of the mapped history lies outside its min and max, and max |x| and half peak-to-peak follow
/// from them. Tolerance: 6 printed digits (of each cell used), and round-off (1e-9 of the largest
/// motion) on the rows that are zero by symmetry.
#[test]
fn a_selected_points_amplitude_table_is_its_motions() {
    for (preset, point) in POINTS {
        let mut app = solved(preset);
        let motion = point_motion(&app, point);
        let cg_stats = results(&app).analysis.amplitudes.clone().unwrap();
        update(&mut app, Msg::SelectPoint(Some(point.to_string())));
        let table = amplitude_table(&app).expect("the point's amplitude table");
        assert_eq!(table.rows.len(), 6, "{point}");
        let peak = 1e6
            * motion
                .values
                .iter()
                .flatten()
                .map(|v| v.abs())
                .fold(0.0, f64::max);
        let tol = Tol {
            rel: printed(6).rel,
            abs: 1e-9 * peak,
        };
        let slack = |v: f64| tol.abs + tol.rel * v.abs();
        for (i, row) in table.rows.iter().enumerate() {
            let name = &motion.names[i];
            let (scale, _) = response_scale(name);
            assert_eq!(row[0], label_of(name));
            let what = format!("{point} {name}");
            let mean: f64 = (0..6).map(|k| motion.t[i][k] * cg_stats[k].mean).sum();
            assert_close(&format!("{what} mean"), num(&row[1]), mean * scale, tol);
            let (lo, hi) = motion.values[i]
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                    (a.min(v * scale), b.max(v * scale))
                });
            let (min, max) = (num(&row[2]), num(&row[3]));
            assert!(
                min <= lo + slack(lo),
                "{what}: min {min} above a sample {lo}"
            );
            assert!(
                max >= hi - slack(hi),
                "{what}: max {max} below a sample {hi}"
            );
            // From the shown min and max: their rounding adds to the cell's own.
            let max_abs = min.abs().max(max.abs());
            let within = Tol::abs(slack(max_abs) * 2.0);
            assert_close(&format!("{what} max |x|"), num(&row[4]), max_abs, within);
            let half = (max - min) / 2.0;
            let within = Tol::abs((slack(min) + slack(max)) / 2.0 + slack(half));
            assert_close(&format!("{what} half p-p"), num(&row[5]), half, within);
        }
        // Back at the C.G.: the DOFs' own table.
        update(&mut app, Msg::SelectPoint(None));
        assert_eq!(amplitude_table(&app).unwrap().rows.len(), cg_stats.len());
    }
}

/// Where a named output point is in case coordinates, from the case: a unit's position, or a
/// corner of the block's top face, or a pile head (layout about the C.G., heads at the base).
fn expected_position(doc: &Value, point: &str) -> [f64; 3] {
    if let Some(u) = doc["units"]
        .as_array()
        .unwrap()
        .iter()
        .find(|u| u["name"] == point)
    {
        return xyz(&u["position"]);
    }
    let b = &doc["block"];
    let c = block_centre(b);
    let (sx, sy, d) = (
        b["size_x"].as_f64().unwrap(),
        b["size_y"].as_f64().unwrap(),
        b["depth"].as_f64().unwrap(),
    );
    match point {
        "block top corner (+x,+y)" => [c[0] + sx / 2.0, c[1] + sy / 2.0, c[2] + d / 2.0],
        "pile 3 head" => {
            let cg = cg_of(doc);
            let at = &doc["piles"]["layout"][2]["position"];
            let (x, y) = (at[0].as_f64().unwrap(), at[1].as_f64().unwrap());
            [cg[0] + x, cg[1] + y, c[2] - d / 2.0]
        }
        _ => panic!("no expected position for {point}"),
    }
}

/// The sentence a stale page opens its messages with.
const STALE: &str =
    "The results shown are from the last valid input (stale): correct the marked fields.";

/// Stability is said once, first, as a warning only when unstable (the seed's 3-DOF case has an
/// indefinite K); a stale state opens with the stale sentence, gone once the input is valid;
/// a case problem is shown as a warning.
#[test]
fn messages_say_stability_once_and_staleness_first() {
    for (preset, unstable) in [
        ("paper-3dof", true),
        ("paper-block-1.5m", false),
        ("paper-piles", false),
    ] {
        let app = solved(preset);
        let m = messages(&app);
        let stability: Vec<_> = m
            .iter()
            .filter(|(_, text)| text.starts_with("stable:") || text.starts_with("unstable:"))
            .collect();
        assert_eq!(stability.len(), 1, "{preset}: {m:?}");
        assert_eq!(m[0], *stability[0], "{preset}: stability first");
        assert_eq!(m[0].0, unstable, "{preset}: a warning only when unstable");
        let said = m.iter().filter(|(_, t)| t.contains("unstable")).count();
        assert_eq!(said, usize::from(unstable), "{preset}: {m:?}");
        if unstable {
            assert!(m[0].1.contains("not reached from rest"), "{}", m[0].1);
        }
    }
    let mut app = solved("paper-block-1.5m");
    update(
        &mut app,
        Msg::Edit {
            path: "units[0].mass".into(),
            text: "12x".into(),
        },
    );
    let m = messages(&app);
    assert_eq!(m[0], (true, STALE.to_string()), "{m:?}");
    assert_eq!(m.iter().filter(|(_, t)| t == STALE).count(), 1);
    assert!(time_chart(&app).stale && sweep_chart(&app).unwrap().stale);
    update(
        &mut app,
        Msg::Edit {
            path: "units[0].mass".into(),
            text: "3603".into(),
        },
    );
    assert!(messages(&app).iter().all(|(_, t)| t != STALE));
    update(&mut app, Msg::LoadPreset("no-such-case".into()));
    assert_eq!(
        messages(&app)[0],
        (
            true,
            "there is no built-in case named `no-such-case`".to_string()
        )
    );
}

/// The CSV is three titled blocks separated by blank lines, SI units in every header, numbers as
/// exact text: the shown history (a `t (s)` column and one per DOF or point row, 512 rows, each
/// value the direct-sum history to round-off: 1e-10 of the largest value), the amplitudes of
/// displacement, velocity and acceleration (the solver's statistics, read back exactly), and the
/// modes (frequencies read back exactly). Stale results are refused in words.
#[test]
fn results_csv_is_the_shown_history_amplitudes_and_modes_in_si() {
    for (preset, point) in [
        ("paper-block-1.5m", None),
        ("paper-3dof", None),
        ("paper-piles", Some("pile 3 head")),
    ] {
        let mut app = solved(preset);
        let (names, t_s, values) = match point {
            None => {
                let h = direct_history(&app);
                (h.dof_names, h.t_s, h.values)
            }
            Some(p) => {
                let m = point_motion(&app, p);
                update(&mut app, Msg::SelectPoint(Some(p.to_string())));
                (m.names, m.t_s, m.values)
            }
        };
        let csv = results_csv(&app).unwrap();
        let blocks: Vec<Vec<&str>> = csv.split("\n\n").map(|b| b.lines().collect()).collect();
        // A heading and three blocks (two where the analysis has no modes, as for paper-3dof,
        // whose page shows no modes table either).
        let modes = results(&app).analysis.modes.as_deref();
        assert_eq!(blocks.len(), 3 + usize::from(modes.is_some()), "{preset}");
        assert!(blocks[0][0].contains("SI units"), "{}", blocks[0][0]);
        let history = &blocks[1];
        assert!(
            history[0].starts_with("\"# Time history "),
            "{}",
            history[0]
        );
        let units = |d: &str| match response_scale(d).1 {
            "µm" => ["m", "m/s", "m/s²"],
            "µrad" => ["rad", "rad/s", "rad/s²"],
            _ => ["model unit", "model unit/s", "model unit/s²"],
        };
        let mut header = vec!["t (s)".to_string()];
        header.extend(
            names
                .iter()
                .map(|d| format!("{} ({})", dof_symbol(d).0, units(d)[0])),
        );
        assert_eq!(history[1], header.join(","));
        let rows: Vec<Vec<f64>> = history[2..]
            .iter()
            .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
            .collect();
        assert_eq!(rows.len(), TIME_POINTS, "{preset}");
        let peak = values.iter().flatten().map(|v| v.abs()).fold(0.0, f64::max);
        let tol = Tol {
            rel: 1e-12,
            abs: 1e-10 * peak,
        };
        for (j, row) in rows.iter().enumerate() {
            assert_eq!(row.len(), names.len() + 1);
            assert_close(&format!("{preset} t[{j}]"), row[0], t_s[j], Tol::rel(1e-15));
            for (d, name) in names.iter().enumerate() {
                let what = format!("{preset} {name}[{j}]");
                assert_close(&what, row[d + 1], values[d][j], tol);
            }
        }
        let amplitudes = &blocks[2];
        assert!(amplitudes[0].contains("max |x| includes the static offset"));
        assert!(!csv.contains("  "), "no empty place words");
        let mut header = vec!["statistic".to_string()];
        for d in &names {
            for (w, u) in ["displacement", "velocity", "acceleration"]
                .iter()
                .zip(units(d))
            {
                header.push(format!("{} {w} ({u})", dof_symbol(d).0));
            }
        }
        assert_eq!(amplitudes[1], header.join(","));
        let (_, stats) = motion::shown_stats(&app).unwrap();
        for (k, line) in amplitudes[2..].iter().enumerate() {
            let cells: Vec<&str> = line.split(',').collect();
            assert_eq!(
                cells[0],
                ["mean", "min", "max", "max |x|", "half peak-to-peak", "RMS"][k]
            );
            for d in 0..names.len() {
                for (q, s) in stats.iter().enumerate() {
                    let s = &s[d];
                    let v = [s.mean, s.min, s.max, s.max_abs, s.half_peak_to_peak, s.rms][k];
                    assert_eq!(
                        cells[1 + 3 * d + q].parse::<f64>().unwrap(),
                        v,
                        "{preset} {line}"
                    );
                }
            }
        }
        if let Some(modes) = modes {
            let block = &blocks[3];
            assert!(block[1].starts_with("mode,f (Hz),dominant DOF,energy share (-),shape "));
            assert_eq!(block.len(), 2 + modes.len());
            for (row, m) in block[2..].iter().zip(modes) {
                let f: f64 = row.split(',').nth(1).unwrap().parse().unwrap();
                assert_eq!(f, m.freq_hz, "{preset}");
            }
        }
        // Stale results are not exported.
        app.stale = true;
        let refused = results_csv(&app).unwrap_err();
        assert!(refused.contains("stale"), "{refused}");
    }
}

/// After the page's cross-check (`state::cross_check`, sent as `Msg::CrossChecked`) the table
/// reports the agreement the verification found (the block case: below 1e-5 of the amplitude
/// with the page's 1e-9 per step), the run times and their ratio; the time chart overlays the
/// integrated dots, each within the reported largest difference of the Fourier history at its
/// time. A failed check says why and gives no ratio.
#[test]
fn cross_check_table_reports_the_agreement_and_the_chart_overlays_it() {
    let mut app = solved("paper-block-0.3m");
    assert!(
        cross_check_table(&app).is_none(),
        "nothing before the overlay"
    );
    update(&mut app, Msg::SetOverlay(true));
    let v = cross_check(&app).expect("the block case integrates");
    update(
        &mut app,
        Msg::CrossChecked(CrossCheck {
            result: Ok(v.clone()),
            fourier_ms: 2.0,
            integration_ms: 50.0,
        }),
    );
    let t = cross_check_table(&app).expect("a cross-check table");
    assert_eq!(
        t.title,
        "Built-in time integration vs the Fourier steady state"
    );
    let cell = |label: &str| -> &str {
        &t.rows
            .iter()
            .find(|r| r[0] == label)
            .unwrap_or_else(|| panic!("no row `{label}`: {:?}", t.rows))[1]
    };
    assert!(
        cell("method").contains("Dormand–Prince"),
        "{}",
        cell("method")
    );
    let rel = num(cell("largest difference / amplitude"));
    assert_close("relative difference", rel, v.max_rel_difference, printed(3));
    assert!(rel < 1e-5, "the methods agree: {rel:e}");
    for (d, e) in v
        .integrated
        .dof_names
        .iter()
        .zip(&v.per_dof_max_abs_difference)
    {
        let (scale, unit) = response_scale(d);
        let shown = cell(&format!("largest difference in {}", dof_symbol(d).0));
        assert!(shown.ends_with(unit), "{shown}");
        assert_close(
            &format!("difference in {d}"),
            num(shown),
            e * scale,
            printed(6),
        );
    }
    assert_eq!(cell("integration steps"), v.steps.to_string());
    assert_eq!(
        cell("simulated time"),
        format!("{} s", format_number(v.simulated_s))
    );
    assert_eq!(cell("Fourier solve (this page)"), "2.0 ms");
    assert_eq!(cell("time integration (this page)"), "50.0 ms");
    assert_eq!(cell("ratio"), "25×");

    let spec = time_chart(&app);
    let state = &results(&app).analysis.steady_state;
    let overlaid = spec
        .series
        .iter()
        .filter(|s| s.style == Style::Dots)
        .count();
    assert_eq!(overlaid, 3, "p, θy, θz move; q, r, θx are zero by symmetry");
    for (d, name) in v.integrated.dof_names.iter().enumerate() {
        let label = format!("{}: time integration", dof_symbol(name).0);
        let drawn = spec.series.iter().any(|s| s.label == label_of(name));
        let Some(dots) = spec.series.iter().find(|s| s.label == label) else {
            assert!(!drawn, "{name} is drawn without its dots");
            continue;
        };
        assert!(drawn, "{name}: dots only beside a drawn curve");
        assert_eq!(dots.style, Style::Dots);
        assert_eq!(dots.color, d);
        let (scale, _) = response_scale(name);
        // The verification's own largest difference bounds every dot (plus round-off).
        let bound = v.per_dof_max_abs_difference[d] * scale * 1.001 + 1e-12;
        for &(t, y) in &dots.points {
            let fourier = state.displacement(t)[d] * scale;
            assert_close(&format!("{name} at {t}"), y, fourier, Tol::abs(bound));
        }
    }

    update(
        &mut app,
        Msg::CrossChecked(CrossCheck {
            result: Err("the supports are frequency dependent".into()),
            fourier_ms: 2.0,
            integration_ms: 0.0,
        }),
    );
    let t = cross_check_table(&app).unwrap();
    assert_eq!(
        t.rows[0],
        ["not possible", "the supports are frequency dependent"]
    );
    assert!(t.rows.iter().all(|r| r[0] != "ratio"));
    assert!(time_chart(&app)
        .series
        .iter()
        .all(|s| !s.label.ends_with("time integration")));
}

/// The time chart's check boxes name the series it can show: the C.G. DOFs, or a selected
/// point's six motions (the page offered none for a point: it looked in the analysis' points,
/// which the page does not compute).
#[test]
fn the_series_check_boxes_are_those_the_time_chart_draws() {
    let mut app = App::new("paper-block-1.5m");
    let dofs = app
        .results
        .as_ref()
        .unwrap()
        .analysis
        .steady_state
        .dof_names
        .clone();
    assert_eq!(series_names(&app), dofs);
    update(&mut app, Msg::SelectPoint(Some("engine".into())));
    let rigid: Vec<String> = plinth_solver::rigid::RIGID_DOF_NAMES
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(series_names(&app), rigid);
    assert_eq!(time_chart(&app).series.len(), rigid.len());
    update(&mut app, Msg::ToggleSeries("q".into()));
    assert_eq!(time_chart(&app).series.len(), rigid.len() - 1);
}
