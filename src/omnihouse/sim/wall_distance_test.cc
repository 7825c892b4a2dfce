// SPDX-License-Identifier: MIT
// Issue 3 §5, third bullet: the true distance from the rig to a wall, estimated from the rendered
// lower image by an Alg. 4.2-style look-up of the floor/mopboard boundary (a plain radial scan),
// within 1 % at 1 m.
//
// Estimation side (honesty rules): the lower camera is calibrated from the rendered calibration
// scene (detected marks -> CalibrateFromLandmarks, focal height by (3.13); testing::CalibrateRigFromScene), the image centre of the
// scan comes from the image (DetectMirrorDisc), each edge pixel goes through the table's inverse
// look-up and Rig::FloorPoint of the calibrated rig. The truth (the simulator's rig and the room)
// is used only to place the robot and to compare.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <optional>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "omnihouse/camera/landmark_calibration.h"
#include "omnihouse/camera/mirror.h"
#include "omnihouse/camera/pano_table.h"
#include "omnihouse/camera/rig.h"
#include "omnihouse/geometry/line2.h"
#include "omnihouse/geometry/pose2.h"
#include "omnihouse/sim/calibration_scene.h"
#include "omnihouse/sim/renderer.h"
#include "omnihouse/sim/room.h"
#include "omnihouse/testing/calibrated_rig.h"
#include "omnihouse/testing/mast_pose.h"

