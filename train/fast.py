"""PPO built for the native batch: the trainer behind ``python -m train ... --trainer fast``.

SB3's ``PPO.learn`` spends almost all of its time outside the simulator: a list of N info
dicts and per-env Python loops in its wrappers on every step, and many small minibatches in
the update. This trainer runs the same algorithm (clipped surrogate, GAE, value loss,
advantage normalisation per minibatch, linear learning-rate decay, bootstrapping of
truncated episodes from their final observation) on the same objects, so a run saves and
loads exactly like an SB3 run (:func:`train.ppo.load_policy`):

* the policy is the ``ActorCriticPolicy`` of an SB3 ``PPO`` built from the config;
* observation and reward normalisation are the statistics of the run's ``VecNormalize``,
  updated as ``VecNormalize.step_wait`` does;
* the env is stepped through ``QuadVecEnv.core`` (same-step autoreset) and the
  :class:`train.interface.Interface` transforms, as arrays, with no per-env Python;
* two kernels are swapped for faster ones computing the same function: tanh as
  ``2 sigmoid(2x) - 1`` on the CPU (:class:`FastTanh`; torch's own CPU tanh is several
  times slower than its sigmoid and was most of an MLP's forward pass), and Adam's fused
  step.

The config's ``ppo`` section keeps SB3's meanings (``n_steps`` per env and rollout,
``batch_size`` per minibatch, ``n_epochs`` ...); a ``fast`` section, when present,
overrides keys of ``ppo``, ``num_envs`` and ``criterion`` for this trainer only. Two keys
are this trainer's own: ``ppo.privileged_critic`` switches on :mod:`train.privileged`'s
asymmetric critic, and ``ppo.desired_kl`` adapts the learning rate after every minibatch to
keep the policy's KL step near it (divided by 1.5 above twice it, multiplied by 1.5 below
half of it, within [1e-5, 1e-2]), the schedule of Rudin et al., "Learning to walk in
minutes using massively parallel deep reinforcement learning" (CoRL 2021), in place of
``learning_rate``'s decay.
"""

from __future__ import annotations

import os
import time
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from train.config import load_config
from train.interface import Interface
from train.native import _native_learner
from train.policy import (
    CONFIG_FILE,
    plain,
    policy_from_training,
    policy_kwargs,
    save_policy,
)
from train.rollout import NativeRollout, PythonRollout
from train.session import (
    TrainArgs,
    criterion_record,
    learner_device,
    make_vec_env,
    one_torch_thread,
    start_from,
)

#: Keys of the ``ppo`` section this trainer reads (SB3 ``PPO`` meanings), with SB3's
#: defaults.
PPO_DEFAULTS: dict[str, Any] = {
    "n_steps": 2048,
    "batch_size": 64,
    "n_epochs": 10,
    "learning_rate": 3e-4,
    "lr_final": None,
    "gamma": 0.99,
    "gae_lambda": 0.95,
    "clip_range": 0.2,
    "ent_coef": 0.0,
    "vf_coef": 0.5,
    "max_grad_norm": 0.5,
    "target_kl": None,
    "normalize_advantage": True,
    "desired_kl": None,
    "learner": None,
    "rollout": None,
    "privileged_critic": False,
}


def fast_tanh_module() -> type:
    """An ``nn.Module`` class equal to ``torch.nn.Tanh`` up to float rounding (absolute
    error below 1e-6), faster on the CPU; on other devices it is ``torch.tanh``."""
    import torch

    class TanhThroughSigmoid(torch.autograd.Function):
        """tanh as ``2 sigmoid(2x) - 1``, with the derivative ``1 - y^2`` from the output."""

        @staticmethod
        def forward(ctx: Any, x: Any) -> Any:
            y = torch.sigmoid(x * 2.0).mul_(2.0).sub_(1.0)
            ctx.save_for_backward(y)
            return y

        @staticmethod
        def backward(ctx: Any, grad: Any) -> Any:
            (y,) = ctx.saved_tensors
            return grad * (1.0 - y * y)

    fn = TanhThroughSigmoid

    class FastTanh(torch.nn.Module):
        def forward(self, x: Any) -> Any:
            if x.device.type != "cpu":
                return torch.tanh(x)
            return fn.apply(x)

    return FastTanh


