// SPDX-License-Identifier: MIT
#include "omnihouse/geometry/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace omnihouse::geometry {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

bool SegmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d) {
  const double d1 = Cross(b - a, c - a), d2 = Cross(b - a, d - a);
  const double d3 = Cross(d - c, a - c), d4 = Cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  // Touching or collinear overlap.
  return PointSegmentDistance(c, a, b) == 0.0 || PointSegmentDistance(d, a, b) == 0.0 ||
         PointSegmentDistance(a, c, d) == 0.0 || PointSegmentDistance(b, c, d) == 0.0;
}

}  // namespace

double SignedArea(const std::vector<Eigen::Vector2d>& polygon) {
  double twice = 0.0;
  for (size_t k = 0; k < polygon.size(); ++k) twice += Cross(polygon[k], polygon[(k + 1) % polygon.size()]);
  return 0.5 * twice;
}

bool PointInPolygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon) {
  bool inside = false;
  for (size_t k = 0, j = polygon.size() - 1; k < polygon.size(); j = k++) {
    const Eigen::Vector2d& a = polygon[k];
    const Eigen::Vector2d& b = polygon[j];
    if (PointSegmentDistance(p, a, b) == 0.0) return false;  // on the boundary
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

double SegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d) {
  if (SegmentsIntersect(a, b, c, d)) return 0.0;
  return std::min({PointSegmentDistance(a, c, d), PointSegmentDistance(b, c, d), PointSegmentDistance(c, a, b),
                   PointSegmentDistance(d, a, b)});
}

std::array<Eigen::Vector2d, 4> OrientedRectangle(const Eigen::Vector2d& center, double direction_rad,
                                                 double length, double width) {
  const Eigen::Vector2d along(std::cos(direction_rad), std::sin(direction_rad));
  const Eigen::Vector2d across(-along.y(), along.x());
  const Eigen::Vector2d l = 0.5 * length * along, w = 0.5 * width * across;
  return {center - l - w, center + l - w, center + l + w, center - l + w};
}

Clearance ShapeClearance(const std::array<Eigen::Vector2d, 4>& shape, const std::vector<Eigen::Vector2d>& polygon) {
  Clearance c;
  c.inside = std::all_of(shape.begin(), shape.end(), [&](const Eigen::Vector2d& p) { return PointInPolygon(p, polygon); });
  c.distance = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d& a = polygon[k];
    const Eigen::Vector2d& b = polygon[(k + 1) % polygon.size()];
    for (size_t e = 0; e < shape.size(); ++e) {
      const double d = SegmentDistance(shape[e], shape[(e + 1) % shape.size()], a, b);
      if (d < c.distance) {
        c.distance = d;
        c.nearest_edge = static_cast<int>(k);
      }
    }
  }
  if (c.distance == 0.0) c.inside = false;
  return c;
}

}  // namespace omnihouse::geometry
