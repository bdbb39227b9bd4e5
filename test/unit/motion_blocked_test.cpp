// Blocked areas in the motion context ("blocked:X,Y,R" roadmap edits,
// motion::BlockedDisc): the edit format and its errors, the context's value
// semantics, and BeliefPrm's answers around a disc — another route when the
// short one is blocked, infeasible with a reason when none is left, paths that
// keep the disc's inflated radius, the start inside a disc may be left.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "mptp/motion/belief_prm.h"
#include "mptp/motion/belief_prm_attachment.h"
#include "mptp/task/attachment_config.h"

using mptp::StatusCode;
using mptp::motion::ActionKind;
using mptp::motion::BeliefPrm;
using mptp::motion::BlockedDisc;
using mptp::motion::CostMode;
using mptp::motion::MotionAnswer;
using mptp::motion::MotionContext;
using mptp::motion::MotionQuery;
using mptp::motion::SearchAlgorithm;

namespace {

const std::string kRoot = MPTP_SOURCE_DIR;

BlockedDisc disc(double x, double y, double r) {
  BlockedDisc d;
  d.x = x;
  d.y = y;
  d.radius = r;
  return d;
}

double segmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d d = b - a;
  const double dd = d.squaredNorm();
  const double t = dd > 0 ? std::clamp((c - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a + t * d - c).norm();
}

}  // namespace

// --- the edit format ---------------------------------------------------------

TEST(BlockedEdit, ParsesFormatsAndRoundTrips) {
  auto d = mptp::motion::parseBlockedEdit("blocked:3.1,2.5,0.4");
  ASSERT_TRUE(d.isOk()) << d.status().message();
  EXPECT_EQ(d->x, 3.1);
  EXPECT_EQ(d->y, 2.5);
  EXPECT_EQ(d->radius, 0.4);
  EXPECT_EQ(mptp::motion::formatBlockedEdit(*d), "blocked:3.1,2.5,0.4");
  // Any double survives format -> parse bit-identically.
  const BlockedDisc odd = disc(1.0 / 3.0, -2.0 / 7.0, std::nextafter(0.35, 1.0));
  auto back = mptp::motion::parseBlockedEdit(mptp::motion::formatBlockedEdit(odd));
  ASSERT_TRUE(back.isOk()) << back.status().message();
  EXPECT_EQ(*back, odd);
  EXPECT_TRUE(mptp::motion::isBlockedEdit("blocked:1,2,3"));
  EXPECT_FALSE(mptp::motion::isBlockedEdit("a1"));
}

TEST(BlockedEdit, MalformedEditsAreInputErrorsSayingWhatAndWhy) {
  struct Case {
    std::string edit, expect;  // `expect`: part of the message
  };
  for (const Case& c : {Case{"blocked:1,2", "2 comma-separated fields"},
                        Case{"blocked:", "1 comma-separated field after"},
                        Case{"blocked:1,2,3,4", "4 comma-separated fields"},
                        Case{"blocked:x,2,0.3", "field 1 (X) 'x' is not a finite number"},
                        Case{"blocked:1,2y,0.3", "field 2 (Y) '2y'"},
                        Case{"blocked:1,2,", "field 3 (R) ''"},
                        Case{"blocked:1,2,nan", "field 3 (R) 'nan'"},
                        Case{"blocked:1,2,0", "must be > 0"},
                        Case{"blocked:1,2,-0.5", "must be > 0"},
                        Case{"block:1,2,3", "does not start with 'blocked:'"}}) {
    auto d = mptp::motion::parseBlockedEdit(c.edit);
    ASSERT_FALSE(d.isOk()) << c.edit;
    EXPECT_EQ(d.status().code(), StatusCode::kInputError) << c.edit;
    EXPECT_NE(d.status().message().find("'" + c.edit + "'"), std::string::npos) << d.status().message();
    EXPECT_NE(d.status().message().find(c.expect), std::string::npos) << d.status().message();
    EXPECT_NE(d.status().message().find("blocked:X,Y,R"), std::string::npos) << d.status().message();
  }
}

