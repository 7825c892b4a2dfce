// SPDX-License-Identifier: MIT
// Issue 5 §4's targets on generated rooms (sim::GenerateRoom, the rooms the survey can drive
// round: sim::SurveyableRoomOptions), with the default noise, drift and slip: Stages 1-3 as
// `omnihouse survey` runs them, the result scored by eval::Evaluate against the room. Asserted per
// room: mean wall-width error <= 0.5 %, worst wall <= 2 %, perimeter <= 0.1 %, every door and
// window found and typed right with every edge within 3 cm and nothing else found, the ceiling
// within 1 %. Alg. 5.1's figures on the same surveys are printed beside them. One line per room.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "omnihouse/eval/accuracy.h"
#include "omnihouse/sim/room_generator.h"
#include "omnihouse/testing/simulated_house.h"

namespace omnihouse::layout {
namespace {

TEST(GeneratedHouses, MeetIssue5Targets) {
  // GEN_ROOMS: seeds per wall count (default 3), for a longer run by hand.
  const int per_count = std::getenv("GEN_ROOMS") ? std::atoi(std::getenv("GEN_ROOMS")) : 3;
  navigation::SurveyOptions survey;
  survey.max_cycles = 600;
  double worst_mean = 0, worst_wall = 0, worst_perimeter = 0, worst_edge = 0, worst_ceiling = 0;
  double thesis_worst_mean = 0, thesis_worst_wall = 0, thesis_worst_perimeter = 0;
  int rooms = 0, openings = 0;
  for (int walls = 4; walls <= 12; walls += 2) {
    for (int k = 0; k < per_count; ++k) {
      const unsigned seed = 100 + static_cast<unsigned>(k);
      const Result<sim::Room> room = sim::GenerateRoom(seed, sim::SurveyableRoomOptions(walls));
      ASSERT_TRUE(room.ok()) << room.error();
      const std::string what = "seed " + std::to_string(seed) + ", " + std::to_string(walls) + " walls";
      const auto t0 = std::chrono::steady_clock::now();
      const testing::SimulatedHouse h = testing::RunIdealUnitHouse(*room, seed, {}, survey);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ASSERT_EQ(h.survey.summary.stop, navigation::StopReason::kBackAtStart) << what;
      ASSERT_TRUE(h.thesis && h.joint) << what;
      const eval::AccuracyReport a = eval::Evaluate(*room, h.layout);
      const eval::AccuracyReport t = eval::Evaluate(*room, *h.thesis);
      ASSERT_TRUE(a.walls_matched && a.mean_abs_error_percent && a.max_abs_error_percent) << what;
      std::printf("%s: joint mean %.3f %% worst %.3f %% perimeter %+.3f %% | thesis mean %.3f %% worst %.3f %% perimeter "
                  "%+.3f %% | ceiling %+.2f %% | %d/%d openings typed right, %zu extra, worst edge %.2f cm (%.1f s)\n",
                  what.c_str(), *a.mean_abs_error_percent, *a.max_abs_error_percent, a.perimeter_error_percent,
                  t.mean_abs_error_percent.value_or(99), t.max_abs_error_percent.value_or(99), t.perimeter_error_percent,
                  a.ceiling_error_percent.value_or(99), a.openings_typed_correctly, a.openings_real,
                  a.unmatched_estimated.size(), a.opening_max_abs_edge_error_cm.value_or(0), secs);
      for (const int i : a.unmatched_estimated) {
        const OpeningEstimate& e = h.layout.openings[i];
        std::printf("  extra %s on wall %d: offset %.1f width %.1f bottom %.1f top %.1f cm\n",
                    e.type == OpeningEstimate::Type::kDoor ? "door" : "window", e.wall, e.offset_cm, e.width_cm, e.bottom_cm,
                    e.top_cm);
      }
      std::fflush(stdout);
      EXPECT_LE(*a.mean_abs_error_percent, 0.5) << what;
      EXPECT_LE(*a.max_abs_error_percent, 2.0) << what;
      EXPECT_LE(std::abs(a.perimeter_error_percent), 0.1) << what;
      EXPECT_TRUE(a.openings_target_met) << what;
      // Issue 13 §6: a layout that meets the targets does not cry wolf.
      for (const std::string& p : h.layout.problems) ADD_FAILURE() << what << ": flagged unreliable: " << p;
      ASSERT_TRUE(a.ceiling_error_percent) << what;
      EXPECT_LE(std::abs(*a.ceiling_error_percent), 1.0) << what;
      ++rooms;
      openings += a.openings_real;
      worst_mean = std::max(worst_mean, *a.mean_abs_error_percent);
      worst_wall = std::max(worst_wall, *a.max_abs_error_percent);
      worst_perimeter = std::max(worst_perimeter, std::abs(a.perimeter_error_percent));
      worst_edge = std::max(worst_edge, a.opening_max_abs_edge_error_cm.value_or(0));
      worst_ceiling = std::max(worst_ceiling, std::abs(*a.ceiling_error_percent));
      thesis_worst_mean = std::max(thesis_worst_mean, t.mean_abs_error_percent.value_or(99));
      thesis_worst_wall = std::max(thesis_worst_wall, t.max_abs_error_percent.value_or(99));
      thesis_worst_perimeter = std::max(thesis_worst_perimeter, std::abs(t.perimeter_error_percent));
    }
  }
  std::printf("%d rooms, %d openings: joint worst mean %.3f %%, worst wall %.3f %%, perimeter %.3f %%; worst opening edge "
              "%.2f cm, ceiling %.2f %% | thesis worst mean %.3f %%, worst wall %.3f %%, perimeter %.3f %%\n",
              rooms, openings, worst_mean, worst_wall, worst_perimeter, worst_edge, worst_ceiling, thesis_worst_mean,
              thesis_worst_wall, thesis_worst_perimeter);
}

}  // namespace
}  // namespace omnihouse::layout
