//! Sweeps: one analysis per value of any numeric field of a case, with exact shortcuts for the soil G.
//!
//! The plain path sets the field in the case's JSON document, then parses, validates, assembles
//! and analyses the case as a user editing it would: each point is exactly `plinth amplitudes` of
//! the edited case. For the soil shear modulus `soil.shear_modulus` two shortcuts, both exact
//! algebra on the same model (tested against the plain path):
//! * a block on soil is assembled once and scaled: every spring of seed Table A1.1 is
//!   proportional to G and every dashpot `D·2√(k m)` to √G (the mass ratios, and so the damping
//!   ratios D, do not involve G), so `K(G) = K(G₀)·G/G₀` and `C(G) = C(G₀)·√(G/G₀)`;
//! * a block on piles is validated and assembled once; per G only the pile group (Novak's
//!   constants depend on `E_p/G`) and the soil under the base (scaled as above) are redone.
//!
//! Both hold for the seed's Richart–Lysmer soil only: Gazetas' coefficients depend on
//! `a0 = ωB/V_s`, so on G, and a case on that soil (under a block, or under a pile cap that
//! counts it) takes the plain path.
//!
//! Neither moves the loads, so their spectrum is computed once. A value the shortcut cannot take
//! (G ≤ 0, piles whose constants fail) goes the plain way, which names the problem.

use crate::analysis::{analyze_assembled, analyze_spectrum, Analysis, AnalysisOptions};
use crate::assemble::{
    assemble_case, assembled_from_value, AssembledCase, Foundation, PileModel, PiledBlock,
};
use crate::case::path::{self, SyntaxError};
use crate::error::{InputProblem, SolveError};
use crate::fourier::selected_load_spectrum;
use crate::free_phase::{motions_at_worst_phase, motions_of, PlaceMotion};
use crate::piles::{PileGroup, PileSoilProperties};
use crate::steady_state::Stiffness;
use crate::system::{Assembled, LinearSystem};
use crate::warning::Warning;
use serde_json::Value;

/// The field the shortcuts know: the soil's shear modulus G (Pa).
pub const SHEAR_MODULUS_PATH: &str = "soil.shear_modulus";

/// How to sweep. No `Default`: the caller decides.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepOptions {
    /// What each point computes.
    pub analysis: AnalysisOptions,
    /// Take the exact shortcuts for `soil.shear_modulus` (results equal the plain path's to
    /// round-off, about 1e-10 relative); `false` solves every point as its own case (what the CLI
    /// does, so that each line equals `plinth amplitudes` of the edited case bit for bit).
    pub shortcuts: bool,
}

/// Why a point of the sweep has no result.
#[derive(Clone, Debug, PartialEq)]
pub enum PointFailure {
    /// The case with this value is not valid (every problem, each naming its field).
    Invalid(Vec<InputProblem>),
    /// It is valid but cannot be solved.
    Solve(SolveError),
}

/// One point of a sweep.
#[derive(Clone, Debug)]
pub struct SweepPoint {
    /// The swept field's value (SI).
    pub value: f64,
    /// The analysis at that value, or why there is none.
    pub outcome: Result<Analysis, PointFailure>,
}

/// Why a sweep could not start: the path does not name a number of the case.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PathError {
    /// No path was given.
    Empty,
    /// The path is not of the dotted form (`soil.shear_modulus`, `stiffness[0][1]`).
    Malformed(SyntaxError),
    /// The case has no field there.
    Missing {
        /// The whole path asked for.
        path: String,
        /// Its part up to the first step the case does not have.
        missing: String,
    },
    /// The field is there but is not a number.
    NotANumber {
        /// The path.
        path: String,
        /// What the case holds there, in words (`string "x"`, `map`).
        found: String,
    },
}

impl std::fmt::Display for PathError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PathError::Empty => write!(f, "needs a path"),
            PathError::Malformed(e) => write!(f, "{e}"),
            PathError::Missing { path, missing } => {
                write!(f, "{path}: the case has no field `{missing}`")
            }
            PathError::NotANumber { path, found } => write!(
                f,
                "{path}: is not a number in this case (it is {found}), so it cannot be swept"
            ),
        }
    }
}

