// Lower bounds of the belief-PRM (cost_to_go.h, BeliefPrm::lowerBound*, the
// attachment's lowerBound): never above the actual query cost over many random
// seeded contexts, in every cost mode, on the office and the corridor; exact
// for euclidean and petlon; and the two trace floors they rest on.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <cmath>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "mptp/motion/belief_prm.h"
#include "mptp/motion/belief_prm_attachment.h"
#include "mptp/motion/cost_to_go.h"
#include "mptp/task/attachment_config.h"

using mptp::motion::ActionKind;
using mptp::motion::BeliefPrm;
using mptp::motion::CostMode;
using mptp::motion::MotionContext;
using mptp::motion::MotionQuery;
using mptp::motion::TraceFloor;

namespace {

const std::string kRoot = MPTP_SOURCE_DIR;
const CostMode kModes[] = {CostMode::kMptp, CostMode::kPetlon, CostMode::kSigmaEuclidean, CostMode::kEuclidean};

std::unique_ptr<BeliefPrm> make(const std::string& world, const std::string& density, const std::string& seed) {
  auto prm = BeliefPrm::create(kRoot + "/config/worlds/" + world + ".yaml", kRoot + "/config/belief.yaml",
                               kRoot + "/config/belief_prm.yaml",
                               {{"density", density}, {"seed", seed}, {"observation_seed", seed}});
  EXPECT_TRUE(prm.isOk()) << prm.status().message();
  return prm.isOk() ? std::move(prm).value() : nullptr;
}

/// A random SPD covariance: position std 0.01..1 m, heading std 0.5..20 deg, random correlations.
Eigen::Matrix3d randomCovariance(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), lp(std::log(0.01), std::log(1.0)),
      lh(std::log(0.0087), std::log(0.35));
  Eigen::Matrix3d a;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) a(r, c) = u(rng);
  Eigen::Matrix3d corr = a * a.transpose() + 0.05 * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d d = corr.diagonal().cwiseSqrt().cwiseInverse();
  corr = d.asDiagonal() * corr * d.asDiagonal();
  const Eigen::Vector3d s(std::exp(lp(rng)), std::exp(lp(rng)), std::exp(lh(rng)));
  Eigen::Matrix3d cov = s.asDiagonal() * corr * s.asDiagonal();
  return 0.5 * (cov + cov.transpose());
}

/// A random context: any node, mean at the node's pose, random covariance and open doors.
MotionContext randomContext(const BeliefPrm& prm, std::mt19937_64& rng) {
  MotionContext c;
  std::uniform_int_distribution<int> node(0, static_cast<int>(prm.roadmap().nodes().size()) - 1);
  c.node = node(rng);
  c.belief.mean = prm.roadmap().node(c.node).pose;
  c.belief.cov = randomCovariance(rng);
  for (const auto& d : prm.world().doors())
    if (d.opening == mptp::world::Door::Opening::kAutomatic && (rng() & 1)) c.open_doors.insert(d.name);
  return c;
}

/// Checks every bound of query (ctx, q) against its actual cost; returns the answer's cost.
void checkQuery(BeliefPrm& prm, const MotionContext& ctx, const MotionQuery& q, const std::string& what) {
  auto a = prm.query(ctx, q);
  ASSERT_TRUE(a.isOk()) << a.status().message();
  if (!a->found) return;  // +inf: any bound holds
  auto lb = prm.lowerBound(ctx, q);
  ASSERT_TRUE(lb.isOk()) << lb.status().message();
  const double tol = 1e-9 * std::max(1.0, a->cost);
  EXPECT_LE(*lb, a->cost + tol) << what;
  const CostMode mode = *q.mode;
  if (mode == CostMode::kEuclidean) {
    EXPECT_DOUBLE_EQ(*lb, a->cost) << what;
  }
  if (mode == CostMode::kPetlon && !a->query.enforce_eta.value_or(false)) {
    EXPECT_NEAR(*lb, a->cost, tol) << what;
  }
  const std::string& region = prm.roadmap().node(ctx.node).region;
  if (q.kind == ActionKind::kGotoRegion) {
    auto node_lb = prm.lowerBound(ctx.node, q.target, mode);
    ASSERT_TRUE(node_lb.isOk());
    EXPECT_LE(*node_lb, *lb + tol) << what;
    if (!region.empty()) {
      auto region_lb = prm.lowerBound(region, q.target, mode);
      ASSERT_TRUE(region_lb.isOk());
      EXPECT_LE(*region_lb, *node_lb + tol) << what;
    }
  } else if (!region.empty()) {
    auto door_lb = prm.lowerBoundToDoor(region, q.target, mode);
    ASSERT_TRUE(door_lb.isOk());
    EXPECT_LE(*door_lb, a->cost + tol) << what;
  }
}

