// SPDX-License-Identifier: MIT
// Stage 3 on one survey of thesis-lab (44 image pairs, 8 walls, the joint layout), single-threaded:
// the whole of DetectHouseLayout (both cameras' wall images, ceiling, mopboard, doors, windows),
// and the upper camera's wall images alone (the sampling through the tables, its largest part).
// The survey is run once in set-up.
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "omnihouse/layout/house_layout.h"
#include "omnihouse/layout/joint_layout.h"
#include "omnihouse/layout/survey_stops.h"
#include "omnihouse/testing/shared_rooms.h"
#include "omnihouse/testing/simulated_house.h"

namespace omnihouse::layout {
namespace {

struct HouseFixture {
  FloorLayout floor;
  std::vector<StopImages> stops;
  RigViews views;

  HouseFixture() {
    const sim::Room room = testing::SharedThesisLab();
    std::vector<navigation::CycleRecord> cycles;
    std::vector<robot::ImagePair> images;
    const testing::SimulatedSurvey s = testing::RunIdealUnitSurvey(
        room, 1, navigation::SurveyOptions{},
        [&](const navigation::CycleRecord& r, const geometry::Pose2&, const sim::SimulatedVehicle&) { cycles.push_back(r); },
        {}, &images);
    const auto thesis = ThesisFloorLayout(s.summary.wall_data);
    const SurveyStops in = StopsFromCycles(cycles, odometry::Odometer{}, camera::RigOptions{}.l_bias_cm);
    const auto joint = thesis ? JointRefine(*thesis, in.stops, in.motions) : std::nullopt;
    if (!joint) {
      std::fprintf(stderr, "house_bench: the survey's layout failed\n");
      std::exit(2);
    }
    floor = joint->layout;
    stops = SurveyStopImages(cycles, joint->poses, std::move(images), room.wall_count());
    views = testing::IdealUnitRigViews();
  }
};

const HouseFixture& Fixture() {
  static const auto* f = new HouseFixture();
  return *f;
}

void BM_DetectHouseLayout(benchmark::State& state) {
  const HouseFixture& f = Fixture();
  for (auto _ : state) benchmark::DoNotOptimize(DetectHouseLayout(f.floor, f.stops, f.views));
}

void BM_UpperWallImages(benchmark::State& state) {
  const HouseFixture& f = Fixture();
  for (auto _ : state) benchmark::DoNotOptimize(BuildWallImages(f.floor, f.stops, f.views, camera::CameraId::kUpper));
}

BENCHMARK(BM_DetectHouseLayout)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_UpperWallImages)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace omnihouse::layout
