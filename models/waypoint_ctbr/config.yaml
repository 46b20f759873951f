timesteps: 10000000
num_envs: 256
checkpoint_every: 500000
env:
  task: hover
  domain_randomization:
    mass: 0.4
    k2: 0.4
    inertia: 0.1
    k1: 0.1
    arm_length: 0.05
  wind_speed:
  - 0.0
  - 12.0
  gust_std: 0.4
  reward:
    alive: 2.0
    rate: 0.05
  control_hz: 20
  substeps: 25
  max_episode_steps: 200
  action_mode: ctbr
  heading_gain: 1.0
  rate_integral_gain:
  - 25.0
  - 25.0
  - 6.25
  setpoint_delay:
  - 0
  - 18
  init_pos_range: 2.0
  init_tilt_deg: 60.0
  init_vel_range: 2.0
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
  lr_final: 1.0e-05
  gamma: 0.95
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  max_grad_norm: 0.5
policy:
  net_arch:
  - 128
  - 128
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
target_clip: 1.0
hover_inputs: true
name: waypoint_ctbr
run:
  args:
    task: waypoint_ctbr
    timesteps: null
    seed: 0
    num_envs: null
    out: /tmp/h/runs/wc_0
    torch_threads: null
    env_threads: null
    checkpoint_every: null
    stop_on_criterion: false
    progress_bar: false
    tensorboard: true
    verbose: 1
    overrides: {}
    init: null
    trust_pickle: false
    resume: null
    trainer: fast
  trainer: fast
  learner: native
  env_steps: 10010624
  wall_seconds: 273.42
  env_steps_per_second: 36612.3
  rollout_seconds: 38.11
  update_seconds: 180.19
  history:
  - steps: 16384
    learning_rate: 0.0004991971654817462
    ep_rew_mean: -23.1783
    ep_len_mean: 22.38
    success_rate: 0.0
  - steps: 32768
    learning_rate: 0.0004983943654224277
    ep_rew_mean: -26.2393
    ep_len_mean: 25.31
    success_rate: 0.0
  - steps: 49152
    learning_rate: 0.0004975915653631091
    ep_rew_mean: -24.8729
    ep_len_mean: 25.6
    success_rate: 0.0
  - steps: 65536
    learning_rate: 0.0004967887070961297
    ep_rew_mean: -24.5369
    ep_len_mean: 25.72
    success_rate: 0.0
  - steps: 81920
    learning_rate: 0.0004959859070368111
    ep_rew_mean: -24.1381
    ep_len_mean: 25.35
    success_rate: 0.0
  - steps: 98304
    learning_rate: 0.0004951831069774926
    ep_rew_mean: -25.0034
    ep_len_mean: 25.54
    success_rate: 0.0
  - steps: 114688
    learning_rate: 0.000494380306918174
    ep_rew_mean: -25.4969
    ep_len_mean: 24.98
    success_rate: 0.0
  - steps: 131072
    learning_rate: 0.0004935774486511946
    ep_rew_mean: -25.3946
    ep_len_mean: 25.73
    success_rate: 0.0
  - steps: 147456
    learning_rate: 0.000492774648591876
    ep_rew_mean: -24.5247
    ep_len_mean: 25.41
    success_rate: 0.0
  - steps: 163840
    learning_rate: 0.0004919718485325575
    ep_rew_mean: -24.8108
    ep_len_mean: 26.34
    success_rate: 0.0
  - steps: 180224
    learning_rate: 0.0004911690484732389
    ep_rew_mean: -24.2505
    ep_len_mean: 26.48
    success_rate: 0.0
  - steps: 196608
    learning_rate: 0.0004903661902062595
    ep_rew_mean: -24.6462
    ep_len_mean: 26.02
    success_rate: 0.0
  - steps: 212992
    learning_rate: 0.000489563390146941
    ep_rew_mean: -24.6367
    ep_len_mean: 25.51
    success_rate: 0.0
  - steps: 229376
    learning_rate: 0.0004887605900876224
    ep_rew_mean: -24.6414
    ep_len_mean: 26.74
    success_rate: 0.0
  - steps: 245760
    learning_rate: 0.0004879577609244734
    ep_rew_mean: -25.0981
    ep_len_mean: 26.38
    success_rate: 0.0
  - steps: 262144
    learning_rate: 0.0004871549317613244
    ep_rew_mean: -23.7737
    ep_len_mean: 25.77
    success_rate: 0.0
  - steps: 278528
    learning_rate: 0.00048635213170200586
    ep_rew_mean: -23.7445
    ep_len_mean: 26.11
    success_rate: 0.0
  - steps: 294912
    learning_rate: 0.00048554930253885686
    ep_rew_mean: -24.535
    ep_len_mean: 26.45
    success_rate: 0.0
  - steps: 311296
    learning_rate: 0.0004847465024795383
    ep_rew_mean: -22.9828
    ep_len_mean: 26.04
    success_rate: 0.0
  - steps: 327680
    learning_rate: 0.0004839436733163893
    ep_rew_mean: -23.5383
    ep_len_mean: 26.32
    success_rate: 0.0
  - steps: 344064
    learning_rate: 0.0004831408732570708
    ep_rew_mean: -23.0989
    ep_len_mean: 27.08
    success_rate: 0.0
  - steps: 360448
    learning_rate: 0.0004823380440939218
    ep_rew_mean: -22.6029
    ep_len_mean: 27.06
    success_rate: 0.0
  - steps: 376832
    learning_rate: 0.00048153524403460324
    ep_rew_mean: -24.8476
    ep_len_mean: 28.38
    success_rate: 0.0
  - steps: 393216
    learning_rate: 0.00048073241487145424
    ep_rew_mean: -23.9457
    ep_len_mean: 27.89
    success_rate: 0.0
  - steps: 409600
    learning_rate: 0.00047992958570830524
    ep_rew_mean: -23.8591
    ep_len_mean: 28.94
    success_rate: 0.0
  - steps: 425984
    learning_rate: 0.0004791267856489867
    ep_rew_mean: -24.1002
    ep_len_mean: 29.32
    success_rate: 0.0
  - steps: 442368
    learning_rate: 0.0004783239564858377
    ep_rew_mean: -23.3323
    ep_len_mean: 28.35
    success_rate: 0.0
  - steps: 458752
    learning_rate: 0.00047752115642651916
    ep_rew_mean: -22.5606
    ep_len_mean: 28.96
    success_rate: 0.0
  - steps: 475136
    learning_rate: 0.00047671832726337016
    ep_rew_mean: -23.3774
    ep_len_mean: 29.41
    success_rate: 0.0
  - steps: 491520
    learning_rate: 0.0004759155272040516
    ep_rew_mean: -24.8751
    ep_len_mean: 30.87
    success_rate: 0.0
  - steps: 507904
    learning_rate: 0.0004751126980409026
    ep_rew_mean: -22.686
    ep_len_mean: 30.93
    success_rate: 0.0
  - steps: 524288
    learning_rate: 0.00047430989798158407
    ep_rew_mean: -24.303
    ep_len_mean: 30.85
    success_rate: 0.0
  - steps: 540672
    learning_rate: 0.0004735070688184351
    ep_rew_mean: -23.205
    ep_len_mean: 32.02
    success_rate: 0.0
  - steps: 557056
    learning_rate: 0.00047270426875911653
    ep_rew_mean: -21.968
    ep_len_mean: 30.71
    success_rate: 0.0
  - steps: 573440
    learning_rate: 0.00047190143959596753
    ep_rew_mean: -20.8425
    ep_len_mean: 32.43
    success_rate: 0.0
  - steps: 589824
    learning_rate: 0.00047109861043281853
    ep_rew_mean: -22.8485
    ep_len_mean: 32.24
    success_rate: 0.0
  - steps: 606208
    learning_rate: 0.0004702958103735
    ep_rew_mean: -18.9905
    ep_len_mean: 32.59
    success_rate: 0.0
  - steps: 622592
    learning_rate: 0.000469492981210351
    ep_rew_mean: -21.1429
    ep_len_mean: 31.43
    success_rate: 0.0
  - steps: 638976
    learning_rate: 0.00046869018115103245
    ep_rew_mean: -21.7468
    ep_len_mean: 34.26
    success_rate: 0.0
  - steps: 655360
    learning_rate: 0.00046788735198788345
    ep_rew_mean: -20.2487
    ep_len_mean: 35.33
    success_rate: 0.0
  - steps: 671744
    learning_rate: 0.0004670845519285649
    ep_rew_mean: -23.9236
    ep_len_mean: 35.94
    success_rate: 0.0
  - steps: 688128
    learning_rate: 0.0004662817227654159
    ep_rew_mean: -20.6814
    ep_len_mean: 37.27
    success_rate: 0.0
  - steps: 704512
    learning_rate: 0.00046547892270609736
    ep_rew_mean: -18.7773
    ep_len_mean: 37.35
    success_rate: 0.0
  - steps: 720896
    learning_rate: 0.00046467609354294837
    ep_rew_mean: -17.3299
    ep_len_mean: 39.87
    success_rate: 0.0
  - steps: 737280
    learning_rate: 0.0004638732934836298
    ep_rew_mean: -17.9519
    ep_len_mean: 40.61
    success_rate: 0.0
  - steps: 753664
    learning_rate: 0.0004630704643204808
    ep_rew_mean: -17.25
    ep_len_mean: 40.8
    success_rate: 0.0
  - steps: 770048
    learning_rate: 0.0004622676351573318
    ep_rew_mean: -15.4887
    ep_len_mean: 43.44
    success_rate: 0.0
  - steps: 786432
    learning_rate: 0.0004614648350980133
    ep_rew_mean: -17.0687
    ep_len_mean: 44.9
    success_rate: 0.0
  - steps: 802816
    learning_rate: 0.0004606620059348643
    ep_rew_mean: -18.1814
    ep_len_mean: 45.11
    success_rate: 0.0
  - steps: 819200
    learning_rate: 0.00045985920587554574
    ep_rew_mean: -11.8961
    ep_len_mean: 47.55
    success_rate: 0.0
  - steps: 835584
    learning_rate: 0.00045905637671239674
    ep_rew_mean: -10.2929
    ep_len_mean: 56.6
    success_rate: 0.0
  - steps: 851968
    learning_rate: 0.0004582535766530782
    ep_rew_mean: -7.2318
    ep_len_mean: 50.89
    success_rate: 0.0
  - steps: 868352
    learning_rate: 0.0004574507474899292
    ep_rew_mean: -0.8767
    ep_len_mean: 57.0
    success_rate: 0.0
  - steps: 884736
    learning_rate: 0.00045664794743061066
    ep_rew_mean: 2.6716
    ep_len_mean: 61.28
    success_rate: 0.0
  - steps: 901120
    learning_rate: 0.00045584511826746166
    ep_rew_mean: 11.4517
    ep_len_mean: 65.3
    success_rate: 0.0
  - steps: 917504
    learning_rate: 0.0004550423182081431
    ep_rew_mean: 13.7953
    ep_len_mean: 70.46
    success_rate: 0.0
  - steps: 933888
    learning_rate: 0.0004542394890449941
    ep_rew_mean: 17.5415
    ep_len_mean: 71.71
    success_rate: 0.0
  - steps: 950272
    learning_rate: 0.0004534366598818451
    ep_rew_mean: 31.251
    ep_len_mean: 78.19
    success_rate: 0.005
  - steps: 966656
    learning_rate: 0.0004526338598225266
    ep_rew_mean: 38.8233
    ep_len_mean: 82.67
    success_rate: 0.0
  - steps: 983040
    learning_rate: 0.0004518310306593776
    ep_rew_mean: 43.5602
    ep_len_mean: 83.94
    success_rate: 0.0
  - steps: 999424
    learning_rate: 0.00045102823060005903
    ep_rew_mean: 62.3379
    ep_len_mean: 94.31
    success_rate: 0.0054
  - steps: 1015808
    learning_rate: 0.00045022540143691003
    ep_rew_mean: 56.8074
    ep_len_mean: 89.24
    success_rate: 0.0058
  - steps: 1032192
    learning_rate: 0.0004494226013775915
    ep_rew_mean: 69.2112
    ep_len_mean: 95.76
    success_rate: 0.0123
  - steps: 1048576
    learning_rate: 0.0004486197722144425
    ep_rew_mean: 78.9903
    ep_len_mean: 100.32
    success_rate: 0.0127
  - steps: 1064960
    learning_rate: 0.00044781697215512395
    ep_rew_mean: 94.9148
    ep_len_mean: 110.74
    success_rate: 0.0238
  - steps: 1081344
    learning_rate: 0.00044701414299197495
    ep_rew_mean: 86.0387
    ep_len_mean: 99.07
    success_rate: 0.0265
  - steps: 1097728
    learning_rate: 0.00044621131382882595
    ep_rew_mean: 110.566
    ep_len_mean: 111.4
    success_rate: 0.0504
  - steps: 1114112
    learning_rate: 0.0004454085137695074
    ep_rew_mean: 143.375
    ep_len_mean: 129.96
    success_rate: 0.0902
  - steps: 1130496
    learning_rate: 0.0004446056846063584
    ep_rew_mean: 126.2393
    ep_len_mean: 121.16
    success_rate: 0.0859
  - steps: 1146880
    learning_rate: 0.00044380288454703987
    ep_rew_mean: 126.7866
    ep_len_mean: 117.71
    success_rate: 0.0923
  - steps: 1163264
    learning_rate: 0.00044300005538389087
    ep_rew_mean: 148.9536
    ep_len_mean: 126.84
    success_rate: 0.1885
  - steps: 1179648
    learning_rate: 0.0004421972553245723
    ep_rew_mean: 148.4141
    ep_len_mean: 133.97
    success_rate: 0.1008
  - steps: 1196032
    learning_rate: 0.0004413944261614233
    ep_rew_mean: 174.5118
    ep_len_mean: 139.16
    success_rate: 0.15
  - steps: 1212416
    learning_rate: 0.0004405916261021048
    ep_rew_mean: 150.9173
    ep_len_mean: 126.64
    success_rate: 0.186
  - steps: 1228800
    learning_rate: 0.0004397887969389558
    ep_rew_mean: 161.7931
    ep_len_mean: 133.6
    success_rate: 0.1967
  - steps: 1245184
    learning_rate: 0.00043898599687963724
    ep_rew_mean: 206.0111
    ep_len_mean: 150.63
    success_rate: 0.211
  - steps: 1261568
    learning_rate: 0.00043818316771648824
    ep_rew_mean: 216.2186
    ep_len_mean: 162.32
    success_rate: 0.3043
  - steps: 1277952
    learning_rate: 0.00043738033855333924
    ep_rew_mean: 196.739
    ep_len_mean: 152.67
    success_rate: 0.2696
  - steps: 1294336
    learning_rate: 0.0004365775384940207
    ep_rew_mean: 186.0316
    ep_len_mean: 143.87
    success_rate: 0.2913
  - steps: 1310720
    learning_rate: 0.0004357747093308717
    ep_rew_mean: 193.1023
    ep_len_mean: 149.7
    success_rate: 0.2903
  - steps: 1327104
    learning_rate: 0.00043497190927155316
    ep_rew_mean: 198.7389
    ep_len_mean: 151.46
    success_rate: 0.3393
  - steps: 1343488
    learning_rate: 0.00043416908010840416
    ep_rew_mean: 214.293
    ep_len_mean: 162.15
    success_rate: 0.3652
  - steps: 1359872
    learning_rate: 0.0004333662800490856
    ep_rew_mean: 195.0218
    ep_len_mean: 150.18
    success_rate: 0.3196
  - steps: 1376256
    learning_rate: 0.0004325634508859366
    ep_rew_mean: 235.4281
    ep_len_mean: 164.57
    success_rate: 0.427
  - steps: 1392640
    learning_rate: 0.0004317606508266181
    ep_rew_mean: 229.4092
    ep_len_mean: 160.57
    success_rate: 0.4483
  - steps: 1409024
    learning_rate: 0.0004309578216634691
    ep_rew_mean: 195.201
    ep_len_mean: 143.38
    success_rate: 0.4144
  - steps: 1425408
    learning_rate: 0.00043015502160415053
    ep_rew_mean: 251.9399
    ep_len_mean: 171.52
    success_rate: 0.5652
  - steps: 1441792
    learning_rate: 0.00042935219244100153
    ep_rew_mean: 235.4933
    ep_len_mean: 164.3
    success_rate: 0.5192
  - steps: 1458176
    learning_rate: 0.00042854936327785254
    ep_rew_mean: 219.1563
    ep_len_mean: 157.51
    success_rate: 0.53
  - steps: 1474560
    learning_rate: 0.000427746563218534
    ep_rew_mean: 235.1502
    ep_len_mean: 160.97
    success_rate: 0.5769
  - steps: 1490944
    learning_rate: 0.000426943734055385
    ep_rew_mean: 226.611
    ep_len_mean: 156.5
    success_rate: 0.5333
  - steps: 1507328
    learning_rate: 0.00042614093399606645
    ep_rew_mean: 236.5347
    ep_len_mean: 159.53
    success_rate: 0.5312
  - steps: 1523712
    learning_rate: 0.00042533810483291745
    ep_rew_mean: 221.8544
    ep_len_mean: 157.71
    success_rate: 0.5619
  - steps: 1540096
    learning_rate: 0.0004245353047735989
    ep_rew_mean: 242.7665
    ep_len_mean: 164.64
    success_rate: 0.598
  - steps: 1556480
    learning_rate: 0.0004237324756104499
    ep_rew_mean: 227.8993
    ep_len_mean: 157.19
    success_rate: 0.534
  - steps: 1572864
    learning_rate: 0.00042292967555113137
    ep_rew_mean: 237.192
    ep_len_mean: 161.73
    success_rate: 0.5347
  - steps: 1589248
    learning_rate: 0.00042212684638798237
    ep_rew_mean: 244.7621
    ep_len_mean: 169.4
    success_rate: 0.5978
  - steps: 1605632
    learning_rate: 0.0004213240463286638
    ep_rew_mean: 250.0137
    ep_len_mean: 167.98
    success_rate: 0.6765
  - steps: 1622016
    learning_rate: 0.0004205212171655148
    ep_rew_mean: 252.9252
    ep_len_mean: 168.7
    success_rate: 0.6633
  - steps: 1638400
    learning_rate: 0.00041971838800236583
    ep_rew_mean: 236.7792
    ep_len_mean: 161.96
    success_rate: 0.6289
  - steps: 1654784
    learning_rate: 0.0004189155879430473
    ep_rew_mean: 242.2981
    ep_len_mean: 165.01
    success_rate: 0.7184
  - steps: 1671168
    learning_rate: 0.0004181127587798983
    ep_rew_mean: 248.1349
    ep_len_mean: 168.51
    success_rate: 0.6869
  - steps: 1687552
    learning_rate: 0.00041730995872057974
    ep_rew_mean: 254.5615
    ep_len_mean: 171.44
    success_rate: 0.7204
  - steps: 1703936
    learning_rate: 0.00041650712955743074
    ep_rew_mean: 248.5295
    ep_len_mean: 165.43
    success_rate: 0.7033
  - steps: 1720320
    learning_rate: 0.0004157043294981122
    ep_rew_mean: 240.5135
    ep_len_mean: 163.68
    success_rate: 0.7069
  - steps: 1736704
    learning_rate: 0.0004149015003349632
    ep_rew_mean: 241.8014
    ep_len_mean: 161.79
    success_rate: 0.6703
  - steps: 1753088
    learning_rate: 0.00041409870027564466
    ep_rew_mean: 267.0506
    ep_len_mean: 171.08
    success_rate: 0.7083
  - steps: 1769472
    learning_rate: 0.00041329587111249566
    ep_rew_mean: 251.2736
    ep_len_mean: 168.07
    success_rate: 0.7182
  - steps: 1785856
    learning_rate: 0.00041249304194934666
    ep_rew_mean: 239.9737
    ep_len_mean: 159.56
    success_rate: 0.6923
  - steps: 1802240
    learning_rate: 0.0004116902418900281
    ep_rew_mean: 266.0744
    ep_len_mean: 173.7
    success_rate: 0.7126
  - steps: 1818624
    learning_rate: 0.0004108874127268791
    ep_rew_mean: 283.6537
    ep_len_mean: 182.84
    success_rate: 0.7905
  - steps: 1835008
    learning_rate: 0.0004100846126675606
    ep_rew_mean: 258.2915
    ep_len_mean: 169.05
    success_rate: 0.75
  - steps: 1851392
    learning_rate: 0.0004092817835044116
    ep_rew_mean: 254.8457
    ep_len_mean: 165.19
    success_rate: 0.7383
  - steps: 1867776
    learning_rate: 0.00040847898344509304
    ep_rew_mean: 261.5648
    ep_len_mean: 170.09
    success_rate: 0.7677
  - steps: 1884160
    learning_rate: 0.00040767615428194404
    ep_rew_mean: 261.5002
    ep_len_mean: 169.34
    success_rate: 0.7802
  - steps: 1900544
    learning_rate: 0.0004068733542226255
    ep_rew_mean: 252.0703
    ep_len_mean: 162.64
    success_rate: 0.75
  - steps: 1916928
    learning_rate: 0.0004060705250594765
    ep_rew_mean: 257.0371
    ep_len_mean: 167.66
    success_rate: 0.766
  - steps: 1933312
    learning_rate: 0.00040526772500015795
    ep_rew_mean: 283.8498
    ep_len_mean: 180.3
    success_rate: 0.8427
  - steps: 1949696
    learning_rate: 0.00040446489583700895
    ep_rew_mean: 284.7243
    ep_len_mean: 181.79
    success_rate: 0.8736
  - steps: 1966080
    learning_rate: 0.00040366206667385995
    ep_rew_mean: 269.2772
    ep_len_mean: 172.54
    success_rate: 0.7822
  - steps: 1982464
    learning_rate: 0.0004028592666145414
    ep_rew_mean: 287.1505
    ep_len_mean: 182.48
    success_rate: 0.8791
  - steps: 1998848
    learning_rate: 0.0004020564374513924
    ep_rew_mean: 277.905
    ep_len_mean: 178.42
    success_rate: 0.8148
  - steps: 2015232
    learning_rate: 0.00040125363739207387
    ep_rew_mean: 281.4975
    ep_len_mean: 178.55
    success_rate: 0.8469
  - steps: 2031616
    learning_rate: 0.00040045080822892487
    ep_rew_mean: 277.068
    ep_len_mean: 176.27
    success_rate: 0.8229
  - steps: 2048000
    learning_rate: 0.00039964800816960633
    ep_rew_mean: 292.1564
    ep_len_mean: 184.67
    success_rate: 0.8765
  - steps: 2064384
    learning_rate: 0.00039884517900645733
    ep_rew_mean: 268.6589
    ep_len_mean: 172.98
    success_rate: 0.8105
  - steps: 2080768
    learning_rate: 0.0003980423789471388
    ep_rew_mean: 275.8527
    ep_len_mean: 175.41
    success_rate: 0.8411
  - steps: 2097152
    learning_rate: 0.0003972395497839898
    ep_rew_mean: 263.2673
    ep_len_mean: 170.46
    success_rate: 0.8095
  - steps: 2113536
    learning_rate: 0.00039643674972467124
    ep_rew_mean: 286.0012
    ep_len_mean: 183.19
    success_rate: 0.8588
  - steps: 2129920
    learning_rate: 0.00039563392056152225
    ep_rew_mean: 276.091
    ep_len_mean: 174.0
    success_rate: 0.8091
  - steps: 2146304
    learning_rate: 0.00039483109139837325
    ep_rew_mean: 277.5012
    ep_len_mean: 175.41
    success_rate: 0.85
  - steps: 2162688
    learning_rate: 0.0003940282913390547
    ep_rew_mean: 284.8389
    ep_len_mean: 182.69
    success_rate: 0.8966
  - steps: 2179072
    learning_rate: 0.0003932254621759057
    ep_rew_mean: 291.7104
    ep_len_mean: 184.92
    success_rate: 0.8679
  - steps: 2195456
    learning_rate: 0.00039242266211658716
    ep_rew_mean: 254.8432
    ep_len_mean: 161.55
    success_rate: 0.7701
  - steps: 2211840
    learning_rate: 0.00039161983295343816
    ep_rew_mean: 276.3282
    ep_len_mean: 175.12
    success_rate: 0.8587
  - steps: 2228224
    learning_rate: 0.0003908170328941196
    ep_rew_mean: 289.7712
    ep_len_mean: 182.51
    success_rate: 0.8586
  - steps: 2244608
    learning_rate: 0.0003900142037309706
    ep_rew_mean: 256.4802
    ep_len_mean: 166.54
    success_rate: 0.7667
  - steps: 2260992
    learning_rate: 0.0003892114036716521
    ep_rew_mean: 292.6648
    ep_len_mean: 184.26
    success_rate: 0.8925
  - steps: 2277376
    learning_rate: 0.0003884085745085031
    ep_rew_mean: 265.162
    ep_len_mean: 170.79
    success_rate: 0.8235
  - steps: 2293760
    learning_rate: 0.00038760577444918454
    ep_rew_mean: 278.5305
    ep_len_mean: 177.33
    success_rate: 0.8409
  - steps: 2310144
    learning_rate: 0.00038680294528603554
    ep_rew_mean: 255.7972
    ep_len_mean: 165.86
    success_rate: 0.7629
  - steps: 2326528
    learning_rate: 0.00038600011612288654
    ep_rew_mean: 276.6833
    ep_len_mean: 180.59
    success_rate: 0.8132
  - steps: 2342912
    learning_rate: 0.000385197316063568
    ep_rew_mean: 289.5825
    ep_len_mean: 180.86
    success_rate: 0.8462
  - steps: 2359296
    learning_rate: 0.000384394486900419
    ep_rew_mean: 260.0447
    ep_len_mean: 168.07
    success_rate: 0.7576
  - steps: 2375680
    learning_rate: 0.00038359168684110045
    ep_rew_mean: 277.1573
    ep_len_mean: 176.72
    success_rate: 0.7865
  - steps: 2392064
    learning_rate: 0.00038278885767795146
    ep_rew_mean: 283.4852
    ep_len_mean: 176.16
    success_rate: 0.866
  - steps: 2408448
    learning_rate: 0.0003819860576186329
    ep_rew_mean: 275.7798
    ep_len_mean: 173.69
    success_rate: 0.8495
  - steps: 2424832
    learning_rate: 0.0003811832284554839
    ep_rew_mean: 281.2238
    ep_len_mean: 175.73
    success_rate: 0.8488
  - steps: 2441216
    learning_rate: 0.00038038042839616537
    ep_rew_mean: 302.5312
    ep_len_mean: 186.66
    success_rate: 0.8842
  - steps: 2457600
    learning_rate: 0.00037957759923301637
    ep_rew_mean: 286.8306
    ep_len_mean: 180.89
    success_rate: 0.8659
  - steps: 2473984
    learning_rate: 0.00037877477006986737
    ep_rew_mean: 284.1401
    ep_len_mean: 177.52
    success_rate: 0.8632
  - steps: 2490368
    learning_rate: 0.00037797197001054883
    ep_rew_mean: 291.7634
    ep_len_mean: 185.53
    success_rate: 0.8958
  - steps: 2506752
    learning_rate: 0.00037716914084739983
    ep_rew_mean: 289.601
    ep_len_mean: 184.19
    success_rate: 0.8961
  - steps: 2523136
    learning_rate: 0.0003763663407880813
    ep_rew_mean: 279.0492
    ep_len_mean: 174.02
    success_rate: 0.8438
  - steps: 2539520
    learning_rate: 0.0003755635116249323
    ep_rew_mean: 294.9117
    ep_len_mean: 182.22
    success_rate: 0.8776
  - steps: 2555904
    learning_rate: 0.00037476071156561375
    ep_rew_mean: 261.2124
    ep_len_mean: 164.83
    success_rate: 0.8025
  - steps: 2572288
    learning_rate: 0.00037395788240246475
    ep_rew_mean: 308.9371
    ep_len_mean: 191.49
    success_rate: 0.94
  - steps: 2588672
    learning_rate: 0.0003731550823431462
    ep_rew_mean: 279.1675
    ep_len_mean: 175.91
    success_rate: 0.8526
  - steps: 2605056
    learning_rate: 0.0003723522531799972
    ep_rew_mean: 294.2457
    ep_len_mean: 179.32
    success_rate: 0.8706
  - steps: 2621440
    learning_rate: 0.00037154945312067866
    ep_rew_mean: 305.1473
    ep_len_mean: 185.73
    success_rate: 0.9213
  - steps: 2637824
    learning_rate: 0.00037074662395752966
    ep_rew_mean: 310.8458
    ep_len_mean: 190.28
    success_rate: 0.9462
  - steps: 2654208
    learning_rate: 0.00036994379479438066
    ep_rew_mean: 278.3066
    ep_len_mean: 175.64
    success_rate: 0.8605
  - steps: 2670592
    learning_rate: 0.0003691409947350621
    ep_rew_mean: 297.5682
    ep_len_mean: 182.98
    success_rate: 0.9022
  - steps: 2686976
    learning_rate: 0.0003683381655719131
    ep_rew_mean: 287.1743
    ep_len_mean: 177.22
    success_rate: 0.8602
  - steps: 2703360
    learning_rate: 0.0003675353655125946
    ep_rew_mean: 296.7706
    ep_len_mean: 182.07
    success_rate: 0.8876
  - steps: 2719744
    learning_rate: 0.0003667325363494456
    ep_rew_mean: 278.6954
    ep_len_mean: 175.37
    success_rate: 0.8404
  - steps: 2736128
    learning_rate: 0.00036592973629012704
    ep_rew_mean: 282.0225
    ep_len_mean: 175.56
    success_rate: 0.8557
  - steps: 2752512
    learning_rate: 0.00036512690712697804
    ep_rew_mean: 283.6214
    ep_len_mean: 176.81
    success_rate: 0.8444
  - steps: 2768896
    learning_rate: 0.0003643241070676595
    ep_rew_mean: 290.9955
    ep_len_mean: 182.14
    success_rate: 0.8372
  - steps: 2785280
    learning_rate: 0.0003635212779045105
    ep_rew_mean: 262.2556
    ep_len_mean: 164.69
    success_rate: 0.7982
  - steps: 2801664
    learning_rate: 0.00036271847784519196
    ep_rew_mean: 291.7318
    ep_len_mean: 180.1
    success_rate: 0.8736
  - steps: 2818048
    learning_rate: 0.00036191564868204296
    ep_rew_mean: 305.8505
    ep_len_mean: 187.16
    success_rate: 0.9024
  - steps: 2834432
    learning_rate: 0.00036111281951889396
    ep_rew_mean: 269.4329
    ep_len_mean: 171.97
    success_rate: 0.8182
  - steps: 2850816
    learning_rate: 0.0003603100194595754
    ep_rew_mean: 265.1335
    ep_len_mean: 165.21
    success_rate: 0.802
  - steps: 2867200
    learning_rate: 0.0003595071902964264
    ep_rew_mean: 299.7409
    ep_len_mean: 185.09
    success_rate: 0.8953
  - steps: 2883584
    learning_rate: 0.0003587043902371079
    ep_rew_mean: 285.7492
    ep_len_mean: 178.21
    success_rate: 0.8764
  - steps: 2899968
    learning_rate: 0.0003579015610739589
    ep_rew_mean: 292.3495
    ep_len_mean: 181.82
    success_rate: 0.8776
  - steps: 2916352
    learning_rate: 0.00035709876101464033
    ep_rew_mean: 310.0282
    ep_len_mean: 191.38
    success_rate: 0.8889
  - steps: 2932736
    learning_rate: 0.00035629593185149133
    ep_rew_mean: 323.3862
    ep_len_mean: 195.18
    success_rate: 0.9459
  - steps: 2949120
    learning_rate: 0.0003554931317921728
    ep_rew_mean: 320.1563
    ep_len_mean: 194.54
    success_rate: 0.9485
  - steps: 2965504
    learning_rate: 0.0003546903026290238
    ep_rew_mean: 293.6063
    ep_len_mean: 180.59
    success_rate: 0.8636
  - steps: 2981888
    learning_rate: 0.0003538874734658748
    ep_rew_mean: 320.7431
    ep_len_mean: 193.47
    success_rate: 0.9605
  - steps: 2998272
    learning_rate: 0.00035308467340655625
    ep_rew_mean: 301.3922
    ep_len_mean: 182.83
    success_rate: 0.8932
  - steps: 3014656
    learning_rate: 0.00035228184424340725
    ep_rew_mean: 310.0894
    ep_len_mean: 188.24
    success_rate: 0.9222
  - steps: 3031040
    learning_rate: 0.0003514790441840887
    ep_rew_mean: 280.614
    ep_len_mean: 172.61
    success_rate: 0.8171
  - steps: 3047424
    learning_rate: 0.0003506762150209397
    ep_rew_mean: 312.3301
    ep_len_mean: 188.85
    success_rate: 0.9375
  - steps: 3063808
    learning_rate: 0.00034987341496162117
    ep_rew_mean: 305.4226
    ep_len_mean: 186.31
    success_rate: 0.8864
  - steps: 3080192
    learning_rate: 0.00034907058579847217
    ep_rew_mean: 281.6452
    ep_len_mean: 172.2
    success_rate: 0.8452
  - steps: 3096576
    learning_rate: 0.0003482677857391536
    ep_rew_mean: 292.6852
    ep_len_mean: 178.87
    success_rate: 0.8817
  - steps: 3112960
    learning_rate: 0.0003474649565760046
    ep_rew_mean: 310.0707
    ep_len_mean: 184.85
    success_rate: 0.8958
  - steps: 3129344
    learning_rate: 0.0003466621565166861
    ep_rew_mean: 268.3682
    ep_len_mean: 166.97
    success_rate: 0.814
  - steps: 3145728
    learning_rate: 0.0003458593273535371
    ep_rew_mean: 299.537
    ep_len_mean: 186.29
    success_rate: 0.8723
  - steps: 3162112
    learning_rate: 0.0003450564981903881
    ep_rew_mean: 303.9653
    ep_len_mean: 187.14
    success_rate: 0.9158
  - steps: 3178496
    learning_rate: 0.00034425369813106954
    ep_rew_mean: 311.1306
    ep_len_mean: 186.55
    success_rate: 0.9231
  - steps: 3194880
    learning_rate: 0.00034345086896792054
    ep_rew_mean: 309.4989
    ep_len_mean: 186.97
    success_rate: 0.9263
  - steps: 3211264
    learning_rate: 0.000342648068908602
    ep_rew_mean: 303.8991
    ep_len_mean: 184.41
    success_rate: 0.9121
  - steps: 3227648
    learning_rate: 0.000341845239745453
    ep_rew_mean: 304.0699
    ep_len_mean: 187.08
    success_rate: 0.9277
  - steps: 3244032
    learning_rate: 0.00034104243968613446
    ep_rew_mean: 305.7502
    ep_len_mean: 185.64
    success_rate: 0.908
  - steps: 3260416
    learning_rate: 0.00034023961052298546
    ep_rew_mean: 312.2093
    ep_len_mean: 190.59
    success_rate: 0.8913
  - steps: 3276800
    learning_rate: 0.0003394368104636669
    ep_rew_mean: 309.8385
    ep_len_mean: 188.86
    success_rate: 0.9103
  - steps: 3293184
    learning_rate: 0.0003386339813005179
    ep_rew_mean: 302.4907
    ep_len_mean: 183.82
    success_rate: 0.875
  - steps: 3309568
    learning_rate: 0.0003378311812411994
    ep_rew_mean: 301.6204
    ep_len_mean: 184.4
    success_rate: 0.91
  - steps: 3325952
    learning_rate: 0.0003370283520780504
    ep_rew_mean: 284.7164
    ep_len_mean: 174.13
    success_rate: 0.8415
  - steps: 3342336
    learning_rate: 0.0003362255229149014
    ep_rew_mean: 313.0143
    ep_len_mean: 187.38
    success_rate: 0.9176
  - steps: 3358720
    learning_rate: 0.00033542272285558283
    ep_rew_mean: 302.2688
    ep_len_mean: 183.3
    success_rate: 0.8932
  - steps: 3375104
    learning_rate: 0.00033461989369243383
    ep_rew_mean: 291.59
    ep_len_mean: 177.99
    success_rate: 0.875
  - steps: 3391488
    learning_rate: 0.0003338170936331153
    ep_rew_mean: 305.8739
    ep_len_mean: 183.83
    success_rate: 0.8977
  - steps: 3407872
    learning_rate: 0.0003330142644699663
    ep_rew_mean: 313.8317
    ep_len_mean: 192.94
    success_rate: 0.9375
  - steps: 3424256
    learning_rate: 0.00033221146441064775
    ep_rew_mean: 296.1316
    ep_len_mean: 179.27
    success_rate: 0.869
  - steps: 3440640
    learning_rate: 0.00033140863524749875
    ep_rew_mean: 312.7917
    ep_len_mean: 189.67
    success_rate: 0.9176
  - steps: 3457024
    learning_rate: 0.0003306058351881802
    ep_rew_mean: 309.4408
    ep_len_mean: 188.15
    success_rate: 0.914
  - steps: 3473408
    learning_rate: 0.0003298030060250312
    ep_rew_mean: 303.2775
    ep_len_mean: 181.72
    success_rate: 0.8851
  - steps: 3489792
    learning_rate: 0.00032900020596571267
    ep_rew_mean: 300.0915
    ep_len_mean: 183.65
    success_rate: 0.8837
  - steps: 3506176
    learning_rate: 0.00032819737680256367
    ep_rew_mean: 313.1362
    ep_len_mean: 191.6
    success_rate: 0.8795
  - steps: 3522560
    learning_rate: 0.00032739454763941467
    ep_rew_mean: 302.1691
    ep_len_mean: 183.97
    success_rate: 0.8776
  - steps: 3538944
    learning_rate: 0.0003265917475800961
    ep_rew_mean: 314.0893
    ep_len_mean: 189.45
    success_rate: 0.9176
  - steps: 3555328
    learning_rate: 0.0003257889184169471
    ep_rew_mean: 309.9562
    ep_len_mean: 187.01
    success_rate: 0.9024
  - steps: 3571712
    learning_rate: 0.0003249861183576286
    ep_rew_mean: 302.933
    ep_len_mean: 186.47
    success_rate: 0.9043
  - steps: 3588096
    learning_rate: 0.0003241832891944796
    ep_rew_mean: 309.5372
    ep_len_mean: 186.22
    success_rate: 0.9231
  - steps: 3604480
    learning_rate: 0.00032338048913516104
    ep_rew_mean: 292.1564
    ep_len_mean: 176.86
    success_rate: 0.869
  - steps: 3620864
    learning_rate: 0.00032257765997201204
    ep_rew_mean: 329.5798
    ep_len_mean: 195.98
    success_rate: 0.967
  - steps: 3637248
    learning_rate: 0.0003217748599126935
    ep_rew_mean: 295.5464
    ep_len_mean: 178.74
    success_rate: 0.878
  - steps: 3653632
    learning_rate: 0.0003209720307495445
    ep_rew_mean: 297.3414
    ep_len_mean: 179.95
    success_rate: 0.8889
  - steps: 3670016
    learning_rate: 0.0003201692015863955
    ep_rew_mean: 314.7189
    ep_len_mean: 186.08
    success_rate: 0.9111
  - steps: 3686400
    learning_rate: 0.00031936640152707696
    ep_rew_mean: 290.9378
    ep_len_mean: 174.24
    success_rate: 0.8571
  - steps: 3702784
    learning_rate: 0.00031856357236392796
    ep_rew_mean: 320.7266
    ep_len_mean: 192.03
    success_rate: 0.9326
  - steps: 3719168
    learning_rate: 0.0003177607723046094
    ep_rew_mean: 319.5289
    ep_len_mean: 192.14
    success_rate: 0.9545
  - steps: 3735552
    learning_rate: 0.0003169579431414604
    ep_rew_mean: 294.9501
    ep_len_mean: 179.68
    success_rate: 0.8523
  - steps: 3751936
    learning_rate: 0.0003161551430821419
    ep_rew_mean: 295.2226
    ep_len_mean: 178.27
    success_rate: 0.8737
  - steps: 3768320
    learning_rate: 0.0003153523139189929
    ep_rew_mean: 313.8009
    ep_len_mean: 187.6
    success_rate: 0.9205
  - steps: 3784704
    learning_rate: 0.00031454951385967433
    ep_rew_mean: 297.8016
    ep_len_mean: 182.87
    success_rate: 0.8902
  - steps: 3801088
    learning_rate: 0.00031374668469652534
    ep_rew_mean: 307.3415
    ep_len_mean: 184.81
    success_rate: 0.8958
  - steps: 3817472
    learning_rate: 0.0003129438846372068
    ep_rew_mean: 302.5104
    ep_len_mean: 182.54
    success_rate: 0.8889
  - steps: 3833856
    learning_rate: 0.0003121410554740578
    ep_rew_mean: 295.8718
    ep_len_mean: 177.51
    success_rate: 0.8471
  - steps: 3850240
    learning_rate: 0.0003113382263109088
    ep_rew_mean: 305.4385
    ep_len_mean: 185.13
    success_rate: 0.8925
  - steps: 3866624
    learning_rate: 0.00031053542625159025
    ep_rew_mean: 302.8526
    ep_len_mean: 183.33
    success_rate: 0.9043
  - steps: 3883008
    learning_rate: 0.00030973259708844125
    ep_rew_mean: 300.49
    ep_len_mean: 181.53
    success_rate: 0.8961
  - steps: 3899392
    learning_rate: 0.0003089297970291227
    ep_rew_mean: 311.938
    ep_len_mean: 185.84
    success_rate: 0.9101
  - steps: 3915776
    learning_rate: 0.0003081269678659737
    ep_rew_mean: 303.0313
    ep_len_mean: 182.86
    success_rate: 0.8922
  - steps: 3932160
    learning_rate: 0.00030732416780665517
    ep_rew_mean: 306.0452
    ep_len_mean: 184.25
    success_rate: 0.8875
  - steps: 3948544
    learning_rate: 0.00030652133864350617
    ep_rew_mean: 305.8756
    ep_len_mean: 182.21
    success_rate: 0.8901
  - steps: 3964928
    learning_rate: 0.0003057185385841876
    ep_rew_mean: 329.0607
    ep_len_mean: 195.98
    success_rate: 0.978
  - steps: 3981312
    learning_rate: 0.00030491570942103863
    ep_rew_mean: 318.0757
    ep_len_mean: 189.18
    success_rate: 0.9375
  - steps: 3997696
    learning_rate: 0.0003041129093617201
    ep_rew_mean: 301.0958
    ep_len_mean: 182.19
    success_rate: 0.8557
  - steps: 4014080
    learning_rate: 0.0003033100801985711
    ep_rew_mean: 322.5119
    ep_len_mean: 191.45
    success_rate: 0.9412
  - steps: 4030464
    learning_rate: 0.0003025072510354221
    ep_rew_mean: 309.1725
    ep_len_mean: 185.76
    success_rate: 0.9186
  - steps: 4046848
    learning_rate: 0.00030170445097610354
    ep_rew_mean: 317.4799
    ep_len_mean: 191.2
    success_rate: 0.9125
  - steps: 4063232
    learning_rate: 0.00030090162181295455
    ep_rew_mean: 304.3453
    ep_len_mean: 183.93
    success_rate: 0.899
  - steps: 4079616
    learning_rate: 0.000300098821753636
    ep_rew_mean: 318.507
    ep_len_mean: 188.7
    success_rate: 0.9367
  - steps: 4096000
    learning_rate: 0.000299295992590487
    ep_rew_mean: 308.115
    ep_len_mean: 184.24
    success_rate: 0.9
  - steps: 4112384
    learning_rate: 0.00029849319253116846
    ep_rew_mean: 313.3214
    ep_len_mean: 187.61
    success_rate: 0.91
  - steps: 4128768
    learning_rate: 0.00029769036336801946
    ep_rew_mean: 312.8326
    ep_len_mean: 185.43
    success_rate: 0.908
  - steps: 4145152
    learning_rate: 0.0002968875633087009
    ep_rew_mean: 316.1366
    ep_len_mean: 188.83
    success_rate: 0.9351
  - steps: 4161536
    learning_rate: 0.0002960847341455519
    ep_rew_mean: 319.7383
    ep_len_mean: 189.53
    success_rate: 0.94
  - steps: 4177920
    learning_rate: 0.0002952819340862334
    ep_rew_mean: 304.1334
    ep_len_mean: 182.07
    success_rate: 0.8876
  - steps: 4194304
    learning_rate: 0.0002944791049230844
    ep_rew_mean: 314.6261
    ep_len_mean: 188.8
    success_rate: 0.8933
  - steps: 4210688
    learning_rate: 0.0002936762757599354
    ep_rew_mean: 325.7172
    ep_len_mean: 192.62
    success_rate: 0.9381
  - steps: 4227072
    learning_rate: 0.00029287347570061684
    ep_rew_mean: 304.0743
    ep_len_mean: 180.82
    success_rate: 0.8851
  - steps: 4243456
    learning_rate: 0.00029207064653746784
    ep_rew_mean: 316.1572
    ep_len_mean: 187.52
    success_rate: 0.9146
  - steps: 4259840
    learning_rate: 0.0002912678464781493
    ep_rew_mean: 319.5942
    ep_len_mean: 186.79
    success_rate: 0.9053
  - steps: 4276224
    learning_rate: 0.0002904650173150003
    ep_rew_mean: 312.0343
    ep_len_mean: 186.06
    success_rate: 0.8864
  - steps: 4292608
    learning_rate: 0.00028966221725568175
    ep_rew_mean: 321.616
    ep_len_mean: 193.18
    success_rate: 0.9481
  - steps: 4308992
    learning_rate: 0.00028885938809253275
    ep_rew_mean: 335.8074
    ep_len_mean: 196.0
    success_rate: 0.9647
  - steps: 4325376
    learning_rate: 0.0002880565880332142
    ep_rew_mean: 329.4183
    ep_len_mean: 192.02
    success_rate: 0.9579
  - steps: 4341760
    learning_rate: 0.0002872537588700652
    ep_rew_mean: 308.4187
    ep_len_mean: 183.9
    success_rate: 0.9114
  - steps: 4358144
    learning_rate: 0.0002864509297069162
    ep_rew_mean: 311.0849
    ep_len_mean: 186.5
    success_rate: 0.9
  - steps: 4374528
    learning_rate: 0.00028564812964759767
    ep_rew_mean: 297.4301
    ep_len_mean: 177.37
    success_rate: 0.8627
  - steps: 4390912
    learning_rate: 0.00028484530048444867
    ep_rew_mean: 295.5437
    ep_len_mean: 177.43
    success_rate: 0.8605
  - steps: 4407296
    learning_rate: 0.00028404250042513013
    ep_rew_mean: 322.8261
    ep_len_mean: 191.55
    success_rate: 0.9412
  - steps: 4423680
    learning_rate: 0.00028323967126198113
    ep_rew_mean: 321.1711
    ep_len_mean: 189.86
    success_rate: 0.9091
  - steps: 4440064
    learning_rate: 0.0002824368712026626
    ep_rew_mean: 313.0949
    ep_len_mean: 183.32
    success_rate: 0.8977
  - steps: 4456448
    learning_rate: 0.0002816340420395136
    ep_rew_mean: 316.2904
    ep_len_mean: 188.75
    success_rate: 0.9125
  - steps: 4472832
    learning_rate: 0.00028083124198019505
    ep_rew_mean: 306.01
    ep_len_mean: 181.77
    success_rate: 0.8776
  - steps: 4489216
    learning_rate: 0.00028002841281704605
    ep_rew_mean: 325.262
    ep_len_mean: 189.53
    success_rate: 0.9412
  - steps: 4505600
    learning_rate: 0.0002792256127577275
    ep_rew_mean: 326.8321
    ep_len_mean: 193.12
    success_rate: 0.9487
  - steps: 4521984
    learning_rate: 0.0002784227835945785
    ep_rew_mean: 294.3509
    ep_len_mean: 176.44
    success_rate: 0.8485
  - steps: 4538368
    learning_rate: 0.0002776199544314295
    ep_rew_mean: 312.6089
    ep_len_mean: 186.26
    success_rate: 0.9213
  - steps: 4554752
    learning_rate: 0.00027681715437211096
    ep_rew_mean: 323.5239
    ep_len_mean: 190.89
    success_rate: 0.925
  - steps: 4571136
    learning_rate: 0.00027601432520896196
    ep_rew_mean: 317.3602
    ep_len_mean: 186.76
    success_rate: 0.9255
  - steps: 4587520
    learning_rate: 0.0002752115251496434
    ep_rew_mean: 324.1952
    ep_len_mean: 192.13
    success_rate: 0.9111
  - steps: 4603904
    learning_rate: 0.0002744086959864944
    ep_rew_mean: 322.4074
    ep_len_mean: 190.86
    success_rate: 0.9359
  - steps: 4620288
    learning_rate: 0.0002736058959271759
    ep_rew_mean: 326.6699
    ep_len_mean: 190.36
    success_rate: 0.9222
  - steps: 4636672
    learning_rate: 0.0002728030667640269
    ep_rew_mean: 318.0912
    ep_len_mean: 188.08
    success_rate: 0.9355
  - steps: 4653056
    learning_rate: 0.00027200026670470834
    ep_rew_mean: 321.8392
    ep_len_mean: 188.53
    success_rate: 0.925
  - steps: 4669440
    learning_rate: 0.00027119743754155934
    ep_rew_mean: 331.3084
    ep_len_mean: 193.2
    success_rate: 0.962
  - steps: 4685824
    learning_rate: 0.0002703946374822408
    ep_rew_mean: 314.2533
    ep_len_mean: 187.21
    success_rate: 0.899
  - steps: 4702208
    learning_rate: 0.0002695918083190918
    ep_rew_mean: 302.9303
    ep_len_mean: 178.74
    success_rate: 0.881
  - steps: 4718592
    learning_rate: 0.0002687889791559428
    ep_rew_mean: 326.3245
    ep_len_mean: 190.59
    success_rate: 0.9333
  - steps: 4734976
    learning_rate: 0.00026798617909662426
    ep_rew_mean: 325.6346
    ep_len_mean: 191.73
    success_rate: 0.9252
  - steps: 4751360
    learning_rate: 0.00026718334993347526
    ep_rew_mean: 313.4147
    ep_len_mean: 186.32
    success_rate: 0.9231
  - steps: 4767744
    learning_rate: 0.0002663805498741567
    ep_rew_mean: 329.4394
    ep_len_mean: 192.95
    success_rate: 0.9091
  - steps: 4784128
    learning_rate: 0.0002655777207110077
    ep_rew_mean: 323.9985
    ep_len_mean: 191.15
    success_rate: 0.9286
  - steps: 4800512
    learning_rate: 0.00026477492065168917
    ep_rew_mean: 319.1432
    ep_len_mean: 187.31
    success_rate: 0.9176
  - steps: 4816896
    learning_rate: 0.00026397209148854017
    ep_rew_mean: 317.014
    ep_len_mean: 187.12
    success_rate: 0.8902
  - steps: 4833280
    learning_rate: 0.00026316929142922163
    ep_rew_mean: 330.3048
    ep_len_mean: 192.6
    success_rate: 0.9579
  - steps: 4849664
    learning_rate: 0.00026236646226607263
    ep_rew_mean: 307.3047
    ep_len_mean: 183.52
    success_rate: 0.907
  - steps: 4866048
    learning_rate: 0.0002615636622067541
    ep_rew_mean: 301.5351
    ep_len_mean: 178.24
    success_rate: 0.8659
  - steps: 4882432
    learning_rate: 0.0002607608330436051
    ep_rew_mean: 315.4242
    ep_len_mean: 189.02
    success_rate: 0.9271
  - steps: 4898816
    learning_rate: 0.0002599580038804561
    ep_rew_mean: 321.043
    ep_len_mean: 189.02
    success_rate: 0.9036
  - steps: 4915200
    learning_rate: 0.00025915520382113755
    ep_rew_mean: 302.4175
    ep_len_mean: 179.8
    success_rate: 0.8764
  - steps: 4931584
    learning_rate: 0.00025835237465798855
    ep_rew_mean: 330.6268
    ep_len_mean: 193.92
    success_rate: 0.9419
  - steps: 4947968
    learning_rate: 0.00025754957459867
    ep_rew_mean: 326.0735
    ep_len_mean: 191.97
    success_rate: 0.9545
  - steps: 4964352
    learning_rate: 0.000256746745435521
    ep_rew_mean: 324.5225
    ep_len_mean: 189.39
    success_rate: 0.9277
  - steps: 4980736
    learning_rate: 0.00025594394537620246
    ep_rew_mean: 330.6957
    ep_len_mean: 193.65
    success_rate: 0.9512
  - steps: 4997120
    learning_rate: 0.00025514111621305346
    ep_rew_mean: 318.4001
    ep_len_mean: 188.65
    success_rate: 0.9271
  - steps: 5013504
    learning_rate: 0.0002543383161537349
    ep_rew_mean: 339.1567
    ep_len_mean: 197.69
    success_rate: 0.9733
  - steps: 5029888
    learning_rate: 0.0002535354869905859
    ep_rew_mean: 316.4588
    ep_len_mean: 188.06
    success_rate: 0.8977
  - steps: 5046272
    learning_rate: 0.0002527326578274369
    ep_rew_mean: 324.6439
    ep_len_mean: 190.76
    success_rate: 0.9381
  - steps: 5062656
    learning_rate: 0.0002519298577681184
    ep_rew_mean: 311.0145
    ep_len_mean: 184.56
    success_rate: 0.8987
  - steps: 5079040
    learning_rate: 0.0002511270286049694
    ep_rew_mean: 305.433
    ep_len_mean: 181.29
    success_rate: 0.8452
  - steps: 5095424
    learning_rate: 0.00025032422854565084
    ep_rew_mean: 330.195
    ep_len_mean: 192.69
    success_rate: 0.9495
  - steps: 5111808
    learning_rate: 0.00024952139938250184
    ep_rew_mean: 329.2145
    ep_len_mean: 192.43
    success_rate: 0.9595
  - steps: 5128192
    learning_rate: 0.0002487185993231833
    ep_rew_mean: 315.6778
    ep_len_mean: 187.2
    success_rate: 0.9048
  - steps: 5144576
    learning_rate: 0.0002479157701600343
    ep_rew_mean: 330.4141
    ep_len_mean: 192.98
    success_rate: 0.9604
  - steps: 5160960
    learning_rate: 0.00024711297010071576
    ep_rew_mean: 325.1294
    ep_len_mean: 190.51
    success_rate: 0.9459
  - steps: 5177344
    learning_rate: 0.00024631014093756676
    ep_rew_mean: 332.6751
    ep_len_mean: 193.91
    success_rate: 0.9529
  - steps: 5193728
    learning_rate: 0.0002455073408782482
    ep_rew_mean: 326.733
    ep_len_mean: 192.51
    success_rate: 0.9381
  - steps: 5210112
    learning_rate: 0.0002447045117150992
    ep_rew_mean: 311.9881
    ep_len_mean: 185.95
    success_rate: 0.9054
  - steps: 5226496
    learning_rate: 0.00024390169710386544
    ep_rew_mean: 316.7834
    ep_len_mean: 185.66
    success_rate: 0.9111
  - steps: 5242880
    learning_rate: 0.00024309888249263167
    ep_rew_mean: 324.1852
    ep_len_mean: 190.58
    success_rate: 0.9278
  - steps: 5259264
    learning_rate: 0.0002422960678813979
    ep_rew_mean: 305.0936
    ep_len_mean: 184.69
    success_rate: 0.9
  - steps: 5275648
    learning_rate: 0.00024149325327016413
    ep_rew_mean: 326.4897
    ep_len_mean: 193.65
    success_rate: 0.9375
  - steps: 5292032
    learning_rate: 0.00024069043865893036
    ep_rew_mean: 305.9059
    ep_len_mean: 182.54
    success_rate: 0.8932
  - steps: 5308416
    learning_rate: 0.00023988760949578136
    ep_rew_mean: 307.4095
    ep_len_mean: 180.17
    success_rate: 0.8902
  - steps: 5324800
    learning_rate: 0.0002390847948845476
    ep_rew_mean: 309.1132
    ep_len_mean: 183.86
    success_rate: 0.8864
  - steps: 5341184
    learning_rate: 0.00023828198027331382
    ep_rew_mean: 333.7415
    ep_len_mean: 195.87
    success_rate: 0.9524
  - steps: 5357568
    learning_rate: 0.00023747916566208005
    ep_rew_mean: 327.7365
    ep_len_mean: 192.15
    success_rate: 0.931
  - steps: 5373952
    learning_rate: 0.00023667635105084628
    ep_rew_mean: 316.5001
    ep_len_mean: 186.17
    success_rate: 0.9101
  - steps: 5390336
    learning_rate: 0.0002358735364396125
    ep_rew_mean: 324.7475
    ep_len_mean: 190.99
    success_rate: 0.925
  - steps: 5406720
    learning_rate: 0.00023507072182837874
    ep_rew_mean: 313.448
    ep_len_mean: 184.8
    success_rate: 0.8925
  - steps: 5423104
    learning_rate: 0.00023426790721714497
    ep_rew_mean: 316.9348
    ep_len_mean: 186.21
    success_rate: 0.8778
  - steps: 5439488
    learning_rate: 0.0002334650926059112
    ep_rew_mean: 324.993
    ep_len_mean: 190.58
    success_rate: 0.9367
  - steps: 5455872
    learning_rate: 0.00023266227799467742
    ep_rew_mean: 339.0658
    ep_len_mean: 196.03
    success_rate: 0.9677
  - steps: 5472256
    learning_rate: 0.00023185944883152843
    ep_rew_mean: 323.9533
    ep_len_mean: 191.08
    success_rate: 0.9103
  - steps: 5488640
    learning_rate: 0.00023105663422029465
    ep_rew_mean: 328.2668
    ep_len_mean: 191.7
    success_rate: 0.9302
  - steps: 5505024
    learning_rate: 0.00023025381960906088
    ep_rew_mean: 303.0767
    ep_len_mean: 181.74
    success_rate: 0.8763
  - steps: 5521408
    learning_rate: 0.0002294510049978271
    ep_rew_mean: 302.4701
    ep_len_mean: 180.76
    success_rate: 0.878
  - steps: 5537792
    learning_rate: 0.00022864819038659334
    ep_rew_mean: 312.0861
    ep_len_mean: 184.42
    success_rate: 0.9032
  - steps: 5554176
    learning_rate: 0.00022784537577535957
    ep_rew_mean: 315.6172
    ep_len_mean: 184.29
    success_rate: 0.9
  - steps: 5570560
    learning_rate: 0.0002270425611641258
    ep_rew_mean: 320.1861
    ep_len_mean: 188.94
    success_rate: 0.8902
  - steps: 5586944
    learning_rate: 0.00022623974655289203
    ep_rew_mean: 317.4178
    ep_len_mean: 184.83
    success_rate: 0.9053
  - steps: 5603328
    learning_rate: 0.00022543693194165826
    ep_rew_mean: 316.3799
    ep_len_mean: 185.69
    success_rate: 0.9091
  - steps: 5619712
    learning_rate: 0.0002246341173304245
    ep_rew_mean: 326.1937
    ep_len_mean: 190.96
    success_rate: 0.9241
  - steps: 5636096
    learning_rate: 0.00022383130271919072
    ep_rew_mean: 328.1871
    ep_len_mean: 192.74
    success_rate: 0.9375
  - steps: 5652480
    learning_rate: 0.00022302847355604172
    ep_rew_mean: 331.2214
    ep_len_mean: 193.76
    success_rate: 0.9529
  - steps: 5668864
    learning_rate: 0.00022222565894480795
    ep_rew_mean: 316.3708
    ep_len_mean: 186.54
    success_rate: 0.925
  - steps: 5685248
    learning_rate: 0.00022142284433357418
    ep_rew_mean: 322.9253
    ep_len_mean: 191.96
    success_rate: 0.9451
  - steps: 5701632
    learning_rate: 0.0002206200297223404
    ep_rew_mean: 317.5167
    ep_len_mean: 185.19
    success_rate: 0.9059
  - steps: 5718016
    learning_rate: 0.00021981721511110663
    ep_rew_mean: 309.2792
    ep_len_mean: 181.64
    success_rate: 0.8966
  - steps: 5734400
    learning_rate: 0.00021901440049987286
    ep_rew_mean: 326.8874
    ep_len_mean: 192.0
    success_rate: 0.9451
  - steps: 5750784
    learning_rate: 0.0002182115858886391
    ep_rew_mean: 327.9836
    ep_len_mean: 190.99
    success_rate: 0.9375
  - steps: 5767168
    learning_rate: 0.00021740877127740532
    ep_rew_mean: 315.0926
    ep_len_mean: 186.33
    success_rate: 0.9111
  - steps: 5783552
    learning_rate: 0.00021660595666617155
    ep_rew_mean: 327.8446
    ep_len_mean: 192.16
    success_rate: 0.9545
  - steps: 5799936
    learning_rate: 0.00021580314205493778
    ep_rew_mean: 329.2615
    ep_len_mean: 191.2
    success_rate: 0.9367
  - steps: 5816320
    learning_rate: 0.00021500031289178878
    ep_rew_mean: 320.6606
    ep_len_mean: 187.99
    success_rate: 0.9213
  - steps: 5832704
    learning_rate: 0.000214197498280555
    ep_rew_mean: 329.5472
    ep_len_mean: 192.1
    success_rate: 0.9556
  - steps: 5849088
    learning_rate: 0.00021339468366932124
    ep_rew_mean: 330.0368
    ep_len_mean: 193.13
    success_rate: 0.9467
  - steps: 5865472
    learning_rate: 0.00021259186905808747
    ep_rew_mean: 320.5285
    ep_len_mean: 189.15
    success_rate: 0.9286
  - steps: 5881856
    learning_rate: 0.0002117890544468537
    ep_rew_mean: 323.2203
    ep_len_mean: 190.81
    success_rate: 0.9333
  - steps: 5898240
    learning_rate: 0.00021098623983561993
    ep_rew_mean: 334.4485
    ep_len_mean: 193.74
    success_rate: 0.9647
  - steps: 5914624
    learning_rate: 0.00021018342522438616
    ep_rew_mean: 309.6273
    ep_len_mean: 183.88
    success_rate: 0.8776
  - steps: 5931008
    learning_rate: 0.00020938061061315238
    ep_rew_mean: 334.5524
    ep_len_mean: 195.13
    success_rate: 0.9333
  - steps: 5947392
    learning_rate: 0.00020857779600191861
    ep_rew_mean: 319.7983
    ep_len_mean: 188.87
    success_rate: 0.9362
  - steps: 5963776
    learning_rate: 0.00020777498139068484
    ep_rew_mean: 324.542
    ep_len_mean: 189.59
    success_rate: 0.9059
  - steps: 5980160
    learning_rate: 0.00020697216677945107
    ep_rew_mean: 320.9466
    ep_len_mean: 187.02
    success_rate: 0.9167
  - steps: 5996544
    learning_rate: 0.00020616933761630207
    ep_rew_mean: 326.4389
    ep_len_mean: 189.03
    success_rate: 0.9278
  - steps: 6012928
    learning_rate: 0.0002053665230050683
    ep_rew_mean: 328.2191
    ep_len_mean: 191.16
    success_rate: 0.925
  - steps: 6029312
    learning_rate: 0.00020456370839383453
    ep_rew_mean: 322.23
    ep_len_mean: 189.26
    success_rate: 0.9419
  - steps: 6045696
    learning_rate: 0.00020376089378260076
    ep_rew_mean: 324.9972
    ep_len_mean: 190.42
    success_rate: 0.9457
  - steps: 6062080
    learning_rate: 0.000202958079171367
    ep_rew_mean: 333.8922
    ep_len_mean: 193.67
    success_rate: 0.9518
  - steps: 6078464
    learning_rate: 0.00020215526456013322
    ep_rew_mean: 331.8207
    ep_len_mean: 193.63
    success_rate: 0.9398
  - steps: 6094848
    learning_rate: 0.00020135244994889945
    ep_rew_mean: 315.9284
    ep_len_mean: 185.6
    success_rate: 0.9205
  - steps: 6111232
    learning_rate: 0.00020054963533766568
    ep_rew_mean: 328.7333
    ep_len_mean: 195.26
    success_rate: 0.963
  - steps: 6127616
    learning_rate: 0.0001997468207264319
    ep_rew_mean: 313.4922
    ep_len_mean: 186.03
    success_rate: 0.908
  - steps: 6144000
    learning_rate: 0.00019894400611519814
    ep_rew_mean: 317.12
    ep_len_mean: 186.31
    success_rate: 0.914
  - steps: 6160384
    learning_rate: 0.00019814117695204914
    ep_rew_mean: 330.8046
    ep_len_mean: 193.05
    success_rate: 0.9359
  - steps: 6176768
    learning_rate: 0.00019733836234081537
    ep_rew_mean: 314.1362
    ep_len_mean: 185.56
    success_rate: 0.9111
  - steps: 6193152
    learning_rate: 0.0001965355477295816
    ep_rew_mean: 325.6655
    ep_len_mean: 191.83
    success_rate: 0.9222
  - steps: 6209536
    learning_rate: 0.00019573273311834782
    ep_rew_mean: 327.9548
    ep_len_mean: 192.89
    success_rate: 0.962
  - steps: 6225920
    learning_rate: 0.00019492991850711405
    ep_rew_mean: 324.6539
    ep_len_mean: 189.84
    success_rate: 0.9205
  - steps: 6242304
    learning_rate: 0.00019412710389588028
    ep_rew_mean: 315.3178
    ep_len_mean: 184.27
    success_rate: 0.9167
  - steps: 6258688
    learning_rate: 0.0001933242892846465
    ep_rew_mean: 326.4012
    ep_len_mean: 192.94
    success_rate: 0.961
  - steps: 6275072
    learning_rate: 0.00019252147467341274
    ep_rew_mean: 324.6105
    ep_len_mean: 190.38
    success_rate: 0.9355
  - steps: 6291456
    learning_rate: 0.00019171866006217897
    ep_rew_mean: 330.0688
    ep_len_mean: 191.18
    success_rate: 0.9375
  - steps: 6307840
    learning_rate: 0.0001909158454509452
    ep_rew_mean: 331.0339
    ep_len_mean: 193.81
    success_rate: 0.9651
  - steps: 6324224
    learning_rate: 0.00019011303083971143
    ep_rew_mean: 324.2337
    ep_len_mean: 190.26
    success_rate: 0.9222
  - steps: 6340608
    learning_rate: 0.00018931020167656243
    ep_rew_mean: 330.8662
    ep_len_mean: 193.04
    success_rate: 0.96
  - steps: 6356992
    learning_rate: 0.00018850738706532866
    ep_rew_mean: 317.9333
    ep_len_mean: 187.4
    success_rate: 0.9293
  - steps: 6373376
    learning_rate: 0.0001877045724540949
    ep_rew_mean: 323.9381
    ep_len_mean: 190.51
    success_rate: 0.95
  - steps: 6389760
    learning_rate: 0.00018690175784286112
    ep_rew_mean: 302.4769
    ep_len_mean: 177.6
    success_rate: 0.8652
  - steps: 6406144
    learning_rate: 0.00018609894323162735
    ep_rew_mean: 307.9633
    ep_len_mean: 180.6
    success_rate: 0.8857
  - steps: 6422528
    learning_rate: 0.00018529612862039357
    ep_rew_mean: 319.4391
    ep_len_mean: 188.68
    success_rate: 0.9103
  - steps: 6438912
    learning_rate: 0.0001844933140091598
    ep_rew_mean: 318.9241
    ep_len_mean: 187.18
    success_rate: 0.9176
  - steps: 6455296
    learning_rate: 0.00018369049939792603
    ep_rew_mean: 330.1589
    ep_len_mean: 192.04
    success_rate: 0.9355
  - steps: 6471680
    learning_rate: 0.00018288768478669226
    ep_rew_mean: 322.0067
    ep_len_mean: 189.08
    success_rate: 0.9398
  - steps: 6488064
    learning_rate: 0.0001820848701754585
    ep_rew_mean: 325.255
    ep_len_mean: 190.93
    success_rate: 0.9375
  - steps: 6504448
    learning_rate: 0.0001812820410123095
    ep_rew_mean: 318.1087
    ep_len_mean: 187.27
    success_rate: 0.8842
  - steps: 6520832
    learning_rate: 0.00018047922640107572
    ep_rew_mean: 319.2961
    ep_len_mean: 186.89
    success_rate: 0.8902
  - steps: 6537216
    learning_rate: 0.00017967641178984195
    ep_rew_mean: 329.3514
    ep_len_mean: 191.18
    success_rate: 0.939
  - steps: 6553600
    learning_rate: 0.00017887359717860818
    ep_rew_mean: 329.3319
    ep_len_mean: 190.49
    success_rate: 0.9462
  - steps: 6569984
    learning_rate: 0.0001780707825673744
    ep_rew_mean: 329.4646
    ep_len_mean: 191.25
    success_rate: 0.9518
  - steps: 6586368
    learning_rate: 0.00017726796795614064
    ep_rew_mean: 332.8391
    ep_len_mean: 193.04
    success_rate: 0.9268
  - steps: 6602752
    learning_rate: 0.00017646515334490687
    ep_rew_mean: 325.5886
    ep_len_mean: 189.79
    success_rate: 0.9425
  - steps: 6619136
    learning_rate: 0.0001756623387336731
    ep_rew_mean: 324.1076
    ep_len_mean: 188.95
    success_rate: 0.9255
  - steps: 6635520
    learning_rate: 0.00017485952412243932
    ep_rew_mean: 325.9101
    ep_len_mean: 190.68
    success_rate: 0.9367
  - steps: 6651904
    learning_rate: 0.00017405670951120555
    ep_rew_mean: 307.3883
    ep_len_mean: 181.37
    success_rate: 0.8842
  - steps: 6668288
    learning_rate: 0.00017325389489997178
    ep_rew_mean: 329.6962
    ep_len_mean: 192.19
    success_rate: 0.9444
  - steps: 6684672
    learning_rate: 0.00017245106573682278
    ep_rew_mean: 328.7466
    ep_len_mean: 191.2
    success_rate: 0.9398
  - steps: 6701056
    learning_rate: 0.000171648251125589
    ep_rew_mean: 329.0105
    ep_len_mean: 193.27
    success_rate: 0.9359
  - steps: 6717440
    learning_rate: 0.00017084543651435524
    ep_rew_mean: 319.7748
    ep_len_mean: 187.02
    success_rate: 0.9167
  - steps: 6733824
    learning_rate: 0.00017004262190312147
    ep_rew_mean: 333.4833
    ep_len_mean: 193.4
    success_rate: 0.939
  - steps: 6750208
    learning_rate: 0.0001692398072918877
    ep_rew_mean: 342.4566
    ep_len_mean: 200.0
    success_rate: 0.9615
  - steps: 6766592
    learning_rate: 0.00016843699268065393
    ep_rew_mean: 339.4806
    ep_len_mean: 195.98
    success_rate: 0.9778
  - steps: 6782976
    learning_rate: 0.00016763417806942016
    ep_rew_mean: 322.7812
    ep_len_mean: 187.27
    success_rate: 0.9294
  - steps: 6799360
    learning_rate: 0.0001668313634581864
    ep_rew_mean: 330.9347
    ep_len_mean: 193.18
    success_rate: 0.9481
  - steps: 6815744
    learning_rate: 0.00016602854884695262
    ep_rew_mean: 330.9198
    ep_len_mean: 194.32
    success_rate: 0.9588
  - steps: 6832128
    learning_rate: 0.00016522573423571885
    ep_rew_mean: 318.9039
    ep_len_mean: 186.04
    success_rate: 0.9241
  - steps: 6848512
    learning_rate: 0.00016442290507256985
    ep_rew_mean: 339.3283
    ep_len_mean: 197.86
    success_rate: 0.9747
  - steps: 6864896
    learning_rate: 0.00016362009046133608
    ep_rew_mean: 342.4164
    ep_len_mean: 198.17
    success_rate: 0.9892
  - steps: 6881280
    learning_rate: 0.0001628172758501023
    ep_rew_mean: 327.4604
    ep_len_mean: 191.33
    success_rate: 0.9518
  - steps: 6897664
    learning_rate: 0.00016201446123886853
    ep_rew_mean: 322.1156
    ep_len_mean: 188.23
    success_rate: 0.9351
  - steps: 6914048
    learning_rate: 0.00016121164662763476
    ep_rew_mean: 318.0362
    ep_len_mean: 185.79
    success_rate: 0.91
  - steps: 6930432
    learning_rate: 0.000160408832016401
    ep_rew_mean: 327.4764
    ep_len_mean: 191.17
    success_rate: 0.9259
  - steps: 6946816
    learning_rate: 0.00015960601740516722
    ep_rew_mean: 329.1608
    ep_len_mean: 190.76
    success_rate: 0.9231
  - steps: 6963200
    learning_rate: 0.00015880320279393345
    ep_rew_mean: 327.3816
    ep_len_mean: 190.58
    success_rate: 0.9271
  - steps: 6979584
    learning_rate: 0.00015800038818269968
    ep_rew_mean: 334.7632
    ep_len_mean: 193.49
    success_rate: 0.9518
  - steps: 6995968
    learning_rate: 0.0001571975735714659
    ep_rew_mean: 343.7809
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 7012352
    learning_rate: 0.00015639475896023214
    ep_rew_mean: 336.0442
    ep_len_mean: 195.88
    success_rate: 0.9639
  - steps: 7028736
    learning_rate: 0.00015559192979708314
    ep_rew_mean: 318.6594
    ep_len_mean: 186.65
    success_rate: 0.9278
  - steps: 7045120
    learning_rate: 0.00015478911518584937
    ep_rew_mean: 323.2387
    ep_len_mean: 191.24
    success_rate: 0.9268
  - steps: 7061504
    learning_rate: 0.0001539863005746156
    ep_rew_mean: 324.8487
    ep_len_mean: 189.51
    success_rate: 0.9419
  - steps: 7077888
    learning_rate: 0.00015318348596338183
    ep_rew_mean: 317.6593
    ep_len_mean: 188.34
    success_rate: 0.9247
  - steps: 7094272
    learning_rate: 0.00015238067135214806
    ep_rew_mean: 335.1013
    ep_len_mean: 193.7
    success_rate: 0.954
  - steps: 7110656
    learning_rate: 0.00015157785674091429
    ep_rew_mean: 323.2571
    ep_len_mean: 189.66
    success_rate: 0.9286
  - steps: 7127040
    learning_rate: 0.00015077504212968051
    ep_rew_mean: 331.3831
    ep_len_mean: 192.56
    success_rate: 0.9462
  - steps: 7143424
    learning_rate: 0.00014997222751844674
    ep_rew_mean: 339.5931
    ep_len_mean: 194.2
    success_rate: 0.9674
  - steps: 7159808
    learning_rate: 0.00014916941290721297
    ep_rew_mean: 321.4001
    ep_len_mean: 185.99
    success_rate: 0.92
  - steps: 7176192
    learning_rate: 0.0001483665982959792
    ep_rew_mean: 322.6063
    ep_len_mean: 187.06
    success_rate: 0.9091
  - steps: 7192576
    learning_rate: 0.0001475637691328302
    ep_rew_mean: 335.6365
    ep_len_mean: 195.75
    success_rate: 0.9412
  - steps: 7208960
    learning_rate: 0.00014676095452159643
    ep_rew_mean: 320.3087
    ep_len_mean: 187.47
    success_rate: 0.9041
  - steps: 7225344
    learning_rate: 0.00014595813991036266
    ep_rew_mean: 334.5346
    ep_len_mean: 194.46
    success_rate: 0.9592
  - steps: 7241728
    learning_rate: 0.0001451553252991289
    ep_rew_mean: 331.149
    ep_len_mean: 193.48
    success_rate: 0.9639
  - steps: 7258112
    learning_rate: 0.00014435251068789512
    ep_rew_mean: 313.6896
    ep_len_mean: 184.05
    success_rate: 0.9091
  - steps: 7274496
    learning_rate: 0.00014354969607666135
    ep_rew_mean: 337.3735
    ep_len_mean: 194.65
    success_rate: 0.9694
  - steps: 7290880
    learning_rate: 0.00014274688146542758
    ep_rew_mean: 331.5974
    ep_len_mean: 191.45
    success_rate: 0.9512
  - steps: 7307264
    learning_rate: 0.0001419440668541938
    ep_rew_mean: 344.5695
    ep_len_mean: 197.62
    success_rate: 0.9863
  - steps: 7323648
    learning_rate: 0.00014114125224296004
    ep_rew_mean: 333.3964
    ep_len_mean: 194.23
    success_rate: 0.9362
  - steps: 7340032
    learning_rate: 0.00014033843763172626
    ep_rew_mean: 330.9129
    ep_len_mean: 191.02
    success_rate: 0.9405
  - steps: 7356416
    learning_rate: 0.0001395356230204925
    ep_rew_mean: 327.7195
    ep_len_mean: 191.26
    success_rate: 0.9506
  - steps: 7372800
    learning_rate: 0.0001387327938573435
    ep_rew_mean: 327.2821
    ep_len_mean: 189.94
    success_rate: 0.9326
  - steps: 7389184
    learning_rate: 0.00013792997924610972
    ep_rew_mean: 324.8796
    ep_len_mean: 188.08
    success_rate: 0.9222
  - steps: 7405568
    learning_rate: 0.00013712716463487595
    ep_rew_mean: 323.3394
    ep_len_mean: 189.01
    success_rate: 0.9277
  - steps: 7421952
    learning_rate: 0.00013632435002364218
    ep_rew_mean: 319.4645
    ep_len_mean: 188.79
    success_rate: 0.9012
  - steps: 7438336
    learning_rate: 0.0001355215354124084
    ep_rew_mean: 326.5551
    ep_len_mean: 188.39
    success_rate: 0.9362
  - steps: 7454720
    learning_rate: 0.00013471872080117464
    ep_rew_mean: 339.7198
    ep_len_mean: 195.6
    success_rate: 0.9529
  - steps: 7471104
    learning_rate: 0.00013391590618994087
    ep_rew_mean: 322.2889
    ep_len_mean: 186.99
    success_rate: 0.9167
  - steps: 7487488
    learning_rate: 0.0001331130915787071
    ep_rew_mean: 320.0694
    ep_len_mean: 186.81
    success_rate: 0.9149
  - steps: 7503872
    learning_rate: 0.00013231027696747333
    ep_rew_mean: 347.4788
    ep_len_mean: 200.0
    success_rate: 0.9881
  - steps: 7520256
    learning_rate: 0.00013150746235623956
    ep_rew_mean: 332.5103
    ep_len_mean: 192.53
    success_rate: 0.9583
  - steps: 7536640
    learning_rate: 0.00013070463319309056
    ep_rew_mean: 338.7953
    ep_len_mean: 198.04
    success_rate: 0.9892
  - steps: 7553024
    learning_rate: 0.0001299018185818568
    ep_rew_mean: 338.2709
    ep_len_mean: 193.49
    success_rate: 0.9647
  - steps: 7569408
    learning_rate: 0.00012909900397062302
    ep_rew_mean: 340.1246
    ep_len_mean: 197.48
    success_rate: 0.9726
  - steps: 7585792
    learning_rate: 0.00012829618935938925
    ep_rew_mean: 328.8931
    ep_len_mean: 191.29
    success_rate: 0.9417
  - steps: 7602176
    learning_rate: 0.00012749337474815547
    ep_rew_mean: 318.6313
    ep_len_mean: 186.34
    success_rate: 0.9125
  - steps: 7618560
    learning_rate: 0.0001266905601369217
    ep_rew_mean: 305.2894
    ep_len_mean: 179.04
    success_rate: 0.8571
  - steps: 7634944
    learning_rate: 0.00012588774552568793
    ep_rew_mean: 341.4198
    ep_len_mean: 198.3
    success_rate: 0.9802
  - steps: 7651328
    learning_rate: 0.00012508493091445416
    ep_rew_mean: 318.8782
    ep_len_mean: 187.0
    success_rate: 0.9136
  - steps: 7667712
    learning_rate: 0.0001242821163032204
    ep_rew_mean: 324.3572
    ep_len_mean: 188.6
    success_rate: 0.925
  - steps: 7684096
    learning_rate: 0.00012347930169198662
    ep_rew_mean: 339.6458
    ep_len_mean: 196.12
    success_rate: 0.9681
  - steps: 7700480
    learning_rate: 0.00012267648708075285
    ep_rew_mean: 328.9844
    ep_len_mean: 190.13
    success_rate: 0.9425
  - steps: 7716864
    learning_rate: 0.00012187366519356146
    ep_rew_mean: 321.7163
    ep_len_mean: 188.11
    success_rate: 0.9333
  - steps: 7733248
    learning_rate: 0.0001210708505823277
    ep_rew_mean: 332.1586
    ep_len_mean: 194.29
    success_rate: 0.9451
  - steps: 7749632
    learning_rate: 0.00012026802869513631
    ep_rew_mean: 322.0315
    ep_len_mean: 187.69
    success_rate: 0.9195
  - steps: 7766016
    learning_rate: 0.00011946521408390254
    ep_rew_mean: 332.4575
    ep_len_mean: 191.08
    success_rate: 0.9494
  - steps: 7782400
    learning_rate: 0.00011866239947266877
    ep_rew_mean: 326.9127
    ep_len_mean: 189.73
    success_rate: 0.9302
  - steps: 7798784
    learning_rate: 0.000117859584861435
    ep_rew_mean: 337.3771
    ep_len_mean: 196.04
    success_rate: 0.978
  - steps: 7815168
    learning_rate: 0.00011705677025020123
    ep_rew_mean: 332.428
    ep_len_mean: 191.07
    success_rate: 0.9518
  - steps: 7831552
    learning_rate: 0.00011625394836300984
    ep_rew_mean: 341.686
    ep_len_mean: 195.26
    success_rate: 0.9737
  - steps: 7847936
    learning_rate: 0.00011545113375177607
    ep_rew_mean: 335.3609
    ep_len_mean: 194.23
    success_rate: 0.9684
  - steps: 7864320
    learning_rate: 0.0001146483191405423
    ep_rew_mean: 321.1445
    ep_len_mean: 189.63
    success_rate: 0.9186
  - steps: 7880704
    learning_rate: 0.00011384550452930853
    ep_rew_mean: 320.6097
    ep_len_mean: 188.71
    success_rate: 0.925
  - steps: 7897088
    learning_rate: 0.00011304268991807476
    ep_rew_mean: 336.6303
    ep_len_mean: 194.47
    success_rate: 0.9674
  - steps: 7913472
    learning_rate: 0.00011223987530684099
    ep_rew_mean: 329.8707
    ep_len_mean: 191.65
    success_rate: 0.9551
  - steps: 7929856
    learning_rate: 0.0001114370534196496
    ep_rew_mean: 337.2854
    ep_len_mean: 195.25
    success_rate: 0.9577
  - steps: 7946240
    learning_rate: 0.00011063423880841583
    ep_rew_mean: 327.5129
    ep_len_mean: 190.61
    success_rate: 0.9167
  - steps: 7962624
    learning_rate: 0.00010983142419718206
    ep_rew_mean: 339.4817
    ep_len_mean: 197.82
    success_rate: 0.9643
  - steps: 7979008
    learning_rate: 0.00010902860958594829
    ep_rew_mean: 342.1266
    ep_len_mean: 197.63
    success_rate: 0.9737
  - steps: 7995392
    learning_rate: 0.00010822579497471452
    ep_rew_mean: 329.9848
    ep_len_mean: 193.04
    success_rate: 0.9596
  - steps: 8011776
    learning_rate: 0.00010742297308752313
    ep_rew_mean: 341.7295
    ep_len_mean: 197.55
    success_rate: 0.974
  - steps: 8028160
    learning_rate: 0.00010662015847628936
    ep_rew_mean: 341.2353
    ep_len_mean: 197.51
    success_rate: 0.9722
  - steps: 8044544
    learning_rate: 0.00010581734386505559
    ep_rew_mean: 338.3279
    ep_len_mean: 194.56
    success_rate: 0.9592
  - steps: 8060928
    learning_rate: 0.00010501452925382182
    ep_rew_mean: 328.1114
    ep_len_mean: 189.53
    success_rate: 0.9157
  - steps: 8077312
    learning_rate: 0.00010421171464258805
    ep_rew_mean: 327.41
    ep_len_mean: 190.42
    success_rate: 0.9481
  - steps: 8093696
    learning_rate: 0.00010340889275539666
    ep_rew_mean: 338.9994
    ep_len_mean: 194.54
    success_rate: 0.9588
  - steps: 8110080
    learning_rate: 0.0001026060781441629
    ep_rew_mean: 338.2413
    ep_len_mean: 195.42
    success_rate: 0.9367
  - steps: 8126464
    learning_rate: 0.00010180326353292912
    ep_rew_mean: 329.9431
    ep_len_mean: 190.64
    success_rate: 0.9487
  - steps: 8142848
    learning_rate: 0.00010100044892169535
    ep_rew_mean: 329.9473
    ep_len_mean: 190.42
    success_rate: 0.9239
  - steps: 8159232
    learning_rate: 0.00010019763431046158
    ep_rew_mean: 344.9699
    ep_len_mean: 197.82
    success_rate: 0.9878
  - steps: 8175616
    learning_rate: 9.93948124232702e-05
    ep_rew_mean: 333.5029
    ep_len_mean: 195.52
    success_rate: 0.9639
  - steps: 8192000
    learning_rate: 9.859199781203642e-05
    ep_rew_mean: 343.8516
    ep_len_mean: 197.71
    success_rate: 0.961
  - steps: 8208384
    learning_rate: 9.778918320080265e-05
    ep_rew_mean: 332.9446
    ep_len_mean: 190.41
    success_rate: 0.9355
  - steps: 8224768
    learning_rate: 9.698636858956888e-05
    ep_rew_mean: 316.3128
    ep_len_mean: 184.16
    success_rate: 0.9121
  - steps: 8241152
    learning_rate: 9.618355397833511e-05
    ep_rew_mean: 335.5171
    ep_len_mean: 194.78
    success_rate: 0.9118
  - steps: 8257536
    learning_rate: 9.538073936710134e-05
    ep_rew_mean: 323.6995
    ep_len_mean: 187.5
    success_rate: 0.9314
  - steps: 8273920
    learning_rate: 9.457791747990996e-05
    ep_rew_mean: 336.7199
    ep_len_mean: 194.08
    success_rate: 0.9545
  - steps: 8290304
    learning_rate: 9.377510286867619e-05
    ep_rew_mean: 316.8446
    ep_len_mean: 185.44
    success_rate: 0.9178
  - steps: 8306688
    learning_rate: 9.297228825744241e-05
    ep_rew_mean: 334.2551
    ep_len_mean: 192.82
    success_rate: 0.9596
  - steps: 8323072
    learning_rate: 9.216947364620864e-05
    ep_rew_mean: 341.7939
    ep_len_mean: 195.57
    success_rate: 0.9759
  - steps: 8339456
    learning_rate: 9.136665903497487e-05
    ep_rew_mean: 327.2206
    ep_len_mean: 190.26
    success_rate: 0.9324
  - steps: 8355840
    learning_rate: 9.056383714778349e-05
    ep_rew_mean: 335.4165
    ep_len_mean: 194.71
    success_rate: 0.9596
  - steps: 8372224
    learning_rate: 8.976102253654972e-05
    ep_rew_mean: 331.9893
    ep_len_mean: 193.59
    success_rate: 0.9512
  - steps: 8388608
    learning_rate: 8.895820792531595e-05
    ep_rew_mean: 325.8091
    ep_len_mean: 190.92
    success_rate: 0.9487
  - steps: 8404992
    learning_rate: 8.815539331408218e-05
    ep_rew_mean: 326.3419
    ep_len_mean: 189.09
    success_rate: 0.92
  - steps: 8421376
    learning_rate: 8.73525787028484e-05
    ep_rew_mean: 343.5338
    ep_len_mean: 197.68
    success_rate: 0.9747
  - steps: 8437760
    learning_rate: 8.654975681565702e-05
    ep_rew_mean: 350.6683
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 8454144
    learning_rate: 8.574694220442325e-05
    ep_rew_mean: 345.7963
    ep_len_mean: 200.0
    success_rate: 0.9688
  - steps: 8470528
    learning_rate: 8.494412759318948e-05
    ep_rew_mean: 331.029
    ep_len_mean: 191.52
    success_rate: 0.939
  - steps: 8486912
    learning_rate: 8.414131298195571e-05
    ep_rew_mean: 337.7397
    ep_len_mean: 195.01
    success_rate: 0.9595
  - steps: 8503296
    learning_rate: 8.333849837072194e-05
    ep_rew_mean: 345.7079
    ep_len_mean: 200.0
    success_rate: 0.9888
  - steps: 8519680
    learning_rate: 8.253567648353055e-05
    ep_rew_mean: 328.3164
    ep_len_mean: 191.71
    success_rate: 0.9438
  - steps: 8536064
    learning_rate: 8.173286187229678e-05
    ep_rew_mean: 344.0772
    ep_len_mean: 197.47
    success_rate: 0.974
  - steps: 8552448
    learning_rate: 8.093004726106301e-05
    ep_rew_mean: 343.6402
    ep_len_mean: 197.73
    success_rate: 0.987
  - steps: 8568832
    learning_rate: 8.012723264982924e-05
    ep_rew_mean: 325.6431
    ep_len_mean: 188.28
    success_rate: 0.9278
  - steps: 8585216
    learning_rate: 7.932441803859547e-05
    ep_rew_mean: 345.2212
    ep_len_mean: 197.73
    success_rate: 0.962
  - steps: 8601600
    learning_rate: 7.85216034273617e-05
    ep_rew_mean: 337.02
    ep_len_mean: 195.2
    success_rate: 0.9737
  - steps: 8617984
    learning_rate: 7.771878154017031e-05
    ep_rew_mean: 332.6533
    ep_len_mean: 194.16
    success_rate: 0.9468
  - steps: 8634368
    learning_rate: 7.691596692893654e-05
    ep_rew_mean: 340.694
    ep_len_mean: 195.74
    success_rate: 0.9535
  - steps: 8650752
    learning_rate: 7.611315231770277e-05
    ep_rew_mean: 328.3337
    ep_len_mean: 191.8
    success_rate: 0.913
  - steps: 8667136
    learning_rate: 7.5310337706469e-05
    ep_rew_mean: 345.684
    ep_len_mean: 198.28
    success_rate: 0.9896
  - steps: 8683520
    learning_rate: 7.450752309523523e-05
    ep_rew_mean: 316.2573
    ep_len_mean: 186.34
    success_rate: 0.9
  - steps: 8699904
    learning_rate: 7.370470120804384e-05
    ep_rew_mean: 339.9016
    ep_len_mean: 194.67
    success_rate: 0.9583
  - steps: 8716288
    learning_rate: 7.290188659681007e-05
    ep_rew_mean: 338.5462
    ep_len_mean: 196.08
    success_rate: 0.9792
  - steps: 8732672
    learning_rate: 7.20990719855763e-05
    ep_rew_mean: 337.8058
    ep_len_mean: 195.85
    success_rate: 0.9762
  - steps: 8749056
    learning_rate: 7.129625737434253e-05
    ep_rew_mean: 345.4481
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 8765440
    learning_rate: 7.049344276310876e-05
    ep_rew_mean: 335.7708
    ep_len_mean: 194.22
    success_rate: 0.9674
  - steps: 8781824
    learning_rate: 6.969062087591738e-05
    ep_rew_mean: 327.2402
    ep_len_mean: 191.37
    success_rate: 0.9419
  - steps: 8798208
    learning_rate: 6.88878062646836e-05
    ep_rew_mean: 318.8854
    ep_len_mean: 187.18
    success_rate: 0.9167
  - steps: 8814592
    learning_rate: 6.808499165344983e-05
    ep_rew_mean: 337.1111
    ep_len_mean: 196.27
    success_rate: 0.9565
  - steps: 8830976
    learning_rate: 6.728217704221606e-05
    ep_rew_mean: 335.757
    ep_len_mean: 193.59
    success_rate: 0.939
  - steps: 8847360
    learning_rate: 6.647936243098229e-05
    ep_rew_mean: 342.4753
    ep_len_mean: 197.56
    success_rate: 0.9867
  - steps: 8863744
    learning_rate: 6.56765405437909e-05
    ep_rew_mean: 346.5958
    ep_len_mean: 197.94
    success_rate: 0.9659
  - steps: 8880128
    learning_rate: 6.487372593255714e-05
    ep_rew_mean: 342.0019
    ep_len_mean: 197.77
    success_rate: 0.9643
  - steps: 8896512
    learning_rate: 6.407091132132336e-05
    ep_rew_mean: 332.4607
    ep_len_mean: 192.77
    success_rate: 0.96
  - steps: 8912896
    learning_rate: 6.32680967100896e-05
    ep_rew_mean: 341.2718
    ep_len_mean: 197.9
    success_rate: 0.9655
  - steps: 8929280
    learning_rate: 6.246528209885582e-05
    ep_rew_mean: 343.7328
    ep_len_mean: 200.0
    success_rate: 0.9886
  - steps: 8945664
    learning_rate: 6.166246748762205e-05
    ep_rew_mean: 327.8702
    ep_len_mean: 188.78
    success_rate: 0.939
  - steps: 8962048
    learning_rate: 6.0859649238409474e-05
    ep_rew_mean: 341.8627
    ep_len_mean: 195.19
    success_rate: 0.961
  - steps: 8978432
    learning_rate: 6.0056830989196897e-05
    ep_rew_mean: 342.6602
    ep_len_mean: 196.25
    success_rate: 0.9565
  - steps: 8994816
    learning_rate: 5.9254016377963126e-05
    ep_rew_mean: 320.0717
    ep_len_mean: 187.27
    success_rate: 0.907
  - steps: 9011200
    learning_rate: 5.8451201766729355e-05
    ep_rew_mean: 336.2266
    ep_len_mean: 195.51
    success_rate: 0.9367
  - steps: 9027584
    learning_rate: 5.764838351751678e-05
    ep_rew_mean: 333.4568
    ep_len_mean: 193.97
    success_rate: 0.9451
  - steps: 9043968
    learning_rate: 5.6845568906283006e-05
    ep_rew_mean: 328.1815
    ep_len_mean: 189.72
    success_rate: 0.931
  - steps: 9060352
    learning_rate: 5.604275065707043e-05
    ep_rew_mean: 334.6808
    ep_len_mean: 192.49
    success_rate: 0.9444
  - steps: 9076736
    learning_rate: 5.523993604583666e-05
    ep_rew_mean: 335.6287
    ep_len_mean: 194.46
    success_rate: 0.9368
  - steps: 9093120
    learning_rate: 5.4437121434602886e-05
    ep_rew_mean: 321.2948
    ep_len_mean: 188.06
    success_rate: 0.8989
  - steps: 9109504
    learning_rate: 5.363430318539031e-05
    ep_rew_mean: 345.9585
    ep_len_mean: 197.7
    success_rate: 0.9863
  - steps: 9125888
    learning_rate: 5.283148857415654e-05
    ep_rew_mean: 329.5014
    ep_len_mean: 190.86
    success_rate: 0.9286
  - steps: 9142272
    learning_rate: 5.202867032494396e-05
    ep_rew_mean: 336.2213
    ep_len_mean: 193.49
    success_rate: 0.9512
  - steps: 9158656
    learning_rate: 5.122585571371019e-05
    ep_rew_mean: 335.1867
    ep_len_mean: 193.89
    success_rate: 0.9518
  - steps: 9175040
    learning_rate: 5.042304110247642e-05
    ep_rew_mean: 341.92
    ep_len_mean: 197.92
    success_rate: 0.9759
  - steps: 9191424
    learning_rate: 4.962022285326384e-05
    ep_rew_mean: 345.2231
    ep_len_mean: 197.61
    success_rate: 0.9747
  - steps: 9207808
    learning_rate: 4.881740824203007e-05
    ep_rew_mean: 345.8471
    ep_len_mean: 198.01
    success_rate: 0.9888
  - steps: 9224192
    learning_rate: 4.80145936307963e-05
    ep_rew_mean: 328.2693
    ep_len_mean: 191.52
    success_rate: 0.954
  - steps: 9240576
    learning_rate: 4.721177538158372e-05
    ep_rew_mean: 332.5552
    ep_len_mean: 193.24
    success_rate: 0.9625
  - steps: 9256960
    learning_rate: 4.640896077034995e-05
    ep_rew_mean: 331.9193
    ep_len_mean: 191.45
    success_rate: 0.9529
  - steps: 9273344
    learning_rate: 4.560614252113737e-05
    ep_rew_mean: 342.7613
    ep_len_mean: 195.99
    success_rate: 0.977
  - steps: 9289728
    learning_rate: 4.48033279099036e-05
    ep_rew_mean: 328.529
    ep_len_mean: 189.35
    success_rate: 0.9405
  - steps: 9306112
    learning_rate: 4.400051329866983e-05
    ep_rew_mean: 320.6449
    ep_len_mean: 185.23
    success_rate: 0.9186
  - steps: 9322496
    learning_rate: 4.319769504945725e-05
    ep_rew_mean: 327.3962
    ep_len_mean: 189.86
    success_rate: 0.9425
  - steps: 9338880
    learning_rate: 4.239488043822348e-05
    ep_rew_mean: 328.4955
    ep_len_mean: 190.44
    success_rate: 0.9341
  - steps: 9355264
    learning_rate: 4.15920621890109e-05
    ep_rew_mean: 330.247
    ep_len_mean: 193.23
    success_rate: 0.9512
  - steps: 9371648
    learning_rate: 4.078924757777713e-05
    ep_rew_mean: 335.6805
    ep_len_mean: 195.22
    success_rate: 0.962
  - steps: 9388032
    learning_rate: 3.998643296654336e-05
    ep_rew_mean: 321.9002
    ep_len_mean: 186.98
    success_rate: 0.9175
  - steps: 9404416
    learning_rate: 3.9183614717330784e-05
    ep_rew_mean: 335.5831
    ep_len_mean: 193.22
    success_rate: 0.9615
  - steps: 9420800
    learning_rate: 3.838080010609701e-05
    ep_rew_mean: 343.6778
    ep_len_mean: 197.87
    success_rate: 0.9765
  - steps: 9437184
    learning_rate: 3.757798549486324e-05
    ep_rew_mean: 332.8711
    ep_len_mean: 191.77
    success_rate: 0.9195
  - steps: 9453568
    learning_rate: 3.6775167245650664e-05
    ep_rew_mean: 341.4471
    ep_len_mean: 195.71
    success_rate: 0.9647
  - steps: 9469952
    learning_rate: 3.597235263441689e-05
    ep_rew_mean: 323.8707
    ep_len_mean: 187.05
    success_rate: 0.9012
  - steps: 9486336
    learning_rate: 3.5169534385204315e-05
    ep_rew_mean: 329.1329
    ep_len_mean: 189.84
    success_rate: 0.9432
  - steps: 9502720
    learning_rate: 3.4366719773970544e-05
    ep_rew_mean: 329.6109
    ep_len_mean: 192.02
    success_rate: 0.9451
  - steps: 9519104
    learning_rate: 3.3563905162736773e-05
    ep_rew_mean: 335.7098
    ep_len_mean: 193.13
    success_rate: 0.9615
  - steps: 9535488
    learning_rate: 3.2761086913524196e-05
    ep_rew_mean: 335.9332
    ep_len_mean: 192.15
    success_rate: 0.9438
  - steps: 9551872
    learning_rate: 3.1958272302290425e-05
    ep_rew_mean: 328.4628
    ep_len_mean: 189.93
    success_rate: 0.9326
  - steps: 9568256
    learning_rate: 3.1155457691056654e-05
    ep_rew_mean: 329.5748
    ep_len_mean: 191.39
    success_rate: 0.9405
  - steps: 9584640
    learning_rate: 3.0352639441844076e-05
    ep_rew_mean: 336.8683
    ep_len_mean: 193.38
    success_rate: 0.9524
  - steps: 9601024
    learning_rate: 2.9549824830610305e-05
    ep_rew_mean: 332.6305
    ep_len_mean: 193.49
    success_rate: 0.9518
  - steps: 9617408
    learning_rate: 2.874700840038713e-05
    ep_rew_mean: 331.022
    ep_len_mean: 190.45
    success_rate: 0.9362
  - steps: 9633792
    learning_rate: 2.7944191970163956e-05
    ep_rew_mean: 337.9466
    ep_len_mean: 195.25
    success_rate: 0.9737
  - steps: 9650176
    learning_rate: 2.7141375539940782e-05
    ep_rew_mean: 336.8567
    ep_len_mean: 193.58
    success_rate: 0.9643
  - steps: 9666560
    learning_rate: 2.6338559109717607e-05
    ep_rew_mean: 327.0393
    ep_len_mean: 189.66
    success_rate: 0.9432
  - steps: 9682944
    learning_rate: 2.5535744498483837e-05
    ep_rew_mean: 344.5867
    ep_len_mean: 197.84
    success_rate: 0.9878
  - steps: 9699328
    learning_rate: 2.4732928068260662e-05
    ep_rew_mean: 346.861
    ep_len_mean: 197.77
    success_rate: 0.9634
  - steps: 9715712
    learning_rate: 2.3930111638037488e-05
    ep_rew_mean: 327.744
    ep_len_mean: 189.34
    success_rate: 0.9412
  - steps: 9732096
    learning_rate: 2.3127295207814313e-05
    ep_rew_mean: 339.6069
    ep_len_mean: 195.93
    success_rate: 0.9767
  - steps: 9748480
    learning_rate: 2.2324480596580543e-05
    ep_rew_mean: 333.9416
    ep_len_mean: 194.04
    success_rate: 0.9551
  - steps: 9764864
    learning_rate: 2.1521664166357368e-05
    ep_rew_mean: 347.5782
    ep_len_mean: 200.0
    success_rate: 0.9868
  - steps: 9781248
    learning_rate: 2.0718847736134194e-05
    ep_rew_mean: 340.2282
    ep_len_mean: 195.61
    success_rate: 0.9756
  - steps: 9797632
    learning_rate: 1.991603130591102e-05
    ep_rew_mean: 332.46
    ep_len_mean: 192.35
    success_rate: 0.9263
  - steps: 9814016
    learning_rate: 1.911321669467725e-05
    ep_rew_mean: 328.6065
    ep_len_mean: 188.94
    success_rate: 0.9383
  - steps: 9830400
    learning_rate: 1.8310400264454074e-05
    ep_rew_mean: 333.1521
    ep_len_mean: 191.55
    success_rate: 0.9425
  - steps: 9846784
    learning_rate: 1.75075838342309e-05
    ep_rew_mean: 337.5157
    ep_len_mean: 193.88
    success_rate: 0.9663
  - steps: 9863168
    learning_rate: 1.6704767404007725e-05
    ep_rew_mean: 330.379
    ep_len_mean: 191.15
    success_rate: 0.9375
  - steps: 9879552
    learning_rate: 1.5901952792773955e-05
    ep_rew_mean: 336.0174
    ep_len_mean: 193.51
    success_rate: 0.9651
  - steps: 9895936
    learning_rate: 1.509913636255078e-05
    ep_rew_mean: 338.4308
    ep_len_mean: 193.38
    success_rate: 0.939
  - steps: 9912320
    learning_rate: 1.4296319932327606e-05
    ep_rew_mean: 340.7553
    ep_len_mean: 195.75
    success_rate: 0.9765
  - steps: 9928704
    learning_rate: 1.3493504411599133e-05
    ep_rew_mean: 316.7906
    ep_len_mean: 182.04
    success_rate: 0.9011
  - steps: 9945088
    learning_rate: 1.2690687981375959e-05
    ep_rew_mean: 339.3806
    ep_len_mean: 195.5
    success_rate: 0.9762
  - steps: 9961472
    learning_rate: 1.1887871551152784e-05
    ep_rew_mean: 332.9146
    ep_len_mean: 191.22
    success_rate: 0.939
  - steps: 9977856
    learning_rate: 1.1085056030424312e-05
    ep_rew_mean: 340.7079
    ep_len_mean: 195.97
    success_rate: 0.9667
  - steps: 9994240
    learning_rate: 1.0282239600201137e-05
    ep_rew_mean: 318.9448
    ep_len_mean: 186.31
    success_rate: 0.9012
  - steps: 10010624
    learning_rate: 9.999999747378752e-06
    ep_rew_mean: 325.1546
    ep_len_mean: 187.25
    success_rate: 0.9286
  criterion_met_at_steps: 3801088
  criterion_eval_seconds: 54.44
  train_seconds_without_eval: 218.98
  criterion_history:
  - success:
      nominal: 0.0
      wind2: 0.0
    passed: false
    train_seconds: 4.14
    timesteps: 212992
  - success:
      nominal: 0.0
      wind2: 0.0
    passed: false
    train_seconds: 7.84
    timesteps: 409600
  - success:
      nominal: 0.0
      wind2: 0.0
    passed: false
    train_seconds: 11.61
    timesteps: 606208
  - success:
      nominal: 0.0
      wind2: 0.0
    passed: false
    train_seconds: 15.59
    timesteps: 802816
  - success:
      nominal: 0.0390625
      wind2: 0.05078125
    passed: false
    train_seconds: 19.76
    timesteps: 1015808
  - success:
      nominal: 0.5390625
      wind2: 0.4375
    passed: false
    train_seconds: 23.65
    timesteps: 1212416
  - success:
      nominal: 0.875
      wind2: 0.859375
    passed: false
    train_seconds: 27.57
    timesteps: 1409024
  - success:
      nominal: 0.79296875
      wind2: 0.8515625
    passed: false
    train_seconds: 31.48
    timesteps: 1605632
  - success:
      nominal: 0.77734375
      wind2: 0.77734375
    passed: false
    train_seconds: 35.53
    timesteps: 1802240
  - success:
      nominal: 0.62890625
      wind2: 0.65625
    passed: false
    train_seconds: 40.46
    timesteps: 2015232
  - success:
      nominal: 0.6875
      wind2: 0.625
    passed: false
    train_seconds: 44.42
    timesteps: 2211840
  - success:
      nominal: 0.875
      wind2: 0.76953125
    passed: false
    train_seconds: 48.61
    timesteps: 2408448
  - success:
      nominal: 0.90625
      wind2: 0.8046875
    passed: false
    train_seconds: 55.12
    timesteps: 2605056
  - success:
      nominal: 0.7734375
      wind2: 0.70703125
    passed: false
    train_seconds: 59.91
    timesteps: 2801664
  - success:
      nominal: 0.8828125
      wind2: 0.84765625
    passed: false
    train_seconds: 66.43
    timesteps: 3014656
  - success:
      nominal: 0.8984375
      wind2: 0.85546875
    passed: false
    train_seconds: 70.28
    timesteps: 3211264
  - success:
      nominal: 0.94921875
      wind2: 0.90625
    passed: false
    train_seconds: 74.08
    timesteps: 3407872
  - success:
      nominal: 1.0
      wind2: 0.9765625
    passed: false
    train_seconds: 78.16
    timesteps: 3604480
  - success:
      nominal: 1.0
      wind2: 0.98828125
    passed: true
    confirm:
      nominal: 0.999
      wind2: 0.993
    train_seconds: 82.17
    timesteps: 3801088
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 0.999
    train_seconds: 86.35
    timesteps: 4014080
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 90.29
    timesteps: 4210688
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 94.56
    timesteps: 4407296
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 0.999
    train_seconds: 99.09
    timesteps: 4603904
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 0.999
    train_seconds: 103.68
    timesteps: 4800512
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 108.66
    timesteps: 5013504
  - success:
      nominal: 1.0
      wind2: 0.953125
    passed: false
    train_seconds: 112.71
    timesteps: 5210112
  - success:
      nominal: 1.0
      wind2: 0.99609375
    passed: true
    confirm:
      nominal: 1.0
      wind2: 0.995
    train_seconds: 116.32
    timesteps: 5406720
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 120.06
    timesteps: 5603328
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 0.999
    train_seconds: 124.05
    timesteps: 5816320
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 0.998
    train_seconds: 128.05
    timesteps: 6012928
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 0.999
    train_seconds: 132.21
    timesteps: 6209536
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 0.999
    train_seconds: 136.31
    timesteps: 6406144
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 0.999
    train_seconds: 140.05
    timesteps: 6602752
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 0.999
    train_seconds: 144.06
    timesteps: 6815744
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 0.999
    train_seconds: 147.74
    timesteps: 7012352
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 151.47
    timesteps: 7208960
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 155.26
    timesteps: 7405568
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 159.14
    timesteps: 7602176
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 163.06
    timesteps: 7815168
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 166.72
    timesteps: 8011776
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 170.43
    timesteps: 8208384
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 174.14
    timesteps: 8404992
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 177.97
    timesteps: 8601600
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 187.06
    timesteps: 8814592
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 195.45
    timesteps: 9011200
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 200.43
    timesteps: 9207808
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 204.19
    timesteps: 9404416
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 207.93
    timesteps: 9601024
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 213.15
    timesteps: 9814016
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 218.98
    timesteps: 10010624
