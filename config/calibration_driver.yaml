# calibration_driver.yaml — parameters of calibration_driver_node
# (mptp::ros_adapter::CalibrationDriverServer), the routine that
# launch/calibrate.launch records for mptp_calibrate --bag (issue 12 item 4).
# It steers on the true pose (ground_truth) and knows only the map.

world_file: config/worlds/office.yaml   # the map targets are drawn on (string)

# The odometry routine: straight controls of a roadmap edge's length between
# turns, and turns on the spot, each between two standstills.
segments: 400          # [-] number of controls (int, default 300)
min_length: 0.3        # [m] shortest straight part (double, default 0.3)
max_length: 3.0        # [m] longest: the roadmap's edges at d = 1 (double, default 3.0)
on_spot_fraction: 0.2  # [-] share of turns on the spot (double, default 0.2)
linear_speed: 0.3      # [m/s] the executor's cruise speed (double, default 0.3)
angular_speed: 1.0     # [rad/s] turning speed, below the follower's 1.2 (double, default 1.0)
settle_time: 0.5       # [s] standstill before each control (double, default 0.5)
clearance: 0.15        # [m] to walls beyond the robot radius (double, default 0.15)
phase_timeout: 60.0    # [s] a turn or drive taking longer is "stuck" (double, default 60)
seed: 1                # [-] targets and stops (int, default 1)
area: []               # [x0, y0, x1, y1] [m] targets only here; [] = the whole map

# Observation stops, after the routine (simulator only: set_pose teleports
# the robot; on a real robot set stops: 0 and place it by hand).
stops: 1500                  # [-] (int, default 1500)
stop_dwell: 0.4              # [s] sim time per stop: about 2 frames at 5 Hz (double, default 0.4)
stop_min_range: 0.2          # [m] (double, default 0.2)
stop_max_range: 8.0          # [m] beyond any detection (double, default 8.0)
stop_max_viewing_angle: 1.4  # [rad] drawn from +- (double, default 1.4)
stop_max_bearing: 0.7        # [rad] drawn from +-, beyond the camera's half field of view (double, default 0.7)
set_pose_service: sim/set_pose  # (string)

start_delay: 2.0             # [s] standing before the routine, while rosbag subscribes (double, default 2)
shutdown_when_done: true     # end the node (and, required, the launch) when done
