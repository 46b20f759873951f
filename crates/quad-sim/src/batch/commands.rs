//! Motor commands and external forces of a [`QuadBatch`]: set, clip to the speed limit, read.

use super::blocks::{at, limit_block};
use super::QuadBatch;
use crate::dynamics::MAX_SPEED_COEF;
use crate::error::{check_finite, Result, SimError};
use crate::lanes::LANES;

impl QuadBatch {
    pub(super) fn put_cmd(&mut self, i: usize, w: [f64; 4]) {
        // Padding lanes have the speed limit too.
        let lim = self.coef[self.coef_at(i, MAX_SPEED_COEF)];
        for (c, v) in w.iter().enumerate() {
            self.cmd[at(i, c, 4)] = v.clamp(-lim, lim);
        }
    }

    pub(super) fn put_force(&mut self, i: usize, f: [f64; 3]) {
        // Bits, not `!= 0.0`: a force of -0.0 is kept as it is.
        self.any_force |= f.iter().any(|v| v.to_bits() != 0);
        for (c, v) in f.iter().enumerate() {
            self.force[at(i, c, 3)] = *v;
        }
    }

    /// Sets the motor command of instance `i` (signed rad/s, clipped to the speed limit).
    /// Non-finite commands are rejected.
    pub fn set_command(&mut self, i: usize, w: [f64; 4]) -> Result<()> {
        self.check_env(i)?;
        check_finite("motor_speeds", &w)?;
        self.put_cmd(i, w);
        Ok(())
    }

    /// Sets all motor commands from row-major `(n, 4)` signed rad/s (clipped to the limit).
    pub fn set_commands(&mut self, w: &[f64]) -> Result<()> {
        self.check_commands(w)?;
        put_commands(&mut self.cmd, w, &self.coef, self.shared, 0);
        Ok(())
    }

    pub(super) fn check_commands(&self, w: &[f64]) -> Result<()> {
        if w.len() != self.n * 4 {
            return Err(SimError::Shape {
                arg: "motor_speeds",
                expected: format!("(n, 4) = ({}, 4)", self.n),
                got: format!("{} values", w.len()),
            });
        }
        check_finite("motor_speeds", w)
    }

    /// Motor command of instance `i` after clipping, rad/s.
    pub fn command(&self, i: usize) -> [f64; 4] {
        std::array::from_fn(|c| self.cmd[at(i, c, 4)])
    }

    /// Sets the world-frame external force on instance `i` (N), held until changed.
    pub fn set_external_force(&mut self, i: usize, f: [f64; 3]) -> Result<()> {
        self.check_env(i)?;
        check_finite("force", &f)?;
        self.put_force(i, f);
        Ok(())
    }

    /// External force on instance `i`, world frame, N.
    pub fn external_force(&self, i: usize) -> [f64; 3] {
        std::array::from_fn(|c| self.force[at(i, c, 3)])
    }
}

/// Writes command rows `w` (`(m, 4)`, rad/s, checked) into the lane blocks `cmd` starting
/// at block `b0`, each clipped to its instance's speed limit. Block by block (see `read`).
pub(super) fn put_commands(cmd: &mut [f64], w: &[f64], coef: &[f64], shared: bool, b0: usize) {
    for (b, (cmd, rows)) in cmd
        .chunks_exact_mut(4 * LANES)
        .zip(w.chunks(4 * LANES))
        .enumerate()
    {
        let lim = limit_block(coef, shared, b0 + b);
        for (l, row) in rows.chunks_exact(4).enumerate() {
            for (c, v) in row.iter().enumerate() {
                cmd[c * LANES + l] = v.clamp(-lim[l], lim[l]);
            }
        }
    }
}
