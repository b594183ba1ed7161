//! Reads a case's JSON (already parsed) into its typed specs, naming the dotted path of the first field that is wrong.
//!
//! Written by hand rather than derived with serde: a derived deserializer is compiled once per
//! type, and the case's twenty-odd types cost the page's WebAssembly 21 KB gzipped, a twentieth
//! of its download budget (BENCHMARKS.md, the table of the page's sizes); these functions walk
//! the `serde_json::Value` the page and the CLI hold anyway, and know each value's path as they
//! go.
//!
//! A problem is described in the words of [`messages::problem`], which turns the terse kind of a
//! problem (`missing field`, `unknown field`, `invalid type`, …, serde's own phrases, kept so that
//! a field reads the same whichever way it was checked) into what the field must hold, from its
//! schema entry. Fields are read in their declared order, after any unknown key of the object;
//! `null` is an absent optional field and a wrong value for any other.

use super::block::{
    BlockCase, BlockSpec, EmbedmentSpec, LoadSpec, PointRef, PointSpec, SoilSpec, UnitSpec,
};
use super::general::{GeneralCase, GeneralLoad};
use super::law::{HarmonicSpec, LawSpec, TableSpec, ValueUnit};
use super::machines::MachineSpec;
use super::messages;
use super::path::{child_index, child_key};
use super::piles::{
    GridSpec, LayoutOrigin, PileCase, PilePropertiesSpec, PileSpec, PilesSpec, SoilLayerSpec,
    DEFAULT_REFERENCE_A0,
};
use crate::block::{LoadDirection, SoilInertiaAxes, SoilModel};
use crate::error::InputProblem;
use crate::interaction::Interaction;
use crate::novak::{AxialTip, SoilProfile};
use crate::piles::{ImpedanceMode, PileTip};
use serde_json::{Map, Value};

type Read<T> = Result<T, InputProblem>;

/// A problem at `at` (the whole case for `""`), in [`messages::problem`]'s words for `kind`.
fn problem(at: &str, kind: &str) -> InputProblem {
    messages::problem(if at.is_empty() { "(case)" } else { at }, kind)
}

/// What `v` is, as serde names an unexpected value (`string "x"`, `integer `5``, `map`, …).
pub(crate) fn found(v: &Value) -> String {
    match v {
        Value::Null => "unit value".into(),
        Value::Bool(b) => format!("boolean `{b}`"),
        // In the crate's short form (`1e154`, not 155 digits).
        Value::Number(n) if n.is_f64() => format!(
            "floating point `{}`",
            crate::number::short(n.as_f64().unwrap_or(f64::NAN))
        ),
        Value::Number(n) => format!("integer `{n}`"),
        Value::String(s) => format!("string \"{s}\""),
        Value::Array(_) => "sequence".into(),
        Value::Object(_) => "map".into(),
    }
}

/// `v` is not of the form `expected` (serde's words: `f64`, `a string`, `a sequence`, …).
fn wrong_type(v: &Value, at: &str, expected: &str) -> InputProblem {
    problem(
        at,
        &format!("invalid type: {}, expected {expected}", found(v)),
    )
}

/// `` `a`, `b`, `c` ``.
fn ticked(names: &[&str]) -> String {
    let quoted: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
    crate::error::joined(&quoted, ", ")
}

/// One JSON object at `at`, whose fields are `fields` (in the order they are declared).
struct Obj<'a> {
    map: &'a Map<String, Value>,
    at: &'a str,
}

