//! Physics against closed forms, conservation laws and convergence order.

#![allow(clippy::needless_range_loop)]

use quad_sim::so3::{exp_exact, matmul, orthonormality_error};
use quad_sim::{step_single, Integrator, Model, QuadBatch, QuadParams, State};

const INTEGRATORS: [Integrator; 2] = [Integrator::Euler, Integrator::Rk4];

fn run(
    p: &QuadParams,
    s0: State<f64>,
    cmd: [f64; 4],
    dt: f64,
    steps: usize,
    model: Model,
    integ: Integrator,
) -> State<f64> {
    let mut s = s0;
    for _ in 0..steps {
        step_single(p, &mut s, cmd, [0.0; 3], dt, model, integ);
    }
    s
}

#[test]
fn hover_equilibrium_holds() {
    for p in [QuadParams::generic(), QuadParams::crazyflie()] {
        for integ in INTEGRATORS {
            let mut b = QuadBatch::new(&p, 3, 0.002, Model::Rigid, integ, 1).unwrap();
            b.step(5000); // 10 s
            let s = b.state(2);
            let drift = s.p.iter().chain(&s.v).map(|x| x.abs()).fold(0.0, f64::max);
            assert!(drift < 1e-9, "{integ}: drift {drift}");
            assert_eq!(s.w, [0.0; 3]);
        }
    }
}

#[test]
fn vertical_climb_matches_closed_form() {
    let p = QuadParams::generic();
    let w = 1.1 * p.hover_speed();
    let cmd = [w, -w, w, -w];
    let thrust = 4.0 * p.k2 * w * w;
    let a = (thrust - p.mass * p.gravity) / p.mass;
    for integ in INTEGRATORS {
        let s0 = QuadBatch::hover_state(&p);
        let t = 2.0;
        let s = run(
            &p,
            State { m: cmd, ..s0 },
            cmd,
            0.002,
            1000,
            Model::Rigid,
            integ,
        );
        let z = 0.5 * a * t * t;
        assert!((s.p[2] - z).abs() < 1e-10, "{integ}: z {} vs {z}", s.p[2]);
        assert!((s.v[2] - a * t).abs() < 1e-10);
        assert!(s.p[0].abs() < 1e-14 && s.p[1].abs() < 1e-14);
    }
}

#[test]
fn pure_yaw_matches_closed_form() {
    let p = QuadParams::generic();
    let wh = p.hover_speed();
    // Motors 1, 3 faster and 2, 4 slower with the same total thrust: only yaw torque.
    let (hi, lo) = ((wh * wh * 1.2).sqrt(), (wh * wh * 0.8).sqrt());
    let cmd = [hi, -lo, hi, -lo];
    let s_sum = hi * hi - lo * lo + hi * hi - lo * lo; // s1 + s2 + s3 + s4
    let tau_z = -p.k1 * s_sum;
    let alpha_dot = tau_z / p.inertia[2];
    for integ in INTEGRATORS {
        let s0 = State {
            m: cmd,
            ..QuadBatch::hover_state(&p)
        };
        let (dt, n) = (0.002, 500);
        let t = dt * n as f64;
        let s = run(&p, s0, cmd, dt, n, Model::Rigid, integ);
        assert!((s.w[2] - alpha_dot * t).abs() < 1e-10, "{integ}");
        let yaw = 0.5 * alpha_dot * t * t;
        let (sy, cy) = yaw.sin_cos();
        let rz = [cy, -sy, 0.0, sy, cy, 0.0, 0.0, 0.0, 1.0];
        let err =
            s.r.iter()
                .zip(rz)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
        // Euler's attitude update is second order: error O(dt^2) over the run.
        let tol = if integ == Integrator::Rk4 {
            1e-12
        } else {
            1e-5
        };
        assert!(err < tol, "{integ}: R error {err}");
        assert!(s.p[2].abs() < 1e-10, "{integ}: altitude changed {}", s.p[2]);
    }
}

#[test]
fn seed_model_without_torque_follows_exponential_exactly() {
    let p = QuadParams::generic();
    let h = p.hover_speeds();
    let w0 = [1.5, -0.7, 2.0];
    let r0 = exp_exact([0.3, 0.2, -0.1]);
    for integ in INTEGRATORS {
        let s0 = State {
            r: r0,
            w: w0,
            ..QuadBatch::hover_state(&p)
        };
        let (dt, n) = (0.002, 1000);
        let s = run(&p, s0, h, dt, n, Model::Seed, integ);
        let t = dt * n as f64;
        let expect = matmul(&r0, &exp_exact([w0[0] * t, w0[1] * t, w0[2] * t]));
        let err =
            s.r.iter()
                .zip(expect)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
        assert!(err < 1e-12, "{integ}: {err}");
        assert_eq!(s.w, w0);
    }
}

fn energy_momentum(p: &QuadParams, s: &State<f64>) -> (f64, [f64; 3]) {
    let i = p.inertia;
    let iw = [i[0] * s.w[0], i[1] * s.w[1], i[2] * s.w[2]];
    let e = 0.5 * (iw[0] * s.w[0] + iw[1] * s.w[1] + iw[2] * s.w[2]);
    let r = &s.r;
    let l = [
        r[0] * iw[0] + r[1] * iw[1] + r[2] * iw[2],
        r[3] * iw[0] + r[4] * iw[1] + r[5] * iw[2],
        r[6] * iw[0] + r[7] * iw[1] + r[8] * iw[2],
    ];
    (e, l)
}

