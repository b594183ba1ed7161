//! The page's charts and what each one is, in words: the figures the skeleton builds (id, title, height) and the "What is this?" under each (what is plotted, the formula and its source, which amplitude).

/// One chart of the page.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Figure {
    /// The canvas's id (`chart-time`); the figure is `<id>-figure`.
    pub id: &'static str,
    /// Its name, for the canvas's label and the PNG button.
    pub title: &'static str,
    /// Its height in pixels.
    pub height: u32,
    /// What it shows, for people: "What is this?".
    pub about: &'static str,
}

const fn figure(id: &'static str, title: &'static str, height: u32, about: &'static str) -> Figure {
    Figure {
        id,
        title,
        height,
        about,
    }
}

/// The charts among the results, in the page's order.
pub const FIGURES: &[Figure] = &[
    figure("chart-time", "Response vs time", 360, "The steady-state motion of each DOF at the combined C.G. (or at the point chosen above) over one common period of the loads: x(t) = X₀ + Σ Re(Xₖ e^{iωₖt}), one complex solve (K − ω²M + iωC) Xₖ = Fₖ per load harmonic (seed Eqs. 8–13). Translations in µm, rotations in µrad. The curves sit off zero by the static offset X₀: max |x| includes it, half peak-to-peak does not. The overlay (dashed) is the built-in time integration of M x″ + C x′ + K x = F(t), the seed's Runge–Kutta check. With a range in the design checks (of the soil G or another input), the shaded band around each curve at the C.G. is where that DOF moves across the range: at each time, the least and the largest value over its 22 values (theory §12.7)."),
    figure("chart-sweep", "Amplitude vs soil G", 320, "The amplitude of each DOF against the soil's shear modulus G, everything else as set (seed Figs. 4 and 6), in the measure chosen above: half peak-to-peak (no static offset) or max |x| (with it). Each point is the case solved at that G; points are added near every peak until it is resolved. The marker is the current G."),
    figure("chart-speed", "Amplitude vs machine speed", 320, "The amplitude at the combined C.G. and at each output point against the first machine's speed, 0.1× to 1.5× its running speed, in the measure chosen above. The loads follow the speed (orders of it; an unbalance's force m·e·Ω²), and each point is the case solved at that speed (theory §15.4); with another machine running, the two machines' motions are added at their worst relative phase, the top of the beat (theory §15.3). With a range in the design checks, the grey bands are the speeds at which a load order meets a natural frequency somewhere across the range (its span, theory §12.7)."),
    figure("chart-speed-velocity", "Peak velocity vs machine speed", 280, "The largest velocity over the period, max |v|, against the first machine's speed, at the combined C.G. and each output point: v = dx/dt summed over every harmonic (for one harmonic, Ω times the half peak-to-peak displacement). Velocity is what vibration severity zones judge (theory §12.3)."),
    figure("chart-resonance", "Resonance picture", 260, "Each load harmonic at its frequency (a stem as tall as the largest DOF response it causes) and the undamped natural frequencies (grey lines, from K φ = ω² M φ). A harmonic near a natural frequency drives that mode at resonance; the design checks ask for a separation (theory §12.1). With a range in the checks (of the soil G or another input), the grey bands are where each natural frequency lies across it (theory §12.7)."),
    figure("chart-campbell", "Campbell diagram", 300, "Natural frequencies (flat lines: the undamped modes at the current inputs) and each machine's load orders, frequency = order × speed / 60, against the machine's speed; a dot where an order meets a natural frequency is a speed of resonance (theory §15.4). With a range in the design checks, the grey bands are where each natural frequency lies across it (theory §12.7)."),
    figure("chart-load", "Load component and its Fourier series", 240, "The chosen load component as given (the table's samples or its harmonic terms) and the Fourier series the solver uses: the trigonometric interpolant of the samples (seed Eqs. 7 and 9). A table of N samples a period holds ⌊N/2⌋ harmonics."),
    figure("chart-plan", "Plan view", 420, "The base of the block, the machine units, the pile heads (a raked pile also as a line from its head to where its tip lies in plan) and the output points seen from above, to scale (case coordinates in m, z up), with the combined C.G."),
    figure("chart-efficiency", "Pile group efficiency", 300, "The pile group's stiffness and damping in each mode with pile–soil–pile interaction, divided by the sum of the single piles', against frequency (theory §13.4), the load harmonics marked. 1 is no interaction; the vertical factors move the vertical and rocking modes, sliding and torsion have no sourced factor and stay 1."),
];

