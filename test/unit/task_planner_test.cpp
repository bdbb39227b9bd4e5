// Tests of the POPF-style temporal planner. Every plan produced here is
// re-checked by the independent plan validator (task::validatePlan), which
// replays it through the same attachment.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "mptp/pddl/grounding.h"
#include "mptp/pddl/parser.h"
#include "mptp/pddl/plan.h"
#include "mptp/task/plan_validator.h"
#include "mptp/task/table_attachment.h"
#include "mptp/task/temporal_planner.h"
#include "mptp/task/transit_pruning.h"

using namespace mptp;
using task::PlannerOptions;
using task::PlanResult;
using task::PlanStatus;

namespace {

const std::string kRoot = MPTP_SOURCE_DIR;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

struct Solved {
  PlanResult result;
  bool validated = false;
  std::string validation;
  double validated_metric = 0;
};

/// Parses, grounds, plans, and validates the plan with the validator.
Solved solve(const std::string& domain_text, const std::string& problem_text, task::SemanticAttachment* att,
             PlannerOptions options = {}) {
  Solved out;
  auto domain = pddl::parseDomain(domain_text, "domain.pddl");
  EXPECT_TRUE(domain.isOk()) << domain.status().message();
  if (!domain) return out;
  auto problem = pddl::parseProblem(problem_text, "problem.pddl", *domain);
  EXPECT_TRUE(problem.isOk()) << problem.status().message();
  if (!problem) return out;
  pddl::GroundingOptions gopt;
  if (att != nullptr) {
    gopt.indirect_functions = att->indirectFunctions();
    gopt.trigger_functions = att->triggerFunctions();
    options.initial_context = att->initialContext();
  }
  auto gt = pddl::ground(*domain, *problem, gopt);
  EXPECT_TRUE(gt.isOk()) << gt.status().message();
  if (!gt) return out;
  task::TemporalPlanner planner(*gt, att, options);
  out.result = planner.solve();
  if (out.result.hasPlan()) {
    const std::string text = task::formatPlan(out.result, options.epsilon, false);
    auto plan = pddl::parsePlan(text, "plan");
    EXPECT_TRUE(plan.isOk()) << plan.status().message() << "\n" << text;
    if (!plan) return out;
    task::ValidatorOptions vopt;
    vopt.attachment = att;
    if (att != nullptr) vopt.initial_context = att->initialContext();
    auto report = task::validatePlan(*domain, *problem, *plan, vopt);
    EXPECT_TRUE(report.isOk()) << report.status().message();
    if (!report) return out;
    out.validated = report->valid;
    out.validation = report->toString() + "\n" + text;
    out.validated_metric = report->metric;
  }
  return out;
}

std::unique_ptr<task::TableAttachment> officeTable() {
  auto t = std::make_unique<task::TableAttachment>();
  const std::string path = kRoot + "/pddl/office/tables/office.yaml";
  EXPECT_TRUE(t->configure(YAML::LoadFile(path), path).isOk());
  return t;
}

/// An office problem collecting from `cubicles`.
std::string officeProblem(const std::vector<std::string>& cubicles) {
  std::ostringstream o;
  o << "(define (problem p) (:domain office)\n (:objects r - robot s - start c1 c2 c3 c4 c5 c6 c7 c8 c9 - cubicle l - lift)\n"
    << " (:init (robot_in r s) (free r)";
  for (int i = 1; i <= 9; ++i) {
    const std::string c = "c" + std::to_string(i);
    o << " (= (get " << c << ") " << (std::count(cubicles.begin(), cubicles.end(), c) ? 1 : 0) << ")";
  }
  o << " (= (pending) " << cubicles.size() << ") (= (act-cost) 0) (= (goal-trace) 0))\n (:goal (and (reached l)";
  for (const auto& c : cubicles) o << " (collected " << c << ")";
  o << "))\n (:metric minimize (act-cost)))\n";
  return o.str();
}

/// Minimum over every visiting order: the brute-force optimum (the table's
/// costs are distances, so detours through other regions never help).
double bruteForce(const task::TableAttachment& t, std::vector<std::string> cubicles) {
  std::sort(cubicles.begin(), cubicles.end());
  double best = 1e300;
  do {
    double c = 0;
    std::string at = "s";
    for (const auto& x : cubicles) {
      c += *t.cost(at, x) + 4.0;
      at = x;
    }
    c += *t.cost(at, "l");
    best = std::min(best, c);
  } while (std::next_permutation(cubicles.begin(), cubicles.end()));
  return best;
}

/// A test attachment over the office table that records each call's context.
/// Its context carries the branch's history of regions; it checks that the
/// robot is where the branch left it (sibling isolation), and makes any move
/// into `needs_to` infeasible until `needs_first` has been visited.
class HistoryAttachment : public task::SemanticAttachment {
 public:
  HistoryAttachment(const task::TableAttachment* table, std::string needs_to, std::string needs_first)
      : table_(table), needs_to_(std::move(needs_to)), needs_first_(std::move(needs_first)) {}
  std::string name() const override { return "history"; }
  std::set<std::string> indirectFunctions() const override { return {"external", "bound"}; }
  std::set<std::string> triggerFunctions() const override { return {"triggered"}; }
  Status configure(const YAML::Node&, const std::string&) override { return Status::ok(); }
  task::GeometricContext initialContext() const override {
    task::GeometricContext c;
    c.location = "s";
    c.extension_key = "s";
    return c;
  }
  Result<task::AttachmentAnswer> evaluate(const task::AttachmentQuery& q, const task::GeometricContext& in) override {
    std::string from, to;
    for (const auto& t : q.triggers)
      if (t.value != 0 && t.args.size() == 2) {
        from = t.args[0];
        to = t.args[1];
      }
    ++calls;
    ++calls_in[in.extension_key];
    if (time_out_after >= 0 && calls > time_out_after)
      return Status(StatusCode::kTimeLimit, "motion query cut short by the deadline");
    if (fail_after >= 0 && calls > fail_after) {
      ++calls_after_failure;
      return Status(StatusCode::kTransportFailure, "motion service '/belief_prm/motion_cost' did not answer");
    }
    if (in.location != from) ++violations;
    const std::string last = in.extension_key.substr(in.extension_key.find_last_of(',') + 1);
    if (last != from) ++violations;
    task::AttachmentAnswer a;
    const double* c = table_->cost(from, to);
    if (c == nullptr) return Status::notFound("no cost for " + from + " -> " + to);
    a.values.external = *c;
    a.values.bound = 0.0;
    const bool visited = ("," + in.extension_key + ",").find("," + needs_first_ + ",") != std::string::npos;
    if (to == needs_to_ && !visited) {
      a.feasible = false;
      a.reason = needs_to_ + " needs " + needs_first_ + " first";
    }
    verdicts[from + "->" + to].insert(a.feasible);
    a.successor = in;
    a.successor.location = to;
    a.successor.extension_key = in.extension_key + "," + to;
    return a;
  }
  task::AttachmentValues lowerBound(const task::AttachmentQuery& q) const override {
    task::AttachmentValues lb;
    for (const auto& t : q.triggers)
      if (t.args.size() == 2)
        if (const double* c = table_->cost(t.args[0], t.args[1])) {
          lb.external = *c;
          return lb;
        }
    return lb;
  }
  int calls = 0;
  int violations = 0;
  std::map<std::string, std::set<bool>> verdicts;
  /// >= 0: every call after the first fail_after ones is a transport failure.
  int fail_after = -1;
  int calls_after_failure = 0;
  /// Calls per context (the state a move leaves from).
  std::map<std::string, int> calls_in;
  /// Every deadline the planner set (nullopt: cleared).
  std::vector<std::optional<std::chrono::steady_clock::time_point>> deadlines;
  /// >= 0: every call after the first time_out_after ones was cut short by the deadline.
  int time_out_after = -1;
  void setDeadline(std::optional<std::chrono::steady_clock::time_point> d) override { deadlines.push_back(d); }

