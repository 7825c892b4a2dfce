// SPDX-License-Identifier: MIT
// Issue 4 §5: surveys of generated rooms (sim::GenerateRoom), 4 to 16 walls, with the default
// noise, drift and slip. As in survey_test.cc the survey sees only the rendered images, its
// commanded odometry and the rig calibrated from the rendered calibration scene; the truth (the
// room, the true poses) is used here only to check. 56 rooms (8 seeds for each even wall count
// 4..16): no contact in any room, at least 98 % back at the start with every wall, and every
// WallData point of those near its true wall. One line per room and a summary are printed.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "omnihouse/navigation/survey.h"
#include "omnihouse/sim/room_generator.h"
#include "omnihouse/testing/simulated_survey.h"

namespace omnihouse::navigation {
namespace {

// For diagnosis only (the defaults are the test): GEN_LOG=1 prints every cycle, the room's corners
// and each wall's points off by more than 3 cm; GEN_WALLS=k surveys only the rooms of k walls,
// GEN_SEED0 and GEN_ROOMS choose the seeds.
double EnvOr(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v ? std::atof(v) : fallback;
}

// The bound on every WallData point's distance from its true wall, in the GCS of the corrected
// odometry: survey_test.cc's 3 cm (the floor points' error near the robot plus the pose's drift
// round a small room) plus a drift proportional to the path. Without a loop closure the
// corrected pose drifts along the path: its heading is reset, modulo 90 degrees, to the first
// wall's direction as measured in the first cycles, and that measurement's error (about 1
// degree) bends every later leg; each left turn adds its slip for the steps before the next wall
// is beside. Measured over the 56 rooms: at most 3 cm + 0.47 % of the distance driven (14.2 cm
// after 24 m, seed 1 with 16 walls).
constexpr double kPointErrorCm = 3.0;
constexpr double kDriftFraction = 0.0075;

struct Outcome {
  testing::SimulatedSurvey survey;
  double max_error_cm = 0.0;  // over every WallData point of a completed survey
  double bound_cm = 0.0;      // kPointErrorCm + kDriftFraction * the distance driven
};

Outcome SurveyRoom(const sim::Room& room, std::uint32_t seed, bool log_cycles) {
  SurveyOptions options;
  options.max_cycles = 600;  // a failed room stops within this budget (a completed one needs < 200)
  auto log = [&](const CycleRecord& r, const geometry::Pose2& truth, const sim::SimulatedVehicle& vehicle) {
    if (!log_cycles) return;
    auto opt = [](const std::optional<double>& v) { return v ? *v : -1.0; };
    const geometry::Pose2 t = vehicle.TruePose();
    std::printf("  pose error %.2f cm, %.2f deg\n", (r.pose.translation - truth.translation).norm(),
                geometry::NormalizeAngle(r.pose.rotation_rad - truth.rotation_rad) * 57.2958);
    std::printf("  cycle %d wall %d: L %.1f F %.1f R %.1f LB %.1f | adjust %.1f deg fwd %.1f turn %.0f deg%s"
                " | true (%.0f, %.0f, %.0f deg)\n",
                r.cycle, r.wall_index, opt(r.distances.left), opt(r.distances.front), opt(r.distances.right),
                opt(r.distances.left_back), r.command.adjust_rad * 57.2958, r.command.forward_cm,
                r.command.turn_rad * 57.2958, r.bumped ? " BUMP" : "", t.translation.x(), t.translation.y(),
                t.rotation_rad * 57.2958);
  };
  Outcome o;
  o.survey = testing::RunIdealUnitSurvey(room, seed, options, log);
  const SurveySummary& s = o.survey.summary;
  const int n = room.wall_count();
  if (log_cycles)
    for (int k = 0; k < n; ++k) std::printf("  corner %d: (%.0f, %.0f)\n", k, room.corners[k].x(), room.corners[k].y());
  o.bound_cm = kPointErrorCm + kDriftFraction * s.distance_cm;
  if (s.stop == StopReason::kBackAtStart && s.walls == n) {
    for (int i = 0; i < s.walls; ++i) {
      const testing::WallCheck& w = o.survey.walls[i];
      if (log_cycles) {
        for (size_t j = 0; j < w.errors_cm.size(); ++j)
          if (w.errors_cm[j] > 3.0)
            std::printf("    wall %d point (%.1f, %.1f): %.2f cm off\n", i, w.points_in_room[j].x(),
                        w.points_in_room[j].y(), w.errors_cm[j]);
        std::printf("  survey wall %d (room wall %d, %.0f cm): %zu points, max %.2f cm\n", i, w.room_wall,
                    room.WallLength(w.room_wall), w.errors_cm.size(), w.max_cm);
      }
      o.max_error_cm = std::max(o.max_error_cm, w.max_cm);
    }
  }
  return o;
}

TEST(GeneratedRoomsTest, SurveysReturnToStartWithEveryWall) {
  const auto t0 = std::chrono::steady_clock::now();
  const bool log_cycles = std::getenv("GEN_LOG") != nullptr;
  const int per_count = static_cast<int>(EnvOr("GEN_ROOMS", 8));
  const int only_walls = static_cast<int>(EnvOr("GEN_WALLS", 0));
  const int first_seed = static_cast<int>(EnvOr("GEN_SEED0", 1));
  int rooms = 0, completed = 0, collisions = 0;
  double worst_error = 0.0, worst_drift = 0.0;
  for (int walls = 4; walls <= 16; walls += 2) {
    if (only_walls && walls != only_walls) continue;
    for (int k = 0; k < per_count; ++k) {
      const unsigned seed = static_cast<unsigned>(first_seed + k);
      const Result<sim::Room> room = sim::GenerateRoom(seed, sim::SurveyableRoomOptions(walls));
      ASSERT_TRUE(room.ok()) << "seed " << seed << ", " << walls << " walls: " << room.error();
      const auto r0 = std::chrono::steady_clock::now();
      const Outcome o = SurveyRoom(*room, seed, log_cycles);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
      const bool done = o.survey.summary.stop == StopReason::kBackAtStart && o.survey.summary.walls == walls;
      ++rooms;
      completed += done;
      collisions += o.survey.collisions;
      if (done) {
        worst_error = std::max(worst_error, o.max_error_cm);
        worst_drift = std::max(worst_drift, (o.max_error_cm - kPointErrorCm) / o.survey.summary.distance_cm);
      }
      std::printf("seed %u, %d walls: %s, %d survey walls, %d cycles, %.0f cm driven, %d collisions, max point error %.2f cm (bound %.1f) (%.1f s)\n",
                  seed, walls, StopReasonName(o.survey.summary.stop), o.survey.summary.walls, o.survey.summary.cycles, o.survey.summary.distance_cm, o.survey.collisions,
                  o.max_error_cm, o.bound_cm, secs);
      std::fflush(stdout);
      EXPECT_EQ(o.survey.collisions, 0) << room->name;
      if (done) {
        EXPECT_LE(o.max_error_cm, o.bound_cm) << room->name;
      }
    }
  }
  const double rate = rooms ? static_cast<double>(completed) / rooms : 0.0;
  std::printf("summary: %d/%d rooms completed (%.1f %%), %d collisions, worst point error %.2f cm, at most %.1f cm + %.2f %% of the path, %.0f s\n",
              completed, rooms, 100.0 * rate, collisions, worst_error, kPointErrorCm, 100.0 * worst_drift,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  EXPECT_EQ(collisions, 0);
  EXPECT_GE(rate, 0.98);
}

}  // namespace
}  // namespace omnihouse::navigation
