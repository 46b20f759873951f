"""A trained policy and the files that hold it: saving, loading, acting.

A policy directory (a run's output, its ``best/``, a checkpoint) holds::

    policy.pt        the network's weights (the SB3 ActorCriticPolicy's state_dict) and its
                     observation and action spaces
    normalize.json   the VecNormalize statistics: observation mean and variance, clip_obs,
                     epsilon, the return statistics and sample counts (for resuming)
    config.yaml      the training config: interface, network architecture, env
    optimizer.pt     the Adam state and the step and update counts (resuming only)

Loading them runs no code from the files: the ``.pt`` files are read with
``torch.load(weights_only=True)``, which rebuilds only tensors and plain containers and
values and refuses anything else; JSON and ``yaml.safe_load`` build plain data. The network
is rebuilt from the config (``policy`` section, the spaces of ``policy.pt``) and the weights
are loaded into it.

Earlier runs saved SB3's ``model.zip`` and VecNormalize's ``vecnormalize.pkl``: both are
pickles, and unpickling calls whatever the file names, so a crafted file runs code on
load. :func:`load_policy` reads those only with ``trusted=True``.
"""

from __future__ import annotations

import json
import os
import pickle
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from train.config import env_kwargs
from train.interface import Interface

POLICY_FILE = "policy.pt"
NORMALIZE_FILE = "normalize.json"
CONFIG_FILE = "config.yaml"
OPTIMIZER_FILE = "optimizer.pt"
#: The pickle format of earlier runs (SB3's ``PPO.save`` and ``VecNormalize.save``).
PICKLE_MODEL_FILE = "model.zip"
PICKLE_NORMALIZE_FILE = "vecnormalize.pkl"

#: ``format`` of :data:`POLICY_FILE`.
FORMAT = "quad_gym-policy-1"

_ACTIVATIONS = ("tanh", "relu", "elu", "leaky_relu")


class UntrustedFileError(ValueError):
    """A policy in the pickle format was loaded without ``trusted=True``."""


def policy_kwargs(policy: dict[str, Any]) -> dict[str, Any]:
    """SB3 ``policy_kwargs`` of a config's ``policy`` section (activation by name, one
    ``net_arch`` list for both networks)."""
    import torch

    kwargs = dict(policy)
    activation = kwargs.pop("activation_fn", "tanh")
    if activation not in _ACTIVATIONS:
        raise ValueError(
            f"policy.activation_fn: expected one of {_ACTIVATIONS}, got {activation!r}"
        )
    kwargs["activation_fn"] = {
        "tanh": torch.nn.Tanh,
        "relu": torch.nn.ReLU,
        "elu": torch.nn.ELU,
        "leaky_relu": torch.nn.LeakyReLU,
    }[activation]
    arch = kwargs.pop("net_arch", [64, 64])
    if isinstance(arch, list):
        arch = {"pi": list(arch), "vf": list(arch)}
    kwargs["net_arch"] = arch
    return kwargs


