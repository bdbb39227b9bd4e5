#include "mptp/common/yaml_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace mptp {

namespace {

Status invalidYaml(const std::string& source, const YAML::Exception& e) {
  std::string at = source;
  if (e.mark.line >= 0)
    at += ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1);
  return Status::inputError(at + ": invalid YAML: " + e.msg);
}

}  // namespace

Status checkRegularFile(const std::string& path, const std::string& what, std::uintmax_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return Status::notFound(path + ": cannot open " + what + ": no such file");
  if (!fs::is_regular_file(st))
    return Status::inputError(path + ": cannot open " + what + ": not a regular file (" +
                              (fs::is_directory(st) ? "a folder" : "a device, pipe or socket") + ")");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return Status::inputError(path + ": cannot open " + what + ": " + ec.message());
  if (size > max_bytes)
    return Status::inputError(path + ": cannot open " + what + ": " + std::to_string(size) + " bytes, more than the " +
                              std::to_string(max_bytes) + " a " + what + " may have");
  return Status::ok();
}

Result<YAML::Node> loadYamlFile(const std::string& path, const std::string& what) {
  const Status file = checkRegularFile(path, what);
  if (!file.isOk()) return Status::inputError(file.message());
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    return Status::inputError(path + ": cannot open " + what);
  } catch (const YAML::Exception& e) {
    return invalidYaml(path, e);
  }
}

Result<YAML::Node> parseYamlText(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return invalidYaml(source, e);
  }
}

Result<std::string> readTextFile(const std::string& path, const std::string& what) {
  const Status file = checkRegularFile(path, what);
  if (!file.isOk()) return file;
  std::ifstream in(path);
  if (!in) return Status::notFound(path + ": cannot open " + what);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string resolveBeside(const std::string& file, const std::string& path) {
  if (!path.empty() && path.front() == '/') return path;
  const auto pos = file.find_last_of('/');
  return (pos == std::string::npos ? std::string(".") : file.substr(0, pos)) + "/" + path;
}

}  // namespace mptp
