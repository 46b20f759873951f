//! # quad-sim
//!
//! A batched, parallel simulator of the quadcopter of *Mathematical Modeling of Quadcopter
//! Dynamics* (the paper in `shared/reference`): the frame on `R^3 x SO(3)`, thrust and
//! reaction torque proportional to `|w| w` of each signed motor speed, the paper's equations
//! of motion (model `seed`) or Euler's equations with the gyroscopic term (model `rigid`,
//! default), and the attitude advanced by the exponential map.
//!
//! Conventions (frames, motor numbering, spin directions, units) are in
//! `docs/conventions.md`. The entry point is [`QuadBatch`].
//!
//! ```
//! use quad_sim::{QuadBatch, QuadParams, Model, Integrator};
//! let p = QuadParams::generic();
//! let mut batch = QuadBatch::new(&p, 1024, 0.002, Model::Rigid, Integrator::Euler, 0).unwrap();
//! batch.step(5); // 5 physics steps of 2 ms under the held (hover) commands
//! assert!(batch.state(7).p[2].abs() < 1e-12);
//! ```
#![warn(missing_docs)]
// Index loops over lanes and components are the form the vectoriser handles best here.
#![allow(clippy::needless_range_loop)]

pub mod batch;
pub mod dynamics;
pub mod env;
pub mod error;
pub mod integrator;
mod kernel;
pub mod lanes;
pub mod motor;
pub mod params;
pub mod pool;
pub mod rng;
pub mod so3;

pub use batch::{QuadBatch, Quantity};
pub use dynamics::{Model, State};
pub use env::{AutoReset, EnvConfig, VecEnvCore};
pub use error::{Finite, Result, SimError};
pub use integrator::Integrator;
pub use kernel::{step_single, step_single_charged, step_single_torqued};
pub use params::{Layout, QuadParams};
