//! Case format of a general n-DOF system: M, C, K as row lists and loads per DOF.
//!
//! ```json
//! {"kind": "general", "version": 1, "name": "paper-3dof",
//!  "dof_names": ["x1", "x2", "x3"],
//!  "mass": [[1, 2, 0], [1, 4, -2], [-1, 3, 5]],
//!  "damping": [[...], [...], [...]],
//!  "stiffness": [[...], [...], [...]],
//!  "loads": [{"dof": "x1", "name": "mean", "law": {"constant": 10}}, ...]}
//! ```
//!
//! `dof_names` is optional (default `x1 … xn`); matrices are SI (kg, N·s/m, N/m for translations)
//! and need not be symmetric. Each load component acts on one named DOF with a time law
//! ([`super::law::LawSpec`]).

use super::law::{check_format_version, LawSpec};
use crate::error::InputProblem;
use crate::load::LoadComponent;
use crate::range::{scale_in_range, Inputs, OutOfRange, Quantity};
use crate::system::LinearSystem;
use nalgebra::{DMatrix, DVector};
use serde::Serialize;

/// A general system case (seed Eq. 8; the seed's Eq. 14 example is the `paper-3dof` preset).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GeneralCase {
    /// Case format version; must equal [`super::FORMAT_VERSION`].
    pub version: u32,
    /// Case name.
    pub name: String,
    /// Optional description (free text).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// One name per DOF (default `x1 … xn`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dof_names: Option<Vec<String>>,
    /// Mass matrix M as a list of rows (kg, kg·m, kg·m² by DOF kind).
    pub mass: Vec<Vec<f64>>,
    /// Damping matrix C as a list of rows (N·s/m, N·m·s/rad, …).
    pub damping: Vec<Vec<f64>>,
    /// Stiffness matrix K as a list of rows (N/m, N·m/rad, …).
    pub stiffness: Vec<Vec<f64>>,
    /// Load components.
    pub loads: Vec<GeneralLoad>,
    /// The machines whose speed loads follow ([`super::machines`]).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub machines: Vec<super::machines::MachineSpec>,
    /// Design checks (absent: the defaults), as written: read by [`super::checks::read`]. Set by
    /// [`super::case_from_value`] from the case's JSON, not deserialized (a derived
    /// `Option<Value>` field costs the page 3 KB of code).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub checks: Option<serde_json::Value>,
}

/// One load component of a general case.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GeneralLoad {
    /// Name of the DOF the load acts on (one of the case's DOF names).
    pub dof: String,
    /// Optional label (default `F<i>`), used in messages.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Time law (N for a translation, N·m for a rotation).
    pub law: LawSpec,
    /// The machine whose speed its law follows ([`super::machines`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub machine: Option<String>,
}

fn matrix(
    rows: &[Vec<f64>],
    n: usize,
    field: &str,
    problems: &mut Vec<InputProblem>,
) -> DMatrix<f64> {
    if rows.len() != n {
        problems.push(InputProblem::new(
            field,
            format!("must have {n} rows (one per DOF), got {}", rows.len()),
        ));
    }
    let mut m = DMatrix::zeros(n, n);
    for (i, row) in rows.iter().enumerate() {
        if row.len() != n {
            problems.push(InputProblem::new(
                format!("{field}[{i}]"),
                format!("must have {n} entries (one per DOF), got {}", row.len()),
            ));
        }
        for (j, v) in row.iter().enumerate() {
            if !v.is_finite() {
                problems.push(InputProblem::new(
                    format!("{field}[{i}][{j}]"),
                    format!("must be a finite number (got {})", crate::number::short(*v)),
                ));
            } else if i < n && j < n {
                m[(i, j)] = *v;
            }
        }
    }
    m
}

impl GeneralCase {
    /// Number of DOFs: the length of `dof_names`, else the number of rows of `mass`.
    pub fn n_dof(&self) -> usize {
        self.dof_names
            .as_ref()
            .map(Vec::len)
            .unwrap_or(self.mass.len())
    }

    /// The DOF names (given, or `x1 … xn`).
    pub fn names(&self) -> Vec<String> {
        self.dof_names
            .clone()
            .unwrap_or_else(|| (1..=self.mass.len()).map(|i| format!("x{i}")).collect())
    }

