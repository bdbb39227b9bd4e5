#include "mptp/motion/belief_prm_options.h"

#include <utility>

namespace mptp {
namespace motion {

ConfigTable beliefPrmOptionTable(BeliefPrmOptions* o) {
  const Range positive = Range::above(0.0);
  const Range non_negative = Range::atLeast(0.0);
  ConfigTable weights;
  weights.number("mu", &o->weights.mu, non_negative)
      .number("mg", &o->weights.mg, non_negative)
      .number("msigma", &o->weights.msigma, non_negative)
      .number("meuc", &o->weights.meuc, non_negative);
  ConfigTable t;
  t.number("density", &o->roadmap.density, positive)
      .integer("min_region_samples", &o->roadmap.min_region_samples, 0)
      .text("free_density",
            [](const std::string&) -> Status {
              return Status::inputError(
                  "no longer an option: density is now the paper's d, samples per m^2 of free space over the "
                  "whole map (regions get the samples that fall in them); remove free_density");
            })
      .number("connection_radius", &o->roadmap.connection_radius, positive)
      .integer("max_neighbours", &o->roadmap.max_neighbours, 0)
      .number("door_approach", &o->roadmap.door_approach, positive)
      .number("clearance_margin", &o->roadmap.clearance_margin, non_negative)
      .integer("seed", &o->roadmap.seed, 0)
      .text("search",
            [o](const std::string& v) -> Status {
              auto s = parseSearchAlgorithm(v);
              if (!s) return s.status();
              o->search = *s;
              return Status::ok();
            })
      .text("cost_mode",
            [o](const std::string& v) -> Status {
              auto m = parseCostMode(v);
              if (!m) return m.status();
              o->cost_mode = *m;
              return Status::ok();
            })
      .custom("eta",
              [o, positive](ConfigReader& r, const YAML::Node& n, const std::string& key) {
                if (n.IsDefined() && n.IsScalar() && n.Scalar() == "auto") {
                  o->eta.reset();
                } else if (auto e = r.number(n, key, positive)) {
                  o->eta = *e;
                }
              })
      .text("eta_at_goal",
            [o](const std::string& v) -> Status {
              if (v == "auto") o->eta_at_goal = EtaAtGoal::kAuto;
              else if (v == "true") o->eta_at_goal = EtaAtGoal::kAlways;
              else if (v == "false") o->eta_at_goal = EtaAtGoal::kNever;
              else return Status::inputError("expected auto, true or false, found '" + v + "'");
              return Status::ok();
            })
      .integer("observation_seed", &o->observation_seed, 0)
      .integer("max_labels", &o->max_labels, 1)
      .number("dominance_epsilon", &o->dominance_epsilon, non_negative)
      .integer("max_greedy_steps", &o->max_greedy_steps, 0)
      .boolean("memoise", &o->memoise)
      .integer("memo_max_entries", &o->memo_max_entries, 0)
      .boolean("moves_compose", &o->moves_compose)
      .section("weights", std::move(weights));
  return t;
}

Status setBeliefPrmOption(BeliefPrmOptions* o, const std::string& key, const std::string& v) {
  return beliefPrmOptionTable(o).set(key, v);
}

Result<BeliefPrmOptions> parseBeliefPrmOptions(const std::string& text, const std::string& source,
                                               const std::map<std::string, std::string>& overrides) {
  auto root = parseYamlText(text, source);
  if (!root) return root.status();
  BeliefPrmOptions o;
  const ConfigTable table = beliefPrmOptionTable(&o);
  ConfigReader r(source);
  table.read(r, *root);
  if (!r.ok()) return r.status();
  for (const auto& [k, v] : overrides) {
    Status s = table.set(k, v);
    if (!s) return s;
  }
  return o;
}

Result<BeliefPrmOptions> loadBeliefPrmOptions(const std::string& path,
                                              const std::map<std::string, std::string>& overrides) {
  auto text = readTextFile(path, "belief_prm options file");
  if (!text) return text.status();
  return parseBeliefPrmOptions(*text, path, overrides);
}

}  // namespace motion
}  // namespace mptp
