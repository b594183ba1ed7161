//! The field schema of the case format: what every field of every case kind holds, declared once.
//!
//! Each [`FieldSchema`] is addressed by a path pattern, the dotted path of [`super::path`] with
//! its list indices wildcarded (`soil.shear_modulus`, `units[].mass`, `units[].position[]`,
//! `loads[].law.table.values[]`, `stiffness[][]`), and gives the field's [`Kind`] (a number of a
//! physical [`Quantity`], text, a check box, one of fixed [`Choice`]s, or a group of fields), a
//! label in words, help where there is some, and the [`Bounds`] validation puts on a number.
//! [`field`] finds the entry of a concrete path (`units[2].mass`).
//!
//! The three kinds' fields do not collide (a top-level `mass` is a general system's matrix, a
//! unit's is `units[].mass`), so one table serves them all. Everything is SI: the unit labels and
//! the kgf conversion the page shows are the page's, keyed by [`Quantity`]. The tables are static
//! data (the page's wasm carries them as they are).

use super::path;
use super::schema_machines::fields;

/// The physical dimension of a number, in SI.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// Length or coordinate (m).
    Length,
    /// Mass (kg).
    Mass,
    /// Mass moment of inertia (kg·m²).
    Inertia,
    /// Soil shear modulus or pile Young's modulus (Pa).
    Modulus,
    /// Mass density (kg/m³).
    Density,
    /// Force (N).
    Force,
    /// Moment (N·m).
    Moment,
    /// A dimensionless number (Poisson's ratio, damping ratio, a0).
    Ratio,
    /// Crank angle (degrees).
    AngleDeg,
    /// Phase angle (rad).
    AngleRad,
    /// Machine speed (rpm).
    SpeedRpm,
    /// Time or period (s).
    Time,
    /// Circular frequency (rad/s).
    OmegaRadS,
    /// Frequency (Hz).
    Hz,
    /// A whole count (rows, columns, the format version).
    Count,
    /// A number in units the case sets itself: a general system's matrix entries (model units), a
    /// load law's values (N or N·m, or kgf and kgf·m by the law's `unit`).
    Plain,
    // Quantities of results only (the report's support constants):
    /// A translational spring (N/m).
    Stiffness,
    /// A rotational spring (N·m/rad).
    RotationalStiffness,
    /// A sliding–rocking cross spring (N/rad).
    CouplingStiffness,
    /// A translational dashpot (N·s/m).
    Dashpot,
    /// A rotational dashpot (N·m·s/rad).
    RotationalDashpot,
    /// A sliding–rocking cross dashpot (N·s/rad).
    CouplingDashpot,
    /// A wave velocity (m/s).
    Velocity,
}

/// One value of an enumeration: its JSON text and what it means.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Choice {
    /// The JSON string (`hinged`).
    pub value: &'static str,
    /// In words (`hinged tip`).
    pub label: &'static str,
}

/// One end of a number's range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bound {
    /// The limit (SI).
    pub value: f64,
    /// Whether the limit itself is allowed.
    pub inclusive: bool,
}

/// The range validation accepts for a number (beyond being finite); `None` ends are open.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// The smallest value, if any.
    pub lower: Option<Bound>,
    /// The largest value, if any.
    pub upper: Option<Bound>,
}

impl Bounds {
    /// Bounds from `(value, inclusive)` ends.
    pub const fn new(lower: Option<(f64, bool)>, upper: Option<(f64, bool)>) -> Self {
        const fn bound(end: Option<(f64, bool)>) -> Option<Bound> {
            match end {
                Some((value, inclusive)) => Some(Bound { value, inclusive }),
                None => None,
            }
        }
        Bounds {
            lower: bound(lower),
            upper: bound(upper),
        }
    }

    /// Whether `v` lies in the range.
    pub fn contains(&self, v: f64) -> bool {
        let above = self
            .lower
            .is_none_or(|b| v > b.value || b.inclusive && v == b.value);
        let below = self
            .upper
            .is_none_or(|b| v < b.value || b.inclusive && v == b.value);
        above && below
    }
}

/// `v > 0`.
pub(super) const POSITIVE: Bounds = Bounds::new(Some((0.0, false)), None);
/// `v ≥ 0`.
pub(super) const NON_NEGATIVE: Bounds = Bounds::new(Some((0.0, true)), None);
/// `v ≥ 1` (a count of piles).
const AT_LEAST_ONE: Bounds = Bounds::new(Some((1.0, true)), None);
/// Soil Poisson's ratio: `0 ≤ ν < 0.5` (seed Table A1.1 needs 1 − ν > 0 and 7 − 8ν > 0).
const SOIL_POISSON: Bounds = Bounds::new(Some((0.0, true)), Some((0.5, false)));
/// Pile Poisson's ratio: `−1 < ν_p ≤ 0.5`.
const PILE_POISSON: Bounds = Bounds::new(Some((-1.0, false)), Some((0.5, true)));
/// The format version this build reads.
const VERSION: Bounds = Bounds::new(
    Some((super::FORMAT_VERSION as f64, true)),
    Some((super::FORMAT_VERSION as f64, true)),
);

