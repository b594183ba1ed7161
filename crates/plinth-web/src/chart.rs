//! Chart specifications built from results, and drawing them on any plotters drawing backend.
//!
//! Pure: the page draws through plotters-canvas (`crate::canvas`), the native tests into an SVG
//! string through plotters-svg. The layout (title, axes, ticks, grid, curves, legend) is drawn
//! here with the backend's primitives rather than by plotters' chart builder: the charts need a
//! fraction of it, and its generic coordinate, mesh and element machinery was a tenth of the
//! page's WebAssembly.

use plotters_backend::text_anchor::{HPos, Pos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
    FontFamily, FontTransform,
};

/// A colour, 8 bits per channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rgb(pub u8, pub u8, pub u8);

/// Okabe–Ito colour-blind-safe palette (Okabe & Ito 2008, "Color Universal Design").
pub const PALETTE: [Rgb; 7] = [
    Rgb(0, 114, 178),   // blue
    Rgb(213, 94, 0),    // vermillion
    Rgb(0, 158, 115),   // bluish green
    Rgb(204, 121, 167), // reddish purple
    Rgb(230, 159, 0),   // orange
    Rgb(86, 180, 233),  // sky blue
    Rgb(0, 0, 0),       // black
];

const WHITE: Rgb = Rgb(255, 255, 255);
const BLACK: Rgb = Rgb(0, 0, 0);
/// Major grid lines.
const GRID: Rgb = Rgb(225, 225, 225);
/// Marker lines (e.g. the current G).
const MARKER: Rgb = Rgb(110, 110, 110);
/// The legend's border.
const LEGEND_BORDER: Rgb = Rgb(200, 200, 200);

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// A solid line.
    Line,
    /// A dashed line (reconstructions, cross-checks).
    Dashed,
    /// Dots only (samples).
    Dots,
    /// Vertical stems from zero (spectra).
    Stems,
}

/// One curve.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// Points in chart units.
    pub points: Vec<(f64, f64)>,
    /// Index into [`PALETTE`].
    pub color: usize,
    /// Drawing style.
    pub style: Style,
}

/// Everything needed to draw one chart.
#[derive(Clone, Debug, PartialEq)]
pub struct ChartSpec {
    /// Caption above the plot.
    pub title: String,
    /// X axis label with unit.
    pub x_label: String,
    /// Y axis label with unit.
    pub y_label: String,
    /// The curves.
    pub series: Vec<Series>,
    /// Vertical marker lines `(x, label)`, e.g. the current soil G.
    pub markers: Vec<(f64, String)>,
    /// Results are from the last valid input, not the current one.
    pub stale: bool,
    /// Axis ranges to use instead of the data bounds.
    pub fixed_bounds: Option<((f64, f64), (f64, f64))>,
    /// One data unit is the same length on both axes (a plan view): the range of the axis with
    /// fewer pixels per unit is kept and the other widened about its centre.
    pub equal_scale: bool,
}

impl ChartSpec {
    /// An empty chart with a title and axis labels.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
    ) -> Self {
        Self {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series: Vec::new(),
            markers: Vec::new(),
            stale: false,
            fixed_bounds: None,
            equal_scale: false,
        }
    }

    /// Data bounds over all series and markers, padded; never empty or degenerate.
    pub fn bounds(&self) -> ((f64, f64), (f64, f64)) {
        if let Some(fixed) = self.fixed_bounds {
            return fixed;
        }
        let mut x = (f64::INFINITY, f64::NEG_INFINITY);
        let mut y = (f64::INFINITY, f64::NEG_INFINITY);
        for s in &self.series {
            for &(px, py) in &s.points {
                if px.is_finite() && py.is_finite() {
                    x = (x.0.min(px), x.1.max(px));
                    y = (y.0.min(py), y.1.max(py));
                }
            }
            if s.style == Style::Stems {
                y = (y.0.min(0.0), y.1.max(0.0));
            }
        }
        for &(mx, _) in &self.markers {
            if mx.is_finite() {
                x = (x.0.min(mx), x.1.max(mx));
            }
        }
        if !x.0.is_finite() {
            x = (0.0, 1.0);
        }
        if !y.0.is_finite() {
            y = (-1.0, 1.0);
        }
        let pad = |(lo, hi): (f64, f64), frac: f64| {
            let span = hi - lo;
            if span <= f64::EPSILON * (lo.abs() + hi.abs()).max(f64::MIN_POSITIVE) {
                let d = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
                (lo - d, hi + d)
            } else {
                (lo - span * frac, hi + span * frac)
            }
        };
        // Stems (spectra) get room at the sides so the first and last are not on the frame; a time
        // history spans exactly its period.
        let x_pad = if self.series.iter().any(|s| s.style == Style::Stems) {
            0.03
        } else {
            0.0
        };
        (pad(x, x_pad), pad(y, 0.06))
    }
}