impl<'a> Obj<'a> {
    /// `v` as an object with these `fields`, the keys in `ignored` allowed too; any other key is
    /// an unknown field.
    fn new(v: &'a Value, at: &'a str, fields: &[&str], ignored: &[&str]) -> Read<Obj<'a>> {
        let Value::Object(map) = v else {
            return Err(wrong_type(v, at, "struct"));
        };
        if let Some(k) = map
            .keys()
            .find(|k| !fields.contains(&k.as_str()) && !ignored.contains(&k.as_str()))
        {
            let known = if fields.is_empty() {
                "there are no fields".to_string()
            } else {
                format!("expected one of {}", ticked(fields))
            };
            let message = format!("unknown field `{k}`, {known}");
            return Err(problem(&child_key(at, k), &message));
        }
        Ok(Obj { map, at })
    }

    /// The field `key`, read by `read`; missing is a problem.
    fn req<T>(&self, key: &str, read: fn(&Value, &str) -> Read<T>) -> Read<T> {
        match self.map.get(key) {
            Some(v) => read(v, &child_key(self.at, key)),
            None => Err(problem(self.at, &format!("missing field `{key}`"))),
        }
    }

    /// The field `key`, `None` when absent or `null`.
    fn opt<T>(&self, key: &str, read: fn(&Value, &str) -> Read<T>) -> Read<Option<T>> {
        match self.map.get(key) {
            None | Some(Value::Null) => Ok(None),
            Some(v) => read(v, &child_key(self.at, key)).map(Some),
        }
    }

    /// The field `key`, `default` when absent.
    fn or<T>(&self, key: &str, read: fn(&Value, &str) -> Read<T>, default: T) -> Read<T> {
        match self.map.get(key) {
            None => Ok(default),
            Some(v) => read(v, &child_key(self.at, key)),
        }
    }
}

/// A number.
fn number(v: &Value, at: &str) -> Read<f64> {
    match v {
        Value::Number(n) => Ok(n.as_f64().unwrap_or(f64::NAN)),
        _ => Err(wrong_type(v, at, "f64")),
    }
}

/// A whole number from 0 to `u32::MAX`.
fn count(v: &Value, at: &str) -> Read<u32> {
    match v {
        Value::Number(n) => match n.as_u64() {
            Some(k) => u32::try_from(k)
                .map_err(|_| problem(at, &format!("invalid value: integer `{k}`, expected u32"))),
            None if n.is_i64() => Err(problem(
                at,
                &format!("invalid value: integer `{n}`, expected u32"),
            )),
            None => Err(wrong_type(v, at, "u32")),
        },
        _ => Err(wrong_type(v, at, "u32")),
    }
}

/// Text.
fn text(v: &Value, at: &str) -> Read<String> {
    match v {
        Value::String(s) => Ok(s.clone()),
        _ => Err(wrong_type(v, at, "a string")),
    }
}

/// True or false.
fn boolean(v: &Value, at: &str) -> Read<bool> {
    match v {
        Value::Bool(b) => Ok(*b),
        _ => Err(wrong_type(v, at, "a boolean")),
    }
}

/// A list, each item read by `read`.
fn list<T>(v: &Value, at: &str, read: fn(&Value, &str) -> Read<T>) -> Read<Vec<T>> {
    let Value::Array(items) = v else {
        return Err(wrong_type(v, at, "a sequence"));
    };
    // A loop, not a `collect` into a `Result`: each item type instantiates this, and the loop is
    // the smaller code in the page's wasm.
    let mut out = Vec::with_capacity(items.len());
    for (i, x) in items.iter().enumerate() {
        out.push(read(x, &child_index(at, i))?);
    }
    Ok(out)
}

/// Exactly `N` items, each read by `read`.
fn exactly<T: Copy + Default, const N: usize>(
    v: &Value,
    at: &str,
    read: fn(&Value, &str) -> Read<T>,
) -> Read<[T; N]> {
    let Value::Array(items) = v else {
        return Err(wrong_type(v, at, &format!("an array of length {N}")));
    };
    if items.len() > N {
        return Err(problem(&child_index(at, N), "trailing characters"));
    }
    let mut out = [T::default(); N];
    for (i, slot) in out.iter_mut().enumerate() {
        let Some(x) = items.get(i) else {
            let message = format!("invalid length {}, expected an array of length {N}", i);
            return Err(problem(at, &message));
        };
        *slot = read(x, &child_index(at, i))?;
    }
    Ok(out)
}

fn numbers(v: &Value, at: &str) -> Read<Vec<f64>> {
    list(v, at, number)
}

