//! Physical parameters of one airframe (`QuadParams`), its presets and derived values.
//!
//! Units are SI throughout; motor speeds are signed, in rad/s (see `docs/conventions.md`).
//!
//! Two aerodynamic effects beyond the paper's ideal rotor are airframe options, each off
//! (zero) by default and applied per physics step (`dynamics.rs` gives the equations):
//!
//! * **ground effect** (`ground_effect`, `rotor_radius`): the thrust gain of a rotor at
//!   height `z` over the ground, `T / T_inf = 1 / (1 - k (R / 4z)^2)` (Cheeseman and Bennett,
//!   "The effect of the ground on a helicopter rotor in forward flight", ARC R&M 3021, 1955;
//!   `k = 1` is their image-vortex result), with `z` the height of the centre of mass over
//!   the plane `z = 0`, clamped to `z >= R / 2` (gain at most `1 / (1 - k / 4)`) where the
//!   model no longer holds near contact;
//! * **rotor drag** (`rotor_drag`): the blade-flapping and induced drag of the rotors, a
//!   force linear in the body-frame velocity and proportional to the sum of the rotor
//!   speeds, `F = -R diag(c) R^T v sum_i |w_i|` (Faessler, Franchi and Scaramuzza,
//!   "Differential flatness of quadrotor dynamics subject to rotor drag", IEEE RA-L 2018,
//!   eq. 3; the same lumped form identified for the Crazyflie by Foerster 2015, sec. 3.4).
//!
//! The motors and their supply (thrust curve, voltage cap, battery) are options too, off by
//! default; `motor.rs` gives their equations and sources.
//!
//! The motor lag `motor_time_constant` is per motor, so one rotor may lag the others (a worn
//! or hot motor); four equal values are the single lag of the whole airframe.
//!
//! A further option, `motor_scale`, describes a rotor that is weaker (or stronger) than the others: it
//! multiplies motor `i`'s thrust and reaction torque, i.e. column `i` of the mixer, so it costs
//! the kernel nothing. The hover speed and the normalized action map ignore it: they describe
//! the nominal airframe a controller believes it flies.

mod keys;
mod presets;
#[cfg(test)]
mod tests;
mod validate;

pub(crate) use validate::non_negative;
pub use validate::{check_motor_scale, check_motor_time_constant};

use crate::error::{Result, SimError};
use crate::motor::{self, OCV_POINTS};
use std::fmt;
use std::str::FromStr;

/// Where the four motors sit on the frame, seen from above (see `docs/conventions.md`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Layout {
    /// The paper's layout: motor 1 at `+l b1`, 2 at `+l b2`, 3 at `-l b1`, 4 at `-l b2`.
    #[default]
    Plus,
    /// The plus layout turned by +45 degrees about `b3` (motor 1 front-left, 2 rear-left,
    /// 3 rear-right, 4 front-right), as on most real frames, the Crazyflie among them.
    X,
}

impl Layout {
    /// Motor positions in the body frame divided by the arm length, `(x, y)` per motor.
    pub fn motor_positions(self) -> [[f64; 2]; 4] {
        match self {
            Layout::Plus => [[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]],
            Layout::X => {
                let c = std::f64::consts::FRAC_1_SQRT_2;
                [[c, c], [-c, c], [-c, -c], [c, -c]]
            }
        }
    }

    /// Name as used in Python (`"plus"` or `"x"`).
    pub fn name(self) -> &'static str {
        match self {
            Layout::Plus => "plus",
            Layout::X => "x",
        }
    }
}

impl FromStr for Layout {
    type Err = SimError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "plus" | "+" => Ok(Layout::Plus),
            "x" | "X" => Ok(Layout::X),
            _ => Err(SimError::UnknownName {
                arg: "layout",
                expected: "'plus', 'x'",
                got: s.to_owned(),
            }),
        }
    }
}

