# sim.yaml — parameters of the simulator core (mptp::sim::SimOptions), read by
# sim::loadSimOptions(). Every key is optional (the value shown is the default);
# unknown keys are rejected. Units: REP-103 (m, rad, s).
#
# Nothing here comes from the planner's models (config/belief.yaml): the
# simulated robot is the world, and the planner's models are calibrated from it.

time_step: 0.01              # [s] fixed physics step
real_time_factor: 1.0        # [-] sim seconds per wall second (SimClock); <= 0 runs free
wall_height: 2.0             # [m] walls, furniture and door leaves (all from the occupancy map)
obstacle_height: 0.45        # [m] the other robots (TurtleBot 2 with plates and sensor)
collision_margin: 0.005      # [m] Bullet margin, kept inside every shape
contact_tolerance: 0.002     # [m] gaps up to this are reported as contact events
penetration_tolerance: 0.0005  # [m] deepest accepted penetration of the robot
physics_rate: 500.0          # [Hz] fixed physics steps inside each time_step (200-1000 Hz)
obstacle_mass: 2.4           # [kg] the other robots: Kobuki bases like ours (kobuki.urdf.xacro)
obstacle_clearance: 0.5      # [m] other robots pause rather than come closer to ours: they
                             #     yield at a safety distance that leaves ours room to steer
                             #     around them (at 0.02 a head-on meeting deadlocks: neither
                             #     can pass)
obstacle_turn_back: 3.0      # [s] an other robot that has waited this long for ours turns
                             #     back along its path (<= 0, the default: it waits forever)
obstacle_max_lag: 0.1        # [m] an other robot held back further than this from its path
                             #     point (a closed door, a push) waits for its body to catch
                             #     up instead of being dragged on (about half its radius)
dynamic_obstacles: true      # simulate the world's `dynamic_obstacles`
seed: 1                      # gyro noise and bias seed (report it with results)

robot:                       # collision body: cylinder, radius = the world's robot.radius
  height: 0.2                # [m] Kobuki base
  wall_friction: 0.3         # [-] bumper on walls, doors, other robots (hard plastic, 0.2-0.4);
                             #     mass and inertia: `base`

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

# The base's physics and the Kobuki driver's odometry (issue 12 items 1-2;
# include/mptp/sim/wheel_base.h, base_odometry.h). Defaults are published
# TurtleBot 2 / Kobuki values, cited in those headers, committed before any
# calibration run. The robot is a dynamic Bullet body driven by `base`; its
# odometry is `encoders` (ticks, the driver's nominal constants, the gyro).
base:
  wheel_radius: 0.035        # [m] kobuki_driver "Kobuki Parameters": 35 mm
  wheel_separation: 0.23     # [m] same: wheelbase 230 mm
  # [-] physical = nominal * (1 + error): the calibration error the driver
  # does not know (wheel_base.h; orders from Borenstein & Feng 1996).
  left_radius_error: 0.002
  right_radius_error: -0.002
  separation_error: 0.01
  mass: 2.4                  # [kg] kobuki.urdf.xacro (small battery)
  yaw_inertia: 0.0380208     # [kg m^2] cylinder r 0.178 m, m r^2 / 2 (as kobuki.urdf.xacro)
  wheel_inertia: 6.125e-06   # [kg m^2] the xacro's 0.01 kg wheel as a cylinder of r 35 mm
  max_torque: 1.0            # [N m] kobuki_gazebo.urdf.xacro diff-drive plugin
  friction: 1.0              # [-] tyre-floor mu (kobuki_gazebo: mu1 = mu2 = 1; casters 0)
  drive_load_fraction: 0.9130435 # [-] 1 - 0.01/0.115: centre of mass 1 cm ahead of the axle
  gravity: 9.80665           # [m/s^2]
  loop_frequency: 20.0       # [rad/s] wheel velocity loop (PI) natural frequency: a design
  loop_damping: 0.7          # [-]     choice, Kobuki's firmware gains are not published

encoders:
  ticks_per_revolution: 2578.3333333 # [ticks/rev] 52 ticks/motor rev x 6545/132 (kobuki_driver docs)
  nominal_wheel_radius: 0.035    # [m] the driver's constants
  nominal_wheel_separation: 0.23 # [m]
  gyro_rate: 50.0                # [Hz] kobuki_gazebo IMU update_rate
  gyro_noise: 0.0014             # [rad/s] per sample, kobuki_gazebo rate stddev
  gyro_bias_stddev: 0.0014       # [rad/s] residual bias per run (unpublished; order of one sample's noise)
  heading_resolution: 0.000174533  # [rad] 0.01 deg, the Kobuki inertia packet's unit
  use_gyro: true                 # heading from the gyro, as kobuki_node's use_imu_heading
