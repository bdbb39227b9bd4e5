# Calibration of the planner's models, written by mptp_calibrate (issue 12
# item 4). config/belief.yaml includes a file like this one with its key
# `calibration`: motion, observation and sensing below then replace its
# hand-set values. The *_fit sections hold the intervals (99.9 %), the
# errors the models cannot represent, and the hand-set values beside.
# Regenerate with the command under provenance; do not edit the values.
provenance:
  tool: mptp_calibrate
  command: "devel/lib/mptp/mptp_calibrate --recording bench/out/calibration_sim_seed6 --out bench/out/calibration_sim_seed6.yaml"
  input: "recording bench/out/calibration_sim_seed6 (simulator in process: routine (execution::CalibrationDriver) with 4639 camera frames while moving, then 8000 frames at 4000 observation stops (of 4000 drawn); world /work/main/config/worlds/office.yaml, sim /work/main/config/sim.yaml, camera /work/main/config/camera.yaml at 1 Hz, seed 6)"
  date: "2026-12-22T01:23:08Z"
  duration: 4639  # [s] recorded
  runs: 1  # power-ups of the base, each with its own heading-rate bias
  segments: 400
  frames: 12639
  candidates: 13202  # (frame, tag) pairs that could have been seen
  detections: 4570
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
  sigma_r0: 0.000394748
  k_r: 0
  k_r2: 0.00108721  # [1/m]
  sigma_phi: 0.0005055
  range_bias0: -0.00143933  # [m] the EKF expects z = h(x) + bias
  range_bias_slope: 0.00372298  # [m/m]
  range_bias_quadratic: -0.0019146  # [1/m]
  bearing_bias: 4.61491e-05  # [rad]
sensing:  # detection envelope at rate 0.9 of the 0.2 m tags
  tag_size: 0.2
  range_min: 0
  range_max: 4.5
  fov: 1.1168
  max_viewing_angle: 1.2215
