//! `GivenStart`: parts of the start state a reset is given instead of drawing them
//! ([`super::VecEnvCore::reset_from`]), and their checks.

use crate::batch::check_rotation;
use crate::dynamics::State;
use crate::error::{check_finite, Result, SimError};

/// Parts of the start state of the instances a reset starts, each `None` (drawn as usual) or
/// one row per instance reset, in index order, row-major: position (world, m, 3 values),
/// velocity (world, m/s, 3), rotation (body to world, row-major, 9), body rates (body frame,
/// rad/s, 3), motor speeds (signed, rad/s, 4; the command held until the first step).
#[derive(Debug, Clone, Copy, Default)]
pub struct GivenStart<'a> {
    /// Position, world frame, m.
    pub position: Option<&'a [f64]>,
    /// Velocity, world frame, m/s.
    pub velocity: Option<&'a [f64]>,
    /// Attitude `R` (body to world), row-major.
    pub rotation: Option<&'a [f64]>,
    /// Body rates, body frame, rad/s.
    pub body_rates: Option<&'a [f64]>,
    /// Signed motor speeds, rad/s.
    pub motor_speeds: Option<&'a [f64]>,
}

impl GivenStart<'_> {
    /// Each part with its name (as in `get_state`) and its row length.
    fn parts(&self) -> [(&'static str, Option<&[f64]>, usize); 5] {
        [
            ("state['position']", self.position, 3),
            ("state['velocity']", self.velocity, 3),
            ("state['rotation']", self.rotation, 9),
            ("state['body_rates']", self.body_rates, 3),
            ("state['motor_speeds']", self.motor_speeds, 4),
        ]
    }

    /// Checks that each given part has a row of finite values for each instance of `ids`
    /// (those reset) and that every rotation row is in SO(3); the error names the part (and
    /// the instance of a bad rotation).
    pub(super) fn check(&self, ids: &[usize]) -> Result<()> {
        let k = ids.len();
        for (arg, part, dim) in self.parts() {
            let Some(v) = part else { continue };
            if v.len() != k * dim {
                return Err(SimError::Shape {
                    arg,
                    expected: format!("{k} rows of {dim} values, one per instance reset"),
                    got: format!("{} values", v.len()),
                });
            }
            check_finite(arg, v)?;
        }
        if let Some(r) = self.rotation {
            for (row, m) in r.chunks_exact(9).enumerate() {
                let m: &[f64; 9] = m.try_into().expect("rows of 9");
                check_rotation("state['rotation']", m, ids[row])?;
            }
        }
        Ok(())
    }

    /// Overwrites the given parts of `s` with their row `k`.
    pub(super) fn apply(&self, k: usize, s: &mut State<f64>) {
        fn put<const D: usize>(part: Option<&[f64]>, k: usize, dst: &mut [f64; D]) {
            if let Some(v) = part {
                dst.copy_from_slice(&v[k * D..(k + 1) * D]);
            }
        }
        put(self.position, k, &mut s.p);
        put(self.velocity, k, &mut s.v);
        put(self.rotation, k, &mut s.r);
        put(self.body_rates, k, &mut s.w);
        put(self.motor_speeds, k, &mut s.m);
    }
}
