// SPDX-License-Identifier: MIT
#include "omnihouse/cli/layout_stage.h"

#include <filesystem>
#include <iostream>

#include <spdlog/fmt/fmt.h>

#include "omnihouse/cli/exit_codes.h"
#include "omnihouse/io/floorplan_svg.h"
#include "omnihouse/io/layout_file.h"
#include "omnihouse/layout/floor_layout.h"
#include "omnihouse/layout/joint_layout.h"
#include "omnihouse/layout/survey_stops.h"

namespace omnihouse::cli {

int BuildFloorLayout(const navigation::SurveySummary& summary, const std::vector<navigation::CycleRecord>& cycles,
                     const io::RigFile& rig, const std::string& optimizer, const std::string& out_dir,
                     const std::string& command) {
  auto fail = [&](const std::string& message) {
    std::cerr << command << ": " << message << "\n";
    return kExitJobFailed;
  };
  auto floor = layout::ThesisFloorLayout(summary.wall_data);
  if (!floor) return fail("the floor layout could not be built from the walls found");
  std::string how = "Alg. 5.1";
  if (optimizer == "joint") {
    const layout::SurveyStops in = layout::StopsFromCycles(cycles, rig.drift, rig.rig.l_bias_cm);
    const auto joint = layout::JointRefine(*floor, in.stops, in.motions);
    if (!joint) return fail("the joint refinement of the floor layout failed");
    floor = joint->layout;
    how = fmt::format("joint refinement of Alg. 5.1's layout, {} floor points", joint->observations);
  }
  const std::string layout_path = (std::filesystem::path(out_dir) / "layout.json").string();
  if (const auto w = io::WriteLayoutFile(layout_path, *floor); !w) return fail(w.error());
  const std::string plan_path = (std::filesystem::path(out_dir) / "floorplan.svg").string();
  if (const auto w = io::WriteFloorplanSvg(plan_path, *floor); !w) return fail(w.error());
  std::cout << "Floor layout (" << how << "), wall lengths in cm:";
  for (const layout::WallEstimate& w : floor->walls) {
    std::cout << fmt::format(" {:.1f}", w.length_cm);
    if (w.sigma_cm) std::cout << fmt::format(" ± {:.1f}", *w.sigma_cm);
    std::cout << (&w == &floor->walls.back() ? "" : ",");
  }
  std::cout << fmt::format("\nPerimeter {:.1f} cm, area {:.2f} m2, written to {} and the plan to {}.\n",
                           floor->perimeter_cm, floor->area_cm2 / 1e4, layout_path, plan_path);
  return kExitOk;
}

}  // namespace omnihouse::cli