fn matrix(v: &Value, at: &str) -> Read<Vec<Vec<f64>>> {
    list(v, at, numbers)
}

fn xyz(v: &Value, at: &str) -> Read<[f64; 3]> {
    exactly(v, at, number)
}

fn xy(v: &Value, at: &str) -> Read<[f64; 2]> {
    exactly(v, at, number)
}

fn matrix3(v: &Value, at: &str) -> Read<[[f64; 3]; 3]> {
    exactly(v, at, xyz)
}

/// One of `names` (the choice's words in the case file and its value).
fn choice<T: Copy>(v: &Value, at: &str, names: &[(&str, T)]) -> Read<T> {
    let s = match v {
        Value::String(s) => s,
        Value::Object(_) => return Err(wrong_type(v, at, "a choice")),
        _ => return Err(problem(at, "expected value")),
    };
    match names.iter().find(|(n, _)| n == s) {
        Some((_, c)) => Ok(*c),
        None => {
            let words: Vec<&str> = names.iter().map(|(n, _)| *n).collect();
            let message = format!("unknown variant `{s}`, expected one of {}", ticked(&words));
            Err(problem(at, &message))
        }
    }
}

/// The words of each choice of the case format, with its value (`Serialize` writes the same
/// words: `choices_are_written_as_they_are_read`).
pub mod choices {
    use super::*;

    /// `soil.inertia_axes`.
    pub const INERTIA_AXES: &[(&str, SoilInertiaAxes)] = &[
        ("combined_cg", SoilInertiaAxes::CombinedCg),
        ("base", SoilInertiaAxes::Base),
    ];
    /// `soil.model`.
    pub const SOIL_MODELS: &[(&str, SoilModel)] = &[
        ("richart_lysmer", SoilModel::RichartLysmer),
        ("gazetas_1991", SoilModel::Gazetas1991),
        ("pais_kausel_1988", SoilModel::PaisKausel1988),
        ("veletsos_verbic_1973", SoilModel::VeletsosVerbic1973),
    ];
    /// `soil.impedance`, `piles.impedance`.
    pub const IMPEDANCES: &[(&str, ImpedanceMode)] = &[
        ("constant", ImpedanceMode::Constant),
        ("frequency_dependent", ImpedanceMode::FrequencyDependent),
    ];
    /// `loads[].direction`.
    pub const DIRECTIONS: &[(&str, LoadDirection)] = &[
        ("fx", LoadDirection::Fx),
        ("fy", LoadDirection::Fy),
        ("fz", LoadDirection::Fz),
        ("mx", LoadDirection::Mx),
        ("my", LoadDirection::My),
        ("mz", LoadDirection::Mz),
    ];
    /// `unit` of a harmonic or a table.
    pub const VALUE_UNITS: &[(&str, ValueUnit)] = &[("SI", ValueUnit::Si), ("kgf", ValueUnit::Kgf)];
    /// A pile's `tip`.
    pub const TIPS: &[(&str, PileTip)] = &[
        ("hinged", PileTip::Hinged),
        ("fixed", PileTip::Fixed),
        ("free", PileTip::Free),
        ("static", PileTip::Static),
    ];
    /// A pile's `axial_tip`.
    pub const AXIAL_TIPS: &[(&str, AxialTip)] = &[
        ("end_bearing", AxialTip::EndBearing),
        ("floating", AxialTip::Floating),
    ];
    /// `piles.layout_origin`.
    pub const LAYOUT_ORIGINS: &[(&str, LayoutOrigin)] = &[
        ("case", LayoutOrigin::Case),
        ("combined_cg", LayoutOrigin::CombinedCg),
    ];
    /// `piles.soil_profile`.
    pub const SOIL_PROFILES: &[(&str, SoilProfile)] = &[
        ("homogeneous", SoilProfile::Homogeneous),
        ("parabolic", SoilProfile::Parabolic),
        ("layered", SoilProfile::Layered),
    ];
    /// `piles.interaction`.
    pub const INTERACTIONS: &[(&str, Interaction)] = &[
        ("none", Interaction::None),
        ("static", Interaction::Static),
        ("dynamic", Interaction::Dynamic),
    ];
}
use choices::*;

