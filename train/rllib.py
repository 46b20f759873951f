"""RLlib PPO on the native VectorEnv: ``python -m train hover --backend rllib``.

RLlib's new API stack takes a Gymnasium VectorEnv as it is: with
``env_runners(gym_env_vectorize_mode="vector_entry_point")`` each env runner calls
``gymnasium.make_vec(..., vectorization_mode="vector_entry_point")`` once, so every env
runner holds one native ``Quad-v0`` VectorEnv (``quad_gym.vector_env.QuadVectorEnv``, one
Rust batch of ``num_envs`` instances), not N Python sub-envs. The only layer between that
batch and RLlib is :class:`InterfaceVectorEnv`, and it is there for the project's policy
format rather than for RLlib: a policy here acts through its config's
:class:`train.interface.Interface` (nominal actions, heading frame, error integral, ...),
so the network must be trained on the observations and actions the interface makes; the
wrapper applies it to the whole batch as arrays (next-step autoreset, as the native env).

Observation normalisation is RLlib's ``MeanStdFilter`` connector (its statistics merged
over the env runners after every iteration); rewards are not scaled. At the end the RLlib
module's weights and the filter's statistics are written as a policy directory of the
project's format (``policy.pt`` of an SB3 ``ActorCriticPolicy`` state dict,
``normalize.json``, ``config.yaml``; :func:`export_policy`), which
:func:`train.ppo.load_policy` and ``python -m train evaluate`` read like any other.

The config's ``ppo`` section keeps SB3's meanings: ``n_steps`` per env and rollout (the
env runners' ``rollout_fragment_length``), ``batch_size`` per minibatch, ``n_epochs``,
``learning_rate`` (linear decay to ``lr_final``), ``gamma``, ``gae_lambda``,
``clip_range``, ``ent_coef``, ``vf_coef``, ``max_grad_norm``; RLlib's KL penalty and
value clipping are off, as in SB3. Each env runner holds the config's ``num_envs``
instances, so an iteration collects ``n_steps * num_envs * num_env_runners`` env steps.
"""

from __future__ import annotations

import dataclasses
import time
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import yaml

from train.config import ENV_SEED_BLOCK, env_kwargs, env_seed, load_config
from train.interface import Interface, Memory
from train.policy import CONFIG_FILE, FORMAT, NORMALIZE_FILE, POLICY_FILE, _write, plain

#: Instance seeds of one env runner inside its run's block: runner k of run seed s seeds
#: its envs from ``s * 2**32 + k * 2**20``.
RUNNER_SEED_BLOCK = 2**20
#: Env runners one run may have (its block of 2^32 seeds, 2^20 per runner).
MAX_RUNNERS = ENV_SEED_BLOCK // RUNNER_SEED_BLOCK - 1
#: ``MeanStdFilter`` divides by ``std + 1e-8``; the exported variance is chosen so that
#: ``sqrt(var + EPSILON)`` is that divisor (variance clipped at 0).
EPSILON = 1e-8
#: The name :func:`make_env` is registered under with Ray.
ENV_NAME = "quad_gym-rllib"
_ACTIVATIONS = {"tanh": "tanh", "relu": "relu", "elu": "elu"}


