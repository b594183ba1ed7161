//! Case format of a rigid block on piles: the block case plus a pile layout.
//!
//! JSON (SI throughout; unknown fields are errors). Everything of the block case
//! ([`super::block`]: `version`, `name`, `description`, `units`, `block`, `soil`,
//! `neglect_products_of_inertia`, `loads`, `points`) means the same here, plus `piles`:
//!
//! ```json
//! "piles": {
//!   "properties": {"radius": 0.2, "length": 6, "youngs_modulus": 1.373e10,
//!                  "poisson_ratio": 0.25, "density": 2400,
//!                  "tip": "hinged", "axial_tip": "floating"},
//!   "layout_origin": "combined_cg",
//!   "layout": [{"position": [0.65, 2.6425]}, {"position": [-0.65, 2.6425], "length": 8}],
//!   "grid": {"rows": 2, "columns": 2, "spacing_x": 1.3, "spacing_y": 5.285, "centre": [0, 0]},
//!   "head_z": -2.596,
//!   "soil_profile": "homogeneous", "soil_damping_ratio": 0,
//!   "impedance": "constant", "reference_a0": 0.3, "base_soil": false
//! }
//! ```
//!
//! * `properties`: defaults for every pile: `radius` r0 (m; an effective radius for other
//!   sections), `length` L (m), `youngs_modulus` E_p (Pa), `poisson_ratio` ν_p, `density` ρ_p
//!   (kg/m³), `tip` (`hinged`, `fixed`, `free` or `static`, the seed's "case of static load":
//!   tip hinged, pile inertia neglected) and `axial_tip` (`floating` or `end_bearing`; also used
//!   for torsion).
//! * `layout[i]`: `position` `[x, y]` of the head in plan (m), optional `name`, and any of the
//!   `properties` fields to override them for this pile.
//! * `grid` (optional): `rows` (along y) × `columns` (along x) piles at `spacing_y`, `spacing_x`
//!   (m), centred on `centre` `[x, y]` (m, default `[0, 0]`), all with the default properties.
//!   The piles are the `layout` ones followed by the grid's, row by row.
//! * `layout_origin`: `case` (default; positions in the case coordinates) or `combined_cg`
//!   (positions relative to the combined C.G. in plan, as the seed states its layout).
//! * `head_z`: level of the pile heads (m, case coordinates); default the block's base.
//! * `soil_profile` (`homogeneous` or `parabolic`, G at the tip), `soil_damping_ratio` D
//!   (hysteretic, default 0): the soil around the piles; G, ν and ρ are `soil`'s.
//! * `impedance`: `constant` (Novak's constants at `reference_a0` as spring and dashpot; the
//!   seed's) or `frequency_dependent` (evaluated at every load harmonic). `reference_a0`
//!   (default 0.3, as Novak's charts) is also used for modes, stability and the static part.
//! * `base_soil` (default `false`): add the soil under the block's base (the block case's
//!   springs and dashpots, seed Table A1.1) to the piles.
//!
//! `plinth report` adds `pile_constants` (per pile: `a0`, `f7_1` … `fT_2` in Novak's sign
//! convention, f9 < 0, and the head stiffness and damping), `pile_group` (sums at the C.G.) and
//! `pile_head_forces` (amplitudes of the force and moment the cap applies to each pile head).

use super::block::{BlockCase, BlockSpec, LoadSpec, PointSpec, SoilSpec, UnitSpec};
use super::Assembled;
use crate::analysis::{analyze_assembled, AnalysisOptions};
use crate::error::{InputProblem, SolveError};
use crate::novak::{AxialTip, SoilProfile};
use crate::piles::{ImpedanceMode, Pile, PileFoundation, PileGroup, PileSoilProperties, PileTip};
use crate::steady_state::SteadyState;
use crate::system::LinearSystem;
use nalgebra::{DMatrix, Matrix6, Vector3};
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};

