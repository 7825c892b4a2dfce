// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "omnihouse/robot/omni_camera_pair.h"
#include "omnihouse/sim/renderer.h"
#include "omnihouse/sim/room.h"
#include "omnihouse/sim/simulated_vehicle.h"

namespace omnihouse::sim {

struct SimulatedCameraPairOptions {
  double frame_period_s = 1.0;    // time between captures, for the timestamps, > 0
  double drop_probability = 0.0;  // chance that a capture fails (a lost frame), in [0, 1]
  std::uint64_t seed = 1;         // noise of capture k is seeded by seed + k; drops by seed

  std::string Check() const;
};

// The rig's two cameras on the simulated vehicle: each capture renders the room from the
// vehicle's true pose (which only the simulator knows) with fresh sensor noise.
class SimulatedCameraPair : public robot::OmniCameraPair {
 public:
  // The renderer, room and vehicle must outlive this object. Precondition: options.Check() empty.
  SimulatedCameraPair(const Renderer& renderer, const Room& room, const SimulatedVehicle& vehicle,
                      const SimulatedCameraPairOptions& options = {});

  std::optional<robot::ImagePair> Capture() override;
  int captures() const { return captures_; }

 private:
  const Renderer& renderer_;
  const Room& room_;
  const SimulatedVehicle& vehicle_;
  SimulatedCameraPairOptions options_;
  int captures_ = 0;
};

}  // namespace omnihouse::sim
