//! The SIMD block kernel: one block of [`LANES`] instances stepped by the chosen integrator,
//! and the scalar single-instance step it must match bitwise.

use crate::dynamics::{Coeffs, Model, State, NUM_COEFFS};
use crate::integrator::{step_euler, step_rk4, Integrator};
use crate::lanes::LANES;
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
    pub(crate) c: &'a [f64; NUM_COEFFS * LANES],
    pub(crate) u: &'a [f64; 4 * LANES],
    pub(crate) f: &'a [f64; 3 * LANES],
}

pub(crate) type Kernel = fn(BlockRefs<'_>, usize, f64);

/// The block kernel for one integrator, model and air-effect setting (`air`: body drag,
/// rotor drag or ground effect on, [`QuadParams::has_air_effects`]).
pub(crate) fn select_kernel(integ: Integrator, gyro: bool, air: bool) -> Kernel {
    match (integ, gyro, air) {
        (Integrator::Euler, true, false) => block::<false, true, false>,
        (Integrator::Euler, true, true) => block::<false, true, true>,
        (Integrator::Euler, false, false) => block::<false, false, false>,
        (Integrator::Euler, false, true) => block::<false, false, true>,
        (Integrator::Rk4, true, false) => block::<true, true, false>,
        (Integrator::Rk4, true, true) => block::<true, true, true>,
        (Integrator::Rk4, false, false) => block::<true, false, false>,
        (Integrator::Rk4, false, true) => block::<true, false, true>,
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
fn block_body<const RK4: bool, const GYRO: bool, const AIR: bool>(
    p: &mut [f64; 3 * LANES],
    v: &mut [f64; 3 * LANES],
    r: &mut [f64; 9 * LANES],
    w: &mut [f64; 3 * LANES],
    m: &mut [f64; 4 * LANES],
    c: &[f64; NUM_COEFFS * LANES],
    u: &[f64; 4 * LANES],
    f: &[f64; 3 * LANES],
    substeps: usize,
    dt: f64,
) {
    let coeffs = |l: usize| Coeffs::<f64>::from_fn(|k| c[k * LANES + l]);
    let cmd = |l: usize| -> [f64; 4] { std::array::from_fn(|k| u[k * LANES + l]) };
    let fext = |l: usize| -> [f64; 3] { std::array::from_fn(|k| f[k * LANES + l]) };
    // A function, not a closure: it must be inlined into both lane loops to vectorise them,
    // and LLVM's cost model declines to inline a closure this large that is called twice.
    #[inline(always)]
    fn step<const RK4: bool, const GYRO: bool, const AIR: bool>(
        c: &Coeffs<f64>,
        s: &mut State<f64>,
        cmd: [f64; 4],
        fe: [f64; 3],
        dt: f64,
    ) -> f64 {
        if RK4 {
            step_rk4::<f64, GYRO, AIR>(c, s, cmd, fe, dt, exp_series)
        } else {
            step_euler::<f64, GYRO, AIR>(c, s, cmd, fe, dt, exp_series)
        }
    }
    let mut saved: Saved = [[MaybeUninit::uninit(); LANES]; STATE_DIM];
    let mut worst = [0.0f64; LANES];
    if substeps > 0 {
        for l in 0..LANES {
            let mut s = lane_state(p, v, r, w, m, l);
            save(&mut saved, l, &s);
            // `max` from 0, as in later substeps: a NaN angle (a diverged lane, NaN whichever
            // exponential steps it) stays on the series path instead of a pointless redo.
            let g = step::<RK4, GYRO, AIR>(&coeffs(l), &mut s, cmd(l), fext(l), dt);
            worst[l] = worst[l].max(g);
            put_lane(p, v, r, w, m, l, &s);
        }
    }
    for _ in 1..substeps {
        for l in 0..LANES {
            let mut s = lane_state(p, v, r, w, m, l);
            let g = step::<RK4, GYRO, AIR>(&coeffs(l), &mut s, cmd(l), fext(l), dt);
            worst[l] = worst[l].max(g);
            put_lane(p, v, r, w, m, l, &s);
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
            for _ in 0..substeps {
                if RK4 {
                    step_rk4::<f64, GYRO, AIR>(&cl, &mut s, cmd(l), fext(l), dt, exact);
                } else {
                    step_euler::<f64, GYRO, AIR>(&cl, &mut s, cmd(l), fext(l), dt, exact);
                }
            }
            put_lane(p, v, r, w, m, l, &s);
        }
    }
}

/// The kernel behind every [`Kernel`]: [`block_body`] compiled for AVX2 where the CPU has it,
/// else the portable build (SSE2 on x86-64).
fn block<const RK4: bool, const GYRO: bool, const AIR: bool>(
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
        c,
        u,
        f,
    } = b;
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            unsafe { block_avx2::<RK4, GYRO, AIR>(p, v, r, w, m, c, u, f, substeps, dt) };
            return;
        }
    }
    block_portable::<RK4, GYRO, AIR>(p, v, r, w, m, c, u, f, substeps, dt)
}