class InterfaceVectorEnv(gym.vector.VectorWrapper):
    """A native ``Quad-v0`` VectorEnv seen through a policy :class:`Interface`.

    Observations (num_envs, obs_dim + interface.extra_dims()) and actions (num_envs, 4)
    are the network's; with next-step autoreset, a row whose episode ended on the
    previous step is the first observation of its new episode, and the interface's state
    restarts there. The env seeds itself: its first reset uses ``base_seed`` (instance i
    gets ``base_seed + i``) whatever seed the caller passes, since RLlib's per-runner
    ``seed + worker_index`` would give neighbouring runners overlapping streams.

    Args:
        env: A ``QuadVectorEnv`` (``gymnasium.make_vec("Quad-v0",
            vectorization_mode="vector_entry_point")``).
        interface: The policy interface (identity: observations and actions pass).
        base_seed: Seed of instance 0 on the first reset.
    """

    def __init__(self, env: gym.vector.VectorEnv, interface: Interface, base_seed: int) -> None:
        """Wrap ``env`` (see the class docstring)."""
        super().__init__(env)
        self.interface = interface
        self.base_seed = int(base_seed)
        self._seeded = False
        self.memory: Memory | None = None
        self._starts = np.ones(env.num_envs, dtype=bool)
        single = env.single_action_space
        if interface.nominal_actions:
            single = gym.spaces.Box(-1.0, 1.0, (4,), np.float32)
        high = env.single_observation_space.high
        extra = interface.extra_dims()
        if extra:
            high = np.concatenate([high, np.full(extra, np.finfo(np.float32).max, np.float32)])
        self.single_observation_space = gym.spaces.Box(-high, high, dtype=np.float32)
        self.single_action_space = single
        self.observation_space = gym.vector.utils.batch_space(
            self.single_observation_space, env.num_envs
        )
        self.action_space = gym.vector.utils.batch_space(single, env.num_envs)

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Reset every instance (the first time from ``base_seed``)."""
        first = not self._seeded
        self._seeded = True
        raw, info = self.env.reset(seed=self.base_seed if first else None, options=options)
        obs, self.memory = self.interface.observe(raw)
        self._starts[:] = False
        return obs, info

    def step(self, actions: np.ndarray) -> tuple:
        """Network actions (num_envs, 4) -> the network's observations, the env's rewards
        (shaped by the interface), terminated, truncated and info."""
        actions = np.asarray(actions, dtype=np.float32)
        if self.interface.nominal_actions or self.interface.residual:
            env_actions = self.interface.act(actions, self.memory)
        else:
            env_actions = actions
        raw, rewards, terminated, truncated, info = self.env.step(env_actions)
        shaped = self.interface.shape_rewards(rewards, raw)
        # A row that starts a new episode here had its action ignored (next-step reset).
        rewards = np.where(self._starts, rewards, shaped).astype(np.float32)
        obs, self.memory = self.interface.observe(raw, self.memory, self._starts.copy())
        self._starts = terminated | truncated
        return obs, rewards, terminated, truncated, info


def runner_seed(seed: int, worker_index: int, num_envs: int) -> int:
    """Base env seed of env runner ``worker_index`` of run seed ``seed``: inside the run's
    block (:func:`train.config.env_seed`), ``2**20`` instance seeds per runner.

    Raises:
        ValueError: ``worker_index`` beyond :data:`MAX_RUNNERS` or ``num_envs`` beyond
            2^20 (a runner's block).
    """
    if not 0 <= worker_index <= MAX_RUNNERS:
        raise ValueError(
            f"num_env_runners: expected at most {MAX_RUNNERS} env runners per run "
            f"(2**20 env seeds each), got runner {worker_index}"
        )
    if num_envs > RUNNER_SEED_BLOCK:
        raise ValueError(
            f"num_envs: expected at most 2**20 envs per env runner, got {num_envs}; "
            "add env runners instead"
        )
    return env_seed(seed, num_envs) + worker_index * RUNNER_SEED_BLOCK


def make_env(ctx: Any) -> gym.vector.VectorEnv:
    """RLlib's env creator: one native VectorEnv of ``ctx["num_envs"]`` instances through
    the config's interface.

    Args:
        ctx: RLlib's ``EnvContext`` (a dict with ``worker_index``): ``config`` (the
            training config), ``seed`` (the run seed), ``num_envs`` (set by RLlib),
            ``env_threads`` (Rust threads; None = all cores) and ``torch_threads`` (the
            env runner's torch threads, for its inference; None = torch's default).
    """
    if ctx.get("torch_threads"):
        import torch

        # The creator runs in the env runner's process: its policy inference is small.
        torch.set_num_threads(int(ctx["torch_threads"]))
    import quad_gym  # noqa: F401  (registers Quad-v0 in the env runner's process)

    config = ctx["config"]
    num_envs = int(ctx["num_envs"])
    kwargs = env_kwargs(config)
    if ctx.get("env_threads") is not None:
        kwargs["num_threads"] = int(ctx["env_threads"])
    env = gym.make_vec(
        "Quad-v0", num_envs=num_envs, vectorization_mode="vector_entry_point", **kwargs
    )
    base = runner_seed(int(ctx["seed"]), 0, num_envs)
    return InterfaceVectorEnv(env, Interface.from_config(config), base)


def runner_env(env_runner: Any) -> InterfaceVectorEnv:
    """The :class:`InterfaceVectorEnv` an RLlib env runner holds (inside RLlib's own
    info wrapper); its ``.env`` is the native VectorEnv."""
    wrapper = env_runner.env
    while not isinstance(wrapper, InterfaceVectorEnv):
        wrapper = wrapper.env
    return wrapper


def describe_runner(env_runner: Any) -> tuple[int, str, int, int]:
    """``(worker index, class of its env, num_envs, base seed)`` of an env runner."""
    wrapper = runner_env(env_runner)
    name = type(wrapper.env.unwrapped).__name__
    return int(env_runner.worker_index or 0), name, wrapper.num_envs, wrapper.base_seed


def seed_runner_env(env_runner: Any, env: Any, env_context: Any, **_: Any) -> None:
    """RLlib's ``on_environment_created`` callback: give env runner k's env its block of
    seeds (:func:`runner_seed`) before its first reset. (RLlib hands the creator a plain
    dict without the runner's index.)"""
    wrapper = runner_env(env_runner)
    index = int(env_runner.worker_index or 0)
    wrapper.base_seed = runner_seed(int(env_context["seed"]), index, wrapper.num_envs)


def algorithm_config(
    config: dict[str, Any],
    seed: int,
    num_env_runners: int,
    env_threads: int | None = None,
    torch_threads: int = 1,
) -> Any:
    """The RLlib ``PPOConfig`` of a training config (see the module docstring).

    Raises:
        ValueError: ``num_env_runners`` is negative, or the config's ``ppo`` or
            ``policy`` section has a key this backend does not map.
    """
    from ray.rllib.algorithms.ppo import PPOConfig
    from ray.rllib.connectors.env_to_module import MeanStdFilter
    from ray.rllib.core.rl_module.default_model_config import DefaultModelConfig
    from ray.tune import register_env

    register_env(ENV_NAME, make_env)
    if num_env_runners < 0:
        raise ValueError(f"num_env_runners: expected 0 or more, got {num_env_runners}")
    ppo = dict(config.get("ppo", {}))
    known = {
        "n_steps", "batch_size", "n_epochs", "learning_rate", "lr_final", "gamma",
        "gae_lambda", "clip_range", "ent_coef", "vf_coef", "max_grad_norm",
    }  # fmt: skip
    unknown = sorted(set(ppo) - known)
    if unknown:
        raise ValueError(f"ppo: the rllib backend does not map {unknown}; it reads {sorted(known)}")
    policy = dict(config.get("policy", {}))
    activation = policy.pop("activation_fn", "tanh")
    arch = policy.pop("net_arch", [64, 64])
    policy.pop("log_std_init", None)
    if activation not in _ACTIVATIONS or not isinstance(arch, list) or policy:
        raise ValueError(
            "policy: the rllib backend takes net_arch (one list for both networks), "
            f"activation_fn in {sorted(_ACTIVATIONS)} and log_std_init; got "
            f"{config.get('policy')}"
        )
    num_envs = int(config["num_envs"])
    n_steps = int(ppo.get("n_steps", 2048))
    batch = n_steps * num_envs * max(num_env_runners, 1)
    lr = float(ppo.get("learning_rate", 3e-4))
    final = ppo.get("lr_final")
    schedule: Any = lr
    if final is not None:
        schedule = [[0, lr], [int(config["timesteps"]), float(final)]]
    clip = config.get("normalize") or {}
    normalize = bool(clip.get("norm_obs", False))
    clip_obs = float(clip.get("clip_obs", 10.0))
    env_config = {
        "config": config,
        "seed": int(seed),
        "env_threads": env_threads,
        "torch_threads": torch_threads,
    }
    algo = (
        PPOConfig()
        .environment(ENV_NAME, env_config=env_config)
        .callbacks(on_environment_created=seed_runner_env)
        .env_runners(
            num_env_runners=num_env_runners,
            num_envs_per_env_runner=num_envs,
            gym_env_vectorize_mode="vector_entry_point",
            rollout_fragment_length=n_steps,
            env_to_module_connector=(
                (lambda env, spaces, device: MeanStdFilter(clip_by_value=clip_obs))
                if normalize
                else None
            ),
            num_cpus_per_env_runner=1,
            # One env runner, the local one, is enough to sample without remote actors.
            create_env_on_local_worker=num_env_runners == 0,
        )
        .learners(num_learners=0)
        .framework("torch")
        .training(
            train_batch_size_per_learner=batch,
            minibatch_size=int(ppo.get("batch_size", 64)),
            num_epochs=int(ppo.get("n_epochs", 10)),
            lr=schedule,
            gamma=float(ppo.get("gamma", 0.99)),
            lambda_=float(ppo.get("gae_lambda", 0.95)),
            clip_param=float(ppo.get("clip_range", 0.2)),
            entropy_coeff=float(ppo.get("ent_coef", 0.0)),
            vf_loss_coeff=float(ppo.get("vf_coef", 0.5)),
            grad_clip=float(ppo.get("max_grad_norm", 0.5)),
            grad_clip_by="global_norm",
            use_kl_loss=False,
            vf_clip_param=float("inf"),
        )
        .rl_module(
            model_config=DefaultModelConfig(
                fcnet_hiddens=[int(w) for w in arch],
                fcnet_activation=_ACTIVATIONS[activation],
                vf_share_layers=False,
                free_log_std=True,
                head_fcnet_hiddens=[],
            )
        )
        .debugging(seed=int(seed), log_level="ERROR")
    )
    # SB3's actions: the Gaussian's samples clipped to the action space, no rescaling.
    algo.environment(normalize_actions=False, clip_actions=True)
    return algo


def _set_log_std(algo: Any, value: float) -> None:
    """Start the policy's log standard deviation at ``value`` (SB3's ``log_std_init``)."""

    def fill(learner: Any) -> None:
        import torch

        with torch.no_grad():
            learner.module["default_policy"].pi.log_std.fill_(value)

    algo.learner_group.foreach_learner(fill)
    algo.env_runner_group.sync_weights(
        from_worker_or_learner_group=algo.learner_group, inference_only=True
    )


def _statistics(algo: Any, normalize: dict[str, Any] | None) -> dict[str, Any]:
    """``normalize.json`` from the local env runner's ``MeanStdFilter`` (merged stats)."""
    from ray.rllib.connectors.env_to_module import MeanStdFilter

    if not (normalize or {}).get("norm_obs"):
        return {"norm_obs": False, "norm_reward": False}
    runner = algo.env_runner_group.local_env_runner
    pipeline = runner._env_to_module
    found = [c for c in pipeline.connectors if isinstance(c, MeanStdFilter)]
    if not found:
        raise RuntimeError("rllib: no MeanStdFilter in the env-to-module pipeline to export")
    state = found[0].get_state()
    (agent,) = state.values()
    from ray.rllib.utils.filter import RunningStat

    (stats,) = [RunningStat.from_state(s) for s in agent["running_stats"]]
    std = np.asarray(stats.std, dtype=np.float64)
    return {
        "norm_obs": True,
        "norm_reward": False,
        "clip_obs": float(agent["clip_by_value"]),
        "clip_reward": 10.0,
        "epsilon": EPSILON,
        "gamma": float(algo.config.gamma),
        "obs_mean": np.asarray(stats.mean, dtype=np.float64).tolist(),
        # Exact where std >= 1e-4; below it the column is near constant anyway.
        "obs_var": np.maximum((std + 1e-8) ** 2 - EPSILON, 0.0).tolist(),
        "obs_count": float(stats.n),
        "ret_mean": 0.0,
        "ret_var": 1.0,
        "ret_count": 0.0,
    }


def sb3_state_dict(weights: dict[str, Any], layers: int) -> dict[str, Any]:
    """An RLlib ``DefaultPPOTorchRLModule`` state dict (separate actor and critic MLPs of
    ``layers`` hidden layers, free log std) as SB3 ``ActorCriticPolicy`` keys."""
    import torch

    def tensor(key: str) -> Any:
        return torch.as_tensor(np.asarray(weights[key]), dtype=torch.float32).clone()

    out = {}
    for k in range(layers):
        for part in ("weight", "bias"):
            out[f"mlp_extractor.policy_net.{2 * k}.{part}"] = tensor(
                f"encoder.actor_encoder.net.mlp.{2 * k}.{part}"
            )
            out[f"mlp_extractor.value_net.{2 * k}.{part}"] = tensor(
                f"encoder.critic_encoder.net.mlp.{2 * k}.{part}"
            )
    for part in ("weight", "bias"):
        out[f"action_net.{part}"] = tensor(f"pi.net.mlp.0.{part}")
        out[f"value_net.{part}"] = tensor(f"vf.net.mlp.0.{part}")
    out["log_std"] = tensor("pi.log_std")
    return out


def export_policy(algo: Any, out: Path, config: dict[str, Any]) -> None:
    """Write the algorithm's policy as a policy directory of the project's format
    (``policy.pt``, ``normalize.json``, ``config.yaml``; no optimizer state).

    Raises:
        ValueError: The module's weights do not fit the config's network (the SB3
            ``ActorCriticPolicy`` that :func:`train.ppo.load_policy` rebuilds).
    """
    import torch

    from train.policy import _network

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    weights = algo.learner_group.get_weights()["default_policy"]
    layers = len(config.get("policy", {}).get("net_arch", [64, 64]))
    env = make_env({"config": config, "seed": 0, "num_envs": 1, "env_threads": 1})
    obs_space, act_space = env.single_observation_space, env.single_action_space
    env.close()
    saved = {
        "format": FORMAT,
        "state_dict": sb3_state_dict(weights, layers),
        "observation_low": torch.as_tensor(obs_space.low),
        "observation_high": torch.as_tensor(obs_space.high),
        "action_low": torch.as_tensor(act_space.low),
        "action_high": torch.as_tensor(act_space.high),
    }
    try:
        _network(saved, config, "cpu")
    except RuntimeError as err:
        raise ValueError(
            f"rllib: the module's weights do not fit the config's network "
            f"({str(err).splitlines()[0]})"
        ) from None
    import json

    stats = json.dumps(_statistics(algo, config.get("normalize")), indent=1)
    _write(out / POLICY_FILE, lambda p: torch.save(saved, p))
    _write(out / NORMALIZE_FILE, lambda p: p.write_text(stats + "\n"))
    text = yaml.safe_dump(plain(config), sort_keys=False)
    _write(out / CONFIG_FILE, lambda p: p.write_text(text))


def train_rllib(args: Any, num_env_runners: int = 1, iterations: int | None = None) -> Path:
    """Train PPO with RLlib on a local or cluster Ray; save a policy directory.

    Args:
        args: A :class:`train.ppo.TrainArgs` (task, timesteps, seed, num_envs, out,
            env_threads, torch_threads, overrides, verbose; ``stop_on_criterion``,
            ``resume``, ``init`` and checkpoints are not supported by this backend).
        num_env_runners: Remote env runners (Ray actors of one CPU each), each with one
            native VectorEnv of ``num_envs`` instances; 0 samples in the driver.
        iterations: Stop after this many iterations (default: when ``timesteps`` env
            steps are sampled).

    Returns:
        The output directory (load it with :func:`train.ppo.load_policy`).

    Raises:
        ValueError: An option this backend does not support was given.
    """
    import ray

    if num_env_runners < 0:
        raise ValueError(f"num_env_runners: expected 0 or more, got {num_env_runners}")
    for name in ("resume", "init", "checkpoint_every", "stop_on_criterion"):
        if getattr(args, name, None):
            raise ValueError(
                f"{name}: the rllib backend does not support it; use --backend sb3 (the default)"
            )
    config = load_config(args.task, args.overrides)
    for record in ("run", "best"):
        config.pop(record, None)
    config.pop("fast", None)
    if args.timesteps is not None:
        config["timesteps"] = int(args.timesteps)
    if args.num_envs is not None:
        config["num_envs"] = int(args.num_envs)
    timesteps = int(config["timesteps"])
    out = Path(args.out) if args.out else Path("runs") / config["name"] / f"seed{args.seed}"
    out.mkdir(parents=True, exist_ok=True)
    if not ray.is_initialized():
        ray.init(log_to_driver=bool(args.verbose), include_dashboard=False)
    algo_config = algorithm_config(
        config,
        args.seed,
        num_env_runners,
        env_threads=1 if args.env_threads is None else args.env_threads,
        torch_threads=args.torch_threads or 1,
    )
    import torch

    torch.set_num_threads(args.torch_threads or 1)
    algo = algo_config.build_algo()
    log_std = config.get("policy", {}).get("log_std_init")
    if log_std is not None:
        _set_log_std(algo, float(log_std))
    if args.verbose:
        print(
            f"training {config['name']} (rllib, {num_env_runners} env runners x "
            f"{config['num_envs']} envs): {timesteps:,d} env steps, seed {args.seed}, "
            f"out {out}",
            flush=True,
        )
    start = time.perf_counter()
    steps = done = 0
    history = []
    while (iterations is None and steps < timesteps) or (
        iterations is not None and done < iterations
    ):
        result = algo.train()
        done += 1
        steps = int(result["num_env_steps_sampled_lifetime"])
        runners = result.get("env_runners", {})
        history.append(
            {
                "iteration": done,
                "env_steps": steps,
                "seconds": round(time.perf_counter() - start, 2),
                "episode_return_mean": _float(runners.get("episode_return_mean")),
            }
        )
        if args.verbose:
            print(
                f"  [{steps:>9,d} steps] iteration {done}, return "
                f"{history[-1]['episode_return_mean']}",
                flush=True,
            )
    wall = time.perf_counter() - start
    config["run"] = {
        "args": {
            k: (str(v) if isinstance(v, Path) else v) for k, v in dataclasses.asdict(args).items()
        },
        "backend": "rllib",
        "num_env_runners": num_env_runners,
        "env_steps": steps,
        "wall_seconds": round(wall, 2),
        "env_steps_per_second": round(steps / max(wall, 1e-9), 1),
        "iterations": history,
    }
    export_policy(algo, out, config)
    algo.stop()
    if args.verbose:
        print(f"trained {steps:,d} env steps in {wall:.1f} s; saved to {out}", flush=True)
    return out


def _float(value: Any) -> float | None:
    try:
        value = float(value)
    except (TypeError, ValueError):
        return None
    return None if np.isnan(value) else round(value, 3)