TEST(BlockedEdit, SplitAndJoinRoadmapEdits) {
  std::set<std::string> doors;
  std::set<BlockedDisc> blocked;
  using mptp::task::RoadmapEdit;
  const std::set<RoadmapEdit> edits{RoadmapEdit::openDoor("a1"), RoadmapEdit::blocked(disc(1.5, 5, 0.3))};
  ASSERT_TRUE(mptp::motion::splitRoadmapEdits(edits, &doors, &blocked).isOk());
  EXPECT_EQ(doors, std::set<std::string>{"a1"});
  EXPECT_EQ(blocked, std::set<BlockedDisc>{disc(1.5, 5, 0.3)});
  EXPECT_EQ(mptp::motion::joinRoadmapEdits(doors, blocked), edits);
  for (const RoadmapEdit& bad : {RoadmapEdit::blocked(disc(1.5, 5, 0.0)), RoadmapEdit::blocked(disc(NAN, 5, 0.3)),
                                 RoadmapEdit::openDoor("")}) {
    const mptp::Status s = mptp::motion::splitRoadmapEdits({RoadmapEdit::openDoor("a1"), bad}, &doors, &blocked);
    EXPECT_EQ(s.code(), StatusCode::kInputError) << bad.toString();
  }
}

TEST(BlockedEdit, ContextEqualityAndHashSeeTheDiscs) {
  MotionContext a;
  a.node = 2;
  a.belief.cov = Eigen::Matrix3d::Identity() * 0.05;
  MotionContext b = a;
  b.blocked.insert(disc(1, 2, 0.3));
  EXPECT_NE(a, b);
  EXPECT_NE(a.hash(), b.hash());
  MotionContext c = a;
  c.blocked.insert(disc(1, 2, std::nextafter(0.3, 1.0)));
  EXPECT_NE(b, c);
  EXPECT_NE(b.hash(), c.hash());
  MotionContext d = a;
  d.blocked.insert(disc(1, 2, 0.3));
  EXPECT_EQ(b, d);
  EXPECT_EQ(b.hash(), d.hash());
}

// --- BeliefPrm around blocked discs -----------------------------------------

class CorridorBlocked : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto prm = BeliefPrm::create(kRoot + "/config/worlds/corridor.yaml", kRoot + "/config/belief.yaml",
                                 kRoot + "/config/belief_prm.yaml", {{"density", "1.5"}});
    ASSERT_TRUE(prm.isOk()) << prm.status().message();
    prm_ = std::move(prm).value().release();
  }
  static void TearDownTestSuite() {
    delete prm_;
    prm_ = nullptr;
  }
  static BeliefPrm* prm_;

  static MotionAnswer ask(const MotionContext& ctx, const std::string& target, CostMode mode,
                          ActionKind kind = ActionKind::kGotoRegion,
                          SearchAlgorithm search = SearchAlgorithm::kBestFirst) {
    MotionQuery q;
    q.kind = kind;
    q.target = target;
    q.mode = mode;
    q.search = search;
    auto a = prm_->query(ctx, q);
    EXPECT_TRUE(a.isOk()) << a.status().message();
    return a.isOk() ? std::move(a).value() : MotionAnswer{};
  }
  /// The disc's radius as the roadmap keeps it clear: + robot radius + clearance margin.
  static double keptClear(const BlockedDisc& d) {
    return d.radius + prm_->world().robot().radius + prm_->roadmap().options().clearance_margin;
  }
  static bool usesDoorEdge(const MotionAnswer& a, const std::string& door) {
    const int f = prm_->roadmap().doorFrontNode(door, -1), t = prm_->roadmap().doorFrontNode(door, +1);
    for (size_t i = 1; i < a.path.size(); ++i) {
      const int u = a.path[i - 1].node, v = a.path[i].node;
      if ((u == f && v == t) || (u == t && v == f)) return true;
    }
    return false;
  }
  /// Every move of the path keeps the kept-clear radius, but a first stretch
  /// that starts inside the disc, which must lead away from its centre.
  static void expectKeepsClear(const MotionAnswer& a, const BlockedDisc& d) {
    const Eigen::Vector2d c(d.x, d.y);
    const double r = keptClear(d);
    size_t i = 1;
    for (; i < a.path.size(); ++i) {  // leaving: the distance to the centre grows
      const Eigen::Vector2d p = a.path[i - 1].pose.head<2>(), q = a.path[i].pose.head<2>();
      if ((p - c).norm() >= r) break;
      EXPECT_GE((q - c).norm(), (p - c).norm()) << "move " << i << " heads into the blocked disc";
      EXPECT_GE((q - p).dot(p - c), 0.0) << "move " << i << " heads into the blocked disc";
    }
    for (; i < a.path.size(); ++i)
      EXPECT_GE(segmentDistance(a.path[i - 1].pose.head<2>(), a.path[i].pose.head<2>(), c), r)
          << "move " << i << " (nodes " << a.path[i - 1].node << " -> " << a.path[i].node << ") passes within "
          << r << " m of (" << d.x << ", " << d.y << ")";
  }
};
BeliefPrm* CorridorBlocked::prm_ = nullptr;

