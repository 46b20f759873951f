//! Seeding and determinism of `VecEnvCore`: same seed same rollout, different seeds differ,
//! and a batch of N equals N single-instance cores seeded s, s+1, ... bitwise, at any thread
//! count, with every random option on and episodes ending and resetting along the way.

mod common;

use common::{action, Env};
use quad_sim::env::{AutoReset, DomainRandomization, EnvConfig, ObsNoise, TaskKind};

/// Every random draw on: start state, random waypoints, DR, wind range, gusts, noise, delay,
/// and short episodes so that autoresets happen.
fn noisy(task: TaskKind) -> EnvConfig {
    EnvConfig {
        max_episode_steps: Some(37),
        domain_randomization: DomainRandomization::uniform(0.1),
        wind_speed: [0.5, 2.0],
        gust_std: 0.3,
        obs_noise: ObsNoise::uniform(0.01),
        action_delay: 2,
        motor_time_constant: Some([0.02; 4]),
        ..EnvConfig::for_task(task)
    }
}

/// Everything a rollout of `steps` steps returns, bit for bit.
fn rollout(env: &mut Env, steps: usize, offset: usize) -> Vec<u64> {
    let n = env.n();
    let mut trace = Vec::new();
    for t in 0..steps {
        let a: Vec<f32> = (0..n).flat_map(|i| action(i + offset, t)).collect();
        env.step(&a);
        trace.extend(env.obs.iter().map(|x| x.to_bits() as u64));
        trace.extend(env.reward.iter().map(|x| x.to_bits()));
        trace.extend(env.terminated.iter().map(|&x| x as u64));
        trace.extend(env.truncated.iter().map(|&x| x as u64));
        trace.extend(env.final_obs().iter().map(|x| x.to_bits() as u64));
        trace.extend(env.wind().iter().map(|x| x.to_bits()));
        trace.extend(env.targets().iter().map(|x| x.to_bits()));
    }
    trace
}

#[test]
fn same_seed_same_rollout_and_different_seeds_differ() {
    for task in [TaskKind::Hover, TaskKind::Waypoint] {
        let mut a = Env::new(noisy(task), 16, AutoReset::NextStep, 1);
        let mut b = Env::new(noisy(task), 16, AutoReset::NextStep, 1);
        let mut c = Env::new(noisy(task), 16, AutoReset::NextStep, 1);
        assert_eq!(a.reset(42).to_vec(), b.reset(42).to_vec());
        assert_ne!(a.obs, c.reset(43).to_vec());
        let (ta, tb, tc) = (
            rollout(&mut a, 100, 0),
            rollout(&mut b, 100, 0),
            rollout(&mut c, 100, 0),
        );
        assert!(ta == tb, "{task}: same seed diverged");
        assert!(ta != tc, "{task}: different seeds agree");
        // Reseeding repeats the episode exactly.
        a.reset(42);
        assert!(rollout(&mut a, 100, 0) == ta);
    }
}

/// `VecEnvCore(N).reset(seed = s)` equals N cores of size 1 reset with s, s+1, ...
fn batch_matches_singles(mode: AutoReset, task: TaskKind, threads: usize) {
    let (n, steps, seed) = (300, 200, 1000);
    let mut big = Env::new(noisy(task), n, mode, threads);
    big.reset(seed);
    let d = big.core.obs_dim();
    let mut singles: Vec<Env> = (0..n)
        .map(|i| {
            let mut e = Env::new(noisy(task), 1, mode, 1);
            e.reset(seed + i as u64);
            e
        })
        .collect();
    for (i, s) in singles.iter().enumerate() {
        assert_eq!(&big.obs[i * d..(i + 1) * d], &s.obs[..], "reset, env {i}");
    }
    let mut ends = 0;
    for t in 0..steps {
        let a: Vec<f32> = (0..n).flat_map(|i| action(i, t)).collect();
        big.step(&a);
        let fin = big.final_obs();
        let info = big.core.info();
        for (i, s) in singles.iter_mut().enumerate() {
            s.step(&action(i, t));
            let row = &big.obs[i * d..(i + 1) * d];
            assert!(
                row.iter()
                    .zip(&s.obs)
                    .all(|(x, y)| x.to_bits() == y.to_bits()),
                "{mode} {task} threads {threads}: obs of env {i} differ at step {t}"
            );
            assert_eq!(
                big.reward[i].to_bits(),
                s.reward[0].to_bits(),
                "reward {i} {t}"
            );
            assert_eq!(big.terminated[i], s.terminated[0]);
            assert_eq!(big.truncated[i], s.truncated[0]);
            assert_eq!(&fin[i * d..(i + 1) * d], &s.final_obs()[..]);
            let si = s.core.info();
            assert_eq!(info.distance[i].to_bits(), si.distance[0].to_bits());
            assert_eq!(info.reset[i], si.reset[0]);
            assert_eq!(big.core.state(i), s.core.state(0));
            assert_eq!(big.core.params_of(i).unwrap(), s.core.params_of(0).unwrap());
            ends += (big.terminated[i] || big.truncated[i]) as usize;
        }
    }
    assert!(
        ends > n,
        "episodes should end and reset during the test ({ends} ends)"
    );
}

#[test]
fn batch_equals_singles_next_step_one_thread() {
    batch_matches_singles(AutoReset::NextStep, TaskKind::Hover, 1);
}

#[test]
fn batch_equals_singles_next_step_two_threads() {
    batch_matches_singles(AutoReset::NextStep, TaskKind::Waypoint, 2);
}

#[test]
fn batch_equals_singles_same_step_three_threads() {
    batch_matches_singles(AutoReset::SameStep, TaskKind::Hover, 3);
}

#[test]
fn batch_equals_singles_disabled_two_threads() {
    batch_matches_singles(AutoReset::Disabled, TaskKind::Square, 2);
}

#[test]
fn thread_count_does_not_change_results() {
    let traces: Vec<Vec<u64>> = [1usize, 2, 4]
        .iter()
        .map(|&t| {
            let mut e = Env::new(noisy(TaskKind::Waypoint), 1000, AutoReset::SameStep, t);
            e.reset(9);
            rollout(&mut e, 60, 0)
        })
        .collect();
    assert!(traces[0] == traces[1] && traces[1] == traces[2]);
    // Changing the count on a live core changes nothing either.
    let mut a = Env::new(noisy(TaskKind::Hover), 700, AutoReset::NextStep, 1);
    let mut b = Env::new(noisy(TaskKind::Hover), 700, AutoReset::NextStep, 2);
    a.reset(5);
    b.reset(5);
    let ta = rollout(&mut a, 30, 0);
    let tb = rollout(&mut b, 30, 0);
    b.core.set_num_threads(1);
    a.core.set_num_threads(3);
    assert!(ta == tb && rollout(&mut a, 30, 30) == rollout(&mut b, 30, 30));
}

#[test]
fn unseeded_reset_continues_the_streams() {
    let mut a = Env::new(noisy(TaskKind::Hover), 4, AutoReset::NextStep, 1);
    a.reset(1);
    let first = a.obs.clone();
    a.core.reset(None, None, &mut a.obs).unwrap();
    assert_ne!(a.obs, first);
    // Two cores created without a seed draw from OS entropy and differ.
    let b = Env::new(noisy(TaskKind::Hover), 4, AutoReset::NextStep, 1);
    let c = Env::new(noisy(TaskKind::Hover), 4, AutoReset::NextStep, 1);
    assert_ne!(b.core.state(0), c.core.state(0));
}
