//! Case format of a general n-DOF system: M, C, K as row lists and loads per DOF.

use serde::{Deserialize, Serialize};

/// A general system case (to be filled by the solver-core work, issue 3).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeneralCase {
    /// Case name.
    pub name: String,
}
