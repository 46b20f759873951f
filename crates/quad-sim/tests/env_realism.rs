//! Each realism option changes behaviour the way it should: domain randomization, motor
//! lag, wind, gusts, observation noise and action delay.

mod common;

use common::{action, exact_start, Env};
use quad_sim::env::{ActionMode, AutoReset, DomainRandomization, EnvConfig, ObsNoise};

#[test]
fn domain_randomization_draws_params_within_range() {
    let dr = DomainRandomization {
        mass: 0.2,
        inertia: 0.1,
        k1: 0.1,
        k2: 0.05,
        arm_length: 0.05,
        ..Default::default()
    };
    let cfg = EnvConfig {
        domain_randomization: dr,
        ..EnvConfig::default()
    };
    let base = cfg.params.clone();
    let mut env = Env::new(cfg, 64, AutoReset::Disabled, 1);
    env.reset(0);
    let masses: Vec<f64> = (0..64)
        .map(|i| env.core.params_of(i).unwrap().mass)
        .collect();
    for i in 0..64 {
        let p = env.core.params_of(i).unwrap();
        let rel = |x: f64, x0: f64| (x / x0 - 1.0).abs();
        assert!(rel(p.mass, base.mass) <= 0.2);
        assert!(rel(p.inertia[1], base.inertia[1]) <= 0.1);
        assert!(rel(p.k1, base.k1) <= 0.1);
        assert!(rel(p.k2, base.k2) <= 0.05);
        assert!(rel(p.arm_length, base.arm_length) <= 0.05);
        assert_eq!(p.gravity, base.gravity);
        assert_eq!(p.max_motor_speed, base.max_motor_speed);
        // Each instance starts at its own hover speed.
        assert_eq!(env.core.state(i).m, p.hover_speeds());
    }
    let spread = masses.iter().cloned().fold(f64::MIN, f64::max)
        - masses.iter().cloned().fold(f64::MAX, f64::min);
    assert!(
        spread > 0.2,
        "masses should spread over the range: {spread}"
    );
    // A new episode draws new parameters.
    env.reset_mask(&[true; 64]);
    assert_ne!(env.core.params_of(0).unwrap().mass, masses[0]);
    // Normalized hover (0) uses each instance's own hover speed and still hovers.
    let mut env = Env::new(
        exact_start(EnvConfig {
            domain_randomization: dr,
            ..EnvConfig::default()
        }),
        8,
        AutoReset::Disabled,
        1,
    );
    env.reset(3);
    for _ in 0..200 {
        env.step_all([0.0; 4]);
    }
    for i in 0..8 {
        assert!((env.core.state(i).p[2] - 2.0).abs() < 1e-6);
    }
}

#[test]
fn motor_lag_slows_the_response() {
    let speed_after_one_step = |tau: Option<f64>| {
        let mut env = Env::new(
            exact_start(EnvConfig {
                motor_time_constant: tau.map(|t| [t; 4]),
                ..EnvConfig::default()
            }),
            1,
            AutoReset::Disabled,
            1,
        );
        env.reset(0);
        env.step_all([1.0; 4]);
        (env.core.state(0).m[0], env.core.state(0).p[2])
    };
    let (w_fast, z_fast) = speed_after_one_step(None);
    let (w_slow, z_slow) = speed_after_one_step(Some(0.05));
    let p = EnvConfig::default().params;
    assert_eq!(w_fast, p.max_motor_speed);
    assert!(w_slow > p.hover_speed() && w_slow < 0.5 * (p.hover_speed() + p.max_motor_speed));
    assert!(z_slow < z_fast);
}

