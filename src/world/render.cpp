#include "mptp/world/render.h"

#include <cmath>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace mptp {
namespace world {

namespace {
cv::Scalar regionColour(RegionKind kind) {
  switch (kind) {
    case RegionKind::kStart: return cv::Scalar(80, 200, 80);
    case RegionKind::kCubicle:
    case RegionKind::kRoom: return cv::Scalar(230, 170, 90);
    case RegionKind::kLift: return cv::Scalar(60, 60, 220);
    case RegionKind::kCorridor: return cv::Scalar(200, 200, 120);
    case RegionKind::kObject: return cv::Scalar(60, 170, 60);
    case RegionKind::kPerson: return cv::Scalar(40, 40, 230);
    case RegionKind::kArea: break;
  }
  return cv::Scalar(180, 140, 200);
}

void drawStar(cv::Mat& img, cv::Point c, int r, const cv::Scalar& colour) {
  std::vector<cv::Point> pts;
  for (int i = 0; i < 10; ++i) {
    const double a = -M_PI / 2 + i * M_PI / 5;
    const double rr = (i % 2 == 0) ? r : r * 0.45;
    pts.emplace_back(c.x + static_cast<int>(rr * std::cos(a)), c.y + static_cast<int>(rr * std::sin(a)));
  }
  std::vector<std::vector<cv::Point>> poly{pts};
  cv::fillPoly(img, poly, colour, cv::LINE_AA);
  cv::polylines(img, poly, true, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
}

void label(cv::Mat& img, const std::string& text, cv::Point at, double size, const cv::Scalar& colour,
           bool centred = true) {
  int base = 0;
  const cv::Size ts = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, size, 1, &base);
  cv::Point o = centred ? cv::Point(at.x - ts.width / 2, at.y + ts.height / 2) : at;
  cv::putText(img, text, o, cv::FONT_HERSHEY_SIMPLEX, size, cv::Scalar(255, 255, 255), 3, cv::LINE_AA);
  cv::putText(img, text, o, cv::FONT_HERSHEY_SIMPLEX, size, colour, 1, cv::LINE_AA);
}
}  // namespace

WorldCanvas::WorldCanvas(const World& world, const RenderOptions& options)
    : options_(options), height_m_(world.mapSpec().height) {
  const int w = static_cast<int>(std::lround(world.mapSpec().width * scale())) + 2 * options.margin_px;
  const int h = static_cast<int>(std::lround(world.mapSpec().height * scale())) + 2 * options.margin_px;
  image_ = cv::Mat(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
}

cv::Point WorldCanvas::toPixel(const Vec2& p) const {
  return cv::Point(options_.margin_px + static_cast<int>(std::lround(p.x() * scale())),
                   options_.margin_px + static_cast<int>(std::lround((height_m_ - p.y()) * scale())));
}

WorldCanvas renderWorld(const World& world, const RenderOptions& opts) {
  RenderOptions options = opts;
  if (options.pixels_per_metre <= 0) {
    // Automatic: the longer side of the map becomes about 1000 px.
    const double longest = std::max(world.mapSpec().width, world.mapSpec().height);
    options.pixels_per_metre = std::max(8.0, std::min(40.0, 1000.0 / longest));
  }
  WorldCanvas canvas(world, options);
  cv::Mat& img = canvas.image();
  const OccupancyMap& map = world.map();
  // Regions first (translucent), then the map's walls over them.
  if (options.draw_regions) {
    cv::Mat overlay = img.clone();
    for (const auto& r : world.regions()) {
      std::vector<cv::Point> pts;
      for (const auto& v : r.polygon) pts.push_back(canvas.toPixel(v));
      cv::fillPoly(overlay, std::vector<std::vector<cv::Point>>{pts}, regionColour(r.kind));
    }
    cv::addWeighted(overlay, 0.35, img, 0.65, 0, img);
    for (const auto& r : world.regions()) {
      std::vector<cv::Point> pts;
      for (const auto& v : r.polygon) pts.push_back(canvas.toPixel(v));
      cv::polylines(img, std::vector<std::vector<cv::Point>>{pts}, true, regionColour(r.kind) * 0.7, 1,
                    cv::LINE_AA);
    }
  }
  const double s = canvas.scale();
  for (int row = 0; row < map.height(); ++row) {
    for (int col = 0; col < map.width(); ++col) {
      const int8_t v = map.at(Cell{col, row});
      if (v == OccupancyMap::kFree) continue;
      const Vec2 lo = map.origin() + Vec2(col, row + 1) * map.resolution();
      const cv::Point p = canvas.toPixel(lo);
      const int sz = std::max(1, static_cast<int>(std::ceil(map.resolution() * s)));
      cv::rectangle(img, cv::Rect(p.x, p.y, sz, sz),
                    v == OccupancyMap::kOccupied ? cv::Scalar(40, 40, 40) : cv::Scalar(150, 150, 150),
                    cv::FILLED);
    }
  }
  if (options.draw_start) {
    const auto& st = world.robot().start;
    const Vec2 p(st.x(), st.y());
    const cv::Point c = canvas.toPixel(p);
    cv::circle(img, c, std::max(3, static_cast<int>(world.robot().radius * s)), cv::Scalar(0, 160, 0), 2,
               cv::LINE_AA);
    cv::arrowedLine(img, c, canvas.toPixel(p + Vec2(std::cos(st.z()), std::sin(st.z()))),
                    cv::Scalar(0, 160, 0), 2, cv::LINE_AA, 0, 0.3);
  }
  if (options.draw_regions)
    for (const auto& r : world.regions())
      label(img, r.name, canvas.toPixel(r.center()), 0.5 * s / 24.0 + 0.15, cv::Scalar(90, 30, 30));
  if (options.draw_doors) {
    for (const auto& d : world.doors()) {
      if (d.opening == Door::Opening::kOpen) continue;  // a doorway: the gap in the wall shows it
      const Segment leaf = d.leaf();
      const cv::Scalar c = d.opening == Door::Opening::kAutomatic ? cv::Scalar(0, 140, 255)
                                                                  : cv::Scalar(200, 90, 0);
      cv::line(img, canvas.toPixel(leaf.a), canvas.toPixel(leaf.b), c, std::max(2, static_cast<int>(s / 8)),
               cv::LINE_AA);
    }
  }
  if (options.draw_landmarks) {
    for (const auto& l : world.landmarks()) {
      const Vec2 p(l.x, l.y);
      const cv::Point c = canvas.toPixel(p);
      const Vec2 n(std::cos(l.yaw), std::sin(l.yaw));
      cv::arrowedLine(img, c, canvas.toPixel(p + 0.9 * n), cv::Scalar(0, 120, 230), 2, cv::LINE_AA, 0, 0.35);
      drawStar(img, c, std::max(6, static_cast<int>(0.35 * s)), cv::Scalar(0, 200, 255));
      label(img, l.id + " #" + std::to_string(l.tag_id), c + cv::Point(8, -10), 0.38, cv::Scalar(0, 80, 160),
            false);
    }
  }
  // Scale bar (5 m) and title.
  const cv::Point o(options.margin_px, img.rows - options.margin_px / 3);
  cv::line(img, o, o + cv::Point(static_cast<int>(5 * s), 0), cv::Scalar(0, 0, 0), 3);
  label(img, "5 m", o + cv::Point(static_cast<int>(5 * s) + 8, 5), 0.45, cv::Scalar(0, 0, 0), false);
  if (options.draw_title) {
    std::ostringstream t1, t2;
    t1 << world.name() << ": " << world.mapSpec().width << " m x " << world.mapSpec().height << " m";
    t2 << world.regions().size() << " regions, " << world.landmarks().size() << " landmarks, "
       << world.doors().size() << " doors";
    label(img, t1.str(), cv::Point(options.margin_px, options.margin_px / 2 - 2), 0.55, cv::Scalar(0, 0, 0),
          false);
    label(img, t2.str(), cv::Point(options.margin_px, options.margin_px - 6), 0.45, cv::Scalar(60, 60, 60),
          false);
  }
  return canvas;
}

Status writePng(const cv::Mat& image, const std::string& path) {
  try {
    if (!cv::imwrite(path, image)) return Status::inputError("cannot write image '" + path + "'");
  } catch (const cv::Exception& e) {
    return Status::inputError("cannot write image '" + path + "': " + e.what());
  }
  return Status::ok();
}

std::string describeWorld(const World& world) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(2);
  const auto& m = world.map();
  os << "world '" << world.name() << "' (" << world.sourcePath() << ")\n"
     << "  size: " << world.mapSpec().width << " m x " << world.mapSpec().height << " m, map "
     << m.width() << "x" << m.height() << " cells at " << m.resolution() << " m\n"
     << "  robot: radius " << world.robot().radius << " m, start (" << world.robot().start.x() << ", "
     << world.robot().start.y() << ", " << world.robot().start.z() << ") in region '"
     << world.robot().start_region << "', start covariance trace "
     << world.robot().start_covariance.trace() << "\n";
  os << "  regions (" << world.regions().size() << "):\n";
  for (const auto& r : world.regions()) {
    const Box b = polygonBounds(r.polygon);
    os << "    " << std::left << std::setw(10) << r.name << std::setw(9) << regionKindName(r.kind) << " centre ("
       << r.center().x() << ", " << r.center().y() << "), " << (b.xmax - b.xmin) << " x "
       << (b.ymax - b.ymin) << " m, area " << std::abs(polygonSignedArea(r.polygon)) << " m^2\n";
  }
  os << "  landmarks (" << world.landmarks().size() << "):\n";
  for (const auto& l : world.landmarks())
    os << "    " << std::left << std::setw(16) << l.id << std::setw(16) << l.kind << " tag " << l.tag_id
       << " (" << l.tag_size << " m) at (" << l.x << ", " << l.y << ", z " << l.z << "), facing "
       << l.yaw * 180.0 / M_PI << " deg, region '" << world.regionAt(Vec2(l.x, l.y) + 0.3 * Vec2(std::cos(l.yaw), std::sin(l.yaw))) << "'\n";
  os << "  doors (" << world.doors().size() << "):\n";
  for (const auto& d : world.doors())
    os << "    " << std::left << std::setw(10) << d.name << (d.from.empty() ? "(free space)" : d.from) << " <-> "
       << (d.to.empty() ? "(free space)" : d.to) << ", width "
       << d.width << " m, "
       << (d.opening == Door::Opening::kAutomatic ? "automatic" : d.opening == Door::Opening::kHuman ? "human-opened" : "open doorway")
       << ", at (" << d.center.x() << ", " << d.center.y() << ")\n";
  if (!world.dynamicObstacles().empty()) {
    os << "  dynamic obstacles (" << world.dynamicObstacles().size() << "):\n";
    for (const auto& o : world.dynamicObstacles())
      os << "    " << o.name << ": radius " << o.radius << " m, " << o.speed << " m/s, " << o.path.size()
         << "-point loop\n";
  }
  if (!world.parameters().empty()) {
    os << "  parameters:";
    for (const auto& [k, v] : world.parameters()) os << " " << k << "=" << v;
    os << "\n";
  }
  return os.str();
}

}  // namespace world
}  // namespace mptp
