# Calibration of the planner's models, written by mptp_calibrate (issue 12
# item 4). config/belief.yaml includes a file like this one with its key
# `calibration`: motion, observation and sensing below then replace its
# hand-set values. The *_fit sections hold the intervals (99.9 %), the
# errors the models cannot represent, and the hand-set values beside.
# Regenerate with the command under provenance; do not edit the values.
provenance:
  tool: mptp_calibrate
  command: "/work/main/devel/lib/mptp/mptp_calibrate --recording /work/main/bench/out/calibration_sim_seed1 --recording /work/main/bench/out/calibration_sim_seed2 --recording /work/main/bench/out/calibration_sim_seed3 --recording /work/main/bench/out/calibration_sim_seed4 --recording /work/main/bench/out/calibration_sim_seed5 --recording /work/main/bench/out/calibration_sim_seed6 --out /work/main/bench/out/calibration_sim_pooled.yaml"
  input: "run 0: recording /work/main/bench/out/calibration_sim_seed1 (simulator in process: routine (execution::CalibrationDriver) with 4564 camera frames while moving, then 8000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 1); run 1: recording /work/main/bench/out/calibration_sim_seed2 (simulator in process: routine (execution::CalibrationDriver) with 4554 camera frames while moving, then 8000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 2); run 2: recording /work/main/bench/out/calibration_sim_seed3 (simulator in process: routine (execution::CalibrationDriver) with 4610 camera frames while moving, then 8000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 3); run 3: recording /work/main/bench/out/calibration_sim_seed4 (simulator in process: routine (execution::CalibrationDriver) with 4363 camera frames while moving, then 8000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 4); run 4: recording /work/main/bench/out/calibration_sim_seed5 (simulator in process: routine (execution::CalibrationDriver) with 4623 camera frames while moving, then 8000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 5); run 5: recording /work/main/bench/out/calibration_sim_seed6 (simulator in process: routine (execution::CalibrationDriver) with 4639 camera frames while moving, then 8000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 6)"
  date: "2026-12-22T01:23:10Z"
  duration: 27352.5  # [s] recorded
  runs: 6  # power-ups of the base, each with its own heading-rate bias
  segments: 2400
  frames: 75353
  candidates: 73942  # (frame, tag) pairs that could have been seen
  detections: 26012
  unmatched_detections: 0
  detections_outside_candidates: 0  # left out
motion:
  alpha1: 2.10545e-06
  alpha2: 7.61209e-07
  alpha3: 9.2353e-08
  alpha4: 6.6384e-10
  heading_bias_stddev: 0.000811702  # [rad/s] across the 6 run(s)
motion_fit:
  segments: 2399
  turns_on_spot: 454
  alpha1: {value: 2.10545e-06, stddev: 6.45712e-08, lower: 1.89298e-06, upper: 2.31793e-06}  # hand-set: 0.0001
  alpha2: {value: 7.61209e-07, stddev: 3.92499e-08, lower: 6.32056e-07, upper: 8.90362e-07}  # hand-set: 0.0001
  alpha3: {value: 9.2353e-08, stddev: 3.49876e-09, lower: 8.08402e-08, upper: 1.03866e-07}  # hand-set: 0.0025
  alpha4: {value: 6.6384e-10, stddev: 2.58054e-10, lower: 0, upper: 1.51298e-09}  # hand-set: 0.0005
  # Systematic errors W cannot represent (mean relative residuals):
  translation_scale: {value: 2.6539e-06, stddev: 7.09959e-06, lower: -2.07075e-05, upper: 2.60153e-05, significant: false}
  rotation_scale: {value: -3.51773e-05, stddev: 8.18363e-05, lower: -0.000304462, upper: 0.000234107, significant: false}
  heading_drift_rate: {value: -0.000575921, stddev: 1.4478e-05, lower: -0.000623561, upper: -0.00052828, significant: true}  # [rad/s] before the bias is removed
  # The heading-rate bias of each run (odometry minus truth, [rad/s]), fitted with
  # the alphas; its spread across runs is the EKF's prior (one run: |b|, a wide estimate).
  heading_bias_stddev: {value: 0.000811702, stddev: 0.000234318, lower: 0.000404985, upper: 0.00363363}
  run_heading_bias:
    - {run: 0, segments: 400, bias: {value: -0.000549324, stddev: 5.24254e-06, lower: -0.000566575, upper: -0.000532073, significant: true}}
    - {run: 1, segments: 399, bias: {value: -0.000770052, stddev: 3.04958e-06, lower: -0.000780087, upper: -0.000760017, significant: true}}
    - {run: 2, segments: 400, bias: {value: -0.00162988, stddev: 7.88111e-06, lower: -0.00165581, upper: -0.00160394, significant: true}}
    - {run: 3, segments: 400, bias: {value: -0.000276101, stddev: 1.18273e-05, lower: -0.000315019, upper: -0.000237183, significant: true}}
    - {run: 4, segments: 400, bias: {value: -0.000382419, stddev: 9.41891e-06, lower: -0.000413412, upper: -0.000351426, significant: true}}
    - {run: 5, segments: 400, bias: {value: 0.000424169, stddev: 1.18134e-05, lower: 0.000385297, upper: 0.000463042, significant: true}}
