//! Numbers written for people: in messages (a few significant digits) and in output files (the
//! shortest text that reads back as the same `f64`), never hundreds of digits.

/// Shortest decimal text that parses back to exactly `x`, with an exponent outside
/// `1e-5 ≤ |x| < 1e16` (so `1e300` is `1e300`, not 301 digits); `NaN`, `inf`, `-inf` as Rust
/// writes them. For CSV and JSON-like output.
pub fn exact(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 || !x.is_finite() || (1e-5..1e16).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// `x` to 4 significant digits, trailing zeros dropped, with an exponent outside
/// `1e-3 ≤ |x| < 1e6`: for messages (`1.235e300`, `0.3`, `2500`; an infinity as `∞`).
pub fn short(x: f64) -> String {
    significant(x, 4, 1e-3..1e6)
}

/// `x` to `digits` significant digits (at least 1), trailing zeros dropped, plain inside
/// `plain` (for `|x|`) and with an exponent outside it; `0` as `0`, an infinity as `∞`. The
/// page shows its numbers this way with 6 digits, messages with 4 ([`short`]).
pub fn significant(x: f64, digits: usize, plain: std::ops::Range<f64>) -> String {
    let digits = digits.max(1);
    let a = x.abs();
    if x.is_infinite() {
        return if x > 0.0 { "∞".into() } else { "-∞".into() };
    }
    if x == 0.0 || x.is_nan() {
        return format!("{x}");
    }
    if !plain.contains(&a) {
        let s = format!("{x:.prec$e}", prec = digits - 1);
        let (mantissa, exp) = s.split_once('e').unwrap_or((&s, "0"));
        return format!("{}e{exp}", trim_zeros(mantissa));
    }
    let decimals = (digits as i32 - 1 - a.log10().floor() as i32).clamp(0, 17) as usize;
    trim_zeros(&format!("{x:.decimals$}")).to_string()
}

fn trim_zeros(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_round_trips_and_stays_short() {
        for x in [
            0.0,
            -0.0,
            1.0,
            0.1,
            1.0 / 3.0,
            1e300,
            -1e-300,
            5e-324,
            1.7976931348623157e308,
            123456.789,
            1e15,
            1e16,
            9.99e-6,
            1e-5,
        ] {
            let s = exact(x);
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{x}: {s}");
            assert!(s.len() <= 24, "{x}: {s}");
        }
        assert_eq!(exact(1e300), "1e300");
        assert_eq!(exact(2.5), "2.5");
    }

    #[test]
    fn short_keeps_four_significant_digits() {
        let cases = [
            (0.3, "0.3"),
            (2500.0, "2500"),
            (1.23456e300, "1.235e300"),
            (-1e-300, "-1e-300"),
            (0.001234567, "0.001235"),
            (999999.0, "999999"),
            (1e6, "1e6"),
            (std::f64::consts::PI, "3.142"),
            (0.0, "0"),
            (f64::INFINITY, "∞"),
        ];
        for (x, want) in cases {
            assert_eq!(short(x), want, "{x}");
        }
    }
}
