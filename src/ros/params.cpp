#include "mptp/ros/params.h"

namespace mptp {
namespace ros_adapter {

std::string resolvePackagePath(const std::string& path) {
  if (path.empty() || path.front() == '/') return path;
  return std::string(MPTP_SOURCE_DIR) + "/" + path;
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