/// The fields every block and pile case shares, in their declared order.
const BLOCK_CASE_FIELDS: [&str; 9] = [
    "version",
    "name",
    "description",
    "units",
    "block",
    "soil",
    "neglect_products_of_inertia",
    "loads",
    "points",
];
/// Keys a case object holds besides its kind's fields: read elsewhere.
const CASE_KEYS: &[&str] = &["kind", "checks"];

/// A block case (`kind` and `checks` are read by the caller).
pub fn block_case(v: &Value) -> Read<BlockCase> {
    let mut fields = BLOCK_CASE_FIELDS.to_vec();
    fields.push("machines");
    let o = Obj::new(v, "", &fields, CASE_KEYS)?;
    let b = block_case_fields(&o)?;
    Ok(BlockCase {
        machines: machines(&o)?,
        ..b
    })
}

/// A case's `machines` (absent: none).
fn machines(o: &Obj<'_>) -> Read<Vec<MachineSpec>> {
    o.or("machines", |v, at| list(v, at, machine), Vec::new())
}

fn machine(v: &Value, at: &str) -> Read<MachineSpec> {
    let o = Obj::new(v, at, &["name", "speed_rpm", "running"], &[])?;
    Ok(MachineSpec {
        name: o.req("name", text)?,
        speed_rpm: o.req("speed_rpm", number)?,
        running: o.or("running", boolean, true)?,
    })
}

fn block_case_fields(o: &Obj<'_>) -> Read<BlockCase> {
    Ok(BlockCase {
        version: o.req("version", count)?,
        name: o.req("name", text)?,
        description: o.opt("description", text)?,
        units: o.or("units", |v, at| list(v, at, unit), Vec::new())?,
        block: o.req("block", block)?,
        soil: o.req("soil", soil)?,
        neglect_products_of_inertia: o.or("neglect_products_of_inertia", boolean, false)?,
        loads: o.or("loads", |v, at| list(v, at, load), Vec::new())?,
        points: o.or("points", |v, at| list(v, at, point), Vec::new())?,
        machines: Vec::new(),
        checks: None,
    })
}

/// A pile case (`kind` and `checks` are read by the caller).
pub fn pile_case(v: &Value) -> Read<PileCase> {
    let mut fields = BLOCK_CASE_FIELDS.to_vec();
    fields.extend(["piles", "machines"]);
    let o = Obj::new(v, "", &fields, CASE_KEYS)?;
    let b = block_case_fields(&o)?;
    Ok(PileCase {
        version: b.version,
        name: b.name,
        description: b.description,
        units: b.units,
        block: b.block,
        soil: b.soil,
        neglect_products_of_inertia: b.neglect_products_of_inertia,
        loads: b.loads,
        points: b.points,
        piles: o.req("piles", piles)?,
        machines: machines(&o)?,
        checks: None,
    })
}

/// A general case (`kind` and `checks` are read by the caller).
pub fn general_case(v: &Value) -> Read<GeneralCase> {
    let fields = [
        "version",
        "name",
        "description",
        "dof_names",
        "mass",
        "damping",
        "stiffness",
        "loads",
        "machines",
    ];
    let o = Obj::new(v, "", &fields, CASE_KEYS)?;
    Ok(GeneralCase {
        version: o.req("version", count)?,
        name: o.req("name", text)?,
        description: o.opt("description", text)?,
        dof_names: o.opt("dof_names", |v, at| list(v, at, text))?,
        mass: o.req("mass", matrix)?,
        damping: o.req("damping", matrix)?,
        stiffness: o.req("stiffness", matrix)?,
        loads: o.req("loads", |v, at| list(v, at, general_load))?,
        machines: machines(&o)?,
        checks: None,
    })
}

fn general_load(v: &Value, at: &str) -> Read<GeneralLoad> {
    let o = Obj::new(v, at, &["dof", "name", "law", "machine"], &[])?;
    Ok(GeneralLoad {
        dof: o.req("dof", text)?,
        name: o.opt("name", text)?,
        law: o.req("law", law)?,
        machine: o.opt("machine", text)?,
    })
}

