//! Gazetas (1991) soil under a block: printed check values, the digitised charts, limits, the axes mapped by geometry, the steady state against a direct solve and the time integrator, the G sweep.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use plinth_solver::analysis::{analyze_assembled, AnalysisOptions};
use plinth_solver::assemble::{assemble_case, Foundation};
use plinth_solver::case::case_from_value;
use plinth_solver::gazetas::{coefficients, impedance, static_stiffness, Base, Rectangle, A0_MAX};
use plinth_solver::integrate::{verify, IntegratorOptions};
use plinth_solver::rigid::point_transform;
use plinth_solver::soil::Soil;
use plinth_solver::sweep::{sweep, SweepOptions};
use plinth_solver::tolerance::{assert_close, Tol};
use plinth_solver::warning::Warning;
use plinth_tests::cases::{block_on_model, preset_json, three_harmonics};
use plinth_tests::data;
use plinth_tests::model::seed_soil;
use serde_json::{json, Value};
use std::f64::consts::{PI, TAU};

/// Round-off of a few floating-point operations.
const EXACT: Tol = Tol::rel(1e-12);

/// The soil of a case document.
fn doc_soil(doc: &Value) -> Soil {
    Soil {
        shear_modulus_pa: doc["soil"]["shear_modulus"].as_f64().unwrap(),
        poisson_ratio: doc["soil"]["poisson_ratio"].as_f64().unwrap(),
        density_kg_m3: doc["soil"]["density"].as_f64().unwrap(),
    }
}

/// The seed's 1.5 m block on Gazetas' soil, with these loads (or the seed's).
fn gazetas_case(impedance: &str, loads: Option<Value>) -> Value {
    block_on_model("gazetas_1991", impedance, loads)
}

#[test]
fn square_footing_static_stiffness_matches_the_printed_check() {
    // The square-footing check of docs/theory.md §1.6 (the SASSI-type benchmark note), ν = 1/3, in
    // units of G·B (translation) and G·B³ (rotation), B the half-side; printed to 3–5 digits, and
    // Table 1's formulas give them to that rounding: tolerance 1e-4 relative.
    let s = Soil {
        poisson_ratio: 1.0 / 3.0,
        ..seed_soil(0.3)
    };
    let (g, b) = (s.shear_modulus_pa, 1.5);
    let k = static_stiffness(&s, &Rectangle::new(2.0 * b, 2.0 * b).base);
    let printed = Tol::rel(1e-4);
    assert_close("K_z", k[2] / (g * b), 6.81, printed);
    assert_close("K_y", k[1] / (g * b), 5.40, printed);
    assert_close("K_x = K_y (L = B)", k[0], k[1], EXACT);
    assert_close("K_t", k[5] / (g * b.powi(3)), 8.3471, printed);
    assert_close("K_ry", k[4] / (g * b.powi(3)), 5.5836, printed);
}

#[test]
fn a_disk_approaches_its_closed_forms() {
    // Table 1 is written for a base of any shape; a disk of radius R (L = B = R, A = πR²,
    // I = πR⁴/4) against the exact disk of Bycroft/Reissner (4GR/(1−ν), 8GR/(2−ν),
    // 8GR³/(3(1−ν)), 16GR³/3). Tolerances: the fits' own discrepancies, measured here (0.7 %,
    // 0.9 %, 9.3 % and 6.1 %), rounded up; the source claims no accuracy for a disk.
    let s = seed_soil(0.3);
    let (g, nu, r) = (s.shear_modulus_pa, s.poisson_ratio, 2.0_f64);
    let i = PI * r.powi(4) / 4.0;
    let disk = Base {
        l_m: r,
        b_m: r,
        area_m2: PI * r * r,
        i_bx_m4: i,
        i_by_m4: i,
    };
    let k = static_stiffness(&s, &disk);
    let cases = [
        ("vertical", k[2], 4.0 * g * r / (1.0 - nu), 0.01),
        ("horizontal", k[1], 8.0 * g * r / (2.0 - nu), 0.01),
        (
            "rocking rx",
            k[3],
            8.0 * g * r.powi(3) / (3.0 * (1.0 - nu)),
            0.10,
        ),
        (
            "rocking ry",
            k[4],
            8.0 * g * r.powi(3) / (3.0 * (1.0 - nu)),
            0.10,
        ),
        ("torsion", k[5], 16.0 * g * r.powi(3) / 3.0, 0.07),
    ];
    for (what, ours, exact, rel) in cases {
        assert_close(what, ours, exact, Tol::rel(rel));
    }
}

