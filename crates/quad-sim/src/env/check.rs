//! The value checks the env's options share; each error names its key.

use crate::error::{Result, SimError};
use std::fmt;

/// Largest accepted `substeps`, `num_waypoints`, waypoint list length, `action_delay`,
/// `obs_delay`, wind-schedule knots and gust bursts.
pub const MAX_COUNT: usize = 10_000;

/// The error for option `arg`: `expected`, and the value it got.
pub(crate) fn invalid(arg: &'static str, expected: &str, got: impl fmt::Display) -> SimError {
    SimError::InvalidValue {
        arg,
        expected: expected.to_owned(),
        got: got.to_string(),
    }
}

/// `Ok` when `v` is finite.
pub(crate) fn finite(arg: &'static str, v: f64) -> Result<()> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(invalid(arg, "a finite number", v))
    }
}

/// `Ok` when `v` is finite and `>= 0`.
pub(crate) fn non_negative(arg: &'static str, v: f64) -> Result<()> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(invalid(arg, "a finite number >= 0", v))
    }
}

/// `Ok` when `v` is finite and `> 0`.
pub(crate) fn positive(arg: &'static str, v: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(invalid(arg, "a finite number > 0", v))
    }
}
