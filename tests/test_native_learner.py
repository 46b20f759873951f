"""The native PPO update (``quad_gym._native.PpoLearner``, train.native.NativeLearner).

Pinned against torch autograd on an SB3 ``ActorCriticPolicy``: the loss and its gradient,
then whole updates of the fast trainer's torch path; independent of the thread count; its
inputs checked by name.
"""

from __future__ import annotations

import numpy as np
import pytest

from quad_gym._native import PpoLearner
from train.fast import PPO_DEFAULTS, _update
from train.native import NativeLearner, _native_learner

torch = pytest.importorskip("torch")

pytestmark = pytest.mark.usefixtures("one_torch_thread")

OBS, ACT = 7, 3


def _policy(activation="tanh", log_std=-0.5, seed=0):
    from gymnasium import spaces
    from stable_baselines3.common.policies import ActorCriticPolicy

    torch.manual_seed(seed)
    act = {"tanh": torch.nn.Tanh, "relu": torch.nn.ReLU}[activation]
    return ActorCriticPolicy(
        spaces.Box(-np.inf, np.inf, (OBS,), np.float32),
        spaces.Box(-1.0, 1.0, (ACT,), np.float32),
        lambda _: 1e-3,
        net_arch=[16, 12],
        activation_fn=act,
        log_std_init=log_std,
    )


