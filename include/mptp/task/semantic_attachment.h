/**
 * @file semantic_attachment.h
 * @brief The semantic-attachment API (DESIGN.md §3; the paper's "external
 *        module", after Bernardini et al. 2017's external advisors).
 *
 * A module registers under a name and declares the indirect functions it
 * computes (V^ind, e.g. `external`, `bound`) and the trigger functions it
 * reads (e.g. `triggered`, `expanded`). Both default to 0 in every ground
 * instance. Call semantics, as in the paper's domains: when a ground action
 * starts, its at-start effects set its own trigger atoms (e.g.
 * (triggered s c1) to 1); the module is then called once for that action,
 * with those trigger atoms and the GeometricContext of the state the action
 * starts from. It returns the indirect values, which that action's effects
 * use (e.g. (at end (increase (act-cost) (external)))), a feasibility
 * verdict, the motion plan and the successor context.
 */
#ifndef MPTP_TASK_SEMANTIC_ATTACHMENT_H
#define MPTP_TASK_SEMANTIC_ATTACHMENT_H

#include <yaml-cpp/yaml.h>

#include <array>
#include <chrono>
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "mptp/common/status.h"
#include "mptp/task/roadmap_edit.h"

namespace mptp {
namespace task {

/// @brief The geometric part of a search state: where the robot is on the
///        roadmap, its belief, and the roadmap edits made so far (opened
///        doors, added edges). A value type, hashed for duplicate detection,
///        so sibling branches never see each other's edits.
struct GeometricContext {
  std::string location;      ///< current region (or door) name; "" = unknown
  int roadmap_node = -1;     ///< roadmap node id, -1 = none
  std::array<double, 3> mean{{0.0, 0.0, 0.0}};        ///< x [m], y [m], theta [rad]
  std::array<double, 9> covariance{{0, 0, 0, 0, 0, 0, 0, 0, 0}};  ///< row-major 3x3
  /// Sorted: automatic doors opened (their edge added to the roadmap), and
  /// discs blocked for the whole plan (task/roadmap_edit.h).
  std::set<RoadmapEdit> roadmap_edits;
  /// Attachment-specific data; both fields take part in hash() and ==.
  std::string extension_key;
  std::vector<double> extension;

  std::size_t hash() const;
  bool operator==(const GeometricContext& o) const;
  bool operator!=(const GeometricContext& o) const { return !(*this == o); }
};

/// @brief std::hash-compatible functor.
struct GeometricContextHash {
  std::size_t operator()(const GeometricContext& c) const { return c.hash(); }
};

/// @brief A ground trigger atom with the value the action's at-start effects gave it.
struct TriggerAtom {
  std::string function;           ///< e.g. "triggered"
  std::vector<std::string> args;  ///< e.g. {"s", "c1"}
  double value = 0.0;             ///< e.g. 1
};

/// @brief What the module is asked: one ground action that starts.
struct AttachmentQuery {
  std::string action;              ///< schema name, e.g. "goto_region"
  std::vector<std::string> args;   ///< e.g. {"r", "s", "c1"}
  std::vector<TriggerAtom> triggers;
};

/// @brief One point of a motion plan with its belief covariance.
struct Waypoint {
  double x = 0, y = 0, theta = 0;
  std::array<double, 9> covariance{{0, 0, 0, 0, 0, 0, 0, 0, 0}};
};

/**
 * @brief The indirect values a module computes for one action: the ones every
 *        motion module of the paper's domains gives, as named fields, and an
 *        open map for a domain's own extras. The PDDL domain reads them by the
 *        indirect function's name: `(external)` is `external`, `(bound)` is
 *        `bound`, any other name an optional field or an extra.
 */
struct AttachmentValues {
  double external = 0.0;              ///< (external): the action's cost
  double bound = 0.0;                 ///< (bound): the uncertainty the domain checks (tr Σ at the goal)
  std::optional<double> length;       ///< (length): path length [m]
  std::optional<double> sum_trace;    ///< (sum_trace): Σ tr Σ over the path's beliefs
  std::optional<double> goal_trace;   ///< (goal_trace): tr Σ at the goal
  std::map<std::string, double> extras;  ///< any other indirect function, by name

