//! The config values of the options that act over episode time: `wind_schedule` (knots of
//! time and wind velocity) and `gust_bursts` (start, duration, standard deviation), parsed
//! from Python with errors naming the key and the entry.

use crate::convert::{floats, number, shape_str, type_name};
use crate::errors::{type_error, value_error};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyString};
use quad_sim::env::{GustBurst, WindKnot};

const KNOT: &str = "(time s, (vx, vy, vz) m/s) or (time, vx, vy, vz)";

/// `wind_schedule`: None or a sequence of knots, each `(time, (vx, vy, vz))` or a row
/// `(time, vx, vy, vz)` (so a (k, 4) array works too); times in s, winds world frame, m/s.
pub(super) fn wind_schedule(py: Python<'_>, v: &Bound<'_, PyAny>) -> PyResult<Vec<WindKnot>> {
    if v.is_none() {
        return Ok(Vec::new());
    }
    let not_a_list = || {
        type_error(
            py,
            format!(
                "wind_schedule: expected None or a list of knots {KNOT}, got {}",
                type_name(v)
            ),
        )
    };
    if v.is_instance_of::<PyString>()
        || v.is_instance_of::<PyBytes>()
        || v.is_instance_of::<PyDict>()
    {
        return Err(not_a_list());
    }
    let mut out = Vec::new();
    for (k, item) in v.try_iter().map_err(|_| not_a_list())?.enumerate() {
        let item = item?;
        let key = format!("wind_schedule[{k}]");
        let bad =
            |got: String| value_error(py, format!("{key}: expected a knot {KNOT}, got {got}"));
        let len = item.len().map_err(|_| {
            type_error(
                py,
                format!("{key}: expected a knot {KNOT}, got {}", type_name(&item)),
            )
        })?;
        let knot = match len {
            2 => {
                let time = number(py, &format!("{key}[0]"), &item.get_item(0)?)?;
                let w = floats(py, &item.get_item(1)?, &format!("{key}[1]"))?;
                if w.shape != [3] {
                    return Err(bad(format!("a wind of shape {}", shape_str(&w.shape))));
                }
                WindKnot {
                    time,
                    wind: [w.data[0], w.data[1], w.data[2]],
                }
            }
            4 => {
                let r = floats(py, &item, &key)?;
                if r.shape != [4] {
                    return Err(bad(format!("shape {}", shape_str(&r.shape))));
                }
                WindKnot {
                    time: r.data[0],
                    wind: [r.data[1], r.data[2], r.data[3]],
                }
            }
            n => return Err(bad(format!("{n} entries"))),
        };
        out.push(knot);
    }
    Ok(out)
}

/// `gust_bursts`: None, one `(start, duration, std)` or a (k, 3) list of them (s, s, m/s).
pub(super) fn gust_bursts(py: Python<'_>, v: &Bound<'_, PyAny>) -> PyResult<Vec<GustBurst>> {
    if v.is_none() {
        return Ok(Vec::new());
    }
    let f = floats(py, v, "gust_bursts")?;
    let rows: &[f64] = match f.shape.as_slice() {
        [0] => &[],
        [3] => &f.data,
        [_, 3] => &f.data,
        s => {
            return Err(value_error(
                py,
                format!(
                    "gust_bursts: expected (start s, duration s, std m/s) or a (k, 3) list of \
                     them, got shape {}",
                    shape_str(s)
                ),
            ))
        }
    };
    Ok(rows
        .chunks_exact(3)
        .map(|b| GustBurst {
            start: b[0],
            duration: b[1],
            std: b[2],
        })
        .collect())
}
