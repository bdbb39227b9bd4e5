// mptp_calibrate: fits the planner's odometry model (the paper's alpha1..alpha4)
// to a robot's recorded motion (issue 12 item 4), and writes the fit with its
// intervals and provenance as YAML.
//
//   mptp_calibrate --simulate [--world config/worlds/office.yaml]
//                  [--sim config/sim.yaml] [--segments N] [--seed S]
//                  [--area X0,Y0,X1,Y1] [--out FILE.yaml] [--csv SEGMENTS.csv]
//
// --simulate drives the simulator core in process through the calibration
// routine (sim::runCalibrationRoutine: straight controls of 0.3-3 m between
// turns, and turns on the spot, steered on the ground truth) without the
// world's other robots, and fits its odometry. Reading a rosbag (odom,
// ground_truth) recorded from a real robot with the same routine is the
// next step of the issue; the fit is the same.
//
// Prints the fitted alphas with their 99.9 % intervals, the systematic
// (scale) errors W cannot represent, and the old values of config/belief.yaml
// beside them. Exit status: 0 on success, 2 when the fit fails, 3 on bad input.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mptp/belief/motion_calibration.h"
#include "mptp/belief/params.h"
#include "mptp/common/angles.h"
#include "mptp/common/cli.h"
#include "mptp/common/resource_path.h"
#include "mptp/sim/bullet_world.h"
#include "mptp/sim/calibration_routine.h"
#include "mptp/sim/sim_options.h"
#include "mptp/world/world.h"

using namespace mptp;

namespace {

int usage(const std::string& why) {
  std::fprintf(stderr,
               "mptp_calibrate: %s\n"
               "usage: mptp_calibrate --simulate [--world W.yaml] [--sim sim.yaml] [--belief belief.yaml]\n"
               "                      [--segments N] [--seed S] [--area X0,Y0,X1,Y1] [--out FILE.yaml]\n"
               "                      [--csv SEGMENTS.csv]\n",
               why.c_str());
  return 3;
}

std::string estimateLine(const char* name, const belief::Estimate& e, double old_value) {
  char buf[256];
  std::snprintf(buf, sizeof(buf), "  %s: %.6g  # +- %.3g (1 sd), 99.9 %% [%.6g, %.6g]; hand-set before: %.6g", name,
                e.value, e.stddev, e.lower, e.upper, old_value);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string src = mptp::packageDirectory();
  std::string world_path = src + "/config/worlds/office.yaml";
  std::string sim_path = src + "/config/sim.yaml";
  std::string belief_path = src + "/config/belief.yaml";
  std::string out_path, csv_path, area_text;
  bool simulate = false;
  sim::CalibrationRoutineOptions routine;
  std::ostringstream command;
  for (int i = 0; i < argc; ++i) command << (i ? " " : "") << argv[i];
  ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    Status s;
    if (a == "--simulate") simulate = true;
    else if (a == "--world") s = assign(args.value(), &world_path);
    else if (a == "--sim") s = assign(args.value(), &sim_path);
    else if (a == "--belief") s = assign(args.value(), &belief_path);
    else if (a == "--segments") s = assign(args.integer(1), &routine.segments);
    else if (a == "--seed") s = assign(args.integer(0), &routine.seed);
    else if (a == "--area") s = assign(args.value(), &area_text);
    else if (a == "--out") s = assign(args.value(), &out_path);
    else if (a == "--csv") s = assign(args.value(), &csv_path);
    else return usage("unknown argument " + a);
    if (!s) return usage(s.message());
  }
  if (!simulate) return usage("no input: --simulate (rosbag input is not implemented yet)");
  if (!area_text.empty()) {
    std::vector<double> v;
    std::stringstream ss(area_text);
    for (std::string item; std::getline(ss, item, ',');) {
      char* end = nullptr;
      const double x = std::strtod(item.c_str(), &end);
      if (item.empty() || *end != '\0' || !std::isfinite(x))
        return usage("--area '" + area_text + "': '" + item + "' is not a number");
      v.push_back(x);
    }
    if (v.size() != 4 || !(v[2] > v[0]) || !(v[3] > v[1]))
      return usage("--area '" + area_text + "' needs X0,Y0,X1,Y1 with X1 > X0 and Y1 > Y0");
    routine.area << v[0], v[1], v[2], v[3];
  }

