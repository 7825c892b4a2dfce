// SPDX-License-Identifier: MIT
#include "omnihouse/navigation/drift_calibration.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <utility>
#include <vector>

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
  if (turn_trials < 0) return "turn_trials must be >= 0";
  if (min_wall_points < 2) return "min_wall_points must be >= 2";
  if (std::string e = following.Check(); !e.empty()) return "following: " + e;
  if (std::string e = fit.Check(); !e.empty()) return "fit: " + e;
  if (std::string e = wheels.Check(); !e.empty()) return "wheels: " + e;
  if (!(max_count_error > 0 && max_count_error < 1)) return "max_count_error must be in (0, 1)";
  return {};
}

namespace {

// How far the robot turned left, within a quarter turn, between two sightings of a wall that stood
// still: the wall turns right in the VCS by as much (a line's direction is known up to pi).
double WallTurnRad(double before_direction_rad, double after_direction_rad) {
  return std::remainder(before_direction_rad - after_direction_rad, std::numbers::pi);
}

// The mean of x (non-empty) and the sum of the squared deviations from it.
std::pair<double, double> MeanAndScatter(const std::vector<double>& x) {
  const double n = static_cast<double>(x.size());
  double mean = 0.0, scatter = 0.0;
  for (const double v : x) mean += v / n;
  for (const double v : x) scatter += (v - mean) * (v - mean);
  return {mean, scatter};
}

}  // namespace

double DriftTrial::heading_change_rad() const { return WallTurnRad(before_direction_rad, after_direction_rad); }

std::optional<double> HeadingNoiseDegPerSqrtM(const std::vector<DriftTrial>& trials) {
  std::map<double, std::vector<double>> by_distance;
  for (const DriftTrial& t : trials) by_distance[t.distance_cm].push_back(t.heading_change_rad());
  // Pooled least squares of variance = k^2 (D / 100 cm): sum (n - 1) s^2 over sum (n - 1) D / 100.
  double scatter = 0.0, weight = 0.0;
  for (const auto& [d, changes] : by_distance) {
    if (changes.size() < 2 || !(d > 0)) continue;
    scatter += MeanAndScatter(changes).second;
    weight += static_cast<double>(changes.size() - 1) * d / 100.0;
  }
  if (!(weight > 0)) return std::nullopt;
  return std::sqrt(scatter / weight) * 180.0 / std::numbers::pi;
}

odometry::OdometerNoise WithMeasuredNoise(const DriftCalibration& run, odometry::OdometerNoise noise) {
  if (run.heading_deg_per_sqrt_m) noise.heading_deg_per_sqrt_m = *run.heading_deg_per_sqrt_m;
  if (run.turn_fraction) noise.turn_fraction = *run.turn_fraction;
  if (run.distance_scale_sigma) noise.distance_scale_sigma = *run.distance_scale_sigma;
  if (run.distance_fraction) noise.distance_fraction = *run.distance_fraction;
  if (run.distance_floor_cm) noise.distance_floor_cm = *run.distance_floor_cm;
  return noise;
}

odometry::WheelModel WithMeasuredWheels(const DriftCalibration& run, odometry::WheelModel wheels) {
  if (run.wheel_base_cm) wheels.wheel_base_cm = *run.wheel_base_cm;
  if (run.distance_scale) wheels.distance_scale = *run.distance_scale;
  return wheels;
}

