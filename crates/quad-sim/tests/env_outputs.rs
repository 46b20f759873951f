//! What `VecEnvCore` writes besides the step itself: the step's info rows (`StepOut::info`), and the
//! observations it recomputes from state instead of keeping a copy (no noise, not same-step
//! mode): rows of a masked reset that were not reset, and `final_obs`.

mod common;

use common::{action, Env};
use quad_sim::env::{AutoReset, EnvConfig, InfoRows, StepInfo, StepOut, TaskKind};

fn short(task: TaskKind) -> EnvConfig {
    EnvConfig {
        max_episode_steps: Some(23),
        wind_speed: [0.5, 2.0],
        ..EnvConfig::for_task(task)
    }
}

fn empty_info(n: usize) -> StepInfo {
    StepInfo {
        success: vec![true; n],
        crashed: vec![true; n],
        distance: vec![f32::NAN; n],
        waypoint_index: vec![-7; n],
        episode_step: vec![-7; n],
        reset: vec![true; n],
    }
}

#[test]
fn step_with_info_equals_step_then_info() {
    for (task, threads) in [(TaskKind::Hover, 1), (TaskKind::Waypoint, 2)] {
        let n = 600;
        let mut a = Env::new(short(task), n, AutoReset::NextStep, threads);
        let mut b = Env::new(short(task), n, AutoReset::NextStep, threads);
        a.reset(9);
        b.reset(9);
        for t in 0..60 {
            let act: Vec<f32> = (0..n).flat_map(|i| action(i, t)).collect();
            a.step(&act);
            let mut info = empty_info(n);
            b.core
                .step(
                    &act,
                    StepOut::new(
                        &mut b.obs,
                        &mut b.reward,
                        &mut b.terminated,
                        &mut b.truncated,
                    )
                    .with_info(InfoRows::of(&mut info)),
                )
                .unwrap();
            assert_eq!(a.obs, b.obs, "step {t}");
            assert_eq!(a.reward, b.reward);
            assert_eq!((&a.terminated, &a.truncated), (&b.terminated, &b.truncated));
            assert_eq!(info, a.core.info(), "{task:?} step {t}");
        }
    }
}

#[test]
fn step_with_info_rejects_short_rows_before_stepping() {
    let mut e = Env::new(short(TaskKind::Hover), 10, AutoReset::NextStep, 1);
    e.reset(1);
    let before = e.core.state(3);
    let mut info = empty_info(10);
    info.distance.pop();
    let act = vec![0.0f32; 40];
    let err = e
        .core
        .step(
            &act,
            StepOut::new(
                &mut e.obs,
                &mut e.reward,
                &mut e.terminated,
                &mut e.truncated,
            )
            .with_info(InfoRows::of(&mut info)),
        )
        .unwrap_err();
    assert!(err.to_string().contains("info.distance"), "{err}");
    assert_eq!(e.core.state(3), before);
}

#[test]
fn recomputed_observations_equal_the_returned_ones() {
    for mode in [AutoReset::NextStep, AutoReset::Disabled] {
        for (task, threads) in [(TaskKind::Hover, 2), (TaskKind::Waypoint, 1)] {
            let n = 300;
            let mut e = Env::new(short(task), n, mode, threads);
            e.reset(5);
            for t in 0..50 {
                let act: Vec<f32> = (0..n).flat_map(|i| action(i, t)).collect();
                e.step(&act);
                // Episodes end on the way (23-step limit), so some rows are terminal ones.
                assert_eq!(e.final_obs(), e.obs, "{mode:?} {task:?} step {t}");
                if t % 10 == 9 {
                    let last = e.obs.clone();
                    let mask: Vec<bool> = (0..n).map(|i| (i + t) % 3 == 0).collect();
                    e.reset_mask(&mask);
                    let d = e.core.obs_dim();
                    for i in (0..n).filter(|&i| !mask[i]) {
                        assert_eq!(&e.obs[i * d..(i + 1) * d], &last[i * d..(i + 1) * d]);
                    }
                }
            }
        }
    }
}
