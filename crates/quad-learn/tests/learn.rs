//! The learner's gradients against finite differences, its Adam step against the closed
//! form of a first step, and its independence of the thread count.

use quad_learn::{Activations, ActorCritic, Adam, Hyper, Learner, Mlp, Rollout};

fn wave(n: usize, s: f32, phase: f32) -> Vec<f32> {
    (0..n).map(|i| ((i as f32) * s + phase).sin()).collect()
}

fn hyper() -> Hyper {
    Hyper {
        learning_rate: 1e-3,
        n_epochs: 3,
        batch_size: 600,
        ent_coef: 0.01,
        ..Hyper::default()
    }
}

#[test]
fn mlp_gradient_matches_finite_differences() {
    let mlp = Mlp::new(&[3, 5, 4, 2]);
    let rows = 7;
    let x = wave(rows * 3, 0.7, 0.1);
    let d_out = wave(rows * 2, 0.3, 0.5);
    let params = wave(mlp.n_params(), 0.9, 0.2)
        .iter()
        .map(|p| 0.6 * p)
        .collect::<Vec<_>>();
    let objective = |p: &[f32]| -> f64 {
        let mut acts = Activations::default();
        let out = mlp.forward(p, &x, &mut acts);
        out.iter()
            .zip(&d_out)
            .map(|(o, d)| f64::from(*o) * f64::from(*d))
            .sum()
    };
    let mut acts = Activations::default();
    mlp.forward(&params, &x, &mut acts);
    let mut grad = vec![0.0; mlp.n_params()];
    mlp.backward(&params, &x, &mut acts, &d_out, &mut grad);
    for i in 0..params.len() {
        let h = 1e-2;
        let (mut up, mut down) = (params.clone(), params.clone());
        up[i] += h;
        down[i] -= h;
        let fd = (objective(&up) - objective(&down)) / (2.0 * f64::from(h));
        let err = (fd - f64::from(grad[i])).abs();
        assert!(
            err < 2e-3 * (1.0 + fd.abs()),
            "param {i}: {fd} vs {}",
            grad[i]
        );
    }
}

#[test]
fn tanh_matches_std_to_float_rounding() {
    for i in -2000..=2000 {
        let x = i as f32 * 0.005;
        let mut v = [x - 0.25];
        quad_learn::mlp::bias_tanh(&mut v, &[0.25]);
        assert!((v[0] - x.tanh()).abs() <= 6.0 * f32::EPSILON, "tanh({x})");
    }
}

struct Data {
    obs: Vec<f32>,
    actions: Vec<f32>,
    logp_old: Vec<f32>,
    advantages: Vec<f32>,
    returns: Vec<f32>,
}

impl Data {
    fn new(n: usize, od: usize, ad: usize) -> Self {
        Self {
            obs: wave(n * od, 0.37, 0.0),
            actions: wave(n * ad, 0.11, 1.0).iter().map(|a| 0.3 * a).collect(),
            // Near the log-density of the actions, so ratios straddle the clip range.
            logp_old: wave(n, 0.05, 2.0).iter().map(|x| 0.6 * x + 1.0).collect(),
            advantages: wave(n, 0.71, 0.3),
            returns: wave(n, 0.23, 0.7),
        }
    }

    fn rollout(&self) -> Rollout<'_> {
        Rollout {
            obs: &self.obs,
            actions: &self.actions,
            logp_old: &self.logp_old,
            advantages: &self.advantages,
            returns: &self.returns,
        }
    }
}

fn net(od: usize, ad: usize) -> ActorCritic {
    ActorCritic::new(Mlp::new(&[od, 16, 16, ad]), Mlp::new(&[od, 16, 16, 1])).unwrap()
}

fn start_params(net: &ActorCritic) -> Vec<f32> {
    let mut p: Vec<f32> = wave(net.n_params(), 0.013, 0.4)
        .iter()
        .map(|x| 0.3 * x)
        .collect();
    let (_, _, log_std) = net.ranges();
    p[log_std].iter_mut().for_each(|l| *l = -1.0);
    p
}

#[test]
fn ppo_gradient_matches_finite_differences() {
    let (od, ad, n) = (5, 2, 300);
    let net = net(od, ad);
    let data = Data::new(n, od, ad);
    let params = start_params(&net);
    let mut learner = Learner::new(net.clone(), 1, 1e-5).unwrap();
    let h = hyper();
    let (_, grad) = learner.loss_and_gradient(&params, &data.rollout(), &h);
    let mut checked = 0;
    for i in (0..params.len())
        .step_by(7)
        .chain(params.len() - ad..params.len())
    {
        let eps = 1e-3;
        let (mut up, mut down) = (params.clone(), params.clone());
        up[i] += eps;
        down[i] -= eps;
        let (lu, _) = learner.loss_and_gradient(&up, &data.rollout(), &h);
        let (ld, _) = learner.loss_and_gradient(&down, &data.rollout(), &h);
        let fd = (lu - ld) / (2.0 * f64::from(eps));
        let err = (fd - f64::from(grad[i])).abs();
        assert!(
            err < 5e-3 * (1.0 + fd.abs()),
            "param {i}: {fd} vs {}",
            grad[i]
        );
        checked += 1;
    }
    assert!(checked > 50);
}

