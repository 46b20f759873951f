//! Per-instance episode state (`Slot`) and the per-instance work of a step: starting an
//! episode, the first observation, the command and wind force before physics, and scoring,
//! observing and autoresetting after it. Nothing here touches another instance.

use super::config::{ActionMode, AutoReset, EnvConfig};
use super::disturbance::{delay, randomize_params, Noise, Wind};
use super::task::{Task, OBS_DIM_WAYPOINT};
use crate::dynamics::State;
use crate::params::{QuadParams, THRUST_SIGN};
use crate::rng::EnvRng;

/// What one instance did on the last step (see [`super::StepInfo`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(super) struct SlotInfo {
    pub(super) success: bool,
    pub(super) crashed: bool,
    pub(super) distance: f32,
    pub(super) waypoint_index: i32,
    pub(super) episode_step: i32,
    pub(super) reset: bool,
}

/// Episode state of one instance, aligned to a cache line. The fields every step reads
/// (without wind, noise or delay) fill the first two lines; the rest follows, and what only a
/// reset touches lives behind `cold`.
#[derive(Debug, Clone)]
#[repr(C, align(64))]
pub(super) struct Slot {
    /// This step's action and the previous one, normalized units (0 = hover).
    pub(super) a_cur: [f64; 4],
    pub(super) a_prev: [f64; 4],
    /// Hover speed of this instance's airframe, rad/s.
    pub(super) hover_speed: f64,
    /// Env steps taken in the current episode.
    pub(super) step: u64,
    /// Waypoints reached so far.
    pub(super) reached: usize,
    /// Previous action in observation units.
    pub(super) obs_action: [f32; 4],
    pub(super) info: SlotInfo,
    /// Ended on the last step (next-step mode resets it on this one).
    pub(super) ended: bool,
    /// `cold.start` (and `cold.params`) wait to be written into the batch.
    pub(super) apply: bool,
    /// `cold.terminal_obs` holds the last observation of an episode that ended on the last
    /// step.
    pub(super) has_terminal: bool,
    pub(super) rng: EnvRng,
    /// Weight `M g` of this instance's airframe, N.
    pub(super) weight: f64,
    /// Oldest entry of `ring`.
    pub(super) head: usize,
    pub(super) wind_mean: [f64; 3],
    pub(super) gust: [f64; 3],
    /// Delay line of motor commands (`action_delay` entries).
    pub(super) ring: Vec<[f64; 4]>,
    /// This episode's waypoints (task waypoint without a configured list).
    pub(super) waypoints: Vec<[f64; 3]>,
    pub(super) cold: Box<Cold>,
}

/// The waypoint list an instance flies: the task's fixed list, or its own `drawn` one (only
/// then is `drawn` read).
#[inline]
// `&Vec`, not a slice: the coercion would read the Vec's pointer and length (on a cold cache
// line of the slot) even when the fixed list is used.
#[allow(clippy::ptr_arg)]
pub(super) fn waypoints<'a>(task: &'a Task, drawn: &'a Vec<[f64; 3]>) -> &'a [[f64; 3]] {
    match task.fixed_waypoints() {
        Some(w) => w,
        None => drawn,
    }
}

/// The parts of a slot only resets touch.
#[derive(Debug, Clone)]
pub(super) struct Cold {
    pub(super) params: QuadParams,
    pub(super) start: State<f64>,
    pub(super) terminal_obs: [f32; OBS_DIM_WAYPOINT],
}

/// Everything the per-instance work reads: shared, immutable during a parallel phase.
pub(super) struct Ctx<'a> {
    pub(super) cfg: &'a EnvConfig,
    pub(super) base: &'a QuadParams,
    pub(super) task: &'a Task,
    pub(super) wind: &'a Wind,
    pub(super) noise: &'a Noise,
    pub(super) autoreset: AutoReset,
    pub(super) max_steps: u64,
    pub(super) w_max: f64,
    pub(super) obs_dim: usize,
}

