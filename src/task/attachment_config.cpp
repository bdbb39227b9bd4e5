#include "mptp/task/attachment_config.h"

#include "mptp/common/yaml_file.h"

#include <sstream>

namespace mptp {
namespace task {

Status applyOverride(YAML::Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    return Status::inputError("--set expects KEY=VALUE, found '" + assignment + "'");
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    return Status::inputError("--set " + key + ": cannot parse value '" + value + "': " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) return Status::inputError("--set " + key + ": the configuration is not a map");
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string p; std::getline(ss, p, '.');) {
    if (p.empty()) return Status::inputError("--set: empty component in key '" + key + "'");
    parts.push_back(p);
  }
  // yaml-cpp nodes are references: walk down, creating maps.
  std::vector<YAML::Node> path{root};
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = path.back()[parts[i]];
    if (!next.IsDefined() || next.IsNull()) {
      path.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next = path.back()[parts[i]];
    }
    if (!next.IsMap())
      return Status::inputError("--set " + key + ": '" + parts[i] + "' is not a map in the configuration");
    path.push_back(next);
  }
  path.back()[parts.back()] = parsed;
  return Status::ok();
}

Result<YAML::Node> loadAttachmentConfig(const std::string& path, const std::vector<std::string>& overrides) {
  YAML::Node root(YAML::NodeType::Map);
  if (!path.empty()) {
    auto loaded = loadYamlFile(path, "attachment configuration");
    if (!loaded) return loaded.status();
    root = *loaded;
  }
  for (const auto& o : overrides) {
    Status s = applyOverride(root, o);
    if (!s) return s;
  }
  return root;
}

Result<std::unique_ptr<SemanticAttachment>> makeAttachment(
    const std::string& name, const YAML::Node& config, const std::string& source,
    std::optional<std::chrono::steady_clock::time_point> deadline) {
  auto created = AttachmentRegistry::instance().create(name);
  if (!created) return created.status();
  std::unique_ptr<SemanticAttachment> a = std::move(created).value();
  if (deadline) a->setDeadline(deadline);
  Status s = a->configure(config, source);
  if (deadline) a->setDeadline(std::nullopt);
  if (!s) return s;
  return a;
}

Result<std::unique_ptr<SemanticAttachment>> makeAttachment(const std::string& name, const std::string& config_path,
                                                           const std::vector<std::string>& overrides) {
  auto config = loadAttachmentConfig(config_path, overrides);
  if (!config) return config.status();
  return makeAttachment(name, *config, config_path.empty() ? std::string("<--set overrides>") : config_path);
}

}  // namespace task
}  // namespace mptp
