// SPDX-License-Identifier: MIT
#include "omnihouse/cli/report_stage.h"

#include <filesystem>

#include <spdlog/fmt/fmt.h>

#include "omnihouse/eval/accuracy.h"
#include "omnihouse/geometry/frames.h"
#include "omnihouse/io/json_fields.h"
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

// The outline of an opening as stop `stop` sees it through `camera`: the pieces in view.
std::vector<std::vector<Eigen::Vector2d>> OpeningOutline(const layout::FloorLayout& floor, const layout::OpeningEstimate& o,
                                            const layout::StopImages& stop, const layout::RigViews& views, camera::CameraId camera) {
  const int n = static_cast<int>(floor.corners.size());
  const Eigen::Vector2d a = floor.corners[o.wall], b = floor.corners[(o.wall + 1) % n];
  const Eigen::Vector2d dir = (b - a).normalized();
  std::vector<std::vector<Eigen::Vector2d>> out(1);
  const double s0 = o.offset_cm, s1 = o.offset_cm + o.width_cm;
  const double z0 = std::max(o.bottom_cm, camera == camera::CameraId::kLower ? 0.0 : 50.0), z1 = o.top_cm;
  const int steps = 20;
  for (int side = 0; side < 4; ++side) {
    for (int i = 0; i < steps; ++i) {
      const double t = static_cast<double>(i) / steps;
      double s = 0, z = 0;
      switch (side) {
        case 0: s = s0 + t * (s1 - s0), z = z0; break;
        case 1: s = s1, z = z0 + t * (z1 - z0); break;
        case 2: s = s1 - t * (s1 - s0), z = z1; break;
        default: s = s0, z = z1 - t * (z1 - z0);
      }
      const Eigen::Vector2d xy = a + s * dir;
      const auto px = layout::PixelOf({xy.x(), xy.y(), z}, stop.pose, views, camera);
      if (px) {
        out.back().push_back(*px);
      } else if (!out.back().empty()) {
        out.emplace_back();
      }
    }
  }
  std::erase_if(out, [](const auto& piece) { return piece.size() < 2; });
  return out;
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
  // One image pair: the stop that sees the most of the doors' and windows' outlines, the two
  // cameras' samples added up (else, in a room without any, the one with the most floor points).
  int best = -1;
  double best_score = -1;
  for (size_t i = 0; i < stops.size(); ++i) {
    if (stops[i].lower.empty() || stops[i].upper.empty()) continue;
    double score = static_cast<double>(cycles[i].points.size()) / 1e6;
    if (views) {
      for (const layout::OpeningEstimate& o : floor.openings)
        for (camera::CameraId camera : {camera::CameraId::kLower, camera::CameraId::kUpper})
          for (const auto& piece : OpeningOutline(floor, o, stops[i], *views, camera)) score += static_cast<double>(piece.size());
    }
    if (score > best_score) best_score = score, best = static_cast<int>(i);
  }
  if (best >= 0) {
    report::ReportImage lower{fmt::format("Lower omni-image of cycle {}: the mopboard's edge as detected (red), doors and windows "
                                      "found (yellow)", best),
                          stops[best].lower, {}, {}};
    for (const navigation::FloorPoint& p : cycles[best].points) lower.edge_px.push_back(p.edge.pixel);
    report::ReportImage upper{fmt::format("Upper omni-image of cycle {}: doors and windows found (yellow)", best), stops[best].upper, {}, {}};
    if (views) {
      for (const layout::OpeningEstimate& o : floor.openings) {
        for (auto& piece : OpeningOutline(floor, o, stops[best], *views, camera::CameraId::kLower)) lower.outlines_px.push_back(piece);
        for (auto& piece : OpeningOutline(floor, o, stops[best], *views, camera::CameraId::kUpper)) upper.outlines_px.push_back(piece);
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
