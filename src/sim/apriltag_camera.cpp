#include "mptp/sim/apriltag_camera.h"

#include <cmath>
#include <map>
#include <utility>

#include "mptp/common/angles.h"
#include "mptp/common/config_reader.h"

namespace mptp {
namespace sim {

Status validateCameraConfig(const AprilTagCameraConfig& c) {
  const Intrinsics& k = c.intrinsics;
  if (k.width < 16 || k.height < 16 || k.width > 8192 || k.height > 8192) {
    return Status::inputError("intrinsics.width and intrinsics.height must be in [16, 8192] px");
  }
  if (!(k.fx > 0.0) || !(k.fy > 0.0) || !std::isfinite(k.fx) || !std::isfinite(k.fy)) {
    return Status::inputError("intrinsics.fx and intrinsics.fy must be > 0");
  }
  if (!(k.cx >= -0.5 && k.cx <= k.width - 0.5) || !(k.cy >= -0.5 && k.cy <= k.height - 0.5)) {
    return Status::inputError("intrinsics.cx, cy must lie inside the image");
  }
  Status s = validateRenderOptions(c.render);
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
    return Status::inputError("drawing.max_range must be > 0");
  }
  if (!(c.tag_clearance >= 0.0) || !std::isfinite(c.tag_clearance)) {
    return Status::inputError("drawing.tag_clearance must be >= 0");
  }
  return Status::ok();
}

Result<AprilTagCameraConfig> parseCameraConfig(const std::string& yaml_text,
                                               const std::string& source) {
  auto root = parseYamlText(yaml_text, source);
  if (!root) return root.status();
  AprilTagCameraConfig c;
  ConfigTable intrinsics;
  intrinsics.integer("width", &c.intrinsics.width)
      .integer("height", &c.intrinsics.height)
      .number("fx", &c.intrinsics.fx)
      .number("fy", &c.intrinsics.fy)
      .number("cx", &c.intrinsics.cx)
      .number("cy", &c.intrinsics.cy);
  ConfigTable mount;
  mount.number("x", &c.mount.x)
      .number("y", &c.mount.y)
      .number("z", &c.mount.z)
      .number("yaw", &c.mount.yaw)
      .number("pitch", &c.mount.pitch);
  ConfigTable render;
  render.integer("supersampling", &c.render.supersampling)
      .number("background_level", &c.render.background_level)
      .number("white_level", &c.render.white_level)
      .number("black_level", &c.render.black_level)
      .number("noise_sigma", &c.render.noise_sigma)
      .number("blur_sigma", &c.render.blur_sigma)
      .integer("margin_cells", &c.render.margin_cells)
      .number("exposure_time", &c.render.exposure_time)
      .number("exposure_jitter", &c.render.exposure_jitter);
  ConfigTable detector;
  detector.number("quad_decimate", &c.detector.quad_decimate)
      .number("quad_sigma", &c.detector.quad_sigma)
      .integer("nthreads", &c.detector.nthreads)
      .boolean("refine_edges", &c.detector.refine_edges)
      .number("decode_sharpening", &c.detector.decode_sharpening)
      .integer("max_hamming", &c.detector.max_hamming)
      .number("min_decision_margin", &c.detector.min_decision_margin);
  ConfigTable drawing;
  drawing.number("max_range", &c.max_range).number("tag_clearance", &c.tag_clearance);
  ConfigTable table;
  table.section("intrinsics", std::move(intrinsics))
      .section("mount", std::move(mount))
      .section("render", std::move(render))
      .section("detector", std::move(detector))
      .section("drawing", std::move(drawing));
  ConfigReader r(source);
  table.read(r, *root);
  if (!r.ok()) return r.status();
  const Status s = validateCameraConfig(c);
  if (!s) return Status::inputError(source + ": " + s.message());
  return c;
}

Result<AprilTagCameraConfig> loadCameraConfig(const std::string& camera_yaml_path) {
  auto text = readTextFile(camera_yaml_path, "camera config file");
  if (!text) return text.status();
  return parseCameraConfig(*text, camera_yaml_path);
}

Eigen::Vector3d tagGeometry(const Eigen::Vector3d& robot, const world::Landmark& lm) {
  const Eigen::Vector2d d(lm.x - robot(0), lm.y - robot(1));
  const double bearing = mptp::wrapAngle(std::atan2(d.y(), d.x()) - robot(2));
  const double viewing = std::abs(mptp::wrapAngle(std::atan2(-d.y(), -d.x()) - lm.yaw));
  return Eigen::Vector3d(d.norm(), bearing, viewing);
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
      pinhole_(config.intrinsics, config.mount),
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
    const Eigen::Vector3d g = tagGeometry(truth, lm);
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
    t.range = g(0);
    t.bearing = g(1);
    t.viewing_angle = g(2);
    out.push_back(std::move(t));
  }
  return out;
}

Result<CaptureResult> AprilTagCamera::captureDetailed(const Eigen::Vector3d& truth,
                                                      const world::World& world,
                                                      mptp::Random& rng, double yaw_rate) {
  return captureWith(truth, world.landmarks(), occlusionFor(&world), rng, yaw_rate);
}

Result<CaptureResult> AprilTagCamera::captureDetailed(
    const Eigen::Vector3d& truth, const std::vector<world::Landmark>& landmarks,
    mptp::Random& rng, double yaw_rate) {
  return captureWith(truth, landmarks, occlusionFor(nullptr), rng, yaw_rate);
}

Result<CaptureResult> AprilTagCamera::captureWith(const Eigen::Vector3d& truth,
                                                  const std::vector<world::Landmark>& landmarks,
                                                  const Occlusion& clear_of,
                                                  mptp::Random& rng, double yaw_rate) {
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
  result.image = renderer_.render(pinhole_, map_from_optical, drawn, rng, yaw_rate);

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
                                               cv::Mat* image_out, double yaw_rate) {
  Result<CaptureResult> r = captureDetailed(truth, world, rng, yaw_rate);
  if (!r) {
    if (image_out != nullptr) *image_out = cv::Mat();
    return {};
  }
  if (image_out != nullptr) *image_out = r->image;
  return std::move(r->detections);
}

}  // namespace sim
}  // namespace mptp
