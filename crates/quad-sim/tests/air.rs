//! Air effects (ground effect, rotor drag) against closed forms, the SIMD kernel against the
//! scalar reference with them on, and the effects-off path unchanged.

use quad_sim::dynamics::{ground_gain, linear_acceleration, Coeffs};
use quad_sim::{step_single, Integrator, Model, QuadBatch, QuadParams, State};

const INTEGRATORS: [Integrator; 2] = [Integrator::Euler, Integrator::Rk4];

fn ground(k: f64) -> QuadParams {
    QuadParams {
        ground_effect: k,
        ..QuadParams::crazyflie()
    }
}

#[test]
fn ground_gain_is_cheeseman_bennett() {
    let p = ground(1.0);
    let r = p.rotor_radius;
    let c = Coeffs::new(&p, 0.002);
    // T / T_inf = 1 / (1 - (R / 4z)^2): 16/15 at z = R, 64/63 at z = 2R.
    assert!((ground_gain(&c, r) - 16.0 / 15.0).abs() < 1e-15);
    assert!((ground_gain(&c, 2.0 * r) - 64.0 / 63.0).abs() < 1e-15);
    assert!((p.ground_effect_gain(r) - 16.0 / 15.0).abs() < 1e-15);
    // Clamped at z = R / 2 near contact and below the ground: 4/3.
    for z in [0.5 * r, 0.1 * r, 0.0, -1.0] {
        assert!((ground_gain(&c, z) - 4.0 / 3.0).abs() < 1e-15, "z = {z}");
    }
    assert!((ground_gain(&c, 100.0) - 1.0).abs() < 1e-8);
    // Off: exactly 1 at any height.
    let off = Coeffs::new(&QuadParams::crazyflie(), 0.002);
    for z in [-1.0, 0.0, r, 1e9] {
        assert_eq!(ground_gain(&off, z), 1.0);
    }
}

#[test]
fn hover_speeds_climb_at_g_over_15_at_one_rotor_radius() {
    // Ground effect at z = R lifts the hover thrust by 1/15 of the weight.
    let p = ground(1.0);
    for integ in INTEGRATORS {
        let mut s = QuadBatch::hover_state(&p);
        s.p[2] = p.rotor_radius;
        let dt = 1e-6;
        step_single(
            &p,
            &mut s,
            p.hover_speeds(),
            [0.0; 3],
            dt,
            Model::Rigid,
            integ,
        );
        let a = s.v[2] / dt;
        assert!(
            (a - p.gravity / 15.0).abs() < 1e-6 * p.gravity,
            "{integ}: {a}"
        );
        assert_eq!([s.v[0], s.v[1]], [0.0, 0.0]);
    }
}