impl fmt::Display for Layout {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Sign of each motor's thrust for a positive (counter-clockwise) speed: rotors 1 and 3 push
/// along `+b3` when spinning counter-clockwise, 2 and 4 along `-b3` (paper eqs. 3-6). It is
/// also each motor's flight spin direction (`+1` counter-clockwise seen from above), the sign
/// of its speed when it lifts; Python reads it as `quad_gym._native.MOTOR_SPINS`.
pub const THRUST_SIGN: [f64; 4] = [1.0, -1.0, 1.0, -1.0];

/// RPM to rad/s.
pub const RPM: f64 = std::f64::consts::PI / 30.0;

/// Largest accepted `motor_scale` entry: a rotor at most twice as strong as its nominal.
pub const MAX_MOTOR_SCALE: f64 = 2.0;

/// Crazyflie 2.x propeller radius, m: `prop_radius` of the `cf2x` model of
/// gym-pybullet-drones (Panerati et al. 2021), its 46 mm propellers.
pub const CRAZYFLIE_ROTOR_RADIUS: f64 = 2.31348e-2;

/// Physical parameters of one quadcopter. Plain data; derived values are methods.
#[derive(Debug, Clone, PartialEq)]
pub struct QuadParams {
    /// Total mass `M`, kg.
    pub mass: f64,
    /// Body-frame principal moments of inertia `(I11, I22, I33)`, kg m^2.
    pub inertia: [f64; 3],
    /// Distance from the centre of mass to each motor axis, `l`, m.
    pub arm_length: f64,
    /// Reaction torque coefficient `k1`: `|tau_i| = k1 w_i^2`, N m s^2 (paper eq. 1).
    pub k1: f64,
    /// Thrust coefficient `k2`: `|F_i| = k2 w_i^2`, N s^2 (paper eq. 2).
    pub k2: f64,
    /// Gravitational acceleration `g`, m/s^2, along `-e3`.
    pub gravity: f64,
    /// Largest motor speed magnitude, rad/s; commands are clipped to `[-max, max]`.
    pub max_motor_speed: f64,
    /// First-order time constant of each motor (1..4, as in [`Layout`]), s; `0` means that
    /// motor follows its command instantly. The key `motor_time_constant` takes one number
    /// for all four or four numbers.
    pub motor_time_constant: [f64; 4],
    /// Linear body-frame drag coefficients `(d1, d2, d3)`, N s/m: `F = -R D R^T v`; `0` = none.
    pub drag: [f64; 3],
    /// Motor arrangement.
    pub layout: Layout,
    /// Ground-effect strength `k` (1 = Cheeseman-Bennett), dimensionless; `0` = none.
    pub ground_effect: f64,
    /// Rotor radius `R`, m (the ground effect's length scale).
    pub rotor_radius: f64,
    /// Rotor-drag coefficients `(c1, c2, c3)` along the body axes, N s/m per rad/s of the
    /// summed rotor speeds: `F = -R diag(c) R^T v sum_i |w_i|`; `0` = none.
    pub rotor_drag: [f64; 3],
    /// Per-motor multiplier of thrust and reaction torque, in `(0, MAX_MOTOR_SCALE]`
    /// (`0.85` = a rotor giving 85% of its nominal thrust and torque at the same speed);
    /// `[1; 4]` = all nominal.
    pub motor_scale: [f64; 4],
    /// Thrust-curve shape `(c1, c2)`, dimensionless: the thrust and reaction-torque
    /// coefficients times `(1 + c1 x + c2 x^2) / (1 + c1 + c2)` at `x = |w| /
    /// max_motor_speed` (so `k1`, `k2` hold at `max_motor_speed`); `(0, 0)` = constant.
    pub thrust_curve: [f64; 2],
    /// Motor speed per volt `K_v`, rad/s/V: speeds are capped to `K_v V` at the battery's
    /// terminal voltage `V`; `0` = no voltage cap.
    pub motor_kv: f64,
    /// Battery charge when full, C (A s; 250 mAh = 900 C); `0` = the charge never drains.
    pub battery_capacity: f64,
    /// Battery internal resistance `R`, ohm: `V = V_oc - I R`; `0` = no sag under load.
    pub battery_resistance: f64,
    /// Battery open-circuit voltage at states of charge `0, 0.1, ..., 1`, V, non-decreasing
    /// (linear between).
    pub battery_ocv: [f64; OCV_POINTS],
    /// Electrical power drawn `(P0, kappa)`: `P = P0 + kappa sum_i F_i`, in W and W per N
    /// of rotor thrust.
    pub power_draw: [f64; 2],
}

impl Default for QuadParams {
    fn default() -> Self {
        Self::generic()
    }
}

impl QuadParams {
    /// True when any effect beyond the ideal rotor and gravity acts (body drag, rotor drag,
    /// ground effect): the kernel then takes its slower path.
    pub fn has_air_effects(&self) -> bool {
        self.drag.iter().any(|&d| d > 0.0)
            || self.rotor_drag.iter().any(|&d| d > 0.0)
            || self.ground_effect > 0.0
    }

    /// True when the motor model acts (thrust curve, voltage cap, draining battery): the
    /// kernel then evaluates the supply every physics step.
    pub fn has_motor_effects(&self) -> bool {
        self.thrust_curve != [0.0; 2] || self.motor_kv > 0.0 || self.battery_capacity > 0.0
    }

    /// Thrust of one nominal rotor at speed `w` (rad/s), N: `k2 f(x) w^2` with the thrust
    /// curve's factor `f` (1 without a curve).
    pub fn rotor_thrust(&self, w: f64) -> f64 {
        motor::curve_factor(self.thrust_curve, self.max_motor_speed, w) * self.k2 * (w * w)
    }

    /// Largest motor speed magnitude at supply voltage `v` (V), rad/s:
    /// `min(max_motor_speed, motor_kv v)`, or `max_motor_speed` without a voltage cap.
    pub fn reachable_speed(&self, v: f64) -> f64 {
        if self.motor_kv > 0.0 {
            self.max_motor_speed.min(self.motor_kv * v)
        } else {
            self.max_motor_speed
        }
    }

