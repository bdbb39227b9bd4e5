// mptp_calibrate: fits the planner's models to a robot's recorded motion and
// detections (issue 12 item 4) and writes the fits with their intervals and
// provenance as a YAML that config/belief.yaml can include (key
// `calibration`).
//
//   mptp_calibrate --simulate [--world W.yaml] [--sim sim.yaml] [--camera camera.yaml]
//                  [--segments N] [--stops N] [--frames-per-stop N] [--displaced-frames N] [--seed S]
//                  [--camera-rate HZ]
//                  [--area X0,Y0,X1,Y1]
//                  [common options]
//   mptp_calibrate --bag FILE.bag [--bag FILE2.bag ...] --world W.yaml [--truth-topic T]
//                  [--odom-topic T] [--detections-topic T] [common options]
//   mptp_calibrate --recording PREFIX [--recording PREFIX2 ...] [common options]
//   common options: [--belief belief.yaml] [--rate 0.9] [--out FILE.yaml]
//                   [--save-recording PREFIX]
//
// Each input is one run: one power-up of the base, with its own gyro bias.
// Give several (bags, or recordings of earlier --simulate runs with other
// seeds) to measure the bias's spread across power-ups, which the EKF's prior
// on it takes (motion.heading_bias_stddev); alpha and Q are fitted to all
// runs together. --save-recording PREFIX writes what one run recorded
// (PREFIX.segments.csv: the odometry segments; PREFIX.samples.csv: one row per
// frame and tag that could have been seen), which --recording reads back, so
// that runs can be recorded in parallel processes and fitted together.
//
// --simulate drives the simulator core in process through the calibration
// routine (execution::CalibrationDriver: straight controls of 0.3-3 m between
// turns, and turns on the spot, steered on the ground truth) without the
// world's other robots, capturing camera frames at --camera-rate (default
// 1 Hz: a frame costs ~0.1 s to render and detect); then it places the robot
// at --stops observation stops (default 4000: a random tag, range 0.2-8 m,
// viewing angle and bearing, as a person would carry it to surveyed spots)
// and takes standing frames at each (--frames-per-stop N, default 2, 1/rate
// apart, whose shared error the fit reports) and --displaced-frames (default
// 1) from poses up to 0.6 m away (how the sharing fades with the view), so
// that the envelope is measured on both sides of every limit. About 10 minutes with the defaults.
// --bag reads a recording of the same routine (launch/calibrate.launch
// records one from the simulator; a real robot's needs odom, tag_detections
// and a motion-capture pose as nav_msgs/Odometry): segments are the motions
// between standstills of the true pose.
//
// Fits (belief/motion_calibration.h, belief/observation_calibration.h):
// alpha1..alpha4 with their 99.9 % intervals and the systematic errors W
// cannot represent; Q (sigma_r0, k_r, sigma_phi) with intervals, biases and
// the tests for viewing-angle and distance effects; the detection envelope
// per tag size at --rate. config/belief.yaml's values are printed beside
// them. Exit status: 0 on success, 2 when a fit fails, 3 on bad input.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "mptp/belief/motion_calibration.h"
#include "mptp/belief/observation_calibration.h"
#include "mptp/belief/params.h"
#include "mptp/common/cli.h"
#include "mptp/common/resource_path.h"
#include "mptp/execution/calibration_recording.h"
#include "mptp/ros/calibration_bag.h"
#include "mptp/sim/apriltag_camera.h"
#include "mptp/sim/bullet_world.h"
#include "mptp/sim/calibration_routine.h"
#include "mptp/sim/sim_options.h"
#include "mptp/world/world.h"

using namespace mptp;

namespace {

int usage(const std::string& why) {
  std::fprintf(stderr,
               "mptp_calibrate: %s\n"
               "usage: mptp_calibrate --simulate [--world W.yaml] [--sim sim.yaml] [--camera camera.yaml]\n"
               "                      [--segments N] [--stops N] [--frames-per-stop N] [--displaced-frames N] [--seed S]\n"
               "                      [--camera-rate HZ] [--area X0,Y0,X1,Y1]\n"
               "                      [common]\n"
               "       mptp_calibrate --bag FILE.bag [--bag ...] --world W.yaml [--truth-topic T] [--odom-topic T]\n"
               "                      [--detections-topic T] [common]\n"
               "       mptp_calibrate --recording PREFIX [--recording ...] [--world W.yaml] [common]\n"
               "common: [--belief belief.yaml] [--rate 0.9] [--out FILE.yaml] [--save-recording PREFIX]\n",
               why.c_str());
  return 3;
}

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

std::string flow(const belief::Estimate& e) {
  return "{value: " + num(e.value) + ", stddev: " + num(e.stddev) + ", lower: " + num(e.lower) +
         ", upper: " + num(e.upper) + "}";
}

std::string flowBias(const belief::Estimate& e) {
  return "{value: " + num(e.value) + ", stddev: " + num(e.stddev) + ", lower: " + num(e.lower) +
         ", upper: " + num(e.upper) + ", significant: " + (e.excludesZero() ? "true" : "false") + "}";
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string utcNow() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

Status parseArea(const std::string& text, Eigen::Vector4d* area) {
  std::vector<double> v;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(x))
      return Status::inputError("--area '" + text + "': '" + item + "' is not a number");
    v.push_back(x);
  }
  if (v.size() != 4 || !(v[2] > v[0]) || !(v[3] > v[1]))
    return Status::inputError("--area '" + text + "' needs X0,Y0,X1,Y1 with X1 > X0 and Y1 > Y0");
  *area << v[0], v[1], v[2], v[3];
  return Status::ok();
}

