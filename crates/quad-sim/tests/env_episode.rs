//! Episode semantics of `VecEnvCore`: hover holds hover, the three autoreset modes,
//! truncation, partial reset, crashes, waypoint advancement and success, action handling.

mod common;

use common::{exact_start, Env};
use quad_sim::env::{ActionMode, AutoReset, EnvConfig, StepOut, TaskKind};
use quad_sim::State;

fn hover_holds(mode: ActionMode) {
    let cfg = exact_start(EnvConfig {
        action_mode: mode,
        max_episode_steps: Some(0),
        ..EnvConfig::default()
    });
    let mut env = Env::new(cfg, 3, AutoReset::Disabled, 1);
    env.reset(1);
    let a = env.core.hover_action();
    // rad_s actions are float32: the hover speed rounds to about 1e-7 relative, so the quad
    // drifts by a fraction of a millimetre over 10 s; normalized hover (0) is exact.
    let tol = match mode {
        ActionMode::RadS => 1e-3,
        _ => 1e-9,
    };
    for t in 0..1000 {
        env.step_all(a);
        for i in 0..3 {
            assert!(!env.terminated[i] && !env.truncated[i], "step {t}");
            // Max reward is alive = 1; the hover action itself costs nothing.
            assert!(
                env.reward[i] > 1.0 - tol,
                "step {t}: reward {}",
                env.reward[i]
            );
        }
    }
    let s = env.core.state(0);
    assert!((s.p[2] - 2.0).abs() < tol, "z = {}", s.p[2]);
    let info = env.core.info();
    assert!(info.success.iter().all(|&x| x));
    assert_eq!(info.episode_step, vec![1000; 3]);
    // The previous-action observation is the hover action in observation units.
    let row = env.row(0);
    let expect: [f32; 4] = match mode {
        ActionMode::Normalized | ActionMode::Ctbr | ActionMode::ThrustTorque => [0.0; 4],
        ActionMode::RadS => {
            let p = env.core.params_of(0).unwrap();
            p.hover_speeds().map(|w| (w / p.max_motor_speed) as f32)
        }
    };
    assert_eq!(&row[18..22], &expect);
}

#[test]
fn hover_action_holds_hover_normalized() {
    hover_holds(ActionMode::Normalized);
}

#[test]
fn hover_action_holds_hover_rad_s() {
    hover_holds(ActionMode::RadS);
}

#[test]
fn hover_action_values() {
    let env = Env::new(EnvConfig::default(), 1, AutoReset::Disabled, 1);
    assert_eq!(env.core.hover_action(), [0.0; 4]);
    let cfg = EnvConfig {
        action_mode: ActionMode::RadS,
        ..EnvConfig::default()
    };
    let env = Env::new(cfg, 1, AutoReset::Disabled, 1);
    let wh = env.core.params_of(0).unwrap().hover_speed() as f32;
    assert_eq!(env.core.hover_action(), [wh, -wh, wh, -wh]);
}

#[test]
fn truncation_at_max_episode_steps() {
    let cfg = exact_start(EnvConfig {
        max_episode_steps: Some(10),
        ..EnvConfig::default()
    });
    let mut env = Env::new(cfg, 2, AutoReset::Disabled, 1);
    env.reset(0);
    for t in 1..=10 {
        env.step_all([0.0; 4]);
        assert_eq!(env.truncated, vec![t == 10; 2], "step {t}");
        assert_eq!(env.terminated, vec![false; 2]);
    }
    assert_eq!(env.core.max_episode_steps(), 10);
    // Defaults per task.
    let env = Env::new(EnvConfig::default(), 1, AutoReset::Disabled, 1);
    assert_eq!(env.core.max_episode_steps(), 500);
    let env = Env::new(
        EnvConfig::for_task(TaskKind::Square),
        1,
        AutoReset::Disabled,
        1,
    );
    assert_eq!(env.core.max_episode_steps(), 1500);
}

