"""Train a PPO policy on a quad_gym task with stable-baselines3.

One run::

    python -m train hover --timesteps 1000000 --seed 0 --out runs/hover

builds ``quad_gym.sb3.QuadVecEnv(num_envs, **env)`` from ``train/configs/<task>.yaml``,
wraps it in ``VecMonitor`` (episode returns and lengths) and ``VecNormalize`` (running
observation normalization, optional reward scaling), and trains ``stable_baselines3.PPO``
with the config's hyperparameters. The output directory then holds::

    policy.pt          the network's weights and spaces (train/policy.py)
    normalize.json     the VecNormalize statistics (observation mean and variance, ...)
    config.yaml        the config actually used, the arguments and the run's timings
    optimizer.pt       optimizer state and step counts, for --resume
    checkpoints/       intermediate policy directories, <name>_<steps>_steps/
    best/              with a criterion: the best policy so far by that criterion
    tb/                TensorBoard logs (``tensorboard --logdir <out>/tb``)

and ``load_policy(out).predict(obs)`` applies the saved normalization and the policy in one
call. None of the files runs code when loaded (``train.policy``). The arguments are the
fields of :class:`TrainArgs`; the YAML keys are described in ``docs/training.md``.
"""

from __future__ import annotations

import time
from dataclasses import asdict
from pathlib import Path
from typing import Any

import yaml

from train.config import env_kwargs, load_config
from train.interface import Interface
from train.policy import (
    CONFIG_FILE,
    NORMALIZE_FILE,
    OPTIMIZER_FILE,
    POLICY_FILE,
    Policy,
    find_normalize,
    load_policy,
    load_statistics,
    load_weights,
    plain,
    policy_from_training,
    restore_statistics,
    save_policy,
)
from train.policy import policy_kwargs as _policy_kwargs

# Shared with train.fast; `train.ppo.TrainArgs`, `make_vec_env` etc. still work.
from train.session import (
    TRAINERS,
    TrainArgs,
    criterion_record,
    learner_device,
    make_vec_env,
    one_torch_thread,
    run_record,
    start_from,
)

__all__ = [
    "CONFIG_FILE",
    "NORMALIZE_FILE",
    "POLICY_FILE",
    "TRAINERS",
    "Interface",
    "Policy",
    "TrainArgs",
    "env_kwargs",
    "load_policy",
    "make_vec_env",
    "policy_from_training",
    "run_record",
    "save_policy",
    "train",
]


# ------------------------------------------------------------- hyperparameters


def _lr_schedule(ppo: dict[str, Any]) -> Any:
    """``learning_rate`` as a float, or a linear decay when ``lr_final`` is given."""
    lr = float(ppo.pop("learning_rate", 3e-4))
    final = ppo.pop("lr_final", None)
    if final is None:
        return lr
    final = float(final)

    def schedule(progress: float) -> float:
        # SB3's remaining progress runs from 1 to 0, and below 0 when the last rollout
        # ends past the total.
        return final + min(max(progress, 0.0), 1.0) * (lr - final)

    return schedule


# ----------------------------------------------------------------------------- envs


# ---------------------------------------------------------------------------- train


