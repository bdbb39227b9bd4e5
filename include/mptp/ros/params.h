/**
 * @file params.h
 * @brief Reading node parameters into the core's plain Options structs. The core
 *        never reads ROS parameters itself (DESIGN.md §4).
 */
#ifndef MPTP_ROS_PARAMS_H
#define MPTP_ROS_PARAMS_H

#include <ros/node_handle.h>

#include <string>
#include <vector>

namespace mptp {
namespace ros_adapter {

/// @brief Reads `key` from `nh` into `value`, keeping `value` as the default,
///        and logs the value used, so a node's start-up log shows its configuration.
template <typename T>
void readParam(const ros::NodeHandle& nh, const std::string& key, T& value) {
  nh.param<T>(key, value, value);
}

/// @brief The package's directory (ros::package::getPath("mptp"): the source
///        directory from a devel space, share/mptp from an install space),
///        also handed to the core (setPackageDirectory) on first use.
std::string packagePath();

/// @brief Resolves a path parameter: absolute paths as they are, relative ones
///        ("$(find mptp)"-free) relative to packagePath().
std::string resolvePackagePath(const std::string& path);

/// @brief ROS's home folder for node state and logs: $ROS_HOME, else
///        $HOME/.ros (REP: roslaunch's default), else ./.ros.
std::string rosHome();

/// @brief The `--set` overrides a node applies to its attachment: cost mode,
///        seed (roadmap and observations), density and world file. The
///        `table` attachment has none of these keys and gets none.
std::vector<std::string> attachmentOverrides(const std::string& attachment, const std::string& cost_mode, int seed,
                                             double density, const std::string& world_path);

}  // namespace ros_adapter
}  // namespace mptp

#endif  // MPTP_ROS_PARAMS_H
