//! `EnvConfig`: every setting of the environment core (task, airframe, timing, action mode,
//! reward weights, termination, realism options) and its defaults; its validation is in
//! `config/validate.rs`.
//!
//! The keys and defaults are those of `docs/env-core.md`; the Python binding turns its config
//! dict into this struct field by field. Settings whose default depends on the task are
//! `Option`s resolved by the `*_resolved` methods.

pub use super::action::ActionOptions;
pub use super::check::MAX_COUNT;
pub use super::schedule::{GustBurst, WindKnot};
pub use super::settings::{ActionMode, AutoReset, DomainRandomization, ObsNoise, RewardWeights};
pub use super::task::{LandingOptions, TrackOptions};
use super::task::{Task, TaskConfig, TaskKind, DEFAULT_SUCCESS_RADIUS};
use crate::dynamics::Model;
use crate::integrator::Integrator;
use crate::params::QuadParams;

mod validate;

/// Every setting of the environment core (see `docs/env-core.md`). Units are SI; angles in
/// the config are degrees.
#[derive(Debug, Clone, PartialEq)]
pub struct EnvConfig {
    /// Task: hover, waypoint, square, takeoff-forward, track or takeoff_landing.
    pub task: TaskKind,
    /// Nominal airframe (randomized per reset by `domain_randomization`).
    pub params: QuadParams,
    /// Rotational model.
    pub model: Model,
    /// Integrator.
    pub integrator: Integrator,
    /// Control (env step) rate, Hz.
    pub control_hz: f64,
    /// Physics steps per env step; physics dt = `1 / (control_hz * substeps)` s.
    pub substeps: usize,
    /// Truncation after this many env steps; `Some(0)` = never, `None` = the task's default
    /// (500 for hover, 1500 for the waypoint tasks and track).
    pub max_episode_steps: Option<u64>,
    /// How actions map to motor commands.
    pub action_mode: ActionMode,
    /// Options of the `ctbr` and `thrust_torque` action modes (keys `max_body_rate`,
    /// `rate_gain`, `max_torque`).
    pub action_options: ActionOptions,
    /// Hover target, world frame, m (also the centre of the start ball of task `waypoint`
    /// and of task track's lemniscate and circle).
    pub target: [f64; 3],
    /// Start position offset from the nominal start: uniform in a ball of this radius, m.
    /// `None`: 1.0 for hover and waypoint, 0 for square, takeoff-forward and track.
    pub init_pos_range: Option<f64>,
    /// Start velocity: uniform in a ball of this radius, m/s. `None`: 0.5 / 0.
    pub init_vel_range: Option<f64>,
    /// Start tilt uniform in `[0, this]` degrees about a random horizontal axis. `None`:
    /// 30 / 0. Yaw is uniform in `[-180, 180)` degrees for hover and waypoint, and for square
    /// and takeoff-forward only when the resolved tilt range is positive.
    pub init_tilt_deg: Option<f64>,
    /// Start body rates: uniform in a ball of this radius, rad/s. `None`: 1.0 / 0.
    pub init_rate_range: Option<f64>,
    /// Waypoints of task `waypoint`, world frame, m; `None` draws `num_waypoints` per episode.
    pub waypoints: Option<Vec<[f64; 3]>>,
    /// Random waypoints per episode (task `waypoint` without `waypoints`).
    pub num_waypoints: usize,
    /// Random waypoints: uniform in a box of this half-width around `(0, 0, 2)`, with z kept
    /// at or above 0.5, m.
    pub waypoint_range: f64,
    /// A waypoint counts as reached within this distance, m.
    pub waypoint_radius: f64,
    /// Hover success: within this distance of the target, m.
    pub success_radius: f64,
    /// Task track's reference, lookahead and success threshold (keys `trajectory`,
    /// `trajectory_period`, `trajectory_size`, `lookahead`, `track_success_rms`).
    pub track: TrackOptions,
    /// Task takeoff_landing's profile and landing thresholds (keys `takeoff_height`,
    /// `climb_time`, `hold_time`, `land_time`, `landing_speed`, `landing_crash_speed`,
    /// `landing_radius`).
    pub landing: LandingOptions,
    /// Reward weights.
    pub reward: RewardWeights,
    /// Tilt (angle between `b3` and `e3`) beyond which the episode ends as a crash, degrees.
    pub max_tilt_deg: f64,
    /// Distance from the current target beyond which the episode ends as a crash, m.
    pub max_distance: f64,
    /// Whether `z < 0` ends the episode as a crash.
    pub ground: bool,
    /// Parameter randomization per reset (all zero = off).
    pub domain_randomization: DomainRandomization,
    /// Overrides the airframe's first-order motor time constants, s, one per motor
    /// ([`QuadParams::motor_time_constant`]; four equal values for one lag).
    pub motor_time_constant: Option<[f64; 4]>,
    /// The airframe the setpoint action modes' controller is built for (their thrust map,
    /// mixer and rate loop); `None`: `params`. A different one is a model error that the
    /// controller does not know, as `params` differing from it would be on a vehicle.
    pub action_params: Option<QuadParams>,
    /// Overrides the airframe's per-motor thrust and torque multipliers
    /// ([`QuadParams::motor_scale`]): a weak or failing rotor that the action map and the
    /// hover commands do not know about.
    pub motor_scale: Option<[f64; 4]>,
    /// Constant wind speed `(lo, hi)`, m/s, drawn uniformly per episode with a uniform
    /// horizontal direction; `lo == hi` for a fixed speed.
    pub wind_speed: [f64; 2],
    /// Gust standard deviation per axis, m/s (Ornstein-Uhlenbeck process).
    pub gust_std: f64,
    /// Gust correlation time, s.
    pub gust_tau: f64,
    /// Wind force `F = c M g (v_wind - v)`, `c` in 1/(m/s). Applied only when wind or gusts
    /// are configured, so the default environment has no aerodynamic force.
    pub wind_coefficient: f64,
    /// Wind added to the constant wind and gusts over episode time (empty: none); see
    /// [`super::schedule::wind_at`].
    pub wind_schedule: Vec<WindKnot>,
    /// Intervals of episode time with stronger gusts (empty: none).
    pub gust_bursts: Vec<GustBurst>,
    /// Gaussian observation noise.
    pub obs_noise: ObsNoise,
    /// Actions take effect this many env steps later (hover commands before); with
    /// `action_delay_min` the largest delay.
    pub action_delay: usize,
    /// `Some(lo)`: each episode draws its action delay uniformly from `lo..=action_delay`
    /// (the Python key `action_delay` as a `(lo, hi)` range); `None`: always `action_delay`.
    pub action_delay_min: Option<usize>,
    /// Action mode ctbr: each env step's setpoint reaches the rate loop this many physics
    /// steps into the step (the previous setpoint until then); with `setpoint_delay_min`
    /// the largest. At most `substeps`.
    pub setpoint_delay: usize,
    /// `Some(lo)`: each episode draws its setpoint delay uniformly from
    /// `lo..=setpoint_delay` (the Python key as a `(lo, hi)` range), after every other draw.
    pub setpoint_delay_min: Option<usize>,
    /// Sensor latency: the measured part of each observation (all but the previous action)
    /// is the one made this many env steps earlier, the episode's first before its start.
    pub obs_delay: usize,
    /// Battery state of charge at each episode's start, `(lo, hi)` in `[0, 1]`, drawn
    /// uniformly (`lo == hi`: fixed; 1 = full): a flight met at any point of its discharge.
    /// Only an airframe with a battery model (`battery_capacity`, `motor_kv`) feels it.
    pub battery_charge: [f64; 2],
}

