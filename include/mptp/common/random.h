/**
 * @file random.h
 * @brief Seeded, reproducible random numbers for Monte Carlo simulation of the
 *        motion and observation models (DESIGN.md §4: randomness is seeded).
 *
 * The normal sampler is implemented here (Marsaglia's polar method on top of
 * std::mt19937_64, whose output sequence the C++ standard fixes) rather than with
 * std::normal_distribution, whose algorithm differs between standard libraries;
 * so a seed gives the same samples with libstdc++ and libc++.
 */
#ifndef MPTP_COMMON_RANDOM_H
#define MPTP_COMMON_RANDOM_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>

namespace mptp {

/// @brief A seeded std::mt19937_64 with uniform and normal samplers.
class Random {
 public:
  /// @brief Creates a generator whose whole output is determined by `seed`.
  explicit Random(std::uint64_t seed);

  /// @brief The seed this generator was created with (report it with results).
  std::uint64_t seed() const { return seed_; }

  /// @brief Uniform sample in [0, 1) with 53 random bits.
  double uniform();

  /// @brief Uniform sample in [lo, hi).
  double uniform(double lo, double hi);

  /// @brief Standard normal sample N(0, 1).
  double normal();

  /// @brief Normal sample N(mean, stddev^2); stddev = 0 returns mean exactly.
  double normal(double mean, double stddev);

  /// @brief The underlying engine, for std distributions not provided here.
  std::mt19937_64& engine() { return engine_; }

 private:
  std::uint64_t seed_;
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

/**
 * @brief N values from `draw(i)`, element N-1 drawn first and element 0 last.
 *
 * The order of a call's arguments is unspecified in C++: g++ evaluates
 * Vector3d(rng.normal(), rng.normal(), rng.normal()) right to left, clang
 * left to right, so the same seed gave different roadmaps and noise under
 * the two compilers. Every multi-value draw goes through this function
 * instead, in g++'s order, so that results recorded with g++ stay the same
 * and a seed gives the same plan with either compiler.
 */
template <std::size_t N, typename Draw>
std::array<double, N> drawLastFirst(Draw&& draw) {
  std::array<double, N> out{};
  for (std::size_t k = N; k-- > 0;) out[k] = draw(k);
  return out;
}

}  // namespace mptp

#endif  // MPTP_COMMON_RANDOM_H