#[test]
fn wind_pushes_the_quad_downwind() {
    let cfg = exact_start(EnvConfig {
        wind_speed: [3.0, 3.0],
        max_episode_steps: Some(0),
        ..EnvConfig::default()
    });
    let mut env = Env::new(cfg, 4, AutoReset::Disabled, 1);
    env.reset(8);
    let w = env.wind();
    for i in 0..4 {
        let (wx, wy, wz) = (w[3 * i], w[3 * i + 1], w[3 * i + 2]);
        assert!(((wx * wx + wy * wy).sqrt() - 3.0).abs() < 1e-12 && wz == 0.0);
    }
    assert_ne!(w[0], w[3], "directions are drawn per instance");
    for _ in 0..100 {
        env.step_all([0.0; 4]);
    }
    for i in 0..4 {
        let s = env.core.state(i);
        let (dx, dy) = (s.p[0], s.p[1]);
        let along = (dx * w[3 * i] + dy * w[3 * i + 1]) / 3.0;
        let across = (dx * w[3 * i + 1] - dy * w[3 * i]) / 3.0;
        assert!(along > 0.5, "env {i}: moved {along} m downwind");
        assert!(across.abs() < 1e-9 * along.max(1.0) + 1e-9);
        // The force is c M g (v_wind - v): with v = 0 at the start it is 0.05 * 9.81 * 3 N.
        let f = env.core.external_force(i);
        assert!((f[0] * f[0] + f[1] * f[1]).sqrt() < 0.05 * 9.81 * 3.0);
    }
    // No wind configured: no force at all.
    let mut env = Env::new(exact_start(EnvConfig::default()), 1, AutoReset::Disabled, 1);
    env.reset(0);
    env.step_all([0.0; 4]);
    assert_eq!(env.core.external_force(0), [0.0; 3]);
    assert_eq!(env.wind(), vec![0.0; 3]);
}

#[test]
fn gusts_vary_in_time() {
    let cfg = exact_start(EnvConfig {
        gust_std: 1.0,
        gust_tau: 0.2,
        ..EnvConfig::default()
    });
    let mut env = Env::new(cfg, 1, AutoReset::Disabled, 1);
    env.reset(2);
    let mut xs = Vec::new();
    for _ in 0..300 {
        env.step_all([0.0; 4]);
        xs.push(env.wind());
    }
    let mean: f64 = xs.iter().map(|w| w[0]).sum::<f64>() / xs.len() as f64;
    let var: f64 = xs.iter().map(|w| (w[0] - mean).powi(2)).sum::<f64>() / xs.len() as f64;
    assert!(var > 0.2 && var < 3.0, "gust variance {var}");
    assert!(xs.windows(2).all(|p| p[0] != p[1]));
    assert!(xs.iter().any(|w| w[2] != 0.0), "gusts act on every axis");
    let s = env.core.state(0);
    assert!(s.p[0] != 0.0 && s.p[2] != 2.0);
}

#[test]
fn observation_noise_perturbs_only_the_observation() {
    let run = |noise: ObsNoise| {
        let mut env = Env::new(
            EnvConfig {
                obs_noise: noise,
                ..EnvConfig::default()
            },
            3,
            AutoReset::Disabled,
            1,
        );
        env.reset(6);
        let mut obs = Vec::new();
        let mut rew = Vec::new();
        for t in 0..50 {
            env.step(&(0..3).flat_map(|i| action(i, t)).collect::<Vec<_>>());
            obs.extend_from_slice(&env.obs);
            rew.extend_from_slice(&env.reward);
        }
        (
            (0..3).map(|i| env.core.state(i)).collect::<Vec<_>>(),
            obs,
            rew,
        )
    };
    let (s0, o0, r0) = run(ObsNoise::default());
    let noise = ObsNoise {
        position: 0.05,
        velocity: 0.0,
        rotation: 0.0,
        body_rates: 0.1,
    };
    let (s1, o1, r1) = run(noise);
    assert_eq!(s0, s1, "the state must not see the noise");
    assert_eq!(r0, r1, "the reward must not see the noise");
    let d = 22;
    let (mut e_pos, mut e_rate, mut n) = (0.0f64, 0.0f64, 0);
    for k in 0..o0.len() / d {
        let (a, b) = (&o0[k * d..(k + 1) * d], &o1[k * d..(k + 1) * d]);
        assert_eq!(a[3..15], b[3..15], "unnoised fields stay exact");
        assert_eq!(a[18..22], b[18..22]);
        e_pos += (a[0] - b[0]).powi(2) as f64;
        e_rate += (a[16] - b[16]).powi(2) as f64;
        n += 1;
    }
    let (sd_pos, sd_rate) = ((e_pos / n as f64).sqrt(), (e_rate / n as f64).sqrt());
    assert!((sd_pos - 0.05).abs() < 0.015, "position noise {sd_pos}");
    assert!((sd_rate - 0.1).abs() < 0.03, "rate noise {sd_rate}");
}

