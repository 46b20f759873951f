//! Unit tests of task takeoff_landing: the floor, the reference, touchdown speed and the
//! success rules.

use super::*;
use crate::env::config::EnvConfig;
use crate::env::task::{Task, TaskKind, TAKEOFF_START};
use crate::env::{AutoReset, StepOut, VecEnvCore};

const LEVEL: [f64; 9] = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];

fn config() -> EnvConfig {
    EnvConfig {
        task: TaskKind::TakeoffLanding,
        action_mode: crate::env::config::ActionMode::RadS,
        ..EnvConfig::default()
    }
}

fn core(cfg: EnvConfig) -> VecEnvCore {
    VecEnvCore::new(cfg, 1, AutoReset::Disabled, 1).unwrap()
}

/// Steps `core` (one instance) `k` times with motor speeds `w`; returns the last step's
/// `(terminated, truncated)`.
fn run(core: &mut VecEnvCore, w: [f32; 4], k: usize) -> (bool, bool) {
    let d = core.obs_dim();
    let mut obs = vec![0.0f32; d];
    let (mut r, mut te, mut tr) = ([0.0], [false], [false]);
    for _ in 0..k {
        core.step(&w, StepOut::new(&mut obs, &mut r, &mut te, &mut tr))
            .unwrap();
        if te[0] || tr[0] {
            break;
        }
    }
    (te[0], tr[0])
}

fn touchdown(core: &VecEnvCore) -> f32 {
    let mut out = [0.0f32];
    core.touchdown_speeds(&mut out).unwrap();
    out[0]
}

#[test]
fn a_vehicle_with_motors_off_falls_and_rests_on_the_floor() {
    let mut c = core(config());
    let mut obs = vec![0.0f32; c.obs_dim()];
    c.reset(Some(0), None, &mut obs).unwrap();
    let lifted = crate::env::GivenStart {
        position: Some(&[0.2, -0.1, 0.3]),
        ..Default::default()
    };
    c.reset_from(Some(0), None, &lifted, &mut obs).unwrap();
    // Free fall from 0.3 m takes 0.25 s; then 3 s at rest on the floor.
    let (terminated, _) = run(&mut c, [0.0; 4], 350);
    assert!(!terminated);
    let s = c.state(0);
    assert_eq!(s.p[2], 0.0);
    assert_eq!(s.v, [0.0; 3]);
    assert_eq!((s.p[0], s.p[1]), (0.2, -0.1));
    // The touchdown: the free-fall speed from 0.3 m, sqrt(2 g h), within one physics step's
    // fall (the floor acts after every physics step, not only at the end of an env step).
    let g = c.config().params.gravity;
    let v = (2.0 * g * 0.3f64).sqrt();
    let td = touchdown(&c) as f64;
    let dt = c.config().physics_dt();
    assert!(td >= v - 1e-6 && td <= v + g * dt + 1e-6, "{td} vs {v}");
    // No state on any step is below the floor.
    for _ in 0..50 {
        run(&mut c, [0.0; 4], 1);
        assert!(c.state(0).p[2] >= 0.0);
    }
}

#[test]
fn the_floor_clamps_only_at_or_below_it_and_counts_a_touchdown_once() {
    let l = Landing::new(&LandingOptions::default(), 100.0);
    let mut s = State {
        p: [0.1, 0.2, -0.003],
        v: [0.4, 0.1, -0.7],
        r: LEVEL,
        w: [0.3, 0.0, 1.0],
        m: [5.0; 4],
    };
    let c = l.floor(&mut s, false);
    assert!(c.on_floor && c.clamped);
    assert_eq!(c.touchdown, 0.7);
    assert_eq!(
        (s.p, s.v, s.w, s.m),
        ([0.1, 0.2, 0.0], [0.0; 3], [0.0; 3], [5.0; 4])
    );
    // Resting on it already: no new touchdown.
    s.p[2] = -1e-4;
    s.v[2] = -0.01;
    assert_eq!(l.floor(&mut s, true).touchdown, 0.0);
    // Above it: untouched.
    s.p[2] = 0.01;
    s.v = [0.0, 0.0, -0.5];
    let before = s;
    let c = l.floor(&mut s, true);
    assert!(!c.on_floor && !c.clamped && s == before);
    // Non-finite: untouched, scored as a crash elsewhere.
    s.p[2] = -1.0;
    s.v[0] = f64::NAN;
    assert!(!l.floor(&mut s, false).on_floor);
}

