#include "mptp/motion/roadmap.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/util/RandomNumbers.h>

#include "mptp/common/random.h"

namespace mptp {
namespace motion {

namespace ob = ompl::base;

namespace {

/// A disc robot is valid where the map gives it clearance.
class DiscValidityChecker : public ob::StateValidityChecker {
 public:
  DiscValidityChecker(const ob::SpaceInformationPtr& si, const world::World& w, double radius)
      : ob::StateValidityChecker(si), world_(w), radius_(radius) {}
  bool isValid(const ob::State* s) const override {
    const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
    return world_.isPointFree(world::Vec2(se2->getX(), se2->getY()), radius_);
  }

 private:
  const world::World& world_;
  double radius_;
};

/// The robot turns on the spot and drives straight: a motion is valid where the
/// disc swept along the segment is free (closed automatic doors block it).
class DiscMotionValidator : public ob::MotionValidator {
 public:
  DiscMotionValidator(const ob::SpaceInformationPtr& si, const world::World& w, double radius)
      : ob::MotionValidator(si), world_(w), radius_(radius) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    const auto* sa = a->as<ob::SE2StateSpace::StateType>();
    const auto* sb = b->as<ob::SE2StateSpace::StateType>();
    return world_.isSegmentFree(world::Vec2(sa->getX(), sa->getY()), world::Vec2(sb->getX(), sb->getY()),
                                radius_);
  }
  bool checkMotion(const ob::State* a, const ob::State* b,
                   std::pair<ob::State*, double>& last_valid) const override {
    const bool ok = checkMotion(a, b);
    if (!ok) last_valid.second = 0.0;
    return ok;
  }

 private:
  const world::World& world_;
  double radius_;
};

struct Space {
  std::shared_ptr<ob::SE2StateSpace> space;
  ob::SpaceInformationPtr si;
};

Space makeSpace(const world::World& w, double radius) {
  Space s;
  s.space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, 0.0);
  bounds.setHigh(0, w.mapSpec().width);
  bounds.setLow(1, 0.0);
  bounds.setHigh(1, w.mapSpec().height);
  s.space->setBounds(bounds);
  s.si = std::make_shared<ob::SpaceInformation>(s.space);
  s.si->setStateValidityChecker(std::make_shared<DiscValidityChecker>(s.si, w, radius));
  s.si->setMotionValidator(std::make_shared<DiscMotionValidator>(s.si, w, radius));
  s.si->setup();
  return s;
}

}  // namespace

void Roadmap::addEdge(int a, int b, double length) {
  adjacency_[static_cast<size_t>(a)].push_back(RoadmapEdge{b, length});
  adjacency_[static_cast<size_t>(b)].push_back(RoadmapEdge{a, length});
  ++edge_count_;
}

const std::vector<int>& Roadmap::regionNodes(const std::string& region) const {
  static const std::vector<int> kEmpty;
  auto it = region_nodes_.find(region);
  return it == region_nodes_.end() ? kEmpty : it->second;
}

int Roadmap::doorFrontNode(const std::string& door, int side) const {
  auto it = door_fronts_.find({door, side});
  return it == door_fronts_.end() ? -1 : it->second;
}

int Roadmap::nearestNode(const Eigen::Vector2d& p) const {
  int best = -1;
  double bd = 1e300;
  for (const auto& n : nodes_) {
    const double d = (n.pose.head<2>() - p).squaredNorm();
    if (d < bd) {
      bd = d;
      best = n.id;
    }
  }
  return best;
}

