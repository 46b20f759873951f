//! Action modes `ctbr` and `thrust_torque`: hover holds, the rate loop's step response,
//! commands within the motor limits, independence of batch size and threads, config errors.

mod common;

use common::{action, assert_batching_invariant, exact_start, Env};
use quad_sim::env::{ActionMode, ActionOptions, AutoReset, EnvConfig};
use quad_sim::QuadParams;

const SETPOINT_MODES: [ActionMode; 2] = [ActionMode::Ctbr, ActionMode::ThrustTorque];

#[test]
fn hover_action_holds_hover_exactly() {
    for mode in SETPOINT_MODES {
        for params in [QuadParams::generic(), QuadParams::crazyflie()] {
            let cfg = exact_start(EnvConfig {
                action_mode: mode,
                params: params.clone(),
                ..EnvConfig::default()
            });
            let mut env = Env::new(cfg, 2, AutoReset::Disabled, 1);
            env.reset(0);
            for _ in 0..300 {
                env.step_all([0.0; 4]);
            }
            let s = env.core.state(1);
            assert_eq!(s.m, params.hover_speeds(), "{mode}");
            assert_eq!(s.w, [0.0; 3], "{mode}");
            assert!((s.p[2] - 2.0).abs() < 1e-9, "{mode}: z = {}", s.p[2]);
        }
    }
}

/// 10-90% rise time of samples `y` (every `dt` s, from 0) toward `target`, interpolated.
fn rise_time(y: &[f64], target: f64, dt: f64) -> f64 {
    let cross = |level: f64| {
        let k = y.iter().position(|&v| v >= level * target).unwrap();
        (k - 1) as f64 * dt + (level * target - y[k - 1]) / (y[k] - y[k - 1]) * dt
    };
    cross(0.9) - cross(0.1)
}

#[test]
fn roll_rate_step_rises_in_ln9_over_gain() {
    for params in [QuadParams::generic(), QuadParams::crazyflie()] {
        for (axis, gain) in [(0, 20.0), (1, 40.0), (2, 8.0)] {
            let mut rate_gain = ActionOptions::default().rate_gain;
            rate_gain[axis] = gain;
            let cfg = exact_start(EnvConfig {
                action_mode: ActionMode::Ctbr,
                params: params.clone(),
                control_hz: 1000.0,
                substeps: 1,
                max_episode_steps: Some(0),
                action_options: ActionOptions {
                    rate_gain,
                    ..ActionOptions::default()
                },
                ..EnvConfig::default()
            });
            let target = 0.1 * cfg.action_options.max_body_rate[axis];
            let mut env = Env::new(cfg, 1, AutoReset::Disabled, 1);
            env.reset(0);
            let mut a = [0.0; 4];
            a[axis + 1] = 0.1;
            let mut y = vec![0.0];
            for _ in 0..(8e3 / gain) as usize {
                env.step_all(a);
                y.push(env.core.state(0).w[axis]);
            }
            // The loop is discrete at the physics step dt: time constant -dt / ln(1 - k dt),
            // within k dt / 2 of 1 / k.
            let dt = 1e-3;
            let want = 9f64.ln() * dt / -(1.0 - gain * dt).ln();
            let got = rise_time(&y, target, dt);
            assert!(
                (got / want - 1.0).abs() < 0.005,
                "axis {axis}: {got} s vs {want} s"
            );
            assert!((got * gain / 9f64.ln() - 1.0).abs() < gain * dt, "{got} s");
            assert!(
                y.iter().all(|&v| v <= target * (1.0 + 1e-9)),
                "no overshoot"
            );
        }
    }
}