/// The solver's coefficient for one chart curve of the CSV, at `(L/B, a0)`.
fn chart_value(coefficient: &str, l_over_b: f64, a0: f64) -> f64 {
    let c = |nu| coefficients(l_over_b, nu, a0);
    match coefficient {
        "k_z_nu_le_0.4" => c(0.3).k[2],
        "k_z_nu_0.5" => c(0.5).k[2],
        "k_y" => c(0.3).k[1],
        "c_z_nu_le_0.4" => c(0.3).c[2],
        "c_z_factor_nu_0.5" => c(0.5).c[2] / c(0.3).c[2],
        "c_y_nu_0.3" => c(0.3).c[1],
        "c_y_nu_0.5" => c(0.5).c[1],
        "c_rx" => c(0.3).c[3],
        "c_ry" => c(0.3).c[4],
        "c_t" => c(0.3).c[5],
        other => panic!("unknown coefficient {other}"),
    }
}

#[test]
fn dynamic_coefficients_match_every_digitised_chart_point() {
    // tests/data/soil/gazetas1991_charts.csv, read at run time: the solver's compact copy of the
    // charts and its interpolation reproduce every point. Tolerance 2e-4 absolute: the copy keeps
    // 4 decimals (±0.5e-4) and the file's a0 = 0.2222… is rounded to 4 decimals (≤ 0.5e-4 of the
    // steepest curve's slope, 2.3 per unit a0). The charts themselves are read to about ±0.01–0.02
    // (the file's header); that is the accuracy of the coefficients, not of this copy.
    let table = data::csv("soil/gazetas1991_charts.csv");
    let mut n = 0;
    for row in table.rows() {
        let (name, lb, a0) = (row.str("coefficient"), row.f64("L_over_B"), row.f64("a0"));
        let ours = chart_value(name, lb, a0);
        assert_close(
            &format!("{name} at L/B = {lb}, a0 = {a0} (line {})", row.line()),
            ours,
            row.f64("value"),
            Tol::abs(2e-4),
        );
        n += 1;
    }
    assert_eq!(n, 540, "every point of the file");
}

#[test]
fn between_chart_curves_the_coefficient_lies_between_them() {
    // Interpolation in B/L between two curves never leaves the band they bound.
    for a0 in [0.1, 0.7, 1.3, 1.9] {
        let (lo, hi) = (coefficients(4.0, 0.3, a0), coefficients(6.0, 0.3, a0));
        let mid = coefficients(5.0, 0.3, a0);
        for i in 0..6 {
            for (a, b, m) in [(lo.k[i], hi.k[i], mid.k[i]), (lo.c[i], hi.c[i], mid.c[i])] {
                assert!(
                    m >= a.min(b) - 1e-12 && m <= a.max(b) + 1e-12,
                    "{i} at {a0}"
                );
            }
        }
    }
}

#[test]
fn closed_form_coefficients_follow_table_1() {
    // Table 1's closed forms (docs/theory.md §1.6): k_x = 1, k_rx = 1 − 0.20 a0,
    // k_ry = 1 − 0.26 a0 (ν < 0.45), k_t = 1 − 0.14 a0, c̃_x = 1.
    for a0 in [0.0, 0.5, 1.0, 2.0] {
        let c = coefficients(3.0, 0.3, a0);
        assert_close("k_x", c.k[0], 1.0, EXACT);
        assert_close("k_rx", c.k[3], 1.0 - 0.20 * a0, EXACT);
        assert_close("k_ry", c.k[4], 1.0 - 0.26 * a0, EXACT);
        assert_close("k_t", c.k[5], 1.0 - 0.14 * a0, EXACT);
        assert_close("c_x", c.c[0], 1.0, EXACT);
        let half = coefficients(3.0, 0.49, a0);
        assert_close(
            "k_ry, ν ≈ 0.5",
            half.k[4],
            1.0 - 0.26 * a0 * 3f64.powf(0.3),
            EXACT,
        );
    }
}

