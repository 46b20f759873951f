//! Instances in groups of [`GROUP`], each group with its own single-threaded [`QuadBatch`].
//! A step runs group by group, the groups split into one run per thread: commands, physics,
//! observations and resets of one group happen together while its data is in cache, and the
//! only thread pool is the core's (no hand-over between two pools per step).
//!
//! The grouping is fixed by `GROUP`, not by the thread count, and the physics of an instance
//! does not depend on its batch or lane, so results are bitwise independent of N and threads.
//! Buffers are split with `split_at_mut` along group boundaries: no locks, no unsafe code
//! (the lane path's AVX2 loops, `block.rs`, hold the only intrinsics).

use super::slot::{Ctx, ObsRows, Slot, SlotInfo};
use super::{GivenStart, InfoRows};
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
    pub(super) obs: &'a mut [f32],
    /// The core's copy of the observation rows (empty when it keeps none).
    pub(super) last: &'a mut [f32],
    /// Terminal-observation rows (same-step mode; empty otherwise).
    pub(super) terminal: &'a mut [f32],
    pub(super) reward: &'a mut [f64],
    pub(super) terminated: &'a mut [bool],
    pub(super) truncated: &'a mut [bool],
    /// The step's diagnostics, when the caller asked for them.
    pub(super) info: Option<InfoRows<'a>>,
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

/// Splits optional rows (empty when the core keeps none) after `at` values.
fn split_rows(rows: &mut [f32], at: usize) -> (&mut [f32], &mut [f32]) {
    rows.split_at_mut(if rows.is_empty() { 0 } else { at })
}

