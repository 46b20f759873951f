//! Realism options: domain randomization of the airframe per reset, wind with
//! Ornstein-Uhlenbeck gusts (plus a wind schedule and gust bursts over episode time,
//! `schedule.rs`) applied as a world-frame force, Gaussian observation noise, and the action
//! delay line. Every draw comes from the instance's own stream.

use super::config::{DomainRandomization, EnvConfig, ObsNoise};
use super::schedule::{gust_variance, wind_at, GustBurst, WindKnot};
use super::task::OBS_STATE_DIM;
use crate::params::QuadParams;
use crate::rng::{normal, symmetric, uniform, unit, EnvRng};
use std::f64::consts::PI;

/// Draws an airframe around `base`: each parameter scaled by `1 + u`, `u` uniform in
/// `[-h, h)` with `h` its half-range; one factor for the whole inertia tensor so the principal
/// moments keep their triangle inequality, one for the three rotor-drag coefficients, one per
/// rotor for `motor_scale` and for `motor_time_constant`. Draw order: mass, inertia, k1, k2,
/// arm length, ground effect, rotor drag, motor scale of motors 1-4, time constant of motors
/// 1-4 (each skipped when its half-range is zero).
pub fn randomize_params(
    base: &QuadParams,
    dr: &DomainRandomization,
    rng: &mut EnvRng,
) -> QuadParams {
    let mut scale = |h: f64| {
        if h > 0.0 {
            1.0 + symmetric(rng, h)
        } else {
            1.0
        }
    };
    let mut p = base.clone();
    p.mass *= scale(dr.mass);
    let fi = scale(dr.inertia);
    p.inertia = p.inertia.map(|i| i * fi);
    p.k1 *= scale(dr.k1);
    p.k2 *= scale(dr.k2);
    p.arm_length *= scale(dr.arm_length);
    p.ground_effect *= scale(dr.ground_effect);
    let fd = scale(dr.rotor_drag);
    p.rotor_drag = p.rotor_drag.map(|c| c * fd);
    p.motor_scale = p.motor_scale.map(|c| c * scale(dr.motor_scale));
    p.motor_time_constant = p
        .motor_time_constant
        .map(|t| t * scale(dr.motor_time_constant));
    p
}

/// Wind model: a constant horizontal wind per episode, plus the scheduled wind of the
/// episode time, plus an Ornstein-Uhlenbeck gust per axis (stronger during gust bursts),
/// pushing with `F = c M g (v_wind - v)` (world frame, N).
#[derive(Debug, Clone, PartialEq)]
pub struct Wind {
    enabled: bool,
    speed: [f64; 2],
    gust_std: f64,
    decay: f64,
    kick: f64,
    /// `sqrt(1 - a^2)`: the kick per unit of standard deviation.
    unit_kick: f64,
    coefficient: f64,
    schedule: Vec<WindKnot>,
    bursts: Vec<GustBurst>,
}

impl Wind {
    /// The wind of `cfg`, with the gust process discretized exactly at the env step:
    /// `g <- a g + std sqrt(1 - a^2) n`, `a = exp(-dt / tau)`, `n` standard normal.
    pub fn new(cfg: &EnvConfig) -> Self {
        let a = (-cfg.control_dt() / cfg.gust_tau).exp();
        let unit_kick = (1.0 - a * a).sqrt();
        Self {
            enabled: cfg.wind_enabled(),
            speed: cfg.wind_speed,
            gust_std: cfg.gust_std,
            decay: a,
            kick: cfg.gust_std * unit_kick,
            unit_kick,
            coefficient: cfg.wind_coefficient,
            schedule: cfg.wind_schedule.clone(),
            bursts: cfg.gust_bursts.clone(),
        }
    }

    /// True when the wind depends on episode time (a schedule or gust bursts).
    #[inline]
    pub fn timed(&self) -> bool {
        !self.schedule.is_empty() || !self.bursts.is_empty()
    }

