// SPDX-License-Identifier: MIT
#include "omnihouse/navigation/drift_calibration.h"

#include <cmath>
#include <map>
#include <sstream>

#include "omnihouse/geometry/frames.h"

namespace omnihouse::navigation {
namespace {

std::string Cm(double d) {
  std::ostringstream out;
  out << d << " cm";
  return out.str();
}

}  // namespace

std::string DriftCalibrationOptions::Check() const {
  if (distances_cm.empty()) return "distances_cm must not be empty";
  for (const double d : distances_cm)
    if (!(d > 0 && d < 1000)) return "distances_cm must be in (0, 1000) cm";
  if (trials < 1) return "trials must be >= 1";
  if (min_wall_points < 2) return "min_wall_points must be >= 2";
  if (std::string e = following.Check(); !e.empty()) return "following: " + e;
  if (std::string e = fit.Check(); !e.empty()) return "fit: " + e;
  if (std::string e = wheels.Check(); !e.empty()) return "wheels: " + e;
  if (!(max_count_error > 0 && max_count_error < 1)) return "max_count_error must be in (0, 1)";
  return {};
}

Result<double> LeftWallDistanceCm(const robot::ImagePair& pair, const Perception& perception,
                                  const DriftCalibrationOptions& options) {
  using R = Result<double>;
  std::vector<Eigen::Vector2d> local;
  for (const FloorPoint& p : perception.LocateLocal(pair.lower)) local.push_back(p.p_in_local);
  const Surroundings around = Survey(local, options.following);
  if (!around.left || !around.distances.left) return R::Error("no wall seen beside the robot on its left");
  int n = 0;
  for (const int k : around.left->segments) n += around.segments[k].size();
  if (n < options.min_wall_points)
    return R::Error("the left wall was seen with " + std::to_string(n) + " points, at least " +
                    std::to_string(options.min_wall_points) + " needed");
  // V in CCS_local: l_bias behind the mast's foot.
  const Eigen::Vector2d v_in_local = -geometry::VcsFromCcsLocal(Eigen::Vector2d::Zero(), perception.rig().options().l_bias_cm);
  const geometry::Line2& line = around.left->line;
  return std::abs(line.SignedDistance(v_in_local)) / std::hypot(line.a, line.b);
}

Result<DriftCalibration> CalibrateDrift(robot::Vehicle& vehicle, robot::OmniCameraPair& cameras,
                                        const Perception& perception, const std::function<void()>& reset,
                                        const DriftCalibrationOptions& options) {
  using R = Result<DriftCalibration>;
  if (std::string e = options.Check(); !e.empty()) return R::Error("drift calibration options: " + e);
  auto measure = [&](const char* when, double d) -> Result<double> {
    const std::optional<robot::ImagePair> pair = cameras.Capture();
    if (!pair) return Result<double>::Error(std::string(when) + " the " + Cm(d) + " move: the cameras gave no image pair");
    Result<double> at = LeftWallDistanceCm(*pair, perception, options);
    if (!at) return Result<double>::Error(std::string(when) + " the " + Cm(d) + " move: " + at.error());
    return at;
  };
  DriftCalibration out;
  std::map<double, std::pair<double, int>> sums;
  for (const double d : options.distances_cm) {
    for (int t = 0; t < options.trials; ++t) {
      reset();
      DriftTrial trial;
      trial.distance_cm = d;
      Result<double> before = measure("before", d);
      if (!before) return R::Error(before.error());
      const robot::WheelTicks start = vehicle.Odometry();
      if (vehicle.MoveForward(d).bumped) return R::Error("the " + Cm(d) + " move touched something");
      const robot::WheelTicks moved = vehicle.Odometry() - start;
      const double counted = 0.5 * (options.wheels.DistanceCm(moved.left) + options.wheels.DistanceCm(moved.right));
      if (!(std::abs(counted - d) <= options.max_count_error * d))
        return R::Error("the encoders counted " + Cm(counted) + " for the " + Cm(d) +
                        " move: check the rig's wheel model (wheel_diameter, encoder_ticks_per_rev)");
      Result<double> after = measure("after", d);
      if (!after) return R::Error(after.error());
      trial.before_cm = *before;
      trial.after_cm = *after;
      out.trials.push_back(trial);
      auto& [sum, count] = sums[d];
      sum += trial.deviation_cm();
      ++count;
    }
  }
  for (const auto& [d, s] : sums) out.table.push_back({d, s.first / s.second});
  const auto fit = odometry::FitDriftCurve(out.table, options.fit);
  if (!fit) return R::Error("the drift curve could not be fitted to the measured deviations");
  out.fit = *fit;
  return out;
}

}  // namespace omnihouse::navigation
