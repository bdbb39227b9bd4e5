/**
 * @file world_conversions.h
 * @brief Conversions from the core's world model to ROS messages: the
 *        occupancy grid (nav_msgs/OccupancyGrid) and MarkerArrays of regions,
 *        landmarks and doors, in the REP-105 `map` frame.
 */
#ifndef MPTP_ROS_WORLD_CONVERSIONS_H
#define MPTP_ROS_WORLD_CONVERSIONS_H

#include <nav_msgs/OccupancyGrid.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>

#include "mptp/world/world.h"

namespace mptp {
namespace ros_adapter {

/// @brief The grid as nav_msgs/OccupancyGrid (same cell order: row 0 at the origin).
nav_msgs::OccupancyGrid toOccupancyGrid(const world::OccupancyMap& map, const std::string& frame_id);

/// @brief Region outlines and labels (namespace "regions"), landmark tags and
///        labels ("landmarks"), doors ("doors") and the start pose ("start").
visualization_msgs::MarkerArray worldMarkers(const world::World& world, const std::string& frame_id);

}  // namespace ros_adapter
}  // namespace mptp

#endif  // MPTP_ROS_WORLD_CONVERSIONS_H
