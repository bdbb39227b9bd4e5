# Calibration of the planner's models, written by mptp_calibrate (issue 12
# item 4). config/belief.yaml includes a file like this one with its key
# `calibration`: motion, observation and sensing below then replace its
# hand-set values. The *_fit sections hold the intervals (99.9 %), the
# errors the models cannot represent, and the hand-set values beside.
# Regenerate with the command under provenance; do not edit the values.
provenance:
  tool: mptp_calibrate
  command: "devel/lib/mptp/mptp_calibrate --recording bench/out/calibration_sim_seed4 --out bench/out/calibration_sim_seed4.yaml"
  input: "recording bench/out/calibration_sim_seed4 (simulator in process: routine (execution::CalibrationDriver) with 4363 camera frames while moving, then 8000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 4)"
  date: "2026-12-22T01:23:08Z"
  duration: 4363.04  # [s] recorded
  runs: 1  # power-ups of the base, each with its own heading-rate bias
  segments: 400
  frames: 12363
  candidates: 12222  # (frame, tag) pairs that could have been seen
  detections: 4304
  unmatched_detections: 0
  detections_outside_candidates: 0  # left out
motion:
  alpha1: 1.87431e-07
  alpha2: 2.93645e-07
  alpha3: 5.47414e-08
  alpha4: 1.99028e-09
  heading_bias_stddev: 0.000282687  # [rad/s] across the 1 run(s)
motion_fit:
  segments: 400
  turns_on_spot: 84
  alpha1: {value: 1.87431e-07, stddev: 1.79271e-08, lower: 1.28441e-07, upper: 2.4642e-07}  # hand-set: 0.0001
  alpha2: {value: 2.93645e-07, stddev: 2.75235e-08, lower: 2.03078e-07, upper: 3.84212e-07}  # hand-set: 0.0001
  alpha3: {value: 5.47414e-08, stddev: 5.81423e-09, lower: 3.56095e-08, upper: 7.38733e-08}  # hand-set: 0.0025
  alpha4: {value: 1.99028e-09, stddev: 7.5163e-10, lower: 0, upper: 4.46354e-09}  # hand-set: 0.0005
  # Systematic errors W cannot represent (mean relative residuals):
  translation_scale: {value: 7.72627e-06, stddev: 1.48846e-05, lower: -4.12519e-05, upper: 5.67045e-05, significant: false}
  rotation_scale: {value: -1.53866e-05, stddev: 8.98983e-05, lower: -0.000311199, upper: 0.000280426, significant: false}
  heading_drift_rate: {value: -0.000328365, stddev: 3.66649e-06, lower: -0.000340429, upper: -0.0003163, significant: true}  # [rad/s] before the bias is removed
  # The heading-rate bias of each run (odometry minus truth, [rad/s]), fitted with
  # the alphas; its spread across runs is the EKF's prior (one run: |b|, a wide estimate).
  heading_bias_stddev: {value: 0.000282687, stddev: 0.00019989, lower: 8.12144e-05, upper: 0.451104}
  run_heading_bias:
    - {run: 0, segments: 400, bias: {value: -0.000282734, stddev: 5.11826e-06, lower: -0.000299576, upper: -0.000265892, significant: true}}
observation:
  sigma_r0: 8.23492e-09
  k_r: 0
  k_r2: 0.00108287  # [1/m]
  sigma_phi: 0.000143839
  range_bias0: -0.00244094  # [m] the EKF expects z = h(x) + bias
  range_bias_slope: 0.00518694  # [m/m]
  range_bias_quadratic: -0.00236043  # [1/m]
  bearing_bias: 3.54262e-05  # [rad]
sensing:  # detection envelope at rate 0.9 of the 0.2 m tags
  tag_size: 0.2
  range_min: 0.5
  range_max: 5.5
  fov: 0.9772
  max_viewing_angle: 1.2215
