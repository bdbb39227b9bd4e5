/**
 * @file plan_conversions.h
 * @brief Conversions between the core's plans / attachment types and the
 *        mptp messages.
 */
#ifndef MPTP_ROS_PLAN_CONVERSIONS_H
#define MPTP_ROS_PLAN_CONVERSIONS_H

#include <geometry_msgs/PoseWithCovariance.h>
#include <mptp/GeometricContext.h>
#include <mptp/MotionAnswer.h>
#include <mptp/MotionQuery.h>
#include <mptp/TaskMotionPlan.h>
#include <nav_msgs/Path.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>

#include "mptp/task/semantic_attachment.h"
#include "mptp/task/temporal_planner.h"

namespace mptp {
namespace ros_adapter {

/// @brief A planar pose (x, y, theta) with a 3x3 covariance as a ROS
///        PoseWithCovariance (6x6; z, roll and pitch get zero rows).
geometry_msgs::PoseWithCovariance toPoseWithCovariance(const task::Waypoint& w);
task::Waypoint fromPoseWithCovariance(const geometry_msgs::PoseWithCovariance& p);

mptp::TaskMotionPlan toMessage(const task::PlanResult& r, const std::string& frame_id);
/// @brief The motion plans of all steps, concatenated, as a nav_msgs/Path.
nav_msgs::Path toPath(const task::PlanResult& r, const std::string& frame_id);
/// @brief Covariance ellipses (x-y part, 2-sigma) along a plan's paths.
visualization_msgs::MarkerArray beliefEllipses(const mptp::TaskMotionPlan& plan, const std::string& ns);

mptp::GeometricContext toMessage(const task::GeometricContext& c);
task::GeometricContext fromMessage(const mptp::GeometricContext& m);
mptp::MotionQuery toMessage(const task::AttachmentQuery& q, const task::GeometricContext& c);
task::AttachmentQuery fromMessage(const mptp::MotionQuery& m);
mptp::MotionAnswer toMessage(const Result<task::AttachmentAnswer>& a);
Result<task::AttachmentAnswer> fromMessage(const mptp::MotionAnswer& m);

}  // namespace ros_adapter
}  // namespace mptp

#endif  // MPTP_ROS_PLAN_CONVERSIONS_H
