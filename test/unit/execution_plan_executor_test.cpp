// The plan executor: a whole office mission in the Bullet simulator (closed
// loop on the true pose), failure detection and replan requests.
#include <gtest/gtest.h>

#include <algorithm>

#include "mptp/execution/plan_executor.h"
#include "mptp/motion/belief_prm.h"
#include "mptp/sim/bullet_world.h"

using namespace mptp;
using execution::ExecutionStep;
using execution::ExecutorTick;
using execution::PlanExecutor;

namespace {
const std::string kRoot = MPTP_SOURCE_DIR;

std::vector<Eigen::Vector3d> pathOf(const motion::MotionAnswer& a) {
  std::vector<Eigen::Vector3d> p;
  for (const auto& n : a.path) p.push_back(n.pose);
  return p;
}
}  // namespace

TEST(PlanExecutor, RunsAnOfficeMissionInTheSimulator) {
  auto prm = motion::BeliefPrm::create(kRoot + "/config/worlds/office.yaml", kRoot + "/config/belief.yaml",
                                       kRoot + "/config/belief_prm.yaml", {{"cost_mode", "petlon"}});
  ASSERT_TRUE(prm.isOk()) << prm.status().message();
  auto leg1 = (*prm)->gotoRegion((*prm)->initialContext(), "c3");
  ASSERT_TRUE(leg1.isOk() && leg1->found);
  auto leg2 = (*prm)->gotoRegion(leg1->successor, "l");
  ASSERT_TRUE(leg2.isOk() && leg2->found);
  std::vector<ExecutionStep> steps(3);
  steps[0] = {"goto_region", {"r", "s", "c3"}, 100, pathOf(*leg1), {}};
  steps[1] = {"collect_document", {"r", "c3"}, 20, {}, {}};
  steps[2] = {"goto_lift", {"r", "c3", "l"}, 100, pathOf(*leg2), {}};

  sim::SimOptions so;
  auto sim = sim::BulletWorld::create((*prm)->world(), so);
  ASSERT_TRUE(sim.isOk()) << sim.status().message();
  execution::PlanExecutorOptions eo;
  eo.eta = 0;  // steering on the true pose: no belief here
  PlanExecutor ex(eo);
  double t = 0;
  ASSERT_TRUE(ex.setPlan(steps, (*sim)->groundTruth(), t).isOk());
  ExecutorTick tick;
  const double dt = 0.05;
  for (int i = 0; i < 20000 && tick.status == ExecutorTick::Status::kRunning; ++i) {
    const bool contact = !(*sim)->takeContacts().empty();
    tick = ex.tick((*sim)->groundTruth(), 0.0, t, contact);
    (*sim)->setCommand({tick.v, tick.w});
    for (int k = 0; k < 5; ++k) (*sim)->step(dt / 5);
    t += dt;
  }
  EXPECT_EQ(tick.status, ExecutorTick::Status::kDone) << ex.lastFailure();
  EXPECT_EQ(ex.collisions(), 0);
  EXPECT_EQ(ex.stepsExecuted(), 3);
  const auto& facts = ex.achievedFacts();
  EXPECT_NE(std::find(facts.begin(), facts.end(), "(collected c3)"), facts.end());
  EXPECT_NE(std::find(facts.begin(), facts.end(), "(reached l)"), facts.end());
  EXPECT_EQ((*prm)->world().regionAt((*sim)->groundTruth().head<2>()), "l");
}