/// [`block_body`] not inlined, so that its reference parameters keep their `noalias`.
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn block_portable<const RK4: bool, const GYRO: bool, const AIR: bool>(
    p: &mut [f64; 3 * LANES],
    v: &mut [f64; 3 * LANES],
    r: &mut [f64; 9 * LANES],
    w: &mut [f64; 3 * LANES],
    m: &mut [f64; 4 * LANES],
    c: &[f64; NUM_COEFFS * LANES],
    u: &[f64; 4 * LANES],
    f: &[f64; 3 * LANES],
    substeps: usize,
    dt: f64,
) {
    block_body::<RK4, GYRO, AIR>(p, v, r, w, m, c, u, f, substeps, dt)
}

/// [`block_body`] compiled for AVX2. FMA stays off, so results are bitwise those of the
/// portable build.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[allow(clippy::too_many_arguments)]
unsafe fn block_avx2<const RK4: bool, const GYRO: bool, const AIR: bool>(
    p: &mut [f64; 3 * LANES],
    v: &mut [f64; 3 * LANES],
    r: &mut [f64; 9 * LANES],
    w: &mut [f64; 3 * LANES],
    m: &mut [f64; 4 * LANES],
    c: &[f64; NUM_COEFFS * LANES],
    u: &[f64; 4 * LANES],
    f: &[f64; 3 * LANES],
    substeps: usize,
    dt: f64,
) {
    block_body::<RK4, GYRO, AIR>(p, v, r, w, m, c, u, f, substeps, dt)
}

/// Steps one instance in scalar form (the reference the SIMD path must match bitwise).
pub fn step_single(
    params: &QuadParams,
    state: &mut State<f64>,
    cmd: [f64; 4],
    fext: [f64; 3],
    dt: f64,
    model: Model,
    integrator: Integrator,
) {
    let c = Coeffs::new(params, dt);
    let cmd = cmd.map(|w| w.clamp(-params.max_motor_speed, params.max_motor_speed));
    let exact = |w: [f64; 3]| (exp_exact(w), 0.0);
    let drag = params.has_air_effects();
    macro_rules! go {
        ($f:ident, $g:literal) => {
            if drag {
                $f::<f64, $g, true>(&c, state, cmd, fext, dt, exact)
            } else {
                $f::<f64, $g, false>(&c, state, cmd, fext, dt, exact)
            }
        };
    }
    match (integrator, model) {
        (Integrator::Euler, Model::Rigid) => go!(step_euler, true),
        (Integrator::Euler, Model::Seed) => go!(step_euler, false),
        (Integrator::Rk4, Model::Rigid) => go!(step_rk4, true),
        (Integrator::Rk4, Model::Seed) => go!(step_rk4, false),
    };
}
