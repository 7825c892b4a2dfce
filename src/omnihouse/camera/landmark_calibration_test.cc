// SPDX-License-Identifier: MIT
#include "omnihouse/camera/landmark_calibration.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "omnihouse/camera/mirror.h"
#include "omnihouse/geometry/polyfit.h"

namespace omnihouse::camera {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A calibration object like the thesis' Fig. 3.5: landmarks spread over azimuth and over the
// camera's elevation range, at 1-3 m, seen by the exact mirror, with Gaussian pixel noise.
std::vector<Landmark> Landmarks(const HyperboloidalMirror& mirror, int count, double sigma_px, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> az(-std::numbers::pi, std::numbers::pi), d(100, 300);
  std::uniform_real_distribution<double> el(mirror.min_elevation_rad(), mirror.max_elevation_rad());
  std::normal_distribution<double> noise(0.0, sigma_px);
  std::vector<Landmark> out;
  for (int k = 0; k < count; ++k) {
    // The ends of the range are always present, as a designed calibration object has them.
    const double rho = k == 0 ? mirror.min_elevation_rad() : k == 1 ? mirror.max_elevation_rad() : el(rng);
    const double theta = az(rng), dist = d(rng);
    const Eigen::Vector3d p(dist * std::cos(rho) * std::cos(theta), dist * std::cos(rho) * std::sin(theta),
                            dist * std::sin(rho));
    out.push_back({"L" + std::to_string(k), p, *mirror.Project(p) + Eigen::Vector2d(noise(rng), noise(rng))});
  }
  return out;
}

// Largest difference between the recovered f_r and the exact mirror's radius over the range, px.
double WorstRadiusError(const RadialCamera& camera, const HyperboloidalMirror& mirror) {
  double worst = 0;
  for (int k = 0; k <= 1000; ++k) {
    const double rho = mirror.min_elevation_rad() + k * (mirror.max_elevation_rad() - mirror.min_elevation_rad()) / 1000;
    worst = std::max(worst, std::abs(camera.radial.Evaluate(rho) - *mirror.RadiusOfElevation(rho)));
  }
  return worst;
}

TEST(LandmarkCalibration, RecoversRadialFunctionAndCentreUnderPixelNoise) {
  MirrorOptions options;
  options.center_px = {322.4, 236.9};  // off the nominal image centre, as real cameras are
  const HyperboloidalMirror mirror(options);
  double worst_radius = 0, worst_center = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const auto result = CalibrateFromLandmarks(Landmarks(mirror, 120, 0.3, seed), LandmarkCalibrationOptions{});
    ASSERT_TRUE(result) << result.error();
    worst_radius = std::max(worst_radius, WorstRadiusError(result->camera, mirror));
    worst_center = std::max(worst_center, (result->camera.center_px - options.center_px).norm());
    // With sigma = 0.3 px per axis the 2-D residual RMS is about 0.3 * sqrt(2).
    EXPECT_NEAR(result->summary.rms_px, 0.3 * std::sqrt(2.0), 0.08) << "seed " << seed;
    EXPECT_EQ(result->summary.landmarks_used, 120);
  }
  std::printf("sigma 0.3 px, 120 landmarks, 20 seeds: f_r within %.3f px, centre within %.3f px\n", worst_radius,
              worst_center);
  // Measured 0.36 px at worst (at the ends of the range, where a polynomial is least constrained).
  EXPECT_LT(worst_radius, 0.4);
  EXPECT_LT(worst_center, 0.1);
}

TEST(LandmarkCalibration, NoiseFreeLandmarksShowTheDegreeFiveModelError) {
  const HyperboloidalMirror mirror{MirrorOptions{}};
  const auto result = CalibrateFromLandmarks(Landmarks(mirror, 200, 0.0, 9), LandmarkCalibrationOptions{});
  ASSERT_TRUE(result) << result.error();
  const double worst = WorstRadiusError(result->camera, mirror);
  std::printf("noise-free: f_r within %.4f px of the mirror, residual RMS %.4f px\n", worst, result->summary.rms_px);
  // What a 5th-degree polynomial (3.14) can do for this mirror: measured 0.052 px.
  EXPECT_LT(worst, 0.06);
  EXPECT_LT(result->summary.rms_px, 0.03);
}