/// A block-on-piles case (seed Eq. 6, Appendix 2); see the module doc for the JSON form.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PileCase {
    /// Case format version; must equal [`super::FORMAT_VERSION`].
    pub version: u32,
    /// Case name.
    pub name: String,
    /// Free text: where the data come from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// Machine units on the block.
    #[serde(default)]
    pub units: Vec<UnitSpec>,
    /// The concrete block (the pile cap).
    pub block: BlockSpec,
    /// The soil (around the piles, and under the base when `piles.base_soil`).
    pub soil: SoilSpec,
    /// Drop the products of inertia from the mass matrix (seed Eq. 6's diagonal M).
    #[serde(default)]
    pub neglect_products_of_inertia: bool,
    /// Load components, each at its point.
    #[serde(default)]
    pub loads: Vec<LoadSpec>,
    /// Extra output points.
    #[serde(default)]
    pub points: Vec<PointSpec>,
    /// The piles.
    pub piles: PilesSpec,
}

/// Pile properties; in `properties` the defaults, in `layout[i]` overrides.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PilePropertiesSpec {
    /// Radius r0 (m), > 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
    /// Length L (m), > 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length: Option<f64>,
    /// Young's modulus E_p (Pa), > 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub youngs_modulus: Option<f64>,
    /// Poisson's ratio ν_p (dimensionless), −1 < ν_p ≤ 0.5.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub poisson_ratio: Option<f64>,
    /// Mass density ρ_p (kg/m³), ≥ 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub density: Option<f64>,
    /// Bending tip condition.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tip: Option<PileTip>,
    /// Vertical and torsional tip condition.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axial_tip: Option<AxialTip>,
}

/// One pile of the layout: its position and, optionally, its own properties.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PileSpec {
    /// Label (default `pile <n>`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Head position in plan `[x, y]` (m), relative to `layout_origin`.
    pub position: [f64; 2],
    /// Radius r0 (m), > 0; default `piles.properties.radius`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
    /// Length L (m), > 0; default `piles.properties.length`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length: Option<f64>,
    /// Young's modulus E_p (Pa), > 0; default `piles.properties.youngs_modulus`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub youngs_modulus: Option<f64>,
    /// Poisson's ratio ν_p; default `piles.properties.poisson_ratio`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub poisson_ratio: Option<f64>,
    /// Mass density ρ_p (kg/m³); default `piles.properties.density`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub density: Option<f64>,
    /// Bending tip condition; default `piles.properties.tip`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tip: Option<PileTip>,
    /// Vertical and torsional tip condition; default `piles.properties.axial_tip`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axial_tip: Option<AxialTip>,
}

impl PileSpec {
    /// The per-pile overrides as a properties record.
    fn overrides(&self) -> PilePropertiesSpec {
        PilePropertiesSpec {
            radius: self.radius,
            length: self.length,
            youngs_modulus: self.youngs_modulus,
            poisson_ratio: self.poisson_ratio,
            density: self.density,
            tip: self.tip,
            axial_tip: self.axial_tip,
        }
    }
}

/// A rectangular grid of piles.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GridSpec {
    /// Number of rows (along y), ≥ 1.
    pub rows: u32,
    /// Number of columns (along x), ≥ 1.
    pub columns: u32,
    /// Spacing of the columns along x (m), > 0 when `columns` > 1.
    #[serde(default)]
    pub spacing_x: f64,
    /// Spacing of the rows along y (m), > 0 when `rows` > 1.
    #[serde(default)]
    pub spacing_y: f64,
    /// Centre of the grid in plan (m), relative to `layout_origin`.
    #[serde(default)]
    pub centre: [f64; 2],
}

/// What the plan positions of the piles are relative to.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LayoutOrigin {
    /// The case coordinates.
    #[default]
    Case,
    /// The combined C.G. of machine and block, in plan.
    CombinedCg,
}