fn short(mode: AutoReset) -> Env {
    let cfg = EnvConfig {
        max_episode_steps: Some(3),
        ..EnvConfig::default()
    };
    let mut env = Env::new(cfg, 4, mode, 1);
    env.reset(7);
    env
}

#[test]
fn next_step_autoreset_resets_on_the_following_step() {
    let mut env = short(AutoReset::NextStep);
    for _ in 0..2 {
        env.step_all([0.1, 0.0, 0.0, 0.0]);
        assert!(env.truncated.iter().all(|&t| !t));
    }
    env.step_all([0.1, 0.0, 0.0, 0.0]);
    assert!(env.truncated.iter().all(|&t| t));
    let terminal = env.obs.clone();
    assert_eq!(env.final_obs(), terminal);
    assert_eq!(env.core.info().episode_step, vec![3; 4]);
    // The reset step: action ignored, first observation, reward 0, flags false.
    let before = env.core.state(0);
    env.step_all([1.0; 4]);
    assert_eq!(env.reward, vec![0.0; 4]);
    assert!(env.terminated.iter().chain(&env.truncated).all(|&x| !x));
    let info = env.core.info();
    assert_eq!(info.reset, vec![true; 4]);
    assert_eq!(info.episode_step, vec![0; 4]);
    let s = env.core.state(0);
    assert_ne!(s.p, before.p);
    // Observation = new start state, previous action = hover (0), motors at hover speed.
    let row = env.row(0);
    let target = [0.0, 0.0, 2.0];
    for ((o, p), t) in row.iter().zip(s.p).zip(target) {
        assert_eq!(*o, (p - t) as f32);
    }
    assert_eq!(&row[18..22], &[0.0; 4]);
    assert_eq!(s.m, env.core.params_of(0).unwrap().hover_speeds());
    // Then a normal step of the new episode.
    env.step_all([0.0; 4]);
    let info = env.core.info();
    assert_eq!(info.reset, vec![false; 4]);
    assert_eq!(info.episode_step, vec![1; 4]);
    assert!(env.reward.iter().all(|&r| r != 0.0));
}

#[test]
fn same_step_autoreset_keeps_the_terminal_observation() {
    let mut env = short(AutoReset::SameStep);
    env.step_all([0.1, 0.0, 0.0, 0.0]);
    env.step_all([0.1, 0.0, 0.0, 0.0]);
    let before = env.core.state(1);
    env.step_all([0.1, 0.0, 0.0, 0.0]);
    assert!(env.truncated.iter().all(|&t| t));
    let info = env.core.info();
    assert_eq!(info.episode_step, vec![3; 4]);
    assert_eq!(info.reset, vec![false; 4]);
    let fin = env.final_obs();
    let d = env.core.obs_dim();
    // The terminal observation continues the old episode; the returned one is the new start.
    let s = env.core.state(1);
    let row = env.row(1).to_vec();
    assert_eq!(row[0], (s.p[0]) as f32);
    assert_eq!(&row[18..22], &[0.0; 4]);
    let term = &fin[d..2 * d];
    assert_ne!(term, &row[..]);
    assert!((term[0] as f64 - before.p[0]).abs() < 0.1);
    assert!((term[18] - 0.1).abs() < 1e-7);
    // The next step counts from 1 and final_obs holds the current observation again.
    env.step_all([0.0; 4]);
    assert_eq!(env.core.info().episode_step, vec![1; 4]);
    assert!(env.truncated.iter().all(|&t| !t));
    assert_eq!(env.final_obs(), env.obs);
}

