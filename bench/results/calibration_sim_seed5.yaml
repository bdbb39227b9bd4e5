# Calibration of the planner's models, written by mptp_calibrate (issue 12
# item 4). config/belief.yaml includes a file like this one with its key
# `calibration`: motion, observation and sensing below then replace its
# hand-set values. The *_fit sections hold the intervals (99.9 %), the
# errors the models cannot represent, and the hand-set values beside.
# Regenerate with the command under provenance; do not edit the values.
provenance:
  tool: mptp_calibrate
  command: "/work/main/devel/lib/mptp/mptp_calibrate --recording /work/main/bench/out/calibration_sim_seed5 --out /work/main/bench/out/calibration_sim_seed5.yaml"
  input: "recording /work/main/bench/out/calibration_sim_seed5 (simulator in process: routine (execution::CalibrationDriver) with 4623 camera frames while moving, then 12000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 5)"
  date: "2026-12-22T05:37:35Z"
  duration: 4622.84  # [s] recorded
  runs: 1  # power-ups of the base, each with its own heading-rate bias
  segments: 400
  frames: 16623
  candidates: 17837  # (frame, tag) pairs that could have been seen
  detections: 6319
  unmatched_detections: 0
  detections_outside_candidates: 0  # left out
motion:
  alpha1: 9.77084e-07
  alpha2: 3.26616e-07
  alpha3: 7.25207e-08
  alpha4: 1.84964e-09
  heading_bias_stddev: 0.000379563  # [rad/s] across the 1 run(s)
motion_fit:
  segments: 400
  turns_on_spot: 64
  alpha1: {value: 9.77084e-07, stddev: 7.25131e-08, lower: 7.38478e-07, upper: 1.21569e-06}  # hand-set: 0.0001
  alpha2: {value: 3.26616e-07, stddev: 4.06637e-08, lower: 1.92811e-07, upper: 4.60421e-07}  # hand-set: 0.0001
  alpha3: {value: 7.25207e-08, stddev: 7.16657e-09, lower: 4.89389e-08, upper: 9.61025e-08}  # hand-set: 0.0025
  alpha4: {value: 1.84964e-09, stddev: 7.3075e-10, lower: 0, upper: 4.25419e-09}  # hand-set: 0.0005
  # Systematic errors W cannot represent (mean relative residuals):
  translation_scale: {value: -6.08305e-07, stddev: 1.62942e-05, lower: -5.42248e-05, upper: 5.30082e-05, significant: false}
  rotation_scale: {value: -4.93214e-05, stddev: 0.000118134, lower: -0.000438045, upper: 0.000339402, significant: false}
  heading_drift_rate: {value: -0.000316137, stddev: 3.41769e-06, lower: -0.000327383, upper: -0.000304891, significant: true}  # [rad/s] before the bias is removed
  # The heading-rate bias of each run (odometry minus truth, [rad/s]), fitted with
  # the alphas; its spread across runs is the EKF's prior (one run: |b|, a wide estimate).
  heading_bias_stddev: {value: 0.000379563, stddev: 0.000268391, lower: 0.000109046, upper: 0.605694}
  run_heading_bias:
    - {run: 0, segments: 400, bias: {value: -0.000379616, stddev: 6.33498e-06, lower: -0.000400461, upper: -0.00035877, significant: true}}
observation:
  sigma_r0: 5.93977e-05
  k_r: 0
  k_r2: 0.00100354  # [1/m]
  sigma_phi: 0.000168888
  range_bias0: 0.000989118  # [m] the EKF expects z = h(x) + bias
  range_bias_slope: -0.00367992  # [m/m]
  range_bias_quadratic: 0.00363533  # [1/m]
  range_bias_cubic: -0.00105428  # [1/m^2]
  bearing_bias: 4.16846e-05  # [rad]
  # The range bias's viewing-angle term in units of sigma_r(r), at |psi| = k step [rad]
  # (piecewise linear; the EKF adds it where the tag's facing is known):
  range_bias_by_viewing:
    step: 0.05
    values: [-0.850947, -0.951078, -0.46225, -0.249694, -0.0557822, -0.0984383, 0.143782, 0.173908, 0.092793, 0.268389, 0.0107393, 0.062314, 0.168598, 0.180182, 0.0218917, 0.174376, 0.193644, 0.225633, 0.201232, 0.171235, 0.212457, 0.205488, 0.195311, 0.156187, 0.147713, 0.123164, -0.0250008]
  # The parts of the error that frames of one tag share (fraction of Q's variance,
  # correlation exp(-d / length) over the view distance d [m]); the EKF carries them per tag:
  shared:
    range_fast: {fraction: 0.666351, length: 0.000108138}
    range_slow: {fraction: 0.126224, length: 0.42515}
    bearing_fast: {fraction: 0.848805, length: 0.000100853}
    bearing_slow: {fraction: 0.0511011, length: 3.92308}