// With the centre known, the fit is the thesis' one-dimensional (3.17) over r_k of (3.16): the same
// coefficients as an independent polynomial fit of r_k against the scaled rho_k.
TEST(LandmarkCalibration, KnownCentreIsTheThesisFit) {
  const HyperboloidalMirror mirror{MirrorOptions{}};
  LandmarkCalibrationOptions options;
  options.estimate_center = false;
  options.known_center_px = mirror.options().center_px;
  const auto landmarks = Landmarks(mirror, 100, 0.3, 4);
  const auto known = CalibrateFromLandmarks(landmarks, options);
  ASSERT_TRUE(known) << known.error();
  const RadialPolynomial& f = known->camera.radial;
  std::vector<double> s, r;
  for (const Landmark& l : landmarks) {
    const double rho = std::atan(l.p_in_ccs_cm.z() / l.p_in_ccs_cm.head<2>().norm());  // (3.15)
    s.push_back((rho - f.rho_center_rad) / f.rho_scale_rad);
    r.push_back((l.pixel - options.known_center_px).norm());  // (3.16)
  }
  geometry::PolynomialFitOptions fit_options;
  fit_options.degree = 5;
  const auto fit = geometry::FitPolynomial(s, r, fit_options);
  ASSERT_TRUE(fit);
  for (int k = 0; k <= 5; ++k) EXPECT_NEAR(f.coeffs[k], fit->coeffs[k], 1e-8 * (1 + std::abs(fit->coeffs[k]))) << k;
  EXPECT_LT(WorstRadiusError(known->camera, mirror), 0.4);
  // The raw-rho coefficients a_0..a_5 of (3.14) give the same function.
  const auto a = f.ThesisCoefficients();
  for (double rho : {-1.1, -0.5, 0.0, 0.15}) {
    double v = 0;
    for (int k = 5; k >= 0; --k) v = v * rho + a[k];
    EXPECT_NEAR(v, f.Evaluate(rho), 1e-6);
  }
}

TEST(LandmarkCalibration, EstimatedCentreOnNoiseFreeLandmarks) {
  const HyperboloidalMirror mirror{MirrorOptions{}};
  const auto free = CalibrateFromLandmarks(Landmarks(mirror, 100, 0.0, 4), LandmarkCalibrationOptions{});
  ASSERT_TRUE(free) << free.error();
  EXPECT_LT((free->camera.center_px - mirror.options().center_px).norm(), 0.01);
}

// Positions and pixels that do not belong to one camera must not give a table.
TEST(LandmarkCalibration, RefusesLandmarksThatDoNotFitOneCamera) {
  const HyperboloidalMirror mirror{MirrorOptions{}};
  auto shuffled = Landmarks(mirror, 60, 0.3, 8);
  std::mt19937 rng(3);
  for (size_t k = shuffled.size() - 1; k > 0; --k) std::swap(shuffled[k].pixel, shuffled[rng() % (k + 1)].pixel);
  auto r = CalibrateFromLandmarks(shuffled, LandmarkCalibrationOptions{});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("landmarks: "), std::string::npos) << r.error();

  auto wrong_frame = Landmarks(mirror, 60, 0.3, 8);
  for (Landmark& l : wrong_frame) l.p_in_ccs_cm.z() += 35.0;  // measured from the floor, not from O_m
  r = CalibrateFromLandmarks(wrong_frame, LandmarkCalibrationOptions{});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("do not fit one camera"), std::string::npos) << r.error();
}

TEST(LandmarkCalibration, RefusesBadInputNamingTheLandmark) {
  const HyperboloidalMirror mirror{MirrorOptions{}};
  auto landmarks = Landmarks(mirror, 20, 0.0, 2);

  auto few = landmarks;
  few.resize(5);
  auto r = CalibrateFromLandmarks(few, LandmarkCalibrationOptions{});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("too few landmarks: 5"), std::string::npos) << r.error();

  auto outside = landmarks;
  outside[7].pixel = {700, 100};
  r = CalibrateFromLandmarks(outside, LandmarkCalibrationOptions{});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("\"L7\""), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("outside the 640x480 image"), std::string::npos) << r.error();

  auto on_axis = landmarks;
  on_axis[3].p_in_ccs_cm = {0, 0, -50};
  r = CalibrateFromLandmarks(on_axis, LandmarkCalibrationOptions{});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("\"L3\""), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("mirror axis"), std::string::npos) << r.error();

  auto nan = landmarks;
  nan[11].pixel.x() = std::nan("");
  r = CalibrateFromLandmarks(nan, LandmarkCalibrationOptions{});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("\"L11\""), std::string::npos) << r.error();

  // Six landmarks at only three elevations cannot fix six coefficients.
  std::vector<Landmark> flat;
  for (int k = 0; k < 8; ++k) {
    const double rho = (-40 + 10 * (k % 3)) * kDeg, theta = k * 0.8;
    const Eigen::Vector3d p(200 * std::cos(rho) * std::cos(theta), 200 * std::cos(rho) * std::sin(theta), 200 * std::sin(rho));
    flat.push_back({"F" + std::to_string(k), p, *mirror.Project(p)});
  }
  r = CalibrateFromLandmarks(flat, LandmarkCalibrationOptions{});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("too few distinct elevations"), std::string::npos) << r.error();
}

