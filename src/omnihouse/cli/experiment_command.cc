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
#include "omnihouse/cli/progress.h"
#include "omnihouse/cli/quiet.h"
#include "omnihouse/cli/rig_setup.h"
#include "omnihouse/eval/accuracy.h"
#include "omnihouse/io/json_fields.h"
#include "omnihouse/io/rig_file.h"
#include "omnihouse/io/room_file.h"
#include "omnihouse/layout/survey_house.h"
#include "omnihouse/navigation/perception.h"
#include "omnihouse/navigation/survey.h"
#include "omnihouse/sim/renderer.h"
#include "omnihouse/sim/simulated_camera_pair.h"
#include "omnihouse/sim/simulated_vehicle.h"

namespace omnihouse::cli {
namespace {

namespace fs = std::filesystem;

struct ExperimentArgs {
  std::string room;
  std::string rig;
  int runs = 9;
  unsigned seed = 1;
  std::string out = "out";
  bool quiet = false;
};

int Fail(int code, const std::string& message) {
  std::cerr << "omnihouse experiment: " << message << "\n";
  return code;
}

struct Run {
  unsigned seed = 0;
  bool closed = false;
  eval::AccuracyReport thesis, joint;
};

// One simulated survey (no session recorded) and both layouts of it, evaluated against the room.
Run SurveyOnce(const sim::Room& room, unsigned seed, const io::RigFile& rig, const navigation::Perception& perception,
               const std::optional<layout::RigViews>& views, const sim::Renderer& renderer) {
  Run run;
  run.seed = seed;
  sim::SimulatedVehicleOptions vehicle_options;
  vehicle_options.seed = seed;
  sim::SimulatedVehicle vehicle(room, vehicle_options);
  sim::SimulatedCameraPairOptions camera_options;
  camera_options.seed = seed;
  sim::SimulatedCameraPair cameras(renderer, room, vehicle, camera_options);
  navigation::SurveyOptions options;
  options.drift = rig.drift;
  navigation::SurveyLoop loop(perception, options);
  std::vector<navigation::CycleRecord> cycles;
  std::vector<robot::ImagePair> images;
  const navigation::SurveySummary summary =
      navigation::RunSurvey(loop, vehicle, cameras, [&](const navigation::CycleRecord& r, const robot::ImagePair& pair) {
        cycles.push_back(r);
        images.push_back(pair);
        return std::string();
      });
  if (summary.stop != navigation::StopReason::kBackAtStart) return run;
  const Result<layout::SurveyHouse> built = layout::BuildSurveyHouse(summary.wall_data, cycles, std::move(images), rig.drift,
                                                                     rig.rig.l_bias_cm, /*refine_jointly=*/true, views);
  if (!built) return run;
  run.closed = true;
  run.thesis = eval::Evaluate(room, built->thesis);
  const layout::FloorLayout& result = built->layout;  // the joint layout with Stage 3's
  run.joint = eval::Evaluate(room, result);
  return run;
}

// Table 6.1's columns for both optimizers, as Markdown (also what is printed).
std::string Table(const sim::Room& room, const std::vector<Run>& runs) {
  std::ostringstream md;
  md << fmt::format("# Table 6.1 in simulation: {} ({} runs)\n\n", room.name, runs.size());
  md << "Per run and wall: the real width, each optimizer's estimated width and |error| %; per run the average\n"
        "|error| %, the estimated perimeter and its error %. `thesis` is Alg. 5.1 on WallData, `joint` the\n"
        "joint refinement; both from the same survey.\n\n";
  md << "| run | wall | real cm | thesis cm | thesis err % | joint cm | joint err % | thesis avg % | joint avg % | "
        "thesis perimeter (err %) | joint perimeter (err %) |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  double sum_t = 0, sum_j = 0, worst_t = 0, worst_j = 0, per_t = 0, per_j = 0;
  int closed = 0;
  for (const Run& r : runs) {
    if (!r.closed || !r.thesis.walls_matched || !r.joint.walls_matched) {
      md << fmt::format("| {} (seed {}) | — | the survey did not close its loop or its walls did not match | | | | | | | | |\n",
                        &r - &runs[0] + 1, r.seed);
      continue;
    }
    ++closed;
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
    sum_t += *r.thesis.mean_abs_error_percent;
    sum_j += *r.joint.mean_abs_error_percent;
    worst_t = std::max(worst_t, *r.thesis.max_abs_error_percent);
    worst_j = std::max(worst_j, *r.joint.max_abs_error_percent);
    per_t += std::abs(r.thesis.perimeter_error_percent);
    per_j += std::abs(r.joint.perimeter_error_percent);
  }
  md << fmt::format("\nReal perimeter {:.1f} cm. {} of {} surveys closed their loop.\n\n", runs.empty() ? 0.0 : runs[0].thesis.perimeter_real_cm,
                    closed, runs.size());
  if (closed > 0) {
    md << "| | mean of the runs' average error % | worst wall error % | mean perimeter error % |\n|---|---|---|---|\n";
    md << fmt::format("| thesis (Alg. 5.1) | {:.3f} | {:.3f} | {:.3f} |\n", sum_t / closed, worst_t, per_t / closed);
    md << fmt::format("| joint | {:.3f} | {:.3f} | {:.3f} |\n", sum_j / closed, worst_j, per_j / closed);
    md << "| the thesis' own (Table 6.1, real robot) | 2.745 | 13.4 | 0.21 |\n";
    md << "\nDoors, windows and the ceiling (Stage 3 on the joint layout): per run the room's openings found and "
          "typed right, the layout's openings matched to none, the largest error of any matched opening's edge "
          "(left, right, bottom, top), and the ceiling height's error.\n\n";
    md << "| run | openings typed right | extra | worst edge cm | ceiling cm | ceiling err % |\n|---|---|---|---|---|---|\n";
    int all_found = 0;
    double worst_edge = 0, worst_ceiling = 0;
    for (const Run& r : runs) {
      if (!r.closed || !r.joint.walls_matched) continue;
      const eval::AccuracyReport& a = r.joint;
      md << fmt::format("| {} | {} of {} | {} | {} | {} | {} |\n", &r - &runs[0] + 1, a.openings_typed_correctly,
                        a.openings_real, a.unmatched_estimated.size(),
                        a.opening_max_abs_edge_error_cm ? fmt::format("{:.2f}", *a.opening_max_abs_edge_error_cm) : "—",
                        a.ceiling_estimated_cm ? fmt::format("{:.1f}", *a.ceiling_estimated_cm) : "—",
                        a.ceiling_error_percent ? fmt::format("{:+.2f}", *a.ceiling_error_percent) : "—");
      all_found += a.openings_target_met;
      worst_edge = std::max(worst_edge, a.opening_max_abs_edge_error_cm.value_or(0.0));
      worst_ceiling = std::max(worst_ceiling, std::abs(a.ceiling_error_percent.value_or(0.0)));
    }
    md << fmt::format("\nEvery opening found and typed right with every edge within 3 cm, nothing extra: {} of {} runs. "
                      "Worst edge error {:.2f} cm, worst ceiling error {:.2f} %.\n",
                      all_found, closed, worst_edge, worst_ceiling);
  }
  return md.str();
}

int Execute(const ExperimentArgs& args) {
  Result<sim::Room> room = args.room.empty() ? io::ParseRoomFile(kDefaultRoomJson, "the built-in thesis-lab room")
                                             : io::ReadRoomFile(args.room);
  if (!room) return Fail(kExitBadInput, room.error());
  std::error_code ec;
  fs::create_directories(args.out, ec);
  io::RigFile rig;
  std::string error;
  if (const int code = CalibratedRig(args.rig, args.out, &rig, &error); code != kExitOk) return Fail(code, error);
  if (const auto problem = sim::ValidateRoom(*room, sim::SimulatedVehicleOptions{}.footprint))
    return Fail(kExitBadInput, (args.room.empty() ? "the built-in room" : args.room) + ": " + problem->field + ": " + problem->message);

  const navigation::Perception perception = SurveyPerception(rig);
  const std::optional<layout::RigViews> views = HouseRigViews(rig);
  const sim::Renderer renderer(camera::Rig(io::RigFile{}.rig), sim::RenderOptions{});
  std::vector<Run> runs;
  ProgressBar bar(!args.quiet);
  for (int i = 0; i < args.runs; ++i) {
    bar.Update(static_cast<double>(i) / args.runs, fmt::format("surveying run {} of {} (seed {})", i + 1, args.runs, args.seed + i));
    runs.push_back(SurveyOnce(*room, args.seed + i, rig, perception, views, renderer));
    bar.Finish();
    std::cout << fmt::format("run {}/{} (seed {}): {}\n", i + 1, args.runs, args.seed + i,
                             runs.back().closed ? fmt::format("thesis {:.3f} %, joint {:.3f} % mean width error",
                                                              runs.back().thesis.mean_abs_error_percent.value_or(-1),
                                                              runs.back().joint.mean_abs_error_percent.value_or(-1))
                                                : "the survey did not close its loop");
  }
  const std::string md = Table(*room, runs);
  std::cout << "\n" << md;
  const std::string md_path = (fs::path(args.out) / ("experiment-" + (room->name.empty() ? std::string("room") : room->name) + ".md")).string();
  if (const std::string e = io::WriteTextFile(md_path, md); !e.empty()) return Fail(kExitJobFailed, e);
  std::cout << "Written to " << md_path << "\n";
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
  cmd->add_option("--out", args->out, "Output folder for the Markdown table")->capture_default_str();
  cmd->footer("Example:\n  omnihouse experiment --room ../shared/rooms/thesis-lab.json --runs 9");
  cmd->add_flag("--quiet", args->quiet, "Print nothing but errors (the Markdown table is still written)");
  cmd->callback([args, &exit_code] { exit_code = RunQuietly(args->quiet, [&] { return Execute(*args); }); });
}

}  // namespace omnihouse::cli
