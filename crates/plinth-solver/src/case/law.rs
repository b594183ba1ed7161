//! The JSON form of a scalar time law (constant, harmonic terms, sampled table) shared by all case kinds.
//!
//! A [`LawSpec`] is what an engineer writes; [`LawSpec::to_time_law`] validates it (every problem at
//! once, each naming its dotted field) and converts it into the canonical SI [`TimeLaw`] the solver
//! uses: rad/s, seconds, newtons (or newton-metres).
//!
//! JSON forms (externally tagged, unknown fields rejected):
//!
//! * `{"constant": 75}`: a constant value (N or N·m).
//! * `{"harmonics": [{"omega_rad_s": 10, "cos": 0, "sin": 20}, {"freq_hz": 5, "amplitude": 3, "phase_rad": 0.1}]}`:
//!   each term gives its frequency as exactly one of `omega_rad_s` (rad/s) or `freq_hz` (Hz), and
//!   its size as either `cos`/`sin` (the term is `cos · cos ωt + sin · sin ωt`, a missing one is 0)
//!   or `amplitude`/`phase_rad` (the term is `amplitude · cos(ωt − phase_rad)`: the phase is a
//!   **lag**, so `cos = amplitude · cos(phase_rad)`, `sin = amplitude · sin(phase_rad)` and the
//!   complex amplitude is `amplitude · e^{−i phase_rad}`).
//! * `{"table": {"period_s": 0.06, "values": [...]}}` or
//!   `{"table": {"period_deg": 90, "speed_rpm": 1000, "values": [...]}}`: values sampled uniformly
//!   over one period, the first at `t = 0`. A crank-angle period becomes
//!   `period_s = period_deg / 360 · 60 / speed_rpm` (one revolution is 360° and takes `60/speed_rpm`
//!   s). An optional step (`step_s`, or `step_deg` with a crank-angle period) states the sample
//!   spacing.
//!
//! Each harmonic term and each table accepts `"unit": "SI"` (default: N for forces, N·m for moments) or
//! `"unit": "kgf"` (kgf for forces, kgf·m for moments; 1 kgf = 9.80665 N exactly, the standard
//! acceleration of gravity, CGPM 1901). The seed's engine tables (Appendix 3) are in kgf and kgf·m.
//!
//! **Closing row rule.** Manufacturers' tables often repeat the first value at the end (crank angle
//! 0° … 90° in 5° steps is 19 rows for 18 samples). The rule is:
//!
//! * with a step given, the period must be a whole number `N` of steps (within 1e-9 relative); the
//!   table must then have `N` values, or `N + 1` values whose last equals the first (within 1e-9
//!   relative to the table's largest magnitude), and the closing value is dropped;
//! * without a step, the last value is dropped when it equals the first within 1e-12 relative to the
//!   table's largest magnitude (exactly equal when all values are zero). A periodic table whose
//!   last sample legitimately equals its first must then give its step to be read as written.

use crate::error::InputProblem;
use crate::limits::MAX_TABLE_SAMPLES;
use crate::load::{HarmonicTerm, SampledPeriod, TimeLaw};
use crate::number::short;
use crate::range::{in_range, SCALE_MAX, SCALE_MIN};
use serde::Serialize;

/// One kilogram-force in newtons: the standard acceleration of gravity 9.80665 m/s² times 1 kg
/// (3rd CGPM, 1901; exact by definition).
pub const KGF_N: f64 = 9.80665;

/// Relative tolerance for "the period is a whole number of steps" (dimensionless).
const STEP_COUNT_REL_TOL: f64 = 1e-9;
/// Relative tolerance for a closing value equal to the first when the step is given.
const CLOSING_WITH_STEP_REL_TOL: f64 = 1e-9;
/// Relative tolerance for a closing value equal to the first when no step is given.
pub const CLOSING_WITHOUT_STEP_REL_TOL: f64 = 1e-12;

/// The JSON form of a scalar periodic time law (N or N·m), externally tagged.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum LawSpec {
    /// A constant value (N or N·m, SI).
    Constant(f64),
    /// A finite sum of harmonic terms, each with its own frequency.
    Harmonics(Vec<HarmonicSpec>),
    /// Values sampled uniformly over one period.
    Table(TableSpec),
}