#[test]
fn disabled_autoreset_keeps_stepping_until_reset() {
    let mut env = short(AutoReset::Disabled);
    for _ in 0..3 {
        env.step_all([0.0; 4]);
    }
    assert!(env.truncated.iter().all(|&t| t));
    let p = env.core.state(2).p;
    env.step_all([0.0; 4]);
    let info = env.core.info();
    assert_eq!(info.episode_step, vec![4; 4]);
    assert_eq!(info.reset, vec![false; 4]);
    assert!(env.truncated.iter().all(|&t| t));
    assert_ne!(env.core.state(2).p, p); // still simulated, not reset
    env.reset_mask(&[false, false, true, false]);
    let info = env.core.info();
    assert_eq!(info.episode_step, vec![4, 4, 0, 4]);
    env.step_all([0.0; 4]);
    assert_eq!(env.truncated, vec![true, true, false, true]);
}

#[test]
fn partial_reset_by_mask() {
    let mut env = Env::new(EnvConfig::default(), 5, AutoReset::Disabled, 1);
    env.reset(3);
    for t in 0..5 {
        env.step(
            &(0..5)
                .flat_map(|i| common::action(i, t))
                .collect::<Vec<_>>(),
        );
    }
    let obs_before = env.obs.clone();
    let states: Vec<State<f64>> = (0..5).map(|i| env.core.state(i)).collect();
    let mask = [false, true, false, false, true];
    env.reset_mask(&mask);
    let d = env.core.obs_dim();
    for i in 0..5 {
        let (a, b) = (&obs_before[i * d..(i + 1) * d], env.row(i));
        if mask[i] {
            assert_ne!(a, b, "env {i}");
            assert_ne!(env.core.state(i), states[i]);
            assert_eq!(env.core.info().episode_step[i], 0);
        } else {
            assert_eq!(a, b, "env {i}");
            assert_eq!(env.core.state(i), states[i]);
        }
    }
    // Mask of the wrong length names the argument.
    let mut obs = env.obs.clone();
    let e = env.core.reset(None, Some(&[true]), &mut obs).unwrap_err();
    assert!(e.to_string().starts_with("mask:"), "{e}");
}

fn crash_env(cfg: EnvConfig) -> Env {
    let mut env = Env::new(exact_start(cfg), 1, AutoReset::Disabled, 1);
    env.reset(0);
    env
}

fn set(env: &mut Env, f: impl FnOnce(&mut State<f64>)) {
    let mut s = env.core.state(0);
    f(&mut s);
    env.core.set_state(0, &s).unwrap();
}

#[test]
fn crash_on_ground() {
    let cfg = EnvConfig {
        target: [0.0, 0.0, 0.3],
        ..EnvConfig::default()
    };
    let mut env = crash_env(cfg.clone());
    let mut steps = 0;
    while !env.terminated[0] {
        env.step_all([-1.0; 4]); // motors stopped: free fall
        steps += 1;
        assert!(steps < 100);
    }
    assert!(env.core.state(0).p[2] < 0.0);
    assert!(env.core.info().crashed[0]);
    assert!(
        env.reward[0] < -8.0,
        "crash penalty applied: {}",
        env.reward[0]
    );
    // Without the ground check the same fall goes on.
    let mut env = crash_env(EnvConfig {
        ground: false,
        ..cfg
    });
    for _ in 0..steps + 5 {
        env.step_all([-1.0; 4]);
        assert!(!env.terminated[0]);
    }
}

#[test]
fn crash_on_tilt() {
    let mut env = crash_env(EnvConfig {
        max_tilt_deg: 40.0,
        ..EnvConfig::default()
    });
    let r35 = quad_sim::env::task::attitude(0.0, 35f64.to_radians(), 0.0);
    set(&mut env, |s| s.r = r35);
    env.step_all([0.0; 4]);
    assert!(!env.terminated[0]);
    let r45 = quad_sim::env::task::attitude(0.0, 45f64.to_radians(), 1.0);
    set(&mut env, |s| s.r = r45);
    env.step_all([0.0; 4]);
    assert!(env.terminated[0] && env.core.info().crashed[0]);
}

