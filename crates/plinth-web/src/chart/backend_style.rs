//! The styles a chart hands its plotters backend: a pen (colour and width) and a sans-serif font.

use super::Rgb;
use plotters_backend::text_anchor::{HPos, Pos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, FontFamily, FontTransform,
};

/// A line or fill colour with its width, as the backend takes it.
#[derive(Clone, Copy)]
pub(super) struct Pen {
    pub(super) color: BackendColor,
    width: u32,
}

impl Pen {
    pub(super) fn line(Rgb(r, g, b): Rgb, width: u32) -> Self {
        Pen {
            color: BackendColor {
                alpha: 1.0,
                rgb: (r, g, b),
            },
            width,
        }
    }

    pub(super) fn fill(color: Rgb) -> Self {
        Pen::line(color, 1)
    }

    /// A fill that lets what is under it show through (`alpha` of the colour).
    pub(super) fn translucent(color: Rgb, alpha: f64) -> Self {
        let mut pen = Pen::line(color, 1);
        pen.color.alpha = alpha;
        pen
    }
}

impl BackendStyle for Pen {
    fn color(&self) -> BackendColor {
        self.color
    }

    fn stroke_width(&self) -> u32 {
        self.width
    }
}

/// A sans-serif text style: size (px), anchor and rotation. Canvas and SVG draw text themselves; the
/// approximate layout box is only for a backend that asks for one without measuring.
pub struct Font {
    size: f64,
    anchor: Pos,
    pub(super) transform: FontTransform,
}

impl Font {
    /// Upright sans-serif text of `size` px anchored at its `h`, `v` point.
    pub fn new(size: f64, h: HPos, v: VPos) -> Self {
        Font {
            size,
            anchor: Pos::new(h, v),
            transform: FontTransform::None,
        }
    }
}

/// Never raised: [`Font`] measures by an estimate and leaves rasterising to the backend.
#[derive(Debug)]
pub struct NoFontError;

impl std::fmt::Display for NoFontError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("no font error")
    }
}

impl std::error::Error for NoFontError {}

impl BackendTextStyle for Font {
    type FontError = NoFontError;

    fn size(&self) -> f64 {
        self.size
    }

    fn transform(&self) -> FontTransform {
        self.transform.clone()
    }

    fn anchor(&self) -> Pos {
        self.anchor
    }

    fn family(&self) -> FontFamily<'_> {
        FontFamily::SansSerif
    }

    /// About 0.55 em per character and 1.2 em per line: sans-serif's average advance.
    fn layout_box(&self, text: &str) -> Result<((i32, i32), (i32, i32)), NoFontError> {
        let width = 0.55 * self.size * text.chars().count() as f64;
        Ok((
            (0, 0),
            (width.ceil() as i32, (1.2 * self.size).ceil() as i32),
        ))
    }

    fn draw<E, F: FnMut(i32, i32, BackendColor) -> Result<(), E>>(
        &self,
        _text: &str,
        _pos: BackendCoord,
        _draw: F,
    ) -> Result<Result<(), E>, NoFontError> {
        Ok(Ok(()))
    }
}
