//! The lane path of a group step (task hover without observation noise): the instances of a
//! group taken [`LANES`] at a time, each block's commands, physics, scores, observation rows
//! and per-instance finish done together while its slots and state are in L1. The
//! arithmetic on lanes runs in loops compiled for AVX2 when the CPU has it (no FMA), so every
//! lane is bitwise what the scalar path (`group.rs`) gives its instance.

#[cfg(doc)]
use super::action::ActionMap;
use super::config::{ActionMode, AutoReset};
use super::rows::{BlockOut, Rows};
use super::slot::{Ctx, Slot};
#[cfg(target_arch = "x86_64")]
use super::task::add_motor;
use super::task::{action_sums, HoverBlock, HoverLanes, Outcome, OBS_DIM_HOVER, OBS_STATE_DIM};
use crate::batch::QuadBatch;
use crate::error::Result;
use crate::lanes::LANES;
#[cfg(target_arch = "x86_64")]
use crate::params::THRUST_SIGN;

/// One block's actions after [`Ctx::pre`], lane by lane: the action terms of the reward
/// ([`action_sums`]) and the action in observation units, component-major (component `c` of
/// lane `l` at `[c][l]`). Written in place, block after block: returned by value it was
/// copied once per block.
#[derive(Default)]
struct BlockActions {
    a2: [f64; LANES],
    d2: [f64; LANES],
    obs_action: [[f32; LANES]; 4],
}

/// One group's step (its first instance is row `lo` of `r`, `actions` its `(m, 4)` rows,
/// `ext` its external forces, empty when none is set) block by block (see the module
/// docs). Phase by phase over the whole group, each phase fetched the
/// slots and state again from L2.
pub(super) fn step_blocks(
    ctx: &Ctx<'_>,
    batch: &mut QuadBatch,
    lo: usize,
    ext: &[[f64; 3]],
    slots: &mut [Slot],
    actions: &[f32],
    mut r: Rows<'_, '_>,
) -> Result<()> {
    let od = ctx.obs_dim;
    let (mut x, mut h) = (BlockActions::default(), HoverBlock::default());
    // Task hover flies to its one fixed target.
    let num_wp = ctx.task.fixed_waypoints().map_or(1, <[_]>::len);
    let (next, len) = (slots.as_ptr(), slots.len());
    for (b, block) in slots.chunks_mut(LANES).enumerate() {
        let j0 = b * LANES;
        prefetch_slots(next, len, j0 + LANES);
        let rows = &actions[4 * j0..4 * (j0 + block.len())];
        pre_block(ctx, batch, ext, b, block, rows, &mut x)?;
        if !ctx.action.steps_physics() {
            batch.step_block(b, ctx.cfg.substeps);
        }
        let lanes = HoverLanes {
            state: batch.state_block(b),
            a2: &x.a2,
            d2: &x.d2,
        };
        ctx.task.score_hover_block(lanes, &mut h);
        // The rows first: the finish of an instance whose episode ends copies or replaces
        // its row.
        let (rows, last) = r.obs_block(lo + j0, block.len(), od);
        write_obs_block(&h, &x.obs_action, rows);
        if !last.is_empty() {
            last.copy_from_slice(rows);
        }
        // The per-instance end with the block's scores (its rows are written), the outputs
        // gathered and written per block.
        let mut out = BlockOut::default();
        for (l, slot) in block.iter_mut().enumerate() {
            let j = j0 + l;
            let scored = |_: &mut Slot, _: &mut Rows<'_, '_>| {
                let o = Outcome {
                    reward: h.reward[l],
                    crashed: h.crashed[l],
                    success: h.success[l],
                };
                (o, h.distance[l], num_wp)
            };
            (out.reward[l], out.terminated[l], out.truncated[l]) =
                ctx.finish(batch, j, slot, &mut r, lo + j, scored)?;
        }
        r.put_block(lo + j0, &out, block);
    }
    batch.advance_time(ctx.cfg.substeps);
    Ok(())
}

/// Asks for the two hot cache lines of the slots of the block starting at `j` (of `len`
/// slots at `slots`) while this block is worked on.
#[inline(always)]
fn prefetch_slots(slots: *const Slot, len: usize, j: usize) {
    #[cfg(target_arch = "x86_64")]
    for i in j..(j + LANES).min(len) {
        // SAFETY: `i < len`, so the pointer is inside the slots; a prefetch reads nothing.
        unsafe {
            use std::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
            let p = slots.add(i).cast::<i8>();
            _mm_prefetch::<_MM_HINT_T0>(p);
            _mm_prefetch::<_MM_HINT_T0>(p.add(64));
        }
    }
}

