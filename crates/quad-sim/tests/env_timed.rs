//! The options that act during an episode: sensor latency (`obs_delay`), wind that changes
//! with episode time (`wind_schedule`, `gust_bursts`) and the external-force hook, each
//! against its closed form, and each deterministic at any batch size and thread count.

mod common;

use common::{action, exact_start, Env};
use quad_sim::env::{AutoReset, EnvConfig, GustBurst, ObsNoise, TaskKind, VecEnvCore, WindKnot};

/// The observation columns the policy knows without a sensor (the previous action).
const KNOWN: std::ops::Range<usize> = 18..22;

fn knot(time: f64, wx: f64) -> WindKnot {
    WindKnot {
        time,
        wind: [wx, 0.0, 0.0],
    }
}

/// Observation rows of instance 0 over `steps` steps of the same actions, the reset's first.
fn stream(cfg: EnvConfig, steps: usize, n: usize) -> (Vec<Vec<f32>>, Vec<u64>) {
    let mut env = Env::new(cfg, n, AutoReset::Disabled, 1);
    env.reset(7);
    let mut rows = vec![env.row(0).to_vec()];
    let mut rest = Vec::new();
    for t in 0..steps {
        let a: Vec<f32> = (0..n).flat_map(|i| action(i, t)).collect();
        env.step(&a);
        rows.push(env.row(0).to_vec());
        rest.extend(env.reward.iter().map(|r| r.to_bits()));
        rest.extend((0..n).flat_map(|i| env.core.state(i).p.map(f64::to_bits)));
    }
    (rows, rest)
}

#[test]
fn obs_delay_shifts_the_measured_stream_by_k_steps_noise_included() {
    for task in [TaskKind::Hover, TaskKind::Waypoint] {
        let cfg = EnvConfig {
            obs_noise: ObsNoise::uniform(0.02),
            max_episode_steps: Some(0),
            ..EnvConfig::for_task(task)
        };
        let (now, physics) = stream(cfg.clone(), 60, 3);
        for k in [1, 4] {
            let (late, physics_late) = stream(
                EnvConfig {
                    obs_delay: k,
                    ..cfg.clone()
                },
                60,
                3,
            );
            assert!(
                physics == physics_late,
                "latency must not change the flight"
            );
            for (t, row) in late.iter().enumerate() {
                // The episode's first observation until k steps have passed.
                let seen = &now[t.saturating_sub(k)];
                for c in 0..row.len() {
                    let want = if KNOWN.contains(&c) {
                        now[t][c]
                    } else {
                        seen[c]
                    };
                    assert_eq!(row[c].to_bits(), want.to_bits(), "{task} k={k} t={t} c={c}");
                }
            }
        }
    }
}

#[test]
fn obs_delay_restarts_with_each_episode() {
    let cfg = EnvConfig {
        obs_delay: 3,
        max_episode_steps: Some(5),
        ..EnvConfig::default()
    };
    for mode in [AutoReset::SameStep, AutoReset::NextStep] {
        let mut env = Env::new(cfg.clone(), 2, mode, 1);
        env.reset(1);
        let mut first = env.row(0).to_vec();
        let mut since = 0;
        for t in 0..20 {
            env.step_all([0.2, -0.1, 0.0, 0.1]);
            let episode_start = (mode == AutoReset::SameStep && env.truncated[0])
                || (mode == AutoReset::NextStep && env.core.info().reset[0]);
            if episode_start {
                first = env.row(0).to_vec();
                since = 0;
                continue;
            }
            since += 1;
            let row = env.row(0);
            let shows_start = row[..18] == first[..18];
            assert_eq!(shows_start, since <= 3, "{mode:?} t={t}: {since} steps in");
        }
    }
}

/// The wind force on instance 0 of a core flying `cfg` from an exact hover, recovered as
/// the wind velocity `F / (c M g) + v` per step (x component), with the step's start time.
fn wind_seen(cfg: EnvConfig, steps: usize) -> Vec<(f64, f64)> {
    let cfg = exact_start(EnvConfig {
        max_episode_steps: Some(0),
        max_distance: f64::INFINITY,
        ..cfg
    });
    let (c, hz) = (cfg.wind_coefficient, cfg.control_hz);
    let mut env = Env::new(cfg, 1, AutoReset::Disabled, 1);
    env.reset(0);
    let weight = {
        let p = env.core.params_of(0).unwrap();
        p.mass * p.gravity
    };
    (0..steps)
        .map(|s| {
            let v = env.core.state(0).v[0];
            env.step_all([0.0; 4]);
            let f = env.core.external_force(0)[0];
            (s as f64 / hz, f / (c * weight) + v)
        })
        .collect()
}