/// The `piles` section.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PilesSpec {
    /// Defaults for every pile.
    #[serde(default)]
    pub properties: PilePropertiesSpec,
    /// Individual piles.
    #[serde(default)]
    pub layout: Vec<PileSpec>,
    /// A generated grid of piles (after `layout`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub grid: Option<GridSpec>,
    /// What the plan positions are relative to.
    #[serde(default)]
    pub layout_origin: LayoutOrigin,
    /// Level of the pile heads (m); default the block's base.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub head_z: Option<f64>,
    /// Variation of the soil modulus with depth.
    #[serde(default = "default_profile")]
    pub soil_profile: SoilProfile,
    /// Hysteretic damping ratio of the soil around the piles (dimensionless), ≥ 0.
    #[serde(default)]
    pub soil_damping_ratio: f64,
    /// Constant or frequency-dependent impedances.
    #[serde(default)]
    pub impedance: ImpedanceMode,
    /// Dimensionless frequency of the constants (default 0.3), > 0.
    #[serde(default = "default_a0")]
    pub reference_a0: f64,
    /// Also the soil under the block's base.
    #[serde(default)]
    pub base_soil: bool,
}

fn default_profile() -> SoilProfile {
    SoilProfile::Homogeneous
}

/// Novak's charts are drawn for a0 = 0.3 (docs/theory.md §2.3, §2.5).
pub const DEFAULT_REFERENCE_A0: f64 = 0.3;

fn default_a0() -> f64 {
    DEFAULT_REFERENCE_A0
}

/// Tolerance for "inside the block's plan" (m): round-off of typed coordinates.
const PLAN_TOL_M: f64 = 1e-9;

/// A pile case's dynamic model at one soil G: what [`PileCase::assemble`] puts in its
/// [`Assembled`], and what a sweep solves at each G ([`PileCase::sweep_models`]).
#[derive(Clone, Debug, PartialEq)]
pub struct PileModel {
    /// M, C, K at the combined C.G. (at the reference `a0` for frequency-dependent piles).
    pub system: LinearSystem,
    /// `Z(ω)` at each harmonic when the piles' impedances are frequency dependent.
    pub frequency_dependent: Option<PileFoundation>,
}

impl PileModel {
    /// The block of mass matrix `mass` (DOFs `dof_names`) on the piles of `group`, plus the soil
    /// under the base `base_k`, `base_c` at the C.G. (zero when not included).
    fn new(
        group: &PileGroup,
        dof_names: &[String],
        mass: &DMatrix<f64>,
        base_k: Matrix6<f64>,
        base_c: Matrix6<f64>,
    ) -> Self {
        let frequency_dependent =
            (group.mode() == ImpedanceMode::FrequencyDependent).then(|| PileFoundation {
                group: group.clone(),
                mass: to_matrix6(mass),
                base_stiffness: base_k,
                base_damping: base_c,
            });
        PileModel {
            system: LinearSystem {
                dof_names: dof_names.to_vec(),
                mass: mass.clone(),
                damping: to_dmatrix(&(base_c + group.damping_at_cg())),
                stiffness: to_dmatrix(&(base_k + group.stiffness_at_cg())),
            },
            frequency_dependent,
        }
    }
}

/// The validated pile model with the block's assembly.
struct Validated {
    block_case: BlockCase,
    assembled: Assembled,
    group: PileGroup,
    /// The soil under the base at the C.G. (zero when not included).
    base_stiffness: Matrix6<f64>,
    base_damping: Matrix6<f64>,
    /// Dotted path of the JSON entry each pile comes from.
    origins: Vec<String>,
    base_included: bool,
}

fn to_dmatrix(m: &Matrix6<f64>) -> DMatrix<f64> {
    DMatrix::from_fn(6, 6, |i, j| m[(i, j)])
}

fn to_matrix6(m: &DMatrix<f64>) -> Matrix6<f64> {
    Matrix6::from_fn(|i, j| m[(i, j)])
}

