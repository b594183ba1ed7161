//! The one tolerance helper every test uses: absolute plus relative closeness, loud on failure.
//!
//! Public (and tiny) so that the solver's unit tests, the `plinth-tests` crate and the front
//! end's tests share one definition.

/// Acceptable error: `|actual − expected| ≤ abs + rel · |expected|`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tol {
    /// Relative part (dimensionless).
    pub rel: f64,
    /// Absolute part (same unit as the compared values).
    pub abs: f64,
}

impl Tol {
    /// Purely relative tolerance.
    pub const fn rel(rel: f64) -> Self {
        Self { rel, abs: 0.0 }
    }

    /// Purely absolute tolerance.
    pub const fn abs(abs: f64) -> Self {
        Self { rel: 0.0, abs }
    }

    /// Whether `actual` is within this tolerance of `expected` (NaN is never close).
    pub fn accepts(&self, actual: f64, expected: f64) -> bool {
        (actual - expected).abs() <= self.abs + self.rel * expected.abs()
    }
}

/// Panics with both values, the error and the tolerance when `actual` is not close to `expected`.
#[track_caller]
pub fn assert_close(what: &str, actual: f64, expected: f64, tol: Tol) {
    assert!(
        tol.accepts(actual, expected),
        "{what}: got {actual:.10e}, expected {expected:.10e} (error {:.3e}, relative {:.3e}; tolerance rel {:.1e} + abs {:.1e})",
        actual - expected,
        (actual - expected) / expected.abs().max(f64::MIN_POSITIVE),
        tol.rel,
        tol.abs
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_within_and_rejects_outside() {
        assert!(Tol::rel(1e-3).accepts(1.0005, 1.0));
        assert!(!Tol::rel(1e-3).accepts(1.002, 1.0));
        assert!(Tol::abs(1e-9).accepts(1e-10, 0.0));
        assert!(!Tol::rel(1.0).accepts(f64::NAN, 1.0));
    }
}
