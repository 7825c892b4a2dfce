// SPDX-License-Identifier: MIT
#include "omnihouse/geometry/pose2.h"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace omnihouse::geometry {

double NormalizeQuarterTurn(double angle_rad) {
  constexpr double kQuarter = std::numbers::pi / 2.0;
  return angle_rad - kQuarter * std::floor(angle_rad / kQuarter + 0.5);
}

double NormalizeAngle(double angle_rad) {
  constexpr double kPi = std::numbers::pi;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (!std::isfinite(angle_rad)) return std::nan("");
  if (angle_rad > -kPi && angle_rad <= kPi) return angle_rad;  // the common case stays exact
  double a = std::remainder(angle_rad, kTwoPi);  // in [-pi, pi]
  if (a <= -kPi) a += kTwoPi;
  return a;
}

Eigen::Matrix2d Pose2::RotationMatrix() const {
  return Eigen::Rotation2Dd(rotation_rad).toRotationMatrix();
}

Eigen::Vector2d Pose2::operator()(const Eigen::Vector2d& p_in_b) const {
  return RotationMatrix() * p_in_b + translation;
}

Pose2 Pose2::Inverse() const {
  // p_in_b = R^T (p_in_a - t).
  const Eigen::Matrix2d rt = RotationMatrix().transpose();
  return Pose2{-(rt * translation), NormalizeAngle(-rotation_rad)};
}

Pose2 Pose2::operator*(const Pose2& b_from_c) const {
  return Pose2{RotationMatrix() * b_from_c.translation + translation,
               NormalizeAngle(rotation_rad + b_from_c.rotation_rad)};
}

Pose2 GcsFromVehicle(double x_cm, double y_cm, double heading_rad) {
  return Pose2{Eigen::Vector2d(x_cm, y_cm), NormalizeAngle(heading_rad - std::numbers::pi / 2.0)};
}

double HeadingRad(const Pose2& gcs_from_vcs) {
  return NormalizeAngle(gcs_from_vcs.rotation_rad + std::numbers::pi / 2.0);
}

Pose2 AdvanceVehicle(const Pose2& gcs_from_vcs, double forward_cm, double left_cm, double dtheta_rad) {
  const double heading = HeadingRad(gcs_from_vcs);
  const Eigen::Vector2d f(std::cos(heading), std::sin(heading)), l(-f.y(), f.x());
  const Eigen::Vector2d p = gcs_from_vcs.translation + forward_cm * f + left_cm * l;
  return GcsFromVehicle(p.x(), p.y(), heading + dtheta_rad);
}

}  // namespace omnihouse::geometry