 private:
  const task::TableAttachment* table_;
  std::string needs_to_, needs_first_;
};

std::vector<std::string> visitOrder(const PlanResult& r) {
  std::vector<std::string> order;
  for (const auto& s : r.steps)
    if (s.action == "goto_region") order.push_back(s.args[2]);
  return order;
}

}  // namespace

// ---------------------------------------------------------------------------
// Optimality against brute force, for 2-5 cubicles, with every heuristic
// ---------------------------------------------------------------------------

TEST(TemporalPlanner, OfficeTableIsOptimalAgainstBruteForce) {
  auto table = officeTable();
  const std::string domain = readFile(kRoot + "/pddl/office/domain.pddl");
  const std::vector<std::vector<std::string>> sets = {
      {"c1", "c9"}, {"c3", "c6", "c8"}, {"c9", "c5", "c2", "c7"}, {"c1", "c4", "c6", "c8", "c9"}, {"c2", "c3", "c4", "c5", "c7"}};
  for (const auto& cubicles : sets) {
    const double expected = bruteForce(*table, cubicles);
    for (auto h : {task::HeuristicKind::kLmCut, task::HeuristicKind::kHmax, task::HeuristicKind::kBlind}) {
      PlannerOptions o;
      o.heuristic = h;
      Solved s = solve(domain, officeProblem(cubicles), table.get(), o);
      ASSERT_EQ(s.result.status, PlanStatus::kOptimal) << s.result.message;
      EXPECT_NEAR(s.result.cost, expected, 1e-6) << cubicles.size() << " cubicles, heuristic " << static_cast<int>(h);
      EXPECT_TRUE(s.validated) << s.validation;
      EXPECT_NEAR(s.validated_metric, s.result.cost, 1e-6);
    }
  }
}