#[test]
fn at_zero_frequency_the_impedance_is_the_static_stiffness() {
    let z = impedance(&seed_soil(0.3), 2.0, 5.985, 0.0);
    assert_eq!(z.a0, [0.0; 6]);
    for i in 0..6 {
        assert_close("k(0) = 1", z.dynamic_factor[i], 1.0, EXACT);
        assert_close("K(0) = K̄", z.stiffness[i], z.static_stiffness[i], EXACT);
    }
    // …and close to it at a0 → 0: within 1 % at a0 = 0.01 (the charts' slopes are below 1.2).
    let vs = (4.9e7f64 / 1700.0).sqrt();
    let small = impedance(&seed_soil(0.3), 2.0, 5.985, 0.01 * vs / 1.0);
    assert_close("a0", small.a0[0], 0.01, EXACT);
    for i in 0..6 {
        assert_close(
            "K(a0→0)",
            small.stiffness[i],
            z.static_stiffness[i],
            Tol::rel(0.012),
        );
    }
}

#[test]
fn beyond_the_charts_every_coefficient_is_held_at_a0_2() {
    for lb in [1.0, 2.99, 7.0, 40.0] {
        let end = coefficients(lb, 0.3, A0_MAX);
        for a0 in [2.5, 20.0] {
            assert_eq!(coefficients(lb, 0.3, a0), end, "L/B = {lb}, a0 = {a0}");
        }
    }
}

#[test]
fn a_block_turned_by_90_degrees_swaps_its_impedances() {
    // The same base with its long side along x, then along y: every mode along x becomes the
    // mode along y and rocking about x rocking about y, exactly (the modes follow geometry).
    let s = seed_soil(0.3);
    for omega in [0.0, 60.0, 400.0, 3000.0] {
        let along_y = impedance(&s, 2.0, 5.985, omega);
        let along_x = impedance(&s, 5.985, 2.0, omega);
        assert_eq!(along_x.a0, along_y.a0);
        for (i, j) in [(0, 1), (1, 0), (2, 2), (3, 4), (4, 3), (5, 5)] {
            assert_eq!(
                along_x.stiffness[i], along_y.stiffness[j],
                "{omega}: {i}/{j}"
            );
            assert_eq!(along_x.dashpot[i], along_y.dashpot[j], "{omega}: {i}/{j}");
        }
    }
}

#[test]
fn the_long_side_along_y_gets_gazetas_long_side_formulas() {
    // The seed's block is 2 m along x and 5.985 m along y. Gazetas' x is the long side: the
    // case's sliding along y is his K_x (long direction: the smaller of the two, 0.2/(0.75−ν)…
    // less), the case's rocking about y (in the x–z plane, across the short side) is his K_rx
    // (about the long axis, I_bx = long·short³/12: the softer rocking).
    let s = seed_soil(0.3);
    let z = impedance(&s, 2.0, 5.985, 0.0);
    let r = Rectangle::new(2.0, 5.985);
    assert!(!r.long_along_x);
    let g = static_stiffness(&s, &r.base);
    assert_eq!(z.static_stiffness[1], g[0], "case y = Gazetas x (long)");
    assert_eq!(z.static_stiffness[0], g[1], "case x = Gazetas y (short)");
    assert_eq!(z.static_stiffness[4], g[3], "case θy = Gazetas rx");
    assert_eq!(z.static_stiffness[3], g[4], "case θx = Gazetas ry");
    assert!(z.static_stiffness[1] < z.static_stiffness[0]);
    assert!(z.static_stiffness[4] < z.static_stiffness[3]);
    assert_close("I_bx", r.base.i_bx_m4, 5.985 * 8.0 / 12.0, EXACT);
}

/// Solve `Z(ω) X = F` for each load harmonic directly: Gazetas' impedance at the base centre,
/// moved to the C.G. by `Tᵀ K T`, minus `ω² M`, and the loads' own complex amplitudes.
fn direct_solve(doc: &Value) -> Vec<(f64, DVector<Complex64>)> {
    let a = assemble_case(&case_from_value(doc).unwrap()).unwrap();
    let Foundation::Block(b) = &a.foundation else {
        panic!("a block")
    };
    let s = doc_soil(doc);
    let t = point_transform(b.base_from_cg_m);
    let m = &a.assembled.system.mass;
    let mut out = Vec::new();
    for load in &a.assembled.loads {
        let plinth_solver::load::TimeLaw::Harmonics(terms) = &load.law else {
            panic!("harmonic loads")
        };
        for term in terms {
            let w = term.omega_rad_s;
            let z = impedance(&s, 2.0, 5.985, w);
            let kd = nalgebra::Matrix6::from_diagonal(&nalgebra::Vector6::from(z.stiffness));
            let cd = nalgebra::Matrix6::from_diagonal(&nalgebra::Vector6::from(z.dashpot));
            let (k, c) = (t.transpose() * kd * t, t.transpose() * cd * t);
            let zm = DMatrix::from_fn(6, 6, |i, j| {
                Complex64::new(k[(i, j)] - w * w * m[(i, j)], w * c[(i, j)])
            });
            let f = load
                .pattern
                .map(|p| p * Complex64::new(term.cos, -term.sin));
            out.push((w, zm.lu().solve(&f).expect("regular")));
        }
    }
    out
}

