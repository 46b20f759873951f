//! PPO's rollouts collected without the interpreter: the policy's forward pass, the
//! interface, the env's step and the normalisation, once per step for the whole batch,
//! into the buffers the update reads; then generalised advantage estimates.
//!
//! Per step this does what `train.fast._Stepper.step` and the fast trainer's rollout loop
//! do (same-step autoreset, truncated episodes bootstrapped from their final observation).

use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};
use rand_pcg::Pcg64;

use crate::interface::{Interface, Memory};
use crate::normalize::Normalizer;
use crate::ppo::Learner;

/// A batch of envs with same-step autoreset.
pub trait BatchEnv {
    /// Instances.
    fn num_envs(&self) -> usize;
    /// Observation width.
    fn obs_dim(&self) -> usize;
    /// One step of every instance: actions `(n, 4)` in, observations `(n, obs_dim)`
    /// (the new episode's first for instances that ended), rewards and flags out.
    ///
    /// # Errors
    /// The env's message, as for bad actions.
    fn step(
        &mut self,
        actions: &[f32],
        obs: &mut [f32],
        reward: &mut [f64],
        terminated: &mut [bool],
        truncated: &mut [bool],
    ) -> Result<(), String>;
    /// The last observation of each instance's ended episode (others: the current one).
    ///
    /// # Errors
    /// The env's message.
    fn final_obs(&mut self, out: &mut [f32]) -> Result<(), String>;
    /// Whether each instance's last step was a success.
    ///
    /// # Errors
    /// The env's message.
    fn success(&mut self, out: &mut [bool]) -> Result<(), String>;
}

/// An episode that ended during a rollout.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Episode {
    /// Sum of its (shaped, not normalised) rewards.
    pub ret: f64,
    /// Steps.
    pub length: u64,
    /// The env's success flag on its last step.
    pub success: bool,
}

/// The buffers one rollout of `steps` steps fills, each `steps * num_envs` rows
/// (times the row width), step-major.
pub struct Buffers<'a> {
    /// Normalised policy observations.
    pub obs: &'a mut [f32],
    /// Actions sampled (before clipping).
    pub actions: &'a mut [f32],
    /// Their log-probabilities.
    pub logp: &'a mut [f32],
    /// The critic's values.
    pub values: &'a mut [f32],
    /// Normalised rewards, truncated episodes bootstrapped.
    pub rewards: &'a mut [f32],
    /// 1 where the observation starts an episode.
    pub starts: &'a mut [f32],
    /// Advantage estimates.
    pub advantages: &'a mut [f32],
    /// Value targets (advantages + values).
    pub returns: &'a mut [f32],
}

/// What one step gives the rollout.
pub struct Step<'a> {
    /// Normalised policy observations, `(n, d)`.
    pub obs: &'a [f32],
    /// Normalised rewards, before any bootstrap.
    pub rewards: &'a [f32],
    /// Episodes that ended (terminated or truncated).
    pub dones: &'a [bool],
    /// Instances whose episode was truncated, not terminated.
    pub cut: &'a [usize],
    /// Their normalised final observations, `(cut.len(), d)`.
    pub final_obs: &'a [f32],
}

/// The rollout's state between steps: interface memory, normalisation, episode sums, the
/// action noise's generator and scratch.
pub struct Collector {
    interface: Interface,
    norm: Normalizer,
    n: usize,
    env_dim: usize,
    dim: usize,
    memory: Vec<Memory>,
    obs: Vec<f32>,
    starts: Vec<f32>,
    episode_return: Vec<f64>,
    episode_length: Vec<u64>,
    finished: Vec<Episode>,
    rng: Pcg64,
    gamma: f32,
    lam: f32,
    // Scratch.
    env_actions: Vec<f32>,
    raw: Vec<f32>,
    last: Vec<f32>,
    reward64: Vec<f64>,
    rewards: Vec<f32>,
    terminated: Vec<bool>,
    truncated: Vec<bool>,
    dones: Vec<bool>,
    success: Vec<bool>,
    out: Vec<f32>,
    cut: Vec<usize>,
    final_raw: Vec<f32>,
    final_norm: Vec<f32>,
    noise: Vec<f32>,
    actions: Vec<f32>,
    values: Vec<f32>,
    logp: Vec<f32>,
}

