//! Sensor latency (`obs_delay`): each instance keeps its last `obs_delay` observation rows,
//! so that the measured part of the row a step returns (everything but the previous
//! action, which the policy knows without a sensor) is the one made `obs_delay` steps
//! earlier. A reset fills the line with the episode's first observation, so an episode's
//! first `obs_delay + 1` observations all show its start. Noise is drawn when an
//! observation is made, so a delayed stream is the undelayed one shifted, noise included.

use super::task::OBS_STATE_DIM;
use crate::error::{try_vec, AllocFailed};

/// The observation columns the policy knows without a sensor: the previous action.
const KNOWN: std::ops::Range<usize> = OBS_STATE_DIM..OBS_STATE_DIM + 4;

/// One instance's delay line of observation rows: `k` rows of `obs_dim` values, the oldest
/// at `head`.
#[derive(Debug, Clone)]
pub(super) struct ObsDelay {
    rows: Box<[f32]>,
    obs_dim: usize,
    head: usize,
}

impl ObsDelay {
    /// A line of `k >= 1` rows of `obs_dim` values (zeros until the first reset).
    pub(super) fn new(k: usize, obs_dim: usize) -> Result<Box<Self>, AllocFailed> {
        Ok(Box::new(Self {
            rows: try_vec(k * obs_dim, 0.0f32)?.into_boxed_slice(),
            obs_dim,
            head: 0,
        }))
    }

    /// Bytes one instance's line takes, for `k` rows of `obs_dim` values.
    pub(super) fn bytes(k: usize, obs_dim: usize) -> usize {
        std::mem::size_of::<Self>() + k * obs_dim * std::mem::size_of::<f32>()
    }

    /// Fills every row with `row`, an episode's first observation.
    pub(super) fn fill(&mut self, row: &[f32]) {
        for r in self.rows.chunks_exact_mut(self.obs_dim) {
            r.copy_from_slice(row);
        }
        self.head = 0;
    }

    /// Stores `row`, this step's observation, and puts the oldest row's measured columns in
    /// its place: `row` becomes what the policy sees.
    #[inline]
    pub(super) fn shift(&mut self, row: &mut [f32]) {
        let d = self.obs_dim;
        let old = &mut self.rows[self.head * d..(self.head + 1) * d];
        for (c, (x, y)) in row.iter_mut().zip(old.iter_mut()).enumerate() {
            if !KNOWN.contains(&c) {
                std::mem::swap(x, y);
            } else {
                *y = *x;
            }
        }
        self.head += 1;
        if self.head * d == self.rows.len() {
            self.head = 0;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_come_back_k_steps_later_with_the_current_action() {
        let d = 25;
        let mut line = ObsDelay::new(3, d).unwrap();
        let row = |t: usize| -> Vec<f32> { (0..d).map(|c| (100 * t + c) as f32).collect() };
        line.fill(&row(0));
        for t in 1..10 {
            let mut r = row(t);
            line.shift(&mut r);
            let seen = row(t.saturating_sub(3));
            for c in 0..d {
                let want = if KNOWN.contains(&c) {
                    row(t)[c]
                } else {
                    seen[c]
                };
                assert_eq!(r[c], want, "step {t}, column {c}");
            }
        }
    }
}
