/**
 * @file geometry.h
 * @brief Planar geometry shared by the world model, the roadmap, the simulator
 *        and the executor: points, segments, boxes, polygons, and the distance /
 *        intersection / containment tests on them.
 */
#ifndef MPTP_COMMON_GEOMETRY_H
#define MPTP_COMMON_GEOMETRY_H

#include <Eigen/Core>
#include <vector>

#include "mptp/common/angles.h"  // wrapAngle

namespace mptp {

using Vec2 = Eigen::Vector2d;
using Polygon = std::vector<Vec2>;

/// @brief A straight segment from a to b [m].
struct Segment {
  Vec2 a{0, 0};
  Vec2 b{0, 0};
  double length() const { return (b - a).norm(); }
};

/// @brief An axis-aligned box [m].
struct Box {
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;
  bool contains(const Vec2& p) const {
    return p.x() >= xmin && p.x() <= xmax && p.y() >= ymin && p.y() <= ymax;
  }
};

/// @brief Even-odd point-in-polygon test; points on the boundary may go either way.
bool pointInPolygon(const Vec2& p, const Polygon& poly);
/// @brief Signed area (positive for counter-clockwise vertices) [m²].
double polygonSignedArea(const Polygon& poly);
/// @brief Centroid of a simple polygon (vertex mean if its area is ~0).
Vec2 polygonCentroid(const Polygon& poly);
/// @brief Axis-aligned bounding box of a polygon.
Box polygonBounds(const Polygon& poly);

/// @brief Distance from p to the segment s.
double pointSegmentDistance(const Vec2& p, const Segment& s);
/// @brief True if the closed segments s and t share a point.
bool segmentsIntersect(const Segment& s, const Segment& t);
/// @brief Smallest distance between two segments (0 if they intersect).
double segmentSegmentDistance(const Segment& s, const Segment& t);

}  // namespace mptp

#endif  // MPTP_COMMON_GEOMETRY_H
