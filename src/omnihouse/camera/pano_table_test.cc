// SPDX-License-Identifier: MIT
#include "omnihouse/camera/pano_table.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "omnihouse/camera/landmark_calibration.h"
#include "omnihouse/camera/mirror.h"

namespace omnihouse::camera {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Landmarks as the thesis' calibration object gives them: known points around the camera and the
// pixels the exact mirror sees them at (noise-free here; the noisy case is in landmark tests).
std::vector<Landmark> SimulatedLandmarks(const HyperboloidalMirror& mirror, int azimuths, int elevations) {
  std::vector<Landmark> landmarks;
  for (int e = 0; e < elevations; ++e) {
    const double rho = mirror.min_elevation_rad() +
                       e * (mirror.max_elevation_rad() - mirror.min_elevation_rad()) / (elevations - 1);
    for (int a = 0; a < azimuths; ++a) {
      const double theta = (a + 0.37 * e) * 2 * std::numbers::pi / azimuths;
      const double d = 150.0 + 10.0 * a;
      const Eigen::Vector3d p(d * std::cos(rho) * std::cos(theta), d * std::cos(rho) * std::sin(theta),
                              d * std::sin(rho));
      landmarks.push_back({"L" + std::to_string(landmarks.size()), p, *mirror.Project(p)});
    }
  }
  return landmarks;
}

struct ErrorStats {
  double max_px = 0, rms_px = 0, max_deg = 0, rms_deg = 0;
  int pixels = 0;
};

// Every pixel of the image the mirror sees: the table's inverse look-up against a reference camera
// (its inverse `truth` and its projection `project`), in px (where the reference sees the ray the
// table returned, against the pixel) and in degrees (angle between the rays).
template <typename Truth, typename ProjectFn>
ErrorStats InverseErrors(const PanoTable& table, const HyperboloidalMirror& mirror, LookupMethod method,
                         Truth truth_of, ProjectFn project) {
  ErrorStats s;
  double sum_px = 0, sum_deg = 0;
  const MirrorOptions& o = mirror.options();
  for (int y = 0; y < o.height_px; ++y) {
    for (int x = 0; x < o.width_px; ++x) {
      const Eigen::Vector2d pixel(x, y);
      if (!mirror.Unproject(pixel)) continue;
      const std::optional<Ray> truth = truth_of(pixel);
      if (!truth) continue;
      const auto ray = table.Inverse(pixel, method);
      EXPECT_TRUE(ray) << "pixel " << x << "," << y;
      if (!ray) continue;
      const double px = (project(*ray) - pixel).norm();
      const double da = std::remainder(ray->azimuth_rad - truth->azimuth_rad, 2 * std::numbers::pi);
      const double deg = std::hypot(da * std::cos(truth->elevation_rad), ray->elevation_rad - truth->elevation_rad) / kDeg;
      s.max_px = std::max(s.max_px, px);
      s.max_deg = std::max(s.max_deg, deg);
      sum_px += px * px;
      sum_deg += deg * deg;
      ++s.pixels;
    }
  }
  s.rms_px = std::sqrt(sum_px / s.pixels);
  s.rms_deg = std::sqrt(sum_deg / s.pixels);
  return s;
}

class TableFromLandmarks : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto calibration = CalibrateFromLandmarks(SimulatedLandmarks(mirror_, 24, 16), LandmarkCalibrationOptions{});
    ASSERT_TRUE(calibration) << calibration.error();
    camera_ = calibration->camera;
    PanoTableOptions options;
    options.min_elevation_rad = camera_.min_elevation_rad;
    options.max_elevation_rad = camera_.max_elevation_rad;
    ASSERT_EQ(options.Check(), "");
    table_ = PanoTable::Build(camera_, options);
  }
  // Against the radial camera the table was built from (what the table itself adds).
  ErrorStats AgainstRadialModel(LookupMethod method) const {
    return InverseErrors(
        table_, mirror_, method,
        [&](const Eigen::Vector2d& p) -> std::optional<Ray> {
          const Eigen::Vector2d d = p - camera_.center_px;
          const auto rho = camera_.radial.Inverse(d.norm(), camera_.min_elevation_rad - 0.01, camera_.max_elevation_rad + 0.01);
          if (!rho) return std::nullopt;
          return Ray{std::atan2(d.y(), d.x()), *rho};
        },
        [&](const Ray& r) -> Eigen::Vector2d { return camera_.Project(r); });
  }
  // Against the exact mirror the landmarks came from (what calibration and table add together).
  ErrorStats AgainstExactMirror(LookupMethod method) const {
    return InverseErrors(
        table_, mirror_, method, [&](const Eigen::Vector2d& p) { return mirror_.Unproject(p); },
        [&](const Ray& r) -> Eigen::Vector2d {
          return mirror_.options().center_px +
                 *mirror_.RadiusOfElevation(r.elevation_rad) * Eigen::Vector2d(std::cos(r.azimuth_rad), std::sin(r.azimuth_rad));
        });
  }
  HyperboloidalMirror mirror_{MirrorOptions{}};
  RadialCamera camera_;
  PanoTable table_;
};

