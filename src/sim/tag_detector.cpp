#include "mptp/sim/tag_detector.h"

#include <apriltag/apriltag.h>
#include <apriltag/apriltag_pose.h>
#include <apriltag/common/matd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <tuple>
#include <utility>

#include "mptp/sim/tag_family.h"

namespace mptp {
namespace sim {

namespace {

// The Debian/Ubuntu libapriltag.so.3 does not export matd_destroy. A matd_t is
// one calloc'd block (its data is a flexible array member), which is exactly
// what matd_destroy frees, so free() releases the pose matrices correctly.
void destroyMatrix(matd_t* m) { std::free(m); }

// Measured: a noise-free rendered tag is detected 0.5 px right of and below
// its projected corners, in both axes and at every distance and angle.
constexpr double kApriltagPixelOffset = 0.5;

}  // namespace

struct TagDetector::Impl {
  std::shared_ptr<apriltag_family> family;
  apriltag_detector_t* detector = nullptr;
  ~Impl() {
    if (detector != nullptr) apriltag_detector_destroy(detector);
  }
};

Status validateDetectorOptions(const DetectorOptions& o) {
  if (!(o.quad_decimate >= 1.0) || !std::isfinite(o.quad_decimate)) {
    return Status::inputError("detector.quad_decimate must be >= 1");
  }
  if (!(o.quad_sigma >= 0.0) || !std::isfinite(o.quad_sigma)) {
    return Status::inputError("detector.quad_sigma must be >= 0");
  }
  if (o.nthreads < 1 || o.nthreads > 64) {
    return Status::inputError("detector.nthreads must be in [1, 64]");
  }
  if (!std::isfinite(o.decode_sharpening) || o.decode_sharpening < 0.0) {
    return Status::inputError("detector.decode_sharpening must be >= 0");
  }
  if (o.max_hamming < 0 || o.max_hamming > 3) {
    return Status::inputError("detector.max_hamming must be in [0, 3]");
  }
  if (!std::isfinite(o.min_decision_margin) || o.min_decision_margin < 0.0) {
    return Status::inputError("detector.min_decision_margin must be >= 0");
  }
  return Status::ok();
}

Result<TagDetector> TagDetector::create(const DetectorOptions& options) {
  Status s = validateDetectorOptions(options);
  if (!s) return s;
  auto impl = std::make_unique<Impl>();
  impl->family = makeTag36h11Family();
  impl->detector = apriltag_detector_create();
  if (impl->detector == nullptr) return Status::internal("apriltag_detector_create failed");
  apriltag_detector_add_family_bits(impl->detector, impl->family.get(), options.max_hamming);
  impl->detector->quad_decimate = static_cast<float>(options.quad_decimate);
  impl->detector->quad_sigma = static_cast<float>(options.quad_sigma);
  impl->detector->nthreads = options.nthreads;
  impl->detector->refine_edges = options.refine_edges;
  impl->detector->decode_sharpening = options.decode_sharpening;
  return TagDetector(std::move(impl), options);
}

TagDetector::TagDetector(std::unique_ptr<Impl> impl, const DetectorOptions& options)
    : impl_(std::move(impl)), options_(options) {}
TagDetector::TagDetector(TagDetector&&) noexcept = default;
TagDetector& TagDetector::operator=(TagDetector&&) noexcept = default;
TagDetector::~TagDetector() = default;

Result<std::vector<TagDetection>> TagDetector::detect(const cv::Mat& gray,
                                                      const Intrinsics& k,
                                                      const TagSizeLookup& tag_size) const {
  if (gray.type() != CV_8UC1 || gray.empty()) {
    return Status::inputError("TagDetector::detect needs a non-empty CV_8UC1 image");
  }
  if (gray.cols >= 32768 || gray.rows >= 32768) {
    return Status::inputError("TagDetector::detect: image too large for apriltag");
  }
  image_u8_t im{gray.cols, gray.rows, static_cast<int32_t>(gray.step[0]),
                const_cast<uint8_t*>(gray.ptr<uint8_t>(0))};
  zarray_t* raw = apriltag_detector_detect(impl_->detector, &im);
  std::vector<TagDetection> out;
  for (int i = 0; i < zarray_size(raw); ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(raw, i, &det);
    if (det->decision_margin < options_.min_decision_margin) continue;
    const double size = tag_size ? tag_size(det->id) : 0.0;
    if (!(size > 0.0)) continue;
    TagDetection d;
    d.tag_id = det->id;
    d.hamming = det->hamming;
    d.decision_margin = det->decision_margin;
    // libapriltag puts the centre of pixel (u, v) at (u + 0.5, v + 0.5); our
    // pixel coordinates (OpenCV's) put it at (u, v). Shift the corners, and
    // give estimate_tag_pose the principal point in apriltag's convention.
    d.center = Eigen::Vector2d(det->c[0] - kApriltagPixelOffset, det->c[1] - kApriltagPixelOffset);
    for (int c = 0; c < 4; ++c) {
      d.corners[c] = Eigen::Vector2d(det->p[c][0] - kApriltagPixelOffset,
                                     det->p[c][1] - kApriltagPixelOffset);
    }
    apriltag_detection_info_t info{det, size, k.fx, k.fy, k.cx + kApriltagPixelOffset,
                                   k.cy + kApriltagPixelOffset};
    apriltag_pose_t pose{nullptr, nullptr};
    d.pose_error = estimate_tag_pose(&info, &pose);
    if (pose.R == nullptr || pose.t == nullptr) {
      if (pose.R) destroyMatrix(pose.R);
      if (pose.t) destroyMatrix(pose.t);
      continue;
    }
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) d.rotation(r, c) = MATD_EL(pose.R, r, c);
      d.translation(r) = MATD_EL(pose.t, r, 0);
    }
    destroyMatrix(pose.R);
    destroyMatrix(pose.t);
    if (!d.translation.allFinite() || !d.rotation.allFinite()) continue;
    out.push_back(d);
  }
  apriltag_detections_destroy(raw);
  std::sort(out.begin(), out.end(), [](const TagDetection& a, const TagDetection& b) {
    return std::make_tuple(a.tag_id, a.center.x(), a.center.y()) <
           std::make_tuple(b.tag_id, b.center.x(), b.center.y());
  });
  return out;
}

}  // namespace sim
}  // namespace mptp
