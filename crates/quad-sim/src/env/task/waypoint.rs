//! The waypoint tasks: waypoint (a configured list, or one drawn per episode; config keys
//! `waypoints`, `num_waypoints`, `waypoint_range`, `waypoint_radius`), square and
//! takeoff-forward (fixed lists). The instance flies to its waypoints in order; reaching
//! the current one pays the bonus and moves the target to the next.

use super::score::Scoring;
use super::start::Draw;
use super::{
    Episode, ObsColumns, Outcome, TaskConfig, TaskKind, TaskModel, OBS_DIM_WAYPOINT, OBS_STATE_DIM,
};
use crate::dynamics::State;
use crate::env::check::{invalid, non_negative, positive, MAX_COUNT};
use crate::env::task::obs_value;
use crate::error::Result;
use crate::rng::{symmetric, EnvRng};

/// Start of task square: hovering here.
pub const SQUARE_START: [f64; 3] = [0.0, 0.0, 1.0];
/// Waypoints of task square.
pub const SQUARE_WAYPOINTS: [[f64; 3]; 4] = [
    [1.0, 0.0, 1.0],
    [1.0, 1.0, 1.0],
    [0.0, 1.0, 1.0],
    [0.0, 0.0, 1.0],
];
/// Start of task takeoff-forward: at rest, level, on the ground (motors at hover speed, since
/// the simulator has no ground contact to hold the frame while they spin up).
pub const TAKEOFF_START: [f64; 3] = [0.0, 0.0, 0.0];
/// Waypoints of task takeoff-forward: climb to 1 m, then 2 m forward.
pub const TAKEOFF_WAYPOINTS: [[f64; 3]; 2] = [[0.0, 0.0, 1.0], [2.0, 0.0, 1.0]];
/// Centre of the box random waypoints are drawn in, m.
pub const WAYPOINT_BOX_CENTRE: [f64; 3] = [0.0, 0.0, 2.0];
/// Lowest altitude of a random waypoint, m.
pub const WAYPOINT_MIN_Z: f64 = 0.5;

/// A waypoint task, resolved from its config.
#[derive(Debug, Clone)]
pub(crate) struct Waypoints {
    start: [f64; 3],
    /// The list every instance flies, or `None` when each episode draws its own.
    fixed: Option<Vec<[f64; 3]>>,
    num_waypoints: usize,
    waypoint_range: f64,
    max_distance2: f64,
    waypoint_radius2: f64,
}

/// The position error of `s` to the target of episode `ep`: its waypoint `reached`, or the
/// last once all are reached.
#[inline(always)]
pub(super) fn fly_to(s: &State<f64>, ep: &Episode<'_>) -> [f64; 3] {
    let t = ep.waypoints[ep.reached.min(ep.waypoints.len() - 1)];
    [s.p[0] - t[0], s.p[1] - t[1], s.p[2] - t[2]]
}

/// The first `N` values of an observation row: the state part ([`obs_value`]), the previous
/// action, zeros after.
#[inline(always)]
pub(super) fn row_of<const N: usize>(
    state_part: &[f64; OBS_STATE_DIM],
    prev_action: [f32; 4],
) -> [f32; N] {
    let mut o = [0.0f32; N];
    for (o, &x) in o.iter_mut().zip(state_part) {
        *o = obs_value(x);
    }
    o[OBS_STATE_DIM..OBS_STATE_DIM + 4].copy_from_slice(&prev_action);
    o
}

