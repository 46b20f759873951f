//! Splitting per-instance buffers into chunks for rayon: each `Rows` type bundles the rows of
//! one phase (slots, actions, outputs) and halves into disjoint parts, so the phases run in
//! parallel without locks or unsafe code, and the split never changes what an instance
//! computes.

use super::slot::Slot;

/// Instances per parallel task.
pub(super) const CHUNK: usize = 256;

/// Rows of per-instance buffers that split into disjoint halves for `rayon::join`.
pub(super) trait Rows: Sized + Send {
    fn len(&self) -> usize;
    fn split_at(self, mid: usize) -> (Self, Self);
}

pub(super) struct PreRows<'a> {
    pub(super) slots: &'a mut [Slot],
    pub(super) actions: &'a [f32],
    pub(super) cmd: &'a mut [f64],
    pub(super) force: &'a mut [f64],
}

impl Rows for PreRows<'_> {
    fn len(&self) -> usize {
        self.slots.len()
    }
    fn split_at(self, mid: usize) -> (Self, Self) {
        let (s0, s1) = self.slots.split_at_mut(mid);
        let (a0, a1) = self.actions.split_at(mid * 4);
        let (c0, c1) = self.cmd.split_at_mut(mid * 4);
        let (f0, f1) = self.force.split_at_mut(mid * 3);
        (
            PreRows {
                slots: s0,
                actions: a0,
                cmd: c0,
                force: f0,
            },
            PreRows {
                slots: s1,
                actions: a1,
                cmd: c1,
                force: f1,
            },
        )
    }
}

pub(super) struct PostRows<'a> {
    pub(super) slots: &'a mut [Slot],
    pub(super) obs: &'a mut [f32],
    pub(super) last: &'a mut [f32],
    pub(super) reward: &'a mut [f64],
    pub(super) terminated: &'a mut [bool],
    pub(super) truncated: &'a mut [bool],
    pub(super) od: usize,
}

impl Rows for PostRows<'_> {
    fn len(&self) -> usize {
        self.slots.len()
    }
    fn split_at(self, mid: usize) -> (Self, Self) {
        let od = self.od;
        let (s0, s1) = self.slots.split_at_mut(mid);
        let (o0, o1) = self.obs.split_at_mut(mid * od);
        let (l0, l1) = self.last.split_at_mut(mid * od);
        let (r0, r1) = self.reward.split_at_mut(mid);
        let (t0, t1) = self.terminated.split_at_mut(mid);
        let (u0, u1) = self.truncated.split_at_mut(mid);
        (
            PostRows {
                slots: s0,
                obs: o0,
                last: l0,
                reward: r0,
                terminated: t0,
                truncated: u0,
                od,
            },
            PostRows {
                slots: s1,
                obs: o1,
                last: l1,
                reward: r1,
                terminated: t1,
                truncated: u1,
                od,
            },
        )
    }
}

pub(super) struct ResetRows<'a> {
    pub(super) slots: &'a mut [Slot],
    pub(super) obs: &'a mut [f32],
    pub(super) last: &'a mut [f32],
    pub(super) mask: Option<&'a [bool]>,
    pub(super) od: usize,
}

impl Rows for ResetRows<'_> {
    fn len(&self) -> usize {
        self.slots.len()
    }
    fn split_at(self, mid: usize) -> (Self, Self) {
        let od = self.od;
        let (s0, s1) = self.slots.split_at_mut(mid);
        let (o0, o1) = self.obs.split_at_mut(mid * od);
        let (l0, l1) = self.last.split_at_mut(mid * od);
        let (m0, m1) = match self.mask {
            Some(m) => {
                let (a, b) = m.split_at(mid);
                (Some(a), Some(b))
            }
            None => (None, None),
        };
        (
            ResetRows {
                slots: s0,
                obs: o0,
                last: l0,
                mask: m0,
                od,
            },
            ResetRows {
                slots: s1,
                obs: o1,
                last: l1,
                mask: m1,
                od,
            },
        )
    }
}

/// Runs `f(first_index, rows)` over `rows`, split into chunks run in parallel when
/// `parallel` (call it inside the pool). The split never changes what each instance computes.
pub(super) fn run_rows<R: Rows>(
    rows: R,
    start: usize,
    parallel: bool,
    f: &(impl Fn(usize, R) + Sync),
) {
    let n = rows.len();
    if !parallel || n <= CHUNK {
        f(start, rows);
        return;
    }
    let mid = (n / 2).div_ceil(CHUNK) * CHUNK;
    let (a, b) = rows.split_at(mid);
    rayon::join(
        || run_rows(a, start, true, f),
        || run_rows(b, start + mid, true, f),
    );
}