TEST_F(CorridorBlocked, ABlockInTheOpenDoorSendsTheRobotRound) {
  // a1 open: the short way r1 -> r2 is through it. A robot parked in it
  // (the door's centre) leaves the way round through d1, the corridor, d2.
  MotionContext open = prm_->initialContext();
  open.open_doors.insert("a1");
  const mptp::world::Door* a1 = prm_->world().findDoor("a1");
  ASSERT_NE(a1, nullptr);
  MotionContext blocked = open;
  const BlockedDisc parked = disc(a1->center.x(), a1->center.y(), 0.3);
  blocked.blocked.insert(parked);
  for (CostMode mode : {CostMode::kPetlon, CostMode::kMptp}) {
    for (SearchAlgorithm search : {SearchAlgorithm::kBestFirst, SearchAlgorithm::kGreedy}) {
      SCOPED_TRACE(std::string(mptp::motion::costModeName(mode)) + (search == SearchAlgorithm::kGreedy ? " greedy" : ""));
      const MotionAnswer direct = ask(open, "r2", mode, ActionKind::kGotoRegion, search);
      ASSERT_TRUE(direct.found) << direct.reason;
      ASSERT_TRUE(usesDoorEdge(direct, "a1")) << "premise: the short way is through a1";
      const MotionAnswer round = ask(blocked, "r2", mode, ActionKind::kGotoRegion, search);
      ASSERT_TRUE(round.found) << round.reason;
      EXPECT_TRUE(round.feasible) << round.reason;
      EXPECT_FALSE(usesDoorEdge(round, "a1"));
      EXPECT_TRUE(round.doors_traversed.empty());
      EXPECT_GT(round.path_length, direct.path_length);
      EXPECT_NE(round.noise_seed, direct.noise_seed) << "the discs are part of the observation seed";
      bool corridor = false;
      for (const auto& n : round.path) corridor |= prm_->roadmap().node(n.node).region == "corridor";
      EXPECT_TRUE(corridor);
      expectKeepsClear(round, parked);
      // The block persists: the successor keeps it (and the unused door stays open).
      EXPECT_EQ(round.successor.blocked, blocked.blocked);
      EXPECT_EQ(round.successor.open_doors, std::set<std::string>{"a1"});
    }
  }
}

TEST_F(CorridorBlocked, GotoDoorToABlockedDoorIsInfeasibleWithAReason) {
  const mptp::world::Door* a1 = prm_->world().findDoor("a1");
  ASSERT_NE(a1, nullptr);
  MotionContext ctx = prm_->initialContext();
  ctx.blocked.insert(disc(a1->center.x(), a1->center.y(), 0.3));
  const MotionAnswer a = ask(ctx, "a1", CostMode::kMptp, ActionKind::kGotoDoor);
  EXPECT_FALSE(a.feasible);
  EXPECT_FALSE(a.found);
  EXPECT_NE(a.reason.find("blocked"), std::string::npos) << a.reason;
  EXPECT_TRUE(a.successor.open_doors.empty()) << "a blocked door is not opened";
  EXPECT_EQ(a.successor.blocked, ctx.blocked);
}