  auto world = world::World::load(world_path);
  if (!world) return usage(world.status().toString());
  auto options = sim::loadSimOptions(sim_path);
  if (!options) return usage(options.status().toString());
  options->dynamic_obstacles = false;  // an empty calibration floor
  options->seed = routine.seed;
  auto simulator = sim::BulletWorld::create(*world, *options);
  if (!simulator) return usage(simulator.status().toString());
  auto belief = belief::loadBeliefParams(belief_path);
  if (!belief) return usage(belief.status().toString());

  std::vector<sim::RecordedSegment> recorded;
  auto run = sim::runCalibrationRoutine(**simulator, routine, &recorded);
  if (!run) {
    std::fprintf(stderr, "mptp_calibrate: %s (%zu segments recorded)\n", run.status().message().c_str(),
                 recorded.size());
    if (recorded.size() < 50) return 2;
  }
  std::vector<belief::OdometrySegment> segments;
  double sim_time = 0.0;
  for (const auto& r : recorded) {
    segments.push_back(belief::OdometrySegment{r.truth_start, r.truth_end, r.odom_start, r.odom_end, r.duration});
    sim_time += r.duration;
  }
  if (!csv_path.empty()) {
    std::ofstream csv(csv_path);
    csv << "truth_x0,truth_y0,truth_th0,truth_x1,truth_y1,truth_th1,odom_x0,odom_y0,odom_th0,odom_x1,odom_y1,"
           "odom_th1,duration,on_spot\n";
    for (const auto& r : recorded)
      csv << r.truth_start(0) << ',' << r.truth_start(1) << ',' << r.truth_start(2) << ',' << r.truth_end(0) << ','
          << r.truth_end(1) << ',' << r.truth_end(2) << ',' << r.odom_start(0) << ',' << r.odom_start(1) << ','
          << r.odom_start(2) << ',' << r.odom_end(0) << ',' << r.odom_end(1) << ',' << r.odom_end(2) << ','
          << r.duration << ',' << (r.on_spot ? 1 : 0) << '\n';
  }
  auto fit = belief::fitMotionNoise(segments);
  if (!fit) {
    std::fprintf(stderr, "mptp_calibrate: %s\n", fit.status().message().c_str());
    return 2;
  }
  const belief::MotionNoise& old = belief->motion;
  std::ostringstream y;
  y << "# Odometry model (paper's alpha1..alpha4) fitted by mptp_calibrate; maximum\n"
    << "# likelihood over " << fit->segments << " segments (" << fit->turns_on_spot << " turns on the spot), "
    << sim_time << " s of motion.\n"
    << "# command: " << command.str() << "\n"
    << "# input: simulator routine (sim::runCalibrationRoutine), world " << world_path << ", sim " << sim_path
    << ", seed " << routine.seed << "\n"
    << "motion:\n"
    << estimateLine("alpha1", fit->alpha[0], old.alpha1) << "\n"
    << estimateLine("alpha2", fit->alpha[1], old.alpha2) << "\n"
    << estimateLine("alpha3", fit->alpha[2], old.alpha3) << "\n"
    << estimateLine("alpha4", fit->alpha[3], old.alpha4) << "\n"
    << "# What W cannot represent (mean relative residuals; significant when the\n"
    << "# 99.9 % interval excludes 0):\n"
    << "systematic:\n"
    << "  translation_scale: " << fit->translation_scale_bias.value << "  # +- " << fit->translation_scale_bias.stddev
    << (fit->translation_scale_bias.excludesZero() ? " significant" : " not significant") << "\n"
    << "  rotation_scale: " << fit->rotation_scale_bias.value << "  # +- " << fit->rotation_scale_bias.stddev
    << (fit->rotation_scale_bias.excludesZero() ? " significant" : " not significant") << "\n"
    << "  heading_drift_rate: " << fit->heading_drift_rate.value << "  # [rad/s] +- " << fit->heading_drift_rate.stddev
    << (fit->heading_drift_rate.excludesZero() ? " significant" : " not significant") << "\n";
  std::printf("%s", y.str().c_str());
  if (!out_path.empty()) {
    std::ofstream f(out_path);
    f << y.str();
    if (!f) {
      std::fprintf(stderr, "mptp_calibrate: cannot write %s\n", out_path.c_str());
      return 3;
    }
  }
  return 0;
}
