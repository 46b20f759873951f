//! The setpoint action modes, `ctbr` (collective thrust and body rates, `ctbr.rs`) and
//! `thrust_torque` (collective thrust and body torques, `thrust_torque.rs`): their options,
//! the map from a normalized action to a setpoint, and from setpoints to motor commands
//! through the inverse mixer (`allocate.rs`). The default modes, `normalized` and `rad_s`,
//! map straight to motor commands in `slot/step.rs` (and lane-wise in `block.rs`).
//!
//! Both modes take `a` in `[-1, 1]^4`. Component 0 is the collective thrust, with hover at 0
//! as in `normalized` mode: `T = Th (1 + a)` for `a < 0` and `Th + a (Tmax - Th)` for
//! `a >= 0` (-1 = no thrust, 0 = the weight `Th = M g`, +1 = all rotors at
//! `max_motor_speed`). Components 1-3 are per body axis (roll, pitch, yaw): `a` times
//! `max_body_rate` (ctbr, rad/s) or `max_torque` (thrust_torque, N m). The controller
//! knows the nominal airframe: domain randomization and `motor_scale` are what it does not
//! know, as a flight controller does not.

pub(crate) mod allocate;
mod ctbr;
pub(super) use ctbr::LoopState;
mod thrust_torque;

use super::settings::ActionMode;
use crate::batch::QuadBatch;
use crate::dynamics::Model;
use crate::error::{Result, SimError};
use crate::lanes::LANES;
use crate::params::QuadParams;
use allocate::Allocator;
use ctbr::RateController;

/// Options of the setpoint action modes, config keys named as the fields; per-axis values
/// are `(roll, pitch, yaw)` about body `b1`, `b2`, `b3`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActionOptions {
    /// `ctbr`: body rate commanded by action +1, per axis, rad/s.
    pub max_body_rate: [f64; 3],
    /// `ctbr`: rate-loop bandwidth per axis, 1/s: the controller asks for the angular
    /// acceleration `k (Omega_cmd - Omega)`, so an unsaturated rate follows its command with
    /// time constant `1 / k` (second order with a motor lag).
    pub rate_gain: [f64; 3],
    /// `thrust_torque`: body torque commanded by action +1, per axis, N m. `None`: per axis
    /// the largest torque the nominal rotors can add at hover thrust.
    pub max_torque: Option<[f64; 3]>,
    /// `ctbr`: heading-hold gain, 1/s (0: off). The rate loop's yaw-rate command about `b3`
    /// becomes `heading_gain * wrap(heading_target - psi)` for the heading
    /// `psi = atan2(R21, R11)`, clipped to `max_body_rate[2]`; the action's yaw component is
    /// then unused.
    pub heading_gain: f64,
    /// `ctbr`: the heading the loop holds when `heading_gain > 0`, rad (0: `b1` along world `+x`).
    pub heading_target: f64,
    /// `ctbr`: the rate loop's integral gain per axis, 1/s^2 (0: a proportional loop). The
    /// loop then also asks for `k_i` times the integrated rate error, which cancels a steady
    /// torque (a weak rotor, an offset centre of mass) that a proportional loop leaves as a
    /// steady rate error; the integral's share is bounded to what a full-scale rate error
    /// asks for, `rate_gain * max_body_rate`, against wind-up.
    pub rate_integral_gain: [f64; 3],
}

impl Default for ActionOptions {
    fn default() -> Self {
        Self {
            max_body_rate: [6.0, 6.0, 3.0],
            rate_gain: [20.0, 20.0, 10.0],
            max_torque: None,
            heading_gain: 0.0,
            heading_target: 0.0,
            rate_integral_gain: [0.0; 3],
        }
    }
}

fn invalid(arg: &'static str, expected: String, got: [f64; 3]) -> SimError {
    SimError::InvalidValue {
        arg,
        expected,
        got: format!("({}, {}, {})", got[0], got[1], got[2]),
    }
}

fn per_axis_positive(arg: &'static str, unit: &str, v: [f64; 3]) -> Result<()> {
    if v.iter().all(|x| x.is_finite() && *x > 0.0) {
        Ok(())
    } else {
        Err(invalid(
            arg,
            format!("finite values > 0 {unit}, a number or one per axis (roll, pitch, yaw)"),
            v,
        ))
    }
}

