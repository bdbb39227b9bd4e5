# Calibration of the planner's models, written by mptp_calibrate (issue 12
# item 4). config/belief.yaml includes a file like this one with its key
# `calibration`: motion, observation and sensing below then replace its
# hand-set values. The *_fit sections hold the intervals (99.9 %), the
# errors the models cannot represent, and the hand-set values beside.
# Regenerate with the command under provenance; do not edit the values.
provenance:
  tool: mptp_calibrate
  command: "/work/main/devel/lib/mptp/mptp_calibrate --recording /work/main/bench/out/calibration_sim_seed4 --out /work/main/bench/out/calibration_sim_seed4.yaml"
  input: "recording /work/main/bench/out/calibration_sim_seed4 (simulator in process: routine (execution::CalibrationDriver) with 4363 camera frames while moving, then 12000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 4)"
  date: "2026-12-22T05:37:33Z"
  duration: 4363.04  # [s] recorded
  runs: 1  # power-ups of the base, each with its own heading-rate bias
  segments: 400
  frames: 16363
  candidates: 17525  # (frame, tag) pairs that could have been seen
  detections: 6247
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
  sigma_r0: 0.000365976
  k_r: 0
  k_r2: 0.00110538  # [1/m]
  sigma_phi: 0.00031708
  range_bias0: 0.0014711  # [m] the EKF expects z = h(x) + bias
  range_bias_slope: -0.00462218  # [m/m]
  range_bias_quadratic: 0.00414562  # [1/m]
  range_bias_cubic: -0.00110225  # [1/m^2]
  bearing_bias: 2.40915e-05  # [rad]
  # The range bias's viewing-angle term in units of sigma_r(r), at |psi| = k step [rad]
  # (piecewise linear; the EKF adds it where the tag's facing is known):
  range_bias_by_viewing:
    step: 0.05
    values: [-0.797703, -0.646251, -0.328273, -0.503862, 0.11833, -0.0195353, 0.185769, 0.179627, 0.064862, 0.211791, 0.303922, -0.164629, 0.0780552, 0.00685736, 0.0711546, 0.177442, 0.00817307, 0.0813279, 0.179847, 0.12981, 0.0990518, 0.152414, 0.0200351, 0.0743746, 0.100922, 0.0281912]
  # The parts of the error that frames of one tag share (fraction of Q's variance,
  # correlation exp(-d / length) over the view distance d [m]); the EKF carries them per tag:
  shared:
    range_fast: {fraction: 0.625466, length: 0.00651415}
    range_slow: {fraction: 0.123154, length: 0.424019}
    bearing_fast: {fraction: 0.966833, length: 0.00854718}
    bearing_slow: {fraction: 0.0103917, length: 3.82775}
sensing:  # detection envelope at rate 0.9 of the 0.2 m tags
  tag_size: 0.2
  range_min: 0
  range_max: 6
  fov: 1.1168
  max_viewing_angle: 1.396
