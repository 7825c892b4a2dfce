// SPDX-License-Identifier: MIT
#pragma once

// A recorded session behind the robot/ interfaces (DESIGN.md: "sim/ and a recorded session/ both
// implement the robot/ interfaces"), so that the survey code replays a session offline: the
// cameras hand back the logged image pairs, the vehicle checks every motion against the logged
// commands and integrates them as the simulator's odometer does.

#include <optional>
#include <string>
#include <vector>

#include "omnihouse/geometry/pose2.h"
#include "omnihouse/io/session_file.h"
#include "omnihouse/navigation/survey_record.h"
#include "omnihouse/robot/omni_camera_pair.h"
#include "omnihouse/robot/vehicle.h"

namespace omnihouse::io {

// The logged image pairs, in cycle order. For cycle k, Capture fails (nullopt) the record's
// capture_failures times, then returns cycle k's pair (loaded from disk then, with the record's
// timestamp) and moves on to cycle k + 1. After the last cycle, and for a cycle that names no
// images (its capture failed for good), every Capture is nullopt. An image that cannot be loaded
// is kept as problem() and every later Capture is nullopt, so a survey stops as on a dead camera.
class RecordedCameraPair : public robot::OmniCameraPair {
 public:
  // `cycles` as ReadSession returns them; image names are relative to session_dir.
  RecordedCameraPair(std::string session_dir, const std::vector<navigation::CycleRecord>& cycles);
  explicit RecordedCameraPair(const Session& session) : RecordedCameraPair(session.dir, session.cycles) {}

  std::optional<robot::ImagePair> Capture() override;

  // The first load error (LoadCycleImages' message), or empty.
  const std::string& problem() const { return problem_; }
  // The cycle whose pair the next successful Capture returns (the number of cycles when done).
  int next_cycle() const { return next_; }

 private:
  std::string session_dir_;
  std::vector<navigation::CycleRecord> cycles_;  // without points: only what Capture needs
  int next_ = 0;
  int failures_ = 0;  // failed captures handed out for cycle next_
  std::string problem_;
};

// The logged vehicle. The logged motions are, per cycle in order, the parts of its Command
// (survey_record.h's order of execution) that are non-zero: Turn(adjust_rad), MoveForward(forward_cm),
// Turn(turn_rad). Each MoveForward / Turn must be the next logged motion, its amount within
// kReplayTolerance; the encoders then count the ticks the record logged for that part (from
// zero), and the motion reports bumped on the last motion of a cycle whose record says bumped. A
// motion of zero length (within the tolerance) that is not the next logged one is accepted as a
// no-op that counts nothing, since the log cannot show it. Any other motion, or one
// after the last logged motion, is a divergence: the first is kept as problem(), naming the cycle
// and what was expected, and it and every later motion report bumped (and leave the odometry
// unchanged) so that a survey stops there.
class RecordedVehicle : public robot::Vehicle {
 public:
  static constexpr double kReplayTolerance = 1e-9;  // cm for moves, rad for turns

  explicit RecordedVehicle(const std::vector<navigation::CycleRecord>& cycles);
  explicit RecordedVehicle(const Session& session) : RecordedVehicle(session.cycles) {}

  robot::MotionStatus MoveForward(double distance_cm) override;
  robot::MotionStatus Turn(double angle_rad) override;
  robot::WheelTicks Odometry() const override { return ticks_; }

  // The first divergence from the log, or empty.
  const std::string& problem() const { return problem_; }
  // Whether every logged motion has been replayed.
  bool finished() const { return next_ == motions_.size(); }

 private:
  struct Motion {
    bool is_turn = false;
    double amount = 0.0;   // rad for a turn, cm for a move
    int cycle = 0;
    const char* part = ""; // the Command field it comes from
    bool bumped = false;   // the cycle's last motion, in a bumped cycle
    robot::WheelTicks ticks;  // what the encoders counted in it
  };
  robot::MotionStatus Replay(bool is_turn, double amount);

  std::vector<Motion> motions_;
  size_t next_ = 0;
  int last_cycle_ = -1;  // the last cycle's number, for messages after the end
  robot::WheelTicks ticks_;
  std::string problem_;
};

}  // namespace omnihouse::io
