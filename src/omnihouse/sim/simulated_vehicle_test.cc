// SPDX-License-Identifier: MIT
#include "omnihouse/sim/simulated_vehicle.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "omnihouse/geometry/polygon.h"
#include "omnihouse/odometry/wheel_odometry.h"

namespace omnihouse::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// A 20 x 20 m hall with the robot in the middle facing +x, far from every wall.
Room Hall() {
  Room room;
  room.name = "hall";
  room.corners = {{0, 0}, {2000, 0}, {2000, 2000}, {0, 2000}};
  room.start = {1000, 1000, 0.0};
  return room;
}

// Lateral (leftward) and forward displacement of the true pose from the start, in the start frame.
Eigen::Vector2d ForwardLeft(const SimulatedVehicle& v) {
  const geometry::Pose2 start = v.RoomFromGcs();
  const Eigen::Vector2d d = v.TruePose().translation - start.translation;
  const double h = geometry::HeadingRad(start);
  return {d.dot(Eigen::Vector2d(std::cos(h), std::sin(h))), d.dot(Eigen::Vector2d(-std::sin(h), std::cos(h)))};
}

// The ideal unit without slip: the thesis' drift curve (3.32), exact wheels.
SimulatedVehicleOptions IdealNoSlip() {
  SimulatedVehicleOptions options;
  options.hardware = IdealHardware().vehicle;
  options.slip = false;
  return options;
}

TEST(SimulatedVehicle, DriftWithoutSlipReproducesTable32) {
  const SimulatedVehicleOptions options = IdealNoSlip();
  const odometry::WheelModel wheels;  // the nominal design, as the ideal unit's
  const double tick = wheels.DistanceCm(1);
  SimulatedVehicle v(Hall(), options);
  EXPECT_FALSE(v.MoveForward(150).bumped);
  const Eigen::Vector2d fl = ForwardLeft(v);
  // Table 3.2: 3.32 cm leftward after 150 cm.
  EXPECT_NEAR(fl.y(), 3.32, 0.05);
  EXPECT_NEAR(fl.x(), 150.0, tick);
  // Every distance follows (3.32); the encoders saw a straight move of that length, to a tick.
  for (double d : {30.0, 70.0, 110.0}) {
    SimulatedVehicle w(Hall(), options);
    w.MoveForward(d);
    EXPECT_NEAR(ForwardLeft(w).y(), odometry::ThesisDriftCurve().DeviationCm(d), 1e-3) << d;
    const robot::WheelTicks t = w.Odometry();
    EXPECT_EQ(t.left, t.right);
    EXPECT_NEAR(wheels.DistanceCm(t.left), d, 1.5 * tick);
  }
}

TEST(SimulatedVehicle, EncodersCountTheWheelsNotTheBody) {
  // A unit whose right wheel is 1 % larger: it curves left, the encoders count equal ticks.
  SimulatedVehicleOptions options = IdealNoSlip();
  options.hardware.drift = {};
  options.hardware.right_wheel_radius_error = 0.01;
  SimulatedVehicle v(Hall(), options);
  v.MoveForward(100);
  const robot::WheelTicks t = v.Odometry();
  EXPECT_EQ(t.left, t.right);
  const double turned = geometry::NormalizeAngle(geometry::HeadingRad(v.TruePose()) - geometry::HeadingRad(v.RoomFromGcs()));
  // The body turned by the wheels' difference over the wheel base: 1 cm / 33 cm.
  EXPECT_NEAR(turned, 1.0 / 33.0, 1e-3);
  EXPECT_NEAR(ForwardLeft(v).y(), 0.5 * 100 * 1.0 / 33.0, 0.05);
}