TEST_F(TableFromLandmarks, InterpolatingInverseIsExactAgainstItsModel) {
  const ErrorStats s = AgainstRadialModel(LookupMethod::kInterpolating);
  std::printf("interpolating vs radial model: %d pixels, max %.5f px (RMS %.5f), max %.6f deg (RMS %.6f)\n",
              s.pixels, s.max_px, s.rms_px, s.max_deg, s.rms_deg);
  EXPECT_GT(s.pixels, 150000);
  // "Well under 0.05 px / 0.01 deg": a tenth of each.
  EXPECT_LT(s.max_px, 0.005);
  EXPECT_LT(s.max_deg, 0.001);
}

// End to end: exact mirror -> noise-free landmarks -> 5th-degree f_r (3.14) -> table -> look-up. The
// polynomial's fit to the true mirror curve, not the table, dominates what is left.
TEST_F(TableFromLandmarks, InterpolatingInverseAgainstTheExactMirror) {
  const ErrorStats s = AgainstExactMirror(LookupMethod::kInterpolating);
  std::printf("interpolating vs exact mirror: max %.5f px (RMS %.5f), max %.6f deg (RMS %.6f)\n", s.max_px, s.rms_px,
              s.max_deg, s.rms_deg);
  EXPECT_LT(s.max_px, 0.05);
  EXPECT_LT(s.rms_px, 0.025);
  EXPECT_LT(s.max_deg, 0.02);
  EXPECT_LT(s.rms_deg, 0.008);
}

TEST_F(TableFromLandmarks, NearestEntryIsMeasurablyWorse) {
  const ErrorStats nearest = AgainstRadialModel(LookupMethod::kNearestEntry);
  const ErrorStats interp = AgainstRadialModel(LookupMethod::kInterpolating);
  std::printf("nearest entry (4.18) vs radial model: max %.4f px (RMS %.4f), max %.4f deg (RMS %.4f)\n",
              nearest.max_px, nearest.rms_px, nearest.max_deg, nearest.rms_deg);
  // Half an elevation row (0.23 deg at N = 161 over 75 deg) is the nearest entry's worst case.
  EXPECT_GT(nearest.max_deg, 0.2);
  EXPECT_GT(nearest.max_px, 0.5);
  EXPECT_GT(nearest.max_deg, 100 * interp.max_deg);
  EXPECT_GT(nearest.rms_px, 100 * interp.rms_px);
  // And end to end against the exact mirror, the interpolation still wins by far.
  EXPECT_GT(AgainstExactMirror(LookupMethod::kNearestEntry).rms_deg,
            10 * AgainstExactMirror(LookupMethod::kInterpolating).rms_deg);
}

TEST_F(TableFromLandmarks, ForwardMatchesTheRadialModelBetweenEntries) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> az(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> el(camera_.min_elevation_rad, camera_.max_elevation_rad);
  double worst = 0;
  for (int k = 0; k < 5000; ++k) {
    const Ray ray{az(rng), el(rng)};
    const auto p = table_.Forward(ray);
    ASSERT_TRUE(p);
    worst = std::max(worst, (*p - camera_.Project(ray)).norm());
  }
  EXPECT_LT(worst, 0.005);  // a tenth of the 0.05 px the look-ups must stay under
  EXPECT_FALSE(table_.Forward(Ray{0, camera_.max_elevation_rad + 0.01}));
  EXPECT_FALSE(table_.Inverse(camera_.center_px));  // the blind centre
  EXPECT_FALSE(table_.Inverse(Eigen::Vector2d(0, 0)));
}

// A calibrated table's rings grow steadily; one whose entries fold back at a row cannot be
// inverted, and says where.
TEST_F(TableFromLandmarks, RingsThatFoldAreFound) {
  EXPECT_FALSE(table_.FirstFoldElevation());
  const PanoTableOptions& o = table_.options();
  std::vector<Eigen::Vector2d> entries = table_.entries();
  const int m = o.azimuth_samples, j = o.elevation_samples / 2;
  // Column 7's entry at row j pulled back behind row j - 1.
  entries[j * m + 7] = table_.center_px() + 0.9 * (table_.Entry(7, j - 1) - table_.center_px());
  const PanoTable folded = PanoTable::FromEntries(o, entries, table_.width_px(), table_.height_px());
  ASSERT_TRUE(folded.FirstFoldElevation());
  EXPECT_DOUBLE_EQ(*folded.FirstFoldElevation(), table_.Elevation(j));
}