std::optional<ScaleFit> FitDistanceScale(const std::vector<DriftTrial>& trials) {
  double tc = 0.0, cc = 0.0;
  int n = 0;
  std::optional<double> one_length;  // the counted length, while every taped move has it
  bool lengths_differ = false;
  for (const DriftTrial& t : trials) {
    if (!t.taped_cm) continue;
    if (!std::isfinite(*t.taped_cm) || !std::isfinite(t.counted_cm)) return std::nullopt;
    tc += *t.taped_cm * t.counted_cm;
    cc += t.counted_cm * t.counted_cm;
    ++n;
    if (!one_length) one_length = t.counted_cm;
    else if (std::abs(t.counted_cm - *one_length) > 1e-9 * std::abs(*one_length)) lengths_differ = true;
  }
  if (n < 2 || !(cc > 0)) return std::nullopt;
  ScaleFit fit;
  fit.k = tc / cc;
  double rr = 0.0;
  for (const DriftTrial& t : trials)
    if (t.taped_cm) rr += std::pow(*t.taped_cm - fit.k * t.counted_cm, 2);
  // Least squares through the origin: var(k) = s^2 / sum(c^2), s^2 the residuals' variance, at
  // least a reading to the millimetre's (0.03 cm: uniform over 1 mm).
  constexpr double kReadingSigmaCm = 0.03;
  constexpr double kReading2 = kReadingSigmaCm * kReadingSigmaCm;
  fit.sigma = std::sqrt(std::max(rr / (n - 1), kReading2) / cc) / fit.k;
  const double inflate = static_cast<double>(n) / (n - 1);  // the degree of freedom k took
  if (!lengths_differ) {
    // Moves of one length cannot tell a floor from a fraction: all of it is the fraction's, and
    // the floor is not measured.
    fit.fraction = std::sqrt(rr / cc * inflate);
    return fit;
  }
  // Each move's error as (f D)^2 + floor^2: the squared residuals against D^2 and 1 by least
  // squares, each weighted by the inverse square of its model variance (a squared residual
  // scatters as much as its variance: the long moves' would otherwise decide the floor), from
  // equal weights until the estimates settle. Where the best fit has f^2 < 0 or the floor below a
  // millimetre reading's, the better of the two edges (f = 0, or the floor at the reading's).
  struct Squared {
    double d2, r2;  // the move's length and its residual, squared
  };
  std::vector<Squared> moves;
  for (const DriftTrial& t : trials)
    if (t.taped_cm)
      moves.push_back({t.counted_cm * t.counted_cm, inflate * std::pow(*t.taped_cm - fit.k * t.counted_cm, 2)});
  double f2 = 0.0, floor2 = kReading2;
  for (int round = 0; round < 50; ++round) {
    double s_dd = 0.0, s_d = 0.0, s_1 = 0.0, s_rd = 0.0, s_r = 0.0, s_rr = 0.0;
    for (const auto& [d2, r2] : moves) {
      const double w = round == 0 ? 1.0 : 1.0 / std::pow(f2 * d2 + floor2, 2);
      s_dd += w * d2 * d2, s_d += w * d2, s_1 += w, s_rd += w * r2 * d2, s_r += w * r2, s_rr += w * r2 * r2;
    }
    const auto cost = [&](double a, double b) {
      return s_rr - 2.0 * a * s_rd - 2.0 * b * s_r + a * a * s_dd + 2.0 * a * b * s_d + b * b * s_1;
    };
    const double det = s_1 * s_dd - s_d * s_d;
    double a = (s_1 * s_rd - s_d * s_r) / det, b = (s_dd * s_r - s_d * s_rd) / det;
    if (!(a >= 0.0 && b >= kReading2)) {
      const double a_edge = std::max(0.0, (s_rd - kReading2 * s_d) / s_dd);  // the floor at the reading's
      const double b_edge = std::max(kReading2, s_r / s_1);                  // no fraction
      if (cost(a_edge, kReading2) <= cost(0.0, b_edge)) a = a_edge, b = kReading2;
      else a = 0.0, b = b_edge;
    }
    const bool settled = std::abs(a - f2) <= 1e-12 * std::max(a, 1e-12) && std::abs(b - floor2) <= 1e-12 * b;
    f2 = a, floor2 = b;
    if (round > 0 && settled) break;
  }
  fit.fraction = std::sqrt(f2);
  fit.floor_cm = std::sqrt(floor2);
  return fit;
}

void SetTapedDistanceScale(const odometry::WheelModel& wheels, DriftCalibration& run) {
  const std::optional<ScaleFit> scale = FitDistanceScale(run.trials);
  if (!scale) return;
  run.distance_scale = wheels.distance_scale * scale->k;
  run.distance_scale_sigma = scale->sigma;
  run.distance_fraction = scale->fraction;
  run.distance_floor_cm = scale->floor_cm;
}

Result<LeftWallSighting> SightLeftWall(const robot::ImagePair& pair, const Perception& perception,
                                       const DriftCalibrationOptions& options) {
  using R = Result<LeftWallSighting>;
  std::vector<Eigen::Vector2d> local;
  for (const FloorPoint& p : perception.LocateLocal(pair.lower)) local.push_back(p.p_in_local);
  const Surroundings around = Survey(local, options.following);
  if (!around.left || !around.distances.left || around.left->far)
    return R::Error("no wall seen beside the robot on its left");
  int n = 0;
  for (const int k : around.left->segments) n += around.segments[k].size();
  if (n < options.min_wall_points)
    return R::Error("the left wall was seen with " + std::to_string(n) + " points, at least " +
                    std::to_string(options.min_wall_points) + " needed");
  // V in CCS_local: l_bias behind the mast's foot.
  const Eigen::Vector2d v_in_local = -geometry::VcsFromCcsLocal(Eigen::Vector2d::Zero(), perception.rig().options().l_bias_cm);
  const geometry::Line2& line = around.left->line;
  LeftWallSighting s;
  s.distance_cm = std::abs(line.SignedDistance(v_in_local)) / std::hypot(line.a, line.b);
  const Eigen::Vector2d along = line.Direction();  // in CCS_local, whose axes are the VCS's
  s.direction_rad = std::atan2(along.y(), along.x());
  return s;
}

