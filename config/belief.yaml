# belief.yaml — parameters of the belief module (mptp::belief::BeliefParams).
#
# Robot: TurtleBot 2 (Kobuki base, wheel odometry) with a Kinect / Asus Xtion
# class RGB camera detecting AprilTag tag36h11 landmarks.
# Units follow REP-103: metres, radians. Every key is required unless marked
# optional; unknown keys are rejected. Loaded by belief::loadBeliefParams().

# ---------------------------------------------------------------------------
# Odometry motion model (paper, Sec. "Motion and Sensor Model", W_k).
# Control u = (drot1, dtrans, drot2) per roadmap edge; W is in control space:
#   W = diag(alpha1 drot1^2 + alpha2 dtrans^2,
#            alpha3 dtrans^2 + alpha4 (drot1^2 + drot2^2),
#            alpha2 dtrans^2 + alpha1 drot2^2)
# alpha indexing as printed in the paper (= Thrun et al. 2005, Table 5.6).
# The values are variances per *control* (one straight-line edge), so the
# standard deviations quoted below scale linearly with the edge's size.
# Not the turtlebot_navigation AMCL defaults (0.2 each): those are inflated on
# purpose to keep a particle filter from collapsing, and would make every plan
# look hopeless to a belief-space planner.
# ---------------------------------------------------------------------------
motion:
  # [rad^2/rad^2] rotation noise from rotation: sigma = 1% of the commanded turn.
  # Kobuki fuses a factory-calibrated yaw gyro, so a turn's error is the gyro's
  # scale-factor error (~1%), not wheel slip. (Was 0.0025, sigma = 5%: the
  # belief-PRM's roadmap nodes carry uniformly sampled yaws, so every edge
  # turns twice by ~90 deg on average; at 5% heading sigma grew ~9 deg per
  # edge and tr(Sigma) reached ~40 m^2 after 20 m, making every office plan
  # infeasible under the paper's eta = 3 m^2 — see the bprm issue note.)
  alpha1: 0.0001
  # [rad^2/m^2] rotation noise from translation: sigma = 0.01 rad (0.57 deg) of
  # heading per metre driven — gyro-fused heading drifts little while driving
  # straight; wheel-radius mismatch is corrected by the gyro. (Was 0.001,
  # 1.8 deg/m, an encoder-only figure.) With these values a 20 m landmark-poor
  # trip ends at tr(Sigma) ~ 3-4 m^2 (the start heading sigma of 4 deg
  # contributes ~2 of it), so the paper's eta = 3 m^2 binds on long
  # landmark-poor trips and not on short ones.
  alpha2: 0.0001
  # [m^2/m^2] translation noise from translation: sigma = 5% of the distance.
  # Kobuki encoders (~11.7 ticks/mm) give ~1-2% on hard floors; 5% allows for
  # carpet, thresholds and the simulator's contact slip.
  alpha3: 0.0025
  # [m^2/rad^2] translation noise from rotation: sigma = 0.022 m per radian
  # turned — the base centre wanders while turning on the spot (0.23 m track).
  alpha4: 0.0005
  # [rad/s] (optional, default 0) spread of the odometry's heading-rate bias
  # over power-ups: a gyro's residual bias b, constant while the base is on,
  # turns the odometry by b T beyond the truth in time T. W cannot represent
  # it; the localisation EKF estimates b as a state with prior N(0, this^2),
  # the planner takes its effect per edge as noise. The hand-set model had
  # none; the calibration measures it across runs.
  heading_bias_stddev: 0.0
  # [m/s], [rad/s] (optional) the speeds an edge is driven at, for its
  # duration T in the bias's effect: the executor's cruise speeds
  # (config/path_follower.yaml max_linear_speed, max_angular_speed), so the
  # durations are lower bounds.
  nominal_linear_speed: 0.4
  nominal_angular_speed: 1.2

