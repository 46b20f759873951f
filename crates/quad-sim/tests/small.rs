//! Small runs through every path with unsafe code (the kernel's uninitialised start-state
//! block and its AVX2 build, the env's AVX2 block path, the finiteness copy), sized so that
//! Miri finishes them in minutes:
//! `cargo +nightly miri test -p quad-sim --test small`, and with
//! `RUSTFLAGS="-C target-feature=+avx2"` for the AVX2 builds. Plain `cargo test` runs them too.

use quad_sim::env::{AutoReset, EnvConfig, InfoRows, StepInfo, StepOut, VecEnvCore};
use quad_sim::{Finite, Integrator, Model, QuadBatch, QuadParams, Quantity};

#[test]
fn a_batch_with_a_partial_block_steps_fast_and_tumbling_lanes() {
    for integ in [Integrator::Euler, Integrator::Rk4] {
        let p = QuadParams::generic();
        let mut b = QuadBatch::new(&p, 11, 0.01, Model::Rigid, integ, 1).unwrap();
        // Lane 3 spins past 0.5 rad per step: the exact exponential redoes it from the kept
        // start state.
        b.write(Quantity::BodyRates, Some(&[3]), &[80.0, -60.0, 40.0])
            .unwrap();
        let w = p.max_motor_speed;
        let mut cmd = [p.hover_speeds()].repeat(11).concat();
        cmd[4..8].copy_from_slice(&[w, -w, w, -w]);
        let mut buf = Vec::new();
        let cmd = Finite::copy("motor_speeds", &cmd, &mut buf).unwrap();
        b.step_with_finite_commands(cmd, 2).unwrap();
        b.step(1);
        let mut ok = [false; 11];
        b.finite(&mut ok).unwrap();
        assert_eq!(ok, [true; 11]);
        let mut rates = vec![0.0; 33];
        b.read(Quantity::BodyRates, &mut rates);
        assert!(rates[9..12].iter().all(|x| x.abs() > 1.0), "{rates:?}");
    }
}

#[test]
fn a_core_with_a_partial_block_steps_in_every_autoreset_mode() {
    for mode in [
        AutoReset::NextStep,
        AutoReset::SameStep,
        AutoReset::Disabled,
    ] {
        let cfg = EnvConfig {
            max_episode_steps: Some(2),
            ..EnvConfig::default()
        };
        let n = 11;
        let mut core = VecEnvCore::new(cfg, n, mode, 1).unwrap();
        let od = core.obs_dim();
        let mut obs = vec![0.0f32; n * od];
        core.reset(Some(5), None, &mut obs).unwrap();
        let (mut r, mut te, mut tr) = (vec![0.0; n], vec![false; n], vec![false; n]);
        let actions: Vec<f32> = (0..n * 4).map(|k| (k % 7) as f32 / 3.0 - 1.0).collect();
        for _ in 0..3 {
            let mut info = StepInfo {
                success: vec![false; n],
                crashed: vec![false; n],
                distance: vec![0.0; n],
                waypoint_index: vec![0; n],
                episode_step: vec![0; n],
                reset: vec![false; n],
            };
            core.step(
                &actions,
                StepOut::new(&mut obs, &mut r, &mut te, &mut tr).with_info(InfoRows::of(&mut info)),
            )
            .unwrap();
            assert!(r.iter().all(|x| x.is_finite()));
        }
        let mut fin = vec![0.0f32; n * od];
        core.final_obs(&mut fin).unwrap();
    }
}
