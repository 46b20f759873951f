//! Tests of the track task's references and scoring.

use super::*;
use crate::env::config::EnvConfig;
use crate::env::task::{Task, TaskKind};
use crate::env::{AutoReset, StepOut, VecEnvCore};

const ALL: [Trajectory; 3] = [
    Trajectory::Lemniscate,
    Trajectory::Circle,
    Trajectory::TakeoffForward,
];

fn track(trajectory: Trajectory, period: f64, size: f64) -> Track {
    let opts = TrackOptions {
        trajectory,
        period,
        size,
        ..TrackOptions::default()
    };
    Track::new(&opts, [0.3, -0.2, 2.0], 100.0)
}

/// Composite Simpson's rule of `f` over `[a, b]` in `n` (even) intervals.
fn simpson(f: &dyn Fn(f64) -> [f64; 3], a: f64, b: f64, n: usize) -> [f64; 3] {
    let h = (b - a) / n as f64;
    let mut s = [0.0; 3];
    for i in 0..=n {
        let w = if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        let y = f(a + i as f64 * h);
        for c in 0..3 {
            s[c] += w * y[c];
        }
    }
    s.map(|x| x * h / 3.0)
}

#[test]
fn position_is_the_integral_of_velocity_and_velocity_of_acceleration() {
    for tr in ALL.map(|k| track(k, 6.0, 1.3)) {
        let t0 = 0.0;
        // Simpson's rule piece by piece: take-off-forward's jerk jumps between its legs.
        let breaks = [tr.legs[0], tr.period];
        let integral = |f: &dyn Fn(f64) -> [f64; 3], t1: f64| {
            let mut cuts = vec![t0];
            cuts.extend(breaks.iter().filter(|&&b| b > t0 && b < t1));
            cuts.push(t1);
            cuts.windows(2).fold([0.0; 3], |acc, w| {
                let d = simpson(f, w[0], w[1], 2000);
                std::array::from_fn(|c| acc[c] + d[c])
            })
        };
        for t1 in [0.37, 1.9, 2.0, 3.3, 5.99, 7.5] {
            let dp = integral(&|t| tr.reference(t).v, t1);
            let dv = integral(&|t| tr.reference(t).a, t1);
            let (r0, r1) = (tr.reference(t0), tr.reference(t1));
            for c in 0..3 {
                let ep = (r1.p[c] - r0.p[c] - dp[c]).abs();
                let ev = (r1.v[c] - r0.v[c] - dv[c]).abs();
                assert!(ep < 1e-9, "{:?} t {t1} axis {c}: {ep}", tr.trajectory);
                assert!(ev < 1e-8, "{:?} t {t1} axis {c}: {ev}", tr.trajectory);
            }
        }
    }
}

#[test]
fn references_match_their_closed_forms() {
    let (cx, cy, cz) = (0.3, -0.2, 2.0);
    let (a, period) = (1.3, 6.0);
    let w = 2.0 * PI / period;
    for t in [0.0, 0.75, 1.5, 2.25, 4.1] {
        let th = w * t;
        let l = track(Trajectory::Lemniscate, period, a).reference(t);
        let want = [cx + a * th.sin(), cy + a * th.sin() * th.cos(), cz];
        let c = track(Trajectory::Circle, period, a).reference(t);
        let want_c = [cx + a * th.cos(), cy + a * th.sin(), cz];
        for k in 0..3 {
            assert!((l.p[k] - want[k]).abs() < 1e-14, "lemniscate t {t}");
            assert!((c.p[k] - want_c[k]).abs() < 1e-14, "circle t {t}");
        }
    }
    // A quarter lap of the circle: a quarter turn about the centre.
    let c = track(Trajectory::Circle, period, a).reference(period / 4.0);
    assert!((c.p[0] - cx).abs() < 1e-14 && (c.p[1] - (cy + a)).abs() < 1e-14);
    // The figure-8 crosses its centre every half lap, alternately heading +x and -x.
    let tr = track(Trajectory::Lemniscate, period, a);
    let half = tr.reference(period / 2.0);
    assert!((half.p[0] - cx).abs() < 1e-14 && (half.p[1] - cy).abs() < 1e-14);
    assert!(half.v[0] < 0.0 && tr.reference(0.0).v[0] > 0.0);
    // Take-off-forward: halfway up at a sixth of the period (its climb takes a third).
    let tf = track(Trajectory::TakeoffForward, period, a);
    let mid = tf.reference(period / 6.0);
    assert!((mid.p[2] - 0.5 * a).abs() < 1e-14 && mid.p[0] == 0.0);
    let mid = tf.reference(period / 3.0 + period / 3.0);
    assert!((mid.p[0] - a).abs() < 1e-14 && (mid.p[2] - a).abs() < 1e-14);
}

#[test]
fn takeoff_forward_starts_and_ends_at_rest_at_its_waypoints() {
    for a in [1.0, 0.5] {
        let tr = track(Trajectory::TakeoffForward, 9.0, a);
        let start = tr.reference(0.0);
        assert_eq!(start.p, TAKEOFF_START);
        assert_eq!((start.v, start.a), ([0.0; 3], [0.0; 3]));
        // At rest at the first waypoint, between the legs.
        let mid = tr.reference(3.0);
        for c in 0..3 {
            assert!((mid.p[c] - a * TAKEOFF_WAYPOINTS[0][c]).abs() < 1e-14);
            assert!(mid.v[c].abs() < 1e-14);
        }
        for t in [9.0, 9.5, 100.0] {
            let end = tr.reference(t);
            for c in 0..3 {
                assert!((end.p[c] - a * TAKEOFF_WAYPOINTS[1][c]).abs() < 1e-14);
            }
            assert_eq!((end.v, end.a), ([0.0; 3], [0.0; 3]));
        }
        // Velocity is continuous: no jump across the legs' junction or the end.
        for t in [3.0, 9.0] {
            let (b, c) = (tr.reference(t - 1e-9), tr.reference(t + 1e-9));
            assert!((0..3).all(|k| (b.v[k] - c.v[k]).abs() < 1e-6));
        }
    }
}