TEST_F(CorridorBlocked, NoRouteLeftIsInfeasibleWithAReason) {
  // r1's only exits are a1 (open here) and d1: block both.
  MotionContext ctx = prm_->initialContext();
  ctx.open_doors.insert("a1");
  for (const std::string door : {"a1", "d1"}) {
    const mptp::world::Door* d = prm_->world().findDoor(door);
    ASSERT_NE(d, nullptr);
    ctx.blocked.insert(disc(d->center.x(), d->center.y(), 0.3));
  }
  for (CostMode mode : {CostMode::kPetlon, CostMode::kMptp}) {
    const MotionAnswer a = ask(ctx, "r2", mode);
    EXPECT_FALSE(a.found) << mptp::motion::costModeName(mode);
    EXPECT_FALSE(a.feasible);
    EXPECT_FALSE(a.reason.empty());
    EXPECT_EQ(a.successor, ctx) << "no move: the successor is the start";
  }
}

TEST_F(CorridorBlocked, FromInsideADiscThePathLeavesItAndKeepsClear) {
  // The robot stands at a1's front node in r1, next to a robot parked in the
  // door: the start is inside the kept-clear radius; the path to r2 must lead
  // away and round.
  const int front = prm_->roadmap().doorFrontNode("a1", -1);
  ASSERT_GE(front, 0);
  MotionContext ctx = prm_->initialContext();
  ctx.node = front;
  ctx.belief.mean = prm_->roadmap().node(front).pose;
  ctx.open_doors.insert("a1");
  const mptp::world::Door* a1 = prm_->world().findDoor("a1");
  const BlockedDisc parked = disc(a1->center.x(), a1->center.y(), 0.3);
  ctx.blocked.insert(parked);
  ASSERT_LT((prm_->roadmap().node(front).pose.head<2>() - a1->center).norm(), keptClear(parked))
      << "premise: the start is inside the disc";
  for (CostMode mode : {CostMode::kPetlon, CostMode::kMptp}) {
    const MotionAnswer a = ask(ctx, "r2", mode);
    ASSERT_TRUE(a.found) << a.reason;
    EXPECT_FALSE(usesDoorEdge(a, "a1"));
    expectKeepsClear(a, parked);
  }
}

TEST_F(CorridorBlocked, ADiscOffTheWayChangesNothingButTheSeed) {
  MotionContext ctx = prm_->initialContext();
  MotionContext far = ctx;
  far.blocked.insert(disc(10.5, 22.5, 0.3));  // in r10, far from r1 -> r2
  const MotionAnswer a = ask(ctx, "r2", CostMode::kPetlon);
  const MotionAnswer b = ask(far, "r2", CostMode::kPetlon);
  ASSERT_TRUE(a.found && b.found);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path[i].node, b.path[i].node);
  EXPECT_FALSE(b.memo_hit) << "a context with a disc is not served the answer without it";
}

TEST_F(CorridorBlocked, InvalidDiscInAContextIsAnInputError) {
  MotionContext ctx = prm_->initialContext();
  ctx.blocked.insert(disc(1, 2, -0.1));
  EXPECT_EQ(prm_->gotoRegion(ctx, "r2").status().code(), StatusCode::kInputError);
}

