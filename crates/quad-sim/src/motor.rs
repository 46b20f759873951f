//! The motors and their supply, each effect off by default and applied per physics step:
//!
//! * **thrust curve** (`thrust_curve = (c1, c2)`): each rotor's thrust and reaction-torque
//!   coefficients vary with its speed,
//!   `F_i = k2 f(x_i) |w_i| w_i`, `tau_i = k1 f(x_i) |w_i| w_i`,
//!   `f(x) = (1 + c1 x + c2 x^2) / (1 + c1 + c2)`, `x = |w| / max_motor_speed`,
//!   so `k1` and `k2` keep their meaning at `max_motor_speed`. A quadratic thrust
//!   coefficient is the form Bitcraze's thrust-stand measurement of the Crazyflie 2.0 shows
//!   ("PWM to thrust", crazyflie-firmware `docs/functional-areas/pwm-to-thrust.md`, 2015
//!   table of RPM, thrust, voltage and current); the reaction torque follows the thrust, as
//!   the torque-thrust line of Foerster ("System identification of the Crazyflie 2.0 nano
//!   quadrocopter", ETH Zurich 2015, sec. 3.3) does up to a small offset.
//! * **voltage cap** (`motor_kv`): a DC motor's speed at full duty is proportional to its
//!   supply voltage, `|w| <= min(max_motor_speed, K_v V)` (the back-EMF law of a DC motor
//!   with its winding loss lumped into `K_v`; e.g. Hughes and Drury, *Electric Motors and
//!   Drives*, 4th ed. 2013, ch. 3), at the battery's terminal voltage `V`; commands above the
//!   cap are lowered to it before the motor lag.
//! * **battery** (`battery_capacity`, `battery_resistance`, `battery_ocv`, `power_draw`): a
//!   Thevenin cell of one internal resistance (Tremblay and Dessaint, "Experimental
//!   validation of a battery dynamic model for EV applications", World Electric Vehicle
//!   Journal 3, 2009, without their polarisation term):
//!   `V = V_oc(q) - I R`, the open-circuit voltage `V_oc` linear between the 11 values
//!   `battery_ocv` at states of charge `q = 0, 0.1, ..., 1`. The load is the electrical
//!   power `P = P0 + kappa sum_i F_i`, with `F_i = k2 f(x_i) w_i^2` the thrust of a nominal
//!   rotor at speed `w_i` (linear in thrust, as Bitcraze's table measures), drawn at
//!   constant power: `I = P / V`, so `V = (V_oc + sqrt(V_oc^2 - 4 R P)) / 2` (the root under
//!   `V_oc^2 < 4 R P`, a load past the cell's peak power, is clamped to 0). The charge
//!   drains as `dq/dt = -I / C`, clamped at 0.
//!
//! Per physics step the kernel evaluates the supply once, at the motor speeds and charge the
//! step starts from: the terminal voltage caps the command, and the charge moves by
//! `-I dt / C` (explicit Euler, exact for a constant current).

use crate::dynamics::Coeffs;
use crate::error::{Result, SimError};
use crate::lanes::Real;
use crate::params::{self, QuadParams};

/// States of charge at which `battery_ocv` gives the open-circuit voltage: `0, 0.1, ..., 1`.
pub const OCV_POINTS: usize = 11;

/// Open-circuit voltage of the Crazyflie 2.x's 1S 250 mAh LiPo at states of charge
/// `0, 0.1, ..., 1`, V: the `bat671723HS25C` table of crazyflie-firmware
/// (`src/hal/src/pm_stm32f4.c`, 0-90%), and 4.2 V, a LiPo cell's full charge, at 100%.
pub const CRAZYFLIE_OCV: [f64; OCV_POINTS] = [
    3.00, 3.78, 3.83, 3.87, 3.89, 3.92, 3.96, 4.00, 4.04, 4.10, 4.20,
];

/// Crazyflie 2.x battery charge, C: 250 mAh.
pub const CRAZYFLIE_CAPACITY: f64 = 0.250 * 3600.0;

/// Crazyflie thrust-curve shape `(c1, c2)`: the least-squares fit of
/// `k2 (1 + c1 x + c2 x^2)` to the thrust per rotor over speed squared of the 15 rows
/// with the rotors turning in Bitcraze's 2015 table (`x` = RPM / 21,702; docs/conventions.md
/// gives the fit's residuals).
pub const CRAZYFLIE_THRUST_CURVE: [f64; 2] = [0.8524, -0.3892];

/// Crazyflie electrical power `(P0, kappa)`: the straight-line fit of voltage times current
/// against total thrust in Bitcraze's 2015 table: W with the rotors at rest, W per N of
/// thrust.
pub const CRAZYFLIE_POWER_DRAW: [f64; 2] = [1.07, 23.96];

