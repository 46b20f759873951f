//! The motor model (thrust curve, voltage cap, battery) against closed forms, the Crazyflie's
//! published figures, the SIMD kernel against the scalar reference with it on, and
//! thread-count independence.

use quad_sim::dynamics::{rotor_squares, thrust_torque, Coeffs};
use quad_sim::motor::{curve_factor, open_circuit_voltage};
use quad_sim::params::RPM;
use quad_sim::{step_single_charged, Integrator, Model, QuadBatch, QuadParams, State};

const INTEGRATORS: [Integrator; 2] = [Integrator::Euler, Integrator::Rk4];

/// The Crazyflie with only the thrust curve on.
fn curved() -> QuadParams {
    QuadParams {
        thrust_curve: quad_sim::motor::CRAZYFLIE_THRUST_CURVE,
        ..QuadParams::crazyflie()
    }
}

#[test]
fn thrust_at_a_known_speed_with_the_curve() {
    // F = k2 (1 + c1 x + c2 x^2) / (1 + c1 + c2) w^2 per rotor, and k2 w_max^2 at x = 1.
    let p = curved();
    let [c1, c2] = p.thrust_curve;
    let c = Coeffs::new(&p, 0.002);
    for w in [0.25 * p.max_motor_speed, p.hover_speed(), p.max_motor_speed] {
        let x = w / p.max_motor_speed;
        let want = p.k2 * (1.0 + c1 * x + c2 * x * x) / (1.0 + c1 + c2) * w * w;
        let (t, tau) = thrust_torque(&c, rotor_squares::<f64, true>(&c, [w, 0.0, 0.0, 0.0]));
        assert!((t - want).abs() <= 1e-15 * want, "w = {w}: {t} vs {want}");
        assert!((p.rotor_thrust(w) - want).abs() <= 1e-15 * want);
        // The reaction torque follows the same factor.
        let yaw = -p.k1 * want / p.k2;
        assert!(
            (tau[2] - yaw).abs() <= 1e-14 * yaw.abs(),
            "{} vs {yaw}",
            tau[2]
        );
    }
    let wm = p.max_motor_speed;
    assert!((p.rotor_thrust(wm) - p.max_rotor_thrust()).abs() < 1e-17);
    // Off: the factor is exactly 1.
    let off = Coeffs::new(&QuadParams::crazyflie(), 0.002);
    let w = [1234.5, -2000.0, 3.0, -0.0];
    assert_eq!(
        rotor_squares::<f64, true>(&off, w),
        rotor_squares::<f64, false>(&off, w)
    );
}

#[test]
fn the_curve_hovers_at_its_own_hover_speed() {
    let p = curved();
    let wh = p.hover_speed();
    assert!((4.0 * p.rotor_thrust(wh) - p.hover_thrust()).abs() < 1e-13);
    for integ in INTEGRATORS {
        let mut s = QuadBatch::hover_state(&p);
        let mut q = 1.0;
        let (m, dt) = (Model::Rigid, 0.002);
        for _ in 0..500 {
            step_single_charged(&p, &mut s, &mut q, p.hover_speeds(), [0.0; 3], dt, m, integ);
        }
        assert!(s.p.iter().all(|x| x.abs() < 1e-9), "{integ}: {:?}", s.p);
        assert_eq!(q, 1.0, "no capacity, no drain");
    }
}

#[test]
fn speed_cap_at_a_known_voltage() {
    // No sag (R = 0): at charge 0.5 the terminal voltage is V_oc(0.5) = 3.92 V, and a full
    // command reaches exactly K_v * 3.92 V.
    let p = QuadParams {
        battery_resistance: 0.0,
        ..QuadParams::crazyflie_full()
    };
    let v = open_circuit_voltage(&p.battery_ocv, 0.5);
    assert!((v - 3.92).abs() < 1e-12);
    let cap = p.motor_kv * v;
    assert!(cap < p.max_motor_speed);
    assert_eq!(p.reachable_speed(v), cap);
    for integ in INTEGRATORS {
        let mut s = QuadBatch::hover_state(&p);
        let mut q = 0.5;
        let full = p.hover_speeds().map(|w| w.signum() * p.max_motor_speed);
        step_single_charged(
            &p,
            &mut s,
            &mut q,
            full,
            [0.0; 3],
            1e-6,
            Model::Rigid,
            integ,
        );
        for w in s.m {
            assert!(
                (w.abs() - cap).abs() <= 1e-12 * cap,
                "{integ}: {w} vs {cap}"
            );
        }
        // Below the cap a command passes unchanged.
        let low = p.hover_speeds();
        step_single_charged(&p, &mut s, &mut q, low, [0.0; 3], 1e-6, Model::Rigid, integ);
        assert_eq!(s.m, low);
    }
    // At full charge the cap is max_motor_speed (4.2 V), so the preset's limit is unchanged.
    let full = p.motor_kv * open_circuit_voltage(&p.battery_ocv, 1.0);
    assert!((full - p.max_motor_speed).abs() < 1e-9);
}

