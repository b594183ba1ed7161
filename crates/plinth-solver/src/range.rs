//! The representable range: one error for a derived quantity (a matrix, a load sum, a period, a
//! response) that leaves the range the solver computes in, naming the inputs responsible.
//!
//! Every input may be finite on its own and still make a derived quantity overflow (a shear
//! modulus of 1e308 Pa times a base area) or underflow (1e-308 Pa). The solver therefore checks
//! the derived quantities themselves (after assembly, after summing the loads, and every result
//! before it is returned) against [`SCALE_MIN`]..[`SCALE_MAX`], and reports one
//! [`OutOfRange`] error.
//!
//! Which field is responsible is found without tracing every matrix entry back to its inputs:
//! the case's numeric inputs are kept by dotted path ([`Inputs`]), and the error names, among the
//! inputs that feed the failing quantity (the stiffness matrix of a block is fed by the soil, the
//! block and the units, never by the loads), those whose magnitude is furthest from 1 in decades.
//! A derived quantity leaves the range only when some input is extreme, so that is the input the
//! engineer has to change; the message says what it made overflow.

use crate::number::short;
use std::fmt;

/// Largest magnitude a derived quantity may have (a matrix entry, a load, a response). Chosen so
/// that the square of such a number (RMS, `ω² M`, `|X|²`) and a product of two of them stay
/// finite in `f64` (largest about 1.8e308), with room for the sums over DOFs and harmonics.
pub const SCALE_MAX: f64 = 1e150;

/// Smallest magnitude a non-zero derived scale may have (the largest entry of a matrix, a
/// period): the reciprocal of [`SCALE_MAX`], so that its square and the inverse of a matrix of
/// that scale stay normal numbers (smallest normal about 2.2e-308).
pub const SCALE_MIN: f64 = 1e-150;

/// Whether `x` is a usable scale: finite, and zero or within [`SCALE_MIN`]..=[`SCALE_MAX`].
pub fn in_range(x: f64) -> bool {
    x.is_finite() && (x == 0.0 || (SCALE_MIN..=SCALE_MAX).contains(&x.abs()))
}

/// Whether every value is finite and the largest magnitude is a usable scale ([`in_range`]):
/// entries far below the largest (round-off next to a large one) are fine.
pub fn scale_in_range<T: std::borrow::Borrow<f64>>(values: impl IntoIterator<Item = T>) -> bool {
    let mut largest = 0.0_f64;
    for v in values {
        let v = *v.borrow();
        if !v.is_finite() {
            return false;
        }
        largest = largest.max(v.abs());
    }
    in_range(largest)
}

/// A derived quantity the solver checks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Quantity {
    /// The mass matrix M.
    Mass,
    /// The damping matrix C.
    Damping,
    /// The stiffness matrix K.
    Stiffness,
    /// A load moved to the reference point (its pattern: forces and moments about the C.G.).
    LoadPattern,
    /// The sum of the loads (mean or one harmonic).
    LoadSum,
    /// A load period, or the common period of the loads.
    Period,
    /// The static response `K⁻¹ F₀`.
    StaticResponse,
    /// The response to a load harmonic.
    HarmonicResponse,
    /// The amplitude statistics (mean, extrema, RMS).
    Amplitudes,
    /// The time history.
    TimeHistory,
    /// The response at an output point.
    PointResponse,
    /// The soil's lumped constants of a block (seed Table A1.1: springs, mass ratios, damping
    /// ratios, dashpots).
    SoilConstants,
}

impl Quantity {
    /// Whether an input at `path` (dotted, e.g. `soil.shear_modulus`) feeds this quantity.
    pub fn fed_by(self, path: &str) -> bool {
        let top = path.split(['.', '[']).next().unwrap_or("");
        match self {
            Quantity::Mass => matches!(top, "mass" | "units" | "block"),
            Quantity::Damping => matches!(top, "damping" | "units" | "block" | "soil" | "piles"),
            Quantity::Stiffness => {
                matches!(top, "stiffness" | "units" | "block" | "soil" | "piles")
            }
            Quantity::LoadPattern => matches!(top, "loads" | "units" | "block"),
            Quantity::LoadSum | Quantity::Period => top == "loads",
            Quantity::PointResponse => true,
            Quantity::SoilConstants => matches!(top, "soil" | "block" | "units"),
            Quantity::StaticResponse
            | Quantity::HarmonicResponse
            | Quantity::Amplitudes
            | Quantity::TimeHistory => top != "points",
        }
    }
}

impl fmt::Display for Quantity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Quantity::Mass => "the mass matrix M",
            Quantity::Damping => "the damping matrix C",
            Quantity::Stiffness => "the stiffness matrix K",
            Quantity::LoadPattern => "a load moved to the C.G.",
            Quantity::LoadSum => "the sum of the loads",
            Quantity::Period => "the period of the loads",
            Quantity::StaticResponse => "the static response",
            Quantity::HarmonicResponse => "the response to a load harmonic",
            Quantity::Amplitudes => "the amplitude statistics",
            Quantity::TimeHistory => "the time history",
            Quantity::PointResponse => "the response at an output point",
            Quantity::SoilConstants => "the soil's constants (springs, mass and damping ratios)",
        })
    }
}

/// A derived quantity outside the representable range, and the inputs responsible (by dotted
/// path, with their values as given in the case); empty when not known (a solver called directly).
#[derive(Clone, Debug, PartialEq)]
pub struct OutOfRange {
    /// What left the range.
    pub quantity: Quantity,
    /// The inputs responsible, most extreme first.
    pub fields: Vec<(String, f64)>,
}

