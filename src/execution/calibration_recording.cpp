#include "mptp/execution/calibration_recording.h"

#include <algorithm>
#include <cmath>

#include "mptp/common/angles.h"

namespace mptp {
namespace execution {

namespace {

Status checkTrack(const std::vector<StampedPose>& track, const char* name) {
  for (size_t i = 0; i < track.size(); ++i) {
    if (!std::isfinite(track[i].time) || !track[i].pose.allFinite())
      return Status::inputError(std::string("calibration recording: ") + name + " sample " + std::to_string(i) +
                                " is not finite");
    if (i > 0 && !(track[i].time > track[i - 1].time))
      return Status::inputError(std::string("calibration recording: ") + name + " sample " + std::to_string(i) +
                                " (t = " + std::to_string(track[i].time) + " s) does not follow the one before");
  }
  return Status::ok();
}

}  // namespace

bool interpolatePose(const std::vector<StampedPose>& track, double time, Eigen::Vector3d* pose) {
  if (track.empty() || time < track.front().time || time > track.back().time) return false;
  auto it = std::lower_bound(track.begin(), track.end(), time,
                             [](const StampedPose& p, double t) { return p.time < t; });
  if (it == track.begin()) {
    *pose = it->pose;
    return true;
  }
  const StampedPose& b = *it;
  const StampedPose& a = *(it - 1);
  const double s = (time - a.time) / (b.time - a.time);
  pose->head<2>() = a.pose.head<2>() + s * (b.pose.head<2>() - a.pose.head<2>());
  (*pose)(2) = mptp::wrapAngle(a.pose(2) + s * mptp::wrapAngle(b.pose(2) - a.pose(2)));
  return true;
}

Result<std::vector<belief::OdometrySegment>> segmentsBetweenStandstills(const std::vector<StampedPose>& truth,
                                                                         const std::vector<StampedPose>& odometry,
                                                                         const StandstillOptions& o,
                                                                         int* dropped) {
  Status s = checkTrack(truth, "ground truth");
  if (!s) return s;
  s = checkTrack(odometry, "odometry");
  if (!s) return s;
  // Still intervals: runs of consecutive true poses within the tolerances
  // of the run's running mean, lasting min_duration; each is represented by
  // its last instant.
  std::vector<size_t> still_ends;  // indices into truth
  std::vector<size_t> jumps;       // steps i-1 -> i faster than plausible
  for (size_t i = 1; i < truth.size(); ++i) {
    const double dt = truth[i].time - truth[i - 1].time;
    const double v = (truth[i].pose.head<2>() - truth[i - 1].pose.head<2>()).norm() / dt;
    const double w = std::abs(mptp::wrapAngle(truth[i].pose(2) - truth[i - 1].pose(2))) / dt;
    if (v > o.max_plausible_speed || w > o.max_plausible_turn_rate) jumps.push_back(i);
  }
  size_t run_start = 0;
  Eigen::Vector2d mean_xy = truth.empty() ? Eigen::Vector2d::Zero() : Eigen::Vector2d(truth[0].pose.head<2>());
  double mean_heading = truth.empty() ? 0.0 : truth[0].pose(2);
  auto closeRun = [&](size_t last) {
    if (truth[last].time - truth[run_start].time >= o.min_duration) still_ends.push_back(last);
  };
  for (size_t i = 1; i < truth.size(); ++i) {
    const Eigen::Vector3d& p = truth[i].pose;
    const bool within = (p.head<2>() - mean_xy).norm() <= o.position_tolerance &&
                        std::abs(mptp::wrapAngle(p(2) - mean_heading)) <= o.heading_tolerance;
    if (within) {
      const double n = static_cast<double>(i - run_start + 1);
      mean_xy += (p.head<2>() - mean_xy) / n;
      mean_heading = mptp::wrapAngle(mean_heading + mptp::wrapAngle(p(2) - mean_heading) / n);
      continue;
    }
    closeRun(i - 1);
    run_start = i;
    mean_xy = p.head<2>();
    mean_heading = p(2);
  }
  if (!truth.empty()) closeRun(truth.size() - 1);
  std::vector<belief::OdometrySegment> out;
  int skipped = 0;
  for (size_t k = 1; k < still_ends.size(); ++k) {
    const size_t a = still_ends[k - 1], b = still_ends[k];
    const bool jump = std::any_of(jumps.begin(), jumps.end(), [&](size_t i) { return i > a && i <= b; });
    const double t0 = truth[a].time, t1 = truth[b].time;
    belief::OdometrySegment seg;
    seg.truth_start = truth[a].pose;
    seg.truth_end = truth[b].pose;
    const bool moved = (seg.truth_end.head<2>() - seg.truth_start.head<2>()).norm() > o.position_tolerance ||
                       std::abs(mptp::wrapAngle(seg.truth_end(2) - seg.truth_start(2))) > o.heading_tolerance;
    if (jump || !moved || !interpolatePose(odometry, t0, &seg.odom_start) || !interpolatePose(odometry, t1, &seg.odom_end)) {
      ++skipped;
      continue;
    }
    // A motion the base's odometry does not see at all (within the same
    // tolerances) was not driven: the body settling after it was placed,
    // or a push. W describes the error of a driven control, not of these.
    const bool driven = (seg.odom_end.head<2>() - seg.odom_start.head<2>()).norm() > o.position_tolerance ||
                        std::abs(mptp::wrapAngle(seg.odom_end(2) - seg.odom_start(2))) > o.heading_tolerance;
    if (!driven) {
      ++skipped;
      continue;
    }
    seg.duration = t1 - t0;
    out.push_back(seg);
  }
  if (dropped) *dropped = skipped;
  return out;
}

std::vector<belief::ObservationSample> observationSamples(const std::vector<CalibrationFrame>& frames,
                                                          const world::World& world, const CandidateOptions& o,
                                                          SampleCounts* counts) {
  SampleCounts n;
  std::vector<belief::ObservationSample> out;
  const std::vector<world::Landmark>& landmarks = world.landmarks();
  auto landmarkOf = [&](const FrameDetection& d) -> int {
    for (size_t i = 0; i < landmarks.size(); ++i)
      if (!d.landmark.empty() ? landmarks[i].id == d.landmark : landmarks[i].tag_id == d.tag_id)
        return static_cast<int>(i);
    return -1;
  };
  for (const CalibrationFrame& f : frames) {
    ++n.frames;
    std::vector<const FrameDetection*> seen(landmarks.size(), nullptr);
    for (const FrameDetection& d : f.detections) {
      const int i = landmarkOf(d);
      if (i < 0) {
        ++n.unmatched;
        continue;
      }
      seen[i] = &d;
    }
    for (size_t i = 0; i < landmarks.size(); ++i) {
      const world::Landmark& lm = landmarks[i];
      const Eigen::Vector2d d(lm.x - f.truth(0), lm.y - f.truth(1));
      belief::ObservationSample s;
      s.landmark = static_cast<int>(i);
      s.time = f.time;
      s.tag_size = lm.tag_size;
      s.range = d.norm();
      s.bearing = mptp::wrapAngle(std::atan2(d.y(), d.x()) - f.truth(2));
      s.viewing_angle = mptp::wrapAngle(std::atan2(-d.y(), -d.x()) - lm.yaw);
      const bool candidate = s.range > 0.0 && s.range <= o.max_range && std::abs(s.bearing) <= o.max_bearing &&
                             std::abs(s.viewing_angle) <= o.max_viewing_angle &&
                             world.hasLineOfSight(f.truth.head<2>(), lm, world::DoorState{}, o.tag_clearance);
      if (!candidate) {
        // Seen where the candidate set says it could not be (the map's line
        // of sight is coarser than the camera's): its non-detections
        // elsewhere are not samples either, so it is left out, counted.
        if (seen[i]) ++n.outside;
        continue;
      }
      ++n.candidates;
      if (seen[i]) {
        s.detected = true;
        s.measured_range = seen[i]->range;
        s.measured_bearing = seen[i]->bearing;
        ++n.detections;
      }
      out.push_back(s);
    }
  }
  if (counts) *counts = n;
  return out;
}

}  // namespace execution
}  // namespace mptp
