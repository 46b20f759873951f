//! The external-force and external-torque hooks of the core: a world-frame force per
//! instance, set from outside (a push, a tether, a payload swinging) and applied on every
//! physics step, added to the wind force, until it is set again; and a body-frame torque
//! (an off-centre payload, a damaged propeller's imbalance), added to the rotors' torque on
//! every physics step, held the same way. Resets leave both as they are.
//!
//! The torque lives in the batches alone (no wind adds to it, so nothing is rewritten per
//! step), and only once one other than zero is set.

use super::group::GROUP;
use super::VecEnvCore;
use crate::error::{Finite, Result};

impl VecEnvCore {
    /// Sets the external force on every instance, `(n, 3)` row-major, world frame, N: held
    /// on every physics step of the following env steps, across resets, until set again
    /// (zeros remove it). Checked (length, finite values) before anything changes.
    pub fn set_external_force(&mut self, forces: &[f64]) -> Result<()> {
        let n = self.num_envs();
        Self::check_len("forces", forces, n * 3, format!("(num_envs, 3) = ({n}, 3)"))?;
        let forces = Finite::check("forces", forces)?.values();
        let on = forces.iter().any(|&f| f != 0.0);
        if self.ext_force.is_empty() && !on {
            return Ok(());
        }
        if self.ext_force.is_empty() {
            self.ext_force = crate::error::try_vec(n, [0.0; 3]).map_err(|_| {
                crate::error::SimError::OutOfMemory {
                    arg: "forces",
                    got: format!("{n} instances"),
                    bytes: (n * std::mem::size_of::<[f64; 3]>()) as u128,
                }
            })?;
        }
        for (e, f) in self.ext_force.iter_mut().zip(forces.chunks_exact(3)) {
            *e = [f[0], f[1], f[2]];
        }
        self.ext_on = on;
        // Into the batches at once, so that zeros clear a force there too; with wind each
        // step writes the sum anyway.
        if !self.wind.enabled() {
            for (b, batch) in self.batches.iter_mut().enumerate() {
                for j in 0..batch.len() {
                    batch.set_external_force(j, self.ext_force[b * GROUP + j])?;
                }
            }
        }
        Ok(())
    }

    /// Sets the external torque on every instance, `(n, 3)` row-major, body frame, N m:
    /// added to the rotors' torque on every physics step of the following env steps, under
    /// either rotational model, across resets, until set again (zeros remove it). Checked
    /// (length, finite values) and its storage allocated before anything changes.
    pub fn set_external_torque(&mut self, torques: &[f64]) -> Result<()> {
        let n = self.num_envs();
        Self::check_len(
            "torques",
            torques,
            n * 3,
            format!("(num_envs, 3) = ({n}, 3)"),
        )?;
        let torques = Finite::check("torques", torques)?.values();
        if torques.iter().any(|&t| t != 0.0) {
            // Every batch first: a buffer of `-0.0` acts like none, so a failure midway
            // changes nothing that can be seen.
            for batch in &mut self.batches {
                batch.reserve_torque("torques")?;
            }
        }
        for (b, batch) in self.batches.iter_mut().enumerate() {
            for j in 0..batch.len() {
                let t = &torques[3 * (b * GROUP + j)..][..3];
                batch.put_torque(j, [t[0], t[1], t[2]]);
            }
        }
        Ok(())
    }

    /// The external torque set on every instance ([`VecEnvCore::set_external_torque`]),
    /// `(n, 3)` row-major into `out`, body frame, N m (zeros when none was set).
    pub fn external_torques(&self, out: &mut [f64]) -> Result<()> {
        let n = self.num_envs();
        Self::check_len("out", out, n * 3, format!("({n}, 3)"))?;
        for (i, o) in out.chunks_exact_mut(3).enumerate() {
            o.copy_from_slice(&self.external_torque(i));
        }
        Ok(())
    }

    /// The external torque on instance `i` ([`VecEnvCore::set_external_torque`]), body
    /// frame, N m (panics when `i >= num_envs`).
    pub fn external_torque(&self, i: usize) -> [f64; 3] {
        self.batches[i / GROUP].external_torque(i % GROUP)
    }

    /// The external force set on every instance ([`VecEnvCore::set_external_force`]),
    /// `(n, 3)` row-major into `out`, world frame, N (zeros when none was set).
    pub fn external_forces(&self, out: &mut [f64]) -> Result<()> {
        let n = self.num_envs();
        Self::check_len("out", out, n * 3, format!("({n}, 3)"))?;
        if self.ext_force.is_empty() {
            out.fill(0.0);
        } else {
            for (o, e) in out.chunks_exact_mut(3).zip(&self.ext_force) {
                o.copy_from_slice(e);
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::{AutoReset, EnvConfig};

    #[test]
    fn bad_forces_change_nothing_and_zeros_switch_it_off() {
        let mut core = VecEnvCore::new(EnvConfig::default(), 3, AutoReset::NextStep, 1).unwrap();
        let e = core.set_external_force(&[0.0; 6]).unwrap_err().to_string();
        assert!(e.contains("forces") && e.contains("(3, 3)"), "{e}");
        let mut f = [0.0; 9];
        f[4] = f64::NAN;
        let e = core.set_external_force(&f).unwrap_err().to_string();
        assert!(e.contains("forces") && e.contains("finite"), "{e}");
        assert!(!core.ext_on && core.ext_force.is_empty());
        f[4] = 0.5;
        core.set_external_force(&f).unwrap();
        assert!(core.ext_on);
        assert_eq!(core.external_force(1), [0.0, 0.5, 0.0]);
        let mut out = [9.0; 9];
        core.external_forces(&mut out).unwrap();
        assert_eq!(out, f);
        core.set_external_force(&[0.0; 9]).unwrap();
        assert!(!core.ext_on);
        assert_eq!(core.external_force(1), [0.0; 3]);
    }

    #[test]
    fn bad_torques_change_nothing_and_zeros_switch_it_off() {
        let mut core = VecEnvCore::new(EnvConfig::default(), 3, AutoReset::NextStep, 1).unwrap();
        let e = core.set_external_torque(&[0.0; 6]).unwrap_err().to_string();
        assert!(e.starts_with("torques") && e.contains("(3, 3)"), "{e}");
        let mut t = [0.0; 9];
        t[4] = f64::INFINITY;
        let e = core.set_external_torque(&t).unwrap_err().to_string();
        assert!(e.starts_with("torques") && e.contains("finite"), "{e}");
        assert!(!core.batches.iter().any(|b| b.holds_torque()));
        core.set_external_torque(&[0.0; 9]).unwrap();
        assert!(
            !core.batches.iter().any(|b| b.holds_torque()),
            "zeros allocate nothing"
        );
        t[4] = -0.5;
        core.set_external_torque(&t).unwrap();
        assert_eq!(core.external_torque(1), [0.0, -0.5, 0.0]);
        let mut out = [9.0; 9];
        core.external_torques(&mut out).unwrap();
        assert_eq!(out, t);
        let mut obs = vec![0.0; 3 * core.obs_dim()];
        core.reset(Some(1), None, &mut obs).unwrap();
        assert_eq!(
            core.external_torque(1),
            [0.0, -0.5, 0.0],
            "held through resets"
        );
        core.set_external_torque(&[0.0; 9]).unwrap();
        let mut out = [9.0; 9];
        core.external_torques(&mut out).unwrap();
        assert!(out.iter().all(|v| v.to_bits() == 0), "{out:?}");
    }
}
