//! One call from a case to every result: matrices, stability, modes, warnings, steady state, amplitudes, points.
//!
//! The pipeline of the crate doc: [`Case::assemble`] → stability and undamped modes
//! ([`crate::stability`]) → load spectrum ([`crate::fourier`]) → one solve per distinct harmonic
//! ([`crate::steady_state`]) → amplitudes and the response at the case's points (seed Eq. 1).
//! Everything optional can be skipped for fast parameter sweeps.

use crate::assemble::check_system;
use crate::case::Case;
use crate::error::SolveError;
use crate::fourier::{
    harmonics_needed as fourier_harmonics_needed, selected_load_spectrum, table_spectrum,
    LoadSpectrum,
};
use crate::load::{LoadSelection, TimeLaw};
use crate::range::{scale_in_range, OutOfRange, Quantity};
use crate::rigid::RIGID_DOF_NAMES;
use crate::signal::AmplitudeStats;
use crate::stability::{stability, undamped_modes, Mode, Modes, Stability, StabilityError};
use crate::steady_state::{
    solve_spectrum, SteadyState, SteadyStateOptions, Stiffness, TimeHistory,
};
use crate::system::{Assembled, LinearSystem};
use crate::warning::Warning;

/// What to compute. There is no `Default`: [`AnalysisOptions::full`] and
/// [`AnalysisOptions::sweep`] give documented sets.
#[derive(Clone, Debug, PartialEq)]
pub struct AnalysisOptions {
    /// Options of the steady-state solve.
    pub steady_state: SteadyStateOptions,
    /// Compute first-order eigenvalues, undamped modes and resonance warnings.
    pub eigen: bool,
    /// Warn when a load harmonic that does work on a mode (its load is not orthogonal to the mode
    /// shape) lies within this relative band of that mode's undamped natural frequency
    /// (dimensionless; 0.2 is ±20 %).
    pub resonance_band: f64,
    /// Ignore load harmonics whose largest load component is below this fraction of the largest
    /// harmonic load component in the resonance warnings (dimensionless; 0 keeps all).
    pub resonance_min_load_fraction: f64,
    /// Compute the amplitude statistics of every DOF and point.
    pub amplitudes: bool,
    /// Sample a time history of the DOFs on this many points over the period.
    pub time_history_points: Option<usize>,
    /// Compute the response at the case's output points.
    pub points: bool,
    /// Report how many harmonics reach this relative accuracy of the amplitudes (per DOF) and of
    /// each load table (dimensionless; `None` skips it).
    pub harmonics_accuracy: Option<f64>,
    /// Which of the case's loads act ([`LoadSelection::All`] but in a speed sweep's parts).
    pub loads: LoadSelection,
}

impl AnalysisOptions {
    /// Everything: standard steady state, eigen-analysis, ±20 % resonance band (all harmonics
    /// above 1e-3 of the largest load), amplitudes, points, a 1024-point time history, and the
    /// harmonics needed for 1e-3 accuracy.
    pub fn full() -> Self {
        Self {
            steady_state: SteadyStateOptions::standard(),
            eigen: true,
            resonance_band: 0.2,
            resonance_min_load_fraction: 1e-3,
            amplitudes: true,
            time_history_points: Some(1024),
            points: true,
            harmonics_accuracy: Some(1e-3),
            loads: LoadSelection::All,
        }
    }

    /// For parameter sweeps: amplitudes of the DOFs and points (no eigen-analysis, no time
    /// history, no conditioning estimate). Each output point costs about as much as the DOFs'
    /// own amplitudes; [`AnalysisOptions::sweep_dofs_only`] skips them.
    pub fn sweep() -> Self {
        let mut steady_state = SteadyStateOptions::standard();
        steady_state.check_conditioning = false;
        Self {
            steady_state,
            eigen: false,
            resonance_band: 0.2,
            resonance_min_load_fraction: 1e-3,
            amplitudes: true,
            time_history_points: None,
            points: true,
            harmonics_accuracy: None,
            loads: LoadSelection::All,
        }
    }

    /// [`AnalysisOptions::sweep`] without the output points: the cheapest useful analysis.
    pub fn sweep_dofs_only() -> Self {
        Self {
            points: false,
            ..Self::sweep()
        }
    }
}

