// camera_bench: empirical measurement noise of the simulated AprilTag camera.
//
// Renders one tag at ranges 1..6 m and viewing angles 0..60 deg (random sign,
// random bearing inside the field of view, so the tag lands at random sub-pixel
// positions), detects it with libapriltag and compares the range and bearing
// computed from the detected pose with the truth. Prints, per (range, angle):
// the detection rate, range error mean/std, bearing error mean/std, whether
// the sensing limits derived from config/belief.yaml's camera say the tag is
// detectable, and the observation noise Q that belief.yaml assumes there; then
// a least-squares fit sigma_r(r) = sigma_r0 + k_r r and the pooled bearing std
// over the detectable cells, to compare with belief.yaml's Q.
//
// Usage: camera_bench [--tag-size M] [--trials N] [--seed S]
//                     [--camera config/camera.yaml] [--belief config/belief.yaml]
//                     [--csv out.csv]
// The camera draws every tag in view and the detector alone decides; the
// planner's model (belief.yaml) is read only to compare with it.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "mptp/belief/observation_model.h"
#include "mptp/belief/params.h"
#include "mptp/common/angles.h"
#include "mptp/common/cli.h"
#include "mptp/common/random.h"
#include "mptp/common/resource_path.h"
#include "mptp/sim/apriltag_camera.h"

using namespace mptp;

namespace {

struct Stats {
  int n = 0;
  double sum = 0, sum2 = 0;
  void add(double v) {
    ++n;
    sum += v;
    sum2 += v * v;
  }
  double mean() const { return n ? sum / n : std::nan(""); }
  double std() const {
    if (n < 2) return std::nan("");
    return std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1)));
  }
  double rms() const { return n ? std::sqrt(sum2 / n) : std::nan(""); }
};

}  // namespace