class Policy:
    """A trained policy with its observation normalization, ready to act.

    ``predict`` takes the observations of the env the policy was trained on, as that env
    returns them (``quad_gym.sb3.QuadVecEnv(**policy.env_kwargs)``), and returns actions
    for that env: with ``nominal_actions`` these are rad/s motor commands
    (``action_mode == "rad_s"``), otherwise actions of the training env's action mode
    (``normalized``, ``ctbr`` or ``thrust_torque``; :attr:`action_config`).

    Attributes:
        model: The network, an SB3 ``ActorCriticPolicy`` (``model.predict(obs,
            deterministic=True)`` acts on normalized network inputs).
        obs_mean: Observation mean, shape (obs_dim,), or None without normalization.
        obs_var: Observation variance, shape (obs_dim,).
        clip_obs: Normalized observations are clipped to ``[-clip_obs, clip_obs]``.
        epsilon: Added to the variance before the square root.
        config: The training config (:func:`train.config.load_config`).
        interface: The :class:`Interface` between env and network.
    """

    def __init__(
        self,
        model: Any,
        obs_mean: np.ndarray | None,
        obs_var: np.ndarray | None,
        clip_obs: float = 10.0,
        epsilon: float = 1e-8,
        config: dict[str, Any] | None = None,
    ) -> None:
        """Store the model and normalization (see the class docstring)."""
        self.model = model
        self.obs_mean = None if obs_mean is None else np.asarray(obs_mean, dtype=np.float64)
        self.obs_var = None if obs_var is None else np.asarray(obs_var, dtype=np.float64)
        self.clip_obs = float(clip_obs)
        self.epsilon = float(epsilon)
        self.config = config or {}
        self.interface = Interface.from_config(self.config)

    @property
    def env_kwargs(self) -> dict[str, Any]:
        """Keyword arguments of the env the policy was trained on (its ``action_mode``)."""
        return env_kwargs(self.config) if self.config else {}

    @property
    def action_mode(self) -> str:
        """The env action mode of the actions ``predict`` returns."""
        return self.action_config["action_mode"]

    @property
    def action_config(self) -> dict[str, Any]:
        """The env keys of the action mode the policy was trained in (``action_mode`` and
        its options, ``quad_gym._native.ACTION_KEYS``), for any env it flies."""
        from quad_gym import _native

        env = self.env_kwargs
        out = {key: env[key] for key in _native.ACTION_KEYS if key in env}
        out["action_mode"] = env.get("action_mode", "normalized")
        return out

    @property
    def stateful(self) -> bool:
        """True when ``predict`` needs the state it returned on the previous step."""
        return self.interface.stateful

    def normalize(self, obs: np.ndarray) -> np.ndarray:
        """Network inputs after the interface: apply the saved VecNormalize statistics."""
        obs = np.asarray(obs, dtype=np.float32)
        if self.obs_mean is None:
            return obs
        scaled = (obs - self.obs_mean) / np.sqrt(self.obs_var + self.epsilon)
        return np.clip(scaled, -self.clip_obs, self.clip_obs).astype(np.float32)

    def predict(
        self,
        obs: np.ndarray,
        state: Any = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = True,
    ) -> tuple[np.ndarray, Any]:
        """Actions for raw env observations.

        The signature and the state convention are SB3's (as for its recurrent
        policies), so SB3 utilities such as ``evaluate_policy`` accept a ``Policy``.

        Args:
            obs: Observations as the env returns them, shape (n, obs_dim) or (obs_dim,).
            state: What the previous call returned (a :class:`train.interface.Memory`),
                or None at the start of every episode. Only a :attr:`stateful` policy
                (acceleration or error-integral inputs, residual mode) uses it.
            episode_start: Bool (n,): instances whose episode starts with ``obs``.
            deterministic: Return the mean action instead of a sample.

        Returns:
            ``(actions, state)``: actions of shape (n, 4) or (4,) in the policy's
            ``action_mode`` (normalized actions clipped to [-1, 1], or rad/s), and the
            state to pass to the next call.
        """
        inputs, state = self.interface.observe(obs, state, episode_start)
        space = getattr(self.model, "observation_space", None)
        width = None if space is None else int(np.prod(space.shape))
        if width is not None and inputs.shape[-1] != width:
            extra = self.interface.extra_dims()
            raise ValueError(
                f"obs: the policy reads {width - extra} env observation columns and got "
                f"{np.shape(obs)[-1]}: fly it on the task it was trained on, or (a hover "
                f"policy on the waypoint tasks) train it with `hover_inputs: true`"
            )
        if deterministic and _mean_path(self.model):
            actions = _mean_actions(self.model, self.normalize(inputs))
        else:
            actions, _ = self.model.predict(self.normalize(inputs), deterministic=deterministic)
        return self.interface.act(actions, state), state

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        """Deterministic actions for the first observations of episodes."""
        return self.predict(obs)[0]


def _mean_path(model: Any) -> bool:
    """True when :func:`_mean_actions` computes ``model.predict(obs, deterministic=True)``:
    an SB3 ``ActorCriticPolicy`` with a diagonal Gaussian on a Box, not squashed."""
    from gymnasium import spaces
    from stable_baselines3.common.distributions import DiagGaussianDistribution
    from stable_baselines3.common.policies import ActorCriticPolicy

    return (
        isinstance(model, ActorCriticPolicy)
        and isinstance(model.action_dist, DiagGaussianDistribution)
        and isinstance(model.action_space, spaces.Box)
        and not model.squash_output
        and not model.training
    )


