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

}  // namespace mptp

#endif  // MPTP_COMMON_RANDOM_H
