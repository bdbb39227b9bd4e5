// Belief propagation along roadmap edges (issue 5 item 3): one EKF predict per
// edge, updates only with landmarks the camera can really detect, simulated
// observations keyed by (seed, node, landmark), covariance stays SPD.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "mptp/common/angles.h"
#include "mptp/common/stable_hash.h"
#include "mptp/motion/belief_prm.h"
#include "mptp/motion/belief_propagation.h"

using mptp::belief::Belief;
using mptp::belief::BeliefParams;
using mptp::belief::MotionModel;
using mptp::motion::BeliefPrm;
using mptp::motion::BeliefPropagator;
using mptp::motion::PropagationCounters;
using mptp::world::World;

namespace {

const std::string kRoot = MPTP_SOURCE_DIR;

World loadWorld(const std::string& name) {
  auto w = World::load(kRoot + "/config/worlds/" + name + ".yaml");
  EXPECT_TRUE(w.isOk()) << w.status().message();
  return std::move(w).value();
}

BeliefParams loadParams() {
  auto p = mptp::belief::loadBeliefParams(kRoot + "/config/belief.yaml");
  EXPECT_TRUE(p.isOk()) << p.status().message();
  return std::move(p).value();
}

/// config/belief.yaml's own hand-set values, without its calibration: the
/// sensing limits derived from the camera.
BeliefParams loadHandSetParams() {
  std::ifstream in(kRoot + "/config/belief.yaml");
  std::stringstream text;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("calibration:", 0) != 0) text << line << '\n';
  auto p = mptp::belief::parseBeliefParams(text.str(), "belief.yaml without its calibration");
  EXPECT_TRUE(p.isOk()) << p.status().message();
  EXPECT_TRUE(p->calibration.empty());
  return std::move(p).value();
}

Belief someBelief(double x, double y, double th) {
  Belief b;
  b.mean = Eigen::Vector3d(x, y, th);
  b.cov = Eigen::Vector3d(0.05, 0.04, 0.01).asDiagonal();
  return b;
}

bool sameBits(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 9) == 0;
}

/// A pose at distance `r` from the landmark, on its facing side, looking at it.
Eigen::Vector3d faceOn(const mptp::world::Landmark& lm, double r) {
  const double px = lm.x + r * std::cos(lm.yaw), py = lm.y + r * std::sin(lm.yaw);
  return Eigen::Vector3d(px, py, mptp::wrapAngle(lm.yaw + mptp::kPi));
}

}  // namespace

TEST(BeliefPropagation, OneEdgeIsOneControlAndOnePredict) {
  const World w = loadWorld("office");
  const BeliefPropagator prop(w, loadParams());
  const Belief b = someBelief(4.0, 16.0, 0.3);
  const Eigen::Vector3d target(7.0, 17.0, -1.0);
  PropagationCounters c;
  const Belief out = prop.predictEdge(b, target, &c);
  EXPECT_EQ(c.predicts, 1);
  EXPECT_EQ(c.updates, 0);
  const Belief ref = prop.ekf().predict(b, MotionModel::controlBetween(b.mean, target));
  EXPECT_TRUE(sameBits(out.cov, ref.cov));
  EXPECT_NEAR((out.mean - target).norm(), 0.0, 1e-12);  // the control reaches the node's pose
  // Splitting the same motion in two controls would shrink the noise (W ~ δ²):
  const Eigen::Vector3d mid(5.5, 16.5, std::atan2(1.0, 3.0));
  const Belief half = prop.ekf().predict(prop.ekf().predict(b, MotionModel::controlBetween(b.mean, mid)),
                                         MotionModel::controlBetween(mid, target));
  EXPECT_LT(half.cov.trace(), out.cov.trace());
}

