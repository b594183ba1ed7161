//! The 3-D view's state: the time shown (which is also the time chart's cursor: one `t`), playing
//! or paused, the slowdown, the mode animated, the exaggeration, the camera and the traced point.

use super::{App, Redraw};
use std::f64::consts::FRAC_PI_2;

/// How long one period takes on screen by default (s): the slowdown is chosen so that the
/// common period (for the paper's engine, 0.12 s) plays in this time. A display choice, not a
/// physical quantity; the slowdown is editable (`docs/theory.md §11.3`).
pub const PERIOD_ON_SCREEN_S: f64 = 4.0;

/// The slowdowns a user may set (×): from real time to a millionfold.
pub const SLOWDOWN_RANGE: (f64, f64) = (1.0, 1e6);

/// The zoom's range (× the size that fits the scene in the canvas).
pub const ZOOM_RANGE: (f64, f64) = (0.25, 16.0);

/// The camera of the orthographic view: the direction it looks from, and its zoom.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Rotation of the view about the vertical z axis (rad): 0 has x to the right.
    pub azimuth_rad: f64,
    /// Height of the eye above the horizontal (rad): π/2 looks straight down (plan), 0 is an
    /// elevation.
    pub elevation_rad: f64,
    /// Magnification over the size that fits the scene.
    pub zoom: f64,
}

/// The named views.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preset {
    /// From above: x to the right, y up.
    Plan,
    /// From −y: x to the right, z up.
    FrontElevation,
    /// From +x: y to the right, z up.
    SideElevation,
    /// From the (−x, −y, +z) side, the three axes equally foreshortened.
    Isometric,
}