/// One harmonic term; see the module doc for the allowed combinations.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct HarmonicSpec {
    /// Circular frequency (rad/s), > 0. Exactly one of `omega_rad_s` and `freq_hz`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub omega_rad_s: Option<f64>,
    /// Frequency (Hz), > 0. Exactly one of `omega_rad_s` and `freq_hz`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub freq_hz: Option<f64>,
    /// Coefficient of `cos ωt` (N or N·m; 0 when missing).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cos: Option<f64>,
    /// Coefficient of `sin ωt` (N or N·m; 0 when missing).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sin: Option<f64>,
    /// Amplitude A of `A cos(ωt − φ)` (N or N·m), ≥ 0; not with `cos`/`sin`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub amplitude: Option<f64>,
    /// Phase lag φ of `A cos(ωt − φ)` (rad); only with `amplitude` (0 when missing).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub phase_rad: Option<f64>,
    /// Unit of `cos`, `sin` and `amplitude` (default SI).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub unit: Option<ValueUnit>,
    /// Frequency as a multiple of the load's machine's running speed (1 for 1×, 0.5, 2, …), > 0;
    /// only for a load that names a machine, instead of `omega_rad_s`/`freq_hz`
    /// ([`super::machines`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub order: Option<f64>,
    /// Unbalance m·e (kg·m), ≥ 0: the amplitude is `m·e·Ω²` at the machine's running speed Ω
    /// (rad/s); only for a load that names a machine, instead of `amplitude` or `cos`/`sin`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub unbalance_kg_m: Option<f64>,
    /// The speed (rpm) at which `amplitude` or `cos`/`sin` are given, > 0: they scale with
    /// `(speed / rated_speed_rpm)²`; only for a load that names a machine.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rated_speed_rpm: Option<f64>,
}

/// A table sampled uniformly over one period; see the module doc for the closing-row rule.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct TableSpec {
    /// Period (s), > 0. Either this, or `period_deg` with `speed_rpm`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub period_s: Option<f64>,
    /// Period as a crank angle (degrees), > 0; needs `speed_rpm`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub period_deg: Option<f64>,
    /// Machine speed (revolutions per minute), > 0; only with `period_deg`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub speed_rpm: Option<f64>,
    /// Sample spacing (s), > 0; only with `period_s`. Optional.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub step_s: Option<f64>,
    /// Sample spacing as a crank angle (degrees), > 0; only with `period_deg`. Optional.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub step_deg: Option<f64>,
    /// Unit of the values (default SI).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub unit: Option<ValueUnit>,
    /// The samples, first at `t = 0` (N or N·m, or kgf / kgf·m with `"unit": "kgf"`).
    pub values: Vec<f64>,
}

/// Unit of load values in a law.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum ValueUnit {
    /// N for forces, N·m for moments.
    #[serde(rename = "SI")]
    Si,
    /// kgf for forces, kgf·m for moments (× [`KGF_N`] to SI).
    #[serde(rename = "kgf")]
    Kgf,
}

impl ValueUnit {
    /// Factor converting a value in this unit to SI (dimensionless).
    pub fn to_si(self) -> f64 {
        match self {
            ValueUnit::Si => 1.0,
            ValueUnit::Kgf => KGF_N,
        }
    }
}

fn check_finite(v: f64, field: &str, problems: &mut Vec<InputProblem>) -> bool {
    if v.is_finite() {
        true
    } else {
        problems.push(InputProblem::new(
            field,
            format!("must be a finite number (got {})", short(v)),
        ));
        false
    }
}

fn check_positive(v: f64, field: &str, unit: &str, problems: &mut Vec<InputProblem>) -> bool {
    if v.is_finite() && v > 0.0 {
        true
    } else {
        problems.push(InputProblem::new(
            field,
            format!("must be a positive finite number (got {} {unit})", short(v)),
        ));
        false
    }
}

