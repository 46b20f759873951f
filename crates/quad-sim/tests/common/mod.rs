//! Helpers shared by the `env_*` integration tests.
#![allow(dead_code)]

use quad_sim::env::{AutoReset, EnvConfig, StepOut, VecEnvCore};

/// A core with its output buffers.
pub struct Env {
    pub core: VecEnvCore,
    pub obs: Vec<f32>,
    pub reward: Vec<f64>,
    pub terminated: Vec<bool>,
    pub truncated: Vec<bool>,
}

impl Env {
    pub fn new(cfg: EnvConfig, n: usize, mode: AutoReset, threads: usize) -> Self {
        let core = VecEnvCore::new(cfg, n, mode, threads).expect("valid config");
        let d = core.obs_dim();
        Self {
            core,
            obs: vec![0.0; n * d],
            reward: vec![0.0; n],
            terminated: vec![false; n],
            truncated: vec![false; n],
        }
    }

    pub fn n(&self) -> usize {
        self.core.num_envs()
    }

    pub fn reset(&mut self, seed: u64) -> &[f32] {
        self.core.reset(Some(seed), None, &mut self.obs).unwrap();
        &self.obs
    }

    pub fn reset_mask(&mut self, mask: &[bool]) -> &[f32] {
        self.core.reset(None, Some(mask), &mut self.obs).unwrap();
        &self.obs
    }

    pub fn step(&mut self, actions: &[f32]) {
        self.core
            .step(
                actions,
                StepOut::new(
                    &mut self.obs,
                    &mut self.reward,
                    &mut self.terminated,
                    &mut self.truncated,
                ),
            )
            .unwrap();
    }

    /// Steps every instance with the same action.
    pub fn step_all(&mut self, a: [f32; 4]) {
        let actions: Vec<f32> = (0..self.n()).flat_map(|_| a).collect();
        self.step(&actions);
    }

    pub fn row(&self, i: usize) -> &[f32] {
        let d = self.core.obs_dim();
        &self.obs[i * d..(i + 1) * d]
    }

    pub fn final_obs(&self) -> Vec<f32> {
        let mut f = vec![0.0; self.obs.len()];
        self.core.final_obs(&mut f).unwrap();
        f
    }

    pub fn targets(&self) -> Vec<f64> {
        let mut t = vec![0.0; self.n() * 3];
        self.core.targets(&mut t).unwrap();
        t
    }

    pub fn wind(&self) -> Vec<f64> {
        let mut w = vec![0.0; self.n() * 3];
        self.core.wind(&mut w).unwrap();
        w
    }
}

/// The default config with every start range at zero: each episode starts exactly at the
/// target, level, at rest.
pub fn exact_start(cfg: EnvConfig) -> EnvConfig {
    EnvConfig {
        init_pos_range: Some(0.0),
        init_vel_range: Some(0.0),
        init_tilt_deg: Some(0.0),
        init_rate_range: Some(0.0),
        ..cfg
    }
}

/// Deterministic pseudo-random actions in [-0.3, 0.3] for instance `i` at step `t`
/// (independent of the core's streams, so that different batchings see the same actions).
pub fn action(i: usize, t: usize) -> [f32; 4] {
    let mut x = (i as u64)
        .wrapping_mul(0x9E37_79B9_7F4A_7C15)
        .wrapping_add((t as u64).wrapping_mul(0xC2B2_AE3D_27D4_EB4F));
    std::array::from_fn(|_| {
        x ^= x >> 33;
        x = x.wrapping_mul(0xFF51_AFD7_ED55_8CCD);
        x ^= x >> 29;
        ((x >> 11) as f64 / (1u64 << 53) as f64 * 0.6 - 0.3) as f32
    })
}

/// Asserts that `cfg` (next-step autoreset, 30 steps of [`action`]) gives bitwise the same
/// observations with 1 and 2 threads, and for instances 0, 7 and 299 of a batch of 300 the
/// same as alone with the seed they get there; `what` labels a failure.
pub fn assert_batching_invariant(cfg: &EnvConfig, what: &str) {
    let run = |n: usize, threads: usize, seed: u64, first: usize| {
        let mut env = Env::new(cfg.clone(), n, AutoReset::NextStep, threads);
        env.reset(seed);
        let mut out = Vec::new();
        for t in 0..30 {
            let a: Vec<f32> = (0..n).flat_map(|i| action(first + i, t)).collect();
            env.step(&a);
            out.push(env.obs.clone());
        }
        out
    };
    let n = 300;
    let one = run(n, 1, 5, 0);
    assert_eq!(one, run(n, 2, 5, 0), "{what}");
    let od = one[0].len() / n;
    for i in [0, 7, 299] {
        let single = run(1, 1, 5 + i as u64, i);
        for (t, row) in single.iter().enumerate() {
            assert_eq!(row[..], one[t][i * od..(i + 1) * od], "{what} instance {i}");
        }
    }
}
