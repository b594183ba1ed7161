//! The workspace-level tests, one module per subject, in one test binary (the solver is linked
//! once, not once per file). Shared helpers live in the `plinth_tests` library (`tests/src`).
//!
//! A new module must be declared here: a file in this folder that is not is never compiled.

mod block_case;
mod block_physics;
mod block_reference;
mod design_checks;
mod explore;
mod fuzz;
mod machines_speed;
mod pile_batter;
mod pile_case;
mod pile_interaction;
mod pile_layers;
mod pile_novak;
mod pile_plane_strain;
mod range_bands;
mod robust_format;
mod robust_numerics;
mod seed_figures;
mod soil_embedment;
mod soil_gazetas;
mod soil_models;
mod solver_analysis;
mod solver_case_format;
mod solver_integrator;
mod solver_laws;
mod solver_paper_3dof;
mod solver_properties;
mod solver_sdof;
mod solver_sweep_progressive;
mod tidy;