/// What a field holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// An object, or a list: a group of fields, whose own entries (`path.key`, `path[]`) say what
    /// they hold.
    Group,
    /// A number of this quantity.
    Number(Quantity),
    /// Free text (a name, a description).
    Text,
    /// `true` or `false`.
    Bool,
    /// One of these JSON strings.
    Choice(&'static [Choice]),
}

/// One field of the case format.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FieldSchema {
    /// The path pattern: a dotted path with its list indices wildcarded (`units[].mass`).
    pub path: &'static str,
    /// Label in words, without a unit (`Shear modulus G`).
    pub label: &'static str,
    /// What it is and where its formula comes from, where there is more to say than the label.
    pub help: Option<&'static str>,
    /// What it holds.
    pub kind: Kind,
    /// For a number, the range validation accepts (beyond finite), where it has one.
    pub bounds: Option<&'static Bounds>,
}

impl FieldSchema {
    /// The quantity of a number field.
    pub fn quantity(&self) -> Option<Quantity> {
        match self.kind {
            Kind::Number(q) => Some(q),
            _ => None,
        }
    }

    /// The choices of an enumeration (empty for any other field).
    pub fn choices(&self) -> &'static [Choice] {
        match self.kind {
            Kind::Choice(c) => c,
            _ => &[],
        }
    }
}

/// The schema entry of a concrete path (`units[2].mass` → the entry `units[].mass`), or `None`
/// for a field the case format does not have (or a malformed path).
pub fn field(path: &str) -> Option<&'static FieldSchema> {
    let pattern = path::pattern(path)?;
    fields().find(|f| f.path == pattern)
}

const fn entry(path: &'static str, label: &'static str, kind: Kind) -> FieldSchema {
    FieldSchema {
        path,
        label,
        help: None,
        kind,
        bounds: None,
    }
}

pub(super) const fn group(path: &'static str, label: &'static str) -> FieldSchema {
    entry(path, label, Kind::Group)
}

const fn group_help(path: &'static str, label: &'static str, help: &'static str) -> FieldSchema {
    FieldSchema {
        help: Some(help),
        ..group(path, label)
    }
}

const fn num(path: &'static str, label: &'static str, quantity: Quantity) -> FieldSchema {
    entry(path, label, Kind::Number(quantity))
}

pub(super) const fn bounded(
    path: &'static str,
    label: &'static str,
    quantity: Quantity,
    bounds: &'static Bounds,
) -> FieldSchema {
    FieldSchema {
        bounds: Some(bounds),
        ..num(path, label, quantity)
    }
}

pub(super) const fn text(path: &'static str, label: &'static str) -> FieldSchema {
    entry(path, label, Kind::Text)
}

pub(super) const fn flag(path: &'static str, label: &'static str) -> FieldSchema {
    entry(path, label, Kind::Bool)
}

const fn choice(path: &'static str, label: &'static str, c: &'static [Choice]) -> FieldSchema {
    entry(path, label, Kind::Choice(c))
}

const fn c(value: &'static str, label: &'static str) -> Choice {
    Choice { value, label }
}

/// `kind`: the case's model.
const KINDS: &[Choice] = &[
    c("general", "general n-DOF system"),
    c("block", "block on soil"),
    c("piles", "block on piles"),
];
/// `loads[].direction`: [`crate::block::LoadDirection`].
const DIRECTIONS: &[Choice] = &[
    c("fx", "Fx, force along x"),
    c("fy", "Fy, force along y"),
    c("fz", "Fz, force along z (up)"),
    c("mx", "Mx, moment about x"),
    c("my", "My, moment about y"),
    c("mz", "Mz, moment about z"),
];
/// A law's `unit`: [`super::law::ValueUnit`].
const VALUE_UNITS: &[Choice] = &[c("SI", "SI (N, N·m)"), c("kgf", "kgf (kgf, kgf·m)")];
/// `soil.inertia_axes`: [`crate::block::SoilInertiaAxes`].
const INERTIA_AXES: &[Choice] = &[
    c("combined_cg", "through the combined C.G. (seed)"),
    c("base", "through the base centre (Richart)"),
];
/// `soil.model`: [`crate::block::SoilModel`].
const SOIL_MODELS: &[Choice] = &[
    c("richart_lysmer", "Richart–Lysmer equivalent disk (seed)"),
    c("gazetas_1991", "Gazetas (1991) rectangle"),
    c("pais_kausel_1988", "Pais & Kausel (1988) rectangle"),
    c("veletsos_verbic_1973", "Veletsos & Verbic (1973) disks"),
];
/// `soil.impedance`: [`crate::piles::ImpedanceMode`].
const SOIL_IMPEDANCES: &[Choice] = &[
    c("constant", "constant (at the reference frequency)"),
    c(
        "frequency_dependent",
        "frequency dependent (at every harmonic)",
    ),
];
/// A pile's `tip`: [`crate::piles::PileTip`].
const PILE_TIPS: &[Choice] = &[
    c("hinged", "hinged tip"),
    c("fixed", "fixed tip"),
    c("free", "free tip"),
    c("static", "static load (hinged tip, pile inertia neglected)"),
];
/// A pile's `axial_tip`: [`crate::novak::AxialTip`].
const AXIAL_TIPS: &[Choice] = &[
    c("floating", "floating (tip on soil)"),
    c("end_bearing", "end bearing (tip on a rigid stratum)"),
];
/// `piles.layout_origin`: [`super::piles::LayoutOrigin`].
const LAYOUT_ORIGINS: &[Choice] = &[
    c("case", "case coordinates"),
    c("combined_cg", "combined C.G. in plan"),
];
/// `piles.soil_profile`: [`crate::novak::SoilProfile`].
const SOIL_PROFILES: &[Choice] = &[
    c("homogeneous", "homogeneous (G constant)"),
    c("parabolic", "parabolic (G ∝ √depth, G at the tip)"),
];
/// `piles.impedance`: [`crate::piles::ImpedanceMode`].
const IMPEDANCES: &[Choice] = &[
    c(
        "constant",
        "constant (Novak's constants at the reference a0)",
    ),
    c(
        "frequency_dependent",
        "frequency dependent (at every harmonic)",
    ),
];

