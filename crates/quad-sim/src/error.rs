//! Errors of the simulation core. Every variant names what was wrong so the Python layer can
//! turn it into a `ValueError` that tells the user which argument to fix.

use thiserror::Error;

/// Everything the simulator can reject.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SimError {
    /// A physical parameter is non-finite or out of its range.
    #[error("{field}: expected {expected}, got {got}")]
    InvalidParam {
        /// Parameter name, as in `QuadParams`.
        field: &'static str,
        /// What would be accepted.
        expected: &'static str,
        /// The offending value, formatted.
        got: String,
    },
    /// An input array has the wrong length or shape.
    #[error("{arg}: expected {expected}, got {got}")]
    Shape {
        /// Argument name.
        arg: &'static str,
        /// Expected shape, formatted.
        expected: String,
        /// Received shape, formatted.
        got: String,
    },
    /// An input value is NaN or infinite.
    #[error("{arg}: expected finite values, got {got} at index {index}")]
    NonFinite {
        /// Argument name.
        arg: &'static str,
        /// Flat index of the first bad value.
        index: usize,
        /// The bad value.
        got: f64,
    },
    /// A rotation matrix is not in SO(3).
    #[error("{arg}: expected a rotation matrix (R^T R = I within {tol:e}, det R = +1), got max |R^T R - I| = {err:e}, det = {det} for env {env}")]
    NotRotation {
        /// Argument name.
        arg: &'static str,
        /// Environment index whose matrix is bad.
        env: usize,
        /// Largest entry of |R^T R - I|.
        err: f64,
        /// Determinant.
        det: f64,
        /// Accepted tolerance.
        tol: f64,
    },
    /// An environment index is out of range or repeated.
    #[error("{arg}: expected env indices in 0..{n} without repeats, got {got}")]
    EnvIndex {
        /// Argument name.
        arg: &'static str,
        /// Batch size.
        n: usize,
        /// The offending index.
        got: String,
    },
    /// An unknown name for a preset, model, integrator, layout or task.
    #[error("{arg}: expected one of {expected}, got {got:?}")]
    UnknownName {
        /// Argument name.
        arg: &'static str,
        /// Accepted names.
        expected: &'static str,
        /// The unknown name.
        got: String,
    },
    /// Any other invalid configuration value.
    #[error("{arg}: expected {expected}, got {got}")]
    InvalidValue {
        /// Argument name.
        arg: &'static str,
        /// What would be accepted.
        expected: String,
        /// What arrived.
        got: String,
    },
    /// The memory an argument asks for could not be allocated (the binding raises
    /// `MemoryError`).
    #[error("{arg}: expected a size that fits in memory, got {got}, which needs {} and could not be allocated; use a smaller {arg}", bytes_text(*.bytes))]
    OutOfMemory {
        /// Argument name.
        arg: &'static str,
        /// What was asked for, formatted (`"100000000 quadcopters"`).
        got: String,
        /// Bytes needed.
        bytes: u128,
    },
}

