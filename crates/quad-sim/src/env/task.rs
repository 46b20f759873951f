//! Tasks: hover, waypoint, square, takeoff-forward, track and takeoff_landing. A [`Task`]
//! samples the start state and the goal of an episode, writes one observation row, and
//! scores one step (reward, crash, success, waypoint advancement). Step-limit truncation and
//! autoreset live in the core.
//!
//! Every task but track is a list of waypoints the instance flies to in order: hover is the
//! one-point list `[target]` (never advanced), square and takeoff-forward fixed lists,
//! waypoint a configured list or one drawn per episode. Track follows a reference over
//! episode time (`task/track.rs`); takeoff_landing over episode time too, from and back
//! onto a floor (`task/landing.rs`).

use super::config::{EnvConfig, RewardWeights};
use crate::dynamics::State;
use crate::error::{Result, SimError};
use crate::rng::{in_ball, symmetric, unit, EnvRng};
use crate::so3::matmul;
use std::f64::consts::PI;
use std::fmt;
use std::str::FromStr;

mod landing;
mod lanes;
mod track;
pub use landing::{Contact, Landing, LandingMemory, LandingOptions, OBS_DIM_LANDING};
pub(super) use lanes::{action_sums, HoverBlock, HoverLanes};
pub use track::{
    min_jerk, Reference, Track, TrackOptions, Trajectory, LOOKAHEAD_COLUMNS, MAX_LOOKAHEAD,
    OBS_DIM_TRACK_BASE,
};

/// Observation length of task hover.
pub const OBS_DIM_HOVER: usize = 22;
/// Observation length of the waypoint tasks (hover's plus the next-waypoint offset).
pub const OBS_DIM_WAYPOINT: usize = 25;
/// Length of the state part of an observation: position error, velocity, rotation, rates.
pub const OBS_STATE_DIM: usize = 18;

/// Start of task square: hovering here.
pub const SQUARE_START: [f64; 3] = [0.0, 0.0, 1.0];
/// Waypoints of task square.
pub const SQUARE_WAYPOINTS: [[f64; 3]; 4] = [
    [1.0, 0.0, 1.0],
    [1.0, 1.0, 1.0],
    [0.0, 1.0, 1.0],
    [0.0, 0.0, 1.0],
];
/// Start of task takeoff-forward: at rest, level, on the ground (motors at hover speed, since
/// the simulator has no ground contact to hold the frame while they spin up).
pub const TAKEOFF_START: [f64; 3] = [0.0, 0.0, 0.0];
/// Waypoints of task takeoff-forward: climb to 1 m, then 2 m forward.
pub const TAKEOFF_WAYPOINTS: [[f64; 3]; 2] = [[0.0, 0.0, 1.0], [2.0, 0.0, 1.0]];
/// Centre of the box random waypoints are drawn in, m.
pub const WAYPOINT_BOX_CENTRE: [f64; 3] = [0.0, 0.0, 2.0];
/// Lowest altitude of a random waypoint, m.
pub const WAYPOINT_MIN_Z: f64 = 0.5;

/// Which task an environment runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TaskKind {
    /// Hold position at `target` from a random start near it.
    #[default]
    Hover,
    /// Fly through a list of waypoints (configured, or drawn per episode).
    Waypoint,
    /// From hover at (0, 0, 1), fly the corners of a 1 m square and come back.
    Square,
    /// From rest on the ground, climb to 1 m and fly 2 m forward.
    TakeoffForward,
    /// Follow a reference trajectory over episode time (`task/track.rs`).
    Track,
    /// From rest on the ground, climb to a hover point, hold it and land back softly
    /// (`task/landing.rs`).
    TakeoffLanding,
}

impl TaskKind {
    /// Name as used in Python.
    pub fn name(self) -> &'static str {
        match self {
            TaskKind::Hover => "hover",
            TaskKind::Waypoint => "waypoint",
            TaskKind::Square => "square",
            TaskKind::TakeoffForward => "takeoff-forward",
            TaskKind::Track => "track",
            TaskKind::TakeoffLanding => "takeoff_landing",
        }
    }

    /// True for the tasks with waypoints (observation length 25).
    pub fn has_waypoints(self) -> bool {
        matches!(
            self,
            TaskKind::Waypoint | TaskKind::Square | TaskKind::TakeoffForward
        )
    }

    /// Truncation limit when `max_episode_steps` is not set.
    pub fn default_max_episode_steps(self) -> u64 {
        match self {
            TaskKind::Hover => 500,
            TaskKind::TakeoffLanding => 1200,
            _ => 1500,
        }
    }

    /// True for tasks whose start is randomized by default (hover, waypoint); the presets
    /// square and takeoff-forward start exactly at their nominal state unless init ranges are
    /// given.
    pub fn randomized_start(self) -> bool {
        matches!(self, TaskKind::Hover | TaskKind::Waypoint)
    }
}

