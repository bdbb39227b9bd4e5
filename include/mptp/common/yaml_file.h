/**
 * @file yaml_file.h
 * @brief Loading YAML files and text with errors that name the file, the
 *        position and the reason, and resolving paths written inside them.
 *        Reading typed values out of the loaded nodes: config_reader.h.
 */
#ifndef MPTP_COMMON_YAML_FILE_H
#define MPTP_COMMON_YAML_FILE_H

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

#include "mptp/common/status.h"

namespace mptp {

/// @brief Loads `path`; an unreadable file is "<path>: cannot open <what>",
///        bad YAML is "<path>:<line>:<col>: invalid YAML: <reason>" (both kInputError).
Result<YAML::Node> loadYamlFile(const std::string& path, const std::string& what);

/// @brief Parses YAML text; bad YAML is "<source>:<line>:<col>: invalid YAML:
///        <reason>" (kInputError). Empty text is a null node.
Result<YAML::Node> parseYamlText(const std::string& text, const std::string& source);

/// @brief The contents of `path`; an unreadable file is kNotFound
///        "<path>: cannot open <what>".
Result<std::string> readTextFile(const std::string& path, const std::string& what);

/// @brief Ok if `path` is a regular file of at most `max_bytes`; otherwise
///        "<path>: cannot open <what>: <why>": kNotFound when it does not
///        exist, kInputError when it is a folder, a device or a pipe (which
///        could block a reader, e.g. /dev/stdin) or larger than `max_bytes`.
///        Every reader of a named file calls it first.
Status checkRegularFile(const std::string& path, const std::string& what,
                        std::uintmax_t max_bytes = std::uintmax_t(256) << 20);

/// @brief `path` as written in `file`: absolute as is, else relative to the file's folder.
std::string resolveBeside(const std::string& file, const std::string& path);

}  // namespace mptp

#endif  // MPTP_COMMON_YAML_FILE_H
