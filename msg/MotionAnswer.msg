# The motion module's answer to one MotionQuery.
bool ok                       # false: `error` says why (e.g. unknown region)
string error
uint8 code                    # with ok false: the mptp StatusCode (3 input error, 4 time limit, ...); 0 = 3
string[] value_names          # indirect function values, e.g. [external, bound, length]
float64[] values
bool feasible
string reason                 # why infeasible
geometry_msgs/PoseWithCovariance[] path
mptp/GeometricContext successor