  /// @brief The value of indirect function `name`; 0 if the module gave none
  ///        (indirect functions default to 0, DESIGN.md §3).
  double get(const std::string& name) const;
  /// @brief True if the module gave a value for `name` (external and bound always).
  bool has(const std::string& name) const;
  /// @brief Sets the field named `name`, or the extra `name`.
  void set(const std::string& name, double value);
  /// @brief Every value given, by name (messages, logs, the JSON plan).
  std::map<std::string, double> byName() const;
  /// @brief The inverse of byName().
  static AttachmentValues fromNames(const std::map<std::string, double>& values);
  bool operator==(const AttachmentValues& o) const;
  bool operator!=(const AttachmentValues& o) const { return !(*this == o); }
};

/// @brief What the module answers.
struct AttachmentAnswer {
  AttachmentValues values;
  bool feasible = true;
  std::string reason;                    ///< why infeasible (empty when feasible)
  std::vector<Waypoint> motion_plan;     ///< may be empty (e.g. `table`)
  GeometricContext successor;
};

/// @brief The abstract module.
class SemanticAttachment {
 public:
  virtual ~SemanticAttachment() = default;
  /// @brief The registry name, e.g. "table".
  virtual std::string name() const = 0;
  /// @brief Indirect functions computed, e.g. {"external", "bound"}.
  virtual std::set<std::string> indirectFunctions() const = 0;
  /// @brief Trigger functions read, e.g. {"triggered", "expanded"}.
  virtual std::set<std::string> triggerFunctions() const = 0;
  /// @brief Configures from YAML; `source` names the file in errors.
  virtual Status configure(const YAML::Node& config, const std::string& source) = 0;
  /// @brief Loads a YAML file and calls configure().
  Status configureFromFile(const std::string& path);
  /// @brief Evaluates one starting action from context `in`.
  virtual Result<AttachmentAnswer> evaluate(const AttachmentQuery& query,
                                            const GeometricContext& in) = 0;
  /// @brief Evaluates several actions starting from the same context (a
  ///        search state's successors); one round trip for remote modules.
  ///        The default calls evaluate() for each.
  virtual std::vector<Result<AttachmentAnswer>> evaluateBatch(const std::vector<AttachmentQuery>& queries,
                                                              const GeometricContext& in);
  /// @brief Evaluates query i from *contexts[i] (a parallel batch of the
  ///        planner, from several states). The default calls evaluateBatch()
  ///        once per run of queries from the same context.
  virtual std::vector<Result<AttachmentAnswer>> evaluateEach(const std::vector<AttachmentQuery>& queries,
                                                             const std::vector<const GeometricContext*>& contexts);
  /// @brief What the admissibility of lowerBound() rests on, beyond exact
  ///        argument, e.g. "its trace floor takes the Jacobians at nominal
  ///        poses, scaled by 0.25"; "" = nothing (a proof). The planner names
  ///        it in an "optimal" status and checks every answer against its bound.
  virtual std::string lowerBoundAssumption() const { return ""; }
  /// @brief A digest of everything that determines the module's answers
  ///        (e.g. its roadmap and configuration), so that two instances can be
  ///        checked to be the same module (remote workers); "" = unknown.
  virtual std::string fingerprint() const { return ""; }
  /// @brief Work still running at `deadline` (none: no deadline) is cut
  ///        short: a query answers StatusCode::kTimeLimit (and is not
  ///        memoised), and configure() (e.g. a roadmap's construction) stops
  ///        with kTimeLimit. The planner sets its time limit here for a
  ///        solve; the planning facade for the attachment's construction.
  ///        Ignored by default.
  virtual void setDeadline(std::optional<std::chrono::steady_clock::time_point> deadline) { (void)deadline; }
  /// @brief True if evaluate() may run on several threads at once (the
  ///        planner's thread pool); false by default.
  virtual bool concurrentEvaluate() const { return false; }
  /// @brief How many queries of one evaluateBatch() the module answers at
  ///        once (e.g. remote workers); 1 by default.
  virtual int batchParallelism() const { return 1; }
  /// @brief lowerBound() for several queries; the default calls it for each.
  virtual std::vector<AttachmentValues> lowerBoundBatch(
      const std::vector<AttachmentQuery>& queries) const;
  /// @brief The context of the initial state (e.g. the robot's start node and
  ///        belief); empty by default.
  virtual GeometricContext initialContext() const { return GeometricContext(); }
  /// @brief True if a direct move never costs more than a detour through an
  ///        intermediate region and is feasible whenever the detour is (the
  ///        triangle inequality of the module's move costs); the planner then
  ///        skips moves into regions where nothing but leaving can happen
  ///        (transit_pruning.h). False by default.
  virtual bool movesCompose() const { return false; }
  /// @brief Beliefs (covariances) that differ by less than this in the PSD
  ///        order [m² + rad²] are alike for the module's costs; the planner's
  ///        default state-dominance tolerance. 0 by default.
  virtual double beliefDominanceEpsilon() const { return 0.0; }
  /// @brief The same module, on the same roadmap and with the same state,
  ///        answering under cost mode `mode` (the planning facade's cache
  ///        shares one roadmap across cost modes). nullptr: not supported
  ///        (the caller makes a new instance); kInputError for an unknown mode.
  virtual Result<std::unique_ptr<SemanticAttachment>> withCostMode(const std::string& mode) {
    (void)mode;
    return std::unique_ptr<SemanticAttachment>();
  }
  /// @brief Context-free lower bounds on the indirect values (for heuristics);
  ///        must never overestimate what evaluate() can return.
  virtual AttachmentValues lowerBound(const AttachmentQuery& query) const = 0;
};

using AttachmentFactory = std::function<std::unique_ptr<SemanticAttachment>()>;

/// @brief In-process registry of attachments by name (built-ins: "table").
class AttachmentRegistry {
 public:
  static AttachmentRegistry& instance();
  /// @brief Registers a factory; an error if the name is taken.
  Status add(const std::string& name, AttachmentFactory factory);
  /// @brief A new instance; notFound lists the registered names.
  Result<std::unique_ptr<SemanticAttachment>> create(const std::string& name) const;
  std::vector<std::string> names() const;

 private:
  AttachmentRegistry();
  mutable std::mutex mutex_;
  std::map<std::string, AttachmentFactory> factories_;
};

namespace detail {
/// Registers the built-in attachments (defined next to each of them), so
/// that they exist even when the core is linked statically.
void registerBuiltinAttachments(AttachmentRegistry& registry);
}  // namespace detail

}  // namespace task
}  // namespace mptp

/// @brief Registers `Class` (default-constructible) under `name_literal` at
///        static-initialisation time. Use in a .cpp file of the core.
#define MPTP_REGISTER_ATTACHMENT(Class, name_literal)                               \
  namespace {                                                                     \
  const bool mptp_attachment_registered_##Class =                                 \
      ::mptp::task::AttachmentRegistry::instance()                                \
          .add(name_literal, [] { return std::unique_ptr<::mptp::task::SemanticAttachment>(new Class()); }) \
          .isOk();                                                                \
  }

#endif  // MPTP_TASK_SEMANTIC_ATTACHMENT_H