TEST(BeliefPropagation, RangeUsesEachLandmarksOwnTagSize) {
  const World w = loadWorld("office");
  const BeliefParams params = loadHandSetParams();
  const BeliefPropagator prop(w, params);
  for (const auto& lm : w.landmarks()) {
    const auto lim = prop.limitsFor(lm);
    EXPECT_DOUBLE_EQ(lim.range_max, params.camera.fx * lm.tag_size / params.camera.min_tag_pixels) << lm.id;
    EXPECT_DOUBLE_EQ(lim.tag_size, lm.tag_size);
  }
  // The office tags are 0.2 m: detectable face-on to 4.375 m, beyond the
  // camera default's 3.5 m for a 0.16 m tag; not beyond their own range.
  const auto& lm = *w.findLandmark("water_cooler");
  const double range = prop.limitsFor(lm).range_max;
  EXPECT_GT(range, params.sensing.range_max);
  EXPECT_TRUE(prop.canObserve(faceOn(lm, range - 0.1), lm, {}));
  EXPECT_FALSE(prop.canObserve(faceOn(lm, range + 0.1), lm, {}));
}

// A calibrated envelope holds for the tag size it was measured with
// (sensing.tag_size): landmarks of that size keep its range_max, others
// scale from it (not from the camera's nominal tag size).
TEST(BeliefPropagation, ACalibratedEnvelopeScalesFromItsOwnTagSize) {
  const World w = loadWorld("office");
  BeliefParams params = loadParams();
  params.camera.tag_size = 0.16;
  params.sensing.tag_size = 0.2;
  params.sensing.range_max = 5.5;
  const BeliefPropagator prop(w, params);
  auto lm = *w.findLandmark("water_cooler");
  ASSERT_DOUBLE_EQ(lm.tag_size, 0.2);
  EXPECT_DOUBLE_EQ(prop.limitsFor(lm).range_max, 5.5);
  lm.tag_size = 0.1;
  EXPECT_DOUBLE_EQ(prop.limitsFor(lm).range_max, 2.75);
}

TEST(BeliefPropagation, FieldOfViewAndViewingAngleAreRespected) {
  const World w = loadWorld("office");
  const BeliefPropagator prop(w, loadHandSetParams());  // max viewing angle 60 deg
  const auto& lm = *w.findLandmark("water_cooler");
  Eigen::Vector3d p = faceOn(lm, 2.0);
  ASSERT_TRUE(prop.canObserve(p, lm, {}));
  p(2) = mptp::wrapAngle(p(2) + mptp::kPi);  // looking away: outside the FoV
  EXPECT_FALSE(prop.canObserve(p, lm, {}));
  // 70 deg off the tag's normal (max viewing angle is 60 deg), looking at it.
  const double a = lm.yaw + mptp::degToRad(70.0);
  const Eigen::Vector3d side(lm.x + 1.5 * std::cos(a), lm.y + 1.5 * std::sin(a),
                             mptp::wrapAngle(a + mptp::kPi));
  EXPECT_FALSE(prop.canObserve(side, lm, {}));
}

TEST(BeliefPropagation, LandmarkBehindAWallIsNotUsed) {
  // Search both worlds for a pose from which a tag passes every camera test
  // (range, FoV, viewing angle) but a wall or closed door blocks the view.
  int occluded = 0;
  for (const std::string name : {"office", "corridor"}) {
    const World w = loadWorld(name);
    const BeliefPropagator prop(w, loadParams());
    for (size_t li = 0; li < w.landmarks().size(); ++li) {
      const auto& lm = w.landmarks()[li];
      const auto lim = prop.limitsFor(lm);
      for (double r = 0.5; r < lim.range_max; r += 0.25) {
        for (double deg = -55; deg <= 55; deg += 5) {
          const double a = lm.yaw + mptp::degToRad(deg);
          const Eigen::Vector3d p(lm.x + r * std::cos(a), lm.y + r * std::sin(a),
                                  mptp::wrapAngle(a + mptp::kPi));
          if (!w.isPointFree(p.head<2>(), w.robot().radius)) continue;
          if (!mptp::belief::isDetectable(lim, p, Eigen::Vector2d(lm.x, lm.y), lm.yaw)) continue;
          if (w.hasLineOfSight(p.head<2>(), lm, {})) continue;
          ++occluded;
          EXPECT_FALSE(prop.canObserve(p, lm, {}));
          for (int seen : prop.observableLandmarks(p, {})) EXPECT_NE(seen, static_cast<int>(li));
        }
      }
    }
  }
  EXPECT_GT(occluded, 0) << "no occluded-but-otherwise-detectable configuration found";
}

