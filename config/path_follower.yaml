# path_follower.yaml — parameters of mptp::execution::PathFollower, read by
# execution::loadPathFollowerOptions(). Every key is optional (the value shown
# is the default); unknown keys are rejected. Units: REP-103 (m, rad, s).
# The follower steers on the pose ESTIMATE it is given each tick.

max_linear_speed: 0.4          # [m/s] below the base's 0.5 m/s limit
min_linear_speed: 0.05         # [m/s] floor while driving, so the approach never stalls
max_angular_speed: 1.2         # [rad/s]
min_angular_speed: 0.15        # [rad/s] floor while turning in place (motor deadband)
max_linear_accel: 0.8          # [m/s^2] ramp of the commanded speed
decel: 0.5                     # [m/s^2] planned braking before waypoints needing a stop
heading_gain: 2.0              # [1/s] w = gain * heading error
turn_in_place_threshold: 0.6   # [rad] heading error above which it stops and turns in place
drive_threshold: 0.15          # [rad] heading error below which it drives again (hysteresis)
lookahead: 0.4                 # [m] carrot distance along the straight segment
waypoint_tolerance: 0.15       # [m] intermediate waypoint reached (or passed within 2x)
goal_tolerance: 0.08           # [m] final waypoint reached
align_final_heading: true      # turn in place to the final waypoint's theta
yaw_tolerance: 0.08            # [rad] final alignment tolerance
stuck_timeout: 8.0             # [s] without progress -> status blocked (longer than a human
                               #     door's wait, so waiting at a door is not "blocked")
progress_distance: 0.05        # [m] getting this much closer counts as progress
progress_angle: 0.1            # [rad] turning this much closer counts as progress

# Local reactive avoidance, active only when obstacle points (robot frame) are given.
robot_radius: 0.18             # [m]
avoid_margin: 0.1              # [m] lateral margin of the corridor swept ahead
stop_distance: 0.1             # [m] gap ahead at which it stops
slowdown_distance: 0.8         # [m] gap ahead at which it starts slowing
# VFH-lite: if the robot-wide corridor towards the carrot is not clear for
# avoid_influence, steer to the nearest clear direction, searched first on the
# side chosen when the blocker appeared (kept until clear), so it cannot dither.
avoid_influence: 0.7           # [m] corridor depth that must be clear to steer that way
avoid_angle_step: 0.1          # [rad] resolution of the searched directions
avoid_max_angle: 0.8           # [rad] largest deflection from the goal direction: a wall or
                               #     closed door across the way is not circumvented (it stops
                               #     in front: blocked, or a human door opens); a robot is
avoid_release_time: 1.0        # [s] clear time before the chosen side is forgotten

# Wall points (the static map's, when the executor tells them apart from the
# rest of the scan) never deflect the robot: they only slow and stop it when
# its own footprint (robot_radius + wall_margin wide) is about to touch one.
wall_margin: 0.03              # [m] lateral margin of the footprint swept ahead
wall_stop_distance: 0.05       # [m] gap ahead to a wall point at which it stops
wall_slowdown_distance: 0.3    # [m] gap ahead to a wall point at which it starts slowing
# Held up by another robot or a closed door (an obstacle point, not a wall), it
# waits for the way to clear instead of reporting "blocked" after
# stuck_timeout; the executor's step time-out still ends the wait (replan).
wait_for_obstacles: true