TEST(SimulatedVehicle, EncodersSeeTheControllersStopErrorButNotSlip) {
  SimulatedVehicleOptions options;
  options.hardware = DrawHardware(3).vehicle;
  options.hardware.stop_error_cm = 0.5;
  SimulatedVehicle v(Hall(), options);
  const odometry::WheelModel wheels;
  std::int64_t differences = 0;
  for (int k = 0; k < 15; ++k) {  // 7.5 m of the hall's 10 m ahead
    const robot::WheelTicks before = v.Odometry();
    v.MoveForward(50);
    const robot::WheelTicks moved = v.Odometry() - before;
    differences += std::abs(moved.left - moved.right);
    // Each wheel within a few stop-error sigmas of the commanded roll.
    EXPECT_NEAR(wheels.DistanceCm(moved.left), 50.0, 2.5);
    EXPECT_NEAR(wheels.DistanceCm(moved.right), 50.0, 2.5);
  }
  EXPECT_GT(differences, 0);  // the controller's stop errors do show in the counts
  // Without stop errors the counts are the command's exactly, however much the wheels slip.
  options.hardware.stop_error_cm = 0.0;
  options.hardware.slip.distance_fraction = 0.05;
  options.hardware.slip.heading_deg_per_sqrt_m = 3.0;
  SimulatedVehicle slipping(Hall(), options);
  const robot::WheelTicks before = slipping.Odometry();
  slipping.MoveForward(50);
  const robot::WheelTicks moved = slipping.Odometry() - before;
  EXPECT_EQ(moved.left, wheels.Ticks(50.0));
  EXPECT_EQ(moved.right, wheels.Ticks(50.0));
  const double driven = (slipping.TruePose().translation - slipping.RoomFromGcs().translation).norm();
  EXPECT_GT(std::abs(driven - 50.0), 0.01);  // the body did not go where the counts say
}

TEST(SimulatedVehicle, OdometerMeasuresTheWheelsNotTheCommand) {
  SimulatedVehicleOptions options;
  options.hardware = IdealHardware().vehicle;
  SimulatedVehicle v(Hall(), options);
  const odometry::WheelModel wheels;
  v.MoveForward(120);
  v.Turn(kPi / 2);
  v.MoveForward(80);
  // Integrated with the nominal wheel model: 120 forward (+y of the GCS), a left turn, 80 along -x.
  const robot::WheelTicks t = v.Odometry();
  EXPECT_NEAR(wheels.DistanceCm(t.left + t.right) / 2, 200.0, 0.5);
  EXPECT_NEAR(wheels.DistanceCm(t.right - t.left) / wheels.wheel_base_cm, kPi / 2, 0.02);
  // The truth differs by drift and slip, by centimetres.
  const geometry::Pose2 commanded = geometry::AdvanceVehicle(
      geometry::AdvanceVehicle(geometry::Pose2::Identity(), 120, 0, kPi / 2), 80, 0, 0);
  const geometry::Pose2 odo_in_room = v.RoomFromGcs() * commanded;
  const double error = (odo_in_room.translation - v.TruePose().translation).norm();
  EXPECT_GT(error, 0.5);
  EXPECT_LT(error, 15.0);
}

TEST(SimulatedVehicle, DrivingIntoAWallIsRecorded) {
  Room room;
  room.corners = {{0, 0}, {400, 0}, {400, 300}, {0, 300}};
  room.start = {200, 150, 0.0};  // facing wall 1 (x = 400), 200 cm away
  SimulatedVehicle v(room, SimulatedVehicleOptions{});
  EXPECT_FALSE(v.MoveForward(100).bumped);
  EXPECT_TRUE(v.collisions().empty());
  EXPECT_TRUE(v.MoveForward(200).bumped);
  ASSERT_EQ(v.collisions().size(), 1u);
  const CollisionEvent& e = v.collisions()[0];
  EXPECT_EQ(e.command_index, 1);
  EXPECT_EQ(e.wall, 1);
  // Stopped at the wall: the body's front (22 cm ahead of V) within a step of x = 400, not beyond.
  const auto shape = geometry::OrientedRectangle(v.TruePose().translation, geometry::HeadingRad(v.TruePose()), 44, 38);
  const geometry::Clearance c = geometry::ShapeClearance(shape, room.corners);
  EXPECT_TRUE(c.inside);
  EXPECT_LT(c.distance, 2.0);
  EXPECT_EQ(e.room_from_vcs.translation, v.TruePose().translation);
  // The encoders counted what the wheels rolled: the first move and the second up to the wall.
  const odometry::WheelModel wheels;
  const double counted = wheels.DistanceCm(v.Odometry().left);
  const double driven = (v.TruePose().translation - v.RoomFromGcs().translation).norm();
  EXPECT_NEAR(counted, driven, 2.0);
  EXPECT_LT(counted, 290.0);
}

