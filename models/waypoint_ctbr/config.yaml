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
  - 12.0
  gust_std: 0.4
  reward:
    alive: 3.0
    pos: 1.0
    rate: 0.05
    waypoint_bonus: 100.0
  control_hz: 25
  substeps: 20
  max_episode_steps: 375
  action_mode: ctbr
  heading_gain: 1.0
  rate_integral_gain:
  - 25.0
  - 25.0
  - 6.25
  setpoint_delay:
  - 0
  - 18
nominal_actions: false
acceleration: measured
heading_frame: true
error_integral: 2.0
error_clip: 0.3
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
  - 128
  - 128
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
run:
  args:
    task: waypoint_ctbr
    timesteps: null
    seed: 2
    num_envs: null
    out: /tmp/h/runs/wpA2
    torch_threads: null
    env_threads: null
    checkpoint_every: null
    stop_on_criterion: true
    progress_bar: true
    tensorboard: true
    verbose: 1
    overrides: {}
    init: null
    trust_pickle: false
    resume: null
    trainer: fast
  trainer: fast
  learner: native
  env_steps: 507904
  wall_seconds: 26.81
  env_steps_per_second: 18944.3
  rollout_seconds: 2.82
  update_seconds: 22.81
  history:
  - steps: 16384
    learning_rate: 0.0004986619460396469
    ep_rew_mean: -7.7576
    ep_len_mean: 40.85
    success_rate: 0.0
  - steps: 32768
    learning_rate: 0.000497323926538229
    ep_rew_mean: -7.1468
    ep_len_mean: 43.62
    success_rate: 0.0
  - steps: 49152
    learning_rate: 0.0004959859070368111
    ep_rew_mean: -10.7337
    ep_len_mean: 44.67
    success_rate: 0.0
  - steps: 65536
    learning_rate: 0.0004946478875353932
    ep_rew_mean: -7.7328
    ep_len_mean: 46.78
    success_rate: 0.0
  - steps: 81920
    learning_rate: 0.0004933098680339754
    ep_rew_mean: -10.3235
    ep_len_mean: 49.09
    success_rate: 0.0
  - steps: 98304
    learning_rate: 0.0004919718485325575
    ep_rew_mean: -9.8377
    ep_len_mean: 53.55
    success_rate: 0.0
  - steps: 114688
    learning_rate: 0.0004906338290311396
    ep_rew_mean: -11.7578
    ep_len_mean: 56.65
    success_rate: 0.0
  - steps: 131072
    learning_rate: 0.0004892958095297217
    ep_rew_mean: -9.2102
    ep_len_mean: 61.17
    success_rate: 0.0
  - steps: 147456
    learning_rate: 0.0004879577609244734
    ep_rew_mean: -8.4607
    ep_len_mean: 64.97
    success_rate: 0.0
  - steps: 163840
    learning_rate: 0.00048661974142305553
    ep_rew_mean: -3.657
    ep_len_mean: 69.88
    success_rate: 0.0
  - steps: 180224
    learning_rate: 0.0004852816928178072
    ep_rew_mean: 4.8046
    ep_len_mean: 72.49
    success_rate: 0.0
  - steps: 196608
    learning_rate: 0.0004839436733163893
    ep_rew_mean: 4.4639
    ep_len_mean: 85.3
    success_rate: 0.0
  - steps: 212992
    learning_rate: 0.00048260565381497145
    ep_rew_mean: 38.4235
    ep_len_mean: 88.61
    success_rate: 0.0
  - steps: 229376
    learning_rate: 0.00048126763431355357
    ep_rew_mean: 49.5588
    ep_len_mean: 104.12
    success_rate: 0.0
  - steps: 245760
    learning_rate: 0.00047992958570830524
    ep_rew_mean: 60.3146
    ep_len_mean: 169.68
    success_rate: 0.0
  - steps: 262144
    learning_rate: 0.00047859156620688736
    ep_rew_mean: 309.7029
    ep_len_mean: 304.8
    success_rate: 0.0
  - steps: 278528
    learning_rate: 0.0004772535467054695
    ep_rew_mean: 497.1322
    ep_len_mean: 348.02
    success_rate: 0.0
  - steps: 294912
    learning_rate: 0.0004759155272040516
    ep_rew_mean: 667.9234
    ep_len_mean: 369.36
    success_rate: 0.0
  - steps: 311296
    learning_rate: 0.00047457750770263374
    ep_rew_mean: 666.4732
    ep_len_mean: 352.4
    success_rate: 0.0
  - steps: 327680
    learning_rate: 0.0004732394590973854
    ep_rew_mean: 780.8199
    ep_len_mean: 351.23
    success_rate: 0.0
  - steps: 344064
    learning_rate: 0.00047190143959596753
    ep_rew_mean: 864.4053
    ep_len_mean: 347.68
    success_rate: 0.0
  - steps: 360448
    learning_rate: 0.00047056342009454966
    ep_rew_mean: 893.7015
    ep_len_mean: 353.76
    success_rate: 0.027
  - steps: 376832
    learning_rate: 0.0004692254005931318
    ep_rew_mean: 1000.9606
    ep_len_mean: 367.89
    success_rate: 0.0566
  - steps: 393216
    learning_rate: 0.00046788735198788345
    ep_rew_mean: 1037.9769
    ep_len_mean: 369.28
    success_rate: 0.1333
  - steps: 409600
    learning_rate: 0.0004665493324864656
    ep_rew_mean: 1120.1717
    ep_len_mean: 375.0
    success_rate: 0.2143
  - steps: 425984
    learning_rate: 0.0004652113129850477
    ep_rew_mean: 1089.0237
    ep_len_mean: 350.98
    success_rate: 0.3636
  - steps: 442368
    learning_rate: 0.0004638732934836298
    ep_rew_mean: 1095.155
    ep_len_mean: 350.78
    success_rate: 0.4062
  - steps: 458752
    learning_rate: 0.0004625352448783815
    ep_rew_mean: 1186.5173
    ep_len_mean: 371.59
    success_rate: 0.5366
  - steps: 475136
    learning_rate: 0.0004611972253769636
    ep_rew_mean: 1246.548
    ep_len_mean: 375.0
    success_rate: 0.6042
  - steps: 491520
    learning_rate: 0.00045985920587554574
    ep_rew_mean: 1230.0062
    ep_len_mean: 369.25
    success_rate: 0.7167
  - steps: 507904
    learning_rate: 0.00045852118637412786
    ep_rew_mean: 1233.7331
    ep_len_mean: 374.07
    success_rate: 0.7561
  criterion_met_at_steps: 507904
  criterion_eval_seconds: 1.11
  train_seconds_without_eval: 25.7
  criterion_history:
  - success:
      nominal: 1.0
      wind2_mass20: 1.0
    passed: true
    train_seconds: 25.66
    timesteps: 507904
