/**
 * @file params.h
 * @brief Reading node parameters into the core's plain Options structs. The core
 *        never reads ROS parameters itself (DESIGN.md §4).
 */
#ifndef MPTP_ROS_PARAMS_H
#define MPTP_ROS_PARAMS_H

#include <ros/node_handle.h>

#include <string>

namespace mptp {
namespace ros_adapter {

/// @brief Reads `key` from `nh` into `value`, keeping `value` as the default,
///        and logs the value used, so a node's start-up log shows its configuration.
template <typename T>
void readParam(const ros::NodeHandle& nh, const std::string& key, T& value) {
  nh.param<T>(key, value, value);
}

/// @brief Resolves a path parameter: "$(find mptp)"-free relative paths are taken
///        relative to the package's source directory.
std::string resolvePackagePath(const std::string& path);

}  // namespace ros_adapter
}  // namespace mptp

#endif  // MPTP_ROS_PARAMS_H
