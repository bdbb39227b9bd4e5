#include "mptp/motion/belief_search.h"

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <string>
#include <utility>

namespace mptp {
namespace motion {

namespace {
double planarDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a.head<2>() - b.head<2>()).norm();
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
                           const NodeVisibility& visibility)
    : roadmap_(roadmap),
      propagator_(propagator),
      visibility_(visibility),
      floor_(std::make_unique<TraceFloor>(roadmap, propagator)) {}

BeliefSearch::~BeliefSearch() = default;

/// Beliefs of path prefixes from the start of one query: entry 0 is the start;
/// child(parent, node) propagates entry `parent` onto `node` once. A prefix's
/// belief depends only on the prefix (the simulated observations are keyed by
/// node), so sharing it is bit-identical to propagating it again.
namespace {
/// A best-first label: a path prefix from the start, with its costs.
struct SearchLabel {
  int node;
  int parent;
  int extra;  ///< extra edge used to arrive, -1 static
  int entry;  ///< prefix-cache entry with the belief
  double len, tr, g, f;
  bool terminal;
  bool dead;
  bool opened;  ///< expanded once
};
/// Per-node copy of what dominance needs, contiguous for the scans.
struct LabelSummary {
  double g, tr;
  Eigen::Matrix3d cov;
  int id;
};
/// A child queued at its lower bound, propagated when popped.
struct PendingChild {
  int parent;
  int to;
  double length;
  int extra;
  double f_lb;  ///< its key
  int last;     ///< index of the last child of the same expansion (children are sorted by f_lb)
};
using OpenEntry = std::pair<double, int>;  ///< (key, label id >= 0 or -(pending index + 1))
}  // namespace

/// Storage of the searches, kept between queries so that a query does not
/// allocate (and page-fault) its tables afresh.
struct BeliefSearch::CacheStorage {
  std::vector<SearchLabel> labels;
  std::vector<PendingChild> pending;
  std::vector<std::vector<LabelSummary>> at;  ///< per node; only `touched` ones are non-empty
  std::vector<int> touched;
  std::vector<OpenEntry> open;
  std::vector<char> is_goal, on_path;
  /// A prefix: its belief, last node, and its first child / next sibling in
  /// the prefix tree (-1: none); `failed` marks a propagation that failed.
  struct Entry {
    belief::Belief b;
    int node;
    int first_child = -1;
    int next_sibling = -1;
    bool failed = false;
  };
  std::vector<Entry> entries;
};

/// One query's buffers: a spare set if there is one, else a new one; given
/// back when the query ends.
struct BeliefSearch::StorageLease {
  const BeliefSearch& search;
  std::unique_ptr<CacheStorage> storage;
  explicit StorageLease(const BeliefSearch& s) : search(s) {
    std::lock_guard<std::mutex> lock(s.storage_mutex_);
    if (!s.spare_storage_.empty()) {
      storage = std::move(s.spare_storage_.back());
      s.spare_storage_.pop_back();
    }
    if (!storage) storage = std::make_unique<CacheStorage>();
  }
  ~StorageLease() {
    std::lock_guard<std::mutex> lock(search.storage_mutex_);
    search.spare_storage_.push_back(std::move(storage));
  }
  StorageLease(const StorageLease&) = delete;
  StorageLease& operator=(const StorageLease&) = delete;
  CacheStorage& operator*() const { return *storage; }
};

/// Beliefs of path prefixes from the start of one query, as a tree: entry 0 is
/// the start; child(parent, node) propagates entry `parent` onto `node` once
/// (later calls find it among the parent's children). A prefix's belief
/// depends only on the prefix (the simulated observations are keyed by node),
/// so sharing it is bit-identical to propagating it again.
struct BeliefSearch::PrefixCache {
  using Entry = CacheStorage::Entry;
  const BeliefSearch& search;
  const SearchProblem& p;
  std::vector<Entry>& entries;
  PropagationCounters counters;

