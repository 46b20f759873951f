//! Wind that changes during an episode: a schedule of world-frame wind knots over episode
//! time (piecewise linear, a repeated time for a step) and gust bursts that raise the
//! standard deviation of the Ornstein-Uhlenbeck gusts for a while. Both add to the
//! constant wind and gusts of [`super::Wind`]; both are functions of episode time only, so
//! they need no per-instance state and draw nothing themselves.

use crate::error::{Result, SimError};

/// One knot of a wind schedule: at episode time `time` (s) the scheduled wind is `wind`
/// (world frame, m/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindKnot {
    /// Episode time, s (0 at the reset).
    pub time: f64,
    /// Wind velocity, world frame, m/s.
    pub wind: [f64; 3],
}

/// A gust burst: from `start` for `duration` seconds of episode time, the gusts' standard
/// deviation per axis is `sqrt(gust_std^2 + std^2)` (summed over overlapping bursts).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GustBurst {
    /// Episode time the burst begins, s.
    pub start: f64,
    /// Length of the burst, s.
    pub duration: f64,
    /// Added standard deviation per axis, m/s.
    pub std: f64,
}

impl GustBurst {
    /// True when the burst acts at episode time `t` (s): `start <= t < start + duration`.
    #[inline]
    pub fn active(&self, t: f64) -> bool {
        self.start <= t && t < self.start + self.duration
    }
}

/// The scheduled wind at episode time `t` (s), m/s, world frame: linear between
/// consecutive knots, the first knot's wind before it and the last's after it (as
/// `numpy.interp`); at a time given twice the later knot holds from that time on, so two
/// knots at one time make a step. `knots` is non-empty with non-decreasing times.
#[inline]
pub fn wind_at(knots: &[WindKnot], t: f64) -> [f64; 3] {
    // The last knot at or before t.
    let k = knots.partition_point(|q| q.time <= t);
    if k == 0 {
        return knots[0].wind;
    }
    if k == knots.len() {
        return knots[k - 1].wind;
    }
    let (a, b) = (&knots[k - 1], &knots[k]);
    // b.time > t >= a.time, so the span is positive.
    let s = (t - a.time) / (b.time - a.time);
    std::array::from_fn(|c| a.wind[c] + s * (b.wind[c] - a.wind[c]))
}

/// The gusts' variance per axis at episode time `t` (s), (m/s)^2: `base_std^2` plus the
/// square of each active burst's `std`.
#[inline]
pub fn gust_variance(base_std: f64, bursts: &[GustBurst], t: f64) -> f64 {
    bursts
        .iter()
        .filter(|b| b.active(t))
        .fold(base_std * base_std, |v, b| v + b.std * b.std)
}

fn invalid(arg: &'static str, expected: &str, got: String) -> SimError {
    SimError::InvalidValue {
        arg,
        expected: expected.to_owned(),
        got,
    }
}

/// Checks a wind schedule: at most `max` knots, finite times `>= 0` in non-decreasing order,
/// finite winds; the error names `wind_schedule` and the knot.
pub fn check_schedule(knots: &[WindKnot], max: usize) -> Result<()> {
    if knots.len() > max {
        return Err(invalid(
            "wind_schedule",
            &format!("at most {max} knots"),
            format!("{} knots", knots.len()),
        ));
    }
    let mut prev = 0.0;
    for (k, q) in knots.iter().enumerate() {
        if !(q.time.is_finite() && q.time >= prev) {
            return Err(invalid(
                "wind_schedule",
                "knot times finite, >= 0 s and non-decreasing",
                format!("time {} at knot {k} (previous {prev})", q.time),
            ));
        }
        if q.wind.iter().any(|w| !w.is_finite()) {
            return Err(invalid(
                "wind_schedule",
                "finite wind velocities, m/s",
                format!("{:?} at knot {k}", q.wind),
            ));
        }
        prev = q.time;
    }
    Ok(())
}

