//! Inputs at and beyond the limits: sizes that overflow or cannot be allocated, settings whose
//! product with `num_envs` is too large, seeds that would wrap, airframes that cannot hover,
//! repeated env ids and a raw batch driven until it diverges. Each must be an error naming
//! its argument (never a panic or an abort), and nothing may change on an error.

use quad_sim::env::{AutoReset, EnvConfig, TaskKind, VecEnvCore};
use quad_sim::{Integrator, Model, QuadBatch, QuadParams, Quantity, SimError};

fn batch(n: usize) -> quad_sim::Result<QuadBatch> {
    QuadBatch::new(
        &QuadParams::generic(),
        n,
        0.002,
        Model::Rigid,
        Integrator::Euler,
        1,
    )
}

#[test]
fn a_batch_too_large_for_the_address_space_names_n() {
    for n in [1usize << 62, usize::MAX] {
        let e = batch(n).unwrap_err();
        assert!(matches!(e, SimError::InvalidValue { arg: "n", .. }), "{e}");
        assert!(e.to_string().contains("fit in the address space"), "{e}");
    }
}

#[test]
fn a_batch_that_cannot_be_allocated_is_an_error_with_the_bytes_needed() {
    // 2^42 quadcopters: about 1e15 bytes, beyond any address space in use.
    let e = batch(1 << 42).unwrap_err();
    match &e {
        SimError::OutOfMemory {
            arg: "n", bytes, ..
        } => {
            assert_eq!(*bytes, (1u128 << 42) * 240)
        }
        _ => panic!("{e}"),
    }
    let msg = e.to_string();
    assert!(
        msg.starts_with("n: expected a size that fits in memory, got 4398046511104 quadcopters")
            && msg.contains("1055531162664960 bytes (1055.5 TB)")
            && msg.ends_with("use a smaller n"),
        "{msg}"
    );
}

#[test]
fn a_core_too_large_is_an_error_naming_num_envs() {
    for n in [1usize << 42, usize::MAX / 2] {
        let e = VecEnvCore::new(EnvConfig::default(), n, AutoReset::NextStep, 1).unwrap_err();
        match e {
            SimError::OutOfMemory {
                arg: "num_envs", ..
            }
            | SimError::InvalidValue {
                arg: "num_envs", ..
            } => {}
            e => panic!("{e}"),
        }
    }
}

#[test]
fn delay_and_waypoints_times_num_envs_are_bounded() {
    let delay = EnvConfig {
        action_delay: 10_000,
        ..EnvConfig::default()
    };
    let e = VecEnvCore::new(delay.clone(), 100_000, AutoReset::NextStep, 1).unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.starts_with("num_envs: expected num_envs * action_delay <= 134217728")
            && msg.contains("action_delay = 10000 allows num_envs <= 13421"),
        "{msg}"
    );
    delay.check_size(13_421).unwrap();
    let drawn = EnvConfig {
        num_waypoints: 10_000,
        ..EnvConfig::for_task(TaskKind::Waypoint)
    };
    let e = drawn.check_size(100_000).unwrap_err().to_string();
    assert!(e.contains("num_envs * num_waypoints"), "{e}");
    // A fixed list is stored once, not per instance.
    let fixed = EnvConfig {
        num_waypoints: 10_000,
        ..EnvConfig::for_task(TaskKind::Square)
    };
    fixed.check_size(100_000).unwrap();
}

#[test]
fn a_seed_whose_last_instance_would_wrap_is_rejected() {
    let mut core = VecEnvCore::new(EnvConfig::default(), 2, AutoReset::NextStep, 1).unwrap();
    let mut obs = vec![0.0f32; 2 * core.obs_dim()];
    let before = core.state(1);
    let e = core
        .reset(Some(u64::MAX), None, &mut obs)
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("seed: expected an int in 0..=18446744073709551614"),
        "{e}"
    );
    assert_eq!(core.state(1), before, "nothing changes on the error");
    core.reset(Some(u64::MAX - 1), None, &mut obs).unwrap();
    VecEnvCore::check_seed(u64::MAX, 1).unwrap();
}

