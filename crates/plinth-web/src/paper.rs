//! The seed's figures (`plinth_solver::seed_figures`) as the worker sends them to the page: the numbers the Paper view draws, and their packing.
//!
//! The figures are of the built-in cases, not of the case being edited: once computed they hold
//! for every revision, so the page keeps what comes back whatever the revision it answers, and the
//! worker carries their computation over from one request to the next (`sweep_job`).

use crate::packed::Reader;
use crate::state::Sweep;
pub use plinth_solver::seed_figures::TimeFigure;
use plinth_solver::seed_figures::{CaseCurves, Group, GroupFigures};
use plinth_solver::steady_state::TimeHistory;

/// One case of Figs. 4 or 6.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseFigure {
    /// The built-in case.
    pub preset: String,
    /// As the seed sets it (products of inertia neglected).
    pub seed: Sweep,
    /// With the products of inertia kept.
    pub full_tensor: Sweep,
    /// The time integration at each of its values of G (the values it could be run at; the
    /// amplitudes read from its samples).
    pub integrated: Sweep,
    /// The largest difference of the integrations from the Fourier steady state, relative to
    /// each DOF's max |x|.
    pub max_rel_difference: f64,
}

/// One group's figures.
#[derive(Clone, Debug, PartialEq)]
pub enum Figures {
    /// Fig. 3, as the solver computes it.
    Time(TimeFigure),
    /// Figs. 4 or 6: each case.
    AgainstG(Vec<CaseFigure>),
}

/// The groups computed so far, in the seed's order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Paper {
    /// Each group answered, with its figures or why they could not be computed (in words).
    pub groups: Vec<(Group, Result<Figures, String>)>,
}

fn case_figure(c: &CaseCurves) -> CaseFigure {
    let integrated = c.integrated.iter().filter_map(|p| {
        let a = p.amplitudes.as_ref().ok()?;
        Some((p.g_pa, a.clone()))
    });
    let (values, stats) = integrated.unzip();
    CaseFigure {
        preset: c.preset.to_string(),
        seed: Sweep::of_points(&c.seed),
        full_tensor: Sweep::of_points(&c.full_tensor),
        integrated: Sweep {
            values,
            stats,
            places: Vec::new(),
        },
        max_rel_difference: c.max_rel_difference,
    }
}

impl Paper {
    /// The page's figures of the solver's groups answered so far.
    pub fn of(answered: &[(Group, Result<GroupFigures, String>)]) -> Paper {
        let figures = |f: &GroupFigures| match f {
            GroupFigures::Time(t) => Figures::Time(t.clone()),
            GroupFigures::AgainstG(cases) => {
                Figures::AgainstG(cases.iter().map(case_figure).collect())
            }
        };
        Paper {
            groups: answered
                .iter()
                .map(|(g, f)| (*g, f.as_ref().map(figures).map_err(Clone::clone)))
                .collect(),
        }
    }

    /// The group's figures, if answered.
    pub fn group(&self, group: Group) -> Option<&Result<Figures, String>> {
        self.groups
            .iter()
            .find(|(g, _)| *g == group)
            .map(|(_, f)| f)
    }

    /// Every group is answered.
    pub fn complete(&self) -> bool {
        Group::ALL.iter().all(|g| self.group(*g).is_some())
    }

    /// `self` with the groups of `older` that it lacks (the figures hold for every revision).
    pub fn merged(self, older: &Paper) -> Paper {
        let groups = Group::ALL.iter().filter_map(|g| {
            let f = self.group(*g).or_else(|| older.group(*g))?;
            Some((*g, f.clone()))
        });
        Paper {
            groups: groups.collect(),
        }
    }

    /// Write the figures onto the end of `n` and `t` ([`Paper::unpack`] reads them back).
    pub fn pack_into(&self, n: &mut Vec<f64>, t: &mut Vec<String>) {
        n.push(self.groups.len() as f64);
        for (g, f) in &self.groups {
            n.push(Group::ALL.iter().position(|x| x == g).unwrap_or(0) as f64);
            match f {
                Err(why) => {
                    n.push(-1.0);
                    t.push(why.clone());
                }
                Ok(Figures::Time(f)) => {
                    n.extend([0.0, f64::from(u8::from(f.shooting))]);
                    n.push(f.growth_rate_per_s.unwrap_or(f64::NAN));
                    pack_history(n, t, &f.steady);
                    match &f.integrated {
                        Ok(h) => {
                            n.push(1.0);
                            pack_history(n, t, h);
                        }
                        Err(why) => {
                            n.push(0.0);
                            t.push(why.clone());
                        }
                    }
                }
                Ok(Figures::AgainstG(cases)) => {
                    n.extend([1.0, cases.len() as f64]);
                    for c in cases {
                        t.push(c.preset.clone());
                        n.push(c.max_rel_difference);
                        for s in [&c.seed, &c.full_tensor, &c.integrated] {
                            s.pack_into(n, t);
                        }
                    }
                }
            }
        }
    }

