// Shared by the end-to-end mission rostests (office_mission, corridor_mission,
// detection_dropout, parked_obstacle): sends one mission to executor_node's
// execute_plan and records, on sim time, everything the tests assert on: the
// action's feedback and result, every message on `collisions`, and the EKF
// belief against the simulator's ground truth (for the error and NEES
// statistics).
//
// NEES consistency bound (documented here, used by every mission test):
//   e_k = x_k - mu_k (angle wrapped), NEES_k = e_k^T Sigma_k^-1 e_k. For a
//   consistent filter NEES_k ~ chi^2(3): mean 3, variance 6. The run average
//   over N samples, NEES_bar = (1/N) sum NEES_k, would satisfy
//   N * NEES_bar ~ chi^2(3N) if the samples were independent, giving the 95 %
//   interval [chi^2_{3N}(0.025) / N, chi^2_{3N}(0.975) / N]. Samples along one
//   run are strongly correlated (the error changes slowly between tag
//   sightings), so N is replaced by the effective sample size
//   N_eff = N / tau, tau = 1 + 2 sum_{k=1}^{K} rho_k, the integrated
//   autocorrelation time of the NEES series (rho_k its lag-k autocorrelation,
//   summed up to the first lag whose rho is <= 0): the variance of the average
//   is then 6 tau / N = 6 / N_eff, as for chi^2(3 N_eff) / N_eff. The bound is
//   [chi^2_{3 N_eff}(0.025) / N_eff, chi^2_{3 N_eff}(0.975) / N_eff]
//   (mptp::belief::averageNees95(3, N_eff)). The tests fail on an average
//   above the upper end (an overconfident filter) and report one below the
//   lower end (a pessimistic filter).
#ifndef MPTP_TEST_ROS_MISSION_RUN_H
#define MPTP_TEST_ROS_MISSION_RUN_H

#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <mptp/Collision.h>
#include <mptp/ExecutePlanAction.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2/utils.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "mptp/belief/ekf.h"
#include "mptp/common/angles.h"
#include "mptp/ros/ekf_localization.h"
#include "mptp/ros/msg_conversions.h"
#include "mptp/world/world.h"

namespace mptp_test {

/// Error statistics of the belief against the ground truth over a run.
struct LocalisationStats {
  int samples = 0;
  double mean_error = 0.0, max_error = 0.0;  ///< position [m]
  double nees_average = 0.0;
  double tau = 1.0;                          ///< integrated autocorrelation time [samples]
  int n_eff = 0;
  mptp::belief::ChiSquareBounds bound{};     ///< 95 % bound of the average (see the file comment)
  double max_trace = 0.0;
};

class MissionRun {
 public:
  MissionRun() : client_("execute_plan", true) {
    truth_sub_ = nh_.subscribe<nav_msgs::Odometry>("/ground_truth", 500, [this](const nav_msgs::Odometry::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      truth_[m->header.stamp] =
          Eigen::Vector3d(m->pose.pose.position.x, m->pose.pose.position.y, tf2::getYaw(m->pose.pose.orientation));
    });
    belief_sub_ = nh_.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
        "/belief", 500, [this](const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m) {
          const mptp::belief::Belief b = mptp::ros_adapter::beliefFromPoseWithCovariance(m->pose);
          std::lock_guard<std::mutex> lock(mutex_);
          beliefs_[m->header.stamp] = b;
        });
    collision_sub_ = nh_.subscribe<mptp::Collision>("/collisions", 1000, [this](const mptp::Collision::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      collisions_.push_back(*m);
    });
  }

  /// Sends the mission and waits until its result, or until `max_sim_seconds`
  /// of sim time have passed (then false). The rostest's time-limit bounds the
  /// wall time.
  bool run(const std::vector<std::string>& goals, const std::string& cost_mode, double max_sim_seconds) {
    if (!client_.waitForServer(ros::Duration(120.0))) {
      ADD_FAILURE() << "execute_plan is not available";
      return false;
    }
    mptp::ExecutePlanGoal goal;
    goal.goal_regions = goals;
    goal.cost_mode = cost_mode;
    start_ = ros::Time::now();
    client_.sendGoal(goal, Client::SimpleDoneCallback(), Client::SimpleActiveCallback(),
                     [this](const mptp::ExecutePlanFeedbackConstPtr& fb) {
                       std::lock_guard<std::mutex> lock(mutex_);
                       feedback_.push_back(*fb);
                     });
    while (ros::ok()) {
      const actionlib::SimpleClientGoalState s = client_.getState();
      if (s.isDone()) break;
      if ((ros::Time::now() - start_).toSec() > max_sim_seconds) {
        ADD_FAILURE() << "no result after " << max_sim_seconds << " s of sim time";
        client_.cancelGoal();
        return false;
      }
      ros::WallDuration(0.05).sleep();
    }
    state_ = client_.getState().toString();
    if (client_.getResult()) result_ = *client_.getResult();
    return true;
  }