# ---------------------------------------------------------------------------
# Range-bearing observation model (paper eq. sensor_model):
#   Q = diag(sigma_r(r)^2, sigma_phi^2),  sigma_r(r) = sigma_r0 + k_r * r.
# Set k_r: 0.0 for the paper's constant-noise model.
# ---------------------------------------------------------------------------
observation:
  # [m] range noise floor: tag pose (PnP) error at close range plus camera
  # extrinsic calibration error of ~1-2 cm. Must be > 0 (keeps Q positive definite).
  sigma_r0: 0.02
  # [m/m] range noise growth. Range comes from the tag's apparent size, so
  # sigma_r ~ r^2 sigma_px / (fx * tag_size): with 0.5 px corner noise that is
  # 0.006 m at 1 m and 0.073 m at 3.5 m (range_max); 0.02 + 0.02 r bounds it
  # from above over the whole sensing range (0.04 m at 1 m, 0.09 m at 3.5 m).
  k_r: 0.02
  # [rad] bearing noise, 1 deg: pixel noise alone is 0.5 px / 525 px = 0.001
  # rad; camera mounting error and image/odometry timestamp skew while turning
  # (0.3 rad/s x 20 ms = 0.006 rad) dominate.
  sigma_phi: 0.0175

# ---------------------------------------------------------------------------
# Camera and tags. The sensing limits are DERIVED from these (the simulator
# renders with the same intrinsics), so the planner never expects a detection
# the camera cannot make:
#   range_max         = fx * tag_size / min_tag_pixels          = 3.50 m
#   range_min         = fx * tag_size / min(width, height)      = 0.175 m
#   fov               = 2 atan(image_width / 2 / fx)            = 1.0939 rad (62.7 deg)
#   max_viewing_angle = acos(min_foreshortening)                = 1.0472 rad (60 deg)
# and a tag at range r, bearing phi, viewing angle psi is detectable iff
#   range_min <= r <= range_max cos(psi), |psi| <= max_viewing_angle,
#   |phi| + atan(tag_size / 2 / r) <= fov / 2.
# ---------------------------------------------------------------------------
camera:
  # [px] VGA RGB stream of the Kinect / Xtion.
  image_width: 640
  # [px]
  image_height: 480
  # [px] horizontal focal length; 525 px is the standard Kinect/Xtion RGB
  # calibration (ROS openni/freenect default camera_info).
  fx: 525.0
  # [m] edge of the tag's black square (tag36h11 printed on A4/letter paper).
  tag_size: 0.16
  # [px] smallest black-square edge detected reliably by the apriltag library
  # with quad_decimate = 1: 24 px is 3 px per cell of the 8-cell black square;
  # detection rates fall off below ~2 px per cell. Raise it (e.g. to 48) if
  # the detector runs with quad_decimate = 2.
  min_tag_pixels: 24.0
  # [-] smallest accepted cos(viewing angle): 0.5 = 60 deg, where the apparent
  # width of the tag is halved and pose/decoding errors grow quickly.
  min_foreshortening: 0.5

# ---------------------------------------------------------------------------
# Optional explicit overrides of the derived sensing limits. Leave empty unless
# the simulator or detector is known to differ from the camera model above.
# Allowed keys: range_min [m] (>= 0), range_max [m] (> range_min),
# fov [rad] (0, pi), max_viewing_angle [rad] [0, pi/2).
# ---------------------------------------------------------------------------
sensing_override: {}

# ---------------------------------------------------------------------------
# The calibration (issue 12 item 5). calibration/simulator.yaml is
# mptp_calibrate's fit to the simulator with its committed defaults, six runs
# (power-ups, seeds 1-6) fitted together; regenerate it with
#   bench/calibration_runs.sh -s "1 2 3 4 5 6" -j 2
#   cp bench/out/calibration_sim_pooled.yaml config/calibration/simulator.yaml
# It is included: its motion, observation and sensing sections replace the
# hand-set values above (which stay as the paper-style reference; comment
# the key out to use them). Besides alpha and Q it holds what the hand-set
# model has no term for: the gyro's heading-rate bias (the EKF carries it as
# a state), a range bias cubic in r and by viewing angle (a face-on tag reads
# 0.7 sigma short: the homography pose's ambiguous tilt), and the parts of
# the error that frames of one tag share (fast and slow Gauss-Markov
# components in the view distance; the EKF carries them per tag). With
# them ekf_localization.test's loop has a run-average NEES of 2.6-5.2 over
# seeds 1-4 (bound 9.35); before the shared errors and the bias terms it
# was 27-69 with the same noise (the issue 12 notes).
# ---------------------------------------------------------------------------
calibration: calibration/simulator.yaml
