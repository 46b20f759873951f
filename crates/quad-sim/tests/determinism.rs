//! Bitwise independence of batch size, neighbours and thread count.

#![allow(clippy::needless_range_loop)]

use quad_sim::{step_single, Integrator, Model, QuadBatch, QuadParams, State};

fn cmd_for(i: usize, k: usize, wh: f64) -> [f64; 4] {
    // Deterministic, instance- and step-dependent commands.
    let f = |j: usize| 1.0 + 0.1 * (((i * 7 + k * 13 + j * 5) % 17) as f64 / 17.0 - 0.5);
    [wh * f(0), -wh * f(1), wh * f(2), -wh * f(3)]
}

fn trajectory(n: usize, threads: usize, integ: Integrator, watch: usize) -> Vec<State<f64>> {
    let p = QuadParams::generic();
    let wh = p.hover_speed();
    let mut b = QuadBatch::new(&p, n, 0.002, Model::Rigid, integ, threads).unwrap();
    let mut out = Vec::new();
    for k in 0..200 {
        for i in 0..n {
            b.set_command(i, cmd_for(if i == watch { 0 } else { i + 1 }, k, wh))
                .unwrap();
        }
        b.step(5);
        out.push(b.state(watch));
    }
    out
}

#[test]
fn same_trajectory_whatever_n_position_and_threads() {
    for integ in [Integrator::Euler, Integrator::Rk4] {
        let base = trajectory(1, 1, integ, 0);
        assert_eq!(base, trajectory(1000, 1, integ, 0), "{integ}: N=1000");
        assert_eq!(
            base,
            trajectory(1000, 2, integ, 517),
            "{integ}: N=1000, 2 threads, env 517"
        );
        assert_eq!(
            base,
            trajectory(13, 2, integ, 12),
            "{integ}: N=13, last env"
        );
        assert!(
            base.last().unwrap().p.iter().any(|x| x.abs() > 1e-3),
            "nothing moved"
        );
    }
}

#[test]
fn simd_path_matches_scalar_reference_bitwise() {
    let p = QuadParams::generic();
    let wh = p.hover_speed();
    let mut b = QuadBatch::new(&p, 9, 0.002, Model::Rigid, Integrator::Euler, 1).unwrap();
    let mut s = QuadBatch::hover_state(&p);
    for k in 0..100 {
        for i in 0..9 {
            b.set_command(i, cmd_for(i, k, wh)).unwrap();
        }
        b.step(3);
        for _ in 0..3 {
            step_single(
                &p,
                &mut s,
                cmd_for(8, k, wh),
                [0.0; 3],
                0.002,
                Model::Rigid,
                Integrator::Euler,
            );
        }
        assert_eq!(b.state(8), s, "step {k}");
    }
}

#[test]
fn large_angle_lanes_take_the_exact_path_and_stay_deterministic() {
    let p = QuadParams::generic();
    // 300 rad/s * 2 ms = 0.6 rad per step: beyond the series range.
    let fast = State {
        w: [0.0, 0.0, 300.0],
        ..QuadBatch::hover_state(&p)
    };
    let mut b = QuadBatch::new(&p, 8, 0.002, Model::Rigid, Integrator::Euler, 1).unwrap();
    b.set_state(5, &fast).unwrap();
    b.step(10);
    let mut s = fast;
    for _ in 0..10 {
        step_single(
            &p,
            &mut s,
            p.hover_speeds(),
            [0.0; 3],
            0.002,
            Model::Rigid,
            Integrator::Euler,
        );
    }
    assert_eq!(b.state(5), s);
    let yaw = s.r[3].atan2(s.r[0]);
    let expect = (300.0f64 * 0.02).rem_euclid(2.0 * std::f64::consts::PI);
    let expect = if expect > std::f64::consts::PI {
        expect - 2.0 * std::f64::consts::PI
    } else {
        expect
    };
    assert!((yaw - expect).abs() < 1e-9, "yaw {yaw} vs {expect}");
    // Neighbours are unaffected.
    assert_eq!(b.state(4).r, QuadBatch::hover_state(&p).r);
}

