#include "mptp/motion/belief_search.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <utility>

namespace mptp {
namespace motion {

namespace {

double planarDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a.head<2>() - b.head<2>()).norm();
}

/// The part of the search cost added by one step onto a node of trace `tr`
/// over an edge of `length` (greedy's choice adds MG·cG to it).
double stepCost(CostMode mode, const CostWeights& w, double length, double tr) {
  switch (mode) {
    case CostMode::kMptp: return w.mu * length + w.msigma * tr;
    case CostMode::kPetlon: return w.mu * length;
    case CostMode::kSigmaEuclidean: return w.msigma * tr;
    case CostMode::kEuclidean: return 0.0;
  }
  return 0.0;
}

}  // namespace

bool isBetter(const SearchOutcome& a, const SearchOutcome& b) {
  if (a.found != b.found) return a.found;
  if (!a.found) return false;
  if (a.feasible != b.feasible) return a.feasible;
  return a.cost < b.cost;
}

bool psdLessEqual(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  // B − A is PSD iff all seven principal minors are >= 0 (not only the leading
  // ones). Closed form, no eigen-solver error (Eigen's computeDirect is off by
  // ~1e-9 relative on repeated eigenvalues); tolerances scale with the entries.
  const Eigen::Matrix3d d = 0.5 * ((b - a) + (b - a).transpose());
  const double s = std::max({a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff(), 1e-300});
  const double tol = 1e-12;
  for (int i = 0; i < 3; ++i)
    if (d(i, i) < -tol * s) return false;
  const double m01 = d(0, 0) * d(1, 1) - d(0, 1) * d(0, 1);
  const double m02 = d(0, 0) * d(2, 2) - d(0, 2) * d(0, 2);
  const double m12 = d(1, 1) * d(2, 2) - d(1, 2) * d(1, 2);
  if (m01 < -tol * s * s || m02 < -tol * s * s || m12 < -tol * s * s) return false;
  return d.determinant() >= -tol * s * s * s;
}

BeliefSearch::BeliefSearch(const Roadmap& roadmap, const BeliefPropagator& propagator,
                           NodeVisibility& visibility)
    : roadmap_(roadmap), propagator_(propagator), visibility_(visibility) {}

std::vector<BeliefSearch::Neighbour> BeliefSearch::neighbours(const SearchProblem& p, int node) const {
  std::vector<Neighbour> out;
  for (const auto& e : roadmap_.edges(node)) out.push_back({e.to, e.length, -1});
  for (size_t i = 0; i < p.extra_edges.size(); ++i) {
    const auto& x = p.extra_edges[i];
    if (x.a == node) out.push_back({x.b, x.length, static_cast<int>(i)});
    else if (x.b == node) out.push_back({x.a, x.length, static_cast<int>(i)});
  }
  return out;
}

void BeliefSearch::finish(const SearchProblem& p, SearchOutcome* out) const {
  out->found = !out->path.empty();
  if (!out->found) {
    out->feasible = false;
    return;
  }
  out->length = 0;
  out->sum_trace = 0;
  for (size_t i = 1; i < out->path.size(); ++i) {
    out->length += planarDistance(out->path[i].pose, out->path[i - 1].pose);
    out->sum_trace += out->path[i].belief.cov.trace();
  }
  out->goal_node = out->path.back().node;
  out->goal_trace = out->path.back().belief.cov.trace();
  out->cost = additiveCost(p.mode, p.weights, out->length, out->sum_trace) +
              terminalCost(p.mode, p.weights, planarDistance(out->path.front().pose, out->path.back().pose));
  if (!usesBeliefs(p.mode) || !p.enforce_eta) {
    out->feasible = true;
    out->reason = "ok";
  } else if (out->goal_trace <= p.eta) {
    out->feasible = true;
    out->reason = "ok";
  } else {
    out->feasible = false;
    out->reason = "goal trace " + std::to_string(out->goal_trace) + " exceeds eta " + std::to_string(p.eta) +
                  " at node " + std::to_string(out->goal_node);
  }
}

