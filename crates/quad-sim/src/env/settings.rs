//! The small value types of the config: action mode, autoreset mode, reward weights,
//! domain-randomization ranges and observation-noise deviations, each with the key names the
//! Python config dict uses.

use crate::error::{Result, SimError};
use std::fmt;
use std::str::FromStr;

/// How actions map to motor commands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ActionMode {
    /// `a` in `[-1, 1]^4`: speed magnitude `wh + a (w_max - wh)` for `a >= 0`, `wh (1 + a)` for
    /// `a < 0` (0 = hover, -1 = stopped, +1 = full speed), signs `(+, -, +, -)` applied.
    #[default]
    Normalized,
    /// Raw signed motor speeds, rad/s.
    RadS,
    /// Collective thrust and body rates, tracked by a rate loop at the physics rate
    /// (`action/ctbr.rs`).
    Ctbr,
    /// Collective thrust and body torques through the inverse mixer
    /// (`action/thrust_torque.rs`).
    ThrustTorque,
}

impl ActionMode {
    /// Name as used in Python.
    pub fn name(self) -> &'static str {
        match self {
            ActionMode::Normalized => "normalized",
            ActionMode::RadS => "rad_s",
            ActionMode::Ctbr => "ctbr",
            ActionMode::ThrustTorque => "thrust_torque",
        }
    }
}

impl FromStr for ActionMode {
    type Err = SimError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "normalized" => Ok(ActionMode::Normalized),
            "rad_s" => Ok(ActionMode::RadS),
            "ctbr" => Ok(ActionMode::Ctbr),
            "thrust_torque" => Ok(ActionMode::ThrustTorque),
            _ => Err(SimError::UnknownName {
                arg: "action_mode",
                expected: "'normalized', 'rad_s', 'ctbr', 'thrust_torque'",
                got: s.to_owned(),
            }),
        }
    }
}

impl fmt::Display for ActionMode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// What happens to an instance whose episode ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AutoReset {
    /// Gymnasium 1.x: reset on the next step, which ignores its action and returns the first
    /// observation with reward 0 and both flags false.
    #[default]
    NextStep,
    /// SB3: reset within the step that ended; the terminal observation is kept for
    /// `final_obs`.
    SameStep,
    /// No automatic reset: ended instances keep stepping until reset explicitly.
    Disabled,
}

impl AutoReset {
    /// Name as used in Python.
    pub fn name(self) -> &'static str {
        match self {
            AutoReset::NextStep => "next_step",
            AutoReset::SameStep => "same_step",
            AutoReset::Disabled => "disabled",
        }
    }
}

impl FromStr for AutoReset {
    type Err = SimError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "next_step" => Ok(AutoReset::NextStep),
            "same_step" => Ok(AutoReset::SameStep),
            "disabled" => Ok(AutoReset::Disabled),
            _ => Err(SimError::UnknownName {
                arg: "autoreset",
                expected: "'next_step', 'same_step', 'disabled'",
                got: s.to_owned(),
            }),
        }
    }
}

impl fmt::Display for AutoReset {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Weights of the per-step reward
/// `alive - pos |e| - vel |v| - rate |Omega| - action |a|^2 - smooth |a - a_prev|^2`,
/// plus `waypoint_bonus` per waypoint reached and `- crash` on a crash step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RewardWeights {
    /// Reward per step alive.
    pub alive: f64,
    /// Per metre of position error `|e|`, 1/m.
    pub pos: f64,
    /// Per m/s of speed `|v|`, s/m.
    pub vel: f64,
    /// Per rad/s of body rate `|Omega|`, s/rad.
    pub rate: f64,
    /// Per unit of `|a|^2` (normalized action, 0 at hover).
    pub action: f64,
    /// Per unit of `|a - a_prev|^2`.
    pub smooth: f64,
    /// Penalty on the crash step.
    pub crash: f64,
    /// Bonus each time a waypoint is reached.
    pub waypoint_bonus: f64,
    /// Task takeoff_landing: per m/s of touchdown speed, on the touchdown step, s/m.
    pub touchdown: f64,
}