impl Split for StepRows<'_> {
    fn len(&self) -> usize {
        self.slots.len()
    }
    /// `mid` is a multiple of [`GROUP`].
    fn split_at(self, mid: usize) -> (Self, Self) {
        let od = self.obs.len() / self.slots.len().max(1);
        let (b0, b1) = self.batches.split_at_mut(mid / GROUP);
        let (s0, s1) = self.slots.split_at_mut(mid);
        let (a0, a1) = self.actions.split_at(mid * 4);
        let (o0, o1) = self.obs.split_at_mut(mid * od);
        let (l0, l1) = split_rows(self.last, mid * od);
        let (x0, x1) = split_rows(self.terminal, mid * od);
        let (r0, r1) = self.reward.split_at_mut(mid);
        let (t0, t1) = self.terminated.split_at_mut(mid);
        let (u0, u1) = self.truncated.split_at_mut(mid);
        let (i0, i1) = match self.info {
            Some(i) => {
                let (a, b) = i.split_at(mid);
                (Some(a), Some(b))
            }
            None => (None, None),
        };
        (
            StepRows {
                batches: b0,
                slots: s0,
                actions: a0,
                obs: o0,
                last: l0,
                terminal: x0,
                reward: r0,
                terminated: t0,
                truncated: u0,
                info: i0,
            },
            StepRows {
                batches: b1,
                slots: s1,
                actions: a1,
                obs: o1,
                last: l1,
                terminal: x1,
                reward: r1,
                terminated: t1,
                truncated: u1,
                info: i1,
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
        let (b0, b1) = self.batches.split_at_mut(mid / GROUP);
        let (s0, s1) = self.slots.split_at_mut(mid);
        let (o0, o1) = self.obs.split_at_mut(mid * od);
        let (l0, l1) = split_rows(self.last, mid * od);
        let (m0, m1) = match self.mask {
            Some(m) => {
                let (a, b) = m.split_at(mid);
                (Some(a), Some(b))
            }
            None => (None, None),
        };
        let (g0, g1) = match self.given {
            Some((g, rank)) => {
                let (a, b) = rank.split_at(mid);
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
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch {
        p: vec![0.0; 3 * GROUP],
        v: vec![0.0; 3 * GROUP],
        rot: vec![0.0; 9 * GROUP],
        w: vec![0.0; 3 * GROUP],
    });
}

fn step_with(
    ctx: &Ctx<'_>,
    start: usize,
    mut r: StepRows<'_>,
    scratch: &mut Scratch,
) -> Result<()> {
    let Scratch { p, v, rot, w } = scratch;
    for (g, batch) in r.batches.iter_mut().enumerate() {
        let lo = g * GROUP;
        let m = batch.len();
        let slots = &mut r.slots[lo..lo + m];
        let actions = &r.actions[4 * lo..4 * (lo + m)];
        let ext = ctx.group_forces(start + lo, m);
        let mut rows = Rows {
            obs: r.obs,
            last: r.last,
            terminal: r.terminal,
            reward: r.reward,
            terminated: r.terminated,
            truncated: r.truncated,
            info: r.info.as_mut(),
        };
        if ctx.lane_scoring() {
            super::block::step_blocks(ctx, batch, lo, ext, slots, actions, rows)?;
            continue;
        }
        for (b, block) in slots.chunks_mut(LANES).enumerate() {
            let j0 = b * LANES;
            let rows = &actions[4 * j0..4 * (j0 + block.len())];
            super::block::pre_each(ctx, batch, ext, b, block, rows)?;
        }
        if ctx.action.steps_physics() {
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
            let out = ctx.post(&s, batch, j, slot, &mut rows, k)?;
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

/// What the steps of one block returned, lane by lane (see [`Rows::put_block`]).
#[derive(Default)]
pub(super) struct BlockOut {
    pub(super) reward: [f64; LANES],
    pub(super) terminated: [bool; LANES],
    pub(super) truncated: [bool; LANES],
}

/// The output rows of a [`StepRows`], borrowed beside its batches and slots.
pub(super) struct Rows<'r, 'a> {
    obs: &'r mut [f32],
    last: &'r mut [f32],
    terminal: &'r mut [f32],
    reward: &'r mut [f64],
    terminated: &'r mut [bool],
    truncated: &'r mut [bool],
    info: Option<&'r mut InfoRows<'a>>,
}

impl Rows<'_, '_> {
    /// Instance `k`'s observation row, and its copy and terminal-observation rows (empty
    /// when the core keeps none).
    #[inline(always)]
    pub(super) fn obs_rows(&mut self, k: usize, od: usize) -> ObsRows<'_> {
        ObsRows {
            row: &mut self.obs[k * od..(k + 1) * od],
            last: row_of(self.last, k, od),
            terminal: row_of(self.terminal, k, od),
        }
    }

    /// The observation rows of instances `k0 .. k0 + n`, and the core's copy of them (empty
    /// when it keeps none).
    #[inline(always)]
    pub(super) fn obs_block(&mut self, k0: usize, n: usize, od: usize) -> (&mut [f32], &mut [f32]) {
        let at = k0 * od..(k0 + n) * od;
        (&mut self.obs[at.clone()], rows_at(self.last, at))
    }

    /// [`Rows::put`] for the instances `k0 ..` of `slots` (a block, or its start), `out`
    /// holding what each step returned: one copy per output rather than one bounds-checked
    /// store per instance.
    #[inline(always)]
    pub(super) fn put_block(&mut self, k0: usize, out: &BlockOut, slots: &[Slot]) {
        #[inline(always)]
        fn put<T: Copy>(rows: &mut [T], k0: usize, x: &[T; LANES], n: usize) {
            match <&mut [T; LANES]>::try_from(&mut rows[k0..k0 + n]) {
                // A whole block: a fixed-size copy, inline (a `memcpy` call otherwise).
                Ok(rows) => *rows = *x,
                Err(_) => rows[k0..k0 + n].copy_from_slice(&x[..n]),
            }
        }
        let n = slots.len();
        put(self.reward, k0, &out.reward, n);
        put(self.terminated, k0, &out.terminated, n);
        put(self.truncated, k0, &out.truncated, n);
        if let Some(info) = self.info.as_mut() {
            info.set_block(k0, slots);
        }
    }

    /// Records what instance `k`'s step returned, `(reward, terminated, truncated)`, and
    /// its info when the caller asked for it.
    #[inline(always)]
    pub(super) fn put(
        &mut self,
        k: usize,
        (reward, terminated, truncated): (f64, bool, bool),
        i: &SlotInfo,
    ) {
        self.reward[k] = reward;
        self.terminated[k] = terminated;
        self.truncated[k] = truncated;
        if let Some(info) = self.info.as_mut() {
            info.set(k, i);
        }
    }
}

/// Row `k` of optional rows (empty when the core keeps none).
#[inline]
fn row_of(rows: &mut [f32], k: usize, od: usize) -> &mut [f32] {
    rows_at(rows, k * od..(k + 1) * od)
}

/// The values `at` of optional rows (empty when the core keeps none).
#[inline(always)]
fn rows_at(rows: &mut [f32], at: std::ops::Range<usize>) -> &mut [f32] {
    if rows.is_empty() {
        &mut []
    } else {
        &mut rows[at]
    }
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