impl Default for EnvConfig {
    fn default() -> Self {
        Self {
            task: TaskKind::Hover,
            params: QuadParams::generic(),
            model: Model::Rigid,
            integrator: Integrator::Euler,
            control_hz: 100.0,
            substeps: 5,
            max_episode_steps: None,
            action_mode: ActionMode::Normalized,
            action_options: ActionOptions::default(),
            target: [0.0, 0.0, 2.0],
            init_pos_range: None,
            init_vel_range: None,
            init_tilt_deg: None,
            init_rate_range: None,
            waypoints: None,
            num_waypoints: 4,
            waypoint_range: 2.0,
            waypoint_radius: 0.1,
            success_radius: DEFAULT_SUCCESS_RADIUS,
            track: TrackOptions::default(),
            landing: LandingOptions::default(),
            reward: RewardWeights::default(),
            max_tilt_deg: 90.0,
            max_distance: 5.0,
            ground: true,
            domain_randomization: DomainRandomization::default(),
            motor_time_constant: None,
            action_params: None,
            motor_scale: None,
            wind_speed: [0.0, 0.0],
            gust_std: 0.0,
            gust_tau: 0.5,
            wind_coefficient: 0.05,
            wind_schedule: Vec::new(),
            gust_bursts: Vec::new(),
            obs_noise: ObsNoise::default(),
            action_delay: 0,
            action_delay_min: None,
            setpoint_delay: 0,
            setpoint_delay_min: None,
            obs_delay: 0,
            battery_charge: [1.0, 1.0],
        }
    }
}

