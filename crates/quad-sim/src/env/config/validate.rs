//! [`EnvConfig::validate`] and [`EnvConfig::check_size`]: every setting checked, each error
//! naming its key and what it expects.

use super::{
    ActionMode, DomainRandomization, EnvConfig, ObsNoise, RewardWeights, Task, TaskKind, MAX_COUNT,
    MAX_DELAYED_ROWS, MAX_ENTRIES, MAX_REWARD_WEIGHT,
};
use crate::env::check::{finite, invalid, non_negative, positive};
use crate::env::schedule::{check_bursts, check_schedule};
use crate::error::{Result, SimError};
use crate::params::{check_motor_scale, check_motor_time_constant};

impl EnvConfig {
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
}
