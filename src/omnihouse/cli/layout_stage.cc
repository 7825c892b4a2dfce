// SPDX-License-Identifier: MIT
#include "omnihouse/cli/layout_stage.h"

#include <filesystem>
#include <iostream>

#include <spdlog/fmt/fmt.h>

#include "omnihouse/cli/exit_codes.h"
#include "omnihouse/io/floorplan_svg.h"
#include "omnihouse/io/house_model.h"
#include "omnihouse/io/layout_file.h"
#include "omnihouse/cli/report_stage.h"
#include "omnihouse/cli/rig_setup.h"
#include "omnihouse/layout/house_layout.h"
#include "omnihouse/layout/floor_layout.h"
#include "omnihouse/layout/joint_layout.h"
#include "omnihouse/layout/survey_stops.h"

namespace omnihouse::cli {

int BuildFloorLayout(const navigation::SurveySummary& summary, const std::vector<navigation::CycleRecord>& cycles,
                     std::vector<robot::ImagePair> images, const io::RigFile& rig, const std::string& optimizer,
                     const std::string& out_dir, const std::string& command, const ReportContext& report) {
  auto fail = [&](const std::string& message) {
    std::cerr << command << ": " << message << "\n";
    return kExitJobFailed;
  };
  auto floor = layout::ThesisFloorLayout(summary.wall_data);
  if (!floor) return fail("the floor layout could not be built from the walls found");
  std::string how = "Alg. 5.1";
  std::vector<geometry::Pose2> poses;  // the stops' poses Stage 3 uses: the records' own for Alg. 5.1
  if (optimizer == "joint") {
    const layout::SurveyStops in = layout::StopsFromCycles(cycles, rig.drift, rig.rig.l_bias_cm);
    const auto joint = layout::JointRefine(*floor, in.stops, in.motions);
    if (!joint) return fail("the joint refinement of the floor layout failed");
    floor = joint->layout;
    poses = joint->poses;
    how = fmt::format("joint refinement of Alg. 5.1's layout, {} floor points", joint->observations);
  }
  // Stage 3.
  std::string house_note;
  const std::optional<layout::RigViews> views = HouseRigViews(rig);
  const std::vector<layout::StopImages> stops =
      layout::SurveyStopImages(cycles, poses, std::move(images), static_cast<int>(floor->walls.size()));
  if (views) {
    const layout::HouseLayoutResult house = layout::DetectHouseLayout(*floor, stops, *views);
    floor = layout::WithHouseLayout(std::move(*floor), house);
    int doors = 0;
    for (const layout::OpeningEstimate& o : floor->openings) doors += o.type == layout::OpeningEstimate::Type::kDoor;
    house_note = fmt::format("Ceiling {}, mopboard {}; {} door{}, {} window{}.\n",
                             floor->ceiling_height_cm ? fmt::format("{:.1f} ± {:.1f} cm", *floor->ceiling_height_cm,
                                                                    floor->ceiling_sigma_cm.value_or(0.0))
                                                      : "not found",
                             floor->mopboard_height_cm ? fmt::format("{:.1f} cm", *floor->mopboard_height_cm) : "not found",
                             doors, doors == 1 ? "" : "s", floor->openings.size() - doors,
                             floor->openings.size() - doors == 1 ? "" : "s");
  } else {
    house_note = "The rig has no upper camera table: no ceiling, doors or windows (calibrate the upper camera).\n";
  }
  const std::string layout_path = (std::filesystem::path(out_dir) / "layout.json").string();
  if (const auto w = io::WriteLayoutFile(layout_path, *floor); !w) return fail(w.error());
  const std::string plan_path = (std::filesystem::path(out_dir) / "floorplan.svg").string();
  if (const auto w = io::WriteFloorplanSvg(plan_path, *floor); !w) return fail(w.error());
  if (const auto w = io::WriteHouseModel(out_dir, *floor); !w) return fail(w.error());
  if (const std::string e = WriteReport(report, *floor, cycles, stops, views, rig.rig.l_bias_cm, out_dir); !e.empty())
    return fail(e);
  std::cout << "Floor layout (" << how << "), wall lengths in cm:";
  for (const layout::WallEstimate& w : floor->walls) {
    std::cout << fmt::format(" {:.1f}", w.length_cm);
    if (w.sigma_cm) std::cout << fmt::format(" ± {:.1f}", *w.sigma_cm);
    std::cout << (&w == &floor->walls.back() ? "" : ",");
  }
  std::cout << fmt::format("\nPerimeter {:.1f} cm, area {:.2f} m2, written to {}, the plan to {}, the 3-D model to house.glb and house.obj, the report to report.html.\n",
                           floor->perimeter_cm, floor->area_cm2 / 1e4, layout_path, plan_path);
  std::cout << house_note;
  return kExitOk;
}

}  // namespace omnihouse::cli
