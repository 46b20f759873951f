"""Train a PPO policy on a quad_gym task with stable-baselines3, and load it back.

One run::

    python -m train hover --timesteps 1000000 --seed 0 --out runs/hover

builds ``quad_gym.sb3.QuadVecEnv(num_envs, **env)`` from ``train/configs/<task>.yaml``,
wraps it in ``VecMonitor`` (episode returns and lengths) and ``VecNormalize`` (running
observation normalization, optional reward scaling), and trains ``stable_baselines3.PPO``
with the config's hyperparameters. The output directory then holds::

    model.zip          SB3 PPO (policy, value function, optimizer state)
    vecnormalize.pkl   the VecNormalize statistics (observation mean and variance)
    config.yaml        the config actually used, the arguments and the run's timings
    checkpoints/       intermediate models and statistics (CheckpointCallback)
    tb/                TensorBoard logs (``tensorboard --logdir <out>/tb``)

and ``load_policy(out).predict(obs)`` applies the saved normalization and the policy in one
call. The arguments are the fields of :class:`TrainArgs`; the YAML keys are described in
``docs/training.md``.
"""

from __future__ import annotations

import pickle
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from train.config import load_config
from train.interface import Interface, interface_wrapper

MODEL_FILE = "model.zip"
NORMALIZE_FILE = "vecnormalize.pkl"
CONFIG_FILE = "config.yaml"

_ACTIVATIONS = ("tanh", "relu", "elu", "leaky_relu")


@dataclass
class TrainArgs:
    """Arguments of one training run; None means "the config's value".

    Attributes:
        task: Name of a config in ``train/configs`` (``"hover"``, ``"waypoint"``) or a path
            to a YAML file of the same form.
        timesteps: Total env steps to train for (summed over all parallel envs).
        seed: Seed of the policy initialization, the action sampling and the env
            instances (instance i of the vector env is seeded with ``seed + i``).
        num_envs: Parallel env instances in the one ``QuadVecEnv`` (a single Rust batch).
        out: Output directory; default ``runs/<task>/seed<seed>``.
        torch_threads: ``torch.set_num_threads`` for the run. One thread is fastest for
            the small networks used here and leaves the other core to the env.
        env_threads: Rust worker threads of the env (``num_threads``); None = all cores.
        checkpoint_every: Save a checkpoint every this many env steps; 0 = never.
        stop_on_criterion: Stop as soon as the config's ``criterion`` (a periodic
            deterministic evaluation, e.g. the hover success criterion) is met.
        progress_bar: Show SB3's progress bar (tqdm + rich).
        tensorboard: Write TensorBoard logs under ``<out>/tb``.
        verbose: 0 silent, 1 summary lines, 2 also SB3's per-update tables.
        overrides: Nested dict merged into the config after loading (``--set`` on the CLI).
        init: A run directory (or checkpoint ``.zip``) to start from instead of a fresh
            network: its weights and VecNormalize statistics are loaded before training
            (fine-tuning). Its observation and action sizes must match the config's.
        trainer: ``"sb3"``: stable-baselines3 PPO (:func:`train`); ``"fast"``: the batched
            trainer of ``train/fast.py`` (``train.fast.train_fast``), which saves the same
            files.
    """

    task: str = "hover"
    timesteps: int | None = None
    seed: int = 0
    num_envs: int | None = None
    out: Path | None = None
    torch_threads: int = 1
    env_threads: int | None = None
    checkpoint_every: int | None = None
    stop_on_criterion: bool = False
    progress_bar: bool = True
    tensorboard: bool = True
    verbose: int = 1
    overrides: dict[str, Any] = field(default_factory=dict)
    init: Path | None = None
    trainer: str = "sb3"


#: The values of ``TrainArgs.trainer``.
TRAINERS = ("sb3", "fast")

# ------------------------------------------------------------- hyperparameters


