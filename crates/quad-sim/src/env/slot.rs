//! Per-instance episode state (`Slot`) and the per-instance work of a step: starting an
//! episode, the first observation, the command and wind force before physics, and scoring,
//! observing and autoresetting after it (those two in `slot/step.rs`). Nothing here touches
//! another instance.

use super::action::{ActionMap, LoopState};
use super::config::{ActionMode, AutoReset, EnvConfig};
use super::disturbance::{randomize_params, Noise, Wind};
use super::info::SlotInfo;
use super::latency::ObsDelay;
use super::task::Task;
use crate::batch::QuadBatch;
use crate::dynamics::State;
use crate::error::Result;
use crate::params::{QuadParams, THRUST_SIGN};
use crate::rng::{integer, uniform, EnvRng};

mod step;

/// Episode state of one instance: four cache lines. The fields every step reads (without
/// wind, noise or delay) fill the first two; the rest follows. What a reset computes (start
/// state, airframe) goes straight into the group's batch, so the slot keeps no copy of it:
/// at N = 1,000,000 every byte here is a megabyte.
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
    /// Previous action in observation units.
    pub(super) obs_action: [f32; 4],
    pub(super) info: SlotInfo,
    /// Waypoints reached so far.
    pub(super) reached: u32,
    /// Oldest entry of `ring` (u16: delays are at most 10,000 steps, and the slot is full).
    pub(super) head: u16,
    /// This episode's action delay, steps: the length of `ring` in use.
    pub(super) delay: u16,
    /// Ended on the last step (next-step mode resets it on this one).
    pub(super) ended: bool,
    /// The core's terminal-observation row of this instance holds the last observation of
    /// an episode that ended on the last step (same-step mode).
    pub(super) has_terminal: bool,
    /// Task takeoff_landing: the last step ended on the floor.
    pub(super) on_floor: bool,
    /// Task takeoff_landing: the hover point was reached during the hold.
    pub(super) hover_reached: bool,
    /// Task track: sum of the squared position errors of the episode's steps, m^2; task
    /// takeoff_landing: the episode's fastest touchdown, m/s (f32 to fit beside the flags
    /// in the second cache line).
    pub(super) err2: f32,
    pub(super) rng: EnvRng,
    pub(super) wind_mean: [f64; 3],
    pub(super) gust: [f64; 3],
    /// Delay line of motor commands (`action_delay` entries).
    pub(super) ring: Box<[[f64; 4]]>,
    /// This episode's waypoints (task waypoint without a configured list).
    pub(super) waypoints: Vec<[f64; 3]>,
    /// This episode's airframe under domain randomisation (None: the base airframe).
    pub(super) params: Option<Box<QuadParams>>,
    /// The delay line of observations under `obs_delay` (None without).
    pub(super) obs_delay: Option<Box<ObsDelay>>,
    /// Action mode ctbr with `rate_integral_gain` or `setpoint_delay`: the rate loop's state
    /// between steps (None without).
    pub(super) rate_loop: Option<Box<LoopState>>,
}

impl Slot {
    /// A fresh slot drawing from `rng`, for airframe `base`, with its motor-command delay
    /// line `ring`, its (empty) waypoint list, its observation delay line and, when
    /// `rate_loop`, room for the rate loop's state.
    pub(super) fn new(
        rng: EnvRng,
        base: &QuadParams,
        ring: Vec<[f64; 4]>,
        waypoints: Vec<[f64; 3]>,
        obs_delay: Option<Box<ObsDelay>>,
        rate_loop: bool,
    ) -> Self {
        Self {
            rng,
            step: 0,
            reached: 0,
            ended: false,
            has_terminal: false,
            on_floor: false,
            hover_reached: false,
            err2: 0.0,
            a_cur: [0.0; 4],
            a_prev: [0.0; 4],
            obs_action: [0.0; 4],
            hover_speed: base.hover_speed(),
            wind_mean: [0.0; 3],
            gust: [0.0; 3],
            head: 0,
            delay: ring.len() as u16,
            info: SlotInfo::default(),
            ring: ring.into_boxed_slice(),
            waypoints,
            params: None,
            obs_delay,
            rate_loop: rate_loop.then(|| Box::new(LoopState::IDLE)),
        }
    }
}

