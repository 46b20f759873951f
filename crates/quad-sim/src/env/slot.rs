//! Per-instance episode state (`Slot`) and the per-instance work of a step: starting an
//! episode, the first observation, the command and wind force before physics, and scoring,
//! observing and autoresetting after it. Nothing here touches another instance.

use super::action::ActionMap;
use super::config::{ActionMode, AutoReset, EnvConfig};
use super::disturbance::{delay, randomize_params, Noise, Wind};
use super::info::SlotInfo;
use super::latency::ObsDelay;
use super::rows::{ObsRows, Rows};
use super::task::{Contact, Episode, Outcome, Task};
use crate::batch::{QuadBatch, Quantity};
use crate::dynamics::State;
use crate::error::Result;
use crate::lanes::LANES;
use crate::params::{QuadParams, THRUST_SIGN};
use crate::rng::{integer, uniform, EnvRng};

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
    /// Weight `M g` of this instance's airframe, N.
    pub(super) weight: f64,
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
}

impl Slot {
    /// A fresh slot drawing from `rng`, for airframe `base`, with its motor-command delay
    /// line `ring`, its (empty) waypoint list and its observation delay line.
    pub(super) fn new(
        rng: EnvRng,
        base: &QuadParams,
        ring: Vec<[f64; 4]>,
        waypoints: Vec<[f64; 3]>,
        obs_delay: Option<Box<ObsDelay>>,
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
            weight: base.mass * base.gravity,
            wind_mean: [0.0; 3],
            gust: [0.0; 3],
            head: 0,
            delay: ring.len() as u16,
            info: SlotInfo::default(),
            ring: ring.into_boxed_slice(),
            waypoints,
            params: None,
            obs_delay,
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
        slot.weight = params.mass * params.gravity;
        self.task
            .sample_waypoints(&mut slot.rng, &mut slot.waypoints);
        let start = self.task.sample_start(&mut slot.rng, hover);
        slot.wind_mean = self.wind.sample_mean(&mut slot.rng);
        slot.gust = self.wind.initial_gust(&mut slot.rng);
        // A one-value range is the fixed delay the slot's ring was made for: no draw.
        let hi = self.cfg.action_delay;
        if let Some(lo) = self.cfg.action_delay_min.filter(|&lo| lo < hi) {
            slot.delay = integer(&mut slot.rng, lo, hi) as u16;
        }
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

    /// Before physics: the motor command (in the setpoint modes the setpoint, `action/`)
    /// and external force of one instance moving at `v` (world frame, m/s; read only when
    /// wind is on).
    #[inline(always)]
    pub(super) fn pre(
        &self,
        v: [f64; 3],
        slot: &mut Slot,
        action: &[f32],
        cmd: &mut [f64],
        force: &mut [f64],
    ) {
        if self.autoreset == AutoReset::NextStep && slot.ended {
            // The action is ignored: the episode begins in `post`, which overwrites whatever
            // the physics step made of this instance.
            slot.info.reset = true;
            let wh = slot.hover_speed;
            cmd.copy_from_slice(&match self.cfg.action_mode {
                ActionMode::Ctbr | ActionMode::ThrustTorque => self.action.hover_setpoint(),
                _ => THRUST_SIGN.map(|s| s * wh),
            });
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
                ActionMode::Ctbr | ActionMode::ThrustTorque => {
                    let a = x.clamp(-1.0, 1.0);
                    c[k] = self.action.setpoint(k, a);
                    slot.a_cur[k] = a;
                    slot.obs_action[k] = a as f32;
                }
            }
        }
        if self.cfg.action_delay > 0 {
            let ring = &mut slot.ring[..slot.delay as usize];
            cmd.copy_from_slice(&delay(ring, &mut slot.head, c));
        } else {
            cmd.copy_from_slice(&c);
        }
        if self.wind.enabled() {
            // The wind of this step holds from its start, episode time `step / control_hz`.
            let t = if self.wind.timed() {
                slot.step as f64 / self.cfg.control_hz
            } else {
                0.0
            };
            self.wind.advance_gust(&mut slot.gust, &mut slot.rng, t);
            let w = self.wind.velocity(slot.wind_mean, slot.gust, t);
            force.copy_from_slice(&self.wind.force(slot.weight, w, v));
        }
    }

