//! The equations of motion of one quadcopter (or one SIMD block of them): a pure function of
//! parameters, state and motor speeds. No RNG, no task logic.
//!
//! Model `rigid` (default): `I dOmega/dt = tau - Omega x I Omega` (Euler's equations).
//! Model `seed`: the paper's eqs. 50-52 as printed, `I dOmega/dt = tau`.
//! Both: `M dv/dt = T R e3 - M g e3 + F_ext - R D R^T v` (eqs. 47-49 plus optional drag and
//! external force), `dR/dt = R hat(Omega)`, thrust and torques from `s_i = |w_i| w_i`
//! (eqs. 3-14, 37-42; the paper's `|phi_i| phidot_i` is a typo for `|phidot_i| phidot_i`).
//!
//! Optional air effects (`AIR`; `params.rs` cites the sources):
//! * rotor drag: `D` above becomes `D + diag(c) sum_i |w_i|` (Faessler et al. 2018, eq. 3);
//! * ground effect: thrust and the roll and pitch torques (the rotors' thrust) times
//!   `1 / (1 - k R^2 / (16 z^2))`, `z >= R / 2` the height of the centre of mass over `z = 0`
//!   (Cheeseman and Bennett 1955); the yaw reaction torque is left as it is.
//!
//! The motor model (`MOTOR`; `motor.rs` gives the equations and sources): `s_i` times the
//! thrust curve's factor `f(|w_i|)`, thrust and all three torques alike.

use crate::lanes::Real;
use crate::motor::{curve_coefficients, curve_factors, OCV_POINTS};
use crate::params::QuadParams;
use crate::so3::{cross, matvec, matvec_t, M3, V3};
use std::fmt;
use std::str::FromStr;

use crate::error::{Result, SimError};

/// Which rotational equations to integrate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Model {
    /// Euler's equations with the gyroscopic term.
    #[default]
    Rigid,
    /// The paper's eqs. 50-52 as printed (no gyroscopic term).
    Seed,
}

impl Model {
    /// Name as used in Python.
    pub fn name(self) -> &'static str {
        match self {
            Model::Rigid => "rigid",
            Model::Seed => "seed",
        }
    }
}

impl FromStr for Model {
    type Err = SimError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "rigid" => Ok(Model::Rigid),
            "seed" => Ok(Model::Seed),
            _ => Err(SimError::UnknownName {
                arg: "model",
                expected: "'rigid', 'seed'",
                got: s.to_owned(),
            }),
        }
    }
}

impl fmt::Display for Model {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Number of per-instance coefficients stored by the batch (see [`Coeffs::to_array`]).
pub const NUM_COEFFS: usize = 60;
/// Index of the motor speed limit (`Coeffs::max_speed`, rad/s) in [`Coeffs::to_array`].
pub const MAX_SPEED_COEF: usize = 35;

/// The external torque of an instance without one, body frame, N m: `-0.0` is the exact
/// identity of IEEE addition (`x + -0.0 == x` for every `x`, `-0.0` included), so adding it
/// leaves every result bitwise as it was without the torque term.
pub const NO_TORQUE: [f64; 3] = [-0.0; 3];

/// Per-instance constants in the form the hot loop uses, derived from [`QuadParams`] and `dt`.
#[derive(Clone, Copy, Debug)]
pub struct Coeffs<T> {
    /// 1 / M, 1/kg.
    pub inv_mass: T,
    /// g, m/s^2.
    pub gravity: T,
    /// Rows `(T, tau_x, tau_y, tau_z)` per unit `s_i`, see [`QuadParams::mixer`].
    pub mix: [[T; 4]; 4],
    /// Inertia diagonal, kg m^2.
    pub inertia: V3<T>,
    /// Inverse inertia diagonal, 1/(kg m^2).
    pub inv_inertia: V3<T>,
    /// Body drag, N s/m.
    pub drag: V3<T>,
    /// Each motor's lag factor over one physics step, `exp(-dt/tau_i)` (0 without lag).
    pub lag: [T; 4],
    /// Each motor's lag factor over half a physics step, `exp(-dt/(2 tau_i))`.
    pub lag_half: [T; 4],
    /// Motor speed limit, rad/s.
    pub max_speed: T,
    /// Ground effect `k R^2 / 16`, m^2 (0 without it).
    pub ground_k: T,
    /// Lowest height the ground effect is evaluated at, `R / 2`, m.
    pub ground_z_min: T,
    /// Rotor drag per unit summed rotor speed, N s/m per rad/s.
    pub rotor_drag: V3<T>,
    /// Thrust-curve factor `f = a0 + a1 |w| + a2 w^2` as `(a0, a1, a2)`, w in rad/s.
    pub curve: [T; 3],
    /// Speed per volt of the voltage cap, rad/s/V (+inf without a cap).
    pub kv: T,
    /// Open-circuit voltage at charge 0 (V), then the rise over each tenth of charge (V).
    pub ocv: [T; OCV_POINTS],
    /// `1 / battery_capacity`, 1/C (0 when the charge never drains).
    pub inv_capacity: T,
    /// Battery internal resistance, ohm.
    pub resistance: T,
    /// Electrical power `(P0, kappa k2)`: W, and W per unit `f w^2` of a rotor.
    pub power: [T; 2],
}

impl Coeffs<f64> {
    /// Derives the coefficients of `p` for physics step `dt` (s).
    pub fn new(p: &QuadParams, dt: f64) -> Self {
        let factor = |h: f64| {
            p.motor_time_constant
                .map(|tau| if tau > 0.0 { (-h / tau).exp() } else { 0.0 })
        };
        let (lag, lag_half) = (factor(dt), factor(0.5 * dt));
        Self {
            inv_mass: 1.0 / p.mass,
            gravity: p.gravity,
            mix: p.mixer(),
            inertia: p.inertia,
            inv_inertia: p.inverse_inertia(),
            drag: p.drag,
            lag,
            lag_half,
            max_speed: p.max_motor_speed,
            ground_k: p.ground_effect * p.rotor_radius * p.rotor_radius / 16.0,
            ground_z_min: 0.5 * p.rotor_radius,
            rotor_drag: p.rotor_drag,
            curve: curve_coefficients(p),
            kv: if p.motor_kv > 0.0 {
                p.motor_kv
            } else {
                f64::INFINITY
            },
            ocv: std::array::from_fn(|k| {
                let v = p.battery_ocv;
                if k == 0 {
                    v[0]
                } else {
                    v[k] - v[k - 1]
                }
            }),
            inv_capacity: if p.battery_capacity > 0.0 {
                1.0 / p.battery_capacity
            } else {
                0.0
            },
            resistance: p.battery_resistance,
            power: [p.power_draw[0], p.power_draw[1] * p.k2],
        }
    }

