/**
 * @file service_attachment.h
 * @brief A semantic attachment that forwards every query to a remote motion
 *        module (belief_prm_node's ~motion_cost and ~describe services), so the
 *        motion planner can run on another machine of the ROS graph. A search
 *        state's queries travel in one batch.
 */
#ifndef MPTP_ROS_SERVICE_ATTACHMENT_H
#define MPTP_ROS_SERVICE_ATTACHMENT_H

#include <ros/ros.h>

#include <memory>
#include <string>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/task/semantic_attachment.h"

namespace mptp {
namespace ros_adapter {

/// @brief Connects to `motion_service` (waiting up to `wait_seconds`) and its
///        sibling ".../describe" service.
Result<std::unique_ptr<task::SemanticAttachment>> makeServiceAttachment(
    ros::NodeHandle nh, const std::string& motion_service, const std::string& attachment_name,
    const std::string& config_path, const std::vector<std::string>& overrides, const std::string& cost_mode,
    double wait_seconds = 30.0);

}  // namespace ros_adapter
}  // namespace mptp

#endif  // MPTP_ROS_SERVICE_ATTACHMENT_H
