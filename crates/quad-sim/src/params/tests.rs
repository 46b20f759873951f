//! Unit tests of the presets, validation, keys and mixer.

use super::*;

#[test]
fn crazyflie_hover_speed_matches_published_value() {
    let p = QuadParams::crazyflie();
    let rpm = p.hover_speed() / RPM;
    // Community figure: about 14,468 RPM (g = 9.81 gives 14,476).
    assert!((rpm - 14_468.0).abs() / 14_468.0 < 1e-3, "hover {rpm} RPM");
}

#[test]
fn presets_validate_and_can_lift_off() {
    for name in QuadParams::PRESETS {
        let p = QuadParams::preset(name).unwrap();
        p.validate().unwrap();
        assert!(p.thrust_to_weight() > 1.5, "{name}");
    }
    assert!(QuadParams::preset("nope").is_err());
}

#[test]
fn validate_names_the_field() {
    let mut p = QuadParams::generic();
    p.k2 = -1.0;
    let e = p.validate().unwrap_err().to_string();
    assert!(e.starts_with("k2:"), "{e}");
    let mut p = QuadParams::generic();
    p.inertia[2] = f64::NAN;
    assert!(p
        .validate()
        .unwrap_err()
        .to_string()
        .starts_with("inertia[2]"));
    let mut p = QuadParams::generic();
    p.motor_time_constant = [-0.1; 4];
    let e = p.validate().unwrap_err().to_string();
    assert!(e.starts_with("motor_time_constant: expected"), "{e}");
    p.motor_time_constant = [0.0, 0.02, f64::NAN, 0.08];
    let e = p.validate().unwrap_err().to_string();
    assert!(e.starts_with("motor_time_constant[2]: expected"), "{e}");
    p.motor_time_constant = [0.0, 0.02, 0.06, -0.08];
    let e = p.validate().unwrap_err().to_string();
    assert!(e.starts_with("motor_time_constant[3]: expected"), "{e}");
    p.motor_time_constant = [0.0, 0.02, 0.06, 0.08];
    p.validate().unwrap();
}

#[test]
fn an_airframe_that_cannot_hover_is_rejected_once() {
    let mut p = QuadParams::generic();
    p.mass = 100.0;
    let e = p.validate().unwrap_err().to_string();
    assert!(
        e.starts_with("params: expected an airframe that can hover") && e.contains("0.029"),
        "{e}"
    );
    p.mass = 1.0;
    p.max_motor_speed = 0.999 * p.hover_speed();
    assert!(
        p.validate().is_err(),
        "the motors cannot reach the hover speed"
    );
    p.max_motor_speed *= 1.01;
    p.validate().unwrap();
}

#[test]
fn optional_keys_are_keys() {
    for k in QuadParams::OPTIONAL_KEYS {
        assert!(QuadParams::KEYS.contains(&k), "{k}");
    }
}

#[test]
fn allocation_is_the_mixer_per_unit_rotor_thrust() {
    for name in QuadParams::PRESETS {
        let p = QuadParams::preset(name).unwrap();
        let (a, m) = (p.allocation(), p.mixer());
        for r in 0..4 {
            for c in 0..4 {
                let want = m[r][c] / (p.k2 * THRUST_SIGN[c]);
                let tol = 1e-15 * want.abs().max(1.0);
                assert!((a[r][c] - want).abs() <= tol, "{name} row {r} col {c}");
            }
        }
    }
}

#[test]
fn plus_mixer_is_the_papers() {
    // Paper eqs. 40-42: tau = (l k2 (s4 - s2), l k2 (s3 - s1), -k1 (s1 + s2 + s3 + s4)).
    let p = QuadParams::generic();
    let m = p.mixer();
    let lk = p.arm_length * p.k2;
    let expect = [
        [p.k2, -p.k2, p.k2, -p.k2],
        [0.0, -lk, 0.0, lk],
        [-lk, 0.0, lk, 0.0],
        [-p.k1; 4],
    ];
    for r in 0..4 {
        for c in 0..4 {
            assert!((m[r][c] - expect[r][c]).abs() < 1e-18, "row {r} col {c}");
        }
    }
}
