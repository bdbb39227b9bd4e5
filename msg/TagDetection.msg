# One AprilTag (tag36h11) detection turned into the range-bearing measurement
# of the paper's observation model (eq. sensor_model). Range and bearing are
# computed from the DETECTED tag pose (libapriltag), moved into base_link.
int32 tag_id                  # tag36h11 id
string landmark               # id of the world landmark carrying the tag ("" if unknown)
float64 range                 # [m] planar distance base_link origin -> tag centre
float64 bearing               # [rad] in base_link, (-pi, pi], + = left (REP-103)
float64 decision_margin       # libapriltag decision margin [-] (higher = more confident)
int32 hamming                 # bits corrected by the decoder
geometry_msgs/Point position  # detected tag centre in base_link [m]