TEST(BlockedAttachment, EditsTravelThroughTheGeometricContext) {
  auto made = mptp::task::makeAttachment("belief_prm", kRoot + "/config/belief_prm.yaml",
                                         {"world_file=config/worlds/corridor.yaml", "density=1.5"});
  ASSERT_TRUE(made.isOk()) << made.status().message();
  auto& att = **made;
  mptp::task::GeometricContext ctx = att.initialContext();
  mptp::task::AttachmentQuery to_door;
  to_door.action = "goto_door";
  to_door.args = {"r1", "a1"};
  to_door.triggers.push_back({"expanded", {"r1", "a1"}, 1.0});
  // Malformed: an input error that names the edit.
  mptp::task::GeometricContext bad = ctx;
  bad.roadmap_edits.insert(mptp::task::RoadmapEdit::blocked(disc(1.5, 5, -0.3)));
  auto e = att.evaluate(to_door, bad);
  ASSERT_FALSE(e.isOk());
  EXPECT_EQ(e.status().code(), StatusCode::kInputError);
  EXPECT_NE(e.status().message().find("blocked:1.5,5,-0.3"), std::string::npos) << e.status().message();
  // A robot parked in a1: goto_door a1 is infeasible; goto_room r1 r2 goes
  // round, and its successor keeps the edit.
  ctx.roadmap_edits.insert(mptp::task::RoadmapEdit::blocked(disc(1.5, 5, 0.3)));
  auto door = att.evaluate(to_door, ctx);
  ASSERT_TRUE(door.isOk()) << door.status().message();
  EXPECT_FALSE(door->feasible);
  EXPECT_NE(door->reason.find("blocked"), std::string::npos) << door->reason;
  mptp::task::AttachmentQuery room;
  room.action = "goto_room";
  room.args = {"r1", "r2"};
  room.triggers.push_back({"triggered", {"r1", "r2"}, 1.0});
  auto r = att.evaluate(room, ctx);
  ASSERT_TRUE(r.isOk()) << r.status().message();
  EXPECT_TRUE(r->feasible) << r->reason;
  EXPECT_EQ(r->successor.roadmap_edits, std::set<mptp::task::RoadmapEdit>{mptp::task::RoadmapEdit::blocked(disc(1.5, 5, 0.3))});
  for (const auto& w : r->motion_plan) EXPECT_GT(std::hypot(w.x - 1.5, w.y - 5.0), 0.3 + 0.18);
}

TEST_F(CorridorBlocked, StandingAtABlockedDoorItCannotBeOpened) {
  // At a1's front node next to the robot parked in a1: goto_door a1 has its
  // goal (the very node the robot is at) in the blocked area: infeasible.
  const int front = prm_->roadmap().doorFrontNode("a1", -1);
  MotionContext ctx = prm_->initialContext();
  ctx.node = front;
  ctx.belief.mean = prm_->roadmap().node(front).pose;
  const mptp::world::Door* a1 = prm_->world().findDoor("a1");
  ctx.blocked.insert(disc(a1->center.x(), a1->center.y(), 0.3));
  const MotionAnswer a = ask(ctx, "a1", CostMode::kMptp, ActionKind::kGotoDoor);
  EXPECT_FALSE(a.feasible);
  EXPECT_NE(a.reason.find("blocked"), std::string::npos) << a.reason;
  EXPECT_TRUE(a.successor.open_doors.empty());
}

TEST_F(CorridorBlocked, ADoorWhoseWayThroughIsBlockedIsNotOpened) {
  // A small obstacle in a1: both front nodes keep clear of it, but the edge
  // through the door does not; opening the door would be of no use.
  const mptp::world::Door* a1 = prm_->world().findDoor("a1");
  ASSERT_NE(a1, nullptr);
  MotionContext ctx = prm_->initialContext();
  const BlockedDisc small = disc(a1->center.x(), a1->center.y(), 0.05);
  ctx.blocked.insert(small);
  for (int side : {-1, +1})
    ASSERT_GT((prm_->roadmap().node(prm_->roadmap().doorFrontNode("a1", side)).pose.head<2>() - a1->center).norm(),
              keptClear(small))
        << "premise: the front nodes are clear of the disc";
  const MotionAnswer a = ask(ctx, "a1", CostMode::kMptp, ActionKind::kGotoDoor);
  EXPECT_FALSE(a.feasible);
  EXPECT_NE(a.reason.find("way through the door is blocked"), std::string::npos) << a.reason;
  EXPECT_TRUE(a.successor.open_doors.empty());
  // Without the disc the same query opens the door.
  const MotionAnswer open = ask(prm_->initialContext(), "a1", CostMode::kMptp, ActionKind::kGotoDoor);
  EXPECT_TRUE(open.feasible) << open.reason;
}
