//! The environment core: `VecEnvCore` runs N task instances on one [`QuadBatch`] with
//! actions, rewards, terminations, autoreset and the realism options of `docs/env-core.md`.
//!
//! One env step:
//! 1. actions are checked (shape, finite) before anything changes;
//! 2. per instance, in parallel: autoreset of instances that ended on the previous step
//!    (next-step mode), action clipping and mapping to motor commands, the delay line, the
//!    gust update and the wind force from the velocity at the start of the step;
//! 3. commands and forces go into the batch, which advances `substeps` physics steps;
//! 4. next-step resets are written into the batch;
//! 5. per instance, in parallel: reward, crash, success, waypoint advancement, truncation,
//!    the observation row; same-step resets are drawn and their first observation written;
//! 6. same-step resets are written into the batch.
//!
//! Outputs go into caller-provided slices, so the binding hands in fresh numpy buffers.
//! Nothing is allocated per step. Instance `i` draws only from its own stream, in an order
//! fixed by its own history, so results are bitwise independent of N and the thread count.

pub mod config;
pub mod disturbance;
mod rows;
pub mod settings;
mod slot;
pub mod task;

pub use config::{ActionMode, AutoReset, DomainRandomization, EnvConfig, ObsNoise, RewardWeights};
pub use disturbance::{Noise, Wind};
pub use task::{Outcome, Task, TaskKind, OBS_DIM_HOVER, OBS_DIM_WAYPOINT};

use crate::batch::QuadBatch;
use crate::dynamics::State;
use crate::error::{Result, SimError};
use crate::params::QuadParams;
use crate::pool::Pool;
use crate::rng::{entropy_seed, stream};
use rows::{run_rows, PostRows, PreRows, ResetRows, CHUNK};
use slot::{Cold, Ctx, Slot, SlotInfo};
use std::sync::Mutex;

/// Per-step diagnostics of every instance, shape `(n,)` each (see `docs/env-core.md`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct StepInfo {
    /// Hover: within `success_radius` of the target; waypoint tasks: all waypoints reached.
    pub success: Vec<bool>,
    /// The last step ended in a crash.
    pub crashed: Vec<bool>,
    /// Distance to the current target, m.
    pub distance: Vec<f32>,
    /// Index of the current target in the waypoint list.
    pub waypoint_index: Vec<i32>,
    /// Steps taken in the current episode, counted before any same-step reset.
    pub episode_step: Vec<i32>,
    /// The instance was reset by next-step autoreset on the last step.
    pub reset: Vec<bool>,
}

