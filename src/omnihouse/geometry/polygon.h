// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace omnihouse::geometry {

// Polygons are vertex lists in any planar frame (cm in this project); edge k runs from vertex k to
// vertex k + 1 (mod n). Nothing here checks that a polygon is simple; the room validator does.

// The smallest axis-aligned box holding the points (empty for none).
Eigen::AlignedBox2d BoundingBox(const std::vector<Eigen::Vector2d>& points);

// Signed area of a polygon (shoelace): positive when counter-clockwise. cm^2 for cm input.
double SignedArea(const std::vector<Eigen::Vector2d>& polygon);

// Whether p lies strictly inside the polygon (even-odd rule; points on an edge count as outside).
bool PointInPolygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon);

// The even-odd (crossing-number) rule alone: exact away from the boundary, either answer for a point
// on an edge. For callers that settle the boundary by other means (the room validator's footprint
// clearance) and must not have it decided for them; otherwise use PointInPolygon.
bool EvenOddInside(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon);

// The distance from p to the nearest point of the polygon's boundary (any edge), same units.
double DistanceToBoundary(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon);

// Distance from p to the segment ab (a point when a == b).
double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

// Whether segments ab and cd cross properly: each one's ends strictly on opposite sides of the
// other's line (touching or collinear overlap does not count).
bool SegmentsProperlyCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                           const Eigen::Vector2d& d);

// Distance between segments ab and cd; 0 when they intersect or touch (touching decided by an end
// point's distance to the other segment being exactly 0).
double SegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d);

// Where segments ab and cd meet, or nullopt when they share no point: the crossing point for a
// proper crossing, otherwise the first of c, d, a, b that lies on the other segment (touching or
// collinear overlap). Touching is decided by an exact zero of the orientation test, so it is exact
// for coordinates whose differences and products are exact (integer cm, as in room files).
std::optional<Eigen::Vector2d> SegmentMeetingPoint(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                                   const Eigen::Vector2d& c, const Eigen::Vector2d& d);

// The four corners (counter-clockwise) of a rectangle centred on `center`, `length` along the unit
// direction at angle `direction_rad` and `width` across it.
std::array<Eigen::Vector2d, 4> OrientedRectangle(const Eigen::Vector2d& center, double direction_rad,
                                                 double length, double width);

// Signed clearance between the solid rectangle [-half_size.x, half_size.x] x [-half_size.y,
// half_size.y] and the segment ab, both in the rectangle's own frame (transform the segment there
// first): their distance when apart, 0 when they touch, and minus the penetration depth (the
// largest distance of a point of the segment from the rectangle's boundary) when the segment enters
// the interior. Precondition: half_size >= 0 componentwise.
double RectangleSegmentClearance(const Eigen::Vector2d& half_size, const Eigen::Vector2d& a,
                                 const Eigen::Vector2d& b);

// How a shape sits inside a polygon: whether it is wholly inside, and the smallest distance between
// its edges and the polygon's edges with the edge index (edge k from vertex k to k + 1) it is
// reached at. distance 0 means touching or crossing.
struct Clearance {
  bool inside = false;
  double distance = 0.0;
  int nearest_edge = -1;
};
Clearance ShapeClearance(const std::array<Eigen::Vector2d, 4>& shape, const std::vector<Eigen::Vector2d>& polygon);

}  // namespace omnihouse::geometry