#[test]
fn per_instance_reset_and_set_state() {
    let p = QuadParams::generic();
    let mut b = QuadBatch::new(&p, 4, 0.002, Model::Rigid, Integrator::Euler, 1).unwrap();
    for i in 0..4 {
        b.set_command(i, [800.0, -700.0, 700.0, -700.0]).unwrap();
    }
    b.step(50);
    assert_ne!(b.state(2), QuadBatch::hover_state(&p));
    b.reset_env(2).unwrap();
    assert_eq!(b.state(2), QuadBatch::hover_state(&p));
    assert_ne!(b.state(1), QuadBatch::hover_state(&p));
    let mut bad = QuadBatch::hover_state(&p);
    bad.r[0] = 2.0;
    let before = b.state(3);
    assert!(b.set_state(3, &bad).is_err());
    assert_eq!(b.state(3), before);
    bad = QuadBatch::hover_state(&p);
    bad.v[1] = f64::NAN;
    assert!(b
        .set_state(3, &bad)
        .unwrap_err()
        .to_string()
        .starts_with("velocity"));
    assert!(b.set_state(4, &before).is_err());
}

#[test]
fn commands_are_clipped_and_nan_rejected() {
    let p = QuadParams::generic();
    let mut b = QuadBatch::new(&p, 1, 0.002, Model::Rigid, Integrator::Euler, 1).unwrap();
    b.set_command(0, [1e9, -1e9, 0.0, 5.0]).unwrap();
    assert_eq!(
        b.command(0),
        [p.max_motor_speed, -p.max_motor_speed, 0.0, 5.0]
    );
    assert!(b.set_command(0, [f64::NAN, 0.0, 0.0, 0.0]).is_err());
    assert_eq!(b.command(0)[0], p.max_motor_speed);
}

#[test]
fn commands_written_by_the_stepping_threads_equal_set_then_step() {
    // Batch sizes that end inside a chunk and inside a block (padding lanes), 1-3 threads,
    // per-instance speed limits, commands beyond them.
    let p = QuadParams::generic();
    let wh = p.hover_speed();
    for (n, threads) in [(1, 1), (13, 2), (300, 3), (1029, 2)] {
        let mut a = QuadBatch::new(&p, n, 0.002, Model::Rigid, Integrator::Euler, threads).unwrap();
        let mut b = QuadBatch::new(&p, n, 0.002, Model::Rigid, Integrator::Euler, 1).unwrap();
        let mut q = p.clone();
        q.max_motor_speed *= 0.9;
        for batch in [&mut a, &mut b] {
            batch.set_params(n / 2, &q).unwrap();
        }
        for k in 0..20 {
            let w: Vec<f64> = (0..n)
                .flat_map(|i| cmd_for(i, k, if k % 5 == 0 { 3.0 * wh } else { wh }))
                .collect();
            a.step_with_commands(&w, 2).unwrap();
            b.set_commands(&w).unwrap();
            b.step(2);
        }
        for i in 0..n {
            assert_eq!(a.command(i), b.command(i), "n {n}, instance {i}");
            assert_eq!(a.state(i), b.state(i), "n {n}, instance {i}");
        }
        // Rejected before anything changes: wrong length, NaN.
        let before = a.state(0);
        let mut w = vec![wh; 4 * n];
        assert!(a.step_with_commands(&w[1..], 1).is_err());
        w[4 * n - 1] = f64::NAN;
        assert!(a.step_with_commands(&w, 1).is_err());
        assert_eq!(a.state(0), before);
        assert_eq!(a.command(0), b.command(0));
    }
}

#[test]
fn one_million_instances() {
    let p = QuadParams::generic();
    let mut b = QuadBatch::new(&p, 1_000_000, 0.002, Model::Rigid, Integrator::Euler, 0).unwrap();
    b.step(1);
    assert!(b.state(999_999).p[2].abs() < 1e-12);
}