#[test]
fn a_known_descent_speed_is_the_touchdown_speed() {
    // Hover thrust holds the velocity: the vehicle meets the floor at its start speed.
    for v in [0.2, 0.5, 1.2] {
        let mut c = core(config());
        let mut obs = vec![0.0f32; c.obs_dim()];
        let hover = c.config().params.hover_speeds();
        let start = crate::env::GivenStart {
            position: Some(&[0.0, 0.0, 0.3]),
            velocity: Some(&[0.0, 0.0, -v]),
            motor_speeds: Some(&hover),
            ..Default::default()
        };
        c.reset_from(Some(1), None, &start, &mut obs).unwrap();
        run(&mut c, hover.map(|w| w as f32), 200);
        let td = touchdown(&c) as f64;
        assert!((td - v).abs() < 1e-5 * (1.0 + v), "{td} vs {v}");
    }
}

#[test]
fn the_reference_matches_its_closed_form_and_ends_at_rest_on_the_ground() {
    let opts = LandingOptions {
        height: 1.5,
        climb_time: 2.0,
        hold_time: 1.0,
        land_time: 4.0,
        ..LandingOptions::default()
    };
    let l = Landing::new(&opts, 100.0);
    let s = |u: f64| 10.0 * u.powi(3) - 15.0 * u.powi(4) + 6.0 * u.powi(5);
    for (t, z) in [
        (0.0, 0.0),
        (0.5, 1.5 * s(0.25)),
        (1.0, 0.75),
        (2.5, 1.5),
        (3.0 + 1.0, 1.5 * (1.0 - s(0.25))),
        (5.0, 0.75),
        (7.0, 0.0),
        (20.0, 0.0),
    ] {
        let r = l.reference(t);
        assert!((r.p[2] - z).abs() < 1e-12, "t {t}: {} vs {z}", r.p[2]);
        assert_eq!((r.p[0], r.p[1]), (0.0, 0.0));
    }
    // Continuous position and velocity at the phase ends; at rest at both ends.
    for t in [2.0, 3.0, 7.0] {
        let (a, b) = (l.reference(t - 1e-9), l.reference(t + 1e-9));
        assert!((a.p[2] - b.p[2]).abs() < 1e-8 && (a.v[2] - b.v[2]).abs() < 1e-6);
    }
    for t in [0.0, 7.0, 9.0] {
        let r = l.reference(t);
        assert_eq!((r.p, r.v, r.a), ([0.0; 3], [0.0; 3], [0.0; 3]));
    }
    assert_eq!(l.duration(), 7.0);
    // The velocity is the position's derivative.
    for t in [0.7, 1.3, 3.4, 6.1] {
        let h = 1e-6;
        let dz = (l.reference(t + h).p[2] - l.reference(t - h).p[2]) / (2.0 * h);
        assert!((dz - l.reference(t).v[2]).abs() < 1e-7, "t {t}");
        let dv = (l.reference(t + h).v[2] - l.reference(t - h).v[2]) / (2.0 * h);
        assert!((dv - l.reference(t).a[2]).abs() < 1e-6, "t {t}");
    }
}

