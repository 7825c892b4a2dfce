// SPDX-License-Identifier: MIT
#include "omnihouse/geometry/polyfit.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace omnihouse::geometry {
namespace {

double Cubic(double x) { return 1.5 - 0.25 * x + 0.03 * x * x - 0.0004 * x * x * x; }

TEST(PolynomialFitOptions, Check) {
  EXPECT_EQ(PolynomialFitOptions{}.Check(), "");
  EXPECT_NE(PolynomialFitOptions{.degree = -1}.Check(), "");
  const PolynomialFitOptions too_high{.degree = PolynomialFitOptions::kMaxDegree + 1};
  EXPECT_NE(too_high.Check(), "");
  const PolynomialFitOptions constant_through_origin{.degree = 0, .through_origin = true};
  EXPECT_NE(constant_through_origin.Check(), "");
  EXPECT_EQ(PolynomialFitOptions{.degree = 0}.Check(), "");
}

TEST(FitPolynomial, RecoversAKnownCubicExactly) {
  std::vector<double> x, y;
  for (double xi = 10.0; xi <= 200.0; xi += 7.5) {
    x.push_back(xi);
    y.push_back(Cubic(xi));
  }
  const auto fit = FitPolynomial(x, y, {.degree = 3});
  ASSERT_TRUE(fit.has_value());
  ASSERT_EQ(fit->coeffs.size(), 4u);
  EXPECT_NEAR(fit->coeffs[0], 1.5, 1e-9);
  EXPECT_NEAR(fit->coeffs[1], -0.25, 1e-11);
  EXPECT_NEAR(fit->coeffs[2], 0.03, 1e-13);
  EXPECT_NEAR(fit->coeffs[3], -0.0004, 1e-15);
  EXPECT_LT(fit->max_abs_residual, 1e-9);
  EXPECT_LT(fit->rms_residual, 1e-9);
  EXPECT_EQ(fit->num_points, static_cast<int>(x.size()));
  EXPECT_EQ(fit->Degree(), 3);
  EXPECT_NEAR(fit->Evaluate(123.0), Cubic(123.0), 1e-9);
  // A higher degree than needed finds zero for the extra terms.
  const auto quintic = FitPolynomial(x, y, {.degree = 5});
  ASSERT_TRUE(quintic.has_value());
  EXPECT_LT(quintic->max_abs_residual, 1e-8);
  EXPECT_NEAR(quintic->coeffs[5], 0.0, 1e-14);
}

TEST(FitPolynomial, ThroughOriginPinsA0ToZero) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<double> x, y;
  for (double xi = 30.0; xi <= 150.0; xi += 10.0) {
    x.push_back(xi);
    y.push_back(Cubic(xi) + noise(rng));  // Cubic(0) = 1.5, so the constraint really bites
  }
  for (int degree = 1; degree <= 5; ++degree) {
    const auto fit = FitPolynomial(x, y, {.degree = degree, .through_origin = true});
    ASSERT_TRUE(fit.has_value());
    EXPECT_EQ(fit->coeffs[0], 0.0) << "degree " << degree;
    EXPECT_EQ(fit->Evaluate(0.0), 0.0);
  }
  // Exact recovery of a polynomial that does vanish at 0, with negative x too.
  std::vector<double> xs, ys;
  for (double xi = -40.0; xi <= 90.0; xi += 5.0) {
    xs.push_back(xi);
    ys.push_back(Cubic(xi) - 1.5);
  }
  const auto fit = FitPolynomial(xs, ys, {.degree = 3, .through_origin = true});
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->coeffs[0], 0.0);
  EXPECT_NEAR(fit->coeffs[1], -0.25, 1e-12);
  EXPECT_NEAR(fit->coeffs[3], -0.0004, 1e-16);
}

TEST(FitPolynomial, AgreesWithNormalEquationsOnWellConditionedData) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> coeff(-2.0, 2.0);
  std::uniform_real_distribution<double> xs(-2.0, 2.0);
  std::normal_distribution<double> noise(0.0, 0.1);
  for (int trial = 0; trial < 200; ++trial) {
    const double c0 = coeff(rng), c1 = coeff(rng), c2 = coeff(rng), c3 = coeff(rng);
    std::vector<double> x, y;
    for (int i = 0; i < 40; ++i) {
      const double xi = xs(rng);
      x.push_back(xi);
      y.push_back(c0 + xi * (c1 + xi * (c2 + xi * c3)) + noise(rng));
    }
    for (bool through_origin : {false, true}) {
      const PolynomialFitOptions options{.degree = 3, .through_origin = through_origin};
      const auto qr = FitPolynomial(x, y, options);
      const auto ne = NormalEquationsFit(x, y, options);
      ASSERT_TRUE(qr && ne);
      for (int k = 0; k <= 3; ++k) EXPECT_NEAR(qr->coeffs[k], ne->coeffs[k], 1e-9);
      EXPECT_NEAR(qr->rms_residual, ne->rms_residual, 1e-12);
    }
  }
}

TEST(FitPolynomial, DegenerateInputs) {
  const PolynomialFitOptions cubic{.degree = 3};
  // Fewer points than unknowns.
  EXPECT_FALSE(FitPolynomial({1, 2, 3}, {1, 2, 3}, cubic).has_value());
  EXPECT_FALSE(NormalEquationsFit({1, 2, 3}, {1, 2, 3}, cubic).has_value());
  EXPECT_FALSE(FitPolynomial({}, {}, cubic).has_value());
  // Enough points but too few distinct x.
  EXPECT_FALSE(FitPolynomial({1, 1, 2, 2, 3, 3}, {1, 2, 3, 4, 5, 6}, cubic).has_value());
  EXPECT_FALSE(NormalEquationsFit({1, 1, 2, 2, 3, 3}, {1, 2, 3, 4, 5, 6}, cubic).has_value());
  // Through the origin, x = 0 constrains nothing.
  const PolynomialFitOptions origin_quadratic{.degree = 2, .through_origin = true};
  EXPECT_FALSE(FitPolynomial({0, 0, 5}, {0, 0, 1}, origin_quadratic).has_value());
  EXPECT_TRUE(FitPolynomial({0, 4, 5}, {0, 1, 1}, origin_quadratic).has_value());
  // Non-finite values, mismatched sizes, bad options.
  EXPECT_FALSE(FitPolynomial({1, 2, 3, NAN}, {1, 2, 3, 4}, cubic).has_value());
  EXPECT_FALSE(FitPolynomial({1, 2, 3, 4}, {1, 2, INFINITY, 4}, cubic).has_value());
  EXPECT_FALSE(FitPolynomial({1, 2, 3, 4, 5}, {1, 2, 3, 4}, cubic).has_value());
  EXPECT_FALSE(FitPolynomial({1, 2, 3, 4}, {1, 2, 3, 4}, {.degree = -1}).has_value());
  // Degree 0 is the mean, even from one distinct x.
  const auto mean = FitPolynomial({7, 7, 7}, {1, 2, 6}, {.degree = 0});
  ASSERT_TRUE(mean.has_value());
  EXPECT_NEAR(mean->coeffs[0], 3.0, 1e-15);
}

}  // namespace
}  // namespace omnihouse::geometry
