//! Running observation and return statistics with stable-baselines3's `VecNormalize`
//! arithmetic, so that a run collected natively saves the statistics SB3 would have.

/// Mean and variance of a stream of row batches (SB3's `RunningMeanStd`: Chan et al.'s
/// parallel combination, population variance).
#[derive(Clone, Debug, PartialEq)]
pub struct RunningMeanStd {
    /// Per-column mean.
    pub mean: Vec<f64>,
    /// Per-column variance.
    pub var: Vec<f64>,
    /// Rows seen (starts at a small epsilon, as SB3's).
    pub count: f64,
}

impl RunningMeanStd {
    /// Statistics of `dim` columns: mean 0, variance 1, count 1e-4.
    pub fn new(dim: usize) -> Self {
        Self {
            mean: vec![0.0; dim],
            var: vec![1.0; dim],
            count: 1e-4,
        }
    }

    /// Adds the rows of `batch` (`rows * dim` values, row-major, any float type).
    pub fn update<T: Copy + Into<f64>>(&mut self, batch: &[T]) {
        let dim = self.mean.len();
        let rows = batch.len() / dim;
        if rows == 0 {
            return;
        }
        let n = rows as f64;
        let mut mean = vec![0.0f64; dim];
        for row in batch.chunks_exact(dim) {
            for (m, &x) in mean.iter_mut().zip(row) {
                *m += x.into();
            }
        }
        mean.iter_mut().for_each(|m| *m /= n);
        let mut var = vec![0.0f64; dim];
        for row in batch.chunks_exact(dim) {
            for ((v, &x), m) in var.iter_mut().zip(row).zip(&mean) {
                let d = x.into() - m;
                *v += d * d;
            }
        }
        var.iter_mut().for_each(|v| *v /= n);
        let total = self.count + n;
        for k in 0..dim {
            let delta = mean[k] - self.mean[k];
            let m2 = self.var[k] * self.count + var[k] * n + delta * delta * self.count * n / total;
            self.mean[k] += delta * n / total;
            self.var[k] = m2 / total;
        }
        self.count = total;
    }
}

/// `VecNormalize`'s settings and state: observation and return statistics, the
/// discounted return per instance.
#[derive(Clone, Debug)]
pub struct Normalizer {
    /// Observation statistics, None when observations are not normalised.
    pub obs: Option<RunningMeanStd>,
    /// Return statistics, None when rewards are not normalised.
    pub ret: Option<RunningMeanStd>,
    /// Discounted return of each instance's current episode.
    pub returns: Vec<f64>,
    /// Discount of the return statistics.
    pub gamma: f64,
    /// Bound of normalised observations.
    pub clip_obs: f64,
    /// Bound of normalised rewards.
    pub clip_reward: f64,
    /// Offset of the variance under the square root.
    pub epsilon: f64,
}

impl Normalizer {
    /// Normalised `obs` (row-major) into `out`.
    pub fn obs(&self, obs: &[f32], out: &mut [f32]) {
        match &self.obs {
            None => out.copy_from_slice(obs),
            Some(rms) => {
                let dim = rms.mean.len();
                let scale: Vec<f64> = rms.var.iter().map(|v| (v + self.epsilon).sqrt()).collect();
                for (row, o) in obs.chunks_exact(dim).zip(out.chunks_exact_mut(dim)) {
                    for k in 0..dim {
                        let x = (f64::from(row[k]) - rms.mean[k]) / scale[k];
                        o[k] = x.clamp(-self.clip_obs, self.clip_obs) as f32;
                    }
                }
            }
        }
    }

    /// One step's rewards (per instance) normalised in place, the statistics advanced as
    /// `VecNormalize.step_wait` does; the returns of instances with `done` restart.
    pub fn rewards(&mut self, rewards: &mut [f32], done: &[bool]) {
        let Some(rms) = &mut self.ret else {
            return;
        };
        for (g, &r) in self.returns.iter_mut().zip(rewards.iter()) {
            *g = *g * self.gamma + f64::from(r);
        }
        rms.update(&self.returns);
        let scale = (rms.var[0] + self.epsilon).sqrt();
        for r in rewards.iter_mut() {
            *r = (f64::from(*r) / scale).clamp(-self.clip_reward, self.clip_reward) as f32;
        }
        for (g, &d) in self.returns.iter_mut().zip(done) {
            if d {
                *g = 0.0;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn batches_combine_to_the_statistics_of_all_rows() {
        let rows: Vec<f64> = (0..60)
            .map(|i| ((i as f64) * 0.7).sin() * 3.0 + 1.0)
            .collect();
        let mut rms = RunningMeanStd::new(2);
        rms.count = 0.0;
        rms.update(&rows[..20]);
        rms.update(&rows[20..]);
        for k in 0..2 {
            let col: Vec<f64> = rows.iter().skip(k).step_by(2).copied().collect();
            let mean = col.iter().sum::<f64>() / 30.0;
            let var = col.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / 30.0;
            assert!(
                (rms.mean[k] - mean).abs() < 1e-12,
                "{} {}",
                rms.mean[k],
                mean
            );
            assert!((rms.var[k] - var).abs() < 1e-12, "{} {}", rms.var[k], var);
        }
        assert_eq!(rms.count, 30.0);
    }
}
