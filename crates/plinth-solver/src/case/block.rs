//! Case format of a rigid block on soil: machine units, block, soil, loads at points.

use serde::{Deserialize, Serialize};

/// A block-on-soil case (to be filled by the block work, issue 4).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BlockCase {
    /// Case name.
    pub name: String,
}

impl BlockCase {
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