fn unit(v: &Value, at: &str) -> Read<UnitSpec> {
    let o = Obj::new(v, at, &["name", "mass", "position", "inertia"], &[])?;
    Ok(UnitSpec {
        name: o.req("name", text)?,
        mass: o.req("mass", number)?,
        position: o.req("position", xyz)?,
        inertia: o.opt("inertia", matrix3)?,
    })
}

/// `block` of a block or pile case.
pub fn block(v: &Value, at: &str) -> Read<BlockSpec> {
    let fields = [
        "size_x",
        "size_y",
        "depth",
        "top_centre",
        "centre",
        "mass",
        "density",
        "embedment",
    ];
    let o = Obj::new(v, at, &fields, &[])?;
    Ok(BlockSpec {
        size_x: o.req("size_x", number)?,
        size_y: o.req("size_y", number)?,
        depth: o.req("depth", number)?,
        top_centre: o.opt("top_centre", xyz)?,
        centre: o.opt("centre", xyz)?,
        mass: o.opt("mass", number)?,
        density: o.opt("density", number)?,
        embedment: o.opt("embedment", embedment)?,
    })
}

fn embedment(v: &Value, at: &str) -> Read<EmbedmentSpec> {
    let o = Obj::new(v, at, &["depth"], &[])?;
    Ok(EmbedmentSpec {
        depth: o.req("depth", number)?,
    })
}

fn soil(v: &Value, at: &str) -> Read<SoilSpec> {
    let fields = [
        "shear_modulus",
        "poisson_ratio",
        "density",
        "inertia_axes",
        "model",
        "impedance",
        "reference_frequency_hz",
        "damping_ratio",
    ];
    let o = Obj::new(v, at, &fields, &[])?;
    Ok(SoilSpec {
        shear_modulus: o.req("shear_modulus", number)?,
        poisson_ratio: o.req("poisson_ratio", number)?,
        density: o.req("density", number)?,
        inertia_axes: o.or(
            "inertia_axes",
            |v, at| choice(v, at, INERTIA_AXES),
            SoilInertiaAxes::default(),
        )?,
        model: o.or(
            "model",
            |v, at| choice(v, at, SOIL_MODELS),
            SoilModel::default(),
        )?,
        impedance: o.or(
            "impedance",
            |v, at| choice(v, at, IMPEDANCES),
            ImpedanceMode::default(),
        )?,
        reference_frequency_hz: o.opt("reference_frequency_hz", number)?,
        damping_ratio: o.opt("damping_ratio", number)?,
    })
}

fn load(v: &Value, at: &str) -> Read<LoadSpec> {
    let o = Obj::new(
        v,
        at,
        &["name", "point", "direction", "law", "machine"],
        &[],
    )?;
    Ok(LoadSpec {
        name: o.opt("name", text)?,
        point: o.opt("point", point_ref)?,
        direction: o.req("direction", |v, at| choice(v, at, DIRECTIONS))?,
        law: o.req("law", law)?,
        machine: o.opt("machine", text)?,
    })
}

/// A load's point: a unit's or output point's name, or coordinates.
fn point_ref(v: &Value, at: &str) -> Read<PointRef> {
    match v {
        Value::String(s) => Ok(PointRef::Unit(s.clone())),
        Value::Array(_) => xyz(v, at)
            .map(PointRef::Coordinates)
            .map_err(|_| problem(at, "data did not match any variant of untagged enum")),
        _ => Err(problem(
            at,
            "data did not match any variant of untagged enum",
        )),
    }
}

fn point(v: &Value, at: &str) -> Read<PointSpec> {
    let o = Obj::new(v, at, &["name", "position"], &[])?;
    Ok(PointSpec {
        name: o.req("name", text)?,
        position: o.req("position", xyz)?,
    })
}

