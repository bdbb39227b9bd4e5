# Calibration of the planner's models, written by mptp_calibrate (issue 12
# item 4). config/belief.yaml includes a file like this one with its key
# `calibration`: motion, observation and sensing below then replace its
# hand-set values. The *_fit sections hold the intervals (99.9 %), the
# errors the models cannot represent, and the hand-set values beside.
# Regenerate with the command under provenance; do not edit the values.
provenance:
  tool: mptp_calibrate
  command: "/work/main/devel/lib/mptp/mptp_calibrate --recording /work/main/bench/out/calibration_sim_seed1 --out /work/main/bench/out/calibration_sim_seed1.yaml"
  input: "recording /work/main/bench/out/calibration_sim_seed1 (simulator in process: routine (execution::CalibrationDriver) with 4564 camera frames while moving, then 12000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 1)"
  date: "2026-12-22T05:37:28Z"
  duration: 4563.59  # [s] recorded
  runs: 1  # power-ups of the base, each with its own heading-rate bias
  segments: 400
  frames: 16564
  candidates: 17526  # (frame, tag) pairs that could have been seen
  detections: 6285
  unmatched_detections: 0
  detections_outside_candidates: 0  # left out
motion:
  alpha1: 4.13845e-07
  alpha2: 3.49644e-07
  alpha3: 1.69199e-07
  alpha4: 1e-12
  heading_bias_stddev: 0.000554829  # [rad/s] across the 1 run(s)
motion_fit:
  segments: 400
  turns_on_spot: 81
  alpha1: {value: 4.13845e-07, stddev: 3.63692e-08, lower: 2.94171e-07, upper: 5.33519e-07}  # hand-set: 0.0001
  alpha2: {value: 3.49644e-07, stddev: 3.63704e-08, lower: 2.29966e-07, upper: 4.69322e-07}  # hand-set: 0.0001
  alpha3: {value: 1.69199e-07, stddev: 1.49216e-08, lower: 1.20099e-07, upper: 2.18299e-07}  # hand-set: 0.0025
  alpha4: {value: 1e-12, stddev: 8.62342e-10, lower: 0, upper: 2.83856e-09}  # hand-set: 0.0005
  # Systematic errors W cannot represent (mean relative residuals):
  translation_scale: {value: 4.15889e-06, stddev: 2.25908e-05, lower: -7.01767e-05, upper: 7.84945e-05, significant: false}
  rotation_scale: {value: 0.00011209, stddev: 0.000101814, lower: -0.000222932, upper: 0.000447112, significant: false}
  heading_drift_rate: {value: -0.000534399, stddev: 3.61965e-06, lower: -0.000546309, upper: -0.000522488, significant: true}  # [rad/s] before the bias is removed
  # The heading-rate bias of each run (odometry minus truth, [rad/s]), fitted with
  # the alphas; its spread across runs is the EKF's prior (one run: |b|, a wide estimate).
  heading_bias_stddev: {value: 0.000554829, stddev: 0.000392323, lower: 0.000159399, upper: 0.885379}
  run_heading_bias:
    - {run: 0, segments: 400, bias: {value: -0.000554834, stddev: 2.40205e-06, lower: -0.000562738, upper: -0.00054693, significant: true}}
observation:
  sigma_r0: 0.000219556
  k_r: 0
  k_r2: 0.00104694  # [1/m]
  sigma_phi: 0.000301463
  range_bias0: 0.00125946  # [m] the EKF expects z = h(x) + bias
  range_bias_slope: -0.00446046  # [m/m]
  range_bias_quadratic: 0.0042508  # [1/m]
  range_bias_cubic: -0.00118286  # [1/m^2]
  bearing_bias: 3.70941e-05  # [rad]
  # The range bias's viewing-angle term in units of sigma_r(r), at |psi| = k step [rad]
  # (piecewise linear; the EKF adds it where the tag's facing is known):
  range_bias_by_viewing:
    step: 0.05
    values: [-0.844395, -0.533071, -0.512132, -0.392476, -0.0257415, 0.108819, 0.292266, 0.276321, -0.00426051, -0.105725, 0.3346, -0.00628465, 0.162257, 0.0469928, 0.112436, 0.10408, 0.157907, 0.232129, 0.159812, 0.17021, 0.215215, 0.0976276, 0.0596055, 0.0946396, 0.00210093, 0.0221683]
  # The parts of the error that frames of one tag share (fraction of Q's variance,
  # correlation exp(-d / length) over the view distance d [m]); the EKF carries them per tag:
  shared:
    range_fast: {fraction: 0.638618, length: 0.000106722}
    range_slow: {fraction: 0.166932, length: 0.190397}
    bearing_fast: {fraction: 0.82448, length: 0.00943341}
    bearing_slow: {fraction: 0.152016, length: 0.0307023}
