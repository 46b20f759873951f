//! Task takeoff_landing: from rest on the ground, climb to a hover point, hold it, descend
//! and land back at the start; its options (config keys `takeoff_height`, `climb_time`,
//! `hold_time`, `land_time`, `landing_speed`, `landing_crash_speed`, `landing_radius`), its
//! reference, the floor, its observation columns and its scoring.
//!
//! Reference (docs/environment.md states the same): with `h` the height, `Tc`, `Th`, `Tl`
//! the climb, hold and land times and the minimum-jerk blend `s(u) = 10 u^3 - 15 u^4 +
//! 6 u^5`, the reference height is `h s(t / Tc)` while climbing, `h` while holding,
//! `h (1 - s((t - Tc - Th) / Tl))` while landing and 0 after `T = Tc + Th + Tl`; x and y
//! stay at the start, the origin. Velocity and acceleration are its exact derivatives.
//!
//! The floor (`z = 0`) is rigid with full friction, applied after each env step: a step
//! that ends at or below it puts the vehicle on it (height 0, velocity and body rates zero,
//! attitude kept), so nothing rests below the floor and a vehicle with too little thrust
//! lies still on it. The physics substeps of one env step know no floor, so within a step
//! the vehicle may dip below it by at most one step's fall before the step's end puts it
//! back. A touchdown is the first step on the floor after one above it; its speed is the
//! descent speed `-v_z` at that step's end.

use super::track::{min_jerk, Reference};
use super::{norm2, obs_value, representable, Outcome, Task, OBS_STATE_DIM};
use crate::dynamics::State;
use crate::env::check::{invalid, positive};
use crate::error::Result;

/// Observation length of task takeoff_landing: hover's 22, the reference velocity and
/// acceleration, the height above the floor and the time until the reference lands.
pub const OBS_DIM_LANDING: usize = 30;

/// The options of task takeoff_landing (read by no other task).
#[derive(Debug, Clone, PartialEq)]
pub struct LandingOptions {
    /// Hover height above the start, m (key `takeoff_height`).
    pub height: f64,
    /// Climb, hold and land durations, s (keys `climb_time`, `hold_time`, `land_time`).
    pub climb_time: f64,
    /// See `climb_time`.
    pub hold_time: f64,
    /// See `climb_time`.
    pub land_time: f64,
    /// Success: every touchdown of the episode at most this fast, m/s (key
    /// `landing_speed`).
    pub landing_speed: f64,
    /// A touchdown faster than this ends the episode as a crash, m/s (key
    /// `landing_crash_speed`; inf: never).
    pub crash_speed: f64,
    /// Success: at rest on the floor within this horizontal distance of the start at the
    /// episode's end, m (key `landing_radius`).
    pub radius: f64,
}

impl Default for LandingOptions {
    fn default() -> Self {
        Self {
            height: 1.0,
            climb_time: 3.0,
            hold_time: 3.0,
            land_time: 4.0,
            landing_speed: 0.3,
            crash_speed: 3.0,
            radius: 0.1,
        }
    }
}

impl LandingOptions {
    /// The config keys of these options.
    pub const KEYS: [&'static str; 7] = [
        "takeoff_height",
        "climb_time",
        "hold_time",
        "land_time",
        "landing_speed",
        "landing_crash_speed",
        "landing_radius",
    ];

    /// Checks every option; the error names its key.
    pub fn validate(&self) -> Result<()> {
        for (arg, v) in [
            ("takeoff_height", self.height),
            ("climb_time", self.climb_time),
            ("hold_time", self.hold_time),
            ("land_time", self.land_time),
            ("landing_speed", self.landing_speed),
            ("landing_radius", self.radius),
        ] {
            positive(arg, v)?;
        }
        if self.crash_speed.is_nan() || self.crash_speed <= 0.0 {
            return Err(invalid(
                "landing_crash_speed",
                "a speed > 0 m/s (inf = never a crash)",
                self.crash_speed,
            ));
        }
        Ok(())
    }
}

