// SPDX-License-Identifier: MIT
#include "omnihouse/odometry/drift.h"

#include <cmath>

#include "omnihouse/geometry/polyfit.h"

namespace omnihouse::odometry {

double DriftCurve::DeviationCm(double distance_cm) const {
  const double d = distance_cm;
  return ((coeffs[3] * d + coeffs[2]) * d + coeffs[1]) * d + coeffs[0];
}

double DriftCurve::Slope(double distance_cm) const {
  const double d = distance_cm;
  return (3.0 * coeffs[3] * d + 2.0 * coeffs[2]) * d + coeffs[1];
}

DriftCurve ThesisDriftCurve() {
  return DriftCurve{{-0.000081164, -0.002033815, 0.000379467, -0.0000014478}};
}

std::vector<DriftSample> ThesisTable32() {
  return {{30, 0.31},  {40, 0.41},  {50, 0.83},  {60, 0.88},  {70, 0.93},
          {80, 1.38},  {90, 1.93},  {100, 2.14}, {110, 2.55}, {120, 2.70},
          {130, 2.90}, {140, 3.2},  {150, 3.32}};
}

std::string DriftFitOptions::Check() const {
  if (degree < 1 || degree > 3) {
    return "DriftFitOptions.degree must be in [1, 3], got " + std::to_string(degree);
  }
  return "";
}

std::optional<DriftCurveFit> FitDriftCurve(const std::vector<double>& distances_cm,
                                           const std::vector<double>& deviations_cm,
                                           const DriftFitOptions& options) {
  if (!options.Check().empty()) return std::nullopt;
  const std::optional<geometry::PolynomialFit> poly = geometry::FitPolynomial(
      distances_cm, deviations_cm,
      {.degree = options.degree, .through_origin = options.through_origin});
  if (!poly) return std::nullopt;
  DriftCurveFit fit;
  for (int k = 0; k <= poly->Degree(); ++k) fit.curve.coeffs[k] = poly->coeffs[k];
  fit.rms_residual_cm = poly->rms_residual;
  fit.max_abs_residual_cm = poly->max_abs_residual;
  fit.num_samples = poly->num_points;
  return fit;
}

std::optional<DriftCurveFit> FitDriftCurve(const std::vector<DriftSample>& samples,
                                           const DriftFitOptions& options) {
  std::vector<double> distances, deviations;
  distances.reserve(samples.size());
  deviations.reserve(samples.size());
  for (const DriftSample& s : samples) {
    distances.push_back(s.distance_cm);
    deviations.push_back(s.deviation_cm);
  }
  return FitDriftCurve(distances, deviations, options);
}

double MoveDistanceCm(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2) {
  return (p2 - p1).norm();
}

Eigen::Vector2d CorrectedPosition(const Eigen::Vector2d& p1_corrected, double heading_rad,
                                  double distance_cm, const DriftCurve& curve) {
  const double d_y = curve.DeviationCm(distance_cm);  // (3.34)
  const double c = std::cos(heading_rad);
  const double s = std::sin(heading_rad);
  return Eigen::Vector2d(distance_cm * c - d_y * s + p1_corrected.x(),   // (3.35)
                         distance_cm * s + d_y * c + p1_corrected.y());  // (3.36)
}

geometry::Pose2 CorrectedPose(const geometry::Pose2& gcs_from_vcs, double distance_cm, const DriftCurve& curve) {
  const double heading = geometry::HeadingRad(gcs_from_vcs);
  const Eigen::Vector2d p = CorrectedPosition(gcs_from_vcs.translation, heading, distance_cm, curve);
  return geometry::GcsFromVehicle(p.x(), p.y(), heading + std::atan(curve.Slope(distance_cm)));
}

}  // namespace omnihouse::odometry
