/**
 * @file table_attachment.h
 * @brief The fixed-cost attachment "table": reads (from, to) costs from YAML,
 *        so that the validator and the planner are testable without the
 *        motion planner.
 *
 * YAML:
 * @code
 * costs:              # value of (external) for a trigger atom (f from to)
 *   s: {c1: 12.5, c2: 20.0}
 * bounds:             # optional: value of (bound); absent -> bound = 0
 *   s: {c1: 0.4}
 * symmetric: true     # optional (default false): a missing (a, b) uses (b, a)
 * infeasible: [[s, c9]]   # optional: pairs whose verdict is infeasible
 * door_triggers: [expanded]  # optional (default [expanded])
 * @endcode
 *
 * Mapping: every trigger atom with a non-zero value and at least two
 * arguments contributes the pair (first argument, second argument): for the
 * office (triggered ?from ?to) -> (from, to); for the corridor
 * (triggered ?from ?to) -> (room, room) or (door, room) and
 * (expanded ?r ?d) -> (room, door). `external` is the sum of the pairs'
 * costs and `bound` the sum of their bounds. An unknown pair is a notFound
 * error that names the pair and the file. The successor context records the
 * second argument of the last pair as its location; a pair from a
 * door trigger adds the door to roadmap_edits, any other pair clears them
 * (the paper removes the door edge once the robot has passed).
 */
#ifndef MPTP_TASK_TABLE_ATTACHMENT_H
#define MPTP_TASK_TABLE_ATTACHMENT_H

#include <map>
#include <set>
#include <string>
#include <utility>

#include "mptp/task/semantic_attachment.h"

namespace mptp {
namespace task {

class TableAttachment : public SemanticAttachment {
 public:
  std::string name() const override { return "table"; }
  std::set<std::string> indirectFunctions() const override { return {"external", "bound"}; }
  std::set<std::string> triggerFunctions() const override { return {"triggered", "expanded"}; }
  Status configure(const YAML::Node& config, const std::string& source) override;
  Result<AttachmentAnswer> evaluate(const AttachmentQuery& query,
                                    const GeometricContext& in) override;
  AttachmentValues lowerBound(const AttachmentQuery& query) const override;

  /// @brief Cost of (from, to), honouring `symmetric`; nullptr if unknown.
  const double* cost(const std::string& from, const std::string& to) const;

 private:
  using Table = std::map<std::pair<std::string, std::string>, double>;
  const double* lookup(const Table& t, const std::string& from, const std::string& to) const;

  std::string source_ = "<unconfigured>";
  Table costs_, bounds_;
  bool has_bounds_ = false;
  bool symmetric_ = false;
  std::set<std::pair<std::string, std::string>> infeasible_;
  std::set<std::string> door_triggers_{"expanded"};
};

}  // namespace task
}  // namespace mptp

#endif  // MPTP_TASK_TABLE_ATTACHMENT_H
