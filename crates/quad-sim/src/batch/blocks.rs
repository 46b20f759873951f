//! The lane-major layout of the batch's buffers and the block-wise pieces built on it: where
//! component `c` of instance `i` sits, the transposition to row-major rows, each block's
//! coefficients, the buffers cut into whole blocks for the parallel step, and one block at
//! a time for the env core's block path (its commands, its physics step).

use super::QuadBatch;
use crate::dynamics::{Model, MAX_SPEED_COEF, NO_TORQUE, NUM_COEFFS};
use crate::kernel::{select_kernel, BlockRefs, Kernel};
use crate::lanes::LANES;
use crate::pool::Split;

/// Index of component `c` (of `dim`) of instance `i` in a lane-major buffer: blocks of
/// `LANES` instances, each holding its `dim` components lane by lane.
#[inline(always)]
pub(super) fn at(i: usize, c: usize, dim: usize) -> usize {
    ((i / LANES) * dim + c) * LANES + i % LANES
}

/// Lane-major blocks `buf` to row-major `(n, D)` rows `out`, block by block: the buffer is
/// read in order and each block's rows written once, with fixed sizes so that the compiler
/// unrolls the whole block without bounds checks.
pub(super) fn transpose<const D: usize>(buf: &[f64], out: &mut [f64]) {
    let full = out.len() / (D * LANES);
    let (head, tail) = out.split_at_mut(full * D * LANES);
    for (block, rows) in buf
        .chunks_exact(D * LANES)
        .zip(head.chunks_exact_mut(D * LANES))
    {
        for l in 0..LANES {
            for c in 0..D {
                rows[l * D + c] = block[c * LANES + l];
            }
        }
    }
    let block = &buf[full * D * LANES..];
    for (l, row) in tail.chunks_exact_mut(D).enumerate() {
        for (c, x) in row.iter_mut().enumerate() {
            *x = block[c * LANES + l];
        }
    }
}

/// The `NUM_COEFFS * LANES` coefficients of block `b`: with `shared` parameters, the one
/// block every block reads.
#[inline(always)]
pub(super) fn coef_block(coef: &[f64], shared: bool, b: usize) -> &[f64] {
    let b = if shared { 0 } else { b };
    &coef[b * NUM_COEFFS * LANES..(b + 1) * NUM_COEFFS * LANES]
}

/// The `LANES` speed limits (coefficient [`MAX_SPEED_COEF`]) of block `b`, as
/// [`coef_block`] finds its coefficients.
#[inline(always)]
pub(super) fn limit_block(coef: &[f64], shared: bool, b: usize) -> &[f64] {
    &coef_block(coef, shared, b)[MAX_SPEED_COEF * LANES..(MAX_SPEED_COEF + 1) * LANES]
}

/// Block `b` of a lane-major buffer of `D`-component blocks (`D = dim * LANES`).
#[inline(always)]
fn block_of<const D: usize>(buf: &[f64], b: usize) -> &[f64; D] {
    buf[b * D..(b + 1) * D].try_into().expect("a whole block")
}

/// [`block_of`], mutable.
#[inline(always)]
fn block_mut<const D: usize>(buf: &mut [f64], b: usize) -> &mut [f64; D] {
    (&mut buf[b * D..(b + 1) * D])
        .try_into()
        .expect("a whole block")
}

/// The force block of a batch without external forces: read from L1, not from the zeros of
/// its force buffer (a tenth of the batch's bytes).
static NO_FORCE: [f64; 3 * LANES] = [0.0; 3 * LANES];

/// The force buffer `force` for the kernels, empty unless `any` (some force other than +0.0
/// was set): the kernels then read a block of zeros that stays in L1.
#[inline]
pub(super) fn forces(force: &[f64], any: bool) -> &[f64] {
    if any {
        force
    } else {
        &[]
    }
}

/// The torque block of a batch without external torques: adding `-0.0` changes nothing.
static NO_TORQUE_BLOCK: [f64; 3 * LANES] = [NO_TORQUE[0]; 3 * LANES];

/// One block's lane-major state (component `c` of lane `l` at `c * LANES + l`), as
/// [`QuadBatch::state_block`] hands it out.
#[derive(Clone, Copy)]
pub(crate) struct StateBlock<'a> {
    pub(crate) p: &'a [f64; 3 * LANES],
    pub(crate) v: &'a [f64; 3 * LANES],
    pub(crate) r: &'a [f64; 9 * LANES],
    pub(crate) w: &'a [f64; 3 * LANES],
}

/// The padded lane arrays of consecutive whole blocks.
pub(super) struct Chunks<'a> {
    pub(super) p: &'a mut [f64],
    pub(super) v: &'a mut [f64],
    pub(super) r: &'a mut [f64],
    pub(super) w: &'a mut [f64],
    pub(super) m: &'a mut [f64],
    pub(super) q: &'a mut [f64],
    pub(super) u: &'a mut [f64],
    /// External forces; empty when every force is zero (see [`forces`]).
    pub(super) f: &'a [f64],
    /// External torques; empty when none was ever set.
    pub(super) t: &'a [f64],
    /// New commands to hold from this step on, `(instances, 4)` rows (empty: keep `u`).
    pub(super) rows: &'a [f64],
}