impl PileCase {
    /// The block part of this case (its units, block, soil, loads and points).
    pub fn block_case(&self) -> BlockCase {
        BlockCase {
            version: self.version,
            name: self.name.clone(),
            description: self.description.clone(),
            units: self.units.clone(),
            block: self.block.clone(),
            soil: self.soil.clone(),
            neglect_products_of_inertia: self.neglect_products_of_inertia,
            loads: self.loads.clone(),
            points: self.points.clone(),
        }
    }

    /// The piles in SI with the dotted path of their JSON entry, or every problem found.
    fn piles_si(
        &self,
        cg_m: Vector3<f64>,
        problems: &mut Vec<InputProblem>,
    ) -> Vec<(Pile, String)> {
        let p = &self.piles;
        let d = &p.properties;
        let mut out = Vec::new();
        let origin = match p.layout_origin {
            LayoutOrigin::Case => [0.0, 0.0],
            LayoutOrigin::CombinedCg => [cg_m.x, cg_m.y],
        };
        let b = &self.block;
        let head_z = p.head_z.unwrap_or(b.centre[2] - b.depth / 2.0);
        if !head_z.is_finite() {
            problems.push(InputProblem::new("piles.head_z", "must be finite (m)"));
        }

        let mut entries: Vec<(String, Option<String>, [f64; 2], PilePropertiesSpec)> = Vec::new();
        for (i, s) in p.layout.iter().enumerate() {
            entries.push((
                format!("piles.layout[{i}]"),
                s.name.clone(),
                s.position,
                s.overrides(),
            ));
        }
        if let Some(g) = &p.grid {
            let mut ok = true;
            for (v, f) in [
                (g.rows, "piles.grid.rows"),
                (g.columns, "piles.grid.columns"),
            ] {
                if v == 0 {
                    problems.push(InputProblem::new(f, "must be at least 1"));
                    ok = false;
                }
            }
            if u64::from(g.rows) * u64::from(g.columns) > 10_000 {
                problems.push(InputProblem::new(
                    "piles.grid",
                    format!(
                        "{} × {} piles is more than the 10000 allowed",
                        g.rows, g.columns
                    ),
                ));
                ok = false;
            }
            for (n, s, f) in [
                (g.columns, g.spacing_x, "piles.grid.spacing_x"),
                (g.rows, g.spacing_y, "piles.grid.spacing_y"),
            ] {
                if n > 1 && !(s.is_finite() && s > 0.0) {
                    problems.push(InputProblem::new(
                        f,
                        format!("must be positive with more than one pile in that direction (got {s} m)"),
                    ));
                    ok = false;
                }
            }
            if g.centre.iter().any(|v| !v.is_finite()) {
                problems.push(InputProblem::new("piles.grid.centre", "must be finite (m)"));
                ok = false;
            }
            if ok {
                for r in 0..g.rows {
                    for c in 0..g.columns {
                        let x = g.centre[0]
                            + (f64::from(c) - 0.5 * f64::from(g.columns - 1)) * g.spacing_x;
                        let y = g.centre[1]
                            + (f64::from(r) - 0.5 * f64::from(g.rows - 1)) * g.spacing_y;
                        entries.push((
                            "piles.grid".into(),
                            None,
                            [x, y],
                            PilePropertiesSpec::default(),
                        ));
                    }
                }
            }
        }
        if entries.is_empty() && problems.iter().all(|p| !p.field.starts_with("piles.grid")) {
            problems.push(InputProblem::new(
                "piles.layout",
                "there must be at least one pile (in piles.layout or piles.grid)",
            ));
        }

        let (hx, hy) = (b.size_x / 2.0, b.size_y / 2.0);
        for (n, (field, name, pos, over)) in entries.into_iter().enumerate() {
            let grid = field == "piles.grid";
            let at = |key: &str| -> String {
                if grid {
                    format!("piles.properties.{key}")
                } else {
                    format!("{field}.{key}")
                }
            };
            let mut num = |v: Option<f64>,
                           dv: Option<f64>,
                           key: &str,
                           unit: &str,
                           ok: &dyn Fn(f64) -> bool,
                           rule: &str|
             -> f64 {
                let (value, path) = match (v, dv) {
                    (Some(v), _) => (v, format!("{field}.{key}")),
                    (None, Some(v)) => (v, format!("piles.properties.{key}")),
                    (None, None) => {
                        problems.push(InputProblem::new(
                            at(key),
                            format!("no {key} is given here or in piles.properties ({unit})"),
                        ));
                        return f64::NAN;
                    }
                };
                if !(value.is_finite() && ok(value)) {
                    problems.push(InputProblem::new(
                        path,
                        format!("must be {rule} (got {value} {unit})"),
                    ));
                }
                value
            };
            let pos_ok = |v: f64| v > 0.0;
            let radius = num(over.radius, d.radius, "radius", "m", &pos_ok, "positive");
            let length = num(over.length, d.length, "length", "m", &pos_ok, "positive");
            let e = num(
                over.youngs_modulus,
                d.youngs_modulus,
                "youngs_modulus",
                "Pa",
                &pos_ok,
                "positive",
            );
            let nu = num(
                over.poisson_ratio,
                d.poisson_ratio,
                "poisson_ratio",
                "",
                &|v| v > -1.0 && v <= 0.5,
                "greater than −1 and at most 0.5",
            );
            let rho = num(
                over.density,
                d.density,
                "density",
                "kg/m³",
                &|v| v >= 0.0,
                "at least 0",
            );
            let tip = over.tip.or(d.tip).unwrap_or_else(|| {
                problems.push(InputProblem::new(
                    at("tip"),
                    "no tip is given here or in piles.properties (hinged, fixed, free or static)",
                ));
                PileTip::Hinged
            });
            let axial_tip = over.axial_tip.or(d.axial_tip).unwrap_or_else(|| {
                problems.push(InputProblem::new(
                    at("axial_tip"),
                    "no axial_tip is given here or in piles.properties (floating or end_bearing)",
                ));
                AxialTip::Floating
            });
            if pos.iter().any(|v| !v.is_finite()) {
                problems.push(InputProblem::new(
                    format!("{field}.position"),
                    "must be finite (m)",
                ));
            }
            let x = origin[0] + pos[0];
            let y = origin[1] + pos[1];
            let (cx, cy) = (b.centre[0], b.centre[1]);
            if (x - cx).abs() > hx + PLAN_TOL_M || (y - cy).abs() > hy + PLAN_TOL_M {
                problems.push(InputProblem::new(
                    if grid { "piles.grid".to_string() } else { format!("{field}.position") },
                    format!(
                        "the pile head at ({x:.4}, {y:.4}) m (case coordinates) lies outside the block's plan, x in [{:.4}, {:.4}] m and y in [{:.4}, {:.4}] m",
                        cx - hx,
                        cx + hx,
                        cy - hy,
                        cy + hy
                    ),
                ));
            }
            if out.iter().any(|(q, _): &(Pile, String)| {
                (q.head_m.x - x).abs() < PLAN_TOL_M && (q.head_m.y - y).abs() < PLAN_TOL_M
            }) {
                problems.push(InputProblem::new(
                    if grid {
                        "piles.grid".to_string()
                    } else {
                        format!("{field}.position")
                    },
                    format!("two piles have their heads at ({x:.4}, {y:.4}) m"),
                ));
            }
            out.push((
                Pile {
                    name: name.unwrap_or_else(|| format!("pile {}", n + 1)),
                    head_m: Vector3::new(x, y, head_z),
                    radius_m: radius,
                    length_m: length,
                    youngs_modulus_pa: e,
                    poisson_ratio: nu,
                    density_kg_m3: rho,
                    tip,
                    axial_tip,
                },
                field,
            ));
        }
        if !(p.soil_damping_ratio.is_finite() && p.soil_damping_ratio >= 0.0) {
            problems.push(InputProblem::new(
                "piles.soil_damping_ratio",
                format!("must be at least 0 (got {})", p.soil_damping_ratio),
            ));
        }
        if !(p.reference_a0.is_finite() && p.reference_a0 > 0.0) {
            problems.push(InputProblem::new(
                "piles.reference_a0",
                format!(
                    "must be positive (got {}); the plane-strain soil has no static stiffness, so Novak's constants need a0 > 0",
                    p.reference_a0
                ),
            ));
        }
        out
    }

