//! Exact start states (`VecEnvCore::reset_from`): the first observation is the state given,
//! stepping from it is stepping a `QuadBatch` from the same state, every other draw is that
//! of a plain reset, and bad input changes nothing.

mod common;

use common::Env;
use quad_sim::env::{
    ActionMode, AutoReset, DomainRandomization, EnvConfig, GivenStart, VecEnvCore,
};
use quad_sim::so3::exp_exact;
use quad_sim::{QuadBatch, State};

const N: usize = 20;

fn cfg() -> EnvConfig {
    EnvConfig {
        action_mode: ActionMode::RadS,
        motor_time_constant: Some([0.02; 4]),
        domain_randomization: DomainRandomization::uniform(0.1),
        wind_speed: [1.0, 2.0],
        ..EnvConfig::default()
    }
}

/// Instances reset: every third.
fn mask() -> Vec<bool> {
    (0..N).map(|i| i % 3 == 0).collect()
}

/// The start state of the `j`-th instance reset: tilted, moving, spinning.
fn start(j: usize) -> State<f64> {
    let x = j as f64;
    State {
        p: [0.1 * x, -0.2, 1.5 + 0.01 * x],
        v: [0.3, 0.1 * x, -0.2],
        r: exp_exact([0.2, -0.1 * x / 7.0, 0.5 + x]),
        w: [0.5, -0.25 * x / 7.0, 1.0],
        m: [700.0, -650.0 - x, 720.0, -680.0],
    }
}

/// Rows of the `k` start states' part `f`.
fn rows(k: usize, f: impl Fn(&State<f64>) -> Vec<f64>) -> Vec<f64> {
    (0..k).flat_map(|j| f(&start(j))).collect()
}

struct Parts {
    p: Vec<f64>,
    v: Vec<f64>,
    r: Vec<f64>,
    w: Vec<f64>,
    m: Vec<f64>,
}

impl Parts {
    fn new(k: usize) -> Self {
        Self {
            p: rows(k, |s| s.p.to_vec()),
            v: rows(k, |s| s.v.to_vec()),
            r: rows(k, |s| s.r.to_vec()),
            w: rows(k, |s| s.w.to_vec()),
            m: rows(k, |s| s.m.to_vec()),
        }
    }

    fn given(&self, motors: bool) -> GivenStart<'_> {
        GivenStart {
            position: Some(&self.p),
            velocity: Some(&self.v),
            rotation: Some(&self.r),
            body_rates: Some(&self.w),
            motor_speeds: motors.then_some(&self.m[..]),
        }
    }
}

#[test]
fn the_first_observation_is_the_state_given() {
    let mut e = Env::new(cfg(), N, AutoReset::NextStep, 2);
    e.reset(1);
    let before: Vec<State<f64>> = (0..N).map(|i| e.core.state(i)).collect();
    let m = mask();
    let k = m.iter().filter(|&&b| b).count();
    let parts = Parts::new(k);
    e.core
        .reset_from(Some(4), Some(&m), &parts.given(true), &mut e.obs)
        .unwrap();
    let target = EnvConfig::default().target;
    let mut j = 0;
    for i in 0..N {
        let s = e.core.state(i);
        if !m[i] {
            assert_eq!(s, before[i], "instance {i} was not reset");
            continue;
        }
        let want = start(j);
        assert_eq!(s, want, "instance {i}");
        let o = e.row(i);
        for c in 0..3 {
            assert_eq!(o[c], (want.p[c] - target[c]) as f32);
            assert_eq!(o[3 + c], want.v[c] as f32);
            assert_eq!(o[15 + c], want.w[c] as f32);
        }
        for c in 0..9 {
            assert_eq!(o[6 + c], want.r[c] as f32);
        }
        assert_eq!(e.core.command(i), want.m, "the given speeds are held");
        j += 1;
    }
}