#[test]
fn commands_stay_within_motor_limits() {
    for mode in SETPOINT_MODES {
        let cfg = EnvConfig {
            action_mode: mode,
            ..EnvConfig::default()
        };
        let w_max = cfg.params.max_motor_speed;
        let mut env = Env::new(cfg, 64, AutoReset::NextStep, 1);
        env.reset(3);
        for t in 0..50 {
            let a: Vec<f32> = (0..64)
                .flat_map(|i| action(i, t).map(|x| 5.0 * x))
                .collect();
            env.step(&a);
            for i in 0..64 {
                let c = env.core.command(i);
                assert!(c.iter().all(|w| w.is_finite() && w.abs() <= w_max), "{c:?}");
                assert!(c[0] >= 0.0 && c[1] <= 0.0 && c[2] >= 0.0 && c[3] <= 0.0);
            }
        }
    }
}

#[test]
fn results_do_not_depend_on_batch_size_or_threads() {
    for mode in SETPOINT_MODES {
        let cfg = EnvConfig {
            action_mode: mode,
            wind_speed: [0.0, 2.0],
            ..EnvConfig::default()
        };
        assert_batching_invariant(&cfg, &mode.to_string());
    }
}

#[test]
fn bad_options_name_their_key() {
    let bad = |o: ActionOptions, mode: ActionMode| {
        EnvConfig {
            action_mode: mode,
            action_options: o,
            ..EnvConfig::default()
        }
        .validate()
        .unwrap_err()
        .to_string()
    };
    let d = ActionOptions::default();
    let e = bad(
        ActionOptions {
            max_body_rate: [1.0, 0.0, 1.0],
            ..d
        },
        ActionMode::Ctbr,
    );
    assert!(
        e.starts_with("max_body_rate: expected finite values > 0 rad/s"),
        "{e}"
    );
    let e = bad(
        ActionOptions {
            rate_gain: [f64::NAN; 3],
            ..d
        },
        ActionMode::Normalized,
    );
    assert!(e.starts_with("rate_gain:"), "{e}");
    let e = bad(
        ActionOptions {
            max_torque: Some([-1.0; 3]),
            ..d
        },
        ActionMode::ThrustTorque,
    );
    assert!(e.starts_with("max_torque:"), "{e}");
    let big = ActionOptions {
        rate_gain: [600.0; 3],
        ..d
    };
    let e = bad(big, ActionMode::Ctbr);
    assert!(
        e.contains("(0, 500] 1/s") && e.contains("control_hz"),
        "{e}"
    );
    // Unused outside ctbr mode, the gain bound does not apply.
    EnvConfig {
        action_options: big,
        ..EnvConfig::default()
    }
    .validate()
    .unwrap();
}

/// Heading `atan2(R21, R11)` of instance `i`, rad.
fn heading(env: &Env, i: usize) -> f64 {
    let r = env.core.state(i).r;
    r[3].atan2(r[0])
}

/// `ctbr` with the heading loop at gain `k` (1/s) holding `target`, at 1 kHz, every
/// instance starting level at rest with heading `yaws[i]`.
fn heading_env(k: f64, target: f64, yaws: &[f64]) -> Env {
    let cfg = exact_start(EnvConfig {
        action_mode: ActionMode::Ctbr,
        control_hz: 1000.0,
        substeps: 1,
        max_episode_steps: Some(0),
        action_options: ActionOptions {
            heading_gain: k,
            heading_target: target,
            ..ActionOptions::default()
        },
        ..EnvConfig::default()
    });
    let mut env = Env::new(cfg, yaws.len(), AutoReset::Disabled, 1);
    env.reset(0);
    for (i, &yaw) in yaws.iter().enumerate() {
        let mut s = env.core.state(i);
        let (sy, cy) = yaw.sin_cos();
        s.r = [cy, -sy, 0.0, sy, cy, 0.0, 0.0, 0.0, 1.0];
        env.core.set_state(i, &s).unwrap();
    }
    env
}

