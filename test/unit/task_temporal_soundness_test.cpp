// Soundness of the planner's search space on domains where one agent's action
// must fit inside another's and a resource released at one action's end is
// used again later (test/data/pddl/gate, test/data/pddl/crane): the planner's
// optimum, with its heuristic and with blind search, against the brute force
// of brute_force.h on generated instances — for their cost metric, and for
// the makespan ((:metric minimize (total-time)), issue 14 item 4).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "brute_force.h"
#include "temporal_instances.h"
#include "mptp/pddl/grounding.h"
#include "mptp/pddl/parser.h"
#include "mptp/pddl/plan.h"
#include "mptp/task/plan_validator.h"
#include "mptp/task/temporal_planner.h"

using namespace mptp;
using mptp::instances::craneProblem;
using mptp::instances::gateProblem;
using mptp::instances::withMakespanMetric;

namespace {

const std::string kRoot = MPTP_SOURCE_DIR;
// The brute force's limit on prefixes per instance; an instance it cannot
// decide within it fails the test (it proves nothing).
constexpr long kMaxNodes = 20000000;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

struct Compared {
  bool brute_found = false;
  bool brute_complete = true;
  double brute = 0, planner = 0, blind = 0;
  bool planner_found = false, blind_found = false;
  task::PlanStatus status = task::PlanStatus::kUnsolvable;
  bool planner_valid = false;
  std::string detail;
};

// The planner's plan re-checked by the validator; its metric, or -1.
double validatedMetric(const pddl::Domain& d, const pddl::Problem& p, const task::PlanResult& r, double eps,
                       std::string* why) {
  auto plan = pddl::parsePlan(task::formatPlan(r, eps, false), "plan");
  if (!plan) {
    *why = plan.status().message();
    return -1;
  }
  auto report = task::validatePlan(d, p, *plan);
  if (!report || !report->valid) {
    *why = report ? report->toString() : report.status().message();
    return -1;
  }
  return report->metric;
}

Compared compare(const std::string& domain_text, const std::string& problem_text, int max_happenings,
                 int metric_limit, bruteforce::BruteObjective objective = bruteforce::BruteObjective::kMetric) {
  Compared c;
  auto domain = pddl::parseDomain(domain_text, "domain.pddl");
  EXPECT_TRUE(domain.isOk()) << domain.status().message();
  if (!domain) return c;
  auto problem = pddl::parseProblem(problem_text, "problem.pddl", *domain);
  EXPECT_TRUE(problem.isOk()) << problem.status().message() << "\n" << problem_text;
  if (!problem) return c;
  auto gt = pddl::ground(*domain, *problem);
  EXPECT_TRUE(gt.isOk()) << gt.status().message();
  if (!gt) return c;
  task::PlannerOptions opt;
  task::TemporalPlanner planner(*gt, nullptr, opt);
  const task::PlanResult r = planner.solve();
  c.planner_found = r.hasPlan();
  c.status = r.status;
  c.planner = r.cost;
  std::string why;
  if (r.hasPlan()) {
    const double m = validatedMetric(*domain, *problem, r, opt.epsilon, &why);
    c.planner_valid = m >= 0 && std::abs(m - r.cost) < 1e-6;
  }
  task::PlannerOptions blind = opt;
  blind.heuristic = task::HeuristicKind::kBlind;
  task::TemporalPlanner blind_planner(*gt, nullptr, blind);
  const task::PlanResult rb = blind_planner.solve();
  c.blind_found = rb.hasPlan();
  c.blind = rb.cost;
  // With a valid plan of cost C, the optimum is C exactly when no order costs
  // less than C (costs are whole numbers: below C - 0.5). Without one, the
  // brute force deepens on the cost up to `metric_limit`.
  bruteforce::BruteForce brute(*domain, *problem, *gt, objective, max_happenings, kMaxNodes);
  bruteforce::BruteForceResult b;
  if (c.planner_valid && objective == bruteforce::BruteObjective::kMakespan) {
    // Makespans are sums of whole durations and multiples of epsilon.
    b = brute.solveBelow(r.cost - 0.5 * opt.epsilon);
    c.brute_found = true;
    c.brute = b.found ? b.value : r.cost;
  } else if (c.planner_valid) {
    b = brute.solveBelow(r.cost - 0.5);
    c.brute_found = true;
    c.brute = b.found ? b.value : r.cost;
  } else {
    b = brute.solveIntegerMetric(metric_limit);
    c.brute_found = b.found;
    c.brute = b.value;
  }
  c.brute_complete = b.complete;
  c.detail = "brute force (" + std::to_string(b.nodes) + " prefixes, " + std::to_string(b.orders) + " orders):\n" + b.plan + "planner (" +
             task::planStatusName(r.status) + "):\n" + task::formatPlan(r, opt.epsilon, false) + why + "\n" +
             problem_text;
  return c;
}

void expectAgreement(const Compared& c, int* agreed) {
  ASSERT_TRUE(c.planner_found) << c.detail;
  ASSERT_TRUE(c.brute_complete) << "the brute force reached its node limit\n" << c.detail;
  ASSERT_TRUE(c.brute_found) << "the brute force found no plan within its limits\n" << c.detail;
  EXPECT_TRUE(c.planner_valid) << c.detail;
  EXPECT_EQ(c.status, task::PlanStatus::kOptimal) << c.detail;
  EXPECT_NEAR(c.planner, c.brute, 1e-6) << c.detail;
  ASSERT_TRUE(c.blind_found) << c.detail;
  EXPECT_NEAR(c.blind, c.brute, 1e-6) << c.detail;
  if (std::abs(c.planner - c.brute) < 1e-6 && std::abs(c.blind - c.brute) < 1e-6) ++*agreed;
}

}  // namespace

