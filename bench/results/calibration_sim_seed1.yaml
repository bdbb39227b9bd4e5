# Calibration of the planner's models, written by mptp_calibrate (issue 12
# item 4). config/belief.yaml includes a file like this one with its key
# `calibration`: motion, observation and sensing below then replace its
# hand-set values. The *_fit sections hold the intervals (99.9 %), the
# errors the models cannot represent, and the hand-set values beside.
# Regenerate with the command under provenance; do not edit the values.
provenance:
  tool: mptp_calibrate
  command: "devel/lib/mptp/mptp_calibrate --recording bench/out/calibration_sim_seed1 --out bench/out/calibration_sim_seed1.yaml"
  input: "recording bench/out/calibration_sim_seed1 (simulator in process: routine (execution::CalibrationDriver) with 4564 camera frames while moving, then 8000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 1)"
  date: "2026-12-22T01:23:08Z"
  duration: 4563.59  # [s] recorded
  runs: 1  # power-ups of the base, each with its own heading-rate bias
  segments: 400
  frames: 12564
  candidates: 12262  # (frame, tag) pairs that could have been seen
  detections: 4264
  unmatched_detections: 0
  detections_outside_candidates: 0  # left out
motion:
  alpha1: 4.13845e-07
  alpha2: 3.49644e-07
  alpha3: 1.69199e-07
  alpha4: 1e-12
  heading_bias_stddev: 0.000554829  # [rad/s] across the 1 run(s)
motion_fit:
  segments: 400
  turns_on_spot: 81
  alpha1: {value: 4.13845e-07, stddev: 3.63692e-08, lower: 2.94171e-07, upper: 5.33519e-07}  # hand-set: 0.0001
  alpha2: {value: 3.49644e-07, stddev: 3.63704e-08, lower: 2.29966e-07, upper: 4.69322e-07}  # hand-set: 0.0001
  alpha3: {value: 1.69199e-07, stddev: 1.49216e-08, lower: 1.20099e-07, upper: 2.18299e-07}  # hand-set: 0.0025
  alpha4: {value: 1e-12, stddev: 8.62342e-10, lower: 0, upper: 2.83856e-09}  # hand-set: 0.0005
  # Systematic errors W cannot represent (mean relative residuals):
  translation_scale: {value: 4.15889e-06, stddev: 2.25908e-05, lower: -7.01767e-05, upper: 7.84945e-05, significant: false}
  rotation_scale: {value: 0.00011209, stddev: 0.000101814, lower: -0.000222932, upper: 0.000447112, significant: false}
  heading_drift_rate: {value: -0.000534399, stddev: 3.61965e-06, lower: -0.000546309, upper: -0.000522488, significant: true}  # [rad/s] before the bias is removed
  # The heading-rate bias of each run (odometry minus truth, [rad/s]), fitted with
  # the alphas; its spread across runs is the EKF's prior (one run: |b|, a wide estimate).
  heading_bias_stddev: {value: 0.000554829, stddev: 0.000392323, lower: 0.000159399, upper: 0.885379}
  run_heading_bias:
    - {run: 0, segments: 400, bias: {value: -0.000554834, stddev: 2.40205e-06, lower: -0.000562738, upper: -0.00054693, significant: true}}
observation:
  sigma_r0: 0.000211871
  k_r: 0
  k_r2: 0.00126273  # [1/m]
  sigma_phi: 0.000292475
  range_bias0: -0.00171134  # [m] the EKF expects z = h(x) + bias
  range_bias_slope: 0.00436819  # [m/m]
  range_bias_quadratic: -0.00219091  # [1/m]
  bearing_bias: 4.26079e-05  # [rad]
sensing:  # detection envelope at rate 0.9 of the 0.2 m tags
  tag_size: 0.2
  range_min: 0
  range_max: 5.5
  fov: 1.1168
  max_viewing_angle: 1.396