def _mean_actions(model: Any, obs: np.ndarray) -> np.ndarray:
    """``model.predict(obs, deterministic=True)[0]`` by the same operations, without the
    distribution object and the per-call mode switch, which cost more than the network."""
    import torch

    tensor, vectorized = model.obs_to_tensor(obs)
    with torch.no_grad():
        features = model.extract_features(tensor, model.pi_features_extractor)
        mean = model.action_net(model.mlp_extractor.forward_actor(features))
    actions = mean.cpu().numpy().reshape((-1, *model.action_space.shape))
    actions = np.clip(actions, model.action_space.low, model.action_space.high)
    return actions if vectorized else actions.squeeze(axis=0)


# ----------------------------------------------------------------------------- saving


def find_normalize(venv: Any) -> Any:
    """The ``VecNormalize`` in ``venv``'s wrapper chain, or None."""
    from stable_baselines3.common.vec_env import VecNormalize

    while venv is not None:
        if isinstance(venv, VecNormalize):
            return venv
        venv = getattr(venv, "venv", None)
    return None


def statistics(norm: Any) -> dict[str, Any]:
    """The contents of :data:`NORMALIZE_FILE` for a ``VecNormalize`` (or None: none)."""
    if norm is None:
        return {"norm_obs": False, "norm_reward": False}
    return {
        "norm_obs": bool(norm.norm_obs),
        "norm_reward": bool(norm.norm_reward),
        "clip_obs": float(norm.clip_obs),
        "clip_reward": float(norm.clip_reward),
        "epsilon": float(norm.epsilon),
        "gamma": float(norm.gamma),
        "obs_mean": np.asarray(norm.obs_rms.mean, dtype=np.float64).tolist(),
        "obs_var": np.asarray(norm.obs_rms.var, dtype=np.float64).tolist(),
        "obs_count": float(norm.obs_rms.count),
        "ret_mean": float(norm.ret_rms.mean),
        "ret_var": float(norm.ret_rms.var),
        "ret_count": float(norm.ret_rms.count),
    }


def restore_statistics(norm: Any, stats: dict[str, Any]) -> None:
    """Put saved statistics (:func:`statistics`) into a ``VecNormalize``: observation and
    return statistics with their sample counts, so the running averages continue."""
    from stable_baselines3.common.running_mean_std import RunningMeanStd

    if "obs_mean" not in stats:
        return
    obs = RunningMeanStd(shape=np.shape(stats["obs_mean"]))
    obs.mean, obs.var = np.array(stats["obs_mean"]), np.array(stats["obs_var"])
    obs.count = float(stats["obs_count"])
    ret = RunningMeanStd(shape=())
    ret.mean, ret.var = np.float64(stats["ret_mean"]), np.float64(stats["ret_var"])
    ret.count = float(stats["ret_count"])
    norm.obs_rms, norm.ret_rms = obs, ret


def _write(path: Path, write: Any) -> None:
    """Write through a temporary file, so an interrupted save leaves the old file whole."""
    tmp = path.with_name(path.name + ".tmp")
    write(tmp)
    os.replace(tmp, path)


def save_policy(out: Path, model: Any, venv: Any, config: dict[str, Any]) -> None:
    """Write a policy directory (see the module docstring); :func:`load_policy` reads it.

    Args:
        out: The directory (created if missing).
        model: A ``stable_baselines3.PPO`` model (its ``policy`` and optimizer state,
            ``num_timesteps``).
        venv: The env it trains on; the statistics of the ``VecNormalize`` in its wrapper
            chain are saved (``{"norm_obs": false}`` without one).
        config: The training config (and any records of the run) for ``config.yaml``.
    """
    import torch

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    net = model.policy
    weights = {
        "format": FORMAT,
        "state_dict": {k: v.detach().cpu() for k, v in net.state_dict().items()},
        "observation_low": torch.as_tensor(net.observation_space.low),
        "observation_high": torch.as_tensor(net.observation_space.high),
        "action_low": torch.as_tensor(net.action_space.low),
        "action_high": torch.as_tensor(net.action_space.high),
    }
    progress = {
        "format": FORMAT,
        "optimizer": net.optimizer.state_dict(),
        "num_timesteps": int(model.num_timesteps),
        "n_updates": int(getattr(model, "_n_updates", 0)),
    }
    _write(out / POLICY_FILE, lambda p: torch.save(weights, p))
    _write(out / OPTIMIZER_FILE, lambda p: torch.save(progress, p))
    stats = json.dumps(statistics(find_normalize(venv)), indent=1)
    _write(out / NORMALIZE_FILE, lambda p: p.write_text(stats + "\n"))
    text = yaml.safe_dump(plain(config), sort_keys=False)
    _write(out / CONFIG_FILE, lambda p: p.write_text(text))


