// SPDX-License-Identifier: MIT
// Stage 2 after Stage 1: the floor layout of a simulated survey against the true room.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "omnihouse/layout/floor_layout.h"
#include "omnihouse/testing/shared_rooms.h"
#include "omnihouse/testing/simulated_survey.h"

namespace omnihouse::layout {
namespace {

// The thesis' Alg. 5.1 on our survey's WallData, 3 seeds per room, as the baseline the joint
// refinement must beat (the thesis measured 2.745 % mean, 13.4 % worst, 0.21 % perimeter in its
// lab, Table 6.1). Measured: mean |width error| 0.06-0.19 % (box, l-room), 0.28-0.78 % (thesis-lab);
// worst wall 0.08-0.36 %, and 1.0-4.3 % on thesis-lab (its 61 cm wall, 2.6 cm off); perimeter
// within 0.17 %.
TEST(SurveyLayout, ThesisOptimizerOnTheSharedRooms) {
  for (const sim::Room& room : {testing::SharedBox(), testing::SharedLRoom(), testing::SharedThesisLab()}) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      const testing::SimulatedSurvey s = testing::RunSimulatedSurvey(room, seed);
      ASSERT_EQ(s.summary.walls, room.wall_count());
      const auto layout = ThesisFloorLayout(s.summary.wall_data);
      ASSERT_TRUE(layout);
      double sum = 0, worst = 0, true_perimeter = 0;
      for (int k = 0; k < room.wall_count(); ++k) {
        const double truth = room.WallLength(k), e = 100.0 * (layout->walls[k].length_cm - truth) / truth;
        sum += std::abs(e);
        worst = std::max(worst, std::abs(e));
        true_perimeter += truth;
      }
      const double perimeter_error = 100.0 * (layout->perimeter_cm - true_perimeter) / true_perimeter;
      std::printf("%s seed %u: mean |width error| %.3f %%, worst %.3f %%, perimeter %.3f %%\n", room.name.c_str(), seed,
                  sum / room.wall_count(), worst, perimeter_error);
      EXPECT_LT(sum / room.wall_count(), 1.0) << room.name << " seed " << seed;
      EXPECT_LT(worst, 5.0) << room.name << " seed " << seed;
      EXPECT_LT(std::abs(perimeter_error), 0.25) << room.name << " seed " << seed;
    }
  }
}

}  // namespace
}  // namespace omnihouse::layout