#[test]
fn a_wind_step_acts_from_its_time_on() {
    let cfg = EnvConfig {
        wind_schedule: vec![knot(2.0, 0.0), knot(2.0, 4.0)],
        ..EnvConfig::default()
    };
    for (t, w) in wind_seen(cfg, 300) {
        let want = if t < 2.0 { 0.0 } else { 4.0 };
        assert!((w - want).abs() < 1e-9, "t={t}: wind {w}");
    }
}

#[test]
fn a_wind_ramp_is_linear_in_time_and_adds_to_the_constant_wind() {
    let ramp = vec![knot(1.0, 0.0), knot(3.0, 4.0)];
    let cfg = EnvConfig {
        wind_schedule: ramp.clone(),
        ..EnvConfig::default()
    };
    for (t, w) in wind_seen(cfg, 400) {
        let want = (2.0 * (t - 1.0)).clamp(0.0, 4.0);
        assert!((w - want).abs() < 1e-9, "t={t}: wind {w}, want {want}");
    }
    // On top of a constant wind of 1.5 m/s (direction drawn per episode).
    let cfg = exact_start(EnvConfig {
        wind_speed: [1.5, 1.5],
        wind_schedule: ramp,
        ..EnvConfig::default()
    });
    let mut env = Env::new(cfg, 4, AutoReset::Disabled, 1);
    env.reset(3);
    let mean = env.wind();
    for _ in 0..250 {
        env.step_all([0.0; 4]);
    }
    // The wind of the last step (its start at 2.49 s): the mean plus 2 (2.49 - 1) m/s in x.
    let now = env.wind();
    for i in 0..4 {
        assert!((now[3 * i] - mean[3 * i] - 2.98).abs() < 1e-12);
        assert_eq!(now[3 * i + 1], mean[3 * i + 1]);
    }
}

#[test]
fn a_gust_burst_shakes_only_while_it_lasts() {
    let burst = GustBurst {
        start: 1.0,
        duration: 1.0,
        std: 1.5,
    };
    let cfg = EnvConfig {
        gust_bursts: vec![burst],
        ..EnvConfig::default()
    };
    let seen = wind_seen(cfg, 500);
    let spread = |lo: f64, hi: f64| {
        seen.iter()
            .filter(|(t, _)| (lo..hi).contains(t))
            .map(|(_, w)| w.abs())
            .fold(0.0, f64::max)
    };
    assert!(spread(0.0, 1.0) < 1e-9, "calm before the burst");
    assert!(spread(1.2, 2.0) > 0.5, "gusts during the burst");
    assert!(
        spread(4.0, 5.0) < 0.05 * spread(1.2, 2.0),
        "decayed after it"
    );
}

#[test]
fn a_constant_external_force_accelerates_a_hover_by_f_over_m() {
    for integrator in [quad_sim::Integrator::Euler, quad_sim::Integrator::Rk4] {
        let cfg = exact_start(EnvConfig {
            integrator,
            ..EnvConfig::default()
        });
        let dt = cfg.control_dt();
        let mut env = Env::new(cfg, 2, AutoReset::Disabled, 1);
        env.reset(0);
        let m = env.core.params_of(0).unwrap().mass;
        let p0 = env.core.state(1).p;
        let f = [0.3, -0.2, 0.1];
        env.core
            .set_external_force(&[0.0, 0.0, 0.0, f[0], f[1], f[2]])
            .unwrap();
        env.step_all([0.0; 4]);
        let (s0, s1) = (env.core.state(0), env.core.state(1));
        for c in 0..3 {
            let a = f[c] / m;
            // Thrust balances weight at hover, so the force alone accelerates: v = a T,
            // p = a T^2 / 2 (the hover without force moves only by rounding).
            assert!(
                (s1.v[c] - s0.v[c] - a * dt).abs() < 1e-12,
                "{integrator} v[{c}]"
            );
            let dp = s1.p[c] - p0[c] - (s0.p[c] - p0[c]);
            assert!(
                (dp - 0.5 * a * dt * dt).abs() < 1e-12,
                "{integrator} p[{c}]"
            );
        }
        assert_eq!(env.core.external_force(1), f);
        // Held through resets, and added to the wind force.
        env.reset(1);
        env.step_all([0.0; 4]);
        assert_eq!(env.core.external_force(1), f);
    }
    let cfg = exact_start(EnvConfig {
        wind_speed: [2.0, 2.0],
        ..EnvConfig::default()
    });
    let mut env = Env::new(cfg.clone(), 1, AutoReset::Disabled, 1);
    let mut calm = Env::new(cfg, 1, AutoReset::Disabled, 1);
    env.reset(5);
    calm.reset(5);
    env.core.set_external_force(&[1.0, 2.0, 3.0]).unwrap();
    env.step_all([0.0; 4]);
    calm.step_all([0.0; 4]);
    let (a, b) = (env.core.external_force(0), calm.core.external_force(0));
    for (c, e) in [1.0, 2.0, 3.0].iter().enumerate() {
        assert!((a[c] - e - b[c]).abs() < 1e-12, "{a:?} = {b:?} + (1, 2, 3)");
    }
}