impl LawSpec {
    /// The law's numbers by dotted path under `field` ([`crate::range::Inputs`]).
    pub fn inputs(&self, field: &str, inputs: &mut crate::range::Inputs) {
        match self {
            LawSpec::Constant(v) => inputs.push(format!("{field}.constant"), *v),
            LawSpec::Harmonics(terms) => {
                for (i, t) in terms.iter().enumerate() {
                    let f = format!("{field}.harmonics[{i}]");
                    for (k, v) in [
                        ("omega_rad_s", t.omega_rad_s),
                        ("freq_hz", t.freq_hz),
                        ("cos", t.cos),
                        ("sin", t.sin),
                        ("amplitude", t.amplitude),
                        ("phase_rad", t.phase_rad),
                        ("order", t.order),
                        ("unbalance_kg_m", t.unbalance_kg_m),
                        ("rated_speed_rpm", t.rated_speed_rpm),
                    ] {
                        inputs.push_opt(format!("{f}.{k}"), v);
                    }
                }
            }
            LawSpec::Table(t) => {
                let f = format!("{field}.table");
                for (k, v) in [
                    ("period_s", t.period_s),
                    ("period_deg", t.period_deg),
                    ("speed_rpm", t.speed_rpm),
                    ("step_s", t.step_s),
                    ("step_deg", t.step_deg),
                ] {
                    inputs.push_opt(format!("{f}.{k}"), v);
                }
                inputs.push_all(&format!("{f}.values"), &t.values);
            }
        }
    }

    /// Validate and convert to the canonical SI law. `field` is the dotted path of this law in the
    /// case JSON (e.g. `loads[2].law`); every problem found is returned, each naming its field.
    pub fn to_time_law(&self, field: &str) -> Result<TimeLaw, Vec<InputProblem>> {
        let mut problems = Vec::new();
        let law = match self {
            LawSpec::Constant(v) => {
                check_finite(*v, &format!("{field}.constant"), &mut problems);
                TimeLaw::Constant(*v)
            }
            LawSpec::Harmonics(terms) => {
                let prefix = format!("{field}.harmonics");
                if terms.is_empty() {
                    problems.push(InputProblem::new(
                        prefix.clone(),
                        "must list at least one harmonic term",
                    ));
                }
                let out: Vec<HarmonicTerm> = terms
                    .iter()
                    .enumerate()
                    .filter_map(|(i, t)| t.to_term(&format!("{prefix}[{i}]"), &mut problems))
                    .collect();
                TimeLaw::Harmonics(out)
            }
            LawSpec::Table(t) => match t.to_sampled(&format!("{field}.table"), &mut problems) {
                Some(s) => TimeLaw::Table(s),
                None => TimeLaw::Constant(0.0),
            },
        };
        if problems.is_empty() {
            Ok(law)
        } else {
            Err(problems)
        }
    }
}

impl HarmonicSpec {
    fn to_term(&self, field: &str, problems: &mut Vec<InputProblem>) -> Option<HarmonicTerm> {
        let before = problems.len();
        // Left by super::machines only for a load without a running machine.
        for (key, v) in [
            ("order", self.order),
            ("unbalance_kg_m", self.unbalance_kg_m),
            ("rated_speed_rpm", self.rated_speed_rpm),
        ] {
            if v.is_some() {
                problems.push(InputProblem::new(
                    format!("{field}.{key}"),
                    "follows a machine's speed: the load must name its machine (`machine`)",
                ));
            }
        }
        let scale = self.unit.unwrap_or(ValueUnit::Si).to_si();
        let omega = match (self.omega_rad_s, self.freq_hz) {
            (Some(w), None) => {
                check_positive(w, &format!("{field}.omega_rad_s"), "rad/s", problems);
                w
            }
            (None, Some(f)) => {
                check_positive(f, &format!("{field}.freq_hz"), "Hz", problems);
                f * std::f64::consts::TAU
            }
            (Some(_), Some(_)) => {
                problems.push(InputProblem::new(
                    field,
                    "give the frequency as one of `omega_rad_s` or `freq_hz`, not both",
                ));
                0.0
            }
            (None, None) => {
                problems.push(InputProblem::new(
                    field,
                    "needs a frequency: `omega_rad_s` (rad/s) or `freq_hz` (Hz)",
                ));
                0.0
            }
        };
        let by_parts = self.cos.is_some() || self.sin.is_some();
        let by_amplitude = self.amplitude.is_some() || self.phase_rad.is_some();
        let (c, s) = if by_parts && by_amplitude {
            problems.push(InputProblem::new(
                field,
                "give either `cos`/`sin` or `amplitude`/`phase_rad`, not both",
            ));
            (0.0, 0.0)
        } else if by_amplitude {
            let a = match self.amplitude {
                Some(a) => {
                    if check_finite(a, &format!("{field}.amplitude"), problems) && a < 0.0 {
                        problems.push(InputProblem::new(
                            format!("{field}.amplitude"),
                            format!(
                                "must not be negative (got {}); use `phase_rad` to flip the sign",
                                short(a)
                            ),
                        ));
                    }
                    a
                }
                None => {
                    problems.push(InputProblem::new(field, "`phase_rad` needs an `amplitude`"));
                    0.0
                }
            };
            let phi = self.phase_rad.unwrap_or(0.0);
            check_finite(phi, &format!("{field}.phase_rad"), problems);
            (a * phi.cos(), a * phi.sin())
        } else if by_parts {
            let c = self.cos.unwrap_or(0.0);
            let s = self.sin.unwrap_or(0.0);
            check_finite(c, &format!("{field}.cos"), problems);
            check_finite(s, &format!("{field}.sin"), problems);
            (c, s)
        } else {
            problems.push(InputProblem::new(
                field,
                "needs a size: `cos`/`sin` coefficients or an `amplitude`",
            ));
            (0.0, 0.0)
        };
        (problems.len() == before).then_some(HarmonicTerm {
            omega_rad_s: omega,
            cos: c * scale,
            sin: s * scale,
        })
    }
}

