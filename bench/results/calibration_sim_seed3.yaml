# Calibration of the planner's models, written by mptp_calibrate (issue 12
# item 4). config/belief.yaml includes a file like this one with its key
# `calibration`: motion, observation and sensing below then replace its
# hand-set values. The *_fit sections hold the intervals (99.9 %), the
# errors the models cannot represent, and the hand-set values beside.
# Regenerate with the command under provenance; do not edit the values.
provenance:
  tool: mptp_calibrate
  command: "devel/lib/mptp/mptp_calibrate --recording bench/out/calibration_sim_seed3 --out bench/out/calibration_sim_seed3.yaml"
  input: "recording bench/out/calibration_sim_seed3 (simulator in process: routine (execution::CalibrationDriver) with 4610 camera frames while moving, then 8000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 3)"
  date: "2026-12-22T01:23:08Z"
  duration: 4609.53  # [s] recorded
  runs: 1  # power-ups of the base, each with its own heading-rate bias
  segments: 400
  frames: 12610
  candidates: 12062  # (frame, tag) pairs that could have been seen
  detections: 4279
  unmatched_detections: 0
  detections_outside_candidates: 0  # left out
motion:
  alpha1: 1.48412e-06
  alpha2: 3.44262e-06
  alpha3: 7.59829e-08
  alpha4: 6.81455e-10
  heading_bias_stddev: 0.00161676  # [rad/s] across the 1 run(s)
motion_fit:
  segments: 400
  turns_on_spot: 76
  alpha1: {value: 1.48412e-06, stddev: 1.51577e-07, lower: 9.85351e-07, upper: 1.98289e-06}  # hand-set: 0.0001
  alpha2: {value: 3.44262e-06, stddev: 2.93618e-07, lower: 2.47647e-06, upper: 4.40878e-06}  # hand-set: 0.0001
  alpha3: {value: 7.59829e-08, stddev: 7.00125e-09, lower: 5.29451e-08, upper: 9.90207e-08}  # hand-set: 0.0025
  alpha4: {value: 6.81455e-10, stddev: 4.95652e-10, lower: 0, upper: 2.31241e-09}  # hand-set: 0.0005
  # Systematic errors W cannot represent (mean relative residuals):
  translation_scale: {value: -1.78177e-05, stddev: 1.58979e-05, lower: -7.013e-05, upper: 3.44947e-05, significant: false}
  rotation_scale: {value: -2.34281e-05, stddev: 0.000455943, lower: -0.00152372, upper: 0.00147687, significant: false}
  heading_drift_rate: {value: -0.00189532, stddev: 3.79953e-06, lower: -0.00190782, upper: -0.00188281, significant: true}  # [rad/s] before the bias is removed
  # The heading-rate bias of each run (odometry minus truth, [rad/s]), fitted with
  # the alphas; its spread across runs is the EKF's prior (one run: |b|, a wide estimate).
  heading_bias_stddev: {value: 0.00161676, stddev: 0.00114322, lower: 0.000464486, upper: 2.57998}
  run_heading_bias:
    - {run: 0, segments: 400, bias: {value: -0.00161678, stddev: 7.56971e-06, lower: -0.00164169, upper: -0.00159187, significant: true}}
observation:
  sigma_r0: 8.14255e-09
  k_r: 0
  k_r2: 0.00114702  # [1/m]
  sigma_phi: 0.000149381
  range_bias0: -0.00102653  # [m] the EKF expects z = h(x) + bias
  range_bias_slope: 0.00303583  # [m/m]
  range_bias_quadratic: -0.0017795  # [1/m]
  bearing_bias: 3.21264e-05  # [rad]
sensing:  # detection envelope at rate 0.9 of the 0.2 m tags
  tag_size: 0.2
  range_min: 0
  range_max: 5.5
  fov: 1.1168
  max_viewing_angle: 1.396