/// Crazyflie supply resistance, ohm: the slope of voltage against current in Bitcraze's 2015
/// table. That rig ran on a bench supply, so this is its leads' resistance, which stands in
/// for the cell's (no published figure for the 250 mAh cell).
pub const CRAZYFLIE_RESISTANCE: f64 = 0.163;

/// Full-charge open-circuit voltage the Crazyflie's `max_motor_speed` is taken to be reached
/// at, V, for its `motor_kv = max_motor_speed / 4.2 V`.
pub const CRAZYFLIE_FULL_VOLTAGE: f64 = 4.2;

/// Thrust-curve factor `f(x) = (1 + c1 x + c2 x^2) / (1 + c1 + c2)` at speed magnitude `w`
/// (rad/s) of a rotor whose curve is `curve` and speed limit `max_speed` (module docs).
pub fn curve_factor(curve: [f64; 2], max_speed: f64, w: f64) -> f64 {
    let [c1, c2] = curve;
    let x = w.abs() / max_speed;
    (1.0 + c1 * x + c2 * x * x) / (1.0 + c1 + c2)
}

/// The curve's factor as `(a0, a1, a2)` with `f = a0 + a1 |w| + a2 w^2`, `w` in rad/s:
/// `(1, 0, 0)` exactly without a curve.
pub fn curve_coefficients(p: &QuadParams) -> [f64; 3] {
    let [c1, c2] = p.thrust_curve;
    let norm = 1.0 + c1 + c2;
    let w = p.max_motor_speed;
    [1.0 / norm, c1 / (norm * w), c2 / (norm * w * w)]
}

/// Open-circuit voltage at state of charge `q` (clamped to `[0, 1]`), V: `ocv` linear between
/// its points (module docs).
pub fn open_circuit_voltage(ocv: &[f64; OCV_POINTS], q: f64) -> f64 {
    let s = q.clamp(0.0, 1.0) * (OCV_POINTS - 1) as f64;
    let k = (s.floor() as usize).min(OCV_POINTS - 2);
    ocv[k] + (ocv[k + 1] - ocv[k]) * (s - k as f64)
}

/// Terminal voltage of a cell of open-circuit voltage `v_oc` (V) and internal resistance
/// `r` (ohm) delivering power `power` (W): `(V_oc + sqrt(V_oc^2 - 4 R P)) / 2`, the root
/// clamped to 0 past the cell's peak power (module docs). The current is `power / V`.
#[inline(always)]
pub fn terminal_voltage<T: Real>(v_oc: T, r: T, power: T) -> T {
    let disc = (v_oc * v_oc - T::splat(4.0) * r * power).max(T::splat(0.0));
    T::splat(0.5) * (v_oc + disc.sqrt())
}

/// `f_i = a0 + a1 |w_i| + a2 w_i^2`, each rotor's thrust-curve factor (module docs).
#[inline(always)]
pub fn curve_factors<T: Real>(c: &Coeffs<T>, m: [T; 4]) -> [T; 4] {
    let [a0, a1, a2] = c.curve;
    m.map(|w| {
        let a = w.abs();
        a0 + a * (a1 + a2 * a)
    })
}

/// Open-circuit voltage at charge `q` from the kernel's form of `battery_ocv`: its first
/// point plus each segment's rise times the share of it below `q`, which has no table
/// lookup and so vectorises.
#[inline(always)]
fn ocv_lanes<T: Real>(c: &Coeffs<T>, q: T) -> T {
    let s = q * T::splat((OCV_POINTS - 1) as f64);
    let (zero, one) = (T::splat(0.0), T::splat(1.0));
    let mut v = c.ocv[0];
    for k in 1..OCV_POINTS {
        let share = (s - T::splat((k - 1) as f64)).max(zero).min(one);
        v = v + c.ocv[k] * share;
    }
    v
}

/// Electrical power drawn with the rotors at speeds `m` (rad/s), W: `P0 + kappa sum_i F_i`.
#[inline(always)]
fn electrical_power<T: Real>(c: &Coeffs<T>, m: [T; 4]) -> T {
    let f = curve_factors(c, m);
    let t = f[0] * m[0] * m[0] + f[1] * m[1] * m[1] + f[2] * m[2] * m[2] + f[3] * m[3] * m[3];
    c.power[0] + c.power[1] * t
}

