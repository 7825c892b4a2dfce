// SPDX-License-Identifier: MIT
// Issue 4 §6: the perception of one 640 x 480 lower image, single-threaded (target <= 2 ms for the
// improved Perception::Locate): (a) Alg. 4.1 as written (thesis mode, T = 120) alone, (b) Alg. 4.1
// + Alg. 4.2 as written (nearest-entry look-up (4.18)), (c) the improved Perception::Locate
// (Otsu in the annulus, sub-pixel, interpolating look-up). A few images are rendered once in
// set-up (the rig calibrated from the rendered scene, as the CLI does) and cycled through.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

#include "omnihouse/camera/rig.h"
#include "omnihouse/geometry/pose2.h"
#include "omnihouse/navigation/perception.h"
#include "omnihouse/sim/renderer.h"
#include "omnihouse/testing/calibrated_rig.h"
#include "omnihouse/testing/shared_rooms.h"

namespace omnihouse::navigation {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Fixture {
  testing::CalibratedRig cal;
  std::vector<cv::Mat> images;
  std::vector<geometry::Pose2> poses;
  std::unique_ptr<Perception> improved, thesis;
  vision::MopboardDetectorOptions thesis_detector;

  Fixture() {
    const auto calibrated = testing::CalibrateRigFromScene(sim::DefaultHardware());
    if (!calibrated) {
      std::fprintf(stderr, "perception_bench: calibration from the rendered scene failed\n");
      std::exit(2);
    }
    cal = *calibrated;
    const sim::Renderer renderer(sim::DefaultHardware(), sim::RenderOptions{});
    struct P {
      sim::Room room;
      Eigen::Vector2d mast;
      double heading_deg;
    };
    const P ps[] = {{testing::SharedBox(), {200, 80}, 180},
                    {testing::SharedLRoom(), {300, 170}, 0},
                    {testing::SharedThesisLab(), {80, 350}, 90},
                    {testing::SharedBox(), {200, 50}, 180}};
    for (const P& p : ps) {
      const double h = p.heading_deg * kDeg;
      const Eigen::Vector2d v = p.mast - sim::DefaultHardware().l_bias_cm * Eigen::Vector2d(std::cos(h), std::sin(h));
      poses.push_back(geometry::GcsFromVehicle(v.x(), v.y(), h));
      images.push_back(renderer.Render(p.room, poses.back()).lower);
    }
    cv::setNumThreads(1);  // after the set-up's rendering: the timed work runs on one thread
    improved = std::make_unique<Perception>(cal.lower_table, cal.rig, BodyBox{}, PerceptionOptions{});
    PerceptionOptions t;
    t.lookup = camera::LookupMethod::kNearestEntry;
    thesis = std::make_unique<Perception>(cal.lower_table, cal.rig, BodyBox{}, t);
    thesis_detector = improved->detector_options();
    thesis_detector.thesis_mode = true;
    thesis_detector.threshold = 120;
  }
};

const Fixture& Shared() {
  static const Fixture fixture;
  return fixture;
}

void BM_ThesisAlg41Detection(benchmark::State& state) {
  const Fixture& f = Shared();
  size_t k = 0, edges = 0;
  for (auto _ : state) {
    const auto e = vision::DetectMopboardEdges(f.images[k++ % f.images.size()], f.thesis->center_px(), f.thesis_detector);
    edges += e.size();
    benchmark::DoNotOptimize(e.data());
  }
  state.counters["edges"] = static_cast<double>(edges) / state.iterations();
}

void BM_ThesisAlg41And42(benchmark::State& state) {
  const Fixture& f = Shared();
  size_t k = 0, points = 0;
  for (auto _ : state) {
    const size_t i = k++ % f.images.size();
    const auto p = f.thesis->LocateEdges(
        vision::DetectMopboardEdges(f.images[i], f.thesis->center_px(), f.thesis_detector), f.poses[i]);
    points += p.size();
    benchmark::DoNotOptimize(p.data());
  }
  state.counters["points"] = static_cast<double>(points) / state.iterations();
}

void BM_ImprovedPerceptionLocate(benchmark::State& state) {
  const Fixture& f = Shared();
  size_t k = 0, points = 0;
  for (auto _ : state) {
    const size_t i = k++ % f.images.size();
    const auto p = f.improved->Locate(f.images[i], f.poses[i]);
    points += p.size();
    benchmark::DoNotOptimize(p.data());
  }
  state.counters["points"] = static_cast<double>(points) / state.iterations();
}

// Parts of (c), to see where its time goes: the improved detection alone, and Alg. 4.2 alone
// (interpolating look-up) on its edges.
void BM_ImprovedDetectionOnly(benchmark::State& state) {
  const Fixture& f = Shared();
  size_t k = 0;
  for (auto _ : state) {
    const auto e = vision::DetectMopboardEdges(f.images[k++ % f.images.size()], f.improved->center_px(),
                                               f.improved->detector_options());
    benchmark::DoNotOptimize(e.data());
  }
}

void BM_ImprovedLocateEdgesOnly(benchmark::State& state) {
  const Fixture& f = Shared();
  std::vector<std::vector<vision::EdgePoint>> edges;
  for (const cv::Mat& image : f.images)
    edges.push_back(vision::DetectMopboardEdges(image, f.improved->center_px(), f.improved->detector_options()));
  size_t k = 0;
  for (auto _ : state) {
    const size_t i = k++ % f.images.size();
    const auto p = f.improved->LocateEdges(edges[i], f.poses[i]);
    benchmark::DoNotOptimize(p.data());
  }
}

BENCHMARK(BM_ThesisAlg41Detection)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ThesisAlg41And42)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ImprovedPerceptionLocate)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ImprovedDetectionOnly)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ImprovedLocateEdgesOnly)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace omnihouse::navigation
