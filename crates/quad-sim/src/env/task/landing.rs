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
//! The floor (`z = 0`) is rigid with full friction, applied after each physics step (the
//! core calls [`Landing::floor`] between substeps): a physics step that ends at or below it
//! puts the vehicle on it (height 0, velocity and body rates zero, attitude kept), so no
//! physics step starts below the floor and a vehicle with too little thrust lies still on
//! it. A touchdown is the first physics step on the floor after one above it; its speed is
//! the descent speed `-v_z` at that physics step's end, and an env step's touchdown is the
//! fastest of its physics steps'.
//!
//! Its [`TaskModel`] scores with [`Landing::score`], the floor's contact in the episode.

use super::score::{norm2, Scoring};
use super::start::Draw;
use super::track::{min_jerk, Reference};
use super::{
    obs_value, Episode, ObsColumns, Outcome, TaskConfig, TaskModel, DEFAULT_SUCCESS_RADIUS,
    OBS_STATE_DIM, TAKEOFF_START,
};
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

impl Contact {
    /// No contact: in the air, or on a task without a floor.
    pub const NONE: Contact = Contact {
        on_floor: false,
        clamped: false,
        touchdown: 0.0,
    };
}

/// The reference and floor of task takeoff_landing, resolved from its options.
#[derive(Debug, Clone, PartialEq)]
pub struct Landing {
    opts: LandingOptions,
    control_hz: f64,
    /// Ends of the climb, hold and land phases, s.
    ends: [f64; 3],
    /// The hover point counts as reached within this squared distance, m^2.
    hover_radius2: f64,
}

