//! The sliders' scales and tick labels (G and the machines' speeds): the ends are the slider's, in the chosen units; the grid passes through the typed value; a speed's range stays put during a drag.

use super::*;
use crate::json_path;
use crate::units::Quantity;
use crate::units::UnitSystem;
use crate::views::slider::{scale, slider_id, slider_quantity, ticks, SliderScale};
use serde_json::Value;

const G: &str = "soil.shear_modulus";

fn g_slider(app: &App) -> SliderScale {
    scale(app, G).expect("the case has soil")
}

#[test]
fn the_ticks_label_the_sliders_ends_and_quarters_in_the_chosen_units() {
    // The seed's G (500 kgf/cm² = 49.03 MPa) inside the default sweep range; the labels are the
    // scale's values at 0, ¼, ½, ¾ and 1 of its length, to 3 digits (printed(3)), in MPa and in
    // kgf/m² (1 kgf = 9.80665 N, the factor's definition).
    let mut app = solved("paper-block-1.5m");
    for (units, factor, unit) in [
        (UnitSystem::Si, 1e6, "MPa"),
        (UnitSystem::Kgf, 9.80665, "kgf/m²"),
    ] {
        update(&mut app, Msg::SetUnits(units));
        let s = g_slider(&app);
        let ticks = ticks(&app, G);
        assert_eq!(ticks.len(), 5);
        assert!(ticks[4].1.ends_with(&format!(" {unit}")), "{:?}", ticks[4]);
        for (i, (at, text)) in ticks.iter().enumerate() {
            assert_close("where", *at, i as f64 / 4.0, Tol::abs(1e-15));
            let shown = num(text.trim_end_matches(unit).trim());
            let want = (s.min + at * (s.max - s.min)) / factor;
            assert_close(&format!("{unit} tick {i}"), shown, want, printed(3));
        }
    }
}

#[test]
fn the_scales_grid_passes_through_the_typed_g_and_widens_to_take_it() {
    // A G typed off the 400-step grid, and one outside the sweep range: the thumb is at G, G is
    // a whole number of steps from the left end (so an arrow key moves it by one step), and the
    // range holds it. Whole to 1e-9 of a step (the round-off of the division).
    let mut app = solved("paper-block-1.5m");
    let (lo, hi) = app.view.sweep_range_pa;
    for g_mpa in ["25.1234", "400"] {
        update(
            &mut app,
            Msg::Edit {
                path: "soil.shear_modulus".into(),
                text: g_mpa.into(),
            },
        );
        let s = g_slider(&app);
        let g = g_mpa.parse::<f64>().unwrap() * 1e6;
        assert_close("thumb", s.value, g, Tol::rel(1e-15));
        let steps = (s.value - s.min) / s.step;
        assert_close("whole steps", steps, steps.round(), Tol::abs(1e-9));
        assert!(s.min <= g && g <= s.max && s.min <= lo + s.step && s.max >= hi);
    }
}

#[test]
fn g_and_every_machines_speed_have_a_slider_each_with_its_own_id() {
    // The fields with a slider: G and each machine's speed, no other (a load table's own `speed_rpm` is the table's, not a machine's).
    let table: [(&str, Option<Quantity>); 5] = [
        (G, Some(Quantity::Modulus)),
        ("machines[0].speed_rpm", Some(Quantity::SpeedRpm)),
        ("machines[1].speed_rpm", Some(Quantity::SpeedRpm)),
        ("loads[0].law.table.speed_rpm", None),
        ("soil.poisson_ratio", None),
    ];
    for (path, want) in table {
        assert_eq!(slider_quantity(path), want, "{path}");
    }
    let ids = [G, "machines[0].speed_rpm", "machines[1].speed_rpm"].map(slider_id);
    assert_eq!(ids[0], "g-slider");
    assert!(ids[1] != ids[2] && ids[1].ends_with("-slider"), "{ids:?}");
}

