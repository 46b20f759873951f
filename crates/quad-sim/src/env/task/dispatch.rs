//! The dispatch of a [`Task`]: the model of its kind ([`Model`], one variant per task
//! module), the `each_model!` and `model_of!` macros that match on it, and the `Task` that
//! holds the constants every instance shares and forwards each call to its model, so that the
//! calls inline into the step. Hover's block-by-block scoring is `dispatch/lanes.rs`.

use super::hover::Hover;
#[cfg(test)]
use super::landing::LandingMemory;
use super::landing::{Contact, Landing};
use super::score::Scoring;
use super::start::StartRanges;
use super::track::Track;
use super::waypoint::Waypoints;
use super::{Episode, ObsColumns, Outcome, TaskConfig, TaskKind, TaskModel};
use super::{OBS_STATE_DIM, SHARED_COLUMNS};
use crate::dynamics::State;
use crate::error::Result;
use crate::rng::EnvRng;

mod lanes;
pub(in crate::env) use lanes::{action_sums, HoverBlock, HoverLanes};

/// The model of a [`Task`], one variant per task module.
#[derive(Debug, Clone)]
pub(crate) enum Model {
    /// Task hover.
    Hover(Hover),
    /// Tasks waypoint, square and takeoff-forward.
    Waypoints(Waypoints),
    /// Task track.
    Track(Track),
    /// Task takeoff_landing.
    Landing(Landing),
}

/// Runs `$body` with `$m` bound to the model inside `$model`.
macro_rules! each_model {
    ($model:expr, $m:ident => $body:expr) => {
        match $model {
            Model::Hover($m) => $body,
            Model::Waypoints($m) => $body,
            Model::Track($m) => $body,
            Model::Landing($m) => $body,
        }
    };
}

/// Runs `$body` with the type `$M` the model type of task kind `$kind`.
macro_rules! model_of {
    ($kind:expr, $M:ident => $body:expr) => {
        match $kind {
            TaskKind::Hover => {
                type $M = Hover;
                $body
            }
            TaskKind::Waypoint | TaskKind::Square | TaskKind::TakeoffForward => {
                type $M = Waypoints;
                $body
            }
            TaskKind::Track => {
                type $M = Track;
                $body
            }
            TaskKind::TakeoffLanding => {
                type $M = Landing;
                $body
            }
        }
    };
}

/// A task resolved from a [`TaskConfig`]: the constants every instance shares.
#[derive(Debug, Clone)]
pub struct Task {
    kind: TaskKind,
    model: Model,
    fixed_waypoints: Option<Vec<[f64; 3]>>,
    num_waypoints: usize,
    start: StartRanges,
    scoring: Scoring,
}

impl Task {
    /// Resolves the task of `cfg` (assumed validated).
    pub fn new(cfg: &TaskConfig) -> Self {
        let (model, ground): (Model, bool) = model_of!(cfg.task, M => {
            let m = M::from_config(cfg);
            (m.into(), M::ground_crash(cfg))
        });
        let (fixed_waypoints, num_waypoints) =
            each_model!(&model, m => (m.fixed_waypoints(), m.num_waypoints()));
        Self {
            kind: cfg.task,
            model,
            fixed_waypoints,
            num_waypoints,
            start: StartRanges::new(cfg),
            scoring: Scoring::new(cfg, ground),
        }
    }

    /// Checks the options of every task in `cfg`, task by task; the error names its key.
    pub(in crate::env) fn validate_options(cfg: &TaskConfig) -> Result<()> {
        Waypoints::validate(cfg)?;
        Hover::validate(cfg)?;
        Track::validate(cfg)?;
        Landing::validate(cfg)
    }

