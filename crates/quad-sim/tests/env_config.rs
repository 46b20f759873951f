//! Bad config values are rejected with a message that names the key.

use quad_sim::env::{
    AutoReset, DomainRandomization, EnvConfig, ObsNoise, StepOut, TaskKind, VecEnvCore,
};

fn rejects(cfg: EnvConfig, key: &str) {
    let e = cfg.validate().expect_err(key).to_string();
    assert!(
        e.starts_with(&format!("{key}:")),
        "expected an error naming {key}, got {e:?}"
    );
    let e = VecEnvCore::new(cfg, 1, AutoReset::NextStep, 1).unwrap_err();
    assert!(e.to_string().starts_with(&format!("{key}:")), "{e}");
}

fn d() -> EnvConfig {
    EnvConfig::default()
}

#[test]
fn bad_values_name_their_key() {
    rejects(
        EnvConfig {
            control_hz: 0.0,
            ..d()
        },
        "control_hz",
    );
    rejects(
        EnvConfig {
            control_hz: f64::NAN,
            ..d()
        },
        "control_hz",
    );
    rejects(
        EnvConfig {
            control_hz: 1.0,
            substeps: 1,
            ..d()
        },
        "control_hz",
    );
    rejects(EnvConfig { substeps: 0, ..d() }, "substeps");
    rejects(
        EnvConfig {
            max_episode_steps: Some(1 << 40),
            ..d()
        },
        "max_episode_steps",
    );
    rejects(
        EnvConfig {
            target: [0.0, f64::INFINITY, 1.0],
            ..d()
        },
        "target[1]",
    );
    rejects(
        EnvConfig {
            init_pos_range: Some(-1.0),
            ..d()
        },
        "init_pos_range",
    );
    rejects(
        EnvConfig {
            init_vel_range: Some(f64::NAN),
            ..d()
        },
        "init_vel_range",
    );
    rejects(
        EnvConfig {
            init_tilt_deg: Some(181.0),
            ..d()
        },
        "init_tilt_deg",
    );
    rejects(
        EnvConfig {
            init_rate_range: Some(-0.1),
            ..d()
        },
        "init_rate_range",
    );
    rejects(
        EnvConfig {
            waypoints: Some(vec![[0.0; 3]]),
            ..d()
        },
        "waypoints",
    );
    let wp = EnvConfig::for_task(TaskKind::Waypoint);
    rejects(
        EnvConfig {
            waypoints: Some(vec![]),
            ..wp.clone()
        },
        "waypoints",
    );
    rejects(
        EnvConfig {
            waypoints: Some(vec![[0.0, f64::NAN, 0.0]]),
            ..wp.clone()
        },
        "waypoints",
    );
    rejects(
        EnvConfig {
            num_waypoints: 0,
            ..wp
        },
        "num_waypoints",
    );
    rejects(
        EnvConfig {
            waypoint_range: -2.0,
            ..d()
        },
        "waypoint_range",
    );
    rejects(
        EnvConfig {
            waypoint_radius: 0.0,
            ..d()
        },
        "waypoint_radius",
    );
    rejects(
        EnvConfig {
            success_radius: -0.1,
            ..d()
        },
        "success_radius",
    );
    let mut r = d();
    r.reward.pos = f64::NAN;
    rejects(r, "reward.pos");
    rejects(
        EnvConfig {
            max_tilt_deg: 0.0,
            ..d()
        },
        "max_tilt_deg",
    );
    rejects(
        EnvConfig {
            max_tilt_deg: 200.0,
            ..d()
        },
        "max_tilt_deg",
    );
    rejects(
        EnvConfig {
            max_distance: 0.0,
            ..d()
        },
        "max_distance",
    );
    rejects(
        EnvConfig {
            domain_randomization: DomainRandomization {
                k2: 1.5,
                ..Default::default()
            },
            ..d()
        },
        "domain_randomization.k2",
    );
    rejects(
        EnvConfig {
            domain_randomization: DomainRandomization {
                mass: 0.9,
                k2: 0.9,
                ..Default::default()
            },
            ..d()
        },
        "domain_randomization",
    );
    rejects(
        EnvConfig {
            motor_time_constant: Some([-0.01; 4]),
            ..d()
        },
        "motor_time_constant",
    );
    rejects(
        EnvConfig {
            wind_speed: [2.0, 1.0],
            ..d()
        },
        "wind_speed",
    );
    rejects(
        EnvConfig {
            wind_speed: [-1.0, -1.0],
            ..d()
        },
        "wind_speed",
    );
    rejects(
        EnvConfig {
            gust_std: -1.0,
            ..d()
        },
        "gust_std",
    );
    rejects(
        EnvConfig {
            gust_tau: 0.0,
            ..d()
        },
        "gust_tau",
    );
    rejects(
        EnvConfig {
            wind_coefficient: f64::INFINITY,
            ..d()
        },
        "wind_coefficient",
    );
    rejects(
        EnvConfig {
            obs_noise: ObsNoise {
                velocity: -0.1,
                ..Default::default()
            },
            ..d()
        },
        "obs_noise.velocity",
    );
    rejects(
        EnvConfig {
            action_delay: 1_000_000,
            ..d()
        },
        "action_delay",
    );
    rejects(
        EnvConfig {
            action_delay: 1,
            action_delay_min: Some(2),
            ..d()
        },
        "action_delay",
    );
    for q in [[-0.1, 0.5], [0.6, 0.5], [0.5, 1.2], [f64::NAN, 1.0]] {
        rejects(
            EnvConfig {
                battery_charge: q,
                ..d()
            },
            "battery_charge",
        );
    }
    rejects(
        EnvConfig {
            domain_randomization: DomainRandomization {
                motor_time_constant: 1.0,
                ..Default::default()
            },
            ..d()
        },
        "domain_randomization.motor_time_constant",
    );
    let mut p = d();
    p.params.k2 = -1.0;
    rejects(p, "k2");
}

