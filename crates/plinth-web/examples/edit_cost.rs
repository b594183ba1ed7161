//! Native benchmark of the page's update logic (no drawing): what one edit costs in the solver.
//!
//! `cargo run --release -p plinth-web --example edit_cost` prints the median cost of a G-slider
//! move and of another edit (which recomputes the 100-point sweep) on the seed's block case.

use plinth_web::form::SHEAR_MODULUS_PATH;
use plinth_web::state::{update, App, Msg};
use std::time::Instant;

fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

fn main() {
    for preset in ["paper-block-1.5m", "paper-piles"] {
        let mut app = App::new(preset);
        let g0 = app.shear_modulus_pa().unwrap_or(4.9e7);
        let slide: Vec<f64> = (0..41)
            .map(|i| {
                let t = Instant::now();
                update(
                    &mut app,
                    Msg::Slide {
                        path: SHEAR_MODULUS_PATH.into(),
                        si: g0 * (0.5 + i as f64 / 40.0),
                    },
                );
                t.elapsed().as_secs_f64() * 1e3
            })
            .collect();
        let other: Vec<f64> = (0..11)
            .map(|i| {
                let t = Instant::now();
                update(
                    &mut app,
                    Msg::Edit {
                        path: "soil.poisson_ratio".into(),
                        text: format!("{}", 0.28 + 0.002 * (i % 5) as f64),
                    },
                );
                t.elapsed().as_secs_f64() * 1e3
            })
            .collect();
        println!(
            "{preset}: slider median {:.2} ms, other edit (with sweep) median {:.2} ms",
            median(slide),
            median(other)
        );
    }
}
