#include "mptp/common/yaml_file.h"

namespace mptp {

Result<YAML::Node> loadYamlFile(const std::string& path, const std::string& what) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    return Status::inputError(path + ": cannot open " + what);
  } catch (const YAML::Exception& e) {
    return Status::inputError(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                              ": invalid YAML: " + e.msg);
  }
}

std::string resolveBeside(const std::string& file, const std::string& path) {
  if (!path.empty() && path.front() == '/') return path;
  const auto pos = file.find_last_of('/');
  return (pos == std::string::npos ? std::string(".") : file.substr(0, pos)) + "/" + path;
}

}  // namespace mptp
