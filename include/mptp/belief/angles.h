/**
 * @file angles.h
 * @brief Angle wrapping used throughout the belief module (REP-103: radians).
 *
 * Kept inside belief/ until a shared common/angles.h exists; it is header-only
 * so moving it later is a rename.
 */
#ifndef MPTP_BELIEF_ANGLES_H
#define MPTP_BELIEF_ANGLES_H

#include <cmath>

namespace mptp {
namespace belief {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

/// @brief Wraps an angle to (-pi, pi]. Non-finite input is returned unchanged.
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

}  // namespace belief
}  // namespace mptp

#endif  // MPTP_BELIEF_ANGLES_H
