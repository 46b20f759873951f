//! The actor-critic pair and the layout of its parameters in one flat slice.

use crate::mlp::Mlp;

/// Actor and critic MLPs and the layout of their parameters in one flat slice:
/// actor, then critic, then the action log standard deviations.
#[derive(Clone, Debug)]
pub struct ActorCritic {
    pub(super) actor: Mlp,
    pub(super) critic: Mlp,
}

impl ActorCritic {
    /// `actor` maps observations to action means, `critic` observations to one value.
    ///
    /// # Errors
    /// If the two inputs differ or the critic has more than one output.
    pub fn new(actor: Mlp, critic: Mlp) -> Result<Self, String> {
        if actor.input() != critic.input() {
            return Err(format!(
                "actor and critic must take the same observation width, not {} and {}",
                actor.input(),
                critic.input()
            ));
        }
        if critic.output() != 1 {
            return Err(format!(
                "the critic must have one output, not {}",
                critic.output()
            ));
        }
        Ok(Self { actor, critic })
    }

    /// The actor network.
    pub fn actor(&self) -> &Mlp {
        &self.actor
    }

    /// The critic network.
    pub fn critic(&self) -> &Mlp {
        &self.critic
    }

    /// Observation width.
    pub fn obs_dim(&self) -> usize {
        self.actor.input()
    }

    /// Action width.
    pub fn act_dim(&self) -> usize {
        self.actor.output()
    }

    /// Length of the flat parameter slice.
    pub fn n_params(&self) -> usize {
        self.actor.n_params() + self.critic.n_params() + self.act_dim()
    }

    /// `(actor, critic, log_std)` ranges of the flat parameters.
    pub fn ranges(
        &self,
    ) -> (
        std::ops::Range<usize>,
        std::ops::Range<usize>,
        std::ops::Range<usize>,
    ) {
        let a = self.actor.n_params();
        let c = a + self.critic.n_params();
        (0..a, a..c, c..c + self.act_dim())
    }
}