#[test]
fn frequency_dependent_steady_state_equals_a_direct_solve_at_each_harmonic() {
    // Three loads at 5, 15 and 40 Hz (a0 0.18 to 1.5): each harmonic of the steady state equals
    // the direct solve of Z(ω) X = F with Gazetas' impedance at that ω. Tolerance 1e-9 relative
    // to the largest component: two LU solves of the same 6×6 system in different orders.
    let doc = gazetas_case("frequency_dependent", Some(three_harmonics()));
    let a = assemble_case(&case_from_value(&doc).unwrap()).unwrap();
    assert!(a.assembled.frequency_dependent.is_some());
    let analysis = analyze_assembled(&a.assembled, &AnalysisOptions::sweep()).unwrap();
    let direct = direct_solve(&doc);
    assert_eq!(analysis.steady_state.harmonics.len(), 3);
    for (w, x) in direct {
        let h = analysis
            .steady_state
            .harmonics
            .iter()
            .find(|h| (h.omega_rad_s - w).abs() < 1e-9 * w)
            .expect("the harmonic is solved");
        let scale = x.iter().map(|v| v.norm()).fold(0.0, f64::max);
        for i in 0..6 {
            let tol = Tol::abs(1e-9 * scale);
            assert_close(&format!("Re x{i} at {w}"), h.response[i].re, x[i].re, tol);
            assert_close(&format!("Im x{i} at {w}"), h.response[i].im, x[i].im, tol);
        }
    }
    // The constant mode differs (its impedance is the 5 Hz one at every harmonic).
    let constant = gazetas_case("constant", Some(three_harmonics()));
    let c = assemble_case(&case_from_value(&constant).unwrap()).unwrap();
    let ca = analyze_assembled(&c.assembled, &AnalysisOptions::sweep()).unwrap();
    let d = (&ca.steady_state.harmonics[2].response - &analysis.steady_state.harmonics[2].response)
        .norm();
    assert!(d > 1e-3 * analysis.steady_state.harmonics[2].response.norm());
}

#[test]
fn constant_steady_state_matches_the_time_integrator() {
    // The seed's loads (tables cut to 6 harmonics in both) on Gazetas' soil at the reference
    // frequency: DOPRI5 in time on the same M, C, K. As for the piles (tests pile_case), rel_tol
    // 1e-10 gives agreement near 1e-11; 1e-8 leaves a margin for other platforms' rounding.
    let doc = gazetas_case("constant", None);
    let a = assemble_case(&case_from_value(&doc).unwrap()).unwrap();
    assert!(a.assembled.frequency_dependent.is_none());
    let mut options = AnalysisOptions::sweep();
    options.steady_state.max_table_harmonics = Some(6);
    let analysis = analyze_assembled(&a.assembled, &options).unwrap();
    let mut io = IntegratorOptions::standard();
    io.max_table_harmonics = Some(6);
    io.rel_tol = 1e-10;
    let v = verify(
        &a.assembled.system,
        &a.assembled.loads,
        &analysis.steady_state,
        &io,
    )
    .unwrap();
    assert!(v.max_rel_difference < 1e-8, "integrator vs Fourier: {v:?}");
}

