//! The external-force hook of the core: a world-frame force per instance, set from outside
//! (a push, a tether, a payload swinging) and applied on every physics step, added to the
//! wind force, until it is set again. Resets leave it as it is.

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
}
