timesteps: 1000000
num_envs: 256
checkpoint_every: 500000
env:
  task: hover
  domain_randomization:
    mass: 0.2
    k2: 0.2
    inertia: 0.1
    k1: 0.1
    arm_length: 0.05
  wind_speed:
  - 0.0
  - 3.0
  gust_std: 0.4
  reward:
    alive: 2.0
    rate: 0.25
  control_hz: 20
  substeps: 25
  max_episode_steps: 200
  action_mode: ctbr
  heading_gain: 1.0
  heading_target: 0.0
nominal_actions: false
acceleration: measured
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
  learning_rate: 0.0001
  lr_final: 1.0e-05
  gamma: 0.95
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  max_grad_norm: 0.5
policy:
  net_arch:
  - 64
  - 64
  activation_fn: tanh
  log_std_init: -2.0
criterion:
  always: true
  every: 200000
  episodes: 256
  success_rate: 0.99
  radius: 0.05
  scenarios:
    nominal: {}
    wind2:
      wind_speed: 2.0
  confirm:
    episodes: 1000
    seed: 30000
    above: 0.98
name: hover_ctbr_heading
best:
  timesteps: 802816
  success:
    nominal: 0.99609375
    wind2: 1.0
  passed: true
  confirm:
    nominal: 0.997
    wind2: 0.997
  train_seconds: 16.01