impl FromStr for TaskKind {
    type Err = SimError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "hover" => Ok(TaskKind::Hover),
            "waypoint" => Ok(TaskKind::Waypoint),
            "square" => Ok(TaskKind::Square),
            "takeoff-forward" | "takeoff_forward" => Ok(TaskKind::TakeoffForward),
            "track" => Ok(TaskKind::Track),
            "takeoff_landing" | "takeoff-landing" => Ok(TaskKind::TakeoffLanding),
            _ => Err(SimError::UnknownName {
                arg: "task",
                expected:
                    "'hover', 'waypoint', 'square', 'takeoff-forward', 'track', 'takeoff_landing'",
                got: s.to_owned(),
            }),
        }
    }
}

impl fmt::Display for TaskKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Result of scoring one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcome {
    /// Reward of the step.
    pub reward: f64,
    /// The episode ends as a crash.
    pub crashed: bool,
    /// Hover: within `success_radius` of the target; waypoint tasks: all waypoints reached;
    /// track: RMS error so far within `track_success_rms`.
    pub success: bool,
}

/// A task resolved from an [`EnvConfig`]: the constants every instance shares.
#[derive(Debug, Clone)]
pub struct Task {
    kind: TaskKind,
    start: [f64; 3],
    /// Task track's reference (None for the other tasks).
    track: Option<Track>,
    /// Task takeoff_landing's reference and floor (None for the other tasks).
    landing: Option<Landing>,
    fixed_waypoints: Option<Vec<[f64; 3]>>,
    num_waypoints: usize,
    waypoint_range: f64,
    init_pos: f64,
    init_vel: f64,
    init_tilt: f64,
    init_rate: f64,
    random_yaw: bool,
    cos_max_tilt: f64,
    max_distance2: f64,
    ground: bool,
    waypoint_radius2: f64,
    success_radius2: f64,
    reward: RewardWeights,
}

impl Task {
    /// Resolves the task of `cfg` (assumed validated).
    pub fn new(cfg: &EnvConfig) -> Self {
        let track = (cfg.task == TaskKind::Track)
            .then(|| Track::new(&cfg.track, cfg.target, cfg.control_hz));
        let landing = (cfg.task == TaskKind::TakeoffLanding)
            .then(|| Landing::new(&cfg.landing, cfg.control_hz));
        let (start, fixed) = match cfg.task {
            TaskKind::Hover => (cfg.target, Some(vec![cfg.target])),
            TaskKind::Waypoint => (cfg.target, cfg.waypoints.clone()),
            TaskKind::Square => (SQUARE_START, Some(SQUARE_WAYPOINTS.to_vec())),
            TaskKind::TakeoffForward => (TAKEOFF_START, Some(TAKEOFF_WAYPOINTS.to_vec())),
            TaskKind::Track => {
                let p = track.as_ref().map_or(cfg.target, |t| t.reference(0.0).p);
                (p, Some(vec![p]))
            }
            TaskKind::TakeoffLanding => (TAKEOFF_START, Some(vec![TAKEOFF_START])),
        };
        let num_waypoints = fixed.as_ref().map_or(cfg.num_waypoints, Vec::len);
        let tilt = cfg.init_tilt_deg_resolved().to_radians();
        Self {
            kind: cfg.task,
            start,
            track,
            landing,
            fixed_waypoints: fixed,
            num_waypoints,
            waypoint_range: cfg.waypoint_range,
            init_pos: cfg.init_pos_range_resolved(),
            init_vel: cfg.init_vel_range_resolved(),
            init_tilt: tilt,
            init_rate: cfg.init_rate_range_resolved(),
            random_yaw: cfg.task.randomized_start() || tilt > 0.0,
            // acos(R22) > max_tilt  <=>  R22 < cos(max_tilt) on [0, pi].
            cos_max_tilt: cfg.max_tilt_deg.to_radians().cos(),
            max_distance2: cfg.max_distance * cfg.max_distance,
            ground: cfg.ground,
            waypoint_radius2: cfg.waypoint_radius * cfg.waypoint_radius,
            success_radius2: cfg.success_radius * cfg.success_radius,
            reward: cfg.reward,
        }
    }

