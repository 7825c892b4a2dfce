// SPDX-License-Identifier: MIT
#include "omnihouse/camera/landmark_calibration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include <Eigen/Dense>
#include <ceres/ceres.h>

namespace omnihouse::camera {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

std::string Describe(const Landmark& l, size_t index) {
  return "landmark " + (l.id.empty() ? "#" + std::to_string(index) : "\"" + l.id + "\"");
}

// The lean's two parameters are kept when they explain the residual beyond chance at this level.
constexpr double kLeanSignificance = 0.01;

// The value F(2, m) exceeds with probability alpha: its tail is (1 + 2 f / m)^(-m / 2) exactly.
double FisherF2Quantile(double alpha, double m) { return m / 2.0 * (std::pow(alpha, -2.0 / m) - 1.0); }

Eigen::Matrix3d TiltMatrix(const Eigen::Vector2d& tilt_rad) {
  const double angle = tilt_rad.norm();
  if (!(angle > 0.0)) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, Eigen::Vector3d(tilt_rad.x() / angle, tilt_rad.y() / angle, 0.0)).toRotationMatrix();
}

// The landmarks as a camera leaning by tilt_rad sees them: positions in its own frame.
std::vector<Landmark> InCameraFrame(const std::vector<Landmark>& landmarks, const Eigen::Vector2d& tilt_rad) {
  const Eigen::Matrix3d r = TiltMatrix(tilt_rad);
  std::vector<Landmark> out = landmarks;
  for (Landmark& l : out) l.p_in_ccs_cm = r * l.p_in_ccs_cm;
  return out;
}

// The pixel residuals (x, y per landmark) of the linear fit (3.17) in the frame of a camera
// leaning by the two parameters: Levenberg-Marquardt's residual over the lean alone (the fit
// solves the rest exactly for each lean tried).
struct LeanResiduals {
  const std::vector<Landmark>* landmarks;
  LandmarkCalibrationOptions options;
  bool operator()(double const* const* lean, double* residuals) const {
    const Eigen::Vector2d tilt(lean[0][0], lean[0][1]);
    const std::vector<Landmark> seen = InCameraFrame(*landmarks, tilt);
    const auto fit = CalibrateFromLandmarks(seen, options);
    if (!fit) return false;
    for (size_t k = 0; k < seen.size(); ++k) {
      const Eigen::Vector2d e = fit->camera.Project(RayOfPoint(seen[k].p_in_ccs_cm)) - seen[k].pixel;
      residuals[2 * k] = e.x();
      residuals[2 * k + 1] = e.y();
    }
    return true;
  }
};

}  // namespace

std::string LandmarkCalibrationOptions::Check() const {
  if (min_landmarks < 6) return "min_landmarks must be >= 6 (f_r has 6 coefficients)";
  if (width_px <= 0 || height_px <= 0) return "image width and height must be positive";
  if (!estimate_center && !known_center_px.allFinite()) return "known_center_px must be finite";
  if (!(max_rms_px > 0.0)) return "max_rms_px must be positive";
  return {};
}

std::string LandmarkCalibrationSummary::BriefReport() const {
  std::ostringstream out;
  out.precision(3);
  out << std::fixed << landmarks_used << " landmarks, RMS " << rms_px << " px, max " << max_px << " px";
  if (!worst_landmark.empty()) out << " (" << worst_landmark << ")";
  out.precision(1);
  out << ", elevations " << min_elevation_rad * kRadToDeg << " to " << max_elevation_rad * kRadToDeg << " deg";
  return out.str();
}

