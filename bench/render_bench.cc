// SPDX-License-Identifier: MIT
// Image pairs per second of the simulated cameras (issue 3 §6: >= 20 at 640 x 480, 4 samples per
// pixel, on 2 cores) for the shared rooms and for generated rooms of 4 to 24 walls, side by side;
// and (issue 12 §5: >= 10 pairs/s, colour, 4 samples per pixel, 2 cores) a furnished 12-wall room
// with textures, a glossy floor, daylight, the sun and lamps, at 2 threads and at 1.
// Wall time, not CPU time: the renderer runs on every core. The one-off ray-bundle set-up is
// timed separately.
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <numbers>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "omnihouse/camera/rig.h"
#include "omnihouse/geometry/polygon.h"
#include "omnihouse/geometry/pose2.h"
#include "omnihouse/io/room_file.h"
#include "omnihouse/sim/renderer.h"
#include "omnihouse/sim/room_generator.h"

namespace omnihouse::sim {
namespace {


// A shared room (../shared/rooms/NAME.json), read as the simulator reads it.
Room SharedRoom(const std::string& name) {
  const std::string path = std::string(OMNIHOUSE_SHARED_DIR) + "/rooms/" + name + ".json";
  auto room = io::ReadRoomFile(path);
  if (!room) {
    std::fprintf(stderr, "render_bench: %s\n", room.error().c_str());
    std::exit(2);
  }
  return *room;
}

// A generated room of that many walls (the same generator as `omnihouse gen-room`).
Room GeneratedRoom(int walls) {
  RoomGeneratorOptions options;
  options.walls = walls;
  auto room = GenerateRoom(2026, options);
  if (!room) {
    std::fprintf(stderr, "render_bench: %s\n", room.error().c_str());
    std::exit(2);
  }
  return *room;
}

// GeneratedRoom(12) furnished as a lived-in room: oak planks with some gloss, plaster walls, white
// skirting 12 cm high and 1.5 cm proud, every window in daylight with the sun coming in, two lamps,
// and up to six boxes (sofas, cabinets, tables on legs) wherever 60 cm clear of the walls and the
// start.
Room FurnishedRoom() {
  Room room = GeneratedRoom(12);
  room.materials.floor = Material(Eigen::Vector3d(0.42, 0.28, 0.16));
  room.materials.floor.texture = Texture::kPlanks;
  room.materials.floor.contrast = 0.5;
  room.materials.floor.gloss = 0.4;
  room.materials.wall = Material(Eigen::Vector3d(0.82, 0.8, 0.74));
  room.materials.wall.texture = Texture::kPlaster;
  room.materials.wall.contrast = 0.15;
  room.materials.mopboard = Material(Eigen::Vector3d(0.85, 0.85, 0.82));
  room.mopboard_height_cm = 12;
  room.mopboard_depth_cm = 1.5;
  for (Opening& o : room.openings)
    if (o.type == Opening::Type::kWindow) o.daylight = 3.0;
  room.sun = Sun{0.7, 0.6, 15.0};
  const Eigen::AlignedBox2d bounds = geometry::BoundingBox(room.corners);
  const Eigen::Vector2d lo = bounds.min(), hi = bounds.max();
  const Eigen::Vector2d start(room.start.x_cm, room.start.y_cm);
  int placed = 0;
  for (int j = 1; j < 8 && placed < 6; ++j)
    for (int i = 1; i < 8 && placed < 6; ++i) {
      const Eigen::Vector2d p = lo + Eigen::Vector2d(i / 8.0 * (hi - lo).x(), j / 8.0 * (hi - lo).y());
      if (!geometry::EvenOddInside(p, room.corners) || geometry::DistanceToBoundary(p, room.corners) < 110 ||
          (p - start).norm() < 150)
        continue;
      Furniture f;
      f.x_cm = p.x(), f.y_cm = p.y(), f.width_cm = 100, f.depth_cm = 60, f.height_cm = placed % 2 ? 75 : 45;
      f.heading_rad = 0.3 * placed;
      f.material = Material(Eigen::Vector3d(0.2 + 0.1 * placed, 0.25, 0.4 - 0.05 * placed));
      if (placed % 2) f.legs = Furniture::Legs{70, 5};
      room.furniture.push_back(f);
      if (room.lights.size() < 2) room.lights.push_back(RoomLight{{p.x(), p.y(), room.ceiling_height_cm - 30}, 2.0});
      ++placed;
    }
  if (const auto problem = ValidateRoom(room)) {
    std::fprintf(stderr, "render_bench: the furnished room: %s: %s\n", problem->field.c_str(), problem->message.c_str());
    std::exit(2);
  }
  return room;
}

const Renderer& SharedRenderer() {
  static const Renderer renderer(DefaultHardware(), RenderOptions{});
  return renderer;
}

// Renders `room` from its start pose for the benchmark's iterations: pairs per second (wall), CPU
// per pair summed over threads, and the rate two otherwise idle cores would give (the wall rate
// drops when other work shares the machine).
void TimePairs(benchmark::State& state, const Renderer& renderer, const Room& room) {
  const geometry::Pose2 pose = geometry::GcsFromVehicle(room.start.x_cm, room.start.y_cm, room.start.heading_rad);
  std::uint64_t seed = 1;
  const std::clock_t cpu_start = std::clock();  // the process's CPU time, all threads
  for (auto _ : state) {
    RenderedPair pair = renderer.Render(room, pose, seed++);
    benchmark::DoNotOptimize(pair.lower.data);
    benchmark::DoNotOptimize(pair.upper.data);
  }
  const double cpu_ms = 1e3 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC / state.iterations();
  state.counters["pairs_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_ms_per_pair"] = cpu_ms;
  state.counters["pairs_per_s_2_idle_cores"] = 2e3 / cpu_ms;
  state.counters["walls"] = room.wall_count();
}

void BM_RenderPair(benchmark::State& state, Room room) { TimePairs(state, SharedRenderer(), room); }

// The furnished room at `threads` render threads (a renderer of its own).
void BM_RenderFurnishedPair(benchmark::State& state, int threads) {
  RenderOptions options;
  options.threads = threads;
  const Room room = FurnishedRoom();
  TimePairs(state, Renderer(DefaultHardware(), options), room);
  state.counters["furniture"] = static_cast<double>(room.furniture.size());
}

void BM_RendererSetUp(benchmark::State& state) {
  const Hardware unit = DefaultHardware();
  for (auto _ : state) {
    Renderer renderer(unit, RenderOptions{});
    benchmark::DoNotOptimize(&renderer);
  }
}

BENCHMARK_CAPTURE(BM_RenderPair, box, SharedRoom("box"))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_RenderPair, l_room, SharedRoom("l-room"))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_RenderPair, thesis_lab, SharedRoom("thesis-lab"))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_RenderPair, walls_4, GeneratedRoom(4))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_RenderPair, walls_8, GeneratedRoom(8))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_RenderPair, walls_16, GeneratedRoom(16))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_RenderPair, walls_24, GeneratedRoom(24))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_RenderFurnishedPair, walls_12_furnished_2_threads, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_RenderFurnishedPair, walls_12_furnished_1_thread, 1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RendererSetUp)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
}  // namespace omnihouse::sim
