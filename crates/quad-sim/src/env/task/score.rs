//! The reward and crash arithmetic every task shares: the alive bonus less the position,
//! velocity and body-rate terms, the action and smoothness terms, the crash tests (below
//! ground, tilted over, too far) and the crash penalty, and the rule for a state the
//! observation cannot represent. Each task layers its own terms on top (the waypoint bonus,
//! track's error sum, landing's touchdown); the hover lanes (`dispatch/lanes.rs`) call the same
//! functions lane by lane, so that their lanes stay bitwise what the scalar path gives.

use super::{Outcome, TaskConfig};
use crate::dynamics::State;
use crate::env::settings::RewardWeights;
use std::ops::{Add, Mul, Sub};

/// The shared reward weights and crash limits of a task, resolved from its config.
#[derive(Debug, Clone)]
pub(crate) struct Scoring {
    /// The reward weights (a task reads its own extra weights here too).
    pub(crate) weights: RewardWeights,
    cos_max_tilt: f64,
    max_distance2: f64,
    ground: bool,
}

/// The shared terms of one scored state ([`Scoring::terms`]).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Terms {
    /// Squared position error, m^2.
    pub(crate) e2: f64,
    /// A shared crash test failed ([`Scoring::crashed`]).
    pub(crate) crashed: bool,
    /// Alive bonus less the position, velocity and rate terms ([`Scoring::shaping`]).
    pub(crate) shaping: f64,
    /// The action and smoothness terms ([`Scoring::action_cost`]).
    pub(crate) action: f64,
}

impl Scoring {
    /// The weights and limits of `cfg`; `ground` whether being below `z = 0` is a crash.
    pub(crate) fn new(cfg: &TaskConfig, ground: bool) -> Self {
        Self {
            weights: cfg.reward,
            // acos(R22) > max_tilt  <=>  R22 < cos(max_tilt) on [0, pi].
            cos_max_tilt: cfg.max_tilt_deg.to_radians().cos(),
            max_distance2: cfg.max_distance * cfg.max_distance,
            ground,
        }
    }

    /// Whether a state at height `z`, with rotation entry `R22` `r22` and squared position
    /// error `e2` crashed: below ground (when that counts), tilted beyond the limit, or too
    /// far from the target.
    #[inline(always)]
    pub(crate) fn crashed(&self, z: f64, r22: f64, e2: f64) -> bool {
        // `|`, not `||`: no branches, so the lane loops vectorise.
        (self.ground & (z < 0.0)) | (r22 < self.cos_max_tilt) | (e2 > self.max_distance2)
    }

    /// The alive bonus less the position, velocity and rate terms, from the squared
    /// position error `e2`, squared velocity (error) `v2` and squared body rate `w2`.
    #[inline(always)]
    pub(crate) fn shaping(&self, e2: f64, v2: f64, w2: f64) -> f64 {
        let k = &self.weights;
        k.alive - k.pos * e2.sqrt() - k.vel * v2.sqrt() - k.rate * w2.sqrt()
    }

    /// The action and smoothness terms from the sums of squares of the action `a2` and of
    /// its change `d2` ([`action_sums`]).
    #[inline(always)]
    pub(crate) fn action_cost(&self, a2: f64, d2: f64) -> f64 {
        self.weights.action * a2 + self.weights.smooth * d2
    }

    /// `reward` less the crash penalty when `crashed`.
    #[inline(always)]
    pub(crate) fn settle(&self, reward: f64, crashed: bool) -> f64 {
        if crashed {
            reward - self.weights.crash
        } else {
            reward
        }
    }

    /// The outcome of a state the observation cannot represent ([`representable`]): a
    /// crash with reward `-crash`, since its shaping terms may overflow.
    #[inline(always)]
    pub(crate) fn unrepresentable(&self) -> Outcome {
        Outcome {
            reward: -self.weights.crash,
            crashed: true,
            success: false,
        }
    }

    /// The shared terms of state `s` at position error `e` and velocity (error) `ev`, with
    /// this action `a` and the previous `a_prev` (normalized, 0 = hover); `None` when the
    /// observation cannot represent the state ([`Scoring::unrepresentable`]).
    #[inline(always)]
    pub(crate) fn terms(
        &self,
        s: &State<f64>,
        e: [f64; 3],
        ev: [f64; 3],
        a: &[f64; 4],
        a_prev: &[f64; 4],
    ) -> Option<Terms> {
        if !representable(&e, s) {
            return None;
        }
        let e2 = norm2(e);
        let (a2, d2) = action_sums(a, a_prev);
        Some(Terms {
            e2,
            crashed: self.crashed(s.p[2], s.r[8], e2),
            shaping: self.shaping(e2, norm2(ev), norm2(s.w)),
            action: self.action_cost(a2, d2),
        })
    }
}

/// The arithmetic of the action terms: f64 on the scalar path and in the lane loops, a
/// register of lanes where the block path sums them (`block.rs`).
pub(crate) trait Arith:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self>
{
}

impl<T: Copy + Add<Output = T> + Sub<Output = T> + Mul<Output = T>> Arith for T {}

/// Adds one motor's terms to the sums of squares of the action (`a2`, from `a`) and of its
/// change (`d2`, from `a - a_prev`).
#[inline(always)]
pub(crate) fn add_motor<T: Arith>(a2: &mut T, d2: &mut T, a: T, a_prev: T) {
    *a2 = *a2 + a * a;
    let d = a - a_prev;
    *d2 = *d2 + d * d;
}

/// The sums of squares of the action `a` and of its change from `a_prev`, motor by motor.
#[inline(always)]
pub(crate) fn action_sums(a: &[f64; 4], a_prev: &[f64; 4]) -> (f64, f64) {
    let (mut a2, mut d2) = (0.0, 0.0);
    for k in 0..4 {
        add_motor(&mut a2, &mut d2, a[k], a_prev[k]);
    }
    (a2, d2)
}

/// Whether the observation's state part (position error `e`, velocity, rotation, body
/// rates of `s`) holds only values finite in f32: what the tasks score as a crash when not
/// (`Scoring::unrepresentable`), and the block path finds from the f32 values themselves.
#[inline(always)]
pub fn representable(e: &[f64; 3], s: &State<f64>) -> bool {
    // Plain loops rather than an iterator chain, whose `fold` LLVM may leave out of line
    // once two tasks call this.
    let mut ok = true;
    for part in [e, &s.v, &s.w] {
        for &x in part {
            ok &= (x as f32).is_finite();
        }
    }
    for &x in &s.r {
        ok &= (x as f32).is_finite();
    }
    ok
}

/// Squared Euclidean norm.
#[inline(always)]
pub(crate) fn norm2(x: [f64; 3]) -> f64 {
    x[0] * x[0] + x[1] * x[1] + x[2] * x[2]
}
