//! Tasks: hover, waypoint, square, takeoff-forward, track and takeoff_landing. Each task is
//! one module under `task/` implementing `TaskModel`: its config keys and their checks (in a
//! [`TaskConfig`], the env config's view for the tasks, so no task depends on the config
//! module), its start state, its target at a step, its scoring (reward, crash, success) and
//! its observation row. The reward and crash arithmetic they share is `task/score.rs`, the start
//! draw they share `task/start.rs`. A [`Task`] holds the model of its kind (`Model`) and
//! dispatches to it with a `match`, so each call inlines into the step (`task/dispatch.rs`;
//! this file keeps the kind, the config view, the trait and the observation constants the
//! task modules share). Step-limit
//! truncation and autoreset live in the core.
//!
//! Modules: hover (`task/hover.rs`, block by block in `task/dispatch/lanes.rs`); the
//! waypoint tasks waypoint, square and takeoff-forward (`task/waypoint.rs`); track, following
//! a reference over episode time (`task/track.rs`); takeoff_landing, over episode time too,
//! from and back onto a floor (`task/landing.rs`).

use super::settings::RewardWeights;
use crate::dynamics::State;
use crate::error::{Result, SimError};
use crate::rng::EnvRng;
use std::fmt;
use std::str::FromStr;

mod dispatch;
mod hover;
mod landing;
mod score;
mod start;
mod track;
mod waypoint;
pub use dispatch::Task;
pub(super) use dispatch::{action_sums, HoverBlock, HoverLanes};
pub use hover::DEFAULT_SUCCESS_RADIUS;
pub use landing::{Contact, Landing, LandingMemory, LandingOptions, OBS_DIM_LANDING};
pub(super) use score::add_motor;
pub use score::representable;
use score::Scoring;
pub use start::attitude;
use start::Draw;
pub use track::{
    min_jerk, Reference, Track, TrackOptions, Trajectory, LOOKAHEAD_COLUMNS, MAX_LOOKAHEAD,
    OBS_DIM_TRACK_BASE,
};
pub use waypoint::{
    SQUARE_START, SQUARE_WAYPOINTS, TAKEOFF_START, TAKEOFF_WAYPOINTS, WAYPOINT_BOX_CENTRE,
    WAYPOINT_MIN_Z,
};
// What the unit tests reach through `super::*`.
#[cfg(test)]
use score::norm2;

/// Observation length of task hover.
pub const OBS_DIM_HOVER: usize = 22;
/// Observation length of the waypoint tasks (hover's plus the next-waypoint offset).
pub const OBS_DIM_WAYPOINT: usize = 25;
/// Length of the state part of an observation: position error, velocity, rotation, rates.
pub const OBS_STATE_DIM: usize = 18;

/// A named range of observation columns: `(name, start, stop)`, `stop` exclusive.
pub type ObsColumns = (String, usize, usize);

/// The columns every task's observation starts with, `(name, start, stop)`: the position
/// minus the target (world frame, m), the velocity (world frame, m/s), the rotation matrix
/// body to world (row-major), the body rates (rad/s) and the previous action (observation
/// units: normalized, or rad/s over the top motor speed).
pub const SHARED_COLUMNS: [(&str, usize, usize); 5] = [
    ("position_error", 0, 3),
    ("velocity", 3, 6),
    ("rotation", 6, 15),
    ("body_rates", 15, OBS_STATE_DIM),
    ("previous_action", OBS_STATE_DIM, OBS_STATE_DIM + 4),
];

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
    /// Every task, in declaration order.
    pub const ALL: [TaskKind; 6] = [
        TaskKind::Hover,
        TaskKind::Waypoint,
        TaskKind::Square,
        TaskKind::TakeoffForward,
        TaskKind::Track,
        TaskKind::TakeoffLanding,
    ];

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

/// What the tasks read of the env config (`EnvConfig::task_config`): the keys of the same
/// names, the init ranges with the task's defaults filled in. Each task builds itself from
/// it and checks its own keys in it.
#[derive(Debug, Clone, Copy)]
pub struct TaskConfig<'a> {
    /// Which task.
    pub task: TaskKind,
    /// Hover target, world frame, m.
    pub target: [f64; 3],
    /// Hover success (and takeoff_landing's hover point) within this distance, m.
    pub success_radius: f64,
    /// Waypoints of task `waypoint`, world frame, m, shape (k, 3); `None` draws
    /// `num_waypoints` per episode.
    pub waypoints: Option<&'a [[f64; 3]]>,
    /// Random waypoints per episode.
    pub num_waypoints: usize,
    /// Half-width of the box random waypoints are drawn in, m.
    pub waypoint_range: f64,
    /// A waypoint counts as reached within this distance, m.
    pub waypoint_radius: f64,
    /// Task track's options.
    pub track: &'a TrackOptions,
    /// Task takeoff_landing's options.
    pub landing: &'a LandingOptions,
    /// Reward weights.
    pub reward: RewardWeights,
    /// Crash tilt, degrees.
    pub max_tilt_deg: f64,
    /// Crash distance from the current target, m.
    pub max_distance: f64,
    /// Whether `z < 0` is a crash (on the tasks without a floor).
    pub ground: bool,
    /// Control (env step) rate, Hz.
    pub control_hz: f64,
    /// Start position range (ball radius), m.
    pub init_pos_range: f64,
    /// Start velocity range (ball radius), m/s.
    pub init_vel_range: f64,
    /// Start tilt range, degrees.
    pub init_tilt_deg: f64,
    /// Start body-rate range (ball radius), rad/s.
    pub init_rate_range: f64,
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

