# sim.yaml — parameters of the simulator core (mptp::sim::SimOptions), read by
# sim::loadSimOptions(). Every key is optional (the value shown is the default);
# unknown keys are rejected. Units: REP-103 (m, rad, s).
#
# The odometry error alphas are NOT set here: the simulator takes them from
# config/belief.yaml (`motion`), so the simulated robot is the EKF's model;
# `odometry.noise_scale` makes it deliberately better or worse.

time_step: 0.01              # [s] fixed physics step
real_time_factor: 1.0        # [-] sim seconds per wall second (SimClock); <= 0 runs free
wall_height: 2.0             # [m] walls, furniture and door leaves (all from the occupancy map)
obstacle_height: 0.45        # [m] the other robots (TurtleBot 2 with plates and sensor)
collision_margin: 0.005      # [m] Bullet margin, kept inside every shape
contact_tolerance: 0.002     # [m] gaps up to this are reported as contact events
penetration_tolerance: 0.0005  # [m] deepest accepted penetration of the robot
max_substep_translation: 0.02  # [m] robot motion is collision-checked in chunks of this
obstacle_clearance: 0.5      # [m] other robots pause rather than come closer to ours: they
                             #     yield at a safety distance that leaves ours room to steer
                             #     around them (at 0.02 a head-on meeting deadlocks: neither
                             #     can pass)
obstacle_turn_back: 3.0      # [s] an other robot that has waited this long for ours turns
                             #     back along its path (<= 0, the default: it waits forever)
dynamic_obstacles: true      # simulate the world's `dynamic_obstacles`
seed: 1                      # odometry noise seed (report it with results)

robot:                       # collision body: cylinder, radius = the world's robot.radius
  height: 0.2                # [m] Kobuki base
  mass: 6.0                  # [kg] informative: the body is kinematic

drive:                       # TurtleBot 2 (Kobuki) limits
  max_linear_speed: 0.5      # [m/s]
  max_angular_speed: 1.9     # [rad/s] (~110 deg/s)
  max_linear_accel: 1.0      # [m/s^2], also braking (turtlebot velocity smoother)
  max_angular_accel: 3.0     # [rad/s^2]
  command_timeout: 0.5       # [s] without a command -> stop (Kobuki ~0.6 s); 0 = never

doors:
  human_trigger_distance: 1.0  # [m] robot centre to door centre: "waiting in front"
  human_wait_time: 3.0         # [s] waiting (nearly stopped) before a person opens it
  human_stop_speed: 0.05       # [m/s] |v| that counts as stopped
  human_stop_turn_rate: 0.2    # [rad/s] |w| that counts as stopped
  human_doors_close: false     # close a human door again once the robot has left
  auto_trigger_distance: 1.0   # [m] robot centre to door centre that opens an automatic door
  auto_open_delay: 0.5         # [s] the opening motion (the leaf still blocks meanwhile)
  auto_close_distance: 1.2     # [m] beyond this (>= trigger) the close timer runs
  auto_close_delay: 2.0        # [s] beyond the close distance before it closes
                               #     (never onto the robot or another robot)

odometry:                    # segment-exact noise, see include/mptp/sim/odometry.h
  path_tolerance: 0.1        # [m] cut a segment when path length - straight distance exceeds this
  rotation_tolerance: 0.3    # [rad] cut when sum|dtheta| - (|drot1|+|drot2|) exceeds this
  max_segment_length: 0.0    # [m] cut longer straight segments; 0 = never
  noise_scale: 1.0           # [-] multiplies alpha1..alpha4 of config/belief.yaml