/// N instances of one task on one [`QuadBatch`]: reset, step, observations, rewards and
/// autoreset, all in Rust.
///
/// ```
/// use quad_sim::env::{AutoReset, EnvConfig, VecEnvCore};
/// let mut core = VecEnvCore::new(EnvConfig::default(), 64, AutoReset::NextStep, 1).unwrap();
/// let (n, d) = (core.num_envs(), core.obs_dim());
/// let mut obs = vec![0.0f32; n * d];
/// core.reset(Some(0), None, &mut obs).unwrap();
/// let actions = vec![0.0f32; n * 4]; // hover
/// let (mut rew, mut term, mut trunc) = (vec![0.0; n], vec![false; n], vec![false; n]);
/// core.step(&actions, &mut obs, &mut rew, &mut term, &mut trunc).unwrap();
/// assert!(rew.iter().all(|r| r.is_finite()));
/// ```
#[derive(Debug)]
pub struct VecEnvCore {
    cfg: EnvConfig,
    base: QuadParams,
    task: Task,
    wind: Wind,
    noise: Noise,
    autoreset: AutoReset,
    batch: QuadBatch,
    pool: Pool,
    slots: Vec<Slot>,
    last_obs: Vec<f32>,
    cmd: Vec<f64>,
    force: Vec<f64>,
    max_steps: u64,
    pending: Mutex<Vec<usize>>,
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
        let base = config.effective_params();
        base.validate()?;
        let batch = QuadBatch::new(
            &base,
            num_envs,
            config.physics_dt(),
            config.model,
            config.integrator,
            num_threads,
        )?;
        let task = Task::new(&config);
        let obs_dim = task.obs_dim();
        let hover = base.hover_speeds();
        let seed = entropy_seed();
        let slots = (0..num_envs)
            .map(|i| Slot {
                rng: stream(seed, i),
                step: 0,
                reached: 0,
                ended: false,
                apply: false,
                has_terminal: false,
                a_cur: [0.0; 4],
                a_prev: [0.0; 4],
                obs_action: [0.0; 4],
                hover_speed: base.hover_speed(),
                weight: base.mass * base.gravity,
                wind_mean: [0.0; 3],
                gust: [0.0; 3],
                head: 0,
                info: SlotInfo::default(),
                ring: vec![hover; config.action_delay],
                waypoints: if task.fixed_waypoints().is_some() {
                    Vec::new()
                } else {
                    Vec::with_capacity(task.num_waypoints())
                },
                cold: Box::new(Cold {
                    params: base.clone(),
                    start: QuadBatch::hover_state(&base),
                    terminal_obs: [0.0; OBS_DIM_WAYPOINT],
                }),
            })
            .collect();
        let mut core = Self {
            wind: Wind::new(&config),
            noise: Noise::new(&config.obs_noise),
            max_steps: config.max_episode_steps_resolved(),
            cfg: config,
            base,
            task,
            autoreset,
            batch,
            pool: Pool::new(num_threads),
            slots,
            last_obs: vec![0.0; num_envs * obs_dim],
            cmd: vec![0.0; num_envs * 4],
            force: vec![0.0; num_envs * 3],
            pending: Mutex::new(Vec::with_capacity(num_envs)),
        };
        let mut obs = vec![0.0; num_envs * obs_dim];
        core.reset(None, None, &mut obs)?;
        Ok(core)
    }

    /// Number of instances.
    pub fn num_envs(&self) -> usize {
        self.slots.len()
    }

    /// Observation length (22 for hover, 25 for the waypoint tasks).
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

    /// The physics batch (read-only: state and parameters of every instance).
    pub fn batch(&self) -> &QuadBatch {
        &self.batch
    }

    /// Worker threads.
    pub fn num_threads(&self) -> usize {
        self.pool.num_threads()
    }

    /// Sets the worker threads (`0` = one per core). Results do not depend on it.
    pub fn set_num_threads(&mut self, num_threads: usize) {
        self.pool.set_num_threads(num_threads);
        self.batch.set_num_threads(num_threads);
    }

    /// State of instance `i`.
    pub fn state(&self, i: usize) -> State<f64> {
        self.batch.state(i)
    }

    /// Overwrites the state of instance `i` mid-episode (validated; for tests and scripted
    /// starts). Episode counters, target and wind are kept.
    pub fn set_state(&mut self, i: usize, s: &State<f64>) -> Result<()> {
        self.batch.set_state(i, s)
    }

    /// The (possibly randomized) airframe of instance `i`.
    pub fn params_of(&self, i: usize) -> Result<&QuadParams> {
        if i < self.num_envs() {
            Ok(self.batch.params(i))
        } else {
            Err(SimError::EnvIndex {
                arg: "i",
                n: self.num_envs(),
                got: i.to_string(),
            })
        }
    }

    /// The action that holds hover in the current action mode: zeros in normalized mode,
    /// the nominal airframe's signed hover speeds (rad/s) in rad_s mode. With domain
    /// randomization each instance's own hover speed differs; normalized zeros still hover.
    pub fn hover_action(&self) -> [f32; 4] {
        match self.cfg.action_mode {
            ActionMode::Normalized => [0.0; 4],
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

    fn parallel(&self) -> bool {
        self.num_envs() > CHUNK && self.pool.num_threads() > 1
    }

    /// Writes the start state (and airframe) of every slot waiting for it into the batch.
    fn apply_pending(&mut self) -> Result<()> {
        let pending = self.pending.get_mut().unwrap_or_else(|e| e.into_inner());
        let dr = self.cfg.domain_randomization.enabled();
        for &i in pending.iter() {
            let slot = &mut self.slots[i];
            if dr {
                self.batch.set_params(i, &slot.cold.params)?;
            }
            self.batch.set_state(i, &slot.cold.start)?;
            self.batch.set_external_force(i, [0.0; 3])?;
            slot.apply = false;
        }
        pending.clear();
        Ok(())
    }

    /// Starts new episodes for the instances in `mask` (all when `None`) and writes the
    /// observation of every instance into `obs` (`(n, obs_dim)` row-major; rows of instances
    /// not reset hold their last observation). With `seed`, instance `i` is reseeded with
    /// `seed + i` first; without, its stream continues.
    pub fn reset(
        &mut self,
        seed: Option<u64>,
        mask: Option<&[bool]>,
        obs: &mut [f32],
    ) -> Result<()> {
        let (n, od) = (self.num_envs(), self.obs_dim());
        if let Some(m) = mask {
            Self::check_len("mask", m, n, format!("(num_envs,) = ({n},)"))?;
        }
        Self::check_len("obs", obs, n * od, format!("({n}, {od})"))?;
        let parallel = self.parallel();
        let Split {
            ctx,
            slots,
            last,
            pool,
            ..
        } = self.ctx_split();
        let work = |start: usize, r: ResetRows<'_>| {
            for (j, slot) in r.slots.iter_mut().enumerate() {
                let row = &mut r.obs[j * od..(j + 1) * od];
                let last = &mut r.last[j * od..(j + 1) * od];
                slot.has_terminal = false;
                if r.mask.map_or(true, |m| m[j]) {
                    if let Some(s) = seed {
                        slot.rng = stream(s, start + j);
                    }
                    ctx.begin_episode(start + j, slot);
                    ctx.first_obs(slot, row, last, false);
                } else {
                    row.copy_from_slice(last);
                }
            }
        };
        let rows = ResetRows {
            slots,
            obs,
            last,
            mask,
            od,
        };
        if parallel {
            pool.install(|| run_rows(rows, 0, true, &work));
        } else {
            work(0, rows);
        }
        self.apply_pending()
    }

    /// Advances every instance by one env step under `actions` (`(n, 4)` row-major; clipped,
    /// never modified) and writes the observation `(n, obs_dim)`, reward, terminated and
    /// truncated of every instance. Non-finite actions are rejected before anything changes.
    pub fn step(
        &mut self,
        actions: &[f32],
        obs: &mut [f32],
        reward: &mut [f64],
        terminated: &mut [bool],
        truncated: &mut [bool],
    ) -> Result<()> {
        let (n, od) = (self.num_envs(), self.obs_dim());
        Self::check_len(
            "actions",
            actions,
            n * 4,
            format!("(num_envs, 4) = ({n}, 4)"),
        )?;
        if let Some(k) = actions.iter().position(|a| !a.is_finite()) {
            return Err(SimError::NonFinite {
                arg: "actions",
                index: k,
                got: actions[k] as f64,
            });
        }
        Self::check_len("obs", obs, n * od, format!("({n}, {od})"))?;
        Self::check_len("reward", reward, n, format!("({n},)"))?;
        Self::check_len("terminated", terminated, n, format!("({n},)"))?;
        Self::check_len("truncated", truncated, n, format!("({n},)"))?;
        let parallel = self.parallel();

        // Before physics.
        {
            let Split {
                ctx,
                slots,
                cmd,
                force,
                pool,
                ..
            } = self.ctx_split();
            let work = |start: usize, r: PreRows<'_>| {
                for (j, slot) in r.slots.iter_mut().enumerate() {
                    ctx.pre(
                        start + j,
                        slot,
                        &r.actions[4 * j..4 * j + 4],
                        &mut r.cmd[4 * j..4 * j + 4],
                        &mut r.force[3 * j..3 * j + 3],
                    );
                }
            };
            let rows = PreRows {
                slots,
                actions,
                cmd,
                force,
            };
            if parallel {
                pool.install(|| run_rows(rows, 0, true, &work));
            } else {
                work(0, rows);
            }
        }
        self.batch.set_commands(&self.cmd)?;
        if self.wind.enabled() {
            for i in 0..n {
                let f = &self.force[3 * i..3 * i + 3];
                self.batch.set_external_force(i, [f[0], f[1], f[2]])?;
            }
        }
        self.batch.step(self.cfg.substeps);
        self.apply_pending()?;

        // After physics.
        {
            let Split {
                ctx,
                slots,
                last,
                pool,
                ..
            } = self.ctx_split();
            let work = |start: usize, r: PostRows<'_>| {
                for (j, slot) in r.slots.iter_mut().enumerate() {
                    let (rw, te, tr) = ctx.post(
                        start + j,
                        slot,
                        &mut r.obs[j * od..(j + 1) * od],
                        &mut r.last[j * od..(j + 1) * od],
                    );
                    r.reward[j] = rw;
                    r.terminated[j] = te;
                    r.truncated[j] = tr;
                }
            };
            let rows = PostRows {
                slots,
                obs,
                last,
                reward,
                terminated,
                truncated,
                od,
            };
            if parallel {
                pool.install(|| run_rows(rows, 0, true, &work));
            } else {
                work(0, rows);
            }
        }
        self.apply_pending()
    }

    fn ctx_split(&mut self) -> Split<'_> {
        let od = self.task.obs_dim();
        Split {
            ctx: Ctx {
                cfg: &self.cfg,
                base: &self.base,
                task: &self.task,
                wind: &self.wind,
                noise: &self.noise,
                batch: &self.batch,
                autoreset: self.autoreset,
                max_steps: self.max_steps,
                w_max: self.base.max_motor_speed,
                obs_dim: od,
                pending: &self.pending,
            },
            slots: &mut self.slots,
            last: &mut self.last_obs,
            cmd: &mut self.cmd,
            force: &mut self.force,
            pool: &mut self.pool,
        }
    }

    /// The observations of the last step with the rows of instances whose episode ended on
    /// it replaced by their terminal observation (same-step mode; in the other modes the
    /// returned observation already is the terminal one). `out` is `(n, obs_dim)`.
    pub fn final_obs(&self, out: &mut [f32]) -> Result<()> {
        let (n, od) = (self.num_envs(), self.obs_dim());
        Self::check_len("out", out, n * od, format!("({n}, {od})"))?;
        out.copy_from_slice(&self.last_obs);
        for (i, slot) in self.slots.iter().enumerate() {
            if slot.has_terminal {
                out[i * od..(i + 1) * od].copy_from_slice(&slot.cold.terminal_obs[..od]);
            }
        }
        Ok(())
    }

    /// Diagnostics of the last step (or reset).
    pub fn info(&self) -> StepInfo {
        let s = &self.slots;
        StepInfo {
            success: s.iter().map(|x| x.info.success).collect(),
            crashed: s.iter().map(|x| x.info.crashed).collect(),
            distance: s.iter().map(|x| x.info.distance).collect(),
            waypoint_index: s.iter().map(|x| x.info.waypoint_index).collect(),
            episode_step: s.iter().map(|x| x.info.episode_step).collect(),
            reset: s.iter().map(|x| x.info.reset).collect(),
        }
    }

    /// Current target of every instance, `(n, 3)` world frame, m.
    pub fn targets(&self, out: &mut [f64]) -> Result<()> {
        let n = self.num_envs();
        Self::check_len("out", out, n * 3, format!("({n}, 3)"))?;
        for (i, slot) in self.slots.iter().enumerate() {
            let wps = self.task.fixed_waypoints().unwrap_or(&slot.waypoints);
            out[3 * i..3 * i + 3].copy_from_slice(&self.task.target(wps, slot.reached));
        }
        Ok(())
    }

    /// Waypoint list of instance `i` (the hover task's is `[target]`).
    pub fn waypoints_of(&self, i: usize) -> &[[f64; 3]] {
        self.task
            .fixed_waypoints()
            .unwrap_or(&self.slots[i].waypoints)
    }

    /// Current wind velocity (mean plus gust) of every instance, `(n, 3)` world frame, m/s.
    pub fn wind(&self, out: &mut [f64]) -> Result<()> {
        let n = self.num_envs();
        Self::check_len("out", out, n * 3, format!("({n}, 3)"))?;
        for (i, slot) in self.slots.iter().enumerate() {
            for c in 0..3 {
                out[3 * i + c] = slot.wind_mean[c] + slot.gust[c];
            }
        }
        Ok(())
    }
}

struct Split<'a> {
    ctx: Ctx<'a>,
    slots: &'a mut [Slot],
    last: &'a mut [f32],
    cmd: &'a mut [f64],
    force: &'a mut [f64],
    pool: &'a mut Pool,
}
