//! Tests of the page's state: messages in, what each keeps, what it re-solves.

use super::*;
use plinth_solver::analysis::AnalysisOptions;
use plinth_solver::assemble::{assemble, AssembledCase};
use plinth_solver::case::{case_from_value, validate};
use plinth_solver::sweep::{sweep, SweepOptions};
use plinth_solver::tolerance::{assert_close, Tol};
use serde_json::json;

/// The DOFs' amplitudes at 100 values of soil G over `range` (Pa), by the solver's sweep with or
/// without its exact shortcuts.
fn g_sweep(doc: &Value, assembled: &AssembledCase, range: (f64, f64), shortcuts: bool) -> Sweep {
    let gs: Vec<f64> = (0..100)
        .map(|i| range.0 + (range.1 - range.0) * i as f64 / 99.0)
        .collect();
    let options = SweepOptions {
        analysis: AnalysisOptions::sweep_dofs_only(),
        shortcuts,
    };
    let points = sweep(
        doc,
        Some(assembled),
        form::SHEAR_MODULUS_PATH,
        &gs,
        &options,
    )
    .unwrap();
    Sweep {
        values: points.iter().map(|p| p.value).collect(),
        stats: points
            .into_iter()
            .map(|p| p.outcome.unwrap().amplitudes.unwrap())
            .collect(),
        places: Vec::new(),
    }
}

/// The page opened on `preset`, with its G sweep computed as the worker would.
fn swept(preset: &str) -> App {
    let mut app = App::new(preset);
    complete_sweep(&mut app);
    app
}

#[test]
fn every_case_in_the_picker_solves() {
    for name in case_names() {
        let app = App::new(name);
        assert!(
            app.results.is_some(),
            "{name}: {:?} {:?}",
            app.case_problems,
            app.field_problems
        );
        assert!(!app.stale, "{name}");
        assert_eq!(app.preset, name);
    }
    assert!(case_names().iter().any(|n| n.starts_with("blank-piles")));
}

#[test]
fn a_unit_gets_and_loses_its_own_inertia() {
    let mut app = App::new("paper-block-1.5m");
    let tensor = |app: &App| {
        let sections = &app.results.as_ref().unwrap().sections;
        sections
            .mass_properties
            .as_ref()
            .unwrap()
            .inertia_tensor_kg_m2
    };
    let before = tensor(&app);
    update(
        &mut app,
        Msg::ToggleInertia {
            path: "units".into(),
            index: 0,
        },
    );
    // A zero own tensor is a point mass: nothing changes until it is edited.
    assert_eq!(tensor(&app), before);
    // One diagonal entry alone is not a physical tensor (named, results kept)…
    update(
        &mut app,
        Msg::Edit {
            path: "units[0].inertia[0][0]".into(),
            text: "500".into(),
        },
    );
    assert!(app.stale);
    assert!(
        app.field_problems.contains_key("units[0].inertia"),
        "{:?}",
        app.field_problems
    );
    // …all three (a solid sphere's) are.
    for d in 1..3 {
        update(
            &mut app,
            Msg::Edit {
                path: format!("units[0].inertia[{d}][{d}]"),
                text: "500".into(),
            },
        );
    }
    assert!(!app.stale, "{:?}", app.field_problems);
    let after = tensor(&app);
    let ixx = |t: &[[f64; 3]; 3]| t[0][0];
    assert_close(
        "I_xx grows by the unit's own",
        ixx(&after) - ixx(&before),
        500.0,
        Tol::rel(1e-9),
    );
    update(
        &mut app,
        Msg::ToggleInertia {
            path: "units".into(),
            index: 0,
        },
    );
    assert!(app.doc["units"][0].get("inertia").is_none());
    assert_eq!(tensor(&app), before);
}

