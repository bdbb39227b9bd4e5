/**
 * @file draws.h
 * @brief drawnLastFirst(f0, f1, ...): the vector (f0(), f1(), ...) with its
 *        last element evaluated first, for the tests' multi-value random
 *        draws. C++ leaves the order of a call's arguments unspecified (g++
 *        right to left, clang left to right); this fixes g++'s order, so that
 *        a test sees the same random stream under both (common/random.h,
 *        drawLastFirst).
 */
#ifndef MPTP_TEST_UNIT_DRAWS_H
#define MPTP_TEST_UNIT_DRAWS_H

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <functional>

namespace mptp {

template <typename... F>
Eigen::Matrix<double, static_cast<int>(sizeof...(F)), 1> drawnLastFirst(F&&... f) {
  const std::array<std::function<double()>, sizeof...(F)> fs{std::function<double()>(f)...};
  Eigen::Matrix<double, static_cast<int>(sizeof...(F)), 1> v;
  for (std::size_t k = sizeof...(F); k-- > 0;) v(static_cast<Eigen::Index>(k)) = fs[k]();
  return v;
}

}  // namespace mptp

#endif  // MPTP_TEST_UNIT_DRAWS_H