TEST(TemporalPlanner, SamePlanEveryTime) {
  auto table = officeTable();
  const std::string domain = readFile(kRoot + "/pddl/office/domain.pddl");
  const std::string problem = officeProblem({"c3", "c4", "c6", "c9"});
  Solved a = solve(domain, problem, table.get()), b = solve(domain, problem, table.get());
  EXPECT_EQ(task::formatPlan(a.result, 0.01), task::formatPlan(b.result, 0.01));
}

// ---------------------------------------------------------------------------
// Anytime mode
// ---------------------------------------------------------------------------

TEST(TemporalPlanner, AnytimeCostsStrictlyDecreaseAndEndOptimal) {
  auto table = officeTable();
  const std::string domain = readFile(kRoot + "/pddl/office/domain.pddl");
  for (const auto& cubicles : std::vector<std::vector<std::string>>{{"c1", "c2", "c4", "c5", "c7", "c9"},
                                                                    {"c1", "c2", "c3", "c4", "c5", "c6", "c7", "c8", "c9"}}) {
    PlannerOptions o;
    o.mode = task::SearchMode::kAnytime;
    std::vector<double> reported;
    o.on_plan = [&](const PlanResult& r) { reported.push_back(r.cost); };
    Solved s = solve(domain, officeProblem(cubicles), table.get(), o);
    ASSERT_TRUE(s.result.hasPlan());
    EXPECT_EQ(s.result.status, PlanStatus::kOptimal) << "anytime mode must terminate with a proof";
    ASSERT_FALSE(reported.empty());
    for (size_t i = 1; i < reported.size(); ++i) EXPECT_LT(reported[i], reported[i - 1]);
    EXPECT_NEAR(reported.back(), s.result.cost, 1e-9);
    EXPECT_NEAR(s.result.cost, bruteForce(*table, cubicles), 1e-6);
    EXPECT_TRUE(s.validated) << s.validation;
  }
}

// ---------------------------------------------------------------------------
// Semantic attachments: context isolation and feasibility
// ---------------------------------------------------------------------------

TEST(TemporalPlanner, AttachmentContextIsIsolatedBetweenSiblingBranches) {
  auto table = officeTable();
  HistoryAttachment att(table.get(), "none", "none");
  Solved s = solve(readFile(kRoot + "/pddl/office/domain.pddl"), officeProblem({"c2", "c5", "c8"}), &att);
  ASSERT_EQ(s.result.status, PlanStatus::kOptimal);
  EXPECT_GT(att.calls, 20) << "the search should have explored sibling branches";
  EXPECT_EQ(att.violations, 0) << "a call saw a context from another branch";
  EXPECT_TRUE(s.validated) << s.validation;
}

TEST(TemporalPlanner, InfeasibleActionBecomesFeasibleInAnotherState) {
  auto table = officeTable();
  // Any move into c2 is infeasible until c1 has been visited.
  HistoryAttachment att(table.get(), "c2", "c1");
  // Blind search explores every branch cheaper than the optimum, so the move
  // c3 -> c2 is tried both without (infeasible) and after (feasible) c1.
  PlannerOptions o;
  o.heuristic = task::HeuristicKind::kBlind;
  Solved s = solve(readFile(kRoot + "/pddl/office/domain.pddl"), officeProblem({"c2", "c3"}), &att, o);
  ASSERT_EQ(s.result.status, PlanStatus::kOptimal) << s.result.message;
  const auto order = visitOrder(s.result);
  const auto c1 = std::find(order.begin(), order.end(), "c1"), c2 = std::find(order.begin(), order.end(), "c2");
  ASSERT_NE(c2, order.end());
  ASSERT_NE(c1, order.end());
  EXPECT_LT(c1 - order.begin(), c2 - order.begin());
  bool both = false;
  for (const auto& [pair, v] : att.verdicts) both |= v.size() == 2;
  EXPECT_TRUE(both) << "the same ground move should be infeasible in one state and feasible in another";
  for (const auto& step : s.result.steps) EXPECT_TRUE(step.feasible);
  EXPECT_TRUE(s.validated) << s.validation;
}

