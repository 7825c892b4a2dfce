// SPDX-License-Identifier: MIT
#include "omnihouse/camera/rig.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "omnihouse/camera/mirror.h"
#include "omnihouse/camera/pano_table.h"
#include "omnihouse/geometry/frames.h"
#include "omnihouse/geometry/pose2.h"

namespace omnihouse::camera {
namespace {

constexpr double kPi = std::numbers::pi;

// A table sampled from the exact mirror, so that these tests measure the rig's geometry and the
// table's look-up, not a calibration (calibration has its own tests).
PanoTable ExactTable(const HyperboloidalMirror& mirror) {
  PanoTableOptions options;
  options.min_elevation_rad = mirror.min_elevation_rad();
  options.max_elevation_rad = mirror.max_elevation_rad();
  return *PanoTable::BuildFromProjection([&](const Ray& r) { return mirror.Project(r); }, options,
                                         mirror.options().width_px, mirror.options().height_px);
}

class RigTest : public ::testing::Test {
 protected:
  Rig rig_{RigOptions{}};
  // The design mirror behind both cameras (the rig itself holds no mirror: that is hardware).
  HyperboloidalMirror lower_{MirrorOptions{}};
  HyperboloidalMirror upper_{MirrorOptions{}};
  PanoTable lower_table_ = ExactTable(lower_);
  PanoTable upper_table_ = ExactTable(upper_);

  // Image point of a CCS_local point in one camera, seen back through that camera's table.
  std::optional<Ray> SeeAndLookUp(CameraId id, const Eigen::Vector3d& p_in_local) const {
    const HyperboloidalMirror& mirror = id == CameraId::kLower ? lower_ : upper_;
    const auto pixel = mirror.Project(rig_.CcsFromLocal(id, p_in_local));
    if (!pixel) return std::nullopt;
    return (id == CameraId::kLower ? lower_table_ : upper_table_).Inverse(*pixel);
  }

  // Worst floor-point error over a circle of floor points at distance d around the mast.
  double WorstFloorError(double d) const {
    double worst = 0;
    for (int k = 0; k < 360; ++k) {
      const double az = k * kPi / 180 + 0.0031;
      const Eigen::Vector3d p(d * std::cos(az), d * std::sin(az), 0);
      const auto ray = SeeAndLookUp(CameraId::kLower, p);
      EXPECT_TRUE(ray) << "d " << d << " az " << az;
      if (!ray) continue;
      const auto floor = rig_.FloorPoint(*ray);
      EXPECT_TRUE(floor);
      if (floor) worst = std::max(worst, (*floor - p).norm());
    }
    return worst;
  }

  // Worst height error of wall points at distance d: the lower camera sees the foot, the upper the point.
  double WorstHeightError(double d, double height) const {
    double worst = 0;
    for (int k = 0; k < 72; ++k) {
      const double az = k * 5 * kPi / 180 + 0.011;
      const Eigen::Vector2d dir(std::cos(az), std::sin(az));
      const auto foot = SeeAndLookUp(CameraId::kLower, Eigen::Vector3d(d * dir.x(), d * dir.y(), 0));
      const auto top = SeeAndLookUp(CameraId::kUpper, Eigen::Vector3d(d * dir.x(), d * dir.y(), height));
      EXPECT_TRUE(foot && top) << "d " << d << " h " << height;
      if (!foot || !top) continue;
      const auto h = rig_.HeightAbove(*foot, *top);
      EXPECT_TRUE(h);
      if (h) worst = std::max(worst, std::abs(*h - height));
    }
    return worst;
  }
};

TEST_F(RigTest, DefaultsAreValidAndCoverTheDesignRanges) {
  ASSERT_EQ(RigOptions{}.Check(), "");
  // Lower camera in CCS_local: about -65 to +10 degrees; upper: about -10 to +65 degrees.
  const Ray lower_lo = rig_.LocalRayFromCcs(CameraId::kLower, {0, lower_.min_elevation_rad()});
  const Ray lower_hi = rig_.LocalRayFromCcs(CameraId::kLower, {0, lower_.max_elevation_rad()});
  const Ray upper_a = rig_.LocalRayFromCcs(CameraId::kUpper, {0, upper_.min_elevation_rad()});
  const Ray upper_b = rig_.LocalRayFromCcs(CameraId::kUpper, {0, upper_.max_elevation_rad()});
  EXPECT_NEAR(lower_lo.elevation_rad * 180 / kPi, -65, 0.5);
  EXPECT_NEAR(lower_hi.elevation_rad * 180 / kPi, 10, 0.5);
  EXPECT_NEAR(std::min(upper_a.elevation_rad, upper_b.elevation_rad) * 180 / kPi, -10, 0.5);
  EXPECT_NEAR(std::max(upper_a.elevation_rad, upper_b.elevation_rad) * 180 / kPi, 65, 0.5);
}

// (4.13)-(4.14): on one vertical line, cos theta_1 = -cos theta_2 and sin theta_1 = sin theta_2.
TEST_F(RigTest, AzimuthsOfOneVerticalLineObeyThesisRelation) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> az(-kPi, kPi), d(60, 500);
  for (int k = 0; k < 500; ++k) {
    const double a = az(rng), dist = d(rng);
    const Eigen::Vector3d foot(dist * std::cos(a), dist * std::sin(a), 0), top(foot.x(), foot.y(), 150);
    const Eigen::Vector3d p1 = rig_.CcsFromLocal(CameraId::kLower, foot), p2 = rig_.CcsFromLocal(CameraId::kUpper, top);
    const double t1 = std::atan2(p1.y(), p1.x()), t2 = std::atan2(p2.y(), p2.x());
    EXPECT_NEAR(std::cos(t1), -std::cos(t2), 1e-12);
    EXPECT_NEAR(std::sin(t1), std::sin(t2), 1e-12);
    EXPECT_NEAR((rig_.LocalFromCcs(CameraId::kUpper, p2) - top).norm(), 0, 1e-12);
  }
}

TEST_F(RigTest, FloorPointsRoundTripThroughTheLowerCamera) {
  const double at_1m = WorstFloorError(100), at_2m = WorstFloorError(200), at_4m = WorstFloorError(400);
  std::printf("floor point error: %.5f cm at 1 m, %.5f cm at 2 m, %.5f cm at 4 m\n", at_1m, at_2m, at_4m);
  EXPECT_LT(at_1m, 0.05);  // the bound
  // Stated bounds further out: the error grows as D^2 / MH_1 per unit of elevation error.
  EXPECT_LT(at_2m, 0.005);
  EXPECT_LT(at_4m, 0.01);
}

TEST_F(RigTest, WallPointHeightsFromBothCameras) {
  double worst_1m = 0, worst_4m = 0;
  for (double h : {60.0, 120.0, 200.0, 240.0}) worst_1m = std::max(worst_1m, WorstHeightError(100, h));
  for (double h : {30.0, 120.0, 200.0, 240.0}) worst_4m = std::max(worst_4m, WorstHeightError(400, h));
  std::printf("height error: %.5f cm at 1 m, %.5f cm at 4 m\n", worst_1m, worst_4m);
  EXPECT_LT(worst_1m, 0.05);
  EXPECT_LT(worst_4m, 0.01);
}

// CCS_local -> VCS -> GCS (4.1)-(4.6) and back, composed with the rig: a room point seen from a
// vehicle pose comes back to the same GCS position.
TEST_F(RigTest, GlobalFloorPointsThroughVehiclePose) {
  const geometry::Pose2 pose = geometry::GcsFromVehicle(250, 45, 184 * kPi / 180);
  const double l_bias = rig_.options().l_bias_cm;
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector2d target(100 + 3 * k, 20 + 2.5 * k);
    const Eigen::Vector2d local = geometry::CcsLocalFromGcs(target, pose, l_bias);
    const auto ray = SeeAndLookUp(CameraId::kLower, Eigen::Vector3d(local.x(), local.y(), 0));
    if (!ray) continue;  // inside the blind disc or beyond the horizon
    const auto floor = rig_.FloorPoint(*ray);
    ASSERT_TRUE(floor);
    worst = std::max(worst, (geometry::GcsFromCcsLocal(floor->head<2>(), pose, l_bias) - target).norm());
  }
  EXPECT_LT(worst, 0.01);
}

