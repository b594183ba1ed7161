//! Plane-strain soil reactions against the computed table `tests/data/piles/planestrain_soil_reactions.csv`.
//!
//! The table (FORMULAS.md §2.2, status [C]) was computed independently of this crate when the
//! reference folder was written; it holds elastic values (D = 0), rounded to 4 decimals. Its
//! `*2` columns are Im S itself (not divided by a0).

use plinth_solver::plane_strain;
use plinth_solver::tolerance::{assert_close, Tol};

const TABLE: &str = include_str!("../../data/piles/planestrain_soil_reactions.csv");

/// The table is rounded to 4 decimals: half a unit in the last place is 5e-5. Allow 1e-4 so that
/// a rounding of the independent computation itself (double rounding) still passes, while any
/// real error (a wrong sign placement changes S_u by whole units, FORMULAS.md §2.2) fails.
const TABLE_TOL: Tol = Tol::abs(1e-4);

#[test]
fn reactions_match_the_computed_table() {
    let mut lines = TABLE.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(
        header,
        [
            "a0",
            "Sw1",
            "Sw2",
            "St1",
            "St2",
            "Su1_nu0.25",
            "Su2_nu0.25",
            "Su1_nu0.33",
            "Su2_nu0.33",
            "Su1_nu0.40",
            "Su2_nu0.40",
            "Su1_nu0.45",
            "Su2_nu0.45"
        ]
    );
    let mut rows = 0;
    for line in lines.filter(|l| !l.trim().is_empty()) {
        let v: Vec<f64> = line.split(',').map(|s| s.trim().parse().unwrap()).collect();
        let a0 = v[0];
        let sw = plane_strain::vertical(a0, 0.0).unwrap();
        assert_close(&format!("S_w1 at a0={a0}"), sw.re, v[1], TABLE_TOL);
        assert_close(&format!("S_w2 at a0={a0}"), sw.im, v[2], TABLE_TOL);
        let st = plane_strain::torsion(a0, 0.0).unwrap();
        assert_close(&format!("S_t1 at a0={a0}"), st.re, v[3], TABLE_TOL);
        assert_close(&format!("S_t2 at a0={a0}"), st.im, v[4], TABLE_TOL);
        // Columns for ν = 0.25, 0.33, 0.40, 0.45; "0.33" is ν = 1/3 (FORMULAS.md §2.2 lists
        // ν = 1/3; with 0.33 itself S_u differs by 4e-3 to 8e-2 and the check fails).
        for (k, nu) in [(5, 0.25), (7, 1.0 / 3.0), (9, 0.40), (11, 0.45)] {
            let su = plane_strain::horizontal(a0, nu, 0.0).unwrap();
            assert_close(&format!("S_u1 at a0={a0}, nu={nu}"), su.re, v[k], TABLE_TOL);
            assert_close(
                &format!("S_u2 at a0={a0}, nu={nu}"),
                su.im,
                v[k + 1],
                TABLE_TOL,
            );
        }
        rows += 1;
    }
    assert_eq!(rows, 40, "the table has 40 frequencies, 0.05 to 2.0");
}