/// What the floor did on one step ([`Landing::floor`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// The vehicle ends the step on the floor.
    pub on_floor: bool,
    /// The step moved the vehicle back onto the floor (the state changed).
    pub clamped: bool,
    /// This step is a touchdown: its descent speed, m/s (0 when none).
    pub touchdown: f64,
}

/// The reference and floor of task takeoff_landing, resolved from its options.
#[derive(Debug, Clone, PartialEq)]
pub struct Landing {
    opts: LandingOptions,
    control_hz: f64,
    /// Ends of the climb, hold and land phases, s.
    ends: [f64; 3],
}

impl Landing {
    /// The task of `opts`, evaluated at episode step `k` at time `k / control_hz`.
    pub fn new(opts: &LandingOptions, control_hz: f64) -> Self {
        let c = opts.climb_time;
        let h = c + opts.hold_time;
        Self {
            opts: opts.clone(),
            control_hz,
            ends: [c, h, h + opts.land_time],
        }
    }

    /// The options.
    pub fn options(&self) -> &LandingOptions {
        &self.opts
    }

    /// Episode time of step `k`, s.
    #[inline]
    pub fn time(&self, step: u64) -> f64 {
        step as f64 / self.control_hz
    }

    /// When the reference reaches the floor again, s.
    pub fn duration(&self) -> f64 {
        self.ends[2]
    }

    /// The hover point, world frame, m.
    pub fn hover_point(&self) -> [f64; 3] {
        [0.0, 0.0, self.opts.height]
    }

    /// The reference at episode time `t` (s, >= 0).
    pub fn reference(&self, t: f64) -> Reference {
        let h = self.opts.height;
        let [c, hold, end] = self.ends;
        let (z, vz, az) = if t < c {
            let (s, ds, dds) = min_jerk(t / c);
            (h * s, h * ds / c, h * dds / (c * c))
        } else if t < hold {
            (h, 0.0, 0.0)
        } else if t < end {
            let d = self.opts.land_time;
            let (s, ds, dds) = min_jerk((t - hold) / d);
            (h * (1.0 - s), -h * ds / d, -h * dds / (d * d))
        } else {
            (0.0, 0.0, 0.0)
        };
        Reference {
            p: [0.0, 0.0, z],
            v: [0.0, 0.0, vz],
            a: [0.0, 0.0, az],
        }
    }

    /// Reference position at episode step `step`, m.
    #[inline(never)]
    pub fn position_at(&self, step: u64) -> [f64; 3] {
        self.reference(self.time(step)).p
    }

    /// Applies the floor to `s`, the state at the end of a step, `was_on_floor` telling
    /// whether the last step ended on it. A state with a non-finite value is left as it is
    /// (it is scored as a crash).
    pub fn floor(&self, s: &mut State<f64>, was_on_floor: bool) -> Contact {
        let finite = s.p.iter().chain(&s.v).chain(&s.w).all(|x| x.is_finite());
        if !(finite && s.p[2] <= 0.0) {
            return Contact {
                on_floor: false,
                clamped: false,
                touchdown: 0.0,
            };
        }
        let touchdown = if was_on_floor {
            0.0
        } else {
            (-s.v[2]).max(0.0)
        };
        let clamped = s.p[2] != 0.0 || s.v != [0.0; 3] || s.w != [0.0; 3];
        s.p[2] = 0.0;
        s.v = [0.0; 3];
        s.w = [0.0; 3];
        Contact {
            on_floor: true,
            clamped,
            touchdown,
        }
    }
}

/// What task takeoff_landing remembers of an episode between steps.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LandingMemory {
    /// The hover point was reached during the hold.
    pub hover_reached: bool,
    /// The fastest touchdown so far, m/s.
    pub touchdown_max: f32,
}

