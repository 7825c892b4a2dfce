// SPDX-License-Identifier: MIT
#include "omnihouse/geometry/line2.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace omnihouse::geometry {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Line2, FactoriesNormalize) {
  const auto line = Line2::FromCoefficients(3.0, 4.0, 10.0);
  ASSERT_TRUE(line.has_value());
  EXPECT_NEAR(line->a * line->a + line->b * line->b, 1.0, 1e-15);
  EXPECT_NEAR(line->c, 2.0, 1e-15);
  EXPECT_FALSE(Line2::FromCoefficients(0.0, 0.0, 1.0).has_value());
  EXPECT_FALSE(Line2::FromCoefficients(NAN, 1.0, 1.0).has_value());
  EXPECT_FALSE(Line2::ThroughPoints(Eigen::Vector2d(1, 2), Eigen::Vector2d(1, 2)).has_value());
  EXPECT_FALSE(Line2::FromPointAndDirection(Eigen::Vector2d(1, 2), Eigen::Vector2d::Zero()));
}

TEST(Line2, ThroughPointsOrientationAndSigns) {
  // The x-axis travelled towards +x: y = 0, the left side (+y) is positive.
  const Line2 line = *Line2::ThroughPoints(Eigen::Vector2d(0, 0), Eigen::Vector2d(5, 0));
  EXPECT_NEAR((line.Direction() - Eigen::Vector2d(1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((line.Normal() - Eigen::Vector2d(0, 1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(line.SignedDistance(Eigen::Vector2d(3, 2)), 2.0, 1e-15);
  EXPECT_NEAR(line.SignedDistance(Eigen::Vector2d(3, -7)), -7.0, 1e-15);
  EXPECT_NEAR((line.Project(Eigen::Vector2d(3, -7)) - Eigen::Vector2d(3, 0)).norm(), 0.0, 1e-15);
}

TEST(Line2, RandomLinesIdentities) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> xy(-500.0, 500.0);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector2d p(xy(rng), xy(rng)), q(xy(rng), xy(rng)), r(xy(rng), xy(rng));
    const Line2 line = *Line2::ThroughPoints(p, q);
    EXPECT_NEAR(line.Normal().norm(), 1.0, 1e-12);
    EXPECT_NEAR(line.SignedDistance(p), 0.0, 1e-9);
    EXPECT_NEAR(line.SignedDistance(q), 0.0, 1e-9);
    EXPECT_NEAR((line.Direction() - (q - p).normalized()).norm(), 0.0, 1e-12);
    // Projection: on the line, and r - foot is along the normal with the signed distance.
    const Eigen::Vector2d foot = line.Project(r);
    EXPECT_NEAR(line.SignedDistance(foot), 0.0, 1e-9);
    EXPECT_NEAR((r - foot).dot(line.Direction()), 0.0, 1e-9);
    EXPECT_NEAR((r - foot).dot(line.Normal()), line.SignedDistance(r), 1e-9);
    // Perpendicular through r meets the line at the foot.
    const Line2 perp = line.PerpendicularThrough(r);
    EXPECT_NEAR(perp.SignedDistance(r), 0.0, 1e-9);
    EXPECT_NEAR(perp.Direction().dot(line.Direction()), 0.0, 1e-12);
    const auto meet = line.Intersect(perp);
    ASSERT_TRUE(meet.has_value());
    EXPECT_NEAR((*meet - foot).norm(), 0.0, 1e-9);
    // Parallel through r keeps the direction and never meets the line.
    const Line2 par = line.ParallelThrough(r);
    EXPECT_NEAR(par.SignedDistance(r), 0.0, 1e-9);
    EXPECT_NEAR((par.Direction() - line.Direction()).norm(), 0.0, 1e-15);
    EXPECT_FALSE(line.Intersect(par).has_value());
    // Generic intersection: both lines pass through the meeting point.
    const Line2 other = *Line2::ThroughPoints(r, p);
    const auto x = line.Intersect(other);
    if (x) {
      EXPECT_NEAR(line.SignedDistance(*x), 0.0, 1e-6);
      EXPECT_NEAR(other.SignedDistance(*x), 0.0, 1e-6);
    }
  }
}

TEST(Line2, IntersectEdgeCases) {
  const Line2 x_axis = *Line2::FromCoefficients(0, 1, 0);
  const Line2 y_axis = *Line2::FromCoefficients(1, 0, -2);  // x = 2
  EXPECT_NEAR((*x_axis.Intersect(y_axis) - Eigen::Vector2d(2, 0)).norm(), 0.0, 1e-15);
  EXPECT_FALSE(x_axis.Intersect(x_axis).has_value());  // coincident
  const Line2 flipped{-x_axis.a, -x_axis.b, -x_axis.c};  // same line, opposite direction
  EXPECT_FALSE(x_axis.Intersect(flipped).has_value());
}

// Points along a segment at angle angle_rad with Gaussian orthogonal noise sigma_cm.
std::vector<Eigen::Vector2d> NoisyWall(double angle_rad, double sigma_cm, int n, std::mt19937& rng,
                                       Line2* truth) {
  const Eigen::Vector2d origin(120.0, -40.0);
  const Eigen::Vector2d dir(std::cos(angle_rad), std::sin(angle_rad));
  const Eigen::Vector2d normal(-dir.y(), dir.x());
  std::normal_distribution<double> noise(0.0, sigma_cm);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < n; ++i) {
    points.push_back(origin + (300.0 * i / (n - 1)) * dir + noise(rng) * normal);
  }
  *truth = *Line2::FromPointAndDirection(origin, dir);
  return points;
}

TEST(FitLine, RecoversWallsAtEveryOrientation) {
  std::mt19937 rng(23);
  for (int k = 0; k < 360; ++k) {
    const double angle = k * kPi / 180.0;
    Line2 truth;
    const auto points = NoisyWall(angle, 0.5, 200, rng, &truth);
    const auto fit = FitLine(points);
    ASSERT_TRUE(fit.has_value());
    EXPECT_EQ(fit->num_points, 200);
    EXPECT_GT(fit->line.Direction().dot(truth.Direction()), 0.0);  // oriented first -> last
    const double angle_error = std::asin(std::min(
        1.0, std::abs(fit->line.Direction().x() * truth.Direction().y() -
                      fit->line.Direction().y() * truth.Direction().x())));
    EXPECT_LT(angle_error, 0.005) << "wall angle " << k << " deg";
    EXPECT_NEAR(fit->rms_residual, 0.5, 0.1);
    EXPECT_GE(fit->max_abs_residual, fit->rms_residual);
    EXPECT_NEAR(truth.SignedDistance(fit->mean), 0.0, 0.2);
    EXPECT_NEAR(fit->line.SignedDistance(fit->mean), 0.0, 1e-9);
  }
}

TEST(FitLine, ExactPointsGiveZeroResidual) {
  const std::vector<Eigen::Vector2d> points = {{0, 0}, {1, 1}, {2, 2}, {5, 5}};
  const auto fit = FitLine(points);
  ASSERT_TRUE(fit.has_value());
  EXPECT_NEAR(fit->max_abs_residual, 0.0, 1e-12);
  EXPECT_NEAR((fit->line.Direction() - Eigen::Vector2d(1, 1).normalized()).norm(), 0.0, 1e-12);
  // Two distinct points are enough; repeated copies do not matter.
  EXPECT_TRUE(FitLine({{3, 4}, {3, 4}, {3, 9}}).has_value());
}

TEST(FitLine, DegenerateInputs) {
  EXPECT_FALSE(FitLine({}).has_value());
  EXPECT_FALSE(FitLine({{1, 2}}).has_value());
  EXPECT_FALSE(FitLine({{1, 2}, {1, 2}, {1, 2}}).has_value());
  EXPECT_FALSE(FitLine({{1, 2}, {NAN, 2}}).has_value());
}

TEST(FitLineYOnX, AgreesOnShallowWallsFailsOnVerticalOnes) {
  std::mt19937 rng(29);
  Line2 truth;
  // A nearly horizontal wall: both fits are good.
  const auto shallow = NoisyWall(0.1, 0.5, 200, rng, &truth);
  const auto lse = FitLineYOnX(shallow);
  const auto tls = FitLine(shallow);
  ASSERT_TRUE(lse && tls);
  EXPECT_GT(std::abs(lse->line.Direction().dot(tls->line.Direction())), 1.0 - 1e-6);
  EXPECT_GT(lse->line.Direction().x(), 0.0);
  // An exactly vertical wall: no y = a_0 + a_1 x exists.
  const std::vector<Eigen::Vector2d> vertical = {{5, 0}, {5, 10}, {5, 20}};
  EXPECT_FALSE(FitLineYOnX(vertical).has_value());
  EXPECT_TRUE(FitLine(vertical).has_value());
  // Vertical and near-vertical noisy walls: y-on-x regression minimizes the wrong residuals and
  // tilts by 10-30 mrad here (its slope is diluted by the noise in x); TLS stays within a milliradian.
  const auto angle_to_truth = [&](const Line2& l) {
    return std::acos(std::min(1.0, std::abs(l.Direction().dot(truth.Direction()))));
  };
  for (const double angle_deg : {90.0, 89.8}) {
    const auto steep = NoisyWall(angle_deg * kPi / 180.0, 0.5, 200, rng, &truth);
    const auto steep_lse = FitLineYOnX(steep);
    const auto steep_tls = FitLine(steep);
    ASSERT_TRUE(steep_lse && steep_tls);
    EXPECT_LT(angle_to_truth(steep_tls->line), 0.003) << angle_deg << " deg";
    EXPECT_GT(angle_to_truth(steep_lse->line), 0.005) << angle_deg << " deg";
    EXPECT_GT(steep_lse->rms_residual, 1.5 * steep_tls->rms_residual) << angle_deg << " deg";
  }
}

}  // namespace
}  // namespace omnihouse::geometry