#[test]
fn success_needs_the_hover_point_a_soft_touchdown_and_rest_near_the_start() {
    let task = Task::new(&config().task_config());
    let l = task.landing().unwrap().clone();
    let at = |p: [f64; 3]| State {
        p,
        v: [0.0; 3],
        r: LEVEL,
        w: [0.0; 3],
        m: [0.0; 4],
    };
    let floor = |td: f64| Contact {
        on_floor: true,
        clamped: true,
        touchdown: td,
    };
    let air = Contact {
        on_floor: false,
        clamped: false,
        touchdown: 0.0,
    };
    let score = |s: &State<f64>, step: u64, c: &Contact, mem: &mut LandingMemory| {
        task.evaluate_landing(&l, s, step, c, mem, &[0.0; 4], &[0.0; 4])
    };
    let end = 1100; // 11 s: after the reference has landed (10 s).
                    // Reached the hover point during the hold (4 s), landed at 0.2 m/s: success.
    let mut mem = LandingMemory::default();
    assert!(!score(&at([0.0, 0.0, 1.05]), 400, &air, &mut mem).success);
    assert!(mem.hover_reached);
    let out = score(&at([0.05, 0.0, 0.0]), 1000 - 5, &floor(0.2), &mut mem);
    assert!(
        !out.success && !out.crashed,
        "the reference has not landed yet"
    );
    let r = l.reference(9.95);
    let e = (0.05f64.powi(2) + r.p[2].powi(2)).sqrt();
    let want = 1.0 - e - 0.05 * r.v[2].abs() - 10.0 * 0.2;
    assert!((out.reward - want).abs() < 1e-9, "{} vs {want}", out.reward);
    assert!(score(&at([0.05, 0.0, 0.0]), end, &floor(0.0), &mut mem).success);
    // Hovering instead of landing fails; so does resting too far from the start.
    assert!(!score(&at([0.0, 0.0, 0.02]), end, &air, &mut mem).success);
    assert!(!score(&at([0.3, 0.0, 0.0]), end, &floor(0.0), &mut mem).success);
    // A touchdown faster than landing_speed fails, whatever comes after.
    let mut hard = LandingMemory {
        hover_reached: true,
        touchdown_max: 0.0,
    };
    score(&at([0.0; 3]), 1000, &floor(0.5), &mut hard);
    assert_eq!(hard.touchdown_max, 0.5);
    assert!(!score(&at([0.0; 3]), end, &floor(0.0), &mut hard).success);
    // Never at the hover point during the hold: no success.
    let mut lazy = LandingMemory::default();
    score(&at([0.0, 0.0, 1.0]), 100, &air, &mut lazy); // climbing, not the hold yet
    assert!(!lazy.hover_reached);
    assert!(!score(&at([0.0; 3]), end, &floor(0.1), &mut lazy).success);
    // Faster than landing_crash_speed: a crash.
    let out = score(
        &at([0.0; 3]),
        900,
        &floor(3.5),
        &mut LandingMemory::default(),
    );
    assert!(out.crashed && !out.success);
    assert!(LandingOptions::KEYS
        .iter()
        .all(|k| EnvConfig::KEYS.contains(k)));
}

#[test]
fn a_flight_without_contact_never_ends_on_the_ground_and_starts_at_rest() {
    let cfg = config();
    let task = Task::new(&cfg.task_config());
    let s = task.sample_start(&mut crate::rng::stream(3, 0), [400.0; 4]);
    assert_eq!((s.p, s.v, s.m), (TAKEOFF_START, [0.0; 3], [0.0; 4]));
    // The ground crash is off: resting on the floor at full length truncates, never
    // terminates.
    let mut c = core(cfg);
    let mut obs = vec![0.0f32; c.obs_dim()];
    c.reset(Some(2), None, &mut obs).unwrap();
    assert_eq!(c.obs_dim(), OBS_DIM_LANDING);
    assert_eq!(obs[28], 0.0);
    assert_eq!(obs[29], 10.0);
    let (terminated, truncated) = run(&mut c, [0.0; 4], 5000);
    assert!(!terminated && truncated);
    assert_eq!(touchdown(&c), 0.0);
}

