//! The environment core: `VecEnvCore` runs N task instances with actions, rewards,
//! terminations, autoreset and the realism options of `docs/env-core.md`.
//!
//! One env step:
//! 1. actions are checked (shape, finite) before anything changes;
//! 2. then, group by group (`group.rs`: 256 instances with their own [`QuadBatch`]), the
//!    groups in parallel: per instance the next-step autoreset of instances that ended on the
//!    previous step, action clipping and mapping to motor commands, the delay line, the gust
//!    update and the wind force (plus any external force set) from the velocity at the start
//!    of the step; the group's
//!    physics (`substeps` steps); per instance the reward, crash, success, waypoint
//!    advancement, truncation, the observation row and same-step autoreset; new start states
//!    written into the group's batch. For task hover without observation noise all of this
//!    runs block by block of eight instances (`block.rs`), each block in L1 throughout.
//!
//! Outputs go into caller-provided slices, so the binding can hand in the numpy arrays it
//! recycles (no copy out of the core).
//! Nothing is allocated per step. Instance `i` draws only from its own stream, in an order
//! fixed by its own history, so results are bitwise independent of N and the thread count.

mod action;
mod block;
mod check;
pub mod config;
pub mod disturbance;
mod force;
mod group;
mod info;
mod latency;
mod rows;
pub mod schedule;
pub mod settings;
mod slot;
mod start;
pub mod task;

pub use action::{collective_thrust, ActionOptions};
pub use config::{
    ActionMode, AutoReset, DomainRandomization, EnvConfig, GustBurst, ObsNoise, RewardWeights,
    WindKnot,
};
pub use disturbance::{Noise, Wind};
pub use info::{InfoRows, StepInfo};
pub use rows::StepOut;
pub use start::GivenStart;
pub use task::{
    Outcome, Reference, Task, TaskKind, Track, TrackOptions, Trajectory, OBS_DIM_HOVER,
    OBS_DIM_WAYPOINT,
};

use crate::batch::{QuadBatch, Quantity};
use crate::dynamics::State;
use crate::error::{probe_alloc, try_vec, AllocFailed, Finite, Result, SimError};
use crate::params::QuadParams;
use crate::pool::Pool;
use crate::rng::{entropy_seed, stream};
use group::{ResetRows, StepRows, GROUP};
use slot::{Ctx, Slot};

/// The shared context of the per-instance work, built from field borrows so that the slots,
/// batches and pool can be borrowed mutably beside it.
macro_rules! ctx {
    ($s:ident) => {
        Ctx {
            cfg: &$s.cfg,
            base: &$s.base,
            action: &$s.action,
            task: &$s.task,
            wind: &$s.wind,
            noise: &$s.noise,
            ext_force: if $s.ext_on { &$s.ext_force } else { &[] },
            autoreset: $s.autoreset,
            max_steps: $s.max_steps,
            w_max: $s.base.max_motor_speed,
            obs_dim: $s.task.obs_dim(),
        }
    };
}

// After `ctx!`, which it uses.
mod outputs;

/// N instances of one task: reset, step, observations, rewards and autoreset, all in Rust,
/// on [`QuadBatch`]es of up to 256 instances stepped in parallel.
///
/// ```
/// use quad_sim::env::{AutoReset, EnvConfig, StepOut, VecEnvCore};
/// let mut core = VecEnvCore::new(EnvConfig::default(), 64, AutoReset::NextStep, 1).unwrap();
/// let (n, d) = (core.num_envs(), core.obs_dim());
/// let mut obs = vec![0.0f32; n * d];
/// core.reset(Some(0), None, &mut obs).unwrap();
/// let actions = vec![0.0f32; n * 4]; // hover
/// let (mut rew, mut term, mut trunc) = (vec![0.0; n], vec![false; n], vec![false; n]);
/// core.step(&actions, StepOut::new(&mut obs, &mut rew, &mut term, &mut trunc)).unwrap();
/// assert!(rew.iter().all(|r| r.is_finite()));
/// ```
#[derive(Debug)]
pub struct VecEnvCore {
    cfg: EnvConfig,
    base: QuadParams,
    action: action::ActionMap,
    task: Task,
    wind: Wind,
    noise: Noise,
    /// The external force set on each instance, world frame, N (empty until one is set).
    ext_force: Vec<[f64; 3]>,
    /// Some instance has an external force other than zero.
    ext_on: bool,
    autoreset: AutoReset,
    /// One single-threaded batch per group of `GROUP` instances (see `group.rs`).
    batches: Vec<QuadBatch>,
    pool: Pool,
    slots: Vec<Slot>,
    /// The last observation, `(n, obs_dim)`, kept only where it cannot be recomputed from
    /// state (noise) or is read on most steps (same-step mode's `final_obs`); else empty.
    last_obs: Vec<f32>,
    /// Terminal observations, `(n, obs_dim)`, same-step mode only (else empty).
    terminal_obs: Vec<f32>,
    max_steps: u64,
}