  PrefixCache(const BeliefSearch& s, const SearchProblem& problem, CacheStorage& storage)
      : search(s), p(problem), entries(storage.entries) {
    entries.clear();
    entries.push_back({problem.start_belief, problem.start_node});
  }
  /// The entry of `parent` extended by `node`, or -1 if the propagation fails.
  int child(int parent, int node) {
    for (int c = entries[static_cast<size_t>(parent)].first_child; c >= 0;
         c = entries[static_cast<size_t>(c)].next_sibling)
      if (entries[static_cast<size_t>(c)].node == node) return entries[static_cast<size_t>(c)].failed ? -1 : c;
    return newChild(parent, node);
  }
  /// child() for a (parent, node) never asked before (the label search asks
  /// each once): skips the lookup.
  int newChild(int parent, int node) {
    auto b = search.propagator_.propagateEdge(entries[static_cast<size_t>(parent)].b, search.roadmap_.node(node).pose,
                                              node, search.visibility_.observable(node, p.open_doors), p.noise_seed,
                                              &counters);
    const int id = static_cast<int>(entries.size());
    Entry e;
    e.node = node;
    e.next_sibling = entries[static_cast<size_t>(parent)].first_child;
    const bool ok = b.isOk();
    if (ok) e.b = std::move(b).value();
    e.failed = !ok;
    entries.push_back(std::move(e));
    entries[static_cast<size_t>(parent)].first_child = id;
    return ok ? id : -1;
  }
  const belief::Belief& belief(int id) const { return entries[static_cast<size_t>(id)].b; }
};

const CostToGo& BeliefSearch::costToGo(const std::vector<int>& goals, const std::vector<ExtraEdge>& extra,
                                       CostMode mode, const CostWeights& w,
                                       const std::vector<KeepOut>& keep_out) const {
  double wlen = 0, wsig = 0;
  switch (mode) {
    case CostMode::kMptp: wlen = w.mu; wsig = w.msigma; break;
    case CostMode::kPetlon: wlen = w.mu; break;
    case CostMode::kSigmaEuclidean: wsig = w.msigma; break;
    case CostMode::kEuclidean: break;
  }
  std::string key;
  auto put = [&key](const void* d, size_t n) { key.append(static_cast<const char*>(d), n); };
  put(&wlen, sizeof wlen);
  put(&wsig, sizeof wsig);
  const std::uint64_t ng = goals.size();
  put(&ng, sizeof ng);
  put(goals.data(), goals.size() * sizeof(int));
  for (const auto& x : extra) {
    put(&x.a, sizeof x.a);
    put(&x.b, sizeof x.b);
    put(&x.length, sizeof x.length);
  }
  if (!keep_out.empty()) {
    key += "keep_out";
    for (const auto& k : keep_out) {
      put(k.centre.data(), 2 * sizeof(double));
      put(&k.radius, sizeof k.radius);
    }
  }
  {
    std::lock_guard<std::mutex> lock(tables_mutex_);
    auto it = tables_.find(key);
    if (it != tables_.end()) return *it->second;
  }
  // Built outside the lock; if another query built the same table meanwhile,
  // its copy (identical) is kept.
  auto t = std::make_unique<CostToGo>(CostToGo::build(roadmap_, *floor_, goals, extra, wlen, wsig, keep_out));
  std::lock_guard<std::mutex> lock(tables_mutex_);
  return *tables_.emplace(std::move(key), std::move(t)).first->second;
}

void BeliefSearch::neighbours(const SearchProblem& p, int node, std::vector<Neighbour>* out) const {
  out->clear();
  for (const auto& e : roadmap_.edges(node)) out->push_back({e.to, e.length, -1});
  for (size_t i = 0; i < p.extra_edges.size(); ++i) {
    const auto& x = p.extra_edges[i];
    if (x.a == node) out->push_back({x.b, x.length, static_cast<int>(i)});
    else if (x.b == node) out->push_back({x.a, x.length, static_cast<int>(i)});
  }
  if (!p.keep_out.empty()) {
    const Eigen::Vector2d from = roadmap_.node(node).pose.head<2>();
    out->erase(std::remove_if(out->begin(), out->end(),
                              [&](const Neighbour& nb) {
                                return entersKeepOut(p.keep_out, from, roadmap_.node(nb.to).pose.head<2>());
                              }),
               out->end());
  }
}

std::vector<BeliefSearch::Neighbour> BeliefSearch::neighbours(const SearchProblem& p, int node) const {
  std::vector<Neighbour> out;
  neighbours(p, node, &out);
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

SearchOutcome BeliefSearch::greedyToward(const SearchProblem& p, int goal, PrefixCache* cache,
                                         const CostToGo& table, double min_terminal, double ub) const {
  SearchOutcome out;
  double len = 0, tr = 0;
  const auto& goal_pose = roadmap_.node(goal).pose;
  std::vector<char> visited(roadmap_.nodes().size(), 0);
  std::vector<int> path{0};  // prefix-cache entries
  std::vector<int> path_extra{-1};  // extra edge used to reach each path entry
  std::vector<double> path_len{0.0};  // length of the edge to each path entry
  visited[static_cast<size_t>(p.start_node)] = 1;
  // Every node is entered at most once and left back at most once.
  const long max_steps =
      p.max_greedy_steps > 0 ? p.max_greedy_steps : 2 * static_cast<long>(roadmap_.nodes().size());
  // Where the step cost does not depend on Σ only the chosen neighbour is propagated.
  const bool trace_free = p.mode == CostMode::kPetlon || p.mode == CostMode::kEuclidean;
  bool reached = p.start_node == goal;
  std::vector<Neighbour> nbs;
  std::vector<std::pair<double, size_t>> order;
  for (long step = 0; step < max_steps && !reached; ++step) {
    if ((step & 63) == 63 && p.deadline && std::chrono::steady_clock::now() >= *p.deadline) {
      SearchOutcome cut;
      cut.deadline_reached = true;
      cut.reason = "greedy: cut short by the deadline";
      return cut;
    }
    const int cur_id = path.back();
    const int cur = cache->entries[static_cast<size_t>(cur_id)].node;
    neighbours(p, cur, &nbs);
    int best_id = -1, best_extra = -1;
    if (trace_free) {
      order.clear();
      for (size_t k = 0; k < nbs.size(); ++k) {
        if (visited[static_cast<size_t>(nbs[k].to)]) continue;
        const auto& pose = roadmap_.node(nbs[k].to).pose;
        order.push_back({additiveCost(p.mode, p.weights, nbs[k].length, 0.0) + p.weights.mg * planarDistance(pose, goal_pose),
                         k});
      }
      std::stable_sort(order.begin(), order.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      for (const auto& [c, k] : order) {
        ++out.labels_generated;
        const int id = cache->child(cur_id, nbs[k].to);
        if (id < 0) continue;
        best_id = id;
        best_extra = nbs[k].extra;
        break;
      }
    } else {
      // The choice is the neighbour of least c (first in adjacency order on a
      // tie). c >= c_lb = step cost at a trace floor + MG·cG with a floor that
      // is exact algebra (labelFloor on landmark-free nodes, else 0), so
      // neighbours are propagated in c_lb order and the scan stops once c_lb
      // reaches the best c found: the same choice, far fewer EKF steps.
      const double cur_floor = TraceFloor::labelFloor(cache->belief(cur_id).cov);
      order.clear();
      for (size_t k = 0; k < nbs.size(); ++k) {
        if (visited[static_cast<size_t>(nbs[k].to)]) continue;  // never revisit: take the next best
        const auto& pose = roadmap_.node(nbs[k].to).pose;
        const double tr_lb = floor_->clean(nbs[k].to) ? cur_floor * (1.0 - 1e-9) : 0.0;  // rounding margin
        order.push_back({additiveCost(p.mode, p.weights, nbs[k].length, tr_lb) +
                             p.weights.mg * planarDistance(pose, goal_pose),
                         k});
      }
      std::sort(order.begin(), order.end());
      double best_c = std::numeric_limits<double>::infinity();
      size_t best_k = nbs.size();
      for (const auto& [c_lb, k] : order) {
        if (c_lb > best_c) break;
        const auto& nb = nbs[k];
        const int id = cache->child(cur_id, nb.to);
        ++out.labels_generated;
        if (id < 0) continue;
        const double c = additiveCost(p.mode, p.weights, nb.length, cache->belief(id).cov.trace()) +
                         p.weights.mg * planarDistance(roadmap_.node(nb.to).pose, goal_pose);
        if (c < best_c || (c == best_c && k < best_k)) {
          best_c = c;
          best_k = k;
          best_id = id;
          best_extra = nb.extra;
        }
      }
    }
    if (best_id < 0) {
      // Dead end (every neighbour visited): back up to the previous node,
      // which then takes its next best unvisited neighbour (depth first).
      if (path.size() <= 1) {
        out.reason = "greedy: no path toward goal node " + std::to_string(goal) + " (every branch is a dead end)";
        return out;
      }
      ++out.labels_expanded;
      len -= path_len.back();
      tr -= cache->belief(path.back()).cov.trace();
      path.pop_back();
      path_extra.pop_back();
      path_len.pop_back();
      continue;
    }
    ++out.labels_expanded;
    const int best_node = cache->entries[static_cast<size_t>(best_id)].node;
    const belief::Belief& bb = cache->belief(best_id);
    double step_len = 0;
    for (const auto& nb : nbs)
      if (nb.to == best_node && nb.extra == best_extra) {
        step_len = nb.length;
        break;
      }
    len += step_len;
    tr += bb.cov.trace();
    if (std::isfinite(ub) && !(additiveCost(p.mode, p.weights, len, tr) +
                                   table.h(best_node, TraceFloor::labelFloor(bb.cov)) + min_terminal <
                               ub)) {
      out.reason = "greedy: run toward goal node " + std::to_string(goal) + " cannot beat the incumbent";
      return out;
    }
    visited[static_cast<size_t>(best_node)] = 1;
    reached = best_node == goal;
    path.push_back(best_id);
    path_extra.push_back(best_extra);
    path_len.push_back(step_len);
  }
  if (!reached) {
    out.reason = "greedy: step limit reached toward goal node " + std::to_string(goal);
    return out;
  }
  for (size_t i = 0; i < path.size(); ++i) {
    const auto& e = cache->entries[static_cast<size_t>(path[i])];
    out.path.push_back({e.node, roadmap_.node(e.node).pose, e.b});
    if (path_extra[i] >= 0) out.doors_traversed.push_back(p.extra_edges[static_cast<size_t>(path_extra[i])].door);
  }
  finish(p, &out);
  return out;
}

double BeliefSearch::minTerminal(const SearchProblem& p) const {
  if (p.goal_nodes.empty()) return 0.0;
  const auto& start_pose = roadmap_.node(p.start_node).pose;
  double m = std::numeric_limits<double>::infinity();
  for (int g : p.goal_nodes)
    m = std::min(m, terminalCost(p.mode, p.weights, planarDistance(start_pose, roadmap_.node(g).pose)));
  return m;
}

SearchOutcome BeliefSearch::greedyWith(const SearchProblem& p, PrefixCache* cache, double ub) const {
  SearchOutcome best;
  best.reason = p.goal_nodes.empty() ? "no goal nodes" : "greedy: no run reached a goal node";
  long expanded = 0, generated = 0;
  const CostToGo& table = costToGo(p.goal_nodes, p.extra_edges, p.mode, p.weights, p.keep_out);
  const double min_terminal = minTerminal(p);
  for (int g : p.goal_nodes) {
    const double run_ub = best.found && best.feasible ? std::min(ub, best.cost) : ub;
    SearchOutcome o = greedyToward(p, g, cache, table, min_terminal, run_ub);
    if (o.deadline_reached) return o;
    expanded += o.labels_expanded;
    generated += o.labels_generated;
    if (isBetter(o, best)) best = std::move(o);
  }
  best.predicts = cache->counters.predicts;
  best.updates = cache->counters.updates;
  best.labels_expanded = expanded;
  best.labels_generated = generated;
  return best;
}

SearchOutcome BeliefSearch::greedy(const SearchProblem& p) const {
  StorageLease lease(*this);
  PrefixCache cache(*this, p, *lease);
  return greedyWith(p, &cache, std::numeric_limits<double>::infinity());
}

bool BeliefSearch::shortestPath(const SearchProblem& p, SearchOutcome* out) const {
  const CostToGo& t = costToGo(p.goal_nodes, p.extra_edges, CostMode::kPetlon, p.weights, p.keep_out);
  *out = SearchOutcome();
  if (!std::isfinite(t.dist[static_cast<size_t>(p.start_node)])) {
    out->reason = "best_first: no path to a goal node";
    return true;
  }
  PropagationCounters counters;
  out->path.push_back({p.start_node, roadmap_.node(p.start_node).pose, p.start_belief});
  int cur = p.start_node;
  const size_t limit = roadmap_.nodes().size();
  while (t.next[static_cast<size_t>(cur)] >= 0) {
    const int nx = t.next[static_cast<size_t>(cur)];
    const int xi = t.next_extra[static_cast<size_t>(cur)];
    const auto& pose = roadmap_.node(nx).pose;
    auto b = propagator_.propagateEdge(out->path.back().belief, pose, nx, visibility_.observable(nx, p.open_doors),
                                       p.noise_seed, &counters);
    if (!b || out->path.size() > limit) return false;  // let the label search handle it
    if (xi >= 0) out->doors_traversed.push_back(p.extra_edges[static_cast<size_t>(xi)].door);
    out->path.push_back({nx, pose, std::move(b).value()});
    cur = nx;
  }
  out->predicts = counters.predicts;
  out->updates = counters.updates;
  out->labels_expanded = static_cast<long>(out->path.size());
  out->labels_generated = static_cast<long>(out->path.size());
  finish(p, out);
  return true;
}

SearchOutcome BeliefSearch::bestFirst(const SearchProblem& p) const {
  // Where neither the cost nor the feasibility depends on Σ (PETLON without η),
  // the cost alone decides: the answer is the shortest roadmap path.
  const bool sigma_matters =
      p.enforce_eta || p.mode == CostMode::kMptp || p.mode == CostMode::kSigmaEuclidean;
  if (!sigma_matters) {
    SearchOutcome o;
    if (shortestPath(p, &o)) return o;
  }
  StorageLease lease(*this);
  CacheStorage& st = *lease;
  PrefixCache cache(*this, p, st);
  const size_t n = roadmap_.nodes().size();
  if (st.is_goal.size() != n) st.is_goal.assign(n, 0);
  if (st.on_path.size() != n) st.on_path.assign(n, 0);
  std::vector<char>& is_goal = st.is_goal;  // reset before returning
  for (int g : p.goal_nodes) is_goal[static_cast<size_t>(g)] = 1;
  const auto& start_pose = roadmap_.node(p.start_node).pose;

  // Heuristic (cost_to_go.h): never overestimates the remaining cost.
  double min_terminal = std::numeric_limits<double>::infinity();
  for (int g : p.goal_nodes)
    min_terminal = std::min(min_terminal, terminalCost(p.mode, p.weights,
                                                       planarDistance(start_pose, roadmap_.node(g).pose)));
  if (p.goal_nodes.empty()) min_terminal = 0;
  const CostToGo& table = costToGo(p.goal_nodes, p.extra_edges, p.mode, p.weights, p.keep_out);
  const TraceFloor& floor = *floor_;
  auto h = [&](int node, double label_floor) { return table.h(node, label_floor) + min_terminal; };

  using Label = SearchLabel;
  using Summary = LabelSummary;
  using Pending = PendingChild;
  const double eps = std::max(0.0, p.dominance_epsilon);
  const Eigen::Matrix3d eps_i = eps * Eigen::Matrix3d::Identity();
  const double eps_g = p.mode == CostMode::kPetlon ? 0.0 : p.weights.msigma * eps;
  // Buffers kept between queries (CacheStorage); cleared here, capacity kept.
  std::vector<Label>& labels = st.labels;
  labels.clear();
  if (st.at.size() != n) st.at.assign(n, {});
  for (int v : st.touched) st.at[static_cast<size_t>(v)].clear();
  st.touched.clear();
  std::vector<std::vector<Summary>>& at = st.at;
  auto atList = [&](int node) -> std::vector<Summary>& {
    auto& l = at[static_cast<size_t>(node)];
    if (l.empty()) st.touched.push_back(node);
    return l;
  };
  using Entry = OpenEntry;
  std::vector<Entry>& heap = st.open;
  heap.clear();
  struct Open {
    std::vector<Entry>& h;
    bool empty() const { return h.empty(); }
    const Entry& top() const { return h.front(); }
    void push(const Entry& e) {
      h.push_back(e);
      std::push_heap(h.begin(), h.end(), std::greater<Entry>());
    }
    void pop() {
      std::pop_heap(h.begin(), h.end(), std::greater<Entry>());
      h.pop_back();
    }
  } open{heap};
  // No incumbent bound inside the search: greedy runs afterwards, pruned by the answer.
  const double ub = std::numeric_limits<double>::infinity();

  labels.push_back({p.start_node, -1, -1, 0, 0.0, 0.0, 0.0,
                    h(p.start_node, TraceFloor::labelFloor(p.start_belief.cov)), false, false, false});
  atList(p.start_node).push_back({0.0, p.start_belief.cov.trace(), p.start_belief.cov, 0});
  open.push({labels[0].f, 0});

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
      o.path.push_back({l.node, roadmap_.node(l.node).pose, cache.belief(l.entry)});
      if (l.extra >= 0) o.doors_traversed.push_back(p.extra_edges[static_cast<size_t>(l.extra)].door);
    }
    finish(p, &o);
    return o;
  };
  std::vector<char>& on_path = st.on_path;  // all 0 between expansions
  std::vector<Neighbour> nbs;

  // A child is queued at its lower bound f_lb and propagated only when popped
  // (lazy expansion): children that the search never reaches cost no EKF step.
  std::vector<Pending>& pending = st.pending;
  pending.clear();
  // Admits the propagated child of `parent` over `nb` (dominance, then the open list).
  auto admitChild = [&](int parent_id, const Pending& nb) {
    const Label& cur = labels[static_cast<size_t>(parent_id)];
    const int entry = cache.newChild(cur.entry, nb.to);  // each (label, neighbour) is queued once
    if (entry < 0) return;
    const belief::Belief& b = cache.belief(entry);
    Label l{nb.to, parent_id, nb.extra, entry, cur.len + nb.length, 0.0, 0.0, 0.0, false, false, false};
    const double l_tr = b.cov.trace();
    l.tr = cur.tr + l_tr;
    l.g = additiveCost(p.mode, p.weights, l.len, l.tr);
    l.f = l.g + h(nb.to, TraceFloor::labelFloor(b.cov));
    if (!(l.f < ub)) return;
    auto& list = atList(nb.to);
    for (const Summary& o : list)
      if (o.g <= l.g + eps_g && (!sigma_matters || (o.tr <= l_tr + 3 * eps && psdLessEqual(o.cov, b.cov + eps_i))))
        return;  // dominated
    bool any_dead = false;
    for (const Summary& o : list) {
      if (l.g <= o.g && (!sigma_matters || (l_tr <= o.tr && psdLessEqual(b.cov, o.cov)))) {
        labels[static_cast<size_t>(o.id)].dead = true;
        any_dead = true;
      }
    }
    if (any_dead)
      list.erase(std::remove_if(list.begin(), list.end(),
                                [&](const Summary& o) { return labels[static_cast<size_t>(o.id)].dead; }),
                 list.end());
    if (static_cast<long>(labels.size()) >= p.max_labels) {
      limit = true;
      return;
    }
    list.push_back({l.g, l_tr, b.cov, static_cast<int>(labels.size())});
    labels.push_back(l);
    open.push({l.f, static_cast<int>(labels.size() - 1)});
  };

  long pops = 0;
  bool cut = false;
  while (!open.empty() && !limit) {
    if ((++pops & 63) == 0 && p.deadline && std::chrono::steady_clock::now() >= *p.deadline) {
      cut = true;
      break;
    }
    const auto [f, code] = open.top();
    open.pop();
    if (!(f < ub)) break;  // only unreachable labels are left
    if (code < 0) {  // a queued child: propagate it now (unless its parent was dominated meanwhile)
      const int k = -code - 1;
      const Pending pc = pending[static_cast<size_t>(k)];
      if (labels[static_cast<size_t>(pc.parent)].dead) continue;  // and so are its later siblings
      if (k < pc.last) open.push({pending[static_cast<size_t>(k) + 1].f_lb, -(k + 1) - 1});
      admitChild(pc.parent, pc);
      continue;
    }
    const int id = code;
    if (labels[static_cast<size_t>(id)].dead) continue;
    if (labels[static_cast<size_t>(id)].terminal) {
      SearchOutcome o = build(id);
      if (o.feasible) {
        best = std::move(o);
        break;  // f-ordered with an admissible h: the first feasible goal is the cheapest
      }
      if (isBetter(o, best)) best = std::move(o);
      continue;
    }
    const Label cur = labels[static_cast<size_t>(id)];
    if (!cur.opened) {
      ++expanded;
      labels[static_cast<size_t>(id)].opened = true;
    }
    if (!cur.opened && is_goal[static_cast<size_t>(cur.node)]) {
      Label t = cur;
      t.parent = id;
      t.extra = -1;
      t.terminal = true;
      t.f = cur.g + terminalCost(p.mode, p.weights, planarDistance(start_pose, roadmap_.node(cur.node).pose));
      labels.push_back(t);
      open.push({t.f, static_cast<int>(labels.size() - 1)});
    }
    for (int k = id; k >= 0; k = labels[static_cast<size_t>(k)].parent) on_path[static_cast<size_t>(labels[static_cast<size_t>(k)].node)] = 1;
    const double cur_floor = TraceFloor::labelFloor(cache.belief(cur.entry).cov);
    neighbours(p, cur.node, &nbs);
    // The children, sorted by f_lb; only the first is queued, each popped
    // child queues its next sibling (partial expansion: the open list holds
    // one entry per expansion instead of one per child).
    const size_t first = pending.size();
    for (const auto& nb : nbs) {
      if (on_path[static_cast<size_t>(nb.to)]) continue;
      // f lower bound before propagating: a landmark-free child keeps at least the floor.
      const bool clean = floor.clean(nb.to);
      const double tr_lb = clean ? std::max(floor.nodeTrace(nb.to), cur_floor) : floor.nodeTrace(nb.to);
      const double f_lb = additiveCost(p.mode, p.weights, cur.len + nb.length, cur.tr + tr_lb) +
                          h(nb.to, clean ? cur_floor : 0.0);
      if (!(f_lb < ub)) continue;
      pending.push_back({id, nb.to, nb.length, nb.extra, f_lb, 0});
    }
    if (pending.size() > first) {
      std::stable_sort(pending.begin() + static_cast<std::ptrdiff_t>(first), pending.end(),
                       [](const Pending& a, const Pending& b) { return a.f_lb < b.f_lb; });
      const int last = static_cast<int>(pending.size()) - 1;
      for (size_t k = first; k < pending.size(); ++k) pending[k].last = last;
      open.push({pending[first].f_lb, -static_cast<int>(first) - 1});
    }
    for (int k = id; k >= 0; k = labels[static_cast<size_t>(k)].parent) on_path[static_cast<size_t>(labels[static_cast<size_t>(k)].node)] = 0;
  }

  for (int g : p.goal_nodes) is_goal[static_cast<size_t>(g)] = 0;
  if (cut) {
    SearchOutcome o;
    o.deadline_reached = true;
    o.reason = "best_first: cut short by the deadline after " + std::to_string(pops) + " labels";
    return o;
  }
  // Greedy (the paper's Algorithm 2) as a floor on the answer's quality: a run
  // that provably cannot beat the best-first answer is abandoned early.
  SearchOutcome incumbent = greedyWith(p, &cache, best.found && best.feasible ? best.cost : std::numeric_limits<double>::infinity());
  const long greedy_expanded = incumbent.labels_expanded, greedy_generated = incumbent.labels_generated;
  SearchOutcome result = isBetter(best, incumbent) ? std::move(best) : std::move(incumbent);
  result.predicts = cache.counters.predicts;
  result.updates = cache.counters.updates;
  result.labels_expanded = greedy_expanded + expanded;
  result.labels_generated = greedy_generated + static_cast<long>(labels.size());
  result.limit_reached = limit;
  return result;
}

}  // namespace motion
}  // namespace mptp
