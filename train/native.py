"""The native learner of the fast trainer: ``quad_gym._native.PpoLearner`` (crate
``crates/quad-learn``) driving an SB3 ``ActorCriticPolicy`` in place of torch's update."""

from __future__ import annotations

from typing import Any

import numpy as np

#: ``ppo.learner`` values: the native update of ``quad_gym._native.PpoLearner`` (tanh MLPs
#: on the CPU; the default there) or torch autograd (any policy, any device).
LEARNERS = ("native", "torch")


class NativeLearner:
    """PPO's update by ``quad_gym._native.PpoLearner`` on an SB3 ``ActorCriticPolicy``.

    The policy's parameters become views of one float32 array that the native update
    changes in place, so the policy acts (and saves) with the updated weights at once. The
    update computes what :func:`train.fast._update` computes (tests/test_native_learner.py),
    without a framework's dispatch per operation; its minibatch order comes from its own
    seeded generator.
    """

    def __init__(self, policy: Any, num_threads: int | None = None) -> None:
        import torch

        from quad_gym._native import PpoLearner

        actor, critic, log_std = _native_parts(policy)
        sizes = [
            [layers[0].in_features] + [layer.out_features for layer in layers]
            for layers in (actor, critic)
        ]
        self.learner = PpoLearner(*sizes, num_threads=num_threads)
        tensors = [
            p for layers in (actor, critic) for layer in layers for p in (layer.weight, layer.bias)
        ]
        tensors.append(log_std)
        self.tensors = tensors
        shapes = [tuple(s) for _, s in self.learner.layout]
        assert shapes == [tuple(t.shape) for t in tensors], (shapes, [t.shape for t in tensors])
        self.params = np.concatenate([t.detach().cpu().numpy().ravel() for t in tensors])
        self.params = self.params.astype(np.float32)
        offset = 0
        with torch.no_grad():
            for t in tensors:
                n = t.numel()
                t.data = torch.from_numpy(self.params[offset : offset + n]).view(t.shape)
                offset += n

    def flat_view(self, get: Any) -> np.ndarray:
        """``get(tensor)`` of every parameter tensor, concatenated in the flat layout."""
        return np.concatenate([get(t).detach().cpu().numpy().ravel() for t in self.tensors])

    def act(self, obs: Any, rng: np.random.Generator) -> tuple[Any, Any, Any]:
        """``policy(obs)`` for a CPU tensor (n, obs_dim): sampled actions (n, act_dim),
        values (n,) and log-probabilities (n,), as tensors; the noise drawn from ``rng``."""
        import torch

        n, ad = obs.shape[0], self.tensors[-1].numel()
        noise = rng.standard_normal((n, ad), dtype=np.float32)
        return tuple(map(torch.from_numpy, self.learner.act(self.params, obs.numpy(), noise)))

    def values(self, obs: Any) -> Any:
        """``policy.predict_values(obs)`` for a CPU tensor (n, obs_dim): (n, 1)."""
        import torch

        _, values, _ = self.learner.act(self.params, np.ascontiguousarray(obs.numpy()))
        return torch.from_numpy(values).reshape(-1, 1)

    def update(
        self, ppo, lr, batch, obs, actions, logp_old, advantages, returns, seed=(0, 0)
    ) -> dict:
        """As :func:`train.fast._update`; ``seed`` (run seed, iteration) orders the minibatches."""
        n = obs.shape[0] * obs.shape[1]
        columns = (logp_old, advantages, returns)
        rows = [x.reshape(n, -1).numpy() for x in (obs, actions)]
        rows += [x.reshape(n).numpy() for x in columns]
        mix = np.random.SeedSequence([int(s) for s in seed]).generate_state(1, np.uint64)
        settings = {
            k: ppo[k] for k in ("n_epochs", "clip_range", "ent_coef", "vf_coef", "max_grad_norm")
        }
        stats = self.learner.update(
            self.params,
            *rows,
            seed=int(mix[0] >> np.uint64(1)),
            learning_rate=float(lr),
            batch_size=min(int(batch), n),
            normalize_advantage=bool(ppo["normalize_advantage"]),
            target_kl=ppo.get("target_kl"),
            desired_kl=ppo.get("desired_kl"),
            **{k: float(v) if k != "n_epochs" else int(v) for k, v in settings.items()},
        )
        return {
            "policy": stats["policy_loss"],
            "value": stats["value_loss"],
            "kl": stats["kl"],
            "clip_fraction": stats["clip_fraction"],
            "learning_rate": stats["learning_rate"],
        }


def _native_parts(policy: Any) -> tuple[list, list, Any] | None:
    """The actor's and the critic's ``nn.Linear`` layers and the log std of an SB3
    ``ActorCriticPolicy`` whose networks are tanh MLPs on flat observations; None if it is
    not one."""
    import torch
    from stable_baselines3.common.torch_layers import FlattenExtractor

    def linears(extractor_net, head):
        layers = []
        for module in extractor_net:
            if isinstance(module, torch.nn.Linear):
                layers.append(module)
            elif not (isinstance(module, torch.nn.Tanh) or type(module).__name__ == "FastTanh"):
                return None
        return [*layers, head]

    if not isinstance(policy.features_extractor, FlattenExtractor):
        return None
    if getattr(policy, "log_std", None) is None or policy.squash_output:
        return None
    actor = linears(policy.mlp_extractor.policy_net, policy.action_net)
    critic = linears(policy.mlp_extractor.value_net, policy.value_net)
    if actor is None or critic is None:
        return None
    return actor, critic, policy.log_std


def _native_learner(policy: Any, choice: str | None, threads: int) -> NativeLearner | None:
    """The native learner for ``ppo.learner`` ``choice`` (None: native where it applies)."""
    if choice is not None and choice not in LEARNERS:
        raise ValueError(f"ppo.learner: expected one of {list(LEARNERS)} or null, got {choice!r}")
    if choice == "torch":
        return None
    fits = policy.device.type == "cpu" and _native_parts(policy) is not None
    if choice == "native" and not fits:
        raise ValueError(
            "ppo.learner: native needs a tanh MLP policy on the CPU (policy.activation_fn: "
            "tanh, no learner GPU); set ppo.learner: torch for this policy"
        )
    return NativeLearner(policy, threads) if fits else None
