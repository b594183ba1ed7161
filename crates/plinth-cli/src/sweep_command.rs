//! `plinth sweep`: the solver's one sweep over a path of the case, printed as CSV.

use super::{amplitude_row, parse, problem_lines, Failure, Flags};
use plinth_solver::analysis::AnalysisOptions;
use plinth_solver::number::{exact, short};
use plinth_solver::sweep::{
    sweep, sweep_values, PathError, PointFailure, SweepOptions, SweepValue,
};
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
    let numbers: Option<Vec<f64>> = values
        .iter()
        .map(|v| match v {
            SweepValue::Number(x) => Some(*x),
            SweepValue::Text(_) => None,
        })
        .collect();
    let path_error = |e: PathError| match e {
        PathError::Empty | PathError::Malformed(_) => Failure::Usage(format!("--param {e}")),
        other => Failure::Case(format!("error: {other}")),
    };
    // Numbers only: the one sweep as ever; with names, the same sweep at values that are names.
    let points: Vec<(String, String, _)> = match numbers {
        Some(numbers) => sweep(&base, None, param, &numbers, &options)
            .map_err(path_error)?
            .into_iter()
            .map(|p| (exact(p.value), short(p.value), p.outcome))
            .collect(),
        None => sweep_values(&base, param, values, &options)
            .map_err(path_error)?
            .into_iter()
            .map(|p| match p.value {
                SweepValue::Number(x) => (exact(x), short(x), p.outcome),
                SweepValue::Text(t) => (t.clone(), t, p.outcome),
            })
            .collect(),
    };
    let mut out = String::from("value,dof,mean,min,max,max_abs,half_peak_to_peak,rms\n");
    let mut warned = std::collections::BTreeSet::new();
    for (column, x, outcome) in points {
        let analysis = outcome.map_err(|f| {
            let m = match f {
                PointFailure::Invalid(p) => problem_lines(&p),
                PointFailure::Solve(e) => format!("error: {e}"),
            };
            Failure::Case(format!("{m}\n(with {param} = {x})"))
        })?;
        for w in &analysis.warnings {
            if warned.insert(w.to_string()) {
                let _ = writeln!(stderr, "warning ({param} = {x}): {w}");
            }
        }
        for a in analysis.amplitudes.iter().flatten() {
            let _ = writeln!(out, "{column},{}", amplitude_row(a));
        }
    }
    Ok(out)
}
