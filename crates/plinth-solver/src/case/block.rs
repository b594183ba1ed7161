//! Case format of a rigid block on soil: machine units, block, soil, loads at points.
//!
//! JSON (SI throughout; unknown fields are errors), e.g.
//!
//! ```json
//! {
//!   "kind": "block", "version": 1, "name": "my block",
//!   "units": [{"name": "engine", "mass": 3603, "position": [0, 0, 0]},
//!             {"name": "rotor", "mass": 500, "position": [0, 1, 0.2],
//!              "inertia": [[40, 0, 0], [0, 12, 0], [0, 0, 40]]}],
//!   "block": {"size_x": 2, "size_y": 5.985, "depth": 1.5, "top_centre": [0, 0.425, -1.096]},
//!   "soil": {"shear_modulus": 4.9e7, "poisson_ratio": 0.3, "density": 1700},
//!   "neglect_products_of_inertia": false,
//!   "loads": [{"name": "F_ex", "point": "engine", "direction": "fx",
//!              "law": {"harmonics": [{"freq_hz": 66.7, "amplitude": 1000}]}}],
//!   "points": [{"name": "bearing 1", "position": [0, 1.2, 0.1]}]
//! }
//! ```
//!
//! * `units[i]`: `name` (unique), `mass` (kg), `position` of its C.G. (m; x, y, z with z up), and
//!   optionally `inertia`, its own inertia **tensor** about its C.G. (kg·m², symmetric, the
//!   off-diagonal entries are `−∫ x y dm` etc.); without it the unit is a point mass.
//! * `block`: plan sizes `size_x`, `size_y` and `depth` (m); where it is, by one of
//!   `top_centre` (the centre of its top face, m: the centre then follows the depth) or `centre`
//!   (m, given directly); and at most one of `density` (kg/m³; default 2400: the mass then follows
//!   the dimensions) or `mass` (kg, given directly; flagged when it differs from the dimensions
//!   at 2400 kg/m³ by more than 10 %, [`super::block_derived`]). Its own inertia is that of a
//!   prism.
//!   `embedment` (optional): `{"depth": D}`, the base's depth below the ground (m), Pais &
//!   Kausel's embedment factors (docs/theory.md §1.7).
//! * `soil`: `shear_modulus` G (Pa), `poisson_ratio` ν (0 ≤ ν < 0.5), `density` ρ (kg/m³; the
//!   mass density, i.e. a unit weight in kgf/m³ read as kg/m³), and `inertia_axes`:
//!   `"combined_cg"` (default, the seed) or `"base"` (Richart) for the rocking and torsion mass
//!   ratios; `model`: `"richart_lysmer"` (default, the seed's Table A1.1), `"gazetas_1991"` or
//!   `"pais_kausel_1988"` (a rectangle's impedances, [`crate::gazetas`], [`crate::pais_kausel`])
//!   or `"veletsos_verbic_1973"` (the equivalent disks, [`crate::veletsos_verbic`]);
//!   `damping_ratio` D (default 0): hysteretic material damping, `2D|k|` added to every
//!   impedance (docs/theory.md §1.10); `impedance`: `"constant"` (default, the
//!   model at `reference_frequency_hz`, default the lowest load harmonic that matters) or
//!   `"frequency_dependent"` (at every load harmonic). Richart–Lysmer is frequency independent:
//!   both modes give its constants.
//! * `neglect_products_of_inertia` (default `false`): drop the off-diagonal inertia terms from
//!   the mass matrix, as the seed's Eq. 5 does.
//! * `loads[i]`: `direction` (`fx`, `fy`, `fz` in N; `mx`, `my`, `mz` in N·m), `law` (see
//!   [`super::law`]), optional `point` where it acts (a unit's name or `[x, y, z]` in m; default
//!   the first unit's C.G., or the block centre when there are no units) and optional `name`.
//! * `points[i]`: extra output points `name`, `position` (m).
//!
//! The soil acts at the centre of the block's base. Every result is at the combined C.G., whose
//! position `plinth report` shows under `mass_properties`.