/// The response at one output point.
#[derive(Clone, Debug, PartialEq)]
pub struct PointResult {
    /// Point name.
    pub name: String,
    /// Position relative to the reference point (m).
    pub position_m: [f64; 3],
    /// Its steady state (rows named `p`, `q`, `r`, `theta_x`, `theta_y`, `theta_z` for 6 rows).
    pub steady_state: SteadyState,
    /// Its amplitude statistics, when requested.
    pub amplitudes: Option<Vec<AmplitudeStats>>,
}

/// Everything the analysis produced.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// M, C, K and DOF names at the reference point (at the reference frequency for
    /// frequency-dependent supports).
    pub system: LinearSystem,
    /// First-order stability, when requested and M is invertible.
    pub stability: Option<Stability>,
    /// Undamped modes, when requested and defined (M, K symmetric, M positive definite).
    pub modes: Option<Vec<Mode>>,
    /// The steady state of the DOFs.
    pub steady_state: SteadyState,
    /// Amplitude statistics per DOF, when requested.
    pub amplitudes: Option<Vec<AmplitudeStats>>,
    /// Time history of the DOFs, when requested.
    pub time_history: Option<TimeHistory>,
    /// Response at the case's points, when requested.
    pub points: Vec<PointResult>,
    /// Per DOF, the number of lowest harmonics that reach `harmonics_accuracy` of the amplitudes
    /// ([`SteadyState::harmonics_needed`]), when requested.
    pub harmonics_needed: Option<Vec<usize>>,
    /// The load tables and their harmonic content, when `harmonics_accuracy` is set.
    pub load_tables: Vec<TableSummary>,
    /// Warnings (their `Display` is for people).
    pub warnings: Vec<Warning>,
}

/// The harmonic content of one load table.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct TableSummary {
    /// The load component's name.
    pub load: String,
    /// Period of the table (s).
    pub period_s: f64,
    /// Samples per period (after removing any closing row).
    pub samples: usize,
    /// Harmonics the table supports, ⌊N/2⌋.
    pub harmonics_supported: usize,
    /// Harmonics used in the solve (after any truncation).
    pub harmonics_used: usize,
    /// Harmonics needed so that the dropped ones change the load by at most the requested
    /// accuracy times its largest sample ([`crate::fourier::harmonics_needed`]).
    pub harmonics_needed: usize,
}

impl Analysis {
    /// Whether free vibrations decay (`None` when not computed).
    pub fn stable(&self) -> Option<bool> {
        self.stability.as_ref().map(Stability::is_stable)
    }
}

/// Whether a harmonic load does work on a mode: `|φᵀF| > 1e-8 ‖φ‖ ‖F‖`. The test is meant to
/// tell "orthogonal" (a load on `p` and a pure rocking mode of a symmetric block, where the
/// projection is round-off, ~1e-16 of the norms) from "excited"; 1e-8 sits far from both.
fn excites(shape: &[f64], force: &nalgebra::DVector<num_complex::Complex64>) -> bool {
    let proj: num_complex::Complex64 = shape.iter().zip(force.iter()).map(|(p, f)| f * *p).sum();
    let norm_phi = shape.iter().map(|p| p * p).sum::<f64>().sqrt();
    proj.norm() > 1e-8 * norm_phi * force.norm()
}

/// Analyse a case: assemble it, then [`analyze_assembled`].
pub fn analyze(case: &Case, options: &AnalysisOptions) -> Result<Analysis, SolveError> {
    let assembled = case.assemble().map_err(SolveError::Invalid)?;
    analyze_assembled(&assembled, options)
}

/// Names of the rows of a point's output map.
fn point_row_names(rows: usize) -> Vec<String> {
    if rows == RIGID_DOF_NAMES.len() {
        RIGID_DOF_NAMES.iter().map(|s| s.to_string()).collect()
    } else {
        (1..=rows).map(|i| format!("row{i}")).collect()
    }
}

