//! Motor commands, external forces and torques of a [`QuadBatch`]: set, clip to the speed
//! limit, read.

use super::blocks::{at, limit_block};
use super::QuadBatch;
use crate::dynamics::MAX_SPEED_COEF;
use crate::dynamics::NO_TORQUE;
use crate::error::{check_finite, try_vec, Result, SimError};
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

    /// Allocates the torque buffer (all [`NO_TORQUE`]) unless it exists; an error naming
    /// `arg` when it cannot be allocated, with nothing changed.
    pub(crate) fn reserve_torque(&mut self, arg: &'static str) -> Result<()> {
        if self.torque.is_empty() {
            let len = self.force.len();
            self.torque = try_vec(len, NO_TORQUE[0]).map_err(|_| SimError::OutOfMemory {
                arg,
                got: format!("an external torque on {} quadcopters", self.n),
                bytes: (len * std::mem::size_of::<f64>()) as u128,
            })?;
        }
        Ok(())
    }

    /// Holds torque `t` (finite) on instance `i` (in range), body frame, N m, the buffer
    /// reserved unless `t` is zero. Zeros are stored as `-0.0`, which adds exactly nothing.
    pub(crate) fn put_torque(&mut self, i: usize, t: [f64; 3]) {
        if self.torque.is_empty() {
            debug_assert!(t.iter().all(|&v| v == 0.0));
            return;
        }
        for (c, &v) in t.iter().enumerate() {
            self.torque[at(i, c, 3)] = if v == 0.0 { NO_TORQUE[0] } else { v };
        }
    }

    /// Sets the body-frame external torque on instance `i` (N m), held until changed and
    /// added to the rotors' torque on every physics step; zeros remove it.
    pub fn set_external_torque(&mut self, i: usize, t: [f64; 3]) -> Result<()> {
        self.check_env(i)?;
        check_finite("torque", &t)?;
        if t.iter().any(|&v| v != 0.0) {
            self.reserve_torque("torque")?;
        }
        self.put_torque(i, t);
        Ok(())
    }

    /// True once a torque other than zero was set: the torque buffer exists.
    #[cfg(test)]
    pub(crate) fn holds_torque(&self) -> bool {
        !self.torque.is_empty()
    }

    /// External torque on instance `i`, body frame, N m (zeros when none is set).
    pub fn external_torque(&self, i: usize) -> [f64; 3] {
        if self.torque.is_empty() {
            return [0.0; 3];
        }
        // `+ 0.0` turns the stored `-0.0` back into the zero that was set.
        std::array::from_fn(|c| self.torque[at(i, c, 3)] + 0.0)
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