#[test]
fn action_delay_delays() {
    let commands = |delay: usize| {
        let mut env = Env::new(
            exact_start(EnvConfig {
                action_delay: delay,
                ..EnvConfig::default()
            }),
            1,
            AutoReset::Disabled,
            1,
        );
        env.reset(0);
        let mut out = Vec::new();
        for t in 0..5 {
            env.step_all(if t == 0 { [1.0; 4] } else { [0.0; 4] });
            out.push(env.core.command(0)[0]);
            // The observation reports the action given, not the one applied.
            assert_eq!(env.row(0)[18], if t == 0 { 1.0 } else { 0.0 });
        }
        out
    };
    let p = EnvConfig::default().params;
    let (wh, wm) = (p.hover_speed(), p.max_motor_speed);
    assert_eq!(commands(0), vec![wm, wh, wh, wh, wh]);
    assert_eq!(commands(2), vec![wh, wh, wm, wh, wh]);
}

#[test]
fn a_randomised_airframe_leaves_no_trace_in_the_first_observation() {
    // rad_s mode: the previous-action columns and the delay line start at the nominal
    // airframe's hover speeds, the same for every instance whatever its mass.
    let mode = |action_mode| EnvConfig {
        action_mode,
        action_delay: 2,
        domain_randomization: DomainRandomization {
            mass: 0.2,
            ..DomainRandomization::default()
        },
        ..EnvConfig::default()
    };
    let n = 16;
    let nominal = EnvConfig::default().params;
    let (wh, wm) = (nominal.hover_speed(), nominal.max_motor_speed);
    let mut env = Env::new(mode(ActionMode::RadS), n, AutoReset::NextStep, 1);
    env.reset(3);
    let own: Vec<f64> = (0..n)
        .map(|i| env.core.params_of(i).unwrap().hover_speed())
        .collect();
    assert!(
        own.iter().all(|&w| w != wh),
        "the airframes differ from the nominal"
    );
    let want = nominal.hover_speeds().map(|w| (w / wm) as f32);
    for i in 0..n {
        assert_eq!(env.row(i)[18..22], want, "instance {i}");
    }
    let sent = env.core.hover_action().map(|w| 1.5 * w);
    for _ in 0..2 {
        env.step_all(sent);
        for i in 0..n {
            assert_eq!(env.core.command(i), nominal.hover_speeds(), "instance {i}");
            // The columns hold the command sent, not the one in effect.
            assert_eq!(env.row(i)[18..22], sent.map(|w| (w as f64 / wm) as f32));
        }
    }
    // Normalized mode: the hover action 0 maps to each airframe's own hover speeds, and the
    // delay line holds those.
    let mut env = Env::new(mode(ActionMode::Normalized), n, AutoReset::NextStep, 1);
    env.reset(3);
    assert!(env.obs.chunks(22).all(|row| row[18..22] == [0.0; 4]));
    env.step_all([0.5; 4]);
    for (i, &w) in own.iter().enumerate() {
        assert_eq!(env.core.command(i)[0], w, "instance {i}");
    }
}

