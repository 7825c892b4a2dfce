// SPDX-License-Identifier: MIT
#include "omnihouse/sim/hardware.h"

#include <cmath>

#include <gtest/gtest.h>

#include "omnihouse/camera/rig.h"
#include "omnihouse/odometry/wheel_odometry.h"

namespace omnihouse::sim {
namespace {

using camera::CameraId;

TEST(Hardware, IdealUnitIsTheRobotsNominalGeometry) {
  const Hardware ideal = IdealHardware();
  ASSERT_EQ(ideal.Check(), "");
  const camera::Rig nominal{camera::RigOptions{}};
  for (const CameraId id : {CameraId::kLower, CameraId::kUpper}) {
    const Eigen::Isometry3d t = ideal.LocalFromCcs(id);
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(10, -3, 4), Eigen::Vector3d(-50, 20, -7), Eigen::Vector3d(0, 0, 1)})
      EXPECT_LT((t * p - nominal.LocalFromCcs(id, p)).norm(), 1e-12);
    EXPECT_EQ(ideal.camera(id).TrueMirror().center_px, Eigen::Vector2d(319.5, 239.5));
  }
}

TEST(Hardware, TiltLeansTheAxisTowardItsAzimuth) {
  Hardware h = IdealHardware();
  h.lower.tilt_deg = 1.0;
  h.lower.tilt_azimuth_deg = 90.0;  // toward +Y_local
  const Eigen::Vector3d axis = h.LocalFromCcs(CameraId::kLower).linear() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(std::atan2(axis.y(), axis.z()) * 180 / M_PI, 1.0, 1e-9);
  EXPECT_NEAR(axis.x(), 0.0, 1e-12);
  // The mast's tilt moves the focal point sideways by its height times the angle.
  h = IdealHardware();
  h.mast_tilt_deg = 0.5;
  h.mast_tilt_azimuth_deg = 0.0;  // toward +X_local
  const Eigen::Vector3d o = h.LocalFromCcs(CameraId::kUpper).translation();
  EXPECT_NEAR(o.x(), 55.0 * std::sin(0.5 * M_PI / 180), 1e-9);
}

TEST(Hardware, DrawnUnitsAreValidImperfectAndReproducible) {
  const HardwareDrawOptions spread;
  double max_tilt = 0, max_yaw = 0, max_drift = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const Hardware h = DrawHardware(seed);
    ASSERT_EQ(h.Check(), "") << seed;
    for (const CameraHardware* c : {&h.lower, &h.upper}) {
      EXPECT_LE(c->tilt_deg, spread.tilt_deg);
      EXPECT_LE(std::abs(c->yaw_deg), spread.yaw_deg);
      EXPECT_LE(c->decentring_px.norm(), spread.decentring_px + 1e-12);
      EXPECT_LE(std::abs(c->focal_height_cm - (c == &h.lower ? 35.0 : 55.0)), spread.focal_height_cm);
      EXPECT_NEAR(c->mirror.c_cm, std::hypot(c->mirror.a_cm, c->mirror.b_cm), 1e-12);
      max_tilt = std::max(max_tilt, c->tilt_deg);
      max_yaw = std::max(max_yaw, std::abs(c->yaw_deg));
    }
    EXPECT_LE(h.mast_tilt_deg, spread.mast_tilt_deg);
    EXPECT_LE(std::abs(h.vehicle.drift.DeviationCm(150.0)), spread.drift_cm_at_150 + 1e-9);
    EXPECT_EQ(h.vehicle.drift.coeffs[0], 0.0);
    max_drift = std::max(max_drift, std::abs(h.vehicle.drift.DeviationCm(150.0)));
  }
  // The spreads are used, not merely bounded.
  EXPECT_GT(max_tilt, 0.9 * spread.tilt_deg);
  EXPECT_GT(max_yaw, 0.9 * spread.yaw_deg);
  EXPECT_GT(max_drift, 0.9 * spread.drift_cm_at_150);
  const Hardware a = DrawHardware(42), b = DrawHardware(42), c = DrawHardware(43);
  EXPECT_EQ(a.lower.tilt_deg, b.lower.tilt_deg);
  EXPECT_EQ(a.vehicle.drift.coeffs, b.vehicle.drift.coeffs);
  EXPECT_NE(a.lower.tilt_deg, c.lower.tilt_deg);
}