impl Ctx<'_> {
    /// Starts a new episode in `slot`: draws (in this order) the airframe, the waypoints,
    /// the start state, the mean wind and the initial gust. Leaves `slot.info` alone.
    pub(super) fn begin_episode(&self, slot: &mut Slot) {
        let dr = &self.cfg.domain_randomization;
        if dr.enabled() {
            slot.cold.params = randomize_params(self.base, dr, &mut slot.rng);
        }
        let hover = slot.cold.params.hover_speeds();
        slot.hover_speed = slot.cold.params.hover_speed();
        slot.weight = slot.cold.params.mass * slot.cold.params.gravity;
        self.task
            .sample_waypoints(&mut slot.rng, &mut slot.waypoints);
        slot.cold.start = self.task.sample_start(&mut slot.rng, hover);
        slot.wind_mean = self.wind.sample_mean(&mut slot.rng);
        slot.gust = self.wind.initial_gust(&mut slot.rng);
        slot.step = 0;
        slot.reached = 0;
        slot.ended = false;
        slot.apply = true;
        slot.a_cur = [0.0; 4];
        slot.a_prev = [0.0; 4];
        slot.obs_action = match self.cfg.action_mode {
            ActionMode::Normalized => [0.0; 4],
            ActionMode::RadS => hover.map(|w| (w / self.w_max) as f32),
        };
        slot.ring.fill(hover);
        slot.head = 0;
    }

    /// Writes the first observation of the episode just begun in `slot` into `row` and
    /// `last`, and its info.
    pub(super) fn first_obs(
        &self,
        slot: &mut Slot,
        row: &mut [f32],
        last: &mut [f32],
        reset_flag: bool,
    ) {
        let wps = waypoints(self.task, &slot.waypoints);
        let mut o = self.task.observe(&slot.cold.start, wps, 0);
        let distance = (o[0] * o[0] + o[1] * o[1] + o[2] * o[2]).sqrt() as f32;
        self.noise.apply(&mut o, &mut slot.rng);
        self.task.write_obs(row, last, &o, slot.obs_action, wps, 0);
        slot.info = SlotInfo {
            success: false,
            crashed: false,
            distance,
            waypoint_index: 0,
            episode_step: 0,
            reset: reset_flag,
        };
    }

    /// Before physics: the motor command and external force of one instance moving at `v`
    /// (world frame, m/s; read only when wind is on).
    #[inline]
    pub(super) fn pre(
        &self,
        v: [f64; 3],
        slot: &mut Slot,
        action: &[f32],
        cmd: &mut [f64],
        force: &mut [f64],
    ) {
        if self.autoreset == AutoReset::NextStep && slot.ended {
            // The action is ignored; the state is overwritten after the physics step.
            self.begin_episode(slot);
            slot.info.reset = true;
            cmd.copy_from_slice(&slot.cold.start.m);
            force.fill(0.0);
            return;
        }
        slot.info.reset = false;
        let (wh, wm) = (slot.hover_speed, self.w_max);
        let mut c = [0.0; 4];
        for k in 0..4 {
            let x = action[k] as f64;
            match self.cfg.action_mode {
                ActionMode::Normalized => {
                    let a = x.clamp(-1.0, 1.0);
                    let mag = if a >= 0.0 {
                        wh + a * (wm - wh)
                    } else {
                        wh * (1.0 + a)
                    };
                    c[k] = THRUST_SIGN[k] * mag;
                    slot.a_cur[k] = a;
                    slot.obs_action[k] = a as f32;
                }
                ActionMode::RadS => {
                    c[k] = x.clamp(-wm, wm);
                    slot.a_cur[k] = (THRUST_SIGN[k] * c[k] - wh) / wm;
                    slot.obs_action[k] = (c[k] / wm) as f32;
                }
            }
        }
        if self.cfg.action_delay > 0 {
            cmd.copy_from_slice(&delay(&mut slot.ring, &mut slot.head, c));
        } else {
            cmd.copy_from_slice(&c);
        }
        if self.wind.enabled() {
            self.wind.advance_gust(&mut slot.gust, &mut slot.rng);
            let w = [
                slot.wind_mean[0] + slot.gust[0],
                slot.wind_mean[1] + slot.gust[1],
                slot.wind_mean[2] + slot.gust[2],
            ];
            force.copy_from_slice(&self.wind.force(slot.weight, w, v));
        }
    }

    /// After physics: scores one instance in state `s` (motor speeds unused), writes its
    /// observation row into `row` and `last`, and handles the end of its episode. Returns
    /// `(reward, terminated, truncated)`.
    #[inline]
    pub(super) fn post(
        &self,
        s: &State<f64>,
        slot: &mut Slot,
        row: &mut [f32],
        last: &mut [f32],
    ) -> (f64, bool, bool) {
        slot.has_terminal = false;
        if slot.info.reset {
            self.first_obs(slot, row, last, true);
            return (0.0, false, false);
        }
        slot.step += 1;
        let wps = waypoints(self.task, &slot.waypoints);
        let out = self
            .task
            .evaluate(s, wps, &mut slot.reached, &slot.a_cur, &slot.a_prev);
        slot.a_prev = slot.a_cur;
        let mut o = self.task.observe(s, wps, slot.reached);
        let distance = (o[0] * o[0] + o[1] * o[1] + o[2] * o[2]).sqrt() as f32;
        self.noise.apply(&mut o, &mut slot.rng);
        self.task
            .write_obs(row, last, &o, slot.obs_action, wps, slot.reached);
        let terminated = out.crashed;
        let truncated = !terminated && self.max_steps > 0 && slot.step >= self.max_steps;
        slot.info = SlotInfo {
            success: out.success,
            crashed: out.crashed,
            distance,
            waypoint_index: slot.reached.min(wps.len() - 1) as i32,
            episode_step: slot.step.min(i32::MAX as u64) as i32,
            reset: false,
        };
        if terminated || truncated {
            match self.autoreset {
                AutoReset::NextStep => slot.ended = true,
                AutoReset::SameStep => {
                    slot.cold.terminal_obs[..self.obs_dim].copy_from_slice(row);
                    slot.has_terminal = true;
                    let info = slot.info;
                    self.begin_episode(slot);
                    self.first_obs(slot, row, last, false);
                    slot.info = info;
                }
                AutoReset::Disabled => {}
            }
        }
        (out.reward, terminated, truncated)
    }
}
