#include "mptp/sim/apriltag_camera.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "mptp/belief/observation_model.h"
#include "mptp/common/angles.h"

namespace mptp {
namespace sim {

namespace {

std::string where(const std::string& source, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.line < 0) return source;
  return source + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

/// Setters of one YAML section, by key; each returns false on a bad value.
using Setter = std::function<bool(const YAML::Node&)>;

template <typename T>
Setter set(T* field) {
  return [field](const YAML::Node& n) {
    try {
      *field = n.as<T>();
      return true;
    } catch (const YAML::Exception&) {
      return false;
    }
  };
}

Status readSection(const YAML::Node& root, const std::string& section,
                   const std::map<std::string, Setter>& setters, const std::string& source) {
  const YAML::Node node = root[section];
  if (!node || node.IsNull()) return Status::ok();
  if (!node.IsMap()) return Status::inputError(where(source, node) + ": '" + section + "' must be a map");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    auto it = setters.find(key);
    if (it == setters.end()) {
      return Status::inputError(where(source, kv.first) + ": unknown key '" + section + "." + key +
                                "'");
    }
    if (!kv.second.IsScalar() || !it->second(kv.second)) {
      return Status::inputError(where(source, kv.second) + ": '" + section + "." + key +
                                "' has the wrong type");
    }
  }
  return Status::ok();
}

}  // namespace

Status validateCameraConfig(const AprilTagCameraConfig& c) {
  Status s = belief::validateCamera(c.camera);
  if (!s) return s;
  s = validateRenderOptions(c.render);
  if (!s) return s;
  s = validateDetectorOptions(c.detector);
  if (!s) return s;
  const CameraMount& m = c.mount;
  if (!std::isfinite(m.x) || !std::isfinite(m.y) || !std::isfinite(m.z) ||
      !std::isfinite(m.yaw) || !std::isfinite(m.pitch)) {
    return Status::inputError("mount values must be finite");
  }
  if (!(std::abs(m.pitch) < 0.5 * mptp::kPi)) {
    return Status::inputError("mount.pitch must be in (-pi/2, pi/2)");
  }
  if (!(c.max_range > 0.0) || !std::isfinite(c.max_range)) {
    return Status::inputError("gating.max_range must be > 0");
  }
  if (!(c.tag_clearance >= 0.0) || !std::isfinite(c.tag_clearance)) {
    return Status::inputError("gating.tag_clearance must be >= 0");
  }
  return Status::ok();
}

Result<AprilTagCameraConfig> parseCameraConfig(const std::string& yaml_text,
                                               const std::string& source,
                                               const belief::CameraParams& camera) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return Status::inputError(source + ":" + std::to_string(e.mark.line + 1) + ":" +
                              std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  AprilTagCameraConfig c;
  c.camera = camera;
  if (root.IsNull()) return c;
  if (!root.IsMap()) return Status::inputError(source + ": top level must be a map");
  const std::map<std::string, bool> sections = {
      {"mount", true}, {"render", true}, {"detector", true}, {"gating", true}};
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (!sections.count(key)) {
      return Status::inputError(where(source, kv.first) + ": unknown section '" + key + "'");
    }
  }
  Status s = readSection(root, "mount",
                         {{"x", set(&c.mount.x)},
                          {"y", set(&c.mount.y)},
                          {"z", set(&c.mount.z)},
                          {"yaw", set(&c.mount.yaw)},
                          {"pitch", set(&c.mount.pitch)}},
                         source);
  if (!s) return s;
  s = readSection(root, "render",
                  {{"supersampling", set(&c.render.supersampling)},
                   {"background_level", set(&c.render.background_level)},
                   {"white_level", set(&c.render.white_level)},
                   {"black_level", set(&c.render.black_level)},
                   {"noise_sigma", set(&c.render.noise_sigma)},
                   {"blur_sigma", set(&c.render.blur_sigma)},
                   {"margin_cells", set(&c.render.margin_cells)}},
                  source);
  if (!s) return s;
  s = readSection(root, "detector",
                  {{"quad_decimate", set(&c.detector.quad_decimate)},
                   {"quad_sigma", set(&c.detector.quad_sigma)},
                   {"nthreads", set(&c.detector.nthreads)},
                   {"refine_edges", set(&c.detector.refine_edges)},
                   {"decode_sharpening", set(&c.detector.decode_sharpening)},
                   {"max_hamming", set(&c.detector.max_hamming)},
                   {"min_decision_margin", set(&c.detector.min_decision_margin)}},
                  source);
  if (!s) return s;
  s = readSection(root, "gating",
                  {{"gate_with_sensing_limits", set(&c.gate_with_sensing_limits)},
                   {"max_range", set(&c.max_range)},
                   {"tag_clearance", set(&c.tag_clearance)}},
                  source);
  if (!s) return s;
  s = validateCameraConfig(c);
  if (!s) return Status::inputError(source + ": " + s.message());
  return c;
}

