# sim_node parameters (mptp::ros_adapter::SimServerOptions). The simulator
# core's own parameters (the base, its encoders and gyro) are in config/sim.yaml,
# the camera in config/camera.yaml. It reads nothing of the planner's models
# (config/belief.yaml): those are calibrated from it. Relative paths are taken
# from the mptp package's source directory. Units: REP-103 (m, rad, s); rates are per second of SIM time.
#
# Topics: publishes /clock (rosgraph_msgs/Clock), odom (nav_msgs/Odometry,
# odom -> base_link, the base driver's encoder and gyro odometry),
# ground_truth (nav_msgs/Odometry,
# map frame), joint_states (sensor_msgs/JointState: wheel_left_joint,
# wheel_right_joint angle, rate, motor torque; at odom_rate, for
# robot_state_publisher), tag_detections (mptp/TagDetectionArray), camera/image
# (sensor_msgs/Image mono8, if publish_image), scan (sensor_msgs/LaserScan),
# collisions (mptp/Collision), door_states (mptp/DoorStateArray, latched),
# sim_markers (visualization_msgs/MarkerArray), TF odom -> base_link.
# Subscribes cmd_vel (geometry_msgs/Twist: linear.x [m/s], angular.z [rad/s]),
# ~drop_detections (std_msgs/Float64: suppress detections for that many sim
# seconds from now), sim_hold (std_msgs/Time, see lockstep below). Service ~set_pose (mptp/SetPose): teleport, for tests.

# world_file: the world YAML (walls, doors, landmarks, start, other robots). (string)
world_file: config/worlds/office.yaml
# sim_config: simulator core parameters (sim::SimOptions). (string)
sim_config: config/sim.yaml
# camera_config: the camera: intrinsics, mount, rendering and detector. (string)
camera_config: config/camera.yaml

# real_time_factor: sim seconds per wall second; overrides sim.yaml's value.
# <= 0 runs as fast as possible (other nodes then see time in big jumps).
# (double, default: sim.yaml's real_time_factor, 1.0)
real_time_factor: 1.0
# seed: gyro noise and bias seed; overrides sim.yaml's `seed` if set. (int, default: sim.yaml)
# seed: 1
# dynamic_obstacles: simulate the world's other robots; overrides sim.yaml. (bool, default: sim.yaml)
# dynamic_obstacles: true
# camera_seed: seed of the camera's pixel noise. (int, default 1)
camera_seed: 1

# Frames (REP-105). (strings)
map_frame: map                       # ground_truth, collisions, markers
odom_frame: odom                     # odometry
base_frame: base_link                # robot; frame of tag_detections and scan
camera_frame: camera_optical_frame   # frame of camera/image (urdf/turtlebot.urdf)

# Publication rates [Hz of sim time]; each is rounded to a whole number of
# physics steps (sim.yaml time_step, 0.01 s); 0 disables the output.
clock_rate: 100.0     # /clock (100 Hz = every step)   (double, default 100)
odom_rate: 50.0       # odom, ground_truth, TF          (double, default 50)
camera_rate: 5.0      # tag_detections (and image)      (double, default 5)
scan_rate: 10.0       # scan                            (double, default 10)
marker_rate: 2.0      # sim_markers                     (double, default 2)

# publish_tf: broadcast odom -> base_link. (bool, default true)
publish_tf: true
# publish_image: also publish camera/image (only rendered when subscribed). (bool, default false)
publish_image: false

# Planar range scan from the robot centre (sim::BulletWorld::scan: Bullet ray
# tests against walls, closed doors and the other robots), for the executor's
# local obstacle avoidance. Rays without a hit within range are +Inf (REP-117).
scan_rays: 181        # [-] number of rays (int, default 181)
scan_fov: 3.14159     # [rad] total field of view, centred ahead (double, default pi)
scan_range: 4.0       # [m] maximal range (double, default 4.0)
scan_height: 0.3      # [m] height of the scan plane above the floor (double, default 0.3):
                      #     above the base (0.2 m), below the other robots' top (0.45 m)

# Lockstep: nodes that publish `sim_hold` (std_msgs/Time, "the simulation may
# run until t"; t = 0 releases the hold) keep the simulator from stepping past
# t. ekf_localization_node holds it just ahead of the last odometry message it
# processed and executor_node, while a goal runs, just ahead of its control
# loop, so a test's course depends on the seeds, not on the machine's speed or
# load; sim time also stands still while the executor replans. With
# real_time_factor > 0 the simulator then runs at most at that factor.
lockstep: true            # (bool, default true)
# lockstep_timeout: [s, wall time] a hold not renewed for this long is dropped
#   with a warning (its node died). (double, default 120)
lockstep_timeout: 120.0