    /// Gust standard deviation per axis at episode time `t` (s), m/s: `gust_std`, or
    /// with bursts active the root of the summed variances.
    #[inline]
    pub fn gust_std_at(&self, t: f64) -> f64 {
        if self.bursts.iter().any(|b| b.active(t)) {
            gust_variance(self.gust_std, &self.bursts, t).sqrt()
        } else {
            self.gust_std
        }
    }

    /// The wind velocity of an instance with mean wind `mean` and gust `gust` at episode
    /// time `t` (s): `mean + gust`, with a schedule `mean + schedule(t) + gust` (world
    /// frame, m/s).
    #[inline]
    pub fn velocity(&self, mean: [f64; 3], gust: [f64; 3], t: f64) -> [f64; 3] {
        if self.schedule.is_empty() {
            return [mean[0] + gust[0], mean[1] + gust[1], mean[2] + gust[2]];
        }
        let s = wind_at(&self.schedule, t);
        std::array::from_fn(|c| (mean[c] + s[c]) + gust[c])
    }

    /// True when a wind force acts.
    pub fn enabled(&self) -> bool {
        self.enabled
    }

    /// Mean wind of a new episode, m/s: speed uniform in the configured range (drawn only
    /// for a proper range), direction uniform in the horizontal plane (drawn only for a
    /// positive speed).
    pub fn sample_mean(&self, rng: &mut EnvRng) -> [f64; 3] {
        let [lo, hi] = self.speed;
        let speed = if lo < hi { uniform(rng, lo, hi) } else { lo };
        if hi <= 0.0 {
            return [0.0; 3];
        }
        let (s, c) = (2.0 * PI * unit(rng)).sin_cos();
        [speed * c, speed * s, 0.0]
    }

    /// Gust at the start of an episode: drawn from the stationary distribution
    /// `N(0, std^2)` per axis, `std` the gusts' deviation at episode time 0 (no draws
    /// without gusts then).
    pub fn initial_gust(&self, rng: &mut EnvRng) -> [f64; 3] {
        let sd = self.gust_std_at(0.0);
        if sd > 0.0 {
            [sd * normal(rng), sd * normal(rng), sd * normal(rng)]
        } else {
            [0.0; 3]
        }
    }

    /// Advances the gust by one env step whose wind holds from episode time `t` (s), with
    /// the deviation in effect at `t`: no draws while it is zero, and the gust left by a
    /// burst decays as `g <- a g`.
    #[inline]
    pub fn advance_gust(&self, gust: &mut [f64; 3], rng: &mut EnvRng, t: f64) {
        if self.bursts.is_empty() {
            if self.gust_std > 0.0 {
                for g in gust.iter_mut() {
                    *g = self.decay * *g + self.kick * normal(rng);
                }
            }
            return;
        }
        let sd = self.gust_std_at(t);
        if sd > 0.0 {
            let kick = sd * self.unit_kick;
            for g in gust.iter_mut() {
                *g = self.decay * *g + kick * normal(rng);
            }
        } else {
            for g in gust.iter_mut() {
                *g *= self.decay;
            }
        }
    }

    /// Force on a quadcopter of weight `weight = M g` (N) moving at `v` in wind `wind`
    /// (world frame, m/s); zero where the result would not be finite.
    #[inline]
    pub fn force(&self, weight: f64, wind: [f64; 3], v: [f64; 3]) -> [f64; 3] {
        let k = self.coefficient * weight;
        let f = [
            k * (wind[0] - v[0]),
            k * (wind[1] - v[1]),
            k * (wind[2] - v[2]),
        ];
        if f.iter().all(|x| x.is_finite()) {
            f
        } else {
            [0.0; 3]
        }
    }
}

/// Gaussian observation noise on the state part of the observation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Noise {
    std: [f64; 4],
    enabled: bool,
}

impl Noise {
    /// The noise of `cfg`.
    pub fn new(cfg: &ObsNoise) -> Self {
        Self {
            std: cfg.values(),
            enabled: cfg.enabled(),
        }
    }

    /// True when observations are noisy.
    pub fn enabled(&self) -> bool {
        self.enabled
    }