def fast_config(task: str | Path, overrides: dict[str, Any] | None = None) -> dict[str, Any]:
    """The config of ``task`` as this trainer runs it: its ``fast`` section merged over
    the rest (see the module docstring)."""
    from train.config import _merge

    config = load_config(task, overrides)
    fast = config.pop("fast", None) or {}
    return _merge(config, fast)


def _lr(ppo: dict[str, Any], progress_done: float) -> float:
    """Learning rate after a fraction ``progress_done`` in [0, 1] of the run."""
    lr = float(ppo["learning_rate"])
    final = ppo.get("lr_final")
    if final is None:
        return lr
    done = min(max(progress_done, 0.0), 1.0)
    return float(lr + done * (float(final) - lr))


def train_fast(args: TrainArgs) -> Path:
    """Train PPO on the native batch as configured; save like :func:`train.ppo.train`.

    Returns:
        The output directory (load it with :func:`train.ppo.load_policy`).
    """
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.utils import set_random_seed

    for name, value in (("resume", args.resume), ("checkpoint_every", args.checkpoint_every)):
        if value:
            raise ValueError(
                f"{name}: the fast trainer does not support it yet; use --trainer sb3, or "
                "--init RUN to start from a saved policy"
            )
    config = fast_config(args.task, args.overrides)
    if args.timesteps is not None:
        config["timesteps"] = int(args.timesteps)
    if args.num_envs is not None:
        config["num_envs"] = int(args.num_envs)
    timesteps, num_envs = int(config["timesteps"]), int(config["num_envs"])
    out = Path(args.out) if args.out else Path("runs") / config["name"] / f"seed{args.seed}"
    out.mkdir(parents=True, exist_ok=True)
    ppo = {**PPO_DEFAULTS, **config.get("ppo", {})}
    unknown = sorted(set(ppo) - set(PPO_DEFAULTS))
    if unknown:
        raise ValueError(
            f"ppo: the fast trainer does not know {unknown}; it reads {sorted(PPO_DEFAULTS)}"
        )
    n_steps, batch = int(ppo["n_steps"]), int(ppo["batch_size"])
    gamma, lam = float(ppo["gamma"]), float(ppo["gae_lambda"])

    # With the env on one thread nothing else spins: the update may take every core.
    torch.set_num_threads(args.torch_threads or _cores())
    set_random_seed(args.seed)
    # One env thread unless asked: a step of a few hundred envs is too short to split, and
    # a worker spinning between steps would take the core torch's update needs.
    env_threads = 1 if args.env_threads is None else args.env_threads
    venv = make_vec_env(config, num_envs, args.seed, num_threads=env_threads)
    # The SB3 model holds the policy and its optimiser, and saves them as SB3 does; a
    # rollout buffer of one step is all it allocates that this trainer does not use.
    kwargs = policy_kwargs(config.get("policy", {}))
    if kwargs["activation_fn"] is torch.nn.Tanh:
        kwargs["activation_fn"] = fast_tanh_module()
    with one_torch_thread():
        model = PPO(
            "MlpPolicy",
            venv,
            learning_rate=float(ppo["learning_rate"]),
            n_steps=1,
            batch_size=num_envs,
            gamma=gamma,
            policy_kwargs=kwargs,
            seed=args.seed,
            device=learner_device(),
            verbose=0,
        )
    if args.init is not None:
        start_from(model, venv, Path(args.init), args.trust_pickle)
    policy = model.policy
    threads = args.torch_threads or _cores()
    native = _native_learner(policy, ppo.get("learner"), threads)
    critic = _critic(config, ppo, venv, policy, native, threads)
    extra = list(critic.parameters()) if isinstance(critic, torch.nn.Module) else []
    # SB3's Adam settings (eps 1e-5) with the fused step, a few kernels instead of
    # several per parameter tensor.
    policy.optimizer = torch.optim.Adam(
        list(policy.parameters()) + extra, lr=float(ppo["learning_rate"]), eps=1e-5, fused=True
    )
    policy.set_training_mode(False)
    if native is not None:
        # torch then only evaluates the criterion; its threads would wait on the learner's.
        torch.set_num_threads(args.torch_threads or 1)
    rollouts = _rollouts(venv, config, ppo, policy, native, gamma, lam, args.seed, critic)
    (out / CONFIG_FILE).write_text(yaml.safe_dump(plain(config), sort_keys=False))

    criterion = _Criterion(config, args, out) if _criterion_on(config, args) else None
    writer = _writer(out, args)
    if args.verbose:
        print(
            f"training {config['name']} (fast trainer): {timesteps:,d} env steps, "
            f"{num_envs} envs, seed {args.seed}, out {out}",
            flush=True,
        )
    start = time.perf_counter()
    rollout_seconds = update_seconds = 0.0
    lr = float(ppo["learning_rate"])
    rollouts.reset()
    steps = 0
    iteration = 0
    history: list[dict[str, Any]] = []
    progress = _progress(args, timesteps)
    stopped = False
    while steps < timesteps and not stopped:
        t0 = time.perf_counter()
        rollout = rollouts.collect()
        steps += n_steps * num_envs
        t1 = time.perf_counter()
        rollout_seconds += t1 - t0
        if ppo.get("desired_kl") is None:
            lr = _lr(ppo, steps / timesteps)
        if native is not None and critic is not None:
            # The actor's update alone (its own value head unused); then the critic's.
            actor_ppo = {**ppo, "vf_coef": 0.0}
            stats = native.update(actor_ppo, lr, batch, *rollout[:5], seed=(args.seed, iteration))
            mix = np.random.SeedSequence([args.seed, iteration, 1]).generate_state(1, np.uint64)
            value_seed = int(mix[0] >> np.uint64(1))
            stats["value"] = critic.update(
                ppo, lr, batch, rollout[0], rollout[5], rollout[4], value_seed
            )
        elif native is not None:
            stats = native.update(ppo, lr, batch, *rollout, seed=(args.seed, iteration))
        else:
            stats = _update(policy, ppo, lr, batch, *rollout, critic=critic)
        lr = stats["learning_rate"]
        update_seconds += time.perf_counter() - t1
        iteration += 1
        if progress is not None:
            progress.update(n_steps * num_envs)
        history.append(_summary(rollouts, stats, steps))
        _log(writer, history[-1], stats, start, criterion)
        if criterion is not None and criterion.due(steps):
            stopped = criterion.check(model, venv, steps, time.perf_counter() - start)
    if progress is not None:
        progress.close()
    wall = time.perf_counter() - start

    run: dict[str, Any] = {
        "args": {k: (str(v) if isinstance(v, Path) else v) for k, v in vars(args).items()},
        "trainer": "fast",
        "learner": "torch" if native is None else "native",
        "env_steps": steps,
        "wall_seconds": round(wall, 2),
        "env_steps_per_second": round(steps / wall, 1),
        "rollout_seconds": round(rollout_seconds, 2),
        "update_seconds": round(update_seconds, 2),
        "history": history,
    }
    if criterion is not None:
        run.update(criterion_record(criterion, wall))
    config["run"] = run
    if critic is not None:
        # The saved optimiser is the policy's own, as SB3 loads it.
        policy.optimizer = torch.optim.Adam(policy.parameters(), lr=lr, eps=1e-5)
    save_policy(out, model, venv, config)
    if writer is not None:
        writer.close()
    venv.close()
    if args.verbose:
        met = criterion.met_at if criterion is not None else None
        print(
            f"trained {steps:,d} env steps in {wall:.1f} s ({steps / wall:,.0f} steps/s; "
            f"rollouts {rollout_seconds:.1f} s, updates {update_seconds:.1f} s)"
            + (f"; criterion met at {met:,d} steps" if met else "")
            + f"; saved to {out}",
            flush=True,
        )
    return out


