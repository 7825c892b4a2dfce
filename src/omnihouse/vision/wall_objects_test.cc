// SPDX-License-Identifier: MIT
#include "omnihouse/vision/wall_objects.h"

#include <vector>

#include <gtest/gtest.h>

namespace omnihouse::vision {
namespace {

std::vector<std::uint8_t> Line(const char* pattern) {
  std::vector<std::uint8_t> v;
  for (const char* p = pattern; *p; ++p) v.push_back(*p == '#' ? 1 : 0);
  return v;
}

TEST(TwoWayScan, FindsTheObjectBetweenTheFirstRunsFromEachEnd) {
  const TwoWayScanOptions o{3, 0.8};
  //                                        0         1         2
  //                                        0123456789012345678901234
  const auto span = TwoWayScan(Line("..#...#####.######.#....."), o);
  ASSERT_TRUE(span);
  EXPECT_EQ(span->first, 6);   // the lone black at 2 starts no run of 3
  EXPECT_EQ(span->last, 17);   // nor the one at 19 from the outer end
  EXPECT_NEAR(span->black_ratio, 11.0 / 12.0, 1e-12);
}

TEST(TwoWayScan, TheBlackRatioRuleRejectsTwoObjectsFarApart) {
  const TwoWayScanOptions o{3, 0.8};
  EXPECT_FALSE(TwoWayScan(Line("###..........###"), o));
  const auto loose = TwoWayScan(Line("###..........###"), TwoWayScanOptions{3, 0.3});
  ASSERT_TRUE(loose);
  EXPECT_EQ(loose->first, 0);
  EXPECT_EQ(loose->last, 15);
}

TEST(TwoWayScan, NothingWithoutARunLongEnough) {
  const TwoWayScanOptions o{10, 0.8};
  EXPECT_FALSE(TwoWayScan(Line("..#########.."), o));
  EXPECT_TRUE(TwoWayScan(Line("..##########.."), o));
  EXPECT_FALSE(TwoWayScan({}, o));
  EXPECT_EQ(o.Check(), "");
  EXPECT_NE((TwoWayScanOptions{0, 0.8}.Check()), "");
  EXPECT_NE((TwoWayScanOptions{3, 0.0}.Check()), "");
}

TEST(ThresholdCrossing, InterpolatesBetweenTwoSamples) {
  EXPECT_DOUBLE_EQ(ThresholdCrossing(200, 100, 150), 0.5);
  EXPECT_DOUBLE_EQ(ThresholdCrossing(200, 100, 175), 0.25);
  EXPECT_DOUBLE_EQ(ThresholdCrossing(100, 200, 175), 0.75);
  EXPECT_DOUBLE_EQ(ThresholdCrossing(200, 100, 250), 0.0);  // clamped
  EXPECT_DOUBLE_EQ(ThresholdCrossing(120, 120, 100), 0.5);
}

}  // namespace
}  // namespace omnihouse::vision
