//! Instances in groups of [`GROUP`], each group with its own single-threaded [`QuadBatch`].
//! A step runs group by group, the groups split into one run per thread: commands, physics,
//! observations and resets of one group happen together while its data is in cache, and the
//! only thread pool is the core's (no hand-over between two pools per step).
//!
//! The grouping is fixed by `GROUP`, not by the thread count, and the physics of an instance
//! does not depend on its batch or lane, so results are bitwise independent of N and threads.
//! Buffers are split with `split_at_mut` along group boundaries: no locks, no unsafe code
//! (the lane path's AVX2 loops, `block.rs`, hold the only intrinsics).

use super::rows::{row_of, split_rows, Cut, Rows, StepOut};
use super::slot::{Ctx, Slot};
use super::start::GivenStart;
use super::task::Contact;
use crate::batch::{QuadBatch, Quantity};
use crate::dynamics::State;
use crate::error::Result;
use crate::lanes::LANES;
use crate::pool::Split;
use std::cell::RefCell;

/// Instances per group (a multiple of the batch's SIMD width).
pub(super) const GROUP: usize = 256;

/// Per-instance rows of consecutive whole groups, for one step.
pub(super) struct StepRows<'a> {
    pub(super) batches: &'a mut [QuadBatch],
    pub(super) slots: &'a mut [Slot],
    pub(super) actions: &'a [f32],
    /// The caller's rows.
    pub(super) out: StepOut<'a>,
    /// The core's copy of the observation rows (empty when it keeps none).
    pub(super) last: &'a mut [f32],
    /// Terminal-observation rows (same-step mode; empty otherwise).
    pub(super) terminal: &'a mut [f32],
}

/// Per-instance rows of consecutive whole groups, for one reset.
pub(super) struct ResetRows<'a> {
    pub(super) batches: &'a mut [QuadBatch],
    pub(super) slots: &'a mut [Slot],
    pub(super) obs: &'a mut [f32],
    pub(super) last: &'a mut [f32],
    pub(super) mask: Option<&'a [bool]>,
    /// Given start-state parts and each instance's row in them.
    pub(super) given: Option<(&'a GivenStart<'a>, &'a [usize])>,
}

impl Split for StepRows<'_> {
    fn len(&self) -> usize {
        self.slots.len()
    }
    /// `mid` is a multiple of [`GROUP`].
    fn split_at(self, mid: usize) -> (Self, Self) {
        let od = self.out.obs.len() / self.slots.len().max(1);
        let (b0, b1) = self.batches.cut(mid / GROUP);
        let (s0, s1) = self.slots.cut(mid);
        let (a0, a1) = self.actions.cut(mid * 4);
        let (o0, o1) = self.out.split_at(mid);
        let (l0, l1) = split_rows(self.last, mid * od);
        let (x0, x1) = split_rows(self.terminal, mid * od);
        (
            StepRows {
                batches: b0,
                slots: s0,
                actions: a0,
                out: o0,
                last: l0,
                terminal: x0,
            },
            StepRows {
                batches: b1,
                slots: s1,
                actions: a1,
                out: o1,
                last: l1,
                terminal: x1,
            },
        )
    }
}

impl Split for ResetRows<'_> {
    fn len(&self) -> usize {
        self.slots.len()
    }
    /// `mid` is a multiple of [`GROUP`].
    fn split_at(self, mid: usize) -> (Self, Self) {
        let od = self.obs.len() / self.slots.len().max(1);
        let (b0, b1) = self.batches.cut(mid / GROUP);
        let (s0, s1) = self.slots.cut(mid);
        let (o0, o1) = self.obs.cut(mid * od);
        let (l0, l1) = split_rows(self.last, mid * od);
        let (m0, m1) = self.mask.cut(mid);
        let (g0, g1) = match self.given {
            Some((g, rank)) => {
                let (a, b) = rank.cut(mid);
                (Some((g, a)), Some((g, b)))
            }
            None => (None, None),
        };
        (
            ResetRows {
                batches: b0,
                slots: s0,
                obs: o0,
                last: l0,
                mask: m0,
                given: g0,
            },
            ResetRows {
                batches: b1,
                slots: s1,
                obs: o1,
                last: l1,
                mask: m1,
                given: g1,
            },
        )
    }
}

/// One env step of the groups in `r`, whose first instance is instance `start` of the core.
pub(super) fn step(ctx: &Ctx<'_>, start: usize, r: StepRows<'_>) -> Result<()> {
    SCRATCH.with(|s| step_with(ctx, start, r, &mut s.borrow_mut()))
}

/// A group's state, read in bulk for the scalar path (one call per quantity instead of one
/// per instance): about 35 KB per thread, allocated and zeroed once per thread, not per step,
/// since zeroing it would dominate small batches.
struct Scratch {
    p: Vec<f64>,
    v: Vec<f64>,
    rot: Vec<f64>,
    w: Vec<f64>,
    /// What the floor did to each instance during the step (tasks with a floor).
    contacts: Vec<Contact>,
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch {
        p: vec![0.0; 3 * GROUP],
        v: vec![0.0; 3 * GROUP],
        rot: vec![0.0; 9 * GROUP],
        w: vec![0.0; 3 * GROUP],
        contacts: vec![Contact::NONE; GROUP],
    });
}