// max_replans bounds the replans in a row: a long mission recovers many
// times, and gives up only when replanning stops making progress.
TEST(PlanExecutor, ACompletedStepRenewsTheReplanBudget) {
  execution::PlanExecutorOptions eo;
  eo.max_replans = 1;
  eo.wait_scale = 1.0;
  PlanExecutor ex(eo);
  const ExecutionStep wait{"collect_document", {"r", "c1"}, 1.0, {}, {}};
  const ExecutionStep move{"goto_region", {"r", "c1", "c2"}, 100, {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(5, 0, 0)}, {}};
  ASSERT_TRUE(ex.setPlan({move}, Eigen::Vector3d(0, 0, 0), 0.0).isOk());
  EXPECT_EQ(ex.tick(Eigen::Vector3d(0, 0, 0), 0.1, 0.1, true).status, ExecutorTick::Status::kNeedReplan);
  ex.noteReplan("collision");
  // The new plan's first step completes: the budget is renewed.
  ASSERT_TRUE(ex.setPlan({wait, move}, Eigen::Vector3d(0, 0, 0), 1.0).isOk());
  EXPECT_EQ(ex.tick(Eigen::Vector3d(0, 0, 0), 0.1, 1.5, false).status, ExecutorTick::Status::kRunning);
  EXPECT_EQ(ex.tick(Eigen::Vector3d(0, 0, 0), 0.1, 2.1, false).status, ExecutorTick::Status::kRunning);
  EXPECT_EQ(ex.tick(Eigen::Vector3d(0, 0, 0), 0.1, 2.2, true).status, ExecutorTick::Status::kNeedReplan);
  ex.noteReplan("collision");
  EXPECT_EQ(ex.replans(), 2);
  // Without progress since: the next failure gives up.
  ASSERT_TRUE(ex.setPlan({move}, Eigen::Vector3d(0, 0, 0), 3.0).isOk());
  EXPECT_EQ(ex.tick(Eigen::Vector3d(0, 0, 0), 0.1, 3.1, true).status, ExecutorTick::Status::kFailed);
}

TEST(PlanExecutor, FailuresAskForAReplanAndAreRecorded) {
  std::vector<ExecutionStep> steps(1);
  steps[0] = {"goto_region", {"r", "s", "c1"}, 100, {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(5, 0, 0)}, {}};
  execution::PlanExecutorOptions eo;
  eo.eta = 1.0;
  eo.eta_grace = 1.0;
  eo.max_replans = 1;
  PlanExecutor ex(eo);
  ASSERT_TRUE(ex.setPlan(steps, Eigen::Vector3d(0, 0, 0), 0.0).isOk());
  // Trace above eta for longer than the grace period.
  EXPECT_EQ(ex.tick(Eigen::Vector3d(0, 0, 0), 2.0, 0.0, false).status, ExecutorTick::Status::kRunning);
  auto t = ex.tick(Eigen::Vector3d(0, 0, 0), 2.0, 1.5, false);
  EXPECT_EQ(t.status, ExecutorTick::Status::kNeedReplan);
  EXPECT_NE(t.event.find("trace"), std::string::npos) << t.event;
  EXPECT_EQ(t.v, 0.0);
  ex.noteReplan("from the current belief");
  ASSERT_TRUE(ex.setPlan(steps, Eigen::Vector3d(0, 0, 0), 2.0).isOk());
  // A collision after the last allowed replan: give up.
  t = ex.tick(Eigen::Vector3d(0, 0, 0), 0.1, 2.1, true);
  EXPECT_EQ(t.status, ExecutorTick::Status::kFailed);
  EXPECT_EQ(ex.collisions(), 1);
  // Nothing was dropped: every outcome is in the event log.
  const auto& ev = ex.events();
  auto has = [&](const std::string& s) {
    return std::any_of(ev.begin(), ev.end(), [&](const std::string& e) { return e.find(s) != std::string::npos; });
  };
  EXPECT_TRUE(has("uncertainty above eta"));
  EXPECT_TRUE(has("replanned"));
  EXPECT_TRUE(has("collision"));
  EXPECT_TRUE(has("giving up"));
}

TEST(PlanExecutor, MotionStepsNeedAPath) {
  PlanExecutor ex;
  std::vector<ExecutionStep> steps(1);
  steps[0] = {"goto_region", {"r", "s", "c1"}, 100, {}, {}};
  EXPECT_FALSE(ex.setPlan(steps, Eigen::Vector3d(0, 0, 0), 0.0).isOk());
}
