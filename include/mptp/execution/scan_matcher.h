/**
 * @file scan_matcher.h
 * @brief Correlative scan-to-map matching (in the manner of Olson's
 *        correlative matcher, brute force): the pose, within the belief's own
 *        error window, at which the most points of a planar range scan fall on
 *        the occupancy map's walls, less the rays that would have passed
 *        through a wall to reach their point (or, for rays without a hit,
 *        the sensor's range); only poses in free space count. The executor uses it as a recovery when
 *        the robot is held up in front of what its estimate says is open
 *        space (e.g. a doorway missed after a long landmark-free stretch):
 *        the matched pose, with a covariance from the spread of the
 *        near-best poses, re-initialises the belief.
 *
 * ROS-free; deterministic (no sampling).
 */
#ifndef MPTP_EXECUTION_SCAN_MATCHER_H
#define MPTP_EXECUTION_SCAN_MATCHER_H

#include <Eigen/Core>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/world/occupancy_map.h"

namespace mptp {
namespace execution {

struct ScanMatchOptions {
  double window_sigmas = 3.0;   ///< search +- this many belief sigmas around the mean [-]
  double max_xy_window = 3.0;   ///< cap of the position half-window [m]
  double max_yaw_window = 0.4;  ///< cap of the heading half-window [rad]
  double min_xy_window = 0.3;   ///< floor of the position half-window [m]
  double min_yaw_window = 0.05; ///< floor of the heading half-window [rad]
  double xy_step = 0.05;        ///< grid resolution [m]
  double yaw_step = 0.01;       ///< grid resolution [rad]
  double hit_distance = 0.08;   ///< a point within this of a wall is a hit [m]
  int min_points = 30;          ///< fewer scan points: no match
  double min_hit_fraction = 0.75;  ///< accept only if this share of points hits
  double min_gain = 0.2;        ///< ... and this share more than at the mean
  /// ... and only if the mean explains at most this share of the points: a
  /// scan the estimate mostly explains (e.g. all but a closed door's leaf,
  /// which the map does not have) is not a lost robot.
  double max_mean_fraction = 0.65;
  /// ... and only if the match is unambiguous: the near-best poses' position
  /// spread (sigma, larger axis) at most this [m] (a corridor's walls fix the
  /// lateral position, not the position along it).
  double max_match_sigma = 0.5;
  /// ... unless the mean explains at most lost_mean_fraction of the points (the
  /// estimate is plainly wrong: e.g. 1 of 148 points on a wall): then an
  /// ambiguous match with a spread up to max_lost_match_sigma is accepted,
  /// with that spread as its covariance — far better than the belief it
  /// replaces, and honest about the ambiguity along a corridor.
  double lost_mean_fraction = 0.1;
  double max_lost_match_sigma = 1.5;
  /// Near-best poses (hits >= best - near_best_fraction x points) make up the
  /// covariance of the match (their spread: the ambiguity along a corridor).
  double near_best_fraction = 0.03;
  /// A candidate pose must be this far from every occupied cell (the robot
  /// cannot stand in a wall or a desk) [m].
  double min_pose_clearance = 0.1;
  /// A ray that crosses an occupied cell more than hit_distance + this before
  /// its point (or, a ray that saw nothing, this before the sensor's range)
  /// saw through a wall from the candidate pose: it counts against it [m].
  double through_margin = 0.05;
  double min_xy_sigma = 0.05;   ///< floors of the match's covariance [m]
  double min_yaw_sigma = 0.02;  ///< [rad]
};

/// @brief Checks ranges; kInputError on the first bad value.
Status validateScanMatchOptions(const ScanMatchOptions& o);

struct ScanMatch {
  bool accepted = false;        ///< enough hits and a clear gain over the mean
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();      ///< best pose (x, y, theta), map frame
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  int points = 0;               ///< scan points used
  int hits = 0;                 ///< at the best pose
  int through = 0;              ///< rays through walls at the best pose (score = hits - through)
  int hits_at_mean = 0;         ///< at the belief's mean
  int free_rays = 0;            ///< rays without a hit used (they count only against poses)
  int near_best = 0;            ///< poses in the covariance
};

/**
 * @brief Matches `points` (robot frame, x ahead, y left [m]) against `map`
 *        around the belief (mean, covariance: x, y, theta). `free_rays` are
 *        the rays that saw nothing within the sensor's range, each as its
 *        endpoint at that range (robot frame): a pose that puts a wall across
 *        one (a doorway seen as a gap in the scan) is penalised for it.
 * @return kInputError for bad options or a non-finite belief; otherwise the
 *         best pose (accepted or not).
 */
Result<ScanMatch> matchScan(const world::OccupancyMap& map, const std::vector<Eigen::Vector2d>& points,
                            const Eigen::Vector3d& mean, const Eigen::Matrix3d& covariance,
                            const ScanMatchOptions& options = ScanMatchOptions{},
                            const std::vector<Eigen::Vector2d>& free_rays = {});

}  // namespace execution
}  // namespace mptp

#endif  // MPTP_EXECUTION_SCAN_MATCHER_H
