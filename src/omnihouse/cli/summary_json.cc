// SPDX-License-Identifier: MIT
#include "omnihouse/cli/summary_json.h"

#include <filesystem>

#include "omnihouse/io/layout_file.h"

namespace omnihouse::cli {

io::Json Nullable(const std::optional<double>& x) { return x ? io::Json(*x) : io::Json(nullptr); }

io::Json WidthFiguresJson(const eval::AccuracyReport& a) {
  return {{"mean_abs_error_percent", Nullable(a.mean_abs_error_percent)},
          {"max_abs_error_percent", Nullable(a.max_abs_error_percent)},
          {"perimeter_error_percent", a.perimeter_error_percent}};
}

io::Json HouseFiguresJson(const eval::AccuracyReport& a) {
  io::Json j = WidthFiguresJson(a);
  j["openings_real"] = a.openings_real;
  j["openings_typed_correctly"] = a.openings_typed_correctly;
  j["openings_extra"] = a.unmatched_estimated.size();
  j["worst_edge_cm"] = Nullable(a.opening_max_abs_edge_error_cm);
  j["ceiling_error_percent"] = Nullable(a.ceiling_error_percent);
  return j;
}

io::Json LayoutSummaryJson(const layout::FloorLayout& layout) {
  const int doors = layout::DoorCount(layout);
  return {{"walls", layout.walls.size()},
          {"perimeter_cm", layout.perimeter_cm},
          {"area_m2", layout.area_cm2 / 1e4},
          {"ceiling_cm", Nullable(layout.ceiling_height_cm)},
          {"doors", doors},
          {"windows", static_cast<int>(layout.openings.size()) - doors},
          {"status", layout::ReliabilityStatus(layout.problems)},
          {"problems", layout.problems},
          {"notes", layout.notes}};
}

void AddOutputSummary(const std::string& out_dir, io::Json& summary) {
  const auto layout = io::ReadLayoutFile((std::filesystem::path(out_dir) / "layout.json").string());
  if (!layout) return;
  summary["layout"] = LayoutSummaryJson(*layout);
  summary["files"] = {"layout.json", "floorplan.svg", "house.glb", "house.obj", "house.mtl", "report.html"};
}

}  // namespace omnihouse::cli
