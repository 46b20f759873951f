# PPO on task waypoint (4 random waypoints within 1.5 m of (0, 0, 2) in order, then hold the
# last; evaluated on the paper's square) with a disturbance observer, the recipe of the
# shipped models/waypoint: waypoint.yaml plus the observation input
# `acceleration: external` (the low-passed difference between the measured acceleration and
# the nominal model's for the commanded thrust), 256 envs and minibatches of 2048, the
# changes that let the hover policy hold 5 cm in wind (hover_observer.yaml,
# docs/experiments.md). Keys are described in docs/training.md.
timesteps: 10000000
num_envs: 256
checkpoint_every: 1000000

# Keyword arguments of quad_gym.sb3.QuadVecEnv (docs/env-core.md).
env:
  task: waypoint
  waypoint_range: 1.5
  max_distance: 6.0
  domain_randomization: {mass: 0.2, k2: 0.2, inertia: 0.1, k1: 0.1, arm_length: 0.05}
  wind_speed: [0.0, 3.0]
  gust_std: 0.4
  reward: {alive: 3.0, pos: 1.0, rate: 0.25, waypoint_bonus: 100.0}

# Policy interface (train.ppo.Interface).
nominal_actions: thrust
acceleration: external
heading_frame: true
error_integral: 0.3
error_clip: 0.1

normalize:
  norm_obs: true
  norm_reward: true
  clip_obs: 10.0

ppo:
  n_steps: 64
  batch_size: 2048
  n_epochs: 10
  learning_rate: 5.0e-4
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  max_grad_norm: 0.5

policy:
  net_arch: [64, 64]
  activation_fn: tanh
  log_std_init: -1.0

# The square criterion, checked during training (criterion.always: every run keeps the best
# policy by it in <out>/best): every corner within 10 cm, nominal and in 2 m/s wind with
# the mass off by -20% and +20%.
criterion:
  always: true
  task: square
  every: 500000
  episodes: 32
  success_rate: 0.95
  scenarios:
    nominal: {}
    wind2_mass20:
      - {wind_speed: 2.0, params_scale: {mass: 0.8}}
      - {wind_speed: 2.0, params_scale: {mass: 1.2}}