    /// [`Ctx::pre`] instance by instance for block `b` of `batch` (its slots `block`, its
    /// `(len, 4)` action rows `actions`; `ext` the group's external forces, empty when none is
    /// set), its commands and forces (wind plus the external force) written into the batch: for
    /// what the block path's lane-wise map (`block.rs`) does not cover, and for the scalar path
    /// (`group.rs`), which steps the whole batch afterwards. In ctbr mode the rate loop steps the
    /// block's physics here ([`ActionMap::command_block`]).
    pub(super) fn pre_each(
        &self,
        batch: &mut QuadBatch,
        ext: &[[f64; 3]],
        b: usize,
        block: &mut [Slot],
        actions: &[f32],
    ) -> Result<()> {
        let wind = self.wind.enabled();
        let mut cmd = [[0.0; LANES]; 4];
        for (l, slot) in block.iter_mut().enumerate() {
            let j = b * LANES + l;
            let (mut c, mut f) = ([0.0; 4], [0.0; 3]);
            // The velocity at the start of the step: this block is not stepped yet.
            let v = if wind { batch.velocity(j) } else { [0.0; 3] };
            self.pre(v, slot, &actions[4 * l..4 * l + 4], &mut c, &mut f);
            if let Some(&e) = ext.get(j) {
                // Set again each step: a reset clears the batch's force.
                f = if wind {
                    [f[0] + e[0], f[1] + e[1], f[2] + e[2]]
                } else {
                    e
                };
            }
            if wind || !ext.is_empty() {
                batch.set_external_force(j, f)?;
            }
            for q in 0..4 {
                cmd[q][l] = c[q];
            }
        }
        // Finite: mapped from the checked actions (`Ctx::pre`).
        self.action
            .command_block(batch, b, &cmd, block.len(), self.cfg.substeps);
        Ok(())
    }

    /// After physics: scores instance `j` of `batch` (row `k` of `rows`) from its state `s`
    /// (motor speeds unused), writes its observation row and handles the end of its episode
    /// ([`Ctx::finish`]). Returns `(reward, terminated, truncated)`.
    #[inline(always)]
    pub(super) fn post(
        &self,
        s: &State<f64>,
        batch: &mut QuadBatch,
        j: usize,
        slot: &mut Slot,
        rows: &mut Rows<'_, '_>,
        k: usize,
    ) -> Result<(f64, bool, bool)> {
        // Only a task with a floor copies the state, to put it on the floor.
        let floored;
        let contact = if slot.info.reset {
            None
        } else {
            self.task.floor_contact(s, slot.on_floor)
        };
        let (s, contact) = match contact {
            Some((f, c)) => {
                if c.clamped {
                    Self::put_on_floor(batch, j, &f)?;
                }
                slot.on_floor = c.on_floor;
                floored = f;
                (&floored, Some(c))
            }
            None => (s, None),
        };
        self.finish(batch, j, slot, rows, k, |slot, rows| {
            let wps = waypoints(self.task, &slot.waypoints);
            let step = slot.step;
            let mut ep = Episode {
                waypoints: wps,
                reached: slot.reached as usize,
                err2: slot.err2,
                hover_reached: slot.hover_reached,
                contact: contact.unwrap_or(Contact::NONE),
            };
            let out = self.task.score(s, step, &mut ep, &slot.a_cur, &slot.a_prev);
            let reached = ep.reached;
            slot.reached = reached as u32;
            slot.err2 = ep.err2;
            slot.hover_reached = ep.hover_reached;
            let mut o = self.task.observe(s, wps, reached, step);
            let distance = (o[0] * o[0] + o[1] * o[1] + o[2] * o[2]).sqrt() as f32;
            self.noise.apply(&mut o, &mut slot.rng);
            let r = rows.obs_rows(k, self.obs_dim);
            match slot.obs_delay.as_deref_mut() {
                None => self
                    .task
                    .write_obs(r.row, r.last, &o, slot.obs_action, wps, reached, step),
                Some(d) => {
                    self.task
                        .write_obs(r.row, &mut [], &o, slot.obs_action, wps, reached, step);
                    d.shift(r.row);
                    if !r.last.is_empty() {
                        r.last.copy_from_slice(r.row);
                    }
                }
            }
            (out, distance, wps.len())
        })
    }

