//! One physics step of one quadcopter (or one SIMD block), with the attitude kept on SO(3)
//! by the exponential map (paper eqs. 55, 63); no quaternion detour.
//!
//! * [`Integrator::Euler`], the paper's scheme: improved Euler (Heun) on the body rates and the
//!   translational state, `R <- R exp(hat(Omega_mid) dt)` with `Omega_mid` the mean of the
//!   rates at both ends of the step. Second order; one exponential per step.
//! * [`Integrator::Rk4`]: the Runge-Kutta-Munthe-Kaas method with the classical RK4 tableau,
//!   `R = R0 exp(hat(u))`, `u' = dexp^-1_{-u}(Omega) = Omega + u x Omega / 2 + u x (u x Omega) / 12`
//!   (truncated where the next term is O(dt^5)). Fourth order; four exponentials per step.
//!
//! The external torque `text` (body frame, N m) is added to the rotors' torque in every
//! stage, under either rotational model; `-0.0` in every component adds exactly nothing.
//!
//! With `MOTOR` each rotor's thrust and torque follow the thrust curve (`motor.rs`); the
//! command arrives already capped by the supply.
//!
//! The exponential is passed in so the SIMD path can use the series form and report lanes
//! whose angle needs the trigonometric form (see `batch/`).

use crate::dynamics::{
    angular_acceleration, at_height, linear_acceleration, rotor_squares, speed_sum, thrust_torque,
    Coeffs, State,
};
use crate::error::{Result, SimError};
use crate::lanes::Real;
use crate::so3::{cross, matmul, M3, V3};
use std::fmt;
use std::str::FromStr;

/// Time-stepping scheme.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Integrator {
    /// The paper's improved Euler with the exponential map (default; see module docs).
    #[default]
    Euler,
    /// Fourth-order Runge-Kutta-Munthe-Kaas on `R^9 x SO(3)`.
    Rk4,
}

impl Integrator {
    /// Name as used in Python.
    pub fn name(self) -> &'static str {
        match self {
            Integrator::Euler => "euler",
            Integrator::Rk4 => "rk4",
        }
    }
}

impl FromStr for Integrator {
    type Err = SimError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "euler" | "heun" => Ok(Integrator::Euler),
            "rk4" | "rkmk4" => Ok(Integrator::Rk4),
            _ => Err(SimError::UnknownName {
                arg: "integrator",
                expected: "'euler', 'rk4'",
                got: s.to_owned(),
            }),
        }
    }
}

