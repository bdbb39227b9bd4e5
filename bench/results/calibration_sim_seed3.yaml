# Calibration of the planner's models, written by mptp_calibrate (issue 12
# item 4). config/belief.yaml includes a file like this one with its key
# `calibration`: motion, observation and sensing below then replace its
# hand-set values. The *_fit sections hold the intervals (99.9 %), the
# errors the models cannot represent, and the hand-set values beside.
# Regenerate with the command under provenance; do not edit the values.
provenance:
  tool: mptp_calibrate
  command: "/work/main/devel/lib/mptp/mptp_calibrate --recording /work/main/bench/out/calibration_sim_seed3 --out /work/main/bench/out/calibration_sim_seed3.yaml"
  input: "recording /work/main/bench/out/calibration_sim_seed3 (simulator in process: routine (execution::CalibrationDriver) with 4610 camera frames while moving, then 12000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 3)"
  date: "2026-12-22T05:37:31Z"
  duration: 4609.53  # [s] recorded
  runs: 1  # power-ups of the base, each with its own heading-rate bias
  segments: 400
  frames: 16610
  candidates: 17203  # (frame, tag) pairs that could have been seen
  detections: 6206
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
  sigma_r0: 7.25369e-09
  k_r: 0
  k_r2: 0.00108574  # [1/m]
  sigma_phi: 0.000185569
  range_bias0: 0.000726001  # [m] the EKF expects z = h(x) + bias
  range_bias_slope: -0.00313624  # [m/m]
  range_bias_quadratic: 0.00336792  # [1/m]
  range_bias_cubic: -0.00102078  # [1/m^2]
  bearing_bias: 3.17749e-05  # [rad]
  # The range bias's viewing-angle term in units of sigma_r(r), at |psi| = k step [rad]
  # (piecewise linear; the EKF adds it where the tag's facing is known):
  range_bias_by_viewing:
    step: 0.05
    values: [-0.710813, -0.803341, -0.685434, -0.358011, 0.014936, 0.0238418, 0.292646, 0.228407, 0.183498, 0.022492, 0.164537, 0.0195771, 0.0434652, 0.164599, 0.219241, 0.175092, 0.0947294, 0.148808, 0.171576, 0.215446, 0.195568, 0.217484, 0.154757, 0.0997402, 0.0846479, -0.00986418, 0.0495427]
  # The parts of the error that frames of one tag share (fraction of Q's variance,
  # correlation exp(-d / length) over the view distance d [m]); the EKF carries them per tag:
  shared:
    range_fast: {fraction: 0.623213, length: 0.0294739}
    range_slow: {fraction: 0.1142, length: 0.678999}
    bearing_fast: {fraction: 0.840043, length: 0.000125259}
    bearing_slow: {fraction: 0.0490279, length: 1.24169}
sensing:  # detection envelope at rate 0.9 of the 0.2 m tags
  tag_size: 0.2
  range_min: 0
  range_max: 6
  fov: 1.1168
  max_viewing_angle: 1.396
