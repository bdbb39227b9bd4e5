// Belief search and the BeliefPrm module (issue 5 items 4-6): determinism,
// best_first never costlier than greedy, the belief matters, η infeasibility,
// the door-edge lifecycle, Euclidean mode, re-costing, lower bounds, options.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <queue>

#include "mptp/motion/belief_prm.h"

using mptp::StatusCode;
using mptp::motion::ActionKind;
using mptp::motion::BeliefPrm;
using mptp::motion::CostMode;
using mptp::motion::MotionAnswer;
using mptp::motion::MotionContext;
using mptp::motion::MotionQuery;
using mptp::motion::SearchAlgorithm;

namespace {

const std::string kRoot = MPTP_SOURCE_DIR;

std::unique_ptr<BeliefPrm> make(const std::string& world, std::map<std::string, std::string> set = {}) {
  if (!set.count("density")) set["density"] = "1";
  auto prm = BeliefPrm::create(kRoot + "/config/worlds/" + world + ".yaml", kRoot + "/config/belief.yaml",
                               kRoot + "/config/belief_prm.yaml", set);
  EXPECT_TRUE(prm.isOk()) << prm.status().message();
  return prm.isOk() ? std::move(prm).value() : nullptr;
}

MotionAnswer ask(BeliefPrm& prm, const MotionContext& ctx, const std::string& target, CostMode mode,
                 SearchAlgorithm search, ActionKind kind = ActionKind::kGotoRegion) {
  MotionQuery q;
  q.kind = kind;
  q.target = target;
  q.mode = mode;
  q.search = search;
  auto a = prm.query(ctx, q);
  EXPECT_TRUE(a.isOk()) << a.status().message();
  return a.isOk() ? std::move(a).value() : MotionAnswer{};
}

bool bitEqual(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectIdentical(const MotionAnswer& a, const MotionAnswer& b) {
  EXPECT_TRUE(bitEqual(a.cost, b.cost));
  EXPECT_TRUE(bitEqual(a.goal_trace, b.goal_trace));
  EXPECT_EQ(a.goal_node, b.goal_node);
  EXPECT_EQ(a.feasible, b.feasible);
  EXPECT_EQ(a.noise_seed, b.noise_seed);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].node, b.path[i].node);
    EXPECT_EQ(0, std::memcmp(a.path[i].belief.cov.data(), b.path[i].belief.cov.data(), 9 * sizeof(double)));
    EXPECT_EQ(0, std::memcmp(a.path[i].belief.mean.data(), b.path[i].belief.mean.data(), 3 * sizeof(double)));
  }
  EXPECT_EQ(a.successor, b.successor);
}

bool isSpd(const Eigen::Matrix3d& c) { return mptp::belief::isSymmetricPositiveDefinite(c); }

}  // namespace

class OfficePrm : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { prm_ = make("office").release(); }
  static void TearDownTestSuite() {
    delete prm_;
    prm_ = nullptr;
  }
  static BeliefPrm* prm_;
};
BeliefPrm* OfficePrm::prm_ = nullptr;

TEST_F(OfficePrm, SameQueryTwiceIsBitIdenticalAcrossInstances) {
  ASSERT_NE(prm_, nullptr);
  auto other = make("office", {{"memoise", "false"}});
  ASSERT_NE(other, nullptr);
  for (CostMode mode : {CostMode::kMptp, CostMode::kPetlon, CostMode::kSigmaEuclidean}) {
    const MotionAnswer a = ask(*prm_, prm_->initialContext(), "c3", mode, SearchAlgorithm::kBestFirst);
    const MotionAnswer b = ask(*other, other->initialContext(), "c3", mode, SearchAlgorithm::kBestFirst);
    const MotionAnswer c = ask(*other, other->initialContext(), "c3", mode, SearchAlgorithm::kBestFirst);
    ASSERT_TRUE(a.found);
    expectIdentical(a, b);
    expectIdentical(b, c);
    EXPECT_FALSE(c.memo_hit);
  }
}