/// Largest magnitude of a reward weight: with every observed value within f32's range
/// (larger ones end the episode), a reward of such weights is always finite.
pub const MAX_REWARD_WEIGHT: f64 = 1e12;

/// Largest `num_envs * action_delay` and `num_envs * num_waypoints` (drawn waypoints): 4 GiB
/// of delay line, 3 GiB of waypoints. Each maximum alone is small, but their product with a
/// large `num_envs` is not.
pub const MAX_ENTRIES: usize = 1 << 27;

/// Largest `num_envs * obs_delay`: each entry is a whole observation row, so this bounds the
/// delayed observations to under 1 GiB (a reset writes every row, so none of it stays
/// untouched virtual memory).
pub const MAX_DELAYED_ROWS: usize = 1 << 23;

impl EnvConfig {
    /// Every config key, as in the Python dict.
    pub const KEYS: [&'static str; 55] = [
        "task",
        "params",
        "model",
        "integrator",
        "control_hz",
        "substeps",
        "max_episode_steps",
        "action_mode",
        "max_body_rate",
        "rate_gain",
        "max_torque",
        "heading_gain",
        "heading_target",
        "rate_integral_gain",
        "target",
        "init_pos_range",
        "init_vel_range",
        "init_tilt_deg",
        "init_rate_range",
        "waypoints",
        "num_waypoints",
        "waypoint_range",
        "waypoint_radius",
        "success_radius",
        "trajectory",
        "trajectory_period",
        "trajectory_size",
        "lookahead",
        "track_success_rms",
        "takeoff_height",
        "climb_time",
        "hold_time",
        "land_time",
        "landing_speed",
        "landing_crash_speed",
        "landing_radius",
        "reward",
        "max_tilt_deg",
        "max_distance",
        "ground",
        "domain_randomization",
        "motor_time_constant",
        "motor_scale",
        "action_params",
        "wind_speed",
        "gust_std",
        "gust_tau",
        "wind_coefficient",
        "wind_schedule",
        "gust_bursts",
        "obs_noise",
        "action_delay",
        "setpoint_delay",
        "obs_delay",
        "battery_charge",
    ];

    /// The default config of `task`.
    pub fn for_task(task: TaskKind) -> Self {
        Self {
            task,
            ..Self::default()
        }
    }

    /// Env step, s.
    pub fn control_dt(&self) -> f64 {
        1.0 / self.control_hz
    }

    /// True when ctbr's rate loop keeps state per instance between env steps: an integral
    /// (`rate_integral_gain`) or a held setpoint (`setpoint_delay`).
    pub fn loop_state(&self) -> bool {
        self.action_mode == ActionMode::Ctbr
            && (self.action_options.integrates() || self.setpoint_delay > 0)
    }

    /// Physics step, s.
    pub fn physics_dt(&self) -> f64 {
        1.0 / (self.control_hz * self.substeps as f64)
    }