/// The soil-model comparison's chart (built with the comparison, `views/frame.rs`).
pub const COMPARE: Figure = figure("chart-compare", "Amplitude vs soil G, each soil model", 300, "The amplitude of the DOF chosen above, at the combined C.G., against the soil's shear modulus G under each soil model, everything else as set, in the measure chosen for the charts: half peak-to-peak (no static offset) or max |x| (with it). The case's own model is the solid line (the G sweep chart's); each other model is dashed, the case solved with that model at each G (theory §1.5–1.7) on the worker thread. How far apart the curves lie is how much the choice of soil model matters for this block; the marker is the current G.");

/// The assumption explorer's chart (built with the explorer, `dom/skeleton.rs`).
pub const EXPLORER: Figure = figure("chart-explore", "Largest change each choice makes", 300, "For each row of the table above, the largest change that switching that one modelling choice makes to any amplitude at the combined C.G. (half peak-to-peak or max |x|) and to any natural frequency, in per cent of the case as set (theory §16). The rows are sorted by effect: the choices on the left matter most for this case.");

/// The Paper view's chart (built with the view, `dom/skeleton.rs`).
pub const PAPER: Figure = figure("chart-paper", "The seed's figure", 340, "The seed paper's own figures computed again from the built-in cases (theory §17). Fig. 3: the 3-DOF system of Eq. 14 against time, the Fourier steady state (lines) and the built-in time integration (dashed) over the common period. Figs. 4a–c and 6a–c: the amplitude of one DOF at the combined C.G. against the soil's G in 10⁶ kgf/m², as the seed draws them, for the engine on the 1.5 m and the 0.3 m block and on four piles, in the measure chosen above: half peak-to-peak (no static offset) or max |x| (with it). Lines: as the seed sets the cases (products of inertia neglected); dashed: the products kept; dots: the time integration, as the seed set its curves beside Runge–Kutta.");

/// What each table of the results is, by the start of its title: "What is this?" under it.
const TABLES: &[(&str, &str)] = &[
    ("Amplitudes over the period", "Each DOF's motion (or the point's) over one common period of the loads: the mean is the static offset X₀ = K⁻¹F₀; max |x| includes it, half peak-to-peak, (max − min)/2, does not; the RMS is over the period. Velocity and acceleration are the same Fourier series differentiated."),
    ("Undamped natural frequencies", "The undamped modes of the matrices at the C.G.: K φ = ω² M φ, f = ω/2π (theory §7; at the reference frequency for frequency-dependent supports). Each shape is scaled so that its largest entry is +1; the dominant motion holds the largest share of the mode's kinetic energy φᵢ(Mφ)ᵢ. Damping is not used here: whether free vibrations decay is the stability, reported with the messages."),
    ("Mass matrix", "The mass matrix M of M x″ + C x′ + K x = F(t) at the combined C.G. (seed Eqs. 4–6), the units and the block together."),
    ("Damping matrix", "The damping matrix C at the combined C.G.: each support's dashpots moved there by Tᵀ C T (seed Eq. 1's transform T)."),
    ("Stiffness matrix", "The stiffness matrix K at the combined C.G.: each support's springs moved there by Tᵀ K T (seed Eq. 1's transform T)."),
    ("Inertia tensor about", "The inertia tensor of the units and the block together about the combined C.G. (seed Eq. 4): diagonal ∫(y² + z²) dm …, products J_xy = −∫ x y dm …, in the heading's unit."),
    ("Inertia used in the mass matrix", "The inertia the mass matrix M uses: the tensor above without its products, as the seed's Eq. 5 does (the case neglects them)."),
    ("Rigid parts", "Every rigid part of the foundation, the machine units and the block: each one's mass and C.G., from which the combined C.G. and the inertia follow (seed Eq. 4)."),
    ("Novak's constants", "Each pile's dimensionless constants at the reference a0 = ω r₀ / V_s: stiffness f·,1 and damping f·,2 of each mode (seed Table A2.1 after Novak; f9 < 0 in his sign convention), from which its head stiffness and damping follow (theory §2)."),
    ("Mass properties", "The machine units and the block together: the total mass, the combined C.G. and the inertia tensor about it (seed Eq. 4; products of inertia included unless the case neglects them)."),
    ("Soil under the base", "The spring and dashpot of each mode of the base on the soil: from the equivalent radii and seed Table A1.1 (Richart, Lysmer, Hall), or the chosen soil model at the reference frequency (theory §1)."),
    ("Piles:", "Each pile: where its head is, what it is, and its head stiffness and damping from Novak's constants (seed Table A2.1) at the reference a0 (theory §2)."),
    ("Pile", "The piles summed at the combined C.G., each pile's head matrices moved there by Tᵀ K T (theory §3), with pile–soil–pile interaction when the case asks for it (theory §13)."),
    ("Built-in time integration", "The equations of motion integrated in time (Dormand–Prince 5(4), theory §7), as the seed checked its results by Runge–Kutta, against the Fourier steady state: their largest difference over a period."),
    ("Design checks", "Each design check at the current inputs: its value, its limit and where the limit comes from, the margin (the distance to the limit as a share of it, positive on the safe side) and whether it passes (theory §12)."),
    ("Soil models compared", "The case analysed under each soil model, everything else as set (theory §1.5–§1.7): natural frequencies, and the motion at every named point as half peak-to-peak / max |x|."),
    ("What each modelling choice moves", "Each modelling choice of the case switched on its own, everything else as set, and the change of every amplitude and natural frequency in per cent of the case as set (theory §16)."),
    ("Plan view as a table", "The plan view's positions in numbers (case coordinates)."),
];