/// What every input produces.
struct Recording {
  std::vector<belief::OdometrySegment> segments;
  std::vector<execution::CalibrationFrame> frames;
  std::vector<belief::ObservationSample> samples;  ///< from frames, or read back
  execution::SampleCounts counts;
  double duration = 0.0;  ///< [s]
  std::string input;      ///< for the provenance
};

/// Turns the frames into observation samples (once).
void makeSamples(const world::World& world, Recording* rec) {
  if (rec->frames.empty()) return;
  std::vector<belief::ObservationSample> s =
      execution::observationSamples(rec->frames, world, execution::CandidateOptions{}, &rec->counts);
  rec->samples.insert(rec->samples.end(), s.begin(), s.end());
  rec->frames.clear();
}

// The recording files (--save-recording, --recording). The first line of
// each is a comment with the run's provenance and counts.
Status saveRecording(const std::string& prefix, const Recording& rec) {
  const std::string header = "# mptp_calibrate recording; input: " + rec.input + "\n";
  {
    std::ofstream csv(prefix + ".segments.csv");
    csv.precision(17);
    csv << header << "# duration " << rec.duration << "\n";
    csv << "truth_x0,truth_y0,truth_th0,truth_x1,truth_y1,truth_th1,odom_x0,odom_y0,odom_th0,odom_x1,odom_y1,"
           "odom_th1,duration\n";
    for (const auto& r : rec.segments)
      csv << r.truth_start(0) << ',' << r.truth_start(1) << ',' << r.truth_start(2) << ',' << r.truth_end(0) << ','
          << r.truth_end(1) << ',' << r.truth_end(2) << ',' << r.odom_start(0) << ',' << r.odom_start(1) << ','
          << r.odom_start(2) << ',' << r.odom_end(0) << ',' << r.odom_end(1) << ',' << r.odom_end(2) << ','
          << r.duration << '\n';
    if (!csv) return Status::inputError("cannot write " + prefix + ".segments.csv");
  }
  std::ofstream csv(prefix + ".samples.csv");
  csv.precision(17);
  const execution::SampleCounts& c = rec.counts;
  csv << header << "# counts " << c.frames << ' ' << c.candidates << ' ' << c.detections << ' ' << c.unmatched << ' '
      << c.outside << "\n";
  csv << "tag_size,range,bearing,viewing_angle,detected,measured_range,measured_bearing,landmark,time\n";
  for (const auto& s : rec.samples)
    csv << s.tag_size << ',' << s.range << ',' << s.bearing << ',' << s.viewing_angle << ',' << (s.detected ? 1 : 0)
        << ',' << s.measured_range << ',' << s.measured_bearing << ',' << s.landmark << ',' << s.time << '\n';
  if (!csv) return Status::inputError("cannot write " + prefix + ".samples.csv");
  return Status::ok();
}

/// Reads the numeric rows of a recording file (comment lines and the column
/// header skipped) with `columns` values each (or `old_columns`, an earlier
/// format's, when > 0).
Status readRows(const std::string& path, size_t columns, std::vector<std::vector<double>>* rows,
                std::vector<std::string>* comments, size_t old_columns = 0) {
  std::ifstream in(path);
  if (!in) return Status(StatusCode::kNotFound, path + ": cannot open the recording file");
  std::string line;
  int number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    if (line[0] == '#') {
      comments->push_back(line.substr(1));
      continue;
    }
    if (!header) {  // the column names
      header = true;
      continue;
    }
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string item; std::getline(ss, item, ',');) {
      char* end = nullptr;
      const double x = std::strtod(item.c_str(), &end);
      if (item.empty() || *end != '\0')
        return Status::inputError(path + ":" + std::to_string(number) + ": '" + item + "' is not a number");
      v.push_back(x);
    }
    if (v.size() != columns && (old_columns == 0 || v.size() != old_columns))
      return Status::inputError(path + ":" + std::to_string(number) + ": expected " + std::to_string(columns) +
                                (old_columns ? " (or " + std::to_string(old_columns) + ")" : std::string()) +
                                " values, found " + std::to_string(v.size()));
    rows->push_back(std::move(v));
  }
  return Status::ok();
}