Result<AprilTagCameraConfig> loadCameraConfig(const std::string& camera_yaml_path,
                                              const std::string& belief_yaml_path) {
  Result<belief::BeliefParams> belief = belief::loadBeliefParams(belief_yaml_path);
  if (!belief) return belief.status();
  std::ifstream in(camera_yaml_path);
  if (!in) return Status::notFound("cannot open camera config '" + camera_yaml_path + "'");
  std::stringstream text;
  text << in.rdbuf();
  return parseCameraConfig(text.str(), camera_yaml_path, belief->camera);
}

Result<AprilTagCamera> AprilTagCamera::create(const AprilTagCameraConfig& config) {
  Status s = validateCameraConfig(config);
  if (!s) return s;
  Result<TagRenderer> renderer = TagRenderer::create(config.render);
  if (!renderer) return renderer.status();
  Result<TagDetector> detector = TagDetector::create(config.detector);
  if (!detector) return detector.status();
  return AprilTagCamera(config, std::move(renderer).value(), std::move(detector).value());
}

AprilTagCamera::AprilTagCamera(const AprilTagCameraConfig& config, TagRenderer renderer,
                               TagDetector detector)
    : config_(config),
      pinhole_(Intrinsics::fromCamera(config.camera), config.mount),
      renderer_(std::move(renderer)),
      detector_(std::move(detector)) {}

Status AprilTagCamera::configure(const AprilTagCameraConfig& config) {
  Result<AprilTagCamera> fresh = create(config);
  if (!fresh) return fresh.status();
  config_ = fresh->config_;
  pinhole_ = fresh->pinhole_;
  renderer_ = std::move(fresh->renderer_);
  detector_ = std::move(fresh->detector_);
  return Status::ok();
}

belief::SensingLimits AprilTagCamera::limitsFor(double tag_size) const {
  belief::CameraParams c = config_.camera;
  c.tag_size = tag_size;
  return belief::deriveSensingLimits(c);
}

AprilTagCamera::Occlusion AprilTagCamera::occlusionFor(const world::World* world) const {
  if (line_of_sight_) {
    LineOfSightTest test = line_of_sight_;
    return [test](const Eigen::Vector3d& from, const Eigen::Vector3d& to, const world::Landmark&) {
      return test(from, to);
    };
  }
  if (world == nullptr) {
    return [](const Eigen::Vector3d&, const Eigen::Vector3d&, const world::Landmark&) {
      return true;
    };
  }
  const world::DoorState doors = doors_;
  const double clearance = config_.tag_clearance;
  return [world, doors, clearance](const Eigen::Vector3d& from, const Eigen::Vector3d&,
                                   const world::Landmark& lm) {
    return world->hasLineOfSight(from.head<2>(), lm, doors, clearance);
  };
}

std::vector<RenderedTag> AprilTagCamera::visibleTags(const Eigen::Vector3d& truth,
                                                     const world::World& world) const {
  return visible(truth, world.landmarks(), occlusionFor(&world));
}

std::vector<RenderedTag> AprilTagCamera::visibleTags(
    const Eigen::Vector3d& truth, const std::vector<world::Landmark>& landmarks) const {
  return visible(truth, landmarks, occlusionFor(nullptr));
}

