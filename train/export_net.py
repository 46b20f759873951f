"""The actor network of a trained policy as plain float32 arrays, the torch reference an
export must match, and network inputs recorded from the policy's own episodes
(:mod:`train.export`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

#: Negative slope of SB3's ``leaky_relu`` (torch's default).
LEAKY_SLOPE = 0.01


@dataclass
class Layer:
    """One affine layer ``y = act(W x + b)`` of the exported network.

    Attributes:
        weight: float32 (out, in).
        bias: float32 (out,).
        activation: ``"tanh"``, ``"relu"``, ``"elu"``, ``"leaky_relu"`` or ``"none"``.
    """

    weight: np.ndarray
    bias: np.ndarray
    activation: str


def network_layers(policy: Any) -> list[Layer]:
    """The actor of ``policy.model`` (SB3 ``ActorCriticPolicy``): its hidden layers and the
    action head (the deterministic action is the head's mean).

    Raises:
        ValueError: The network is not a plain MLP of Linear layers and the supported
            activations, or its actions are squashed (gSDE).
    """
    import torch

    model = policy.model
    if getattr(model, "squash_output", False) or getattr(model, "use_sde", False):
        raise ValueError("policy: export supports Gaussian MLP policies, not gSDE/squashed ones")
    names = {
        torch.nn.Tanh: "tanh",
        torch.nn.ReLU: "relu",
        torch.nn.ELU: "elu",
        torch.nn.LeakyReLU: "leaky_relu",
    }
    layers: list[Layer] = []
    for module in model.mlp_extractor.policy_net:
        if isinstance(module, torch.nn.Linear):
            layers.append(_layer(module, "none"))
        elif type(module) in names and layers and layers[-1].activation == "none":
            if isinstance(module, torch.nn.ELU) and module.alpha != 1.0:
                raise ValueError("policy: export supports ELU with alpha 1 only")
            if isinstance(module, torch.nn.LeakyReLU) and module.negative_slope != LEAKY_SLOPE:
                raise ValueError(f"policy: export supports LeakyReLU slope {LEAKY_SLOPE} only")
            layers[-1].activation = names[type(module)]
        else:
            raise ValueError(f"policy: cannot export the layer {module!r} of the actor network")
    layers.append(_layer(model.action_net, "none"))
    return layers


def _layer(linear: Any, activation: str) -> Layer:
    w = linear.weight.detach().cpu().numpy().astype(np.float32)
    b = linear.bias.detach().cpu().numpy().astype(np.float32)
    return Layer(w, b, activation)


@dataclass
class Normalization:
    """``clip((x - mean) * inv_std, -clip, clip)`` in float32 (identity without statistics).

    Attributes:
        mean: float32 (D,).
        inv_std: float32 (D,), ``1 / sqrt(var + epsilon)``.
        clip: The VecNormalize ``clip_obs``.
    """

    mean: np.ndarray
    inv_std: np.ndarray
    clip: float


def normalization(policy: Any, dim: int) -> Normalization:
    """The observation normalisation of ``policy`` for ``dim`` network inputs."""
    if policy.obs_mean is None:
        big = float(np.finfo(np.float32).max)
        return Normalization(np.zeros(dim, np.float32), np.ones(dim, np.float32), big)
    inv_std = 1.0 / np.sqrt(policy.obs_var + policy.epsilon)
    return Normalization(
        policy.obs_mean.astype(np.float32), inv_std.astype(np.float32), float(policy.clip_obs)
    )


def action_bounds(policy: Any) -> tuple[np.ndarray, np.ndarray]:
    """Low and high of the network's action space, float32 (4,) each."""
    space = policy.model.action_space
    return space.low.astype(np.float32), space.high.astype(np.float32)


def reference_actions(policy: Any, inputs: np.ndarray) -> np.ndarray:
    """What ``Policy.predict`` computes after the interface: normalisation, the torch
    network, deterministic, clipped to the action space; float32 (n, 4) for network
    inputs (n, D)."""
    actions, _ = policy.model.predict(policy.normalize(inputs), deterministic=True)
    return np.asarray(actions, dtype=np.float32)


# ------------------------------------------------------------------------------ episodes


@dataclass
class Episodes:
    """A recorded rollout of a policy in its own training env.

    Attributes:
        env_obs: Env observations, float32 (steps, n, env_dim).
        starts: Bool (steps, n): the observation starts an episode.
        inputs: Network inputs (the interface's output), float32 (steps, n, D).
        commands: ``Policy.predict``'s actions, float32 (steps, n, 4).
        config: The env's config, every key with its defaults resolved (``core.config``).
    """

    env_obs: np.ndarray
    starts: np.ndarray
    inputs: np.ndarray
    commands: np.ndarray
    config: dict[str, Any] = field(default_factory=dict)


def episode_inputs(policy: Any, count: int = 10_000, num_envs: int = 50, seed: int = 0) -> Episodes:
    """Fly ``policy`` deterministically in its training env (randomisation, wind and gusts
    included) until ``count`` observations are recorded; episodes reset as in training."""
    from quad_gym.sb3 import QuadVecEnv

    steps = -(-count // num_envs)
    venv = QuadVecEnv(num_envs=num_envs, **policy.env_kwargs)
    venv.seed(seed)
    obs = venv.reset()
    starts = np.ones(num_envs, dtype=bool)
    state = None
    rows: dict[str, list[np.ndarray]] = {"env_obs": [], "starts": [], "inputs": [], "cmd": []}
    for _ in range(steps):
        inputs, _ = policy.interface.observe(obs, state, starts)
        actions, state = policy.predict(obs, state, starts, deterministic=True)
        rows["env_obs"].append(obs.copy())
        rows["starts"].append(starts.copy())
        rows["inputs"].append(inputs)
        rows["cmd"].append(np.asarray(actions, np.float32))
        venv.step_async(actions)
        obs, _, starts, _ = venv.step_wait()
    config = venv.core.config
    venv.close()
    return Episodes(
        np.stack(rows["env_obs"]),
        np.stack(rows["starts"]),
        np.stack(rows["inputs"]),
        np.stack(rows["cmd"]),
        config,
    )
