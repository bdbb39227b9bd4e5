# Calibration of the planner's models, written by mptp_calibrate (issue 12
# item 4). config/belief.yaml includes a file like this one with its key
# `calibration`: motion, observation and sensing below then replace its
# hand-set values. The *_fit sections hold the intervals (99.9 %), the
# errors the models cannot represent, and the hand-set values beside.
# Regenerate with the command under provenance; do not edit the values.
provenance:
  tool: mptp_calibrate
  command: "/work/main/devel/lib/mptp/mptp_calibrate --recording /work/main/bench/out/calibration_sim_seed2 --out /work/main/bench/out/calibration_sim_seed2.yaml"
  input: "recording /work/main/bench/out/calibration_sim_seed2 (simulator in process: routine (execution::CalibrationDriver) with 4554 camera frames while moving, then 12000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 2)"
  date: "2026-12-22T05:37:30Z"
  duration: 4554.45  # [s] recorded
  runs: 1  # power-ups of the base, each with its own heading-rate bias
  segments: 400
  frames: 16554
  candidates: 16680  # (frame, tag) pairs that could have been seen
  detections: 6227
  unmatched_detections: 0
  detections_outside_candidates: 1  # left out
motion:
  alpha1: 7.23795e-06
  alpha2: 1.7277e-07
  alpha3: 1.15951e-07
  alpha4: 1e-12
  heading_bias_stddev: 0.000763961  # [rad/s] across the 1 run(s)
motion_fit:
  segments: 399
  turns_on_spot: 77
  alpha1: {value: 7.23795e-06, stddev: 4.18261e-07, lower: 5.86165e-06, upper: 8.61425e-06}  # hand-set: 0.0001
  alpha2: {value: 1.7277e-07, stddev: 4.12791e-08, lower: 3.69403e-08, upper: 3.086e-07}  # hand-set: 0.0001
  alpha3: {value: 1.15951e-07, stddev: 1.03901e-08, lower: 8.17621e-08, upper: 1.5014e-07}  # hand-set: 0.0025
  alpha4: {value: 1e-12, stddev: 6.14443e-10, lower: 0, upper: 2.02284e-09}  # hand-set: 0.0005
  # Systematic errors W cannot represent (mean relative residuals):
  translation_scale: {value: 2.74081e-05, stddev: 1.7925e-05, lower: -3.15745e-05, upper: 8.63907e-05, significant: false}
  rotation_scale: {value: -0.00025023, stddev: 0.000117939, lower: -0.000638311, upper: 0.000137851, significant: false}
  heading_drift_rate: {value: -0.000830034, stddev: 3.83957e-06, lower: -0.000842668, upper: -0.0008174, significant: true}  # [rad/s] before the bias is removed
  # The heading-rate bias of each run (odometry minus truth, [rad/s]), fitted with
  # the alphas; its spread across runs is the EKF's prior (one run: |b|, a wide estimate).
  heading_bias_stddev: {value: 0.000763961, stddev: 0.000540202, lower: 0.000219481, upper: 1.2191}
  run_heading_bias:
    - {run: 0, segments: 399, bias: {value: -0.000763979, stddev: 5.29621e-06, lower: -0.000781406, upper: -0.000746552, significant: true}}
observation:
  sigma_r0: 0.000417972
  k_r: 0
  k_r2: 0.00117893  # [1/m]
  sigma_phi: 0.000258004
  range_bias0: 0.00141683  # [m] the EKF expects z = h(x) + bias
  range_bias_slope: -0.00440134  # [m/m]
  range_bias_quadratic: 0.0039413  # [1/m]
  range_bias_cubic: -0.00107594  # [1/m^2]
  bearing_bias: 3.92307e-05  # [rad]
  # The range bias's viewing-angle term in units of sigma_r(r), at |psi| = k step [rad]
  # (piecewise linear; the EKF adds it where the tag's facing is known):
  range_bias_by_viewing:
    step: 0.05
    values: [-0.321402, -0.698356, -0.658999, -0.201561, -0.248773, 0.19354, 0.39435, 0.200779, 0.122391, -0.108072, 0.306025, -0.10797, 0.0918632, 0.121144, 0.139817, 0.0775157, 0.0902546, 0.162611, 0.0804506, 0.154142, 0.115501, 0.125098, 0.0959481, 0.0916223, 0.0509813, -0.031593, 0.139977]
  # The parts of the error that frames of one tag share (fraction of Q's variance,
  # correlation exp(-d / length) over the view distance d [m]); the EKF carries them per tag:
  shared:
    range_fast: {fraction: 0.671222, length: 0.0396256}
    range_slow: {fraction: 0.0277235, length: 5.08259}
    bearing_fast: {fraction: 0.687184, length: 0.000392006}
    bearing_slow: {fraction: 0.263019, length: 0.0900448}