  const mptp::ExecutePlanResult& result() const { return result_; }
  const std::string& state() const { return state_; }
  std::vector<mptp::Collision> collisions() {
    std::lock_guard<std::mutex> lock(mutex_);
    return collisions_;
  }
  std::vector<mptp::ExecutePlanFeedback> feedback() {
    std::lock_guard<std::mutex> lock(mutex_);
    return feedback_;
  }
  bool achieved(const std::string& fact) const {
    return std::find(result_.achieved_facts.begin(), result_.achieved_facts.end(), fact) !=
           result_.achieved_facts.end();
  }
  /// True if some event of the result starts with `prefix`.
  bool hasEvent(const std::string& prefix) const {
    for (const auto& e : result_.events)
      if (e.rfind(prefix, 0) == 0) return true;
    return false;
  }

  /// The last ground-truth position received.
  Eigen::Vector2d finalTruth() {
    std::lock_guard<std::mutex> lock(mutex_);
    return truth_.empty() ? Eigen::Vector2d(NAN, NAN) : Eigen::Vector2d(truth_.rbegin()->second.head<2>());
  }

  /// Belief against ground truth, paired by stamp, from the mission's start on.
  LocalisationStats localisation() {
    std::lock_guard<std::mutex> lock(mutex_);
    LocalisationStats st;
    std::vector<double> nees;
    double err_sum = 0.0;
    for (const auto& kv : beliefs_) {
      if (kv.first < start_) continue;
      auto t = truth_.find(kv.first);
      if (t == truth_.end()) continue;
      auto n = mptp::belief::nees(t->second, kv.second);
      if (!n.isOk()) continue;
      nees.push_back(*n);
      const double e = (t->second.head<2>() - kv.second.mean.head<2>()).norm();
      err_sum += e;
      st.max_error = std::max(st.max_error, e);
      st.max_trace = std::max(st.max_trace, kv.second.cov.trace());
    }
    st.samples = static_cast<int>(nees.size());
    if (nees.empty()) return st;
    st.mean_error = err_sum / st.samples;
    double mean = 0.0;
    for (double v : nees) mean += v;
    mean /= st.samples;
    st.nees_average = mean;
    // Integrated autocorrelation time, summed up to the first non-positive lag.
    double var = 0.0;
    for (double v : nees) var += (v - mean) * (v - mean);
    st.tau = 1.0;
    if (var > 0.0) {
      for (int k = 1; k < st.samples / 2; ++k) {
        double c = 0.0;
        for (int i = 0; i + k < st.samples; ++i) c += (nees[i] - mean) * (nees[i + k] - mean);
        const double rho = c / var;
        if (rho <= 0.0) break;
        st.tau += 2.0 * rho;
      }
    }
    st.n_eff = std::max(1, static_cast<int>(std::floor(st.samples / st.tau)));
    st.bound = mptp::belief::averageNees95(3, st.n_eff);
    return st;
  }

  /// One line the bench script parses (bench/office_execution_bench.sh).
  void printSummary(const std::string& name) {
    const LocalisationStats s = localisation();
    std::printf(
        "mission_summary name=%s status=%d time=%.1f steps=%d replans=%d collisions=%zu samples=%d "
        "err_mean=%.3f err_max=%.3f nees=%.3f nees_lo=%.3f nees_hi=%.3f n_eff=%d max_trace=%.3f\n",
        name.c_str(), result_.status, result_.execution_time, result_.steps_executed, result_.replans,
        collisions().size(), s.samples, s.mean_error, s.max_error, s.nees_average, s.bound.lower, s.bound.upper,
        s.n_eff, s.max_trace);
    std::printf("  result: %s\n", result_.message.c_str());
    for (const auto& e : result_.events) std::printf("  event: %s\n", e.c_str());
    std::fflush(stdout);
    if (const char* path = std::getenv("MPTP_MISSION_TRACE")) writeTrace(path);
  }

  /// Belief against ground truth as CSV (t, truth x y theta, mean x y theta,
  /// covariance xx xy yy theta-theta, NEES), for a look at a run
  /// (MPTP_MISSION_TRACE=file, see bench/office_execution_bench.sh).
  void writeTrace(const std::string& path) {
    std::lock_guard<std::mutex> lock(mutex_);
    FILE* f = std::fopen(path.c_str(), "w");
    if (!f) return;
    std::fprintf(f, "t,x,y,theta,mx,my,mtheta,cxx,cxy,cyy,ctt,nees\n");
    for (const auto& kv : beliefs_) {
      if (kv.first < start_) continue;
      auto t = truth_.find(kv.first);
      if (t == truth_.end()) continue;
      auto n = mptp::belief::nees(t->second, kv.second);
      const auto& c = kv.second.cov;
      std::fprintf(f, "%.2f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.6f,%.6f,%.6f,%.6f,%.3f\n", (kv.first - start_).toSec(),
                   t->second(0), t->second(1), t->second(2), kv.second.mean(0), kv.second.mean(1), kv.second.mean(2),
                   c(0, 0), c(0, 1), c(1, 1), c(2, 2), n.isOk() ? *n : -1.0);
    }
    std::fclose(f);
  }