impl Default for RewardWeights {
    fn default() -> Self {
        Self {
            alive: 1.0,
            pos: 1.0,
            vel: 0.05,
            rate: 0.05,
            action: 0.01,
            smooth: 0.0,
            crash: 10.0,
            waypoint_bonus: 10.0,
            touchdown: 10.0,
        }
    }
}

impl RewardWeights {
    /// Key names, in the order of [`RewardWeights::values`].
    pub const KEYS: [&'static str; 9] = [
        "alive",
        "pos",
        "vel",
        "rate",
        "action",
        "smooth",
        "crash",
        "waypoint_bonus",
        "touchdown",
    ];
    pub(crate) const ARGS: [&'static str; 9] = [
        "reward.alive",
        "reward.pos",
        "reward.vel",
        "reward.rate",
        "reward.action",
        "reward.smooth",
        "reward.crash",
        "reward.waypoint_bonus",
        "reward.touchdown",
    ];

    /// The weights in the order of [`RewardWeights::KEYS`].
    pub fn values(&self) -> [f64; 9] {
        [
            self.alive,
            self.pos,
            self.vel,
            self.rate,
            self.action,
            self.smooth,
            self.crash,
            self.waypoint_bonus,
            self.touchdown,
        ]
    }

    /// Sets the weight named `key` (one of [`RewardWeights::KEYS`]).
    pub fn set(&mut self, key: &str, value: f64) -> Result<()> {
        let slot = match key {
            "alive" => &mut self.alive,
            "pos" => &mut self.pos,
            "vel" => &mut self.vel,
            "rate" => &mut self.rate,
            "action" => &mut self.action,
            "smooth" => &mut self.smooth,
            "crash" => &mut self.crash,
            "waypoint_bonus" => &mut self.waypoint_bonus,
            "touchdown" => &mut self.touchdown,
            _ => return Err(SimError::UnknownName {
                arg: "reward",
                expected:
                    "'alive', 'pos', 'vel', 'rate', 'action', 'smooth', 'crash', 'waypoint_bonus', \
                     'touchdown'",
                got: key.to_owned(),
            }),
        };
        *slot = value;
        Ok(())
    }
}

/// Relative half-ranges of the parameters drawn at each reset (0.2 = uniform in
/// `[-20 %, +20 %]` around the nominal value); 0 leaves a parameter fixed.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DomainRandomization {
    /// Mass.
    pub mass: f64,
    /// Inertia: one factor scales all three principal moments, so they stay physical.
    pub inertia: f64,
    /// Reaction torque coefficient `k1`.
    pub k1: f64,
    /// Thrust coefficient `k2`.
    pub k2: f64,
    /// Arm length.
    pub arm_length: f64,
    /// Ground-effect strength `k` (an airframe without ground effect keeps none).
    pub ground_effect: f64,
    /// Rotor drag: one factor scales all three coefficients.
    pub rotor_drag: f64,
    /// Each rotor's `motor_scale`: four independent factors, so one rotor may come out
    /// weaker than another (a worn or damaged propeller).
    pub motor_scale: f64,
    /// Each motor's first-order time constant: four independent factors on the airframe's
    /// (or the env's `motor_time_constant`), so one motor may lag more than another.
    pub motor_time_constant: f64,
}

impl DomainRandomization {
    /// Key names, in the order of [`DomainRandomization::values`].
    pub const KEYS: [&'static str; 9] = [
        "mass",
        "inertia",
        "k1",
        "k2",
        "arm_length",
        "ground_effect",
        "rotor_drag",
        "motor_scale",
        "motor_time_constant",
    ];
    pub(crate) const ARGS: [&'static str; 9] = [
        "domain_randomization.mass",
        "domain_randomization.inertia",
        "domain_randomization.k1",
        "domain_randomization.k2",
        "domain_randomization.arm_length",
        "domain_randomization.ground_effect",
        "domain_randomization.rotor_drag",
        "domain_randomization.motor_scale",
        "domain_randomization.motor_time_constant",
    ];

