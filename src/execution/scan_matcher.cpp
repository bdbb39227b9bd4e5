#include "mptp/execution/scan_matcher.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mptp/common/angles.h"

namespace mptp {
namespace execution {

Status validateScanMatchOptions(const ScanMatchOptions& o) {
  const std::pair<const char*, double> positive[] = {
      {"window_sigmas", o.window_sigmas}, {"max_xy_window", o.max_xy_window},
      {"max_yaw_window", o.max_yaw_window}, {"xy_step", o.xy_step}, {"yaw_step", o.yaw_step},
      {"hit_distance", o.hit_distance}, {"min_xy_sigma", o.min_xy_sigma}, {"min_yaw_sigma", o.min_yaw_sigma}};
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
  if (!(o.through_margin >= 0.0)) return Status::inputError("scan match through_margin must be >= 0");
  if (!(o.min_pose_clearance >= 0.0)) return Status::inputError("scan match min_pose_clearance must be >= 0");
  if (o.min_points < 1) return Status::inputError("scan match min_points must be >= 1");
  if (!(o.max_match_sigma > 0.0)) return Status::inputError("scan match max_match_sigma must be > 0");
  if (!(o.max_lost_match_sigma > 0.0)) return Status::inputError("scan match max_lost_match_sigma must be > 0");
  if (!(o.lost_mean_fraction >= 0.0 && o.lost_mean_fraction <= 1.0))
    return Status::inputError("scan match lost_mean_fraction must be in [0, 1]");
  return Status::ok();
}

Result<ScanMatch> matchScan(const world::OccupancyMap& map, const std::vector<Eigen::Vector2d>& points,
                            const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov, const ScanMatchOptions& o,
                            const std::vector<Eigen::Vector2d>& free_rays) {
  Status s = validateScanMatchOptions(o);
  if (!s) return s;
  if (!mean.allFinite() || !cov.allFinite()) return Status::inputError("scan match: belief is not finite");
  std::vector<Eigen::Vector2d> pts;
  for (const auto& p : points)
    if (p.allFinite()) pts.push_back(p);
  // The rays tested for crossing a wall (robot frame): up to hit_distance +
  // through_margin before each point, and through_margin before the range of
  // each ray that saw nothing.
  struct Ray {
    Eigen::Vector2d u;  ///< unit direction
    double len;         ///< tested length [m]
  };
  std::vector<Ray> rays;
  auto addRay = [&](const Eigen::Vector2d& end, double margin) {
    const double r = end.norm();
    if (r - margin > 0.0) rays.push_back(Ray{end / r, r - margin});
  };
  for (const auto& p : pts) addRay(p, o.hit_distance + o.through_margin);
  ScanMatch m;
  for (const auto& p : free_rays)
    if (p.allFinite()) {
      addRay(p, o.through_margin);
      ++m.free_rays;
    }
  m.points = static_cast<int>(pts.size());
  m.pose = mean;
  if (m.points < o.min_points) return m;

  const world::OccupancyMap::ClearanceView clearance = map.clearanceView();
  auto hits = [&](double x, double y, double th) {
    const double c = std::cos(th), sn = std::sin(th);
    int n = 0;
    for (const auto& p : pts)
      if (clearance(world::Vec2(x + c * p.x() - sn * p.y(), y + sn * p.x() + c * p.y())) <= o.hit_distance) ++n;
    return n;
  };
  // Does the ray from (x, y) along unit u cross a blocked cell within length
  // len? Marched by the clearance (no blocked cell is nearer than it, less a
  // cell for the field's cell-centre sampling).
  const double res = map.resolution();
  auto crosses = [&](double x, double y, const Eigen::Vector2d& u, double len) {
    double t = 0.0;
    while (t < len) {
      const double c = clearance(world::Vec2(x + t * u.x(), y + t * u.y()));
      if (c <= 0.0) return true;
      t += std::max(c - res, 0.5 * res);
    }
    return false;
  };
  // Rays that cross a wall before their point (it was seen through the
  // wall), or before the sensor's range when they saw nothing (a doorway the
  // candidate puts a wall across).
  auto through = [&](double x, double y, double th) {
    const double c = std::cos(th), sn = std::sin(th);
    int n = 0;
    for (const Ray& ray : rays)
      if (crosses(x, y, Eigen::Vector2d(c * ray.u.x() - sn * ray.u.y(), sn * ray.u.x() + c * ray.u.y()), ray.len))
        ++n;
    return n;
  };
  m.hits_at_mean = hits(mean.x(), mean.y(), mean.z());
  const double sxy = std::sqrt(std::max({0.0, cov(0, 0), cov(1, 1)}));
  const double sth = std::sqrt(std::max(0.0, cov(2, 2)));
  const double wxy = std::clamp(o.window_sigmas * sxy, o.min_xy_window, o.max_xy_window);
  const double wth = std::clamp(o.window_sigmas * sth, o.min_yaw_window, o.max_yaw_window);
  const int nxy = static_cast<int>(std::ceil(wxy / o.xy_step));
  const int nth = static_cast<int>(std::ceil(wth / o.yaw_step));

  // Pass 1: points on walls at every free-space pose of the window (an upper
  // bound of the score, which subtracts the rays through walls).
  struct Cand {
    int i, j, k;  ///< grid offsets from the mean (x, y, theta)
    int on_wall;
  };
  std::vector<Cand> cands;
  cands.reserve(static_cast<size_t>((2 * nxy + 1) * (2 * nxy + 1) * (2 * nth + 1)));
  for (int k = -nth; k <= nth; ++k) {
    const double th = mean.z() + k * o.yaw_step;
    for (int i = -nxy; i <= nxy; ++i)
      for (int j = -nxy; j <= nxy; ++j) {
        const double x = mean.x() + i * o.xy_step, y = mean.y() + j * o.xy_step;
        if (clearance(world::Vec2(x, y)) < o.min_pose_clearance) continue;
        cands.push_back(Cand{i, j, k, hits(x, y, th)});
      }
  }
  if (cands.empty()) return m;  // no candidate in free space
  // Pass 2 (branch and bound): in decreasing order of the bound, the full
  // score, until the bound falls below the near-best band of the best score.
  std::stable_sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.on_wall > b.on_wall; });
  const int near_margin = static_cast<int>(std::ceil(o.near_best_fraction * m.points));
  struct Scored {
    Eigen::Vector3d pose;
    int score, through;
  };
  std::vector<Scored> scored;
  int best = std::numeric_limits<int>::min();
  for (const Cand& c : cands) {
    if (best != std::numeric_limits<int>::min() && c.on_wall < best - near_margin) break;
    const Eigen::Vector3d pose(mean.x() + c.i * o.xy_step, mean.y() + c.j * o.xy_step, mean.z() + c.k * o.yaw_step);
    const int tr = through(pose.x(), pose.y(), pose.z());
    scored.push_back(Scored{pose, c.on_wall - tr, tr});
    best = std::max(best, c.on_wall - tr);
  }
  // Among the best, the one closest to the mean; the near-best set gives the spread.
  const int near = best - near_margin;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double closest = 1e300;
  std::vector<Eigen::Vector3d> set;
  for (const Scored& c : scored) {
    if (c.score < near) continue;
    Eigen::Vector3d d = c.pose - mean;
    d.z() = mptp::wrapAngle(d.z());
    set.push_back(d);
    sum += d;
    if (c.score == best) {
      const double dist = d.head<2>().squaredNorm() + d.z() * d.z();
      if (dist < closest) {
        closest = dist;
        m.pose = c.pose;
        m.through = c.through;
      }
    }
  }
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
  m.pose.z() = mptp::wrapAngle(m.pose.z());
  const double spread = std::sqrt(std::max(c(0, 0), c(1, 1)));
  m.accepted = best >= o.min_hit_fraction * m.points && best - m.hits_at_mean >= o.min_gain * m.points &&
               m.hits_at_mean <= o.max_mean_fraction * m.points &&
               (spread <= o.max_match_sigma ||
                (m.hits_at_mean <= o.lost_mean_fraction * m.points && spread <= o.max_lost_match_sigma));
  return m;
}

}  // namespace execution
}  // namespace mptp
