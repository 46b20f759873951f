"""An asymmetric actor-critic for the fast trainer (``ppo.privileged_critic: true``).

The critic sees, beside the policy's observation, what the simulator knows and a vehicle
does not: the wind of the last step and the airframe domain randomisation drew for the
episode. A value that knows the disturbance explains more of the return, so the advantages
the actor learns from are less noisy (Pinto et al., "Asymmetric actor critic for image-based
robot learning", RSS 2018). The actor, and so the saved and exported policy, is unchanged:
only training reads these inputs, and SB3's own value head is left untrained.

Runs on the Python rollout (the native collector gives both networks one input), beside
either learner: torch's trains :func:`make_critic`'s module with the actor, the native
learner's runs train a :class:`NativeCritic`.
"""

from __future__ import annotations

from typing import Any

import numpy as np

#: Scalar airframe fields the critic sees, as ratios to the nominal airframe minus 1.
AIRFRAME_FIELDS = ("mass", "k1", "k2", "arm_length")
#: Wind scale of the critic's input, m/s (the inputs are then of order 1).
WIND_SCALE = 10.0
#: Columns of :meth:`Privileged.features`: wind in the heading frame (3), the airframe
#: ratios (4), the roll and yaw inertia ratios (2).
DIM = 3 + len(AIRFRAME_FIELDS) + 2


class Privileged:
    """Per-instance privileged inputs of a native core (``QuadVecEnv.core``).

    The airframe part is read once per episode (:meth:`refresh` with the instances that
    reset); the wind part at every :meth:`features` call.
    """

    def __init__(self, core: Any, nominal: dict[str, Any]) -> None:
        self.core = core
        self.nominal = nominal
        self.airframe = np.zeros((core.num_envs, DIM - 3), dtype=np.float32)
        self.refresh(np.arange(core.num_envs))

    def refresh(self, ids: np.ndarray) -> None:
        """Re-read the airframes of instances ``ids`` (after their reset)."""
        nom = self.nominal
        for i in np.asarray(ids).tolist():
            p = self.core.params_of(int(i))
            row = [p[k] / nom[k] - 1.0 for k in AIRFRAME_FIELDS]
            row += [p["inertia"][j] / nom["inertia"][j] - 1.0 for j in (0, 2)]
            self.airframe[i] = row

    def features(self) -> np.ndarray:
        """(n, :data:`DIM`) float32: the wind in the vehicle's heading frame over
        :data:`WIND_SCALE`, then the airframe ratios."""
        wind = self.core.wind()
        rot = self.core.get_state()["rotation"]
        yaw = np.arctan2(rot[:, 1, 0], rot[:, 0, 0])
        c, s = np.cos(yaw), np.sin(yaw)
        heading = np.stack(
            [c * wind[:, 0] + s * wind[:, 1], -s * wind[:, 0] + c * wind[:, 1], wind[:, 2]], axis=1
        )
        return np.concatenate([heading / WIND_SCALE, self.airframe], axis=1).astype(np.float32)


def make_critic(obs_dim: int, net_arch: list[int], device: Any, activation: Any = None) -> Any:
    """A tanh MLP ``(obs_dim + DIM) -> net_arch -> 1`` (SB3's ``create_mlp``), initialised
    as SB3 initialises its value net (``ActorCriticPolicy.init_weights``: orthogonal, gain
    sqrt 2 in the hidden layers and 1 at the output); ``activation``: the tanh module
    class (None: ``torch.nn.Tanh``)."""
    import torch
    from stable_baselines3.common.policies import ActorCriticPolicy
    from stable_baselines3.common.torch_layers import create_mlp

    layers = create_mlp(obs_dim + DIM, 1, net_arch, activation or torch.nn.Tanh)
    critic = torch.nn.Sequential(*layers)
    for layer in layers[:-1]:
        ActorCriticPolicy.init_weights(layer, gain=float(np.sqrt(2)))
    ActorCriticPolicy.init_weights(layers[-1], gain=1.0)
    return critic.to(device)


def critic_arch(policy_config: dict[str, Any]) -> list[int]:
    """The value network's hidden sizes from a config's ``policy`` section (as
    :func:`train.policy.policy_kwargs` reads ``net_arch``)."""
    arch = policy_config.get("net_arch", [64, 64])
    if isinstance(arch, dict):
        arch = arch.get("vf", [64, 64])
    return [int(x) for x in arch]


class NativeCritic:
    """The critic of :func:`make_critic` trained by ``quad_gym._native.PpoLearner``, for
    runs whose actor the native learner trains.

    The learner's own actor is a zero map that acts on nothing: with zero advantages its
    clipped surrogate has zero gradient, so :meth:`update` is a pure value regression on
    the critic's inputs, at the native learner's speed.
    """

    def __init__(self, obs_dim: int, net_arch: list[int], threads: int | None = None) -> None:
        import torch

        from quad_gym._native import PpoLearner

        width = obs_dim + DIM
        self.learner = PpoLearner([width, 4], [width, *net_arch, 1], num_threads=threads)
        critic = make_critic(obs_dim, net_arch, "cpu")
        layers = [m for m in critic if isinstance(m, torch.nn.Linear)]
        parts = [np.zeros(4 * width + 4, np.float32)]
        parts += [t.detach().numpy().ravel() for m in layers for t in (m.weight, m.bias)]
        parts.append(np.zeros(4, np.float32))
        self.params = np.concatenate(parts).astype(np.float32)
        assert self.params.size == self.learner.n_params
        # The zero actor's log-probability of its (zero) action: every ratio is then 1.
        _, _, logp = self.learner.act(self.params, np.zeros((1, width), np.float32))
        self.logp = float(logp[0])

    def __call__(self, x: Any) -> Any:
        """Values (n, 1) of a CPU tensor of inputs (n, obs_dim + DIM)."""
        import torch

        _, values, _ = self.learner.act(self.params, np.ascontiguousarray(x.numpy()))
        return torch.from_numpy(values).reshape(-1, 1)

    def update(
        self, ppo: dict[str, Any], lr: float, batch: int, obs, privileged, returns, seed: int
    ) -> float:
        """``ppo.n_epochs`` of minibatch value steps on observations (n_steps, n, obs_dim)
        with their privileged inputs (n_steps, n, DIM) against ``returns``; the mean value
        loss."""
        n = obs.shape[0] * obs.shape[1]
        x = np.concatenate([obs.reshape(n, -1).numpy(), privileged.reshape(n, -1).numpy()], 1)
        stats = self.learner.update(
            self.params,
            np.ascontiguousarray(x),
            np.zeros((n, 4), np.float32),
            np.full(n, self.logp, np.float32),
            np.zeros(n, np.float32),
            np.ascontiguousarray(returns.reshape(n).numpy()),
            seed=int(seed),
            learning_rate=float(lr),
            batch_size=min(int(batch), n),
            normalize_advantage=False,
            target_kl=None,
            desired_kl=None,
            n_epochs=int(ppo["n_epochs"]),
            clip_range=float(ppo["clip_range"]),
            ent_coef=0.0,
            vf_coef=float(ppo["vf_coef"]),
            max_grad_norm=float(ppo["max_grad_norm"]),
        )
        return float(stats["value_loss"])
