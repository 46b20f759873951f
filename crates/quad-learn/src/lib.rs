//! A native learner for the small MLP policies of quadcopter control: PPO's update with the
//! forward and backward passes and Adam written out, so that a gradient step costs its
//! arithmetic and not a framework's dispatch per operation.

pub mod mlp;
pub mod ppo;

pub use mlp::{Activations, Mlp};
pub use ppo::{ActorCritic, Adam, Hyper, Learner, Rollout, Stats};