impl Task {
    /// [`Task::evaluate`] for task takeoff_landing at episode step `step` (>= 1), in state
    /// `s` after the floor made contact `c`: the error is to the reference at the step's
    /// time, the velocity term on the velocity error, a touchdown costs `touchdown` per m/s
    /// and one faster than `landing_crash_speed` is a crash (the ground crash is off: the
    /// floor holds the vehicle). Success: the hover point reached during the hold, every
    /// touchdown at most `landing_speed`, and, once the reference has landed, on the floor
    /// within `landing_radius` of the start.
    #[inline(never)]
    #[allow(clippy::too_many_arguments)]
    pub(in crate::env) fn evaluate_landing(
        &self,
        l: &Landing,
        s: &State<f64>,
        step: u64,
        c: &Contact,
        mem: &mut LandingMemory,
        a: &[f64; 4],
        a_prev: &[f64; 4],
    ) -> Outcome {
        let t = l.time(step);
        let r = l.reference(t);
        let e: [f64; 3] = std::array::from_fn(|k| s.p[k] - r.p[k]);
        if !representable(&e, s) {
            return Outcome {
                reward: -self.reward.crash,
                crashed: true,
                success: false,
            };
        }
        let e2 = norm2(e);
        let opts = l.options();
        let crashed =
            s.r[8] < self.cos_max_tilt || e2 > self.max_distance2 || c.touchdown > opts.crash_speed;
        let ev: [f64; 3] = std::array::from_fn(|k| s.v[k] - r.v[k]);
        let w = &self.reward;
        let mut reward =
            w.alive - w.pos * e2.sqrt() - w.vel * norm2(ev).sqrt() - w.rate * norm2(s.w).sqrt();
        let (mut a2, mut d2) = (0.0, 0.0);
        for k in 0..4 {
            a2 += a[k] * a[k];
            let d = a[k] - a_prev[k];
            d2 += d * d;
        }
        reward -= w.action * a2 + w.smooth * d2 + w.touchdown * c.touchdown;
        mem.touchdown_max = mem.touchdown_max.max(c.touchdown as f32);
        let hover = l.hover_point();
        let dh: [f64; 3] = std::array::from_fn(|k| s.p[k] - hover[k]);
        if t >= l.ends[0] && t <= l.ends[1] && norm2(dh) <= self.success_radius2 {
            mem.hover_reached = true;
        }
        if crashed {
            reward -= w.crash;
        }
        let landed = t >= l.duration()
            && c.on_floor
            && s.p[0] * s.p[0] + s.p[1] * s.p[1] <= opts.radius * opts.radius;
        Outcome {
            reward,
            crashed,
            success: !crashed
                && mem.hover_reached
                && landed
                && mem.touchdown_max as f64 <= opts.landing_speed,
        }
    }

    /// [`Task::write_obs`] for task takeoff_landing at episode step `step`: the state part
    /// (its position error to the reference now), the previous action, the reference
    /// velocity and acceleration now, the (observed) height above the floor and the time
    /// until the reference lands (0 after).
    #[inline(never)]
    pub(super) fn write_landing_obs(
        l: &Landing,
        row: &mut [f32],
        copy: &mut [f32],
        state_part: &[f64; OBS_STATE_DIM],
        prev_action: [f32; 4],
        step: u64,
    ) {
        let row = &mut row[..OBS_DIM_LANDING];
        for (o, &x) in row.iter_mut().zip(state_part) {
            *o = obs_value(x);
        }
        row[OBS_STATE_DIM..OBS_STATE_DIM + 4].copy_from_slice(&prev_action);
        let t = l.time(step);
        let r = l.reference(t);
        for c in 0..3 {
            row[22 + c] = obs_value(r.v[c]);
            row[25 + c] = obs_value(r.a[c]);
        }
        // From the observed error, so noise on the position shows here too.
        row[28] = obs_value(state_part[2] + r.p[2]);
        row[29] = (l.duration() - t).max(0.0) as f32;
        if !copy.is_empty() {
            copy[..OBS_DIM_LANDING].copy_from_slice(row);
        }
    }
}

#[cfg(test)]
#[path = "landing_tests.rs"]
mod tests;
