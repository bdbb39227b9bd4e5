// Tests of the belief parameters: sensing limits derived from the camera, and
// loading config/belief.yaml (every shipped YAML must load) with clear errors.
#include <gtest/gtest.h>
#include <sstream>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "mptp/belief/params.h"
#include "mptp/common/angles.h"

namespace mptp {
namespace belief {
namespace {

const char* kValid = R"(
motion: {alpha1: 0.1, alpha2: 0.01, alpha3: 0.05, alpha4: 0.02}
observation: {sigma_r0: 0.02, k_r: 0.01, sigma_phi: 0.0175}
camera:
  image_width: 640
  image_height: 480
  fx: 525.0
  tag_size: 0.16
  min_tag_pixels: 24
  min_foreshortening: 0.5
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

// Hand computation for the shipped camera (640x480, fx = 525 px, 0.16 m tags,
// 24 px minimum edge, cos(psi) >= 0.5):
//   range_max = 525 * 0.16 / 24        = 3.5 m
//   range_min = 525 * 0.16 / 480       = 0.175 m
//   fov       = 2 atan(320 / 525)      = 1.0947858 rad (62.73 deg)
//   max_view  = acos(0.5)              = 1.0471976 rad (60 deg)
TEST(BeliefParams, DeriveSensingLimitsByHand) {
  CameraParams c;
  c.image_width = 640;
  c.image_height = 480;
  c.fx = 525.0;
  c.tag_size = 0.16;
  c.min_tag_pixels = 24.0;
  c.min_foreshortening = 0.5;
  ASSERT_TRUE(validateCamera(c).isOk());
  const SensingLimits s = deriveSensingLimits(c);
  EXPECT_NEAR(s.range_max, 3.5, 1e-12);
  EXPECT_NEAR(s.range_min, 0.175, 1e-12);
  EXPECT_NEAR(s.fov, 1.0947857758629111, 1e-12);
  EXPECT_NEAR(s.max_viewing_angle, kPi / 3, 1e-12);
  EXPECT_EQ(s.tag_size, 0.16);

  // Another camera: 800x600, fx = 600, 0.2 m tags, 20 px:
  //   range_max = 600*0.2/20 = 6, range_min = 120/600 = 0.2, fov = 2 atan(400/600).
  c.image_width = 800;
  c.image_height = 600;
  c.fx = 600.0;
  c.tag_size = 0.2;
  c.min_tag_pixels = 20.0;
  c.min_foreshortening = 1.0;  // face-on only
  const SensingLimits t = deriveSensingLimits(c);
  EXPECT_NEAR(t.range_max, 6.0, 1e-12);
  EXPECT_NEAR(t.range_min, 0.2, 1e-12);
  EXPECT_NEAR(t.fov, 1.176005207095135, 1e-12);
  EXPECT_NEAR(t.max_viewing_angle, 0.0, 1e-12);
}

TEST(BeliefParams, DerivedLimitsAreConsistentWithTheCamera) {
  // At range_max face-on the tag spans exactly min_tag_pixels; at range_min it
  // spans the short image side; at the edge of the fov the centre projects to
  // the image border.
  CameraParams c;
  const SensingLimits s = deriveSensingLimits(c);
  EXPECT_NEAR(c.fx * c.tag_size / s.range_max, c.min_tag_pixels, 1e-9);
  EXPECT_NEAR(c.fx * c.tag_size / s.range_min, c.image_height, 1e-9);
  EXPECT_NEAR(c.fx * std::tan(0.5 * s.fov), 0.5 * c.image_width, 1e-9);
  EXPECT_NEAR(std::cos(s.max_viewing_angle), c.min_foreshortening, 1e-12);
}

TEST(BeliefParams, ValidateCameraRejectsNonsense) {
  CameraParams c;
  c.fx = 0.0;
  EXPECT_FALSE(validateCamera(c).isOk());
  c = CameraParams{};
  c.min_tag_pixels = 1000.0;  // larger than the image
  EXPECT_FALSE(validateCamera(c).isOk());
  c = CameraParams{};
  c.min_foreshortening = 1.5;
  EXPECT_FALSE(validateCamera(c).isOk());
}

TEST(BeliefParams, ShippedConfigLoads) {
  // The hand-set values, config/belief.yaml without its calibration line:
  // the sensing limits are exactly the ones derived from the camera.
  std::ifstream in("config/belief.yaml");
  ASSERT_TRUE(in.good());
  std::stringstream hand_text;
  std::string calibration_line;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("calibration:", 0) == 0) calibration_line = line;
    else hand_text << line << '\n';
  }
  const Result<BeliefParams> h = parseBeliefParams(hand_text.str(), "config/belief.yaml");
  ASSERT_TRUE(h.isOk()) << h.status().toString();
  EXPECT_GT(h->motion.alpha1, 0.0);
  EXPECT_FALSE(h->sensing_override.any());
  const SensingLimits d = deriveSensingLimits(h->camera);
  EXPECT_EQ(h->sensing.range_max, d.range_max);
  EXPECT_EQ(h->sensing.range_min, d.range_min);
  EXPECT_EQ(h->sensing.fov, d.fov);
  EXPECT_EQ(h->sensing.max_viewing_angle, d.max_viewing_angle);
  EXPECT_NEAR(h->sensing.range_max, 3.5, 1e-12);

