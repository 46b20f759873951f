//! Per-instance random streams: one `Pcg64Mcg` per environment instance, seeded with
//! `seed + i`, and the few draws the environment needs built on it.
//!
//! Every random quantity of instance `i` (start state, waypoints, randomized parameters, wind,
//! gusts, observation noise) comes from stream `i` alone, in an order fixed by the code path of
//! that instance, so results do not depend on the number of instances or threads.

use rand::{Rng, SeedableRng};
use rand_distr::{Distribution, StandardNormal};

/// The generator of one environment instance.
pub type EnvRng = rand_pcg::Pcg64Mcg;

/// Stream of instance `i` for the base seed `seed` (seeded with `seed + i`, wrapping: only
/// an entropy seed may wrap, as `VecEnvCore::reset` rejects a user's seed that would).
pub fn stream(seed: u64, i: usize) -> EnvRng {
    EnvRng::seed_from_u64(seed.wrapping_add(i as u64))
}

/// A base seed from the operating system's entropy source.
pub fn entropy_seed() -> u64 {
    rand::random()
}

/// Uniform in `[0, 1)`.
#[inline]
pub fn unit(rng: &mut EnvRng) -> f64 {
    rng.random::<f64>()
}

/// Uniform in `[lo, hi)`.
#[inline]
pub fn uniform(rng: &mut EnvRng, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * unit(rng)
}

/// An integer uniform in `lo..=hi`.
#[inline]
pub fn integer(rng: &mut EnvRng, lo: usize, hi: usize) -> usize {
    rng.random_range(lo..=hi)
}

/// Uniform in `[-half, half)`.
#[inline]
pub fn symmetric(rng: &mut EnvRng, half: f64) -> f64 {
    half * (2.0 * unit(rng) - 1.0)
}

/// Standard normal.
#[inline]
pub fn normal(rng: &mut EnvRng) -> f64 {
    StandardNormal.sample(rng)
}

/// Uniform in the ball of radius `radius` about the origin, by rejection from the cube.
/// A zero radius returns the origin without drawing.
pub fn in_ball(rng: &mut EnvRng, radius: f64) -> [f64; 3] {
    if radius <= 0.0 {
        return [0.0; 3];
    }
    loop {
        let x = [
            2.0 * unit(rng) - 1.0,
            2.0 * unit(rng) - 1.0,
            2.0 * unit(rng) - 1.0,
        ];
        if x[0] * x[0] + x[1] * x[1] + x[2] * x[2] <= 1.0 {
            return x.map(|c| radius * c);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streams_are_reproducible_and_distinct() {
        let a: Vec<f64> = (0..8).map(|_| unit(&mut stream(7, 3))).collect();
        assert!(a.windows(2).all(|w| w[0] == w[1]));
        let mut s1 = stream(7, 3);
        let mut s2 = stream(8, 2);
        // seed + i: instance 3 of seed 7 is instance 2 of seed 8.
        assert_eq!(unit(&mut s1), unit(&mut s2));
        assert_ne!(unit(&mut stream(7, 0)), unit(&mut stream(7, 1)));
    }

    #[test]
    fn ball_samples_stay_inside() {
        let mut r = stream(1, 0);
        for _ in 0..1000 {
            let x = in_ball(&mut r, 0.5);
            assert!(x.iter().map(|c| c * c).sum::<f64>() <= 0.25 + 1e-15);
        }
        assert_eq!(in_ball(&mut r, 0.0), [0.0; 3]);
    }
}
