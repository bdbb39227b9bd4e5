/**
 * @file tag_detector.h
 * @brief libapriltag (tag36h11) detection and pose estimation on grayscale
 *        images: apriltag_detector_detect, then estimate_tag_pose with each
 *        tag's black-square edge and the camera's intrinsics.
 */
#ifndef MPTP_SIM_TAG_DETECTOR_H
#define MPTP_SIM_TAG_DETECTOR_H

#include <Eigen/Core>
#include <array>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/sim/pinhole_camera.h"

namespace mptp {
namespace sim {

/// @brief apriltag_detector_t settings (see apriltag.h for their meaning).
struct DetectorOptions {
  double quad_decimate = 1.0;       ///< >= 1; 2 halves the resolution quads are found at
  double quad_sigma = 0.0;          ///< Gaussian blur [px] before quad detection
  int nthreads = 1;                 ///< worker threads
  bool refine_edges = true;         ///< snap quad edges to strong gradients
  double decode_sharpening = 0.25;  ///< sharpening of the decoded bit image
  int max_hamming = 1;              ///< bit errors corrected, in [0, 3]
  double min_decision_margin = 0.0; ///< detections with a lower margin are dropped
};

/// @brief Checks option ranges.
Status validateDetectorOptions(const DetectorOptions& options);

/// @brief One decoded tag with its pose in the camera's optical frame.
struct TagDetection {
  int tag_id = -1;
  int hamming = 0;               ///< bits corrected
  double decision_margin = 0.0;  ///< apriltag's decoding quality (higher is better)
  Eigen::Vector2d center{0, 0};  ///< [px]
  /// Black-square corners [px], apriltag order (see TagProjection).
  std::array<Eigen::Vector2d, 4> corners;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< tag frame -> optical frame
  Eigen::Vector3d translation{0, 0, 0};  ///< tag centre in the optical frame [m]
  double pose_error = 0.0;       ///< estimate_tag_pose's object-space error [m^2]
};

/// @brief Tag edge (black square) [m] of a tag id; <= 0 skips that id.
using TagSizeLookup = std::function<double(int tag_id)>;

/// @brief Owns an apriltag detector with the tag36h11 family. Move-only.
class TagDetector {
 public:
  /// @brief A detector; kInputError on invalid options.
  static Result<TagDetector> create(const DetectorOptions& options);
  TagDetector(TagDetector&&) noexcept;
  TagDetector& operator=(TagDetector&&) noexcept;
  ~TagDetector();

  const DetectorOptions& options() const { return options_; }

  /**
   * @brief Detects tags in a CV_8UC1 image and estimates the pose of each one
   *        whose size `tag_size` knows; results are sorted by tag id then
   *        centre, so equal images give equal results. kInputError on a
   *        wrong image type or size.
   */
  Result<std::vector<TagDetection>> detect(const cv::Mat& gray, const Intrinsics& intrinsics,
                                           const TagSizeLookup& tag_size) const;

 private:
  struct Impl;
  explicit TagDetector(std::unique_ptr<Impl> impl, const DetectorOptions& options);
  std::unique_ptr<Impl> impl_;
  DetectorOptions options_;
};

}  // namespace sim
}  // namespace mptp

#endif  // MPTP_SIM_TAG_DETECTOR_H
