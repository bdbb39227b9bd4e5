# Calibration of the planner's models, written by mptp_calibrate (issue 12
# item 4). config/belief.yaml includes a file like this one with its key
# `calibration`: motion, observation and sensing below then replace its
# hand-set values. The *_fit sections hold the intervals (99.9 %), the
# errors the models cannot represent, and the hand-set values beside.
# Regenerate with the command under provenance; do not edit the values.
provenance:
  tool: mptp_calibrate
  command: "/work/main/devel/lib/mptp/mptp_calibrate --recording /work/main/bench/out/calibration_sim_seed6 --out /work/main/bench/out/calibration_sim_seed6.yaml"
  input: "recording /work/main/bench/out/calibration_sim_seed6 (simulator in process: routine (execution::CalibrationDriver) with 4639 camera frames while moving, then 12000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 6)"
  date: "2026-12-22T05:37:36Z"
  duration: 4639  # [s] recorded
  runs: 1  # power-ups of the base, each with its own heading-rate bias
  segments: 400
  frames: 16639
  candidates: 18501  # (frame, tag) pairs that could have been seen
  detections: 6621
  unmatched_detections: 0
  detections_outside_candidates: 0  # left out
motion:
  alpha1: 1.15232e-07
  alpha2: 2.14992e-07
  alpha3: 5.34984e-08
  alpha4: 3.51468e-09
  heading_bias_stddev: 0.000431975  # [rad/s] across the 1 run(s)
motion_fit:
  segments: 400
  turns_on_spot: 72
  alpha1: {value: 1.15232e-07, stddev: 1.13778e-08, lower: 7.77932e-08, upper: 1.52671e-07}  # hand-set: 0.0001
  alpha2: {value: 2.14992e-07, stddev: 1.94244e-08, lower: 1.51075e-07, upper: 2.78908e-07}  # hand-set: 0.0001
  alpha3: {value: 5.34984e-08, stddev: 6.22613e-09, lower: 3.30111e-08, upper: 7.39856e-08}  # hand-set: 0.0025
  alpha4: {value: 3.51468e-09, stddev: 1.00779e-09, lower: 1.98509e-10, upper: 6.83086e-09}  # hand-set: 0.0005
  # Systematic errors W cannot represent (mean relative residuals):
  translation_scale: {value: -4.43432e-06, stddev: 1.58224e-05, lower: -5.64982e-05, upper: 4.76296e-05, significant: false}
  rotation_scale: {value: 6.57127e-06, stddev: 6.02547e-05, lower: -0.000191698, upper: 0.000204841, significant: false}
  heading_drift_rate: {value: 0.000448727, stddev: 3.35446e-06, lower: 0.000437689, upper: 0.000459765, significant: true}  # [rad/s] before the bias is removed
  # The heading-rate bias of each run (odometry minus truth, [rad/s]), fitted with
  # the alphas; its spread across runs is the EKF's prior (one run: |b|, a wide estimate).
  heading_bias_stddev: {value: 0.000431975, stddev: 0.000305453, lower: 0.000124104, upper: 0.689333}
  run_heading_bias:
    - {run: 0, segments: 400, bias: {value: 0.000431994, stddev: 3.99097e-06, lower: 0.000418861, upper: 0.000445126, significant: true}}
observation:
  sigma_r0: 0.00018684
  k_r: 0
  k_r2: 0.00108982  # [1/m]
  sigma_phi: 0.000400104
  range_bias0: 0.00124193  # [m] the EKF expects z = h(x) + bias
  range_bias_slope: -0.00426036  # [m/m]
  range_bias_quadratic: 0.00407409  # [1/m]
  range_bias_cubic: -0.00114304  # [1/m^2]
  bearing_bias: 3.04091e-05  # [rad]
  # The range bias's viewing-angle term in units of sigma_r(r), at |psi| = k step [rad]
  # (piecewise linear; the EKF adds it where the tag's facing is known):
  range_bias_by_viewing:
    step: 0.05
    values: [-0.596127, -0.882172, -0.302325, -0.396965, -0.0205171, 0.137916, 0.290879, 0.20475, 0.222847, 0.466488, 0.0169423, 0.0377123, 0.0771469, 0.132992, -0.0546213, 0.150168, 0.163077, 0.138195, 0.115146, 0.193987, 0.0632025, 0.0948538, 0.0809302, 0.0673451, 0.0540156, 0.0643797]
  # The parts of the error that frames of one tag share (fraction of Q's variance,
  # correlation exp(-d / length) over the view distance d [m]); the EKF carries them per tag:
  shared:
    range_fast: {fraction: 0.726595, length: 0.0116836}
    range_slow: {fraction: 0.109533, length: 0.310784}
    bearing_fast: {fraction: 0.726086, length: 0.00684355}
    bearing_slow: {fraction: 0.255638, length: 0.0408087}
