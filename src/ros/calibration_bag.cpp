#include "mptp/ros/calibration_bag.h"

#include <mptp/TagDetectionArray.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/exceptions.h>
#include <rosbag/view.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace mptp {
namespace ros_adapter {

namespace {

constexpr double kMaxSpeed = 3.0;  ///< [m/s] faster is a teleport

std::string bare(const std::string& topic) { return !topic.empty() && topic[0] == '/' ? topic.substr(1) : topic; }

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

void append(std::vector<execution::StampedPose>* track, const nav_msgs::Odometry& m) {
  execution::StampedPose p;
  p.time = m.header.stamp.toSec();
  p.pose << m.pose.pose.position.x, m.pose.pose.position.y, yawOf(m.pose.pose.orientation);
  if (!track->empty() && !(p.time > track->back().time)) return;
  track->push_back(p);
}

}  // namespace

Result<CalibrationBagContents> readCalibrationBag(const std::string& path, const CalibrationBagTopics& topics) {
  const std::string where = "calibration bag " + path;
  CalibrationBagContents out;
  std::vector<std::pair<double, execution::CalibrationFrame>> raw;
  std::map<std::string, int> unreadable;  // topic -> messages instantiate() rejected
  try {
    rosbag::Bag bag(path, rosbag::bagmode::Read);
    // Topic names and types, to say what is missing.
    std::map<std::string, std::string> types;
    {
      rosbag::View all(bag);
      for (const rosbag::ConnectionInfo* c : all.getConnections()) types[bare(c->topic)] = c->datatype;
    }
    const std::pair<const std::string*, const char*> wanted[] = {{&topics.truth, "nav_msgs/Odometry"},
                                                                 {&topics.odometry, "nav_msgs/Odometry"},
                                                                 {&topics.detections, "mptp/TagDetectionArray"}};
    for (const auto& [topic, type] : wanted) {
      auto it = types.find(bare(*topic));
      if (it == types.end()) {
        std::string have;
        for (const auto& t : types) have += (have.empty() ? "" : ", ") + t.first;
        return Status::inputError(where + ": no topic '" + *topic + "' (the bag has: " +
                                  (have.empty() ? "nothing" : have) + ")");
      }
      if (it->second != type)
        return Status::inputError(where + ": topic '" + *topic + "' is " + it->second + ", expected " + type);
    }
    const std::vector<std::string> names = {bare(topics.truth), "/" + bare(topics.truth), bare(topics.odometry),
                                            "/" + bare(topics.odometry), bare(topics.detections),
                                            "/" + bare(topics.detections)};
    rosbag::View view(bag, rosbag::TopicQuery(names));
    for (const rosbag::MessageInstance& m : view) {
      const std::string t = bare(m.getTopic());
      if (t == bare(topics.truth) || t == bare(topics.odometry)) {
        nav_msgs::Odometry::ConstPtr odom = m.instantiate<nav_msgs::Odometry>();
        if (!odom) {
          ++unreadable[t];
          continue;
        }
        append(t == bare(topics.truth) ? &out.truth : &out.odometry, *odom);
      } else if (t == bare(topics.detections)) {
        mptp::TagDetectionArray::ConstPtr d = m.instantiate<mptp::TagDetectionArray>();
        if (!d) {
          ++unreadable[t];
          continue;
        }
        ++out.detection_messages;
        execution::CalibrationFrame f;
        f.time = d->header.stamp.toSec();
        for (const mptp::TagDetection& td : d->detections)
          f.detections.push_back(execution::FrameDetection{td.tag_id, td.landmark, td.range, td.bearing});
        raw.emplace_back(f.time, std::move(f));
      }
    }
  } catch (const rosbag::BagException& e) {
    return Status::inputError(where + ": " + e.what());
  } catch (const std::exception& e) {
    return Status::inputError(where + ": cannot read its messages: " + e.what());
  }
  for (const auto& [topic, count] : unreadable)
    return Status::inputError(where + ": " + std::to_string(count) + " messages on '" + topic +
                              "' do not match this build's message definition (recorded with another "
                              "version of the message?)");
  if (out.truth.size() < 2) return Status::inputError(where + ": fewer than two samples on '" + topics.truth + "'");
  if (out.odometry.size() < 2)
    return Status::inputError(where + ": fewer than two samples on '" + topics.odometry + "'");
  out.duration = out.truth.back().time - out.truth.front().time;
  for (auto& [time, frame] : raw) {
    if (!execution::interpolatePose(out.truth, time, &frame.truth)) {
      ++out.frames_without_truth;
      continue;
    }
    // A frame between two true poses further apart than a robot moves (a
    // teleport to an observation stop) has no true pose.
    auto after = std::lower_bound(out.truth.begin(), out.truth.end(), time,
                                  [](const execution::StampedPose& p, double t) { return p.time < t; });
    if (after != out.truth.begin() && after != out.truth.end()) {
      const execution::StampedPose& before = *(after - 1);
      const double dt = after->time - before.time;
      if ((after->pose.head<2>() - before.pose.head<2>()).norm() > kMaxSpeed * dt) {
        ++out.frames_without_truth;
        continue;
      }
    }
    out.frames.push_back(std::move(frame));
  }
  return out;
}

}  // namespace ros_adapter
}  // namespace mptp