    /// Which task this is.
    pub fn kind(&self) -> TaskKind {
        self.kind
    }

    /// Observation length.
    pub fn obs_dim(&self) -> usize {
        match &self.track {
            Some(t) => t.obs_dim(),
            None if self.landing.is_some() => OBS_DIM_LANDING,
            None if self.kind.has_waypoints() => OBS_DIM_WAYPOINT,
            None => OBS_DIM_HOVER,
        }
    }

    /// Observation length of the task of `cfg`.
    pub fn obs_dim_of(cfg: &EnvConfig) -> usize {
        match cfg.task {
            TaskKind::Track => cfg.track.obs_dim(),
            TaskKind::TakeoffLanding => OBS_DIM_LANDING,
            k if k.has_waypoints() => OBS_DIM_WAYPOINT,
            _ => OBS_DIM_HOVER,
        }
    }

    /// Task track's reference (None for the other tasks).
    pub fn track(&self) -> Option<&Track> {
        self.track.as_ref()
    }

    /// Task takeoff_landing's reference and floor (None for the other tasks).
    pub fn landing(&self) -> Option<&Landing> {
        self.landing.as_ref()
    }

    /// Waypoints per episode (1 for hover, track and takeoff_landing).
    pub fn num_waypoints(&self) -> usize {
        self.num_waypoints
    }

    /// The waypoint list shared by every instance, or `None` when each episode draws its own.
    pub fn fixed_waypoints(&self) -> Option<&[[f64; 3]]> {
        self.fixed_waypoints.as_deref()
    }

    /// Draws one episode's waypoints into `out` (replacing its contents; no allocation once
    /// `out` has capacity [`Task::num_waypoints`]). Does nothing for fixed lists.
    pub fn sample_waypoints(&self, rng: &mut EnvRng, out: &mut Vec<[f64; 3]>) {
        if self.fixed_waypoints.is_some() {
            return;
        }
        out.clear();
        let h = self.waypoint_range;
        let c = WAYPOINT_BOX_CENTRE;
        // Consecutive waypoints stay within 80% of the crash distance of each other, or the
        // quad would "crash" the step after reaching one whose successor is too far away.
        let max_leg2 = 0.64 * self.max_distance2;
        for k in 0..self.num_waypoints {
            let mut p = [0.0; 3];
            for _ in 0..64 {
                p = [
                    c[0] + symmetric(rng, h),
                    c[1] + symmetric(rng, h),
                    (c[2] + symmetric(rng, h)).max(WAYPOINT_MIN_Z),
                ];
                let leg2 = out.last().map_or(0.0, |q: &[f64; 3]| {
                    (0..3).map(|j| (p[j] - q[j]) * (p[j] - q[j])).sum::<f64>()
                });
                if k == 0 || leg2 <= max_leg2 {
                    break;
                }
            }
            if let Some(q) = out.last().copied() {
                // After 64 rejections (only with a tiny max_distance), pull the point in.
                let leg2: f64 = (0..3).map(|j| (p[j] - q[j]) * (p[j] - q[j])).sum();
                if leg2 > max_leg2 {
                    let f = (max_leg2 / leg2).sqrt();
                    p = std::array::from_fn(|j| q[j] + f * (p[j] - q[j]));
                }
            }
            out.push(p);
        }
    }