TEST(TemporalPlanner, FeasibilityPoliciesDiffer) {
  auto table = officeTable();
  const std::string domain = readFile(kRoot + "/pddl/office/domain.pddl");
  const std::string problem = officeProblem({"c2"});
  HistoryAttachment a1(table.get(), "c2", "c1");
  PlannerOptions prune;
  prune.feasibility = task::FeasibilityPolicy::kPrune;
  Solved p = solve(domain, problem, &a1, prune);
  ASSERT_EQ(p.result.status, PlanStatus::kOptimal);
  EXPECT_EQ(p.result.exitCode(), 0);
  EXPECT_TRUE(p.validated) << p.validation;

  HistoryAttachment a2(table.get(), "c2", "c1");
  PlannerOptions check;
  check.feasibility = task::FeasibilityPolicy::kCheckFinal;
  Solved c = solve(domain, problem, &a2, check);
  EXPECT_EQ(c.result.status, PlanStatus::kNoFeasiblePlan);
  EXPECT_EQ(c.result.exitCode(), 2);
  EXPECT_NE(c.result.message.find("infeasible"), std::string::npos) << c.result.message;
  // The rejected optimal plan went straight to c2, cheaper than the feasible one.
  EXPECT_LT(c.result.cost, p.result.cost);
}

// ---------------------------------------------------------------------------
// Plain temporal PDDL, and where POPF falls short
// ---------------------------------------------------------------------------

namespace {
// Mending a fuse needs light: it must run inside a match's burning interval.
const char* kMatchDomain = R"(
(define (domain matchcellar)
  (:requirements :typing :durative-actions)
  (:types match fuse)
  (:predicates (handfree) (unused ?m - match) (light ?m - match) (mended ?f - fuse))
  (:durative-action light_match
    :parameters (?m - match)
    :duration (= ?duration 8)
    :condition (at start (unused ?m))
    :effect (and (at start (not (unused ?m))) (at start (light ?m)) (at end (not (light ?m)))))
  (:durative-action mend_fuse
    :parameters (?f - fuse ?m - match)
    :duration (= ?duration 5)
    :condition (and (at start (handfree)) (over all (light ?m)))
    :effect (and (at start (not (handfree))) (at end (mended ?f)) (at end (handfree)))))
)";
const char* kMatchProblem = R"(
(define (problem two-fuses) (:domain matchcellar)
  (:objects m1 m2 - match f1 f2 - fuse)
  (:init (handfree) (unused m1) (unused m2))
  (:goal (and (mended f1) (mended f2)))
  (:metric minimize (total-time)))
)";
}  // namespace

TEST(TemporalPlanner, SolvesPlainTemporalPddlThatNeedsConcurrency) {
  Solved s = solve(kMatchDomain, kMatchProblem, nullptr);
  ASSERT_TRUE(s.result.hasPlan()) << s.result.message;
  EXPECT_TRUE(s.validated) << s.validation;
  // Each mend runs strictly inside the burning of the match it uses.
  std::map<std::string, std::pair<double, double>> burning;
  for (const auto& st : s.result.steps)
    if (st.action == "light_match") burning[st.args[0]] = {st.start, st.start + st.duration};
  int mends = 0;
  for (const auto& st : s.result.steps) {
    if (st.action != "mend_fuse") continue;
    ++mends;
    const auto& b = burning.at(st.args[1]);
    EXPECT_GT(st.start, b.first);
    EXPECT_LT(st.start + st.duration, b.second);
  }
  EXPECT_EQ(mends, 2);
  // The metric is total-time: states merge only when their role points are
  // no later (TemporalSignature), and the makespan is proven optimal.
  EXPECT_EQ(s.result.status, PlanStatus::kOptimal) << s.result.message;
  EXPECT_NE(s.result.message.find("total-time is the makespan"), std::string::npos) << s.result.message;
  EXPECT_NEAR(s.result.cost, s.result.makespan, 1e-9);
}

TEST(TemporalPlanner, HandlesStrictSubtypesOfParameterTypes) {
  // Every object is of a strict subtype of the parameter's type.
  const char* domain = R"(
(define (domain sub) (:requirements :typing :durative-actions)
  (:types place - object room hall - place)
  (:predicates (at ?p - place) (seen ?p - place))
  (:durative-action move :parameters (?a ?b - place) :duration (= ?duration 2)
    :condition (at start (at ?a))
    :effect (and (at start (not (at ?a))) (at end (at ?b)) (at end (seen ?b)))))
)";
  const char* problem = R"(
