#include "mptp/belief/params.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <sstream>
#include <utility>

#include "mptp/common/angles.h"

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

SensingLimits applyOverride(SensingLimits s, const SensingOverride& o) {
  if (o.range_min) s.range_min = *o.range_min;
  if (o.range_max) s.range_max = *o.range_max;
  if (o.fov) s.fov = *o.fov;
  if (o.max_viewing_angle) s.max_viewing_angle = *o.max_viewing_angle;
  return s;
}

namespace {

/// Reads typed values from a YAML tree and keeps the first error, which names
/// the source, the dotted key and the line:column of the offending node.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  const Status& status() const { return status_; }
  bool ok() const { return status_.isOk(); }

  void fail(const YAML::Mark& mark, const std::string& message) {
    if (!ok()) return;
    std::ostringstream out;
    out << source_;
    if (mark.line >= 0) out << ":" << mark.line + 1 << ":" << mark.column + 1;
    out << ": " << message;
    status_ = Status::inputError(out.str());
  }

  /// A map-valued child `name` of `root`; an undefined node if absent and optional.
  YAML::Node section(const YAML::Node& root, const std::string& name, bool required) {
    if (!ok()) return YAML::Node();
    const YAML::Node node = root[name];
    if (!node.IsDefined() || node.IsNull()) {
      if (required) fail(root.Mark(), "key '" + name + "' is missing");
      return YAML::Node(YAML::NodeType::Undefined);
    }
    if (!node.IsMap()) fail(node.Mark(), "key '" + name + "' must be a map");
    return node;
  }

  void checkKeys(const YAML::Node& map, const std::string& prefix,
                 std::initializer_list<const char*> allowed) {
    if (!ok() || !map.IsDefined() || !map.IsMap()) return;
    for (const auto& entry : map) {
      const std::string key = entry.first.Scalar();
      const bool known =
          std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; });
      if (!known) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        fail(entry.first.Mark(),
             "unknown key '" + join(prefix, key) + "' (expected one of: " + list + ")");
        return;
      }
    }
  }

  /// Reads a finite number at section[key]; `valid` checks its range and `what`
  /// says in words what is expected ("a number >= 0").
  std::optional<double> number(const YAML::Node& section, const std::string& prefix,
                               const std::string& key, bool required,
                               const std::function<bool(double)>& valid, const char* what) {
    if (!ok() || !section.IsDefined()) return std::nullopt;
    const YAML::Node node = section[key];
    const std::string name = join(prefix, key);
    if (!node.IsDefined() || node.IsNull()) {
      if (required) fail(section.Mark(), "key '" + name + "' is missing");
      return std::nullopt;
    }
    double value = 0.0;
    bool parsed = node.IsScalar();
    if (parsed) {
      try {
        value = node.as<double>();
      } catch (const YAML::Exception&) {
        parsed = false;
      }
    }
    if (!parsed || !std::isfinite(value)) {
      fail(node.Mark(), "key '" + name + "': expected " + what + ", got '" + text(node) + "'");
      return std::nullopt;
    }
    if (!valid(value)) {
      fail(node.Mark(), "key '" + name + "': expected " + what + ", got " + text(node));
      return std::nullopt;
    }
    return value;
  }

  std::optional<int> integer(const YAML::Node& section, const std::string& prefix,
                             const std::string& key) {
    if (!ok() || !section.IsDefined()) return std::nullopt;
    const YAML::Node node = section[key];
    const std::string name = join(prefix, key);
    if (!node.IsDefined() || node.IsNull()) {
      fail(section.Mark(), "key '" + name + "' is missing");
      return std::nullopt;
    }
    int value = 0;
    bool parsed = node.IsScalar();
    if (parsed) {
      try {
        value = node.as<int>();
      } catch (const YAML::Exception&) {
        parsed = false;
      }
    }
    if (!parsed || value <= 0) {
      fail(node.Mark(),
           "key '" + name + "': expected a positive integer, got '" + text(node) + "'");
      return std::nullopt;
    }
    return value;
  }

 private:
  static std::string join(const std::string& prefix, const std::string& key) {
    return prefix.empty() ? key : prefix + "." + key;
  }
  static std::string text(const YAML::Node& node) {
    if (node.IsScalar()) return node.Scalar();
    if (node.IsMap()) return "<map>";
    if (node.IsSequence()) return "<sequence>";
    return "<null>";
  }

  std::string source_;
  Status status_;
};

bool nonNegative(double v) { return v >= 0.0; }
bool positive(double v) { return v > 0.0; }