sensing:  # detection envelope at rate 0.9 of the 0.2 m tags
  tag_size: 0.2
  range_min: 0
  range_max: 6
  fov: 1.1168
  max_viewing_angle: 1.396
observation_fit:
  detections_used: 4967  # inside the envelope, outliers removed
  outliers: 0
  sigma_r0: {value: 0.000417972, stddev: 7.65382e-05, lower: 0.000166121, upper: 0.000669823}  # hand-set: 0.02
  k_r: {value: 0, stddev: 0.000128266, lower: 0, upper: 0.000422062}  # hand-set: 0.02
  k_r2: {value: 0.00117893, stddev: 4.09097e-05, lower: 0.00104431, upper: 0.00131354}  # [1/m] hand-set: 0
  sigma_phi: {value: 0.000258004, stddev: 2.58859e-06, lower: 0.000249486, upper: 0.000266522}  # hand-set: 0.0175
  # Biases Q cannot represent: range error = bias0 + bias_slope r + bias_quadratic r^2
  # + bias_cubic r^3.
  range_bias0: {value: 0.00141683, stddev: 0.000174388, lower: 0.000843005, upper: 0.00199066, significant: true}  # [m]
  range_bias_slope: {value: -0.00440134, stddev: 0.000414134, lower: -0.00576405, upper: -0.00303862, significant: true}  # [m/m]
  range_bias_quadratic: {value: 0.0039413, stddev: 0.000260816, lower: 0.00308308, upper: 0.00479952, significant: true}  # [1/m]
  range_bias_cubic: {value: -0.00107594, stddev: 4.38944e-05, lower: -0.00122038, upper: -0.000931507, significant: true}  # [1/m^2]
  bearing_bias: {value: 3.92307e-05, stddev: 3.66083e-06, lower: 2.71846e-05, upper: 5.12767e-05, significant: true}  # [rad]
  # The r^2 terms of the range model, each by likelihood ratio against the linear form,
  # and the bias's r^3 term against the quadratic bias (in the model above when significant):
  quadratic_terms:
    - {quantity: range_bias, term: "r^2", coefficient: {value: -0.00377805, stddev: 8.3082e-05, lower: -0.00405143, upper: -0.00350466}, lr_statistic: 1728.82, significant: true}
    - {quantity: range_sigma, term: "r^2", coefficient: {value: 0.00157062, stddev: 4.79365e-05, lower: 0.00141289, upper: 0.00172836}, lr_statistic: 4072.87, significant: true}
    - {quantity: range_bias, term: "r^3", coefficient: {value: -0.00112019, stddev: 4.45806e-05, lower: -0.00126689, upper: -0.000973498}, lr_statistic: 591.689, significant: true}
  # The range residual by viewing angle in units of sigma_r (least squares on hat functions
  # of |psi|, alternated with the polynomial; jackknife intervals over the (run, tag) groups);
  # in the model when max |value| / stddev exceeds the Bonferroni-corrected quantile:
  range_bias_by_viewing:
    step: 0.05  # [rad]
    max_z: 5.5022
    threshold: 4.14164
    significant: true
    knots:  # [|psi|, detections (hat weights), value, stddev, lower, upper]
      - [0, 110, -0.321402, 0.270634, -1.21193, 0.569126]
      - [0.05, 242, -0.698356, 0.3435, -1.82865, 0.431939]
      - [0.1, 263, -0.658999, 0.138976, -1.1163, -0.201695]
      - [0.15, 245, -0.201561, 0.123845, -0.609076, 0.205955]
      - [0.2, 241, -0.248773, 0.1045, -0.592634, 0.0950889]
      - [0.25, 246, 0.19354, 0.138083, -0.260827, 0.647907]
      - [0.3, 256, 0.39435, 0.103937, 0.0523413, 0.736359]
      - [0.35, 267, 0.200779, 0.215641, -0.508792, 0.91035]
      - [0.4, 258, 0.122391, 0.196622, -0.5246, 0.769382]
      - [0.45, 222, -0.108072, 0.06891, -0.334822, 0.118678]
      - [0.5, 258, 0.306025, 0.13992, -0.154387, 0.766436]
      - [0.55, 235, -0.10797, 0.0960689, -0.424087, 0.208148]
      - [0.6, 206, 0.0918632, 0.149276, -0.399335, 0.583061]
      - [0.65, 212, 0.121144, 0.0887476, -0.170883, 0.41317]
      - [0.7, 210, 0.139817, 0.0254111, 0.0562011, 0.223433]
      - [0.75, 187, 0.0775157, 0.0785412, -0.180926, 0.335958]
      - [0.8, 210, 0.0902546, 0.0333075, -0.0193446, 0.199854]
      - [0.85, 180, 0.162611, 0.0301342, 0.0634539, 0.261769]
      - [0.9, 152, 0.0804506, 0.01951, 0.0162525, 0.144649]
      - [0.95, 148, 0.154142, 0.0417668, 0.0167074, 0.291577]
      - [1, 118, 0.115501, 0.0460435, -0.0360062, 0.267009]
      - [1.05, 114, 0.125098, 0.0314436, 0.0216319, 0.228564]
      - [1.1, 117, 0.0959481, 0.0413269, -0.0400393, 0.231936]
      - [1.15, 91, 0.0916223, 0.0305378, -0.00886332, 0.192108]
      - [1.2, 69, 0.0509813, 0.0400616, -0.0808425, 0.182805]
      - [1.25, 54, -0.031593, 0.042605, -0.171786, 0.1086]
      - [1.3, 36, 0.139977, 0.0993859, -0.187055, 0.467009]
      - [1.35, 16, -0.309927, 0.285978, -1.25095, 0.631091]
      - [1.4, 3, 1.11099, 1.3119, -3.20584, 5.42781]
  # Extra sigma terms, by likelihood ratio against the fitted form (reported, not modelled):
  effects:
    - {quantity: range, term: "r*(sec(psi)-1)", coefficient: {value: -0.000326191, stddev: 1.4239e-05, lower: -0.000373045, upper: -0.000279337}, lr_statistic: 410.628, significant: true}
    - {quantity: bearing, term: "r", coefficient: {value: -4.21102e-05, stddev: 1.57963e-06, lower: -4.7308e-05, upper: -3.69124e-05}, lr_statistic: 1076.83, significant: true}
    - {quantity: bearing, term: "sec(psi)-1", coefficient: {value: -4.8686e-05, stddev: 2.85978e-06, lower: -5.80962e-05, upper: -3.92758e-05}, lr_statistic: 383.34, significant: true}
  # Frames of one tag from the same true geometry (observation stops of several frames):
  # the correlation of their normalised errors is the part of Q's variance the frames share
  # (a function of the geometry, not drawn afresh per frame; the EKF takes frames as independent).
  repeats:
    pairs: 1633
    range_correlation: {value: 0.699855, stddev: 0.0126372, lower: 0.65586, upper: 0.739112}
    bearing_correlation: {value: 0.947538, stddev: 0.00253068, lower: 0.938535, upper: 0.955252}
    frame_sigma_r0: {value: 3.14321e-09, stddev: 3.83021e-05, lower: 0, upper: 0.000126037}  # the per-frame part alone
    frame_k_r: {value: 0, stddev: 8.45694e-05, lower: 0, upper: 0.000278278}
    frame_k_r2: {value: 0.000689552, stddev: 3.2602e-05, lower: 0.000582274, upper: 0.00079683}  # [1/m]
    frame_sigma_phi: {value: 6.15916e-05, stddev: 1.07774e-06, lower: 5.80453e-05, upper: 6.51379e-05}
  # The sharing as rho0 exp(-d / L) in the view distance d between consecutive detections of
  # one tag (belief::viewDistance), by maximum likelihood; L's interval from the profile likelihood:
  correlation_length:
    pairs: 3190
    range_rho0: {value: 0.683847, stddev: 0.010664, lower: 0.646328, upper: 0.716508}
    range_length: {value: 0.0594532, stddev: 0.0170568, lower: 0.0179666, upper: 0.130219}  # [m]
    bearing_rho0: {value: 0.94345, stddev: 0.00199504, lower: 0.936385, upper: 0.949514}
    bearing_length: {value: 0.130219, stddev: 0.0144293, lower: 0.0861913, upper: 0.181151}  # [m]
  # The sharing as two Gauss-Markov components in the view distance d (the EKF's model):
  # rho(d) = a_fast exp(-d / L_fast) + a_slow exp(-d / L_slow), over every pair of one tag's
  # detections in one run, least squares on the binned correlations; intervals by the
  # delete-one jackknife over the (run, tag) groups:
  shared_components:
    groups: 8
    pairs: 1549441
    range_fast: {fraction: {value: 0.671222, stddev: 0.103767, lower: 0.329772, upper: 1}, length: {value: 0.0396256, stddev: 0.0161051, lower: 0.0104031, upper: 0.150935}}
    range_slow: {fraction: {value: 0.0277235, stddev: 0.0140485, lower: 0, upper: 0.0739504}, length: {value: 5.08259, stddev: 9.16602, lower: 0.0134555, upper: 1919.86}}
    range_rms_residual: 0.0191969
    bearing_fast: {fraction: {value: 0.687184, stddev: 0.109281, lower: 0.327593, upper: 1}, length: {value: 0.000392006, stddev: 0.00018449, lower: 8.33175e-05, upper: 0.00184438}}
    bearing_slow: {fraction: {value: 0.263019, stddev: 0.113503, lower: 0, upper: 0.636503}, length: {value: 0.0900448, stddev: 0.035994, lower: 0.0241665, upper: 0.335508}}
    bearing_rms_residual: 0.0215443
  correlation_by_view_distance:  # every pair of one tag in one run: [lo, hi, pairs, range, bearing]
    - [0, 0.0001, 1616, 0.700044, 0.950158]
    - [0.0001, 0.000177828, 0, 0, 0]
    - [0.000177828, 0.000316228, 2, 0, 0]
    - [0.000316228, 0.000562341, 2, 0, 0]
    - [0.000562341, 0.001, 4, 0, 0]
    - [0.001, 0.00177828, 4, 0, 0]
    - [0.00177828, 0.00316228, 10, 0, 0]
    - [0.00316228, 0.00562341, 18, 0, 0]
    - [0.00562341, 0.01, 17, 0, 0]
    - [0.01, 0.0177828, 55, 0.696372, 0.0499278]
    - [0.0177828, 0.0316228, 80, 0.2118, 0.0345345]
    - [0.0316228, 0.0562341, 246, 0.193957, 0.299825]
    - [0.0562341, 0.1, 777, 0.121466, 0.125205]
    - [0.1, 0.177828, 2636, 0.0861634, 0.0332244]
    - [0.177828, 0.316228, 10882, 0.03389, 0.0109914]
    - [0.316228, 0.562341, 43403, 0.0112203, 0.00314898]
    - [0.562341, 1, 145910, 0.017024, 0.00979883]
    - [1, 1.77828, 392403, 0.0179229, 0.0013565]
    - [1.77828, 3.16228, 675301, 0.0163655, 0.00981943]
    - [3.16228, 5.62341, 276073, 0.019881, 0.0154404]
    - [5.62341, 10, 2, 0, 0]
    - [10, .inf, 0, 0, 0]
  # Consecutive detections of one tag: their error correlation by their view distance
  # (belief::viewDistance) [lo, hi) m (0 when < 20 pairs):
  correlation_by_displacement:  # [lo, hi, pairs, range, bearing]
    - [0, 0.005, 1633, 0.699893, 0.947547]
    - [0.005, 0.05, 132, 0.334761, 0.215303]
    - [0.05, 0.15, 296, 0.0717068, 0.241615]
    - [0.15, 0.3, 418, 0.0360781, 0.123294]
    - [0.3, 0.6, 617, 0.0670437, 0.0550828]
    - [0.6, 1.2, 18, 0, 0]
  envelopes:  # hand-set (derived from belief.yaml's camera): range_min 0.175, range_max 3.5, fov 1.09479, max_viewing_angle 1.0472
    - tag_size: 0.2
      range_min: 0  # censored: no closer data
      range_max: 6
      fov: 1.1168
      max_viewing_angle: 1.396  # censored
      samples: 16680
      inside: 5051
      rate_inside: {value: 0.98337, stddev: 0.00179937, lower: 0.977449, upper: 0.989291}
      rate_outside: {value: 0.10835, stddev: 0.00288231, lower: 0.0988655, upper: 0.117834}
  undetermined:  # tag sizes whose envelope the data cannot place (left out of the fit)
  # [tag_size, range_lo, range_hi, viewing_lo, viewing_hi, candidates, detections,
  #  range_error_mean, range_error_std, bearing_error_mean, bearing_error_std],
  # over the candidates inside the field of view beyond range_min:
  cells:
    - [0.2, 0, 0.5, 0, 0.261799, 30, 30, -5.22528e-05, 9.14831e-05, 1.86728e-05, 0.000159473]
    - [0.2, 0, 0.5, 0.261799, 0.523599, 24, 24, -5.67024e-05, 0.00010361, -4.30915e-05, 0.000147049]
    - [0.2, 0, 0.5, 0.523599, 0.785398, 24, 24, -3.45494e-05, 4.96773e-05, 4.15116e-05, 0.000124144]
    - [0.2, 0, 0.5, 0.785398, 1.0472, 9, 9, -1.32503e-05, 3.59939e-05, -1.66094e-05, 0.000109631]
    - [0.2, 0.5, 1, 0, 0.261799, 121, 121, 0.000382075, 0.0031048, -0.000149956, 0.00121066]
    - [0.2, 0.5, 1, 0.261799, 0.523599, 96, 96, -0.000100012, 0.000302678, 9.6157e-06, 0.000159624]
    - [0.2, 0.5, 1, 0.523599, 0.785398, 125, 125, 1.63628e-05, 0.000232775, 1.57694e-05, 0.000114435]
    - [0.2, 0.5, 1, 0.785398, 1.0472, 87, 87, 2.81899e-05, 0.000238002, 5.1555e-06, 0.000119799]
    - [0.2, 0.5, 1, 1.0472, 1.309, 68, 68, -5.54148e-05, 0.000239385, -1.19507e-06, 9.65663e-05]
    - [0.2, 0.5, 1, 1.309, 1.5708, 12, 12, 3.30971e-05, 0.00061595, 8.22255e-05, 0.000155552]
    - [0.2, 1, 1.5, 0, 0.261799, 113, 111, -0.00100205, 0.00178478, 7.37451e-05, 0.000471164]
    - [0.2, 1, 1.5, 0.261799, 0.523599, 142, 142, -0.000295044, 0.00102114, 1.16599e-05, 0.000132423]
    - [0.2, 1, 1.5, 0.523599, 0.785398, 133, 133, -1.06955e-05, 0.000465357, 2.18777e-05, 0.000142535]
    - [0.2, 1, 1.5, 0.785398, 1.0472, 128, 128, -1.62028e-06, 0.000575443, 2.07219e-05, 0.000130788]
    - [0.2, 1, 1.5, 1.0472, 1.309, 141, 141, 0.000158799, 0.000553936, 7.37285e-06, 0.000129405]
    - [0.2, 1, 1.5, 1.309, 1.5708, 28, 26, -0.00048061, 0.00086349, 5.12967e-05, 0.000120449]
    - [0.2, 1.5, 2, 0, 0.261799, 120, 119, -0.00115659, 0.00394301, 9.37383e-05, 0.00020727]
    - [0.2, 1.5, 2, 0.261799, 0.523599, 170, 170, -0.000377555, 0.00207365, 1.94572e-05, 0.000267721]
    - [0.2, 1.5, 2, 0.523599, 0.785398, 123, 122, -0.000162329, 0.000773896, 6.44801e-05, 0.000158988]
    - [0.2, 1.5, 2, 0.785398, 1.0472, 130, 130, 2.36644e-05, 0.000799475, 4.76185e-05, 0.000125723]
    - [0.2, 1.5, 2, 1.0472, 1.309, 135, 134, -3.21632e-05, 0.00125766, 4.76635e-05, 0.00012129]
    - [0.2, 1.5, 2, 1.309, 1.5708, 37, 23, 0.000664095, 0.00162891, 2.39593e-05, 0.000118957]
    - [0.2, 2, 2.5, 0, 0.261799, 131, 130, -0.00196511, 0.00701065, 6.47439e-05, 0.000155385]
    - [0.2, 2, 2.5, 0.261799, 0.523599, 150, 149, -0.000269557, 0.0036951, 9.98884e-05, 0.000181387]
    - [0.2, 2, 2.5, 0.523599, 0.785398, 124, 123, -0.000172225, 0.00197291, 2.33884e-05, 0.000243759]
    - [0.2, 2, 2.5, 0.785398, 1.0472, 157, 156, 0.000185357, 0.00136987, 6.20084e-05, 0.000119826]
    - [0.2, 2, 2.5, 1.0472, 1.309, 125, 117, 0.000622579, 0.0018768, 6.32165e-05, 0.000172615]
    - [0.2, 2, 2.5, 1.309, 1.5708, 58, 8, -0.000270419, 0.00296793, 3.17199e-05, 0.000224773]
    - [0.2, 2.5, 3, 0, 0.261799, 139, 137, -0.00644318, 0.0096845, 5.99688e-05, 0.00014769]
    - [0.2, 2.5, 3, 0.261799, 0.523599, 160, 159, -0.00137046, 0.0108598, 7.80946e-06, 0.000150525]
    - [0.2, 2.5, 3, 0.523599, 0.785398, 116, 111, -0.00187401, 0.00454133, 3.16273e-05, 0.000131204]
    - [0.2, 2.5, 3, 0.785398, 1.0472, 142, 142, -0.00105565, 0.00266114, 2.66707e-05, 0.000133581]
    - [0.2, 2.5, 3, 1.0472, 1.309, 173, 139, 0.000436915, 0.00295279, 3.20004e-05, 0.000149293]
    - [0.2, 2.5, 3, 1.309, 1.5708, 57, 2, 0.00260891, 0.000411274, 0.00011952, 1.09744e-06]
    - [0.2, 3, 3.5, 0, 0.261799, 132, 130, -0.0117985, 0.0149121, 4.85967e-05, 0.000172934]
    - [0.2, 3, 3.5, 0.261799, 0.523599, 158, 156, -0.00561587, 0.0179696, 4.38929e-05, 0.000162024]
    - [0.2, 3, 3.5, 0.523599, 0.785398, 110, 106, -0.00618263, 0.00605863, 4.88713e-05, 0.000129677]
    - [0.2, 3, 3.5, 0.785398, 1.0472, 152, 151, -0.00560779, 0.00561529, 7.98185e-05, 0.000124204]
    - [0.2, 3, 3.5, 1.0472, 1.309, 121, 71, -0.00140204, 0.00513816, 3.86666e-05, 0.000135261]
    - [0.2, 3, 3.5, 1.309, 1.5708, 64, 0, 0, 0, 0, 0]
    - [0.2, 3.5, 4, 0, 0.261799, 138, 133, -0.0289309, 0.0199016, 2.85879e-05, 0.000182311]
    - [0.2, 3.5, 4, 0.261799, 0.523599, 161, 159, -0.0079881, 0.0318332, 5.61113e-05, 0.000183662]
    - [0.2, 3.5, 4, 0.523599, 0.785398, 169, 165, -0.0153131, 0.0110006, 6.77915e-05, 0.000125097]
    - [0.2, 3.5, 4, 0.785398, 1.0472, 164, 157, -0.0136494, 0.00973746, 3.28544e-05, 0.000131939]
    - [0.2, 3.5, 4, 1.0472, 1.309, 143, 53, -0.00855532, 0.00884198, 1.56928e-05, 0.00014388]
    - [0.2, 3.5, 4, 1.309, 1.5708, 39, 0, 0, 0, 0, 0]
    - [0.2, 4, 4.5, 0, 0.261799, 152, 152, -0.0432155, 0.0271389, 5.68917e-05, 0.000140494]
    - [0.2, 4, 4.5, 0.261799, 0.523599, 123, 121, -0.0157624, 0.0367664, 1.35449e-05, 0.000211936]
    - [0.2, 4, 4.5, 0.523599, 0.785398, 126, 123, -0.0241251, 0.0360496, 5.69021e-05, 0.000182375]
    - [0.2, 4, 4.5, 0.785398, 1.0472, 133, 114, -0.0305818, 0.0162511, 5.31537e-05, 0.000127749]
    - [0.2, 4, 4.5, 1.0472, 1.309, 169, 23, -0.0198294, 0.00974763, -1.14461e-06, 9.71543e-05]
    - [0.2, 4, 4.5, 1.309, 1.5708, 43, 0, 0, 0, 0, 0]
    - [0.2, 4.5, 5, 0, 0.261799, 104, 100, -0.0488848, 0.0410107, 7.12797e-05, 0.000209224]
    - [0.2, 4.5, 5, 0.261799, 0.523599, 101, 96, -0.0404182, 0.0459836, 4.44288e-05, 0.00016871]
    - [0.2, 4.5, 5, 0.523599, 0.785398, 119, 115, -0.0497621, 0.0240809, 5.34146e-05, 0.000133029]
    - [0.2, 4.5, 5, 0.785398, 1.0472, 167, 107, -0.0400656, 0.0196547, 2.13334e-05, 0.000143963]
    - [0.2, 4.5, 5, 1.0472, 1.309, 164, 4, -0.0389072, 0.00869774, 3.57612e-06, 0.000152033]
    - [0.2, 4.5, 5, 1.309, 1.5708, 47, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 0, 0.261799, 82, 69, -0.0980374, 0.0352795, 8.73265e-05, 0.000199412]
    - [0.2, 5, 5.5, 0.261799, 0.523599, 75, 69, -0.0630028, 0.0609942, 5.46091e-05, 0.000160056]
    - [0.2, 5, 5.5, 0.523599, 0.785398, 121, 96, -0.0614356, 0.0551605, 2.07094e-05, 0.000209091]
    - [0.2, 5, 5.5, 0.785398, 1.0472, 135, 32, -0.0730696, 0.0229407, 1.35012e-05, 0.000106735]
    - [0.2, 5, 5.5, 1.0472, 1.309, 142, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 1.309, 1.5708, 79, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 0, 0.261799, 64, 50, -0.109979, 0.0448433, 4.9864e-05, 0.000135726]
    - [0.2, 5.5, 6, 0.261799, 0.523599, 69, 45, -0.0912463, 0.0536867, 8.78089e-05, 0.000139211]
    - [0.2, 5.5, 6, 0.523599, 0.785398, 100, 47, -0.100318, 0.0342518, 3.79527e-05, 0.000131108]
    - [0.2, 5.5, 6, 0.785398, 1.0472, 93, 12, -0.083294, 0.0233818, 0.000147388, 0.000194389]
    - [0.2, 5.5, 6, 1.0472, 1.309, 189, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 1.309, 1.5708, 58, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 0, 0.261799, 87, 46, -0.108644, 0.042424, 9.89891e-05, 0.000147009]
    - [0.2, 6, 6.5, 0.261799, 0.523599, 64, 18, -0.0709762, 0.10395, 3.68586e-05, 0.000179027]
    - [0.2, 6, 6.5, 0.523599, 0.785398, 87, 14, -0.0995146, 0.0521923, 7.81621e-06, 0.000143468]
    - [0.2, 6, 6.5, 0.785398, 1.0472, 140, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.0472, 1.309, 184, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.309, 1.5708, 69, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 0, 0.261799, 94, 24, -0.132781, 0.0622681, 6.59025e-06, 0.000166157]
    - [0.2, 6.5, 7, 0.261799, 0.523599, 92, 11, -0.138675, 0.0633575, -1.87736e-06, 9.9231e-05]
    - [0.2, 6.5, 7, 0.523599, 0.785398, 76, 4, -0.0796499, 0.0077653, 0.000113296, 0.000235898]
    - [0.2, 6.5, 7, 0.785398, 1.0472, 110, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.0472, 1.309, 168, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.309, 1.5708, 61, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0, 0.261799, 73, 9, -0.152734, 0.0778394, 0.000194584, 0.000250328]
    - [0.2, 7, 7.5, 0.261799, 0.523599, 59, 2, -0.112331, 0.00523048, -5.0653e-05, 3.69528e-05]
    - [0.2, 7, 7.5, 0.523599, 0.785398, 87, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0.785398, 1.0472, 92, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.0472, 1.309, 191, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.309, 1.5708, 47, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0, 0.261799, 76, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.261799, 0.523599, 78, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.523599, 0.785398, 85, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.785398, 1.0472, 71, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.0472, 1.309, 173, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.309, 1.5708, 110, 0, 0, 0, 0, 0]
