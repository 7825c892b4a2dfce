// SPDX-License-Identifier: MIT
#include "omnihouse/report/evidence.h"

#include <algorithm>

namespace omnihouse::report {

std::vector<std::vector<Eigen::Vector2d>> OpeningOutline(const layout::FloorLayout& floor, const layout::OpeningEstimate& o,
                                            const layout::StopImages& stop, const layout::RigViews& views, camera::CameraId camera) {
  const int n = static_cast<int>(floor.corners.size());
  const Eigen::Vector2d a = floor.corners[o.wall], b = floor.corners[(o.wall + 1) % n];
  const Eigen::Vector2d dir = (b - a).normalized();
  std::vector<std::vector<Eigen::Vector2d>> out(1);
  const double s0 = o.offset_cm, s1 = o.offset_cm + o.width_cm;
  const double z0 = std::max(o.bottom_cm, camera == camera::CameraId::kLower ? 0.0 : 50.0), z1 = o.top_cm;
  const int steps = 20;
  for (int side = 0; side < 4; ++side) {
    for (int i = 0; i < steps; ++i) {
      const double t = static_cast<double>(i) / steps;
      double s = 0, z = 0;
      switch (side) {
        case 0: s = s0 + t * (s1 - s0), z = z0; break;
        case 1: s = s1, z = z0 + t * (z1 - z0); break;
        case 2: s = s1 - t * (s1 - s0), z = z1; break;
        default: s = s0, z = z1 - t * (z1 - z0);
      }
      const Eigen::Vector2d xy = a + s * dir;
      const auto px = layout::PixelOf({xy.x(), xy.y(), z}, stop.pose, views, camera);
      if (px) {
        out.back().push_back(*px);
      } else if (!out.back().empty()) {
        out.emplace_back();
      }
    }
  }
  std::erase_if(out, [](const auto& piece) { return piece.size() < 2; });
  return out;
}

std::optional<int> BestEvidenceStop(const layout::FloorLayout& floor, const std::vector<navigation::CycleRecord>& cycles,
                                    const std::vector<layout::StopImages>& stops, const std::optional<layout::RigViews>& views) {
  std::optional<int> best;
  double best_score = -1;
  for (size_t i = 0; i < stops.size() && i < cycles.size(); ++i) {
    if (stops[i].lower.empty() || stops[i].upper.empty()) continue;
    double score = static_cast<double>(cycles[i].points.size()) / 1e6;
    if (views) {
      for (const layout::OpeningEstimate& o : floor.openings)
        for (camera::CameraId camera : {camera::CameraId::kLower, camera::CameraId::kUpper})
          for (const auto& piece : OpeningOutline(floor, o, stops[i], *views, camera)) score += static_cast<double>(piece.size());
    }
    if (score > best_score) best_score = score, best = static_cast<int>(i);
  }
  return best;
}

}  // namespace omnihouse::report
