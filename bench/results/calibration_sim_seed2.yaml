# Calibration of the planner's models, written by mptp_calibrate (issue 12
# item 4). config/belief.yaml includes a file like this one with its key
# `calibration`: motion, observation and sensing below then replace its
# hand-set values. The *_fit sections hold the intervals (99.9 %), the
# errors the models cannot represent, and the hand-set values beside.
# Regenerate with the command under provenance; do not edit the values.
provenance:
  tool: mptp_calibrate
  command: "devel/lib/mptp/mptp_calibrate --recording bench/out/calibration_sim_seed2 --out bench/out/calibration_sim_seed2.yaml"
  input: "recording bench/out/calibration_sim_seed2 (simulator in process: routine (execution::CalibrationDriver) with 4554 camera frames while moving, then 8000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 2)"
  date: "2026-12-22T01:23:08Z"
  duration: 4554.45  # [s] recorded
  runs: 1  # power-ups of the base, each with its own heading-rate bias
  segments: 400
  frames: 12554
  candidates: 11630  # (frame, tag) pairs that could have been seen
  detections: 4168
  unmatched_detections: 0
  detections_outside_candidates: 0  # left out
motion:
  alpha1: 7.23795e-06
  alpha2: 1.7277e-07
  alpha3: 1.15951e-07
  alpha4: 1e-12
  heading_bias_stddev: 0.000763961  # [rad/s] across the 1 run(s)
motion_fit:
  segments: 399
  turns_on_spot: 77
  alpha1: {value: 7.23795e-06, stddev: 4.18261e-07, lower: 5.86165e-06, upper: 8.61425e-06}  # hand-set: 0.0001
  alpha2: {value: 1.7277e-07, stddev: 4.12791e-08, lower: 3.69403e-08, upper: 3.086e-07}  # hand-set: 0.0001
  alpha3: {value: 1.15951e-07, stddev: 1.03901e-08, lower: 8.17621e-08, upper: 1.5014e-07}  # hand-set: 0.0025
  alpha4: {value: 1e-12, stddev: 6.14443e-10, lower: 0, upper: 2.02284e-09}  # hand-set: 0.0005
  # Systematic errors W cannot represent (mean relative residuals):
  translation_scale: {value: 2.74081e-05, stddev: 1.7925e-05, lower: -3.15745e-05, upper: 8.63907e-05, significant: false}
  rotation_scale: {value: -0.00025023, stddev: 0.000117939, lower: -0.000638311, upper: 0.000137851, significant: false}
  heading_drift_rate: {value: -0.000830034, stddev: 3.83957e-06, lower: -0.000842668, upper: -0.0008174, significant: true}  # [rad/s] before the bias is removed
  # The heading-rate bias of each run (odometry minus truth, [rad/s]), fitted with
  # the alphas; its spread across runs is the EKF's prior (one run: |b|, a wide estimate).
  heading_bias_stddev: {value: 0.000763961, stddev: 0.000540202, lower: 0.000219481, upper: 1.2191}
  run_heading_bias:
    - {run: 0, segments: 399, bias: {value: -0.000763979, stddev: 5.29621e-06, lower: -0.000781406, upper: -0.000746552, significant: true}}
observation:
  sigma_r0: 0.000485052
  k_r: 0
  k_r2: 0.00132558  # [1/m]
  sigma_phi: 0.000417669
  range_bias0: -0.00216739  # [m] the EKF expects z = h(x) + bias
  range_bias_slope: 0.00537585  # [m/m]
  range_bias_quadratic: -0.00256125  # [1/m]
  bearing_bias: 2.49043e-05  # [rad]
sensing:  # detection envelope at rate 0.9 of the 0.2 m tags
  tag_size: 0.2
  range_min: 0
  range_max: 6
  fov: 1.1168
  max_viewing_angle: 1.396
