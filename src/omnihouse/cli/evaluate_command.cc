// SPDX-License-Identifier: MIT
#include "omnihouse/cli/evaluate_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <spdlog/fmt/fmt.h>

#include "omnihouse/cli/exit_codes.h"
#include "omnihouse/cli/output_paths.h"
#include "omnihouse/cli/summary_json.h"
#include "omnihouse/eval/accuracy.h"
#include "omnihouse/io/json_fields.h"  // FormatJson and WriteTextFile for the report
#include "omnihouse/io/layout_file.h"
#include "omnihouse/io/room_file.h"

namespace omnihouse::cli {
namespace {

namespace fs = std::filesystem;

// The format tag of the report --out writes (docs/accuracy.md).
constexpr const char* kAccuracyFormat = "omnihouse.accuracy/1";

struct EvaluateArgs {
  std::string room;
  std::string layout;
  std::string out;
  bool json = false;  // the report as JSON on stdout instead of the text
};

int Fail(int code, const std::string& message) {
  std::cerr << "omnihouse evaluate: " << message << "\n";
  return code;
}

const char* TypeName(sim::Opening::Type t) { return t == sim::Opening::Type::kDoor ? "door" : "window"; }
const char* TypeName(layout::OpeningEstimate::Type t) { return t == layout::OpeningEstimate::Type::kDoor ? "door" : "window"; }

// One room opening and what it was matched to; every field but the room's is null when missed.
io::Json OpeningJson(const layout::FloorLayout& layout, const eval::OpeningAccuracy& o) {
  io::Json j = {{"room_opening", o.room_opening}, {"room_wall", o.room_wall}, {"type", TypeName(o.type)}};
  const bool found = o.layout_opening.has_value();
  j["layout_opening"] = found ? io::Json(*o.layout_opening) : io::Json(nullptr);
  j["layout_wall"] = found ? io::Json(o.layout_wall) : io::Json(nullptr);
  j["estimated_type"] = found ? io::Json(TypeName(layout.openings[*o.layout_opening].type)) : io::Json(nullptr);
  j["type_correct"] = found ? io::Json(o.type_correct) : io::Json(nullptr);
  j["overlap"] = found ? io::Json(o.overlap_cm) : io::Json(nullptr);
  j["errors"] = found ? io::Json({{"left", o.left_error_cm}, {"right", o.right_error_cm}, {"bottom", o.bottom_error_cm},
                                  {"top", o.top_error_cm}, {"width", o.width_error_cm},
                                  {"max_abs_edge", o.max_abs_edge_error_cm}})
                      : io::Json(nullptr);
  j["errors_in_sigma"] = found && layout.openings[*o.layout_opening].sigma
                             ? io::Json({{"offset", Nullable(o.offset_error_sigmas)}, {"width", Nullable(o.width_error_sigmas)},
                                         {"bottom", Nullable(o.bottom_error_sigmas)}, {"top", Nullable(o.top_error_sigmas)}})
                             : io::Json(nullptr);
  return j;
}

io::Json OpeningsJson(const layout::FloorLayout& layout, const eval::AccuracyReport& r) {
  io::Json list = io::Json::array();
  for (const eval::OpeningAccuracy& o : r.openings) list.push_back(OpeningJson(layout, o));
  const auto counted = [&r](int x) { return r.openings_compared ? io::Json(x) : io::Json(nullptr); };
  return {{"real", r.openings_real},
          {"estimated", r.openings_estimated},
          {"recall", Nullable(r.opening_recall)},
          {"precision", Nullable(r.opening_precision)},
          {"compared", r.openings_compared},
          {"matched", counted(r.openings_matched)},
          {"typed_correctly", counted(r.openings_typed_correctly)},
          {"max_abs_edge_error", Nullable(r.opening_max_abs_edge_error_cm)},
          {"edge_target", r.opening_edge_target_cm},
          {"target_met", r.openings_target_met},
          {"room_openings", std::move(list)},
          {"unmatched_layout_openings", r.unmatched_estimated}};
}

io::Json ReportJson(const EvaluateArgs& args, const sim::Room& room, const layout::FloorLayout& layout,
                    const eval::AccuracyReport& r) {
  io::Json walls = io::Json::array();
  for (const eval::WallAccuracy& w : r.walls) {
    walls.push_back({{"room_wall", w.room_wall}, {"layout_wall", w.layout_wall}, {"real", w.real_cm},
                     {"estimated", w.estimated_cm}, {"error", w.error_cm}, {"error_percent", w.error_percent}});
  }
  io::Json j = io::Json::object();
  j["format"] = kAccuracyFormat;
  j["units"] = "cm";
  j["room"] = {{"file", args.room}, {"name", room.name}};
  j["layout"] = {{"file", args.layout}, {"optimizer", layout.optimizer}};
  j["walls_matched"] = r.walls_matched;
  j["room_walls"] = r.room_walls;
  j["layout_walls"] = r.layout_walls;
  j["shift"] = r.walls_matched ? io::Json(r.shift) : io::Json(nullptr);
  j["walls"] = std::move(walls);
  j["mean_abs_error_percent"] = Nullable(r.mean_abs_error_percent);
  j["max_abs_error_percent"] = Nullable(r.max_abs_error_percent);
  j["worst_wall"] = r.worst_wall ? io::Json(*r.worst_wall) : io::Json(nullptr);
  j["perimeter"] = {{"real", r.perimeter_real_cm}, {"estimated", r.perimeter_estimated_cm},
                    {"error_percent", r.perimeter_error_percent}};
  j["alignment"] = {{"by", r.aligned_by_corners ? "corners" : "start pose"},
                    {"room_from_gcs", {{"x", r.room_from_gcs.translation.x()}, {"y", r.room_from_gcs.translation.y()},
                                       {"rotation_deg", io::FileDegreesFromRadians(r.room_from_gcs.rotation_rad)}}},
                    {"corner_rms", Nullable(r.corner_rms_cm)}};
  j["area"] = {{"real", r.area_real_cm2}, {"estimated", r.area_estimated_cm2}, {"error_percent", r.area_error_percent}};
  j["iou_2d"] = {{"value", r.iou_2d}, {"row_spacing", r.iou_row_cm}};
  j["iou_3d"] = {{"value", Nullable(r.iou_3d)}};
  j["ceiling_height"] = {{"real", r.ceiling_real_cm}, {"estimated", Nullable(r.ceiling_estimated_cm)},
                         {"error", Nullable(r.ceiling_error_cm)}, {"error_percent", Nullable(r.ceiling_error_percent)},
                         {"sigma", Nullable(r.ceiling_sigma_cm)}, {"error_sigmas", Nullable(r.ceiling_error_sigmas)}};
  j["mopboard_height"] = {{"real", r.mopboard_real_cm}, {"estimated", Nullable(r.mopboard_estimated_cm)},
                          {"error", Nullable(r.mopboard_error_cm)}, {"error_percent", Nullable(r.mopboard_error_percent)}};
  j["openings"] = OpeningsJson(layout, r);
  return j;
}

void PrintOpenings(const layout::FloorLayout& layout, const eval::AccuracyReport& r) {
  if (!r.openings_compared) {
    std::cout << fmt::format("  openings:     {} real, {} in the layout; not compared (walls not matched)\n", r.openings_real,
                             r.openings_estimated);
    return;
  }
  if (r.openings_real == 0 && r.openings_estimated == 0) {
    std::cout << "  openings:     none in the room, none in the layout: nothing to find\n";
    return;
  }
  const std::string worst = r.opening_max_abs_edge_error_cm
                                ? fmt::format("worst edge {:.2f} cm", *r.opening_max_abs_edge_error_cm)
                                : std::string("no edges compared");
  std::cout << fmt::format("  openings:     {} real, {} in the layout, {} matched, {} typed right: recall {:.3f}, "
                           "precision {:.3f}, {} (target {} cm): {}\n",
                           r.openings_real, r.openings_estimated, r.openings_matched, r.openings_typed_correctly,
                           *r.opening_recall, *r.opening_precision, worst, r.opening_edge_target_cm,
                           r.openings_target_met ? "target met" : "target not met");
  if (!r.openings.empty()) {
    std::cout << "  opening  wall  type    found as       left cm  right cm  bottom cm  top cm  width cm\n";
  }
  for (const eval::OpeningAccuracy& o : r.openings) {
    if (!o.layout_opening) {
      std::cout << fmt::format("  {:7d}  {:4d}  {:6}  missed\n", o.room_opening, o.room_wall, TypeName(o.type));
      continue;
    }
    const std::string as = fmt::format("{} {}{}", *o.layout_opening, TypeName(layout.openings[*o.layout_opening].type),
                                       o.type_correct ? "" : "!");
    std::cout << fmt::format("  {:7d}  {:4d}  {:6}  {:12}  {:+8.2f}  {:+8.2f}  {:+9.2f}  {:+6.2f}  {:+8.2f}\n", o.room_opening,
                             o.room_wall, TypeName(o.type), as, o.left_error_cm, o.right_error_cm, o.bottom_error_cm,
                             o.top_error_cm, o.width_error_cm);
  }
  if (!r.unmatched_estimated.empty()) {
    std::string list;
    for (int j : r.unmatched_estimated) list += (list.empty() ? "" : ", ") + std::to_string(j);
    std::cout << fmt::format("  extra in the layout: opening{} {}\n", r.unmatched_estimated.size() > 1 ? "s" : "", list);
  }
}

void PrintReport(const sim::Room& room, const layout::FloorLayout& layout, const eval::AccuracyReport& r) {
  const std::string optimizer = layout.optimizer.empty() ? "" : " (" + layout.optimizer + ")";
  if (r.walls_matched) {
    std::cout << fmt::format("Layout{} against room \"{}\": {} walls matched", optimizer, room.name, r.room_walls)
              << (r.shift != 0 ? fmt::format(" (layout wall k+{} is room wall k)", r.shift) : "") << "\n";
    std::cout << "  wall  real cm  estimated cm  error cm  error %\n";
    for (const eval::WallAccuracy& w : r.walls) {
      std::cout << fmt::format("  {:4d}  {:7.1f}  {:12.1f}  {:+8.2f}  {:+7.2f}\n", w.room_wall, w.real_cm, w.estimated_cm,
                               w.error_cm, w.error_percent);
    }
    std::cout << fmt::format("  mean |error|: {:.3f} %, worst {:.3f} % (wall {})\n", *r.mean_abs_error_percent,
                             *r.max_abs_error_percent, *r.worst_wall);
  } else {
    std::cout << fmt::format("Layout{} against room \"{}\": walls not matched (the room has {}, the layout {}); "
                             "placed by the start pose\n",
                             optimizer, room.name, r.room_walls, r.layout_walls);
  }
  std::cout << fmt::format("  perimeter:    {:.1f} cm real, {:.1f} cm estimated, {:+.3f} %\n", r.perimeter_real_cm,
                           r.perimeter_estimated_cm, r.perimeter_error_percent)
            << fmt::format("  area:         {:.3f} m^2 real, {:.3f} m^2 estimated, {:+.3f} %\n", r.area_real_cm2 / 1e4,
                           r.area_estimated_cm2 / 1e4, r.area_error_percent);
  if (r.corner_rms_cm) std::cout << fmt::format("  corner RMS:   {:.2f} cm after rigid alignment\n", *r.corner_rms_cm);
  std::cout << fmt::format("  2-D IoU:      {:.4f} (rows {} cm apart)\n", r.iou_2d, r.iou_row_cm);
  if (r.iou_3d) {
    std::cout << fmt::format("  3-D IoU:      {:.4f} (floors up to their ceilings)\n", *r.iou_3d);
  } else {
    std::cout << "  3-D IoU:      unknown (no ceiling height in the layout)\n";
  }
  if (r.ceiling_estimated_cm) {
    const std::string sigma = r.ceiling_sigma_cm ? fmt::format(" +- {:.2f}", *r.ceiling_sigma_cm) : "";
    std::cout << fmt::format("  ceiling:      {:.1f} cm real, {:.1f}{} cm estimated, {:+.2f} %{}\n", r.ceiling_real_cm,
                             *r.ceiling_estimated_cm, sigma, *r.ceiling_error_percent,
                             r.ceiling_error_sigmas ? fmt::format(" ({:+.2f} sigma)", *r.ceiling_error_sigmas) : "");
  } else {
    std::cout << fmt::format("  ceiling:      {:.1f} cm real, unknown in the layout\n", r.ceiling_real_cm);
  }
  if (r.mopboard_estimated_cm) {
    std::cout << fmt::format("  mopboard:     {:.1f} cm real, {:.1f} cm estimated, {:+.2f} cm\n", r.mopboard_real_cm,
                             *r.mopboard_estimated_cm, *r.mopboard_error_cm);
  }
  PrintOpenings(layout, r);
}

int Run(const EvaluateArgs& args) {
  if (!args.out.empty()) {
    if (const auto problem = OutputFileProblem(args.out)) return Fail(kExitBadInput, *problem);
  }
  const Result<sim::Room> room = io::ReadRoomFile(args.room);
  if (!room) return Fail(kExitBadInput, room.error());
  const Result<layout::FloorLayout> layout = io::ReadLayoutFile(args.layout);
  if (!layout) return Fail(kExitBadInput, layout.error());
  const eval::AccuracyReport report = eval::Evaluate(*room, *layout);
  const io::Json json = ReportJson(args, *room, *layout, report);
  if (args.json) {
    std::cout << json.dump(2) << "\n";
  } else {
    PrintReport(*room, *layout, report);
  }
  if (!args.out.empty()) {
    if (const std::string e = io::WriteTextFile(args.out, io::FormatJson(json)); !e.empty()) return Fail(kExitJobFailed, e);
    if (!args.json) std::cout << "Report written to " << fs::absolute(args.out).lexically_normal().string() << "\n";
  }
  return kExitOk;
}

}  // namespace

void AddEvaluateCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* cmd = app.add_subcommand("evaluate", "Measure a layout's accuracy against the room's ground truth");
  // --room and --layout are checked in the callback rather than with ->required(), so that an
  // unknown argument is named first.
  cmd->add_option("--room", args->room, "Room file (omnihouse.room/1), the ground truth");
  cmd->add_option("--layout", args->layout, "Layout file (omnihouse.layout/1), e.g. a survey's layout.json");
  cmd->add_option("--out", args->out, "Also write the report as JSON (omnihouse.accuracy/1) to this file");
  cmd->add_flag("--json", args->json, "Print the report as JSON (omnihouse.accuracy/1) on stdout instead of the text");
  cmd->footer(
      "Walls are matched cyclically (the best of every shift of the layout's corners after rigid\n"
      "alignment), doors and windows on the matched walls by their overlap along the wall; see\n"
      "docs/accuracy.md for what each figure means.\n"
      "Example:\n"
      "  omnihouse evaluate --room ../shared/rooms/thesis-lab.json --layout out/layout.json --out out/accuracy.json");
  cmd->callback([args, &exit_code] {
    if (args->room.empty()) throw CLI::RequiredError("--room");
    if (args->layout.empty()) throw CLI::RequiredError("--layout");
    exit_code = Run(*args);
  });
}

}  // namespace omnihouse::cli