/// Everything random and every new option on, short episodes, a force per instance.
fn timed(task: TaskKind) -> EnvConfig {
    EnvConfig {
        max_episode_steps: Some(37),
        wind_speed: [0.5, 2.0],
        gust_std: 0.3,
        wind_schedule: vec![knot(0.1, 0.0), knot(0.2, 3.0), knot(0.3, -1.0)],
        gust_bursts: vec![GustBurst {
            start: 0.05,
            duration: 0.1,
            std: 0.7,
        }],
        obs_noise: ObsNoise::uniform(0.01),
        action_delay: 1,
        obs_delay: 2,
        ..EnvConfig::for_task(task)
    }
}

fn force_of(i: usize) -> [f64; 3] {
    [0.1 * (i % 5) as f64, -0.05 * (i % 3) as f64, 0.2]
}

#[test]
fn the_new_options_are_bitwise_independent_of_batch_size_and_threads() {
    let (n, steps, seed) = (300, 90, 77);
    for (mode, task, threads) in [
        (AutoReset::NextStep, TaskKind::Hover, 2),
        (AutoReset::SameStep, TaskKind::Waypoint, 3),
    ] {
        let mut big = Env::new(timed(task), n, mode, threads);
        big.reset(seed);
        let forces: Vec<f64> = (0..n).flat_map(force_of).collect();
        big.core.set_external_force(&forces).unwrap();
        let d = big.core.obs_dim();
        let mut singles: Vec<Env> = (0..n)
            .map(|i| {
                let mut e = Env::new(timed(task), 1, mode, 1);
                e.reset(seed + i as u64);
                e.core.set_external_force(&force_of(i)).unwrap();
                e
            })
            .collect();
        for t in 0..steps {
            let a: Vec<f32> = (0..n).flat_map(|i| action(i, t)).collect();
            big.step(&a);
            let (fin, wind) = (big.final_obs(), big.wind());
            for (i, s) in singles.iter_mut().enumerate() {
                s.step(&action(i, t));
                let bits = |x: &[f32]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(big.row(i)), bits(s.row(0)), "{mode:?} env {i} t {t}");
                assert_eq!(bits(&fin[i * d..(i + 1) * d]), bits(&s.final_obs()));
                assert_eq!(big.reward[i].to_bits(), s.reward[0].to_bits());
                assert_eq!(big.core.state(i), s.core.state(0));
                assert_eq!(&wind[3 * i..3 * i + 3], &s.wind()[..]);
            }
        }
    }
    // One core, any thread count, on the scalar path and on the block path (hover without
    // noise or latency).
    let trace = |cfg: &EnvConfig, threads: usize| {
        let mut e = Env::new(cfg.clone(), 700, AutoReset::NextStep, threads);
        e.reset(9);
        let forces: Vec<f64> = (0..700).flat_map(force_of).collect();
        e.core.set_external_force(&forces).unwrap();
        let mut out = Vec::new();
        for t in 0..40 {
            let a: Vec<f32> = (0..700).flat_map(|i| action(i, t)).collect();
            e.step(&a);
            out.extend(e.obs.iter().map(|x| x.to_bits()));
        }
        out
    };
    for cfg in [timed(TaskKind::Hover), EnvConfig::default()] {
        assert!(trace(&cfg, 1) == trace(&cfg, 4));
    }
}

#[test]
fn bad_values_name_their_key() {
    let bad = [
        (
            EnvConfig {
                wind_schedule: vec![knot(1.0, 0.0), knot(0.5, 1.0)],
                ..EnvConfig::default()
            },
            "wind_schedule",
        ),
        (
            EnvConfig {
                gust_bursts: vec![GustBurst {
                    start: -1.0,
                    duration: 1.0,
                    std: 1.0,
                }],
                ..EnvConfig::default()
            },
            "gust_bursts",
        ),
        (
            EnvConfig {
                obs_delay: 10_001,
                ..EnvConfig::default()
            },
            "obs_delay",
        ),
    ];
    for (cfg, key) in bad {
        let e = cfg.validate().unwrap_err().to_string();
        assert!(e.starts_with(key), "{e}");
    }
    let cfg = EnvConfig {
        obs_delay: 1 << 20,
        ..EnvConfig::default()
    };
    assert!(cfg.check_size(1 << 10).is_err());
    assert!(
        VecEnvCore::new(EnvConfig::default(), 2, AutoReset::NextStep, 1)
            .unwrap()
            .set_external_force(&[1.0; 5])
            .is_err()
    );
}
