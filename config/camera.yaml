# camera.yaml — the simulated AprilTag camera (mptp::sim::AprilTagCameraConfig).
#
# The intrinsics (image_width, image_height, fx) and the tag-size thresholds
# (min_tag_pixels, min_foreshortening) are NOT here: they are the `camera`
# section of config/belief.yaml, from which the planner derives its sensing
# limits, so the camera renders with exactly the camera the planner assumes.
# Load both with sim::loadCameraConfig("config/camera.yaml", "config/belief.yaml").
# fy = fx (square pixels), principal point at the image centre ((w-1)/2, (h-1)/2),
# no lens distortion.
#
# Every key is optional (default shown); unknown keys are rejected.
# Units follow REP-103: metres, radians; gray levels are 0..255.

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
# edge positions are resolved to 1/supersampling px), optionally blurred, then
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
                          # lens) is soft: with 1.0 the detection rate falls
                          # off below ~2.5 px per cell (bench/camera_bench), just
                          # under belief.yaml's min_tag_pixels = 24 (3 px/cell);
                          # with 0.0 tags are found down to ~2 px per cell.
  margin_cells: 1         # [cells] white paper around the pattern's own 1-cell
                          # white border (one cell = tag_size / 8)

# ---------------------------------------------------------------------------
# libapriltag detector (apriltag_detector_t), family tag36h11.
# ---------------------------------------------------------------------------
detector:
  quad_decimate: 1.0        # [-] >= 1; 2 doubles speed but needs ~2x min_tag_pixels
                            # in belief.yaml (see its comment)
  quad_sigma: 0.0           # [px] blur before quad detection
  nthreads: 1               # [-] 1 keeps the detector's work order deterministic
  refine_edges: true        # snap quad edges to image gradients (sub-pixel corners)
  decode_sharpening: 0.25   # [-] library default
  max_hamming: 1            # [bits] errors corrected (0..3); 2+ raises false positives
  min_decision_margin: 0.0  # [-] drop weaker decodes; 0 keeps everything decoded

# ---------------------------------------------------------------------------
# Which tags are drawn at all (then the detector decides what it finds).
# ---------------------------------------------------------------------------
gating:
  # Draw only tags the planner's sensing model (belief::SensingLimits derived
  # from belief.yaml's camera with the landmark's own tag_size) says are
  # detectable: range, field of view, viewing angle. false: draw every tag in
  # front of the camera within max_range.
  gate_with_sensing_limits: true
  max_range: 20.0      # [m] never draw tags farther than this from the camera
  tag_clearance: 0.15  # [m] default occlusion test (World::hasLineOfSight) ignores
                       # the last tag_clearance metres before the tag (its carrier)