    /// The same half-range for the five rigid-body and rotor parameters (mass, inertia,
    /// k1, k2, arm length); the air effects and the rotors' balance stay fixed.
    pub fn uniform(v: f64) -> Self {
        Self {
            mass: v,
            inertia: v,
            k1: v,
            k2: v,
            arm_length: v,
            ground_effect: 0.0,
            rotor_drag: 0.0,
            motor_scale: 0.0,
            motor_time_constant: 0.0,
        }
    }

    /// The half-ranges in the order of [`DomainRandomization::KEYS`].
    pub fn values(&self) -> [f64; 9] {
        [
            self.mass,
            self.inertia,
            self.k1,
            self.k2,
            self.arm_length,
            self.ground_effect,
            self.rotor_drag,
            self.motor_scale,
            self.motor_time_constant,
        ]
    }

    /// Sets the half-range named `key` (one of [`DomainRandomization::KEYS`]).
    pub fn set(&mut self, key: &str, value: f64) -> Result<()> {
        let slot = match key {
            "mass" => &mut self.mass,
            "inertia" => &mut self.inertia,
            "k1" => &mut self.k1,
            "k2" => &mut self.k2,
            "arm_length" => &mut self.arm_length,
            "ground_effect" => &mut self.ground_effect,
            "rotor_drag" => &mut self.rotor_drag,
            "motor_scale" => &mut self.motor_scale,
            "motor_time_constant" => &mut self.motor_time_constant,
            _ => {
                return Err(SimError::UnknownName {
                    arg: "domain_randomization",
                    expected: "'mass', 'inertia', 'k1', 'k2', 'arm_length', 'ground_effect', \
                               'rotor_drag', 'motor_scale', 'motor_time_constant'",
                    got: key.to_owned(),
                })
            }
        };
        *slot = value;
        Ok(())
    }

    /// True when any parameter is randomized.
    pub fn enabled(&self) -> bool {
        self.values().iter().any(|&v| v != 0.0)
    }
}

/// Standard deviations of the Gaussian noise added to the observation (not to the state).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ObsNoise {
    /// On the position error, m.
    pub position: f64,
    /// On the velocity, m/s.
    pub velocity: f64,
    /// On each rotation matrix entry (dimensionless).
    pub rotation: f64,
    /// On the body rates, rad/s.
    pub body_rates: f64,
}

impl ObsNoise {
    /// Key names, in the order of [`ObsNoise::values`].
    pub const KEYS: [&'static str; 4] = ["position", "velocity", "rotation", "body_rates"];
    pub(crate) const ARGS: [&'static str; 4] = [
        "obs_noise.position",
        "obs_noise.velocity",
        "obs_noise.rotation",
        "obs_noise.body_rates",
    ];

    /// The same standard deviation for every field.
    pub fn uniform(v: f64) -> Self {
        Self {
            position: v,
            velocity: v,
            rotation: v,
            body_rates: v,
        }
    }

    /// The deviations in the order of [`ObsNoise::KEYS`].
    pub fn values(&self) -> [f64; 4] {
        [self.position, self.velocity, self.rotation, self.body_rates]
    }

    /// Sets the deviation named `key` (one of [`ObsNoise::KEYS`]).
    pub fn set(&mut self, key: &str, value: f64) -> Result<()> {
        let slot = match key {
            "position" => &mut self.position,
            "velocity" => &mut self.velocity,
            "rotation" => &mut self.rotation,
            "body_rates" => &mut self.body_rates,
            _ => {
                return Err(SimError::UnknownName {
                    arg: "obs_noise",
                    expected: "'position', 'velocity', 'rotation', 'body_rates'",
                    got: key.to_owned(),
                })
            }
        };
        *slot = value;
        Ok(())
    }

    /// True when any field is noisy.
    pub fn enabled(&self) -> bool {
        self.values().iter().any(|&v| v != 0.0)
    }
}
