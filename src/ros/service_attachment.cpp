#include "mptp/ros/service_attachment.h"

#include <mptp/DescribeMotion.h>
#include <mptp/MotionCost.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <optional>
#include <sstream>

#include "mptp/common/thread_pool.h"
#include "mptp/ros/msg_conversions.h"

namespace mptp {
namespace ros_adapter {

namespace {

/// One remote module: its ~motion_cost service and a persistent client,
/// used by one thread at a time.
struct Worker {
  std::string service;
  ros::ServiceClient client;
};

class ServiceAttachment : public task::SemanticAttachment {
 public:
  ServiceAttachment(ros::NodeHandle nh, std::vector<std::string> services, std::string cost_mode,
                    double reconnect_seconds)
      : nh_(nh), cost_mode_(std::move(cost_mode)), reconnect_seconds_(reconnect_seconds) {
    for (auto& s : services) workers_.push_back({std::move(s), ros::ServiceClient()});
  }

  Status connect(double wait_seconds) {
    for (size_t k = 0; k < workers_.size(); ++k) {
      Worker& w = workers_[k];
      if (!ros::service::waitForService(w.service, ros::Duration(wait_seconds)))
        return Status::notFound("motion service '" + w.service + "' is not available (waited " +
                                std::to_string(wait_seconds) + " s): is belief_prm_node running" +
                                (k > 0 ? " (worker " + std::to_string(k) + " of " + std::to_string(workers_.size()) + ")" : "") + "?");
      const std::string describe = w.service.substr(0, w.service.find_last_of('/')) + "/describe";
      if (!ros::service::waitForService(describe, ros::Duration(wait_seconds)))
        return Status::notFound("service '" + describe + "' is not available");
      w.client = nh_.serviceClient<mptp::MotionCost>(w.service, /*persistent=*/true);
      mptp::DescribeMotion d;
      d.request.cost_mode = cost_mode_;
      if (!ros::service::call(describe, d)) return Status::notFound("call to '" + describe + "' failed");
      if (!d.response.error.empty())
        return Status::inputError("'" + describe + "' refused cost mode '" + cost_mode_ + "': " + d.response.error);
      auto initial = fromMessage(d.response.initial_context);
      if (!initial) return Status::inputError("'" + describe + "' answered a bad initial context: " + initial.status().message());
      if (k == 0) {
        name_ = d.response.name;
        indirect_.insert(d.response.indirect_functions.begin(), d.response.indirect_functions.end());
        triggers_.insert(d.response.trigger_functions.begin(), d.response.trigger_functions.end());
        initial_ = std::move(initial).value();
        moves_compose_ = d.response.moves_compose;
        dominance_epsilon_ = d.response.dominance_epsilon;
        fingerprint_ = d.response.fingerprint;
        continue;
      }
      // Every worker must be the same module on the same roadmap: the plan
      // may not depend on which worker answers a query.
      const std::set<std::string> ind(d.response.indirect_functions.begin(), d.response.indirect_functions.end());
      const std::set<std::string> trg(d.response.trigger_functions.begin(), d.response.trigger_functions.end());
      std::string differs;
      if (d.response.name != name_) differs = "module '" + d.response.name + "' (worker 0: '" + name_ + "')";
      else if (ind != indirect_ || trg != triggers_) differs = "indirect or trigger functions";
      else if (d.response.fingerprint != fingerprint_)
        differs = "roadmap or configuration (fingerprint " + d.response.fingerprint + ", worker 0: " + fingerprint_ + ")";
      else if (*initial != initial_) differs = "initial context (roadmap node or start belief)";
      else if (d.response.moves_compose != moves_compose_ || d.response.dominance_epsilon != dominance_epsilon_)
        differs = "options (moves_compose, dominance_epsilon)";
      if (!differs.empty())
        return Status::inputError("motion worker '" + w.service + "' differs from '" + workers_[0].service + "' in its " +
                                  differs + ": start every worker with the same world, configuration, seed and density");
    }
    if (workers_.size() > 1) pool_ = std::make_unique<ThreadPool>(static_cast<int>(workers_.size()));
    return Status::ok();
  }