    /// Flattens to the batch's storage order.
    pub fn to_array(&self) -> [f64; NUM_COEFFS] {
        let mut a = [0.0; NUM_COEFFS];
        a[0] = self.inv_mass;
        a[1] = self.gravity;
        for r in 0..4 {
            a[2 + 4 * r..6 + 4 * r].copy_from_slice(&self.mix[r]);
        }
        a[18..21].copy_from_slice(&self.inertia);
        a[21..24].copy_from_slice(&self.inv_inertia);
        a[24..27].copy_from_slice(&self.drag);
        a[27..31].copy_from_slice(&self.lag);
        a[31..35].copy_from_slice(&self.lag_half);
        a[MAX_SPEED_COEF] = self.max_speed;
        a[36] = self.ground_k;
        a[37] = self.ground_z_min;
        a[38..41].copy_from_slice(&self.rotor_drag);
        a[41..44].copy_from_slice(&self.curve);
        a[44] = self.kv;
        a[45..56].copy_from_slice(&self.ocv);
        a[56] = self.inv_capacity;
        a[57] = self.resistance;
        a[58..60].copy_from_slice(&self.power);
        a
    }
}

impl<T: Real> Coeffs<T> {
    /// Rebuilds from the storage order; `get(k)` returns coefficient `k`.
    #[inline(always)]
    pub fn from_fn(get: impl Fn(usize) -> T) -> Self {
        let m = |r: usize| {
            [
                get(2 + 4 * r),
                get(3 + 4 * r),
                get(4 + 4 * r),
                get(5 + 4 * r),
            ]
        };
        Self {
            inv_mass: get(0),
            gravity: get(1),
            mix: [m(0), m(1), m(2), m(3)],
            inertia: [get(18), get(19), get(20)],
            inv_inertia: [get(21), get(22), get(23)],
            drag: [get(24), get(25), get(26)],
            lag: [get(27), get(28), get(29), get(30)],
            lag_half: [get(31), get(32), get(33), get(34)],
            max_speed: get(MAX_SPEED_COEF),
            ground_k: get(36),
            ground_z_min: get(37),
            rotor_drag: [get(38), get(39), get(40)],
            curve: [get(41), get(42), get(43)],
            kv: get(44),
            ocv: std::array::from_fn(|k| get(45 + k)),
            inv_capacity: get(56),
            resistance: get(57),
            power: [get(58), get(59)],
        }
    }
}

/// Full state of one quadcopter (or one block).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State<T> {
    /// Position of the centre of mass, world frame, m.
    pub p: V3<T>,
    /// Velocity, world frame, m/s.
    pub v: V3<T>,
    /// Attitude `R = [b1 b2 b3]`, body to world, row-major.
    pub r: M3<T>,
    /// Body rates `Omega`, body frame, rad/s.
    pub w: V3<T>,
    /// Signed motor speeds, rad/s.
    pub m: [T; 4],
}

