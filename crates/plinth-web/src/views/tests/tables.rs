//! The amplitude, modes and matrix tables against the solver's results, the sampled history and
//! the system's own equations.

use super::*;

/// The amplitude table is the solver's statistics in µm and µrad under headers that say which
/// amplitude is which; its mean and RMS are those of the C.G. history sampled 512 times (exact by
/// discrete orthogonality: the seed's harmonics reach 72 times the fundamental, and their
/// products 144 < 512), and no sample lies outside its min and max.
#[test]
fn amplitude_table_is_the_solvers_statistics_in_micrometres() {
    for preset in ["paper-block-1.5m", "paper-piles", "paper-3dof"] {
        let app = solved(preset);
        let t = amplitude_table(&app).unwrap();
        assert!(
            t.title.contains("max |x| includes the static offset"),
            "{}",
            t.title
        );
        assert!(
            t.title.contains("half peak-to-peak does not"),
            "{}",
            t.title
        );
        assert_eq!(
            t.header,
            [
                "DOF",
                "mean",
                "min",
                "max",
                "max |x|",
                "half peak-to-peak",
                "RMS"
            ]
        );
        let stats = results(&app).analysis.amplitudes.as_deref().unwrap();
        let h = direct_history(&app);
        assert_eq!(t.rows.len(), stats.len());
        let peak = h
            .values
            .iter()
            .flatten()
            .map(|v| v.abs())
            .fold(0.0, f64::max);
        for ((row, s), samples) in t.rows.iter().zip(stats).zip(&h.values) {
            let (scale, _) = response_scale(&s.dof);
            assert_eq!(row[0], label_of(&s.dof));
            let cells: Vec<f64> = row[1..].iter().map(|c| num(c)).collect();
            let solver = [s.mean, s.min, s.max, s.max_abs, s.half_peak_to_peak, s.rms];
            for (k, (&cell, v)) in cells.iter().zip(solver).enumerate() {
                let what = format!("{preset} {} {}", s.dof, t.header[k + 1]);
                assert_close(&what, cell, v * scale, printed(6));
            }
            let n = samples.len() as f64;
            let mean = samples.iter().sum::<f64>() / n;
            let rms = (samples.iter().map(|x| x * x).sum::<f64>() / n).sqrt();
            // Round-off of summing 512 samples: 1e-12 of the largest response.
            let tol = Tol {
                rel: 1e-12,
                abs: 1e-12 * peak,
            };
            assert_close(
                &format!("{preset} {} sampled mean", s.dof),
                s.mean,
                mean,
                tol,
            );
            assert_close(&format!("{preset} {} sampled RMS", s.dof), s.rms, rms, tol);
            for &x in samples {
                assert!(s.min <= x + tol.abs && x <= s.max + tol.abs, "{}", s.dof);
            }
        }
    }
}

/// The modes table is the analysis' modes; each frequency it shows is one of the system's:
/// `‖(K − ω²M)φ‖ ≤ 1.01e-5 ‖ω²Mφ‖` with ω = 2π·f as shown (6 digits of f: 1e-5 of ω²), which a
/// table in rad/s or a swapped row would fail by far.
#[test]
fn modes_table_shows_the_systems_natural_frequencies() {
    for preset in ["paper-block-1.5m", "paper-block-0.3m", "paper-piles"] {
        let app = solved(preset);
        let t = modes_table(&app).unwrap();
        let sys = &results(&app).analysis.system;
        let modes = results(&app).analysis.modes.as_deref().unwrap();
        let mut header = vec!["mode", "f (Hz)", "dominant DOF", "energy share"];
        header.extend(sys.dof_names.iter().map(String::as_str));
        assert_eq!(t.header, header);
        assert_eq!(t.rows.len(), modes.len());
        assert_eq!(modes.len(), 6, "{preset}: six rigid-body modes");
        for (i, (row, m)) in t.rows.iter().zip(modes).enumerate() {
            assert_eq!(row[0], (i + 1).to_string());
            let f = num(&row[1]);
            assert_close(&format!("{preset} f{}", i + 1), f, m.freq_hz, printed(6));
            assert_eq!(row[2], m.dominant_dof);
            assert_eq!(row[3], format!("{:.0} %", m.dominant_share * 100.0));
            for (cell, v) in row[4..].iter().zip(&m.shape) {
                // Three decimals: half of 1e-3, and the "-0.000" of a tiny negative.
                assert_close("shape", num(cell), *v, Tol::abs(0.5e-3 * 1.001));
            }
            let w2 = (std::f64::consts::TAU * f).powi(2);
            let n = m.shape.len();
            let (mut residual, mut inertia) = (0.0f64, 0.0f64);
            for r in 0..n {
                let k_phi: f64 = (0..n).map(|c| sys.stiffness[(r, c)] * m.shape[c]).sum();
                let m_phi: f64 = (0..n).map(|c| sys.mass[(r, c)] * m.shape[c]).sum();
                residual += (k_phi - w2 * m_phi).powi(2);
                inertia += (w2 * m_phi).powi(2);
            }
            assert!(
                residual.sqrt() <= 1.01e-5 * inertia.sqrt(),
                "{preset} mode {}: residual {:.2e} of ω²Mφ",
                i + 1,
                residual.sqrt() / inertia.sqrt()
            );
        }
    }
}

/// The matrix tables are M, C, K to 5 digits; the mass matrix's translations are the total mass
/// of the case's parts (Σ m = 50 640 kg on the seed's engine).
#[test]
fn matrix_tables_are_the_systems_m_c_and_k() {
    for preset in ["paper-block-1.5m", "paper-piles", "paper-3dof"] {
        let app = solved(preset);
        let tables = matrix_tables(&app);
        let sys = &results(&app).analysis.system;
        assert_eq!(tables.len(), 3);
        for (t, (title, m)) in tables.iter().zip([
            ("Mass matrix M", &sys.mass),
            ("Damping matrix C", &sys.damping),
            ("Stiffness matrix K", &sys.stiffness),
        ]) {
            assert_eq!(
                t.title,
                format!("{title} (SI, DOFs {})", sys.dof_names.join(", "))
            );
            assert_eq!(t.header[1..], sys.dof_names[..]);
            assert_eq!(t.rows.len(), sys.n_dof());
            for (i, row) in t.rows.iter().enumerate() {
                assert_eq!(row[0], sys.dof_names[i]);
                for (j, cell) in row[1..].iter().enumerate() {
                    let what = format!("{preset} {title}[{i}][{j}]");
                    assert_close(&what, num(cell), m[(i, j)], printed(5));
                }
            }
        }
        if preset != "paper-3dof" {
            let mass = &tables[0];
            for i in 0..3 {
                assert_close(
                    "M translation",
                    num(&mass.rows[i][i + 1]),
                    50640.0,
                    printed(5),
                );
            }
        }
    }
}
