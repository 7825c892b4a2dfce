// SPDX-License-Identifier: MIT
#include "omnihouse/odometry/wheel_odometry.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace omnihouse::odometry {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(WheelOdometry, EqualTicksAreAStraightMove) {
  const WheelModel m;
  const std::int64_t t = m.Ticks(100.0);
  EXPECT_NEAR(m.DistanceCm(t), 100.0, m.DistanceCm(1));
  const geometry::Pose2 p = MeasuredMotion(t, t, m);
  EXPECT_NEAR(p.translation.y(), m.DistanceCm(t), 1e-12);  // V_y is forward
  EXPECT_NEAR(p.translation.x(), 0.0, 1e-12);
  EXPECT_NEAR(p.rotation_rad, 0.0, 1e-15);
}

TEST(WheelOdometry, OppositeTicksTurnOnTheSpot) {
  const WheelModel m;
  const std::int64_t arc = m.Ticks(0.5 * (kPi / 2) * m.wheel_base_cm);
  const geometry::Pose2 p = MeasuredMotion(-arc, arc, m);
  EXPECT_NEAR(p.rotation_rad, kPi / 2, 1e-4);
  EXPECT_NEAR(p.translation.norm(), 0.0, 1e-12);
}

TEST(WheelOdometry, UnequalTicksDriveAnArc) {
  WheelModel m;
  const std::int64_t l = m.Ticks(100.0), r = m.Ticks(101.0);
  const geometry::Pose2 p = MeasuredMotion(l, r, m);
  const double dtheta = (m.DistanceCm(r) - m.DistanceCm(l)) / m.wheel_base_cm;
  EXPECT_NEAR(p.rotation_rad, dtheta, 1e-12);
  // The chord of a circle of radius s / dtheta: its end lies on that circle about (-R, 0).
  const double radius = 0.5 * (m.DistanceCm(l) + m.DistanceCm(r)) / dtheta;
  EXPECT_NEAR((p.translation - Eigen::Vector2d(-radius, 0)).norm(), radius, 1e-9);
  EXPECT_LT(p.translation.x(), 0.0);  // a left turn (right wheel faster) bends to the left (-V_x)
}

TEST(WheelOdometry, CycleMotionAddsTheDriftForTheMeasuredLength) {
  Odometer o;
  CycleTicks t;
  t.forward_left = t.forward_right = o.wheels.Ticks(120.0);
  const CycleMotion m = CorrectedCycleMotion(t, o);
  const double d = o.wheels.DistanceCm(t.forward_left);
  EXPECT_NEAR(m.forward_cm, d, 1e-12);
  const geometry::Pose2 expected = CorrectedPose(geometry::Pose2::Identity(), d, o.drift);
  EXPECT_NEAR((m.relative.translation - expected.translation).norm(), 0.0, 1e-9);
  EXPECT_NEAR(m.relative.rotation_rad, expected.rotation_rad, 1e-12);
  // With a turn before and after, the parts compose in the command's order.
  t.adjust_left = -o.wheels.Ticks(1.0);
  t.adjust_right = o.wheels.Ticks(1.0);
  t.turn_left = o.wheels.Ticks(10.0);
  t.turn_right = -o.wheels.Ticks(10.0);
  const CycleMotion c = CorrectedCycleMotion(t, o);
  const geometry::Pose2 adjust = MeasuredMotion(t.adjust_left, t.adjust_right, o.wheels);
  const geometry::Pose2 turn = MeasuredMotion(t.turn_left, t.turn_right, o.wheels);
  const geometry::Pose2 composed = adjust * expected * turn;
  EXPECT_NEAR((c.relative.translation - composed.translation).norm(), 0.0, 1e-9);
  EXPECT_NEAR(c.turned_rad, std::abs(adjust.rotation_rad) + std::abs(turn.rotation_rad), 1e-12);
  const geometry::Pose2 raw = adjust * MeasuredMotion(t.forward_left, t.forward_right, o.wheels) * turn;
  EXPECT_NEAR((c.measured.translation - raw.translation).norm(), 0.0, 1e-12);
  EXPECT_NEAR(c.measured.rotation_rad, raw.rotation_rad, 1e-15);
}

TEST(WheelModel, CheckNamesTheField) {
  WheelModel m;
  m.wheel_base_cm = 0;
  EXPECT_NE(m.Check().find("wheel_base"), std::string::npos);
  m = {};
  m.distance_scale = 3;
  EXPECT_NE(m.Check().find("distance_scale"), std::string::npos);
}

}  // namespace
}  // namespace omnihouse::odometry