    /// Check every field and build M, C, K and the loads, or list every problem at once.
    pub fn validate(&self) -> Result<ValidGeneral, Vec<InputProblem>> {
        let mut problems = Vec::new();
        check_format_version(self.version, "version", &mut problems);
        let names = self.names();
        let n = names.len();
        if n > crate::limits::MAX_DOFS {
            // Before any n × n matrix is built.
            problems.push(InputProblem::new(
                "mass",
                format!(
                    "a general system may have at most {} DOFs (got {n})",
                    crate::limits::MAX_DOFS
                ),
            ));
            return Err(problems);
        }
        if n == 0 {
            problems.push(InputProblem::new(
                "mass",
                "the system needs at least one DOF",
            ));
        }
        for (i, name) in names.iter().enumerate() {
            if name.trim().is_empty() {
                problems.push(InputProblem::new(
                    format!("dof_names[{i}]"),
                    "must not be empty",
                ));
            } else if names[..i].contains(name) {
                problems.push(InputProblem::new(
                    format!("dof_names[{i}]"),
                    format!("`{}` is used twice", crate::error::clip(name)),
                ));
            }
        }
        let mass = matrix(&self.mass, n, "mass", &mut problems);
        let damping = matrix(&self.damping, n, "damping", &mut problems);
        let stiffness = matrix(&self.stiffness, n, "stiffness", &mut problems);
        let mut loads = Vec::with_capacity(self.loads.len());
        for (i, load) in self.loads.iter().enumerate() {
            let dof = names.iter().position(|d| *d == load.dof);
            if dof.is_none() {
                problems.push(InputProblem::new(
                    format!("loads[{i}].dof"),
                    format!(
                        "`{}` is not a DOF of this case (DOFs: {})",
                        crate::error::clip(&load.dof),
                        crate::error::clip(&crate::error::joined(&names, ", "))
                    ),
                ));
            }
            let law = super::machines::law_at_machine(
                &load.law,
                load.machine.as_deref(),
                &self.machines,
                &format!("loads[{i}]"),
            );
            match law {
                Ok(None) => {}
                Ok(Some(law)) => {
                    if let Some(d) = dof {
                        let mut pattern = DVector::zeros(n);
                        pattern[d] = 1.0;
                        loads.push(LoadComponent {
                            name: load.name.clone().unwrap_or_else(|| format!("F{}", i + 1)),
                            pattern,
                            law,
                            machine: load
                                .machine
                                .as_ref()
                                .and_then(|m| self.machines.iter().position(|k| &k.name == m)),
                        });
                    }
                }
                Err(p) => problems.extend(p),
            }
        }
        super::machines::check_machines(&self.machines, &mut problems);
        crate::limits::check_counts(
            self.loads.len(),
            loads.iter().map(|l| &l.law),
            0,
            &mut problems,
        );
        if !problems.is_empty() {
            return Err(problems);
        }
        let mut inputs = Inputs::none();
        for (name, m) in [
            ("mass", &self.mass),
            ("damping", &self.damping),
            ("stiffness", &self.stiffness),
        ] {
            for (i, row) in m.iter().enumerate() {
                inputs.push_all(&format!("{name}[{i}]"), row);
            }
        }
        for (i, l) in self.loads.iter().enumerate() {
            l.law.inputs(&format!("loads[{i}].law"), &mut inputs);
        }
        for (i, m) in self.machines.iter().enumerate() {
            inputs.push(format!("machines[{i}].speed_rpm"), m.speed_rpm);
        }
        // Entries finite one by one may still be too large or too small for the solves
        // (crate::range): each matrix's scale is checked here.
        for (q, m) in [
            (Quantity::Mass, &mass),
            (Quantity::Damping, &damping),
            (Quantity::Stiffness, &stiffness),
        ] {
            if !scale_in_range(m.iter()) {
                problems.push(OutOfRange::new(q).named(&inputs).into());
            }
        }
        if !problems.is_empty() {
            return Err(problems);
        }
        Ok(ValidGeneral {
            inputs,
            system: LinearSystem {
                dof_names: names,
                mass,
                damping,
                stiffness,
            },
            loads,
        })
    }
}

/// A general case after validation: its matrices and its loads on the DOFs.
#[derive(Clone, Debug, PartialEq)]
pub struct ValidGeneral {
    /// M, C, K and the DOF names.
    pub system: LinearSystem,
    /// The load components (patterns on the DOFs).
    pub loads: Vec<LoadComponent>,
    /// The case's numeric inputs by dotted path ([`crate::range`]).
    pub inputs: Inputs,
}
