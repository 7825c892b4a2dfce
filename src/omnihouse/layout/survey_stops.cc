// SPDX-License-Identifier: MIT
#include "omnihouse/layout/survey_stops.h"

#include <cmath>

#include "omnihouse/geometry/frames.h"

namespace omnihouse::layout {
namespace {

geometry::Pose2 Turned(const geometry::Pose2& p, double angle_rad) {
  return geometry::GcsFromVehicle(p.translation.x(), p.translation.y(), geometry::HeadingRad(p) + angle_rad);
}

}  // namespace

SurveyStops StopsFromCycles(const std::vector<navigation::CycleRecord>& cycles, const odometry::DriftCurve& drift,
                            double l_bias_cm) {
  SurveyStops out;
  for (size_t k = 0; k < cycles.size(); ++k) {
    const navigation::CycleRecord& r = cycles[k];
    Stop stop;
    stop.pose = r.pose;
    for (const navigation::FloorPoint& p : r.points) stop.points_in_vcs.push_back(geometry::VcsFromCcsLocal(p.p_in_local, l_bias_cm));
    out.stops.push_back(std::move(stop));
    if (k + 1 == cycles.size()) break;
    // The command of cycle k takes the vehicle from stop k to stop k + 1.
    const navigation::Command& c = r.command;
    geometry::Pose2 p = Turned(geometry::Pose2::Identity(), c.adjust_rad);
    if (c.forward_cm > 0) p = odometry::CorrectedPose(p, c.forward_cm, drift);
    p = Turned(p, c.turn_rad);
    out.motions.push_back(Motion{p, c.forward_cm, std::abs(c.adjust_rad) + std::abs(c.turn_rad)});
  }
  return out;
}

}  // namespace omnihouse::layout