  std::string name() const override { return name_ + "@" + workers_.front().service; }
  std::set<std::string> indirectFunctions() const override { return indirect_; }
  std::set<std::string> triggerFunctions() const override { return triggers_; }
  Status configure(const YAML::Node&, const std::string&) override { return Status::ok(); }
  task::GeometricContext initialContext() const override { return initial_; }
  bool movesCompose() const override { return moves_compose_; }
  double beliefDominanceEpsilon() const override { return dominance_epsilon_; }
  std::string fingerprint() const override { return fingerprint_; }
  int batchParallelism() const override { return static_cast<int>(workers_.size()); }

  Result<task::AttachmentAnswer> evaluate(const task::AttachmentQuery& q, const task::GeometricContext& in) override {
    auto all = evaluateBatch({q}, in);
    return all.front();
  }

  std::vector<Result<task::AttachmentAnswer>> evaluateBatch(const std::vector<task::AttachmentQuery>& queries,
                                                            const task::GeometricContext& in) override {
    return evaluateEach(queries, std::vector<const task::GeometricContext*>(queries.size(), &in));
  }

  /// Spreads the queries over the workers: each takes the next chunk of
  /// queries (a few per worker, for balance) and sends it as one request.
  std::vector<Result<task::AttachmentAnswer>> evaluateEach(
      const std::vector<task::AttachmentQuery>& queries,
      const std::vector<const task::GeometricContext*>& contexts) override {
    const size_t n = std::min(queries.size(), contexts.size());
    std::vector<std::unique_ptr<Result<task::AttachmentAnswer>>> slots(n);
    auto send = [&](Worker& w, size_t begin, size_t end) {
      mptp::MotionCost srv;
      srv.request.cost_mode = cost_mode_;
      srv.request.time_limit = timeLimit();
      for (size_t i = begin; i < end; ++i) srv.request.queries.push_back(toMessage(queries[i], *contexts[i]));
      Status s = call(w, srv);
      if (s && srv.response.answers.size() != end - begin)
        s = Status::internal("motion service '" + w.service + "' answered " + std::to_string(srv.response.answers.size()) +
                             " of " + std::to_string(end - begin) + " queries");
      for (size_t i = begin; i < end; ++i)
        slots[i] = std::make_unique<Result<task::AttachmentAnswer>>(
            s ? fromMessage(srv.response.answers[i - begin]) : Result<task::AttachmentAnswer>(s));
    };
    if (pool_ == nullptr || n < 2) {
      if (n > 0) send(workers_.front(), 0, n);
    } else {
      const size_t k = workers_.size();
      const size_t chunk = std::max<size_t>(1, n / (4 * k));
      std::mutex m;
      size_t next = 0;
      pool_->run(k, [&](size_t wi) {
        for (;;) {
          size_t b = 0;
          {
            std::lock_guard<std::mutex> lock(m);
            if (next >= n) return;
            b = next;
            next = std::min(n, next + chunk);
          }
          send(workers_[wi], b, std::min(n, b + chunk));
        }
      });
    }
    std::vector<Result<task::AttachmentAnswer>> out;
    out.reserve(n);
    for (auto& s : slots) out.push_back(std::move(*s));
    return out;
  }

  task::AttachmentValues lowerBound(const task::AttachmentQuery& q) const override {
    return lowerBoundBatch({q}).front();
  }

  std::vector<task::AttachmentValues> lowerBoundBatch(
      const std::vector<task::AttachmentQuery>& queries) const override {
    mptp::MotionCost srv;
    srv.request.cost_mode = cost_mode_;
    srv.request.lower_bounds_only = true;
    for (const auto& q : queries) srv.request.queries.push_back(toMessage(q, initial_));
    std::vector<task::AttachmentValues> out(queries.size());
    if (!call(workers_.front(), srv) || srv.response.answers.size() != queries.size()) return out;  // zeros: still admissible
    for (size_t i = 0; i < queries.size(); ++i) {
      const auto& a = srv.response.answers[i];
      for (size_t k = 0; k < a.value_names.size() && k < a.values.size(); ++k) out[i].set(a.value_names[k], a.values[k]);
    }
    return out;
  }

 /// The planner's deadline goes with every request (MotionCost time_limit):
  /// a worker cuts a query still running then short with kTimeLimit.
  void setDeadline(std::optional<std::chrono::steady_clock::time_point> deadline) override { deadline_ = deadline; }

 private:
  /// [s] left to the deadline for a request sent now (at least 1 ms, so that
  /// a late request still gets a time-limit answer); 0 = no deadline.
  double timeLimit() const {
    if (!deadline_) return 0.0;
    const double left = std::chrono::duration<double>(*deadline_ - std::chrono::steady_clock::now()).count();
    return std::max(left, 1e-3);
  }
  /// True when the deadline has passed.
  bool pastDeadline() const { return deadline_ && std::chrono::steady_clock::now() >= *deadline_; }

