// SPDX-License-Identifier: MIT
#include "omnihouse/cli/layout_stage.h"

#include <filesystem>
#include <iostream>

#include <spdlog/fmt/fmt.h>

#include "omnihouse/cli/exit_codes.h"
#include "omnihouse/cli/report_stage.h"
#include "omnihouse/cli/rig_setup.h"
#include "omnihouse/io/layout_file.h"
#include "omnihouse/layout/survey_house.h"
#include "omnihouse/report/floorplan_svg.h"
#include "omnihouse/report/house_model.h"

namespace omnihouse::cli {

int BuildFloorLayout(const navigation::SurveySummary& summary, const std::vector<navigation::CycleRecord>& cycles,
                     std::vector<robot::ImagePair> images, const io::RigFile& rig, const std::string& optimizer,
                     const layout::MopboardDepth& mopboard_depth, const std::string& out_dir,
                     const std::string& command, const ReportContext& report) {
  auto fail = [&](const std::string& message) {
    std::cerr << command << ": " << message << "\n";
    return kExitJobFailed;
  };
  const std::optional<layout::RigViews> views = HouseRigViews(rig);
  Result<layout::SurveyHouse> built = layout::BuildSurveyHouse(summary.wall_data, cycles, std::move(images), rig.odometer,
                                                               rig.rig.l_bias_cm, optimizer == "joint", views, mopboard_depth);
  if (!built) return fail(built.error());
  const layout::FloorLayout& floor = built->layout;
  const std::vector<layout::StopImages>& stops = built->stops;
  const std::string how = built->joint ? fmt::format("joint refinement of Alg. 5.1's layout, {} floor points",
                                                     built->joint->observations)
                                       : "Alg. 5.1";
  std::string house_note;
  if (views) {
    const int doors = layout::DoorCount(floor);
    house_note = fmt::format("Ceiling {}, mopboard {}; {} door{}, {} window{}.\n",
                             floor.ceiling_height_cm ? fmt::format("{:.1f} ± {:.1f} cm", *floor.ceiling_height_cm,
                                                                    floor.ceiling_sigma_cm.value_or(0.0))
                                                      : "not found",
                             floor.mopboard_height_cm ? fmt::format("{:.1f} cm", *floor.mopboard_height_cm) : "not found",
                             doors, doors == 1 ? "" : "s", floor.openings.size() - doors,
                             floor.openings.size() - doors == 1 ? "" : "s");
  } else {
    house_note = "The rig has no upper camera table: no ceiling, doors or windows (calibrate the upper camera).\n";
  }
  const std::string layout_path = (std::filesystem::path(out_dir) / "layout.json").string();
  if (const auto w = io::WriteLayoutFile(layout_path, floor); !w) return fail(w.error());
  const std::string plan_path = (std::filesystem::path(out_dir) / "floorplan.svg").string();
  if (const auto w = report::WriteFloorplanSvg(plan_path, floor); !w) return fail(w.error());
  if (const auto w = report::WriteHouseModel(out_dir, floor); !w) return fail(w.error());
  if (const std::string e = WriteReport(report, floor, cycles, stops, views, rig.rig.l_bias_cm, out_dir); !e.empty())
    return fail(e);
  std::cout << "Floor layout (" << how << "), wall lengths in cm:";
  for (const layout::WallEstimate& w : floor.walls) {
    std::cout << fmt::format(" {:.1f}", w.length_cm);
    if (w.sigma_cm) std::cout << fmt::format(" ± {:.1f}", *w.sigma_cm);
    std::cout << (&w == &floor.walls.back() ? "" : ",");
  }
  std::cout << fmt::format("\nPerimeter {:.1f} cm, area {:.2f} m2, written to {}, the plan to {}, the 3-D model to house.glb and house.obj, the report to report.html.\n",
                           floor.perimeter_cm, floor.area_cm2 / 1e4, layout_path, plan_path);
  std::cout << house_note;
  for (const std::string& note : floor.notes) std::cout << "Note: " << note << ".\n";
  if (!floor.problems.empty()) {
    std::cerr << command << ": the layout is written but UNRELIABLE: it failed " << floor.problems.size()
              << (floor.problems.size() == 1 ? " self-check" : " self-checks") << " (layout.json \"problems\"):\n";
    for (const std::string& p : floor.problems) std::cerr << "  - " << p << "\n";
    return kExitUnreliable;
  }
  return kExitOk;
}

}  // namespace omnihouse::cli