/// One physics step of the supply, at the step's start: the terminal voltage under the load
/// of rotors at speeds `m` and charge `q`, the command `cmd` capped to `K_v V`, and the
/// charge after `dt` s. Returns `(capped command, new charge, terminal voltage, current)`.
#[inline(always)]
pub fn supply<T: Real>(c: &Coeffs<T>, m: [T; 4], q: T, cmd: [T; 4], dt: T) -> ([T; 4], T, T, T) {
    let power = electrical_power(c, m);
    let v = terminal_voltage(ocv_lanes(c, q), c.resistance, power);
    let current = power / v;
    // `kv` is +inf without a cap, so the cap is then `max_speed`, which the command is in.
    let cap = (c.kv * v).min(c.max_speed);
    let neg = -cap;
    let cmd = cmd.map(|w| w.max(neg).min(cap));
    let q = (q - current * dt * c.inv_capacity).max(T::splat(0.0));
    (cmd, q, v, current)
}

/// Checks the motor and battery fields of `p`; the error names the first bad one.
pub fn check(p: &QuadParams) -> Result<()> {
    let non_negative = |field, v| params::non_negative(field, v, "a finite value >= 0 (0 = off)");
    let [c1, c2] = p.thrust_curve;
    // Thrust x^2 f(x) rises on (0, 1] iff 2 + 3 c1 x + 4 c2 x^2 > 0 there: at both ends and,
    // when the parabola opens upward, at its vertex.
    let q = |x: f64| 2.0 + 3.0 * c1 * x + 4.0 * c2 * x * x;
    let vertex = if c2 > 0.0 {
        -3.0 * c1 / (8.0 * c2)
    } else {
        -1.0
    };
    let rising = q(1.0) > 0.0 && (!(0.0..=1.0).contains(&vertex) || q(vertex) > 0.0);
    if !(c1.is_finite() && c2.is_finite() && rising) {
        return Err(SimError::InvalidParam {
            field: "thrust_curve",
            expected: "(c1, c2) whose thrust k2 (1 + c1 x + c2 x^2) x^2 rises with \
                       x = |w| / max_motor_speed up to 1 (2 + 3 c1 x + 4 c2 x^2 > 0 on [0, 1]); \
                       (0, 0) = constant coefficients",
            got: format!("{:?}", p.thrust_curve),
        });
    }
    non_negative("motor_kv", p.motor_kv)?;
    non_negative("battery_capacity", p.battery_capacity)?;
    non_negative("battery_resistance", p.battery_resistance)?;
    non_negative("power_draw[0]", p.power_draw[0])?;
    non_negative("power_draw[1]", p.power_draw[1])?;
    const OCV: [&str; OCV_POINTS] = [
        "battery_ocv[0]",
        "battery_ocv[1]",
        "battery_ocv[2]",
        "battery_ocv[3]",
        "battery_ocv[4]",
        "battery_ocv[5]",
        "battery_ocv[6]",
        "battery_ocv[7]",
        "battery_ocv[8]",
        "battery_ocv[9]",
        "battery_ocv[10]",
    ];
    for k in 0..OCV_POINTS {
        let v = p.battery_ocv[k];
        let prev = if k == 0 { 0.0 } else { p.battery_ocv[k - 1] };
        if !(v.is_finite() && v > 0.0 && v >= prev) {
            return Err(SimError::InvalidParam {
                field: OCV[k],
                expected: "11 finite open-circuit voltages > 0 V at states of charge \
                           0, 0.1, ..., 1, non-decreasing",
                got: format!("{v} (after {prev})"),
            });
        }
    }
    let full = p.motor_kv * p.battery_ocv[OCV_POINTS - 1];
    if p.motor_kv > 0.0 && full <= p.hover_speed() {
        return Err(SimError::InvalidParam {
            field: "motor_kv",
            expected: "a speed per volt that reaches the hover speed on a full battery \
                       (motor_kv * battery_ocv[10] > hover speed), or 0 for no voltage cap",
            got: format!(
                "{} rad/s/V: {full} rad/s at {} V against a hover speed of {} rad/s; \
                 raise motor_kv",
                p.motor_kv,
                p.battery_ocv[OCV_POINTS - 1],
                p.hover_speed()
            ),
        });
    }
    Ok(())
}

