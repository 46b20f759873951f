//! Action mode `ctbr`: collective thrust and body rates, tracked by a proportional rate
//! loop at the physics rate. At every physics step the loop reads the body rates `Omega`
//! and asks for the torque
//!
//! `tau = I k (Omega_cmd - Omega) + Omega x (I Omega)`
//!
//! (`I` the nominal inertia diagonal, `k` = `rate_gain` per axis, the gyroscopic term only
//! under model `rigid`, whose dynamics `I dOmega/dt = tau - Omega x (I Omega)` it cancels),
//! so that without saturation and motor lag `dOmega/dt = k (Omega_cmd - Omega)`: a
//! first-order response with time constant `1 / k` (10-90% rise time `ln(9) / k`); a motor
//! lag `tau_m` makes it `tau_m Omega'' + Omega' = k (Omega_cmd - Omega)`. The inverse mixer
//! (`allocate.rs`) turns thrust and torque into motor commands and handles saturation.
//!
//! With `rate_integral_gain = k_i > 0` the loop is proportional-integral, as a flight
//! controller's rate loop is: it adds `I k_i z` with `z` the rate error integrated over the
//! physics steps (forward Euler, per instance, zero at each episode's start), so that
//! `dOmega/dt = k e + k_i z` with `e = Omega_cmd - Omega`, and a steady torque `d` leaves no
//! steady rate error (`z -> -d / (I k_i)`) where the proportional loop leaves `d / (I k)`.
//! The closed loop `e'' + k e' + k_i e = 0` is critically damped at `k_i = k^2 / 4`. Each
//! `|k_i z|` is clamped to `k max_body_rate` (what a full-scale rate error asks for), so
//! that saturated motors do not wind the integral up.
//!
//! With `setpoint_delay` (an env option, not the controller's) each env step's setpoint
//! reaches the loop `d` physics steps into the step: the first `d` physics steps still fly
//! the previous step's setpoint, as a link with latency `d * physics_dt` below one env step
//! delivers it. Each instance keeps its held setpoint and its integral in a [`LoopState`].
//!
//! With `heading_gain = k_psi > 0` a heading loop sets the yaw-rate command instead of the
//! action, `k_psi wrap(psi_t - psi)` clipped to `max_body_rate[2]`, at the same physics rate:
//! a policy that cannot see its heading then cannot fight the loop, and turning about `b3`
//! leaves the thrust direction where the policy put it.

use super::allocate::Allocator;
use super::ActionOptions;
use crate::batch::QuadBatch;
use crate::dynamics::Model;
use crate::lanes::LANES;
use crate::params::QuadParams;

/// Per-instance state of the rate loop, kept between env steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(in crate::env) struct LoopState {
    /// Integrated rate error per body axis, rad (`rate_integral_gain`).
    pub(in crate::env) integral: [f64; 3],
    /// The setpoint in effect (thrust N, body rates rad/s) until this step's one arrives.
    pub(in crate::env) held: [f64; 4],
    /// Physics steps into each env step before the new setpoint arrives.
    pub(in crate::env) delay: u16,
}

impl LoopState {
    /// No integral and no delay: the state of an instance that keeps none.
    pub(in crate::env) const IDLE: Self = Self {
        integral: [0.0; 3],
        held: [0.0; 4],
        delay: 0,
    };

    /// An episode's start: no integral, the setpoint `held` in effect, arriving after `delay`.
    pub(in crate::env) fn start(held: [f64; 4], delay: u16) -> Self {
        Self {
            integral: [0.0; 3],
            held,
            delay,
        }
    }
}

/// The rate loop's constants.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct RateController {
    /// Nominal inertia diagonal, kg m^2.
    inertia: [f64; 3],
    /// Bandwidth per axis, 1/s.
    gain: [f64; 3],
    /// Cancel the gyroscopic term (model `rigid`).
    gyro: bool,
    /// Heading-hold gain, 1/s (0: off).
    heading_gain: f64,
    /// Heading held, rad.
    heading_target: f64,
    /// Largest yaw rate the heading loop may command, rad/s.
    max_yaw_rate: f64,
    /// Integral gain per axis, 1/s^2 (0: none).
    integral_gain: [f64; 3],
    /// Some axis has an integral gain ([`ActionOptions::integrates`]).
    integrates: bool,
    /// Bound on each integrated rate error, rad (`rate_gain max_body_rate / k_i`).
    integral_limit: [f64; 3],
    /// Physics step, s.
    dt: f64,
}

impl RateController {
    /// The loop for the nominal airframe `params` with the ctbr `options` under `model`,
    /// run every physics step `dt` (s).
    pub(super) fn new(params: &QuadParams, options: &ActionOptions, model: Model, dt: f64) -> Self {
        let ki = options.rate_integral_gain;
        let limit = std::array::from_fn(|c| {
            if ki[c] > 0.0 {
                options.rate_gain[c] * options.max_body_rate[c] / ki[c]
            } else {
                0.0
            }
        });
        Self {
            inertia: params.inertia,
            gain: options.rate_gain,
            gyro: model == Model::Rigid,
            heading_gain: options.heading_gain,
            heading_target: options.heading_target,
            max_yaw_rate: options.max_body_rate[2],
            integral_gain: ki,
            integrates: options.integrates(),
            integral_limit: limit,
            dt,
        }
    }