TEST_F(OfficePrm, DifferentObservationSeedChangesTheSimulatedObservations) {
  auto other = make("office", {{"observation_seed", "2"}});
  ASSERT_NE(other, nullptr);
  bool differs = false;
  for (const std::string goal : {"c1", "c3", "c6", "l"}) {
    const MotionAnswer a = ask(*prm_, prm_->initialContext(), goal, CostMode::kMptp, SearchAlgorithm::kBestFirst);
    const MotionAnswer b = ask(*other, other->initialContext(), goal, CostMode::kMptp, SearchAlgorithm::kBestFirst);
    EXPECT_NE(a.noise_seed, b.noise_seed);
    differs |= a.path.size() != b.path.size() || !bitEqual(a.cost, b.cost) ||
               a.path.back().belief.mean != b.path.back().belief.mean;
  }
  EXPECT_TRUE(differs);
}

TEST_F(OfficePrm, MemoisationHitsOnTheSameQuery) {
  auto prm = make("office");
  ASSERT_NE(prm, nullptr);
  const MotionAnswer a = ask(*prm, prm->initialContext(), "c4", CostMode::kMptp, SearchAlgorithm::kBestFirst);
  EXPECT_FALSE(a.memo_hit);
  EXPECT_EQ(prm->memoHits(), 0);
  const MotionAnswer b = ask(*prm, prm->initialContext(), "c4", CostMode::kMptp, SearchAlgorithm::kBestFirst);
  EXPECT_TRUE(b.memo_hit);
  EXPECT_EQ(prm->memoHits(), 1);
  expectIdentical(a, b);
  // A different mode or belief is a different query.
  ask(*prm, prm->initialContext(), "c4", CostMode::kPetlon, SearchAlgorithm::kBestFirst);
  MotionContext c = prm->initialContext();
  c.belief.cov(0, 0) *= 2;
  ask(*prm, c, "c4", CostMode::kMptp, SearchAlgorithm::kBestFirst);
  EXPECT_EQ(prm->memoHits(), 1);
  EXPECT_EQ(prm->memoSize(), 3u);
}

TEST_F(OfficePrm, AQueryCutShortByTheDeadlineIsNoAnswerAndIsNotMemoised) {
  auto prm = make("office");
  ASSERT_NE(prm, nullptr);
  MotionQuery q;
  q.target = "c9";
  q.mode = CostMode::kMptp;
  q.search = SearchAlgorithm::kBestFirst;
  prm->setDeadline(std::chrono::steady_clock::now());
  auto cut = prm->query(prm->initialContext(), q);
  ASSERT_FALSE(cut.isOk());
  EXPECT_EQ(cut.status().code(), StatusCode::kTimeLimit);
  EXPECT_NE(cut.status().message().find("cut short by the deadline"), std::string::npos) << cut.status().message();
  EXPECT_EQ(prm->memoSize(), 0u);
  EXPECT_EQ(prm->deadlineCuts(), 1);
  // Without the deadline the same query is answered (not from a memo) as a
  // module that never met a deadline answers it.
  prm->setDeadline(std::nullopt);
  auto full = prm->query(prm->initialContext(), q);
  ASSERT_TRUE(full.isOk()) << full.status().message();
  EXPECT_FALSE(full->memo_hit);
  EXPECT_TRUE(full->found);
  expectIdentical(*full, ask(*prm_, prm_->initialContext(), "c9", CostMode::kMptp, SearchAlgorithm::kBestFirst));
}

