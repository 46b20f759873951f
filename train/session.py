"""What both trainers (``train.ppo`` and ``train.fast``) share: a run's arguments, its env
stack, the torch thread and device it uses, its record, and starting from a saved policy.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from train.config import env_kwargs, env_seed
from train.interface import HOVER_COLUMNS, Interface, Memory
from train.policy import (
    CONFIG_FILE,
    find_normalize,
    load_policy,
    load_statistics,
    restore_statistics,
)


@dataclass
class TrainArgs:
    """Arguments of one training run; None means "the config's value".

    Attributes:
        task: Name of a config in ``train/configs`` (``"hover"``, ``"waypoint"``) or a path
            to a YAML file of the same form.
        timesteps: Total env steps to train for (summed over all parallel envs).
        seed: Seed of the policy initialization, the action sampling and the env
            instances (instance i of the vector env is seeded with ``seed * 2**32 + i``,
            :func:`train.config.env_seed`, so runs of different seeds share no stream).
        num_envs: Parallel env instances in the one ``QuadVecEnv`` (a single Rust batch).
        out: Output directory; default ``runs/<task>/seed<seed>``.
        torch_threads: ``torch.set_num_threads`` for the run; None = the trainer's choice:
            one for SB3 (its small minibatches gain little from more, and the other core
            is the env's), every core for the fast trainer (its env runs on one).
        env_threads: Rust worker threads of the env (``num_threads``); None = all cores
            for SB3, one for the fast trainer.
        checkpoint_every: Save a checkpoint every this many env steps; 0 = never.
        stop_on_criterion: Stop as soon as the config's ``criterion`` (a periodic
            deterministic evaluation, e.g. the hover success criterion) is met.
        progress_bar: Show SB3's progress bar (tqdm + rich).
        tensorboard: Write TensorBoard logs under ``<out>/tb``.
        verbose: 0 silent, 1 summary lines, 2 also SB3's per-update tables.
        overrides: Nested dict merged into the config after loading (``--set`` on the CLI).
        init: A policy directory (a run, its ``best/``, a checkpoint) to start from
            instead of a fresh network: its weights and VecNormalize statistics are
            loaded before training (fine-tuning). Its observation and action sizes must
            match the config's.
        trust_pickle: Allow ``init`` to be in the pickle format of earlier runs
            (``model.zip``, ``vecnormalize.pkl``), whose loading can run code from the
            files (see ``train.policy``).
        resume: A run directory to continue where it stopped: from its own saved state or
            its newest checkpoint, whichever has more steps, with its config (``overrides``
            still apply), step count, learning-rate schedule position, optimizer state and
            normalization statistics; ``timesteps`` is the total to reach (default the
            config's), ``out`` defaults to the run itself, and its TensorBoard run goes on.
        trainer: ``"sb3"``: stable-baselines3 PPO (:func:`train`); ``"fast"``: the batched
            trainer of ``train/fast.py`` (``train.fast.train_fast``), which saves the same
            files.
    """

    task: str = "hover"
    timesteps: int | None = None
    seed: int = 0
    num_envs: int | None = None
    out: Path | None = None
    torch_threads: int | None = None
    env_threads: int | None = None
    checkpoint_every: int | None = None
    stop_on_criterion: bool = False
    progress_bar: bool = True
    tensorboard: bool = True
    verbose: int = 1
    overrides: dict[str, Any] = field(default_factory=dict)
    init: Path | None = None
    trust_pickle: bool = False
    resume: Path | None = None
    trainer: str = "sb3"


#: The values of ``TrainArgs.trainer``.
TRAINERS = ("sb3", "fast")


# ----------------------------------------------------------------------------- envs


@contextmanager
def one_torch_thread() -> Iterator[None]:
    """torch on one thread within the block: a policy's orthogonal initialisation (a QR
    factorisation) differs in its last bits with torch's thread count, and the same seed
    must give the same weights whatever ``--torch-threads`` says."""
    import torch

    before = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        yield
    finally:
        torch.set_num_threads(before)


def learner_device() -> str:
    """Where the learner runs: ``"cuda"`` when torch sees a GPU, else ``"cpu"``."""
    import torch

    return "cuda" if torch.cuda.is_available() else "cpu"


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
        seed: The run's seed: instance i is seeded with ``env_seed(seed, num_envs) + i``
            (``seed * 2**32 + i``) on the first reset; None = unseeded.
        num_threads: Rust worker threads, None = all cores.
    """
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    from quad_gym.sb3 import QuadVecEnv

    kwargs = env_kwargs(config)
    if num_threads is not None:
        kwargs["num_threads"] = num_threads
    venv = QuadVecEnv(num_envs=num_envs, **kwargs)
    venv.seed(None if seed is None else env_seed(seed, num_envs))
    interface = Interface.from_config(config)
    if interface.hover_inputs and venv.observation_space.shape[0] > HOVER_COLUMNS:
        task = config.get("env", {}).get("task")
        raise ValueError(
            f"hover_inputs: trains on env.task 'hover' and lets the policy fly the waypoint "
            f"tasks; got env.task {task!r}, whose extra inputs it would drop"
        )
    if not interface.identity:
        venv = interface_wrapper(venv, interface)
    venv = VecMonitor(venv, info_keywords=("is_success",))
    if config.get("normalize"):
        gamma = float(config.get("ppo", {}).get("gamma", 0.99))
        venv = VecNormalize(venv, gamma=gamma, **config["normalize"])
    return venv