observation_fit:
  detections_used: 2644  # inside the envelope, outliers removed
  outliers: 0
  sigma_r0: {value: 8.23492e-09, stddev: 9.23886e-05, lower: 0, upper: 0.000304016}  # hand-set: 0.02
  k_r: {value: 0, stddev: 0.000158892, lower: 0, upper: 0.000522838}  # hand-set: 0.02
  k_r2: {value: 0.00108287, stddev: 5.16746e-05, lower: 0.000912835, upper: 0.00125291}  # [1/m] hand-set: 0
  sigma_phi: {value: 0.000143839, stddev: 1.97803e-06, lower: 0.000137331, upper: 0.000150348}  # hand-set: 0.0175
  # Biases Q cannot represent: range error = bias0 + bias_slope r + bias_quadratic r^2.
  range_bias0: {value: -0.00244094, stddev: 0.000130657, lower: -0.00287087, upper: -0.00201101, significant: true}  # [m]
  range_bias_slope: {value: 0.00518694, stddev: 0.000224707, lower: 0.00444754, upper: 0.00592635, significant: true}  # [m/m]
  range_bias_quadratic: {value: -0.00236043, stddev: 7.30789e-05, lower: -0.00260089, upper: -0.00211996, significant: true}  # [1/m]
  bearing_bias: {value: 3.54262e-05, stddev: 2.79735e-06, lower: 2.62214e-05, upper: 4.46309e-05, significant: true}  # [rad]
  # The r^2 terms of the range model, each by likelihood ratio against the linear form
  # (in the model above when significant):
  quadratic_terms:
    - {quantity: range_bias, term: "r^2", coefficient: {value: -0.00420985, stddev: 0.000113588, lower: -0.00458361, upper: -0.00383609}, lr_statistic: 1106.25, significant: true}
    - {quantity: range_sigma, term: "r^2", coefficient: {value: 0.00127879, stddev: 6.10238e-05, lower: 0.00107799, upper: 0.00147959}, lr_statistic: 2607.82, significant: true}
  # Extra sigma terms, by likelihood ratio against the fitted form (reported, not modelled):
  effects:
    - {quantity: range, term: "r*(sec(psi)-1)", coefficient: {value: -0.000255793, stddev: 4.07227e-05, lower: -0.000389792, upper: -0.000121793}, lr_statistic: 123.719, significant: true}
    - {quantity: bearing, term: "r", coefficient: {value: 4.82313e-06, stddev: 1.66188e-06, lower: -6.45332e-07, upper: 1.02916e-05}, lr_statistic: 9.22448, significant: false}
    - {quantity: bearing, term: "sec(psi)-1", coefficient: {value: -5.59647e-06, stddev: 5.00385e-06, lower: -2.20618e-05, upper: 1.08688e-05}, lr_statistic: 1.22908, significant: false}
  # Frames of one tag from the same true geometry (observation stops of several frames):
  # the correlation of their normalised errors is the part of Q's variance the frames share
  # (a function of the geometry, not drawn afresh per frame; the EKF takes frames as independent).
  repeats:
    pairs: 1251
    range_correlation: {value: 0.819987, stddev: 0.00927395, lower: 0.78705, upper: 0.848262}
    bearing_correlation: {value: 0.870336, stddev: 0.00686486, lower: 0.845831, upper: 0.891175}
    frame_sigma_r0: {value: 2.57475e-09, stddev: 5.58621e-05, lower: 0, upper: 0.000183818}  # the per-frame part alone
    frame_k_r: {value: 0, stddev: 9.66621e-05, lower: 0, upper: 0.000318069}
    frame_k_r2: {value: 0.000456469, stddev: 3.16696e-05, lower: 0.000352259, upper: 0.000560679}  # [1/m]
    frame_sigma_phi: {value: 5.13816e-05, stddev: 1.02722e-06, lower: 4.80015e-05, upper: 5.47617e-05}
  # Consecutive detections of one tag: their error correlation by the robot's displacement
  # relative to the tag between them [lo, hi) m (0 when < 20 pairs):
  correlation_by_displacement:  # [lo, hi, pairs, range, bearing]
    - [0, 0.005, 1276, 0.816905, 0.859218]
    - [0.005, 0.05, 16, 0, 0]
    - [0.05, 0.15, 7, 0, 0]
    - [0.15, 0.3, 29, 0.485783, 0.142747]
    - [0.3, 0.6, 26, 0.249613, 0.179405]
    - [0.6, 1.2, 3, 0, 0]
  envelopes:  # hand-set (derived from belief.yaml's camera): range_min 0.175, range_max 3.5, fov 1.09479, max_viewing_angle 1.0472
    - tag_size: 0.2
      range_min: 0.5  # censored: no closer data
      range_max: 5.5
      fov: 0.9772
      max_viewing_angle: 1.2215  # censored
      samples: 12222
      inside: 2669
      rate_inside: {value: 0.990633, stddev: 0.00186457, lower: 0.984498, upper: 0.996769}
      rate_outside: {value: 0.173767, stddev: 0.00387673, lower: 0.161011, upper: 0.186524}
  undetermined:  # tag sizes whose envelope the data cannot place (left out of the fit)
  # [tag_size, range_lo, range_hi, viewing_lo, viewing_hi, candidates, detections,
  #  range_error_mean, range_error_std, bearing_error_mean, bearing_error_std],
  # over the candidates inside the field of view beyond range_min:
  cells:
    - [0.2, 0.5, 1, 0, 0.261799, 59, 59, -0.000219285, 0.000527163, -3.91609e-05, 0.000154197]
    - [0.2, 0.5, 1, 0.261799, 0.523599, 38, 38, -9.07654e-05, 0.000152229, 2.61075e-05, 9.69933e-05]
    - [0.2, 0.5, 1, 0.523599, 0.785398, 62, 62, 4.39384e-06, 0.000157754, 2.18297e-05, 0.000137726]
    - [0.2, 0.5, 1, 0.785398, 1.0472, 78, 78, 3.4365e-05, 0.000253875, -1.6623e-05, 0.000127266]
    - [0.2, 0.5, 1, 1.0472, 1.309, 34, 34, -7.47947e-06, 0.000281339, -5.10781e-05, 0.000139093]
    - [0.2, 0.5, 1, 1.309, 1.5708, 8, 8, 0.000499097, 0.000255743, -0.000112861, 0.000181017]
    - [0.2, 1, 1.5, 0, 0.261799, 61, 61, -0.000385697, 0.00125064, 4.94045e-05, 0.00014847]
    - [0.2, 1, 1.5, 0.261799, 0.523599, 69, 69, -0.000296624, 0.000915957, 5.08726e-05, 0.000124603]
    - [0.2, 1, 1.5, 0.523599, 0.785398, 64, 64, -0.000133002, 0.000490481, 5.97105e-05, 0.000130784]
    - [0.2, 1, 1.5, 0.785398, 1.0472, 71, 71, 5.91637e-05, 0.000507005, 7.03184e-06, 0.000111961]
    - [0.2, 1, 1.5, 1.0472, 1.309, 80, 80, -1.22734e-05, 0.000715933, 2.43306e-05, 0.000100135]
    - [0.2, 1, 1.5, 1.309, 1.5708, 8, 8, -0.000870417, 0.000277175, 4.73865e-05, 4.11456e-05]
    - [0.2, 1.5, 2, 0, 0.261799, 81, 81, -0.00167705, 0.00362854, 3.14401e-05, 0.000138217]
    - [0.2, 1.5, 2, 0.261799, 0.523599, 95, 95, -8.15139e-05, 0.00156208, 2.43726e-05, 0.000141807]
    - [0.2, 1.5, 2, 0.523599, 0.785398, 67, 67, 0.000205849, 0.000693176, 2.28839e-05, 0.000144426]
    - [0.2, 1.5, 2, 0.785398, 1.0472, 71, 71, 8.69395e-05, 0.000725283, 6.62337e-05, 0.000146109]
    - [0.2, 1.5, 2, 1.0472, 1.309, 93, 90, 0.000266614, 0.00112048, 4.23769e-05, 0.000152363]
    - [0.2, 1.5, 2, 1.309, 1.5708, 22, 14, -9.44588e-05, 0.00167298, 5.48463e-05, 0.000154412]
    - [0.2, 2, 2.5, 0, 0.261799, 94, 94, -0.00320591, 0.006803, 4.63622e-05, 0.000166317]
    - [0.2, 2, 2.5, 0.261799, 0.523599, 82, 82, -0.00109604, 0.00376738, 3.05403e-05, 0.000138373]
    - [0.2, 2, 2.5, 0.523599, 0.785398, 79, 79, -0.000383152, 0.00187896, 8.85815e-06, 0.000142195]
    - [0.2, 2, 2.5, 0.785398, 1.0472, 97, 96, 0.000297168, 0.00128175, 4.74321e-05, 0.000119632]
    - [0.2, 2, 2.5, 1.0472, 1.309, 95, 91, 0.000301406, 0.00209589, 5.36918e-05, 0.000150106]
    - [0.2, 2, 2.5, 1.309, 1.5708, 42, 5, -1.88974e-05, 0.00154123, 7.82619e-05, 0.000192316]
    - [0.2, 2.5, 3, 0, 0.261799, 51, 51, -0.00530974, 0.0110757, 3.41028e-05, 0.000162649]
    - [0.2, 2.5, 3, 0.261799, 0.523599, 79, 78, -0.00334179, 0.00876958, 5.86821e-05, 0.000138401]
    - [0.2, 2.5, 3, 0.523599, 0.785398, 106, 102, -0.00124032, 0.00318926, 3.20084e-05, 0.00013978]
    - [0.2, 2.5, 3, 0.785398, 1.0472, 82, 82, -0.00128321, 0.00288155, -2.06313e-05, 0.000168787]
    - [0.2, 2.5, 3, 1.0472, 1.309, 101, 74, 0.000627377, 0.0036376, 7.21967e-05, 0.000142183]
    - [0.2, 2.5, 3, 1.309, 1.5708, 39, 0, 0, 0, 0, 0]
    - [0.2, 3, 3.5, 0, 0.261799, 68, 68, -0.0140224, 0.0156876, 5.75638e-05, 0.000127587]
    - [0.2, 3, 3.5, 0.261799, 0.523599, 94, 92, -0.0110207, 0.00927467, 1.45083e-05, 0.000114278]
    - [0.2, 3, 3.5, 0.523599, 0.785398, 95, 93, -0.00656825, 0.00652725, 7.43765e-05, 0.000125866]
    - [0.2, 3, 3.5, 0.785398, 1.0472, 98, 95, -0.00552909, 0.00555101, 4.79714e-05, 0.000133943]
    - [0.2, 3, 3.5, 1.0472, 1.309, 97, 52, -0.00246982, 0.00506689, 7.67251e-05, 0.00013045]
    - [0.2, 3, 3.5, 1.309, 1.5708, 32, 0, 0, 0, 0, 0]
    - [0.2, 3.5, 4, 0, 0.261799, 70, 69, -0.0180893, 0.0224843, 5.84777e-05, 0.000132686]
    - [0.2, 3.5, 4, 0.261799, 0.523599, 72, 71, -0.00789665, 0.0200842, 5.19626e-05, 0.000167751]
    - [0.2, 3.5, 4, 0.523599, 0.785398, 116, 111, -0.0140377, 0.0103164, 6.5507e-05, 0.00012385]
    - [0.2, 3.5, 4, 0.785398, 1.0472, 102, 101, -0.0139145, 0.00934911, 3.71184e-05, 0.000115254]
    - [0.2, 3.5, 4, 1.0472, 1.309, 96, 29, -0.00985808, 0.00502396, 3.98593e-05, 0.000118148]
    - [0.2, 3.5, 4, 1.309, 1.5708, 39, 0, 0, 0, 0, 0]
    - [0.2, 4, 4.5, 0, 0.261799, 89, 88, -0.0423027, 0.0252452, 4.41238e-05, 0.000120177]
    - [0.2, 4, 4.5, 0.261799, 0.523599, 84, 83, -0.0181502, 0.0382903, 2.7451e-05, 0.000182017]
    - [0.2, 4, 4.5, 0.523599, 0.785398, 69, 68, -0.0286576, 0.0180277, 6.90376e-05, 0.000152015]
    - [0.2, 4, 4.5, 0.785398, 1.0472, 105, 88, -0.026638, 0.0144862, 2.80857e-05, 0.000123513]
    - [0.2, 4, 4.5, 1.0472, 1.309, 74, 7, -0.0360434, 0.0115998, 3.63515e-05, 0.000131836]
    - [0.2, 4, 4.5, 1.309, 1.5708, 51, 0, 0, 0, 0, 0]
    - [0.2, 4.5, 5, 0, 0.261799, 42, 42, -0.0739322, 0.0330202, 4.91706e-05, 0.000153736]
    - [0.2, 4.5, 5, 0.261799, 0.523599, 70, 68, -0.0393491, 0.0387391, 5.82725e-05, 0.000189798]
    - [0.2, 4.5, 5, 0.523599, 0.785398, 86, 84, -0.048742, 0.0234767, 3.32037e-05, 0.000152362]
    - [0.2, 4.5, 5, 0.785398, 1.0472, 89, 52, -0.0508536, 0.0164873, 4.84333e-05, 0.000159945]
    - [0.2, 4.5, 5, 1.0472, 1.309, 103, 3, -0.0560861, 0.0148653, -0.000119221, 4.72701e-05]
    - [0.2, 4.5, 5, 1.309, 1.5708, 45, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 0, 0.261799, 43, 43, -0.093898, 0.0309654, 7.96039e-05, 0.000143091]
    - [0.2, 5, 5.5, 0.261799, 0.523599, 75, 64, -0.0690086, 0.0418198, 6.91681e-06, 0.000175718]
    - [0.2, 5, 5.5, 0.523599, 0.785398, 68, 58, -0.0609525, 0.0285092, 3.31944e-05, 0.000159861]
    - [0.2, 5, 5.5, 0.785398, 1.0472, 87, 16, -0.0701272, 0.0212853, 4.74163e-05, 9.5002e-05]
    - [0.2, 5, 5.5, 1.0472, 1.309, 90, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 1.309, 1.5708, 65, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 0, 0.261799, 50, 41, -0.114294, 0.053768, 8.46083e-05, 0.000128466]
    - [0.2, 5.5, 6, 0.261799, 0.523599, 58, 44, -0.0955608, 0.0449873, 4.73917e-05, 0.00012197]
    - [0.2, 5.5, 6, 0.523599, 0.785398, 65, 37, -0.0855135, 0.0385366, 2.57639e-05, 0.000116774]
    - [0.2, 5.5, 6, 0.785398, 1.0472, 82, 4, -0.107886, 0.00477932, 0.000147878, 0.00014942]
    - [0.2, 5.5, 6, 1.0472, 1.309, 83, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 1.309, 1.5708, 53, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 0, 0.261799, 46, 19, -0.125019, 0.0651297, 0.00011635, 0.000124081]
    - [0.2, 6, 6.5, 0.261799, 0.523599, 60, 15, -0.118377, 0.0597282, 0.000103699, 9.98989e-05]
    - [0.2, 6, 6.5, 0.523599, 0.785398, 40, 2, -0.0814338, 1.5732e-05, 0.000151282, 5.03797e-06]
    - [0.2, 6, 6.5, 0.785398, 1.0472, 80, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.0472, 1.309, 132, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.309, 1.5708, 62, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 0, 0.261799, 37, 8, -0.162207, 0.0780901, 4.83697e-05, 0.000188837]
    - [0.2, 6.5, 7, 0.261799, 0.523599, 63, 2, -0.121287, 0.0268379, 0.000268372, 2.87331e-05]
    - [0.2, 6.5, 7, 0.523599, 0.785398, 55, 2, -0.11167, 0.00256659, -1.89812e-05, 2.58403e-06]
    - [0.2, 6.5, 7, 0.785398, 1.0472, 57, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.0472, 1.309, 105, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.309, 1.5708, 48, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0, 0.261799, 30, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0.261799, 0.523599, 42, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0.523599, 0.785398, 45, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0.785398, 1.0472, 44, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.0472, 1.309, 72, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.309, 1.5708, 40, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0, 0.261799, 34, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.261799, 0.523599, 49, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.523599, 0.785398, 47, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.785398, 1.0472, 52, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.0472, 1.309, 121, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.309, 1.5708, 54, 0, 0, 0, 0, 0]
