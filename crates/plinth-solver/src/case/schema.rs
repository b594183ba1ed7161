//! The field schema of the case format: what every field of every case kind holds, declared once.
//!
//! Each [`FieldSchema`] is addressed by a path pattern, the dotted path of [`super::path`] with
//! its list indices wildcarded (`soil.shear_modulus`, `units[].mass`, `units[].position[]`,
//! `loads[].law.table.values[]`, `stiffness[][]`), and gives the field's [`Kind`] (a number of a
//! physical [`Quantity`], text, a check box, one of fixed [`Choice`]s, or a group of fields), a
//! label in words, help where there is some, and the [`Bounds`] validation puts on a number.
//! [`field`] finds the entry of a concrete path (`units[2].mass`) among [`fields`].
//!
//! The three kinds' fields do not collide (a top-level `mass` is a general system's matrix, a
//! unit's is `units[].mass`), so one table serves them all. Everything is SI: the unit labels and
//! the kgf conversion the page shows are the page's, keyed by [`Quantity`]. The tables are static
//! data (the page's wasm carries them as they are).

use super::path;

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
    /// A pressure on the soil (Pa).
    Pressure,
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
/// A pile's batter: `0 ≤ β < 90°` (its axis points down into the soil).
const BATTER: Bounds = Bounds::new(Some((0.0, true)), Some((90.0, false)));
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

/// Every entry of the schema: [`FIELDS`], the design checks' ([`super::checks::FIELDS`]) and the
/// machines' ([`super::schema_machines::MACHINE_FIELDS`]).
pub fn fields() -> impl Iterator<Item = &'static FieldSchema> {
    FIELDS
        .iter()
        .chain(super::checks::FIELDS)
        .chain(super::schema_machines::MACHINE_FIELDS)
}

/// Fields a case may leave out, each with its default said in its help or the case format
/// (`docs/case-format.md`): the page's form offers them as empty fields where their group is (or
/// the nearest group the case has) and they are not (the soil G range only where the case has a
/// soil, the piles' batter only where it has piles), and a field of them cleared leaves the case
/// without it. All are numbers but the input a range is taken over (`checks.range.path`, a
/// choice among the case's numbers).
pub const OPTIONAL_FIELDS: [&str; 10] = [
    "soil.damping_ratio",
    "soil.reference_frequency_hz",
    "checks.soil_pressure_limit",
    "checks.shear_modulus_from",
    "checks.shear_modulus_to",
    "checks.range.path",
    "checks.range.from",
    "checks.range.to",
    "piles.properties.batter",
    "piles.properties.batter_azimuth",
];

/// The [`OPTIONAL_FIELDS`] the case `doc` can have.
pub fn optional_fields(doc: &serde_json::Value) -> impl Iterator<Item = &'static str> {
    let soil = doc.get("soil").is_some();
    let piles = doc.get("piles").is_some();
    // The soil G range needs a soil G (a general system has none); a batter needs piles; the
    // soil pressure a block on soil.
    OPTIONAL_FIELDS
        .into_iter()
        .filter(move |p| soil || !p.starts_with("checks.shear_modulus"))
        .filter(move |p| (soil && !piles) || *p != "checks.soil_pressure_limit")
        .filter(move |p| piles || !p.starts_with("piles."))
}

/// The field at the concrete path `path` of the case `doc` in words, from the schema's labels:
/// each group's label, and in a list its entry's name where it has one, else the entry's label
/// and number, the list's own label said only for a list at the top (`piles.layout[1].radius` →
/// "Piles › Pile 2 › Radius r₀", `units[0].mass` →
/// "Machine units › engine › Mass"); a step the schema has no label for as it is written.
pub fn words(doc: &serde_json::Value, path: &str) -> String {
    let Some(steps) = path::parse(path) else {
        return path.to_string();
    };
    let mut parts: Vec<String> = Vec::new();
    let mut at = String::new();
    for (i, step) in steps.iter().enumerate() {
        match step {
            path::Step::Key(k) => {
                at = path::child_key(&at, k);
                // A list's own label gives way to its entry's, but for a list at the top.
                if i > 0 && matches!(steps.get(i + 1), Some(path::Step::Index(_))) {
                    continue;
                }
                parts.push(field(&at).map_or_else(|| k.clone(), |f| f.label.to_string()));
            }
            path::Step::Index(n) => {
                at = path::child_index(&at, *n);
                let name = path::get(doc, &at)
                    .and_then(|e| e.get("name"))
                    .and_then(serde_json::Value::as_str);
                parts.push(match (name, field(&at)) {
                    (Some(name), _) => name.to_string(),
                    (None, Some(f)) => format!("{} {}", f.label, n + 1),
                    (None, None) => format!("{}", n + 1),
                });
            }
        }
    }
    crate::error::joined(&parts, " › ")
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
    c("layered", "layered (the soil layers below, over the soil)"),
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
/// `block.embedment`'s help.
const EMBEDMENT_HELP: &str = "How deep the base lies below the ground (0: on the surface). Pais & Kausel (1988) only: it stiffens every mode; the side walls' damping is left out, which is on the safe side.";
/// Help of `points`.
const POINTS_HELP: &str =
    "Named points whose motion is computed from the C.G. motion by seed Eq. 1.";
/// Help of `loads`.
const LOADS_HELP: &str = "Load components at their points of application, each with its own period: constants, harmonic terms, or tables sampled over one period (crank angle at a speed). Moved to the C.G. by M += r × F.";
/// Help of `loads[].law`.
const LOADS_LAW_HELP: &str = "Constant, harmonic terms, or a table of values over one period. Table values are one per line; paste CSV or spreadsheet columns (the last column is used).";
/// Help of `piles`.
const SOIL_LAYERS_HELP: &str = "With the layered soil profile: the soil around the piles from the pile heads down, one row per layer; below the last layer the soil is the one given under Soil. Each layer's constants come from the plane-strain soil reactions at its own G, ν, ρ and D.";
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
    group_help("block.embedment", "Embedment", EMBEDMENT_HELP),
    bounded("block.embedment.depth", "Embedment depth D", Q::Length, &NON_NEGATIVE),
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
    bounded("piles.properties.batter", "Batter from vertical", Q::AngleDeg, &BATTER),
    num("piles.properties.batter_azimuth", "Batter direction in plan", Q::AngleDeg),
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
    bounded("piles.layout[].batter", "Batter from vertical", Q::AngleDeg, &BATTER),
    num("piles.layout[].batter_azimuth", "Batter direction in plan", Q::AngleDeg),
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
    group_help("piles.soil_layers", "Soil layers", SOIL_LAYERS_HELP),
    group("piles.soil_layers[]", "Layer"),
    bounded("piles.soil_layers[].thickness", "Thickness", Q::Length, &POSITIVE),
    bounded("piles.soil_layers[].shear_modulus", "Shear modulus G", Q::Modulus, &POSITIVE),
    bounded("piles.soil_layers[].poisson_ratio", "Poisson's ratio ν", Q::Ratio, &SOIL_POISSON),
    bounded("piles.soil_layers[].density", "Density ρ", Q::Density, &POSITIVE),
    bounded("piles.soil_layers[].damping_ratio", "Damping ratio D", Q::Ratio, &NON_NEGATIVE),
    bounded("piles.soil_damping_ratio", "Soil damping ratio", Q::Ratio, &NON_NEGATIVE),
    choice("piles.impedance", "Impedance", IMPEDANCES),
    choice("piles.interaction", "Interaction", super::piles::INTERACTIONS),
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
#[path = "schema_tests.rs"]
mod tests;
