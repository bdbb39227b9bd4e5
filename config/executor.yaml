# executor_node parameters (private namespace ~).
# plan_service: the task planner's plan service, used to plan a mission given
#   by goal_regions and to replan from the current belief. (string)
plan_service: /task_planner/plan
# rate: control loop rate [Hz, sim time]. (double, default 20)
rate: 20.0
# eta: the mission's uncertainty budget tr(Sigma) [m^2 + rad^2] (office 3.0,
#   corridor 0.75); <= 0 disables the check. (double, default 3.0)
eta: 3.0
# eta_factor: execution fails (and replans) when the belief's trace exceeds
#   eta * eta_factor for eta_grace seconds: the planner's budget holds at goal
#   nodes, the trace may peak between them. (double, default 1.5)
eta_factor: 1.5
# trace_factor: ... or exceeds trace_factor times the plan's own trace at the
#   current waypoint (after a replan from an uncertain belief the plan expects
#   it). (double, default 2)
trace_factor: 2.0
# eta_grace: [s] how long the trace may exceed the limit. (double, default 2)
eta_grace: 2.0
# max_replans: give up after this many replans in a row without completing a
#   step (a long mission may recover many times). (int, default 5)
max_replans: 5
# wait_scale: a non-motion step (collect_document, ...) waits its PDDL
#   duration times this [s]. (double, default 0.25)
wait_scale: 0.25
# step_timeout_base: [s] a step fails after this plus 3x its path length at
#   0.3 m/s. (double, default 60)
step_timeout_base: 60.0
# use_scan: local reactive avoidance from the `scan` topic. (bool, default true)
use_scan: true
# scan_range: [m] obstacle points beyond this are ignored. (double, default 1.5)
scan_range: 1.5
# replan_time_limit: [s] the planner's time limit for a replan. (double, default 60)
replan_time_limit: 60.0
# anytime: plan requests use the planner's anytime mode, so a plan (the best
#   found within replan_time_limit) always comes back. (bool, default true)
anytime: true
# path_follower_config: the core path follower's YAML. (string)
path_follower_config: config/path_follower.yaml
# world_file: the world whose occupancy map tells wall points from other
#   obstacles in the scan (each point placed in the map with the current
#   estimate). Wall points only stop the robot before contact (the planned
#   path already keeps clear of walls); the rest (other robots, closed doors)
#   are avoided reactively. "" treats every point as an obstacle. (string, default "")
world_file: ""
# wall_tolerance: [m] a scan point this close to an occupied map cell is a
#   wall point; covers the estimate's error. (double, default 0.3)
wall_tolerance: 0.3
# Localisation integrity (needs world_file): while a motion step runs, if fewer
# than map_match_min of the scan's points (with at least map_check_min_points
# points) fall on the map's walls for map_check_time seconds — within
# max(wall_tolerance, map_check_sigmas x sqrt(var_xy + range^2 var_theta)), the
# belief's own error at that range — the estimate disagrees with the map by
# more than the belief admits (an overconfident filter, e.g. a 2 m error after
# a long landmark-free stretch). The executor then widens the belief around
# its mean (publishes `initialpose`: position sigma >= lost_position_sigma,
# heading sigma >= lost_heading_sigma; keep 2 sigma^2 below eta x eta_factor)
# and replans from it; the uncertainty cost steers the new plan by landmarks.
map_check: true               # (bool, default true)
map_match_min: 0.5            # [-] (double, default 0.5)
map_check_min_points: 40      # [-] (int, default 40)
map_check_time: 3.0           # [s] (double, default 3)
map_check_sigmas: 3.0         # [-] (double, default 3)
lost_position_sigma: 1.0      # [m] (double, default 1.0)
lost_heading_sigma: 0.2       # [rad] (double, default 0.2)
# Recovery by scan matching (needs world_file): when the follower has been held
# up by obstacle points for scan_match_after seconds (typically a wall where
# the estimate puts a doorway), the scan is matched against the map within the
# belief's own 3-sigma window (execution::matchScan, correlative brute force);
# an accepted match (most points on walls, clearly more than at the estimate)
# re-initialises the belief (`initialpose`, with the spread of the near-best
# poses as covariance) and the executor replans from it.
scan_match_recovery: true     # (bool, default true)
scan_match_after: 5.0         # [s] (double, default 5)
scan_match_retry: 15.0        # [s] after a rejected match (double, default 15)
# Replanning around a parked obstacle (needs world_file): when a motion step
# times out (or is reported blocked) while the follower is held up by scan
# points that are not walls (another robot parked in a doorway), the executor
# records a blocked disc at them: the points within obstacle_cluster of the
# nearest one, placed in the map frame with the current belief mean; centre =
# their centroid, radius = their largest distance from it + obstacle_margin.
# The replan request carries it (and every disc recorded less than
# obstacle_memory seconds of sim time ago) as roadmap_edits "blocked:X,Y,R";
# the planner keeps its paths R + robot radius + the roadmap's clearance margin
# from the centre. The event reads "replanned: time-out of (...), around
# obstacle at (x, y) r R m". If no plan avoids the discs, the executor forgets
# them and replans without them (waits for the way to clear, an event says so).
avoid_obstacles: true         # (bool, default true)
obstacle_cluster: 0.6         # [m] (double, default 0.6)
obstacle_margin: 0.15         # [m] covers the far side of the obstacle and the estimate's error (double, default 0.15)
obstacle_memory: 300.0        # [s, sim time] a disc is forgotten this long after it was recorded (double, default 300)
# After a rejected (ambiguous) match, turn on the spot by look_around_turn
# (alternating sides) for another view of the walls and match again at once:
# a view along a corridor fixes the position along it. 0 disables.
look_around_turn: 1.2         # [rad] (double, default 1.2)
look_around_speed: 0.6        # [rad/s] (double, default 0.6)
# Lockstep with sim_node (see config/sim_node.yaml): while a goal runs, hold
# the simulator at most this far ahead of the control loop [s, sim time]; the
# loop then runs at `rate` of sim time however slow the machine, and sim time
# stands still while the executor plans or matches a scan. 0 disables.
sim_hold_ahead: 0.25          # (double, default 0.25)
# A plan request that fails in transport (the plan service is not there, the
# call drops, or the planner answers TRANSPORT_FAILURE because its motion
# service was lost) is sent again up to replan_retries times, waiting
# replan_backoff, then twice as long each time [s, wall time]; the other
# answers (no plan, input error, ...) are not retried.
replan_retries: 5             # (int, default 5)
replan_backoff: 0.5           # [s] (double, default 0.5)
# Mission records: a goal with a mission_id is recorded in
# <state_dir>/<mission_id>.yaml (its goal, the facts achieved, the counters;
# rewritten when a step completes, atomically). A goal re-sent with the same
# id - by mission_node when a restarted executor comes back - resumes from
# the current belief and the achieved facts; a finished mission is answered
# from its record. "" = $ROS_HOME/mptp_missions ($HOME/.ros/mptp_missions).
state_dir: ""                 # (string, default "")