impl Landing {
    /// The task of `opts`, evaluated at episode step `k` at time `k / control_hz`, with the
    /// default `success_radius` for reaching the hover point.
    pub fn new(opts: &LandingOptions, control_hz: f64) -> Self {
        let c = opts.climb_time;
        let h = c + opts.hold_time;
        let r = DEFAULT_SUCCESS_RADIUS;
        Self {
            opts: opts.clone(),
            control_hz,
            ends: [c, h, h + opts.land_time],
            hover_radius2: r * r,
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

impl Landing {
    /// Scores step `step` (>= 1) in state `s` after the floor made contact `c`: the error
    /// is to the reference at the step's time, the velocity term on the velocity error, a
    /// touchdown costs `touchdown` per m/s and one faster than `landing_crash_speed` is a
    /// crash (the ground crash is off: the floor holds the vehicle). Success: the hover
    /// point reached during the hold, every touchdown at most `landing_speed`, and, once
    /// the reference has landed, on the floor within `landing_radius` of the start.
    #[inline(never)]
    #[allow(clippy::too_many_arguments)]
    pub(in crate::env) fn score(
        &self,
        sc: &Scoring,
        s: &State<f64>,
        step: u64,
        c: &Contact,
        mem: &mut LandingMemory,
        a: &[f64; 4],
        a_prev: &[f64; 4],
    ) -> Outcome {
        let t = self.time(step);
        let r = self.reference(t);
        let e: [f64; 3] = std::array::from_fn(|k| s.p[k] - r.p[k]);
        let ev: [f64; 3] = std::array::from_fn(|k| s.v[k] - r.v[k]);
        let Some(x) = sc.terms(s, e, ev, a, a_prev) else {
            return sc.unrepresentable();
        };
        let opts = &self.opts;
        let crashed = x.crashed || c.touchdown > opts.crash_speed;
        let reward = x.shaping - (x.action + sc.weights.touchdown * c.touchdown);
        mem.touchdown_max = mem.touchdown_max.max(c.touchdown as f32);
        let hover = self.hover_point();
        let dh: [f64; 3] = std::array::from_fn(|k| s.p[k] - hover[k]);
        if t >= self.ends[0] && t <= self.ends[1] && norm2(dh) <= self.hover_radius2 {
            mem.hover_reached = true;
        }
        let landed = t >= self.duration()
            && c.on_floor
            && s.p[0] * s.p[0] + s.p[1] * s.p[1] <= opts.radius * opts.radius;
        Outcome {
            reward: sc.settle(reward, crashed),
            crashed,
            success: !crashed
                && mem.hover_reached
                && landed
                && mem.touchdown_max as f64 <= opts.landing_speed,
        }
    }
}

impl TaskModel for Landing {
    const KEYS: &'static [&'static str] = &LandingOptions::KEYS;

    fn validate(cfg: &TaskConfig) -> Result<()> {
        cfg.landing.validate()
    }

    /// The hover point counts as reached within `success_radius`.
    fn from_config(cfg: &TaskConfig) -> Self {
        Self {
            hover_radius2: cfg.success_radius * cfg.success_radius,
            ..Landing::new(cfg.landing, cfg.control_hz)
        }
    }

    /// Off: the floor holds the vehicle.
    fn ground_crash(_: &TaskConfig) -> bool {
        false
    }

    fn obs_dim_of(_: &TaskConfig) -> usize {
        OBS_DIM_LANDING
    }

    fn obs_dim(&self) -> usize {
        OBS_DIM_LANDING
    }

    fn floor_contact(&self, s: &State<f64>, on_floor: bool) -> Option<(State<f64>, Contact)> {
        let mut f = *s;
        let c = self.floor(&mut f, on_floor);
        Some((f, c))
    }

    fn has_floor(&self) -> bool {
        true
    }

    fn obs_columns(&self, out: &mut Vec<ObsColumns>) {
        for (name, a, b) in [
            ("reference_velocity", 22, 25),
            ("reference_acceleration", 25, 28),
            ("height", 28, 29),
            ("time_to_land", 29, OBS_DIM_LANDING),
        ] {
            out.push((name.into(), a, b));
        }
    }

    fn fixed_waypoints(&self) -> Option<Vec<[f64; 3]>> {
        Some(vec![TAKEOFF_START])
    }

    /// At the start with the drawn offset, never below the floor, motors at rest.
    fn start(&self, d: &Draw, _: [f64; 4]) -> State<f64> {
        State {
            p: [d.dp[0], d.dp[1], d.dp[2].max(0.0)],
            v: d.v,
            r: d.r,
            w: d.w,
            m: [0.0; 4],
        }
    }

    #[inline]
    fn target(&self, _: &[[f64; 3]], _: usize, step: u64) -> [f64; 3] {
        self.position_at(step)
    }

    /// [`Landing::score`] with the episode's memory and this step's contact.
    #[inline]
    fn evaluate(
        &self,
        sc: &Scoring,
        s: &State<f64>,
        step: u64,
        ep: &mut Episode<'_>,
        a: &[f64; 4],
        a_prev: &[f64; 4],
    ) -> Outcome {
        let mut mem = LandingMemory {
            hover_reached: ep.hover_reached,
            touchdown_max: ep.err2,
        };
        let out = self.score(sc, s, step, &ep.contact, &mut mem, a, a_prev);
        (ep.hover_reached, ep.err2) = (mem.hover_reached, mem.touchdown_max);
        out
    }

    /// After the shared columns, the reference velocity and acceleration now, the
    /// (observed) height above the floor and the time until the reference lands (0 after).
    #[inline(never)]
    fn write_obs(
        &self,
        row: &mut [f32],
        copy: &mut [f32],
        state_part: &[f64; OBS_STATE_DIM],
        prev_action: [f32; 4],
        _: &[[f64; 3]],
        _: usize,
        step: u64,
    ) {
        let row = &mut row[..OBS_DIM_LANDING];
        for (o, &x) in row.iter_mut().zip(state_part) {
            *o = obs_value(x);
        }
        row[OBS_STATE_DIM..OBS_STATE_DIM + 4].copy_from_slice(&prev_action);
        let t = self.time(step);
        let r = self.reference(t);
        for c in 0..3 {
            row[22 + c] = obs_value(r.v[c]);
            row[25 + c] = obs_value(r.a[c]);
        }
        // From the observed error, so noise on the position shows here too.
        row[28] = obs_value(state_part[2] + r.p[2]);
        row[29] = (self.duration() - t).max(0.0) as f32;
        if !copy.is_empty() {
            copy[..OBS_DIM_LANDING].copy_from_slice(row);
        }
    }
}

#[cfg(test)]
#[path = "landing_tests.rs"]
mod tests;
