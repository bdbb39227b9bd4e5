/**
 * @file service_attachment.h
 * @brief A semantic attachment that forwards every query to a remote motion
 *        module (belief_prm_node's ~motion_cost and ~describe services), so the
 *        motion planner can run on another machine of the ROS graph. A search
 *        state's queries travel in one batch. With several workers (the same
 *        module, started with the same world, configuration and seed, each
 *        its own belief_prm_node) a batch is spread over them, a chunk per
 *        request, from one thread per worker; answers keep the batch's order,
 *        and since an answer depends only on its query, the plan is the same
 *        for any number of workers.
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

/// @brief The services of `workers` motion workers: `motion_service` itself
///        (e.g. /belief_prm/motion_cost), then the same service of the nodes
///        named with the suffixes _1 .. _(workers-1) (/belief_prm_1/motion_cost, ...).
std::vector<std::string> workerServices(const std::string& motion_service, int workers);

/// @brief Connects to every service of `motion_services` (waiting up to
///        `wait_seconds` for each) and its sibling ".../describe" service; an
///        input error if the workers do not describe the same module.
///        A worker that stops answering later is waited for up to
///        `reconnect_seconds` (a respawned node comes back with the same
///        roadmap, which ~describe's fingerprint confirms); after that its
///        queries are answered with StatusCode::kTransportFailure, which stops
///        the planner's search with that status.
Result<std::unique_ptr<task::SemanticAttachment>> makeServiceAttachment(
    ros::NodeHandle nh, const std::vector<std::string>& motion_services, const std::string& cost_mode,
    double wait_seconds = 30.0, double reconnect_seconds = 20.0);

}  // namespace ros_adapter
}  // namespace mptp

#endif  // MPTP_ROS_SERVICE_ATTACHMENT_H
