// Grounding counts on small domains, checked by hand.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>

#include "mptp/pddl/grounding.h"
#include "mptp/pddl/parser.h"

namespace mptp {
namespace pddl {
namespace {

const std::string kData = std::string(MPTP_SOURCE_DIR) + "/test/data/pddl/";
const std::string kOffice = std::string(MPTP_SOURCE_DIR) + "/pddl/office/domain.pddl";

GroundingOptions tableOptions() {
  GroundingOptions o;
  o.indirect_functions = {"external", "bound"};
  o.trigger_functions = {"triggered", "expanded"};
  return o;
}

TEST(PddlGrounding, TinyDomainCountsByHand) {
  auto d = loadDomain(kData + "tiny_domain.pddl");
  ASSERT_TRUE(d.isOk()) << d.status().toString();
  auto p = loadProblem(kData + "tiny_problem.pddl", *d);
  ASSERT_TRUE(p.isOk()) << p.status().toString();
  auto t = ground(*d, *p);
  ASSERT_TRUE(t.isOk()) << t.status().toString();
  // move: 4 x 4 = 16 bindings, 4 have a static (link ?a ?b); light: 3 rooms.
  EXPECT_EQ(t->stats.candidate_actions, 19u);
  EXPECT_EQ(t->stats.static_pruned, 12u);
  // light r3: (at r3) is unreachable (r3 has no link).
  EXPECT_EQ(t->stats.unreachable_pruned, 1u);
  EXPECT_EQ(t->actions.size(), 6u);
  // at r1, at h, at r2, lit r1, lit r2; link is static and vanishes.
  EXPECT_EQ(t->facts.size(), 5u);
  EXPECT_EQ(t->findFact("(link r1 h)"), -1);
  EXPECT_EQ(t->findFact("(at r3)"), -1);
  EXPECT_GE(t->findFact("(lit r2)"), 0);
  // Only (fuel) is a variable: (cost ?a ?b) is static and folded into constants.
  ASSERT_EQ(t->variables.size(), 1u);
  EXPECT_EQ(t->variables[0].toString(), "(fuel)");
  EXPECT_DOUBLE_EQ(t->initial_values[0], 10.0);
  const int mv = t->findAction("(move h r2)");
  ASSERT_GE(mv, 0);
  const GroundAction& a = t->actions[static_cast<std::size_t>(mv)];
  ASSERT_EQ(a.start_effects.numeric.size(), 1u);
  EXPECT_TRUE(a.start_effects.numeric[0].value.isConstant());
  EXPECT_DOUBLE_EQ(a.start_effects.numeric[0].value.evaluate(t->initial_values), 3.0);
  ASSERT_EQ(a.at_start.numeric.size(), 1u);  // (>= (fuel) 3)
  EXPECT_EQ(a.at_start.positive.size(), 1u);  // (at h); link and equality are static
  EXPECT_EQ(t->findAction("(move r1 r2)"), -1);
  // Goal: (lit r2), (not (at r1)), (>= (fuel) 1).
  EXPECT_EQ(t->goal.positive.size(), 1u);
  EXPECT_EQ(t->goal.negative.size(), 1u);
  EXPECT_EQ(t->goal.numeric.size(), 1u);
  EXPECT_TRUE(t->goal_relaxed_reachable);
  EXPECT_TRUE(t->metric.present);
  EXPECT_FALSE(t->metric.minimize);
}

TEST(PddlGrounding, WithoutPruningKeepsEveryStaticallyValidAction) {
  auto d = loadDomain(kData + "tiny_domain.pddl");
  auto p = loadProblem(kData + "tiny_problem.pddl", *d);
  ASSERT_TRUE(p.isOk());
  GroundingOptions o;
  o.prune_unreachable = false;
  auto t = ground(*d, *p, o);
  ASSERT_TRUE(t.isOk());
  EXPECT_EQ(t->actions.size(), 7u);
  EXPECT_EQ(t->stats.unreachable_pruned, 0u);
}

TEST(PddlGrounding, OfficeSmallCountsAndAttachmentData) {
  auto d = loadDomain(kOffice);
  ASSERT_TRUE(d.isOk()) << d.status().toString();
  auto p = loadProblem(kData + "office_small.pddl", *d);
  ASSERT_TRUE(p.isOk()) << p.status().toString();
  auto t = ground(*d, *p, tableOptions());
  ASSERT_TRUE(t.isOk()) << t.status().toString();
  // goto_region: from in {s,c1,c2,l} x to in {c1,c2} = 8, minus from = to: 6.
  // collect_document: c1, c2; (get c1) = 0 prunes c1: 1.
  // goto_lift: from in {s,c1,c2,l} x to = l: 4, minus from = to: 3.
  EXPECT_EQ(t->stats.candidate_actions, 14u);
  EXPECT_EQ(t->stats.static_pruned, 4u);
  EXPECT_EQ(t->stats.unreachable_pruned, 0u);
  EXPECT_EQ(t->actions.size(), 10u);
  // robot_in x 4, free, collected c2, reached l.
  EXPECT_EQ(t->facts.size(), 7u);
  const int g = t->findAction("(goto_region r s c2)");
  ASSERT_GE(g, 0);
  const GroundAction& go = t->actions[static_cast<std::size_t>(g)];
  EXPECT_TRUE(go.durative);
  EXPECT_TRUE(go.uses_attachment);
  ASSERT_EQ(go.trigger_vars.size(), 1u);
  const NumericVariable& trig = t->variables[static_cast<std::size_t>(go.trigger_vars[0])];
  EXPECT_EQ(trig.toString(), "(triggered s c2)");
  EXPECT_EQ(trig.role, VariableRole::kTrigger);
  EXPECT_DOUBLE_EQ(t->initial_values[static_cast<std::size_t>(go.trigger_vars[0])], 0.0);
  const int ext = t->findVariable("(external)");
  ASSERT_GE(ext, 0);
  EXPECT_EQ(t->variables[static_cast<std::size_t>(ext)].role, VariableRole::kIndirect);
  int uses = 0;
  for (const auto& ne : go.end_effects.numeric) uses += ne.uses_indirect ? 1 : 0;
  EXPECT_EQ(uses, 2);  // act-cost += external, goal-trace += bound
  ASSERT_EQ(go.duration.size(), 1u);
  EXPECT_DOUBLE_EQ(go.duration[0].value.evaluate(t->initial_values), 100.0);
  const int c = t->findAction("(collect_document r c2)");
  ASSERT_GE(c, 0);
  EXPECT_FALSE(t->actions[static_cast<std::size_t>(c)].uses_attachment);
  EXPECT_TRUE(t->actions[static_cast<std::size_t>(c)].trigger_vars.empty());
  EXPECT_EQ(t->findAction("(collect_document r c1)"), -1);
  EXPECT_EQ(t->actions[static_cast<std::size_t>(c)].over_all.positive.size(), 1u);
}

TEST(PddlGrounding, UndeclaredAttachmentFunctionIsAnErrorNotAPrune) {
  auto d = loadDomain(kOffice);
  auto p = loadProblem(kData + "office_small.pddl", *d);
  ASSERT_TRUE(p.isOk());
  auto t = ground(*d, *p);  // no attachment: (external) can never have a value
  ASSERT_FALSE(t.isOk());
  EXPECT_NE(t.status().message().find("function 'external' has no initial value"), std::string::npos)
      << t.status().message();
  EXPECT_NE(t.status().message().find("domain.pddl:"), std::string::npos);
}

TEST(PddlGrounding, NumericExpressionsEvaluate) {
  auto d = loadDomain(kData + "temporal_domain.pddl");
  ASSERT_TRUE(d.isOk()) << d.status().toString();
  auto p = loadProblem(kData + "temporal_problem.pddl", *d);
  ASSERT_TRUE(p.isOk()) << p.status().toString();
  auto t = ground(*d, *p);
  ASSERT_TRUE(t.isOk()) << t.status().toString();
  const int a = t->findAction("(drive t1 c1 c2)");
  ASSERT_GE(a, 0);
  const GroundAction& drive = t->actions[static_cast<std::size_t>(a)];
  ASSERT_EQ(drive.duration.size(), 2u);
  EXPECT_DOUBLE_EQ(drive.duration[0].value.evaluate(t->initial_values), 2.25);  // 4.5 / 2
  EXPECT_DOUBLE_EQ(drive.duration[1].value.evaluate(t->initial_values), 4.5);
  // (increase (total) (+ ?duration (- (dist c1 c2) 1))) with ?duration = 3 -> 6.5
  bool found = false;
  for (const auto& ne : drive.end_effects.numeric) {
    if (t->variables[static_cast<std::size_t>(ne.var)].toString() == "(total)") {
      EXPECT_DOUBLE_EQ(ne.value.evaluate(t->initial_values, 3.0), 6.5);
      found = true;
    }
  }
  EXPECT_TRUE(found);
  // Metric (+ (* 2 (total-time)) (total)) with total-time 10 and total 0.
  EXPECT_DOUBLE_EQ(t->metric.expression.evaluate(t->initial_values, 0.0, 10.0), 20.0);
  // drive from a place to itself is grounded (no equality precondition), serve
  // needs a truck in a city: serve t1 c1, serve t1 c2; refuel t1.
  EXPECT_GE(t->findAction("(serve t1 c2)"), 0);
  EXPECT_GE(t->findAction("(refuel t1)"), 0);
}


TEST(PddlGrounding, MemoryLimitAndDeadlineStopGroundingWithWhatAndHowMuch) {
  // One action over 5 objects of 40: 102,400,000 bindings. In the first
  // domain no static fact rules one out (the count is known up front); in
  // the second a static (ok ?a) could, so the estimate is extrapolated from
  // the share enumerated when the limit is reached.
  const auto domain_text = [](bool with_static) {
    return std::string("(define (domain wide) (:requirements :strips :typing) (:types thing)\n"
                       "  (:predicates (done ?a ?b ?c ?d ?e - thing) (free) (ok ?a - thing))\n"
                       "  (:action act :parameters (?a ?b ?c ?d ?e - thing) :precondition (and (free)") +
           (with_static ? " (ok ?e)" : "") + ")\n    :effect (done ?a ?b ?c ?d ?e)))\n";
  };
  std::string objs, oks;
  for (int i = 0; i < 40; ++i) {
    objs += " o" + std::to_string(i);
    oks += " (ok o" + std::to_string(i) + ")";
  }
  const std::string problem_text = "(define (problem p) (:domain wide) (:objects" + objs + " - thing) (:init (free)" +
                                   oks + ") (:goal (done o0 o1 o2 o3 o4)))";
  for (bool with_static : {false, true}) {
    auto d = parseDomain(domain_text(with_static), "wide.pddl");
    ASSERT_TRUE(d.isOk()) << d.status().toString();
    auto p = parseProblem(problem_text, "wide-p.pddl", *d);
    ASSERT_TRUE(p.isOk()) << p.status().toString();
    GroundingOptions limited;
    limited.memory_limit_mb = 8;
    auto t = ground(*d, *p, limited);
    ASSERT_FALSE(t.isOk());
    EXPECT_EQ(t.status().code(), StatusCode::kMemoryLimit);
    const std::string& m = t.status().message();
    EXPECT_NE(m.find("memory limit of 8 MB"), std::string::npos) << m;
    if (with_static) {
      EXPECT_NE(m.find("102400000 parameter bindings of action 'act'"), std::string::npos) << m;
      EXPECT_NE(m.find("needs at least"), std::string::npos) << m;
    } else {
      EXPECT_NE(m.find("action 'act' has 102400000 parameter bindings, none ruled out"), std::string::npos) << m;
    }
    GroundingOptions late;
    late.deadline = std::chrono::steady_clock::now();
    t = ground(*d, *p, late);
    ASSERT_FALSE(t.isOk());
    EXPECT_EQ(t.status().code(), StatusCode::kTimeLimit);
    EXPECT_NE(t.status().message().find("action 'act'"), std::string::npos) << t.status().message();
  }
  // The shipped office problem grounds under a small limit.
  auto od = loadDomain(kOffice);
  ASSERT_TRUE(od.isOk());
  auto op = loadProblem(kData + "office_small.pddl", *od);
  ASSERT_TRUE(op.isOk());
  GroundingOptions office = tableOptions();
  office.memory_limit_mb = 8;
  office.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  EXPECT_TRUE(ground(*od, *op, office).isOk());
}

}  // namespace
}  // namespace pddl
}  // namespace mptp

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