impl ActionOptions {
    /// The env config keys of an action mode: the mode itself and its options.
    pub const KEYS: [&'static str; 7] = [
        "action_mode",
        "max_body_rate",
        "rate_gain",
        "max_torque",
        "heading_gain",
        "heading_target",
        "rate_integral_gain",
    ];

    /// Checks every option; `rate_gain` times the physics step `physics_dt` (s) must not
    /// exceed 1 in `ctbr` mode, beyond which the loop overshoots within one physics step, and
    /// the heading loop must be slower than the yaw-rate loop it drives.
    pub fn validate(&self, mode: ActionMode, physics_dt: f64) -> Result<()> {
        per_axis_positive("max_body_rate", "rad/s", self.max_body_rate)?;
        per_axis_positive("rate_gain", "1/s", self.rate_gain)?;
        if let Some(t) = self.max_torque {
            per_axis_positive("max_torque", "N m", t)?;
        }
        if !self.heading_target.is_finite() {
            return Err(SimError::InvalidValue {
                arg: "heading_target",
                expected: "a finite heading, rad".into(),
                got: self.heading_target.to_string(),
            });
        }
        let g = self.heading_gain;
        let top = self.rate_gain[2];
        if !(g.is_finite() && (0.0..=top).contains(&g)) {
            return Err(SimError::InvalidValue {
                arg: "heading_gain",
                expected: format!(
                    "a gain in [0, rate_gain[2]] = [0, {top}] 1/s (0: off; a faster heading \
                     loop than the yaw-rate loop oscillates)"
                ),
                got: g.to_string(),
            });
        }
        if g > 0.0 && mode != ActionMode::Ctbr {
            return Err(SimError::InvalidValue {
                arg: "heading_gain",
                expected: format!(
                    "0 in action_mode '{}': the heading loop drives ctbr's rate loop; set \
                     action_mode='ctbr' or heading_gain=0",
                    mode.name()
                ),
                got: g.to_string(),
            });
        }
        let ki = self.rate_integral_gain;
        let k = self.rate_gain;
        if !(0..3).all(|c| ki[c].is_finite() && (0.0..=k[c] * k[c]).contains(&ki[c])) {
            return Err(invalid(
                "rate_integral_gain",
                format!(
                    "gains in [0, rate_gain^2] = [0, ({}, {}, {})] 1/s^2 per axis (0: off; a \
                     larger one makes the rate loop ring, damping ratio below 1/2)",
                    k[0] * k[0],
                    k[1] * k[1],
                    k[2] * k[2]
                ),
                ki,
            ));
        }
        if self.integrates() && mode != ActionMode::Ctbr {
            return Err(invalid(
                "rate_integral_gain",
                format!(
                    "0 in action_mode '{}': the integral belongs to ctbr's rate loop; set \
                     action_mode='ctbr' or rate_integral_gain=0",
                    mode.name()
                ),
                ki,
            ));
        }
        let top = 1.0 / physics_dt;
        if mode == ActionMode::Ctbr && self.rate_gain.iter().any(|&k| k > top) {
            return Err(invalid(
                "rate_gain",
                format!(
                    "gains in (0, 1 / physics_dt] = (0, {top}] 1/s in ctbr mode (a larger one \
                     overshoots within a physics step); lower it or raise control_hz * substeps"
                ),
                self.rate_gain,
            ));
        }
        Ok(())
    }

    /// True when the ctbr rate loop has an integral term (`rate_integral_gain` > 0 on an axis).
    pub fn integrates(&self) -> bool {
        self.rate_integral_gain.iter().any(|&k| k > 0.0)
    }

    /// `max_torque` with its default filled in for the nominal airframe `params`, N m.
    pub fn max_torque_resolved(&self, params: &QuadParams) -> [f64; 3] {
        self.max_torque
            .unwrap_or_else(|| thrust_torque::default_max_torque(&Allocator::new(params), params))
    }
}

/// A core's map from normalized actions to setpoints and from setpoints to motor commands,
/// built once from its config and nominal airframe.
#[derive(Debug, Clone)]
pub(super) struct ActionMap {
    mode: ActionMode,
    /// Weight of the nominal airframe, `M g`, N (the thrust of action 0).
    hover_thrust: f64,
    /// Collective thrust with every rotor at `max_motor_speed`, N.
    max_thrust: f64,
    /// Setpoint per unit action of components 1-3: rad/s (ctbr) or N m (thrust_torque).
    scale: [f64; 3],
    alloc: Allocator,
    rates: RateController,
}

