//! `EnvConfig`: every setting of the environment core (task, airframe, timing, action mode,
//! reward weights, termination, realism options), its defaults and its validation.
//!
//! The keys and defaults are those of `docs/env-core.md`; the Python binding turns its config
//! dict into this struct field by field. Settings whose default depends on the task are
//! `Option`s resolved by the `*_resolved` methods.

pub use super::action::ActionOptions;
pub use super::check::MAX_COUNT;
use super::check::{finite, invalid, non_negative, positive};
use super::schedule::{check_bursts, check_schedule};
pub use super::schedule::{GustBurst, WindKnot};
pub use super::settings::{ActionMode, AutoReset, DomainRandomization, ObsNoise, RewardWeights};
pub use super::task::{LandingOptions, TrackOptions};
use super::task::{Task, TaskConfig, TaskKind, DEFAULT_SUCCESS_RADIUS};
use crate::dynamics::Model;
use crate::error::{Result, SimError};
use crate::integrator::Integrator;
use crate::params::{check_motor_scale, check_motor_time_constant, QuadParams};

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
            && (self
                .action_options
                .rate_integral_gain
                .iter()
                .any(|&k| k > 0.0)
                || self.setpoint_delay > 0)
    }

    fn check_setpoint_delay(&self) -> Result<()> {
        let hi = self.setpoint_delay;
        let lo = self.setpoint_delay_min.unwrap_or(hi);
        let got = match self.setpoint_delay_min {
            Some(lo) => format!("({lo}, {hi})"),
            None => hi.to_string(),
        };
        if lo > hi || hi > self.substeps {
            return Err(invalid(
                "setpoint_delay",
                &format!(
                    "a number of physics steps or a range (lo, hi) with 0 <= lo <= hi <= substeps \
                     = {} (a longer latency is action_delay's, in env steps)",
                    self.substeps
                ),
                got,
            ));
        }
        if hi > 0 && self.action_mode != ActionMode::Ctbr {
            return Err(invalid(
                "setpoint_delay",
                &format!(
                    "0 in action_mode '{}': the delay is the ctbr rate loop's; set \
                     action_mode='ctbr', or take action_delay (env steps)",
                    self.action_mode.name()
                ),
                got,
            ));
        }
        Ok(())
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

    /// Checks every setting; the error names the first bad key.
    pub fn validate(&self) -> Result<()> {
        self.params.validate()?;
        positive("control_hz", self.control_hz)?;
        if self.substeps == 0 || self.substeps > MAX_COUNT {
            return Err(invalid(
                "substeps",
                "an integer in 1..=10000",
                self.substeps,
            ));
        }
        let dt = self.physics_dt();
        if !(dt > 0.0 && dt <= 0.1) {
            return Err(invalid(
                "control_hz",
                "a rate giving a physics step 1 / (control_hz * substeps) in (0, 0.1] s",
                format!("{} (physics step {dt} s)", self.control_hz),
            ));
        }
        self.action_options
            .validate(self.action_mode, self.physics_dt())?;
        if let Some(m) = self.max_episode_steps {
            if m > u32::MAX as u64 {
                return Err(invalid("max_episode_steps", "at most 2^32 - 1 steps", m));
            }
        }
        for (c, &v) in self.target.iter().enumerate() {
            finite(["target[0]", "target[1]", "target[2]"][c], v)?;
        }
        for (arg, v) in [
            ("init_pos_range", self.init_pos_range),
            ("init_vel_range", self.init_vel_range),
            ("init_rate_range", self.init_rate_range),
        ] {
            if let Some(v) = v {
                non_negative(arg, v)?;
            }
        }
        if let Some(t) = self.init_tilt_deg {
            if !(t.is_finite() && (0.0..=180.0).contains(&t)) {
                return Err(invalid("init_tilt_deg", "an angle in [0, 180] degrees", t));
            }
        }
        // The waypoint, hover, track and landing options, in that order.
        Task::validate_options(&self.task_config())?;
        for (arg, v) in RewardWeights::ARGS.iter().zip(self.reward.values()) {
            if !(v.is_finite() && v.abs() <= MAX_REWARD_WEIGHT) {
                return Err(invalid(arg, "a finite weight with |w| <= 1e12", v));
            }
        }
        if !(self.max_tilt_deg > 0.0 && self.max_tilt_deg <= 180.0) {
            return Err(invalid(
                "max_tilt_deg",
                "an angle in (0, 180] degrees",
                self.max_tilt_deg,
            ));
        }
        if self.max_distance.is_nan() || self.max_distance <= 0.0 {
            return Err(invalid(
                "max_distance",
                "a distance > 0 m (inf = no limit)",
                self.max_distance,
            ));
        }
        for (arg, v) in DomainRandomization::ARGS
            .iter()
            .zip(self.domain_randomization.values())
        {
            if !(v.is_finite() && (0.0..1.0).contains(&v)) {
                return Err(invalid(arg, "a relative half-range in [0, 1)", v));
            }
        }
        if let Some(tau) = &self.motor_time_constant {
            check_motor_time_constant(tau)?;
        }
        if let Some(scale) = &self.motor_scale {
            check_motor_scale(scale)?;
        }
        if let Some(p) = &self.action_params {
            p.validate()?;
        }
        let [lo, hi] = self.wind_speed;
        if !(lo.is_finite() && hi.is_finite() && 0.0 <= lo && lo <= hi) {
            return Err(invalid(
                "wind_speed",
                "a speed >= 0 m/s or a range (lo, hi) with 0 <= lo <= hi",
                format!("({lo}, {hi})"),
            ));
        }
        non_negative("gust_std", self.gust_std)?;
        positive("gust_tau", self.gust_tau)?;
        non_negative("wind_coefficient", self.wind_coefficient)?;
        check_schedule(&self.wind_schedule, MAX_COUNT)?;
        check_bursts(&self.gust_bursts, MAX_COUNT)?;
        for (arg, v) in ObsNoise::ARGS.iter().zip(self.obs_noise.values()) {
            non_negative(arg, v)?;
        }
        for (arg, v) in [
            ("action_delay", self.action_delay),
            ("obs_delay", self.obs_delay),
        ] {
            if v > MAX_COUNT {
                return Err(invalid(arg, "an integer in 0..=10000", v));
            }
        }
        if let Some(lo) = self.action_delay_min {
            if lo > self.action_delay {
                return Err(invalid(
                    "action_delay",
                    "a delay or a range (lo, hi) of steps with 0 <= lo <= hi",
                    format!("({lo}, {})", self.action_delay),
                ));
            }
        }
        self.check_setpoint_delay()?;
        let [lo, hi] = self.battery_charge;
        if !(0.0 <= lo && lo <= hi && hi <= 1.0) {
            return Err(invalid(
                "battery_charge",
                "a state of charge in [0, 1] or a range (lo, hi) with 0 <= lo <= hi <= 1",
                format!("({lo}, {hi})"),
            ));
        }
        // Randomized airframes must stay valid: check the extremes of every range (the
        // nominal airframe passed `params.validate` above, so a failure here is the ranges').
        let dr = self.domain_randomization;
        if dr.enabled() {
            for s in [-1.0, 1.0] {
                let mut p = self.effective_params();
                p.mass *= 1.0 + s * dr.mass;
                p.inertia = p.inertia.map(|i| i * (1.0 + s * dr.inertia));
                p.k1 *= 1.0 + s * dr.k1;
                p.k2 *= 1.0 - s * dr.k2;
                p.arm_length *= 1.0 + s * dr.arm_length;
                p.motor_scale = p.motor_scale.map(|c| c * (1.0 - s * dr.motor_scale));
                if check_motor_scale(&p.motor_scale).is_err() {
                    return Err(invalid(
                        "domain_randomization",
                        "a motor_scale range that keeps every rotor's scale in (0, 2]",
                        format!("motor_scale {:?} at the range's end", p.motor_scale),
                    ));
                }
                let ground_effect = p.ground_effect * (1.0 + s * dr.ground_effect);
                if !(0.0..=2.0).contains(&ground_effect) {
                    return Err(invalid(
                        "domain_randomization",
                        "a ground_effect range that stays within [0, 2]",
                        format!("ground_effect {ground_effect} at the range's end"),
                    ));
                }
                if p.check_can_hover().is_err() {
                    return Err(invalid(
                        "domain_randomization",
                        &format!(
                            "ranges that leave thrust-to-weight above 1 for every draw \
                             (nominal airframe {:.3})",
                            self.params.thrust_to_weight()
                        ),
                        format!(
                            "thrust-to-weight {:.3} at the heaviest, weakest draw; \
                             narrow the mass and k2 ranges",
                            p.thrust_to_weight()
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    /// Checks that `num_envs` instances of this config stay within the bounds on per-instance
    /// storage that grows with a setting: `num_envs * action_delay` and `num_envs *
    /// num_waypoints` (drawn waypoints) each at most [`MAX_ENTRIES`], `num_envs * obs_delay`
    /// at most [`MAX_DELAYED_ROWS`].
    pub fn check_size(&self, num_envs: usize) -> Result<()> {
        let drawn = self.task == TaskKind::Waypoint && self.waypoints.is_none();
        for (key, per, on, cap) in [
            ("action_delay", self.action_delay, true, MAX_ENTRIES),
            ("obs_delay", self.obs_delay, true, MAX_DELAYED_ROWS),
            ("num_waypoints", self.num_waypoints, drawn, MAX_ENTRIES),
        ] {
            let total = num_envs.saturating_mul(per);
            if on && total > cap {
                return Err(SimError::InvalidValue {
                    arg: "num_envs",
                    expected: format!(
                        "num_envs * {key} <= {cap} (each instance stores {key} \
                         entries; {key} = {per} allows num_envs <= {})",
                        cap / per
                    ),
                    got: format!("num_envs = {num_envs}, {total} entries; lower either"),
                });
            }
        }
        Ok(())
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
