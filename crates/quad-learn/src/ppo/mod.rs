//! Proximal policy optimisation's update (Schulman et al., 2017) for a Gaussian policy with
//! a state-independent log standard deviation, as stable-baselines3's `PPO.train` computes
//! it: clipped surrogate, value loss `vf_coef * mse`, entropy bonus, advantages normalised
//! per minibatch, the gradient's global norm clipped, then one Adam step per minibatch.
//!
//! A minibatch is cut into chunks of [`CHUNK`] rows, each chunk's gradient formed on its own
//! thread and the chunks summed in order: the result does not depend on the thread count.

use rand::seq::SliceRandom;
use rand::SeedableRng;
use rand_pcg::Pcg64;
use rayon::prelude::*;

mod actor_critic;
mod adam;
mod loss;

pub use actor_critic::ActorCritic;
pub use adam::Adam;

use adam::clip_norm;
use loss::{act_rows, chunk_gradient, moments, Chunk, HALF_LN_2PI};

/// Rows per unit of parallel work.
pub const CHUNK: usize = 256;

/// Fewest rows per worker for which [`Learner::act`] splits its rows.
const ACT_ROWS: usize = 64;

/// Settings of one update, with stable-baselines3's meanings.
#[derive(Clone, Debug)]
pub struct Hyper {
    /// Adam step size at the start of the update.
    pub learning_rate: f32,
    /// Passes over the rollout.
    pub n_epochs: usize,
    /// Rows per minibatch.
    pub batch_size: usize,
    /// Surrogate clipping `epsilon`.
    pub clip_range: f32,
    /// Weight of the entropy bonus.
    pub ent_coef: f32,
    /// Weight of the value loss.
    pub vf_coef: f32,
    /// Bound on the gradient's global L2 norm.
    pub max_grad_norm: f32,
    /// Normalise advantages per minibatch.
    pub normalize_advantage: bool,
    /// Stop the update once a minibatch's approximate KL exceeds 1.5 times this.
    pub target_kl: Option<f32>,
    /// Adapt the step size after each minibatch to keep the approximate KL near this.
    pub desired_kl: Option<f32>,
}

impl Default for Hyper {
    /// stable-baselines3's `PPO` defaults.
    fn default() -> Self {
        Self {
            learning_rate: 3e-4,
            n_epochs: 10,
            batch_size: 64,
            clip_range: 0.2,
            ent_coef: 0.0,
            vf_coef: 0.5,
            max_grad_norm: 0.5,
            normalize_advantage: true,
            target_kl: None,
            desired_kl: None,
        }
    }
}

/// One rollout, flattened to rows: `(n, obs_dim)`, `(n, act_dim)` and four `(n,)` columns.
#[derive(Clone, Copy, Debug)]
pub struct Rollout<'a> {
    /// Network inputs, row-major.
    pub obs: &'a [f32],
    /// Actions taken (before any clipping to the action space), row-major.
    pub actions: &'a [f32],
    /// Log-probability of each action under the policy that took it.
    pub logp_old: &'a [f32],
    /// Advantage estimates.
    pub advantages: &'a [f32],
    /// Value targets.
    pub returns: &'a [f32],
}

/// Means over the minibatches of one update.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Stats {
    /// Clipped-surrogate loss.
    pub policy_loss: f64,
    /// Value mean squared error.
    pub value_loss: f64,
    /// Approximate KL divergence of the new policy from the old, `mean((r - 1) - ln r)`.
    pub kl: f64,
    /// Share of rows whose ratio left the clip range.
    pub clip_fraction: f64,
    /// Step size after the update (changed only by `desired_kl`).
    pub learning_rate: f32,
    /// Adam steps taken.
    pub minibatches: usize,
}

/// PPO updates of one actor-critic, with its optimiser state and scratch memory.
pub struct Learner {
    net: ActorCritic,
    adam: Adam,
    pool: Option<rayon::ThreadPool>,
    chunks: Vec<Chunk>,
    grad: Vec<f32>,
}

impl Learner {
    /// A learner on `threads` threads (1: the caller's), Adam with offset `eps`.
    ///
    /// # Errors
    /// If the thread pool cannot be built.
    pub fn new(net: ActorCritic, threads: usize, eps: f32) -> Result<Self, String> {
        let pool = if threads > 1 {
            Some(
                rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .map_err(|e| e.to_string())?,
            )
        } else {
            None
        };
        let n = net.n_params();
        Ok(Self {
            adam: Adam::new(n, eps),
            net,
            pool,
            chunks: Vec::new(),
            grad: vec![0.0; n],
        })
    }