impl TableSpec {
    fn to_sampled(&self, field: &str, problems: &mut Vec<InputProblem>) -> Option<SampledPeriod> {
        let before = problems.len();
        // Period in seconds and the optional step in seconds.
        let (period_s, step_s) = match (self.period_s, self.period_deg) {
            (Some(p), None) => {
                if self.speed_rpm.is_some() {
                    problems.push(InputProblem::new(
                        format!("{field}.speed_rpm"),
                        "only goes with `period_deg` (a crank-angle period); `period_s` is already in seconds",
                    ));
                }
                if self.step_deg.is_some() {
                    problems.push(InputProblem::new(
                        format!("{field}.step_deg"),
                        "only goes with `period_deg`; use `step_s` with `period_s`",
                    ));
                }
                check_positive(p, &format!("{field}.period_s"), "s", problems);
                if let Some(s) = self.step_s {
                    check_positive(s, &format!("{field}.step_s"), "s", problems);
                }
                let step = self.step_s;
                (p, step)
            }
            (None, Some(deg)) => {
                check_positive(deg, &format!("{field}.period_deg"), "degrees", problems);
                if self.step_s.is_some() {
                    problems.push(InputProblem::new(
                        format!("{field}.step_s"),
                        "only goes with `period_s`; use `step_deg` with `period_deg`",
                    ));
                }
                let rpm = match self.speed_rpm {
                    Some(rpm) => {
                        check_positive(rpm, &format!("{field}.speed_rpm"), "rpm", problems);
                        rpm
                    }
                    None => {
                        problems.push(InputProblem::new(
                            format!("{field}.speed_rpm"),
                            "a crank-angle period (`period_deg`) needs the machine speed `speed_rpm`",
                        ));
                        f64::NAN
                    }
                };
                let seconds_per_degree = 60.0 / (rpm * 360.0);
                let step = self.step_deg.map(|s| {
                    check_positive(s, &format!("{field}.step_deg"), "degrees", problems);
                    s * seconds_per_degree
                });
                (deg * seconds_per_degree, step)
            }
            (Some(_), Some(_)) => {
                problems.push(InputProblem::new(
                    field,
                    "give the period as one of `period_s` or `period_deg` (with `speed_rpm`), not both",
                ));
                (f64::NAN, None)
            }
            (None, None) => {
                problems.push(InputProblem::new(
                    field,
                    "needs a period: `period_s` (s), or `period_deg` (crank angle) with `speed_rpm`",
                ));
                (f64::NAN, None)
            }
        };
        let values_field = format!("{field}.values");
        if self.values.len() > MAX_TABLE_SAMPLES {
            problems.push(InputProblem::new(
                values_field,
                format!(
                    "a table may have at most {MAX_TABLE_SAMPLES} values (got {}); resample it more coarsely",
                    self.values.len()
                ),
            ));
            return None;
        }
        for (i, v) in self.values.iter().enumerate() {
            // The field name is formatted only for a bad value: a sweep re-reads every table.
            if !v.is_finite() {
                check_finite(*v, &format!("{values_field}[{i}]"), problems);
            }
        }
        if problems.len() != before {
            return None;
        }
        // Inputs valid one by one can give a period or step of 0 or inf s (`speed_rpm` 1e308,
        // `step_s` 1e-20 against a period of 1 s): checked as derived quantities (crate::range).
        let derived = [("period", Some(period_s)), ("step", step_s)];
        for (what, value) in derived {
            if let Some(v) = value.filter(|v| !(*v > 0.0 && in_range(*v))) {
                let given: Vec<String> = [
                    ("period_s", self.period_s),
                    ("step_s", self.step_s),
                    ("period_deg", self.period_deg),
                    ("step_deg", self.step_deg),
                    ("speed_rpm", self.speed_rpm),
                ]
                .iter()
                .filter_map(|(k, v)| v.map(|v| format!("{k} = {}", short(v))))
                .collect();
                problems.push(InputProblem::new(
                    field,
                    format!(
                        "{} gives a {what} of {} s, outside the range the solver computes in ({} to {} s)",
                        crate::error::joined(&given, ", "),
                        short(v),
                        short(SCALE_MIN),
                        short(SCALE_MAX)
                    ),
                ));
                return None;
            }
        }
        let n_given = self.values.len();
        let first = self.values.first().copied().unwrap_or(0.0);
        let last = self.values.last().copied().unwrap_or(0.0);
        let scale_abs = self.values.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let closes = |rel: f64| n_given >= 2 && (last - first).abs() <= rel * scale_abs;
        let n = match step_s {
            Some(step) => {
                let steps = period_s / step;
                let n_steps = steps.round();
                if (steps - n_steps).abs() > STEP_COUNT_REL_TOL * steps || n_steps < 1.0 {
                    problems.push(InputProblem::new(
                        field,
                        format!(
                            "the period is not a whole number of steps ({} steps)",
                            short(steps)
                        ),
                    ));
                    return None;
                }
                if n_steps > (n_given + 1) as f64 {
                    // Compared as numbers: a step count beyond any table is not cast to an index.
                    problems.push(InputProblem::new(
                        values_field,
                        format!(
                            "the period holds {} steps, so the table needs {} values (or {} with the closing row); got {n_given}",
                            short(n_steps),
                            short(n_steps),
                            short(n_steps + 1.0)
                        ),
                    ));
                    return None;
                }
                let n_steps = n_steps as usize;
                if n_given == n_steps {
                    n_steps
                } else if n_given == n_steps + 1 {
                    if !closes(CLOSING_WITH_STEP_REL_TOL) {
                        problems.push(InputProblem::new(
                            format!("{values_field}[{}]", n_given - 1),
                            format!(
                                "with {n_steps} steps per period this is the closing row at the period and must equal the first value (got {}, first is {})",
                                short(last),
                                short(first)
                            ),
                        ));
                        return None;
                    }
                    n_steps
                } else {
                    problems.push(InputProblem::new(
                        values_field,
                        format!(
                            "the period holds {n_steps} steps, so the table needs {n_steps} values (or {} with the closing row); got {n_given}",
                            n_steps + 1
                        ),
                    ));
                    return None;
                }
            }
            None => {
                if closes(CLOSING_WITHOUT_STEP_REL_TOL) {
                    n_given - 1
                } else {
                    n_given
                }
            }
        };
        if n < 2 {
            problems.push(InputProblem::new(
                values_field,
                format!(
                    "needs at least 2 samples per period (got {n} after removing any closing row)"
                ),
            ));
            return None;
        }
        let scale = self.unit.unwrap_or(ValueUnit::Si).to_si();
        Some(SampledPeriod {
            period_s,
            samples: self.values[..n].iter().map(|v| v * scale).collect(),
        })
    }
}

