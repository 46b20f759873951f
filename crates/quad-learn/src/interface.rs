//! What the policy network sees of the env and how its actions reach the env, row by row:
//! the one definition of the policy interface. `train.interface.Interface` (Python, through
//! `quad_gym._native.PolicyInterface`) and the fast trainer's collector both call it, and
//! the C export writes the same arithmetic; `tests/test_policy_interface.py` holds it to an
//! independent NumPy reference.
//!
//! Env observation columns (docs/env-core.md): position error 0-2, velocity 3-5, rotation
//! 6-14 (row-major, body to world), body rates 15-17, previous action 18-21, then, for the
//! waypoint tasks, the next waypoint's offset 22-24.

const VELOCITY: usize = 3;
const ROTATION: usize = 6;
const PREV_ACTION: usize = 18;
const NEXT_WAYPOINT: usize = 22;
/// The fewest env observation columns an interface reads (the hover layout's).
pub const MIN_ENV_DIM: usize = NEXT_WAYPOINT;
/// Gain of the external-acceleration estimate's low-pass, per step.
pub const DISTURBANCE_GAIN: f64 = 0.25;

/// How policy actions in [-1, 1] become motor speeds through the nominal airframe.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NominalMap {
    /// Linear in speed either side of hover.
    Speed,
    /// Linear in rotor thrust (speed squared).
    Thrust,
}

/// The acceleration input appended to the observation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Acceleration {
    /// Finite difference of the velocity.
    Measured,
    /// Low-passed difference between the measured acceleration and the nominal model's.
    External,
}

/// The interface's settings (meanings as `train.interface.Interface`'s arguments).
#[derive(Clone, Debug)]
pub struct Interface {
    /// Nominal action map; None passes actions to the env unchanged (clipped to
    /// `low`/`high`).
    pub nominal: Option<NominalMap>,
    /// Nominal hover and maximum motor speed, rad/s.
    pub w_hover: f64,
    /// See `w_hover`.
    pub w_max: f64,
    /// Flight spin direction of motors 1-4 (+1 / -1).
    pub spins: [f64; 4],
    /// Express the observation in the heading frame.
    pub heading_frame: bool,
    /// Acceleration input, if any.
    pub acceleration: Option<Acceleration>,
    /// The env's action column 0 is a collective thrust (the `ctbr` and `thrust_torque`
    /// modes, without `nominal`): the external-acceleration input predicts from it.
    pub thrust_command: bool,
    /// Nominal rotor thrust coefficient over mass, m / rad^2.
    pub k2_over_mass: f64,
    /// Gravity, m/s^2.
    pub gravity: f64,
    /// Limit of the position-error integral, m s (0 = no integral input).
    pub error_integral: f64,
    /// Env step, s.
    pub control_dt: f64,
    /// The integrand's clip per axis, m.
    pub error_clip: f64,
    /// Integrate only within this distance of the target, m (0 = always).
    pub integral_radius: f64,
    /// The position error the network sees is shortened to at most this length, m
    /// (0 = off): a far target looks as near as this, within a hover policy's training
    /// starts, so it flies to any waypoint as from such a start.
    pub target_clip: f64,
    /// Reward bonus at the target per step (0 = off).
    pub precision_bonus: f64,
    /// Width of that bonus, m.
    pub precision_radius: f64,
    /// Weight of the heading hold (0 = off): the heading-error columns, and the training
    /// reward's `-heading_hold * (1 - cos(psi - heading_target))` per step.
    pub heading_hold: f64,
    /// The heading to hold, rad.
    pub heading_target: f64,
    /// Action bounds per column, before any mapping.
    pub low: [f32; 4],
    /// See `low`.
    pub high: [f32; 4],
}

/// Per-instance state of a stateful interface (world frame).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Memory {
    /// Velocity of the latest observation, m/s.
    pub velocity: [f64; 3],
    /// Integrated position error, m s.
    pub integral: [f64; 3],
    /// The acceleration input, m/s^2.
    pub acceleration: [f64; 3],
    /// Thrust axis of the latest observation.
    pub b3: [f64; 3],
}

