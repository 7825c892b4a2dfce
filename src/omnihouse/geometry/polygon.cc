// SPDX-License-Identifier: MIT
#include "omnihouse/geometry/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace omnihouse::geometry {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// The orientation tests of segments ab and cd: on which side of line ab lie c and d (ab_c, ab_d),
// and on which side of line cd lie a and b (cd_a, cd_b).
struct Orientations {
  double ab_c, ab_d, cd_a, cd_b;
};

Orientations Orient(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Eigen::Vector2d& d) {
  return {Cross(b - a, c - a), Cross(b - a, d - a), Cross(d - c, a - c), Cross(d - c, b - c)};
}

// Each segment's ends lie strictly on opposite sides of the other's line.
bool ProperlyCross(const Orientations& o) {
  const auto opposite = [](double u, double v) { return (u > 0 && v < 0) || (u < 0 && v > 0); };
  return opposite(o.ab_c, o.ab_d) && opposite(o.cd_a, o.cd_b);
}

bool SegmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d) {
  if (ProperlyCross(Orient(a, b, c, d))) return true;
  // Touching or collinear overlap.
  return PointSegmentDistance(c, a, b) == 0.0 || PointSegmentDistance(d, a, b) == 0.0 ||
         PointSegmentDistance(a, c, d) == 0.0 || PointSegmentDistance(b, c, d) == 0.0;
}

// Distance from p to the solid rectangle [-h.x, h.x] x [-h.y, h.y]; 0 inside.
double PointRectangleDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& h) {
  return std::hypot(std::max(std::abs(p.x()) - h.x(), 0.0), std::max(std::abs(p.y()) - h.y(), 0.0));
}

}  // namespace

double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

bool SegmentsProperlyCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                           const Eigen::Vector2d& d) {
  return ProperlyCross(Orient(a, b, c, d));
}

Eigen::AlignedBox2d BoundingBox(const std::vector<Eigen::Vector2d>& points) {
  Eigen::AlignedBox2d box;  // empty
  for (const Eigen::Vector2d& p : points) box.extend(p);
  return box;
}

double SignedArea(const std::vector<Eigen::Vector2d>& polygon) {
  double twice = 0.0;
  for (size_t k = 0; k < polygon.size(); ++k) twice += Cross(polygon[k], polygon[(k + 1) % polygon.size()]);
  return 0.5 * twice;
}

bool EvenOddInside(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon) {
  bool inside = false;
  for (size_t k = 0, j = polygon.size() - 1; k < polygon.size(); j = k++) {
    const Eigen::Vector2d& a = polygon[k];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

bool PointInPolygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon) {
  for (size_t k = 0, j = polygon.size() - 1; k < polygon.size(); j = k++) {
    if (PointSegmentDistance(p, polygon[k], polygon[j]) == 0.0) return false;  // on an edge
  }
  return EvenOddInside(p, polygon);
}

double SegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d) {
  if (SegmentsIntersect(a, b, c, d)) return 0.0;
  return std::min({PointSegmentDistance(a, c, d), PointSegmentDistance(b, c, d), PointSegmentDistance(c, a, b),
                   PointSegmentDistance(d, a, b)});
}

std::optional<Eigen::Vector2d> SegmentMeetingPoint(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                                   const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const Orientations o = Orient(a, b, c, d);
  // Proper crossing: c and d lie |ab_c| : |ab_d| from line ab.
  if (ProperlyCross(o)) return c + (o.ab_c / (o.ab_c - o.ab_d)) * (d - c);
  // A point exactly on the other segment: collinear with it and within its bounding box.
  const auto on = [](const Eigen::Vector2d& p, const Eigen::Vector2d& s0, const Eigen::Vector2d& s1, double side) {
    return side == 0.0 && p.x() >= std::min(s0.x(), s1.x()) && p.x() <= std::max(s0.x(), s1.x()) &&
           p.y() >= std::min(s0.y(), s1.y()) && p.y() <= std::max(s0.y(), s1.y());
  };
  if (on(c, a, b, o.ab_c)) return c;
  if (on(d, a, b, o.ab_d)) return d;
  if (on(a, c, d, o.cd_a)) return a;
  if (on(b, c, d, o.cd_b)) return b;
  return std::nullopt;
}

std::array<Eigen::Vector2d, 4> OrientedRectangle(const Eigen::Vector2d& center, double direction_rad,
                                                 double length, double width) {
  const Eigen::Vector2d along(std::cos(direction_rad), std::sin(direction_rad));
  const Eigen::Vector2d across(-along.y(), along.x());
  const Eigen::Vector2d l = 0.5 * length * along, w = 0.5 * width * across;
  return {center - l - w, center + l - w, center + l + w, center - l + w};
}

double RectangleSegmentClearance(const Eigen::Vector2d& half_size, const Eigen::Vector2d& a,
                                 const Eigen::Vector2d& b) {
  // Depth inside, min(hx - x, hx + x, hy - y, hy + y), is concave and piecewise linear along the
  // segment, so its maximum lies at an end or where two of the four linear pieces are equal.
  const Eigen::Vector2d d = b - a;
  const std::array<std::pair<double, double>, 4> pieces = {{{half_size.x() - a.x(), -d.x()},
                                                            {half_size.x() + a.x(), d.x()},
                                                            {half_size.y() - a.y(), -d.y()},
                                                            {half_size.y() + a.y(), d.y()}}};  // value + slope * t
  const auto depth = [&](double t) {
    double m = std::numeric_limits<double>::infinity();
    for (const auto& [v, s] : pieces) m = std::min(m, v + s * t);
    return m;
  };
  double max_depth = std::max(depth(0.0), depth(1.0));
  for (size_t i = 0; i < pieces.size(); ++i) {
    for (size_t j = i + 1; j < pieces.size(); ++j) {
      const double ds = pieces[i].second - pieces[j].second;
      if (ds == 0.0) continue;
      const double t = (pieces[j].first - pieces[i].first) / ds;
      if (t > 0.0 && t < 1.0) max_depth = std::max(max_depth, depth(t));
    }
  }
  if (max_depth > 0.0) return -max_depth;
  // Apart or touching: for two convex sets the distance is reached at a vertex of one of them.
  double distance = std::min(PointRectangleDistance(a, half_size), PointRectangleDistance(b, half_size));
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      distance = std::min(distance, PointSegmentDistance({sx * half_size.x(), sy * half_size.y()}, a, b));
    }
  }
  return distance;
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

double DistanceToBoundary(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < polygon.size(); ++k)
    best = std::min(best, PointSegmentDistance(p, polygon[k], polygon[(k + 1) % polygon.size()]));
  return best;
}

}  // namespace omnihouse::geometry