Result<Roadmap> Roadmap::build(const world::World& w, const RoadmapOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!(opt.density > 0)) return Status::inputError("roadmap: density must be > 0 samples/m^2");
  if (opt.min_region_samples < 0) return Status::inputError("roadmap: min_region_samples must be >= 0");
  if (!(opt.connection_radius > 0)) return Status::inputError("roadmap: connection_radius must be > 0");
  Roadmap rm;
  rm.options_ = opt;
  rm.options_.deadline.reset();  // the construction's, not the roadmap's
  if (opt.clearance_margin < 0) return Status::inputError("roadmap: clearance_margin must be >= 0");
  const double radius = w.robot().radius + opt.clearance_margin;
  rm.robot_radius_ = radius;
  Space sp = makeSpace(w, radius);
  auto late = [&]() { return opt.deadline && std::chrono::steady_clock::now() >= *opt.deadline; };
  auto stopped = [&](const std::string& where) {
    std::ostringstream m;
    m << "roadmap construction stopped at the deadline (" << where << ", after "
      << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s)";
    return Status(StatusCode::kTimeLimit, m.str());
  };
  ompl::RNG rng(opt.seed);
  ob::State* state = sp.si->allocState();
  auto* se2 = state->as<ob::SE2StateSpace::StateType>();

  auto push = [&](const Eigen::Vector3d& pose, RoadmapNode::Kind kind) {
    RoadmapNode n;
    n.id = static_cast<int>(rm.nodes_.size());
    n.pose = pose;
    n.kind = kind;
    n.region = w.regionAt(pose.head<2>());
    rm.nodes_.push_back(n);
    if (!n.region.empty()) rm.region_nodes_[n.region].push_back(n.id);
    return n.id;
  };

  // Node 0: the robot's start pose (the initial belief's mean, paper: q0).
  push(w.robot().start, RoadmapNode::Kind::kStart);

  // The paper's d: an average of d samples per m² of free space, uniform over
  // the whole map. Free space is where the robot's disc (radius + margin)
  // fits, measured on the map's grid (cell centres). A sample's region, if
  // any, makes it one of that region's pose instantiations.
  const world::MapSpec& spec = w.mapSpec();
  const double cell = spec.resolution;
  long free_cells = 0;
  const long cols = std::lround(spec.width / cell), rows = std::lround(spec.height / cell);
  // The validity checker's test, called directly (no OMPL state per cell).
  for (long r = 0; r < rows; ++r) {
    if (late()) {
      sp.si->freeState(state);
      return stopped("measuring free space");
    }
    for (long c = 0; c < cols; ++c) {
      const world::Vec2 p((static_cast<double>(c) + 0.5) * cell, (static_cast<double>(r) + 0.5) * cell);
      if (w.isPointFree(p, radius)) ++free_cells;
    }
  }
  rm.free_area_ = static_cast<double>(free_cells) * cell * cell;
  const long uniform = std::lround(opt.density * rm.free_area_);
  const long max_attempts = std::max<long>(1000, 1000 * uniform);  // free space is > 0.1 % of the map
  long attempts = 0;
  for (long placed = 0; placed < uniform;) {
    if ((attempts & 63) == 0 && late()) {
      sp.si->freeState(state);
      return stopped("sampling, " + std::to_string(placed) + " of " + std::to_string(uniform) + " samples placed");
    }
    if (++attempts > max_attempts) {
      sp.si->freeState(state);
      return Status::inputError("roadmap: " + std::to_string(max_attempts) + " uniform samples over the map placed only " +
                                std::to_string(placed) + " of " + std::to_string(uniform) + " collision-free poses");
    }
    const auto xy = drawLastFirst<2>([&](std::size_t i) { return rng.uniformReal(0, i == 0 ? spec.width : spec.height); });
    se2->setXY(xy[0], xy[1]);
    se2->setYaw(rng.uniformReal(-M_PI, M_PI));
    if (!sp.si->isValid(state)) continue;
    const Eigen::Vector3d pose(se2->getX(), se2->getY(), se2->getYaw());
    push(pose, w.regionAt(pose.head<2>()).empty() ? RoadmapNode::Kind::kFree : RoadmapNode::Kind::kRegion);
    ++placed;
  }

  // A region that the uniform samples missed (small, at a low d) gets
  // min_region_samples poses inside it: without one the task planner could
  // not go there. Counted in topped_up_regions().
  for (const auto& region : w.regions()) {
    const auto it = rm.region_nodes_.find(region.name);
    int have = 0;
    if (it != rm.region_nodes_.end())
      for (int id : it->second) have += rm.nodes_[static_cast<size_t>(id)].kind == RoadmapNode::Kind::kRegion;
    if (have >= opt.min_region_samples) continue;
    ++rm.topped_up_regions_;
    const world::Box b = world::polygonBounds(region.polygon);
    for (int i = have; i < opt.min_region_samples; ++i) {
      bool placed = false;
      for (int attempt = 0; attempt < opt.max_attempts_per_sample && !placed; ++attempt) {
        const auto xy = drawLastFirst<2>(
            [&](std::size_t i) { return i == 0 ? rng.uniformReal(b.xmin, b.xmax) : rng.uniformReal(b.ymin, b.ymax); });
        se2->setXY(xy[0], xy[1]);
        se2->setYaw(rng.uniformReal(-M_PI, M_PI));
        const world::Vec2 p(se2->getX(), se2->getY());
        if (!world::pointInPolygon(p, region.polygon) || !sp.si->isValid(state) || w.regionAt(p) != region.name)
          continue;
        push(Eigen::Vector3d(se2->getX(), se2->getY(), se2->getYaw()), RoadmapNode::Kind::kRegion);
        placed = true;
      }
      if (!placed) {
        sp.si->freeState(state);
        return Status::inputError("roadmap: no collision-free pose found in region '" + region.name +
                                  "' after " + std::to_string(opt.max_attempts_per_sample) + " attempts");
      }
    }
  }

  // Door-front nodes, facing the door, on both sides of every door and doorway:
  // doorways are narrow passages that uniform sampling rarely threads.
  for (const auto& d : w.doors()) {
    for (int side : {-1, +1}) {
      const world::Vec2 p = d.approach(side, opt.door_approach);
      const double yaw = mptp::wrapAngle(side < 0 ? d.yaw : d.yaw + M_PI);
      if (!w.isPointFree(p, radius)) {
        sp.si->freeState(state);
        return Status::inputError("roadmap: the node in front of door '" + d.name + "' collides with the map");
      }
      const int id = push(Eigen::Vector3d(p.x(), p.y(), yaw), RoadmapNode::Kind::kDoorFront);
      rm.nodes_[static_cast<size_t>(id)].door = d.name;
      rm.nodes_[static_cast<size_t>(id)].door_side = side;
      rm.door_fronts_[{d.name, side}] = id;
    }
  }
  sp.si->freeState(state);

  // Edges: near neighbours from OMPL's GNAT, kept where the straight motion is valid.
  rm.adjacency_.assign(rm.nodes_.size(), {});
  ompl::NearestNeighborsGNATNoThreadSafety<int> nn;
  nn.setDistanceFunction([&rm](const int& a, const int& b) {
    return (rm.nodes_[static_cast<size_t>(a)].pose.head<2>() - rm.nodes_[static_cast<size_t>(b)].pose.head<2>())
        .norm();
  });
  std::vector<int> ids(rm.nodes_.size());
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
  nn.add(ids);
  ob::State* sa = sp.si->allocState();
  ob::State* sb = sp.si->allocState();
  std::vector<int> near;
  for (int i : ids) {
    if (late()) {
      sp.si->freeState(sa);
      sp.si->freeState(sb);
      return stopped("connecting, node " + std::to_string(i) + " of " + std::to_string(ids.size()));
    }
    nn.nearestR(i, opt.connection_radius, near);
    // nearestR returns neighbours sorted by distance, including i itself.
    std::vector<int> cand;
    for (int j : near)
      if (j != i) cand.push_back(j);
    if (opt.max_neighbours > 0 && static_cast<int>(cand.size()) > opt.max_neighbours)
      cand.resize(static_cast<size_t>(opt.max_neighbours));
    const auto& pi = rm.nodes_[static_cast<size_t>(i)].pose;
    sa->as<ob::SE2StateSpace::StateType>()->setXY(pi.x(), pi.y());
    for (int j : cand) {
      if (j < i) {
        // Undirected: (j, i) was considered from j; keep the edge if either end chose it.
        bool exists = false;
        for (const auto& e : rm.adjacency_[static_cast<size_t>(i)])
          if (e.to == j) { exists = true; break; }
        if (exists) continue;
      }
      const auto& pj = rm.nodes_[static_cast<size_t>(j)].pose;
      sb->as<ob::SE2StateSpace::StateType>()->setXY(pj.x(), pj.y());
      if (!sp.si->checkMotion(sa, sb)) continue;
      rm.addEdge(i, j, (pi.head<2>() - pj.head<2>()).norm());
    }
  }
  sp.si->freeState(sa);
  sp.si->freeState(sb);
  // Deterministic adjacency order: by neighbour id.
  for (auto& adj : rm.adjacency_)
    std::sort(adj.begin(), adj.end(), [](const RoadmapEdge& a, const RoadmapEdge& b) { return a.to < b.to; });
  rm.build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rm;
}

