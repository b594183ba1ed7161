//! `plinth`: the command-line front end over `plinth-solver` and its case files.
//!
//! Commands (CSV and JSON on stdout, messages on stderr, non-zero exit on any error):
//!
//! ```text
//! plinth presets                         built-in case names, one per line
//! plinth preset NAME                     that case as JSON
//! plinth solve CASE.json [--points N] [--verify]
//!                                        time history over the period: t,<dof names>
//! plinth amplitudes CASE.json [--verify] dof,mean,min,max,max_abs,half_peak_to_peak,rms
//! plinth sweep CASE.json --param PATH --values V1,V2,...
//!                                        value,dof,mean,min,max,max_abs,half_peak_to_peak,rms
//! plinth report CASE.json [--verify]     JSON report (stability, modes, warnings, amplitudes, ...)
//! ```
//!
//! Solving commands also accept `--max-harmonics N` (keep at most N harmonics of each load
//! table), `--window-s S` (the window, s, over which a quasi-periodic response is described) and
//! `--resonance-band B` (relative band of the resonance warnings, default 0.2).
//! `CASE.json` may be `-` for standard input. Units are SI (m, rad, s).

use plinth_solver::analysis::{analyze_assembled, Analysis, AnalysisOptions};
use plinth_solver::assemble::{assemble, AssembledCase};
use plinth_solver::case::{parse_case, validate, Case, ValidCase};
use plinth_solver::error::{InputProblem, SolveError};
use plinth_solver::integrate::{verify, IntegratorOptions, Verification, VerificationMethod};
use plinth_solver::presets;
use plinth_solver::report::report;
use plinth_solver::signal::AmplitudeStats;
use plinth_solver::sweep::{sweep, PathError, PointFailure, SweepOptions};
use plinth_solver::system::Assembled;
use serde_json::Value;
use std::fmt::Write as _;
use std::io::{Read, Write};
use std::process::ExitCode;

const USAGE: &str = "usage:
  plinth presets
  plinth preset NAME
  plinth solve CASE.json [--points N] [--verify]
  plinth amplitudes CASE.json [--verify]
  plinth sweep CASE.json --param PATH --values V1,V2,...
  plinth report CASE.json [--verify]
Solving commands also take --max-harmonics N, --window-s S, --resonance-band B.
CASE.json may be - for standard input.";

/// Default number of time-history points of `plinth solve`.
const DEFAULT_POINTS: usize = 1024;

/// What went wrong, for the exit code and the message.
enum Failure {
    /// Wrong command line (exit 2).
    Usage(String),
    /// The case or the solve failed (exit 1).
    Case(String),
}

impl From<SolveError> for Failure {
    fn from(e: SolveError) -> Self {
        match e {
            SolveError::Invalid(problems) => Failure::Case(problem_lines(&problems)),
            other => Failure::Case(format!("error: {other}")),
        }
    }
}

fn problem_lines(problems: &[InputProblem]) -> String {
    let mut s = String::new();
    for p in problems {
        let _ = writeln!(s, "error: {}: {}", p.field, p.message);
    }
    s.trim_end().to_string()
}

/// Parsed options after the command and its positional argument.
struct Flags {
    verify: bool,
    points: Option<usize>,
    param: Option<String>,
    values: Option<Vec<f64>>,
    max_harmonics: Option<usize>,
    window_s: Option<f64>,
    resonance_band: Option<f64>,
}

impl Flags {
    /// Apply the solver options given on the command line.
    fn apply(&self, opts: &mut AnalysisOptions) {
        if self.max_harmonics.is_some() {
            opts.steady_state.max_table_harmonics = self.max_harmonics;
        }
        if self.window_s.is_some() {
            opts.steady_state.window_s = self.window_s;
        }
        if let Some(b) = self.resonance_band {
            opts.resonance_band = b;
        }
    }
}

/// Options every solving command accepts.
const SOLVER_FLAGS: [&str; 3] = ["--max-harmonics", "--window-s", "--resonance-band"];

