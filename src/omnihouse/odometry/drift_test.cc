// SPDX-License-Identifier: MIT
#include "omnihouse/odometry/drift.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace omnihouse::odometry {
namespace {

// Max |a(x) - b(x)| over from_cm..150 cm sampled every 0.5 cm.
double MaxDifference(const DriftCurve& a, const DriftCurve& b, double* at_cm = nullptr,
                     double from_cm = 0.0) {
  double worst = 0.0;
  for (double x = from_cm; x <= 150.0; x += 0.5) {
    const double diff = std::abs(a.DeviationCm(x) - b.DeviationCm(x));
    if (diff > worst) {
      worst = diff;
      if (at_cm) *at_cm = x;
    }
  }
  return worst;
}

TEST(ThesisDriftCurve, MatchesEq332) {
  const DriftCurve curve = ThesisDriftCurve();
  const double x = 100.0;
  const double f = -0.0000014478 * x * x * x + 0.000379467 * x * x - 0.002033815 * x - 0.000081164;
  EXPECT_NEAR(curve.DeviationCm(x), f, 1e-12);
  EXPECT_NEAR(curve.DeviationCm(0.0), -0.000081164, 1e-15);
}

TEST(ThesisTable32, HasTheThirteenRows) {
  const auto table = ThesisTable32();
  ASSERT_EQ(table.size(), 13u);
  EXPECT_EQ(table.front().distance_cm, 30.0);
  EXPECT_EQ(table.front().deviation_cm, 0.31);
  EXPECT_EQ(table.back().distance_cm, 150.0);
  EXPECT_EQ(table.back().deviation_cm, 3.32);
  for (size_t i = 0; i < table.size(); ++i) EXPECT_EQ(table[i].distance_cm, 30.0 + 10.0 * i);
}

TEST(FitDriftCurve, ThroughOriginReproducesEq332) {
  const auto fit = FitDriftCurve(ThesisTable32());
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->num_samples, 13);
  EXPECT_EQ(fit->curve.coeffs[0], 0.0);
  double at = 0.0;
  const double max_diff = MaxDifference(fit->curve, ThesisDriftCurve(), &at);
  RecordProperty("max_diff_cm", std::to_string(max_diff));
  // Measured: 0.0240 cm at x = 91 cm.
  EXPECT_LT(max_diff, 0.03) << "at x = " << at << " cm";
  EXPECT_GT(max_diff, 0.02);
  EXPECT_LT(fit->rms_residual_cm, 0.12);  // measured 0.112 cm over the 13 rows
}

TEST(FitDriftCurve, PlainFitDoesNotReproduceEq332) {
  const auto fit = FitDriftCurve(ThesisTable32(), {.through_origin = false});
  ASSERT_TRUE(fit.has_value());
  double at = 0.0;
  const double max_diff = MaxDifference(fit->curve, ThesisDriftCurve(), &at);
  RecordProperty("max_diff_cm", std::to_string(max_diff));
  // Measured: 0.609 cm, at x = 0 (its a_0 = 0.609 cm); still 0.100 cm inside the table's
  // range (at x = 30 cm).
  EXPECT_GT(max_diff, 0.5) << "at x = " << at << " cm";
  EXPECT_NEAR(fit->curve.coeffs[0], 0.609, 0.001);
  EXPECT_GT(MaxDifference(fit->curve, ThesisDriftCurve(), nullptr, 30.0), 0.03);
}

TEST(DriftFitOptions, Check) {
  EXPECT_EQ(DriftFitOptions{}.Check(), "");
  EXPECT_EQ(DriftFitOptions{.degree = 1}.Check(), "");
  EXPECT_NE(DriftFitOptions{.degree = 0}.Check().find("degree"), std::string::npos);
  EXPECT_NE(DriftFitOptions{.degree = 4}.Check().find("degree"), std::string::npos);
}

TEST(FitDriftCurve, RejectsBadInput) {
  EXPECT_FALSE(FitDriftCurve(ThesisTable32(), {.degree = 4}).has_value());
  EXPECT_FALSE(FitDriftCurve(ThesisTable32(), {.degree = 0}).has_value());
  EXPECT_FALSE(FitDriftCurve({30.0, 40.0}, {0.3, 0.4}).has_value());
  EXPECT_FALSE(FitDriftCurve({30.0, 40.0, 50.0}, {0.3, 0.4}).has_value());
  const auto linear = FitDriftCurve({30.0, 60.0}, {0.3, 0.6}, {.degree = 1});
  ASSERT_TRUE(linear.has_value());
  EXPECT_NEAR(linear->curve.coeffs[1], 0.01, 1e-15);
  EXPECT_EQ(linear->curve.coeffs[2], 0.0);
  EXPECT_EQ(linear->curve.coeffs[3], 0.0);
}

