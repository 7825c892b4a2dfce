// SPDX-License-Identifier: MIT
#include "omnihouse/cli/summary_json.h"

#include <filesystem>

#include "omnihouse/io/layout_file.h"

namespace omnihouse::cli {

io::Json LayoutSummaryJson(const layout::FloorLayout& layout) {
  int doors = 0;
  for (const layout::OpeningEstimate& e : layout.openings) doors += e.type == layout::OpeningEstimate::Type::kDoor;
  return {{"walls", layout.walls.size()},
          {"perimeter_cm", layout.perimeter_cm},
          {"area_m2", layout.area_cm2 / 1e4},
          {"ceiling_cm", layout.ceiling_height_cm ? io::Json(*layout.ceiling_height_cm) : io::Json(nullptr)},
          {"doors", doors},
          {"windows", static_cast<int>(layout.openings.size()) - doors}};
}

void AddOutputSummary(const std::string& out_dir, io::Json& summary) {
  const auto layout = io::ReadLayoutFile((std::filesystem::path(out_dir) / "layout.json").string());
  if (!layout) return;
  summary["layout"] = LayoutSummaryJson(*layout);
  summary["files"] = {"layout.json", "floorplan.svg", "house.glb", "house.obj", "house.mtl", "report.html"};
}

}  // namespace omnihouse::cli