fn parse_flags(args: &[String], allowed: &[&str]) -> Result<Flags, Failure> {
    let mut f = Flags {
        verify: false,
        points: None,
        param: None,
        values: None,
        max_harmonics: None,
        window_s: None,
        resonance_band: None,
    };
    let mut i = 0;
    while i < args.len() {
        let a = args[i].as_str();
        if !allowed.contains(&a) {
            return Err(Failure::Usage(format!(
                "unknown or misplaced argument `{a}`"
            )));
        }
        let mut value = || {
            i += 1;
            args.get(i)
                .cloned()
                .ok_or_else(|| Failure::Usage(format!("`{a}` needs a value")))
        };
        match a {
            "--verify" => f.verify = true,
            "--points" => {
                let v = value()?;
                let n: usize = v.parse().ok().filter(|n| *n >= 1).ok_or_else(|| {
                    Failure::Usage(format!("--points: `{v}` is not a positive integer"))
                })?;
                f.points = Some(n);
            }
            "--param" => f.param = Some(value()?),
            "--max-harmonics" => {
                let v = value()?;
                let n: usize = v.parse().ok().filter(|n| *n >= 1).ok_or_else(|| {
                    Failure::Usage(format!("--max-harmonics: `{v}` is not a positive integer"))
                })?;
                f.max_harmonics = Some(n);
            }
            "--window-s" | "--resonance-band" => {
                let v = value()?;
                let x: f64 = v
                    .parse()
                    .ok()
                    .filter(|x: &f64| x.is_finite() && *x > 0.0)
                    .ok_or_else(|| {
                        Failure::Usage(format!("{a}: `{v}` is not a positive number"))
                    })?;
                if a == "--window-s" {
                    f.window_s = Some(x);
                } else {
                    f.resonance_band = Some(x);
                }
            }
            "--values" => {
                let v = value()?;
                let mut vals = Vec::new();
                for (k, s) in v.split(',').enumerate() {
                    let x: f64 = s
                        .trim()
                        .parse()
                        .ok()
                        .filter(|x: &f64| x.is_finite())
                        .ok_or_else(|| {
                            Failure::Usage(format!(
                                "--values: item {} `{s}` is not a finite number",
                                k + 1
                            ))
                        })?;
                    vals.push(x);
                }
                f.values = Some(vals);
            }
            _ => unreachable!("checked against `allowed`"),
        }
        i += 1;
    }
    Ok(f)
}

fn read_case_text(path: &str) -> Result<String, Failure> {
    if path == "-" {
        let mut s = String::new();
        std::io::stdin()
            .read_to_string(&mut s)
            .map_err(|e| Failure::Case(format!("error: cannot read standard input: {e}")))?;
        Ok(s)
    } else {
        std::fs::read_to_string(path)
            .map_err(|e| Failure::Case(format!("error: cannot read `{path}`: {e}")))
    }
}

fn parse(text: &str) -> Result<Case, Failure> {
    parse_case(text).map_err(|p| Failure::Case(problem_lines(&[p])))
}

fn validated(case: &Case) -> Result<ValidCase, Failure> {
    validate(case).map_err(|p| Failure::Case(problem_lines(&p)))
}

fn assembled(valid: &ValidCase) -> Result<AssembledCase, Failure> {
    assemble(valid).map_err(|p| Failure::Case(problem_lines(&p)))
}

/// Shortest round-trip decimal form of a number.
fn num(x: f64) -> String {
    format!("{x}")
}

