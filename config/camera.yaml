# camera.yaml — the simulated AprilTag camera (mptp::sim::AprilTagCameraConfig),
# loaded with sim::loadCameraConfig("config/camera.yaml"). This is the robot's
# camera, not the planner's model of it: it draws every tag in its frustum that
# nothing hides, and libapriltag decides what is detected. The planner's
# sensing limits (config/belief.yaml `camera`, `sensing_override`) are fitted to
# this camera's detections by calibration; nothing here is read by the planner,
# and nothing of the planner's is read here.
#
# Every key is optional (default shown); unknown keys are rejected.
# Units follow REP-103: metres, radians; gray levels are 0..255.

# ---------------------------------------------------------------------------
# Pinhole intrinsics [px], no lens distortion: the standard Kinect/Xtion RGB
# calibration at VGA (ROS openni/freenect default camera_info: fx = fy = 525,
# principal point at the image centre).
# ---------------------------------------------------------------------------
intrinsics:
  width: 640
  height: 480
  fx: 525.0
  fy: 525.0
  cx: 319.5
  cy: 239.5

# ---------------------------------------------------------------------------
# Mounting of the optical centre on the robot (base_link: x forward, y left,
# z up). Default: a TurtleBot 2 with the camera on its top plate, on the
# robot's vertical axis at the height of the worlds' tag centres (0.4 m),
# looking along the heading. With x = y = 0 the camera measures range and
# bearing from the robot centre, exactly what the planner's observation model
# predicts; an offset is compensated when the detected pose is moved into
# base_link, but the planner's detectability test (evaluated at the robot
# centre) then differs slightly from what the camera sees.
# ---------------------------------------------------------------------------
mount:
  x: 0.0        # [m] forward of the robot centre
  y: 0.0        # [m] left of the robot centre
  z: 0.4        # [m] above the floor
  yaw: 0.0      # [rad] optical axis relative to the heading (+ = left)
  pitch: 0.0    # [rad] tilt; + = down. In (-pi/2, pi/2).

# ---------------------------------------------------------------------------
# Image formation. Tags are drawn with a perspective warp on a canvas
# `supersampling` times finer than the image, box-filtered down (anti-aliasing:
# edge positions are resolved to 1/supersampling px); the frame is scaled by its
# exposure, smeared by the camera's yaw during the exposure, blurred, then
# Gaussian noise is added (seeded, reproducible).
# ---------------------------------------------------------------------------
render:
  supersampling: 4        # [-] canvas px per image px per axis, 1..16
  background_level: 128   # [0-255] mid-gray walls
  white_level: 230        # [0-255] paper and white cells
  black_level: 25         # [0-255] printed black cells
  noise_sigma: 2.0        # [gray levels] std of additive pixel noise (a well-lit
                          # VGA sensor shows ~1-3); 0 = noise-free
  blur_sigma: 1.0         # [px] Gaussian blur std before noise; 0 = none. A
                          # Kinect-class VGA image (Bayer demosaicing, cheap
                          # lens) is soft: about a pixel.
  margin_cells: 1         # [cells] white paper around the pattern's own 1-cell
                          # white border (one cell = tag_size / 8)
  exposure_time: 0.0167   # [s] 1/60 s: half the 30 Hz frame period, the auto
                          # exposure of a consumer VGA sensor under office light
                          # (300-500 lux). Turning at w rad/s smears the image by
                          # fx w exposure_time px (9 px at 1 rad/s).
  exposure_jitter: 0.05   # [-] frame-to-frame exposure variation (auto-exposure
                          # hunting, mains flicker): 5 % of every level

# ---------------------------------------------------------------------------
# libapriltag detector (apriltag_detector_t), family tag36h11.
# ---------------------------------------------------------------------------
detector:
  quad_decimate: 1.0        # [-] >= 1; 2 doubles speed but halves the range at which
                            # tags are found
  quad_sigma: 0.0           # [px] blur before quad detection
  nthreads: 1               # [-] 1 keeps the detector's work order deterministic
  refine_edges: true        # snap quad edges to image gradients (sub-pixel corners)
  decode_sharpening: 0.25   # [-] library default
  max_hamming: 1            # [bits] errors corrected (0..3); 2+ raises false positives
  min_decision_margin: 0.0  # [-] drop weaker decodes; 0 keeps everything decoded

# ---------------------------------------------------------------------------
# Which tags are drawn: every tag in the frustum, printed side towards the
# camera, not hidden by a wall, door or other robot (Bullet ray tests).
# ---------------------------------------------------------------------------
drawing:
  max_range: 20.0      # [m] not drawn beyond (a cost cut: a 0.2 m tag is then
                       # 5 px wide, under a pixel per cell; none is detected)
  tag_clearance: 0.15  # [m] the occlusion test ignores the last tag_clearance
                       # metres before the tag (its carrier)
