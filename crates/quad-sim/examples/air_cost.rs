//! Physics steps per second of `QuadBatch::step` with each air and motor effect off and on:
//! `cargo run --release -p quad-sim --example air_cost [N] [reps]` (N = 4096, one thread,
//! 10 substeps, both integrators, the Crazyflie near the ground so the ground effect acts).
//!
//! Prints one line per (integrator, setting): the median over `reps` (default 7) of the best
//! of 10 runs of 20 calls each, in millions of physics steps per second.

use quad_sim::{Integrator, Model, QuadBatch, QuadParams};
use std::time::Instant;

const SUBSTEPS: usize = 10;

fn settings() -> Vec<(&'static str, QuadParams)> {
    let off = QuadParams::crazyflie();
    let aero = QuadParams::crazyflie_aero();
    let full = QuadParams::crazyflie_full();
    vec![
        ("off", off.clone()),
        (
            "body drag",
            QuadParams {
                drag: [1e-3; 3],
                ..off.clone()
            },
        ),
        (
            "ground effect",
            QuadParams {
                ground_effect: aero.ground_effect,
                ..off.clone()
            },
        ),
        (
            "rotor drag",
            QuadParams {
                rotor_drag: aero.rotor_drag,
                ..off.clone()
            },
        ),
        ("all air (crazyflie_aero)", aero),
        (
            "thrust curve",
            QuadParams {
                thrust_curve: full.thrust_curve,
                ..off.clone()
            },
        ),
        (
            "voltage cap",
            QuadParams {
                motor_kv: full.motor_kv,
                ..off.clone()
            },
        ),
        (
            "battery",
            QuadParams {
                battery_capacity: full.battery_capacity,
                ..off.clone()
            },
        ),
        ("all (crazyflie_full)", full),
    ]
}

fn rate(p: &QuadParams, n: usize, integ: Integrator) -> f64 {
    let mut b = QuadBatch::new(p, n, 0.002, Model::Rigid, integ, 1).unwrap();
    let w = p.hover_speed();
    for i in 0..n {
        let mut s = QuadBatch::hover_state(p);
        s.p[2] = 0.03 + 1e-4 * (i % 64) as f64;
        s.v = [0.5, -0.3, 0.0];
        b.set_state(i, &s).unwrap();
        let d = 1.0 + 1e-3 * (i % 7) as f64;
        b.set_command(i, [w * d, -w, w, -w / d]).unwrap();
    }
    let mut best = f64::INFINITY;
    for _ in 0..10 {
        let t = Instant::now();
        for _ in 0..20 {
            b.step(SUBSTEPS);
        }
        best = best.min(t.elapsed().as_secs_f64());
    }
    (20 * n * SUBSTEPS) as f64 / best
}

fn main() {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().map_or(4096, |a| a.parse().unwrap());
    let reps: usize = args.next().map_or(7, |a| a.parse().unwrap());
    for integ in [Integrator::Euler, Integrator::Rk4] {
        for (name, p) in settings() {
            let mut rates: Vec<f64> = (0..reps).map(|_| rate(&p, n, integ)).collect();
            rates.sort_by(f64::total_cmp);
            let median = rates[reps / 2];
            println!("{integ} {name}: {:.2} M physics steps/s", median / 1e6);
        }
    }
}