/// Runs `n` instances of `p` for 100 steps (2 threads); `unshare` first gives instance 3
/// other parameters and then `p` back, so the batch stores per-instance coefficients.
fn all_states(p: &QuadParams, n: usize, unshare: bool) -> (bool, Vec<State<f64>>) {
    let wh = p.hover_speed();
    let mut b = QuadBatch::new(p, n, 0.002, Model::Rigid, Integrator::Euler, 2).unwrap();
    if unshare {
        let mut heavy = p.clone();
        heavy.mass *= 1.2;
        b.set_params(3, &heavy).unwrap();
        assert_eq!(b.params(3).mass, heavy.mass);
        assert_eq!(b.params(4).mass, p.mass);
        b.set_params(3, p).unwrap();
    }
    for k in 0..100 {
        for i in 0..n {
            b.set_command(i, cmd_for(i, k, wh)).unwrap();
        }
        b.step(2);
    }
    (b.shares_params(), (0..n).map(|i| b.state(i)).collect())
}

#[test]
fn shared_and_per_instance_parameters_give_the_same_bits() {
    for p in [QuadParams::generic(), QuadParams::crazyflie()] {
        let (shared, a) = all_states(&p, 300, false);
        let (still_shared, b) = all_states(&p, 300, true);
        assert!(shared, "a fresh batch shares one airframe");
        assert!(
            !still_shared,
            "set_params with other parameters must unshare"
        );
        assert_eq!(a, b);
        assert!(a[299].p.iter().any(|x| x.abs() > 1e-3), "nothing moved");
    }
}

#[test]
fn set_params_with_equal_parameters_keeps_sharing() {
    let p = QuadParams::generic();
    let mut b = QuadBatch::new(&p, 20, 0.002, Model::Rigid, Integrator::Euler, 1).unwrap();
    b.set_params(7, &p).unwrap();
    assert!(b.shares_params());
    let mut bad = p.clone();
    bad.mass = -1.0;
    assert!(b.set_params(7, &bad).is_err());
    assert!(b.shares_params(), "a rejected set_params changes nothing");
}

/// The bits of every component of `s`.
fn bits(s: &State<f64>) -> Vec<u64> {
    let all = s.p.iter().chain(&s.v).chain(&s.r).chain(&s.w).chain(&s.m);
    all.map(|x| x.to_bits()).collect()
}

#[test]
fn external_forces_match_the_scalar_reference_bitwise() {
    let p = QuadParams::generic();
    let hover = QuadBatch::hover_state(&p);
    // Yawed by pi with signed zeros such that the x velocity stays -0.0 only when a force
    // of -0.0 is added: the batch must not take that for "no force".
    let mut signed = hover;
    signed.v[0] = -0.0;
    signed.r = [-1.0, -0.0, -0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0];
    // Each in its own batch: a nonzero force elsewhere would make the batch read its
    // force buffer anyway.
    let cases = [(3, [-0.0; 3], signed), (8, [0.3, -0.2, 0.1], hover)];
    let mut refs = Vec::new();
    for &(i, f, start) in &cases {
        let mut b = QuadBatch::new(&p, 9, 0.002, Model::Rigid, Integrator::Euler, 1).unwrap();
        b.set_state(i, &start).unwrap();
        b.set_external_force(i, f).unwrap();
        let mut s = start;
        for k in 0..20 {
            b.step(2);
            for _ in 0..2 {
                let cmd = p.hover_speeds();
                step_single(&p, &mut s, cmd, f, 0.002, Model::Rigid, Integrator::Euler);
            }
            assert_eq!(bits(&b.state(i)), bits(&s), "instance {i}, step {k}");
        }
        refs.push(s);
    }
    assert!(
        bits(&refs[0])[3] == (-0.0f64).to_bits(),
        "the signed zero survives"
    );
    assert!(refs[1].p[0] > 1e-6, "the force moved instance 8");
}
