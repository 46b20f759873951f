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
    timesteps: null
    seed: 2
    num_envs: null
    out: /tmp/exp/W12_s2
    torch_threads: null
    env_threads: null
    checkpoint_every: null
    stop_on_criterion: false
    progress_bar: false
    tensorboard: false
    verbose: 1
    overrides:
      env:
        wind_speed:
        - 0.0
        - 12.0
      error_integral: 2.0
    init: null
    trust_pickle: false
    resume: null
    trainer: fast
  trainer: fast
  learner: native
  env_steps: 6012928
  wall_seconds: 164.99
  env_steps_per_second: 36444.6
  rollout_seconds: 25.13
  update_seconds: 111.19
  history:
  - steps: 16384
    learning_rate: 0.0004986619460396469
    ep_rew_mean: -25.2396
    ep_len_mean: 24.12
    success_rate: 0.0
  - steps: 32768
    learning_rate: 0.000497323926538229
    ep_rew_mean: -27.3791
    ep_len_mean: 27.48
    success_rate: 0.0
  - steps: 49152
    learning_rate: 0.0004959859070368111
    ep_rew_mean: -26.5999
    ep_len_mean: 27.76
    success_rate: 0.0
  - steps: 65536
    learning_rate: 0.0004946478875353932
    ep_rew_mean: -27.6755
    ep_len_mean: 28.1
    success_rate: 0.0
  - steps: 81920
    learning_rate: 0.0004933098680339754
    ep_rew_mean: -27.1537
    ep_len_mean: 27.83
    success_rate: 0.0
  - steps: 98304
    learning_rate: 0.0004919718485325575
    ep_rew_mean: -26.7508
    ep_len_mean: 28.2
    success_rate: 0.0
  - steps: 114688
    learning_rate: 0.0004906338290311396
    ep_rew_mean: -28.0379
    ep_len_mean: 28.61
    success_rate: 0.0
  - steps: 131072
    learning_rate: 0.0004892958095297217
    ep_rew_mean: -27.9636
    ep_len_mean: 29.05
    success_rate: 0.0
  - steps: 147456
    learning_rate: 0.0004879577609244734
    ep_rew_mean: -27.4767
    ep_len_mean: 28.19
    success_rate: 0.0
  - steps: 163840
    learning_rate: 0.00048661974142305553
    ep_rew_mean: -28.5564
    ep_len_mean: 29.17
    success_rate: 0.0
  - steps: 180224
    learning_rate: 0.0004852816928178072
    ep_rew_mean: -28.896
    ep_len_mean: 29.7
    success_rate: 0.0
  - steps: 196608
    learning_rate: 0.0004839436733163893
    ep_rew_mean: -28.3597
    ep_len_mean: 29.79
    success_rate: 0.0
  - steps: 212992
    learning_rate: 0.00048260565381497145
    ep_rew_mean: -27.7648
    ep_len_mean: 30.46
    success_rate: 0.0
  - steps: 229376
    learning_rate: 0.00048126763431355357
    ep_rew_mean: -27.4633
    ep_len_mean: 29.53
    success_rate: 0.0
  - steps: 245760
    learning_rate: 0.00047992958570830524
    ep_rew_mean: -28.3609
    ep_len_mean: 30.27
    success_rate: 0.0
  - steps: 262144
    learning_rate: 0.00047859156620688736
    ep_rew_mean: -25.7949
    ep_len_mean: 30.58
    success_rate: 0.0
  - steps: 278528
    learning_rate: 0.0004772535467054695
    ep_rew_mean: -25.2029
    ep_len_mean: 31.09
    success_rate: 0.0
  - steps: 294912
    learning_rate: 0.0004759155272040516
    ep_rew_mean: -28.5609
    ep_len_mean: 32.72
    success_rate: 0.0
  - steps: 311296
    learning_rate: 0.00047457750770263374
    ep_rew_mean: -25.6359
    ep_len_mean: 32.97
    success_rate: 0.0
  - steps: 327680
    learning_rate: 0.0004732394590973854
    ep_rew_mean: -26.8252
    ep_len_mean: 35.13
    success_rate: 0.0
  - steps: 344064
    learning_rate: 0.00047190143959596753
    ep_rew_mean: -27.3877
    ep_len_mean: 36.22
    success_rate: 0.0
  - steps: 360448
    learning_rate: 0.00047056342009454966
    ep_rew_mean: -23.96
    ep_len_mean: 36.75
    success_rate: 0.0
  - steps: 376832
    learning_rate: 0.0004692254005931318
    ep_rew_mean: -22.8775
    ep_len_mean: 38.91
    success_rate: 0.0
  - steps: 393216
    learning_rate: 0.00046788735198788345
    ep_rew_mean: -20.1634
    ep_len_mean: 40.68
    success_rate: 0.0
  - steps: 409600
    learning_rate: 0.0004665493324864656
    ep_rew_mean: -18.0113
    ep_len_mean: 46.05
    success_rate: 0.0
  - steps: 425984
    learning_rate: 0.0004652113129850477
    ep_rew_mean: -15.5168
    ep_len_mean: 52.14
    success_rate: 0.0
  - steps: 442368
    learning_rate: 0.0004638732934836298
    ep_rew_mean: -7.7433
    ep_len_mean: 57.59
    success_rate: 0.0
  - steps: 458752
    learning_rate: 0.0004625352448783815
    ep_rew_mean: 6.2615
    ep_len_mean: 62.97
    success_rate: 0.0086
  - steps: 475136
    learning_rate: 0.0004611972253769636
    ep_rew_mean: 12.8704
    ep_len_mean: 75.6
    success_rate: 0.0
  - steps: 491520
    learning_rate: 0.00045985920587554574
    ep_rew_mean: 37.9621
    ep_len_mean: 81.73
    success_rate: 0.0
  - steps: 507904
    learning_rate: 0.00045852118637412786
    ep_rew_mean: 64.7222
    ep_len_mean: 99.44
    success_rate: 0.0057
  - steps: 524288
    learning_rate: 0.00045718313776887953
    ep_rew_mean: 78.6736
    ep_len_mean: 98.14
    success_rate: 0.0083
  - steps: 540672
    learning_rate: 0.00045584511826746166
    ep_rew_mean: 102.5255
    ep_len_mean: 115.38
    success_rate: 0.0071
  - steps: 557056
    learning_rate: 0.0004545070987660438
    ep_rew_mean: 135.2749
    ep_len_mean: 128.29
    success_rate: 0.0473
  - steps: 573440
    learning_rate: 0.0004531690792646259
    ep_rew_mean: 131.4399
    ep_len_mean: 122.85
    success_rate: 0.0252
  - steps: 589824
    learning_rate: 0.0004518310306593776
    ep_rew_mean: 186.8541
    ep_len_mean: 150.71
    success_rate: 0.0594
  - steps: 606208
    learning_rate: 0.0004504930111579597
    ep_rew_mean: 184.0565
    ep_len_mean: 145.39
    success_rate: 0.0787
  - steps: 622592
    learning_rate: 0.0004491549916565418
    ep_rew_mean: 200.2092
    ep_len_mean: 150.14
    success_rate: 0.0918
  - steps: 638976
    learning_rate: 0.00044781697215512395
    ep_rew_mean: 198.5244
    ep_len_mean: 150.12
    success_rate: 0.1226
  - steps: 655360
    learning_rate: 0.0004464789235498756
    ep_rew_mean: 202.103
    ep_len_mean: 147.03
    success_rate: 0.0992
  - steps: 671744
    learning_rate: 0.00044514090404845774
    ep_rew_mean: 227.7085
    ep_len_mean: 159.67
    success_rate: 0.1856
  - steps: 688128
    learning_rate: 0.00044380288454703987
    ep_rew_mean: 216.5871
    ep_len_mean: 154.95
    success_rate: 0.1505
  - steps: 704512
    learning_rate: 0.000442464865045622
    ep_rew_mean: 235.6511
    ep_len_mean: 168.55
    success_rate: 0.2547
  - steps: 720896
    learning_rate: 0.00044112681644037366
    ep_rew_mean: 253.7111
    ep_len_mean: 173.6
    success_rate: 0.3069
  - steps: 737280
    learning_rate: 0.0004397887969389558
    ep_rew_mean: 246.3343
    ep_len_mean: 169.39
    success_rate: 0.3125
  - steps: 753664
    learning_rate: 0.0004384507774375379
    ep_rew_mean: 231.7145
    ep_len_mean: 162.5
    success_rate: 0.3364
  - steps: 770048
    learning_rate: 0.00043711275793612003
    ep_rew_mean: 259.8016
    ep_len_mean: 170.66
    success_rate: 0.4818
  - steps: 786432
    learning_rate: 0.0004357747093308717
    ep_rew_mean: 239.9855
    ep_len_mean: 162.94
    success_rate: 0.4625
  - steps: 802816
    learning_rate: 0.0004344366898294538
    ep_rew_mean: 279.8855
    ep_len_mean: 178.49
    success_rate: 0.4747
  - steps: 819200
    learning_rate: 0.00043309867032803595
    ep_rew_mean: 269.4502
    ep_len_mean: 173.16
    success_rate: 0.5
  - steps: 835584
    learning_rate: 0.0004317606508266181
    ep_rew_mean: 280.1318
    ep_len_mean: 179.05
    success_rate: 0.6316
  - steps: 851968
    learning_rate: 0.00043042260222136974
    ep_rew_mean: 275.2684
    ep_len_mean: 175.76
    success_rate: 0.5281
  - steps: 868352
    learning_rate: 0.00042908458271995187
    ep_rew_mean: 296.5975
    ep_len_mean: 185.06
    success_rate: 0.6542
  - steps: 884736
    learning_rate: 0.000427746563218534
    ep_rew_mean: 292.1114
    ep_len_mean: 181.6
    success_rate: 0.5844
  - steps: 901120
    learning_rate: 0.0004264085437171161
    ep_rew_mean: 287.8105
    ep_len_mean: 179.57
    success_rate: 0.7241
  - steps: 917504
    learning_rate: 0.0004250704951118678
    ep_rew_mean: 303.2036
    ep_len_mean: 187.81
    success_rate: 0.78
  - steps: 933888
    learning_rate: 0.0004237324756104499
    ep_rew_mean: 277.1608
    ep_len_mean: 173.81
    success_rate: 0.7159
  - steps: 950272
    learning_rate: 0.00042239445610903203
    ep_rew_mean: 302.2003
    ep_len_mean: 185.3
    success_rate: 0.7901
  - steps: 966656
    learning_rate: 0.00042105643660761416
    ep_rew_mean: 285.4364
    ep_len_mean: 177.26
    success_rate: 0.6667
  - steps: 983040
    learning_rate: 0.00041971838800236583
    ep_rew_mean: 276.7271
    ep_len_mean: 173.44
    success_rate: 0.6989
  - steps: 999424
    learning_rate: 0.00041838036850094795
    ep_rew_mean: 308.4001
    ep_len_mean: 187.38
    success_rate: 0.7083
  - steps: 1015808
    learning_rate: 0.0004170423489995301
    ep_rew_mean: 309.1694
    ep_len_mean: 187.33
    success_rate: 0.8163
  - steps: 1032192
    learning_rate: 0.0004157043294981122
    ep_rew_mean: 301.2825
    ep_len_mean: 182.99
    success_rate: 0.7549
  - steps: 1048576
    learning_rate: 0.00041436628089286387
    ep_rew_mean: 320.8983
    ep_len_mean: 193.95
    success_rate: 0.8448
  - steps: 1064960
    learning_rate: 0.000413028261391446
    ep_rew_mean: 325.3364
    ep_len_mean: 192.8
    success_rate: 0.8367
  - steps: 1081344
    learning_rate: 0.0004116902418900281
    ep_rew_mean: 297.3938
    ep_len_mean: 181.36
    success_rate: 0.7961
  - steps: 1097728
    learning_rate: 0.00041035222238861024
    ep_rew_mean: 307.6556
    ep_len_mean: 185.16
    success_rate: 0.7714
  - steps: 1114112
    learning_rate: 0.0004090141737833619
    ep_rew_mean: 334.5091
    ep_len_mean: 198.03
    success_rate: 0.8837
  - steps: 1130496
    learning_rate: 0.00040767615428194404
    ep_rew_mean: 331.6739
    ep_len_mean: 196.51
    success_rate: 0.9072
  - steps: 1146880
    learning_rate: 0.00040633813478052616
    ep_rew_mean: 303.5515
    ep_len_mean: 181.0
    success_rate: 0.8
  - steps: 1163264
    learning_rate: 0.0004050001152791083
    ep_rew_mean: 323.8161
    ep_len_mean: 193.5
    success_rate: 0.9286
  - steps: 1179648
    learning_rate: 0.00040366206667385995
    ep_rew_mean: 326.2604
    ep_len_mean: 193.85
    success_rate: 0.8901
  - steps: 1196032
    learning_rate: 0.0004023240471724421
    ep_rew_mean: 334.3846
    ep_len_mean: 195.42
    success_rate: 0.9474
  - steps: 1212416
    learning_rate: 0.0004009860276710242
    ep_rew_mean: 336.3779
    ep_len_mean: 197.81
    success_rate: 0.9157
  - steps: 1228800
    learning_rate: 0.00039964800816960633
    ep_rew_mean: 318.284
    ep_len_mean: 190.28
    success_rate: 0.8925
  - steps: 1245184
    learning_rate: 0.000398309959564358
    ep_rew_mean: 337.8677
    ep_len_mean: 197.72
    success_rate: 0.925
  - steps: 1261568
    learning_rate: 0.0003969719400629401
    ep_rew_mean: 341.4745
    ep_len_mean: 197.65
    success_rate: 0.9231
  - steps: 1277952
    learning_rate: 0.00039563392056152225
    ep_rew_mean: 324.6413
    ep_len_mean: 190.16
    success_rate: 0.913
  - steps: 1294336
    learning_rate: 0.00039429590106010437
    ep_rew_mean: 339.2231
    ep_len_mean: 197.94
    success_rate: 0.9195
  - steps: 1310720
    learning_rate: 0.00039295785245485604
    ep_rew_mean: 339.9473
    ep_len_mean: 197.53
    success_rate: 0.8889
  - steps: 1327104
    learning_rate: 0.00039161983295343816
    ep_rew_mean: 326.623
    ep_len_mean: 192.28
    success_rate: 0.9158
  - steps: 1343488
    learning_rate: 0.0003902818134520203
    ep_rew_mean: 330.2029
    ep_len_mean: 192.01
    success_rate: 0.9333
  - steps: 1359872
    learning_rate: 0.0003889437939506024
    ep_rew_mean: 337.9
    ep_len_mean: 194.79
    success_rate: 0.9412
  - steps: 1376256
    learning_rate: 0.00038760577444918454
    ep_rew_mean: 338.1849
    ep_len_mean: 194.06
    success_rate: 0.957
  - steps: 1392640
    learning_rate: 0.0003862677258439362
    ep_rew_mean: 331.7623
    ep_len_mean: 192.42
    success_rate: 0.9032
  - steps: 1409024
    learning_rate: 0.00038492970634251833
    ep_rew_mean: 320.6277
    ep_len_mean: 187.92
    success_rate: 0.9211
  - steps: 1425408
    learning_rate: 0.00038359168684110045
    ep_rew_mean: 329.7875
    ep_len_mean: 191.36
    success_rate: 0.9286
  - steps: 1441792
    learning_rate: 0.0003822536673396826
    ep_rew_mean: 329.9663
    ep_len_mean: 191.23
    success_rate: 0.899
  - steps: 1458176
    learning_rate: 0.00038091561873443425
    ep_rew_mean: 318.9271
    ep_len_mean: 184.95
    success_rate: 0.8933
  - steps: 1474560
    learning_rate: 0.00037957759923301637
    ep_rew_mean: 333.7639
    ep_len_mean: 193.75
    success_rate: 0.908
  - steps: 1490944
    learning_rate: 0.0003782395797315985
    ep_rew_mean: 332.4554
    ep_len_mean: 192.88
    success_rate: 0.9175
  - steps: 1507328
    learning_rate: 0.0003769015602301806
    ep_rew_mean: 343.361
    ep_len_mean: 197.66
    success_rate: 0.9452
  - steps: 1523712
    learning_rate: 0.0003755635116249323
    ep_rew_mean: 336.6615
    ep_len_mean: 192.94
    success_rate: 0.9351
  - steps: 1540096
    learning_rate: 0.0003742254921235144
    ep_rew_mean: 334.1781
    ep_len_mean: 191.46
    success_rate: 0.9444
  - steps: 1556480
    learning_rate: 0.00037288747262209654
    ep_rew_mean: 347.7273
    ep_len_mean: 197.22
    success_rate: 0.9853
  - steps: 1572864
    learning_rate: 0.00037154945312067866
    ep_rew_mean: 342.3999
    ep_len_mean: 197.48
    success_rate: 0.974
  - steps: 1589248
    learning_rate: 0.00037021140451543033
    ep_rew_mean: 341.1267
    ep_len_mean: 196.21
    success_rate: 0.9388
  - steps: 1605632
    learning_rate: 0.00036887338501401246
    ep_rew_mean: 331.9478
    ep_len_mean: 190.95
    success_rate: 0.9241
  - steps: 1622016
    learning_rate: 0.0003675353655125946
    ep_rew_mean: 342.8317
    ep_len_mean: 197.55
    success_rate: 0.9605
  - steps: 1638400
    learning_rate: 0.0003661973460111767
    ep_rew_mean: 346.7843
    ep_len_mean: 198.04
    success_rate: 0.9326
  - steps: 1654784
    learning_rate: 0.0003648592974059284
    ep_rew_mean: 347.3318
    ep_len_mean: 197.75
    success_rate: 0.9524
  - steps: 1671168
    learning_rate: 0.0003635212779045105
    ep_rew_mean: 339.3245
    ep_len_mean: 195.23
    success_rate: 0.9487
  - steps: 1687552
    learning_rate: 0.0003621832584030926
    ep_rew_mean: 340.3778
    ep_len_mean: 195.35
    success_rate: 0.9634
  - steps: 1703936
    learning_rate: 0.00036084523890167475
    ep_rew_mean: 337.5165
    ep_len_mean: 192.42
    success_rate: 0.9592
  - steps: 1720320
    learning_rate: 0.0003595071902964264
    ep_rew_mean: 351.4813
    ep_len_mean: 200.0
    success_rate: 0.9855
  - steps: 1736704
    learning_rate: 0.00035816917079500854
    ep_rew_mean: 356.0064
    ep_len_mean: 200.0
    success_rate: 0.9881
  - steps: 1753088
    learning_rate: 0.00035683115129359066
    ep_rew_mean: 340.7353
    ep_len_mean: 194.45
    success_rate: 0.9293
  - steps: 1769472
    learning_rate: 0.0003554931317921728
    ep_rew_mean: 338.1188
    ep_len_mean: 194.72
    success_rate: 0.9706
  - steps: 1785856
    learning_rate: 0.00035415508318692446
    ep_rew_mean: 339.6369
    ep_len_mean: 193.92
    success_rate: 0.954
  - steps: 1802240
    learning_rate: 0.0003528170636855066
    ep_rew_mean: 337.5313
    ep_len_mean: 192.25
    success_rate: 0.9485
  - steps: 1818624
    learning_rate: 0.0003514790441840887
    ep_rew_mean: 346.1064
    ep_len_mean: 197.63
    success_rate: 0.9863
  - steps: 1835008
    learning_rate: 0.00035014102468267083
    ep_rew_mean: 343.8819
    ep_len_mean: 195.48
    success_rate: 0.9753
  - steps: 1851392
    learning_rate: 0.0003488029760774225
    ep_rew_mean: 339.4338
    ep_len_mean: 192.72
    success_rate: 0.9485
  - steps: 1867776
    learning_rate: 0.0003474649565760046
    ep_rew_mean: 355.8311
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1884160
    learning_rate: 0.00034612693707458675
    ep_rew_mean: 349.9571
    ep_len_mean: 197.67
    success_rate: 0.9759
  - steps: 1900544
    learning_rate: 0.0003447889175731689
    ep_rew_mean: 344.8156
    ep_len_mean: 195.93
    success_rate: 0.9663
  - steps: 1916928
    learning_rate: 0.00034345086896792054
    ep_rew_mean: 334.3209
    ep_len_mean: 190.65
    success_rate: 0.9146
  - steps: 1933312
    learning_rate: 0.00034211284946650267
    ep_rew_mean: 353.1252
    ep_len_mean: 200.0
    success_rate: 0.9868
  - steps: 1949696
    learning_rate: 0.0003407748299650848
    ep_rew_mean: 346.4634
    ep_len_mean: 196.41
    success_rate: 0.9691
  - steps: 1966080
    learning_rate: 0.0003394368104636669
    ep_rew_mean: 343.4091
    ep_len_mean: 194.83
    success_rate: 0.9474
  - steps: 1982464
    learning_rate: 0.0003380987618584186
    ep_rew_mean: 348.7999
    ep_len_mean: 197.39
    success_rate: 0.9733
  - steps: 1998848
    learning_rate: 0.0003367607423570007
    ep_rew_mean: 353.9152
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2015232
    learning_rate: 0.00033542272285558283
    ep_rew_mean: 345.8919
    ep_len_mean: 195.56
    success_rate: 0.9756
  - steps: 2031616
    learning_rate: 0.00033408470335416496
    ep_rew_mean: 337.1943
    ep_len_mean: 193.09
    success_rate: 0.9605
  - steps: 2048000
    learning_rate: 0.0003327466547489166
    ep_rew_mean: 355.3866
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2064384
    learning_rate: 0.00033140863524749875
    ep_rew_mean: 350.4007
    ep_len_mean: 197.99
    success_rate: 0.9885
  - steps: 2080768
    learning_rate: 0.0003300706157460809
    ep_rew_mean: 349.2873
    ep_len_mean: 195.18
    success_rate: 0.9605
  - steps: 2097152
    learning_rate: 0.000328732596244663
    ep_rew_mean: 351.2076
    ep_len_mean: 197.8
    success_rate: 0.9873
  - steps: 2113536
    learning_rate: 0.00032739454763941467
    ep_rew_mean: 348.8701
    ep_len_mean: 196.05
    success_rate: 0.9694
  - steps: 2129920
    learning_rate: 0.0003260565281379968
    ep_rew_mean: 357.3729
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2146304
    learning_rate: 0.0003247185086365789
    ep_rew_mean: 351.2653
    ep_len_mean: 197.98
    success_rate: 0.9885
  - steps: 2162688
    learning_rate: 0.00032338048913516104
    ep_rew_mean: 354.0011
    ep_len_mean: 198.05
    success_rate: 0.9684
  - steps: 2179072
    learning_rate: 0.0003220424405299127
    ep_rew_mean: 349.1003
    ep_len_mean: 197.39
    success_rate: 0.9851
  - steps: 2195456
    learning_rate: 0.00032070442102849483
    ep_rew_mean: 357.2001
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2211840
    learning_rate: 0.00031936640152707696
    ep_rew_mean: 346.1442
    ep_len_mean: 196.08
    success_rate: 0.978
  - steps: 2228224
    learning_rate: 0.0003180283820256591
    ep_rew_mean: 346.9137
    ep_len_mean: 197.49
    success_rate: 0.9867
  - steps: 2244608
    learning_rate: 0.00031669033342041075
    ep_rew_mean: 351.0732
    ep_len_mean: 197.86
    success_rate: 0.9753
  - steps: 2260992
    learning_rate: 0.0003153523139189929
    ep_rew_mean: 352.5001
    ep_len_mean: 198.09
    success_rate: 0.989
  - steps: 2277376
    learning_rate: 0.000314014294417575
    ep_rew_mean: 347.5082
    ep_len_mean: 195.44
    success_rate: 0.975
  - steps: 2293760
    learning_rate: 0.0003126762749161571
    ep_rew_mean: 358.9539
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2310144
    learning_rate: 0.0003113382263109088
    ep_rew_mean: 338.8755
    ep_len_mean: 192.27
    success_rate: 0.956
  - steps: 2326528
    learning_rate: 0.0003100002068094909
    ep_rew_mean: 353.5251
    ep_len_mean: 197.84
    success_rate: 0.9877
  - steps: 2342912
    learning_rate: 0.00030866218730807304
    ep_rew_mean: 351.5907
    ep_len_mean: 197.66
    success_rate: 0.9737
  - steps: 2359296
    learning_rate: 0.00030732416780665517
    ep_rew_mean: 345.7813
    ep_len_mean: 194.64
    success_rate: 0.97
  - steps: 2375680
    learning_rate: 0.00030598611920140684
    ep_rew_mean: 356.7675
    ep_len_mean: 200.0
    success_rate: 0.9861
  - steps: 2392064
    learning_rate: 0.00030464809969998896
    ep_rew_mean: 356.1738
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2408448
    learning_rate: 0.0003033100801985711
    ep_rew_mean: 352.0408
    ep_len_mean: 198.24
    success_rate: 0.9898
  - steps: 2424832
    learning_rate: 0.0003019720606971532
    ep_rew_mean: 350.6303
    ep_len_mean: 197.52
    success_rate: 0.9873
  - steps: 2441216
    learning_rate: 0.00030063404119573534
    ep_rew_mean: 353.8158
    ep_len_mean: 197.52
    success_rate: 0.9863
  - steps: 2457600
    learning_rate: 0.000299295992590487
    ep_rew_mean: 351.5958
    ep_len_mean: 197.77
    success_rate: 0.9886
  - steps: 2473984
    learning_rate: 0.00029795797308906913
    ep_rew_mean: 346.8357
    ep_len_mean: 195.87
    success_rate: 0.9775
  - steps: 2490368
    learning_rate: 0.00029661995358765125
    ep_rew_mean: 351.7352
    ep_len_mean: 197.69
    success_rate: 0.973
  - steps: 2506752
    learning_rate: 0.0002952819340862334
    ep_rew_mean: 342.434
    ep_len_mean: 192.81
    success_rate: 0.9625
  - steps: 2523136
    learning_rate: 0.00029394388548098505
    ep_rew_mean: 358.5572
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2539520
    learning_rate: 0.00029260586597956717
    ep_rew_mean: 355.4645
    ep_len_mean: 200.0
    success_rate: 0.9844
  - steps: 2555904
    learning_rate: 0.0002912678464781493
    ep_rew_mean: 353.4728
    ep_len_mean: 197.79
    success_rate: 0.9765
  - steps: 2572288
    learning_rate: 0.0002899298269767314
    ep_rew_mean: 357.4006
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2588672
    learning_rate: 0.0002885917783714831
    ep_rew_mean: 358.4995
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2605056
    learning_rate: 0.0002872537588700652
    ep_rew_mean: 350.9179
    ep_len_mean: 197.83
    success_rate: 0.9767
  - steps: 2621440
    learning_rate: 0.00028591573936864734
    ep_rew_mean: 345.3622
    ep_len_mean: 194.27
    success_rate: 0.9681
  - steps: 2637824
    learning_rate: 0.00028457771986722946
    ep_rew_mean: 357.2533
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2654208
    learning_rate: 0.00028323967126198113
    ep_rew_mean: 348.7197
    ep_len_mean: 195.19
    success_rate: 0.975
  - steps: 2670592
    learning_rate: 0.00028190165176056325
    ep_rew_mean: 349.8838
    ep_len_mean: 196.13
    success_rate: 0.9787
  - steps: 2686976
    learning_rate: 0.0002805636322591454
    ep_rew_mean: 357.2765
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2703360
    learning_rate: 0.0002792256127577275
    ep_rew_mean: 348.6715
    ep_len_mean: 195.65
    success_rate: 0.9747
  - steps: 2719744
    learning_rate: 0.00027788756415247917
    ep_rew_mean: 346.8165
    ep_len_mean: 195.93
    success_rate: 0.9787
  - steps: 2736128
    learning_rate: 0.0002765495446510613
    ep_rew_mean: 355.2831
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2752512
    learning_rate: 0.0002752115251496434
    ep_rew_mean: 349.7631
    ep_len_mean: 195.33
    success_rate: 0.9737
  - steps: 2768896
    learning_rate: 0.00027387350564822555
    ep_rew_mean: 352.7285
    ep_len_mean: 198.1
    success_rate: 0.9898
  - steps: 2785280
    learning_rate: 0.0002725354570429772
    ep_rew_mean: 352.5629
    ep_len_mean: 197.74
    success_rate: 0.987
  - steps: 2801664
    learning_rate: 0.00027119743754155934
    ep_rew_mean: 351.5159
    ep_len_mean: 197.63
    success_rate: 0.9857
  - steps: 2818048
    learning_rate: 0.00026985941804014146
    ep_rew_mean: 347.1892
    ep_len_mean: 194.48
    success_rate: 0.97
  - steps: 2834432
    learning_rate: 0.0002685213985387236
    ep_rew_mean: 355.0202
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2850816
    learning_rate: 0.00026718334993347526
    ep_rew_mean: 349.5376
    ep_len_mean: 197.36
    success_rate: 0.9722
  - steps: 2867200
    learning_rate: 0.0002658453304320574
    ep_rew_mean: 346.3325
    ep_len_mean: 194.16
    success_rate: 0.967
  - steps: 2883584
    learning_rate: 0.0002645073109306395
    ep_rew_mean: 359.4193
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2899968
    learning_rate: 0.00026316929142922163
    ep_rew_mean: 359.7534
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2916352
    learning_rate: 0.0002618312428239733
    ep_rew_mean: 355.2817
    ep_len_mean: 197.72
    success_rate: 0.9873
  - steps: 2932736
    learning_rate: 0.0002604932233225554
    ep_rew_mean: 358.8947
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2949120
    learning_rate: 0.00025915520382113755
    ep_rew_mean: 359.6148
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2965504
    learning_rate: 0.00025781718431971967
    ep_rew_mean: 353.0377
    ep_len_mean: 195.41
    success_rate: 0.9756
  - steps: 2981888
    learning_rate: 0.00025647913571447134
    ep_rew_mean: 352.9177
    ep_len_mean: 196.5
    success_rate: 0.9717
  - steps: 2998272
    learning_rate: 0.00025514111621305346
    ep_rew_mean: 358.5732
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3014656
    learning_rate: 0.0002538030967116356
    ep_rew_mean: 358.1986
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3031040
    learning_rate: 0.0002524650772102177
    ep_rew_mean: 355.6889
    ep_len_mean: 198.22
    success_rate: 0.9898
  - steps: 3047424
    learning_rate: 0.0002511270286049694
    ep_rew_mean: 347.9597
    ep_len_mean: 195.3
    success_rate: 0.9726
  - steps: 3063808
    learning_rate: 0.0002497890091035515
    ep_rew_mean: 353.5796
    ep_len_mean: 197.65
    success_rate: 0.9873
  - steps: 3080192
    learning_rate: 0.00024845098960213363
    ep_rew_mean: 355.9278
    ep_len_mean: 197.98
    success_rate: 0.9894
  - steps: 3096576
    learning_rate: 0.00024711297010071576
    ep_rew_mean: 360.5243
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3112960
    learning_rate: 0.0002457749214954674
    ep_rew_mean: 354.3528
    ep_len_mean: 197.68
    success_rate: 0.987
  - steps: 3129344
    learning_rate: 0.00024443690199404955
    ep_rew_mean: 360.7916
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3145728
    learning_rate: 0.00024309888249263167
    ep_rew_mean: 355.524
    ep_len_mean: 197.75
    success_rate: 0.9875
  - steps: 3162112
    learning_rate: 0.00024176084843929857
    ep_rew_mean: 358.4408
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3178496
    learning_rate: 0.0002404228289378807
    ep_rew_mean: 351.5659
    ep_len_mean: 196.31
    success_rate: 0.9796
  - steps: 3194880
    learning_rate: 0.0002390847948845476
    ep_rew_mean: 357.661
    ep_len_mean: 200.0
    success_rate: 0.987
  - steps: 3211264
    learning_rate: 0.00023774677538312972
    ep_rew_mean: 360.1502
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3227648
    learning_rate: 0.0002364087413297966
    ep_rew_mean: 360.4677
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3244032
    learning_rate: 0.00023507072182837874
    ep_rew_mean: 348.967
    ep_len_mean: 195.48
    success_rate: 0.9759
  - steps: 3260416
    learning_rate: 0.00023373268777504563
    ep_rew_mean: 359.4393
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3276800
    learning_rate: 0.00023239466827362776
    ep_rew_mean: 360.53
    ep_len_mean: 200.0
    success_rate: 0.9884
  - steps: 3293184
    learning_rate: 0.00023105663422029465
    ep_rew_mean: 352.692
    ep_len_mean: 197.92
    success_rate: 0.989
  - steps: 3309568
    learning_rate: 0.00022971861471887678
    ep_rew_mean: 342.7571
    ep_len_mean: 192.35
    success_rate: 0.9583
  - steps: 3325952
    learning_rate: 0.00022838058066554368
    ep_rew_mean: 358.9764
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3342336
    learning_rate: 0.0002270425611641258
    ep_rew_mean: 352.3146
    ep_len_mean: 196.6
    success_rate: 0.972
  - steps: 3358720
    learning_rate: 0.0002257045271107927
    ep_rew_mean: 356.8613
    ep_len_mean: 197.05
    success_rate: 0.9841
  - steps: 3375104
    learning_rate: 0.00022436650760937482
    ep_rew_mean: 361.3868
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3391488
    learning_rate: 0.00022302847355604172
    ep_rew_mean: 357.8273
    ep_len_mean: 198.17
    success_rate: 0.9903
  - steps: 3407872
    learning_rate: 0.00022169045405462384
    ep_rew_mean: 354.6824
    ep_len_mean: 197.19
    success_rate: 0.9841
  - steps: 3424256
    learning_rate: 0.00022035242000129074
    ep_rew_mean: 362.7275
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3440640
    learning_rate: 0.00021901440049987286
    ep_rew_mean: 358.6775
    ep_len_mean: 197.95
    success_rate: 0.9892
  - steps: 3457024
    learning_rate: 0.00021767636644653976
    ep_rew_mean: 360.5302
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3473408
    learning_rate: 0.00021633834694512188
    ep_rew_mean: 358.8694
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3489792
    learning_rate: 0.00021500031289178878
    ep_rew_mean: 356.5586
    ep_len_mean: 197.91
    success_rate: 0.989
  - steps: 3506176
    learning_rate: 0.0002136622933903709
    ep_rew_mean: 358.3555
    ep_len_mean: 197.81
    success_rate: 0.9875
  - steps: 3522560
    learning_rate: 0.00021232427388895303
    ep_rew_mean: 353.1301
    ep_len_mean: 195.57
    success_rate: 0.975
  - steps: 3538944
    learning_rate: 0.00021098623983561993
    ep_rew_mean: 344.8759
    ep_len_mean: 192.33
    success_rate: 0.9588
  - steps: 3555328
    learning_rate: 0.00020964822033420205
    ep_rew_mean: 360.6984
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3571712
    learning_rate: 0.00020831018628086895
    ep_rew_mean: 362.4123
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3588096
    learning_rate: 0.00020697216677945107
    ep_rew_mean: 358.9495
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3604480
    learning_rate: 0.00020563413272611797
    ep_rew_mean: 356.7809
    ep_len_mean: 197.54
    success_rate: 0.9875
  - steps: 3620864
    learning_rate: 0.0002042961132247001
    ep_rew_mean: 357.1212
    ep_len_mean: 197.25
    success_rate: 0.9859
  - steps: 3637248
    learning_rate: 0.000202958079171367
    ep_rew_mean: 359.5898
    ep_len_mean: 198.07
    success_rate: 0.9894
  - steps: 3653632
    learning_rate: 0.00020162005966994911
    ep_rew_mean: 348.8011
    ep_len_mean: 193.59
    success_rate: 0.9651
  - steps: 3670016
    learning_rate: 0.000200282025616616
    ep_rew_mean: 362.3576
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3686400
    learning_rate: 0.00019894400611519814
    ep_rew_mean: 361.2127
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3702784
    learning_rate: 0.00019760597206186503
    ep_rew_mean: 361.7541
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3719168
    learning_rate: 0.00019626795256044716
    ep_rew_mean: 357.1463
    ep_len_mean: 197.5
    success_rate: 0.9857
  - steps: 3735552
    learning_rate: 0.00019492991850711405
    ep_rew_mean: 356.6457
    ep_len_mean: 197.68
    success_rate: 0.9868
  - steps: 3751936
    learning_rate: 0.00019359189900569618
    ep_rew_mean: 357.3001
    ep_len_mean: 198.32
    success_rate: 0.9905
  - steps: 3768320
    learning_rate: 0.00019225386495236307
    ep_rew_mean: 359.3158
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3784704
    learning_rate: 0.0001909158454509452
    ep_rew_mean: 361.6424
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3801088
    learning_rate: 0.0001895778113976121
    ep_rew_mean: 352.9224
    ep_len_mean: 196.58
    success_rate: 0.9804
  - steps: 3817472
    learning_rate: 0.00018823979189619422
    ep_rew_mean: 354.8369
    ep_len_mean: 197.11
    success_rate: 0.9846
  - steps: 3833856
    learning_rate: 0.00018690175784286112
    ep_rew_mean: 350.9969
    ep_len_mean: 195.85
    success_rate: 0.9767
  - steps: 3850240
    learning_rate: 0.00018556373834144324
    ep_rew_mean: 352.8496
    ep_len_mean: 196.18
    success_rate: 0.9783
  - steps: 3866624
    learning_rate: 0.00018422570428811014
    ep_rew_mean: 361.9686
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3883008
    learning_rate: 0.00018288768478669226
    ep_rew_mean: 347.7752
    ep_len_mean: 193.22
    success_rate: 0.9639
  - steps: 3899392
    learning_rate: 0.00018154965073335916
    ep_rew_mean: 351.7052
    ep_len_mean: 196.23
    success_rate: 0.9783
  - steps: 3915776
    learning_rate: 0.00018021163123194128
    ep_rew_mean: 362.156
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3932160
    learning_rate: 0.00017887359717860818
    ep_rew_mean: 343.6112
    ep_len_mean: 191.18
    success_rate: 0.9512
  - steps: 3948544
    learning_rate: 0.0001775355776771903
    ep_rew_mean: 346.2564
    ep_len_mean: 194.17
    success_rate: 0.9684
  - steps: 3964928
    learning_rate: 0.0001761975436238572
    ep_rew_mean: 351.8912
    ep_len_mean: 195.61
    success_rate: 0.975
  - steps: 3981312
    learning_rate: 0.00017485952412243932
    ep_rew_mean: 354.9837
    ep_len_mean: 195.46
    success_rate: 0.9753
  - steps: 3997696
    learning_rate: 0.00017352149006910622
    ep_rew_mean: 350.492
    ep_len_mean: 193.92
    success_rate: 0.967
  - steps: 4014080
    learning_rate: 0.00017218347056768835
    ep_rew_mean: 357.5616
    ep_len_mean: 197.89
    success_rate: 0.9881
  - steps: 4030464
    learning_rate: 0.00017084543651435524
    ep_rew_mean: 355.459
    ep_len_mean: 197.44
    success_rate: 0.9857
  - steps: 4046848
    learning_rate: 0.00016950741701293737
    ep_rew_mean: 362.2058
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4063232
    learning_rate: 0.00016816938295960426
    ep_rew_mean: 351.4321
    ep_len_mean: 195.95
    success_rate: 0.9773
  - steps: 4079616
    learning_rate: 0.0001668313634581864
    ep_rew_mean: 356.9525
    ep_len_mean: 197.37
    success_rate: 0.9853
  - steps: 4096000
    learning_rate: 0.00016549332940485328
    ep_rew_mean: 364.3923
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4112384
    learning_rate: 0.0001641553099034354
    ep_rew_mean: 357.931
    ep_len_mean: 198.15
    success_rate: 0.9894
  - steps: 4128768
    learning_rate: 0.0001628172758501023
    ep_rew_mean: 355.1398
    ep_len_mean: 197.47
    success_rate: 0.9853
  - steps: 4145152
    learning_rate: 0.00016147925634868443
    ep_rew_mean: 360.1619
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4161536
    learning_rate: 0.00016014122229535133
    ep_rew_mean: 357.7285
    ep_len_mean: 198.28
    success_rate: 0.9905
  - steps: 4177920
    learning_rate: 0.00015880320279393345
    ep_rew_mean: 362.2081
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4194304
    learning_rate: 0.00015746516874060035
    ep_rew_mean: 360.3995
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4210688
    learning_rate: 0.00015612714923918247
    ep_rew_mean: 356.748
    ep_len_mean: 198.19
    success_rate: 0.9904
  - steps: 4227072
    learning_rate: 0.00015478911518584937
    ep_rew_mean: 354.908
    ep_len_mean: 197.06
    success_rate: 0.9839
  - steps: 4243456
    learning_rate: 0.0001534510956844315
    ep_rew_mean: 361.8771
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4259840
    learning_rate: 0.0001521130616310984
    ep_rew_mean: 358.3498
    ep_len_mean: 197.88
    success_rate: 0.9783
  - steps: 4276224
    learning_rate: 0.00015077504212968051
    ep_rew_mean: 352.1916
    ep_len_mean: 195.36
    success_rate: 0.9737
  - steps: 4292608
    learning_rate: 0.0001494370080763474
    ep_rew_mean: 355.6729
    ep_len_mean: 197.83
    success_rate: 0.9878
  - steps: 4308992
    learning_rate: 0.00014809898857492954
    ep_rew_mean: 357.6961
    ep_len_mean: 198.09
    success_rate: 0.9891
  - steps: 4325376
    learning_rate: 0.00014676095452159643
    ep_rew_mean: 359.9283
    ep_len_mean: 200.0
    success_rate: 0.9868
  - steps: 4341760
    learning_rate: 0.00014542293502017856
    ep_rew_mean: 357.375
    ep_len_mean: 197.95
    success_rate: 0.988
  - steps: 4358144
    learning_rate: 0.00014408490096684545
    ep_rew_mean: 358.755
    ep_len_mean: 197.97
    success_rate: 0.9888
  - steps: 4374528
    learning_rate: 0.00014274688146542758
    ep_rew_mean: 358.3972
    ep_len_mean: 197.85
    success_rate: 0.9878
  - steps: 4390912
    learning_rate: 0.00014140884741209447
    ep_rew_mean: 361.3523
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4407296
    learning_rate: 0.0001400708279106766
    ep_rew_mean: 351.2601
    ep_len_mean: 195.94
    success_rate: 0.9659
  - steps: 4423680
    learning_rate: 0.0001387327938573435
    ep_rew_mean: 350.0886
    ep_len_mean: 193.62
    success_rate: 0.9663
  - steps: 4440064
    learning_rate: 0.00013739477435592562
    ep_rew_mean: 363.2277
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4456448
    learning_rate: 0.00013605674030259252
    ep_rew_mean: 354.2199
    ep_len_mean: 195.81
    success_rate: 0.9775
  - steps: 4472832
    learning_rate: 0.00013471872080117464
    ep_rew_mean: 349.1324
    ep_len_mean: 193.85
    success_rate: 0.967
  - steps: 4489216
    learning_rate: 0.00013338068674784154
    ep_rew_mean: 357.2047
    ep_len_mean: 197.52
    success_rate: 0.9859
  - steps: 4505600
    learning_rate: 0.00013204266724642366
    ep_rew_mean: 348.8422
    ep_len_mean: 193.58
    success_rate: 0.9647
  - steps: 4521984
    learning_rate: 0.00013070463319309056
    ep_rew_mean: 361.7042
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4538368
    learning_rate: 0.00012936661369167268
    ep_rew_mean: 360.8695
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4554752
    learning_rate: 0.00012802857963833958
    ep_rew_mean: 360.6236
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4571136
    learning_rate: 0.0001266905601369217
    ep_rew_mean: 358.1694
    ep_len_mean: 198.31
    success_rate: 0.9905
  - steps: 4587520
    learning_rate: 0.0001253525260835886
    ep_rew_mean: 359.4682
    ep_len_mean: 196.98
    success_rate: 0.9848
  - steps: 4603904
    learning_rate: 0.00012401450658217072
    ep_rew_mean: 359.2363
    ep_len_mean: 197.76
    success_rate: 0.9873
  - steps: 4620288
    learning_rate: 0.00012267648708075285
    ep_rew_mean: 355.2085
    ep_len_mean: 196.47
    success_rate: 0.9806
  - steps: 4636672
    learning_rate: 0.00012133845302741975
    ep_rew_mean: 349.9125
    ep_len_mean: 194.23
    success_rate: 0.9692
  - steps: 4653056
    learning_rate: 0.00012000042625004426
    ep_rew_mean: 361.883
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4669440
    learning_rate: 0.00011866239947266877
    ep_rew_mean: 358.7947
    ep_len_mean: 197.99
    success_rate: 0.9889
  - steps: 4685824
    learning_rate: 0.00011732437269529328
    ep_rew_mean: 361.4531
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4702208
    learning_rate: 0.00011598634591791779
    ep_rew_mean: 362.128
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4718592
    learning_rate: 0.0001146483191405423
    ep_rew_mean: 359.7661
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4734976
    learning_rate: 0.00011331029236316681
    ep_rew_mean: 357.2561
    ep_len_mean: 197.69
    success_rate: 0.9872
  - steps: 4751360
    learning_rate: 0.00011197226558579132
    ep_rew_mean: 358.5541
    ep_len_mean: 197.93
    success_rate: 0.9877
  - steps: 4767744
    learning_rate: 0.00011063423880841583
    ep_rew_mean: 354.6347
    ep_len_mean: 196.01
    success_rate: 0.9775
  - steps: 4784128
    learning_rate: 0.00010929621203104034
    ep_rew_mean: 354.6746
    ep_len_mean: 195.63
    success_rate: 0.9767
  - steps: 4800512
    learning_rate: 0.00010795818525366485
    ep_rew_mean: 357.0659
    ep_len_mean: 197.54
    success_rate: 0.9868
  - steps: 4816896
    learning_rate: 0.00010662015847628936
    ep_rew_mean: 353.4885
    ep_len_mean: 195.85
    success_rate: 0.9775
  - steps: 4833280
    learning_rate: 0.00010528213169891387
    ep_rew_mean: 358.9235
    ep_len_mean: 198.0
    success_rate: 0.9888
  - steps: 4849664
    learning_rate: 0.00010394410492153838
    ep_rew_mean: 351.4812
    ep_len_mean: 194.81
    success_rate: 0.9714
  - steps: 4866048
    learning_rate: 0.0001026060781441629
    ep_rew_mean: 356.5391
    ep_len_mean: 197.88
    success_rate: 0.9888
  - steps: 4882432
    learning_rate: 0.0001012680513667874
    ep_rew_mean: 349.8025
    ep_len_mean: 194.05
    success_rate: 0.967
  - steps: 4898816
    learning_rate: 9.993002458941191e-05
    ep_rew_mean: 356.9993
    ep_len_mean: 197.4
    success_rate: 0.9861
  - steps: 4915200
    learning_rate: 9.859199781203642e-05
    ep_rew_mean: 354.5205
    ep_len_mean: 197.78
    success_rate: 0.9882
  - steps: 4931584
    learning_rate: 9.725397103466094e-05
    ep_rew_mean: 337.9097
    ep_len_mean: 188.73
    success_rate: 0.9375
  - steps: 4947968
    learning_rate: 9.591594425728545e-05
    ep_rew_mean: 363.366
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4964352
    learning_rate: 9.457791747990996e-05
    ep_rew_mean: 350.7251
    ep_len_mean: 195.18
    success_rate: 0.974
  - steps: 4980736
    learning_rate: 9.323989070253447e-05
    ep_rew_mean: 356.1249
    ep_len_mean: 196.62
    success_rate: 0.9808
  - steps: 4997120
    learning_rate: 9.190186392515898e-05
    ep_rew_mean: 355.0233
    ep_len_mean: 197.49
    success_rate: 0.9857
  - steps: 5013504
    learning_rate: 9.056383714778349e-05
    ep_rew_mean: 353.8665
    ep_len_mean: 195.22
    success_rate: 0.974
  - steps: 5029888
    learning_rate: 8.9225810370408e-05
    ep_rew_mean: 354.4823
    ep_len_mean: 196.24
    success_rate: 0.9802
  - steps: 5046272
    learning_rate: 8.788778359303251e-05
    ep_rew_mean: 362.7636
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5062656
    learning_rate: 8.654975681565702e-05
    ep_rew_mean: 353.2062
    ep_len_mean: 195.76
    success_rate: 0.9767
  - steps: 5079040
    learning_rate: 8.521173003828153e-05
    ep_rew_mean: 358.4785
    ep_len_mean: 198.02
    success_rate: 0.9886
  - steps: 5095424
    learning_rate: 8.387370326090604e-05
    ep_rew_mean: 353.3477
    ep_len_mean: 195.43
    success_rate: 0.975
  - steps: 5111808
    learning_rate: 8.253567648353055e-05
    ep_rew_mean: 365.3409
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5128192
    learning_rate: 8.119764970615506e-05
    ep_rew_mean: 351.7403
    ep_len_mean: 196.22
    success_rate: 0.978
  - steps: 5144576
    learning_rate: 7.985963020473719e-05
    ep_rew_mean: 354.6446
    ep_len_mean: 195.4
    success_rate: 0.975
  - steps: 5160960
    learning_rate: 7.85216034273617e-05
    ep_rew_mean: 347.6397
    ep_len_mean: 193.48
    success_rate: 0.9639
  - steps: 5177344
    learning_rate: 7.718357664998621e-05
    ep_rew_mean: 363.8528
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5193728
    learning_rate: 7.584554987261072e-05
    ep_rew_mean: 358.7306
    ep_len_mean: 197.79
    success_rate: 0.9885
  - steps: 5210112
    learning_rate: 7.450752309523523e-05
    ep_rew_mean: 358.6047
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5226496
    learning_rate: 7.316949631785974e-05
    ep_rew_mean: 357.5631
    ep_len_mean: 197.8
    success_rate: 0.9882
  - steps: 5242880
    learning_rate: 7.183146954048425e-05
    ep_rew_mean: 358.4001
    ep_len_mean: 198.02
    success_rate: 0.9894
  - steps: 5259264
    learning_rate: 7.049344276310876e-05
    ep_rew_mean: 364.0724
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5275648
    learning_rate: 6.915541598573327e-05
    ep_rew_mean: 360.9578
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5292032
    learning_rate: 6.781738920835778e-05
    ep_rew_mean: 353.8791
    ep_len_mean: 196.39
    success_rate: 0.9798
  - steps: 5308416
    learning_rate: 6.647936243098229e-05
    ep_rew_mean: 357.6182
    ep_len_mean: 197.19
    success_rate: 0.9851
  - steps: 5324800
    learning_rate: 6.51413356536068e-05
    ep_rew_mean: 346.7784
    ep_len_mean: 193.4
    success_rate: 0.9639
  - steps: 5341184
    learning_rate: 6.380330887623131e-05
    ep_rew_mean: 359.844
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5357568
    learning_rate: 6.246528209885582e-05
    ep_rew_mean: 354.63
    ep_len_mean: 197.39
    success_rate: 0.9861
  - steps: 5373952
    learning_rate: 6.112725532148033e-05
    ep_rew_mean: 352.6961
    ep_len_mean: 195.08
    success_rate: 0.9744
  - steps: 5390336
    learning_rate: 5.978922490612604e-05
    ep_rew_mean: 362.9918
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5406720
    learning_rate: 5.8451201766729355e-05
    ep_rew_mean: 351.7665
    ep_len_mean: 194.92
    success_rate: 0.9722
  - steps: 5423104
    learning_rate: 5.7113174989353865e-05
    ep_rew_mean: 358.897
    ep_len_mean: 197.55
    success_rate: 0.987
  - steps: 5439488
    learning_rate: 5.5775148211978376e-05
    ep_rew_mean: 359.1542
    ep_len_mean: 198.22
    success_rate: 0.9899
  - steps: 5455872
    learning_rate: 5.4437121434602886e-05
    ep_rew_mean: 357.2906
    ep_len_mean: 197.37
    success_rate: 0.9857
  - steps: 5472256
    learning_rate: 5.30990946572274e-05
    ep_rew_mean: 353.6719
    ep_len_mean: 195.54
    success_rate: 0.9762
  - steps: 5488640
    learning_rate: 5.176106787985191e-05
    ep_rew_mean: 356.9343
    ep_len_mean: 197.74
    success_rate: 0.9885
  - steps: 5505024
    learning_rate: 5.042304110247642e-05
    ep_rew_mean: 348.3767
    ep_len_mean: 193.39
    success_rate: 0.9643
  - steps: 5521408
    learning_rate: 4.908501432510093e-05
    ep_rew_mean: 353.4868
    ep_len_mean: 195.44
    success_rate: 0.9753
  - steps: 5537792
    learning_rate: 4.774698754772544e-05
    ep_rew_mean: 353.3135
    ep_len_mean: 195.92
    success_rate: 0.9775
  - steps: 5554176
    learning_rate: 4.640896077034995e-05
    ep_rew_mean: 348.0489
    ep_len_mean: 193.48
    success_rate: 0.963
  - steps: 5570560
    learning_rate: 4.507093399297446e-05
    ep_rew_mean: 355.7281
    ep_len_mean: 197.72
    success_rate: 0.988
  - steps: 5586944
    learning_rate: 4.373290721559897e-05
    ep_rew_mean: 352.6296
    ep_len_mean: 195.64
    success_rate: 0.977
  - steps: 5603328
    learning_rate: 4.239488043822348e-05
    ep_rew_mean: 348.5317
    ep_len_mean: 193.66
    success_rate: 0.9655
  - steps: 5619712
    learning_rate: 4.105685366084799e-05
    ep_rew_mean: 356.7331
    ep_len_mean: 197.48
    success_rate: 0.9867
  - steps: 5636096
    learning_rate: 3.97188268834725e-05
    ep_rew_mean: 358.1161
    ep_len_mean: 197.74
    success_rate: 0.9885
  - steps: 5652480
    learning_rate: 3.838080010609701e-05
    ep_rew_mean: 351.826
    ep_len_mean: 194.03
    success_rate: 0.9681
  - steps: 5668864
    learning_rate: 3.704277332872152e-05
    ep_rew_mean: 360.0434
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5685248
    learning_rate: 3.5704746551346034e-05
    ep_rew_mean: 362.274
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5701632
    learning_rate: 3.4366719773970544e-05
    ep_rew_mean: 355.9221
    ep_len_mean: 196.06
    success_rate: 0.9789
  - steps: 5718016
    learning_rate: 3.3028692996595055e-05
    ep_rew_mean: 359.629
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5734400
    learning_rate: 3.1690666219219565e-05
    ep_rew_mean: 357.106
    ep_len_mean: 197.81
    success_rate: 0.9875
  - steps: 5750784
    learning_rate: 3.0352639441844076e-05
    ep_rew_mean: 359.4981
    ep_len_mean: 198.15
    success_rate: 0.9895
  - steps: 5767168
    learning_rate: 2.9014612664468586e-05
    ep_rew_mean: 351.3888
    ep_len_mean: 195.24
    success_rate: 0.9737
  - steps: 5783552
    learning_rate: 2.7676585887093097e-05
    ep_rew_mean: 358.4538
    ep_len_mean: 197.72
    success_rate: 0.9873
  - steps: 5799936
    learning_rate: 2.6338559109717607e-05
    ep_rew_mean: 361.965
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5816320
    learning_rate: 2.500053415133152e-05
    ep_rew_mean: 357.9169
    ep_len_mean: 197.4
    success_rate: 0.9863
  - steps: 5832704
    learning_rate: 2.3662507373956032e-05
    ep_rew_mean: 346.6072
    ep_len_mean: 193.08
    success_rate: 0.962
  - steps: 5849088
    learning_rate: 2.2324480596580543e-05
    ep_rew_mean: 351.7473
    ep_len_mean: 194.31
    success_rate: 0.9697
  - steps: 5865472
    learning_rate: 2.0986453819205053e-05
    ep_rew_mean: 362.775
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5881856
    learning_rate: 1.9648427041829564e-05
    ep_rew_mean: 339.2128
    ep_len_mean: 189.47
    success_rate: 0.9432
  - steps: 5898240
    learning_rate: 1.8310400264454074e-05
    ep_rew_mean: 351.8046
    ep_len_mean: 193.85
    success_rate: 0.9663
  - steps: 5914624
    learning_rate: 1.6972373487078585e-05
    ep_rew_mean: 360.1612
    ep_len_mean: 197.81
    success_rate: 0.9877
  - steps: 5931008
    learning_rate: 1.5634346709703095e-05
    ep_rew_mean: 352.11
    ep_len_mean: 195.44
    success_rate: 0.9744
  - steps: 5947392
    learning_rate: 1.4296319932327606e-05
    ep_rew_mean: 347.468
    ep_len_mean: 192.03
    success_rate: 0.9565
  - steps: 5963776
    learning_rate: 1.2958293154952116e-05
    ep_rew_mean: 355.0057
    ep_len_mean: 195.77
    success_rate: 0.9756
  - steps: 5980160
    learning_rate: 1.1620266377576627e-05
    ep_rew_mean: 346.5872
    ep_len_mean: 191.4
    success_rate: 0.9535
  - steps: 5996544
    learning_rate: 1.0282239600201137e-05
    ep_rew_mean: 362.5087
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 6012928
    learning_rate: 9.999999747378752e-06
    ep_rew_mean: 354.8545
    ep_len_mean: 196.02
    success_rate: 0.9775
  criterion_met_at_steps: 1409024
  criterion_eval_seconds: 28.27
  train_seconds_without_eval: 136.72
  criterion_history:
  - success:
      nominal: 0.0
      wind2: 0.0
    passed: false
    train_seconds: 4.42
    timesteps: 212992
  - success:
      nominal: 0.0
      wind2: 0.0
    passed: false
    train_seconds: 8.41
    timesteps: 409600
  - success:
      nominal: 0.25390625
      wind2: 0.203125
    passed: false
    train_seconds: 12.43
    timesteps: 606208
  - success:
      nominal: 0.5
      wind2: 0.45703125
    passed: false
    train_seconds: 16.37
    timesteps: 802816
  - success:
      nominal: 0.76171875
      wind2: 0.859375
    passed: false
    train_seconds: 20.82
    timesteps: 1015808
  - success:
      nominal: 0.97265625
      wind2: 0.9453125
    passed: false
    train_seconds: 24.83
    timesteps: 1212416
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 29.28
    timesteps: 1409024
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 33.89
    timesteps: 1605632
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 38.16
    timesteps: 1802240
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 42.78
    timesteps: 2015232
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 47.76
    timesteps: 2211840
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 52.05
    timesteps: 2408448
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 56.48
    timesteps: 2605056
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 60.91
    timesteps: 2801664
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 65.61
    timesteps: 3014656
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 70.15
    timesteps: 3211264
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 75.05
    timesteps: 3407872
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 79.68
    timesteps: 3604480
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 84.77
    timesteps: 3801088
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 90.34
    timesteps: 4014080
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 95.91
    timesteps: 4210688
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 100.99
    timesteps: 4407296
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 105.23
    timesteps: 4603904
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 109.22
    timesteps: 4800512
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 113.51
    timesteps: 5013504
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 117.79
    timesteps: 5210112
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 121.81
    timesteps: 5406720
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 126.48
    timesteps: 5603328
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 131.27
    timesteps: 5816320
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 136.72
    timesteps: 6012928