Result<Recording> readRecording(const std::string& prefix) {
  Recording rec;
  std::vector<std::vector<double>> rows;
  std::vector<std::string> comments;
  Status s = readRows(prefix + ".segments.csv", 13, &rows, &comments);
  if (!s) return s;
  for (const auto& v : rows) {
    belief::OdometrySegment g;
    g.truth_start << v[0], v[1], v[2];
    g.truth_end << v[3], v[4], v[5];
    g.odom_start << v[6], v[7], v[8];
    g.odom_end << v[9], v[10], v[11];
    g.duration = v[12];
    rec.segments.push_back(g);
  }
  for (const auto& c : comments)
    if (c.rfind(" duration ", 0) == 0) rec.duration = std::strtod(c.c_str() + 10, nullptr);
  rows.clear();
  comments.clear();
  s = readRows(prefix + ".samples.csv", 9, &rows, &comments, 7);  // 7: before landmark and time were kept
  if (!s) return s;
  for (const auto& v : rows) {
    belief::ObservationSample sample{v[0], v[1], v[2], v[3], v[4] != 0.0, v[5], v[6]};
    if (v.size() == 9) {
      sample.landmark = static_cast<int>(v[7]);
      sample.time = v[8];
    }
    rec.samples.push_back(sample);
  }
  std::string input = "?";
  for (const auto& c : comments) {
    if (c.rfind(" counts ", 0) == 0) {
      std::stringstream ss(c.substr(8));
      ss >> rec.counts.frames >> rec.counts.candidates >> rec.counts.detections >> rec.counts.unmatched >>
          rec.counts.outside;
    }
    const std::string key = " mptp_calibrate recording; input: ";
    if (c.rfind(key, 0) == 0) input = c.substr(key.size());
  }
  rec.input = "recording " + prefix + " (" + input + ")";
  return rec;
}

using StopOptions = execution::ObservationStopOptions;

Result<Recording> simulate(const world::World& world, const std::string& sim_path, const std::string& camera_path,
                           const sim::CalibrationRoutineOptions& routine, double camera_rate,
                           const StopOptions& stops) {
  auto options = sim::loadSimOptions(sim_path);
  if (!options) return options.status();
  options->dynamic_obstacles = false;  // an empty calibration floor
  options->seed = routine.seed;
  auto simulator = sim::BulletWorld::create(world, *options);
  if (!simulator) return simulator.status();
  std::optional<sim::AprilTagCamera> camera;
  Random camera_rng(routine.seed * 7919 + 17);
  int every = 0;
  if (camera_rate > 0.0) {
    auto config = sim::loadCameraConfig(camera_path);
    if (!config) return config.status();
    auto cam = sim::AprilTagCamera::create(*config);
    if (!cam) return cam.status();
    camera.emplace(std::move(cam).value());
    camera->setLineOfSightTest((*simulator)->lineOfSightTest(config->tag_clearance));
    every = std::max(1, static_cast<int>(std::lround(1.0 / (camera_rate * options->time_step))));
  }
  Recording rec;
  long steps = 0;
  auto capture = [&](sim::BulletWorld& s) {
    execution::CalibrationFrame f;
    f.time = s.time();
    f.truth = s.groundTruth();
    // A frame in which no tag is drawn shows only walls: nothing to detect,
    // and rendering it (the image is not kept) would dominate the run time.
    if (camera->visibleTags(f.truth, world).empty()) {
      rec.frames.push_back(std::move(f));
      return;
    }
    for (const sim::Detection& d : camera->capture(f.truth, world, camera_rng, nullptr, s.velocity().w))
      f.detections.push_back(execution::FrameDetection{d.tag_id, d.landmark, d.range, d.bearing});
    rec.frames.push_back(std::move(f));
  };
  auto observer = [&](sim::BulletWorld& s) {
    if (camera && ++steps % every == 0) capture(s);
  };
  std::vector<sim::RecordedSegment> recorded;
  auto run = sim::runCalibrationRoutine(**simulator, routine, &recorded, observer);
  if (!run) {
    std::fprintf(stderr, "mptp_calibrate: %s (%zu segments recorded)\n", run.status().message().c_str(),
                 recorded.size());
    if (recorded.size() < 50) return run.status();
  }
  for (const auto& r : recorded) {
    rec.segments.push_back(belief::OdometrySegment{r.truth_start, r.truth_end, r.odom_start, r.odom_end, r.duration});
    rec.duration += r.duration;
  }
  const size_t moving_frames = rec.frames.size();
  int stops_placed = 0;
  if (camera && stops.stops > 0 && !world.landmarks().empty()) {
    sim::BulletWorld& sim = **simulator;
    Random rng(routine.seed * 104729 + 3);
    const double dt = options->time_step;
    for (int k = 0; k < stops.stops; ++k) {
      auto pose = execution::drawObservationStop(world, stops, rng);
      if (!pose) continue;
      Status placed = sim.setRobotPose(*pose);
      if (!placed) continue;
      ++stops_placed;
      auto frameHere = [&] {
        for (double t = 0.0; t < 1.0 / camera_rate; t += dt) {
          sim.setCommand(sim::Twist{0.0, 0.0});
          sim.step(dt);
        }
        sim.setCommand(sim::Twist{0.0, 0.0});
        sim.step(dt);
        capture(sim);
      };
      for (int f = 0; f < stops.frames; ++f) frameHere();
      for (int f = 0; f < stops.displaced_frames; ++f) {
        auto displaced = execution::displaceStop(world, *pose, stops, rng);
        if (displaced && sim.setRobotPose(*displaced)) frameHere();
      }
    }
  }
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "simulator in process: routine (execution::CalibrationDriver) with %zu camera frames while moving, "
                "then %zu frames at %d observation stops (of %d drawn); world %s, sim %s, camera %s at %g Hz, "
                "seed %llu%s",
                moving_frames, rec.frames.size() - moving_frames, stops_placed, stops.stops, world.sourcePath().c_str(),
                sim_path.c_str(), camera_path.c_str(), camera_rate, static_cast<unsigned long long>(routine.seed),
                run ? "" : "; the routine stopped early, the recording is partial");
  rec.input = buf;
  return rec;
}

