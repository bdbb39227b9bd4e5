// Tests of the observation-model calibration (belief::fitObservationModel):
// on detections drawn with a known Q and a known detection envelope, the
// fit's 99.9 % intervals hold the true sigma_r0, k_r and sigma_phi on a fixed
// seed; the envelope is found to within one bin; a range bias and a
// viewing-angle effect are reported where there is one (and not where there
// is none); each tag size gets its own envelope; and data that cannot place
// the envelope or fit the noise are input errors that say why.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "mptp/belief/observation_calibration.h"
#include "mptp/common/angles.h"
#include "mptp/common/random.h"

namespace mptp {
namespace belief {
namespace {

struct Truth {
  ObservationNoise noise{0.01, 0.015, 0.004};
  SensingLimits limits{0.3, 3.5, 1.1, 1.0, 0.16};
  double rate_inside = 0.97;
  double rate_outside = 0.03;
  double bias_slope = 0.0;     ///< mean range error per metre
  double bias_quadratic = 0.0; ///< and per square metre
  double bias_cubic = 0.0;     ///< and per cubic metre
  /// Range bias in units of sigma_r by |viewing angle| (ObservationNoise's form; empty: none).
  ObservationNoise viewing;
  double foreshortening = 0.0; ///< extra range sigma per r (sec psi - 1)
  double bearing_growth = 0.0; ///< extra bearing sigma per metre
};

std::vector<ObservationSample> draw(const Truth& t, int n, std::uint64_t seed) {
  mptp::Random rng(seed);
  std::vector<ObservationSample> out;
  for (int i = 0; i < n; ++i) {
    ObservationSample s;
    s.tag_size = t.limits.tag_size;
    s.range = rng.uniform(0.1, 1.6 * t.limits.range_max);
    s.bearing = rng.uniform(-0.8 * t.limits.fov, 0.8 * t.limits.fov);
    s.viewing_angle = rng.uniform(-1.4, 1.4);
    const bool inside = t.limits.canDetect(s.range, s.bearing, s.viewing_angle);
    s.detected = rng.uniform() < (inside ? t.rate_inside : t.rate_outside);
    if (s.detected) {
      const double sec1 = 1.0 / std::cos(s.viewing_angle) - 1.0;
      const double sr = std::max(1e-4, t.noise.sigmaRange(s.range) + t.foreshortening * s.range * sec1);
      s.measured_range =
          s.range + (t.bias_slope + (t.bias_quadratic + t.bias_cubic * s.range) * s.range) * s.range +
          t.noise.sigmaRange(s.range) * t.viewing.viewingBias(s.viewing_angle) + rng.normal(0.0, sr);
      s.measured_bearing = s.bearing + rng.normal(0.0, t.noise.sigma_phi + t.bearing_growth * s.range);
    }
    out.push_back(s);
  }
  return out;
}

void expectInside(const Estimate& e, double truth, const char* name) {
  EXPECT_LE(e.lower, truth) << name << " = " << e.value << " +- " << e.stddev;
  EXPECT_GE(e.upper, truth) << name << " = " << e.value << " +- " << e.stddev;
}

TEST(ObservationCalibration, RecoversKnownNoiseWithinTheir999Intervals) {
  const Truth t;
  auto fit = fitObservationModel(draw(t, 40000, 7));
  ASSERT_TRUE(fit.isOk()) << fit.status().toString();
  expectInside(fit->sigma_r0, t.noise.sigma_r0, "sigma_r0");
  expectInside(fit->k_r, t.noise.k_r, "k_r");
  expectInside(fit->sigma_phi, t.noise.sigma_phi, "sigma_phi");
  expectInside(fit->range_bias0, 0.0, "range_bias0");
  expectInside(fit->range_bias_slope, 0.0, "range_bias_slope");
  expectInside(fit->bearing_bias, 0.0, "bearing_bias");
  // The intervals are informative, not merely wide.
  EXPECT_LT(fit->k_r.upper - fit->k_r.lower, 0.5 * t.noise.k_r);
  EXPECT_LT(fit->sigma_phi.upper - fit->sigma_phi.lower, 0.1 * t.noise.sigma_phi);
  EXPECT_DOUBLE_EQ(fit->noise.k_r, fit->k_r.value);
  EXPECT_GT(fit->used, 5000);
  // Linear data: the r^2 terms are tested and left out.
  EXPECT_FALSE(fit->bias_quadratic_test.significant) << fit->bias_quadratic_test.lr_statistic;
  EXPECT_FALSE(fit->sigma_quadratic_test.significant) << fit->sigma_quadratic_test.lr_statistic;
  EXPECT_EQ(fit->noise.k_r2, 0.0);
  EXPECT_EQ(fit->noise.range_bias_quadratic, 0.0);
}

// Noise and bias growing like r^2, as a range read from the tag's apparent
// size has them: both terms are found, kept, and their intervals hold the
// truth, with the linear terms' still holding theirs.
TEST(ObservationCalibration, FitsRangeTermsQuadraticInRange) {
  Truth t;
  t.noise.k_r = 0.002;
  t.noise.k_r2 = 0.003;
  t.bias_slope = 0.004;
  t.bias_quadratic = -0.003;
  auto fit = fitObservationModel(draw(t, 40000, 17));
  ASSERT_TRUE(fit.isOk()) << fit.status().toString();
  EXPECT_TRUE(fit->bias_quadratic_test.significant) << fit->bias_quadratic_test.lr_statistic;
  EXPECT_TRUE(fit->sigma_quadratic_test.significant) << fit->sigma_quadratic_test.lr_statistic;
  expectInside(fit->range_bias_quadratic, t.bias_quadratic, "range_bias_quadratic");
  expectInside(fit->range_bias_slope, t.bias_slope, "range_bias_slope");
  expectInside(fit->range_bias0, 0.0, "range_bias0");
  expectInside(fit->k_r2, t.noise.k_r2, "k_r2");
  expectInside(fit->k_r, t.noise.k_r, "k_r");
  expectInside(fit->sigma_r0, t.noise.sigma_r0, "sigma_r0");
  EXPECT_DOUBLE_EQ(fit->noise.k_r2, fit->k_r2.value);
  EXPECT_DOUBLE_EQ(fit->noise.range_bias_quadratic, fit->range_bias_quadratic.value);
  // No r^3 in the truth: its test runs (the r^2 bias is kept) and leaves it out.
  EXPECT_EQ(fit->bias_cubic_test.term, "r^3");
  EXPECT_FALSE(fit->bias_cubic_test.significant) << fit->bias_cubic_test.lr_statistic;
  EXPECT_DOUBLE_EQ(fit->noise.range_bias_cubic, 0.0);
  // The viewing-angle test runs on top of the quadratic model: no effect here.
  ASSERT_EQ(fit->range_effects.size(), 1u);
  EXPECT_FALSE(fit->range_effects[0].significant) << fit->range_effects[0].lr_statistic;
}

// A bias with the next term of the expansion of r = fx s / p: the r^3 test
// keeps it, and the intervals hold all four coefficients.
TEST(ObservationCalibration, KeepsACubicRangeBiasWhereThereIsOne) {
  Truth t;  // a precise camera: over 0.3-3.5 m a cubic is nearly a quadratic
  t.noise.sigma_r0 = 0.002;
  t.noise.k_r = 0.001;
  t.noise.k_r2 = 0.001;
  t.bias_slope = 0.004;
  t.bias_quadratic = -0.003;
  t.bias_cubic = -0.001;
  auto fit = fitObservationModel(draw(t, 40000, 18));
  ASSERT_TRUE(fit.isOk()) << fit.status().toString();
  EXPECT_TRUE(fit->bias_quadratic_test.significant) << fit->bias_quadratic_test.lr_statistic;
  EXPECT_TRUE(fit->bias_cubic_test.significant) << fit->bias_cubic_test.lr_statistic;
  expectInside(fit->range_bias_cubic, t.bias_cubic, "range_bias_cubic");
  expectInside(fit->range_bias_quadratic, t.bias_quadratic, "range_bias_quadratic");
  expectInside(fit->range_bias_slope, t.bias_slope, "range_bias_slope");
  expectInside(fit->range_bias0, 0.0, "range_bias0");
  EXPECT_DOUBLE_EQ(fit->noise.range_bias_cubic, fit->range_bias_cubic.value);
  EXPECT_NEAR(fit->noise.bias(3.0)(0), (0.004 - 0.003 * 3.0 - 0.001 * 9.0) * 3.0, 0.002);
}

// A tag seen nearly face-on: its range is short by up to 1.2 sigma_r, the
// effect gone by 0.15 rad (the shape the simulator's detector shows). The
// fit finds it significant and its knots' intervals hold the truth; without
// the effect it is not significant and the model has no table.
TEST(ObservationCalibration, FitsTheRangeBiasByViewingAngle) {
  Truth t;
  t.noise.k_r2 = 0.003;
  t.bias_slope = 0.004;
  t.viewing.range_bias_by_viewing = {-1.2, -0.6, -0.15, 0.0};
  t.viewing.range_bias_viewing_step = 0.05;
  std::vector<ObservationSample> samples = draw(t, 40000, 19);
  for (size_t i = 0; i < samples.size(); ++i) samples[i].landmark = static_cast<int>(i % 20);
  auto fit = fitObservationModel(samples);
  ASSERT_TRUE(fit.isOk()) << fit.status().toString();
  EXPECT_TRUE(fit->viewing_bias_significant) << fit->viewing_bias_max_z << " vs " << fit->viewing_bias_threshold;
  ASSERT_GE(fit->range_bias_by_viewing.size(), 10u);
  for (size_t k = 0; k < fit->range_bias_by_viewing.size(); ++k) {
    const double psi = 0.05 * static_cast<double>(k);
    if (fit->range_bias_by_viewing_samples[k] < 200) continue;
    expectInside(fit->range_bias_by_viewing[k], t.viewing.viewingBias(psi), ("knot " + std::to_string(k)).c_str());
  }
  EXPECT_NEAR(fit->noise.viewingBias(0.0), -1.2, 0.3);
  EXPECT_NEAR(fit->noise.viewingBias(0.5), 0.0, 0.2);
  expectInside(fit->range_bias_slope, t.bias_slope, "range_bias_slope");

  Truth none = t;
  none.viewing.range_bias_by_viewing.clear();
  samples = draw(none, 40000, 20);
  for (size_t i = 0; i < samples.size(); ++i) samples[i].landmark = static_cast<int>(i % 20);
  auto flat = fitObservationModel(samples);
  ASSERT_TRUE(flat.isOk()) << flat.status().toString();
  EXPECT_FALSE(flat->viewing_bias_significant) << flat->viewing_bias_max_z << " vs " << flat->viewing_bias_threshold;
  EXPECT_TRUE(flat->noise.range_bias_by_viewing.empty());
}

// The envelope needs misses beyond it: 4000 candidates of 0.16 m tags from
// `beyond` to 8 m, not detected.
void addMissesBeyond(double beyond, mptp::Random& rng, std::vector<ObservationSample>* out) {
  for (int k = 0; k < 4000; ++k) {
    ObservationSample s;
    s.tag_size = 0.16;
    s.range = rng.uniform(beyond, 8.0);
    s.bearing = rng.uniform(-0.3, 0.3);
    s.viewing_angle = rng.uniform(-0.8, 0.8);
    out->push_back(s);
  }
}

// A detected 0.16 m tag (landmark index `landmark`) at a range drawn from
// [range_lo, 3] m, bearing from +-0.3 rad, viewing angle from +-max_viewing.
ObservationSample detectedView(double range_lo, double max_viewing, int landmark, mptp::Random& rng) {
  ObservationSample s;
  s.tag_size = 0.16;
  s.range = rng.uniform(range_lo, 3.0);
  s.bearing = rng.uniform(-0.3, 0.3);
  s.viewing_angle = rng.uniform(-max_viewing, max_viewing);
  s.landmark = landmark;
  s.detected = true;
  return s;
}

// Stops of two frames: each frame's error is a part shared by the frames at
// that geometry plus a part of its own. The repeat pairs' correlation holds
// the shared fraction, and the per-frame sigma the own part's; with frames
// that share nothing, the interval holds 0.
std::vector<ObservationSample> drawRepeats(double shared_fraction, int stops, std::uint64_t seed) {
  const ObservationNoise q{0.01, 0.015, 0.004};
  mptp::Random rng(seed);
  std::vector<ObservationSample> out;
  for (int k = 0; k < stops; ++k) {
    ObservationSample s = detectedView(0.5, 0.8, k % 7, rng);
    const double sr = q.sigmaRange(s.range);
    const double shared_r = std::sqrt(shared_fraction) * sr * rng.normal();
    const double shared_phi = std::sqrt(shared_fraction) * q.sigma_phi * rng.normal();
    for (int f = 0; f < 2; ++f) {
      ObservationSample x = s;
      x.time = 10.0 * k + f;
      x.measured_range = s.range + shared_r + std::sqrt(1.0 - shared_fraction) * sr * rng.normal();
      x.measured_bearing = s.bearing + shared_phi + std::sqrt(1.0 - shared_fraction) * q.sigma_phi * rng.normal();
      out.push_back(x);
    }
  }
  addMissesBeyond(3.5, rng, &out);
  return out;
}

TEST(ObservationCalibration, RepeatPairsMeasureTheSharedPartOfTheError) {
  auto shared = fitObservationModel(drawRepeats(0.7, 6000, 21));
  ASSERT_TRUE(shared.isOk()) << shared.status().toString();
  const RepeatCorrelation& rc = shared->repeats;
  EXPECT_GT(rc.pairs, 5000);
  expectInside(rc.range, 0.7, "range correlation");
  expectInside(rc.bearing, 0.7, "bearing correlation");
  // The own part: sqrt(0.3) of Q's sigmas.
  expectInside(rc.frame_sigma_phi, std::sqrt(0.3) * 0.004, "frame_sigma_phi");
  expectInside(rc.frame_k_r, std::sqrt(0.3) * 0.015, "frame_k_r");
  expectInside(rc.frame_sigma_r0, std::sqrt(0.3) * 0.01, "frame_sigma_r0");
  // By displacement: the repeats are in the first bin, with its correlation;
  // the next stop's frame (10 s later) is no pair.
  ASSERT_FALSE(rc.by_displacement.empty());
  EXPECT_EQ(rc.by_displacement.front().pairs, rc.pairs);
  EXPECT_NEAR(rc.by_displacement.front().range, rc.range.value, 1e-12);

  auto white = fitObservationModel(drawRepeats(0.0, 6000, 22));
  ASSERT_TRUE(white.isOk()) << white.status().toString();
  expectInside(white->repeats.range, 0.0, "range correlation");
  expectInside(white->repeats.bearing, 0.0, "bearing correlation");

  // Two runs pooled, at the same times and tags (as --recording twice):
  // pairs are taken within each run, so both runs' repeats count.
  auto run0 = drawRepeats(0.7, 3000, 24), run1 = drawRepeats(0.7, 3000, 25);
  for (auto& x : run1) x.run = 1;
  run0.insert(run0.end(), run1.begin(), run1.end());
  auto pooled = fitObservationModel(run0);
  ASSERT_TRUE(pooled.isOk()) << pooled.status().toString();
  // (Mixed up, the runs' frames at equal times would interleave and break
  // every pair: none would be found.)
  EXPECT_GT(pooled->repeats.pairs, 5000);
  expectInside(pooled->repeats.range, 0.7, "pooled range correlation");

  // Frames of unknown tags are no pairs.
  auto samples = drawRepeats(0.7, 500, 23);
  for (auto& x : samples) x.landmark = -1;
  auto unknown = fitObservationModel(samples);
  ASSERT_TRUE(unknown.isOk()) << unknown.status().toString();
  EXPECT_EQ(unknown->repeats.pairs, 0);
}

// Pairs of views of one tag at a known view distance d, their errors
// correlated rho0 exp(-d / L): the fit's intervals hold rho0 and L.
TEST(ObservationCalibration, FitsHowTheSharingFadesWithTheView) {
  const ObservationNoise q{0.01, 0.015, 0.004};
  const double rho0 = 0.8, length = 0.3;
  mptp::Random rng(31);
  std::vector<ObservationSample> samples;
  for (int k = 0; k < 4000; ++k) {
    ObservationSample a = detectedView(1.0, 0.7, k % 5, rng);
    a.time = 10.0 * k;
    ObservationSample b = a;  // moved by up to about 1 m
    b.range = a.range + rng.uniform(-0.5, 0.5);
    b.bearing = a.bearing + rng.uniform(-0.1, 0.1);
    b.viewing_angle = a.viewing_angle + rng.uniform(-0.2, 0.2);
    b.time = a.time + 1.0;
    const double d = viewDistance(a.range, a.bearing, a.viewing_angle, b.range, b.bearing, b.viewing_angle);
    const double c = rho0 * std::exp(-d / length);
    for (int quantity = 0; quantity < 2; ++quantity) {
      const double u = rng.normal(), w = rng.normal();
      const double ea = u, eb = c * u + std::sqrt(1.0 - c * c) * w;
      if (quantity == 0) {
        a.measured_range = a.range + q.sigmaRange(a.range) * ea;
        b.measured_range = b.range + q.sigmaRange(b.range) * eb;
      } else {
        a.measured_bearing = a.bearing + q.sigma_phi * ea;
        b.measured_bearing = b.bearing + q.sigma_phi * eb;
      }
    }
    samples.push_back(a);
    samples.push_back(b);
  }
  addMissesBeyond(3.6, rng, &samples);
  auto fit = fitObservationModel(samples);
  ASSERT_TRUE(fit.isOk()) << fit.status().toString();
  const RepeatCorrelation& rc = fit->repeats;
  EXPECT_GT(rc.pairs_fitted, 3000);
  expectInside(rc.range_length, length, "range correlation length");
  expectInside(rc.bearing_length, length, "bearing correlation length");
  expectInside(rc.range_rho0, rho0, "range rho0");
  expectInside(rc.bearing_rho0, rho0, "bearing rho0");
  EXPECT_FALSE(rc.range_length_censored);
  // Informative: the interval is narrower than a factor of 2 either way.
  EXPECT_GT(rc.range_length.lower, 0.5 * length);
  EXPECT_LT(rc.range_length.upper, 2.0 * length);
}

// The error as a field over the views of each tag: a Gaussian with
// covariance sum_k a_k exp(-d / L_k) in the view distance d (positive
// definite: d is a Euclidean distance between views), two components per
// quantity plus a white rest, drawn for clusters of frames (repeats, then
// 3 mm to 0.3 m away) at random views of 20 tags in each of two runs. The
// fit over every pair of a tag's detections recovers each fraction and
// length within its 99.9 % jackknife interval, and the model the EKF reads
// carries them.
TEST(ObservationCalibration, FitsTheFastAndSlowSharedComponents) {
  const ObservationNoise q{0.01, 0.015, 0.004};
  const SharedError range_true[2] = {{0.5, 0.02}, {0.3, 0.5}};
  const SharedError bearing_true[2] = {{0.6, 0.005}, {0.25, 0.3}};
  mptp::Random rng(41);
  std::vector<ObservationSample> samples;
  const double steps[] = {0.0, 0.0, 0.003, 0.01, 0.03, 0.1, 0.3};
  for (int run = 0; run < 2; ++run)
    for (int tag = 0; tag < 20; ++tag) {
      std::vector<ObservationSample> views;
      for (int c = 0; c < 50; ++c) {
        // A robot pose in the tag's frame (x along its normal) and a heading.
        const double r0 = rng.uniform(1.0, 3.0), psi0 = rng.uniform(-0.7, 0.7);
        const double heading = mptp::kPi + psi0 + rng.uniform(-0.3, 0.3);  // roughly facing the tag
        const double dir = rng.uniform(-mptp::kPi, mptp::kPi);
        for (double step : steps) {
          const Eigen::Vector2d p(r0 * std::cos(psi0) + step * std::cos(dir), r0 * std::sin(psi0) + step * std::sin(dir));
          ObservationSample s;
          s.tag_size = 0.16;
          s.range = p.norm();
          s.viewing_angle = std::atan2(p.y(), p.x());
          s.bearing = mptp::wrapAngle(std::atan2(-p.y(), -p.x()) - heading);
          s.landmark = tag;
          s.run = run;
          s.time = static_cast<double>(views.size());
          s.detected = true;
          views.push_back(s);
        }
      }
      const int n = static_cast<int>(views.size());
      for (int quantity = 0; quantity < 2; ++quantity) {
        const SharedError* comp = quantity == 0 ? range_true : bearing_true;
        Eigen::MatrixXd c(n, n);
        for (int i = 0; i < n; ++i)
          for (int j = 0; j < n; ++j) {
            const double d = viewDistance(views[i].range, views[i].bearing, views[i].viewing_angle, views[j].range,
                                          views[j].bearing, views[j].viewing_angle);
            c(i, j) = comp[0].fraction * std::exp(-d / comp[0].length) +
                      comp[1].fraction * std::exp(-d / comp[1].length) +
                      (i == j ? 1.0 - comp[0].fraction - comp[1].fraction : 0.0);
          }
        const Eigen::MatrixXd l = c.llt().matrixL();
        Eigen::VectorXd w(n);
        for (int i = 0; i < n; ++i) w(i) = rng.normal();
        const Eigen::VectorXd e = l * w;
        for (int i = 0; i < n; ++i) {
          if (quantity == 0)
            views[i].measured_range = views[i].range + q.sigmaRange(views[i].range) * e(i);
          else
            views[i].measured_bearing = views[i].bearing + q.sigma_phi * e(i);
        }
      }
      samples.insert(samples.end(), views.begin(), views.end());
    }
  addMissesBeyond(3.6, rng, &samples);
  auto fit = fitObservationModel(samples);
  ASSERT_TRUE(fit.isOk()) << fit.status().toString();
  const RepeatCorrelation& rc = fit->repeats;
  EXPECT_EQ(rc.range_shared.groups, 40);
  for (const auto* f : {&rc.range_shared, &rc.bearing_shared})
    std::printf("%s: fast %.3f [%.3f, %.3f] L %.4f [%.4f, %.4f] m, slow %.3f [%.3f, %.3f] L %.3f [%.3f, %.3f] m\n",
                f == &rc.range_shared ? "range" : "bearing", f->fraction[0].value, f->fraction[0].lower,
                f->fraction[0].upper, f->length[0].value, f->length[0].lower, f->length[0].upper,
                f->fraction[1].value, f->fraction[1].lower, f->fraction[1].upper, f->length[1].value,
                f->length[1].lower, f->length[1].upper);
  for (int k = 0; k < 2; ++k) {
    const char* which = k == 0 ? "fast" : "slow";
    expectInside(rc.range_shared.fraction[k], range_true[k].fraction, (std::string("range fraction ") + which).c_str());
    expectInside(rc.range_shared.length[k], range_true[k].length, (std::string("range length ") + which).c_str());
    expectInside(rc.bearing_shared.fraction[k], bearing_true[k].fraction,
                 (std::string("bearing fraction ") + which).c_str());
    expectInside(rc.bearing_shared.length[k], bearing_true[k].length,
                 (std::string("bearing length ") + which).c_str());
    // Informative: each length's interval within a factor of 3 of it.
    EXPECT_GT(rc.range_shared.length[k].lower, range_true[k].length / 3.0) << which;
    EXPECT_LT(rc.range_shared.length[k].upper, range_true[k].length * 3.0) << which;
    EXPECT_DOUBLE_EQ(fit->noise.range_shared[k].fraction, rc.range_shared.fraction[k].value);
    EXPECT_DOUBLE_EQ(fit->noise.bearing_shared[k].length, rc.bearing_shared.length[k].value);
  }
  // The binned correlation starts at the repeats' (d = 0: a sum of 0.8 and 0.85).
  ASSERT_FALSE(rc.by_view_distance.empty());
  EXPECT_NEAR(rc.by_view_distance.front().range, 0.8, 0.1);
  EXPECT_NEAR(rc.by_view_distance.front().bearing, 0.85, 0.1);
}

TEST(ObservationCalibration, FindsTheDetectionEnvelopeToWithinOneBin) {
  const Truth t;
  ObservationFitOptions o;
  auto fit = fitObservationModel(draw(t, 40000, 8), o);
  ASSERT_TRUE(fit.isOk()) << fit.status().toString();
  ASSERT_EQ(fit->envelopes.size(), 1u);
  const DetectionEnvelope& e = fit->envelopes[0];
  EXPECT_NEAR(e.limits.range_max, t.limits.range_max, o.range_bin);
  EXPECT_NEAR(e.limits.range_min, t.limits.range_min, o.range_bin);
  EXPECT_NEAR(e.limits.max_viewing_angle, t.limits.max_viewing_angle, o.angle_bin);
  EXPECT_NEAR(e.limits.fov, t.limits.fov, 2.0 * o.bearing_bin);
  EXPECT_DOUBLE_EQ(e.limits.tag_size, t.limits.tag_size);
  // The data went beyond every limit: none is censored.
  EXPECT_FALSE(e.range_max_censored);
  EXPECT_FALSE(e.range_min_censored);
  EXPECT_FALSE(e.fov_censored);
  EXPECT_FALSE(e.viewing_angle_censored);
  // Inside, the stated rate holds; outside it does not.
  EXPECT_GE(e.rate_inside.value, o.detection_rate);
  EXPECT_LT(e.rate_outside.value, o.detection_rate);
  EXPECT_FALSE(fit->cells.empty());
}

TEST(ObservationCalibration, AnEnvelopeTheDataNeverLeaveIsCensored) {
  Truth t;
  ObservationFitOptions o;
  auto samples = draw(t, 20000, 9);
  std::vector<ObservationSample> near;
  for (const auto& s : samples)
    if (s.range / std::cos(s.viewing_angle) < 2.5) near.push_back(s);  // never out to range_max cos(psi)
  auto fit = fitObservationModel(near, o);
  ASSERT_TRUE(fit.isOk()) << fit.status().toString();
  EXPECT_TRUE(fit->envelopes[0].range_max_censored);
  EXPECT_LE(fit->envelopes[0].limits.range_max, 2.5 + o.range_bin);
}

TEST(ObservationCalibration, ReportsARangeBiasOfItsSize) {
  Truth t;
  t.bias_slope = -0.02;  // 2 cm short per metre
  auto fit = fitObservationModel(draw(t, 40000, 10));
  ASSERT_TRUE(fit.isOk()) << fit.status().toString();
  expectInside(fit->range_bias_slope, t.bias_slope, "range_bias_slope");
  EXPECT_TRUE(fit->range_bias_slope.excludesZero());
  // Removing the bias leaves the noise where it was.
  expectInside(fit->k_r, t.noise.k_r, "k_r");
}

TEST(ObservationCalibration, TestsTheViewingAngleEffect) {
  Truth t;
  auto plain = fitObservationModel(draw(t, 40000, 11));
  ASSERT_TRUE(plain.isOk());
  ASSERT_EQ(plain->range_effects.size(), 1u);
  EXPECT_FALSE(plain->range_effects[0].significant) << plain->range_effects[0].lr_statistic;
  ASSERT_EQ(plain->bearing_effects.size(), 2u);
  for (const NoiseEffect& e : plain->bearing_effects) EXPECT_FALSE(e.significant) << e.term;
  t.foreshortening = 0.03;
  auto steep = fitObservationModel(draw(t, 40000, 11));
  ASSERT_TRUE(steep.isOk());
  EXPECT_TRUE(steep->range_effects[0].significant) << steep->range_effects[0].lr_statistic;
  expectInside(steep->range_effects[0].coefficient, t.foreshortening, "foreshortening");
  // Noisier face-on than foreshortened: a negative effect, also found.
  // (sigma = 0.01 + r (0.015 - 0.01 (sec psi - 1)) stays > 0 inside the
  // envelope: sec(1 rad) - 1 = 0.85.)
  t.foreshortening = -0.01;
  auto frontal = fitObservationModel(draw(t, 40000, 11));
  ASSERT_TRUE(frontal.isOk());
  EXPECT_TRUE(frontal->range_effects[0].significant) << frontal->range_effects[0].lr_statistic;
  expectInside(frontal->range_effects[0].coefficient, t.foreshortening, "face-on effect");
  EXPECT_LT(frontal->range_effects[0].coefficient.upper, 0.0);
  // A bearing noise growing with distance is found as the "r" effect.
  Truth far;
  far.bearing_growth = 0.002;
  auto growing = fitObservationModel(draw(far, 40000, 12));
  ASSERT_TRUE(growing.isOk());
  ASSERT_EQ(growing->bearing_effects[0].term, "r");
  EXPECT_TRUE(growing->bearing_effects[0].significant) << growing->bearing_effects[0].lr_statistic;
  expectInside(growing->bearing_effects[0].coefficient, far.bearing_growth, "bearing growth");
}

TEST(ObservationCalibration, GivesEachTagSizeItsOwnEnvelope) {
  Truth small, large;
  large.limits.tag_size = 0.32;
  large.limits.range_max = 7.0;  // twice the size, twice the range
  auto samples = draw(small, 30000, 12);
  const auto more = draw(large, 30000, 13);
  samples.insert(samples.end(), more.begin(), more.end());
  ObservationFitOptions o;
  auto fit = fitObservationModel(samples, o);
  ASSERT_TRUE(fit.isOk()) << fit.status().toString();
  ASSERT_EQ(fit->envelopes.size(), 2u);
  EXPECT_DOUBLE_EQ(fit->envelopes[0].tag_size, 0.16);
  EXPECT_DOUBLE_EQ(fit->envelopes[1].tag_size, 0.32);
  EXPECT_NEAR(fit->envelopes[0].limits.range_max, 3.5, o.range_bin);
  EXPECT_NEAR(fit->envelopes[1].limits.range_max, 7.0, o.range_bin);
  EXPECT_TRUE(fit->undetermined.empty());
}

// A tag size that was never detected (here: mounted where the routine never
// came close) cannot place its envelope: it is listed as undetermined and the
// other size's fit stands, the same as without it.
TEST(ObservationCalibration, ATagSizeNeverDetectedIsLeftOutAndNamed) {
  Truth t, unseen;
  unseen.limits.tag_size = 0.08;
  auto samples = draw(t, 30000, 12);
  const auto alone = fitObservationModel(samples);
  ASSERT_TRUE(alone.isOk()) << alone.status().toString();
  auto other = draw(unseen, 3000, 18);
  for (auto& s : other) s.detected = false;
  samples.insert(samples.end(), other.begin(), other.end());
  auto fit = fitObservationModel(samples);
  ASSERT_TRUE(fit.isOk()) << fit.status().toString();
  ASSERT_EQ(fit->envelopes.size(), 1u);
  EXPECT_DOUBLE_EQ(fit->envelopes[0].tag_size, 0.16);
  ASSERT_EQ(fit->undetermined.size(), 1u);
  EXPECT_DOUBLE_EQ(fit->undetermined[0].first, 0.08);
  EXPECT_NE(fit->undetermined[0].second.find("no detection"), std::string::npos) << fit->undetermined[0].second;
  EXPECT_DOUBLE_EQ(fit->sigma_phi.value, alone->sigma_phi.value);
  EXPECT_DOUBLE_EQ(fit->envelopes[0].limits.range_max, alone->envelopes[0].limits.range_max);
}

TEST(ObservationCalibration, DataThatCannotFitAreInputErrorsThatSayWhy) {
  EXPECT_EQ(fitObservationModel({}).status().code(), StatusCode::kInputError);
  Truth t;
  auto samples = draw(t, 2000, 14);
  for (auto& s : samples) s.detected = false;
  auto none = fitObservationModel(samples);
  ASSERT_FALSE(none.isOk());
  EXPECT_NE(none.status().message().find("no detections"), std::string::npos) << none.status().message();

  samples = draw(t, 2000, 15);
  samples[17].range = std::nan("");
  auto bad = fitObservationModel(samples);
  ASSERT_FALSE(bad.isOk());
  EXPECT_NE(bad.status().message().find("sample 17"), std::string::npos) << bad.status().message();

  samples = draw(t, 2000, 16);
  samples[3].tag_size = 0.0;
  auto size = fitObservationModel(samples);
  ASSERT_FALSE(size.isOk());
  EXPECT_NE(size.status().message().find("tag_size"), std::string::npos);

  ObservationFitOptions o;
  o.detection_rate = 1.5;
  EXPECT_EQ(fitObservationModel(draw(t, 2000, 17), o).status().code(), StatusCode::kInputError);
}

}  // namespace
}  // namespace belief
}  // namespace mptp
