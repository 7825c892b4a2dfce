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
};

int Fail(int code, const std::string& message) {
  std::cerr << "omnihouse evaluate: " << message << "\n";
  return code;
}

io::Json Nullable(const std::optional<double>& x) { return x ? io::Json(*x) : io::Json(nullptr); }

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
  j["ceiling_height"] = {{"real", r.ceiling_real_cm}, {"estimated", Nullable(r.ceiling_estimated_cm)},
                         {"error", Nullable(r.ceiling_error_cm)}, {"error_percent", Nullable(r.ceiling_error_percent)}};
  j["openings"] = {{"real", r.openings_real}, {"estimated", r.openings_estimated},
                   {"recall", Nullable(r.opening_recall)}, {"precision", Nullable(r.opening_precision)}};
  return j;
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
  if (r.ceiling_estimated_cm) {
    std::cout << fmt::format("  ceiling:      {:.1f} cm real, {:.1f} cm estimated, {:+.2f} %\n", r.ceiling_real_cm,
                             *r.ceiling_estimated_cm, *r.ceiling_error_percent);
  } else {
    std::cout << fmt::format("  ceiling:      {:.1f} cm real, unknown in the layout\n", r.ceiling_real_cm);
  }
  std::cout << fmt::format("  openings:     {} real, {} in the layout (recall and precision not measured yet)\n",
                           r.openings_real, r.openings_estimated);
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
  PrintReport(*room, *layout, report);
  if (!args.out.empty()) {
    if (const std::string e = io::WriteTextFile(args.out, io::FormatJson(ReportJson(args, *room, *layout, report)));
        !e.empty()) {
      return Fail(kExitJobFailed, e);
    }
    std::cout << "Report written to " << fs::absolute(args.out).lexically_normal().string() << "\n";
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
  cmd->footer(
      "Walls are matched cyclically (the best of every shift of the layout's corners after rigid\n"
      "alignment); see docs/accuracy.md for what each figure means.\n"
      "Example:\n"
      "  omnihouse evaluate --room ../shared/rooms/thesis-lab.json --layout out/layout.json --out out/accuracy.json");
  cmd->callback([args, &exit_code] {
    if (args->room.empty()) throw CLI::RequiredError("--room");
    if (args->layout.empty()) throw CLI::RequiredError("--layout");
    exit_code = Run(*args);
  });
}

}  // namespace omnihouse::cli
