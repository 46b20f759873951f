//! Accuracy of each integrator at the env's physics step: `cargo run --release --example accuracy`.
//!
//! Flies 64 quadcopters for 5 s under random piecewise-constant motor commands (held for
//! 10 ms, as at 100 Hz control) and compares each integrator, at several `dt`, with RK4 at
//! `dt = 1e-5 s`. Prints the worst position (m) and attitude (Frobenius) error over the
//! batch. The seed is fixed so the figures are reproducible.

use quad_sim::so3::orthonormality_error;
use quad_sim::{step_single, Integrator, Model, QuadBatch, QuadParams, State};
use rand::{Rng, SeedableRng};

fn fly(p: &QuadParams, cmds: &[[f64; 4]], dt: f64, integ: Integrator) -> State<f64> {
    let per = (0.01 / dt).round() as usize;
    let mut s = QuadBatch::hover_state(p);
    s.p[2] = 2.0;
    for c in cmds {
        for _ in 0..per {
            step_single(p, &mut s, *c, [0.0; 3], dt, Model::Rigid, integ);
        }
    }
    s
}

fn main() {
    let p = QuadParams::generic();
    let wh = p.hover_speed();
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(7);
    let runs: Vec<Vec<[f64; 4]>> = (0..64)
        .map(|_| {
            (0..500)
                .map(|_| {
                    let f =
                        |r: &mut rand_pcg::Pcg64Mcg| wh * (1.0 + 0.03 * (r.random::<f64>() - 0.5));
                    [f(&mut rng), -f(&mut rng), f(&mut rng), -f(&mut rng)]
                })
                .collect()
        })
        .collect();
    let refs: Vec<State<f64>> = runs
        .iter()
        .map(|c| fly(&p, c, 1e-5, Integrator::Rk4))
        .collect();
    println!(
        "| integrator | dt (ms) | max position error (m) | max attitude error | max R^T R - I |"
    );
    println!("|---|---|---|---|---|");
    for integ in [Integrator::Euler, Integrator::Rk4] {
        for dt in [0.01, 0.005, 0.002, 0.001] {
            let (mut ep, mut er, mut eo) = (0.0f64, 0.0f64, 0.0f64);
            for (c, r) in runs.iter().zip(&refs) {
                let s = fly(&p, c, dt, integ);
                let dp = (0..3)
                    .map(|k| (s.p[k] - r.p[k]).powi(2))
                    .sum::<f64>()
                    .sqrt();
                let dr = (0..9)
                    .map(|k| (s.r[k] - r.r[k]).powi(2))
                    .sum::<f64>()
                    .sqrt();
                ep = ep.max(dp);
                er = er.max(dr);
                eo = eo.max(orthonormality_error(&s.r));
            }
            println!(
                "| {integ} | {} | {ep:.2e} | {er:.2e} | {eo:.1e} |",
                dt * 1e3
            );
        }
    }
}