    /// Draws a start state: position in a ball about the nominal start, velocity and body
    /// rates in balls, tilt uniform up to the configured angle about a uniform horizontal
    /// axis, then yaw uniform in `[-pi, pi)`; motors at `hover_speeds`. Draw order: position,
    /// velocity, yaw, tilt, tilt axis, rates (each skipped when its range is zero). Task
    /// track starts on its reference: at its start, with its start velocity added; task
    /// takeoff_landing with its motors at rest and never below the floor.
    pub fn sample_start(&self, rng: &mut EnvRng, hover_speeds: [f64; 4]) -> State<f64> {
        let dp = in_ball(rng, self.init_pos);
        let mut v = in_ball(rng, self.init_vel);
        if let Some(t) = &self.track {
            let v0 = t.reference(0.0).v;
            v = std::array::from_fn(|c| v0[c] + v[c]);
        }
        let yaw = if self.random_yaw {
            symmetric(rng, PI)
        } else {
            0.0
        };
        let (tilt, axis) = if self.init_tilt > 0.0 {
            (self.init_tilt * unit(rng), 2.0 * PI * unit(rng))
        } else {
            (0.0, 0.0)
        };
        let w = in_ball(rng, self.init_rate);
        if self.landing.is_some() {
            return State {
                p: [dp[0], dp[1], dp[2].max(0.0)],
                v,
                r: attitude(yaw, tilt, axis),
                w,
                m: [0.0; 4],
            };
        }
        State {
            p: [
                self.start[0] + dp[0],
                self.start[1] + dp[1],
                self.start[2] + dp[2],
            ],
            v,
            r: attitude(yaw, tilt, axis),
            w,
            m: hover_speeds,
        }
    }

    /// Current target at episode step `step`: waypoint `reached`, or the last one once all
    /// are reached; task track's reference position at that step's time.
    #[inline]
    pub fn target(&self, waypoints: &[[f64; 3]], reached: usize, step: u64) -> [f64; 3] {
        match (&self.track, &self.landing) {
            (Some(t), _) => t.position_at(step),
            (_, Some(l)) => l.position_at(step),
            _ => waypoints[reached.min(waypoints.len() - 1)],
        }
    }

    /// Scores step `step` (>= 1) of an episode, ending in state `s`. `a` and `a_prev` are
    /// this and the previous action in normalized units (0 = hover). Task track scores the
    /// error to its reference at the step's time and sums its square into `err2`
    /// ([`Task::evaluate_track`]). On a waypoint task, reaching the current target
    /// pays the bonus and advances `reached`; reward and crash distance use the target the
    /// step was flying to, so reaching a waypoint never ends the episode by itself.
    /// A state the observation cannot represent ([`representable`]: a non-finite value, or
    /// one beyond f32's range, as after the simulation diverged) is a crash with reward
    /// `-crash`: its shaping terms may overflow, and its observation would read 0.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub fn evaluate(
        &self,
        s: &State<f64>,
        waypoints: &[[f64; 3]],
        reached: &mut usize,
        step: u64,
        err2: &mut f32,
        a: &[f64; 4],
        a_prev: &[f64; 4],
    ) -> Outcome {
        if let Some(track) = &self.track {
            return self.evaluate_track(track, s, step, err2, a, a_prev);
        }
        let t = waypoints[(*reached).min(waypoints.len() - 1)];
        let e = [s.p[0] - t[0], s.p[1] - t[1], s.p[2] - t[2]];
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
        let w = &self.reward;
        let mut reward =
            w.alive - w.pos * e2.sqrt() - w.vel * norm2(s.v).sqrt() - w.rate * norm2(s.w).sqrt();
        let (mut a2, mut d2) = (0.0, 0.0);
        for k in 0..4 {
            a2 += a[k] * a[k];
            let d = a[k] - a_prev[k];
            d2 += d * d;
        }
        reward -= w.action * a2 + w.smooth * d2;
        let success = if self.kind.has_waypoints() {
            if !crashed && *reached < waypoints.len() && e2 <= self.waypoint_radius2 {
                *reached += 1;
                reward += w.waypoint_bonus;
            }
            *reached >= waypoints.len()
        } else {
            !crashed && e2 <= self.success_radius2
        };
        if crashed {
            reward -= w.crash;
        }
        Outcome {
            reward,
            crashed,
            success,
        }
    }

    /// The state part of an observation (before noise) at episode step `step`: position
    /// error to the current target, velocity, rotation (row-major), body rates.
    #[inline]
    pub fn observe(
        &self,
        s: &State<f64>,
        waypoints: &[[f64; 3]],
        reached: usize,
        step: u64,
    ) -> [f64; OBS_STATE_DIM] {
        let t = self.target(waypoints, reached, step);
        let mut o = [0.0; OBS_STATE_DIM];
        for c in 0..3 {
            o[c] = s.p[c] - t[c];
            o[3 + c] = s.v[c];
            o[15 + c] = s.w[c];
        }
        o[6..15].copy_from_slice(&s.r);
        o
    }

    /// Writes one observation row of episode step `step` into `row` and, unless it is
    /// empty, `copy` (the caller's output and the core's record of it): the (possibly noisy)
    /// state part, the previous action and, on waypoint tasks, the next waypoint minus the
    /// current target (zeros at the last); on task track the reference's columns
    /// ([`Task::write_track_obs`]).
    /// Non-finite entries (only after a diverged state) are written as 0 so that running
    /// normalization statistics stay finite.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub fn write_obs(
        &self,
        row: &mut [f32],
        copy: &mut [f32],
        state_part: &[f64; OBS_STATE_DIM],
        prev_action: [f32; 4],
        waypoints: &[[f64; 3]],
        reached: usize,
        step: u64,
    ) {
        if let Some(track) = &self.track {
            return Self::write_track_obs(track, row, copy, state_part, prev_action, step);
        }
        if let Some(l) = &self.landing {
            return Self::write_landing_obs(l, row, copy, state_part, prev_action, step);
        }
        let mut o = [0.0f32; OBS_DIM_WAYPOINT];
        for (o, &x) in o.iter_mut().zip(state_part) {
            *o = obs_value(x);
        }
        o[OBS_STATE_DIM..OBS_STATE_DIM + 4].copy_from_slice(&prev_action);
        if self.kind.has_waypoints() {
            let k = reached.min(waypoints.len() - 1);
            if k + 1 < waypoints.len() {
                let (a, b) = (waypoints[k + 1], waypoints[k]);
                for c in 0..3 {
                    o[OBS_STATE_DIM + 4 + c] = (a[c] - b[c]) as f32;
                }
            }
            row[..OBS_DIM_WAYPOINT].copy_from_slice(&o);
            if !copy.is_empty() {
                copy[..OBS_DIM_WAYPOINT].copy_from_slice(&o);
            }
        } else {
            // Two branches with fixed lengths, which compile to inline moves; one copy of
            // `obs_dim()` values would call memcpy.
            row[..OBS_DIM_HOVER].copy_from_slice(&o[..OBS_DIM_HOVER]);
            if !copy.is_empty() {
                copy[..OBS_DIM_HOVER].copy_from_slice(&o[..OBS_DIM_HOVER]);
            }
        }
    }
}