/// Torque-free rigid body (motors off, free fall): kinetic energy and world angular
/// momentum are conserved. Returns the relative drifts after 10 s.
fn torque_free_drift(integ: Integrator, model: Model) -> (f64, f64) {
    let mut p = QuadParams::generic();
    p.inertia = [0.006, 0.0082, 0.0125];
    let s0 = State {
        w: [3.0, -1.0, 6.0],
        m: [0.0; 4],
        ..QuadBatch::hover_state(&p)
    };
    let (e0, l0) = energy_momentum(&p, &s0);
    let s = run(&p, s0, [0.0; 4], 0.002, 5000, model, integ);
    let (e1, l1) = energy_momentum(&p, &s);
    let ln = (l0[0] * l0[0] + l0[1] * l0[1] + l0[2] * l0[2]).sqrt();
    let dl = ((l1[0] - l0[0]).powi(2) + (l1[1] - l0[1]).powi(2) + (l1[2] - l0[2]).powi(2)).sqrt();
    ((e1 - e0).abs() / e0, dl / ln)
}

#[test]
fn rigid_torque_free_conserves_energy_and_momentum() {
    let (e, l) = torque_free_drift(Integrator::Rk4, Model::Rigid);
    println!("rk4: energy drift {e:.2e}, momentum drift {l:.2e}");
    assert!(e < 1e-8 && l < 1e-8, "rk4: {e} {l}");
    let (e, l) = torque_free_drift(Integrator::Euler, Model::Rigid);
    println!("euler: energy drift {e:.2e}, momentum drift {l:.2e}");
    assert!(e < 1e-3 && l < 1e-3, "euler: {e} {l}");
    // The seed model drops the gyroscopic term, so with distinct inertia momentum is not kept.
    let (_, l) = torque_free_drift(Integrator::Rk4, Model::Seed);
    assert!(l > 1e-2, "seed model unexpectedly conserved momentum: {l}");
}

#[test]
fn models_agree_with_equal_inertia() {
    let mut p = QuadParams::generic();
    p.inertia = [0.01; 3];
    let s0 = State {
        w: [2.0, -3.0, 1.0],
        ..QuadBatch::hover_state(&p)
    };
    let cmd = [720.0, -690.0, 705.0, -700.0];
    for integ in INTEGRATORS {
        let a = run(&p, s0, cmd, 0.002, 500, Model::Rigid, integ);
        let b = run(&p, s0, cmd, 0.002, 500, Model::Seed, integ);
        let d =
            a.r.iter()
                .zip(b.r)
                .map(|(x, y)| (x - y).abs())
                .fold(0.0, f64::max);
        assert!(d < 1e-13, "{integ}: {d}");
    }
}

fn pos_error(
    integ: Integrator,
    dt: f64,
    reference: &State<f64>,
    s0: State<f64>,
    p: &QuadParams,
    cmd: [f64; 4],
    t: f64,
) -> f64 {
    let n = (t / dt).round() as usize;
    let s = run(p, s0, cmd, dt, n, Model::Rigid, integ);
    let dp =
        s.p.iter()
            .zip(reference.p)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
    let dr =
        s.r.iter()
            .zip(reference.r)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
    dp.max(dr)
}

#[test]
fn observed_order_of_accuracy() {
    let mut p = QuadParams::generic();
    p.motor_time_constant = [0.03; 4];
    let s0 = State {
        w: [1.0, -2.0, 0.5],
        v: [0.5, 0.0, -0.2],
        ..QuadBatch::hover_state(&p)
    };
    let wh = p.hover_speed();
    let cmd = [wh * 1.05, -wh * 0.97, wh * 1.01, -wh * 1.02];
    let t = 1.0;
    let reference = run(&p, s0, cmd, 1e-4, 10_000, Model::Rigid, Integrator::Rk4);
    for (integ, order) in [(Integrator::Euler, 2.0), (Integrator::Rk4, 4.0)] {
        let dts = [0.02, 0.01, 0.005];
        let errs: Vec<f64> = dts
            .iter()
            .map(|&dt| pos_error(integ, dt, &reference, s0, &p, cmd, t))
            .collect();
        let rates: Vec<f64> = errs.windows(2).map(|e| (e[0] / e[1]).log2()).collect();
        println!("{integ}: errors {errs:?}, observed orders {rates:.2?}");
        for r in rates {
            assert!(
                (r - order).abs() < 0.5,
                "{integ}: order {r}, expected {order}"
            );
        }
    }
}

#[test]
fn rotation_stays_orthonormal_at_high_spin() {
    let mut p = QuadParams::generic();
    p.inertia = [0.006, 0.0082, 0.0125];
    for integ in INTEGRATORS {
        let mut b = QuadBatch::new(&p, 8, 0.002, Model::Rigid, integ, 1).unwrap();
        let s = State {
            w: [20.0, -15.0, 30.0],
            m: [0.0; 4],
            ..QuadBatch::hover_state(&p)
        };
        for i in 0..8 {
            b.set_state(i, &s).unwrap();
            b.set_command(i, [0.0; 4]).unwrap();
        }
        b.step(100_000);
        let err = orthonormality_error(&b.state(3).r);
        println!("{integ}: |R^T R - I| after 1e5 steps = {err:.2e}");
        assert!(err < 1e-10, "{integ}: {err}");
    }
}