    /// The config keys only task `kind` reads.
    pub fn keys_of(kind: TaskKind) -> &'static [&'static str] {
        model_of!(kind, M => M::KEYS)
    }

    /// Which task this is.
    pub fn kind(&self) -> TaskKind {
        self.kind
    }

    /// Observation length.
    pub fn obs_dim(&self) -> usize {
        each_model!(&self.model, m => m.obs_dim())
    }

    /// The observation's named column ranges, in order: the [`SHARED_COLUMNS`], then the
    /// task's own (`docs/env-core.md`, "Observation").
    pub fn obs_layout(&self) -> Vec<ObsColumns> {
        let mut out: Vec<ObsColumns> = SHARED_COLUMNS
            .iter()
            .map(|&(name, a, b)| (name.to_owned(), a, b))
            .collect();
        each_model!(&self.model, m => m.obs_columns(&mut out));
        out
    }

    /// Observation length of the task of `cfg`.
    pub fn obs_dim_of(cfg: &TaskConfig) -> usize {
        model_of!(cfg.task, M => M::obs_dim_of(cfg))
    }

    /// Task track's reference (None for the other tasks).
    pub fn track(&self) -> Option<&Track> {
        match &self.model {
            Model::Track(t) => Some(t),
            _ => None,
        }
    }

    /// Task takeoff_landing's reference and floor (None for the other tasks).
    pub fn landing(&self) -> Option<&Landing> {
        match &self.model {
            Model::Landing(l) => Some(l),
            _ => None,
        }
    }

    /// Waypoints per episode (1 for hover, track and takeoff_landing).
    pub fn num_waypoints(&self) -> usize {
        self.num_waypoints
    }

    /// The waypoint list shared by every instance, or `None` when each episode draws its own.
    pub fn fixed_waypoints(&self) -> Option<&[[f64; 3]]> {
        self.fixed_waypoints.as_deref()
    }

    /// Draws one episode's waypoints into `out` (replacing its contents; no allocation once
    /// `out` has capacity [`Task::num_waypoints`]). Does nothing for fixed lists.
    pub fn sample_waypoints(&self, rng: &mut EnvRng, out: &mut Vec<[f64; 3]>) {
        each_model!(&self.model, m => m.sample_waypoints(rng, out))
    }

    /// Draws a start state: position in a ball about the nominal start, velocity and body
    /// rates in balls, tilt uniform up to the configured angle about a uniform horizontal
    /// axis, then yaw uniform in `[-pi, pi)`; motors at `hover_speeds`. Draw order: position,
    /// velocity, yaw, tilt, tilt axis, rates (each skipped when its range is zero). Task
    /// track starts on its reference: at its start, with its start velocity added; task
    /// takeoff_landing with its motors at rest and never below the floor.
    pub fn sample_start(&self, rng: &mut EnvRng, hover_speeds: [f64; 4]) -> State<f64> {
        let d = self.start.draw(rng);
        each_model!(&self.model, m => m.start(&d, hover_speeds))
    }

    /// Current target at episode step `step`: waypoint `reached`, or the last one once all
    /// are reached; tasks track and takeoff_landing: the reference position at that step's
    /// time.
    #[inline]
    pub fn target(&self, waypoints: &[[f64; 3]], reached: usize, step: u64) -> [f64; 3] {
        each_model!(&self.model, m => m.target(waypoints, reached, step))
    }

    /// Whether the task has a floor (takeoff_landing), which the core applies after every
    /// physics step ([`Task::floor_contact`]).
    #[inline(always)]
    pub(crate) fn has_floor(&self) -> bool {
        each_model!(&self.model, m => m.has_floor())
    }

    /// What the task's floor does to `s`, the state after a physics step (`on_floor`: the
    /// last physics step ended on it): the corrected state and the contact; `None` on the
    /// tasks without a floor (all but takeoff_landing).
    #[inline(always)]
    pub(crate) fn floor_contact(
        &self,
        s: &State<f64>,
        on_floor: bool,
    ) -> Option<(State<f64>, Contact)> {
        each_model!(&self.model, m => m.floor_contact(s, on_floor))
    }

    /// Scores step `step` (>= 1) of an episode, ending in state `s`. `a` and `a_prev` are
    /// this and the previous action in normalized units (0 = hover). Task track scores the
    /// error to its reference at the step's time and sums its square into `err2`. On a
    /// waypoint task, reaching the current target pays the bonus and advances `reached`;
    /// reward and crash distance use the target the step was flying to, so reaching a
    /// waypoint never ends the episode by itself. Task takeoff_landing is scored as on a
    /// step without floor contact (the core passes each step's contact).
    /// A state the observation cannot represent ([`representable`](super::representable):
    /// a non-finite value, or one beyond f32's range, as after the simulation diverged) is a
    /// crash with reward `-crash`: its shaping terms may overflow, and its observation would
    /// read 0.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub fn evaluate(
        &self,
        s: &State<f64>,
        waypoints: &[[f64; 3]],
        reached: &mut usize,
        step: u64,
        err2: &mut f32,
        a: &[f64; 4],
        a_prev: &[f64; 4],
    ) -> Outcome {
        let mut ep = Episode {
            waypoints,
            reached: *reached,
            err2: *err2,
            hover_reached: false,
            contact: Contact::NONE,
        };
        let out = self.score(s, step, &mut ep, a, a_prev);
        (*reached, *err2) = (ep.reached, ep.err2);
        out
    }

    /// [`Task::evaluate`] on episode `ep`, which the call updates.
    #[inline(always)]
    pub(in crate::env) fn score(
        &self,
        s: &State<f64>,
        step: u64,
        ep: &mut Episode<'_>,
        a: &[f64; 4],
        a_prev: &[f64; 4],
    ) -> Outcome {
        each_model!(&self.model, m => m.evaluate(&self.scoring, s, step, ep, a, a_prev))
    }

    /// Task takeoff_landing's scoring of step `step` (>= 1) of `l` (this task's
    /// [`Task::landing`]) in state `s` after the floor made contact `c`
    /// ([`Landing::score`]).
    #[cfg(test)]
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
        l.score(&self.scoring, s, step, c, mem, a, a_prev)
    }

    /// The state part of an observation (before noise) at episode step `step`: position
    /// error to the current target, velocity, rotation (row-major), body rates.
    #[inline]
    pub fn observe(
        &self,
        s: &State<f64>,
        waypoints: &[[f64; 3]],
        reached: usize,
        step: u64,
    ) -> [f64; OBS_STATE_DIM] {
        let t = self.target(waypoints, reached, step);
        let mut o = [0.0; OBS_STATE_DIM];
        for c in 0..3 {
            o[c] = s.p[c] - t[c];
            o[3 + c] = s.v[c];
            o[15 + c] = s.w[c];
        }
        o[6..15].copy_from_slice(&s.r);
        o
    }

    /// Writes one observation row of episode step `step` into `row` and, unless it is
    /// empty, `copy` (the caller's output and the core's record of it): the (possibly noisy)
    /// state part, the previous action and the task's columns: on waypoint tasks the next
    /// waypoint minus the current target (zeros at the last), on task track the reference's
    /// columns, on task takeoff_landing the reference's and the floor's.
    /// Non-finite entries (only after a diverged state) are written as 0 so that running
    /// normalization statistics stay finite.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub fn write_obs(
        &self,
        row: &mut [f32],
        copy: &mut [f32],
        state_part: &[f64; OBS_STATE_DIM],
        prev_action: [f32; 4],
        waypoints: &[[f64; 3]],
        reached: usize,
        step: u64,
    ) {
        each_model!(&self.model, m => m.write_obs(
            row,
            copy,
            state_part,
            prev_action,
            waypoints,
            reached,
            step
        ))
    }
}

impl From<Hover> for Model {
    fn from(m: Hover) -> Self {
        Model::Hover(m)
    }
}

impl From<Waypoints> for Model {
    fn from(m: Waypoints) -> Self {
        Model::Waypoints(m)
    }
}

impl From<Track> for Model {
    fn from(m: Track) -> Self {
        Model::Track(m)
    }
}

impl From<Landing> for Model {
    fn from(m: Landing) -> Self {
        Model::Landing(m)
    }
}