void randomQueries(const std::string& world, const std::string& density, int seeds, int contexts_per_seed) {
  for (int seed = 1; seed <= seeds; ++seed) {
    auto prm = make(world, density, std::to_string(seed));
    ASSERT_TRUE(prm);
    std::mt19937_64 rng(1000 + static_cast<unsigned>(seed));
    std::vector<std::string> regions, doors;
    for (const auto& r : prm->world().regions()) regions.push_back(r.name);
    for (const auto& d : prm->world().doors())
      if (d.opening == mptp::world::Door::Opening::kAutomatic) doors.push_back(d.name);
    for (int k = 0; k < contexts_per_seed; ++k) {
      const MotionContext ctx = randomContext(*prm, rng);
      MotionQuery q;
      const bool door = !doors.empty() && rng() % 4 == 0;
      q.kind = door ? ActionKind::kGotoDoor : ActionKind::kGotoRegion;
      q.target = door ? doors[rng() % doors.size()] : regions[rng() % regions.size()];
      for (CostMode mode : kModes) {
        q.mode = mode;
        checkQuery(*prm, ctx, q,
                   world + " seed " + std::to_string(seed) + " ctx " + std::to_string(k) + " node " +
                       std::to_string(ctx.node) + " -> " + q.target + " " + mptp::motion::costModeName(mode));
      }
    }
  }
}

}  // namespace

TEST(MotionLowerBound, OfficeRandomContextsNeverOverestimate) { randomQueries("office", "1", 3, 40); }

TEST(MotionLowerBound, CorridorRandomContextsNeverOverestimate) { randomQueries("corridor", "1.5", 3, 40); }

TEST(MotionLowerBound, ChainedOfficeQueriesFromTheStart) {
  // The contexts the planner really produces: successors of earlier answers.
  auto prm = make("office", "1.5", "2");
  ASSERT_TRUE(prm);
  for (CostMode mode : kModes) {
    MotionContext ctx = prm->initialContext();
    for (const std::string goal : {"c2", "c8", "c5", "c1", "l"}) {
      MotionQuery q;
      q.target = goal;
      q.mode = mode;
      checkQuery(*prm, ctx, q, goal + std::string(" ") + mptp::motion::costModeName(mode));
      auto a = prm->query(ctx, q);
      ASSERT_TRUE(a.isOk());
      if (a->found) ctx = a->successor;
    }
  }
}

TEST(MotionLowerBound, AttachmentBoundsNeverExceedEvaluate) {
  auto made = mptp::task::makeAttachment("belief_prm", kRoot + "/config/belief_prm.yaml",
                                         {"world_file=config/worlds/office.yaml", "density=1"});
  ASSERT_TRUE(made.isOk()) << made.status().message();
  auto& att = dynamic_cast<mptp::motion::BeliefPrmAttachment&>(**made);
  mptp::task::GeometricContext ctx = att.initialContext();
  for (const std::string to : {"c3", "c7", "l", "c1"}) {
    const std::string from = ctx.location.empty() ? "s" : ctx.location;
    mptp::task::AttachmentQuery q;
    q.action = "goto_region";
    q.args = {"r", from, to};
    q.triggers.push_back({"triggered", {from, to}, 1.0});
    auto ans = att.evaluate(q, ctx);
    ASSERT_TRUE(ans.isOk()) << ans.status().message();
    const auto lb = att.lowerBound(q);
    EXPECT_LE(lb.external, ans->values.external + 1e-9) << from << " -> " << to;
    EXPECT_GT(lb.external, 0.0) << from << " -> " << to;
    ctx = ans->successor;
  }
}

// A replan can start from an estimate closer to a wall than the robot's
// radius (the robot stopped at a wall it did not expect): the query still
// starts on the roadmap, from a node in straight-line reach.
TEST(MotionLowerBound, AStartPoseCloserToAWallThanTheRadiusStillReachesTheRoadmap) {
  auto made = mptp::task::makeAttachment("belief_prm", kRoot + "/config/belief_prm.yaml",
                                         {"world_file=config/worlds/office.yaml", "density=1"});
  ASSERT_TRUE(made.isOk()) << made.status().message();
  auto& att = dynamic_cast<mptp::motion::BeliefPrmAttachment&>(**made);
  mptp::task::GeometricContext ctx = att.initialContext();
  ctx.roadmap_node = -1;
  ctx.mean = {16.175, 22.0, 0.0};  // 0.1 m from the wall x = 16 (0.15 thick) in c3; radius 0.18
  ctx.location = "c3";
  mptp::task::AttachmentQuery q;
  q.action = "goto_region";
  q.args = {"r", "c3", "c4"};
  q.triggers.push_back({"triggered", {"c3", "c4"}, 1.0});
  auto ans = att.evaluate(q, ctx);
  ASSERT_TRUE(ans.isOk()) << ans.status().message();
  EXPECT_TRUE(ans->feasible) << ans->reason;
}

