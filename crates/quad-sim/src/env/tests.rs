//! The core's lane path against its scalar path, over whole runs.

use super::slot::SCALAR_ONLY;
use super::*;
use std::sync::atomic::Ordering;

/// Everything a run of `steps` steps returns, as bits; with `push`, every instance under an
/// external force of its own.
fn run(cfg: &EnvConfig, autoreset: AutoReset, scalar: bool, steps: usize, push: bool) -> Vec<u64> {
    SCALAR_ONLY.store(scalar, Ordering::Relaxed);
    let n = 37;
    let mut core = VecEnvCore::new(cfg.clone(), n, autoreset, 1).unwrap();
    let od = core.obs_dim();
    let mut obs = vec![0.0f32; n * od];
    let (mut r, mut te, mut tr) = (vec![0.0; n], vec![false; n], vec![false; n]);
    let mut fin = vec![0.0f32; n * od];
    core.reset(Some(11), None, &mut obs).unwrap();
    if push {
        let f: Vec<f64> = (0..3 * n).map(|k| (k % 7) as f64 - 3.0).collect();
        core.set_external_force(&f).unwrap();
    }
    let mut out: Vec<u64> = obs.iter().map(|x| x.to_bits() as u64).collect();
    let mut x = 0x2545_f491_4f6c_dd1d_u64;
    for _ in 0..steps {
        // Large random actions: tumbles, crashes and resets in every mode.
        let actions: Vec<f32> = (0..n * 4)
            .map(|_| {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                (x >> 40) as f32 / (1u64 << 23) as f32 - 1.0
            })
            .collect();
        let mut rows = StepInfo {
            success: vec![false; n],
            crashed: vec![false; n],
            distance: vec![0.0; n],
            waypoint_index: vec![-1; n],
            episode_step: vec![-1; n],
            reset: vec![false; n],
        };
        let info_rows = InfoRows::of(&mut rows);
        core.step(
            &actions,
            StepOut::new(&mut obs, &mut r, &mut te, &mut tr).with_info(info_rows),
        )
        .unwrap();
        let info = core.info();
        assert_eq!(rows, info, "the step's info rows are what info() reports");
        out.extend(obs.iter().map(|v| v.to_bits() as u64));
        out.extend(r.iter().map(|v| v.to_bits()));
        out.extend(te.iter().chain(&tr).map(|&b| b as u64));
        out.extend(info.distance.iter().map(|v| v.to_bits() as u64));
        out.extend(info.success.iter().chain(&info.crashed).map(|&b| b as u64));
        out.extend(info.episode_step.iter().map(|&v| v as u64));
        out.extend(info.waypoint_index.iter().map(|&v| v as u64));
        out.extend(info.reset.iter().map(|&b| b as u64));
        if autoreset == AutoReset::SameStep {
            core.final_obs(&mut fin).unwrap();
            out.extend(fin.iter().map(|v| v.to_bits() as u64));
        }
    }
    SCALAR_ONLY.store(false, Ordering::Relaxed);
    out
}

/// Settings under which full-scale commands spin instances up until their state leaves
/// f32's range while still finite in f64: no distance, tilt or ground limit, no truncation.
fn diverging() -> EnvConfig {
    EnvConfig {
        control_hz: 10.0,
        substeps: 1,
        max_distance: f64::INFINITY,
        max_tilt_deg: 180.0,
        ground: false,
        max_episode_steps: Some(0),
        ..EnvConfig::default()
    }
}

/// A run of [`diverging`] under a full yaw command, as bits; checks on the way that every
/// reward is finite, that an instance not terminated has a state its observation represents,
/// and that some episode ended on a state finite in f64 but beyond f32's range.
fn diverge(scalar: bool) -> Vec<u64> {
    SCALAR_ONLY.store(scalar, Ordering::Relaxed);
    let n = 16;
    let mut core = VecEnvCore::new(diverging(), n, AutoReset::NextStep, 1).unwrap();
    let od = core.obs_dim();
    let mut obs = vec![0.0f32; n * od];
    let (mut r, mut te, mut tr) = (vec![0.0; n], vec![false; n], vec![false; n]);
    core.reset(Some(0), None, &mut obs).unwrap();
    let actions: Vec<f32> = [1.0, -1.0, 1.0, -1.0].repeat(n);
    let (mut out, mut beyond_f32) = (Vec::new(), 0);
    let mut target = vec![0.0; n * 3];
    for _ in 0..600 {
        core.step(&actions, StepOut::new(&mut obs, &mut r, &mut te, &mut tr))
            .unwrap();
        core.targets(&mut target).unwrap();
        let info = core.info();
        for i in 0..n {
            assert!(r[i].is_finite(), "reward {}", r[i]);
            let s = core.state(i);
            let e: [f64; 3] = std::array::from_fn(|c| s.p[c] - target[3 * i + c]);
            if te[i] {
                assert!(info.crashed[i]);
                let f64_finite = e.iter().chain(&s.v).chain(&s.r).chain(&s.w);
                if f64_finite.fold(true, |ok, x| ok & x.is_finite()) {
                    beyond_f32 += !task::representable(&e, &s) as usize;
                }
            } else {
                assert!(task::representable(&e, &s), "instance {i} not terminated");
            }
        }
        out.extend(obs.iter().map(|v| v.to_bits() as u64));
        out.extend(r.iter().map(|v| v.to_bits()));
        out.extend(te.iter().map(|&b| b as u64));
    }
    SCALAR_ONLY.store(false, Ordering::Relaxed);
    assert!(beyond_f32 > 0, "no episode ended beyond f32's range");
    out
}

#[test]
fn lane_scoring_matches_the_scalar_path_bitwise() {
    // One test for everything that sets `SCALAR_ONLY`: tests run in parallel.
    assert_eq!(diverge(false), diverge(true), "diverging runs");
    let tilted = EnvConfig {
        max_tilt_deg: 20.0,
        max_episode_steps: Some(40),
        ..EnvConfig::default()
    };
    let windy = EnvConfig {
        wind_speed: [1.0, 3.0],
        gust_std: 0.4,
        domain_randomization: DomainRandomization::uniform(0.2),
        action_mode: ActionMode::RadS,
        ground: false,
        ..EnvConfig::default()
    };
    // Normalized actions without wind: actions mapped block by block, per-instance hover
    // speeds, and both action terms of the reward (the block map sums them).
    let randomized = EnvConfig {
        domain_randomization: DomainRandomization::uniform(0.2),
        max_episode_steps: Some(25),
        reward: RewardWeights {
            action: 0.03,
            smooth: 0.05,
            ..RewardWeights::default()
        },
        ..EnvConfig::default()
    };
    for cfg in [EnvConfig::default(), tilted, windy, randomized, diverging()] {
        let task = Task::new(&cfg.task_config());
        assert!(
            task.lane_scoring(),
            "the lane path must be the one under test"
        );
        for autoreset in [
            AutoReset::NextStep,
            AutoReset::SameStep,
            AutoReset::Disabled,
        ] {
            let lanes = run(&cfg, autoreset, false, 120, false);
            assert_eq!(
                lanes,
                run(&cfg, autoreset, true, 120, false),
                "{autoreset:?}"
            );
        }
    }
    // An external force: the block path maps actions instance by instance then.
    let lanes = run(&EnvConfig::default(), AutoReset::NextStep, false, 120, true);
    assert_eq!(
        lanes,
        run(&EnvConfig::default(), AutoReset::NextStep, true, 120, true)
    );
    assert_ne!(
        lanes,
        run(
            &EnvConfig::default(),
            AutoReset::NextStep,
            false,
            120,
            false
        )
    );
}
