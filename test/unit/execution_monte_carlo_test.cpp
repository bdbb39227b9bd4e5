// Monte Carlo execution machinery (issue 5 item 9): noise-free runs track the
// plan exactly and without collision, runs are reproducible per seed, the
// collision test sees walls, and plan JSON files are read back.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "mptp/belief/params.h"
#include "mptp/common/angles.h"
#include "mptp/execution/monte_carlo.h"
#include "mptp/motion/belief_prm.h"

namespace {

using namespace mptp;

std::string src(const std::string& rel) { return std::string(MPTP_SOURCE_DIR) + "/" + rel; }

class MonteCarloTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto prm = motion::BeliefPrm::create(src("config/worlds/office.yaml"), src("config/belief.yaml"),
                                         src("config/belief_prm.yaml"));
    ASSERT_TRUE(prm) << prm.status().toString();
    prm_ = std::move(prm).value().release();
    auto a = prm_->gotoRegion(prm_->initialContext(), "c3", motion::CostMode::kPetlon);
    ASSERT_TRUE(a) << a.status().toString();
    ASSERT_TRUE(a->found);
    scenario_ = new execution::ExecutionScenario();
    scenario_->name = "office_c3/petlon";
    scenario_->start = prm_->initialContext().belief;
    scenario_->legs.push_back(execution::legFromAnswer(*a, "goto_region"));
    // A straight drive at the notice board's tag (7.92, 12.5), facing it
    // from 4 m to 2 m: the camera must see it.
    landmark_route_ = new execution::ExecutionScenario();
    landmark_route_->name = "office/towards_notice_board";
    landmark_route_->start.mean = Eigen::Vector3d(4.0, 12.5, 0.0);
    landmark_route_->start.cov = Eigen::Vector3d(0.02, 0.02, 0.005).asDiagonal();
    execution::PlanLeg leg;
    leg.action = "goto_region";
    leg.waypoints = {Eigen::Vector3d(4.0, 12.5, 0.0), Eigen::Vector3d(6.0, 12.5, 0.0)};
    landmark_route_->legs.push_back(leg);
  }
  static void TearDownTestSuite() {
    delete scenario_;
    delete landmark_route_;
    delete prm_;
  }
  static motion::BeliefPrm* prm_;
  static execution::ExecutionScenario* scenario_;
  static execution::ExecutionScenario* landmark_route_;
};
motion::BeliefPrm* MonteCarloTest::prm_ = nullptr;
execution::ExecutionScenario* MonteCarloTest::scenario_ = nullptr;
execution::ExecutionScenario* MonteCarloTest::landmark_route_ = nullptr;

TEST_F(MonteCarloTest, NoiseFreeRunFollowsThePathWithTruthEqualToEstimate) {
  execution::MonteCarloOptions o;
  o.sample_start = o.motion_noise = o.observation_noise = false;
  o.trace_every = 1;
  execution::MonteCarlo mc(prm_->world(), prm_->params(), o);
  auto r = mc.run(*scenario_, 0);
  ASSERT_TRUE(r) << r.status().toString();
  EXPECT_FALSE(r->collided);
  EXPECT_TRUE(r->completed) << r->failure;
  ASSERT_GT(r->trace.size(), 10u);
  for (const auto& s : r->trace) {
    EXPECT_EQ(s.truth, s.estimate) << "t = " << s.t;
    EXPECT_FALSE(mc.collides(s.truth.head<2>(), scenario_->open_doors)) << "t = " << s.t;
  }
  EXPECT_EQ(r->final_position_error, 0.0);
  // Reached the final waypoint within the follower's goal tolerance.
  EXPECT_LE(r->final_goal_error, o.follower.goal_tolerance + 1e-6);
  // The true trace stays near the planned polyline (within 0.3 m).
  const auto& w = scenario_->legs[0].waypoints;
  for (const auto& s : r->trace) {
    double best = 1e9;
    for (size_t i = 1; i < w.size(); ++i) {
      const Eigen::Vector2d a = w[i - 1].head<2>(), b = w[i].head<2>(), p = s.truth.head<2>();
      const double len2 = (b - a).squaredNorm();
      const double t = len2 > 0 ? std::clamp((p - a).dot(b - a) / len2, 0.0, 1.0) : 0.0;
      best = std::min(best, (a + t * (b - a) - p).norm());
    }
    EXPECT_LT(best, 0.3) << "t = " << s.t;
  }
}

