// urdf/turtlebot.urdf against config/sim.yaml: the robot rviz and
// robot_state_publisher show is the body the simulator moves (issue 12
// item 1: "config/sim.yaml matches [the URDF's inertials] and a test checks
// that it does").
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "mptp/sim/sim_options.h"

namespace mptp {
namespace sim {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The text of the element `<tag name="name" ...> ... </tag>`; "" if none.
std::string element(const std::string& xml, const std::string& tag, const std::string& name) {
  const std::string open = "<" + tag + " name=\"" + name + "\"";
  const size_t a = xml.find(open);
  if (a == std::string::npos) return "";
  const size_t b = xml.find("</" + tag + ">", a);
  return b == std::string::npos ? "" : xml.substr(a, b - a);
}

/// The numbers of attribute `attr` of the first `<tag ...>` inside `text`.
std::vector<double> numbers(const std::string& text, const std::string& tag, const std::string& attr) {
  const std::regex re("<" + tag + "[^>]*\\s" + attr + "=\"([^\"]*)\"");
  std::smatch m;
  std::vector<double> out;
  if (!std::regex_search(text, m, re)) return out;
  std::stringstream ss(m[1].str());
  double v;
  while (ss >> v) out.push_back(v);
  return out;
}

TEST(SimUrdf, InertialsAndWheelJointsMatchSimYaml) {
  const std::string urdf = readFile(std::string(MPTP_SOURCE_DIR) + "/urdf/turtlebot.urdf");
  ASSERT_FALSE(urdf.empty());
  auto o = loadSimOptions(std::string(MPTP_SOURCE_DIR) + "/config/sim.yaml");
  ASSERT_TRUE(o.isOk()) << o.status().toString();
  const WheelBaseParams& b = o->base;
  auto near = [](double a, double c) { return std::fabs(a - c) <= 1e-6 * std::max(1.0, std::fabs(c)); };

  const std::string chassis = element(urdf, "link", "base_inertia_link");
  ASSERT_FALSE(chassis.empty());
  ASSERT_EQ(numbers(chassis, "mass", "value").size(), 1u);
  EXPECT_TRUE(near(numbers(chassis, "mass", "value")[0], b.mass));
  ASSERT_EQ(numbers(chassis, "inertia", "izz").size(), 1u);
  EXPECT_TRUE(near(numbers(chassis, "inertia", "izz")[0], b.yaw_inertia));

  for (const std::string side : {"left", "right"}) {
    SCOPED_TRACE(side);
    const std::string link = element(urdf, "link", "wheel_" + side + "_link");
    ASSERT_FALSE(link.empty());
    const double mass = numbers(link, "mass", "value").at(0);
    EXPECT_TRUE(near(numbers(link, "inertia", "iyy").at(0), b.wheel_inertia));  // the axle (joint axis y)
    EXPECT_TRUE(near(b.wheel_inertia, 0.5 * mass * b.wheel_radius * b.wheel_radius));
    const std::string joint = element(urdf, "joint", "wheel_" + side + "_joint");
    ASSERT_FALSE(joint.empty());
    EXPECT_NE(joint.find("type=\"continuous\""), std::string::npos);
    EXPECT_EQ(numbers(joint, "axis", "xyz"), (std::vector<double>{0, 1, 0}));
    const auto xyz = numbers(joint, "origin", "xyz");
    ASSERT_EQ(xyz.size(), 3u);
    EXPECT_TRUE(near(xyz[1], (side == "left" ? 0.5 : -0.5) * b.wheel_separation));
    EXPECT_TRUE(near(xyz[2], b.wheel_radius));
    const auto cyl = numbers(link, "cylinder", "radius");
    ASSERT_EQ(cyl.size(), 1u);
    EXPECT_TRUE(near(cyl[0], b.wheel_radius));
  }
}

}  // namespace
}  // namespace sim
}  // namespace mptp
