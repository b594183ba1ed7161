//! A sweep answered in stages: a coarse grid first, then the whole uniform grid, then points added near every peak until each peak is resolved.
//!
//! The page shows a sweep while it is being computed (issue 13): the coarse grid (every
//! [`COARSE_STRIDE`]-th value of the uniform grid) draws the curve's shape within a few
//! milliseconds, the uniform grid completes it, and the peaks are then refined where a uniform
//! grid misses them: a resonance whose width is smaller than the grid step shows as one sample
//! well below the true peak. The refinement bisects the two intervals beside every interior local
//! maximum of every curve until the parabola through the maximum and its two neighbours peaks
//! within [`SweepPlan::peak_tolerance`] of the sampled maximum (the sample then is the peak to that
//! tolerance), or the interval is [`SweepPlan::finest_fraction`] of the grid step.
//!
//! Every point is solved by [`crate::sweep::sweep`], the one sweep (with its exact shortcuts), a
//! few points at a time ([`ProgressiveSweep::step`]): the caller decides how much to compute
//! before it looks for newer work, so a sweep can be abandoned between any two points.

use crate::analysis::AnalysisOptions;
use crate::assemble::AssembledCase;
use crate::free_phase::{motions_of, PlaceMotion};
use crate::signal::AmplitudeStats;
use crate::sweep::{speed_sweep, sweep, PathError, SweepOptions};
use serde::{Deserialize, Serialize};
use serde_json::Value;

/// The coarse stage solves every this-many-th value of the uniform grid.
pub const COARSE_STRIDE: usize = 4;

/// Where a progressive sweep is (in the order of the stages).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Stage {
    /// Solving the coarse grid.
    Coarse,
    /// Solving the rest of the uniform grid.
    Uniform,
    /// Adding points near the peaks.
    Peaks,
    /// Every planned point is solved.
    Done,
}

impl Stage {
    /// The stage in words, for the page's status ("coarse grid").
    pub fn label(self) -> &'static str {
        match self {
            Stage::Coarse => "coarse grid",
            Stage::Uniform => "uniform grid",
            Stage::Peaks => "refining the peaks",
            Stage::Done => "complete",
        }
    }
}

/// The grid of a progressive sweep. No `Default`: the caller decides.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepPlan {
    /// First and last value swept (SI), `first < last`.
    pub range: (f64, f64),
    /// Values of the uniform grid over `range`, ends included (≥ 2).
    pub uniform_points: usize,
    /// A peak is resolved when the parabola through it and its neighbours peaks within this
    /// fraction of the sampled maximum.
    pub peak_tolerance: f64,
    /// Refinement stops at intervals this fraction of the uniform grid's step.
    pub finest_fraction: f64,
    /// At most this many points added near the peaks, in all.
    pub max_peak_points: usize,
    /// Also the amplitudes and the velocity at the C.G. and at every output point of each value
    /// ([`SweptPoint::places`]; the speed sweep's, issue 15).
    pub places: bool,
}

impl SweepPlan {
    /// The page's plan: 101 values (100 steps, the seed's figures' resolution and more), peaks
    /// resolved to 0.2 % (under a pixel of a 400-pixel-high chart), intervals down to 1/256 of
    /// the step (eight bisections), at most 120 points added.
    pub fn page(range: (f64, f64)) -> Self {
        Self {
            range,
            uniform_points: 101,
            peak_tolerance: 2e-3,
            finest_fraction: 1.0 / 256.0,
            max_peak_points: 120,
            places: false,
        }
    }

    /// The uniform grid's values, the range's ends included (before any peak's refinement).
    pub fn uniform_grid(&self) -> Vec<f64> {
        (0..self.uniform_points.max(2))
            .map(|i| self.uniform(i))
            .collect()
    }

    /// The `i`-th value of the uniform grid.
    fn uniform(&self, i: usize) -> f64 {
        let (a, b) = self.range;
        let n = self.uniform_points.max(2) - 1;
        if i == n {
            b
        } else {
            a + (b - a) * i as f64 / n as f64
        }
    }

    fn step(&self) -> f64 {
        (self.range.1 - self.range.0) / (self.uniform_points.max(2) - 1) as f64
    }
}

/// One solved point: the value and the DOFs' amplitude statistics there.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweptPoint {
    /// The swept field's value (SI).
    pub value: f64,
    /// Amplitude statistics of each DOF.
    pub amplitudes: Vec<AmplitudeStats>,
    /// With [`SweepPlan::places`]: the C.G., then every output point in the case's order (else
    /// empty).
    pub places: Vec<PlaceAmplitudes>,
}

/// The amplitudes of one place at one value: per DOF (the C.G.'s, or a point's rows `p` …
/// `theta_z`), in order.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlaceAmplitudes {
    /// Half the peak-to-peak displacement (m or rad).
    pub half_peak_to_peak: Vec<f64>,
    /// The largest |displacement| (m or rad), static part included.
    pub max_abs: Vec<f64>,
    /// The largest |velocity| (m/s or rad/s).
    pub velocity_max_abs: Vec<f64>,
}