#[test]
fn sag_at_a_known_current() {
    // The batch's terminal voltage and current satisfy V = V_oc - I R at the hover load.
    let p = QuadParams::crazyflie_full();
    let mut b = QuadBatch::new(&p, 3, 0.002, Model::Rigid, Integrator::Euler, 1).unwrap();
    b.set_charge(1, 0.3).unwrap();
    let (v, i) = b.battery_voltage(1);
    let v_oc = open_circuit_voltage(&p.battery_ocv, 0.3);
    assert!((v - (v_oc - i * p.battery_resistance)).abs() < 1e-14, "{v}");
    // Hover draws P = P0 + kappa M g.
    let power = p.power_draw[0] + p.power_draw[1] * p.hover_thrust();
    assert!(
        (v * i - power).abs() < 1e-12 * power,
        "{} vs {power}",
        v * i
    );
}

#[test]
fn charge_after_a_known_constant_current_for_a_known_time() {
    // A flat open-circuit voltage and no resistance hold V, and so I = P / V, constant at
    // hover: q(t) = 1 - I t / C.
    let p = QuadParams {
        battery_ocv: [3.7; 11],
        battery_resistance: 0.0,
        motor_kv: 0.0,
        thrust_curve: [0.0; 2],
        ..QuadParams::crazyflie_full()
    };
    let power = p.power_draw[0] + p.power_draw[1] * p.hover_thrust();
    let current = power / 3.7;
    let (dt, steps) = (0.002, 30_000);
    for integ in INTEGRATORS {
        let mut b = QuadBatch::new(&p, 9, dt, Model::Rigid, integ, 1).unwrap();
        for _ in 0..steps / 10 {
            b.step(10);
        }
        let want = 1.0 - current * (steps as f64 * dt) / p.battery_capacity;
        for i in 0..9 {
            let q = b.charge(i);
            assert!((q - want).abs() < 1e-12, "{integ}: {q} vs {want}");
        }
        assert!(want < 0.9, "the battery drained: {want}");
        b.reset_env(4).unwrap();
        assert_eq!(b.charge(4), 1.0, "a reset refills the battery");
    }
}

#[test]
fn crazyflie_full_hover_speed_and_thrust_to_weight_match_published_figures() {
    let p = QuadParams::crazyflie_full();
    p.validate().unwrap();
    // Foerster's 14,468 RPM hover; the curve, anchored at max_motor_speed, lowers the
    // coefficient at hover a little, so the speed rises by a few percent.
    let rpm = p.hover_speed() / RPM;
    assert!((rpm / 14_468.0 - 1.0).abs() < 0.03, "hover {rpm} RPM");
    // gym-pybullet-drones' cf2x thrust2weight 2.25, on a full battery at no load.
    let wf = p.reachable_speed(open_circuit_voltage(&p.battery_ocv, 1.0));
    let twr = 4.0 * p.rotor_thrust(wf) / p.hover_thrust();
    assert!((twr - 2.25).abs() < 0.01, "thrust-to-weight {twr}");
    // Curve shape: Bitcraze's table has 7.9 g and 46.0 g (four rotors) at 9,374 and 21,692
    // RPM; the least-squares fit leaves each row a small residual, so their ratio is kept to
    // within 5%.
    let k = |rpm: f64| curve_factor(p.thrust_curve, p.max_motor_speed, rpm * RPM);
    let measured = (7.9 / 9_374f64.powi(2)) / (46.0 / 21_692f64.powi(2));
    assert!((k(9_374.0) / k(21_692.0) / measured - 1.0).abs() < 0.05);
}

