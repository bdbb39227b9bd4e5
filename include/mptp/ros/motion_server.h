/**
 * @file motion_server.h
 * @brief belief_prm_node's logic: hosts a semantic attachment (by default
 *        belief_prm) and serves ~motion_cost (a batch of queries, each with the
 *        full geometric context it starts from) and ~describe; publishes the
 *        latched map, the world's markers, the roadmap, and the belief ellipses
 *        of the last plan (from the task planner's ~last_plan topic).
 */
#ifndef MPTP_ROS_MOTION_SERVER_H
#define MPTP_ROS_MOTION_SERVER_H

#include <mptp/DescribeMotion.h>
#include <mptp/MotionCost.h>
#include <mptp/TaskMotionPlan.h>
#include <ros/ros.h>

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/task/semantic_attachment.h"
#include "mptp/world/world.h"

namespace mptp {
namespace ros_adapter {

struct MotionServerOptions {
  std::string world_file = "config/worlds/office.yaml";
  std::string attachment = "belief_prm";
  std::string attachment_config = "config/belief_prm.yaml";
  std::string cost_mode;  ///< "" = the configuration's
  std::string frame_id = "map";
  std::string plan_topic = "/task_planner/last_plan";
  int seed = -1;
  double density = -1.0;
  /// Extra KEY=VALUE overrides of the attachment's configuration, applied
  /// last (e.g. clearance_margin=0.1 for execution on the robot).
  std::vector<std::string> attachment_set;
  /// Publish the map, world and roadmap markers and the plan's belief
  /// ellipses; false for the extra workers of a task planner (they only serve).
  bool publish_views = true;
};

class MotionServer {
 public:
  MotionServer(ros::NodeHandle nh, ros::NodeHandle pnh);
  Status start();
  bool motionCost(mptp::MotionCost::Request& req, mptp::MotionCost::Response& res);
  bool describe(mptp::DescribeMotion::Request& req, mptp::DescribeMotion::Response& res);

 private:
  Result<task::SemanticAttachment*> attachmentFor(const std::string& cost_mode);
  void onPlan(const mptp::TaskMotionPlan::ConstPtr& plan);
  ros::NodeHandle nh_, pnh_;
  MotionServerOptions opt_;
  std::string world_path_;
  world::World world_;
  std::mutex mutex_;
  std::map<std::string, std::unique_ptr<task::SemanticAttachment>> attachments_;
  ros::ServiceServer cost_srv_, describe_srv_;
  ros::Publisher map_pub_, world_pub_, roadmap_pub_, ellipses_pub_;
  ros::Subscriber plan_sub_;
};

}  // namespace ros_adapter
}  // namespace mptp

#endif  // MPTP_ROS_MOTION_SERVER_H
