timesteps: 4000000
num_envs: 128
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
nominal_actions: thrust
heading_frame: true
error_integral: 0.3
error_clip: 0.1
normalize:
  norm_obs: true
  norm_reward: true
  clip_obs: 10.0
ppo:
  n_steps: 64
  batch_size: 1024
  n_epochs: 10
  learning_rate: 0.0005
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  max_grad_norm: 0.5
  lr_final: 0.0001
policy:
  net_arch:
  - 64
  - 64
  activation_fn: tanh
  log_std_init: -1.0
criterion:
  every: 200000
  episodes: 256
  success_rate: 0.99
  radius: 0.05
  scenarios:
    nominal: {}
    wind2:
      wind_speed: 2.0
  always: true
name: hover
best:
  timesteps: 3200000
  success:
    nominal: 0.82421875
    wind2: 0.53125
  passed: false
