# Calibration of the planner's models, written by mptp_calibrate (issue 12
# item 4). config/belief.yaml includes a file like this one with its key
# `calibration`: motion, observation and sensing below then replace its
# hand-set values. The *_fit sections hold the intervals (99.9 %), the
# errors the models cannot represent, and the hand-set values beside.
# Regenerate with the command under provenance; do not edit the values.
provenance:
  tool: mptp_calibrate
  command: "/work/main/devel/lib/mptp/mptp_calibrate --recording /work/main/bench/out/calibration_sim_seed1 --recording /work/main/bench/out/calibration_sim_seed2 --recording /work/main/bench/out/calibration_sim_seed3 --recording /work/main/bench/out/calibration_sim_seed4 --recording /work/main/bench/out/calibration_sim_seed5 --recording /work/main/bench/out/calibration_sim_seed6 --out /work/main/bench/out/calibration_sim_pooled.yaml"
  input: "run 0: recording /work/main/bench/out/calibration_sim_seed1 (simulator in process: routine (execution::CalibrationDriver) with 4564 camera frames while moving, then 4000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 1); run 1: recording /work/main/bench/out/calibration_sim_seed2 (simulator in process: routine (execution::CalibrationDriver) with 4554 camera frames while moving, then 4000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 2); run 2: recording /work/main/bench/out/calibration_sim_seed3 (simulator in process: routine (execution::CalibrationDriver) with 4610 camera frames while moving, then 4000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 3); run 3: recording /work/main/bench/out/calibration_sim_seed4 (simulator in process: routine (execution::CalibrationDriver) with 4363 camera frames while moving, then 4000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 4); run 4: recording /work/main/bench/out/calibration_sim_seed5 (simulator in process: routine (execution::CalibrationDriver) with 4623 camera frames while moving, then 4000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 5); run 5: recording /work/main/bench/out/calibration_sim_seed6 (simulator in process: routine (execution::CalibrationDriver) with 4639 camera frames while moving, then 4000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 6)"
  date: "2026-12-22T00:39:17Z"
  duration: 27352.5  # [s] recorded
  runs: 6  # power-ups of the base, each with its own heading-rate bias
  segments: 2400
  frames: 51353
  candidates: 42416  # (frame, tag) pairs that could have been seen
  detections: 13945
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
  sigma_r0: 0.000221003
  k_r: 0
  k_r2: 0.00127407  # [1/m]
  sigma_phi: 0.000342857
  range_bias0: -0.00178794  # [m] the EKF expects z = h(x) + bias
  range_bias_slope: 0.0045761  # [m/m]
  range_bias_quadratic: -0.00228895  # [1/m]
  bearing_bias: 3.95009e-05  # [rad]
sensing:  # detection envelope at rate 0.9 of the 0.2 m tags
  tag_size: 0.2
  range_min: 0
  range_max: 5.5
  fov: 1.1168
  max_viewing_angle: 1.396