/// The "What is this?" of the table titled `title`.
pub fn table(title: &str) -> Option<&'static str> {
    TABLES
        .iter()
        .find(|(start, _)| title.starts_with(start))
        .map(|(_, about)| *about)
}

/// The chart `id` as it is drawn now, for the value at the cursor (`chart::readout`); `None`
/// for a chart that is not drawn or has no curves to read (the plan view, the bars).
pub fn chart(app: &crate::state::App, id: &str) -> Option<crate::chart::ChartSpec> {
    match id {
        "chart-time" => Some(super::time_chart(app)),
        "chart-sweep" => super::sweep_chart(app),
        "chart-speed" => super::speed_chart(app, false),
        "chart-speed-velocity" => super::speed_chart(app, true),
        "chart-campbell" => super::campbell_chart(app),
        "chart-load" => super::load_chart(app, app.view.load_index),
        "chart-efficiency" => super::efficiency_chart(app),
        "chart-compare" => super::soil_comparison(app).and_then(|c| c.chart),
        _ => None,
    }
}

/// The 3-D view's "What is this?".
pub const SCENE: &str = "The block, the machine units (boxes sized from their masses), the piles (lines down their axes, raked ones along their batter), the ground and, in layered soil, the layers' interfaces down to the piles' tips, drawn in 3-D. Play moves every vertex by the steady-state motion at the combined C.G. (seed Eq. 1: u = X + θ × r), exaggerated by the factor shown, at the time of the time chart's cursor; a mode from the modes table moves as its shape.";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_chart_says_what_it_is_once() {
        // Each figure has its own id and an explanation; those of amplitudes say which.
        let all: Vec<&Figure> = FIGURES.iter().chain([&EXPLORER, &PAPER]).collect();
        for (i, f) in all.iter().enumerate() {
            assert!(f.id.starts_with("chart-") && !f.title.is_empty(), "{f:?}");
            assert!(f.about.len() > 80 && f.about.ends_with('.'), "{}", f.id);
            assert!(all[..i].iter().all(|g| g.id != f.id), "{} twice", f.id);
        }
        for id in ["chart-time", "chart-sweep", "chart-explore", "chart-paper"] {
            let f = all.iter().find(|f| f.id == id).unwrap();
            assert!(
                f.about.contains("half peak-to-peak") && f.about.contains("max |x|"),
                "{id}: which amplitude"
            );
        }
        assert!(SCENE.contains("Eq. 1"));
    }

    #[test]
    fn every_table_of_every_preset_says_what_it_is() {
        // Every table the page lays out for each built-in case, once its studies are open.
        let mut missing = Vec::new();
        for preset in plinth_solver::presets::names() {
            // The studies alone (the speed sweep of two machines takes minutes in a debug build).
            let mut app = crate::state::App::new(preset);
            crate::state::update(&mut app, crate::state::Msg::CompareSoilModels);
            crate::state::update(&mut app, crate::state::Msg::ExploreAssumptions);
            if let Some(mut request) = app.sweep_job.take_request() {
                request.keys.clear();
                for reply in crate::sweep_job::SweepRun::replies(&request) {
                    crate::state::update(&mut app, crate::state::Msg::Swept(reply));
                }
            }
            let v = |f: fn(&crate::state::App) -> Option<super::super::Table>| f(&app);
            let mut tables: Vec<super::super::Table> = Vec::new();
            tables.extend(super::super::amplitude_view(&app).map(|a| a.0));
            tables.extend(super::super::checks::table(&app));
            tables.extend(super::super::cross_check_table(&app));
            tables.extend(v(super::super::modes_table));
            tables.extend(super::super::extra_tables(&app));
            tables.extend(super::super::matrix_tables(&app));
            tables.extend(super::super::plan_table(&app));
            tables.extend(super::super::soil_comparison(&app).map(|c| c.table));
            tables.extend(super::super::explorer(&app).and_then(|e| e.table));
            assert!(tables.len() >= 3, "{preset}");
            missing.extend(
                tables
                    .into_iter()
                    .filter(|t| table(&t.title).is_none())
                    .map(|t| format!("{preset}: {}", t.title)),
            );
        }
        assert!(missing.is_empty(), "no explanation for {missing:#?}");
    }

    #[test]
    fn the_value_at_the_cursor_is_the_drawn_curve_there() {
        // The engine case: the time chart read in the middle of its period names each DOF with
        // the value its curve has there (the spec's own points, interpolated); the G sweep too.
        let mut app = crate::state::App::new("paper-block-1.5m");
        crate::state::complete_sweep(&mut app);
        for id in ["chart-time", "chart-sweep"] {
            let spec = chart(&app, id).unwrap_or_else(|| panic!("{id}"));
            let s = &spec.series[0];
            let (x, y) = s.points[s.points.len() / 2];
            let text = crate::chart::readout(&spec, x).unwrap();
            assert!(text.starts_with(&format!("{}: ", spec.x_label)), "{text}");
            let part = format!("{}: {}", s.label, crate::units::format_number(y));
            assert!(text.contains(&part), "{id}: {text} lacks {part}");
        }
        assert!(chart(&app, "chart-plan").is_none());
    }

    #[test]
    fn the_value_at_the_cursor_says_the_band_under_it() {
        // With a soil G range checked, each DOF's curve of the time chart has its band under it;
        // the cursor's words give the band's span there: the solver's envelope at that sample
        // (a sample time, so no interpolation), in the chart's units.
        let mut app = crate::state::App::new("paper-block-1.5m");
        app.doc["checks"] = serde_json::json!({"shear_modulus_from": 0.5, "shear_modulus_to": 1.5});
        crate::state::solve(&mut app, false);
        crate::state::complete_sweep(&mut app);
        let spec = chart(&app, "chart-time").expect("the time chart");
        let e = crate::views::time::range_envelope(&app)
            .expect("the band")
            .clone();
        let j = e.t_s.len() / 3;
        let curve = spec
            .series
            .iter()
            .find(|s| s.style == crate::chart::Style::Line && !s.points.is_empty())
            .expect("a curve");
        let x = curve.points[j].0;
        let text = crate::chart::readout(&spec, x).unwrap();
        let d = curve.color;
        let scale = crate::views::response_scale(&e.dof_names[d]).0;
        let span = format!(
            "{}: {} (over the range {} to {})",
            curve.label,
            crate::units::format_number(curve.points[j].1),
            crate::units::format_number(e.lower[d][j] * scale),
            crate::units::format_number(e.upper[d][j] * scale)
        );
        assert!(text.contains(&span), "{text} lacks {span}");
    }
}
