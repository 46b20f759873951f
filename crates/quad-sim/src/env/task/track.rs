//! Task track: follow a reference trajectory given in closed form over episode time, its
//! options (config keys `trajectory`, `trajectory_period`, `trajectory_size`, `lookahead`,
//! `track_success_rms`), its observation columns and its scoring ([`TaskModel`]).
//!
//! References, with `C` the config's `target`, `A` the size, `T` the period and
//! `theta = 2 pi t / T` (docs/environment.md states the same formulas):
//! * `lemniscate` (of Gerono, a figure-8): `p = C + (A sin theta, A/2 sin 2 theta, 0)`;
//! * `circle`: `p = C + A (cos theta, sin theta, 0)`;
//! * `takeoff_forward`: the paper's take-off-forward manoeuvre from rest at
//!   [`TAKEOFF_START`] through its [`TAKEOFF_WAYPOINTS`] (scaled by `A`), each leg a
//!   minimum-jerk blend `s(u) = 10 u^3 - 15 u^4 + 6 u^5` lasting its share of `T` by length,
//!   so velocity and acceleration are continuous and zero at each waypoint; at rest at the
//!   end after `T`.
//!
//! Velocity and acceleration are the exact time derivatives of the position.

use super::score::{norm2, Scoring};
use super::start::Draw;
use super::{obs_value, Episode, ObsColumns, Outcome, TaskConfig, TaskModel, OBS_STATE_DIM};
use super::{TAKEOFF_START, TAKEOFF_WAYPOINTS};
use crate::dynamics::State;
use crate::env::check::{invalid, positive};
use crate::error::{Result, SimError};
use std::f64::consts::PI;
use std::fmt;
use std::str::FromStr;

/// Most lookahead times.
pub const MAX_LOOKAHEAD: usize = 16;
/// Observation length of task track before its lookahead columns: hover's 22 plus the
/// reference velocity now.
pub const OBS_DIM_TRACK_BASE: usize = 25;
/// Columns per lookahead time: reference position minus position, reference velocity.
pub const LOOKAHEAD_COLUMNS: usize = 6;

/// Which reference task track follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Trajectory {
    /// A lemniscate of Gerono (figure-8) about the target, in the horizontal plane.
    #[default]
    Lemniscate,
    /// A circle about the target, in the horizontal plane, counter-clockwise from above.
    Circle,
    /// The paper's take-off-forward manoeuvre as minimum-jerk legs between its waypoints.
    TakeoffForward,
}

impl Trajectory {
    /// Name as used in Python.
    pub fn name(self) -> &'static str {
        match self {
            Trajectory::Lemniscate => "lemniscate",
            Trajectory::Circle => "circle",
            Trajectory::TakeoffForward => "takeoff_forward",
        }
    }
}

impl FromStr for Trajectory {
    type Err = SimError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "lemniscate" => Ok(Trajectory::Lemniscate),
            "circle" => Ok(Trajectory::Circle),
            "takeoff_forward" | "takeoff-forward" => Ok(Trajectory::TakeoffForward),
            _ => Err(SimError::UnknownName {
                arg: "trajectory",
                expected: "'lemniscate', 'circle', 'takeoff_forward'",
                got: s.to_owned(),
            }),
        }
    }
}

impl fmt::Display for Trajectory {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The options of task track (read by no other task).
#[derive(Debug, Clone, PartialEq)]
pub struct TrackOptions {
    /// The reference (key `trajectory`).
    pub trajectory: Trajectory,
    /// One lap of the lemniscate or circle, or the whole take-off-forward manoeuvre, s (key
    /// `trajectory_period`).
    pub period: f64,
    /// Lemniscate half-width, circle radius, or take-off-forward climb (the forward leg
    /// twice it), m (key `trajectory_size`).
    pub size: f64,
    /// Times ahead of now at which the observation shows the reference, s.
    pub lookahead: Vec<f64>,
    /// Success: RMS position error over the episode at most this, m (key
    /// `track_success_rms`).
    pub success_rms: f64,
}

impl Default for TrackOptions {
    fn default() -> Self {
        Self {
            trajectory: Trajectory::Lemniscate,
            period: 8.0,
            size: 1.0,
            lookahead: vec![0.1, 0.2, 0.5],
            success_rms: 0.1,
        }
    }
}

impl TrackOptions {
    /// The config keys of these options.
    pub const KEYS: [&'static str; 5] = [
        "trajectory",
        "trajectory_period",
        "trajectory_size",
        "lookahead",
        "track_success_rms",
    ];

    /// Checks every option; the error names its key.
    pub fn validate(&self) -> Result<()> {
        for (arg, v) in [
            ("trajectory_period", self.period),
            ("trajectory_size", self.size),
            ("track_success_rms", self.success_rms),
        ] {
            positive(arg, v)?;
        }
        if self.lookahead.len() > MAX_LOOKAHEAD {
            return Err(invalid(
                "lookahead",
                "at most 16 times",
                format!("{} times", self.lookahead.len()),
            ));
        }
        if let Some((k, t)) = self
            .lookahead
            .iter()
            .enumerate()
            .find(|(_, t)| !(t.is_finite() && **t >= 0.0))
        {
            return Err(invalid(
                "lookahead",
                "times in s, each finite and >= 0",
                format!("{t} at index {k}"),
            ));
        }
        Ok(())
    }

