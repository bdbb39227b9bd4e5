// Parallel motion evaluation (PlannerOptions::threads, issue 14 item 6): the
// thread pool runs every iteration once; BeliefPrm answers concurrent queries
// exactly as sequential ones; and the planner returns the same plan, the same
// search statistics and the same status for any number of threads, in A*
// with deferred calls (batches made ahead from the open list), with batched
// calls, and in anytime mode (greedy batches). Each run uses a fresh facade,
// so that the module's memo cannot hide a concurrent computation.
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "mptp/common/thread_pool.h"
#include "mptp/motion/belief_prm.h"
#include "mptp/motion/belief_prm_attachment.h"
#include "mptp/task/attachment_config.h"
#include "mptp/task/plan_request.h"

using namespace mptp;

namespace {
const std::string kRoot = MPTP_SOURCE_DIR;

std::unique_ptr<task::PlanningFacade> facade(const std::string& domain, const std::string& cost_mode) {
  task::PlanningSetup setup;
  setup.domain_file = kRoot + "/pddl/" + domain + "/domain.pddl";
  setup.attachment = {"belief_prm", kRoot + "/config/belief_prm.yaml",
                      {"world_file=" + kRoot + "/config/worlds/" + domain + ".yaml", "cost_mode=" + cost_mode}};
  auto f = task::PlanningFacade::create(setup);
  EXPECT_TRUE(f.isOk()) << f.status().message();
  return std::move(f).value();
}

task::PlanResult planWith(const std::string& domain, const std::string& problem, const std::string& cost_mode,
                          int threads, bool anytime, bool defer) {
  auto f = facade(domain, cost_mode);
  task::PlanRequest req;
  req.problem_path = kRoot + "/pddl/" + domain + "/problems/" + problem;
  req.search.threads = threads;
  req.search.defer_attachment_calls = defer;
  if (anytime) req.search.mode = task::SearchMode::kAnytime;
  return f->plan(req);
}

void expectSamePlan(const task::PlanResult& a, const task::PlanResult& b, const std::string& what) {
  EXPECT_EQ(a.status, b.status) << what;
  EXPECT_EQ(a.message, b.message) << what;
  EXPECT_EQ(a.cost, b.cost) << what;
  ASSERT_EQ(a.steps.size(), b.steps.size()) << what;
  for (size_t i = 0; i < a.steps.size(); ++i) {
    const auto& x = a.steps[i];
    const auto& y = b.steps[i];
    EXPECT_EQ(x.actionString(), y.actionString()) << what << " step " << i;
    EXPECT_EQ(x.start, y.start) << what << " step " << i;
    EXPECT_EQ(x.cost, y.cost) << what << " step " << i;
    ASSERT_EQ(x.motion_plan.size(), y.motion_plan.size()) << what << " step " << i;
    for (size_t k = 0; k < x.motion_plan.size(); ++k) {
      EXPECT_EQ(x.motion_plan[k].x, y.motion_plan[k].x) << what << " step " << i;
      EXPECT_EQ(x.motion_plan[k].covariance, y.motion_plan[k].covariance) << what << " step " << i;
    }
  }
  // The same search: every state is expanded in the same order.
  EXPECT_EQ(a.stats.expanded, b.stats.expanded) << what;
  EXPECT_EQ(a.stats.generated, b.stats.generated) << what;
  EXPECT_EQ(a.stats.duplicates, b.stats.duplicates) << what;
  EXPECT_EQ(a.stats.dominated, b.stats.dominated) << what;
}
}  // namespace

TEST(ThreadPool, RunsEveryIterationOnceAndReturnsWhenAllAreDone) {
  for (int threads : {1, 2, 4}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (size_t n : {0u, 1u, 3u, 100u}) {
      std::vector<std::atomic<int>> hits(n);
      for (auto& h : hits) h = 0;
      pool.run(n, [&](size_t i) { ++hits[i]; });
      for (size_t i = 0; i < n; ++i) EXPECT_EQ(hits[i].load(), 1) << threads << " threads, n " << n << ", i " << i;
    }
  }
  ThreadPool cores(0);
  EXPECT_EQ(cores.size(), ThreadPool::cores());
}

TEST(ThreadPool, UsesSeveralThreadsWhenTasksWait) {
  // Two iterations that each wait for the other can only finish on two threads.
  ThreadPool pool(2);
  std::atomic<int> arrived{0};
  pool.run(2, [&](size_t) {
    ++arrived;
    while (arrived.load() < 2) std::this_thread::yield();
  });
  EXPECT_EQ(arrived.load(), 2);
}