/// True when a step may map its actions lane-wise ([`pre_block`]): normalized actions, no
/// delay line, no wind, no external force.
fn lane_pre(ctx: &Ctx<'_>) -> bool {
    ctx.cfg.action_mode == ActionMode::Normalized
        && ctx.cfg.action_delay == 0
        && !ctx.wind.enabled()
        && ctx.ext_force.is_empty()
}

/// [`Ctx::pre`] for block `b` of `batch` (its slots `block`, its `(len, 4)` action rows
/// `actions`), its commands and forces written into the batch: a whole block lane-wise in
/// AVX2 where [`lane_pre`] holds, else instance by instance ([`Ctx::pre_each`]). Bitwise
/// what `pre` gives each instance either way.
#[inline]
fn pre_block(
    ctx: &Ctx<'_>,
    batch: &mut QuadBatch,
    ext: &[[f64; 3]],
    b: usize,
    block: &mut [Slot],
    actions: &[f32],
    x: &mut BlockActions,
) -> Result<()> {
    #[cfg(target_arch = "x86_64")]
    if lane_pre(ctx) && std::arch::is_x86_feature_detected!("avx2") {
        let whole = (
            <&mut [Slot; LANES]>::try_from(&mut *block),
            <&[f32; 4 * LANES]>::try_from(actions),
        );
        if let (Ok(block), Ok(rows)) = whole {
            // SAFETY: the CPU has AVX2 (checked just above).
            unsafe { avx2::pre_block(ctx, batch, b, block, rows, x) };
            return Ok(());
        }
    }
    ctx.pre_each(batch, ext, b, block, actions, None)?;
    let (mut a, mut a_prev) = ([[0.0; LANES]; 4], [[0.0; LANES]; 4]);
    for (l, slot) in block.iter().enumerate() {
        for q in 0..4 {
            a[q][l] = slot.a_cur[q];
            a_prev[q][l] = slot.a_prev[q];
            x.obs_action[q][l] = slot.obs_action[q];
        }
    }
    (x.a2, x.d2) = action_sums(&a, &a_prev);
    Ok(())
}

