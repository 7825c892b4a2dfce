// SPDX-License-Identifier: MIT
#include "omnihouse/geometry/frames.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace omnihouse::geometry {
namespace {

constexpr int kTrials = 1000;
constexpr double kTol = 1e-9;

struct Case {
  double x_p, y_p, theta, l_bias;  // thesis symbols of (3.1)-(3.2), (4.3)-(4.6)
  Eigen::Vector2d p;               // a point in the source frame
};

Case RandomCase(std::mt19937& rng) {
  std::uniform_real_distribution<double> xy(-1000.0, 1000.0);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> bias(-30.0, 30.0);
  return Case{xy(rng), xy(rng), angle(rng), bias(rng), Eigen::Vector2d(xy(rng), xy(rng))};
}

// The vehicle pose as the thesis states it: position (x_p, y_p), V_x at angle theta.
Pose2 ThesisPose(const Case& c) { return Pose2{Eigen::Vector2d(c.x_p, c.y_p), c.theta}; }

TEST(Frames, GcsFromVcsMatchesEq31And32) {
  std::mt19937 rng(1);
  for (int i = 0; i < kTrials; ++i) {
    const Case c = RandomCase(rng);
    const double v_x = c.p.x(), v_y = c.p.y();
    const double x = v_x * std::cos(c.theta) - v_y * std::sin(c.theta) + c.x_p;  // (3.1)
    const double y = v_x * std::sin(c.theta) + v_y * std::cos(c.theta) + c.y_p;  // (3.2)
    const Eigen::Vector2d got = GcsFromVcs(c.p, ThesisPose(c));
    EXPECT_NEAR(got.x(), x, kTol);
    EXPECT_NEAR(got.y(), y, kTol);
  }
}

TEST(Frames, VcsFromCcsLocalMatchesEq41And42) {
  std::mt19937 rng(2);
  for (int i = 0; i < kTrials; ++i) {
    const Case c = RandomCase(rng);
    const Eigen::Vector2d got = VcsFromCcsLocal(c.p, c.l_bias);
    EXPECT_NEAR(got.x(), c.p.x(), kTol);             // (4.1)
    EXPECT_NEAR(got.y(), c.p.y() + c.l_bias, kTol);  // (4.2)
    const Eigen::Vector2d via_pose = VcsFromCcsLocalTransform(c.l_bias)(c.p);
    EXPECT_NEAR((via_pose - got).norm(), 0.0, kTol);
  }
}

TEST(Frames, GcsFromCcsLocalMatchesEq43And44) {
  std::mt19937 rng(3);
  for (int i = 0; i < kTrials; ++i) {
    const Case c = RandomCase(rng);
    const double X = c.p.x(), Y = c.p.y();
    const double x = X * std::cos(c.theta) - (Y + c.l_bias) * std::sin(c.theta) + c.x_p;  // (4.3)
    const double y = X * std::sin(c.theta) + (Y + c.l_bias) * std::cos(c.theta) + c.y_p;  // (4.4)
    const Eigen::Vector2d got = GcsFromCcsLocal(c.p, ThesisPose(c), c.l_bias);
    EXPECT_NEAR(got.x(), x, kTol);
    EXPECT_NEAR(got.y(), y, kTol);
    const Eigen::Vector2d via_pose = GcsFromCcsLocalTransform(ThesisPose(c), c.l_bias)(c.p);
    EXPECT_NEAR(via_pose.x(), x, kTol);
    EXPECT_NEAR(via_pose.y(), y, kTol);
  }
}

TEST(Frames, CcsLocalOriginMatchesEq45And46) {
  std::mt19937 rng(4);
  for (int i = 0; i < kTrials; ++i) {
    const Case c = RandomCase(rng);
    const double x_c = -c.l_bias * std::sin(c.theta) + c.x_p;  // (4.5)
    const double y_c = c.l_bias * std::cos(c.theta) + c.y_p;   // (4.6)
    const Eigen::Vector2d got = CcsLocalOriginInGcs(ThesisPose(c), c.l_bias);
    EXPECT_NEAR(got.x(), x_c, kTol);
    EXPECT_NEAR(got.y(), y_c, kTol);
  }
}

TEST(Frames, InversesRoundTrip) {
  std::mt19937 rng(5);
  for (int i = 0; i < kTrials; ++i) {
    const Case c = RandomCase(rng);
    const Pose2 pose = ThesisPose(c);
    EXPECT_NEAR((VcsFromGcs(GcsFromVcs(c.p, pose), pose) - c.p).norm(), 0.0, kTol);
    EXPECT_NEAR((GcsFromVcs(VcsFromGcs(c.p, pose), pose) - c.p).norm(), 0.0, kTol);
    EXPECT_NEAR((CcsLocalFromVcs(VcsFromCcsLocal(c.p, c.l_bias), c.l_bias) - c.p).norm(), 0.0,
                kTol);
    EXPECT_NEAR((CcsLocalFromGcs(GcsFromCcsLocal(c.p, pose, c.l_bias), pose, c.l_bias) - c.p).norm(),
                0.0, kTol);
    EXPECT_NEAR((GcsFromCcsLocal(CcsLocalFromGcs(c.p, pose, c.l_bias), pose, c.l_bias) - c.p).norm(),
                0.0, kTol);
    // The inverse transform of the composed pose agrees with the point-wise inverse.
    const Pose2 local_from_gcs = GcsFromCcsLocalTransform(pose, c.l_bias).Inverse();
    EXPECT_NEAR((local_from_gcs(c.p) - CcsLocalFromGcs(c.p, pose, c.l_bias)).norm(), 0.0, kTol);
  }
}

TEST(Frames, CameraSitsAheadOfTheVehicle) {
  // Facing +x from (100, 50) with l_bias 12 cm: O_local is at (112, 50); a point 10 cm to the
  // vehicle's right of O_local is at (112, 40).
  const Pose2 pose = GcsFromVehicle(100.0, 50.0, 0.0);
  const Eigen::Vector2d origin = CcsLocalOriginInGcs(pose, 12.0);
  EXPECT_NEAR((origin - Eigen::Vector2d(112.0, 50.0)).norm(), 0.0, 1e-12);
  const Eigen::Vector2d right = GcsFromCcsLocal(Eigen::Vector2d(10.0, 0.0), pose, 12.0);
  EXPECT_NEAR((right - Eigen::Vector2d(112.0, 40.0)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace omnihouse::geometry