#[test]
fn the_observed_reference_is_exact_in_episode_time() {
    for (kind, hz) in [
        (Trajectory::Circle, 100.0),
        (Trajectory::Lemniscate, 30.0),
        (Trajectory::TakeoffForward, 50.0),
    ] {
        let opts = TrackOptions {
            trajectory: kind,
            period: 4.0,
            lookahead: vec![0.0, 0.25, 1.0],
            ..TrackOptions::default()
        };
        let cfg = EnvConfig {
            task: TaskKind::Track,
            control_hz: hz,
            track: opts.clone(),
            ..EnvConfig::default()
        };
        let tr = Track::new(&opts, cfg.target, hz);
        let mut core = VecEnvCore::new(cfg, 3, AutoReset::Disabled, 1).unwrap();
        let d = core.obs_dim();
        assert_eq!(d, 25 + 18);
        let mut obs = vec![0.0f32; 3 * d];
        core.reset(Some(4), None, &mut obs).unwrap();
        let (mut rew, mut term, mut trunc) = (vec![0.0; 3], vec![false; 3], vec![false; 3]);
        let actions = vec![0.01f32; 12];
        for k in 0..=120u64 {
            if k > 0 {
                core.step(
                    &actions,
                    StepOut::new(&mut obs, &mut rew, &mut term, &mut trunc),
                )
                .unwrap();
            }
            let t = k as f64 / hz;
            for i in 0..3 {
                let s = core.state(i);
                let row = &obs[i * d..(i + 1) * d];
                let now = tr.reference(t);
                let close =
                    |x: f32, want: f64| (x as f64 - want).abs() <= 1e-6 * (1.0 + want.abs());
                for c in 0..3 {
                    assert!(close(row[c], s.p[c] - now.p[c]), "{kind} step {k}");
                    assert!(close(row[22 + c], now.v[c]), "{kind} step {k}");
                    for (j, tau) in [0.0, 0.25, 1.0].into_iter().enumerate() {
                        let r = tr.reference(t + tau);
                        let col = 25 + 6 * j;
                        assert!(close(row[col + c], r.p[c] - s.p[c]), "{kind} step {k}");
                        assert!(close(row[col + 3 + c], r.v[c]), "{kind} step {k}");
                    }
                }
            }
        }
    }
}

#[test]
fn success_is_an_rms_error_so_far_within_the_threshold() {
    let cfg = EnvConfig {
        task: TaskKind::Track,
        ..EnvConfig::default()
    };
    let task = Task::new(&cfg.task_config());
    let tr = task.track().unwrap();
    let state_at = |k: u64, off: f64| {
        let r = tr.reference(tr.time(k));
        State {
            p: [r.p[0] + off, r.p[1], r.p[2]],
            v: r.v,
            r: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
            w: [0.0; 3],
            m: [0.0; 4],
        }
    };
    let (mut reached, mut err2) = (0, 0.0f32);
    let score = |k, off, err2: &mut f32, reached: &mut usize| {
        task.evaluate(
            &state_at(k, off),
            &[[0.0; 3]],
            reached,
            k,
            err2,
            &[0.0; 4],
            &[0.0; 4],
        )
    };
    // Three steps 0.05 m off, then one 0.2 m off: RMS sqrt((3 * 0.0025 + 0.04) / 4) =
    // 0.109 m, beyond the default 0.1 m; a fifth step on the reference brings it back
    // under (0.0975 m).
    for (k, off, success) in [
        (1, 0.05, true),
        (2, 0.05, true),
        (3, 0.05, true),
        (4, 0.2, false),
        (5, 0.0, true),
    ] {
        let out = score(k, off, &mut err2, &mut reached);
        assert_eq!(out.success, success, "step {k}");
        assert!(!out.crashed);
        // Reward: alive minus the position term only (no velocity error, rates, action).
        assert!((out.reward - (1.0 - off)).abs() < 1e-12, "step {k}");
    }
    assert!((err2 as f64 - (3.0 * 0.0025 + 0.04)).abs() < 1e-6);
    assert_eq!(reached, 0);
    assert!(TrackOptions::KEYS
        .iter()
        .all(|k| EnvConfig::KEYS.contains(k)));
}

#[test]
fn bad_options_name_their_key() {
    let bad = [
        (
            TrackOptions {
                period: 0.0,
                ..TrackOptions::default()
            },
            "trajectory_period",
        ),
        (
            TrackOptions {
                size: f64::NAN,
                ..TrackOptions::default()
            },
            "trajectory_size",
        ),
        (
            TrackOptions {
                success_rms: -0.1,
                ..TrackOptions::default()
            },
            "track_success_rms",
        ),
        (
            TrackOptions {
                lookahead: vec![0.1, -0.2],
                ..TrackOptions::default()
            },
            "lookahead",
        ),
        (
            TrackOptions {
                lookahead: vec![0.1; 17],
                ..TrackOptions::default()
            },
            "lookahead",
        ),
    ];
    for (opts, key) in bad {
        let e = opts.validate().unwrap_err().to_string();
        assert!(e.starts_with(&format!("{key}: expected")), "{e}");
    }
    TrackOptions::default().validate().unwrap();
    let e = "figure8".parse::<Trajectory>().unwrap_err().to_string();
    assert!(e.contains("trajectory") && e.contains("lemniscate"), "{e}");
}
