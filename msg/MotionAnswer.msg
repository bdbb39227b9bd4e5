# The motion module's answer to one MotionQuery.
bool ok                       # false: `error` says why (e.g. unknown region)
string error
string[] value_names          # indirect function values, e.g. [external, bound, length]
float64[] values
bool feasible
string reason                 # why infeasible
geometry_msgs/PoseWithCovariance[] path
mptp/GeometricContext successor