fn amplitude_row(a: &AmplitudeStats) -> String {
    format!(
        "{},{},{},{},{},{},{}",
        csv_field(&a.dof),
        num(a.mean),
        num(a.min),
        num(a.max),
        num(a.max_abs),
        num(a.half_peak_to_peak),
        num(a.rms)
    )
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// Run the time integrator and describe the agreement on stderr.
fn run_verify(
    assembled: &Assembled,
    analysis: &Analysis,
    max_harmonics: Option<usize>,
) -> Option<Verification> {
    if assembled.frequency_dependent.is_some() {
        eprintln!("verify: not available: the supports are frequency dependent, which the time integrator does not model");
        return None;
    }
    let mut opts = IntegratorOptions::standard();
    opts.max_table_harmonics = max_harmonics;
    match verify(
        &assembled.system,
        &assembled.loads,
        &analysis.steady_state,
        &opts,
    ) {
        Ok(v) => {
            let method = match v.method {
                VerificationMethod::FromRest => "from rest",
                VerificationMethod::Shooting => "shooting",
            };
            eprintln!(
                "verify: time integration ({method}, DOPRI5, {} steps) differs from the Fourier result by at most {:.3e} (absolute, m or rad), {:.3e} relative to each DOF's max |x|",
                v.steps, v.max_abs_difference, v.max_rel_difference
            );
            Some(v)
        }
        Err(e) => {
            eprintln!("verify: not available: {e}");
            None
        }
    }
}

fn run(args: &[String]) -> Result<String, Failure> {
    let Some(cmd) = args.first() else {
        return Err(Failure::Usage("no command given".into()));
    };
    let rest = &args[1..];
    let mut out = String::new();
    match cmd.as_str() {
        "presets" => {
            parse_flags(rest, &[])?;
            for n in presets::names() {
                let _ = writeln!(out, "{n}");
            }
        }
        "preset" => {
            let name = rest
                .first()
                .ok_or_else(|| Failure::Usage("`preset` needs a NAME".into()))?;
            parse_flags(&rest[1..], &[])?;
            let json = presets::get(name).ok_or_else(|| {
                Failure::Case(format!(
                    "error: no built-in case `{name}`; `plinth presets` lists them: {}",
                    presets::names().join(", ")
                ))
            })?;
            out.push_str(json);
            if !json.ends_with('\n') {
                out.push('\n');
            }
        }
        "solve" | "amplitudes" | "report" | "sweep" => {
            let path = rest
                .first()
                .ok_or_else(|| Failure::Usage(format!("`{cmd}` needs a CASE.json")))?;
            let mut allowed: Vec<&str> = match cmd.as_str() {
                "solve" => vec!["--points", "--verify"],
                "sweep" => vec!["--param", "--values"],
                _ => vec!["--verify"],
            };
            allowed.extend(SOLVER_FLAGS);
            let flags = parse_flags(&rest[1..], &allowed)?;
            let text = read_case_text(path)?;
            if cmd == "sweep" {
                return run_sweep(&text, &flags);
            }
            let case = parse(&text)?;
            let model = assembled(&validated(&case)?)?;
            let assembled = &model.assembled;
            let mut opts = AnalysisOptions::full();
            flags.apply(&mut opts);
            opts.time_history_points =
                (cmd == "solve").then_some(flags.points.unwrap_or(DEFAULT_POINTS));
            let analysis = analyze_assembled(assembled, &opts)?;
            for w in &analysis.warnings {
                eprintln!("warning: {w}");
            }
            let verification = if flags.verify {
                run_verify(assembled, &analysis, opts.steady_state.max_table_harmonics)
            } else {
                None
            };
            match cmd.as_str() {
                "solve" => {
                    let th = analysis
                        .time_history
                        .as_ref()
                        .ok_or_else(|| Failure::Case("error: no time history".into()))?;
                    let _ = write!(out, "t");
                    for n in &th.dof_names {
                        let _ = write!(out, ",{}", csv_field(n));
                    }
                    out.push('\n');
                    for (j, t) in th.t_s.iter().enumerate() {
                        out.push_str(&num(*t));
                        for series in &th.values {
                            out.push(',');
                            out.push_str(&num(series[j]));
                        }
                        out.push('\n');
                    }
                }
                "amplitudes" => {
                    out.push_str("dof,mean,min,max,max_abs,half_peak_to_peak,rms\n");
                    for a in analysis.amplitudes.iter().flatten() {
                        out.push_str(&amplitude_row(a));
                        out.push('\n');
                    }
                }
                _ => {
                    // The CLI always states the full analysis' accuracy for the harmonics needed.
                    let accuracy = AnalysisOptions::full().harmonics_accuracy.unwrap_or(0.0);
                    let r = report(&case, &model, &analysis, accuracy, verification.as_ref());
                    // Through a JSON value: its keys come out sorted.
                    out = serde_json::to_value(&r)
                        .and_then(|v| serde_json::to_string_pretty(&v))
                        .map_err(|e| {
                            Failure::Case(format!("error: cannot write the report: {e}"))
                        })?;
                    out.push('\n');
                }
            }
        }
        "help" | "--help" | "-h" => {
            out.push_str(USAGE);
            out.push('\n');
        }
        "--version" | "version" => {
            let _ = writeln!(out, "plinth {}", env!("CARGO_PKG_VERSION"));
        }
        other => return Err(Failure::Usage(format!("unknown command `{other}`"))),
    }
    Ok(out)
}

fn run_sweep(text: &str, flags: &Flags) -> Result<String, Failure> {
    let param = flags
        .param
        .as_deref()
        .ok_or_else(|| Failure::Usage("`sweep` needs --param PATH".into()))?;
    let values = flags
        .values
        .as_ref()
        .ok_or_else(|| Failure::Usage("`sweep` needs --values V1,V2,...".into()))?;
    let base: Value = serde_json::from_str(text).map_err(|e| {
        Failure::Case(format!(
            "error: line {} column {}: {e}",
            e.line(),
            e.column()
        ))
    })?;
    // Parse the unmodified case first, so its own problems are reported as such.
    parse(text)?;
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
            Failure::Case(format!("{m}\n(with {param} = {x})"))
        })?;
        for w in &analysis.warnings {
            if warned.insert(w.to_string()) {
                eprintln!("warning ({param} = {x}): {w}");
            }
        }
        for a in analysis.amplitudes.iter().flatten() {
            let _ = writeln!(out, "{},{}", num(x), amplitude_row(a));
        }
    }
    Ok(out)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(out) => {
            let mut stdout = std::io::stdout().lock();
            match stdout
                .write_all(out.as_bytes())
                .and_then(|_| stdout.flush())
            {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("error: cannot write the output: {e}");
                    ExitCode::from(1)
                }
            }
        }
        Err(Failure::Usage(m)) => {
            eprintln!("error: {m}\n{USAGE}");
            ExitCode::from(2)
        }
        Err(Failure::Case(m)) => {
            eprintln!("{m}");
            ExitCode::from(1)
        }
    }
}