#[test]
fn general_systems_resize_keeping_entries_and_refuse_bad_counts() {
    let mut app = App::new("paper-3dof");
    let k_before = app.doc["stiffness"].clone();
    update(&mut app, Msg::SetDofCount("5".into()));
    assert_eq!(app.dof_problem, None);
    let k = &app.doc["stiffness"];
    assert_eq!(k.as_array().unwrap().len(), 5);
    for i in 0..3 {
        for j in 0..3 {
            assert_eq!(k[i][j], k_before[i][j], "K[{i}][{j}] kept");
        }
    }
    // New DOFs repeat the last diagonal entry and are uncoupled.
    assert_eq!(k[4][4], k_before[2][2]);
    assert_eq!(k[3][0], 0.0);
    assert_eq!(app.doc["dof_names"].as_array().unwrap().len(), 5);
    assert!(app.results.is_some(), "the resized system solves");
    assert_eq!(app.results.as_ref().unwrap().analysis.system.n_dof(), 5);
    // Back to 3: the seed's system again.
    update(&mut app, Msg::SetDofCount("3".into()));
    assert_eq!(app.doc["stiffness"], k_before);
    for bad in ["0", "31", "two", "-1"] {
        update(&mut app, Msg::SetDofCount(bad.into()));
        let problem = app.dof_problem.clone().unwrap_or_default();
        assert!(problem.contains("number of DOFs"), "{bad}: {problem}");
        assert_eq!(app.doc["stiffness"], k_before, "{bad} leaves the case");
    }
    let mut block = App::new("paper-block-1.5m");
    update(&mut block, Msg::SetDofCount("4".into()));
    assert!(block.dof_problem.as_deref().unwrap().contains("six"));
}

#[test]
fn the_seed_3dof_case_is_said_to_be_unstable_once() {
    let app = App::new("paper-3dof");
    let messages = crate::views::messages(&app);
    let unstable: Vec<_> = messages
        .iter()
        .filter(|(_, m)| m.contains("unstable"))
        .collect();
    assert_eq!(unstable.len(), 1, "{messages:?}");
    assert!(unstable[0].0, "shown as a warning");
    assert!(unstable[0].1.contains("not reached from rest"));
}

#[test]
fn a_load_table_edits_cell_by_cell_or_as_pasted_text() {
    let mut app = App::new("paper-block-1.5m");
    let table = "loads[0].law.table.values";
    let cell = format!("{table}[3]");
    let r = update(
        &mut app,
        Msg::Edit {
            path: cell.clone(),
            text: "-1400".into(),
        },
    );
    assert_eq!(r.refresh_tables, vec![table.to_string()]);
    assert_eq!(json_path::get(&app.doc, &cell), Some(&Value::from(-1400.0)));
    assert!(!app.stale);
    // A bad cell is kept as typed and named; the results go stale.
    update(
        &mut app,
        Msg::Edit {
            path: cell.clone(),
            text: "-14o0".into(),
        },
    );
    assert_eq!(
        app.field_text(&cell, form::kind_of(&app.doc, &cell)),
        "-14o0"
    );
    assert!(app.field_problems.contains_key(&cell));
    assert!(app.stale);
    // Pasting the whole table replaces it and clears the cell's draft.
    // 90° in 5° steps: 18 samples, here with the closing row at 90°, as spreadsheet columns.
    let pasted: String = std::iter::once("angle\tF_ex\n".to_string())
        .chain((0..=18).map(|i| format!("{}\t{}\n", 5 * i, (i % 18) as f64 * 10.0 - 50.0)))
        .collect();
    let r = update(
        &mut app,
        Msg::EditTable {
            path: table.into(),
            text: pasted,
        },
    );
    assert_eq!(r.refresh_tables, vec![table.to_string()]);
    assert!(
        app.field_problems.is_empty() && app.drafts.is_empty(),
        "{:?}",
        app.field_problems
    );
    assert!(!app.stale, "{:?}", app.case_problems);
    // Too few rows for the step: the solver's message is shown at the table.
    update(
        &mut app,
        Msg::EditTable {
            path: table.into(),
            text: "1\n2\n3".into(),
        },
    );
    assert!(
        app.field_problems[table].contains("18 values"),
        "{:?}",
        app.field_problems
    );
}