#[test]
fn crazyflie_full_hovers_about_the_published_seven_minutes() {
    // Bitcraze gives the Crazyflie 2.1 "up to 7 minutes" of flight: hovering at its hover
    // speed, the battery's sagging voltage keeps the speed within reach for about that long.
    let p = QuadParams::crazyflie_full();
    let (wh, dt) = (p.hover_speed(), 0.01);
    let (mut q, mut t) = (1.0, 0.0);
    loop {
        let (v, i) = p.battery_voltage(q, p.hover_speeds());
        if p.reachable_speed(v) < wh {
            break;
        }
        q -= i * dt / p.battery_capacity;
        t += dt;
    }
    assert!((t / 60.0 - 7.0).abs() < 1.0, "{} min", t / 60.0);
}

fn cmd_for(i: usize, k: usize, w: f64) -> [f64; 4] {
    let f = |j: usize| 1.0 + 0.6 * (((i * 7 + k * 13 + j * 5) % 17) as f64 / 17.0 - 0.5);
    [w * f(0), -w * f(1), w * f(2), -w * f(3)]
}

#[test]
fn simd_path_matches_scalar_reference_bitwise_with_the_motor_model() {
    // Every effect on, motor lag too; lanes 5 and 6 spin fast enough to take the exact redo.
    let p = QuadParams {
        motor_time_constant: [0.02; 4],
        ..QuadParams::crazyflie_full()
    };
    let wh = p.hover_speed();
    for integ in INTEGRATORS {
        let mut b = QuadBatch::new(&p, 11, 0.002, Model::Rigid, integ, 1).unwrap();
        let mut refs: Vec<(State<f64>, f64)> = (0..11)
            .map(|i| {
                let mut s = QuadBatch::hover_state(&p);
                s.p[2] = 0.01 * i as f64;
                s.w = if i == 5 || i == 6 {
                    [60.0, -40.0, 30.0]
                } else {
                    [0.0; 3]
                };
                b.set_state(i, &s).unwrap();
                b.set_charge(i, 0.2 + 0.07 * i as f64).unwrap();
                (s, 0.2 + 0.07 * i as f64)
            })
            .collect();
        for k in 0..60 {
            for (i, (s, q)) in refs.iter_mut().enumerate() {
                let cmd = cmd_for(i, k, wh);
                b.set_command(i, cmd).unwrap();
                for _ in 0..5 {
                    step_single_charged(&p, s, q, cmd, [0.0; 3], 0.002, Model::Rigid, integ);
                }
            }
            b.step(5);
            for (i, (s, q)) in refs.iter().enumerate() {
                assert_eq!(b.state(i), *s, "{integ}: env {i}, step {k}");
                assert_eq!(b.charge(i).to_bits(), q.to_bits(), "{integ}: env {i}");
            }
        }
        assert!(refs[0].1 < 0.2, "the battery drained");
    }
}

#[test]
fn same_trajectory_and_charge_at_any_thread_count() {
    let p = QuadParams::crazyflie_full();
    let wh = p.hover_speed();
    let run = |threads: usize| {
        let n = 700;
        let mut b = QuadBatch::new(&p, n, 0.002, Model::Rigid, Integrator::Euler, threads).unwrap();
        for k in 0..50 {
            for i in 0..n {
                b.set_command(i, cmd_for(i, k, wh)).unwrap();
            }
            b.step(4);
        }
        let mut q = vec![0.0; n];
        b.read_charge(&mut q);
        let s: Vec<State<f64>> = (0..n).map(|i| b.state(i)).collect();
        (s, q.iter().map(|x| x.to_bits()).collect::<Vec<_>>())
    };
    let one = run(1);
    assert_eq!(one, run(2));
    assert_eq!(one, run(3));
}

#[test]
fn set_charge_rejects_values_outside_zero_to_one() {
    let p = QuadParams::crazyflie_full();
    let mut b = QuadBatch::new(&p, 2, 0.002, Model::Rigid, Integrator::Euler, 1).unwrap();
    for bad in [-0.1, 1.5, f64::NAN] {
        let e = b.set_charge(0, bad).unwrap_err().to_string();
        assert!(
            e.starts_with("charge: expected a state of charge in [0, 1]"),
            "{e}"
        );
    }
    assert!(b.set_charge(2, 0.5).is_err());
    assert_eq!(b.charge(0), 1.0);
}
