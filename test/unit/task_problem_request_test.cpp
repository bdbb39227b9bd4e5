// Problems asked for by goal regions, as the plan service builds them.
#include <gtest/gtest.h>

#include "mptp/pddl/grounding.h"
#include "mptp/pddl/parser.h"
#include "mptp/task/problem_generator.h"

using namespace mptp;

namespace {
const std::string kRoot = MPTP_SOURCE_DIR;
world::World load(const std::string& name) {
  auto w = world::World::load(kRoot + "/config/worlds/" + name + ".yaml");
  EXPECT_TRUE(w.isOk());
  return std::move(w).value();
}
pddl::Problem parse(const std::string& domain_name, const std::string& text) {
  auto d = pddl::loadDomain(kRoot + "/pddl/" + domain_name + "/domain.pddl");
  EXPECT_TRUE(d.isOk());
  auto p = pddl::parseProblem(text, "request.pddl", *d);
  EXPECT_TRUE(p.isOk()) << p.status().message() << "\n" << text;
  return std::move(p).value();
}
}  // namespace

TEST(ProblemRequest, OfficeFromAGivenRegionWithAchievedFacts) {
  const auto w = load("office");
  task::ProblemRequest req;
  req.goal_regions = {"c3", "c6"};
  req.start_region = "c3";
  req.achieved = {"(collected c3)"};
  auto text = task::makeProblem(w, "office.yaml", req);
  ASSERT_TRUE(text.isOk()) << text.status().message();
  EXPECT_NE(text->find("(robot_in r c3)"), std::string::npos);
  EXPECT_NE(text->find("(collected c3)"), std::string::npos);
  EXPECT_NE(text->find("(= (pending) 1)"), std::string::npos);
  EXPECT_NE(text->find("(= (get c3) 0)"), std::string::npos);
  EXPECT_NE(text->find("(= (get c6) 1)"), std::string::npos);
  (void)parse("office", *text);
}

TEST(ProblemRequest, CorridorRoomsAndErrors) {
  const auto w = load("corridor");
  task::ProblemRequest req;
  req.goal_regions = {"r2", "r3"};
  auto text = task::makeProblem(w, "corridor.yaml", req);
  ASSERT_TRUE(text.isOk()) << text.status().message();
  (void)parse("corridor", *text);
  req.goal_regions = {"r42"};
  auto bad = task::makeProblem(w, "corridor.yaml", req);
  ASSERT_FALSE(bad.isOk());
  EXPECT_EQ(bad.status().code(), StatusCode::kNotFound);
  EXPECT_NE(bad.status().message().find("unknown region 'r42'"), std::string::npos);
  req.goal_regions = {"r2"};
  req.achieved = {"(flying pigs)"};
  EXPECT_FALSE(task::makeProblem(w, "corridor.yaml", req).isOk());
}
