// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace omnihouse::geometry {

// Signed area of a polygon (shoelace): positive when counter-clockwise. cm^2 for cm input.
double SignedArea(const std::vector<Eigen::Vector2d>& polygon);

// Whether p lies strictly inside the polygon (even-odd rule; points on an edge count as outside).
bool PointInPolygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon);

// Distance between segments ab and cd; 0 when they intersect or touch.
double SegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d);

// The four corners (counter-clockwise) of a rectangle centred on `center`, `length` along the unit
// direction at angle `direction_rad` and `width` across it.
std::array<Eigen::Vector2d, 4> OrientedRectangle(const Eigen::Vector2d& center, double direction_rad,
                                                 double length, double width);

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
