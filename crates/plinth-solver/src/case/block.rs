//! Case format of a rigid block on soil: machine units, block, soil, loads at points.

use serde::{Deserialize, Serialize};

/// A block-on-soil case (to be filled by the block work, issue 4).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BlockCase {
    /// Case name.
    pub name: String,
}
