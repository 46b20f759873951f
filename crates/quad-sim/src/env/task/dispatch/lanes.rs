//! Task hover scored block by block: [`Task::evaluate`] and [`Task::observe`] for
//! [`LANES`] instances at once, straight from the batch's lane-major state, in branch-free
//! loops the compiler vectorises (built for AVX2 when the CPU has it, without FMA), so that
//! every lane is bitwise what the scalar path gives its instance.

use super::{Model, Task};
use crate::batch::StateBlock;
use crate::env::task::hover::Hover;
use crate::env::task::score::{add_motor, Scoring};
use crate::env::task::{obs_value, OBS_STATE_DIM};
use crate::lanes::LANES;

/// The scores and observations of one block of hover instances, lane by lane. Written in
/// place, block after block: built and returned by value, it was zeroed (a `memset` call)
/// once per block.
#[derive(Debug, Clone, Default)]
pub(in crate::env) struct HoverBlock {
    pub(in crate::env) reward: [f64; LANES],
    pub(in crate::env) crashed: [bool; LANES],
    pub(in crate::env) success: [bool; LANES],
    /// Distance to the target, m (f32, as in the info).
    pub(in crate::env) distance: [f32; LANES],
    /// The observation's state part in observation units ([`obs_value`]), component-major.
    pub(in crate::env) obs: [[f32; LANES]; OBS_STATE_DIM],
}

/// What [`Task::score_hover_block`] reads for one block: the batch's lane-major state
/// (component `c` of lane `l` at `c * LANES + l`) and, per lane, the action terms of the
/// reward ([`action_sums`]).
#[derive(Clone, Copy)]
pub(in crate::env) struct HoverLanes<'a> {
    pub(in crate::env) state: StateBlock<'a>,
    /// Sum of squares of this step's normalized action.
    pub(in crate::env) a2: &'a [f64; LANES],
    /// Sum of squares of its change from the previous action.
    pub(in crate::env) d2: &'a [f64; LANES],
}

/// Per lane, the sums of squares of this normalized action `a` and of its change from
/// `a_prev` (both component-major, `[c][l]`), summed motor by motor as the scalar path sums
/// them ([`add_motor`]), lanes innermost so that the loop vectorises.
#[inline(always)]
pub(in crate::env) fn action_sums(
    a: &[[f64; LANES]; 4],
    a_prev: &[[f64; LANES]; 4],
) -> ([f64; LANES], [f64; LANES]) {
    let (mut a2, mut d2) = ([0.0; LANES], [0.0; LANES]);
    for c in 0..4 {
        for l in 0..LANES {
            add_motor(&mut a2[l], &mut d2[l], a[c][l], a_prev[c][l]);
        }
    }
    (a2, d2)
}

impl Task {
    /// True when [`Task::score_hover_block`] applies: task hover.
    pub(in crate::env) fn lane_scoring(&self) -> bool {
        matches!(self.model, Model::Hover(_))
    }

    /// Scores and observes one block of hover instances (see [`HoverLanes`]); nothing on
    /// the other tasks ([`Task::lane_scoring`]).
    #[inline]
    pub(in crate::env) fn score_hover_block(&self, x: HoverLanes<'_>, out: &mut HoverBlock) {
        if let Model::Hover(h) = &self.model {
            score_block(h, &self.scoring, x, out)
        }
    }
}

/// Scores and observes one block of instances of task `h` (see [`HoverLanes`]) with the
/// shared terms of `sc`.
#[inline]
fn score_block(h: &Hover, sc: &Scoring, x: HoverLanes<'_>, out: &mut HoverBlock) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2 (checked just above).
        unsafe { score_block_avx2(h, sc, x, out) };
        return;
    }
    score_block_body(h, sc, x, out)
}

/// [`score_block`] compiled for AVX2, as the physics kernel is. No FMA, so the
/// results are bitwise those of the portable build.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn score_block_avx2(h: &Hover, sc: &Scoring, x: HoverLanes<'_>, out: &mut HoverBlock) {
    score_block_body(h, sc, x, out)
}

