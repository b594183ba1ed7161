//! Chart specifications built from results, and drawing them on any plotters backend.
//!
//! Pure: the page draws on a canvas, the native tests draw into an SVG string.

use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Okabe–Ito colour-blind-safe palette (Okabe & Ito 2008, "Color Universal Design").
pub const PALETTE: [RGBColor; 7] = [
    RGBColor(0, 114, 178),   // blue
    RGBColor(213, 94, 0),    // vermillion
    RGBColor(0, 158, 115),   // bluish green
    RGBColor(204, 121, 167), // reddish purple
    RGBColor(230, 159, 0),   // orange
    RGBColor(86, 180, 233),  // sky blue
    RGBColor(0, 0, 0),       // black
];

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
    /// Logarithmic x axis.
    pub log_x: bool,
    /// Results are from the last valid input, not the current one.
    pub stale: bool,
    /// Axis ranges to use instead of the data bounds (e.g. an equal-scale plan view).
    pub fixed_bounds: Option<((f64, f64), (f64, f64))>,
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
            log_x: false,
            stale: false,
            fixed_bounds: None,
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
        (if self.log_x { x } else { pad(x, x_pad) }, pad(y, 0.06))
    }
}

/// Draw `spec` filling `area`.
/// Where data coordinates land on the drawing (pixels), for overlays drawn without plotters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelMap {
    /// Two x values in data units and their pixel columns.
    pub x: [(f64, i32); 2],
    /// Pixel rows of the plotting area's top and bottom.
    pub y_px: (i32, i32),
}

impl PixelMap {
    /// Pixel column of data value `x` (linear axes).
    pub fn x_px(&self, x: f64) -> f64 {
        let [(d0, p0), (d1, p1)] = self.x;
        p0 as f64 + (x - d0) / (d1 - d0) * (p1 - p0) as f64
    }
}

/// Draw `spec` filling `area`; returns where the data range landed.
pub fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    spec: &ChartSpec,
) -> Result<PixelMap, String> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("chart `{}`: {e}", spec.title);
    area.fill(&WHITE).map_err(err)?;
    let ((x0, x1), (y0, y1)) = spec.bounds();
    let title = if spec.stale {
        format!("{} (stale: last valid input)", spec.title)
    } else {
        spec.title.clone()
    };
    let mut builder = ChartBuilder::on(area);
    builder
        .caption(title, ("sans-serif", 15))
        .margin(8)
        .x_label_area_size(34)
        .y_label_area_size(62);
    if spec.log_x && x0 > 0.0 && x1 > x0 {
        let mut chart = builder
            .build_cartesian_2d((x0..x1).log_scale(), y0..y1)
            .map_err(err)?;
        mesh_and_series(&mut chart, spec).map_err(err)
    } else {
        let mut chart = builder.build_cartesian_2d(x0..x1, y0..y1).map_err(err)?;
        mesh_and_series(&mut chart, spec).map_err(err)
    }
}