#[test]
fn a_speed_sliders_ticks_span_the_speed_sweeps_range_in_rpm() {
    // The fan at 1480 rpm: the slider spans the speed sweep's default range, 0.1x to 1.5x its
    // speed (148 to 2220 rpm; the left end is on the grid through the speed, up to a step below
    // 148), the labels at its quarters to 3 digits, rpm in both systems. The sweeps are not
    // needed (a complete speed sweep takes minutes in a debug build).
    let mut app = App::new("two-machines");
    let path = "machines[0].speed_rpm";
    for units in [UnitSystem::Si, UnitSystem::Kgf] {
        update(&mut app, Msg::SetUnits(units));
        let s = scale(&app, path).expect("a running speed");
        assert!(s.min <= 148.0 && 148.0 < s.min + s.step, "{s:?}");
        assert_close("right end", s.max, 2220.0, Tol::rel(1e-12));
        assert_close("thumb", s.value, 1480.0, Tol::rel(1e-15));
        let steps = (s.value - s.min) / s.step;
        assert_close("whole steps", steps, steps.round(), Tol::abs(1e-9));
        let labels = ticks(&app, path);
        assert_eq!(labels.len(), 5);
        assert!(labels[4].1.ends_with(" rpm"), "{labels:?}");
        for (i, (at, text)) in labels.iter().enumerate() {
            let want = s.min + at * (s.max - s.min);
            let shown = num(text.trim_end_matches("rpm").trim());
            assert_close(&format!("tick {i}"), shown, want, printed(3));
        }
    }
}

#[test]
fn a_speed_sliders_range_stays_put_during_a_drag_and_follows_a_typed_speed() {
    let mut app = App::new("two-machines");
    let path = "machines[1].speed_rpm";
    let before = scale(&app, path).unwrap();
    // Dragging the compressor from 990 to 1400 rpm: the speed and the thumb move, the range
    // stays (the right end and the step; the left end moves by less than a step to keep the
    // grid through the value), so the thumb stays under the pointer.
    for rpm in [1100.0, 1250.0, 1400.0] {
        update(
            &mut app,
            Msg::Slide {
                path: path.into(),
                si: rpm,
            },
        );
        let s = scale(&app, path).unwrap();
        assert_eq!((s.max, s.step), (before.max, before.step));
        assert!(s.min <= 99.0 && 99.0 < s.min + s.step, "{s:?}");
        assert_eq!(s.value, rpm);
    }
    assert_eq!(
        json_path::get(&app.doc, path).and_then(Value::as_f64),
        Some(1400.0)
    );
    // The other machine's slider is laid around its own speed, as before.
    assert_close(
        "fan's right end",
        scale(&app, "machines[0].speed_rpm").unwrap().max,
        2220.0,
        Tol::rel(1e-12),
    );
    // Typing a speed lays the range around it: 0.1x to 1.5x of 600 rpm.
    update(
        &mut app,
        Msg::Edit {
            path: path.into(),
            text: "600".into(),
        },
    );
    let s = scale(&app, path).unwrap();
    assert!(s.min <= 60.0 && 60.0 < s.min + s.step, "{s:?}");
    assert_close("typed: right end", s.max, 900.0, Tol::rel(1e-12));
    // A drag, then undo: the slider holds the speed undone to (a step of typing and dragging
    // one field is one undo step), and a new preset forgets the drag.
    update(
        &mut app,
        Msg::Slide {
            path: path.into(),
            si: 800.0,
        },
    );
    update(&mut app, Msg::Undo);
    let undone = json_path::get(&app.doc, path)
        .and_then(Value::as_f64)
        .unwrap();
    assert!(undone != 800.0);
    let s = scale(&app, path).unwrap();
    assert!(
        s.min <= undone && undone <= s.max && s.value == undone,
        "{s:?}"
    );
    update(&mut app, Msg::LoadPreset("two-machines".into()));
    assert_eq!(app.view.slider_from, None);
    assert_close(
        "preset: right end",
        scale(&app, path).unwrap().max,
        1485.0,
        Tol::rel(1e-12),
    );
}
