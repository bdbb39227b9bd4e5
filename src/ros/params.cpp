#include "mptp/ros/params.h"

#include <ros/package.h>

#include <cstdlib>

#include "mptp/common/resource_path.h"

namespace mptp {
namespace ros_adapter {

std::string packagePath() {
  // Found once through the ROS package path and handed to the core, so that
  // the paths written inside configuration files resolve the same way.
  static const std::string dir = [] {
    const std::string d = ros::package::getPath("mptp");
    if (!d.empty()) setPackageDirectory(d);
    return d;
  }();
  return dir;
}

std::string rosHome() {
  const char* ros_home = std::getenv("ROS_HOME");
  if (ros_home != nullptr && *ros_home) return ros_home;
  const char* home = std::getenv("HOME");
  return std::string(home != nullptr && *home ? home : ".") + "/.ros";
}

std::string resolvePackagePath(const std::string& path) {
  if (path.empty() || path.front() == '/') return path;
  const std::string dir = packagePath();
  return dir.empty() ? resolveResource(path) : dir + "/" + path;
}

std::vector<std::string> attachmentOverrides(const std::string& attachment, const std::string& cost_mode, int seed,
                                             double density, const std::string& world_path) {
  std::vector<std::string> o;
  if (attachment == "table") return o;
  if (!cost_mode.empty()) o.push_back("cost_mode=" + cost_mode);
  if (seed >= 0) {
    o.push_back("seed=" + std::to_string(seed));
    o.push_back("observation_seed=" + std::to_string(seed));
  }
  if (density > 0) o.push_back("density=" + std::to_string(density));
  o.push_back("world_file=" + world_path);
  return o;
}

}  // namespace ros_adapter
}  // namespace mptp
