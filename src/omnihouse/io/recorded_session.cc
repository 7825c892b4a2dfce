// SPDX-License-Identifier: MIT
#include "omnihouse/io/recorded_session.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "omnihouse/io/json_fields.h"

namespace omnihouse::io {
namespace {

// "Turn(-90 deg)", "MoveForward(25 cm)": a motion as messages show it.
std::string MotionText(bool is_turn, double amount) {
  if (is_turn) return "Turn(" + FormatNumber(FileDegreesFromRadians(amount)) + " deg)";
  return "MoveForward(" + FormatNumber(amount) + " cm)";
}

}  // namespace

RecordedCameraPair::RecordedCameraPair(std::string session_dir, const std::vector<navigation::CycleRecord>& cycles)
    : session_dir_(std::move(session_dir)) {
  cycles_.reserve(cycles.size());
  for (const navigation::CycleRecord& c : cycles) {
    navigation::CycleRecord slim = c;
    slim.points.clear();
    slim.left_wall_points.clear();
    slim.floor_edge_points.clear();
    cycles_.push_back(std::move(slim));
  }
}

std::optional<robot::ImagePair> RecordedCameraPair::Capture() {
  if (!problem_.empty() || next_ >= static_cast<int>(cycles_.size())) return std::nullopt;
  const navigation::CycleRecord& record = cycles_[next_];
  // A cycle without images failed its capture for good: the survey gives up on it.
  if (failures_ < record.capture_failures || record.lower_image.empty()) {
    ++failures_;
    return std::nullopt;
  }
  Result<robot::ImagePair> pair = LoadCycleImages(session_dir_, record);
  if (!pair) {
    problem_ = pair.error();
    return std::nullopt;
  }
  ++next_;
  failures_ = 0;
  return std::move(*pair);
}

RecordedVehicle::RecordedVehicle(const std::vector<navigation::CycleRecord>& cycles) {
  for (const navigation::CycleRecord& c : cycles) {
    const size_t first = motions_.size();
    const odometry::CycleTicks& t = c.ticks;
    if (c.command.adjust_rad != 0.0)
      motions_.push_back({true, c.command.adjust_rad, c.cycle, "adjust_rad", false, {t.adjust_left, t.adjust_right}});
    if (c.command.forward_cm != 0.0)
      motions_.push_back({false, c.command.forward_cm, c.cycle, "forward_cm", false, {t.forward_left, t.forward_right}});
    if (c.command.turn_rad != 0.0)
      motions_.push_back({true, c.command.turn_rad, c.cycle, "turn_rad", false, {t.turn_left, t.turn_right}});
    if (c.bumped && motions_.size() > first) motions_.back().bumped = true;
    last_cycle_ = c.cycle;
  }
}

robot::MotionStatus RecordedVehicle::MoveForward(double distance_cm) { return Replay(false, distance_cm); }

robot::MotionStatus RecordedVehicle::Turn(double angle_rad) { return Replay(true, angle_rad); }

robot::MotionStatus RecordedVehicle::Replay(bool is_turn, double amount) {
  if (!problem_.empty()) return {true};
  if (next_ < motions_.size()) {
    const Motion& expected = motions_[next_];
    if (expected.is_turn == is_turn && std::abs(expected.amount - amount) <= kReplayTolerance) {
      ++next_;
      ticks_.left += expected.ticks.left;
      ticks_.right += expected.ticks.right;
      return {expected.bumped};
    }
  }
  if (std::abs(amount) <= kReplayTolerance) return {false};  // not in the log, and moves nothing
  if (next_ < motions_.size()) {
    const Motion& expected = motions_[next_];
    problem_ = "cycle " + std::to_string(expected.cycle) + ": expected " + MotionText(expected.is_turn, expected.amount) +
               " (the command's " + expected.part + "), got " + MotionText(is_turn, amount);
  } else {
    const std::string after = last_cycle_ < 0 ? "the session has no cycles" : "after the last cycle (" + std::to_string(last_cycle_) + ")";
    problem_ = after + ": expected no more motion, got " + MotionText(is_turn, amount);
  }
  return {true};
}

}  // namespace omnihouse::io
