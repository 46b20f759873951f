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
  - 6.0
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
  heading_gain: 1.0
nominal_actions: false
acceleration: measured
heading_frame: true
error_integral: 1.0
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
run:
  args:
    task: waypoint_ctbr
    timesteps: null
    seed: 0
    num_envs: null
    out: null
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
  wall_seconds: 6.26
  env_steps_per_second: 81102.7
  rollout_seconds: 1.54
  update_seconds: 3.97
  history:
  - steps: 16384
    learning_rate: 0.0004986619460396469
    ep_rew_mean: -22.5827
    ep_len_mean: 41.93
    success_rate: 0.0
  - steps: 32768
    learning_rate: 0.000497323926538229
    ep_rew_mean: -22.9685
    ep_len_mean: 44.32
    success_rate: 0.0
  - steps: 49152
    learning_rate: 0.0004959859070368111
    ep_rew_mean: -23.6889
    ep_len_mean: 47.18
    success_rate: 0.0
  - steps: 65536
    learning_rate: 0.0004946478875353932
    ep_rew_mean: -25.8058
    ep_len_mean: 51.56
    success_rate: 0.0
  - steps: 81920
    learning_rate: 0.0004933098680339754
    ep_rew_mean: -24.2815
    ep_len_mean: 56.12
    success_rate: 0.0
  - steps: 98304
    learning_rate: 0.0004919718485325575
    ep_rew_mean: -22.307
    ep_len_mean: 56.78
    success_rate: 0.0
  - steps: 114688
    learning_rate: 0.0004906338290311396
    ep_rew_mean: -23.0834
    ep_len_mean: 60.18
    success_rate: 0.0
  - steps: 131072
    learning_rate: 0.0004892958095297217
    ep_rew_mean: -24.891
    ep_len_mean: 63.97
    success_rate: 0.0
  - steps: 147456
    learning_rate: 0.0004879577609244734
    ep_rew_mean: -27.0261
    ep_len_mean: 70.62
    success_rate: 0.0
  - steps: 163840
    learning_rate: 0.00048661974142305553
    ep_rew_mean: -31.1456
    ep_len_mean: 79.73
    success_rate: 0.0
  - steps: 180224
    learning_rate: 0.0004852816928178072
    ep_rew_mean: -31.5487
    ep_len_mean: 87.49
    success_rate: 0.0
  - steps: 196608
    learning_rate: 0.0004839436733163893
    ep_rew_mean: -24.966
    ep_len_mean: 85.1
    success_rate: 0.0
  - steps: 212992
    learning_rate: 0.00048260565381497145
    ep_rew_mean: -43.238
    ep_len_mean: 119.59
    success_rate: 0.0
  - steps: 229376
    learning_rate: 0.00048126763431355357
    ep_rew_mean: -41.4703
    ep_len_mean: 148.84
    success_rate: 0.0
  - steps: 245760
    learning_rate: 0.00047992958570830524
    ep_rew_mean: -22.1409
    ep_len_mean: 224.4
    success_rate: 0.0
  - steps: 262144
    learning_rate: 0.00047859156620688736
    ep_rew_mean: 73.2549
    ep_len_mean: 273.0
    success_rate: 0.0
  - steps: 278528
    learning_rate: 0.0004772535467054695
    ep_rew_mean: 195.821
    ep_len_mean: 358.58
    success_rate: 0.0
  - steps: 294912
    learning_rate: 0.0004759155272040516
    ep_rew_mean: 282.3047
    ep_len_mean: 345.78
    success_rate: 0.0
  - steps: 311296
    learning_rate: 0.00047457750770263374
    ep_rew_mean: 449.7136
    ep_len_mean: 356.0
    success_rate: 0.0
  - steps: 327680
    learning_rate: 0.0004732394590973854
    ep_rew_mean: 536.448
    ep_len_mean: 365.06
    success_rate: 0.0
  - steps: 344064
    learning_rate: 0.00047190143959596753
    ep_rew_mean: 669.7275
    ep_len_mean: 365.17
    success_rate: 0.0
  - steps: 360448
    learning_rate: 0.00047056342009454966
    ep_rew_mean: 750.0882
    ep_len_mean: 375.0
    success_rate: 0.0
  - steps: 376832
    learning_rate: 0.0004692254005931318
    ep_rew_mean: 810.7172
    ep_len_mean: 375.0
    success_rate: 0.0
  - steps: 393216
    learning_rate: 0.00046788735198788345
    ep_rew_mean: 876.5066
    ep_len_mean: 375.0
    success_rate: 0.0
  - steps: 409600
    learning_rate: 0.0004665493324864656
    ep_rew_mean: 901.373
    ep_len_mean: 371.43
    success_rate: 0.0435
  - steps: 425984
    learning_rate: 0.0004652113129850477
    ep_rew_mean: 903.6895
    ep_len_mean: 373.21
    success_rate: 0.0
  - steps: 442368
    learning_rate: 0.0004638732934836298
    ep_rew_mean: 981.6196
    ep_len_mean: 375.0
    success_rate: 0.0645
  - steps: 458752
    learning_rate: 0.0004625352448783815
    ep_rew_mean: 998.1257
    ep_len_mean: 375.0
    success_rate: 0.0769
  - steps: 475136
    learning_rate: 0.0004611972253769636
    ep_rew_mean: 1037.9198
    ep_len_mean: 375.0
    success_rate: 0.2586
  - steps: 491520
    learning_rate: 0.00045985920587554574
    ep_rew_mean: 1086.3152
    ep_len_mean: 370.57
    success_rate: 0.3704
  - steps: 507904
    learning_rate: 0.00045852118637412786
    ep_rew_mean: 1076.5048
    ep_len_mean: 367.18
    success_rate: 0.52
  criterion_met_at_steps: 507904
  criterion_eval_seconds: 0.71
  train_seconds_without_eval: 5.55
  criterion_history:
  - success:
      nominal: 1.0
      wind2_mass20: 1.0
    passed: true
    train_seconds: 5.53
    timesteps: 507904
