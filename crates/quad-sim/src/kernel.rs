//! The SIMD block kernel: one block of [`LANES`] instances stepped by the chosen integrator,
//! and the scalar single-instance step it must match bitwise.

use crate::dynamics::{Coeffs, Model, State, NO_TORQUE, NUM_COEFFS};
use crate::integrator::{step_euler, step_rk4, Integrator};
use crate::lanes::LANES;
use crate::motor::supply;
use crate::params::QuadParams;
use crate::so3::{exp_exact, exp_series, SERIES_MAX_ANGLE2};
use std::mem::MaybeUninit;

/// One block of [`LANES`] instances in every buffer, lane-major (component `k` of lane `l`
/// at `k * LANES + l`).
pub(crate) struct BlockRefs<'a> {
    pub(crate) p: &'a mut [f64; 3 * LANES],
    pub(crate) v: &'a mut [f64; 3 * LANES],
    pub(crate) r: &'a mut [f64; 9 * LANES],
    pub(crate) w: &'a mut [f64; 3 * LANES],
    pub(crate) m: &'a mut [f64; 4 * LANES],
    /// Battery state of charge, one per lane.
    pub(crate) q: &'a mut [f64; LANES],
    pub(crate) c: &'a [f64; NUM_COEFFS * LANES],
    pub(crate) u: &'a [f64; 4 * LANES],
    pub(crate) f: &'a [f64; 3 * LANES],
    /// External torque, body frame, N m ([`NO_TORQUE`] components where none acts).
    pub(crate) t: &'a [f64; 3 * LANES],
}

pub(crate) type Kernel = fn(BlockRefs<'_>, usize, f64);

/// The block kernel for one integrator, model, air-effect setting (`air`: body drag, rotor
/// drag or ground effect on, [`QuadParams::has_air_effects`]) and motor-model setting
/// (`motor`: [`QuadParams::has_motor_effects`]).
pub(crate) fn select_kernel(integ: Integrator, gyro: bool, air: bool, motor: bool) -> Kernel {
    macro_rules! pick {
        ($rk4:literal) => {
            match (gyro, air, motor) {
                (true, false, false) => block::<$rk4, true, false, false>,
                (true, true, false) => block::<$rk4, true, true, false>,
                (true, false, true) => block::<$rk4, true, false, true>,
                (true, true, true) => block::<$rk4, true, true, true>,
                (false, false, false) => block::<$rk4, false, false, false>,
                (false, true, false) => block::<$rk4, false, true, false>,
                (false, false, true) => block::<$rk4, false, false, true>,
                (false, true, true) => block::<$rk4, false, true, true>,
            }
        };
    }
    match integ {
        Integrator::Euler => pick!(false),
        Integrator::Rk4 => pick!(true),
    }
}

/// One physics step of one instance: with `MOTOR`, the supply first (it caps the command and
/// drains the charge `q`), then the integrator. Returns the integrator's squared angle.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn substep<const RK4: bool, const GYRO: bool, const AIR: bool, const MOTOR: bool>(
    c: &Coeffs<f64>,
    s: &mut State<f64>,
    q: &mut f64,
    cmd: [f64; 4],
    fe: [f64; 3],
    te: [f64; 3],
    dt: f64,
    exp: impl Fn([f64; 3]) -> ([f64; 9], f64),
) -> f64 {
    let cmd = if MOTOR {
        let (cmd, q1, _, _) = supply(c, s.m, *q, cmd, dt);
        *q = q1;
        cmd
    } else {
        cmd
    };
    if RK4 {
        step_rk4::<f64, GYRO, AIR, MOTOR>(c, s, cmd, fe, te, dt, exp)
    } else {
        step_euler::<f64, GYRO, AIR, MOTOR>(c, s, cmd, fe, te, dt, exp)
    }
}

/// Lane `l` of a block's lane-major state buffers.
#[inline(always)]
fn lane_state(
    p: &[f64; 3 * LANES],
    v: &[f64; 3 * LANES],
    r: &[f64; 9 * LANES],
    w: &[f64; 3 * LANES],
    m: &[f64; 4 * LANES],
    l: usize,
) -> State<f64> {
    State {
        p: std::array::from_fn(|k| p[k * LANES + l]),
        v: std::array::from_fn(|k| v[k * LANES + l]),
        r: std::array::from_fn(|k| r[k * LANES + l]),
        w: std::array::from_fn(|k| w[k * LANES + l]),
        m: std::array::from_fn(|k| m[k * LANES + l]),
    }
}

