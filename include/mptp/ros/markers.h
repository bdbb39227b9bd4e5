/**
 * @file markers.h
 * @brief Every rviz marker the nodes publish (visualization_msgs/MarkerArray):
 *        the world, the roadmap, and the belief ellipses along a plan.
 */
#ifndef MPTP_ROS_MARKERS_H
#define MPTP_ROS_MARKERS_H

#include <mptp/TaskMotionPlan.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "mptp/motion/roadmap.h"
#include "mptp/sim/bullet_world.h"
#include "mptp/task/semantic_attachment.h"
#include "mptp/world/world.h"

namespace mptp {
namespace ros_adapter {

/// @brief Region outlines and labels (namespace "regions"), landmark tags and
///        labels ("landmarks"), doors ("doors") and the start pose ("start").
visualization_msgs::MarkerArray worldMarkers(const world::World& world, const std::string& frame_id);

/// @brief Covariance ellipses (x-y part, 2-sigma) along a plan's paths.
visualization_msgs::MarkerArray beliefEllipses(const mptp::TaskMotionPlan& plan, const std::string& ns);

visualization_msgs::MarkerArray roadmapMarkers(const motion::Roadmap& roadmap, const std::string& frame_id);
/// @brief The roadmap of a belief_prm attachment; empty for other attachments.
visualization_msgs::MarkerArray roadmapMarkers(const task::SemanticAttachment& attachment, const std::string& frame_id);

/// @brief The simulator's state: door leaves ("sim_doors": green open, red
///        closed), the other robots ("sim_obstacles") and the true pose
///        ("sim_robot_truth").
visualization_msgs::MarkerArray simMarkers(const world::World& world, const std::vector<sim::DoorStatus>& doors,
                                           const std::vector<sim::ObstacleStatus>& others,
                                           const Eigen::Vector3d& truth, const ros::Time& stamp,
                                           const std::string& frame_id, double wall_height, double obstacle_height);

}  // namespace ros_adapter
}  // namespace mptp

#endif  // MPTP_ROS_MARKERS_H