/// The seed's 4-pile layout (±0.65 m, ±2.6425 m about the C.G.) is a 2 × 2 grid at
/// 1.3 m × 5.285 m: regenerating it must leave the results unchanged (same matrices).
#[test]
fn grid_generator_reproduces_the_seed_layout_and_names_bad_input() {
    let mut app = App::new("paper-piles");
    let before = app
        .results
        .as_ref()
        .unwrap()
        .analysis
        .system
        .stiffness
        .clone();
    update(
        &mut app,
        Msg::GeneratePileGrid {
            rows: "2".into(),
            columns: "2".into(),
            spacing_x: "1.3".into(),
            spacing_y: "5.285".into(),
        },
    );
    let after = &app.results.as_ref().unwrap().analysis.system.stiffness;
    for (a, b) in after.iter().zip(before.iter()) {
        assert_close(
            "K entry",
            *a,
            *b,
            Tol {
                rel: 1e-12,
                abs: 1e-3,
            },
        );
    }
    update(
        &mut app,
        Msg::GeneratePileGrid {
            rows: "0".into(),
            columns: "2".into(),
            spacing_x: "1".into(),
            spacing_y: "x".into(),
        },
    );
    assert!(app.grid_problem.as_deref().unwrap().contains("rows"));
}

/// The page's cross-check on the seed's block case: the integration reaches the Fourier
/// steady state to 1e-5 of the amplitude (page tolerance 1e-9 per step; the CLI's tighter
/// settings give ~1e-10, see block_physics), and any edit clears it.
#[test]
fn cross_check_agrees_on_the_engine_case_and_an_edit_clears_it() {
    let mut app = App::new("paper-block-0.3m");
    update(&mut app, Msg::SetOverlay(true));
    let v = cross_check(&app).expect("the block case integrates");
    assert!(v.max_rel_difference < 1e-5, "{:.3e}", v.max_rel_difference);
    let check = CrossCheck {
        result: Ok(v),
        fourier_ms: 1.0,
        integration_ms: 2.0,
    };
    update(&mut app, Msg::CrossChecked(check.clone()));
    assert_eq!(app.cross_check.as_ref(), Some(&check));
    update(
        &mut app,
        Msg::Edit {
            path: "soil.poisson_ratio".into(),
            text: "0.31".into(),
        },
    );
    assert!(app.cross_check.is_none() && !app.view.overlay_integration);
}

/// The page runs and times the cross-check, then sends it: kept while the overlay is on (a
/// view change keeps it), dropped when the overlay is off, cleared by unticking or an edit.
#[test]
fn a_cross_checked_message_is_kept_with_the_overlay_until_an_edit() {
    let mut app = App::new("paper-block-0.3m");
    let check = CrossCheck {
        result: Err("not run in this test".into()),
        fourier_ms: 1.5,
        integration_ms: 40.0,
    };
    update(&mut app, Msg::CrossChecked(check.clone()));
    assert!(app.cross_check.is_none(), "no overlay, no cross-check");
    update(&mut app, Msg::SetOverlay(true));
    assert!(app.results.is_some() && !app.stale);
    let redraw = update(&mut app, Msg::CrossChecked(check.clone()));
    assert!(redraw.outputs && !redraw.form);
    assert_eq!(app.cross_check.as_ref(), Some(&check));
    update(&mut app, Msg::SetMeasure(Measure::MaxAbs));
    assert_eq!(app.cross_check.as_ref(), Some(&check));
    update(&mut app, Msg::SetOverlay(false));
    assert!(app.cross_check.is_none());
    update(&mut app, Msg::SetOverlay(true));
    update(&mut app, Msg::CrossChecked(check));
    update(
        &mut app,
        Msg::Edit {
            path: "soil.poisson_ratio".into(),
            text: "0.31".into(),
        },
    );
    assert!(app.cross_check.is_none() && !app.view.overlay_integration);
}

#[test]
fn opens_with_the_engine_case_solved_and_a_sweep() {
    let app = swept("paper-block-1.5m");
    assert!(app.results.is_some() && !app.stale);
    let sweep = app.sweep().expect("block cases have a G sweep");
    // The uniform grid of 101 values, and any points added near the peaks.
    assert!(sweep.values.len() >= 101, "{}", sweep.values.len());
    assert!(!app.sweep_job.running);
}