/// The delay each instance's first episode gives its first step's command, found as the step
/// at which a one-step full-throttle pulse reaches the motors.
fn delays(cfg: EnvConfig, n: usize, seed: u64) -> Vec<usize> {
    let mut env = Env::new(exact_start(cfg), n, AutoReset::Disabled, 1);
    env.reset(seed);
    let wm = EnvConfig::default().params.max_motor_speed;
    let mut found = vec![usize::MAX; n];
    for t in 0..8 {
        env.step_all(if t == 0 { [1.0; 4] } else { [0.0; 4] });
        for (i, f) in found.iter_mut().enumerate() {
            if env.core.command(i)[0] == wm {
                *f = t;
            }
        }
    }
    found
}

#[test]
fn an_action_delay_range_draws_each_episodes_delay() {
    let ranged = |lo| EnvConfig {
        action_delay: 3,
        action_delay_min: Some(lo),
        ..EnvConfig::default()
    };
    let d = delays(ranged(0), 64, 7);
    assert!(d.iter().all(|&x| x <= 3), "{d:?}");
    for k in 0..=3 {
        assert!(d.contains(&k), "delay {k} drawn: {d:?}");
    }
    // Each instance's draw is its own: the same whatever the batch size.
    assert_eq!(delays(ranged(0), 8, 7), d[..8]);
    assert_eq!(delays(ranged(0), 64, 7), d);
    // A one-value range is that fixed delay, and draws nothing.
    let fixed = EnvConfig {
        action_delay: 2,
        ..EnvConfig::default()
    };
    assert_eq!(delays(ranged(3), 16, 7), vec![3; 16]);
    assert_eq!(
        delays(
            EnvConfig {
                action_delay_min: Some(2),
                ..fixed.clone()
            },
            16,
            7
        ),
        delays(fixed, 16, 7)
    );
}

#[test]
fn a_battery_charge_range_sets_each_episodes_starting_charge() {
    let cfg = EnvConfig {
        params: quad_sim::QuadParams::preset("crazyflie_full").unwrap(),
        battery_charge: [0.4, 0.9],
        ..EnvConfig::default()
    };
    let mut env = Env::new(cfg.clone(), 32, AutoReset::Disabled, 1);
    env.reset(1);
    let q: Vec<f64> = (0..32).map(|i| env.core.battery_charge(i)).collect();
    assert!(q.iter().all(|&x| (0.4..0.9).contains(&x)), "{q:?}");
    assert!(q.iter().any(|&x| x < 0.5) && q.iter().any(|&x| x > 0.8));
    // A fixed charge, and the default full one.
    let mut fixed = Env::new(
        EnvConfig {
            battery_charge: [0.25, 0.25],
            ..cfg
        },
        4,
        AutoReset::Disabled,
        1,
    );
    fixed.reset(1);
    assert!((0..4).all(|i| fixed.core.battery_charge(i) == 0.25));
    let mut full = Env::new(EnvConfig::default(), 4, AutoReset::Disabled, 1);
    full.reset(1);
    assert!((0..4).all(|i| full.core.battery_charge(i) == 1.0));
}

#[test]
fn motor_lag_randomisation_draws_each_motors_time_constant() {
    let cfg = EnvConfig {
        motor_time_constant: Some([0.04; 4]),
        domain_randomization: DomainRandomization {
            motor_time_constant: 0.5,
            ..DomainRandomization::default()
        },
        ..EnvConfig::default()
    };
    let mut env = Env::new(cfg, 32, AutoReset::Disabled, 1);
    env.reset(2);
    let taus: Vec<[f64; 4]> = (0..32)
        .map(|i| env.core.params_of(i).unwrap().motor_time_constant)
        .collect();
    let all: Vec<f64> = taus.iter().flatten().copied().collect();
    assert!(all.iter().all(|&t| (0.02..0.06).contains(&t)), "{all:?}");
    assert!(all.iter().any(|&t| t < 0.025) && all.iter().any(|&t| t > 0.055));
    assert!(taus.iter().all(|t| t[0] != t[1]), "per motor");
}