impl PlaceAmplitudes {
    /// The amplitudes of the motion `m`.
    pub fn of(m: &PlaceMotion) -> Self {
        Self {
            half_peak_to_peak: m.displacement.iter().map(|a| a.half_peak_to_peak).collect(),
            max_abs: m.displacement.iter().map(|a| a.max_abs).collect(),
            velocity_max_abs: m.velocity.iter().map(|a| a.max_abs).collect(),
        }
    }
}

/// A sweep computed a few points at a time, stage after stage.
pub struct ProgressiveSweep {
    doc: Value,
    assembled: Option<AssembledCase>,
    path: String,
    /// The machine whose speed is swept (`path` is its `speed_rpm`): the speed sweep's points.
    machine: Option<usize>,
    options: SweepOptions,
    plan: SweepPlan,
    stage: Stage,
    /// Values of the current stage still to solve (solved from the end).
    queue: Vec<f64>,
    /// Points solved so far, sorted by value (points that cannot be solved are left out).
    points: Vec<SweptPoint>,
    /// Values solved so far, solvable or not.
    solved: usize,
    /// Points added near the peaks so far.
    peak_points: usize,
}

impl ProgressiveSweep {
    /// Sweep the number at `path` of document `doc` (its case assembled as `assembled` when
    /// valid, for the shortcuts) over `plan`, DOF amplitudes only.
    pub fn new(
        doc: Value,
        assembled: Option<AssembledCase>,
        path: &str,
        plan: SweepPlan,
    ) -> Result<Self, PathError> {
        // The path is checked now, not at the first point.
        sweep(&doc, None, path, &[], &options(plan.places))?;
        let n = plan.uniform_points.max(2);
        let mut queue: Vec<f64> = (0..n)
            .step_by(COARSE_STRIDE)
            .map(|i| plan.uniform(i))
            .collect();
        if !(n - 1).is_multiple_of(COARSE_STRIDE) {
            queue.push(plan.uniform(n - 1));
        }
        queue.reverse();
        Ok(Self {
            doc,
            assembled,
            path: path.to_string(),
            machine: crate::speed::machine_of_path(path),
            options: options(plan.places),
            plan,
            stage: Stage::Coarse,
            queue,
            points: Vec::new(),
            solved: 0,
            peak_points: 0,
        })
    }

    /// Solve at most `max_points` more values. Returns the stage that this call completed, if
    /// one did (the caller shows the sweep then), after which [`Self::stage`] is the next one.
    pub fn step(&mut self, max_points: usize) -> Option<Stage> {
        let take = max_points.min(self.queue.len());
        let values: Vec<f64> = self.queue.split_off(self.queue.len() - take);
        if !values.is_empty() {
            for point in self.solve(&values) {
                self.insert(point);
            }
            self.solved += values.len();
        }
        if !self.queue.is_empty() || self.stage == Stage::Done {
            return None;
        }
        let finished = self.stage;
        self.stage = self.next_stage();
        Some(finished)
    }

    /// The points of `values` that can be solved: a machine's speed through the speed sweep
    /// (its loads and the others' at their worst relative phase), any other field through the
    /// one sweep.
    fn solve(&self, values: &[f64]) -> Vec<SweptPoint> {
        let places = |motions: &[PlaceMotion]| -> Vec<PlaceAmplitudes> {
            if self.plan.places {
                motions.iter().map(PlaceAmplitudes::of).collect()
            } else {
                Vec::new()
            }
        };
        if let Some(machine) = self.machine {
            let Ok(points) = speed_sweep(&self.doc, machine, values, &self.options.analysis) else {
                return Vec::new();
            };
            return points
                .into_iter()
                .filter_map(|p| {
                    let r = p.outcome.ok()?;
                    Some(SweptPoint {
                        value: p.value,
                        amplitudes: r.places.first()?.displacement.clone(),
                        places: places(&r.places),
                    })
                })
                .collect();
        }
        let Ok(points) = sweep(
            &self.doc,
            self.assembled.as_ref(),
            &self.path,
            values,
            &self.options,
        ) else {
            return Vec::new();
        };
        points
            .into_iter()
            .filter_map(|p| {
                let a = p.outcome.ok()?;
                let motions = if self.plan.places {
                    motions_of(&a)
                } else {
                    Vec::new()
                };
                Some(SweptPoint {
                    value: p.value,
                    amplitudes: a.amplitudes?,
                    places: places(&motions),
                })
            })
            .collect()
    }

    fn insert(&mut self, point: SweptPoint) {
        let at = self.points.partition_point(|p| p.value < point.value);
        self.points.insert(at, point);
    }

