# Calibration of the planner's models, written by mptp_calibrate (issue 12
# item 4). config/belief.yaml includes a file like this one with its key
# `calibration`: motion, observation and sensing below then replace its
# hand-set values. The *_fit sections hold the intervals (99.9 %), the
# errors the models cannot represent, and the hand-set values beside.
# Regenerate with the command under provenance; do not edit the values.
provenance:
  tool: mptp_calibrate
  command: "devel/lib/mptp/mptp_calibrate --recording bench/out/calibration_sim_seed5 --out bench/out/calibration_sim_seed5.yaml"
  input: "recording bench/out/calibration_sim_seed5 (simulator in process: routine (execution::CalibrationDriver) with 4623 camera frames while moving, then 8000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 5)"
  date: "2026-12-22T01:23:08Z"
  duration: 4622.84  # [s] recorded
  runs: 1  # power-ups of the base, each with its own heading-rate bias
  segments: 400
  frames: 12623
  candidates: 12564  # (frame, tag) pairs that could have been seen
  detections: 4427
  unmatched_detections: 0
  detections_outside_candidates: 0  # left out
motion:
  alpha1: 9.77084e-07
  alpha2: 3.26616e-07
  alpha3: 7.25207e-08
  alpha4: 1.84964e-09
  heading_bias_stddev: 0.000379563  # [rad/s] across the 1 run(s)
motion_fit:
  segments: 400
  turns_on_spot: 64
  alpha1: {value: 9.77084e-07, stddev: 7.25131e-08, lower: 7.38478e-07, upper: 1.21569e-06}  # hand-set: 0.0001
  alpha2: {value: 3.26616e-07, stddev: 4.06637e-08, lower: 1.92811e-07, upper: 4.60421e-07}  # hand-set: 0.0001
  alpha3: {value: 7.25207e-08, stddev: 7.16657e-09, lower: 4.89389e-08, upper: 9.61025e-08}  # hand-set: 0.0025
  alpha4: {value: 1.84964e-09, stddev: 7.3075e-10, lower: 0, upper: 4.25419e-09}  # hand-set: 0.0005
  # Systematic errors W cannot represent (mean relative residuals):
  translation_scale: {value: -6.08305e-07, stddev: 1.62942e-05, lower: -5.42248e-05, upper: 5.30082e-05, significant: false}
  rotation_scale: {value: -4.93214e-05, stddev: 0.000118134, lower: -0.000438045, upper: 0.000339402, significant: false}
  heading_drift_rate: {value: -0.000316137, stddev: 3.41769e-06, lower: -0.000327383, upper: -0.000304891, significant: true}  # [rad/s] before the bias is removed
  # The heading-rate bias of each run (odometry minus truth, [rad/s]), fitted with
  # the alphas; its spread across runs is the EKF's prior (one run: |b|, a wide estimate).
  heading_bias_stddev: {value: 0.000379563, stddev: 0.000268391, lower: 0.000109046, upper: 0.605694}
  run_heading_bias:
    - {run: 0, segments: 400, bias: {value: -0.000379616, stddev: 6.33498e-06, lower: -0.000400461, upper: -0.00035877, significant: true}}
observation:
  sigma_r0: 9.55961e-09
  k_r: 0
  k_r2: 0.00118646  # [1/m]
  sigma_phi: 0.000232768
  range_bias0: -0.00125645  # [m] the EKF expects z = h(x) + bias
  range_bias_slope: 0.00363223  # [m/m]
  range_bias_quadratic: -0.00206073  # [1/m]
  bearing_bias: 4.89894e-05  # [rad]
sensing:  # detection envelope at rate 0.9 of the 0.2 m tags
  tag_size: 0.2
  range_min: 0
  range_max: 6
  fov: 1.1168
  max_viewing_angle: 1.396