/// `s_i = |w_i| w_i` (paper eqs. 3-10).
#[inline(always)]
pub fn signed_squares<T: Real>(m: [T; 4]) -> [T; 4] {
    [
        m[0].abs() * m[0],
        m[1].abs() * m[1],
        m[2].abs() * m[2],
        m[3].abs() * m[3],
    ]
}

/// `s_i = |w_i| w_i`, with `MOTOR` times each rotor's thrust-curve factor (module docs).
#[inline(always)]
pub fn rotor_squares<T: Real, const MOTOR: bool>(c: &Coeffs<T>, m: [T; 4]) -> [T; 4] {
    let s = signed_squares(m);
    if MOTOR {
        let f = curve_factors(c, m);
        [s[0] * f[0], s[1] * f[1], s[2] * f[2], s[3] * f[3]]
    } else {
        s
    }
}

#[inline(always)]
fn row<T: Real>(r: [T; 4], s: [T; 4]) -> T {
    r[0] * s[0] + r[1] * s[1] + r[2] * s[2] + r[3] * s[3]
}

/// Thrust (N) and body torque (N m) for signed squares `s`.
#[inline(always)]
pub fn thrust_torque<T: Real>(c: &Coeffs<T>, s: [T; 4]) -> (T, V3<T>) {
    (
        row(c.mix[0], s),
        [row(c.mix[1], s), row(c.mix[2], s), row(c.mix[3], s)],
    )
}

/// Ground-effect thrust gain at height `z` (m) of the centre of mass:
/// `1 / (1 - ground_k / z^2) = z^2 / (z^2 - ground_k)` with `z` clamped to `>= ground_z_min`
/// (and below `1e150` m, so that `z^2` stays finite): exactly 1 without ground effect.
#[inline(always)]
pub fn ground_gain<T: Real>(c: &Coeffs<T>, z: T) -> T {
    let z = z.max(c.ground_z_min).min(T::splat(1e150));
    let z2 = z * z;
    z2 / (z2 - c.ground_k)
}

/// Thrust (N) and body torque (N m) `s` of the rotors at height `z` (m): with `AIR`, the
/// thrust and the roll and pitch torques times [`ground_gain`].
#[inline(always)]
pub fn at_height<T: Real, const AIR: bool>(c: &Coeffs<T>, s: (T, V3<T>), z: T) -> (T, V3<T>) {
    let (t, tau) = s;
    if AIR {
        let g = ground_gain(c, z);
        (t * g, [tau[0] * g, tau[1] * g, tau[2]])
    } else {
        (t, tau)
    }
}

/// `sum_i |w_i|`, rad/s: what rotor drag is proportional to.
#[inline(always)]
pub fn speed_sum<T: Real>(m: [T; 4]) -> T {
    m[0].abs() + m[1].abs() + m[2].abs() + m[3].abs()
}

/// Linear acceleration in the world frame, m/s^2 (paper eqs. 47-49 with `F_ext` and, with
/// `AIR`, body drag and rotor drag for rotor speeds summing to `speeds` rad/s).
#[inline(always)]
pub fn linear_acceleration<T: Real, const AIR: bool>(
    c: &Coeffs<T>,
    r: &M3<T>,
    v: V3<T>,
    thrust: T,
    fext: V3<T>,
    speeds: T,
) -> V3<T> {
    let tm = thrust * c.inv_mass;
    let mut f = fext;
    if AIR {
        let vb = matvec_t(r, v);
        let k = [
            c.drag[0] + c.rotor_drag[0] * speeds,
            c.drag[1] + c.rotor_drag[1] * speeds,
            c.drag[2] + c.rotor_drag[2] * speeds,
        ];
        let d = matvec(r, [k[0] * vb[0], k[1] * vb[1], k[2] * vb[2]]);
        f = [f[0] - d[0], f[1] - d[1], f[2] - d[2]];
    }
    [
        tm * r[2] + f[0] * c.inv_mass,
        tm * r[5] + f[1] * c.inv_mass,
        tm * r[8] + f[2] * c.inv_mass - c.gravity,
    ]
}