TEST_F(OfficePrm, TheMemoKeepsTheMostRecentAnswersWithinItsBound) {
  auto prm = make("office", {{"memo_max_entries", "2"}});
  ASSERT_NE(prm, nullptr);
  const MotionContext start = prm->initialContext();
  const MotionAnswer c4 = ask(*prm, start, "c4", CostMode::kMptp, SearchAlgorithm::kBestFirst);
  ask(*prm, start, "c3", CostMode::kMptp, SearchAlgorithm::kBestFirst);
  EXPECT_TRUE(ask(*prm, start, "c4", CostMode::kMptp, SearchAlgorithm::kBestFirst).memo_hit);  // c4 is now the newest
  ask(*prm, start, "c6", CostMode::kMptp, SearchAlgorithm::kBestFirst);  // c3, the oldest, goes
  EXPECT_EQ(prm->memoSize(), 2u);
  EXPECT_EQ(prm->memoEvictions(), 1);
  EXPECT_TRUE(ask(*prm, start, "c4", CostMode::kMptp, SearchAlgorithm::kBestFirst).memo_hit);
  const MotionAnswer c3 = ask(*prm, start, "c3", CostMode::kMptp, SearchAlgorithm::kBestFirst);
  EXPECT_FALSE(c3.memo_hit) << "c3 was dropped";
  EXPECT_EQ(prm->memoSize(), 2u);
  EXPECT_EQ(prm->memoEvictions(), 2);
  // A dropped answer comes back identical: the bound changes no plan.
  const MotionAnswer c6 = ask(*prm, start, "c6", CostMode::kMptp, SearchAlgorithm::kBestFirst);
  EXPECT_FALSE(c6.memo_hit) << "c6 was dropped for c3";
  auto unbounded = make("office", {{"memo_max_entries", "0"}});
  ASSERT_NE(unbounded, nullptr);
  MotionAnswer ref = ask(*unbounded, unbounded->initialContext(), "c6", CostMode::kMptp, SearchAlgorithm::kBestFirst);
  expectIdentical(ref, c6);
  for (const std::string goal : {"c1", "c2", "c3", "c4", "c5", "c7"})
    ask(*unbounded, unbounded->initialContext(), goal, CostMode::kMptp, SearchAlgorithm::kBestFirst);
  EXPECT_EQ(unbounded->memoSize(), 7u);
  EXPECT_EQ(unbounded->memoEvictions(), 0);
}

TEST_F(OfficePrm, CovarianceStaysSpdAndPathsAreRoadmapPaths) {
  MotionContext ctx = prm_->initialContext();
  for (const std::string goal : {"c3", "c4", "c9", "c6", "l"}) {
    const MotionAnswer a = ask(*prm_, ctx, goal, CostMode::kMptp, SearchAlgorithm::kBestFirst);
    ASSERT_TRUE(a.found) << goal << ": " << a.reason;
    EXPECT_EQ(a.path.front().node, ctx.node);
    EXPECT_EQ(prm_->roadmap().node(a.goal_node).region, goal);
    for (size_t i = 0; i < a.path.size(); ++i) {
      EXPECT_TRUE(isSpd(a.path[i].belief.cov)) << goal << " node " << i;
      EXPECT_EQ(a.path[i].pose, prm_->roadmap().node(a.path[i].node).pose);
      if (i == 0) continue;
      bool edge = false;
      for (const auto& e : prm_->roadmap().edges(a.path[i - 1].node)) edge |= e.to == a.path[i].node;
      EXPECT_TRUE(edge) << goal << ": no roadmap edge " << a.path[i - 1].node << "-" << a.path[i].node;
    }
    EXPECT_DOUBLE_EQ(a.goal_trace, a.path.back().belief.cov.trace());
    ctx = a.successor;
  }
}

TEST(BeliefSearch, BestFirstNeverCostlierThanGreedy) {
  int compared = 0, strictly_better = 0;
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    auto prm = make("office", {{"seed", std::to_string(seed)}});
    ASSERT_NE(prm, nullptr);
    for (CostMode mode : {CostMode::kMptp, CostMode::kPetlon, CostMode::kSigmaEuclidean}) {
      MotionContext ctx = prm->initialContext();
      for (const std::string goal : {"c3", "c4", "c9", "c1", "l"}) {
        const MotionAnswer g = ask(*prm, ctx, goal, mode, SearchAlgorithm::kGreedy);
        const MotionAnswer b = ask(*prm, ctx, goal, mode, SearchAlgorithm::kBestFirst);
        ASSERT_TRUE(b.found) << goal;
        if (g.found && g.feasible) {
          EXPECT_TRUE(b.feasible) << "seed " << seed << " " << goal;
          EXPECT_LE(b.cost, g.cost) << "seed " << seed << " mode " << costModeName(mode) << " " << goal;
          strictly_better += b.cost < g.cost - 1e-9;
        }
        ++compared;
        // Continue from best-first's answer so later queries start from varied beliefs.
        ctx = b.successor;
      }
    }
  }
  EXPECT_EQ(compared, 45);
  EXPECT_GT(strictly_better, 0);
}

