//! The versioned JSON case format shared by the CLI, the page and the tests, and its assembly.
//!
//! A case is one JSON object whose `kind` says which model it holds (`general`, `block`,
//! `piles`). Units are SI throughout. Unknown fields are errors that name the field.
//! Each kind lives in its own module and turns into an [`Assembled`] problem for the solver.

pub mod block;
pub mod general;
pub mod law;
pub mod piles;

use crate::error::InputProblem;
use crate::load::LoadComponent;
use crate::system::{DynamicStiffness, LinearSystem};
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

/// Current version of the case format; written by every export and checked on import.
pub const FORMAT_VERSION: u32 = 1;

/// A case of any kind, tagged by its `kind` field.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Case {
    /// A general n-DOF system given by its matrices (seed Eq. 8, 14).
    General(general::GeneralCase),
    /// A rigid block on soil (seed Eqs. 1–5, Appendix 1).
    Block(block::BlockCase),
    /// A rigid block on piles (seed Eq. 6, Appendix 2).
    Piles(piles::PileCase),
}

/// What a case becomes: matrices at the reference point, loads there, and output maps.
pub struct Assembled {
    /// M, C, K (at the combined C.G. for rigid bodies). For frequency-dependent supports these are
    /// the matrices at the reference frequency, used for modes and stability.
    pub system: LinearSystem,
    /// When the supports are frequency dependent, `Z(ω)` to use at each harmonic instead of
    /// `system`'s `K − ω²M + iωC`.
    pub frequency_dependent: Option<Box<dyn DynamicStiffness>>,
    /// The load components, already moved to the reference point.
    pub loads: Vec<LoadComponent>,
    /// Named output points: each maps the DOF vector to the point's 6 motions.
    pub points: Vec<ResponsePoint>,
}

/// A named point whose motion is a linear map of the DOFs (seed Eq. 1 for a rigid body).
#[derive(Clone, Debug, PartialEq)]
pub struct ResponsePoint {
    /// Name, e.g. `engine`, `block top corner (+x,+y)`, `bearing 1`.
    pub name: String,
    /// Position relative to the reference point (m).
    pub position_m: [f64; 3],
    /// `rows × n_dof` map: motion at the point = `map · X` (rows p, q, r, θx, θy, θz).
    pub map: DMatrix<f64>,
}

/// Parse a case from JSON text, with errors that name the field.
///
/// JSON syntax errors give their line and column. Everything else names the dotted path of the
/// offending field (e.g. `stiffness[2][1]`, `loads[0].law.table.period_s`): the `kind` tag is read
/// first and the kind's own struct is then deserialized with `serde_path_to_error`, because an
/// internally tagged enum buffers its content and would lose both the position and the path.
pub fn parse_case(json: &str) -> Result<Case, InputProblem> {
    use serde_json::Value;
    let value: Value = serde_json::from_str(json).map_err(|e| {
        InputProblem::new(
            format!("line {} column {}", e.line(), e.column()),
            e.to_string(),
        )
    })?;
    let Value::Object(mut map) = value else {
        return Err(InputProblem::new("(case)", "a case must be a JSON object"));
    };
    let kind = match map.remove("kind") {
        Some(Value::String(k)) => k,
        Some(other) => {
            return Err(InputProblem::new(
                "kind",
                format!("must be a string: general, block or piles (got {other})"),
            ))
        }
        None => {
            return Err(InputProblem::new(
                "kind",
                "is missing: every case says its kind (general, block or piles)",
            ))
        }
    };
    fn typed<T: serde::de::DeserializeOwned>(
        map: serde_json::Map<String, Value>,
    ) -> Result<T, InputProblem> {
        serde_path_to_error::deserialize(Value::Object(map)).map_err(|e| {
            let path = e.path().to_string();
            let field = if path == "." {
                "(case)".to_string()
            } else {
                path
            };
            InputProblem::new(field, e.inner().to_string())
        })
    }
    match kind.as_str() {
        "general" => typed(map).map(Case::General),
        "block" => typed(map).map(Case::Block),
        "piles" => typed(map).map(Case::Piles),
        other => Err(InputProblem::new(
            "kind",
            format!("unknown kind `{other}`: expected general, block or piles"),
        )),
    }
}

impl Case {
    /// The case's name.
    pub fn name(&self) -> &str {
        match self {
            Case::General(c) => &c.name,
            Case::Block(c) => &c.name,
            Case::Piles(c) => &c.name,
        }
    }

    /// Build the problem the solver works on, or list every problem with the input.
    pub fn assemble(&self) -> Result<Assembled, Vec<InputProblem>> {
        match self {
            Case::General(c) => c.assemble(),
            Case::Block(c) => c.assemble(),
            Case::Piles(c) => c.assemble(),
        }
    }

    /// Kind-specific sections of `plinth report`.
    pub fn report_extras(&self) -> serde_json::Map<String, serde_json::Value> {
        match self {
            Case::General(c) => c.report_extras(),
            Case::Block(c) => c.report_extras(),
            Case::Piles(c) => c.report_extras(),
        }
    }
}
