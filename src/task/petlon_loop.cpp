#include "mptp/task/petlon_loop.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <map>
#include <sstream>
#include <unordered_map>
#include <utility>
#include <vector>

namespace mptp {
namespace task {

namespace {

/// A ground action as the attachment sees it: schema name and arguments.
using ActionKey = std::pair<std::string, std::vector<std::string>>;

/// One learned motion cost: the action, and the context it starts from.
struct LearnedKey {
  ActionKey action;
  GeometricContext from;
  bool operator==(const LearnedKey& o) const { return action == o.action && from == o.from; }
};

struct LearnedKeyHash {
  std::size_t operator()(const LearnedKey& k) const {
    std::size_t h = std::hash<std::string>()(k.action.first);
    for (const auto& a : k.action.second) h = h * 1000003u ^ std::hash<std::string>()(a);
    return h * 31u ^ k.from.hash();
  }
};

using LearnedCosts = std::unordered_map<LearnedKey, AttachmentAnswer, LearnedKeyHash>;

/// The context after an optimistically costed action: nothing is known of
/// where the robot is, so everything after it is costed optimistically too.
GeometricContext unknownContext() {
  GeometricContext c;
  c.extension_key = "petlon_loop:optimistic";
  return c;
}

/**
 * The attachment the task planner sees in one round: the learned answer
 * where the action was motion-planned from this very context, else the real
 * attachment's lower bound (optimistic, always feasible). It remembers the
 * queries it was asked, so that the loop can ask the real attachment the same.
 */
class OptimisticAttachment : public SemanticAttachment {
 public:
  OptimisticAttachment(SemanticAttachment& real, const LearnedCosts& learned,
                       std::map<ActionKey, AttachmentQuery>* queries)
      : real_(real), learned_(learned), queries_(queries) {}

  std::string name() const override { return real_.name() + " (petlon_loop, optimistic)"; }
  std::set<std::string> indirectFunctions() const override { return real_.indirectFunctions(); }
  std::set<std::string> triggerFunctions() const override { return real_.triggerFunctions(); }
  Status configure(const YAML::Node&, const std::string&) override { return Status::ok(); }
  GeometricContext initialContext() const override { return real_.initialContext(); }
  double beliefDominanceEpsilon() const override { return real_.beliefDominanceEpsilon(); }
  // movesCompose() stays false: optimistic costs need not obey the triangle
  // inequality that transit pruning relies on.

  Result<AttachmentAnswer> evaluate(const AttachmentQuery& query, const GeometricContext& in) override {
    ActionKey action{query.action, query.args};
    queries_->emplace(action, query);
    auto it = learned_.find(LearnedKey{action, in});
    if (it != learned_.end()) return it->second;
    AttachmentAnswer a;
    a.values = lowerBound(query);
    a.feasible = true;
    a.successor = unknownContext();
    return a;
  }

  AttachmentValues lowerBound(const AttachmentQuery& query) const override {
    ActionKey action{query.action, query.args};
    auto it = bounds_.find(action);
    if (it != bounds_.end()) return it->second;
    AttachmentValues lb = real_.lowerBound(query);
    bounds_.emplace(std::move(action), lb);
    return lb;
  }

