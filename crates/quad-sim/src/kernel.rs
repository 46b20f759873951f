//! The SIMD block kernel: one block of [`LANES`] instances stepped by the chosen integrator,
//! and the scalar single-instance step it must match bitwise.

use crate::dynamics::{Coeffs, Model, State, NUM_COEFFS};
use crate::integrator::{step_euler, step_rk4, Integrator};
use crate::lanes::LANES;
use crate::params::QuadParams;
use crate::so3::{exp_exact, exp_series, SERIES_MAX_ANGLE2};

/// One block of [`LANES`] instances in every buffer.
pub(crate) struct BlockRefs<'a> {
    pub(crate) p: &'a mut [f64],
    pub(crate) v: &'a mut [f64],
    pub(crate) r: &'a mut [f64],
    pub(crate) w: &'a mut [f64],
    pub(crate) m: &'a mut [f64],
    pub(crate) c: &'a [f64],
    pub(crate) u: &'a [f64],
    pub(crate) f: &'a [f64],
}

pub(crate) type Kernel = fn(BlockRefs<'_>, usize, f64);

/// The block kernel for one integrator, model and drag setting.
pub(crate) fn select_kernel(integ: Integrator, gyro: bool, drag: bool) -> Kernel {
    match (integ, gyro, drag) {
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

/// Steps one block: every lane with the series exponential in a loop over lanes that LLVM
/// vectorises, then redoes in scalar form, with the trigonometric exponential, any lane whose
/// rotation angle left the series range. Both paths run the same scalar code per instance.
#[inline(always)]
fn block_body<const RK4: bool, const GYRO: bool, const DRAG: bool>(
    b: BlockRefs<'_>,
    substeps: usize,
    dt: f64,
) {
    // Local copies so the compiler sees no aliasing between lanes. Built straight from the
    // block (no zeroed arrays overwritten by an out-of-line copy: a memset and a call per
    // quantity, 7% of an env step at N = 4096).
    #[inline(always)]
    fn load<const D: usize>(src: &[f64]) -> [[f64; LANES]; D] {
        let src = &src[..D * LANES];
        std::array::from_fn(|k| std::array::from_fn(|l| src[k * LANES + l]))
    }
    let mut p: [[f64; LANES]; 3] = load(b.p);
    let mut v: [[f64; LANES]; 3] = load(b.v);
    let mut r: [[f64; LANES]; 9] = load(b.r);
    let mut w: [[f64; LANES]; 3] = load(b.w);
    let mut m: [[f64; LANES]; 4] = load(b.m);
    let c: [[f64; LANES]; NUM_COEFFS] = load(b.c);
    let u: [[f64; LANES]; 4] = load(b.u);
    let f: [[f64; LANES]; 3] = load(b.f);
    // Writes lane `l` of the local arrays; shared by the vector pass and the exact redo.
    #[inline(always)]
    fn put_lane(
        p: &mut [[f64; LANES]; 3],
        v: &mut [[f64; LANES]; 3],
        r: &mut [[f64; LANES]; 9],
        w: &mut [[f64; LANES]; 3],
        m: &mut [[f64; LANES]; 4],
        l: usize,
        s: &State<f64>,
    ) {
        for k in 0..3 {
            p[k][l] = s.p[k];
            v[k][l] = s.v[k];
            w[k][l] = s.w[k];
        }
        for k in 0..9 {
            r[k][l] = s.r[k];
        }
        for k in 0..4 {
            m[k][l] = s.m[k];
        }
    }
    let mut worst = [0.0f64; LANES];
    for _ in 0..substeps {
        for l in 0..LANES {
            let cl = Coeffs::<f64>::from_fn(|k| c[k][l]);
            let mut s = State {
                p: [p[0][l], p[1][l], p[2][l]],
                v: [v[0][l], v[1][l], v[2][l]],
                r: std::array::from_fn(|k| r[k][l]),
                w: [w[0][l], w[1][l], w[2][l]],
                m: [m[0][l], m[1][l], m[2][l], m[3][l]],
            };
            let cmd = [u[0][l], u[1][l], u[2][l], u[3][l]];
            let fe = [f[0][l], f[1][l], f[2][l]];
            let g = if RK4 {
                step_rk4::<f64, GYRO, DRAG>(&cl, &mut s, cmd, fe, dt, exp_series)
            } else {
                step_euler::<f64, GYRO, DRAG>(&cl, &mut s, cmd, fe, dt, exp_series)
            };
            worst[l] = worst[l].max(g);
            put_lane(&mut p, &mut v, &mut r, &mut w, &mut m, l, &s);
        }
    }
    for l in 0..LANES {
        // Written so that NaN also takes the exact path.
        let in_series_range = worst[l] < SERIES_MAX_ANGLE2;
        if !in_series_range {
            let exact = |x: [f64; 3]| (exp_exact(x), 0.0);
            let cl = Coeffs::<f64>::from_fn(|k| c[k][l]);
            let mut s = State {
                // The block still holds the start state: it is stored only at the end.
                p: std::array::from_fn(|k| b.p[k * LANES + l]),
                v: std::array::from_fn(|k| b.v[k * LANES + l]),
                r: std::array::from_fn(|k| b.r[k * LANES + l]),
                w: std::array::from_fn(|k| b.w[k * LANES + l]),
                m: std::array::from_fn(|k| b.m[k * LANES + l]),
            };
            let cmd = std::array::from_fn(|k| u[k][l]);
            let fe = std::array::from_fn(|k| f[k][l]);
            for _ in 0..substeps {
                if RK4 {
                    step_rk4::<f64, GYRO, DRAG>(&cl, &mut s, cmd, fe, dt, exact);
                } else {
                    step_euler::<f64, GYRO, DRAG>(&cl, &mut s, cmd, fe, dt, exact);
                }
            }
            put_lane(&mut p, &mut v, &mut r, &mut w, &mut m, l, &s);
        }
    }
    #[inline(always)]
    fn store<const D: usize>(src: &[[f64; LANES]; D], dst: &mut [f64]) {
        for (k, row) in src.iter().enumerate() {
            dst[k * LANES..(k + 1) * LANES].copy_from_slice(row);
        }
    }
    store(&p, b.p);
    store(&v, b.v);
    store(&r, b.r);
    store(&w, b.w);
    store(&m, b.m);
}

/// Portable build of [`block_body`] (SSE2 on x86-64).
fn block<const RK4: bool, const GYRO: bool, const DRAG: bool>(
    b: BlockRefs<'_>,
    substeps: usize,
    dt: f64,
) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            unsafe { block_avx2::<RK4, GYRO, DRAG>(b, substeps, dt) };
            return;
        }
    }
    block_body::<RK4, GYRO, DRAG>(b, substeps, dt)
}

/// [`block_body`] compiled for AVX2. FMA stays off, so results are bitwise those of the
/// portable build.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn block_avx2<const RK4: bool, const GYRO: bool, const DRAG: bool>(
    b: BlockRefs<'_>,
    substeps: usize,
    dt: f64,
) {
    block_body::<RK4, GYRO, DRAG>(b, substeps, dt)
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
    let drag = params.drag.iter().any(|&d| d > 0.0);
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
