//! Unit tests of the policy interface: the action map, the heading turn and hold, the
//! memory rows, the integral, the thrust prediction and the target clip.

use super::*;

fn interface() -> Interface {
    Interface {
        nominal: Some(NominalMap::Thrust),
        w_hover: 600.0,
        w_max: 800.0,
        spins: [1.0, -1.0, 1.0, -1.0],
        heading_frame: true,
        acceleration: Some(Acceleration::External),
        thrust_command: false,
        k2_over_mass: 1e-5,
        gravity: 9.81,
        error_integral: 0.3,
        control_dt: 0.05,
        error_clip: 0.1,
        integral_radius: 0.0,
        target_clip: 0.0,
        precision_bonus: 0.0,
        precision_radius: 0.05,
        heading_hold: 0.0,
        heading_target: 0.0,
        low: [-1.0; 4],
        high: [1.0; 4],
    }
}

fn obs(psi: f32) -> Vec<f32> {
    let (c, s) = (psi.cos(), psi.sin());
    let mut o = vec![0.0f32; 22];
    o[..3].copy_from_slice(&[0.03, -0.02, 0.01]);
    o[3..6].copy_from_slice(&[1.0, 0.5, -0.25]);
    o[6..15].copy_from_slice(&[c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0]);
    o[18..22].copy_from_slice(&[0.5, -0.5, 0.5, -0.5]);
    o
}

#[test]
fn the_action_map_inverts_on_the_previous_action_columns() {
    let i = interface();
    let mut env = [0.0f32; 4];
    i.act(&[0.3, -0.4, 1.5, -2.0], &mut env);
    assert!(env[0] > 0.0 && env[1] < 0.0, "spins applied: {env:?}");
    assert_eq!(env[2], 800.0);
    assert_eq!(
        env[3],
        -(80_000f64.sqrt() as f32),
        "a = -1: w^2 = 2 wh^2 - wm^2"
    );
    for (j, want) in [0.3, -0.4, 1.0, -1.0].into_iter().enumerate() {
        let back = i.normalized(i.spins[j] * f64::from(env[j]));
        assert!((back - want).abs() < 1e-5, "motor {j}: {back} vs {want}");
    }
}

#[test]
fn the_heading_turn_removes_the_yaw() {
    let i = interface();
    let mut m = Memory::default();
    let mut a = vec![0.0; 28];
    let mut b = vec![0.0; 28];
    i.observe(&obs(0.0), &mut m, true, &mut a);
    // The same scene turned by 0.7 rad about e3: world vectors turn with it.
    let mut turned = obs(0.7);
    let (c, s) = (0.7f32.cos(), 0.7f32.sin());
    for k in [0, 3] {
        let (x, y) = (turned[k], turned[k + 1]);
        turned[k] = c * x - s * y;
        turned[k + 1] = s * x + c * y;
    }
    i.observe(&turned, &mut Memory::default(), true, &mut b);
    for (k, (x, y)) in a.iter().zip(&b).enumerate() {
        assert!((x - y).abs() < 1e-5, "column {k}: {x} vs {y}");
    }
}

#[test]
fn the_heading_hold_appends_the_unturned_error_and_costs_its_cosine() {
    let off = interface();
    let on = Interface {
        heading_hold: 0.5,
        heading_target: 0.2,
        ..interface()
    };
    assert_eq!(on.extra_dims(), off.extra_dims() + 2);
    let o = obs(0.7);
    let mut a = vec![0.0; 28];
    let mut b = vec![0.0; 30];
    off.observe(&o, &mut Memory::default(), true, &mut a);
    on.observe(&o, &mut Memory::default(), true, &mut b);
    assert_eq!(a[..], b[..28], "the other columns are unchanged");
    let e = f64::from(0.7f32.sin()).atan2(f64::from(0.7f32.cos())) - 0.2;
    assert_eq!(b[28..], [e.sin() as f32, e.cos() as f32], "not turned");
    assert!((e - 0.5).abs() < 1e-6);
    assert_eq!(off.shaping(&o), 0.0);
    assert_eq!(on.shaping(&o), -0.5 * (1.0 - e.cos()));
    let bad = Interface {
        heading_hold: -1.0,
        ..interface()
    };
    assert!(bad.validate(22).unwrap_err().starts_with("heading_hold:"));
}