/// Analyse the case of document `doc` at each of `values` of the number at `path`, everything
/// else as given. `assembled` is `doc`'s case assembled, when it is valid as given: the shortcuts
/// start from it (a case invalid as given may be valid at the swept values, the plain way).
pub fn sweep(
    doc: &Value,
    assembled: Option<&AssembledCase>,
    path: &str,
    values: &[f64],
    options: &SweepOptions,
) -> Result<Vec<SweepPoint>, PathError> {
    let at_doc = number_at(doc, path)?;
    let plain = |value: f64| SweepPoint {
        value,
        outcome: plain_point(doc, path, json_number(path, value), &options.analysis),
    };
    let Some(first) = assembled.filter(|_| options.shortcuts && path == SHEAR_MODULUS_PATH) else {
        return Ok(values.iter().map(|&v| plain(v)).collect());
    };
    let Ok(spectrum) = selected_load_spectrum(
        &first.assembled.loads,
        options.analysis.loads,
        first.assembled.system.n_dof(),
        options.analysis.steady_state.max_table_harmonics,
        options.analysis.steady_state.merge_rel_tol,
    ) else {
        return Ok(values.iter().map(|&v| plain(v)).collect());
    };
    // The soil G the case was assembled at (validated positive).
    let g0 = at_doc;
    let analyse = |system: &LinearSystem, z: Stiffness<'_>| {
        analyze_spectrum(&first.assembled, system, z, &spectrum, &options.analysis)
            .map_err(PointFailure::Solve)
    };
    let mut scaled = first.assembled.system.clone();
    Ok(values
        .iter()
        .map(|&g| {
            if !(g.is_finite() && g > 0.0) {
                return plain(g);
            }
            let outcome = match &first.foundation {
                // The other models' coefficients depend on a0 = ωB/V_s, so on G, and the
                // material dashpot 2Dk/ω is ∝ G, not √G: no scaling shortcut.
                Foundation::Block(b) if !b.scales_with_g() => return plain(g),
                Foundation::Piles(p) if p.base_soil && !p.block.scales_with_g() => return plain(g),
                Foundation::Block(_) => {
                    let base = &first.assembled.system;
                    scaled.stiffness = &base.stiffness * (g / g0);
                    scaled.damping = &base.damping * (g / g0).sqrt();
                    analyse(&scaled, Stiffness::Linear(&scaled))
                }
                Foundation::Piles(piled) => match pile_model_at(first, piled, g0, g) {
                    Some(model) => {
                        let z = match &model.frequency_dependent {
                            Some(dynamic) => Stiffness::Dynamic(dynamic),
                            None => Stiffness::Linear(&model.system),
                        };
                        analyse(&model.system, z)
                    }
                    None => return plain(g),
                },
                Foundation::General => return plain(g),
            };
            if matches!(outcome, Err(PointFailure::Solve(SolveError::OutOfRange(_)))) {
                return plain(g); // the plain way names the input out of range
            }
            SweepPoint { value: g, outcome }
        })
        .collect())
}

/// The response at one speed of [`speed_sweep`].
#[derive(Clone, Debug)]
pub struct SpeedResponse {
    /// The motion at the C.G., then at every output point (with [`AnalysisOptions::points`]).
    pub places: Vec<PlaceMotion>,
    /// Whether the swept machine's loads and the others' were solved apart and added at their
    /// worst relative phase ([`crate::free_phase`]); `false`: one analysis of every load.
    pub free_phase: bool,
    /// The analyses' warnings (the swept machine's part's first).
    pub warnings: Vec<Warning>,
}

/// One speed of [`speed_sweep`].
#[derive(Clone, Debug)]
pub struct SpeedSweepPoint {
    /// The machine's speed (rpm).
    pub value: f64,
    /// The response there, or why there is none.
    pub outcome: Result<SpeedResponse, PointFailure>,
}