TEST_F(MonteCarloTest, NoiseFreeRunFacingATagObservesIt) {
  execution::MonteCarloOptions o;
  o.sample_start = o.motion_noise = o.observation_noise = false;
  execution::MonteCarlo mc(prm_->world(), prm_->params(), o);
  auto r = mc.run(*landmark_route_, 0);
  ASSERT_TRUE(r) << r.status().toString();
  EXPECT_TRUE(r->completed) << r->failure;
  EXPECT_GT(r->observations, 0);
  EXPECT_EQ(r->final_position_error, 0.0);
}

TEST_F(MonteCarloTest, RunsAreDeterministicPerSeed) {
  execution::MonteCarloOptions o;
  o.runs = 3;
  o.seed = 7;
  execution::MonteCarlo mc(prm_->world(), prm_->params(), o);
  auto a = mc.run(*scenario_, 1);
  auto b = mc.run(*scenario_, 1);
  auto c = mc.run(*scenario_, 2);
  ASSERT_TRUE(a && b && c);
  ASSERT_EQ(a->trace.size(), b->trace.size());
  for (size_t i = 0; i < a->trace.size(); ++i) {
    EXPECT_EQ(a->trace[i].truth, b->trace[i].truth);
    EXPECT_EQ(a->trace[i].estimate, b->trace[i].estimate);
  }
  EXPECT_EQ(a->collided, b->collided);
  EXPECT_EQ(a->seed, b->seed);
  EXPECT_NE(a->seed, c->seed);
  EXPECT_NE(a->trace.front().truth, c->trace.front().truth);  // different sampled start
  // With noise the truth departs from the estimate.
  EXPECT_GT(a->final_position_error, 0.0);
  auto s1 = mc.runAll(*scenario_);
  auto s2 = mc.runAll(*scenario_);
  ASSERT_TRUE(s1 && s2);
  EXPECT_EQ(s1->collisions, s2->collisions);
  EXPECT_EQ(s1->mean_final_position_error, s2->mean_final_position_error);
  EXPECT_EQ(s1->runs, 3);
}

// With a heading-rate bias in the model each run draws one b ~ N(0, sigma_b^2)
// that lasts the run: without W and without the camera the truth's heading
// falls behind the estimate's by exactly b t, so (error / t)^2 averages
// sigma_b^2 over the runs.
TEST_F(MonteCarloTest, AHeadingRateBiasIsDrawnPerRunAndLastsIt) {
  belief::BeliefParams params = prm_->params();
  params.motion = belief::MotionNoise{};
  params.motion.heading_bias_stddev = 0.004;
  execution::MonteCarloOptions o;
  o.sample_start = false;
  o.observation_noise = false;
  o.observation_period = 1e9;  // no camera
  o.trace_every = 1;
  execution::MonteCarlo mc(prm_->world(), params, o);
  const int kRuns = 400;
  double sum = 0.0;
  for (int i = 0; i < kRuns; ++i) {
    auto r = mc.run(*landmark_route_, i);
    ASSERT_TRUE(r) << r.status().toString();
    ASSERT_TRUE(r->completed) << r->failure;
    const auto& end = r->trace.back();
    const double rate = wrapAngle(end.truth(2) - end.estimate(2)) / end.t;
    sum += rate * rate;
  }
  const double var = sum / kRuns, expected = 0.004 * 0.004;
  // The mean of kRuns chi^2(1) draws: standard error sqrt(2 / kRuns) relative.
  EXPECT_NEAR(var / expected, 1.0, 4.0 * std::sqrt(2.0 / kRuns)) << var;
  // Without the bias the same runs are exact.
  params.motion.heading_bias_stddev = 0.0;
  execution::MonteCarlo exact(prm_->world(), params, o);
  auto r = exact.run(*landmark_route_, 0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->trace.back().truth, r->trace.back().estimate);
}