#[test]
fn an_airframe_that_cannot_hover_is_rejected_by_its_own_message() {
    let heavy = EnvConfig {
        params: QuadParams {
            mass: 100.0,
            ..QuadParams::generic()
        },
        ..EnvConfig::default()
    };
    let e = heavy.validate().unwrap_err().to_string();
    assert!(
        e.starts_with("params: expected an airframe that can hover"),
        "{e}"
    );
    let randomized = EnvConfig {
        domain_randomization: quad_sim::env::DomainRandomization::uniform(0.01),
        ..heavy
    };
    let e = randomized.validate().unwrap_err().to_string();
    assert!(
        e.starts_with("params:"),
        "the nominal airframe is at fault, not the ranges: {e}"
    );
    let wide = EnvConfig {
        domain_randomization: quad_sim::env::DomainRandomization::uniform(0.6),
        ..EnvConfig::default()
    };
    let e = wide.validate().unwrap_err().to_string();
    assert!(
        e.starts_with("domain_randomization:") && e.contains("nominal airframe 2.936"),
        "{e}"
    );
    assert!(batch_with(&randomized.params).is_err());
}

fn batch_with(p: &QuadParams) -> quad_sim::Result<QuadBatch> {
    QuadBatch::new(p, 1, 0.002, Model::Rigid, Integrator::Euler, 1)
}

#[test]
fn repeated_env_ids_are_rejected() {
    let b = batch(4).unwrap();
    let e = b.check_env_list(&[1, 3, 1]).unwrap_err().to_string();
    assert!(e.contains("got 1 twice"), "{e}");
    b.check_env_list(&[3, 0, 2]).unwrap();
    b.check_env_list(&[]).unwrap();
    assert!(b.check_env_list(&[4]).is_err());
}

#[test]
fn finite_reports_the_instances_that_diverged() {
    let b = batch(3).unwrap();
    let mut ok = [false; 3];
    b.finite(&mut ok).unwrap();
    assert_eq!(ok, [true; 3]);
    // Random full-scale commands at dt = 0.1 s diverge within a few hundred steps.
    let mut b = QuadBatch::new(
        &QuadParams::generic(),
        3,
        0.1,
        Model::Rigid,
        Integrator::Euler,
        1,
    )
    .unwrap();
    let (w, hover) = (b.params(0).max_motor_speed, b.params(0).hover_speeds());
    let mut x = 0x2545_f491_4f6c_dd1d_u64;
    for _ in 0..1000 {
        let mut cmd = [hover, hover, hover].concat();
        for c in &mut cmd[..4] {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            *c = if x & 1 == 0 { w } else { -w };
        }
        b.step_with_commands(&cmd, 1).unwrap();
    }
    b.finite(&mut ok).unwrap();
    let mut rates = vec![0.0; 9];
    b.read(Quantity::BodyRates, &mut rates);
    assert!(!ok[0], "spun up: {rates:?}");
    assert!(ok[1] && ok[2], "{rates:?}");
    assert!(b.finite(&mut [true; 2]).is_err());
}

#[test]
fn set_params_gives_one_instance_its_own_airframe() {
    let mut b = batch(16).unwrap();
    let heavier = QuadParams {
        mass: 1.1,
        ..QuadParams::generic()
    };
    b.set_params(3, &heavier).unwrap();
    assert!(!b.shares_params());
    assert_eq!(b.params(3), &heavier);
    assert_eq!(b.params(4), &QuadParams::generic());
}

#[test]
fn reward_weights_are_bounded_so_that_rewards_stay_finite() {
    let mut cfg = EnvConfig::default();
    cfg.reward.pos = 1e300;
    let e = cfg.validate().unwrap_err().to_string();
    assert!(
        e.starts_with("reward.pos: expected a finite weight with |w| <= 1e12"),
        "{e}"
    );
    cfg.reward.pos = -1e12;
    cfg.validate().unwrap();
}
