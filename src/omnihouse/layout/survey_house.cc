// SPDX-License-Identifier: MIT
#include "omnihouse/layout/survey_house.h"

#include <utility>

#include "omnihouse/layout/reliability.h"
#include "omnihouse/layout/survey_stops.h"

namespace omnihouse::layout {

Result<SurveyHouse> BuildSurveyHouse(const std::vector<std::vector<Eigen::Vector2d>>& wall_data,
                                     const std::vector<navigation::CycleRecord>& cycles,
                                     std::vector<robot::ImagePair> images, const odometry::Odometer& odometer,
                                     double l_bias_cm, bool refine_jointly, const std::optional<RigViews>& views,
                                     const HouseLayoutOptions& options) {
  SurveyHouse out;
  std::optional<FloorLayout> thesis = ThesisFloorLayout(wall_data);
  if (!thesis) return Result<SurveyHouse>::Error("the floor layout could not be built from the walls found");
  out.thesis = std::move(*thesis);
  out.layout = out.thesis;
  std::vector<geometry::Pose2> poses;  // empty: the records' own poses (Alg. 5.1)
  if (refine_jointly) {
    const SurveyStops in = StopsFromCycles(cycles, odometer, l_bias_cm);
    out.joint = JointRefine(out.thesis, in.stops, in.motions);
    if (!out.joint) return Result<SurveyHouse>::Error("the joint refinement of the floor layout failed");
    out.layout = out.joint->layout;
    poses = out.joint->poses;
  }
  out.stops = SurveyStopImages(cycles, poses, std::move(images), static_cast<int>(out.layout.walls.size()));
  if (views) {
    out.house = DetectHouseLayout(out.layout, out.stops, *views, options);
    out.layout = WithHouseLayout(std::move(out.layout), *out.house);
  }
  out.layout.problems = ReliabilityProblems(out.thesis, out.layout, wall_data);
  return out;
}

}  // namespace omnihouse::layout
