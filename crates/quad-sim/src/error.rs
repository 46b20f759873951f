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
}

/// Result alias used across the crate.
pub type Result<T> = std::result::Result<T, SimError>;
