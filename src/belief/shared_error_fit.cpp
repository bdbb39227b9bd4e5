// The shared frame errors' fit (shared_error_fit.h).
#include "shared_error_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace mptp {
namespace belief {
namespace {

constexpr int kSharedBins = 22;  // [0, 1e-4), 20 log bins of a quarter decade to 10 m, [10 m, inf)

double sharedBinEdge(int b) {
  if (b <= 0) return 0.0;
  if (b >= kSharedBins) return std::numeric_limits<double>::infinity();
  return 1e-4 * std::pow(10.0, 0.25 * (b - 1));
}

int sharedBin(double d) {
  if (d < 1e-4) return 0;
  const int b = 1 + static_cast<int>(std::floor(4.0 * std::log10(d / 1e-4)));
  return std::min(b, kSharedBins - 1);
}

/// Per-bin sums: pairs, distinct frames, sum d, and the products of range (0)
/// and bearing (1) errors e_a e_b, e_a^2, e_b^2.
struct SharedSums {
  double pairs = 0.0, frames = 0.0, d = 0.0;
  double ab[2] = {0.0, 0.0}, aa[2] = {0.0, 0.0}, bb[2] = {0.0, 0.0};
  void add(const SharedSums& o, double sign) {
    pairs += sign * o.pairs;
    frames += sign * o.frames;
    d += sign * o.d;
    for (int k = 0; k < 2; ++k) {
      ab[k] += sign * o.ab[k];
      aa[k] += sign * o.aa[k];
      bb[k] += sign * o.bb[k];
    }
  }
};
using SharedBins = std::array<SharedSums, kSharedBins>;

struct TwoComponents {
  double a[2] = {0.0, 0.0};
  double log_l[2] = {0.0, 0.0};
  double sse = std::numeric_limits<double>::infinity();
};

/// The binned points (mean d, correlation, weight) of quantity k.
std::vector<std::array<double, 3>> sharedPoints(const SharedBins& bins, int k) {
  std::vector<std::array<double, 3>> p;
  for (const SharedSums& s : bins) {
    if (s.pairs < 20.0 || !(s.aa[k] > 0.0) || !(s.bb[k] > 0.0)) continue;
    p.push_back({s.d / s.pairs, s.ab[k] / std::sqrt(s.aa[k] * s.bb[k]), s.frames});
  }
  return p;
}

/// Weighted least squares of a0 e^{-d/L0} + a1 e^{-d/L1} for fixed lengths,
/// a >= 0, a0 + a1 <= 0.999 (active sets of the two-variable problem).
TwoComponents fitAmplitudes(const std::vector<std::array<double, 3>>& p, double log_l0, double log_l1) {
  const double l0 = std::exp(log_l0), l1 = std::exp(log_l1);
  double g00 = 0.0, g01 = 0.0, g11 = 0.0, c0 = 0.0, c1 = 0.0, yy = 0.0;
  for (const auto& [d, y, w] : p) {
    const double f0 = std::exp(-d / l0), f1 = std::exp(-d / l1);
    g00 += w * f0 * f0, g01 += w * f0 * f1, g11 += w * f1 * f1;
    c0 += w * f0 * y, c1 += w * f1 * y, yy += w * y * y;
  }
  auto sse = [&](double a0, double a1) {
    return yy - 2.0 * (a0 * c0 + a1 * c1) + a0 * a0 * g00 + 2.0 * a0 * a1 * g01 + a1 * a1 * g11;
  };
  constexpr double kMax = 0.999;
  std::vector<std::pair<double, double>> candidates = {{0.0, 0.0}};
  const double det = g00 * g11 - g01 * g01;
  if (det > 1e-12 * g00 * g11) candidates.push_back({(c0 * g11 - c1 * g01) / det, (c1 * g00 - c0 * g01) / det});
  if (g00 > 0.0) candidates.push_back({c0 / g00, 0.0});
  if (g11 > 0.0) candidates.push_back({0.0, c1 / g11});
  // On the edge a0 + a1 = kMax: a0 = kMax - a1.
  const double e = g00 - 2.0 * g01 + g11;
  if (e > 0.0) {
    const double a1 = (c1 - c0 + kMax * (g00 - g01)) / e;
    candidates.push_back({kMax - a1, a1});
  }
  candidates.push_back({kMax, 0.0});
  candidates.push_back({0.0, kMax});
  TwoComponents best;
  best.log_l[0] = log_l0;
  best.log_l[1] = log_l1;
  for (auto [a0, a1] : candidates) {
    a0 = std::clamp(a0, 0.0, kMax);
    a1 = std::clamp(a1, 0.0, kMax - a0);
    const double s = sse(a0, a1);
    if (s < best.sse) {
      best.sse = s;
      best.a[0] = a0;
      best.a[1] = a1;
    }
  }
  return best;
}

/// The lengths by a grid over log L (1e-4 m to 20 m), then a pattern search
/// from there (or from `start` alone, for the jackknife's replicates).
TwoComponents fitTwoComponents(const std::vector<std::array<double, 3>>& p, const TwoComponents* start) {
  const double lo = std::log(1e-4), hi = std::log(20.0);
  constexpr int kGrid = 48;
  const double step0 = (hi - lo) / (kGrid - 1);
  TwoComponents best;
  if (start) {
    best = fitAmplitudes(p, start->log_l[0], start->log_l[1]);
  } else {
    for (int i = 0; i < kGrid; ++i)
      for (int j = i; j < kGrid; ++j) {
        const TwoComponents c = fitAmplitudes(p, lo + i * step0, lo + j * step0);
        if (c.sse < best.sse) best = c;
      }
  }
  for (double step = step0; step > 1e-4; step *= 0.5) {
    bool moved = true;
    while (moved) {
      moved = false;
      for (int k = 0; k < 2; ++k)
        for (double sign : {-1.0, 1.0}) {
          double l[2] = {best.log_l[0], best.log_l[1]};
          l[k] = std::clamp(l[k] + sign * step, lo, hi);
          if (l[0] > l[1]) continue;
          const TwoComponents c = fitAmplitudes(p, l[0], l[1]);
          if (c.sse < best.sse - 1e-15) {
            best = c;
            moved = true;
          }
        }
    }
  }
  return best;
}

}  // namespace

void fitSharedError(const std::vector<SharedView>& views, double z, RepeatCorrelation* rc) {
  std::vector<SharedBins> per_group;
  SharedBins total{};
  long long pairs = 0;
  constexpr size_t kMaxViews = 2500;  // per group; more are thinned evenly (pairs grow as n^2)
  for (size_t begin = 0; begin < views.size();) {
    size_t end = begin;
    while (end < views.size() && views[end].group == views[begin].group) ++end;
    const size_t stride = (end - begin + kMaxViews - 1) / kMaxViews;
    std::vector<size_t> idx;
    for (size_t i = begin; i < end; i += stride) idx.push_back(i);
    SharedBins bins{};
    std::vector<uint32_t> in_bin(idx.size(), 0u);
    for (size_t i = 0; i < idx.size(); ++i) {
      const SharedView& a = views[idx[i]];
      for (size_t j = i + 1; j < idx.size(); ++j) {
        const SharedView& b = views[idx[j]];
        const double d = viewDistance(a.range, a.bearing, a.viewing, b.range, b.bearing, b.viewing);
        const int k = sharedBin(d);
        SharedSums& s = bins[k];
        s.pairs += 1.0;
        s.d += d;
        s.ab[0] += a.e_range * b.e_range, s.aa[0] += a.e_range * a.e_range, s.bb[0] += b.e_range * b.e_range;
        s.ab[1] += a.e_bearing * b.e_bearing, s.aa[1] += a.e_bearing * a.e_bearing,
            s.bb[1] += b.e_bearing * b.e_bearing;
        in_bin[i] |= 1u << k;
        in_bin[j] |= 1u << k;
      }
    }
    for (size_t i = 0; i < idx.size(); ++i)
      for (int k = 0; k < kSharedBins; ++k)
        if (in_bin[i] & (1u << k)) bins[k].frames += 1.0;
    for (int k = 0; k < kSharedBins; ++k) {
      total[k].add(bins[k], 1.0);
      pairs += static_cast<long long>(bins[k].pairs);
    }
    per_group.push_back(bins);
    begin = end;
  }
  rc->by_view_distance.clear();
  for (int k = 0; k < kSharedBins; ++k) {
    RepeatCorrelation::Bin b{sharedBinEdge(k), sharedBinEdge(k + 1), static_cast<int>(total[k].pairs), 0.0, 0.0};
    if (total[k].pairs >= 20.0) {
      b.range = total[k].ab[0] / std::sqrt(total[k].aa[0] * total[k].bb[0]);
      b.bearing = total[k].ab[1] / std::sqrt(total[k].aa[1] * total[k].bb[1]);
    }
    rc->by_view_distance.push_back(b);
  }
  const int groups = static_cast<int>(per_group.size());
  for (int q = 0; q < 2; ++q) {
    RepeatCorrelation::SharedFit& out = q == 0 ? rc->range_shared : rc->bearing_shared;
    out = RepeatCorrelation::SharedFit{};
    out.groups = groups;
    out.pairs = pairs;
    const std::vector<std::array<double, 3>> points = sharedPoints(total, q);
    if (groups < 2 || points.size() < 4) {
      out.groups = 0;
      continue;
    }
    const TwoComponents full = fitTwoComponents(points, nullptr);
    double wsum = 0.0;
    for (const auto& pt : points) wsum += pt[2];
    out.rms_residual = std::sqrt(std::max(0.0, full.sse) / wsum);
    // Delete-one jackknife over the groups.
    std::vector<std::array<double, 4>> reps;
    for (int g = 0; g < groups; ++g) {
      SharedBins minus = total;
      for (int k = 0; k < kSharedBins; ++k) minus[k].add(per_group[g][k], -1.0);
      const std::vector<std::array<double, 3>> p = sharedPoints(minus, q);
      if (p.size() < 4) continue;
      const TwoComponents c = fitTwoComponents(p, &full);
      reps.push_back({c.a[0], c.a[1], c.log_l[0], c.log_l[1]});
    }
    const double m = static_cast<double>(reps.size());
    double se[4] = {0.0, 0.0, 0.0, 0.0};
    if (m >= 2.0) {
      for (int k = 0; k < 4; ++k) {
        double mean = 0.0, ss = 0.0;
        for (const auto& rp : reps) mean += rp[k] / m;
        for (const auto& rp : reps) ss += (rp[k] - mean) * (rp[k] - mean);
        se[k] = std::sqrt((m - 1.0) / m * ss);
      }
    }
    for (int c = 0; c < 2; ++c) {
      out.fraction[c] = Estimate{full.a[c], se[c], std::max(0.0, full.a[c] - z * se[c]),
                                 std::min(1.0, full.a[c] + z * se[c])};
      const double l = std::exp(full.log_l[c]);
      out.length[c] = Estimate{l, l * se[2 + c], std::exp(full.log_l[c] - z * se[2 + c]),
                               std::exp(full.log_l[c] + z * se[2 + c])};
    }
  }
}

}  // namespace belief
}  // namespace mptp