impl VecEnvCore {
    /// `num_envs` instances of the task of `config` (validated first), seeded from OS
    /// entropy and reset once, so stepping before [`VecEnvCore::reset`] is well defined.
    /// `num_threads = 0` uses one thread per core; results do not depend on it.
    pub fn new(
        config: EnvConfig,
        num_envs: usize,
        autoreset: AutoReset,
        num_threads: usize,
    ) -> Result<Self> {
        config.validate()?;
        if num_envs == 0 {
            return Err(SimError::InvalidValue {
                arg: "num_envs",
                expected: "at least 1".into(),
                got: "0".into(),
            });
        }
        config.check_size(num_envs)?;
        let bytes = Self::footprint(&config, num_envs, autoreset)?;
        let oom = |_| SimError::OutOfMemory {
            arg: "num_envs",
            got: format!("{num_envs} instances"),
            bytes: bytes as u128,
        };
        // The slots are many small allocations, each of which would abort on failure.
        probe_alloc(bytes).map_err(oom)?;
        let base = config.effective_params();
        base.validate()?;
        let mut batches = Vec::new();
        batches
            .try_reserve_exact(num_envs.div_ceil(GROUP))
            .map_err(|_| oom(AllocFailed))?;
        for g in 0..num_envs.div_ceil(GROUP) {
            let m = GROUP.min(num_envs - g * GROUP);
            batches.push(
                QuadBatch::new(
                    &base,
                    m,
                    config.physics_dt(),
                    config.model,
                    config.integrator,
                    1,
                )
                .map_err(|e| match e {
                    SimError::OutOfMemory { .. } => oom(AllocFailed),
                    e => e,
                })?,
            );
        }
        let task = Task::new(&config.task_config());
        let obs_dim = task.obs_dim();
        let hover = base.hover_speeds();
        let seed = entropy_seed();
        let mut slots = Vec::new();
        slots
            .try_reserve_exact(num_envs)
            .map_err(|_| oom(AllocFailed))?;
        let obs_delay = config.obs_delay;
        for i in 0..num_envs {
            let mut waypoints = Vec::new();
            if task.fixed_waypoints().is_none() {
                waypoints
                    .try_reserve_exact(task.num_waypoints())
                    .map_err(|_| oom(AllocFailed))?;
            }
            let ring = try_vec(config.action_delay, hover).map_err(oom)?;
            let delay_line = if obs_delay > 0 {
                Some(latency::ObsDelay::new(obs_delay, obs_dim).map_err(oom)?)
            } else {
                None
            };
            slots.push(Slot::new(
                stream(seed, i),
                &base,
                ring,
                waypoints,
                delay_line,
                config.loop_state(),
            ));
        }
        // Noisy or delayed observations cannot be recomputed from the state.
        let keep_last =
            config.obs_noise.enabled() || config.obs_delay > 0 || autoreset == AutoReset::SameStep;
        let rows = |on: bool| try_vec(if on { num_envs * obs_dim } else { 0 }, 0.0f32);
        let mut core = Self {
            wind: Wind::new(&config),
            noise: Noise::new(&config.obs_noise),
            ext_force: Vec::new(),
            ext_on: false,
            max_steps: config.max_episode_steps_resolved(),
            action: action::ActionMap::new(
                config.action_mode,
                &config.action_options,
                config.action_params.as_ref().unwrap_or(&base),
                config.model,
                config.physics_dt(),
            ),
            cfg: config,
            base,
            task,
            autoreset,
            batches,
            pool: Pool::new(num_threads),
            slots,
            last_obs: rows(keep_last).map_err(oom)?,
            // Only same-step autoreset reports terminal observations apart from the returned
            // ones; the other modes need no buffer for them.
            terminal_obs: rows(autoreset == AutoReset::SameStep).map_err(oom)?,
        };
        let mut obs = rows(true).map_err(oom)?;
        core.reset(None, None, &mut obs)?;
        Ok(core)
    }

