//! Plinth's fuzzer: thousands of mutated cases, and random text for the page's parsers, through
//! the real code, each checked for the promises the tool makes: no panic, no hang, every number
//! of a result finite, every refusal naming its field in an engineer's words.
//!
//! * [`mutate`]: the case generator (a preset, mutated as a hostile user would).
//! * [`oracle`]: one case through parse → validate → assemble → analyse → report (and the sweep
//!   and the time-integration cross-check for some), judged.
//! * [`page`]: the page's number, table and name parsers, and the round trip of shown values.
//! * [`cli`]: the `plinth` command line in-process, random commands and flags over mutated cases.
//! * [`finite`]: the first non-finite number of a result, by its path.
//! * [`run`]: a campaign on worker threads with a time budget per job.
//!
//! The short run is a test (`tests/tests/all/fuzz.rs`, part of `cargo xtask test`); the long
//! run is `cargo xtask fuzz --minutes N` (docs/robustness.md).

pub mod cli;
pub mod finite;
pub mod mutate;
pub mod oracle;
pub mod page;
pub mod run;