int main(int argc, char** argv) {
  const std::string src = mptp::packageDirectory();
  std::string camera_yaml = src + "/config/camera.yaml";
  std::string belief_yaml = src + "/config/belief.yaml";
  std::string csv_path;
  double tag_size = 0.2;  // the worlds' tags
  int trials = 30;
  unsigned long long seed = 1;
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    Status s;
    if (a == "--tag-size") s = mptp::assign(args.number(0.0, false), &tag_size);
    else if (a == "--trials") s = mptp::assign(args.integer(1), &trials);
    else if (a == "--seed") s = mptp::assign(args.integer(0), &seed);
    else if (a == "--camera") s = mptp::assign(args.value(), &camera_yaml);
    else if (a == "--belief") s = mptp::assign(args.value(), &belief_yaml);
    else if (a == "--csv") s = mptp::assign(args.value(), &csv_path);
    else {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 3;
    }
    if (!s) {
      std::fprintf(stderr, "%s\n", s.message().c_str());
      return 3;
    }
  }
  auto config = sim::loadCameraConfig(camera_yaml);
  if (!config) {
    std::fprintf(stderr, "%s\n", config.status().toString().c_str());
    return 3;
  }
  auto belief = belief::loadBeliefParams(belief_yaml);
  if (!belief) {
    std::fprintf(stderr, "%s\n", belief.status().toString().c_str());
    return 3;
  }
  auto camera = sim::AprilTagCamera::create(*config);
  if (!camera) {
    std::fprintf(stderr, "%s\n", camera.status().toString().c_str());
    return 3;
  }
  belief::CameraParams planner_camera = belief->camera;
  planner_camera.tag_size = tag_size;
  const belief::SensingLimits limits = belief::deriveSensingLimits(planner_camera);
  const belief::ObservationNoise& q = belief->observation;
  mptp::Random rng(seed);

  std::printf("# camera_bench seed=%llu trials=%d tag_size=%.3f m fx=%.1f %dx%d noise_sigma=%.1f "
              "blur_sigma=%.2f exposure_jitter=%.2f supersampling=%d quad_decimate=%.1f\n",
              seed, trials, tag_size, config->intrinsics.fx, config->intrinsics.width,
              config->intrinsics.height, config->render.noise_sigma, config->render.blur_sigma,
              config->render.exposure_jitter, config->render.supersampling,
              config->detector.quad_decimate);
  std::printf("# the planner's limits (belief.yaml) for this tag: range_max=%.3f m (x cos(psi)), fov=%.2f deg, "
              "max_viewing_angle=%.1f deg\n",
              limits.range_max, mptp::radToDeg(limits.fov),
              mptp::radToDeg(limits.max_viewing_angle));
  std::printf("# belief.yaml Q: sigma_r = %.3f + %.3f r [m], sigma_phi = %.4f rad (%.2f deg)\n",
              q.sigma_r0, q.k_r, q.sigma_phi, mptp::radToDeg(q.sigma_phi));

  std::FILE* csv = nullptr;
  if (!csv_path.empty()) csv = std::fopen(csv_path.c_str(), "w");
  const char* header =
      "seed,tag_size,range,angle_deg,limits_ok,trials,det_rate,range_err_mean,range_err_std,"
      "bearing_err_mean_deg,bearing_err_std_deg,q_sigma_r,q_sigma_phi_deg,edge_px\n";
  std::printf("%s", header);
  if (csv) std::fprintf(csv, "%s", header);

  // Pooled over cells the limits call detectable: for the sigma_r fit and
  // the bearing std.
  std::vector<double> fit_r, fit_s;
  Stats bearing_all;
  int limit_cells = 0, limit_trials = 0, limit_detected = 0;
  double seconds = 0.0;
  int captures = 0;
  const double fov_margin = 0.5 * limits.fov;
  for (double r : {1.0, 2.0, 3.0, 4.0, 5.0, 6.0}) {
    for (double angle_deg : {0.0, 15.0, 30.0, 45.0, 60.0}) {
      Stats range_err, bearing_err;
      int detected = 0;
      const double psi_abs = mptp::degToRad(angle_deg);
      // The limits' verdict for this cell (at zero bearing).
      const bool limits_ok = limits.canDetect(r, 0.0, psi_abs);
      const double max_phi =
          std::max(0.0, fov_margin - std::atan2(0.5 * tag_size, r) - mptp::degToRad(2.0));
      for (int t = 0; t < trials; ++t) {
        const double phi = rng.uniform(-max_phi, max_phi);
        const double psi = (rng.uniform() < 0.5 ? -1.0 : 1.0) * psi_abs;
        world::Landmark lm;
        lm.id = "tag";
        lm.x = r * std::cos(phi);
        lm.y = r * std::sin(phi);
        lm.z = config->mount.z;
        lm.yaw = mptp::wrapAngle(phi + mptp::kPi + psi);
        lm.tag_id = static_cast<int>(rng.uniform(0.0, 587.0));
        lm.tag_size = tag_size;
        const auto t0 = std::chrono::steady_clock::now();
        auto cap = camera->captureDetailed(Eigen::Vector3d::Zero(), std::vector<world::Landmark>{lm}, rng);
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++captures;
        if (!cap) continue;
        for (const sim::Detection& d : cap->detections) {
          if (d.tag_id != lm.tag_id) continue;  // a false positive would show as a low rate
          ++detected;
          range_err.add(d.range - r);
          bearing_err.add(mptp::radToDeg(mptp::wrapAngle(d.bearing - phi)));
          break;
        }
      }
      const double rate = static_cast<double>(detected) / trials;
      const double edge = config->intrinsics.fx * tag_size / r;
      if (limits_ok) {
        ++limit_cells;
        limit_trials += trials;
        limit_detected += detected;
        if (range_err.n >= 2) {
          fit_r.push_back(r);
          fit_s.push_back(range_err.rms());
        }
        // Pool the bearing errors of this cell.
        bearing_all.n += bearing_err.n;
        bearing_all.sum += bearing_err.sum;
        bearing_all.sum2 += bearing_err.sum2;
      }
      char line[512];
      std::snprintf(line, sizeof line,
                    "%llu,%.3f,%.1f,%.0f,%d,%d,%.3f,%.4f,%.4f,%.3f,%.3f,%.4f,%.2f,%.1f\n", seed,
                    tag_size, r, angle_deg, limits_ok ? 1 : 0, trials, rate, range_err.mean(),
                    range_err.std(), bearing_err.mean(), bearing_err.std(), q.sigmaRange(r),
                    mptp::radToDeg(q.sigma_phi), edge);
      std::printf("%s", line);
      if (csv) std::fprintf(csv, "%s", line);
    }
  }
  if (csv) std::fclose(csv);

  // Least squares sigma(r) = a + b r through the per-cell RMS range errors.
  if (fit_r.size() >= 2) {
    double sr = 0, ss = 0, srr = 0, srs = 0;
    const double n = static_cast<double>(fit_r.size());
    for (size_t i = 0; i < fit_r.size(); ++i) {
      sr += fit_r[i];
      ss += fit_s[i];
      srr += fit_r[i] * fit_r[i];
      srs += fit_r[i] * fit_s[i];
    }
    const double b = (n * srs - sr * ss) / (n * srr - sr * sr);
    const double a = (ss - b * sr) / n;
    std::printf("# fit over cells inside the limits: range RMS error ~ %.4f + %.4f r [m] "
                "(belief.yaml: %.3f + %.3f r)\n",
                a, b, q.sigma_r0, q.k_r);
  }
  std::printf("# bearing error inside the limits: mean %.3f deg, std %.3f deg, RMS %.3f deg "
              "(belief.yaml sigma_phi %.2f deg)\n",
              bearing_all.mean(), bearing_all.std(), bearing_all.rms(),
              mptp::radToDeg(q.sigma_phi));
  std::printf("# detection rate inside the limits: %d/%d = %.3f over %d cells\n", limit_detected,
              limit_trials, limit_trials ? static_cast<double>(limit_detected) / limit_trials : 0.0,
              limit_cells);
  std::printf("# %.1f ms per capture (render + detect)\n", 1e3 * seconds / std::max(1, captures));
  return 0;
}
