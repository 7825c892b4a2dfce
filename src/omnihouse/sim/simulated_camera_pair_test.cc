// SPDX-License-Identifier: MIT
#include "omnihouse/sim/simulated_camera_pair.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace omnihouse::sim {
namespace {

Room Box() {
  Room room;
  room.name = "box";
  room.corners = {{0, 0}, {400, 0}, {400, 300}, {0, 300}};
  room.start = {300, 50, 3.1};
  return room;
}

double MeanAbsDifference(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_L1) / a.total(); }

TEST(SimulatedCameraPair, CapturesWhereTheVehicleTrulyIs) {
  const Room room = Box();
  RenderOptions render;
  render.samples_per_pixel = 1;
  const Renderer renderer(IdealHardware(), render);
  SimulatedVehicle vehicle(room, SimulatedVehicleOptions{});
  SimulatedCameraPair cameras(renderer, room, vehicle);

  const auto first = cameras.Capture();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->lower.size(), cv::Size(640, 480));
  EXPECT_EQ(first->upper.type(), CV_8UC3);  // colour, as the cameras deliver
  EXPECT_EQ(first->timestamp_s, 0.0);
  // Same pose, new noise: the images differ a little; after a move they differ a lot.
  const auto again = cameras.Capture();
  ASSERT_TRUE(again);
  EXPECT_EQ(again->timestamp_s, 1.0);
  const double noise = MeanAbsDifference(first->lower, again->lower);
  EXPECT_GT(noise, 0.0);
  vehicle.MoveForward(100);
  const auto moved = cameras.Capture();
  ASSERT_TRUE(moved);
  EXPECT_GT(MeanAbsDifference(first->lower, moved->lower), 5 * noise);
  // The rendering of the true pose, with that capture's noise seed, is what was captured.
  const RenderedPair truth = renderer.Render(room, vehicle.TruePose(), 1 + 2);
  EXPECT_EQ(cv::norm(truth.lower, moved->lower, cv::NORM_INF), 0.0);
}

TEST(SimulatedCameraPair, DroppedFramesAreNullopt) {
  const Room room = Box();
  RenderOptions render;
  render.samples_per_pixel = 1;
  const Renderer renderer(IdealHardware(), render);
  const SimulatedVehicle vehicle(room, SimulatedVehicleOptions{});
  SimulatedCameraPairOptions options;
  options.drop_probability = 1.0;
  SimulatedCameraPair always_lost(renderer, room, vehicle, options);
  EXPECT_FALSE(always_lost.Capture());
  options.drop_probability = 0.5;
  SimulatedCameraPair sometimes(renderer, room, vehicle, options);
  int lost = 0;
  for (int k = 0; k < 40; ++k) lost += sometimes.Capture() ? 0 : 1;
  EXPECT_GT(lost, 5);
  EXPECT_LT(lost, 35);
  options.drop_probability = 1.5;
  EXPECT_NE(options.Check().find("drop_probability"), std::string::npos);
}

}  // namespace
}  // namespace omnihouse::sim
