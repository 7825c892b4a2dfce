// SPDX-License-Identifier: MIT
#include "omnihouse/cli/gen_room_command.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <spdlog/fmt/fmt.h>

#include "omnihouse/cli/exit_codes.h"
#include "omnihouse/geometry/polygon.h"
#include "omnihouse/cli/output_paths.h"
#include "omnihouse/io/room_file.h"
#include "omnihouse/sim/room_generator.h"
#include "omnihouse/sim/room_realism.h"

namespace omnihouse::cli {
namespace {

namespace fs = std::filesystem;
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

struct GenRoomArgs {
  unsigned seed = 0;
  // Rooms the survey can drive round, unless the flags say otherwise (docs/simulator.md).
  sim::RoomGeneratorOptions options = sim::SurveyableRoomOptions(8);
  std::string realism = "plain";
  std::string out;
};

int Fail(int code, const std::string& message) {
  std::cerr << "omnihouse gen-room: " << message << "\n";
  return code;
}

std::string Plural(int n, const char* one, const char* many) { return fmt::format("{} {}", n, n == 1 ? one : many); }

int Run(const GenRoomArgs& args) {
  // Option values CLI11 cannot check alone (even wall counts, cross-field ranges) are usage errors.
  if (std::string problem = args.options.Check(); !problem.empty()) {
    // Name the flag the user typed for the options this command exposes.
    for (const auto& [field, flag] : {std::pair{"walls:", "--walls"}, std::pair{"min_wall_cm:", "--min-wall"},
                                      std::pair{"max_wall_cm:", "--max-wall"}, std::pair{"min_clearance_cm:", "--min-clearance"},
                                      std::pair{"chimney_breasts:", "--chimney-breasts"}, std::pair{"niches:", "--niches"},
                                      std::pair{"jogs:", "--jogs"}, std::pair{"pillars:", "--pillars"}})
      if (problem.rfind(field, 0) == 0) problem = std::string(flag) + problem.substr(std::string(field).size() - 1);
    return Fail(kExitBadInput, problem);
  }
  if (const auto problem = OutputFileProblem(args.out)) return Fail(kExitBadInput, *problem);
  const Result<sim::Room> generated = sim::GenerateRoom(args.seed, args.options);
  if (!generated) return Fail(kExitJobFailed, generated.error());
  const sim::RoomRealism realism = *sim::RoomRealismFromName(args.realism);  // CLI11 checked the name
  sim::RoomRealismOptions realism_options;
  realism_options.footprint = args.options.footprint;
  const Result<sim::Room> room = sim::DrawRealism(realism, args.seed, *generated, realism_options);
  if (!room) return Fail(kExitJobFailed, room.error());
  if (const auto written = io::WriteRoomFile(args.out, *room, args.options.footprint); !written)
    return Fail(kExitJobFailed, written.error());

  double perimeter = 0.0, shortest = 1e300, longest = 0.0;
  for (int k = 0; k < room->wall_count(); ++k) {
    const double length = room->WallLength(k);
    perimeter += length;
    shortest = std::min(shortest, length);
    longest = std::max(longest, length);
  }
  int doors = 0, windows = 0;
  for (const sim::Opening& o : room->openings) (o.type == sim::Opening::Type::kDoor ? doors : windows)++;
  std::cout << fmt::format("Room {} written to {}\n", room->name, fs::absolute(args.out).lexically_normal().string())
            << fmt::format("  walls:      {} ({:.0f} to {:.0f} cm)\n", room->wall_count(), shortest, longest)
            << fmt::format("  perimeter:  {:.0f} cm\n", perimeter)
            << fmt::format("  area:       {:.2f} m^2\n", geometry::SignedArea(room->corners) / 1e4)
            << fmt::format("  ceiling:    {:.0f} cm\n", room->ceiling_height_cm)
            << fmt::format("  openings:   {}, {}\n", Plural(doors, "door", "doors"), Plural(windows, "window", "windows"))
            << fmt::format("  start:      ({:.0f}, {:.0f}) cm, heading {:.0f} deg, wall 0 on the left\n",
                           room->start.x_cm, room->start.y_cm, room->start.heading_rad * kRadToDeg);
  if (!room->furniture.empty()) std::cout << fmt::format("  pillars:    {}\n", room->furniture.size());
  if (realism == sim::RoomRealism::kVaried) {
    int open = 0, framed = 0;
    bool day = false;
    for (const sim::Opening& o : room->openings) {
      open += o.open_deg > 0;
      framed += o.frame.has_value();
      day |= o.daylight && *o.daylight > 0;
    }
    std::cout << fmt::format("  look:       {} floor, {} walls; mopboard {:g} cm high, {:g} cm proud; {} of {} framed, "
                             "{} open; {}{}; {}\n",
                             sim::TextureName(room->materials.floor.texture), sim::TextureName(room->materials.wall.texture),
                             room->mopboard_height_cm, room->mopboard_depth_cm, framed, room->openings.size(),
                             Plural(open, "door", "doors"), windows == 0 ? "no windows" : day ? "day" : "night",
                             room->sun ? ", sun" : "",
                             room->lights.empty() ? "default ceiling lights" : Plural(static_cast<int>(room->lights.size()), "lamp", "lamps"));
  }
  return kExitOk;
}

}  // namespace

void AddGenRoomCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<GenRoomArgs>();
  sim::RoomGeneratorOptions& o = args->options;
  CLI::App* cmd = app.add_subcommand("gen-room", "Generate a random valid rectilinear room file (omnihouse.room/2)");
  // --seed and --out are checked in the callback rather than with ->required(), so that an unknown
  // argument is named first.
  auto* seed = cmd->add_option("--seed", args->seed, "Random seed: the same seed and options give the same room");
  cmd->add_option("--walls", o.walls, "Number of walls, even, 4..24 (up to 16 within the default 8 m; more need --max-wall)")
      ->capture_default_str();
  auto* min_wall = cmd->add_option("--min-wall", o.min_wall_cm, "Shortest wall, cm")->capture_default_str();
  cmd->add_option("--max-wall", o.max_wall_cm, "Longest wall, cm (and the largest extent of the room)")
      ->capture_default_str();
  auto* clearance = cmd->add_option("--min-clearance", o.min_clearance_cm,
                                    "Least distance from a corner to the walls it does not touch, cm (at most --min-wall)")
                        ->capture_default_str();
  cmd->add_option("--realism", args->realism,
                  "plain: grey matte surfaces, a flush 8 cm mopboard, closed doors (the rooms so far); varied: materials, "
                  "mopboard, frames, open doors, day or night, sun and lamps drawn as ordinary homes have them, from the seed")
      ->check(CLI::IsMember({"plain", "varied"}))
      ->capture_default_str();
  cmd->add_option("--chimney-breasts", o.chimney_breasts, "Chimney breasts: protrusions 20-60 cm deep, 80-160 cm wide, 0..8")
      ->capture_default_str();
  cmd->add_option("--niches", o.niches, "Niches: recesses 20-60 cm deep, 40-120 cm wide, 0..8")->capture_default_str();
  cmd->add_option("--jogs", o.jogs, "Jogs: steps of 20-60 cm in a wall, 0..8")->capture_default_str();
  cmd->add_option("--pillars", o.pillars, "Pillars: free-standing 30-50 cm square columns, floor to ceiling, 0..8")
      ->capture_default_str();
  cmd->add_flag("--corridor", o.corridor, "An arm 80-120 cm wide and 200-400 cm long out of one wall");
  cmd->add_option("--out", args->out, "Output room file (JSON)");
  cmd->footer(
      "Doors (80-95 cm wide, 200-210 cm high) and windows are put on random walls; the start pose is\n"
      "beside wall 0 with the wall on the robot's left, 45 cm from it. The defaults make rooms the survey\n"
      "can drive round (walls and clearances of 150 cm or more, docs/simulator.md); the short-wall features\n"
      "(--chimney-breasts, --niches, --jogs, --pillars, --corridor) deliberately are not, and add walls to --walls.\n"
      "--realism varied keeps the room's shape and openings and draws its look from the same seed.\n"
      "Example:\n"
      "  omnihouse gen-room --seed 7 --walls 12 --out room.json\n"
      "  omnihouse gen-room --seed 7 --walls 8 --realism varied --chimney-breasts 1 --niches 2 --out home.json");
  cmd->callback([args, seed, min_wall, clearance, &exit_code] {
    if (seed->count() == 0) throw CLI::RequiredError("--seed");
    // A shorter --min-wall alone brings the clearance down with it (it may not exceed the shortest wall).
    if (min_wall->count() > 0 && clearance->count() == 0)
      args->options.min_clearance_cm = std::min(args->options.min_clearance_cm, args->options.min_wall_cm);
    if (args->out.empty()) throw CLI::RequiredError("--out");
    exit_code = Run(*args);
  });
}

}  // namespace omnihouse::cli