/// Angular acceleration in the body frame, rad/s^2: `I^-1 (tau - Omega x I Omega)` when `GYRO`
/// (model rigid), `I^-1 tau` otherwise (model seed, paper eqs. 50-52).
#[inline(always)]
pub fn angular_acceleration<T: Real, const GYRO: bool>(
    c: &Coeffs<T>,
    w: V3<T>,
    tau: V3<T>,
) -> V3<T> {
    let t = if GYRO {
        let iw = [
            c.inertia[0] * w[0],
            c.inertia[1] * w[1],
            c.inertia[2] * w[2],
        ];
        let g = cross(w, iw);
        [tau[0] - g[0], tau[1] - g[1], tau[2] - g[2]]
    } else {
        tau
    };
    [
        t[0] * c.inv_inertia[0],
        t[1] * c.inv_inertia[1],
        t[2] * c.inv_inertia[2],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn coeffs() -> (QuadParams, Coeffs<f64>) {
        let p = QuadParams::generic();
        let c = Coeffs::new(&p, 0.002);
        (p, c)
    }

    #[test]
    fn coeffs_round_trip_through_storage() {
        let (_, c) = coeffs();
        let a = c.to_array();
        let d = Coeffs::<f64>::from_fn(|k| a[k]);
        assert_eq!(d.to_array(), a);
    }

    #[test]
    fn equal_motor_lags_give_the_one_lag_factor_of_each_motor() {
        // Four equal entries give the one-lag factors `exp(-dt / tau)` bitwise.
        let (tau, dt) = (0.03, 0.002);
        let p = QuadParams {
            motor_time_constant: [tau; 4],
            ..QuadParams::generic()
        };
        let c = Coeffs::new(&p, dt);
        assert_eq!(c.lag, [(-dt / tau).exp(); 4]);
        assert_eq!(c.lag_half, [(-0.5 * dt / tau).exp(); 4]);
        let p = QuadParams {
            motor_time_constant: [0.0, tau, 0.0, 2.0 * tau],
            ..QuadParams::generic()
        };
        let c = Coeffs::new(&p, dt);
        assert_eq!(
            c.lag,
            [0.0, (-dt / tau).exp(), 0.0, (-dt / (2.0 * tau)).exp()]
        );
    }

    #[test]
    fn hover_speeds_balance_weight_and_torque() {
        let (p, c) = coeffs();
        let (t, tau) = thrust_torque(&c, signed_squares(p.hover_speeds()));
        assert!((t - p.hover_thrust()).abs() < 1e-12);
        assert_eq!(tau, [0.0; 3]);
        let id = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
        let a = linear_acceleration::<f64, false>(&c, &id, [0.0; 3], t, [0.0; 3], 0.0);
        assert!(a.iter().all(|x| x.abs() < 1e-12), "{a:?}");
    }

    /// Pins the sign of each motor's thrust and torque (plus layout, paper eqs. 3-14): a
    /// positive (counter-clockwise) speed on motor i gives these signs of (T, tau_x, tau_y, tau_z).
    #[test]
    fn each_motor_sign_plus_layout() {
        let (_, c) = coeffs();
        let expect: [[f64; 4]; 4] = [
            [1.0, 0.0, -1.0, -1.0], // motor 1 at +l b1: lifts, tips b1 down (tau_y < 0), yaws cw
            [-1.0, -1.0, 0.0, -1.0], // motor 2 at +l b2: pushes along -b3 when ccw (eq. 4, 12)
            [1.0, 0.0, 1.0, -1.0],  // motor 3 at -l b1 (eq. 5, 13)
            [-1.0, 1.0, 0.0, -1.0], // motor 4 at -l b2 (eq. 6, 14)
        ];
        let sign = |x: f64| if x.abs() < 1e-300 { 0.0 } else { x.signum() };
        for (i, e) in expect.iter().enumerate() {
            let mut s = [0.0; 4];
            s[i] = 1.0;
            let (t, tau) = thrust_torque(&c, s);
            let got = [t, tau[0], tau[1], tau[2]].map(sign);
            assert_eq!(&got, e, "motor {}", i + 1);
        }
    }

    #[test]
    fn x_layout_motor_one_front_left() {
        let mut p = QuadParams::generic();
        p.layout = crate::params::Layout::X;
        let c = Coeffs::new(&p, 0.002);
        let (_, tau) = thrust_torque(&c, [1.0, 0.0, 0.0, 0.0]);
        // front-left lift rolls right (about +b1 positive? r = (+,+): tau_x = y f > 0) and
        // pitches nose down (tau_y = -x f < 0).
        assert!(tau[0] > 0.0 && tau[1] < 0.0 && tau[2] < 0.0, "{tau:?}");
    }

    #[test]
    fn gyroscopic_term_only_in_rigid() {
        let (_, c) = coeffs();
        let w = [1.0, 2.0, 3.0];
        let a_seed = angular_acceleration::<f64, false>(&c, w, [0.0; 3]);
        let a_rigid = angular_acceleration::<f64, true>(&c, w, [0.0; 3]);
        assert_eq!(a_seed, [0.0; 3]);
        // Euler: I1 w1' = (I2 - I3) w2 w3
        let e = (c.inertia[1] - c.inertia[2]) * w[1] * w[2] / c.inertia[0];
        assert!((a_rigid[0] - e).abs() < 1e-12);
    }
}
