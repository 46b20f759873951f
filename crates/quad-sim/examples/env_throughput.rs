//! Env steps per second of `VecEnvCore::step` (physics + task + observation) at N = 4096,
//! 5 substeps (and hover with 1), 1 and 2 threads, next to the physics alone (`QuadBatch::step`):
//! `cargo run --release -p quad-sim --example env_throughput [N] [threads] [config]`.
//!
//! Each figure is the best of 30 runs of 100 steps, so that other load on the machine
//! inflates it as little as possible.

use quad_sim::env::{
    ActionMode, AutoReset, DomainRandomization, EnvConfig, ObsNoise, StepOut, TaskKind, VecEnvCore,
};
use quad_sim::{Integrator, Model, QuadBatch};
use std::time::Instant;

const RUNS: usize = 30;
const STEPS: usize = 100;

fn best(mut f: impl FnMut()) -> f64 {
    (0..RUNS)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..STEPS {
                f();
            }
            t.elapsed().as_secs_f64() / STEPS as f64
        })
        .fold(f64::INFINITY, f64::min)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: usize = args.first().and_then(|a| a.parse().ok()).unwrap_or(4096);
    let threads: Vec<usize> = match args.get(1).and_then(|a| a.parse().ok()) {
        Some(t) => vec![t],
        None => vec![1, 2],
    };
    let only = args.get(2).cloned();
    let configs = [
        ("hover", EnvConfig::default()),
        (
            "hover+dr+wind+gust+noise+delay",
            EnvConfig {
                wind_speed: [0.0, 3.0],
                gust_std: 0.5,
                obs_noise: ObsNoise::uniform(0.01),
                domain_randomization: DomainRandomization::uniform(0.1),
                action_delay: 1,
                ..EnvConfig::default()
            },
        ),
        ("waypoint", EnvConfig::for_task(TaskKind::Waypoint)),
        (
            "hover ctbr",
            EnvConfig {
                action_mode: ActionMode::Ctbr,
                ..EnvConfig::default()
            },
        ),
        (
            "hover thrust_torque",
            EnvConfig {
                action_mode: ActionMode::ThrustTorque,
                ..EnvConfig::default()
            },
        ),
        (
            "hover, 1 substep",
            EnvConfig {
                substeps: 1,
                ..EnvConfig::default()
            },
        ),
    ];
    for &t in &threads {
        // With a config named, only that config runs (a clean profile of its env step).
        if only.is_none() {
            let cfg = EnvConfig::default();
            let mut b = QuadBatch::new(
                &cfg.params,
                n,
                cfg.physics_dt(),
                Model::Rigid,
                Integrator::Euler,
                t,
            )
            .unwrap();
            let s = best(|| b.step(cfg.substeps));
            println!(
                "{:32} N={n} threads={t}: {:6.2} M env steps/s ({:6.1} us/step)",
                "physics only (5 substeps)",
                n as f64 / s / 1e6,
                s * 1e6
            );
        }
        for (name, cfg) in &configs {
            if only.as_deref().is_some_and(|o| o != *name) {
                continue;
            }
            let mut core = VecEnvCore::new(cfg.clone(), n, AutoReset::NextStep, t).unwrap();
            let od = core.obs_dim();
            let mut obs = vec![0.0f32; n * od];
            let (mut r, mut te, mut tr) = (vec![0.0; n], vec![false; n], vec![false; n]);
            core.reset(Some(0), None, &mut obs).unwrap();
            // Small varied actions: attitudes move and some episodes end and reset.
            let actions: Vec<f32> = (0..n * 4).map(|k| 0.02 * ((k % 7) as f32 - 3.0)).collect();
            let s = best(|| {
                core.step(&actions, StepOut::new(&mut obs, &mut r, &mut te, &mut tr))
                    .unwrap()
            });
            println!(
                "{name:32} N={n} threads={t}: {:6.2} M env steps/s ({:6.1} us/step)",
                n as f64 / s / 1e6,
                s * 1e6
            );
        }
    }
}
