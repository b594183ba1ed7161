//! Laying out a chart on the drawing and drawing its parts: title, grid, axes and tick labels,
//! curves, markers and the legend.

use super::backend_style::{Font, Pen};
use super::clip::{clip, flat_as_two_points, round, Dasher};
use super::ticks::{tick_labels, ticks};
use super::{ChartSpec, PixelMap, Rgb, Style, PALETTE};
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{BackendCoord, DrawingBackend, DrawingErrorKind, FontTransform};

const WHITE: Rgb = Rgb(255, 255, 255);
const BLACK: Rgb = Rgb(0, 0, 0);
/// Major grid lines.
const GRID: Rgb = Rgb(225, 225, 225);
/// Marker lines (e.g. the current G).
const MARKER: Rgb = Rgb(110, 110, 110);
/// The legend's border.
const LEGEND_BORDER: Rgb = Rgb(200, 200, 200);
/// How much of a band's colour covers what is under it: light enough that the grid and the
/// curves over it read through; a grey band (black, spans and ranges rather than one curve's
/// envelope) lighter still, so that where several overlap the shade deepens by steps.
const BAND_ALPHA: f64 = 0.18;
const GREY_BAND_ALPHA: f64 = 0.07;

/// The fill of a band of `color`.
fn band_pen(color: Rgb) -> Pen {
    let alpha = if color == BLACK {
        GREY_BAND_ALPHA
    } else {
        BAND_ALPHA
    };
    Pen::translucent(color, alpha)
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

type DrawResult<E> = Result<(), DrawingErrorKind<E>>;

/// The laid-out chart: the plotting rectangle and where the data range lands on it.
pub(super) struct Chart<'a> {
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
    pub(super) fn new(spec: &'a ChartSpec, width: i32, height: i32) -> Self {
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

    pub(super) fn draw<DB: DrawingBackend>(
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
        // Legend entries: (text, colour, how the swatch is drawn; a marker's as a thin line).
        let mut legend: Vec<(&str, Rgb, Option<Style>)> = Vec::new();
        for (x, label) in &self.spec.markers {
            // Solid thin lines: a dashed line costs one canvas stroke per dash.
            let px = self.to_px((*x, 0.0)).0;
            if (f64::from(self.left)..=f64::from(self.right)).contains(&px) {
                let px = px.round() as i32;
                b.draw_line((px, self.top), (px, self.bottom), &Pen::line(MARKER, 1))?;
            }
            legend.push((label.as_str(), MARKER, None));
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
                // A thick stroke each (one path would also run thick along the axis between).
                Style::Bars => {
                    for &(x, y) in &s.points {
                        self.polyline(b, &[(x, 0.0), (x, y)], Pen::line(color, 10), None)?;
                    }
                }
                // Inside the plotting area: its bounds hold every point of every series.
                Style::Band => {
                    let outline = s.points.iter().map(|&p| {
                        let (x, y) = self.to_px(p);
                        (x.round() as i32, y.round() as i32)
                    });
                    b.fill_polygon(outline.collect::<Vec<_>>(), &band_pen(color))?;
                }
            }
            if !s.label.is_empty() {
                legend.push((s.label.as_str(), color, Some(s.style)));
            }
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
        let ((mut xs, mut x_step), (ys, y_step)) =
            (ticks((x0, x1), X_TICKS), ticks((y0, y1), Y_TICKS));
        if self.spec.whole_x && x_step < 1.0 {
            // A count: every whole number of the range (a few: a finer step came out).
            xs = (x0.ceil() as i64..=x1.floor() as i64)
                .map(|k| k as f64)
                .collect();
            x_step = 1.0;
        }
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

    /// The top-left pixel of a `w` × `h` legend box: the corner ([`Chart::legend`]) whose box
    /// holds the fewest points of the curves, the first such in that order.
    fn legend_corner(&self, w: i32, h: i32) -> (i32, i32) {
        let (left, right) = (self.left + 4, self.right - w - 4);
        let (top, bottom) = (self.top + 4, self.bottom - h - 4);
        let corners = [(right, top), (left, top), (right, bottom), (left, bottom)];
        // Every point in pixels once, then counted against each corner's box.
        let px: Vec<(f64, f64)> = self
            .spec
            .series
            .iter()
            .flat_map(|s| &s.points)
            .map(|&p| self.to_px(p))
            .collect();
        let covered = |&(x, y): &(i32, i32)| {
            let (xs, ys) = (
                f64::from(x)..=f64::from(x + w),
                f64::from(y)..=f64::from(y + h),
            );
            px.iter()
                .filter(|(px, py)| xs.contains(px) && ys.contains(py))
                .count()
        };
        // `min_by_key` keeps the first of equal counts.
        corners
            .into_iter()
            .min_by_key(covered)
            .unwrap_or(corners[0])
    }

    /// The legend box in the corner of the plotting area that covers the fewest of the curves'
    /// points (the upper right first, then upper left, lower right, lower left): a swatch and a
    /// text per entry, the swatch drawn as its curve is (a line, two dashes, three dots; a
    /// marker thin).
    fn legend<DB: DrawingBackend>(
        &self,
        b: &mut DB,
        entries: &[(&str, Rgb, Option<Style>)],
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
        let (x, y) = self.legend_corner(w, h);
        let mut backdrop = Pen::fill(WHITE);
        backdrop.color.alpha = 0.85;
        b.draw_rect((x, y), (x + w, y + h), &backdrop, true)?;
        b.draw_rect((x, y), (x + w, y + h), &Pen::line(LEGEND_BORDER, 1), false)?;
        let mut top = y + PAD;
        for ((text, color, style), (_, line_h)) in entries.iter().zip(&sizes) {
            let mid = top + line_h / 2;
            let x0 = x + PAD;
            match style {
                Some(Style::Dashed) => {
                    for from in [0, 10] {
                        let pen = Pen::line(*color, 2);
                        b.draw_line((x0 + from, mid), (x0 + from + 6, mid), &pen)?;
                    }
                }
                Some(Style::Dots) => {
                    for at in [2, 8, 14] {
                        b.draw_circle((x0 + at, mid), 2, &Pen::fill(*color), true)?;
                    }
                }
                Some(Style::Band) => {
                    let pen = band_pen(*color);
                    b.draw_rect((x0, mid - 5), (x0 + SWATCH, mid + 5), &pen, true)?;
                }
                _ => {
                    let width = if style.is_some() { 2 } else { 1 };
                    b.draw_line((x0, mid), (x0 + SWATCH, mid), &Pen::line(*color, width))?;
                }
            }
            b.draw_text(text, &font, (x + PAD + SWATCH + GAP, mid))?;
            top += line_h;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chart::{draw, to_svg, Series};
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
    fn a_count_axis_has_whole_ticks_only() {
        // Two bars at rows 1 and 2 over 0.5…2.5: plain ticks would step by 0.2 (0.6, 0.8, …).
        let mut spec = ChartSpec::new("bars", "row", "change (%)");
        spec.series.push(Series {
            label: "b".into(),
            points: vec![(1.0, 3.0), (2.0, -1.0)],
            color: 0,
            style: Style::Bars,
        });
        spec.fixed_bounds = Some(((0.5, 2.5), (-2.0, 4.0)));
        let plain = to_svg(&spec, 640, 360).unwrap();
        assert!(
            plain.contains("\n0.8\n") || plain.contains("\n1.2\n"),
            "plain ticks are finer"
        );
        spec.whole_x = true;
        let whole = to_svg(&spec, 640, 360).unwrap();
        for label in ["\n1\n", "\n2\n"] {
            assert!(whole.contains(label), "tick {label}");
        }
        assert!(!whole.contains("\n0.8\n") && !whole.contains("\n1.2\n"));
    }

    #[test]
    fn a_band_is_a_translucent_fill_under_the_curves_named_only_when_labelled() {
        // An envelope band in the curve's colour at 0.18, a grey span at 0.07; a band without a
        // label is not in the legend, a labelled one has a filled swatch.
        let mut spec = sine_spec();
        let outline = vec![(0.0, 0.5), (1.0, 0.5), (1.0, -0.5), (0.0, -0.5)];
        spec.series.insert(
            0,
            Series {
                label: String::new(),
                points: outline.clone(),
                color: 0,
                style: Style::Band,
            },
        );
        let svg = to_svg(&spec, 640, 360).unwrap();
        assert_eq!(svg.matches("<polygon").count(), 1, "{svg}");
        assert!(svg.contains("opacity=\"0.18\" fill=\"#0072B2\""), "{svg}");
        let legend_fills = |svg: &str| svg.matches("<rect").count();
        let unlabelled = legend_fills(&svg);
        spec.series[0].label = "range".into();
        spec.series[0].color = 6;
        let svg = to_svg(&spec, 640, 360).unwrap();
        assert!(svg.contains("opacity=\"0.07\" fill=\"#000000\""), "{svg}");
        assert!(
            svg.contains(">\nrange\n<") || svg.contains(">range<"),
            "named in the legend"
        );
        assert_eq!(legend_fills(&svg), unlabelled + 1, "its swatch");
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

    /// Each swatch is drawn as its curve: a dashed series' as two dashes, a dotted one's as three
    /// dots (its own dots all outside the plot here, so every circle drawn is the swatch's).
    #[test]
    fn the_legend_draws_each_swatch_in_its_curves_style() {
        let mut spec = sine_spec();
        spec.markers.clear();
        spec.series.push(Series {
            label: "sampled".into(),
            points: vec![(1e9, 1e9)],
            color: 2,
            style: Style::Dots,
        });
        spec.fixed_bounds = Some(((0.0, 1.0), (-1.0, 1.0)));
        let plain = to_svg(&spec, 640, 360).unwrap();
        assert_eq!(
            plain.matches("<circle").count(),
            3,
            "three dots for the dotted swatch"
        );
        let lines = |svg: &str| svg.matches("<line").count();
        spec.series[1].style = Style::Dashed;
        let dashed = to_svg(&spec, 640, 360).unwrap();
        // The solid line's swatch is one line, the dashed one's two (their curve, outside the
        // plot, draws nothing).
        spec.series[1].style = Style::Line;
        let solid = to_svg(&spec, 640, 360).unwrap();
        assert_eq!(
            lines(&dashed),
            lines(&solid) + 1,
            "two dashes for the dashed swatch"
        );
        assert_eq!(solid.matches("<circle").count(), 0);
    }

    /// The legend moves out of the way: with a curve running along the top of the plot it sits
    /// in a lower corner, with one along the bottom in the upper right, as before.
    #[test]
    fn the_legend_sits_in_the_corner_the_curves_leave_free() {
        let legend_y = |y: f64| {
            let mut spec = ChartSpec::new("c", "x", "y");
            spec.series.push(Series {
                label: "curve".into(),
                points: (0..=100).map(|i| (f64::from(i) / 100.0, y)).collect(),
                color: 0,
                style: Style::Line,
            });
            spec.fixed_bounds = Some(((0.0, 1.0), (0.0, 1.0)));
            let svg = to_svg(&spec, 640, 360).unwrap();
            // The legend's backdrop: the only translucent white rectangle.
            let at = svg
                .find("opacity=\"0.85\" fill=\"#FFFFFF\"")
                .expect("the legend");
            let rect = &svg[svg[..at].rfind("<rect").unwrap()..at];
            let y_attr = rect.split("y=\"").nth(1).unwrap();
            y_attr[..y_attr.find('"').unwrap()].parse::<f64>().unwrap()
        };
        let (high, low) = (legend_y(0.98), legend_y(0.02));
        assert!(
            high > 180.0,
            "a curve along the top: the legend at y = {high}, not below it"
        );
        assert!(
            low < 100.0,
            "a curve along the bottom: the legend at y = {low}, not on top"
        );
    }

    #[test]
    fn stale_charts_say_so() {
        let mut spec = sine_spec();
        spec.stale = true;
        assert!(to_svg(&spec, 300, 200).unwrap().contains("stale"));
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