TEST(BeliefSearch, PetlonBestFirstIsTheShortestPath) {
  auto prm = make("office", {{"eta_at_goal", "false"}});
  ASSERT_NE(prm, nullptr);
  const auto& rm = prm->roadmap();
  // Dijkstra from the start node.
  std::vector<double> dist(rm.nodes().size(), 1e300);
  using E = std::pair<double, int>;
  std::priority_queue<E, std::vector<E>, std::greater<E>> q;
  dist[0] = 0;
  q.push({0, 0});
  while (!q.empty()) {
    auto [d, n] = q.top();
    q.pop();
    if (d > dist[static_cast<size_t>(n)]) continue;
    for (const auto& e : rm.edges(n))
      if (d + e.length < dist[static_cast<size_t>(e.to)]) {
        dist[static_cast<size_t>(e.to)] = d + e.length;
        q.push({d + e.length, e.to});
      }
  }
  for (const std::string goal : {"c3", "c5", "c8", "l"}) {
    double best = 1e300;
    for (int g : rm.regionNodes(goal)) best = std::min(best, dist[static_cast<size_t>(g)]);
    const MotionAnswer a = ask(*prm, prm->initialContext(), goal, CostMode::kPetlon, SearchAlgorithm::kBestFirst);
    EXPECT_NEAR(a.path_length, best, 1e-9) << goal;
    EXPECT_NEAR(a.cost, prm->options().weights.mu * best, 1e-9) << goal;
  }
}

TEST_F(OfficePrm, TheBeliefMatters) {
  MotionContext sure = prm_->initialContext();
  MotionContext unsure = sure;
  unsure.belief.cov = Eigen::Vector3d(0.5, 0.5, 0.05).asDiagonal();
  const MotionAnswer a = ask(*prm_, sure, "c4", CostMode::kMptp, SearchAlgorithm::kBestFirst);
  const MotionAnswer b = ask(*prm_, unsure, "c4", CostMode::kMptp, SearchAlgorithm::kBestFirst);
  ASSERT_TRUE(a.found && b.found);
  EXPECT_NE(a.cost, b.cost);
  EXPECT_LT(a.cost, b.cost);
  // PETLON's geometric cost does not depend on the belief.
  const MotionAnswer c = ask(*prm_, sure, "c4", CostMode::kPetlon, SearchAlgorithm::kBestFirst);
  const MotionAnswer d = ask(*prm_, unsure, "c4", CostMode::kPetlon, SearchAlgorithm::kBestFirst);
  EXPECT_DOUBLE_EQ(c.cost, d.cost);
}