    /// Battery terminal voltage at state of charge `q` with the rotors at speeds `w`
    /// (rad/s), V, and the current drawn, A (`motor.rs`).
    pub fn battery_voltage(&self, q: f64, w: [f64; 4]) -> (f64, f64) {
        let thrust: f64 = w.iter().map(|&w| self.rotor_thrust(w)).sum();
        let power = self.power_draw[0] + self.power_draw[1] * thrust;
        let v_oc = motor::open_circuit_voltage(&self.battery_ocv, q);
        let v = motor::terminal_voltage(v_oc, self.battery_resistance, power);
        (v, power / v)
    }

    /// Thrust gain of the ground effect at height `z` (m) of the centre of mass over the
    /// ground plane: `1 / (1 - k (R / 4z)^2)` with `z` clamped to `>= R / 2` (module docs).
    pub fn ground_effect_gain(&self, z: f64) -> f64 {
        let z = z.max(0.5 * self.rotor_radius);
        let x = self.rotor_radius / (4.0 * z);
        1.0 / (1.0 - self.ground_effect * x * x)
    }

    /// Motor speed magnitude at which the four rotors carry the weight, rad/s:
    /// `sqrt(M g / (4 k2))`, or with a thrust curve the speed whose curved thrust does.
    /// Nominal rotors: `motor_scale` is ignored (module docs).
    pub fn hover_speed(&self) -> f64 {
        if self.thrust_curve == [0.0; 2] {
            (self.mass * self.gravity / (4.0 * self.k2)).sqrt()
        } else {
            motor::hover_speed_with_curve(self)
        }
    }

    /// Signed hover speeds `(+wh, -wh, +wh, -wh)`, rad/s.
    pub fn hover_speeds(&self) -> [f64; 4] {
        let w = self.hover_speed();
        THRUST_SIGN.map(|s| s * w)
    }

    /// Thrust needed to hover, N.
    pub fn hover_thrust(&self) -> f64 {
        self.mass * self.gravity
    }

    /// Largest thrust of one nominal rotor (`motor_scale` ignored), at `max_motor_speed`, N.
    pub fn max_rotor_thrust(&self) -> f64 {
        self.k2 * (self.max_motor_speed * self.max_motor_speed)
    }

    /// Largest total thrust over weight, with all motors at `max_motor_speed` (each rotor
    /// scaled by its `motor_scale`).
    pub fn thrust_to_weight(&self) -> f64 {
        let [a, b, c, d] = self.motor_scale;
        (a + b + c + d) * self.k2 * self.max_motor_speed * self.max_motor_speed
            / self.hover_thrust()
    }

    /// Inverse of the inertia diagonal, 1/(kg m^2).
    pub fn inverse_inertia(&self) -> [f64; 3] {
        self.inertia.map(|i| 1.0 / i)
    }

    /// Body torque and thrust per unit `s_i = |w_i| w_i` of each motor: rows
    /// `(T, tau_x, tau_y, tau_z)`, columns motors 1..4 (paper eqs. 3-14 and 37-42), column
    /// `i` times `motor_scale[i]`.
    pub fn mixer(&self) -> [[f64; 4]; 4] {
        let pos = self.layout.motor_positions();
        let mut m = [[0.0; 4]; 4];
        for i in 0..4 {
            let c = self.motor_scale[i];
            let f = self.k2 * THRUST_SIGN[i] * c;
            let (x, y) = (self.arm_length * pos[i][0], self.arm_length * pos[i][1]);
            m[0][i] = f;
            // r x (f b3) = (y f, -x f, 0)
            m[1][i] = y * f;
            m[2][i] = -x * f;
            m[3][i] = -self.k1 * c;
        }
        m
    }

    /// Collective thrust and body torque per unit rotor thrust `u_i = k2 sigma_i s_i` (N), with
    /// `sigma` = [`THRUST_SIGN`]: rows `(T, tau_x, tau_y, tau_z)`, columns motors 1..4. It is
    /// [`QuadParams::mixer`] with column `i` divided by `k2 sigma_i`, the coordinates in which
    /// a rotor turning its flight direction has `u_i >= 0` (the baselines' mixer works in them).
    /// `u_i` is the nominal rotor's thrust: column `i` is scaled by `motor_scale[i]`.
    pub fn allocation(&self) -> [[f64; 4]; 4] {
        let pos = self.layout.motor_positions();
        let yaw = -self.k1 / self.k2;
        let mut m = [[0.0; 4]; 4];
        for i in 0..4 {
            let c = self.motor_scale[i];
            let (x, y) = (self.arm_length * pos[i][0], self.arm_length * pos[i][1]);
            m[0][i] = c;
            // r x (u b3) = (y u, -x u, 0); `0 - x` keeps +0, not -0, for the plus layout's
            // side arms.
            m[1][i] = y * c;
            m[2][i] = (0.0 - x) * c;
            m[3][i] = yaw * THRUST_SIGN[i] * c;
        }
        m
    }
}