    /// Observation length of task track with these options.
    pub fn obs_dim(&self) -> usize {
        OBS_DIM_TRACK_BASE + LOOKAHEAD_COLUMNS * self.lookahead.len()
    }
}

/// The reference at one time: position (m), velocity (m/s), acceleration (m/s^2), world
/// frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    /// Position, m.
    pub p: [f64; 3],
    /// Velocity, m/s.
    pub v: [f64; 3],
    /// Acceleration, m/s^2.
    pub a: [f64; 3],
}

/// Minimum-jerk blend `s(u) = 10 u^3 - 15 u^4 + 6 u^5` on `[0, 1]` and its first two
/// derivatives: zero velocity and acceleration at both ends.
#[inline]
pub fn min_jerk(u: f64) -> (f64, f64, f64) {
    let u = u.clamp(0.0, 1.0);
    let w = 1.0 - u;
    (
        u * u * u * (10.0 + u * (-15.0 + 6.0 * u)),
        30.0 * u * u * w * w,
        60.0 * u * w * (1.0 - 2.0 * u),
    )
}

/// The reference of task track, resolved from its options.
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    trajectory: Trajectory,
    centre: [f64; 3],
    size: f64,
    period: f64,
    omega: f64,
    /// Take-off-forward: start, waypoints and each leg's duration, s.
    points: [[f64; 3]; 3],
    legs: [f64; 2],
    lookahead: Vec<f64>,
    control_hz: f64,
    success_rms2: f64,
}

impl Track {
    /// The reference of `opts` about `centre` (the config's `target`), evaluated at episode
    /// step `k` at time `k / control_hz`.
    pub fn new(opts: &TrackOptions, centre: [f64; 3], control_hz: f64) -> Self {
        let a = opts.size;
        let s = TAKEOFF_START;
        let at = |w: [f64; 3]| std::array::from_fn(|c| s[c] + a * (w[c] - s[c]));
        let points = [s, at(TAKEOFF_WAYPOINTS[0]), at(TAKEOFF_WAYPOINTS[1])];
        let len = |i: usize| norm2(std::array::from_fn(|c| points[i + 1][c] - points[i][c])).sqrt();
        let (l0, l1) = (len(0), len(1));
        let t0 = opts.period * l0 / (l0 + l1);
        Self {
            trajectory: opts.trajectory,
            centre,
            size: a,
            period: opts.period,
            omega: 2.0 * PI / opts.period,
            points,
            legs: [t0, opts.period - t0],
            lookahead: opts.lookahead.clone(),
            control_hz,
            success_rms2: opts.success_rms * opts.success_rms,
        }
    }

    /// Which reference this is.
    pub fn trajectory(&self) -> Trajectory {
        self.trajectory
    }

    /// Episode time of step `k`, s.
    #[inline]
    pub fn time(&self, step: u64) -> f64 {
        step as f64 / self.control_hz
    }

    /// Observation length.
    pub fn obs_dim(&self) -> usize {
        OBS_DIM_TRACK_BASE + LOOKAHEAD_COLUMNS * self.lookahead.len()
    }

    /// The reference at episode time `t` (s, >= 0).
    pub fn reference(&self, t: f64) -> Reference {
        let (c, a, w) = (self.centre, self.size, self.omega);
        match self.trajectory {
            Trajectory::Lemniscate => {
                let (s1, c1) = (w * t).sin_cos();
                let (s2, c2) = (2.0 * w * t).sin_cos();
                Reference {
                    p: [c[0] + a * s1, c[1] + 0.5 * a * s2, c[2]],
                    v: [a * w * c1, a * w * c2, 0.0],
                    a: [-a * w * w * s1, -2.0 * a * w * w * s2, 0.0],
                }
            }
            Trajectory::Circle => {
                let (s1, c1) = (w * t).sin_cos();
                Reference {
                    p: [c[0] + a * c1, c[1] + a * s1, c[2]],
                    v: [-a * w * s1, a * w * c1, 0.0],
                    a: [-a * w * w * c1, -a * w * w * s1, 0.0],
                }
            }
            Trajectory::TakeoffForward => {
                let (leg, u0) = if t < self.legs[0] {
                    (0, 0.0)
                } else {
                    (1, self.legs[0])
                };
                let d = self.legs[leg];
                let (s, ds, dds) = min_jerk((t - u0) / d);
                let (p0, p1) = (self.points[leg], self.points[leg + 1]);
                let span: [f64; 3] = std::array::from_fn(|k| p1[k] - p0[k]);
                Reference {
                    p: std::array::from_fn(|k| p0[k] + span[k] * s),
                    v: std::array::from_fn(|k| span[k] * ds / d),
                    a: std::array::from_fn(|k| span[k] * dds / (d * d)),
                }
            }
        }
    }