def policy_from_training(model: Any, venv: Any, config: dict[str, Any]) -> Policy:
    """A :class:`Policy` that shares the live network and a snapshot of the normalization."""
    norm = find_normalize(venv)
    if norm is None or not norm.norm_obs:
        return Policy(model.policy, None, None, config=config)
    return Policy(
        model.policy,
        norm.obs_rms.mean.copy(),
        norm.obs_rms.var.copy(),
        norm.clip_obs,
        norm.epsilon,
        config,
    )


# ---------------------------------------------------------------------------- loading


def has_policy(path: str | Path) -> bool:
    """True when ``path`` is a policy directory of either format."""
    path = Path(path)
    return (path / POLICY_FILE).is_file() or (path / PICKLE_MODEL_FILE).is_file()


def load_weights(path: Path) -> dict[str, Any]:
    """A ``.pt`` file of this format, read with ``torch.load(weights_only=True)``.

    Raises:
        ValueError: The file holds anything but tensors and plain values (torch refuses
            to rebuild it), or is not of this format.
    """
    import torch

    try:
        data = torch.load(path, map_location="cpu", weights_only=True)
    except pickle.UnpicklingError as err:
        raise ValueError(
            f"{path}: holds objects other than tensors and plain values, which a policy "
            f"file never does, so it was not loaded (torch.load with weights_only=True: "
            f"{str(err).splitlines()[0]})"
        ) from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise ValueError(f"{path}: expected a {FORMAT!r} file written by save_policy")
    return data


def _pickle_files(path: Path) -> tuple[Path, Path, Path] | None:
    """Model, statistics and config of a pickle-format run directory or checkpoint
    ``.zip`` (None when ``path`` is neither)."""
    if path.is_dir():
        if not (path / PICKLE_MODEL_FILE).is_file():
            return None
        return path / PICKLE_MODEL_FILE, path / PICKLE_NORMALIZE_FILE, path / CONFIG_FILE
    if path.suffix != ".zip" or not path.is_file():
        return None
    stats_path = path.with_name(PICKLE_NORMALIZE_FILE)
    if not stats_path.exists():
        # SB3 CheckpointCallback names: <prefix>_<steps>_steps.zip and
        # <prefix>_vecnormalize_<steps>_steps.pkl.
        prefix, _, steps = path.stem.rpartition("_steps")[0].rpartition("_")
        stats_path = path.with_name(f"{prefix}_vecnormalize_{steps}_steps.pkl")
    return path, stats_path, path.parent.parent / CONFIG_FILE


def _untrusted(path: Path) -> UntrustedFileError:
    return UntrustedFileError(
        f"path: {path} holds a policy in the pickle format ({PICKLE_MODEL_FILE}, "
        f"{PICKLE_NORMALIZE_FILE}); unpickling runs whatever code the file names, so it "
        "loads only with trusted=True (command line: --trust-pickle), for files from a "
        "source you trust; policies saved now (policy.pt, normalize.json) need no trust"
    )


