/**
 * @file angles.h
 * @brief Angles (REP-103: radians): the one wrapAngle of the project, and
 *        degree conversions.
 */
#ifndef MPTP_COMMON_ANGLES_H
#define MPTP_COMMON_ANGLES_H

#include <cmath>

namespace mptp {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

/// @brief Wraps an angle to (-pi, pi]; an angle already in that range is
///        returned bit-identical. Non-finite input is returned unchanged.
inline double wrapAngle(double a) {
  if (a > -kPi && a <= kPi) return a;  // already wrapped: remainder() would return it unchanged
  if (!std::isfinite(a)) return a;
  a = std::remainder(a, kTwoPi);  // [-pi, pi]
  if (a <= -kPi) a += kTwoPi;
  return a;
}

/// @brief Degrees to radians.
constexpr double degToRad(double deg) { return deg * kPi / 180.0; }

/// @brief Radians to degrees.
constexpr double radToDeg(double rad) { return rad * 180.0 / kPi; }

}  // namespace mptp

#endif  // MPTP_COMMON_ANGLES_H