#[test]
fn names_parse_and_reject() {
    for (s, t) in [
        ("hover", TaskKind::Hover),
        ("waypoint", TaskKind::Waypoint),
        ("square", TaskKind::Square),
        ("takeoff-forward", TaskKind::TakeoffForward),
    ] {
        assert_eq!(s.parse::<TaskKind>().unwrap(), t);
        assert_eq!(t.name(), s);
    }
    let e = "hoover".parse::<TaskKind>().unwrap_err().to_string();
    assert!(e.starts_with("task:") && e.contains("'hover'"), "{e}");
    assert!("rad_s".parse::<quad_sim::env::ActionMode>().is_ok());
    assert!("deg"
        .parse::<quad_sim::env::ActionMode>()
        .unwrap_err()
        .to_string()
        .starts_with("action_mode:"));
    assert!("same_step".parse::<AutoReset>().is_ok());
    assert!("sometimes"
        .parse::<AutoReset>()
        .unwrap_err()
        .to_string()
        .starts_with("autoreset:"));
    let mut w = quad_sim::env::RewardWeights::default();
    assert!(w.set("pos", 2.0).is_ok() && w.pos == 2.0);
    assert!(w
        .set("position", 2.0)
        .unwrap_err()
        .to_string()
        .starts_with("reward:"));
}

#[test]
fn zero_envs_rejected() {
    let e = VecEnvCore::new(d(), 0, AutoReset::NextStep, 1).unwrap_err();
    assert!(e.to_string().starts_with("num_envs:"), "{e}");
}

#[test]
fn output_buffers_are_checked() {
    let mut core = VecEnvCore::new(d(), 2, AutoReset::NextStep, 1).unwrap();
    let mut obs = vec![0.0; 10];
    let e = core.reset(Some(0), None, &mut obs).unwrap_err();
    assert!(e.to_string().starts_with("obs:"), "{e}");
    let a = [0.0f32; 8];
    let mut obs = vec![0.0; 44];
    let (mut r, mut te, mut tr) = (vec![0.0; 1], vec![false; 2], vec![false; 2]);
    let e = core
        .step(&a, StepOut::new(&mut obs, &mut r, &mut te, &mut tr))
        .unwrap_err();
    assert!(e.to_string().starts_with("reward:"), "{e}");
    assert!(core.params_of(2).is_err());
}
