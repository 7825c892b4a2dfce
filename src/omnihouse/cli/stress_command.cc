// SPDX-License-Identifier: MIT
#include "omnihouse/cli/stress_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <spdlog/fmt/fmt.h>

#include "omnihouse/cli/exit_codes.h"
#include "omnihouse/cli/hardware_option.h"
#include "omnihouse/cli/progress.h"
#include "omnihouse/cli/quiet.h"
#include "omnihouse/cli/rig_setup.h"
#include "omnihouse/cli/simulated_run.h"
#include "omnihouse/cli/summary_json.h"
#include "omnihouse/eval/accuracy.h"
#include "omnihouse/io/hardware_file.h"
#include "omnihouse/io/json_fields.h"
#include "omnihouse/io/room_file.h"
#include "omnihouse/sim/hardware.h"
#include "omnihouse/sim/room_generator.h"
#include "omnihouse/sim/room_realism.h"

namespace omnihouse::cli {
namespace {

namespace fs = std::filesystem;

struct StressArgs {
  int rooms = 10;
  int min_walls = 4;
  int max_walls = 12;
  unsigned seed = 1;
  std::string hardware;
  std::string rig;
  std::string out = "out/stress";
  std::string detector = "otsu";
  std::string realism = "plain";  // each room's look, drawn from its own seed (sim::DrawRealism)
  layout::MopboardDepth mopboard_depth;  // the same figure for every room, as the user configured it
  bool mopboard_ruler = false;           // instead, each room's as a person reads it (RulerReadingCm)
  // Short walls and narrow passages (issue 13 §5), as gen-room cuts them: the same features in every
  // room, or with short_walls one in turn per room (ShortWallsOf).
  int chimney_breasts = 0, niches = 0, jogs = 0, pillars = 0;
  bool corridor = false;
  bool short_walls = false;
  bool quiet = false;
  bool json = false;
};

int Fail(int code, const std::string& message) {
  std::cerr << "omnihouse stress: " << message << "\n";
  return code;
}

// One generated room, its survey and what it missed of DESIGN.md's targets.
struct RoomRun {
  std::string name, file;
  int walls = 0;
  SimulatedRun run;
  std::vector<std::string> missed;  // empty: every target met
  double seconds = 0.0;
  std::string not_generated;        // why the generator found no such room (then nothing else is set)
  std::string unit;                 // with --hardware per-room: the room's unit's folder
  layout::MopboardDepth mopboard_depth;  // what the survey was told
};

// A ruler's reading of the mopboard's depth, as a person takes it on its top edge: the true depth
// off by a normal error of kRulerSigmaCm (drawn from the room's seed), read to the nearest millimetre.
double RulerReadingCm(double true_cm, unsigned seed) {
  std::mt19937 rng(seed ^ 0x5eed'd0e5u);
  const double read = true_cm + std::normal_distribution<double>(0.0, kRulerSigmaCm)(rng);
  return std::max(0.0, std::round(read * 10.0) / 10.0);
}

bool MetEveryTarget(const RoomRun& r) { return r.run.closed && r.missed.empty(); }

// How honest the walls' sigmas are (issue 13 §6): over the laid-out rooms with every wall matched,
// the walls whose length has a sigma, and how many lie within 1 and 2 of it of the truth.
struct SigmaCoverage {
  int walls = 0, within_1 = 0, within_2 = 0;
  double Percent(int n) const { return walls > 0 ? 100.0 * n / walls : 0.0; }
};
SigmaCoverage WallSigmaCoverage(const std::vector<RoomRun>& rooms) {
  SigmaCoverage c;
  for (const RoomRun& r : rooms) {
    if (!r.run.closed || !r.run.joint.walls_matched) continue;
    for (const eval::WallAccuracy& w : r.run.joint.walls) {
      if (!w.error_sigmas) continue;
      ++c.walls;
      c.within_1 += std::abs(*w.error_sigmas) <= 1.0;
      c.within_2 += std::abs(*w.error_sigmas) <= 2.0;
    }
  }
  return c;
}

// Room i of the run: the wall counts from min to max in steps of 2, round and round; seed + i.
int WallsOf(const StressArgs& a, int i) { return a.min_walls + 2 * (i % ((a.max_walls - a.min_walls) / 2 + 1)); }

// Room i's generator options: the surveyable defaults for its wall count, and the short-wall
// features asked for. With --short-walls, room i has one feature, in turn: a jog, a chimney
// breast, a niche, a pillar, a corridor (the turn advances once per cycle of the wall counts, so
// that every wall count meets every feature).
sim::RoomGeneratorOptions GeneratorOptionsOf(const StressArgs& a, int i) {
  sim::RoomGeneratorOptions o = sim::SurveyableRoomOptions(WallsOf(a, i));
  o.chimney_breasts = a.chimney_breasts, o.niches = a.niches, o.jogs = a.jogs, o.pillars = a.pillars;
  o.corridor = a.corridor;
  if (a.short_walls) {
    const int counts = (a.max_walls - a.min_walls) / 2 + 1;
    switch ((i % counts + i / counts) % 5) {
      case 0: o.jogs = 1; break;
      case 1: o.chimney_breasts = 1; break;
      case 2: o.niches = 1; break;
      case 3: o.pillars = 1; break;
      default: o.corridor = true; break;
    }
  }
  return o;
}

// The features as gen-room's options, for the table's header ("" when none).
std::string FeatureFlags(const StressArgs& a) {
  if (a.short_walls) return " plus one short-wall feature per room, in turn (--short-walls)";
  std::string f;
  if (a.chimney_breasts) f += fmt::format(" --chimney-breasts {}", a.chimney_breasts);
  if (a.niches) f += fmt::format(" --niches {}", a.niches);
  if (a.jogs) f += fmt::format(" --jogs {}", a.jogs);
  if (a.pillars) f += fmt::format(" --pillars {}", a.pillars);
  if (a.corridor) f += " --corridor";
  return f;
}

std::string Outcome(const RoomRun& r) {
  if (!r.not_generated.empty()) return "skipped: " + r.not_generated;
  if (!r.run.closed)
    return r.run.problem.empty() ? fmt::format("no layout: the survey stopped ({})", navigation::StopReasonName(r.run.stop))
                                 : "no layout: " + r.run.problem;
  if (r.missed.empty()) return "every target met";
  std::string s = "MISSED ";
  for (const std::string& m : r.missed) s += (&m == &r.missed.front() ? "" : "; ") + m;
  return s;
}

std::string Percent(const std::optional<double>& x, const char* format = "{:.3f}") {
  return x ? fmt::format(fmt::runtime(format), *x) : "—";
}

// The q-quantile (0..1) of `values` by linear interpolation between order statistics; 0 if empty.
double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double at = q * static_cast<double>(values.size() - 1);
  const size_t k = static_cast<size_t>(at);
  return k + 1 < values.size() ? values[k] + (at - k) * (values[k + 1] - values[k]) : values[k];
}

// How the rooms ended, counted, and the distribution of the closed ones' errors.
std::string Outcomes(const std::vector<RoomRun>& rooms) {
  std::map<std::string, int> stopped;
  int closed = 0, wrong_walls = 0, no_layout = 0, met = 0;
  std::vector<double> mean, worst, perimeter;
  for (const RoomRun& r : rooms) {
    if (!r.not_generated.empty()) continue;
    if (r.run.stop != navigation::StopReason::kBackAtStart) {
      ++stopped[navigation::StopReasonName(r.run.stop)];
      continue;
    }
    if (!r.run.closed) {
      ++no_layout;
      continue;
    }
    ++closed;
    met += MetEveryTarget(r);
    if (!r.run.joint.walls_matched) {
      ++wrong_walls;
      continue;
    }
    mean.push_back(*r.run.joint.mean_abs_error_percent);
    worst.push_back(*r.run.joint.max_abs_error_percent);
    perimeter.push_back(std::abs(r.run.joint.perimeter_error_percent));
  }
  std::ostringstream md;
  md << "| outcome | rooms |\n|---|---|\n";
  md << fmt::format("| closed its loop, layout built | {} |\n", closed);
  md << fmt::format("| … every target met | {} |\n", met);
  md << fmt::format("| … a wrong wall count (a confident wrong answer) | {} |\n", wrong_walls);
  md << fmt::format("| back at the start, but no layout | {} |\n", no_layout);
  for (const auto& [reason, n] : stopped) md << fmt::format("| stopped: {} | {} |\n", reason, n);
  if (!mean.empty())
    md << fmt::format("\nOver the {} rooms with every wall matched: mean wall error median {:.3f} %, 95th percentile "
                      "{:.3f} %; worst wall median {:.3f} %, max {:.3f} %; |perimeter| median {:.3f} %, max {:.3f} %.\n",
                      mean.size(), Quantile(mean, 0.5), Quantile(mean, 0.95), Quantile(worst, 0.5), Quantile(worst, 1.0),
                      Quantile(perimeter, 0.5), Quantile(perimeter, 1.0));
  if (const SigmaCoverage c = WallSigmaCoverage(rooms); c.walls > 0)
    md << fmt::format("\nWall sigmas: of {} walls with one, {:.1f} % lie within 1 sigma of the truth and {:.1f} % within 2 "
                      "(honest: 68 % and 95 %).\n",
                      c.walls, c.Percent(c.within_1), c.Percent(c.within_2));
  return md.str();
}

std::string Table(const StressArgs& args, const std::vector<RoomRun>& rooms) {
  std::ostringstream md;
  md << fmt::format("# Stress run: {} generated rooms of {} to {} walls, seeds {} to {}\n\n", rooms.size(), args.min_walls,
                    args.max_walls, args.seed, args.seed + rooms.size() - 1);
  const std::string features = FeatureFlags(args);
  md << "Each room from `omnihouse gen-room --seed S --walls N" << (args.realism == "plain" ? "" : " --realism " + args.realism)
     << (args.short_walls ? "`" + features : features + "`") << " (the surveyable defaults), surveyed once with noise, "
        "drift and slip drawn from the same seed, Stages 1-3 with the joint optimizer, scored against the room. "
        "Targets (DESIGN.md): mean wall <= 0.5 %, worst wall <= 2 %, perimeter <= 0.1 %, every door and window "
        "found and typed right with edges within 3 cm and nothing extra, ceiling within 1 %. Alg. 5.1's mean and worst "
        "on the same survey beside them.\n\n";
  if (args.mopboard_ruler)
    md << "Walls plaster to plaster: each room's mopboard depth as a person reads it with a ruler (1 mm RMS, to "
          "the nearest mm; --mopboard-depth-ruler).\n\n";
  else if (args.mopboard_depth.cm > 0)
    md << fmt::format("Walls plaster to plaster: the mopboard's face taken {:.2f} ± {:.2f} cm proud of the wall in every "
                      "room (--mopboard-depth).\n\n",
                      args.mopboard_depth.cm, args.mopboard_depth.sigma_cm);
  md << "| room | walls | cycles | joint mean % | joint worst % | perimeter % | openings right | extra | worst edge cm | "
        "ceiling % | thesis mean % | thesis worst % | outcome |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  int met = 0;
  WorstFigures worst;
  for (const RoomRun& r : rooms) {
    if (!r.run.closed) {  // nothing scored
      md << fmt::format("| {} | {} | {} | — | — | — | — | — | — | — | — | — | {} |\n", r.name, r.walls, r.run.cycles, Outcome(r));
      continue;
    }
    const eval::AccuracyReport& a = r.run.joint;
    md << fmt::format("| {} | {} | {} | {} | {} | {:+.3f} | {} of {} | {} | {} | {} | {} | {} | {} |\n", r.name, r.walls,
                      r.run.cycles, Percent(a.mean_abs_error_percent), Percent(a.max_abs_error_percent),
                      a.perimeter_error_percent, a.openings_typed_correctly, a.openings_real, a.unmatched_estimated.size(),
                      Percent(a.opening_max_abs_edge_error_cm, "{:.2f}"), Percent(a.ceiling_error_percent, "{:+.2f}"),
                      Percent(r.run.thesis.mean_abs_error_percent), Percent(r.run.thesis.max_abs_error_percent), Outcome(r));
    met += MetEveryTarget(r);
    worst.Add(a);
  }
  const auto surveyed = std::count_if(rooms.begin(), rooms.end(), [](const RoomRun& r) { return r.not_generated.empty(); });
  md << "\n" << Outcomes(rooms);
  md << fmt::format("\nEvery target met in {} of {} rooms surveyed ({} skipped: no such room for the seed). Worst over the "
                    "rooms: mean wall {:.3f} %, wall {:.3f} %, perimeter {:.3f} %, opening edge {:.2f} cm, ceiling {:.2f} %.\n",
                    met, surveyed, rooms.size() - surveyed, worst.mean_wall_percent, worst.wall_percent,
                    worst.perimeter_percent, worst.edge_cm, worst.ceiling_percent);
  return md.str();
}

io::Json SummaryJson(const StressArgs& args, const std::vector<RoomRun>& rooms, const std::string& table, int exit_code) {
  io::Json list = io::Json::array();
  int met = 0, skipped = 0;
  const SigmaCoverage sigmas = WallSigmaCoverage(rooms);
  for (const RoomRun& r : rooms) {
    const bool generated = r.not_generated.empty();
    io::Json j = {{"name", r.name}, {"file", generated ? io::Json(r.file) : io::Json(nullptr)}, {"walls", r.walls},
                  {"seed", r.run.seed}, {"generated", generated}};
    if (!generated) {
      j["skipped"] = r.not_generated;
      ++skipped;
      list.push_back(std::move(j));
      continue;
    }
    j["cycles"] = r.run.cycles;
    j["mopboard_depth_cm"] = r.mopboard_depth.cm;
    j["stop"] = navigation::StopReasonName(r.run.stop);
    j["closed"] = r.run.closed;
    j["seconds"] = r.seconds;
    if (r.run.closed) {
      j["joint"] = HouseFiguresJson(r.run.joint);
      if (r.run.joint.walls_matched) {
        io::Json walls = io::Json::array();
        for (const eval::WallAccuracy& w : r.run.joint.walls)
          walls.push_back({{"room_wall", w.room_wall}, {"real_cm", w.real_cm}, {"error_cm", w.error_cm},
                           {"sigma_cm", Nullable(w.sigma_cm)}});
        j["joint"]["walls"] = std::move(walls);
      }
      j["thesis"] = WidthFiguresJson(r.run.thesis);
      j["status"] = layout::ReliabilityStatus(r.run.unreliable);
      j["problems"] = r.run.unreliable;
      j["notes"] = r.run.notes;
    }
    j["targets_met"] = MetEveryTarget(r);
    j["missed"] = r.run.closed ? io::Json(r.missed) : io::Json::array({Outcome(r)});
    met += MetEveryTarget(r);
    list.push_back(std::move(j));
  }
  return {{"format", "omnihouse.stress_summary/1"}, {"exit_code", exit_code}, {"rooms_requested", args.rooms},
          {"min_walls", args.min_walls}, {"max_walls", args.max_walls}, {"first_seed", args.seed},
          {"realism", args.realism}, {"detector", args.detector},
          {"features", {{"chimney_breasts", args.chimney_breasts}, {"niches", args.niches}, {"jogs", args.jogs},
                        {"pillars", args.pillars}, {"corridor", args.corridor}, {"short_walls", args.short_walls}}},
          {"mopboard_depth", args.mopboard_ruler ? io::Json("ruler")
                                                 : io::Json({{"cm", args.mopboard_depth.cm},
                                                             {"sigma_cm", args.mopboard_depth.sigma_cm}})},
          {"table", table},
          {"rooms_surveyed", static_cast<int>(rooms.size()) - skipped}, {"rooms_skipped", skipped},
          {"rooms_meeting_every_target", met},
          {"wall_sigmas", {{"walls", sigmas.walls}, {"within_1_sigma", sigmas.within_1}, {"within_2_sigma", sigmas.within_2}}},
          {"rooms", std::move(list)}};
}

int Execute(const StressArgs& args, std::vector<RoomRun>* rooms, std::string* table_path) {
  if (args.min_walls % 2 != 0 || args.max_walls % 2 != 0 || args.max_walls < args.min_walls)
    return Fail(kExitBadInput, fmt::format("--min-walls {} --max-walls {}: expected even wall counts, min <= max",
                                           args.min_walls, args.max_walls));
  std::error_code ec;
  fs::create_directories(fs::path(args.out) / "rooms", ec);
  if (ec) return Fail(kExitBadInput, fmt::format("--out {}: cannot create the folder ({})", args.out, ec.message()));
  // The unit: one for every room, or each room a unit of its own (gen-hardware --seed S), each
  // calibrated as a survey calibrates it (cameras in the scene, then the odometer beside a wall).
  struct Unit {
    sim::Hardware hardware;
    io::RigFile rig;
    std::optional<navigation::Perception> perception;
    std::optional<layout::RigViews> views;
    std::optional<sim::Renderer> renderer;
  };
  const auto calibrate = [&](const sim::Hardware& hardware, const std::string& rig_path, const std::string& dir,
                             double tape_error_cm, Unit* unit, unsigned calibration_seed) -> int {
    unit->hardware = hardware;
    std::string error;
    if (const int code = CalibratedRig(rig_path, dir, hardware, tape_error_cm, &unit->rig, &error, calibration_seed);
        code != kExitOk)
      return Fail(code, error);
    unit->perception.emplace(SurveyPerception(unit->rig, args.detector));
    unit->views = HouseRigViews(unit->rig);
    unit->renderer.emplace(hardware, sim::RenderOptions{});
    return kExitOk;
  };
  const bool per_room = args.hardware == "per-room";
  if (per_room && !args.rig.empty())
    return Fail(kExitBadInput, "--rig with --hardware per-room: each room's unit is calibrated on its own");
  Unit shared;
  if (!per_room) {
    const Result<sim::Hardware> hardware = LoadHardware(args.hardware);
    if (!hardware) return Fail(kExitBadInput, hardware.error());
    if (const int code = calibrate(*hardware, args.rig, args.out, TapeErrorFor(args.hardware), &shared, 1); code != kExitOk)
      return code;
  }
  ProgressBar bar(!args.quiet && !args.json);
  for (int i = 0; i < args.rooms; ++i) {
    RoomRun r;
    r.walls = WallsOf(args, i);
    const unsigned seed = args.seed + static_cast<unsigned>(i);
    bar.Update(static_cast<double>(i) / args.rooms, fmt::format("room {} of {} ({} walls, seed {})", i + 1, args.rooms, r.walls, seed));
    Result<sim::Room> room = sim::GenerateRoom(seed, GeneratorOptionsOf(args, i));
    if (room) room = sim::DrawRealism(*sim::RoomRealismFromName(args.realism), seed, *room);  // as gen-room does
    if (room) r.walls = static_cast<int>(room->corners.size());  // with the features' walls
    if (!room) {  // rare with many walls: the seed has no such room; the run goes on without it
      bar.Finish();
      r.name = fmt::format("generated-{}-{}", seed, r.walls);
      r.run.seed = seed;
      r.not_generated = room.error();
      std::cout << fmt::format("room {}/{} {}: {}\n", i + 1, args.rooms, r.name, Outcome(r));
      rooms->push_back(std::move(r));
      continue;
    }
    r.name = room->name;
    r.file = (fs::path(args.out) / "rooms" / (room->name + ".json")).string();
    if (const auto written = io::WriteRoomFile(r.file, *room); !written) return Fail(kExitJobFailed, written.error());
    const auto started = std::chrono::steady_clock::now();
    Unit own;
    if (per_room) {
      const std::string dir = (fs::path(args.out) / "units" / fmt::format("unit-{}", seed)).string();
      fs::create_directories(dir, ec);
      sim::Hardware hardware = sim::DrawHardware(seed);
      if (const auto w = io::WriteHardwareFile((fs::path(dir) / "hardware.json").string(), hardware); !w)
        return Fail(kExitJobFailed, w.error());
      r.unit = dir;
      // Each unit measured by its own hand: its own tape readings and drift run (the seed's).
      if (const int code = RunQuietly(true, [&] { return calibrate(hardware, "", dir, TapeErrorFor(""), &own, seed); });
          code != kExitOk)
        return code;
    }
    const Unit& unit = per_room ? own : shared;
    r.mopboard_depth = args.mopboard_depth;
    if (args.mopboard_ruler) r.mopboard_depth = {RulerReadingCm(room->mopboard_depth_cm, seed), kRulerSigmaCm};
    r.run = SurveyOnce(*room, seed, unit.hardware, unit.rig, *unit.perception, unit.views, *unit.renderer, {},
                       r.mopboard_depth);  // as `omnihouse survey` does
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (r.run.closed) r.missed = eval::MissedTargets(r.run.joint);
    bar.Finish();
    std::cout << fmt::format("room {}/{} {} ({} walls, {} cycles, {:.1f} s): {}\n", i + 1, args.rooms, r.name, r.walls,
                             r.run.cycles, r.seconds,
                             r.run.closed ? fmt::format("joint mean {} %, worst {} %, perimeter {:+.3f} %; {}",
                                                        Percent(r.run.joint.mean_abs_error_percent),
                                                        Percent(r.run.joint.max_abs_error_percent),
                                                        r.run.joint.perimeter_error_percent, Outcome(r))
                                          : Outcome(r))
              << std::flush;  // a line per room as it ends, also into a file
    rooms->push_back(std::move(r));
  }
  const std::string md = Table(args, *rooms);
  std::cout << "\n" << md;
  *table_path = (fs::path(args.out) / "stress.md").string();
  if (const std::string e = io::WriteTextFile(*table_path, md); !e.empty()) return Fail(kExitJobFailed, e);
  std::cout << "Written to " << *table_path << "; each room's file is in " << (fs::path(args.out) / "rooms").string()
            << (per_room ? fmt::format(" (survey one again with omnihouse survey --room FILE --seed S --hardware "
                                       "{0}/unit-S/hardware.json --rig {0}/unit-S/rig-calibrated.json).\n",
                                       (fs::path(args.out) / "units").string())
                         : fmt::format(" (survey one again with omnihouse survey --room FILE --seed S{} --rig {}).\n",
                                       args.hardware.empty() ? "" : " --hardware " + args.hardware,
                                       args.rig.empty() ? (fs::path(args.out) / "rig-calibrated.json").string() : args.rig));
  const bool all = std::all_of(rooms->begin(), rooms->end(),
                               [](const RoomRun& r) { return !r.not_generated.empty() || MetEveryTarget(r); });
  if (!all) return Fail(kExitJobFailed, "not every room met every target (see the table)");
  return kExitOk;
}

}  // namespace

void AddStressCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<StressArgs>();
  CLI::App* cmd = app.add_subcommand("stress", "Survey many generated rooms and check each against the accuracy targets");
  cmd->add_option("--rooms", args->rooms, "Number of rooms")->capture_default_str()->check(CLI::Range(1, 10000));
  cmd->add_option("--min-walls", args->min_walls, "Fewest walls, even")->capture_default_str()->check(CLI::Range(4, 16));
  cmd->add_option("--max-walls", args->max_walls, "Most walls, even (room i has min + 2 i walls, round and round)")
      ->capture_default_str()
      ->check(CLI::Range(4, 16));
  AddHardwareOption(cmd, args->hardware)
      ->description("The simulated unit: a hardware file, \"default\", \"ideal\", or \"per-room\" (room i a unit of its own, "
                    "gen-hardware --seed S, calibrated as a survey calibrates it, in OUT/units/)");
  cmd->add_option("--seed", args->seed, "Seed of the first room (room i uses seed + i, for the room and its survey)")
      ->capture_default_str();
  cmd->add_option("--rig", args->rig, "Calibrated rig file; default: calibrate from the rendered scene first")
      ->check(CLI::ExistingFile);
  cmd->add_option("--realism", args->realism,
                  "Each room's look as gen-room --realism draws it from the room's seed: plain or varied")
      ->check(CLI::IsMember({"plain", "varied"}))
      ->capture_default_str();
  AddDetectorOption(cmd, args->detector);
  AddMopboardDepthOptions(cmd, args->mopboard_depth);
  cmd->add_flag("--mopboard-depth-ruler", args->mopboard_ruler,
                "Instead of one --mopboard-depth for every room, each room's own as a person reads it with a ruler "
                "(its true depth off by a 1 mm RMS error from the room's seed, to the nearest mm; sigma 0.1 cm)")
      ->excludes("--mopboard-depth")
      ->excludes("--mopboard-depth-sigma");
  // The short-wall features, as gen-room takes them (each adds walls to the room's count).
  auto* breasts = cmd->add_option("--chimney-breasts", args->chimney_breasts, "Chimney breasts in every room, as gen-room's, 0..8")
                      ->check(CLI::Range(0, 8));
  auto* niches = cmd->add_option("--niches", args->niches, "Niches in every room, as gen-room's, 0..8")->check(CLI::Range(0, 8));
  auto* jogs = cmd->add_option("--jogs", args->jogs, "Jogs in every room, as gen-room's, 0..8")->check(CLI::Range(0, 8));
  auto* pillars = cmd->add_option("--pillars", args->pillars, "Pillars in every room, as gen-room's, 0..8")->check(CLI::Range(0, 8));
  auto* corridor = cmd->add_flag("--corridor", args->corridor, "A corridor out of one wall in every room, as gen-room's");
  cmd->add_flag("--short-walls", args->short_walls,
                "One short-wall feature per room, in turn: a jog, a chimney breast, a niche, a pillar, a corridor "
                "(issue 13 §5: walls from 20 cm, passages from 80 cm)")
      ->excludes(breasts)
      ->excludes(niches)
      ->excludes(jogs)
      ->excludes(pillars)
      ->excludes(corridor);
  cmd->add_option("--out", args->out, "Output folder: stress.md and rooms/")->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "Print nothing but errors (the table is still written)");
  cmd->add_flag("--json", args->json, "Print one JSON summary on stdout instead of the table");
  cmd->footer(
      "Exit code 0 when every room met every target, 1 when one did not (the table says which and why).\n"
      "Example:\n"
      "  omnihouse stress --rooms 20 --min-walls 4 --max-walls 12 --seed 100");
  cmd->callback([args, &exit_code] {
    std::vector<RoomRun> rooms;
    std::string table;
    exit_code = RunQuietly(args->quiet || args->json, [&] { return Execute(*args, &rooms, &table); });
    if (args->json) std::cout << SummaryJson(*args, rooms, table, exit_code).dump(2) << "\n";
  });
}

}  // namespace omnihouse::cli