    /// Bytes `num_envs` instances of `config` take in the core (state, slots, delay lines of
    /// commands and observations, drawn waypoints, randomized airframes, rate-loop states,
    /// kept observations),
    /// or an error naming
    /// `num_envs` when that does not fit in the address space.
    pub fn footprint(config: &EnvConfig, num_envs: usize, autoreset: AutoReset) -> Result<usize> {
        let obs_dim = Task::obs_dim_of(&config.task_config());
        let obs_row = obs_dim * std::mem::size_of::<f32>();
        let mut per = std::mem::size_of::<Slot>()
            + config.action_delay * std::mem::size_of::<[f64; 4]>()
            // the observation rows of the first reset
            + obs_row;
        if config.task == TaskKind::Waypoint && config.waypoints.is_none() {
            per += config.num_waypoints * std::mem::size_of::<[f64; 3]>();
        }
        if config.domain_randomization.enabled() {
            // the slot's box and the batch's own copy with its coefficients
            per += 2 * std::mem::size_of::<QuadParams>()
                + crate::dynamics::NUM_COEFFS * std::mem::size_of::<f64>();
        }
        if config.obs_delay > 0 {
            per += latency::ObsDelay::bytes(config.obs_delay, obs_dim);
        }
        if config.loop_state() {
            per += std::mem::size_of::<action::LoopState>();
        }
        if config.obs_noise.enabled() || config.obs_delay > 0 || autoreset == AutoReset::SameStep {
            per += obs_row;
        }
        if autoreset == AutoReset::SameStep {
            per += obs_row;
        }
        let state = num_envs
            .div_ceil(GROUP)
            .checked_mul(GROUP)
            .and_then(|m| QuadBatch::state_bytes(m).ok())
            .map_or(u128::MAX, |b| b as u128);
        let total = (num_envs as u128 * per as u128).saturating_add(state);
        usize::try_from(total)
            .ok()
            .filter(|&b| b <= isize::MAX as usize)
            .ok_or_else(|| SimError::InvalidValue {
                arg: "num_envs",
                expected: "instances whose storage fits in the address space".into(),
                got: format!("{num_envs} instances of {per} bytes and more each"),
            })
    }

    /// Number of instances.
    pub fn num_envs(&self) -> usize {
        self.slots.len()
    }

    /// Observation length (22 for hover, 25 for the waypoint tasks, 25 + 6 per lookahead
    /// time for track).
    pub fn obs_dim(&self) -> usize {
        self.task.obs_dim()
    }

    /// The configuration.
    pub fn config(&self) -> &EnvConfig {
        &self.cfg
    }

    /// The resolved task.
    pub fn task(&self) -> &Task {
        &self.task
    }

    /// Autoreset mode.
    pub fn autoreset(&self) -> AutoReset {
        self.autoreset
    }

    /// Truncation limit in env steps (0 = never).
    pub fn max_episode_steps(&self) -> u64 {
        self.max_steps
    }

    /// Worker threads.
    pub fn num_threads(&self) -> usize {
        self.pool.num_threads()
    }

    /// Sets the worker threads (`0` = one per core). Results do not depend on it.
    pub fn set_num_threads(&mut self, num_threads: usize) {
        self.pool.set_num_threads(num_threads);
    }

    fn check_env(&self, arg: &'static str, i: usize) -> Result<()> {
        if i < self.num_envs() {
            Ok(())
        } else {
            Err(SimError::EnvIndex {
                arg,
                n: self.num_envs(),
                got: i.to_string(),
            })
        }
    }

    /// State of instance `i` (panics when `i >= num_envs`).
    pub fn state(&self, i: usize) -> State<f64> {
        self.batches[i / GROUP].state(i % GROUP)
    }

