// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace omnihouse::geometry {

// The line a x + b y + c = 0 of the plane, kept normalized (a^2 + b^2 = 1) so that a x + b y + c
// is the signed distance in the points' unit (cm). The unit normal (a, b) points to the left of
// Direction() = (b, -a); signed distances are positive on the left. Build lines with the
// factories below, which normalize; a hand-filled Line2 must already be normalized.
struct Line2 {
  double a = 0.0;
  double b = 1.0;
  double c = 0.0;

  // The line a x + b y + c = 0 for any finite (a, b) not both zero, normalized; else nullopt.
  static std::optional<Line2> FromCoefficients(double a, double b, double c);
  // The line through p towards q (Direction() = (q - p) / |q - p|); nullopt when p == q.
  static std::optional<Line2> ThroughPoints(const Eigen::Vector2d& p, const Eigen::Vector2d& q);
  // The line through p with the given direction (need not be unit); nullopt when it is zero.
  static std::optional<Line2> FromPointAndDirection(const Eigen::Vector2d& p,
                                                    const Eigen::Vector2d& direction);

  // The unit normal (a, b), pointing to the left of Direction().
  Eigen::Vector2d Normal() const { return Eigen::Vector2d(a, b); }
  // The unit direction (b, -a).
  Eigen::Vector2d Direction() const { return Eigen::Vector2d(b, -a); }
  // Signed distance of p from the line, positive to the left of Direction().
  double SignedDistance(const Eigen::Vector2d& p) const { return a * p.x() + b * p.y() + c; }
  // The orthogonal projection (foot of the perpendicular) of p on the line.
  Eigen::Vector2d Project(const Eigen::Vector2d& p) const;
  // The point where the two lines meet; nullopt when they are parallel or coincide, i.e. the sine
  // of the angle between them is below min_sin_angle.
  std::optional<Eigen::Vector2d> Intersect(const Line2& other, double min_sin_angle = 1e-12) const;
  // The line through p perpendicular to this one; its Direction() is this line's Normal().
  Line2 PerpendicularThrough(const Eigen::Vector2d& p) const;
  // The line through p parallel to this one, with the same Direction().
  Line2 ParallelThrough(const Eigen::Vector2d& p) const;
};

// A line fitted to points and how well it fits them; residuals are orthogonal distances (cm).
struct LineFit {
  Line2 line;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();  // centroid of the points; lies on the line
  double rms_residual = 0.0;
  double max_abs_residual = 0.0;
  int num_points = 0;
};

// Total least squares: the line minimizing the sum of squared orthogonal distances, through the
// centroid with the normal along the 2x2 covariance's smallest eigenvector. Direction() is
// oriented from the first point towards the last. Works at any orientation. nullopt when fewer
// than 2 distinct points or any non-finite coordinate.
std::optional<LineFit> FitLine(const std::vector<Eigen::Vector2d>& points);

// The thesis' LSE line, the degree-1 polynomial y = a_0 + a_1 x of §3.3.2 (3.22)-(3.31), for
// comparison. It minimizes vertical (y) residuals, so it tilts towards horizontal on noisy
// near-vertical walls and fails outright (nullopt) on vertical ones (fewer than 2 distinct x).
// The reported residuals are orthogonal, as in FitLine; Direction() points towards +x.
std::optional<LineFit> FitLineYOnX(const std::vector<Eigen::Vector2d>& points);

}  // namespace omnihouse::geometry
