#include "mptp/task/table_attachment.h"

#include "mptp/common/config_reader.h"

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
  ConfigReader r(source);
  if (!config.IsDefined() || !config.IsMap()) {
    r.fail(config, "", "expected a map with key 'costs', found " + ConfigReader::describe(config));
    return r.status();
  }
  ConfigTable table;
  table.accept("costs").required()  // the tables are read below
      .accept("bounds")
      .boolean("symmetric", &symmetric_)
      .custom("infeasible",
              [this](ConfigReader& rd, const YAML::Node& n, const std::string& key) {
                if (!rd.expectList(n, key)) return;
                for (size_t i = 0; i < n.size(); ++i) {
                  const std::string k = ConfigReader::index(key, i);
                  if (!n[i].IsSequence() || n[i].size() != 2) {
                    rd.fail(n[i], k, "expected a [from, to] pair, found " + ConfigReader::describe(n[i]));
                    return;
                  }
                  const auto from = rd.text(n[i][0], ConfigReader::index(k, 0));
                  const auto to = rd.text(n[i][1], ConfigReader::index(k, 1));
                  if (!from || !to) return;
                  infeasible_.insert({*from, *to});
                }
              })
      .custom("door_triggers", [this](ConfigReader& rd, const YAML::Node& n, const std::string& key) {
        if (!rd.expectList(n, key)) return;
        door_triggers_.clear();
        for (size_t i = 0; i < n.size(); ++i) {
          const auto t = rd.text(n[i], ConfigReader::index(key, i));
          if (!t) return;
          door_triggers_.insert(*t);
        }
      });
  table.read(r, config);
  if (!r.ok()) return r.status();
  try {
    Status s = readTable(config["costs"], "costs", source, &costs_);
    if (!s) return s;
    if (!ConfigReader::absent(config["bounds"])) {
      has_bounds_ = true;
      s = readTable(config["bounds"], "bounds", source, &bounds_);
      if (!s) return s;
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
      answer.successor.roadmap_edits.insert(RoadmapEdit::openDoor(to));
    } else {
      answer.successor.roadmap_edits.clear();
    }
  }
  answer.values.external = external;
  answer.values.bound = bound;
  return answer;
}

AttachmentValues TableAttachment::lowerBound(const AttachmentQuery& query) const {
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
  AttachmentValues lb;
  lb.external = external;
  lb.bound = bound;
  return lb;
}

namespace detail {
void registerBuiltinAttachments(AttachmentRegistry& registry) {
  (void)registry.add("table", [] { return std::unique_ptr<SemanticAttachment>(new TableAttachment()); });
}
}  // namespace detail

}  // namespace task
}  // namespace mptp
