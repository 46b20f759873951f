timesteps: 6000000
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
  - 8.0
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
    timesteps: null
    seed: 2
    num_envs: null
    out: /tmp/exp/ship_s2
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
  env_steps: 6012928
  wall_seconds: 412.87
  env_steps_per_second: 14563.8
  rollout_seconds: 38.42
  update_seconds: 253.51
  history:
  - steps: 16384
    learning_rate: 0.0004986619460396469
    ep_rew_mean: -25.3471
    ep_len_mean: 24.69
    success_rate: 0.0
  - steps: 32768
    learning_rate: 0.000497323926538229
    ep_rew_mean: -27.0731
    ep_len_mean: 28.7
    success_rate: 0.0
  - steps: 49152
    learning_rate: 0.0004959859070368111
    ep_rew_mean: -27.6833
    ep_len_mean: 29.16
    success_rate: 0.0
  - steps: 65536
    learning_rate: 0.0004946478875353932
    ep_rew_mean: -28.6054
    ep_len_mean: 29.76
    success_rate: 0.0
  - steps: 81920
    learning_rate: 0.0004933098680339754
    ep_rew_mean: -27.407
    ep_len_mean: 28.61
    success_rate: 0.0
  - steps: 98304
    learning_rate: 0.0004919718485325575
    ep_rew_mean: -29.8489
    ep_len_mean: 31.51
    success_rate: 0.0
  - steps: 114688
    learning_rate: 0.0004906338290311396
    ep_rew_mean: -28.2552
    ep_len_mean: 29.74
    success_rate: 0.0
  - steps: 131072
    learning_rate: 0.0004892958095297217
    ep_rew_mean: -29.7622
    ep_len_mean: 30.05
    success_rate: 0.0
  - steps: 147456
    learning_rate: 0.0004879577609244734
    ep_rew_mean: -28.4407
    ep_len_mean: 29.78
    success_rate: 0.0
  - steps: 163840
    learning_rate: 0.00048661974142305553
    ep_rew_mean: -27.705
    ep_len_mean: 30.82
    success_rate: 0.0
  - steps: 180224
    learning_rate: 0.0004852816928178072
    ep_rew_mean: -27.2903
    ep_len_mean: 30.1
    success_rate: 0.0
  - steps: 196608
    learning_rate: 0.0004839436733163893
    ep_rew_mean: -28.4417
    ep_len_mean: 31.12
    success_rate: 0.0
  - steps: 212992
    learning_rate: 0.00048260565381497145
    ep_rew_mean: -26.2901
    ep_len_mean: 29.58
    success_rate: 0.0
  - steps: 229376
    learning_rate: 0.00048126763431355357
    ep_rew_mean: -27.1818
    ep_len_mean: 30.36
    success_rate: 0.0
  - steps: 245760
    learning_rate: 0.00047992958570830524
    ep_rew_mean: -29.9095
    ep_len_mean: 32.25
    success_rate: 0.0
  - steps: 262144
    learning_rate: 0.00047859156620688736
    ep_rew_mean: -29.4378
    ep_len_mean: 35.78
    success_rate: 0.0
  - steps: 278528
    learning_rate: 0.0004772535467054695
    ep_rew_mean: -27.8818
    ep_len_mean: 34.9
    success_rate: 0.0
  - steps: 294912
    learning_rate: 0.0004759155272040516
    ep_rew_mean: -28.3251
    ep_len_mean: 37.45
    success_rate: 0.0
  - steps: 311296
    learning_rate: 0.00047457750770263374
    ep_rew_mean: -28.4266
    ep_len_mean: 39.42
    success_rate: 0.0
  - steps: 327680
    learning_rate: 0.0004732394590973854
    ep_rew_mean: -26.6576
    ep_len_mean: 43.65
    success_rate: 0.0
  - steps: 344064
    learning_rate: 0.00047190143959596753
    ep_rew_mean: -24.8208
    ep_len_mean: 44.66
    success_rate: 0.0
  - steps: 360448
    learning_rate: 0.00047056342009454966
    ep_rew_mean: -20.3985
    ep_len_mean: 47.19
    success_rate: 0.0
  - steps: 376832
    learning_rate: 0.0004692254005931318
    ep_rew_mean: -17.1284
    ep_len_mean: 50.59
    success_rate: 0.0
  - steps: 393216
    learning_rate: 0.00046788735198788345
    ep_rew_mean: -7.2993
    ep_len_mean: 67.4
    success_rate: 0.0
  - steps: 409600
    learning_rate: 0.0004665493324864656
    ep_rew_mean: 11.3905
    ep_len_mean: 81.15
    success_rate: 0.0
  - steps: 425984
    learning_rate: 0.0004652113129850477
    ep_rew_mean: 22.0478
    ep_len_mean: 86.43
    success_rate: 0.0
  - steps: 442368
    learning_rate: 0.0004638732934836298
    ep_rew_mean: 36.6094
    ep_len_mean: 83.31
    success_rate: 0.0
  - steps: 458752
    learning_rate: 0.0004625352448783815
    ep_rew_mean: 74.2558
    ep_len_mean: 108.69
    success_rate: 0.0069
  - steps: 475136
    learning_rate: 0.0004611972253769636
    ep_rew_mean: 85.6247
    ep_len_mean: 106.04
    success_rate: 0.0064
  - steps: 491520
    learning_rate: 0.00045985920587554574
    ep_rew_mean: 110.2712
    ep_len_mean: 126.51
    success_rate: 0.008
  - steps: 507904
    learning_rate: 0.00045852118637412786
    ep_rew_mean: 118.1694
    ep_len_mean: 123.73
    success_rate: 0.0165
  - steps: 524288
    learning_rate: 0.00045718313776887953
    ep_rew_mean: 167.5868
    ep_len_mean: 148.37
    success_rate: 0.0185
  - steps: 540672
    learning_rate: 0.00045584511826746166
    ep_rew_mean: 156.594
    ep_len_mean: 137.19
    success_rate: 0.0328
  - steps: 557056
    learning_rate: 0.0004545070987660438
    ep_rew_mean: 190.3747
    ep_len_mean: 154.28
    success_rate: 0.0686
  - steps: 573440
    learning_rate: 0.0004531690792646259
    ep_rew_mean: 191.4254
    ep_len_mean: 151.65
    success_rate: 0.0877
  - steps: 589824
    learning_rate: 0.0004518310306593776
    ep_rew_mean: 206.3716
    ep_len_mean: 159.18
    success_rate: 0.1146
  - steps: 606208
    learning_rate: 0.0004504930111579597
    ep_rew_mean: 238.0953
    ep_len_mean: 170.52
    success_rate: 0.1881
  - steps: 622592
    learning_rate: 0.0004491549916565418
    ep_rew_mean: 267.8482
    ep_len_mean: 183.93
    success_rate: 0.2273
  - steps: 638976
    learning_rate: 0.00044781697215512395
    ep_rew_mean: 221.9447
    ep_len_mean: 160.36
    success_rate: 0.3131
  - steps: 655360
    learning_rate: 0.0004464789235498756
    ep_rew_mean: 240.948
    ep_len_mean: 164.24
    success_rate: 0.2596
  - steps: 671744
    learning_rate: 0.00044514090404845774
    ep_rew_mean: 248.2979
    ep_len_mean: 167.36
    success_rate: 0.413
  - steps: 688128
    learning_rate: 0.00044380288454703987
    ep_rew_mean: 289.1621
    ep_len_mean: 186.02
    success_rate: 0.4419
  - steps: 704512
    learning_rate: 0.000442464865045622
    ep_rew_mean: 267.169
    ep_len_mean: 173.6
    success_rate: 0.5158
  - steps: 720896
    learning_rate: 0.00044112681644037366
    ep_rew_mean: 288.9171
    ep_len_mean: 188.4
    success_rate: 0.5682
  - steps: 737280
    learning_rate: 0.0004397887969389558
    ep_rew_mean: 288.1495
    ep_len_mean: 180.84
    success_rate: 0.5217
  - steps: 753664
    learning_rate: 0.0004384507774375379
    ep_rew_mean: 315.1321
    ep_len_mean: 195.57
    success_rate: 0.6296
  - steps: 770048
    learning_rate: 0.00043711275793612003
    ep_rew_mean: 292.4271
    ep_len_mean: 186.75
    success_rate: 0.6593
  - steps: 786432
    learning_rate: 0.0004357747093308717
    ep_rew_mean: 307.2326
    ep_len_mean: 191.84
    success_rate: 0.6512
  - steps: 802816
    learning_rate: 0.0004344366898294538
    ep_rew_mean: 302.1853
    ep_len_mean: 187.3
    success_rate: 0.6506
  - steps: 819200
    learning_rate: 0.00043309867032803595
    ep_rew_mean: 309.0519
    ep_len_mean: 190.3
    success_rate: 0.7753
  - steps: 835584
    learning_rate: 0.0004317606508266181
    ep_rew_mean: 288.4576
    ep_len_mean: 179.52
    success_rate: 0.6947
  - steps: 851968
    learning_rate: 0.00043042260222136974
    ep_rew_mean: 321.8009
    ep_len_mean: 195.94
    success_rate: 0.825
  - steps: 868352
    learning_rate: 0.00042908458271995187
    ep_rew_mean: 307.7783
    ep_len_mean: 189.37
    success_rate: 0.7711
  - steps: 884736
    learning_rate: 0.000427746563218534
    ep_rew_mean: 309.7602
    ep_len_mean: 188.52
    success_rate: 0.8191
  - steps: 901120
    learning_rate: 0.0004264085437171161
    ep_rew_mean: 304.0072
    ep_len_mean: 185.48
    success_rate: 0.8
  - steps: 917504
    learning_rate: 0.0004250704951118678
    ep_rew_mean: 306.2764
    ep_len_mean: 185.84
    success_rate: 0.8315
  - steps: 933888
    learning_rate: 0.0004237324756104499
    ep_rew_mean: 328.4291
    ep_len_mean: 195.71
    success_rate: 0.8588
  - steps: 950272
    learning_rate: 0.00042239445610903203
    ep_rew_mean: 307.3151
    ep_len_mean: 185.2
    success_rate: 0.8214
  - steps: 966656
    learning_rate: 0.00042105643660761416
    ep_rew_mean: 334.16
    ep_len_mean: 197.96
    success_rate: 0.8916
  - steps: 983040
    learning_rate: 0.00041971838800236583
    ep_rew_mean: 332.7122
    ep_len_mean: 197.86
    success_rate: 0.9286
  - steps: 999424
    learning_rate: 0.00041838036850094795
    ep_rew_mean: 334.3299
    ep_len_mean: 195.75
    success_rate: 0.925
  - steps: 1015808
    learning_rate: 0.0004170423489995301
    ep_rew_mean: 333.2982
    ep_len_mean: 198.08
    success_rate: 0.9341
  - steps: 1032192
    learning_rate: 0.0004157043294981122
    ep_rew_mean: 315.304
    ep_len_mean: 187.06
    success_rate: 0.8659
  - steps: 1048576
    learning_rate: 0.00041436628089286387
    ep_rew_mean: 327.4566
    ep_len_mean: 193.17
    success_rate: 0.8889
  - steps: 1064960
    learning_rate: 0.000413028261391446
    ep_rew_mean: 338.0485
    ep_len_mean: 195.83
    success_rate: 0.9655
  - steps: 1081344
    learning_rate: 0.0004116902418900281
    ep_rew_mean: 336.1726
    ep_len_mean: 197.71
    success_rate: 0.9744
  - steps: 1097728
    learning_rate: 0.00041035222238861024
    ep_rew_mean: 337.4176
    ep_len_mean: 195.85
    success_rate: 0.9545
  - steps: 1114112
    learning_rate: 0.0004090141737833619
    ep_rew_mean: 334.0285
    ep_len_mean: 195.85
    success_rate: 0.9146
  - steps: 1130496
    learning_rate: 0.00040767615428194404
    ep_rew_mean: 333.8634
    ep_len_mean: 193.25
    success_rate: 0.9398
  - steps: 1146880
    learning_rate: 0.00040633813478052616
    ep_rew_mean: 335.4866
    ep_len_mean: 196.12
    success_rate: 0.9451
  - steps: 1163264
    learning_rate: 0.0004050001152791083
    ep_rew_mean: 326.3659
    ep_len_mean: 190.91
    success_rate: 0.8889
  - steps: 1179648
    learning_rate: 0.00040366206667385995
    ep_rew_mean: 327.0462
    ep_len_mean: 191.6
    success_rate: 0.9438
  - steps: 1196032
    learning_rate: 0.0004023240471724421
    ep_rew_mean: 342.1361
    ep_len_mean: 200.0
    success_rate: 0.9294
  - steps: 1212416
    learning_rate: 0.0004009860276710242
    ep_rew_mean: 321.5094
    ep_len_mean: 188.46
    success_rate: 0.9375
  - steps: 1228800
    learning_rate: 0.00039964800816960633
    ep_rew_mean: 344.9989
    ep_len_mean: 197.78
    success_rate: 0.9767
  - steps: 1245184
    learning_rate: 0.000398309959564358
    ep_rew_mean: 341.383
    ep_len_mean: 195.85
    success_rate: 0.9213
  - steps: 1261568
    learning_rate: 0.0003969719400629401
    ep_rew_mean: 331.6482
    ep_len_mean: 192.85
    success_rate: 0.9487
  - steps: 1277952
    learning_rate: 0.00039563392056152225
    ep_rew_mean: 349.084
    ep_len_mean: 200.0
    success_rate: 0.9762
  - steps: 1294336
    learning_rate: 0.00039429590106010437
    ep_rew_mean: 335.9616
    ep_len_mean: 193.53
    success_rate: 0.9412
  - steps: 1310720
    learning_rate: 0.00039295785245485604
    ep_rew_mean: 340.8251
    ep_len_mean: 195.45
    success_rate: 0.9759
  - steps: 1327104
    learning_rate: 0.00039161983295343816
    ep_rew_mean: 336.4331
    ep_len_mean: 193.53
    success_rate: 0.9432
  - steps: 1343488
    learning_rate: 0.0003902818134520203
    ep_rew_mean: 346.5407
    ep_len_mean: 200.0
    success_rate: 0.9873
  - steps: 1359872
    learning_rate: 0.0003889437939506024
    ep_rew_mean: 341.8958
    ep_len_mean: 197.68
    success_rate: 0.9872
  - steps: 1376256
    learning_rate: 0.00038760577444918454
    ep_rew_mean: 338.8989
    ep_len_mean: 195.95
    success_rate: 0.967
  - steps: 1392640
    learning_rate: 0.0003862677258439362
    ep_rew_mean: 345.9341
    ep_len_mean: 197.56
    success_rate: 0.9753
  - steps: 1409024
    learning_rate: 0.00038492970634251833
    ep_rew_mean: 342.9795
    ep_len_mean: 195.03
    success_rate: 0.9737
  - steps: 1425408
    learning_rate: 0.00038359168684110045
    ep_rew_mean: 352.2738
    ep_len_mean: 200.0
    success_rate: 0.9891
  - steps: 1441792
    learning_rate: 0.0003822536673396826
    ep_rew_mean: 340.6703
    ep_len_mean: 195.29
    success_rate: 0.975
  - steps: 1458176
    learning_rate: 0.00038091561873443425
    ep_rew_mean: 347.3483
    ep_len_mean: 197.68
    success_rate: 0.9872
  - steps: 1474560
    learning_rate: 0.00037957759923301637
    ep_rew_mean: 345.3758
    ep_len_mean: 197.76
    success_rate: 0.9882
  - steps: 1490944
    learning_rate: 0.0003782395797315985
    ep_rew_mean: 342.0666
    ep_len_mean: 195.88
    success_rate: 0.963
  - steps: 1507328
    learning_rate: 0.0003769015602301806
    ep_rew_mean: 343.511
    ep_len_mean: 195.74
    success_rate: 0.977
  - steps: 1523712
    learning_rate: 0.0003755635116249323
    ep_rew_mean: 336.3419
    ep_len_mean: 193.25
    success_rate: 0.9518
  - steps: 1540096
    learning_rate: 0.0003742254921235144
    ep_rew_mean: 346.2551
    ep_len_mean: 195.46
    success_rate: 0.9759
  - steps: 1556480
    learning_rate: 0.00037288747262209654
    ep_rew_mean: 340.7176
    ep_len_mean: 193.82
    success_rate: 0.9655
  - steps: 1572864
    learning_rate: 0.00037154945312067866
    ep_rew_mean: 348.3674
    ep_len_mean: 197.81
    success_rate: 0.988
  - steps: 1589248
    learning_rate: 0.00037021140451543033
    ep_rew_mean: 345.077
    ep_len_mean: 195.64
    success_rate: 0.9651
  - steps: 1605632
    learning_rate: 0.00036887338501401246
    ep_rew_mean: 346.8093
    ep_len_mean: 197.98
    success_rate: 0.9878
  - steps: 1622016
    learning_rate: 0.0003675353655125946
    ep_rew_mean: 348.9613
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1638400
    learning_rate: 0.0003661973460111767
    ep_rew_mean: 348.4079
    ep_len_mean: 198.01
    success_rate: 0.977
  - steps: 1654784
    learning_rate: 0.0003648592974059284
    ep_rew_mean: 346.8046
    ep_len_mean: 197.65
    success_rate: 0.9878
  - steps: 1671168
    learning_rate: 0.0003635212779045105
    ep_rew_mean: 354.799
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1687552
    learning_rate: 0.0003621832584030926
    ep_rew_mean: 352.2073
    ep_len_mean: 197.92
    success_rate: 0.9886
  - steps: 1703936
    learning_rate: 0.00036084523890167475
    ep_rew_mean: 350.3957
    ep_len_mean: 197.8
    success_rate: 0.9875
  - steps: 1720320
    learning_rate: 0.0003595071902964264
    ep_rew_mean: 350.5176
    ep_len_mean: 197.9
    success_rate: 0.9759
  - steps: 1736704
    learning_rate: 0.00035816917079500854
    ep_rew_mean: 344.9738
    ep_len_mean: 195.97
    success_rate: 0.977
  - steps: 1753088
    learning_rate: 0.00035683115129359066
    ep_rew_mean: 349.1174
    ep_len_mean: 197.71
    success_rate: 0.9873
  - steps: 1769472
    learning_rate: 0.0003554931317921728
    ep_rew_mean: 356.8951
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1785856
    learning_rate: 0.00035415508318692446
    ep_rew_mean: 342.9295
    ep_len_mean: 193.76
    success_rate: 0.9667
  - steps: 1802240
    learning_rate: 0.0003528170636855066
    ep_rew_mean: 351.377
    ep_len_mean: 197.62
    success_rate: 0.9878
  - steps: 1818624
    learning_rate: 0.0003514790441840887
    ep_rew_mean: 342.265
    ep_len_mean: 195.01
    success_rate: 0.9615
  - steps: 1835008
    learning_rate: 0.00035014102468267083
    ep_rew_mean: 346.8532
    ep_len_mean: 196.19
    success_rate: 0.9775
  - steps: 1851392
    learning_rate: 0.0003488029760774225
    ep_rew_mean: 345.5707
    ep_len_mean: 195.51
    success_rate: 0.9759
  - steps: 1867776
    learning_rate: 0.0003474649565760046
    ep_rew_mean: 357.4031
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1884160
    learning_rate: 0.00034612693707458675
    ep_rew_mean: 346.835
    ep_len_mean: 195.63
    success_rate: 0.9762
  - steps: 1900544
    learning_rate: 0.0003447889175731689
    ep_rew_mean: 341.8792
    ep_len_mean: 193.51
    success_rate: 0.9634
  - steps: 1916928
    learning_rate: 0.00034345086896792054
    ep_rew_mean: 353.6944
    ep_len_mean: 200.0
    success_rate: 0.9881
  - steps: 1933312
    learning_rate: 0.00034211284946650267
    ep_rew_mean: 355.1524
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1949696
    learning_rate: 0.0003407748299650848
    ep_rew_mean: 351.1983
    ep_len_mean: 197.66
    success_rate: 0.9878
  - steps: 1966080
    learning_rate: 0.0003394368104636669
    ep_rew_mean: 342.9133
    ep_len_mean: 193.89
    success_rate: 0.9659
  - steps: 1982464
    learning_rate: 0.0003380987618584186
    ep_rew_mean: 358.6155
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1998848
    learning_rate: 0.0003367607423570007
    ep_rew_mean: 342.588
    ep_len_mean: 194.1
    success_rate: 0.9663
  - steps: 2015232
    learning_rate: 0.00033542272285558283
    ep_rew_mean: 354.7116
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2031616
    learning_rate: 0.00033408470335416496
    ep_rew_mean: 352.6346
    ep_len_mean: 197.63
    success_rate: 0.9873
  - steps: 2048000
    learning_rate: 0.0003327466547489166
    ep_rew_mean: 349.9646
    ep_len_mean: 195.82
    success_rate: 0.9775
  - steps: 2064384
    learning_rate: 0.00033140863524749875
    ep_rew_mean: 352.3339
    ep_len_mean: 197.64
    success_rate: 0.9881
  - steps: 2080768
    learning_rate: 0.0003300706157460809
    ep_rew_mean: 356.4163
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2097152
    learning_rate: 0.000328732596244663
    ep_rew_mean: 352.1372
    ep_len_mean: 197.77
    success_rate: 0.9886
  - steps: 2113536
    learning_rate: 0.00032739454763941467
    ep_rew_mean: 346.2248
    ep_len_mean: 195.61
    success_rate: 0.9756
  - steps: 2129920
    learning_rate: 0.0003260565281379968
    ep_rew_mean: 353.2546
    ep_len_mean: 197.93
    success_rate: 0.9877
  - steps: 2146304
    learning_rate: 0.0003247185086365789
    ep_rew_mean: 351.7734
    ep_len_mean: 198.0
    success_rate: 0.9882
  - steps: 2162688
    learning_rate: 0.00032338048913516104
    ep_rew_mean: 355.3674
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2179072
    learning_rate: 0.0003220424405299127
    ep_rew_mean: 353.213
    ep_len_mean: 197.39
    success_rate: 0.9868
  - steps: 2195456
    learning_rate: 0.00032070442102849483
    ep_rew_mean: 359.821
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2211840
    learning_rate: 0.00031936640152707696
    ep_rew_mean: 357.9275
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2228224
    learning_rate: 0.0003180283820256591
    ep_rew_mean: 348.7095
    ep_len_mean: 195.63
    success_rate: 0.9744
  - steps: 2244608
    learning_rate: 0.00031669033342041075
    ep_rew_mean: 348.0933
    ep_len_mean: 195.66
    success_rate: 0.9767
  - steps: 2260992
    learning_rate: 0.0003153523139189929
    ep_rew_mean: 360.0651
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2277376
    learning_rate: 0.000314014294417575
    ep_rew_mean: 352.4507
    ep_len_mean: 197.94
    success_rate: 0.9881
  - steps: 2293760
    learning_rate: 0.0003126762749161571
    ep_rew_mean: 350.4279
    ep_len_mean: 195.68
    success_rate: 0.9756
  - steps: 2310144
    learning_rate: 0.0003113382263109088
    ep_rew_mean: 339.633
    ep_len_mean: 191.14
    success_rate: 0.9524
  - steps: 2326528
    learning_rate: 0.0003100002068094909
    ep_rew_mean: 348.8118
    ep_len_mean: 198.05
    success_rate: 0.9884
  - steps: 2342912
    learning_rate: 0.00030866218730807304
    ep_rew_mean: 349.9532
    ep_len_mean: 195.73
    success_rate: 0.9759
  - steps: 2359296
    learning_rate: 0.00030732416780665517
    ep_rew_mean: 346.026
    ep_len_mean: 193.51
    success_rate: 0.9647
  - steps: 2375680
    learning_rate: 0.00030598611920140684
    ep_rew_mean: 355.6536
    ep_len_mean: 197.92
    success_rate: 0.9882
  - steps: 2392064
    learning_rate: 0.00030464809969998896
    ep_rew_mean: 353.0477
    ep_len_mean: 197.88
    success_rate: 0.9881
  - steps: 2408448
    learning_rate: 0.0003033100801985711
    ep_rew_mean: 348.6056
    ep_len_mean: 195.8
    success_rate: 0.977
  - steps: 2424832
    learning_rate: 0.0003019720606971532
    ep_rew_mean: 346.6423
    ep_len_mean: 195.47
    success_rate: 0.9753
  - steps: 2441216
    learning_rate: 0.00030063404119573534
    ep_rew_mean: 357.3823
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2457600
    learning_rate: 0.000299295992590487
    ep_rew_mean: 357.7816
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2473984
    learning_rate: 0.00029795797308906913
    ep_rew_mean: 352.9894
    ep_len_mean: 197.65
    success_rate: 0.9881
  - steps: 2490368
    learning_rate: 0.00029661995358765125
    ep_rew_mean: 357.3182
    ep_len_mean: 197.6
    success_rate: 0.9877
  - steps: 2506752
    learning_rate: 0.0002952819340862334
    ep_rew_mean: 356.4103
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2523136
    learning_rate: 0.00029394388548098505
    ep_rew_mean: 358.409
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2539520
    learning_rate: 0.00029260586597956717
    ep_rew_mean: 354.7032
    ep_len_mean: 197.79
    success_rate: 0.9878
  - steps: 2555904
    learning_rate: 0.0002912678464781493
    ep_rew_mean: 354.4476
    ep_len_mean: 197.91
    success_rate: 0.9882
  - steps: 2572288
    learning_rate: 0.0002899298269767314
    ep_rew_mean: 354.3055
    ep_len_mean: 197.56
    success_rate: 0.9875
  - steps: 2588672
    learning_rate: 0.0002885917783714831
    ep_rew_mean: 351.3561
    ep_len_mean: 195.31
    success_rate: 0.974
  - steps: 2605056
    learning_rate: 0.0002872537588700652
    ep_rew_mean: 353.3525
    ep_len_mean: 197.89
    success_rate: 0.978
  - steps: 2621440
    learning_rate: 0.00028591573936864734
    ep_rew_mean: 360.44
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2637824
    learning_rate: 0.00028457771986722946
    ep_rew_mean: 347.9979
    ep_len_mean: 195.57
    success_rate: 0.975
  - steps: 2654208
    learning_rate: 0.00028323967126198113
    ep_rew_mean: 357.3461
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2670592
    learning_rate: 0.00028190165176056325
    ep_rew_mean: 359.098
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2686976
    learning_rate: 0.0002805636322591454
    ep_rew_mean: 360.367
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2703360
    learning_rate: 0.0002792256127577275
    ep_rew_mean: 349.3979
    ep_len_mean: 195.48
    success_rate: 0.9759
  - steps: 2719744
    learning_rate: 0.00027788756415247917
    ep_rew_mean: 361.3417
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2736128
    learning_rate: 0.0002765495446510613
    ep_rew_mean: 357.144
    ep_len_mean: 197.8
    success_rate: 0.9882
  - steps: 2752512
    learning_rate: 0.0002752115251496434
    ep_rew_mean: 341.5802
    ep_len_mean: 191.65
    success_rate: 0.9529
  - steps: 2768896
    learning_rate: 0.00027387350564822555
    ep_rew_mean: 357.5176
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2785280
    learning_rate: 0.0002725354570429772
    ep_rew_mean: 359.7972
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2801664
    learning_rate: 0.00027119743754155934
    ep_rew_mean: 361.5394
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2818048
    learning_rate: 0.00026985941804014146
    ep_rew_mean: 353.0939
    ep_len_mean: 197.85
    success_rate: 0.9885
  - steps: 2834432
    learning_rate: 0.0002685213985387236
    ep_rew_mean: 359.0396
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2850816
    learning_rate: 0.00026718334993347526
    ep_rew_mean: 356.1991
    ep_len_mean: 197.69
    success_rate: 0.9877
  - steps: 2867200
    learning_rate: 0.0002658453304320574
    ep_rew_mean: 353.7341
    ep_len_mean: 197.77
    success_rate: 0.9885
  - steps: 2883584
    learning_rate: 0.0002645073109306395
    ep_rew_mean: 353.1159
    ep_len_mean: 197.89
    success_rate: 0.9877
  - steps: 2899968
    learning_rate: 0.00026316929142922163
    ep_rew_mean: 350.838
    ep_len_mean: 195.34
    success_rate: 0.9759
  - steps: 2916352
    learning_rate: 0.0002618312428239733
    ep_rew_mean: 356.6554
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2932736
    learning_rate: 0.0002604932233225554
    ep_rew_mean: 353.5234
    ep_len_mean: 197.78
    success_rate: 0.9872
  - steps: 2949120
    learning_rate: 0.00025915520382113755
    ep_rew_mean: 355.6552
    ep_len_mean: 197.8
    success_rate: 0.9877
  - steps: 2965504
    learning_rate: 0.00025781718431971967
    ep_rew_mean: 349.2729
    ep_len_mean: 195.93
    success_rate: 0.9773
  - steps: 2981888
    learning_rate: 0.00025647913571447134
    ep_rew_mean: 348.8953
    ep_len_mean: 195.15
    success_rate: 0.9747
  - steps: 2998272
    learning_rate: 0.00025514111621305346
    ep_rew_mean: 343.9796
    ep_len_mean: 193.27
    success_rate: 0.9615
  - steps: 3014656
    learning_rate: 0.0002538030967116356
    ep_rew_mean: 353.4459
    ep_len_mean: 196.23
    success_rate: 0.9783
  - steps: 3031040
    learning_rate: 0.0002524650772102177
    ep_rew_mean: 356.3921
    ep_len_mean: 197.82
    success_rate: 0.9873
  - steps: 3047424
    learning_rate: 0.0002511270286049694
    ep_rew_mean: 354.9145
    ep_len_mean: 197.61
    success_rate: 0.9875
  - steps: 3063808
    learning_rate: 0.0002497890091035515
    ep_rew_mean: 354.3245
    ep_len_mean: 197.83
    success_rate: 0.9885
  - steps: 3080192
    learning_rate: 0.00024845098960213363
    ep_rew_mean: 355.2802
    ep_len_mean: 197.67
    success_rate: 0.9878
  - steps: 3096576
    learning_rate: 0.00024711297010071576
    ep_rew_mean: 354.226
    ep_len_mean: 197.72
    success_rate: 0.9877
  - steps: 3112960
    learning_rate: 0.0002457749214954674
    ep_rew_mean: 351.8371
    ep_len_mean: 195.71
    success_rate: 0.9765
  - steps: 3129344
    learning_rate: 0.00024443690199404955
    ep_rew_mean: 355.843
    ep_len_mean: 197.89
    success_rate: 0.9881
  - steps: 3145728
    learning_rate: 0.00024309888249263167
    ep_rew_mean: 361.5156
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3162112
    learning_rate: 0.00024176084843929857
    ep_rew_mean: 363.7825
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3178496
    learning_rate: 0.0002404228289378807
    ep_rew_mean: 354.5311
    ep_len_mean: 197.72
    success_rate: 0.988
  - steps: 3194880
    learning_rate: 0.0002390847948845476
    ep_rew_mean: 359.592
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3211264
    learning_rate: 0.00023774677538312972
    ep_rew_mean: 360.0728
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3227648
    learning_rate: 0.0002364087413297966
    ep_rew_mean: 360.6542
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3244032
    learning_rate: 0.00023507072182837874
    ep_rew_mean: 361.5885
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3260416
    learning_rate: 0.00023373268777504563
    ep_rew_mean: 359.1306
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3276800
    learning_rate: 0.00023239466827362776
    ep_rew_mean: 350.6427
    ep_len_mean: 195.69
    success_rate: 0.9775
  - steps: 3293184
    learning_rate: 0.00023105663422029465
    ep_rew_mean: 361.4937
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3309568
    learning_rate: 0.00022971861471887678
    ep_rew_mean: 355.0352
    ep_len_mean: 197.96
    success_rate: 0.9881
  - steps: 3325952
    learning_rate: 0.00022838058066554368
    ep_rew_mean: 353.3711
    ep_len_mean: 197.85
    success_rate: 0.9886
  - steps: 3342336
    learning_rate: 0.0002270425611641258
    ep_rew_mean: 363.6957
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3358720
    learning_rate: 0.0002257045271107927
    ep_rew_mean: 351.6232
    ep_len_mean: 195.54
    success_rate: 0.9765
  - steps: 3375104
    learning_rate: 0.00022436650760937482
    ep_rew_mean: 354.988
    ep_len_mean: 197.75
    success_rate: 0.988
  - steps: 3391488
    learning_rate: 0.00022302847355604172
    ep_rew_mean: 354.9159
    ep_len_mean: 197.72
    success_rate: 0.9875
  - steps: 3407872
    learning_rate: 0.00022169045405462384
    ep_rew_mean: 354.0083
    ep_len_mean: 197.58
    success_rate: 0.987
  - steps: 3424256
    learning_rate: 0.00022035242000129074
    ep_rew_mean: 361.628
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3440640
    learning_rate: 0.00021901440049987286
    ep_rew_mean: 359.9088
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3457024
    learning_rate: 0.00021767636644653976
    ep_rew_mean: 362.6245
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3473408
    learning_rate: 0.00021633834694512188
    ep_rew_mean: 362.2384
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3489792
    learning_rate: 0.00021500031289178878
    ep_rew_mean: 362.975
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3506176
    learning_rate: 0.0002136622933903709
    ep_rew_mean: 355.3646
    ep_len_mean: 197.74
    success_rate: 0.987
  - steps: 3522560
    learning_rate: 0.00021232427388895303
    ep_rew_mean: 361.8427
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3538944
    learning_rate: 0.00021098623983561993
    ep_rew_mean: 357.3668
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3555328
    learning_rate: 0.00020964822033420205
    ep_rew_mean: 355.3935
    ep_len_mean: 197.54
    success_rate: 0.9872
  - steps: 3571712
    learning_rate: 0.00020831018628086895
    ep_rew_mean: 360.3524
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3588096
    learning_rate: 0.00020697216677945107
    ep_rew_mean: 360.2962
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3604480
    learning_rate: 0.00020563413272611797
    ep_rew_mean: 353.0054
    ep_len_mean: 195.5
    success_rate: 0.9744
  - steps: 3620864
    learning_rate: 0.0002042961132247001
    ep_rew_mean: 353.3339
    ep_len_mean: 196.16
    success_rate: 0.9775
  - steps: 3637248
    learning_rate: 0.000202958079171367
    ep_rew_mean: 361.2669
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3653632
    learning_rate: 0.00020162005966994911
    ep_rew_mean: 361.8566
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3670016
    learning_rate: 0.000200282025616616
    ep_rew_mean: 362.2739
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3686400
    learning_rate: 0.00019894400611519814
    ep_rew_mean: 357.8419
    ep_len_mean: 198.03
    success_rate: 0.9886
  - steps: 3702784
    learning_rate: 0.00019760597206186503
    ep_rew_mean: 348.3822
    ep_len_mean: 195.18
    success_rate: 0.9744
  - steps: 3719168
    learning_rate: 0.00019626795256044716
    ep_rew_mean: 356.4725
    ep_len_mean: 198.01
    success_rate: 0.988
  - steps: 3735552
    learning_rate: 0.00019492991850711405
    ep_rew_mean: 361.28
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3751936
    learning_rate: 0.00019359189900569618
    ep_rew_mean: 354.4555
    ep_len_mean: 197.47
    success_rate: 0.9863
  - steps: 3768320
    learning_rate: 0.00019225386495236307
    ep_rew_mean: 354.0381
    ep_len_mean: 197.78
    success_rate: 0.9888
  - steps: 3784704
    learning_rate: 0.0001909158454509452
    ep_rew_mean: 358.3473
    ep_len_mean: 197.82
    success_rate: 0.988
  - steps: 3801088
    learning_rate: 0.0001895778113976121
    ep_rew_mean: 344.7624
    ep_len_mean: 192.96
    success_rate: 0.962
  - steps: 3817472
    learning_rate: 0.00018823979189619422
    ep_rew_mean: 357.1767
    ep_len_mean: 197.69
    success_rate: 0.9875
  - steps: 3833856
    learning_rate: 0.00018690175784286112
    ep_rew_mean: 356.4069
    ep_len_mean: 195.88
    success_rate: 0.978
  - steps: 3850240
    learning_rate: 0.00018556373834144324
    ep_rew_mean: 357.7122
    ep_len_mean: 197.65
    success_rate: 0.9873
  - steps: 3866624
    learning_rate: 0.00018422570428811014
    ep_rew_mean: 352.6134
    ep_len_mean: 195.64
    success_rate: 0.975
  - steps: 3883008
    learning_rate: 0.00018288768478669226
    ep_rew_mean: 351.6319
    ep_len_mean: 195.82
    success_rate: 0.978
  - steps: 3899392
    learning_rate: 0.00018154965073335916
    ep_rew_mean: 357.8103
    ep_len_mean: 197.81
    success_rate: 0.9877
  - steps: 3915776
    learning_rate: 0.00018021163123194128
    ep_rew_mean: 357.9764
    ep_len_mean: 197.83
    success_rate: 0.9867
  - steps: 3932160
    learning_rate: 0.00017887359717860818
    ep_rew_mean: 350.8689
    ep_len_mean: 196.04
    success_rate: 0.9783
  - steps: 3948544
    learning_rate: 0.0001775355776771903
    ep_rew_mean: 359.0279
    ep_len_mean: 197.7
    success_rate: 0.9878
  - steps: 3964928
    learning_rate: 0.0001761975436238572
    ep_rew_mean: 343.943
    ep_len_mean: 192.85
    success_rate: 0.9615
  - steps: 3981312
    learning_rate: 0.00017485952412243932
    ep_rew_mean: 357.8733
    ep_len_mean: 197.88
    success_rate: 0.989
  - steps: 3997696
    learning_rate: 0.00017352149006910622
    ep_rew_mean: 354.7217
    ep_len_mean: 195.83
    success_rate: 0.9756
  - steps: 4014080
    learning_rate: 0.00017218347056768835
    ep_rew_mean: 363.4056
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4030464
    learning_rate: 0.00017084543651435524
    ep_rew_mean: 355.0849
    ep_len_mean: 196.07
    success_rate: 0.9783
  - steps: 4046848
    learning_rate: 0.00016950741701293737
    ep_rew_mean: 358.6653
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4063232
    learning_rate: 0.00016816938295960426
    ep_rew_mean: 361.5722
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4079616
    learning_rate: 0.0001668313634581864
    ep_rew_mean: 351.2208
    ep_len_mean: 195.93
    success_rate: 0.977
  - steps: 4096000
    learning_rate: 0.00016549332940485328
    ep_rew_mean: 354.2355
    ep_len_mean: 196.08
    success_rate: 0.9778
  - steps: 4112384
    learning_rate: 0.0001641553099034354
    ep_rew_mean: 354.8801
    ep_len_mean: 197.54
    success_rate: 0.9859
  - steps: 4128768
    learning_rate: 0.0001628172758501023
    ep_rew_mean: 356.7389
    ep_len_mean: 197.8
    success_rate: 0.9886
  - steps: 4145152
    learning_rate: 0.00016147925634868443
    ep_rew_mean: 352.4928
    ep_len_mean: 196.03
    success_rate: 0.978
  - steps: 4161536
    learning_rate: 0.00016014122229535133
    ep_rew_mean: 361.3188
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4177920
    learning_rate: 0.00015880320279393345
    ep_rew_mean: 361.2059
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4194304
    learning_rate: 0.00015746516874060035
    ep_rew_mean: 354.443
    ep_len_mean: 197.8
    success_rate: 0.9881
  - steps: 4210688
    learning_rate: 0.00015612714923918247
    ep_rew_mean: 360.9188
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4227072
    learning_rate: 0.00015478911518584937
    ep_rew_mean: 358.7792
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4243456
    learning_rate: 0.0001534510956844315
    ep_rew_mean: 355.5271
    ep_len_mean: 195.53
    success_rate: 0.977
  - steps: 4259840
    learning_rate: 0.0001521130616310984
    ep_rew_mean: 362.1734
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4276224
    learning_rate: 0.00015077504212968051
    ep_rew_mean: 358.5022
    ep_len_mean: 197.78
    success_rate: 0.9875
  - steps: 4292608
    learning_rate: 0.0001494370080763474
    ep_rew_mean: 348.7694
    ep_len_mean: 193.75
    success_rate: 0.9659
  - steps: 4308992
    learning_rate: 0.00014809898857492954
    ep_rew_mean: 354.0832
    ep_len_mean: 195.69
    success_rate: 0.9762
  - steps: 4325376
    learning_rate: 0.00014676095452159643
    ep_rew_mean: 363.0406
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4341760
    learning_rate: 0.00014542293502017856
    ep_rew_mean: 362.6782
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4358144
    learning_rate: 0.00014408490096684545
    ep_rew_mean: 357.052
    ep_len_mean: 197.63
    success_rate: 0.988
  - steps: 4374528
    learning_rate: 0.00014274688146542758
    ep_rew_mean: 350.9153
    ep_len_mean: 195.32
    success_rate: 0.974
  - steps: 4390912
    learning_rate: 0.00014140884741209447
    ep_rew_mean: 357.7147
    ep_len_mean: 198.13
    success_rate: 0.989
  - steps: 4407296
    learning_rate: 0.0001400708279106766
    ep_rew_mean: 355.3347
    ep_len_mean: 197.88
    success_rate: 0.9878
  - steps: 4423680
    learning_rate: 0.0001387327938573435
    ep_rew_mean: 356.8397
    ep_len_mean: 197.8
    success_rate: 0.9868
  - steps: 4440064
    learning_rate: 0.00013739477435592562
    ep_rew_mean: 357.7229
    ep_len_mean: 198.08
    success_rate: 0.989
  - steps: 4456448
    learning_rate: 0.00013605674030259252
    ep_rew_mean: 361.4755
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4472832
    learning_rate: 0.00013471872080117464
    ep_rew_mean: 353.7475
    ep_len_mean: 195.31
    success_rate: 0.9744
  - steps: 4489216
    learning_rate: 0.00013338068674784154
    ep_rew_mean: 361.4842
    ep_len_mean: 197.96
    success_rate: 0.9882
  - steps: 4505600
    learning_rate: 0.00013204266724642366
    ep_rew_mean: 361.7244
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4521984
    learning_rate: 0.00013070463319309056
    ep_rew_mean: 357.2833
    ep_len_mean: 197.53
    success_rate: 0.9857
  - steps: 4538368
    learning_rate: 0.00012936661369167268
    ep_rew_mean: 348.9173
    ep_len_mean: 193.89
    success_rate: 0.9663
  - steps: 4554752
    learning_rate: 0.00012802857963833958
    ep_rew_mean: 357.6406
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4571136
    learning_rate: 0.0001266905601369217
    ep_rew_mean: 354.6917
    ep_len_mean: 197.44
    success_rate: 0.9853
  - steps: 4587520
    learning_rate: 0.0001253525260835886
    ep_rew_mean: 364.5434
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4603904
    learning_rate: 0.00012401450658217072
    ep_rew_mean: 355.5039
    ep_len_mean: 197.84
    success_rate: 0.9888
  - steps: 4620288
    learning_rate: 0.00012267648708075285
    ep_rew_mean: 358.9674
    ep_len_mean: 197.48
    success_rate: 0.9863
  - steps: 4636672
    learning_rate: 0.00012133845302741975
    ep_rew_mean: 352.0084
    ep_len_mean: 195.23
    success_rate: 0.9753
  - steps: 4653056
    learning_rate: 0.00012000042625004426
    ep_rew_mean: 359.168
    ep_len_mean: 197.99
    success_rate: 0.989
  - steps: 4669440
    learning_rate: 0.00011866239947266877
    ep_rew_mean: 352.5447
    ep_len_mean: 195.58
    success_rate: 0.9744
  - steps: 4685824
    learning_rate: 0.00011732437269529328
    ep_rew_mean: 358.8476
    ep_len_mean: 197.73
    success_rate: 0.9878
  - steps: 4702208
    learning_rate: 0.00011598634591791779
    ep_rew_mean: 361.7136
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4718592
    learning_rate: 0.0001146483191405423
    ep_rew_mean: 352.5811
    ep_len_mean: 195.28
    success_rate: 0.9759
  - steps: 4734976
    learning_rate: 0.00011331029236316681
    ep_rew_mean: 364.1801
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4751360
    learning_rate: 0.00011197226558579132
    ep_rew_mean: 354.6194
    ep_len_mean: 196.08
    success_rate: 0.978
  - steps: 4767744
    learning_rate: 0.00011063423880841583
    ep_rew_mean: 356.963
    ep_len_mean: 198.01
    success_rate: 0.9882
  - steps: 4784128
    learning_rate: 0.00010929621203104034
    ep_rew_mean: 363.0792
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4800512
    learning_rate: 0.00010795818525366485
    ep_rew_mean: 360.7258
    ep_len_mean: 197.99
    success_rate: 0.9892
  - steps: 4816896
    learning_rate: 0.00010662015847628936
    ep_rew_mean: 354.9759
    ep_len_mean: 195.69
    success_rate: 0.9762
  - steps: 4833280
    learning_rate: 0.00010528213169891387
    ep_rew_mean: 355.38
    ep_len_mean: 197.52
    success_rate: 0.9867
  - steps: 4849664
    learning_rate: 0.00010394410492153838
    ep_rew_mean: 362.3798
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4866048
    learning_rate: 0.0001026060781441629
    ep_rew_mean: 356.8514
    ep_len_mean: 197.64
    success_rate: 0.988
  - steps: 4882432
    learning_rate: 0.0001012680513667874
    ep_rew_mean: 358.3396
    ep_len_mean: 197.62
    success_rate: 0.9872
  - steps: 4898816
    learning_rate: 9.993002458941191e-05
    ep_rew_mean: 356.8014
    ep_len_mean: 198.01
    success_rate: 0.9884
  - steps: 4915200
    learning_rate: 9.859199781203642e-05
    ep_rew_mean: 362.7336
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4931584
    learning_rate: 9.725397103466094e-05
    ep_rew_mean: 353.914
    ep_len_mean: 194.69
    success_rate: 0.973
  - steps: 4947968
    learning_rate: 9.591594425728545e-05
    ep_rew_mean: 362.5843
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4964352
    learning_rate: 9.457791747990996e-05
    ep_rew_mean: 363.9635
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4980736
    learning_rate: 9.323989070253447e-05
    ep_rew_mean: 362.3399
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4997120
    learning_rate: 9.190186392515898e-05
    ep_rew_mean: 364.3477
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5013504
    learning_rate: 9.056383714778349e-05
    ep_rew_mean: 355.203
    ep_len_mean: 197.92
    success_rate: 0.9888
  - steps: 5029888
    learning_rate: 8.9225810370408e-05
    ep_rew_mean: 350.0773
    ep_len_mean: 195.12
    success_rate: 0.9737
  - steps: 5046272
    learning_rate: 8.788778359303251e-05
    ep_rew_mean: 358.1357
    ep_len_mean: 197.76
    success_rate: 0.9873
  - steps: 5062656
    learning_rate: 8.654975681565702e-05
    ep_rew_mean: 359.611
    ep_len_mean: 197.96
    success_rate: 0.9889
  - steps: 5079040
    learning_rate: 8.521173003828153e-05
    ep_rew_mean: 357.6052
    ep_len_mean: 197.75
    success_rate: 0.9873
  - steps: 5095424
    learning_rate: 8.387370326090604e-05
    ep_rew_mean: 361.9548
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5111808
    learning_rate: 8.253567648353055e-05
    ep_rew_mean: 362.677
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5128192
    learning_rate: 8.119764970615506e-05
    ep_rew_mean: 359.2793
    ep_len_mean: 197.64
    success_rate: 0.988
  - steps: 5144576
    learning_rate: 7.985963020473719e-05
    ep_rew_mean: 356.7447
    ep_len_mean: 197.4
    success_rate: 0.9867
  - steps: 5160960
    learning_rate: 7.85216034273617e-05
    ep_rew_mean: 359.4387
    ep_len_mean: 198.2
    success_rate: 0.989
  - steps: 5177344
    learning_rate: 7.718357664998621e-05
    ep_rew_mean: 360.5302
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5193728
    learning_rate: 7.584554987261072e-05
    ep_rew_mean: 361.1062
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5210112
    learning_rate: 7.450752309523523e-05
    ep_rew_mean: 351.2988
    ep_len_mean: 194.12
    success_rate: 0.9677
  - steps: 5226496
    learning_rate: 7.316949631785974e-05
    ep_rew_mean: 361.0139
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5242880
    learning_rate: 7.183146954048425e-05
    ep_rew_mean: 364.0191
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5259264
    learning_rate: 7.049344276310876e-05
    ep_rew_mean: 363.3727
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5275648
    learning_rate: 6.915541598573327e-05
    ep_rew_mean: 362.6543
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5292032
    learning_rate: 6.781738920835778e-05
    ep_rew_mean: 363.5287
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5308416
    learning_rate: 6.647936243098229e-05
    ep_rew_mean: 358.1649
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5324800
    learning_rate: 6.51413356536068e-05
    ep_rew_mean: 357.0676
    ep_len_mean: 198.07
    success_rate: 0.9889
  - steps: 5341184
    learning_rate: 6.380330887623131e-05
    ep_rew_mean: 354.1708
    ep_len_mean: 197.23
    success_rate: 0.9859
  - steps: 5357568
    learning_rate: 6.246528209885582e-05
    ep_rew_mean: 356.2937
    ep_len_mean: 197.94
    success_rate: 0.9884
  - steps: 5373952
    learning_rate: 6.112725532148033e-05
    ep_rew_mean: 350.856
    ep_len_mean: 194.2
    success_rate: 0.9684
  - steps: 5390336
    learning_rate: 5.978922490612604e-05
    ep_rew_mean: 351.9813
    ep_len_mean: 195.01
    success_rate: 0.9722
  - steps: 5406720
    learning_rate: 5.8451201766729355e-05
    ep_rew_mean: 359.3325
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5423104
    learning_rate: 5.7113174989353865e-05
    ep_rew_mean: 352.0221
    ep_len_mean: 193.84
    success_rate: 0.967
  - steps: 5439488
    learning_rate: 5.5775148211978376e-05
    ep_rew_mean: 355.2318
    ep_len_mean: 195.13
    success_rate: 0.974
  - steps: 5455872
    learning_rate: 5.4437121434602886e-05
    ep_rew_mean: 358.3704
    ep_len_mean: 197.76
    success_rate: 0.9872
  - steps: 5472256
    learning_rate: 5.30990946572274e-05
    ep_rew_mean: 359.5318
    ep_len_mean: 198.12
    success_rate: 0.9889
  - steps: 5488640
    learning_rate: 5.176106787985191e-05
    ep_rew_mean: 359.4486
    ep_len_mean: 197.8
    success_rate: 0.9877
  - steps: 5505024
    learning_rate: 5.042304110247642e-05
    ep_rew_mean: 352.9473
    ep_len_mean: 195.17
    success_rate: 0.9744
  - steps: 5521408
    learning_rate: 4.908501432510093e-05
    ep_rew_mean: 358.2422
    ep_len_mean: 195.74
    success_rate: 0.9778
  - steps: 5537792
    learning_rate: 4.774698754772544e-05
    ep_rew_mean: 359.6726
    ep_len_mean: 198.02
    success_rate: 0.9884
  - steps: 5554176
    learning_rate: 4.640896077034995e-05
    ep_rew_mean: 361.6821
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5570560
    learning_rate: 4.507093399297446e-05
    ep_rew_mean: 358.3386
    ep_len_mean: 197.87
    success_rate: 0.9892
  - steps: 5586944
    learning_rate: 4.373290721559897e-05
    ep_rew_mean: 352.9544
    ep_len_mean: 195.76
    success_rate: 0.9765
  - steps: 5603328
    learning_rate: 4.239488043822348e-05
    ep_rew_mean: 351.583
    ep_len_mean: 195.0
    success_rate: 0.973
  - steps: 5619712
    learning_rate: 4.105685366084799e-05
    ep_rew_mean: 346.3827
    ep_len_mean: 193.77
    success_rate: 0.9674
  - steps: 5636096
    learning_rate: 3.97188268834725e-05
    ep_rew_mean: 362.5605
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5652480
    learning_rate: 3.838080010609701e-05
    ep_rew_mean: 337.678
    ep_len_mean: 188.73
    success_rate: 0.9383
  - steps: 5668864
    learning_rate: 3.704277332872152e-05
    ep_rew_mean: 360.7298
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5685248
    learning_rate: 3.5704746551346034e-05
    ep_rew_mean: 359.8501
    ep_len_mean: 197.82
    success_rate: 0.9881
  - steps: 5701632
    learning_rate: 3.4366719773970544e-05
    ep_rew_mean: 351.6242
    ep_len_mean: 195.35
    success_rate: 0.9753
  - steps: 5718016
    learning_rate: 3.3028692996595055e-05
    ep_rew_mean: 361.5606
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5734400
    learning_rate: 3.1690666219219565e-05
    ep_rew_mean: 360.0604
    ep_len_mean: 198.1
    success_rate: 0.9886
  - steps: 5750784
    learning_rate: 3.0352639441844076e-05
    ep_rew_mean: 355.1835
    ep_len_mean: 197.6
    success_rate: 0.9861
  - steps: 5767168
    learning_rate: 2.9014612664468586e-05
    ep_rew_mean: 364.3843
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5783552
    learning_rate: 2.7676585887093097e-05
    ep_rew_mean: 356.2653
    ep_len_mean: 196.38
    success_rate: 0.9792
  - steps: 5799936
    learning_rate: 2.6338559109717607e-05
    ep_rew_mean: 360.1197
    ep_len_mean: 197.49
    success_rate: 0.9853
  - steps: 5816320
    learning_rate: 2.500053415133152e-05
    ep_rew_mean: 363.241
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5832704
    learning_rate: 2.3662507373956032e-05
    ep_rew_mean: 362.0357
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5849088
    learning_rate: 2.2324480596580543e-05
    ep_rew_mean: 351.7493
    ep_len_mean: 195.07
    success_rate: 0.9733
  - steps: 5865472
    learning_rate: 2.0986453819205053e-05
    ep_rew_mean: 362.8732
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5881856
    learning_rate: 1.9648427041829564e-05
    ep_rew_mean: 359.8726
    ep_len_mean: 197.93
    success_rate: 0.9885
  - steps: 5898240
    learning_rate: 1.8310400264454074e-05
    ep_rew_mean: 363.6671
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5914624
    learning_rate: 1.6972373487078585e-05
    ep_rew_mean: 358.6859
    ep_len_mean: 197.48
    success_rate: 0.9873
  - steps: 5931008
    learning_rate: 1.5634346709703095e-05
    ep_rew_mean: 364.3495
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5947392
    learning_rate: 1.4296319932327606e-05
    ep_rew_mean: 362.7318
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5963776
    learning_rate: 1.2958293154952116e-05
    ep_rew_mean: 361.3241
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5980160
    learning_rate: 1.1620266377576627e-05
    ep_rew_mean: 350.7981
    ep_len_mean: 193.91
    success_rate: 0.9677
  - steps: 5996544
    learning_rate: 1.0282239600201137e-05
    ep_rew_mean: 363.5043
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 6012928
    learning_rate: 9.999999747378752e-06
    ep_rew_mean: 360.3338
    ep_len_mean: 200.0
    success_rate: 1.0
  criterion_met_at_steps: 1409024
  criterion_eval_seconds: 120.3
  train_seconds_without_eval: 292.57
  criterion_history:
  - success:
      nominal: 0.0
      wind2: 0.0
    passed: false
    train_seconds: 10.3
    timesteps: 212992
  - success:
      nominal: 0.015625
      wind2: 0.01171875
    passed: false
    train_seconds: 22.14
    timesteps: 409600
  - success:
      nominal: 0.47265625
      wind2: 0.375
    passed: false
    train_seconds: 33.78
    timesteps: 606208
  - success:
      nominal: 0.37109375
      wind2: 0.30859375
    passed: false
    train_seconds: 46.62
    timesteps: 802816
  - success:
      nominal: 0.89453125
      wind2: 0.83984375
    passed: false
    train_seconds: 62.33
    timesteps: 1015808
  - success:
      nominal: 0.92578125
      wind2: 0.9375
    passed: false
    train_seconds: 76.18
    timesteps: 1212416
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 88.75
    timesteps: 1409024
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 101.57
    timesteps: 1605632
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 111.49
    timesteps: 1802240
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 127.07
    timesteps: 2015232
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 141.2
    timesteps: 2211840
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 156.33
    timesteps: 2408448
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 166.11
    timesteps: 2605056
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 173.38
    timesteps: 2801664
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 181.06
    timesteps: 3014656
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 188.38
    timesteps: 3211264
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 194.59
    timesteps: 3407872
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 201.15
    timesteps: 3604480
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 209.49
    timesteps: 3801088
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 217.93
    timesteps: 4014080
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 225.83
    timesteps: 4210688
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 233.35
    timesteps: 4407296
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 241.48
    timesteps: 4603904
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 248.97
    timesteps: 4800512
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 258.13
    timesteps: 5013504
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 264.99
    timesteps: 5210112
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 271.49
    timesteps: 5406720
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 278.25
    timesteps: 5603328
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 285.74
    timesteps: 5816320
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 292.57
    timesteps: 6012928
