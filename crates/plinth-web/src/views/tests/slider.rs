//! The G slider's scale and tick labels: the ends are the slider's, in the chosen units; the grid passes through the typed G.

use super::*;
use crate::units::UnitSystem;
use crate::views::slider::{g_slider, g_slider_ticks};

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
        let ticks = g_slider_ticks(&app);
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
