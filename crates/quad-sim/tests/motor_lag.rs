//! Per-motor time constants (`motor_time_constant`, one per motor): each motor follows its
//! own first-order lag, a motor without one follows its command at once, and four equal
//! entries are the one lag of the whole airframe.

use quad_sim::env::{AutoReset, EnvConfig, VecEnvCore};
use quad_sim::{Integrator, Model, QuadBatch, QuadParams, State};

const DT: f64 = 0.002;
const TAUS: [f64; 4] = [0.0, 0.02, 0.06, 0.08];

/// Motor speeds of instance 0 after each of `steps` physics steps from hover under `cmd`.
fn speeds(p: &QuadParams, integ: Integrator, cmd: [f64; 4], steps: usize) -> Vec<[f64; 4]> {
    let mut b = QuadBatch::new(p, 3, DT, Model::Rigid, integ, 1).unwrap();
    for i in 0..3 {
        b.set_command(i, cmd).unwrap();
    }
    (0..steps)
        .map(|_| {
            b.step(1);
            b.state(0).m
        })
        .collect()
}

fn step_command(p: &QuadParams) -> [f64; 4] {
    // A step up to near the speed limit, each motor in its flight direction.
    p.hover_speeds()
        .map(|w| 0.9 * p.max_motor_speed * w.signum())
}

#[test]
fn each_motor_follows_its_own_closed_form() {
    let p = QuadParams {
        motor_time_constant: TAUS,
        ..QuadParams::generic()
    };
    let (w0, cmd) = (p.hover_speeds(), step_command(&p));
    for integ in [Integrator::Euler, Integrator::Rk4] {
        for (k, m) in speeds(&p, integ, cmd, 100).iter().enumerate() {
            let t = (k + 1) as f64 * DT;
            for i in 0..4 {
                // The integrator's update is the exact solution over each step, so after
                // k steps w = cmd + (w0 - cmd) exp(-t / tau) up to rounding.
                let want = if TAUS[i] > 0.0 {
                    cmd[i] + (w0[i] - cmd[i]) * (-t / TAUS[i]).exp()
                } else {
                    cmd[i]
                };
                let err = (m[i] - want).abs() / want.abs();
                assert!(
                    err < 1e-12,
                    "{integ} motor {}, t {t}: {} vs {want}",
                    i + 1,
                    m[i]
                );
            }
        }
        let last = speeds(&p, integ, cmd, 25)[24];
        assert_eq!(last[0], cmd[0], "{integ}: motor 1 has no lag");
        assert!(
            (last[1] - cmd[1]).abs() < (last[3] - cmd[3]).abs(),
            "{integ}: the slowest motor lags most"
        );
    }
}

#[test]
fn each_motor_is_bitwise_that_of_an_airframe_with_its_lag_on_all_four() {
    let mixed = QuadParams {
        motor_time_constant: TAUS,
        ..QuadParams::generic()
    };
    let cmd = step_command(&mixed);
    for integ in [Integrator::Euler, Integrator::Rk4] {
        let got = speeds(&mixed, integ, cmd, 60);
        for (i, &tau) in TAUS.iter().enumerate() {
            let uniform = QuadParams {
                motor_time_constant: [tau; 4],
                ..QuadParams::generic()
            };
            let want = speeds(&uniform, integ, cmd, 60);
            for (k, (a, b)) in got.iter().zip(&want).enumerate() {
                assert_eq!(
                    a[i].to_bits(),
                    b[i].to_bits(),
                    "{integ} motor {i}, step {k}"
                );
            }
        }
    }
}

/// Whole states of 11 instances (one block and a part) over `steps` steps of varied
/// commands, some spinning fast enough to take the exact redo.
fn run(p: &QuadParams, integ: Integrator, steps: usize) -> Vec<State<f64>> {
    let mut b = QuadBatch::new(p, 11, DT, Model::Rigid, integ, 1).unwrap();
    let wh = p.hover_speed();
    let mut out = Vec::new();
    for i in 0..11 {
        let mut s = QuadBatch::hover_state(p);
        s.w = if i == 5 {
            [60.0, -40.0, 30.0]
        } else {
            [0.0; 3]
        };
        b.set_state(i, &s).unwrap();
    }
    for k in 0..steps {
        for i in 0..11 {
            let f = |j: usize| 1.0 + 0.2 * (((i * 7 + k * 13 + j * 5) % 17) as f64 / 17.0 - 0.5);
            b.set_command(i, [wh * f(0), -wh * f(1), wh * f(2), -wh * f(3)])
                .unwrap();
        }
        b.step(3);
        out.extend((0..11).map(|i| b.state(i)));
    }
    out
}

#[test]
fn differing_lags_match_the_scalar_reference_bitwise() {
    // The block kernel against `step_single`, lane by lane, with four different lags.
    let p = QuadParams {
        motor_time_constant: TAUS,
        ..QuadParams::generic()
    };
    for integ in [Integrator::Euler, Integrator::Rk4] {
        let batch = run(&p, integ, 30);
        let wh = p.hover_speed();
        for i in 0..11 {
            let mut s = QuadBatch::hover_state(&p);
            s.w = if i == 5 {
                [60.0, -40.0, 30.0]
            } else {
                [0.0; 3]
            };
            for k in 0..30 {
                let f =
                    |j: usize| 1.0 + 0.2 * (((i * 7 + k * 13 + j * 5) % 17) as f64 / 17.0 - 0.5);
                let cmd = [wh * f(0), -wh * f(1), wh * f(2), -wh * f(3)];
                for _ in 0..3 {
                    quad_sim::step_single(&p, &mut s, cmd, [0.0; 3], DT, Model::Rigid, integ);
                }
                assert_eq!(batch[11 * k + i], s, "{integ}: instance {i}, step {k}");
            }
        }
    }
}

#[test]
fn the_env_option_takes_four_lags_and_names_a_bad_entry() {
    let cfg = EnvConfig {
        motor_time_constant: Some(TAUS),
        ..EnvConfig::default()
    };
    let core = VecEnvCore::new(cfg, 2, AutoReset::NextStep, 1).unwrap();
    assert_eq!(core.params_of(1).unwrap().motor_time_constant, TAUS);
    for (bad, name) in [
        ([0.0, 0.02, -0.06, 0.08], "motor_time_constant[2]: expected"),
        (
            [0.0, f64::INFINITY, 0.06, 0.08],
            "motor_time_constant[1]: expected",
        ),
        ([-0.01; 4], "motor_time_constant: expected"),
    ] {
        let cfg = EnvConfig {
            motor_time_constant: Some(bad),
            ..EnvConfig::default()
        };
        let e = VecEnvCore::new(cfg, 1, AutoReset::NextStep, 1)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with(name), "{e}");
        let p = QuadParams {
            motor_time_constant: bad,
            ..QuadParams::generic()
        };
        let e = p.validate().unwrap_err().to_string();
        assert!(e.starts_with(name), "{e}");
    }
}
