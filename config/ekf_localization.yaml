# ekf_localization_node parameters (mptp::ros_adapter::EkfLocalizationOptions).
# The filter is the paper's EKF (belief::Ekf): predict with odometry controls
# u = (drot1, dtrans, drot2) and the control noise W of config/belief.yaml's
# alphas (eq:predict), update with range-bearing detections and Q of
# belief.yaml's `observation` (eq:update). Units: REP-103 (m, rad, s).
# Relative paths are taken from the mptp package's source directory.
#
# Subscribes odom (nav_msgs/Odometry), tag_detections (mptp/TagDetectionArray),
# initialpose (geometry_msgs/PoseWithCovarianceStamped, map frame: resets the
# belief). Publishes belief (geometry_msgs/PoseWithCovarianceStamped, map frame,
# x/y/yaw entries of the 6x6 covariance; one per odometry message) and TF
# map -> odom. Runs on message stamps (use /use_sim_time with the simulator).

# world_file: the landmark map (and the start belief). (string)
world_file: config/worlds/office.yaml
# belief_config: alphas (motion) and Q (observation). (string)
belief_config: config/belief.yaml

# Frames (REP-105). (strings)
map_frame: map
odom_frame: odom
base_frame: base_link

# use_world_start: start from the world's robot.start and start_covariance;
# false: wait for initialpose. (bool, default true)
use_world_start: true
# start_draw_seed: > 0 draws the start mean from N(robot.start,
# start_covariance) with that seed (the simulator starts the robot at
# robot.start): the initial error is then a sample of the prior, as a NEES
# measurement needs (bench/office_execution_bench.sh sets it); 0: robot.start.
start_draw_seed: 0

# mahalanobis_gate: largest accepted squared Mahalanobis distance nu^T S^-1 nu
# of a detection's innovation (2 dof); larger ones are rejected as outliers.
# 13.82 = chi^2(2) 99.9% quantile; 9.21 = 99%. <= 0 disables the gate.
# (double, default 13.82)
mahalanobis_gate: 13.82
# inflate_after_gated: this many detections gated in a row (none accepted in
# between) mean the belief, not the tags, is wrong (the tags' ids are unique):
# an overconfident filter after a long landmark-free stretch would otherwise
# reject every tag that could correct it and stay lost. The covariance is then
# scaled by (the run's largest d^2) / 5.99 (chi^2(2) 95 %), at most
# max_inflation, and the next detections correct the belief. 0 disables.
# (int, default 3)
inflate_after_gated: 3
# max_inflation: [-] (double, default 25)
max_inflation: 25.0

# Noise scaling (1.0 = exactly the planner's model in belief.yaml). An
# inflation > 1 of the process noise would be documented here with its reason.
motion_noise_scale: 1.0        # [-] multiplies alpha1..alpha4 (double, default 1.0)
observation_noise_scale: 1.0   # [-] multiplies sigma_r0, k_r, k_r2, sigma_phi (double, default 1.0)

# detection_timeout: a detection newer than the latest odometry waits for the
# odometry of its time at most this long (sim time) before it is dropped. [s]
# (double, default 1.0)
detection_timeout: 1.0

# envelope_only: use only the detections inside config/belief.yaml's sensing
# limits (belief::limitsForTag for the tag's size; the measured range and
# bearing, the viewing angle from the estimate). Q and the range bias are
# calibrated inside that envelope (mptp_calibrate fits them on the detections
# there), so outside it the model is unmeasured; and the planner counts on no
# detection outside it. false: every detection. (bool, default true)
envelope_only: true

# publish_tf: broadcast map -> odom. (bool, default true)
publish_tf: true
# transform_tolerance: added to the map -> odom stamp (post-dating, as amcl). [s]
# (double, default 0.0)
transform_tolerance: 0.0

# Odometry segments (belief::OdometrySegmentEkf, include/mptp/belief/segment_ekf.h):
# W is evaluated per straight-line control, so the filter keeps the belief at
# the start of a segment and the segment's odometry noise draw as one state,
# and predicts from it with the control from the segment's first to its latest
# odometry pose; detections update that state (iterated EKF) without ending
# the segment, as the simulator's odometry error does not restart either. A
# segment ends where the motion is no longer rotate-translate-rotate — the
# same rules, with the same values, as the simulator's wheel odometry
# (config/sim.yaml `odometry`), evaluated on the odometry poses.
segments:
  path_tolerance: 0.1       # [m] path length - straight distance (double, default 0.1)
  rotation_tolerance: 0.3   # [rad] sum|dtheta| - (|drot1| + |drot2|) (double, default 0.3)
  max_segment_length: 0.0   # [m] 0 = no limit (double, default 0.0)
  max_odom_jump: 1.0        # [m] a larger jump between two odometry messages is an
                            #     odometry reset (e.g. sim set_pose): belief kept (double, default 1.0)
  history: 5.0              # [s] odometry kept to interpolate at detection stamps (double, default 5.0)
  # [m/s] a segment in which the odometry twist's |linear.x| never exceeds this
  # is a turn on the spot: W and the Jacobians use u = (dtheta, 0, 0). (Its
  # odometry shows centimetres of alpha4 translation noise, which
  # rotate-translate-rotate would turn into two large arbitrary rotations and a
  # W ~100x too large.) Needs the odometry twist filled in. (double, default 0.005)
  turn_in_place_speed: 0.005
  # iterated-EKF relinearisations per detection (1 = the plain EKF update):
  # after a landmark-poor stretch the prior mean can be a metre off, and one
  # linearisation there turns a bearing into a confidently wrong heading. (int, default 5)
  update_iterations: 5
  # add the second-order term of the range-bearing function over the prior's
  # position covariance to Q (second-order EKF): a wide prior's single
  # linearisation otherwise claims more than the curved h gives. (bool, default true)
  second_order: true
  # update in polar coordinates about the measured landmark: range and bearing
  # to one tag do not change when the whole trajectory turns about it, yet a
  # Cartesian EKF linearised at a new estimate each time gains information
  # about that turn (EKF-SLAM's inconsistency: driving at one tag it ends
  # 0.1 rad off at a claimed 0.01), and draws the circle a precise tag pins the
  # robot to as its tangent. In (distance, direction from the tag, heading
  # relative to it) the turn is one axis the tag says nothing about.
  # (bool, default true)
  polar_update: true
# sim_hold_ahead: [s] lockstep with sim_node (config/sim_node.yaml): after each
#   odometry message, hold the simulator at its stamp + this, so that it waits
#   for the filter on a loaded machine. 0 disables. (double, default 0.25)
sim_hold_ahead: 0.25
# state_file: where the filter records its latest belief, with the odometry
#   pose and time it belongs to and the launch's /run_id, every state_period
#   seconds of wall time (written atomically). A respawned node of the same
#   launch resumes from it: the belief at the recorded odometry pose, then the
#   odometry since as one more increment, instead of the world's start; the
#   heading-rate bias state restarts from its prior. A file of another launch
#   (another /run_id) is ignored. "" = $ROS_HOME/mptp_ekf/<run_id>/<node name>.yaml
#   ($HOME/.ros without ROS_HOME; a folder per launch, so that two graphs on
#   one machine keep apart); none = keep no state. (string, default "")
state_file: ""
state_period: 0.5   # [s, wall time] (double, default 0.5)