observation:
  sigma_r0: 0.000202858
  k_r: 0
  k_r2: 0.00122725  # [1/m]
  sigma_phi: 0.000343596
  range_bias0: -0.00165617  # [m] the EKF expects z = h(x) + bias
  range_bias_slope: 0.00429347  # [m/m]
  range_bias_quadratic: -0.00218408  # [1/m]
  bearing_bias: 3.74378e-05  # [rad]
sensing:  # detection envelope at rate 0.9 of the 0.2 m tags
  tag_size: 0.2
  range_min: 0
  range_max: 5.5
  fov: 1.1168
  max_viewing_angle: 1.396
observation_fit:
  detections_used: 19336  # inside the envelope, outliers removed
  outliers: 0
  sigma_r0: {value: 0.000202858, stddev: 2.94213e-05, lower: 0.000106046, upper: 0.00029967}  # hand-set: 0.02
  k_r: {value: 0, stddev: 5.59704e-05, lower: 0, upper: 0.000184172}  # hand-set: 0.02
  k_r2: {value: 0.00122725, stddev: 1.96986e-05, lower: 0.00116243, upper: 0.00129207}  # [1/m] hand-set: 0
  sigma_phi: {value: 0.000343596, stddev: 1.74723e-06, lower: 0.000337847, upper: 0.000349345}  # hand-set: 0.0175
  # Biases Q cannot represent: range error = bias0 + bias_slope r + bias_quadratic r^2.
  range_bias0: {value: -0.00165617, stddev: 4.16012e-05, lower: -0.00179306, upper: -0.00151928, significant: true}  # [m]
  range_bias_slope: {value: 0.00429347, stddev: 7.91469e-05, lower: 0.00403303, upper: 0.0045539, significant: true}  # [m/m]
  range_bias_quadratic: {value: -0.00218408, stddev: 2.78569e-05, lower: -0.00227574, upper: -0.00209242, significant: true}  # [1/m]
  bearing_bias: {value: 3.74378e-05, stddev: 2.47095e-06, lower: 2.93071e-05, upper: 4.55686e-05, significant: true}  # [rad]
  # The r^2 terms of the range model, each by likelihood ratio against the linear form
  # (in the model above when significant):
  quadratic_terms:
    - {quantity: range_bias, term: "r^2", coefficient: {value: -0.00377097, stddev: 3.83587e-05, lower: -0.00389719, upper: -0.00364475}, lr_statistic: 7837.71, significant: true}
    - {quantity: range_sigma, term: "r^2", coefficient: {value: 0.00145276, stddev: 2.16654e-05, lower: 0.00138147, upper: 0.00152405}, lr_statistic: 16413.8, significant: true}
  # Extra sigma terms, by likelihood ratio against the fitted form (reported, not modelled):
  effects:
    - {quantity: range, term: "r*(sec(psi)-1)", coefficient: {value: -0.000269411, stddev: 7.93071e-06, lower: -0.000295507, upper: -0.000243315}, lr_statistic: 1189.35, significant: true}
    - {quantity: bearing, term: "r", coefficient: {value: -7.34336e-05, stddev: 9.39132e-07, lower: -7.65239e-05, upper: -7.03434e-05}, lr_statistic: 8061.35, significant: true}
    - {quantity: bearing, term: "sec(psi)-1", coefficient: {value: -6.79008e-05, stddev: 1.85083e-06, lower: -7.3991e-05, upper: -6.18106e-05}, lr_statistic: 1822.21, significant: true}
  # Frames of one tag from the same true geometry (observation stops of several frames):
  # the correlation of their normalised errors is the part of Q's variance the frames share
  # (a function of the geometry, not drawn afresh per frame; the EKF takes frames as independent).
  repeats:
    pairs: 7130
    range_correlation: {value: 0.836763, stddev: 0.00355154, lower: 0.824689, upper: 0.848075}
    bearing_correlation: {value: 0.977725, stddev: 0.000521842, lower: 0.97594, upper: 0.979378}
    frame_sigma_r0: {value: 2.36908e-09, stddev: 1.14962e-05, lower: 0, upper: 3.7831e-05}  # the per-frame part alone
    frame_k_r: {value: 0, stddev: 2.68376e-05, lower: 0, upper: 8.83098e-05}
    frame_k_r2: {value: 0.000495948, stddev: 1.1001e-05, lower: 0.000459749, upper: 0.000532147}  # [1/m]
    frame_sigma_phi: {value: 5.34584e-05, stddev: 4.47668e-07, lower: 5.19853e-05, upper: 5.49314e-05}
  # Consecutive detections of one tag: their error correlation by the robot's displacement
  # relative to the tag between them [lo, hi) m (0 when < 20 pairs):
  correlation_by_displacement:  # [lo, hi, pairs, range, bearing]
    - [0, 0.005, 7339, 0.819388, 0.969828]
    - [0.005, 0.05, 129, 0.587844, 0.2466]
    - [0.05, 0.15, 126, 0.406035, 0.0166514]
    - [0.15, 0.3, 326, 0.540422, 0.175295]
    - [0.3, 0.6, 405, 0.253522, -0.0409643]
    - [0.6, 1.2, 684, 0.0441445, -0.0118972]
  envelopes:  # hand-set (derived from belief.yaml's camera): range_min 0.175, range_max 3.5, fov 1.09479, max_viewing_angle 1.0472
    - tag_size: 0.2
      range_min: 0  # censored: no closer data
      range_max: 5.5
      fov: 1.1168
      max_viewing_angle: 1.396  # censored
      samples: 73942
      inside: 19827
      rate_inside: {value: 0.975236, stddev: 0.00110367, lower: 0.971604, upper: 0.978867}
      rate_outside: {value: 0.123367, stddev: 0.00141367, lower: 0.118715, upper: 0.128019}
  undetermined:  # tag sizes whose envelope the data cannot place (left out of the fit)
  # [tag_size, range_lo, range_hi, viewing_lo, viewing_hi, candidates, detections,
  #  range_error_mean, range_error_std, bearing_error_mean, bearing_error_std],
  # over the candidates inside the field of view beyond range_min:
  cells:
    - [0.2, 0, 0.5, 0, 0.261799, 142, 142, -3.76992e-05, 0.000303344, 7.50664e-05, 0.000657338]
    - [0.2, 0, 0.5, 0.261799, 0.523599, 90, 90, -6.58051e-06, 0.00042692, -0.000102359, 0.000887926]
    - [0.2, 0, 0.5, 0.523599, 0.785398, 76, 76, -3.35056e-05, 4.7603e-05, -2.94791e-05, 0.000130259]
    - [0.2, 0, 0.5, 0.785398, 1.0472, 32, 32, -1.43475e-05, 6.2529e-05, 4.15977e-05, 0.000111339]
    - [0.2, 0.5, 1, 0, 0.261799, 465, 465, 8.2488e-05, 0.00195041, 2.58033e-05, 0.00146347]
    - [0.2, 0.5, 1, 0.261799, 0.523599, 426, 426, -3.68403e-05, 0.000428644, 5.98074e-05, 0.000642416]
    - [0.2, 0.5, 1, 0.523599, 0.785398, 402, 402, -1.61155e-05, 0.00020623, 1.97794e-05, 0.000120508]
    - [0.2, 0.5, 1, 0.785398, 1.0472, 491, 491, -3.89535e-06, 0.000217873, -1.50004e-05, 0.000122256]
    - [0.2, 0.5, 1, 1.0472, 1.309, 263, 263, 6.39943e-06, 0.00026421, -9.3519e-06, 0.000119969]
    - [0.2, 0.5, 1, 1.309, 1.5708, 42, 42, 2.46871e-05, 0.000438868, -2.17586e-07, 0.000133442]
    - [0.2, 1, 1.5, 0, 0.261799, 510, 501, -0.000274276, 0.00275022, 6.29132e-05, 0.00079066]
    - [0.2, 1, 1.5, 0.261799, 0.523599, 508, 507, -0.000136782, 0.000959546, 4.17501e-05, 0.000413558]
    - [0.2, 1, 1.5, 0.523599, 0.785398, 510, 510, 5.32524e-05, 0.000559519, 3.5449e-05, 0.000229849]
    - [0.2, 1, 1.5, 0.785398, 1.0472, 534, 533, 2.82542e-05, 0.000474826, 1.60619e-05, 0.000128043]
    - [0.2, 1, 1.5, 1.0472, 1.309, 508, 506, 7.80027e-05, 0.00066766, 5.67078e-06, 0.000121618]
    - [0.2, 1, 1.5, 1.309, 1.5708, 121, 115, -0.000204191, 0.000981535, 4.54e-05, 0.000149843]
    - [0.2, 1.5, 2, 0, 0.261799, 530, 520, -0.00120368, 0.0044331, 3.91434e-05, 0.000307706]
    - [0.2, 1.5, 2, 0.261799, 0.523599, 578, 572, -0.000435676, 0.00205197, 5.56507e-05, 0.000325988]
    - [0.2, 1.5, 2, 0.523599, 0.785398, 601, 600, 8.24056e-05, 0.00091087, 2.59669e-05, 0.000310612]
    - [0.2, 1.5, 2, 0.785398, 1.0472, 526, 524, 0.000187044, 0.000805435, 4.43033e-05, 0.000129637]
    - [0.2, 1.5, 2, 1.0472, 1.309, 666, 658, 0.000228745, 0.00128022, 2.55815e-05, 0.00014097]
    - [0.2, 1.5, 2, 1.309, 1.5708, 205, 119, -3.08916e-05, 0.00179059, 2.50587e-05, 0.000162354]
    - [0.2, 2, 2.5, 0, 0.261799, 618, 607, -0.003088, 0.00698481, 2.72227e-05, 0.000268077]
    - [0.2, 2, 2.5, 0.261799, 0.523599, 553, 546, -0.000562206, 0.00431077, 2.53728e-05, 0.000229581]
    - [0.2, 2, 2.5, 0.523599, 0.785398, 610, 602, -0.000322764, 0.00190022, 3.75707e-05, 0.000145248]
    - [0.2, 2, 2.5, 0.785398, 1.0472, 622, 615, 0.000242742, 0.00122858, 3.21906e-05, 0.000117402]
    - [0.2, 2, 2.5, 1.0472, 1.309, 587, 552, 0.000566014, 0.00198413, 3.13112e-05, 0.000152338]
    - [0.2, 2, 2.5, 1.309, 1.5708, 174, 29, 0.000705345, 0.00164979, 5.50858e-05, 0.000182295]
    - [0.2, 2.5, 3, 0, 0.261799, 576, 562, -0.00583309, 0.0113034, 3.74087e-05, 0.000212317]
    - [0.2, 2.5, 3, 0.261799, 0.523599, 550, 530, -0.00281028, 0.00743258, 4.80691e-05, 0.000144453]
    - [0.2, 2.5, 3, 0.523599, 0.785398, 581, 559, -0.00190002, 0.00381061, 4.63827e-05, 0.000131167]
    - [0.2, 2.5, 3, 0.785398, 1.0472, 611, 605, -0.000670889, 0.00243146, 2.98884e-05, 0.000130179]
    - [0.2, 2.5, 3, 1.0472, 1.309, 609, 459, 0.000133376, 0.00326594, 5.53479e-05, 0.000140341]
    - [0.2, 2.5, 3, 1.309, 1.5708, 228, 4, 0.00233883, 0.00154222, -2.4742e-05, 3.54511e-05]
    - [0.2, 3, 3.5, 0, 0.261799, 572, 555, -0.0138735, 0.0158221, 4.3158e-05, 0.000156218]
    - [0.2, 3, 3.5, 0.261799, 0.523599, 707, 677, -0.0059156, 0.0162914, 3.44324e-05, 0.000181984]
    - [0.2, 3, 3.5, 0.523599, 0.785398, 648, 628, -0.00578291, 0.00632492, 6.3508e-05, 0.000162804]
    - [0.2, 3, 3.5, 0.785398, 1.0472, 565, 553, -0.00510837, 0.00517488, 4.81959e-05, 0.000136473]
    - [0.2, 3, 3.5, 1.0472, 1.309, 593, 351, -0.00276131, 0.0055127, 4.49153e-05, 0.000148374]
    - [0.2, 3, 3.5, 1.309, 1.5708, 204, 0, 0, 0, 0, 0]
    - [0.2, 3.5, 4, 0, 0.261799, 642, 620, -0.0242689, 0.0226008, 4.63903e-05, 0.000164025]
    - [0.2, 3.5, 4, 0.261799, 0.523599, 570, 536, -0.0106277, 0.0257047, 4.06232e-05, 0.00016702]
    - [0.2, 3.5, 4, 0.523599, 0.785398, 669, 639, -0.015292, 0.0103865, 5.75956e-05, 0.00013765]
    - [0.2, 3.5, 4, 0.785398, 1.0472, 638, 610, -0.0136273, 0.00893524, 3.84067e-05, 0.000132484]
    - [0.2, 3.5, 4, 1.0472, 1.309, 583, 191, -0.0079449, 0.00731962, 4.6505e-05, 0.000137114]
    - [0.2, 3.5, 4, 1.309, 1.5708, 239, 0, 0, 0, 0, 0]
    - [0.2, 4, 4.5, 0, 0.261799, 635, 601, -0.0445673, 0.0263175, 4.91583e-05, 0.000136271]
    - [0.2, 4, 4.5, 0.261799, 0.523599, 602, 574, -0.02355, 0.0330202, 4.99832e-05, 0.000188219]
    - [0.2, 4, 4.5, 0.523599, 0.785398, 538, 505, -0.0279264, 0.0202977, 5.84854e-05, 0.000149718]
    - [0.2, 4, 4.5, 0.785398, 1.0472, 613, 530, -0.025159, 0.0149517, 5.40955e-05, 0.000133872]
    - [0.2, 4, 4.5, 1.0472, 1.309, 625, 89, -0.0182769, 0.0137164, 3.4338e-05, 0.00012891]
    - [0.2, 4, 4.5, 1.309, 1.5708, 297, 0, 0, 0, 0, 0]
    - [0.2, 4.5, 5, 0, 0.261799, 393, 363, -0.0654642, 0.0352842, 6.31169e-05, 0.000163305]
    - [0.2, 4.5, 5, 0.261799, 0.523599, 440, 411, -0.0419298, 0.039896, 2.65463e-05, 0.000171319]
    - [0.2, 4.5, 5, 0.523599, 0.785398, 545, 509, -0.049407, 0.0261826, 3.39358e-05, 0.000159158]
    - [0.2, 4.5, 5, 0.785398, 1.0472, 592, 360, -0.0439252, 0.0201594, 3.76683e-05, 0.000134402]
    - [0.2, 4.5, 5, 1.0472, 1.309, 619, 21, -0.0386262, 0.0170243, -2.96095e-05, 9.71269e-05]
    - [0.2, 4.5, 5, 1.309, 1.5708, 245, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 0, 0.261799, 398, 343, -0.0961129, 0.0375964, 6.48061e-05, 0.0001603]
    - [0.2, 5, 5.5, 0.261799, 0.523599, 428, 382, -0.0644151, 0.0477156, 2.9956e-05, 0.000156307]
    - [0.2, 5, 5.5, 0.523599, 0.785398, 492, 378, -0.0684445, 0.0285427, 4.76166e-05, 0.000176133]
    - [0.2, 5, 5.5, 0.785398, 1.0472, 600, 168, -0.0668867, 0.0234838, 1.71574e-05, 0.000109889]
    - [0.2, 5, 5.5, 1.0472, 1.309, 659, 5, -0.0496562, 0.0109734, 0.000160744, 0.000187816]
    - [0.2, 5, 5.5, 1.309, 1.5708, 292, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 0, 0.261799, 407, 283, -0.11397, 0.0494825, 7.91631e-05, 0.000146042]
    - [0.2, 5.5, 6, 0.261799, 0.523599, 359, 234, -0.0974535, 0.049367, 5.17793e-05, 0.000149558]
    - [0.2, 5.5, 6, 0.523599, 0.785398, 394, 174, -0.087687, 0.0402413, 3.19353e-05, 0.000149394]
    - [0.2, 5.5, 6, 0.785398, 1.0472, 611, 47, -0.0751319, 0.0289594, 9.03882e-06, 0.000139679]
    - [0.2, 5.5, 6, 1.0472, 1.309, 690, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 1.309, 1.5708, 309, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 0, 0.261799, 396, 189, -0.127159, 0.0508483, 6.43383e-05, 0.000136846]
    - [0.2, 6, 6.5, 0.261799, 0.523599, 304, 96, -0.101617, 0.0647861, 5.85016e-05, 0.000125413]
    - [0.2, 6, 6.5, 0.523599, 0.785398, 400, 51, -0.0949374, 0.0432962, 6.26499e-05, 0.000150647]
    - [0.2, 6, 6.5, 0.785398, 1.0472, 560, 6, -0.106177, 0.0229213, 5.62894e-05, 6.03541e-05]
    - [0.2, 6, 6.5, 1.0472, 1.309, 807, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.309, 1.5708, 347, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 0, 0.261799, 372, 79, -0.146418, 0.0584033, 7.01724e-05, 0.000136668]
    - [0.2, 6.5, 7, 0.261799, 0.523599, 361, 40, -0.132327, 0.0610195, 7.35639e-05, 0.000125999]
    - [0.2, 6.5, 7, 0.523599, 0.785398, 361, 14, -0.0895723, 0.0192169, 6.96613e-06, 0.00015551]
    - [0.2, 6.5, 7, 0.785398, 1.0472, 403, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.0472, 1.309, 717, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.309, 1.5708, 274, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0, 0.261799, 346, 23, -0.112151, 0.0661416, 9.45359e-05, 0.000210704]
    - [0.2, 7, 7.5, 0.261799, 0.523599, 331, 6, -0.118945, 0.0206506, 3.05943e-05, 8.09279e-05]
    - [0.2, 7, 7.5, 0.523599, 0.785398, 339, 6, -0.0725741, 0.0703759, -7.10383e-06, 0.000304613]
    - [0.2, 7, 7.5, 0.785398, 1.0472, 384, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.0472, 1.309, 701, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.309, 1.5708, 235, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0, 0.261799, 313, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.261799, 0.523599, 300, 1, -0.170625, 0, 2.31498e-05, 0]
    - [0.2, 7.5, 8, 0.523599, 0.785398, 337, 1, -0.0901379, 0, 7.4422e-05, 0]
    - [0.2, 7.5, 8, 0.785398, 1.0472, 367, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.0472, 1.309, 700, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.309, 1.5708, 387, 0, 0, 0, 0, 0]