/// Where data coordinates land on the drawing (pixels), for overlays drawn after the chart.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelMap {
    /// The x range's ends in data units and their pixel columns.
    pub x: [(f64, i32); 2],
    /// The y range's ends in data units and their pixel rows (`y[1]`, the top, is the larger value).
    pub y: [(f64, i32); 2],
}

impl PixelMap {
    /// Pixel column of data value `x`.
    pub fn x_px(&self, x: f64) -> f64 {
        along(self.x, x)
    }

    /// Pixel row of data value `y`.
    pub fn y_px(&self, y: f64) -> f64 {
        along(self.y, y)
    }

    /// Pixel rows of the plotting area's top and bottom.
    pub fn top_bottom(&self) -> (i32, i32) {
        (self.y[1].1, self.y[0].1)
    }
}

fn along([(d0, p0), (d1, p1)]: [(f64, i32); 2], v: f64) -> f64 {
    p0 as f64 + (v - d0) / (d1 - d0) * (p1 - p0) as f64
}

/// Pixels: outer margin, the band for the x tick labels and description, the band for the y ones.
const MARGIN: i32 = 8;
const X_LABEL_AREA: i32 = 34;
const Y_LABEL_AREA: i32 = 62;
/// Font sizes (px) of the title and of every other text.
const TITLE_SIZE: f64 = 15.0;
const LABEL_SIZE: f64 = 12.0;
/// Tick mark length and the gap between a tick and its label (px).
const TICK: i32 = 4;
/// How many ticks to aim for on each axis.
const X_TICKS: usize = 7;
const Y_TICKS: usize = 6;

/// Draw `spec` filling the backend's drawing; returns where the data range landed.
pub fn draw<DB: DrawingBackend>(backend: &mut DB, spec: &ChartSpec) -> Result<PixelMap, String> {
    let (w, h) = backend.get_size();
    Chart::new(spec, w as i32, h as i32)
        .draw(backend)
        .map_err(|e| format!("chart `{}`: {e}", spec.title))
}

type DrawResult<E> = Result<(), DrawingErrorKind<E>>;

/// The laid-out chart: the plotting rectangle and where the data range lands on it.
struct Chart<'a> {
    spec: &'a ChartSpec,
    width: i32,
    height: i32,
    /// Plotting rectangle in pixels: left, top, right, bottom.
    left: i32,
    top: i32,
    right: i32,
    bottom: i32,
    /// The data ranges on the rectangle's edges.
    map: PixelMap,
}

impl<'a> Chart<'a> {
    fn new(spec: &'a ChartSpec, width: i32, height: i32) -> Self {
        let top = MARGIN + (TITLE_SIZE * 1.2).ceil() as i32 + 6;
        let (left, right, bottom) = (
            MARGIN + Y_LABEL_AREA,
            (width - MARGIN).max(MARGIN + Y_LABEL_AREA + 1),
            (height - MARGIN - X_LABEL_AREA).max(top + 1),
        );
        let (mut x, mut y) = spec.bounds();
        if spec.equal_scale {
            // Data units per pixel on each axis; the coarser one sets the scale of both.
            let (ux, uy) = (
                (x.1 - x.0) / f64::from(right - left),
                (y.1 - y.0) / f64::from(bottom - top),
            );
            let u = ux.max(uy);
            let widen = |(lo, hi): (f64, f64), pixels: i32| {
                let half = u * f64::from(pixels) / 2.0;
                let mid = (lo + hi) / 2.0;
                (mid - half, mid + half)
            };
            x = widen(x, right - left);
            y = widen(y, bottom - top);
        }
        Chart {
            spec,
            width,
            height,
            left,
            top,
            right,
            bottom,
            map: PixelMap {
                x: [(x.0, left), (x.1, right)],
                y: [(y.0, bottom), (y.1, top)],
            },
        }
    }

    /// Pixel position of a data point (not rounded).
    fn to_px(&self, (x, y): (f64, f64)) -> (f64, f64) {
        (self.map.x_px(x), self.map.y_px(y))
    }