/// A time law: `{"constant": x}`, `{"harmonics": [...]}` or `{"table": {...}}`.
pub fn law(v: &Value, at: &str) -> Read<LawSpec> {
    const LAWS: [&str; 3] = ["constant", "harmonics", "table"];
    let Value::Object(map) = v else {
        return Err(problem(at, "expected value"));
    };
    let mut keys = map.iter();
    let (Some((key, x)), None) = (keys.next(), keys.next()) else {
        return Err(problem(at, "expected value"));
    };
    let inner = child_key(at, key);
    match key.as_str() {
        "constant" => number(x, &inner).map(LawSpec::Constant),
        "harmonics" => list(x, &inner, harmonic).map(LawSpec::Harmonics),
        "table" => table(x, &inner).map(LawSpec::Table),
        _ => {
            let message = format!("unknown variant `{key}`, expected one of {}", ticked(&LAWS));
            Err(problem(&inner, &message))
        }
    }
}

fn harmonic(v: &Value, at: &str) -> Read<HarmonicSpec> {
    let fields = [
        "omega_rad_s",
        "freq_hz",
        "cos",
        "sin",
        "amplitude",
        "phase_rad",
        "unit",
        "order",
        "unbalance_kg_m",
        "rated_speed_rpm",
    ];
    let o = Obj::new(v, at, &fields, &[])?;
    Ok(HarmonicSpec {
        omega_rad_s: o.opt("omega_rad_s", number)?,
        freq_hz: o.opt("freq_hz", number)?,
        cos: o.opt("cos", number)?,
        sin: o.opt("sin", number)?,
        amplitude: o.opt("amplitude", number)?,
        phase_rad: o.opt("phase_rad", number)?,
        unit: o.opt("unit", |v, at| choice(v, at, VALUE_UNITS))?,
        order: o.opt("order", number)?,
        unbalance_kg_m: o.opt("unbalance_kg_m", number)?,
        rated_speed_rpm: o.opt("rated_speed_rpm", number)?,
    })
}

fn table(v: &Value, at: &str) -> Read<TableSpec> {
    let fields = [
        "period_s",
        "period_deg",
        "speed_rpm",
        "step_s",
        "step_deg",
        "unit",
        "values",
    ];
    let o = Obj::new(v, at, &fields, &[])?;
    Ok(TableSpec {
        period_s: o.opt("period_s", number)?,
        period_deg: o.opt("period_deg", number)?,
        speed_rpm: o.opt("speed_rpm", number)?,
        step_s: o.opt("step_s", number)?,
        step_deg: o.opt("step_deg", number)?,
        unit: o.opt("unit", |v, at| choice(v, at, VALUE_UNITS))?,
        values: o.req("values", numbers)?,
    })
}

/// The properties a pile may give itself or take from `piles.properties`.
const PILE_PROPERTIES: [&str; 9] = [
    "radius",
    "length",
    "youngs_modulus",
    "poisson_ratio",
    "density",
    "tip",
    "axial_tip",
    "batter",
    "batter_azimuth",
];

fn pile_properties(o: &Obj<'_>) -> Read<PilePropertiesSpec> {
    Ok(PilePropertiesSpec {
        radius: o.opt("radius", number)?,
        length: o.opt("length", number)?,
        youngs_modulus: o.opt("youngs_modulus", number)?,
        poisson_ratio: o.opt("poisson_ratio", number)?,
        density: o.opt("density", number)?,
        tip: o.opt("tip", |v, at| choice(v, at, TIPS))?,
        axial_tip: o.opt("axial_tip", |v, at| choice(v, at, AXIAL_TIPS))?,
        batter: o.opt("batter", number)?,
        batter_azimuth: o.opt("batter_azimuth", number)?,
    })
}

fn pile(v: &Value, at: &str) -> Read<PileSpec> {
    let mut fields = vec!["name", "position"];
    fields.extend(PILE_PROPERTIES);
    let o = Obj::new(v, at, &fields, &[])?;
    let name = o.opt("name", text)?;
    let position = o.req("position", xy)?;
    let p = pile_properties(&o)?;
    Ok(PileSpec {
        name,
        position,
        radius: p.radius,
        length: p.length,
        youngs_modulus: p.youngs_modulus,
        poisson_ratio: p.poisson_ratio,
        density: p.density,
        tip: p.tip,
        axial_tip: p.axial_tip,
        batter: p.batter,
        batter_azimuth: p.batter_azimuth,
    })
}

