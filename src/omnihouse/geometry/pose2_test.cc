// SPDX-License-Identifier: MIT
#include "omnihouse/geometry/pose2.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace omnihouse::geometry {
namespace {

constexpr double kPi = std::numbers::pi;

Pose2 RandomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> xy(-500.0, 500.0);
  std::uniform_real_distribution<double> angle(-10.0, 10.0);
  return Pose2{Eigen::Vector2d(xy(rng), xy(rng)), angle(rng)};
}

TEST(NormalizeQuarterTurn, OffsetFromTheNearestRightAngle) {
  EXPECT_NEAR(NormalizeQuarterTurn(0.1), 0.1, 1e-15);
  EXPECT_NEAR(NormalizeQuarterTurn(kPi / 2 + 0.1), 0.1, 1e-15);
  EXPECT_NEAR(NormalizeQuarterTurn(-kPi - 0.2), -0.2, 1e-15);
  EXPECT_NEAR(NormalizeQuarterTurn(kPi / 4), -kPi / 4, 1e-15);  // [-pi/4, pi/4)
}

TEST(NormalizeAngle, EdgeCases) {
  EXPECT_EQ(NormalizeAngle(0.0), 0.0);
  EXPECT_EQ(NormalizeAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(NormalizeAngle(-kPi), kPi);
  EXPECT_NEAR(NormalizeAngle(3.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(NormalizeAngle(-3.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(NormalizeAngle(2.0 * kPi), 0.0, 1e-15);
  EXPECT_NEAR(NormalizeAngle(1.5 * kPi), -0.5 * kPi, 1e-15);
  EXPECT_NEAR(NormalizeAngle(-1.5 * kPi), 0.5 * kPi, 1e-15);
  EXPECT_NEAR(NormalizeAngle(1000.0), std::remainder(1000.0, 2.0 * kPi), 1e-12);
  EXPECT_TRUE(std::isnan(NormalizeAngle(INFINITY)));
  EXPECT_TRUE(std::isnan(NormalizeAngle(NAN)));
}

TEST(NormalizeAngle, RandomAnglesLandInRangeAndKeepDirection) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-100.0, 100.0);
  for (int i = 0; i < 1000; ++i) {
    const double a = angle(rng);
    const double n = NormalizeAngle(a);
    EXPECT_GT(n, -kPi);
    EXPECT_LE(n, kPi);
    EXPECT_NEAR(std::cos(n), std::cos(a), 1e-12);
    EXPECT_NEAR(std::sin(n), std::sin(a), 1e-12);
  }
}

TEST(Pose2, ApplyMatchesDefinition) {
  const Pose2 a_from_b{Eigen::Vector2d(10.0, -5.0), kPi / 2.0};
  const Eigen::Vector2d p_in_a = a_from_b(Eigen::Vector2d(1.0, 0.0));
  EXPECT_NEAR(p_in_a.x(), 10.0, 1e-12);
  EXPECT_NEAR(p_in_a.y(), -4.0, 1e-12);
}

TEST(Pose2, ComposeInverseIdentities) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> xy(-500.0, 500.0);
  for (int i = 0; i < 1000; ++i) {
    const Pose2 a_from_b = RandomPose(rng);
    const Pose2 b_from_c = RandomPose(rng);
    const Eigen::Vector2d p_in_c(xy(rng), xy(rng));
    // Composition applies right to left.
    const Eigen::Vector2d via_compose = (a_from_b * b_from_c)(p_in_c);
    const Eigen::Vector2d via_steps = a_from_b(b_from_c(p_in_c));
    EXPECT_NEAR((via_compose - via_steps).norm(), 0.0, 1e-9);
    // Inverse undoes the transform both ways.
    EXPECT_NEAR((a_from_b.Inverse()(a_from_b(p_in_c)) - p_in_c).norm(), 0.0, 1e-9);
    const Pose2 identity = a_from_b * a_from_b.Inverse();
    EXPECT_NEAR(identity.translation.norm(), 0.0, 1e-9);
    EXPECT_NEAR(identity.rotation_rad, 0.0, 1e-12);
    // Rotations stay normalized.
    EXPECT_GT((a_from_b * b_from_c).rotation_rad, -kPi);
    EXPECT_LE((a_from_b * b_from_c).rotation_rad, kPi);
    // (ab)^-1 = b^-1 a^-1.
    const Pose2 lhs = (a_from_b * b_from_c).Inverse();
    const Pose2 rhs = b_from_c.Inverse() * a_from_b.Inverse();
    EXPECT_NEAR((lhs.translation - rhs.translation).norm(), 0.0, 1e-9);
    EXPECT_NEAR(NormalizeAngle(lhs.rotation_rad - rhs.rotation_rad), 0.0, 1e-12);
  }
}

TEST(Pose2, IdentityIsNeutral) {
  std::mt19937 rng(3);
  const Pose2 p = RandomPose(rng);
  const Pose2 q = Pose2::Identity() * p;
  EXPECT_NEAR((q.translation - p.translation).norm(), 0.0, 1e-12);
  EXPECT_NEAR(q.rotation_rad, NormalizeAngle(p.rotation_rad), 1e-12);
}

TEST(GcsFromVehicle, AxesFollowTheThesisVcs) {
  // Facing +x: V_y (forward) is +x in the GCS, V_x (right of the vehicle) is -y.
  const Pose2 gcs_from_vcs = GcsFromVehicle(100.0, 50.0, 0.0);
  EXPECT_NEAR(gcs_from_vcs.rotation_rad, -kPi / 2.0, 1e-15);
  const Eigen::Vector2d ahead = gcs_from_vcs(Eigen::Vector2d(0.0, 10.0));
  const Eigen::Vector2d right = gcs_from_vcs(Eigen::Vector2d(10.0, 0.0));
  EXPECT_NEAR((ahead - Eigen::Vector2d(110.0, 50.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((right - Eigen::Vector2d(100.0, 40.0)).norm(), 0.0, 1e-12);
  // Facing +y (theta = 0): the VCS axes are the GCS axes.
  EXPECT_NEAR(GcsFromVehicle(0.0, 0.0, kPi / 2.0).rotation_rad, 0.0, 1e-15);
}

TEST(GcsFromVehicle, HeadingRoundTrip) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  for (int i = 0; i < 1000; ++i) {
    const double h = heading(rng);
    const Pose2 pose = GcsFromVehicle(1.0, 2.0, h);
    EXPECT_NEAR(NormalizeAngle(HeadingRad(pose) - h), 0.0, 1e-12);
    // The forward unit vector V_y lands on (cos h, sin h).
    const Eigen::Vector2d forward = pose.RotationMatrix() * Eigen::Vector2d(0.0, 1.0);
    EXPECT_NEAR(forward.x(), std::cos(h), 1e-12);
    EXPECT_NEAR(forward.y(), std::sin(h), 1e-12);
  }
  EXPECT_EQ(HeadingRad(GcsFromVehicle(0.0, 0.0, kPi)), kPi);
}

}  // namespace
}  // namespace omnihouse::geometry