/// Writes the observation rows of one block of hover instances, `rows` being their
/// `(len, OBS_DIM_HOVER)` rows: the state part from `h`, then the action part `oa`
/// (component-major, as [`BlockActions::obs_action`]).
fn write_obs_block(h: &HoverBlock, oa: &[[f32; LANES]; 4], rows: &mut [f32]) {
    #[cfg(target_arch = "x86_64")]
    if let Ok(rows) = <&mut [f32; LANES * OBS_DIM_HOVER]>::try_from(&mut *rows) {
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked just above).
            unsafe { avx2::write_obs_block(h, oa, rows) };
            return;
        }
    }
    for (l, row) in rows.chunks_exact_mut(OBS_DIM_HOVER).enumerate() {
        for c in 0..OBS_STATE_DIM {
            row[c] = h.obs[c][l];
        }
        for c in 0..4 {
            row[OBS_STATE_DIM + c] = oa[c][l];
        }
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::{add_motor, AutoReset, BlockActions, Ctx, QuadBatch, Slot, THRUST_SIGN};
    use super::{HoverBlock, LANES, OBS_DIM_HOVER, OBS_STATE_DIM};
    use std::arch::x86_64::*;
    use std::ops::{Add, Mul, Sub};

    /// Four f64 lanes in one register, with the operators the shared reward functions use.
    #[derive(Clone, Copy)]
    struct F64x4(__m256d);

    impl Add for F64x4 {
        type Output = Self;
        #[inline(always)]
        fn add(self, o: Self) -> Self {
            // SAFETY: an `F64x4` exists only inside this module's AVX2 functions.
            Self(unsafe { _mm256_add_pd(self.0, o.0) })
        }
    }

    impl Sub for F64x4 {
        type Output = Self;
        #[inline(always)]
        fn sub(self, o: Self) -> Self {
            // SAFETY: as in `add`.
            Self(unsafe { _mm256_sub_pd(self.0, o.0) })
        }
    }

    impl Mul for F64x4 {
        type Output = Self;
        #[inline(always)]
        fn mul(self, o: Self) -> Self {
            // SAFETY: as in `add`.
            Self(unsafe { _mm256_mul_pd(self.0, o.0) })
        }
    }

    /// Four rows of four transposed: `out[c][l] = rows[l][c]`.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn transpose4(r: [__m256d; 4]) -> [__m256d; 4] {
        let t0 = _mm256_unpacklo_pd(r[0], r[1]);
        let t1 = _mm256_unpackhi_pd(r[0], r[1]);
        let t2 = _mm256_unpacklo_pd(r[2], r[3]);
        let t3 = _mm256_unpackhi_pd(r[2], r[3]);
        [
            _mm256_permute2f128_pd::<0x20>(t0, t2),
            _mm256_permute2f128_pd::<0x20>(t1, t3),
            _mm256_permute2f128_pd::<0x31>(t0, t2),
            _mm256_permute2f128_pd::<0x31>(t1, t3),
        ]
    }

    /// [`Ctx::pre`] for a whole block, normalized actions, no delay line, no wind
    /// ([`Ctx::lane_pre`]). Each lane's four motors are one vector, as they sit in the action
    /// row and the slot; the same IEEE operations as `pre` (clip, both branches of the map
    /// selected by sign, thrust sign), then the commands transposed into the batch's lanes
    /// and clipped to the speed limit as `QuadBatch::set_command` clips them.
    #[target_feature(enable = "avx2")]
    pub(super) fn pre_block(
        ctx: &Ctx<'_>,
        batch: &mut QuadBatch,
        b: usize,
        block: &mut [Slot; LANES],
        actions: &[f32; 4 * LANES],
        x: &mut BlockActions,
    ) {
        let zero = _mm256_setzero_pd();
        let (one, minus_one) = (_mm256_set1_pd(1.0), _mm256_set1_pd(-1.0));
        let wm = _mm256_set1_pd(ctx.w_max);
        let sign = _mm256_setr_pd(
            THRUST_SIGN[0],
            THRUST_SIGN[1],
            THRUST_SIGN[2],
            THRUST_SIGN[3],
        );
        let next_step = ctx.autoreset == AutoReset::NextStep;
        let (mut cmd, mut a, mut a_prev) = ([zero; LANES], [zero; LANES], [zero; LANES]);
        for (l, slot) in block.iter_mut().enumerate() {
            // SAFETY: row `l` is `actions[4 l .. 4 l + 4]`; `a_prev`, `a_cur` hold 4 f64 and
            // `obs_action` 4 f32.
            unsafe {
                let x = _mm256_cvtps_pd(_mm_loadu_ps(actions.as_ptr().add(4 * l)));
                // `f64::clamp(-1, 1)` of a finite value (the max first, as `clamp` tests).
                let al = _mm256_min_pd(_mm256_max_pd(x, minus_one), one);
                let wh = _mm256_set1_pd(slot.hover_speed);
                let up = _mm256_add_pd(wh, _mm256_mul_pd(al, _mm256_sub_pd(wm, wh)));
                let down = _mm256_mul_pd(wh, _mm256_add_pd(one, al));
                let mag = _mm256_blendv_pd(down, up, _mm256_cmp_pd::<_CMP_GE_OQ>(al, zero));
                a_prev[l] = _mm256_loadu_pd(slot.a_prev.as_ptr());
                a[l] = al;
                if next_step && slot.ended {
                    // As in `pre`: the action is ignored, the episode begins in `post`.
                    slot.info.reset = true;
                    cmd[l] = _mm256_mul_pd(sign, wh);
                    continue;
                }
                slot.info.reset = false;
                cmd[l] = _mm256_mul_pd(sign, mag);
                _mm256_storeu_pd(slot.a_cur.as_mut_ptr(), al);
                _mm_storeu_ps(slot.obs_action.as_mut_ptr(), _mm256_cvtpd_ps(al));
            }
        }
        let (u, lim) = batch.command_lanes_mut(b);
        let lo = transpose4([cmd[0], cmd[1], cmd[2], cmd[3]]);
        let hi = transpose4([cmd[4], cmd[5], cmd[6], cmd[7]]);
        // SAFETY: `u` is the block's 4 x 8 commands, `lim` its 8 limits.
        unsafe {
            let lim_lo = _mm256_loadu_pd(lim.as_ptr());
            let lim_hi = _mm256_loadu_pd(lim.as_ptr().add(4));
            let clip = |v, m| _mm256_min_pd(_mm256_max_pd(v, _mm256_sub_pd(zero, m)), m);
            for c in 0..4 {
                _mm256_storeu_pd(u.as_mut_ptr().add(c * LANES), clip(lo[c], lim_lo));
                _mm256_storeu_pd(u.as_mut_ptr().add(c * LANES + 4), clip(hi[c], lim_hi));
            }
        }
        // The action terms of the reward from the transposed actions, four lanes to a
        // register, by the scalar path's function, and the action in observation units.
        let halves = [
            (
                transpose4([a[0], a[1], a[2], a[3]]),
                transpose4([a_prev[0], a_prev[1], a_prev[2], a_prev[3]]),
            ),
            (
                transpose4([a[4], a[5], a[6], a[7]]),
                transpose4([a_prev[4], a_prev[5], a_prev[6], a_prev[7]]),
            ),
        ];
        for (h, (ta, tp)) in halves.into_iter().enumerate() {
            let (mut a2, mut d2) = (F64x4(zero), F64x4(zero));
            for c in 0..4 {
                add_motor(&mut a2, &mut d2, F64x4(ta[c]), F64x4(tp[c]));
            }
            let (a2, d2) = (a2.0, d2.0);
            // SAFETY: `a2`, `d2` hold 8 f64 and `obs_action[c]` 8 f32; half `h` is lanes
            // `4 h .. 4 h + 4`.
            unsafe {
                _mm256_storeu_pd(x.a2.as_mut_ptr().add(4 * h), a2);
                _mm256_storeu_pd(x.d2.as_mut_ptr().add(4 * h), d2);
                for c in 0..4 {
                    let o = x.obs_action[c].as_mut_ptr().add(4 * h);
                    _mm_storeu_ps(o, _mm256_cvtpd_ps(ta[c]));
                }
            }
        }
    }

    /// Eight vectors of eight lanes transposed: `out[l][c] = rows[c][l]`.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn transpose(r: [__m256; 8]) -> [__m256; 8] {
        let t0 = _mm256_unpacklo_ps(r[0], r[1]);
        let t1 = _mm256_unpackhi_ps(r[0], r[1]);
        let t2 = _mm256_unpacklo_ps(r[2], r[3]);
        let t3 = _mm256_unpackhi_ps(r[2], r[3]);
        let t4 = _mm256_unpacklo_ps(r[4], r[5]);
        let t5 = _mm256_unpackhi_ps(r[4], r[5]);
        let t6 = _mm256_unpacklo_ps(r[6], r[7]);
        let t7 = _mm256_unpackhi_ps(r[6], r[7]);
        let s0 = _mm256_shuffle_ps::<0x44>(t0, t2);
        let s1 = _mm256_shuffle_ps::<0xEE>(t0, t2);
        let s2 = _mm256_shuffle_ps::<0x44>(t1, t3);
        let s3 = _mm256_shuffle_ps::<0xEE>(t1, t3);
        let s4 = _mm256_shuffle_ps::<0x44>(t4, t6);
        let s5 = _mm256_shuffle_ps::<0xEE>(t4, t6);
        let s6 = _mm256_shuffle_ps::<0x44>(t5, t7);
        let s7 = _mm256_shuffle_ps::<0xEE>(t5, t7);
        [
            _mm256_permute2f128_ps::<0x20>(s0, s4),
            _mm256_permute2f128_ps::<0x20>(s1, s5),
            _mm256_permute2f128_ps::<0x20>(s2, s6),
            _mm256_permute2f128_ps::<0x20>(s3, s7),
            _mm256_permute2f128_ps::<0x31>(s0, s4),
            _mm256_permute2f128_ps::<0x31>(s1, s5),
            _mm256_permute2f128_ps::<0x31>(s2, s6),
            _mm256_permute2f128_ps::<0x31>(s3, s7),
        ]
    }

    /// [`super::write_obs_block`] for a whole block: the 22 values of each row as three
    /// transposes of 8 x 8 (components 0-7, 8-15, then 16-17 with the action), each row
    /// written with two full stores and one masked store of six values.
    #[target_feature(enable = "avx2")]
    pub(super) fn write_obs_block(
        h: &HoverBlock,
        oa: &[[f32; LANES]; 4],
        rows: &mut [f32; LANES * OBS_DIM_HOVER],
    ) {
        const { assert!(LANES == 8 && OBS_STATE_DIM == 18 && OBS_DIM_HOVER == 22) };
        // SAFETY (loads): each source is an array of 8 f32.
        let load = |x: &[f32; LANES]| unsafe { _mm256_loadu_ps(x.as_ptr()) };
        let zero = _mm256_setzero_ps();
        let lo = transpose(std::array::from_fn(|c| load(&h.obs[c])));
        let mid = transpose(std::array::from_fn(|c| load(&h.obs[8 + c])));
        let tail = transpose([
            load(&h.obs[16]),
            load(&h.obs[17]),
            load(&oa[0]),
            load(&oa[1]),
            load(&oa[2]),
            load(&oa[3]),
            zero,
            zero,
        ]);
        let six = _mm256_setr_epi32(-1, -1, -1, -1, -1, -1, 0, 0);
        let p = rows.as_mut_ptr();
        for l in 0..LANES {
            // SAFETY: row `l` is `p[22 l .. 22 l + 22]`, inside `rows` (8 rows of 22); the
            // stores cover 0-7, 8-15 and, masked, 16-21 of it.
            unsafe {
                let row = p.add(l * OBS_DIM_HOVER);
                _mm256_storeu_ps(row, lo[l]);
                _mm256_storeu_ps(row.add(8), mid[l]);
                _mm256_maskstore_ps(row.add(16), six, tail[l]);
            }
        }
    }
}