def _callbacks(args: TrainArgs, config: dict[str, Any], out: Path) -> list:
    from stable_baselines3.common.callbacks import BaseCallback

    class Throughput(BaseCallback):
        """Logs env steps/s (wall clock, updates included) to TensorBoard."""

        def _on_training_start(self) -> None:
            self.start = time.perf_counter()
            self.at_start = self.trained = self.num_timesteps

        def _on_rollout_start(self) -> None:
            # The steps the weights have learnt from: what an interrupted run saves.
            self.trained = self.model.num_timesteps

        def _on_rollout_end(self) -> None:
            elapsed = time.perf_counter() - self.start
            steps = self.num_timesteps - self.at_start
            self.logger.record("time/env_steps_per_s", steps / max(elapsed, 1e-9))

        def _on_step(self) -> bool:
            return True

    class Criterion(BaseCallback):
        """Every ``every`` env steps, a deterministic evaluation (train.evaluate); keeps
        the best policy so far in ``<out>/best``; stops once it passes if ``stop``."""

        def __init__(self, spec: dict[str, Any], stop: bool, best: float) -> None:
            super().__init__()
            self.spec, self.stop = spec, stop
            self.every = int(spec.get("every", 100_000))
            self.eval_seconds = 0.0
            self.met_at: int | None = None
            self.best = best
            self.history: list[dict[str, Any]] = []

        def _on_training_start(self) -> None:
            self.started = time.perf_counter()
            self.next_at = (self.num_timesteps // self.every + 1) * self.every

        def _on_step(self) -> bool:
            if self.num_timesteps < self.next_at:
                return True
            self.next_at += self.every
            from train.evaluate import check_criterion, criterion_rates, criterion_score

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
                rates = criterion_rates(result)
                print(f"  [{self.num_timesteps:>9,d} steps] criterion: {rates}", flush=True)
            score = criterion_score(result)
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

    class Checkpoint(BaseCallback):
        """Every ``every`` env steps, a policy directory
        ``<out>/checkpoints/<name>_<steps>_steps``."""

        def __init__(self, every: int) -> None:
            super().__init__()
            self.every = every

        def _on_training_start(self) -> None:
            self.next_at = (self.num_timesteps // self.every + 1) * self.every

        def _on_rollout_start(self) -> None:
            # Saved as a rollout starts, the weights have learnt from every step counted,
            # so a run resumed from here repeats and skips nothing.
            steps = self.model.num_timesteps
            if steps < self.next_at:
                return
            self.next_at = (steps // self.every + 1) * self.every
            where = out / "checkpoints" / f"{config['name']}_{steps}_steps"
            save_policy(where, self.model, self.training_env, config)

        def _on_step(self) -> bool:
            return True

    callbacks: list = [Throughput()]
    every = args.checkpoint_every
    if every is None:
        every = int(config.get("checkpoint_every", 0))
    if every > 0:
        callbacks.append(Checkpoint(every))
    if config.get("criterion") and (args.stop_on_criterion or config["criterion"].get("always")):
        callbacks.append(Criterion(config["criterion"], args.stop_on_criterion, _best(out)))
    return callbacks


def _best(out: Path) -> float:
    """The criterion score of the policy in ``<out>/best`` (a resumed run keeps it unless
    it does better), -1 without one."""
    path = out / "best" / CONFIG_FILE
    if not path.is_file():
        return -1.0
    best = (yaml.safe_load(path.read_text()) or {}).get("best", {})
    rates = best.get("confirm", best.get("success"))
    return min(rates.values()) if rates else -1.0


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

    source = None
    if args.resume is not None:
        config, source, done = _resume_point(args)
    else:
        config, done = load_config(args.task, args.overrides), 0
    if args.timesteps is not None:
        config["timesteps"] = int(args.timesteps)
    if args.num_envs is not None:
        config["num_envs"] = int(args.num_envs)
    timesteps, num_envs = int(config["timesteps"]), int(config["num_envs"])
    if source is not None and done >= timesteps:
        raise ValueError(
            f"resume: the run at {args.resume} has trained {done:,d} of its {timesteps:,d} "
            "env steps; pass a larger total with --timesteps to train on"
        )
    if args.out:
        out = Path(args.out)
    elif args.resume is not None:
        out = Path(args.resume)
    else:
        out = Path("runs") / config["name"] / f"seed{args.seed}"
    out.mkdir(parents=True, exist_ok=True)

    set_random_seed(args.seed)
    ppo_kwargs = dict(config.get("ppo", {}))
    learning_rate = _lr_schedule(ppo_kwargs)
    venv = make_vec_env(config, num_envs, args.seed, num_threads=args.env_threads)
    with one_torch_thread():
        model = PPO(
            "MlpPolicy",
            venv,
            learning_rate=learning_rate,
            policy_kwargs=_policy_kwargs(config.get("policy", {})),
            tensorboard_log=str(out / "tb") if args.tensorboard else None,
            seed=args.seed,
            device=learner_device(),
            verbose=1 if args.verbose >= 2 else 0,
            **ppo_kwargs,
        )
    torch.set_num_threads(args.torch_threads or 1)
    if args.init is not None:
        start_from(model, venv, Path(args.init), args.trust_pickle)
    if source is not None:
        _restore(model, venv, source)
    # Written now so that checkpoints load (load_policy reads the interface from it) and
    # rewritten with the run's timings at the end.
    (out / CONFIG_FILE).write_text(yaml.safe_dump(plain(config), sort_keys=False))
    callbacks = _callbacks(args, config, out)
    if args.verbose:
        resumed = f" from {done:,d} ({source})" if source is not None else ""
        print(
            f"training {config['name']}: {timesteps:,d} env steps{resumed}, {num_envs} envs, "
            f"seed {args.seed}, out {out}",
            flush=True,
        )
    start = time.perf_counter()
    interrupted = False
    try:
        model.learn(
            total_timesteps=timesteps - done,
            callback=callbacks,
            progress_bar=args.progress_bar,
            tb_log_name="ppo",
            # Resumed: the step count, the schedule and the TensorBoard run go on.
            reset_num_timesteps=source is None,
        )
    except KeyboardInterrupt:
        interrupted = True
        model.num_timesteps = next(c.trained for c in callbacks if hasattr(c, "trained"))
    wall = time.perf_counter() - start
    steps = int(model.num_timesteps)

    run: dict[str, Any] = {
        "args": {k: (str(v) if isinstance(v, Path) else v) for k, v in asdict(args).items()},
        "env_steps": steps,
        "wall_seconds": round(wall, 2),
        "env_steps_per_second": round((steps - done) / wall, 1),
    }
    if source is not None:
        run["resumed_from"] = {"env_steps": done, "state": str(source)}
    if interrupted:
        run["interrupted"] = True
    criterion = next((c for c in callbacks if hasattr(c, "met_at")), None)
    if criterion is not None:
        run.update(criterion_record(criterion, wall))
    config["run"] = run
    save_policy(out, model, venv, config)
    venv.close()
    if interrupted:
        if args.verbose:
            print(
                f"interrupted at {steps:,d} env steps; saved to {out}; continue it with "
                f"--resume {out}",
                flush=True,
            )
        raise KeyboardInterrupt
    if args.verbose:
        print(
            f"trained {steps - done:,d} env steps in {wall:.1f} s "
            f"({(steps - done) / wall:,.0f} steps/s)"
            + (
                f"; criterion met at {criterion.met_at:,d} steps"
                if criterion is not None and criterion.met_at
                else ""
            )
            + f"; saved to {out}",
            flush=True,
        )
    return out


def _saved_states(run: Path) -> list[tuple[int, Path]]:
    """``(env steps, directory)`` of each saved training state of a run: the run itself,
    then its checkpoints."""
    dirs = [run, *sorted((run / "checkpoints").glob("*_steps"))]
    states = []
    for d in dirs:
        if (d / POLICY_FILE).is_file() and (d / OPTIMIZER_FILE).is_file():
            states.append((int(load_weights(d / OPTIMIZER_FILE)["num_timesteps"]), d))
    return states


def _resume_point(args: TrainArgs) -> tuple[dict[str, Any], Path, int]:
    """The config, state directory and step count a resumed run starts from."""
    run = Path(args.resume)
    if args.init is not None:
        raise ValueError("resume: continues a run from its own weights; drop init (--init)")
    states = _saved_states(run)
    if not states:
        raise FileNotFoundError(
            f"resume: expected a run directory with a saved state ({POLICY_FILE} and "
            f"{OPTIMIZER_FILE}, in it or in checkpoints/), got {run}"
        )
    # The newest state; on a tie the run's own, saved last.
    done, source = max(states, key=lambda state: state[0])
    config = load_config(run / CONFIG_FILE, args.overrides)
    for record in ("run", "best"):
        config.pop(record, None)
    task = load_config(args.task)["name"]
    if config["name"] != task:
        raise ValueError(
            f"resume: the run at {run} trained config {config['name']!r}, not {task!r}; "
            f"resume it with python -m train {config['name']} --resume {run}"
        )
    return config, source, done


def _restore(model: Any, venv: Any, source: Path) -> None:
    """Put the training state saved in ``source`` into ``model`` and ``venv``."""
    progress = load_weights(source / OPTIMIZER_FILE)
    try:
        model.policy.load_state_dict(load_weights(source / POLICY_FILE)["state_dict"])
        model.policy.optimizer.load_state_dict(progress["optimizer"])
    except (RuntimeError, ValueError) as err:
        raise ValueError(
            f"resume: the network saved in {source} does not fit the config's "
            f"({str(err).splitlines()[0]}); resume with the run's own policy settings"
        ) from None
    model.num_timesteps = int(progress["num_timesteps"])
    model._n_updates = int(progress["n_updates"])
    norm = find_normalize(venv)
    if norm is not None:
        restore_statistics(norm, load_statistics(source))