observation_fit:
  detections_used: 5094  # inside the envelope, outliers removed
  outliers: 0
  sigma_r0: {value: 0.000365976, stddev: 6.6916e-05, lower: 0.000145787, upper: 0.000586164}  # hand-set: 0.02
  k_r: {value: 0, stddev: 0.000115559, lower: 0, upper: 0.00038025}  # hand-set: 0.02
  k_r2: {value: 0.00110538, stddev: 3.7214e-05, lower: 0.000982924, upper: 0.00122783}  # [1/m] hand-set: 0
  sigma_phi: {value: 0.00031708, stddev: 3.14141e-06, lower: 0.000306743, upper: 0.000327417}  # hand-set: 0.0175
  # Biases Q cannot represent: range error = bias0 + bias_slope r + bias_quadratic r^2
  # + bias_cubic r^3.
  range_bias0: {value: 0.0014711, stddev: 0.000149651, lower: 0.000978666, upper: 0.00196353, significant: true}  # [m]
  range_bias_slope: {value: -0.00462218, stddev: 0.000361167, lower: -0.00581061, upper: -0.00343375, significant: true}  # [m/m]
  range_bias_quadratic: {value: 0.00414562, stddev: 0.000227883, lower: 0.00339576, upper: 0.00489547, significant: true}  # [1/m]
  range_bias_cubic: {value: -0.00110225, stddev: 3.84281e-05, lower: -0.0012287, upper: -0.000975805, significant: true}  # [1/m^2]
  bearing_bias: {value: 2.40915e-05, stddev: 4.44262e-06, lower: 9.47294e-06, upper: 3.87101e-05, significant: true}  # [rad]
  # The r^2 terms of the range model, each by likelihood ratio against the linear form,
  # and the bias's r^3 term against the quadratic bias (in the model above when significant):
  quadratic_terms:
    - {quantity: range_bias, term: "r^2", coefficient: {value: -0.00373113, stddev: 7.84125e-05, lower: -0.00398915, upper: -0.00347311}, lr_statistic: 1873.31, significant: true}
    - {quantity: range_sigma, term: "r^2", coefficient: {value: 0.00146038, stddev: 4.50148e-05, lower: 0.00131225, upper: 0.0016085}, lr_statistic: 4517.4, significant: true}
    - {quantity: range_bias, term: "r^3", coefficient: {value: -0.00113967, stddev: 3.90462e-05, lower: -0.00126816, upper: -0.00101119}, lr_statistic: 787.743, significant: true}
  # The range residual by viewing angle in units of sigma_r (least squares on hat functions
  # of |psi|, alternated with the polynomial; jackknife intervals over the (run, tag) groups);
  # in the model when max |value| / stddev exceeds the Bonferroni-corrected quantile:
  range_bias_by_viewing:
    step: 0.05  # [rad]
    max_z: 4.24727
    threshold: 4.14164
    significant: true
    knots:  # [|psi|, detections (hat weights), value, stddev, lower, upper]
      - [0, 104, -0.797703, 0.225988, -1.54132, -0.0540846]
      - [0.05, 222, -0.646251, 0.152157, -1.14693, -0.145575]
      - [0.1, 238, -0.328273, 0.267344, -1.20798, 0.55143]
      - [0.15, 244, -0.503862, 0.141542, -0.969611, -0.0381126]
      - [0.2, 222, 0.11833, 0.177001, -0.464097, 0.700757]
      - [0.25, 224, -0.0195353, 0.137785, -0.47292, 0.43385]
      - [0.3, 252, 0.185769, 0.17546, -0.391588, 0.763126]
      - [0.35, 248, 0.179627, 0.150756, -0.31644, 0.675694]
      - [0.4, 256, 0.064862, 0.144885, -0.411886, 0.54161]
      - [0.45, 259, 0.211791, 0.178905, -0.376902, 0.800484]
      - [0.5, 248, 0.303922, 0.176273, -0.27611, 0.883954]
      - [0.55, 235, -0.164629, 0.131828, -0.598413, 0.269155]
      - [0.6, 209, 0.0780552, 0.07515, -0.169228, 0.325338]
      - [0.65, 203, 0.00685736, 0.0675275, -0.215344, 0.229058]
      - [0.7, 225, 0.0711546, 0.0540562, -0.106719, 0.249028]
      - [0.75, 245, 0.177442, 0.0436068, 0.0339531, 0.320932]
      - [0.8, 245, 0.00817307, 0.0554758, -0.174372, 0.190718]
      - [0.85, 208, 0.0813279, 0.0437254, -0.0625517, 0.225208]
      - [0.9, 161, 0.179847, 0.0518965, 0.00907994, 0.350613]
      - [0.95, 160, 0.12981, 0.0371095, 0.00769987, 0.251919]
      - [1, 149, 0.0990518, 0.0302398, -0.000453196, 0.198557]
      - [1.05, 133, 0.152414, 0.0393096, 0.0230647, 0.281763]
      - [1.1, 129, 0.0200351, 0.0292405, -0.0761815, 0.116252]
      - [1.15, 100, 0.0743746, 0.0622536, -0.130473, 0.279222]
      - [1.2, 89, 0.100922, 0.0594173, -0.0945926, 0.296436]
      - [1.25, 56, 0.0281912, 0.073606, -0.214012, 0.270394]
      - [1.3, 21, -0.012083, 0.178541, -0.599576, 0.57541]
      - [1.35, 8, 0.238586, 0.238149, -0.54505, 1.02222]
      - [1.4, 1, 2.96525, 0.824375, 0.252621, 5.67788]
  # Extra sigma terms, by likelihood ratio against the fitted form (reported, not modelled):
  effects:
    - {quantity: range, term: "r*(sec(psi)-1)", coefficient: {value: -0.000349785, stddev: 1.33738e-05, lower: -0.000393791, upper: -0.000305778}, lr_statistic: 487.716, significant: true}
    - {quantity: bearing, term: "r", coefficient: {value: -5.99285e-05, stddev: 1.54826e-06, lower: -6.50231e-05, upper: -5.48339e-05}, lr_statistic: 2224.15, significant: true}
    - {quantity: bearing, term: "sec(psi)-1", coefficient: {value: -6.82311e-05, stddev: 3.8616e-06, lower: -8.09378e-05, upper: -5.55244e-05}, lr_statistic: 500.954, significant: true}
  # Frames of one tag from the same true geometry (observation stops of several frames):
  # the correlation of their normalised errors is the part of Q's variance the frames share
  # (a function of the geometry, not drawn afresh per frame; the EKF takes frames as independent).
  repeats:
    pairs: 1648
    range_correlation: {value: 0.748724, stddev: 0.010834, lower: 0.710857, upper: 0.782263}
    bearing_correlation: {value: 0.976101, stddev: 0.00116439, lower: 0.97195, upper: 0.979645}
    frame_sigma_r0: {value: 2.90642e-09, stddev: 2.75743e-05, lower: 0, upper: 9.07368e-05}  # the per-frame part alone
    frame_k_r: {value: 0, stddev: 6.4466e-05, lower: 0, upper: 0.000212127}
    frame_k_r2: {value: 0.000572449, stddev: 2.55605e-05, lower: 0.000488341, upper: 0.000656556}  # [1/m]
    frame_sigma_phi: {value: 5.33201e-05, stddev: 9.28747e-07, lower: 5.0264e-05, upper: 5.63762e-05}
  # The sharing as rho0 exp(-d / L) in the view distance d between consecutive detections of
  # one tag (belief::viewDistance), by maximum likelihood; L's interval from the profile likelihood:
  correlation_length:
    pairs: 3279
    range_rho0: {value: 0.747853, stddev: 0.00865996, lower: 0.717289, upper: 0.774281}
    range_length: {value: 0.0827071, stddev: 0.0135554, lower: 0.0410097, upper: 0.130219}  # [m]
    bearing_rho0: {value: 0.973012, stddev: 0.000947507, lower: 0.969656, upper: 0.975892}
    bearing_length: {value: 0.0271442, stddev: 0.00783014, lower: 0.001, upper: 0.0525306}  # [m] censored: a bound at the searched edge (1 mm, 20 m)
  # The sharing as two Gauss-Markov components in the view distance d (the EKF's model):
  # rho(d) = a_fast exp(-d / L_fast) + a_slow exp(-d / L_slow), over every pair of one tag's
  # detections in one run, least squares on the binned correlations; intervals by the
  # delete-one jackknife over the (run, tag) groups:
  shared_components:
    groups: 8
    pairs: 1633265
    range_fast: {fraction: {value: 0.625466, stddev: 0.127105, lower: 0.207223, upper: 1}, length: {value: 0.00651415, stddev: 0.0309821, lower: 1.04012e-09, upper: 40797.3}}
    range_slow: {fraction: {value: 0.123154, stddev: 0.12519, lower: 0, upper: 0.535095}, length: {value: 0.424019, stddev: 0.444329, lower: 0.0134859, upper: 13.3319}}
    range_rms_residual: 0.0270336
    bearing_fast: {fraction: {value: 0.966833, stddev: 0.0313979, lower: 0.863518, upper: 1}, length: {value: 0.00854718, stddev: 0.0027946, lower: 0.00291457, upper: 0.0250652}}
    bearing_slow: {fraction: {value: 0.0103917, stddev: 0.0312997, lower: 0, upper: 0.113384}, length: {value: 3.82775, stddev: 13.3472, lower: 3.97992e-05, upper: 368140}}
    bearing_rms_residual: 0.0111336
  correlation_by_view_distance:  # every pair of one tag in one run: [lo, hi, pairs, range, bearing]
    - [0, 0.0001, 1638, 0.748865, 0.977396]
    - [0.0001, 0.000177828, 0, 0, 0]
    - [0.000177828, 0.000316228, 0, 0, 0]
    - [0.000316228, 0.000562341, 2, 0, 0]
    - [0.000562341, 0.001, 3, 0, 0]
    - [0.001, 0.00177828, 4, 0, 0]
    - [0.00177828, 0.00316228, 6, 0, 0]
    - [0.00316228, 0.00562341, 14, 0, 0]
    - [0.00562341, 0.01, 28, 0.100785, 0.412636]
    - [0.01, 0.0177828, 52, 0.435172, 0.084129]
    - [0.0177828, 0.0316228, 135, 0.0575522, 0.134254]
    - [0.0316228, 0.0562341, 209, 0.0210111, 0.0551872]
    - [0.0562341, 0.1, 719, 0.1226, 0.00840638]
    - [0.1, 0.177828, 2619, 0.137786, 0.0147121]
    - [0.177828, 0.316228, 10691, 0.0418295, -0.000458703]
    - [0.316228, 0.562341, 41139, 0.0330684, 0.0111606]
    - [0.562341, 1, 143868, 0.0301025, 0.0103764]
    - [1, 1.77828, 397888, 0.0153898, 0.00491081]
    - [1.77828, 3.16228, 715765, 0.0136065, 0.00565333]
    - [3.16228, 5.62341, 318462, 0.00635615, 0.00580117]
    - [5.62341, 10, 23, -0.630228, -0.32905]
    - [10, .inf, 0, 0, 0]
  # Consecutive detections of one tag: their error correlation by their view distance
  # (belief::viewDistance) [lo, hi) m (0 when < 20 pairs):
  correlation_by_displacement:  # [lo, hi, pairs, range, bearing]
    - [0, 0.005, 1647, 0.748574, 0.976114]
    - [0.005, 0.05, 166, 0.347897, 0.125477]
    - [0.05, 0.15, 292, 0.163101, 0.0251782]
    - [0.15, 0.3, 402, 0.126531, 0.0651015]
    - [0.3, 0.6, 689, 0.11907, -0.0111687]
    - [0.6, 1.2, 14, 0, 0]
  envelopes:  # hand-set (derived from belief.yaml's camera): range_min 0.175, range_max 3.5, fov 1.09479, max_viewing_angle 1.0472
    - tag_size: 0.2
      range_min: 0  # censored: no closer data
      range_max: 6
      fov: 1.1168
      max_viewing_angle: 1.396  # censored
      samples: 17525
      inside: 5216
      rate_inside: {value: 0.97661, stddev: 0.00209268, lower: 0.969724, upper: 0.983496}
      rate_outside: {value: 0.0936713, stddev: 0.00262624, lower: 0.0850296, upper: 0.102313}
  undetermined:  # tag sizes whose envelope the data cannot place (left out of the fit)
  # [tag_size, range_lo, range_hi, viewing_lo, viewing_hi, candidates, detections,
  #  range_error_mean, range_error_std, bearing_error_mean, bearing_error_std],
  # over the candidates inside the field of view beyond range_min:
  cells:
    - [0.2, 0, 0.5, 0, 0.261799, 23, 23, 0.000432938, 0.00143453, -0.000776217, 0.002092]
    - [0.2, 0, 0.5, 0.261799, 0.523599, 41, 41, -4.58291e-05, 6.49132e-05, 2.12364e-05, 0.000122364]
    - [0.2, 0, 0.5, 0.523599, 0.785398, 20, 20, -2.72814e-05, 5.48553e-05, -4.59223e-06, 0.000122463]
    - [0.2, 0, 0.5, 0.785398, 1.0472, 6, 6, -1.30456e-05, 4.07629e-05, -4.3926e-05, 6.99221e-05]
    - [0.2, 0.5, 1, 0, 0.261799, 109, 109, 0.000218784, 0.00213754, -0.000177108, 0.00144273]
    - [0.2, 0.5, 1, 0.261799, 0.523599, 82, 82, -4.21657e-05, 0.000397623, -1.96414e-05, 0.000577786]
    - [0.2, 0.5, 1, 0.523599, 0.785398, 103, 103, -3.73375e-05, 0.000174351, 1.5407e-05, 0.000144486]
    - [0.2, 0.5, 1, 0.785398, 1.0472, 114, 114, -1.45934e-05, 0.000241332, -1.63526e-05, 0.000133216]
    - [0.2, 0.5, 1, 1.0472, 1.309, 88, 88, 1.92568e-05, 0.000296824, -3.3585e-05, 0.000114228]
    - [0.2, 0.5, 1, 1.309, 1.5708, 7, 7, -5.81629e-05, 0.000753616, -0.000129182, 0.000149019]
    - [0.2, 1, 1.5, 0, 0.261799, 115, 115, -0.000515292, 0.00203788, -4.37203e-05, 0.000613213]
    - [0.2, 1, 1.5, 0.261799, 0.523599, 145, 143, -6.94367e-05, 0.0007832, 3.37478e-05, 0.000131009]
    - [0.2, 1, 1.5, 0.523599, 0.785398, 111, 111, 2.8556e-05, 0.000487294, 2.6429e-05, 0.000129864]
    - [0.2, 1, 1.5, 0.785398, 1.0472, 116, 116, 8.48158e-05, 0.000413665, -8.20438e-07, 0.000121334]
    - [0.2, 1, 1.5, 1.0472, 1.309, 137, 137, 8.25156e-05, 0.000662427, -9.71861e-06, 0.000130556]
    - [0.2, 1, 1.5, 1.309, 1.5708, 21, 11, -0.000905069, 0.00133684, 8.41749e-05, 0.000257827]
    - [0.2, 1.5, 2, 0, 0.261799, 134, 134, -0.00135963, 0.00266355, 1.49101e-05, 0.00014028]
    - [0.2, 1.5, 2, 0.261799, 0.523599, 136, 134, -0.000245493, 0.0018819, 4.46347e-05, 0.000134156]
    - [0.2, 1.5, 2, 0.523599, 0.785398, 146, 146, 2.67447e-05, 0.000734302, 3.03479e-05, 0.000141231]
    - [0.2, 1.5, 2, 0.785398, 1.0472, 139, 139, 2.21122e-05, 0.00089728, 2.38313e-05, 0.000116515]
    - [0.2, 1.5, 2, 1.0472, 1.309, 155, 152, 0.000172857, 0.00115718, 3.07995e-05, 0.000152625]
    - [0.2, 1.5, 2, 1.309, 1.5708, 39, 20, -0.000228458, 0.00155022, 6.86038e-05, 0.000183773]
    - [0.2, 2, 2.5, 0, 0.261799, 133, 130, -0.00157316, 0.00559948, 2.78075e-05, 0.000134594]
    - [0.2, 2, 2.5, 0.261799, 0.523599, 124, 124, -0.00196615, 0.00538572, 1.9976e-05, 0.000115471]
    - [0.2, 2, 2.5, 0.523599, 0.785398, 157, 157, 0.000331789, 0.00142582, 5.62994e-05, 0.000122571]
    - [0.2, 2, 2.5, 0.785398, 1.0472, 165, 164, 0.000168035, 0.00130912, 4.66623e-05, 0.000121216]
    - [0.2, 2, 2.5, 1.0472, 1.309, 169, 159, 0.000402262, 0.00192373, 3.68562e-05, 0.000138237]
    - [0.2, 2, 2.5, 1.309, 1.5708, 53, 3, 0.000882714, 0.000825638, 0.000206659, 1.06153e-05]
    - [0.2, 2.5, 3, 0, 0.261799, 132, 130, -0.00438241, 0.0110616, 4.3517e-05, 0.000144795]
    - [0.2, 2.5, 3, 0.261799, 0.523599, 135, 127, -0.00171228, 0.00922124, 1.90561e-05, 0.000141341]
    - [0.2, 2.5, 3, 0.523599, 0.785398, 138, 133, -0.00159413, 0.00367852, 2.67544e-05, 0.000191415]
    - [0.2, 2.5, 3, 0.785398, 1.0472, 163, 162, -0.000654815, 0.00256755, 3.18945e-05, 0.000155519]
    - [0.2, 2.5, 3, 1.0472, 1.309, 121, 84, 7.34984e-05, 0.00355579, 7.40402e-05, 0.000152627]
    - [0.2, 2.5, 3, 1.309, 1.5708, 55, 0, 0, 0, 0, 0]
    - [0.2, 3, 3.5, 0, 0.261799, 126, 121, -0.0107644, 0.0172128, 2.62418e-05, 0.000156221]
    - [0.2, 3, 3.5, 0.261799, 0.523599, 190, 185, -0.00507165, 0.0163361, 1.79268e-05, 0.000144561]
    - [0.2, 3, 3.5, 0.523599, 0.785398, 168, 161, -0.00557231, 0.00619371, 5.90039e-05, 0.000179042]
    - [0.2, 3, 3.5, 0.785398, 1.0472, 179, 176, -0.00466819, 0.00462647, 6.25458e-05, 0.000172201]
    - [0.2, 3, 3.5, 1.0472, 1.309, 138, 87, -0.00166968, 0.0049664, 2.15974e-05, 0.000121236]
    - [0.2, 3, 3.5, 1.309, 1.5708, 47, 0, 0, 0, 0, 0]
    - [0.2, 3.5, 4, 0, 0.261799, 126, 125, -0.0222978, 0.0199691, 3.12327e-05, 0.000128484]
    - [0.2, 3.5, 4, 0.261799, 0.523599, 148, 142, -0.00462199, 0.0289813, 4.34694e-05, 0.000153184]
    - [0.2, 3.5, 4, 0.523599, 0.785398, 173, 163, -0.0147629, 0.00972929, 6.50015e-05, 0.000133992]
    - [0.2, 3.5, 4, 0.785398, 1.0472, 138, 136, -0.0149234, 0.0101519, 3.18565e-05, 0.000137315]
    - [0.2, 3.5, 4, 1.0472, 1.309, 120, 43, -0.00871844, 0.006748, 5.34063e-06, 0.000133838]
    - [0.2, 3.5, 4, 1.309, 1.5708, 54, 0, 0, 0, 0, 0]
    - [0.2, 4, 4.5, 0, 0.261799, 139, 136, -0.0437949, 0.0250714, 3.65091e-05, 0.000116017]
    - [0.2, 4, 4.5, 0.261799, 0.523599, 138, 132, -0.0201103, 0.0352291, 7.28837e-05, 0.00019177]
    - [0.2, 4, 4.5, 0.523599, 0.785398, 117, 113, -0.0285674, 0.0159021, 4.99841e-05, 0.00013054]
    - [0.2, 4, 4.5, 0.785398, 1.0472, 169, 145, -0.0237823, 0.0153688, 2.99335e-05, 0.000144514]
    - [0.2, 4, 4.5, 1.0472, 1.309, 148, 27, -0.0186013, 0.0137276, 8.61865e-05, 0.000151988]
    - [0.2, 4, 4.5, 1.309, 1.5708, 65, 0, 0, 0, 0, 0]
    - [0.2, 4.5, 5, 0, 0.261799, 63, 63, -0.0703585, 0.0336453, 6.99901e-05, 0.000145161]
    - [0.2, 4.5, 5, 0.261799, 0.523599, 108, 105, -0.0294662, 0.0569069, 7.67627e-05, 0.000159076]
    - [0.2, 4.5, 5, 0.523599, 0.785398, 130, 118, -0.0507813, 0.0219498, 6.97022e-05, 0.0001682]
    - [0.2, 4.5, 5, 0.785398, 1.0472, 127, 74, -0.0459572, 0.0205851, 4.41185e-05, 0.000120871]
    - [0.2, 4.5, 5, 1.0472, 1.309, 155, 16, -0.0358992, 0.0225258, -5.9366e-05, 9.94533e-05]
    - [0.2, 4.5, 5, 1.309, 1.5708, 67, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 0, 0.261799, 53, 51, -0.100267, 0.0388786, 6.63207e-05, 0.000132258]
    - [0.2, 5, 5.5, 0.261799, 0.523599, 109, 94, -0.0584891, 0.0682665, 4.958e-05, 0.000150846]
    - [0.2, 5, 5.5, 0.523599, 0.785398, 111, 89, -0.0746749, 0.0325803, 7.56029e-05, 0.000170566]
    - [0.2, 5, 5.5, 0.785398, 1.0472, 150, 46, -0.0640858, 0.0191642, 4.26976e-05, 0.000120688]
    - [0.2, 5, 5.5, 1.0472, 1.309, 172, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 1.309, 1.5708, 71, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 0, 0.261799, 76, 61, -0.095405, 0.0549254, 7.06236e-05, 0.00012599]
    - [0.2, 5.5, 6, 0.261799, 0.523599, 88, 63, -0.0830381, 0.0601829, 4.71379e-05, 0.000149718]
    - [0.2, 5.5, 6, 0.523599, 0.785398, 114, 30, -0.0810464, 0.0401165, 2.66281e-05, 0.000121119]
    - [0.2, 5.5, 6, 0.785398, 1.0472, 170, 17, -0.0751723, 0.0343182, -1.57029e-05, 0.000114857]
    - [0.2, 5.5, 6, 1.0472, 1.309, 153, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 1.309, 1.5708, 68, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 0, 0.261799, 89, 28, -0.114881, 0.0522621, 5.81446e-05, 0.000145635]
    - [0.2, 6, 6.5, 0.261799, 0.523599, 104, 35, -0.110613, 0.0620214, 6.36845e-05, 0.000137433]
    - [0.2, 6, 6.5, 0.523599, 0.785398, 81, 11, -0.0971259, 0.0422727, -4.3484e-05, 0.000128176]
    - [0.2, 6, 6.5, 0.785398, 1.0472, 154, 4, -0.114424, 0.0339371, 2.21653e-05, 6.79113e-05]
    - [0.2, 6, 6.5, 1.0472, 1.309, 222, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.309, 1.5708, 86, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 0, 0.261799, 75, 15, -0.12774, 0.0549991, 5.55418e-05, 0.000106882]
    - [0.2, 6.5, 7, 0.261799, 0.523599, 102, 5, -0.133812, 0.053378, 0.000180812, 8.62168e-05]
    - [0.2, 6.5, 7, 0.523599, 0.785398, 72, 3, -0.08944, 0.0457808, -3.30559e-05, 1.30287e-05]
    - [0.2, 6.5, 7, 0.785398, 1.0472, 96, 1, -0.0352107, 0, 0.000167413, 0]
    - [0.2, 6.5, 7, 1.0472, 1.309, 171, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.309, 1.5708, 61, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0, 0.261799, 69, 6, -0.0938519, 0.0361239, 3.07474e-05, 6.78402e-05]
    - [0.2, 7, 7.5, 0.261799, 0.523599, 75, 2, -0.125939, 0.0627078, -9.9521e-05, 9.82754e-05]
    - [0.2, 7, 7.5, 0.523599, 0.785398, 96, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0.785398, 1.0472, 84, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.0472, 1.309, 144, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.309, 1.5708, 74, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0, 0.261799, 91, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.261799, 0.523599, 77, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.523599, 0.785398, 65, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.785398, 1.0472, 93, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.0472, 1.309, 203, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.309, 1.5708, 77, 0, 0, 0, 0, 0]
