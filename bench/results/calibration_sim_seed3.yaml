# Calibration of the planner's models, written by mptp_calibrate (issue 12
# item 4). config/belief.yaml includes a file like this one with its key
# `calibration`: motion, observation and sensing below then replace its
# hand-set values. The *_fit sections hold the intervals (99.9 %), the
# errors the models cannot represent, and the hand-set values beside.
# Regenerate with the command under provenance; do not edit the values.
provenance:
  tool: mptp_calibrate
  command: "/work/main/devel/lib/mptp/mptp_calibrate --simulate --seed 3 --out /work/main/bench/out/calibration_sim_seed3.yaml --save-recording /work/main/bench/out/calibration_sim_seed3"
  input: "simulator in process: routine (execution::CalibrationDriver) with 4610 camera frames while moving, then 4000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 3"
  date: "2026-12-22T00:33:19Z"
  duration: 4609.53  # [s] recorded
  runs: 1  # power-ups of the base, each with its own heading-rate bias
  segments: 400
  frames: 8610
  candidates: 6814  # (frame, tag) pairs that could have been seen
  detections: 2256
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
  sigma_r0: 7.28092e-09
  k_r: 0
  k_r2: 0.00112737  # [1/m]
  sigma_phi: 0.000145865
  range_bias0: -0.00249973  # [m] the EKF expects z = h(x) + bias
  range_bias_slope: 0.00531039  # [m/m]
  range_bias_quadratic: -0.00241978  # [1/m]
  bearing_bias: 3.31375e-05  # [rad]
sensing:  # detection envelope at rate 0.9 of the 0.2 m tags
  tag_size: 0.2
  range_min: 0.5
  range_max: 5
  fov: 0.9772
  max_viewing_angle: 1.2215
