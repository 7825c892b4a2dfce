// SPDX-License-Identifier: MIT
#include "omnihouse/cli/simulated_run.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "omnihouse/layout/survey_house.h"
#include "omnihouse/sim/simulated_camera_pair.h"
#include "omnihouse/sim/simulated_vehicle.h"

namespace omnihouse::cli {

void WorstFigures::Add(const eval::AccuracyReport& a) {
  mean_wall_percent = std::max(mean_wall_percent, a.mean_abs_error_percent.value_or(0.0));
  wall_percent = std::max(wall_percent, a.max_abs_error_percent.value_or(0.0));
  perimeter_percent = std::max(perimeter_percent, std::abs(a.perimeter_error_percent));
  edge_cm = std::max(edge_cm, a.opening_max_abs_edge_error_cm.value_or(0.0));
  ceiling_percent = std::max(ceiling_percent, std::abs(a.ceiling_error_percent.value_or(0.0)));
}

SimulatedRun SurveyOnce(const sim::Room& room, unsigned seed, const sim::Hardware& hardware, const io::RigFile& rig,
                        const navigation::Perception& perception,
                        const std::optional<layout::RigViews>& views, const sim::Renderer& renderer,
                        const navigation::SurveyOptions& survey_options, const layout::MopboardDepth& mopboard_depth) {
  SimulatedRun run;
  run.seed = seed;
  sim::SimulatedVehicleOptions vehicle_options;
  vehicle_options.hardware = hardware.vehicle;
  vehicle_options.seed = seed;
  sim::SimulatedVehicle vehicle(room, vehicle_options);
  sim::SimulatedCameraPairOptions camera_options;
  camera_options.seed = seed;
  sim::SimulatedCameraPair cameras(renderer, room, vehicle, camera_options);
  navigation::SurveyOptions options = survey_options;
  options.odometer = rig.odometer;
  navigation::SurveyLoop loop(perception, options);
  navigation::KeptSurvey kept = navigation::RunSurveyKeepingCycles(loop, vehicle, cameras);
  run.stop = kept.summary.stop;
  run.cycles = static_cast<int>(kept.cycles.size());
  if (run.stop != navigation::StopReason::kBackAtStart) return run;
  const Result<layout::SurveyHouse> built = layout::BuildSurveyHouse(kept.summary.wall_data, kept.cycles, std::move(kept.images),
                                                                     rig.odometer, rig.rig.l_bias_cm, /*refine_jointly=*/true, views,
                                                                     mopboard_depth);
  if (!built) {
    run.problem = built.error();
    return run;
  }
  run.closed = true;
  run.thesis = eval::Evaluate(room, built->thesis);
  run.joint = eval::Evaluate(room, built->layout);
  run.unreliable = built->layout.problems;
  run.notes = built->layout.notes;
  return run;
}

}  // namespace omnihouse::cli