impl Collector {
    /// A collector for `n` instances of `env_dim` observation columns; `gamma` and `lam`
    /// for the advantages, `seed` for the action noise.
    ///
    /// # Errors
    /// A message naming the bad setting.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        interface: Interface,
        norm: Normalizer,
        n: usize,
        env_dim: usize,
        gamma: f32,
        lam: f32,
        seed: u64,
    ) -> Result<Self, String> {
        interface.validate(env_dim)?;
        let dim = env_dim + interface.extra_dims();
        if let Some(rms) = &norm.obs {
            if rms.mean.len() != dim || rms.var.len() != dim {
                return Err(format!(
                    "obs_rms: expected {dim} columns, got {}",
                    rms.mean.len()
                ));
            }
        }
        if norm.returns.len() != n {
            return Err(format!(
                "returns: expected {n} values, got {}",
                norm.returns.len()
            ));
        }
        Ok(Self {
            interface,
            norm,
            n,
            env_dim,
            dim,
            memory: vec![Memory::default(); n],
            obs: vec![0.0; n * dim],
            starts: vec![1.0; n],
            episode_return: vec![0.0; n],
            episode_length: vec![0; n],
            finished: Vec::new(),
            rng: Pcg64::seed_from_u64(seed),
            gamma,
            lam,
            env_actions: vec![0.0; n * 4],
            raw: vec![0.0; n * env_dim],
            last: vec![0.0; env_dim],
            reward64: vec![0.0; n],
            rewards: vec![0.0; n],
            terminated: vec![false; n],
            truncated: vec![false; n],
            dones: vec![false; n],
            success: vec![false; n],
            out: vec![0.0; n * dim],
            cut: Vec::new(),
            final_raw: vec![0.0; n * env_dim],
            final_norm: Vec::new(),
            noise: vec![0.0; n * 4],
            actions: vec![0.0; n * 4],
            values: vec![0.0; n],
            logp: vec![0.0; n],
        })
    }

    /// Policy observation width.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The normalisation state.
    pub fn normalizer(&self) -> &Normalizer {
        &self.norm
    }

    /// The normalisation state, to restore it.
    pub fn normalizer_mut(&mut self) -> &mut Normalizer {
        &mut self.norm
    }

    /// The current normalised observations, `(n, dim)`.
    pub fn observations(&self) -> &[f32] {
        &self.obs
    }

    /// Episodes ended since the last call.
    pub fn take_finished(&mut self) -> Vec<Episode> {
        std::mem::take(&mut self.finished)
    }

    /// Every instance starts an episode with the env observations `raw` (`(n, env_dim)`,
    /// just reset); returns the normalised policy observations.
    ///
    /// # Errors
    /// If `raw` has the wrong length.
    pub fn start(&mut self, raw: &[f32]) -> Result<&[f32], String> {
        if raw.len() != self.n * self.env_dim {
            return Err(format!(
                "obs: expected {} values, got {}",
                self.n * self.env_dim,
                raw.len()
            ));
        }
        let (ed, d) = (self.env_dim, self.dim);
        for ((row, m), o) in raw
            .chunks_exact(ed)
            .zip(&mut self.memory)
            .zip(self.out.chunks_exact_mut(d))
        {
            self.interface.observe(row, m, true, o);
        }
        self.norm.returns.iter_mut().for_each(|g| *g = 0.0);
        if let Some(rms) = &mut self.norm.obs {
            rms.update(&self.out);
        }
        self.norm.obs(&self.out, &mut self.obs);
        self.starts.fill(1.0);
        self.episode_return.fill(0.0);
        self.episode_length.fill(0);
        Ok(&self.obs)
    }

    /// One env step for policy actions `(n, 4)`.
    ///
    /// # Errors
    /// The env's message.
    pub fn step<E: BatchEnv>(&mut self, env: &mut E, actions: &[f32]) -> Result<Step<'_>, String> {
        let (n, ed, d) = (self.n, self.env_dim, self.dim);
        for (a, e) in actions
            .chunks_exact(4)
            .zip(self.env_actions.chunks_exact_mut(4))
        {
            self.interface.act(a, e);
        }
        env.step(
            &self.env_actions,
            &mut self.raw,
            &mut self.reward64,
            &mut self.terminated,
            &mut self.truncated,
        )?;
        let mut any = false;
        for ((d, &te), &tr) in self
            .dones
            .iter_mut()
            .zip(&self.terminated)
            .zip(&self.truncated)
        {
            *d = te || tr;
            any |= *d;
        }
        if any {
            env.final_obs(&mut self.final_raw)?;
            env.success(&mut self.success)?;
        }
        self.cut.clear();
        let mut cut_rows: Vec<f32> = Vec::new();
        for i in 0..n {
            let raw = &self.raw[i * ed..(i + 1) * ed];
            let done = self.dones[i];
            if done {
                self.last
                    .copy_from_slice(&self.final_raw[i * ed..(i + 1) * ed]);
            } else {
                self.last.copy_from_slice(raw);
            }
            let r = (self.reward64[i] + self.interface.shaping(&self.last)) as f32;
            self.rewards[i] = r;
            let out = &mut self.out[i * d..(i + 1) * d];
            self.interface
                .observe(&self.last, &mut self.memory[i], false, out);
            self.episode_return[i] += f64::from(r);
            self.episode_length[i] += 1;
            if done {
                if self.truncated[i] && !self.terminated[i] {
                    self.cut.push(i);
                    cut_rows.extend_from_slice(out);
                }
                self.interface.observe(raw, &mut self.memory[i], true, out);
                self.finished.push(Episode {
                    ret: self.episode_return[i],
                    length: self.episode_length[i],
                    success: self.success[i],
                });
                self.episode_return[i] = 0.0;
                self.episode_length[i] = 0;
            }
        }
        if let Some(rms) = &mut self.norm.obs {
            rms.update(&self.out);
        }
        self.norm.rewards(&mut self.rewards, &self.dones);
        self.norm.obs(&self.out, &mut self.obs);
        self.final_norm.resize(cut_rows.len(), 0.0);
        self.norm.obs(&cut_rows, &mut self.final_norm);
        Ok(Step {
            obs: &self.obs,
            rewards: &self.rewards,
            dones: &self.dones,
            cut: &self.cut,
            final_obs: &self.final_norm,
        })
    }

    /// One rollout of `steps` steps with the learner's stochastic policy (`params`) into
    /// `buf`, then its advantages (GAE, as SB3's rollout buffer) and value targets.
    ///
    /// # Errors
    /// The env's message, or buffers of the wrong length.
    pub fn collect<E: BatchEnv>(
        &mut self,
        env: &mut E,
        learner: &mut Learner,
        params: &[f32],
        steps: usize,
        buf: &mut Buffers<'_>,
    ) -> Result<(), String> {
        let (n, d) = (self.n, self.dim);
        let ad = learner.net().act_dim();
        if ad != 4 || learner.net().obs_dim() != d {
            return Err(format!(
                "learner: expected networks of {d} inputs and 4 actions, got {} and {ad}",
                learner.net().obs_dim()
            ));
        }
        if env.num_envs() != n || env.obs_dim() != self.env_dim {
            return Err(format!(
                "env: expected {n} instances of {} columns, got {} of {}",
                self.env_dim,
                env.num_envs(),
                env.obs_dim()
            ));
        }
        let rows = steps * n;
        let lengths = [
            ("obs", buf.obs.len(), rows * d),
            ("actions", buf.actions.len(), rows * ad),
            ("logp", buf.logp.len(), rows),
            ("values", buf.values.len(), rows),
            ("rewards", buf.rewards.len(), rows),
            ("starts", buf.starts.len(), rows),
            ("advantages", buf.advantages.len(), rows),
            ("returns", buf.returns.len(), rows),
        ];
        for (key, got, want) in lengths {
            if got != want {
                return Err(format!("{key}: expected {want} values, got {got}"));
            }
        }
        let gamma = self.gamma;
        let mut tail = Vec::new();
        for t in 0..steps {
            let (r1, rn) = (t * n, (t + 1) * n);
            for z in &mut self.noise {
                *z = StandardNormal.sample(&mut self.rng);
            }
            learner.act(
                params,
                &self.obs,
                Some(&self.noise),
                &mut self.actions,
                &mut self.values,
                &mut self.logp,
            );
            buf.obs[r1 * d..rn * d].copy_from_slice(&self.obs);
            buf.actions[r1 * ad..rn * ad].copy_from_slice(&self.actions);
            buf.values[r1..rn].copy_from_slice(&self.values);
            buf.logp[r1..rn].copy_from_slice(&self.logp);
            buf.starts[r1..rn].copy_from_slice(&self.starts);
            let actions = std::mem::take(&mut self.actions);
            let stepped = self.step(env, &actions).map(|_| ());
            self.actions = actions;
            stepped?;
            let rewards = &mut buf.rewards[r1..rn];
            rewards.copy_from_slice(&self.rewards);
            if !self.cut.is_empty() {
                // Time limits are not failures: bootstrap from the final observation.
                let k = self.cut.len();
                tail.resize(k, 0.0);
                let (mut a, mut l) = (vec![0.0; k * ad], vec![0.0; k]);
                learner.act(params, &self.final_norm, None, &mut a, &mut tail, &mut l);
                for (&i, v) in self.cut.iter().zip(&tail) {
                    rewards[i] += gamma * v;
                }
            }
            for (s, &done) in self.starts.iter_mut().zip(&self.dones) {
                *s = f32::from(u8::from(done));
            }
        }
        let mut last_values = vec![0.0; n];
        let mut a = vec![0.0; n * ad];
        let mut l = vec![0.0; n];
        learner.act(params, &self.obs, None, &mut a, &mut last_values, &mut l);
        gae(buf, &self.starts, &last_values, n, gamma, self.lam);
        Ok(())
    }
}

/// Generalised advantage estimates into `buf.advantages` and `buf.returns`: a step's
/// successor is cut off where the next step starts an episode.
fn gae(
    buf: &mut Buffers<'_>,
    last_starts: &[f32],
    last_values: &[f32],
    n: usize,
    gamma: f32,
    lam: f32,
) {
    let steps = buf.values.len() / n;
    let mut running = vec![0.0f32; n];
    for t in (0..steps).rev() {
        for i in 0..n {
            let k = t * n + i;
            let (live, next) = if t + 1 == steps {
                (1.0 - last_starts[i], last_values[i])
            } else {
                (1.0 - buf.starts[k + n], buf.values[k + n])
            };
            let delta = buf.rewards[k] + gamma * next * live - buf.values[k];
            running[i] = delta + gamma * lam * live * running[i];
            buf.advantages[k] = running[i];
            buf.returns[k] = running[i] + buf.values[k];
        }
    }
}