fn mesh_and_series<'a, DB, X>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, plotters::coord::types::RangedCoordf64>>,
    spec: &ChartSpec,
) -> Result<PixelMap, DrawingAreaErrorKind<DB::ErrorType>>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let ((x0, x1), (y0, y1)) = spec.bounds();
    // A tick computed as 0 + round-off (e.g. -2.78e-17) reads 0.
    let (x_span, y_span) = ((x1 - x0).abs(), (y1 - y0).abs());
    chart
        .configure_mesh()
        .x_desc(spec.x_label.as_str())
        .y_desc(spec.y_label.as_str())
        .x_labels(7)
        .y_labels(6)
        .y_label_formatter(&|v| short(snap_to_zero(*v, y_span)))
        .x_label_formatter(&|v| short(snap_to_zero(*v, x_span)))
        // No minor grid: each minor line is one more canvas stroke, and the major grid suffices.
        .light_line_style(TRANSPARENT)
        .bold_line_style(RGBColor(225, 225, 225))
        .draw()?;
    // Legend entries: (text, colour, swatch line width).
    let mut legend: Vec<(&str, RGBColor, u32)> = Vec::new();
    for (x, label) in &spec.markers {
        // Solid thin lines: a dashed line costs one canvas stroke per dash.
        let grey = RGBColor(110, 110, 110);
        chart.draw_series(LineSeries::new([(*x, y0), (*x, y1)], grey.stroke_width(1)))?;
        legend.push((label.as_str(), grey, 1));
    }
    for s in &spec.series {
        let color = PALETTE[s.color % PALETTE.len()];
        match s.style {
            Style::Line => chart.draw_series(LineSeries::new(
                flat_as_two_points(&s.points).iter().copied(),
                color.stroke_width(1),
            ))?,
            Style::Dashed => chart.draw_series(DashedLineSeries::new(
                s.points.iter().copied(),
                6,
                4,
                color.stroke_width(2),
            ))?,
            Style::Dots => {
                chart.draw_series(s.points.iter().map(|&p| Circle::new(p, 2, color.filled())))?
            }
            // All stems in one path (down to the axis and back between them): one stroke.
            Style::Stems => chart.draw_series(LineSeries::new(
                s.points
                    .iter()
                    .flat_map(|&(x, y)| [(x, 0.0), (x, y), (x, 0.0)]),
                color.stroke_width(2),
            ))?,
        };
        legend.push((s.label.as_str(), color, 2));
    }
    if !spec.series.is_empty() {
        draw_legend(&chart.plotting_area().strip_coord_spec(), &legend)?;
    }
    let ((x0, x1), (y0, y1)) = spec.bounds();
    let (px0, top) = chart.backend_coord(&(x0, y1));
    let (px1, bottom) = chart.backend_coord(&(x1, y0));
    Ok(PixelMap {
        x: [(x0, px0), (x1, px1)],
        y_px: (top, bottom),
    })
}

/// The legend box in the upper right of the plotting area: a swatch and a text per entry.
///
/// Drawn here rather than by plotters' series labels, which size their text through the font
/// backend directly (on the web: a DOM element per line, measured with a forced page layout);
/// this measures through the drawing backend, which the page answers from the canvas itself.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(&str, RGBColor, u32)],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    /// Pixels: padding inside the box, the swatch's length and the gap before its text.
    const PAD: i32 = 6;
    const SWATCH: i32 = 16;
    const GAP: i32 = 6;
    let style = ("sans-serif", 12)
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    let mut sizes = Vec::with_capacity(entries.len());
    for (text, _, _) in entries {
        let (w, h) = area.estimate_text_size(text, &style)?;
        sizes.push((w as i32, h.max(12) as i32 + 2));
    }
    let text_w = sizes.iter().map(|s| s.0).max().unwrap_or(0);
    let w = PAD + SWATCH + GAP + text_w + PAD;
    let h = PAD + sizes.iter().map(|s| s.1).sum::<i32>() + PAD;
    let (area_w, _) = area.dim_in_pixel();
    let (x, y) = (area_w as i32 - w - 4, 4);
    area.draw(&Rectangle::new(
        [(x, y), (x + w, y + h)],
        WHITE.mix(0.85).filled(),
    ))?;
    area.draw(&Rectangle::new(
        [(x, y), (x + w, y + h)],
        RGBColor(200, 200, 200),
    ))?;
    let mut top = y + PAD;
    for ((text, color, width), (_, line_h)) in entries.iter().zip(&sizes) {
        let mid = top + line_h / 2;
        area.draw(&PathElement::new(
            [(x + PAD, mid), (x + PAD + SWATCH, mid)],
            color.stroke_width(*width),
        ))?;
        area.draw(&Text::new(
            *text,
            (x + PAD + SWATCH + GAP, mid),
            style.clone(),
        ))?;
        top += line_h;
    }
    Ok(())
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

/// Axis numbers: 3 significant digits, exponent form outside 1e-3..1e5.
pub fn short(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 {
        "0".into()
    } else if !(1e-3..1e5).contains(&a) {
        format!("{v:.2e}")
    } else {
        let digits = (2 - a.log10().floor() as i32).clamp(0, 6) as usize;
        format!("{v:.digits$}")
    }
}

/// Render `spec` into an SVG string (native tests and chart export).
pub fn to_svg(spec: &ChartSpec, width: u32, height: u32) -> Result<String, String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        draw(&root, spec)?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
