//! Action mode `ctbr`'s rate-loop state: the integral (`rate_integral_gain`: its step
//! response against the closed form, a weak rotor cancelled, the integral reset with each
//! episode) and the setpoint latency within a step (`setpoint_delay`: the same physics as a
//! finer control step switching late, its draws per episode); independence of batch size and
//! threads; config errors.

mod common;

use common::{action, assert_batching_invariant, exact_start, Env};
use quad_sim::env::{ActionMode, ActionOptions, AutoReset, EnvConfig};
use quad_sim::QuadParams;

/// `ctbr` at 1 kHz (one physics step per env step) from rest, level, with integral gains
/// `ki` (1/s^2) and the rotors scaled by `motor_scale`.
fn pi_config(ki: [f64; 3], motor_scale: Option<[f64; 4]>) -> EnvConfig {
    exact_start(EnvConfig {
        action_mode: ActionMode::Ctbr,
        control_hz: 1000.0,
        substeps: 1,
        max_episode_steps: Some(0),
        motor_scale,
        action_options: ActionOptions {
            rate_integral_gain: ki,
            ..ActionOptions::default()
        },
        ..EnvConfig::default()
    })
}

#[test]
fn rate_step_follows_the_critically_damped_closed_form() {
    for params in [QuadParams::generic(), QuadParams::crazyflie()] {
        for axis in 0..3 {
            let k = ActionOptions::default().rate_gain[axis];
            let mut ki = [0.0; 3];
            ki[axis] = k * k / 4.0;
            let cfg = EnvConfig {
                params: params.clone(),
                ..pi_config(ki, None)
            };
            let r = 0.1 * cfg.action_options.max_body_rate[axis];
            let mut env = Env::new(cfg, 1, AutoReset::Disabled, 1);
            env.reset(0);
            let mut a = [0.0; 4];
            a[axis + 1] = 0.1;
            let dt = 1e-3;
            // The loop as a discrete law: the integral advanced by `e dt`, then the
            // acceleration `k e + ki z` held for the step.
            let (mut w, mut z) = (0.0f64, 0.0f64);
            let mut overshoot = 0.0f64;
            for step in 1..=(10.0 / k / dt) as usize {
                env.step_all(a);
                let e = r - w;
                z += e * dt;
                w += dt * (k * e + ki[axis] * z);
                let got = env.core.state(0).w[axis];
                assert!(
                    (got - w).abs() < 1e-6 * r,
                    "axis {axis} step {step}: {got} vs the discrete law's {w}"
                );
                // `e(t) = r (1 - k t / 2) exp(-k t / 2)`: within the Euler step's k dt.
                let t = step as f64 * dt;
                let want = r * (1.0 - (1.0 - k * t / 2.0) * (-k * t / 2.0).exp());
                assert!(
                    (got - want).abs() < k * dt * r,
                    "axis {axis} t = {t}: {got} vs {want}"
                );
                overshoot = overshoot.max(got / r - 1.0);
            }
            // The closed form peaks at t = 4 / k, exp(-2) above the command.
            assert!(
                (overshoot / (-2f64).exp() - 1.0).abs() < 0.05,
                "axis {axis}: overshoot {overshoot}"
            );
        }
    }
}

/// Body rates and `R33` after flying the hover action for `steps` steps at 1 kHz with
/// motor 1 weakened (`motor_scale` 0.85) and rate-loop integral gains `ki`.
fn weak_rotor_flight(ki: [f64; 3], steps: usize) -> ([f64; 3], f64) {
    let mut env = Env::new(
        pi_config(ki, Some([0.85, 1.0, 1.0, 1.0])),
        1,
        AutoReset::Disabled,
        1,
    );
    env.reset(0);
    for _ in 0..steps {
        env.step_all([0.0; 4]);
    }
    let s = env.core.state(0);
    (s.w, s.r[8])
}

