// Shared by the plan-service rostests (planning_services, crash_tolerance):
// a blocking call of a PlanTask service, a plan's text, the independent
// validator's check of a returned plan, and plan equality.
#ifndef MPTP_TEST_ROS_PLAN_CHECKS_H
#define MPTP_TEST_ROS_PLAN_CHECKS_H

#include <gtest/gtest.h>
#include <mptp/PlanTask.h>
#include <ros/ros.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "mptp/pddl/parser.h"
#include "mptp/pddl/plan.h"
#include "mptp/task/attachment_config.h"
#include "mptp/task/plan_validator.h"

namespace mptp_test {

inline const std::string kRoot = MPTP_SOURCE_DIR;

inline mptp::PlanTask::Response call(const std::string& service, mptp::PlanTask::Request req) {
  EXPECT_TRUE(ros::service::waitForService(service, ros::Duration(120.0))) << service;
  mptp::PlanTask srv;
  srv.request = req;
  EXPECT_TRUE(ros::service::call(service, srv)) << service;
  return srv.response;
}

inline std::string planText(const mptp::TaskMotionPlan& plan) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(3);
  for (const auto& s : plan.steps) {
    os << s.start << ": (" << s.action;
    for (const auto& a : s.arguments) os << " " << a;
    os << ") [" << s.duration << "]\n";
  }
  return os.str();
}

/// Validates a returned plan with the independent validator, replaying it
/// through a fresh in-process belief_prm attachment.
inline void expectValid(const std::string& world, const std::string& domain_path, const std::string& problem_path,
                 const mptp::TaskMotionPlan& plan, const std::string& cost_mode = "") {
  auto domain = mptp::pddl::loadDomain(kRoot + "/" + domain_path);
  ASSERT_TRUE(domain.isOk());
  auto problem = mptp::pddl::loadProblem(kRoot + "/" + problem_path, *domain);
  ASSERT_TRUE(problem.isOk());
  std::vector<std::string> overrides{"world_file=" + kRoot + "/config/worlds/" + world + ".yaml"};
  if (!cost_mode.empty()) overrides.push_back("cost_mode=" + cost_mode);
  auto att = mptp::task::makeAttachment("belief_prm", kRoot + "/config/belief_prm.yaml", overrides);
  ASSERT_TRUE(att.isOk()) << att.status().message();
  auto p = mptp::pddl::parsePlan(planText(plan), "returned plan");
  ASSERT_TRUE(p.isOk()) << p.status().message();
  mptp::task::ValidatorOptions vo;
  vo.attachment = att->get();
  vo.initial_context = (*att)->initialContext();
  auto report = mptp::task::validatePlan(*domain, *problem, *p, vo);
  ASSERT_TRUE(report.isOk()) << report.status().message();
  EXPECT_TRUE(report->valid) << report->reason << "\n" << planText(plan);
  EXPECT_NEAR(report->metric, plan.total_cost, 1e-6 * std::max(1.0, plan.total_cost));
}

inline void expectSamePlan(const mptp::TaskMotionPlan& a, const mptp::TaskMotionPlan& b) {
  ASSERT_EQ(a.steps.size(), b.steps.size());
  EXPECT_EQ(a.total_cost, b.total_cost);
  for (size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].action, b.steps[i].action);
    EXPECT_EQ(a.steps[i].arguments, b.steps[i].arguments);
    EXPECT_EQ(a.steps[i].start, b.steps[i].start);
    EXPECT_EQ(a.steps[i].cost, b.steps[i].cost) << i;
    EXPECT_EQ(a.steps[i].path.size(), b.steps[i].path.size());
  }
}

inline mptp::PlanTask::Request problemRequest(const std::string& problem) {
  mptp::PlanTask::Request r;
  r.problem_path = problem;
  return r;
}

}  // namespace mptp_test

#endif  // MPTP_TEST_ROS_PLAN_CHECKS_H
