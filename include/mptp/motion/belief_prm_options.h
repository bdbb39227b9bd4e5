/**
 * @file belief_prm_options.h
 * @brief Options of the belief-PRM module and their loader from
 *        config/belief_prm.yaml (which documents every key, unit and default),
 *        with `--set KEY=VALUE` style overrides.
 */
#ifndef MPTP_MOTION_BELIEF_PRM_OPTIONS_H
#define MPTP_MOTION_BELIEF_PRM_OPTIONS_H

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "mptp/common/config_reader.h"
#include "mptp/common/status.h"
#include "mptp/motion/cost.h"
#include "mptp/motion/roadmap.h"

namespace mptp {
namespace motion {

/// @brief Where the uncertainty budget η applies for region goals.
enum class EtaAtGoal {
  kAuto,    ///< at region goals iff the world has no automatic doors (office: yes; corridor: only at doors)
  kAlways,  ///< every region goal (paper, office domain)
  kNever,   ///< only at door-front nodes (paper, corridor domain)
};

struct BeliefPrmOptions {
  RoadmapOptions roadmap;                             ///< density, min_region_samples, ... seed
  SearchAlgorithm search = SearchAlgorithm::kBestFirst;
  CostMode cost_mode = CostMode::kMptp;
  CostWeights weights;
  std::optional<double> eta;                          ///< unset: the world's parameters.eta (none: no budget)
  EtaAtGoal eta_at_goal = EtaAtGoal::kAuto;
  std::uint64_t observation_seed = 1;                 ///< global seed of the simulated observations
  long max_labels = 200000;                           ///< best-first label budget per query
  double dominance_epsilon = 0.02;                    ///< [m² + rad²], see SearchProblem
  long max_greedy_steps = 0;                          ///< 0: the number of roadmap nodes
  bool memoise = true;
  /// The memo's bound: past it the least recently used answer is dropped
  /// (recomputed if asked again, with the same result). 0: no bound.
  long memo_max_entries = 50000;
  bool moves_compose = true;                          ///< SemanticAttachment::movesCompose (see belief_prm.yaml)
};

/**
 * @brief Reads options from a belief_prm YAML file, then applies `overrides`
 *        (dotted keys as in the file, e.g. "weights.msigma" -> "2.5"). Every
 *        key is optional (defaults as in BeliefPrmOptions); unknown keys and
 *        bad values are kInputError naming file:line:column (or "--set KEY")
 *        and the key; a missing file is kNotFound.
 */
Result<BeliefPrmOptions> loadBeliefPrmOptions(const std::string& path,
                                              const std::map<std::string, std::string>& overrides = {});

/// @brief As loadBeliefPrmOptions, from YAML text ("" = all defaults).
Result<BeliefPrmOptions> parseBeliefPrmOptions(const std::string& yaml_text, const std::string& source_name,
                                               const std::map<std::string, std::string>& overrides = {});

/**
 * @brief The keys of a belief_prm file with `options` as their destinations
 *        (ranges included), for ConfigTable::read and ConfigTable::set; a
 *        reader of a larger map (BeliefPrmAttachment::configure) adds its own
 *        keys to it. `options` must outlive the table.
 */
ConfigTable beliefPrmOptionTable(BeliefPrmOptions* options);

/// @brief Sets one option from its textual value (the YAML/--set syntax);
///        errors are "--set KEY=VALUE: key 'KEY': <why>".
Status setBeliefPrmOption(BeliefPrmOptions* options, const std::string& key, const std::string& value);

}  // namespace motion
}  // namespace mptp

#endif  // MPTP_MOTION_BELIEF_PRM_OPTIONS_H