Result<SearchOutcome> BeliefSearch::evaluate(const SearchProblem& p, const std::vector<int>& nodes) const {
  if (nodes.empty()) return Status::inputError("path evaluation: empty path");
  for (int n : nodes)
    if (n < 0 || static_cast<size_t>(n) >= roadmap_.nodes().size())
      return Status::inputError("path evaluation: node " + std::to_string(n) + " is not in the roadmap");
  SearchOutcome out;
  PropagationCounters counters;
  out.path.push_back({nodes[0], roadmap_.node(nodes[0]).pose, p.start_belief});
  for (size_t i = 1; i < nodes.size(); ++i) {
    const int from = nodes[i - 1], to = nodes[i];
    const auto& pose = roadmap_.node(to).pose;
    if (!usesBeliefs(p.mode)) {  // Euclidean: no motion planning, no edges needed
      out.path.push_back({to, pose, out.path.back().belief});
      continue;
    }
    int via = -2;
    for (const auto& nb : neighbours(p, from))
      if (nb.to == to) {
        via = nb.extra;
        if (via < 0) break;  // prefer the static edge
      }
    if (via == -2)
      return Status::inputError("path evaluation: no edge between nodes " + std::to_string(from) + " and " +
                                std::to_string(to));
    if (via >= 0) out.doors_traversed.push_back(p.extra_edges[static_cast<size_t>(via)].door);
    auto b = propagator_.propagateEdge(out.path.back().belief, pose, to, visibility_.observable(to, p.open_doors),
                                       p.noise_seed, &counters);
    if (!b) return b.status();
    out.path.push_back({to, pose, std::move(b).value()});
  }
  out.predicts = counters.predicts;
  out.updates = counters.updates;
  finish(p, &out);
  return out;
}

SearchOutcome BeliefSearch::greedyToward(const SearchProblem& p, int goal, PropagationCounters* counters) const {
  SearchOutcome out;
  const auto& goal_pose = roadmap_.node(goal).pose;
  std::vector<char> visited(roadmap_.nodes().size(), 0);
  std::vector<PathNode> path{{p.start_node, roadmap_.node(p.start_node).pose, p.start_belief}};
  std::vector<std::string> doors;
  visited[static_cast<size_t>(p.start_node)] = 1;
  const long max_steps = p.max_greedy_steps > 0 ? p.max_greedy_steps : static_cast<long>(roadmap_.nodes().size());
  bool reached = p.start_node == goal;
  for (long step = 0; step < max_steps && !reached; ++step) {
    const int cur = path.back().node;
    double best_c = std::numeric_limits<double>::infinity();
    PathNode best;
    int best_extra = -1;
    for (const auto& nb : neighbours(p, cur)) {
      if (visited[static_cast<size_t>(nb.to)]) continue;  // never revisit: take the next best
      const auto& pose = roadmap_.node(nb.to).pose;
      auto b = propagator_.propagateEdge(path.back().belief, pose, nb.to,
                                         visibility_.observable(nb.to, p.open_doors), p.noise_seed, counters);
      ++out.labels_generated;
      if (!b) continue;
      const double c = stepCost(p.mode, p.weights, nb.length, b->cov.trace()) +
                       p.weights.mg * planarDistance(pose, goal_pose);
      if (c < best_c) {
        best_c = c;
        best = {nb.to, pose, std::move(b).value()};
        best_extra = nb.extra;
      }
    }
    if (best.node < 0) {
      out.reason = "greedy: dead end at node " + std::to_string(cur) + " toward goal node " + std::to_string(goal);
      return out;
    }
    ++out.labels_expanded;
    visited[static_cast<size_t>(best.node)] = 1;
    if (best_extra >= 0) doors.push_back(p.extra_edges[static_cast<size_t>(best_extra)].door);
    reached = best.node == goal;
    path.push_back(std::move(best));
  }
  if (!reached) {
    out.reason = "greedy: step limit reached toward goal node " + std::to_string(goal);
    return out;
  }
  out.path = std::move(path);
  out.doors_traversed = std::move(doors);
  finish(p, &out);
  return out;
}

