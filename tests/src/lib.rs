//! Workspace-level test harness: the tolerance helper and the case-file loader shared by every test.

pub mod report;