def interface_wrapper(venv: Any, interface: Interface) -> Any:
    """Wrap a ``QuadVecEnv`` (or any SB3 VecEnv with its spaces) in ``interface``."""
    from gymnasium import spaces
    from stable_baselines3.common.vec_env import VecEnvWrapper

    class InterfaceWrapper(VecEnvWrapper):
        """A ``QuadVecEnv`` seen through an :class:`Interface` (terminal obs included)."""

        def __init__(self) -> None:
            action_space = venv.action_space
            if interface.nominal_actions:
                action_space = spaces.Box(-1.0, 1.0, (4,), np.float32)
            high = venv.observation_space.high
            if interface.extra_dims():
                big = np.full(interface.extra_dims(), np.finfo(np.float32).max, np.float32)
                high = np.concatenate([high, big])
            super().__init__(
                venv,
                observation_space=spaces.Box(-high, high, dtype=np.float32),
                action_space=action_space,
            )
            self.interface = interface
            self.memory: Memory | None = None

        def reset(self) -> np.ndarray:
            obs, self.memory = self.interface.observe(self.venv.reset())
            return obs

        def step_async(self, actions: np.ndarray) -> None:
            self.venv.step_async(self.interface.act(actions, self.memory))

        def step_wait(self) -> tuple:
            obs, rewards, dones, infos = self.venv.step_wait()
            done = np.flatnonzero(dones)
            last = obs.copy()
            for i in done:
                last[i] = infos[i]["terminal_observation"]
            rewards = self.interface.shape_rewards(rewards, last)
            out, self.memory = self.interface.observe(last, self.memory)
            if done.size:
                for i in done:
                    # A copy: the row is overwritten with the new episode's start below.
                    infos[i]["terminal_observation"] = out[i].copy()
                # The returned rows of ended instances start new episodes.
                fresh, memory = self.interface.observe(obs[done])
                out[done] = fresh
                if self.memory is not None and memory is not None:
                    self.memory.set_rows(done, memory)
            return out, rewards, dones, infos

    return InterfaceWrapper()


# ----------------------------------------------------------------------------- runs


def criterion_record(criterion: Any, wall: float) -> dict[str, Any]:
    """What a run records of its periodic criterion (``met_at``, ``eval_seconds`` and
    ``history`` of either trainer's check), given the run's wall time in seconds."""
    return {
        "criterion_met_at_steps": criterion.met_at,
        "criterion_eval_seconds": round(criterion.eval_seconds, 2),
        "train_seconds_without_eval": round(wall - criterion.eval_seconds, 2),
        "criterion_history": criterion.history,
    }


def run_record(run: str | Path) -> dict[str, Any]:
    """What :func:`train` recorded of the run in directory ``run``: the ``run`` section of
    its ``config.yaml`` (arguments, timings, ``criterion_met_at_steps`` and the like)."""
    config = yaml.safe_load((Path(run) / CONFIG_FILE).read_text()) or {}
    return config.get("run", {})


def start_from(model: Any, venv: Any, init: Path, trusted: bool) -> None:
    """Load the weights and normalization statistics of the policy at ``init`` into
    ``model`` and ``venv`` (see ``TrainArgs.init``)."""
    src = load_policy(init, trusted=trusted)
    want = (model.observation_space.shape, model.action_space.shape)
    got = (src.model.observation_space.shape, src.model.action_space.shape)
    if want != got:
        raise ValueError(
            f"init: the policy at {init} has observation and action shapes {got}, "
            f"the config needs {want}; start from a run of the same task and interface"
        )
    model.policy.load_state_dict(src.model.state_dict())
    norm = find_normalize(venv)
    if norm is not None:
        # The return statistics too: the value network was fitted to rewards of that scale.
        restore_statistics(norm, load_statistics(init, trusted=trusted))