Result<DriftCalibration> CalibrateDrift(robot::Vehicle& vehicle, robot::OmniCameraPair& cameras,
                                        const Perception& perception, const std::function<void()>& reset,
                                        const DriftCalibrationOptions& options, const TapeReading& tape) {
  using R = Result<DriftCalibration>;
  if (std::string e = options.Check(); !e.empty()) return R::Error("drift calibration options: " + e);
  auto measure = [&](const std::string& when) -> Result<LeftWallSighting> {
    using M = Result<LeftWallSighting>;
    const std::optional<robot::ImagePair> pair = cameras.Capture();
    if (!pair) return M::Error(when + ": the cameras gave no image pair");
    M at = SightLeftWall(*pair, perception, options);
    if (!at) return M::Error(when + ": " + at.error());
    return at;
  };
  DriftCalibration out;
  std::map<double, std::pair<double, int>> sums;
  for (const double d : options.distances_cm) {
    for (int t = 0; t < options.trials; ++t) {
      reset();
      DriftTrial trial;
      trial.distance_cm = d;
      Result<LeftWallSighting> before = measure("before the " + Cm(d) + " move");
      if (!before) return R::Error(before.error());
      const robot::WheelTicks start = vehicle.Odometry();
      if (vehicle.MoveForward(d).bumped) return R::Error("the " + Cm(d) + " move touched something");
      const robot::WheelTicks moved = vehicle.Odometry() - start;
      const double counted = 0.5 * (options.wheels.DistanceCm(moved.left) + options.wheels.DistanceCm(moved.right));
      if (!(std::abs(counted - d) <= options.max_count_error * d))
        return R::Error("the encoders counted " + Cm(counted) + " for the " + Cm(d) +
                        " move: check the rig's wheel model (wheel_diameter, encoder_ticks_per_rev)");
      trial.counted_cm = counted;
      if (tape) {
        trial.taped_cm = tape();
        if (trial.taped_cm && !(std::abs(*trial.taped_cm - counted) <= options.max_count_error * d))
          return R::Error("the tape read " + Cm(*trial.taped_cm) + " for the " + Cm(d) + " move the encoders counted as " +
                          Cm(counted) + ": check the reading");
      }
      Result<LeftWallSighting> after = measure("after the " + Cm(d) + " move");
      if (!after) return R::Error(after.error());
      trial.before_cm = before->distance_cm;
      trial.after_cm = after->distance_cm;
      trial.before_direction_rad = before->direction_rad;
      trial.after_direction_rad = after->direction_rad;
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
  out.heading_deg_per_sqrt_m = HeadingNoiseDegPerSqrtM(out.trials);
  SetTapedDistanceScale(options.wheels, out);
  // The full turns: the wall stands where it stood. The robot really turned a full turn plus the
  // change of the wall's direction (within a quarter turn of it); its encoders said what the wheel
  // model makes of their ticks.
  double encoders_sum = 0.0, truth_sum = 0.0;
  for (int t = 0; t < options.turn_trials; ++t) {
    reset();
    Result<LeftWallSighting> before = measure("before a full turn");
    if (!before) return R::Error(before.error());
    const robot::WheelTicks start = vehicle.Odometry();
    if (vehicle.Turn(2.0 * std::numbers::pi).bumped) return R::Error("a full turn touched something");
    const robot::WheelTicks turned = vehicle.Odometry() - start;
    Result<LeftWallSighting> after = measure("after a full turn");
    if (!after) return R::Error(after.error());
    const double truth = 2.0 * std::numbers::pi + WallTurnRad(before->direction_rad, after->direction_rad);
    const double encoders =
        (options.wheels.DistanceCm(turned.right) - options.wheels.DistanceCm(turned.left)) / options.wheels.wheel_base_cm;
    if (!(std::abs(encoders - 2.0 * std::numbers::pi) <= options.max_count_error * 2.0 * std::numbers::pi)) {
      std::ostringstream counted;
      counted << encoders * 180.0 / std::numbers::pi;
      return R::Error("the encoders counted a turn of " + counted.str() +
                      " deg for a full one: check the rig's wheel model (wheel_base, wheel_diameter, encoder_ticks_per_rev)");
    }
    out.turn_errors_rad.push_back(truth - encoders);
    encoders_sum += encoders;
    truth_sum += truth;
  }
  if (!out.turn_errors_rad.empty()) {
    const auto [mean, scatter] = MeanAndScatter(out.turn_errors_rad);
    out.mean_turn_error_rad = mean;
    // The base for which the encoders' turns sum to the wall's: b' = b (sum encoders) / (sum truth).
    out.wheel_base_cm = options.wheels.wheel_base_cm * encoders_sum / truth_sum;
    const size_t n = out.turn_errors_rad.size();
    if (n >= 2) out.turn_fraction = std::sqrt(scatter / static_cast<double>(n - 1)) / (2.0 * std::numbers::pi);
  }
  return out;
}

}  // namespace omnihouse::navigation