// Issue 13 §3: a camera leaning on the mast (its mirror axis 0.9 degrees off the CCS's Z) breaks the
// thesis' radial symmetry. The lean is recovered, and with it the pixels and the table's rays.
TEST(TiltedLandmarkCalibration, RecoversTheLeanOfACameraOnTheMast) {
  MirrorOptions options;
  options.center_px = {321.3, 238.2};
  const HyperboloidalMirror mirror(options);
  const Eigen::Vector2d lean = Eigen::Vector2d(0.7, -0.55) * kDeg;
  const Eigen::Matrix3d camera_from_ccs =
      Eigen::AngleAxisd(lean.norm(), Eigen::Vector3d(lean.x(), lean.y(), 0).normalized()).toRotationMatrix();
  double worst_lean = 0, worst_ray_px = 0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    // The object's positions are in the CCS; the leaning camera sees each at its own frame's pixel.
    std::vector<Landmark> landmarks = Landmarks(mirror, 150, 0.0, seed);
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.2);
    for (Landmark& l : landmarks) {
      l.p_in_ccs_cm = camera_from_ccs.transpose() * l.p_in_ccs_cm;
      l.pixel = *mirror.Project(camera_from_ccs * l.p_in_ccs_cm) + Eigen::Vector2d(noise(rng), noise(rng));
    }
    const auto thesis = CalibrateFromLandmarks(landmarks, LandmarkCalibrationOptions{});
    const auto tilted = CalibrateTiltedFromLandmarks(landmarks, LandmarkCalibrationOptions{});
    ASSERT_TRUE(thesis) << thesis.error();
    ASSERT_TRUE(tilted) << tilted.error();
    EXPECT_DOUBLE_EQ(tilted->untilted_rms_px, thesis->summary.rms_px);
    worst_lean = std::max(worst_lean, (tilted->camera.tilt_rad - lean).norm() / kDeg);
    // The residual falls to the pixel noise (0.2 px per axis); the radial model alone leaves 0.93-1.02 px.
    EXPECT_NEAR(tilted->summary.rms_px, 0.2 * std::sqrt(2.0), 0.06) << "seed " << seed;
    EXPECT_GT(thesis->summary.rms_px, 3 * tilted->summary.rms_px) << "seed " << seed;
    // Any ray of the CCS is seen where the leaning mirror shows it.
    for (double rho = -1.0; rho <= 0.1; rho += 0.1)
      for (double theta = 0; theta < 6.28; theta += 0.5) {
        const Ray ray{theta, rho};
        const Eigen::Vector3d d(std::cos(rho) * std::cos(theta), std::cos(rho) * std::sin(theta), std::sin(rho));
        worst_ray_px = std::max(worst_ray_px, (tilted->camera.Project(ray) - *mirror.Project(camera_from_ccs * d)).norm());
      }
  }
  std::printf("lean 0.89 deg, 150 landmarks, sigma 0.2 px, 5 seeds: lean within %.4f deg, rays within %.3f px\n",
              worst_lean, worst_ray_px);
  // Measured: 0.024 deg and 0.14 px.
  EXPECT_LT(worst_lean, 0.03);
  EXPECT_LT(worst_ray_px, 0.3);
}

// A camera that sits straight keeps no lean: one fitted to its pixel noise would move floor points
// without making them truer. The fit is the thesis' then.
TEST(TiltedLandmarkCalibration, AStraightCameraKeepsNoLean) {
  const HyperboloidalMirror mirror{MirrorOptions{}};
  int kept = 0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const std::vector<Landmark> landmarks = Landmarks(mirror, 150, 0.2, seed);
    const auto tilted = CalibrateTiltedFromLandmarks(landmarks, LandmarkCalibrationOptions{});
    const auto thesis = CalibrateFromLandmarks(landmarks, LandmarkCalibrationOptions{});
    ASSERT_TRUE(tilted && thesis);
    kept += tilted->camera.tilt_rad != Eigen::Vector2d::Zero();
    EXPECT_EQ(tilted->camera.camera.center_px, thesis->camera.center_px) << "seed " << seed;
  }
  EXPECT_EQ(kept, 0);
}

// A lean no camera on a mast has is refused: the positions are not in the camera's CCS.
TEST(TiltedLandmarkCalibration, RefusesALeanBeyondTheBound) {
  const HyperboloidalMirror mirror{MirrorOptions{}};
  std::vector<Landmark> landmarks = Landmarks(mirror, 100, 0.1, 3);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(6 * kDeg, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (Landmark& l : landmarks) l.p_in_ccs_cm = turn * l.p_in_ccs_cm;
  const auto fits = CalibrateTiltedFromLandmarks(landmarks, LandmarkCalibrationOptions{}, 10.0);
  ASSERT_TRUE(fits) << fits.error();
  EXPECT_NEAR(fits->camera.tilt_rad.norm() / kDeg, 6.0, 0.05);
  EXPECT_FALSE(CalibrateFromLandmarks(landmarks, LandmarkCalibrationOptions{}));  // over 3 px without the lean
  const auto r = CalibrateTiltedFromLandmarks(landmarks, LandmarkCalibrationOptions{}, 3.0);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("lean"), std::string::npos) << r.error();
}

}  // namespace
}  // namespace omnihouse::camera
