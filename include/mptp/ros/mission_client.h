/**
 * @file mission_client.h
 * @brief A client of executor_node's execute_plan that outlives the
 *        executor: it sends one mission with a mission_id and, when the
 *        action server goes away mid-mission (the executor crashed), waits
 *        for it to come back (respawned) and sends the same goal again; the
 *        executor then resumes the mission from its record
 *        (execution/mission_record.h). Used by mission_node and the
 *        crash-tolerance rostest. Polls on wall time: sim time may stand
 *        still while the executor is gone (it holds the simulator).
 */
#ifndef MPTP_ROS_MISSION_CLIENT_H
#define MPTP_ROS_MISSION_CLIENT_H

#include <actionlib/client/simple_action_client.h>
#include <mptp/ExecutePlanAction.h>
#include <ros/ros.h>

#include <functional>
#include <string>

#include "mptp/common/status.h"

namespace mptp {
namespace ros_adapter {

/// @brief "mission-<wall seconds>-<pid>": an id unique to one client run.
std::string newMissionId();

class MissionClient {
 public:
  using Feedback = std::function<void(const mptp::ExecutePlanFeedback&)>;
  explicit MissionClient(const std::string& action = "execute_plan");

  /**
   * @brief Runs `goal` (given a newMissionId() if it has none) to its end.
   * @param server_wait wall seconds to wait for the server, at the start and
   *        after each loss
   * @param timeout     wall seconds for the whole mission
   * @return the result, or kNotFound (no server within server_wait),
   *         kTimeLimit (no result within timeout; the goal is cancelled)
   */
  Result<mptp::ExecutePlanResult> run(mptp::ExecutePlanGoal goal, double server_wait, double timeout,
                                      const Feedback& feedback = {});
  /// @brief Times the goal was sent again after the server came back.
  int resends() const { return resends_; }
  const std::string& missionId() const { return mission_id_; }

 private:
  actionlib::SimpleActionClient<mptp::ExecutePlanAction> client_;
  std::string mission_id_;
  int resends_ = 0;
};

}  // namespace ros_adapter
}  // namespace mptp

#endif  // MPTP_ROS_MISSION_CLIENT_H
