//! Curves as pixel lines: segments clipped to the plotting area, dashes that continue across
//! segments, and flat lines drawn from their two ends.

use plotters_backend::BackendCoord;

/// A position in pixels, before rounding.
pub(super) type Point = (f64, f64);

pub(super) fn round((x, y): Point) -> BackendCoord {
    (x.round() as i32, y.round() as i32)
}

/// The part of segment `a`–`c` inside the rectangle `(left, top, right, bottom)`
/// (Liang & Barsky, "A new concept and method for line clipping", ACM TOG 3 (1984) 1–22), and
/// whether the segment leaves the rectangle at its end (so the line must not continue from there).
pub(super) fn clip(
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
pub(super) struct Dasher {
    on: f64,
    off: f64,
    /// Distance into the current on+off period.
    phase: f64,
}

impl Dasher {
    pub(super) fn new((on, off): (f64, f64)) -> Self {
        Dasher {
            on,
            off,
            phase: 0.0,
        }
    }

    pub(super) fn segment<E>(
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

#[cfg(test)]
mod tests {
    use super::*;
    use plinth_solver::tolerance::{assert_close, Tol};

    #[test]
    fn a_flat_line_is_drawn_from_its_ends_and_others_in_full() {
        let flat: Vec<(f64, f64)> = (0..1024).map(|i| (i as f64, 0.0)).collect();
        assert_eq!(&*flat_as_two_points(&flat), &[(0.0, 0.0), (1023.0, 0.0)]);
        let wave: Vec<(f64, f64)> = (0..50).map(|i| (i as f64, (i as f64).sin())).collect();
        assert_eq!(flat_as_two_points(&wave).len(), 50);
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
}
