# Calibration of the planner's models, written by mptp_calibrate (issue 12
# item 4). config/belief.yaml includes a file like this one with its key
# `calibration`: motion, observation and sensing below then replace its
# hand-set values. The *_fit sections hold the intervals (99.9 %), the
# errors the models cannot represent, and the hand-set values beside.
# Regenerate with the command under provenance; do not edit the values.
provenance:
  tool: mptp_calibrate
  command: "devel/lib/mptp/mptp_calibrate --recording /work/main/bench/out/calibration_sim_seed1 --recording /work/main/bench/out/calibration_sim_seed2 --recording /work/main/bench/out/calibration_sim_seed3 --recording /work/main/bench/out/calibration_sim_seed4 --recording /work/main/bench/out/calibration_sim_seed5 --recording /work/main/bench/out/calibration_sim_seed6 --out /tmp/ana/refit2.yaml"
  input: "run 0: recording /work/main/bench/out/calibration_sim_seed1 (simulator in process: routine (execution::CalibrationDriver) with 4564 camera frames while moving, then 12000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 1); run 1: recording /work/main/bench/out/calibration_sim_seed2 (simulator in process: routine (execution::CalibrationDriver) with 4554 camera frames while moving, then 12000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 2); run 2: recording /work/main/bench/out/calibration_sim_seed3 (simulator in process: routine (execution::CalibrationDriver) with 4610 camera frames while moving, then 12000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 3); run 3: recording /work/main/bench/out/calibration_sim_seed4 (simulator in process: routine (execution::CalibrationDriver) with 4363 camera frames while moving, then 12000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 4); run 4: recording /work/main/bench/out/calibration_sim_seed5 (simulator in process: routine (execution::CalibrationDriver) with 4623 camera frames while moving, then 12000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 5); run 5: recording /work/main/bench/out/calibration_sim_seed6 (simulator in process: routine (execution::CalibrationDriver) with 4639 camera frames while moving, then 12000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 6)"
  date: "2026-12-22T05:37:15Z"
  duration: 27352.5  # [s] recorded
  runs: 6  # power-ups of the base, each with its own heading-rate bias
  segments: 2400
  frames: 99353
  candidates: 105272  # (frame, tag) pairs that could have been seen
  detections: 37905
  unmatched_detections: 0
  detections_outside_candidates: 1  # left out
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
  sigma_r0: 0.000224479
  k_r: 0
  k_r2: 0.001081  # [1/m]
  sigma_phi: 0.000287647
  range_bias0: 0.00124114  # [m] the EKF expects z = h(x) + bias
  range_bias_slope: -0.00425085  # [m/m]
  range_bias_quadratic: 0.00399927  # [1/m]
  range_bias_cubic: -0.00111227  # [1/m^2]
  bearing_bias: 3.30171e-05  # [rad]
  # The range bias's viewing-angle term in units of sigma_r(r), at |psi| = k step [rad]
  # (piecewise linear; the EKF adds it where the tag's facing is known):
  range_bias_by_viewing:
    step: 0.05
    values: [-0.687911, -0.759009, -0.498244, -0.359201, -0.032431, 0.0884486, 0.287882, 0.220698, 0.101054, 0.112084, 0.157964, 0.00539817, 0.112171, 0.103799, 0.07713, 0.15015, 0.136933, 0.157362, 0.156046, 0.1828, 0.124219, 0.146482, 0.0813336, 0.101072, 0.0846817, 0.0758663, 0.0822009, 0.00131818]
  # The parts of the error that frames of one tag share (fraction of Q's variance,
  # correlation exp(-d / length) over the view distance d [m]); the EKF carries them per tag:
  shared:
    range_fast: {fraction: 0.662081, length: 0.00841383}
    range_slow: {fraction: 0.121533, length: 0.293025}
    bearing_fast: {fraction: 0.807373, length: 0.000536873}
    bearing_slow: {fraction: 0.159821, length: 0.0380402}
sensing:  # detection envelope at rate 0.9 of the 0.2 m tags
  tag_size: 0.2
  range_min: 0
  range_max: 5.5
  fov: 1.1168
  max_viewing_angle: 1.396
