//! Unit tests of the task module: start states, waypoints and their scoring.

use super::*;
use crate::env::EnvConfig;
use crate::rng::stream;
use crate::so3::{det, orthonormality_error};

#[test]
fn attitude_is_a_rotation_with_the_requested_tilt() {
    for (yaw, tilt, axis) in [(0.3, 0.5, 1.0), (-3.0, 1.4, 5.0), (2.0, 0.0, 0.0)] {
        let r = attitude(yaw, tilt, axis);
        assert!(orthonormality_error(&r) < 1e-14);
        assert!((det(&r) - 1.0).abs() < 1e-14);
        assert!((r[8] - tilt.cos()).abs() < 1e-14);
    }
}

#[test]
fn start_state_respects_ranges() {
    let cfg = EnvConfig::default();
    let task = Task::new(&cfg.task_config());
    let mut rng = stream(3, 0);
    let cos30 = 30f64.to_radians().cos();
    for _ in 0..500 {
        let s = task.sample_start(&mut rng, [1.0; 4]);
        let dp: f64 = (0..3).map(|c| (s.p[c] - cfg.target[c]).powi(2)).sum();
        assert!(dp <= 1.0 + 1e-12);
        assert!(norm2(s.v) <= 0.25 + 1e-12 && norm2(s.w) <= 1.0 + 1e-12);
        assert!(s.r[8] >= cos30 - 1e-12);
    }
}

#[test]
fn preset_starts_are_exact() {
    let task = Task::new(&EnvConfig::for_task(TaskKind::Square).task_config());
    let s = task.sample_start(&mut stream(1, 0), [5.0; 4]);
    assert_eq!(s.p, SQUARE_START);
    assert_eq!(s.v, [0.0; 3]);
    assert_eq!(s.r, [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
    assert_eq!(s.m, [5.0; 4]);
}

#[test]
fn random_waypoints_stay_in_the_box() {
    let cfg = EnvConfig::for_task(TaskKind::Waypoint);
    let task = Task::new(&cfg.task_config());
    let mut w = Vec::with_capacity(4);
    let mut rng = stream(9, 0);
    for _ in 0..200 {
        task.sample_waypoints(&mut rng, &mut w);
        assert_eq!(w.len(), 4);
        for p in &w {
            assert!(p[0].abs() <= 2.0 && p[1].abs() <= 2.0);
            assert!((0.5..=4.0).contains(&p[2]));
        }
        for leg in w.windows(2) {
            let d2: f64 = (0..3).map(|j| (leg[1][j] - leg[0][j]).powi(2)).sum();
            assert!(
                d2.sqrt() <= 0.8 * cfg.max_distance + 1e-12,
                "leg {}",
                d2.sqrt()
            );
        }
    }
}

#[test]
fn reaching_a_waypoint_pays_and_advances() {
    let task = Task::new(&EnvConfig::for_task(TaskKind::Square).task_config());
    let wps = SQUARE_WAYPOINTS;
    let mut s = task.sample_start(&mut stream(1, 0), [0.0; 4]);
    s.p = [1.0, 0.05, 1.0];
    let mut reached = 0;
    let o = task.evaluate(&s, &wps, &mut reached, 1, &mut 0.0, &[0.0; 4], &[0.0; 4]);
    assert_eq!(reached, 1);
    assert!(!o.success && !o.crashed);
    assert!((o.reward - (1.0 - 0.05 + 10.0)).abs() < 1e-12);
    // Not yet at the second corner: no advancement.
    let o = task.evaluate(&s, &wps, &mut reached, 1, &mut 0.0, &[0.0; 4], &[0.0; 4]);
    assert_eq!(reached, 1);
    assert!(o.reward < 1.0);
}

#[test]
fn every_task_key_is_a_config_key() {
    for kind in [
        TaskKind::Hover,
        TaskKind::Waypoint,
        TaskKind::Square,
        TaskKind::TakeoffForward,
        TaskKind::Track,
        TaskKind::TakeoffLanding,
    ] {
        let keys = Task::keys_of(kind);
        assert!(!keys.is_empty(), "{kind}");
        for k in keys {
            assert!(EnvConfig::KEYS.contains(k), "{kind}: {k}");
        }
        let cfg = EnvConfig::for_task(kind);
        assert_eq!(
            Task::new(&cfg.task_config()).obs_dim(),
            Task::obs_dim_of(&cfg.task_config()),
            "{kind}"
        );
    }
}

#[test]
fn the_public_evaluate_scores_takeoff_landing_without_contact() {
    let cfg = EnvConfig::for_task(TaskKind::TakeoffLanding);
    let task = Task::new(&cfg.task_config());
    let l = task.landing().unwrap().clone();
    let s = task.sample_start(&mut stream(2, 0), [0.0; 4]);
    let (a, a_prev) = ([0.1, -0.2, 0.3, 0.0], [0.0, 0.1, 0.0, -0.1]);
    let (mut reached, mut err2) = (0, 0.0);
    let out = task.evaluate(
        &s,
        &[TAKEOFF_START],
        &mut reached,
        7,
        &mut err2,
        &a,
        &a_prev,
    );
    let mut mem = LandingMemory::default();
    let want = task.evaluate_landing(&l, &s, 7, &Contact::NONE, &mut mem, &a, &a_prev);
    assert_eq!(out.reward.to_bits(), want.reward.to_bits());
    assert_eq!((out.crashed, out.success), (want.crashed, want.success));
}