def _cores() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()


def _critic(
    config: dict[str, Any],
    ppo: dict[str, Any],
    venv: Any,
    policy: Any,
    native: Any,
    threads: int,
) -> Any:
    """The asymmetric critic when ``ppo.privileged_critic`` (else None): a
    :class:`train.privileged.NativeCritic` beside the native learner, a torch module beside
    torch's. It runs on the Python rollout."""
    if not ppo["privileged_critic"]:
        return None
    if ppo.get("rollout") not in (None, "python"):
        raise ValueError(
            "ppo.rollout: the privileged critic runs with 'python' only; set "
            "ppo.rollout: python or leave it out"
        )
    from train.privileged import NativeCritic, critic_arch, make_critic

    obs_dim = int(np.prod(venv.observation_space.shape))
    arch = critic_arch(config.get("policy", {}))
    if native is not None:
        return NativeCritic(obs_dim, arch, threads)
    return make_critic(obs_dim, arch, policy.device, fast_tanh_module())


def _update(
    policy,
    ppo,
    lr,
    batch,
    obs,
    actions,
    logp_old,
    advantages,
    returns,
    privileged=None,
    critic=None,
) -> dict:
    """``n_epochs`` passes of clipped-surrogate minibatch steps over the rollout; with a
    ``critic``, its values of the observations and ``privileged`` in place of the
    policy's."""
    import torch

    params = [p for group in policy.optimizer.param_groups for p in group["params"]]

    for group in policy.optimizer.param_groups:
        group["lr"] = lr
    policy.set_training_mode(True)
    n = obs.shape[0] * obs.shape[1]
    flat = (
        obs.reshape(n, -1),
        actions.reshape(n, -1),
        logp_old.reshape(n),
        advantages.reshape(n),
        returns.reshape(n),
    )
    extra = None if critic is None else privileged.reshape(n, -1)
    clip = float(ppo["clip_range"])
    ent_coef, vf_coef = float(ppo["ent_coef"]), float(ppo["vf_coef"])
    max_norm = float(ppo["max_grad_norm"])
    target_kl = ppo.get("target_kl")
    batch = min(batch, n)
    losses: dict[str, list[float]] = {"policy": [], "value": [], "kl": [], "clip_fraction": []}
    done = False
    for _ in range(int(ppo["n_epochs"])):
        order = torch.randperm(n, device=obs.device)
        for first in range(0, n - batch + 1, batch):
            idx = order[first : first + batch]
            o, a, lp_old, adv, ret = (x[idx] for x in flat)
            values, logp, entropy = policy.evaluate_actions(o, a)
            if critic is not None:
                values = critic(torch.cat([o, extra[idx]], dim=1))
            if ppo["normalize_advantage"] and batch > 1:
                adv = (adv - adv.mean()) / (adv.std() + 1e-8)
            ratio = torch.exp(logp - lp_old)
            surrogate = torch.min(adv * ratio, adv * torch.clamp(ratio, 1 - clip, 1 + clip))
            policy_loss = -surrogate.mean()
            value_loss = torch.nn.functional.mse_loss(ret, values.flatten())
            entropy_loss = -torch.mean(-logp) if entropy is None else -torch.mean(entropy)
            loss = policy_loss + ent_coef * entropy_loss + vf_coef * value_loss
            with torch.no_grad():
                log_ratio = logp - lp_old
                kl = torch.mean((torch.exp(log_ratio) - 1) - log_ratio).item()
            if target_kl is not None and kl > 1.5 * float(target_kl):
                done = True
                break
            desired = ppo.get("desired_kl")
            if desired is not None:
                if kl > 2.0 * float(desired):
                    lr = max(lr / 1.5, 1e-5)
                elif kl < 0.5 * float(desired):
                    lr = min(lr * 1.5, 1e-2)
                for group in policy.optimizer.param_groups:
                    group["lr"] = lr
            policy.optimizer.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(params, max_norm)
            policy.optimizer.step()
            losses["policy"].append(policy_loss.item())
            losses["value"].append(value_loss.item())
            losses["kl"].append(kl)
            losses["clip_fraction"].append(torch.mean((torch.abs(ratio - 1) > clip).float()).item())
        if done:
            break
    policy.set_training_mode(False)
    out = {k: float(np.mean(v)) if v else float("nan") for k, v in losses.items()}
    out["learning_rate"] = lr
    return out


