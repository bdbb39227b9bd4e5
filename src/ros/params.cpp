#include "mptp/ros/params.h"

namespace mptp {
namespace ros_adapter {

std::string resolvePackagePath(const std::string& path) {
  if (path.empty() || path.front() == '/') return path;
  return std::string(MPTP_SOURCE_DIR) + "/" + path;
}

}  // namespace ros_adapter
}  // namespace mptp
