// SPDX-License-Identifier: MIT
#include "omnihouse/navigation/drift_calibration.h"

#include <cmath>
#include <cstdio>
#include <optional>

#include <gtest/gtest.h>

#include "omnihouse/sim/calibration_scene.h"
#include "omnihouse/sim/renderer.h"
#include "omnihouse/sim/simulated_camera_pair.h"
#include "omnihouse/sim/simulated_vehicle.h"
#include "omnihouse/testing/simulated_survey.h"

namespace omnihouse::navigation {
namespace {

// The run of navigation::CalibrateDrift in the drift calibration hall with `vehicle_hardware`,
// the ideal unit's cameras (so that only the odometer is measured here).
Result<DriftCalibration> RunInHall(const sim::VehicleHardware& vehicle_hardware, bool slip) {
  const sim::Room room = sim::DriftCalibrationRoom();
  sim::SimulatedVehicleOptions options;
  options.hardware = vehicle_hardware;
  options.slip = slip;
  std::optional<sim::SimulatedVehicle> vehicle(std::in_place, room, options);
  sim::Hardware unit = sim::IdealHardware();
  unit.vehicle = vehicle_hardware;
  const sim::Renderer renderer(unit, sim::RenderOptions{});
  sim::SimulatedCameraPair cameras(renderer, room, *vehicle);
  struct Placed : robot::Vehicle {
    std::optional<sim::SimulatedVehicle>* v;
    robot::MotionStatus MoveForward(double d) override { return (*v)->MoveForward(d); }
    robot::MotionStatus Turn(double a) override { return (*v)->Turn(a); }
    robot::WheelTicks Odometry() const override { return (*v)->Odometry(); }
  } placed;
  placed.v = &vehicle;
  std::uint32_t trial = 0;
  const testing::CalibratedRig& cal = testing::IdealUnitCalibratedRig();
  const Perception perception(cal.lower_table, cal.rig, BodyBox{}, PerceptionOptions{});
  return CalibrateDrift(placed, cameras, perception, [&] {
    options.seed = 100 + trial++;
    vehicle.emplace(room, options);
  });
}

// The leftward deviation a commanded straight move of d cm really has on this vehicle: its drift
// curve plus the arc of its wheels' difference (which the encoders do not see).
double TrueDeviationCm(const sim::VehicleHardware& v, double d) {
  const double curvature = (v.right_wheel_radius_error - v.left_wheel_radius_error) /
                           (v.wheel_base_cm * (1.0 + v.wheel_base_error)) /
                           (1.0 + 0.5 * (v.left_wheel_radius_error + v.right_wheel_radius_error));
  return v.drift.DeviationCm(d) + 0.5 * curvature * d * d;
}

TEST(DriftCalibration, TheRobotMeasuresTheThesisDriftBesideAWall) {
  const sim::VehicleHardware ideal = sim::IdealHardware().vehicle;
  const auto run = RunInHall(ideal, /*slip=*/false);
  ASSERT_TRUE(run) << run.error();
  EXPECT_EQ(run->trials.size(), 21u);
  double worst = 0;
  for (const odometry::DriftSample& s : run->table) {
    const double truth = odometry::ThesisDriftCurve().DeviationCm(s.distance_cm);
    worst = std::max(worst, std::abs(s.deviation_cm - truth));
    std::printf("  %3.0f cm: measured %.3f cm, true %.3f cm\n", s.distance_cm, s.deviation_cm, truth);
  }
  // The floor points' noise at 75 cm is a few mm per point; over a wall line it averages to < 1 mm.
  EXPECT_LT(worst, 0.15);
  EXPECT_NEAR(run->fit.curve.DeviationCm(150), odometry::ThesisDriftCurve().DeviationCm(150), 0.15);
}

TEST(DriftCalibration, AnImperfectUnitsWheelsAndDriftAreMeasuredTogether) {
  const sim::VehicleHardware unit = sim::DrawHardware(3).vehicle;  // wheels +0.81 % / +0.63 %, base -0.97 %
  const auto run = RunInHall(unit, /*slip=*/true);
  ASSERT_TRUE(run) << run.error();
  for (const double d : {50.0, 100.0, 150.0}) {
    std::printf("  %3.0f cm: fitted %.3f cm, true %.3f cm (drift curve alone %.3f cm)\n", d, run->fit.curve.DeviationCm(d),
                TrueDeviationCm(unit, d), unit.drift.DeviationCm(d));
    // Slip scatters each trial by its heading slip (0.3 deg per sqrt(m)): three trials a distance.
    EXPECT_NEAR(run->fit.curve.DeviationCm(d), TrueDeviationCm(unit, d), 0.35) << d;
  }
  EXPECT_GT(std::abs(run->fit.curve.DeviationCm(150) - odometry::ThesisDriftCurve().DeviationCm(150)), 1.0);
}

TEST(DriftCalibrationOptions, CheckNamesTheProblem) {
  DriftCalibrationOptions o;
  o.trials = 0;
  EXPECT_NE(o.Check().find("trials"), std::string::npos);
  o = {};
  o.distances_cm = {30, -1};
  EXPECT_NE(o.Check().find("distances_cm"), std::string::npos);
  o = {};
  o.max_count_error = 0;
  EXPECT_NE(o.Check().find("max_count_error"), std::string::npos);
}

}  // namespace
}  // namespace omnihouse::navigation
