// SPDX-License-Identifier: MIT
#include "omnihouse/cli/report_stage.h"

#include <filesystem>

#include <spdlog/fmt/fmt.h>

#include "omnihouse/eval/accuracy.h"
#include "omnihouse/geometry/frames.h"
#include "omnihouse/io/json_fields.h"
#include "omnihouse/report/evidence.h"
#include "omnihouse/report/floorplan_svg.h"
#include "omnihouse/report/report_html.h"
#include "omnihouse/viewer/viewer_bundle.h"

namespace omnihouse::cli {
namespace {

report::ReportTable AccuracyTable(const sim::Room& room, const eval::AccuracyReport& a) {
  report::ReportTable t{fmt::format("Against the room \"{}\" it surveyed (simulation)", room.name), {"", "real", "estimated", "error"}, {}};
  for (const eval::WallAccuracy& w : a.walls)
    t.rows.push_back({fmt::format("wall {}", w.room_wall + 1), fmt::format("{:.1f} cm", w.real_cm), fmt::format("{:.1f} cm", w.estimated_cm),
                      fmt::format("{:+.2f} cm ({:+.2f} %)", w.error_cm, w.error_percent)});
  if (a.mean_abs_error_percent)
    t.rows.push_back({"mean |wall error|", "", "", fmt::format("{:.3f} % (worst {:.3f} %)", *a.mean_abs_error_percent,
                                                               a.max_abs_error_percent.value_or(0.0))});
  t.rows.push_back({"perimeter", fmt::format("{:.1f} cm", a.perimeter_real_cm), fmt::format("{:.1f} cm", a.perimeter_estimated_cm),
                    fmt::format("{:+.3f} %", a.perimeter_error_percent)});
  t.rows.push_back({"floor area", fmt::format("{:.2f} m²", a.area_real_cm2 / 1e4), fmt::format("{:.2f} m²", a.area_estimated_cm2 / 1e4),
                    fmt::format("{:+.3f} %", a.area_error_percent)});
  t.rows.push_back({"2-D / 3-D IoU", "", "", fmt::format("{:.4f} / {}", a.iou_2d, a.iou_3d ? fmt::format("{:.4f}", *a.iou_3d) : "—")});
  if (a.ceiling_estimated_cm)
    t.rows.push_back({"ceiling", fmt::format("{:.1f} cm", a.ceiling_real_cm), fmt::format("{:.1f} cm", *a.ceiling_estimated_cm),
                      fmt::format("{:+.2f} %", a.ceiling_error_percent.value_or(0.0))});
  for (const eval::OpeningAccuracy& o : a.openings) {
    const std::string what = fmt::format("{} on wall {}", o.type == sim::Opening::Type::kDoor ? "door" : "window", o.room_wall + 1);
    t.rows.push_back({what, "", o.layout_opening ? (o.type_correct ? "found" : "found, wrong type") : "missed",
                      o.layout_opening ? fmt::format("worst edge {:.2f} cm", o.max_abs_edge_error_cm) : ""});
  }
  if (!a.unmatched_estimated.empty())
    t.rows.push_back({"openings found that are not there", "", std::to_string(a.unmatched_estimated.size()), ""});
  return t;
}

}  // namespace

std::string WriteReport(const ReportContext& context, const layout::FloorLayout& floor,
                        const std::vector<navigation::CycleRecord>& cycles, const std::vector<layout::StopImages>& stops,
                        const std::optional<layout::RigViews>& views, double l_bias_cm, const std::string& out_dir) {
  namespace fs = std::filesystem;
  report::ReportInput in;
  in.title = context.title;
  in.subtitle = context.subtitle;
  in.layout = floor;
  for (const auto& [field, name] : {std::pair{&in.layout_json, "layout.json"}, std::pair{&in.house_glb, "house.glb"}}) {
    const Result<std::string> text = io::ReadTextFile((fs::path(out_dir) / name).string());
    if (!text) return text.error();
    *field = *text;
  }
  in.viewer_script = viewer::ViewerScript();
  // Every stop's floor points, placed with the pose Stage 3 used.
  for (size_t i = 0; i < cycles.size() && i < stops.size(); ++i) {
    in.stops.push_back(stops[i].pose);
    for (const navigation::FloorPoint& p : cycles[i].points)
      in.points.push_back(geometry::GcsFromCcsLocal(p.p_in_local, stops[i].pose, l_bias_cm));
  }
  // One image pair: the stop that shows the most of the doors and windows.
  if (const std::optional<int> found = report::BestEvidenceStop(floor, cycles, stops, views)) {
    const int best = *found;
    report::ReportImage lower{fmt::format("Lower omni-image of cycle {}: the mopboard's edge as detected (red), doors and windows "
                                      "found (yellow)", best),
                          stops[best].lower, {}, {}};
    for (const navigation::FloorPoint& p : cycles[best].points) lower.edge_px.push_back(p.edge.pixel);
    report::ReportImage upper{fmt::format("Upper omni-image of cycle {}: doors and windows found (yellow)", best), stops[best].upper, {}, {}};
    if (views) {
      for (const layout::OpeningEstimate& o : floor.openings) {
        for (auto& piece : report::OpeningOutline(floor, o, stops[best], *views, camera::CameraId::kLower)) lower.outlines_px.push_back(piece);
        for (auto& piece : report::OpeningOutline(floor, o, stops[best], *views, camera::CameraId::kUpper)) upper.outlines_px.push_back(piece);
      }
    }
    in.images = {lower, upper};
  }
  // The plan, with the room's true outline over it when it is known.
  report::FloorplanOptions plan;
  if (context.truth) {
    const eval::AccuracyReport accuracy = eval::Evaluate(*context.truth, floor);
    in.accuracy = AccuracyTable(*context.truth, accuracy);
    const geometry::Pose2 gcs_from_room = accuracy.room_from_gcs.Inverse();
    for (const Eigen::Vector2d& c : context.truth->corners) plan.truth_outline.push_back(gcs_from_room(c));
  }
  in.floorplan_svg = report::FloorplanSvg(floor, plan);
  for (const auto& [name, what] : {std::pair{"layout.json", "walls, doors, windows, ceiling and mopboard with their σ (docs/formats.md)"},
                                   std::pair{"floorplan.svg", "the plan to scale, for printing or a drawing program"},
                                   std::pair{"house.glb", "the 3-D model (glTF 2.0, metres, +Y up)"},
                                   std::pair{"house.obj", "the same model for CAD tools (with house.mtl)"},
                                   std::pair{"session/", "what the robot saw and did at every stop: enough to rebuild everything"}})
    if (fs::exists(fs::path(out_dir) / name)) in.files.emplace_back(name, what);
  const auto written = report::WriteReportHtml((fs::path(out_dir) / "report.html").string(), in);
  return written ? "" : written.error();
}

}  // namespace omnihouse::cli
