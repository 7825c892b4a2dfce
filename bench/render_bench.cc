// SPDX-License-Identifier: MIT
// Image pairs per second of the simulated cameras (issue 3 §6: >= 20 at 640 x 480, 4 samples per
// pixel, on 2 cores) for the shared rooms and for generated rooms of 4 to 24 walls, side by side.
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

const Renderer& SharedRenderer() {
  static const Renderer renderer(DefaultHardware(), RenderOptions{});
  return renderer;
}

void BM_RenderPair(benchmark::State& state, Room room) {
  const Renderer& renderer = SharedRenderer();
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
  // CPU per pair summed over threads, and the rate two otherwise idle cores would give: the wall
  // rate drops when other work shares the machine.
  state.counters["cpu_ms_per_pair"] = cpu_ms;
  state.counters["pairs_per_s_2_idle_cores"] = 2e3 / cpu_ms;
  state.counters["walls"] = room.wall_count();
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
BENCHMARK(BM_RendererSetUp)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
}  // namespace omnihouse::sim