def _lr_schedule(ppo: dict[str, Any]) -> Any:
    """``learning_rate`` as a float, or a linear decay when ``lr_final`` is given."""
    lr = float(ppo.pop("learning_rate", 3e-4))
    final = ppo.pop("lr_final", None)
    if final is None:
        return lr
    final = float(final)
    # SB3 passes the remaining progress, 1 at the start and 0 at the end.
    return lambda progress: final + progress * (lr - final)


def _policy_kwargs(policy: dict[str, Any]) -> dict[str, Any]:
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


# ----------------------------------------------------------------------------- envs


def env_kwargs(config: dict[str, Any]) -> dict[str, Any]:
    """The ``QuadVecEnv`` keyword arguments of a config (rad_s mode with nominal actions)."""
    kwargs = dict(config["env"])
    if config.get("nominal_actions", False):
        kwargs["action_mode"] = "rad_s"
    return kwargs


def make_vec_env(
    config: dict[str, Any],
    num_envs: int,
    seed: int | None,
    num_threads: int | None = None,
) -> Any:
    """``QuadVecEnv`` -> [``InterfaceWrapper``] -> ``VecMonitor`` -> [``VecNormalize``].

    Args:
        config: A training config (:func:`load_config`): ``env`` holds the keyword
            arguments of ``quad_gym.sb3.QuadVecEnv`` (docs/env-core.md);
            ``nominal_actions``, ``heading_frame``, ``acceleration`` and
            ``error_integral`` switch on the :class:`train.interface.Interface`
            transforms; ``normalize`` holds the ``VecNormalize`` keyword arguments
            (absent or null = no normalization) and ``ppo.gamma`` the discount it
            scales rewards by.
        num_envs: Number of env instances.
        seed: Instance i is seeded with ``seed + i`` on the first reset.
        num_threads: Rust worker threads, None = all cores.
    """
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    from quad_gym.sb3 import QuadVecEnv

    kwargs = env_kwargs(config)
    if num_threads is not None:
        kwargs["num_threads"] = num_threads
    venv = QuadVecEnv(num_envs=num_envs, **kwargs)
    venv.seed(seed)
    interface = Interface.from_config(config)
    if not interface.identity:
        venv = interface_wrapper(venv, interface)
    venv = VecMonitor(venv, info_keywords=("is_success",))
    if config.get("normalize"):
        gamma = float(config.get("ppo", {}).get("gamma", 0.99))
        venv = VecNormalize(venv, gamma=gamma, **config["normalize"])
    return venv


# ------------------------------------------------------------------------ the policy