fn step_with(
    ctx: &Ctx<'_>,
    start: usize,
    mut r: StepRows<'_>,
    scratch: &mut Scratch,
) -> Result<()> {
    let Scratch {
        p,
        v,
        rot,
        w,
        contacts,
    } = scratch;
    for (g, batch) in r.batches.iter_mut().enumerate() {
        let lo = g * GROUP;
        let m = batch.len();
        let slots = &mut r.slots[lo..lo + m];
        let actions = &r.actions[4 * lo..4 * (lo + m)];
        let ext = ctx.group_forces(start + lo, m);
        let mut rows = Rows {
            obs: r.out.obs,
            last: r.last,
            terminal: r.terminal,
            reward: r.out.reward,
            terminated: r.out.terminated,
            truncated: r.out.truncated,
            info: r.out.info.as_mut(),
        };
        if ctx.lane_scoring() {
            super::block::step_blocks(ctx, batch, lo, ext, slots, actions, rows)?;
            continue;
        }
        // The floor acts after every physics step, so the step runs block by block.
        let floor = ctx.task.has_floor();
        let contacts = &mut contacts[..m];
        if floor {
            for (c, slot) in contacts.iter_mut().zip(slots.iter()) {
                *c = Contact {
                    on_floor: slot.on_floor,
                    ..Contact::NONE
                };
            }
        }
        for (b, block) in slots.chunks_mut(LANES).enumerate() {
            let j0 = b * LANES;
            let rows = &actions[4 * j0..4 * (j0 + block.len())];
            let c = floor.then(|| &mut contacts[j0..j0 + block.len()]);
            ctx.pre_each(batch, ext, b, block, rows, c)?;
        }
        if ctx.action.steps_physics() {
            batch.advance_time(ctx.cfg.substeps);
        } else if floor {
            for (b, c) in contacts.chunks_mut(LANES).enumerate() {
                for _ in 0..ctx.cfg.substeps {
                    batch.step_block(b, 1);
                    ctx.floor_substep(batch, b, c)?;
                }
            }
            batch.advance_time(ctx.cfg.substeps);
        } else {
            batch.step(ctx.cfg.substeps);
        }
        batch.read(Quantity::Position, &mut p[..3 * m]);
        batch.read(Quantity::Velocity, &mut v[..3 * m]);
        batch.read(Quantity::Rotation, &mut rot[..9 * m]);
        batch.read(Quantity::BodyRates, &mut w[..3 * m]);
        for (j, slot) in slots.iter_mut().enumerate() {
            let k = lo + j;
            let s = State {
                p: v3(p, j),
                v: v3(v, j),
                r: std::array::from_fn(|c| rot[9 * j + c]),
                w: v3(w, j),
                m: [0.0; 4],
            };
            let out = ctx.post(&s, batch, j, slot, &mut rows, k, floor.then(|| contacts[j]))?;
            rows.put(k, out, &slot.info);
        }
    }
    Ok(())
}

/// Row `j` of `(m, 3)` rows.
#[inline(always)]
fn v3(x: &[f64], j: usize) -> [f64; 3] {
    [x[3 * j], x[3 * j + 1], x[3 * j + 2]]
}

/// Resets the instances of `r` selected by its mask (all without one); instance `start + k`
/// is reseeded with `seed + start + k` when `seed` is given. Given start-state parts replace
/// the drawn ones.
pub(super) fn reset(
    ctx: &Ctx<'_>,
    start: usize,
    seed: Option<u64>,
    r: ResetRows<'_>,
) -> Result<()> {
    let od = ctx.obs_dim;
    for (g, batch) in r.batches.iter_mut().enumerate() {
        let lo = g * GROUP;
        let slots = &mut r.slots[lo..lo + batch.len()];
        for (j, slot) in slots.iter_mut().enumerate() {
            let k = lo + j;
            let row = &mut r.obs[k * od..(k + 1) * od];
            let last = row_of(r.last, k, od);
            slot.has_terminal = false;
            if r.mask.map_or(true, |m| m[k]) {
                if let Some(s) = seed {
                    slot.rng = crate::rng::stream(s, start + k);
                }
                match r.given {
                    Some((g, rank)) => {
                        let edit = |s: &mut State<f64>| g.apply(rank[k], s);
                        ctx.start_episode_with(batch, j, slot, (row, last), false, edit)?
                    }
                    None => ctx.start_episode(batch, j, slot, (row, last), false)?,
                }
            } else if last.is_empty() {
                ctx.observe_again(slot, &batch.state(j), row);
            } else {
                row.copy_from_slice(last);
            }
        }
    }
    Ok(())
}