observation_fit:
  detections_used: 5097  # inside the envelope, outliers removed
  outliers: 0
  sigma_r0: {value: 7.25369e-09, stddev: 3.08108e-05, lower: 0, upper: 0.000101391}  # hand-set: 0.02
  k_r: {value: 0, stddev: 7.10446e-05, lower: 0, upper: 0.000233774}  # hand-set: 0.02
  k_r2: {value: 0.00108574, stddev: 2.78957e-05, lower: 0.00099395, upper: 0.00117753}  # [1/m] hand-set: 0
  sigma_phi: {value: 0.000185569, stddev: 1.83795e-06, lower: 0.000179521, upper: 0.000191617}  # hand-set: 0.0175
  # Biases Q cannot represent: range error = bias0 + bias_slope r + bias_quadratic r^2
  # + bias_cubic r^3.
  range_bias0: {value: 0.000726001, stddev: 6.75751e-05, lower: 0.000503644, upper: 0.000948359, significant: true}  # [m]
  range_bias_slope: {value: -0.00313624, stddev: 0.000206107, lower: -0.00381444, upper: -0.00245804, significant: true}  # [m/m]
  range_bias_quadratic: {value: 0.00336792, stddev: 0.000154663, lower: 0.002859, upper: 0.00387685, significant: true}  # [1/m]
  range_bias_cubic: {value: -0.00102078, stddev: 2.91181e-05, lower: -0.00111659, upper: -0.000924964, significant: true}  # [1/m^2]
  bearing_bias: {value: 3.17749e-05, stddev: 2.59925e-06, lower: 2.3222e-05, upper: 4.03279e-05, significant: true}  # [rad]
  # The r^2 terms of the range model, each by likelihood ratio against the linear form,
  # and the bias's r^3 term against the quadratic bias (in the model above when significant):
  quadratic_terms:
    - {quantity: range_bias, term: "r^2", coefficient: {value: -0.00406983, stddev: 7.627e-05, lower: -0.0043208, upper: -0.00381886}, lr_statistic: 2262.11, significant: true}
    - {quantity: range_sigma, term: "r^2", coefficient: {value: 0.00147616, stddev: 3.79267e-05, lower: 0.00135136, upper: 0.00160096}, lr_statistic: 5276.95, significant: true}
    - {quantity: range_bias, term: "r^3", coefficient: {value: -0.00108608, stddev: 3.04227e-05, lower: -0.00118618, upper: -0.00098597}, lr_statistic: 1137.53, significant: true}
  # The range residual by viewing angle in units of sigma_r (least squares on hat functions
  # of |psi|, alternated with the polynomial; jackknife intervals over the (run, tag) groups);
  # in the model when max |value| / stddev exceeds the Bonferroni-corrected quantile:
  range_bias_by_viewing:
    step: 0.05  # [rad]
    max_z: 9.30527
    threshold: 4.14164
    significant: true
    knots:  # [|psi|, detections (hat weights), value, stddev, lower, upper]
      - [0, 141, -0.710813, 0.185322, -1.32062, -0.101005]
      - [0.05, 247, -0.803341, 0.160233, -1.33059, -0.276089]
      - [0.1, 259, -0.685434, 0.130537, -1.11497, -0.255899]
      - [0.15, 255, -0.358011, 0.162754, -0.893556, 0.177534]
      - [0.2, 246, 0.014936, 0.149058, -0.475545, 0.505417]
      - [0.25, 254, 0.0238418, 0.130693, -0.406206, 0.453889]
      - [0.3, 251, 0.292646, 0.126179, -0.122551, 0.707843]
      - [0.35, 223, 0.228407, 0.117287, -0.157528, 0.614343]
      - [0.4, 198, 0.183498, 0.181798, -0.414712, 0.781707]
      - [0.45, 244, 0.022492, 0.127323, -0.396467, 0.441451]
      - [0.5, 270, 0.164537, 0.0918311, -0.137636, 0.46671]
      - [0.55, 213, 0.0195771, 0.105406, -0.327265, 0.366419]
      - [0.6, 226, 0.0434652, 0.0335381, -0.0668928, 0.153823]
      - [0.65, 216, 0.164599, 0.0895265, -0.12999, 0.459189]
      - [0.7, 227, 0.219241, 0.0957288, -0.0957574, 0.534239]
      - [0.75, 204, 0.175092, 0.0625117, -0.0306045, 0.380788]
      - [0.8, 194, 0.0947294, 0.0661621, -0.122979, 0.312438]
      - [0.85, 198, 0.148808, 0.033698, 0.0379244, 0.259693]
      - [0.9, 173, 0.171576, 0.0184386, 0.110903, 0.232248]
      - [0.95, 186, 0.215446, 0.0587006, 0.0222903, 0.408602]
      - [1, 162, 0.195568, 0.0388005, 0.0678934, 0.323242]
      - [1.05, 129, 0.217484, 0.0360236, 0.0989471, 0.33602]
      - [1.1, 108, 0.154757, 0.0383348, 0.0286149, 0.280898]
      - [1.15, 88, 0.0997402, 0.0393526, -0.0297506, 0.229231]
      - [1.2, 79, 0.0846479, 0.0501871, -0.0804941, 0.24979]
      - [1.25, 52, -0.00986418, 0.1127, -0.380708, 0.360979]
      - [1.3, 42, 0.0495427, 0.143572, -0.422884, 0.521969]
      - [1.35, 13, -0.0464833, 0.242854, -0.845601, 0.752635]
      - [1.4, 1, 1.76481, 1.44026, -2.9744, 6.50401]
  # Extra sigma terms, by likelihood ratio against the fitted form (reported, not modelled):
  effects:
    - {quantity: range, term: "r*(sec(psi)-1)", coefficient: {value: -0.000166416, stddev: 1.23805e-05, lower: -0.000207154, upper: -0.000125678}, lr_statistic: 266.669, significant: true}
    - {quantity: bearing, term: "r", coefficient: {value: -1.0413e-05, stddev: 1.37641e-06, lower: -1.49422e-05, upper: -5.88392e-06}, lr_statistic: 62.5136, significant: true}
    - {quantity: bearing, term: "sec(psi)-1", coefficient: {value: -2.90147e-05, stddev: 2.66934e-06, lower: -3.77983e-05, upper: -2.02312e-05}, lr_statistic: 143.955, significant: true}
  # Frames of one tag from the same true geometry (observation stops of several frames):
  # the correlation of their normalised errors is the part of Q's variance the frames share
  # (a function of the geometry, not drawn afresh per frame; the EKF takes frames as independent).
  repeats:
    pairs: 1681
    range_correlation: {value: 0.737292, stddev: 0.0111417, lower: 0.698411, upper: 0.771834}
    bearing_correlation: {value: 0.886322, stddev: 0.00523476, lower: 0.867819, upper: 0.90237}
    frame_sigma_r0: {value: 2.61914e-09, stddev: 2.39822e-05, lower: 0, upper: 7.89166e-05}  # the per-frame part alone
    frame_k_r: {value: 0, stddev: 5.67937e-05, lower: 0, upper: 0.000186881}
    frame_k_r2: {value: 0.000509202, stddev: 2.26733e-05, lower: 0.000434594, upper: 0.000583809}  # [1/m]
    frame_sigma_phi: {value: 5.17325e-05, stddev: 8.92205e-07, lower: 4.87967e-05, upper: 5.46683e-05}
  # The sharing as rho0 exp(-d / L) in the view distance d between consecutive detections of
  # one tag (belief::viewDistance), by maximum likelihood; L's interval from the profile likelihood:
  correlation_length:
    pairs: 3282
    range_rho0: {value: 0.775064, stddev: 0.00792412, lower: 0.746993, upper: 0.799142}
    range_length: {value: 0.0619578, stddev: 0.0126516, lower: 0.0271442, upper: 0.110405}  # [m]
    bearing_rho0: {value: 0.922844, stddev: 0.00271934, lower: 0.913204, upper: 0.9311}
    bearing_length: {value: 0.00499939, stddev: 0.00334506, lower: 0.001, upper: 0.023014}  # [m] censored: a bound at the searched edge (1 mm, 20 m)
  # The sharing as two Gauss-Markov components in the view distance d (the EKF's model):
  # rho(d) = a_fast exp(-d / L_fast) + a_slow exp(-d / L_slow), over every pair of one tag's
  # detections in one run, least squares on the binned correlations; intervals by the
  # delete-one jackknife over the (run, tag) groups:
  shared_components:
    groups: 8
    pairs: 1625108
    range_fast: {fraction: {value: 0.623213, stddev: 0.0780967, lower: 0.366234, upper: 0.880192}, length: {value: 0.0294739, stddev: 0.00864617, lower: 0.011226, upper: 0.0773841}}
    range_slow: {fraction: {value: 0.1142, stddev: 0.0342315, lower: 0.00156025, upper: 0.22684}, length: {value: 0.678999, stddev: 0.179587, lower: 0.28438, upper: 1.62121}}
    range_rms_residual: 0.0385104
    bearing_fast: {fraction: {value: 0.840043, stddev: 0.0312923, lower: 0.737075, upper: 0.943012}, length: {value: 0.000125259, stddev: 9.63818e-05, lower: 9.95873e-06, upper: 0.00157548}}
    bearing_slow: {fraction: {value: 0.0490279, stddev: 0.0278535, lower: 0, upper: 0.140681}, length: {value: 1.24169, stddev: 0.963428, lower: 0.0966506, upper: 15.9522}}
    bearing_rms_residual: 0.0144838
  correlation_by_view_distance:  # every pair of one tag in one run: [lo, hi, pairs, range, bearing]
    - [0, 0.0001, 1669, 0.737797, 0.888971]
    - [0.0001, 0.000177828, 0, 0, 0]
    - [0.000177828, 0.000316228, 0, 0, 0]
    - [0.000316228, 0.000562341, 6, 0, 0]
    - [0.000562341, 0.001, 2, 0, 0]
    - [0.001, 0.00177828, 2, 0, 0]
    - [0.00177828, 0.00316228, 4, 0, 0]
    - [0.00316228, 0.00562341, 12, 0, 0]
    - [0.00562341, 0.01, 34, 0.785502, -0.107865]
    - [0.01, 0.0177828, 53, 0.034153, 0.154081]
    - [0.0177828, 0.0316228, 121, 0.457266, 0.0208959]
    - [0.0316228, 0.0562341, 269, 0.425451, 0.0592921]
    - [0.0562341, 0.1, 620, -0.00755897, 0.0183763]
    - [0.1, 0.177828, 2760, 0.0968177, 0.0333104]
    - [0.177828, 0.316228, 10749, 0.104644, 0.059414]
    - [0.316228, 0.562341, 42041, 0.0495357, 0.0347536]
    - [0.562341, 1, 142975, 0.0355294, 0.0184828]
    - [1, 1.77828, 409287, 0.00950672, 0.0101065]
    - [1.77828, 3.16228, 715321, 0.00766569, 0.00449044]
    - [3.16228, 5.62341, 299183, 0.0011959, 0.0249005]
    - [5.62341, 10, 0, 0, 0]
    - [10, .inf, 0, 0, 0]
  # Consecutive detections of one tag: their error correlation by their view distance
  # (belief::viewDistance) [lo, hi) m (0 when < 20 pairs):
  correlation_by_displacement:  # [lo, hi, pairs, range, bearing]
    - [0, 0.005, 1682, 0.737311, 0.886257]
    - [0.005, 0.05, 161, 0.452798, 0.0532984]
    - [0.05, 0.15, 285, 0.136237, 0.0329493]
    - [0.15, 0.3, 411, 0.222535, 0.198053]
    - [0.3, 0.6, 650, 0.101918, 0.121927]
    - [0.6, 1.2, 13, 0, 0]
  envelopes:  # hand-set (derived from belief.yaml's camera): range_min 0.175, range_max 3.5, fov 1.09479, max_viewing_angle 1.0472
    - tag_size: 0.2
      range_min: 0  # censored: no closer data
      range_max: 6
      fov: 1.1168
      max_viewing_angle: 1.396  # censored
      samples: 17203
      inside: 5221
      rate_inside: {value: 0.97625, stddev: 0.00210735, lower: 0.969315, upper: 0.983184}
      rate_outside: {value: 0.0925555, stddev: 0.00264756, lower: 0.0838436, upper: 0.101267}
  undetermined:  # tag sizes whose envelope the data cannot place (left out of the fit)
  # [tag_size, range_lo, range_hi, viewing_lo, viewing_hi, candidates, detections,
  #  range_error_mean, range_error_std, bearing_error_mean, bearing_error_std],
  # over the candidates inside the field of view beyond range_min:
  cells:
    - [0.2, 0, 0.5, 0, 0.261799, 25, 25, -2.95413e-05, 0.000292153, -5.21164e-07, 0.000287977]
    - [0.2, 0, 0.5, 0.261799, 0.523599, 30, 30, -5.71633e-05, 8.08833e-05, 9.66846e-06, 0.000108321]
    - [0.2, 0, 0.5, 0.523599, 0.785398, 26, 26, -4.11079e-05, 3.26448e-05, -9.39119e-06, 9.07542e-05]
    - [0.2, 0, 0.5, 0.785398, 1.0472, 8, 8, -1.3402e-05, 5.78726e-05, 3.88407e-05, 7.05221e-05]
    - [0.2, 0.5, 1, 0, 0.261799, 101, 101, -0.000275601, 0.000488184, 2.75653e-05, 0.000149206]
    - [0.2, 0.5, 1, 0.261799, 0.523599, 98, 98, -3.27321e-05, 0.000435354, -3.15964e-05, 0.000492802]
    - [0.2, 0.5, 1, 0.523599, 0.785398, 113, 113, -8.12736e-06, 0.000251494, 2.23683e-05, 0.000128232]
    - [0.2, 0.5, 1, 0.785398, 1.0472, 123, 123, -4.29648e-05, 0.000215177, -2.61904e-05, 0.000126193]
    - [0.2, 0.5, 1, 1.0472, 1.309, 67, 67, -3.02029e-06, 0.000271207, -1.77709e-05, 0.000113411]
    - [0.2, 0.5, 1, 1.309, 1.5708, 8, 8, 0.000181152, 0.000306427, -2.28308e-05, 0.000195378]
    - [0.2, 1, 1.5, 0, 0.261799, 107, 107, -0.00019766, 0.00424514, 4.80018e-05, 0.000398771]
    - [0.2, 1, 1.5, 0.261799, 0.523599, 116, 116, -0.000145725, 0.000901362, 2.20841e-05, 0.000143381]
    - [0.2, 1, 1.5, 0.523599, 0.785398, 118, 118, -5.67967e-05, 0.000421341, 8.21177e-06, 0.000111741]
    - [0.2, 1, 1.5, 0.785398, 1.0472, 120, 120, 1.04131e-05, 0.000497813, 1.78106e-05, 0.000128717]
    - [0.2, 1, 1.5, 1.0472, 1.309, 127, 126, 0.000186784, 0.000578642, -1.15743e-05, 0.000127316]
    - [0.2, 1, 1.5, 1.309, 1.5708, 26, 24, -0.000234818, 0.00088454, 1.63947e-05, 0.000127781]
    - [0.2, 1.5, 2, 0, 0.261799, 171, 165, -0.00131965, 0.00463508, -7.01714e-06, 0.000303098]
    - [0.2, 1.5, 2, 0.261799, 0.523599, 141, 141, -0.000636441, 0.00208296, 2.15e-05, 0.00012631]
    - [0.2, 1.5, 2, 0.523599, 0.785398, 135, 135, 9.47402e-05, 0.000818575, 4.86557e-05, 0.00012307]
    - [0.2, 1.5, 2, 0.785398, 1.0472, 156, 156, 8.97028e-05, 0.000714108, 4.46699e-05, 0.000135072]
    - [0.2, 1.5, 2, 1.0472, 1.309, 146, 144, 0.000170154, 0.000909179, 1.89339e-05, 0.000119665]
    - [0.2, 1.5, 2, 1.309, 1.5708, 29, 15, -0.000390841, 0.00133488, 1.88476e-05, 9.39418e-05]
    - [0.2, 2, 2.5, 0, 0.261799, 148, 147, -0.00280033, 0.00616798, 7.81241e-05, 0.000164684]
    - [0.2, 2, 2.5, 0.261799, 0.523599, 126, 126, -0.000748377, 0.0047397, 6.2409e-05, 0.000121636]
    - [0.2, 2, 2.5, 0.523599, 0.785398, 118, 118, -0.000145143, 0.00169249, 3.21689e-05, 0.000284196]
    - [0.2, 2, 2.5, 0.785398, 1.0472, 165, 164, 0.000232344, 0.00130042, 4.13664e-05, 0.000147044]
    - [0.2, 2, 2.5, 1.0472, 1.309, 116, 110, 0.000527861, 0.00202422, 2.9334e-05, 0.000112378]
    - [0.2, 2, 2.5, 1.309, 1.5708, 44, 8, 0.000569445, 0.00242893, 0.000119453, 0.000214468]
    - [0.2, 2.5, 3, 0, 0.261799, 148, 143, -0.00461532, 0.0123574, 2.56507e-05, 0.000173354]
    - [0.2, 2.5, 3, 0.261799, 0.523599, 153, 147, -0.00193539, 0.00903989, 2.86246e-05, 0.000155422]
    - [0.2, 2.5, 3, 0.523599, 0.785398, 145, 141, -0.00127576, 0.00308971, 4.33188e-05, 0.000128898]
    - [0.2, 2.5, 3, 0.785398, 1.0472, 180, 179, -0.000505342, 0.00228008, 5.67449e-05, 0.000132076]
    - [0.2, 2.5, 3, 1.0472, 1.309, 150, 114, 0.000474174, 0.00305424, 2.51785e-05, 0.000109285]
    - [0.2, 2.5, 3, 1.309, 1.5708, 69, 2, 0.000926802, 0.000275754, -0.00010882, 5.51368e-07]
    - [0.2, 3, 3.5, 0, 0.261799, 159, 158, -0.0135786, 0.0157466, 2.66972e-05, 0.000210433]
    - [0.2, 3, 3.5, 0.261799, 0.523599, 151, 151, -0.00576389, 0.0132935, 2.22911e-05, 0.000203191]
    - [0.2, 3, 3.5, 0.523599, 0.785398, 155, 151, -0.00706257, 0.00762019, 3.44121e-05, 0.000131523]
    - [0.2, 3, 3.5, 0.785398, 1.0472, 135, 133, -0.00585607, 0.00521309, 7.60919e-05, 0.000137465]
    - [0.2, 3, 3.5, 1.0472, 1.309, 123, 86, -0.00248498, 0.00664761, 2.51112e-05, 0.000152853]
    - [0.2, 3, 3.5, 1.309, 1.5708, 47, 0, 0, 0, 0, 0]
    - [0.2, 3.5, 4, 0, 0.261799, 146, 140, -0.0223105, 0.0245487, 5.38399e-05, 0.000163754]
    - [0.2, 3.5, 4, 0.261799, 0.523599, 123, 117, -0.0126936, 0.0267185, 3.76938e-05, 0.000165988]
    - [0.2, 3.5, 4, 0.523599, 0.785398, 175, 171, -0.0153334, 0.0102239, 7.1986e-05, 0.000144301]
    - [0.2, 3.5, 4, 0.785398, 1.0472, 161, 153, -0.0141407, 0.0070763, 5.0744e-06, 0.000131596]
    - [0.2, 3.5, 4, 1.0472, 1.309, 156, 52, -0.00733729, 0.00693336, 6.77507e-05, 0.000125588]
    - [0.2, 3.5, 4, 1.309, 1.5708, 53, 0, 0, 0, 0, 0]
    - [0.2, 4, 4.5, 0, 0.261799, 150, 142, -0.0456216, 0.0252686, 7.17353e-05, 0.000119444]
    - [0.2, 4, 4.5, 0.261799, 0.523599, 171, 166, -0.0204942, 0.0340388, 8.97865e-06, 0.000252803]
    - [0.2, 4, 4.5, 0.523599, 0.785398, 117, 113, -0.0240522, 0.0371728, 3.03682e-05, 0.000166172]
    - [0.2, 4, 4.5, 0.785398, 1.0472, 131, 100, -0.0255043, 0.0157315, 3.44874e-05, 0.00014556]
    - [0.2, 4, 4.5, 1.0472, 1.309, 169, 22, -0.0132901, 0.0110414, 2.08294e-06, 0.000108701]
    - [0.2, 4, 4.5, 1.309, 1.5708, 57, 0, 0, 0, 0, 0]
    - [0.2, 4.5, 5, 0, 0.261799, 88, 81, -0.0714955, 0.039075, 2.8521e-05, 0.000137303]
    - [0.2, 4.5, 5, 0.261799, 0.523599, 101, 95, -0.0426961, 0.0422558, 2.88207e-05, 0.000208008]
    - [0.2, 4.5, 5, 0.523599, 0.785398, 114, 102, -0.0543129, 0.033405, 2.53849e-05, 0.000149165]
    - [0.2, 4.5, 5, 0.785398, 1.0472, 142, 83, -0.0426816, 0.0190892, 4.99707e-05, 0.000133369]
    - [0.2, 4.5, 5, 1.0472, 1.309, 175, 2, -0.0441049, 0.0159087, 3.98565e-05, 3.03726e-05]
    - [0.2, 4.5, 5, 1.309, 1.5708, 64, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 0, 0.261799, 67, 60, -0.0871821, 0.0352183, 2.04462e-05, 0.000135985]
    - [0.2, 5, 5.5, 0.261799, 0.523599, 89, 75, -0.0706069, 0.0487695, 7.75728e-05, 0.000175106]
    - [0.2, 5, 5.5, 0.523599, 0.785398, 117, 90, -0.069117, 0.0303505, 4.38901e-05, 0.000151531]
    - [0.2, 5, 5.5, 0.785398, 1.0472, 167, 33, -0.064906, 0.0215329, 1.46679e-05, 0.000116521]
    - [0.2, 5, 5.5, 1.0472, 1.309, 162, 1, -0.0619205, 0, -5.60131e-05, 0]
    - [0.2, 5, 5.5, 1.309, 1.5708, 75, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 0, 0.261799, 81, 62, -0.115046, 0.0431806, 0.000105953, 0.000153987]
    - [0.2, 5.5, 6, 0.261799, 0.523599, 105, 67, -0.0931273, 0.045896, 5.54829e-05, 0.000135316]
    - [0.2, 5.5, 6, 0.523599, 0.785398, 108, 50, -0.0966467, 0.0364416, 3.20995e-05, 0.000163992]
    - [0.2, 5.5, 6, 0.785398, 1.0472, 152, 19, -0.0839808, 0.0282399, -5.51071e-05, 9.45929e-05]
    - [0.2, 5.5, 6, 1.0472, 1.309, 159, 2, -0.110096, 0.000674736, 7.0734e-05, 8.73288e-07]
    - [0.2, 5.5, 6, 1.309, 1.5708, 49, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 0, 0.261799, 67, 21, -0.127797, 0.0533387, 4.00232e-05, 0.000201491]
    - [0.2, 6, 6.5, 0.261799, 0.523599, 94, 26, -0.0978418, 0.0715162, 7.97649e-05, 0.000139993]
    - [0.2, 6, 6.5, 0.523599, 0.785398, 101, 18, -0.0889848, 0.0482772, 6.48837e-06, 0.000204229]
    - [0.2, 6, 6.5, 0.785398, 1.0472, 133, 1, -0.159387, 0, -5.14424e-05, 0]
    - [0.2, 6, 6.5, 1.0472, 1.309, 183, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.309, 1.5708, 63, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 0, 0.261799, 89, 17, -0.13822, 0.0713428, 0.000119345, 0.000163021]
    - [0.2, 6.5, 7, 0.261799, 0.523599, 62, 5, -0.171715, 0.0769147, -7.02417e-05, 8.50248e-05]
    - [0.2, 6.5, 7, 0.523599, 0.785398, 98, 1, -0.0476629, 0, 0.000317876, 0]
    - [0.2, 6.5, 7, 0.785398, 1.0472, 111, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.0472, 1.309, 148, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.309, 1.5708, 64, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0, 0.261799, 98, 4, -0.127729, 0.0503511, 5.43389e-05, 0.000124851]
    - [0.2, 7, 7.5, 0.261799, 0.523599, 82, 1, -0.149042, 0, 7.99626e-05, 0]
    - [0.2, 7, 7.5, 0.523599, 0.785398, 59, 1, -0.117616, 0, 6.1183e-05, 0]
    - [0.2, 7, 7.5, 0.785398, 1.0472, 80, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.0472, 1.309, 165, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.309, 1.5708, 69, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0, 0.261799, 68, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.261799, 0.523599, 58, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.523599, 0.785398, 70, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.785398, 1.0472, 89, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.0472, 1.309, 139, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.309, 1.5708, 100, 0, 0, 0, 0, 0]