#[test]
fn integral_cancels_a_weak_rotor_that_the_proportional_loop_cannot() {
    let k = ActionOptions::default().rate_gain;
    let (w_p, _) = weak_rotor_flight([0.0; 3], 1500);
    // The proportional loop leaves the rate error `d / (I k)` of the rotor's torque `d`,
    // at least that of the hover thrust the weak rotor lacks: the correction the loop asks
    // for loads the weak rotor further, in pitch and more so in yaw.
    let p = QuadParams::generic();
    let weak = 0.15 * p.hover_thrust() / 4.0;
    let pitch = p.arm_length * weak / (p.inertia[1] * k[1]);
    let ratio = w_p[1].abs() / pitch;
    assert!(
        (1.0..1.2).contains(&ratio),
        "steady pitch rate {} vs {pitch}",
        w_p[1]
    );
    assert!(w_p[2].abs() > 0.01, "steady yaw rate {}", w_p[2]);
    let ki = k.map(|g| g * g / 4.0);
    let (w_a, r33_a) = weak_rotor_flight(ki, 1500);
    let (w_b, r33_b) = weak_rotor_flight(ki, 3000);
    assert!(w_b.iter().all(|w| w.abs() < 1e-4), "{w_b:?}");
    // The tilt stops growing: the attitude settles once the integral holds the torque.
    assert!(
        (r33_a - r33_b).abs() < 1e-5 && r33_b > 0.99,
        "{r33_a} {r33_b}"
    );
    assert!(w_a.iter().all(|w| w.abs() < 1e-3), "{w_a:?}");
}

#[test]
fn each_episode_starts_with_an_empty_integral() {
    let k = ActionOptions::default().rate_gain;
    let cfg = pi_config(k.map(|g| g * g / 4.0), Some([0.85, 1.0, 1.0, 1.0]));
    let mut used = Env::new(cfg.clone(), 3, AutoReset::Disabled, 1);
    used.reset(4);
    for _ in 0..400 {
        used.step_all([0.0; 4]);
    }
    used.reset(9);
    let mut fresh = Env::new(cfg, 3, AutoReset::Disabled, 1);
    fresh.reset(9);
    for t in 0..200 {
        let a: Vec<f32> = (0..3).flat_map(|i| action(i, t)).collect();
        used.step(&a);
        fresh.step(&a);
        assert_eq!(used.obs, fresh.obs, "step {t}");
    }
}

#[test]
fn results_do_not_depend_on_batch_size_or_threads() {
    let cfg = EnvConfig {
        action_mode: ActionMode::Ctbr,
        wind_speed: [0.0, 2.0],
        motor_scale: Some([0.9, 1.0, 1.0, 1.0]),
        setpoint_delay: 5,
        setpoint_delay_min: Some(0),
        // Short episodes, so that autoresets clear integrals mid-run.
        max_episode_steps: Some(7),
        action_options: ActionOptions {
            rate_integral_gain: [100.0, 100.0, 25.0],
            ..ActionOptions::default()
        },
        ..EnvConfig::default()
    };
    assert_batching_invariant(&cfg, "ctbr with its rate-loop state");
}

#[test]
fn bad_integral_gains_name_their_key_and_fix() {
    let err = |ki: [f64; 3], mode: ActionMode| {
        EnvConfig {
            action_mode: mode,
            action_options: ActionOptions {
                rate_integral_gain: ki,
                ..ActionOptions::default()
            },
            ..EnvConfig::default()
        }
        .validate()
        .map_err(|e| e.to_string())
    };
    for ki in [
        [-1.0, 0.0, 0.0],
        [f64::NAN, 0.0, 0.0],
        [0.0, 0.0, f64::INFINITY],
    ] {
        let e = err(ki, ActionMode::Ctbr).unwrap_err();
        assert!(
            e.starts_with("rate_integral_gain: expected gains in [0, rate_gain^2]"),
            "{e}"
        );
    }
    // The default yaw gain 10 1/s bounds the yaw integral gain at 100 1/s^2.
    assert!(err([0.0, 0.0, 100.0], ActionMode::Ctbr).is_ok());
    let e = err([0.0, 0.0, 100.5], ActionMode::Ctbr).unwrap_err();
    assert!(e.contains("(400, 400, 100)"), "{e}");
    for mode in [
        ActionMode::Normalized,
        ActionMode::RadS,
        ActionMode::ThrustTorque,
    ] {
        let e = err([1.0; 3], mode).unwrap_err();
        assert!(
            e.starts_with("rate_integral_gain:") && e.contains("action_mode='ctbr'"),
            "{e}"
        );
        assert!(err([0.0; 3], mode).is_ok());
    }
}

