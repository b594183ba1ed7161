//! The page's plotters drawing backend: plotters-canvas with sizes and text metrics read from the
//! canvas itself, so a chart redraw never forces a page layout.
//!
//! `plotters_canvas::CanvasBackend` does all the drawing; two of its answers are replaced:
//!
//! - **Size.** It reports the canvas's on-screen box (`getBoundingClientRect`, a forced layout,
//!   and the CSS size, not the bitmap's: a chart scaled by CSS was drawn at the wrong size, and an
//!   off-screen canvas, which has no box, at zero). Here the size is the bitmap's own
//!   `width` × `height`, which is what the drawing calls address.
//! - **Text size.** Its default asks the text style to lay itself out, and plotters' own font
//!   backend on the web measures every text by appending a `<span>` to the page and reading its
//!   offset size: one forced layout per text, dozens per chart. Here the canvas context measures it (`measureText`),
//!   with the same font string the canvas draws it with, so the measure is also the right one.
//! - **Text and lines.** It sets the font, the fill colour, the alignment and the baseline before
//!   every text, and the stroke colour and width before every line (each a call into JavaScript,
//!   most with a string formatted and decoded); here each is set only when it differs from what
//!   the context holds. A CPU profile of G-slider moves in Chromium had these calls at a third of
//!   the charts' time.

use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
    FontTransform,
};
use plotters_canvas::CanvasBackend;
use std::cell::RefCell;
use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

type Error = DrawingErrorKind<<CanvasBackend as DrawingBackend>::ErrorType>;

/// plotters-canvas drawing on `canvas`, with the bitmap's size and the context's text metrics.
pub struct Canvas {
    inner: CanvasBackend,
    context: CanvasRenderingContext2d,
    size: (u32, u32),
    /// What the context holds now for text and lines (`None`: not known).
    text: RefCell<TextState>,
}

/// A colour as a key: its channels and its opacity's bits.
type ColorKey = ((u8, u8, u8), u64);

/// The context's text and line settings, as last set here.
#[derive(Default)]
struct TextState {
    font: Option<String>,
    fill: Option<ColorKey>,
    align: Option<&'static str>,
    baseline: Option<&'static str>,
    stroke: Option<(ColorKey, u32)>,
}

fn css_color(color: BackendColor) -> String {
    let (r, g, b) = color.rgb;
    format!("rgba({r},{g},{b},{})", color.alpha)
}

impl Canvas {
    /// Set the context's font to `font` unless it holds it already.
    fn use_font(&self, font: String) {
        let mut text = self.text.borrow_mut();
        if text.font.as_deref() != Some(font.as_str()) {
            self.context.set_font(&font);
            text.font = Some(font);
        }
    }

    /// The plotters-canvas backend draws next: it sets colours of its own.
    fn fill_changed(&self) {
        let mut state = self.text.borrow_mut();
        state.fill = None;
        state.stroke = None;
    }

    /// Set the stroke colour and width of `style` unless the context holds them already.
    fn use_stroke<S: BackendStyle>(&self, style: &S) {
        let color = style.color();
        let key = ((color.rgb, color.alpha.to_bits()), style.stroke_width());
        let mut state = self.text.borrow_mut();
        if state.stroke != Some(key) {
            self.context.set_stroke_style_str(&css_color(color));
            self.context.set_line_width(f64::from(key.1));
            state.stroke = Some(key);
        }
    }
}

impl Canvas {
    /// The backend for `canvas`; `None` when it has no 2-D context.
    pub fn new(canvas: HtmlCanvasElement) -> Option<Self> {
        let context = canvas
            .get_context("2d")
            .ok()??
            .dyn_into::<CanvasRenderingContext2d>()
            .ok()?;
        let size = (canvas.width(), canvas.height());
        let inner = CanvasBackend::with_canvas_object(canvas)?;
        Some(Canvas {
            inner,
            context,
            size,
            text: RefCell::default(),
        })
    }
}

/// The CSS font shorthand for a plotters text style, written as plotters-canvas writes it when it
/// draws the text.
fn css_font<S: BackendTextStyle>(style: &S) -> String {
    format!(
        "{} {}px {}",
        style.style().as_str(),
        style.size(),
        style.family().as_str()
    )
}

