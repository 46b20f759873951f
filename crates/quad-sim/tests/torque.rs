//! The external-torque hook (`set_external_torque`, body frame, N m): against its closed
//! form under both rotational models and integrators, bitwise nothing when zero, the block
//! kernel bitwise the scalar reference, and deterministic at any batch size and thread count.

mod common;

use common::{action, exact_start, Env};
use quad_sim::env::{AutoReset, EnvConfig, TaskKind};
use quad_sim::{step_single_torqued, Integrator, Model, QuadBatch, QuadParams, State};

const INTEGRATORS: [Integrator; 2] = [Integrator::Euler, Integrator::Rk4];
const MODELS: [Model; 2] = [Model::Rigid, Model::Seed];

fn bits(s: &State<f64>) -> Vec<u64> {
    let all = s.p.iter().chain(&s.v).chain(&s.r).chain(&s.w).chain(&s.m);
    all.map(|x| x.to_bits()).collect()
}

#[test]
fn a_constant_torque_about_one_axis_spins_a_hover_up_at_tau_over_i() {
    let p = QuadParams::generic();
    let (dt, steps, tau) = (0.002, 250, 0.004);
    let t = steps as f64 * dt;
    for integ in INTEGRATORS {
        for model in MODELS {
            for axis in [0, 2] {
                let mut b = QuadBatch::new(&p, 3, dt, model, integ, 1).unwrap();
                let mut torque = [0.0; 3];
                torque[axis] = tau;
                b.set_external_torque(1, torque).unwrap();
                b.step(steps);
                // Rates about one principal axis: no gyroscopic term, and the rotors at
                // hover give no torque, so Omega = tau T / I along that axis alone.
                let w = b.state(1).w;
                let want = tau * t / p.inertia[axis];
                let err = (w[axis] - want).abs() / want;
                assert!(err < 1e-9, "{integ} {model} axis {axis}: {w:?} vs {want}");
                for c in (0..3).filter(|&c| c != axis) {
                    assert_eq!(w[c], 0.0, "{integ} {model} axis {axis}: {w:?}");
                }
                assert_eq!(b.state(0).w, [0.0; 3], "only instance 1 is pushed");
                assert_eq!(b.external_torque(1), torque);
            }
        }
    }
}

#[test]
fn the_env_core_applies_the_torque_through_resets() {
    for integrator in INTEGRATORS {
        let cfg = exact_start(EnvConfig {
            integrator,
            ..EnvConfig::default()
        });
        let dt = cfg.control_dt();
        let mut env = Env::new(cfg, 2, AutoReset::Disabled, 1);
        env.reset(0);
        let i33 = env.core.params_of(1).unwrap().inertia[2];
        let tau = 0.002;
        env.core
            .set_external_torque(&[0.0, 0.0, 0.0, 0.0, 0.0, tau])
            .unwrap();
        for k in 1..=3 {
            env.step_all([0.0; 4]);
            let w = env.core.state(1).w;
            let want = tau * k as f64 * dt / i33;
            assert!(
                (w[2] - want).abs() < 1e-9 * want,
                "{integrator}: {w:?} vs {want}"
            );
            assert_eq!(env.core.state(0).w, [0.0; 3]);
        }
        env.reset(1);
        assert_eq!(env.core.external_torque(1), [0.0, 0.0, tau]);
        env.step_all([0.0; 4]);
        let w = env.core.state(1).w[2];
        assert!((w - tau * dt / i33).abs() < 1e-9 * w, "{integrator}: {w}");
    }
}

/// Observation rows, rewards and states of `n` instances over `steps` steps, with `setup`
/// applied after the reset.
fn trace(cfg: &EnvConfig, n: usize, steps: usize, setup: impl Fn(&mut Env)) -> Vec<u64> {
    let mut env = Env::new(cfg.clone(), n, AutoReset::NextStep, 1);
    env.reset(11);
    setup(&mut env);
    let mut out = Vec::new();
    for t in 0..steps {
        let a: Vec<f32> = (0..n).flat_map(|i| action(i, t)).collect();
        env.step(&a);
        out.extend(env.obs.iter().map(|x| x.to_bits() as u64));
        out.extend(env.reward.iter().map(|r| r.to_bits()));
        out.extend((0..n).flat_map(|i| bits(&env.core.state(i))));
    }
    out
}