use super::law::{check_format_version, LawSpec};
use super::machines::{check_machines, law_at_machine, MachineSpec};
use crate::block::{BlockGeometry, BlockModel, LoadDirection, SoilInertiaAxes, SoilModel};
use crate::error::InputProblem;
use crate::load::TimeLaw;
use crate::mass::{MassProperties, Part, DEFAULT_CONCRETE_DENSITY_KG_M3};
use crate::piles::ImpedanceMode;
use crate::range::{in_range, scale_in_range, Inputs, OutOfRange, Quantity};
use crate::soil::Soil;
use nalgebra::{Matrix3, Vector3};
use serde::Serialize;

/// A block-on-soil case (seed Eqs. 1–5, Appendix 1); see the module doc for the JSON form.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BlockCase {
    /// Case format version; must equal [`super::FORMAT_VERSION`].
    pub version: u32,
    /// Case name.
    pub name: String,
    /// Free text: where the data come from.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// Machine units on the block.
    pub units: Vec<UnitSpec>,
    /// The concrete block.
    pub block: BlockSpec,
    /// The soil under the base.
    pub soil: SoilSpec,
    /// Drop the products of inertia from the mass matrix (seed Eq. 5's diagonal M).
    pub neglect_products_of_inertia: bool,
    /// Load components, each at its point.
    pub loads: Vec<LoadSpec>,
    /// Extra output points.
    pub points: Vec<PointSpec>,
    /// The machines whose speed loads follow ([`super::machines`]).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub machines: Vec<MachineSpec>,
    /// Design checks (absent: the defaults), as written: read by [`super::checks::read`]. Set by
    /// [`super::case_from_value`] from the case's JSON, not deserialized (a derived
    /// `Option<Value>` field costs the page 3 KB of code).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub checks: Option<serde_json::Value>,
}

/// A machine unit.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct UnitSpec {
    /// Unique name (e.g. `engine`).
    pub name: String,
    /// Mass (kg), > 0.
    pub mass: f64,
    /// Position of its C.G. (m).
    pub position: [f64; 3],
    /// Its own inertia tensor about its C.G. (kg·m²); absent for a point mass.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub inertia: Option<[[f64; 3]; 3]>,
}

/// The rectangular concrete block.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BlockSpec {
    /// Plan dimension along x (m), > 0.
    pub size_x: f64,
    /// Plan dimension along y (m), > 0.
    pub size_y: f64,
    /// Depth (m), > 0.
    pub depth: f64,
    /// Position of the centre of its top face (m); not with `centre`. The centre is then
    /// `depth / 2` below it, so that a change of depth keeps the top where it is.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub top_centre: Option<[f64; 3]>,
    /// Position of its centre (m), given directly; not with `top_centre`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub centre: Option<[f64; 3]>,
    /// Mass (kg), > 0, given directly; not with `density`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mass: Option<f64>,
    /// Concrete density (kg/m³), > 0; not with `mass`. Default 2400 kg/m³.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub density: Option<f64>,
    /// How deep its base lies below the ground surface; absent: on the surface.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub embedment: Option<EmbedmentSpec>,
}

/// A block's embedment (docs/theory.md §1.7): with the Pais & Kausel soil model only.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EmbedmentSpec {
    /// The depth D of the base below the ground surface (m), 0 ≤ D ≤ the block's depth.
    pub depth: f64,
}