/// Help of `units`.
const UNITS_HELP: &str = "Each unit's mass and the position of its C.G. (m, z up, any origin). Point masses unless an own inertia is given. Seed Appendix 3.";
/// Help of `block`.
const BLOCK_HELP: &str = "Rigid rectangular concrete block. Its own inertia follows from its dimensions (solid prism); the combined C.G. and the full inertia tensor of units + block are derived (seed Eq. 4).";
/// Help of `block.top_centre`.
const BLOCK_TOP_HELP: &str = "Where the block is: the centre of its top face. The block's centre is half its depth below, so a change of depth keeps the top where it is and moves the centre.";
/// Help of `block.centre`.
const BLOCK_CENTRE_HELP: &str =
    "The block's centre, given directly: it stays where it is when the depth changes.";
/// Help of `block.mass`.
const BLOCK_MASS_HELP: &str = "The block's mass, given directly: it does not follow the dimensions, and is flagged when it differs from them at 2400 kg/m³ by more than 10 %. Give a density instead for a mass that follows the dimensions.";
/// Help of `soil`.
const SOIL_HELP: &str = "Elastic half-space under the base: springs and dashpots of the six modes, from the equivalent-radius formulas of seed Table A1.1 (Richart, Lysmer, Hall) or from Gazetas (1991), Pais & Kausel (1988) for the rectangle, or Veletsos & Verbic (1973) for the equivalent disks.";
/// Help of `soil.reference_frequency_hz`.
const SOIL_REFERENCE_HELP: &str = "Where a frequency-dependent model's springs and dashpots are taken for the modes (and for the steady state when constant). Default: the lowest load harmonic of at least 1 % of its load's largest.";
/// Help of `points`.
const POINTS_HELP: &str =
    "Named points whose motion is computed from the C.G. motion by seed Eq. 1.";
/// Help of `loads`.
const LOADS_HELP: &str = "Load components at their points of application, each with its own period: constants, harmonic terms, or tables sampled over one period (crank angle at a speed). Moved to the C.G. by M += r × F.";
/// Help of `loads[].law`.
const LOADS_LAW_HELP: &str = "Constant, harmonic terms, or a table of values over one period. Table values are one per line; paste CSV or spreadsheet columns (the last column is used).";
/// Help of `piles`.
const PILES_HELP: &str = "Pile heads in plan and pile properties; each pile's head stiffness and damping from Novak's constants (seed Table A2.1), moved to the C.G. by TᵀKT and summed.";

/// Label of `units[].inertia`: the matrix shows no unit of its own, so its title says it.
const INERTIA_LABEL: &str =
    "Own inertia tensor about its C.G. (kg·m²; diagonal ∫(y²+z²)dm…, off-diagonal −∫xy dm…)";

use Quantity as Q;

