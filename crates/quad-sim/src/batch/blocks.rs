//! The lane-major layout of the batch's buffers and the block-wise pieces built on it: where
//! component `c` of instance `i` sits, the transposition to row-major rows, each block's
//! coefficients, and the buffers cut into whole blocks for the parallel step.

use crate::dynamics::NUM_COEFFS;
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

/// The padded lane arrays of consecutive whole blocks.
pub(super) struct Chunks<'a> {
    pub(super) p: &'a mut [f64],
    pub(super) v: &'a mut [f64],
    pub(super) r: &'a mut [f64],
    pub(super) w: &'a mut [f64],
    pub(super) m: &'a mut [f64],
    pub(super) u: &'a mut [f64],
    pub(super) f: &'a [f64],
    /// New commands to hold from this step on, `(instances, 4)` rows (empty: keep `u`).
    pub(super) rows: &'a [f64],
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
        let (u0, u1) = self.u.split_at_mut(4 * mid);
        let (f0, f1) = self.f.split_at(3 * mid);
        // The rows stop at the last real instance; `mid` can fall in the padding.
        let (c0, c1) = self.rows.split_at((4 * mid).min(self.rows.len()));
        let a = Chunks {
            p: p0,
            v: v0,
            r: r0,
            w: w0,
            m: m0,
            u: u0,
            f: f0,
            rows: c0,
        };
        let b = Chunks {
            p: p1,
            v: v1,
            r: r1,
            w: w1,
            m: m1,
            u: u1,
            f: f1,
            rows: c1,
        };
        (a, b)
    }
}