#[test]
fn bad_options_name_their_key() {
    let d = LandingOptions::default;
    for (opts, key) in [
        (LandingOptions { height: 0.0, ..d() }, "takeoff_height"),
        (
            LandingOptions {
                climb_time: f64::NAN,
                ..d()
            },
            "climb_time",
        ),
        (
            LandingOptions {
                hold_time: -1.0,
                ..d()
            },
            "hold_time",
        ),
        (
            LandingOptions {
                land_time: f64::INFINITY,
                ..d()
            },
            "land_time",
        ),
        (
            LandingOptions {
                landing_speed: 0.0,
                ..d()
            },
            "landing_speed",
        ),
        (
            LandingOptions {
                crash_speed: f64::NAN,
                ..d()
            },
            "landing_crash_speed",
        ),
        (
            LandingOptions {
                radius: -0.1,
                ..d()
            },
            "landing_radius",
        ),
    ] {
        let e = opts.validate().unwrap_err().to_string();
        assert!(e.starts_with(&format!("{key}: expected")), "{e}");
    }
    let inf = LandingOptions {
        crash_speed: f64::INFINITY,
        ..d()
    };
    inf.validate().unwrap();
}

/// A drop from 0.3 m with the motors off, then a thrust above the weight that lifts off:
/// the states after every `k` physics steps and the fastest touchdown of an env at
/// `substeps` k, and of one with a physics step per env step holding each action k times.
fn drop_and_lift(mode: crate::env::config::ActionMode, k: usize) -> (Vec<[f64; 6]>, f32) {
    use crate::env::config::ActionMode;
    let cfg = EnvConfig {
        action_mode: mode,
        control_hz: 500.0 / k as f64,
        substeps: k,
        max_episode_steps: Some(100_000),
        ..config()
    };
    let mut c = core(cfg);
    let mut obs = vec![0.0f32; c.obs_dim()];
    let lifted = crate::env::GivenStart {
        position: Some(&[0.2, -0.1, 0.3]),
        ..Default::default()
    };
    c.reset_from(Some(3), None, &lifted, &mut obs).unwrap();
    let wh = c.config().params.hover_speed() as f32;
    let (off, lift) = match mode {
        ActionMode::Ctbr => ([-1.0, 0.0, 0.0, 0.0], [0.1, 0.0, 0.0, 0.0]),
        _ => ([0.0; 4], [wh * 1.05, -wh * 1.05, wh * 1.05, -wh * 1.05]),
    };
    let mut states = Vec::new();
    for step in 0..(1200 / k) {
        let a = if step * k < 1000 { off } else { lift };
        let (terminated, truncated) = run(&mut c, a, 1);
        assert!(!terminated && !truncated, "ended at step {step}");
        let s = c.state(0);
        states.push([s.p[0], s.p[1], s.p[2], s.v[0], s.v[1], s.v[2]]);
    }
    (states, touchdown(&c))
}

#[test]
fn the_floor_acts_after_every_physics_step_whatever_the_substeps() {
    use crate::env::config::ActionMode;
    for mode in [ActionMode::RadS, ActionMode::Ctbr] {
        let (fine, td_fine) = drop_and_lift(mode, 1);
        for k in [2, 5, 10] {
            let (coarse, td) = drop_and_lift(mode, k);
            let sampled: Vec<_> = fine.iter().skip(k - 1).step_by(k).copied().collect();
            assert_eq!(coarse, sampled, "{mode:?}, {k} substeps");
            assert_eq!(td, td_fine, "{mode:?}, {k} substeps: the touchdown");
        }
        assert!(fine.iter().all(|s| s[2] >= 0.0));
        let (rest, end) = (fine[999][2], fine.last().unwrap()[2]);
        assert!(
            rest == 0.0 && end > 0.02,
            "{mode:?}: rests ({rest}), then lifts off ({end})"
        );
        assert!(
            td_fine > 2.0,
            "the drop's touchdown was measured: {td_fine}"
        );
    }
}