/// Every field of every case kind, one per line (a table, not formatted as code). The rows of a
/// matrix have no entry of their own: the matrix (`stiffness`) and its entries (`stiffness[][]`)
/// do.
#[rustfmt::skip]
pub static FIELDS: &[FieldSchema] = &[
    // Every kind.
    choice("kind", "Kind", KINDS),
    bounded("version", "Format version", Q::Count, &VERSION),
    text("name", "Name"),
    text("description", "Description"),
    // A general system (case::general).
    group("dof_names", "DOF names (comma-separated)"),
    text("dof_names[]", "DOF name"),
    group("mass", "Mass"),
    num("mass[][]", "Entry of M", Q::Plain),
    group("damping", "Damping"),
    num("damping[][]", "Entry of C", Q::Plain),
    group("stiffness", "Stiffness"),
    num("stiffness[][]", "Entry of K", Q::Plain),
    text("loads[].dof", "DOF"),
    // A block on soil (case::block), and the block of a pile case.
    group_help("units", "Machine units", UNITS_HELP),
    group("units[]", "Unit"),
    text("units[].name", "Name"),
    bounded("units[].mass", "Mass", Q::Mass, &POSITIVE),
    group("units[].position", "Position"),
    num("units[].position[]", "Coordinate", Q::Length),
    group("units[].inertia", INERTIA_LABEL),
    num("units[].inertia[][]", "Entry of the inertia tensor", Q::Inertia),
    group_help("block", "Foundation block", BLOCK_HELP),
    bounded("block.size_x", "Size x", Q::Length, &POSITIVE),
    bounded("block.size_y", "Size y", Q::Length, &POSITIVE),
    bounded("block.depth", "Depth", Q::Length, &POSITIVE),
    group_help("block.top_centre", "Centre of the top face", BLOCK_TOP_HELP),
    num("block.top_centre[]", "Coordinate", Q::Length),
    group_help("block.centre", "Centre (given directly)", BLOCK_CENTRE_HELP),
    num("block.centre[]", "Coordinate", Q::Length),
    FieldSchema {
        help: Some(BLOCK_MASS_HELP),
        ..bounded("block.mass", "Mass (given directly)", Q::Mass, &POSITIVE)
    },
    bounded("block.density", "Density ρ", Q::Density, &POSITIVE),
    group_help("soil", "Soil", SOIL_HELP),
    bounded("soil.shear_modulus", "Shear modulus G", Q::Modulus, &POSITIVE),
    bounded("soil.poisson_ratio", "Poisson's ratio ν", Q::Ratio, &SOIL_POISSON),
    bounded("soil.density", "Density ρ", Q::Density, &POSITIVE),
    choice("soil.inertia_axes", "Inertia axes", INERTIA_AXES),
    choice("soil.model", "Soil model", SOIL_MODELS),
    choice("soil.impedance", "Soil impedance", SOIL_IMPEDANCES),
    bounded("soil.damping_ratio", "Material damping ratio D", Q::Ratio, &NON_NEGATIVE),
    FieldSchema {
        help: Some(SOIL_REFERENCE_HELP),
        ..bounded("soil.reference_frequency_hz", "Reference frequency", Q::Hz, &POSITIVE)
    },
    flag("neglect_products_of_inertia", "Neglect products of inertia"),
    text("loads[].point", "Point"),
    num("loads[].point[]", "Coordinate", Q::Length),
    choice("loads[].direction", "Direction", DIRECTIONS),
    group_help("points", "Output points", POINTS_HELP),
    group("points[]", "Point"),
    text("points[].name", "Name"),
    group("points[].position", "Position"),
    num("points[].position[]", "Coordinate", Q::Length),
    // Loads of every kind, and their time laws (case::law).
    group_help("loads", "Loads", LOADS_HELP),
    group("loads[]", "Load"),
    text("loads[].name", "Name"),
    group_help("loads[].law", "Time law", LOADS_LAW_HELP),
    num("loads[].law.constant", "Constant", Q::Plain),
    group("loads[].law.harmonics", "Harmonics"),
    group("loads[].law.harmonics[]", "Harmonic"),
    bounded("loads[].law.harmonics[].omega_rad_s", "ω", Q::OmegaRadS, &POSITIVE),
    bounded("loads[].law.harmonics[].freq_hz", "Frequency", Q::Hz, &POSITIVE),
    num("loads[].law.harmonics[].cos", "Cos", Q::Plain),
    num("loads[].law.harmonics[].sin", "Sin", Q::Plain),
    bounded("loads[].law.harmonics[].amplitude", "Amplitude", Q::Plain, &NON_NEGATIVE),
    num("loads[].law.harmonics[].phase_rad", "Phase lag", Q::AngleRad),
    choice("loads[].law.harmonics[].unit", "Unit", VALUE_UNITS),
    group("loads[].law.table", "Table"),
    bounded("loads[].law.table.period_s", "Period", Q::Time, &POSITIVE),
    bounded("loads[].law.table.period_deg", "Period (crank angle)", Q::AngleDeg, &POSITIVE),
    bounded("loads[].law.table.speed_rpm", "Speed", Q::SpeedRpm, &POSITIVE),
    bounded("loads[].law.table.step_s", "Step", Q::Time, &POSITIVE),
    bounded("loads[].law.table.step_deg", "Step (crank angle)", Q::AngleDeg, &POSITIVE),
    choice("loads[].law.table.unit", "Unit", VALUE_UNITS),
    group("loads[].law.table.values", "Values"),
    num("loads[].law.table.values[]", "Value", Q::Plain),
    // A block on piles (case::piles).
    group_help("piles", "Piles", PILES_HELP),
    group("piles.properties", "Properties"),
    bounded("piles.properties.radius", "Radius r₀", Q::Length, &POSITIVE),
    bounded("piles.properties.length", "Length L", Q::Length, &POSITIVE),
    bounded("piles.properties.youngs_modulus", "Young's modulus Eₚ", Q::Modulus, &POSITIVE),
    bounded("piles.properties.poisson_ratio", "Poisson's ratio ν", Q::Ratio, &PILE_POISSON),
    bounded("piles.properties.density", "Density ρ", Q::Density, &NON_NEGATIVE),
    choice("piles.properties.tip", "Tip", PILE_TIPS),
    choice("piles.properties.axial_tip", "Axial tip", AXIAL_TIPS),
    group("piles.layout", "Layout"),
    group("piles.layout[]", "Pile"),
    text("piles.layout[].name", "Name"),
    group("piles.layout[].position", "Position"),
    num("piles.layout[].position[]", "Coordinate", Q::Length),
    bounded("piles.layout[].radius", "Radius r₀", Q::Length, &POSITIVE),
    bounded("piles.layout[].length", "Length L", Q::Length, &POSITIVE),
    bounded("piles.layout[].youngs_modulus", "Young's modulus Eₚ", Q::Modulus, &POSITIVE),
    bounded("piles.layout[].poisson_ratio", "Poisson's ratio ν", Q::Ratio, &PILE_POISSON),
    bounded("piles.layout[].density", "Density ρ", Q::Density, &NON_NEGATIVE),
    choice("piles.layout[].tip", "Tip", PILE_TIPS),
    choice("piles.layout[].axial_tip", "Axial tip", AXIAL_TIPS),
    group("piles.grid", "Grid"),
    bounded("piles.grid.rows", "Rows", Q::Count, &AT_LEAST_ONE),
    bounded("piles.grid.columns", "Columns", Q::Count, &AT_LEAST_ONE),
    num("piles.grid.spacing_x", "Spacing x", Q::Length),
    num("piles.grid.spacing_y", "Spacing y", Q::Length),
    group("piles.grid.centre", "Centre"),
    num("piles.grid.centre[]", "Coordinate", Q::Length),
    choice("piles.layout_origin", "Layout origin", LAYOUT_ORIGINS),
    num("piles.head_z", "Head z", Q::Length),
    choice("piles.soil_profile", "Soil profile", SOIL_PROFILES),
    bounded("piles.soil_damping_ratio", "Soil damping ratio", Q::Ratio, &NON_NEGATIVE),
    choice("piles.impedance", "Impedance", IMPEDANCES),
    bounded("piles.reference_a0", "Reference a0", Q::Ratio, &POSITIVE),
    flag("piles.base_soil", "Base soil"),
];