    /// Overwrites the state of instance `i` mid-episode (validated; for tests and scripted
    /// starts). Episode counters, target and wind are kept.
    pub fn set_state(&mut self, i: usize, s: &State<f64>) -> Result<()> {
        self.check_env("i", i)?;
        self.batches[i / GROUP].set_state(i % GROUP, s)
    }

    /// Copies quantity `q` of every instance, row-major `(n, dim)`, into `out`.
    pub fn read(&self, q: Quantity, out: &mut [f64]) -> Result<()> {
        let (n, d) = (self.num_envs(), q.dim());
        Self::check_len("out", out, n * d, format!("({n}, {d})"))?;
        for (b, rows) in self.batches.iter().zip(out.chunks_mut(GROUP * d)) {
            b.read(q, rows);
        }
        Ok(())
    }

    /// Motor command in effect on instance `i` (after delay and clipping), rad/s (panics
    /// when `i >= num_envs`).
    pub fn command(&self, i: usize) -> [f64; 4] {
        self.batches[i / GROUP].command(i % GROUP)
    }

    /// External force on instance `i` in the last step (wind plus the force set with
    /// [`VecEnvCore::set_external_force`]), world frame, N (panics when `i >= num_envs`).
    pub fn external_force(&self, i: usize) -> [f64; 3] {
        self.batches[i / GROUP].external_force(i % GROUP)
    }

    /// Battery state of charge of instance `i`, in `[0, 1]` (panics when `i >= num_envs`).
    pub fn battery_charge(&self, i: usize) -> f64 {
        self.batches[i / GROUP].charge(i % GROUP)
    }

    /// The (possibly randomized) airframe of instance `i`.
    pub fn params_of(&self, i: usize) -> Result<&QuadParams> {
        self.check_env("i", i)?;
        Ok(self.batches[i / GROUP].params(i % GROUP))
    }

    /// The action that holds hover in the current action mode: zeros in normalized mode,
    /// the nominal airframe's signed hover speeds (rad/s) in rad_s mode. With domain
    /// randomization each instance's own hover speed differs; normalized zeros still hover.
    pub fn hover_action(&self) -> [f32; 4] {
        match self.cfg.action_mode {
            ActionMode::Normalized | ActionMode::Ctbr | ActionMode::ThrustTorque => [0.0; 4],
            ActionMode::RadS => self.base.hover_speeds().map(|w| w as f32),
        }
    }

    fn check_len<T>(arg: &'static str, v: &[T], want: usize, shape: String) -> Result<()> {
        if v.len() == want {
            Ok(())
        } else {
            Err(SimError::Shape {
                arg,
                expected: format!("{shape} = {want} values"),
                got: format!("{} values", v.len()),
            })
        }
    }

    /// Starts new episodes for the instances in `mask` (all when `None`) and writes the
    /// observation of every instance into `obs` (`(n, obs_dim)` row-major; rows of instances
    /// not reset hold their last observation). With `seed`, instance `i` is reseeded with
    /// `seed + i` first (a seed for which that exceeds `u64::MAX` is rejected); without, its
    /// stream continues.
    pub fn reset(
        &mut self,
        seed: Option<u64>,
        mask: Option<&[bool]>,
        obs: &mut [f32],
    ) -> Result<()> {
        self.check_reset(seed, mask, obs)?;
        self.reset_rows(seed, mask, None, obs)
    }

    /// [`VecEnvCore::reset`] with parts of the start state given instead of drawn: for
    /// scripted starts (one row of each given part per instance reset, in index order). Every
    /// random draw of a reset still happens, in the same order, so the rest of the episode
    /// (airframe, wind, gusts, noise) is that of a plain reset with the same seed. The given
    /// rows are checked (lengths, finite values, rotations) before anything changes.
    pub fn reset_from(
        &mut self,
        seed: Option<u64>,
        mask: Option<&[bool]>,
        given: &GivenStart<'_>,
        obs: &mut [f32],
    ) -> Result<()> {
        self.check_reset(seed, mask, obs)?;
        let n = self.num_envs();
        let selected = |i: usize| mask.map_or(true, |m| m[i]);
        let ids: Vec<usize> = (0..n).filter(|&i| selected(i)).collect();
        given.check(&ids)?;
        // Each instance's row in `given`: its rank among the instances reset.
        let mut rank = try_vec(n, 0usize).map_err(|_| SimError::OutOfMemory {
            arg: "state",
            got: format!("{n} instances"),
            bytes: (n * std::mem::size_of::<usize>()) as u128,
        })?;
        let mut next = 0;
        for (i, r) in rank.iter_mut().enumerate() {
            *r = next;
            next += selected(i) as usize;
        }
        self.reset_rows(seed, mask, Some((given, &rank)), obs)
    }

