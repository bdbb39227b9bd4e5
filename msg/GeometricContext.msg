# The geometric part of a planning state (mptp::task::GeometricContext):
# where the robot is on the roadmap, its belief, and the roadmap edits made so
# far (e.g. opened doors), so the motion service is stateless.
string location               # current region (or door) name; "" = unknown
int32 roadmap_node            # -1 = none (plan from the pose in `mean`)
float64[3] mean               # x [m], y [m], theta [rad]
float64[9] covariance         # row-major 3x3 [m^2, rad^2]
string[] roadmap_edits        # sorted
string extension_key          # attachment-specific
float64[] extension
