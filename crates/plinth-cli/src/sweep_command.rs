//! `plinth sweep`: the solver's one sweep over a path of the case, printed as CSV.

use super::{amplitude_row, parse, problem_lines, Failure, Flags};
use plinth_solver::analysis::AnalysisOptions;
use plinth_solver::number::{exact, short};
use plinth_solver::sweep::{sweep, PathError, PointFailure, SweepOptions};
use serde_json::Value;
use std::fmt::Write as _;

/// Sweep the case `text` over `--param` at `--values`; warnings go to `stderr`, each once.
pub(crate) fn run_sweep(text: &str, flags: &Flags, stderr: &mut String) -> Result<String, Failure> {
    let param = flags
        .param
        .as_deref()
        .ok_or_else(|| Failure::Usage("`sweep` needs --param PATH".into()))?;
    let values = flags
        .values
        .as_ref()
        .ok_or_else(|| Failure::Usage("`sweep` needs --values V1,V2,...".into()))?;
    // Parse the unmodified case first, so its own problems are reported as such.
    parse(text)?;
    let base: Value = serde_json::from_str(text)
        .map_err(|e| Failure::Case(format!("error: cannot read the case: {e}")))?;
    let mut analysis = AnalysisOptions::sweep_dofs_only();
    flags.apply(&mut analysis);
    // Every point solved as its own case: each line is `plinth amplitudes` of the edited case.
    let options = SweepOptions {
        analysis,
        shortcuts: false,
    };
    let points = sweep(&base, None, param, values, &options).map_err(|e| match e {
        PathError::Empty | PathError::Malformed(_) => Failure::Usage(format!("--param {e}")),
        other => Failure::Case(format!("error: {other}")),
    })?;
    let mut out = String::from("value,dof,mean,min,max,max_abs,half_peak_to_peak,rms\n");
    let mut warned = std::collections::BTreeSet::new();
    for point in points {
        let x = point.value;
        let analysis = point.outcome.map_err(|f| {
            let m = match f {
                PointFailure::Invalid(p) => problem_lines(&p),
                PointFailure::Solve(e) => format!("error: {e}"),
            };
            Failure::Case(format!("{m}\n(with {param} = {})", short(x)))
        })?;
        for w in &analysis.warnings {
            if warned.insert(w.to_string()) {
                let _ = writeln!(stderr, "warning ({param} = {}): {w}", short(x));
            }
        }
        for a in analysis.amplitudes.iter().flatten() {
            let _ = writeln!(out, "{},{}", exact(x), amplitude_row(a));
        }
    }
    Ok(out)
}