    fn draw<DB: DrawingBackend>(
        &self,
        b: &mut DB,
    ) -> Result<PixelMap, DrawingErrorKind<DB::ErrorType>> {
        b.draw_rect((0, 0), (self.width, self.height), &Pen::fill(WHITE), true)?;
        let title = if self.spec.stale {
            format!("{} (stale: last valid input)", self.spec.title)
        } else {
            self.spec.title.clone()
        };
        b.draw_text(
            &title,
            &Font::new(TITLE_SIZE, HPos::Center, VPos::Top),
            (self.width / 2, MARGIN),
        )?;
        self.axes(b)?;
        // Legend entries: (text, colour, swatch line width).
        let mut legend: Vec<(&str, Rgb, u32)> = Vec::new();
        for (x, label) in &self.spec.markers {
            // Solid thin lines: a dashed line costs one canvas stroke per dash.
            let px = self.to_px((*x, 0.0)).0;
            if (f64::from(self.left)..=f64::from(self.right)).contains(&px) {
                let px = px.round() as i32;
                b.draw_line((px, self.top), (px, self.bottom), &Pen::line(MARKER, 1))?;
            }
            legend.push((label.as_str(), MARKER, 1));
        }
        for s in &self.spec.series {
            let color = PALETTE[s.color % PALETTE.len()];
            match s.style {
                Style::Line => {
                    self.polyline(b, &flat_as_two_points(&s.points), Pen::line(color, 1), None)?
                }
                Style::Dashed => {
                    self.polyline(b, &s.points, Pen::line(color, 2), Some((6.0, 4.0)))?
                }
                Style::Dots => {
                    for &p in &s.points {
                        let (px, py) = self.to_px(p);
                        if self.contains((px, py)) {
                            b.draw_circle(
                                (px.round() as i32, py.round() as i32),
                                2,
                                &Pen::fill(color),
                                true,
                            )?;
                        }
                    }
                }
                // All stems in one path (down to the axis and back between them): one stroke.
                Style::Stems => {
                    let path: Vec<(f64, f64)> = s
                        .points
                        .iter()
                        .flat_map(|&(x, y)| [(x, 0.0), (x, y), (x, 0.0)])
                        .collect();
                    self.polyline(b, &path, Pen::line(color, 2), None)?;
                }
            }
            legend.push((s.label.as_str(), color, 2));
        }
        if !self.spec.series.is_empty() {
            self.legend(b, &legend)?;
        }
        Ok(self.map)
    }

    fn contains(&self, (px, py): (f64, f64)) -> bool {
        (f64::from(self.left) - 0.5..=f64::from(self.right) + 0.5).contains(&px)
            && (f64::from(self.top) - 0.5..=f64::from(self.bottom) + 0.5).contains(&py)
    }

    /// Grid, frame, ticks, tick labels and axis descriptions.
    fn axes<DB: DrawingBackend>(&self, b: &mut DB) -> DrawResult<DB::ErrorType> {
        let [(x0, _), (x1, _)] = self.map.x;
        let [(y0, _), (y1, _)] = self.map.y;
        let ((xs, x_step), (ys, y_step)) = (ticks((x0, x1), X_TICKS), ticks((y0, y1), Y_TICKS));
        let grid = Pen::line(GRID, 1);
        let x_px: Vec<i32> = xs
            .iter()
            .map(|&x| self.to_px((x, 0.0)).0.round() as i32)
            .collect();
        let y_px: Vec<i32> = ys
            .iter()
            .map(|&y| self.to_px((0.0, y)).1.round() as i32)
            .collect();
        for &px in &x_px {
            b.draw_line((px, self.top), (px, self.bottom), &grid)?;
        }
        for &py in &y_px {
            b.draw_line((self.left, py), (self.right, py), &grid)?;
        }
        let ink = Pen::line(BLACK, 1);
        b.draw_line((self.left, self.top), (self.left, self.bottom), &ink)?;
        b.draw_line((self.left, self.bottom), (self.right, self.bottom), &ink)?;
        let below = Font::new(LABEL_SIZE, HPos::Center, VPos::Top);
        let x_labels = tick_labels(&xs, x_step);
        for ((label, &px), last) in x_labels
            .iter()
            .zip(&x_px)
            .zip((0..xs.len()).map(|i| i + 1 == xs.len()))
        {
            b.draw_line((px, self.bottom), (px, self.bottom + TICK), &ink)?;
            // The last label ends at the canvas edge rather than past it.
            let mut at = px;
            if last {
                let (w, _) = b.estimate_text_size(label, &below)?;
                at = at.min(self.width - 1 - (w as i32 + 1) / 2);
            }
            b.draw_text(label, &below, (at, self.bottom + TICK + 2))?;
        }
        let left_of = Font::new(LABEL_SIZE, HPos::Right, VPos::Center);
        for (label, &py) in tick_labels(&ys, y_step).iter().zip(&y_px) {
            b.draw_line((self.left - TICK, py), (self.left, py), &ink)?;
            b.draw_text(label, &left_of, (self.left - TICK - 3, py))?;
        }
        let x_desc = Font::new(LABEL_SIZE, HPos::Center, VPos::Bottom);
        b.draw_text(
            &self.spec.x_label,
            &x_desc,
            ((self.left + self.right) / 2, self.height - MARGIN / 2),
        )?;
        let mut y_desc = Font::new(LABEL_SIZE, HPos::Center, VPos::Top);
        y_desc.transform = FontTransform::Rotate270;
        b.draw_text(
            &self.spec.y_label,
            &y_desc,
            (MARGIN / 2, (self.top + self.bottom) / 2),
        )
    }