observation_fit:
  detections_used: 3241  # inside the envelope, outliers removed
  outliers: 0
  sigma_r0: {value: 0.000211871, stddev: 7.92634e-05, lower: 0, upper: 0.00047269}  # hand-set: 0.02
  k_r: {value: 0, stddev: 0.000146506, lower: 0, upper: 0.000482083}  # hand-set: 0.02
  k_r2: {value: 0.00126273, stddev: 5.05482e-05, lower: 0.0010964, upper: 0.00142906}  # [1/m] hand-set: 0
  sigma_phi: {value: 0.000292475, stddev: 3.63274e-06, lower: 0.000280522, upper: 0.000304429}  # hand-set: 0.0175
  # Biases Q cannot represent: range error = bias0 + bias_slope r + bias_quadratic r^2.
  range_bias0: {value: -0.00171134, stddev: 0.000112066, lower: -0.00208009, upper: -0.00134258, significant: true}  # [m]
  range_bias_slope: {value: 0.00436819, stddev: 0.000207161, lower: 0.00368653, upper: 0.00504986, significant: true}  # [m/m]
  range_bias_quadratic: {value: -0.00219091, stddev: 7.14813e-05, lower: -0.00242612, upper: -0.0019557, significant: true}  # [1/m]
  bearing_bias: {value: 4.26079e-05, stddev: 5.13748e-06, lower: 2.57029e-05, upper: 5.95129e-05, significant: true}  # [rad]
  # The r^2 terms of the range model, each by likelihood ratio against the linear form
  # (in the model above when significant):
  quadratic_terms:
    - {quantity: range_bias, term: "r^2", coefficient: {value: -0.00377665, stddev: 9.62354e-05, lower: -0.00409331, upper: -0.00345998}, lr_statistic: 1260.05, significant: true}
    - {quantity: range_sigma, term: "r^2", coefficient: {value: 0.0014797, stddev: 5.44509e-05, lower: 0.00130053, upper: 0.00165888}, lr_statistic: 2498.67, significant: true}
  # Extra sigma terms, by likelihood ratio against the fitted form (reported, not modelled):
  effects:
    - {quantity: range, term: "r*(sec(psi)-1)", coefficient: {value: -0.000278862, stddev: 2.05781e-05, lower: -0.000346575, upper: -0.00021115}, lr_statistic: 198.218, significant: true}
    - {quantity: bearing, term: "r", coefficient: {value: -6.24291e-05, stddev: 2.17742e-06, lower: -6.95939e-05, upper: -5.52642e-05}, lr_statistic: 970.086, significant: true}
    - {quantity: bearing, term: "sec(psi)-1", coefficient: {value: -6.75993e-05, stddev: 2.98802e-06, lower: -7.74315e-05, upper: -5.77671e-05}, lr_statistic: 336.228, significant: true}
  # Frames of one tag from the same true geometry (observation stops of several frames):
  # the correlation of their normalised errors is the part of Q's variance the frames share
  # (a function of the geometry, not drawn afresh per frame; the EKF takes frames as independent).
  repeats:
    pairs: 1501
    range_correlation: {value: 0.764117, stddev: 0.0107515, lower: 0.726378, upper: 0.797262}
    bearing_correlation: {value: 0.944895, stddev: 0.00276907, lower: 0.935013, upper: 0.95331}
    frame_sigma_r0: {value: 2.42981e-09, stddev: 2.96867e-05, lower: 0, upper: 9.76873e-05}  # the per-frame part alone
    frame_k_r: {value: 0, stddev: 6.70229e-05, lower: 0, upper: 0.00022054}
    frame_k_r2: {value: 0.000550025, stddev: 2.6916e-05, lower: 0.000461457, upper: 0.000638593}  # [1/m]
    frame_sigma_phi: {value: 6.03426e-05, stddev: 1.10133e-06, lower: 5.67186e-05, upper: 6.39665e-05}
  # Consecutive detections of one tag: their error correlation by the robot's displacement
  # relative to the tag between them [lo, hi) m (0 when < 20 pairs):
  correlation_by_displacement:  # [lo, hi, pairs, range, bearing]
    - [0, 0.005, 1541, 0.762795, 0.926095]
    - [0.005, 0.05, 24, 0.649866, 0.221991]
    - [0.05, 0.15, 21, 0.718391, -0.114989]
    - [0.15, 0.3, 51, 0.406963, -0.212882]
    - [0.3, 0.6, 47, 0.309832, -0.0971536]
    - [0.6, 1.2, 7, 0, 0]
  envelopes:  # hand-set (derived from belief.yaml's camera): range_min 0.175, range_max 3.5, fov 1.09479, max_viewing_angle 1.0472
    - tag_size: 0.2
      range_min: 0  # censored: no closer data
      range_max: 5.5
      fov: 1.1168
      max_viewing_angle: 1.396  # censored
      samples: 12262
      inside: 3310
      rate_inside: {value: 0.979154, stddev: 0.00248326, lower: 0.970983, upper: 0.987325}
      rate_outside: {value: 0.114276, stddev: 0.00336254, lower: 0.103212, upper: 0.125341}
  undetermined:  # tag sizes whose envelope the data cannot place (left out of the fit)
  # [tag_size, range_lo, range_hi, viewing_lo, viewing_hi, candidates, detections,
  #  range_error_mean, range_error_std, bearing_error_mean, bearing_error_std],
  # over the candidates inside the field of view beyond range_min:
  cells:
    - [0.2, 0, 0.5, 0, 0.261799, 32, 32, 6.44892e-05, 0.000608668, 0.000326166, 0.00134355]
    - [0.2, 0, 0.5, 0.261799, 0.523599, 2, 2, 4.30927e-05, 3.54102e-05, 0.000257149, 2.1192e-05]
    - [0.2, 0, 0.5, 0.523599, 0.785398, 10, 10, -2.0503e-05, 4.57291e-05, -1.44922e-05, 7.7774e-05]
    - [0.2, 0, 0.5, 0.785398, 1.0472, 2, 2, 8.44818e-05, 4.45843e-05, 0.000224876, 4.01177e-05]
    - [0.2, 0.5, 1, 0, 0.261799, 100, 100, -4.53872e-05, 0.000887051, 3.20942e-05, 0.000353638]
    - [0.2, 0.5, 1, 0.261799, 0.523599, 66, 66, -6.97382e-05, 0.00019351, 2.53682e-05, 0.00014244]
    - [0.2, 0.5, 1, 0.523599, 0.785398, 62, 62, -3.62617e-05, 0.000128064, -1.43687e-05, 0.000121038]
    - [0.2, 0.5, 1, 0.785398, 1.0472, 66, 66, -2.39776e-05, 0.00022117, -1.74151e-05, 0.000126001]
    - [0.2, 0.5, 1, 1.0472, 1.309, 44, 44, -5.57183e-05, 0.000198594, -1.34163e-05, 0.000104698]
    - [0.2, 0.5, 1, 1.309, 1.5708, 6, 6, 0.000176263, 0.000323254, 5.28861e-05, 0.000139927]
    - [0.2, 1, 1.5, 0, 0.261799, 91, 90, 5.13444e-05, 0.00469606, 0.000184957, 0.000862589]
    - [0.2, 1, 1.5, 0.261799, 0.523599, 83, 83, -0.000214342, 0.00130893, -4.93387e-05, 0.000635924]
    - [0.2, 1, 1.5, 0.523599, 0.785398, 88, 88, 1.15721e-05, 0.00051558, 5.38186e-05, 0.000128227]
    - [0.2, 1, 1.5, 0.785398, 1.0472, 86, 85, 1.87592e-07, 0.000399386, 9.21934e-06, 0.000138114]
    - [0.2, 1, 1.5, 1.0472, 1.309, 78, 78, 1.01867e-05, 0.00065163, 2.00089e-05, 0.000128037]
    - [0.2, 1, 1.5, 1.309, 1.5708, 14, 12, 8.86497e-05, 0.000459754, 1.13035e-05, 0.000148173]
    - [0.2, 1.5, 2, 0, 0.261799, 81, 80, -0.000193564, 0.00765666, 0.000133049, 0.000493176]
    - [0.2, 1.5, 2, 0.261799, 0.523599, 105, 103, -0.000104147, 0.00219446, 5.87511e-05, 0.000156097]
    - [0.2, 1.5, 2, 0.523599, 0.785398, 105, 105, 0.000150297, 0.000800149, 4.35694e-05, 0.000152725]
    - [0.2, 1.5, 2, 0.785398, 1.0472, 69, 68, 0.000209638, 0.000725151, 2.46075e-05, 0.000128969]
    - [0.2, 1.5, 2, 1.0472, 1.309, 107, 107, 0.000450298, 0.00132873, 3.46054e-05, 0.000149169]
    - [0.2, 1.5, 2, 1.309, 1.5708, 34, 18, -0.000236508, 0.00236507, -2.86261e-05, 0.000241757]
    - [0.2, 2, 2.5, 0, 0.261799, 96, 96, -0.00250291, 0.00804117, -2.82987e-05, 0.000509369]
    - [0.2, 2, 2.5, 0.261799, 0.523599, 95, 95, -5.70442e-07, 0.00397741, 4.87334e-05, 0.000142608]
    - [0.2, 2, 2.5, 0.523599, 0.785398, 100, 99, -0.000180337, 0.00189777, 3.91885e-05, 0.000161517]
    - [0.2, 2, 2.5, 0.785398, 1.0472, 104, 104, 0.000334531, 0.00107463, 2.34163e-05, 0.000111945]
    - [0.2, 2, 2.5, 1.0472, 1.309, 102, 93, 0.000587917, 0.00217822, -1.21134e-05, 0.000134645]
    - [0.2, 2, 2.5, 1.309, 1.5708, 22, 1, 0.00226693, 0, -6.32054e-05, 0]
    - [0.2, 2.5, 3, 0, 0.261799, 109, 106, -0.00791331, 0.00945117, 3.6781e-05, 0.000150485]
    - [0.2, 2.5, 3, 0.261799, 0.523599, 94, 94, -0.00453853, 0.00711728, 5.64142e-05, 0.000139683]
    - [0.2, 2.5, 3, 0.523599, 0.785398, 92, 89, -0.00320999, 0.00419828, 4.51399e-05, 0.000119705]
    - [0.2, 2.5, 3, 0.785398, 1.0472, 91, 91, 0.000101515, 0.00198011, 2.98677e-05, 0.00013184]
    - [0.2, 2.5, 3, 1.0472, 1.309, 81, 61, 0.000760641, 0.00377105, 7.89692e-05, 0.000139888]
    - [0.2, 2.5, 3, 1.309, 1.5708, 23, 0, 0, 0, 0, 0]
    - [0.2, 3, 3.5, 0, 0.261799, 92, 84, -0.0136954, 0.0128275, 5.27707e-05, 0.000149188]
    - [0.2, 3, 3.5, 0.261799, 0.523599, 144, 136, -0.00633754, 0.0184032, 6.35138e-05, 0.000140055]
    - [0.2, 3, 3.5, 0.523599, 0.785398, 121, 119, -0.0066928, 0.0053067, 7.3742e-05, 0.000184237]
    - [0.2, 3, 3.5, 0.785398, 1.0472, 106, 104, -0.00430535, 0.00434239, 3.80809e-05, 0.00014177]
    - [0.2, 3, 3.5, 1.0472, 1.309, 94, 49, -0.00300181, 0.00437704, 1.45409e-05, 0.000142092]
    - [0.2, 3, 3.5, 1.309, 1.5708, 40, 0, 0, 0, 0, 0]
    - [0.2, 3.5, 4, 0, 0.261799, 105, 100, -0.0242724, 0.020127, 6.36508e-05, 0.000165035]
    - [0.2, 3.5, 4, 0.261799, 0.523599, 92, 87, -0.0140733, 0.0171415, 1.03799e-05, 0.000151015]
    - [0.2, 3.5, 4, 0.523599, 0.785398, 123, 121, -0.0155196, 0.00962604, 4.39043e-05, 0.000153839]
    - [0.2, 3.5, 4, 0.785398, 1.0472, 99, 97, -0.0151152, 0.0101405, 6.22145e-05, 0.00012025]
    - [0.2, 3.5, 4, 1.0472, 1.309, 93, 31, -0.00802894, 0.00498285, 5.97825e-05, 0.000105898]
    - [0.2, 3.5, 4, 1.309, 1.5708, 36, 0, 0, 0, 0, 0]
    - [0.2, 4, 4.5, 0, 0.261799, 99, 93, -0.0403515, 0.0267924, 7.8951e-05, 0.000166775]
    - [0.2, 4, 4.5, 0.261799, 0.523599, 89, 89, -0.0278089, 0.0317669, 5.49605e-05, 0.000153394]
    - [0.2, 4, 4.5, 0.523599, 0.785398, 100, 95, -0.0273059, 0.0290797, 1.67184e-05, 0.000153379]
    - [0.2, 4, 4.5, 0.785398, 1.0472, 94, 79, -0.0237111, 0.0147824, 5.64511e-05, 0.000110341]
    - [0.2, 4, 4.5, 1.0472, 1.309, 89, 12, -0.0216542, 0.00921273, 5.97332e-05, 0.00012919]
    - [0.2, 4, 4.5, 1.309, 1.5708, 53, 0, 0, 0, 0, 0]
    - [0.2, 4.5, 5, 0, 0.261799, 69, 64, -0.0651596, 0.0390067, 4.52686e-05, 0.000157801]
    - [0.2, 4.5, 5, 0.261799, 0.523599, 69, 67, -0.0386568, 0.0480709, -3.31893e-06, 0.000160041]
    - [0.2, 4.5, 5, 0.523599, 0.785398, 121, 111, -0.0479987, 0.0347106, 2.78099e-05, 0.000171039]
    - [0.2, 4.5, 5, 0.785398, 1.0472, 84, 56, -0.0430481, 0.0169605, 2.8638e-05, 0.000112487]
    - [0.2, 4.5, 5, 1.0472, 1.309, 107, 4, -0.040326, 0.0177848, -1.7862e-06, 1.99395e-05]
    - [0.2, 4.5, 5, 1.309, 1.5708, 31, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 0, 0.261799, 61, 54, -0.0941332, 0.0272411, 3.64158e-05, 0.000138123]
    - [0.2, 5, 5.5, 0.261799, 0.523599, 55, 43, -0.0647311, 0.0481719, -2.76442e-05, 0.000109036]
    - [0.2, 5, 5.5, 0.523599, 0.785398, 68, 54, -0.069611, 0.0299613, 5.76437e-05, 0.000138349]
    - [0.2, 5, 5.5, 0.785398, 1.0472, 85, 32, -0.0608741, 0.0217272, 4.45654e-06, 0.000117077]
    - [0.2, 5, 5.5, 1.0472, 1.309, 112, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 1.309, 1.5708, 35, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 0, 0.261799, 59, 40, -0.113667, 0.0515883, 0.000111217, 0.000115273]
    - [0.2, 5.5, 6, 0.261799, 0.523599, 49, 33, -0.103762, 0.0386823, 0.000123493, 0.000146725]
    - [0.2, 5.5, 6, 0.523599, 0.785398, 71, 21, -0.0831175, 0.0390455, 6.74466e-05, 0.000165081]
    - [0.2, 5.5, 6, 0.785398, 1.0472, 115, 9, -0.0695301, 0.0218138, 4.383e-06, 8.85054e-05]
    - [0.2, 5.5, 6, 1.0472, 1.309, 110, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 1.309, 1.5708, 46, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 0, 0.261799, 87, 39, -0.122025, 0.0459229, 7.13447e-05, 0.000125981]
    - [0.2, 6, 6.5, 0.261799, 0.523599, 20, 2, -0.0154141, 0.00733272, 0.000115836, 3.18299e-06]
    - [0.2, 6, 6.5, 0.523599, 0.785398, 70, 15, -0.0856162, 0.0484616, 4.47305e-05, 9.68977e-05]
    - [0.2, 6, 6.5, 0.785398, 1.0472, 94, 2, -0.122448, 0.00193945, -1.99444e-05, 5.18876e-06]
    - [0.2, 6, 6.5, 1.0472, 1.309, 131, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.309, 1.5708, 56, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 0, 0.261799, 62, 9, -0.111029, 0.0567237, 6.05556e-05, 0.000111019]
    - [0.2, 6.5, 7, 0.261799, 0.523599, 52, 2, -0.138499, 0.0190538, 3.81041e-05, 4.71034e-06]
    - [0.2, 6.5, 7, 0.523599, 0.785398, 53, 3, -0.0921458, 0.0195866, -0.000177799, 0.000126078]
    - [0.2, 6.5, 7, 0.785398, 1.0472, 60, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.0472, 1.309, 125, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.309, 1.5708, 45, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0, 0.261799, 71, 2, -0.16934, 0.010353, 5.52177e-05, 1.324e-06]
    - [0.2, 7, 7.5, 0.261799, 0.523599, 48, 2, -0.142589, 0.0187914, 0.000133442, 1.95133e-05]
    - [0.2, 7, 7.5, 0.523599, 0.785398, 54, 2, -0.00981547, 0.00992474, 8.92493e-05, 2.62265e-05]
    - [0.2, 7, 7.5, 0.785398, 1.0472, 59, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.0472, 1.309, 113, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.309, 1.5708, 45, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0, 0.261799, 46, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.261799, 0.523599, 46, 1, -0.170625, 0, 2.31498e-05, 0]
    - [0.2, 7.5, 8, 0.523599, 0.785398, 57, 1, -0.0901379, 0, 7.4422e-05, 0]
    - [0.2, 7.5, 8, 0.785398, 1.0472, 47, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.0472, 1.309, 112, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.309, 1.5708, 81, 0, 0, 0, 0, 0]