/// Check a case's `version` field against [`super::FORMAT_VERSION`], naming `field` when it differs.
pub fn check_format_version(version: u32, field: &str, problems: &mut Vec<InputProblem>) {
    if version != super::FORMAT_VERSION {
        problems.push(InputProblem::new(
            field,
            format!(
                "this is case format version {version}; this build reads version {}",
                super::FORMAT_VERSION
            ),
        ));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tolerance::{assert_close, Tol};

    fn parse(json: &str) -> LawSpec {
        let value = serde_json::from_str(json).expect("JSON");
        crate::case::read::law(&value, "law").expect("valid law JSON")
    }

    #[test]
    fn constant_and_harmonics_convert() {
        assert_eq!(
            parse(r#"{"constant": 75}"#).to_time_law("f"),
            Ok(TimeLaw::Constant(75.0))
        );
        let law = parse(
            r#"{"harmonics": [{"omega_rad_s": 10, "sin": 20}, {"freq_hz": 5, "amplitude": 3, "phase_rad": 0.1}]}"#,
        )
        .to_time_law("f")
        .unwrap();
        let TimeLaw::Harmonics(terms) = law else {
            panic!("not harmonics")
        };
        assert_eq!(
            terms[0],
            HarmonicTerm {
                omega_rad_s: 10.0,
                cos: 0.0,
                sin: 20.0
            }
        );
        // Exact conversions: 2π·5 rad/s, 3 cos 0.1, 3 sin 0.1 (rounding only).
        assert_close(
            "omega",
            terms[1].omega_rad_s,
            10.0 * std::f64::consts::PI,
            Tol::rel(1e-15),
        );
        assert_close("cos", terms[1].cos, 3.0 * 0.1_f64.cos(), Tol::rel(1e-15));
        assert_close("sin", terms[1].sin, 3.0 * 0.1_f64.sin(), Tol::rel(1e-15));
    }

    #[test]
    fn crank_angle_table_drops_closing_row() {
        // Seed Table A3.2 layout: 0°..90° in 5° steps (19 rows), 1000 rpm → 0.015 s period.
        let mut values: Vec<f64> = (0..19).map(|i| (i as f64).sin()).collect();
        values[18] = values[0];
        let spec = LawSpec::Table(TableSpec {
            period_deg: Some(90.0),
            speed_rpm: Some(1000.0),
            step_deg: Some(5.0),
            values: values.clone(),
            ..Default::default()
        });
        let TimeLaw::Table(t) = spec.to_time_law("f").unwrap() else {
            panic!("not a table")
        };
        assert_eq!(t.samples.len(), 18);
        assert_close("period", t.period_s, 0.015, Tol::rel(1e-15));
        // Without the step the equality rule applies too.
        let spec = LawSpec::Table(TableSpec {
            period_s: Some(0.015),
            values,
            ..Default::default()
        });
        let TimeLaw::Table(t) = spec.to_time_law("f").unwrap() else {
            panic!("not a table")
        };
        assert_eq!(t.samples.len(), 18);
    }

    #[test]
    fn kgf_tables_are_scaled() {
        let spec = parse(r#"{"table": {"period_s": 1, "unit": "kgf", "values": [1, 2, 3]}}"#);
        let TimeLaw::Table(t) = spec.to_time_law("f").unwrap() else {
            panic!("not a table")
        };
        assert_eq!(t.samples, vec![KGF_N, 2.0 * KGF_N, 3.0 * KGF_N]);
    }

    #[test]
    fn problems_name_their_fields() {
        let spec = parse(
            r#"{"harmonics": [{"omega_rad_s": -1, "cos": 1}, {"freq_hz": 2, "omega_rad_s": 3, "cos": 1}, {"freq_hz": 1}]}"#,
        );
        let problems = spec.to_time_law("loads[0].law").unwrap_err();
        let fields: Vec<&str> = problems.iter().map(|p| p.field.as_str()).collect();
        assert_eq!(
            fields,
            vec![
                "loads[0].law.harmonics[0].omega_rad_s",
                "loads[0].law.harmonics[1]",
                "loads[0].law.harmonics[2]"
            ]
        );
        let spec = parse(r#"{"table": {"period_deg": 90, "step_deg": 7, "values": [1, 2]}}"#);
        let problems = spec.to_time_law("x").unwrap_err();
        assert_eq!(problems[0].field, "x.table.speed_rpm");
        let spec =
            parse(r#"{"table": {"period_s": 1, "step_s": 0.25, "values": [1, 2, 3, 4, 5]}}"#);
        let problems = spec.to_time_law("x").unwrap_err();
        assert_eq!(problems[0].field, "x.table.values[4]");
        let value = serde_json::json!({"table": {"period_hz": 1, "values": [1, 2]}});
        let problem = crate::case::read::law(&value, "law").unwrap_err();
        assert_eq!(problem.field, "law.table.period_hz");
    }
}