    /// `points` as a line clipped to the plotting area, solid or dashed `(on, off)` in pixels.
    /// Consecutive points on the same pixel are drawn once.
    fn polyline<DB: DrawingBackend>(
        &self,
        b: &mut DB,
        points: &[(f64, f64)],
        pen: Pen,
        dash: Option<(f64, f64)>,
    ) -> DrawResult<DB::ErrorType> {
        let bounds = (
            f64::from(self.left),
            f64::from(self.top),
            f64::from(self.right),
            f64::from(self.bottom),
        );
        let mut run: Vec<BackendCoord> = Vec::new();
        let mut dasher = dash.map(Dasher::new);
        let flush = |run: &mut Vec<BackendCoord>, b: &mut DB| -> DrawResult<DB::ErrorType> {
            if run.len() > 1 {
                b.draw_path(run.drain(..), &pen)?;
            }
            run.clear();
            Ok(())
        };
        let px: Vec<(f64, f64)> = points
            .iter()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .map(|&p| self.to_px(p))
            .collect();
        for pair in px.windows(2) {
            let Some((a, c, cut_after)) = clip(pair[0], pair[1], bounds) else {
                flush(&mut run, b)?;
                continue;
            };
            if let Some(d) = dasher.as_mut() {
                d.segment(a, c, |p, q| b.draw_line(round(p), round(q), &pen))?;
                continue;
            }
            let (ra, rc) = (round(a), round(c));
            if run.last() != Some(&ra) {
                flush(&mut run, b)?;
                run.push(ra);
            }
            if run.last() != Some(&rc) {
                run.push(rc);
            }
            if cut_after {
                flush(&mut run, b)?;
            }
        }
        flush(&mut run, b)
    }

    /// The legend box in the upper right of the plotting area: a swatch and a text per entry.
    fn legend<DB: DrawingBackend>(
        &self,
        b: &mut DB,
        entries: &[(&str, Rgb, u32)],
    ) -> DrawResult<DB::ErrorType> {
        /// Pixels: padding inside the box, the swatch's length and the gap before its text.
        const PAD: i32 = 6;
        const SWATCH: i32 = 16;
        const GAP: i32 = 6;
        let font = Font::new(LABEL_SIZE, HPos::Left, VPos::Center);
        let mut sizes = Vec::with_capacity(entries.len());
        for (text, _, _) in entries {
            let (w, h) = b.estimate_text_size(text, &font)?;
            sizes.push((w as i32, h.max(12) as i32 + 2));
        }
        let text_w = sizes.iter().map(|s| s.0).max().unwrap_or(0);
        let w = PAD + SWATCH + GAP + text_w + PAD;
        let h = PAD + sizes.iter().map(|s| s.1).sum::<i32>() + PAD;
        let (x, y) = (self.right - w - 4, self.top + 4);
        let mut backdrop = Pen::fill(WHITE);
        backdrop.color.alpha = 0.85;
        b.draw_rect((x, y), (x + w, y + h), &backdrop, true)?;
        b.draw_rect((x, y), (x + w, y + h), &Pen::line(LEGEND_BORDER, 1), false)?;
        let mut top = y + PAD;
        for ((text, color, width), (_, line_h)) in entries.iter().zip(&sizes) {
            let mid = top + line_h / 2;
            b.draw_line(
                (x + PAD, mid),
                (x + PAD + SWATCH, mid),
                &Pen::line(*color, *width),
            )?;
            b.draw_text(text, &font, (x + PAD + SWATCH + GAP, mid))?;
            top += line_h;
        }
        Ok(())
    }
}