#[test]
fn crash_on_distance() {
    let mut env = crash_env(EnvConfig::default());
    set(&mut env, |s| s.p = [4.9, 0.0, 2.0]);
    env.step_all([0.0; 4]);
    assert!(!env.terminated[0]);
    set(&mut env, |s| s.p = [0.0, 5.1, 2.0]);
    env.step_all([0.0; 4]);
    assert!(env.terminated[0]);
    assert!((env.core.info().distance[0] - 5.1).abs() < 1e-3);
}

#[test]
fn crash_on_non_finite_state() {
    let mut env = crash_env(EnvConfig::default());
    set(&mut env, |s| s.w = [1e200, -1e200, 1e200]);
    env.step_all([0.0; 4]);
    assert!(env.terminated[0] && env.core.info().crashed[0]);
    assert_eq!(env.reward[0], -10.0);
    assert!(env.obs.iter().all(|x| x.is_finite()), "{:?}", env.obs);
}

#[test]
fn waypoints_advance_and_succeed() {
    let mut env = Env::new(
        EnvConfig::for_task(TaskKind::Square),
        1,
        AutoReset::Disabled,
        1,
    );
    assert_eq!(env.core.obs_dim(), 25);
    env.reset(0);
    // Exact nominal start: hovering at (0, 0, 1), first target (1, 0, 1).
    let s = env.core.state(0);
    assert_eq!(s.p, [0.0, 0.0, 1.0]);
    assert_eq!(env.row(0)[..3], [-1.0, 0.0, 0.0]);
    assert_eq!(env.row(0)[22..25], [0.0, 1.0, 0.0]);
    let wps = quad_sim::env::task::SQUARE_WAYPOINTS;
    for (k, w) in wps.iter().enumerate() {
        assert_eq!(env.targets(), w.to_vec());
        set(&mut env, |s| {
            s.p = *w;
            s.v = [0.0; 3];
        });
        env.step_all([0.0; 4]);
        let info = env.core.info();
        assert!(
            env.reward[0] > 10.0,
            "bonus at waypoint {k}: {}",
            env.reward[0]
        );
        assert!(!env.terminated[0]);
        assert_eq!(info.success[0], k == 3);
        assert_eq!(info.waypoint_index[0], (k + 1).min(3) as i32);
    }
    // Holding the last waypoint: no more bonus, success stays, target stays.
    env.step_all([0.0; 4]);
    assert!(env.reward[0] < 1.0 + 1e-9);
    assert!(env.core.info().success[0]);
    assert_eq!(env.targets(), wps[3].to_vec());
    assert_eq!(env.row(0)[22..25], [0.0; 3]);
}

#[test]
fn takeoff_forward_starts_on_the_ground_and_hover_does_not_crash() {
    let mut env = Env::new(
        EnvConfig::for_task(TaskKind::TakeoffForward),
        2,
        AutoReset::Disabled,
        1,
    );
    env.reset(5);
    let s = env.core.state(1);
    assert_eq!(s.p, [0.0; 3]);
    assert_eq!(s.v, [0.0; 3]);
    assert_eq!(env.targets(), vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0]);
    for _ in 0..50 {
        env.step_all([0.0; 4]);
        assert!(!env.terminated[0], "z = {}", env.core.state(0).p[2]);
    }
    for _ in 0..100 {
        env.step_all([0.2; 4]);
    }
    assert!(env.core.state(0).p[2] > 0.5);
}

#[test]
fn random_and_configured_waypoints() {
    let mut env = Env::new(
        EnvConfig::for_task(TaskKind::Waypoint),
        3,
        AutoReset::Disabled,
        1,
    );
    env.reset(11);
    let w0 = env.core.waypoints_of(0).to_vec();
    assert_eq!(w0.len(), 4);
    assert_ne!(w0, env.core.waypoints_of(1));
    env.reset(12);
    assert_ne!(w0, env.core.waypoints_of(0));
    let wps = vec![[1.0, 2.0, 3.0], [0.0, 0.0, 1.0]];
    let cfg = EnvConfig {
        waypoints: Some(wps.clone()),
        ..EnvConfig::for_task(TaskKind::Waypoint)
    };
    let mut env = Env::new(cfg, 2, AutoReset::Disabled, 1);
    env.reset(0);
    assert_eq!(env.core.waypoints_of(1), &wps[..]);
    assert_eq!(env.targets(), vec![1.0, 2.0, 3.0, 1.0, 2.0, 3.0]);
}