TEST(BeliefSearch, InfeasibleWhenTheGoalTraceExceedsEta) {
  // Below any reachable goal trace: one tag's range variance alone is
  // sigma_r(1 m)^2 = 2.5e-5 m^2 with the calibrated Q, 1.6e-3 m^2 with the
  // hand-set one, and every edge adds W's noise.
  auto prm = make("office", {{"eta", "1e-8"}});
  ASSERT_NE(prm, nullptr);
  EXPECT_DOUBLE_EQ(prm->eta(), 1e-8);
  EXPECT_TRUE(prm->etaAtRegionGoals());
  for (SearchAlgorithm s : {SearchAlgorithm::kGreedy, SearchAlgorithm::kBestFirst}) {
    const MotionAnswer a = ask(*prm, prm->initialContext(), "c5", CostMode::kMptp, s);
    EXPECT_TRUE(a.found);
    EXPECT_FALSE(a.feasible);
    EXPECT_GT(a.goal_trace, 1e-8);
    EXPECT_NE(a.reason.find("exceeds eta"), std::string::npos) << a.reason;
  }
  // The world's η (office: 3 m²) with a very uncertain start belief: PETLON's
  // geometric planner does not check it; forced, feasibility is exactly
  // tr(Σ_goal) <= η.
  auto office = make("office");
  ASSERT_NE(office, nullptr);
  EXPECT_DOUBLE_EQ(office->eta(), 3.0);
  MotionContext lost = office->initialContext();
  lost.belief.cov = Eigen::Vector3d(6.0, 6.0, 0.5).asDiagonal();
  for (const std::string goal : {"s", "c1", "c5", "l"}) {
    const MotionAnswer b = ask(*office, lost, goal, CostMode::kPetlon, SearchAlgorithm::kBestFirst);
    EXPECT_TRUE(b.feasible) << "PETLON's geometric planner does not check eta";
    MotionQuery q;
    q.target = goal;
    q.mode = CostMode::kPetlon;
    q.search = SearchAlgorithm::kGreedy;
    q.enforce_eta = true;
    auto c = office->query(lost, q);
    ASSERT_TRUE(c.isOk());
    EXPECT_EQ(c->feasible, c->goal_trace <= 3.0) << goal;
  }
  // Feasible with the default budget from the initial belief.
  EXPECT_TRUE(ask(*office, office->initialContext(), "c1", CostMode::kMptp, SearchAlgorithm::kBestFirst).feasible);
}

TEST_F(OfficePrm, EuclideanModeIsTheStraightLineToTheNearestInstantiation) {
  const MotionContext ctx = prm_->initialContext();
  for (const std::string goal : {"c3", "c7", "l"}) {
    const MotionAnswer a = ask(*prm_, ctx, goal, CostMode::kEuclidean, SearchAlgorithm::kBestFirst);
    double best = 1e300;
    int best_node = -1;
    for (int g : prm_->roadmap().regionNodes(goal)) {
      const double d = (prm_->roadmap().node(g).pose.head<2>() - prm_->roadmap().node(ctx.node).pose.head<2>()).norm();
      if (d < best) {
        best = d;
        best_node = g;
      }
    }
    EXPECT_DOUBLE_EQ(a.cost, best) << goal;
    EXPECT_EQ(a.goal_node, best_node);
    EXPECT_EQ(a.ekf_predicts, 0);
    EXPECT_TRUE(a.feasible);
    EXPECT_EQ(a.successor.node, best_node);
    auto lb = prm_->lowerBound(ctx.node, goal, CostMode::kEuclidean);
    ASSERT_TRUE(lb.isOk());
    EXPECT_DOUBLE_EQ(*lb, best);
  }
}

TEST_F(OfficePrm, RecostUnderItsOwnModeReproducesTheCost) {
  MotionContext ctx = prm_->initialContext();
  for (const std::string goal : {"c3", "c9"}) {
    for (CostMode mode : {CostMode::kMptp, CostMode::kPetlon, CostMode::kSigmaEuclidean, CostMode::kEuclidean}) {
      for (SearchAlgorithm s : {SearchAlgorithm::kGreedy, SearchAlgorithm::kBestFirst}) {
        const MotionAnswer a = ask(*prm_, ctx, goal, mode, s);
        ASSERT_TRUE(a.found);
        auto r = prm_->recost(a, mode);
        ASSERT_TRUE(r.isOk()) << r.status().message();
        EXPECT_TRUE(bitEqual(r->cost, a.cost)) << goal << " " << costModeName(mode) << " " << r->cost << " vs "
                                               << a.cost;
        EXPECT_EQ(r->feasible, a.feasible);
        EXPECT_TRUE(bitEqual(r->goal_trace, a.goal_trace));
      }
    }
    // The PETLON plan re-costed with the MPTP cost is never cheaper than the MPTP plan's
    // own cost by more than what the independent observations could explain; it is
    // at least its length.
    const MotionAnswer p = ask(*prm_, ctx, goal, CostMode::kPetlon, SearchAlgorithm::kBestFirst);
    auto r = prm_->recost(p, CostMode::kMptp);
    ASSERT_TRUE(r.isOk());
    EXPECT_GT(r->cost, p.cost);
    ctx = p.successor;
  }
  // A broken path is an input error.
  auto bad = prm_->recost({0, prm_->roadmap().regionNodes("c5").front()}, prm_->initialContext().belief,
                          CostMode::kMptp, 1);
  EXPECT_FALSE(bad.isOk());
  EXPECT_EQ(bad.status().code(), StatusCode::kInputError);
}