Result<int> Roadmap::addNode(const world::World& w, const Eigen::Vector3d& pose, RoadmapNode::Kind kind) {
  if (!w.isPointFree(pose.head<2>(), robot_radius_))
    return Status(StatusCode::kInfeasible, "roadmap: pose (" + std::to_string(pose.x()) + ", " +
                                               std::to_string(pose.y()) + ") is in collision");
  RoadmapNode n;
  n.id = static_cast<int>(nodes_.size());
  n.pose = pose;
  n.kind = kind;
  n.region = w.regionAt(pose.head<2>());
  nodes_.push_back(n);
  adjacency_.emplace_back();
  if (!n.region.empty()) region_nodes_[n.region].push_back(n.id);
  connect(w, n.id);
  return n.id;
}

void Roadmap::connect(const world::World& w, int id) {
  const auto& p = nodes_[static_cast<size_t>(id)].pose;
  std::vector<std::pair<double, int>> cand;
  for (const auto& n : nodes_) {
    if (n.id == id) continue;
    const double d = (n.pose.head<2>() - p.head<2>()).norm();
    if (d <= options_.connection_radius) cand.push_back({d, n.id});
  }
  std::sort(cand.begin(), cand.end());
  if (options_.max_neighbours > 0 && static_cast<int>(cand.size()) > options_.max_neighbours)
    cand.resize(static_cast<size_t>(options_.max_neighbours));
  for (const auto& [d, j] : cand)
    if (w.isSegmentFree(p.head<2>(), nodes_[static_cast<size_t>(j)].pose.head<2>(), robot_radius_)) addEdge(id, j, d);
  for (auto& adj : adjacency_)
    std::sort(adj.begin(), adj.end(), [](const RoadmapEdge& a, const RoadmapEdge& b) { return a.to < b.to; });
}

}  // namespace motion
}  // namespace mptp