observation_fit:
  detections_used: 3594  # inside the envelope, outliers removed
  outliers: 0
  sigma_r0: {value: 9.55961e-09, stddev: 4.04552e-05, lower: 0, upper: 0.000133129}  # hand-set: 0.02
  k_r: {value: 0, stddev: 9.25308e-05, lower: 0, upper: 0.000304475}  # hand-set: 0.02
  k_r2: {value: 0.00118646, stddev: 3.63464e-05, lower: 0.00106686, upper: 0.00130606}  # [1/m] hand-set: 0
  sigma_phi: {value: 0.000232768, stddev: 2.74549e-06, lower: 0.000223734, upper: 0.000241802}  # hand-set: 0.0175
  # Biases Q cannot represent: range error = bias0 + bias_slope r + bias_quadratic r^2.
  range_bias0: {value: -0.00125645, stddev: 5.72123e-05, lower: -0.0014447, upper: -0.00106819, significant: true}  # [m]
  range_bias_slope: {value: 0.00363223, stddev: 0.000130858, lower: 0.00320164, upper: 0.00406282, significant: true}  # [m/m]
  range_bias_quadratic: {value: -0.00206073, stddev: 5.14016e-05, lower: -0.00222986, upper: -0.00189159, significant: true}  # [1/m]
  bearing_bias: {value: 4.89894e-05, stddev: 3.88271e-06, lower: 3.62133e-05, upper: 6.17656e-05, significant: true}  # [rad]
  # The r^2 terms of the range model, each by likelihood ratio against the linear form
  # (in the model above when significant):
  quadratic_terms:
    - {quantity: range_bias, term: "r^2", coefficient: {value: -0.00411852, stddev: 8.58368e-05, lower: -0.00440097, upper: -0.00383607}, lr_statistic: 1779.16, significant: true}
    - {quantity: range_sigma, term: "r^2", coefficient: {value: 0.00142732, stddev: 4.37248e-05, lower: 0.00128344, upper: 0.00157119}, lr_statistic: 3794.92, significant: true}
  # Extra sigma terms, by likelihood ratio against the fitted form (reported, not modelled):
  effects:
    - {quantity: range, term: "r*(sec(psi)-1)", coefficient: {value: -0.000265152, stddev: 1.81869e-05, lower: -0.000324996, upper: -0.000205307}, lr_statistic: 247.013, significant: true}
    - {quantity: bearing, term: "r", coefficient: {value: -3.98068e-05, stddev: 1.7476e-06, lower: -4.55573e-05, upper: -3.40563e-05}, lr_statistic: 453.784, significant: true}
    - {quantity: bearing, term: "sec(psi)-1", coefficient: {value: -4.43684e-05, stddev: 3.38763e-06, lower: -5.55155e-05, upper: -3.32214e-05}, lr_statistic: 192.317, significant: true}
  # Frames of one tag from the same true geometry (observation stops of several frames):
  # the correlation of their normalised errors is the part of Q's variance the frames share
  # (a function of the geometry, not drawn afresh per frame; the EKF takes frames as independent).
  repeats:
    pairs: 1658
    range_correlation: {value: 0.777502, stddev: 0.00972158, lower: 0.743446, upper: 0.807537}
    bearing_correlation: {value: 0.919872, stddev: 0.00378146, lower: 0.90646, upper: 0.93143}
    frame_sigma_r0: {value: 2.74996e-09, stddev: 2.69169e-05, lower: 0, upper: 8.85737e-05}  # the per-frame part alone
    frame_k_r: {value: 0, stddev: 6.22141e-05, lower: 0, upper: 0.000204717}
    frame_k_r2: {value: 0.000548874, stddev: 2.48368e-05, lower: 0.000467148, upper: 0.000630601}  # [1/m]
    frame_sigma_phi: {value: 4.36286e-05, stddev: 7.57641e-07, lower: 4.11355e-05, upper: 4.61216e-05}
  # Consecutive detections of one tag: their error correlation by the robot's displacement
  # relative to the tag between them [lo, hi) m (0 when < 20 pairs):
  correlation_by_displacement:  # [lo, hi, pairs, range, bearing]
    - [0, 0.005, 1706, 0.762097, 0.878486]
    - [0.005, 0.05, 21, 0.589914, -0.0829494]
    - [0.05, 0.15, 21, 0.595492, 0.253885]
    - [0.15, 0.3, 67, 0.680207, 0.235151]
    - [0.3, 0.6, 48, 0.561864, -0.0524873]
    - [0.6, 1.2, 11, 0, 0]
  envelopes:  # hand-set (derived from belief.yaml's camera): range_min 0.175, range_max 3.5, fov 1.09479, max_viewing_angle 1.0472
    - tag_size: 0.2
      range_min: 0  # censored: no closer data
      range_max: 6
      fov: 1.1168
      max_viewing_angle: 1.396  # censored
      samples: 12564
      inside: 3700
      rate_inside: {value: 0.971351, stddev: 0.00274245, lower: 0.962327, upper: 0.980375}
      rate_outside: {value: 0.0939756, stddev: 0.00309929, lower: 0.0837773, upper: 0.104174}
  undetermined:  # tag sizes whose envelope the data cannot place (left out of the fit)
  # [tag_size, range_lo, range_hi, viewing_lo, viewing_hi, candidates, detections,
  #  range_error_mean, range_error_std, bearing_error_mean, bearing_error_std],
  # over the candidates inside the field of view beyond range_min:
  cells:
    - [0.2, 0, 0.5, 0, 0.261799, 24, 24, -7.65757e-05, 8.55681e-05, -1.00018e-06, 0.00010882]
    - [0.2, 0, 0.5, 0.261799, 0.523599, 22, 22, -6.91738e-05, 7.66637e-05, 2.20558e-05, 9.22434e-05]
    - [0.2, 0, 0.5, 0.523599, 0.785398, 4, 4, -3.6929e-05, 3.87749e-05, -0.000180419, 3.64782e-05]
    - [0.2, 0, 0.5, 0.785398, 1.0472, 4, 4, -8.14023e-05, 4.33318e-05, 7.62578e-06, 3.38802e-05]
    - [0.2, 0.5, 1, 0, 0.261799, 66, 66, -0.000182296, 0.000369851, 2.50489e-05, 0.000148772]
    - [0.2, 0.5, 1, 0.261799, 0.523599, 88, 88, -7.58134e-05, 0.000203513, 3.81826e-05, 0.000139955]
    - [0.2, 0.5, 1, 0.523599, 0.785398, 70, 70, -1.63739e-05, 0.000154384, 1.10885e-05, 0.0001107]
    - [0.2, 0.5, 1, 0.785398, 1.0472, 86, 86, -5.04044e-07, 0.000161929, 1.1836e-06, 0.000100992]
    - [0.2, 0.5, 1, 1.0472, 1.309, 46, 46, 1.62616e-05, 0.000269147, 5.05517e-05, 0.000102186]
    - [0.2, 1, 1.5, 0, 0.261799, 90, 89, -0.000493888, 0.00155188, 0.000122496, 0.000865116]
    - [0.2, 1, 1.5, 0.261799, 0.523599, 106, 105, -0.000102089, 0.00106435, 9.13763e-05, 0.000572671]
    - [0.2, 1, 1.5, 0.523599, 0.785398, 80, 80, 6.75297e-05, 0.000363304, 3.89729e-05, 0.000128864]
    - [0.2, 1, 1.5, 0.785398, 1.0472, 93, 93, 3.32399e-06, 0.000431417, 4.59938e-05, 0.000117398]
    - [0.2, 1, 1.5, 1.0472, 1.309, 94, 94, 0.000107887, 0.000640056, 2.56171e-05, 0.000140433]
    - [0.2, 1, 1.5, 1.309, 1.5708, 34, 33, 0.000234011, 0.00126744, 0.000128546, 0.000164878]
    - [0.2, 1.5, 2, 0, 0.261799, 92, 92, -0.0010407, 0.00275974, 7.36183e-05, 0.000127428]
    - [0.2, 1.5, 2, 0.261799, 0.523599, 83, 83, -0.000394091, 0.00136657, 4.78408e-05, 0.000162214]
    - [0.2, 1.5, 2, 0.523599, 0.785398, 109, 109, 0.000200035, 0.000768735, 1.99572e-05, 0.000133083]
    - [0.2, 1.5, 2, 0.785398, 1.0472, 104, 103, 0.00024011, 0.00083309, 2.7211e-05, 0.000115012]
    - [0.2, 1.5, 2, 1.0472, 1.309, 129, 128, 9.3457e-05, 0.00132148, 4.99335e-05, 0.000164525]
    - [0.2, 1.5, 2, 1.309, 1.5708, 38, 17, 0.00027895, 0.00134444, 7.86978e-05, 0.000140554]
    - [0.2, 2, 2.5, 0, 0.261799, 96, 94, -0.00363552, 0.00697836, 1.88258e-05, 0.000136971]
    - [0.2, 2, 2.5, 0.261799, 0.523599, 115, 114, -0.00101444, 0.0048981, -2.20576e-05, 0.000414137]
    - [0.2, 2, 2.5, 0.523599, 0.785398, 127, 125, -0.000132508, 0.00138069, 3.58976e-05, 0.000168985]
    - [0.2, 2, 2.5, 0.785398, 1.0472, 100, 99, 9.17299e-05, 0.00114819, 1.4838e-05, 0.000124946]
    - [0.2, 2, 2.5, 1.0472, 1.309, 92, 91, 0.000426388, 0.00163601, 5.90467e-05, 0.000162908]
    - [0.2, 2, 2.5, 1.309, 1.5708, 27, 8, -0.000694117, 0.00149098, 4.78583e-05, 0.00023844]
    - [0.2, 2.5, 3, 0, 0.261799, 65, 63, -0.00137451, 0.0146591, 6.96452e-05, 0.000196402]
    - [0.2, 2.5, 3, 0.261799, 0.523599, 90, 85, -0.00284134, 0.00688488, 7.48424e-05, 0.000176536]
    - [0.2, 2.5, 3, 0.523599, 0.785398, 77, 75, -0.00175932, 0.00331639, 5.48341e-05, 0.000131862]
    - [0.2, 2.5, 3, 0.785398, 1.0472, 118, 114, -0.000375645, 0.00226813, 3.68907e-05, 0.00012388]
    - [0.2, 2.5, 3, 1.0472, 1.309, 83, 49, -0.00101601, 0.00301904, 5.8261e-05, 0.000132166]
    - [0.2, 2.5, 3, 1.309, 1.5708, 42, 0, 0, 0, 0, 0]
    - [0.2, 3, 3.5, 0, 0.261799, 119, 117, -0.0139016, 0.0147302, 5.85625e-05, 0.000160934]
    - [0.2, 3, 3.5, 0.261799, 0.523599, 113, 110, -0.00566949, 0.0140627, 1.97021e-05, 0.000309705]
    - [0.2, 3, 3.5, 0.523599, 0.785398, 124, 123, -0.00466716, 0.00674799, 6.16034e-05, 0.000122565]
    - [0.2, 3, 3.5, 0.785398, 1.0472, 101, 100, -0.00522724, 0.0045924, 7.8216e-05, 0.000109063]
    - [0.2, 3, 3.5, 1.0472, 1.309, 109, 55, -0.00270489, 0.00478846, 5.5332e-05, 0.000182061]
    - [0.2, 3, 3.5, 1.309, 1.5708, 31, 0, 0, 0, 0, 0]
    - [0.2, 3.5, 4, 0, 0.261799, 112, 109, -0.0273971, 0.0200489, 6.92349e-05, 0.000120014]
    - [0.2, 3.5, 4, 0.261799, 0.523599, 88, 82, -0.0082635, 0.0335546, 6.12994e-05, 0.000150428]
    - [0.2, 3.5, 4, 0.523599, 0.785398, 107, 104, -0.0151113, 0.0104179, 0.000103489, 0.000139786]
    - [0.2, 3.5, 4, 0.785398, 1.0472, 101, 101, -0.0140154, 0.0072839, 5.63423e-05, 0.000152862]
    - [0.2, 3.5, 4, 1.0472, 1.309, 69, 21, -0.00422093, 0.00912185, 2.61624e-05, 0.000160758]
    - [0.2, 3.5, 4, 1.309, 1.5708, 35, 0, 0, 0, 0, 0]
    - [0.2, 4, 4.5, 0, 0.261799, 112, 103, -0.0460806, 0.0272614, 5.92196e-05, 0.000130531]
    - [0.2, 4, 4.5, 0.261799, 0.523599, 115, 107, -0.0222118, 0.0321969, 5.38926e-05, 0.000157953]
    - [0.2, 4, 4.5, 0.523599, 0.785398, 111, 104, -0.0304952, 0.0189617, 6.82856e-05, 0.000127199]
    - [0.2, 4, 4.5, 0.785398, 1.0472, 91, 84, -0.0254179, 0.0134602, 7.11416e-05, 0.000125203]
    - [0.2, 4, 4.5, 1.0472, 1.309, 97, 23, -0.0140263, 0.0129265, -4.492e-06, 0.000120927]
    - [0.2, 4, 4.5, 1.309, 1.5708, 53, 0, 0, 0, 0, 0]
    - [0.2, 4.5, 5, 0, 0.261799, 63, 55, -0.0647025, 0.0290717, 0.000104427, 0.000132338]
    - [0.2, 4.5, 5, 0.261799, 0.523599, 70, 64, -0.0501207, 0.0275454, -8.48937e-06, 0.000147831]
    - [0.2, 4.5, 5, 0.523599, 0.785398, 83, 76, -0.0490979, 0.0259532, 4.98746e-05, 0.000141005]
    - [0.2, 4.5, 5, 0.785398, 1.0472, 92, 56, -0.0412691, 0.0225175, 1.9734e-05, 0.000152434]
    - [0.2, 4.5, 5, 1.0472, 1.309, 106, 0, 0, 0, 0, 0]
    - [0.2, 4.5, 5, 1.309, 1.5708, 34, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 0, 0.261799, 55, 44, -0.105943, 0.0360851, 9.85216e-05, 0.000143269]
    - [0.2, 5, 5.5, 0.261799, 0.523599, 76, 72, -0.0586398, 0.0530426, 6.49523e-05, 0.000140582]
    - [0.2, 5, 5.5, 0.523599, 0.785398, 82, 63, -0.073378, 0.0281994, 9.96046e-05, 0.000171169]
    - [0.2, 5, 5.5, 0.785398, 1.0472, 98, 27, -0.067535, 0.0229329, 3.10679e-05, 0.000141173]
    - [0.2, 5, 5.5, 1.0472, 1.309, 93, 1, -0.0655388, 0, -3.95444e-05, 0]
    - [0.2, 5, 5.5, 1.309, 1.5708, 42, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 0, 0.261799, 50, 33, -0.104465, 0.0547139, 9.54789e-05, 0.000125403]
    - [0.2, 5.5, 6, 0.261799, 0.523599, 60, 39, -0.0962339, 0.055315, 6.92176e-05, 0.0001445]
    - [0.2, 5.5, 6, 0.523599, 0.785398, 67, 28, -0.0889305, 0.0434872, 3.94607e-05, 0.000121449]
    - [0.2, 5.5, 6, 0.785398, 1.0472, 112, 12, -0.0668728, 0.0239233, 1.30378e-05, 0.000128591]
    - [0.2, 5.5, 6, 1.0472, 1.309, 112, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 1.309, 1.5708, 53, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 0, 0.261799, 68, 39, -0.140485, 0.0412443, 2.23955e-05, 0.000102034]
    - [0.2, 6, 6.5, 0.261799, 0.523599, 56, 21, -0.0988912, 0.0661426, 6.28357e-05, 0.00014022]
    - [0.2, 6, 6.5, 0.523599, 0.785398, 91, 9, -0.0988506, 0.02677, 2.42512e-06, 5.50415e-05]
    - [0.2, 6, 6.5, 0.785398, 1.0472, 85, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.0472, 1.309, 152, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.309, 1.5708, 75, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 0, 0.261799, 76, 18, -0.151075, 0.0562684, 7.92831e-05, 0.000108504]
    - [0.2, 6.5, 7, 0.261799, 0.523599, 61, 7, -0.12339, 0.0576646, -4.04411e-05, 0.000150937]
    - [0.2, 6.5, 7, 0.523599, 0.785398, 70, 6, -0.0791742, 0.0159618, 0.000108248, 0.0001457]
    - [0.2, 6.5, 7, 0.785398, 1.0472, 79, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.0472, 1.309, 104, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.309, 1.5708, 54, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0, 0.261799, 53, 4, -0.126384, 0.0624446, 1.89911e-05, 0.000122642]
    - [0.2, 7, 7.5, 0.261799, 0.523599, 54, 2, -0.102238, 0.00252124, -1.56413e-05, 2.11507e-05]
    - [0.2, 7, 7.5, 0.523599, 0.785398, 58, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0.785398, 1.0472, 47, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.0472, 1.309, 119, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.309, 1.5708, 47, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0, 0.261799, 48, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.261799, 0.523599, 46, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.523599, 0.785398, 52, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.785398, 1.0472, 51, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.0472, 1.309, 136, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.309, 1.5708, 59, 0, 0, 0, 0, 0]
