/**
 * @file render.h
 * @brief Renders a world to an image: map, labelled regions, landmarks, doors
 *        and the start pose. Plan plots draw on top of it.
 */
#ifndef MPTP_WORLD_RENDER_H
#define MPTP_WORLD_RENDER_H

#include <opencv2/core.hpp>
#include <string>

#include "mptp/common/status.h"
#include "mptp/world/world.h"

namespace mptp {
namespace world {

struct RenderOptions {
  double pixels_per_metre = 0;  ///< 0: automatic (the longer side about 1000 px)
  int margin_px = 48;          ///< border for the scale bar and title
  bool draw_regions = true;
  bool draw_landmarks = true;
  bool draw_doors = true;
  bool draw_start = true;
  bool draw_title = true;
};

/// @brief Maps world coordinates to image pixels for a rendered world.
class WorldCanvas {
 public:
  WorldCanvas(const World& world, const RenderOptions& options);
  cv::Point toPixel(const Vec2& p) const;
  double scale() const { return options_.pixels_per_metre; }
  cv::Mat& image() { return image_; }
  const cv::Mat& image() const { return image_; }

 private:
  RenderOptions options_;
  double height_m_ = 0;
  cv::Mat image_;
};

/// @brief Draws the world (everything RenderOptions enables) on a new canvas.
WorldCanvas renderWorld(const World& world, const RenderOptions& options = {});

/// @brief Writes an image as PNG, with a Status naming the path on failure.
Status writePng(const cv::Mat& image, const std::string& path);

/// @brief A multi-line text summary of the world: size, regions, landmarks, doors.
std::string describeWorld(const World& world);

}  // namespace world
}  // namespace mptp

#endif  // MPTP_WORLD_RENDER_H