#[test]
fn rotor_drag_force_at_a_known_speed() {
    // Level flight at 1 m/s along e1 at hover speeds: F = -c1 * 4 wh * 1 m/s along e1.
    let p = QuadParams::crazyflie_aero();
    let c = Coeffs::new(&p, 0.002);
    let id = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let wh = p.hover_speed();
    let v = [1.0, 0.0, -2.0];
    let a = linear_acceleration::<f64, true>(&c, &id, v, p.hover_thrust(), [0.0; 3], 4.0 * wh);
    let fx = -p.rotor_drag[0] * 4.0 * wh * 1.0;
    let fz = -p.rotor_drag[2] * 4.0 * wh * -2.0;
    assert!(
        (a[0] * p.mass - fx).abs() < 1e-15,
        "{} vs {fx}",
        a[0] * p.mass
    );
    assert!((a[2] * p.mass - fz).abs() < 1e-15);
    // Foerster's coefficients: a drag per m/s that is a small share of the hover thrust.
    assert!(
        (fx / p.hover_thrust() + 0.021).abs() < 0.002,
        "{}",
        fx / p.hover_thrust()
    );
    // In the body frame: yawed by 90 degrees, flying along e1 is flying along -b2.
    let yawed = [0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    let q = QuadParams {
        rotor_drag: [1e-6, 4e-6, 0.0],
        ..p.clone()
    };
    let cq = Coeffs::new(&q, 0.002);
    let a = linear_acceleration::<f64, true>(&cq, &yawed, [1.0, 0.0, 0.0], 0.0, [0.0; 3], 1000.0);
    assert!((a[0] * q.mass + 4e-6 * 1000.0).abs() < 1e-15, "{a:?}");
}

#[test]
fn rotor_drag_decelerates_a_coasting_flight_as_integrated() {
    // Hover speeds, level, moving at 1 m/s: dv/dt = -c1 4 wh v / M, so v = exp(-t / tau).
    let p = QuadParams {
        ground_effect: 0.0,
        ..QuadParams::crazyflie_aero()
    };
    let rate = p.rotor_drag[0] * 4.0 * p.hover_speed() / p.mass;
    for integ in INTEGRATORS {
        let mut s = QuadBatch::hover_state(&p);
        s.p[2] = 1.0;
        s.v = [1.0, 0.0, 0.0];
        for _ in 0..500 {
            step_single(
                &p,
                &mut s,
                p.hover_speeds(),
                [0.0; 3],
                0.002,
                Model::Rigid,
                integ,
            );
        }
        let want = (-rate * 1.0).exp();
        assert!(
            (s.v[0] - want).abs() < 1e-6,
            "{integ}: {} vs {want}",
            s.v[0]
        );
    }
}

fn cmd_for(i: usize, k: usize, wh: f64) -> [f64; 4] {
    let d = 1.0 + 0.02 * (((i * 7 + k * 3) % 11) as f64 - 5.0) / 5.0;
    [wh * d, -wh, wh / d, -wh * d]
}

#[test]
fn simd_kernel_matches_the_scalar_reference_with_every_effect_on() {
    let p = QuadParams {
        drag: [2e-3, 2e-3, 4e-3],
        motor_time_constant: [0.03; 4],
        ..QuadParams::crazyflie_aero()
    };
    let wh = p.hover_speed();
    for integ in INTEGRATORS {
        let n = 11;
        let mut b = QuadBatch::new(&p, n, 0.002, Model::Rigid, integ, 1).unwrap();
        let mut singles: Vec<State<f64>> = (0..n)
            .map(|i| {
                let mut s = QuadBatch::hover_state(&p);
                // From the ground up through the clamp and the effect's range.
                s.p[2] = 0.004 * i as f64;
                s.v = [0.3, -0.2, 0.1 * i as f64];
                s
            })
            .collect();
        for (i, s) in singles.iter().enumerate() {
            b.set_state(i, s).unwrap();
        }
        for k in 0..200 {
            for (i, s) in singles.iter_mut().enumerate() {
                b.set_command(i, cmd_for(i, k, wh)).unwrap();
                for _ in 0..3 {
                    step_single(
                        &p,
                        s,
                        cmd_for(i, k, wh),
                        [0.0; 3],
                        0.002,
                        Model::Rigid,
                        integ,
                    );
                }
            }
            b.step(3);
            for (i, s) in singles.iter().enumerate() {
                assert_eq!(&b.state(i), s, "{integ} step {k} instance {i}");
            }
        }
        assert!(singles.iter().all(|s| s.p[2] > 0.05), "they climbed");
    }
}

#[test]
fn zero_coefficients_on_the_air_path_change_nothing() {
    // The air path with ground effect and rotor drag off, and a body drag that cannot act
    // (on b1, flying level along e3), is bitwise the ideal path: the gain is exactly 1 and
    // zero coefficients add exact zeros.
    let ideal = QuadParams::crazyflie();
    let air = QuadParams {
        drag: [1e-3, 0.0, 0.0],
        ..QuadParams::crazyflie()
    };
    assert!(air.has_air_effects() && !ideal.has_air_effects());
    let wh = ideal.hover_speed();
    for integ in INTEGRATORS {
        let mut a = QuadBatch::hover_state(&ideal);
        a.v = [0.0, 0.0, 0.7];
        a.p[2] = 0.01;
        let mut b = a;
        for k in 0..300 {
            // Equal motors: no torque, the attitude stays level, only e3 motion.
            let w = wh * (1.0 + 0.01 * ((k % 5) as f64 - 2.0));
            let cmd = [w, -w, w, -w];
            step_single(&ideal, &mut a, cmd, [0.0; 3], 0.002, Model::Rigid, integ);
            step_single(&air, &mut b, cmd, [0.0; 3], 0.002, Model::Rigid, integ);
        }
        assert_eq!(a, b, "{integ}");
    }
}

#[test]
fn invalid_effect_parameters_are_rejected_by_name() {
    let bad = [
        (
            QuadParams {
                ground_effect: -0.1,
                ..QuadParams::crazyflie()
            },
            "ground_effect",
        ),
        (
            QuadParams {
                ground_effect: 5.0,
                ..QuadParams::crazyflie()
            },
            "ground_effect",
        ),
        (
            QuadParams {
                rotor_radius: 0.0,
                ..QuadParams::crazyflie()
            },
            "rotor_radius",
        ),
        (
            QuadParams {
                rotor_drag: [0.0, f64::NAN, 0.0],
                ..QuadParams::crazyflie()
            },
            "rotor_drag[1]",
        ),
    ];
    for (p, field) in bad {
        let e = p.validate().unwrap_err().to_string();
        assert!(e.starts_with(field), "{e}");
    }
}

#[test]
fn crazyflie_aero_hovers_like_the_crazyflie_out_of_ground_effect() {
    // The effects change neither the hover speed (the published 14,468 RPM, params.rs) nor
    // the thrust-to-weight (4 kf n_max^2 / (m g) = 2.25 with Foerster's kf and the 21,702
    // RPM top speed; above the 1 + 15/27 of Bitcraze's 15 g payload limit), only flight
    // near the ground or moving.
    let a = QuadParams::crazyflie_aero();
    let c = QuadParams::crazyflie();
    a.validate().unwrap();
    assert_eq!(a.hover_speed(), c.hover_speed());
    let rpm = a.hover_speed() / quad_sim::params::RPM;
    assert!((rpm - 14_468.0).abs() / 14_468.0 < 1e-3, "{rpm}");
    let twr = a.thrust_to_weight();
    assert!(
        (twr - 2.25).abs() < 0.01 && twr > 1.0 + 15.0 / 27.0,
        "{twr}"
    );
    let mut s = QuadBatch::hover_state(&a);
    s.p[2] = 1.0;
    for _ in 0..500 {
        step_single(
            &a,
            &mut s,
            a.hover_speeds(),
            [0.0; 3],
            0.002,
            Model::Rigid,
            Integrator::Euler,
        );
    }
    // At 1 m the gain is 1 + 3e-5: a slow climb of under 2 cm in a second.
    assert!(s.p[2] > 1.0 && s.p[2] < 1.02, "{}", s.p[2]);
}
