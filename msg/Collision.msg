# A contact of the simulated robot with another body during one physics step
# (one message per body per step while in contact).
# header.stamp: sim time at the end of the step; header.frame_id: map.
string KIND_WALL=wall
string KIND_DOOR=door
string KIND_OBSTACLE=obstacle
Header header
string kind                   # wall | door | obstacle
string name                   # "walls", the door's name or the other robot's name
geometry_msgs/Point point_on_robot   # [m], map frame
geometry_msgs/Point point_on_other   # [m], map frame
geometry_msgs/Vector3 normal  # unit, from the other body towards the robot
float64 distance              # [m] signed gap; negative = penetration
bool blocked                  # the commanded motion was cut short in this step (bumper stop)
