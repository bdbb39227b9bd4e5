/**
 * @file sensor_conversions.h
 * @brief The ROS conversions of the simulator's and the sensors' outputs:
 *        orientations, odometry, contacts, doors, tag detections, camera
 *        images and the occupancy grid (src/ros/sensor_conversions.cpp). Apart
 *        from msg_conversions.h so that the sim node reaches none of the
 *        planner's model headers (cmake/check_sim_boundary.cmake).
 */
#ifndef MPTP_ROS_SENSOR_CONVERSIONS_H
#define MPTP_ROS_SENSOR_CONVERSIONS_H

#include <geometry_msgs/Quaternion.h>
#include <mptp/Collision.h>
#include <mptp/DoorStateArray.h>
#include <mptp/TagDetection.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Header.h>

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "mptp/sim/apriltag_camera.h"
#include "mptp/sim/bullet_world.h"
#include "mptp/world/occupancy_map.h"

namespace mptp {
namespace ros_adapter {

/// @brief A planar pose (x, y, yaw) with speeds v [m/s], w [rad/s] as odometry.
nav_msgs::Odometry toOdometry(const Eigen::Vector3d& pose, double v, double w, const ros::Time& stamp,
                              const std::string& frame_id, const std::string& child_frame_id);
/// @brief A yaw as a quaternion about z.
geometry_msgs::Quaternion yawToQuaternion(double yaw);

/// @brief The simulator's outputs as messages: a contact, the doors' states,
///        a tag detection, a mono8 camera image.
mptp::Collision toMessage(const sim::ContactEvent& contact, const std::string& frame_id);
mptp::DoorStateArray toMessage(const std::vector<sim::DoorStatus>& doors, const ros::Time& stamp,
                               const std::string& frame_id);
mptp::TagDetection toMessage(const sim::Detection& detection);
sensor_msgs::Image toImage(const cv::Mat& mono8, const std_msgs::Header& header);

/// @brief The grid as nav_msgs/OccupancyGrid (same cell order: row 0 at the origin).
nav_msgs::OccupancyGrid toOccupancyGrid(const world::OccupancyMap& map, const std::string& frame_id);

}  // namespace ros_adapter
}  // namespace mptp

#endif  // MPTP_ROS_SENSOR_CONVERSIONS_H