(define (problem p) (:domain sub) (:objects r1 r2 - room h - hall)
  (:init (at h)) (:goal (and (seen r1) (seen r2))))
)";
  Solved s = solve(domain, problem, nullptr);
  ASSERT_TRUE(s.result.hasPlan()) << s.result.message;
  EXPECT_TRUE(s.validated) << s.validation;
}

TEST(TemporalPlanner, HandlesNegativePreconditions) {
  const char* domain = R"(
(define (domain neg) (:requirements :typing :durative-actions :negative-preconditions)
  (:types door)
  (:predicates (locked ?d - door) (open ?d - door) (alarm))
  (:durative-action open_door :parameters (?d - door) :duration (= ?duration 3)
    :condition (and (at start (not (locked ?d))) (over all (not (alarm))))
    :effect (at end (open ?d)))
  (:durative-action unlock :parameters (?d - door) :duration (= ?duration 1)
    :condition (at start (locked ?d))
    :effect (at end (not (locked ?d)))))
)";
  const char* problem = R"(
(define (problem p) (:domain neg) (:objects d1 d2 - door)
  (:init (locked d1)) (:goal (and (open d1) (open d2))))
)";
  Solved s = solve(domain, problem, nullptr);
  ASSERT_TRUE(s.result.hasPlan()) << s.result.message;
  EXPECT_TRUE(s.validated) << s.validation;
}

TEST(TemporalPlanner, UnsolvableProblemsReturnTwoAndTerminate) {
  // p and q exclude each other; the goal wants both. Relaxed-reachable, so
  // only an exhausted search proves it.
  const char* domain = R"(
(define (domain mutex) (:requirements :durative-actions :negative-preconditions)
  (:predicates (p) (q))
  (:durative-action make_p :parameters () :duration (= ?duration 1)
    :condition (at start (not (p))) :effect (and (at end (p)) (at end (not (q)))))
  (:durative-action make_q :parameters () :duration (= ?duration 1)
    :condition (at start (not (q))) :effect (and (at end (q)) (at end (not (p))))))
)";
  const char* problem = "(define (problem p) (:domain mutex) (:init) (:goal (and (p) (q))))";
  for (auto mode : {task::SearchMode::kOptimal, task::SearchMode::kAnytime}) {
    PlannerOptions o;
    o.mode = mode;
    Solved s = solve(domain, problem, nullptr, o);
    EXPECT_EQ(s.result.status, PlanStatus::kUnsolvable) << s.result.message;
    EXPECT_EQ(s.result.exitCode(), 2);
    EXPECT_NE(s.result.message.find("proven unsolvable"), std::string::npos);
  }
}

TEST(TemporalPlanner, MemoryLimitStopsCleanlyAndSaysWhy) {
  auto table = officeTable();
  PlannerOptions o;
  o.heuristic = task::HeuristicKind::kBlind;
  o.memory_limit_mb = 1.0;  // below what the process already uses: the first check stops the search
  Solved s = solve(readFile(kRoot + "/pddl/office/domain.pddl"),
                   officeProblem({"c1", "c2", "c3", "c4", "c5", "c6", "c7", "c8", "c9"}), table.get(), o);
  EXPECT_EQ(s.result.status, PlanStatus::kMemoryLimit);
  EXPECT_EQ(s.result.exitCode(), 5);
  EXPECT_NE(s.result.message.find("memory limit"), std::string::npos);
  // With a plan already found (anytime), the limit returns it as "best found".
  PlannerOptions a = o;
  a.mode = task::SearchMode::kAnytime;
  a.heuristic = task::HeuristicKind::kLmCut;
  Solved b = solve(readFile(kRoot + "/pddl/office/domain.pddl"),
                   officeProblem({"c1", "c2", "c3", "c4", "c5", "c6", "c7", "c8", "c9"}), table.get(), a);
  if (b.result.hasPlan()) {
    EXPECT_EQ(b.result.status, PlanStatus::kBestFound);
    EXPECT_NE(b.result.message.find("memory limit"), std::string::npos);
    EXPECT_TRUE(b.validated) << b.validation;
  } else {
    EXPECT_EQ(b.result.status, PlanStatus::kMemoryLimit);
  }
}

