// SPDX-License-Identifier: MIT
#include "omnihouse/cli/render_command.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <spdlog/fmt/fmt.h>

#include "omnihouse/cli/exit_codes.h"
#include "omnihouse/cli/hardware_option.h"
#include "omnihouse/geometry/polygon.h"
#include "omnihouse/geometry/pose2.h"
#include "omnihouse/io/rig_file.h"
#include "omnihouse/io/room_file.h"
#include "omnihouse/sim/renderer.h"

namespace omnihouse::cli {
namespace {

namespace fs = std::filesystem;

struct RenderArgs {
  std::string room;
  std::string hardware;
  double x_cm = 0, y_cm = 0, heading_deg = 0;
  std::string out;
  int samples = 4;
  unsigned seed = 1;
  bool no_noise = false;
};

int Fail(int code, const std::string& message) {
  std::cerr << "omnihouse render: " << message << "\n";
  return code;
}

int Run(const RenderArgs& args) {
  const auto room = io::ReadRoomFile(args.room);
  if (!room) return Fail(kExitBadInput, room.error());
  const Result<sim::Hardware> hardware = LoadHardware(args.hardware);
  if (!hardware) return Fail(kExitBadInput, hardware.error());
  if (!geometry::PointInPolygon({args.x_cm, args.y_cm}, room->corners))
    return Fail(kExitBadInput, fmt::format("--x {} --y {}: the vehicle must stand inside the room \"{}\"", args.x_cm,
                                           args.y_cm, room->name));
  sim::RenderOptions options;
  options.samples_per_pixel = args.samples;
  options.noise = !args.no_noise;
  options.seed = args.seed;
  if (const std::string e = options.Check(); !e.empty()) return Fail(kExitBadInput, "render options: " + e);

  std::error_code ec;
  fs::create_directories(args.out, ec);
  if (ec || !fs::is_directory(args.out, ec)) return Fail(kExitBadInput, "--out " + args.out + ": cannot create the folder");
  const sim::Renderer renderer(*hardware, options);
  const sim::RenderedPair pair = renderer.Render(
      *room, geometry::GcsFromVehicle(args.x_cm, args.y_cm, args.heading_deg * std::numbers::pi / 180.0));
  for (const auto& [name, image] : {std::pair{"lower.png", &pair.lower}, std::pair{"upper.png", &pair.upper}}) {
    const std::string path = (fs::path(args.out) / name).string();
    if (!cv::imwrite(path, *image)) return Fail(kExitJobFailed, "cannot write " + path);
  }
  std::cout << fmt::format("Rendered \"{}\" from ({:.1f}, {:.1f}) cm, heading {:.1f} deg, {} samples per pixel\n",
                           room->name, args.x_cm, args.y_cm, args.heading_deg, args.samples)
            << "Output written to " << fs::absolute(args.out).lexically_normal().string()
            << "/: lower.png (floor and mopboards), upper.png (walls and ceiling)\n";
  return kExitOk;
}

}  // namespace

void AddRenderCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Render the rig's two omni-images at one pose in a room");
  cmd->add_option("--room", args->room, "Room file (omnihouse.room/1 or /2)")->required()->check(CLI::ExistingFile);
  AddHardwareOption(cmd, args->hardware);
  cmd->add_option("--x", args->x_cm, "Vehicle origin V, room frame, cm")->required();
  cmd->add_option("--y", args->y_cm, "Vehicle origin V, room frame, cm")->required();
  cmd->add_option("--heading", args->heading_deg, "Forward direction, degrees counter-clockwise from +x")->required();
  cmd->add_option("--out", args->out, "Output folder for lower.png and upper.png")->required();
  cmd->add_option("--samples", args->samples, "Samples per pixel (anti-aliasing)")->capture_default_str()->check(CLI::Range(1, 256));
  cmd->add_option("--seed", args->seed, "Seed of the sensor noise and the sampling jitter")->capture_default_str();
  cmd->add_flag("--no-noise", args->no_noise, "Leave out the sensor noise");
  cmd->footer("Example:\n  omnihouse render --room ../shared/rooms/box.json --x 300 --y 50 --heading 178 --out out/render");
  cmd->callback([args, &exit_code] { exit_code = Run(*args); });
}

}  // namespace omnihouse::cli