impl Memory {
    /// Values in [`Memory::as_row`]: velocity, integral, acceleration, thrust axis.
    pub const WIDTH: usize = 12;

    /// The state as one row of [`Memory::WIDTH`] values (the Python side's layout).
    pub fn as_row(&self) -> [f64; Self::WIDTH] {
        let mut row = [0.0; Self::WIDTH];
        for (k, v) in [self.velocity, self.integral, self.acceleration, self.b3]
            .iter()
            .enumerate()
        {
            row[3 * k..3 * k + 3].copy_from_slice(v);
        }
        row
    }

    /// The inverse of [`Memory::as_row`].
    pub fn from_row(row: &[f64]) -> Self {
        let three = |k: usize| [row[3 * k], row[3 * k + 1], row[3 * k + 2]];
        Self {
            velocity: three(0),
            integral: three(1),
            acceleration: three(2),
            b3: three(3),
        }
    }
}

impl Interface {
    /// Checks the settings against an env observation width.
    ///
    /// # Errors
    /// A message naming the setting.
    pub fn validate(&self, env_dim: usize) -> Result<(), String> {
        if env_dim < MIN_ENV_DIM {
            return Err(format!(
                "obs_dim: expected at least {MIN_ENV_DIM} env columns, got {env_dim}"
            ));
        }
        if self.acceleration == Some(Acceleration::External)
            && self.nominal.is_none()
            && !self.thrust_command
        {
            return Err(
                "acceleration: 'external' needs nominal_actions (rad_s commands) or a \
                 collective-thrust action (action_mode 'ctbr' or 'thrust_torque')"
                    .into(),
            );
        }
        let positive = [
            ("w_hover", self.w_hover),
            ("w_max", self.w_max),
            ("control_dt", self.control_dt),
        ];
        for (key, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{key}: expected a finite value > 0, got {v}"));
            }
        }
        if self.w_hover >= self.w_max {
            return Err(format!(
                "w_hover: expected below w_max = {}, got {}",
                self.w_max, self.w_hover
            ));
        }
        if self.precision_bonus != 0.0
            && (self.precision_radius.is_nan() || self.precision_radius <= 0.0)
        {
            return Err(format!(
                "precision_radius: expected > 0 m, got {}",
                self.precision_radius
            ));
        }
        if !(self.target_clip.is_finite() && self.target_clip >= 0.0) {
            return Err(format!(
                "target_clip: expected a finite distance >= 0 m (0 = off), got {}",
                self.target_clip
            ));
        }
        if !(self.heading_hold.is_finite() && self.heading_hold >= 0.0) {
            return Err(format!(
                "heading_hold: expected a finite weight >= 0, got {}",
                self.heading_hold
            ));
        }
        if !self.heading_target.is_finite() {
            return Err(format!(
                "heading_target: expected a finite number, got {}",
                self.heading_target
            ));
        }
        Ok(())
    }

    /// True when observations depend on earlier steps.
    pub fn stateful(&self) -> bool {
        self.acceleration.is_some() || self.error_integral > 0.0
    }

    /// Columns appended after the env's.
    pub fn extra_dims(&self) -> usize {
        self.vector_dims() + 2 * usize::from(self.heading_hold > 0.0)
    }

    /// The appended columns that are world-frame 3-vectors (the heading frame turns them).
    fn vector_dims(&self) -> usize {
        3 * usize::from(self.acceleration.is_some()) + 3 * usize::from(self.error_integral > 0.0)
    }

    /// One policy action row (4) to the env's action row (4): clipped to the bounds, then
    /// mapped through the nominal airframe to signed rad/s when `nominal` is set.
    pub fn act(&self, action: &[f32], out: &mut [f32]) {
        for j in 0..4 {
            let a = action[j].clamp(self.low[j], self.high[j]);
            out[j] = match self.nominal {
                None => a,
                Some(map) => {
                    let a = f64::from(a).clamp(-1.0, 1.0);
                    let speed = match map {
                        NominalMap::Thrust => {
                            let (uh, um) = (self.w_hover * self.w_hover, self.w_max * self.w_max);
                            (uh + a * (um - uh)).clamp(0.0, um).sqrt()
                        }
                        NominalMap::Speed => {
                            let (wh, wm) = (self.w_hover, self.w_max);
                            if a >= 0.0 {
                                wh + a * (wm - wh)
                            } else {
                                wh * (1.0 + a)
                            }
                        }
                    };
                    (self.spins[j] * speed) as f32
                }
            };
        }
    }

    /// What the training reward gains per step for an env observation row: the precision
    /// bonus less the heading-hold cost.
    pub fn shaping(&self, env_obs: &[f32]) -> f64 {
        let mut shaping = 0.0;
        if self.precision_bonus != 0.0 {
            let d2: f64 = env_obs[..3].iter().map(|&x| f64::from(x).powi(2)).sum();
            shaping += self.precision_bonus
                * (-d2 / (self.precision_radius * self.precision_radius)).exp();
        }
        if self.heading_hold > 0.0 {
            shaping -= self.heading_hold * (1.0 - self.heading_error(env_obs).cos());
        }
        shaping
    }

    /// `psi - heading_target`, rad, not wrapped, for the heading `psi = atan2(R21, R11)`
    /// of an env observation row.
    pub fn heading_error(&self, env_obs: &[f32]) -> f64 {
        let (r11, r21) = (
            f64::from(env_obs[ROTATION]),
            f64::from(env_obs[ROTATION + 3]),
        );
        r21.atan2(r11) - self.heading_target
    }

    /// One env observation row to the policy's row (`env_obs.len() + extra_dims()`),
    /// advancing `memory`; `fresh`: the row starts an episode.
    pub fn observe(&self, env_obs: &[f32], memory: &mut Memory, fresh: bool, out: &mut [f32]) {
        let d = env_obs.len();
        out[..d].copy_from_slice(env_obs);
        if self.target_clip > 0.0 {
            self.clip_target(&mut out[..3]);
        }
        let mut thrust_acc = 0.0;
        if self.nominal.is_some() {
            let mut sum = 0.0;
            for j in 0..4 {
                let speed = self.spins[j] * f64::from(env_obs[PREV_ACTION + j]) * self.w_max;
                sum += speed * speed.abs();
                out[PREV_ACTION + j] = self.normalized(speed) as f32;
            }
            // Nominal thrust per unit mass of the command applied during the last step.
            thrust_acc = self.k2_over_mass * sum;
        } else if self.thrust_command {
            thrust_acc = self.commanded_thrust_acc(f64::from(env_obs[PREV_ACTION]));
        }
        if self.stateful() {
            let extra = self.advance(env_obs, memory, fresh, thrust_acc);
            let mut k = d;
            if self.acceleration.is_some() {
                for x in extra.acceleration {
                    out[k] = x as f32;
                    k += 1;
                }
            }
            if self.error_integral > 0.0 {
                for x in extra.integral {
                    out[k] = x as f32;
                    k += 1;
                }
            }
        }
        if self.heading_hold > 0.0 {
            let (s, c) = self.heading_error(env_obs).sin_cos();
            let k = d + self.vector_dims();
            out[k] = s as f32;
            out[k + 1] = c as f32;
        }
        if self.heading_frame {
            self.turn(out, d);
        }
    }

    /// Shortens the position error `e` (3) in place to at most `target_clip`, keeping its
    /// direction.
    fn clip_target(&self, e: &mut [f32]) {
        let norm = e.iter().map(|&x| f64::from(x).powi(2)).sum::<f64>().sqrt();
        if norm > self.target_clip {
            let scale = self.target_clip / norm;
            for x in e {
                *x = (f64::from(*x) * scale) as f32;
            }
        }
    }

    /// Thrust per unit mass, m/s^2, of the collective-thrust action `a` on the nominal
    /// airframe, by the env's map.
    fn commanded_thrust_acc(&self, a: f64) -> f64 {
        let top = 4.0 * self.k2_over_mass * self.w_max * self.w_max;
        quad_sim::env::collective_thrust(a, self.gravity, top)
    }

    /// Inverse of the action map for a signed motor speed, clipped to [-1, 1].
    fn normalized(&self, speed: f64) -> f64 {
        let a = match self.nominal {
            Some(NominalMap::Thrust) => {
                let (uh, um) = (self.w_hover * self.w_hover, self.w_max * self.w_max);
                (speed.signum() * speed * speed - uh) / (um - uh)
            }
            _ => {
                let (wh, wm) = (self.w_hover, self.w_max);
                if speed >= wh {
                    (speed - wh) / (wm - wh)
                } else {
                    speed / wh - 1.0
                }
            }
        };
        a.clamp(-1.0, 1.0)
    }

    fn advance(&self, obs: &[f32], m: &mut Memory, fresh: bool, thrust_acc: f64) -> Memory {
        let col = |k: usize| f64::from(obs[k]);
        let velocity = [col(VELOCITY), col(VELOCITY + 1), col(VELOCITY + 2)];
        let error = [col(0), col(1), col(2)];
        let b3 = [col(ROTATION + 2), col(ROTATION + 5), col(ROTATION + 8)];
        if fresh {
            *m = Memory {
                velocity,
                integral: [0.0; 3],
                acceleration: [0.0; 3],
                b3,
            };
        }
        for k in 0..3 {
            let accel = (velocity[k] - m.velocity[k]) / self.control_dt;
            m.acceleration[k] = match self.acceleration {
                Some(Acceleration::External) => {
                    if fresh {
                        0.0
                    } else {
                        let mut predicted = thrust_acc * (0.5 * (b3[k] + m.b3[k]));
                        if k == 2 {
                            predicted -= self.gravity;
                        }
                        let estimate = accel - predicted;
                        m.acceleration[k] + DISTURBANCE_GAIN * (estimate - m.acceleration[k])
                    }
                }
                _ => accel,
            };
        }
        let near = self.integral_radius <= 0.0
            || error.iter().map(|e| e * e).sum::<f64>().sqrt() < self.integral_radius;
        let limit = self.error_integral;
        for (i, e) in m.integral.iter_mut().zip(error) {
            let mut step = e.clamp(-self.error_clip, self.error_clip) * self.control_dt;
            if !near {
                step *= 0.0;
            }
            *i = (*i + step).clamp(-limit, limit);
        }
        m.velocity = velocity;
        m.b3 = b3;
        *m
    }

    /// The heading-frame turn `x -> Rz(psi)^T x` of a policy row in place: every
    /// world-frame vector, and R's first two rows (each column of R is a world vector);
    /// not the heading-error scalars.
    fn turn(&self, row: &mut [f32], env_dim: usize) {
        let (r11, r21) = (f64::from(row[ROTATION]), f64::from(row[ROTATION + 3]));
        let h = r11.hypot(r21);
        // cos and sin of atan2(r21, r11), with atan2(0, 0) = 0.
        let (c, s) = if h > 0.0 {
            ((r11 / h) as f32, (r21 / h) as f32)
        } else {
            (1.0, 0.0)
        };
        let vectors = env_dim + self.vector_dims();
        let mut pair = |x: usize, y: usize| {
            let (a, b) = (row[x], row[y]);
            row[x] = c * a + s * b;
            row[y] = c * b - s * a;
        };
        pair(0, 1);
        pair(VELOCITY, VELOCITY + 1);
        if env_dim >= NEXT_WAYPOINT + 3 {
            pair(NEXT_WAYPOINT, NEXT_WAYPOINT + 1);
        }
        for k in (env_dim..vectors).step_by(3) {
            pair(k, k + 1);
        }
        for j in 0..3 {
            pair(ROTATION + j, ROTATION + 3 + j);
        }
    }
}

#[cfg(test)]
mod tests;