#[test]
fn stepping_from_a_given_state_is_stepping_a_batch_from_it() {
    let c = cfg();
    let mut e = Env::new(c.clone(), N, AutoReset::NextStep, 1);
    let parts = Parts::new(N);
    e.core
        .reset_from(Some(9), None, &parts.given(false), &mut e.obs)
        .unwrap();
    let actions: Vec<f32> = (0..N)
        .flat_map(|i| [600.0 + i as f32, -700.0, 710.0, -650.0 - i as f32])
        .collect();
    let starts: Vec<State<f64>> = (0..N).map(|i| e.core.state(i)).collect();
    let forces: Vec<[f64; 3]> = (0..N).map(|i| e.core.external_force(i)).collect();
    assert!(forces.iter().all(|f| *f == [0.0; 3]));
    e.step(&actions);
    for i in 0..N {
        let p = e.core.params_of(i).unwrap().clone();
        let mut b = QuadBatch::new(&p, 1, c.physics_dt(), c.model, c.integrator, 1).unwrap();
        b.set_state(0, &starts[i]).unwrap();
        b.set_external_force(0, e.core.external_force(i)).unwrap();
        let cmd: Vec<f64> = actions[4 * i..4 * i + 4]
            .iter()
            .map(|&a| a as f64)
            .collect();
        b.step_with_commands(&cmd, c.substeps).unwrap();
        assert_eq!(b.state(0), e.core.state(i), "instance {i}");
    }
}

#[test]
fn every_other_draw_is_that_of_a_plain_reset() {
    let mut plain = Env::new(cfg(), N, AutoReset::NextStep, 1);
    let mut given = Env::new(cfg(), N, AutoReset::NextStep, 3);
    plain.reset(11);
    let parts = Parts::new(N);
    let only_position = GivenStart {
        position: Some(&parts.p),
        ..GivenStart::default()
    };
    given
        .core
        .reset_from(Some(11), None, &only_position, &mut given.obs)
        .unwrap();
    assert_eq!(plain.wind(), given.wind());
    for i in 0..N {
        assert_eq!(plain.core.params_of(i), given.core.params_of(i));
        let (a, b) = (plain.core.state(i), given.core.state(i));
        assert_eq!((a.v, a.r, a.w, a.m), (b.v, b.r, b.w, b.m), "drawn parts");
        assert_eq!(b.p, start(i).p);
    }
    // And the streams go on alike: the gusts and the next episode's draws.
    for _ in 0..3 {
        plain.step_all([700.0, -700.0, 700.0, -700.0]);
        given.step_all([700.0, -700.0, 700.0, -700.0]);
    }
    assert_eq!(plain.wind(), given.wind());
    plain.reset_mask(&[true; N]);
    given.reset_mask(&[true; N]);
    assert_eq!(plain.obs, given.obs);
}

#[test]
fn bad_parts_name_themselves_and_change_nothing() {
    let mut e = Env::new(cfg(), N, AutoReset::NextStep, 1);
    e.reset(2);
    let obs = e.obs.clone();
    let states: Vec<State<f64>> = (0..N).map(|i| e.core.state(i)).collect();
    let m = mask();
    let k = m.iter().filter(|&&b| b).count();
    let mut parts = Parts::new(k);
    let fail = |g: &GivenStart<'_>, want: &str, core: &mut VecEnvCore| {
        let mut out = vec![0.0f32; obs.len()];
        let err = core
            .reset_from(Some(3), Some(&m), g, &mut out)
            .unwrap_err()
            .to_string();
        assert!(err.starts_with(want), "{err}");
    };
    let short = &parts.v[..3 * (k - 1)];
    fail(
        &GivenStart {
            velocity: Some(short),
            ..GivenStart::default()
        },
        "state['velocity']: expected 7 rows of 3 values",
        &mut e.core,
    );
    parts.w[4] = f64::NAN;
    fail(
        &GivenStart {
            body_rates: Some(&parts.w),
            ..GivenStart::default()
        },
        "state['body_rates']: expected finite values, got NaN at index 4",
        &mut e.core,
    );
    parts.r[9 * 2] = 2.0;
    let err = {
        let g = GivenStart {
            rotation: Some(&parts.r),
            ..GivenStart::default()
        };
        let mut out = vec![0.0f32; obs.len()];
        e.core
            .reset_from(Some(3), Some(&m), &g, &mut out)
            .unwrap_err()
            .to_string()
    };
    assert!(
        err.starts_with("state['rotation']: expected a rotation matrix") && err.ends_with("env 6"),
        "{err}"
    );
    let mut out = vec![0.0f32; obs.len()];
    e.core.reset(None, Some(&[false; N]), &mut out).unwrap();
    assert_eq!(out, obs, "observations unchanged");
    for (i, s) in states.iter().enumerate() {
        assert_eq!(e.core.state(i), *s);
    }
}