    /// The networks.
    pub fn net(&self) -> &ActorCritic {
        &self.net
    }

    /// Adam steps taken so far.
    pub fn steps(&self) -> u64 {
        self.adam.steps()
    }

    /// `n_epochs` passes of minibatch steps over `data`, rows shuffled by `seed`; updates
    /// `params` in place.
    ///
    /// # Panics
    /// If the slices' lengths do not match the networks and each other (the binding checks
    /// them first).
    pub fn update(
        &mut self,
        params: &mut [f32],
        data: &Rollout<'_>,
        hyper: &Hyper,
        seed: u64,
    ) -> Stats {
        let (od, ad) = (self.net.obs_dim(), self.net.act_dim());
        let n = data.logp_old.len();
        assert_eq!(params.len(), self.net.n_params(), "params length");
        assert_eq!(data.obs.len(), n * od, "obs length");
        assert_eq!(data.actions.len(), n * ad, "actions length");
        assert_eq!(data.advantages.len(), n, "advantages length");
        assert_eq!(data.returns.len(), n, "returns length");
        let batch = hyper.batch_size.clamp(1, n.max(1));
        let mut rng = Pcg64::seed_from_u64(seed);
        let mut order: Vec<usize> = (0..n).collect();
        let mut lr = hyper.learning_rate;
        let mut sums = [0.0f64; 4];
        let mut minibatches = 0usize;
        'epochs: for _ in 0..hyper.n_epochs {
            order.shuffle(&mut rng);
            for idx in order.chunks_exact(batch) {
                let (pl, vl, kl, cf) = self.gradient(params, data, idx, hyper);
                if hyper.target_kl.is_some_and(|t| kl > 1.5 * f64::from(t)) {
                    break 'epochs;
                }
                if let Some(d) = hyper.desired_kl {
                    let d = f64::from(d);
                    if kl > 2.0 * d {
                        lr = (lr / 1.5).max(1e-5);
                    } else if kl < 0.5 * d {
                        lr = (lr * 1.5).min(1e-2);
                    }
                }
                clip_norm(&mut self.grad, hyper.max_grad_norm);
                self.adam.step(params, &self.grad, lr);
                for (s, x) in sums.iter_mut().zip([pl, vl, kl, cf]) {
                    *s += x;
                }
                minibatches += 1;
            }
        }
        let m = minibatches.max(1) as f64;
        let nan_if_none = |s: f64| if minibatches == 0 { f64::NAN } else { s / m };
        Stats {
            policy_loss: nan_if_none(sums[0]),
            value_loss: nan_if_none(sums[1]),
            kl: nan_if_none(sums[2]),
            clip_fraction: nan_if_none(sums[3]),
            learning_rate: lr,
            minibatches,
        }
    }

    /// The policy's step on `obs` (`(rows, obs_dim)`): actions `mean + sigma * noise`
    /// (`noise` standard normal draws, `(rows, act_dim)`; None acts with the mean), their
    /// log-probabilities and the critic's values, into the `(rows, act_dim)` and `(rows,)`
    /// outputs.
    ///
    /// # Panics
    /// If the lengths do not match the networks (the binding checks them first).
    pub fn act(
        &mut self,
        params: &[f32],
        obs: &[f32],
        noise: Option<&[f32]>,
        actions: &mut [f32],
        values: &mut [f32],
        logp: &mut [f32],
    ) {
        let (od, ad) = (self.net.obs_dim(), self.net.act_dim());
        let rows = obs.len() / od;
        assert_eq!(params.len(), self.net.n_params(), "params length");
        assert_eq!(obs.len(), rows * od, "obs length");
        assert_eq!(actions.len(), rows * ad, "actions length");
        assert_eq!(values.len(), rows, "values length");
        assert_eq!(logp.len(), rows, "logp length");
        if let Some(noise) = noise {
            assert_eq!(noise.len(), rows * ad, "noise length");
        }
        // Rows are independent: split them over the workers, one chunk of scratch each.
        let threads = self
            .pool
            .as_ref()
            .map_or(1, rayon::ThreadPool::current_num_threads);
        let per = if rows >= threads * ACT_ROWS {
            rows.div_ceil(threads)
        } else {
            rows.max(1)
        };
        let pieces = rows.div_ceil(per).max(1);
        if self.chunks.len() < pieces {
            self.chunks.resize_with(pieces, Chunk::default);
        }
        let net = &self.net;
        let work = self.chunks[..pieces]
            .iter_mut()
            .zip(obs.chunks(per * od))
            .zip(actions.chunks_mut(per * ad))
            .zip(values.chunks_mut(per))
            .zip(logp.chunks_mut(per))
            .enumerate();
        #[allow(clippy::type_complexity)]
        let run = |(i, ((((chunk, o), a), v), l)): (
            usize,
            ((((&mut Chunk, &[f32]), &mut [f32]), &mut [f32]), &mut [f32]),
        )| {
            let z = noise.map(|n| &n[i * per * ad..(i * per + l.len()) * ad]);
            act_rows(net, params, o, z, a, v, l, chunk);
        };
        match &self.pool {
            Some(pool) if pieces > 1 => {
                pool.install(|| work.collect::<Vec<_>>().into_par_iter().for_each(run));
            }
            _ => work.for_each(run),
        }
    }

    /// The loss and its gradient over all of `data` as one minibatch, in row order
    /// (clipped surrogate + `vf_coef` value loss - `ent_coef` entropy); for checking the
    /// update against other implementations.
    pub fn loss_and_gradient(
        &mut self,
        params: &[f32],
        data: &Rollout<'_>,
        hyper: &Hyper,
    ) -> (f64, Vec<f32>) {
        let n = data.logp_old.len();
        let idx: Vec<usize> = (0..n).collect();
        let (pl, vl, _, _) = self.gradient(params, data, &idx, hyper);
        let (_, _, log_std) = self.net.ranges();
        let entropy: f64 = params[log_std]
            .iter()
            .map(|&l| f64::from(l) + 0.5 + HALF_LN_2PI)
            .sum();
        let loss = pl + f64::from(hyper.vf_coef) * vl - f64::from(hyper.ent_coef) * entropy;
        (loss, self.grad.clone())
    }

    /// The loss gradient of minibatch rows `idx` of `data` into `self.grad`; returns the
    /// minibatch's policy loss, value loss, approximate KL and clip fraction.
    fn gradient(
        &mut self,
        params: &[f32],
        data: &Rollout<'_>,
        idx: &[usize],
        hyper: &Hyper,
    ) -> (f64, f64, f64, f64) {
        let rows = idx.len();
        let (mean, scale) = if hyper.normalize_advantage && rows > 1 {
            moments(data.advantages, idx)
        } else {
            (0.0, 1.0)
        };
        let n_chunks = rows.div_ceil(CHUNK);
        if self.chunks.len() < n_chunks {
            self.chunks.resize_with(n_chunks, Chunk::default);
        }
        let net = &self.net;
        let inv_b = 1.0 / rows as f32;
        // Each chunk copies its own rows, so the gather runs on the workers too.
        let run = |(c, chunk): (usize, &mut Chunk)| {
            let r = c * CHUNK..((c + 1) * CHUNK).min(rows);
            chunk.rows.gather(net, data, &idx[r], mean, scale);
            chunk_gradient(net, params, inv_b, hyper, chunk);
        };
        let chunks = &mut self.chunks[..n_chunks];
        match &self.pool {
            Some(pool) => pool.install(|| chunks.par_iter_mut().enumerate().for_each(run)),
            None => chunks.iter_mut().enumerate().for_each(run),
        }
        self.grad.copy_from_slice(&chunks[0].grad);
        let mut sums = chunks[0].sums;
        for chunk in &chunks[1..] {
            self.grad
                .iter_mut()
                .zip(&chunk.grad)
                .for_each(|(g, x)| *g += x);
            for (s, x) in sums.iter_mut().zip(chunk.sums) {
                *s += x;
            }
        }
        // The entropy of a diagonal Gaussian is sum(log_std) + const for every row.
        let (_, _, log_std) = net.ranges();
        self.grad[log_std]
            .iter_mut()
            .for_each(|g| *g -= hyper.ent_coef);
        let r = rows as f64;
        (sums[0] / r, sums[1] / r, sums[2] / r, sums[3] / r)
    }
}