    /// The yaw-rate command (rad/s) for the commanded `r_cmd` and the attitude's first
    /// column `(R11, R21)`: `r_cmd` itself unless the heading loop is on, which replaces it.
    #[inline(always)]
    pub(super) fn yaw_rate(&self, r_cmd: f64, r11: f64, r21: f64) -> f64 {
        if self.heading_gain == 0.0 {
            return r_cmd;
        }
        let e = self.heading_target - r21.atan2(r11);
        // The error wrapped to [-pi, pi), so the loop turns the short way round.
        let e = (e + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
        let top = self.max_yaw_rate;
        (self.heading_gain * e).clamp(-top, top)
    }

    /// True when the loop has an integral term.
    #[inline(always)]
    pub(super) fn integrates(&self) -> bool {
        self.integrates
    }

    /// Body torque (N m) that drives body rates `w` toward `w_cmd` (rad/s, body frame),
    /// advancing the integrated rate error `z` (rad) by one physics step; zero for rates
    /// that are not finite, so the commands stay finite.
    #[inline(always)]
    pub(super) fn torque(&self, w: [f64; 3], w_cmd: [f64; 3], z: &mut [f64; 3]) -> [f64; 3] {
        let i = self.inertia;
        let mut tau: [f64; 3] = std::array::from_fn(|c| {
            let e = w_cmd[c] - w[c];
            let mut accel = self.gain[c] * e;
            if self.integral_gain[c] > 0.0 && e.is_finite() {
                let top = self.integral_limit[c];
                z[c] = (z[c] + e * self.dt).clamp(-top, top);
                accel += self.integral_gain[c] * z[c];
            }
            i[c] * accel
        });
        if self.gyro {
            let h = [i[0] * w[0], i[1] * w[1], i[2] * w[2]];
            tau[0] += w[1] * h[2] - w[2] * h[1];
            tau[1] += w[2] * h[0] - w[0] * h[2];
            tau[2] += w[0] * h[1] - w[1] * h[0];
        }
        if tau.iter().all(|t| t.is_finite()) {
            tau
        } else {
            [0.0; 3]
        }
    }
}

/// Steps block `b` of `batch` by `substeps` physics steps, its first `lanes` instances
/// flying the lane-major setpoints `sp` (thrust N in `sp[0]`, body rates rad/s in
/// `sp[1..4]`) with the rate loop setting their commands before each step; padding lanes
/// keep their held commands. With `KEEP`, `state` holds each lane's integral and, for the
/// first `delay` physics steps, the setpoint still in effect, which becomes `sp` at the end;
/// without, `state` is neither read nor written (no integral, no delay).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn fly_block<const KEEP: bool>(
    ctl: &RateController,
    alloc: &Allocator,
    batch: &mut QuadBatch,
    b: usize,
    sp: &[[f64; LANES]; 4],
    lanes: usize,
    substeps: usize,
    state: &mut [LoopState; LANES],
    mut after: Option<&mut dyn FnMut(&mut QuadBatch)>,
) {
    let mut wrench = [[0.0; LANES]; 4];
    wrench[0] = sp[0];
    let mut cmd = [[0.0; LANES]; 4];
    let mut scratch = [0.0; 3];
    for k in 0..substeps {
        let s = batch.state_block(b);
        let (w, r) = (s.w, s.r);
        for l in 0..lanes {
            let st = &mut state[l];
            let now: [f64; 4] = if KEEP && k < st.delay as usize {
                st.held
            } else {
                std::array::from_fn(|c| sp[c][l])
            };
            let z = if KEEP { &mut st.integral } else { &mut scratch };
            let rates = [w[l], w[LANES + l], w[2 * LANES + l]];
            let yaw = ctl.yaw_rate(now[3], r[l], r[3 * LANES + l]);
            let tau = ctl.torque(rates, [now[1], now[2], yaw], z);
            wrench[0][l] = now[0];
            for c in 0..3 {
                wrench[c + 1][l] = tau[c];
            }
        }
        alloc.speeds_block(&wrench, lanes, &mut cmd);
        batch.set_command_block(b, &cmd, lanes);
        batch.step_block(b, 1);
        if let Some(f) = after.as_deref_mut() {
            f(batch);
        }
    }
    if KEEP {
        for (l, st) in state.iter_mut().enumerate().take(lanes) {
            st.held = std::array::from_fn(|c| sp[c][l]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{ActionOptions, Model, QuadParams, RateController};

    #[test]
    fn integral_is_bounded_to_a_full_scale_rate_error() {
        let options = ActionOptions {
            rate_integral_gain: [100.0, 50.0, 25.0],
            ..ActionOptions::default()
        };
        let dt = 0.002;
        let ctl = RateController::new(&QuadParams::generic(), &options, Model::Rigid, dt);
        let mut z = [0.0; 3];
        // A rate error that never closes (a stuck or dead rotor) winds the integral up to
        // its bound and no further.
        for _ in 0..10_000 {
            ctl.torque([-5.0, 5.0, -5.0], [0.0; 3], &mut z);
        }
        for c in 0..3 {
            let top = options.rate_gain[c] * options.max_body_rate[c];
            let share = options.rate_integral_gain[c] * z[c];
            assert!(
                (share.abs() / top - 1.0).abs() < 1e-12,
                "axis {c}: {share} vs {top}"
            );
        }
        assert!(z[0] > 0.0 && z[1] < 0.0 && z[2] > 0.0);
        // Not finite rates: no torque, and the integral is left as it was.
        let before = z;
        assert_eq!(ctl.torque([f64::NAN, 0.0, 0.0], [0.0; 3], &mut z)[0], 0.0);
        assert_eq!(z[0], before[0]);
    }
}
