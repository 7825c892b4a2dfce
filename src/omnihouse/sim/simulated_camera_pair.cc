// SPDX-License-Identifier: MIT
#include "omnihouse/sim/simulated_camera_pair.h"

#include <cmath>
#include <random>

namespace omnihouse::sim {

std::string SimulatedCameraPairOptions::Check() const {
  if (!(std::isfinite(frame_period_s) && frame_period_s > 0)) return "frame_period_s must be positive";
  if (!(drop_probability >= 0.0 && drop_probability <= 1.0)) return "drop_probability must be in [0, 1]";
  return {};
}

SimulatedCameraPair::SimulatedCameraPair(const Renderer& renderer, const Room& room, const SimulatedVehicle& vehicle,
                                         const SimulatedCameraPairOptions& options)
    : renderer_(renderer), room_(room), vehicle_(vehicle), options_(options) {}

std::optional<robot::ImagePair> SimulatedCameraPair::Capture() {
  const int k = captures_++;
  if (options_.drop_probability > 0.0) {
    // One draw per capture from its own stream, so that a drop does not shift later noise.
    std::mt19937_64 rng(options_.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(k));
    if (static_cast<double>(rng() >> 11) * 0x1.0p-53 < options_.drop_probability) return std::nullopt;
  }
  RenderedPair pair = renderer_.Render(room_, vehicle_.TruePose(), options_.seed + static_cast<std::uint64_t>(k));
  return robot::ImagePair{std::move(pair.lower), std::move(pair.upper), k * options_.frame_period_s};
}

}  // namespace omnihouse::sim