Result<LandmarkCalibration> CalibrateFromLandmarks(const std::vector<Landmark>& landmarks,
                                                   const LandmarkCalibrationOptions& options) {
  using R = Result<LandmarkCalibration>;
  if (const std::string error = options.Check(); !error.empty()) return R::Error("calibration options: " + error);
  if (static_cast<int>(landmarks.size()) < options.min_landmarks)
    return R::Error("too few landmarks: " + std::to_string(landmarks.size()) + " given, at least " +
                    std::to_string(options.min_landmarks) + " needed");

  const int n = static_cast<int>(landmarks.size());
  std::vector<double> theta(n), rho(n);
  for (int k = 0; k < n; ++k) {
    const Landmark& l = landmarks[k];
    if (!l.p_in_ccs_cm.allFinite() || !l.pixel.allFinite())
      return R::Error(Describe(l, k) + ": position and pixel must be finite numbers");
    if (l.pixel.x() < -0.5 || l.pixel.y() < -0.5 || l.pixel.x() > options.width_px - 0.5 ||
        l.pixel.y() > options.height_px - 0.5)
      return R::Error(Describe(l, k) + ": pixel (" + std::to_string(l.pixel.x()) + ", " +
                      std::to_string(l.pixel.y()) + ") is outside the " + std::to_string(options.width_px) + "x" +
                      std::to_string(options.height_px) + " image");
    const double d = std::hypot(l.p_in_ccs_cm.x(), l.p_in_ccs_cm.y());  // D_k
    if (d < 1e-9) return R::Error(Describe(l, k) + ": lies on the mirror axis, its azimuth is undefined");
    theta[k] = std::atan2(l.p_in_ccs_cm.y(), l.p_in_ccs_cm.x());
    rho[k] = std::atan(l.p_in_ccs_cm.z() / d);  // (3.15)
  }
  const auto [lo, hi] = std::minmax_element(rho.begin(), rho.end());
  if (*hi - *lo < 1e-6) return R::Error("landmarks: all lie at one elevation; f_r cannot be fitted");

  LandmarkCalibration out;
  RadialPolynomial& f = out.camera.radial;
  f.rho_center_rad = 0.5 * (*lo + *hi);
  f.rho_scale_rad = 0.5 * (*hi - *lo);
  constexpr int kCoeffs = RadialPolynomial::kDegree + 1;
  const int unknowns = kCoeffs + (options.estimate_center ? 2 : 0);

  // With the centre estimated: (3.17) in both image coordinates, rows u_k and v_k, columns
  // c_0..c_5, u_0, v_0. With the centre known: the thesis' one-dimensional (3.17) over r_k (3.16).
  const int rows = options.estimate_center ? 2 * n : n;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(rows, unknowns);
  Eigen::VectorXd y(rows);
  for (int k = 0; k < n; ++k) {
    const double s = (rho[k] - f.rho_center_rad) / f.rho_scale_rad;
    double power = 1.0;
    for (int j = 0; j < kCoeffs; ++j, power *= s) {
      if (options.estimate_center) {
        a(2 * k, j) = power * std::cos(theta[k]);
        a(2 * k + 1, j) = power * std::sin(theta[k]);
      } else {
        a(k, j) = power;
      }
    }
    if (options.estimate_center) {
      a(2 * k, kCoeffs) = 1.0;
      a(2 * k + 1, kCoeffs + 1) = 1.0;
      y.segment<2>(2 * k) = landmarks[k].pixel;
    } else {
      y(k) = (landmarks[k].pixel - options.known_center_px).norm();  // (3.16)
    }
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  qr.setThreshold(1e-10);
  if (qr.rank() < unknowns)
    return R::Error("landmarks: too few distinct elevations and azimuths to fix f_r" +
                    std::string(options.estimate_center ? " and the image centre" : "") + " (rank " +
                    std::to_string(qr.rank()) + " of " + std::to_string(unknowns) + ")");
  const Eigen::VectorXd x = qr.solve(y);
  for (int j = 0; j < kCoeffs; ++j) f.coeffs[j] = x[j];
  out.camera.center_px =
      options.estimate_center ? Eigen::Vector2d(x[kCoeffs], x[kCoeffs + 1]) : options.known_center_px;
  out.camera.min_elevation_rad = *lo;
  out.camera.max_elevation_rad = *hi;
  out.camera.width_px = options.width_px;
  out.camera.height_px = options.height_px;

  // A radial stretching function must grow with elevation over the whole range, or the table could
  // not be inverted: landmarks whose positions and pixels do not belong together end here.
  constexpr int kMonotonicitySamples = 200;
  for (int k = 0; k <= kMonotonicitySamples; ++k) {
    const double r = *lo + k * (*hi - *lo) / kMonotonicitySamples;
    if (!(f.Derivative(r) > 0.0))
      return R::Error("landmarks: the fitted f_r does not grow with elevation at " +
                      std::to_string(r * kRadToDeg) +
                      " deg; do the positions (in the camera's CCS) and the pixels belong together?");
  }

  LandmarkCalibrationSummary& summary = out.summary;
  summary.landmarks_used = n;
  summary.min_elevation_rad = *lo;
  summary.max_elevation_rad = *hi;
  double sum_sq = 0.0;
  for (int k = 0; k < n; ++k) {
    const double e = (out.camera.Project({theta[k], rho[k]}) - landmarks[k].pixel).norm();
    summary.residuals_px.push_back(e);
    sum_sq += e * e;
    if (e > summary.max_px) {
      summary.max_px = e;
      summary.worst_landmark = Describe(landmarks[k], k);
    }
  }
  summary.rms_px = std::sqrt(sum_sq / n);
  if (summary.rms_px > options.max_rms_px) {
    return R::Error("landmarks: the fit leaves an RMS residual of " + std::to_string(summary.rms_px) + " px (max " +
                    std::to_string(summary.max_px) + " px at " + summary.worst_landmark + "), more than " +
                    std::to_string(options.max_rms_px) +
                    " px: the positions (in the camera's CCS) and pixels do not fit one camera");
  }
  return out;
}

Eigen::Matrix3d TiltedCamera::CameraFromCcs() const { return TiltMatrix(tilt_rad); }

Eigen::Vector2d TiltedCamera::Project(const Ray& ray_in_ccs) const {
  return camera.Project(RayOfPoint(CameraFromCcs() * BearingFromRay(ray_in_ccs)));
}

Result<TiltedLandmarkCalibration> CalibrateTiltedFromLandmarks(const std::vector<Landmark>& landmarks,
                                                               const LandmarkCalibrationOptions& options,
                                                               double max_tilt_deg) {
  using R = Result<TiltedLandmarkCalibration>;
  if (!(max_tilt_deg > 0.0 && std::isfinite(max_tilt_deg))) return R::Error("max_tilt_deg must be finite and > 0");
  // Each lean is fitted without the RMS bound (a lean far from the answer fits worse); the bound
  // holds for the lean found.
  LandmarkCalibrationOptions loose = options;
  loose.max_rms_px = std::numeric_limits<double>::max();
  // The thesis' fit first: its errors are the input's, and it is where the lean starts from.
  const auto untilted = CalibrateFromLandmarks(landmarks, loose);
  if (!untilted) return R::Error(untilted.error());
  double lean[2] = {0.0, 0.0};
  ceres::Problem problem;
  auto* cost = new ceres::DynamicNumericDiffCostFunction<LeanResiduals, ceres::CENTRAL>(
      new LeanResiduals{&landmarks, loose});
  cost->AddParameterBlock(2);
  cost->SetNumResiduals(2 * static_cast<int>(landmarks.size()));
  problem.AddResidualBlock(cost, nullptr, lean);
  ceres::Solver::Options solver;
  solver.max_num_iterations = 50;
  solver.function_tolerance = 1e-12;
  solver.parameter_tolerance = 1e-12;
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  if (summary.termination_type != ceres::CONVERGENCE)
    return R::Error("landmarks: the fit of the camera's lean did not converge: " + summary.message);
  const Eigen::Vector2d tilt(lean[0], lean[1]);
  // The lean is kept only where the marks show it beyond their own scatter: an F-test of the two
  // parameters it adds against the fit's residual. A camera that sits straight gets a lean of its
  // pixel noise otherwise (0.005 degrees on the ideal unit, the residual 0.0612 -> 0.0610 px),
  // which moves floor points without making them truer.
  // Sums of squared pixel residuals over the 2 n coordinates: the radial fit's, and the lean's
  // (Ceres' cost is half of it).
  const double count = static_cast<double>(landmarks.size());
  const double ss0 = count * untilted->summary.rms_px * untilted->summary.rms_px, ss1 = 2.0 * summary.final_cost;
  const double free = 2.0 * count - (RadialPolynomial::kDegree + 1) - (options.estimate_center ? 2 : 0) - 2;
  const bool significant = free > 0 && (ss0 - ss1) / 2.0 > FisherF2Quantile(kLeanSignificance, free) * ss1 / free;
  const Eigen::Vector2d kept = significant ? tilt : Eigen::Vector2d::Zero();
  if (kept.norm() > max_tilt_deg * std::numbers::pi / 180.0)
    return R::Error("landmarks: the camera would lean " + std::to_string(kept.norm() * kRadToDeg) + " deg on the mast, more than " +
                    std::to_string(max_tilt_deg) + " deg: do the positions (from the mast's foot) and the pixels belong together?");
  auto fit = CalibrateFromLandmarks(InCameraFrame(landmarks, kept), options);
  if (!fit) return R::Error(fit.error());
  TiltedLandmarkCalibration out;
  out.camera.camera = fit->camera;
  out.camera.tilt_rad = kept;
  out.summary = fit->summary;
  out.untilted_rms_px = untilted->summary.rms_px;
  return out;
}

}  // namespace omnihouse::camera