impl OutOfRange {
    /// `quantity` out of range, inputs not yet known.
    pub fn new(quantity: Quantity) -> Self {
        Self {
            quantity,
            fields: Vec::new(),
        }
    }

    /// The same error with the responsible inputs taken from `inputs` (kept if already known).
    pub fn named(mut self, inputs: &Inputs) -> Self {
        if self.fields.is_empty() {
            self.fields = inputs.responsible(self.quantity);
        }
        self
    }

    /// The dotted path the error is reported at (the most extreme input, or `case`).
    pub fn field(&self) -> String {
        self.fields
            .first()
            .map_or_else(|| "case".to_string(), |f| f.0.clone())
    }

    /// The message without the field, for an [`crate::error::InputProblem`] at [`Self::field`].
    pub fn message(&self) -> String {
        let range = format!(
            "the range the solver computes in, magnitudes from {} to {}; give a value of a physically possible size",
            short(SCALE_MIN),
            short(SCALE_MAX)
        );
        match self.fields.split_first() {
            None => format!("{} leaves {range}", self.quantity),
            Some(((_, v), rest)) => {
                let mut s = format!(
                    "the value {} makes {} leave {range}",
                    short(*v),
                    self.quantity
                );
                if !rest.is_empty() {
                    let others: Vec<String> = rest
                        .iter()
                        .map(|(p, v)| format!("{p} = {}", short(*v)))
                        .collect();
                    s.push_str(&format!(
                        "; also extreme: {}",
                        crate::error::joined(&others, ", ")
                    ));
                }
                s
            }
        }
    }
}

impl fmt::Display for OutOfRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field(), self.message())
    }
}

/// The numeric inputs of a case by dotted path (`soil.shear_modulus`, `units[0].position[2]`),
/// as given (in the case's units): where [`OutOfRange`] finds the inputs responsible.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Inputs(Vec<(String, f64)>);

impl Inputs {
    /// No inputs known.
    pub fn none() -> Self {
        Self(Vec::new())
    }

    /// Every number in `value` under the dotted path `prefix` (empty for the whole case).
    pub fn collect(&mut self, prefix: &str, value: &serde_json::Value) {
        match value {
            serde_json::Value::Number(n) => {
                if let Some(x) = n.as_f64() {
                    self.0.push((prefix.to_string(), x));
                }
            }
            serde_json::Value::Array(items) => {
                for (i, v) in items.iter().enumerate() {
                    self.collect(&format!("{prefix}[{i}]"), v);
                }
            }
            serde_json::Value::Object(map) => {
                for (k, v) in map {
                    let p = if prefix.is_empty() {
                        k.clone()
                    } else {
                        format!("{prefix}.{k}")
                    };
                    self.collect(&p, v);
                }
            }
            _ => {}
        }
    }

    /// One input `value` at the dotted path `path`.
    pub fn push(&mut self, path: impl Into<String>, value: f64) {
        self.0.push((path.into(), value));
    }

    /// An optional input.
    pub fn push_opt(&mut self, path: impl Into<String>, value: Option<f64>) {
        if let Some(v) = value {
            self.push(path, v);
        }
    }

    /// The entries of a list at `path[i]`.
    pub fn push_all(&mut self, path: &str, values: &[f64]) {
        for (i, v) in values.iter().enumerate() {
            self.push(format!("{path}[{i}]"), *v);
        }
    }

    /// The inputs feeding `quantity` whose magnitude is furthest from 1 (in decades), most
    /// extreme first: the most extreme, and up to two more within 10 decades of it.
    pub fn responsible(&self, quantity: Quantity) -> Vec<(String, f64)> {
        // |log2 x| from the exponent bits: no logarithm, no sort (both cost the page's code).
        let decades = |x: f64| {
            if x == 0.0 || !x.is_finite() {
                0
            } else {
                (((x.to_bits() >> 52) & 0x7ff) as i64 - 1023).abs()
            }
        };
        let mut out: Vec<(String, f64)> = Vec::new();
        let mut top = 0;
        for (p, x) in &self.0 {
            if !quantity.fed_by(p) {
                continue;
            }
            let d = decades(*x);
            if out.is_empty() || d > top {
                top = d;
                out.insert(0, (p.clone(), *x));
            } else if d >= top - 33 && out.len() < 3 {
                out.push((p.clone(), *x));
            }
            out.truncate(3);
        }
        // The most extreme first, then the others within about 10 decades (33 binary orders).
        out.retain(|(_, x)| decades(*x) >= top - 33);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_the_most_extreme_input_that_feeds_the_quantity() {
        let mut inputs = Inputs::none();
        inputs.collect(
            "",
            &serde_json::json!({
                "soil": {"shear_modulus": 1e308, "poisson_ratio": 0.3},
                "block": {"size_x": 2.0},
                "loads": [{"law": {"constant": 1e-300}}]
            }),
        );
        let e = OutOfRange::new(Quantity::Stiffness).named(&inputs);
        assert_eq!(e.field(), "soil.shear_modulus");
        assert_eq!(e.fields.len(), 1);
        let e = OutOfRange::new(Quantity::LoadSum).named(&inputs);
        assert_eq!(e.field(), "loads[0].law.constant");
        assert!(in_range(0.0) && in_range(1e150) && !in_range(1e151) && !in_range(f64::NAN));
        assert!(scale_in_range([1e-300, 1.0]) && !scale_in_range([1e-300]));
    }
}
