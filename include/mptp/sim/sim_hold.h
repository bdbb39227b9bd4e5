/**
 * @file sim_hold.h
 * @brief The lockstep protocol of the simulator: nodes hold the simulation at
 *        a time ("run until t"), and it does not step past the earliest hold
 *        in force. A hold not renewed for `timeout` seconds of wall time is
 *        dropped (its holder is presumed gone). Pure bookkeeping on the times
 *        it is given, so it is testable without ROS or sleeping.
 */
#ifndef MPTP_SIM_SIM_HOLD_H
#define MPTP_SIM_SIM_HOLD_H

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace mptp {
namespace sim {

class SimHolds {
 public:
  /// @param timeout wall seconds after which an unrenewed hold is dropped
  explicit SimHolds(double timeout = 120.0) : timeout_(timeout) {}

  /// @brief `who` holds the simulation at sim time `until` (> 0), renewed at
  ///        wall time `wall_now`; `until` <= 0 releases its hold. True if this
  ///        is a new holder.
  bool hold(const std::string& who, double until, double wall_now);

  /// @brief True if every hold in force allows stepping to sim time `t`.
  ///        Holds not renewed within the timeout are dropped first; their
  ///        holders are appended to `dropped` (if given).
  bool allows(double t, double wall_now, std::vector<std::string>* dropped = nullptr);

  size_t size() const { return holds_.size(); }
  double timeout() const { return timeout_; }

 private:
  struct Hold {
    double until = 0.0;    ///< sim time [s]
    double renewed = 0.0;  ///< wall time [s]
  };
  double timeout_;
  std::map<std::string, Hold> holds_;  ///< by holder
};

/**
 * @brief A laser scan's ranges (REP-117: +Inf where a ray hit nothing) from
 *        the hit points of a fan of `rays` rays over `fov` centred ahead
 *        (robot frame; one point per ray at most, as BulletWorld::scan gives
 *        them): each point goes to the ray of its bearing.
 */
std::vector<float> scanRanges(const std::vector<Eigen::Vector2d>& hits, int rays, double fov);

}  // namespace sim
}  // namespace mptp

#endif  // MPTP_SIM_SIM_HOLD_H