class Policy:
    """A trained policy with its observation normalization, ready to act.

    ``predict`` takes the observations of the env the policy was trained on, as that env
    returns them (``quad_gym.sb3.QuadVecEnv(**policy.env_kwargs)``), and returns actions
    for that env: with ``nominal_actions`` these are rad/s motor commands
    (``action_mode == "rad_s"``), otherwise normalized actions.

    Attributes:
        model: The ``stable_baselines3.PPO`` model.
        obs_mean: Observation mean, shape (obs_dim,), or None without normalization.
        obs_var: Observation variance, shape (obs_dim,).
        clip_obs: Normalized observations are clipped to ``[-clip_obs, clip_obs]``.
        epsilon: Added to the variance before the square root.
        config: The training config (:func:`load_config`).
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
        return "rad_s" if self.interface.nominal_actions else "normalized"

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
        actions, _ = self.model.predict(self.normalize(inputs), deterministic=deterministic)
        return self.interface.act(actions, state), state

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        """Deterministic actions for the first observations of episodes."""
        return self.predict(obs)[0]


def _run_files(path: Path) -> tuple[Path, Path, Path]:
    """Model, VecNormalize statistics and config of a run directory or checkpoint ``.zip``
    (see :func:`load_policy`)."""
    if path.is_dir():
        return path / MODEL_FILE, path / NORMALIZE_FILE, path / CONFIG_FILE
    stats_path = path.with_name(NORMALIZE_FILE)
    if not stats_path.exists():
        # CheckpointCallback names: <prefix>_<steps>_steps.zip and
        # <prefix>_vecnormalize_<steps>_steps.pkl.
        prefix, _, steps = path.stem.rpartition("_steps")[0].rpartition("_")
        stats_path = path.with_name(f"{prefix}_vecnormalize_{steps}_steps.pkl")
    return path, stats_path, path.parent.parent / CONFIG_FILE


def load_policy(path: str | Path, device: str = "cpu") -> Policy:
    """Load a policy saved by :func:`train` (or a checkpoint pair) in one call.

    Args:
        path: A run directory holding ``model.zip`` and ``vecnormalize.pkl`` (and
            ``config.yaml``), or the path of a ``.zip`` model; the statistics are then
            looked up beside it (``vecnormalize.pkl`` or the checkpoint's
            ``*_vecnormalize_<steps>_steps.pkl``).
        device: Torch device for the policy network.

    Returns:
        A :class:`Policy` whose ``predict(obs, deterministic=True)`` normalizes and acts.
    """
    from stable_baselines3 import PPO

    path = Path(path)
    model_path, stats_path, config_path = _run_files(path)
    if not model_path.is_file():
        raise FileNotFoundError(f"path: expected a run directory or a model .zip, got {path}")
    # Schedules are pickled closures; inference needs none of them, so replacing them
    # keeps loading independent of the Python version that trained the model.
    constants = {"learning_rate": 0.0, "lr_schedule": lambda _: 0.0, "clip_range": lambda _: 0.0}
    model = PPO.load(model_path, device=device, custom_objects=constants)
    mean = var = None
    clip_obs, epsilon = 10.0, 1e-8
    if stats_path.is_file():
        with stats_path.open("rb") as f:
            stats = pickle.load(f)
        if stats.norm_obs:
            mean, var = stats.obs_rms.mean, stats.obs_rms.var
        clip_obs, epsilon = stats.clip_obs, stats.epsilon
    config = yaml.safe_load(config_path.read_text()) if config_path.is_file() else {}
    return Policy(model, mean, var, clip_obs, epsilon, config)


def policy_from_training(model: Any, venv: Any, config: dict[str, Any]) -> Policy:
    """A :class:`Policy` that shares the live model and a snapshot of the normalization."""
    norm = _find_normalize(venv)
    if norm is None or not norm.norm_obs:
        return Policy(model, None, None, config=config)
    return Policy(
        model,
        norm.obs_rms.mean.copy(),
        norm.obs_rms.var.copy(),
        norm.clip_obs,
        norm.epsilon,
        config,
    )


def _find_normalize(venv: Any) -> Any:
    from stable_baselines3.common.vec_env import VecNormalize

    while venv is not None:
        if isinstance(venv, VecNormalize):
            return venv
        venv = getattr(venv, "venv", None)
    return None


# ---------------------------------------------------------------------------- train


def _callbacks(args: TrainArgs, config: dict[str, Any], out: Path, num_envs: int) -> list:
    from stable_baselines3.common.callbacks import BaseCallback, CheckpointCallback

    class Throughput(BaseCallback):
        """Logs env steps/s (wall clock, updates included) to TensorBoard."""

        def _on_training_start(self) -> None:
            self.start = time.perf_counter()

        def _on_rollout_end(self) -> None:
            elapsed = time.perf_counter() - self.start
            self.logger.record("time/env_steps_per_s", self.num_timesteps / max(elapsed, 1e-9))

        def _on_step(self) -> bool:
            return True

    class Criterion(BaseCallback):
        """Every ``every`` env steps, a deterministic evaluation (train.evaluate); keeps
        the best policy so far in ``<out>/best``; stops once it passes if ``stop``."""

        def __init__(self, spec: dict[str, Any], stop: bool) -> None:
            super().__init__()
            self.spec, self.stop = spec, stop
            self.every = int(spec.get("every", 100_000))
            self.next_at = self.every
            self.eval_seconds = 0.0
            self.met_at: int | None = None
            self.best = -1.0
            self.history: list[dict[str, Any]] = []

        def _on_training_start(self) -> None:
            self.started = time.perf_counter()

        def _on_step(self) -> bool:
            if self.num_timesteps < self.next_at:
                return True
            self.next_at += self.every
            from train.evaluate import check_criterion

            t0 = time.perf_counter()
            policy = policy_from_training(self.model, self.training_env, config)
            result = check_criterion(policy, self.spec)
            # Training wall time so far, without the criterion's own evaluations.
            result["train_seconds"] = round(t0 - self.started - self.eval_seconds, 2)
            self.eval_seconds += time.perf_counter() - t0
            result["timesteps"] = self.num_timesteps
            self.history.append(result)
            for name, value in result["success"].items():
                self.logger.record(f"criterion/success_{name}", value)
            for name, value in result.get("confirm", {}).items():
                self.logger.record(f"criterion/confirm_{name}", value)
            if args.verbose:
                rates = ", ".join(f"{k} {v:.3f}" for k, v in result["success"].items())
                if "confirm" in result:
                    full = ", ".join(f"{k} {v:.3f}" for k, v in result["confirm"].items())
                    rates += f"; confirmation: {full}"
                print(f"  [{self.num_timesteps:>9,d} steps] criterion: {rates}", flush=True)
            # The confirmation, when it ran, is the larger and so better estimate.
            score = min(result.get("confirm", result["success"]).values())
            if score > self.best:
                # The criterion's success rates swing between evaluations, so the run
                # keeps its best policy by that measure (like SB3's EvalCallback).
                self.best = score
                meta = {**config, "best": {"timesteps": self.num_timesteps, **result}}
                save_policy(out / "best", self.model, self.training_env, meta)
            if result["passed"] and self.met_at is None:
                self.met_at = self.num_timesteps
                return not self.stop
            return True

    callbacks: list = [Throughput()]
    every = args.checkpoint_every
    if every is None:
        every = int(config.get("checkpoint_every", 0))
    if every > 0:
        callbacks.append(
            CheckpointCallback(
                save_freq=max(every // num_envs, 1),
                save_path=str(out / "checkpoints"),
                name_prefix=config["name"],
                save_vecnormalize=True,
            )
        )
    if config.get("criterion") and (args.stop_on_criterion or config["criterion"].get("always")):
        callbacks.append(Criterion(config["criterion"], args.stop_on_criterion))
    return callbacks


def save_policy(out: Path, model: Any, venv: Any, config: dict[str, Any]) -> None:
    """Write a policy directory: the model, its normalization statistics and ``config``.

    Args:
        out: The directory (created if missing); :func:`load_policy` reads it back.
        model: The ``stable_baselines3.PPO`` model.
        venv: The env it trains on; the statistics of the ``VecNormalize`` in its wrapper
            chain are saved (none without one).
        config: The training config (and any records of the run) for ``config.yaml``.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    model.save(out / MODEL_FILE)
    norm = _find_normalize(venv)
    if norm is not None:
        norm.save(str(out / NORMALIZE_FILE))
    (out / CONFIG_FILE).write_text(yaml.safe_dump(_plain(config), sort_keys=False))