def load_statistics(path: str | Path, trusted: bool = False) -> dict[str, Any]:
    """The normalization statistics of a policy directory (:func:`statistics`' form).

    Args:
        path: What :func:`load_policy` accepts.
        trusted: Allow unpickling a pickle-format ``vecnormalize.pkl``.
    """
    path = Path(path)
    if (path / POLICY_FILE).is_file():
        stats_path = path / NORMALIZE_FILE
        if not stats_path.is_file():
            raise FileNotFoundError(
                f"path: {path} has {POLICY_FILE} but no {NORMALIZE_FILE}; a policy "
                "directory needs both (save_policy writes them together)"
            )
        return json.loads(stats_path.read_text())
    files = _pickle_files(path)
    if files is None:
        raise FileNotFoundError(f"path: expected a policy directory, got {path}")
    if not trusted:
        raise _untrusted(path)
    if not files[1].is_file():
        return statistics(None)
    with files[1].open("rb") as f:
        return statistics(pickle.load(f))


def load_policy(path: str | Path, device: str = "cpu", trusted: bool = False) -> Policy:
    """Load a policy saved by :func:`save_policy` in one call.

    Args:
        path: A policy directory (a run, its ``best/``, a checkpoint under
            ``checkpoints/``) holding ``policy.pt``, ``normalize.json`` and
            ``config.yaml``. With ``trusted``, also a pickle-format run directory
            (``model.zip``, ``vecnormalize.pkl``) or such a checkpoint's ``.zip``.
        device: Torch device for the network.
        trusted: Allow the pickle format, whose loading can run code from the files.

    Returns:
        A :class:`Policy` whose ``predict(obs, deterministic=True)`` normalizes and acts.

    Raises:
        UntrustedFileError: ``path`` is in the pickle format and ``trusted`` is False.
        FileNotFoundError: ``path`` is no policy directory.
        ValueError: ``policy.pt`` holds anything but tensors and plain values.
    """
    path = Path(path)
    if path.name == POLICY_FILE:
        path = path.parent
    if (path / POLICY_FILE).is_file():
        config_path = path / CONFIG_FILE
        if not config_path.is_file():
            raise FileNotFoundError(
                f"path: {path} has {POLICY_FILE} but no {CONFIG_FILE}, which describes "
                "the network and its interface; a policy directory needs both"
            )
        config = yaml.safe_load(config_path.read_text()) or {}
        net = _network(load_weights(path / POLICY_FILE), config, device)
        return _with_statistics(net, load_statistics(path), config)
    files = _pickle_files(path)
    if files is None:
        raise FileNotFoundError(
            f"path: expected a policy directory ({POLICY_FILE}, {NORMALIZE_FILE}, "
            f"{CONFIG_FILE}), got {path}"
        )
    if not trusted:
        raise _untrusted(path)
    from stable_baselines3 import PPO

    # Schedules are pickled closures; inference needs none of them, so replacing them
    # keeps loading independent of the Python version that trained the model.
    constants = {"learning_rate": 0.0, "lr_schedule": lambda _: 0.0, "clip_range": lambda _: 0.0}
    model = PPO.load(files[0], device=device, custom_objects=constants)
    config = yaml.safe_load(files[2].read_text()) if files[2].is_file() else {}
    return _with_statistics(model.policy, load_statistics(path, trusted=True), config)


def _with_statistics(net: Any, stats: dict[str, Any], config: dict[str, Any]) -> Policy:
    if not stats.get("norm_obs"):
        return Policy(net, None, None, config=config)
    return Policy(
        net, stats["obs_mean"], stats["obs_var"], stats["clip_obs"], stats["epsilon"], config
    )


def _network(weights: dict[str, Any], config: dict[str, Any], device: str) -> Any:
    """The SB3 ``ActorCriticPolicy`` that ``PPO("MlpPolicy")`` builds for ``config``, with
    the saved weights."""
    from gymnasium import spaces
    from stable_baselines3.common.policies import ActorCriticPolicy

    def box(low: Any, high: Any) -> spaces.Box:
        return spaces.Box(low.numpy(), high.numpy(), dtype=np.float32)

    net = ActorCriticPolicy(
        box(weights["observation_low"], weights["observation_high"]),
        box(weights["action_low"], weights["action_high"]),
        lambda _: 0.0,
        use_sde=bool(config.get("ppo", {}).get("use_sde", False)),
        **policy_kwargs(config.get("policy", {})),
    )
    net.load_state_dict(weights["state_dict"])
    net.set_training_mode(False)
    return net.to(device)


def plain(value: Any) -> Any:
    """Turn numpy scalars and arrays and tuples into plain YAML-safe values."""
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return value
