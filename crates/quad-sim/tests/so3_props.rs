//! Property tests of the SO(3) machinery (proptest).

#![allow(clippy::needless_range_loop)]

use proptest::prelude::*;
use quad_sim::so3::{det, exp_exact, exp_series, matmul, orthonormality_error, SERIES_MAX_ANGLE2};
use quad_sim::{step_single, Integrator, Model, QuadBatch, QuadParams, State};

fn vec3(r: f64) -> impl Strategy<Value = [f64; 3]> {
    [-r..r, -r..r, -r..r]
}

proptest! {
    #[test]
    fn exp_is_a_rotation(w in vec3(10.0)) {
        let r = exp_exact(w);
        prop_assert!(orthonormality_error(&r) < 1e-14);
        prop_assert!((det(&r) - 1.0).abs() < 1e-14);
    }

    #[test]
    fn series_equals_trig_in_range(w in vec3(0.28)) {
        let t = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
        prop_assume!(t < SERIES_MAX_ANGLE2);
        let (a, _) = exp_series(w);
        let th = t.sqrt();
        // Trigonometric form computed independently.
        let (s, c) = th.sin_cos();
        let (ca, cb) = if th > 1e-8 { (s / th, (1.0 - c) / t) } else { (1.0, 0.5) };
        let h = [0.0, -w[2], w[1], w[2], 0.0, -w[0], -w[1], w[0], 0.0];
        let h2 = matmul(&h, &h);
        for k in 0..9 {
            let id = if k % 4 == 0 { 1.0 } else { 0.0 };
            prop_assert!((a[k] - (id + ca * h[k] + cb * h2[k])).abs() < 1e-12);
        }
    }

    #[test]
    fn exp_of_opposite_is_inverse(w in vec3(3.0)) {
        let p = matmul(&exp_exact(w), &exp_exact([-w[0], -w[1], -w[2]]));
        for k in 0..9 {
            let id = if k % 4 == 0 { 1.0 } else { 0.0 };
            prop_assert!((p[k] - id).abs() < 1e-14);
        }
    }

    #[test]
    fn exp_fixes_its_axis(w in vec3(3.0)) {
        let r = exp_exact(w);
        let rw = [
            r[0] * w[0] + r[1] * w[1] + r[2] * w[2],
            r[3] * w[0] + r[4] * w[1] + r[5] * w[2],
            r[6] * w[0] + r[7] * w[1] + r[8] * w[2],
        ];
        for k in 0..3 {
            prop_assert!((rw[k] - w[k]).abs() < 1e-13);
        }
    }

    #[test]
    fn stepping_keeps_r_in_so3(w in vec3(40.0), cmd in [0.0..1200.0f64, -1200.0..0.0f64, 0.0..1200.0f64, -1200.0..0.0f64], rk4 in any::<bool>()) {
        let p = QuadParams::generic();
        let integ = if rk4 { Integrator::Rk4 } else { Integrator::Euler };
        let mut s = State { w, ..QuadBatch::hover_state(&p) };
        for _ in 0..200 {
            step_single(&p, &mut s, cmd, [0.0; 3], 0.002, Model::Rigid, integ);
        }
        prop_assert!(orthonormality_error(&s.r) < 1e-12);
        prop_assert!((det(&s.r) - 1.0).abs() < 1e-12);
    }
}
