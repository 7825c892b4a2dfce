// SPDX-License-Identifier: MIT
// Pano-mapping table look-ups: the thesis' nearest entry (4.18) against the interpolating inverse,
// and the exact mirror model they stand in for, over the same pixels.
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "omnihouse/camera/mirror.h"
#include "omnihouse/camera/pano_table.h"

namespace omnihouse::camera {
namespace {

struct Fixture {
  HyperboloidalMirror mirror{MirrorOptions{}};
  PanoTable table;
  std::vector<Eigen::Vector2d> pixels;
  Fixture() {
    // A table sampled from the exact model: the look-up cost does not depend on how the entries
    // were obtained.
    PanoTableOptions options;
    options.min_elevation_rad = mirror.min_elevation_rad();
    options.max_elevation_rad = mirror.max_elevation_rad();
    table = *PanoTable::BuildFromProjection([&](const Ray& r) { return mirror.Project(r); }, options, 640, 480);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> r(mirror.inner_radius_px() + 1, mirror.rim_radius_px() - 1);
    std::uniform_real_distribution<double> az(-3.14159, 3.14159);
    for (int k = 0; k < 4096; ++k) {
      const double rr = r(rng), a = az(rng);
      pixels.push_back(mirror.options().center_px + rr * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
  }
};

const Fixture& Shared() {
  static const Fixture fixture;
  return fixture;
}

void BM_TableInverseInterpolating(benchmark::State& state) {
  const Fixture& f = Shared();
  size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(f.table.Inverse(f.pixels[k++ & 4095]));
}
void BM_TableInverseNearestEntry(benchmark::State& state) {
  const Fixture& f = Shared();
  size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(f.table.Inverse(f.pixels[k++ & 4095], LookupMethod::kNearestEntry));
}
void BM_MirrorUnprojectExact(benchmark::State& state) {
  const Fixture& f = Shared();
  size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(f.mirror.Unproject(f.pixels[k++ & 4095]));
}
BENCHMARK(BM_TableInverseInterpolating);
BENCHMARK(BM_TableInverseNearestEntry);
BENCHMARK(BM_MirrorUnprojectExact);

}  // namespace
}  // namespace omnihouse::camera
