//! A native learner for the small MLP policies of quadcopter control: PPO's update with the
//! forward and backward passes and Adam written out, so that a gradient step costs its
//! arithmetic and not a framework's dispatch per operation.

pub mod interface;
pub mod mlp;
pub mod normalize;
pub mod ppo;
pub mod rollout;

pub use interface::{Acceleration, Interface, Memory, NominalMap};
pub use mlp::{Activations, Mlp};
pub use normalize::{Normalizer, RunningMeanStd};
pub use ppo::{ActorCritic, Adam, Hyper, Learner, Rollout, Stats};
pub use rollout::{BatchEnv, Buffers, Collector, Episode, Step};