TEST(TemporalPlanner, MissingAttachmentIsAnInputError) {
  auto domain = pddl::loadDomain(kRoot + "/pddl/office/domain.pddl");
  ASSERT_TRUE(domain.isOk());
  auto problem = pddl::loadProblem(kRoot + "/pddl/office/problems/office_c2.pddl", *domain);
  ASSERT_TRUE(problem.isOk());
  pddl::GroundingOptions gopt;
  gopt.indirect_functions = {"external", "bound"};
  gopt.trigger_functions = {"triggered"};
  auto gt = pddl::ground(*domain, *problem, gopt);
  ASSERT_TRUE(gt.isOk()) << gt.status().message();
  task::TemporalPlanner planner(*gt, nullptr, {});
  const PlanResult r = planner.solve();
  EXPECT_EQ(r.status, PlanStatus::kInputError);
  EXPECT_EQ(r.exitCode(), 3);
  EXPECT_NE(r.message.find("--attachment"), std::string::npos);
}

TEST(TemporalPlanner, ATransportFailureStopsTheSearchWithItsOwnStatus) {
  auto table = officeTable();
  const std::string domain = readFile(kRoot + "/pddl/office/domain.pddl");
  const std::string problem = officeProblem({"c2", "c5", "c8"});
  HistoryAttachment good(table.get(), "none", "none");
  Solved ok = solve(domain, problem, &good);
  ASSERT_EQ(ok.result.status, PlanStatus::kOptimal);
  int widest = 0;  // the most calls one state's expansion made
  for (const auto& [key, n] : good.calls_in) widest = std::max(widest, n);
  ASSERT_GT(good.calls, 3 * widest) << "the search should expand several states";

  HistoryAttachment lost(table.get(), "none", "none");
  lost.fail_after = good.calls / 3;
  Solved s = solve(domain, problem, &lost);
  EXPECT_EQ(s.result.status, PlanStatus::kTransportFailure) << s.result.message;
  EXPECT_EQ(s.result.exitCode(), 9);
  EXPECT_FALSE(s.result.hasPlan());
  EXPECT_NE(s.result.message.find("did not answer"), std::string::npos) << s.result.message;
  // It stops within the expansion that met the failure, instead of pruning
  // the failed moves and searching on (which would end in "no feasible plan").
  EXPECT_GE(lost.calls_after_failure, 1);
  EXPECT_LE(lost.calls_after_failure, widest);
}

TEST(TemporalPlanner, TheTimeLimitReachesIntoTheAttachmentsCalls) {
  auto table = officeTable();
  const std::string domain = readFile(kRoot + "/pddl/office/domain.pddl");
  const std::string problem = officeProblem({"c2", "c5", "c8"});
  // The planner hands its deadline to the attachment for the solve, then clears it.
  HistoryAttachment att(table.get(), "none", "none");
  PlannerOptions o;
  o.time_limit = 30.0;
  const auto before = std::chrono::steady_clock::now();
  Solved s = solve(domain, problem, &att, o);
  ASSERT_EQ(s.result.status, PlanStatus::kOptimal);
  ASSERT_EQ(att.deadlines.size(), 2u);
  ASSERT_TRUE(att.deadlines[0].has_value());
  EXPECT_GE(*att.deadlines[0], before + std::chrono::seconds(29));
  EXPECT_LE(*att.deadlines[0], std::chrono::steady_clock::now() + std::chrono::seconds(30));
  EXPECT_FALSE(att.deadlines[1].has_value());
  // No time limit: no deadline.
  HistoryAttachment free(table.get(), "none", "none");
  ASSERT_EQ(solve(domain, problem, &free).result.status, PlanStatus::kOptimal);
  EXPECT_TRUE(free.deadlines.empty());
  // An answer cut short by the deadline ends the search as the time limit
  // does (it is no evidence that the move is infeasible).
  HistoryAttachment cut(table.get(), "none", "none");
  cut.time_out_after = 5;
  Solved t = solve(domain, problem, &cut, o);
  EXPECT_EQ(t.result.status, PlanStatus::kTimeLimit) << t.result.message;
  EXPECT_EQ(t.result.exitCode(), 4);
}

TEST(TemporalPlanner, CorridorWithDoorsValidates) {
  auto t = std::make_unique<task::TableAttachment>();
  const std::string path = kRoot + "/pddl/corridor/tables/corridor.yaml";
  ASSERT_TRUE(t->configure(YAML::LoadFile(path), path).isOk());
  for (const std::string p : {"corridor_r2_r3", "corridor_rooms_4"}) {
    Solved s = solve(readFile(kRoot + "/pddl/corridor/domain.pddl"),
                     readFile(kRoot + "/pddl/corridor/problems/" + p + ".pddl"), t.get());
    // goto_door needs the door closed at start and opens it only at its end,
    // so a second goto_door may start while the first runs; the planner does
    // not overlap an action with itself and says so instead of "optimal".
    ASSERT_EQ(s.result.status, PlanStatus::kBestFound) << p << ": " << s.result.message;
    EXPECT_NE(s.result.message.find("no action overlaps itself"), std::string::npos) << s.result.message;
    EXPECT_NE(s.result.message.find("(goto_door"), std::string::npos) << s.result.message;
    EXPECT_TRUE(s.validated) << s.validation;
    EXPECT_NEAR(s.validated_metric, s.result.cost, 1e-6);
  }
}

