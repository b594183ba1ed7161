//! The only module that touches the DOM: builds the page and wires events to the state.

use plotters::prelude::*;
use plotters_canvas::CanvasBackend;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::JsCast;
use web_sys::{HtmlCanvasElement, HtmlInputElement};

pub fn mount() {
    let document = web_sys::window().unwrap().document().unwrap();
    let body = document.body().unwrap();
    let input: HtmlInputElement = document
        .create_element("input")
        .unwrap()
        .dyn_into()
        .unwrap();
    input.set_id("freq");
    input.set_value("1");
    let canvas: HtmlCanvasElement = document
        .create_element("canvas")
        .unwrap()
        .dyn_into()
        .unwrap();
    canvas.set_id("plot");
    canvas.set_width(800);
    canvas.set_height(400);
    body.append_child(&input).unwrap();
    body.append_child(&canvas).unwrap();
    draw(&canvas, 1.0);
    let c2 = canvas.clone();
    let i2 = input.clone();
    let cb = Closure::<dyn FnMut()>::new(move || {
        let f: f64 = i2.value().parse().unwrap_or(1.0);
        draw(&c2, f);
    });
    input
        .add_event_listener_with_callback("input", cb.as_ref().unchecked_ref())
        .unwrap();
    cb.forget();
}

fn draw(canvas: &HtmlCanvasElement, f: f64) {
    let root = CanvasBackend::with_canvas_object(canvas.clone())
        .unwrap()
        .into_drawing_area();
    root.fill(&WHITE).unwrap();
    let mut chart = ChartBuilder::on(&root)
        .margin(10)
        .x_label_area_size(30)
        .y_label_area_size(40)
        .build_cartesian_2d(0.0..1.0, -1.2..1.2)
        .unwrap();
    chart.configure_mesh().draw().unwrap();
    chart
        .draw_series(LineSeries::new(
            (0..=200).map(|i| {
                let t = i as f64 / 200.0;
                (t, (std::f64::consts::TAU * f * t).sin())
            }),
            &RED,
        ))
        .unwrap();
    root.present().unwrap();
}