TEST_F(OfficePrm, LowerBoundNeverOverestimates) {
  MotionContext ctx = prm_->initialContext();
  for (const std::string goal : {"c2", "c8", "l", "c5"}) {
    for (CostMode mode : {CostMode::kMptp, CostMode::kPetlon, CostMode::kSigmaEuclidean, CostMode::kEuclidean}) {
      MotionQuery q;
      q.target = goal;
      q.mode = mode;
      auto lb = prm_->lowerBound(ctx, q);
      ASSERT_TRUE(lb.isOk());
      auto a = prm_->query(ctx, q);
      ASSERT_TRUE(a.isOk());
      EXPECT_LE(*lb, a->cost + 1e-9) << goal << " " << costModeName(mode);
      auto from_region = prm_->lowerBound(prm_->roadmap().node(ctx.node).region, goal, mode);
      ASSERT_TRUE(from_region.isOk());
      EXPECT_LE(*from_region, *lb + 1e-9);
    }
    ctx = ask(*prm_, ctx, goal, CostMode::kMptp, SearchAlgorithm::kBestFirst).successor;
  }
  EXPECT_EQ(prm_->lowerBound(0, "nowhere").status().code(), StatusCode::kNotFound);
}

// --- corridor doors ----------------------------------------------------------

class CorridorPrm : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { prm_ = make("corridor", {{"density", "1.5"}}).release(); }
  static void TearDownTestSuite() {
    delete prm_;
    prm_ = nullptr;
  }
  static BeliefPrm* prm_;

  static bool usesDoorEdge(const MotionAnswer& a, const std::string& door) {
    const int f = prm_->roadmap().doorFrontNode(door, -1), t = prm_->roadmap().doorFrontNode(door, +1);
    for (size_t i = 1; i < a.path.size(); ++i) {
      const int u = a.path[i - 1].node, v = a.path[i].node;
      if ((u == f && v == t) || (u == t && v == f)) return true;
    }
    return false;
  }
  static bool visitsCorridor(const MotionAnswer& a) {
    for (const auto& n : a.path)
      if (prm_->roadmap().node(n.node).region == "corridor") return true;
    return false;
  }
};
BeliefPrm* CorridorPrm::prm_ = nullptr;

TEST_F(CorridorPrm, EtaAppliesAtDoorsNotAtRoomGoals) {
  EXPECT_DOUBLE_EQ(prm_->eta(), 0.75);
  EXPECT_FALSE(prm_->etaAtRegionGoals());
}

TEST_F(CorridorPrm, WithoutTheDoorEdgeR1ToR2GoesViaTheCorridor) {
  const MotionContext ctx = prm_->initialContext();
  ASSERT_EQ(prm_->roadmap().node(ctx.node).region, "r1");
  for (CostMode mode : {CostMode::kMptp, CostMode::kPetlon}) {
    const MotionAnswer a = ask(*prm_, ctx, "r2", mode, SearchAlgorithm::kBestFirst);
    ASSERT_TRUE(a.found) << a.reason;
    EXPECT_FALSE(usesDoorEdge(a, "a1"));
    EXPECT_TRUE(visitsCorridor(a));
    EXPECT_TRUE(a.doors_traversed.empty());
  }
}

