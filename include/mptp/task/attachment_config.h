/**
 * @file attachment_config.h
 * @brief Attachment configuration: a YAML file plus `--set KEY=VALUE`
 *        overrides (dotted keys reach nested maps), so a benchmark can sweep
 *        any key without editing files.
 */
#ifndef MPTP_TASK_ATTACHMENT_CONFIG_H
#define MPTP_TASK_ATTACHMENT_CONFIG_H

#include <yaml-cpp/yaml.h>

#include <memory>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/task/semantic_attachment.h"

namespace mptp {
namespace task {

/// @brief Applies "a.b.c=value" to `root` (creating maps as needed). The
///        value is parsed as YAML, so numbers, booleans and lists work.
Status applyOverride(YAML::Node& root, const std::string& assignment);

/// @brief Loads `path` (empty: an empty map) and applies the overrides.
Result<YAML::Node> loadAttachmentConfig(const std::string& path, const std::vector<std::string>& overrides);

/// @brief Creates attachment `name` from the registry and configures it with
///        an already loaded configuration; `source` names it in errors. With a
///        `deadline`, a configuration still running at it stops with
///        kTimeLimit (SemanticAttachment::setDeadline; cleared afterwards).
Result<std::unique_ptr<SemanticAttachment>> makeAttachment(
    const std::string& name, const YAML::Node& config, const std::string& source,
    std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt);

/// @brief Creates attachment `name` from the registry and configures it.
Result<std::unique_ptr<SemanticAttachment>> makeAttachment(const std::string& name, const std::string& config_path,
                                                           const std::vector<std::string>& overrides);

}  // namespace task
}  // namespace mptp

#endif  // MPTP_TASK_ATTACHMENT_CONFIG_H