 private:
  using Client = actionlib::SimpleActionClient<mptp::ExecutePlanAction>;
  ros::NodeHandle nh_;
  Client client_;
  ros::Subscriber truth_sub_, belief_sub_, collision_sub_;
  std::mutex mutex_;
  std::map<ros::Time, Eigen::Vector3d> truth_;
  std::map<ros::Time, mptp::belief::Belief> beliefs_;
  std::vector<mptp::Collision> collisions_;
  std::vector<mptp::ExecutePlanFeedback> feedback_;
  ros::Time start_;
  std::string state_;
  mptp::ExecutePlanResult result_;
};

/// The common assertions of a completed mission: succeeded, every goal
/// achieved, no contact at all, a consistent filter.
inline void expectCompletedWithoutCollision(MissionRun& run, const std::vector<std::string>& collected,
                                            const std::vector<std::string>& other_facts) {
  EXPECT_EQ(run.state(), "SUCCEEDED") << run.result().message;
  EXPECT_EQ(run.result().status, 0) << run.result().message;
  for (const auto& c : collected) EXPECT_TRUE(run.achieved("(collected " + c + ")")) << c;
  for (const auto& f : other_facts) EXPECT_TRUE(run.achieved(f)) << f;
  const auto col = run.collisions();
  EXPECT_TRUE(col.empty()) << col.size() << " contact messages, first with " << col.front().kind << " '"
                           << col.front().name << "' at (" << col.front().point_on_robot.x << ", "
                           << col.front().point_on_robot.y << ")";
  EXPECT_EQ(run.result().collisions, 0);
}

/// Corridor missions: each goal room visited. A room counts as visited when
/// the executor recorded "(visited r)", or, for the last goal, when the robot
/// truly stands in it at the end, or within `tolerance` of it (a replan from
/// a belief inside the room gets an empty plan: the planner's state already
/// has the robot there; the truth may then be a few decimetres off, in the
/// doorway).
inline void expectRoomsVisited(MissionRun& run, const std::vector<std::string>& goals, const std::string& world_file,
                               double tolerance = 0.5) {
  auto world = mptp::world::World::load(world_file);
  ASSERT_TRUE(world.isOk()) << world.status().message();
  const Eigen::Vector2d end = run.finalTruth();
  const std::string at_end = world->regionAt(mptp::world::Vec2(end.x(), end.y()));
  for (size_t i = 0; i < goals.size(); ++i) {
    const bool recorded = run.achieved("(visited " + goals[i] + ")");
    bool there = false;
    if (i + 1 == goals.size()) {
      there = at_end == goals[i];
      if (const mptp::world::Region* r = world->findRegion(goals[i]))
        for (size_t k = 0; k < r->polygon.size() && !there; ++k)
          there = mptp::world::pointSegmentDistance(
                      mptp::world::Vec2(end.x(), end.y()),
                      mptp::world::Segment{r->polygon[k], r->polygon[(k + 1) % r->polygon.size()]}) <= tolerance;
    }
    EXPECT_TRUE(recorded || there) << goals[i] << " not visited (the robot ends at (" << end.x() << ", " << end.y()
                                   << "), in '" << at_end << "')";
  }
}

inline void expectConsistentFilter(MissionRun& run) {
  const LocalisationStats s = run.localisation();
  ASSERT_GT(s.samples, 100) << "too few belief/ground-truth pairs";
  // Overconfidence (the average above the bound's upper end) is what makes a
  // filter unsafe: the belief then claims more certainty than it has, and the
  // eta checks trust it. An average below the lower end means a pessimistic
  // filter (on these missions the EKF's covariance floors and its start
  // covariance keep it several times larger than the errors); it is reported,
  // not failed.
  EXPECT_LE(s.nees_average, s.bound.upper) << "overconfident filter: N_eff " << s.n_eff << " (tau " << s.tau
                                           << " samples)";
  if (s.nees_average < s.bound.lower)
    std::printf("note: NEES average %.3f below the 95 %% bound's lower end %.3f: the filter is pessimistic\n",
                s.nees_average, s.bound.lower);
}

/// main() of a mission rostest: gtest and ROS initialisation, the private
/// parameters ~goal_regions into `goals` and ~max_sim_time into
/// `max_sim_time`, then `read_more` for a test's own parameters, an async
/// spinner, and the tests. Exits without running destructors: the spinner's
/// threads may still be delivering callbacks.
inline int runMissionTests(int argc, char** argv, const char* node, std::vector<std::string>* goals,
                           double* max_sim_time, const std::function<void(ros::NodeHandle&)>& read_more = {}) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, node);
  ros::NodeHandle pnh("~");
  pnh.getParam("goal_regions", *goals);
  pnh.param("max_sim_time", *max_sim_time, *max_sim_time);
  if (read_more) read_more(pnh);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int ret = RUN_ALL_TESTS();
  std::fflush(stdout);
  std::_Exit(ret);
}

}  // namespace mptp_test

#endif  // MPTP_TEST_ROS_MISSION_RUN_H
