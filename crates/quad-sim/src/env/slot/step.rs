//! The per-instance work of a step around physics: before it the motor command (or
//! setpoint) and the wind and external force of each instance ([`Ctx::pre`],
//! [`Ctx::pre_each`]); after it the floor's contact, the scoring, the observation row and
//! the end of an episode, autoreset included ([`Ctx::post`], [`Ctx::finish`]).

use super::{waypoints, Ctx, Slot};
use crate::batch::{QuadBatch, Quantity};
use crate::dynamics::State;
use crate::env::action::LoopState;
use crate::env::config::{ActionMode, AutoReset};
use crate::env::disturbance::delay;
use crate::env::info::SlotInfo;
use crate::env::rows::{ObsRows, Rows};
use crate::env::task::{Contact, Episode, Outcome};
use crate::error::Result;
use crate::lanes::LANES;
use crate::params::THRUST_SIGN;

impl Ctx<'_> {
    /// Before physics: the motor command (in the setpoint modes the setpoint, `action/`)
    /// and external force of one instance moving at `v` (world frame, m/s; read only when
    /// wind is on).
    #[inline(always)]
    pub(in crate::env) fn pre(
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
            let p = slot.params.as_deref().unwrap_or(self.base);
            force.copy_from_slice(&self.wind.force(p.mass * p.gravity, w, v));
        }
    }

    /// [`Ctx::pre`] instance by instance for block `b` of `batch` (its slots `block`, its
    /// `(len, 4)` action rows `actions`; `ext` the group's external forces, empty when none is
    /// set), its commands and forces (wind plus the external force) written into the batch: for
    /// what the block path's lane-wise map (`block.rs`) does not cover, and for the scalar path
    /// (`group.rs`), which steps the whole batch afterwards. In ctbr mode the rate loop steps the
    /// block's physics here ([`ActionMap::fly_block`]), with the task's floor after each
    /// physics step when `contacts` holds the block's contacts ([`Ctx::floor_substep`]).
    pub(in crate::env) fn pre_each(
        &self,
        batch: &mut QuadBatch,
        ext: &[[f64; 3]],
        b: usize,
        block: &mut [Slot],
        actions: &[f32],
        contacts: Option<&mut [Contact]>,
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
        if !self.action.steps_physics() {
            // Finite: mapped from the checked actions (`Ctx::pre`).
            self.action.command_block(batch, b, &cmd, block.len());
            return Ok(());
        }
        let mut state = [LoopState::IDLE; LANES];
        for (st, slot) in state.iter_mut().zip(block.iter()) {
            if let Some(s) = slot.rate_loop.as_deref() {
                *st = *s;
            }
        }
        let mut failed = Ok(());
        let mut floor = contacts.map(|c| {
            let failed = &mut failed;
            move |batch: &mut QuadBatch| {
                if let Err(e) = self.floor_substep(batch, b, c) {
                    *failed = Err(e);
                }
            }
        });
        let after = floor.as_mut().map(|f| f as &mut dyn FnMut(&mut QuadBatch));
        let lanes = block.len();
        self.action
            .fly_block(batch, b, &cmd, lanes, self.cfg.substeps, &mut state, after);
        failed?;
        for (st, slot) in state.iter().zip(block.iter_mut()) {
            if let Some(s) = slot.rate_loop.as_deref_mut() {
                *s = *st;
            }
        }
        Ok(())
    }

    /// The task's floor after one physics step of block `b` of `batch`, for its lanes'
    /// `contacts` (each the step's so far, `on_floor` from the last physics step): a lane at
    /// or below it is put on it, and its contact keeps the step's fastest touchdown, whether
    /// any physics step was clamped, and whether the latest ended on the floor. So no
    /// physics step starts below the floor, and a touchdown is measured at the physics step
    /// that meets it.
    pub(in crate::env) fn floor_substep(
        &self,
        batch: &mut QuadBatch,
        b: usize,
        contacts: &mut [Contact],
    ) -> Result<()> {
        for (l, acc) in contacts.iter_mut().enumerate() {
            let blk = batch.state_block(b);
            let at = |x: &[f64], c: usize| x[c * LANES + l];
            let s = State {
                p: std::array::from_fn(|c| at(blk.p, c)),
                v: std::array::from_fn(|c| at(blk.v, c)),
                r: std::array::from_fn(|c| at(blk.r, c)),
                w: std::array::from_fn(|c| at(blk.w, c)),
                m: [0.0; 4],
            };
            let Some((f, c)) = self.task.floor_contact(&s, acc.on_floor) else {
                return Ok(());
            };
            if c.clamped {
                Self::put_on_floor(batch, b * LANES + l, &f)?;
            }
            *acc = Contact {
                on_floor: c.on_floor,
                clamped: acc.clamped || c.clamped,
                touchdown: acc.touchdown.max(c.touchdown),
            };
        }
        Ok(())
    }

    /// After physics: scores instance `j` of `batch` (row `k` of `rows`) from its state `s`
    /// (motor speeds unused), writes its observation row and handles the end of its episode
    /// ([`Ctx::finish`]). `contact`: what the task's floor did during the step
    /// ([`Ctx::floor_substep`]; None without a floor). Returns `(reward, terminated,
    /// truncated)`.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(in crate::env) fn post(
        &self,
        s: &State<f64>,
        batch: &mut QuadBatch,
        j: usize,
        slot: &mut Slot,
        rows: &mut Rows<'_, '_>,
        k: usize,
        contact: Option<Contact>,
    ) -> Result<(f64, bool, bool)> {
        let contact = contact.filter(|_| !slot.info.reset);
        if let Some(c) = contact {
            slot.on_floor = c.on_floor;
        }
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
    pub(in crate::env) fn finish(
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
}
