// SPDX-License-Identifier: MIT
#include "omnihouse/layout/survey_stops.h"

#include "omnihouse/geometry/frames.h"

namespace omnihouse::layout {
SurveyStops StopsFromCycles(const std::vector<navigation::CycleRecord>& cycles, const odometry::Odometer& odometer,
                            double l_bias_cm) {
  SurveyStops out;
  for (size_t k = 0; k < cycles.size(); ++k) {
    const navigation::CycleRecord& r = cycles[k];
    Stop stop;
    stop.pose = r.pose;
    for (const navigation::FloorPoint& p : r.points) stop.points_in_vcs.push_back(geometry::VcsFromCcsLocal(p.p_in_local, l_bias_cm));
    out.stops.push_back(std::move(stop));
    if (k + 1 == cycles.size()) break;
    // The motion of cycle k takes the vehicle from stop k to stop k + 1.
    const odometry::CycleMotion m = odometry::CorrectedCycleMotion(r.ticks, odometer);
    out.motions.push_back(Motion{m.relative, m.forward_cm, m.turned_rad});
  }
  return out;
}

}  // namespace omnihouse::layout