TEST_F(MonteCarloTest, PerIncrementNoiseIsAlsoReproducible) {
  execution::MonteCarloOptions o;
  o.correlation = execution::NoiseCorrelation::kPerIncrement;
  execution::MonteCarlo mc(prm_->world(), prm_->params(), o);
  auto a = mc.run(*scenario_, 0);
  auto b = mc.run(*scenario_, 0);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->final_truth, b->final_truth);
}

TEST_F(MonteCarloTest, CollisionTestSeesWallsAndTheMapBorder) {
  execution::MonteCarlo mc(prm_->world(), prm_->params(), execution::MonteCarloOptions{});
  EXPECT_FALSE(mc.collides(prm_->world().robot().start.head<2>(), {}));
  EXPECT_TRUE(mc.collides(Eigen::Vector2d(0.05, 12.5), {}));    // at the map's border wall
  EXPECT_TRUE(mc.collides(Eigen::Vector2d(-1.0, 12.5), {}));    // outside the map
}

TEST_F(MonteCarloTest, OptionsAreValidated) {
  execution::MonteCarloOptions o;
  o.dt = 0;
  execution::MonteCarlo mc(prm_->world(), prm_->params(), o);
  auto r = mc.run(*scenario_, 0);
  EXPECT_FALSE(r);
  EXPECT_EQ(r.status().code(), StatusCode::kInputError);
  EXPECT_EQ(*execution::parseNoiseCorrelation("per_edge"), execution::NoiseCorrelation::kPerEdge);
  EXPECT_FALSE(execution::parseNoiseCorrelation("sometimes"));
}

TEST(PlanJson, ReadsStepsWaypointsAndDoors) {
  const std::string path = ::testing::TempDir() + "/mc_plan.json";
  {
    std::ofstream o(path);
    o << "{\"status\": \"optimal\", \"cost\": 5.5, \"steps\": [\n"
         " {\"time\": 0, \"action\": \"goto_door\", \"arguments\": [\"r1\", \"a1\"], \"cost\": 2.5,\n"
         "  \"motion_plan\": [{\"x\": 1, \"y\": 2, \"theta\": 0.5, \"covariance\": [1,0,0,0,2,0,0,0,3]},\n"
         "                   {\"x\": 1.5, \"y\": 4, \"theta\": 0, \"covariance\": [1,0,0,0,1,0,0,0,1]}]},\n"
         " {\"time\": 40, \"action\": \"goto_room_via_door\", \"arguments\": [\"r1\", \"r2\", \"a1\"], \"cost\": 3,\n"
         "  \"motion_plan\": []}]}\n";
  }
  auto p = execution::loadPlanJson(path);
  ASSERT_TRUE(p) << p.status().toString();
  EXPECT_EQ(p->status, "optimal");
  EXPECT_DOUBLE_EQ(p->cost, 5.5);
  ASSERT_EQ(p->steps.size(), 2u);
  EXPECT_EQ(p->steps[0].target, "a1");
  EXPECT_EQ(p->steps[1].target, "r2");
  ASSERT_EQ(p->steps[0].waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(p->steps[0].covariances[0](1, 1), 2.0);
  auto world = world::World::load(src("config/worlds/corridor.yaml"));
  ASSERT_TRUE(world);
  const auto sc = execution::scenarioFromPlan(*p, *world, "t");
  EXPECT_EQ(sc.legs.size(), 1u);
  EXPECT_EQ(sc.open_doors.count("a1"), 1u);
  std::remove(path.c_str());
  EXPECT_EQ(execution::loadPlanJson(path).status().code(), StatusCode::kNotFound);
}

}  // namespace
