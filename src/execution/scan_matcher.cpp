#include "mptp/execution/scan_matcher.h"

#include <algorithm>
#include <cmath>

#include "mptp/belief/angles.h"

namespace mptp {
namespace execution {

Status validateScanMatchOptions(const ScanMatchOptions& o) {
  const std::pair<const char*, double> positive[] = {
      {"window_sigmas", o.window_sigmas}, {"max_xy_window", o.max_xy_window},
      {"max_yaw_window", o.max_yaw_window}, {"xy_step", o.xy_step}, {"yaw_step", o.yaw_step},
      {"hit_distance", o.hit_distance}, {"through_distance", o.through_distance}, {"min_xy_sigma", o.min_xy_sigma}, {"min_yaw_sigma", o.min_yaw_sigma}};
  for (const auto& kv : positive)
    if (!(kv.second > 0.0)) return Status::inputError(std::string("scan match ") + kv.first + " must be > 0");
  if (!(o.min_xy_window >= 0.0) || !(o.min_yaw_window >= 0.0))
    return Status::inputError("scan match min_xy_window and min_yaw_window must be >= 0");
  if (!(o.min_hit_fraction >= 0.0 && o.min_hit_fraction <= 1.0))
    return Status::inputError("scan match min_hit_fraction must be in [0, 1]");
  if (!(o.min_gain >= 0.0 && o.min_gain <= 1.0)) return Status::inputError("scan match min_gain must be in [0, 1]");
  if (!(o.max_mean_fraction >= 0.0 && o.max_mean_fraction <= 1.0))
    return Status::inputError("scan match max_mean_fraction must be in [0, 1]");
  if (!(o.near_best_fraction >= 0.0 && o.near_best_fraction < 1.0))
    return Status::inputError("scan match near_best_fraction must be in [0, 1)");
  if (!(o.min_pose_clearance >= 0.0)) return Status::inputError("scan match min_pose_clearance must be >= 0");
  if (o.min_points < 1) return Status::inputError("scan match min_points must be >= 1");
  if (!(o.max_match_sigma > 0.0)) return Status::inputError("scan match max_match_sigma must be > 0");
  if (!(o.max_lost_match_sigma > 0.0)) return Status::inputError("scan match max_lost_match_sigma must be > 0");
  if (!(o.lost_mean_fraction >= 0.0 && o.lost_mean_fraction <= 1.0))
    return Status::inputError("scan match lost_mean_fraction must be in [0, 1]");
  return Status::ok();
}

Result<ScanMatch> matchScan(const world::OccupancyMap& map, const std::vector<Eigen::Vector2d>& points,
                            const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov, const ScanMatchOptions& o) {
  Status s = validateScanMatchOptions(o);
  if (!s) return s;
  if (!mean.allFinite() || !cov.allFinite()) return Status::inputError("scan match: belief is not finite");
  std::vector<Eigen::Vector2d> pts;
  for (const auto& p : points)
    if (p.allFinite()) pts.push_back(p);
  ScanMatch m;
  m.points = static_cast<int>(pts.size());
  m.pose = mean;
  if (m.points < o.min_points) return m;

  auto hits = [&](double x, double y, double th) {
    const double c = std::cos(th), sn = std::sin(th);
    int n = 0;
    for (const auto& p : pts)
      if (map.clearance(world::Vec2(x + c * p.x() - sn * p.y(), y + sn * p.x() + c * p.y())) <= o.hit_distance) ++n;
    return n;
  };
  // Rays that cross a wall on the way to their point (midpoint test).
  auto through = [&](double x, double y, double th) {
    const double c = std::cos(th), sn = std::sin(th);
    int n = 0;
    for (const auto& p : pts) {
      const Eigen::Vector2d h = 0.5 * p;
      if (map.clearance(world::Vec2(x + c * h.x() - sn * h.y(), y + sn * h.x() + c * h.y())) <= o.through_distance) ++n;
    }
    return n;
  };
  m.hits_at_mean = hits(mean.x(), mean.y(), mean.z());
  const double sxy = std::sqrt(std::max({0.0, cov(0, 0), cov(1, 1)}));
  const double sth = std::sqrt(std::max(0.0, cov(2, 2)));
  const double wxy = std::clamp(o.window_sigmas * sxy, o.min_xy_window, o.max_xy_window);
  const double wth = std::clamp(o.window_sigmas * sth, o.min_yaw_window, o.max_yaw_window);
  const int nxy = static_cast<int>(std::ceil(wxy / o.xy_step));
  const int nth = static_cast<int>(std::ceil(wth / o.yaw_step));

  struct Cand {
    Eigen::Vector3d pose;
    int hits;     ///< score: points on walls less rays through walls
    int on_wall;  ///< points on walls
    int through;
  };
  std::vector<Cand> cands;
  cands.reserve(static_cast<size_t>((2 * nxy + 1) * (2 * nxy + 1) * (2 * nth + 1)));
  int best = -1;
  const int near_margin = static_cast<int>(std::ceil(o.near_best_fraction * m.points));
  for (int k = -nth; k <= nth; ++k) {
    const double th = mean.z() + k * o.yaw_step;
    for (int i = -nxy; i <= nxy; ++i)
      for (int j = -nxy; j <= nxy; ++j) {
        const double x = mean.x() + i * o.xy_step, y = mean.y() + j * o.xy_step;
        if (map.clearance(world::Vec2(x, y)) < o.min_pose_clearance) continue;
        const int on = hits(x, y, th);
        if (on < best - near_margin) continue;  // cannot be near the best score
        const int tr = through(x, y, th);
        const int h = on - tr;
        cands.push_back(Cand{Eigen::Vector3d(x, y, th), h, on, tr});
        best = std::max(best, h);
      }
  }
  // Among the best, the one closest to the mean; the near-best set gives the spread.
  const int near = best - near_margin;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double closest = 1e300;
  std::vector<Eigen::Vector3d> set;
  for (const Cand& c : cands) {
    if (c.hits < near) continue;
    Eigen::Vector3d d = c.pose - mean;
    d.z() = belief::wrapAngle(d.z());
    set.push_back(d);
    sum += d;
    if (c.hits == best) {
      const double dist = d.head<2>().squaredNorm() + d.z() * d.z();
      if (dist < closest) {
        closest = dist;
        m.pose = c.pose;
        m.through = c.through;
      }
    }
  }
  if (set.empty()) return m;  // no candidate in free space
  m.hits = best;
  m.near_best = static_cast<int>(set.size());
  const Eigen::Vector3d avg = sum / static_cast<double>(set.size());
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  for (const auto& d : set) c += (d - avg) * (d - avg).transpose();
  c /= static_cast<double>(set.size());
  // The grid's own resolution (uniform within a cell) and the floors.
  c(0, 0) = std::max(c(0, 0) + o.xy_step * o.xy_step / 12.0, o.min_xy_sigma * o.min_xy_sigma);
  c(1, 1) = std::max(c(1, 1) + o.xy_step * o.xy_step / 12.0, o.min_xy_sigma * o.min_xy_sigma);
  c(2, 2) = std::max(c(2, 2) + o.yaw_step * o.yaw_step / 12.0, o.min_yaw_sigma * o.min_yaw_sigma);
  m.covariance = c;
  m.pose.z() = belief::wrapAngle(m.pose.z());
  const double spread = std::sqrt(std::max(c(0, 0), c(1, 1)));
  m.accepted = best >= o.min_hit_fraction * m.points && best - m.hits_at_mean >= o.min_gain * m.points &&
               m.hits_at_mean <= o.max_mean_fraction * m.points &&
               (spread <= o.max_match_sigma ||
                (m.hits_at_mean <= o.lost_mean_fraction * m.points && spread <= o.max_lost_match_sigma));
  return m;
}

}  // namespace execution
}  // namespace mptp