SearchOutcome BeliefSearch::greedy(const SearchProblem& p) const {
  SearchOutcome best;
  best.reason = p.goal_nodes.empty() ? "no goal nodes" : "greedy: no run reached a goal node";
  PropagationCounters counters;
  long expanded = 0, generated = 0;
  for (int g : p.goal_nodes) {
    SearchOutcome o = greedyToward(p, g, &counters);
    expanded += o.labels_expanded;
    generated += o.labels_generated;
    if (isBetter(o, best)) best = std::move(o);
  }
  best.predicts = counters.predicts;
  best.updates = counters.updates;
  best.labels_expanded = expanded;
  best.labels_generated = generated;
  return best;
}

SearchOutcome BeliefSearch::bestFirst(const SearchProblem& p) const {
  SearchOutcome incumbent = greedy(p);
  const long greedy_expanded = incumbent.labels_expanded, greedy_generated = incumbent.labels_generated;
  const long greedy_predicts = incumbent.predicts, greedy_updates = incumbent.updates;
  const size_t n = roadmap_.nodes().size();
  std::vector<char> is_goal(n, 0);
  for (int g : p.goal_nodes) is_goal[static_cast<size_t>(g)] = 1;
  const auto& start_pose = roadmap_.node(p.start_node).pose;

  // Heuristic: never overestimates the remaining cost.
  std::vector<double> h(n, 0.0);
  double min_terminal = std::numeric_limits<double>::infinity();
  for (int g : p.goal_nodes)
    min_terminal = std::min(min_terminal, terminalCost(p.mode, p.weights,
                                                       planarDistance(start_pose, roadmap_.node(g).pose)));
  if (p.goal_nodes.empty()) min_terminal = 0;
  for (size_t i = 0; i < n; ++i) {
    if (p.mode == CostMode::kMptp || p.mode == CostMode::kPetlon) {
      double d = std::numeric_limits<double>::infinity();
      for (int g : p.goal_nodes) d = std::min(d, planarDistance(roadmap_.node(static_cast<int>(i)).pose,
                                                                roadmap_.node(g).pose));
      h[i] = std::min(p.weights.mg, p.weights.mu) * (std::isfinite(d) ? d : 0.0);
    } else {
      h[i] = min_terminal;
    }
  }

  struct Label {
    int node;
    int parent;
    int extra;  ///< extra edge used to arrive, -1 static
    belief::Belief b;
    double len, tr, g, f;
    bool terminal;
    bool dead;
  };
  // Where neither the cost nor the feasibility depends on Σ (PETLON without η),
  // the cost alone decides dominance: the search is A*.
  const bool sigma_matters =
      p.enforce_eta || p.mode == CostMode::kMptp || p.mode == CostMode::kSigmaEuclidean;
  /// Per-node copy of what dominance needs, contiguous for the scans.
  struct Summary {
    double g, tr;
    Eigen::Matrix3d cov;
    int id;
  };
  const double eps = std::max(0.0, p.dominance_epsilon);
  const Eigen::Matrix3d eps_i = eps * Eigen::Matrix3d::Identity();
  const double eps_g = p.mode == CostMode::kPetlon ? 0.0 : p.weights.msigma * eps;
  std::vector<Label> labels;
  std::vector<std::vector<Summary>> at(n);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const double ub = incumbent.found && incumbent.feasible ? incumbent.cost : std::numeric_limits<double>::infinity();

  labels.push_back({p.start_node, -1, -1, p.start_belief, 0.0, 0.0, 0.0, h[static_cast<size_t>(p.start_node)],
                    false, false});
  at[static_cast<size_t>(p.start_node)].push_back({0.0, p.start_belief.cov.trace(), p.start_belief.cov, 0});
  open.push({labels[0].f, 0});

  PropagationCounters counters;
  SearchOutcome best;  // best terminal found by this search
  best.reason = "best_first: no path to a goal node";
  long expanded = 0;
  bool limit = false;

  auto build = [&](int id) {
    SearchOutcome o;
    std::vector<int> chain;
    for (int k = id; k >= 0; k = labels[static_cast<size_t>(k)].parent) chain.push_back(k);
    std::reverse(chain.begin(), chain.end());
    for (int k : chain) {
      const Label& l = labels[static_cast<size_t>(k)];
      if (l.terminal) continue;  // copy of its parent
      o.path.push_back({l.node, roadmap_.node(l.node).pose, l.b});
      if (l.extra >= 0) o.doors_traversed.push_back(p.extra_edges[static_cast<size_t>(l.extra)].door);
    }
    finish(p, &o);
    return o;
  };
  auto onPath = [&](int id, int node) {
    for (int k = id; k >= 0; k = labels[static_cast<size_t>(k)].parent)
      if (labels[static_cast<size_t>(k)].node == node) return true;
    return false;
  };

  while (!open.empty() && !limit) {
    const auto [f, id] = open.top();
    open.pop();
    if (labels[static_cast<size_t>(id)].dead) continue;
    if (!(f < ub)) break;  // the incumbent is at least as good as anything left
    if (labels[static_cast<size_t>(id)].terminal) {
      SearchOutcome o = build(id);
      if (o.feasible) {
        best = std::move(o);
        break;  // f-ordered with an admissible h: the first feasible goal is the cheapest
      }
      if (isBetter(o, best)) best = std::move(o);
      continue;
    }
    ++expanded;
    const Label cur = labels[static_cast<size_t>(id)];
    if (is_goal[static_cast<size_t>(cur.node)]) {
      Label t = cur;
      t.parent = id;
      t.extra = -1;
      t.terminal = true;
      t.f = cur.g + terminalCost(p.mode, p.weights, planarDistance(start_pose, roadmap_.node(cur.node).pose));
      labels.push_back(t);
      open.push({t.f, static_cast<int>(labels.size() - 1)});
    }
    for (const auto& nb : neighbours(p, cur.node)) {
      if (onPath(id, nb.to)) continue;
      const auto& pose = roadmap_.node(nb.to).pose;
      auto b = propagator_.propagateEdge(cur.b, pose, nb.to, visibility_.observable(nb.to, p.open_doors),
                                         p.noise_seed, &counters);
      if (!b) continue;
      Label l{nb.to, id, nb.extra, std::move(b).value(), cur.len + nb.length, 0.0, 0.0, 0.0, false, false};
      l.tr = cur.tr + l.b.cov.trace();
      l.g = additiveCost(p.mode, p.weights, l.len, l.tr);
      l.f = l.g + h[static_cast<size_t>(nb.to)];
      if (!(l.f < ub)) continue;
      auto& list = at[static_cast<size_t>(nb.to)];
      const double l_tr = l.b.cov.trace();
      bool dominated = false;
      for (const Summary& o : list) {
        if (labels[static_cast<size_t>(o.id)].dead) continue;
        if (o.g <= l.g + eps_g && (!sigma_matters || (o.tr <= l_tr + 3 * eps && psdLessEqual(o.cov, l.b.cov + eps_i)))) {
          dominated = true;
          break;
        }
      }
      if (dominated) continue;
      for (const Summary& o : list) {
        Label& ol = labels[static_cast<size_t>(o.id)];
        if (!ol.dead && l.g <= o.g && (!sigma_matters || (l_tr <= o.tr && psdLessEqual(l.b.cov, o.cov))))
          ol.dead = true;
      }
      list.erase(std::remove_if(list.begin(), list.end(),
                                [&](const Summary& o) { return labels[static_cast<size_t>(o.id)].dead; }),
                 list.end());
      if (static_cast<long>(labels.size()) >= p.max_labels) {
        limit = true;
        break;
      }
      list.push_back({l.g, l_tr, l.b.cov, static_cast<int>(labels.size())});
      labels.push_back(std::move(l));
      const int nid = static_cast<int>(labels.size() - 1);
      open.push({labels.back().f, nid});
    }
  }

  SearchOutcome result = isBetter(best, incumbent) ? std::move(best) : std::move(incumbent);
  result.predicts = greedy_predicts + counters.predicts;
  result.updates = greedy_updates + counters.updates;
  result.labels_expanded = greedy_expanded + expanded;
  result.labels_generated = greedy_generated + static_cast<long>(labels.size());
  result.limit_reached = limit;
  return result;
}

}  // namespace motion
}  // namespace mptp