/// Analyse an assembled problem.
pub fn analyze_assembled(
    assembled: &Assembled,
    options: &AnalysisOptions,
) -> Result<Analysis, SolveError> {
    let spectrum = selected_load_spectrum(
        &assembled.loads,
        options.loads,
        assembled.system.n_dof(),
        options.steady_state.max_table_harmonics,
        options.steady_state.merge_rel_tol,
    )
    .map_err(|e| match e {
        SolveError::OutOfRange(r) => SolveError::OutOfRange(r.named(&assembled.inputs)),
        other => other,
    })?;
    let z = match &assembled.frequency_dependent {
        Some(d) => Stiffness::Dynamic(d.as_ref()),
        None => Stiffness::Linear(&assembled.system),
    };
    analyze_spectrum(assembled, &assembled.system, z, &spectrum, options)
}

/// [`analyze_assembled`] with the load spectrum already computed and the supports given apart:
/// `system` (M, C, K) and `z` (its dynamic stiffness) stand in for `assembled`'s, whose loads and
/// points are used. A sweep over the soil G computes the spectrum once: G does not move the loads.
pub(crate) fn analyze_spectrum(
    assembled: &Assembled,
    system: &LinearSystem,
    z: Stiffness<'_>,
    spectrum: &LoadSpectrum,
    options: &AnalysisOptions,
) -> Result<Analysis, SolveError> {
    // Inputs are named only for the case's own matrices: a sweep's shortcut solves other ones,
    // and re-solves a point out of range the plain way, which names its fields.
    let own = std::ptr::eq(system, &assembled.system);
    let name =
        |e: OutOfRange| SolveError::OutOfRange(if own { e.named(&assembled.inputs) } else { e });
    // The eigen-solvers and the SVD of a singular K do not terminate on non-finite matrices:
    // checked before any of them runs (crate::range).
    check_system(system).map_err(name)?;
    analyze_checked(assembled, system, z, spectrum, options).map_err(|e| match e {
        SolveError::OutOfRange(r) => name(r),
        other => other,
    })
}

/// Whether every statistic is finite and in range.
fn stats_in_range(stats: &[AmplitudeStats]) -> bool {
    stats.iter().all(|s| {
        scale_in_range([s.mean, s.min, s.max, s.max_abs, s.half_peak_to_peak, s.rms])
            && s.t_min_s.is_finite()
            && s.t_max_s.is_finite()
    })
}

/// Whether a steady state's static part and harmonics are finite and in range.
fn steady_in_range(s: &SteadyState) -> bool {
    scale_in_range(s.static_response.iter())
        && s.harmonics
            .iter()
            .all(|h| scale_in_range(h.response.iter().flat_map(|c| [c.re, c.im])))
}