/// Soil properties.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SoilSpec {
    /// Shear modulus G (Pa), > 0.
    pub shear_modulus: f64,
    /// Poisson's ratio ν (dimensionless), 0 ≤ ν < 0.5.
    pub poisson_ratio: f64,
    /// Mass density ρ (kg/m³), > 0.
    pub density: f64,
    /// Axes of the inertias in the rocking and torsion mass ratios (default `combined_cg`).
    pub inertia_axes: SoilInertiaAxes,
    /// The soil model (default `richart_lysmer`, the seed's).
    pub model: SoilModel,
    /// The model's impedances at the reference frequency (`constant`, default) or at every load
    /// harmonic (`frequency_dependent`).
    pub impedance: ImpedanceMode,
    /// The reference frequency (Hz), > 0; default the lowest load harmonic of a non-negligible
    /// share ([`reference_omega_rad_s`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reference_frequency_hz: Option<f64>,
    /// The hysteretic material damping ratio D (dimensionless), ≥ 0; default 0.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping_ratio: Option<f64>,
}

/// A load harmonic whose amplitude is below this share of its load's largest one does not set
/// the default reference frequency (docs/theory.md §1.6).
pub const NEGLIGIBLE_HARMONIC_SHARE: f64 = 0.01;

/// The default reference frequency of a frequency-dependent soil model (rad/s): the lowest
/// harmonic of any load whose amplitude is at least [`NEGLIGIBLE_HARMONIC_SHARE`] of that load's
/// largest; 0 (the static impedance) without harmonics.
pub fn reference_omega_rad_s(laws: &[&TimeLaw]) -> f64 {
    let mut lowest = f64::INFINITY;
    for law in laws {
        let terms = crate::fourier::law_spectrum(law, None).terms;
        let largest = terms.iter().map(|(_, x)| x.norm()).fold(0.0, f64::max);
        for (w, x) in terms {
            if x.norm() >= NEGLIGIBLE_HARMONIC_SHARE * largest && x.norm() > 0.0 {
                lowest = lowest.min(w);
            }
        }
    }
    if lowest.is_finite() {
        lowest
    } else {
        0.0
    }
}

/// Where a load acts.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum PointRef {
    /// At the C.G. of the named unit.
    Unit(String),
    /// At these coordinates (m).
    Coordinates([f64; 3]),
}

/// One load component.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LoadSpec {
    /// Label (default `<direction> at <point>`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Where it acts (default the first unit's C.G.).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub point: Option<PointRef>,
    /// Force along or moment about an axis.
    pub direction: LoadDirection,
    /// Its time law (N or N·m).
    pub law: LawSpec,
    /// The machine whose speed its law follows ([`super::machines`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub machine: Option<String>,
}

/// An extra output point.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PointSpec {
    /// Name (e.g. `bearing 1`).
    pub name: String,
    /// Position (m).
    pub position: [f64; 3],
}

fn positive(v: f64, field: &str, unit: &str, problems: &mut Vec<InputProblem>) {
    if !(v.is_finite() && v > 0.0) {
        problems.push(InputProblem::new(
            field,
            format!("must be positive (got {} {unit})", crate::number::short(v)),
        ));
    }
}

fn finite3(v: &[f64; 3], field: &str, problems: &mut Vec<InputProblem>) {
    if v.iter().any(|x| !x.is_finite()) {
        problems.push(InputProblem::new(field, "coordinates must be finite (m)"));
    }
}

/// Relative tolerance for the symmetry and physical-realisability checks of an inertia tensor
/// (round-off of values typed with ~10 significant digits).
const INERTIA_REL_TOL: f64 = 1e-9;