#[test]
fn non_finite_actions_are_rejected_before_anything_changes() {
    let mut env = Env::new(EnvConfig::default(), 2, AutoReset::NextStep, 1);
    env.reset(0);
    let s = env.core.state(1);
    let obs = env.obs.clone();
    let mut a = vec![0.0f32; 8];
    a[5] = f32::NAN;
    let mut o = env.obs.clone();
    let (mut r, mut te, mut tr) = (vec![0.0; 2], vec![false; 2], vec![false; 2]);
    let e = env
        .core
        .step(&a, StepOut::new(&mut o, &mut r, &mut te, &mut tr))
        .unwrap_err();
    assert!(e.to_string().starts_with("actions:"), "{e}");
    assert!(e.to_string().contains("index 5"), "{e}");
    a[5] = f32::INFINITY;
    assert!(env
        .core
        .step(&a, StepOut::new(&mut o, &mut r, &mut te, &mut tr))
        .is_err());
    assert_eq!(env.core.state(1), s);
    assert_eq!(o, obs);
    let e = env
        .core
        .step(&a[..7], StepOut::new(&mut o, &mut r, &mut te, &mut tr))
        .unwrap_err();
    assert!(
        e.to_string()
            .starts_with("actions: expected (num_envs, 4) = (2, 4)"),
        "{e}"
    );
}

#[test]
fn actions_are_clipped() {
    for (mode, big, lim) in [
        (ActionMode::Normalized, 5.0f32, 1.0f32),
        (ActionMode::RadS, 1e5, 1200.0),
    ] {
        let cfg = EnvConfig {
            action_mode: mode,
            ..EnvConfig::default()
        };
        let mut a = Env::new(cfg.clone(), 1, AutoReset::Disabled, 1);
        let mut b = Env::new(cfg, 1, AutoReset::Disabled, 1);
        a.reset(4);
        b.reset(4);
        a.step_all([big, -big, big, -big]);
        b.step_all([lim, -lim, lim, -lim]);
        assert_eq!(a.obs, b.obs);
        assert_eq!(a.reward, b.reward);
        assert_eq!(a.core.command(0), b.core.command(0));
    }
    // Normalized -1 stops the motors, +1 is full speed.
    let mut env = Env::new(EnvConfig::default(), 1, AutoReset::Disabled, 1);
    env.step_all([-1.0, 1.0, 0.0, 0.5]);
    let p = env.core.params_of(0).unwrap().clone();
    let (wh, wm) = (p.hover_speed(), p.max_motor_speed);
    assert_eq!(env.core.command(0), [0.0, -wm, wh, -(wh + 0.5 * (wm - wh))]);
}

#[test]
fn bulk_read_matches_per_instance_state_across_groups() {
    let mut env = Env::new(EnvConfig::default(), 600, AutoReset::NextStep, 2);
    env.reset(2);
    env.step(
        &(0..600)
            .flat_map(|i| common::action(i, 0))
            .collect::<Vec<_>>(),
    );
    let mut p = vec![0.0; 600 * 3];
    let mut r = vec![0.0; 600 * 9];
    env.core.read(quad_sim::Quantity::Position, &mut p).unwrap();
    env.core.read(quad_sim::Quantity::Rotation, &mut r).unwrap();
    for i in [0, 255, 256, 511, 512, 599] {
        let s = env.core.state(i);
        assert_eq!(&p[3 * i..3 * i + 3], &s.p);
        assert_eq!(&r[9 * i..9 * i + 9], &s.r);
    }
    assert!(env
        .core
        .read(quad_sim::Quantity::Velocity, &mut p[..3])
        .is_err());
}