TEST(ParallelEvaluation, BeliefPrmAnswersConcurrentQueriesAsSequentialOnes) {
  // The corridor: automatic doors, so door-dependent visibility and the
  // cost-to-go tables of extra edges are built under concurrent queries.
  for (bool memoise : {true, false}) {
    auto make = [&] {
      auto prm = motion::BeliefPrm::create(kRoot + "/config/worlds/corridor.yaml", kRoot + "/config/belief.yaml",
                                           kRoot + "/config/belief_prm.yaml",
                                           {{"memoise", memoise ? "true" : "false"}});
      EXPECT_TRUE(prm.isOk()) << prm.status().message();
      return std::move(prm).value();
    };
    auto seq = make();
    auto par = make();
    std::vector<motion::MotionContext> starts{seq->initialContext()};
    motion::MotionContext opened = seq->initialContext();
    for (const auto& d : seq->world().doors())
      if (d.opening == world::Door::Opening::kAutomatic) opened.open_doors.insert(d.name);
    starts.push_back(opened);
    std::vector<std::pair<motion::MotionContext, motion::MotionQuery>> queries;
    for (const auto& ctx : starts)
      for (const auto& r : seq->world().regions())
        for (auto mode : {motion::CostMode::kMptp, motion::CostMode::kPetlon}) {
          motion::MotionQuery q;
          q.target = r.name;
          q.mode = mode;
          queries.push_back({ctx, q});
          queries.push_back({ctx, q});  // asked twice: a memo hit or a second computation
        }
    ASSERT_GE(queries.size(), 8u);
    std::vector<Result<motion::MotionAnswer>> expected;
    for (const auto& [ctx, q] : queries) expected.push_back(seq->query(ctx, q));
    std::vector<std::unique_ptr<Result<motion::MotionAnswer>>> got(queries.size());
    ThreadPool pool(4);
    pool.run(queries.size(), [&](size_t i) {
      got[i] = std::make_unique<Result<motion::MotionAnswer>>(par->query(queries[i].first, queries[i].second));
    });
    for (size_t i = 0; i < queries.size(); ++i) {
      ASSERT_EQ(expected[i].isOk(), got[i]->isOk()) << i;
      if (!expected[i].isOk()) continue;
      const auto& e = expected[i].value();
      const auto& g = got[i]->value();
      EXPECT_EQ(e.found, g.found) << i;
      EXPECT_EQ(e.feasible, g.feasible) << i;
      EXPECT_EQ(e.cost, g.cost) << i << " " << e.query.target;
      EXPECT_EQ(e.goal_trace, g.goal_trace) << i;
      ASSERT_EQ(e.path.size(), g.path.size()) << i;
      for (size_t k = 0; k < e.path.size(); ++k) {
        EXPECT_EQ(e.path[k].node, g.path[k].node) << i;
        EXPECT_TRUE(e.path[k].belief.cov == g.path[k].belief.cov) << i;
      }
      EXPECT_EQ(e.successor.open_doors, g.successor.open_doors) << i;
    }
    EXPECT_EQ(par->queries(), static_cast<long>(queries.size()));
  }
}

TEST(ParallelEvaluation, OfficePlansAreTheSameForAnyNumberOfThreads) {
  for (bool defer : {true, false}) {
    const task::PlanResult one = planWith("office", "office_c4.pddl", "mptp", 1, false, defer);
    ASSERT_EQ(one.status, task::PlanStatus::kOptimal) << one.message;
    EXPECT_EQ(one.stats.attachment_calls_ahead, 0);
    for (int threads : {2, 4}) {
      const task::PlanResult many = planWith("office", "office_c4.pddl", "mptp", threads, false, defer);
      expectSamePlan(one, many, std::to_string(threads) + " threads, defer " + std::to_string(defer));
      if (defer) {
        // Calls were made ahead, and no successor was evaluated twice.
        EXPECT_GT(many.stats.attachment_calls_ahead, 0) << threads;
        EXPECT_GE(many.stats.attachment_calls, one.stats.attachment_calls) << threads;
      } else {
        EXPECT_EQ(many.stats.attachment_calls, one.stats.attachment_calls) << threads;
      }
    }
  }
}

TEST(ParallelEvaluation, CorridorPlansWithDoorsAreTheSameForAnyNumberOfThreads) {
  const task::PlanResult one = planWith("corridor", "corridor_r2_r3.pddl", "mptp", 1, false, true);
  ASSERT_TRUE(one.status == task::PlanStatus::kOptimal || one.status == task::PlanStatus::kBestFound) << one.message;
  ASSERT_FALSE(one.steps.empty());
  expectSamePlan(one, planWith("corridor", "corridor_r2_r3.pddl", "mptp", 3, false, true), "3 threads");
}

TEST(ParallelEvaluation, AnytimePlansAreTheSameForAnyNumberOfThreads) {
  // Willow k = 2: the greedy phase (batched calls), then weighted A* and the
  // admissible bound (deferred calls).
  const task::PlanResult one = planWith("willow", "willow_k2.pddl", "mptp", 1, true, true);
  ASSERT_EQ(one.status, task::PlanStatus::kOptimal) << one.message;
  const task::PlanResult two = planWith("willow", "willow_k2.pddl", "mptp", 2, true, true);
  expectSamePlan(one, two, "anytime, 2 threads");
  ASSERT_EQ(one.improvements.size(), two.improvements.size());
  for (size_t i = 0; i < one.improvements.size(); ++i) EXPECT_EQ(one.improvements[i].second, two.improvements[i].second);
}
