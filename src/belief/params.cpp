#include "mptp/belief/params.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>

#include "mptp/common/angles.h"
#include "mptp/common/config_reader.h"
#include "mptp/common/yaml_file.h"

namespace mptp {
namespace belief {

bool SensingLimits::canDetect(double range, double bearing, double viewing_angle) const {
  // Written so that NaN inputs are never detectable.
  if (!(range >= range_min)) return false;
  const double psi = std::abs(viewing_angle);
  if (!(psi <= max_viewing_angle)) return false;
  // Apparent edge of the tag is ~ fx * tag_size * cos(psi) / range pixels.
  if (!(range <= range_max * std::cos(psi))) return false;
  // The whole tag, not only its centre, has to be inside the image.
  const double half_tag = tag_size > 0.0 ? std::atan2(0.5 * tag_size, range) : 0.0;
  return std::abs(bearing) + half_tag <= 0.5 * fov;
}

Status validateCamera(const CameraParams& c) {
  if (c.image_width <= 0 || c.image_height <= 0) {
    return Status::inputError("camera image size must be positive, got " +
                              std::to_string(c.image_width) + "x" + std::to_string(c.image_height));
  }
  if (!(c.fx > 0.0) || !std::isfinite(c.fx)) return Status::inputError("camera fx must be > 0");
  if (!(c.tag_size > 0.0) || !std::isfinite(c.tag_size)) {
    return Status::inputError("camera tag_size must be > 0");
  }
  if (!(c.min_tag_pixels > 0.0) ||
      c.min_tag_pixels > static_cast<double>(std::min(c.image_width, c.image_height))) {
    return Status::inputError(
        "camera min_tag_pixels must be in (0, min(image_width, image_height)]");
  }
  if (!(c.min_foreshortening > 0.0 && c.min_foreshortening <= 1.0)) {
    return Status::inputError("camera min_foreshortening must be in (0, 1]");
  }
  return Status::ok();
}

SensingLimits deriveSensingLimits(const CameraParams& c) {
  SensingLimits s;
  s.range_max = c.fx * c.tag_size / c.min_tag_pixels;
  s.range_min = c.fx * c.tag_size / static_cast<double>(std::min(c.image_width, c.image_height));
  s.fov = 2.0 * std::atan(0.5 * static_cast<double>(c.image_width) / c.fx);
  s.max_viewing_angle = std::acos(c.min_foreshortening);
  s.tag_size = c.tag_size;
  return s;
}

SensingLimits limitsForTag(const BeliefParams& params, double tag_size) {
  SensingLimits s = params.sensing;
  if (tag_size > 0.0 && s.tag_size > 0.0) {
    if (!params.sensing_override.range_max) s.range_max *= tag_size / s.tag_size;
    s.tag_size = tag_size;
  }
  return s;
}

SensingLimits applyOverride(SensingLimits s, const SensingOverride& o) {
  if (o.range_min) s.range_min = *o.range_min;
  if (o.range_max) s.range_max = *o.range_max;
  if (o.fov) s.fov = *o.fov;
  if (o.max_viewing_angle) s.max_viewing_angle = *o.max_viewing_angle;
  return s;
}

namespace {

/// Reads an mptp_calibrate file into p's motion, observation and sensing.
/// The optional `range_bias_by_viewing: {step, values}` of `observation`.
ConfigTable viewingTable(ObservationNoise* o) {
  ConfigTable t;
  t.number("step", &o->range_bias_viewing_step, Range::above(0.0)).required()
      .custom("values", [o](ConfigReader& r, const YAML::Node& n, const std::string& key) {
        if (auto v = r.numbers(n, key, 0)) o->range_bias_by_viewing = *v;
      }).required();
  return t;
}

/// The optional `shared` section of `observation`: range_fast, range_slow,
/// bearing_fast, bearing_slow, each {fraction, length}.
ConfigTable sharedTable(ObservationNoise* o) {
  const Range fraction = Range::atLeast(0.0).below(1.0).as("in [0, 1)");
  const Range length = Range::above(0.0);
  auto component = [&](SharedError* c) {
    ConfigTable t;
    t.number("fraction", &c->fraction, fraction).required().number("length", &c->length, length).required();
    return t;
  };
  ConfigTable t;
  t.section("range_fast", component(&o->range_shared[0]))
      .section("range_slow", component(&o->range_shared[1]))
      .section("bearing_fast", component(&o->bearing_shared[0]))
      .section("bearing_slow", component(&o->bearing_shared[1]));
  return t;
}

/// The `observation` map, the same in belief.yaml and in a calibration file.
ConfigTable observationTable(ObservationNoise* o) {
  const Range non_negative = Range::atLeast(0.0);
  const Range positive = Range::above(0.0);
  ConfigTable t;
  t.number("sigma_r0", &o->sigma_r0, positive).required()
      .number("k_r", &o->k_r, non_negative).required()
      .number("k_r2", &o->k_r2, non_negative)
      .number("sigma_phi", &o->sigma_phi, positive).required()
      .number("range_bias0", &o->range_bias0)
      .number("range_bias_slope", &o->range_bias_slope)
      .number("range_bias_quadratic", &o->range_bias_quadratic)
      .number("range_bias_cubic", &o->range_bias_cubic)
      .number("bearing_bias", &o->bearing_bias)
      .section("shared", sharedTable(o))
      .section("range_bias_by_viewing", viewingTable(o));
  return t;
}

/// The shared fractions of one quantity must leave a per-frame part.
bool checkShared(ConfigReader& r, const YAML::Node& observation, const ObservationNoise& o) {
  for (int dim = 0; dim < 2; ++dim) {
    if (o.sharedFraction(dim) < 1.0) continue;
    r.fail(observation["shared"], "", std::string("the ") + (dim == 0 ? "range" : "bearing") +
                                          " fractions sum to " + std::to_string(o.sharedFraction(dim)) +
                                          ": they must sum below 1 (the rest is each frame's own noise)");
    return false;
  }
  return true;
}

Status readCalibration(const std::string& path, BeliefParams* p) {
  auto text = readTextFile(path, "calibration file");
  if (!text) return text.status();
  auto root = parseYamlText(*text, path);
  if (!root) return root.status();
  ConfigReader r(path);
  const Range non_negative = Range::atLeast(0.0);
  const Range positive = Range::above(0.0);
  // The calibration's observation model replaces the hand-set one whole
  // (optional keys it leaves out are 0, not the hand-set values).
  p->observation = ObservationNoise{};
  ConfigTable provenance;
  provenance.text("command", &p->calibration_command).required()
      .accept("tool").accept("input").accept("date").accept("duration").accept("runs").accept("segments").accept("frames")
      .accept("candidates").accept("detections").accept("unmatched_detections")
      .accept("detections_outside_candidates");
  ConfigTable motion;
  motion.number("alpha1", &p->motion.alpha1, non_negative).required()
      .number("alpha2", &p->motion.alpha2, non_negative).required()
      .number("alpha3", &p->motion.alpha3, non_negative).required()
      .number("alpha4", &p->motion.alpha4, non_negative).required()
      .number("heading_bias_stddev", &p->motion.heading_bias_stddev, non_negative);
  ConfigTable observation = observationTable(&p->observation);
  SensingLimits& l = p->sensing;
  ConfigTable sensing;
  sensing.number("tag_size", &l.tag_size, positive).required()
      .number("range_min", &l.range_min, non_negative).required()
      .number("range_max", &l.range_max, positive).required()
      .number("fov", &l.fov, positive.below(kPi).as("in (0, pi) rad")).required()
      .number("max_viewing_angle", &l.max_viewing_angle, non_negative.below(0.5 * kPi).as("in [0, pi/2) rad"))
      .required();
  ConfigTable table;
  table.section("provenance", std::move(provenance)).required()
      .section("motion", std::move(motion)).required()
      .section("observation", std::move(observation)).required()
      .section("sensing", std::move(sensing)).required()
      .accept("motion_fit").accept("observation_fit");
  table.read(r, *root);
  if (!r.ok()) return r.status();
  if (!checkShared(r, (*root)["observation"], p->observation)) return r.status();
  if (!(l.range_min < l.range_max)) {
    r.fail((*root)["sensing"], "", "range_min must be below range_max");
    return r.status();
  }
  return Status::ok();
}

Result<BeliefParams> parseRoot(const YAML::Node& root, const std::string& source, bool apply_calibration) {
  ConfigReader r(source);
  if (!root.IsDefined() || !root.IsMap()) {
    r.fail(root, "", "expected a map with keys motion, observation, camera, found " + ConfigReader::describe(root));
    return r.status();
  }
  BeliefParams p;
  const Range non_negative = Range::atLeast(0.0);
  const Range positive = Range::above(0.0);
  ConfigTable motion;
  motion.number("alpha1", &p.motion.alpha1, non_negative).required()
      .number("alpha2", &p.motion.alpha2, non_negative).required()
      .number("alpha3", &p.motion.alpha3, non_negative).required()
      .number("alpha4", &p.motion.alpha4, non_negative).required()
      .number("heading_bias_stddev", &p.motion.heading_bias_stddev, non_negative)
      .number("nominal_linear_speed", &p.motion.nominal_linear_speed, positive)
      .number("nominal_angular_speed", &p.motion.nominal_angular_speed, positive);
  ConfigTable observation = observationTable(&p.observation);
  ConfigTable camera;
  camera.integer("image_width", &p.camera.image_width, 1).required()
      .integer("image_height", &p.camera.image_height, 1).required()
      .number("fx", &p.camera.fx, positive).required()
      .number("tag_size", &p.camera.tag_size, positive).required()
      .number("min_tag_pixels", &p.camera.min_tag_pixels, positive).required()
      .number("min_foreshortening", &p.camera.min_foreshortening, positive.atMost(1.0)).required();
  ConfigTable sensing_override;
  sensing_override.number("range_min", &p.sensing_override.range_min, non_negative)
      .number("range_max", &p.sensing_override.range_max, positive)
      .number("fov", &p.sensing_override.fov, positive.below(kPi).as("in (0, pi) rad"))
      .number("max_viewing_angle", &p.sensing_override.max_viewing_angle,
              non_negative.below(0.5 * kPi).as("in [0, pi/2) rad"));
  ConfigTable table;
  table.section("motion", std::move(motion)).required()
      .section("observation", std::move(observation)).required()
      .section("camera", std::move(camera)).required()
      .section("sensing_override", std::move(sensing_override))
      .text("calibration", &p.calibration);
  table.read(r, root);
  if (!r.ok()) return r.status();
  if (!checkShared(r, root["observation"], p.observation)) return r.status();

  const Status camera_status = validateCamera(p.camera);
  if (!camera_status.isOk()) {
    r.fail(root["camera"], "", camera_status.message());
    return r.status();
  }
  p.sensing = deriveSensingLimits(p.camera);
  if (!p.calibration.empty()) {
    std::filesystem::path path(p.calibration);
    if (path.is_relative()) path = std::filesystem::path(source).parent_path() / path;
    p.calibration = path.lexically_normal().string();
    const Status s = apply_calibration ? readCalibration(p.calibration, &p) : Status::ok();
    if (!s) {
      r.fail(root["calibration"], "", s.message());
      return r.status();
    }
  }
  p.sensing = applyOverride(p.sensing, p.sensing_override);
  if (!(p.sensing.range_min < p.sensing.range_max)) {
    const YAML::Node ovr = root["sensing_override"];
    r.fail(ConfigReader::absent(ovr) ? root : ovr, "",
           "effective sensing range_min (" + std::to_string(p.sensing.range_min) +
               " m) must be below range_max (" + std::to_string(p.sensing.range_max) + " m)");
    return r.status();
  }
  return p;
}

}  // namespace

Result<BeliefParams> parseBeliefParams(const std::string& yaml_text, const std::string& source,
                                       bool apply_calibration) {
  auto root = parseYamlText(yaml_text, source);
  if (!root) return root.status();
  return parseRoot(*root, source, apply_calibration);
}

Result<BeliefParams> loadBeliefParams(const std::string& path, bool apply_calibration) {
  auto text = readTextFile(path, "belief parameter file");
  if (!text) return text.status();
  return parseBeliefParams(*text, path, apply_calibration);
}

}  // namespace belief
}  // namespace mptp
