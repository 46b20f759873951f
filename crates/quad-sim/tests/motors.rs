//! Per-motor scale (`motor_scale`): a weak rotor's thrust and torque from the mixer in closed
//! form, the first step of a hovering vehicle with one, the env key, and its validation.

mod common;

use common::{exact_start, Env};
use quad_sim::dynamics::{signed_squares, thrust_torque, Coeffs};
use quad_sim::env::{ActionMode, AutoReset, EnvConfig, VecEnvCore};
use quad_sim::{step_single, Integrator, Layout, Model, QuadBatch, QuadParams};

fn weak_first() -> QuadParams {
    QuadParams {
        motor_scale: [0.85, 1.0, 1.0, 1.0],
        ..QuadParams::generic()
    }
}

#[test]
fn a_weak_rotor_loses_its_share_of_thrust_and_torque() {
    // Plus layout at hover speeds, motor 1 (at +l b1, counter-clockwise) at 85%:
    // T = M g (1 - 0.15 / 4), tau_y = l k2 (s3 - 0.85 s1) = 0.15 l k2 wh^2 (the nose drops), and
    // tau_z = -k1 (0.85 s1 + s2 + s3 + s4) = 0.15 k1 wh^2 (the clockwise pair's reaction wins).
    let p = weak_first();
    let wh = p.hover_speed();
    assert_eq!(
        wh,
        QuadParams::generic().hover_speed(),
        "nominal hover speed"
    );
    let (t, tau) = thrust_torque(&Coeffs::new(&p, 0.002), signed_squares(p.hover_speeds()));
    let w2 = wh * wh;
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1e-300);
    assert!(close(t, p.mass * p.gravity * (1.0 - 0.15 / 4.0)), "{t}");
    assert_eq!(tau[0], 0.0);
    assert!(close(tau[1], 0.15 * p.arm_length * p.k2 * w2), "{tau:?}");
    assert!(close(tau[2], 0.15 * p.k1 * w2), "{tau:?}");
    // X layout: motor 1 front-left; its loss rolls left and drops the nose by equal parts.
    let x = QuadParams {
        layout: Layout::X,
        ..weak_first()
    };
    let (_, tau) = thrust_torque(&Coeffs::new(&x, 0.002), signed_squares(x.hover_speeds()));
    let arm = 0.15 * x.arm_length * x.k2 * w2 * std::f64::consts::FRAC_1_SQRT_2;
    assert!(close(tau[0], -arm) && close(tau[1], arm), "{tau:?}");
    assert!(close(tau[2], 0.15 * x.k1 * w2), "{tau:?}");
}

#[test]
fn mixer_and_allocation_scale_their_columns() {
    let nominal = QuadParams::generic();
    let p = QuadParams {
        motor_scale: [0.5, 1.0, 1.25, 2.0],
        ..nominal.clone()
    };
    let (m0, m) = (nominal.mixer(), p.mixer());
    let (a0, a) = (nominal.allocation(), p.allocation());
    for r in 0..4 {
        for c in 0..4 {
            assert_eq!(m[r][c], m0[r][c] * p.motor_scale[c], "mixer {r} {c}");
            assert_eq!(a[r][c], a0[r][c] * p.motor_scale[c], "allocation {r} {c}");
        }
    }
    let twr = nominal.thrust_to_weight() * (0.5 + 1.0 + 1.25 + 2.0) / 4.0;
    assert!((p.thrust_to_weight() - twr).abs() < 1e-12);
    // The default multiplies by exactly 1: the nominal airframe's bits.
    assert_eq!(
        QuadParams {
            motor_scale: [1.0; 4],
            ..nominal.clone()
        }
        .mixer(),
        m0
    );
}

#[test]
fn hovering_with_a_weak_rotor_first_step_matches_the_torque() {
    // One physics step from rest at hover speeds: the rates gain tau / I dt (to the
    // gyroscopic term, second order in dt) and the vertical speed (T / M - g) dt.
    let p = weak_first();
    let dt = 1e-4;
    let mut s = QuadBatch::hover_state(&p);
    step_single(
        &p,
        &mut s,
        p.hover_speeds(),
        [0.0; 3],
        dt,
        Model::Rigid,
        Integrator::Euler,
    );
    let w2 = p.hover_speed() * p.hover_speed();
    let wy = 0.15 * p.arm_length * p.k2 * w2 / p.inertia[1] * dt;
    let wz = 0.15 * p.k1 * w2 / p.inertia[2] * dt;
    assert!(s.w[0].abs() < 1e-8 * wy, "{:?}", s.w);
    assert!((s.w[1] - wy).abs() < 1e-6 * wy, "{} vs {wy}", s.w[1]);
    assert!((s.w[2] - wz).abs() < 1e-6 * wz, "{} vs {wz}", s.w[2]);
    let vz = -0.15 / 4.0 * p.gravity * dt;
    assert!((s.v[2] - vz).abs() < 1e-6 * vz.abs(), "{} vs {vz}", s.v[2]);
}

#[test]
fn the_env_key_overrides_the_airframe_and_its_default_changes_nothing() {
    let cfg = |scale| {
        exact_start(EnvConfig {
            motor_scale: scale,
            action_mode: ActionMode::RadS,
            ..EnvConfig::default()
        })
    };
    let mut weak = Env::new(cfg(Some([0.85, 1.0, 1.0, 1.0])), 3, AutoReset::NextStep, 1);
    let mut ones = Env::new(cfg(Some([1.0; 4])), 3, AutoReset::NextStep, 1);
    let mut none = Env::new(cfg(None), 3, AutoReset::NextStep, 1);
    assert_eq!(
        weak.core.params_of(2).unwrap().motor_scale,
        [0.85, 1.0, 1.0, 1.0]
    );
    let hover = weak.core.hover_action();
    assert_eq!(hover, none.core.hover_action(), "nominal hover command");
    for e in [&mut weak, &mut ones, &mut none] {
        e.reset(7);
        e.step_all(hover);
    }
    assert_eq!(ones.obs, none.obs);
    let (w, n) = (weak.core.state(0), none.core.state(0));
    assert!(w.w[1] > 0.0 && w.w[2] > 0.0 && w.v[2] < 0.0, "{w:?}");
    assert_eq!(n.w, [0.0; 3]);
}

#[test]
fn bad_scales_name_the_key() {
    for bad in [0.0, -0.5, 2.01, f64::NAN, f64::INFINITY] {
        let cfg = EnvConfig {
            motor_scale: Some([1.0, bad, 1.0, 1.0]),
            ..EnvConfig::default()
        };
        let e = cfg.validate().unwrap_err().to_string();
        assert!(e.starts_with("motor_scale[1]: expected"), "{e}");
        assert!(VecEnvCore::new(cfg, 1, AutoReset::NextStep, 1).is_err());
        let p = QuadParams {
            motor_scale: [1.0, 1.0, 1.0, bad],
            ..QuadParams::generic()
        };
        let e = p.validate().unwrap_err().to_string();
        assert!(e.starts_with("motor_scale[3]: expected"), "{e}");
    }
    let edge = EnvConfig {
        motor_scale: Some([2.0, 1e-3, 1.0, 1.0]),
        ..EnvConfig::default()
    };
    edge.validate().unwrap();
}