TEST(Hardware, DefaultUnitIsNotTheIdealOne) {
  const Hardware d = DefaultHardware(), ideal = IdealHardware();
  ASSERT_EQ(d.Check(), "");
  EXPECT_NE(d.lower.focal_height_cm, ideal.lower.focal_height_cm);
  EXPECT_NE(d.upper.focal_height_cm, ideal.upper.focal_height_cm);
  EXPECT_NE(d.lower.yaw_deg, 0.0);
  EXPECT_GT(d.lower.tilt_deg, 0.0);
  EXPECT_NE(d.vehicle.drift.coeffs, ideal.vehicle.drift.coeffs);
  EXPECT_NE(d.vehicle.left_wheel_radius_error, 0.0);
  EXPECT_NE(d.l_bias_cm, ideal.l_bias_cm);
}

// The robot's loose guess of its odometer's noise (odometry::OdometerNoise, used until the rig file
// gives the base's own) is not the simulated floor's slip: Stage 2 must not be weighted with the truth.
TEST(Hardware, RobotsOdometerNoiseGuessIsNotTheSimulatedSlip) {
  const odometry::OdometerNoise robot;
  for (const Hardware& unit : {DefaultHardware(), IdealHardware()}) {
    const SlipModel& slip = unit.vehicle.slip;
    EXPECT_NE(robot.distance_fraction, slip.distance_fraction);
    EXPECT_NE(robot.heading_deg_per_sqrt_m, slip.heading_deg_per_sqrt_m);
    EXPECT_NE(robot.turn_fraction, slip.turn_fraction);
    EXPECT_NE(robot.turn_deg, slip.turn_deg);
  }
}

TEST(Hardware, MakePerfectSwitchesOffOnePartAlone) {
  const Hardware unit = DrawHardware(5);
  Hardware h = unit;
  ASSERT_TRUE(MakePerfect("tilt", &h));
  EXPECT_EQ(h.lower.tilt_deg, 0.0);
  EXPECT_EQ(h.upper.tilt_deg, 0.0);
  EXPECT_EQ(h.lower.yaw_deg, unit.lower.yaw_deg);
  EXPECT_EQ(h.mast_tilt_deg, unit.mast_tilt_deg);
  ASSERT_TRUE(MakePerfect("slip", &h));
  EXPECT_EQ(h.vehicle.slip.turn_deg, 0.0);
  EXPECT_EQ(h.vehicle.left_wheel_radius_error, unit.vehicle.left_wheel_radius_error);
  for (const char* part : kHardwareParts) {
    Hardware p = unit;
    EXPECT_TRUE(MakePerfect(part, &p)) << part;
    EXPECT_EQ(p.Check(), "") << part;
  }
  // Every part made perfect but the drift (the ideal unit has the thesis' curve) is the ideal unit.
  Hardware all = unit;
  for (const char* part : kHardwareParts) MakePerfect(part, &all);
  const Hardware ideal = IdealHardware();
  EXPECT_EQ(all.lower.focal_height_cm, ideal.lower.focal_height_cm);
  EXPECT_EQ(all.upper.mirror.a_cm, ideal.upper.mirror.a_cm);
  EXPECT_EQ(all.l_bias_cm, ideal.l_bias_cm);
  EXPECT_FALSE(MakePerfect("paint", &all));
}

TEST(Hardware, CheckNamesThePart) {
  Hardware h = IdealHardware();
  h.upper.tilt_deg = 7;
  EXPECT_NE(h.Check().find("upper camera: tilt"), std::string::npos);
  h = IdealHardware();
  h.vehicle.wheel_base_error = 0.2;
  EXPECT_NE(h.Check().find("vehicle wheel errors"), std::string::npos);
  h = IdealHardware();
  h.upper.focal_height_cm = 30;
  EXPECT_NE(h.Check().find("above the lower"), std::string::npos);
}

}  // namespace
}  // namespace omnihouse::sim