/// [`sweep`] of the speed of machine `machine` (an index into the case's `machines`) of the
/// case of document `doc`, at `speeds_rpm`: the document read once, each speed set in the case,
/// which is then validated and assembled as a user editing it would. Where loads of the swept
/// machine and other loads both act, the two are solved apart on that assembly and added at their worst relative
/// phase (the machines are not synchronised: [`crate::free_phase`], docs/theory.md §15.4);
/// otherwise each speed is one analysis, as the plain sweep's.
pub fn speed_sweep(
    doc: &Value,
    machine: usize,
    speeds_rpm: &[f64],
    options: &AnalysisOptions,
) -> Result<Vec<SpeedSweepPoint>, PathError> {
    let path = crate::speed::machine_path(machine);
    number_at(doc, &path)?;
    // The document read once: each speed set in the case, which is then validated and assembled
    // (the same case as the document read again with the speed in it). The speed is a number
    // (above), and reading takes any number, so a document that cannot be read fails the same
    // way at every speed.
    let mut read = crate::case::case_from_value(doc);
    let mut point = |speed: f64| -> Result<SpeedResponse, PointFailure> {
        let assembled = match &mut read {
            Ok(case) => {
                if let Some(m) = case.machines_mut().get_mut(machine) {
                    m.speed_rpm = speed;
                }
                assemble_case(case).map_err(PointFailure::Invalid)?
            }
            Err(problem) => return Err(PointFailure::Invalid(vec![problem.clone()])),
        };
        // Each machine's loads (and those of no machine) apart where more than one part acts.
        let Some(parts) = analysed_apart(&assembled.assembled, options).map_err(failure)? else {
            let a = analysed(&assembled, options)?;
            return Ok(SpeedResponse {
                places: motions_of(&a),
                free_phase: false,
                warnings: a.warnings,
            });
        };
        let places = motions_at_worst_phase(&parts);
        let mut warnings = Vec::new();
        for a in parts {
            warnings.extend(a.warnings);
        }
        Ok(SpeedResponse {
            places,
            free_phase: true,
            warnings,
        })
    };
    let mut points = Vec::with_capacity(speeds_rpm.len());
    for &value in speeds_rpm {
        points.push(SpeedSweepPoint {
            value,
            outcome: point(value),
        });
    }
    Ok(points)
}

/// A value of [`sweep_values`]: a number, or a name (a choice such as `soil.model`'s).
#[derive(Clone, Debug, PartialEq)]
pub enum SweepValue {
    /// A number (SI).
    Number(f64),
    /// A name, set as a JSON string.
    Text(String),
}

impl SweepValue {
    /// `text` as a finite number where it reads as one, else as a name.
    pub fn parse(text: &str) -> SweepValue {
        match text.trim().parse::<f64>() {
            Ok(x) if x.is_finite() => SweepValue::Number(x),
            _ => SweepValue::Text(text.trim().to_string()),
        }
    }
}

/// One point of [`sweep_values`].
#[derive(Clone, Debug)]
pub struct ValuePoint {
    /// The swept field's value.
    pub value: SweepValue,
    /// The analysis at that value, or why there is none.
    pub outcome: Result<Analysis, PointFailure>,
}

/// [`sweep`] at values that may be names (`soil.model` at `gazetas_1991, …`): every point the
/// plain way, the value set at `path` as a number or a JSON string. A name needs a field of the
/// case or of its format (one left at its default, as `soil.model` often is); a value the field
/// cannot take is that point's problem, in the case format's words (the valid names listed).
pub fn sweep_values(
    doc: &Value,
    path: &str,
    values: &[SweepValue],
    options: &SweepOptions,
) -> Result<Vec<ValuePoint>, PathError> {
    let names = values.iter().any(|v| matches!(v, SweepValue::Text(_)));
    match number_at(doc, path) {
        Err(PathError::Missing { .. } | PathError::NotANumber { .. })
            if names && (path::get(doc, path).is_some() || schema_has(path)) => {}
        Err(e) => return Err(e),
        Ok(_) => {}
    }
    Ok(values
        .iter()
        .map(|v| {
            let json = match v {
                SweepValue::Number(x) => json_number(path, *x),
                SweepValue::Text(t) => Value::from(t.as_str()),
            };
            ValuePoint {
                value: v.clone(),
                outcome: plain_point(doc, path, json, &options.analysis),
            }
        })
        .collect())
}

/// Whether the case format has a field at `path` (list indices as `[]`).
fn schema_has(path: &str) -> bool {
    crate::case::schema::field(path).is_some()
}