fn check_inertia(j: &[[f64; 3]; 3], field: &str, problems: &mut Vec<InputProblem>) {
    let m = Matrix3::from_fn(|r, c| j[r][c]);
    if m.iter().any(|x| !x.is_finite()) {
        problems.push(InputProblem::new(field, "entries must be finite (kg·m²)"));
        return;
    }
    let scale = m.amax().max(f64::MIN_POSITIVE);
    if (m - m.transpose()).amax() > INERTIA_REL_TOL * scale {
        problems.push(InputProblem::new(
            field,
            "an inertia tensor must be symmetric (entry [i][j] equal to [j][i])",
        ));
        return;
    }
    // A physical tensor has principal moments ≥ 0 that obey the triangle inequality
    // I_1 ≤ I_2 + I_3 (each is Σ m of a sum of two squares).
    // Through the dynamic-size decomposition the modes use: a second, 3×3 instantiation of it
    // costs the page about 2 KB of code for this one check.
    let e = nalgebra::DMatrix::from_column_slice(3, 3, m.as_slice()).symmetric_eigenvalues();
    let mut e = [e[0], e[1], e[2]];
    e.sort_by(f64::total_cmp);
    let tol = INERTIA_REL_TOL * scale;
    let (a, b, c) = (e[0], e[1], e[2]);
    if e.iter().any(|&v| v < -tol) || a > b + c + tol || b > a + c + tol || c > a + b + tol {
        problems.push(InputProblem::new(
            field,
            format!(
                "is not a physical inertia tensor: its principal moments ({a:.6e}, {b:.6e}, {c:.6e}) kg·m², least first, must be ≥ 0 and each at most the sum of the other two"
            ),
        ));
    }
}

/// A block case after validation: the model in SI and the loads and points in case coordinates,
/// ready to assemble ([`crate::assemble`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ValidBlock {
    /// Units, block, soil and the modelling options.
    pub model: BlockModel,
    /// Mass, combined C.G. and inertia tensor of units and block (products of inertia included).
    pub mass_properties: MassProperties,
    /// The load components where they act.
    pub loads: Vec<PlacedLoad>,
    /// The case's extra output points `(name, position in m)`.
    pub points: Vec<(String, Vector3<f64>)>,
    /// The case's numeric inputs by dotted path, to name the inputs responsible when a derived
    /// quantity leaves the representable range ([`crate::range`]).
    pub inputs: Inputs,
    /// What the case's own inputs deserve a word about (a mass given directly that differs from
    /// the block's dimensions).
    pub warnings: Vec<crate::warning::Warning>,
}

/// The numeric inputs of the block part, by dotted path.
fn block_inputs(c: &BlockParts<'_>) -> Inputs {
    let mut inputs = Inputs::none();
    for (i, u) in c.units.iter().enumerate() {
        inputs.push(format!("units[{i}].mass"), u.mass);
        inputs.push_all(&format!("units[{i}].position"), &u.position);
        for (r, row) in u.inertia.iter().flatten().enumerate() {
            inputs.push_all(&format!("units[{i}].inertia[{r}]"), row);
        }
    }
    let b = c.block;
    inputs.push("block.size_x", b.size_x);
    inputs.push("block.size_y", b.size_y);
    inputs.push("block.depth", b.depth);
    if let Some(c) = &b.top_centre {
        inputs.push_all("block.top_centre", c);
    }
    if let Some(c) = &b.centre {
        inputs.push_all("block.centre", c);
    }
    inputs.push_opt("block.mass", b.mass);
    inputs.push_opt("block.density", b.density);
    inputs.push("soil.shear_modulus", c.soil.shear_modulus);
    inputs.push("soil.poisson_ratio", c.soil.poisson_ratio);
    inputs.push("soil.density", c.soil.density);
    inputs.push_opt("soil.reference_frequency_hz", c.soil.reference_frequency_hz);
    inputs.push_opt("soil.damping_ratio", c.soil.damping_ratio);
    for (i, l) in c.loads.iter().enumerate() {
        if let Some(PointRef::Coordinates(p)) = &l.point {
            inputs.push_all(&format!("loads[{i}].point"), p);
        }
        l.law.inputs(&format!("loads[{i}].law"), &mut inputs);
    }
    for (i, p) in c.points.iter().enumerate() {
        inputs.push_all(&format!("points[{i}].position"), &p.position);
    }
    for (i, m) in c.machines.iter().enumerate() {
        inputs.push(format!("machines[{i}].speed_rpm"), m.speed_rpm);
    }
    inputs
}