// ---------------------------------------------------------------------------
// Transit pruning (transit_pruning.h)
// ---------------------------------------------------------------------------

namespace {

/// The office table, claiming that its move costs compose.
class ComposingTable : public task::TableAttachment {
 public:
  bool movesCompose() const override { return true; }
};

}  // namespace

TEST(TransitPruning, PrunesExactlyTheMovesIntoCubiclesWithoutADocument) {
  const std::vector<std::string> docs = {"c1", "c4", "c9"};
  auto domain = pddl::parseDomain(readFile(kRoot + "/pddl/office/domain.pddl"), "domain.pddl");
  ASSERT_TRUE(domain.isOk());
  auto problem = pddl::parseProblem(officeProblem(docs), "problem.pddl", *domain);
  ASSERT_TRUE(problem.isOk());
  pddl::GroundingOptions gopt;
  gopt.indirect_functions = {"external", "bound"};
  gopt.trigger_functions = {"triggered"};
  auto gt = pddl::ground(*domain, *problem, gopt);
  ASSERT_TRUE(gt.isOk());
  std::vector<char> ignorable(gt->variables.size(), 0);
  for (size_t v = 0; v < gt->variables.size(); ++v) {
    const std::string& f = gt->variables[v].function;
    ignorable[v] = f == "triggered" || f == "act-cost" || f == "goal-trace";
  }
  std::set<std::string> pruned;
  for (int a : task::transitMoves(*gt, ignorable)) pruned.insert(gt->actions[static_cast<size_t>(a)].toString());
  // Expected: every goto_region into a cubicle with nothing to collect, except
  // from the lift (its only way on, goto_lift back to the lift, has no bypass).
  std::set<std::string> expected;
  const std::vector<std::string> from = {"s", "c1", "c2", "c3", "c4", "c5", "c6", "c7", "c8", "c9"};
  for (int i = 1; i <= 9; ++i) {
    const std::string c = "c" + std::to_string(i);
    if (std::count(docs.begin(), docs.end(), c)) continue;
    for (const auto& x : from)
      if (x != c) expected.insert("(goto_region r " + x + " " + c + ")");
  }
  EXPECT_EQ(pruned, expected);
  // A fact that something needs to hold (collect's over-all robot_in) is no transit fact.
  for (const auto& d : docs)
    for (const auto& name : pruned) EXPECT_EQ(name.find(" " + d + ")"), std::string::npos) << name;
}

TEST(TransitPruning, ComposingCostsKeepThePlanOptimalWithFewerExpansions) {
  ComposingTable table;
  const std::string path = kRoot + "/pddl/office/tables/office.yaml";
  ASSERT_TRUE(table.configure(YAML::LoadFile(path), path).isOk());
  // The assumption the pruning rests on: the table obeys the triangle inequality.
  const std::vector<std::string> regions = {"s", "c1", "c2", "c3", "c4", "c5", "c6", "c7", "c8", "c9"};
  for (const auto& a : regions)
    for (const auto& b : regions)
      for (const auto& c : regions) {
        if (a == b || b == c || a == c) continue;
        ASSERT_LE(*table.cost(a, c), *table.cost(a, b) + *table.cost(b, c) + 1e-9) << a << " " << b << " " << c;
      }
  const std::string domain = readFile(kRoot + "/pddl/office/domain.pddl");
  for (const auto& cubicles : std::vector<std::vector<std::string>>{{"c1", "c9"}, {"c2", "c3", "c4", "c5", "c7"}}) {
    const double expected = bruteForce(table, cubicles);
    PlannerOptions with, without;
    without.prune_transit = false;
    Solved a = solve(domain, officeProblem(cubicles), &table, with);
    Solved b = solve(domain, officeProblem(cubicles), &table, without);
    ASSERT_EQ(a.result.status, PlanStatus::kOptimal) << a.result.message;
    ASSERT_EQ(b.result.status, PlanStatus::kOptimal) << b.result.message;
    EXPECT_GT(a.result.stats.transit_pruned, 0);
    EXPECT_EQ(b.result.stats.transit_pruned, 0);
    EXPECT_NEAR(a.result.cost, expected, 1e-6);
    EXPECT_NEAR(b.result.cost, expected, 1e-6);
    EXPECT_LT(a.result.stats.generated, b.result.stats.generated);
    EXPECT_TRUE(a.validated) << a.validation;
  }
}