/// Motor speed magnitude at which four nominal rotors with the thrust curve carry the
/// weight, rad/s: the root of `4 k2 f(x) x^2 max_motor_speed^2 = M g` in `x` on `[0, 1]`
/// by bisection (the thrust rises there, [`check`]); above 1 (an airframe that cannot
/// hover) the curve-free `sqrt(M g / (4 k2))`.
pub fn hover_speed_with_curve(p: &QuadParams) -> f64 {
    let w = p.max_motor_speed;
    let need = p.mass * p.gravity / (4.0 * p.k2 * w * w);
    let thrust = |x: f64| curve_factor(p.thrust_curve, 1.0, x) * x * x;
    if need >= 1.0 || need.is_nan() {
        return (p.mass * p.gravity / (4.0 * p.k2)).sqrt();
    }
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    loop {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if thrust(mid) < need {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi * w
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn open_circuit_voltage_interpolates_the_table() {
        let ocv = CRAZYFLIE_OCV;
        for (k, v) in ocv.iter().enumerate() {
            let q = k as f64 / 10.0;
            assert!((open_circuit_voltage(&ocv, q) - v).abs() < 1e-12, "{q}");
        }
        assert!((open_circuit_voltage(&ocv, 0.95) - 4.15).abs() < 1e-12);
        assert_eq!(open_circuit_voltage(&ocv, 2.0), 4.2);
        assert_eq!(open_circuit_voltage(&ocv, -1.0), 3.0);
    }

    #[test]
    fn kernel_ocv_matches_the_lookup() {
        let p = QuadParams::crazyflie_full();
        let c = Coeffs::new(&p, 0.002);
        for i in 0..=1000 {
            let q = i as f64 / 1000.0;
            let want = open_circuit_voltage(&p.battery_ocv, q);
            assert!((ocv_lanes(&c, q) - want).abs() < 1e-12, "{q}");
        }
    }

    #[test]
    fn the_crazyflie_curve_fits_bitcraze_thrust_table() {
        // Bitcraze 2015: (average RPM, total thrust in g) of the rows with the rotors turning.
        const ROWS: [(f64, f64); 15] = [
            (4485.0, 1.6),
            (7570.0, 4.8),
            (9374.0, 7.9),
            (10885.0, 10.9),
            (12277.0, 13.9),
            (13522.0, 17.3),
            (14691.0, 21.0),
            (15924.0, 24.4),
            (17174.0, 28.6),
            (18179.0, 32.8),
            (19397.0, 37.3),
            (20539.0, 41.7),
            (21692.0, 46.0),
            (22598.0, 51.9),
            (23882.0, 57.9),
        ];
        // The shape, not the level (the table's rotors are weaker than Foerster's k2): the
        // coefficient over its value at the 21,692 RPM row.
        let k = |(rpm, g): (f64, f64)| g / (rpm * rpm);
        let f = |rpm: f64| curve_factor(CRAZYFLIE_THRUST_CURVE, 21_702.0, rpm);
        let (k_ref, f_ref) = (k(ROWS[12]), f(ROWS[12].0));
        for row in ROWS {
            let (measured, model) = (k(row) / k_ref, f(row.0) / f_ref);
            assert!(
                (model / measured - 1.0).abs() < 0.05,
                "{row:?}: {model} vs {measured}"
            );
        }
    }

    #[test]
    fn sag_at_a_known_current() {
        // V = V_oc - I R at I = P / V.
        let (v_oc, r, power) = (3.9, 0.163, 7.5);
        let v = terminal_voltage(v_oc, r, power);
        let i = power / v;
        assert!((v - (v_oc - i * r)).abs() < 1e-14, "{v}");
        assert_eq!(terminal_voltage(v_oc, 0.0, power), v_oc);
        // Past peak power the root clamps: V = V_oc / 2.
        assert_eq!(terminal_voltage(v_oc, r, 1e3), 0.5 * v_oc);
    }

    #[test]
    fn bad_values_name_the_field() {
        let bad = |f: &dyn Fn(&mut QuadParams)| {
            let mut p = QuadParams::crazyflie_full();
            f(&mut p);
            p.validate().unwrap_err().to_string()
        };
        assert!(bad(&|p| p.thrust_curve = [-1.0, 0.0]).starts_with("thrust_curve:"));
        assert!(bad(&|p| p.thrust_curve = [f64::NAN, 0.0]).starts_with("thrust_curve:"));
        assert!(bad(&|p| p.motor_kv = -1.0).starts_with("motor_kv:"));
        assert!(bad(&|p| p.motor_kv = 1.0).starts_with("motor_kv: expected a speed per volt"));
        assert!(bad(&|p| p.battery_capacity = f64::INFINITY).starts_with("battery_capacity:"));
        assert!(bad(&|p| p.battery_resistance = -0.1).starts_with("battery_resistance:"));
        assert!(bad(&|p| p.battery_ocv[4] = 3.0).starts_with("battery_ocv[4]:"));
        assert!(bad(&|p| p.battery_ocv[0] = 0.0).starts_with("battery_ocv[0]:"));
        assert!(bad(&|p| p.power_draw[1] = -1.0).starts_with("power_draw[1]:"));
        // A curve that dips and rises again but whose thrust still rises is accepted.
        let mut p = QuadParams::crazyflie();
        p.thrust_curve = [-1.0, 1.0];
        p.validate().unwrap();
    }
}