/// [`analyze_spectrum`] once the matrices are known to be in range; every result is checked
/// before it is returned.
fn analyze_checked(
    assembled: &Assembled,
    system: &LinearSystem,
    z: Stiffness<'_>,
    spectrum: &LoadSpectrum,
    options: &AnalysisOptions,
) -> Result<Analysis, SolveError> {
    let mut warnings = assembled.case_warnings.clone();
    let (stab, modes) = if options.eigen {
        let stab = match stability(system) {
            Ok(s) => {
                if !s.is_stable() {
                    warnings.push(Warning::Unstable {
                        description: s.describe(),
                    });
                }
                Some(s)
            }
            Err(StabilityError::SingularMass) => {
                warnings.push(Warning::SingularMass);
                None
            }
            Err(StabilityError::NoConvergence) => {
                warnings.push(Warning::StabilityNotConverged);
                None
            }
        };
        let modes = match undamped_modes(system) {
            Modes::Found {
                modes,
                non_positive,
            } => {
                if non_positive > 0 {
                    warnings.push(Warning::NonPositiveModes {
                        count: non_positive,
                    });
                }
                Some(modes)
            }
            Modes::NotSymmetric => None,
            Modes::MassNotPositiveDefinite => {
                warnings.push(Warning::MassNotPositiveDefinite);
                None
            }
        };
        if let Some(modes) = &modes {
            let largest = spectrum
                .harmonics
                .iter()
                .flat_map(|h| h.force.iter().map(|f| f.norm()))
                .fold(0.0, f64::max);
            for mode in modes {
                let near: Vec<f64> = spectrum
                    .harmonics
                    .iter()
                    .filter(|h| {
                        (h.omega_rad_s / mode.omega_rad_s - 1.0).abs() <= options.resonance_band
                            && h.force.iter().map(|f| f.norm()).fold(0.0, f64::max)
                                >= options.resonance_min_load_fraction * largest
                            && excites(&mode.shape, &h.force)
                    })
                    .map(|h| h.omega_rad_s)
                    .collect();
                if let Some(closest) = near.iter().copied().min_by(|a, b| {
                    (a / mode.omega_rad_s - 1.0)
                        .abs()
                        .total_cmp(&(b / mode.omega_rad_s - 1.0).abs())
                }) {
                    warnings.push(Warning::Resonance {
                        harmonics: near.len(),
                        band: options.resonance_band,
                        mode_freq_hz: mode.freq_hz,
                        dominant_dof: mode.dominant_dof.clone(),
                        closest_omega_rad_s: closest,
                        mode_omega_rad_s: mode.omega_rad_s,
                    });
                }
            }
        }
        (stab, modes)
    } else {
        (None, None)
    };

    let steady = solve_spectrum(z, &system.dof_names, spectrum, &options.steady_state)?;
    warnings.extend(steady.warnings.iter().cloned());

    let amplitudes = options.amplitudes.then(|| steady.amplitudes());
    if amplitudes.as_deref().is_some_and(|a| !stats_in_range(a)) {
        return Err(OutOfRange::new(Quantity::Amplitudes).into());
    }
    let time_history = options.time_history_points.map(|p| steady.time_history(p));
    if let Some(th) = &time_history {
        if !th.values.iter().all(|v| scale_in_range(v.iter())) || !scale_in_range(th.t_s.iter()) {
            return Err(OutOfRange::new(Quantity::TimeHistory).into());
        }
    }
    let harmonics_needed = match (options.harmonics_accuracy, &amplitudes) {
        (Some(acc), Some(stats)) => Some(steady.harmonics_needed(acc, stats)),
        _ => None,
    };
    let mut load_tables = Vec::new();
    if let Some(acc) = options.harmonics_accuracy {
        for load in &assembled.loads {
            if let TimeLaw::Table(t) = &load.law {
                let spec = table_spectrum(t);
                let supported = spec.coefficients.len();
                load_tables.push(TableSummary {
                    load: load.name.clone(),
                    period_s: t.period_s,
                    samples: t.samples.len(),
                    harmonics_supported: supported,
                    harmonics_used: options
                        .steady_state
                        .max_table_harmonics
                        .map_or(supported, |m| m.min(supported)),
                    harmonics_needed: fourier_harmonics_needed(&spec, &t.samples, acc),
                });
            }
        }
    }
    let mut points = Vec::new();
    let point_harmonics = assembled
        .points
        .len()
        .saturating_mul(steady.harmonics.len());
    if options.points && point_harmonics > crate::limits::MAX_POINT_HARMONICS {
        return Err(SolveError::Invalid(vec![crate::error::InputProblem::new(
            "points",
            format!(
                "{} output points (built-in ones included) at {} load harmonics would store too much (points × harmonics may be at most {}); give fewer points or keep fewer table harmonics",
                assembled.points.len(),
                steady.harmonics.len(),
                crate::limits::MAX_POINT_HARMONICS
            ),
        )]));
    }
    if options.points {
        for p in &assembled.points {
            let mapped = steady.map(&p.map, point_row_names(p.map.nrows()))?;
            // A point's rotations are the C.G.'s: their statistics are not computed again.
            let amps = amplitudes
                .as_deref()
                .map(|known| mapped.amplitudes_reusing(&steady, known));
            if !steady_in_range(&mapped) || amps.as_deref().is_some_and(|a| !stats_in_range(a)) {
                return Err(OutOfRange::new(Quantity::PointResponse).into());
            }
            points.push(PointResult {
                name: p.name.clone(),
                position_m: p.position_m,
                steady_state: mapped,
                amplitudes: amps,
            });
        }
    }
    Ok(Analysis {
        system: system.clone(),
        stability: stab,
        modes,
        steady_state: steady,
        amplitudes,
        time_history,
        points,
        harmonics_needed,
        load_tables,
        warnings,
    })
}