def train(args: TrainArgs) -> Path:
    """Train PPO as configured and save model, statistics and config to ``args.out``.

    Returns:
        The output directory (load it with :func:`load_policy`).

    Raises:
        ValueError: ``args.trainer`` is not one of :data:`TRAINERS`.
    """
    if args.trainer not in TRAINERS:
        raise ValueError(f"trainer: expected one of {TRAINERS}, got {args.trainer!r}")
    if args.trainer == "fast":
        from train.fast import train_fast

        return train_fast(args)
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.utils import set_random_seed

    config = load_config(args.task, args.overrides)
    if args.timesteps is not None:
        config["timesteps"] = int(args.timesteps)
    if args.num_envs is not None:
        config["num_envs"] = int(args.num_envs)
    timesteps, num_envs = int(config["timesteps"]), int(config["num_envs"])
    out = Path(args.out) if args.out else Path("runs") / config["name"] / f"seed{args.seed}"
    out.mkdir(parents=True, exist_ok=True)

    torch.set_num_threads(args.torch_threads)
    set_random_seed(args.seed)
    ppo_kwargs = dict(config.get("ppo", {}))
    learning_rate = _lr_schedule(ppo_kwargs)
    venv = make_vec_env(config, num_envs, args.seed, num_threads=args.env_threads)
    model = PPO(
        "MlpPolicy",
        venv,
        learning_rate=learning_rate,
        policy_kwargs=_policy_kwargs(config.get("policy", {})),
        tensorboard_log=str(out / "tb") if args.tensorboard else None,
        seed=args.seed,
        device="cpu",
        verbose=1 if args.verbose >= 2 else 0,
        **ppo_kwargs,
    )
    if args.init is not None:
        _start_from(model, venv, Path(args.init))
    # Written now so that checkpoints load (load_policy reads the interface from it) and
    # rewritten with the run's timings at the end.
    (out / CONFIG_FILE).write_text(yaml.safe_dump(_plain(config), sort_keys=False))
    callbacks = _callbacks(args, config, out, num_envs)
    if args.verbose:
        print(
            f"training {config['name']}: {timesteps:,d} env steps, {num_envs} envs, "
            f"seed {args.seed}, out {out}",
            flush=True,
        )
    start = time.perf_counter()
    model.learn(
        total_timesteps=timesteps,
        callback=callbacks,
        progress_bar=args.progress_bar,
        tb_log_name="ppo",
    )
    wall = time.perf_counter() - start
    steps = int(model.num_timesteps)

    run: dict[str, Any] = {
        "args": {k: (str(v) if isinstance(v, Path) else v) for k, v in asdict(args).items()},
        "env_steps": steps,
        "wall_seconds": round(wall, 2),
        "env_steps_per_second": round(steps / wall, 1),
    }
    criterion = next((c for c in callbacks if hasattr(c, "met_at")), None)
    if criterion is not None:
        run["criterion_met_at_steps"] = criterion.met_at
        run["criterion_eval_seconds"] = round(criterion.eval_seconds, 2)
        run["train_seconds_without_eval"] = round(wall - criterion.eval_seconds, 2)
        run["criterion_history"] = criterion.history
    config["run"] = run
    save_policy(out, model, venv, config)
    venv.close()
    if args.verbose:
        print(
            f"trained {steps:,d} env steps in {wall:.1f} s ({steps / wall:,.0f} steps/s)"
            + (
                f"; criterion met at {criterion.met_at:,d} steps"
                if criterion is not None and criterion.met_at
                else ""
            )
            + f"; saved to {out}",
            flush=True,
        )
    return out


