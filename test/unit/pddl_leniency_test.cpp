// PDDL as the published IPC temporal domains (2002-2008) write it and VAL
// accepts it (issue 14 item 3): each leniency of test/data/pddl/lenient/
// parses with a warning that names the construct and its file:line:col, and
// reads the same as its strict rewrite (the same printed form and the same
// ground task). Constructs the leniencies must not swallow stay errors.
// Also: plans print times and durations so that they read back as planned.
#include <gtest/gtest.h>

#include <cstdlib>

#include <string>
#include <vector>

#include "mptp/pddl/grounding.h"
#include "mptp/pddl/parser.h"
#include "mptp/pddl/plan.h"
#include "mptp/pddl/printer.h"
#include "mptp/task/plan_validator.h"
#include "mptp/task/temporal_planner.h"

namespace mptp {
namespace pddl {
namespace {

const std::string kLenient = std::string(MPTP_SOURCE_DIR) + "/test/data/pddl/lenient/";

/// The warnings that contain `text`, one per line (for failure messages too).
std::vector<std::string> matching(const std::vector<std::string>& warnings, const std::string& text) {
  std::vector<std::string> out;
  for (const auto& w : warnings) {
    if (w.find(text) != std::string::npos) out.push_back(w);
  }
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

/// True if some warning starts at `file:line:col` (file as loaded) and says `text`.
::testing::AssertionResult hasWarning(const std::vector<std::string>& warnings, const std::string& file,
                                      int line, int col, const std::string& text) {
  const std::string where = kLenient + file + ":" + std::to_string(line) + ":" + std::to_string(col) + ": ";
  for (const auto& w : warnings) {
    if (w.rfind(where, 0) == 0 && w.find(text) != std::string::npos) return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "no warning '" << where << "... " << text << " ...' among:\n"
                                       << joined(warnings);
}

/// Fact names, action names and numeric variables of a ground task.
std::string groundSummary(const GroundTask& t) {
  std::string out = "facts:";
  for (const auto& f : t.facts) out += " " + f;
  out += "\nactions:";
  for (const auto& a : t.actions) out += " " + a.toString();
  out += "\nvariables:";
  for (const auto& v : t.variables) out += " " + v.toString();
  return out + "\n";
}

/// Parses `domain` + `problem` and `strict_domain` + `strict_problem` (in
/// test/data/pddl/lenient/); expects the strict pair without warnings and
/// both pairs to print and ground alike. Returns the lenient pair's warnings
/// (domain's, then problem's).
std::vector<std::string> expectSameAsStrict(const std::string& domain, const std::string& problem,
                                            const std::string& strict_domain, const std::string& strict_problem) {
  SCOPED_TRACE(domain + " + " + problem + " vs " + strict_domain + " + " + strict_problem);
  std::vector<std::string> warnings;
  auto d = loadDomain(kLenient + domain);
  EXPECT_TRUE(d.isOk()) << d.status().toString();
  auto ds = loadDomain(kLenient + strict_domain);
  EXPECT_TRUE(ds.isOk()) << ds.status().toString();
  if (!d || !ds) return warnings;
  auto p = loadProblem(kLenient + problem, *d);
  EXPECT_TRUE(p.isOk()) << p.status().toString();
  auto ps = loadProblem(kLenient + strict_problem, *ds);
  EXPECT_TRUE(ps.isOk()) << ps.status().toString();
  if (!p || !ps) return warnings;
  EXPECT_TRUE(ds->warnings.empty()) << joined(ds->warnings);
  EXPECT_TRUE(ps->warnings.empty()) << joined(ps->warnings);
  EXPECT_TRUE(*d == *ds);
  EXPECT_EQ(printDomain(*d), printDomain(*ds));
  EXPECT_TRUE(*p == *ps);
  EXPECT_EQ(printProblem(*p), printProblem(*ps));
  auto t = ground(*d, *p);
  EXPECT_TRUE(t.isOk()) << t.status().toString();
  auto ts = ground(*ds, *ps);
  EXPECT_TRUE(ts.isOk()) << ts.status().toString();
  if (t && ts) {
    EXPECT_EQ(groundSummary(*t), groundSummary(*ts));
    EXPECT_FALSE(t->actions.empty());
  }
  warnings = d->warnings;
  warnings.insert(warnings.end(), p->warnings.begin(), p->warnings.end());
  return warnings;
}

// 1. A 0-ary function written without parentheses (IPC-2002 zenotravel).
TEST(PddlLeniency, ZeroAryFunctionWithoutParentheses) {
  const auto w = expectSameAsStrict("zeroary_domain.pddl", "zeroary_problem.pddl", "zeroary_strict_domain.pddl",
                                    "zeroary_strict_problem.pddl");
  const std::string text = "0-ary function 'total-fuel-used' written without parentheses; read as (total-fuel-used)";
  EXPECT_TRUE(hasWarning(w, "zeroary_domain.pddl", 14, 34, text));   // (< total-fuel-used 1000)
  EXPECT_TRUE(hasWarning(w, "zeroary_domain.pddl", 15, 39, text));   // (= total-fuel-used 999)
  EXPECT_TRUE(hasWarning(w, "zeroary_domain.pddl", 18, 36, text));   // (increase total-fuel-used ...)
  EXPECT_TRUE(hasWarning(w, "zeroary_problem.pddl", 11, 13, text));  // :init (= total-fuel-used 0)
  EXPECT_TRUE(hasWarning(w, "zeroary_problem.pddl", 12, 30, text));  // :goal
  EXPECT_TRUE(hasWarning(w, "zeroary_problem.pddl", 13, 52, text));  // :metric
  EXPECT_EQ(w.size(), 6u) << joined(w);
}

TEST(PddlLeniency, BareNamesThatAreNotZeroAryFunctionsStayErrors) {
  const std::string head =
      "(define (domain d) (:requirements :typing :numeric-fluents) (:types t) (:constants k - t)"
      " (:predicates (p ?x - t)) (:functions (f ?x - t) (g))";
  // A function with parameters written bare.
  auto d = parseDomain(head + " (:action a :parameters (?x - t) :precondition (> f 0) :effect (p ?x)))", "b.pddl");
  ASSERT_FALSE(d.isOk());
  EXPECT_NE(d.status().message().find("b.pddl:1:"), std::string::npos) << d.status().message();
  EXPECT_NE(d.status().message().find("expected a numeric expression"), std::string::npos) << d.status().message();
  d = parseDomain(head + " (:action a :parameters (?x - t) :effect (increase f 1)))", "b.pddl");
  ASSERT_FALSE(d.isOk());
  EXPECT_NE(d.status().message().find("expected '(' to begin a function term such as (f ?x), found 'f'"),
            std::string::npos)
      << d.status().message();
  // (= k ?x) between objects is still equality, and (= (g) 1) a comparison.
  d = parseDomain(head + " (:action a :parameters (?x - t) :precondition (and (= k ?x) (= (g) 1)) :effect (p ?x)))",
                  "b.pddl");
  ASSERT_TRUE(d.isOk()) << d.status().toString();
  EXPECT_TRUE(d->warnings.empty());
  const Condition& pre = d->actions[0].conditions[0].condition;
  ASSERT_EQ(pre.children.size(), 2u);
  EXPECT_EQ(pre.children[0].kind, Condition::Kind::kEquality);
  EXPECT_EQ(pre.children[1].kind, Condition::Kind::kCompare);
}

// 2. A supertype used in :types but never declared (IPC-2006 TPP).
TEST(PddlLeniency, UndeclaredSupertypeInTypes) {
  const auto w = expectSameAsStrict("supertype_domain.pddl", "supertype_problem.pddl",
                                    "supertype_strict_domain.pddl", "supertype_problem.pddl");
  EXPECT_TRUE(hasWarning(w, "supertype_domain.pddl", 5, 26,
                         "type 'place' is used as a supertype in :types but never declared; read as 'place - object'"));
  EXPECT_TRUE(hasWarning(w, "supertype_domain.pddl", 6, 25,
                         "type 'locatable' is used as a supertype in :types but never declared; read as "
                         "'locatable - object'"));
  EXPECT_EQ(w.size(), 2u) << joined(w);
  auto d = loadDomain(kLenient + "supertype_domain.pddl");
  ASSERT_TRUE(d.isOk());
  EXPECT_TRUE(d->isSubtype("depot", "place"));
  EXPECT_TRUE(d->isSubtype("goods", "locatable"));
  EXPECT_FALSE(d->isSubtype("place", "locatable"));
}

TEST(PddlLeniency, UndefinedTypesOutsideTypesStayErrors) {
  // As parameter type (test/data/pddl/err_undefined_type.pddl, with a supertype declared leniently).
  auto d = parseDomain("(define (domain d) (:types robot - machine) (:predicates (at ?r - robot ?p - place)))",
                       "u.pddl");
  ASSERT_FALSE(d.isOk());
  EXPECT_NE(d.status().message().find("u.pddl:1:78: undefined type 'place'"), std::string::npos)
      << d.status().message();
  // As constant type.
  d = parseDomain("(define (domain d) (:types robot - machine) (:constants k - place))", "u.pddl");
  ASSERT_FALSE(d.isOk());
  EXPECT_NE(d.status().message().find("undefined type 'place'"), std::string::npos) << d.status().message();
  // As object type.
  d = loadDomain(kLenient + "supertype_domain.pddl");
  ASSERT_TRUE(d.isOk());
  auto p = parseProblem("(define (problem p) (:domain supertype) (:objects x - vehicle) (:goal (and)))", "u.pddl", *d);
  ASSERT_FALSE(p.isOk());
  EXPECT_NE(p.status().message().find("u.pddl:1:55: undefined type 'vehicle'"), std::string::npos)
      << p.status().message();
}

// 3. '-' written against the type name (IPC-2006 TPP: ?g -goods).
TEST(PddlLeniency, DashWrittenAgainstTheTypeName) {
  const auto w = expectSameAsStrict("dash_domain.pddl", "dash_problem.pddl", "dash_strict_domain.pddl",
                                    "dash_strict_problem.pddl");
  EXPECT_TRUE(hasWarning(w, "dash_domain.pddl", 8, 34, "'-goods' has '-' written against the type name; read as '- goods'"));
  EXPECT_TRUE(hasWarning(w, "dash_domain.pddl", 8, 60, "'-truck' has '-' written against the type name; read as '- truck'"));
  EXPECT_TRUE(hasWarning(w, "dash_domain.pddl", 10, 25, "'-goods'"));
  EXPECT_TRUE(hasWarning(w, "dash_domain.pddl", 10, 44, "'-number' has '-' written against the type name; read as '- number'"));
  EXPECT_TRUE(hasWarning(w, "dash_domain.pddl", 13, 21, "'-truck'"));
  EXPECT_TRUE(hasWarning(w, "dash_domain.pddl", 13, 31, "'-goods'"));
  EXPECT_TRUE(hasWarning(w, "dash_problem.pddl", 4, 16, "'-truck'"));
  EXPECT_TRUE(hasWarning(w, "dash_problem.pddl", 4, 29, "'-goods'"));
  EXPECT_EQ(w.size(), 8u) << joined(w);
  // Negative numbers still lex as numbers; names keep their inner '-'.
  auto d = loadDomain(kLenient + "dash_domain.pddl");
  ASSERT_TRUE(d.isOk()) << d.status().toString();
  ASSERT_NE(d->findPredicate("ready-to-load"), nullptr);
  EXPECT_EQ(d->findPredicate("ready-to-load")->parameters[0].types, (std::vector<std::string>{"goods"}));
  const Action& load = d->actions[0];
  ASSERT_EQ(load.duration.size(), 1u);
  ASSERT_EQ(load.duration[0].value.kind, Expression::Kind::kAdd);
  EXPECT_EQ(load.duration[0].value.operands[1].kind, Expression::Kind::kNumber);
  EXPECT_DOUBLE_EQ(load.duration[0].value.operands[1].number, -1.0);
}

TEST(PddlLeniency, DashBeforeNothingStaysAnError) {
  auto d = parseDomain("(define (domain d) (:types -t))", "x.pddl");
  ASSERT_FALSE(d.isOk());
  EXPECT_NE(d.status().message().find("x.pddl:1:28: expected a name before '-', found '-t'"), std::string::npos)
      << d.status().message();
}

// 4. A type declared twice with two parents (IPC-2006 storage).
TEST(PddlLeniency, TypeDeclaredAgainAddsParents) {
  const auto w = expectSameAsStrict("multiparent_domain.pddl", "multiparent_problem.pddl",
                                    "multiparent_strict_domain.pddl", "multiparent_problem.pddl");
  EXPECT_TRUE(hasWarning(w, "multiparent_domain.pddl", 9, 11,
                         "type 'area' declared again with parent 'surface' (first declared at " + kLenient +
                             "multiparent_domain.pddl:6:31); read as a subtype of 'surface'"));
  EXPECT_TRUE(hasWarning(w, "multiparent_domain.pddl", 11, 11,
                         "type 'bin' declared again with parent 'surface' (first declared at " + kLenient +
                             "multiparent_domain.pddl:10:11); read as a subtype of 'place' and 'surface' "
                             "(multiple inheritance)"));
  EXPECT_EQ(w.size(), 2u) << joined(w);
  auto d = loadDomain(kLenient + "multiparent_domain.pddl");
  ASSERT_TRUE(d.isOk()) << d.status().toString();
  EXPECT_TRUE(d->isSubtype("storearea", "surface"));
  EXPECT_TRUE(d->isSubtype("bin", "place"));
  EXPECT_TRUE(d->isSubtype("bin", "surface"));
  EXPECT_FALSE(d->isSubtype("area", "place"));
  // A bin is matched as a surface (drop) and as a place (stow).
  auto p = loadProblem(kLenient + "multiparent_problem.pddl", *d);
  ASSERT_TRUE(p.isOk()) << p.status().toString();
  auto t = ground(*d, *p);
  ASSERT_TRUE(t.isOk()) << t.status().toString();
  EXPECT_GE(t->findAction("(drop h1 c1 b1 a1)"), 0) << groundSummary(*t);
  EXPECT_GE(t->findAction("(stow h1 c1 b1 a1)"), 0) << groundSummary(*t);
  EXPECT_GE(t->findAction("(drop h1 c1 a1 a1)"), 0) << groundSummary(*t);  // storearea -> area -> surface
  EXPECT_EQ(t->findAction("(stow h1 c1 a1 a1)"), -1) << groundSummary(*t);  // an area is no place
}

TEST(PddlLeniency, CyclesThroughRepeatedTypesStayErrors) {
  auto d = parseDomain("(define (domain d) (:types a - object b - a a - b))", "c.pddl");
  ASSERT_FALSE(d.isOk());
  EXPECT_NE(d.status().message().find("cyclic type hierarchy"), std::string::npos) << d.status().message();
}

// 5. :objects repeating a domain constant with the same type (IPC-2004 compiled domains).
TEST(PddlLeniency, ObjectsRepeatingConstantsOfTheSameType) {
  const auto w = expectSameAsStrict("constants_domain.pddl", "constants_problem.pddl", "constants_domain.pddl",
                                    "constants_strict_problem.pddl");
  EXPECT_TRUE(hasWarning(w, "constants_problem.pddl", 5, 13,
                         "object 'b1' repeats the domain's constant 'b1' (" + kLenient +
                             "constants_domain.pddl:6:15) of the same type batch; read once, as the constant"));
  EXPECT_TRUE(hasWarning(w, "constants_problem.pddl", 5, 19, "object 'b2' repeats the domain's constant 'b2'"));
  EXPECT_EQ(w.size(), 2u) << joined(w);
}

TEST(PddlLeniency, ObjectsRepeatingConstantsOfAnotherTypeStayErrors) {
  auto d = loadDomain(kLenient + "constants_domain.pddl");
  ASSERT_TRUE(d.isOk()) << d.status().toString();
  auto p = loadProblem(kLenient + "constants_wrong_type_problem.pddl", *d);
  ASSERT_FALSE(p.isOk());
  EXPECT_EQ(p.status().code(), StatusCode::kInputError);
  EXPECT_NE(p.status().message().find("constants_wrong_type_problem.pddl:5:16: duplicate definition of object 'b2'"),
            std::string::npos)
      << p.status().message();
  EXPECT_NE(p.status().message().find("constant of type batch"), std::string::npos) << p.status().message();
}

// 6. A function that can never have a value, read only by actions that static facts rule out (IPC-2006 pathways).
TEST(PddlLeniency, UndefinedFunctionReadOnlyByStaticallyImpossibleActions) {
  auto d = loadDomain(kLenient + "undefined_domain.pddl");
  ASSERT_TRUE(d.isOk()) << d.status().toString();
  auto ds = loadDomain(kLenient + "undefined_strict_domain.pddl");
  ASSERT_TRUE(ds.isOk()) << ds.status().toString();
  auto p = loadProblem(kLenient + "undefined_problem.pddl", *d);
  ASSERT_TRUE(p.isOk()) << p.status().toString();
  auto ps = loadProblem(kLenient + "undefined_problem.pddl", *ds);
  ASSERT_TRUE(ps.isOk()) << ps.status().toString();
  auto t = ground(*d, *p);
  ASSERT_TRUE(t.isOk()) << t.status().toString();
  auto ts = ground(*ds, *ps);
  ASSERT_TRUE(ts.isOk()) << ts.status().toString();
  EXPECT_EQ(groundSummary(*t), groundSummary(*ts));
  EXPECT_GE(t->findAction("(choose m1)"), 0) << groundSummary(*t);
  const auto w = matching(t->warnings, "function 'need' has no initial value");
  ASSERT_EQ(w.size(), 1u) << joined(t->warnings);
  EXPECT_EQ(w[0].rfind(kLenient + "undefined_domain.pddl:17:50: ", 0), 0u) << w[0];
  EXPECT_NE(w[0].find("'react'"), std::string::npos) << w[0];
  EXPECT_TRUE(ts->warnings.empty()) << joined(ts->warnings);
}

TEST(PddlLeniency, UndefinedFunctionReadByAPossibleActionStaysAnError) {
  auto d = loadDomain(kLenient + "undefined_domain.pddl");
  ASSERT_TRUE(d.isOk()) << d.status().toString();
  auto p = loadProblem(kLenient + "undefined_real_problem.pddl", *d);
  ASSERT_TRUE(p.isOk()) << p.status().toString();
  auto t = ground(*d, *p);
  ASSERT_FALSE(t.isOk());
  EXPECT_EQ(t.status().code(), StatusCode::kInputError);
  EXPECT_EQ(t.status().message(), kLenient +
                                      "undefined_domain.pddl:17:50: function 'need' has no initial value in the "
                                      "problem, no effect changes it and no semantic attachment declares it (is an "
                                      "attachment missing?)");
}

TEST(PddlLeniency, UndefinedFunctionReadByTheGoalOrMetricStaysAnError) {
  auto d = loadDomain(kLenient + "undefined_domain.pddl");
  ASSERT_TRUE(d.isOk()) << d.status().toString();
  const std::string head = "(define (problem q) (:domain undefined) (:objects m1 m2 - molecule) (:init (possible m1))";
  auto p = parseProblem(head + " (:goal (> (need m1 m2) 0)))", "q.pddl", *d);
  ASSERT_TRUE(p.isOk()) << p.status().toString();
  auto t = ground(*d, *p);
  ASSERT_FALSE(t.isOk());
  EXPECT_NE(t.status().message().find("q.pddl:1:101: function 'need' has no initial value"), std::string::npos)
      << t.status().message();
  p = parseProblem(head + " (:goal (chosen m1)) (:metric minimize (need m1 m2)))", "q.pddl", *d);
  ASSERT_TRUE(p.isOk()) << p.status().toString();
  t = ground(*d, *p);
  ASSERT_FALSE(t.isOk());
  EXPECT_NE(t.status().message().find("function 'need' has no initial value"), std::string::npos)
      << t.status().message();
}

// 7. Plans print times and durations so that they read back as planned.
task::PlanStep durativeStep(double start, double duration) {
  task::PlanStep s;
  s.action = "fly";
  s.args = {"a1", "c1", "c2"};
  s.start = start;
  s.duration = duration;
  s.durative = true;
  return s;
}

TEST(PddlLeniency, FormattedPlanReadsBackAsPlanned) {
  task::PlanResult r;
  r.status = task::PlanStatus::kOptimal;
  r.steps.push_back(durativeStep(0.0, 356.799988));
  r.steps.push_back(durativeStep(356.799988 + 0.01, 356.799988));
  r.steps.push_back(durativeStep(0.1 + 0.2, 20.0));  // sums' rounding noise: still 3 decimals
  const std::string text = task::formatPlan(r, 0.01, false);
  auto plan = parsePlan(text, "plan");
  ASSERT_TRUE(plan.isOk()) << plan.status().toString() << "\n" << text;
  ASSERT_EQ(plan->steps.size(), 3u) << text;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(plan->steps[i].time, r.steps[i].start, 1e-9) << text;
    ASSERT_TRUE(plan->steps[i].has_duration) << text;
    EXPECT_NEAR(plan->steps[i].duration, r.steps[i].duration, 1e-9) << text;
  }
  EXPECT_EQ(text,
            "0.000: (fly a1 c1 c2) [356.799988]\n"
            "356.809988: (fly a1 c1 c2) [356.799988]\n"
            "0.300: (fly a1 c1 c2) [20.000]\n");
  EXPECT_EQ(printPlanNumber(100.0), "100.000");
  EXPECT_EQ(printPlanNumber(100.0005), "100.0005");
  EXPECT_EQ(printPlanNumber(120.002, 4), "120.0020");
  // Found by the plan fuzzer: 20.777777777777779 needs 8 decimals to read
  // back within 1e-9 relative, 20.77777778 only 7; printing is idempotent.
  const std::string once = printPlanNumber(20.777777777777779);
  EXPECT_EQ(once, "20.7777778");
  EXPECT_EQ(printPlanNumber(std::strtod(once.c_str(), nullptr)), once);
  EXPECT_NEAR(std::strtod(once.c_str(), nullptr), 20.777777777777779, 2e-9 * 20.777777777777779);
}

TEST(PddlLeniency, APlanNumberBeyondADoubleIsRefused) {
  // Found by the plan fuzzer: [1e999] read as inf and printed as [inf],
  // which no plan reader takes back.
  auto big = parsePlan("0.000: (goto_region r s c2) [1e999]\n", "big.plan");
  ASSERT_FALSE(big.isOk());
  EXPECT_EQ(big.status().code(), StatusCode::kInputError);
  EXPECT_NE(big.status().message().find("big.plan:1:"), std::string::npos) << big.status().message();
  EXPECT_NE(big.status().message().find("duration"), std::string::npos) << big.status().message();
  auto late = parsePlan("1e400: (goto_region r s c2) [10]\n", "late.plan");
  EXPECT_FALSE(late.isOk());
  auto fine = parsePlan("1e300: (goto_region r s c2) [10]\n", "fine.plan");
  EXPECT_TRUE(fine.isOk()) << fine.status().message();
}

TEST(PddlLeniency, FormattedPlanWithAnInexactDurationValidates) {
  // The zenotravel-like fixture's (= ?duration (distance c1 c2)) is 356.799988:
  // printed as [356.800] the validator would reject it.
  auto d = loadDomain(kLenient + "zeroary_domain.pddl");
  ASSERT_TRUE(d.isOk()) << d.status().toString();
  auto p = loadProblem(kLenient + "zeroary_problem.pddl", *d);
  ASSERT_TRUE(p.isOk()) << p.status().toString();
  task::PlanResult r;
  r.status = task::PlanStatus::kOptimal;
  r.steps.push_back(durativeStep(0.0, 356.799988));
  const std::string text = task::formatPlan(r, 0.01, false);
  auto plan = parsePlan(text, "plan");
  ASSERT_TRUE(plan.isOk()) << plan.status().toString() << "\n" << text;
  auto report = task::validatePlan(*d, *p, *plan);
  ASSERT_TRUE(report.isOk()) << report.status().toString();
  EXPECT_TRUE(report->valid) << report->reason << "\n" << text;
}

}  // namespace
}  // namespace pddl
}  // namespace mptp