TEST(TransitPruning, OffForAModuleThatDoesNotClaimComposition) {
  auto table = officeTable();
  Solved s = solve(readFile(kRoot + "/pddl/office/domain.pddl"), officeProblem({"c1", "c9"}), table.get());
  ASSERT_EQ(s.result.status, PlanStatus::kOptimal) << s.result.message;
  EXPECT_EQ(s.result.stats.transit_pruned, 0);
}

// ---------------------------------------------------------------------------
// Anytime mode on numeric goals
// ---------------------------------------------------------------------------

// Willow: "collect any k of 9 objects, then deliver"; the goal and deliver's
// precondition are (>= (collected-count) k). h^FF sees them (collect_object
// increases the count by 1), so the greedy phase finds a first plan, and the
// anytime search ends with the default mode's optimum.
TEST(TemporalPlanner, AnytimeFindsPlansOnNumericGoals) {
  auto t = std::make_unique<task::TableAttachment>();
  const std::string path = kRoot + "/pddl/willow/tables/willow.yaml";
  ASSERT_TRUE(t->configure(YAML::LoadFile(path), path).isOk());
  const std::string domain = readFile(kRoot + "/pddl/willow/domain.pddl");
  for (const std::string k : {"2", "3", "4"}) {
    const std::string problem = readFile(kRoot + "/pddl/willow/problems/willow_k" + k + ".pddl");
    Solved optimal = solve(domain, problem, t.get());
    ASSERT_EQ(optimal.result.status, PlanStatus::kOptimal) << optimal.result.message;
    PlannerOptions o;
    o.mode = task::SearchMode::kAnytime;
    o.memory_limit_mb = 2000;
    Solved anytime = solve(domain, problem, t.get(), o);
    ASSERT_TRUE(anytime.result.hasPlan()) << "k = " << k << ": " << anytime.result.message;
    EXPECT_TRUE(anytime.validated) << anytime.validation;
    EXPECT_EQ(anytime.result.stats.greedy_stalled_after, 0) << "k = " << k << ": the greedy phase found the first plan";
    EXPECT_EQ(anytime.result.status, PlanStatus::kOptimal) << anytime.result.message;
    EXPECT_NEAR(anytime.result.cost, optimal.result.cost, 1e-6) << "k = " << k;
  }
}

// A numeric goal h^FF cannot see ((count) grows by (step), a value another
// action assigns): the greedy phase finds no lower h and gives up, and the
// admissible A* finds the first plan, as the default mode does.
TEST(TemporalPlanner, AnytimeFallsBackToAStarWhenTheGreedyPhaseStalls) {
  const std::string domain = R"(
(define (domain counter)
  (:requirements :typing :durative-actions :numeric-fluents)
  (:types slot)
  (:predicates (ready ?s - slot))
  (:functions (count) (step) (cost))
  (:durative-action set-step :parameters (?s - slot) :duration (= ?duration 1)
    :condition (at start (ready ?s))
    :effect (and (at start (not (ready ?s))) (at end (ready ?s)) (at end (assign (step) 2))
                 (at end (increase (cost) 3))))
  (:durative-action bump :parameters (?s - slot) :duration (= ?duration 1)
    :condition (at start (ready ?s))
    :effect (and (at start (not (ready ?s))) (at end (ready ?s)) (at end (increase (count) (step)))
                 (at end (increase (cost) 1)))))
)";
  const std::string problem = R"(
(define (problem counter-1) (:domain counter)
  (:objects a b c - slot)
  (:init (ready a) (ready b) (ready c) (= (count) 0) (= (step) 1) (= (cost) 0))
  (:goal (>= (count) 6))
  (:metric minimize (cost)))
)";
  Solved optimal = solve(domain, problem, nullptr);
  ASSERT_EQ(optimal.result.status, PlanStatus::kOptimal) << optimal.result.message;
  PlannerOptions o;
  o.mode = task::SearchMode::kAnytime;
  o.greedy_stall_expansions = 5;
  Solved anytime = solve(domain, problem, nullptr, o);
  ASSERT_TRUE(anytime.result.hasPlan()) << anytime.result.message;
  EXPECT_TRUE(anytime.validated) << anytime.validation;
  EXPECT_GT(anytime.result.stats.greedy_stalled_after, 0);
  EXPECT_EQ(anytime.result.status, PlanStatus::kOptimal) << anytime.result.message;
  EXPECT_NEAR(anytime.result.cost, optimal.result.cost, 1e-6);
}