    fn check_reset(&self, seed: Option<u64>, mask: Option<&[bool]>, obs: &[f32]) -> Result<()> {
        let (n, od) = (self.num_envs(), self.obs_dim());
        if let Some(m) = mask {
            Self::check_len("mask", m, n, format!("(num_envs,) = ({n},)"))?;
        }
        if let Some(s) = seed {
            Self::check_seed(s, n)?;
        }
        Self::check_len("obs", obs, n * od, format!("({n}, {od})"))
    }

    /// The checked reset: [`group::reset`] on every group.
    fn reset_rows(
        &mut self,
        seed: Option<u64>,
        mask: Option<&[bool]>,
        given: Option<(&GivenStart<'_>, &[usize])>,
        obs: &mut [f32],
    ) -> Result<()> {
        let ctx = ctx!(self);
        let rows = ResetRows {
            batches: &mut self.batches,
            slots: &mut self.slots,
            obs,
            last: &mut self.last_obs,
            mask,
            given,
        };
        let work = |start: usize, r: ResetRows<'_>| group::reset(&ctx, start, seed, r);
        self.pool.run(rows, GROUP, &work)
    }

    /// Checks that `seed + i` fits in 64 bits for every instance `i < n`: a seed that
    /// wrapped would give instance `i` the stream of instance `i - 2^64` of seed 0.
    pub fn check_seed(seed: u64, n: usize) -> Result<()> {
        let last = n.saturating_sub(1) as u64;
        if seed.checked_add(last).is_some() {
            return Ok(());
        }
        Err(SimError::InvalidValue {
            arg: "seed",
            expected: format!(
                "an int in 0..={} (instance i gets seed + i, which must stay below 2^64 for \
                 num_envs = {n})",
                u64::MAX - last
            ),
            got: seed.to_string(),
        })
    }

    /// Advances every instance by one env step under `actions` (`(n, 4)` row-major; clipped,
    /// never modified) and writes the observation `(n, obs_dim)`, reward, terminated and
    /// truncated of every instance into `out`, and the step's diagnostics (what
    /// [`VecEnvCore::info`] returns after it) into `out.info` if given: while each instance's
    /// data is in cache and on the thread that stepped it, one pass over the slots fewer
    /// than stepping and then calling `info`. Non-finite actions are rejected before
    /// anything changes.
    pub fn step(&mut self, actions: &[f32], out: StepOut<'_>) -> Result<()> {
        let a = self.checked_actions(actions)?;
        self.step_finite(a, out)
    }

    /// [`VecEnvCore::step`] for actions known to be finite (checked while they were copied,
    /// [`Finite::copy`]): only their length is checked.
    pub fn step_finite(&mut self, actions: Finite<'_, f32>, out: StepOut<'_>) -> Result<()> {
        let (n, od) = (self.num_envs(), self.obs_dim());
        let actions = actions.values();
        self.check_actions_len(actions)?;
        out.check(n, od)?;
        let ctx = ctx!(self);
        let rows = StepRows {
            batches: &mut self.batches,
            slots: &mut self.slots,
            actions,
            out,
            last: &mut self.last_obs,
            terminal: &mut self.terminal_obs,
        };
        let work = |start: usize, r: StepRows<'_>| group::step(&ctx, start, r);
        self.pool.run(rows, GROUP, &work)
    }

    /// `actions` checked: their length, then their values (the shape error first).
    fn checked_actions<'a>(&self, actions: &'a [f32]) -> Result<Finite<'a, f32>> {
        self.check_actions_len(actions)?;
        Finite::check("actions", actions)
    }

    fn check_actions_len(&self, actions: &[f32]) -> Result<()> {
        let n = self.num_envs();
        Self::check_len(
            "actions",
            actions,
            n * 4,
            format!("(num_envs, 4) = ({n}, 4)"),
        )
    }
}

#[cfg(test)]
mod tests;