TEST_F(CorridorPrm, DoorEdgeLifecycle) {
  const MotionContext start = prm_->initialContext();
  const MotionAnswer around = ask(*prm_, start, "r2", CostMode::kPetlon, SearchAlgorithm::kBestFirst);
  // goto_door: to the front node on the robot's side (r1 is a1's `from` side).
  const MotionAnswer door = ask(*prm_, start, "a1", CostMode::kMptp, SearchAlgorithm::kBestFirst, ActionKind::kGotoDoor);
  ASSERT_TRUE(door.found) << door.reason;
  EXPECT_EQ(door.goal_node, prm_->roadmap().doorFrontNode("a1", -1));
  EXPECT_LE(door.goal_trace, 0.75);
  EXPECT_TRUE(door.feasible);
  EXPECT_EQ(door.successor.node, door.goal_node);
  EXPECT_EQ(door.successor.open_doors, std::set<std::string>{"a1"});
  EXPECT_TRUE(start.open_doors.empty()) << "the input context is a value; it is not edited";
  // goto_room through the open door: the edge is used, then removed.
  for (CostMode mode : {CostMode::kPetlon, CostMode::kMptp}) {
    const MotionAnswer through = ask(*prm_, door.successor, "r2", mode, SearchAlgorithm::kBestFirst);
    ASSERT_TRUE(through.found) << through.reason;
    EXPECT_TRUE(usesDoorEdge(through, "a1"));
    EXPECT_EQ(through.doors_traversed, std::vector<std::string>{"a1"});
    EXPECT_TRUE(through.successor.open_doors.empty());
    EXPECT_FALSE(visitsCorridor(through));
    if (mode == CostMode::kPetlon) {
      EXPECT_LT(door.path_length + through.path_length, around.path_length);
    }
    auto r = prm_->recost(through, mode);
    ASSERT_TRUE(r.isOk()) << r.status().message();
    EXPECT_TRUE(bitEqual(r->cost, through.cost));
  }
  // Over budget: no edge is added.
  auto tight = make("corridor", {{"density", "1.5"}, {"eta", "0.01"}});
  ASSERT_NE(tight, nullptr);
  const MotionAnswer closed =
      ask(*tight, tight->initialContext(), "a1", CostMode::kMptp, SearchAlgorithm::kBestFirst, ActionKind::kGotoDoor);
  EXPECT_TRUE(closed.found);
  EXPECT_GT(closed.goal_trace, 0.01);
  EXPECT_FALSE(closed.feasible);
  EXPECT_TRUE(closed.successor.open_doors.empty());
}

TEST_F(CorridorPrm, GotoDoorErrors) {
  const MotionContext start = prm_->initialContext();
  MotionQuery q;
  q.kind = ActionKind::kGotoDoor;
  q.target = "d1";  // human-opened, not automatic
  EXPECT_EQ(prm_->query(start, q).status().code(), StatusCode::kInputError);
  q.target = "zz";
  EXPECT_EQ(prm_->query(start, q).status().code(), StatusCode::kNotFound);
  q.target = "a4";  // joins r6 and r7: the robot in r1 is on neither side
  auto a = prm_->query(start, q);
  ASSERT_TRUE(a.isOk());
  EXPECT_FALSE(a->found);
  EXPECT_FALSE(a->feasible);
  EXPECT_NE(a->reason.find("neither side"), std::string::npos);
  MotionContext bad = start;
  bad.open_doors.insert("d2");
  EXPECT_EQ(prm_->gotoRegion(bad, "r3").status().code(), StatusCode::kInputError);
}

// --- context, options --------------------------------------------------------

TEST(MotionContext, EqualityAndStableHash) {
  MotionContext a;
  a.node = 3;
  a.belief.mean = Eigen::Vector3d(1, 2, 0.5);
  a.belief.cov = Eigen::Matrix3d::Identity() * 0.1;
  MotionContext b = a;
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.hash(), b.hash());
  b.open_doors.insert("a1");
  EXPECT_NE(a, b);
  EXPECT_NE(a.hash(), b.hash());
  b = a;
  b.belief.cov(0, 0) = std::nextafter(0.1, 1.0);
  EXPECT_NE(a, b);
  EXPECT_NE(a.hash(), b.hash());
  EXPECT_EQ(mptp::motion::MotionContextHash()(a), static_cast<std::size_t>(a.hash()));
}

