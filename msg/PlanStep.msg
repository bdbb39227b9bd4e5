# One action of a task-motion plan.
string action                 # schema name, e.g. goto_region
string[] arguments            # e.g. [r, s, c3]
float64 start                 # [s] after the plan's start
float64 duration              # [s]
float64 cost                  # increase of the plan metric caused by this action
bool feasible                 # the motion module's verdict (always true under the prune policy)
string infeasible_reason
string[] value_names          # values the semantic attachment returned (external, bound, length, ...)
float64[] values
geometry_msgs/PoseWithCovariance[] path   # motion plan: pose and belief covariance at every roadmap node