TEST(BeliefPropagation, UpdatesOnlyWithDetectableLandmarksAlongAPlannedPath) {
  auto prm = BeliefPrm::create(kRoot + "/config/worlds/office.yaml", kRoot + "/config/belief.yaml",
                               kRoot + "/config/belief_prm.yaml", {{"density", "1"}});
  ASSERT_TRUE(prm.isOk()) << prm.status().message();
  auto a = (*prm)->gotoRegion((*prm)->initialContext(), "c3");
  ASSERT_TRUE(a.isOk()) << a.status().message();
  ASSERT_TRUE(a->found);
  auto r = (*prm)->recost(*a, a->query.mode.value());
  ASSERT_TRUE(r.isOk()) << r.status().message();
  long expected_updates = 0;
  for (size_t i = 1; i < a->path.size(); ++i)
    expected_updates +=
        static_cast<long>((*prm)->propagator().observableLandmarks(a->path[i].pose, {}).size());
  EXPECT_EQ(r->predicts, static_cast<long>(a->path.size()) - 1);  // one predict per edge
  EXPECT_EQ(r->updates, expected_updates);
  EXPECT_GT(expected_updates, 0) << "the MPTP route should see at least one landmark";
}

TEST(BeliefPropagation, ObservationNoiseIsKeyedNotSequential) {
  const World w = loadWorld("office");
  const BeliefPropagator prop(w, loadParams());
  const auto& lm = w.landmarks()[0];
  const Eigen::Vector3d p = faceOn(lm, 2.0);
  const Eigen::Vector2d z1 = prop.simulateObservation(p, 0, 42, 7);
  const Eigen::Vector2d z2 = prop.simulateObservation(p, 0, 42, 7);
  EXPECT_EQ(z1, z2);
  EXPECT_NE(z1, prop.simulateObservation(p, 0, 43, 7));
  EXPECT_NE(z1, prop.simulateObservation(p, 0, 42, 8));
  // Noise is not zero (no maximum-likelihood observations) and about the right
  // size, around the expected measurement (h + the calibrated bias).
  const Eigen::Vector2d h = prop.ekf().observationModel().expected(p, Eigen::Vector2d(lm.x, lm.y));
  double s2 = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const double e = prop.simulateObservation(p, 0, 1000 + static_cast<std::uint64_t>(k), 7)(0) - h(0);
    s2 += e * e;
  }
  const double sigma = prop.ekf().observationModel().noise().sigmaRange(
      mptp::belief::ObservationModel::observe(p, Eigen::Vector2d(lm.x, lm.y))(0));
  EXPECT_NEAR(std::sqrt(s2 / n), sigma, 0.1 * sigma);
}

TEST(StableHash, IsStableAndSensitive) {
  using mptp::StableHasher;
  // Golden values: changing them changes every simulated observation.
  EXPECT_EQ(StableHasher().value(), mptp::splitmix64(0xcbf29ce484222325ULL));
  EXPECT_EQ(StableHasher().str("ab").str("c").value(), StableHasher().str("ab").str("c").value());
  EXPECT_NE(StableHasher().str("ab").str("c").value(), StableHasher().str("a").str("bc").value());
  EXPECT_NE(StableHasher().f64(0.0).value(), StableHasher().f64(-0.0).value());
}
