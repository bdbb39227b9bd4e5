#include "mptp/sim/calibration_routine.h"

namespace mptp {
namespace sim {

Result<std::vector<RecordedSegment>> runCalibrationRoutine(BulletWorld& sim,
                                                           const CalibrationRoutineOptions& o,
                                                           std::vector<RecordedSegment>* done,
                                                           const CalibrationStepObserver& observer) {
  auto driver = execution::CalibrationDriver::create(sim.world(), o);
  if (!driver) return driver.status();
  const double dt = sim.options().time_step;
  std::vector<RecordedSegment> out;
  RecordedSegment current;
  double t0 = 0.0;
  for (;;) {
    const execution::CalibrationStep step = driver->update(sim.groundTruth(), sim.time(), sim.velocity().w);
    if (step.segment_ends) {
      current.truth_end = sim.groundTruth();
      current.odom_end = sim.odometry();
      current.duration = sim.time() - t0;
      out.push_back(current);
    }
    if (step.segment_begins) {
      current = RecordedSegment{};
      current.on_spot = step.begun_on_spot;
      current.truth_start = sim.groundTruth();
      current.odom_start = sim.odometry();
      t0 = sim.time();
    }
    if (!step.status) {
      if (done) *done = out;
      return step.status;
    }
    if (step.finished) break;
    sim.setCommand(Twist{step.command(0), step.command(1)});
    sim.step(dt);
    if (observer) observer(sim);
  }
  if (done) *done = out;
  return out;
}

}  // namespace sim
}  // namespace mptp
