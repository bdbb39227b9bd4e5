#include "mptp/execution/obstacle_memory.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mptp {
namespace execution {

std::optional<motion::BlockedDisc> obstacleDisc(const std::vector<Eigen::Vector2d>& points,
                                                const Eigen::Vector3d& estimate, double cluster, double margin,
                                                int min_points) {
  if (points.empty()) return std::nullopt;
  size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < points.size(); ++i) {
    const double d = points[i].norm();
    if (d < best) {
      best = d;
      nearest = i;
    }
  }
  const double c = std::cos(estimate.z()), s = std::sin(estimate.z());
  std::vector<Eigen::Vector2d> in_map;
  for (const auto& p : points) {
    if ((p - points[nearest]).norm() > cluster) continue;
    in_map.emplace_back(estimate.x() + c * p.x() - s * p.y(), estimate.y() + s * p.x() + c * p.y());
  }
  if (static_cast<int>(in_map.size()) < std::max(1, min_points)) return std::nullopt;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& m : in_map) centre += m;
  centre /= static_cast<double>(in_map.size());
  double spread = 0.0;
  for (const auto& m : in_map) spread = std::max(spread, (m - centre).norm());
  // Centimetre values (readable edits, "blocked:1.58,4.86,0.31"); the radius
  // is rounded up and grows by the centre's rounding, so the disc only grows.
  motion::BlockedDisc d;
  d.x = std::round(centre.x() * 100.0) / 100.0;
  d.y = std::round(centre.y() * 100.0) / 100.0;
  const double shift = (Eigen::Vector2d(d.x, d.y) - centre).norm();
  d.radius = std::max(std::ceil((spread + margin + shift) * 100.0 - 1e-9) / 100.0, 0.01);
  return d;
}

void ObstacleMemory::add(const motion::BlockedDisc& disc, double now) { entries_.push_back({disc, now}); }

void ObstacleMemory::expire(double now) {
  entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                [&](const Entry& e) { return now - e.recorded > memory_; }),
                 entries_.end());
}

std::string ObstacleMemory::forgetOldest() {
  if (entries_.empty()) return "";
  auto oldest = std::min_element(entries_.begin(), entries_.end(),
                                 [](const Entry& a, const Entry& b) { return a.recorded < b.recorded; });
  const std::string edit = motion::formatBlockedEdit(oldest->disc);
  entries_.erase(oldest);
  return edit;
}

std::vector<std::string> ObstacleMemory::edits(double now) {
  expire(now);
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(motion::formatBlockedEdit(e.disc));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace execution
}  // namespace mptp