    /// Writes the floor's correction of instance `j`'s state `s` (finite: the floor only
    /// moves finite states) into `batch`, motor speeds and attitude untouched.
    #[inline(never)]
    fn put_on_floor(batch: &mut QuadBatch, j: usize, s: &State<f64>) -> Result<()> {
        batch.write(Quantity::Position, Some(&[j]), &s.p)?;
        batch.write(Quantity::Velocity, Some(&[j]), &s.v)?;
        batch.write(Quantity::BodyRates, Some(&[j]), &s.w)
    }

    /// The per-instance end of a step of instance `j` of `batch` (row `k` of `rows`), for the
    /// scalar path ([`Ctx::post`]) and the block path (`block.rs`) alike: the next-step
    /// autoreset of an episode that ended on the last step, or the step counted, scored by
    /// `score` (which writes the observation row, if not written yet, and returns the
    /// outcome, the distance to the target in m and the episode's number of waypoints),
    /// recorded ([`Ctx::record`]) and the end of the episode handled ([`Ctx::end_episode`]).
    /// Returns `(reward, terminated, truncated)`.
    #[inline(always)]
    pub(super) fn finish(
        &self,
        batch: &mut QuadBatch,
        j: usize,
        slot: &mut Slot,
        rows: &mut Rows<'_, '_>,
        k: usize,
        score: impl FnOnce(&mut Slot, &mut Rows<'_, '_>) -> (Outcome, f32, usize),
    ) -> Result<(f64, bool, bool)> {
        slot.has_terminal = false;
        if slot.info.reset {
            // Next-step autoreset: the episode that ended on the last step begins here.
            let r = rows.obs_rows(k, self.obs_dim);
            self.start_episode(batch, j, slot, (r.row, r.last), true)?;
            return Ok((0.0, false, false));
        }
        slot.step += 1;
        let (out, distance, num_waypoints) = score(slot, rows);
        let (terminated, truncated) = self.record(slot, &out, distance, num_waypoints);
        if terminated || truncated {
            self.end_episode(batch, j, slot, rows.obs_rows(k, self.obs_dim))?;
        }
        Ok((out.reward, terminated, truncated))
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

    /// Records a scored step (`out`, the distance to the target in m, the episode's
    /// `num_waypoints`) in `slot`, whose step count is already advanced: the previous action
    /// and the info. Returns `(terminated, truncated)`.
    #[inline(always)]
    fn record(
        &self,
        slot: &mut Slot,
        out: &Outcome,
        distance: f32,
        num_waypoints: usize,
    ) -> (bool, bool) {
        slot.a_prev = slot.a_cur;
        let terminated = out.crashed;
        let truncated = !terminated && self.max_steps > 0 && slot.step >= self.max_steps;
        slot.info = SlotInfo {
            success: out.success,
            crashed: out.crashed,
            distance,
            waypoint_index: (slot.reached as usize).min(num_waypoints - 1) as i32,
            episode_step: slot.step.min(i32::MAX as u64) as i32,
            reset: false,
        };
        (terminated, truncated)
    }

    /// The episode of instance `j` (in `slot`, its observation already in `rows.row`) ended
    /// on this step: marks it for next-step autoreset, or in same-step mode keeps the
    /// terminal observation and begins the next episode (the info stays this step's).
    #[inline(always)]
    fn end_episode(
        &self,
        batch: &mut QuadBatch,
        j: usize,
        slot: &mut Slot,
        rows: ObsRows<'_>,
    ) -> Result<()> {
        match self.autoreset {
            AutoReset::NextStep => slot.ended = true,
            AutoReset::SameStep => {
                rows.terminal.copy_from_slice(rows.row);
                slot.has_terminal = true;
                let info = slot.info;
                self.start_episode(batch, j, slot, (rows.row, rows.last), false)?;
                slot.info = info;
            }
            AutoReset::Disabled => {}
        }
        Ok(())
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