/// Writes `s` into lane `l` of a block's lane-major state buffers.
#[inline(always)]
fn put_lane(
    p: &mut [f64; 3 * LANES],
    v: &mut [f64; 3 * LANES],
    r: &mut [f64; 9 * LANES],
    w: &mut [f64; 3 * LANES],
    m: &mut [f64; 4 * LANES],
    l: usize,
    s: &State<f64>,
) {
    for k in 0..3 {
        p[k * LANES + l] = s.p[k];
        v[k * LANES + l] = s.v[k];
        w[k * LANES + l] = s.w[k];
    }
    for k in 0..9 {
        r[k * LANES + l] = s.r[k];
    }
    for k in 0..4 {
        m[k * LANES + l] = s.m[k];
    }
}

/// Components of a [`State`]: `p`, `v`, `r`, `w`, `m` in that order.
const STATE_DIM: usize = 22;

/// A block's start state, component-major (`[k][l]`), kept by its first substep for the
/// exact redo. Left uninitialised: zeroing it cost a `memset` per block, and the first
/// substep writes every lane before anything reads one.
type Saved = [[MaybeUninit<f64>; LANES]; STATE_DIM];

/// Keeps `s` as lane `l` of `saved`.
#[inline(always)]
fn save(saved: &mut Saved, l: usize, s: &State<f64>) {
    for k in 0..3 {
        saved[k][l] = MaybeUninit::new(s.p[k]);
        saved[3 + k][l] = MaybeUninit::new(s.v[k]);
        saved[15 + k][l] = MaybeUninit::new(s.w[k]);
    }
    for k in 0..9 {
        saved[6 + k][l] = MaybeUninit::new(s.r[k]);
    }
    for k in 0..4 {
        saved[18 + k][l] = MaybeUninit::new(s.m[k]);
    }
}

/// Lane `l` of `saved`.
///
/// # Safety
/// [`save`] has written lane `l`.
#[inline(always)]
unsafe fn restore(saved: &Saved, l: usize) -> State<f64> {
    // SAFETY: every component of lane `l` was written by `save` (the caller's promise).
    let x = |k: usize| unsafe { saved[k][l].assume_init() };
    State {
        p: std::array::from_fn(x),
        v: std::array::from_fn(|k| x(3 + k)),
        r: std::array::from_fn(|k| x(6 + k)),
        w: std::array::from_fn(|k| x(15 + k)),
        m: std::array::from_fn(|k| x(18 + k)),
    }
}

