//! Task hover: hold position at the config's `target` from a random start near it (config
//! keys `target`, `success_radius`). Scored instance by instance here and block by block in
//! `dispatch/lanes.rs`.

use super::score::Scoring;
use super::start::Draw;
use super::waypoint::{fly_to, row_of};
use super::{Episode, Outcome, TaskConfig, TaskModel, OBS_DIM_HOVER, OBS_STATE_DIM};
use crate::dynamics::State;
use crate::env::check::positive;
use crate::error::Result;

/// Default of the config key `success_radius`, m.
pub const DEFAULT_SUCCESS_RADIUS: f64 = 0.1;

/// Task hover, resolved from its config.
#[derive(Debug, Clone)]
pub(crate) struct Hover {
    /// The target, world frame, m.
    pub(super) target: [f64; 3],
    /// Squared success radius, m^2.
    pub(super) success_radius2: f64,
}

impl TaskModel for Hover {
    const KEYS: &'static [&'static str] = &["target", "success_radius"];

    fn validate(cfg: &TaskConfig) -> Result<()> {
        positive("success_radius", cfg.success_radius)
    }

    fn from_config(cfg: &TaskConfig) -> Self {
        Self {
            target: cfg.target,
            success_radius2: cfg.success_radius * cfg.success_radius,
        }
    }

    fn obs_dim_of(_: &TaskConfig) -> usize {
        OBS_DIM_HOVER
    }

    fn obs_dim(&self) -> usize {
        OBS_DIM_HOVER
    }

    fn fixed_waypoints(&self) -> Option<Vec<[f64; 3]>> {
        Some(vec![self.target])
    }

    #[inline]
    fn start(&self, d: &Draw, hover_speeds: [f64; 4]) -> State<f64> {
        d.about(self.target, hover_speeds)
    }

    /// Success: within `success_radius` of the target, not crashed.
    #[inline(always)]
    fn evaluate(
        &self,
        sc: &Scoring,
        s: &State<f64>,
        _: u64,
        ep: &mut Episode<'_>,
        a: &[f64; 4],
        a_prev: &[f64; 4],
    ) -> Outcome {
        let Some(x) = sc.terms(s, fly_to(s, ep), s.v, a, a_prev) else {
            return sc.unrepresentable();
        };
        Outcome {
            reward: sc.settle(x.shaping - x.action, x.crashed),
            crashed: x.crashed,
            success: !x.crashed && x.e2 <= self.success_radius2,
        }
    }

    #[inline(always)]
    fn write_obs(
        &self,
        row: &mut [f32],
        copy: &mut [f32],
        state_part: &[f64; OBS_STATE_DIM],
        prev_action: [f32; 4],
        _: &[[f64; 3]],
        _: usize,
        _: u64,
    ) {
        // Fixed lengths, which compile to inline moves; a copy of `obs_dim()` values would
        // call memcpy.
        let o: [f32; OBS_DIM_HOVER] = row_of(state_part, prev_action);
        row[..OBS_DIM_HOVER].copy_from_slice(&o);
        if !copy.is_empty() {
            copy[..OBS_DIM_HOVER].copy_from_slice(&o);
        }
    }
}
