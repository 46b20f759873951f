//! Physics steps per second of `QuadBatch::step` for N in {1, 64, 4096, 65536}, 1 and 2
//! threads, each integrator (`cargo bench -p quad-sim --bench physics`). Throughput is reported
//! in physics steps (instances x substeps) per second.

use criterion::{criterion_main, BenchmarkId, Criterion, Throughput};
use quad_sim::{Integrator, Model, QuadBatch, QuadParams};
use std::time::Duration;

const SUBSTEPS: usize = 10;
/// Calls between resets to hover (see the bench loop).
const RESET_EVERY: usize = 2000;

fn physics(c: &mut Criterion) {
    let p = QuadParams::generic();
    for integ in [Integrator::Euler, Integrator::Rk4] {
        let mut g = c.benchmark_group(format!("physics/{integ}"));
        g.measurement_time(Duration::from_secs(2))
            .warm_up_time(Duration::from_millis(500))
            .sample_size(20);
        for threads in [1usize, 2] {
            for n in [1usize, 64, 4096, 65536] {
                let mut b = QuadBatch::new(&p, n, 0.002, Model::Rigid, integ, threads).unwrap();
                // Slightly off-hover commands so the attitude actually moves.
                for i in 0..n {
                    let w = p.hover_speed();
                    let d = 1.0 + 1e-3 * (i % 7) as f64;
                    b.set_command(i, [w * d, -w, w, -w / d]).unwrap();
                }
                g.throughput(Throughput::Elements((n * SUBSTEPS) as u64));
                // Back to hover every RESET_EVERY calls (40 s simulated): held for a whole
                // criterion run, the off-hover commands spin a small batch up until its
                // lanes take the exact exponential or diverge, so that N = 64 measured
                // diverged states rather than flight.
                let mut calls = 0usize;
                g.bench_with_input(
                    BenchmarkId::new(format!("{threads}t"), n),
                    &n,
                    |bench, _| {
                        bench.iter(|| {
                            calls += 1;
                            if calls % RESET_EVERY == 0 {
                                for i in 0..n {
                                    let c = b.command(i);
                                    b.reset_env(i).unwrap();
                                    b.set_command(i, c).unwrap();
                                }
                            }
                            b.step(SUBSTEPS)
                        })
                    },
                );
            }
        }
        g.finish();
    }
}

#[allow(missing_docs)]
mod group {
    criterion::criterion_group!(benches, super::physics);
}
use group::benches;
criterion_main!(benches);
