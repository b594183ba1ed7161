//! Resource limits: the largest case the solver accepts, each sized so that any accepted case
//! finishes in seconds and well under 1 GB on the reference machine (2 cores, release build).
//!
//! Every limit is an engineering choice, not physics; the measured cost that sets it is written
//! beside it and in `docs/case-format.md` ("Limits"). Exceeding one is an input problem naming
//! the field. Limits of the pile finite elements are in [`crate::novak`] (`FE_MAX_NODES`,
//! `FE_MAX_TOTAL_ELEMENTS`), of a quasi-periodic response in [`crate::steady_state`]
//! (`QUASI_MAX_HARMONICS`), of the time integration in [`crate::integrate`].

use crate::error::InputProblem;
use crate::load::TimeLaw;

/// The problems of a case's load and point counts (fields `loads`, `points`): at most
/// [`MAX_LOADS`] loads, [`MAX_POINTS`] points and [`MAX_LOAD_HARMONICS`] harmonic terms.
pub fn check_counts<'a>(
    loads: usize,
    laws: impl Iterator<Item = &'a TimeLaw>,
    points: usize,
    problems: &mut Vec<InputProblem>,
) {
    if loads > MAX_LOADS {
        problems.push(InputProblem::new(
            "loads",
            format!("a case may have at most {MAX_LOADS} load components (got {loads})"),
        ));
    }
    if points > MAX_POINTS {
        problems.push(InputProblem::new(
            "points",
            format!("a case may have at most {MAX_POINTS} output points (got {points})"),
        ));
    }
    let terms: usize = laws.map(TimeLaw::harmonic_terms).sum();
    if terms > MAX_LOAD_HARMONICS {
        problems.push(InputProblem::new(
            "loads",
            format!(
                "the loads may have at most {MAX_LOAD_HARMONICS} harmonic terms together (each table of N values has N/2); these have {terms}"
            ),
        ));
    }
}

/// The largest case text (bytes): 4 MB. The largest tables and pile layouts the other limits
/// accept are under 2 MB of JSON even pretty-printed (65 536 values of up to 20 characters, one a
/// line: 1.9 MB; 10 000 piles listed: about 0.5 MB). Reading text costs memory in proportion
/// to its values: 4 MB of one-key objects (`[{"x":1},…]`, the hungriest text) peaked at 833 MB
/// and 1.2 s to be refused here, 16 MB at 3.3 GB.
pub const MAX_CASE_TEXT_BYTES: usize = 4_000_000;

/// The deepest nesting of a case's values: 16 levels. The case format's deepest field is 5
/// levels down (`loads[0].law.table.values[0]`); the limit leaves room for fields to come and
/// stops a case nested far deeper (serde_json reads up to 128) before the paths of its error
/// messages are laid out, which costs depth × size (4 MB nested 122 deep: 1.6 GB, 3.4 s).
pub const MAX_CASE_DEPTH: usize = 16;

/// Most samples of one load table. Measured: the 1.5 m block under one table of 65 536 samples
/// (32 768 harmonics) solves in 0.5 s and 110 MB (`plinth amplitudes`), 131 072 samples in 1.1 s
/// and 215 MB; real crank-angle tables have tens to a few thousand rows.
pub const MAX_TABLE_SAMPLES: usize = 65_536;

/// Most harmonic terms of all loads together (each harmonic term one, each table ⌊N/2⌋): the
/// distinct harmonics, one complex solve and one stored response each, cannot exceed it. Sized
/// like [`MAX_TABLE_SAMPLES`]: 32 768 harmonics on the block cost 0.5 s and 110 MB.
pub const MAX_LOAD_HARMONICS: usize = 32_768;

/// Most load components. Measured: 1000 single-harmonic loads on the block solve in 0.04 s;
/// the limit only keeps a pathological file (100 000 components peaked at 2.2 GB) out.
pub const MAX_LOADS: usize = 1_000;

/// Most machine units of a block or pile case. Each unit's name is compared with every one
/// before it, and the problems with each other (`error::dedup_problems`): 62 500 units of a
/// 4 MB case took 7.3 s to be refused (`plinth amplitudes`, the fuzzer's run 9; 0.2 s with the
/// limit); 1 000 units on the seed's block solve in 0.03 s and 19 MB. A foundation carries a
/// handful.
pub const MAX_UNITS: usize = 1_000;

/// Most extra output points of a case. Measured: 200 points under 1000 harmonics solve in
/// 0.35 s and 45 MB; each point stores its response at every harmonic, so points × harmonics is
/// limited too ([`MAX_POINT_HARMONICS`]).
pub const MAX_POINTS: usize = 1_000;

/// Most (output points, built-in ones included) × (distinct harmonics): every point keeps a
/// 6-row complex response per harmonic (96 bytes), so 2²¹ of them hold 200 MB.
pub const MAX_POINT_HARMONICS: usize = 1 << 21;

/// Most DOFs of a general system: the first-order eigenvalue problem is 2n × 2n (n = 100:
/// 200 × 200, milliseconds), each harmonic one n × n complex LU (about 1 ms at n = 100).
pub const MAX_DOFS: usize = 100;

/// Most `harmonics × n³` of one steady state (the LU work, about (8/3) n³ flops per harmonic):
/// 2³¹ is about 2 s here (2000 harmonics at n = 100; the 6-DOF block is never near it).
pub const MAX_SOLVE_WORK: u64 = 1 << 31;