def _criterion_on(config: dict[str, Any], args: TrainArgs) -> bool:
    spec = config.get("criterion")
    return bool(spec) and (args.stop_on_criterion or bool(spec.get("always")))


class _Criterion:
    """The config's criterion every ``every`` env steps: best policy kept in
    ``<out>/best``, training stopped once it passes if ``--stop-on-criterion``."""

    def __init__(self, config: dict[str, Any], args: TrainArgs, out: Path) -> None:
        self.config, self.spec, self.out = config, config["criterion"], out
        self.stop = args.stop_on_criterion
        self.verbose = args.verbose
        self.every = int(self.spec.get("every", 100_000))
        self.next_at = self.every
        self.eval_seconds = 0.0
        self.met_at: int | None = None
        self.best = -1.0
        self.history: list[dict[str, Any]] = []

    def due(self, steps: int) -> bool:
        if steps < self.next_at:
            return False
        while self.next_at <= steps:
            self.next_at += self.every
        return True

    def check(self, model: Any, venv: Any, steps: int, elapsed: float) -> bool:
        """Evaluate; True when training should stop."""
        from train.evaluate import check_criterion, criterion_rates, criterion_score

        t0 = time.perf_counter()
        result = check_criterion(policy_from_training(model, venv, self.config), self.spec)
        result["train_seconds"] = round(elapsed - self.eval_seconds, 2)
        self.eval_seconds += time.perf_counter() - t0
        result["timesteps"] = steps
        self.history.append(result)
        if self.verbose:
            print(f"  [{steps:>9,d} steps] criterion: {criterion_rates(result)}", flush=True)
        score = criterion_score(result)
        if score > self.best:
            self.best = score
            meta = {**self.config, "best": {"timesteps": steps, **result}}
            save_policy(self.out / "best", model, venv, meta)
        if result["passed"] and self.met_at is None:
            self.met_at = steps
            return self.stop
        return False