    fn validate(&self) -> Result<Validated, Vec<InputProblem>> {
        let block_case = self.block_case();
        let mut problems = Vec::new();
        // The block part: its own validation names the same fields (version included).
        let (assembled, cg) = match block_case.assemble_with_cg() {
            Ok((s, cg)) => (Some(s), cg),
            Err(p) => {
                problems.extend(p);
                (None, Vector3::zeros())
            }
        };
        let piles = self.piles_si(cg, &mut problems);
        let Some(mut assembled) = assembled else {
            return Err(problems);
        };
        if !problems.is_empty() {
            return Err(problems);
        }
        let soil = PileSoilProperties {
            shear_modulus_pa: self.soil.shear_modulus,
            poisson_ratio: self.soil.poisson_ratio,
            density_kg_m3: self.soil.density,
            damping_ratio: self.piles.soil_damping_ratio,
            profile: self.piles.soil_profile,
        };
        let (piles, origins): (Vec<Pile>, Vec<String>) = piles.into_iter().unzip();
        let group = PileGroup::new(
            piles,
            soil,
            cg,
            self.piles.impedance,
            self.piles.reference_a0,
        )
        .map_err(|e| {
            vec![InputProblem::new(
                origins
                    .get(e.pile)
                    .cloned()
                    .unwrap_or_else(|| "piles".into()),
                format!("Novak's constants could not be computed: {}", e.error),
            )]
        })?;

        // Supports: the piles, plus the soil under the base when asked for.
        let base_k = to_matrix6(&assembled.system.stiffness);
        let base_c = to_matrix6(&assembled.system.damping);
        let (base_k, base_c) = if self.piles.base_soil {
            (base_k, base_c)
        } else {
            (Matrix6::zeros(), Matrix6::zeros())
        };
        let model = PileModel::new(
            &group,
            &assembled.system.dof_names,
            &assembled.system.mass,
            base_k,
            base_c,
        );
        assembled.system = model.system;
        if let Some(foundation) = model.frequency_dependent {
            assembled.frequency_dependent = Some(Box::new(foundation));
        }
        // Pile heads as output points.
        let heads: Vec<_> = group
            .piles()
            .iter()
            .zip(group.heads())
            .map(|(p, h)| {
                let r = p.head_m - cg;
                super::ResponsePoint {
                    name: format!("{} head", p.name),
                    position_m: [r.x, r.y, r.z],
                    map: to_dmatrix(&h.transform),
                }
            })
            .collect();
        assembled.points.extend(heads);
        Ok(Validated {
            block_case,
            assembled,
            group,
            base_stiffness: base_k,
            base_damping: base_c,
            origins,
            base_included: self.piles.base_soil,
        })
    }