/// A position in pixels, before rounding.
type Point = (f64, f64);

fn round((x, y): Point) -> BackendCoord {
    (x.round() as i32, y.round() as i32)
}

/// The part of segment `a`–`c` inside the rectangle `(left, top, right, bottom)`
/// (Liang & Barsky, "A new concept and method for line clipping", ACM TOG 3 (1984) 1–22), and
/// whether the segment leaves the rectangle at its end (so the line must not continue from there).
fn clip(
    a: Point,
    c: Point,
    (left, top, right, bottom): (f64, f64, f64, f64),
) -> Option<(Point, Point, bool)> {
    let (dx, dy) = (c.0 - a.0, c.1 - a.1);
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for (p, q) in [
        (-dx, a.0 - left),
        (dx, right - a.0),
        (-dy, a.1 - top),
        (dy, bottom - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    (t0 <= t1).then(|| {
        let at = |t: f64| (a.0 + t * dx, a.1 + t * dy);
        (at(t0), at(t1), t1 < 1.0)
    })
}

/// Cuts a line into dashes that continue from one segment to the next.
struct Dasher {
    on: f64,
    off: f64,
    /// Distance into the current on+off period.
    phase: f64,
}

impl Dasher {
    fn new((on, off): (f64, f64)) -> Self {
        Dasher {
            on,
            off,
            phase: 0.0,
        }
    }

    fn segment<E>(
        &mut self,
        a: (f64, f64),
        c: (f64, f64),
        mut dash: impl FnMut((f64, f64), (f64, f64)) -> Result<(), E>,
    ) -> Result<(), E> {
        let length = (c.0 - a.0).hypot(c.1 - a.1);
        if length == 0.0 {
            return Ok(());
        }
        let at = |s: f64| {
            (
                a.0 + (c.0 - a.0) * s / length,
                a.1 + (c.1 - a.1) * s / length,
            )
        };
        let period = self.on + self.off;
        let mut s = 0.0;
        // Steps of at least 1e-6 px and a stop 1e-9 px short of the end: round-off in the
        // phase can never stall the walk (segments are clipped to the canvas, at most ~1e4 px).
        while s < length - 1e-9 {
            let left_in_phase = if self.phase < self.on {
                self.on - self.phase
            } else {
                period - self.phase
            };
            let step = left_in_phase.max(1e-6).min(length - s);
            if self.phase < self.on {
                dash(at(s), at(s + step))?;
            }
            s += step;
            self.phase = (self.phase + step) % period;
        }
        Ok(())
    }
}

/// Tick values inside `(lo, hi)`: multiples of 1, 2 or 5 × 10ⁿ, the step whose count of
/// intervals is nearest `target`, and that step.
pub fn ticks((lo, hi): (f64, f64), target: usize) -> (Vec<f64>, f64) {
    let span = hi - lo;
    if !(span > 0.0 && span.is_finite()) {
        return (vec![lo], 0.0);
    }
    let raw = span / target.max(1) as f64;
    let decade = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * decade)
        .min_by(|a, b| {
            let miss = |step: f64| (span / step - target as f64).abs();
            miss(*a).total_cmp(&miss(*b))
        })
        .unwrap_or(decade);
    let (first, last) = ((lo / step).ceil() as i64, (hi / step).floor() as i64);
    // A span so small that its step underflows (or any other float surprise) gets no ticks
    // rather than an endless loop.
    if !(step > 0.0 && step.is_finite()) || last.saturating_sub(first) > 10 * target as i64 {
        return (vec![lo], 0.0);
    }
    // k · step, not a running sum: no accumulated round-off, and 0 is exactly 0.
    ((first..=last).map(|k| k as f64 * step).collect(), step)
}

/// Labels of the ticks `values` spaced by `step`, all in one notation: as many decimals as the
/// step has (ticks 0.02 apart read 0.02, 0.04, not 0.0200), in exponent form when the largest
/// is 1e5 or more or all are below 1e-3.
pub fn tick_labels(values: &[f64], step: f64) -> Vec<String> {
    let largest = values.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let exponent_of = |v: f64| v.abs().log10().floor() as i32;
    let step_exponent = if step > 0.0 {
        exponent_of(step)
    } else {
        exponent_of(largest) - 2
    };
    let scientific = !(1e-3..1e5).contains(&largest);
    values
        .iter()
        .map(|&v| {
            let v = snap_to_zero(v, step * 1e6);
            if v == 0.0 {
                "0".to_string()
            } else if scientific {
                let digits = (exponent_of(largest) - step_exponent).clamp(0, 6) as usize;
                format!("{v:.digits$e}")
            } else {
                let digits = (-step_exponent).clamp(0, 9) as usize;
                format!("{v:.digits$}")
            }
        })
        .collect()
}

/// A line or fill colour with its width, as the backend takes it.
#[derive(Clone, Copy)]
struct Pen {
    color: BackendColor,
    width: u32,
}

impl Pen {
    fn line(Rgb(r, g, b): Rgb, width: u32) -> Self {
        Pen {
            color: BackendColor {
                alpha: 1.0,
                rgb: (r, g, b),
            },
            width,
        }
    }

    fn fill(color: Rgb) -> Self {
        Pen::line(color, 1)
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
    transform: FontTransform,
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

/// A line whose values are all equal (a DOF that does not move) drawn from its two ends: the same
/// picture for a fraction of the canvas calls.
pub fn flat_as_two_points(points: &[(f64, f64)]) -> std::borrow::Cow<'_, [(f64, f64)]> {
    match (points.first(), points.last()) {
        (Some(&first), Some(&last))
            if points.len() > 2 && points.iter().all(|p| p.1 == first.1) =>
        {
            std::borrow::Cow::Owned(vec![first, last])
        }
        _ => std::borrow::Cow::Borrowed(points),
    }
}

/// `v`, or 0 when it is round-off relative to the axis span (ticks are computed in floating point).
pub fn snap_to_zero(v: f64, span: f64) -> f64 {
    if v.abs() <= 1e-9 * span {
        0.0
    } else {
        v
    }
}

/// Render `spec` into an SVG string (tests; not linked into the page, which never calls it).
pub fn to_svg(spec: &ChartSpec, width: u32, height: u32) -> Result<String, String> {
    let mut svg = String::new();
    {
        let mut backend = plotters_svg::SVGBackend::with_string(&mut svg, (width, height));
        draw(&mut backend, spec)?;
        backend.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;
    use plinth_solver::tolerance::{assert_close, Tol};

    fn sine_spec() -> ChartSpec {
        let mut spec = ChartSpec::new("p_o at the C.G.", "t (s)", "p (µm)");
        spec.series.push(Series {
            label: "p".into(),
            points: (0..100)
                .map(|i| (i as f64 * 0.01, (i as f64 * 0.2).sin()))
                .collect(),
            color: 0,
            style: Style::Line,
        });
        spec.markers.push((0.5, "G now".into()));
        spec
    }

    #[test]
    fn svg_has_title_axes_and_the_curve() {
        let svg = to_svg(&sine_spec(), 640, 360).unwrap();
        assert!(svg.contains("p_o at the C.G."));
        assert!(svg.contains("t (s)"));
        assert!(
            svg.contains("<polyline"),
            "the curve is drawn as a polyline"
        );
        assert!(svg.contains("rgb(0,114,178)") || svg.contains("#0072B2"));
    }

    #[test]
    fn the_legend_names_every_series_and_marker_inside_the_plot() {
        let mut spec = sine_spec();
        spec.series.push(Series {
            label: "time integration".into(),
            points: vec![(0.0, 0.0), (1.0, 0.5)],
            color: 1,
            style: Style::Dashed,
        });
        let svg = to_svg(&spec, 640, 360).unwrap();
        // A text element per entry (the SVG backend writes the text on its own line), after the
        // curves, so drawn over them.
        let curve = svg.find("<polyline").unwrap();
        for label in ["\np\n", "\nG now\n", "\ntime integration\n"] {
            let at = svg
                .find(label)
                .unwrap_or_else(|| panic!("{label} in the legend"));
            assert!(at > curve, "{label} drawn before the curves");
        }
        // The box: a translucent white fill and a grey border.
        assert!(
            svg.contains("opacity=\"0.85\" fill=\"#FFFFFF\""),
            "legend background"
        );
        assert!(
            svg.contains("fill=\"none\" stroke=\"#C8C8C8\""),
            "legend border"
        );
    }

    #[test]
    fn empty_and_degenerate_charts_still_draw() {
        let spec = ChartSpec::new("nothing", "x", "y");
        assert!(to_svg(&spec, 300, 200).is_ok());
        let mut flat = ChartSpec::new("flat", "x", "y");
        flat.series.push(Series {
            label: "c".into(),
            points: vec![(1.0, 3.0), (1.0, 3.0)],
            color: 1,
            style: Style::Dots,
        });
        let ((x0, x1), (y0, y1)) = flat.bounds();
        assert!(x1 > x0 && y1 > y0);
        assert!(to_svg(&flat, 300, 200).is_ok());
    }

    #[test]
    fn a_round_off_tick_reads_zero() {
        // An axis from -0.24 to 0.07 in steps of 0.1 computes its middle tick as -2.78e-17.
        let mut spec = ChartSpec::new("offset", "t (s)", "x");
        spec.series.push(Series {
            label: "x".into(),
            points: vec![(0.0, -0.24), (0.6, 0.07)],
            color: 0,
            style: Style::Line,
        });
        let svg = to_svg(&spec, 640, 360).unwrap();
        assert!(
            !svg.contains("e-17") && !svg.contains("e-18"),
            "a tick shows round-off"
        );
        assert_eq!(snap_to_zero(-2.78e-17, 0.31), 0.0);
        assert_eq!(snap_to_zero(1e-6, 0.31), 1e-6);
    }

    #[test]
    fn a_flat_line_is_drawn_from_its_ends_and_others_in_full() {
        let flat: Vec<(f64, f64)> = (0..1024).map(|i| (i as f64, 0.0)).collect();
        assert_eq!(&*flat_as_two_points(&flat), &[(0.0, 0.0), (1023.0, 0.0)]);
        let wave: Vec<(f64, f64)> = (0..50).map(|i| (i as f64, (i as f64).sin())).collect();
        assert_eq!(flat_as_two_points(&wave).len(), 50);
    }

    #[test]
    fn stale_charts_say_so() {
        let mut spec = sine_spec();
        spec.stale = true;
        assert!(to_svg(&spec, 300, 200).unwrap().contains("stale"));
    }

    #[test]
    fn ticks_are_round_numbers_evenly_inside_the_range() {
        // (range, target count, expected ticks): steps of 1, 2 or 5 × 10ⁿ, about `target` intervals.
        let cases: [((f64, f64), usize, &[f64]); 4] = [
            ((0.0, 1.0), 7, &[0.0, 0.2, 0.4, 0.6, 0.8, 1.0]),
            ((-0.24, 0.07), 6, &[-0.2, -0.15, -0.1, -0.05, 0.0, 0.05]),
            ((3.2e7, 9.8e7), 7, &[4e7, 5e7, 6e7, 7e7, 8e7, 9e7]),
            ((-3.0, 3.0), 6, &[-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0]),
        ];
        for (range, target, expected) in cases {
            let (got, _) = ticks(range, target);
            assert_eq!(got.len(), expected.len(), "{range:?}: {got:?}");
            for (g, e) in got.iter().zip(expected) {
                assert!(
                    (g - e).abs() <= 1e-12 * e.abs().max(1.0),
                    "{range:?}: {got:?}"
                );
            }
        }
        // Subnormal spans (a DOF that barely moves) cannot loop for ever.
        assert!(ticks((0.0, 5e-324), 6).0.len() <= 61);
        assert!(ticks((1e-310, 3e-310), 7).0.len() <= 71);
        assert_eq!(
            ticks((2.0, 2.0), 6).0,
            vec![2.0],
            "a degenerate range has its one value"
        );
    }

    #[test]
    fn an_equal_scale_chart_has_one_length_per_unit_on_both_axes() {
        let mut spec = ChartSpec::new("plan", "x (m)", "y (m)");
        spec.fixed_bounds = Some(((0.0, 10.0), (0.0, 4.0)));
        spec.equal_scale = true;
        let mut svg = String::new();
        let map = {
            let mut b = plotters_svg::SVGBackend::with_string(&mut svg, (420, 300));
            draw(&mut b, &spec).unwrap()
        };
        let per_unit = |[(d0, p0), (d1, p1)]: [(f64, i32); 2]| (p1 - p0) as f64 / (d1 - d0);
        // Pixel rows grow downwards, so y's pixels per unit is negative.
        assert_close(
            "px per m",
            -per_unit(map.y),
            per_unit(map.x),
            Tol::rel(1e-12),
        );
        // The whole requested range is still shown.
        assert!(map.x[0].0 <= 0.0 && map.x[1].0 >= 10.0);
        assert!(map.y[0].0 <= 0.0 && map.y[1].0 >= 4.0);
    }

    #[test]
    fn segments_are_clipped_to_the_plotting_rectangle() {
        let rect = (0.0, 0.0, 10.0, 10.0);
        assert_eq!(
            clip((1.0, 1.0), (9.0, 9.0), rect),
            Some(((1.0, 1.0), (9.0, 9.0), false))
        );
        assert_eq!(
            clip((-5.0, 5.0), (15.0, 5.0), rect),
            Some(((0.0, 5.0), (10.0, 5.0), true))
        );
        assert_eq!(
            clip((5.0, 5.0), (5.0, 20.0), rect),
            Some(((5.0, 5.0), (5.0, 10.0), true))
        );
        assert_eq!(clip((11.0, 0.0), (20.0, 5.0), rect), None);
        assert_eq!(clip((-1.0, -1.0), (-1.0, 20.0), rect), None);
    }

    #[test]
    fn dashes_continue_across_segments() {
        // 6 on, 4 off along 100 px drawn as two segments of 45 and 55: 10 dashes of 6 px, one of
        // them split at the joint.
        let mut d = Dasher::new((6.0, 4.0));
        let mut on = 0.0;
        let mut count = 0;
        for (a, c) in [((0.0, 0.0), (45.0, 0.0)), ((45.0, 0.0), (100.0, 0.0))] {
            d.segment::<()>(a, c, |p, q| {
                on += q.0 - p.0;
                count += 1;
                Ok(())
            })
            .unwrap();
        }
        assert_close("inked length", on, 60.0, Tol::abs(1e-9));
        assert_eq!(count, 11);
    }

    #[test]
    fn tick_labels_have_the_decimals_of_their_step_in_one_notation() {
        let cases: [((f64, f64), usize, &[&str]); 5] = [
            (
                (0.0, 0.015),
                7,
                &[
                    "0", "0.002", "0.004", "0.006", "0.008", "0.010", "0.012", "0.014",
                ],
            ),
            ((-47.0, 5.0), 6, &["-40", "-30", "-20", "-10", "0"]),
            ((-3.3, 3.9), 7, &["-3", "-2", "-1", "0", "1", "2", "3"]),
            (
                (3.2e7, 9.8e7),
                7,
                &["4e7", "5e7", "6e7", "7e7", "8e7", "9e7"],
            ),
            (
                (0.0, 2.6e-4),
                6,
                &["0", "5.0e-5", "1.0e-4", "1.5e-4", "2.0e-4", "2.5e-4"],
            ),
        ];
        for (range, target, expected) in cases {
            let (values, step) = ticks(range, target);
            assert_eq!(tick_labels(&values, step), expected, "{range:?}");
        }
    }

    #[cfg(not(target_arch = "wasm32"))]
    proptest::proptest! {
        #[test]
        fn any_finite_data_draws_inside_the_plotting_area(
            points in proptest::collection::vec((-1e6f64..1e6, -1e300f64..1e300), 0..40),
            dashed in proptest::bool::ANY,
            bound in proptest::option::of((-10f64..10.0, 0.1f64..10.0)),
        ) {
            // Fixed bounds narrower than the data exercise the clipping; any data at all must draw.
            let mut spec = ChartSpec::new("random", "x", "y");
            spec.series.push(Series {
                label: "s".into(),
                points,
                color: 0,
                style: if dashed { Style::Dashed } else { Style::Line },
            });
            if let Some((lo, span)) = bound {
                spec.fixed_bounds = Some(((lo, lo + span), (lo, lo + span)));
            }
            let (w, h) = (400, 300);
            let svg = to_svg(&spec, w, h).unwrap();
            // Every vertex of every curve (polylines and dashes) lies on the canvas.
            for tag in svg.split('<').filter(|t| t.starts_with("polyline") || t.starts_with("line ")) {
                let numbers: Vec<f64> = tag
                    .split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-'))
                    .filter_map(|n| n.parse().ok())
                    .collect();
                for v in numbers {
                    proptest::prop_assert!((-1.0..=f64::from(w.max(h)) + 1.0).contains(&v), "{tag}");
                }
            }
        }
    }
}
