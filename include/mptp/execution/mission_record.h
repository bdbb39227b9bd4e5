/**
 * @file mission_record.h
 * @brief What an executor has done of a mission, kept on disc as it runs
 *        so that a restarted executor resumes instead of starting over: the
 *        mission's identity (id, goal regions, cost mode), the facts achieved,
 *        the counters, and, once it has ended, its outcome. Written atomically
 *        (a temporary file renamed over the old one), so a crash mid-write
 *        leaves the previous record.
 */
#ifndef MPTP_EXECUTION_MISSION_RECORD_H
#define MPTP_EXECUTION_MISSION_RECORD_H

#include <string>
#include <vector>

#include "mptp/common/status.h"

namespace mptp {
namespace execution {

struct MissionRecord {
  std::string mission_id;                  ///< chosen by the client; the same for a re-sent goal
  std::vector<std::string> goal_regions;
  std::string cost_mode;
  std::vector<std::string> achieved_facts;  ///< e.g. "(collected c3)", in the order achieved
  int steps_executed = 0;
  int replans = 0;
  int collisions = 0;
  int restarts = 0;         ///< times the mission was resumed from this record
  bool finished = false;    ///< the mission ended (completed, failed or preempted)
  int status = -1;          ///< ExecutePlanResult's status once finished
  std::string message;      ///< its message once finished
};

/// @brief The record's file for `mission_id` in `dir`: the id with every
///        character outside [A-Za-z0-9_.-] replaced by '_', then ".yaml"
///        (an empty id is an input error).
Result<std::string> missionRecordPath(const std::string& dir, const std::string& mission_id);

/// @brief Writes `r` to `path` (creating its folder), through `path`.tmp.
Status saveMissionRecord(const std::string& path, const MissionRecord& r);

/// @brief Reads a record; kNotFound if the file does not exist, kInputError
///        naming the file and the field for anything malformed.
Result<MissionRecord> loadMissionRecord(const std::string& path);

/// @brief True when `r` is the record of the mission `goal_regions` /
///        `cost_mode` (a re-sent goal may not silently take another
///        mission's progress).
bool sameMission(const MissionRecord& r, const std::vector<std::string>& goal_regions, const std::string& cost_mode);

}  // namespace execution
}  // namespace mptp

#endif  // MPTP_EXECUTION_MISSION_RECORD_H