/// The rare part of [`score_block`], for a block with a non-finite value or one
/// beyond f32's range in its observation: the lanes with such a value (a state the
/// observation cannot represent, [`representable`](crate::env::task::representable))
/// scored as the scalar path scores them ([`Scoring::unrepresentable`]), then the
/// observation's non-finite values set to 0 ([`obs_value`]). Out of line, so that the
/// common path stays branch-free.
#[cold]
#[inline(never)]
fn score_rare_lanes(sc: &Scoring, out: &mut HoverBlock) {
    for l in 0..LANES {
        if !out.obs.iter().fold(true, |ok, row| ok & row[l].is_finite()) {
            let o = sc.unrepresentable();
            out.reward[l] = o.reward;
            out.crashed[l] = o.crashed;
            out.success[l] = o.success;
        }
    }
    for v in out.obs.iter_mut().flatten() {
        *v = obs_value(*v as f64);
    }
}

/// The body of [`score_block`]: branch-free loops over the lanes, each lane's
/// reward and crash from the scalar path's functions ([`Scoring`]).
#[inline(always)]
fn score_block_body(h: &Hover, sc: &Scoring, x: HoverLanes<'_>, out: &mut HoverBlock) {
    let HoverLanes { a2, d2, state } = x;
    let StateBlock { p, v, r, w } = state;
    let t = h.target;
    let at = |x: &[f64], c: usize, l: usize| x[c * LANES + l];
    let norm2 = |x: &[f64], l: usize| {
        at(x, 0, l) * at(x, 0, l) + at(x, 1, l) * at(x, 1, l) + at(x, 2, l) * at(x, 2, l)
    };
    // Plain loops, not nested `array::from_fn`: that became an out-of-line call built
    // without AVX2, whose result was read back through memory (a quarter of this time).
    let mut e = [[0.0; LANES]; 3];
    let (mut e2, mut reward) = ([0.0; LANES], [0.0; LANES]);
    for c in 0..3 {
        for l in 0..LANES {
            e[c][l] = at(p, c, l) - t[c];
        }
    }
    // The observation's state part as f32, then whether the state is representable from
    // it: `x * 0` is 0 for finite `x` and NaN for inf and NaN, and NaN survives the sum,
    // so a zero sum of the 18 f32 values, 8 lanes to a vector, proves every value finite
    // in f32. Only a block with a sum that is not zero (a non-finite state, or a value
    // beyond f32's range) has lanes to score as a crash and observation values to set
    // to 0 (`score_rare_lanes`).
    for c in 0..3 {
        for l in 0..LANES {
            out.obs[c][l] = e[c][l] as f32;
            out.obs[3 + c][l] = at(v, c, l) as f32;
            out.obs[15 + c][l] = at(w, c, l) as f32;
        }
    }
    for c in 0..9 {
        for l in 0..LANES {
            out.obs[6 + c][l] = at(r, c, l) as f32;
        }
    }
    let mut z32 = [0.0f32; LANES];
    for row in &out.obs {
        for l in 0..LANES {
            z32[l] += row[l] * 0.0;
        }
    }
    for l in 0..LANES {
        e2[l] = e[0][l] * e[0][l] + e[1][l] * e[1][l] + e[2][l] * e[2][l];
        reward[l] = sc.shaping(e2[l], norm2(v, l), norm2(w, l));
    }
    for l in 0..LANES {
        reward[l] -= sc.action_cost(a2[l], d2[l]);
    }
    for l in 0..LANES {
        let crashed = sc.crashed(at(p, 2, l), at(r, 8, l), e2[l]);
        out.reward[l] = sc.settle(reward[l], crashed);
        out.crashed[l] = crashed;
        out.success[l] = !crashed & (e2[l] <= h.success_radius2);
        out.distance[l] = e2[l].sqrt() as f32;
    }
    // Last, so that nothing above depends on a branch (the loops stay vectorised).
    if !z32.iter().fold(true, |ok, &z| ok & (z == 0.0)) {
        score_rare_lanes(sc, out);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::task::{RewardWeights, State, OBS_DIM_HOVER};
    use crate::env::EnvConfig;
    use crate::rng::{stream, symmetric};

    #[test]
    fn hover_block_scoring_matches_evaluate_and_observe_bitwise() {
        let cfg = EnvConfig {
            reward: RewardWeights {
                action: 0.3,
                smooth: 0.7,
                ..RewardWeights::default()
            },
            ..EnvConfig::default()
        };
        let task = Task::new(&cfg.task_config());
        assert!(task.lane_scoring());
        let mut rng = stream(5, 0);
        for round in 0..200 {
            let mut states: Vec<State<f64>> = (0..LANES)
                .map(|_| task.sample_start(&mut rng, [0.0; 4]))
                .collect();
            // Lanes that crash (below ground, tilted over, far away), diverged to inf or NaN,
            // or hold finite values beyond f32's range (a crash too: the observation cannot
            // represent them), and lanes with huge values f32 still holds (no crash). Every
            // other round alters a second lane, so that a block holds two rare lanes.
            let lane = round % LANES;
            let huge = round % 13;
            let second = [(round / 2 + 5, (lane + 3) % LANES)];
            for &(k, l) in [(round, lane)].iter().chain(&second[..round % 2]) {
                let s = &mut states[l];
                match k % 13 {
                    0 => s.p[2] = -0.01,
                    1 => s.r[8] = -0.5,
                    2 => s.p[0] += 30.0,
                    3 => s.v[1] = f64::NAN,
                    4 => s.w[2] = f64::INFINITY,
                    5 => s.r[4] = f64::NEG_INFINITY,
                    6 => s.v[0] = -1e100,
                    7 => s.w[1] = 4.6e75,
                    8 => s.p[1] = 1e39,
                    9 => s.r[2] = 3.5e38,
                    10 => s.w[0] = -(f32::MAX as f64),
                    11 => s.v[2] = 1e38,
                    _ => s.w[2] = 3.0e38,
                }
            }
            let a: [[f64; LANES]; 4] =
                std::array::from_fn(|_| std::array::from_fn(|_| symmetric(&mut rng, 1.0)));
            let a_prev: [[f64; LANES]; 4] =
                std::array::from_fn(|_| std::array::from_fn(|_| symmetric(&mut rng, 1.0)));
            let lanes = |f: &dyn Fn(&State<f64>) -> &[f64]| -> Vec<f64> {
                let d = f(&states[0]).len();
                (0..d * LANES)
                    .map(|x| f(&states[x % LANES])[x / LANES])
                    .collect()
            };
            let (p, v, r, w) = (
                lanes(&|s| &s.p),
                lanes(&|s| &s.v),
                lanes(&|s| &s.r),
                lanes(&|s| &s.w),
            );
            let mut h = HoverBlock::default();
            let (a2, d2) = action_sums(&a, &a_prev);
            task.score_hover_block(
                HoverLanes {
                    state: StateBlock {
                        p: p[..].try_into().unwrap(),
                        v: v[..].try_into().unwrap(),
                        r: r[..].try_into().unwrap(),
                        w: w[..].try_into().unwrap(),
                    },
                    a2: &a2,
                    d2: &d2,
                },
                &mut h,
            );
            let wps = [cfg.target];
            for (l, s) in states.iter().enumerate() {
                let (al, pl) = (a.map(|c| c[l]), a_prev.map(|c| c[l]));
                let mut reached = 0;
                let out = task.evaluate(s, &wps, &mut reached, 1, &mut 0.0, &al, &pl);
                assert_eq!(h.reward[l].to_bits(), out.reward.to_bits(), "lane {l}");
                assert_eq!((h.crashed[l], h.success[l]), (out.crashed, out.success));
                let o = task.observe(s, &wps, 0, 1);
                let d = (o[0] * o[0] + o[1] * o[1] + o[2] * o[2]).sqrt() as f32;
                assert_eq!(h.distance[l].to_bits(), d.to_bits());
                let mut row = [0.0f32; OBS_DIM_HOVER];
                task.write_obs(&mut row, &mut [], &o, [0.0; 4], &wps, 0, 1);
                for c in 0..OBS_STATE_DIM {
                    assert_eq!(h.obs[c][l].to_bits(), row[c].to_bits(), "lane {l}, {c}");
                }
            }
            assert!(h.reward.iter().all(|r| r.is_finite()), "round {round}");
            if [10, 11, 12].contains(&huge) {
                assert!(
                    !h.crashed[lane],
                    "round {round}: f32 holds the altered lane"
                );
            } else {
                assert!(
                    h.crashed[lane],
                    "round {round}: the altered lane must crash"
                );
            }
        }
    }
}