Result<BeliefParams> parseRoot(const YAML::Node& root, const std::string& source) {
  Reader r(source);
  if (!root.IsMap()) {
    r.fail(root.Mark(), "expected a map with keys motion, observation, camera");
    return r.status();
  }
  r.checkKeys(root, "", {"motion", "observation", "camera", "sensing_override"});

  BeliefParams p;
  const YAML::Node motion = r.section(root, "motion", true);
  r.checkKeys(motion, "motion", {"alpha1", "alpha2", "alpha3", "alpha4"});
  const char* nn = "a number >= 0";
  if (auto v = r.number(motion, "motion", "alpha1", true, nonNegative, nn)) p.motion.alpha1 = *v;
  if (auto v = r.number(motion, "motion", "alpha2", true, nonNegative, nn)) p.motion.alpha2 = *v;
  if (auto v = r.number(motion, "motion", "alpha3", true, nonNegative, nn)) p.motion.alpha3 = *v;
  if (auto v = r.number(motion, "motion", "alpha4", true, nonNegative, nn)) p.motion.alpha4 = *v;

  const YAML::Node obs = r.section(root, "observation", true);
  r.checkKeys(obs, "observation", {"sigma_r0", "k_r", "sigma_phi"});
  const char* pos = "a number > 0";
  if (auto v = r.number(obs, "observation", "sigma_r0", true, positive, pos)) {
    p.observation.sigma_r0 = *v;
  }
  if (auto v = r.number(obs, "observation", "k_r", true, nonNegative, nn)) p.observation.k_r = *v;
  if (auto v = r.number(obs, "observation", "sigma_phi", true, positive, pos)) {
    p.observation.sigma_phi = *v;
  }

  const YAML::Node cam = r.section(root, "camera", true);
  r.checkKeys(
      cam, "camera",
      {"image_width", "image_height", "fx", "tag_size", "min_tag_pixels", "min_foreshortening"});
  if (auto v = r.integer(cam, "camera", "image_width")) p.camera.image_width = *v;
  if (auto v = r.integer(cam, "camera", "image_height")) p.camera.image_height = *v;
  if (auto v = r.number(cam, "camera", "fx", true, positive, pos)) p.camera.fx = *v;
  if (auto v = r.number(cam, "camera", "tag_size", true, positive, pos)) p.camera.tag_size = *v;
  if (auto v = r.number(cam, "camera", "min_tag_pixels", true, positive, pos)) {
    p.camera.min_tag_pixels = *v;
  }
  if (auto v = r.number(
          cam, "camera", "min_foreshortening", true, [](double x) { return x > 0.0 && x <= 1.0; },
          "a number in (0, 1]")) {
    p.camera.min_foreshortening = *v;
  }
  if (r.ok()) {
    const Status camera_status = validateCamera(p.camera);
    if (!camera_status.isOk()) r.fail(cam.Mark(), camera_status.message());
  }

  const YAML::Node ovr = r.section(root, "sensing_override", false);
  const std::string o = "sensing_override";
  r.checkKeys(ovr, o, {"range_min", "range_max", "fov", "max_viewing_angle"});
  p.sensing_override.range_min = r.number(ovr, o, "range_min", false, nonNegative, nn);
  p.sensing_override.range_max = r.number(ovr, o, "range_max", false, positive, pos);
  p.sensing_override.fov = r.number(
      ovr, o, "fov", false, [](double x) { return x > 0.0 && x < kPi; }, "an angle in (0, pi) rad");
  p.sensing_override.max_viewing_angle = r.number(
      ovr, o, "max_viewing_angle", false, [](double x) { return x >= 0.0 && x < 0.5 * kPi; },
      "an angle in [0, pi/2) rad");

  if (!r.ok()) return r.status();
  p.sensing = applyOverride(deriveSensingLimits(p.camera), p.sensing_override);
  if (!(p.sensing.range_min < p.sensing.range_max)) {
    r.fail(ovr.IsDefined() ? ovr.Mark() : root.Mark(),
           "effective sensing range_min (" + std::to_string(p.sensing.range_min) +
               " m) must be below range_max (" + std::to_string(p.sensing.range_max) + " m)");
    return r.status();
  }
  return p;
}

}  // namespace

Result<BeliefParams> parseBeliefParams(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    std::ostringstream out;
    out << source;
    if (e.mark.line >= 0) out << ":" << e.mark.line + 1 << ":" << e.mark.column + 1;
    out << ": YAML syntax error: " << e.msg;
    return Status::inputError(out.str());
  }
  return parseRoot(root, source);
}

Result<BeliefParams> loadBeliefParams(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Status::notFound(path + ": cannot open belief parameter file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseBeliefParams(text.str(), path);
}

}  // namespace belief
}  // namespace mptp
