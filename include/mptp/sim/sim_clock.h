/**
 * @file sim_clock.h
 * @brief Paces fixed simulation steps against wall-clock time for a given
 *        real-time factor (the ROS sim node steps the core with it and
 *        publishes /clock). Pure arithmetic on the times it is given, so it is
 *        testable without sleeping.
 */
#ifndef MPTP_SIM_SIM_CLOCK_H
#define MPTP_SIM_SIM_CLOCK_H

namespace mptp {
namespace sim {

/// @brief Decides how many fixed steps of `dt` to run so that simulated time
///        follows real_time_factor x elapsed wall time.
class SimClock {
 public:
  /// @param dt simulation step [s] (> 0)
  /// @param real_time_factor sim seconds per wall second; <= 0 runs free
  ///        (every call grants max_steps_per_call steps)
  /// @param max_steps_per_call cap that keeps a slow host from spiralling [-]
  SimClock(double dt, double real_time_factor, int max_steps_per_call = 100);

  /// @brief Sets the wall-clock origin [s] and zero simulated time.
  void start(double wall_now);
  /// @brief Steps due at wall time `wall_now` [s]; the caller must run exactly
  ///        that many steps. Steps skipped by the cap are dropped, not owed.
  int stepsDue(double wall_now);
  /// @brief Simulated time of the steps granted so far [s].
  double simTime() const { return steps_ * dt_; }
  /// @brief Wall time [s] at which the next step becomes due (for sleeping).
  double nextStepWallTime() const;

  double dt() const { return dt_; }
  double realTimeFactor() const { return rtf_; }

 private:
  double dt_;
  double rtf_;
  int max_steps_;
  double wall_origin_ = 0.0;
  long steps_ = 0;    ///< granted steps
  long dropped_ = 0;  ///< steps skipped by the cap (shift the schedule)
};

}  // namespace sim
}  // namespace mptp

#endif  // MPTP_SIM_SIM_CLOCK_H