observation_fit:
  detections_used: 2735  # inside the envelope, outliers removed
  outliers: 0
  sigma_r0: {value: 0.000394748, stddev: 8.67902e-05, lower: 0.000109162, upper: 0.000680333}  # hand-set: 0.02
  k_r: {value: 0, stddev: 0.000162141, lower: 0, upper: 0.00053353}  # hand-set: 0.02
  k_r2: {value: 0.00108721, stddev: 5.68394e-05, lower: 0.000900176, upper: 0.00127424}  # [1/m] hand-set: 0
  sigma_phi: {value: 0.0005055, stddev: 6.83483e-06, lower: 0.00048301, upper: 0.00052799}  # hand-set: 0.0175
  # Biases Q cannot represent: range error = bias0 + bias_slope r + bias_quadratic r^2.
  range_bias0: {value: -0.00143933, stddev: 0.00012274, lower: -0.00184321, upper: -0.00103546, significant: true}  # [m]
  range_bias_slope: {value: 0.00372298, stddev: 0.000229302, lower: 0.00296846, upper: 0.00447751, significant: true}  # [m/m]
  range_bias_quadratic: {value: -0.0019146, stddev: 8.0383e-05, lower: -0.00217911, upper: -0.0016501, significant: true}  # [1/m]
  bearing_bias: {value: 4.61491e-05, stddev: 9.66591e-06, lower: 1.43432e-05, upper: 7.79551e-05, significant: true}  # [rad]
  # The r^2 terms of the range model, each by likelihood ratio against the linear form
  # (in the model above when significant):
  quadratic_terms:
    - {quantity: range_bias, term: "r^2", coefficient: {value: -0.00285129, stddev: 9.98799e-05, lower: -0.00317995, upper: -0.00252264}, lr_statistic: 713.29, significant: true}
    - {quantity: range_sigma, term: "r^2", coefficient: {value: 0.00122403, stddev: 6.15591e-05, lower: 0.00102147, upper: 0.00142659}, lr_statistic: 1781.27, significant: true}
  # Extra sigma terms, by likelihood ratio against the fitted form (reported, not modelled):
  effects:
    - {quantity: range, term: "r*(sec(psi)-1)", coefficient: {value: -0.000668767, stddev: 3.48633e-05, lower: -0.000783486, upper: -0.000554048}, lr_statistic: 360.205, significant: true}
    - {quantity: bearing, term: "r", coefficient: {value: -0.00014028, stddev: 3.50134e-06, lower: -0.000151801, upper: -0.000128758}, lr_statistic: 2173.61, significant: true}
    - {quantity: bearing, term: "sec(psi)-1", coefficient: {value: -0.000247573, stddev: 6.69724e-06, lower: -0.000269611, upper: -0.000225536}, lr_statistic: 621.19, significant: true}
  # Frames of one tag from the same true geometry (observation stops of several frames):
  # the correlation of their normalised errors is the part of Q's variance the frames share
  # (a function of the geometry, not drawn afresh per frame; the EKF takes frames as independent).
  repeats:
    pairs: 1244
    range_correlation: {value: 0.866025, stddev: 0.00709668, lower: 0.840698, upper: 0.887571}
    bearing_correlation: {value: 0.990782, stddev: 0.000520941, lower: 0.988899, upper: 0.992347}
    frame_sigma_r0: {value: 1.77799e-09, stddev: 2.03632e-05, lower: 0, upper: 6.70076e-05}  # the per-frame part alone
    frame_k_r: {value: 0, stddev: 5.08489e-05, lower: 0, upper: 0.00016732}
    frame_k_r2: {value: 0.000407995, stddev: 2.26071e-05, lower: 0.000333606, upper: 0.000482385}  # [1/m]
    frame_sigma_phi: {value: 5.11056e-05, stddev: 1.02457e-06, lower: 4.77342e-05, upper: 5.44769e-05}
  # Consecutive detections of one tag: their error correlation by the robot's displacement
  # relative to the tag between them [lo, hi) m (0 when < 20 pairs):
  correlation_by_displacement:  # [lo, hi, pairs, range, bearing]
    - [0, 0.005, 1285, 0.828406, 0.985378]
    - [0.005, 0.05, 29, 0.361826, 0.414212]
    - [0.05, 0.15, 28, 0.335287, 0.261685]
    - [0.15, 0.3, 58, 0.351355, 0.190623]
    - [0.3, 0.6, 30, 0.0609276, -0.078427]
    - [0.6, 1.2, 10, 0, 0]
  envelopes:  # hand-set (derived from belief.yaml's camera): range_min 0.175, range_max 3.5, fov 1.09479, max_viewing_angle 1.0472
    - tag_size: 0.2
      range_min: 0  # censored: no closer data
      range_max: 4.5
      fov: 1.1168
      max_viewing_angle: 1.2215  # censored
      samples: 13202
      inside: 2796
      rate_inside: {value: 0.978183, stddev: 0.00276273, lower: 0.969092, upper: 0.987274}
      rate_outside: {value: 0.176341, stddev: 0.00373601, lower: 0.164047, upper: 0.188634}
  undetermined:  # tag sizes whose envelope the data cannot place (left out of the fit)
  # [tag_size, range_lo, range_hi, viewing_lo, viewing_hi, candidates, detections,
  #  range_error_mean, range_error_std, bearing_error_mean, bearing_error_std],
  # over the candidates inside the field of view beyond range_min:
  cells:
    - [0.2, 0, 0.5, 0, 0.261799, 26, 26, -7.26909e-05, 7.24468e-05, -4.77006e-05, 8.90433e-05]
    - [0.2, 0, 0.5, 0.261799, 0.523599, 18, 18, -0.000143508, 0.000161153, 1.35058e-05, 0.000109067]
    - [0.2, 0, 0.5, 0.523599, 0.785398, 16, 16, -4.29855e-05, 6.1337e-05, -3.70867e-06, 0.000118746]
    - [0.2, 0, 0.5, 0.785398, 1.0472, 16, 16, -4.56648e-08, 6.02288e-05, 8.83481e-05, 9.61939e-05]
    - [0.2, 0.5, 1, 0, 0.261799, 86, 86, -1.56839e-05, 0.00157783, 0.000377317, 0.00228436]
    - [0.2, 0.5, 1, 0.261799, 0.523599, 78, 78, 6.83283e-05, 0.000739991, 0.000246568, 0.00135977]
    - [0.2, 0.5, 1, 0.523599, 0.785398, 68, 68, 7.24159e-05, 0.000342852, 6.49367e-05, 0.000134623]
    - [0.2, 0.5, 1, 0.785398, 1.0472, 83, 83, -3.58151e-05, 0.00017389, -1.39124e-05, 0.000118726]
    - [0.2, 0.5, 1, 1.0472, 1.309, 41, 41, 4.23989e-05, 0.000271816, -2.12497e-05, 0.000119986]
    - [0.2, 0.5, 1, 1.309, 1.5708, 10, 10, -7.11324e-05, 0.000141733, 2.49696e-05, 8.72402e-05]
    - [0.2, 1, 1.5, 0, 0.261799, 90, 88, -0.000592617, 0.00228692, -6.78885e-05, 0.000644204]
    - [0.2, 1, 1.5, 0.261799, 0.523599, 74, 74, -9.25619e-05, 0.000577125, 3.54227e-05, 0.000118377]
    - [0.2, 1, 1.5, 0.523599, 0.785398, 73, 73, 0.000211024, 0.000611855, 6.03017e-05, 0.000142935]
    - [0.2, 1, 1.5, 0.785398, 1.0472, 94, 94, 4.62117e-05, 0.000516463, 3.04381e-05, 0.000124504]
    - [0.2, 1, 1.5, 1.0472, 1.309, 81, 80, 3.83762e-05, 0.000644172, -2.75135e-05, 0.000123962]
    - [0.2, 1, 1.5, 1.309, 1.5708, 16, 16, -0.00018927, 0.000877088, 2.60812e-05, 0.00012923]
    - [0.2, 1.5, 2, 0, 0.261799, 64, 64, -0.00176872, 0.00370919, 2.34916e-06, 0.000189301]
    - [0.2, 1.5, 2, 0.261799, 0.523599, 97, 93, -0.000615876, 0.00274553, 2.92376e-05, 0.000175274]
    - [0.2, 1.5, 2, 0.523599, 0.785398, 111, 111, 1.69745e-05, 0.000822826, 6.55689e-05, 0.000342506]
    - [0.2, 1.5, 2, 0.785398, 1.0472, 108, 108, 0.000125491, 0.000765344, 3.67017e-05, 0.000110272]
    - [0.2, 1.5, 2, 1.0472, 1.309, 114, 112, 0.000153404, 0.00103096, 1.06677e-07, 0.000117123]
    - [0.2, 1.5, 2, 1.309, 1.5708, 47, 31, -0.000590029, 0.00121747, 9.47835e-06, 0.000141278]
    - [0.2, 2, 2.5, 0, 0.261799, 100, 100, -0.00292268, 0.0069409, 4.13602e-05, 0.000163759]
    - [0.2, 2, 2.5, 0.261799, 0.523599, 85, 83, -0.000243995, 0.0049114, 1.06857e-05, 0.000170891]
    - [0.2, 2, 2.5, 0.523599, 0.785398, 110, 108, -0.000185263, 0.00179096, 4.73887e-05, 0.000150602]
    - [0.2, 2, 2.5, 0.785398, 1.0472, 104, 101, 0.000258402, 0.0012212, 5.30155e-05, 0.000109798]
    - [0.2, 2, 2.5, 1.0472, 1.309, 101, 90, 0.000802709, 0.00211358, 4.00921e-05, 0.000153153]
    - [0.2, 2, 2.5, 1.309, 1.5708, 23, 3, 0.00127845, 0.00221978, 0.000195471, 0.000275347]
    - [0.2, 2.5, 3, 0, 0.261799, 116, 113, -0.0079822, 0.0102704, 1.19109e-05, 0.00020519]
    - [0.2, 2.5, 3, 0.261799, 0.523599, 80, 78, -0.00376923, 0.00758818, 6.05656e-05, 0.000128177]
    - [0.2, 2.5, 3, 0.523599, 0.785398, 113, 110, -0.00168243, 0.0038138, 5.15476e-05, 0.000125094]
    - [0.2, 2.5, 3, 0.785398, 1.0472, 103, 103, -0.000961513, 0.00291568, 4.77558e-05, 0.000117055]
    - [0.2, 2.5, 3, 1.0472, 1.309, 121, 95, -0.000202279, 0.00329841, 2.80445e-05, 0.000163587]
    - [0.2, 2.5, 3, 1.309, 1.5708, 33, 0, 0, 0, 0, 0]
    - [0.2, 3, 3.5, 0, 0.261799, 122, 115, -0.0134195, 0.0180978, 3.36946e-05, 0.000157914]
    - [0.2, 3, 3.5, 0.261799, 0.523599, 118, 112, -0.00592672, 0.0146862, 4.00605e-05, 0.00014216]
    - [0.2, 3, 3.5, 0.523599, 0.785398, 92, 90, -0.00642693, 0.0074289, 2.35838e-05, 0.000145923]
    - [0.2, 3, 3.5, 0.785398, 1.0472, 73, 71, -0.00577499, 0.0054702, 1.06191e-05, 0.000167178]
    - [0.2, 3, 3.5, 1.0472, 1.309, 105, 66, -0.00321518, 0.00524023, 6.93064e-05, 0.000130044]
    - [0.2, 3, 3.5, 1.309, 1.5708, 30, 0, 0, 0, 0, 0]
    - [0.2, 3.5, 4, 0, 0.261799, 134, 128, -0.0240546, 0.0218297, 4.69055e-05, 0.000160123]
    - [0.2, 3.5, 4, 0.261799, 0.523599, 133, 125, -0.0105796, 0.0231925, 3.56516e-05, 0.000149613]
    - [0.2, 3.5, 4, 0.523599, 0.785398, 103, 98, -0.0165528, 0.00932654, 3.04535e-05, 0.000146497]
    - [0.2, 3.5, 4, 0.785398, 1.0472, 112, 101, -0.0123988, 0.0083263, 1.59671e-06, 0.000140633]
    - [0.2, 3.5, 4, 1.0472, 1.309, 96, 35, -0.00923837, 0.00788549, 6.39687e-05, 0.000168726]
    - [0.2, 3.5, 4, 1.309, 1.5708, 35, 0, 0, 0, 0, 0]
    - [0.2, 4, 4.5, 0, 0.261799, 143, 134, -0.0416464, 0.0237743, 2.59919e-05, 0.00012746]
    - [0.2, 4, 4.5, 0.261799, 0.523599, 95, 85, -0.025412, 0.029606, 5.12893e-05, 0.000156313]
    - [0.2, 4, 4.5, 0.523599, 0.785398, 121, 111, -0.026438, 0.0158988, 6.82761e-05, 0.00015064]
    - [0.2, 4, 4.5, 0.785398, 1.0472, 83, 69, -0.025006, 0.0165988, 7.29876e-05, 0.000147076]
    - [0.2, 4, 4.5, 1.0472, 1.309, 120, 13, -0.0194242, 0.0163779, 0.000127713, 0.000182992]
    - [0.2, 4, 4.5, 1.309, 1.5708, 69, 0, 0, 0, 0, 0]
    - [0.2, 4.5, 5, 0, 0.261799, 88, 77, -0.0690321, 0.0320651, 5.87562e-05, 0.000136214]
    - [0.2, 4.5, 5, 0.261799, 0.523599, 98, 87, -0.041566, 0.0426992, 6.59368e-05, 0.000172599]
    - [0.2, 4.5, 5, 0.523599, 0.785398, 81, 76, -0.0514608, 0.0239734, 2.05079e-05, 0.000189271]
    - [0.2, 4.5, 5, 0.785398, 1.0472, 105, 64, -0.0491501, 0.0239394, 5.44812e-05, 0.000106078]
    - [0.2, 4.5, 5, 1.0472, 1.309, 102, 7, -0.026285, 0.0171888, -2.63642e-05, 5.04416e-05]
    - [0.2, 4.5, 5, 1.309, 1.5708, 45, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 0, 0.261799, 105, 87, -0.0958809, 0.0451937, 9.62869e-05, 0.000170358]
    - [0.2, 5, 5.5, 0.261799, 0.523599, 50, 45, -0.0792077, 0.0383123, 6.53222e-05, 0.00014314]
    - [0.2, 5, 5.5, 0.523599, 0.785398, 90, 62, -0.0732153, 0.0222838, 4.56648e-05, 0.000182589]
    - [0.2, 5, 5.5, 0.785398, 1.0472, 103, 26, -0.0621031, 0.0210075, 6.40919e-05, 0.000118116]
    - [0.2, 5, 5.5, 1.0472, 1.309, 115, 0, 0, 0, 0, 0]
    - [0.2, 5, 5.5, 1.309, 1.5708, 48, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 0, 0.261799, 108, 70, -0.127548, 0.0473156, 9.41791e-05, 0.000156671]
    - [0.2, 5.5, 6, 0.261799, 0.523599, 66, 38, -0.105884, 0.0442511, 5.66772e-05, 0.000154701]
    - [0.2, 5.5, 6, 0.523599, 0.785398, 68, 23, -0.076302, 0.0391447, 6.68666e-05, 0.000190832]
    - [0.2, 5.5, 6, 0.785398, 1.0472, 88, 4, -0.120054, 0.0348668, 7.81911e-05, 0.000232957]
    - [0.2, 5.5, 6, 1.0472, 1.309, 116, 0, 0, 0, 0, 0]
    - [0.2, 5.5, 6, 1.309, 1.5708, 61, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 0, 0.261799, 78, 33, -0.123125, 0.0516331, 8.95871e-05, 0.000118688]
    - [0.2, 6, 6.5, 0.261799, 0.523599, 57, 22, -0.108691, 0.0475937, 2.09559e-05, 0.000145521]
    - [0.2, 6, 6.5, 0.523599, 0.785398, 63, 7, -0.0815719, 0.0422321, 4.98471e-05, 0.000161872]
    - [0.2, 6, 6.5, 0.785398, 1.0472, 107, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.0472, 1.309, 115, 0, 0, 0, 0, 0]
    - [0.2, 6, 6.5, 1.309, 1.5708, 47, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 0, 0.261799, 95, 21, -0.159418, 0.0515039, 0.000112168, 0.000136481]
    - [0.2, 6.5, 7, 0.261799, 0.523599, 65, 11, -0.124401, 0.063399, 6.96991e-05, 0.000133709]
    - [0.2, 6.5, 7, 0.523599, 0.785398, 56, 2, -0.104576, 0.0166109, 4.73943e-05, 3.29155e-05]
    - [0.2, 6.5, 7, 0.785398, 1.0472, 73, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.0472, 1.309, 137, 0, 0, 0, 0, 0]
    - [0.2, 6.5, 7, 1.309, 1.5708, 39, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0, 0.261799, 88, 6, -0.0529682, 0.034369, 2.75982e-05, 0.000123659]
    - [0.2, 7, 7.5, 0.261799, 0.523599, 93, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 0.523599, 0.785398, 47, 3, -0.0963754, 0.0779753, -9.55775e-05, 0.000456026]
    - [0.2, 7, 7.5, 0.785398, 1.0472, 76, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.0472, 1.309, 122, 0, 0, 0, 0, 0]
    - [0.2, 7, 7.5, 1.309, 1.5708, 34, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0, 0.261799, 60, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.261799, 0.523599, 53, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.523599, 0.785398, 56, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 0.785398, 1.0472, 68, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.0472, 1.309, 102, 0, 0, 0, 0, 0]
    - [0.2, 7.5, 8, 1.309, 1.5708, 67, 0, 0, 0, 0, 0]