def _writer(out: Path, args: TrainArgs) -> Any:
    if not args.tensorboard:
        return None
    try:
        from torch.utils.tensorboard import SummaryWriter
    except ImportError:
        return None
    return SummaryWriter(str(out / "tb" / "fast"))


def _progress(args: TrainArgs, total: int) -> Any:
    if not args.progress_bar:
        return None
    from tqdm.rich import tqdm

    return tqdm(total=total, unit="steps", unit_scale=True)


def _rollouts(
    venv, config, ppo, policy, native, gamma: float, lam: float, seed: int, critic=None
) -> Any:
    """The run's rollouts: native (:class:`NativeRollout`) unless ``ppo.rollout`` says
    ``python``, the learner is torch's, the interface is one the collector lacks, or there
    is a privileged ``critic`` (the collector gives both networks one input)."""
    mode = ppo.get("rollout")
    if mode not in (None, "native", "python"):
        raise ValueError(f"ppo.rollout: expected null, 'native' or 'python', got {mode!r}")
    n_steps = int(ppo["n_steps"])
    usable = (
        critic is None
        and native is not None
        and NativeRollout.supports(Interface.from_config(config))
    )
    if mode == "native" and not usable:
        raise ValueError(
            "ppo.rollout: 'native' needs the native learner, no privileged critic and an "
            "interface without residual or history; set ppo.rollout: python"
        )
    if usable and mode != "python":
        mix = np.random.SeedSequence([seed, 2]).generate_state(1, np.uint64)
        return NativeRollout(venv, config, native, n_steps, gamma, lam, int(mix[0] >> 1))
    return PythonRollout(venv, config, policy, native, n_steps, gamma, lam, seed, critic)


def _summary(rollouts: Any, stats: dict, steps: int) -> dict[str, Any]:
    """One iteration's record: env steps, learning rate and the episodes that ended."""
    row: dict[str, Any] = {"steps": steps, "learning_rate": stats["learning_rate"]}
    if rollouts.finished:
        returns, lengths, success = zip(*rollouts.finished, strict=True)
        row["ep_rew_mean"] = round(float(np.mean(returns)), 4)
        row["ep_len_mean"] = round(float(np.mean(lengths)), 2)
        row["success_rate"] = round(float(np.mean(success)), 4)
        rollouts.finished.clear()
    return row


def _log(writer: Any, row: dict[str, Any], stats: dict, start: float, crit: Any) -> None:
    if writer is None:
        return
    steps = row["steps"]
    for key, value in stats.items():
        writer.add_scalar(f"train/{key}", value, steps)
    elapsed = time.perf_counter() - start - (crit.eval_seconds if crit else 0.0)
    writer.add_scalar("time/env_steps_per_s", steps / max(elapsed, 1e-9), steps)
    for key in ("ep_rew_mean", "ep_len_mean", "success_rate"):
        if key in row:
            writer.add_scalar(f"rollout/{key}", row[key], steps)
