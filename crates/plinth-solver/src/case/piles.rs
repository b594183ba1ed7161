//! Case format of a rigid block on piles: the block case plus a pile layout.

use serde::{Deserialize, Serialize};

/// A block-on-piles case (to be filled by the pile work, issue 5).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PileCase {
    /// Case name.
    pub name: String,
}

impl PileCase {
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
