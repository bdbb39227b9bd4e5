#include "mptp/sim/tag_renderer.h"

#include <apriltag/apriltag.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>
#include <utility>

namespace mptp {
namespace sim {

namespace {

bool isLevel(double v) { return std::isfinite(v) && v >= 0.0 && v <= 255.0; }

}  // namespace

Status validateRenderOptions(const RenderOptions& o) {
  if (o.supersampling < 1 || o.supersampling > 16) {
    return Status::inputError("render.supersampling must be in [1, 16], got " +
                              std::to_string(o.supersampling));
  }
  if (!isLevel(o.background_level) || !isLevel(o.white_level) || !isLevel(o.black_level)) {
    return Status::inputError("render gray levels must be in [0, 255]");
  }
  if (!(o.white_level > o.black_level)) {
    return Status::inputError("render.white_level must exceed render.black_level");
  }
  if (!(o.noise_sigma >= 0.0) || !std::isfinite(o.noise_sigma)) {
    return Status::inputError("render.noise_sigma must be >= 0");
  }
  if (!(o.blur_sigma >= 0.0) || !std::isfinite(o.blur_sigma)) {
    return Status::inputError("render.blur_sigma must be >= 0");
  }
  if (!(o.exposure_time >= 0.0) || !std::isfinite(o.exposure_time)) {
    return Status::inputError("render.exposure_time must be >= 0");
  }
  if (!(o.exposure_jitter >= 0.0) || !(o.exposure_jitter < 0.5)) {
    return Status::inputError("render.exposure_jitter must be in [0, 0.5)");
  }
  if (o.margin_cells < 0 || o.margin_cells > 20) {
    return Status::inputError("render.margin_cells must be in [0, 20]");
  }
  return Status::ok();
}

double TagProjection::meanEdgePixels() const {
  double sum = 0.0;
  for (int i = 0; i < 4; ++i) sum += (corners[(i + 1) % 4] - corners[i]).norm();
  return 0.25 * sum;
}

Result<TagRenderer> TagRenderer::create(const RenderOptions& options) {
  Status s = validateRenderOptions(options);
  if (!s) return s;
  return TagRenderer(options);
}

TagRenderer::TagRenderer(const RenderOptions& options)
    : options_(options), family_(makeTag36h11Family()) {
  total_cells_ = family_->total_width;
  black_cells_ = family_->width_at_border;
}

bool TagRenderer::hasTagId(int tag_id) const {
  return tag_id >= 0 && tag_id < familySize(*family_);
}

const cv::Mat& TagRenderer::texture(int tag_id) {
  auto it = textures_.find(tag_id);
  if (it != textures_.end()) return it->second;
  image_u8_t* pattern = apriltag_to_image(family_.get(), tag_id);
  const int m = options_.margin_cells;
  const int n = pattern->width + 2 * m;
  cv::Mat tex(n, n, CV_32F, cv::Scalar(options_.white_level));
  for (int r = 0; r < pattern->height; ++r) {
    for (int c = 0; c < pattern->width; ++c) {
      const bool white = pattern->buf[r * pattern->stride + c] > 127;
      tex.at<float>(r + m, c + m) =
          static_cast<float>(white ? options_.white_level : options_.black_level);
    }
  }
  image_u8_destroy(pattern);
  return textures_.emplace(tag_id, std::move(tex)).first->second;
}

Eigen::Vector3d TagRenderer::tagPoint(const world::Landmark& lm, double a, double b) const {
  const double cell = lm.tag_size / black_cells_;
  const double half = 0.5 * (total_cells_ + 2 * options_.margin_cells);
  // Seen by a viewer facing the tag, "right" on the pattern is the tag normal
  // (cos yaw, sin yaw) turned clockwise; "up" is +z.
  const Eigen::Vector3d right(-std::sin(lm.yaw), std::cos(lm.yaw), 0.0);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  return Eigen::Vector3d(lm.x, lm.y, lm.z) + (a - half) * cell * right + (half - b) * cell * up;
}

std::optional<TagProjection> TagRenderer::project(const PinholeCamera& camera,
                                                  const Eigen::Isometry3d& map_from_optical,
                                                  const world::Landmark& lm) const {
  const Eigen::Isometry3d optical_from_map = map_from_optical.inverse();
  const Eigen::Vector3d centre(lm.x, lm.y, lm.z);
  const Eigen::Vector3d normal(std::cos(lm.yaw), std::sin(lm.yaw), 0.0);
  // The printed side must face the camera.
  if (!(normal.dot(map_from_optical.translation() - centre) > 0.0)) return std::nullopt;
  const double n = total_cells_ + 2 * options_.margin_cells;
  for (double a : {0.0, n}) {
    for (double b : {0.0, n}) {
      if (!((optical_from_map * tagPoint(lm, a, b)).z() >= PinholeCamera::kNearPlane)) {
        return std::nullopt;
      }
    }
  }
  TagProjection proj;
  proj.center_optical = optical_from_map * centre;
  proj.center = *camera.project(proj.center_optical);
  const double half = 0.5 * n;
  const double hb = 0.5 * black_cells_;
  const int tx[4] = {-1, 1, 1, -1};
  const int ty[4] = {1, 1, -1, -1};
  for (int i = 0; i < 4; ++i) {
    proj.corners[i] =
        *camera.project(optical_from_map * tagPoint(lm, half + tx[i] * hb, half + ty[i] * hb));
  }
  return proj;
}

cv::Mat TagRenderer::render(const PinholeCamera& camera, const Eigen::Isometry3d& map_from_optical,
                            const std::vector<const world::Landmark*>& landmarks,
                            mptp::Random& rng, double yaw_rate) {
  const Intrinsics& k = camera.intrinsics();
  const int s = options_.supersampling;
  cv::Mat image(k.height, k.width, CV_32F, cv::Scalar(options_.background_level));
  const Eigen::Isometry3d optical_from_map = map_from_optical.inverse();

  // Far to near (painter's algorithm).
  std::vector<std::pair<double, const world::Landmark*>> order;
  for (const world::Landmark* lm : landmarks) {
    if (lm == nullptr || !hasTagId(lm->tag_id) || !(lm->tag_size > 0.0)) continue;
    const double depth = (optical_from_map * Eigen::Vector3d(lm->x, lm->y, lm->z)).norm();
    order.emplace_back(depth, lm);
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });

  const double n = total_cells_ + 2 * options_.margin_cells;
  for (const auto& entry : order) {
    const world::Landmark& lm = *entry.second;
    if (!project(camera, map_from_optical, lm)) continue;
    // The sheet's corners in the image, and the image pixels they cover.
    const double ca[4] = {0.0, n, n, 0.0};
    const double cb[4] = {0.0, 0.0, n, n};
    Eigen::Vector2d px[4];
    double xmin = 1e18, ymin = 1e18, xmax = -1e18, ymax = -1e18;
    for (int i = 0; i < 4; ++i) {
      px[i] = *camera.project(optical_from_map * tagPoint(lm, ca[i], cb[i]));
      xmin = std::min(xmin, px[i].x());
      xmax = std::max(xmax, px[i].x());
      ymin = std::min(ymin, px[i].y());
      ymax = std::max(ymax, px[i].y());
    }
    const double lim = 1e6;  // keeps the casts below defined for near-plane tags
    const int x0 = std::max(0, static_cast<int>(std::floor(std::max(xmin, -lim))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::max(ymin, -lim))));
    const int x1 = std::min(k.width - 1, static_cast<int>(std::ceil(std::min(xmax, lim))));
    const int y1 = std::min(k.height - 1, static_cast<int>(std::ceil(std::min(ymax, lim))));
    if (x1 < x0 || y1 < y0) continue;  // entirely outside the image
    // Supersample only the covered pixels: a patch s times finer, starting
    // from the current content (so tags drawn before stay under this one).
    const cv::Rect roi(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
    cv::Mat patch;
    cv::resize(image(roi), patch, cv::Size(roi.width * s, roi.height * s), 0.0, 0.0,
               cv::INTER_NEAREST);
    // Texture corners (texel centres at integers) -> patch pixels (patch pixel
    // centres at integers; image coordinate x is patch s (x - x0 + 0.5) - 0.5).
    cv::Point2f src[4], dst[4];
    for (int i = 0; i < 4; ++i) {
      src[i] = cv::Point2f(static_cast<float>(ca[i] - 0.5), static_cast<float>(cb[i] - 0.5));
      dst[i] = cv::Point2f(static_cast<float>(s * (px[i].x() - x0 + 0.5) - 0.5),
                           static_cast<float>(s * (px[i].y() - y0 + 0.5) - 0.5));
    }
    const cv::Mat h = cv::getPerspectiveTransform(src, dst);  // texture -> patch
    cv::warpPerspective(texture(lm.tag_id), patch, h, patch.size(), cv::INTER_NEAREST,
                        cv::BORDER_TRANSPARENT);
    if (s > 1) {
      cv::Mat down;
      cv::resize(patch, down, roi.size(), 0.0, 0.0, cv::INTER_AREA);  // box filter
      down.copyTo(image(roi));
    } else {
      patch.copyTo(image(roi));
    }
  }

  // Exposure: this frame's gain on every level.
  if (options_.exposure_jitter > 0.0) {
    const double gain = std::clamp(rng.normal(1.0, options_.exposure_jitter), 0.5, 1.5);
    image *= gain;
  }
  // Motion blur: while the shutter is open the camera turns by |w| T, which
  // moves the image horizontally by fx |w| T px near the optical axis; the
  // pixel integrates a box of that length.
  const double smear = k.fx * std::abs(yaw_rate) * options_.exposure_time;
  if (smear > 1e-3) {
    const int half = static_cast<int>(std::ceil(0.5 * smear));
    cv::Mat kernel(1, 2 * half + 1, CV_32F, cv::Scalar(0.0f));
    for (int i = -half; i <= half; ++i) {
      // Overlap of the texel [i - 0.5, i + 0.5] with the box [-L/2, L/2].
      const double lo = std::max(i - 0.5, -0.5 * smear), hi = std::min(i + 0.5, 0.5 * smear);
      kernel.at<float>(0, i + half) = static_cast<float>(std::max(0.0, hi - lo) / smear);
    }
    cv::filter2D(image, image, -1, kernel, cv::Point(-1, -1), 0.0, cv::BORDER_REPLICATE);
  }
  if (options_.blur_sigma > 0.0) {
    cv::GaussianBlur(image, image, cv::Size(0, 0), options_.blur_sigma, options_.blur_sigma,
                     cv::BORDER_REPLICATE);
  }
  if (options_.noise_sigma > 0.0) {
    for (int r = 0; r < image.rows; ++r) {
      float* row = image.ptr<float>(r);
      for (int c = 0; c < image.cols; ++c) {
        row[c] += static_cast<float>(rng.normal(0.0, options_.noise_sigma));
      }
    }
  }
  cv::Mat out;
  image.convertTo(out, CV_8U);  // rounds and saturates to [0, 255]
  return out;
}

}  // namespace sim
}  // namespace mptp