Result<Recording> readBag(const std::string& bag_path, const ros_adapter::CalibrationBagTopics& topics) {
  auto bag = ros_adapter::readCalibrationBag(bag_path, topics);
  if (!bag) return bag.status();
  Recording rec;
  auto segments = execution::segmentsBetweenStandstills(bag->truth, bag->odometry);
  if (!segments) return segments.status();
  rec.segments = std::move(segments).value();
  rec.frames = std::move(bag->frames);
  rec.duration = bag->duration;
  rec.input = "rosbag " + bag_path + " (truth '" + topics.truth + "', odometry '" + topics.odometry +
              "', detections '" + topics.detections + "'; " + std::to_string(bag->detection_messages) +
              " detection messages, " + std::to_string(bag->frames_without_truth) + " outside the truth track)";
  return rec;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string src = mptp::packageDirectory();
  std::string world_path = src + "/config/worlds/office.yaml";
  std::string sim_path = src + "/config/sim.yaml";
  std::string camera_path = src + "/config/camera.yaml";
  std::string belief_path = src + "/config/belief.yaml";
  std::string out_path, save_prefix, area_text;
  std::vector<std::string> bag_paths, recording_prefixes;
  bool simulate_run = false, world_given = false;
  double camera_rate = 1.0;
  sim::CalibrationRoutineOptions routine;
  routine.segments = 400;
  StopOptions stops;
  stops.stops = 4000;
  stops.frames = 2;  // two frames per stop: the repeat pairs (what frames at one geometry share)
  ros_adapter::CalibrationBagTopics topics;
  belief::ObservationFitOptions obs_options;
  std::ostringstream command;
  for (int i = 0; i < argc; ++i) command << (i ? " " : "") << argv[i];
  ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    Status s;
    if (a == "--simulate") simulate_run = true;
    else if (a == "--bag") { std::string v; s = assign(args.value(), &v); bag_paths.push_back(v); }
    else if (a == "--recording") { std::string v; s = assign(args.value(), &v); recording_prefixes.push_back(v); }
    else if (a == "--world") { s = assign(args.value(), &world_path); world_given = true; }
    else if (a == "--sim") s = assign(args.value(), &sim_path);
    else if (a == "--camera") s = assign(args.value(), &camera_path);
    else if (a == "--belief") s = assign(args.value(), &belief_path);
    else if (a == "--segments") s = assign(args.integer(1), &routine.segments);
    else if (a == "--seed") s = assign(args.integer(0), &routine.seed);
    else if (a == "--stops") s = assign(args.integer(0), &stops.stops);
    else if (a == "--frames-per-stop") s = assign(args.integer(1), &stops.frames);
    else if (a == "--displaced-frames") s = assign(args.integer(0), &stops.displaced_frames);
    else if (a == "--camera-rate") s = assign(args.number(0.0, true, "a rate >= 0 Hz"), &camera_rate);
    else if (a == "--area") s = assign(args.value(), &area_text);
    else if (a == "--truth-topic") s = assign(args.value(), &topics.truth);
    else if (a == "--odom-topic") s = assign(args.value(), &topics.odometry);
    else if (a == "--detections-topic") s = assign(args.value(), &topics.detections);
    else if (a == "--rate") s = assign(args.number(0.0, false, "a rate in (0, 1)"), &obs_options.detection_rate);
    else if (a == "--out") s = assign(args.value(), &out_path);
    else if (a == "--save-recording") s = assign(args.value(), &save_prefix);
    else return usage("unknown argument " + a);
    if (!s) return usage(s.message());
  }
  const int kinds = (simulate_run ? 1 : 0) + (bag_paths.empty() ? 0 : 1) + (recording_prefixes.empty() ? 0 : 1);
  if (kinds != 1) return usage("give one kind of input: --simulate, --bag FILE.bag ..., or --recording PREFIX ...");
  if (!bag_paths.empty() && !world_given) return usage("--bag needs --world (the map the tags are on)");
  if (!save_prefix.empty() && bag_paths.size() + recording_prefixes.size() > 1)
    return usage("--save-recording writes one run: give one input");
  if (!(obs_options.detection_rate < 1.0)) return usage("--rate must be below 1");
  if (!area_text.empty()) {
    Status s = parseArea(area_text, &routine.area);
    if (!s) return usage(s.message());
  }
  auto world = world::World::load(world_path);
  if (!world) return usage(world.status().toString());
  // The hand-set values the fit is printed beside (belief.yaml's own, not
  // the calibration it may include).
  auto belief = belief::loadBeliefParams(belief_path, /*apply_calibration=*/false);
  if (!belief) return usage(belief.status().toString());

  // One Recording per run; then pooled.
  std::vector<Recording> runs;
  auto failed = [](const Status& st) {
    std::fprintf(stderr, "mptp_calibrate: %s\n", st.toString().c_str());
    return st.code() == StatusCode::kInputError || st.code() == StatusCode::kNotFound ? 3 : 2;
  };
  if (simulate_run) {
    auto r = simulate(*world, sim_path, camera_path, routine, camera_rate, stops);
    if (!r) return failed(r.status());
    runs.push_back(std::move(r).value());
  }
  for (const auto& b : bag_paths) {
    auto r = readBag(b, topics);
    if (!r) return failed(r.status());
    runs.push_back(std::move(r).value());
  }
  for (const auto& prefix : recording_prefixes) {
    auto r = readRecording(prefix);
    if (!r) return failed(r.status());
    runs.push_back(std::move(r).value());
  }
  Recording rec;
  for (size_t k = 0; k < runs.size(); ++k) {
    Recording& r = runs[k];
    makeSamples(*world, &r);
    if (!save_prefix.empty()) {
      Status st = saveRecording(save_prefix, r);
      if (!st) return failed(st);
    }
    for (auto g : r.segments) {
      g.run = static_cast<int>(k);
      rec.segments.push_back(g);
    }
    for (auto sample : r.samples) {
      sample.run = static_cast<int>(k);
      rec.samples.push_back(sample);
    }
    rec.counts.frames += r.counts.frames;
    rec.counts.candidates += r.counts.candidates;
    rec.counts.detections += r.counts.detections;
    rec.counts.unmatched += r.counts.unmatched;
    rec.counts.outside += r.counts.outside;
    rec.duration += r.duration;
    rec.input += (k ? "; " : "") + std::string(runs.size() > 1 ? "run " + std::to_string(k) + ": " : "") + r.input;
  }
  const execution::SampleCounts& counts = rec.counts;
  const std::vector<belief::ObservationSample>& samples = rec.samples;

  int exit_code = 0;
  auto motion = belief::fitMotionNoise(rec.segments);
  if (!motion) {
    std::fprintf(stderr, "mptp_calibrate: odometry fit: %s\n", motion.status().message().c_str());
    exit_code = 2;
  }
  auto observation = belief::fitObservationModel(samples, obs_options);
  if (!observation) {
    std::fprintf(stderr, "mptp_calibrate: observation fit: %s\n", observation.status().message().c_str());
    exit_code = 2;
  }

  const belief::BeliefParams& old = *belief;
  std::ostringstream y;
  y << "# Calibration of the planner's models, written by mptp_calibrate (issue 12\n"
    << "# item 4). config/belief.yaml includes a file like this one with its key\n"
    << "# `calibration`: motion, observation and sensing below then replace its\n"
    << "# hand-set values. The *_fit sections hold the intervals (" << num(100 * obs_options.confidence)
    << " %), the\n"
    << "# errors the models cannot represent, and the hand-set values beside.\n"
    << "# Regenerate with the command under provenance; do not edit the values.\n"
    << "provenance:\n"
    << "  tool: mptp_calibrate\n"
    << "  command: " << quoted(command.str()) << "\n"
    << "  input: " << quoted(rec.input) << "\n"
    << "  date: " << quoted(utcNow()) << "\n"
    << "  duration: " << num(rec.duration) << "  # [s] recorded\n"
    << "  runs: " << runs.size() << "  # power-ups of the base, each with its own heading-rate bias\n"
    << "  segments: " << rec.segments.size() << "\n"
    << "  frames: " << counts.frames << "\n"
    << "  candidates: " << counts.candidates << "  # (frame, tag) pairs that could have been seen\n"
    << "  detections: " << counts.detections << "\n"
    << "  unmatched_detections: " << counts.unmatched << "\n"
    << "  detections_outside_candidates: " << counts.outside << "  # left out\n";
  if (motion) {
    const belief::MotionNoiseFit& m = *motion;
    y << "motion:\n"
      << "  alpha1: " << num(m.noise.alpha1) << "\n"
      << "  alpha2: " << num(m.noise.alpha2) << "\n"
      << "  alpha3: " << num(m.noise.alpha3) << "\n"
      << "  alpha4: " << num(m.noise.alpha4) << "\n"
      << "  heading_bias_stddev: " << num(m.heading_bias_stddev.value) << "  # [rad/s] across the "
      << m.run_heading_bias.size() << " run(s)\n"
      << "motion_fit:\n"
      << "  segments: " << m.segments << "\n"
      << "  turns_on_spot: " << m.turns_on_spot << "\n"
      << "  alpha1: " << flow(m.alpha[0]) << "  # hand-set: " << num(old.motion.alpha1) << "\n"
      << "  alpha2: " << flow(m.alpha[1]) << "  # hand-set: " << num(old.motion.alpha2) << "\n"
      << "  alpha3: " << flow(m.alpha[2]) << "  # hand-set: " << num(old.motion.alpha3) << "\n"
      << "  alpha4: " << flow(m.alpha[3]) << "  # hand-set: " << num(old.motion.alpha4) << "\n"
      << "  # Systematic errors W cannot represent (mean relative residuals):\n"
      << "  translation_scale: " << flowBias(m.translation_scale_bias) << "\n"
      << "  rotation_scale: " << flowBias(m.rotation_scale_bias) << "\n"
      << "  heading_drift_rate: " << flowBias(m.heading_drift_rate) << "  # [rad/s] before the bias is removed\n"
      << "  # The heading-rate bias of each run (odometry minus truth, [rad/s]), fitted with\n"
      << "  # the alphas; its spread across runs is the EKF's prior (one run: |b|, a wide estimate).\n"
      << "  heading_bias_stddev: " << flow(m.heading_bias_stddev) << "\n"
      << "  run_heading_bias:\n";
    for (const auto& rb : m.run_heading_bias)
      y << "    - {run: " << rb.run << ", segments: " << rb.segments << ", bias: " << flowBias(rb.bias) << "}\n";
  }
  if (observation) {
    const belief::ObservationModelFit& o = *observation;
    // The sensing limits the planner uses: the envelope of the tag size most
    // of the samples have.
    std::map<double, int> per_size;
    for (const auto& s : samples) ++per_size[s.tag_size];
    const belief::DetectionEnvelope* main_env = &o.envelopes.front();
    for (const auto& e : o.envelopes)
      if (per_size[e.tag_size] > per_size[main_env->tag_size]) main_env = &e;
    y << "observation:\n"
      << "  sigma_r0: " << num(o.noise.sigma_r0) << "\n"
      << "  k_r: " << num(o.noise.k_r) << "\n"
      << "  k_r2: " << num(o.noise.k_r2) << "  # [1/m]\n"
      << "  sigma_phi: " << num(o.noise.sigma_phi) << "\n"
      << "  range_bias0: " << num(o.noise.range_bias0) << "  # [m] the EKF expects z = h(x) + bias\n"
      << "  range_bias_slope: " << num(o.noise.range_bias_slope) << "  # [m/m]\n"
      << "  range_bias_quadratic: " << num(o.noise.range_bias_quadratic) << "  # [1/m]\n"
      << "  range_bias_cubic: " << num(o.noise.range_bias_cubic) << "  # [1/m^2]\n"
      << "  bearing_bias: " << num(o.noise.bearing_bias) << "  # [rad]\n";
    if (!o.noise.range_bias_by_viewing.empty()) {
      y << "  # The range bias's viewing-angle term in units of sigma_r(r), at |psi| = k step [rad]\n"
        << "  # (piecewise linear; the EKF adds it where the tag's facing is known):\n"
        << "  range_bias_by_viewing:\n"
        << "    step: " << num(o.noise.range_bias_viewing_step) << "\n"
        << "    values: [";
      for (size_t k = 0; k < o.noise.range_bias_by_viewing.size(); ++k)
        y << (k ? ", " : "") << num(o.noise.range_bias_by_viewing[k]);
      y << "]\n";
    }
    if (o.noise.hasSharedError()) {
      y << "  # The parts of the error that frames of one tag share (fraction of Q's variance,\n"
        << "  # correlation exp(-d / length) over the view distance d [m]); the EKF carries them per tag:\n"
        << "  shared:\n";
      const char* names[4] = {"range_fast", "range_slow", "bearing_fast", "bearing_slow"};
      for (int c = 0; c < 4; ++c) {
        const belief::SharedError& e = c < 2 ? o.noise.range_shared[c] : o.noise.bearing_shared[c - 2];
        if (e.fraction > 0.0 && e.length > 0.0)
          y << "    " << names[c] << ": {fraction: " << num(e.fraction) << ", length: " << num(e.length) << "}\n";
      }
    }
    y << "sensing:  # detection envelope at rate " << num(obs_options.detection_rate) << " of the "
      << num(main_env->tag_size) << " m tags\n"
      << "  tag_size: " << num(main_env->tag_size) << "\n"
      << "  range_min: " << num(main_env->limits.range_min) << "\n"
      << "  range_max: " << num(main_env->limits.range_max) << "\n"
      << "  fov: " << num(main_env->limits.fov) << "\n"
      << "  max_viewing_angle: " << num(main_env->limits.max_viewing_angle) << "\n"
      << "observation_fit:\n"
      << "  detections_used: " << o.used << "  # inside the envelope, outliers removed\n"
      << "  outliers: " << o.outliers << "\n"
      << "  sigma_r0: " << flow(o.sigma_r0) << "  # hand-set: " << num(old.observation.sigma_r0) << "\n"
      << "  k_r: " << flow(o.k_r) << "  # hand-set: " << num(old.observation.k_r) << "\n"
      << "  k_r2: " << flow(o.k_r2) << "  # [1/m] hand-set: " << num(old.observation.k_r2) << "\n"
      << "  sigma_phi: " << flow(o.sigma_phi) << "  # hand-set: " << num(old.observation.sigma_phi) << "\n"
      << "  # Biases Q cannot represent: range error = bias0 + bias_slope r + bias_quadratic r^2\n"
      << "  # + bias_cubic r^3.\n"
      << "  range_bias0: " << flowBias(o.range_bias0) << "  # [m]\n"
      << "  range_bias_slope: " << flowBias(o.range_bias_slope) << "  # [m/m]\n"
      << "  range_bias_quadratic: " << flowBias(o.range_bias_quadratic) << "  # [1/m]\n"
      << "  range_bias_cubic: " << flowBias(o.range_bias_cubic) << "  # [1/m^2]\n"
      << "  bearing_bias: " << flowBias(o.bearing_bias) << "  # [rad]\n"
      << "  # The r^2 terms of the range model, each by likelihood ratio against the linear form,\n"
      << "  # and the bias's r^3 term against the quadratic bias (in the model above when significant):\n"
      << "  quadratic_terms:\n";
    for (const auto* e : {&o.bias_quadratic_test, &o.sigma_quadratic_test, &o.bias_cubic_test}) {
      if (e->term.empty()) continue;  // the cubic test runs only when the quadratic bias is kept
      y << "    - {quantity: " << (e == &o.sigma_quadratic_test ? "range_sigma" : "range_bias") << ", term: "
        << quoted(e->term) << ", coefficient: " << flow(e->coefficient) << ", lr_statistic: " << num(e->lr_statistic)
        << ", significant: " << (e->significant ? "true" : "false") << "}\n";
    }
    y << "  # The range residual by viewing angle in units of sigma_r (least squares on hat functions\n"
      << "  # of |psi|, alternated with the polynomial; jackknife intervals over the (run, tag) groups);\n"
      << "  # in the model when max |value| / stddev exceeds the Bonferroni-corrected quantile:\n"
      << "  range_bias_by_viewing:\n"
      << "    step: " << num(o.range_bias_viewing_step) << "  # [rad]\n"
      << "    max_z: " << num(o.viewing_bias_max_z) << "\n"
      << "    threshold: " << num(o.viewing_bias_threshold) << "\n"
      << "    significant: " << (o.viewing_bias_significant ? "true" : "false") << "\n"
      << "    knots:  # [|psi|, detections (hat weights), value, stddev, lower, upper]\n";
    for (size_t k = 0; k < o.range_bias_by_viewing.size(); ++k) {
      const belief::Estimate& e = o.range_bias_by_viewing[k];
      y << "      - [" << num(k * o.range_bias_viewing_step) << ", " << o.range_bias_by_viewing_samples[k] << ", "
        << num(e.value) << ", " << num(e.stddev) << ", " << num(e.lower) << ", " << num(e.upper) << "]\n";
    }
    y << "  # Extra sigma terms, by likelihood ratio against the fitted form (reported, not modelled):\n"
      << "  effects:\n";
    for (const auto& e : o.range_effects)
      y << "    - {quantity: range, term: " << quoted(e.term) << ", coefficient: " << flow(e.coefficient)
        << ", lr_statistic: " << num(e.lr_statistic) << ", significant: " << (e.significant ? "true" : "false")
        << "}\n";
    for (const auto& e : o.bearing_effects)
      y << "    - {quantity: bearing, term: " << quoted(e.term) << ", coefficient: " << flow(e.coefficient)
        << ", lr_statistic: " << num(e.lr_statistic) << ", significant: " << (e.significant ? "true" : "false")
        << "}\n";
    if (o.repeats.pairs >= 20) {
      const belief::RepeatCorrelation& rc = o.repeats;
      y << "  # Frames of one tag from the same true geometry (observation stops of several frames):\n"
        << "  # the correlation of their normalised errors is the part of Q's variance the frames share\n"
        << "  # (a function of the geometry, not drawn afresh per frame; the EKF takes frames as independent).\n"
        << "  repeats:\n"
        << "    pairs: " << rc.pairs << "\n"
        << "    range_correlation: " << flow(rc.range) << "\n"
        << "    bearing_correlation: " << flow(rc.bearing) << "\n"
        << "    frame_sigma_r0: " << flow(rc.frame_sigma_r0) << "  # the per-frame part alone\n"
        << "    frame_k_r: " << flow(rc.frame_k_r) << "\n"
        << "    frame_k_r2: " << flow(rc.frame_k_r2) << "  # [1/m]\n"
        << "    frame_sigma_phi: " << flow(rc.frame_sigma_phi) << "\n";
    } else {
      y << "  repeats: {pairs: " << o.repeats.pairs << "}  # too few frames at one geometry to tell (--frames-per-stop 2)\n";
    }
    if (o.repeats.pairs_fitted > 0) {
      const belief::RepeatCorrelation& rc = o.repeats;
      y << "  # The sharing as rho0 exp(-d / L) in the view distance d between consecutive detections of\n"
        << "  # one tag (belief::viewDistance), by maximum likelihood; L's interval from the profile likelihood:\n"
        << "  correlation_length:\n"
        << "    pairs: " << rc.pairs_fitted << "\n"
        << "    range_rho0: " << flow(rc.range_rho0) << "\n"
        << "    range_length: " << flow(rc.range_length) << "  # [m]"
        << (rc.range_length_censored ? " censored: a bound at the searched edge (1 mm, 20 m)" : "") << "\n"
        << "    bearing_rho0: " << flow(rc.bearing_rho0) << "\n"
        << "    bearing_length: " << flow(rc.bearing_length) << "  # [m]"
        << (rc.bearing_length_censored ? " censored: a bound at the searched edge (1 mm, 20 m)" : "") << "\n";
    }
    if (o.repeats.range_shared.groups >= 2 || o.repeats.bearing_shared.groups >= 2) {
      const belief::RepeatCorrelation& rc = o.repeats;
      y << "  # The sharing as two Gauss-Markov components in the view distance d (the EKF's model):\n"
        << "  # rho(d) = a_fast exp(-d / L_fast) + a_slow exp(-d / L_slow), over every pair of one tag's\n"
        << "  # detections in one run, least squares on the binned correlations; intervals by the\n"
        << "  # delete-one jackknife over the (run, tag) groups:\n"
        << "  shared_components:\n"
        << "    groups: " << rc.range_shared.groups << "\n"
        << "    pairs: " << rc.range_shared.pairs << "\n";
      for (const auto* f : {&rc.range_shared, &rc.bearing_shared}) {
        const char* q = f == &rc.range_shared ? "range" : "bearing";
        y << "    " << q << "_fast: {fraction: " << flow(f->fraction[0]) << ", length: " << flow(f->length[0])
          << "}\n"
          << "    " << q << "_slow: {fraction: " << flow(f->fraction[1]) << ", length: " << flow(f->length[1])
          << "}\n"
          << "    " << q << "_rms_residual: " << num(f->rms_residual) << "\n";
      }
      y << "  correlation_by_view_distance:  # every pair of one tag in one run: [lo, hi, pairs, range, bearing]\n";
      for (const auto& b : rc.by_view_distance)
        y << "    - [" << num(b.lo) << ", " << (std::isfinite(b.hi) ? num(b.hi) : std::string(".inf")) << ", "
          << b.pairs << ", " << num(b.range) << ", " << num(b.bearing) << "]\n";
    }
    y << "  # Consecutive detections of one tag: their error correlation by their view distance\n"
      << "  # (belief::viewDistance) [lo, hi) m (0 when < 20 pairs):\n"
      << "  correlation_by_displacement:  # [lo, hi, pairs, range, bearing]\n";
    for (const auto& b : o.repeats.by_displacement)
      y << "    - [" << num(b.lo) << ", " << num(b.hi) << ", " << b.pairs << ", " << num(b.range) << ", "
        << num(b.bearing) << "]\n";
    y << "  envelopes:  # hand-set (derived from belief.yaml's camera): range_min " << num(old.sensing.range_min)
      << ", range_max " << num(old.sensing.range_max) << ", fov " << num(old.sensing.fov)
      << ", max_viewing_angle " << num(old.sensing.max_viewing_angle) << "\n";
    for (const auto& e : o.envelopes) {
      y << "    - tag_size: " << num(e.tag_size) << "\n"
        << "      range_min: " << num(e.limits.range_min) << (e.range_min_censored ? "  # censored: no closer data" : "")
        << "\n"
        << "      range_max: " << num(e.limits.range_max)
        << (e.range_max_censored ? "  # censored: never seen to fail, the limit is beyond" : "") << "\n"
        << "      fov: " << num(e.limits.fov) << (e.fov_censored ? "  # censored" : "") << "\n"
        << "      max_viewing_angle: " << num(e.limits.max_viewing_angle)
        << (e.viewing_angle_censored ? "  # censored" : "") << "\n"
        << "      samples: " << e.samples << "\n"
        << "      inside: " << e.inside << "\n"
        << "      rate_inside: " << flow(e.rate_inside) << "\n"
        << "      rate_outside: " << flow(e.rate_outside) << "\n";
    }
    y << "  undetermined:  # tag sizes whose envelope the data cannot place (left out of the fit)\n";
    for (const auto& [size, why] : o.undetermined)
      y << "    - {tag_size: " << num(size) << ", reason: " << quoted(why) << "}\n";
    y << "  # [tag_size, range_lo, range_hi, viewing_lo, viewing_hi, candidates, detections,\n"
      << "  #  range_error_mean, range_error_std, bearing_error_mean, bearing_error_std],\n"
      << "  # over the candidates inside the field of view beyond range_min:\n"
      << "  cells:\n";
    for (const auto& c : o.cells)
      y << "    - [" << num(c.tag_size) << ", " << num(c.range_lo) << ", " << num(c.range_hi) << ", "
        << num(c.viewing_lo) << ", " << num(c.viewing_hi) << ", " << c.samples << ", " << c.detections << ", "
        << num(c.range_error_mean) << ", " << num(c.range_error_std) << ", " << num(c.bearing_error_mean) << ", "
        << num(c.bearing_error_std) << "]\n";
  }
  std::printf("%s", y.str().c_str());
  if (!out_path.empty()) {
    // belief.yaml can include only a complete calibration: a partial one
    // goes beside it, named so.
    const std::string path = exit_code == 0 ? out_path : out_path + ".incomplete";
    std::ofstream f(path);
    f << y.str();
    f.close();
    if (!f) {
      std::fprintf(stderr, "mptp_calibrate: cannot write %s\n", path.c_str());
      return 3;
    }
    if (exit_code != 0)
      std::fprintf(stderr, "mptp_calibrate: a fit failed; the partial result is in %s, not %s\n", path.c_str(),
                   out_path.c_str());
  }
  return exit_code;
}