    /// Build M, C, K, the loads and the output points, or list every problem with the input.
    ///
    /// Output points: those of the block case (combined C.G., units, block C.G., base centre,
    /// corners, the case's `points`), then every pile head (`<name> head`).
    pub fn assemble(&self) -> Result<Assembled, Vec<InputProblem>> {
        self.validate().map(|v| v.assembled)
    }

    /// This case's model at each soil shear modulus in `shear_moduli_pa` (Pa), everything else as
    /// given: what a sweep over G solves. The case is validated and its block part assembled
    /// once; per G only what depends on G is redone: the pile group (Novak's constants depend on
    /// `E_p/G`) and the soil under the base, whose springs (seed Table A1.1) are proportional to G
    /// and whose dashpots `D·2√(k m)` to `√G` (the damping ratios D involve ρ and ν, not G).
    /// `None` at a G ≤ 0 or where the piles' constants cannot be computed. The models are those
    /// of [`PileCase::assemble`] with the soil's G set to each value (tested).
    pub fn sweep_models(
        &self,
        shear_moduli_pa: &[f64],
    ) -> Result<Vec<Option<PileModel>>, Vec<InputProblem>> {
        let v = self.validate()?;
        let g0 = self.soil.shear_modulus;
        Ok(shear_moduli_pa
            .iter()
            .map(|&g| {
                if !(g > 0.0 && g.is_finite()) {
                    return None;
                }
                let ratio = g / g0;
                let base_k = v.base_stiffness * ratio;
                let base_c = v.base_damping * ratio.sqrt();
                let soil = PileSoilProperties {
                    shear_modulus_pa: g,
                    ..*v.group.soil()
                };
                let group = PileGroup::new(
                    v.group.piles().to_vec(),
                    soil,
                    v.group.cg_m(),
                    v.group.mode(),
                    v.group.reference_a0(),
                )
                .ok()?;
                Some(PileModel::new(
                    &group,
                    &v.assembled.system.dof_names,
                    &v.assembled.system.mass,
                    base_k,
                    base_c,
                ))
            })
            .collect())
    }

