// SPDX-License-Identifier: MIT
#pragma once

// Odometer drift calibration and position correction, §3.3 (Chen and Tsai's method).
//
// The thesis' curve (3.32) must have been fitted through the origin: its a_0 = -8.1e-5 cm is
// zero to the table's precision, while an unconstrained cubic fit of Table 3.2 has a_0 = 0.609 cm.
// FitDriftCurve through the origin (the default) reproduces (3.32) to within 0.024 cm over
// 0..150 cm (worst at 91 cm); the plain fit differs from it by up to 0.609 cm (at 0 cm; 0.100 cm
// within the table's 30..150 cm). The residual 0.024 cm suggests the thesis fitted slightly
// different numbers (e.g. the unrounded per-trial measurements) rather than another method.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "omnihouse/geometry/pose2.h"

namespace omnihouse::odometry {

// (3.34) d_y = a_0 + a_1 D + a_2 D^2 + a_3 D^3: the vehicle's leftward deviation d_y (cm) from a
// straight commanded move of D cm. coeffs[k] = a_k, in cm^(1-k).
struct DriftCurve {
  std::array<double, 4> coeffs{};

  // d_y in cm after moving distance_cm forward (meaningful over the calibrated range only).
  double DeviationCm(double distance_cm) const;
  // d(d_y)/dD at distance_cm: the tangent of the angle the path has turned left by there.
  double Slope(double distance_cm) const;
};

// (3.32) f(x) = -0.0000014478x^3 + 0.000379467x^2 - 0.002033815x - 0.000081164, the thesis'
// drift curve fitted to Table 3.2.
DriftCurve ThesisDriftCurve();

// One row of a drift calibration experiment (Alg. 3.1): mean leftward deviation after a move.
struct DriftSample {
  double distance_cm = 0.0;   // commanded straight move
  double deviation_cm = 0.0;  // mean perpendicular distance of the end point from the line L,
                              // positive to the left
};

// Table 3.2 of the thesis: 13 rows, 30..150 cm in steps of 10 cm.
std::vector<DriftSample> ThesisTable32();

// Options of FitDriftCurve.
struct DriftFitOptions {
  // Degree of the fitted polynomial, [1, 3]; the higher coefficients of the curve stay 0.
  int degree = 3;
  // Force d_y(0) = 0 (a_0 = 0): no move, no deviation. Needed to reproduce (3.32).
  bool through_origin = true;

  // The first violated constraint as a message; empty when the options are valid.
  std::string Check() const;
};

// A fitted drift curve and its residuals over the calibration samples (cm).
struct DriftCurveFit {
  DriftCurve curve;
  double rms_residual_cm = 0.0;
  double max_abs_residual_cm = 0.0;
  int num_samples = 0;
};

// §3.3.2: least-squares fit of (3.34) to measured deviations (3.22)-(3.31), by
// geometry::FitPolynomial. nullopt for invalid options, sizes that differ, non-finite values
// or too few distinct distances for the degree.
std::optional<DriftCurveFit> FitDriftCurve(const std::vector<double>& distances_cm,
                                           const std::vector<double>& deviations_cm,
                                           const DriftFitOptions& options = {});
// The same over experiment rows such as ThesisTable32().
std::optional<DriftCurveFit> FitDriftCurve(const std::vector<DriftSample>& samples,
                                           const DriftFitOptions& options = {});

// (3.33): the commanded straight-move distance D from p1 to the goal p2 (GCS, cm).
double MoveDistanceCm(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2);

// (3.35)-(3.36): where the vehicle really ends after a straight move of distance_cm >= 0 from the
// (already corrected) position p1_corrected (GCS, cm) with forward heading heading_rad
// (counter-clockwise from +x; the thesis' theta of §3.3.3): D ahead plus d_y(D) to the left.
Eigen::Vector2d CorrectedPosition(const Eigen::Vector2d& p1_corrected, double heading_rad,
                                  double distance_cm, const DriftCurve& curve);

// The corrected vehicle pose (GCS from VCS) after a straight move of distance_cm >= 0 from the
// corrected pose gcs_from_vcs: the position of (3.35)-(3.36), and, beyond the thesis, the heading
// turned left by atan(d_y'(D)), the direction the drifting path ends in.
geometry::Pose2 CorrectedPose(const geometry::Pose2& gcs_from_vcs, double distance_cm, const DriftCurve& curve);

}  // namespace omnihouse::odometry