/// Every path of a case document that names a field (objects, lists and leaves) with its value:
/// all but the root and the rows of a matrix (a list in a list: a matrix is named, and its
/// entries, not its rows). What the schema must cover.
pub fn field_paths(doc: &serde_json::Value) -> Vec<(String, &serde_json::Value)> {
    fn walk<'a>(
        v: &'a serde_json::Value,
        at: &str,
        out: &mut Vec<(String, &'a serde_json::Value)>,
    ) {
        let matrix_row = v.is_array() && at.ends_with(']');
        if !at.is_empty() && !matrix_row {
            out.push((at.to_string(), v));
        }
        match v {
            serde_json::Value::Object(map) => {
                for (k, x) in map {
                    walk(x, &path::child_key(at, k), out);
                }
            }
            serde_json::Value::Array(items) => {
                for (i, x) in items.iter().enumerate() {
                    walk(x, &path::child_index(at, i), out);
                }
            }
            _ => {}
        }
    }
    let mut out = Vec::new();
    walk(doc, "", &mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::block::{LoadDirection, SoilInertiaAxes, SoilModel};
    use crate::case::law::ValueUnit;
    use crate::case::piles::LayoutOrigin;
    use crate::case::Case;
    use crate::novak::{AxialTip, SoilProfile};
    use crate::piles::{ImpedanceMode, PileTip};
    use serde::{de::DeserializeOwned, Serialize};
    use serde_json::{json, Value};
    use std::collections::BTreeSet;

    /// The entry of a pattern.
    fn at(pattern: &str) -> &'static FieldSchema {
        fields()
            .find(|f| f.path == pattern)
            .unwrap_or_else(|| panic!("no schema entry `{pattern}`"))
    }

    fn preset(name: &str) -> Value {
        serde_json::from_str(crate::presets::get(name).expect("preset")).expect("JSON")
    }

    fn all_paths(v: &Value) -> Vec<String> {
        field_paths(v).into_iter().map(|(p, _)| p).collect()
    }

    /// A pile case with every optional field of every kind but `general` (it is deserialized,
    /// not validated: it gives a block's mass and density, both forms of a load's point, …).
    fn every_optional_field() -> Value {
        let mut v = preset("paper-piles");
        v["units"][0]["inertia"] = json!([[40, 0, 0], [0, 12, 0], [0, 0, 40]]);
        v["block"]["mass"] = json!(43092);
        v["block"]["centre"] = json!([0, 0.425, -1.846]);
        v["loads"][1]["point"] = json!([0, 0.5, 0]);
        v["loads"].as_array_mut().unwrap().extend([
            json!({"direction": "fz", "law": {"harmonics": [{"omega_rad_s": 10, "freq_hz": 2,
                "cos": 1, "sin": 2, "amplitude": 3, "phase_rad": 0.1, "unit": "kgf"}]}}),
            json!({"direction": "fy", "law": {"table": {"period_s": 0.1, "period_deg": 90,
                "speed_rpm": 100, "step_s": 0.05, "step_deg": 45, "unit": "SI",
                "values": [1, 2]}}}),
            json!({"direction": "mx", "law": {"constant": 5}}),
        ]);
        v["points"] = json!([{"name": "bearing", "position": [0, 1, 0]}]);
        v["piles"]["layout"][0] = json!({"name": "p1", "position": [0.65, 2.6425], "radius": 0.2,
            "length": 6, "youngs_modulus": 1.4e10, "poisson_ratio": 0.25, "density": 2400,
            "tip": "fixed", "axial_tip": "end_bearing"});
        v["piles"]["grid"] = json!({"rows": 1, "columns": 2, "spacing_x": 0.5, "spacing_y": 0,
            "centre": [0, 0]});
        v["piles"]["head_z"] = json!(-2.596);
        v["soil"]["model"] = json!("gazetas_1991");
        v["soil"]["impedance"] = json!("constant");
        v["soil"]["reference_frequency_hz"] = json!(12.5);
        v
    }

    #[test]
    fn every_field_of_every_preset_has_an_entry_and_every_entry_is_a_field() {
        let mut cases: Vec<Value> = crate::presets::names().into_iter().map(preset).collect();
        cases.push(every_optional_field());
        let mut seen = BTreeSet::new();
        for case in &cases {
            // Only fields of the format: the solver reads each case (unknown fields are errors).
            crate::case::case_from_value(case).expect("a case of the format");
            for p in all_paths(case) {
                let entry = field(&p).unwrap_or_else(|| panic!("no schema entry for `{p}`"));
                seen.insert(entry.path);
            }
        }
        let missed: Vec<&str> = fields()
            .map(|f| f.path)
            .filter(|p| !seen.contains(p))
            .collect();
        assert!(missed.is_empty(), "entries no case has: {missed:?}");
        assert_eq!(seen.len(), fields().count(), "each pattern once");
    }

    /// Checks that the choices at `pattern` are exactly the JSON values of `all`, every variant of
    /// the solver's enum `T`.
    fn assert_lists_every_variant<T>(pattern: &str, all: &[T])
    where
        T: Serialize + DeserializeOwned + PartialEq + std::fmt::Debug,
    {
        let choices = at(pattern).choices();
        for c in choices {
            let parsed: T = serde_json::from_value(Value::from(c.value))
                .unwrap_or_else(|e| panic!("{pattern}: `{}` is not a value: {e}", c.value));
            assert!(all.contains(&parsed), "{pattern}: {parsed:?}");
            assert!(
                !c.label.is_empty() && c.label != c.value,
                "{pattern}: {c:?}"
            );
        }
        for variant in all {
            let json = serde_json::to_value(variant).expect("serializes");
            assert!(
                choices.iter().any(|c| json == c.value),
                "{pattern}: {variant:?} ({json}) is not a choice"
            );
        }
        assert_eq!(
            choices.len(),
            all.len(),
            "{pattern}: one choice per variant"
        );
    }

    #[test]
    fn every_choice_list_is_exactly_its_enums_variants() {
        use {LoadDirection as D, PileTip as T};
        // A new variant fails to compile in one of these matches: add it to the list beside the
        // match and to the schema.
        let _ = |d: D| match d {
            D::Fx | D::Fy | D::Fz | D::Mx | D::My | D::Mz => (),
        };
        let directions = [D::Fx, D::Fy, D::Fz, D::Mx, D::My, D::Mz];
        let _ = |u: ValueUnit| match u {
            ValueUnit::Si | ValueUnit::Kgf => (),
        };
        let units = [ValueUnit::Si, ValueUnit::Kgf];
        let _ = |a: SoilInertiaAxes| match a {
            SoilInertiaAxes::CombinedCg | SoilInertiaAxes::Base => (),
        };
        let axes = [SoilInertiaAxes::CombinedCg, SoilInertiaAxes::Base];
        let _ = |t: T| match t {
            T::Hinged | T::Fixed | T::Free | T::Static => (),
        };
        let tips = [T::Hinged, T::Fixed, T::Free, T::Static];
        let _ = |t: AxialTip| match t {
            AxialTip::Floating | AxialTip::EndBearing => (),
        };
        let axial = [AxialTip::Floating, AxialTip::EndBearing];
        let _ = |o: LayoutOrigin| match o {
            LayoutOrigin::Case | LayoutOrigin::CombinedCg => (),
        };
        let origins = [LayoutOrigin::Case, LayoutOrigin::CombinedCg];
        let _ = |p: SoilProfile| match p {
            SoilProfile::Homogeneous | SoilProfile::Parabolic => (),
        };
        let profiles = [SoilProfile::Homogeneous, SoilProfile::Parabolic];
        let _ = |m: ImpedanceMode| match m {
            ImpedanceMode::Constant | ImpedanceMode::FrequencyDependent => (),
        };
        let impedances = [ImpedanceMode::Constant, ImpedanceMode::FrequencyDependent];

        let mut checked = vec!["kind"];
        let mut check = |pattern, f: &dyn Fn(&str)| {
            f(pattern);
            checked.push(pattern);
        };
        check("loads[].direction", &|p| {
            assert_lists_every_variant(p, &directions)
        });
        check("loads[].law.harmonics[].unit", &|p| {
            assert_lists_every_variant(p, &units)
        });
        check("loads[].law.table.unit", &|p| {
            assert_lists_every_variant(p, &units)
        });
        check("soil.inertia_axes", &|p| {
            assert_lists_every_variant(p, &axes)
        });
        check("soil.model", &|p| {
            assert_lists_every_variant(p, &SoilModel::ALL)
        });
        check("soil.impedance", &|p| {
            assert_lists_every_variant(p, &impedances)
        });
        check("piles.properties.tip", &|p| {
            assert_lists_every_variant(p, &tips)
        });
        check("piles.layout[].tip", &|p| {
            assert_lists_every_variant(p, &tips)
        });
        check("piles.properties.axial_tip", &|p| {
            assert_lists_every_variant(p, &axial)
        });
        check("piles.layout[].axial_tip", &|p| {
            assert_lists_every_variant(p, &axial)
        });
        check("piles.layout_origin", &|p| {
            assert_lists_every_variant(p, &origins)
        });
        check("piles.soil_profile", &|p| {
            assert_lists_every_variant(p, &profiles)
        });
        check("piles.impedance", &|p| {
            assert_lists_every_variant(p, &impedances)
        });

        // `kind` tags the case: each choice is a kind the reader knows (it then asks for that
        // kind's fields, not about the kind), and every variant of `Case` is one.
        let kinds = at("kind").choices();
        for c in kinds {
            let problem = crate::case::case_from_value(&json!({"kind": c.value})).unwrap_err();
            assert_ne!(problem.field, "kind", "{c:?}: {problem}");
        }
        let problem = crate::case::case_from_value(&json!({"kind": "raft"})).unwrap_err();
        assert_eq!(problem.field, "kind");
        let kind_of = |case: &Case| match case {
            Case::General(_) | Case::Block(_) | Case::Piles(_) => {
                serde_json::to_value(case).expect("serializes")["kind"].clone()
            }
        };
        let mut tags: Vec<Value> = crate::presets::names()
            .into_iter()
            .map(|n| kind_of(&crate::case::parse_case(crate::presets::get(n).unwrap()).unwrap()))
            .collect();
        tags.sort_by_key(Value::to_string);
        tags.dedup();
        assert_eq!(tags.len(), 3, "a preset of each kind: {tags:?}");
        assert!(tags.iter().all(|t| kinds.iter().any(|c| t == c.value)));
        assert_eq!(kinds.len(), 3);

        // No enumeration escapes these checks.
        for f in fields().filter(|f| matches!(f.kind, Kind::Choice(_))) {
            assert!(
                checked.contains(&f.path),
                "{}: check its choices here",
                f.path
            );
        }
    }

    #[test]
    fn quantities_of_representative_paths() {
        let table = [
            ("soil.shear_modulus", Q::Modulus),
            ("soil.poisson_ratio", Q::Ratio),
            ("soil.density", Q::Density),
            ("units[0].mass", Q::Mass),
            ("units[2].position[1]", Q::Length),
            ("units[0].inertia[1][1]", Q::Inertia),
            ("block.size_x", Q::Length),
            ("block.centre[2]", Q::Length),
            ("piles.properties.radius", Q::Length),
            ("piles.properties.youngs_modulus", Q::Modulus),
            ("piles.layout[3].position[0]", Q::Length),
            ("piles.layout[1].density", Q::Density),
            ("piles.grid.rows", Q::Count),
            ("piles.grid.centre[1]", Q::Length),
            ("piles.reference_a0", Q::Ratio),
            ("piles.soil_damping_ratio", Q::Ratio),
            ("piles.head_z", Q::Length),
            ("loads[0].point[2]", Q::Length),
            ("loads[0].law.constant", Q::Plain),
            ("loads[0].law.table.values[3]", Q::Plain),
            ("loads[0].law.table.period_deg", Q::AngleDeg),
            ("loads[0].law.table.speed_rpm", Q::SpeedRpm),
            ("loads[0].law.table.step_s", Q::Time),
            ("loads[1].law.harmonics[0].omega_rad_s", Q::OmegaRadS),
            ("loads[1].law.harmonics[0].freq_hz", Q::Hz),
            ("loads[1].law.harmonics[0].amplitude", Q::Plain),
            ("loads[1].law.harmonics[0].phase_rad", Q::AngleRad),
            ("stiffness[2][1]", Q::Plain),
            ("mass[0][0]", Q::Plain),
            ("version", Q::Count),
        ];
        for (path, quantity) in table {
            let entry = field(path).unwrap_or_else(|| panic!("no entry for {path}"));
            assert_eq!(entry.quantity(), Some(quantity), "{path}");
        }
        assert_eq!(field("soil").map(|f| f.kind), Some(Kind::Group));
        assert_eq!(field("soil.shear_modulus_mpa"), None);
        assert_eq!(field("units[x].mass"), None);
    }

    /// Numbers just outside and just inside one end of a range, whose valid value is `valid`.
    fn outside_and_inside(b: Bound, below: bool, valid: f64) -> (f64, f64) {
        let step = if below { 1.0 } else { -1.0 };
        if b.inclusive {
            (b.value - step, b.value)
        } else {
            (b.value, b.value + (valid - b.value) * 1e-3)
        }
    }

    /// The fields of the problems with `case`.
    fn refused_at(case: &Value) -> Vec<String> {
        match crate::case::case_from_value(case) {
            Err(problem) => vec![problem.field],
            Ok(c) => c
                .assemble()
                .err()
                .unwrap_or_default()
                .into_iter()
                .map(|p| p.field)
                .collect(),
        }
    }

    #[test]
    fn bounds_are_those_validation_enforces() {
        // The presets, and variants of them that reach every bounded field.
        let mut cases: Vec<Value> = crate::presets::names().into_iter().map(preset).collect();
        // The block's mass and centre given directly (the presets give density and top face).
        let mut density = preset("paper-block-1.5m");
        let block = density["block"].as_object_mut().unwrap();
        block.remove("density");
        block.remove("top_centre");
        block.insert("mass".into(), json!(43092));
        block.insert("centre".into(), json!([0, 0.425, -1.846]));
        density["loads"][0]["law"] =
            json!({"harmonics": [{"freq_hz": 25, "amplitude": 1000, "phase_rad": 0}]});
        density["loads"][1]["law"] = json!({"harmonics": [{"omega_rad_s": 100, "cos": 1}]});
        density["loads"][2]["law"] =
            json!({"table": {"period_s": 0.06, "step_s": 0.02, "values": [1, 2, 3]}});
        density["soil"]["model"] = json!("gazetas_1991");
        density["soil"]["reference_frequency_hz"] = json!(20);
        cases.push(density);
        let mut piles = preset("paper-piles");
        piles["piles"]["layout"][0] = json!({"position": [0.65, 2.6425], "radius": 0.2,
            "length": 6, "youngs_modulus": 1.4e10, "poisson_ratio": 0.25, "density": 2400});
        piles["piles"]["grid"] = json!({"rows": 1, "columns": 2, "spacing_x": 0.5});
        cases.push(piles);

        let mut exercised = BTreeSet::new();
        for case in &cases {
            assert_eq!(
                refused_at(case),
                Vec::<String>::new(),
                "the base case is valid"
            );
            for p in all_paths(case) {
                let Some(bounds) = field(&p).and_then(|f| f.bounds) else {
                    continue;
                };
                let valid = case_path_f64(case, &p);
                assert!(bounds.contains(valid), "{p} = {valid} is valid, {bounds:?}");
                for (end, below) in [(bounds.lower, true), (bounds.upper, false)] {
                    let Some(end) = end else { continue };
                    let (bad, good) = outside_and_inside(end, below, valid);
                    assert!(
                        !bounds.contains(bad) && bounds.contains(good),
                        "{p}: {bounds:?}"
                    );
                    for (value, refused) in [(bad, true), (good, false)] {
                        let mut edited = case.clone();
                        let count = field(&p).and_then(FieldSchema::quantity) == Some(Q::Count);
                        let json = if count {
                            json!(value as i64)
                        } else {
                            json!(value)
                        };
                        path::set(&mut edited, &p, json);
                        let fields = refused_at(&edited);
                        assert_eq!(
                            fields.contains(&p),
                            refused,
                            "{p} = {value} ({bounds:?}): problems at {fields:?}"
                        );
                    }
                }
                exercised.insert(field(&p).unwrap().path);
            }
        }
        for f in fields().filter(|f| f.bounds.is_some()) {
            assert!(
                exercised.contains(f.path),
                "{}: no case checks its bounds",
                f.path
            );
        }
        for f in fields() {
            assert!(
                f.bounds.is_none() || f.quantity().is_some(),
                "{}: bounds on a number only",
                f.path
            );
        }
    }

    fn case_path_f64(case: &Value, p: &str) -> f64 {
        path::get(case, p)
            .and_then(Value::as_f64)
            .unwrap_or_else(|| panic!("{p} is a number"))
    }

    #[test]
    fn bounds_contain_what_they_say() {
        assert!(POSITIVE.contains(1e-300) && !POSITIVE.contains(0.0));
        assert!(NON_NEGATIVE.contains(0.0) && !NON_NEGATIVE.contains(-1e-300));
        assert!(SOIL_POISSON.contains(0.0) && SOIL_POISSON.contains(0.4999));
        assert!(!SOIL_POISSON.contains(0.5) && !SOIL_POISSON.contains(-0.1));
        assert!(PILE_POISSON.contains(0.5) && !PILE_POISSON.contains(-1.0));
        assert!(VERSION.contains(1.0) && !VERSION.contains(2.0));
        assert!(!POSITIVE.contains(f64::NAN));
    }
}