/// What a task reads and updates of an episode when scoring one step (the core keeps it in
/// the instance's slot between steps).
#[derive(Debug)]
pub(crate) struct Episode<'a> {
    /// The waypoint list flown (one point on the tasks without waypoints).
    pub(crate) waypoints: &'a [[f64; 3]],
    /// Waypoints reached so far.
    pub(crate) reached: usize,
    /// Task track: the sum of squared position errors so far, m^2; takeoff_landing: the
    /// fastest touchdown so far, m/s.
    pub(crate) err2: f32,
    /// Task takeoff_landing: the hover point was reached during the hold.
    pub(crate) hover_reached: bool,
    /// Task takeoff_landing: what the floor did on this step ([`Contact::NONE`] elsewhere).
    pub(crate) contact: Contact,
}

/// One task: everything that differs from task to task. [`Task`] dispatches to it by kind
/// without `dyn`; adding a task is a module implementing this and a line in each table of
/// `task.rs` and `task/dispatch.rs` ([`TaskKind`], `Model`).
pub(crate) trait TaskModel: Sized {
    /// The config keys only this task reads (its options).
    const KEYS: &'static [&'static str];

    /// Checks this task's options in `cfg`; the error names its key. Runs for every
    /// config, whichever its task, so that a bad option is reported the same way always.
    fn validate(cfg: &TaskConfig) -> Result<()>;

    /// The task of `cfg` (assumed validated).
    fn from_config(cfg: &TaskConfig) -> Self;

    /// Whether being below `z = 0` is a crash on this task.
    fn ground_crash(cfg: &TaskConfig) -> bool {
        cfg.ground
    }

    /// Observation length of this task under `cfg`.
    fn obs_dim_of(cfg: &TaskConfig) -> usize;

    /// Observation length.
    fn obs_dim(&self) -> usize;

    /// This task's columns after the [`SHARED_COLUMNS`], in order, into `out`: none by
    /// default.
    fn obs_columns(&self, _out: &mut Vec<ObsColumns>) {}

    /// The waypoint list every instance shares (one point on the tasks without waypoints),
    /// or `None` when each episode draws its own ([`TaskModel::sample_waypoints`]).
    fn fixed_waypoints(&self) -> Option<Vec<[f64; 3]>>;

    /// Waypoints per episode.
    fn num_waypoints(&self) -> usize {
        1
    }

    /// Draws one episode's waypoints into `out`, replacing its contents; nothing for a
    /// fixed list.
    fn sample_waypoints(&self, _rng: &mut EnvRng, _out: &mut Vec<[f64; 3]>) {}

    /// The start state from the shared draw `d`, `hover_speeds` the airframe's.
    fn start(&self, d: &Draw, hover_speeds: [f64; 4]) -> State<f64>;

    /// What a floor does to `s`, the state at the end of a step (`on_floor`: the last step
    /// ended on it): the corrected state and the contact, or `None` on a task without a
    /// floor (the default).
    #[inline(always)]
    fn floor_contact(&self, _s: &State<f64>, _on_floor: bool) -> Option<(State<f64>, Contact)> {
        None
    }

    /// The task has a floor ([`TaskModel::floor_contact`] answers): the core then applies it
    /// after every physics step, not only at the end of an env step.
    #[inline(always)]
    fn has_floor(&self) -> bool {
        false
    }

    /// Current target at episode step `step` with `reached` of `waypoints` reached: by
    /// default the waypoint being flown to, held at the last once all are reached.
    #[inline(always)]
    fn target(&self, waypoints: &[[f64; 3]], reached: usize, _step: u64) -> [f64; 3] {
        waypoints[reached.min(waypoints.len() - 1)]
    }

    /// Scores step `step` (>= 1) of episode `ep`, ending in state `s`, with this action
    /// `a` and the previous `a_prev` (normalized, 0 = hover), from the shared terms of `sc`.
    fn evaluate(
        &self,
        sc: &Scoring,
        s: &State<f64>,
        step: u64,
        ep: &mut Episode<'_>,
        a: &[f64; 4],
        a_prev: &[f64; 4],
    ) -> Outcome;

    /// Writes one observation row of step `step` into `row` and, unless it is empty,
    /// `copy`: the state part ([`obs_value`]), the previous action, then the task's columns.
    #[allow(clippy::too_many_arguments)]
    fn write_obs(
        &self,
        row: &mut [f32],
        copy: &mut [f32],
        state_part: &[f64; OBS_STATE_DIM],
        prev_action: [f32; 4],
        waypoints: &[[f64; 3]],
        reached: usize,
        step: u64,
    );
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

#[cfg(test)]
mod tests;
