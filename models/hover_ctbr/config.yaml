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
name: hover_ctbr
run:
  args:
    task: hover_ctbr
    timesteps: 10000000
    seed: 0
    num_envs: null
    out: /tmp/h/runs/hL0
    torch_threads: null
    env_threads: null
    checkpoint_every: null
    stop_on_criterion: false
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
  env_steps: 10010624
  wall_seconds: 226.02
  env_steps_per_second: 44291.6
  rollout_seconds: 34.0
  update_seconds: 152.78
  history:
  - steps: 16384
    learning_rate: 0.0004991971654817462
    ep_rew_mean: -23.1787
    ep_len_mean: 22.37
    success_rate: 0.0
  - steps: 32768
    learning_rate: 0.0004983943654224277
    ep_rew_mean: -26.1467
    ep_len_mean: 25.39
    success_rate: 0.0
  - steps: 49152
    learning_rate: 0.0004975915653631091
    ep_rew_mean: -24.9804
    ep_len_mean: 25.03
    success_rate: 0.0
  - steps: 65536
    learning_rate: 0.0004967887070961297
    ep_rew_mean: -25.1752
    ep_len_mean: 25.99
    success_rate: 0.0
  - steps: 81920
    learning_rate: 0.0004959859070368111
    ep_rew_mean: -25.8296
    ep_len_mean: 25.27
    success_rate: 0.0
  - steps: 98304
    learning_rate: 0.0004951831069774926
    ep_rew_mean: -25.1458
    ep_len_mean: 25.69
    success_rate: 0.0
  - steps: 114688
    learning_rate: 0.000494380306918174
    ep_rew_mean: -23.9543
    ep_len_mean: 25.6
    success_rate: 0.0
  - steps: 131072
    learning_rate: 0.0004935774486511946
    ep_rew_mean: -24.4955
    ep_len_mean: 26.11
    success_rate: 0.0
  - steps: 147456
    learning_rate: 0.000492774648591876
    ep_rew_mean: -24.8094
    ep_len_mean: 25.58
    success_rate: 0.0
  - steps: 163840
    learning_rate: 0.0004919718485325575
    ep_rew_mean: -25.97
    ep_len_mean: 26.44
    success_rate: 0.0
  - steps: 180224
    learning_rate: 0.0004911690484732389
    ep_rew_mean: -25.5228
    ep_len_mean: 26.9
    success_rate: 0.0
  - steps: 196608
    learning_rate: 0.0004903661902062595
    ep_rew_mean: -24.6202
    ep_len_mean: 26.56
    success_rate: 0.0
  - steps: 212992
    learning_rate: 0.000489563390146941
    ep_rew_mean: -25.5222
    ep_len_mean: 27.87
    success_rate: 0.0
  - steps: 229376
    learning_rate: 0.0004887605900876224
    ep_rew_mean: -25.8434
    ep_len_mean: 27.24
    success_rate: 0.0
  - steps: 245760
    learning_rate: 0.0004879577609244734
    ep_rew_mean: -25.789
    ep_len_mean: 28.4
    success_rate: 0.0
  - steps: 262144
    learning_rate: 0.0004871549317613244
    ep_rew_mean: -25.0869
    ep_len_mean: 28.14
    success_rate: 0.0
  - steps: 278528
    learning_rate: 0.00048635213170200586
    ep_rew_mean: -24.5026
    ep_len_mean: 29.32
    success_rate: 0.0
  - steps: 294912
    learning_rate: 0.00048554930253885686
    ep_rew_mean: -25.2921
    ep_len_mean: 30.28
    success_rate: 0.0
  - steps: 311296
    learning_rate: 0.0004847465024795383
    ep_rew_mean: -25.318
    ep_len_mean: 29.82
    success_rate: 0.0
  - steps: 327680
    learning_rate: 0.0004839436733163893
    ep_rew_mean: -24.7949
    ep_len_mean: 31.47
    success_rate: 0.0
  - steps: 344064
    learning_rate: 0.0004831408732570708
    ep_rew_mean: -23.1682
    ep_len_mean: 31.9
    success_rate: 0.0
  - steps: 360448
    learning_rate: 0.0004823380440939218
    ep_rew_mean: -22.3536
    ep_len_mean: 30.97
    success_rate: 0.0
  - steps: 376832
    learning_rate: 0.00048153524403460324
    ep_rew_mean: -22.4019
    ep_len_mean: 31.27
    success_rate: 0.0
  - steps: 393216
    learning_rate: 0.00048073241487145424
    ep_rew_mean: -24.0314
    ep_len_mean: 36.09
    success_rate: 0.0
  - steps: 409600
    learning_rate: 0.00047992958570830524
    ep_rew_mean: -21.7447
    ep_len_mean: 34.02
    success_rate: 0.0
  - steps: 425984
    learning_rate: 0.0004791267856489867
    ep_rew_mean: -18.5827
    ep_len_mean: 39.39
    success_rate: 0.0
  - steps: 442368
    learning_rate: 0.0004783239564858377
    ep_rew_mean: -19.3175
    ep_len_mean: 40.35
    success_rate: 0.0
  - steps: 458752
    learning_rate: 0.00047752115642651916
    ep_rew_mean: -16.8615
    ep_len_mean: 38.06
    success_rate: 0.0
  - steps: 475136
    learning_rate: 0.00047671832726337016
    ep_rew_mean: -9.3425
    ep_len_mean: 47.39
    success_rate: 0.0
  - steps: 491520
    learning_rate: 0.0004759155272040516
    ep_rew_mean: 8.5454
    ep_len_mean: 61.92
    success_rate: 0.0
  - steps: 507904
    learning_rate: 0.0004751126980409026
    ep_rew_mean: 10.9474
    ep_len_mean: 63.08
    success_rate: 0.0
  - steps: 524288
    learning_rate: 0.00047430989798158407
    ep_rew_mean: 22.3734
    ep_len_mean: 69.17
    success_rate: 0.0
  - steps: 540672
    learning_rate: 0.0004735070688184351
    ep_rew_mean: 34.8537
    ep_len_mean: 76.5
    success_rate: 0.0
  - steps: 557056
    learning_rate: 0.00047270426875911653
    ep_rew_mean: 54.8122
    ep_len_mean: 85.52
    success_rate: 0.0
  - steps: 573440
    learning_rate: 0.00047190143959596753
    ep_rew_mean: 59.5699
    ep_len_mean: 93.45
    success_rate: 0.0076
  - steps: 589824
    learning_rate: 0.00047109861043281853
    ep_rew_mean: 110.1725
    ep_len_mean: 110.7
    success_rate: 0.0422
  - steps: 606208
    learning_rate: 0.0004702958103735
    ep_rew_mean: 94.4126
    ep_len_mean: 101.97
    success_rate: 0.0056
  - steps: 622592
    learning_rate: 0.000469492981210351
    ep_rew_mean: 111.1253
    ep_len_mean: 105.82
    success_rate: 0.0282
  - steps: 638976
    learning_rate: 0.00046869018115103245
    ep_rew_mean: 144.42
    ep_len_mean: 125.07
    success_rate: 0.05
  - steps: 655360
    learning_rate: 0.00046788735198788345
    ep_rew_mean: 163.0551
    ep_len_mean: 136.5
    success_rate: 0.0598
  - steps: 671744
    learning_rate: 0.0004670845519285649
    ep_rew_mean: 161.4339
    ep_len_mean: 130.99
    success_rate: 0.0872
  - steps: 688128
    learning_rate: 0.0004662817227654159
    ep_rew_mean: 161.7671
    ep_len_mean: 130.08
    success_rate: 0.1053
  - steps: 704512
    learning_rate: 0.00046547892270609736
    ep_rew_mean: 203.0167
    ep_len_mean: 152.0
    success_rate: 0.1789
  - steps: 720896
    learning_rate: 0.00046467609354294837
    ep_rew_mean: 188.0666
    ep_len_mean: 144.76
    success_rate: 0.2077
  - steps: 737280
    learning_rate: 0.0004638732934836298
    ep_rew_mean: 175.685
    ep_len_mean: 135.53
    success_rate: 0.1754
  - steps: 753664
    learning_rate: 0.0004630704643204808
    ep_rew_mean: 220.3072
    ep_len_mean: 161.05
    success_rate: 0.2062
  - steps: 770048
    learning_rate: 0.0004622676351573318
    ep_rew_mean: 209.5385
    ep_len_mean: 150.82
    success_rate: 0.2321
  - steps: 786432
    learning_rate: 0.0004614648350980133
    ep_rew_mean: 206.5765
    ep_len_mean: 150.1
    success_rate: 0.3621
  - steps: 802816
    learning_rate: 0.0004606620059348643
    ep_rew_mean: 209.0778
    ep_len_mean: 148.97
    success_rate: 0.3942
  - steps: 819200
    learning_rate: 0.00045985920587554574
    ep_rew_mean: 250.6261
    ep_len_mean: 168.65
    success_rate: 0.433
  - steps: 835584
    learning_rate: 0.00045905637671239674
    ep_rew_mean: 237.0225
    ep_len_mean: 164.62
    success_rate: 0.4623
  - steps: 851968
    learning_rate: 0.0004582535766530782
    ep_rew_mean: 199.367
    ep_len_mean: 142.66
    success_rate: 0.3545
  - steps: 868352
    learning_rate: 0.0004574507474899292
    ep_rew_mean: 227.1702
    ep_len_mean: 155.52
    success_rate: 0.3738
  - steps: 884736
    learning_rate: 0.00045664794743061066
    ep_rew_mean: 238.1954
    ep_len_mean: 161.01
    success_rate: 0.52
  - steps: 901120
    learning_rate: 0.00045584511826746166
    ep_rew_mean: 255.4498
    ep_len_mean: 169.27
    success_rate: 0.5165
  - steps: 917504
    learning_rate: 0.0004550423182081431
    ep_rew_mean: 259.3497
    ep_len_mean: 171.67
    success_rate: 0.5354
  - steps: 933888
    learning_rate: 0.0004542394890449941
    ep_rew_mean: 280.6232
    ep_len_mean: 180.78
    success_rate: 0.5604
  - steps: 950272
    learning_rate: 0.0004534366598818451
    ep_rew_mean: 241.6502
    ep_len_mean: 157.82
    success_rate: 0.5545
  - steps: 966656
    learning_rate: 0.0004526338598225266
    ep_rew_mean: 263.9836
    ep_len_mean: 171.25
    success_rate: 0.7115
  - steps: 983040
    learning_rate: 0.0004518310306593776
    ep_rew_mean: 254.8637
    ep_len_mean: 165.49
    success_rate: 0.6237
  - steps: 999424
    learning_rate: 0.00045102823060005903
    ep_rew_mean: 296.3145
    ep_len_mean: 186.17
    success_rate: 0.7403
  - steps: 1015808
    learning_rate: 0.00045022540143691003
    ep_rew_mean: 291.1778
    ep_len_mean: 182.96
    success_rate: 0.7353
  - steps: 1032192
    learning_rate: 0.0004494226013775915
    ep_rew_mean: 257.6957
    ep_len_mean: 164.65
    success_rate: 0.58
  - steps: 1048576
    learning_rate: 0.0004486197722144425
    ep_rew_mean: 275.9307
    ep_len_mean: 176.3
    success_rate: 0.6705
  - steps: 1064960
    learning_rate: 0.00044781697215512395
    ep_rew_mean: 274.7902
    ep_len_mean: 173.87
    success_rate: 0.7368
  - steps: 1081344
    learning_rate: 0.00044701414299197495
    ep_rew_mean: 275.9726
    ep_len_mean: 175.59
    success_rate: 0.703
  - steps: 1097728
    learning_rate: 0.00044621131382882595
    ep_rew_mean: 287.9204
    ep_len_mean: 178.8
    success_rate: 0.6941
  - steps: 1114112
    learning_rate: 0.0004454085137695074
    ep_rew_mean: 283.4207
    ep_len_mean: 177.31
    success_rate: 0.6782
  - steps: 1130496
    learning_rate: 0.0004446056846063584
    ep_rew_mean: 282.9998
    ep_len_mean: 176.71
    success_rate: 0.6832
  - steps: 1146880
    learning_rate: 0.00044380288454703987
    ep_rew_mean: 282.2167
    ep_len_mean: 177.29
    success_rate: 0.6989
  - steps: 1163264
    learning_rate: 0.00044300005538389087
    ep_rew_mean: 280.0365
    ep_len_mean: 176.6
    success_rate: 0.75
  - steps: 1179648
    learning_rate: 0.0004421972553245723
    ep_rew_mean: 290.1716
    ep_len_mean: 181.88
    success_rate: 0.7895
  - steps: 1196032
    learning_rate: 0.0004413944261614233
    ep_rew_mean: 303.1047
    ep_len_mean: 187.79
    success_rate: 0.8276
  - steps: 1212416
    learning_rate: 0.0004405916261021048
    ep_rew_mean: 292.3635
    ep_len_mean: 179.16
    success_rate: 0.7907
  - steps: 1228800
    learning_rate: 0.0004397887969389558
    ep_rew_mean: 286.695
    ep_len_mean: 177.16
    success_rate: 0.6931
  - steps: 1245184
    learning_rate: 0.00043898599687963724
    ep_rew_mean: 300.0265
    ep_len_mean: 182.81
    success_rate: 0.8387
  - steps: 1261568
    learning_rate: 0.00043818316771648824
    ep_rew_mean: 304.6616
    ep_len_mean: 184.98
    success_rate: 0.8554
  - steps: 1277952
    learning_rate: 0.00043738033855333924
    ep_rew_mean: 277.7677
    ep_len_mean: 171.37
    success_rate: 0.6774
  - steps: 1294336
    learning_rate: 0.0004365775384940207
    ep_rew_mean: 286.3226
    ep_len_mean: 177.97
    success_rate: 0.7525
  - steps: 1310720
    learning_rate: 0.0004357747093308717
    ep_rew_mean: 288.4422
    ep_len_mean: 177.14
    success_rate: 0.7882
  - steps: 1327104
    learning_rate: 0.00043497190927155316
    ep_rew_mean: 300.8223
    ep_len_mean: 182.53
    success_rate: 0.8272
  - steps: 1343488
    learning_rate: 0.00043416908010840416
    ep_rew_mean: 300.6017
    ep_len_mean: 182.93
    success_rate: 0.835
  - steps: 1359872
    learning_rate: 0.0004333662800490856
    ep_rew_mean: 298.1072
    ep_len_mean: 182.14
    success_rate: 0.8161
  - steps: 1376256
    learning_rate: 0.0004325634508859366
    ep_rew_mean: 305.9056
    ep_len_mean: 184.63
    success_rate: 0.8148
  - steps: 1392640
    learning_rate: 0.0004317606508266181
    ep_rew_mean: 298.8071
    ep_len_mean: 179.51
    success_rate: 0.8598
  - steps: 1409024
    learning_rate: 0.0004309578216634691
    ep_rew_mean: 293.8537
    ep_len_mean: 178.12
    success_rate: 0.7778
  - steps: 1425408
    learning_rate: 0.00043015502160415053
    ep_rew_mean: 300.7885
    ep_len_mean: 182.88
    success_rate: 0.8333
  - steps: 1441792
    learning_rate: 0.00042935219244100153
    ep_rew_mean: 290.5004
    ep_len_mean: 175.69
    success_rate: 0.8365
  - steps: 1458176
    learning_rate: 0.00042854936327785254
    ep_rew_mean: 280.0804
    ep_len_mean: 171.81
    success_rate: 0.7553
  - steps: 1474560
    learning_rate: 0.000427746563218534
    ep_rew_mean: 300.3668
    ep_len_mean: 180.82
    success_rate: 0.8588
  - steps: 1490944
    learning_rate: 0.000426943734055385
    ep_rew_mean: 315.6316
    ep_len_mean: 188.12
    success_rate: 0.8462
  - steps: 1507328
    learning_rate: 0.00042614093399606645
    ep_rew_mean: 306.3231
    ep_len_mean: 182.28
    success_rate: 0.8696
  - steps: 1523712
    learning_rate: 0.00042533810483291745
    ep_rew_mean: 304.248
    ep_len_mean: 183.01
    success_rate: 0.8214
  - steps: 1540096
    learning_rate: 0.0004245353047735989
    ep_rew_mean: 321.4951
    ep_len_mean: 191.9
    success_rate: 0.875
  - steps: 1556480
    learning_rate: 0.0004237324756104499
    ep_rew_mean: 328.2547
    ep_len_mean: 193.56
    success_rate: 0.8966
  - steps: 1572864
    learning_rate: 0.00042292967555113137
    ep_rew_mean: 313.2678
    ep_len_mean: 187.2
    success_rate: 0.9059
  - steps: 1589248
    learning_rate: 0.00042212684638798237
    ep_rew_mean: 283.9768
    ep_len_mean: 174.49
    success_rate: 0.828
  - steps: 1605632
    learning_rate: 0.0004213240463286638
    ep_rew_mean: 319.2368
    ep_len_mean: 190.65
    success_rate: 0.8681
  - steps: 1622016
    learning_rate: 0.0004205212171655148
    ep_rew_mean: 311.3174
    ep_len_mean: 183.4
    success_rate: 0.8621
  - steps: 1638400
    learning_rate: 0.00041971838800236583
    ep_rew_mean: 315.2896
    ep_len_mean: 187.49
    success_rate: 0.8721
  - steps: 1654784
    learning_rate: 0.0004189155879430473
    ep_rew_mean: 321.2575
    ep_len_mean: 190.59
    success_rate: 0.913
  - steps: 1671168
    learning_rate: 0.0004181127587798983
    ep_rew_mean: 322.2708
    ep_len_mean: 188.99
    success_rate: 0.939
  - steps: 1687552
    learning_rate: 0.00041730995872057974
    ep_rew_mean: 301.6077
    ep_len_mean: 179.67
    success_rate: 0.8861
  - steps: 1703936
    learning_rate: 0.00041650712955743074
    ep_rew_mean: 321.9991
    ep_len_mean: 191.14
    success_rate: 0.8911
  - steps: 1720320
    learning_rate: 0.0004157043294981122
    ep_rew_mean: 307.2649
    ep_len_mean: 184.74
    success_rate: 0.869
  - steps: 1736704
    learning_rate: 0.0004149015003349632
    ep_rew_mean: 312.9459
    ep_len_mean: 185.52
    success_rate: 0.8933
  - steps: 1753088
    learning_rate: 0.00041409870027564466
    ep_rew_mean: 319.1346
    ep_len_mean: 187.98
    success_rate: 0.8812
  - steps: 1769472
    learning_rate: 0.00041329587111249566
    ep_rew_mean: 323.4519
    ep_len_mean: 189.9
    success_rate: 0.9111
  - steps: 1785856
    learning_rate: 0.00041249304194934666
    ep_rew_mean: 318.0466
    ep_len_mean: 187.34
    success_rate: 0.8904
  - steps: 1802240
    learning_rate: 0.0004116902418900281
    ep_rew_mean: 321.4501
    ep_len_mean: 190.82
    success_rate: 0.9
  - steps: 1818624
    learning_rate: 0.0004108874127268791
    ep_rew_mean: 297.4984
    ep_len_mean: 177.07
    success_rate: 0.8621
  - steps: 1835008
    learning_rate: 0.0004100846126675606
    ep_rew_mean: 306.8882
    ep_len_mean: 181.8
    success_rate: 0.8864
  - steps: 1851392
    learning_rate: 0.0004092817835044116
    ep_rew_mean: 314.5638
    ep_len_mean: 186.77
    success_rate: 0.871
  - steps: 1867776
    learning_rate: 0.00040847898344509304
    ep_rew_mean: 318.2736
    ep_len_mean: 187.7
    success_rate: 0.9186
  - steps: 1884160
    learning_rate: 0.00040767615428194404
    ep_rew_mean: 329.3519
    ep_len_mean: 191.73
    success_rate: 0.9294
  - steps: 1900544
    learning_rate: 0.0004068733542226255
    ep_rew_mean: 311.4256
    ep_len_mean: 182.07
    success_rate: 0.8652
  - steps: 1916928
    learning_rate: 0.0004060705250594765
    ep_rew_mean: 315.606
    ep_len_mean: 183.4
    success_rate: 0.9043
  - steps: 1933312
    learning_rate: 0.00040526772500015795
    ep_rew_mean: 305.4445
    ep_len_mean: 179.15
    success_rate: 0.8851
  - steps: 1949696
    learning_rate: 0.00040446489583700895
    ep_rew_mean: 328.45
    ep_len_mean: 192.85
    success_rate: 0.9367
  - steps: 1966080
    learning_rate: 0.00040366206667385995
    ep_rew_mean: 332.7857
    ep_len_mean: 194.33
    success_rate: 0.9032
  - steps: 1982464
    learning_rate: 0.0004028592666145414
    ep_rew_mean: 332.5764
    ep_len_mean: 193.56
    success_rate: 0.9512
  - steps: 1998848
    learning_rate: 0.0004020564374513924
    ep_rew_mean: 316.8747
    ep_len_mean: 185.49
    success_rate: 0.907
  - steps: 2015232
    learning_rate: 0.00040125363739207387
    ep_rew_mean: 322.662
    ep_len_mean: 188.54
    success_rate: 0.913
  - steps: 2031616
    learning_rate: 0.00040045080822892487
    ep_rew_mean: 313.5986
    ep_len_mean: 183.62
    success_rate: 0.8837
  - steps: 2048000
    learning_rate: 0.00039964800816960633
    ep_rew_mean: 310.8264
    ep_len_mean: 183.15
    success_rate: 0.9059
  - steps: 2064384
    learning_rate: 0.00039884517900645733
    ep_rew_mean: 316.6215
    ep_len_mean: 185.06
    success_rate: 0.8866
  - steps: 2080768
    learning_rate: 0.0003980423789471388
    ep_rew_mean: 325.4462
    ep_len_mean: 189.61
    success_rate: 0.9167
  - steps: 2097152
    learning_rate: 0.0003972395497839898
    ep_rew_mean: 317.3141
    ep_len_mean: 183.78
    success_rate: 0.8947
  - steps: 2113536
    learning_rate: 0.00039643674972467124
    ep_rew_mean: 332.1927
    ep_len_mean: 191.6
    success_rate: 0.9423
  - steps: 2129920
    learning_rate: 0.00039563392056152225
    ep_rew_mean: 335.7565
    ep_len_mean: 193.22
    success_rate: 0.9024
  - steps: 2146304
    learning_rate: 0.00039483109139837325
    ep_rew_mean: 341.9947
    ep_len_mean: 197.46
    success_rate: 0.9559
  - steps: 2162688
    learning_rate: 0.0003940282913390547
    ep_rew_mean: 324.3705
    ep_len_mean: 189.18
    success_rate: 0.9192
  - steps: 2179072
    learning_rate: 0.0003932254621759057
    ep_rew_mean: 323.6253
    ep_len_mean: 188.66
    success_rate: 0.914
  - steps: 2195456
    learning_rate: 0.00039242266211658716
    ep_rew_mean: 317.2367
    ep_len_mean: 185.19
    success_rate: 0.9167
  - steps: 2211840
    learning_rate: 0.00039161983295343816
    ep_rew_mean: 327.1104
    ep_len_mean: 190.28
    success_rate: 0.9239
  - steps: 2228224
    learning_rate: 0.0003908170328941196
    ep_rew_mean: 328.204
    ep_len_mean: 190.46
    success_rate: 0.9362
  - steps: 2244608
    learning_rate: 0.0003900142037309706
    ep_rew_mean: 333.2429
    ep_len_mean: 193.35
    success_rate: 0.9351
  - steps: 2260992
    learning_rate: 0.0003892114036716521
    ep_rew_mean: 321.8438
    ep_len_mean: 189.05
    success_rate: 0.9146
  - steps: 2277376
    learning_rate: 0.0003884085745085031
    ep_rew_mean: 320.4369
    ep_len_mean: 187.17
    success_rate: 0.9286
  - steps: 2293760
    learning_rate: 0.00038760577444918454
    ep_rew_mean: 324.7523
    ep_len_mean: 189.34
    success_rate: 0.9268
  - steps: 2310144
    learning_rate: 0.00038680294528603554
    ep_rew_mean: 304.3887
    ep_len_mean: 179.08
    success_rate: 0.8736
  - steps: 2326528
    learning_rate: 0.00038600011612288654
    ep_rew_mean: 330.1689
    ep_len_mean: 191.86
    success_rate: 0.9222
  - steps: 2342912
    learning_rate: 0.000385197316063568
    ep_rew_mean: 339.6818
    ep_len_mean: 195.8
    success_rate: 0.9647
  - steps: 2359296
    learning_rate: 0.000384394486900419
    ep_rew_mean: 320.9741
    ep_len_mean: 186.8
    success_rate: 0.9146
  - steps: 2375680
    learning_rate: 0.00038359168684110045
    ep_rew_mean: 340.8738
    ep_len_mean: 196.19
    success_rate: 0.956
  - steps: 2392064
    learning_rate: 0.00038278885767795146
    ep_rew_mean: 332.3429
    ep_len_mean: 191.43
    success_rate: 0.9398
  - steps: 2408448
    learning_rate: 0.0003819860576186329
    ep_rew_mean: 333.1466
    ep_len_mean: 191.02
    success_rate: 0.939
  - steps: 2424832
    learning_rate: 0.0003811832284554839
    ep_rew_mean: 311.1919
    ep_len_mean: 181.53
    success_rate: 0.8866
  - steps: 2441216
    learning_rate: 0.00038038042839616537
    ep_rew_mean: 327.9608
    ep_len_mean: 189.53
    success_rate: 0.9195
  - steps: 2457600
    learning_rate: 0.00037957759923301637
    ep_rew_mean: 332.3145
    ep_len_mean: 190.48
    success_rate: 0.9467
  - steps: 2473984
    learning_rate: 0.00037877477006986737
    ep_rew_mean: 326.1956
    ep_len_mean: 187.38
    success_rate: 0.9293
  - steps: 2490368
    learning_rate: 0.00037797197001054883
    ep_rew_mean: 319.8184
    ep_len_mean: 186.45
    success_rate: 0.913
  - steps: 2506752
    learning_rate: 0.00037716914084739983
    ep_rew_mean: 318.1185
    ep_len_mean: 184.99
    success_rate: 0.9143
  - steps: 2523136
    learning_rate: 0.0003763663407880813
    ep_rew_mean: 325.6816
    ep_len_mean: 190.94
    success_rate: 0.9175
  - steps: 2539520
    learning_rate: 0.0003755635116249323
    ep_rew_mean: 346.1854
    ep_len_mean: 198.09
    success_rate: 0.9775
  - steps: 2555904
    learning_rate: 0.00037476071156561375
    ep_rew_mean: 327.0877
    ep_len_mean: 189.49
    success_rate: 0.9265
  - steps: 2572288
    learning_rate: 0.00037395788240246475
    ep_rew_mean: 329.5042
    ep_len_mean: 190.23
    success_rate: 0.9341
  - steps: 2588672
    learning_rate: 0.0003731550823431462
    ep_rew_mean: 341.0536
    ep_len_mean: 196.33
    success_rate: 0.9792
  - steps: 2605056
    learning_rate: 0.0003723522531799972
    ep_rew_mean: 306.054
    ep_len_mean: 178.28
    success_rate: 0.8784
  - steps: 2621440
    learning_rate: 0.00037154945312067866
    ep_rew_mean: 324.4627
    ep_len_mean: 188.66
    success_rate: 0.9263
  - steps: 2637824
    learning_rate: 0.00037074662395752966
    ep_rew_mean: 339.0343
    ep_len_mean: 194.55
    success_rate: 0.957
  - steps: 2654208
    learning_rate: 0.00036994379479438066
    ep_rew_mean: 333.0869
    ep_len_mean: 192.62
    success_rate: 0.9583
  - steps: 2670592
    learning_rate: 0.0003691409947350621
    ep_rew_mean: 339.4067
    ep_len_mean: 195.7
    success_rate: 0.9524
  - steps: 2686976
    learning_rate: 0.0003683381655719131
    ep_rew_mean: 341.2933
    ep_len_mean: 195.98
    success_rate: 0.978
  - steps: 2703360
    learning_rate: 0.0003675353655125946
    ep_rew_mean: 346.2314
    ep_len_mean: 197.49
    success_rate: 0.961
  - steps: 2719744
    learning_rate: 0.0003667325363494456
    ep_rew_mean: 315.9737
    ep_len_mean: 183.7
    success_rate: 0.8953
  - steps: 2736128
    learning_rate: 0.00036592973629012704
    ep_rew_mean: 327.3795
    ep_len_mean: 189.51
    success_rate: 0.9394
  - steps: 2752512
    learning_rate: 0.00036512690712697804
    ep_rew_mean: 338.8104
    ep_len_mean: 195.4
    success_rate: 0.974
  - steps: 2768896
    learning_rate: 0.0003643241070676595
    ep_rew_mean: 328.9557
    ep_len_mean: 189.25
    success_rate: 0.9398
  - steps: 2785280
    learning_rate: 0.0003635212779045105
    ep_rew_mean: 328.9054
    ep_len_mean: 188.93
    success_rate: 0.9184
  - steps: 2801664
    learning_rate: 0.00036271847784519196
    ep_rew_mean: 336.3828
    ep_len_mean: 193.52
    success_rate: 0.9518
  - steps: 2818048
    learning_rate: 0.00036191564868204296
    ep_rew_mean: 333.4791
    ep_len_mean: 190.94
    success_rate: 0.9359
  - steps: 2834432
    learning_rate: 0.00036111281951889396
    ep_rew_mean: 334.4702
    ep_len_mean: 192.07
    success_rate: 0.9348
  - steps: 2850816
    learning_rate: 0.0003603100194595754
    ep_rew_mean: 337.8564
    ep_len_mean: 193.67
    success_rate: 0.9535
  - steps: 2867200
    learning_rate: 0.0003595071902964264
    ep_rew_mean: 329.883
    ep_len_mean: 189.68
    success_rate: 0.942
  - steps: 2883584
    learning_rate: 0.0003587043902371079
    ep_rew_mean: 338.8892
    ep_len_mean: 192.86
    success_rate: 0.9604
  - steps: 2899968
    learning_rate: 0.0003579015610739589
    ep_rew_mean: 334.7067
    ep_len_mean: 192.33
    success_rate: 0.956
  - steps: 2916352
    learning_rate: 0.00035709876101464033
    ep_rew_mean: 333.4965
    ep_len_mean: 191.58
    success_rate: 0.9385
  - steps: 2932736
    learning_rate: 0.00035629593185149133
    ep_rew_mean: 342.9328
    ep_len_mean: 196.28
    success_rate: 0.9792
  - steps: 2949120
    learning_rate: 0.0003554931317921728
    ep_rew_mean: 320.8922
    ep_len_mean: 185.34
    success_rate: 0.9192
  - steps: 2965504
    learning_rate: 0.0003546903026290238
    ep_rew_mean: 329.5984
    ep_len_mean: 188.87
    success_rate: 0.9206
  - steps: 2981888
    learning_rate: 0.0003538874734658748
    ep_rew_mean: 349.0872
    ep_len_mean: 197.95
    success_rate: 0.977
  - steps: 2998272
    learning_rate: 0.00035308467340655625
    ep_rew_mean: 329.1769
    ep_len_mean: 189.38
    success_rate: 0.9314
  - steps: 3014656
    learning_rate: 0.00035228184424340725
    ep_rew_mean: 321.1841
    ep_len_mean: 185.28
    success_rate: 0.9014
  - steps: 3031040
    learning_rate: 0.0003514790441840887
    ep_rew_mean: 331.5688
    ep_len_mean: 190.44
    success_rate: 0.9468
  - steps: 3047424
    learning_rate: 0.0003506762150209397
    ep_rew_mean: 330.316
    ep_len_mean: 188.92
    success_rate: 0.9263
  - steps: 3063808
    learning_rate: 0.00034987341496162117
    ep_rew_mean: 331.5484
    ep_len_mean: 189.83
    success_rate: 0.942
  - steps: 3080192
    learning_rate: 0.00034907058579847217
    ep_rew_mean: 338.7597
    ep_len_mean: 194.01
    success_rate: 0.9674
  - steps: 3096576
    learning_rate: 0.0003482677857391536
    ep_rew_mean: 334.7965
    ep_len_mean: 189.94
    success_rate: 0.9222
  - steps: 3112960
    learning_rate: 0.0003474649565760046
    ep_rew_mean: 335.7758
    ep_len_mean: 193.63
    success_rate: 0.962
  - steps: 3129344
    learning_rate: 0.0003466621565166861
    ep_rew_mean: 333.5774
    ep_len_mean: 193.53
    success_rate: 0.9186
  - steps: 3145728
    learning_rate: 0.0003458593273535371
    ep_rew_mean: 334.1482
    ep_len_mean: 192.04
    success_rate: 0.9444
  - steps: 3162112
    learning_rate: 0.0003450564981903881
    ep_rew_mean: 335.624
    ep_len_mean: 191.54
    success_rate: 0.9277
  - steps: 3178496
    learning_rate: 0.00034425369813106954
    ep_rew_mean: 327.4027
    ep_len_mean: 188.65
    success_rate: 0.925
  - steps: 3194880
    learning_rate: 0.00034345086896792054
    ep_rew_mean: 337.7324
    ep_len_mean: 193.43
    success_rate: 0.9479
  - steps: 3211264
    learning_rate: 0.000342648068908602
    ep_rew_mean: 344.571
    ep_len_mean: 197.88
    success_rate: 0.9878
  - steps: 3227648
    learning_rate: 0.000341845239745453
    ep_rew_mean: 341.0009
    ep_len_mean: 192.93
    success_rate: 0.9605
  - steps: 3244032
    learning_rate: 0.00034104243968613446
    ep_rew_mean: 334.5711
    ep_len_mean: 190.07
    success_rate: 0.9341
  - steps: 3260416
    learning_rate: 0.00034023961052298546
    ep_rew_mean: 333.1788
    ep_len_mean: 190.37
    success_rate: 0.9368
  - steps: 3276800
    learning_rate: 0.0003394368104636669
    ep_rew_mean: 318.2407
    ep_len_mean: 183.4
    success_rate: 0.9067
  - steps: 3293184
    learning_rate: 0.0003386339813005179
    ep_rew_mean: 345.3996
    ep_len_mean: 195.88
    success_rate: 0.9775
  - steps: 3309568
    learning_rate: 0.0003378311812411994
    ep_rew_mean: 324.6788
    ep_len_mean: 186.95
    success_rate: 0.9271
  - steps: 3325952
    learning_rate: 0.0003370283520780504
    ep_rew_mean: 347.9607
    ep_len_mean: 200.0
    success_rate: 0.9697
  - steps: 3342336
    learning_rate: 0.0003362255229149014
    ep_rew_mean: 339.4951
    ep_len_mean: 194.17
    success_rate: 0.9677
  - steps: 3358720
    learning_rate: 0.00033542272285558283
    ep_rew_mean: 333.2785
    ep_len_mean: 190.3
    success_rate: 0.9457
  - steps: 3375104
    learning_rate: 0.00033461989369243383
    ep_rew_mean: 343.6716
    ep_len_mean: 194.62
    success_rate: 0.971
  - steps: 3391488
    learning_rate: 0.0003338170936331153
    ep_rew_mean: 339.1176
    ep_len_mean: 193.85
    success_rate: 0.9655
  - steps: 3407872
    learning_rate: 0.0003330142644699663
    ep_rew_mean: 333.965
    ep_len_mean: 191.0
    success_rate: 0.9485
  - steps: 3424256
    learning_rate: 0.00033221146441064775
    ep_rew_mean: 329.4943
    ep_len_mean: 188.17
    success_rate: 0.9221
  - steps: 3440640
    learning_rate: 0.00033140863524749875
    ep_rew_mean: 332.7725
    ep_len_mean: 190.11
    success_rate: 0.9451
  - steps: 3457024
    learning_rate: 0.0003306058351881802
    ep_rew_mean: 339.9646
    ep_len_mean: 192.12
    success_rate: 0.9574
  - steps: 3473408
    learning_rate: 0.0003298030060250312
    ep_rew_mean: 330.8036
    ep_len_mean: 187.64
    success_rate: 0.9315
  - steps: 3489792
    learning_rate: 0.00032900020596571267
    ep_rew_mean: 334.7246
    ep_len_mean: 190.42
    success_rate: 0.9355
  - steps: 3506176
    learning_rate: 0.00032819737680256367
    ep_rew_mean: 340.6715
    ep_len_mean: 193.68
    success_rate: 0.9647
  - steps: 3522560
    learning_rate: 0.00032739454763941467
    ep_rew_mean: 326.8455
    ep_len_mean: 187.06
    success_rate: 0.9157
  - steps: 3538944
    learning_rate: 0.0003265917475800961
    ep_rew_mean: 350.1361
    ep_len_mean: 197.88
    success_rate: 0.9877
  - steps: 3555328
    learning_rate: 0.0003257889184169471
    ep_rew_mean: 332.7398
    ep_len_mean: 190.29
    success_rate: 0.9355
  - steps: 3571712
    learning_rate: 0.0003249861183576286
    ep_rew_mean: 342.2179
    ep_len_mean: 193.49
    success_rate: 0.939
  - steps: 3588096
    learning_rate: 0.0003241832891944796
    ep_rew_mean: 349.2046
    ep_len_mean: 197.76
    success_rate: 0.962
  - steps: 3604480
    learning_rate: 0.00032338048913516104
    ep_rew_mean: 337.998
    ep_len_mean: 194.09
    success_rate: 0.9556
  - steps: 3620864
    learning_rate: 0.00032257765997201204
    ep_rew_mean: 331.8522
    ep_len_mean: 187.75
    success_rate: 0.9326
  - steps: 3637248
    learning_rate: 0.0003217748599126935
    ep_rew_mean: 340.6171
    ep_len_mean: 195.25
    success_rate: 0.961
  - steps: 3653632
    learning_rate: 0.0003209720307495445
    ep_rew_mean: 338.2651
    ep_len_mean: 193.86
    success_rate: 0.9432
  - steps: 3670016
    learning_rate: 0.0003201692015863955
    ep_rew_mean: 339.2149
    ep_len_mean: 192.21
    success_rate: 0.9579
  - steps: 3686400
    learning_rate: 0.00031936640152707696
    ep_rew_mean: 342.2508
    ep_len_mean: 195.03
    success_rate: 0.9722
  - steps: 3702784
    learning_rate: 0.00031856357236392796
    ep_rew_mean: 323.4927
    ep_len_mean: 185.74
    success_rate: 0.9222
  - steps: 3719168
    learning_rate: 0.0003177607723046094
    ep_rew_mean: 334.7775
    ep_len_mean: 192.54
    success_rate: 0.949
  - steps: 3735552
    learning_rate: 0.0003169579431414604
    ep_rew_mean: 352.2304
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3751936
    learning_rate: 0.0003161551430821419
    ep_rew_mean: 332.4037
    ep_len_mean: 190.14
    success_rate: 0.9444
  - steps: 3768320
    learning_rate: 0.0003153523139189929
    ep_rew_mean: 332.1678
    ep_len_mean: 188.68
    success_rate: 0.9362
  - steps: 3784704
    learning_rate: 0.00031454951385967433
    ep_rew_mean: 338.7789
    ep_len_mean: 192.33
    success_rate: 0.9452
  - steps: 3801088
    learning_rate: 0.00031374668469652534
    ep_rew_mean: 342.8507
    ep_len_mean: 195.96
    success_rate: 0.9753
  - steps: 3817472
    learning_rate: 0.0003129438846372068
    ep_rew_mean: 347.9388
    ep_len_mean: 196.01
    success_rate: 0.9785
  - steps: 3833856
    learning_rate: 0.0003121410554740578
    ep_rew_mean: 347.3296
    ep_len_mean: 197.54
    success_rate: 0.9737
  - steps: 3850240
    learning_rate: 0.0003113382263109088
    ep_rew_mean: 347.7728
    ep_len_mean: 197.93
    success_rate: 0.9884
  - steps: 3866624
    learning_rate: 0.00031053542625159025
    ep_rew_mean: 322.7137
    ep_len_mean: 186.46
    success_rate: 0.9247
  - steps: 3883008
    learning_rate: 0.00030973259708844125
    ep_rew_mean: 332.3743
    ep_len_mean: 188.84
    success_rate: 0.9383
  - steps: 3899392
    learning_rate: 0.0003089297970291227
    ep_rew_mean: 349.7597
    ep_len_mean: 197.82
    success_rate: 0.9885
  - steps: 3915776
    learning_rate: 0.0003081269678659737
    ep_rew_mean: 335.8314
    ep_len_mean: 191.34
    success_rate: 0.9529
  - steps: 3932160
    learning_rate: 0.00030732416780665517
    ep_rew_mean: 352.5348
    ep_len_mean: 200.0
    success_rate: 0.9878
  - steps: 3948544
    learning_rate: 0.00030652133864350617
    ep_rew_mean: 339.2
    ep_len_mean: 193.57
    success_rate: 0.962
  - steps: 3964928
    learning_rate: 0.0003057185385841876
    ep_rew_mean: 330.5958
    ep_len_mean: 188.58
    success_rate: 0.9355
  - steps: 3981312
    learning_rate: 0.00030491570942103863
    ep_rew_mean: 338.2137
    ep_len_mean: 191.72
    success_rate: 0.9302
  - steps: 3997696
    learning_rate: 0.0003041129093617201
    ep_rew_mean: 335.921
    ep_len_mean: 190.87
    success_rate: 0.9474
  - steps: 4014080
    learning_rate: 0.0003033100801985711
    ep_rew_mean: 345.6231
    ep_len_mean: 196.04
    success_rate: 0.9674
  - steps: 4030464
    learning_rate: 0.0003025072510354221
    ep_rew_mean: 337.6229
    ep_len_mean: 192.33
    success_rate: 0.9462
  - steps: 4046848
    learning_rate: 0.00030170445097610354
    ep_rew_mean: 341.9946
    ep_len_mean: 194.6
    success_rate: 0.9706
  - steps: 4063232
    learning_rate: 0.00030090162181295455
    ep_rew_mean: 340.8549
    ep_len_mean: 193.65
    success_rate: 0.9647
  - steps: 4079616
    learning_rate: 0.000300098821753636
    ep_rew_mean: 342.1068
    ep_len_mean: 193.11
    success_rate: 0.9615
  - steps: 4096000
    learning_rate: 0.000299295992590487
    ep_rew_mean: 337.0583
    ep_len_mean: 191.78
    success_rate: 0.9552
  - steps: 4112384
    learning_rate: 0.00029849319253116846
    ep_rew_mean: 339.6378
    ep_len_mean: 192.34
    success_rate: 0.9556
  - steps: 4128768
    learning_rate: 0.00029769036336801946
    ep_rew_mean: 339.156
    ep_len_mean: 192.96
    success_rate: 0.9612
  - steps: 4145152
    learning_rate: 0.0002968875633087009
    ep_rew_mean: 334.868
    ep_len_mean: 191.62
    success_rate: 0.9531
  - steps: 4161536
    learning_rate: 0.0002960847341455519
    ep_rew_mean: 348.6546
    ep_len_mean: 196.01
    success_rate: 0.9773
  - steps: 4177920
    learning_rate: 0.0002952819340862334
    ep_rew_mean: 332.1174
    ep_len_mean: 189.1
    success_rate: 0.9381
  - steps: 4194304
    learning_rate: 0.0002944791049230844
    ep_rew_mean: 334.4605
    ep_len_mean: 190.22
    success_rate: 0.9459
  - steps: 4210688
    learning_rate: 0.0002936762757599354
    ep_rew_mean: 335.9066
    ep_len_mean: 190.99
    success_rate: 0.9383
  - steps: 4227072
    learning_rate: 0.00029287347570061684
    ep_rew_mean: 339.6852
    ep_len_mean: 192.45
    success_rate: 0.9574
  - steps: 4243456
    learning_rate: 0.00029207064653746784
    ep_rew_mean: 336.2104
    ep_len_mean: 191.65
    success_rate: 0.9405
  - steps: 4259840
    learning_rate: 0.0002912678464781493
    ep_rew_mean: 347.4086
    ep_len_mean: 195.56
    success_rate: 0.9747
  - steps: 4276224
    learning_rate: 0.0002904650173150003
    ep_rew_mean: 345.4887
    ep_len_mean: 195.87
    success_rate: 0.9775
  - steps: 4292608
    learning_rate: 0.00028966221725568175
    ep_rew_mean: 322.5606
    ep_len_mean: 184.49
    success_rate: 0.9121
  - steps: 4308992
    learning_rate: 0.00028885938809253275
    ep_rew_mean: 348.8817
    ep_len_mean: 197.78
    success_rate: 0.9872
  - steps: 4325376
    learning_rate: 0.0002880565880332142
    ep_rew_mean: 350.0359
    ep_len_mean: 197.86
    success_rate: 0.9882
  - steps: 4341760
    learning_rate: 0.0002872537588700652
    ep_rew_mean: 332.0138
    ep_len_mean: 188.04
    success_rate: 0.9348
  - steps: 4358144
    learning_rate: 0.0002864509297069162
    ep_rew_mean: 344.5162
    ep_len_mean: 195.12
    success_rate: 0.9722
  - steps: 4374528
    learning_rate: 0.00028564812964759767
    ep_rew_mean: 349.3584
    ep_len_mean: 195.91
    success_rate: 0.9767
  - steps: 4390912
    learning_rate: 0.00028484530048444867
    ep_rew_mean: 351.3471
    ep_len_mean: 198.16
    success_rate: 0.9889
  - steps: 4407296
    learning_rate: 0.00028404250042513013
    ep_rew_mean: 336.9764
    ep_len_mean: 192.36
    success_rate: 0.9583
  - steps: 4423680
    learning_rate: 0.00028323967126198113
    ep_rew_mean: 351.2073
    ep_len_mean: 197.92
    success_rate: 0.9889
  - steps: 4440064
    learning_rate: 0.0002824368712026626
    ep_rew_mean: 335.1513
    ep_len_mean: 190.59
    success_rate: 0.9479
  - steps: 4456448
    learning_rate: 0.0002816340420395136
    ep_rew_mean: 337.6966
    ep_len_mean: 190.59
    success_rate: 0.9467
  - steps: 4472832
    learning_rate: 0.00028083124198019505
    ep_rew_mean: 339.0922
    ep_len_mean: 193.43
    success_rate: 0.9639
  - steps: 4489216
    learning_rate: 0.00028002841281704605
    ep_rew_mean: 346.8999
    ep_len_mean: 196.24
    success_rate: 0.9789
  - steps: 4505600
    learning_rate: 0.0002792256127577275
    ep_rew_mean: 338.5373
    ep_len_mean: 189.9
    success_rate: 0.9315
  - steps: 4521984
    learning_rate: 0.0002784227835945785
    ep_rew_mean: 331.9045
    ep_len_mean: 189.96
    success_rate: 0.9468
  - steps: 4538368
    learning_rate: 0.0002776199544314295
    ep_rew_mean: 349.318
    ep_len_mean: 195.85
    success_rate: 0.978
  - steps: 4554752
    learning_rate: 0.00027681715437211096
    ep_rew_mean: 337.2048
    ep_len_mean: 190.21
    success_rate: 0.9315
  - steps: 4571136
    learning_rate: 0.00027601432520896196
    ep_rew_mean: 342.0404
    ep_len_mean: 194.0
    success_rate: 0.9667
  - steps: 4587520
    learning_rate: 0.0002752115251496434
    ep_rew_mean: 336.2395
    ep_len_mean: 189.82
    success_rate: 0.9444
  - steps: 4603904
    learning_rate: 0.0002744086959864944
    ep_rew_mean: 349.08
    ep_len_mean: 195.4
    success_rate: 0.9744
  - steps: 4620288
    learning_rate: 0.0002736058959271759
    ep_rew_mean: 356.0939
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4636672
    learning_rate: 0.0002728030667640269
    ep_rew_mean: 344.522
    ep_len_mean: 196.02
    success_rate: 0.9775
  - steps: 4653056
    learning_rate: 0.00027200026670470834
    ep_rew_mean: 349.0511
    ep_len_mean: 195.86
    success_rate: 0.9759
  - steps: 4669440
    learning_rate: 0.00027119743754155934
    ep_rew_mean: 339.798
    ep_len_mean: 193.41
    success_rate: 0.9634
  - steps: 4685824
    learning_rate: 0.0002703946374822408
    ep_rew_mean: 324.9348
    ep_len_mean: 184.69
    success_rate: 0.9043
  - steps: 4702208
    learning_rate: 0.0002695918083190918
    ep_rew_mean: 326.3457
    ep_len_mean: 185.99
    success_rate: 0.9222
  - steps: 4718592
    learning_rate: 0.0002687889791559428
    ep_rew_mean: 350.6319
    ep_len_mean: 197.71
    success_rate: 0.9867
  - steps: 4734976
    learning_rate: 0.00026798617909662426
    ep_rew_mean: 347.9944
    ep_len_mean: 197.83
    success_rate: 0.9885
  - steps: 4751360
    learning_rate: 0.00026718334993347526
    ep_rew_mean: 338.8163
    ep_len_mean: 191.99
    success_rate: 0.9333
  - steps: 4767744
    learning_rate: 0.0002663805498741567
    ep_rew_mean: 329.3251
    ep_len_mean: 185.48
    success_rate: 0.92
  - steps: 4784128
    learning_rate: 0.0002655777207110077
    ep_rew_mean: 332.9052
    ep_len_mean: 188.76
    success_rate: 0.9368
  - steps: 4800512
    learning_rate: 0.00026477492065168917
    ep_rew_mean: 341.2284
    ep_len_mean: 192.24
    success_rate: 0.9545
  - steps: 4816896
    learning_rate: 0.00026397209148854017
    ep_rew_mean: 338.0839
    ep_len_mean: 190.47
    success_rate: 0.9452
  - steps: 4833280
    learning_rate: 0.00026316929142922163
    ep_rew_mean: 346.5584
    ep_len_mean: 196.01
    success_rate: 0.9565
  - steps: 4849664
    learning_rate: 0.00026236646226607263
    ep_rew_mean: 336.3014
    ep_len_mean: 190.2
    success_rate: 0.9451
  - steps: 4866048
    learning_rate: 0.0002615636622067541
    ep_rew_mean: 325.8696
    ep_len_mean: 186.16
    success_rate: 0.9114
  - steps: 4882432
    learning_rate: 0.0002607608330436051
    ep_rew_mean: 356.5776
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4898816
    learning_rate: 0.0002599580038804561
    ep_rew_mean: 342.3895
    ep_len_mean: 194.13
    success_rate: 0.967
  - steps: 4915200
    learning_rate: 0.00025915520382113755
    ep_rew_mean: 342.4807
    ep_len_mean: 193.18
    success_rate: 0.962
  - steps: 4931584
    learning_rate: 0.00025835237465798855
    ep_rew_mean: 344.1012
    ep_len_mean: 193.94
    success_rate: 0.9663
  - steps: 4947968
    learning_rate: 0.00025754957459867
    ep_rew_mean: 356.6199
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4964352
    learning_rate: 0.000256746745435521
    ep_rew_mean: 320.5155
    ep_len_mean: 182.71
    success_rate: 0.9048
  - steps: 4980736
    learning_rate: 0.00025594394537620246
    ep_rew_mean: 351.7428
    ep_len_mean: 197.89
    success_rate: 0.9878
  - steps: 4997120
    learning_rate: 0.00025514111621305346
    ep_rew_mean: 350.8701
    ep_len_mean: 197.98
    success_rate: 0.9885
  - steps: 5013504
    learning_rate: 0.0002543383161537349
    ep_rew_mean: 339.4822
    ep_len_mean: 191.27
    success_rate: 0.9529
  - steps: 5029888
    learning_rate: 0.0002535354869905859
    ep_rew_mean: 340.5818
    ep_len_mean: 191.12
    success_rate: 0.95
  - steps: 5046272
    learning_rate: 0.0002527326578274369
    ep_rew_mean: 338.6578
    ep_len_mean: 191.69
    success_rate: 0.9412
  - steps: 5062656
    learning_rate: 0.0002519298577681184
    ep_rew_mean: 330.096
    ep_len_mean: 186.72
    success_rate: 0.9263
  - steps: 5079040
    learning_rate: 0.0002511270286049694
    ep_rew_mean: 356.5872
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5095424
    learning_rate: 0.00025032422854565084
    ep_rew_mean: 328.6534
    ep_len_mean: 186.57
    success_rate: 0.9247
  - steps: 5111808
    learning_rate: 0.00024952139938250184
    ep_rew_mean: 344.1812
    ep_len_mean: 193.85
    success_rate: 0.967
  - steps: 5128192
    learning_rate: 0.0002487185993231833
    ep_rew_mean: 345.1005
    ep_len_mean: 194.99
    success_rate: 0.9595
  - steps: 5144576
    learning_rate: 0.0002479157701600343
    ep_rew_mean: 338.5528
    ep_len_mean: 192.64
    success_rate: 0.9432
  - steps: 5160960
    learning_rate: 0.00024711297010071576
    ep_rew_mean: 349.7388
    ep_len_mean: 195.94
    success_rate: 0.9775
  - steps: 5177344
    learning_rate: 0.00024631014093756676
    ep_rew_mean: 313.7816
    ep_len_mean: 180.25
    success_rate: 0.8889
  - steps: 5193728
    learning_rate: 0.0002455073408782482
    ep_rew_mean: 333.0599
    ep_len_mean: 188.64
    success_rate: 0.9368
  - steps: 5210112
    learning_rate: 0.0002447045117150992
    ep_rew_mean: 340.4926
    ep_len_mean: 191.29
    success_rate: 0.9518
  - steps: 5226496
    learning_rate: 0.00024390169710386544
    ep_rew_mean: 334.3492
    ep_len_mean: 188.81
    success_rate: 0.9383
  - steps: 5242880
    learning_rate: 0.00024309888249263167
    ep_rew_mean: 335.7776
    ep_len_mean: 190.16
    success_rate: 0.9457
  - steps: 5259264
    learning_rate: 0.0002422960678813979
    ep_rew_mean: 341.7957
    ep_len_mean: 193.49
    success_rate: 0.9524
  - steps: 5275648
    learning_rate: 0.00024149325327016413
    ep_rew_mean: 341.218
    ep_len_mean: 193.3
    success_rate: 0.9634
  - steps: 5292032
    learning_rate: 0.00024069043865893036
    ep_rew_mean: 346.7427
    ep_len_mean: 195.57
    success_rate: 0.963
  - steps: 5308416
    learning_rate: 0.00023988760949578136
    ep_rew_mean: 344.73
    ep_len_mean: 194.13
    success_rate: 0.9565
  - steps: 5324800
    learning_rate: 0.0002390847948845476
    ep_rew_mean: 345.9739
    ep_len_mean: 192.75
    success_rate: 0.961
  - steps: 5341184
    learning_rate: 0.00023828198027331382
    ep_rew_mean: 342.9176
    ep_len_mean: 192.38
    success_rate: 0.957
  - steps: 5357568
    learning_rate: 0.00023747916566208005
    ep_rew_mean: 337.6744
    ep_len_mean: 190.09
    success_rate: 0.9333
  - steps: 5373952
    learning_rate: 0.00023667635105084628
    ep_rew_mean: 345.0216
    ep_len_mean: 193.18
    success_rate: 0.9615
  - steps: 5390336
    learning_rate: 0.0002358735364396125
    ep_rew_mean: 347.9177
    ep_len_mean: 195.64
    success_rate: 0.9744
  - steps: 5406720
    learning_rate: 0.00023507072182837874
    ep_rew_mean: 340.069
    ep_len_mean: 192.53
    success_rate: 0.9579
  - steps: 5423104
    learning_rate: 0.00023426790721714497
    ep_rew_mean: 343.3251
    ep_len_mean: 193.43
    success_rate: 0.9643
  - steps: 5439488
    learning_rate: 0.0002334650926059112
    ep_rew_mean: 336.381
    ep_len_mean: 190.46
    success_rate: 0.9474
  - steps: 5455872
    learning_rate: 0.00023266227799467742
    ep_rew_mean: 341.1133
    ep_len_mean: 192.32
    success_rate: 0.9355
  - steps: 5472256
    learning_rate: 0.00023185944883152843
    ep_rew_mean: 343.6688
    ep_len_mean: 195.58
    success_rate: 0.9535
  - steps: 5488640
    learning_rate: 0.00023105663422029465
    ep_rew_mean: 341.9688
    ep_len_mean: 195.03
    success_rate: 0.9718
  - steps: 5505024
    learning_rate: 0.00023025381960906088
    ep_rew_mean: 338.7018
    ep_len_mean: 191.07
    success_rate: 0.9495
  - steps: 5521408
    learning_rate: 0.0002294510049978271
    ep_rew_mean: 357.3022
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5537792
    learning_rate: 0.00022864819038659334
    ep_rew_mean: 344.5469
    ep_len_mean: 192.91
    success_rate: 0.96
  - steps: 5554176
    learning_rate: 0.00022784537577535957
    ep_rew_mean: 339.3114
    ep_len_mean: 190.65
    success_rate: 0.949
  - steps: 5570560
    learning_rate: 0.0002270425611641258
    ep_rew_mean: 343.1389
    ep_len_mean: 193.83
    success_rate: 0.9643
  - steps: 5586944
    learning_rate: 0.00022623974655289203
    ep_rew_mean: 347.1078
    ep_len_mean: 195.26
    success_rate: 0.974
  - steps: 5603328
    learning_rate: 0.00022543693194165826
    ep_rew_mean: 342.7261
    ep_len_mean: 194.06
    success_rate: 0.9667
  - steps: 5619712
    learning_rate: 0.0002246341173304245
    ep_rew_mean: 344.57
    ep_len_mean: 193.69
    success_rate: 0.9651
  - steps: 5636096
    learning_rate: 0.00022383130271919072
    ep_rew_mean: 351.1607
    ep_len_mean: 197.63
    success_rate: 0.9872
  - steps: 5652480
    learning_rate: 0.00022302847355604172
    ep_rew_mean: 333.925
    ep_len_mean: 187.6
    success_rate: 0.9302
  - steps: 5668864
    learning_rate: 0.00022222565894480795
    ep_rew_mean: 345.0992
    ep_len_mean: 193.7
    success_rate: 0.956
  - steps: 5685248
    learning_rate: 0.00022142284433357418
    ep_rew_mean: 344.429
    ep_len_mean: 193.04
    success_rate: 0.962
  - steps: 5701632
    learning_rate: 0.0002206200297223404
    ep_rew_mean: 348.2304
    ep_len_mean: 195.92
    success_rate: 0.9737
  - steps: 5718016
    learning_rate: 0.00021981721511110663
    ep_rew_mean: 352.812
    ep_len_mean: 198.17
    success_rate: 0.9694
  - steps: 5734400
    learning_rate: 0.00021901440049987286
    ep_rew_mean: 338.0384
    ep_len_mean: 192.1
    success_rate: 0.9577
  - steps: 5750784
    learning_rate: 0.0002182115858886391
    ep_rew_mean: 336.0643
    ep_len_mean: 190.1
    success_rate: 0.9438
  - steps: 5767168
    learning_rate: 0.00021740877127740532
    ep_rew_mean: 349.2642
    ep_len_mean: 196.13
    success_rate: 0.9796
  - steps: 5783552
    learning_rate: 0.00021660595666617155
    ep_rew_mean: 323.586
    ep_len_mean: 184.99
    success_rate: 0.9178
  - steps: 5799936
    learning_rate: 0.00021580314205493778
    ep_rew_mean: 358.0745
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5816320
    learning_rate: 0.00021500031289178878
    ep_rew_mean: 341.8784
    ep_len_mean: 193.0
    success_rate: 0.9608
  - steps: 5832704
    learning_rate: 0.000214197498280555
    ep_rew_mean: 347.9393
    ep_len_mean: 195.03
    success_rate: 0.974
  - steps: 5849088
    learning_rate: 0.00021339468366932124
    ep_rew_mean: 344.9893
    ep_len_mean: 194.93
    success_rate: 0.9722
  - steps: 5865472
    learning_rate: 0.00021259186905808747
    ep_rew_mean: 343.4973
    ep_len_mean: 192.75
    success_rate: 0.951
  - steps: 5881856
    learning_rate: 0.0002117890544468537
    ep_rew_mean: 352.7662
    ep_len_mean: 197.81
    success_rate: 0.988
  - steps: 5898240
    learning_rate: 0.00021098623983561993
    ep_rew_mean: 330.808
    ep_len_mean: 187.64
    success_rate: 0.9178
  - steps: 5914624
    learning_rate: 0.00021018342522438616
    ep_rew_mean: 355.7849
    ep_len_mean: 198.14
    success_rate: 0.9899
  - steps: 5931008
    learning_rate: 0.00020938061061315238
    ep_rew_mean: 338.1123
    ep_len_mean: 191.0
    success_rate: 0.9494
  - steps: 5947392
    learning_rate: 0.00020857779600191861
    ep_rew_mean: 345.438
    ep_len_mean: 193.06
    success_rate: 0.963
  - steps: 5963776
    learning_rate: 0.00020777498139068484
    ep_rew_mean: 351.3398
    ep_len_mean: 196.25
    success_rate: 0.9783
  - steps: 5980160
    learning_rate: 0.00020697216677945107
    ep_rew_mean: 339.6505
    ep_len_mean: 191.49
    success_rate: 0.9529
  - steps: 5996544
    learning_rate: 0.00020616933761630207
    ep_rew_mean: 353.3452
    ep_len_mean: 195.3
    success_rate: 0.974
  - steps: 6012928
    learning_rate: 0.0002053665230050683
    ep_rew_mean: 346.7698
    ep_len_mean: 195.93
    success_rate: 0.977
  - steps: 6029312
    learning_rate: 0.00020456370839383453
    ep_rew_mean: 333.7502
    ep_len_mean: 187.99
    success_rate: 0.9341
  - steps: 6045696
    learning_rate: 0.00020376089378260076
    ep_rew_mean: 337.6571
    ep_len_mean: 190.42
    success_rate: 0.9474
  - steps: 6062080
    learning_rate: 0.000202958079171367
    ep_rew_mean: 355.8076
    ep_len_mean: 197.93
    success_rate: 0.9885
  - steps: 6078464
    learning_rate: 0.00020215526456013322
    ep_rew_mean: 353.0
    ep_len_mean: 198.05
    success_rate: 0.989
  - steps: 6094848
    learning_rate: 0.00020135244994889945
    ep_rew_mean: 342.443
    ep_len_mean: 192.65
    success_rate: 0.9583
  - steps: 6111232
    learning_rate: 0.00020054963533766568
    ep_rew_mean: 351.9071
    ep_len_mean: 195.63
    success_rate: 0.9753
  - steps: 6127616
    learning_rate: 0.0001997468207264319
    ep_rew_mean: 337.7099
    ep_len_mean: 190.78
    success_rate: 0.9394
  - steps: 6144000
    learning_rate: 0.00019894400611519814
    ep_rew_mean: 341.8501
    ep_len_mean: 192.25
    success_rate: 0.9577
  - steps: 6160384
    learning_rate: 0.00019814117695204914
    ep_rew_mean: 344.5645
    ep_len_mean: 193.82
    success_rate: 0.9659
  - steps: 6176768
    learning_rate: 0.00019733836234081537
    ep_rew_mean: 352.4964
    ep_len_mean: 198.23
    success_rate: 0.9899
  - steps: 6193152
    learning_rate: 0.0001965355477295816
    ep_rew_mean: 332.9131
    ep_len_mean: 187.21
    success_rate: 0.9155
  - steps: 6209536
    learning_rate: 0.00019573273311834782
    ep_rew_mean: 340.893
    ep_len_mean: 193.15
    success_rate: 0.9625
  - steps: 6225920
    learning_rate: 0.00019492991850711405
    ep_rew_mean: 339.823
    ep_len_mean: 190.85
    success_rate: 0.9406
  - steps: 6242304
    learning_rate: 0.00019412710389588028
    ep_rew_mean: 339.7166
    ep_len_mean: 190.9
    success_rate: 0.9494
  - steps: 6258688
    learning_rate: 0.0001933242892846465
    ep_rew_mean: 347.546
    ep_len_mean: 193.04
    success_rate: 0.962
  - steps: 6275072
    learning_rate: 0.00019252147467341274
    ep_rew_mean: 347.0691
    ep_len_mean: 194.21
    success_rate: 0.9684
  - steps: 6291456
    learning_rate: 0.00019171866006217897
    ep_rew_mean: 351.7936
    ep_len_mean: 197.87
    success_rate: 0.988
  - steps: 6307840
    learning_rate: 0.0001909158454509452
    ep_rew_mean: 345.479
    ep_len_mean: 193.05
    success_rate: 0.9487
  - steps: 6324224
    learning_rate: 0.00019011303083971143
    ep_rew_mean: 335.1538
    ep_len_mean: 188.94
    success_rate: 0.9381
  - steps: 6340608
    learning_rate: 0.00018931020167656243
    ep_rew_mean: 334.0595
    ep_len_mean: 188.46
    success_rate: 0.9367
  - steps: 6356992
    learning_rate: 0.00018850738706532866
    ep_rew_mean: 346.9945
    ep_len_mean: 195.73
    success_rate: 0.9759
  - steps: 6373376
    learning_rate: 0.0001877045724540949
    ep_rew_mean: 340.4753
    ep_len_mean: 191.72
    success_rate: 0.9556
  - steps: 6389760
    learning_rate: 0.00018690175784286112
    ep_rew_mean: 351.1592
    ep_len_mean: 197.76
    success_rate: 0.9881
  - steps: 6406144
    learning_rate: 0.00018609894323162735
    ep_rew_mean: 346.6329
    ep_len_mean: 195.01
    success_rate: 0.974
  - steps: 6422528
    learning_rate: 0.00018529612862039357
    ep_rew_mean: 353.536
    ep_len_mean: 197.99
    success_rate: 0.9885
  - steps: 6438912
    learning_rate: 0.0001844933140091598
    ep_rew_mean: 343.9935
    ep_len_mean: 193.47
    success_rate: 0.9655
  - steps: 6455296
    learning_rate: 0.00018369049939792603
    ep_rew_mean: 350.333
    ep_len_mean: 194.91
    success_rate: 0.973
  - steps: 6471680
    learning_rate: 0.00018288768478669226
    ep_rew_mean: 352.6134
    ep_len_mean: 196.03
    success_rate: 0.9778
  - steps: 6488064
    learning_rate: 0.0001820848701754585
    ep_rew_mean: 346.1959
    ep_len_mean: 193.9
    success_rate: 0.9674
  - steps: 6504448
    learning_rate: 0.0001812820410123095
    ep_rew_mean: 353.8559
    ep_len_mean: 197.37
    success_rate: 0.9851
  - steps: 6520832
    learning_rate: 0.00018047922640107572
    ep_rew_mean: 358.4134
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 6537216
    learning_rate: 0.00017967641178984195
    ep_rew_mean: 343.4005
    ep_len_mean: 192.57
    success_rate: 0.949
  - steps: 6553600
    learning_rate: 0.00017887359717860818
    ep_rew_mean: 348.7995
    ep_len_mean: 195.06
    success_rate: 0.9718
  - steps: 6569984
    learning_rate: 0.0001780707825673744
    ep_rew_mean: 351.5397
    ep_len_mean: 197.72
    success_rate: 0.988
  - steps: 6586368
    learning_rate: 0.00017726796795614064
    ep_rew_mean: 339.8778
    ep_len_mean: 190.94
    success_rate: 0.951
  - steps: 6602752
    learning_rate: 0.00017646515334490687
    ep_rew_mean: 339.0615
    ep_len_mean: 190.3
    success_rate: 0.9474
  - steps: 6619136
    learning_rate: 0.0001756623387336731
    ep_rew_mean: 348.3699
    ep_len_mean: 195.04
    success_rate: 0.9737
  - steps: 6635520
    learning_rate: 0.00017485952412243932
    ep_rew_mean: 342.8772
    ep_len_mean: 192.64
    success_rate: 0.9495
  - steps: 6651904
    learning_rate: 0.00017405670951120555
    ep_rew_mean: 344.2778
    ep_len_mean: 193.39
    success_rate: 0.9634
  - steps: 6668288
    learning_rate: 0.00017325389489997178
    ep_rew_mean: 343.5811
    ep_len_mean: 195.16
    success_rate: 0.9737
  - steps: 6684672
    learning_rate: 0.00017245106573682278
    ep_rew_mean: 348.586
    ep_len_mean: 196.12
    success_rate: 0.9789
  - steps: 6701056
    learning_rate: 0.000171648251125589
    ep_rew_mean: 352.2704
    ep_len_mean: 197.76
    success_rate: 0.9878
  - steps: 6717440
    learning_rate: 0.00017084543651435524
    ep_rew_mean: 356.3417
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 6733824
    learning_rate: 0.00017004262190312147
    ep_rew_mean: 341.9647
    ep_len_mean: 192.28
    success_rate: 0.957
  - steps: 6750208
    learning_rate: 0.0001692398072918877
    ep_rew_mean: 337.2623
    ep_len_mean: 188.83
    success_rate: 0.939
  - steps: 6766592
    learning_rate: 0.00016843699268065393
    ep_rew_mean: 353.8925
    ep_len_mean: 197.95
    success_rate: 0.9765
  - steps: 6782976
    learning_rate: 0.00016763417806942016
    ep_rew_mean: 352.0285
    ep_len_mean: 197.62
    success_rate: 0.9872
  - steps: 6799360
    learning_rate: 0.0001668313634581864
    ep_rew_mean: 341.0431
    ep_len_mean: 192.04
    success_rate: 0.956
  - steps: 6815744
    learning_rate: 0.00016602854884695262
    ep_rew_mean: 336.5122
    ep_len_mean: 189.52
    success_rate: 0.9412
  - steps: 6832128
    learning_rate: 0.00016522573423571885
    ep_rew_mean: 337.8258
    ep_len_mean: 189.17
    success_rate: 0.9405
  - steps: 6848512
    learning_rate: 0.00016442290507256985
    ep_rew_mean: 349.7654
    ep_len_mean: 195.78
    success_rate: 0.9767
  - steps: 6864896
    learning_rate: 0.00016362009046133608
    ep_rew_mean: 358.6062
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 6881280
    learning_rate: 0.0001628172758501023
    ep_rew_mean: 337.2817
    ep_len_mean: 189.75
    success_rate: 0.9438
  - steps: 6897664
    learning_rate: 0.00016201446123886853
    ep_rew_mean: 341.0363
    ep_len_mean: 193.99
    success_rate: 0.9565
  - steps: 6914048
    learning_rate: 0.00016121164662763476
    ep_rew_mean: 331.0429
    ep_len_mean: 186.64
    success_rate: 0.9189
  - steps: 6930432
    learning_rate: 0.000160408832016401
    ep_rew_mean: 321.7375
    ep_len_mean: 182.81
    success_rate: 0.9059
  - steps: 6946816
    learning_rate: 0.00015960601740516722
    ep_rew_mean: 346.6551
    ep_len_mean: 196.36
    success_rate: 0.9697
  - steps: 6963200
    learning_rate: 0.00015880320279393345
    ep_rew_mean: 330.0056
    ep_len_mean: 186.65
    success_rate: 0.9241
  - steps: 6979584
    learning_rate: 0.00015800038818269968
    ep_rew_mean: 346.8572
    ep_len_mean: 193.0
    success_rate: 0.962
  - steps: 6995968
    learning_rate: 0.0001571975735714659
    ep_rew_mean: 353.3763
    ep_len_mean: 198.06
    success_rate: 0.9896
  - steps: 7012352
    learning_rate: 0.00015639475896023214
    ep_rew_mean: 347.503
    ep_len_mean: 195.53
    success_rate: 0.9747
  - steps: 7028736
    learning_rate: 0.00015559192979708314
    ep_rew_mean: 353.6858
    ep_len_mean: 197.64
    success_rate: 0.9868
  - steps: 7045120
    learning_rate: 0.00015478911518584937
    ep_rew_mean: 349.7982
    ep_len_mean: 195.91
    success_rate: 0.9787
  - steps: 7061504
    learning_rate: 0.0001539863005746156
    ep_rew_mean: 354.9741
    ep_len_mean: 197.81
    success_rate: 0.9877
  - steps: 7077888
    learning_rate: 0.00015318348596338183
    ep_rew_mean: 354.6378
    ep_len_mean: 197.57
    success_rate: 0.987
  - steps: 7094272
    learning_rate: 0.00015238067135214806
    ep_rew_mean: 344.2884
    ep_len_mean: 194.33
    success_rate: 0.9681
  - steps: 7110656
    learning_rate: 0.00015157785674091429
    ep_rew_mean: 354.1441
    ep_len_mean: 197.82
    success_rate: 0.9875
  - steps: 7127040
    learning_rate: 0.00015077504212968051
    ep_rew_mean: 343.2964
    ep_len_mean: 193.16
    success_rate: 0.962
  - steps: 7143424
    learning_rate: 0.00014997222751844674
    ep_rew_mean: 339.2487
    ep_len_mean: 191.98
    success_rate: 0.956
  - steps: 7159808
    learning_rate: 0.00014916941290721297
    ep_rew_mean: 339.8213
    ep_len_mean: 191.66
    success_rate: 0.9535
  - steps: 7176192
    learning_rate: 0.0001483665982959792
    ep_rew_mean: 333.7869
    ep_len_mean: 187.41
    success_rate: 0.9294
  - steps: 7192576
    learning_rate: 0.0001475637691328302
    ep_rew_mean: 347.1153
    ep_len_mean: 193.61
    success_rate: 0.9643
  - steps: 7208960
    learning_rate: 0.00014676095452159643
    ep_rew_mean: 333.3091
    ep_len_mean: 188.24
    success_rate: 0.9231
  - steps: 7225344
    learning_rate: 0.00014595813991036266
    ep_rew_mean: 344.5662
    ep_len_mean: 193.15
    success_rate: 0.962
  - steps: 7241728
    learning_rate: 0.0001451553252991289
    ep_rew_mean: 342.3197
    ep_len_mean: 192.2
    success_rate: 0.9565
  - steps: 7258112
    learning_rate: 0.00014435251068789512
    ep_rew_mean: 351.8681
    ep_len_mean: 195.45
    success_rate: 0.975
  - steps: 7274496
    learning_rate: 0.00014354969607666135
    ep_rew_mean: 344.9888
    ep_len_mean: 193.01
    success_rate: 0.963
  - steps: 7290880
    learning_rate: 0.00014274688146542758
    ep_rew_mean: 346.1374
    ep_len_mean: 193.95
    success_rate: 0.9565
  - steps: 7307264
    learning_rate: 0.0001419440668541938
    ep_rew_mean: 353.8308
    ep_len_mean: 197.75
    success_rate: 0.9881
  - steps: 7323648
    learning_rate: 0.00014114125224296004
    ep_rew_mean: 345.2306
    ep_len_mean: 194.59
    success_rate: 0.9718
  - steps: 7340032
    learning_rate: 0.00014033843763172626
    ep_rew_mean: 347.5613
    ep_len_mean: 193.8
    success_rate: 0.9655
  - steps: 7356416
    learning_rate: 0.0001395356230204925
    ep_rew_mean: 342.2753
    ep_len_mean: 192.43
    success_rate: 0.9579
  - steps: 7372800
    learning_rate: 0.0001387327938573435
    ep_rew_mean: 344.3954
    ep_len_mean: 192.94
    success_rate: 0.9615
  - steps: 7389184
    learning_rate: 0.00013792997924610972
    ep_rew_mean: 358.1494
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 7405568
    learning_rate: 0.00013712716463487595
    ep_rew_mean: 330.1073
    ep_len_mean: 186.46
    success_rate: 0.9271
  - steps: 7421952
    learning_rate: 0.00013632435002364218
    ep_rew_mean: 348.0922
    ep_len_mean: 195.34
    success_rate: 0.975
  - steps: 7438336
    learning_rate: 0.0001355215354124084
    ep_rew_mean: 327.9692
    ep_len_mean: 185.41
    success_rate: 0.907
  - steps: 7454720
    learning_rate: 0.00013471872080117464
    ep_rew_mean: 348.4029
    ep_len_mean: 194.12
    success_rate: 0.967
  - steps: 7471104
    learning_rate: 0.00013391590618994087
    ep_rew_mean: 338.5243
    ep_len_mean: 189.25
    success_rate: 0.9405
  - steps: 7487488
    learning_rate: 0.0001331130915787071
    ep_rew_mean: 346.0645
    ep_len_mean: 193.2
    success_rate: 0.963
  - steps: 7503872
    learning_rate: 0.00013231027696747333
    ep_rew_mean: 349.6138
    ep_len_mean: 196.0
    success_rate: 0.9778
  - steps: 7520256
    learning_rate: 0.00013150746235623956
    ep_rew_mean: 339.0802
    ep_len_mean: 191.08
    success_rate: 0.9529
  - steps: 7536640
    learning_rate: 0.00013070463319309056
    ep_rew_mean: 339.9886
    ep_len_mean: 190.99
    success_rate: 0.9487
  - steps: 7553024
    learning_rate: 0.0001299018185818568
    ep_rew_mean: 344.7414
    ep_len_mean: 192.07
    success_rate: 0.956
  - steps: 7569408
    learning_rate: 0.00012909900397062302
    ep_rew_mean: 345.3363
    ep_len_mean: 194.07
    success_rate: 0.9667
  - steps: 7585792
    learning_rate: 0.00012829618935938925
    ep_rew_mean: 353.4382
    ep_len_mean: 197.51
    success_rate: 0.9861
  - steps: 7602176
    learning_rate: 0.00012749337474815547
    ep_rew_mean: 327.7352
    ep_len_mean: 186.19
    success_rate: 0.9247
  - steps: 7618560
    learning_rate: 0.0001266905601369217
    ep_rew_mean: 351.1486
    ep_len_mean: 195.82
    success_rate: 0.978
  - steps: 7634944
    learning_rate: 0.00012588774552568793
    ep_rew_mean: 353.0349
    ep_len_mean: 197.18
    success_rate: 0.9851
  - steps: 7651328
    learning_rate: 0.00012508493091445416
    ep_rew_mean: 344.4418
    ep_len_mean: 192.3
    success_rate: 0.9583
  - steps: 7667712
    learning_rate: 0.0001242821163032204
    ep_rew_mean: 349.4079
    ep_len_mean: 195.8
    success_rate: 0.977
  - steps: 7684096
    learning_rate: 0.00012347930169198662
    ep_rew_mean: 346.7829
    ep_len_mean: 194.99
    success_rate: 0.973
  - steps: 7700480
    learning_rate: 0.00012267648708075285
    ep_rew_mean: 342.7619
    ep_len_mean: 192.47
    success_rate: 0.9579
  - steps: 7716864
    learning_rate: 0.00012187366519356146
    ep_rew_mean: 338.9073
    ep_len_mean: 190.0
    success_rate: 0.9457
  - steps: 7733248
    learning_rate: 0.0001210708505823277
    ep_rew_mean: 310.9842
    ep_len_mean: 175.76
    success_rate: 0.8649
  - steps: 7749632
    learning_rate: 0.00012026802869513631
    ep_rew_mean: 352.7039
    ep_len_mean: 195.79
    success_rate: 0.9767
  - steps: 7766016
    learning_rate: 0.00011946521408390254
    ep_rew_mean: 348.0679
    ep_len_mean: 194.48
    success_rate: 0.9684
  - steps: 7782400
    learning_rate: 0.00011866239947266877
    ep_rew_mean: 349.5414
    ep_len_mean: 195.41
    success_rate: 0.9737
  - steps: 7798784
    learning_rate: 0.000117859584861435
    ep_rew_mean: 336.1978
    ep_len_mean: 189.3
    success_rate: 0.9419
  - steps: 7815168
    learning_rate: 0.00011705677025020123
    ep_rew_mean: 349.1576
    ep_len_mean: 193.85
    success_rate: 0.9674
  - steps: 7831552
    learning_rate: 0.00011625394836300984
    ep_rew_mean: 335.7282
    ep_len_mean: 188.95
    success_rate: 0.939
  - steps: 7847936
    learning_rate: 0.00011545113375177607
    ep_rew_mean: 341.4209
    ep_len_mean: 191.39
    success_rate: 0.9518
  - steps: 7864320
    learning_rate: 0.0001146483191405423
    ep_rew_mean: 343.9661
    ep_len_mean: 192.12
    success_rate: 0.9565
  - steps: 7880704
    learning_rate: 0.00011384550452930853
    ep_rew_mean: 350.8258
    ep_len_mean: 195.37
    success_rate: 0.9753
  - steps: 7897088
    learning_rate: 0.00011304268991807476
    ep_rew_mean: 338.4172
    ep_len_mean: 191.04
    success_rate: 0.9506
  - steps: 7913472
    learning_rate: 0.00011223987530684099
    ep_rew_mean: 342.4774
    ep_len_mean: 192.34
    success_rate: 0.956
  - steps: 7929856
    learning_rate: 0.0001114370534196496
    ep_rew_mean: 340.6714
    ep_len_mean: 191.42
    success_rate: 0.9529
  - steps: 7946240
    learning_rate: 0.00011063423880841583
    ep_rew_mean: 334.0718
    ep_len_mean: 188.18
    success_rate: 0.9324
  - steps: 7962624
    learning_rate: 0.00010983142419718206
    ep_rew_mean: 344.1045
    ep_len_mean: 192.91
    success_rate: 0.96
  - steps: 7979008
    learning_rate: 0.00010902860958594829
    ep_rew_mean: 349.8704
    ep_len_mean: 195.79
    success_rate: 0.9762
  - steps: 7995392
    learning_rate: 0.00010822579497471452
    ep_rew_mean: 342.3252
    ep_len_mean: 191.84
    success_rate: 0.9559
  - steps: 8011776
    learning_rate: 0.00010742297308752313
    ep_rew_mean: 351.7036
    ep_len_mean: 196.0
    success_rate: 0.9794
  - steps: 8028160
    learning_rate: 0.00010662015847628936
    ep_rew_mean: 345.04
    ep_len_mean: 193.87
    success_rate: 0.9551
  - steps: 8044544
    learning_rate: 0.00010581734386505559
    ep_rew_mean: 343.1659
    ep_len_mean: 191.97
    success_rate: 0.9559
  - steps: 8060928
    learning_rate: 0.00010501452925382182
    ep_rew_mean: 338.9911
    ep_len_mean: 190.86
    success_rate: 0.9412
  - steps: 8077312
    learning_rate: 0.00010421171464258805
    ep_rew_mean: 351.999
    ep_len_mean: 195.68
    success_rate: 0.9773
  - steps: 8093696
    learning_rate: 0.00010340889275539666
    ep_rew_mean: 343.5744
    ep_len_mean: 191.97
    success_rate: 0.9565
  - steps: 8110080
    learning_rate: 0.0001026060781441629
    ep_rew_mean: 349.1887
    ep_len_mean: 196.18
    success_rate: 0.9792
  - steps: 8126464
    learning_rate: 0.00010180326353292912
    ep_rew_mean: 356.4058
    ep_len_mean: 197.95
    success_rate: 0.989
  - steps: 8142848
    learning_rate: 0.00010100044892169535
    ep_rew_mean: 334.1328
    ep_len_mean: 188.98
    success_rate: 0.9394
  - steps: 8159232
    learning_rate: 0.00010019763431046158
    ep_rew_mean: 344.2684
    ep_len_mean: 194.02
    success_rate: 0.9659
  - steps: 8175616
    learning_rate: 9.93948124232702e-05
    ep_rew_mean: 352.6512
    ep_len_mean: 196.18
    success_rate: 0.9789
  - steps: 8192000
    learning_rate: 9.859199781203642e-05
    ep_rew_mean: 345.1624
    ep_len_mean: 193.22
    success_rate: 0.9605
  - steps: 8208384
    learning_rate: 9.778918320080265e-05
    ep_rew_mean: 353.6407
    ep_len_mean: 197.7
    success_rate: 0.988
  - steps: 8224768
    learning_rate: 9.698636858956888e-05
    ep_rew_mean: 335.8297
    ep_len_mean: 188.47
    success_rate: 0.9355
  - steps: 8241152
    learning_rate: 9.618355397833511e-05
    ep_rew_mean: 352.7445
    ep_len_mean: 195.21
    success_rate: 0.974
  - steps: 8257536
    learning_rate: 9.538073936710134e-05
    ep_rew_mean: 340.2077
    ep_len_mean: 190.82
    success_rate: 0.9367
  - steps: 8273920
    learning_rate: 9.457791747990996e-05
    ep_rew_mean: 339.7713
    ep_len_mean: 190.38
    success_rate: 0.9485
  - steps: 8290304
    learning_rate: 9.377510286867619e-05
    ep_rew_mean: 339.2329
    ep_len_mean: 191.1
    success_rate: 0.9524
  - steps: 8306688
    learning_rate: 9.297228825744241e-05
    ep_rew_mean: 345.4968
    ep_len_mean: 193.05
    success_rate: 0.9605
  - steps: 8323072
    learning_rate: 9.216947364620864e-05
    ep_rew_mean: 333.622
    ep_len_mean: 189.03
    success_rate: 0.9286
  - steps: 8339456
    learning_rate: 9.136665903497487e-05
    ep_rew_mean: 335.4307
    ep_len_mean: 188.87
    success_rate: 0.9405
  - steps: 8355840
    learning_rate: 9.056383714778349e-05
    ep_rew_mean: 342.4012
    ep_len_mean: 192.46
    success_rate: 0.9583
  - steps: 8372224
    learning_rate: 8.976102253654972e-05
    ep_rew_mean: 357.0389
    ep_len_mean: 198.21
    success_rate: 0.9903
  - steps: 8388608
    learning_rate: 8.895820792531595e-05
    ep_rew_mean: 344.876
    ep_len_mean: 193.13
    success_rate: 0.9634
  - steps: 8404992
    learning_rate: 8.815539331408218e-05
    ep_rew_mean: 354.9157
    ep_len_mean: 197.22
    success_rate: 0.9851
  - steps: 8421376
    learning_rate: 8.73525787028484e-05
    ep_rew_mean: 330.7882
    ep_len_mean: 186.53
    success_rate: 0.9231
  - steps: 8437760
    learning_rate: 8.654975681565702e-05
    ep_rew_mean: 337.6676
    ep_len_mean: 190.2
    success_rate: 0.9432
  - steps: 8454144
    learning_rate: 8.574694220442325e-05
    ep_rew_mean: 340.9838
    ep_len_mean: 190.12
    success_rate: 0.942
  - steps: 8470528
    learning_rate: 8.494412759318948e-05
    ep_rew_mean: 347.3992
    ep_len_mean: 192.51
    success_rate: 0.9592
  - steps: 8486912
    learning_rate: 8.414131298195571e-05
    ep_rew_mean: 337.3292
    ep_len_mean: 189.88
    success_rate: 0.9451
  - steps: 8503296
    learning_rate: 8.333849837072194e-05
    ep_rew_mean: 323.7607
    ep_len_mean: 183.31
    success_rate: 0.9054
  - steps: 8519680
    learning_rate: 8.253567648353055e-05
    ep_rew_mean: 345.5653
    ep_len_mean: 194.48
    success_rate: 0.9583
  - steps: 8536064
    learning_rate: 8.173286187229678e-05
    ep_rew_mean: 337.64
    ep_len_mean: 189.81
    success_rate: 0.9444
  - steps: 8552448
    learning_rate: 8.093004726106301e-05
    ep_rew_mean: 337.3888
    ep_len_mean: 188.42
    success_rate: 0.9324
  - steps: 8568832
    learning_rate: 8.012723264982924e-05
    ep_rew_mean: 359.7162
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 8585216
    learning_rate: 7.932441803859547e-05
    ep_rew_mean: 330.3011
    ep_len_mean: 185.25
    success_rate: 0.9175
  - steps: 8601600
    learning_rate: 7.85216034273617e-05
    ep_rew_mean: 343.2796
    ep_len_mean: 193.04
    success_rate: 0.95
  - steps: 8617984
    learning_rate: 7.771878154017031e-05
    ep_rew_mean: 338.9193
    ep_len_mean: 190.47
    success_rate: 0.95
  - steps: 8634368
    learning_rate: 7.691596692893654e-05
    ep_rew_mean: 348.0226
    ep_len_mean: 194.06
    success_rate: 0.9684
  - steps: 8650752
    learning_rate: 7.611315231770277e-05
    ep_rew_mean: 334.9703
    ep_len_mean: 188.75
    success_rate: 0.9375
  - steps: 8667136
    learning_rate: 7.5310337706469e-05
    ep_rew_mean: 349.5133
    ep_len_mean: 195.52
    success_rate: 0.9747
  - steps: 8683520
    learning_rate: 7.450752309523523e-05
    ep_rew_mean: 347.6133
    ep_len_mean: 194.46
    success_rate: 0.9691
  - steps: 8699904
    learning_rate: 7.370470120804384e-05
    ep_rew_mean: 320.6182
    ep_len_mean: 180.84
    success_rate: 0.8916
  - steps: 8716288
    learning_rate: 7.290188659681007e-05
    ep_rew_mean: 343.8958
    ep_len_mean: 193.36
    success_rate: 0.9625
  - steps: 8732672
    learning_rate: 7.20990719855763e-05
    ep_rew_mean: 325.3628
    ep_len_mean: 183.21
    success_rate: 0.9082
  - steps: 8749056
    learning_rate: 7.129625737434253e-05
    ep_rew_mean: 343.4838
    ep_len_mean: 191.6
    success_rate: 0.9412
  - steps: 8765440
    learning_rate: 7.049344276310876e-05
    ep_rew_mean: 345.6417
    ep_len_mean: 192.89
    success_rate: 0.9474
  - steps: 8781824
    learning_rate: 6.969062087591738e-05
    ep_rew_mean: 344.349
    ep_len_mean: 192.62
    success_rate: 0.9596
  - steps: 8798208
    learning_rate: 6.88878062646836e-05
    ep_rew_mean: 354.6358
    ep_len_mean: 197.82
    success_rate: 0.9878
  - steps: 8814592
    learning_rate: 6.808499165344983e-05
    ep_rew_mean: 352.6188
    ep_len_mean: 197.28
    success_rate: 0.9853
  - steps: 8830976
    learning_rate: 6.728217704221606e-05
    ep_rew_mean: 354.1155
    ep_len_mean: 196.26
    success_rate: 0.9789
  - steps: 8847360
    learning_rate: 6.647936243098229e-05
    ep_rew_mean: 330.6704
    ep_len_mean: 186.02
    success_rate: 0.9213
  - steps: 8863744
    learning_rate: 6.56765405437909e-05
    ep_rew_mean: 343.3737
    ep_len_mean: 190.79
    success_rate: 0.9481
  - steps: 8880128
    learning_rate: 6.487372593255714e-05
    ep_rew_mean: 334.2562
    ep_len_mean: 188.35
    success_rate: 0.9355
  - steps: 8896512
    learning_rate: 6.407091132132336e-05
    ep_rew_mean: 347.2393
    ep_len_mean: 193.71
    success_rate: 0.9651
  - steps: 8912896
    learning_rate: 6.32680967100896e-05
    ep_rew_mean: 337.1244
    ep_len_mean: 190.0
    success_rate: 0.939
  - steps: 8929280
    learning_rate: 6.246528209885582e-05
    ep_rew_mean: 339.8772
    ep_len_mean: 191.71
    success_rate: 0.9535
  - steps: 8945664
    learning_rate: 6.166246748762205e-05
    ep_rew_mean: 342.9615
    ep_len_mean: 191.92
    success_rate: 0.9565
  - steps: 8962048
    learning_rate: 6.0859649238409474e-05
    ep_rew_mean: 329.8286
    ep_len_mean: 188.68
    success_rate: 0.9259
  - steps: 8978432
    learning_rate: 6.0056830989196897e-05
    ep_rew_mean: 336.3867
    ep_len_mean: 187.06
    success_rate: 0.931
  - steps: 8994816
    learning_rate: 5.9254016377963126e-05
    ep_rew_mean: 350.4343
    ep_len_mean: 195.99
    success_rate: 0.978
  - steps: 9011200
    learning_rate: 5.8451201766729355e-05
    ep_rew_mean: 349.5917
    ep_len_mean: 195.34
    success_rate: 0.975
  - steps: 9027584
    learning_rate: 5.764838351751678e-05
    ep_rew_mean: 336.5902
    ep_len_mean: 188.48
    success_rate: 0.9367
  - steps: 9043968
    learning_rate: 5.6845568906283006e-05
    ep_rew_mean: 341.5312
    ep_len_mean: 190.32
    success_rate: 0.9468
  - steps: 9060352
    learning_rate: 5.604275065707043e-05
    ep_rew_mean: 354.6758
    ep_len_mean: 197.65
    success_rate: 0.975
  - steps: 9076736
    learning_rate: 5.523993604583666e-05
    ep_rew_mean: 340.8266
    ep_len_mean: 191.44
    success_rate: 0.9506
  - steps: 9093120
    learning_rate: 5.4437121434602886e-05
    ep_rew_mean: 320.5603
    ep_len_mean: 180.83
    success_rate: 0.8835
  - steps: 9109504
    learning_rate: 5.363430318539031e-05
    ep_rew_mean: 332.8337
    ep_len_mean: 186.69
    success_rate: 0.9286
  - steps: 9125888
    learning_rate: 5.283148857415654e-05
    ep_rew_mean: 340.554
    ep_len_mean: 192.68
    success_rate: 0.9589
  - steps: 9142272
    learning_rate: 5.202867032494396e-05
    ep_rew_mean: 338.563
    ep_len_mean: 188.95
    success_rate: 0.9394
  - steps: 9158656
    learning_rate: 5.122585571371019e-05
    ep_rew_mean: 341.517
    ep_len_mean: 190.17
    success_rate: 0.9432
  - steps: 9175040
    learning_rate: 5.042304110247642e-05
    ep_rew_mean: 351.7812
    ep_len_mean: 194.87
    success_rate: 0.9718
  - steps: 9191424
    learning_rate: 4.962022285326384e-05
    ep_rew_mean: 343.4576
    ep_len_mean: 190.89
    success_rate: 0.9495
  - steps: 9207808
    learning_rate: 4.881740824203007e-05
    ep_rew_mean: 349.3372
    ep_len_mean: 193.75
    success_rate: 0.9647
  - steps: 9224192
    learning_rate: 4.80145936307963e-05
    ep_rew_mean: 349.2659
    ep_len_mean: 194.71
    success_rate: 0.9714
  - steps: 9240576
    learning_rate: 4.721177538158372e-05
    ep_rew_mean: 333.8115
    ep_len_mean: 186.91
    success_rate: 0.9271
  - steps: 9256960
    learning_rate: 4.640896077034995e-05
    ep_rew_mean: 347.3015
    ep_len_mean: 194.24
    success_rate: 0.9659
  - steps: 9273344
    learning_rate: 4.560614252113737e-05
    ep_rew_mean: 341.5849
    ep_len_mean: 190.7
    success_rate: 0.9494
  - steps: 9289728
    learning_rate: 4.48033279099036e-05
    ep_rew_mean: 340.0795
    ep_len_mean: 191.33
    success_rate: 0.9529
  - steps: 9306112
    learning_rate: 4.400051329866983e-05
    ep_rew_mean: 345.4337
    ep_len_mean: 192.56
    success_rate: 0.9579
  - steps: 9322496
    learning_rate: 4.319769504945725e-05
    ep_rew_mean: 326.1054
    ep_len_mean: 183.55
    success_rate: 0.907
  - steps: 9338880
    learning_rate: 4.239488043822348e-05
    ep_rew_mean: 329.0198
    ep_len_mean: 185.34
    success_rate: 0.9157
  - steps: 9355264
    learning_rate: 4.15920621890109e-05
    ep_rew_mean: 352.5714
    ep_len_mean: 196.0
    success_rate: 0.9787
  - steps: 9371648
    learning_rate: 4.078924757777713e-05
    ep_rew_mean: 340.5679
    ep_len_mean: 190.39
    success_rate: 0.9467
  - steps: 9388032
    learning_rate: 3.998643296654336e-05
    ep_rew_mean: 340.6271
    ep_len_mean: 191.44
    success_rate: 0.9506
  - steps: 9404416
    learning_rate: 3.9183614717330784e-05
    ep_rew_mean: 352.8554
    ep_len_mean: 196.29
    success_rate: 0.9798
  - steps: 9420800
    learning_rate: 3.838080010609701e-05
    ep_rew_mean: 331.8801
    ep_len_mean: 186.41
    success_rate: 0.9241
  - steps: 9437184
    learning_rate: 3.757798549486324e-05
    ep_rew_mean: 333.5976
    ep_len_mean: 186.4
    success_rate: 0.925
  - steps: 9453568
    learning_rate: 3.6775167245650664e-05
    ep_rew_mean: 344.6838
    ep_len_mean: 194.69
    success_rate: 0.97
  - steps: 9469952
    learning_rate: 3.597235263441689e-05
    ep_rew_mean: 342.4261
    ep_len_mean: 192.83
    success_rate: 0.961
  - steps: 9486336
    learning_rate: 3.5169534385204315e-05
    ep_rew_mean: 330.5379
    ep_len_mean: 186.49
    success_rate: 0.9231
  - steps: 9502720
    learning_rate: 3.4366719773970544e-05
    ep_rew_mean: 333.9398
    ep_len_mean: 188.38
    success_rate: 0.9327
  - steps: 9519104
    learning_rate: 3.3563905162736773e-05
    ep_rew_mean: 333.0198
    ep_len_mean: 188.53
    success_rate: 0.9375
  - steps: 9535488
    learning_rate: 3.2761086913524196e-05
    ep_rew_mean: 335.2579
    ep_len_mean: 188.7
    success_rate: 0.9342
  - steps: 9551872
    learning_rate: 3.1958272302290425e-05
    ep_rew_mean: 343.309
    ep_len_mean: 192.53
    success_rate: 0.96
  - steps: 9568256
    learning_rate: 3.1155457691056654e-05
    ep_rew_mean: 352.2419
    ep_len_mean: 195.42
    success_rate: 0.9747
  - steps: 9584640
    learning_rate: 3.0352639441844076e-05
    ep_rew_mean: 343.2934
    ep_len_mean: 190.8
    success_rate: 0.9494
  - steps: 9601024
    learning_rate: 2.9549824830610305e-05
    ep_rew_mean: 352.3522
    ep_len_mean: 196.11
    success_rate: 0.9794
  - steps: 9617408
    learning_rate: 2.874700840038713e-05
    ep_rew_mean: 326.6136
    ep_len_mean: 184.18
    success_rate: 0.9101
  - steps: 9633792
    learning_rate: 2.7944191970163956e-05
    ep_rew_mean: 357.7026
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 9650176
    learning_rate: 2.7141375539940782e-05
    ep_rew_mean: 342.8391
    ep_len_mean: 192.22
    success_rate: 0.9468
  - steps: 9666560
    learning_rate: 2.6338559109717607e-05
    ep_rew_mean: 349.8743
    ep_len_mean: 193.9
    success_rate: 0.967
  - steps: 9682944
    learning_rate: 2.5535744498483837e-05
    ep_rew_mean: 350.9078
    ep_len_mean: 195.08
    success_rate: 0.973
  - steps: 9699328
    learning_rate: 2.4732928068260662e-05
    ep_rew_mean: 340.1796
    ep_len_mean: 189.44
    success_rate: 0.9412
  - steps: 9715712
    learning_rate: 2.3930111638037488e-05
    ep_rew_mean: 339.2939
    ep_len_mean: 189.23
    success_rate: 0.9406
  - steps: 9732096
    learning_rate: 2.3127295207814313e-05
    ep_rew_mean: 335.4178
    ep_len_mean: 188.58
    success_rate: 0.9342
  - steps: 9748480
    learning_rate: 2.2324480596580543e-05
    ep_rew_mean: 322.179
    ep_len_mean: 181.37
    success_rate: 0.8966
  - steps: 9764864
    learning_rate: 2.1521664166357368e-05
    ep_rew_mean: 335.4463
    ep_len_mean: 189.24
    success_rate: 0.9406
  - steps: 9781248
    learning_rate: 2.0718847736134194e-05
    ep_rew_mean: 357.057
    ep_len_mean: 197.6
    success_rate: 0.9857
  - steps: 9797632
    learning_rate: 1.991603130591102e-05
    ep_rew_mean: 349.7296
    ep_len_mean: 195.71
    success_rate: 0.9756
  - steps: 9814016
    learning_rate: 1.911321669467725e-05
    ep_rew_mean: 350.9471
    ep_len_mean: 196.25
    success_rate: 0.9789
  - steps: 9830400
    learning_rate: 1.8310400264454074e-05
    ep_rew_mean: 360.8681
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 9846784
    learning_rate: 1.75075838342309e-05
    ep_rew_mean: 341.4169
    ep_len_mean: 190.47
    success_rate: 0.9494
  - steps: 9863168
    learning_rate: 1.6704767404007725e-05
    ep_rew_mean: 335.9381
    ep_len_mean: 187.71
    success_rate: 0.932
  - steps: 9879552
    learning_rate: 1.5901952792773955e-05
    ep_rew_mean: 326.0378
    ep_len_mean: 182.82
    success_rate: 0.9024
  - steps: 9895936
    learning_rate: 1.509913636255078e-05
    ep_rew_mean: 354.8817
    ep_len_mean: 197.47
    success_rate: 0.9857
  - steps: 9912320
    learning_rate: 1.4296319932327606e-05
    ep_rew_mean: 333.963
    ep_len_mean: 187.02
    success_rate: 0.9293
  - steps: 9928704
    learning_rate: 1.3493504411599133e-05
    ep_rew_mean: 336.8284
    ep_len_mean: 189.9
    success_rate: 0.9419
  - steps: 9945088
    learning_rate: 1.2690687981375959e-05
    ep_rew_mean: 331.5973
    ep_len_mean: 186.07
    success_rate: 0.925
  - steps: 9961472
    learning_rate: 1.1887871551152784e-05
    ep_rew_mean: 352.3378
    ep_len_mean: 195.82
    success_rate: 0.9778
  - steps: 9977856
    learning_rate: 1.1085056030424312e-05
    ep_rew_mean: 339.049
    ep_len_mean: 188.04
    success_rate: 0.9341
  - steps: 9994240
    learning_rate: 1.0282239600201137e-05
    ep_rew_mean: 344.9868
    ep_len_mean: 193.23
    success_rate: 0.962
  - steps: 10010624
    learning_rate: 9.999999747378752e-06
    ep_rew_mean: 346.3479
    ep_len_mean: 194.03
    success_rate: 0.9655
  criterion_met_at_steps: 2605056
  criterion_eval_seconds: 38.61
  train_seconds_without_eval: 187.4
  criterion_history:
  - success:
      nominal: 0.0
      wind2: 0.0
    passed: false
    train_seconds: 3.92
    timesteps: 212992
  - success:
      nominal: 0.00390625
      wind2: 0.0078125
    passed: false
    train_seconds: 7.61
    timesteps: 409600
  - success:
      nominal: 0.1328125
      wind2: 0.12890625
    passed: false
    train_seconds: 11.17
    timesteps: 606208
  - success:
      nominal: 0.22265625
      wind2: 0.14453125
    passed: false
    train_seconds: 14.81
    timesteps: 802816
  - success:
      nominal: 0.4453125
      wind2: 0.3203125
    passed: false
    train_seconds: 18.66
    timesteps: 1015808
  - success:
      nominal: 0.49609375
      wind2: 0.5
    passed: false
    train_seconds: 22.26
    timesteps: 1212416
  - success:
      nominal: 0.76953125
      wind2: 0.73828125
    passed: false
    train_seconds: 25.88
    timesteps: 1409024
  - success:
      nominal: 0.91796875
      wind2: 0.9140625
    passed: false
    train_seconds: 29.6
    timesteps: 1605632
  - success:
      nominal: 0.98828125
      wind2: 0.91796875
    passed: false
    train_seconds: 33.26
    timesteps: 1802240
  - success:
      nominal: 0.9921875
      wind2: 0.88671875
    passed: false
    train_seconds: 37.39
    timesteps: 2015232
  - success:
      nominal: 1.0
      wind2: 0.9375
    passed: false
    train_seconds: 41.04
    timesteps: 2211840
  - success:
      nominal: 1.0
      wind2: 0.98046875
    passed: false
    confirm:
      nominal: 1.0
      wind2: 0.984
    train_seconds: 44.71
    timesteps: 2408448
  - success:
      nominal: 1.0
      wind2: 0.99609375
    passed: true
    confirm:
      nominal: 1.0
      wind2: 0.995
    train_seconds: 48.36
    timesteps: 2605056
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 52.04
    timesteps: 2801664
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 55.98
    timesteps: 3014656
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 59.55
    timesteps: 3211264
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 63.21
    timesteps: 3407872
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 66.81
    timesteps: 3604480
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 70.38
    timesteps: 3801088
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 74.32
    timesteps: 4014080
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 77.95
    timesteps: 4210688
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 81.61
    timesteps: 4407296
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 85.22
    timesteps: 4603904
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 88.82
    timesteps: 4800512
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 92.78
    timesteps: 5013504
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 96.35
    timesteps: 5210112
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 99.97
    timesteps: 5406720
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 103.65
    timesteps: 5603328
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 107.72
    timesteps: 5816320
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 111.45
    timesteps: 6012928
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 115.1
    timesteps: 6209536
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 118.98
    timesteps: 6406144
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 122.64
    timesteps: 6602752
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 126.72
    timesteps: 6815744
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 130.47
    timesteps: 7012352
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 134.24
    timesteps: 7208960
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 137.92
    timesteps: 7405568
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 141.6
    timesteps: 7602176
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 145.71
    timesteps: 7815168
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 149.42
    timesteps: 8011776
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 153.12
    timesteps: 8208384
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 156.78
    timesteps: 8404992
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 160.43
    timesteps: 8601600
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 164.42
    timesteps: 8814592
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 168.3
    timesteps: 9011200
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 171.97
    timesteps: 9207808
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 175.63
    timesteps: 9404416
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 179.34
    timesteps: 9601024
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 183.47
    timesteps: 9814016
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 187.37
    timesteps: 10010624
