//! The Paper view: the seed's Figs. 3, 4a–c and 6a–c on their own axes (G in 10⁶ kgf/m², as the seed), each beside the built-in time integration, with a line on what Plinth finds that differs.

use super::{dof_symbol, response_scale};
use crate::chart::{ChartSpec, Series, Style};
use crate::paper::{CaseFigure, Figures, TimeFigure};
use crate::state::{App, Sweep};
use crate::study::{Study, StudyKey};
use plinth_solver::seed_figures::Figure;

/// 10⁶ kgf/m² in Pa: the unit of G on the seed's Figs. 4 and 6.
const G_UNIT_PA: f64 = 1e6 * 9.80665;

/// The block's DOFs in the solver's order (the amplitudes of a curve are in this order).
const DOFS: [&str; 6] = ["p", "q", "r", "theta_x", "theta_y", "theta_z"];

/// The Paper view as the page shows it, once opened.
#[derive(Clone, Debug, PartialEq)]
pub struct PaperView {
    /// The figure shown.
    pub figure: Figure,
    /// What the figure shows and what Plinth finds that differs (or why it is not there yet).
    pub note: String,
    /// The figure, once its group is computed.
    pub chart: Option<ChartSpec>,
    /// Parts of the studies done and in all, while the figures are computed.
    pub progress: Option<(usize, usize)>,
}

/// The seed's caption of `figure`, as the figure list shows it.
pub fn caption(figure: Figure) -> &'static str {
    match figure {
        Figure::Fig3 => "Fig. 3: responses of the 3-DOF system (Eq. 14) against time",
        Figure::Fig4a => {
            "Fig. 4a: amplitude of p (translation along x) against G, block foundation"
        }
        Figure::Fig4b => "Fig. 4b: amplitude of θy (rotation about y) against G, block foundation",
        Figure::Fig4c => "Fig. 4c: amplitude of θz (rotation about z) against G, block foundation",
        Figure::Fig6a => "Fig. 6a: amplitude of p (translation along x) against G, pile foundation",
        Figure::Fig6b => "Fig. 6b: amplitude of θy (rotation about y) against G, pile foundation",
        Figure::Fig6c => "Fig. 6c: amplitude of θz (rotation about z) against G, pile foundation",
    }
}

/// The case in the legend.
fn case_label(preset: &str) -> &str {
    match preset {
        "paper-block-1.5m" => "1.5 m block",
        "paper-block-0.3m" => "0.3 m block",
        "paper-piles" => "4 piles",
        other => other,
    }
}

/// Fig. 3's chart and note.
fn time_figure(f: &TimeFigure) -> (ChartSpec, String) {
    let mut spec = ChartSpec::new(
        caption(Figure::Fig3),
        "t (s)",
        "x₁, x₂, x₃ (the system's own units)",
    );
    for (d, name) in f.steady.dof_names.iter().enumerate() {
        let points = |h: &plinth_solver::steady_state::TimeHistory| {
            h.t_s
                .iter()
                .copied()
                .zip(h.values[d].iter().copied())
                .collect()
        };
        spec.series.push(Series {
            label: format!("{name}: Fourier steady state"),
            points: points(&f.steady),
            color: d,
            style: Style::Line,
        });
        if let Ok(h) = &f.integrated {
            spec.series.push(Series {
                label: format!("{name}: time integration"),
                points: points(h),
                color: d,
                style: Style::Dashed,
            });
        }
    }
    let stability = match f.growth_rate_per_s {
        Some(rate) if rate > 0.0 => format!(
            "Eq. 14 is unstable: its free vibrations grow at {rate:.3} 1/s, so the periodic response the seed plots is never reached from rest (an integration from rest, as the seed's Runge–Kutta, grows without bound). "
        ),
        Some(_) => "Eq. 14's free vibrations decay. ".to_string(),
        None => String::new(),
    };
    let integration = match (&f.integrated, f.shooting) {
        (Ok(_), true) => "The time integration (dashed) starts on the periodic solution, found by shooting, and stays on it over the period.".to_string(),
        (Ok(_), false) => "The time integration (dashed) from rest, once its transient has decayed.".to_string(),
        (Err(why), _) => format!("The time integration could not be run: {why}."),
    };
    (spec, stability + &integration)
}

