//! The field schema of machines and of what follows a machine's speed ([`super::machines`]), found
//! by [`super::schema::field`] through [`super::schema::fields`].

use super::schema::{
    bounded, flag, group, text, FieldSchema, Quantity as Q, NON_NEGATIVE, POSITIVE,
};

/// Help of `machines`.
const MACHINES_HELP: &str = "Machines and their running speeds. A load that names a machine follows its speed: a crank-angle table at that speed, harmonic terms by order of the speed, unbalance forces m·e·Ω². A machine switched off contributes none of its loads.";
/// Help of `loads[].machine`.
const LOAD_MACHINE_HELP: &str =
    "The machine whose speed this load follows (its name); empty for a load of fixed frequencies.";

/// The machines' entries.
#[rustfmt::skip]
pub static MACHINE_FIELDS: &[FieldSchema] = &[
    FieldSchema { help: Some(MACHINES_HELP), ..group("machines", "Machines") },
    group("machines[]", "Machine"),
    text("machines[].name", "Name"),
    bounded("machines[].speed_rpm", "Running speed", Q::SpeedRpm, &POSITIVE),
    flag("machines[].running", "Running"),
    FieldSchema { help: Some(LOAD_MACHINE_HELP), ..text("loads[].machine", "Machine") },
    bounded("loads[].law.harmonics[].order", "Order (× running speed)", Q::Ratio, &POSITIVE),
    bounded("loads[].law.harmonics[].unbalance_kg_m", "Unbalance m·e (kg·m)", Q::Plain, &NON_NEGATIVE),
    bounded("loads[].law.harmonics[].rated_speed_rpm", "At speed", Q::SpeedRpm, &POSITIVE),
];
