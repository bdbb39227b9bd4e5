/**
 * @file msg_conversions.h
 * @brief Every conversion between the core's types and ROS messages, in one
 *        place (as cartographer_ros keeps its msg_conversion): poses with
 *        covariance, beliefs, plans, paths, geometric contexts, motion queries
 *        and answers; the simulator's and sensors' ones (odometry, contacts,
 *        doors, detections, images, occupancy grids) are sensor_conversions.h,
 *        included here. Round trips are tested
 *        (test/ros_unit/msg_conversions_test.cpp).
 */
#ifndef MPTP_ROS_MSG_CONVERSIONS_H
#define MPTP_ROS_MSG_CONVERSIONS_H

#include <geometry_msgs/PoseWithCovariance.h>
#include <mptp/GeometricContext.h>
#include <mptp/MotionAnswer.h>
#include <mptp/MotionQuery.h>
#include <mptp/TaskMotionPlan.h>
#include <nav_msgs/Path.h>

#include <string>
#include <vector>

#include "mptp/belief/ekf.h"
#include "mptp/execution/plan_executor.h"
#include "mptp/ros/sensor_conversions.h"
#include "mptp/task/semantic_attachment.h"
#include "mptp/task/temporal_planner.h"

namespace mptp {
namespace ros_adapter {

/// @brief A planar pose (x, y, theta) with a 3x3 covariance as a ROS
///        PoseWithCovariance (6x6 over x, y, z, roll, pitch, yaw; z, roll and
///        pitch get zero rows), and back (the yaw of the quaternion).
geometry_msgs::PoseWithCovariance toPoseWithCovariance(const task::Waypoint& w);
task::Waypoint fromPoseWithCovariance(const geometry_msgs::PoseWithCovariance& p);
/// @brief The same for an EKF belief; the way back wraps the yaw to (-pi, pi]
///        and symmetrises the covariance.
geometry_msgs::PoseWithCovariance beliefToPoseWithCovariance(const belief::Belief& belief);
belief::Belief beliefFromPoseWithCovariance(const geometry_msgs::PoseWithCovariance& msg);

mptp::TaskMotionPlan toMessage(const task::PlanResult& r, const std::string& frame_id);
/// @brief A plan message's steps as the executor runs them (waypoints and the
///        planned trace at each).
std::vector<execution::ExecutionStep> toExecutionSteps(const mptp::TaskMotionPlan& plan);
/// @brief The motion plans of all steps, concatenated, as a nav_msgs/Path.
nav_msgs::Path toPath(const task::PlanResult& r, const std::string& frame_id);

/// Contexts carry their roadmap edits as text (task::RoadmapEdit::toString);
/// fromMessage parses them back: kInputError names an edit that does not parse.
mptp::GeometricContext toMessage(const task::GeometricContext& c);
Result<task::GeometricContext> fromMessage(const mptp::GeometricContext& m);
mptp::MotionQuery toMessage(const task::AttachmentQuery& q, const task::GeometricContext& c);
task::AttachmentQuery fromMessage(const mptp::MotionQuery& m);
mptp::MotionAnswer toMessage(const Result<task::AttachmentAnswer>& a);
Result<task::AttachmentAnswer> fromMessage(const mptp::MotionAnswer& m);

}  // namespace ros_adapter
}  // namespace mptp

#endif  // MPTP_ROS_MSG_CONVERSIONS_H