impl TaskModel for Waypoints {
    const KEYS: &'static [&'static str] = &[
        "waypoints",
        "num_waypoints",
        "waypoint_range",
        "waypoint_radius",
    ];

    fn validate(cfg: &TaskConfig) -> Result<()> {
        if let Some(w) = cfg.waypoints {
            if cfg.task != TaskKind::Waypoint {
                return Err(invalid(
                    "waypoints",
                    "None unless task is 'waypoint' (square and takeoff-forward have fixed waypoints)",
                    format!("{} waypoints with task '{}'", w.len(), cfg.task),
                ));
            }
            if w.is_empty() || w.len() > MAX_COUNT {
                return Err(invalid(
                    "waypoints",
                    "a (k, 3) list with 1 <= k <= 10000",
                    format!("{} waypoints", w.len()),
                ));
            }
            if let Some((k, p)) = w
                .iter()
                .enumerate()
                .find(|(_, p)| p.iter().any(|c| !c.is_finite()))
            {
                return Err(invalid(
                    "waypoints",
                    "finite positions",
                    format!("{p:?} at index {k}"),
                ));
            }
        }
        if cfg.num_waypoints == 0 || cfg.num_waypoints > MAX_COUNT {
            return Err(invalid(
                "num_waypoints",
                "an integer in 1..=10000",
                cfg.num_waypoints,
            ));
        }
        non_negative("waypoint_range", cfg.waypoint_range)?;
        positive("waypoint_radius", cfg.waypoint_radius)
    }

    fn from_config(cfg: &TaskConfig) -> Self {
        let (start, fixed) = match cfg.task {
            TaskKind::Square => (SQUARE_START, Some(SQUARE_WAYPOINTS.to_vec())),
            TaskKind::TakeoffForward => (TAKEOFF_START, Some(TAKEOFF_WAYPOINTS.to_vec())),
            _ => (cfg.target, cfg.waypoints.map(<[_]>::to_vec)),
        };
        Self {
            start,
            num_waypoints: fixed.as_ref().map_or(cfg.num_waypoints, Vec::len),
            fixed,
            waypoint_range: cfg.waypoint_range,
            max_distance2: cfg.max_distance * cfg.max_distance,
            waypoint_radius2: cfg.waypoint_radius * cfg.waypoint_radius,
        }
    }

    fn obs_dim_of(_: &TaskConfig) -> usize {
        OBS_DIM_WAYPOINT
    }

    fn obs_dim(&self) -> usize {
        OBS_DIM_WAYPOINT
    }

    fn obs_columns(&self, out: &mut Vec<ObsColumns>) {
        out.push((
            "next_waypoint_offset".into(),
            OBS_STATE_DIM + 4,
            OBS_DIM_WAYPOINT,
        ));
    }

    fn fixed_waypoints(&self) -> Option<Vec<[f64; 3]>> {
        self.fixed.clone()
    }

    fn num_waypoints(&self) -> usize {
        self.num_waypoints
    }

    /// Draws in a box about [`WAYPOINT_BOX_CENTRE`], no lower than [`WAYPOINT_MIN_Z`].
    fn sample_waypoints(&self, rng: &mut EnvRng, out: &mut Vec<[f64; 3]>) {
        if self.fixed.is_some() {
            return;
        }
        out.clear();
        let h = self.waypoint_range;
        let c = WAYPOINT_BOX_CENTRE;
        // Consecutive waypoints stay within 80% of the crash distance of each other, or the
        // quad would "crash" the step after reaching one whose successor is too far away.
        let max_leg2 = 0.64 * self.max_distance2;
        for k in 0..self.num_waypoints {
            let mut p = [0.0; 3];
            for _ in 0..64 {
                p = [
                    c[0] + symmetric(rng, h),
                    c[1] + symmetric(rng, h),
                    (c[2] + symmetric(rng, h)).max(WAYPOINT_MIN_Z),
                ];
                let leg2 = out.last().map_or(0.0, |q: &[f64; 3]| {
                    (0..3).map(|j| (p[j] - q[j]) * (p[j] - q[j])).sum::<f64>()
                });
                if k == 0 || leg2 <= max_leg2 {
                    break;
                }
            }
            if let Some(q) = out.last().copied() {
                // After 64 rejections (only with a tiny max_distance), pull the point in.
                let leg2: f64 = (0..3).map(|j| (p[j] - q[j]) * (p[j] - q[j])).sum();
                if leg2 > max_leg2 {
                    let f = (max_leg2 / leg2).sqrt();
                    p = std::array::from_fn(|j| q[j] + f * (p[j] - q[j]));
                }
            }
            out.push(p);
        }
    }

    #[inline]
    fn start(&self, d: &Draw, hover_speeds: [f64; 4]) -> State<f64> {
        d.about(self.start, hover_speeds)
    }

    /// Reaching the current target pays the bonus and advances `reached`; reward and crash
    /// distance use the target the step was flying to, so reaching a waypoint never ends
    /// the episode by itself. Success: all waypoints reached.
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
        let mut reward = x.shaping - x.action;
        let n = ep.waypoints.len();
        if !x.crashed && ep.reached < n && x.e2 <= self.waypoint_radius2 {
            ep.reached += 1;
            reward += sc.weights.waypoint_bonus;
        }
        Outcome {
            reward: sc.settle(reward, x.crashed),
            crashed: x.crashed,
            success: ep.reached >= n,
        }
    }

    /// After the shared columns, the next waypoint minus the current target (zeros at the
    /// last).
    #[inline(always)]
    fn write_obs(
        &self,
        row: &mut [f32],
        copy: &mut [f32],
        state_part: &[f64; OBS_STATE_DIM],
        prev_action: [f32; 4],
        waypoints: &[[f64; 3]],
        reached: usize,
        _: u64,
    ) {
        let mut o: [f32; OBS_DIM_WAYPOINT] = row_of(state_part, prev_action);
        let k = reached.min(waypoints.len() - 1);
        if k + 1 < waypoints.len() {
            let (a, b) = (waypoints[k + 1], waypoints[k]);
            for c in 0..3 {
                o[OBS_STATE_DIM + 4 + c] = (a[c] - b[c]) as f32;
            }
        }
        row[..OBS_DIM_WAYPOINT].copy_from_slice(&o);
        if !copy.is_empty() {
            copy[..OBS_DIM_WAYPOINT].copy_from_slice(&o);
        }
    }
}