/// Whether the observation's state part (position error `e`, velocity, rotation, body
/// rates of `s`) holds only values finite in f32: what [`Task::evaluate`] scores as a crash
/// when not, and the block path finds from the f32 values themselves.
#[inline(always)]
pub fn representable(e: &[f64; 3], s: &State<f64>) -> bool {
    // Plain loops rather than an iterator chain, whose `fold` LLVM may leave out of line
    // once two tasks call this.
    let mut ok = true;
    for part in [e, &s.v, &s.w] {
        for &x in part {
            ok &= (x as f32).is_finite();
        }
    }
    for &x in &s.r {
        ok &= (x as f32).is_finite();
    }
    ok
}

/// One observation value: `x` as f32, 0 where that is not finite (only in the observation of
/// a state that ended its episode as a crash, [`representable`]), so that running
/// normalization statistics stay finite.
#[inline(always)]
pub(super) fn obs_value(x: f64) -> f32 {
    let y = x as f32;
    if y.is_finite() {
        y
    } else {
        0.0
    }
}

#[inline(always)]
fn norm2(x: [f64; 3]) -> f64 {
    x[0] * x[0] + x[1] * x[1] + x[2] * x[2]
}

/// `Rz(yaw) Rot(u, tilt)` with the horizontal axis `u = (cos axis, sin axis, 0)`, row-major
/// (Rodrigues' formula, paper eq. 55).
pub fn attitude(yaw: f64, tilt: f64, axis: f64) -> [f64; 9] {
    let (s, c) = tilt.sin_cos();
    let (b, a) = axis.sin_cos();
    let k = 1.0 - c;
    let tilt_m = [
        1.0 + k * (a * a - 1.0),
        k * a * b,
        s * b,
        k * a * b,
        1.0 + k * (b * b - 1.0),
        -s * a,
        -s * b,
        s * a,
        c,
    ];
    let (sy, cy) = yaw.sin_cos();
    let yaw_m = [cy, -sy, 0.0, sy, cy, 0.0, 0.0, 0.0, 1.0];
    matmul(&yaw_m, &tilt_m)
}

#[cfg(test)]
mod tests;
