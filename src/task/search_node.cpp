// The search node (planner_internal.h): its state key for duplicate
// detection, covariance dominance, its heuristic values, the initial node.
#include "planner_internal.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace mptp {
namespace task {

namespace {

void appendBytes(std::string& s, const void* p, size_t n) { s.append(static_cast<const char*>(p), n); }

}  // namespace

std::string TemporalPlanner::Impl::stateKey(const Node& n, bool with_belief) const {
  std::string k;
  k.reserve(n.facts.size() * 8 + n.vars.size() * 8 + 64);
  appendBytes(k, n.facts.data(), n.facts.size() * sizeof(std::uint64_t));
  for (size_t v = 0; v < n.vars.size(); ++v) {
    if (metric_only_[v]) continue;
    appendBytes(k, &n.vars[v], sizeof(double));
  }
  for (const auto& r : n.running) {
    appendBytes(k, &r.action, sizeof(int));
    appendBytes(k, &r.duration, sizeof(double));
    for (double x : r.indirect) appendBytes(k, &x, sizeof(double));
  }
  const char flag = n.has_infeasible ? 1 : 0;
  k.push_back(flag);
  const GeometricContext& c = n.context;
  k += c.location;
  k.push_back('\0');
  appendBytes(k, &c.roadmap_node, sizeof(int));
  for (const auto& e : c.roadmap_edits) {
    k += e.toString();
    k.push_back('\0');
  }
  k += c.extension_key;
  k.push_back('\0');
  if (with_belief) {
    appendBytes(k, c.mean.data(), sizeof(double) * 3);
    appendBytes(k, c.covariance.data(), sizeof(double) * 9);
    for (double x : c.extension) appendBytes(k, &x, sizeof(double));
  }
  return k;
}

std::vector<RelaxedRunningEnd> TemporalPlanner::Impl::relaxedRunning(const Node& n) const {
  std::vector<RelaxedRunningEnd> out;
  for (const auto& r : n.running) {
    RelaxedRunningEnd e;
    e.ground_action = r.action;
    e.pre = relaxed_end_pre_[static_cast<size_t>(r.action)];
    e.add = relaxed_end_add_[static_cast<size_t>(r.action)];
    // The metric increase its end will cause, now that its values are known.
    const GroundAction& ga = task_.actions[static_cast<size_t>(r.action)];
    Node tmp;
    tmp.facts = n.facts;
    tmp.vars = n.vars;
    applyEffects(ga.end_effects, withIndirect(n.vars, r.indirect), r.duration, &tmp);
    e.cost = metric_monotone_ ? std::max(0.0, metricValue(tmp.vars, 0.0) - metricValue(n.vars, 0.0)) : 0.0;
    out.push_back(std::move(e));
  }
  return out;
}

double TemporalPlanner::Impl::admissibleH(const Node& n) {
  if (opt_.heuristic == HeuristicKind::kBlind) return 0.0;
  const auto running = relaxedRunning(n);
  std::string key;
  appendBytes(key, n.facts.data(), n.facts.size() * sizeof(std::uint64_t));
  for (const auto& r : running) {
    appendBytes(key, &r.ground_action, sizeof(int));
    appendBytes(key, &r.cost, sizeof(double));
  }
  auto it = h_cache_.find(key);
  if (it != h_cache_.end()) return it->second;
  ++stats_.heuristic_evaluations;
  const double h =
      opt_.heuristic == HeuristicKind::kLmCut ? relaxed_.lmcut(n.facts, running) : relaxed_.hmax(n.facts, running);
  if (h_cache_.size() < 2000000) h_cache_.emplace(std::move(key), h);
  return h;
}

double TemporalPlanner::Impl::ffH(const Node& n, std::vector<int>* helpful, std::vector<int>* helpful_running) {
  ++stats_.heuristic_evaluations;
  return relaxed_.hff(n.facts, relaxedRunning(n), helpful, helpful_running);
}

bool TemporalPlanner::Impl::dominated(
    const Node& n, std::unordered_map<std::string, std::vector<std::pair<double, std::array<double, 9>>>>& table) {
  if (!opt_.dominance) return false;
  const auto& cov = n.context.covariance;
  bool any = false;
  for (double x : cov) any |= x != 0.0;
  if (!any) return false;
  auto& entries = table[stateKey(n, false)];
  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> sn(cov.data());
  for (const auto& [g, c] : entries) {
    if (g > n.g + 1e-9) continue;
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> so(c.data());
    // Must be PSD: the other's covariance is no larger (up to ε·I).
    const Eigen::Matrix3d d = sn - so + dominance_epsilon_ * Eigen::Matrix3d::Identity();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (d + d.transpose()), Eigen::EigenvaluesOnly);
    if (es.eigenvalues().minCoeff() >= -1e-12) return true;
  }
  entries.push_back({n.g, cov});
  return false;
}

std::unique_ptr<Node> TemporalPlanner::Impl::initialNode() const {
  auto n = std::make_unique<Node>();
  n->facts.assign(words_, 0);
  for (int f : task_.initial_facts) setBit(n->facts, f, true);
  n->vars = task_.initial_values;
  for (int v : indirect_vars_) n->vars[static_cast<size_t>(v)] = 0.0;
  for (size_t v = 0; v < n->vars.size(); ++v)
    if (task_.variables[v].role != pddl::VariableRole::kDirect && std::isnan(n->vars[v])) n->vars[v] = 0.0;
  n->context = opt_.initial_context;
  n->earliest = {0.0};
  n->num_points = 1;
  n->g = metricValue(n->vars, 0.0);
  return n;
}

}  // namespace task
}  // namespace mptp
