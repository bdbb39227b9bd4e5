#include "mptp/ros/service_attachment.h"

#include <mptp/DescribeMotion.h>
#include <mptp/MotionCost.h>

#include "mptp/ros/msg_conversions.h"

namespace mptp {
namespace ros_adapter {

namespace {

class ServiceAttachment : public task::SemanticAttachment {
 public:
  ServiceAttachment(ros::NodeHandle nh, std::string service, std::string cost_mode)
      : nh_(nh), service_(std::move(service)), cost_mode_(std::move(cost_mode)) {}

  Status connect(double wait_seconds) {
    if (!ros::service::waitForService(service_, ros::Duration(wait_seconds)))
      return Status::notFound("motion service '" + service_ + "' is not available (waited " +
                              std::to_string(wait_seconds) + " s): is belief_prm_node running?");
    const std::string base = service_.substr(0, service_.find_last_of('/'));
    const std::string describe = base + "/describe";
    if (!ros::service::waitForService(describe, ros::Duration(wait_seconds)))
      return Status::notFound("service '" + describe + "' is not available");
    client_ = nh_.serviceClient<mptp::MotionCost>(service_, /*persistent=*/true);
    mptp::DescribeMotion d;
    d.request.cost_mode = cost_mode_;
    if (!ros::service::call(describe, d)) return Status::notFound("call to '" + describe + "' failed");
    if (!d.response.error.empty())
      return Status::inputError("'" + describe + "' refused cost mode '" + cost_mode_ + "': " + d.response.error);
    name_ = d.response.name;
    indirect_.insert(d.response.indirect_functions.begin(), d.response.indirect_functions.end());
    triggers_.insert(d.response.trigger_functions.begin(), d.response.trigger_functions.end());
    auto initial = fromMessage(d.response.initial_context);
    if (!initial) return Status::inputError("'" + describe + "' answered a bad initial context: " + initial.status().message());
    initial_ = std::move(initial).value();
    moves_compose_ = d.response.moves_compose;
    dominance_epsilon_ = d.response.dominance_epsilon;
    return Status::ok();
  }

  std::string name() const override { return name_ + "@" + service_; }
  std::set<std::string> indirectFunctions() const override { return indirect_; }
  std::set<std::string> triggerFunctions() const override { return triggers_; }
  Status configure(const YAML::Node&, const std::string&) override { return Status::ok(); }
  task::GeometricContext initialContext() const override { return initial_; }
  bool movesCompose() const override { return moves_compose_; }
  double beliefDominanceEpsilon() const override { return dominance_epsilon_; }

  Result<task::AttachmentAnswer> evaluate(const task::AttachmentQuery& q, const task::GeometricContext& in) override {
    auto all = evaluateBatch({q}, in);
    return all.front();
  }

  std::vector<Result<task::AttachmentAnswer>> evaluateBatch(const std::vector<task::AttachmentQuery>& queries,
                                                            const task::GeometricContext& in) override {
    mptp::MotionCost srv;
    srv.request.cost_mode = cost_mode_;
    for (const auto& q : queries) srv.request.queries.push_back(toMessage(q, in));
    std::vector<Result<task::AttachmentAnswer>> out;
    if (!call(srv) || srv.response.answers.size() != queries.size()) {
      for (size_t i = 0; i < queries.size(); ++i)
        out.emplace_back(Status::notFound("motion service '" + service_ + "' did not answer"));
      return out;
    }
    for (const auto& a : srv.response.answers) out.push_back(fromMessage(a));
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
    if (!call(srv) || srv.response.answers.size() != queries.size()) return out;  // zeros: still admissible
    for (size_t i = 0; i < queries.size(); ++i) {
      const auto& a = srv.response.answers[i];
      for (size_t k = 0; k < a.value_names.size() && k < a.values.size(); ++k) out[i].set(a.value_names[k], a.values[k]);
    }
    return out;
  }

 private:
  bool call(mptp::MotionCost& srv) const {
    if (!client_.isValid()) client_ = nh_.serviceClient<mptp::MotionCost>(service_, true);
    if (client_.call(srv)) return true;
    // One retry on a fresh connection (the server may have restarted).
    client_ = nh_.serviceClient<mptp::MotionCost>(service_, true);
    return client_.call(srv);
  }
  mutable ros::NodeHandle nh_;
  std::string service_, cost_mode_, name_;
  std::set<std::string> indirect_, triggers_;
  task::GeometricContext initial_;
  bool moves_compose_ = false;
  double dominance_epsilon_ = 0.0;
  mutable ros::ServiceClient client_;
};

}  // namespace

Result<std::unique_ptr<task::SemanticAttachment>> makeServiceAttachment(
    ros::NodeHandle nh, const std::string& motion_service, const std::string& /*attachment_name*/,
    const std::string& /*config_path*/, const std::vector<std::string>& /*overrides*/, const std::string& cost_mode,
    double wait_seconds) {
  auto a = std::make_unique<ServiceAttachment>(nh, motion_service, cost_mode);
  Status s = a->connect(wait_seconds);
  if (!s) return s;
  return std::unique_ptr<task::SemanticAttachment>(std::move(a));
}

}  // namespace ros_adapter
}  // namespace mptp
