// SPDX-License-Identifier: MIT
#include "omnihouse/navigation/drift_calibration.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <random>

#include <gtest/gtest.h>

#include "omnihouse/sim/calibration_scene.h"
#include "omnihouse/sim/renderer.h"
#include "omnihouse/sim/simulated_camera_pair.h"
#include "omnihouse/sim/simulated_vehicle.h"
#include "omnihouse/testing/simulated_survey.h"

namespace omnihouse::navigation {
namespace {

// The run of navigation::CalibrateDrift in the drift calibration hall with `vehicle_hardware`,
// the ideal unit's cameras (so that only the odometer is measured here); with a tape off by up to
// tape_error_cm (uniform) when one is given.
Result<DriftCalibration> RunInHall(const sim::VehicleHardware& vehicle_hardware, bool slip,
                                   std::optional<double> tape_error_cm = std::nullopt) {
  const sim::Room room = sim::DriftCalibrationRoom();
  sim::SimulatedVehicleOptions options;
  options.hardware = vehicle_hardware;
  options.slip = slip;
  std::optional<sim::SimulatedVehicle> vehicle(std::in_place, room, options);
  sim::Hardware unit = sim::IdealHardware();
  unit.vehicle = vehicle_hardware;
  const sim::Renderer renderer(unit, sim::RenderOptions{});
  sim::SimulatedCameraPair cameras(renderer, room, *vehicle);
  sim::PlacedVehicle placed(vehicle);
  std::uint32_t trial = 0;
  const testing::CalibratedRig& cal = testing::IdealUnitCalibratedRig();
  const Perception perception(cal.lower_table, cal.rig, BodyBox{}, PerceptionOptions{});
  geometry::Pose2 start;
  std::mt19937 rng(7);
  TapeReading tape;
  if (tape_error_cm) {
    tape = [&]() -> std::optional<double> {
      const double went = (vehicle->TruePose().translation - start.translation).norm();
      return went + std::uniform_real_distribution<double>(-*tape_error_cm, *tape_error_cm)(rng);
    };
  }
  return CalibrateDrift(
      placed, cameras, perception,
      [&] {
        options.seed = 100 + trial++;
        vehicle.emplace(room, options);
        start = vehicle->TruePose();
      },
      {}, tape);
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

// The heading noise comes from the trials' heading changes, each from the left wall's direction
// before and after the move: it follows the unit's slip, which the robot never reads.
TEST(DriftCalibration, TheHeadingNoiseIsMeasuredFromTheTrialsScatter) {
  sim::VehicleHardware unit = sim::DrawHardware(3).vehicle;
  const auto still = RunInHall(unit, /*slip=*/false);
  ASSERT_TRUE(still) << still.error();
  ASSERT_TRUE(still->heading_deg_per_sqrt_m);
  std::printf("  no slip: %.3f deg per sqrt(m) (the wall direction's own noise)\n", *still->heading_deg_per_sqrt_m);
  EXPECT_LT(*still->heading_deg_per_sqrt_m, 0.1);
  for (const double truth : {0.3, 0.9}) {
    unit.slip.heading_deg_per_sqrt_m = truth;
    const auto run = RunInHall(unit, /*slip=*/true);
    ASSERT_TRUE(run) << run.error();
    ASSERT_TRUE(run->heading_deg_per_sqrt_m);
    std::printf("  slip %.1f deg per sqrt(m): measured %.3f\n", truth, *run->heading_deg_per_sqrt_m);
    // 21 trials, 14 degrees of freedom: the estimate's own spread is about 20 %; the wheels'
    // controllers' stop error adds its own heading error (0.05 cm a wheel over a 33 cm base).
    EXPECT_GT(*run->heading_deg_per_sqrt_m, 0.6 * truth);
    EXPECT_LT(*run->heading_deg_per_sqrt_m, 1.5 * truth);
  }
}

// The turn noise and the wheel base come from full turns on the spot: the wall stands still, the
// robot's heading after the turn is off by the turn's error against its encoders' count.
TEST(DriftCalibration, TheTurnNoiseIsMeasuredFromFullTurns) {
  sim::VehicleHardware unit = sim::DrawHardware(3).vehicle;
  for (const double truth : {0.005, 0.015}) {
    unit.slip.turn_fraction = truth;
    const auto run = RunInHall(unit, /*slip=*/true);
    ASSERT_TRUE(run) << run.error();
    ASSERT_EQ(run->turn_errors_rad.size(), 8u);
    ASSERT_TRUE(run->turn_fraction && run->mean_turn_error_rad);
    ASSERT_TRUE(run->wheel_base_cm);
    std::printf("  turn slip %.1f %%: measured %.2f %%, mean error %+.2f deg, wheel base %.3f cm\n", 100 * truth,
                100 * *run->turn_fraction, *run->mean_turn_error_rad * 180 / std::numbers::pi, *run->wheel_base_cm);
    // A turn on the spot rolls each wheel its true radius over the true base: the base for which
    // the encoders (nominal radii) count the true turn is b (1 + e_base) / (1 + mean wheel error).
    const double effective = unit.wheel_base_cm * (1 + unit.wheel_base_error) /
                             (1 + 0.5 * (unit.left_wheel_radius_error + unit.right_wheel_radius_error));
    EXPECT_NEAR(*run->wheel_base_cm, effective, 0.05);
    EXPECT_NEAR(WithMeasuredWheels(*run, odometry::WheelModel{}).wheel_base_cm, *run->wheel_base_cm, 0.0);
    // 8 turns, 7 degrees of freedom: about 27 % spread; the per-turn 0.1 deg is folded in.
    EXPECT_GT(*run->turn_fraction, 0.5 * truth);
    EXPECT_LT(*run->turn_fraction, 1.6 * truth);
    const odometry::OdometerNoise noise = WithMeasuredNoise(*run, odometry::OdometerNoise{});
    EXPECT_EQ(noise.turn_fraction, *run->turn_fraction);
    EXPECT_EQ(noise.heading_deg_per_sqrt_m, *run->heading_deg_per_sqrt_m);
    EXPECT_EQ(noise.distance_fraction, odometry::OdometerNoise{}.distance_fraction);  // not measured here
  }
}

// The wheels' true size: a person reads with a tape how far each straight move went. A wall
// beside the robot cannot show it, and a survey's loop closes whatever it is.
TEST(DriftCalibration, TheWheelsTrueSizeIsMeasuredWithATape) {
  const sim::VehicleHardware unit = sim::DrawHardware(3).vehicle;  // wheels +0.81 % / +0.63 %
  const double truth = 1.0 + 0.5 * (unit.left_wheel_radius_error + unit.right_wheel_radius_error);
  const auto run = RunInHall(unit, /*slip=*/true, /*tape_error_cm=*/0.3);
  ASSERT_TRUE(run) << run.error();
  ASSERT_TRUE(run->distance_scale && run->distance_scale_sigma && run->distance_fraction && run->distance_floor_cm);
  std::printf("  distance scale %.5f +- %.3f %% (true %.5f), per move %.2f %% (slip %.2f %%) and %.3f cm\n",
              *run->distance_scale, 100 * *run->distance_scale_sigma, truth, 100 * *run->distance_fraction,
              100 * unit.slip.distance_fraction, *run->distance_floor_cm);
  // 21 moves of 30-150 cm, each off by its slip (0.5 %) and the tape (up to 3 mm): about 0.1 %.
  EXPECT_NEAR(*run->distance_scale, truth, 0.003);
  EXPECT_LT(std::abs(*run->distance_scale - truth), 3.0 * *run->distance_scale_sigma);
  EXPECT_LT(*run->distance_scale_sigma, 0.003);
  EXPECT_GT(*run->distance_fraction, 0.5 * unit.slip.distance_fraction);
  EXPECT_LT(*run->distance_fraction, 2.0 * unit.slip.distance_fraction);
  EXPECT_EQ(WithMeasuredWheels(*run, odometry::WheelModel{}).distance_scale, *run->distance_scale);
  const odometry::OdometerNoise noise = WithMeasuredNoise(*run, odometry::OdometerNoise{});
  EXPECT_EQ(noise.distance_scale_sigma, *run->distance_scale_sigma);
  EXPECT_EQ(noise.distance_fraction, *run->distance_fraction);
  // The floor is the tape's reading (uniform within 3 mm: 0.17 cm) and the wheels' stops
  // (0.05 cm each), no longer a loose 0.3 cm guess on top of the measured scatter.
  EXPECT_LT(*run->distance_floor_cm, 0.3);
  EXPECT_GT(*run->distance_floor_cm, 0.1);  // measured 0.21 cm: not stuck at a reading's 0.03
  EXPECT_EQ(noise.distance_floor_cm, *run->distance_floor_cm);
}

TEST(DriftCalibration, TheDistanceScaleIsFittedThroughTheOrigin) {
  // Taped = 1.01 counted, each off by +-0.2 cm in turn: k = 1.01 within the sums' asymmetry.
  std::vector<DriftTrial> trials;
  for (int i = 0; i < 10; ++i) {
    DriftTrial t;
    t.distance_cm = t.counted_cm = 100.0;
    t.taped_cm = 101.0 + (i % 2 == 0 ? 0.2 : -0.2);
    trials.push_back(t);
  }
  trials.push_back(DriftTrial{});  // no tape reading: left out
  const std::optional<ScaleFit> fit = FitDistanceScale(trials);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->k, 1.01, 1e-12);
  // s^2 = 10 * 0.04 / 9, sum(c^2) = 1e5: sigma(k) = sqrt(s^2 / 1e5) / k.
  EXPECT_NEAR(fit->sigma, std::sqrt(0.4 / 9 / 1e5) / 1.01, 1e-12);
  // Moves of one length: the scatter (10 / 9 of 0.04 cm^2 a move) is all the fraction's, and no
  // floor is measured.
  EXPECT_NEAR(fit->fraction, std::sqrt(0.4 / 1e5 * 10 / 9), 1e-12);
  EXPECT_FALSE(fit->floor_cm);
  DriftCalibration run;
  run.trials = trials;
  SetTapedDistanceScale(odometry::WheelModel{}, run);
  EXPECT_FALSE(run.distance_floor_cm);
  EXPECT_EQ(WithMeasuredNoise(run, odometry::OdometerNoise{}).distance_floor_cm, odometry::OdometerNoise{}.distance_floor_cm);
  EXPECT_FALSE(FitDistanceScale({trials[0]}));  // one reading fixes no scatter
}

// Moves of two lengths tell the scatter's floor from its share of the length: off by
// +-hypot(0.005 D, 0.2 cm) each, 30 and 150 cm long, the fit gives both back (times the degree
// of freedom k took: 8 readings, 8 / 7 of the variance).
TEST(DriftCalibration, TheMovesScatterIsSplitIntoAFractionAndAFloor) {
  std::vector<DriftTrial> trials;
  for (const double d : {30.0, 150.0})
    for (int i = 0; i < 4; ++i) {
      DriftTrial t;
      t.distance_cm = t.counted_cm = d;
      t.taped_cm = d + (i % 2 == 0 ? 1.0 : -1.0) * std::hypot(0.005 * d, 0.2);
      trials.push_back(t);
    }
  const std::optional<ScaleFit> fit = FitDistanceScale(trials);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->k, 1.0, 1e-12);
  EXPECT_NEAR(fit->fraction, 0.005 * std::sqrt(8.0 / 7.0), 1e-9);
  ASSERT_TRUE(fit->floor_cm);
  EXPECT_NEAR(*fit->floor_cm, 0.2 * std::sqrt(8.0 / 7.0), 1e-9);
  // Short moves scattering more than long ones: the best fit's fraction would be negative; no
  // fraction and the floor take it all (the floor's edge fits worse).
  for (size_t i = 0; i < trials.size(); ++i) {
    DriftTrial& t = trials[i];
    t.taped_cm = t.distance_cm + (i % 2 == 0 ? 1.0 : -1.0) * (t.distance_cm < 100 ? 0.4 : 0.3);
  }
  const std::optional<ScaleFit> flat = FitDistanceScale(trials);
  ASSERT_TRUE(flat && flat->floor_cm);
  EXPECT_EQ(flat->fraction, 0.0);
  EXPECT_GT(*flat->floor_cm, 0.3);
  EXPECT_LT(*flat->floor_cm, 0.45);
  trials[0].taped_cm = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(FitDistanceScale(trials));  // not a reading
}

TEST(DriftCalibration, HeadingNoiseIsPooledOverDistances) {
  // Two trials at 100 cm turning +1 and -1 deg, two at 400 cm turning +2 and -2 deg: each distance
  // gives k^2 = s^2 / (D / 1 m) = 2 deg^2 and 2 deg^2, pooled k = sqrt(2) deg per sqrt(m).
  auto trial = [](double d, double turn_deg) {
    DriftTrial t;
    t.distance_cm = d;
    t.before_direction_rad = std::numbers::pi / 2;
    t.after_direction_rad = std::numbers::pi / 2 - turn_deg * std::numbers::pi / 180;
    return t;
  };
  EXPECT_NEAR(trial(100, 1).heading_change_rad(), std::numbers::pi / 180, 1e-12);
  const auto k = HeadingNoiseDegPerSqrtM({trial(100, 1), trial(100, -1), trial(400, 2), trial(400, -2)});
  ASSERT_TRUE(k);
  EXPECT_NEAR(*k, std::sqrt(2.0), 1e-9);
  EXPECT_FALSE(HeadingNoiseDegPerSqrtM({trial(100, 1), trial(400, 2)}));  // one trial a distance
  // A wall direction that flips its sign (the same line, the other way along it) is no turn.
  DriftTrial flipped = trial(100, 1);
  flipped.after_direction_rad -= std::numbers::pi;
  EXPECT_NEAR(flipped.heading_change_rad(), std::numbers::pi / 180, 1e-12);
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