def _rollout(policy, n, seed=1):
    """A rollout in the (n_steps, n_envs, ...) layout of the fast trainer's buffers, with
    old log-probabilities spread so that ratios fall on both sides of the clip range."""
    g = torch.Generator().manual_seed(seed)
    obs = torch.randn(n, OBS, generator=g)
    with torch.no_grad():
        actions, _, logp = policy(obs)
    logp_old = logp + 0.4 * torch.randn(n, generator=g)
    adv = torch.randn(n, generator=g)
    ret = torch.randn(n, generator=g)
    return tuple(x.reshape(4, n // 4, *x.shape[1:]) for x in (obs, actions, logp_old, adv, ret))


def _ppo(**kw):
    return {**PPO_DEFAULTS, "ent_coef": 0.01, "n_epochs": 1, **kw}


def _torch_loss(policy, ppo, obs, actions, logp_old, adv, ret):
    values, logp, entropy = policy.evaluate_actions(obs, actions)
    adv = (adv - adv.mean()) / (adv.std() + 1e-8)
    ratio = torch.exp(logp - logp_old)
    clip = ppo["clip_range"]
    surrogate = torch.min(adv * ratio, adv * torch.clamp(ratio, 1 - clip, 1 + clip))
    value_loss = torch.nn.functional.mse_loss(ret, values.flatten())
    return -surrogate.mean() - ppo["ent_coef"] * entropy.mean() + ppo["vf_coef"] * value_loss


def test_loss_and_gradient_equal_torch_autograd():
    policy = _policy()
    native = NativeLearner(policy, num_threads=1)
    ppo = _ppo()
    data = [x.reshape(-1, *x.shape[2:]) for x in _rollout(policy, 512)]
    ratio = torch.exp(policy.evaluate_actions(data[0], data[1])[1] - data[2]).detach()
    assert (ratio < 0.8).any() and (ratio > 1.2).any(), "the clip range is not exercised"
    policy.zero_grad()
    loss = _torch_loss(policy, ppo, *data)
    loss.backward()
    params = {id(p): p for p in policy.parameters()}
    ours_loss, ours_grad = native.learner.loss_and_gradient(
        native.params,
        *[x.numpy() for x in data],
        clip_range=ppo["clip_range"],
        ent_coef=ppo["ent_coef"],
        vf_coef=ppo["vf_coef"],
    )
    assert ours_loss == pytest.approx(loss.item(), rel=1e-5, abs=1e-6)
    flat_grad = native.flat_view(lambda p: p.grad)
    assert len(params) == len(native.tensors)
    np.testing.assert_allclose(ours_grad, flat_grad, rtol=2e-4, atol=2e-6)


@pytest.mark.parametrize("extra", [{}, {"desired_kl": 0.002}, {"max_grad_norm": 1e-3}])
def test_an_update_equals_the_torch_update(extra):
    """One minibatch per epoch, so that only the summation order differs."""
    ppo = _ppo(n_epochs=3, **extra)
    twin = _policy()
    policy = _policy()
    twin.optimizer = torch.optim.Adam(twin.parameters(), lr=1e-3, eps=1e-5)
    native = NativeLearner(policy, num_threads=1)
    data = _rollout(policy, 1024)
    ours = native.update(ppo, 1e-3, 1024, *data, seed=(0, 0))
    theirs = _update(twin, ppo, 1e-3, 1024, *data)
    for (name, a), (_, b) in zip(
        policy.state_dict().items(), twin.state_dict().items(), strict=True
    ):
        np.testing.assert_allclose(a, b, rtol=0, atol=2e-6, err_msg=name)
    for key in ("policy", "value", "kl", "clip_fraction", "learning_rate"):
        assert ours[key] == pytest.approx(theirs[key], rel=1e-3, abs=1e-6), key
    assert not np.allclose(policy.state_dict()["log_std"], -0.5), "nothing moved"


def test_the_policy_acts_with_the_updated_weights():
    policy = _policy()
    native = NativeLearner(policy, num_threads=1)
    obs = torch.randn(5, OBS)
    before = policy.predict_values(obs).detach().clone()
    native.update(_ppo(n_epochs=2), 3e-3, 256, *_rollout(policy, 1024), seed=(0, 1))
    after = policy.predict_values(obs).detach()
    assert not torch.equal(before, after)
    state = policy.state_dict()
    np.testing.assert_array_equal(native.params[-ACT:], state["log_std"].numpy())


def test_updates_are_bitwise_the_same_on_any_thread_count():
    results = []
    for threads in (1, 2, 3):
        policy = _policy()
        native = NativeLearner(policy, num_threads=threads)
        native.update(_ppo(n_epochs=2), 1e-3, 600, *_rollout(policy, 2400), seed=(4, 2))
        results.append(native.params.copy())
    for r in results[1:]:
        np.testing.assert_array_equal(r, results[0])


def test_the_minibatch_order_follows_the_seed():
    out = []
    for seed in ((0, 0), (0, 0), (0, 1)):
        policy = _policy()
        native = NativeLearner(policy, num_threads=1)
        native.update(_ppo(n_epochs=2), 1e-3, 256, *_rollout(policy, 1024), seed=seed)
        out.append(native.params.copy())
    np.testing.assert_array_equal(out[0], out[1])
    assert not np.array_equal(out[0], out[2])


def test_the_learner_choice():
    assert _native_learner(_policy(), "torch", 1) is None
    assert isinstance(_native_learner(_policy(), None, 1), NativeLearner)
    assert _native_learner(_policy("relu"), None, 1) is None
    with pytest.raises(ValueError, match=r"ppo\.learner: native needs a tanh MLP"):
        _native_learner(_policy("relu"), "native", 1)
    with pytest.raises(ValueError, match=r"ppo\.learner: expected one of"):
        _native_learner(_policy(), "jax", 1)


def _args(n=8):
    rng = np.random.default_rng(0)
    learner = PpoLearner([OBS, 4, ACT], [OBS, 4, 1], num_threads=1)
    f32 = np.float32
    return learner, [
        np.zeros(learner.n_params, f32),
        rng.normal(size=(n, OBS)).astype(f32),
        rng.normal(size=(n, ACT)).astype(f32),
        np.zeros(n, f32),
        rng.normal(size=n).astype(f32),
        rng.normal(size=n).astype(f32),
    ]


NAMES = ["params", "obs", "actions", "logp_old", "advantages", "returns"]


@pytest.mark.parametrize("i", range(6))
def test_bad_arrays_are_refused_by_name(i):
    learner, args = _args()
    wrong_dtype = list(args)
    wrong_dtype[i] = args[i].astype(np.float64)
    with pytest.raises(TypeError, match=f"{NAMES[i]}: expected a float32"):
        learner.update(*wrong_dtype)
    wrong_shape = list(args)
    wrong_shape[i] = args[i][..., :-1] if args[i].ndim == 2 else args[i][:-1]
    if i == 1:
        wrong_shape[1] = args[1][:, :-1]
    with pytest.raises(ValueError, match=NAMES[i]):
        learner.update(*wrong_shape)
    nan = [a.copy() for a in args]
    nan[i].flat[3] = np.nan
    with pytest.raises(ValueError, match=f"{NAMES[i]}: element 3 is NaN"):
        learner.update(*nan)


def test_bad_settings_are_refused_by_name():
    learner, args = _args()
    with pytest.raises(TypeError, match="learning_rat: not a PpoLearner setting"):
        learner.update(*args, learning_rat=1e-3)
    with pytest.raises(ValueError, match="learning_rate: expected a finite number >= 0"):
        learner.update(*args, learning_rate=-1.0)
    with pytest.raises(ValueError, match="batch_size"):
        learner.update(*args, batch_size=0)
    with pytest.raises(TypeError, match="n_epochs"):
        learner.update(*args, n_epochs=2.5)
    with pytest.raises(ValueError, match="seed"):
        learner.update(*args, seed=-1)
    read_only = args[0].copy()
    read_only.flags.writeable = False
    with pytest.raises(ValueError, match="params: the array is not writeable"):
        learner.update(read_only, *args[1:])
    with pytest.raises(ValueError, match="critic_sizes: the critic must have one output"):
        PpoLearner([OBS, 4, ACT], [OBS, 4, 2])
    with pytest.raises(ValueError, match="critic_sizes: actor and critic"):
        PpoLearner([OBS, 4, ACT], [OBS + 1, 4, 1])
    with pytest.raises(ValueError, match="actor_sizes"):
        PpoLearner([OBS], [OBS, 1])
    with pytest.raises(TypeError, match="actor_sizes"):
        PpoLearner(3, [OBS, 1])


def test_acting_equals_the_policy():
    policy = _policy()
    native = NativeLearner(policy, num_threads=1)
    obs = torch.randn(300, OBS)
    rng = np.random.default_rng(5)
    actions, values, logp = native.act(obs, rng)
    noise = np.random.default_rng(5).standard_normal((300, ACT), dtype=np.float32)
    with torch.no_grad():
        dist = policy.get_distribution(obs)
        mean = dist.distribution.mean
        expected = mean + dist.distribution.stddev * torch.from_numpy(noise)
        np.testing.assert_allclose(actions, expected, rtol=0, atol=1e-5)
        np.testing.assert_allclose(logp, dist.log_prob(actions), rtol=1e-5, atol=1e-5)
        np.testing.assert_allclose(values, policy.predict_values(obs).flatten(), atol=1e-5)
        np.testing.assert_allclose(native.values(obs), policy.predict_values(obs), atol=1e-5)
        deterministic, _, _ = native.learner.act(native.params, obs.numpy())
        np.testing.assert_allclose(deterministic, mean, rtol=0, atol=1e-5)
    with pytest.raises(ValueError, match="noise: expected 300 rows"):
        native.learner.act(native.params, obs.numpy(), noise[:5])
