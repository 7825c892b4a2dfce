// SPDX-License-Identifier: MIT
#include "omnihouse/sim/simulated_vehicle.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "omnihouse/geometry/polygon.h"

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

TEST(SimulatedVehicle, DriftWithoutSlipReproducesTable32) {
  SimulatedVehicleOptions options;
  options.slip = false;
  SimulatedVehicle v(Hall(), options);
  EXPECT_FALSE(v.MoveForward(150).bumped);
  const Eigen::Vector2d fl = ForwardLeft(v);
  // Table 3.2: 3.32 cm leftward after 150 cm.
  EXPECT_NEAR(fl.y(), 3.32, 0.05);
  EXPECT_NEAR(fl.x(), 150.0, 1e-9);
  // Every distance follows (3.32) exactly; the odometer saw none of it.
  for (double d : {30.0, 70.0, 110.0}) {
    SimulatedVehicle w(Hall(), options);
    w.MoveForward(d);
    EXPECT_NEAR(ForwardLeft(w).y(), odometry::ThesisDriftCurve().DeviationCm(d), 1e-9) << d;
    EXPECT_NEAR(w.Odometry().translation.norm(), d, 1e-9);
  }
  EXPECT_NEAR(geometry::HeadingRad(v.Odometry()), kPi / 2, 1e-12);  // the odometer: straight ahead
}

TEST(SimulatedVehicle, OdometerReportsTheCommandsOnly) {
  SimulatedVehicle v(Hall(), SimulatedVehicleOptions{});
  v.MoveForward(120);
  v.Turn(kPi / 2);
  v.MoveForward(80);
  // Commanded: 120 forward (+y of the GCS = the VCS at the start), a left turn, 80 forward (-x).
  EXPECT_NEAR(v.Odometry().translation.x(), -80, 1e-9);
  EXPECT_NEAR(v.Odometry().translation.y(), 120, 1e-9);
  EXPECT_NEAR(geometry::HeadingRad(v.Odometry()), kPi, 1e-12);
  // The truth differs by drift and slip, by centimetres.
  const geometry::Pose2 odo_in_room = v.RoomFromGcs() * v.Odometry();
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
  // The odometer still believes the whole command.
  EXPECT_NEAR(v.Odometry().translation.y(), 300, 1e-9);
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
  o.turn_slip_deg = -1;
  EXPECT_NE(o.Check().find("slip"), std::string::npos);
  o = {};
  o.collision_step_cm = 0;
  EXPECT_NE(o.Check().find("collision_step_cm"), std::string::npos);
}

}  // namespace
}  // namespace omnihouse::sim
