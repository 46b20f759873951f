//! Checks of a parameter set: each field in range, and an airframe that can hover.

use super::{QuadParams, MAX_MOTOR_SCALE};
use crate::error::{Result, SimError};
use crate::motor;

/// `Ok` when `v` is finite and `>= 0`, else the error for `field` with the `expected` text.
pub(crate) fn non_negative(field: &'static str, v: f64, expected: &'static str) -> Result<()> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(SimError::InvalidParam {
            field,
            expected,
            got: format!("{v}"),
        })
    }
}

impl QuadParams {
    /// Checks every field; the error names the first bad one.
    pub fn validate(&self) -> Result<()> {
        fn positive(field: &'static str, v: f64) -> Result<()> {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(SimError::InvalidParam {
                    field,
                    expected: "a finite value > 0",
                    got: format!("{v}"),
                })
            }
        }
        let non_negative = |field, v| non_negative(field, v, "a finite value >= 0");
        positive("mass", self.mass)?;
        for (i, &v) in self.inertia.iter().enumerate() {
            positive(["inertia[0]", "inertia[1]", "inertia[2]"][i], v)?;
        }
        positive("arm_length", self.arm_length)?;
        positive("k1", self.k1)?;
        positive("k2", self.k2)?;
        positive("gravity", self.gravity)?;
        positive("max_motor_speed", self.max_motor_speed)?;
        check_motor_time_constant(&self.motor_time_constant)?;
        for (i, &v) in self.drag.iter().enumerate() {
            non_negative(["drag[0]", "drag[1]", "drag[2]"][i], v)?;
        }
        for (i, &v) in self.rotor_drag.iter().enumerate() {
            non_negative(["rotor_drag[0]", "rotor_drag[1]", "rotor_drag[2]"][i], v)?;
        }
        positive("rotor_radius", self.rotor_radius)?;
        check_motor_scale(&self.motor_scale)?;
        motor::check(self)?;
        // k = 4 would make the clamped gain infinite at z = R / 2.
        if !(self.ground_effect.is_finite() && (0.0..=2.0).contains(&self.ground_effect)) {
            return Err(SimError::InvalidParam {
                field: "ground_effect",
                expected: "a value in [0, 2] (1 = Cheeseman-Bennett, 0 = off)",
                got: format!("{}", self.ground_effect),
            });
        }
        let [a, b, c] = self.inertia;
        if a + b < c || b + c < a || a + c < b {
            return Err(SimError::InvalidParam {
                field: "inertia",
                expected:
                    "principal moments satisfying the triangle inequality (I11 + I22 >= I33, ...)",
                got: format!("{:?}", self.inertia),
            });
        }
        self.check_can_hover()
    }

    /// Checks that the motors can carry the weight (thrust-to-weight above 1): below it the
    /// hover speed exceeds `max_motor_speed`, so a hovering start state is out of range and
    /// no action holds altitude.
    pub fn check_can_hover(&self) -> Result<()> {
        let twr = self.thrust_to_weight();
        if twr > 1.0 {
            return Ok(());
        }
        Err(SimError::InvalidParam {
            field: "params",
            expected: "an airframe that can hover: thrust-to-weight \
                       4 k2 max_motor_speed^2 / (mass gravity) above 1",
            got: format!(
                "thrust-to-weight {twr:.3} (mass {} kg, k2 {:e} N s^2, max_motor_speed {} rad/s); \
                 lower mass or raise k2 or max_motor_speed",
                self.mass, self.k2, self.max_motor_speed
            ),
        })
    }
}

/// Checks a `motor_scale` (the airframe field or the env key of that name): four finite
/// values in `(0, MAX_MOTOR_SCALE]`.
pub fn check_motor_scale(scale: &[f64; 4]) -> Result<()> {
    const NAMES: [&str; 4] = [
        "motor_scale[0]",
        "motor_scale[1]",
        "motor_scale[2]",
        "motor_scale[3]",
    ];
    for (field, &v) in NAMES.into_iter().zip(scale) {
        if !(v.is_finite() && v > 0.0 && v <= MAX_MOTOR_SCALE) {
            return Err(SimError::InvalidParam {
                field,
                expected: "a thrust and torque multiplier in (0, 2] (1 = nominal rotor)",
                got: format!("{v}"),
            });
        }
    }
    Ok(())
}

/// Checks a `motor_time_constant` (the airframe field or the env key of that name): four
/// finite values `>= 0`, s. The error names the key alone when all four are equal (the
/// scalar form), else the first bad entry, e.g. `motor_time_constant[2]`.
pub fn check_motor_time_constant(tau: &[f64; 4]) -> Result<()> {
    const NAMES: [&str; 4] = [
        "motor_time_constant[0]",
        "motor_time_constant[1]",
        "motor_time_constant[2]",
        "motor_time_constant[3]",
    ];
    // Bits, so that four NaNs also count as one scalar.
    let scalar = tau.iter().all(|v| v.to_bits() == tau[0].to_bits());
    for (field, &v) in NAMES.into_iter().zip(tau) {
        let field = if scalar { "motor_time_constant" } else { field };
        non_negative(field, v, "a finite value >= 0")?;
    }
    Ok(())
}