observation_fit:
  detections_used: 10310  # inside the envelope, outliers removed
  outliers: 0
  sigma_r0: {value: 0.000221003, stddev: 4.32367e-05, lower: 7.87316e-05, upper: 0.000363275}  # hand-set: 0.02
  k_r: {value: 0, stddev: 8.10883e-05, lower: 0, upper: 0.000266823}  # hand-set: 0.02
  k_r2: {value: 0.00127407, stddev: 2.80499e-05, lower: 0.00118177, upper: 0.00136637}  # [1/m] hand-set: 0
  sigma_phi: {value: 0.000342857, stddev: 2.38764e-06, lower: 0.000335, upper: 0.000350713}  # hand-set: 0.0175
  # Biases Q cannot represent: range error = bias0 + bias_slope r + bias_quadratic r^2.
  range_bias0: {value: -0.00178794, stddev: 6.11283e-05, lower: -0.00198909, upper: -0.0015868, significant: true}  # [m]
  range_bias_slope: {value: 0.0045761, stddev: 0.000114658, lower: 0.00419882, upper: 0.00495339, significant: true}  # [m/m]
  range_bias_quadratic: {value: -0.00228895, stddev: 3.96658e-05, lower: -0.00241947, upper: -0.00215842, significant: true}  # [1/m]
  bearing_bias: {value: 3.95009e-05, stddev: 3.37663e-06, lower: 2.83901e-05, upper: 5.06118e-05, significant: true}  # [rad]
  # The r^2 terms of the range model, each by likelihood ratio against the linear form
  # (in the model above when significant):
  quadratic_terms:
    - {quantity: range_bias, term: "r^2", coefficient: {value: -0.00389745, stddev: 5.39034e-05, lower: -0.00407482, upper: -0.00372008}, lr_statistic: 4228.84, significant: true}
    - {quantity: range_sigma, term: "r^2", coefficient: {value: 0.00151613, stddev: 3.07011e-05, lower: 0.0014151, upper: 0.00161715}, lr_statistic: 8319.56, significant: true}
  # Extra sigma terms, by likelihood ratio against the fitted form (reported, not modelled):
  effects:
    - {quantity: range, term: "r*(sec(psi)-1)", coefficient: {value: -0.000293856, stddev: 9.86415e-06, lower: -0.000326314, upper: -0.000261398}, lr_statistic: 637.613, significant: true}
    - {quantity: bearing, term: "r", coefficient: {value: -7.35426e-05, stddev: 1.27693e-06, lower: -7.77444e-05, upper: -6.93408e-05}, lr_statistic: 4364.26, significant: true}
    - {quantity: bearing, term: "sec(psi)-1", coefficient: {value: -6.73392e-05, stddev: 2.6252e-06, lower: -7.59775e-05, upper: -5.87009e-05}, lr_statistic: 910.456, significant: true}
  envelopes:  # hand-set (derived from belief.yaml's camera): range_min 0.175, range_max 3.5, fov 1.09479, max_viewing_angle 1.0472
    - tag_size: 0.2
      range_min: 0  # censored: no closer data
      range_max: 5.5
      fov: 1.1168
      max_viewing_angle: 1.396  # censored
      samples: 42416
      inside: 10704
      rate_inside: {value: 0.963191, stddev: 0.00181995, lower: 0.957203, upper: 0.96918}
      rate_outside: {value: 0.114625, stddev: 0.00178892, lower: 0.108739, upper: 0.120512}
  undetermined:  # tag sizes whose envelope the data cannot place (left out of the fit)
  # [tag_size, range_lo, range_hi, viewing_lo, viewing_hi, candidates, detections,
  #  range_error_mean, range_error_std, bearing_error_mean, bearing_error_std],
  # over the candidates inside the field of view beyond range_min:
  cells:
    - [0.2, 0, 0.5, 0, 0.261799, 71, 71, -3.54883e-05, 0.000306928, 9.11444e-05, 0.000647483]
    - [0.2, 0, 0.5, 0.261799, 0.523599, 46, 46, -1.52299e-05, 0.000436783, -0.000110447, 0.000902996]
    - [0.2, 0, 0.5, 0.523599, 0.785398, 38, 38, -3.95015e-05, 5.34307e-05, -3.78294e-05, 0.000124837]
    - [0.2, 0, 0.5, 0.785398, 1.0472, 16, 16, -6.71899e-06, 8.20664e-05, 3.37055e-05, 0.000122914]
    - [0.2, 0.5, 1, 0, 0.261799, 237, 237, 9.17633e-05, 0.00191425, 2.86865e-05, 0.00143639]
    - [0.2, 0.5, 1, 0.261799, 0.523599, 216, 216, -4.63591e-05, 0.000420214, 5.45052e-05, 0.000629802]
    - [0.2, 0.5, 1, 0.523599, 0.785398, 202, 202, -1.10773e-05, 0.00019123, 2.31034e-05, 0.000122213]
    - [0.2, 0.5, 1, 0.785398, 1.0472, 253, 253, 6.2963e-07, 0.000225541, -1.44879e-05, 0.000126078]
    - [0.2, 0.5, 1, 1.0472, 1.309, 133, 133, 7.13954e-06, 0.000258196, -7.34511e-06, 0.000118596]
    - [0.2, 0.5, 1, 1.309, 1.5708, 21, 21, 6.13152e-05, 0.000470468, 1.97714e-07, 0.00014348]
    - [0.2, 1, 1.5, 0, 0.261799, 269, 265, -0.000105184, 0.00395994, 9.38903e-05, 0.00084074]
    - [0.2, 1, 1.5, 0.261799, 0.523599, 264, 264, -0.000178992, 0.000991839, 4.20827e-05, 0.00050967]
    - [0.2, 1, 1.5, 0.523599, 0.785398, 259, 259, 5.41667e-05, 0.000580965, 3.63184e-05, 0.000226688]
    - [0.2, 1, 1.5, 0.785398, 1.0472, 273, 272, 3.06232e-05, 0.000467761, 1.72286e-05, 0.00012523]
    - [0.2, 1, 1.5, 1.0472, 1.309, 259, 257, 8.47459e-05, 0.000657957, 5.76844e-06, 0.000124983]
    - [0.2, 1, 1.5, 1.309, 1.5708, 62, 59, -0.000240373, 0.000978917, 4.26104e-05, 0.000153137]
    - [0.2, 1.5, 2, 0, 0.261799, 274, 268, -0.00106992, 0.00514776, 4.86466e-05, 0.00034658]
    - [0.2, 1.5, 2, 0.261799, 0.523599, 304, 301, -0.000419607, 0.00213394, 5.27914e-05, 0.000323549]
    - [0.2, 1.5, 2, 0.523599, 0.785398, 317, 316, 6.9991e-05, 0.000854415, 2.93737e-05, 0.000317937]
    - [0.2, 1.5, 2, 0.785398, 1.0472, 274, 272, 0.000182832, 0.000776844, 4.31988e-05, 0.000130611]
    - [0.2, 1.5, 2, 1.0472, 1.309, 345, 338, 0.000203051, 0.00131536, 2.62191e-05, 0.000143328]
    - [0.2, 1.5, 2, 1.309, 1.5708, 108, 64, 4.60932e-05, 0.00187433, 1.47561e-05, 0.00017772]
    - [0.2, 2, 2.5, 0, 0.261799, 328, 323, -0.00322218, 0.00712369, 3.21151e-05, 0.000270376]
    - [0.2, 2, 2.5, 0.261799, 0.523599, 297, 293, -0.000542858, 0.00425458, 2.92351e-05, 0.000198849]
    - [0.2, 2, 2.5, 0.523599, 0.785398, 324, 317, -0.000217925, 0.00196274, 4.26192e-05, 0.000157532]
    - [0.2, 2, 2.5, 0.785398, 1.0472, 333, 326, 0.000253607, 0.00125778, 2.781e-05, 0.000122053]
    - [0.2, 2, 2.5, 1.0472, 1.309, 311, 287, 0.000588158, 0.00215754, 3.02001e-05, 0.000151624]
    - [0.2, 2, 2.5, 1.309, 1.5708, 94, 18, 0.000919783, 0.00194708, 7.07946e-05, 0.000186625]
    - [0.2, 2.5, 3, 0, 0.261799, 325, 314, -0.00602571, 0.0106747, 3.54912e-05, 0.000210659]
    - [0.2, 2.5, 3, 0.261799, 0.523599, 306, 293, -0.00262947, 0.00785027, 5.12321e-05, 0.000156884]
    - [0.2, 2.5, 3, 0.523599, 0.785398, 321, 302, -0.00187756, 0.00381187, 4.65217e-05, 0.000135071]
    - [0.2, 2.5, 3, 0.785398, 1.0472, 323, 317, -0.000597635, 0.00238022, 2.5504e-05, 0.000128458]
    - [0.2, 2.5, 3, 1.0472, 1.309, 329, 242, 0.000163444, 0.00340072, 5.54528e-05, 0.000139142]
    - [0.2, 2.5, 3, 1.309, 1.5708, 127, 2, 0.00151092, 0.0045184, -2.86311e-05, 2.62371e-06]
    - [0.2, 3, 3.5, 0, 0.261799, 323, 308, -0.0143493, 0.0165517, 4.71107e-05, 0.000158838]
    - [0.2, 3, 3.5, 0.261799, 0.523599, 381, 358, -0.00661475, 0.0142849, 3.2977e-05, 0.000176316]
    - [0.2, 3, 3.5, 0.523599, 0.785398, 351, 336, -0.00562808, 0.00606813, 6.08921e-05, 0.000168819]
    - [0.2, 3, 3.5, 0.785398, 1.0472, 308, 297, -0.00538793, 0.00495028, 4.22598e-05, 0.000137595]
    - [0.2, 3, 3.5, 1.0472, 1.309, 322, 189, -0.00231272, 0.00558594, 4.72458e-05, 0.000148514]
    - [0.2, 3, 3.5, 1.309, 1.5708, 115, 0, 0, 0, 0, 0]
    - [0.2, 3.5, 4, 0, 0.261799, 363, 346, -0.0244437, 0.0219479, 4.44502e-05, 0.000159602]
    - [0.2, 3.5, 4, 0.261799, 0.523599, 320, 295, -0.00986411, 0.0253363, 4.8224e-05, 0.000167858]
    - [0.2, 3.5, 4, 0.523599, 0.785398, 368, 344, -0.0152976, 0.0105092, 5.89981e-05, 0.000140687]
    - [0.2, 3.5, 4, 0.785398, 1.0472, 361, 336, -0.0134182, 0.00911948, 3.3421e-05, 0.000136583]
    - [0.2, 3.5, 4, 1.0472, 1.309, 324, 110, -0.00807288, 0.00680368, 3.52822e-05, 0.00014151]
    - [0.2, 3.5, 4, 1.309, 1.5708, 132, 0, 0, 0, 0, 0]
    - [0.2, 4, 4.5, 0, 0.261799, 368, 340, -0.0442708, 0.0262922, 4.85335e-05, 0.000135431]
    - [0.2, 4, 4.5, 0.261799, 0.523599, 330, 307, -0.0224972, 0.0352322, 4.63908e-05, 0.000192369]
    - [0.2, 4, 4.5, 0.523599, 0.785398, 298, 274, -0.0282511, 0.0169328, 5.71268e-05, 0.000148781]
    - [0.2, 4, 4.5, 0.785398, 1.0472, 336, 289, -0.0253902, 0.014223, 5.47739e-05, 0.000136421]
    - [0.2, 4, 4.5, 1.0472, 1.309, 349, 50, -0.0178143, 0.0127842, 3.85296e-05, 0.000141144]
    - [0.2, 4, 4.5, 1.309, 1.5708, 178, 0, 0, 0, 0, 0]
    - [0.2, 4.5, 5, 0, 0.261799, 242, 216, -0.0671855, 0.0357858, 6.08254e-05, 0.000162965]
    - [0.2, 4.5, 5, 0.261799, 0.523599, 252, 226, -0.0408911, 0.0392962, 4.73802e-05, 0.000164966]
    - [0.2, 4.5, 5, 0.523599, 0.785398, 307, 275, -0.0480881, 0.0298376, 4.60318e-05, 0.000158132]
    - [0.2, 4.5, 5, 0.785398, 1.0472, 345, 190, -0.0434215, 0.0199785, 3.27901e-05, 0.000132671]
    - [0.2, 4.5, 5, 1.0472, 1.309, 350, 10, -0.0310258, 0.0195641, -4.47413e-05, 0.000100221]
    - [0.2, 4.5, 5, 1.309, 1.5708, 151, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 0, 0.261799, 271, 220, -0.0952691, 0.0377179, 6.17743e-05, 0.000162943]
    - [0.2, 5, 5.5, 0.261799, 0.523599, 245, 211, -0.0654534, 0.049827, 3.72535e-05, 0.000170451]
    - [0.2, 5, 5.5, 0.523599, 0.785398, 275, 206, -0.0657048, 0.0364266, 4.95533e-05, 0.000183603]
    - [0.2, 5, 5.5, 0.785398, 1.0472, 339, 88, -0.0652171, 0.0238137, 8.65309e-06, 0.000113672]
    - [0.2, 5, 5.5, 1.0472, 1.309, 382, 3, -0.0462703, 0.0151379, 0.00017706, 0.000200072]
    - [0.2, 5, 5.5, 1.309, 1.5708, 184, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 0, 0.261799, 273, 175, -0.114215, 0.0474964, 8.53731e-05, 0.00015043]
    - [0.2, 5.5, 6, 0.261799, 0.523599, 219, 134, -0.0946031, 0.0525019, 6.00156e-05, 0.000145551]
    - [0.2, 5.5, 6, 0.523599, 0.785398, 215, 88, -0.0875409, 0.0395816, 4.63005e-05, 0.000153906]
    - [0.2, 5.5, 6, 0.785398, 1.0472, 337, 28, -0.0746581, 0.0298884, 2.15383e-05, 0.000132615]
    - [0.2, 5.5, 6, 1.0472, 1.309, 383, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 1.309, 1.5708, 174, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 0, 0.261799, 243, 108, -0.129974, 0.048616, 6.90011e-05, 0.000130114]
    - [0.2, 6, 6.5, 0.261799, 0.523599, 183, 55, -0.110804, 0.0542921, 5.67843e-05, 0.000138397]
    - [0.2, 6, 6.5, 0.523599, 0.785398, 221, 24, -0.0957718, 0.0428435, 4.47554e-05, 0.000160866]
    - [0.2, 6, 6.5, 0.785398, 1.0472, 311, 3, -0.107122, 0.0374235, 6.10253e-05, 8.03934e-05]
    - [0.2, 6, 6.5, 1.0472, 1.309, 449, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.309, 1.5708, 206, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 0, 0.261799, 237, 46, -0.152619, 0.0600169, 8.79982e-05, 0.000142783]
    - [0.2, 6.5, 7, 0.261799, 0.523599, 217, 26, -0.137675, 0.0517355, 4.86643e-05, 0.00015852]
    - [0.2, 6.5, 7, 0.523599, 0.785398, 208, 9, -0.0766987, 0.0269114, -1.73647e-05, 0.000145662]
    - [0.2, 6.5, 7, 0.785398, 1.0472, 223, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.0472, 1.309, 399, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.309, 1.5708, 166, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0, 0.261799, 207, 12, -0.103736, 0.0769627, 7.26172e-05, 0.000225811]
    - [0.2, 7, 7.5, 0.261799, 0.523599, 194, 3, -0.0729434, 0.120956, 1.359e-05, 0.000136596]
    - [0.2, 7, 7.5, 0.523599, 0.785398, 186, 2, -0.00917407, 0.0217013, 0.000129877, 3.48752e-05]
    - [0.2, 7, 7.5, 0.785398, 1.0472, 216, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.0472, 1.309, 383, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.309, 1.5708, 137, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0, 0.261799, 186, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.261799, 0.523599, 171, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.523599, 0.785398, 183, 1, -0.0901379, 0, 7.4422e-05, 0]
    - [0.2, 7.5, 8, 0.785398, 1.0472, 212, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.0472, 1.309, 394, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.309, 1.5708, 216, 0, 0, 0, 0, 0]