// A camera turned about the mast: CCS <-> CCS_local stays a rigid round trip, rays and points agree,
// and floor points still come back through the table.
TEST(Rig, YawAboutTheMast) {
  RigOptions options;
  options.lower_yaw_rad = 0.3;
  options.upper_yaw_rad = -1.2;
  const Rig rig(options);
  const HyperboloidalMirror lower{MirrorOptions{}};
  const PanoTable table = ExactTable(lower);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> coord(-300, 300), height(0, 250);
  for (int k = 0; k < 500; ++k) {
    const Eigen::Vector3d p(coord(rng), coord(rng), height(rng));
    for (const CameraId id : {CameraId::kLower, CameraId::kUpper}) {
      const Eigen::Vector3d q = rig.CcsFromLocal(id, p);
      EXPECT_LT((rig.LocalFromCcs(id, q) - p).norm(), 1e-10);
      // The ray towards q in the CCS points, in CCS_local axes, from the focal point towards p.
      const Ray local = rig.LocalRayFromCcs(id, Ray{std::atan2(q.y(), q.x()), std::atan2(q.z(), q.head<2>().norm())});
      const Eigen::Vector3d d = p - Eigen::Vector3d(0, 0, rig.focal_height_cm(id));
      EXPECT_NEAR(std::remainder(local.azimuth_rad - std::atan2(d.y(), d.x()), 2 * kPi), 0, 1e-10);
      EXPECT_NEAR(local.elevation_rad, std::atan2(d.z(), d.head<2>().norm()), 1e-10);
      const Ray back = rig.CcsRayFromLocal(id, local);
      EXPECT_NEAR(std::remainder(back.azimuth_rad - std::atan2(q.y(), q.x()), 2 * kPi), 0, 1e-10);
    }
  }
  for (int k = 0; k < 36; ++k) {
    const Eigen::Vector3d p(150 * std::cos(k * 0.17), 150 * std::sin(k * 0.17), 0);
    const auto ray = table.Inverse(*lower.Project(rig.CcsFromLocal(CameraId::kLower, p)));
    ASSERT_TRUE(ray);
    EXPECT_LT((*rig.FloorPoint(*ray) - p).norm(), 1e-3);
  }
}

TEST(RigOptions, CheckNamesTheCamera) {
  RigOptions o;
  o.upper_yaw_rad = std::nan("");
  EXPECT_NE(o.Check().find("upper camera"), std::string::npos);
  o = RigOptions{};
  o.upper_focal_height_cm = 20;
  EXPECT_NE(o.Check().find("MH2"), std::string::npos);
}

TEST(Rig, RaysThatCannotMeetTheFloorAreNullopt) {
  const Rig rig{RigOptions{}};
  EXPECT_FALSE(rig.FloorPoint(Ray{0.2, 0.05}));  // above the horizon
  EXPECT_FALSE(rig.FloorPoint(Ray{0.2, 0.0}));
  EXPECT_FALSE(rig.PointAtDistance(CameraId::kUpper, Ray{0.2, 0.3}, 0.0));
}

}  // namespace
}  // namespace omnihouse::camera
