#include "mptp/motion/cost_to_go.h"

#include <Eigen/LU>

#include <algorithm>
#include <climits>
#include <cmath>
#include <queue>
#include <utility>

#include "mptp/belief/motion_model.h"
#include "mptp/belief/observation_model.h"
#include "mptp/motion/belief_search.h"

namespace mptp {
namespace motion {

namespace {

/// tr of the posterior at `to` (pose) from covariance R, nominal Jacobians.
double nominalPosteriorTrace(Eigen::Matrix3d p, const Eigen::Vector3d& pose, const std::vector<int>& landmarks,
                             const world::World& world, const belief::ObservationModel& obs) {
  for (int li : landmarks) {
    const auto& lm = world.landmarks()[static_cast<size_t>(li)];
    const Eigen::Vector2d l(lm.x, lm.y);
    if (belief::ObservationModel::isDegenerate(pose, l)) continue;
    const Eigen::Matrix<double, 2, 3> h = belief::ObservationModel::jacobian(pose, l);
    const Eigen::Matrix2d q = obs.noiseCovariance(belief::ObservationModel::observe(pose, l)(0));
    const Eigen::Matrix2d s = h * p * h.transpose() + q;
    const Eigen::Matrix<double, 3, 2> k = p * h.transpose() * s.inverse();
    const Eigen::Matrix3d ikh = Eigen::Matrix3d::Identity() - k * h;
    p = ikh * p * ikh.transpose() + k * q * k.transpose();
    p = 0.5 * (p + p.transpose());
  }
  return std::max(0.0, p.trace());
}

}  // namespace

bool entersKeepOut(const std::vector<KeepOut>& keep_out, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double dd = d.squaredNorm();
  for (const auto& k : keep_out) {
    const Eigen::Vector2d ac = a - k.centre;
    // Leaving: the distance to the centre does not decrease from a on.
    if (d.dot(ac) >= 0.0 && dd > 0.0) continue;
    const double t = dd > 0.0 ? std::clamp(-d.dot(ac) / dd, 0.0, 1.0) : 0.0;
    if ((ac + t * d).norm() < k.radius) return true;
  }
  return false;
}

double TraceFloor::labelFloor(const Eigen::Matrix3d& cov) {
  const double v = cov(2, 2);
  double s = cov(0, 0) + cov(1, 1);
  if (v > 0) s -= (cov(0, 2) * cov(0, 2) + cov(1, 2) * cov(1, 2)) / v;
  return std::max(0.0, s) + std::max(0.0, v);
}

TraceFloor::TraceFloor(const Roadmap& roadmap, const BeliefPropagator& propagator, double safety) {
  const auto& world = propagator.world();
  const size_t n = roadmap.nodes().size();
  world::DoorState all_open;
  std::vector<std::pair<int, int>> door_edges;
  for (const auto& d : world.doors()) {
    if (d.opening != world::Door::Opening::kAutomatic) continue;
    all_open.open.insert(d.name);
    const int a = roadmap.doorFrontNode(d.name, -1), b = roadmap.doorFrontNode(d.name, +1);
    if (a >= 0 && b >= 0) door_edges.push_back({a, b});
  }
  const belief::MotionNoise& mn = propagator.ekf().motionModel().noise();
  const belief::ObservationModel& obs = propagator.ekf().observationModel();
  node_trace_.assign(n, 0.0);
  clean_.assign(n, 1);
  max_clean_trace_ = 0;
  std::vector<std::vector<int>> incoming_extra(n);
  for (const auto& [a, b] : door_edges) {
    incoming_extra[static_cast<size_t>(a)].push_back(b);
    incoming_extra[static_cast<size_t>(b)].push_back(a);
  }
  for (size_t m = 0; m < n; ++m) {
    const Eigen::Vector3d& pose = roadmap.node(static_cast<int>(m)).pose;
    const std::vector<int> lms = propagator.observableLandmarks(pose, all_open);
    clean_[m] = lms.empty() ? 1 : 0;
    double best = CostToGo::kInf;
    auto consider = [&](int from) {
      const Eigen::Vector3d& fp = roadmap.node(from).pose;
      const Eigen::Vector3d u = belief::MotionModel::controlBetween(fp, pose);
      const double dt = u(1);
      if (!(dt > belief::MotionModel::kTurnOnSpotThreshold)) {
        best = 0.0;
        return;
      }
      // Translation part of W only (independent of the headings), V at the nominal edge.
      const Eigen::Vector3d w(mn.alpha2 * dt * dt, mn.alpha3 * dt * dt, mn.alpha2 * dt * dt);
      const Eigen::Matrix3d v = belief::MotionModel::controlJacobian(fp, u);
      const Eigen::Matrix3d r = v * w.asDiagonal() * v.transpose();
      best = std::min(best, nominalPosteriorTrace(r, pose, lms, world, obs));
    };
    for (const auto& e : roadmap.edges(static_cast<int>(m))) consider(e.to);
    for (int from : incoming_extra[m]) consider(from);
    node_trace_[m] = std::isfinite(best) ? safety * best : 0.0;
    if (clean_[m]) max_clean_trace_ = std::max(max_clean_trace_, node_trace_[m]);
  }
}

CostToGo CostToGo::build(const Roadmap& roadmap, const TraceFloor& floor, const std::vector<int>& goals,
                         const std::vector<ExtraEdge>& extra, double wlen, double wsig,
                         const std::vector<KeepOut>& keep_out) {
  const size_t n = roadmap.nodes().size();
  CostToGo t;
  t.wsig = wsig;
  t.max_clean_trace = floor.maxCleanTrace();
  t.dist.assign(n, kInf);
  t.next.assign(n, -1);
  t.next_extra.assign(n, -1);
  t.clean_hops.assign(n, INT_MAX);
  // Extra-edge adjacency (undirected).
  std::vector<std::vector<std::pair<int, int>>> xadj(n);
  for (size_t i = 0; i < extra.size(); ++i) {
    const auto& x = extra[i];
    if (x.a < 0 || x.b < 0) continue;
    xadj[static_cast<size_t>(x.a)].push_back({x.b, static_cast<int>(i)});
    xadj[static_cast<size_t>(x.b)].push_back({x.a, static_cast<int>(i)});
  }
  auto edgeCost = [&](double len, int head) { return wlen * len + wsig * floor.nodeTrace(head); };

  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  for (int g : goals) {
    if (g < 0 || static_cast<size_t>(g) >= n) continue;
    t.dist[static_cast<size_t>(g)] = 0.0;
    open.push({0.0, g});
  }
  std::vector<char> done(n, 0);
  // Relaxing node m (settled) to its neighbour u: u -> m costs edgeCost(len, m).
  auto relax = [&](int m, int u, double len, int xi) {
    if (!keep_out.empty() &&
        entersKeepOut(keep_out, roadmap.node(u).pose.head<2>(), roadmap.node(m).pose.head<2>()))
      return;
    const double c = t.dist[static_cast<size_t>(m)] + edgeCost(len, m);
    const size_t ui = static_cast<size_t>(u);
    if (c < t.dist[ui]) {
      t.dist[ui] = c;
      t.next[ui] = m;
      t.next_extra[ui] = xi;
      open.push({c, u});
    }
  };
  while (!open.empty()) {
    const auto [d, m] = open.top();
    open.pop();
    const size_t mi = static_cast<size_t>(m);
    if (done[mi] || d > t.dist[mi]) continue;
    done[mi] = 1;
    for (const auto& e : roadmap.edges(m)) relax(m, e.to, e.length, -1);
    for (const auto& [u, xi] : xadj[mi]) relax(m, u, extra[static_cast<size_t>(xi)].length, xi);
  }
  // Goals keep next = -1 (a path may end there).
  for (int g : goals)
    if (g >= 0 && static_cast<size_t>(g) < n) t.next[static_cast<size_t>(g)] = -1;

  // clean_hops: c(goal) = 0; otherwise c(u) = min over neighbours m that reach a goal of
  // (clean(m) ? 1 + c(m) : 0). Seeds (value 0): the goals and every neighbour of a
  // landmark node that reaches a goal; then a unit-weight BFS through clean nodes.
  std::queue<int> q;
  auto seed = [&](int u) {
    const size_t ui = static_cast<size_t>(u);
    if (t.clean_hops[ui] > 0) {
      t.clean_hops[ui] = 0;
      q.push(u);
    }
  };
  for (int g : goals)
    if (g >= 0 && static_cast<size_t>(g) < n) seed(g);
  for (size_t m = 0; m < n; ++m) {
    if (floor.clean(static_cast<int>(m)) || !std::isfinite(t.dist[m])) continue;
    for (const auto& e : roadmap.edges(static_cast<int>(m))) seed(e.to);
    for (const auto& ux : xadj[m]) seed(ux.first);
  }
  while (!q.empty()) {
    const int m = q.front();
    q.pop();
    const size_t mi = static_cast<size_t>(m);
    if (!floor.clean(m) || !std::isfinite(t.dist[mi])) continue;
    const int cu = t.clean_hops[mi] + 1;
    auto push = [&](int u) {
      const size_t ui = static_cast<size_t>(u);
      if (cu < t.clean_hops[ui]) {
        t.clean_hops[ui] = cu;
        q.push(u);
      }
    };
    for (const auto& e : roadmap.edges(m)) push(e.to);
    for (const auto& ux : xadj[mi]) push(ux.first);
  }
  return t;
}

}  // namespace motion
}  // namespace mptp