    /// The validated pile group (Novak's constants, head matrices, transforms to the C.G.).
    pub fn pile_group(&self) -> Result<PileGroup, Vec<InputProblem>> {
        self.validate().map(|v| v.group)
    }

    /// Force and moment the cap applies to each pile head, `(pile name, steady state with rows
    /// Fx Fy Fz Mx My Mz in N and N·m)`, from the steady state of the C.G. of this case: per
    /// harmonic in its `harmonics`, and as a time history through
    /// [`SteadyState::time_history`] ([`PileGroup::head_forces`]).
    pub fn pile_head_forces(
        &self,
        cg: &SteadyState,
    ) -> Result<Vec<(String, SteadyState)>, SolveError> {
        let group = self.pile_group().map_err(SolveError::Invalid)?;
        let forces = group.head_forces(cg)?;
        Ok(group
            .piles()
            .iter()
            .map(|p| p.name.clone())
            .zip(forces)
            .collect())
    }

    /// Kind-specific report sections: the block case's `mass_properties` (and `soil_constants`
    /// when `base_soil`), `pile_constants`, `pile_group` and `pile_head_forces`. Empty when the
    /// case does not validate (the report then carries the problems). The head forces need the
    /// steady state at the C.G., solved here; [`PileCase::report_extras_given`] takes one already
    /// solved.
    pub fn report_extras(&self) -> serde_json::Map<String, serde_json::Value> {
        self.extras(None)
    }

    /// [`PileCase::report_extras`] with the head forces from `steady_state`, this case's steady
    /// state at the combined C.G. (an [`crate::analysis::Analysis`]'s), instead of a second solve.
    pub fn report_extras_given(
        &self,
        steady_state: &SteadyState,
    ) -> serde_json::Map<String, serde_json::Value> {
        self.extras(Some(steady_state))
    }