impl AsRef<SlotInfo> for Slot {
    #[inline(always)]
    fn as_ref(&self) -> &SlotInfo {
        &self.info
    }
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

/// Tests: every step takes the scalar path (the reference the lane path must match).
#[cfg(test)]
pub(super) static SCALAR_ONLY: std::sync::atomic::AtomicBool =
    std::sync::atomic::AtomicBool::new(false);

/// Everything the per-instance work reads: shared, immutable during a parallel phase.
pub(super) struct Ctx<'a> {
    pub(super) cfg: &'a EnvConfig,
    pub(super) base: &'a QuadParams,
    pub(super) action: &'a ActionMap,
    pub(super) task: &'a Task,
    pub(super) wind: &'a Wind,
    pub(super) noise: &'a Noise,
    /// The external force set on each instance, world frame, N (empty: none set).
    pub(super) ext_force: &'a [[f64; 3]],
    pub(super) autoreset: AutoReset,
    pub(super) max_steps: u64,
    pub(super) w_max: f64,
    pub(super) obs_dim: usize,
}

impl Ctx<'_> {
    /// Starts a new episode in `slot`: draws (in this order) the airframe, the waypoints,
    /// the start state, the mean wind, the initial gust and the action delay (for a range of
    /// delays), and returns the start state,
    /// which the caller writes into the batch with [`Ctx::install`]. Leaves `slot.info`
    /// alone.
    pub(super) fn begin_episode(&self, slot: &mut Slot) -> State<f64> {
        let dr = &self.cfg.domain_randomization;
        if dr.enabled() {
            let p = randomize_params(self.base, dr, &mut slot.rng);
            // Reuse the box: no allocation per reset after the first.
            match slot.params.as_deref_mut() {
                Some(b) => *b = p,
                None => slot.params = Some(Box::new(p)),
            }
        }
        let params = slot.params.as_deref().unwrap_or(self.base);
        let hover = params.hover_speeds();
        slot.hover_speed = params.hover_speed();
        self.task
            .sample_waypoints(&mut slot.rng, &mut slot.waypoints);
        let start = self.task.sample_start(&mut slot.rng, hover);
        slot.wind_mean = self.wind.sample_mean(&mut slot.rng);
        slot.gust = self.wind.initial_gust(&mut slot.rng);
        // A one-value range is the fixed delay the slot's ring was made for: no draw.
        slot.delay = draw_delay(
            &mut slot.rng,
            self.cfg.action_delay_min,
            self.cfg.action_delay,
        ) as u16;
        slot.step = 0;
        slot.reached = 0;
        slot.err2 = 0.0;
        slot.on_floor = start.p[2] <= 0.0;
        slot.hover_reached = false;
        slot.ended = false;
        slot.a_cur = [0.0; 4];
        slot.a_prev = [0.0; 4];
        // Before the episode the policy "sent" the hover action, mapped as any action is: in
        // rad_s mode the nominal airframe's hover speeds, which reveal nothing of a
        // randomised airframe; in normalized mode 0, this airframe's own hover speeds.
        let sent = match self.cfg.action_mode {
            ActionMode::Normalized => hover,
            ActionMode::RadS => self.base.hover_speeds(),
            ActionMode::Ctbr | ActionMode::ThrustTorque => self.action.hover_setpoint(),
        };
        match self.cfg.action_mode {
            ActionMode::Normalized | ActionMode::Ctbr | ActionMode::ThrustTorque => {
                slot.obs_action = [0.0; 4]
            }
            ActionMode::RadS => {
                slot.obs_action = sent.map(|w| (w / self.w_max) as f32);
                let wh = slot.hover_speed;
                slot.a_prev = std::array::from_fn(|k| (THRUST_SIGN[k] * sent[k] - wh) / self.w_max);
            }
        }
        slot.ring.fill(sent);
        slot.head = 0;
        if let Some(st) = slot.rate_loop.as_deref_mut() {
            // Drawn last, so that a range leaves every other draw as it was.
            let delay = draw_delay(
                &mut slot.rng,
                self.cfg.setpoint_delay_min,
                self.cfg.setpoint_delay,
            );
            *st = LoopState::start(sent, delay as u16);
        }
        start
    }

    /// Writes the start state `start` of the episode just begun in `slot` (instance `j` of
    /// `batch`), its airframe under domain randomisation, its motor command, a zero
    /// external force and the battery's starting charge (drawn here for a range) into the
    /// batch.
    pub(super) fn install(
        &self,
        batch: &mut QuadBatch,
        j: usize,
        slot: &mut Slot,
        start: &State<f64>,
    ) -> Result<()> {
        if let Some(p) = slot.params.as_deref() {
            batch.set_params(j, p)?;
        }
        // Unchecked: a start state drawn from the validated config is finite and a rotation
        // (the checks were a fifth of a reset).
        batch.put_start(j, start);
        let [lo, hi] = self.cfg.battery_charge;
        if lo < hi {
            batch.set_charge(j, uniform(&mut slot.rng, lo, hi))?;
        } else if lo < 1.0 {
            batch.set_charge(j, lo)?;
        }
        Ok(())
    }

    /// Writes the first observation of the episode just begun in `slot` from `start` into
    /// `row` and `last`, and its info.
    pub(super) fn first_obs(
        &self,
        slot: &mut Slot,
        start: &State<f64>,
        row: &mut [f32],
        last: &mut [f32],
        reset_flag: bool,
    ) {
        let wps = waypoints(self.task, &slot.waypoints);
        let mut o = self.task.observe(start, wps, 0, 0);
        let distance = (o[0] * o[0] + o[1] * o[1] + o[2] * o[2]).sqrt() as f32;
        self.noise.apply(&mut o, &mut slot.rng);
        self.task
            .write_obs(row, last, &o, slot.obs_action, wps, 0, 0);
        if let Some(d) = slot.obs_delay.as_deref_mut() {
            d.fill(row);
        }
        slot.info = SlotInfo {
            success: false,
            crashed: false,
            distance,
            waypoint_index: 0,
            episode_step: 0,
            reset: reset_flag,
        };
    }

    /// Writes the current observation of the instance in `slot`, in state `s`, into `row`
    /// again: the same values as when it was returned, for a core without noise (whose
    /// observations are a function of state and slot).
    pub(super) fn observe_again(&self, slot: &Slot, s: &State<f64>, row: &mut [f32]) {
        debug_assert!(!self.noise.enabled());
        let wps = waypoints(self.task, &slot.waypoints);
        let reached = slot.reached as usize;
        let o = self.task.observe(s, wps, reached, slot.step);
        self.task
            .write_obs(row, &mut [], &o, slot.obs_action, wps, reached, slot.step);
    }

    /// Begins a new episode of instance `j` (in `slot`): [`Ctx::begin_episode`], its first
    /// observation into `row` and `last` ([`Ctx::first_obs`], `reset_flag` its info's
    /// `reset`) and its start state into the batch ([`Ctx::install`]).
    pub(super) fn start_episode(
        &self,
        batch: &mut QuadBatch,
        j: usize,
        slot: &mut Slot,
        rows: (&mut [f32], &mut [f32]),
        reset_flag: bool,
    ) -> Result<()> {
        self.start_episode_with(batch, j, slot, rows, reset_flag, |_| {})
    }

    /// [`Ctx::start_episode`] with the drawn start state changed by `edit` (checked by the
    /// caller to stay finite and a rotation) before it is observed and installed.
    pub(super) fn start_episode_with(
        &self,
        batch: &mut QuadBatch,
        j: usize,
        slot: &mut Slot,
        (row, last): (&mut [f32], &mut [f32]),
        reset_flag: bool,
        edit: impl FnOnce(&mut State<f64>),
    ) -> Result<()> {
        let mut start = self.begin_episode(slot);
        edit(&mut start);
        self.first_obs(slot, &start, row, last, reset_flag);
        self.install(batch, j, slot, &start)
    }

    /// The external forces of the `m` instances from instance `first` of the core (empty
    /// when none is set).
    #[inline]
    pub(super) fn group_forces(&self, first: usize, m: usize) -> &[[f64; 3]] {
        if self.ext_force.is_empty() {
            &[]
        } else {
            &self.ext_force[first..first + m]
        }
    }

    /// True when a step may run block by block (`block.rs`): task hover without observation
    /// noise or delay.
    pub(super) fn lane_scoring(&self) -> bool {
        #[cfg(test)]
        if SCALAR_ONLY.load(std::sync::atomic::Ordering::Relaxed) {
            return false;
        }
        self.task.lane_scoring() && !self.noise.enabled() && self.cfg.obs_delay == 0
    }
}

/// A delay of `hi` steps, or one drawn uniformly from `lo..=hi` for a range `Some(lo)`
/// with `lo < hi` (a one-value range draws nothing).
fn draw_delay(rng: &mut EnvRng, lo: Option<usize>, hi: usize) -> usize {
    match lo.filter(|&lo| lo < hi) {
        Some(lo) => integer(rng, lo, hi),
        None => hi,
    }
}

#[cfg(test)]
mod tests {
    use super::Slot;

    #[test]
    fn slot_is_four_cache_lines() {
        // The memory of a large batch scales with it: a fifth line is 64 bytes more per
        // instance.
        assert_eq!(std::mem::size_of::<Slot>(), 256);
        assert_eq!(std::mem::align_of::<Slot>(), 64);
    }
}
