/**
 * @file tag_renderer.h
 * @brief Renders AprilTag landmarks into a simulated grayscale camera image.
 *
 * Each tag is its tag36h11 bit pattern (apriltag_to_image: the black square of
 * width_at_border = 8 cells inside a 1-cell white border) plus `margin_cells`
 * more cells of white paper, drawn as a planar square centred at the
 * landmark's (x, y, z) and facing its yaw. The black square's edge is the
 * landmark's tag_size, so one cell is tag_size / 8. The texture is warped into
 * the image by the homography of its four corners projected through the
 * pinhole model (cv::warpPerspective, nearest texel, so cell edges are sharp)
 * into a patch `supersampling` times finer than the image pixels it covers;
 * the patch is box-filtered down (anti-aliasing: each image pixel gets its
 * area-weighted coverage, edges resolved to 1/supersampling px). The whole
 * image is then exposed: scaled by this frame's exposure (auto-exposure and
 * flicker vary it between frames), smeared horizontally by the camera's yaw
 * during the exposure (motion blur: a box of fx |yaw rate| exposure_time px),
 * Gaussian-blurred (defocus), and Gaussian pixel noise from a seeded
 * mptp::Random is added.
 */
#ifndef MPTP_SIM_TAG_RENDERER_H
#define MPTP_SIM_TAG_RENDERER_H

#include <Eigen/Core>
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <opencv2/core.hpp>
#include <vector>

#include "mptp/common/random.h"
#include "mptp/common/status.h"
#include "mptp/sim/pinhole_camera.h"
#include "mptp/sim/tag_family.h"
#include "mptp/world/world.h"

namespace mptp {
namespace sim {

/// @brief Image formation parameters (gray levels are 0..255).
struct RenderOptions {
  int supersampling = 4;           ///< patch pixels per image pixel per axis, in [1, 16]
  double background_level = 128.0; ///< mid-gray walls
  double white_level = 230.0;      ///< white paper and white cells
  double black_level = 25.0;       ///< black cells (ink reflects a little)
  double noise_sigma = 2.0;        ///< std of additive Gaussian pixel noise, >= 0
  double blur_sigma = 1.0;         ///< Gaussian blur std [px] before noise; 0 = none
  int margin_cells = 1;            ///< white paper beyond the pattern's own border [cells]
  /// [s] exposure time: the image integrates the scene over it, so a camera
  /// turning at yaw rate w smears it by fx |w| exposure_time px. 0 = none.
  double exposure_time = 0.0;
  /// [-] relative standard deviation of a frame's exposure (all its levels
  /// scale by one draw of N(1, jitter), clamped to [0.5, 1.5]). 0 = none.
  double exposure_jitter = 0.0;
};

/// @brief Checks ranges (supersampling >= 1, levels in [0, 255], sigmas >= 0...).
Status validateRenderOptions(const RenderOptions& options);

/**
 * @brief A tag as projected into the image.
 *
 * Corners of the black square are in apriltag's order: tag coordinates
 * (-1, 1), (1, 1), (1, -1), (-1, -1) with x right and y down on the printed
 * pattern, i.e. bottom-left, bottom-right, top-right, top-left as printed —
 * the order of apriltag_detection_t::p.
 */
struct TagProjection {
  std::array<Eigen::Vector2d, 4> corners;  ///< black-square corners [px]
  Eigen::Vector2d center{0, 0};            ///< tag centre [px]
  Eigen::Vector3d center_optical{0, 0, 0}; ///< tag centre in the optical frame [m]
  /// @brief Mean edge length of the projected black square [px].
  double meanEdgePixels() const;
};

/// @brief Draws tag36h11 landmarks with a perspective warp.
class TagRenderer {
 public:
  /// @brief A renderer; fails with kInputError on invalid options.
  static Result<TagRenderer> create(const RenderOptions& options);

  const RenderOptions& options() const { return options_; }

  /**
   * @brief Projection of a landmark's tag seen from the optical frame whose
   *        pose in the map is `map_from_optical`; nullopt unless the whole
   *        printed sheet is in front of the camera (z >= kNearPlane) and its
   *        printed side faces the camera.
   */
  std::optional<TagProjection> project(const PinholeCamera& camera,
                                       const Eigen::Isometry3d& map_from_optical,
                                       const world::Landmark& landmark) const;

  /**
   * @brief Renders `landmarks` (far to near, so nearer tags cover farther
   *        ones) over the background; those that project() rejects or whose
   *        tag_id is not in tag36h11 are skipped. Returns a CV_8UC1 image of
   *        the camera's size. `yaw_rate` [rad/s] is the camera's rotation
   *        about the vertical during the exposure (motion blur). Noise draws
   *        come from `rng` (the exposure draw when exposure_jitter > 0, then
   *        one per pixel when noise_sigma > 0), so a seed fixes the image.
   */
  cv::Mat render(const PinholeCamera& camera, const Eigen::Isometry3d& map_from_optical,
                 const std::vector<const world::Landmark*>& landmarks, mptp::Random& rng,
                 double yaw_rate = 0.0);

  /// @brief True if tag36h11 has this id.
  bool hasTagId(int tag_id) const;

 private:
  explicit TagRenderer(const RenderOptions& options);
  /// Texture of a tag id: (total_width + 2 margin) cells, one texel per cell, CV_32F.
  const cv::Mat& texture(int tag_id);
  /// Tag-plane point of texture position (a, b) in cells from the top-left corner.
  Eigen::Vector3d tagPoint(const world::Landmark& lm, double a, double b) const;

  RenderOptions options_;
  std::shared_ptr<apriltag_family> family_;
  int total_cells_ = 10;   ///< pattern incl. its white border
  int black_cells_ = 8;    ///< the black square (width_at_border)
  std::map<int, cv::Mat> textures_;
};

}  // namespace sim
}  // namespace mptp

#endif  // MPTP_SIM_TAG_RENDERER_H