TEST(BeliefPrmOptions, ShippedFileLoadsAndErrorsNameFileAndKey) {
  auto o = mptp::motion::loadBeliefPrmOptions(kRoot + "/config/belief_prm.yaml");
  ASSERT_TRUE(o.isOk()) << o.status().message();
  EXPECT_EQ(o->search, SearchAlgorithm::kBestFirst);
  EXPECT_EQ(o->cost_mode, CostMode::kMptp);
  EXPECT_FALSE(o->eta.has_value());
  auto defaults = mptp::motion::parseBeliefPrmOptions("", "empty");
  ASSERT_TRUE(defaults.isOk());
  EXPECT_DOUBLE_EQ(defaults->weights.msigma, o->weights.msigma) << "file and struct defaults agree";
  EXPECT_DOUBLE_EQ(defaults->dominance_epsilon, o->dominance_epsilon);
  EXPECT_DOUBLE_EQ(defaults->roadmap.density, o->roadmap.density);
  EXPECT_EQ(defaults->roadmap.min_region_samples, o->roadmap.min_region_samples);
  // The old per-region density with extra free-space samples is gone: say so.
  auto old = mptp::motion::parseBeliefPrmOptions("density: 1.5\nfree_density: 1.0\n", "old.yaml");
  ASSERT_FALSE(old.isOk());
  EXPECT_NE(old.status().message().find("old.yaml:2"), std::string::npos) << old.status().message();
  EXPECT_NE(old.status().message().find("free space"), std::string::npos) << old.status().message();

  auto typo = mptp::motion::parseBeliefPrmOptions("density: 1\nweights:\n  msigmaa: 2\n", "x.yaml");
  ASSERT_FALSE(typo.isOk());
  EXPECT_NE(typo.status().message().find("x.yaml:3"), std::string::npos) << typo.status().message();
  EXPECT_NE(typo.status().message().find("weights.msigmaa"), std::string::npos);
  auto bad = mptp::motion::parseBeliefPrmOptions("cost_mode: fast\n", "y.yaml");
  ASSERT_FALSE(bad.isOk());
  EXPECT_NE(bad.status().message().find("cost_mode"), std::string::npos);
  auto set = mptp::motion::parseBeliefPrmOptions("", "z", {{"density", "-1"}});
  ASSERT_FALSE(set.isOk());
  EXPECT_NE(set.status().message().find("--set density=-1"), std::string::npos);
  auto ok = mptp::motion::parseBeliefPrmOptions("", "z", {{"weights.mg", "0.5"}, {"eta", "2"}, {"search", "greedy"}});
  ASSERT_TRUE(ok.isOk()) << ok.status().message();
  EXPECT_DOUBLE_EQ(ok->weights.mg, 0.5);
  EXPECT_DOUBLE_EQ(*ok->eta, 2.0);
  EXPECT_EQ(ok->search, SearchAlgorithm::kGreedy);

  auto missing = BeliefPrm::create(kRoot + "/config/worlds/office.yaml", kRoot + "/config/belief.yaml",
                                   "/nonexistent/belief_prm.yaml");
  ASSERT_FALSE(missing.isOk());
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
  EXPECT_NE(missing.status().message().find("/nonexistent/belief_prm.yaml"), std::string::npos);
}

TEST(PsdOrder, LoewnerComparison) {
  const Eigen::Matrix3d a = Eigen::Vector3d(1, 1, 1).asDiagonal();
  Eigen::Matrix3d b = Eigen::Vector3d(2, 1, 1).asDiagonal();
  EXPECT_TRUE(mptp::motion::psdLessEqual(a, b));
  EXPECT_FALSE(mptp::motion::psdLessEqual(b, a));
  EXPECT_TRUE(mptp::motion::psdLessEqual(a, a));
  // Same trace, rotated: incomparable.
  Eigen::Matrix3d c = Eigen::Vector3d(1.5, 0.5, 1).asDiagonal();
  Eigen::Matrix3d d = Eigen::Vector3d(0.5, 1.5, 1).asDiagonal();
  EXPECT_FALSE(mptp::motion::psdLessEqual(c, d));
  EXPECT_FALSE(mptp::motion::psdLessEqual(d, c));
}
