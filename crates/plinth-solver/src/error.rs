//! Typed errors: input problems that name their field, and numerical failures of a solve.

use crate::range::OutOfRange;

/// The most characters of a user's own text (a name, a key, a value) a message quotes back.
pub const MAX_QUOTED_CHARS: usize = 40;

/// `text` as a message quotes it back: whole up to [`MAX_QUOTED_CHARS`] characters, else its
/// start and `…`, so a message stays a sentence whatever was typed.
pub fn clip(text: &str) -> std::borrow::Cow<'_, str> {
    match text.char_indices().nth(MAX_QUOTED_CHARS) {
        Some((at, _)) => format!("{}…", &text[..at]).into(),
        None => text.into(),
    }
}
/// `items` joined by `separator`: what `[S]::join` does, in one loop shared by every list of
/// names and numbers a message or the page writes (std's join, instantiated once for `&str` and
/// once for `String` items, cost the page's download 1.1 KB each: BENCHMARKS.md, "Page size").
pub fn joined<S: AsRef<str>>(items: &[S], separator: &str) -> String {
    let mut out = String::new();
    for (i, item) in items.iter().enumerate() {
        if i > 0 {
            out.push_str(separator);
        }
        out.push_str(item.as_ref());
    }
    out
}

use std::fmt;

/// One thing wrong with the input, located by a dotted path into the case JSON.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InputProblem {
    /// Dotted path of the offending field, e.g. `soil.shear_modulus` or `units[2].mass`.
    pub field: String,
    /// What is wrong, in the engineer's words, e.g. "must be positive (got -3e6 Pa)".
    pub message: String,
}

impl InputProblem {
    /// A problem at `field`.
    pub fn new(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            field: field.into(),
            message: message.into(),
        }
    }
}

/// Drop repeated problems (same field, same message), keeping the first of each in order: a
/// property shared by many items (every pile of a layout has the layout's radius) is reported once.
pub fn dedup_problems(problems: &mut Vec<InputProblem>) {
    // A plain scan (no hash set, whose code the page's size budget would pay for): problems
    // are few, and at most one per field of a case within the limits.
    let mut kept: Vec<InputProblem> = Vec::with_capacity(problems.len());
    for p in problems.drain(..) {
        if !kept.contains(&p) {
            kept.push(p);
        }
    }
    *problems = kept;
}

impl fmt::Display for InputProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.message)
    }
}

/// Why a solve could not produce a result.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum SolveError {
    /// The input is not valid; every problem found is listed.
    Invalid(Vec<InputProblem>),
    /// `K` is singular while the mean load is not zero: there is no static equilibrium.
    SingularStatic {
        /// Human-readable cause (which DOF carries the mean load, the rank of K).
        detail: String,
    },
    /// `K − ω²M + iωC` is singular at a load harmonic (undamped resonance).
    SingularHarmonic {
        /// The harmonic's circular frequency (rad/s).
        omega_rad_s: f64,
    },
    /// A derived quantity (matrix, load sum, period, response) left the representable range;
    /// names the inputs responsible when known.
    OutOfRange(OutOfRange),
}

impl From<OutOfRange> for SolveError {
    fn from(e: OutOfRange) -> Self {
        SolveError::OutOfRange(e)
    }
}

impl From<OutOfRange> for InputProblem {
    fn from(e: OutOfRange) -> Self {
        InputProblem::new(e.field(), e.message())
    }
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolveError::Invalid(problems) => {
                write!(f, "invalid input: ")?;
                for (i, p) in problems.iter().enumerate() {
                    if i > 0 {
                        write!(f, "; ")?;
                    }
                    write!(f, "{p}")?;
                }
                Ok(())
            }
            SolveError::SingularStatic { detail } => write!(
                f,
                "the stiffness matrix K is singular but the mean load is not zero, so there is no static equilibrium ({detail})"
            ),
            SolveError::SingularHarmonic { omega_rad_s } => write!(
                f,
                "the dynamic stiffness K - w^2 M + i w C is singular at the load harmonic w = {} rad/s ({} Hz): an undamped resonance",
                crate::number::short(*omega_rad_s),
                crate::number::short(omega_rad_s / std::f64::consts::TAU)
            ),
            SolveError::OutOfRange(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for SolveError {}
