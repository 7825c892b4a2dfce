// SPDX-License-Identifier: MIT
// Stage 2 after Stage 1: the floor layout of a simulated survey against the true room.

#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "omnihouse/layout/floor_layout.h"
#include "omnihouse/layout/survey_stops.h"
#include "omnihouse/testing/shared_rooms.h"
#include "omnihouse/testing/simulated_survey.h"

namespace omnihouse::layout {
namespace {

struct Widths {
  double mean = 0, worst = 0, perimeter = 0;  // |error| in %
};
Widths Errors(const sim::Room& room, const FloorLayout& layout) {
  Widths w;
  double true_perimeter = 0;
  for (int k = 0; k < room.wall_count(); ++k) {
    const double truth = room.WallLength(k), e = 100.0 * std::abs(layout.walls[k].length_cm - truth) / truth;
    w.mean += e / room.wall_count();
    w.worst = std::max(w.worst, e);
    true_perimeter += truth;
  }
  w.perimeter = 100.0 * std::abs(layout.perimeter_cm - true_perimeter) / true_perimeter;
  return w;
}

// Both optimizers on the same simulated surveys (default noise, drift and slip), 3 seeds per room.
// - The thesis' Alg. 5.1 on WallData, the baseline (the thesis measured 2.745 % mean, 13.4 % worst,
//   0.21 % perimeter in its lab, Table 6.1). Measured: mean |width error| 0.06-0.19 % (box, l-room),
//   0.28-0.78 % (thesis-lab); worst wall up to 0.36 %, and 1.0-4.3 % on thesis-lab (its 61 cm wall,
//   2.6 cm off); perimeter within 0.17 %.
// - The joint refinement, against issue 5's targets (mean <= 0.5 %, worst <= 2 %, perimeter
//   <= 0.1 %). Measured: mean 0.03-0.17 %, worst 0.04-0.51 %, perimeter 0.004-0.081 %; each wall's
//   error within 1.64 of its sigma (0.08-2.38 cm).
TEST(SurveyLayout, ThesisAndJointOptimizersOnTheSharedRooms) {
  double max_z = 0.0;  // the largest |error| / sigma of any wall
  for (const sim::Room& room : {testing::SharedBox(), testing::SharedLRoom(), testing::SharedThesisLab()}) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      std::vector<navigation::CycleRecord> cycles;
      const testing::SimulatedSurvey s = testing::RunIdealUnitSurvey(
          room, seed, navigation::SurveyOptions{},
          [&](const navigation::CycleRecord& r, const geometry::Pose2&, const sim::SimulatedVehicle&) { cycles.push_back(r); });
      ASSERT_EQ(s.summary.walls, room.wall_count());
      const auto thesis = ThesisFloorLayout(s.summary.wall_data);
      ASSERT_TRUE(thesis);
      const SurveyStops in = StopsFromCycles(cycles, odometry::Odometer{}, camera::RigOptions{}.l_bias_cm);
      const auto joint = JointRefine(*thesis, in.stops, in.motions);
      ASSERT_TRUE(joint);
      const Widths t = Errors(room, *thesis), j = Errors(room, joint->layout);
      std::printf("%s seed %u: thesis mean %.3f %% worst %.3f %% perimeter %.3f %% | joint mean %.3f %% worst %.3f %% "
                  "perimeter %.3f %% (%d points)\n",
                  room.name.c_str(), seed, t.mean, t.worst, t.perimeter, j.mean, j.worst, j.perimeter, joint->observations);
      const std::string what = room.name + " seed " + std::to_string(seed);
      EXPECT_LT(t.mean, 1.0) << what;
      EXPECT_LT(t.worst, 5.0) << what;
      EXPECT_LT(t.perimeter, 0.25) << what;
      EXPECT_TRUE(joint->converged) << what;
      EXPECT_LE(j.mean, 0.5) << what;
      EXPECT_LE(j.worst, 2.0) << what;
      EXPECT_LE(j.perimeter, 0.1) << what;
      for (const WallEstimate& w : joint->layout.walls) std::printf(" %.2f", w.sigma_cm.value_or(-1));
      std::printf(" cm (sigma)\n");
      // Each wall's 1-sigma length uncertainty covers its error: within 3 sigma.
      for (int k = 0; k < room.wall_count(); ++k) {
        const WallEstimate& w = joint->layout.walls[k];
        ASSERT_TRUE(w.sigma_cm) << what;
        const double error = std::abs(w.length_cm - room.WallLength(k));
        max_z = std::max(max_z, error / *w.sigma_cm);
        EXPECT_GT(*w.sigma_cm, 0.0) << what << " wall " << k;
        EXPECT_LE(error, 3.0 * *w.sigma_cm) << what << " wall " << k;
      }
    }
  }
  std::printf("largest |error| / sigma over the walls: %.2f\n", max_z);
}

}  // namespace
}  // namespace omnihouse::layout
