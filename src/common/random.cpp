#include "mptp/common/random.h"

#include <cmath>

namespace mptp {

Random::Random(std::uint64_t seed) : seed_(seed), engine_(seed) {}

double Random::uniform() {
  // Top 53 bits of a 64-bit draw, scaled to [0, 1).
  return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0);
}

double Random::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

double Random::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Marsaglia polar method: two independent N(0,1) per accepted pair.
  double u = 0.0;
  double v = 0.0;
  double s = 0.0;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double m = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * m;
  has_spare_ = true;
  return u * m;
}

double Random::normal(double mean, double stddev) {
  if (stddev == 0.0) return mean;
  return mean + stddev * normal();
}

}  // namespace mptp