  /// One request to `w`. A failed call is retried on a fresh connection;
  /// if the service is gone (its node died), it waits up to
  /// reconnect_seconds_ for it to come back (a respawned belief_prm_node
  /// rebuilds its roadmap first), checks with ~describe that it is the same
  /// module (fingerprint), and sends the request again. Otherwise a
  /// kTransportFailure that says which service and how long it waited; or
  /// kTimeLimit when the planner's deadline passes while it waits.
  Status call(Worker& w, mptp::MotionCost& srv) const {
    if (!w.client.isValid()) w.client = nh_.serviceClient<mptp::MotionCost>(w.service, true);
    if (w.client.call(srv)) return Status::ok();
    const ros::WallTime t0 = ros::WallTime::now();
    const std::string describe = w.service.substr(0, w.service.find_last_of('/')) + "/describe";
    int attempts = 1;
    for (;;) {
      double left = reconnect_seconds_ - (ros::WallTime::now() - t0).toSec();
      if (ros::isShuttingDown()) return Status(StatusCode::kTransportFailure, "shutting down");
      if (pastDeadline())
        return Status(StatusCode::kTimeLimit, "the time limit ran out while waiting for motion service '" + w.service +
                                                  "' to come back");
      if (deadline_) left = std::min(left, timeLimit());
      if (left <= 0 || !ros::service::waitForService(w.service, ros::Duration(std::max(left, 0.001)))) break;
      mptp::DescribeMotion d;
      d.request.cost_mode = cost_mode_;
      if (ros::service::call(describe, d) && d.response.error.empty()) {
        if (d.response.fingerprint != fingerprint_)
          return Status(StatusCode::kTransportFailure,
                        "motion service '" + w.service + "' came back as another module (fingerprint " +
                            d.response.fingerprint + ", was " + fingerprint_ +
                            "): restart it with the same world, configuration, seed and density");
        w.client = nh_.serviceClient<mptp::MotionCost>(w.service, true);
        ++attempts;
        if (srv.request.time_limit > 0) srv.request.time_limit = timeLimit();
        if (w.client.call(srv)) {
          ROS_WARN("motion service '%s' answered again after %.1f s", w.service.c_str(), (ros::WallTime::now() - t0).toSec());
          return Status::ok();
        }
      }
      ros::WallDuration(0.1).sleep();
    }
    std::ostringstream m;
    m << "motion service '" << w.service << "' did not answer (" << attempts
      << " attempts) and did not come back within " << reconnect_seconds_
      << " s (~motion_reconnect_seconds): did belief_prm_node die?";
    return Status(StatusCode::kTransportFailure, m.str());
  }
  mutable ros::NodeHandle nh_;
  std::string cost_mode_, name_;
  double reconnect_seconds_ = 0.0;
  mutable std::vector<Worker> workers_;
  std::unique_ptr<ThreadPool> pool_;
  std::set<std::string> indirect_, triggers_;
  task::GeometricContext initial_;
  bool moves_compose_ = false;
  double dominance_epsilon_ = 0.0;
  std::string fingerprint_;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
};

}  // namespace

std::vector<std::string> workerServices(const std::string& motion_service, int workers) {
  std::vector<std::string> out{motion_service};
  const size_t slash = motion_service.find_last_of('/');
  const std::string node = slash == std::string::npos ? "" : motion_service.substr(0, slash);
  const std::string leaf = slash == std::string::npos ? motion_service : motion_service.substr(slash + 1);
  for (int k = 1; k < workers; ++k) out.push_back(node + "_" + std::to_string(k) + "/" + leaf);
  return out;
}

Result<std::unique_ptr<task::SemanticAttachment>> makeServiceAttachment(
    ros::NodeHandle nh, const std::vector<std::string>& motion_services, const std::string& cost_mode,
    double wait_seconds, double reconnect_seconds) {
  if (motion_services.empty()) return Status::inputError("no motion service given");
  auto a = std::make_unique<ServiceAttachment>(nh, motion_services, cost_mode, reconnect_seconds);
  Status s = a->connect(wait_seconds);
  if (!s) return s;
  return std::unique_ptr<task::SemanticAttachment>(std::move(a));
}

}  // namespace ros_adapter
}  // namespace mptp
