// SPDX-License-Identifier: MIT
// Issue 5 §5: the floor-layout optimizers on 8, 32 and 200 walls, and how their cost grows. The
// rooms are crenellated rectangles (a wall with k square teeth: 4k + 4 walls, teeth 100 cm wide
// and 60 cm deep); the observations are synthetic, as a survey following the walls at 75 cm would
// make them: a stop every 30 cm, each with the floor points within 1.2 m of it (every 2 cm along
// the walls, 0.5 cm noise), the stops' poses off by up to 2 cm and 0.5 degrees, the motions between
// them exact. Target: the 200-wall joint refinement within 2 s.
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "omnihouse/geometry/polygon.h"
#include "omnihouse/layout/floor_layout.h"
#include "omnihouse/layout/joint_layout.h"

namespace omnihouse::layout {
namespace {

using Eigen::Vector2d;
constexpr double kDeg = std::numbers::pi / 180.0;

std::vector<Vector2d> Crenellated(int walls) {
  const int teeth = (walls - 4) / 4;
  const double s = 100.0, depth = 60.0, width = (2 * teeth + 1) * s, height = 400.0;
  std::vector<Vector2d> c = {{0, 0}, {width, 0}, {width, height}};
  for (int j = 1; j <= teeth; ++j) {
    const double x1 = width - (2 * j - 1) * s, x2 = width - 2 * j * s;
    c.insert(c.end(), {{x1, height}, {x1, height + depth}, {x2, height + depth}, {x2, height}});
  }
  c.push_back({0, height});
  return c;
}

struct Problem {
  std::vector<std::vector<Vector2d>> walls;  // counter-clockwise, noisy points
  std::vector<Stop> stops;
  std::vector<Motion> motions;
  FloorLayout preliminary;
};

Problem Make(int n_walls) {
  std::mt19937 rng(n_walls);
  std::normal_distribution<double> noise(0.0, 0.5);
  std::uniform_real_distribution<double> off(-1.0, 1.0);
  const std::vector<Vector2d> c = Crenellated(n_walls);
  const int n = static_cast<int>(c.size());
  std::vector<std::vector<Vector2d>> truth(n);
  Problem p;
  p.walls.resize(n);
  for (int k = 0; k < n; ++k) {
    const Vector2d a = c[k], b = c[(k + 1) % n], d = (b - a).normalized(), normal(-d.y(), d.x());
    for (double t = 2.0; t < (b - a).norm() - 2.0; t += 2.0) {
      truth[k].push_back(a + t * d);
      p.walls[k].push_back(a + t * d + noise(rng) * normal);
    }
  }
  // Stops 75 cm inside each wall (its left normal points into a counter-clockwise room), every 30 cm.
  std::vector<geometry::Pose2> true_poses;
  for (int k = 0; k < n; ++k) {
    const Vector2d a = c[k], b = c[(k + 1) % n], d = (b - a).normalized(), inward(-d.y(), d.x());
    for (double t = 15.0; t < (b - a).norm(); t += 30.0) {
      const Vector2d q = a + t * d + 75.0 * inward;
      if (!geometry::PointInPolygon(q, c) || geometry::DistanceToBoundary(q, c) < 40.0) continue;
      true_poses.push_back(geometry::GcsFromVehicle(q.x(), q.y(), std::atan2(d.y(), d.x())));
    }
  }
  for (size_t s = 0; s < true_poses.size(); ++s) {
    Stop stop;
    const geometry::Pose2 vcs_from_gcs = true_poses[s].Inverse();
    for (const auto& w : truth)
      for (const Vector2d& q : w)
        if ((q - true_poses[s].translation).norm() < 120.0) stop.points_in_vcs.push_back(vcs_from_gcs(q) + Vector2d(noise(rng), noise(rng)));
    stop.pose = true_poses[s];
    if (s > 0) {
      stop.pose.translation += 2.0 * Vector2d(off(rng), off(rng));
      stop.pose.rotation_rad += 0.5 * kDeg * off(rng);
      const geometry::Pose2 rel = true_poses[s - 1].Inverse() * true_poses[s];
      p.motions.push_back(Motion{rel, rel.translation.norm(), std::abs(rel.rotation_rad)});
    }
    p.stops.push_back(std::move(stop));
  }
  p.preliminary = *LayoutFromLines(*ThesisOptimize(p.walls), p.walls, "thesis");
  return p;
}

const Problem& Cached(int walls) {
  static std::map<int, std::unique_ptr<Problem>> cache;
  auto& slot = cache[walls];
  if (!slot) slot = std::make_unique<Problem>(Make(walls));
  return *slot;
}

void BM_ThesisOptimizer(benchmark::State& state) {
  const Problem& p = Cached(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(ThesisOptimize(p.walls));
  state.counters["walls"] = static_cast<double>(p.walls.size());
}

void BM_JointRefinement(benchmark::State& state) {
  const Problem& p = Cached(static_cast<int>(state.range(0)));
  int observations = 0;
  for (auto _ : state) {
    const auto joint = JointRefine(p.preliminary, p.stops, p.motions);
    if (!joint) {
      state.SkipWithError("the joint refinement failed");
      return;
    }
    observations = joint->observations;
  }
  state.counters["walls"] = static_cast<double>(p.walls.size());
  state.counters["stops"] = static_cast<double>(p.stops.size());
  state.counters["points"] = observations;
}

BENCHMARK(BM_ThesisOptimizer)->Arg(8)->Arg(32)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_JointRefinement)->Arg(8)->Arg(32)->Arg(200)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace omnihouse::layout