/// Checks gust bursts: at most `max`, each with a finite `start >= 0` s, `duration > 0` s
/// and `std >= 0` m/s; the error names `gust_bursts` and the burst.
pub fn check_bursts(bursts: &[GustBurst], max: usize) -> Result<()> {
    if bursts.len() > max {
        return Err(invalid(
            "gust_bursts",
            &format!("at most {max} bursts"),
            format!("{} bursts", bursts.len()),
        ));
    }
    for (k, b) in bursts.iter().enumerate() {
        let ok = b.start.is_finite()
            && b.start >= 0.0
            && b.duration.is_finite()
            && b.duration > 0.0
            && b.std.is_finite()
            && b.std >= 0.0;
        if !ok {
            return Err(invalid(
                "gust_bursts",
                "(start >= 0 s, duration > 0 s, std >= 0 m/s), all finite",
                format!("({}, {}, {}) at burst {k}", b.start, b.duration, b.std),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn knot(time: f64, x: f64) -> WindKnot {
        WindKnot {
            time,
            wind: [x, -x, 0.5 * x],
        }
    }

    #[test]
    fn a_ramp_is_linear_and_held_at_both_ends() {
        let k = [knot(1.0, 0.0), knot(3.0, 4.0)];
        assert_eq!(wind_at(&k, 0.0), [0.0; 3]);
        assert_eq!(wind_at(&k, 1.0), [0.0, -0.0, 0.0]);
        for t in [1.5, 2.0, 2.25, 2.999] {
            let w = wind_at(&k, t);
            let want = 2.0 * (t - 1.0);
            assert!((w[0] - want).abs() < 1e-12 && (w[1] + want).abs() < 1e-12);
            assert!((w[2] - 0.5 * want).abs() < 1e-12);
        }
        assert_eq!(wind_at(&k, 3.0), [4.0, -4.0, 2.0]);
        assert_eq!(wind_at(&k, 1e9), [4.0, -4.0, 2.0]);
    }

    #[test]
    fn a_repeated_time_is_a_step_that_holds_from_that_time() {
        let k = [knot(2.0, 0.0), knot(2.0, 4.0), knot(5.0, 4.0)];
        assert_eq!(wind_at(&k, 1.999_999)[0], 0.0);
        assert_eq!(wind_at(&k, 2.0)[0], 4.0);
        assert_eq!(wind_at(&k, 3.0)[0], 4.0);
        // One knot: a constant.
        assert_eq!(wind_at(&k[1..2], 0.0)[0], 4.0);
    }

    #[test]
    fn bursts_add_variance_while_active() {
        let b = [
            GustBurst {
                start: 1.0,
                duration: 0.5,
                std: 0.6,
            },
            GustBurst {
                start: 1.25,
                duration: 1.0,
                std: 0.8,
            },
        ];
        assert_eq!(gust_variance(0.3, &b, 0.99), 0.3 * 0.3);
        assert!((gust_variance(0.3, &b, 1.0) - (0.09 + 0.36)).abs() < 1e-15);
        assert!((gust_variance(0.3, &b, 1.3) - (0.09 + 0.36 + 0.64)).abs() < 1e-15);
        assert!((gust_variance(0.3, &b, 1.5) - (0.09 + 0.64)).abs() < 1e-15);
        assert_eq!(gust_variance(0.0, &b, 2.25), 0.0);
    }

    #[test]
    fn bad_schedules_and_bursts_name_the_key() {
        let bad = [knot(1.0, 0.0), knot(0.5, 1.0)];
        let e = check_schedule(&bad, 10).unwrap_err().to_string();
        assert!(e.contains("wind_schedule") && e.contains("knot 1"), "{e}");
        let nan = [WindKnot {
            time: 0.0,
            wind: [f64::NAN, 0.0, 0.0],
        }];
        assert!(check_schedule(&nan, 10).is_err());
        assert!(check_schedule(&[knot(-1.0, 0.0)], 10).is_err());
        assert!(check_schedule(&[knot(0.0, 0.0); 3], 2).is_err());
        check_schedule(&[knot(0.0, 0.0), knot(0.0, 1.0)], 10).unwrap();
        let b = GustBurst {
            start: 0.0,
            duration: 0.0,
            std: 1.0,
        };
        let e = check_bursts(&[b], 10).unwrap_err().to_string();
        assert!(e.contains("gust_bursts") && e.contains("burst 0"), "{e}");
    }
}