    /// Fill the queue for the stage after the current one, and name it.
    fn next_stage(&mut self) -> Stage {
        if self.stage == Stage::Coarse {
            let n = self.plan.uniform_points.max(2);
            self.queue = (0..n)
                .filter(|i| !i.is_multiple_of(COARSE_STRIDE) && *i != n - 1)
                .map(|i| self.plan.uniform(i))
                .rev()
                .collect();
            if !self.queue.is_empty() {
                return Stage::Uniform;
            }
        }
        let room = self.plan.max_peak_points - self.peak_points;
        let mut added = peak_refinements(
            &self.points.iter().map(|p| p.value).collect::<Vec<_>>(),
            &self.curves(),
            self.plan.step() * self.plan.finest_fraction,
            self.plan.peak_tolerance,
        );
        added.truncate(room);
        if added.is_empty() {
            return Stage::Done;
        }
        self.peak_points += added.len();
        added.reverse();
        self.queue = added;
        Stage::Peaks
    }

    /// The curves the peaks are looked for in: each DOF's half peak-to-peak and max |x|.
    fn curves(&self) -> Vec<Vec<f64>> {
        let dofs = self.points.first().map_or(0, |p| p.amplitudes.len());
        (0..dofs)
            .flat_map(|d| {
                [
                    self.points
                        .iter()
                        .map(|p| p.amplitudes.get(d).map_or(0.0, |a| a.half_peak_to_peak))
                        .collect(),
                    self.points
                        .iter()
                        .map(|p| p.amplitudes.get(d).map_or(0.0, |a| a.max_abs))
                        .collect(),
                ]
            })
            .collect()
    }

    /// The stage being computed ([`Stage::Done`] at the end).
    pub fn stage(&self) -> Stage {
        self.stage
    }

    /// The points solved so far, sorted by value.
    pub fn points(&self) -> &[SweptPoint] {
        &self.points
    }

    /// Values solved so far, and values planned so far (the peaks' points are planned one round
    /// at a time, so the second number grows while the peaks are refined).
    pub fn progress(&self) -> (usize, usize) {
        (self.solved, self.solved + self.queue.len())
    }

    /// Solve everything that is left.
    pub fn finish(&mut self) -> &[SweptPoint] {
        while self.stage != Stage::Done {
            self.step(usize::MAX);
        }
        &self.points
    }
}

/// DOF amplitudes only, or with the output points' steady states too (`places`).
fn options(places: bool) -> SweepOptions {
    SweepOptions {
        analysis: AnalysisOptions {
            points: places,
            ..AnalysisOptions::sweep_dofs_only()
        },
        shortcuts: true,
    }
}

/// Values to add so that every interior local maximum of every curve (sampled at the increasing
/// `xs`) is resolved: the midpoints of the two intervals beside each maximum whose three-point
/// parabola peaks more than `tolerance` (relative) above the sample, or is not concave, or whose neighbours are not near its top; intervals narrower than `finest` are not split. Sorted, each value once.
pub fn peak_refinements(xs: &[f64], curves: &[Vec<f64>], finest: f64, tolerance: f64) -> Vec<f64> {
    let mut added = Vec::new();
    for y in curves {
        for i in 1..xs.len().saturating_sub(1) {
            let (y0, y1, y2) = (y[i - 1], y[i], y[i + 1]);
            if !(y1 > y0 && y1 >= y2) || parabola_peak_within(xs, y, i, tolerance) {
                continue;
            }
            for (a, b) in [(xs[i - 1], xs[i]), (xs[i], xs[i + 1])] {
                if b - a > finest {
                    added.push(0.5 * (a + b));
                }
            }
        }
    }
    crate::order::sort_by_f64_key(&mut added, |x| *x);
    added.dedup();
    added
}

/// A parabola describes a peak only near its top: the three samples must be within this fraction
/// of the highest (the quartic term of the peak's Taylor series is then about a tenth of the
/// quadratic one at the neighbours). A sharp resonance sampled coarsely has neighbours far below
/// its top, and a parabola through them can peak close to the sample by accident.
const NEAR_TOP: f64 = 0.1;

/// The samples `i − 1`, `i`, `i + 1` are near the top of a peak ([`NEAR_TOP`]), and the parabola
/// through them is concave with its vertex within `tolerance` (relative) of `y[i]`.
fn parabola_peak_within(xs: &[f64], y: &[f64], i: usize, tolerance: f64) -> bool {
    if y[i - 1].min(y[i + 1]) < (1.0 - NEAR_TOP) * y[i] {
        return false;
    }
    let (x0, x1, x2) = (xs[i - 1], xs[i], xs[i + 1]);
    let (s01, s12) = ((y[i] - y[i - 1]) / (x1 - x0), (y[i + 1] - y[i]) / (x2 - x1));
    // y = y1 + s·(x − x1) + c·(x − x1)², with c the second divided difference.
    let c = (s12 - s01) / (x2 - x0);
    // Not concave (or not a number): no vertex above.
    if c.is_nan() || c >= 0.0 {
        return false;
    }
    let s = s01 + c * (x1 - x0); // the slope at x1
    let rise = -s * s / (4.0 * c); // vertex height above y1
    rise <= tolerance * y[i].abs()
}