TEST(SimulatedVehicle, FurnitureStopsItButATableOnHighLegsLetsItPass) {
  Room room = Hall();
  Furniture cabinet;
  cabinet.x_cm = 1150, cabinet.y_cm = 1000, cabinet.width_cm = 40, cabinet.depth_cm = 120, cabinet.height_cm = 90;
  room.furniture = {cabinet};
  ASSERT_FALSE(ValidateRoom(room));
  SimulatedVehicleOptions options;
  options.slip = false;
  options.hardware = IdealHardware().vehicle;
  options.hardware.drift = {};
  SimulatedVehicle v(room, options);
  EXPECT_TRUE(v.MoveForward(300).bumped);  // facing +x: its front reaches the cabinet at x = 1130
  ASSERT_EQ(v.collisions().size(), 1u);
  EXPECT_EQ(v.collisions()[0].wall, -1);
  EXPECT_NEAR(v.TruePose().translation.x() + 22.0, 1130.0, 1.5);
  // A table top 80 cm up on four 5 cm legs at its corners: the robot (70 cm with its mast) passes
  // between them.
  Furniture table = cabinet;
  table.width_cm = 120;
  table.legs = Furniture::Legs{80.0, 5.0};
  table.height_cm = 85;
  room.furniture = {table};
  ASSERT_FALSE(ValidateRoom(room));
  SimulatedVehicle w(room, options);
  EXPECT_FALSE(w.MoveForward(300).bumped);
}

TEST(SimulatedVehicle, AnOpenDoorsLeafStopsIt) {
  Room room = Hall();
  room.start = {1000, 50, 0.0};  // along wall 0 (y = 0), facing +x
  room.openings = {{Opening::Type::kDoor, 0, 1100, 90, 0, 205, {}, 90.0, {}}};  // the leaf along x = 1096..1100
  ASSERT_FALSE(ValidateRoom(room));
  const std::vector<Eigen::Vector2d> leaf = OpenLeafCorners(room, room.openings[0]);
  ASSERT_EQ(leaf.size(), 4u);
  EXPECT_NEAR(std::min({leaf[0].x(), leaf[1].x(), leaf[2].x(), leaf[3].x()}), 1096.0, 1e-9);
  SimulatedVehicleOptions options;
  options.slip = false;
  options.hardware = IdealHardware().vehicle;
  options.hardware.drift = {};
  SimulatedVehicle v(room, options);
  EXPECT_TRUE(v.MoveForward(300).bumped);
  ASSERT_EQ(v.collisions().size(), 1u);
  EXPECT_EQ(v.collisions()[0].wall, -1);
  EXPECT_NEAR(v.TruePose().translation.x() + 22.0, 1096.0, 1.5);
  room.openings[0].open_deg = 0.0;  // closed, it is part of the wall
  SimulatedVehicle w(room, options);
  EXPECT_FALSE(w.MoveForward(300).bumped);
}

TEST(SimulatedVehicle, SameSeedSameMotion) {
  auto run = [](std::uint32_t seed) {
    SimulatedVehicleOptions options;
    options.seed = seed;
    SimulatedVehicle v(Hall(), options);
    for (int k = 0; k < 20; ++k) {
      v.MoveForward(40 + 5 * k);
      v.Turn(0.3 * ((k % 3) - 1));
    }
    return v.TruePose();
  };
  const geometry::Pose2 a = run(7), b = run(7), c = run(8);
  // Exactly the same numbers, not merely close.
  EXPECT_EQ(a.translation.x(), b.translation.x());
  EXPECT_EQ(a.translation.y(), b.translation.y());
  EXPECT_EQ(a.rotation_rad, b.rotation_rad);
  EXPECT_GT((a.translation - c.translation).norm(), 1e-3);
}

TEST(SimulatedVehicleOptions, CheckNamesTheProblem) {
  SimulatedVehicleOptions o;
  o.hardware.slip.turn_deg = -1;
  EXPECT_NE(o.Check().find("slip"), std::string::npos);
  o = {};
  o.collision_step_cm = 0;
  EXPECT_NE(o.Check().find("collision_step_cm"), std::string::npos);
}

}  // namespace
}  // namespace omnihouse::sim