    /// The figures read from `u`, as [`Paper::pack_into`] wrote them (`u` notes short lists).
    pub fn unpack(u: &mut Reader) -> Paper {
        let mut groups = Vec::new();
        for _ in 0..u.count().unwrap_or(0) {
            let group = Group::ALL.get(u.number() as usize).copied();
            let figures = match u.number() as i64 {
                0 => {
                    let shooting = u.number() > 0.5;
                    let growth_rate_per_s = u.maybe();
                    let steady = unpack_history(u);
                    let integrated = match u.number() as i64 {
                        1 => Ok(unpack_history(u)),
                        _ => Err(u.text()),
                    };
                    Ok(Figures::Time(TimeFigure {
                        steady,
                        integrated,
                        shooting,
                        growth_rate_per_s,
                    }))
                }
                1 => {
                    let cases = (0..u.count().unwrap_or(0))
                        .map(|_| CaseFigure {
                            preset: u.text(),
                            max_rel_difference: u.number(),
                            seed: Sweep::unpack_from(u),
                            full_tensor: Sweep::unpack_from(u),
                            integrated: Sweep::unpack_from(u),
                        })
                        .collect();
                    Ok(Figures::AgainstG(cases))
                }
                _ => Err(u.text()),
            };
            match group {
                Some(g) => groups.push((g, figures)),
                None => u.refuse(),
            }
        }
        Paper { groups }
    }
}

fn pack_history(n: &mut Vec<f64>, t: &mut Vec<String>, h: &TimeHistory) {
    n.extend([h.dof_names.len() as f64, h.t_s.len() as f64]);
    t.extend(h.dof_names.iter().cloned());
    n.extend(&h.t_s);
    for v in &h.values {
        n.extend(v);
    }
}

fn unpack_history(u: &mut Reader) -> TimeHistory {
    let n_dofs = u.count().unwrap_or(0);
    let k = u.count().unwrap_or(0);
    let dof_names = (0..n_dofs).map(|_| u.text()).collect();
    let t_s = (0..k).map(|_| u.number()).collect();
    let values = (0..n_dofs)
        .map(|_| (0..k).map(|_| u.number()).collect())
        .collect();
    TimeHistory {
        t_s,
        dof_names,
        values,
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::packed::Packed;
    use plinth_solver::seed_figures::SeedFiguresRun;
    use plinth_solver::signal::AmplitudeStats;

    /// Fig. 3 as the solver computes it (one step), and Figs. 4 made up: a curve, an
    /// integration that failed; Figs. 6 could not be computed.
    pub(crate) fn sample() -> Paper {
        let mut run = SeedFiguresRun::new();
        assert!(run.step(), "Fig. 3 is one step");
        let mut paper = Paper::of(run.answered());
        let stats = |g: f64| {
            let names = ["p", "q", "r", "theta_x", "theta_y", "theta_z"];
            names
                .map(|d| AmplitudeStats {
                    dof: d.into(),
                    mean: 0.0,
                    min: -1e-6 * g,
                    max: 3e-6 * g,
                    max_abs: 3e-6 * g,
                    half_peak_to_peak: 2e-6 * g,
                    rms: 1e-6 * g,
                    t_min_s: 0.0,
                    t_max_s: 0.1,
                })
                .to_vec()
        };
        let sweep = |gs: &[f64]| Sweep {
            values: gs.to_vec(),
            stats: gs.iter().map(|g| stats(*g)).collect(),
            places: Vec::new(),
        };
        paper.groups.push((
            Group::Block,
            Ok(Figures::AgainstG(vec![CaseFigure {
                preset: "paper-block-1.5m".into(),
                seed: sweep(&[1.0e7, 2.0e7]),
                full_tensor: sweep(&[1.0e7, 2.0e7]),
                integrated: sweep(&[1.0e7]),
                max_rel_difference: 1e-7,
            }])),
        ));
        paper.groups.push((Group::Piles, Err("could not".into())));
        paper
    }

    #[test]
    fn the_figures_come_back_as_they_were_packed() {
        let paper = sample();
        assert!(paper.complete());
        let Some(Ok(Figures::Time(t))) = paper.group(Group::ThreeDof) else {
            panic!("{:?}", paper.group(Group::ThreeDof));
        };
        assert_eq!(t.steady.dof_names, ["x1", "x2", "x3"]);
        assert!(t.shooting && t.integrated.is_ok());
        let (mut n, mut txt) = (Vec::new(), Vec::new());
        paper.pack_into(&mut n, &mut txt);
        let packed = Packed {
            numbers: n,
            texts: txt,
        };
        let mut u = Reader::new(packed.clone());
        let back = Paper::unpack(&mut u);
        assert_eq!(u.finish(back), Some(paper.clone()));
        // A list cut short is noticed.
        let mut short = packed;
        short.numbers.truncate(short.numbers.len() - 3);
        let mut u = Reader::new(short);
        let back = Paper::unpack(&mut u);
        assert_eq!(u.finish(back), None);
    }

    #[test]
    fn a_newer_answer_keeps_the_groups_it_lacks() {
        let full = sample();
        let first = Paper {
            groups: full.groups[..1].to_vec(),
        };
        let later = Paper {
            groups: full.groups[1..].to_vec(),
        };
        assert!(!first.complete() && !later.complete());
        assert_eq!(later.merged(&first), full);
        assert_eq!(full.clone().merged(&first), full);
    }
}