observation_fit:
  detections_used: 3302  # inside the envelope, outliers removed
  outliers: 0
  sigma_r0: {value: 0.000485052, stddev: 0.000101137, lower: 0.000152258, upper: 0.000817845}  # hand-set: 0.02
  k_r: {value: 0, stddev: 0.00017233, lower: 0, upper: 0.000567056}  # hand-set: 0.02
  k_r2: {value: 0.00132558, stddev: 5.51198e-05, lower: 0.00114421, upper: 0.00150696}  # [1/m] hand-set: 0
  sigma_phi: {value: 0.000417669, stddev: 5.13959e-06, lower: 0.000400757, upper: 0.000434581}  # hand-set: 0.0175
  # Biases Q cannot represent: range error = bias0 + bias_slope r + bias_quadratic r^2.
  range_bias0: {value: -0.00216739, stddev: 0.000143026, lower: -0.00263802, upper: -0.00169676, significant: true}  # [m]
  range_bias_slope: {value: 0.00537585, stddev: 0.000243708, lower: 0.00457393, upper: 0.00617778, significant: true}  # [m/m]
  range_bias_quadratic: {value: -0.00256125, stddev: 7.79508e-05, lower: -0.00281775, upper: -0.00230475, significant: true}  # [1/m]
  bearing_bias: {value: 2.49043e-05, stddev: 7.26848e-06, lower: 9.87187e-07, upper: 4.88214e-05, significant: true}  # [rad]
  # The r^2 terms of the range model, each by likelihood ratio against the linear form
  # (in the model above when significant):
  quadratic_terms:
    - {quantity: range_bias, term: "r^2", coefficient: {value: -0.00390743, stddev: 9.61897e-05, lower: -0.00422395, upper: -0.00359092}, lr_statistic: 1338.29, significant: true}
    - {quantity: range_sigma, term: "r^2", coefficient: {value: 0.00159676, stddev: 6.14494e-05, lower: 0.00139456, upper: 0.00179896}, lr_statistic: 2528.91, significant: true}
  # Extra sigma terms, by likelihood ratio against the fitted form (reported, not modelled):
  effects:
    - {quantity: range, term: "r*(sec(psi)-1)", coefficient: {value: -0.000353645, stddev: 2.84415e-05, lower: -0.000447233, upper: -0.000260058}, lr_statistic: 212.694, significant: true}
    - {quantity: bearing, term: "r", coefficient: {value: -8.71256e-05, stddev: 2.29702e-06, lower: -9.4684e-05, upper: -7.95672e-05}, lr_statistic: 1596.5, significant: true}
    - {quantity: bearing, term: "sec(psi)-1", coefficient: {value: -9.14482e-05, stddev: 3.32658e-06, lower: -0.000102394, upper: -8.0502e-05}, lr_statistic: 397.834, significant: true}
  # Frames of one tag from the same true geometry (observation stops of several frames):
  # the correlation of their normalised errors is the part of Q's variance the frames share
  # (a function of the geometry, not drawn afresh per frame; the EKF takes frames as independent).
  repeats:
    pairs: 1582
    range_correlation: {value: 0.820396, stddev: 0.00822795, lower: 0.791419, upper: 0.845693}
    bearing_correlation: {value: 0.975013, stddev: 0.0012419, lower: 0.970579, upper: 0.978787}
    frame_sigma_r0: {value: 2.98304e-09, stddev: 2.97146e-05, lower: 0, upper: 9.77797e-05}  # the per-frame part alone
    frame_k_r: {value: 0, stddev: 6.81121e-05, lower: 0, upper: 0.000224125}
    frame_k_r2: {value: 0.000584784, stddev: 2.68962e-05, lower: 0.000496281, upper: 0.000673287}  # [1/m]
    frame_sigma_phi: {value: 6.71177e-05, stddev: 1.19321e-06, lower: 6.31914e-05, upper: 7.1044e-05}
  # Consecutive detections of one tag: their error correlation by the robot's displacement
  # relative to the tag between them [lo, hi) m (0 when < 20 pairs):
  correlation_by_displacement:  # [lo, hi, pairs, range, bearing]
    - [0, 0.005, 1604, 0.807214, 0.971413]
    - [0.005, 0.05, 13, 0, 0]
    - [0.05, 0.15, 15, 0, 0]
    - [0.15, 0.3, 36, 0.361364, 0.276439]
    - [0.3, 0.6, 24, 0.470184, 0.240532]
    - [0.6, 1.2, 13, 0, 0]
  envelopes:  # hand-set (derived from belief.yaml's camera): range_min 0.175, range_max 3.5, fov 1.09479, max_viewing_angle 1.0472
    - tag_size: 0.2
      range_min: 0  # censored: no closer data
      range_max: 6
      fov: 1.1168
      max_viewing_angle: 1.396  # censored
      samples: 11630
      inside: 3370
      rate_inside: {value: 0.979822, stddev: 0.00242213, lower: 0.971852, upper: 0.987792}
      rate_outside: {value: 0.104843, stddev: 0.00337077, lower: 0.093751, upper: 0.115934}
  undetermined:  # tag sizes whose envelope the data cannot place (left out of the fit)
  # [tag_size, range_lo, range_hi, viewing_lo, viewing_hi, candidates, detections,
  #  range_error_mean, range_error_std, bearing_error_mean, bearing_error_std],
  # over the candidates inside the field of view beyond range_min:
  cells:
    - [0.2, 0, 0.5, 0, 0.261799, 22, 22, -9.0098e-08, 0.000129852, -2.76527e-05, 0.000186115]
    - [0.2, 0, 0.5, 0.261799, 0.523599, 16, 16, 0.000340084, 0.000934108, -0.000665185, 0.00205008]
    - [0.2, 0, 0.5, 0.523599, 0.785398, 28, 28, -3.02872e-05, 4.24416e-05, 1.37217e-05, 0.000146582]
    - [0.2, 0, 0.5, 0.785398, 1.0472, 4, 4, -4.72609e-05, 4.15499e-05, -8.05297e-05, 4.75861e-05]
    - [0.2, 0.5, 1, 0, 0.261799, 85, 85, 0.000437341, 0.00355824, -0.00040077, 0.00175167]
    - [0.2, 0.5, 1, 0.261799, 0.523599, 64, 64, -5.84731e-05, 0.000366019, 8.84762e-05, 0.00013552]
    - [0.2, 0.5, 1, 0.523599, 0.785398, 62, 62, -9.873e-05, 0.000160553, 9.50823e-06, 0.000102628]
    - [0.2, 0.5, 1, 0.785398, 1.0472, 84, 84, 2.05084e-05, 0.000196252, -7.88893e-06, 0.000128803]
    - [0.2, 0.5, 1, 1.0472, 1.309, 46, 46, 3.3241e-05, 0.000251454, 2.0576e-05, 0.000129761]
    - [0.2, 0.5, 1, 1.309, 1.5708, 6, 6, -0.000219947, 0.000594071, 4.19941e-05, 0.000123409]
    - [0.2, 1, 1.5, 0, 0.261799, 94, 92, -0.000378791, 0.00179463, 6.41422e-05, 0.000869035]
    - [0.2, 1, 1.5, 0.261799, 0.523599, 76, 76, -6.88862e-06, 0.000774543, 0.00010529, 0.000418034]
    - [0.2, 1, 1.5, 0.523599, 0.785398, 82, 82, 8.1678e-05, 0.000543236, 3.22815e-05, 0.000161801]
    - [0.2, 1, 1.5, 0.785398, 1.0472, 86, 86, 2.88278e-05, 0.000384312, -2.19064e-05, 0.000129753]
    - [0.2, 1, 1.5, 1.0472, 1.309, 86, 86, 0.000179743, 0.000716536, -5.66817e-07, 0.000111567]
    - [0.2, 1, 1.5, 1.309, 1.5708, 20, 20, -0.000671976, 0.000884248, 1.2258e-06, 0.000149445]
    - [0.2, 1.5, 2, 0, 0.261799, 86, 82, -0.0012395, 0.00433251, -3.79894e-05, 0.000505155]
    - [0.2, 1.5, 2, 0.261799, 0.523599, 104, 104, -0.000713886, 0.00190343, 0.000125038, 0.000691694]
    - [0.2, 1.5, 2, 0.523599, 0.785398, 94, 93, 2.66528e-05, 0.000651535, 5.28167e-05, 0.000170438]
    - [0.2, 1.5, 2, 0.785398, 1.0472, 73, 73, 0.000115538, 0.000835203, 5.17905e-05, 0.00012833]
    - [0.2, 1.5, 2, 1.0472, 1.309, 92, 92, 0.000358026, 0.00152758, 2.0441e-05, 0.000117557]
    - [0.2, 1.5, 2, 1.309, 1.5708, 38, 21, -0.000257625, 0.00207613, 4.43511e-05, 0.000123686]
    - [0.2, 2, 2.5, 0, 0.261799, 116, 113, -0.00309312, 0.00731093, 5.86082e-05, 0.000282957]
    - [0.2, 2, 2.5, 0.261799, 0.523599, 74, 72, -0.000730444, 0.00286598, 6.11214e-05, 0.000120173]
    - [0.2, 2, 2.5, 0.523599, 0.785398, 93, 92, -0.000501253, 0.00177357, 5.12894e-05, 0.000111954]
    - [0.2, 2, 2.5, 0.785398, 1.0472, 95, 94, 0.000243295, 0.00130731, 1.97796e-05, 0.000104466]
    - [0.2, 2, 2.5, 1.0472, 1.309, 89, 81, 0.00067868, 0.00174407, 3.43971e-05, 0.000174831]
    - [0.2, 2, 2.5, 1.309, 1.5708, 28, 10, 0.00158808, 0.000930149, 4.4542e-05, 0.000116499]
    - [0.2, 2.5, 3, 0, 0.261799, 101, 101, -0.00625817, 0.00958269, 8.77592e-05, 0.000308224]
    - [0.2, 2.5, 3, 0.261799, 0.523599, 77, 77, -0.00122568, 0.00799893, 3.27089e-05, 0.000138372]
    - [0.2, 2.5, 3, 0.523599, 0.785398, 77, 74, -0.0030495, 0.00524942, 6.37664e-05, 0.00014582]
    - [0.2, 2.5, 3, 0.785398, 1.0472, 92, 92, -0.000725584, 0.00209455, 4.27176e-05, 0.000122705]
    - [0.2, 2.5, 3, 1.0472, 1.309, 101, 78, 0.000247774, 0.00275116, 7.05218e-05, 0.000130907]
    - [0.2, 2.5, 3, 1.309, 1.5708, 44, 4, 0.00233883, 0.00154222, -2.4742e-05, 3.54511e-05]
    - [0.2, 3, 3.5, 0, 0.261799, 85, 85, -0.0138126, 0.0150266, 4.58358e-05, 0.000152252]
    - [0.2, 3, 3.5, 0.261799, 0.523599, 127, 122, -0.00458725, 0.0182745, 3.37696e-05, 0.000146896]
    - [0.2, 3, 3.5, 0.523599, 0.785398, 98, 93, -0.00556021, 0.00548927, 2.5158e-05, 0.000125184]
    - [0.2, 3, 3.5, 0.785398, 1.0472, 82, 81, -0.00556146, 0.00553616, 4.66666e-05, 0.000145844]
    - [0.2, 3, 3.5, 1.0472, 1.309, 84, 45, -0.00232124, 0.00620376, 3.40354e-05, 0.000145603]
    - [0.2, 3, 3.5, 1.309, 1.5708, 42, 0, 0, 0, 0, 0]
    - [0.2, 3.5, 4, 0, 0.261799, 102, 101, -0.0272507, 0.0214808, 3.44314e-05, 0.00013532]
    - [0.2, 3.5, 4, 0.261799, 0.523599, 73, 71, -0.00402737, 0.0367636, 4.4084e-05, 0.000209423]
    - [0.2, 3.5, 4, 0.523599, 0.785398, 102, 99, -0.0144567, 0.010964, 3.97386e-05, 0.000107835]
    - [0.2, 3.5, 4, 0.785398, 1.0472, 99, 92, -0.0130034, 0.0104303, 2.44408e-05, 0.000144719]
    - [0.2, 3.5, 4, 1.0472, 1.309, 117, 34, -0.00894767, 0.00666421, 5.65532e-05, 0.000146577]
    - [0.2, 3.5, 4, 1.309, 1.5708, 26, 0, 0, 0, 0, 0]
    - [0.2, 4, 4.5, 0, 0.261799, 82, 82, -0.0492203, 0.0301508, 3.42069e-05, 0.000155095]
    - [0.2, 4, 4.5, 0.261799, 0.523599, 100, 98, -0.0224319, 0.037185, 4.7532e-05, 0.000240563]
    - [0.2, 4, 4.5, 0.523599, 0.785398, 79, 75, -0.0271954, 0.0185238, 5.416e-05, 0.000169257]
    - [0.2, 4, 4.5, 0.785398, 1.0472, 111, 99, -0.0274101, 0.0153069, 4.92909e-05, 0.000138371]
    - [0.2, 4, 4.5, 1.0472, 1.309, 119, 17, -0.0162281, 0.0133629, 2.45488e-05, 8.33898e-05]
    - [0.2, 4, 4.5, 1.309, 1.5708, 26, 0, 0, 0, 0, 0]
    - [0.2, 4.5, 5, 0, 0.261799, 61, 59, -0.0561851, 0.0412533, 7.4318e-05, 0.000247931]
    - [0.2, 4.5, 5, 0.261799, 0.523599, 67, 65, -0.0413688, 0.0439715, 1.76432e-05, 0.000162317]
    - [0.2, 4.5, 5, 0.523599, 0.785398, 86, 83, -0.0496828, 0.0223789, 3.5062e-05, 0.000129895]
    - [0.2, 4.5, 5, 0.785398, 1.0472, 100, 51, -0.0418714, 0.0172752, 1.52489e-05, 0.000145689]
    - [0.2, 4.5, 5, 1.0472, 1.309, 86, 4, -0.0488169, 0.00358926, 1.90571e-05, 0.000104277]
    - [0.2, 4.5, 5, 1.309, 1.5708, 26, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 0, 0.261799, 67, 57, -0.0960317, 0.036723, 2.71797e-05, 0.000157673]
    - [0.2, 5, 5.5, 0.261799, 0.523599, 78, 77, -0.0664284, 0.0548345, -8.38751e-06, 0.000161789]
    - [0.2, 5, 5.5, 0.523599, 0.785398, 90, 71, -0.0692815, 0.03306, 1.44325e-05, 0.000212158]
    - [0.2, 5, 5.5, 0.785398, 1.0472, 104, 34, -0.0771413, 0.0232388, -3.89641e-06, 6.28211e-05]
    - [0.2, 5, 5.5, 1.0472, 1.309, 114, 4, -0.0456855, 0.00744629, 0.000210817, 0.000174121]
    - [0.2, 5, 5.5, 1.309, 1.5708, 47, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 0, 0.261799, 50, 36, -0.103369, 0.04324, -4.96343e-06, 0.000127856]
    - [0.2, 5.5, 6, 0.261799, 0.523599, 61, 33, -0.112003, 0.0541319, 1.84259e-05, 0.000124367]
    - [0.2, 5.5, 6, 0.523599, 0.785398, 62, 31, -0.101858, 0.0413879, -8.71335e-06, 0.000154375]
    - [0.2, 5.5, 6, 0.785398, 1.0472, 102, 5, -0.0714607, 0.0187163, 5.01512e-05, 0.000123074]
    - [0.2, 5.5, 6, 1.0472, 1.309, 128, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 1.309, 1.5708, 49, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 0, 0.261799, 57, 30, -0.13332, 0.0426602, 6.08642e-05, 0.000205318]
    - [0.2, 6, 6.5, 0.261799, 0.523599, 55, 18, -0.0860313, 0.0831557, 4.96834e-05, 8.63705e-05]
    - [0.2, 6, 6.5, 0.523599, 0.785398, 53, 10, -0.0920772, 0.0511171, 0.000128649, 0.00014564]
    - [0.2, 6, 6.5, 0.785398, 1.0472, 81, 2, -0.0767919, 0.00415478, 0.000107915, 2.82033e-06]
    - [0.2, 6, 6.5, 1.0472, 1.309, 122, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.309, 1.5708, 54, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 0, 0.261799, 49, 10, -0.126497, 0.0598654, 5.84866e-05, 0.00014625]
    - [0.2, 6.5, 7, 0.261799, 0.523599, 70, 10, -0.155034, 0.0885761, 0.000101471, 6.13708e-05]
    - [0.2, 6.5, 7, 0.523599, 0.785398, 56, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 0.785398, 1.0472, 65, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.0472, 1.309, 112, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.309, 1.5708, 41, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0, 0.261799, 55, 5, -0.0920661, 0.0639017, -1.596e-06, 2.53136e-05]
    - [0.2, 7, 7.5, 0.261799, 0.523599, 50, 2, -0.112008, 0.000449192, -2.60174e-05, 8.84015e-06]
    - [0.2, 7, 7.5, 0.523599, 0.785398, 69, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0.785398, 1.0472, 93, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.0472, 1.309, 128, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.309, 1.5708, 26, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0, 0.261799, 70, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.261799, 0.523599, 50, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.523599, 0.785398, 68, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.785398, 1.0472, 75, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.0472, 1.309, 115, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.309, 1.5708, 52, 0, 0, 0, 0, 0]