/// Steps one block: every lane with the series exponential in a loop over lanes that LLVM
/// vectorises, then redoes in scalar form, with the trigonometric exponential, any lane whose
/// rotation angle left the series range. Both paths run the same scalar code per instance.
///
/// The buffers are separate reference arguments, so LLVM knows they do not overlap (the
/// `noalias` of a function's reference parameters; fields of a struct get none): the loops
/// step the state in place and read the coefficients, commands and forces where they are.
/// The first substep keeps the start state for the redo.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn block_body<const RK4: bool, const GYRO: bool, const AIR: bool, const MOTOR: bool>(
    p: &mut [f64; 3 * LANES],
    v: &mut [f64; 3 * LANES],
    r: &mut [f64; 9 * LANES],
    w: &mut [f64; 3 * LANES],
    m: &mut [f64; 4 * LANES],
    q: &mut [f64; LANES],
    c: &[f64; NUM_COEFFS * LANES],
    u: &[f64; 4 * LANES],
    f: &[f64; 3 * LANES],
    t: &[f64; 3 * LANES],
    substeps: usize,
    dt: f64,
) {
    let coeffs = |l: usize| Coeffs::<f64>::from_fn(|k| c[k * LANES + l]);
    let cmd = |l: usize| -> [f64; 4] { std::array::from_fn(|k| u[k * LANES + l]) };
    let fext = |l: usize| -> [f64; 3] { std::array::from_fn(|k| f[k * LANES + l]) };
    let text = |l: usize| -> [f64; 3] { std::array::from_fn(|k| t[k * LANES + l]) };
    // A function, not a closure: it must be inlined into both lane loops to vectorise them,
    // and LLVM's cost model declines to inline a closure this large that is called twice.
    #[inline(always)]
    fn step<const RK4: bool, const GYRO: bool, const AIR: bool, const MOTOR: bool>(
        c: &Coeffs<f64>,
        s: &mut State<f64>,
        q: &mut f64,
        cmd: [f64; 4],
        fe: [f64; 3],
        te: [f64; 3],
        dt: f64,
    ) -> f64 {
        substep::<RK4, GYRO, AIR, MOTOR>(c, s, q, cmd, fe, te, dt, exp_series)
    }
    // The charge the block starts from, for the exact redo.
    let q0 = *q;
    let mut saved: Saved = [[MaybeUninit::uninit(); LANES]; STATE_DIM];
    let mut worst = [0.0f64; LANES];
    if substeps > 0 {
        for l in 0..LANES {
            let mut s = lane_state(p, v, r, w, m, l);
            save(&mut saved, l, &s);
            let mut ql = q[l];
            // `max` from 0, as in later substeps: a NaN angle (a diverged lane, NaN whichever
            // exponential steps it) stays on the series path instead of a pointless redo.
            let g = step::<RK4, GYRO, AIR, MOTOR>(
                &coeffs(l),
                &mut s,
                &mut ql,
                cmd(l),
                fext(l),
                text(l),
                dt,
            );
            worst[l] = worst[l].max(g);
            put_lane(p, v, r, w, m, l, &s);
            if MOTOR {
                q[l] = ql;
            }
        }
    }
    for _ in 1..substeps {
        for l in 0..LANES {
            let mut s = lane_state(p, v, r, w, m, l);
            let mut ql = q[l];
            let g = step::<RK4, GYRO, AIR, MOTOR>(
                &coeffs(l),
                &mut s,
                &mut ql,
                cmd(l),
                fext(l),
                text(l),
                dt,
            );
            worst[l] = worst[l].max(g);
            put_lane(p, v, r, w, m, l, &s);
            if MOTOR {
                q[l] = ql;
            }
        }
    }
    for l in 0..LANES {
        let in_series_range = worst[l] < SERIES_MAX_ANGLE2;
        if !in_series_range {
            let exact = |x: [f64; 3]| (exp_exact(x), 0.0);
            let cl = coeffs(l);
            // SAFETY: a lane out of range was stepped, so the first substep saved it (with
            // no substeps, `worst` stays 0).
            let mut s = unsafe { restore(&saved, l) };
            let mut ql = q0[l];
            for _ in 0..substeps {
                substep::<RK4, GYRO, AIR, MOTOR>(
                    &cl,
                    &mut s,
                    &mut ql,
                    cmd(l),
                    fext(l),
                    text(l),
                    dt,
                    exact,
                );
            }
            put_lane(p, v, r, w, m, l, &s);
            if MOTOR {
                q[l] = ql;
            }
        }
    }
}

/// The kernel behind every [`Kernel`]: [`block_body`] compiled for AVX2 where the CPU has it,
/// else the portable build (SSE2 on x86-64).
fn block<const RK4: bool, const GYRO: bool, const AIR: bool, const MOTOR: bool>(
    b: BlockRefs<'_>,
    substeps: usize,
    dt: f64,
) {
    let BlockRefs {
        p,
        v,
        r,
        w,
        m,
        q,
        c,
        u,
        f,
        t,
    } = b;
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            unsafe {
                block_avx2::<RK4, GYRO, AIR, MOTOR>(p, v, r, w, m, q, c, u, f, t, substeps, dt)
            };
            return;
        }
    }
    block_portable::<RK4, GYRO, AIR, MOTOR>(p, v, r, w, m, q, c, u, f, t, substeps, dt)
}

