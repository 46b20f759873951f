//! One chunk of a minibatch: its rows gathered, the policy run on them, and the gradient
//! of its clipped-surrogate, value and entropy losses.

use super::{ActorCritic, Hyper, Rollout};
use crate::mlp::Activations;

pub(super) const HALF_LN_2PI: f64 = 0.918_938_533_204_672_8;

/// Per-chunk scratch: its rows of the minibatch, activations, a gradient, and partial sums.
#[derive(Clone, Debug, Default)]
pub(super) struct Chunk {
    pub(super) rows: Batch,
    actor: Activations,
    critic: Activations,
    d_mean: Vec<f32>,
    d_value: Vec<f32>,
    pub(super) grad: Vec<f32>,
    pub(super) sums: [f64; 4],
}

/// One chunk's rows of a minibatch, copied out of the rollout.
#[derive(Clone, Debug, Default)]
pub(super) struct Batch {
    obs: Vec<f32>,
    actions: Vec<f32>,
    logp_old: Vec<f32>,
    advantages: Vec<f32>,
    returns: Vec<f32>,
}

impl Batch {
    /// Rows `idx` of `data`, advantages as `(a - mean) / scale`.
    pub(super) fn gather(
        &mut self,
        net: &ActorCritic,
        data: &Rollout<'_>,
        idx: &[usize],
        mean: f32,
        scale: f32,
    ) {
        let (od, ad) = (net.obs_dim(), net.act_dim());
        self.obs.clear();
        self.actions.clear();
        self.logp_old.clear();
        self.advantages.clear();
        self.returns.clear();
        for &i in idx {
            self.obs.extend_from_slice(&data.obs[i * od..(i + 1) * od]);
            self.actions
                .extend_from_slice(&data.actions[i * ad..(i + 1) * ad]);
            self.logp_old.push(data.logp_old[i]);
            self.advantages.push((data.advantages[i] - mean) / scale);
            self.returns.push(data.returns[i]);
        }
    }
}

/// [`Learner::act`] on some of the rows, with `chunk` as scratch.
#[allow(clippy::too_many_arguments)]
pub(super) fn act_rows(
    net: &ActorCritic,
    params: &[f32],
    obs: &[f32],
    noise: Option<&[f32]>,
    actions: &mut [f32],
    values: &mut [f32],
    logp: &mut [f32],
    chunk: &mut Chunk,
) {
    let ad = net.act_dim();
    let (ra, rc, rl) = net.ranges();
    let log_std = &params[rl];
    let logp_const = log_std.iter().map(|&l| f64::from(l)).sum::<f64>() + ad as f64 * HALF_LN_2PI;
    let mean = net.actor.forward(&params[ra], obs, &mut chunk.actor);
    actions.copy_from_slice(mean);
    let mut sq = vec![0.0f32; logp.len()];
    if let Some(noise) = noise {
        for ((a, z), i) in actions.iter_mut().zip(noise).zip(0..) {
            *a += log_std[i % ad].exp() * z;
            sq[i / ad] += z * z;
        }
    }
    for (lp, q) in logp.iter_mut().zip(&sq) {
        *lp = -0.5 * q - logp_const as f32;
    }
    let v = net.critic.forward(&params[rc], obs, &mut chunk.critic);
    values.copy_from_slice(v);
}

/// The chunk's rows: the gradient of the summed per-row losses, each scaled by `inv_b`,
/// into `chunk.grad`, and the rows' loss sums into `chunk.sums`.
pub(super) fn chunk_gradient(
    net: &ActorCritic,
    params: &[f32],
    inv_b: f32,
    hyper: &Hyper,
    chunk: &mut Chunk,
) {
    let ad = net.act_dim();
    let (ra, rc, rl) = net.ranges();
    let batch = &chunk.rows;
    let obs = &batch.obs[..];
    let actions = &batch.actions[..];
    let rows = batch.logp_old.len();
    chunk.grad.clear();
    chunk.grad.resize(params.len(), 0.0);
    chunk.d_mean.resize(rows * ad, 0.0);
    chunk.d_value.resize(rows, 0.0);
    let log_std = &params[rl.clone()];
    let inv_sigma: Vec<f32> = log_std.iter().map(|l| (-l).exp()).collect();
    let logp_const = log_std.iter().map(|&l| f64::from(l)).sum::<f64>() + ad as f64 * HALF_LN_2PI;
    let clip = hyper.clip_range;
    let mut sums = [0.0f64; 4];
    let mut d_log_std = vec![0.0f32; ad];
    {
        let mean = net
            .actor
            .forward(&params[ra.clone()], obs, &mut chunk.actor);
        for i in 0..rows {
            let row = i;
            let mut sq = 0.0f32;
            for j in 0..ad {
                let z = (actions[i * ad + j] - mean[i * ad + j]) * inv_sigma[j];
                sq += z * z;
            }
            let logp = -0.5 * sq - logp_const as f32;
            let log_ratio = logp - batch.logp_old[row];
            let ratio = log_ratio.exp();
            let adv = batch.advantages[row];
            let s1 = adv * ratio;
            let s2 = adv * ratio.clamp(1.0 - clip, 1.0 + clip);
            let inside = (1.0 - clip..=1.0 + clip).contains(&ratio);
            // The surrogate's gradient passes through the unclipped term where it is the
            // smaller, and through clamp only inside the clip range.
            let g_ratio = if inside || s1 < s2 { adv } else { 0.0 };
            let d_logp = -g_ratio * ratio * inv_b;
            for j in 0..ad {
                let z = (actions[i * ad + j] - mean[i * ad + j]) * inv_sigma[j];
                chunk.d_mean[i * ad + j] = d_logp * z * inv_sigma[j];
                d_log_std[j] += d_logp * (z * z - 1.0);
            }
            sums[0] -= f64::from(s1.min(s2));
            sums[2] += f64::from((ratio - 1.0) - log_ratio);
            sums[3] += f64::from(u8::from((ratio - 1.0).abs() > clip));
        }
    }
    net.actor.backward(
        &params[ra.clone()],
        obs,
        &mut chunk.actor,
        &chunk.d_mean,
        &mut chunk.grad[ra],
    );
    {
        let value = net
            .critic
            .forward(&params[rc.clone()], obs, &mut chunk.critic);
        let targets = &batch.returns[..];
        for ((d, v), t) in chunk.d_value.iter_mut().zip(value).zip(targets) {
            let err = v - t;
            *d = hyper.vf_coef * 2.0 * err * inv_b;
            sums[1] += f64::from(err * err);
        }
    }
    net.critic.backward(
        &params[rc.clone()],
        obs,
        &mut chunk.critic,
        &chunk.d_value,
        &mut chunk.grad[rc],
    );
    chunk.grad[rl].copy_from_slice(&d_log_std);
    chunk.sums = sums;
}

/// Mean and `std + 1e-8` of `x[idx]`, with torch's unbiased standard deviation, for
/// normalising as `(x - mean) / scale`.
pub(super) fn moments(x: &[f32], idx: &[usize]) -> (f32, f32) {
    let n = idx.len() as f64;
    let mean = idx.iter().map(|&i| f64::from(x[i])).sum::<f64>() / n;
    let var = idx
        .iter()
        .map(|&i| (f64::from(x[i]) - mean).powi(2))
        .sum::<f64>()
        / (n - 1.0);
    (mean as f32, (var.sqrt() + 1e-8) as f32)
}
