//! The named airframes: a generic quadcopter and the Crazyflie with its published effects.

use super::{Layout, QuadParams, CRAZYFLIE_ROTOR_RADIUS, RPM};
use crate::error::{Result, SimError};
use crate::motor;

impl QuadParams {
    /// A generic 1 kg quadcopter with 0.23 m arms in the paper's plus layout: hover at about
    /// 700 rad/s, thrust-to-weight about 2.9; 10-inch propellers (0.127 m radius).
    pub fn generic() -> Self {
        Self {
            mass: 1.0,
            inertia: [0.0082, 0.0082, 0.0148],
            arm_length: 0.23,
            k1: 1.2e-7,
            k2: 5.0e-6,
            gravity: 9.81,
            max_motor_speed: 1200.0,
            motor_time_constant: [0.0; 4],
            drag: [0.0; 3],
            layout: Layout::Plus,
            ground_effect: 0.0,
            rotor_radius: 0.127,
            rotor_drag: [0.0; 3],
            motor_scale: [1.0; 4],
            thrust_curve: [0.0; 2],
            motor_kv: 0.0,
            battery_capacity: 0.0,
            battery_resistance: 0.0,
            // A 4S LiPo (four Crazyflie cells), inert while the cap and capacity are 0.
            battery_ocv: motor::CRAZYFLIE_OCV.map(|v| 4.0 * v),
            power_draw: [0.0; 2],
        }
    }

    /// The Bitcraze Crazyflie 2.x as published by its community (Foerster 2015; Landry 2015):
    /// m = 0.027 kg, I = diag(1.4e-5, 1.4e-5, 2.17e-5) kg m^2, l = 0.0397 m,
    /// kf = 3.16e-10 N/RPM^2, km = 7.94e-12 N m/RPM^2 (converted to rad/s), X layout,
    /// 21,702 RPM top speed.
    pub fn crazyflie() -> Self {
        let per_rpm2 = 1.0 / (RPM * RPM);
        Self {
            mass: 0.027,
            inertia: [1.4e-5, 1.4e-5, 2.17e-5],
            arm_length: 0.0397,
            k1: 7.94e-12 * per_rpm2,
            k2: 3.16e-10 * per_rpm2,
            gravity: 9.81,
            max_motor_speed: 21_702.0 * RPM,
            motor_time_constant: [0.0; 4],
            drag: [0.0; 3],
            layout: Layout::X,
            ground_effect: 0.0,
            rotor_radius: CRAZYFLIE_ROTOR_RADIUS,
            rotor_drag: [0.0; 3],
            motor_scale: [1.0; 4],
            thrust_curve: [0.0; 2],
            motor_kv: 0.0,
            battery_capacity: 0.0,
            battery_resistance: motor::CRAZYFLIE_RESISTANCE,
            battery_ocv: motor::CRAZYFLIE_OCV,
            power_draw: motor::CRAZYFLIE_POWER_DRAW,
        }
    }

    /// [`QuadParams::crazyflie`] with its published aerodynamic effects on: the
    /// Cheeseman-Bennett ground effect (`k = 1`) over its [`CRAZYFLIE_ROTOR_RADIUS`] rotors,
    /// and the rotor drag Foerster identified in flight ("System identification of the
    /// Crazyflie 2.0 nano quadrocopter", ETH Zurich 2015, sec. 3.4: `K_aero =
    /// diag(-9.1785e-7, -9.1785e-7, -10.311e-7)` kg/rad times `sum_i w_i` times the body
    /// velocity; the `drag_coeff_xy`/`drag_coeff_z` of gym-pybullet-drones' `cf2x` model).
    pub fn crazyflie_aero() -> Self {
        Self {
            ground_effect: 1.0,
            rotor_drag: [9.1785e-7, 9.1785e-7, 10.311e-7],
            ..Self::crazyflie()
        }
    }

    /// [`QuadParams::crazyflie_aero`] with its motors and battery modelled too (`motor.rs`
    /// gives the sources): Bitcraze's measured thrust curve, a voltage cap that reaches
    /// `max_motor_speed` at the full 4.2 V, and the 250 mAh cell with its measured power
    /// draw and supply resistance (the last two are the [`QuadParams::crazyflie`] values,
    /// inert there).
    pub fn crazyflie_full() -> Self {
        let base = Self::crazyflie_aero();
        Self {
            thrust_curve: motor::CRAZYFLIE_THRUST_CURVE,
            motor_kv: base.max_motor_speed / motor::CRAZYFLIE_FULL_VOLTAGE,
            battery_capacity: motor::CRAZYFLIE_CAPACITY,
            ..base
        }
    }

    /// Names accepted by [`QuadParams::preset`].
    pub const PRESETS: &'static [&'static str] =
        &["generic", "crazyflie", "crazyflie_aero", "crazyflie_full"];

    /// A preset by name (`"generic"`, `"crazyflie"`, `"crazyflie_aero"` or
    /// `"crazyflie_full"`).
    pub fn preset(name: &str) -> Result<Self> {
        match name {
            "generic" => Ok(Self::generic()),
            "crazyflie" | "cf2" => Ok(Self::crazyflie()),
            "crazyflie_aero" => Ok(Self::crazyflie_aero()),
            "crazyflie_full" => Ok(Self::crazyflie_full()),
            _ => Err(SimError::UnknownName {
                arg: "preset",
                expected: "'generic', 'crazyflie', 'crazyflie_aero', 'crazyflie_full'",
                got: name.to_owned(),
            }),
        }
    }
}
