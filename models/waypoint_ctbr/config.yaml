timesteps: 6000000
num_envs: 256
checkpoint_every: 1000000
env:
  task: waypoint
  waypoint_range: 1.5
  max_distance: 6.0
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
    alive: 3.0
    pos: 1.0
    rate: 0.25
    waypoint_bonus: 100.0
  control_hz: 25
  substeps: 20
  max_episode_steps: 375
  action_mode: ctbr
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
  learning_rate: 0.0005
  gamma: 0.96
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  max_grad_norm: 0.5
  lr_final: 1.0e-05
policy:
  net_arch:
  - 64
  - 64
  activation_fn: tanh
  log_std_init: -1.0
criterion:
  always: true
  task: square
  every: 500000
  episodes: 32
  success_rate: 0.95
  scenarios:
    nominal: {}
    wind2_mass20:
    - wind_speed: 2.0
      params_scale:
        mass: 0.8
    - wind_speed: 2.0
      params_scale:
        mass: 1.2
name: waypoint_ctbr
best:
  timesteps: 507904
  success:
    nominal: 1.0
    wind2_mass20: 1.0
  passed: true
  train_seconds: 10.65
