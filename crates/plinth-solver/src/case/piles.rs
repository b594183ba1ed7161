//! Case format of a rigid block on piles: the block case plus a pile layout.

use serde::{Deserialize, Serialize};

/// A block-on-piles case (to be filled by the pile work, issue 5).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PileCase {
    /// Case name.
    pub name: String,
}