/// Figs. 4 and 6: the DOF `dof`'s amplitude of each case against G.
fn against_g(app: &App, figure: Figure, cases: &[CaseFigure], dof: usize) -> (ChartSpec, String) {
    let measure = app.view.measure;
    let name = DOFS[dof];
    let (scale, unit) = response_scale(name);
    let mut spec = ChartSpec::new(
        caption(figure),
        "G (10⁶ kgf/m²)",
        format!("{} {} ({unit})", dof_symbol(name).0, measure.label()),
    );
    let curve = |s: &Sweep| -> Vec<(f64, f64)> {
        let each = s.values.iter().zip(&s.stats);
        each.filter_map(|(g, a)| Some((g / G_UNIT_PA, measure.of(a.get(dof)?) * scale)))
            .collect()
    };
    let mut moved: f64 = 0.0;
    let mut agree: f64 = 0.0;
    for (i, c) in cases.iter().enumerate() {
        let label = case_label(&c.preset);
        let color = 2 * i;
        let (seed, full) = (curve(&c.seed), curve(&c.full_tensor));
        for ((_, s), (_, f)) in seed.iter().zip(&full) {
            if *s > 0.0 {
                moved = moved.max((f - s).abs() / s);
            }
        }
        for (label, points, color, style) in [
            (
                format!("{label}, as the seed (products of inertia neglected)"),
                seed,
                color,
                Style::Line,
            ),
            (
                format!("{label}, products of inertia kept (dashed)"),
                full,
                color,
                Style::Dashed,
            ),
            (
                format!("{label}, time integration (dots)"),
                curve(&c.integrated),
                color + 1,
                Style::Dots,
            ),
        ] {
            spec.series.push(Series {
                label,
                points,
                color,
                style,
            });
        }
        agree = agree.max(c.max_rel_difference);
    }
    let note = format!(
        "Lines: the Fourier steady state as the seed sets the case; dots: the built-in time integration at six values of G, which agrees with it to {agree:.0e} of max |x| (the seed found up to 10 %, which it put down to its load tables being given at discrete times: Plinth's two methods read the same tables the same way). Dashed: the products of inertia kept, which the seed neglects: they move this amplitude by up to {:.0} %.",
        moved * 100.0
    );
    (spec, note)
}