std::vector<RenderedTag> AprilTagCamera::visible(const Eigen::Vector3d& truth,
                                                 const std::vector<world::Landmark>& landmarks,
                                                 const Occlusion& clear_of) const {
  const Eigen::Isometry3d map_from_optical = pinhole_.mapFromOptical(truth);
  const Eigen::Vector3d eye = map_from_optical.translation();
  std::vector<RenderedTag> out;
  for (const world::Landmark& lm : landmarks) {
    if (!renderer_.hasTagId(lm.tag_id) || !(lm.tag_size > 0.0)) continue;
    const Eigen::Vector3d centre(lm.x, lm.y, lm.z);
    if (!((centre - eye).norm() <= config_.max_range)) continue;
    const Eigen::Vector2d tag_xy(lm.x, lm.y);
    const Eigen::Vector2d z = belief::ObservationModel::observe(truth, tag_xy);
    const double psi = belief::viewingAngle(truth.head<2>(), tag_xy, lm.yaw);
    if (config_.gate_with_sensing_limits && !limitsFor(lm.tag_size).canDetect(z(0), z(1), psi)) {
      continue;
    }
    std::optional<TagProjection> proj = renderer_.project(pinhole_, map_from_optical, lm);
    if (!proj) continue;
    // At least part of the black square inside the image.
    double xmin = 1e18, xmax = -1e18, ymin = 1e18, ymax = -1e18;
    for (const auto& p : proj->corners) {
      xmin = std::min(xmin, p.x());
      xmax = std::max(xmax, p.x());
      ymin = std::min(ymin, p.y());
      ymax = std::max(ymax, p.y());
    }
    const Intrinsics& k = pinhole_.intrinsics();
    if (xmax < -0.5 || ymax < -0.5 || xmin > k.width - 0.5 || ymin > k.height - 0.5) continue;
    if (!clear_of(eye, centre, lm)) continue;
    RenderedTag t;
    t.tag_id = lm.tag_id;
    t.landmark = lm.id;
    t.projection = *proj;
    t.range = z(0);
    t.bearing = z(1);
    t.viewing_angle = psi;
    out.push_back(std::move(t));
  }
  return out;
}

Result<CaptureResult> AprilTagCamera::captureDetailed(const Eigen::Vector3d& truth,
                                                      const world::World& world,
                                                      mptp::Random& rng) {
  return captureWith(truth, world.landmarks(), occlusionFor(&world), rng);
}

Result<CaptureResult> AprilTagCamera::captureDetailed(
    const Eigen::Vector3d& truth, const std::vector<world::Landmark>& landmarks,
    mptp::Random& rng) {
  return captureWith(truth, landmarks, occlusionFor(nullptr), rng);
}

Result<CaptureResult> AprilTagCamera::captureWith(const Eigen::Vector3d& truth,
                                                  const std::vector<world::Landmark>& landmarks,
                                                  const Occlusion& clear_of,
                                                  mptp::Random& rng) {
  CaptureResult result;
  result.rendered = visible(truth, landmarks, clear_of);
  std::vector<const world::Landmark*> drawn;
  for (const world::Landmark& lm : landmarks) {
    for (const RenderedTag& t : result.rendered) {
      if (t.landmark == lm.id && t.tag_id == lm.tag_id) {
        drawn.push_back(&lm);
        break;
      }
    }
  }
  const Eigen::Isometry3d map_from_optical = pinhole_.mapFromOptical(truth);
  result.image = renderer_.render(pinhole_, map_from_optical, drawn, rng);

  // tag id -> landmark (the first one carrying it).
  std::map<int, const world::Landmark*> by_tag;
  for (const world::Landmark& lm : landmarks) by_tag.emplace(lm.tag_id, &lm);
  Result<std::vector<TagDetection>> raw =
      detector_.detect(result.image, pinhole_.intrinsics(), [&by_tag](int id) {
        auto it = by_tag.find(id);
        return it == by_tag.end() ? 0.0 : it->second->tag_size;
      });
  if (!raw) return raw.status();
  const Eigen::Isometry3d& base_from_optical = pinhole_.baseFromOptical();
  for (const TagDetection& t : *raw) {
    Detection d;
    d.tag_id = t.tag_id;
    d.landmark = by_tag.at(t.tag_id)->id;
    d.decision_margin = t.decision_margin;
    d.hamming = t.hamming;
    d.center = t.center;
    d.corners = t.corners;
    d.rotation = t.rotation;
    d.translation = t.translation;
    d.pose_error = t.pose_error;
    d.position_base = base_from_optical * t.translation;
    d.range = d.position_base.head<2>().norm();
    d.bearing = mptp::wrapAngle(std::atan2(d.position_base.y(), d.position_base.x()));
    result.detections.push_back(std::move(d));
  }
  return result;
}

std::vector<Detection> AprilTagCamera::capture(const Eigen::Vector3d& truth,
                                               const world::World& world, mptp::Random& rng,
                                               cv::Mat* image_out) {
  Result<CaptureResult> r = captureDetailed(truth, world, rng);
  if (!r) {
    if (image_out != nullptr) *image_out = cv::Mat();
    return {};
  }
  if (image_out != nullptr) *image_out = r->image;
  return std::move(r->detections);
}

}  // namespace sim
}  // namespace mptp
