//! Task track: follow a reference trajectory given in closed form over episode time, its
//! options (config keys `trajectory`, `trajectory_period`, `trajectory_size`, `lookahead`,
//! `track_success_rms`), its observation columns and its scoring.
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

use super::{norm2, obs_value, representable, Outcome, Task, OBS_STATE_DIM};
use super::{TAKEOFF_START, TAKEOFF_WAYPOINTS};
use crate::dynamics::State;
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

fn invalid(arg: &'static str, expected: &str, got: impl fmt::Display) -> SimError {
    SimError::InvalidValue {
        arg,
        expected: expected.to_owned(),
        got: got.to_string(),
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
            if !(v.is_finite() && v > 0.0) {
                return Err(invalid(arg, "a finite number > 0", v));
            }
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

impl Task {
    /// [`Task::evaluate`] for task track at episode step `step` (>= 1): the error is to the
    /// reference at that step's time, the velocity term is on the velocity error, `err2`
    /// accumulates the squared position error, and success is an RMS error so far within
    /// `track_success_rms` without a crash.
    // Out of line, so that the other tasks' inlined scoring stays as it was.
    #[inline(never)]
    pub(super) fn evaluate_track(
        &self,
        track: &Track,
        s: &State<f64>,
        step: u64,
        err2: &mut f32,
        a: &[f64; 4],
        a_prev: &[f64; 4],
    ) -> Outcome {
        let r = track.reference(track.time(step));
        let e: [f64; 3] = std::array::from_fn(|c| s.p[c] - r.p[c]);
        if !representable(&e, s) {
            return Outcome {
                reward: -self.reward.crash,
                crashed: true,
                success: false,
            };
        }
        let e2 = norm2(e);
        let crashed =
            (self.ground && s.p[2] < 0.0) || s.r[8] < self.cos_max_tilt || e2 > self.max_distance2;
        let ev: [f64; 3] = std::array::from_fn(|c| s.v[c] - r.v[c]);
        let w = &self.reward;
        let mut reward =
            w.alive - w.pos * e2.sqrt() - w.vel * norm2(ev).sqrt() - w.rate * norm2(s.w).sqrt();
        let (mut a2, mut d2) = (0.0, 0.0);
        for k in 0..4 {
            a2 += a[k] * a[k];
            let d = a[k] - a_prev[k];
            d2 += d * d;
        }
        reward -= w.action * a2 + w.smooth * d2;
        *err2 += e2 as f32;
        if crashed {
            reward -= w.crash;
        }
        Outcome {
            reward,
            crashed,
            success: !crashed && track.within_rms(*err2, step),
        }
    }

    /// [`Task::write_obs`] for task track at episode step `step`: the state part (its
    /// position error to the reference now), the previous action, the reference velocity now
    /// and, per lookahead time `tau`, the reference position at `t + tau` minus the
    /// (observed) position and the reference velocity at `t + tau`.
    #[inline(never)]
    pub(super) fn write_track_obs(
        track: &Track,
        row: &mut [f32],
        copy: &mut [f32],
        state_part: &[f64; OBS_STATE_DIM],
        prev_action: [f32; 4],
        step: u64,
    ) {
        let d = track.obs_dim();
        let row = &mut row[..d];
        for (o, &x) in row.iter_mut().zip(state_part) {
            *o = obs_value(x);
        }
        row[OBS_STATE_DIM..OBS_STATE_DIM + 4].copy_from_slice(&prev_action);
        let t = track.time(step);
        let now = track.reference(t);
        for c in 0..3 {
            row[OBS_STATE_DIM + 4 + c] = obs_value(now.v[c]);
        }
        for (i, &tau) in track.lookahead.iter().enumerate() {
            let r = track.reference(t + tau);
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
mod tests {
    use super::*;
    use crate::env::config::EnvConfig;
    use crate::env::task::{Task, TaskKind};
    use crate::env::{AutoReset, VecEnvCore};

    const ALL: [Trajectory; 3] = [
        Trajectory::Lemniscate,
        Trajectory::Circle,
        Trajectory::TakeoffForward,
    ];

    fn track(trajectory: Trajectory, period: f64, size: f64) -> Track {
        let opts = TrackOptions {
            trajectory,
            period,
            size,
            ..TrackOptions::default()
        };
        Track::new(&opts, [0.3, -0.2, 2.0], 100.0)
    }

    /// Composite Simpson's rule of `f` over `[a, b]` in `n` (even) intervals.
    fn simpson(f: &dyn Fn(f64) -> [f64; 3], a: f64, b: f64, n: usize) -> [f64; 3] {
        let h = (b - a) / n as f64;
        let mut s = [0.0; 3];
        for i in 0..=n {
            let w = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            let y = f(a + i as f64 * h);
            for c in 0..3 {
                s[c] += w * y[c];
            }
        }
        s.map(|x| x * h / 3.0)
    }

    #[test]
    fn position_is_the_integral_of_velocity_and_velocity_of_acceleration() {
        for tr in ALL.map(|k| track(k, 6.0, 1.3)) {
            let t0 = 0.0;
            // Simpson's rule piece by piece: take-off-forward's jerk jumps between its legs.
            let breaks = [tr.legs[0], tr.period];
            let integral = |f: &dyn Fn(f64) -> [f64; 3], t1: f64| {
                let mut cuts = vec![t0];
                cuts.extend(breaks.iter().filter(|&&b| b > t0 && b < t1));
                cuts.push(t1);
                cuts.windows(2).fold([0.0; 3], |acc, w| {
                    let d = simpson(f, w[0], w[1], 2000);
                    std::array::from_fn(|c| acc[c] + d[c])
                })
            };
            for t1 in [0.37, 1.9, 2.0, 3.3, 5.99, 7.5] {
                let dp = integral(&|t| tr.reference(t).v, t1);
                let dv = integral(&|t| tr.reference(t).a, t1);
                let (r0, r1) = (tr.reference(t0), tr.reference(t1));
                for c in 0..3 {
                    let ep = (r1.p[c] - r0.p[c] - dp[c]).abs();
                    let ev = (r1.v[c] - r0.v[c] - dv[c]).abs();
                    assert!(ep < 1e-9, "{:?} t {t1} axis {c}: {ep}", tr.trajectory);
                    assert!(ev < 1e-8, "{:?} t {t1} axis {c}: {ev}", tr.trajectory);
                }
            }
        }
    }

    #[test]
    fn references_match_their_closed_forms() {
        let (cx, cy, cz) = (0.3, -0.2, 2.0);
        let (a, period) = (1.3, 6.0);
        let w = 2.0 * PI / period;
        for t in [0.0, 0.75, 1.5, 2.25, 4.1] {
            let th = w * t;
            let l = track(Trajectory::Lemniscate, period, a).reference(t);
            let want = [cx + a * th.sin(), cy + a * th.sin() * th.cos(), cz];
            let c = track(Trajectory::Circle, period, a).reference(t);
            let want_c = [cx + a * th.cos(), cy + a * th.sin(), cz];
            for k in 0..3 {
                assert!((l.p[k] - want[k]).abs() < 1e-14, "lemniscate t {t}");
                assert!((c.p[k] - want_c[k]).abs() < 1e-14, "circle t {t}");
            }
        }
        // A quarter lap of the circle: a quarter turn about the centre.
        let c = track(Trajectory::Circle, period, a).reference(period / 4.0);
        assert!((c.p[0] - cx).abs() < 1e-14 && (c.p[1] - (cy + a)).abs() < 1e-14);
        // The figure-8 crosses its centre every half lap, alternately heading +x and -x.
        let tr = track(Trajectory::Lemniscate, period, a);
        let half = tr.reference(period / 2.0);
        assert!((half.p[0] - cx).abs() < 1e-14 && (half.p[1] - cy).abs() < 1e-14);
        assert!(half.v[0] < 0.0 && tr.reference(0.0).v[0] > 0.0);
        // Take-off-forward: halfway up at a sixth of the period (its climb takes a third).
        let tf = track(Trajectory::TakeoffForward, period, a);
        let mid = tf.reference(period / 6.0);
        assert!((mid.p[2] - 0.5 * a).abs() < 1e-14 && mid.p[0] == 0.0);
        let mid = tf.reference(period / 3.0 + period / 3.0);
        assert!((mid.p[0] - a).abs() < 1e-14 && (mid.p[2] - a).abs() < 1e-14);
    }

    #[test]
    fn takeoff_forward_starts_and_ends_at_rest_at_its_waypoints() {
        for a in [1.0, 0.5] {
            let tr = track(Trajectory::TakeoffForward, 9.0, a);
            let start = tr.reference(0.0);
            assert_eq!(start.p, TAKEOFF_START);
            assert_eq!((start.v, start.a), ([0.0; 3], [0.0; 3]));
            // At rest at the first waypoint, between the legs.
            let mid = tr.reference(3.0);
            for c in 0..3 {
                assert!((mid.p[c] - a * TAKEOFF_WAYPOINTS[0][c]).abs() < 1e-14);
                assert!(mid.v[c].abs() < 1e-14);
            }
            for t in [9.0, 9.5, 100.0] {
                let end = tr.reference(t);
                for c in 0..3 {
                    assert!((end.p[c] - a * TAKEOFF_WAYPOINTS[1][c]).abs() < 1e-14);
                }
                assert_eq!((end.v, end.a), ([0.0; 3], [0.0; 3]));
            }
            // Velocity is continuous: no jump across the legs' junction or the end.
            for t in [3.0, 9.0] {
                let (b, c) = (tr.reference(t - 1e-9), tr.reference(t + 1e-9));
                assert!((0..3).all(|k| (b.v[k] - c.v[k]).abs() < 1e-6));
            }
        }
    }

    #[test]
    fn the_observed_reference_is_exact_in_episode_time() {
        for (kind, hz) in [
            (Trajectory::Circle, 100.0),
            (Trajectory::Lemniscate, 30.0),
            (Trajectory::TakeoffForward, 50.0),
        ] {
            let opts = TrackOptions {
                trajectory: kind,
                period: 4.0,
                lookahead: vec![0.0, 0.25, 1.0],
                ..TrackOptions::default()
            };
            let cfg = EnvConfig {
                task: TaskKind::Track,
                control_hz: hz,
                track: opts.clone(),
                ..EnvConfig::default()
            };
            let tr = Track::new(&opts, cfg.target, hz);
            let mut core = VecEnvCore::new(cfg, 3, AutoReset::Disabled, 1).unwrap();
            let d = core.obs_dim();
            assert_eq!(d, 25 + 18);
            let mut obs = vec![0.0f32; 3 * d];
            core.reset(Some(4), None, &mut obs).unwrap();
            let (mut rew, mut term, mut trunc) = (vec![0.0; 3], vec![false; 3], vec![false; 3]);
            let actions = vec![0.01f32; 12];
            for k in 0..=120u64 {
                if k > 0 {
                    core.step(&actions, &mut obs, &mut rew, &mut term, &mut trunc)
                        .unwrap();
                }
                let t = k as f64 / hz;
                for i in 0..3 {
                    let s = core.state(i);
                    let row = &obs[i * d..(i + 1) * d];
                    let now = tr.reference(t);
                    let close =
                        |x: f32, want: f64| (x as f64 - want).abs() <= 1e-6 * (1.0 + want.abs());
                    for c in 0..3 {
                        assert!(close(row[c], s.p[c] - now.p[c]), "{kind} step {k}");
                        assert!(close(row[22 + c], now.v[c]), "{kind} step {k}");
                        for (j, tau) in [0.0, 0.25, 1.0].into_iter().enumerate() {
                            let r = tr.reference(t + tau);
                            let col = 25 + 6 * j;
                            assert!(close(row[col + c], r.p[c] - s.p[c]), "{kind} step {k}");
                            assert!(close(row[col + 3 + c], r.v[c]), "{kind} step {k}");
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn success_is_an_rms_error_so_far_within_the_threshold() {
        let cfg = EnvConfig {
            task: TaskKind::Track,
            ..EnvConfig::default()
        };
        let task = Task::new(&cfg);
        let tr = task.track().unwrap();
        let state_at = |k: u64, off: f64| {
            let r = tr.reference(tr.time(k));
            State {
                p: [r.p[0] + off, r.p[1], r.p[2]],
                v: r.v,
                r: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
                w: [0.0; 3],
                m: [0.0; 4],
            }
        };
        let (mut reached, mut err2) = (0, 0.0f32);
        let score = |k, off, err2: &mut f32, reached: &mut usize| {
            task.evaluate(
                &state_at(k, off),
                &[[0.0; 3]],
                reached,
                k,
                err2,
                &[0.0; 4],
                &[0.0; 4],
            )
        };
        // Three steps 0.05 m off, then one 0.2 m off: RMS sqrt((3 * 0.0025 + 0.04) / 4) =
        // 0.109 m, beyond the default 0.1 m; a fifth step on the reference brings it back
        // under (0.0975 m).
        for (k, off, success) in [
            (1, 0.05, true),
            (2, 0.05, true),
            (3, 0.05, true),
            (4, 0.2, false),
            (5, 0.0, true),
        ] {
            let out = score(k, off, &mut err2, &mut reached);
            assert_eq!(out.success, success, "step {k}");
            assert!(!out.crashed);
            // Reward: alive minus the position term only (no velocity error, rates, action).
            assert!((out.reward - (1.0 - off)).abs() < 1e-12, "step {k}");
        }
        assert!((err2 as f64 - (3.0 * 0.0025 + 0.04)).abs() < 1e-6);
        assert_eq!(reached, 0);
        assert!(TrackOptions::KEYS
            .iter()
            .all(|k| EnvConfig::KEYS.contains(k)));
    }

    #[test]
    fn bad_options_name_their_key() {
        let bad = [
            (
                TrackOptions {
                    period: 0.0,
                    ..TrackOptions::default()
                },
                "trajectory_period",
            ),
            (
                TrackOptions {
                    size: f64::NAN,
                    ..TrackOptions::default()
                },
                "trajectory_size",
            ),
            (
                TrackOptions {
                    success_rms: -0.1,
                    ..TrackOptions::default()
                },
                "track_success_rms",
            ),
            (
                TrackOptions {
                    lookahead: vec![0.1, -0.2],
                    ..TrackOptions::default()
                },
                "lookahead",
            ),
            (
                TrackOptions {
                    lookahead: vec![0.1; 17],
                    ..TrackOptions::default()
                },
                "lookahead",
            ),
        ];
        for (opts, key) in bad {
            let e = opts.validate().unwrap_err().to_string();
            assert!(e.starts_with(&format!("{key}: expected")), "{e}");
        }
        TrackOptions::default().validate().unwrap();
        let e = "figure8".parse::<Trajectory>().unwrap_err().to_string();
        assert!(e.contains("trajectory") && e.contains("lemniscate"), "{e}");
    }
}