def run_record(run: str | Path) -> dict[str, Any]:
    """What :func:`train` recorded of the run in directory ``run``: the ``run`` section of
    its ``config.yaml`` (arguments, timings, ``criterion_met_at_steps`` and the like)."""
    config = yaml.safe_load((Path(run) / CONFIG_FILE).read_text()) or {}
    return config.get("run", {})


def _start_from(model: Any, venv: Any, init: Path) -> None:
    """Load the weights and normalization statistics of the run at ``init`` into ``model``
    and ``venv`` (see ``TrainArgs.init``)."""
    src = load_policy(init)
    want = (model.observation_space.shape, model.action_space.shape)
    got = (src.model.observation_space.shape, src.model.action_space.shape)
    if want != got:
        raise ValueError(
            f"init: the policy at {init} has observation and action shapes {got}, "
            f"the config needs {want}; start from a run of the same task and interface"
        )
    model.policy.load_state_dict(src.model.policy.state_dict())
    norm = _find_normalize(venv)
    stats_path = _run_files(init)[1]
    if norm is not None and stats_path.is_file():
        with stats_path.open("rb") as f:
            stats = pickle.load(f)
        # The return statistics too: the value network was fitted to rewards of that scale.
        norm.obs_rms, norm.ret_rms = stats.obs_rms, stats.ret_rms


def _plain(value: Any) -> Any:
    """Turn numpy scalars and arrays and tuples into plain YAML-safe values."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return value