TEST(MotionLowerBound, CorridorDoorBoundsThroughTheAttachment) {
  auto made = mptp::task::makeAttachment("belief_prm", kRoot + "/config/belief_prm.yaml",
                                         {"world_file=config/worlds/corridor.yaml", "density=1.5"});
  ASSERT_TRUE(made.isOk()) << made.status().message();
  auto& att = dynamic_cast<mptp::motion::BeliefPrmAttachment&>(**made);
  const mptp::task::GeometricContext start = att.initialContext();
  // goto_door (expanded r1 a1), then the move through it (triggered a1 r2).
  mptp::task::AttachmentQuery to_door;
  to_door.action = "goto_door";
  to_door.args = {"r1", "a1"};
  to_door.triggers.push_back({"expanded", {"r1", "a1"}, 1.0});
  auto a = att.evaluate(to_door, start);
  ASSERT_TRUE(a.isOk()) << a.status().message();
  EXPECT_LE(att.lowerBound(to_door).external, a->values.external + 1e-9);
  // (0 is right here: the robot may already stand at a1's front node in r1.)
  EXPECT_GE(att.lowerBound(to_door).external, 0.0);
  mptp::task::AttachmentQuery through;
  through.action = "goto_room_via_door";
  through.args = {"r1", "r2", "a1"};
  through.triggers.push_back({"triggered", {"a1", "r2"}, 1.0});
  auto b = att.evaluate(through, a->successor);
  ASSERT_TRUE(b.isOk()) << b.status().message();
  EXPECT_LE(att.lowerBound(through).external, b->values.external + 1e-9);
  EXPECT_GT(att.lowerBound(through).external, 0.0);
}

TEST(MotionLowerBound, LabelFloorNeverDecreasesWithoutLandmarks) {
  // tr(S) + v (S the position covariance given the heading) never decreases
  // under predictions and bounds the trace: the belief-dependent floor.
  auto prm = make("office", "1", "3");
  ASSERT_TRUE(prm);
  const auto& rm = prm->roadmap();
  const auto& prop = prm->propagator();
  std::mt19937_64 rng(7);
  int checked = 0;
  for (int k = 0; k < 400; ++k) {
    mptp::belief::Belief b;
    int node = static_cast<int>(rng() % rm.nodes().size());
    b.mean = rm.node(node).pose;
    b.cov = randomCovariance(rng);
    for (int step = 0; step < 6; ++step) {
      const auto& edges = rm.edges(node);
      if (edges.empty()) break;
      const int next = edges[rng() % edges.size()].to;
      const double floor_before = TraceFloor::labelFloor(b.cov);
      mptp::belief::Belief p = prop.predictEdge(b, rm.node(next).pose);
      EXPECT_GE(p.cov.trace(), floor_before * (1 - 1e-9));
      EXPECT_GE(TraceFloor::labelFloor(p.cov), floor_before * (1 - 1e-9) - 1e-15);
      ++checked;
      b = p;
      node = next;
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(MotionLowerBound, NodeTraceFloorHoldsForRandomPriors) {
  // The prior-independent floor at a node is below the actual posterior trace
  // on arrival over any incoming edge, from random priors (means perturbed
  // around the neighbour's pose by the prior's own spread).
  for (const std::string world : {"office", "corridor"}) {
    auto prm = make(world, "1", "4");
    ASSERT_TRUE(prm);
    const auto& rm = prm->roadmap();
    const auto& prop = prm->propagator();
    TraceFloor floor(rm, prop);
    std::mt19937_64 rng(11);
    std::normal_distribution<double> n01(0.0, 1.0);
    for (int k = 0; k < 3000; ++k) {
      const int to = static_cast<int>(rng() % rm.nodes().size());
      const auto& edges = rm.edges(to);
      if (edges.empty()) continue;
      const int from = edges[rng() % edges.size()].to;
      mptp::belief::Belief b;
      b.cov = 0.01 * randomCovariance(rng);
      const Eigen::LLT<Eigen::Matrix3d> llt(b.cov);
      b.mean = rm.node(from).pose + llt.matrixL() * Eigen::Vector3d(n01(rng), n01(rng), n01(rng));
      mptp::world::DoorState all_open;
      for (const auto& d : prm->world().doors()) all_open.open.insert(d.name);
      auto post = prop.propagateEdge(b, rm.node(to).pose, to, prop.observableLandmarks(rm.node(to).pose, all_open),
                                     99);
      ASSERT_TRUE(post.isOk());
      EXPECT_LE(floor.nodeTrace(to), post->cov.trace()) << world << " " << from << " -> " << to;
      if (floor.clean(to)) {
        EXPECT_LE(floor.nodeTrace(to), floor.maxCleanTrace());
      }
    }
  }
}
