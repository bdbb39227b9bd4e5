/**
 * @file roadmap.h
 * @brief The belief-PRM's roadmap (paper §IV-B "Motion Planning"; Kavraki et
 *        al. 1996): samples drawn uniformly over the map's free space at an
 *        average of d samples per m² (the paper's density), the ones inside a
 *        region being its pose instantiations, joined by straight
 *        collision-free edges between near neighbours. Built with OMPL: an SE2
 *        state space, a state-validity checker on the world's occupancy map, a
 *        motion validator for the robot's disc, and OMPL's GNAT nearest-neighbour
 *        structure. Sampling uses a per-instance seeded ompl::RNG, so the same
 *        seed gives the same roadmap in any process (OMPL's global seed can be
 *        set only once per process).
 *
 *        For every door and open doorway the roadmap holds one node in front of
 *        it on each side: doorways are narrow passages that uniform sampling
 *        rarely threads. Automatic doors are closed in the static roadmap; the
 *        belief-PRM module adds the edge between their two front nodes to a
 *        search state's context when the door opens (paper Fig. "edge").
 */
#ifndef MPTP_MOTION_ROADMAP_H
#define MPTP_MOTION_ROADMAP_H

#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/world/world.h"

namespace mptp {
namespace motion {

struct RoadmapOptions {
  /// [samples/m²] the paper's d: uniform samples per m² of free space over the
  /// whole map (free: the robot's disc with clearance_margin fits); those in a
  /// region are its pose instantiations.
  double density = 1.5;
  /// Not in the paper: a region that no uniform sample fell in gets this many
  /// samples inside it, so that the task planner can go there (0: none).
  int min_region_samples = 1;
  double connection_radius = 3.0;  ///< [m] join nodes closer than this ...
  int max_neighbours = 15;         ///< ... at most this many nearest ones (0: no cap)
  double door_approach = 0.6;      ///< [m] distance of the door-front nodes from the door
  /// [m] clearance beyond the robot's radius that samples and edges keep from
  /// walls: the paths a robot follows on an uncertain estimate should not
  /// graze them (the paper plans without collision probabilities).
  double clearance_margin = 0.2;
  std::uint32_t seed = 1;
  int max_attempts_per_sample = 200;  ///< rejection-sampling attempts before giving up
  /// Not configuration: construction still running at this time stops with
  /// kTimeLimit (a planning call's time limit covers the roadmap it builds).
  std::optional<std::chrono::steady_clock::time_point> deadline;
};

struct RoadmapNode {
  int id = -1;
  Eigen::Vector3d pose{0, 0, 0};  ///< x [m], y [m], theta [rad]
  std::string region;             ///< region containing the node, "" for free space
  enum class Kind { kStart, kRegion, kFree, kDoorFront } kind = Kind::kFree;
  std::string door;               ///< for kDoorFront: the door's name
  int door_side = 0;              ///< for kDoorFront: -1 on the door's `from` side, +1 on `to`
};

struct RoadmapEdge {
  int to = -1;
  double length = 0;  ///< straight-line length [m]
};

class Roadmap {
 public:
  /// @brief Samples and connects a roadmap on `world`. The start pose of the
  ///        world's robot is node 0.
  static Result<Roadmap> build(const world::World& world, const RoadmapOptions& options);

  const std::vector<RoadmapNode>& nodes() const { return nodes_; }
  const RoadmapNode& node(int id) const { return nodes_[static_cast<size_t>(id)]; }
  const std::vector<RoadmapEdge>& edges(int id) const { return adjacency_[static_cast<size_t>(id)]; }
  size_t edgeCount() const { return edge_count_; }  ///< undirected edges
  int startNode() const { return 0; }
  /// @brief The ids of the pose instantiations of a region (empty if unknown).
  const std::vector<int>& regionNodes(const std::string& region) const;
  /// @brief The node in front of a door on the given side, or -1.
  int doorFrontNode(const std::string& door, int side) const;
  /// @brief The node nearest to a point, or -1 for an empty roadmap.
  int nearestNode(const Eigen::Vector2d& p) const;
  const RoadmapOptions& options() const { return options_; }
  double buildSeconds() const { return build_seconds_; }
  /// @brief [m²] the free space the uniform samples were drawn over.
  double freeArea() const { return free_area_; }
  /// @brief Regions that got min_region_samples because no uniform sample fell in them.
  int toppedUpRegions() const { return topped_up_regions_; }

  /// @brief Adds a node at `pose` (e.g. the robot's current belief mean) and
  ///        connects it like a sampled one; returns its id or an error if the
  ///        pose is in collision.
  Result<int> addNode(const world::World& world, const Eigen::Vector3d& pose, RoadmapNode::Kind kind);

 private:
  RoadmapOptions options_;
  std::vector<RoadmapNode> nodes_;
  std::vector<std::vector<RoadmapEdge>> adjacency_;
  std::map<std::string, std::vector<int>> region_nodes_;
  std::map<std::pair<std::string, int>, int> door_fronts_;
  size_t edge_count_ = 0;
  double build_seconds_ = 0;
  double free_area_ = 0;
  int topped_up_regions_ = 0;
  double robot_radius_ = 0.18;
  void connect(const world::World& world, int id);
  void addEdge(int a, int b, double length);
};

}  // namespace motion
}  // namespace mptp

#endif  // MPTP_MOTION_ROADMAP_H
