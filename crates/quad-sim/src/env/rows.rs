//! The output rows of a step: [`StepOut`], the caller's, and the views of them that the
//! per-instance work writes through ([`Rows`], [`ObsRows`]), split along instance boundaries
//! for the threads with [`Cut`].

use super::info::{InfoRows, SlotInfo};
use super::VecEnvCore;
use crate::error::Result;
use crate::lanes::LANES;

/// The caller's rows for the outputs of one step of `n` instances (see
/// [`VecEnvCore::step`]).
///
/// ```
/// use quad_sim::env::{InfoRows, StepInfo, StepOut};
/// let (n, d) = (2, 22);
/// let (mut obs, mut reward) = (vec![0.0f32; n * d], vec![0.0; n]);
/// let (mut terminated, mut truncated) = (vec![false; n], vec![false; n]);
/// let mut info = StepInfo::default();
/// let out = StepOut::new(&mut obs, &mut reward, &mut terminated, &mut truncated)
///     .with_info(InfoRows::of(&mut info));
/// assert!(out.info.is_some());
/// ```
#[derive(Debug)]
pub struct StepOut<'a> {
    /// Observations, `(n, obs_dim)` row-major.
    pub obs: &'a mut [f32],
    /// Rewards, `(n,)`.
    pub reward: &'a mut [f64],
    /// The episode ended in a terminal state (crash), `(n,)`.
    pub terminated: &'a mut [bool],
    /// The episode hit the step limit, `(n,)`.
    pub truncated: &'a mut [bool],
    /// The step's diagnostics, written while each instance's data is in cache (None: not
    /// wanted; [`VecEnvCore::info`] returns them afterwards either way).
    pub info: Option<InfoRows<'a>>,
}

impl<'a> StepOut<'a> {
    /// Rows for observations, rewards and the two end flags, without diagnostics.
    pub fn new(
        obs: &'a mut [f32],
        reward: &'a mut [f64],
        terminated: &'a mut [bool],
        truncated: &'a mut [bool],
    ) -> Self {
        Self {
            obs,
            reward,
            terminated,
            truncated,
            info: None,
        }
    }

    /// These rows with `info` for the step's diagnostics.
    pub fn with_info(self, info: InfoRows<'a>) -> Self {
        Self {
            info: Some(info),
            ..self
        }
    }

    /// Checks every row's length for `n` instances of `od` observation values.
    pub(super) fn check(&self, n: usize, od: usize) -> Result<()> {
        VecEnvCore::check_len("obs", self.obs, n * od, format!("({n}, {od})"))?;
        VecEnvCore::check_len("reward", self.reward, n, format!("({n},)"))?;
        VecEnvCore::check_len("terminated", self.terminated, n, format!("({n},)"))?;
        VecEnvCore::check_len("truncated", self.truncated, n, format!("({n},)"))?;
        self.info.as_ref().map_or(Ok(()), |i| i.check(n))
    }

    /// The rows of the first `mid` instances and those of the rest.
    pub(super) fn split_at(self, mid: usize) -> (Self, Self) {
        let od = self.obs.len() / self.reward.len().max(1);
        let (o0, o1) = self.obs.cut(mid * od);
        let (r0, r1) = self.reward.cut(mid);
        let (t0, t1) = self.terminated.cut(mid);
        let (u0, u1) = self.truncated.cut(mid);
        let (i0, i1) = self.info.cut(mid);
        let half = |obs, reward, terminated, truncated, info| StepOut {
            obs,
            reward,
            terminated,
            truncated,
            info,
        };
        (half(o0, r0, t0, u0, i0), half(o1, r1, t1, u1, i1))
    }
}

/// Per-instance data split after `at` values (instances, or values of optional rows).
pub(super) trait Cut: Sized {
    /// The first `at` and the rest.
    fn cut(self, at: usize) -> (Self, Self);
}

impl<T> Cut for &mut [T] {
    #[inline]
    fn cut(self, at: usize) -> (Self, Self) {
        self.split_at_mut(at)
    }
}

impl<T> Cut for &[T] {
    #[inline]
    fn cut(self, at: usize) -> (Self, Self) {
        self.split_at(at)
    }
}

impl Cut for InfoRows<'_> {
    #[inline]
    fn cut(self, at: usize) -> (Self, Self) {
        self.split_at(at)
    }
}

impl<C: Cut> Cut for Option<C> {
    #[inline]
    fn cut(self, at: usize) -> (Self, Self) {
        match self {
            Some(c) => {
                let (a, b) = c.cut(at);
                (Some(a), Some(b))
            }
            None => (None, None),
        }
    }
}

/// Splits optional rows (empty when the core keeps none) after `at` values.
pub(super) fn split_rows(rows: &mut [f32], at: usize) -> (&mut [f32], &mut [f32]) {
    rows.split_at_mut(if rows.is_empty() { 0 } else { at })
}

/// One instance's output rows for a step: its observation row, the core's copy of it and its
/// terminal-observation row (same-step mode); the last two are empty when the core keeps
/// none.
pub(super) struct ObsRows<'a> {
    pub(super) row: &'a mut [f32],
    pub(super) last: &'a mut [f32],
    pub(super) terminal: &'a mut [f32],
}

/// What the steps of one block returned, lane by lane (see [`Rows::put_block`]).
#[derive(Default)]
pub(super) struct BlockOut {
    pub(super) reward: [f64; LANES],
    pub(super) terminated: [bool; LANES],
    pub(super) truncated: [bool; LANES],
}

/// The output rows of one group's step, borrowed beside its batches and slots.
pub(super) struct Rows<'r, 'a> {
    pub(super) obs: &'r mut [f32],
    /// The core's copy of the observation rows (empty when it keeps none).
    pub(super) last: &'r mut [f32],
    /// Terminal-observation rows (same-step mode; empty otherwise).
    pub(super) terminal: &'r mut [f32],
    pub(super) reward: &'r mut [f64],
    pub(super) terminated: &'r mut [bool],
    pub(super) truncated: &'r mut [bool],
    pub(super) info: Option<&'r mut InfoRows<'a>>,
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
    pub(super) fn put_block<S: AsRef<SlotInfo>>(&mut self, k0: usize, out: &BlockOut, slots: &[S]) {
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
pub(super) fn row_of(rows: &mut [f32], k: usize, od: usize) -> &mut [f32] {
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