sensing:  # detection envelope at rate 0.9 of the 0.2 m tags
  tag_size: 0.2
  range_min: 0
  range_max: 6
  fov: 1.1168
  max_viewing_angle: 1.396
observation_fit:
  detections_used: 5106  # inside the envelope, outliers removed
  outliers: 0
  sigma_r0: {value: 5.93977e-05, stddev: 3.82297e-05, lower: 0, upper: 0.000185194}  # hand-set: 0.02
  k_r: {value: 0, stddev: 7.81846e-05, lower: 0, upper: 0.000257268}  # hand-set: 0.02
  k_r2: {value: 0.00100354, stddev: 2.84183e-05, lower: 0.000910028, upper: 0.00109705}  # [1/m] hand-set: 0
  sigma_phi: {value: 0.000168888, stddev: 1.67125e-06, lower: 0.000163388, upper: 0.000174387}  # hand-set: 0.0175
  # Biases Q cannot represent: range error = bias0 + bias_slope r + bias_quadratic r^2
  # + bias_cubic r^3.
  range_bias0: {value: 0.000989118, stddev: 8.67847e-05, lower: 0.000703551, upper: 0.00127469, significant: true}  # [m]
  range_bias_slope: {value: -0.00367992, stddev: 0.000239489, lower: -0.00446796, upper: -0.00289188, significant: true}  # [m/m]
  range_bias_quadratic: {value: 0.00363533, stddev: 0.000168044, lower: 0.00308237, upper: 0.00418828, significant: true}  # [1/m]
  range_bias_cubic: {value: -0.00105428, stddev: 3.03794e-05, lower: -0.00115425, upper: -0.000954318, significant: true}  # [1/m^2]
  bearing_bias: {value: 4.16846e-05, stddev: 2.36351e-06, lower: 3.39074e-05, upper: 4.94618e-05, significant: true}  # [rad]
  # The r^2 terms of the range model, each by likelihood ratio against the linear form,
  # and the bias's r^3 term against the quadratic bias (in the model above when significant):
  quadratic_terms:
    - {quantity: range_bias, term: "r^2", coefficient: {value: -0.0039868, stddev: 7.05785e-05, lower: -0.00421904, upper: -0.00375456}, lr_statistic: 2478.75, significant: true}
    - {quantity: range_sigma, term: "r^2", coefficient: {value: 0.00141429, stddev: 3.74312e-05, lower: 0.00129112, upper: 0.00153746}, lr_statistic: 4956.6, significant: true}
    - {quantity: range_bias, term: "r^3", coefficient: {value: -0.00109052, stddev: 3.11149e-05, lower: -0.0011929, upper: -0.000988131}, lr_statistic: 1099.39, significant: true}
  # The range residual by viewing angle in units of sigma_r (least squares on hat functions
  # of |psi|, alternated with the polynomial; jackknife intervals over the (run, tag) groups);
  # in the model when max |value| / stddev exceeds the Bonferroni-corrected quantile:
  range_bias_by_viewing:
    step: 0.05  # [rad]
    max_z: 6.10548
    threshold: 4.14164
    significant: true
    knots:  # [|psi|, detections (hat weights), value, stddev, lower, upper]
      - [0, 116, -0.850947, 0.277716, -1.76478, 0.0628854]
      - [0.05, 237, -0.951078, 0.155774, -1.46366, -0.438498]
      - [0.1, 243, -0.46225, 0.0892304, -0.755865, -0.168634]
      - [0.15, 243, -0.249694, 0.106763, -0.601001, 0.101613]
      - [0.2, 310, -0.0557822, 0.254927, -0.894626, 0.783062]
      - [0.25, 295, -0.0984383, 0.12679, -0.515643, 0.318766]
      - [0.3, 271, 0.143782, 0.129217, -0.281411, 0.568975]
      - [0.35, 227, 0.173908, 0.145298, -0.304199, 0.652016]
      - [0.4, 251, 0.092793, 0.134914, -0.351146, 0.536732]
      - [0.45, 228, 0.268389, 0.258575, -0.582459, 1.11924]
      - [0.5, 254, 0.0107393, 0.0554716, -0.171791, 0.19327]
      - [0.55, 256, 0.062314, 0.109686, -0.298611, 0.423239]
      - [0.6, 233, 0.168598, 0.10977, -0.192605, 0.529801]
      - [0.65, 224, 0.180182, 0.0642963, -0.031387, 0.391751]
      - [0.7, 198, 0.0218917, 0.065464, -0.193519, 0.237303]
      - [0.75, 213, 0.174376, 0.0443391, 0.0284767, 0.320275]
      - [0.8, 173, 0.193644, 0.04356, 0.0503083, 0.336979]
      - [0.85, 196, 0.225633, 0.0494785, 0.0628225, 0.388443]
      - [0.9, 165, 0.201232, 0.0442934, 0.0554829, 0.34698]
      - [0.95, 157, 0.171235, 0.0475927, 0.0146296, 0.32784]
      - [1, 145, 0.212457, 0.0542829, 0.0338379, 0.391077]
      - [1.05, 110, 0.205488, 0.0450099, 0.057382, 0.353595]
      - [1.1, 112, 0.195311, 0.0757364, -0.053902, 0.444523]
      - [1.15, 79, 0.156187, 0.0931856, -0.150442, 0.462817]
      - [1.2, 60, 0.147713, 0.11499, -0.230665, 0.526091]
      - [1.25, 61, 0.123164, 0.11936, -0.269593, 0.515922]
      - [1.3, 41, -0.0250008, 0.132054, -0.45953, 0.409528]
      - [1.35, 8, 0.014693, 0.25959, -0.839494, 0.86888]
      - [1.4, 1, -1.82833, 3.12497, -12.1111, 8.45446]
  # Extra sigma terms, by likelihood ratio against the fitted form (reported, not modelled):
  effects:
    - {quantity: range, term: "r*(sec(psi)-1)", coefficient: {value: -0.000214654, stddev: 6.58983e-06, lower: -0.000236338, upper: -0.00019297}, lr_statistic: 322.971, significant: true}
    - {quantity: bearing, term: "r", coefficient: {value: -1.36521e-05, stddev: 1.22686e-06, lower: -1.76891e-05, upper: -9.61511e-06}, lr_statistic: 156.625, significant: true}
    - {quantity: bearing, term: "sec(psi)-1", coefficient: {value: -2.59314e-05, stddev: 2.59272e-06, lower: -3.44628e-05, upper: -1.73999e-05}, lr_statistic: 104.321, significant: true}
  # Frames of one tag from the same true geometry (observation stops of several frames):
  # the correlation of their normalised errors is the part of Q's variance the frames share
  # (a function of the geometry, not drawn afresh per frame; the EKF takes frames as independent).
  repeats:
    pairs: 1629
    range_correlation: {value: 0.787227, stddev: 0.00943051, lower: 0.754144, upper: 0.816325}
    bearing_correlation: {value: 0.894645, stddev: 0.00495019, lower: 0.877116, upper: 0.909794}
    frame_sigma_r0: {value: 2.48549e-09, stddev: 2.43776e-05, lower: 0, upper: 8.02175e-05}  # the per-frame part alone
    frame_k_r: {value: 0, stddev: 5.43188e-05, lower: 0, upper: 0.000178737}
    frame_k_r2: {value: 0.000440007, stddev: 2.08965e-05, lower: 0.000371246, upper: 0.000508767}  # [1/m]
    frame_sigma_phi: {value: 4.79197e-05, stddev: 8.39534e-07, lower: 4.51572e-05, upper: 5.06822e-05}
  # The sharing as rho0 exp(-d / L) in the view distance d between consecutive detections of
  # one tag (belief::viewDistance), by maximum likelihood; L's interval from the profile likelihood:
  correlation_length:
    pairs: 3282
    range_rho0: {value: 0.816835, stddev: 0.00653336, lower: 0.793668, upper: 0.836664}
    range_length: {value: 0.00157446, stddev: 0.000673067, lower: 0.001, upper: 0.00542949}  # [m] censored: a bound at the searched edge (1 mm, 20 m)
    bearing_rho0: {value: 0.922721, stddev: 0.00275286, lower: 0.912956, upper: 0.931073}
    bearing_length: {value: 0.00108603, stddev: 0.00138012, lower: 0.001, upper: 0.0100826}  # [m] censored: a bound at the searched edge (1 mm, 20 m)
  # The sharing as two Gauss-Markov components in the view distance d (the EKF's model):
  # rho(d) = a_fast exp(-d / L_fast) + a_slow exp(-d / L_slow), over every pair of one tag's
  # detections in one run, least squares on the binned correlations; intervals by the
  # delete-one jackknife over the (run, tag) groups:
  shared_components:
    groups: 8
    pairs: 1670440
    range_fast: {fraction: {value: 0.666351, stddev: 0.132759, lower: 0.229504, upper: 1}, length: {value: 0.000108138, stddev: 4.02088e-05, lower: 3.18138e-05, upper: 0.000367573}}
    range_slow: {fraction: {value: 0.126224, stddev: 0.112612, lower: 0, upper: 0.496776}, length: {value: 0.42515, stddev: 0.564708, lower: 0.00537513, upper: 33.6276}}
    range_rms_residual: 0.0282401
    bearing_fast: {fraction: {value: 0.848805, stddev: 0.0993103, lower: 0.522022, upper: 1}, length: {value: 0.000100853, stddev: 6.5319e-05, lower: 1.19713e-05, upper: 0.000849648}}
    bearing_slow: {fraction: {value: 0.0511011, stddev: 0.102485, lower: 0, upper: 0.388331}, length: {value: 3.92308, stddev: 13.4946, lower: 4.76374e-05, upper: 323078}}
    bearing_rms_residual: 0.0266725
  correlation_by_view_distance:  # every pair of one tag in one run: [lo, hi, pairs, range, bearing]
    - [0, 0.0001, 1623, 0.792468, 0.89976]
    - [0.0001, 0.000177828, 0, 0, 0]
    - [0.000177828, 0.000316228, 0, 0, 0]
    - [0.000316228, 0.000562341, 0, 0, 0]
    - [0.000562341, 0.001, 0, 0, 0]
    - [0.001, 0.00177828, 6, 0, 0]
    - [0.00177828, 0.00316228, 6, 0, 0]
    - [0.00316228, 0.00562341, 4, 0, 0]
    - [0.00562341, 0.01, 20, 0.102722, -0.148875]
    - [0.01, 0.0177828, 46, -0.167713, 0.0998878]
    - [0.0177828, 0.0316228, 129, -0.00354413, 0.0938579]
    - [0.0316228, 0.0562341, 211, 0.279973, 0.193038]
    - [0.0562341, 0.1, 688, 0.105051, 0.174172]
    - [0.1, 0.177828, 2767, 0.128568, 0.0540058]
    - [0.177828, 0.316228, 11537, 0.0432992, 0.0360417]
    - [0.316228, 0.562341, 44513, 0.0332323, 0.0296944]
    - [0.562341, 1, 149770, 0.034146, 0.0336291]
    - [1, 1.77828, 422981, 0.0140294, 0.0259135]
    - [1.77828, 3.16228, 736916, 0.0144576, 0.0216115]
    - [3.16228, 5.62341, 299223, 0.0242555, 0.0400299]
    - [5.62341, 10, 0, 0, 0]
    - [10, .inf, 0, 0, 0]
  # Consecutive detections of one tag: their error correlation by their view distance
  # (belief::viewDistance) [lo, hi) m (0 when < 20 pairs):
  correlation_by_displacement:  # [lo, hi, pairs, range, bearing]
    - [0, 0.005, 1630, 0.78693, 0.894704]
    - [0.005, 0.05, 129, 0.0210064, 0.130021]
    - [0.05, 0.15, 309, 0.10386, 0.163343]
    - [0.15, 0.3, 427, 0.194034, 0.126132]
    - [0.3, 0.6, 709, 0.172567, 0.0995513]
    - [0.6, 1.2, 15, 0, 0]
  envelopes:  # hand-set (derived from belief.yaml's camera): range_min 0.175, range_max 3.5, fov 1.09479, max_viewing_angle 1.0472
    - tag_size: 0.2
      range_min: 0  # censored: no closer data
      range_max: 6
      fov: 1.1168
      max_viewing_angle: 1.396  # censored
      samples: 17837
      inside: 5233
      rate_inside: {value: 0.975731, stddev: 0.00212724, lower: 0.968731, upper: 0.982731}
      rate_outside: {value: 0.0962393, stddev: 0.00262693, lower: 0.0875953, upper: 0.104883}
  undetermined:  # tag sizes whose envelope the data cannot place (left out of the fit)
  # [tag_size, range_lo, range_hi, viewing_lo, viewing_hi, candidates, detections,
  #  range_error_mean, range_error_std, bearing_error_mean, bearing_error_std],
  # over the candidates inside the field of view beyond range_min:
  cells:
    - [0.2, 0, 0.5, 0, 0.261799, 29, 29, -4.07584e-05, 8.7123e-05, 1.13318e-05, 0.000169979]
    - [0.2, 0, 0.5, 0.261799, 0.523599, 26, 26, -7.16666e-05, 6.07014e-05, 3.46925e-05, 7.766e-05]
    - [0.2, 0, 0.5, 0.523599, 0.785398, 16, 16, -2.71159e-05, 4.97711e-05, -6.93269e-08, 8.8586e-05]
    - [0.2, 0, 0.5, 0.785398, 1.0472, 13, 13, -3.14225e-05, 6.1998e-05, -3.13916e-05, 9.06582e-05]
    - [0.2, 0.5, 1, 0, 0.261799, 130, 130, -0.000176711, 0.000899818, 3.40755e-06, 0.000502807]
    - [0.2, 0.5, 1, 0.261799, 0.523599, 113, 113, -5.60228e-05, 0.000249468, 2.89181e-05, 0.000147405]
    - [0.2, 0.5, 1, 0.523599, 0.785398, 106, 106, -3.50433e-05, 0.000232678, 7.25872e-06, 0.000140128]
    - [0.2, 0.5, 1, 0.785398, 1.0472, 108, 108, -1.35181e-05, 0.000186949, 2.01075e-05, 0.000119028]
    - [0.2, 0.5, 1, 1.0472, 1.309, 61, 61, 5.79433e-05, 0.000267872, 2.487e-05, 0.000131042]
    - [0.2, 0.5, 1, 1.309, 1.5708, 2, 2, -0.000446442, 0.000695219, 0.00015315, 1.83084e-05]
    - [0.2, 1, 1.5, 0, 0.261799, 124, 123, -0.000640506, 0.0011781, 2.31231e-05, 0.000149792]
    - [0.2, 1, 1.5, 0.261799, 0.523599, 135, 135, -0.000192606, 0.000891028, 2.35682e-05, 0.000129316]
    - [0.2, 1, 1.5, 0.523599, 0.785398, 135, 135, -1.85707e-05, 0.000418762, 2.80278e-05, 0.00010925]
    - [0.2, 1, 1.5, 0.785398, 1.0472, 117, 117, 6.53703e-05, 0.000504784, 1.68368e-05, 0.000129024]
    - [0.2, 1, 1.5, 1.0472, 1.309, 138, 138, 5.2981e-05, 0.000710324, 2.16487e-05, 0.000119966]
    - [0.2, 1, 1.5, 1.309, 1.5708, 34, 31, 2.83762e-05, 0.00115675, 9.82572e-05, 0.000153425]
    - [0.2, 1.5, 2, 0, 0.261799, 133, 132, -0.00170227, 0.00316567, 3.94901e-05, 0.000139556]
    - [0.2, 1.5, 2, 0.261799, 0.523599, 107, 107, -0.000714745, 0.0020552, 5.7184e-05, 0.000157809]
    - [0.2, 1.5, 2, 0.523599, 0.785398, 151, 149, 7.25578e-05, 0.000863898, 2.29163e-05, 0.000133321]
    - [0.2, 1.5, 2, 0.785398, 1.0472, 146, 145, 0.000199857, 0.00073176, 3.28991e-06, 0.000110631]
    - [0.2, 1.5, 2, 1.0472, 1.309, 145, 144, 0.000142609, 0.00135273, 3.21533e-05, 0.000135521]
    - [0.2, 1.5, 2, 1.309, 1.5708, 50, 28, 0.000544655, 0.00239784, 0.000112875, 0.000171888]
    - [0.2, 2, 2.5, 0, 0.261799, 151, 148, -0.00255403, 0.00690195, 5.72991e-05, 0.000149152]
    - [0.2, 2, 2.5, 0.261799, 0.523599, 159, 156, -0.00128916, 0.00425973, 1.79534e-05, 0.00027707]
    - [0.2, 2, 2.5, 0.523599, 0.785398, 151, 149, 8.03336e-07, 0.00192962, 4.27182e-05, 0.000198317]
    - [0.2, 2, 2.5, 0.785398, 1.0472, 146, 145, 1.39712e-05, 0.00134595, 2.35051e-05, 0.000135347]
    - [0.2, 2, 2.5, 1.0472, 1.309, 118, 113, 0.000540137, 0.00213196, 3.11342e-05, 0.000145521]
    - [0.2, 2, 2.5, 1.309, 1.5708, 74, 9, 0.000112099, 0.00269309, 0.000238129, 0.000107312]
    - [0.2, 2.5, 3, 0, 0.261799, 161, 159, -0.00547781, 0.0118268, 6.85801e-05, 0.000159949]
    - [0.2, 2.5, 3, 0.261799, 0.523599, 175, 172, -0.00111052, 0.00758678, 5.53427e-05, 0.000184419]
    - [0.2, 2.5, 3, 0.523599, 0.785398, 112, 110, -0.00176193, 0.00472091, 4.31556e-05, 0.000110164]
    - [0.2, 2.5, 3, 0.785398, 1.0472, 154, 150, -0.000777304, 0.00233353, 4.15967e-05, 0.000125204]
    - [0.2, 2.5, 3, 1.0472, 1.309, 146, 93, 0.000102203, 0.00282012, 5.53306e-05, 0.000158463]
    - [0.2, 2.5, 3, 1.309, 1.5708, 60, 2, 0.00527916, 0.00027059, 1.11382e-05, 2.50338e-05]
    - [0.2, 3, 3.5, 0, 0.261799, 158, 153, -0.0137804, 0.0163991, 5.39865e-05, 0.00015897]
    - [0.2, 3, 3.5, 0.261799, 0.523599, 167, 161, -0.0061167, 0.012163, 5.9288e-05, 0.000133552]
    - [0.2, 3, 3.5, 0.523599, 0.785398, 145, 144, -0.00676042, 0.00660703, 6.52149e-05, 0.000134921]
    - [0.2, 3, 3.5, 0.785398, 1.0472, 141, 140, -0.00479901, 0.00475769, 2.66558e-05, 0.000167168]
    - [0.2, 3, 3.5, 1.0472, 1.309, 113, 62, -0.00257119, 0.00423448, 4.42136e-05, 0.000128438]
    - [0.2, 3, 3.5, 1.309, 1.5708, 58, 0, 0, 0, 0, 0]
    - [0.2, 3.5, 4, 0, 0.261799, 169, 164, -0.0226697, 0.0201447, 4.30088e-05, 0.000126769]
    - [0.2, 3.5, 4, 0.261799, 0.523599, 123, 116, -0.0112311, 0.0273139, 5.37102e-05, 0.000184974]
    - [0.2, 3.5, 4, 0.523599, 0.785398, 158, 155, -0.013963, 0.00892768, 8.67041e-05, 0.000129292]
    - [0.2, 3.5, 4, 0.785398, 1.0472, 155, 155, -0.0147491, 0.00919198, 4.34348e-05, 0.000148274]
    - [0.2, 3.5, 4, 1.0472, 1.309, 126, 43, -0.00699258, 0.00881746, 5.07192e-05, 0.000119953]
    - [0.2, 3.5, 4, 1.309, 1.5708, 61, 0, 0, 0, 0, 0]
    - [0.2, 4, 4.5, 0, 0.261799, 163, 152, -0.0406112, 0.0255993, 6.11423e-05, 0.000145062]
    - [0.2, 4, 4.5, 0.261799, 0.523599, 138, 133, -0.0219879, 0.0351731, 6.82264e-05, 0.000155276]
    - [0.2, 4, 4.5, 0.523599, 0.785398, 135, 129, -0.0279692, 0.0175926, 5.26652e-05, 0.000128415]
    - [0.2, 4, 4.5, 0.785398, 1.0472, 132, 120, -0.0262603, 0.0136139, 4.83815e-05, 0.00014208]
    - [0.2, 4, 4.5, 1.0472, 1.309, 137, 25, -0.0172448, 0.0139883, 3.02383e-05, 0.00013888]
    - [0.2, 4, 4.5, 1.309, 1.5708, 67, 0, 0, 0, 0, 0]
    - [0.2, 4.5, 5, 0, 0.261799, 91, 84, -0.0599431, 0.0341571, 8.40818e-05, 0.000123206]
    - [0.2, 4.5, 5, 0.261799, 0.523599, 102, 97, -0.0456439, 0.0323098, 5.51118e-05, 0.000171738]
    - [0.2, 4.5, 5, 0.523599, 0.785398, 112, 104, -0.0473482, 0.0243785, 4.83534e-05, 0.000145245]
    - [0.2, 4.5, 5, 0.785398, 1.0472, 167, 112, -0.0415785, 0.0229335, 2.67755e-05, 0.000136733]
    - [0.2, 4.5, 5, 1.0472, 1.309, 161, 7, -0.0547328, 0.019865, -5.84059e-06, 0.000113083]
    - [0.2, 4.5, 5, 1.309, 1.5708, 68, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 0, 0.261799, 63, 50, -0.109808, 0.0297085, 8.30867e-05, 0.000115017]
    - [0.2, 5, 5.5, 0.261799, 0.523599, 90, 86, -0.0697088, 0.0488652, 6.52537e-05, 0.000171342]
    - [0.2, 5, 5.5, 0.523599, 0.785398, 106, 92, -0.0743699, 0.0364624, 0.000105793, 0.000176684]
    - [0.2, 5, 5.5, 0.785398, 1.0472, 151, 51, -0.0607252, 0.0236445, 4.55158e-05, 0.000134288]
    - [0.2, 5, 5.5, 1.0472, 1.309, 124, 3, -0.0781175, 0.0157768, -8.78665e-06, 3.66444e-05]
    - [0.2, 5, 5.5, 1.309, 1.5708, 62, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 0, 0.261799, 77, 53, -0.0934588, 0.0470709, 5.51235e-05, 0.000146469]
    - [0.2, 5.5, 6, 0.261799, 0.523599, 100, 63, -0.102169, 0.0456592, 3.43908e-05, 0.000141743]
    - [0.2, 5.5, 6, 0.523599, 0.785398, 82, 38, -0.0899115, 0.0475004, 5.47351e-05, 0.000113505]
    - [0.2, 5.5, 6, 0.785398, 1.0472, 167, 14, -0.0738651, 0.0282882, 4.20156e-05, 0.000124494]
    - [0.2, 5.5, 6, 1.0472, 1.309, 207, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 1.309, 1.5708, 67, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 0, 0.261799, 75, 37, -0.1311, 0.0572573, 4.2559e-05, 0.000145064]
    - [0.2, 6, 6.5, 0.261799, 0.523599, 107, 30, -0.105049, 0.0517175, 2.44284e-05, 0.000120151]
    - [0.2, 6, 6.5, 0.523599, 0.785398, 98, 14, -0.0847869, 0.0360059, 5.69709e-05, 9.27405e-05]
    - [0.2, 6, 6.5, 0.785398, 1.0472, 117, 1, -0.16128, 0, 9.72772e-05, 0]
    - [0.2, 6, 6.5, 1.0472, 1.309, 181, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.309, 1.5708, 69, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 0, 0.261799, 105, 20, -0.150824, 0.0485677, 5.32538e-05, 0.000135656]
    - [0.2, 6.5, 7, 0.261799, 0.523599, 93, 14, -0.134127, 0.0488008, -2.00042e-05, 0.000151327]
    - [0.2, 6.5, 7, 0.523599, 0.785398, 114, 5, -0.0368791, 0.0540238, -1.29139e-05, 5.72082e-05]
    - [0.2, 6.5, 7, 0.785398, 1.0472, 119, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.0472, 1.309, 183, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.309, 1.5708, 64, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0, 0.261799, 90, 9, -0.174088, 0.0452579, 0.000103047, 0.000108153]
    - [0.2, 7, 7.5, 0.261799, 0.523599, 66, 3, -0.0744678, 0.0246469, 0.000155739, 6.31684e-05]
    - [0.2, 7, 7.5, 0.523599, 0.785398, 103, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0.785398, 1.0472, 79, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.0472, 1.309, 189, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.309, 1.5708, 57, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0, 0.261799, 81, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.261799, 0.523599, 55, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.523599, 0.785398, 67, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.785398, 1.0472, 91, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.0472, 1.309, 193, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.309, 1.5708, 90, 0, 0, 0, 0, 0]