/// The Paper view of the page, once opened.
pub fn paper_view(app: &App) -> Option<PaperView> {
    let figure = app.view.paper_figure;
    if !app.view.studies.contains(&StudyKey::Paper) {
        return None;
    }
    let paper = match app.study(StudyKey::Paper) {
        Some((Study::Paper(p), _)) => Some(p),
        _ => None,
    };
    let complete = paper.is_some_and(|p| p.complete());
    let progress = (!complete && app.sweep_job.running && app.sweep_job.parts.1 > 0)
        .then_some(app.sweep_job.parts);
    let mut view = PaperView {
        figure,
        note: String::new(),
        chart: None,
        progress,
    };
    let group = paper.and_then(|p| p.group(figure.group()));
    match (group, figure.dof()) {
        (Some(Ok(Figures::Time(f))), _) => {
            let (chart, note) = time_figure(f);
            (view.chart, view.note) = (Some(chart), note);
        }
        (Some(Ok(Figures::AgainstG(cases))), Some(dof)) => {
            let (chart, note) = against_g(app, figure, cases, dof);
            (view.chart, view.note) = (Some(chart), note);
        }
        (Some(Ok(_)), _) => {}
        (Some(Err(why)), _) => view.note = format!("This figure could not be computed: {why}"),
        (None, _) if app.sweeps_on_main_thread => {
            view.note = "The seed's figures are computed on a worker thread, which this browser did not start: on the page's own thread their time integrations would hold it for seconds, so they are not computed here. `plinth sweep` on the built-in cases gives the same curves.".into();
        }
        (None, _) => {
            view.note = format!("Computing Fig. {} on the worker thread…", figure.number())
        }
    }
    Some(view)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::paper::Paper;
    use crate::state::{update, Msg};
    use crate::sweep_job::SweepReply;

    fn reply(revision: u64, paper: &Paper, complete: bool) -> Msg {
        let (mut numbers, mut texts) = (Vec::new(), Vec::new());
        paper.pack_into(&mut numbers, &mut texts);
        Msg::Swept(SweepReply::Studied {
            revision,
            key: StudyKey::Paper,
            study: crate::packed::Packed { numbers, texts },
            complete,
        })
    }

    fn edit_poisson(app: &mut App, text: &str) {
        update(
            app,
            Msg::Edit {
                path: "soil.poisson_ratio".into(),
                text: text.into(),
            },
        );
    }

    #[test]
    fn the_figures_are_drawn_from_any_answer_and_asked_for_until_complete() {
        let mut app = App::new("paper-block-1.5m");
        assert_eq!(paper_view(&app), None, "closed at first");
        update(&mut app, Msg::ShowSeedFigures);
        let asked = app.sweep_job.take_request().unwrap();
        assert!(asked.studies.contains(&StudyKey::Paper));
        let v = paper_view(&app).unwrap();
        assert_eq!(v.chart, None);
        assert!(v.note.starts_with("Computing Fig. 3"), "{}", v.note);
        // An edit supersedes the request; Fig. 3 answering the older one is still drawn (the
        // figures are of the built-in cases), and the newer request asks again.
        edit_poisson(&mut app, "0.31");
        let newer = app.sweep_job.take_request().unwrap();
        assert!(newer.studies.contains(&StudyKey::Paper));
        let sample = crate::paper::tests::sample();
        let fig3 = Paper {
            groups: sample.groups[..1].to_vec(),
        };
        update(&mut app, reply(asked.revision, &fig3, false));
        let v = paper_view(&app).unwrap();
        let chart = v.chart.unwrap();
        assert_eq!(
            chart.series.len(),
            6,
            "three DOFs, each with its integration"
        );
        let Some(Ok(Figures::Time(t))) = fig3.group(plinth_solver::seed_figures::Group::ThreeDof)
        else {
            panic!()
        };
        assert_eq!(
            chart.series[0].points[5],
            (t.steady.t_s[5], t.steady.values[0][5])
        );
        assert!(
            v.note.contains("unstable") && v.note.contains("shooting"),
            "{}",
            v.note
        );
        // Fig. 4a: the curve in µm against G in 10⁶ kgf/m², the integration's dots.
        update(&mut app, reply(newer.revision, &sample, true));
        update(&mut app, Msg::ShowFigure(Figure::Fig4a));
        let v = paper_view(&app).unwrap();
        let chart = v.chart.unwrap();
        assert_eq!(chart.x_label, "G (10⁶ kgf/m²)");
        assert_eq!(chart.series.len(), 3);
        let g = 2.0e7;
        let (x, y) = chart.series[0].points[1];
        assert!((x - g / G_UNIT_PA).abs() < 1e-12 && (y - 2e-6 * g * 1e6).abs() < 1e-9);
        assert_eq!(chart.series[2].points.len(), 1);
        // The measure chosen: max |x|.
        update(&mut app, Msg::SetMeasure(crate::state::Measure::MaxAbs));
        let y_max = paper_view(&app).unwrap().chart.unwrap().series[0].points[1].1;
        assert!((y_max - 3e-6 * g * 1e6).abs() < 1e-9);
        update(&mut app, Msg::ShowFigure(Figure::Fig6b));
        let v = paper_view(&app).unwrap();
        assert!(v.chart.is_none() && v.note.contains("could not be computed: could not"));
        // Complete: no later request asks for them again.
        edit_poisson(&mut app, "0.32");
        let later = app.sweep_job.take_request().unwrap();
        assert!(!later.studies.contains(&StudyKey::Paper), "{later:?}");
    }

    #[test]
    fn without_a_worker_thread_the_figures_are_not_computed_and_the_page_says_why() {
        let mut app = App::new("paper-block-1.5m");
        update(&mut app, Msg::SweepsOnMainThread);
        update(&mut app, Msg::ShowSeedFigures);
        let asked = app.sweep_job.take_request();
        assert!(asked.is_none_or(|r| !r.studies.contains(&StudyKey::Paper)));
        let note = paper_view(&app).unwrap().note;
        assert!(
            note.contains("worker thread") && note.contains("plinth sweep"),
            "{note}"
        );
    }
}