sensing:  # detection envelope at rate 0.9 of the 0.2 m tags
  tag_size: 0.2
  range_min: 0
  range_max: 5.5
  fov: 1.1168
  max_viewing_angle: 1.396
observation_fit:
  detections_used: 4765  # inside the envelope, outliers removed
  outliers: 0
  sigma_r0: {value: 0.000219556, stddev: 5.09142e-05, lower: 5.20215e-05, upper: 0.000387091}  # hand-set: 0.02
  k_r: {value: 0, stddev: 9.74186e-05, lower: 0, upper: 0.000320558}  # hand-set: 0.02
  k_r2: {value: 0.00104694, stddev: 3.4605e-05, lower: 0.000933073, upper: 0.00116081}  # [1/m] hand-set: 0
  sigma_phi: {value: 0.000301463, stddev: 3.08807e-06, lower: 0.000291301, upper: 0.000311624}  # hand-set: 0.0175
  # Biases Q cannot represent: range error = bias0 + bias_slope r + bias_quadratic r^2
  # + bias_cubic r^3.
  range_bias0: {value: 0.00125946, stddev: 0.000115171, lower: 0.000880488, upper: 0.00163844, significant: true}  # [m]
  range_bias_slope: {value: -0.00446046, stddev: 0.000308355, lower: -0.00547511, upper: -0.00344581, significant: true}  # [m/m]
  range_bias_quadratic: {value: 0.0042508, stddev: 0.000214482, lower: 0.00354505, upper: 0.00495656, significant: true}  # [1/m]
  range_bias_cubic: {value: -0.00118286, stddev: 3.93636e-05, lower: -0.00131239, upper: -0.00105334, significant: true}  # [1/m^2]
  bearing_bias: {value: 3.70941e-05, stddev: 4.36719e-06, lower: 2.27237e-05, upper: 5.14644e-05, significant: true}  # [rad]
  # The r^2 terms of the range model, each by likelihood ratio against the linear form,
  # and the bias's r^3 term against the quadratic bias (in the model above when significant):
  quadratic_terms:
    - {quantity: range_bias, term: "r^2", coefficient: {value: -0.00364907, stddev: 7.26686e-05, lower: -0.00388819, upper: -0.00340996}, lr_statistic: 2023.87, significant: true}
    - {quantity: range_sigma, term: "r^2", coefficient: {value: 0.00141818, stddev: 4.20995e-05, lower: 0.00127965, upper: 0.00155671}, lr_statistic: 3975.94, significant: true}
    - {quantity: range_bias, term: "r^3", coefficient: {value: -0.00123075, stddev: 4.0169e-05, lower: -0.00136292, upper: -0.00109857}, lr_statistic: 856.822, significant: true}
  # The range residual by viewing angle in units of sigma_r (least squares on hat functions
  # of |psi|, alternated with the polynomial; jackknife intervals over the (run, tag) groups);
  # in the model when max |value| / stddev exceeds the Bonferroni-corrected quantile:
  range_bias_by_viewing:
    step: 0.05  # [rad]
    max_z: 15.6206
    threshold: 4.14164
    significant: true
    knots:  # [|psi|, detections (hat weights), value, stddev, lower, upper]
      - [0, 139, -0.844395, 0.191536, -1.47465, -0.214141]
      - [0.05, 238, -0.533071, 0.297293, -1.51132, 0.44518]
      - [0.1, 224, -0.512132, 0.0327857, -0.620014, -0.40425]
      - [0.15, 229, -0.392476, 0.131303, -0.824534, 0.0395814]
      - [0.2, 256, -0.0257415, 0.167427, -0.576663, 0.52518]
      - [0.25, 248, 0.108819, 0.122461, -0.294144, 0.511781]
      - [0.3, 232, 0.292266, 0.14855, -0.196543, 0.781075]
      - [0.35, 239, 0.276321, 0.0806277, 0.0110137, 0.541629]
      - [0.4, 254, -0.00426051, 0.0520568, -0.175555, 0.167034]
      - [0.45, 254, -0.105725, 0.0925494, -0.410261, 0.198812]
      - [0.5, 192, 0.3346, 0.185218, -0.274867, 0.944066]
      - [0.55, 215, -0.00628465, 0.0775789, -0.26156, 0.248991]
      - [0.6, 214, 0.162257, 0.0808082, -0.103645, 0.428158]
      - [0.65, 221, 0.0469928, 0.0844521, -0.230899, 0.324885]
      - [0.7, 231, 0.112436, 0.0464133, -0.040288, 0.265161]
      - [0.75, 237, 0.10408, 0.0474042, -0.0519044, 0.260065]
      - [0.8, 168, 0.157907, 0.0505646, -0.00847686, 0.324291]
      - [0.85, 159, 0.232129, 0.0489283, 0.0711293, 0.393129]
      - [0.9, 136, 0.159812, 0.0831881, -0.11392, 0.433545]
      - [0.95, 127, 0.17021, 0.0292572, 0.0739386, 0.266482]
      - [1, 150, 0.215215, 0.0351817, 0.0994487, 0.330981]
      - [1.05, 97, 0.0976276, 0.0808256, -0.168331, 0.363586]
      - [1.1, 89, 0.0596055, 0.0392665, -0.069602, 0.188813]
      - [1.15, 80, 0.0946396, 0.0432598, -0.0477081, 0.236987]
      - [1.2, 61, 0.00210093, 0.0942143, -0.307914, 0.312116]
      - [1.25, 44, 0.0221683, 0.129566, -0.404172, 0.448509]
      - [1.3, 21, -0.0796287, 0.196967, -0.727755, 0.568497]
      - [1.35, 6, 0.269314, 0.604572, -1.72005, 2.25867]
      - [1.4, 0, 11.721, 12.1591, -28.2889, 51.7309]
  # Extra sigma terms, by likelihood ratio against the fitted form (reported, not modelled):
  effects:
    - {quantity: range, term: "r*(sec(psi)-1)", coefficient: {value: -0.000274637, stddev: 1.74798e-05, lower: -0.000332154, upper: -0.000217119}, lr_statistic: 337.569, significant: true}
    - {quantity: bearing, term: "r", coefficient: {value: -6.52241e-05, stddev: 1.78442e-06, lower: -7.10957e-05, upper: -5.93524e-05}, lr_statistic: 1570.44, significant: true}
    - {quantity: bearing, term: "sec(psi)-1", coefficient: {value: -6.81229e-05, stddev: 3.91118e-06, lower: -8.09928e-05, upper: -5.52531e-05}, lr_statistic: 425.639, significant: true}
  # Frames of one tag from the same true geometry (observation stops of several frames):
  # the correlation of their normalised errors is the part of Q's variance the frames share
  # (a function of the geometry, not drawn afresh per frame; the EKF takes frames as independent).
  repeats:
    pairs: 1523
    range_correlation: {value: 0.795994, stddev: 0.00939779, lower: 0.762927, upper: 0.824907}
    bearing_correlation: {value: 0.974834, stddev: 0.00127476, lower: 0.970275, upper: 0.978701}
    frame_sigma_r0: {value: 2.27318e-09, stddev: 2.07201e-05, lower: 0, upper: 6.81823e-05}  # the per-frame part alone
    frame_k_r: {value: 0, stddev: 5.23754e-05, lower: 0, upper: 0.000172343}
    frame_k_r2: {value: 0.000483176, stddev: 2.24232e-05, lower: 0.000409391, upper: 0.00055696}  # [1/m]
    frame_sigma_phi: {value: 5.34876e-05, stddev: 9.69143e-07, lower: 5.02986e-05, upper: 5.66766e-05}
  # The sharing as rho0 exp(-d / L) in the view distance d between consecutive detections of
  # one tag (belief::viewDistance), by maximum likelihood; L's interval from the profile likelihood:
  correlation_length:
    pairs: 3045
    range_rho0: {value: 0.808173, stddev: 0.00700145, lower: 0.783322, upper: 0.829399}
    range_length: {value: 0.001, stddev: 0.00380591, lower: 0.001, upper: 0.0260469}  # [m] censored: a bound at the searched edge (1 mm, 20 m)
    bearing_rho0: {value: 0.970413, stddev: 0.00107937, lower: 0.96658, upper: 0.973683}
    bearing_length: {value: 0.00787133, stddev: 0.00216271, lower: 0.001, upper: 0.0152329}  # [m] censored: a bound at the searched edge (1 mm, 20 m)
  # The sharing as two Gauss-Markov components in the view distance d (the EKF's model):
  # rho(d) = a_fast exp(-d / L_fast) + a_slow exp(-d / L_slow), over every pair of one tag's
  # detections in one run, least squares on the binned correlations; intervals by the
  # delete-one jackknife over the (run, tag) groups:
  shared_components:
    groups: 8
    pairs: 1429241
    range_fast: {fraction: {value: 0.638618, stddev: 0.381215, lower: 0, upper: 1}, length: {value: 0.000106722, stddev: 2.93675e-05, lower: 4.31525e-05, upper: 0.000263936}}
    range_slow: {fraction: {value: 0.166932, stddev: 0.32316, lower: 0, upper: 1}, length: {value: 0.190397, stddev: 0.18416, lower: 0.0078962, upper: 4.59094}}
    range_rms_residual: 0.0365818
    bearing_fast: {fraction: {value: 0.82448, stddev: 0.245308, lower: 0.0172866, upper: 1}, length: {value: 0.00943341, stddev: 0.00637184, lower: 0.00102189, upper: 0.0870828}}
    bearing_slow: {fraction: {value: 0.152016, stddev: 0.249375, lower: 0, upper: 0.972592}, length: {value: 0.0307023, stddev: 0.0599821, lower: 4.95756e-05, upper: 19.014}}
    bearing_rms_residual: 0.0226168
  correlation_by_view_distance:  # every pair of one tag in one run: [lo, hi, pairs, range, bearing]
    - [0, 0.0001, 1509, 0.805251, 0.976517]
    - [0.0001, 0.000177828, 0, 0, 0]
    - [0.000177828, 0.000316228, 2, 0, 0]
    - [0.000316228, 0.000562341, 0, 0, 0]
    - [0.000562341, 0.001, 0, 0, 0]
    - [0.001, 0.00177828, 7, 0, 0]
    - [0.00177828, 0.00316228, 6, 0, 0]
    - [0.00316228, 0.00562341, 13, 0, 0]
    - [0.00562341, 0.01, 25, -0.185822, 0.351912]
    - [0.01, 0.0177828, 60, 0.338617, 0.4805]
    - [0.0177828, 0.0316228, 96, -0.153337, -0.102669]
    - [0.0316228, 0.0562341, 225, 0.387379, 0.14075]
    - [0.0562341, 0.1, 676, 0.0855649, -0.0149454]
    - [0.1, 0.177828, 2761, 0.0606018, 0.00210573]
    - [0.177828, 0.316228, 11764, 0.034578, 0.00559996]
    - [0.316228, 0.562341, 44197, 0.0304354, -0.0164979]
    - [0.562341, 1, 148994, 0.0129597, 0.00213211]
    - [1, 1.77828, 392013, 0.00356805, 0.00195667]
    - [1.77828, 3.16228, 629464, -8.74885e-05, 0.00136827]
    - [3.16228, 5.62341, 197429, 0.00243527, 0.00279257]
    - [5.62341, 10, 0, 0, 0]
    - [10, .inf, 0, 0, 0]
  # Consecutive detections of one tag: their error correlation by their view distance
  # (belief::viewDistance) [lo, hi) m (0 when < 20 pairs):
  correlation_by_displacement:  # [lo, hi, pairs, range, bearing]
    - [0, 0.005, 1520, 0.799476, 0.975004]
    - [0.005, 0.05, 143, 0.242423, 0.0291884]
    - [0.05, 0.15, 272, 0.102534, 0.158775]
    - [0.15, 0.3, 437, 0.179824, 0.0283927]
    - [0.3, 0.6, 599, 0.148175, 0.0365106]
    - [0.6, 1.2, 10, 0, 0]
  envelopes:  # hand-set (derived from belief.yaml's camera): range_min 0.175, range_max 3.5, fov 1.09479, max_viewing_angle 1.0472
    - tag_size: 0.2
      range_min: 0  # censored: no closer data
      range_max: 5.5
      fov: 1.1168
      max_viewing_angle: 1.396  # censored
      samples: 17526
      inside: 4843
      rate_inside: {value: 0.983894, stddev: 0.00180887, lower: 0.977942, upper: 0.989846}
      rate_outside: {value: 0.119845, stddev: 0.00288389, lower: 0.110356, upper: 0.129335}
  undetermined:  # tag sizes whose envelope the data cannot place (left out of the fit)
  # [tag_size, range_lo, range_hi, viewing_lo, viewing_hi, candidates, detections,
  #  range_error_mean, range_error_std, bearing_error_mean, bearing_error_std],
  # over the candidates inside the field of view beyond range_min:
  cells:
    - [0.2, 0, 0.5, 0, 0.261799, 43, 43, 3.37047e-05, 0.000523666, 0.000231647, 0.00115096]
    - [0.2, 0, 0.5, 0.261799, 0.523599, 28, 28, -4.96769e-05, 6.67466e-05, 3.95265e-05, 0.000165258]
    - [0.2, 0, 0.5, 0.523599, 0.785398, 24, 24, -2.78993e-05, 5.16067e-05, 5.96108e-06, 0.00011646]
    - [0.2, 0, 0.5, 0.785398, 1.0472, 8, 8, 6.15632e-06, 9.6774e-05, -9.82168e-05, 0.000135689]
    - [0.2, 0.5, 1, 0, 0.261799, 135, 135, -0.00012742, 0.00151162, -6.3684e-05, 0.000722735]
    - [0.2, 0.5, 1, 0.261799, 0.523599, 106, 106, -1.73975e-05, 0.000775226, 0.000133734, 0.00090108]
    - [0.2, 0.5, 1, 0.523599, 0.785398, 98, 98, -2.98263e-05, 0.000148575, -2.39421e-06, 0.0001224]
    - [0.2, 0.5, 1, 0.785398, 1.0472, 95, 95, -3.5317e-05, 0.000202794, -1.46328e-05, 0.000123909]
    - [0.2, 0.5, 1, 1.0472, 1.309, 61, 61, -8.75048e-05, 0.000279572, -2.09533e-05, 0.000122463]
    - [0.2, 0.5, 1, 1.309, 1.5708, 3, 3, 0.000543336, 0.00052375, -0.000133159, 0.000253773]
    - [0.2, 1, 1.5, 0, 0.261799, 130, 130, -0.000302556, 0.00204848, 1.30154e-05, 0.00055211]
    - [0.2, 1, 1.5, 0.261799, 0.523599, 136, 136, -0.000308012, 0.00100384, 1.66995e-05, 0.000134185]
    - [0.2, 1, 1.5, 0.523599, 0.785398, 163, 163, -2.23528e-05, 0.000536626, 3.06208e-05, 0.000142759]
    - [0.2, 1, 1.5, 0.785398, 1.0472, 129, 128, 3.1893e-05, 0.00042032, 4.4168e-06, 0.000131669]
    - [0.2, 1, 1.5, 1.0472, 1.309, 116, 116, -5.00197e-05, 0.000680066, 2.06142e-05, 0.000121754]
    - [0.2, 1, 1.5, 1.309, 1.5708, 23, 19, 0.000133818, 0.0011678, 6.15013e-05, 0.000195885]
    - [0.2, 1.5, 2, 0, 0.261799, 156, 152, -0.000713199, 0.00566827, 2.3623e-05, 0.000585939]
    - [0.2, 1.5, 2, 0.261799, 0.523599, 147, 147, -3.78351e-05, 0.00213651, 0.00011602, 0.00043627]
    - [0.2, 1.5, 2, 0.523599, 0.785398, 163, 161, 0.000141044, 0.000745555, 2.32929e-05, 0.000122871]
    - [0.2, 1.5, 2, 0.785398, 1.0472, 122, 121, 0.000183107, 0.000807904, 2.15192e-05, 0.000142415]
    - [0.2, 1.5, 2, 1.0472, 1.309, 146, 146, 0.000141243, 0.00127357, 1.15564e-05, 0.000133579]
    - [0.2, 1.5, 2, 1.309, 1.5708, 37, 18, -0.000193373, 0.0022469, -7.61346e-05, 0.000215743]
    - [0.2, 2, 2.5, 0, 0.261799, 142, 140, -0.00248885, 0.00822099, 8.42643e-05, 0.000215426]
    - [0.2, 2, 2.5, 0.261799, 0.523599, 131, 129, -0.000522796, 0.00382814, 2.11917e-05, 0.000308359]
    - [0.2, 2, 2.5, 0.523599, 0.785398, 132, 130, -0.000315205, 0.00256, 4.38876e-05, 0.000165994]
    - [0.2, 2, 2.5, 0.785398, 1.0472, 161, 161, 0.000296592, 0.00132087, 3.27755e-05, 0.000127108]
    - [0.2, 2, 2.5, 1.0472, 1.309, 131, 126, 0.000667707, 0.00222097, 1.81409e-05, 0.000131136]
    - [0.2, 2, 2.5, 1.309, 1.5708, 39, 6, 0.00324606, 0.00163312, 1.40588e-05, 9.08826e-05]
    - [0.2, 2.5, 3, 0, 0.261799, 160, 156, -0.00613753, 0.0113485, 3.48604e-05, 0.000174527]
    - [0.2, 2.5, 3, 0.261799, 0.523599, 186, 183, -0.00302597, 0.00991175, 4.30793e-05, 0.000142033]
    - [0.2, 2.5, 3, 0.523599, 0.785398, 150, 147, -0.00196643, 0.00341451, 4.75961e-05, 0.000112542]
    - [0.2, 2.5, 3, 0.785398, 1.0472, 143, 143, -0.000540378, 0.00259491, 5.78676e-05, 0.000148244]
    - [0.2, 2.5, 3, 1.0472, 1.309, 121, 93, 0.00108246, 0.00386334, 6.41751e-05, 0.000134281]
    - [0.2, 2.5, 3, 1.309, 1.5708, 35, 0, 0, 0, 0, 0]
    - [0.2, 3, 3.5, 0, 0.261799, 119, 110, -0.0141979, 0.0152307, 5.46621e-05, 0.000149402]
    - [0.2, 3, 3.5, 0.261799, 0.523599, 147, 138, -0.00461755, 0.0143624, 6.5334e-05, 0.000163251]
    - [0.2, 3, 3.5, 0.523599, 0.785398, 163, 159, -0.00714526, 0.00638799, 6.07727e-05, 0.000163864]
    - [0.2, 3, 3.5, 0.785398, 1.0472, 132, 130, -0.00443804, 0.00498991, 1.62944e-05, 0.000131322]
    - [0.2, 3, 3.5, 1.0472, 1.309, 145, 81, -0.00344576, 0.00506541, 2.03854e-05, 0.000129131]
    - [0.2, 3, 3.5, 1.309, 1.5708, 48, 0, 0, 0, 0, 0]
    - [0.2, 3.5, 4, 0, 0.261799, 159, 156, -0.0252261, 0.0209857, 4.46393e-05, 0.000142942]
    - [0.2, 3.5, 4, 0.261799, 0.523599, 155, 150, -0.00988181, 0.0301319, 1.91541e-05, 0.000167619]
    - [0.2, 3.5, 4, 0.523599, 0.785398, 165, 163, -0.0172907, 0.010786, 4.01177e-05, 0.000119065]
    - [0.2, 3.5, 4, 0.785398, 1.0472, 131, 129, -0.0129939, 0.0092787, 5.63488e-05, 0.000132014]
    - [0.2, 3.5, 4, 1.0472, 1.309, 139, 42, -0.0099765, 0.00620953, 3.80989e-05, 0.000120855]
    - [0.2, 3.5, 4, 1.309, 1.5708, 52, 0, 0, 0, 0, 0]
    - [0.2, 4, 4.5, 0, 0.261799, 126, 121, -0.0463639, 0.0260549, 6.71451e-05, 0.000151369]
    - [0.2, 4, 4.5, 0.261799, 0.523599, 100, 100, -0.027517, 0.0281779, 5.69468e-05, 0.000158178]
    - [0.2, 4, 4.5, 0.523599, 0.785398, 162, 157, -0.0267034, 0.0142135, 4.97378e-05, 0.0001461]
    - [0.2, 4, 4.5, 0.785398, 1.0472, 120, 109, -0.0290323, 0.0140177, 4.68627e-05, 0.000120589]
    - [0.2, 4, 4.5, 1.0472, 1.309, 139, 19, -0.0156883, 0.00637076, 4.48027e-05, 0.000111088]
    - [0.2, 4, 4.5, 1.309, 1.5708, 70, 0, 0, 0, 0, 0]
    - [0.2, 4.5, 5, 0, 0.261799, 73, 68, -0.0697233, 0.0336411, 3.68695e-05, 0.000153893]
    - [0.2, 4.5, 5, 0.261799, 0.523599, 102, 102, -0.0485682, 0.0347947, 3.55525e-05, 0.000168978]
    - [0.2, 4.5, 5, 0.523599, 0.785398, 144, 136, -0.0486222, 0.0246385, 8.51502e-05, 0.000146375]
    - [0.2, 4.5, 5, 0.785398, 1.0472, 127, 83, -0.0432042, 0.0218735, 4.39081e-05, 0.000139776]
    - [0.2, 4.5, 5, 1.0472, 1.309, 137, 10, -0.038007, 0.0160162, 2.29195e-05, 0.000148002]
    - [0.2, 4.5, 5, 1.309, 1.5708, 42, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 0, 0.261799, 75, 68, -0.0890478, 0.036215, 5.27356e-05, 0.000134226]
    - [0.2, 5, 5.5, 0.261799, 0.523599, 85, 74, -0.0654453, 0.052857, 2.30918e-05, 0.000149679]
    - [0.2, 5, 5.5, 0.523599, 0.785398, 111, 89, -0.0607025, 0.0242041, 5.88553e-05, 0.000152752]
    - [0.2, 5, 5.5, 0.785398, 1.0472, 136, 50, -0.0639624, 0.0285433, 1.38311e-05, 9.23612e-05]
    - [0.2, 5, 5.5, 1.0472, 1.309, 153, 3, -0.0656891, 0.0420004, -1.69443e-05, 3.77826e-05]
    - [0.2, 5, 5.5, 1.309, 1.5708, 58, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 0, 0.261799, 100, 74, -0.11974, 0.0408518, 0.000117981, 0.000170816]
    - [0.2, 5.5, 6, 0.261799, 0.523599, 67, 40, -0.0958828, 0.0384681, 0.000103274, 0.000152615]
    - [0.2, 5.5, 6, 0.523599, 0.785398, 104, 36, -0.0783107, 0.0402701, 1.10581e-05, 0.000123256]
    - [0.2, 5.5, 6, 0.785398, 1.0472, 141, 9, -0.08298, 0.0167111, 4.61126e-06, 0.00010479]
    - [0.2, 5.5, 6, 1.0472, 1.309, 172, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 1.309, 1.5708, 41, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 0, 0.261799, 97, 42, -0.148606, 0.0462273, 3.87273e-05, 0.000227772]
    - [0.2, 6, 6.5, 0.261799, 0.523599, 67, 18, -0.107705, 0.0423208, 1.90173e-05, 0.000127364]
    - [0.2, 6, 6.5, 0.523599, 0.785398, 96, 11, -0.0982656, 0.0376272, 5.14992e-05, 7.77331e-05]
    - [0.2, 6, 6.5, 0.785398, 1.0472, 128, 1, -0.119625, 0, 4.1836e-05, 0]
    - [0.2, 6, 6.5, 1.0472, 1.309, 178, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.309, 1.5708, 65, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 0, 0.261799, 117, 14, -0.111365, 0.0454317, 3.68556e-05, 8.1753e-05]
    - [0.2, 6.5, 7, 0.261799, 0.523599, 80, 6, -0.151427, 0.0338942, 6.32015e-06, 9.02932e-05]
    - [0.2, 6.5, 7, 0.523599, 0.785398, 76, 3, -0.0849725, 0.0299776, -0.000160744, 0.000145915]
    - [0.2, 6.5, 7, 0.785398, 1.0472, 86, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.0472, 1.309, 189, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.309, 1.5708, 59, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0, 0.261799, 125, 13, -0.156678, 0.0564344, 7.0003e-05, 0.00011881]
    - [0.2, 7, 7.5, 0.261799, 0.523599, 73, 3, -0.187742, 0.0419777, 0.00010273, 9.21017e-05]
    - [0.2, 7, 7.5, 0.523599, 0.785398, 71, 2, -0.148037, 0.0199371, 0.000137128, 1.38924e-05]
    - [0.2, 7, 7.5, 0.785398, 1.0472, 89, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.0472, 1.309, 137, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.309, 1.5708, 74, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0, 0.261799, 71, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.261799, 0.523599, 45, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.523599, 0.785398, 89, 1, -0.0901379, 0, 7.4422e-05, 0]
    - [0.2, 7.5, 8, 0.785398, 1.0472, 71, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.0472, 1.309, 167, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.309, 1.5708, 93, 0, 0, 0, 0, 0]
