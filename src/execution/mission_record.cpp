#include "mptp/execution/mission_record.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "mptp/common/atomic_file.h"
#include "mptp/common/yaml_file.h"

namespace mptp {
namespace execution {

Result<std::string> missionRecordPath(const std::string& dir, const std::string& mission_id) {
  if (mission_id.empty()) return Status::inputError("a mission record needs a mission_id");
  std::string name;
  for (char c : mission_id) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                      c == '-' || c == '.';
    name += keep ? c : '_';
  }
  if (name.find_first_not_of('.') == std::string::npos) name = "_" + name;  // not "." or ".."
  return (std::filesystem::path(dir) / (name + ".yaml")).string();
}

Status saveMissionRecord(const std::string& path, const MissionRecord& r) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "mission_id" << YAML::Value << YAML::DoubleQuoted << r.mission_id;
  out << YAML::Key << "goal_regions" << YAML::Value << YAML::Flow << r.goal_regions;
  out << YAML::Key << "cost_mode" << YAML::Value << YAML::DoubleQuoted << r.cost_mode;
  out << YAML::Key << "achieved_facts" << YAML::Value << YAML::BeginSeq;
  for (const auto& f : r.achieved_facts) out << YAML::DoubleQuoted << f;
  out << YAML::EndSeq;
  out << YAML::Key << "steps_executed" << YAML::Value << r.steps_executed;
  out << YAML::Key << "replans" << YAML::Value << r.replans;
  out << YAML::Key << "collisions" << YAML::Value << r.collisions;
  out << YAML::Key << "restarts" << YAML::Value << r.restarts;
  out << YAML::Key << "finished" << YAML::Value << r.finished;
  out << YAML::Key << "status" << YAML::Value << r.status;
  out << YAML::Key << "message" << YAML::Value << YAML::DoubleQuoted << r.message;
  out << YAML::EndMap;
  return writeFileAtomically(
      path,
      std::string("# mptp executor mission record (execution/mission_record.h); rewritten as the mission runs\n") +
          out.c_str() + "\n",
      "mission record");
}

namespace {

template <typename T>
Status readField(const YAML::Node& n, const char* key, const std::string& path, T* out, bool required = true) {
  const YAML::Node v = n[key];
  if (!v) return required ? Status::inputError("mission record '" + path + "': missing '" + key + "'") : Status::ok();
  try {
    *out = v.as<T>();
  } catch (const YAML::Exception& e) {
    return Status::inputError("mission record '" + path + "': '" + key + "' is malformed: " + e.msg);
  }
  return Status::ok();
}

}  // namespace

Result<MissionRecord> loadMissionRecord(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Status::notFound("no mission record '" + path + "'");
  auto doc = loadYamlFile(path, "mission record");
  if (!doc) return doc.status();
  const YAML::Node& n = *doc;
  if (!n.IsMap()) return Status::inputError("mission record '" + path + "': not a YAML map");
  MissionRecord r;
  Status s;
  if (!(s = readField(n, "mission_id", path, &r.mission_id))) return s;
  if (!(s = readField(n, "goal_regions", path, &r.goal_regions))) return s;
  if (!(s = readField(n, "cost_mode", path, &r.cost_mode))) return s;
  if (!(s = readField(n, "achieved_facts", path, &r.achieved_facts))) return s;
  if (!(s = readField(n, "steps_executed", path, &r.steps_executed))) return s;
  if (!(s = readField(n, "replans", path, &r.replans))) return s;
  if (!(s = readField(n, "collisions", path, &r.collisions))) return s;
  if (!(s = readField(n, "restarts", path, &r.restarts, false))) return s;
  if (!(s = readField(n, "finished", path, &r.finished))) return s;
  if (!(s = readField(n, "status", path, &r.status))) return s;
  if (!(s = readField(n, "message", path, &r.message))) return s;
  if (r.steps_executed < 0 || r.replans < 0 || r.collisions < 0 || r.restarts < 0)
    return Status::inputError("mission record '" + path + "': a counter is negative");
  return r;
}

bool sameMission(const MissionRecord& r, const std::vector<std::string>& goal_regions, const std::string& cost_mode) {
  return r.goal_regions == goal_regions && r.cost_mode == cost_mode;
}

}  // namespace execution
}  // namespace mptp
