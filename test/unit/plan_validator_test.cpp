// The validator accepts known-good plans and rejects every kind of bad plan;
// replay through the `table` attachment recomputes the metric.
#include <gtest/gtest.h>

#include <string>

#include "mptp/pddl/parser.h"
#include "mptp/pddl/plan.h"
#include "mptp/task/plan_validator.h"
#include "mptp/task/table_attachment.h"

namespace mptp {
namespace task {
namespace {

const std::string kData = std::string(MPTP_SOURCE_DIR) + "/test/data/pddl/";
const std::string kOffice = std::string(MPTP_SOURCE_DIR) + "/pddl/office/domain.pddl";

class OfficeValidation : public ::testing::Test {
 protected:
  void SetUp() override {
    auto d = pddl::loadDomain(kOffice);
    ASSERT_TRUE(d.isOk()) << d.status().toString();
    domain_ = *d;
    auto p = pddl::loadProblem(kData + "office_small.pddl", domain_);
    ASSERT_TRUE(p.isOk()) << p.status().toString();
    problem_ = *p;
    ASSERT_TRUE(table_.configureFromFile(kData + "office_small_table.yaml").isOk());
    options_.attachment = &table_;
  }

  ValidationReport validate(const std::string& plan_text) {
    auto plan = pddl::parsePlan(plan_text, "test.plan");
    EXPECT_TRUE(plan.isOk()) << plan.status().toString();
    auto r = validatePlan(domain_, problem_, *plan, options_);
    EXPECT_TRUE(r.isOk()) << r.status().toString();
    return r.isOk() ? *r : ValidationReport{};
  }

