//! What the core reports besides a step's outputs: the final observations of same-step
//! autoreset, the info of the last step, and each instance's targets, waypoints and wind.

use super::slot::{self, Ctx};
use super::{InfoRows, StepInfo, VecEnvCore};
use crate::error::Result;

impl VecEnvCore {
    /// The observations of the last step with the rows of instances whose episode ended on
    /// it replaced by their terminal observation (same-step mode; in the other modes the
    /// returned observation already is the terminal one). `out` is `(n, obs_dim)`.
    pub fn final_obs(&self, out: &mut [f32]) -> Result<()> {
        let (n, od) = (self.num_envs(), self.obs_dim());
        Self::check_len("out", out, n * od, format!("({n}, {od})"))?;
        if self.last_obs.is_empty() {
            let ctx = ctx!(self);
            for (i, (slot, row)) in self.slots.iter().zip(out.chunks_exact_mut(od)).enumerate() {
                ctx.observe_again(slot, &self.state(i), row);
            }
        } else {
            out.copy_from_slice(&self.last_obs);
        }
        for (i, slot) in self.slots.iter().enumerate() {
            if slot.has_terminal {
                out[i * od..(i + 1) * od].copy_from_slice(&self.terminal_obs[i * od..(i + 1) * od]);
            }
        }
        Ok(())
    }

    /// Diagnostics of the last step (or reset).
    pub fn info(&self) -> StepInfo {
        let n = self.slots.len();
        let mut out = StepInfo {
            success: vec![false; n],
            crashed: vec![false; n],
            distance: vec![0.0; n],
            waypoint_index: vec![0; n],
            episode_step: vec![0; n],
            reset: vec![false; n],
        };
        self.write_info(InfoRows::of(&mut out))
            .expect("rows of num_envs");
        out
    }

    /// [`VecEnvCore::info`] written into the caller's rows (`(n,)` each).
    pub fn write_info(&self, mut rows: InfoRows<'_>) -> Result<()> {
        rows.check(self.num_envs())?;
        // One pass over the slots (each four cache lines) rather than one per field.
        for (k, x) in self.slots.iter().enumerate() {
            rows.set(k, &x.info);
        }
        Ok(())
    }

    /// Current target of every instance, `(n, 3)` world frame, m (task track: the reference
    /// position at the current step's time).
    pub fn targets(&self, out: &mut [f64]) -> Result<()> {
        let n = self.num_envs();
        Self::check_len("out", out, n * 3, format!("({n}, 3)"))?;
        for (i, slot) in self.slots.iter().enumerate() {
            let wps = slot::waypoints(&self.task, &slot.waypoints);
            let target = self.task.target(wps, slot.reached as usize, slot.step);
            out[3 * i..3 * i + 3].copy_from_slice(&target);
        }
        Ok(())
    }

    /// Task takeoff_landing: the fastest touchdown of every instance's current episode (the
    /// one that just ended, until it is reset), `(n,)` m/s, 0 before any; zeros for the
    /// other tasks.
    pub fn touchdown_speeds(&self, out: &mut [f32]) -> Result<()> {
        let n = self.num_envs();
        Self::check_len("out", out, n, format!("({n},)"))?;
        let on = self.task.landing().is_some();
        for (o, slot) in out.iter_mut().zip(&self.slots) {
            *o = if on { slot.err2 } else { 0.0 };
        }
        Ok(())
    }

    /// Waypoint list of instance `i` (the hover task's is `[target]`).
    pub fn waypoints_of(&self, i: usize) -> &[[f64; 3]] {
        slot::waypoints(&self.task, &self.slots[i].waypoints)
    }

    /// Current wind velocity of every instance, `(n, 3)` world frame, m/s: mean plus gust,
    /// plus the scheduled wind of the last step's start (the episode's start after a reset).
    pub fn wind(&self, out: &mut [f64]) -> Result<()> {
        let n = self.num_envs();
        Self::check_len("out", out, n * 3, format!("({n}, 3)"))?;
        for (i, slot) in self.slots.iter().enumerate() {
            let t = slot.step.saturating_sub(1) as f64 / self.cfg.control_hz;
            let w = self.wind.velocity(slot.wind_mean, slot.gust, t);
            out[3 * i..3 * i + 3].copy_from_slice(&w);
        }
        Ok(())
    }
}