    /// Reference position at episode step `step`, m.
    #[inline(never)]
    pub fn position_at(&self, step: u64) -> [f64; 3] {
        self.reference(self.time(step)).p
    }

    /// Whether an episode of `step` scored steps whose squared position errors sum to
    /// `err2` (m^2) has an RMS error within the success threshold.
    #[inline]
    pub fn within_rms(&self, err2: f32, step: u64) -> bool {
        err2 as f64 <= self.success_rms2 * step as f64
    }
}

impl TaskModel for Track {
    const KEYS: &'static [&'static str] = &TrackOptions::KEYS;

    fn validate(cfg: &TaskConfig) -> Result<()> {
        cfg.track.validate()
    }

    fn from_config(cfg: &TaskConfig) -> Self {
        Track::new(cfg.track, cfg.target, cfg.control_hz)
    }

    fn obs_dim_of(cfg: &TaskConfig) -> usize {
        cfg.track.obs_dim()
    }

    fn obs_dim(&self) -> usize {
        Track::obs_dim(self)
    }

    fn obs_columns(&self, out: &mut Vec<ObsColumns>) {
        out.push((
            "reference_velocity".into(),
            OBS_STATE_DIM + 4,
            OBS_DIM_TRACK_BASE,
        ));
        for i in 0..self.lookahead.len() {
            let col = OBS_DIM_TRACK_BASE + LOOKAHEAD_COLUMNS * i;
            out.push((format!("lookahead_{i}_position"), col, col + 3));
            out.push((format!("lookahead_{i}_velocity"), col + 3, col + 6));
        }
    }

    fn fixed_waypoints(&self) -> Option<Vec<[f64; 3]>> {
        Some(vec![self.reference(0.0).p])
    }

    /// On the reference: at its start, with its start velocity added.
    fn start(&self, d: &Draw, hover_speeds: [f64; 4]) -> State<f64> {
        let r0 = self.reference(0.0);
        State {
            v: std::array::from_fn(|c| r0.v[c] + d.v[c]),
            ..d.about(r0.p, hover_speeds)
        }
    }

    #[inline]
    fn target(&self, _: &[[f64; 3]], _: usize, step: u64) -> [f64; 3] {
        self.position_at(step)
    }

    /// The error is to the reference at the step's time, the velocity term is on the
    /// velocity error, `err2` accumulates the squared position error, and success is an RMS
    /// error so far within `track_success_rms` without a crash.
    // Out of line, so that the other tasks' inlined scoring stays as it was.
    #[inline(never)]
    fn evaluate(
        &self,
        sc: &Scoring,
        s: &State<f64>,
        step: u64,
        ep: &mut Episode<'_>,
        a: &[f64; 4],
        a_prev: &[f64; 4],
    ) -> Outcome {
        let r = self.reference(self.time(step));
        let e: [f64; 3] = std::array::from_fn(|c| s.p[c] - r.p[c]);
        let ev: [f64; 3] = std::array::from_fn(|c| s.v[c] - r.v[c]);
        let Some(x) = sc.terms(s, e, ev, a, a_prev) else {
            return sc.unrepresentable();
        };
        ep.err2 += x.e2 as f32;
        Outcome {
            reward: sc.settle(x.shaping - x.action, x.crashed),
            crashed: x.crashed,
            success: !x.crashed && self.within_rms(ep.err2, step),
        }
    }

    /// After the shared columns, the reference velocity now and, per lookahead time `tau`,
    /// the reference position at `t + tau` minus the (observed) position and the reference
    /// velocity at `t + tau`.
    #[inline(never)]
    fn write_obs(
        &self,
        row: &mut [f32],
        copy: &mut [f32],
        state_part: &[f64; OBS_STATE_DIM],
        prev_action: [f32; 4],
        _: &[[f64; 3]],
        _: usize,
        step: u64,
    ) {
        let d = Track::obs_dim(self);
        let row = &mut row[..d];
        for (o, &x) in row.iter_mut().zip(state_part) {
            *o = obs_value(x);
        }
        row[OBS_STATE_DIM..OBS_STATE_DIM + 4].copy_from_slice(&prev_action);
        let t = self.time(step);
        let now = self.reference(t);
        for c in 0..3 {
            row[OBS_STATE_DIM + 4 + c] = obs_value(now.v[c]);
        }
        for (i, &tau) in self.lookahead.iter().enumerate() {
            let r = self.reference(t + tau);
            let col = OBS_DIM_TRACK_BASE + LOOKAHEAD_COLUMNS * i;
            for c in 0..3 {
                // From the observed error `p - r(t)`, so noise on the position shows here too.
                row[col + c] = obs_value((r.p[c] - now.p[c]) - state_part[c]);
                row[col + 3 + c] = obs_value(r.v[c]);
            }
        }
        if !copy.is_empty() {
            copy[..d].copy_from_slice(row);
        }
    }
}

#[cfg(test)]
#[path = "track_tests.rs"]
mod tests;