    fn extras(&self, given: Option<&SteadyState>) -> serde_json::Map<String, serde_json::Value> {
        let mut out = serde_json::Map::new();
        let Ok(v) = self.validate() else {
            return out;
        };
        let block = v.block_case.report_extras();
        for (k, val) in block {
            if k == "mass_properties" || v.base_included {
                out.insert(k, val);
            }
        }
        let g = &v.group;
        let soil = g.soil();
        let rows6 = |m: &Matrix6<f64>| -> Value {
            (0..6)
                .map(|r| (0..6).map(|c| m[(r, c)]).collect::<Vec<f64>>())
                .collect::<Vec<_>>()
                .into()
        };
        let constants: Vec<Value> = g
            .piles()
            .iter()
            .zip(g.heads())
            .zip(&v.origins)
            .map(|((p, h), origin)| {
                let c = &h.constants;
                let (k, d) = (&h.stiffness, &h.damping);
                let r = p.head_m - g.cg_m();
                json!({
                    "name": p.name,
                    "from": origin,
                    "head_m": [p.head_m.x, p.head_m.y, p.head_m.z],
                    "head_from_cg_m": [r.x, r.y, r.z],
                    "radius_m": p.radius_m,
                    "length_m": p.length_m,
                    "slenderness_l_over_r0": p.length_m / p.radius_m,
                    "modulus_ratio_ep_over_g": p.youngs_modulus_pa / soil.shear_modulus_pa,
                    "tip": p.tip,
                    "axial_tip": p.axial_tip,
                    "a0": c.a0,
                    "f7_1": c.f7_1, "f7_2": c.f7_2,
                    "f9_1": c.f9_1, "f9_2": c.f9_2,
                    "f11_1": c.f11_1, "f11_2": c.f11_2,
                    "f18_1": c.f18_1, "f18_2": c.f18_2,
                    "fT_1": c.ft_1, "fT_2": c.ft_2,
                    "head_stiffness": {
                        "k_x_n_m": k[(0, 0)], "k_y_n_m": k[(1, 1)], "k_z_n_m": k[(2, 2)],
                        "s_x_nm_rad": k[(3, 3)], "s_y_nm_rad": k[(4, 4)], "s_z_nm_rad": k[(5, 5)],
                        "k_x_theta_y_n_rad": k[(0, 4)], "k_y_theta_x_n_rad": k[(1, 3)],
                    },
                    "head_damping": {
                        "c_x_ns_m": d[(0, 0)], "c_y_ns_m": d[(1, 1)], "c_z_ns_m": d[(2, 2)],
                        "h_x_nms_rad": d[(3, 3)], "h_y_nms_rad": d[(4, 4)], "h_z_nms_rad": d[(5, 5)],
                        "c_x_theta_y_ns_rad": d[(0, 4)], "c_y_theta_x_ns_rad": d[(1, 3)],
                    },
                })
            })
            .collect();
        out.insert("pile_constants".into(), Value::Array(constants));
        out.insert(
            "pile_group".into(),
            json!({
                "impedance": g.mode(),
                "reference_a0": g.reference_a0(),
                "soil_profile": soil.profile,
                "soil_damping_ratio": soil.damping_ratio,
                "soil_shear_wave_velocity_m_s": soil.shear_wave_velocity_m_s(),
                "base_soil_included": v.base_included,
                "stiffness_at_cg": rows6(&g.stiffness_at_cg()),
                "damping_at_cg": rows6(&g.damping_at_cg()),
                "dof_order": ["p", "q", "r", "theta_x", "theta_y", "theta_z"],
            }),
        );
        // The head forces need the steady state of the C.G.
        let forces = match given {
            Some(steady_state) => g.head_forces(steady_state),
            None => {
                let mut options = AnalysisOptions::sweep();
                options.points = false;
                analyze_assembled(&v.assembled, &options)
                    .and_then(|a| g.head_forces(&a.steady_state))
            }
        };
        match forces {
            Ok(forces) => {
                let list: Vec<Value> = g
                    .piles()
                    .iter()
                    .zip(forces)
                    .map(|(p, f)| {
                        let comps: Vec<Value> = f
                            .amplitudes()
                            .into_iter()
                            .map(|a| {
                                let unit = if a.dof.starts_with('F') { "N" } else { "N·m" };
                                json!({
                                    "component": a.dof, "unit": unit, "mean": a.mean,
                                    "min": a.min, "max": a.max, "max_abs": a.max_abs,
                                    "half_peak_to_peak": a.half_peak_to_peak, "rms": a.rms,
                                })
                            })
                            .collect();
                        json!({"name": p.name, "components": comps})
                    })
                    .collect();
                out.insert(
                    "pile_head_forces".into(),
                    json!({
                        "convention": "force and moment applied by the cap to the pile head, global axes (z up; Fz > 0 pulls the pile up); dynamic loads only, no dead weight",
                        "piles": list,
                    }),
                );
            }
            Err(e) => {
                out.insert("pile_head_forces".into(), json!({"error": e.to_string()}));
            }
        }
        out
    }
}
