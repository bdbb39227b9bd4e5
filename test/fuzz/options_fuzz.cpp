/**
 * @file options_fuzz.cpp
 * @brief libFuzzer target: the module and node options files (issue 16
 *        item 1): belief.yaml (belief::parseBeliefParams, with the
 *        calibration file it includes), belief_prm.yaml
 *        (motion::parseBeliefPrmOptions, with --set overrides), sim.yaml,
 *        camera.yaml, path_follower.yaml and a cost table (the table
 *        attachment's configure), and the KEY=VALUE override syntax
 *        (task::applyOverride).
 *
 * Input: YAML text, optionally followed by a line "#### overrides" and
 * KEY=VALUE lines. Every parser reads the same text (the seeds are the
 * shipped files). Properties, beyond not crashing, leaking or hanging: each
 * parser either accepts the text or rejects it with an input error (or not
 * found, for a file it names) and a message.
 */
#include <cstdint>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_check.h"
#include "mptp/belief/params.h"
#include "mptp/common/yaml_file.h"
#include "mptp/execution/path_follower.h"
#include "mptp/motion/belief_prm_options.h"
#include "mptp/sim/apriltag_camera.h"
#include "mptp/sim/sim_options.h"
#include "mptp/task/attachment_config.h"
#include "mptp/task/table_attachment.h"

using namespace mptp;

namespace {

void checkRejection(const Status& s, const char* parser) {
  FUZZ_CHECK(s.code() == StatusCode::kInputError || s.code() == StatusCode::kNotFound,
             std::string(parser) + ": " + statusCodeName(s.code()) + ": " + s.message());
  FUZZ_CHECK(fuzz::saysWhy(s.message()), std::string(parser) + ": rejected without a message");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 64 * 1024) return 0;
  const std::string input(reinterpret_cast<const char*>(data), size);
  const auto parts = fuzz::splitParts(input, "#### overrides", 2);
  const std::string& yaml = parts[0];
  std::vector<std::string> assignments;
  std::map<std::string, std::string> overrides;
  if (parts.size() > 1) {
    std::istringstream lines(parts[1]);
    for (std::string line; std::getline(lines, line);) {
      if (line.empty()) continue;
      assignments.push_back(line);
      const auto eq = line.find('=');
      if (eq != std::string::npos) overrides[line.substr(0, eq)] = line.substr(eq + 1);
    }
  }
  // Relative paths inside (belief.yaml's calibration:) resolve beside this
  // name, i.e. in the package's config folder, as for the shipped file.
  const std::string source = std::string(MPTP_SOURCE_DIR) + "/config/fuzz.yaml";
  if (auto r = belief::parseBeliefParams(yaml, source); !r) checkRejection(r.status(), "belief params");
  if (auto r = belief::parseBeliefParams(yaml, source, false); !r) checkRejection(r.status(), "belief params (no calibration)");
  if (auto r = motion::parseBeliefPrmOptions(yaml, source, overrides); !r) checkRejection(r.status(), "belief_prm options");
  if (auto r = sim::parseSimOptions(yaml, source); !r) checkRejection(r.status(), "sim options");
  if (auto r = sim::parseCameraConfig(yaml, source); !r) checkRejection(r.status(), "camera config");
  if (auto r = execution::parsePathFollowerOptions(yaml, source); !r) checkRejection(r.status(), "path follower options");
  auto node = parseYamlText(yaml, source);
  if (!node) {
    checkRejection(node.status(), "yaml");
    return 0;
  }
  task::TableAttachment table;
  if (const Status s = table.configure(*node, source); !s.isOk()) checkRejection(s, "cost table");
  YAML::Node root = YAML::Clone(*node);
  for (const auto& a : assignments) {
    if (const Status s = task::applyOverride(root, a); !s.isOk()) checkRejection(s, "override");
  }
  return 0;
}