/// Body rates and positions after each env step of a ctbr env at `control_hz` with
/// `substeps`, flying `actions` (one per env step), with `setpoint_delay` `d`.
fn flight(control_hz: f64, substeps: usize, d: usize, actions: &[[f32; 4]]) -> Vec<[f64; 6]> {
    let cfg = exact_start(EnvConfig {
        action_mode: ActionMode::Ctbr,
        control_hz,
        substeps,
        setpoint_delay: d,
        max_episode_steps: Some(0),
        action_options: ActionOptions {
            rate_integral_gain: [100.0, 100.0, 25.0],
            ..ActionOptions::default()
        },
        ..EnvConfig::default()
    });
    let mut env = Env::new(cfg, 1, AutoReset::Disabled, 1);
    env.reset(0);
    actions
        .iter()
        .map(|&a| {
            env.step_all(a);
            let s = env.core.state(0);
            [s.w[0], s.w[1], s.w[2], s.p[0], s.p[1], s.p[2]]
        })
        .collect()
}

#[test]
fn setpoint_delay_is_a_late_switch_at_the_physics_rate() {
    // At 100 Hz with 10 substeps and a delay of 4, each setpoint flies physics steps
    // 10 k + 4 .. 10 k + 13: what a 1 kHz env does with the same setpoints switched 4
    // steps late, bit for bit.
    let (substeps, d) = (10, 4);
    let coarse: Vec<[f32; 4]> = (0..40).map(|t| action(0, t)).collect();
    let mut fine = vec![[0.0f32; 4]; d];
    for a in &coarse {
        fine.extend(std::iter::repeat_n(*a, substeps));
    }
    fine.truncate(coarse.len() * substeps);
    let late = flight(100.0, substeps, d, &coarse);
    let reference = flight(1000.0, 1, 0, &fine);
    for (k, row) in late.iter().enumerate() {
        assert_eq!(*row, reference[(k + 1) * substeps - 1], "env step {k}");
    }
    // And it is a delay: without one the trajectory differs.
    assert_ne!(flight(100.0, substeps, 0, &coarse), late);
}

#[test]
fn setpoint_delay_ranges_are_drawn_per_episode_after_every_other_draw() {
    let base = EnvConfig {
        action_mode: ActionMode::Ctbr,
        wind_speed: [0.0, 3.0],
        action_delay: 2,
        action_delay_min: Some(0),
        ..EnvConfig::default()
    };
    let ranged = EnvConfig {
        setpoint_delay: 5,
        setpoint_delay_min: Some(0),
        ..base.clone()
    };
    let n = 64;
    let mut a = Env::new(base, n, AutoReset::NextStep, 1);
    let mut b = Env::new(ranged.clone(), n, AutoReset::NextStep, 1);
    a.reset(11);
    b.reset(11);
    // The start states (and everything drawn before them) are the same.
    assert_eq!(a.obs, b.obs);
    for i in 0..n {
        assert_eq!(a.core.state(i), b.core.state(i), "instance {i}");
    }
    // From rest, a roll-rate step's response after one env step tells the delay apart:
    // six values for the six delays 0..=5.
    let mut c = Env::new(exact_start(ranged), n, AutoReset::NextStep, 1);
    c.reset(11);
    c.step_all([0.0, 0.5, 0.0, 0.0]);
    let mut rolls: Vec<f64> = (0..n).map(|i| c.core.state(i).w[0]).collect();
    rolls.sort_by(f64::total_cmp);
    rolls.dedup();
    assert_eq!(rolls.len(), 6, "{rolls:?}");
}

#[test]
fn bad_setpoint_delays_name_their_key_and_fix() {
    let err = |mode: ActionMode, d: usize, lo: Option<usize>| {
        EnvConfig {
            action_mode: mode,
            setpoint_delay: d,
            setpoint_delay_min: lo,
            ..EnvConfig::default()
        }
        .validate()
        .map_err(|e| e.to_string())
    };
    let subs = EnvConfig::default().substeps;
    assert!(err(ActionMode::Ctbr, subs, None).is_ok());
    let e = err(ActionMode::Ctbr, subs + 1, None).unwrap_err();
    assert!(
        e.starts_with("setpoint_delay: expected a number of physics steps")
            && e.contains(&format!("substeps = {subs}"))
            && e.contains("action_delay"),
        "{e}"
    );
    let e = err(ActionMode::Ctbr, 2, Some(3)).unwrap_err();
    assert!(e.contains("got (3, 2)"), "{e}");
    for mode in [
        ActionMode::Normalized,
        ActionMode::RadS,
        ActionMode::ThrustTorque,
    ] {
        let e = err(mode, 1, None).unwrap_err();
        assert!(e.contains("action_mode='ctbr'"), "{e}");
        assert!(err(mode, 0, Some(0)).is_ok());
    }
}
