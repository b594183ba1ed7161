//! Plane-strain soil reactions against the computed table `tests/data/piles/planestrain_soil_reactions.csv`.
//!
//! The table (docs/theory.md §2.2, status [C]) was computed independently of this crate when the
//! reference folder was written; it holds elastic values (D = 0), rounded to 4 decimals. Its
//! `*2` columns are Im S itself (not divided by a0).

use plinth_solver::plane_strain;
use plinth_solver::tolerance::{assert_close, Tol};
use plinth_tests::data;

/// The table is rounded to 4 decimals: half a unit in the last place is 5e-5. Allow 1e-4 so that
/// a rounding of the independent computation itself (double rounding) still passes, while any
/// real error (a wrong sign placement changes S_u by whole units, docs/theory.md §2.2) fails.
const TABLE_TOL: Tol = Tol::abs(1e-4);

#[test]
fn reactions_match_the_computed_table() {
    let table = data::csv("piles/planestrain_soil_reactions.csv");
    assert_eq!(
        table.header(),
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
    for row in table.rows() {
        let a0 = row.f64("a0");
        let sw = plane_strain::vertical(a0, 0.0).unwrap();
        assert_close(
            &format!("S_w1 at a0={a0}"),
            sw.re,
            row.f64("Sw1"),
            TABLE_TOL,
        );
        assert_close(
            &format!("S_w2 at a0={a0}"),
            sw.im,
            row.f64("Sw2"),
            TABLE_TOL,
        );
        let st = plane_strain::torsion(a0, 0.0).unwrap();
        assert_close(
            &format!("S_t1 at a0={a0}"),
            st.re,
            row.f64("St1"),
            TABLE_TOL,
        );
        assert_close(
            &format!("S_t2 at a0={a0}"),
            st.im,
            row.f64("St2"),
            TABLE_TOL,
        );
        // Columns for ν = 0.25, 0.33, 0.40, 0.45; "0.33" is ν = 1/3 (docs/theory.md §2.2 lists
        // ν = 1/3; with 0.33 itself S_u differs by 4e-3 to 8e-2 and the check fails).
        for (column, nu) in [
            ("0.25", 0.25),
            ("0.33", 1.0 / 3.0),
            ("0.40", 0.40),
            ("0.45", 0.45),
        ] {
            let su = plane_strain::horizontal(a0, nu, 0.0).unwrap();
            let (re, im) = (
                row.f64(&format!("Su1_nu{column}")),
                row.f64(&format!("Su2_nu{column}")),
            );
            assert_close(&format!("S_u1 at a0={a0}, nu={nu}"), su.re, re, TABLE_TOL);
            assert_close(&format!("S_u2 at a0={a0}, nu={nu}"), su.im, im, TABLE_TOL);
        }
        rows += 1;
    }
    assert_eq!(rows, 40, "the table has 40 frequencies, 0.05 to 2.0");
}