#[test]
fn heading_loop_follows_its_closed_form() {
    // Small errors leave the rate loop unsaturated: `e'' + kr e' + kr k e = 0` with
    // `e(0) = e0`, `e'(0) = 0`, the yaw-rate loop's `kr` in series with the heading gain `k`.
    let (k, kr, e0) = (2.0, ActionOptions::default().rate_gain[2], 0.1);
    let mut env = heading_env(k, 0.5, &[0.5 - e0, 0.5 + e0]);
    let disc = (kr * kr / 4.0 - kr * k).sqrt();
    let (s1, s2) = (-kr / 2.0 + disc, -kr / 2.0 - disc);
    let want = |t: f64| (s2 * (s1 * t).exp() - s1 * (s2 * t).exp()) / (s2 - s1);
    for step in 1..=3000 {
        env.step_all([0.0; 4]);
        let t = step as f64 * 1e-3;
        let got = [0.5 - heading(&env, 0), heading(&env, 1) - 0.5];
        for g in got {
            assert!(
                (g / e0 - want(t)).abs() < 0.01,
                "t = {t}: {} vs {}",
                g / e0,
                want(t)
            );
        }
    }
    let s = env.core.state(0);
    assert!(
        (s.r[8] - 1.0).abs() < 1e-9,
        "turns about b3 only: R33 = {}",
        s.r[8]
    );
    assert!((s.p[2] - 2.0).abs() < 1e-6, "z = {}", s.p[2]);
}

#[test]
fn heading_loop_turns_the_short_way_within_the_rate_limit() {
    let target = 3.0;
    // Errors of 3 rad either way and across the +-pi seam.
    let yaws = [0.0, -3.0, 6.0, target + 3.1, target - 3.1];
    let mut env = heading_env(2.0, target, &yaws);
    let top = ActionOptions::default().max_body_rate[2];
    let err = |env: &Env, i: usize| {
        let e = target - heading(env, i);
        (e + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
    };
    let start: Vec<f64> = (0..yaws.len()).map(|i| err(&env, i)).collect();
    for _ in 0..5000 {
        env.step_all([0.0; 4]);
        for (i, e0) in start.iter().enumerate() {
            let e = err(&env, i);
            assert!(
                e * e0 >= -1e-9 && e.abs() <= e0.abs() + 1e-9,
                "{i}: {e} from {e0}"
            );
            assert!(env.core.state(i).w[2].abs() <= top * (1.0 + 1e-9));
        }
    }
    for i in 0..yaws.len() {
        assert!(err(&env, i).abs() < 1e-3, "{i}: {}", err(&env, i));
    }
}

#[test]
fn heading_options_are_checked() {
    let cfg = |mode: ActionMode, heading_gain: f64, heading_target: f64| EnvConfig {
        action_mode: mode,
        action_options: ActionOptions {
            heading_gain,
            heading_target,
            ..ActionOptions::default()
        },
        ..EnvConfig::default()
    };
    let err = |c: EnvConfig| c.validate().unwrap_err().to_string();
    for g in [-1.0, f64::NAN, 10.5] {
        let e = err(cfg(ActionMode::Ctbr, g, 0.0));
        assert!(
            e.starts_with("heading_gain: expected a gain in [0, rate_gain[2]] = [0, 10]"),
            "{e}"
        );
    }
    let e = err(cfg(ActionMode::Normalized, 1.0, 0.0));
    assert!(
        e.starts_with("heading_gain:") && e.contains("action_mode='ctbr'"),
        "{e}"
    );
    let e = err(cfg(ActionMode::Ctbr, 1.0, f64::INFINITY));
    assert!(e.starts_with("heading_target:"), "{e}");
    cfg(ActionMode::Ctbr, 10.0, -7.0).validate().unwrap();
    cfg(ActionMode::RadS, 0.0, 1.0).validate().unwrap();
}

#[test]
fn heading_loop_replaces_the_yaw_action() {
    let mut env = heading_env(2.0, 0.3, &[1.0, 1.0]);
    for _ in 0..500 {
        env.step(&[0.1, 0.2, -0.1, 0.0, 0.1, 0.2, -0.1, 0.9]);
    }
    assert_eq!(env.core.state(0), env.core.state(1));
    let mut free = heading_env(0.0, 0.3, &[1.0, 1.0]);
    free.step(&[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.9]);
    assert_ne!(free.core.state(0).w, free.core.state(1).w);
}