/// `bytes` as `"23200000000 bytes (23.2 GB)"`.
pub fn bytes_text(bytes: u128) -> String {
    let units = [("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)];
    match units.iter().find(|(_, u)| bytes as f64 >= *u) {
        Some((name, u)) => format!("{bytes} bytes ({:.1} {name})", bytes as f64 / u),
        None => format!("{bytes} bytes"),
    }
}

/// An allocation that failed; the constructor that asked for it reports it as
/// [`SimError::OutOfMemory`], naming its own argument and the total it needs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AllocFailed;

/// `len` copies of `value` in a vector allocated fallibly: Rust's global allocator aborts the
/// process when an allocation fails, which from Python is a crash no `except` can catch.
pub fn try_vec<T: Clone>(len: usize, value: T) -> std::result::Result<Vec<T>, AllocFailed> {
    let mut v = Vec::new();
    v.try_reserve_exact(len).map_err(|_| AllocFailed)?;
    v.resize(len, value);
    Ok(v)
}

/// Checks that `bytes` can be allocated right now, by allocating them (untouched, so no page
/// is committed) and freeing them again: for constructors made of many small allocations, so
/// that a request too large fails before any of them, any of which would abort.
pub fn probe_alloc(bytes: usize) -> std::result::Result<(), AllocFailed> {
    let mut v: Vec<u8> = Vec::new();
    v.try_reserve_exact(bytes).map_err(|_| AllocFailed)
}

/// Result alias used across the crate.
pub type Result<T> = std::result::Result<T, SimError>;

/// Values at most 32 long, checked as one vector reduction before the next.
const FINITE_CHUNK: usize = 32;

/// The first NaN or infinite value of `v`: its index and value.
///
/// Checks chunks with a reduction the compiler vectorises and scans only a failing chunk; a
/// plain `position` would branch on every value, on the serial path of every step.
pub fn first_non_finite<T: Copy + Into<f64>>(v: &[T]) -> Option<(usize, f64)> {
    v.chunks(FINITE_CHUNK).enumerate().find_map(|(c, chunk)| {
        if chunk.iter().fold(true, |ok, &x| ok & x.into().is_finite()) {
            return None;
        }
        let j = chunk.iter().position(|&x| !x.into().is_finite())?;
        Some((c * FINITE_CHUNK + j, chunk[j].into()))
    })
}

/// The float types [`copy_finite`] and [`Finite`] take.
pub trait Float:
    Copy + Default + PartialEq + Into<f64> + std::ops::Add<Output = Self> + std::ops::Mul<Output = Self>
{
}
impl Float for f32 {}
impl Float for f64 {}

/// Copies `src` into `dst` (the same length) and returns whether every value is finite,
/// found in the same pass: one pass over the values instead of a copy and a check. Built
/// for AVX2 where the CPU has it.
pub fn copy_finite<T: Float>(src: &[T], dst: &mut [T]) -> bool {
    assert_eq!(src.len(), dst.len(), "copy_finite: lengths differ");
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2 (checked just above).
        return unsafe { copy_finite_avx2(src, dst) };
    }
    copy_finite_body(src, dst)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn copy_finite_avx2<T: Float>(src: &[T], dst: &mut [T]) -> bool {
    copy_finite_body(src, dst)
}

#[inline(always)]
fn copy_finite_body<T: Float>(src: &[T], dst: &mut [T]) -> bool {
    // `x * 0` is 0 for finite `x` and NaN otherwise, and NaN survives the sums.
    let zero = T::default();
    let mut z = [zero; 8];
    let (mut s8, mut d8) = (src.chunks_exact(8), dst.chunks_exact_mut(8));
    for (s, d) in (&mut s8).zip(&mut d8) {
        // One loop for both: `copy_from_slice` here becomes a `memcpy` call per chunk.
        #[allow(clippy::manual_memcpy)]
        for k in 0..8 {
            d[k] = s[k];
            z[k] = z[k] + s[k] * zero;
        }
    }
    let mut ok = z.iter().all(|&x| x == zero);
    for (s, d) in s8.remainder().iter().zip(d8.into_remainder()) {
        *d = *s;
        ok &= (*s).into().is_finite();
    }
    ok
}

/// Values known to be finite: made by [`Finite::copy`], which checks them in the pass that
/// copies them, for the steps that take them instead of checking their input
/// ([`crate::QuadBatch::step_with_finite_commands`], [`crate::VecEnvCore::step_finite`]).
#[derive(Clone, Copy)]
pub struct Finite<'a, T>(&'a [T]);

impl<'a, T: Float> Finite<'a, T> {
    /// Copies `src` into `dst` (resized to its length) and checks it for NaN and inf in the
    /// same pass. A non-finite value is the error [`SimError::NonFinite`] for argument `arg`
    /// at its index; `dst` then holds the copy.
    pub fn copy(arg: &'static str, src: &[T], dst: &'a mut Vec<T>) -> Result<Self> {
        dst.resize(src.len(), T::default());
        if !copy_finite(src, dst) {
            check_finite(arg, src)?;
        }
        Ok(Self(dst))
    }

    /// `v` itself, checked for NaN and inf (no copy): for values nothing else can write
    /// while they are used.
    pub fn check(arg: &'static str, v: &'a [T]) -> Result<Self> {
        check_finite(arg, v)?;
        Ok(Self(v))
    }

    /// The values.
    pub fn values(&self) -> &'a [T] {
        self.0
    }
}

/// [`SimError::NonFinite`] for the first non-finite value of `v`, if any.
pub fn check_finite<T: Copy + Into<f64>>(arg: &'static str, v: &[T]) -> Result<()> {
    match first_non_finite(v) {
        None => Ok(()),
        Some((index, got)) => Err(SimError::NonFinite { arg, index, got }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn copy_finite_copies_and_finds_any_bad_value() {
        for n in [0, 1, 7, 8, 9, 64, 70] {
            let src: Vec<f64> = (0..n).map(|k| k as f64 - 3.5).collect();
            let mut dst = vec![0.0; n];
            assert!(copy_finite(&src, &mut dst), "n {n}");
            assert_eq!(dst, src);
            for k in 0..n {
                for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    let mut v = src.clone();
                    v[k] = bad;
                    assert!(!copy_finite(&v, &mut dst), "n {n}, index {k}, {bad}");
                    assert_eq!(dst[k].to_bits(), bad.to_bits());
                }
            }
        }
        let big = [f64::MAX, -f64::MAX, -0.0, f64::MIN_POSITIVE];
        assert!(
            copy_finite(&big, &mut [0.0; 4]),
            "huge and tiny values are finite"
        );
    }

    #[test]
    fn first_non_finite_finds_the_first_bad_value_anywhere() {
        for n in [0, 1, 31, 32, 33, 100] {
            let ok = vec![1.5f32; n];
            assert_eq!(first_non_finite(&ok), None, "n {n}");
            for k in 0..n {
                for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
                    let mut v = ok.clone();
                    v[k] = bad;
                    if k + 1 < n {
                        v[n - 1] = f32::NAN; // a later bad value is not the one reported
                    }
                    let (i, got) = first_non_finite(&v).unwrap();
                    assert_eq!(i, k, "n {n}");
                    // A NaN's sign and payload after `f32 -> f64` are unspecified (Miri
                    // varies them); infinities convert exactly.
                    let want = f64::from(bad);
                    assert!(got.to_bits() == want.to_bits() || got.is_nan() && want.is_nan());
                }
            }
        }
        let err = check_finite("x", &[0.0f64, 2.0, f64::INFINITY]).unwrap_err();
        assert_eq!(
            err,
            SimError::NonFinite {
                arg: "x",
                index: 2,
                got: f64::INFINITY
            }
        );
    }
}