sensing:  # detection envelope at rate 0.9 of the 0.2 m tags
  tag_size: 0.2
  range_min: 0
  range_max: 5.5
  fov: 1.1168
  max_viewing_angle: 1.396
observation_fit:
  detections_used: 4990  # inside the envelope, outliers removed
  outliers: 0
  sigma_r0: {value: 0.00018684, stddev: 5.31363e-05, lower: 1.19932e-05, upper: 0.000361686}  # hand-set: 0.02
  k_r: {value: 0, stddev: 9.92958e-05, lower: 0, upper: 0.000326735}  # hand-set: 0.02
  k_r2: {value: 0.00108982, stddev: 3.41318e-05, lower: 0.000977505, upper: 0.00120213}  # [1/m] hand-set: 0
  sigma_phi: {value: 0.000400104, stddev: 4.00505e-06, lower: 0.000386925, upper: 0.000413283}  # hand-set: 0.0175
  # Biases Q cannot represent: range error = bias0 + bias_slope r + bias_quadratic r^2
  # + bias_cubic r^3.
  range_bias0: {value: 0.00124193, stddev: 0.000122907, lower: 0.000837506, upper: 0.00164636, significant: true}  # [m]
  range_bias_slope: {value: -0.00426036, stddev: 0.000319067, lower: -0.00531026, upper: -0.00321046, significant: true}  # [m/m]
  range_bias_quadratic: {value: 0.00407409, stddev: 0.000216967, lower: 0.00336015, upper: 0.00478802, significant: true}  # [1/m]
  range_bias_cubic: {value: -0.00114304, stddev: 3.86598e-05, lower: -0.00127025, upper: -0.00101583, significant: true}  # [1/m^2]
  bearing_bias: {value: 3.04091e-05, stddev: 5.66399e-06, lower: 1.17716e-05, upper: 4.90467e-05, significant: true}  # [rad]
  # The r^2 terms of the range model, each by likelihood ratio against the linear form,
  # and the bias's r^3 term against the quadratic bias (in the model above when significant):
  quadratic_terms:
    - {quantity: range_bias, term: "r^2", coefficient: {value: -0.00387527, stddev: 7.73241e-05, lower: -0.00412971, upper: -0.00362084}, lr_statistic: 2034.42, significant: true}
    - {quantity: range_sigma, term: "r^2", coefficient: {value: 0.00148229, stddev: 4.32779e-05, lower: 0.00133988, upper: 0.0016247}, lr_statistic: 4271.53, significant: true}
    - {quantity: range_bias, term: "r^3", coefficient: {value: -0.0012115, stddev: 3.99745e-05, lower: -0.00134304, upper: -0.00107996}, lr_statistic: 842.88, significant: true}
  # The range residual by viewing angle in units of sigma_r (least squares on hat functions
  # of |psi|, alternated with the polynomial; jackknife intervals over the (run, tag) groups);
  # in the model when max |value| / stddev exceeds the Bonferroni-corrected quantile:
  range_bias_by_viewing:
    step: 0.05  # [rad]
    max_z: 10.0267
    threshold: 4.14164
    significant: true
    knots:  # [|psi|, detections (hat weights), value, stddev, lower, upper]
      - [0, 150, -0.596127, 0.138009, -1.05025, -0.142006]
      - [0.05, 284, -0.882172, 0.0879824, -1.17168, -0.592664]
      - [0.1, 275, -0.302325, 0.187915, -0.920665, 0.316016]
      - [0.15, 286, -0.396965, 0.125243, -0.809081, 0.0151522]
      - [0.2, 288, -0.0205171, 0.116451, -0.403701, 0.362667]
      - [0.25, 262, 0.137916, 0.104489, -0.205906, 0.481738]
      - [0.3, 252, 0.290879, 0.176773, -0.290797, 0.872555]
      - [0.35, 270, 0.20475, 0.103841, -0.136942, 0.546443]
      - [0.4, 234, 0.222847, 0.148284, -0.265085, 0.710779]
      - [0.45, 231, 0.466488, 0.160358, -0.0611746, 0.994151]
      - [0.5, 203, 0.0169423, 0.138334, -0.43825, 0.472134]
      - [0.55, 233, 0.0377123, 0.0827048, -0.23443, 0.309855]
      - [0.6, 185, 0.0771469, 0.0755967, -0.171606, 0.3259]
      - [0.65, 210, 0.132992, 0.07918, -0.127552, 0.393535]
      - [0.7, 197, -0.0546213, 0.105817, -0.402815, 0.293572]
      - [0.75, 213, 0.150168, 0.0326872, 0.0426094, 0.257726]
      - [0.8, 190, 0.163077, 0.0376808, 0.0390872, 0.287066]
      - [0.85, 185, 0.138195, 0.0505665, -0.028195, 0.304586]
      - [0.9, 151, 0.115146, 0.0586067, -0.0777008, 0.307993]
      - [0.95, 139, 0.193987, 0.0339145, 0.0823902, 0.305583]
      - [1, 108, 0.0632025, 0.0482314, -0.0955044, 0.221909]
      - [1.05, 109, 0.0948538, 0.0505929, -0.0716236, 0.261331]
      - [1.1, 104, 0.0809302, 0.0507016, -0.0859048, 0.247765]
      - [1.15, 79, 0.0673451, 0.0429443, -0.0739641, 0.208654]
      - [1.2, 77, 0.0540156, 0.0803262, -0.2103, 0.318331]
      - [1.25, 42, 0.0643797, 0.0525179, -0.108432, 0.237191]
      - [1.3, 22, 0.227563, 0.0820579, -0.0424506, 0.497577]
      - [1.35, 11, -0.235809, 0.111298, -0.602038, 0.130421]
      - [1.4, 1, 0.564527, 0.249526, -0.256545, 1.3856]
  # Extra sigma terms, by likelihood ratio against the fitted form (reported, not modelled):
  effects:
    - {quantity: range, term: "r*(sec(psi)-1)", coefficient: {value: -0.000270399, stddev: 1.05824e-05, lower: -0.000305221, upper: -0.000235577}, lr_statistic: 384.875, significant: true}
    - {quantity: bearing, term: "r", coefficient: {value: -8.63783e-05, stddev: 1.98402e-06, lower: -9.29067e-05, upper: -7.98498e-05}, lr_statistic: 2685.87, significant: true}
    - {quantity: bearing, term: "sec(psi)-1", coefficient: {value: -9.53692e-05, stddev: 2.84156e-06, lower: -0.000104719, upper: -8.6019e-05}, lr_statistic: 574.11, significant: true}
  # Frames of one tag from the same true geometry (observation stops of several frames):
  # the correlation of their normalised errors is the part of Q's variance the frames share
  # (a function of the geometry, not drawn afresh per frame; the EKF takes frames as independent).
  repeats:
    pairs: 1565
    range_correlation: {value: 0.835377, stddev: 0.00764497, lower: 0.808407, upper: 0.858846}
    bearing_correlation: {value: 0.980596, stddev: 0.000972397, lower: 0.977121, upper: 0.983548}
    frame_sigma_r0: {value: 2.24408e-09, stddev: 2.18119e-05, lower: 0, upper: 7.17749e-05}  # the per-frame part alone
    frame_k_r: {value: 0, stddev: 5.02772e-05, lower: 0, upper: 0.000165438}
    frame_k_r2: {value: 0.000436275, stddev: 2.05733e-05, lower: 0.000368578, upper: 0.000503971}  # [1/m]
    frame_sigma_phi: {value: 5.36878e-05, stddev: 9.59628e-07, lower: 5.05301e-05, upper: 5.68454e-05}
  # The sharing as rho0 exp(-d / L) in the view distance d between consecutive detections of
  # one tag (belief::viewDistance), by maximum likelihood; L's interval from the profile likelihood:
  correlation_length:
    pairs: 3208
    range_rho0: {value: 0.845937, stddev: 0.00556131, lower: 0.826205, upper: 0.862804}
    range_length: {value: 0.021191, stddev: 0.00468105, lower: 0.00695481, upper: 0.0377611}  # [m]
    bearing_rho0: {value: 0.982472, stddev: 0.000632818, lower: 0.980227, upper: 0.984392}
    bearing_length: {value: 0.147379, stddev: 0.0107499, lower: 0.110405, upper: 0.181151}  # [m]
  # The sharing as two Gauss-Markov components in the view distance d (the EKF's model):
  # rho(d) = a_fast exp(-d / L_fast) + a_slow exp(-d / L_slow), over every pair of one tag's
  # detections in one run, least squares on the binned correlations; intervals by the
  # delete-one jackknife over the (run, tag) groups:
  shared_components:
    groups: 8
    pairs: 1587125
    range_fast: {fraction: {value: 0.726595, stddev: 0.0901093, lower: 0.430087, upper: 1}, length: {value: 0.0116836, stddev: 0.0365698, lower: 3.93183e-07, upper: 347.182}}
    range_slow: {fraction: {value: 0.109533, stddev: 0.111074, lower: 0, upper: 0.475024}, length: {value: 0.310784, stddev: 0.42685, lower: 0.00338612, upper: 28.5244}}
    range_rms_residual: 0.00898295
    bearing_fast: {fraction: {value: 0.726086, stddev: 0.290097, lower: 0, upper: 1}, length: {value: 0.00684355, stddev: 0.00266319, lower: 0.00190177, upper: 0.0246266}}
    bearing_slow: {fraction: {value: 0.255638, stddev: 0.293507, lower: 0, upper: 1}, length: {value: 0.0408087, stddev: 0.0458288, lower: 0.00101368, upper: 1.64288}}
    bearing_rms_residual: 0.0178051
  correlation_by_view_distance:  # every pair of one tag in one run: [lo, hi, pairs, range, bearing]
    - [0, 0.0001, 1552, 0.83635, 0.981559]
    - [0.0001, 0.000177828, 0, 0, 0]
    - [0.000177828, 0.000316228, 0, 0, 0]
    - [0.000316228, 0.000562341, 2, 0, 0]
    - [0.000562341, 0.001, 2, 0, 0]
    - [0.001, 0.00177828, 8, 0, 0]
    - [0.00177828, 0.00316228, 8, 0, 0]
    - [0.00316228, 0.00562341, 14, 0, 0]
    - [0.00562341, 0.01, 10, 0, 0]
    - [0.01, 0.0177828, 67, 0.275902, 0.375446]
    - [0.0177828, 0.0316228, 115, 0.237787, 0.00769353]
    - [0.0316228, 0.0562341, 268, 0.101182, 0.181287]
    - [0.0562341, 0.1, 732, 0.116035, 0.0191479]
    - [0.1, 0.177828, 2712, 0.0582093, -0.00637718]
    - [0.177828, 0.316228, 11800, 0.0429164, 0.0148085]
    - [0.316228, 0.562341, 45416, 0.0252537, 0.00295424]
    - [0.562341, 1, 149130, 0.0141939, 0.00456291]
    - [1, 1.77828, 404498, 0.013208, 0.00463135]
    - [1.77828, 3.16228, 714850, 0.00258618, 0.00709301]
    - [3.16228, 5.62341, 255941, 0.00502744, 0.0106242]
    - [5.62341, 10, 0, 0, 0]
    - [10, .inf, 0, 0, 0]
  # Consecutive detections of one tag: their error correlation by their view distance
  # (belief::viewDistance) [lo, hi) m (0 when < 20 pairs):
  correlation_by_displacement:  # [lo, hi, pairs, range, bearing]
    - [0, 0.005, 1568, 0.835177, 0.980462]
    - [0.005, 0.05, 172, 0.166049, 0.144598]
    - [0.05, 0.15, 303, 0.124864, -0.00794623]
    - [0.15, 0.3, 439, 0.149716, 0.0651129]
    - [0.3, 0.6, 654, 0.073561, -0.00411186]
    - [0.6, 1.2, 15, 0, 0]
  envelopes:  # hand-set (derived from belief.yaml's camera): range_min 0.175, range_max 3.5, fov 1.09479, max_viewing_angle 1.0472
    - tag_size: 0.2
      range_min: 0  # censored: no closer data
      range_max: 5.5
      fov: 1.1168
      max_viewing_angle: 1.396  # censored
      samples: 18501
      inside: 5129
      rate_inside: {value: 0.972899, stddev: 0.0022673, lower: 0.965439, upper: 0.98036}
      rate_outside: {value: 0.121971, stddev: 0.00282999, lower: 0.112659, upper: 0.131283}
  undetermined:  # tag sizes whose envelope the data cannot place (left out of the fit)
  # [tag_size, range_lo, range_hi, viewing_lo, viewing_hi, candidates, detections,
  #  range_error_mean, range_error_std, bearing_error_mean, bearing_error_std],
  # over the candidates inside the field of view beyond range_min:
  cells:
    - [0.2, 0, 0.5, 0, 0.261799, 32, 32, -6.67844e-05, 0.000111794, 8.91173e-06, 0.000112079]
    - [0.2, 0, 0.5, 0.261799, 0.523599, 22, 22, 0.000113679, 0.000843464, -0.000445738, 0.0021062]
    - [0.2, 0, 0.5, 0.523599, 0.785398, 20, 20, -3.52608e-05, 6.47671e-05, 1.37788e-05, 0.000107639]
    - [0.2, 0, 0.5, 0.785398, 1.0472, 7, 7, -5.34386e-05, 4.03176e-05, 4.22499e-05, 4.64681e-05]
    - [0.2, 0.5, 1, 0, 0.261799, 117, 117, 0.00011643, 0.00184422, 5.01027e-05, 0.00129603]
    - [0.2, 0.5, 1, 0.261799, 0.523599, 119, 119, 9.38723e-05, 0.00107004, 1.62328e-05, 0.00160609]
    - [0.2, 0.5, 1, 0.523599, 0.785398, 131, 131, 1.70795e-05, 0.000161409, 2.48156e-05, 0.000142262]
    - [0.2, 0.5, 1, 0.785398, 1.0472, 131, 131, -3.4008e-05, 0.000166262, 1.71071e-05, 0.000114903]
    - [0.2, 0.5, 1, 1.0472, 1.309, 60, 60, -6.70614e-05, 0.000238599, 1.23895e-05, 0.000110316]
    - [0.2, 0.5, 1, 1.309, 1.5708, 15, 15, -9.01391e-05, 0.000225667, 1.4606e-05, 9.14696e-05]
    - [0.2, 1, 1.5, 0, 0.261799, 149, 148, -0.000438972, 0.00133793, 4.00947e-05, 0.000315481]
    - [0.2, 1, 1.5, 0.261799, 0.523599, 124, 124, -6.8536e-05, 0.000825072, -1.36615e-05, 0.000591527]
    - [0.2, 1, 1.5, 0.523599, 0.785398, 127, 127, 0.000127121, 0.000600069, 5.10839e-05, 0.000132243]
    - [0.2, 1, 1.5, 0.785398, 1.0472, 131, 131, 9.10488e-05, 0.000460609, 1.50804e-05, 0.000127145]
    - [0.2, 1, 1.5, 1.0472, 1.309, 131, 130, 0.00015103, 0.000598797, 1.05991e-06, 0.000107161]
    - [0.2, 1, 1.5, 1.309, 1.5708, 38, 37, -0.000868825, 0.00128657, 3.20108e-05, 0.000133384]
    - [0.2, 1.5, 2, 0, 0.261799, 128, 124, -0.00140301, 0.00381084, 2.50409e-05, 0.000169851]
    - [0.2, 1.5, 2, 0.261799, 0.523599, 144, 144, -0.000476407, 0.00201825, -4.62893e-05, 0.000573915]
    - [0.2, 1.5, 2, 0.523599, 0.785398, 152, 152, -5.46571e-05, 0.00101659, 5.25941e-05, 0.00011518]
    - [0.2, 1.5, 2, 0.785398, 1.0472, 140, 140, -3.25468e-05, 0.000850444, 3.06229e-05, 0.000117248]
    - [0.2, 1.5, 2, 1.0472, 1.309, 152, 150, 0.000151707, 0.00108748, 2.41386e-05, 0.00012157]
    - [0.2, 1.5, 2, 1.309, 1.5708, 53, 25, -0.00043804, 0.00152398, 7.71939e-05, 0.000159623]
    - [0.2, 2, 2.5, 0, 0.261799, 132, 132, -0.00147894, 0.00769233, 5.22039e-05, 0.000167802]
    - [0.2, 2, 2.5, 0.261799, 0.523599, 121, 120, 0.000109807, 0.004048, 3.65859e-05, 0.000171619]
    - [0.2, 2, 2.5, 0.523599, 0.785398, 137, 135, -0.00020615, 0.00200567, 5.61363e-05, 0.000137986]
    - [0.2, 2, 2.5, 0.785398, 1.0472, 144, 141, 0.000304946, 0.0012694, 6.47696e-05, 0.000124072]
    - [0.2, 2, 2.5, 1.0472, 1.309, 145, 132, 0.00084631, 0.0024023, 1.98396e-05, 0.000133657]
    - [0.2, 2, 2.5, 1.309, 1.5708, 61, 11, 0.00174926, 0.00177106, 9.84385e-05, 0.000187901]
    - [0.2, 2.5, 3, 0, 0.261799, 140, 135, -0.00709805, 0.00923112, -1.02059e-05, 0.000193346]
    - [0.2, 2.5, 3, 0.261799, 0.523599, 119, 116, -0.00177573, 0.00717138, 4.57526e-05, 0.000141465]
    - [0.2, 2.5, 3, 0.523599, 0.785398, 148, 144, -0.00268511, 0.00471928, 4.36907e-05, 0.000134552]
    - [0.2, 2.5, 3, 0.785398, 1.0472, 134, 134, -0.000908911, 0.00264425, 3.85306e-05, 0.000112024]
    - [0.2, 2.5, 3, 1.0472, 1.309, 136, 109, 0.000383191, 0.00319909, 3.92109e-05, 0.000140889]
    - [0.2, 2.5, 3, 1.309, 1.5708, 55, 0, 0, 0, 0, 0]
    - [0.2, 3, 3.5, 0, 0.261799, 197, 190, -0.0127813, 0.0153285, -2.5464e-06, 0.000231161]
    - [0.2, 3, 3.5, 0.261799, 0.523599, 149, 144, -0.00433459, 0.0201588, 1.37634e-05, 0.000132463]
    - [0.2, 3, 3.5, 0.523599, 0.785398, 136, 134, -0.00697802, 0.00705851, 5.93307e-05, 0.000141063]
    - [0.2, 3, 3.5, 0.785398, 1.0472, 101, 99, -0.00506146, 0.00516323, 3.28329e-05, 0.000124878]
    - [0.2, 3, 3.5, 1.0472, 1.309, 133, 85, -0.00210625, 0.0045477, 6.424e-05, 0.000138415]
    - [0.2, 3, 3.5, 1.309, 1.5708, 53, 0, 0, 0, 0, 0]
    - [0.2, 3.5, 4, 0, 0.261799, 244, 235, -0.0227981, 0.021605, 4.74756e-05, 0.000152526]
    - [0.2, 3.5, 4, 0.261799, 0.523599, 164, 154, -0.0099038, 0.030273, 2.38174e-05, 0.000143434]
    - [0.2, 3.5, 4, 0.523599, 0.785398, 150, 144, -0.0152237, 0.0111286, 5.96116e-05, 0.000143259]
    - [0.2, 3.5, 4, 0.785398, 1.0472, 154, 146, -0.0123003, 0.00943643, 3.71884e-06, 0.000155265]
    - [0.2, 3.5, 4, 1.0472, 1.309, 134, 49, -0.00732801, 0.00926691, 2.42439e-05, 0.000147626]
    - [0.2, 3.5, 4, 1.309, 1.5708, 61, 0, 0, 0, 0, 0]
    - [0.2, 4, 4.5, 0, 0.261799, 177, 163, -0.0454563, 0.0229986, 3.01237e-05, 0.000132265]
    - [0.2, 4, 4.5, 0.261799, 0.523599, 153, 142, -0.0202837, 0.0372226, 5.29165e-05, 0.00016191]
    - [0.2, 4, 4.5, 0.523599, 0.785398, 183, 174, -0.028165, 0.0194481, 6.91569e-05, 0.000160011]
    - [0.2, 4, 4.5, 0.785398, 1.0472, 122, 112, -0.0295606, 0.0128675, 6.8945e-05, 0.000183863]
    - [0.2, 4, 4.5, 1.0472, 1.309, 158, 27, -0.0181093, 0.0129488, 6.44328e-05, 0.000108746]
    - [0.2, 4, 4.5, 1.309, 1.5708, 97, 0, 0, 0, 0, 0]
    - [0.2, 4.5, 5, 0, 0.261799, 127, 115, -0.0599823, 0.0335685, 6.49392e-05, 0.000140789]
    - [0.2, 4.5, 5, 0.261799, 0.523599, 153, 142, -0.0415429, 0.0339014, 5.72827e-05, 0.000189253]
    - [0.2, 4.5, 5, 0.523599, 0.785398, 134, 128, -0.0541233, 0.0219433, 3.11107e-05, 0.000207191]
    - [0.2, 4.5, 5, 0.785398, 1.0472, 168, 97, -0.0430706, 0.0209382, 6.27508e-05, 0.000141069]
    - [0.2, 4.5, 5, 1.0472, 1.309, 127, 8, -0.032638, 0.0221627, 1.92187e-05, 7.80677e-05]
    - [0.2, 4.5, 5, 1.309, 1.5708, 68, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 0, 0.261799, 122, 103, -0.0951327, 0.0330041, 9.51852e-05, 0.000175482]
    - [0.2, 5, 5.5, 0.261799, 0.523599, 74, 68, -0.0709113, 0.0334104, 7.93035e-05, 0.000133312]
    - [0.2, 5, 5.5, 0.523599, 0.785398, 144, 108, -0.065923, 0.0346237, 4.48781e-05, 0.000149415]
    - [0.2, 5, 5.5, 0.785398, 1.0472, 136, 47, -0.0625559, 0.030148, 2.73461e-05, 9.55185e-05]
    - [0.2, 5, 5.5, 1.0472, 1.309, 155, 3, -0.0553942, 0.0404235, -9.02616e-05, 9.91607e-06]
    - [0.2, 5, 5.5, 1.309, 1.5708, 71, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 0, 0.261799, 123, 82, -0.126437, 0.0406706, 7.28936e-05, 0.000150938]
    - [0.2, 5.5, 6, 0.261799, 0.523599, 86, 45, -0.101684, 0.0414394, 6.96724e-05, 0.000173091]
    - [0.2, 5.5, 6, 0.523599, 0.785398, 130, 51, -0.0877956, 0.0394613, 9.66142e-05, 0.000221912]
    - [0.2, 5.5, 6, 0.785398, 1.0472, 104, 11, -0.100846, 0.0139224, 3.72715e-05, 0.000124686]
    - [0.2, 5.5, 6, 1.0472, 1.309, 207, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 1.309, 1.5708, 81, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 0, 0.261799, 88, 37, -0.137624, 0.0510273, 6.48594e-05, 0.000113396]
    - [0.2, 6, 6.5, 0.261799, 0.523599, 66, 15, -0.0966049, 0.0576391, 4.43959e-05, 0.000165316]
    - [0.2, 6, 6.5, 0.523599, 0.785398, 97, 13, -0.0985777, 0.0583539, 5.70846e-05, 9.28505e-05]
    - [0.2, 6, 6.5, 0.785398, 1.0472, 127, 1, -0.15096, 0, -0.000159227, 0]
    - [0.2, 6, 6.5, 1.0472, 1.309, 164, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.309, 1.5708, 74, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 0, 0.261799, 108, 32, -0.150535, 0.0572962, 0.000120228, 0.000145571]
    - [0.2, 6.5, 7, 0.261799, 0.523599, 86, 18, -0.099314, 0.100242, 7.39952e-05, 0.00015632]
    - [0.2, 6.5, 7, 0.523599, 0.785398, 92, 2, -0.107175, 0.00464823, 0.000173941, 0.000162726]
    - [0.2, 6.5, 7, 0.785398, 1.0472, 109, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.0472, 1.309, 204, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.309, 1.5708, 82, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0, 0.261799, 99, 7, -0.0706836, 0.0322084, -9.57103e-07, 9.26593e-05]
    - [0.2, 7, 7.5, 0.261799, 0.523599, 82, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0.523599, 0.785398, 66, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0.785398, 1.0472, 123, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.0472, 1.309, 154, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.309, 1.5708, 61, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0, 0.261799, 92, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.261799, 0.523599, 86, 2, -0.108178, 0.0165614, -5.4708e-06, 1.87075e-05]
    - [0.2, 7.5, 8, 0.523599, 0.785398, 84, 1, -0.118599, 0, 7.25789e-05, 0]
    - [0.2, 7.5, 8, 0.785398, 1.0472, 108, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.0472, 1.309, 189, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.309, 1.5708, 116, 0, 0, 0, 0, 0]