/// [`block_body`] not inlined, so that its reference parameters keep their `noalias`.
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn block_portable<const RK4: bool, const GYRO: bool, const AIR: bool, const MOTOR: bool>(
    p: &mut [f64; 3 * LANES],
    v: &mut [f64; 3 * LANES],
    r: &mut [f64; 9 * LANES],
    w: &mut [f64; 3 * LANES],
    m: &mut [f64; 4 * LANES],
    q: &mut [f64; LANES],
    c: &[f64; NUM_COEFFS * LANES],
    u: &[f64; 4 * LANES],
    f: &[f64; 3 * LANES],
    t: &[f64; 3 * LANES],
    substeps: usize,
    dt: f64,
) {
    block_body::<RK4, GYRO, AIR, MOTOR>(p, v, r, w, m, q, c, u, f, t, substeps, dt)
}

/// [`block_body`] compiled for AVX2. FMA stays off, so results are bitwise those of the
/// portable build.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[allow(clippy::too_many_arguments)]
unsafe fn block_avx2<const RK4: bool, const GYRO: bool, const AIR: bool, const MOTOR: bool>(
    p: &mut [f64; 3 * LANES],
    v: &mut [f64; 3 * LANES],
    r: &mut [f64; 9 * LANES],
    w: &mut [f64; 3 * LANES],
    m: &mut [f64; 4 * LANES],
    q: &mut [f64; LANES],
    c: &[f64; NUM_COEFFS * LANES],
    u: &[f64; 4 * LANES],
    f: &[f64; 3 * LANES],
    t: &[f64; 3 * LANES],
    substeps: usize,
    dt: f64,
) {
    block_body::<RK4, GYRO, AIR, MOTOR>(p, v, r, w, m, q, c, u, f, t, substeps, dt)
}

/// Steps one instance in scalar form (the reference the SIMD path must match bitwise), with
/// a full battery that is not kept: [`step_single_charged`] keeps it.
pub fn step_single(
    params: &QuadParams,
    state: &mut State<f64>,
    cmd: [f64; 4],
    fext: [f64; 3],
    dt: f64,
    model: Model,
    integrator: Integrator,
) {
    let mut charge = 1.0;
    step_single_charged(params, state, &mut charge, cmd, fext, dt, model, integrator);
}

/// [`step_single`] with the battery's state of charge `charge` (in `[0, 1]`) stepped too.
#[allow(clippy::too_many_arguments)]
pub fn step_single_charged(
    params: &QuadParams,
    state: &mut State<f64>,
    charge: &mut f64,
    cmd: [f64; 4],
    fext: [f64; 3],
    dt: f64,
    model: Model,
    integrator: Integrator,
) {
    step_single_torqued(
        params, state, charge, cmd, fext, NO_TORQUE, dt, model, integrator,
    );
}

/// [`step_single_charged`] under an external torque `torque` too (body frame, N m).
#[allow(clippy::too_many_arguments)]
pub fn step_single_torqued(
    params: &QuadParams,
    state: &mut State<f64>,
    charge: &mut f64,
    cmd: [f64; 4],
    fext: [f64; 3],
    torque: [f64; 3],
    dt: f64,
    model: Model,
    integrator: Integrator,
) {
    let c = Coeffs::new(params, dt);
    let cmd = cmd.map(|w| w.clamp(-params.max_motor_speed, params.max_motor_speed));
    let exact = |w: [f64; 3]| (exp_exact(w), 0.0);
    let (air, motor) = (params.has_air_effects(), params.has_motor_effects());
    macro_rules! go {
        ($rk4:literal, $g:literal) => {
            match (air, motor) {
                (false, false) => substep::<$rk4, $g, false, false>(
                    &c, state, charge, cmd, fext, torque, dt, exact,
                ),
                (true, false) => substep::<$rk4, $g, true, false>(
                    &c, state, charge, cmd, fext, torque, dt, exact,
                ),
                (false, true) => substep::<$rk4, $g, false, true>(
                    &c, state, charge, cmd, fext, torque, dt, exact,
                ),
                (true, true) => {
                    substep::<$rk4, $g, true, true>(&c, state, charge, cmd, fext, torque, dt, exact)
                }
            }
        };
    }
    match (integrator, model) {
        (Integrator::Euler, Model::Rigid) => go!(false, true),
        (Integrator::Euler, Model::Seed) => go!(false, false),
        (Integrator::Rk4, Model::Rigid) => go!(true, true),
        (Integrator::Rk4, Model::Seed) => go!(true, false),
    };
}