/// The sweep point at the current G equals the full analysis at that G (same solver, two
/// paths through the state): 1e-9 relative is round-off of the refined extrema.
#[test]
fn the_shortcut_sweeps_equal_assembling_at_every_g() {
    // The pile case's shortcut (validated once, pile group and base soil per G) likewise.
    for preset in ["paper-block-1.5m", "paper-block-0.3m", "paper-piles"] {
        let app = App::new(preset);
        let case = case_from_value(&app.doc).unwrap();
        let first = assemble(&validate(&case).unwrap()).unwrap();
        let scaled = g_sweep(&app.doc, &first, app.view.sweep_range_pa, true);
        let assembled = g_sweep(&app.doc, &first, app.view.sweep_range_pa, false);
        assert_eq!(scaled.values, assembled.values);
        for (a, b) in scaled
            .stats
            .iter()
            .flatten()
            .zip(assembled.stats.iter().flatten())
        {
            // Round-off only: the scaling is exact algebra on the same matrices.
            let tol = Tol {
                rel: 1e-10,
                abs: 1e-14 * b.max_abs.max(1e-12),
            };
            assert_close(
                &format!("{preset} {} max|x|", b.dof),
                a.max_abs,
                b.max_abs,
                tol,
            );
            assert_close(
                &format!("{preset} {} half p-p", b.dof),
                a.half_peak_to_peak,
                b.half_peak_to_peak,
                tol,
            );
        }
    }
}

#[test]
fn sweep_agrees_with_the_full_analysis_at_the_same_g() {
    let mut app = swept("paper-block-1.5m");
    let g = app.sweep().unwrap().values[37];
    update(
        &mut app,
        Msg::Slide {
            path: form::SHEAR_MODULUS_PATH.into(),
            si: g,
        },
    );
    let full = app
        .results
        .as_ref()
        .unwrap()
        .analysis
        .amplitudes
        .clone()
        .unwrap();
    let swept = &app.sweep().unwrap().stats[37];
    for (a, b) in full.iter().zip(swept) {
        assert_close(
            &format!("{} half p-p", a.dof),
            b.half_peak_to_peak,
            a.half_peak_to_peak,
            Tol {
                rel: 1e-9,
                abs: 1e-18,
            },
        );
        assert_close(
            &format!("{} max |x|", a.dof),
            b.max_abs,
            a.max_abs,
            Tol {
                rel: 1e-9,
                abs: 1e-18,
            },
        );
    }
}

#[test]
fn bad_text_is_kept_named_and_leaves_stale_results() {
    let mut app = App::new("paper-block-1.5m");
    let before = app.results.as_ref().unwrap().analysis.amplitudes.clone();
    update(
        &mut app,
        Msg::Edit {
            path: form::SHEAR_MODULUS_PATH.into(),
            text: "-3".into(),
        },
    );
    // A negative modulus parses, then the solver names the field.
    assert!(
        app.field_problems.contains_key(form::SHEAR_MODULUS_PATH),
        "{:?}",
        app.field_problems
    );
    assert!(app.stale);
    assert_eq!(
        app.results.as_ref().unwrap().analysis.amplitudes,
        before,
        "last valid results kept"
    );
    update(
        &mut app,
        Msg::Edit {
            path: "units[0].mass".into(),
            text: "12x".into(),
        },
    );
    assert_eq!(
        app.field_text("units[0].mass", form::kind_of(&app.doc, "units[0].mass")),
        "12x"
    );
    assert!(app.field_problems["units[0].mass"].contains("12x"));
}

#[test]
fn unit_switch_converts_values_not_the_model() {
    let mut app = App::new("paper-block-1.5m");
    let doc = app.doc.clone();
    update(&mut app, Msg::SetUnits(UnitSystem::Kgf));
    assert_eq!(app.doc, doc);
    let kind = form::kind_of(&app.doc, form::SHEAR_MODULUS_PATH);
    assert_eq!(
        app.field_text(form::SHEAR_MODULUS_PATH, kind),
        "5000000",
        "seed: G = 0.5e7 kgf/m²"
    );
}

