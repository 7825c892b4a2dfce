// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

namespace omnihouse::geometry {

// The angle equal to angle_rad modulo 2*pi, in (-pi, pi]. Non-finite input gives NaN.
double NormalizeAngle(double angle_rad);

// The angle modulo pi/2, in [-pi/4, pi/4): its offset from the nearest of four right angles (a
// rectilinear room's axes).
double NormalizeQuarterTurn(double angle_rad);

// A rigid transform of the plane (SE(2)), read a_from_b: it maps a point given in frame b to the
// same point in frame a, p_in_a = R(rotation_rad) * p_in_b + translation. Lengths in cm.
// rotation_rad is the angle of b's x-axis measured counter-clockwise from a's x-axis.
struct Pose2 {
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();  // origin of b, in a; cm
  double rotation_rad = 0.0;                              // any real; kept normalized by *, Inverse

  // The identity transform (a and b coincide).
  static Pose2 Identity() { return Pose2{}; }
  // R(rotation_rad), the 2x2 rotation taking b's axes to a's.
  Eigen::Matrix2d RotationMatrix() const;
  // Applies the transform: p_in_a from p_in_b.
  Eigen::Vector2d operator()(const Eigen::Vector2d& p_in_b) const;
  // b_from_a; rotation normalized to (-pi, pi].
  Pose2 Inverse() const;
  // Composition: (a_from_b * b_from_c) is a_from_c; rotation normalized to (-pi, pi].
  Pose2 operator*(const Pose2& b_from_c) const;
};

// The vehicle pose gcs_from_vcs of a vehicle standing at (x_cm, y_cm) in the GCS and facing
// heading_rad (its forward direction, counter-clockwise from +x, as room.json's heading_deg).
// The thesis' VCS (§3.1.1) has V_x along the wheel axle to the right and V_y forward, so the
// angle theta of (3.1)-(3.2) is heading_rad - pi/2; rotation_rad stores theta.
Pose2 GcsFromVehicle(double x_cm, double y_cm, double heading_rad);

// The forward heading (direction of V_y, counter-clockwise from the GCS +x axis) of a vehicle
// pose, theta + pi/2, in (-pi, pi]. Inverse of GcsFromVehicle's heading argument.
double HeadingRad(const Pose2& gcs_from_vcs);

// A vehicle pose (gcs_from_vcs) moved by forward_cm along its heading and left_cm to its left,
// then turned by dtheta_rad (counter-clockwise). The one motion model of the odometer, shared by
// sim::SimulatedVehicle and the replay of a recorded session so their odometry agrees bit for bit.
Pose2 AdvanceVehicle(const Pose2& gcs_from_vcs, double forward_cm, double left_cm, double dtheta_rad);

}  // namespace omnihouse::geometry
