//! One PPO epoch over a 16384-row rollout in minibatches of 2048, for the `[64, 64]` tanh
//! actor and critic of the hover recipes, on 1 and 2 threads.

use criterion::{criterion_main, BenchmarkId, Criterion, Throughput};
use quad_learn::{ActorCritic, Hyper, Learner, Mlp, Rollout};

fn data(n: usize, od: usize, ad: usize) -> [Vec<f32>; 5] {
    let wave = |k: usize, s: f32| (0..k).map(|i| ((i as f32) * s).sin()).collect::<Vec<_>>();
    [
        wave(n * od, 0.37),
        wave(n * ad, 0.11),
        wave(n, 0.05).iter().map(|x| x - 3.0).collect(),
        wave(n, 0.71),
        wave(n, 0.23),
    ]
}

fn bench(c: &mut Criterion) {
    let (od, ad, n) = (28, 4, 16384);
    let net = ActorCritic::new(Mlp::new(&[od, 64, 64, ad]), Mlp::new(&[od, 64, 64, 1])).unwrap();
    let [obs, actions, logp_old, advantages, returns] = data(n, od, ad);
    let rollout = Rollout {
        obs: &obs,
        actions: &actions,
        logp_old: &logp_old,
        advantages: &advantages,
        returns: &returns,
    };
    let hyper = Hyper {
        learning_rate: 1e-6,
        n_epochs: 1,
        batch_size: 2048,
        ..Hyper::default()
    };
    let mut group = c.benchmark_group("ppo_epoch");
    group.throughput(Throughput::Elements(n as u64));
    for threads in [1, 2] {
        let mut learner = Learner::new(net.clone(), threads, 1e-5).unwrap();
        let mut params: Vec<f32> = (0..net.n_params())
            .map(|i| ((i as f32) * 0.013).sin() * 0.1)
            .collect();
        group.bench_with_input(BenchmarkId::new("threads", threads), &threads, |b, _| {
            b.iter(|| learner.update(&mut params, &rollout, &hyper, 7))
        });
    }
    group.finish();
}

#[allow(missing_docs)]
mod group {
    criterion::criterion_group!(benches, super::bench);
}
use group::benches;
criterion_main!(benches);