/// A load component at its point of application (case coordinates).
#[derive(Clone, Debug, PartialEq)]
pub struct PlacedLoad {
    /// Its name (given, or `<direction> at <point>`).
    pub name: String,
    /// Where it acts (m).
    pub point_m: Vector3<f64>,
    /// Force along or moment about an axis.
    pub direction: LoadDirection,
    /// Its time law (N or N·m).
    pub law: TimeLaw,
    /// The machine whose speed the law follows, by its index in `machines` (none: its own
    /// frequencies).
    pub machine: Option<usize>,
}

/// The fields a block case and a pile case share, borrowed: what [`validate_block`] reads.
pub(crate) struct BlockParts<'a> {
    pub version: u32,
    pub units: &'a [UnitSpec],
    pub block: &'a BlockSpec,
    pub soil: &'a SoilSpec,
    pub neglect_products_of_inertia: bool,
    pub loads: &'a [LoadSpec],
    pub points: &'a [PointSpec],
    pub machines: &'a [MachineSpec],
}

impl BlockCase {
    /// Check every field and build the model in SI, or list every problem at once.
    pub fn validate(&self) -> Result<ValidBlock, Vec<InputProblem>> {
        validate_block(BlockParts {
            version: self.version,
            units: &self.units,
            block: &self.block,
            soil: &self.soil,
            neglect_products_of_inertia: self.neglect_products_of_inertia,
            loads: &self.loads,
            points: &self.points,
            machines: &self.machines,
        })
    }
}