impl Preset {
    /// Every preset with its key (the page's button `motion-view-KEY`).
    pub const ALL: [(Preset, &'static str); 4] = [
        (Preset::Plan, "plan"),
        (Preset::FrontElevation, "front"),
        (Preset::SideElevation, "side"),
        (Preset::Isometric, "iso"),
    ];
}

impl Camera {
    /// The camera of a named view at zoom 1.
    pub fn preset(p: Preset) -> Camera {
        let (azimuth_rad, elevation_rad) = match p {
            Preset::Plan => (0.0, FRAC_PI_2),
            Preset::FrontElevation => (0.0, 0.0),
            Preset::SideElevation => (FRAC_PI_2, 0.0),
            // The isometric eye is along (−1, −1, 1): 45° round and asin(1/√3) up (§11.3 of
            // docs/theory.md).
            Preset::Isometric => (-std::f64::consts::FRAC_PI_4, (1.0f64 / 3.0).sqrt().asin()),
        };
        Camera {
            azimuth_rad,
            elevation_rad,
            zoom: 1.0,
        }
    }
}

/// What the 3-D view shows and how.
#[derive(Clone, Debug, PartialEq)]
pub struct MotionView {
    /// The time shown (s), in `[0, period)`: the 3-D view's and the time chart's cursor.
    pub t_s: f64,
    /// The animation runs (it starts paused: see `dom/scene3d.rs`).
    pub playing: bool,
    /// Screen seconds per second of motion; `None`: a period in [`PERIOD_ON_SCREEN_S`].
    pub slowdown: Option<f64>,
    /// The natural mode animated alone (index into the modes), else the steady-state motion.
    pub mode: Option<usize>,
    /// The drawn motion's exaggeration; `None`: chosen automatically (`views::scene`).
    pub exaggeration: Option<f64>,
    /// The camera.
    pub camera: Camera,
    /// The point whose orbit is traced: a named point's or a block corner's name.
    pub trace: Option<String>,
}

impl Default for MotionView {
    fn default() -> Self {
        MotionView {
            t_s: 0.0,
            playing: false,
            slowdown: None,
            mode: None,
            exaggeration: None,
            camera: Camera::preset(Preset::Isometric),
            trace: None,
        }
    }
}

/// Everything the 3-D view's controls do.
#[derive(Clone, Debug, PartialEq)]
pub enum MotionMsg {
    /// Show this time (s; taken modulo the period): the scrubber, or a click on the time chart.
    SetTime(f64),
    /// A frame: this much wall-clock time (s) passed while playing.
    Advance(f64),
    /// Play or pause.
    Play(bool),
    /// Set the slowdown (×), or `None` for the automatic one.
    Slowdown(Option<f64>),
    /// Animate a mode alone (its index), or the steady-state motion.
    Mode(Option<usize>),
    /// Set the exaggeration (×), or `None` for the automatic one.
    Exaggeration(Option<f64>),
    /// Turn the view: azimuth and elevation steps (rad).
    Rotate(f64, f64),
    /// Zoom by this factor.
    Zoom(f64),
    /// A named view (zoom 1).
    Preset(Preset),
    /// Trace this point's orbit, or none.
    Trace(Option<String>),
}

/// The period the motion is shown over (s): the steady state's common period (or window).
pub fn period_s(app: &App) -> Option<f64> {
    let p = app.results.as_ref()?.analysis.steady_state.period.period_s;
    (p.is_finite() && p > 0.0).then_some(p)
}

/// The slowdown in use: the one set, else a period in [`PERIOD_ON_SCREEN_S`] (within
/// [`SLOWDOWN_RANGE`]).
pub fn slowdown(app: &App) -> f64 {
    app.view.motion.slowdown.unwrap_or_else(|| {
        let auto = period_s(app).map_or(1.0, |p| PERIOD_ON_SCREEN_S / p);
        auto.clamp(SLOWDOWN_RANGE.0, SLOWDOWN_RANGE.1)
    })
}

/// `t` brought into `[0, period)`; 0 when there is no period or `t` is not a number.
pub fn wrap_time(app: &App, t_s: f64) -> f64 {
    match period_s(app) {
        Some(p) if t_s.is_finite() => {
            let t = t_s.rem_euclid(p);
            if t < p {
                t
            } else {
                0.0
            }
        }
        _ => 0.0,
    }
}

/// Apply a message of the 3-D view; only the view and the time chart's cursor change.
pub(super) fn apply(app: &mut App, msg: MotionMsg) -> Redraw {
    let m = &mut app.view.motion;
    match msg {
        MotionMsg::SetTime(t) => m.t_s = t,
        MotionMsg::Advance(wall_s) => {
            let s = slowdown(app);
            let m = &mut app.view.motion;
            if wall_s.is_finite() && wall_s > 0.0 {
                m.t_s += wall_s / s;
            }
        }
        MotionMsg::Play(on) => m.playing = on,
        MotionMsg::Slowdown(s) => {
            m.slowdown = s
                .filter(|s| s.is_finite())
                .map(|s| s.clamp(SLOWDOWN_RANGE.0, SLOWDOWN_RANGE.1));
        }
        MotionMsg::Mode(i) => m.mode = i,
        MotionMsg::Exaggeration(e) => m.exaggeration = e.filter(|e| e.is_finite() && *e > 0.0),
        MotionMsg::Rotate(da, de) => {
            let c = &mut m.camera;
            c.azimuth_rad = (c.azimuth_rad + da).rem_euclid(std::f64::consts::TAU);
            c.elevation_rad = (c.elevation_rad + de).clamp(-FRAC_PI_2, FRAC_PI_2);
        }
        MotionMsg::Zoom(f) => {
            if f.is_finite() && f > 0.0 {
                m.camera.zoom = (m.camera.zoom * f).clamp(ZOOM_RANGE.0, ZOOM_RANGE.1);
            }
        }
        MotionMsg::Preset(p) => m.camera = Camera::preset(p),
        MotionMsg::Trace(name) => m.trace = name,
    }
    app.view.motion.t_s = wrap_time(app, app.view.motion.t_s);
    Redraw {
        outputs: false,
        motion: true,
        ..Redraw::default()
    }
}
