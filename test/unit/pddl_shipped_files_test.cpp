// Loads, grounds and round-trips every shipped pddl/<domain>/domain.pddl and
// problems/*.pddl (cartographer's configuration_files_test style), checks
// that the generated problems and tables are up to date with the worlds,
// and replays shipped plans through the generated `table` costs.
#include <gtest/gtest.h>

#include <dirent.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mptp/pddl/grounding.h"
#include "mptp/pddl/parser.h"
#include "mptp/pddl/plan.h"
#include "mptp/pddl/printer.h"
#include "mptp/task/plan_validator.h"
#include "mptp/task/problem_generator.h"
#include "mptp/task/table_attachment.h"

namespace mptp {
namespace {

const std::string kRoot = MPTP_SOURCE_DIR;

std::vector<std::string> list(const std::string& dir, const std::string& suffix) {
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n[0] != '.' && n.size() >= suffix.size() && n.substr(n.size() - suffix.size()) == suffix) out.push_back(n);
    }
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

pddl::GroundingOptions tableOptions() {
  task::TableAttachment t;
  pddl::GroundingOptions o;
  o.indirect_functions = t.indirectFunctions();
  o.trigger_functions = t.triggerFunctions();
  return o;
}

TEST(ShippedPddl, EveryDomainAndProblemParsesGroundsAndRoundTrips) {
  const std::vector<std::string> domains{"office", "corridor", "willow"};
  std::size_t problems = 0;
  for (const auto& name : domains) {
    SCOPED_TRACE(name);
    const std::string dir = kRoot + "/pddl/" + name;
    auto d = pddl::loadDomain(dir + "/domain.pddl");
    ASSERT_TRUE(d.isOk()) << d.status().toString();
    auto d2 = pddl::parseDomain(pddl::printDomain(*d), "printed");
    ASSERT_TRUE(d2.isOk()) << d2.status().toString();
    EXPECT_TRUE(*d == *d2);
    task::TableAttachment table;
    ASSERT_TRUE(table.configureFromFile(dir + "/tables/" + name + ".yaml").isOk());
    const auto files = list(dir + "/problems", ".pddl");
    EXPECT_FALSE(files.empty());
    for (const auto& f : files) {
      SCOPED_TRACE(f);
      ++problems;
      auto p = pddl::loadProblem(dir + "/problems/" + f, *d);
      ASSERT_TRUE(p.isOk()) << p.status().toString();
      auto p2 = pddl::parseProblem(pddl::printProblem(*p), "printed", *d);
      ASSERT_TRUE(p2.isOk()) << p2.status().toString();
      EXPECT_TRUE(*p == *p2);
      auto t = pddl::ground(*d, *p, tableOptions());
      ASSERT_TRUE(t.isOk()) << t.status().toString();
      EXPECT_TRUE(t->goal_relaxed_reachable);
      EXPECT_GT(t->actions.size(), 0u);
      EXPECT_TRUE(t->metric.present);
      // Every trigger atom any ground action can set has a table entry, so a
      // replay never stops at a missing pair.
      for (const auto& a : t->actions) {
        if (!a.uses_attachment) continue;
        EXPECT_FALSE(a.trigger_vars.empty()) << a.toString();
        task::AttachmentQuery q;
        q.action = a.name;
        q.args = a.args;
        for (int v : a.trigger_vars) {
          const auto& var = t->variables[static_cast<std::size_t>(v)];
          q.triggers.push_back({var.function, var.args, 1.0});
        }
        auto ans = table.evaluate(q, task::GeometricContext{});
        EXPECT_TRUE(ans.isOk()) << a.toString() << ": " << ans.status().toString();
      }
    }
  }
  // office: 5 (c3-c4-c6-c9, c = 2, 4, 6, 9), corridor: 1 + 9, willow: 3.
  EXPECT_EQ(problems, 18u);
}

TEST(ShippedPddl, GeneratedFilesAreUpToDateWithTheWorlds) {
  auto files = task::generateProblemFiles(kRoot);
  ASSERT_TRUE(files.isOk()) << files.status().toString();
  EXPECT_EQ(files->size(), 21u);  // 18 problems + 3 tables
  for (const auto& f : *files) {
    std::ifstream in(kRoot + "/" + f.path);
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_TRUE(in.good() || in.eof()) << f.path << " is missing";
    EXPECT_EQ(ss.str(), f.content) << f.path << " is stale: run mptp_make_problems";
  }
}

TEST(ShippedPddl, OfficePlanReplaysThroughTheGeneratedTable) {
  const std::string dir = kRoot + "/pddl/office";
  auto d = pddl::loadDomain(dir + "/domain.pddl");
  ASSERT_TRUE(d.isOk());
  auto p = pddl::loadProblem(dir + "/problems/office_c3_c4_c6_c9.pddl", *d);
  ASSERT_TRUE(p.isOk());
  task::TableAttachment table;
  ASSERT_TRUE(table.configureFromFile(dir + "/tables/office.yaml").isOk());
  auto plan = pddl::loadPlan(kRoot + "/test/data/pddl/office_c3_c4_c6_c9.plan");
  ASSERT_TRUE(plan.isOk()) << plan.status().toString();
  task::ValidatorOptions opt;
  opt.attachment = &table;
  auto r = task::validatePlan(*d, *p, *plan, opt);
  ASSERT_TRUE(r.isOk()) << r.status().toString();
  EXPECT_TRUE(r->valid) << r->reason;
  const double expected = *table.cost("s", "c6") + *table.cost("c6", "c9") + *table.cost("c9", "c4") +
                          *table.cost("c4", "c3") + *table.cost("c3", "l") + 4 * 4.0;
  EXPECT_NEAR(r->metric, expected, 1e-9);
  // Swap two steps (collect c4 before reaching c4): rejected.
  pddl::Plan swapped = *plan;
  std::swap(swapped.steps[4].action, swapped.steps[5].action);
  std::swap(swapped.steps[4].args, swapped.steps[5].args);
  std::swap(swapped.steps[4].duration, swapped.steps[5].duration);
  auto s = task::validatePlan(*d, *p, swapped, opt);
  ASSERT_TRUE(s.isOk());
  EXPECT_FALSE(s->valid);
  EXPECT_EQ(s->failed_step, 4);
}

TEST(ShippedPddl, CorridorPlanThroughAutomaticDoors) {
  const std::string dir = kRoot + "/pddl/corridor";
  auto d = pddl::loadDomain(dir + "/domain.pddl");
  ASSERT_TRUE(d.isOk());
  auto p = pddl::loadProblem(dir + "/problems/corridor_r2_r3.pddl", *d);
  ASSERT_TRUE(p.isOk());
  task::TableAttachment table;
  ASSERT_TRUE(table.configureFromFile(dir + "/tables/corridor.yaml").isOk());
  auto plan = pddl::loadPlan(kRoot + "/test/data/pddl/corridor_r2_r3.plan");
  ASSERT_TRUE(plan.isOk());
  task::ValidatorOptions opt;
  opt.attachment = &table;
  auto r = task::validatePlan(*d, *p, *plan, opt);
  ASSERT_TRUE(r.isOk()) << r.status().toString();
  EXPECT_TRUE(r->valid) << r->reason;
  const double expected = *table.cost("r1", "a1") + *table.cost("a1", "r2") + *table.cost("r2", "a2") +
                          *table.cost("a2", "r3");
  EXPECT_NEAR(r->metric, expected, 1e-9);
  // Crossing without opening the door first is rejected.
  pddl::Plan skip;
  skip.steps.push_back(plan->steps[1]);
  skip.steps[0].time = 0;
  auto s = task::validatePlan(*d, *p, skip, opt);
  ASSERT_TRUE(s.isOk());
  EXPECT_FALSE(s->valid);
  EXPECT_NE(s->reason.find("(door_open a1) does not hold"), std::string::npos) << s->reason;
}

}  // namespace
}  // namespace mptp

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
