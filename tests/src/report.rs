//! The report's kind-specific sections as JSON, as the tests read them (`plinth report` writes the same).

use plinth_solver::analysis::{analyze_assembled, AnalysisOptions};
use plinth_solver::assemble::assemble_case;
use plinth_solver::case::Case;
use plinth_solver::report::sections;
use plinth_solver::steady_state::SteadyState;
use serde_json::{Map, Value};

/// The sections of `case` as JSON, its head forces from `steady_state` (the steady state of its
/// C.G.) or, without one, from a solve of its own; empty when the case does not validate.
pub fn report_sections(case: &Case, steady_state: Option<&SteadyState>) -> Map<String, Value> {
    let Ok(assembled) = assemble_case(case) else {
        return Map::new();
    };
    let solved;
    let state = match steady_state {
        Some(s) => s,
        None => {
            let mut options = AnalysisOptions::sweep();
            options.points = false;
            match analyze_assembled(&assembled.assembled, &options) {
                Ok(a) => {
                    solved = a.steady_state;
                    &solved
                }
                Err(_) => return Map::new(),
            }
        }
    };
    match serde_json::to_value(sections(&assembled, state)) {
        Ok(Value::Object(map)) => map,
        _ => Map::new(),
    }
}