impl fmt::Display for Integrator {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[inline(always)]
fn axpy<T: Real>(a: V3<T>, h: T, b: V3<T>) -> V3<T> {
    [a[0] + h * b[0], a[1] + h * b[1], a[2] + h * b[2]]
}

#[inline(always)]
fn add<T: Real>(a: V3<T>, b: V3<T>) -> V3<T> {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

#[inline(always)]
fn scale<T: Real>(h: T, a: V3<T>) -> V3<T> {
    [h * a[0], h * a[1], h * a[2]]
}

/// Motor speeds at the start and end of a step (and its middle, for RK4) under command `cmd`:
/// exact solution of `dw_i/dt = (cmd_i - w_i)/tau_i` with each motor's own `tau_i`, or
/// `w_i = cmd_i` for a motor without lag.
#[inline(always)]
fn motor_profile<T: Real>(c: &Coeffs<T>, m: [T; 4], cmd: [T; 4]) -> ([T; 4], [T; 4], [T; 4]) {
    let mut start = cmd;
    let mut mid = cmd;
    let mut end = cmd;
    for i in 0..4 {
        let has_lag = T::splat(0.0).lt(c.lag[i]);
        start[i] = T::select(has_lag, m[i], cmd[i]);
        mid[i] = cmd[i] + (m[i] - cmd[i]) * c.lag_half[i];
        end[i] = cmd[i] + (m[i] - cmd[i]) * c.lag[i];
    }
    (start, mid, end)
}

/// Advances `st` by `dt` with the paper's scheme, under external force `fext` (world frame,
/// N) and torque `text` (body frame, N m). `exp` maps `Omega dt` to `exp(hat(.))` and
/// returns the squared angle, which this returns so callers can check the series range.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn step_euler<T: Real, const GYRO: bool, const AIR: bool, const MOTOR: bool>(
    c: &Coeffs<T>,
    st: &mut State<T>,
    cmd: [T; 4],
    fext: V3<T>,
    text: V3<T>,
    dt: T,
    exp: impl Fn(V3<T>) -> (M3<T>, T),
) -> T {
    let (m0, _, m1) = motor_profile(c, st.m, cmd);
    // The ground effect at the start and at the predicted end height.
    let z1 = st.p[2] + dt * st.v[2];
    let (s0, s1) = (
        rotor_squares::<T, MOTOR>(c, m0),
        rotor_squares::<T, MOTOR>(c, m1),
    );
    let (t0, tau0) = at_height::<T, AIR>(c, thrust_torque(c, s0), st.p[2]);
    let (t1, tau1) = at_height::<T, AIR>(c, thrust_torque(c, s1), z1);
    let (tau0, tau1) = (add(tau0, text), add(tau1, text));
    let half = T::splat(0.5) * dt;

    // Body rates: Heun (paper's "improved Newton's method" on eqs. 50-52).
    let al0 = angular_acceleration::<T, GYRO>(c, st.w, tau0);
    let w_pred = axpy(st.w, dt, al0);
    let al1 = angular_acceleration::<T, GYRO>(c, w_pred, tau1);
    let w1 = [
        st.w[0] + half * (al0[0] + al1[0]),
        st.w[1] + half * (al0[1] + al1[1]),
        st.w[2] + half * (al0[2] + al1[2]),
    ];

    // Attitude: eq. 63 with the rate held at its mean over the step.
    let phi = [
        half * (st.w[0] + w1[0]),
        half * (st.w[1] + w1[1]),
        half * (st.w[2] + w1[2]),
    ];
    let (e, angle2) = exp(phi);
    let r1 = matmul(&st.r, &e);

    // Translation: Heun with the acceleration at both attitudes.
    let a0 = linear_acceleration::<T, AIR>(c, &st.r, st.v, t0, fext, speed_sum(m0));
    let v_pred = axpy(st.v, dt, a0);
    let a1 = linear_acceleration::<T, AIR>(c, &r1, v_pred, t1, fext, speed_sum(m1));
    let v1 = [
        st.v[0] + half * (a0[0] + a1[0]),
        st.v[1] + half * (a0[1] + a1[1]),
        st.v[2] + half * (a0[2] + a1[2]),
    ];
    st.p = [
        st.p[0] + half * (st.v[0] + v1[0]),
        st.p[1] + half * (st.v[1] + v1[1]),
        st.p[2] + half * (st.v[2] + v1[2]),
    ];
    st.v = v1;
    st.r = r1;
    st.w = w1;
    st.m = m1;
    angle2
}

/// `dexp^-1_{-u}(w)` truncated after the `u x (u x w)` term (exact to the order RK4 needs).
#[inline(always)]
fn dexpinv<T: Real>(u: V3<T>, w: V3<T>) -> V3<T> {
    let uw = cross(u, w);
    let uuw = cross(u, uw);
    let h = T::splat(0.5);
    let t = T::splat(1.0 / 12.0);
    [
        w[0] + h * uw[0] + t * uuw[0],
        w[1] + h * uw[1] + t * uuw[1],
        w[2] + h * uw[2] + t * uuw[2],
    ]
}

/// Advances `st` by `dt` with RKMK4 (see module docs), under external force `fext` (world
/// frame, N) and torque `text` (body frame, N m). Returns the largest squared angle passed
/// to `exp`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn step_rk4<T: Real, const GYRO: bool, const AIR: bool, const MOTOR: bool>(
    c: &Coeffs<T>,
    st: &mut State<T>,
    cmd: [T; 4],
    fext: V3<T>,
    text: V3<T>,
    dt: T,
    exp: impl Fn(V3<T>) -> (M3<T>, T),
) -> T {
    let (m0, mh, m1) = motor_profile(c, st.m, cmd);
    let s0 = thrust_torque(c, rotor_squares::<T, MOTOR>(c, m0));
    let sh = thrust_torque(c, rotor_squares::<T, MOTOR>(c, mh));
    let s1 = thrust_torque(c, rotor_squares::<T, MOTOR>(c, m1));
    let (n0, nh, n1) = (speed_sum(m0), speed_sum(mh), speed_sum(m1));
    let half = T::splat(0.5) * dt;

    // Stage k: derivative of (p, v, Omega) at (R_k, y_k), the rotors' thrust at the stage's
    // height (the ground effect), and the Lie-algebra increment.
    let deriv = |r: &M3<T>, z: T, v: V3<T>, w: V3<T>, s: (T, V3<T>), n: T| {
        let s = at_height::<T, AIR>(c, s, z);
        (
            linear_acceleration::<T, AIR>(c, r, v, s.0, fext, n),
            angular_acceleration::<T, GYRO>(c, w, add(s.1, text)),
        )
    };

    // Stage 1 at (R0, y0).
    let (a1, al1) = deriv(&st.r, st.p[2], st.v, st.w, s0, n0);
    let (dp1, dv1, dw1) = (st.v, a1, al1);
    let k1 = scale(dt, st.w);

    // Stage 2 at u = k1/2.
    let u2 = scale(T::splat(0.5), k1);
    let (e2, g2) = exp(u2);
    let r2 = matmul(&st.r, &e2);
    let v2 = axpy(st.v, half, dv1);
    let w2 = axpy(st.w, half, dw1);
    let (a2, al2) = deriv(&r2, st.p[2] + half * st.v[2], v2, w2, sh, nh);
    let (dp2, dv2, dw2) = (v2, a2, al2);
    let k2 = scale(dt, dexpinv(u2, w2));

    // Stage 3 at u = k2/2.
    let u3 = scale(T::splat(0.5), k2);
    let (e3, g3) = exp(u3);
    let r3 = matmul(&st.r, &e3);
    let v3 = axpy(st.v, half, dv2);
    let w3 = axpy(st.w, half, dw2);
    let (a3, al3) = deriv(&r3, st.p[2] + half * v2[2], v3, w3, sh, nh);
    let (dp3, dv3, dw3) = (v3, a3, al3);
    let k3 = scale(dt, dexpinv(u3, w3));

    // Stage 4 at u = k3.
    let (e4, g4) = exp(k3);
    let r4 = matmul(&st.r, &e4);
    let v4 = axpy(st.v, dt, dv3);
    let w4 = axpy(st.w, dt, dw3);
    let (a4, al4) = deriv(&r4, st.p[2] + dt * v3[2], v4, w4, s1, n1);
    let (dp4, dv4, dw4) = (v4, a4, al4);
    let k4 = scale(dt, dexpinv(k3, w4));

    let sixth = dt / T::splat(6.0);
    let two = T::splat(2.0);
    let comb = |x: V3<T>, a: V3<T>, b: V3<T>, c3: V3<T>, d: V3<T>| {
        [
            x[0] + sixth * (a[0] + two * (b[0] + c3[0]) + d[0]),
            x[1] + sixth * (a[1] + two * (b[1] + c3[1]) + d[1]),
            x[2] + sixth * (a[2] + two * (b[2] + c3[2]) + d[2]),
        ]
    };
    let u = {
        let s = T::splat(1.0 / 6.0);
        [
            s * (k1[0] + two * (k2[0] + k3[0]) + k4[0]),
            s * (k1[1] + two * (k2[1] + k3[1]) + k4[1]),
            s * (k1[2] + two * (k2[2] + k3[2]) + k4[2]),
        ]
    };
    let (e, g) = exp(u);
    st.r = matmul(&st.r, &e);
    st.p = comb(st.p, dp1, dp2, dp3, dp4);
    st.v = comb(st.v, dv1, dv2, dv3, dv4);
    st.w = comb(st.w, dw1, dw2, dw3, dw4);
    st.m = m1;
    g.max(g2).max(g3).max(g4)
}