/// The collective thrust of the `ctbr` and `thrust_torque` action `a` in [-1, 1] (module
/// docs): piecewise linear through 0 at -1, `hover` at 0 and `max` at +1, in the units of
/// `hover` and `max` (N, or N/kg for a thrust per unit mass).
#[inline(always)]
pub fn collective_thrust(a: f64, hover: f64, max: f64) -> f64 {
    if a >= 0.0 {
        hover + a * (max - hover)
    } else {
        hover * (1.0 + a)
    }
}

impl ActionMap {
    /// The map of `mode` with `options` for the nominal airframe `params` under rotational
    /// model `model`, physics step `physics_dt` (s).
    pub(super) fn new(
        mode: ActionMode,
        options: &ActionOptions,
        params: &QuadParams,
        model: Model,
        physics_dt: f64,
    ) -> Self {
        let alloc = Allocator::new(params);
        let scale = match mode {
            ActionMode::ThrustTorque => options.max_torque_resolved(params),
            _ => options.max_body_rate,
        };
        Self {
            mode,
            hover_thrust: params.hover_thrust(),
            max_thrust: alloc.max_thrust(),
            scale,
            rates: RateController::new(params, options, model, physics_dt),
            alloc,
        }
    }

    /// Setpoint component `k` of the clipped action component `a` (module docs): thrust (N)
    /// for `k = 0`, else the body rate (rad/s) or torque (N m) about axis `k - 1`.
    #[inline(always)]
    pub(super) fn setpoint(&self, k: usize, a: f64) -> f64 {
        if k == 0 {
            collective_thrust(a, self.hover_thrust, self.max_thrust)
        } else {
            a * self.scale[k - 1]
        }
    }

    /// The setpoint of the hover action (all zeros): the weight and no rate or torque.
    pub(super) fn hover_setpoint(&self) -> [f64; 4] {
        [self.hover_thrust, 0.0, 0.0, 0.0]
    }

    /// True when the mode's controller steps the physics itself ([`ActionMap::fly_block`]
    /// in place of [`ActionMap::command_block`]).
    #[inline(always)]
    pub(super) fn steps_physics(&self) -> bool {
        self.mode == ActionMode::Ctbr
    }

    /// Holds the commands of the first `lanes` instances of block `b` of `batch` from their
    /// lane-major mapped actions `x` (after the delay line): motor commands as they are in
    /// the default modes, or torque setpoints through the inverse mixer; the caller steps
    /// the physics. Not for ctbr ([`ActionMap::steps_physics`]).
    #[inline(always)]
    pub(super) fn command_block(
        &self,
        batch: &mut QuadBatch,
        b: usize,
        x: &[[f64; LANES]; 4],
        lanes: usize,
    ) {
        match self.mode {
            ActionMode::Normalized | ActionMode::RadS => batch.set_command_block(b, x, lanes),
            ActionMode::ThrustTorque => {
                thrust_torque::command_block(&self.alloc, batch, b, x, lanes)
            }
            ActionMode::Ctbr => unreachable!("ctbr steps its block in fly_block"),
        }
    }

    /// ctbr: the rate loop flies the first `lanes` instances of block `b` of `batch` through
    /// the block's `substeps` physics steps from their lane-major setpoints `x` (after the
    /// delay line), setting the commands at every one, with each lane's [`LoopState`] in
    /// `state`; `after` runs after each physics step (a task's floor).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn fly_block(
        &self,
        batch: &mut QuadBatch,
        b: usize,
        x: &[[f64; LANES]; 4],
        lanes: usize,
        substeps: usize,
        state: &mut [LoopState; LANES],
        after: Option<&mut dyn FnMut(&mut QuadBatch)>,
    ) {
        // Without an integral or a delay in this block nothing is kept: the loop then
        // neither reads nor writes the state.
        // Two direct calls, each inlined: a call through a chosen fn pointer is slower.
        macro_rules! fly {
            ($keep:literal) => {
                ctbr::fly_block::<$keep>(
                    &self.rates,
                    &self.alloc,
                    batch,
                    b,
                    x,
                    lanes,
                    substeps,
                    state,
                    after,
                )
            };
        }
        if self.rates.integrates() || state[..lanes].iter().any(|s| s.delay > 0) {
            fly!(true)
        } else {
            fly!(false)
        }
    }
}