    /// Adds noise to position error (3), velocity (3), rotation (9) and body rates (3), in
    /// that order; fields with zero deviation draw nothing.
    #[inline]
    pub fn apply(&self, obs: &mut [f64; OBS_STATE_DIM], rng: &mut EnvRng) {
        if !self.enabled {
            return;
        }
        const RANGES: [(usize, usize); 4] = [(0, 3), (3, 6), (6, 15), (15, 18)];
        for (&(lo, hi), &sd) in RANGES.iter().zip(&self.std) {
            if sd > 0.0 {
                for x in &mut obs[lo..hi] {
                    *x += sd * normal(rng);
                }
            }
        }
    }
}

/// Pushes `cmd` into the delay line `ring` (one slot per step of delay, oldest at `head`) and
/// returns the command that takes effect now; an empty ring means no delay.
#[inline]
pub fn delay(ring: &mut [[f64; 4]], head: &mut u16, cmd: [f64; 4]) -> [f64; 4] {
    if ring.is_empty() {
        return cmd;
    }
    let out = std::mem::replace(&mut ring[*head as usize], cmd);
    *head += 1;
    if *head as usize == ring.len() {
        *head = 0;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::stream;

    #[test]
    fn randomized_params_stay_in_range() {
        let base = QuadParams::generic();
        let dr = DomainRandomization::uniform(0.2);
        let mut rng = stream(5, 0);
        let mut seen_low = false;
        for _ in 0..500 {
            let p = randomize_params(&base, &dr, &mut rng);
            p.validate().unwrap();
            for (x, x0) in [
                (p.mass, base.mass),
                (p.inertia[0], base.inertia[0]),
                (p.k1, base.k1),
                (p.k2, base.k2),
                (p.arm_length, base.arm_length),
            ] {
                assert!((x / x0 - 1.0).abs() <= 0.2 + 1e-12);
            }
            assert!(
                (p.inertia[2] / p.inertia[0] - base.inertia[2] / base.inertia[0]).abs() < 1e-12
            );
            seen_low |= p.mass < 0.85;
        }
        assert!(seen_low);
    }

    #[test]
    fn motor_scale_is_drawn_per_rotor_and_alone() {
        let base = QuadParams::generic();
        let dr = DomainRandomization {
            motor_scale: 0.3,
            ..DomainRandomization::default()
        };
        let mut rng = stream(9, 3);
        let draws: Vec<[f64; 4]> = (0..400)
            .map(|_| {
                let p = randomize_params(&base, &dr, &mut rng);
                assert_eq!(
                    (p.mass, p.k2, p.inertia),
                    (base.mass, base.k2, base.inertia)
                );
                p.motor_scale
            })
            .collect();
        for m in 0..4 {
            let col: Vec<f64> = draws.iter().map(|d| d[m]).collect();
            assert!(col.iter().all(|&c| (c - 1.0).abs() <= 0.3));
            let lo = col.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = col.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            assert!(
                lo < 0.75 && hi > 1.25,
                "motor {m} spans its range: {lo}..{hi}"
            );
        }
        // Independent rotors: motors 1 and 3 never drew the same factor here.
        assert!(draws.iter().filter(|d| (d[0] - d[2]).abs() < 1e-9).count() == 0);
    }

    #[test]
    fn motor_time_constants_are_drawn_per_motor_after_the_rest() {
        let mut base = QuadParams::generic();
        base.motor_time_constant = [0.03, 0.03, 0.03, 0.06];
        let dr = DomainRandomization {
            motor_time_constant: 0.5,
            ..DomainRandomization::default()
        };
        let mut rng = stream(4, 1);
        let draws: Vec<[f64; 4]> = (0..400)
            .map(|_| {
                let p = randomize_params(&base, &dr, &mut rng);
                assert_eq!((p.mass, p.motor_scale), (base.mass, base.motor_scale));
                p.validate().unwrap();
                p.motor_time_constant
            })
            .collect();
        for m in 0..4 {
            let r: Vec<f64> = draws
                .iter()
                .map(|d| d[m] / base.motor_time_constant[m])
                .collect();
            assert!(r.iter().all(|&x| (0.5..1.5).contains(&x)), "motor {m}");
            let lo = r.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = r.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            assert!(
                lo < 0.6 && hi > 1.4,
                "motor {m} spans its range: {lo}..{hi}"
            );
        }
        assert!(draws.iter().all(|d| d[0] != d[1]));
        // Drawn last: with motor_scale randomised too, the motor scales come out as before.
        let both = DomainRandomization {
            motor_scale: 0.3,
            ..dr
        };
        let only = DomainRandomization {
            motor_scale: 0.3,
            ..DomainRandomization::default()
        };
        let (mut r1, mut r2) = (stream(4, 2), stream(4, 2));
        assert_eq!(
            randomize_params(&base, &both, &mut r1).motor_scale,
            randomize_params(&base, &only, &mut r2).motor_scale
        );
    }

    #[test]
    fn gusts_have_the_configured_spread() {
        let cfg = EnvConfig {
            gust_std: 0.7,
            ..EnvConfig::default()
        };
        let w = Wind::new(&cfg);
        let mut rng = stream(2, 0);
        let mut g = w.initial_gust(&mut rng);
        let (mut s2, n) = (0.0, 20_000);
        for _ in 0..n {
            w.advance_gust(&mut g, &mut rng, 0.0);
            s2 += g[0] * g[0];
        }
        let sd = (s2 / n as f64).sqrt();
        assert!((sd - 0.7).abs() < 0.1, "gust std {sd}");
    }

    #[test]
    fn a_burst_raises_the_gusts_while_it_lasts_and_they_decay_after() {
        let cfg = EnvConfig {
            gust_bursts: vec![GustBurst {
                start: 1.0,
                duration: 50.0,
                std: 0.5,
            }],
            ..EnvConfig::default()
        };
        let w = Wind::new(&cfg);
        assert!(w.enabled() && w.timed());
        let mut rng = stream(3, 0);
        let mut g = w.initial_gust(&mut rng);
        assert_eq!(g, [0.0; 3], "no gusts before the burst");
        let dt = cfg.control_dt();
        let (mut s2, mut n) = (0.0, 0);
        for k in 0..5100 {
            let t = k as f64 * dt;
            w.advance_gust(&mut g, &mut rng, t);
            if t < 1.0 {
                assert_eq!(g, [0.0; 3]);
            } else if (5.0..51.0).contains(&t) {
                s2 += g[1] * g[1];
                n += 1;
            }
        }
        let sd = (s2 / n as f64).sqrt();
        assert!((sd - 0.5).abs() < 0.1, "burst gust std {sd}");
        // After the burst: decay without draws.
        let before = g;
        let mut probe = rng.clone();
        w.advance_gust(&mut g, &mut rng, 60.0);
        assert_eq!(g, before.map(|x| x * w.decay));
        assert_eq!(normal(&mut probe), normal(&mut rng), "nothing drawn");
    }

    #[test]
    fn the_schedule_adds_to_the_mean_and_the_gust() {
        let cfg = EnvConfig {
            wind_schedule: vec![
                WindKnot {
                    time: 1.0,
                    wind: [0.0; 3],
                },
                WindKnot {
                    time: 2.0,
                    wind: [2.0, 0.0, -1.0],
                },
            ],
            ..EnvConfig::default()
        };
        let w = Wind::new(&cfg);
        let (mean, gust) = ([1.0, 1.0, 0.0], [0.25, 0.0, 0.0]);
        assert_eq!(w.velocity(mean, gust, 0.5), [1.25, 1.0, 0.0]);
        assert_eq!(w.velocity(mean, gust, 1.5), [2.25, 1.0, -0.5]);
        assert_eq!(w.velocity(mean, gust, 9.0), [3.25, 1.0, -1.0]);
    }

    #[test]
    fn delay_line_delays() {
        let mut ring = [[0.0; 4]; 2];
        let mut head = 0;
        let out: Vec<f64> = (1..=5)
            .map(|k| delay(&mut ring, &mut head, [k as f64; 4])[0])
            .collect();
        assert_eq!(out, [0.0, 0.0, 1.0, 2.0, 3.0]);
        assert_eq!(delay(&mut [], &mut head, [9.0; 4]), [9.0; 4]);
    }
}
