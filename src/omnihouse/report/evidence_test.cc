// SPDX-License-Identifier: MIT
#include "omnihouse/report/evidence.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace omnihouse::report {
namespace {

TEST(Evidence, WithoutOpeningsTheStopWithTheMostFloorPointsWithBothImages) {
  layout::FloorLayout floor;
  std::vector<navigation::CycleRecord> cycles(3);
  cycles[0].points.resize(10);
  cycles[1].points.resize(40);
  cycles[2].points.resize(90);  // the most, but its upper image is missing
  std::vector<layout::StopImages> stops(3);
  for (auto& s : stops) s.lower = cv::Mat::zeros(4, 4, CV_8UC1), s.upper = s.lower.clone();
  stops[2].upper = cv::Mat();
  EXPECT_EQ(BestEvidenceStop(floor, cycles, stops, std::nullopt), 1);
  for (auto& s : stops) s.lower = cv::Mat();
  EXPECT_FALSE(BestEvidenceStop(floor, cycles, stops, std::nullopt));
}

}  // namespace
}  // namespace omnihouse::report