/// Validate the block part of a block or pile case (every problem at once).
pub(crate) fn validate_block(c: BlockParts<'_>) -> Result<ValidBlock, Vec<InputProblem>> {
    let mut problems = Vec::new();
    check_format_version(c.version, "version", &mut problems);

    // Each unit's name is checked against those before it: too many units are refused whole.
    let units = if c.units.len() > crate::limits::MAX_UNITS {
        let (max, n) = (crate::limits::MAX_UNITS, c.units.len());
        let message = format!("a case may have at most {max} machine units (got {n})");
        problems.push(InputProblem::new("units", message));
        &c.units[..0]
    } else {
        c.units
    };
    for (i, u) in units.iter().enumerate() {
        let f = format!("units[{i}]");
        if u.name.trim().is_empty() {
            problems.push(InputProblem::new(format!("{f}.name"), "must not be empty"));
        } else if units[..i].iter().any(|o| o.name == u.name) {
            problems.push(InputProblem::new(
                format!("{f}.name"),
                format!("the unit name \"{}\" is used twice", u.name),
            ));
        }
        positive(u.mass, &format!("{f}.mass"), "kg", &mut problems);
        finite3(&u.position, &format!("{f}.position"), &mut problems);
        if let Some(j) = &u.inertia {
            check_inertia(j, &format!("{f}.inertia"), &mut problems);
        }
    }

    let b = c.block;
    positive(b.size_x, "block.size_x", "m", &mut problems);
    positive(b.size_y, "block.size_y", "m", &mut problems);
    positive(b.depth, "block.depth", "m", &mut problems);
    let centre = match (b.top_centre, b.centre) {
        (Some(_), Some(_)) => {
            problems.push(InputProblem::new(
                "block.centre",
                "give the block's centre or the centre of its top face (top_centre), not both",
            ));
            [0.0; 3]
        }
        (None, None) => {
            problems.push(InputProblem::new(
                "block.top_centre",
                "missing: give the centre of the block's top face (top_centre) or the block's centre (centre), x, y, z in m",
            ));
            [0.0; 3]
        }
        (Some(top), None) => {
            finite3(&top, "block.top_centre", &mut problems);
            b.centre_m()
        }
        (None, Some(c)) => {
            finite3(&c, "block.centre", &mut problems);
            c
        }
    };
    let block_mass = match (b.mass, b.density) {
        (Some(_), Some(_)) => {
            problems.push(InputProblem::new(
                "block.density",
                "give the block's mass or its density, not both",
            ));
            f64::NAN
        }
        (Some(m), None) => {
            positive(m, "block.mass", "kg", &mut problems);
            m
        }
        (None, d) => {
            let d = d.unwrap_or(DEFAULT_CONCRETE_DENSITY_KG_M3);
            positive(d, "block.density", "kg/m³", &mut problems);
            d * b.size_x * b.size_y * b.depth
        }
    };

    let s = c.soil;
    positive(s.shear_modulus, "soil.shear_modulus", "Pa", &mut problems);
    positive(s.density, "soil.density", "kg/m³", &mut problems);
    if !(s.poisson_ratio.is_finite() && (0.0..0.5).contains(&s.poisson_ratio)) {
        problems.push(InputProblem::new(
            "soil.poisson_ratio",
            format!(
                "must be at least 0 and less than 0.5 (got {}); the formulas of seed Table A1.1 need 1 − ν > 0 and 7 − 8ν > 0",
                crate::number::short(s.poisson_ratio)
            ),
        ));
    }
    if let Some(f) = s.reference_frequency_hz {
        positive(f, "soil.reference_frequency_hz", "Hz", &mut problems);
    }
    if let Some(d) = s.damping_ratio.filter(|d| !(d.is_finite() && *d >= 0.0)) {
        problems.push(InputProblem::new(
            "soil.damping_ratio",
            format!("must be zero or positive (got {})", crate::number::short(d)),
        ));
    }
    if let Some(d) = b.embedment.as_ref().map(|e| e.depth) {
        let field = "block.embedment.depth";
        if !(d.is_finite() && d >= 0.0) {
            let message = format!(
                "must be zero or positive (got {} m)",
                crate::number::short(d)
            );
            problems.push(InputProblem::new(field, message));
        } else if d > b.depth && b.depth > 0.0 {
            let message = format!(
                "must be at most the block's depth, {} m: the base cannot lie deeper than the block is tall (got {} m)",
                crate::number::short(b.depth),
                crate::number::short(d)
            );
            problems.push(InputProblem::new(field, message));
        } else if d > 0.0 && s.model != SoilModel::PaisKausel1988 {
            let message = "an embedded base is modelled with Pais & Kausel's factors only: choose the soil model Pais & Kausel (1988), or give 0";
            problems.push(InputProblem::new(field, message));
        }
    }

    // Loads: points and laws.
    let mut loads = Vec::with_capacity(c.loads.len());
    for (i, l) in c.loads.iter().enumerate() {
        let f = format!("loads[{i}]");
        let (label, point) = match &l.point {
            None => match c.units.first() {
                Some(u) => (u.name.clone(), Some(Vector3::from(u.position))),
                None => ("block centre".to_string(), Some(Vector3::from(centre))),
            },
            Some(PointRef::Unit(name)) => match c.units.iter().find(|u| &u.name == name) {
                Some(u) => (u.name.clone(), Some(Vector3::from(u.position))),
                None => {
                    let known: Vec<&str> = c.units.iter().map(|u| u.name.as_str()).collect();
                    problems.push(InputProblem::new(
                        format!("{f}.point"),
                        format!(
                            "no unit is named \"{}\" (units: {})",
                            crate::error::clip(name),
                            crate::error::clip(&crate::error::joined(&known, ", "))
                        ),
                    ));
                    (name.clone(), None)
                }
            },
            Some(PointRef::Coordinates(p)) => {
                finite3(p, &format!("{f}.point"), &mut problems);
                (
                    format!("({}, {}, {})", p[0], p[1], p[2]),
                    Some(Vector3::from(*p)),
                )
            }
        };
        let name = l.name.clone().unwrap_or_else(|| {
            let d = serde_json::to_value(l.direction)
                .ok()
                .and_then(|v| v.as_str().map(str::to_string))
                .unwrap_or_default();
            format!("{d} at {label}")
        });
        match law_at_machine(&l.law, l.machine.as_deref(), c.machines, &f) {
            Ok(None) => {}
            Ok(Some(law)) => {
                if let Some(point_m) = point {
                    loads.push(PlacedLoad {
                        name,
                        point_m,
                        direction: l.direction,
                        law,
                        machine: l
                            .machine
                            .as_ref()
                            .and_then(|m| c.machines.iter().position(|k| &k.name == m)),
                    });
                }
            }
            Err(p) => problems.extend(p),
        }
    }

    check_machines(c.machines, &mut problems);
    let mut points = Vec::with_capacity(c.points.len());
    for (i, p) in c.points.iter().enumerate() {
        let f = format!("points[{i}]");
        if p.name.trim().is_empty() {
            problems.push(InputProblem::new(format!("{f}.name"), "must not be empty"));
        }
        finite3(&p.position, &format!("{f}.position"), &mut problems);
        points.push((p.name.clone(), Vector3::from(p.position)));
    }
    crate::limits::check_counts(
        c.loads.len(),
        loads.iter().map(|l| &l.law),
        c.points.len(),
        &mut problems,
    );

    if !problems.is_empty() {
        return Err(problems);
    }

    let model = BlockModel {
        units: c
            .units
            .iter()
            .map(|u| Part {
                name: u.name.clone(),
                mass_kg: u.mass,
                position_m: Vector3::from(u.position),
                inertia_kg_m2: u
                    .inertia
                    .map(|j| Matrix3::from_fn(|r, c| 0.5 * (j[r][c] + j[c][r])))
                    .unwrap_or_else(Matrix3::zeros),
            })
            .collect(),
        block: BlockGeometry {
            size_x_m: b.size_x,
            size_y_m: b.size_y,
            depth_m: b.depth,
            centre_m: Vector3::from(centre),
            mass_kg: block_mass,
        },
        soil: Soil {
            shear_modulus_pa: s.shear_modulus,
            poisson_ratio: s.poisson_ratio,
            density_kg_m3: s.density,
        },
        neglect_products_of_inertia: c.neglect_products_of_inertia,
        soil_inertia_axes: s.inertia_axes,
        soil_model: s.model,
        soil_impedance: s.impedance,
        soil_reference_omega_rad_s: match s.reference_frequency_hz {
            Some(f) => f * std::f64::consts::TAU,
            None => reference_omega_rad_s(&loads.iter().map(|l| &l.law).collect::<Vec<_>>()),
        },
        soil_damping_ratio: s.damping_ratio.unwrap_or(0.0),
        soil_embedment_m: b.embedment.as_ref().map_or(0.0, |e| e.depth),
    };
    let inputs = block_inputs(&c);
    let Some(mass_properties) = MassProperties::of_parts(&model.parts()) else {
        if model.parts().iter().any(|p| !in_range(p.mass_kg)) {
            return Err(vec![OutOfRange::new(Quantity::Mass).named(&inputs).into()]);
        }
        return Err(vec![InputProblem::new(
            "block.mass",
            "the total mass must be positive",
        )]);
    };
    // Masses, positions and sizes valid one by one can still overflow the mass properties
    // (Σ m·z, Σ m·d²) or make them vanish: checked here, once, before any load is moved to the
    // C.G. with them (crate::range).
    let mp = &mass_properties;
    if !(in_range(mp.total_mass_kg)
        && scale_in_range(mp.cg_m.iter())
        && scale_in_range(mp.inertia_kg_m2.iter()))
    {
        return Err(vec![OutOfRange::new(Quantity::Mass).named(&inputs).into()]);
    }
    Ok(ValidBlock {
        model,
        mass_properties,
        loads,
        points,
        inputs,
        warnings: b.given_mass_check().into_iter().collect(),
    })
}