 private:
  SemanticAttachment& real_;
  const LearnedCosts& learned_;
  std::map<ActionKey, AttachmentQuery>* queries_;
  mutable std::map<ActionKey, AttachmentValues> bounds_;
};

void addStats(SearchStats* total, const SearchStats& s) {
  total->expanded += s.expanded;
  total->generated += s.generated;
  total->duplicates += s.duplicates;
  total->dominated += s.dominated;
  total->infeasible_pruned += s.infeasible_pruned;
  total->transit_pruned += s.transit_pruned;
  total->stn_rejected += s.stn_rejected;
  total->heuristic_evaluations += s.heuristic_evaluations;
  total->peak_memory_mb = std::max(total->peak_memory_mb, s.peak_memory_mb);
}

}  // namespace

PlanResult planPetlonLoop(const pddl::GroundTask& task, SemanticAttachment& attachment, const PlannerOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  LearnedCosts learned;
  std::map<ActionKey, AttachmentQuery> queries;
  SearchStats total;
  auto finish = [&](PlanResult r, const std::string& what) {
    total.total_seconds = elapsed();
    r.stats = total;
    std::ostringstream m;
    m << "petlon_loop: " << what << " after " << total.loop_iterations << " task-planning round"
      << (total.loop_iterations == 1 ? "" : "s") << " and " << total.motion_queries << " motion quer"
      << (total.motion_queries == 1 ? "y" : "ies");
    if (!r.message.empty()) m << "; last round: " << r.message;
    r.message = m.str();
    return r;
  };
  try {
    while (true) {
      PlannerOptions round = options;
      round.on_plan = nullptr;  // a round's plans are optimistic: not the loop's
      if (options.time_limit > 0) {
        const double left = options.time_limit - elapsed();
        if (left <= 0) {
          PlanResult r;
          r.status = PlanStatus::kTimeLimit;
          r.message = "the time limit of " + std::to_string(options.time_limit) +
                      " s passed before a plan had all its motion costs learned";
          return finish(r, "time limit");
        }
        round.time_limit = left;
      }
      ++total.loop_iterations;
      OptimisticAttachment optimistic(attachment, learned, &queries);
      TemporalPlanner planner(task, &optimistic, round);
      PlanResult r = planner.solve();
      addStats(&total, r.stats);
      if (!r.hasPlan()) return finish(r, "no plan");
      // Motion-plan the plan's actions in the order they start, each from the
      // context the previous one left.
      std::vector<const PlanStep*> moves;
      for (const auto& s : r.steps)
        if (s.attachment_called) moves.push_back(&s);
      std::stable_sort(moves.begin(), moves.end(),
                       [](const PlanStep* a, const PlanStep* b) { return a->start < b->start; });
      GeometricContext ctx = options.initial_context;
      bool all_learned = true;
      for (const PlanStep* s : moves) {
        ActionKey action{s->action, s->args};
        auto q = queries.find(action);
        if (q == queries.end()) {
          PlanResult err;
          err.status = PlanStatus::kInputError;
          err.message = "internal: the planner never asked for " + s->actionString();
          return finish(err, "error");
        }
        LearnedKey key{action, ctx};
        auto it = learned.find(key);
        if (it == learned.end()) {
          all_learned = false;
          const auto a0 = Clock::now();
          Result<AttachmentAnswer> a = attachment.evaluate(q->second, ctx);
          total.attachment_seconds += std::chrono::duration<double>(Clock::now() - a0).count();
          ++total.motion_queries;
          ++total.attachment_calls;
          if (!a) {
            PlanResult err;
            err.status = a.status().code() == StatusCode::kTransportFailure ? PlanStatus::kTransportFailure
                         : a.status().code() == StatusCode::kTimeLimit       ? PlanStatus::kTimeLimit
                                                                             : PlanStatus::kInputError;
            err.message = "attachment '" + attachment.name() + "' failed on " + s->actionString() + ": " +
                          a.status().message();
            return finish(err, "error");
          }
          it = learned.emplace(std::move(key), std::move(a).value()).first;
        }
        ctx = it->second.successor;
      }
      if (all_learned) {
        total.first_plan_seconds = elapsed();
        r.improvements = {{total.first_plan_seconds, r.cost}};
        return finish(r, r.status == PlanStatus::kOptimal ? "optimal" : "plan (not proven optimal)");
      }
    }
  } catch (const std::exception& e) {
    PlanResult err;
    err.status = PlanStatus::kInputError;
    err.message = std::string("internal error: ") + e.what();
    return finish(err, "error");
  }
}

}  // namespace task
}  // namespace mptp
