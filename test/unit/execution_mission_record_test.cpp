// The mission record a restarted executor resumes from
// (execution/mission_record.h), and PlanExecutor::restore.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "mptp/execution/mission_record.h"
#include "mptp/execution/plan_executor.h"

using namespace mptp;
using execution::MissionRecord;

namespace {

std::string scratchDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("mptp_mission_record_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(d);
  return d.string();
}

}  // namespace

TEST(MissionRecord, RoundTripsEveryField) {
  MissionRecord r;
  r.mission_id = "mission-1798-42";
  r.goal_regions = {"c3", "c4"};
  r.cost_mode = "mptp";
  r.achieved_facts = {"(collected c3)", "(reached l)"};
  r.steps_executed = 3;
  r.replans = 2;
  r.collisions = 1;
  r.restarts = 1;
  r.finished = true;
  r.status = 0;
  r.message = "all 3 steps done: \"quoted\", colon: yes";
  const std::string dir = scratchDir("roundtrip") + "/nested/folder";
  auto path = execution::missionRecordPath(dir, r.mission_id);
  ASSERT_TRUE(path.isOk());
  ASSERT_TRUE(execution::saveMissionRecord(*path, r).isOk()) << "the folder is created";
  auto back = execution::loadMissionRecord(*path);
  ASSERT_TRUE(back.isOk()) << back.status().message();
  EXPECT_EQ(back->mission_id, r.mission_id);
  EXPECT_EQ(back->goal_regions, r.goal_regions);
  EXPECT_EQ(back->cost_mode, r.cost_mode);
  EXPECT_EQ(back->achieved_facts, r.achieved_facts);
  EXPECT_EQ(back->steps_executed, 3);
  EXPECT_EQ(back->replans, 2);
  EXPECT_EQ(back->collisions, 1);
  EXPECT_EQ(back->restarts, 1);
  EXPECT_TRUE(back->finished);
  EXPECT_EQ(back->status, 0);
  EXPECT_EQ(back->message, r.message);
  EXPECT_FALSE(std::filesystem::exists(*path + ".tmp")) << "the temporary file is renamed over the record";
  // Rewritten: the new values replace the old.
  r.steps_executed = 4;
  ASSERT_TRUE(execution::saveMissionRecord(*path, r).isOk());
  EXPECT_EQ(execution::loadMissionRecord(*path)->steps_executed, 4);
  EXPECT_TRUE(execution::sameMission(*back, {"c3", "c4"}, "mptp"));
  EXPECT_FALSE(execution::sameMission(*back, {"c4", "c3"}, "mptp"));
  EXPECT_FALSE(execution::sameMission(*back, {"c3", "c4"}, "petlon"));
}

TEST(MissionRecord, PathsStayInTheirFolder) {
  auto p = execution::missionRecordPath("/tmp/m", "../../etc/passwd");
  ASSERT_TRUE(p.isOk());
  EXPECT_EQ(std::filesystem::path(*p).parent_path(), std::filesystem::path("/tmp/m"));
  EXPECT_EQ(std::filesystem::path(*p).filename(), ".._.._etc_passwd.yaml");
  auto dots = execution::missionRecordPath("/tmp/m", "..");
  ASSERT_TRUE(dots.isOk());
  EXPECT_EQ(std::filesystem::path(*dots).parent_path(), std::filesystem::path("/tmp/m"));
  EXPECT_EQ(execution::missionRecordPath("/tmp/m", "").status().code(), StatusCode::kInputError);
}

TEST(MissionRecord, AMissingRecordIsNotFoundAndABrokenOneSaysWhere) {
  const std::string dir = scratchDir("broken");
  std::filesystem::create_directories(dir);
  EXPECT_EQ(execution::loadMissionRecord(dir + "/none.yaml").status().code(), StatusCode::kNotFound);
  const std::string path = dir + "/broken.yaml";
  {
    std::ofstream f(path);
    f << "mission_id: m\ngoal_regions: [c3]\ncost_mode: \"\"\nachieved_facts: []\nsteps_executed: many\n"
         "replans: 0\ncollisions: 0\nfinished: false\nstatus: -1\nmessage: \"\"\n";
  }
  auto r = execution::loadMissionRecord(path);
  ASSERT_FALSE(r.isOk());
  EXPECT_EQ(r.status().code(), StatusCode::kInputError);
  EXPECT_NE(r.status().message().find(path), std::string::npos) << r.status().message();
  EXPECT_NE(r.status().message().find("steps_executed"), std::string::npos) << r.status().message();
  {
    std::ofstream f(path);
    f << "mission_id: m\n";
  }
  auto missing = execution::loadMissionRecord(path);
  ASSERT_FALSE(missing.isOk());
  EXPECT_NE(missing.status().message().find("missing 'goal_regions'"), std::string::npos) << missing.status().message();
}

TEST(PlanExecutor, ARestoredExecutorGoesOnFromTheRecordedProgress) {
  execution::PlanExecutor ex;
  ex.restore({"(collected c3)"}, 2, 1, 0);
  EXPECT_EQ(ex.achievedFacts(), std::vector<std::string>{"(collected c3)"});
  EXPECT_EQ(ex.stepsExecuted(), 2);
  EXPECT_EQ(ex.replans(), 1);
  ASSERT_FALSE(ex.events().empty());
  EXPECT_EQ(ex.events().front().rfind("resumed after 2 steps", 0), 0u) << ex.events().front();
  // The rest of the mission adds to what was restored.
  const execution::ExecutionStep collect{"collect_document", {"r", "c4"}, 1.0, {}, {}};
  ASSERT_TRUE(ex.setPlan({collect}, Eigen::Vector3d(0, 0, 0), 0.0).isOk());
  execution::ExecutorTick t;
  for (double now = 0.1; now < 10.0 && t.status != execution::ExecutorTick::Status::kDone; now += 0.1)
    t = ex.tick(Eigen::Vector3d(0, 0, 0), 0.1, now, false);
  ASSERT_EQ(t.status, execution::ExecutorTick::Status::kDone);
  EXPECT_EQ(ex.achievedFacts(), (std::vector<std::string>{"(collected c3)", "(collected c4)"}));
  EXPECT_EQ(ex.stepsExecuted(), 3);
}