#[test]
fn the_target_clip_shortens_a_far_error_and_keeps_its_direction() {
    let mut i = interface();
    i.nominal = None;
    i.heading_frame = false;
    i.acceleration = None;
    i.error_integral = 0.0;
    i.target_clip = 1.0;
    let mut far = obs(0.0);
    far[..3].copy_from_slice(&[3.0, -4.0, 0.0]);
    let mut out = vec![0.0f32; 22];
    i.observe(&far, &mut Memory::default(), true, &mut out);
    assert!((out[0] - 0.6).abs() < 1e-6 && (out[1] + 0.8).abs() < 1e-6 && out[2] == 0.0);
    assert_eq!(out[3..], far[3..]);
    // Within the clip the error passes unchanged.
    let near = obs(0.0);
    i.observe(&near, &mut Memory::default(), true, &mut out);
    assert_eq!(out[..], near[..]);
    i.target_clip = -1.0;
    assert!(i.validate(22).unwrap_err().contains("target_clip"));
}

#[test]
fn memory_rows_round_trip() {
    let m = Memory {
        velocity: [1.0, 2.0, 3.0],
        integral: [4.0, 5.0, 6.0],
        acceleration: [7.0, 8.0, 9.0],
        b3: [10.0, 11.0, 12.0],
    };
    let row = m.as_row();
    assert_eq!(row[3..6], [4.0, 5.0, 6.0]);
    assert_eq!(Memory::from_row(&row), m);
}

#[test]
fn the_integral_is_clipped_and_restarts_with_an_episode() {
    let i = interface();
    let mut m = Memory::default();
    let mut out = vec![0.0; 28];
    let o = obs(0.0);
    i.observe(&o, &mut m, true, &mut out);
    assert!(
        (m.integral[0] - f64::from(0.03f32) * 0.05).abs() < 1e-12,
        "{:?}",
        m.integral
    );
    for _ in 0..400 {
        i.observe(&o, &mut m, false, &mut out);
    }
    assert_eq!(m.integral[0], 0.3);
    assert_eq!(m.integral[1], -0.3);
    i.observe(&o, &mut m, true, &mut out);
    assert!((m.integral[0] - f64::from(0.03f32) * 0.05).abs() < 1e-12);
    assert_eq!(m.acceleration, [0.0; 3], "no acceleration on a first step");
}

#[test]
fn a_thrust_command_predicts_the_thrust_it_asks_for() {
    let i = Interface {
        nominal: None,
        heading_frame: false,
        error_integral: 0.0,
        thrust_command: true,
        ..interface()
    };
    assert_eq!(i.validate(22), Ok(()));
    let without = Interface {
        thrust_command: false,
        ..i.clone()
    };
    assert!(without
        .validate(22)
        .unwrap_err()
        .starts_with("acceleration: 'external'"));
    assert_eq!(i.commanded_thrust_acc(0.0), 9.81);
    assert_eq!(i.commanded_thrust_acc(-1.0), 0.0);
    assert!((i.commanded_thrust_acc(1.0) - 4.0 * 1e-5 * 800.0 * 800.0).abs() < 1e-12);
    // Level, at rest, commanding hover: the measured acceleration is zero and the
    // prediction is zero, so the estimate stays at zero; commanding a = 0.5 predicts
    // an upward acceleration the (unchanged) velocity does not show: a disturbance
    // of the opposite sign.
    let mut o = obs(0.0);
    o[3..6].copy_from_slice(&[0.0; 3]);
    o[18..22].copy_from_slice(&[0.0; 4]);
    let (mut m, mut out) = (Memory::default(), vec![0.0; 25]);
    i.observe(&o, &mut m, true, &mut out);
    i.observe(&o, &mut m, false, &mut out);
    assert_eq!(m.acceleration, [0.0; 3]);
    o[18] = 0.5;
    i.observe(&o, &mut m, false, &mut out);
    let up = i.commanded_thrust_acc(0.5) - 9.81;
    assert!(
        (m.acceleration[2] + DISTURBANCE_GAIN * up).abs() < 1e-9,
        "{m:?}"
    );
    assert_eq!(out[22..25], m.acceleration.map(|x| x as f32));
}
