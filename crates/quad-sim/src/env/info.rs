//! The step's diagnostics: [`StepInfo`], what `VecEnvCore::info` returns, and [`InfoRows`],
//! the caller's rows that a step with info writes straight from the slots.

use super::VecEnvCore;
use crate::error::Result;

/// What one instance did on the last step (see [`StepInfo`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(super) struct SlotInfo {
    pub(super) success: bool,
    pub(super) crashed: bool,
    pub(super) distance: f32,
    pub(super) waypoint_index: i32,
    pub(super) episode_step: i32,
    pub(super) reset: bool,
}

/// Per-step diagnostics of every instance, shape `(n,)` each (see `docs/env-core.md`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct StepInfo {
    /// Hover: within `success_radius` of the target; waypoint tasks: all waypoints reached.
    pub success: Vec<bool>,
    /// The last step ended in a crash.
    pub crashed: Vec<bool>,
    /// Distance to the current target, m.
    pub distance: Vec<f32>,
    /// Index of the current target in the waypoint list.
    pub waypoint_index: Vec<i32>,
    /// Steps taken in the current episode, counted before any same-step reset.
    pub episode_step: Vec<i32>,
    /// The instance was reset by next-step autoreset on the last step.
    pub reset: Vec<bool>,
}

/// Caller-provided rows for the diagnostics of a step, shape `(n,)` each, the fields of
/// [`StepInfo`] (see [`StepOut::info`](super::StepOut::info)).
#[derive(Debug)]
pub struct InfoRows<'a> {
    /// See [`StepInfo::success`].
    pub success: &'a mut [bool],
    /// See [`StepInfo::crashed`].
    pub crashed: &'a mut [bool],
    /// See [`StepInfo::distance`], m.
    pub distance: &'a mut [f32],
    /// See [`StepInfo::waypoint_index`].
    pub waypoint_index: &'a mut [i32],
    /// See [`StepInfo::episode_step`].
    pub episode_step: &'a mut [i32],
    /// See [`StepInfo::reset`].
    pub reset: &'a mut [bool],
}

impl<'a> InfoRows<'a> {
    /// Rows over the vectors of `info`.
    pub fn of(info: &'a mut StepInfo) -> Self {
        Self {
            success: &mut info.success,
            crashed: &mut info.crashed,
            distance: &mut info.distance,
            waypoint_index: &mut info.waypoint_index,
            episode_step: &mut info.episode_step,
            reset: &mut info.reset,
        }
    }

    pub(super) fn check(&self, n: usize) -> Result<()> {
        let shape = || format!("({n},)");
        VecEnvCore::check_len("info.success", self.success, n, shape())?;
        VecEnvCore::check_len("info.crashed", self.crashed, n, shape())?;
        VecEnvCore::check_len("info.distance", self.distance, n, shape())?;
        VecEnvCore::check_len("info.waypoint_index", self.waypoint_index, n, shape())?;
        VecEnvCore::check_len("info.episode_step", self.episode_step, n, shape())?;
        VecEnvCore::check_len("info.reset", self.reset, n, shape())
    }

    #[inline(always)]
    pub(super) fn set(&mut self, k: usize, i: &SlotInfo) {
        self.success[k] = i.success;
        self.crashed[k] = i.crashed;
        self.distance[k] = i.distance;
        self.waypoint_index[k] = i.waypoint_index;
        self.episode_step[k] = i.episode_step;
        self.reset[k] = i.reset;
    }

    /// [`InfoRows::set`] for the instances `k0 ..` of `slots` (anything holding a
    /// [`SlotInfo`]), field by field: one loop per row without bounds checks, which a `set`
    /// per instance would repeat.
    #[inline(always)]
    pub(super) fn set_block<S: AsRef<SlotInfo>>(&mut self, k0: usize, slots: &[S]) {
        let k = k0..k0 + slots.len();
        for (x, s) in self.success[k.clone()].iter_mut().zip(slots) {
            *x = s.as_ref().success;
        }
        for (x, s) in self.crashed[k.clone()].iter_mut().zip(slots) {
            *x = s.as_ref().crashed;
        }
        for (x, s) in self.distance[k.clone()].iter_mut().zip(slots) {
            *x = s.as_ref().distance;
        }
        for (x, s) in self.waypoint_index[k.clone()].iter_mut().zip(slots) {
            *x = s.as_ref().waypoint_index;
        }
        for (x, s) in self.episode_step[k.clone()].iter_mut().zip(slots) {
            *x = s.as_ref().episode_step;
        }
        for (x, s) in self.reset[k].iter_mut().zip(slots) {
            *x = s.as_ref().reset;
        }
    }

    /// The rows of the first `mid` instances and those of the rest.
    pub(super) fn split_at(self, mid: usize) -> (Self, Self) {
        let (a0, a1) = self.success.split_at_mut(mid);
        let (b0, b1) = self.crashed.split_at_mut(mid);
        let (c0, c1) = self.distance.split_at_mut(mid);
        let (d0, d1) = self.waypoint_index.split_at_mut(mid);
        let (e0, e1) = self.episode_step.split_at_mut(mid);
        let (f0, f1) = self.reset.split_at_mut(mid);
        let half = |success, crashed, distance, waypoint_index, episode_step, reset| InfoRows {
            success,
            crashed,
            distance,
            waypoint_index,
            episode_step,
            reset,
        };
        (half(a0, b0, c0, d0, e0, f0), half(a1, b1, c1, d1, e1, f1))
    }
}