observation_fit:
  detections_used: 3193  # inside the envelope, outliers removed
  outliers: 0
  sigma_r0: {value: 8.14255e-09, stddev: 3.93626e-05, lower: 0, upper: 0.000129532}  # hand-set: 0.02
  k_r: {value: 0, stddev: 9.26305e-05, lower: 0, upper: 0.000304803}  # hand-set: 0.02
  k_r2: {value: 0.00114702, stddev: 3.79983e-05, lower: 0.00102199, upper: 0.00127206}  # [1/m] hand-set: 0
  sigma_phi: {value: 0.000149381, stddev: 1.86931e-06, lower: 0.00014323, upper: 0.000155532}  # hand-set: 0.0175
  # Biases Q cannot represent: range error = bias0 + bias_slope r + bias_quadratic r^2.
  range_bias0: {value: -0.00102653, stddev: 5.56671e-05, lower: -0.0012097, upper: -0.000843356, significant: true}  # [m]
  range_bias_slope: {value: 0.00303583, stddev: 0.000130999, lower: 0.00260477, upper: 0.00346688, significant: true}  # [m/m]
  range_bias_quadratic: {value: -0.0017795, stddev: 5.37377e-05, lower: -0.00195633, upper: -0.00160268, significant: true}  # [1/m]
  bearing_bias: {value: 3.21264e-05, stddev: 2.6436e-06, lower: 2.34276e-05, upper: 4.08253e-05, significant: true}  # [rad]
  # The r^2 terms of the range model, each by likelihood ratio against the linear form
  # (in the model above when significant):
  quadratic_terms:
    - {quantity: range_bias, term: "r^2", coefficient: {value: -0.00383725, stddev: 8.95826e-05, lower: -0.00413202, upper: -0.00354247}, lr_statistic: 1449.7, significant: true}
    - {quantity: range_sigma, term: "r^2", coefficient: {value: 0.00132947, stddev: 4.40425e-05, lower: 0.00118455, upper: 0.0014744}, lr_statistic: 3301.65, significant: true}
  # Extra sigma terms, by likelihood ratio against the fitted form (reported, not modelled):
  effects:
    - {quantity: range, term: "r*(sec(psi)-1)", coefficient: {value: -0.00014138, stddev: 1.83605e-05, lower: -0.000201796, upper: -8.09646e-05}, lr_statistic: 109.603, significant: true}
    - {quantity: bearing, term: "r", coefficient: {value: 1.24821e-05, stddev: 1.58293e-06, lower: 7.27342e-06, upper: 1.76908e-05}, lr_statistic: 66.8418, significant: true}
    - {quantity: bearing, term: "sec(psi)-1", coefficient: {value: -1.56244e-05, stddev: 3.12211e-06, lower: -2.58978e-05, upper: -5.35096e-06}, lr_statistic: 27.8305, significant: true}
  # Frames of one tag from the same true geometry (observation stops of several frames):
  # the correlation of their normalised errors is the part of Q's variance the frames share
  # (a function of the geometry, not drawn afresh per frame; the EKF takes frames as independent).
  repeats:
    pairs: 1532
    range_correlation: {value: 0.89039, stddev: 0.00529905, lower: 0.871589, upper: 0.906576}
    bearing_correlation: {value: 0.886271, stddev: 0.0054862, lower: 0.866813, upper: 0.903034}
    frame_sigma_r0: {value: 1.87537e-09, stddev: 1.79705e-05, lower: 0, upper: 5.91343e-05}  # the per-frame part alone
    frame_k_r: {value: 0, stddev: 4.24919e-05, lower: 0, upper: 0.000139821}
    frame_k_r2: {value: 0.000367091, stddev: 1.75881e-05, lower: 0.000309217, upper: 0.000424965}  # [1/m]
    frame_sigma_phi: {value: 4.92975e-05, stddev: 8.90596e-07, lower: 4.6367e-05, upper: 5.2228e-05}
  # Consecutive detections of one tag: their error correlation by the robot's displacement
  # relative to the tag between them [lo, hi) m (0 when < 20 pairs):
  correlation_by_displacement:  # [lo, hi, pairs, range, bearing]
    - [0, 0.005, 1551, 0.87394, 0.876109]
    - [0.005, 0.05, 15, 0, 0]
    - [0.05, 0.15, 9, 0, 0]
    - [0.15, 0.3, 31, 0.800648, 0.383308]
    - [0.3, 0.6, 27, 0.71787, 0.267355]
    - [0.6, 1.2, 10, 0, 0]
  envelopes:  # hand-set (derived from belief.yaml's camera): range_min 0.175, range_max 3.5, fov 1.09479, max_viewing_angle 1.0472
    - tag_size: 0.2
      range_min: 0  # censored: no closer data
      range_max: 5.5
      fov: 1.1168
      max_viewing_angle: 1.396  # censored
      samples: 12062
      inside: 3275
      rate_inside: {value: 0.974962, stddev: 0.00273017, lower: 0.965978, upper: 0.983946}
      rate_outside: {value: 0.123592, stddev: 0.00351097, lower: 0.112039, upper: 0.135145}
  undetermined:  # tag sizes whose envelope the data cannot place (left out of the fit)
  # [tag_size, range_lo, range_hi, viewing_lo, viewing_hi, candidates, detections,
  #  range_error_mean, range_error_std, bearing_error_mean, bearing_error_std],
  # over the candidates inside the field of view beyond range_min:
  cells:
    - [0.2, 0, 0.5, 0, 0.261799, 22, 22, -0.000109688, 8.77785e-05, 7.61768e-05, 0.000129948]
    - [0.2, 0, 0.5, 0.261799, 0.523599, 18, 18, -4.22195e-05, 5.24562e-05, -3.13185e-05, 0.000102647]
    - [0.2, 0, 0.5, 0.523599, 0.785398, 14, 14, -1.69704e-05, 3.09726e-05, -8.77731e-05, 0.000102116]
    - [0.2, 0, 0.5, 0.785398, 1.0472, 2, 2, 1.81707e-05, 4.322e-05, -5.19846e-05, 1.86821e-05]
    - [0.2, 0.5, 1, 0, 0.261799, 52, 52, -0.000233676, 0.000468369, 4.30423e-06, 0.000134337]
    - [0.2, 0.5, 1, 0.261799, 0.523599, 78, 78, -3.91779e-05, 0.000403592, 1.9084e-05, 0.000127467]
    - [0.2, 0.5, 1, 0.523599, 0.785398, 74, 74, -3.12891e-05, 0.00017942, 2.69037e-05, 0.000102134]
    - [0.2, 0.5, 1, 0.785398, 1.0472, 78, 78, -2.30735e-05, 0.000262298, -4.15596e-05, 0.000113003]
    - [0.2, 0.5, 1, 1.0472, 1.309, 44, 44, 3.87205e-06, 0.000319532, -5.22356e-05, 0.000105785]
    - [0.2, 0.5, 1, 1.309, 1.5708, 12, 12, -0.000165207, 0.000442014, 6.23097e-06, 0.000105398]
    - [0.2, 1, 1.5, 0, 0.261799, 64, 64, -0.000229898, 0.00163779, 2.18237e-05, 0.000153752]
    - [0.2, 1, 1.5, 0.261799, 0.523599, 90, 90, -9.92582e-05, 0.00088746, 1.56299e-05, 0.000168345]
    - [0.2, 1, 1.5, 0.523599, 0.785398, 102, 102, 6.16947e-05, 0.000384595, 5.10789e-05, 0.000129332]
    - [0.2, 1, 1.5, 0.785398, 1.0472, 92, 92, 2.54381e-05, 0.00058579, 3.36759e-05, 0.000128596]
    - [0.2, 1, 1.5, 1.0472, 1.309, 73, 72, 9.17485e-05, 0.000638544, -1.14762e-05, 0.00011935]
    - [0.2, 1, 1.5, 1.309, 1.5708, 25, 22, -0.000265537, 0.000726444, -8.66029e-06, 0.000133537]
    - [0.2, 1.5, 2, 0, 0.261799, 110, 107, -0.00140261, 0.00343257, 3.38877e-05, 0.000153316]
    - [0.2, 1.5, 2, 0.261799, 0.523599, 86, 86, -0.000618822, 0.00203717, 3.22108e-05, 0.000120503]
    - [0.2, 1.5, 2, 0.523599, 0.785398, 100, 100, 5.52571e-06, 0.000837376, 2.11681e-05, 0.000113878]
    - [0.2, 1.5, 2, 0.785398, 1.0472, 89, 89, 0.000391964, 0.000842024, 7.25182e-05, 0.000153422]
    - [0.2, 1.5, 2, 1.0472, 1.309, 111, 109, 0.000131086, 0.00133761, 6.51265e-06, 0.00013724]
    - [0.2, 1.5, 2, 1.309, 1.5708, 22, 14, 0.000870347, 0.001817, 3.26835e-05, 0.000128277]
    - [0.2, 2, 2.5, 0, 0.261799, 110, 108, -0.00332006, 0.00583456, 2.50776e-05, 0.000150048]
    - [0.2, 2, 2.5, 0.261799, 0.523599, 89, 89, 0.000221769, 0.00405495, 4.87918e-05, 0.000144726]
    - [0.2, 2, 2.5, 0.523599, 0.785398, 95, 95, -0.00042245, 0.00207346, 3.68779e-05, 0.000118835]
    - [0.2, 2, 2.5, 0.785398, 1.0472, 103, 102, 0.000233213, 0.00138477, 3.71387e-05, 0.00013536]
    - [0.2, 2, 2.5, 1.0472, 1.309, 90, 88, 0.000634063, 0.00214167, 1.45356e-05, 0.000134009]
    - [0.2, 2, 2.5, 1.309, 1.5708, 30, 0, 0, 0, 0, 0]
    - [0.2, 2.5, 3, 0, 0.261799, 121, 117, -0.00413009, 0.0127308, -2.52735e-06, 0.000189506]
    - [0.2, 2.5, 3, 0.261799, 0.523599, 123, 115, -0.00156463, 0.00626586, 2.33856e-05, 0.000130942]
    - [0.2, 2.5, 3, 0.523599, 0.785398, 103, 97, -0.00103943, 0.00268427, 3.17565e-05, 0.000126026]
    - [0.2, 2.5, 3, 0.785398, 1.0472, 108, 107, -0.000843823, 0.00220365, 3.72729e-05, 0.000119544]
    - [0.2, 2.5, 3, 1.0472, 1.309, 111, 93, 5.48944e-05, 0.00297812, 3.67817e-05, 0.000115357]
    - [0.2, 2.5, 3, 1.309, 1.5708, 47, 0, 0, 0, 0, 0]
    - [0.2, 3, 3.5, 0, 0.261799, 78, 78, -0.0160221, 0.0164561, 1.6471e-05, 0.000182344]
    - [0.2, 3, 3.5, 0.261799, 0.523599, 100, 94, -0.00282833, 0.0192389, 2.55273e-05, 0.000175939]
    - [0.2, 3, 3.5, 0.523599, 0.785398, 101, 98, -0.0051208, 0.00579487, 7.96676e-05, 0.000135412]
    - [0.2, 3, 3.5, 0.785398, 1.0472, 95, 94, -0.00482014, 0.00572342, 5.31764e-05, 0.000120867]
    - [0.2, 3, 3.5, 1.0472, 1.309, 89, 70, -0.00328979, 0.00695735, 1.43184e-05, 0.000151644]
    - [0.2, 3, 3.5, 1.309, 1.5708, 27, 0, 0, 0, 0, 0]
    - [0.2, 3.5, 4, 0, 0.261799, 103, 99, -0.0244231, 0.0290152, 1.39305e-05, 0.000237838]
    - [0.2, 3.5, 4, 0.261799, 0.523599, 90, 86, -0.015499, 0.0191503, 3.59375e-05, 0.000187729]
    - [0.2, 3.5, 4, 0.523599, 0.785398, 106, 100, -0.0168302, 0.0114175, 6.43599e-05, 0.00013831]
    - [0.2, 3.5, 4, 0.785398, 1.0472, 108, 104, -0.013632, 0.00769882, 4.26287e-05, 0.000115866]
    - [0.2, 3.5, 4, 1.0472, 1.309, 104, 35, -0.0061986, 0.00861197, 1.58285e-05, 0.000119848]
    - [0.2, 3.5, 4, 1.309, 1.5708, 57, 0, 0, 0, 0, 0]
    - [0.2, 4, 4.5, 0, 0.261799, 90, 83, -0.0490609, 0.0259347, 6.44261e-05, 0.000110283]
    - [0.2, 4, 4.5, 0.261799, 0.523599, 102, 100, -0.028646, 0.0248072, 7.32409e-05, 0.000217825]
    - [0.2, 4, 4.5, 0.523599, 0.785398, 52, 48, -0.0283831, 0.01733, 0.000107144, 0.000126178]
    - [0.2, 4, 4.5, 0.785398, 1.0472, 121, 103, -0.0235665, 0.0148412, 5.47505e-05, 0.000149416]
    - [0.2, 4, 4.5, 1.0472, 1.309, 113, 14, -0.0127646, 0.0103749, 2.47106e-06, 0.000111681]
    - [0.2, 4, 4.5, 1.309, 1.5708, 38, 0, 0, 0, 0, 0]
    - [0.2, 4.5, 5, 0, 0.261799, 70, 66, -0.0651379, 0.0347559, 4.99488e-05, 0.000127242]
    - [0.2, 4.5, 5, 0.261799, 0.523599, 57, 52, -0.0451375, 0.0329543, -6.28471e-07, 0.000188124]
    - [0.2, 4.5, 5, 0.523599, 0.785398, 82, 73, -0.0483241, 0.0196762, 3.39697e-05, 0.000169474]
    - [0.2, 4.5, 5, 0.785398, 1.0472, 109, 70, -0.0396927, 0.0200867, 5.77594e-05, 0.000131626]
    - [0.2, 4.5, 5, 1.0472, 1.309, 111, 3, -0.0341084, 0.00791965, -4.95564e-05, 0.000220449]
    - [0.2, 4.5, 5, 1.309, 1.5708, 60, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 0, 0.261799, 61, 54, -0.0924393, 0.0413224, 4.65427e-05, 0.000183043]
    - [0.2, 5, 5.5, 0.261799, 0.523599, 80, 69, -0.0611728, 0.0424213, 6.98995e-05, 0.000168462]
    - [0.2, 5, 5.5, 0.523599, 0.785398, 86, 62, -0.0649848, 0.0273828, 4.57817e-05, 0.000160622]
    - [0.2, 5, 5.5, 0.785398, 1.0472, 105, 22, -0.0651604, 0.0246362, 1.49294e-05, 0.000106739]
    - [0.2, 5, 5.5, 1.0472, 1.309, 123, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 1.309, 1.5708, 51, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 0, 0.261799, 84, 59, -0.113972, 0.0445784, 8.68397e-05, 0.000167104]
    - [0.2, 5.5, 6, 0.261799, 0.523599, 55, 39, -0.087872, 0.0471915, -1.50492e-05, 0.000169806]
    - [0.2, 5.5, 6, 0.523599, 0.785398, 52, 28, -0.0837923, 0.0401271, 1.13452e-05, 0.000152896]
    - [0.2, 5.5, 6, 0.785398, 1.0472, 89, 7, -0.0689595, 0.0215261, -2.38514e-05, 0.000115734]
    - [0.2, 5.5, 6, 1.0472, 1.309, 130, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 1.309, 1.5708, 41, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 0, 0.261799, 51, 24, -0.108465, 0.0657668, 4.39429e-05, 0.000131983]
    - [0.2, 6, 6.5, 0.261799, 0.523599, 50, 12, -0.102633, 0.0710394, 0.000100533, 0.000137901]
    - [0.2, 6, 6.5, 0.523599, 0.785398, 79, 7, -0.133555, 0.0342705, 0.000109826, 0.000272679]
    - [0.2, 6, 6.5, 0.785398, 1.0472, 100, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.0472, 1.309, 134, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.309, 1.5708, 43, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 0, 0.261799, 45, 9, -0.164327, 0.0608948, 2.59711e-05, 0.000168611]
    - [0.2, 6.5, 7, 0.261799, 0.523599, 39, 5, -0.121406, 0.0256854, 6.6385e-05, 0.000124259]
    - [0.2, 6.5, 7, 0.523599, 0.785398, 69, 1, -0.0700367, 0, -7.53907e-05, 0]
    - [0.2, 6.5, 7, 0.785398, 1.0472, 60, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.0472, 1.309, 116, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.309, 1.5708, 34, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0, 0.261799, 42, 2, -0.192901, 0.0597597, 0.000262559, 1.94998e-05]
    - [0.2, 7, 7.5, 0.261799, 0.523599, 44, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0.523599, 0.785398, 56, 1, -0.126688, 0, 6.56109e-05, 0]
    - [0.2, 7, 7.5, 0.785398, 1.0472, 52, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.0472, 1.309, 133, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.309, 1.5708, 39, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0, 0.261799, 47, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.261799, 0.523599, 46, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.523599, 0.785398, 48, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.785398, 1.0472, 63, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.0472, 1.309, 92, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.309, 1.5708, 65, 0, 0, 0, 0, 0]
