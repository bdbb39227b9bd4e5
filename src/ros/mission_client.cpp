#include "mptp/ros/mission_client.h"

#include <unistd.h>

#include <sstream>

namespace mptp {
namespace ros_adapter {

std::string newMissionId() {
  std::ostringstream os;
  os << "mission-" << static_cast<long long>(ros::WallTime::now().toSec()) << "-" << getpid();
  return os.str();
}

MissionClient::MissionClient(const std::string& action) : client_(action, true) {}

Result<mptp::ExecutePlanResult> MissionClient::run(mptp::ExecutePlanGoal goal, double server_wait, double timeout,
                                                   const Feedback& feedback) {
  using Client = actionlib::SimpleActionClient<mptp::ExecutePlanAction>;
  using State = actionlib::SimpleClientGoalState;
  if (goal.mission_id.empty()) goal.mission_id = newMissionId();
  mission_id_ = goal.mission_id;
  const ros::WallTime start = ros::WallTime::now();
  auto waitServer = [&]() {
    const ros::WallTime t0 = ros::WallTime::now();
    while (ros::ok() && !client_.isServerConnected()) {
      if ((ros::WallTime::now() - t0).toSec() > server_wait) return false;
      ros::WallDuration(0.1).sleep();
    }
    return client_.isServerConnected();
  };
  auto send = [&]() {
    client_.sendGoal(goal, Client::SimpleDoneCallback(), Client::SimpleActiveCallback(),
                     [feedback](const mptp::ExecutePlanFeedbackConstPtr& fb) {
                       if (feedback) feedback(*fb);
                     });
  };
  if (!waitServer())
    return Status::notFound("execute_plan server not available after " + std::to_string(server_wait) + " s");
  send();
  while (ros::ok()) {
    const State s = client_.getState();
    if (s.isDone()) {
      if (auto r = client_.getResult()) return *r;
      return Status::internal("execute_plan ended (" + s.toString() + ") without a result");
    }
    if ((ros::WallTime::now() - start).toSec() > timeout) {
      client_.cancelGoal();
      return Status(StatusCode::kTimeLimit, "no result after " + std::to_string(timeout) + " s");
    }
    if (!client_.isServerConnected()) {
      ROS_WARN("mission: the execute_plan server went away (mission '%s'); waiting for it to come back",
               mission_id_.c_str());
      if (!waitServer())
        return Status::notFound("execute_plan server did not come back within " + std::to_string(server_wait) + " s");
      ++resends_;
      ROS_WARN("mission: the execute_plan server is back; sending mission '%s' again (resend %d)", mission_id_.c_str(),
               resends_);
      send();
    }
    ros::WallDuration(0.1).sleep();
  }
  return Status::internal("shut down before the mission ended");
}

}  // namespace ros_adapter
}  // namespace mptp