fn soil_layer(v: &Value, at: &str) -> Read<SoilLayerSpec> {
    let fields = [
        "thickness",
        "shear_modulus",
        "poisson_ratio",
        "density",
        "damping_ratio",
    ];
    let o = Obj::new(v, at, &fields, &[])?;
    Ok(SoilLayerSpec {
        thickness: o.req("thickness", number)?,
        shear_modulus: o.req("shear_modulus", number)?,
        poisson_ratio: o.req("poisson_ratio", number)?,
        density: o.req("density", number)?,
        damping_ratio: o.opt("damping_ratio", number)?,
    })
}

fn grid(v: &Value, at: &str) -> Read<GridSpec> {
    let fields = ["rows", "columns", "spacing_x", "spacing_y", "centre"];
    let o = Obj::new(v, at, &fields, &[])?;
    Ok(GridSpec {
        rows: o.req("rows", count)?,
        columns: o.req("columns", count)?,
        spacing_x: o.or("spacing_x", number, 0.0)?,
        spacing_y: o.or("spacing_y", number, 0.0)?,
        centre: o.or("centre", xy, [0.0; 2])?,
    })
}

fn piles(v: &Value, at: &str) -> Read<PilesSpec> {
    let fields = [
        "properties",
        "layout",
        "grid",
        "layout_origin",
        "head_z",
        "soil_profile",
        "soil_layers",
        "soil_damping_ratio",
        "impedance",
        "reference_a0",
        "base_soil",
        "interaction",
    ];
    let o = Obj::new(v, at, &fields, &[])?;
    let properties =
        |v: &Value, at: &str| pile_properties(&Obj::new(v, at, &PILE_PROPERTIES, &[])?);
    Ok(PilesSpec {
        properties: o.or("properties", properties, PilePropertiesSpec::default())?,
        layout: o.or("layout", |v, at| list(v, at, pile), Vec::new())?,
        grid: o.opt("grid", grid)?,
        layout_origin: o.or(
            "layout_origin",
            |v, at| choice(v, at, LAYOUT_ORIGINS),
            LayoutOrigin::default(),
        )?,
        head_z: o.opt("head_z", number)?,
        soil_profile: o.or(
            "soil_profile",
            |v, at| choice(v, at, SOIL_PROFILES),
            SoilProfile::Homogeneous,
        )?,
        soil_layers: o.or("soil_layers", |v, at| list(v, at, soil_layer), Vec::new())?,
        soil_damping_ratio: o.or("soil_damping_ratio", number, 0.0)?,
        impedance: o.or(
            "impedance",
            |v, at| choice(v, at, IMPEDANCES),
            ImpedanceMode::default(),
        )?,
        reference_a0: o.or("reference_a0", number, DEFAULT_REFERENCE_A0)?,
        base_soil: o.or("base_soil", boolean, false)?,
        interaction: o.or(
            "interaction",
            |v, at| choice(v, at, INTERACTIONS),
            Interaction::default(),
        )?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each choice's words are what `Serialize` writes for its value, so a case written out
    /// reads back.
    #[test]
    fn choices_are_written_as_they_are_read() {
        fn check<T: serde::Serialize>(names: &[(&str, T)]) {
            for (name, value) in names {
                assert_eq!(serde_json::to_value(value).unwrap(), Value::from(*name));
            }
        }
        check(INERTIA_AXES);
        check(SOIL_MODELS);
        check(IMPEDANCES);
        check(DIRECTIONS);
        check(VALUE_UNITS);
        check(TIPS);
        check(AXIAL_TIPS);
        check(LAYOUT_ORIGINS);
        check(SOIL_PROFILES);
        check(INTERACTIONS);
    }
}