#[test]
fn first_adam_step_moves_each_parameter_by_lr() {
    let mut adam = Adam::new(3, 1e-8);
    let mut p = vec![1.0f32, 2.0, 3.0];
    adam.step(&mut p, &[0.5, -2.0, 1e-3], 0.1);
    // After bias correction m / sqrt(v) = sign(g) on the first step.
    let want = [0.9f32, 2.1, 2.9];
    for (a, b) in p.iter().zip(want) {
        assert!((a - b).abs() < 1e-5, "{a} vs {b}");
    }
}

#[test]
fn update_is_bitwise_the_same_on_any_thread_count() {
    let (od, ad, n) = (6, 3, 1900);
    let net = net(od, ad);
    let data = Data::new(n, od, ad);
    let results: Vec<(Vec<f32>, f64)> = [1, 2, 3]
        .into_iter()
        .map(|threads| {
            let mut learner = Learner::new(net.clone(), threads, 1e-5).unwrap();
            let mut params = start_params(&net);
            let stats = learner.update(&mut params, &data.rollout(), &hyper(), 11);
            assert_eq!(stats.minibatches, 9);
            (params, stats.policy_loss)
        })
        .collect();
    for r in &results[1..] {
        assert_eq!(r.0, results[0].0);
        assert_eq!(r.1.to_bits(), results[0].1.to_bits());
    }
    assert_ne!(
        results[0].0,
        start_params(&net),
        "the update changed nothing"
    );
}

#[test]
fn act_is_bitwise_the_same_on_any_thread_count() {
    let (od, ad) = (6, 3);
    let net = net(od, ad);
    let params = start_params(&net);
    // Fewer rows than a split needs, an even split and an uneven one.
    for rows in [5, 256, 301] {
        let obs = wave(rows * od, 0.37, 0.2);
        let noise = wave(rows * ad, 0.91, 1.3);
        let results: Vec<[Vec<f32>; 3]> = [1, 2, 3]
            .into_iter()
            .map(|threads| {
                let mut learner = Learner::new(net.clone(), threads, 1e-5).unwrap();
                let mut out = [vec![0.0; rows * ad], vec![0.0; rows], vec![0.0; rows]];
                let [a, v, l] = &mut out;
                learner.act(&params, &obs, Some(&noise), a, v, l);
                out
            })
            .collect();
        for r in &results[1..] {
            assert_eq!(r, &results[0], "{rows} rows");
        }
        // Each row's action is its own mean plus its own noise: a row's output does not
        // depend on the other rows.
        let mut one = Learner::new(net.clone(), 1, 1e-5).unwrap();
        let last = rows - 1;
        let (mut a, mut v, mut l) = (vec![0.0; ad], vec![0.0; 1], vec![0.0; 1]);
        one.act(
            &params,
            &obs[last * od..],
            Some(&noise[last * ad..]),
            &mut a,
            &mut v,
            &mut l,
        );
        assert_eq!(a, results[0][0][last * ad..]);
        assert_eq!(v[0], results[0][1][last]);
        assert_eq!(l[0], results[0][2][last]);
    }
}

/// Data of `n` rows, start parameters and a one-thread learner for a 5-input, 2-action net.
fn setup(n: usize) -> (Data, Vec<f32>, Learner) {
    let net = net(5, 2);
    let learner = Learner::new(net.clone(), 1, 1e-5).unwrap();
    (Data::new(n, 5, 2), start_params(&net), learner)
}

#[test]
fn the_update_lowers_the_loss_it_steps_on() {
    let n = 1200;
    let (data, mut params, mut learner) = setup(n);
    let h = Hyper {
        batch_size: n,
        n_epochs: 20,
        ..hyper()
    };
    let (before, _) = learner.loss_and_gradient(&params, &data.rollout(), &h);
    learner.update(&mut params, &data.rollout(), &h, 3);
    let (after, _) = learner.loss_and_gradient(&params, &data.rollout(), &h);
    assert!(after < before - 1e-3, "{before} -> {after}");
}

#[test]
fn target_kl_stops_the_update_before_a_large_step() {
    let n = 1200;
    let (data, mut params, mut learner) = setup(n);
    let h = Hyper {
        target_kl: Some(1e-9),
        ..hyper()
    };
    let stats = learner.update(&mut params, &data.rollout(), &h, 3);
    assert_eq!(stats.minibatches, 0);
    assert_eq!(params, start_params(learner.net()));
}