#[test]
fn the_reference_frequency_defaults_to_the_lowest_harmonic_and_can_be_set() {
    let doc = gazetas_case("constant", Some(three_harmonics()));
    let a = assemble_case(&case_from_value(&doc).unwrap()).unwrap();
    let Foundation::Block(b) = &a.foundation else {
        panic!("a block")
    };
    let (f, _, z) = b.impedance.unwrap();
    assert_close("lowest harmonic", f, 5.0, EXACT);
    // K of the assembly is Gazetas' at 5 Hz, moved to the C.G.
    assert_eq!(b.soil_constants[2].stiffness, z.stiffness[2]);
    let vs = (doc_soil(&doc).shear_modulus_pa / 1700.0).sqrt();
    assert_close("a0 = ωB/V_s, B = 1 m", z.a0[0], TAU * 5.0 * 1.0 / vs, EXACT);
    let mut set = doc.clone();
    set["soil"]["reference_frequency_hz"] = json!(40);
    let a = assemble_case(&case_from_value(&set).unwrap()).unwrap();
    let Foundation::Block(b) = &a.foundation else {
        panic!("a block")
    };
    assert_eq!(b.impedance.unwrap().0, 40.0);
    // The warnings say it: the reference frequency, once; no harmonic is beyond a0 = 2.
    let w = &a.assembled.case_warnings;
    assert!(matches!(
        w[..],
        [Warning::SoilAtReferenceFrequency {
            frequency_dependent: false,
            ..
        }]
    ));
}

#[test]
fn harmonics_beyond_the_charts_are_warned_about_once() {
    // The seed's tables reach 600 Hz: a0 ≈ 22 on its soil.
    let doc = gazetas_case("frequency_dependent", None);
    let a = assemble_case(&case_from_value(&doc).unwrap()).unwrap();
    let beyond: Vec<_> = a
        .assembled
        .case_warnings
        .iter()
        .filter(|w| matches!(w, Warning::SoilBeyondRange { .. }))
        .collect();
    assert_eq!(beyond.len(), 1);
    let text = beyond[0].to_string();
    assert!(
        text.contains("Gazetas (1991)") && text.contains("a0 = 2"),
        "{text}"
    );
}

#[test]
fn richart_lysmer_is_the_same_in_both_impedance_modes() {
    // The seed's model is frequency independent: frequency_dependent changes nothing.
    let mut v = preset_json("paper-block-1.5m");
    let plain = assemble_case(&case_from_value(&v).unwrap()).unwrap();
    v["soil"]["impedance"] = json!("frequency_dependent");
    v["soil"]["reference_frequency_hz"] = json!(33);
    let fd = assemble_case(&case_from_value(&v).unwrap()).unwrap();
    assert!(fd.assembled.frequency_dependent.is_none());
    assert_eq!(fd.assembled.system, plain.assembled.system);
    assert!(fd.assembled.case_warnings.is_empty());
}

#[test]
fn a_pile_cap_refuses_frequency_dependent_base_soil() {
    let mut v = preset_json("paper-piles");
    v["soil"]["impedance"] = json!("frequency_dependent");
    let problems = plinth_solver::case::validate(&case_from_value(&v).unwrap()).unwrap_err();
    assert!(
        problems.iter().any(|p| p.field == "soil.impedance"),
        "{problems:?}"
    );
}

#[test]
fn the_g_sweep_on_gazetas_soil_equals_assembling_the_case_at_each_g() {
    // a0 = ωB/V_s depends on G, so K is not ∝ G: the sweep's shortcut must not scale. Each point
    // equals the case assembled and analysed at that G (bit for bit: the same path); and a
    // scaled K would have differed (the check has teeth).
    for mode in ["constant", "frequency_dependent"] {
        let doc = gazetas_case(mode, Some(three_harmonics()));
        let first = assemble_case(&case_from_value(&doc).unwrap()).unwrap();
        let options = SweepOptions {
            analysis: AnalysisOptions::sweep(),
            shortcuts: true,
        };
        let g0 = doc_soil(&doc).shear_modulus_pa;
        let gs = [1.0e7, g0, 2.0e8];
        let points = sweep(&doc, Some(&first), "soil.shear_modulus", &gs, &options).unwrap();
        for (p, g) in points.iter().zip(gs) {
            let mut at = doc.clone();
            at["soil"]["shear_modulus"] = json!(g);
            let a = assemble_case(&case_from_value(&at).unwrap()).unwrap();
            let own = analyze_assembled(&a.assembled, &options.analysis).unwrap();
            let swept = p.outcome.as_ref().expect("solved");
            assert_eq!(swept.system, own.system, "{mode} at G = {g}");
            let (x, y) = (
                swept.amplitudes.as_ref().unwrap(),
                own.amplitudes.as_ref().unwrap(),
            );
            for (s, o) in x.iter().zip(y) {
                assert_eq!(s.max_abs, o.max_abs, "{mode} at G = {g}");
            }
            let scaled = &first.assembled.system.stiffness * (g / g0);
            if g != g0 {
                assert!((&scaled - &own.system.stiffness).norm() > 1e-6 * scaled.norm());
            }
        }
    }
}
