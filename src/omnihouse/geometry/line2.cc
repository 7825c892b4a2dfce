// SPDX-License-Identifier: MIT
#include "omnihouse/geometry/line2.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "omnihouse/geometry/polyfit.h"

namespace omnihouse::geometry {
namespace {

bool AllFinite(const std::vector<Eigen::Vector2d>& points) {
  return std::all_of(points.begin(), points.end(),
                     [](const Eigen::Vector2d& p) { return p.allFinite(); });
}

LineFit WithResiduals(const Line2& line, const std::vector<Eigen::Vector2d>& points) {
  LineFit fit;
  fit.line = line;
  fit.num_points = static_cast<int>(points.size());
  double sum_sq = 0.0;
  for (const Eigen::Vector2d& p : points) {
    fit.mean += p;
    const double r = line.SignedDistance(p);
    sum_sq += r * r;
    fit.max_abs_residual = std::max(fit.max_abs_residual, std::abs(r));
  }
  fit.mean /= static_cast<double>(points.size());
  fit.rms_residual = std::sqrt(sum_sq / static_cast<double>(points.size()));
  return fit;
}

}  // namespace

std::optional<Line2> Line2::FromCoefficients(double a, double b, double c) {
  const double norm = std::hypot(a, b);
  if (!std::isfinite(norm) || !std::isfinite(c) || norm == 0.0) return std::nullopt;
  return Line2{a / norm, b / norm, c / norm};
}

std::optional<Line2> Line2::FromPointAndDirection(const Eigen::Vector2d& p,
                                                  const Eigen::Vector2d& direction) {
  const double norm = direction.norm();
  if (!p.allFinite() || !std::isfinite(norm) || norm == 0.0) return std::nullopt;
  const Eigen::Vector2d d = direction / norm;
  // Normal = direction turned +90 degrees, so that Direction() = (b, -a) = d.
  const double a = -d.y();
  const double b = d.x();
  return Line2{a, b, -(a * p.x() + b * p.y())};
}

std::optional<Line2> Line2::ThroughPoints(const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
  return FromPointAndDirection(p, q - p);
}

Eigen::Vector2d Line2::Project(const Eigen::Vector2d& p) const {
  return p - SignedDistance(p) * Normal();
}

std::optional<Eigen::Vector2d> Line2::Intersect(const Line2& other, double min_sin_angle) const {
  // Cramer's rule on [a b; a' b'] p = -[c; c']; det is the sine of the angle between the normals.
  const double det = a * other.b - other.a * b;
  if (!(std::abs(det) >= min_sin_angle)) return std::nullopt;
  return Eigen::Vector2d((b * other.c - other.b * c) / det, (other.a * c - a * other.c) / det);
}

Line2 Line2::PerpendicularThrough(const Eigen::Vector2d& p) const {
  return *FromPointAndDirection(p, Normal());
}

Line2 Line2::ParallelThrough(const Eigen::Vector2d& p) const {
  return Line2{a, b, -(a * p.x() + b * p.y())};
}

std::optional<LineFit> FitLine(const std::vector<Eigen::Vector2d>& points) {
  if (!AllFinite(points)) return std::nullopt;
  const auto distinct = std::find_if(points.begin(), points.end(),
                                     [&](const Eigen::Vector2d& p) { return p != points.front(); });
  if (distinct == points.end()) return std::nullopt;  // empty, or all the same point

  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : points) scatter += (p - mean) * (p - mean).transpose();

  // Eigenvalues come sorted ascending: column 0 is the normal, column 1 the direction.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);
  Eigen::Vector2d direction = eig.eigenvectors().col(1);
  if (direction.dot(points.back() - points.front()) < 0.0) direction = -direction;
  LineFit fit = WithResiduals(*Line2::FromPointAndDirection(mean, direction), points);
  fit.mean = mean;
  return fit;
}

std::optional<LineFit> FitLineYOnX(const std::vector<Eigen::Vector2d>& points) {
  std::vector<double> x, y;
  x.reserve(points.size());
  y.reserve(points.size());
  for (const Eigen::Vector2d& p : points) {
    x.push_back(p.x());
    y.push_back(p.y());
  }
  const std::optional<PolynomialFit> poly = FitPolynomial(x, y, {.degree = 1});
  if (!poly) return std::nullopt;
  // y = a_0 + a_1 x  <=>  a_1 x - y + a_0 = 0; flip so that Direction() = (b, -a) has +x.
  const std::optional<Line2> line = Line2::FromCoefficients(-poly->coeffs[1], 1.0, -poly->coeffs[0]);
  if (!line) return std::nullopt;
  return WithResiduals(*line, points);
}

}  // namespace omnihouse::geometry