#[test]
fn a_zero_torque_changes_nothing_bitwise() {
    for integrator in INTEGRATORS {
        for model in MODELS {
            for task in [TaskKind::Hover, TaskKind::Waypoint] {
                let cfg = EnvConfig {
                    integrator,
                    model,
                    ..EnvConfig::for_task(task)
                };
                let n = 10;
                let plain = trace(&cfg, n, 40, |_| {});
                let zeros = trace(&cfg, n, 40, |e| {
                    e.core.set_external_torque(&vec![0.0; 3 * n]).unwrap()
                });
                assert_eq!(plain, zeros, "{integrator} {model} {task:?}: zeros");
                // A torque set and taken back: its buffer stays, reading as nothing.
                let undone = trace(&cfg, n, 40, |e| {
                    let mut t = vec![0.0; 3 * n];
                    t[4] = 0.5;
                    e.core.set_external_torque(&t).unwrap();
                    t[4] = -0.0;
                    e.core.set_external_torque(&t).unwrap();
                });
                assert_eq!(plain, undone, "{integrator} {model} {task:?}: undone");
            }
        }
    }
}

#[test]
fn external_torques_match_the_scalar_reference_bitwise() {
    let p = QuadParams {
        motor_time_constant: [0.0, 0.02, 0.05, 0.01],
        ..QuadParams::generic()
    };
    let wh = p.hover_speed();
    for integ in INTEGRATORS {
        for model in MODELS {
            let mut b = QuadBatch::new(&p, 11, 0.002, model, integ, 1).unwrap();
            let torque = |i: usize| [0.01 * (i % 3) as f64, -0.004 * i as f64, 0.002];
            let mut refs: Vec<State<f64>> = (0..11)
                .map(|i| {
                    let mut s = QuadBatch::hover_state(&p);
                    // Instance 6 spins fast enough to take the exact redo.
                    s.w = if i == 6 {
                        [50.0, -30.0, 40.0]
                    } else {
                        [0.0; 3]
                    };
                    b.set_state(i, &s).unwrap();
                    b.set_external_torque(i, torque(i)).unwrap();
                    s
                })
                .collect();
            for k in 0..30 {
                for (i, s) in refs.iter_mut().enumerate() {
                    let cmd = [wh * 1.01, -wh, wh * (1.0 - 0.001 * k as f64), -wh];
                    b.set_command(i, cmd).unwrap();
                    let mut q = 1.0;
                    for _ in 0..3 {
                        step_single_torqued(
                            &p,
                            s,
                            &mut q,
                            cmd,
                            [0.0; 3],
                            torque(i),
                            0.002,
                            model,
                            integ,
                        );
                    }
                }
                b.step(3);
                for (i, s) in refs.iter().enumerate() {
                    assert_eq!(bits(&b.state(i)), bits(s), "{integ} {model}: {i}, step {k}");
                }
            }
        }
    }
}

fn torque_of(i: usize) -> [f64; 3] {
    [
        0.001 * (i % 5) as f64,
        -0.002 * (i % 3) as f64,
        0.0005 * (i % 7) as f64,
    ]
}

#[test]
fn torques_are_bitwise_independent_of_batch_size_and_threads() {
    let (n, steps, seed) = (600, 30, 5);
    for (task, integrator) in [
        (TaskKind::Hover, Integrator::Euler),
        (TaskKind::Waypoint, Integrator::Rk4),
    ] {
        let cfg = EnvConfig {
            integrator,
            max_episode_steps: Some(17),
            ..EnvConfig::for_task(task)
        };
        let torques: Vec<f64> = (0..n).flat_map(torque_of).collect();
        let mut runs: Vec<Env> = [1, 2]
            .into_iter()
            .map(|threads| {
                let mut e = Env::new(cfg.clone(), n, AutoReset::NextStep, threads);
                e.reset(seed);
                e.core.set_external_torque(&torques).unwrap();
                e
            })
            .collect();
        let mut singles: Vec<Env> = (0..n)
            .map(|i| {
                let mut e = Env::new(cfg.clone(), 1, AutoReset::NextStep, 1);
                e.reset(seed + i as u64);
                e.core.set_external_torque(&torque_of(i)).unwrap();
                e
            })
            .collect();
        let d = runs[0].core.obs_dim();
        for t in 0..steps {
            let a: Vec<f32> = (0..n).flat_map(|i| action(i, t)).collect();
            for r in &mut runs {
                r.step(&a);
            }
            assert_eq!(
                runs[0].obs, runs[1].obs,
                "{task:?}: 1 vs 2 threads, step {t}"
            );
            for (i, s) in singles.iter_mut().enumerate() {
                s.step(&action(i, t));
                let row = &runs[0].obs[i * d..(i + 1) * d];
                assert_eq!(row, s.obs.as_slice(), "{task:?}: instance {i}, step {t}");
                assert_eq!(
                    bits(&runs[0].core.state(i)),
                    bits(&s.core.state(0)),
                    "{task:?}: instance {i}, step {t}"
                );
            }
        }
    }
}
