#include "mptp/motion/belief_prm_options.h"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace mptp {
namespace motion {

namespace {

Result<double> toNumber(const std::string& key, const std::string& v) {
  const char* s = v.c_str();
  char* end = nullptr;
  errno = 0;
  const double d = std::strtod(s, &end);
  if (end == s || *end != '\0' || errno == ERANGE || !std::isfinite(d))
    return Status::inputError("key '" + key + "': expected a number, got '" + v + "'");
  return d;
}

Result<long> toInteger(const std::string& key, const std::string& v, long min) {
  const char* s = v.c_str();
  char* end = nullptr;
  errno = 0;
  const long long x = std::strtoll(s, &end, 10);
  if (end == s || *end != '\0' || errno == ERANGE || x < min)
    return Status::inputError("key '" + key + "': expected an integer >= " + std::to_string(min) + ", got '" + v +
                              "'");
  return static_cast<long>(x);
}

Result<bool> toBool(const std::string& key, const std::string& v) {
  if (v == "true") return true;
  if (v == "false") return false;
  return Status::inputError("key '" + key + "': expected true or false, got '" + v + "'");
}

}  // namespace

Status setBeliefPrmOption(BeliefPrmOptions* o, const std::string& key, const std::string& v) {
  auto number = [&](double* dst, double min, bool strict) -> Status {
    auto d = toNumber(key, v);
    if (!d) return d.status();
    if (strict ? !(*d > min) : !(*d >= min))
      return Status::inputError("key '" + key + "': must be " + (strict ? "> " : ">= ") + std::to_string(min) +
                                ", got " + v);
    *dst = *d;
    return Status::ok();
  };
  if (key == "density") return number(&o->roadmap.density, 0.0, true);
  if (key == "free_density") return number(&o->roadmap.free_density, 0.0, false);
  if (key == "connection_radius") return number(&o->roadmap.connection_radius, 0.0, true);
  if (key == "door_approach") return number(&o->roadmap.door_approach, 0.0, true);
  if (key == "clearance_margin") return number(&o->roadmap.clearance_margin, 0.0, false);
  if (key == "max_neighbours") {
    auto x = toInteger(key, v, 0);
    if (!x) return x.status();
    o->roadmap.max_neighbours = static_cast<int>(*x);
    return Status::ok();
  }
  if (key == "seed" || key == "observation_seed") {
    auto x = toInteger(key, v, 0);
    if (!x) return x.status();
    if (key == "seed") o->roadmap.seed = static_cast<std::uint32_t>(*x);
    else o->observation_seed = static_cast<std::uint64_t>(*x);
    return Status::ok();
  }
  if (key == "search") {
    auto s = parseSearchAlgorithm(v);
    if (!s) return Status::inputError("key 'search': " + s.status().message());
    o->search = *s;
    return Status::ok();
  }
  if (key == "cost_mode") {
    auto m = parseCostMode(v);
    if (!m) return Status::inputError("key 'cost_mode': " + m.status().message());
    o->cost_mode = *m;
    return Status::ok();
  }
  if (key == "eta") {
    if (v == "auto") {
      o->eta.reset();
      return Status::ok();
    }
    double e = 0;
    Status s = number(&e, 0.0, true);
    if (s) o->eta = e;
    return s;
  }
  if (key == "eta_at_goal") {
    if (v == "auto") o->eta_at_goal = EtaAtGoal::kAuto;
    else if (v == "true") o->eta_at_goal = EtaAtGoal::kAlways;
    else if (v == "false") o->eta_at_goal = EtaAtGoal::kNever;
    else return Status::inputError("key 'eta_at_goal': expected auto, true or false, got '" + v + "'");
    return Status::ok();
  }
  if (key == "max_labels" || key == "max_greedy_steps") {
    auto x = toInteger(key, v, key == "max_labels" ? 1 : 0);
    if (!x) return x.status();
    (key == "max_labels" ? o->max_labels : o->max_greedy_steps) = *x;
    return Status::ok();
  }
  if (key == "memoise" || key == "moves_compose") {
    auto b = toBool(key, v);
    if (!b) return b.status();
    (key == "memoise" ? o->memoise : o->moves_compose) = *b;
    return Status::ok();
  }
  if (key == "dominance_epsilon") return number(&o->dominance_epsilon, 0.0, false);
  if (key == "weights.mu") return number(&o->weights.mu, 0.0, false);
  if (key == "weights.mg") return number(&o->weights.mg, 0.0, false);
  if (key == "weights.msigma") return number(&o->weights.msigma, 0.0, false);
  if (key == "weights.meuc") return number(&o->weights.meuc, 0.0, false);
  return Status::inputError(
      "unknown key '" + key +
      "' (expected one of: density, free_density, connection_radius, max_neighbours, door_approach, clearance_margin, seed, "
      "search, cost_mode, eta, eta_at_goal, observation_seed, max_labels, dominance_epsilon, max_greedy_steps, memoise, moves_compose, "
      "weights.mu, weights.mg, weights.msigma, weights.meuc)");
}

Result<BeliefPrmOptions> parseBeliefPrmOptions(const std::string& text, const std::string& source,
                                               const std::map<std::string, std::string>& overrides) {
  BeliefPrmOptions o;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    std::ostringstream m;
    m << source << ":" << e.mark.line + 1 << ":" << e.mark.column + 1 << ": YAML syntax error: " << e.msg;
    return Status::inputError(m.str());
  }
  auto at = [&](const YAML::Node& n) {
    std::ostringstream m;
    m << source;
    if (n.Mark().line >= 0) m << ":" << n.Mark().line + 1 << ":" << n.Mark().column + 1;
    return m.str();
  };
  if (root.IsDefined() && !root.IsNull()) {
    if (!root.IsMap()) return Status::inputError(at(root) + ": the top level must be a map");
    std::map<std::string, std::string> seen;
    for (const auto& entry : root) {
      const std::string key = entry.first.Scalar();
      const YAML::Node& value = entry.second;
      std::vector<std::pair<std::string, YAML::Node>> flat;
      if (key == "weights") {
        if (!value.IsMap()) return Status::inputError(at(value) + ": key 'weights' must be a map");
        for (const auto& w : value) flat.push_back({"weights." + w.first.Scalar(), w.second});
      } else {
        flat.push_back({key, value});
      }
      for (const auto& [k, node] : flat) {
        if (!node.IsScalar()) return Status::inputError(at(node) + ": key '" + k + "' must be a scalar");
        Status s = setBeliefPrmOption(&o, k, node.Scalar());
        if (!s) return Status::inputError(at(node) + ": " + s.message());
      }
    }
  }
  for (const auto& [k, v] : overrides) {
    Status s = setBeliefPrmOption(&o, k, v);
    if (!s) return Status::inputError("--set " + k + "=" + v + ": " + s.message());
  }
  return o;
}

Result<BeliefPrmOptions> loadBeliefPrmOptions(const std::string& path,
                                              const std::map<std::string, std::string>& overrides) {
  std::ifstream in(path);
  if (!in) return Status::notFound(path + ": cannot open belief_prm options file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseBeliefPrmOptions(ss.str(), path, overrides);
}

}  // namespace motion
}  // namespace mptp