observation_fit:
  detections_used: 1261  # inside the envelope, outliers removed
  outliers: 0
  sigma_r0: {value: 7.28092e-09, stddev: 0.000144038, lower: 0, upper: 0.000473967}  # hand-set: 0.02
  k_r: {value: 0, stddev: 0.000247649, lower: 0, upper: 0.000814895}  # hand-set: 0.02
  k_r2: {value: 0.00112737, stddev: 8.35856e-05, lower: 0.000852324, upper: 0.00140241}  # [1/m] hand-set: 0
  sigma_phi: {value: 0.000145865, stddev: 2.90455e-06, lower: 0.000136308, upper: 0.000155423}  # hand-set: 0.0175
  # Biases Q cannot represent: range error = bias0 + bias_slope r + bias_quadratic r^2.
  range_bias0: {value: -0.00249973, stddev: 0.0002037, lower: -0.00317001, upper: -0.00182945, significant: true}  # [m]
  range_bias_slope: {value: 0.00531039, stddev: 0.000350228, lower: 0.00415796, upper: 0.00646283, significant: true}  # [m/m]
  range_bias_quadratic: {value: -0.00241978, stddev: 0.000118208, lower: -0.00280875, upper: -0.00203082, significant: true}  # [1/m]
  bearing_bias: {value: 3.31375e-05, stddev: 4.10766e-06, lower: 1.96211e-05, upper: 4.66539e-05, significant: true}  # [rad]
  # The r^2 terms of the range model, each by likelihood ratio against the linear form
  # (in the model above when significant):
  quadratic_terms:
    - {quantity: range_bias, term: "r^2", coefficient: {value: -0.00460477, stddev: 0.000172848, lower: -0.00517353, upper: -0.00403601}, lr_statistic: 563.031, significant: true}
    - {quantity: range_sigma, term: "r^2", coefficient: {value: 0.00130127, stddev: 9.64794e-05, lower: 0.000983802, upper: 0.00161874}, lr_statistic: 1217.64, significant: true}
  # Extra sigma terms, by likelihood ratio against the fitted form (reported, not modelled):
  effects:
    - {quantity: range, term: "r*(sec(psi)-1)", coefficient: {value: -0.000394098, stddev: 4.73779e-05, lower: -0.000549996, upper: -0.0002382}, lr_statistic: 113.112, significant: true}
    - {quantity: bearing, term: "r", coefficient: {value: 7.02475e-06, stddev: 2.70131e-06, lower: -1.86398e-06, upper: 1.59135e-05}, lr_statistic: 6.64825, significant: false}
    - {quantity: bearing, term: "sec(psi)-1", coefficient: {value: -2.45846e-05, stddev: 7.09634e-06, lower: -4.79353e-05, upper: -1.2339e-06}, lr_statistic: 10.1026, significant: false}
  envelopes:  # hand-set (derived from belief.yaml's camera): range_min 0.175, range_max 3.5, fov 1.09479, max_viewing_angle 1.0472
    - tag_size: 0.2
      range_min: 0.5  # censored: no closer data
      range_max: 5
      fov: 0.9772
      max_viewing_angle: 1.2215  # censored
      samples: 6814
      inside: 1283
      rate_inside: {value: 0.982853, stddev: 0.00362434, lower: 0.970927, upper: 0.994779}
      rate_outside: {value: 0.179895, stddev: 0.00516467, lower: 0.162901, upper: 0.19689}
  undetermined:  # tag sizes whose envelope the data cannot place (left out of the fit)
  # [tag_size, range_lo, range_hi, viewing_lo, viewing_hi, candidates, detections,
  #  range_error_mean, range_error_std, bearing_error_mean, bearing_error_std],
  # over the candidates inside the field of view beyond range_min:
  cells:
    - [0.2, 0.5, 1, 0, 0.261799, 25, 25, -0.000270095, 0.00044436, 5.68703e-06, 0.000146697]
    - [0.2, 0.5, 1, 0.261799, 0.523599, 31, 31, -6.76691e-05, 0.000421014, -1.03369e-06, 0.000137952]
    - [0.2, 0.5, 1, 0.523599, 0.785398, 33, 33, 2.91366e-05, 0.000167255, 3.63835e-05, 0.000106979]
    - [0.2, 0.5, 1, 0.785398, 1.0472, 28, 28, -2.32089e-05, 0.000304019, -4.1132e-05, 0.000114978]
    - [0.2, 0.5, 1, 1.0472, 1.309, 20, 20, 1.79463e-05, 0.000290746, -4.262e-05, 0.000114049]
    - [0.2, 0.5, 1, 1.309, 1.5708, 5, 5, -1.27502e-05, 0.000275349, 1.4206e-05, 0.000109414]
    - [0.2, 1, 1.5, 0, 0.261799, 31, 31, -0.000202514, 0.00203736, 3.41447e-05, 0.000152233]
    - [0.2, 1, 1.5, 0.261799, 0.523599, 40, 40, -0.000213835, 0.00074249, 1.17002e-05, 0.00018573]
    - [0.2, 1, 1.5, 0.523599, 0.785398, 42, 42, 6.59966e-05, 0.000385415, 5.92362e-05, 0.000128503]
    - [0.2, 1, 1.5, 0.785398, 1.0472, 41, 41, 7.76139e-05, 0.000549402, 1.25868e-05, 0.000107355]
    - [0.2, 1, 1.5, 1.0472, 1.309, 31, 30, 6.95926e-05, 0.000576357, -1.38431e-05, 0.000133223]
    - [0.2, 1, 1.5, 1.309, 1.5708, 11, 9, -0.000386222, 0.000777125, -3.51825e-05, 0.000150704]
    - [0.2, 1.5, 2, 0, 0.261799, 49, 49, -0.00153089, 0.00339619, 2.79797e-05, 0.00015848]
    - [0.2, 1.5, 2, 0.261799, 0.523599, 38, 38, -0.000483357, 0.00177231, 2.74531e-05, 0.000131583]
    - [0.2, 1.5, 2, 0.523599, 0.785398, 50, 50, -0.000159606, 0.000829008, 3.08188e-05, 0.000118725]
    - [0.2, 1.5, 2, 0.785398, 1.0472, 42, 42, 0.000429711, 0.000687912, 6.25399e-05, 0.000153468]
    - [0.2, 1.5, 2, 1.0472, 1.309, 53, 51, 0.000281402, 0.00146355, 3.76098e-06, 0.000151685]
    - [0.2, 1.5, 2, 1.309, 1.5708, 11, 7, 0.00105143, 0.00195797, 1.82721e-05, 0.000134046]
    - [0.2, 2, 2.5, 0, 0.261799, 52, 52, -0.00317981, 0.00608629, 3.43638e-05, 0.000152446]
    - [0.2, 2, 2.5, 0.261799, 0.523599, 43, 43, 0.000120394, 0.00425464, 4.63063e-05, 0.00014185]
    - [0.2, 2, 2.5, 0.523599, 0.785398, 45, 45, -0.000524062, 0.0018013, 3.5323e-05, 0.000131764]
    - [0.2, 2, 2.5, 0.785398, 1.0472, 48, 48, 0.000270733, 0.00141146, 3.99433e-05, 0.000150385]
    - [0.2, 2, 2.5, 1.0472, 1.309, 36, 35, 0.000856091, 0.00273944, 2.61476e-05, 0.000152486]
    - [0.2, 2, 2.5, 1.309, 1.5708, 11, 0, 0, 0, 0, 0]
    - [0.2, 2.5, 3, 0, 0.261799, 55, 54, -0.003257, 0.0117543, 1.41054e-06, 0.000153033]
    - [0.2, 2.5, 3, 0.261799, 0.523599, 49, 47, -0.00098783, 0.00693286, 2.718e-05, 0.000140265]
    - [0.2, 2.5, 3, 0.523599, 0.785398, 49, 47, -0.00046487, 0.00282625, 3.57187e-05, 0.000132243]
    - [0.2, 2.5, 3, 0.785398, 1.0472, 47, 46, -0.00093554, 0.0019342, 3.83459e-05, 0.000117331]
    - [0.2, 2.5, 3, 1.0472, 1.309, 52, 42, -1.1217e-05, 0.0034348, 1.39091e-05, 0.000114349]
    - [0.2, 2.5, 3, 1.309, 1.5708, 27, 0, 0, 0, 0, 0]
    - [0.2, 3, 3.5, 0, 0.261799, 31, 31, -0.01705, 0.0188574, 4.05911e-05, 0.000157142]
    - [0.2, 3, 3.5, 0.261799, 0.523599, 43, 43, -0.00427962, 0.0190099, 1.11996e-05, 0.000202594]
    - [0.2, 3, 3.5, 0.523599, 0.785398, 40, 39, -0.00453939, 0.00537305, 8.36166e-05, 0.000142671]
    - [0.2, 3, 3.5, 0.785398, 1.0472, 44, 43, -0.00550688, 0.00510211, 5.04382e-05, 0.000117377]
    - [0.2, 3, 3.5, 1.0472, 1.309, 39, 29, -0.00345141, 0.00780748, 1.41202e-05, 0.000149498]
    - [0.2, 3, 3.5, 1.309, 1.5708, 15, 0, 0, 0, 0, 0]
    - [0.2, 3.5, 4, 0, 0.261799, 48, 46, -0.0300129, 0.0227653, 3.95448e-05, 0.000160954]
    - [0.2, 3.5, 4, 0.261799, 0.523599, 36, 34, -0.0142145, 0.0239108, 6.67402e-05, 0.000186768]
    - [0.2, 3.5, 4, 0.523599, 0.785398, 47, 45, -0.0178839, 0.0110881, 7.24269e-05, 0.000149687]
    - [0.2, 3.5, 4, 0.785398, 1.0472, 58, 54, -0.0138745, 0.0068145, 3.6626e-05, 0.000112446]
    - [0.2, 3.5, 4, 1.0472, 1.309, 48, 16, -0.00671059, 0.00949074, 2.65149e-06, 0.000138659]
    - [0.2, 3.5, 4, 1.309, 1.5708, 22, 0, 0, 0, 0, 0]
    - [0.2, 4, 4.5, 0, 0.261799, 45, 42, -0.050609, 0.027928, 5.72486e-05, 0.000118044]
    - [0.2, 4, 4.5, 0.261799, 0.523599, 43, 41, -0.0309531, 0.0222002, 4.072e-05, 0.000199339]
    - [0.2, 4, 4.5, 0.523599, 0.785398, 24, 22, -0.0290562, 0.0152309, 9.11105e-05, 0.000134083]
    - [0.2, 4, 4.5, 0.785398, 1.0472, 62, 52, -0.0225864, 0.0129325, 4.20172e-05, 0.000152282]
    - [0.2, 4, 4.5, 1.0472, 1.309, 53, 5, -0.0183068, 0.00783565, 1.02395e-05, 5.81956e-05]
    - [0.2, 4, 4.5, 1.309, 1.5708, 22, 0, 0, 0, 0, 0]
    - [0.2, 4.5, 5, 0, 0.261799, 39, 37, -0.0696682, 0.0348383, 4.98342e-05, 0.000132728]
    - [0.2, 4.5, 5, 0.261799, 0.523599, 25, 22, -0.0515536, 0.0220031, 4.74229e-05, 0.000125157]
    - [0.2, 4.5, 5, 0.523599, 0.785398, 40, 33, -0.0388898, 0.0589083, 4.71293e-05, 0.000137198]
    - [0.2, 4.5, 5, 0.785398, 1.0472, 51, 26, -0.0417435, 0.0195406, 4.90131e-05, 0.000116417]
    - [0.2, 4.5, 5, 1.0472, 1.309, 60, 2, -0.0379115, 0.0173391, -0.000141397, 0.000209975]
    - [0.2, 4.5, 5, 1.309, 1.5708, 35, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 0, 0.261799, 33, 26, -0.101756, 0.0411087, 5.58731e-05, 0.000183816]
    - [0.2, 5, 5.5, 0.261799, 0.523599, 38, 31, -0.0628316, 0.0636659, 0.000100225, 0.000214385]
    - [0.2, 5, 5.5, 0.523599, 0.785398, 44, 30, -0.0706011, 0.0286116, 3.83838e-05, 0.000174135]
    - [0.2, 5, 5.5, 0.785398, 1.0472, 54, 5, -0.0627323, 0.0242339, 8.62439e-05, 7.14877e-05]
    - [0.2, 5, 5.5, 1.0472, 1.309, 60, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 1.309, 1.5708, 27, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 0, 0.261799, 44, 30, -0.116811, 0.0483173, 0.000103915, 0.000136717]
    - [0.2, 5.5, 6, 0.261799, 0.523599, 26, 17, -0.0897351, 0.0484848, 4.19779e-06, 0.000169798]
    - [0.2, 5.5, 6, 0.523599, 0.785398, 25, 11, -0.0823639, 0.0393244, 4.72725e-05, 0.000160362]
    - [0.2, 5.5, 6, 0.785398, 1.0472, 43, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 1.0472, 1.309, 55, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 1.309, 1.5708, 15, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 0, 0.261799, 25, 8, -0.132318, 0.0559579, 9.21979e-05, 0.000143167]
    - [0.2, 6, 6.5, 0.261799, 0.523599, 27, 6, -0.0789278, 0.0641442, 0.000154764, 0.000161582]
    - [0.2, 6, 6.5, 0.523599, 0.785398, 38, 2, -0.121806, 0.0325576, -3.744e-05, 0.000201171]
    - [0.2, 6, 6.5, 0.785398, 1.0472, 48, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.0472, 1.309, 66, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.309, 1.5708, 18, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 0, 0.261799, 26, 6, -0.188643, 0.0480126, 0.000106425, 0.000140813]
    - [0.2, 6.5, 7, 0.261799, 0.523599, 19, 1, -0.131764, 0, 2.99658e-05, 0]
    - [0.2, 6.5, 7, 0.523599, 0.785398, 33, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 0.785398, 1.0472, 28, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.0472, 1.309, 54, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.309, 1.5708, 19, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0, 0.261799, 21, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0.261799, 0.523599, 24, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0.523599, 0.785398, 22, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0.785398, 1.0472, 26, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.0472, 1.309, 56, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.309, 1.5708, 21, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0, 0.261799, 23, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.261799, 0.523599, 25, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.523599, 0.785398, 23, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.785398, 1.0472, 35, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.0472, 1.309, 39, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.309, 1.5708, 27, 0, 0, 0, 0, 0]