impl Chunks<'_> {
    /// Steps block `b` of these chunks, block `b0 + b` of the batch (whose coefficients are
    /// `coef`, one shared block when `shared`), by `substeps` steps of `dt` with `kernel`.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn step_block(
        &mut self,
        kernel: Kernel,
        coef: &[f64],
        shared: bool,
        b0: usize,
        b: usize,
        substeps: usize,
        dt: f64,
    ) {
        kernel(
            BlockRefs {
                p: block_mut(self.p, b),
                v: block_mut(self.v, b),
                r: block_mut(self.r, b),
                w: block_mut(self.w, b),
                m: block_mut(self.m, b),
                q: block_mut(self.q, b),
                c: block_of(coef_block(coef, shared, b0 + b), 0),
                u: block_of(self.u, b),
                f: if self.f.is_empty() {
                    &NO_FORCE
                } else {
                    block_of(self.f, b)
                },
                t: if self.t.is_empty() {
                    &NO_TORQUE_BLOCK
                } else {
                    block_of(self.t, b)
                },
            },
            substeps,
            dt,
        );
    }
}

impl Split for Chunks<'_> {
    fn len(&self) -> usize {
        self.p.len() / 3
    }
    /// `mid` is a multiple of `LANES`.
    fn split_at(self, mid: usize) -> (Self, Self) {
        let (p0, p1) = self.p.split_at_mut(3 * mid);
        let (v0, v1) = self.v.split_at_mut(3 * mid);
        let (r0, r1) = self.r.split_at_mut(9 * mid);
        let (w0, w1) = self.w.split_at_mut(3 * mid);
        let (m0, m1) = self.m.split_at_mut(4 * mid);
        let (q0, q1) = self.q.split_at_mut(mid);
        let (u0, u1) = self.u.split_at_mut(4 * mid);
        let (f0, f1) = self.f.split_at((3 * mid).min(self.f.len()));
        let (t0, t1) = self.t.split_at((3 * mid).min(self.t.len()));
        // The rows stop at the last real instance; `mid` can fall in the padding.
        let (c0, c1) = self.rows.split_at((4 * mid).min(self.rows.len()));
        let a = Chunks {
            p: p0,
            v: v0,
            r: r0,
            w: w0,
            m: m0,
            q: q0,
            u: u0,
            f: f0,
            t: t0,
            rows: c0,
        };
        let b = Chunks {
            p: p1,
            v: v1,
            r: r1,
            w: w1,
            m: m1,
            q: q1,
            u: u1,
            f: f1,
            t: t1,
            rows: c1,
        };
        (a, b)
    }
}

impl QuadBatch {
    /// Steps block `b` (instances `b * LANES ..`, with its padding lanes) alone by
    /// `substeps` physics steps under its held commands, exactly as [`step`](Self::step)
    /// steps it. For a caller that sets, steps and scores one block at a time while its data
    /// is in L1; once every block is stepped it calls [`advance_time`](Self::advance_time).
    #[inline]
    pub(crate) fn step_block(&mut self, b: usize, substeps: usize) {
        let gyro = self.model == Model::Rigid;
        let kernel = select_kernel(self.integrator, gyro, self.any_air, self.any_motor);
        let mut all = whole_chunks!(self, &[]);
        all.step_block(kernel, &self.coef, self.shared, 0, b, substeps, self.dt);
    }

    /// Block `b`'s lane-major position, velocity, rotation and body rates (module docs),
    /// for block-wise readers in the crate, without a transposition.
    #[inline(always)]
    pub(crate) fn state_block(&self, b: usize) -> StateBlock<'_> {
        StateBlock {
            p: block_of(&self.pos, b),
            v: block_of(&self.vel, b),
            r: block_of(&self.rot, b),
            w: block_of(&self.omega, b),
        }
    }

    /// Advances the clock by `substeps` physics steps, after [`step_block`](Self::step_block)
    /// has stepped every block.
    pub(crate) fn advance_time(&mut self, substeps: usize) {
        self.time += substeps as f64 * self.dt;
    }

    /// Velocity of instance `i`, world frame, m/s.
    #[inline]
    pub(crate) fn velocity(&self, i: usize) -> [f64; 3] {
        std::array::from_fn(|c| self.vel[at(i, c, 3)])
    }

    /// Block `b`'s lane-major motor commands (4 x LANES: component `c` of lane `l` at
    /// `c * LANES + l`) and its instances' speed limits (LANES), for a writer that maps a
    /// whole block at once: what it writes must be finite and within the limits, as
    /// [`set_command`](Self::set_command) leaves it.
    #[inline(always)]
    pub(crate) fn command_lanes_mut(&mut self, b: usize) -> (&mut [f64], &[f64]) {
        (
            &mut self.cmd[b * 4 * LANES..(b + 1) * 4 * LANES],
            limit_block(&self.coef, self.shared, b),
        )
    }

    /// Sets the motor commands of the first `lanes` instances of block `b` (instances
    /// `b * LANES ..`) from lane-major `w` (component `c` of lane `l` at `w[c][l]`, signed
    /// rad/s, finite by construction), each clipped to its instance's speed limit as
    /// [`set_command`](Self::set_command) clips it.
    #[inline(always)]
    pub(crate) fn set_command_block(&mut self, b: usize, w: &[[f64; LANES]; 4], lanes: usize) {
        debug_assert!(lanes <= LANES && b * LANES + lanes <= self.n);
        let (cmd, lim) = self.command_lanes_mut(b);
        for (c, wc) in w.iter().enumerate() {
            for l in 0..lanes {
                cmd[c * LANES + l] = wc[l].clamp(-lim[l], lim[l]);
            }
        }
    }
}