TEST(TemporalSoundness, GateNeedsTheSecondHold) {
  const Compared c = compare(readFile(kRoot + "/test/data/pddl/gate/domain.pddl"),
                             readFile(kRoot + "/test/data/pddl/gate/gate_2.pddl"), 40, 60);
  int agreed = 0;
  expectAgreement(c, &agreed);
  // Two holds of the button (1 each), two passes (3 each), two picks and two
  // drops (1 each): driving round (40) is dearer.
  EXPECT_NEAR(c.planner, 12.0, 1e-9) << c.detail;
}

TEST(TemporalSoundness, CraneLiftsTwiceWithTheLongCrane) {
  const Compared c = compare(readFile(kRoot + "/test/data/pddl/crane/domain.pddl"),
                             readFile(kRoot + "/test/data/pddl/crane/crane_2.pddl"), 40, 40);
  int agreed = 0;
  expectAgreement(c, &agreed);
  EXPECT_NEAR(c.planner, 11.0, 1e-9) << c.detail;  // move 5, two lifts 2 each, two welds 1 each
}

TEST(TemporalSoundness, GeneratedGateInstancesMatchTheBruteForce) {
  const std::string domain = readFile(kRoot + "/test/data/pddl/gate/domain.pddl");
  std::mt19937 rng(20261218);
  int agreed = 0;
  const int n = 16;
  for (int i = 0; i < n; ++i) {
    SCOPED_TRACE("gate instance " + std::to_string(i));
    expectAgreement(compare(domain, gateProblem(rng, i), 40, 80), &agreed);
  }
  EXPECT_EQ(agreed, n);
}

TEST(TemporalSoundness, GeneratedCraneInstancesMatchTheBruteForce) {
  const std::string domain = readFile(kRoot + "/test/data/pddl/crane/domain.pddl");
  std::mt19937 rng(1218);
  int agreed = 0;
  const int n = 24;
  for (int i = 0; i < n; ++i) {
    SCOPED_TRACE("crane instance " + std::to_string(i));
    expectAgreement(compare(domain, craneProblem(rng, i), 40, 60), &agreed);
  }
  EXPECT_EQ(agreed, n);
}


TEST(TemporalSoundness, MakespanOptimaMatchTheBruteForce) {
  int agreed = 0, n = 0;
  {
    const std::string domain = readFile(kRoot + "/test/data/pddl/gate/domain.pddl");
    const Compared c = compare(domain, withMakespanMetric(readFile(kRoot + "/test/data/pddl/gate/gate_2.pddl")), 24, 0,
                               bruteforce::BruteObjective::kMakespan);
    ++n;
    SCOPED_TRACE("gate_2, makespan");
    expectAgreement(c, &agreed);
  }
  const std::string gate = readFile(kRoot + "/test/data/pddl/gate/domain.pddl");
  std::mt19937 rng(20261219);
  for (int i = 0; i < 10; ++i) {
    SCOPED_TRACE("gate instance " + std::to_string(i) + ", makespan");
    ++n;
    expectAgreement(compare(gate, withMakespanMetric(gateProblem(rng, i)), 24, 0, bruteforce::BruteObjective::kMakespan),
                    &agreed);
  }
  // Crane instances with one beam, and orders of at most 14 happenings: the
  // cranes can move in parallel, and the orders of independent happenings
  // within a makespan bound multiply beyond the brute force's node limit
  // otherwise. The brute force's optima are then those over plans of up to 7
  // actions, and the planner's (over all plans) must equal them.
  const std::string crane = readFile(kRoot + "/test/data/pddl/crane/domain.pddl");
  std::mt19937 rng2(1219);
  for (int i = 0, made = 0; made < 10; ++i) {
    const std::string p = craneProblem(rng2, i);
    if (p.find(" b1 ") != std::string::npos || p.find(" b1)") != std::string::npos) continue;
    ++made;
    SCOPED_TRACE("crane instance " + std::to_string(i) + ", makespan");
    ++n;
    expectAgreement(compare(crane, withMakespanMetric(p), 14, 0, bruteforce::BruteObjective::kMakespan), &agreed);
  }
  EXPECT_EQ(agreed, n);
}