/// The pile case assembled as `first` (its piles `piled`, soil G `g0`) with the soil's G set to
/// `g` (Pa): what [`sweep`]'s shortcut solves. `None` where the piles' constants cannot be
/// computed. Public so that tests compare it with assembling the case at `g`.
pub fn pile_model_at(
    first: &AssembledCase,
    piled: &PiledBlock,
    g0: f64,
    g: f64,
) -> Option<PileModel> {
    let ratio = g / g0;
    let group = PileGroup::new(
        piled.group.piles().to_vec(),
        PileSoilProperties {
            shear_modulus_pa: g,
            ..piled.group.soil().clone()
        },
        piled.group.cg_m(),
        piled.group.mode(),
        piled.group.reference_a0(),
    )
    .and_then(|g| g.with_interaction(piled.group.interaction()))
    .ok()?;
    let system = &first.assembled.system;
    Some(PileModel::new(
        &group,
        &system.dof_names,
        &system.mass,
        piled.base_stiffness * ratio,
        piled.base_damping * ratio.sqrt(),
    ))
}

/// One point the plain way: the document with the value set, parsed, validated, assembled and
/// analysed.
fn plain_point(
    doc: &Value,
    path: &str,
    value: Value,
    options: &AnalysisOptions,
) -> Result<Analysis, PointFailure> {
    analysed(&assembled_at(doc, path, value)?, options)
}

/// The case of document `doc` with `value` set at `path`, read, validated and assembled.
fn assembled_at(doc: &Value, path: &str, value: Value) -> Result<AssembledCase, PointFailure> {
    let mut doc = doc.clone();
    path::set(&mut doc, path, value);
    assembled_from_value(&doc).map_err(PointFailure::Invalid)
}

/// The analysis of an assembled case, a failure as a point's.
fn analysed(
    assembled: &AssembledCase,
    options: &AnalysisOptions,
) -> Result<Analysis, PointFailure> {
    analyze_assembled(&assembled.assembled, options).map_err(failure)
}

/// A solve's error as a point's failure.
fn failure(e: SolveError) -> PointFailure {
    match e {
        SolveError::Invalid(p) => PointFailure::Invalid(p),
        other => PointFailure::Solve(other),
    }
}

/// The analyses of the parts of an assembled case whose relative phase is free
/// ([`crate::free_phase::parts`]: each machine's loads, and those of no machine), each alone on
/// the one assembly, in the parts' order; `None` when the loads make one part (the case's
/// response as given is then the only one).
pub fn analysed_apart(
    assembled: &Assembled,
    options: &AnalysisOptions,
) -> Result<Option<Vec<Analysis>>, SolveError> {
    let parts = crate::free_phase::parts(&assembled.loads);
    if parts.len() < 2 {
        return Ok(None);
    }
    let mut out = Vec::with_capacity(parts.len());
    for loads in parts {
        let options = AnalysisOptions {
            loads,
            ..options.clone()
        };
        out.push(analyze_assembled(assembled, &options)?);
    }
    Ok(Some(out))
}

/// `value` as the JSON the field at `path` reads: a whole number as an integer for a count
/// (`piles.grid.rows`, which reads only integers: "expected u32" before), else a float.
pub fn json_number(path: &str, value: f64) -> Value {
    let count = crate::case::schema::field(path)
        .is_some_and(|f| f.quantity() == Some(crate::case::schema::Quantity::Count));
    // Whole numbers up to 2^53 are exact in f64, so the cast keeps the value.
    if count && value.fract() == 0.0 && value.abs() <= 9_007_199_254_740_992.0 {
        Value::from(value as i64)
    } else {
        Value::from(value)
    }
}

/// The number `doc` holds at `path`.
fn number_at(doc: &Value, path: &str) -> Result<f64, PathError> {
    let steps = path::parse_checked(path).map_err(PathError::Malformed)?;
    if steps.is_empty() {
        return Err(PathError::Empty);
    }
    let found = path::find(doc, &steps).map_err(|depth| PathError::Missing {
        path: path.to_string(),
        missing: path::display(&steps[..=depth]),
    })?;
    if let Some(x) = found.as_f64() {
        Ok(x)
    } else {
        Err(PathError::NotANumber {
            path: path.to_string(),
            // In words, as the case reader says what it found (`string "x"`, `map`).
            found: crate::case::read::found(found),
        })
    }
}