impl DrawingBackend for Canvas {
    type ErrorType = <CanvasBackend as DrawingBackend>::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.size
    }

    fn ensure_prepared(&mut self) -> Result<(), Error> {
        self.inner.ensure_prepared()
    }

    fn present(&mut self) -> Result<(), Error> {
        self.inner.present()
    }

    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> Result<(), Error> {
        self.fill_changed();
        self.inner.draw_pixel(point, color)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), Error> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        // As plotters-canvas draws it: a horizontal or vertical line half a pixel over, on the
        // pixel's centre, so that a 1 px line is sharp.
        let half = |a: i32, b: i32| if a == b { 0.5 } else { 0.0 };
        let (dx, dy) = (half(from.0, to.0), half(from.1, to.1));
        self.use_stroke(style);
        self.context.begin_path();
        self.context
            .move_to(f64::from(from.0) - dx, f64::from(from.1) - dy);
        self.context
            .line_to(f64::from(to.0) - dx, f64::from(to.1) - dy);
        self.context.stroke();
        Ok(())
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), Error> {
        self.fill_changed();
        self.inner.draw_rect(upper_left, bottom_right, style, fill)
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), Error> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        let mut path = path.into_iter();
        self.context.begin_path();
        if let Some(start) = path.next() {
            self.use_stroke(style);
            self.context.move_to(f64::from(start.0), f64::from(start.1));
            for next in path {
                self.context.line_to(f64::from(next.0), f64::from(next.1));
            }
        }
        self.context.stroke();
        Ok(())
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), Error> {
        self.fill_changed();
        self.inner.draw_circle(center, radius, style, fill)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), Error> {
        self.fill_changed();
        self.inner.fill_polygon(vert, style)
    }

    /// As plotters-canvas draws a text, its settings made only where they change.
    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), Error> {
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let baseline = match style.anchor().v_pos {
            VPos::Top => "top",
            VPos::Center => "middle",
            VPos::Bottom => "bottom",
        };
        let align = match style.anchor().h_pos {
            HPos::Left => "start",
            HPos::Right => "end",
            HPos::Center => "center",
        };
        self.use_font(css_font(style));
        {
            let mut state = self.text.borrow_mut();
            if state.baseline != Some(baseline) {
                self.context.set_text_baseline(baseline);
                state.baseline = Some(baseline);
            }
            if state.align != Some(align) {
                self.context.set_text_align(align);
                state.align = Some(align);
            }
            let fill = (color.rgb, color.alpha.to_bits());
            if state.fill != Some(fill) {
                self.context.set_fill_style_str(&css_color(color));
                state.fill = Some(fill);
            }
        }
        let turn = match style.transform() {
            FontTransform::None => 0.0,
            FontTransform::Rotate90 => 0.5,
            FontTransform::Rotate180 => 1.0,
            FontTransform::Rotate270 => 1.5,
        } * std::f64::consts::PI;
        let failed =
            |_| DrawingErrorKind::FontError(format!("cannot draw the text \"{text}\"").into());
        let (x, y) = (f64::from(pos.0), f64::from(pos.1));
        if turn == 0.0 {
            return self.context.fill_text(text, x, y).map_err(failed);
        }
        // Turned about its anchor; save and restore keep the text settings made above.
        self.context.save();
        let drawn = self
            .context
            .translate(x, y)
            .and_then(|()| self.context.rotate(turn))
            .and_then(|()| self.context.fill_text(text, 0.0, 0.0));
        self.context.restore();
        drawn.map_err(failed)
    }

    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), Error> {
        self.use_font(css_font(style));
        let metrics = self.context.measure_text(text).map_err(|_| {
            DrawingErrorKind::FontError(format!("cannot measure the text \"{text}\"").into())
        })?;
        // The font's own box, not this text's ink: every label of a size gets the same height,
        // as a line of HTML text would.
        let height = metrics.font_bounding_box_ascent() + metrics.font_bounding_box_descent();
        Ok((metrics.width().ceil() as u32, height.ceil() as u32))
    }
}
