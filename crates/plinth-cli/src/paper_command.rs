//! `plinth paper FIGURE`: one of the seed's figures computed again (`plinth_solver::seed_figures`), printed as CSV.

use super::Failure;
use plinth_solver::number::exact;
use plinth_solver::seed_figures::{Figure, GroupFigures, SeedFiguresRun};
use plinth_solver::signal::AmplitudeStats;
use std::fmt::Write as _;

/// 1 kgf in N: G in the seed's unit, 10⁶ kgf/m².
const G_UNIT_PA: f64 = 1e6 * 9.80665;

/// The seed's figure `number` ("3", "4a", …, "6c"). Fig. 3: `series,t_s,` and a column per DOF
/// (`series` is `fourier` or `time_integration`, over the common period). Figs. 4 and 6:
/// `case,series,g_pa,g_1e6_kgf_per_m2,half_peak_to_peak,max_abs` of the figure's DOF at the
/// combined C.G. (m or rad); `series` is `seed` (the case as the seed sets it),
/// `products_of_inertia_kept` or `time_integration`. What the figure shows that differs from
/// the seed goes to `stderr`.
pub(crate) fn run_paper(number: &str, stderr: &mut String) -> Result<String, Failure> {
    let Some(figure) = Figure::ALL.into_iter().find(|f| f.number() == number) else {
        let all: Vec<&str> = Figure::ALL.iter().map(|f| f.number()).collect();
        return Err(Failure::Usage(format!(
            "`paper` needs one of the seed's figures: {}",
            all.join(", ")
        )));
    };
    let mut run = SeedFiguresRun::only(figure.group());
    let figures = match run.finish().first() {
        Some((_, Ok(f))) => f.clone(),
        Some((_, Err(why))) => return Err(Failure::Case(format!("error: {why}"))),
        None => return Err(Failure::Case("error: nothing was computed".into())),
    };
    let mut out = String::new();
    match (&figures, figure.dof()) {
        (GroupFigures::Time(t), _) => {
            let _ = writeln!(out, "series,t_s,{}", t.steady.dof_names.join(","));
            let mut rows = |series: &str, h: &plinth_solver::steady_state::TimeHistory| {
                for (j, ts) in h.t_s.iter().enumerate() {
                    let values: Vec<String> = h.values.iter().map(|v| exact(v[j])).collect();
                    let _ = writeln!(out, "{series},{},{}", exact(*ts), values.join(","));
                }
            };
            rows("fourier", &t.steady);
            match &t.integrated {
                Ok(h) => rows("time_integration", h),
                Err(why) => {
                    let _ = writeln!(stderr, "note: the time integration failed: {why}");
                }
            }
            if let Some(rate) = t.growth_rate_per_s.filter(|r| *r > 0.0) {
                let _ = writeln!(
                    stderr,
                    "note: Eq. 14 is unstable (free vibrations grow at {rate:.4} 1/s): the periodic response is not reached from rest; the time integration starts on it by shooting"
                );
            }
        }
        (GroupFigures::AgainstG(cases), Some(dof)) => {
            out.push_str("case,series,g_pa,g_1e6_kgf_per_m2,half_peak_to_peak,max_abs\n");
            for c in cases {
                let mut row = |series: &str, g: f64, a: &[AmplitudeStats]| {
                    if let Some(a) = a.get(dof) {
                        let _ = writeln!(
                            out,
                            "{},{series},{},{},{},{}",
                            c.preset,
                            exact(g),
                            exact(g / G_UNIT_PA),
                            exact(a.half_peak_to_peak),
                            exact(a.max_abs)
                        );
                    }
                };
                for p in &c.seed {
                    row("seed", p.value, &p.amplitudes);
                }
                for p in &c.full_tensor {
                    row("products_of_inertia_kept", p.value, &p.amplitudes);
                }
                for p in &c.integrated {
                    match &p.amplitudes {
                        Ok(a) => row("time_integration", p.g_pa, a),
                        Err(why) => {
                            let _ = writeln!(
                                stderr,
                                "note: {} at G = {} Pa: the time integration failed: {why}",
                                c.preset,
                                exact(p.g_pa)
                            );
                        }
                    }
                }
                let _ = writeln!(
                    stderr,
                    "note: {}: the time integration agrees with the Fourier steady state to {:.1e} of each DOF's max |x|",
                    c.preset, c.max_rel_difference
                );
            }
        }
        (GroupFigures::AgainstG(_), None) => {
            return Err(Failure::Case("error: the figure has no DOF".into()))
        }
    }
    Ok(out)
}