observation_fit:
  detections_used: 28554  # inside the envelope, outliers removed
  outliers: 0
  sigma_r0: {value: 0.000224479, stddev: 2.28604e-05, lower: 0.000149256, upper: 0.000299702}  # hand-set: 0.02
  k_r: {value: 0, stddev: 4.25823e-05, lower: 0, upper: 0.000140118}  # hand-set: 0.02
  k_r2: {value: 0.001081, stddev: 1.47633e-05, lower: 0.00103242, upper: 0.00112957}  # [1/m] hand-set: 0
  sigma_phi: {value: 0.000287647, stddev: 1.20368e-06, lower: 0.000283686, upper: 0.000291607}  # hand-set: 0.0175
  # Biases Q cannot represent: range error = bias0 + bias_slope r + bias_quadratic r^2
  # + bias_cubic r^3.
  range_bias0: {value: 0.00124114, stddev: 5.25052e-05, lower: 0.00106837, upper: 0.00141391, significant: true}  # [m]
  range_bias_slope: {value: -0.00425085, stddev: 0.000136693, lower: -0.00470064, upper: -0.00380106, significant: true}  # [m/m]
  range_bias_quadratic: {value: 0.00399927, stddev: 9.3266e-05, lower: 0.00369237, upper: 0.00430616, significant: true}  # [1/m]
  range_bias_cubic: {value: -0.00111227, stddev: 1.68629e-05, lower: -0.00116775, upper: -0.00105678, significant: true}  # [1/m^2]
  bearing_bias: {value: 3.30171e-05, stddev: 1.70226e-06, lower: 2.74158e-05, upper: 3.86184e-05, significant: true}  # [rad]
  # The r^2 terms of the range model, each by likelihood ratio against the linear form,
  # and the bias's r^3 term against the quadratic bias (in the model above when significant):
  quadratic_terms:
    - {quantity: range_bias, term: "r^2", coefficient: {value: -0.00359253, stddev: 3.22458e-05, lower: -0.00369864, upper: -0.00348643}, lr_statistic: 10306.7, significant: true}
    - {quantity: range_sigma, term: "r^2", coefficient: {value: 0.00142898, stddev: 1.77082e-05, lower: 0.00137071, upper: 0.00148725}, lr_statistic: 24622, significant: true}
    - {quantity: range_bias, term: "r^3", coefficient: {value: -0.00116938, stddev: 1.71857e-05, lower: -0.00122593, upper: -0.00111283}, lr_statistic: 4289.55, significant: true}
  # The range residual by viewing angle in units of sigma_r (least squares on hat functions
  # of |psi|, alternated with the polynomial; jackknife intervals over the (run, tag) groups);
  # in the model when max |value| / stddev exceeds the Bonferroni-corrected quantile:
  range_bias_by_viewing:
    step: 0.05  # [rad]
    max_z: 11.1503
    threshold: 4.14164
    significant: true
    knots:  # [|psi|, detections (hat weights), value, stddev, lower, upper]
      - [0, 743, -0.687911, 0.0867058, -0.973218, -0.402603]
      - [0.05, 1426, -0.759009, 0.0905523, -1.05697, -0.461044]
      - [0.1, 1467, -0.498244, 0.0658652, -0.714975, -0.281513]
      - [0.15, 1458, -0.359201, 0.0517131, -0.529364, -0.189037]
      - [0.2, 1518, -0.032431, 0.0625301, -0.238188, 0.173326]
      - [0.25, 1479, 0.0884486, 0.052337, -0.0837678, 0.260665]
      - [0.3, 1467, 0.287882, 0.0589243, 0.0939902, 0.481774]
      - [0.35, 1428, 0.220698, 0.0569106, 0.0334326, 0.407964]
      - [0.4, 1403, 0.101054, 0.0530208, -0.0734125, 0.27552]
      - [0.45, 1381, 0.112084, 0.0641457, -0.0989894, 0.323157]
      - [0.5, 1340, 0.157964, 0.0511977, -0.0105037, 0.326431]
      - [0.55, 1311, 0.00539817, 0.0335043, -0.104849, 0.115645]
      - [0.6, 1197, 0.112171, 0.0363783, -0.00753303, 0.231875]
      - [0.65, 1210, 0.103799, 0.0304261, 0.00368066, 0.203917]
      - [0.7, 1230, 0.07713, 0.0268865, -0.0113409, 0.165601]
      - [0.75, 1243, 0.15015, 0.0196194, 0.0855915, 0.214708]
      - [0.8, 1104, 0.136933, 0.0171177, 0.0806065, 0.193259]
      - [0.85, 1066, 0.157362, 0.0166918, 0.102438, 0.212287]
      - [0.9, 872, 0.156046, 0.0172874, 0.0991614, 0.212931]
      - [0.95, 842, 0.1828, 0.0163942, 0.128854, 0.236745]
      - [1, 770, 0.124219, 0.0165515, 0.0697564, 0.178683]
      - [1.05, 636, 0.146482, 0.018984, 0.0840151, 0.20895]
      - [1.1, 611, 0.0813336, 0.0171985, 0.0247414, 0.137926]
      - [1.15, 478, 0.101072, 0.0193003, 0.0375636, 0.16458]
      - [1.2, 399, 0.0846817, 0.0272277, -0.00491182, 0.174275]
      - [1.25, 266, 0.0758663, 0.035947, -0.0424183, 0.194151]
      - [1.3, 150, 0.0822009, 0.056417, -0.103441, 0.267842]
      - [1.35, 55, 0.00131818, 0.137291, -0.450442, 0.453078]
      - [1.4, 6, 0.87573, 0.725548, -1.5117, 3.26316]
  # Extra sigma terms, by likelihood ratio against the fitted form (reported, not modelled):
  effects:
    - {quantity: range, term: "r*(sec(psi)-1)", coefficient: {value: -0.000234077, stddev: 7.6124e-06, lower: -0.000259126, upper: -0.000209028}, lr_statistic: 1774.69, significant: true}
    - {quantity: bearing, term: "r", coefficient: {value: -5.73193e-05, stddev: 7.23933e-07, lower: -5.97014e-05, upper: -5.49372e-05}, lr_statistic: 9087.15, significant: true}
    - {quantity: bearing, term: "sec(psi)-1", coefficient: {value: -5.88875e-05, stddev: 1.42404e-06, lower: -6.35733e-05, upper: -5.42017e-05}, lr_statistic: 2332.22, significant: true}
  # Frames of one tag from the same true geometry (observation stops of several frames):
  # the correlation of their normalised errors is the part of Q's variance the frames share
  # (a function of the geometry, not drawn afresh per frame; the EKF takes frames as independent).
  repeats:
    pairs: 9217
    range_correlation: {value: 0.782427, stddev: 0.00404011, lower: 0.768772, upper: 0.795368}
    bearing_correlation: {value: 0.965551, stddev: 0.000705399, lower: 0.963152, upper: 0.967797}
    frame_sigma_r0: {value: 2.41203e-09, stddev: 1.04004e-05, lower: 0, upper: 3.42253e-05}  # the per-frame part alone
    frame_k_r: {value: 0, stddev: 2.44871e-05, lower: 0, upper: 8.05754e-05}
    frame_k_r2: {value: 0.000512818, stddev: 1.00267e-05, lower: 0.000479825, upper: 0.000545811}  # [1/m]
    frame_sigma_phi: {value: 5.34845e-05, stddev: 3.93929e-07, lower: 5.21883e-05, upper: 5.47807e-05}
  # The sharing as rho0 exp(-d / L) in the view distance d between consecutive detections of
  # one tag (belief::viewDistance), by maximum likelihood; L's interval from the profile likelihood:
  correlation_length:
    pairs: 18286
    range_rho0: {value: 0.786812, stddev: 0.00313282, lower: 0.776178, upper: 0.796795}
    range_length: {value: 0.0282877, stddev: 0.00350142, lower: 0.0179666, upper: 0.0410097}  # [m]
    bearing_rho0: {value: 0.966768, stddev: 0.00049213, lower: 0.965096, upper: 0.968335}
    bearing_length: {value: 0.0129151, stddev: 0.00246033, lower: 0.00499939, upper: 0.021191}  # [m]
  # The sharing as two Gauss-Markov components in the view distance d (the EKF's model):
  # rho(d) = a_fast exp(-d / L_fast) + a_slow exp(-d / L_slow), over every pair of one tag's
  # detections in one run, least squares on the binned correlations; intervals by the
  # delete-one jackknife over the (run, tag) groups:
  shared_components:
    groups: 48
    pairs: 8583141
    range_fast: {fraction: {value: 0.662081, stddev: 0.0737376, lower: 0.419446, upper: 0.904717}, length: {value: 0.00841383, stddev: 0.00634098, lower: 0.000704696, upper: 0.100458}}
    range_slow: {fraction: {value: 0.121533, stddev: 0.0682973, lower: 0, upper: 0.346267}, length: {value: 0.293025, stddev: 0.174085, lower: 0.0414865, upper: 2.06968}}
    range_rms_residual: 0.0140192
    bearing_fast: {fraction: {value: 0.807373, stddev: 0.111919, lower: 0.439103, upper: 1}, length: {value: 0.000536873, stddev: 0.000778376, lower: 4.54967e-06, upper: 0.0633526}}
    bearing_slow: {fraction: {value: 0.159821, stddev: 0.112181, lower: 0, upper: 0.528955}, length: {value: 0.0380402, stddev: 0.0363872, lower: 0.00163411, upper: 0.885531}}
    bearing_rms_residual: 0.0106569
  correlation_by_view_distance:  # every pair of one tag in one run: [lo, hi, pairs, range, bearing]
    - [0, 0.0001, 9147, 0.78474, 0.967135]
    - [0.0001, 0.000177828, 0, 0, 0]
    - [0.000177828, 0.000316228, 4, 0, 0]
    - [0.000316228, 0.000562341, 12, 0, 0]
    - [0.000562341, 0.001, 11, 0, 0]
    - [0.001, 0.00177828, 29, 0.714022, 0.231076]
    - [0.00177828, 0.00316228, 38, 0.126441, 0.08709]
    - [0.00316228, 0.00562341, 75, 0.429721, 0.321945]
    - [0.00562341, 0.01, 130, 0.384019, 0.124272]
    - [0.01, 0.0177828, 325, 0.306753, 0.168738]
    - [0.0177828, 0.0316228, 655, 0.122094, -0.0117878]
    - [0.0316228, 0.0562341, 1372, 0.16844, 0.0719006]
    - [0.0562341, 0.1, 4108, 0.0718552, 0.0192599]
    - [0.1, 0.177828, 15997, 0.0828626, 0.00866371]
    - [0.177828, 0.316228, 66424, 0.0394092, 0.00935554]
    - [0.316228, 0.562341, 256032, 0.0255767, 0.00373808]
    - [0.562341, 1, 857631, 0.0195109, 0.00733552]
    - [1, 1.77828, 2317483, 0.00845434, 0.0046695]
    - [1.77828, 3.16228, 3832390, 0.00693959, 0.00592908]
    - [3.16228, 5.62341, 1221278, 0.0096393, 0.00777134]
    - [5.62341, 10, 0, 0, 0]
    - [10, .inf, 0, 0, 0]
  # Consecutive detections of one tag: their error correlation by their view distance
  # (belief::viewDistance) [lo, hi) m (0 when < 20 pairs):
  correlation_by_displacement:  # [lo, hi, pairs, range, bearing]
    - [0, 0.005, 9218, 0.782884, 0.965547]
    - [0.005, 0.05, 865, 0.240293, 0.0694647]
    - [0.05, 0.15, 1659, 0.0913766, 0.064259]
    - [0.15, 0.3, 2402, 0.14206, 0.0591087]
    - [0.3, 0.6, 3705, 0.103155, 0.0184875]
    - [0.6, 1.2, 81, -0.413494, -0.0944]
  envelopes:  # hand-set (derived from belief.yaml's camera): range_min 0.175, range_max 3.5, fov 1.09479, max_viewing_angle 1.0472
    - tag_size: 0.2
      range_min: 0  # censored: no closer data
      range_max: 5.5
      fov: 1.1168
      max_viewing_angle: 1.396  # censored
      samples: 105272
      inside: 29094
      rate_inside: {value: 0.981439, stddev: 0.000791271, lower: 0.978836, upper: 0.984043}
      rate_outside: {value: 0.122752, stddev: 0.00118894, lower: 0.11884, upper: 0.126664}
  undetermined:  # tag sizes whose envelope the data cannot place (left out of the fit)
  # [tag_size, range_lo, range_hi, viewing_lo, viewing_hi, candidates, detections,
  #  range_error_mean, range_error_std, bearing_error_mean, bearing_error_std],
  # over the candidates inside the field of view beyond range_min:
  cells:
    - [0.2, 0, 0.5, 0, 0.261799, 182, 182, 3.17675e-05, 0.000595345, -3.69846e-05, 0.000974195]
    - [0.2, 0, 0.5, 0.261799, 0.523599, 171, 171, -3.33807e-05, 0.000309794, -4.48593e-05, 0.000765623]
    - [0.2, 0, 0.5, 0.523599, 0.785398, 130, 130, -3.27098e-05, 4.99906e-05, 8.29073e-06, 0.00010908]
    - [0.2, 0, 0.5, 0.785398, 1.0472, 51, 51, -2.0354e-05, 5.99317e-05, -1.96155e-05, 0.000100485]
    - [0.2, 0.5, 1, 0, 0.261799, 713, 713, 2.20069e-05, 0.00188029, -5.18342e-05, 0.000995428]
    - [0.2, 0.5, 1, 0.261799, 0.523599, 614, 614, -2.1613e-05, 0.000635332, 2.53931e-05, 0.000853794]
    - [0.2, 0.5, 1, 0.523599, 0.785398, 676, 676, -1.0531e-05, 0.000205413, 1.46026e-05, 0.000132193]
    - [0.2, 0.5, 1, 0.785398, 1.0472, 658, 658, -2.09208e-05, 0.000208724, -2.45375e-06, 0.000123825]
    - [0.2, 0.5, 1, 1.0472, 1.309, 405, 405, -2.00072e-05, 0.000271294, -8.01261e-06, 0.000115883]
    - [0.2, 0.5, 1, 1.309, 1.5708, 47, 47, 1.75379e-05, 0.000503773, 5.46852e-07, 0.000162741]
    - [0.2, 1, 1.5, 0, 0.261799, 738, 734, -0.000510516, 0.00226294, 2.55644e-05, 0.000439753]
    - [0.2, 1, 1.5, 0.261799, 0.523599, 798, 796, -0.000182311, 0.000912021, 1.60832e-05, 0.00026339]
    - [0.2, 1, 1.5, 0.523599, 0.785398, 787, 787, 6.40274e-06, 0.000496336, 2.80495e-05, 0.000129701]
    - [0.2, 1, 1.5, 0.785398, 1.0472, 741, 740, 4.66741e-05, 0.000482088, 1.24396e-05, 0.000128041]
    - [0.2, 1, 1.5, 1.0472, 1.309, 790, 788, 9.94581e-05, 0.000635449, 4.77959e-06, 0.000123379]
    - [0.2, 1, 1.5, 1.309, 1.5708, 170, 148, -0.000383862, 0.00117112, 5.44055e-05, 0.000155711]
    - [0.2, 1.5, 2, 0, 0.261799, 842, 826, -0.0012647, 0.00416757, 2.89388e-05, 0.000314219]
    - [0.2, 1.5, 2, 0.261799, 0.523599, 845, 843, -0.000400309, 0.0020515, 3.41972e-05, 0.000338218]
    - [0.2, 1.5, 2, 0.523599, 0.785398, 870, 865, 2.55514e-05, 0.000836309, 3.93351e-05, 0.000132806]
    - [0.2, 1.5, 2, 0.785398, 1.0472, 833, 831, 8.02916e-05, 0.000802557, 2.86878e-05, 0.000125331]
    - [0.2, 1.5, 2, 1.0472, 1.309, 879, 870, 0.000126873, 0.00117902, 2.72794e-05, 0.000131583]
    - [0.2, 1.5, 2, 1.309, 1.5708, 245, 129, 4.38839e-05, 0.00188081, 4.59363e-05, 0.00017065]
    - [0.2, 2, 2.5, 0, 0.261799, 837, 827, -0.00216841, 0.00698468, 6.12867e-05, 0.00016722]
    - [0.2, 2, 2.5, 0.261799, 0.523599, 811, 804, -0.000788103, 0.00437817, 4.37173e-05, 0.000213763]
    - [0.2, 2, 2.5, 0.523599, 0.785398, 819, 812, -6.76192e-05, 0.00195543, 4.33011e-05, 0.000195767]
    - [0.2, 2, 2.5, 0.785398, 1.0472, 938, 931, 0.000201238, 0.00131979, 4.5035e-05, 0.00013]
    - [0.2, 2, 2.5, 1.0472, 1.309, 804, 757, 0.000596757, 0.00210109, 3.29009e-05, 0.000140273]
    - [0.2, 2, 2.5, 1.309, 1.5708, 329, 45, 0.000994831, 0.00245421, 0.000114216, 0.000181144]
    - [0.2, 2.5, 3, 0, 0.261799, 880, 860, -0.00569661, 0.0110284, 3.77973e-05, 0.000168078]
    - [0.2, 2.5, 3, 0.261799, 0.523599, 928, 904, -0.00184802, 0.00913197, 3.38268e-05, 0.00015489]
    - [0.2, 2.5, 3, 0.523599, 0.785398, 809, 786, -0.00186953, 0.0040484, 3.97101e-05, 0.000137591]
    - [0.2, 2.5, 3, 0.785398, 1.0472, 916, 910, -0.000727585, 0.00250796, 4.26254e-05, 0.000135812]
    - [0.2, 2.5, 3, 1.0472, 1.309, 847, 632, 0.000431808, 0.00322863, 4.57687e-05, 0.000141635]
    - [0.2, 2.5, 3, 1.309, 1.5708, 331, 6, 0.00293829, 0.00197924, 7.27932e-06, 0.000102774]
    - [0.2, 3, 3.5, 0, 0.261799, 891, 862, -0.0128542, 0.0157958, 3.19025e-05, 0.000188255]
    - [0.2, 3, 3.5, 0.261799, 0.523599, 962, 935, -0.00527366, 0.0158981, 3.64418e-05, 0.00015861]
    - [0.2, 3, 3.5, 0.523599, 0.785398, 877, 855, -0.00662409, 0.00669762, 5.48308e-05, 0.000149453]
    - [0.2, 3, 3.5, 0.785398, 1.0472, 840, 829, -0.00506288, 0.005066, 5.10029e-05, 0.000148013]
    - [0.2, 3, 3.5, 1.0472, 1.309, 773, 472, -0.0022798, 0.00521671, 3.52473e-05, 0.00013513]
    - [0.2, 3, 3.5, 1.309, 1.5708, 317, 0, 0, 0, 0, 0]
    - [0.2, 3.5, 4, 0, 0.261799, 982, 953, -0.0238921, 0.0213509, 4.24111e-05, 0.000150134]
    - [0.2, 3.5, 4, 0.261799, 0.523599, 874, 838, -0.00921462, 0.02949, 3.85154e-05, 0.000166746]
    - [0.2, 3.5, 4, 0.523599, 0.785398, 990, 961, -0.0153277, 0.0103457, 6.51955e-05, 0.000133105]
    - [0.2, 3.5, 4, 0.785398, 1.0472, 903, 876, -0.0138062, 0.00919655, 2.83235e-05, 0.000140684]
    - [0.2, 3.5, 4, 1.0472, 1.309, 818, 282, -0.00811571, 0.00793328, 3.38774e-05, 0.000133554]
    - [0.2, 3.5, 4, 1.309, 1.5708, 320, 0, 0, 0, 0, 0]
    - [0.2, 4, 4.5, 0, 0.261799, 907, 866, -0.0441056, 0.0253401, 5.32651e-05, 0.000135061]
    - [0.2, 4, 4.5, 0.261799, 0.523599, 823, 794, -0.0208063, 0.0348139, 4.41221e-05, 0.000196568]
    - [0.2, 4, 4.5, 0.523599, 0.785398, 840, 809, -0.0267177, 0.0243932, 5.27994e-05, 0.000153494]
    - [0.2, 4, 4.5, 0.785398, 1.0472, 807, 700, -0.0273025, 0.0148616, 4.64061e-05, 0.000145462]
    - [0.2, 4, 4.5, 1.0472, 1.309, 920, 143, -0.0172646, 0.0118529, 3.98142e-05, 0.000124357]
    - [0.2, 4, 4.5, 1.309, 1.5708, 399, 0, 0, 0, 0, 0]
    - [0.2, 4.5, 5, 0, 0.261799, 546, 511, -0.0622046, 0.0368815, 6.04414e-05, 0.000156191]
    - [0.2, 4.5, 5, 0.261799, 0.523599, 667, 637, -0.0413041, 0.0418189, 5.05017e-05, 0.000178746]
    - [0.2, 4.5, 5, 0.523599, 0.785398, 753, 703, -0.0508099, 0.0251543, 5.34113e-05, 0.000161927]
    - [0.2, 4.5, 5, 0.785398, 1.0472, 898, 556, -0.0425378, 0.0209311, 4.03329e-05, 0.00013707]
    - [0.2, 4.5, 5, 1.0472, 1.309, 919, 47, -0.0392028, 0.0200414, -1.09314e-05, 0.00011398]
    - [0.2, 4.5, 5, 1.309, 1.5708, 356, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 0, 0.261799, 462, 401, -0.0958938, 0.0351564, 7.0272e-05, 0.00015755]
    - [0.2, 5, 5.5, 0.261799, 0.523599, 522, 466, -0.0660956, 0.0539704, 5.78536e-05, 0.000158016]
    - [0.2, 5, 5.5, 0.523599, 0.785398, 710, 564, -0.067604, 0.0372768, 5.75971e-05, 0.000170922]
    - [0.2, 5, 5.5, 0.785398, 1.0472, 875, 259, -0.0643371, 0.0249525, 2.77154e-05, 0.000111902]
    - [0.2, 5, 5.5, 1.0472, 1.309, 908, 10, -0.0659523, 0.0299793, -4.03991e-05, 4.4831e-05]
    - [0.2, 5, 5.5, 1.309, 1.5708, 416, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 0, 0.261799, 521, 382, -0.111606, 0.0464365, 8.11512e-05, 0.000150486]
    - [0.2, 5.5, 6, 0.261799, 0.523599, 515, 323, -0.0941942, 0.0488338, 6.21401e-05, 0.000148374]
    - [0.2, 5.5, 6, 0.523599, 0.785398, 638, 252, -0.0900478, 0.03985, 4.60037e-05, 0.000157242]
    - [0.2, 5.5, 6, 0.785398, 1.0472, 827, 82, -0.0824797, 0.0271025, 1.82242e-05, 0.000139138]
    - [0.2, 5.5, 6, 1.0472, 1.309, 1087, 2, -0.110096, 0.000674736, 7.0734e-05, 8.73288e-07]
    - [0.2, 5.5, 6, 1.309, 1.5708, 364, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 0, 0.261799, 503, 211, -0.128352, 0.0513928, 5.98249e-05, 0.000166394]
    - [0.2, 6, 6.5, 0.261799, 0.523599, 502, 142, -0.100226, 0.0662093, 4.72352e-05, 0.000141497]
    - [0.2, 6, 6.5, 0.523599, 0.785398, 560, 81, -0.0939847, 0.0457472, 2.28898e-05, 0.000137549]
    - [0.2, 6, 6.5, 0.785398, 1.0472, 799, 8, -0.131118, 0.0311786, 2.13814e-06, 8.86221e-05]
    - [0.2, 6, 6.5, 1.0472, 1.309, 1112, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.309, 1.5708, 426, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 0, 0.261799, 588, 122, -0.138076, 0.0579872, 6.925e-05, 0.000145349]
    - [0.2, 6.5, 7, 0.261799, 0.523599, 515, 59, -0.129272, 0.0733724, 2.74911e-05, 0.000141359]
    - [0.2, 6.5, 7, 0.523599, 0.785398, 528, 18, -0.0715692, 0.0411227, 2.62762e-05, 0.000176824]
    - [0.2, 6.5, 7, 0.785398, 1.0472, 631, 1, -0.0352107, 0, 0.000167413, 0]
    - [0.2, 6.5, 7, 1.0472, 1.309, 1063, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.309, 1.5708, 391, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0, 0.261799, 554, 48, -0.136396, 0.062799, 8.2997e-05, 0.000151056]
    - [0.2, 7, 7.5, 0.261799, 0.523599, 437, 11, -0.128383, 0.0537995, 5.04565e-05, 0.000119885]
    - [0.2, 7, 7.5, 0.523599, 0.785398, 482, 3, -0.137897, 0.0225218, 0.000111813, 4.4934e-05]
    - [0.2, 7, 7.5, 0.785398, 1.0472, 547, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.0472, 1.309, 980, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.309, 1.5708, 382, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0, 0.261799, 479, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.261799, 0.523599, 399, 2, -0.108178, 0.0165614, -5.4708e-06, 1.87075e-05]
    - [0.2, 7.5, 8, 0.523599, 0.785398, 460, 2, -0.104369, 0.0201252, 7.35005e-05, 1.30329e-06]
    - [0.2, 7.5, 8, 0.785398, 1.0472, 523, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.0472, 1.309, 1064, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.309, 1.5708, 586, 0, 0, 0, 0, 0]
