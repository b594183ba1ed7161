//! Case format of a general n-DOF system: M, C, K as row lists and loads per DOF.

use serde::{Deserialize, Serialize};

/// A general system case (to be filled by the solver-core work, issue 3).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeneralCase {
    /// Case name.
    pub name: String,
}

impl GeneralCase {
    /// Build M, C, K, the loads and the output points, or list every problem with the input.
    pub fn assemble(&self) -> Result<super::Assembled, Vec<crate::error::InputProblem>> {
        Err(vec![crate::error::InputProblem::new(
            "kind",
            "this kind of case cannot be assembled yet",
        )])
    }

    /// Kind-specific report sections (e.g. mass properties, soil or pile constants).
    pub fn report_extras(&self) -> serde_json::Map<String, serde_json::Value> {
        serde_json::Map::new()
    }
}