// NaN and infinities must never reach the column/row casts (undefined behaviour) nor come back
// as a NaN pixel inside the optional.
TEST_F(TableFromLandmarks, NonFiniteRaysAndPixelsAreNullopt) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double rho = 0.5 * (camera_.min_elevation_rad + camera_.max_elevation_rad);
  for (double bad : {kNan, kInf, -kInf}) {
    EXPECT_FALSE(table_.Forward(Ray{bad, rho})) << bad;
    EXPECT_FALSE(table_.Forward(Ray{0.3, bad})) << bad;
    EXPECT_FALSE(table_.Forward(Ray{bad, bad})) << bad;
    for (auto method : {LookupMethod::kInterpolating, LookupMethod::kNearestEntry}) {
      EXPECT_FALSE(table_.Inverse(Eigen::Vector2d(bad, 240.0), method)) << bad;
      EXPECT_FALSE(table_.Inverse(Eigen::Vector2d(320.0, bad), method)) << bad;
    }
  }
  // Huge but finite pixels (their distance from the centre overflows to infinity) and huge
  // elevations are simply outside the table.
  const double kMax = std::numeric_limits<double>::max();
  for (const Eigen::Vector2d& pixel : {Eigen::Vector2d(1e300, 1e300), Eigen::Vector2d(-kMax, kMax),
                                      Eigen::Vector2d(1e154, 0.0), Eigen::Vector2d(320.0, -1e300)}) {
    EXPECT_FALSE(table_.Inverse(pixel, LookupMethod::kInterpolating)) << pixel.transpose();
    EXPECT_FALSE(table_.Inverse(pixel, LookupMethod::kNearestEntry)) << pixel.transpose();
  }
  EXPECT_FALSE(table_.Forward(Ray{0.3, 1e300}));
  EXPECT_FALSE(table_.Forward(Ray{0.3, -kMax}));
  // An empty table answers nothing, finite or not.
  EXPECT_FALSE(PanoTable().Forward(Ray{kNan, 0.0}));
  EXPECT_FALSE(PanoTable().Inverse(Eigen::Vector2d(kNan, 0.0)));
}

// The documented choice for huge finite azimuths: wrap them modulo the true 2 pi, as std::cos and
// std::sin do, so the table answers what the model it tabulates answers (a reduction modulo the
// double 2 pi would be radians off at 1e16 and meaningless at 1e300).
TEST_F(TableFromLandmarks, HugeAzimuthsWrapLikeTheModel) {
  const double kMax = std::numeric_limits<double>::max();
  const double rho = camera_.min_elevation_rad + 0.3 * (camera_.max_elevation_rad - camera_.min_elevation_rad);
  for (double az : {1e300, -1e300, kMax, -kMax, 1e17, -1e16, 123456789.0, 2 * std::numbers::pi * 1e6 + 0.3,
                    4 * std::numbers::pi, -2 * std::numbers::pi, 2 * std::numbers::pi, -1e-300,
                    std::numeric_limits<double>::denorm_min()}) {
    const Ray ray{az, rho};
    const auto p = table_.Forward(ray);
    ASSERT_TRUE(p) << az;
    ASSERT_TRUE(p->allFinite()) << az;
    EXPECT_LT((*p - camera_.Project(ray)).norm(), 0.005) << az;  // the between-entries bound
    // And the exact mirror the table was calibrated on agrees to the end-to-end bound.
    const auto exact = mirror_.Project(ray);
    ASSERT_TRUE(exact) << az;
    EXPECT_LT((*p - *exact).norm(), 0.05) << az;
  }
  // Whole turns away from a moderate azimuth land on the same pixel.
  for (int turns : {1, -1, 7, 1000, -100000}) {
    const auto base = table_.Forward(Ray{0.7, rho});
    const auto turned = table_.Forward(Ray{0.7 + turns * 2 * std::numbers::pi, rho});
    ASSERT_TRUE(base && turned);
    EXPECT_LT((*turned - *base).norm(), 1e-6) << turns;
  }
}

TEST(PanoTableOptions, CheckRefusesTablesTooLargeForMemory) {
  PanoTableOptions o;
  o.min_elevation_rad = -1.0;
  o.max_elevation_rad = 0.2;
  o.azimuth_samples = 4000;
  o.elevation_samples = 1000;  // exactly the cap
  EXPECT_EQ(o.Check(), "");
  o.elevation_samples = 1001;
  EXPECT_EQ(o.Check(), "azimuth_samples * elevation_samples must be at most 4000000");
  // Products that overflow int are refused too, not wrapped into something small.
  o.azimuth_samples = std::numeric_limits<int>::max();
  o.elevation_samples = std::numeric_limits<int>::max();
  EXPECT_EQ(o.Check(), "azimuth_samples * elevation_samples must be at most 4000000");
  o.azimuth_samples = 65536;
  o.elevation_samples = 65536;  // 2^32: wraps to 0 in 32-bit arithmetic
  EXPECT_EQ(o.Check(), "azimuth_samples * elevation_samples must be at most 4000000");
}

TEST(PanoTableOptions, CheckNamesTheViolatedConstraint) {
  PanoTableOptions o;
  o.min_elevation_rad = 0.2;
  o.max_elevation_rad = 0.1;
  EXPECT_NE(o.Check().find("below max_elevation"), std::string::npos);
  o.max_elevation_rad = 0.3;
  o.azimuth_samples = 10;
  EXPECT_NE(o.Check().find("azimuth_samples"), std::string::npos);
}

}  // namespace
}  // namespace omnihouse::camera
