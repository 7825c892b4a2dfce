// SPDX-License-Identifier: MIT
#include "omnihouse/cli/experiment_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <spdlog/fmt/fmt.h>

#include "omnihouse/cli/default_room.h"
#include "omnihouse/cli/exit_codes.h"
#include "omnihouse/cli/hardware_option.h"
#include "omnihouse/cli/progress.h"
#include "omnihouse/cli/quiet.h"
#include "omnihouse/cli/rig_setup.h"
#include "omnihouse/cli/simulated_run.h"
#include "omnihouse/cli/summary_json.h"
#include "omnihouse/eval/accuracy.h"
#include "omnihouse/io/json_fields.h"
#include "omnihouse/io/rig_file.h"
#include "omnihouse/io/room_file.h"
#include "omnihouse/navigation/perception.h"
#include "omnihouse/sim/renderer.h"
#include "omnihouse/sim/simulated_vehicle.h"

namespace omnihouse::cli {
namespace {

namespace fs = std::filesystem;

struct ExperimentArgs {
  std::string room;
  std::string rig;
  int runs = 9;
  unsigned seed = 1;
  std::string hardware;
  std::string detector = "otsu";
  layout::MopboardDepth mopboard_depth;
  std::string out = "out";
  bool quiet = false;
  bool json = false;  // one JSON summary on stdout, nothing else there
};

int Fail(int code, const std::string& message) {
  std::cerr << "omnihouse experiment: " << message << "\n";
  return code;
}

// The figures over every run whose survey closed its loop and whose walls matched the room's.
struct Totals {
  int compared = 0;
  double thesis_mean = 0, joint_mean = 0;            // mean of the runs' average |error| %
  double thesis_perimeter = 0, joint_perimeter = 0;  // mean perimeter |error| %
  WorstFigures thesis_worst, joint_worst;
  int openings_all_right = 0;                        // runs with every opening found, typed right, within 3 cm
};

Totals Summarize(const std::vector<SimulatedRun>& runs) {
  Totals t;
  for (const SimulatedRun& r : runs) {
    if (!Compared(r)) continue;
    ++t.compared;
    t.thesis_mean += *r.thesis.mean_abs_error_percent;
    t.joint_mean += *r.joint.mean_abs_error_percent;
    t.thesis_worst.Add(r.thesis);
    t.joint_worst.Add(r.joint);
    t.thesis_perimeter += std::abs(r.thesis.perimeter_error_percent);
    t.joint_perimeter += std::abs(r.joint.perimeter_error_percent);
    t.openings_all_right += r.joint.openings_target_met;
  }
  if (t.compared > 0) {
    for (double* x : {&t.thesis_mean, &t.joint_mean, &t.thesis_perimeter, &t.joint_perimeter}) *x /= t.compared;
  }
  return t;
}

// Table 6.1's columns for both optimizers, as Markdown (also what is printed).
std::string Table(const sim::Room& room, const std::vector<SimulatedRun>& runs) {
  std::ostringstream md;
  md << fmt::format("# Table 6.1 in simulation: {} ({} runs)\n\n", room.name, runs.size());
  md << "Per run and wall: the real width, each optimizer's estimated width and |error| %; per run the average\n"
        "|error| %, the estimated perimeter and its error %. `thesis` is Alg. 5.1 on WallData, `joint` the\n"
        "joint refinement; both from the same survey.\n\n";
  md << "| run | wall | real cm | thesis cm | thesis err % | joint cm | joint err % | thesis avg % | joint avg % | "
        "thesis perimeter (err %) | joint perimeter (err %) |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  const Totals totals = Summarize(runs);
  for (const SimulatedRun& r : runs) {
    if (!Compared(r)) {
      md << fmt::format("| {} (seed {}) | — | the survey did not close its loop or its walls did not match | | | | | | | | |\n",
                        &r - &runs[0] + 1, r.seed);
      continue;
    }
    for (size_t k = 0; k < r.thesis.walls.size(); ++k) {
      const eval::WallAccuracy& t = r.thesis.walls[k];
      const eval::WallAccuracy& j = r.joint.walls[k];
      const bool first = k == 0;
      md << fmt::format("| {} | {} | {:.1f} | {:.1f} | {:.3f} | {:.1f} | {:.3f} | {} | {} | {} | {} |\n",
                        first ? std::to_string(&r - &runs[0] + 1) : "", k + 1, t.real_cm, t.estimated_cm,
                        std::abs(t.error_percent), j.estimated_cm, std::abs(j.error_percent),
                        first ? fmt::format("{:.3f}", *r.thesis.mean_abs_error_percent) : "",
                        first ? fmt::format("{:.3f}", *r.joint.mean_abs_error_percent) : "",
                        first ? fmt::format("{:.1f} ({:.3f})", r.thesis.perimeter_estimated_cm,
                                            std::abs(r.thesis.perimeter_error_percent))
                              : "",
                        first ? fmt::format("{:.1f} ({:.3f})", r.joint.perimeter_estimated_cm,
                                            std::abs(r.joint.perimeter_error_percent))
                              : "");
    }
  }
  double perimeter = 0.0;
  for (int k = 0; k < room.wall_count(); ++k) perimeter += room.WallLength(k);
  md << fmt::format("\nReal perimeter {:.1f} cm. {} of {} surveys closed their loop with every wall matched.\n\n", perimeter,
                    totals.compared, runs.size());
  if (totals.compared > 0) {
    md << "| | mean of the runs' average error % | worst wall error % | mean perimeter error % |\n|---|---|---|---|\n";
    md << fmt::format("| thesis (Alg. 5.1) | {:.3f} | {:.3f} | {:.3f} |\n", totals.thesis_mean, totals.thesis_worst.wall_percent,
                      totals.thesis_perimeter);
    md << fmt::format("| joint | {:.3f} | {:.3f} | {:.3f} |\n", totals.joint_mean, totals.joint_worst.wall_percent, totals.joint_perimeter);
    md << "| the thesis' own (Table 6.1, real robot) | 2.745 | 13.4 | 0.21 |\n";
    md << "\nDoors, windows and the ceiling (Stage 3 on the joint layout): per run the room's openings found and "
          "typed right, the layout's openings matched to none, the largest error of any matched opening's edge "
          "(left, right, bottom, top), and the ceiling height's error.\n\n";
    md << "| run | openings typed right | extra | worst edge cm | ceiling cm | ceiling err % |\n|---|---|---|---|---|---|\n";
    for (const SimulatedRun& r : runs) {
      if (!Compared(r)) continue;
      const eval::AccuracyReport& a = r.joint;
      md << fmt::format("| {} | {} of {} | {} | {} | {} | {} |\n", &r - &runs[0] + 1, a.openings_typed_correctly,
                        a.openings_real, a.unmatched_estimated.size(),
                        a.opening_max_abs_edge_error_cm ? fmt::format("{:.2f}", *a.opening_max_abs_edge_error_cm) : "—",
                        a.ceiling_estimated_cm ? fmt::format("{:.1f}", *a.ceiling_estimated_cm) : "—",
                        a.ceiling_error_percent ? fmt::format("{:+.2f}", *a.ceiling_error_percent) : "—");
    }
    md << fmt::format("\nEvery opening found and typed right with every edge within 3 cm, nothing extra: {} of {} runs. "
                      "Worst edge error {:.2f} cm, worst ceiling error {:.2f} %.\n",
                      totals.openings_all_right, totals.compared, totals.joint_worst.edge_cm, totals.joint_worst.ceiling_percent);
  }
  return md.str();
}

// The Markdown table's figures for --json: per run, then over the runs.
io::Json RunsJson(const std::vector<SimulatedRun>& runs) {
  io::Json list = io::Json::array();
  for (const SimulatedRun& r : runs) {
    io::Json j = {{"seed", r.seed}, {"closed", r.closed}, {"compared", Compared(r)}};
    if (Compared(r)) {
      j["thesis"] = WidthFiguresJson(r.thesis);
      j["joint"] = HouseFiguresJson(r.joint);
    }
    list.push_back(std::move(j));
  }
  return list;
}

io::Json TotalsJson(const Totals& t) {
  if (t.compared == 0) return {{"compared", 0}};  // nothing to average
  return {{"compared", t.compared},
          {"thesis", {{"mean_error_percent", t.thesis_mean}, {"worst_wall_error_percent", t.thesis_worst.wall_percent},
                      {"mean_perimeter_error_percent", t.thesis_perimeter}}},
          {"joint", {{"mean_error_percent", t.joint_mean}, {"worst_wall_error_percent", t.joint_worst.wall_percent},
                     {"mean_perimeter_error_percent", t.joint_perimeter}}},
          {"runs_with_every_opening_right", t.openings_all_right},
          {"worst_edge_cm", t.joint_worst.edge_cm},
          {"worst_ceiling_error_percent", t.joint_worst.ceiling_percent}};
}

// What --json reports besides the runs: the room and the table's file.
struct ExperimentOutcome {
  std::string room, table;
  std::vector<SimulatedRun> runs;
};

int Execute(const ExperimentArgs& args, ExperimentOutcome* outcome) {
  Result<sim::Room> room = args.room.empty() ? io::ParseRoomFile(kDefaultRoomJson, "the built-in thesis-lab room")
                                             : io::ReadRoomFile(args.room);
  if (!room) return Fail(kExitBadInput, room.error());
  std::error_code ec;
  fs::create_directories(args.out, ec);
  io::RigFile rig;
  std::string error;
  const Result<sim::Hardware> hardware = LoadHardware(args.hardware);
  if (!hardware) return Fail(kExitBadInput, hardware.error());
  if (const int code = CalibratedRig(args.rig, args.out, *hardware, TapeErrorFor(args.hardware), &rig, &error); code != kExitOk) return Fail(code, error);
  if (const auto problem = sim::ValidateRoom(*room, sim::FootprintOf(hardware->vehicle)))
    return Fail(kExitBadInput, (args.room.empty() ? "the built-in room" : args.room) + ": " + problem->field + ": " + problem->message);

  const navigation::Perception perception = SurveyPerception(rig, args.detector);
  const std::optional<layout::RigViews> views = HouseRigViews(rig);
  const sim::Renderer renderer(*hardware, sim::RenderOptions{});
  std::vector<SimulatedRun> runs;
  ProgressBar bar(!args.quiet && !args.json);
  for (int i = 0; i < args.runs; ++i) {
    bar.Update(static_cast<double>(i) / args.runs, fmt::format("surveying run {} of {} (seed {})", i + 1, args.runs, args.seed + i));
    runs.push_back(SurveyOnce(*room, args.seed + i, *hardware, rig, perception, views, renderer, {}, args.mopboard_depth));
    bar.Finish();
    std::cout << fmt::format("run {}/{} (seed {}): {}\n", i + 1, args.runs, args.seed + i,
                             runs.back().closed ? fmt::format("thesis {:.3f} %, joint {:.3f} % mean width error",
                                                              runs.back().thesis.mean_abs_error_percent.value_or(-1),
                                                              runs.back().joint.mean_abs_error_percent.value_or(-1))
                                                : "the survey did not close its loop")
              << std::flush;  // a line per run as it ends, also into a file
  }
  const std::string md = Table(*room, runs);
  std::cout << "\n" << md;
  const std::string md_path = (fs::path(args.out) / ("experiment-" + (room->name.empty() ? std::string("room") : room->name) + ".md")).string();
  if (const std::string e = io::WriteTextFile(md_path, md); !e.empty()) return Fail(kExitJobFailed, e);
  std::cout << "Written to " << md_path << "\n";
  *outcome = ExperimentOutcome{room->name, md_path, std::move(runs)};
  return kExitOk;
}

}  // namespace

void AddExperimentCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ExperimentArgs>();
  CLI::App* cmd = app.add_subcommand("experiment", "The thesis' Table 6.1 experiment: repeated surveys, both optimizers");
  cmd->add_option("--room", args->room, "Room description (omnihouse.room/1); default: the thesis' lab")->check(CLI::ExistingFile);
  cmd->add_option("--rig", args->rig, "Calibrated rig file; default: calibrate from the rendered scene first")->check(CLI::ExistingFile);
  cmd->add_option("--runs", args->runs, "Number of surveys")->capture_default_str()->check(CLI::Range(1, 1000));
  cmd->add_option("--seed", args->seed, "Seed of the first run (run i uses seed + i)")->capture_default_str();
  AddHardwareOption(cmd, args->hardware);
  AddDetectorOption(cmd, args->detector);
  AddMopboardDepthOptions(cmd, args->mopboard_depth);
  cmd->add_option("--out", args->out, "Output folder for the Markdown table")->capture_default_str();
  cmd->footer("Example:\n  omnihouse experiment --room ../shared/rooms/thesis-lab.json --runs 9");
  cmd->add_flag("--quiet", args->quiet, "Print nothing but errors (the Markdown table is still written)");
  cmd->add_flag("--json", args->json, "Print one JSON summary on stdout instead of the table (still written)");
  cmd->callback([args, &exit_code] {
    ExperimentOutcome outcome;
    exit_code = RunQuietly(args->quiet || args->json, [&] { return Execute(*args, &outcome); });
    if (!args->json) return;
    io::Json j = {{"format", "omnihouse.experiment_summary/1"}, {"exit_code", exit_code}, {"room", outcome.room},
                  {"runs_requested", args->runs}, {"first_seed", args->seed}, {"table", outcome.table}};
    j["runs"] = RunsJson(outcome.runs);
    j["over_the_runs"] = TotalsJson(Summarize(outcome.runs));
    std::cout << j.dump(2) << "\n";
  });
}

}  // namespace omnihouse::cli