namespace omnihouse::sim {
namespace {

using camera::CameraId;
using Eigen::Vector2d;
using Eigen::Vector3d;
constexpr double kDeg = std::numbers::pi / 180.0;

// Bilinear sample of an 8-bit image, linearized by the camera's gamma.
double LinearAt(const cv::Mat& image, const Vector2d& p, double gamma) {
  const int x0 = static_cast<int>(std::floor(p.x())), y0 = static_cast<int>(std::floor(p.y()));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= image.cols || y0 + 1 >= image.rows) return 0.0;
  const double fx = p.x() - x0, fy = p.y() - y0;
  auto at = [&](int x, int y) { return std::pow(image.at<std::uint8_t>(y, x) / 255.0, gamma); };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
         fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

// The radial scan of Alg. 4.2 along image angle `angle` from `center`: the radius (px) of the
// floor -> mopboard step, the half-way crossing between the floor's and the band's levels,
// interpolated between samples. Found from the rim inwards: wall (bright), the mopboard band
// (dark), then the floor (bright). nullopt if the profile shows no such band.
std::optional<double> FloorMopboardEdgeRadius(const cv::Mat& image, const Vector2d& center, double rim_px,
                                              double angle, double gamma) {
  constexpr double kStep = 0.1;
  const Vector2d dir(std::cos(angle), std::sin(angle));
  const double r_end = rim_px - 3.0;
  const int n = static_cast<int>(r_end / kStep);
  std::vector<double> p(n);
  for (int i = 0; i < n; ++i) p[i] = LinearAt(image, center + (i * kStep) * dir, gamma);
  const double bright = *std::max_element(p.begin() + n / 2, p.end());
  const double threshold = 0.4 * bright;
  int i = n - 1;
  while (i > 0 && p[i] >= threshold) --i;  // the wall
  const int band_outer = i;
  while (i > 0 && p[i] < threshold) --i;   // the mopboard band
  const int band_inner = i + 1;
  const int margin = static_cast<int>(1.5 / kStep);
  if (i <= 0 || band_outer - band_inner < 2 * margin + 10) return std::nullopt;
  auto mean = [&](int a, int b) {
    double s = 0;
    for (int k = a; k <= b; ++k) s += p[k];
    return s / (b - a + 1);
  };
  const double band = mean(band_inner + margin, band_outer - margin);
  const int floor_a = band_inner - static_cast<int>(6.0 / kStep), floor_b = band_inner - static_cast<int>(2.0 / kStep);
  if (floor_a < 0) return std::nullopt;
  const double floor_level = mean(floor_a, floor_b);
  if (!(floor_level > 2.0 * band)) return std::nullopt;
  const double half = 0.5 * (floor_level + band);
  // From inside the band inwards to the first sample at or above the half level.
  int k = (band_inner + band_outer) / 2;
  while (k > 0 && p[k] < half) --k;
  if (k <= 0) return std::nullopt;
  // p[k] >= half > p[k + 1]: interpolate the crossing.
  return (k + (p[k] - half) / (p[k] - p[k + 1])) * kStep;
}

struct DistanceEstimate {
  double fitted_cm = 0.0;        // distance from the mast to the line fitted to the floor points
  double mean_point_cm = 0.0;    // mean of the points' distances to the mast along the perpendicular
  double max_point_error_cm = 0.0;  // worst point, off the true wall line
  int points = 0;
};

TEST(WallDistance, FloorMopboardBoundaryGivesTheWallDistanceWithinOnePercentAtOneMetre) {
  const camera::Rig true_rig{camera::RigOptions{}};  // the ideal unit's geometry (IdealHardware)
  // The ideal unit's lower camera after `omnihouse calibrate --scene default` with an exact tape.
  const auto calibrated = testing::CalibrateRigFromScene(IdealHardware(), testing::ExactTapeScene());
  ASSERT_TRUE(calibrated) << "calibration from the rendered scene failed";
  const camera::Rig rig(calibrated->rig);  // what the estimation side knows
  std::printf("lower camera calibrated from the rendered scene: focal height (3.13) %.3f cm (true %.3f), "
              "centre (%.2f, %.2f) px\n",
              calibrated->rig.lower_focal_height_cm, true_rig.focal_height_cm(CameraId::kLower),
              calibrated->lower_table.center_px().x(), calibrated->lower_table.center_px().y());

  // The shared box's shape: 400 x 300, mopboard 8 cm, default materials. Wall 0 runs along y = 0.
  Room room;
  room.name = "box";
  room.corners = {{0, 0}, {400, 0}, {400, 300}, {0, 300}};
  room.mopboard_height_cm = 8.0;
  const RenderOptions render_options;  // lit, 4 samples per pixel, sensor noise on
  const Renderer renderer(IdealHardware(), render_options);

  // Facing -x, along wall 0 with the wall on the left: it lies at X_local = -d, perpendicular
  // azimuth pi in CCS_local and so in the lower (upright, unturned) camera's CCS.
  const double heading = std::numbers::pi;
  // The calibration estimates the camera's yaw from the marks' image angles (the unit's is 0).
  const double perpendicular = rig.LocalRayFromCcs(CameraId::kLower, {std::numbers::pi, 0.0}).azimuth_rad;
  ASSERT_NEAR(std::remainder(perpendicular - std::numbers::pi, 2 * std::numbers::pi), 0.0, 0.01 * std::numbers::pi / 180);
  constexpr int kHalfSpanDeg = 6;  // azimuths pi - 6 .. pi + 6 degrees, one per degree

  for (const double d_true : {100.0, 60.0, 150.0, 200.0}) {
    const Vector2d mast(200.0, d_true);
    const geometry::Pose2 pose = testing::PoseWithMastAt(true_rig.options().l_bias_cm, mast, heading);
    room.start = {pose.translation.x(), pose.translation.y(), heading};
    ASSERT_FALSE(ValidateRoom(room)) << "robot placement";
    cv::Mat lower;
    cv::cvtColor(renderer.Render(room, pose).lower, lower, cv::COLOR_BGR2GRAY);  // the edge scan reads grey

    const auto disc = DetectMirrorDisc(lower);
    ASSERT_TRUE(disc);
    std::vector<Vector2d> points;
    DistanceEstimate e;
    for (int k = -kHalfSpanDeg; k <= kHalfSpanDeg; ++k) {
      // The table's rays are seen at centre + f_r (cos theta, sin theta): scan along image angle theta.
      const double theta = std::numbers::pi + k * kDeg;
      const auto r = FloorMopboardEdgeRadius(lower, disc->center_px, disc->radius_px, theta, render_options.gamma);
      ASSERT_TRUE(r) << "d " << d_true << " azimuth offset " << k;
      const Vector2d edge = disc->center_px + *r * Vector2d(std::cos(theta), std::sin(theta));
      const auto ray = calibrated->lower_table.Inverse(edge, camera::LookupMethod::kInterpolating);
      ASSERT_TRUE(ray) << "edge pixel (" << edge.x() << ", " << edge.y() << ") outside the table";
      const auto p = rig.FloorPoint(*ray);
      ASSERT_TRUE(p);
      points.push_back(p->head<2>());
      // The true wall line in CCS_local is x = -d_true: the point's distance from it, and the
      // wall distance the point alone gives (its distance from the mast along the perpendicular).
      e.mean_point_cm += -p->x();
      e.max_point_error_cm = std::max(e.max_point_error_cm, std::abs(-p->x() - d_true));
    }
    e.points = static_cast<int>(points.size());
    e.mean_point_cm /= e.points;
    const auto fit = geometry::FitLine(points);
    ASSERT_TRUE(fit);
    e.fitted_cm = std::abs(fit->line.SignedDistance(Vector2d::Zero()));
    const double tilt_deg = std::asin(std::min(1.0, std::abs(fit->line.Direction().x()))) / kDeg;
    std::printf("wall at %.0f cm: fitted line %.2f cm (error %+.2f cm, %+.2f %%, tilt %.2f deg, fit RMS %.2f cm), "
                "mean of %d points %.2f cm (%+.2f %%), worst point %.2f cm off the wall line (%.2f %%)\n",
                d_true, e.fitted_cm, e.fitted_cm - d_true, 100 * (e.fitted_cm - d_true) / d_true, tilt_deg,
                fit->rms_residual, e.points, e.mean_point_cm, 100 * (e.mean_point_cm - d_true) / d_true,
                e.max_point_error_cm, 100 * e.max_point_error_cm / d_true);
    // The bound: 1 % at 1 m (measured -0.24 %). The others, for the record, to a stated
    // bound: 0.5 % (measured |error| <= 0.21 % at 60, 150, 200 cm over six noise seeds). A single
    // azimuth's point: within 1.5 % of the distance (measured <= 0.96 %; the scatter is the same
    // for every noise seed, i.e. from the pixel grid along the scan, not from the noise).
    const double tolerance = d_true == 100.0 ? 0.01 : 0.005;
    EXPECT_NEAR(e.fitted_cm, d_true, tolerance * d_true) << "fitted, wall at " << d_true;
    EXPECT_NEAR(e.mean_point_cm, d_true, tolerance * d_true) << "mean, wall at " << d_true;
    EXPECT_LE(e.max_point_error_cm, 0.015 * d_true) << "worst point, wall at " << d_true;
  }
}

}  // namespace
}  // namespace omnihouse::sim