  // The shipped calibration, included: its values replace the hand-set ones
  // (read here independently, with yaml-cpp). calibration_line is the
  // file's own key when it has one.
  const std::string with_calibration =
      hand_text.str() + (calibration_line.empty() ? "calibration: calibration/simulator.yaml" : calibration_line) +
      "\n";
  const Result<BeliefParams> p = parseBeliefParams(with_calibration, "config/belief.yaml");
  ASSERT_TRUE(p.isOk()) << p.status().toString();
  ASSERT_FALSE(p->calibration.empty());
  EXPECT_NE(p->calibration_command.find("mptp_calibrate"), std::string::npos) << p->calibration_command;
  const YAML::Node cal = YAML::LoadFile(p->calibration);
  EXPECT_DOUBLE_EQ(p->motion.alpha1, cal["motion"]["alpha1"].as<double>());
  EXPECT_DOUBLE_EQ(p->motion.alpha3, cal["motion"]["alpha3"].as<double>());
  EXPECT_DOUBLE_EQ(p->motion.heading_bias_stddev, cal["motion"]["heading_bias_stddev"].as<double>());
  EXPECT_DOUBLE_EQ(p->observation.k_r, cal["observation"]["k_r"].as<double>());
  EXPECT_DOUBLE_EQ(p->observation.range_bias0, cal["observation"]["range_bias0"].as<double>());
  EXPECT_DOUBLE_EQ(p->sensing.range_max, cal["sensing"]["range_max"].as<double>());
  EXPECT_DOUBLE_EQ(p->sensing.tag_size, cal["sensing"]["tag_size"].as<double>());
  EXPECT_GT(p->observation.sigma_r0, 0.0);
  EXPECT_GT(p->observation.sigma_phi, 0.0);
  // What the calibration does not hold stays the hand-set file's.
  EXPECT_EQ(p->camera.fx, h->camera.fx);
  EXPECT_EQ(p->motion.nominal_linear_speed, h->motion.nominal_linear_speed);
  // And the shipped file itself loads.
  ASSERT_TRUE(loadBeliefParams("config/belief.yaml").isOk());
}

TEST(BeliefParams, ParsesValuesAndOverrides) {
  const Result<BeliefParams> p = parseBeliefParams(kValid, "inline.yaml");
  ASSERT_TRUE(p.isOk()) << p.status().toString();
  EXPECT_EQ(p->motion.alpha1, 0.1);
  EXPECT_EQ(p->motion.alpha2, 0.01);
  EXPECT_EQ(p->motion.alpha3, 0.05);
  EXPECT_EQ(p->motion.alpha4, 0.02);
  EXPECT_EQ(p->observation.k_r, 0.01);
  EXPECT_EQ(p->camera.image_width, 640);
  EXPECT_NEAR(p->sensing.range_max, 3.5, 1e-12);

  const std::string with_override =
      std::string(kValid) + "sensing_override: {range_max: 2.0, fov: 1.0}\n";
  const Result<BeliefParams> q = parseBeliefParams(with_override, "inline.yaml");
  ASSERT_TRUE(q.isOk()) << q.status().toString();
  EXPECT_TRUE(q->sensing_override.any());
  EXPECT_EQ(q->sensing.range_max, 2.0);
  EXPECT_EQ(q->sensing.fov, 1.0);
  EXPECT_NEAR(q->sensing.range_min, 0.175, 1e-12);            // still derived
  EXPECT_NEAR(q->sensing.max_viewing_angle, kPi / 3, 1e-12);  // still derived
}

void expectError(const std::string& yaml, const std::string& fragment) {
  const Result<BeliefParams> p = parseBeliefParams(yaml, "cfg/test_belief.yaml");
  ASSERT_FALSE(p.isOk()) << "expected an error mentioning " << fragment;
  EXPECT_EQ(p.status().code(), StatusCode::kInputError);
  const std::string& m = p.status().message();
  EXPECT_NE(m.find("cfg/test_belief.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find(fragment), std::string::npos) << m;
}

TEST(BeliefParams, ErrorsNameFileAndKey) {
  expectError(replace(kValid, "alpha3: 0.05, ", ""), "motion.alpha3");
  expectError(replace(kValid, "alpha2: 0.01", "alpha2: abc"), "motion.alpha2");
  expectError(replace(kValid, "alpha2: 0.01", "alpha2: -1"), "motion.alpha2");
  expectError(replace(kValid, "sigma_phi: 0.0175", "sigma_phi: 0"), "observation.sigma_phi");
  expectError(replace(kValid, "image_width: 640", "image_width: 64.5"), "camera.image_width");
  expectError(replace(kValid, "fx: 525.0", "fx: [1, 2]"), "camera.fx");
  expectError(replace(kValid, "min_foreshortening: 0.5", "min_foreshortening: 2"),
              "camera.min_foreshortening");
  expectError(replace(kValid, "k_r: 0.01", "k_r: 0.01, kr: 3"), "observation.kr");
  expectError(std::string(kValid) + "extra: 1\n", "extra");
  expectError(std::string(kValid) + "sensing_override: {fov: 4.0}\n", "sensing_override.fov");
  expectError(std::string(kValid) + "sensing_override: {range_max: 0.1}\n", "range_max");
  expectError("motion: [1, 2\n", "invalid YAML");
  expectError("observation: {sigma_r0: 0.02, k_r: 0.01, sigma_phi: 0.0175}\n", "motion");
  expectError("- 1\n- 2\n", "expected a map");
}

TEST(BeliefParams, ErrorCarriesLineAndColumn) {
  const Result<BeliefParams> p =
      parseBeliefParams(replace(kValid, "fx: 525.0", "fx: oops"), "x.yaml");
  ASSERT_FALSE(p.isOk());
  // kValid starts with a newline, so camera.fx is on line 7, value at column 7.
  EXPECT_NE(p.status().message().find("x.yaml:7:7:"), std::string::npos) << p.status().message();
}

/// Writes text to a file under the test's temporary directory.
std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

const char* kCalibration = R"(
provenance: {command: "mptp_calibrate --simulate --seed 3", input: "simulator"}
motion: {alpha1: 1e-5, alpha2: 2e-6, alpha3: 3e-7, alpha4: 4e-8}
observation: {sigma_r0: 0.004, k_r: 0.003, sigma_phi: 0.002}
sensing: {tag_size: 0.2, range_min: 0.5, range_max: 4.25, fov: 1.0, max_viewing_angle: 1.1}
motion_fit: {alpha1: {value: 1e-5}}
observation_fit: {envelopes: []}
)";

TEST(BeliefParams, AnIncludedCalibrationReplacesTheHandSetValues) {
  writeTemp("mptp_cal.yaml", kCalibration);
  const std::string belief = writeTemp("mptp_belief.yaml", std::string(kValid) + "calibration: mptp_cal.yaml\n");
  const Result<BeliefParams> p = loadBeliefParams(belief);
  ASSERT_TRUE(p.isOk()) << p.status().toString();
  EXPECT_DOUBLE_EQ(p->motion.alpha1, 1e-5);
  EXPECT_DOUBLE_EQ(p->motion.alpha4, 4e-8);
  EXPECT_DOUBLE_EQ(p->observation.k_r, 0.003);
  EXPECT_DOUBLE_EQ(p->observation.sigma_phi, 0.002);
  EXPECT_DOUBLE_EQ(p->sensing.range_max, 4.25);
  EXPECT_DOUBLE_EQ(p->sensing.range_min, 0.5);
  EXPECT_DOUBLE_EQ(p->sensing.fov, 1.0);
  EXPECT_DOUBLE_EQ(p->sensing.max_viewing_angle, 1.1);
  EXPECT_DOUBLE_EQ(p->sensing.tag_size, 0.2);
  EXPECT_EQ(p->calibration_command, "mptp_calibrate --simulate --seed 3");
  EXPECT_NE(p->calibration.find("mptp_cal.yaml"), std::string::npos);
  // The optional bias terms default to none...
  EXPECT_DOUBLE_EQ(p->motion.heading_bias_stddev, 0.0);
  EXPECT_DOUBLE_EQ(p->observation.range_bias0, 0.0);
  EXPECT_DOUBLE_EQ(p->observation.range_bias_quadratic, 0.0);
  EXPECT_DOUBLE_EQ(p->observation.k_r2, 0.0);
  EXPECT_DOUBLE_EQ(p->observation.bearing_bias, 0.0);
  // ...and are read where given.
  writeTemp("mptp_cal_bias.yaml",
            replace(replace(kCalibration, "alpha4: 4e-8}", "alpha4: 4e-8, heading_bias_stddev: 0.0012}"),
                    "sigma_phi: 0.002}", "sigma_phi: 0.002, range_bias0: 0.006, range_bias_slope: -0.005, "
                                         "range_bias_quadratic: -0.001, range_bias_cubic: -2e-4, k_r2: 0.0007, "
                                         "bearing_bias: 4e-5}"));
  const Result<BeliefParams> b = loadBeliefParams(
      writeTemp("mptp_belief_bias.yaml", std::string(kValid) + "calibration: mptp_cal_bias.yaml\n"));
  ASSERT_TRUE(b.isOk()) << b.status().toString();
  EXPECT_DOUBLE_EQ(b->motion.heading_bias_stddev, 0.0012);
  EXPECT_DOUBLE_EQ(b->observation.range_bias0, 0.006);
  EXPECT_DOUBLE_EQ(b->observation.range_bias_slope, -0.005);
  EXPECT_DOUBLE_EQ(b->observation.range_bias_quadratic, -0.001);
  EXPECT_DOUBLE_EQ(b->observation.range_bias_cubic, -2e-4);
  EXPECT_DOUBLE_EQ(b->observation.k_r2, 0.0007);
  EXPECT_DOUBLE_EQ(b->observation.bearing_bias, 4e-5);
  EXPECT_TRUE(b->observation.bias(2.0).isApprox(Eigen::Vector2d(0.006 - 0.01 - 0.004 - 0.0016, 4e-5), 1e-12));
  EXPECT_DOUBLE_EQ(b->observation.sigmaRange(2.0), 0.004 + 0.003 * 2.0 + 0.0007 * 4.0);
  // An explicit override still applies on top.
  const std::string over = writeTemp(
      "mptp_belief2.yaml", std::string(kValid) + "calibration: mptp_cal.yaml\nsensing_override: {range_max: 3.0}\n");
  const Result<BeliefParams> q = loadBeliefParams(over);
  ASSERT_TRUE(q.isOk()) << q.status().toString();
  EXPECT_DOUBLE_EQ(q->sensing.range_max, 3.0);
}

// The shared error components: read from observation.shared (hand-set or
// calibrated), a calibration's model replaces the hand-set one whole, and
// fractions that leave no per-frame part are an error that says so.
TEST(BeliefParams, ReadsTheSharedErrorComponents) {
  const std::string shared =
      "sigma_phi: 0.002, shared: {range_fast: {fraction: 0.5, length: 0.02}, range_slow: {fraction: 0.3, length: "
      "0.6}, bearing_fast: {fraction: 0.8, length: 0.001}, bearing_slow: {fraction: 0.15, length: 0.04}}}";
  writeTemp("mptp_cal_shared.yaml", replace(kCalibration, "sigma_phi: 0.002}", shared));
  const Result<BeliefParams> p = loadBeliefParams(
      writeTemp("mptp_belief_shared.yaml", std::string(kValid) + "calibration: mptp_cal_shared.yaml\n"));
  ASSERT_TRUE(p.isOk()) << p.status().toString();
  EXPECT_DOUBLE_EQ(p->observation.range_shared[0].fraction, 0.5);
  EXPECT_DOUBLE_EQ(p->observation.range_shared[1].length, 0.6);
  EXPECT_DOUBLE_EQ(p->observation.bearing_shared[0].length, 0.001);
  EXPECT_DOUBLE_EQ(p->observation.sharedFraction(1), 0.95);
  EXPECT_TRUE(p->observation.hasSharedError());

  // Hand-set, and then a calibration without the section: none.
  const std::string hand = replace(kValid, "sigma_phi: 0.0175}",
                                   "sigma_phi: 0.0175, shared: {range_slow: {fraction: 0.4, length: 0.5}}}");
  const Result<BeliefParams> h = parseBeliefParams(hand, "hand.yaml");
  ASSERT_TRUE(h.isOk()) << h.status().toString();
  EXPECT_DOUBLE_EQ(h->observation.range_shared[1].fraction, 0.4);
  EXPECT_DOUBLE_EQ(h->observation.range_shared[0].fraction, 0.0);
  writeTemp("mptp_cal.yaml", kCalibration);
  const Result<BeliefParams> c =
      loadBeliefParams(writeTemp("mptp_belief_hs.yaml", hand + "calibration: mptp_cal.yaml\n"));
  ASSERT_TRUE(c.isOk()) << c.status().toString();
  EXPECT_FALSE(c->observation.hasSharedError());

  // The viewing-angle term of the range bias.
  const Result<BeliefParams> viewing = parseBeliefParams(
      replace(kValid, "sigma_phi: 0.0175}",
              "sigma_phi: 0.0175, range_bias_by_viewing: {step: 0.1, values: [-0.7, -0.2, 0.1]}}"),
      "viewing.yaml");
  ASSERT_TRUE(viewing.isOk()) << viewing.status().toString();
  EXPECT_DOUBLE_EQ(viewing->observation.range_bias_viewing_step, 0.1);
  ASSERT_EQ(viewing->observation.range_bias_by_viewing.size(), 3u);
  EXPECT_NEAR(viewing->observation.viewingBias(0.05), -0.45, 1e-12);
  const Result<BeliefParams> no_step = parseBeliefParams(
      replace(kValid, "sigma_phi: 0.0175}", "sigma_phi: 0.0175, range_bias_by_viewing: {values: [-0.7]}}"),
      "ns.yaml");
  ASSERT_FALSE(no_step.isOk());
  EXPECT_NE(no_step.status().message().find("range_bias_by_viewing.step"), std::string::npos)
      << no_step.status().message();

  const Result<BeliefParams> too_much = parseBeliefParams(
      replace(kValid, "sigma_phi: 0.0175}",
              "sigma_phi: 0.0175, shared: {bearing_fast: {fraction: 0.6, length: 0.01}, bearing_slow: {fraction: "
              "0.5, length: 0.3}}}"),
      "much.yaml");
  ASSERT_FALSE(too_much.isOk());
  EXPECT_NE(too_much.status().message().find("bearing fractions sum to 1.1"), std::string::npos)
      << too_much.status().message();
  const Result<BeliefParams> no_length = parseBeliefParams(
      replace(kValid, "sigma_phi: 0.0175}", "sigma_phi: 0.0175, shared: {range_fast: {fraction: 0.6}}}"), "nl.yaml");
  ASSERT_FALSE(no_length.isOk());
  EXPECT_NE(no_length.status().message().find("observation.shared.range_fast.length"), std::string::npos)
      << no_length.status().message();
}

// What a calibration is compared against: the same file with the
// calibration not applied gives belief.yaml's own values.
TEST(BeliefParams, TheHandSetValuesLoadWithoutTheIncludedCalibration) {
  writeTemp("mptp_cal.yaml", kCalibration);
  const std::string belief = writeTemp("mptp_belief_h.yaml", std::string(kValid) + "calibration: mptp_cal.yaml\n");
  const Result<BeliefParams> hand = loadBeliefParams(belief, /*apply_calibration=*/false);
  ASSERT_TRUE(hand.isOk()) << hand.status().toString();
  EXPECT_DOUBLE_EQ(hand->motion.alpha1, 0.1);
  EXPECT_DOUBLE_EQ(hand->observation.sigma_phi, 0.0175);
  EXPECT_DOUBLE_EQ(hand->sensing.range_max, 3.5);  // derived from the camera
  EXPECT_NE(hand->calibration.find("mptp_cal.yaml"), std::string::npos);
  EXPECT_TRUE(hand->calibration_command.empty());
}

TEST(BeliefParams, ABrokenCalibrationIsAnErrorNamingItsFileAndKey) {
  writeTemp("mptp_cal_bad.yaml", replace(kCalibration, "alpha3: 3e-7, ", ""));
  const std::string belief =
      writeTemp("mptp_belief_bad.yaml", std::string(kValid) + "calibration: mptp_cal_bad.yaml\n");
  const Result<BeliefParams> p = loadBeliefParams(belief);
  ASSERT_FALSE(p.isOk());
  EXPECT_NE(p.status().message().find("mptp_cal_bad.yaml"), std::string::npos) << p.status().message();
  EXPECT_NE(p.status().message().find("motion.alpha3"), std::string::npos) << p.status().message();
  writeTemp("mptp_cal_noprov.yaml", replace(kCalibration, "provenance:", "provenanse:"));
  const Result<BeliefParams> q = loadBeliefParams(
      writeTemp("mptp_belief_np.yaml", std::string(kValid) + "calibration: mptp_cal_noprov.yaml\n"));
  ASSERT_FALSE(q.isOk());
  EXPECT_NE(q.status().message().find("provenance"), std::string::npos) << q.status().message();
  const Result<BeliefParams> missing =
      loadBeliefParams(writeTemp("mptp_belief_nf.yaml", std::string(kValid) + "calibration: nowhere.yaml\n"));
  ASSERT_FALSE(missing.isOk());
  EXPECT_NE(missing.status().message().find("nowhere.yaml"), std::string::npos) << missing.status().message();
}

TEST(BeliefParams, MissingFileIsNotFound) {
  const Result<BeliefParams> p = loadBeliefParams("config/does_not_exist.yaml");
  ASSERT_FALSE(p.isOk());
  EXPECT_EQ(p.status().code(), StatusCode::kNotFound);
  EXPECT_NE(p.status().message().find("config/does_not_exist.yaml"), std::string::npos);
}

}  // namespace
}  // namespace belief
}  // namespace mptp

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
