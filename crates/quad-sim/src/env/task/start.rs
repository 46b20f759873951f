//! The random part of a start state every task draws alike: offsets of position,
//! velocity and body rates in balls, a tilt about a horizontal axis and a yaw. Each task
//! places them about its own nominal start ([`super::TaskModel::start`]).

use super::TaskConfig;
use crate::rng::{in_ball, symmetric, unit, EnvRng};
use crate::so3::matmul;
use std::f64::consts::PI;

/// The ranges of the start draw, resolved from a config.
#[derive(Debug, Clone)]
pub(crate) struct StartRanges {
    init_pos: f64,
    init_vel: f64,
    init_tilt: f64,
    init_rate: f64,
    random_yaw: bool,
}

/// One drawn start: offsets to add to a task's nominal start.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Draw {
    /// Position offset, m.
    pub(crate) dp: [f64; 3],
    /// Velocity, m/s.
    pub(crate) v: [f64; 3],
    /// Attitude, row-major.
    pub(crate) r: [f64; 9],
    /// Body rates, rad/s.
    pub(crate) w: [f64; 3],
}

impl StartRanges {
    /// The ranges of `cfg` (assumed validated).
    pub(crate) fn new(cfg: &TaskConfig) -> Self {
        let tilt = cfg.init_tilt_deg.to_radians();
        Self {
            init_pos: cfg.init_pos_range,
            init_vel: cfg.init_vel_range,
            init_tilt: tilt,
            init_rate: cfg.init_rate_range,
            random_yaw: cfg.task.randomized_start() || tilt > 0.0,
        }
    }

    /// Draws position offset, velocity, yaw, tilt, tilt axis and rates, in that order (each
    /// skipped when its range is zero): position, velocity and rates in balls, tilt uniform
    /// up to the configured angle about a uniform horizontal axis, then yaw uniform in
    /// `[-pi, pi)`.
    #[inline]
    pub(crate) fn draw(&self, rng: &mut EnvRng) -> Draw {
        let dp = in_ball(rng, self.init_pos);
        let v = in_ball(rng, self.init_vel);
        let yaw = if self.random_yaw {
            symmetric(rng, PI)
        } else {
            0.0
        };
        let (tilt, axis) = if self.init_tilt > 0.0 {
            (self.init_tilt * unit(rng), 2.0 * PI * unit(rng))
        } else {
            (0.0, 0.0)
        };
        let w = in_ball(rng, self.init_rate);
        Draw {
            dp,
            v,
            r: attitude(yaw, tilt, axis),
            w,
        }
    }
}

impl Draw {
    /// The start at `start` plus the drawn offset, motors at `m`.
    #[inline]
    pub(crate) fn about(&self, start: [f64; 3], m: [f64; 4]) -> crate::dynamics::State<f64> {
        crate::dynamics::State {
            p: [
                start[0] + self.dp[0],
                start[1] + self.dp[1],
                start[2] + self.dp[2],
            ],
            v: self.v,
            r: self.r,
            w: self.w,
            m,
        }
    }
}

/// `Rz(yaw) Rot(u, tilt)` with the horizontal axis `u = (cos axis, sin axis, 0)`, row-major
/// (Rodrigues' formula, paper eq. 55).
pub fn attitude(yaw: f64, tilt: f64, axis: f64) -> [f64; 9] {
    let (s, c) = tilt.sin_cos();
    let (b, a) = axis.sin_cos();
    let k = 1.0 - c;
    let tilt_m = [
        1.0 + k * (a * a - 1.0),
        k * a * b,
        s * b,
        k * a * b,
        1.0 + k * (b * b - 1.0),
        -s * a,
        -s * b,
        s * a,
        c,
    ];
    let (sy, cy) = yaw.sin_cos();
    let yaw_m = [cy, -sy, 0.0, sy, cy, 0.0, 0.0, 0.0, 1.0];
    matmul(&yaw_m, &tilt_m)
}