#[test]
fn rows_add_move_remove_and_garbage_import_keeps_the_case() {
    let mut app = App::new("paper-block-1.5m");
    let n = app.doc["units"].as_array().unwrap().len();
    update(
        &mut app,
        Msg::AddRow {
            path: "units".into(),
        },
    );
    assert_eq!(app.doc["units"].as_array().unwrap().len(), n + 1);
    update(
        &mut app,
        Msg::MoveRow {
            path: "units".into(),
            index: n,
            up: true,
        },
    );
    update(
        &mut app,
        Msg::RemoveRow {
            path: "units".into(),
            index: n - 1,
        },
    );
    assert_eq!(app.doc["units"].as_array().unwrap().len(), n);
    let doc = app.doc.clone();
    update(&mut app, Msg::Import("this is not json".into()));
    assert_eq!(app.doc, doc);
    assert!(app.case_problems[0].contains("not a readable JSON case"));
    // A key given twice is refused by name (issue 12, failure 7), the case kept.
    update(
        &mut app,
        Msg::Import(r#"{"kind": "block", "name": "a", "name": "b"}"#.into()),
    );
    assert_eq!(app.doc, doc);
    assert!(
        app.case_problems[0].contains("name: is given twice"),
        "{:?}",
        app.case_problems
    );
}

/// Total mass (kg) and combined C.G. (m) of the last results' mass properties.
fn mass_and_cg(app: &App) -> (f64, [f64; 3]) {
    let mp = app
        .results
        .as_ref()
        .unwrap()
        .sections
        .mass_properties
        .as_ref();
    let mp = mp.unwrap();
    (mp.total_mass_kg, mp.cg_m)
}

/// Issue 18, point 1: a change of depth moves the block's mass and centre; switching how they
/// are given keeps the block; a mass given directly that no longer fits the dimensions is said.
#[test]
fn the_block_s_mass_and_centre_follow_its_dimensions() {
    let mut app = App::new("paper-block-1.5m");
    let units_kg = 3603.0 + 2445.0 + 1500.0;
    // Seed Appendix 3: 43 092 kg of block; tolerances a few ulps of sums of products.
    assert_close(
        "seed Σ m",
        mass_and_cg(&app).0,
        units_kg + 43_092.0,
        Tol::rel(1e-14),
    );
    let edit = |app: &mut App, path: &str, text: &str| {
        update(
            app,
            Msg::Edit {
                path: path.into(),
                text: text.into(),
            },
        )
    };
    edit(&mut app, "block.depth", "0.8");
    assert!(!app.stale, "{:?}", app.case_problems);
    let block_kg = 2.0 * 5.985 * 0.8 * 2400.0;
    let (m, cg) = mass_and_cg(&app);
    assert_close("Σ m at 0.8 m", m, units_kg + block_kg, Tol::rel(1e-14));
    // The block's centre is 0.4 m below its top at −1.096 m: the C.G. by hand (seed Eq. 4).
    let cg_z = (2445.0 * -0.3 + 1500.0 * -0.721 + block_kg * (-1.096 - 0.4)) / m;
    assert_close("C.G. z at 0.8 m", cg[2], cg_z, Tol::abs(1e-14));
    let readout = crate::views::block_readout(&app).unwrap();
    assert!(readout.contains("22982.4 kg"), "{readout}");
    assert!(readout.contains("-1.496"), "{readout}");

    // Given directly: the same block, the same results.
    for (what, field) in [(BlockInput::Mass, "mass"), (BlockInput::Centre, "centre")] {
        update(
            &mut app,
            Msg::SetBlockGiven {
                what,
                directly: true,
            },
        );
        assert!(
            app.doc["block"].get(field).is_some(),
            "{}",
            app.doc["block"]
        );
        let (m2, cg2) = mass_and_cg(&app);
        assert_close("Σ m", m2, m, Tol::rel(1e-14));
        assert_close("C.G. z", cg2[2], cg[2], Tol::abs(1e-14));
    }
    // The 1.5 m block's mass typed over it: flagged, and the results are for that mass.
    edit(&mut app, "block.mass", "43092");
    let warnings = &app.results.as_ref().unwrap().analysis.warnings;
    assert!(
        warnings.iter().any(|w| matches!(
            w,
            plinth_solver::warning::Warning::BlockMassDiffersFromDimensions { .. }
        )),
        "{warnings:?}"
    );
    // Back to a density: the density 43 092 kg implies on 0.8 m, so the mass stays.
    update(
        &mut app,
        Msg::SetBlockGiven {
            what: BlockInput::Mass,
            directly: false,
        },
    );
    assert_close(
        "Σ m",
        mass_and_cg(&app).0,
        units_kg + 43_092.0,
        Tol::rel(1e-14),
    );
    assert!(app.doc["block"].get("mass").is_none());
}

/// Issue 18, points 2 and 13: "+ Add" puts a pile where none is (on the seed's four-pile layout,
/// the combined C.G., the layout's origin), the case stays valid, and the plan view lists it at
/// the combined C.G.; a pile typed at (0, 0) of a C.G.-relative layout is drawn there too.
#[test]
fn an_added_pile_goes_where_no_pile_is_and_is_drawn_there() {
    let mut app = App::new("paper-piles");
    update(
        &mut app,
        Msg::AddRow {
            path: "piles.layout".into(),
        },
    );
    assert!(
        !app.stale,
        "{:?} {:?}",
        app.case_problems, app.field_problems
    );
    let at = &app.doc["piles"]["layout"][4]["position"];
    let xy = |v: &Value| [v[0].as_f64().unwrap(), v[1].as_f64().unwrap()];
    // Of the 21 × 21 candidates the block's centre in plan is the freest; the block's centre is
    // (0, 0.425) in case coordinates and the layout is about the combined C.G.
    let cg = mass_and_cg(&app).1;
    assert_close("x about the C.G.", xy(at)[0], 0.0 - cg[0], Tol::abs(1e-12));
    assert_close(
        "y about the C.G.",
        xy(at)[1],
        0.425 - cg[1],
        Tol::abs(1e-12),
    );
    // Typed at (0, 0): the C.G. itself, listed there by the plan view's table.
    for (i, v) in ["0", "0"].iter().enumerate() {
        update(
            &mut app,
            Msg::Edit {
                path: format!("piles.layout[4].position[{i}]"),
                text: (*v).into(),
            },
        );
    }
    assert!(
        !app.stale,
        "{:?} {:?}",
        app.case_problems, app.field_problems
    );
    let table = crate::views::plan_table(&app).unwrap();
    let head = table
        .rows
        .iter()
        .find(|r| r[0] == "pile 5 head")
        .expect("the new pile");
    let cg = mass_and_cg(&app).1;
    let num = |s: &str| s.parse::<f64>().unwrap();
    // The table shows 6 significant digits: tolerance half a unit of the last.
    assert_close("head x", num(&head[1]), cg[0], Tol::abs(5e-7));
    assert_close("head y", num(&head[2]), cg[1], Tol::rel(5e-6));
}

/// Issue 18, point 13: renaming a unit, an output point or a DOF carries the new name into the
/// loads that name it, so the case stays valid.
#[test]
fn a_rename_carries_into_the_loads() {
    let mut app = App::new("paper-block-1.5m");
    update(
        &mut app,
        Msg::Edit {
            path: "units[0].name".into(),
            text: "diesel engine".into(),
        },
    );
    assert!(
        !app.stale,
        "{:?} {:?}",
        app.case_problems, app.field_problems
    );
    for load in app.doc["loads"].as_array().unwrap() {
        assert_eq!(load["point"], "diesel engine");
    }
    let mut app = App::new("paper-3dof");
    update(
        &mut app,
        Msg::Edit {
            path: "dof_names".into(),
            text: "x1, y2, x3".into(),
        },
    );
    assert!(
        !app.stale,
        "{:?} {:?}",
        app.case_problems, app.field_problems
    );
    let dofs: Vec<&str> = app.doc["loads"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l["dof"].as_str().unwrap())
        .collect();
    assert!(dofs.contains(&"y2") && !dofs.contains(&"x2"), "{dofs:?}");
}

/// Issue 11: "+ Add" on an empty list puts in the solver's new entry of that list (a list with
/// entries copies its last one), and the case stays valid: emptied by "Remove" and refilled by
/// "+ Add", each list of each blank case.
#[test]
fn add_on_an_empty_list_puts_in_the_new_entry_of_the_list() {
    let cases = [
        (
            "blank-block",
            "points",
            json!({"name": "point 1", "position": [0.0, 0.0, 0.0]}),
        ),
        (
            "blank-block",
            "units",
            json!({"name": "unit 1", "mass": 1000.0, "position": [0.0, 0.0, 0.0]}),
        ),
        (
            "blank-block",
            "loads[0].law.harmonics",
            json!({"freq_hz": 10.0, "amplitude": 0.0, "phase_rad": 0.0}),
        ),
        (
            "blank-piles",
            "machines",
            json!({"name": "machine 1", "speed_rpm": 1000.0, "running": true}),
        ),
        (
            "blank-general",
            "loads",
            json!({"name": "load 1", "dof": "x1",
            "law": {"harmonics": [{"freq_hz": 10.0, "amplitude": 0.0, "phase_rad": 0.0}]}}),
        ),
        (
            "blank-piles",
            "loads",
            json!({"name": "load 1", "point": [0.0, 0.0, 0.0], "direction": "fz",
            "law": {"harmonics": [{"freq_hz": 10.0, "amplitude": 0.0, "phase_rad": 0.0}]}}),
        ),
    ];
    let list_len = |app: &App, list: &str| {
        json_path::get(&app.doc, list)
            .and_then(Value::as_array)
            .map_or(0, Vec::len)
    };
    for (name, list, entry) in cases {
        let mut app = App::new(name);
        if list == "units" {
            // The blank load acts at the unit: put it at a point instead.
            app.doc["loads"][0]["point"] = json!([0.0, 0.0, 0.6]);
        }
        while list_len(&app, list) > 0 {
            update(
                &mut app,
                Msg::RemoveRow {
                    path: list.into(),
                    index: 0,
                },
            );
        }
        update(&mut app, Msg::AddRow { path: list.into() });
        assert_eq!(
            json_path::get(&app.doc, list),
            Some(&json!([entry])),
            "{name}: {list}"
        );
        assert!(
            app.results.is_some() && app.field_problems.is_empty() && app.case_problems.is_empty(),
            "{name}: {list}: {:?} {:?}",
            app.field_problems,
            app.case_problems
        );
    }
    // Without piles the case is refused at the layout; "+ Add" places one where the others were.
    let mut app = App::new("blank-piles");
    for _ in 0..4 {
        update(
            &mut app,
            Msg::RemoveRow {
                path: "piles.layout".into(),
                index: 0,
            },
        );
    }
    assert!(
        app.results.is_none() || app.stale,
        "no pile: nothing current"
    );
    update(
        &mut app,
        Msg::AddRow {
            path: "piles.layout".into(),
        },
    );
    assert_eq!(list_len(&app, "piles.layout"), 1);
    assert!(
        app.results.is_some() && !app.stale,
        "{:?} {:?}",
        app.field_problems,
        app.case_problems
    );
}

#[test]
fn a_slider_move_leaves_the_head_forces_for_after_the_charts_and_they_are_those_of_an_edit() {
    let g = |app: &App| app.shear_modulus_pa().unwrap();
    let mut app = App::new("paper-piles");
    let at = 1.3 * g(&app);
    let slide = Msg::Slide {
        path: form::SHEAR_MODULUS_PATH.into(),
        si: at,
    };
    let redraw = update(&mut app, slide);
    assert!(redraw.tables_later);
    let r = app.results.as_ref().unwrap();
    assert!(r.sections.pile_head_forces.is_none() && r.head_forces_of.is_some());
    assert!(complete_head_forces(&mut app));
    assert!(!complete_head_forces(&mut app), "computed once");
    let later = &app.results.as_ref().unwrap().sections;
    assert!(later.pile_head_forces.is_some());
    // All the sections at once from the same document, as the report makes them: the same.
    let assembled = assemble(&validate(&case_from_value(&app.doc).unwrap()).unwrap()).unwrap();
    let a = plinth_solver::analysis::analyze_assembled(&assembled.assembled, &page_options());
    let at_once = plinth_solver::report::sections(&assembled, &a.unwrap().steady_state);
    assert_eq!(*later, at_once);
    // A block has no head forces: its tables are drawn later, nothing is left to compute.
    let mut block = App::new("paper-block-1.5m");
    let slide = Msg::Slide {
        path: form::SHEAR_MODULUS_PATH.into(),
        si: 1.3 * g(&block),
    };
    assert!(update(&mut block, slide).tables_later);
    assert!(!complete_head_forces(&mut block));
}