    /// Truncation limit in env steps, 0 = never.
    pub fn max_episode_steps_resolved(&self) -> u64 {
        self.max_episode_steps
            .unwrap_or_else(|| self.task.default_max_episode_steps())
    }

    /// Start position range, m, with the task's default filled in.
    pub fn init_pos_range_resolved(&self) -> f64 {
        self.init_pos_range
            .unwrap_or(if self.task.randomized_start() {
                1.0
            } else {
                0.0
            })
    }

    /// Start velocity range, m/s, with the task's default filled in.
    pub fn init_vel_range_resolved(&self) -> f64 {
        self.init_vel_range
            .unwrap_or(if self.task.randomized_start() {
                0.5
            } else {
                0.0
            })
    }

    /// Start tilt range, degrees, with the task's default filled in.
    pub fn init_tilt_deg_resolved(&self) -> f64 {
        self.init_tilt_deg
            .unwrap_or(if self.task.randomized_start() {
                30.0
            } else {
                0.0
            })
    }

    /// Start body-rate range, rad/s, with the task's default filled in.
    pub fn init_rate_range_resolved(&self) -> f64 {
        self.init_rate_range
            .unwrap_or(if self.task.randomized_start() {
                1.0
            } else {
                0.0
            })
    }

    /// What the tasks read of this config, the init ranges resolved.
    pub fn task_config(&self) -> TaskConfig<'_> {
        TaskConfig {
            task: self.task,
            target: self.target,
            success_radius: self.success_radius,
            waypoints: self.waypoints.as_deref(),
            num_waypoints: self.num_waypoints,
            waypoint_range: self.waypoint_range,
            waypoint_radius: self.waypoint_radius,
            track: &self.track,
            landing: &self.landing,
            reward: self.reward,
            max_tilt_deg: self.max_tilt_deg,
            max_distance: self.max_distance,
            ground: self.ground,
            control_hz: self.control_hz,
            init_pos_range: self.init_pos_range_resolved(),
            init_vel_range: self.init_vel_range_resolved(),
            init_tilt_deg: self.init_tilt_deg_resolved(),
            init_rate_range: self.init_rate_range_resolved(),
        }
    }

    /// The nominal airframe with `motor_time_constant` and `motor_scale` applied.
    pub fn effective_params(&self) -> QuadParams {
        let mut p = self.params.clone();
        if let Some(tau) = self.motor_time_constant {
            p.motor_time_constant = tau;
        }
        if let Some(scale) = self.motor_scale {
            p.motor_scale = scale;
        }
        p
    }

    /// True when a wind force acts (a wind speed, gusts, a wind schedule or gust bursts are
    /// configured).
    pub fn wind_enabled(&self) -> bool {
        self.wind_speed[1] > 0.0
            || self.gust_std > 0.0
            || !self.wind_schedule.is_empty()
            || !self.gust_bursts.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_validates_and_resolves_per_task() {
        let c = EnvConfig::default();
        c.validate().unwrap();
        assert_eq!(c.max_episode_steps_resolved(), 500);
        assert_eq!(c.init_pos_range_resolved(), 1.0);
        let s = EnvConfig::for_task(TaskKind::Square);
        assert_eq!(s.max_episode_steps_resolved(), 1500);
        assert_eq!(s.init_pos_range_resolved(), 0.0);
        assert_eq!(s.init_tilt_deg_resolved(), 0.0);
        let s = EnvConfig {
            init_pos_range: Some(0.3),
            ..EnvConfig::for_task(TaskKind::TakeoffForward)
        };
        assert_eq!(s.init_pos_range_resolved(), 0.3);
        assert!((c.physics_dt() - 0.002).abs() < 1e-15);
    }

    #[test]
    fn keys_are_unique() {
        let mut k: Vec<_> = EnvConfig::KEYS.to_vec();
        k.sort_unstable();
        k.dedup();
        assert_eq!(k.len(), EnvConfig::KEYS.len());
    }

    #[test]
    fn every_action_key_is_a_config_key() {
        for key in ActionOptions::KEYS {
            assert!(EnvConfig::KEYS.contains(&key), "{key}");
        }
    }
}
