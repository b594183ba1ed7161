//! Axis ticks: round values inside a range and their labels in one notation.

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

/// `v`, or 0 when it is round-off relative to the axis span (ticks are computed in floating point).
pub fn snap_to_zero(v: f64, span: f64) -> f64 {
    if v.abs() <= 1e-9 * span {
        0.0
    } else {
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chart::{to_svg, ChartSpec, Series, Style};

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
}
