#include "mptp/common/geometry.h"

#include <algorithm>
#include <cmath>

namespace mptp {

bool pointInPolygon(const Vec2& p, const Polygon& poly) {
  bool inside = false;
  const size_t n = poly.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x();
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

double polygonSignedArea(const Polygon& poly) {
  double s = 0;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % n];
    s += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * s;
}

Vec2 polygonCentroid(const Polygon& poly) {
  if (poly.empty()) return Vec2(0, 0);
  const double area = polygonSignedArea(poly);
  if (std::abs(area) < 1e-12) {
    Vec2 m(0, 0);
    for (const auto& v : poly) m += v;
    return m / static_cast<double>(poly.size());
  }
  double cx = 0, cy = 0;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % n];
    const double c = a.x() * b.y() - b.x() * a.y();
    cx += (a.x() + b.x()) * c;
    cy += (a.y() + b.y()) * c;
  }
  return Vec2(cx / (6.0 * area), cy / (6.0 * area));
}

Box polygonBounds(const Polygon& poly) {
  Box b{1e300, 1e300, -1e300, -1e300};
  for (const auto& v : poly) {
    b.xmin = std::min(b.xmin, v.x());
    b.ymin = std::min(b.ymin, v.y());
    b.xmax = std::max(b.xmax, v.x());
    b.ymax = std::max(b.ymax, v.y());
  }
  return b;
}

double pointSegmentDistance(const Vec2& p, const Segment& s) {
  const Vec2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  if (len2 < 1e-18) return (p - s.a).norm();
  const double t = std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0);
  return (p - (s.a + t * d)).norm();
}

namespace {
double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
bool onSegment(const Vec2& p, const Segment& s) {
  return std::min(s.a.x(), s.b.x()) - 1e-12 <= p.x() && p.x() <= std::max(s.a.x(), s.b.x()) + 1e-12 &&
         std::min(s.a.y(), s.b.y()) - 1e-12 <= p.y() && p.y() <= std::max(s.a.y(), s.b.y()) + 1e-12;
}
int orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double v = cross(b - a, c - a);
  if (std::abs(v) < 1e-12) return 0;
  return v > 0 ? 1 : -1;
}
}  // namespace

bool segmentsIntersect(const Segment& s, const Segment& t) {
  const int o1 = orientation(s.a, s.b, t.a);
  const int o2 = orientation(s.a, s.b, t.b);
  const int o3 = orientation(t.a, t.b, s.a);
  const int o4 = orientation(t.a, t.b, s.b);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && onSegment(t.a, s)) return true;
  if (o2 == 0 && onSegment(t.b, s)) return true;
  if (o3 == 0 && onSegment(s.a, t)) return true;
  if (o4 == 0 && onSegment(s.b, t)) return true;
  return false;
}

double segmentSegmentDistance(const Segment& s, const Segment& t) {
  if (segmentsIntersect(s, t)) return 0.0;
  return std::min({pointSegmentDistance(s.a, t), pointSegmentDistance(s.b, t),
                   pointSegmentDistance(t.a, s), pointSegmentDistance(t.b, s)});
}

}  // namespace mptp