TEST(CorrectedPosition, MatchesEq335And336) {
  const DriftCurve curve = ThesisDriftCurve();
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> xy(-500.0, 500.0), theta(-3.2, 3.2), dist(0.0, 150.0);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector2d p1(xy(rng), xy(rng));
    const double th = theta(rng), D = dist(rng);
    const double d_y = curve.DeviationCm(D);
    const Eigen::Vector2d p2 = CorrectedPosition(p1, th, D, curve);
    EXPECT_NEAR(p2.x(), D * std::cos(th) - d_y * std::sin(th) + p1.x(), 1e-9);  // (3.35)
    EXPECT_NEAR(p2.y(), D * std::sin(th) + d_y * std::cos(th) + p1.y(), 1e-9);  // (3.36)
  }
  // Facing +x, the deviation is towards +y (the vehicle's left).
  const Eigen::Vector2d p = CorrectedPosition({0.0, 0.0}, 0.0, 100.0, curve);
  EXPECT_NEAR(p.x(), 100.0, 1e-12);
  EXPECT_NEAR(p.y(), curve.DeviationCm(100.0), 1e-12);
  EXPECT_GT(p.y(), 2.0);
  EXPECT_NEAR(MoveDistanceCm({1.0, 2.0}, {4.0, 6.0}), 5.0, 1e-15);
}

// A vehicle drives a seeded sequence of straight moves of 20-150 cm with turns between them. Its
// true end point of each move is displaced leftward by (3.32); the raw odometer only knows the
// commands; the corrected odometer applies (3.33)-(3.36) with the curve fitted to Table 3.2.
struct PathErrors {
  std::vector<double> raw_cm;        // |raw - truth| after each move
  std::vector<double> corrected_cm;  // |corrected - truth| after each move
};

PathErrors DrivePath(int moves, unsigned seed) {
  const DriftCurve truth_curve = ThesisDriftCurve();
  const DriftCurve fitted = FitDriftCurve(ThesisTable32())->curve;
  // mt19937's output is fixed by the standard (its distributions are not), so this is portable.
  std::mt19937 rng(seed);
  const auto uniform = [&rng](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng()) / 4294967296.0);
  };
  Eigen::Vector2d p_true(0.0, 0.0), p_raw(0.0, 0.0), p_corrected(0.0, 0.0);
  double heading = 0.3;
  PathErrors errors;
  for (int move = 0; move < moves; ++move) {
    const double D = uniform(20.0, 150.0);
    const Eigen::Vector2d forward(std::cos(heading), std::sin(heading));
    const Eigen::Vector2d left(-forward.y(), forward.x());
    p_true += D * forward + truth_curve.DeviationCm(D) * left;
    p_raw += D * forward;
    p_corrected = CorrectedPosition(p_corrected, heading, D, fitted);
    errors.raw_cm.push_back((p_raw - p_true).norm());
    errors.corrected_cm.push_back((p_corrected - p_true).norm());
    heading += uniform(-std::numbers::pi, std::numbers::pi);
  }
  return errors;
}

double Max(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

TEST(CorrectedPosition, DriftingPathIsCorrectedByTheCalibratedCurve) {
  // A lap of four moves. The fitted curve differs from (3.32) by at most 0.024 cm per move over
  // 20..150 cm, so four moves stay within 0.1 cm for any seed; measured: raw 3.36, corrected
  // 0.035 cm.
  const PathErrors errors = DrivePath(4, 2010);
  RecordProperty("max_raw_error_cm", std::to_string(Max(errors.raw_cm)));
  RecordProperty("max_corrected_error_cm", std::to_string(Max(errors.corrected_cm)));
  EXPECT_GT(Max(errors.raw_cm), 1.0);
  EXPECT_LT(Max(errors.corrected_cm), 0.1);
}

TEST(CorrectedPosition, CorrectionErrorGrowsAtMostByTheCurveMismatchPerMove) {
  // Over a long path the residual error is a sum of per-move curve mismatches, so it grows (like a
  // random walk, with the turns). Measured: after 20 moves raw 10.7 cm, corrected 0.103 cm; after
  // 100 moves raw 24.9 cm, corrected 0.165 cm.
  const DriftCurve fitted = FitDriftCurve(ThesisTable32())->curve;
  const double per_move_cm = MaxDifference(fitted, ThesisDriftCurve(), nullptr, 20.0);
  EXPECT_LT(per_move_cm, 0.025);
  const PathErrors errors = DrivePath(100, 2010);
  for (size_t k = 0; k < errors.corrected_cm.size(); ++k) {
    EXPECT_LE(errors.corrected_cm[k], (k + 1) * per_move_cm + 1e-9) << "after move " << k + 1;
  }
  const PathErrors twenty = DrivePath(20, 2010);
  RecordProperty("max_raw_error_cm_20", std::to_string(Max(twenty.raw_cm)));
  RecordProperty("max_corrected_error_cm_20", std::to_string(Max(twenty.corrected_cm)));
  EXPECT_GT(Max(twenty.raw_cm), 5.0);
  EXPECT_LT(Max(twenty.corrected_cm), 0.15);
}

}  // namespace
}  // namespace omnihouse::odometry