  pddl::Domain domain_;
  pddl::Problem problem_;
  TableAttachment table_;
  ValidatorOptions options_;
};

const char* kGood =
    "; known-good\n"
    "0.000: (goto_region r s c2) [100.000]\n"
    "100.001: (collect_document r c2) [20.000]\n"
    "120.002: (goto_lift r c2 l) [100.000]\n";

TEST_F(OfficeValidation, AcceptsGoodPlanWithTheMetricTheTableImplies) {
  const ValidationReport r = validate(kGood);
  EXPECT_TRUE(r.valid) << r.reason;
  ASSERT_TRUE(r.has_metric);
  const double expected = *table_.cost("s", "c2") + 4.0 + *table_.cost("c2", "l");
  EXPECT_DOUBLE_EQ(r.metric, expected);
  EXPECT_NEAR(r.makespan, 220.002, 1e-9);
  ASSERT_EQ(r.steps.size(), 3u);
  EXPECT_TRUE(r.steps[0].attachment_called);
  EXPECT_DOUBLE_EQ(r.steps[0].indirect_values.at("external"), *table_.cost("s", "c2"));
  EXPECT_FALSE(r.steps[1].attachment_called);  // collect_document sets no trigger
}

TEST_F(OfficeValidation, ReplayFollowsTheTableNotThePlan) {
  // Same structure, different table: the metric changes with the table.
  YAML::Node cfg = YAML::Load("{costs: {s: {c2: 1}, c2: {l: 2}}}");
  ASSERT_TRUE(table_.configure(cfg, "inline").isOk());
  const ValidationReport r = validate(kGood);
  EXPECT_TRUE(r.valid) << r.reason;
  EXPECT_DOUBLE_EQ(r.metric, 1 + 4 + 2);
}

TEST_F(OfficeValidation, RejectsSwappedSteps) {
  const ValidationReport r = validate(
      "0.000: (goto_region r s c2) [100.000]\n"
      "100.001: (goto_lift r c2 l) [100.000]\n"
      "200.002: (collect_document r c2) [20.000]\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failed_step, 1);
  EXPECT_NE(r.reason.find("at start condition fails"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("(= (pending) 0)"), std::string::npos) << r.reason;
}

TEST_F(OfficeValidation, RejectsWrongPrecondition) {
  const ValidationReport r = validate("0.000: (collect_document r c2) [20.000]\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failed_step, 0);
  EXPECT_NE(r.reason.find("(robot_in r c2) does not hold"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("test.plan:1:1"), std::string::npos) << r.reason;
}

TEST_F(OfficeValidation, RejectsBrokenOverAllCondition) {
  const ValidationReport r = validate(
      "0.000: (goto_region r s c2) [100.000]\n"
      "100.001: (collect_document r c2) [20.000]\n"
      "110.000: (goto_region r c2 c1) [100.000]\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failed_step, 1);
  EXPECT_NE(r.reason.find("over all condition is violated at time 110.000"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("(robot_in r c2)"), std::string::npos) << r.reason;
}

TEST_F(OfficeValidation, RejectsOverlappingMutexActions) {
  const ValidationReport r = validate(
      "0.000: (goto_region r s c1) [100.000]\n"
      "0.000: (goto_region r s c2) [100.000]\n");
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.reason.find("are mutex at time 0.000"), std::string::npos) << r.reason;
}

TEST_F(OfficeValidation, HappeningsWithinEpsilonAreSimultaneous) {
  // collect starts 0.0005 after goto_region ends: closer than epsilon, so it
  // reads (robot_in r c2) while goto_region's end adds it.
  ValidationReport r = validate(
      "0.000: (goto_region r s c2) [100.000]\n"
      "100.0005: (collect_document r c2) [20.000]\n");
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.reason.find("mutex"), std::string::npos) << r.reason;
  // Exactly epsilon apart is not simultaneous.
  r = validate(
      "0.000: (goto_region r s c2) [100.000]\n"
      "100.001: (collect_document r c2) [20.000]\n"
      "120.002: (goto_lift r c2 l) [100.000]\n");
  EXPECT_TRUE(r.valid) << r.reason;
  // A coarser epsilon turns the same plan into a mutex violation.
  options_.epsilon = 0.01;
  r = validate(kGood);
  EXPECT_FALSE(r.valid);
}

TEST_F(OfficeValidation, RejectsWrongDuration) {
  const ValidationReport r = validate("0.000: (goto_region r s c2) [50.000]\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failed_step, 0);
  EXPECT_NE(r.reason.find("duration 50.000 violates (= ?duration 100)"), std::string::npos) << r.reason;
}

TEST_F(OfficeValidation, RejectsUnmetGoal) {
  const ValidationReport r = validate(
      "0.000: (goto_region r s c2) [100.000]\n"
      "100.001: (collect_document r c2) [20.000]\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failed_step, -1);
  EXPECT_NE(r.reason.find("goal not satisfied"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("(reached l)"), std::string::npos) << r.reason;
}

TEST_F(OfficeValidation, RejectsUnknownActionsObjectsAndMissingDurations) {
  EXPECT_NE(validate("0.000: (fly r s c2) [1.000]\n").reason.find("unknown action 'fly'"), std::string::npos);
  EXPECT_NE(validate("0.000: (goto_region r s c9) [100.000]\n").reason.find("unknown object 'c9'"), std::string::npos);
  EXPECT_NE(validate("0.000: (goto_region r s c2)\n").reason.find("without a [duration]"), std::string::npos);
  EXPECT_NE(validate("0.000: (goto_region r s l) [100.000]\n").reason.find("wrong type"), std::string::npos);
}

TEST_F(OfficeValidation, InfeasibleVerdictRejectsThePlan) {
  YAML::Node cfg = YAML::Load("{costs: {s: {c2: 1}, c2: {l: 2}}, infeasible: [[c2, l]]}");
  ASSERT_TRUE(table_.configure(cfg, "inline").isOk());
  const ValidationReport r = validate(kGood);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failed_step, 2);
  EXPECT_NE(r.reason.find("infeasible"), std::string::npos) << r.reason;
}

TEST_F(OfficeValidation, MissingTablePairIsAnInputError) {
  YAML::Node cfg = YAML::Load("{costs: {s: {c2: 1}}}");
  ASSERT_TRUE(table_.configure(cfg, "costs.yaml").isOk());
  auto plan = pddl::parsePlan(kGood, "test.plan");
  ASSERT_TRUE(plan.isOk());
  auto r = validatePlan(domain_, problem_, *plan, options_);
  ASSERT_FALSE(r.isOk());
  EXPECT_EQ(r.status().code(), StatusCode::kNotFound);
  EXPECT_NE(r.status().message().find("(c2, l)"), std::string::npos) << r.status().message();
  EXPECT_NE(r.status().message().find("costs.yaml"), std::string::npos) << r.status().message();
}

TEST_F(OfficeValidation, WithoutAttachmentTheTriggersAreUndefined) {
  options_.attachment = nullptr;
  const ValidationReport r = validate(kGood);
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.reason.find("--attachment"), std::string::npos) << r.reason;
}

// Numeric features without attachments: duration inequalities, ?duration in
// effects, scale-up/down, a classical action, total-time in the metric.
class TemporalValidation : public ::testing::Test {
 protected:
  void SetUp() override {
    auto d = pddl::loadDomain(kData + "temporal_domain.pddl");
    ASSERT_TRUE(d.isOk()) << d.status().toString();
    domain_ = *d;
    auto p = pddl::loadProblem(kData + "temporal_problem.pddl", domain_);
    ASSERT_TRUE(p.isOk()) << p.status().toString();
    problem_ = *p;
  }
  ValidationReport validate(const std::string& text) {
    auto plan = pddl::parsePlan(text, "t.plan");
    EXPECT_TRUE(plan.isOk()) << plan.status().toString();
    auto r = validatePlan(domain_, problem_, *plan);
    EXPECT_TRUE(r.isOk()) << r.status().toString();
    return r.isOk() ? *r : ValidationReport{};
  }
  pddl::Domain domain_;
  pddl::Problem problem_;
};

TEST_F(TemporalValidation, AcceptsGoodPlanAndComputesMetric) {
  const ValidationReport r = validate(
      "0.000: (drive t1 base c1) [6.000]\n"
      "6.001: (serve t1 c1) [5.000]\n"
      "11.002: (drive t1 c1 c2) [3.000]\n"
      "14.003: (serve t1 c2) [5.000]\n");
  EXPECT_TRUE(r.valid) << r.reason;
  // total = (6 + 10 - 1) + (3 + 4.5 - 1) = 21.5; metric = 2 * 19.003 + 21.5.
  EXPECT_NEAR(r.metric, 2 * 19.003 + 21.5, 1e-9);
}

TEST_F(TemporalValidation, RejectsDurationOutsideInequalities) {
  ValidationReport r = validate("0.000: (drive t1 base c1) [4.000]\n");
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.reason.find("violates (>= ?duration (/ (dist base c1) (speed t1))) = 5"), std::string::npos) << r.reason;
  r = validate("0.000: (drive t1 base c1) [10.500]\n");
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.reason.find("violates (<= ?duration"), std::string::npos) << r.reason;
}

TEST_F(TemporalValidation, ClassicalActionPrecondition) {
  // refuel needs (< (energy t1) 50): 40 < 50 holds at base.
  ValidationReport r = validate("0.000: (refuel t1)\n");
  EXPECT_FALSE(r.valid);  // goal unmet, but the step itself applies
  EXPECT_EQ(r.failed_step, -1);
  // 40 -> 50 after the first refuel, so the second one is not applicable.
  r = validate("0.000: (refuel t1)\n1.000: (refuel t1)\n");
  EXPECT_EQ(r.failed_step, 1);
  EXPECT_NE(r.reason.find("(< (energy t1) 50) does not hold (50 < 50)"), std::string::npos) << r.reason;
}

}  // namespace
}  // namespace task
}  // namespace mptp

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
