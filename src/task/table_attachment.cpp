#include "mptp/task/table_attachment.h"

namespace mptp {
namespace task {

namespace {

Status readTable(const YAML::Node& node, const std::string& key, const std::string& source,
                 std::map<std::pair<std::string, std::string>, double>* out) {
  if (!node.IsMap()) return Status::inputError(source + ": '" + key + "' must be a map {from: {to: value}}");
  for (const auto& row : node) {
    const std::string from = row.first.as<std::string>();
    if (!row.second.IsMap()) {
      return Status::inputError(source + ": '" + key + "." + from + "' must be a map {to: value}");
    }
    for (const auto& cell : row.second) {
      const std::string to = cell.first.as<std::string>();
      double v = 0;
      try {
        v = cell.second.as<double>();
      } catch (const YAML::Exception&) {
        return Status::inputError(source + ": '" + key + "." + from + "." + to + "' must be a number");
      }
      (*out)[{from, to}] = v;
    }
  }
  return Status::ok();
}

}  // namespace

Status TableAttachment::configure(const YAML::Node& config, const std::string& source) {
  source_ = source;
  costs_.clear();
  bounds_.clear();
  infeasible_.clear();
  has_bounds_ = false;
  symmetric_ = false;
  door_triggers_ = {"expanded"};
  try {
    if (!config.IsMap()) return Status::inputError(source + ": expected a map with key 'costs'");
    static const std::set<std::string> kKeys{"costs", "bounds", "symmetric", "infeasible", "door_triggers"};
    for (const auto& kv : config) {
      const std::string k = kv.first.as<std::string>();
      if (!kKeys.count(k)) {
        return Status::inputError(source + ": unknown key '" + k +
                                  "' (expected costs, bounds, symmetric, infeasible, door_triggers)");
      }
    }
    if (!config["costs"]) return Status::inputError(source + ": missing key 'costs'");
    Status s = readTable(config["costs"], "costs", source, &costs_);
    if (!s) return s;
    if (config["bounds"]) {
      has_bounds_ = true;
      s = readTable(config["bounds"], "bounds", source, &bounds_);
      if (!s) return s;
    }
    if (config["symmetric"]) symmetric_ = config["symmetric"].as<bool>();
    if (config["infeasible"]) {
      for (const auto& pair : config["infeasible"]) {
        if (!pair.IsSequence() || pair.size() != 2) {
          return Status::inputError(source + ": 'infeasible' entries must be [from, to] pairs");
        }
        infeasible_.insert({pair[0].as<std::string>(), pair[1].as<std::string>()});
      }
    }
    if (config["door_triggers"]) {
      door_triggers_.clear();
      for (const auto& t : config["door_triggers"]) door_triggers_.insert(t.as<std::string>());
    }
  } catch (const YAML::Exception& e) {
    return Status::inputError(source + ": " + e.msg);
  }
  return Status::ok();
}

const double* TableAttachment::lookup(const Table& t, const std::string& from, const std::string& to) const {
  auto it = t.find({from, to});
  if (it != t.end()) return &it->second;
  if (symmetric_) {
    it = t.find({to, from});
    if (it != t.end()) return &it->second;
  }
  return nullptr;
}

const double* TableAttachment::cost(const std::string& from, const std::string& to) const {
  return lookup(costs_, from, to);
}

Result<AttachmentAnswer> TableAttachment::evaluate(const AttachmentQuery& query, const GeometricContext& in) {
  AttachmentAnswer answer;
  answer.successor = in;
  double external = 0, bound = 0;
  for (const auto& t : query.triggers) {
    if (t.value == 0.0) continue;
    if (t.args.size() < 2) {
      return Status::inputError("table attachment: trigger atom (" + t.function +
                                " ...) of " + query.action + " needs two arguments (from, to)");
    }
    const std::string& from = t.args[0];
    const std::string& to = t.args[1];
    const double* c = lookup(costs_, from, to);
    if (!c) {
      return Status::notFound("table attachment: no cost for pair (" + from + ", " + to + ") in '" +
                              source_ + "' (needed by " + query.action + ")");
    }
    external += *c;
    if (has_bounds_) {
      const double* b = lookup(bounds_, from, to);
      if (!b) {
        return Status::notFound("table attachment: no bound for pair (" + from + ", " + to +
                                ") in '" + source_ + "'");
      }
      bound += *b;
    }
    if (infeasible_.count({from, to}) || (symmetric_ && infeasible_.count({to, from}))) {
      answer.feasible = false;
      answer.reason = "pair (" + from + ", " + to + ") is marked infeasible in '" + source_ + "'";
    }
    answer.successor.location = to;
    if (door_triggers_.count(t.function)) {
      answer.successor.roadmap_edits.insert(to);
    } else {
      answer.successor.roadmap_edits.clear();
    }
  }
  answer.values["external"] = external;
  answer.values["bound"] = bound;
  return answer;
}

std::map<std::string, double> TableAttachment::lowerBound(const AttachmentQuery& query) const {
  // The table is exact and context-free, so the exact value is a lower bound;
  // unknown pairs give 0 (evaluate() reports them).
  double external = 0, bound = 0;
  for (const auto& t : query.triggers) {
    if (t.value == 0.0 || t.args.size() < 2) continue;
    if (const double* c = lookup(costs_, t.args[0], t.args[1])) external += *c;
    if (has_bounds_) {
      if (const double* b = lookup(bounds_, t.args[0], t.args[1])) bound += *b;
    }
  }
  return {{"external", external}, {"bound", bound}};
}

namespace detail {
void registerBuiltinAttachments(AttachmentRegistry& registry) {
  (void)registry.add("table", [] { return std::unique_ptr<SemanticAttachment>(new TableAttachment()); });
}
}  // namespace detail

}  // namespace task
}  // namespace mptp
