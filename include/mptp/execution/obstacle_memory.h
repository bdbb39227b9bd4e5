/**
 * @file obstacle_memory.h
 * @brief Obstacles that held a motion step up until it failed (another robot
 *        parked in a doorway), as blocked discs for the replan (ROS-free).
 *
 *  - obstacleDisc(): the disc around the obstacle points nearest the robot
 *    (the scan's non-wall points, robot frame), placed in the map frame with
 *    the pose estimate: centre = the cluster's centroid, radius = the largest
 *    distance of a cluster point from it plus a margin (the points lie on the
 *    obstacle's near side; the margin covers its far side and the estimate's
 *    error); centre and radius in whole centimetres (the radius rounded up).
 *  - ObstacleMemory: the discs recorded, each forgotten `memory` seconds
 *    (sim time) after it was recorded, so that a later replan may use the way
 *    again; edits() gives the live ones as roadmap edits "blocked:X,Y,R"
 *    (motion::formatBlockedEdit) for the planner's request.
 */
#ifndef MPTP_EXECUTION_OBSTACLE_MEMORY_H
#define MPTP_EXECUTION_OBSTACLE_MEMORY_H

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "mptp/motion/motion_context.h"

namespace mptp {
namespace execution {

/**
 * @brief The disc around the obstacle points within `cluster` [m] of the one
 *        nearest the robot; nullopt if there are fewer than `min_points`.
 * @param points   obstacle points, robot frame (x ahead, y left) [m]
 * @param estimate the robot's pose estimate (x, y, theta), map frame
 * @param margin   added to the points' spread [m]
 */
std::optional<motion::BlockedDisc> obstacleDisc(const std::vector<Eigen::Vector2d>& points,
                                                const Eigen::Vector3d& estimate, double cluster, double margin,
                                                int min_points = 3);

/// @brief Blocked discs with an expiry time.
class ObstacleMemory {
 public:
  /// @param memory how long a disc stays in force after it is recorded [s]
  explicit ObstacleMemory(double memory = 300.0) : memory_(memory) {}
  /// @brief Records `disc` at time `now` [s].
  void add(const motion::BlockedDisc& disc, double now);
  /// @brief Forgets the discs recorded more than `memory` seconds before `now`.
  void expire(double now);
  /// @brief The discs in force at `now` as roadmap edits (expires the rest).
  std::vector<std::string> edits(double now);
  /// @brief Forgets the disc recorded first (the one most likely to have
  ///        cleared since); its edit, or "" if there is none.
  std::string forgetOldest();
  /// @brief Forgets every disc.
  void clear() { entries_.clear(); }
  size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    motion::BlockedDisc disc;
    double recorded;
  };
  double memory_;
  std::vector<Entry> entries_;
};

}  // namespace execution
}  // namespace mptp

#endif  // MPTP_EXECUTION_OBSTACLE_MEMORY_H
