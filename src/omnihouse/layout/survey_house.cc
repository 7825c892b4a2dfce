// SPDX-License-Identifier: MIT
#include "omnihouse/layout/survey_house.h"

#include <string>
#include <utility>

#include <spdlog/fmt/fmt.h>

#include "omnihouse/layout/reliability.h"
#include "omnihouse/layout/survey_stops.h"
#include "omnihouse/navigation/boundary_parallax.h"

namespace omnihouse::layout {

std::vector<std::string> DisagreementNotes(const std::vector<OdometryDisagreement>& disagreements,
                                           const std::vector<navigation::CycleRecord>& cycles) {
  std::vector<std::string> notes;
  for (const OdometryDisagreement& g : disagreements) {
    const auto cycle = [&](int stop) {
      return stop >= 0 && stop < static_cast<int>(cycles.size()) ? cycles[static_cast<size_t>(stop)].cycle : stop;
    };
    notes.push_back(fmt::format("cycle {} to {}: the walls put the robot {:.1f} cm and {:+.1f} deg away from its odometry "
                                "({:.0f} sigma: a slip or a bump); the layout follows the walls",
                                cycle(g.from_stop), cycle(g.from_stop + 1), g.position_cm, g.heading_deg, g.sigmas));
  }
  return notes;
}

Result<SurveyHouse> BuildSurveyHouse(const std::vector<std::vector<Eigen::Vector2d>>& survey_wall_data,
                                     const std::vector<navigation::CycleRecord>& survey_cycles,
                                     std::vector<robot::ImagePair> images, const odometry::Odometer& odometer,
                                     double l_bias_cm, bool refine_jointly, const std::optional<RigViews>& views,
                                     const MopboardDepth& mopboard_depth, const HouseLayoutOptions& options) {
  SurveyHouse out;
  // Turns round nothing undone: the walls, and each cycle's wall, after the merges.
  const MergedWalls merged = MergeWallsTurnedRoundNothing(survey_wall_data);
  const std::vector<std::vector<Eigen::Vector2d>>& wall_data = merged.walls;
  std::vector<navigation::CycleRecord> cycles = survey_cycles;
  // The cycles before the survey measured the boundary's height were located on the floor; the
  // last scale it established, if it did.
  const std::optional<double> boundary_scale = navigation::ToEstablishedRangeScale(cycles, l_bias_cm);
  if (!merged.index.empty())
    for (navigation::CycleRecord& c : cycles)
      c.wall_index = merged.index[static_cast<size_t>(c.wall_index) % merged.index.size()];
  std::optional<FloorLayout> thesis = ThesisFloorLayout(wall_data);
  if (!thesis) return Result<SurveyHouse>::Error("the floor layout could not be built from the walls found");
  out.thesis = std::move(*thesis);
  out.layout = out.thesis;
  std::vector<geometry::Pose2> poses;  // empty: the records' own poses (Alg. 5.1)
  if (refine_jointly) {
    const SurveyStops in = StopsFromCycles(cycles, odometer, l_bias_cm);
    JointOptions joint;
    joint.odometry = odometer.noise;
    out.joint = JointRefine(out.thesis, in.stops, in.motions, joint);
    if (!out.joint) return Result<SurveyHouse>::Error("the joint refinement of the floor layout failed");
    out.layout = out.joint->layout;
    poses = out.joint->poses;
  }
  out.stops = SurveyStopImages(cycles, poses, std::move(images), static_cast<int>(out.layout.walls.size()));
  if (views) {
    HouseLayoutOptions house_options = options;
    house_options.plaster_behind_face_cm = std::max(mopboard_depth.cm, 0.0);
    // The floor boundary at the mopboard's top, h = H (1 - scale).
    if (boundary_scale) house_options.mopboard_from_parallax_cm = views->rig.lower_focal_height_cm * (1.0 - *boundary_scale);
    out.house = DetectHouseLayout(out.layout, out.stops, *views, house_options);
    out.layout = WithHouseLayout(std::move(out.layout), *out.house);
  }
  out.layout.problems = ReliabilityProblems(out.thesis, out.layout, wall_data);
  for (std::string& p : SightProblems(out.thesis, cycles)) out.layout.problems.push_back(std::move(p));
  for (std::string& p : UnexplainedProblems(out.layout, cycles, poses, l_bias_cm)) out.layout.problems.push_back(std::move(p));
  for (std::string& p : BeyondProblems(out.layout, cycles, poses, l_bias_cm)) out.layout.problems.push_back(std::move(p));
  if (out.house)
    for (std::string& p : HouseProblems(*out.house)) out.layout.problems.push_back(std::move(p));
  out.layout.notes = merged.notes;
  if (boundary_scale) {
    int measured = 0;
    for (const navigation::CycleRecord& c : cycles) measured += c.parallax_ratio.has_value();
    out.layout.notes.push_back(fmt::format(
        "the floor boundary the survey followed was the mopboard's top, not its foot (the walls driven at came nearer "
        "{:.2f} times as fast as the robot moved, {} measurements): its ranges scaled by {:.3f}, but for the walls "
        "measured on the floor",
        1.0 / *boundary_scale, measured, *boundary_scale));
  }
  if (out.joint)
    for (std::string& n : DisagreementNotes(out.joint->disagreements, cycles)) out.layout.notes.push_back(std::move(n));
  // Last: the self-checks above compare the walls with their points, which lie at the face.
  if (mopboard_depth.cm > 0.0) {
    out.layout = AtPlaster(out.layout, mopboard_depth.cm, mopboard_depth.sigma_cm);
    out.layout.notes.push_back(fmt::format("the walls are given plaster to plaster: found at the mopboard's face, moved "
                                           "{:.1f} ± {:.1f} cm behind it as configured (--mopboard-depth)",
                                           mopboard_depth.cm, mopboard_depth.sigma_cm));
  }
  return out;
}

}  // namespace omnihouse::layout
