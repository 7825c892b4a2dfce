// SPDX-License-Identifier: MIT
#include "omnihouse/navigation/corner_classifier.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "omnihouse/geometry/line2.h"

namespace omnihouse::navigation {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

std::vector<EdgeFloorPoint> InRange(const std::vector<EdgeFloorPoint>& points, double from_deg, double to_deg) {
  const double from = from_deg * kDegToRad;
  std::vector<EdgeFloorPoint> out;
  for (const EdgeFloorPoint& p : points)
    if (InAzimuthRange(p.azimuth_rad, from_deg, to_deg)) out.push_back(p);
  std::sort(out.begin(), out.end(), [&](const EdgeFloorPoint& a, const EdgeFloorPoint& b) {
    return FromRangeStart(a.azimuth_rad, from) < FromRangeStart(b.azimuth_rad, from);
  });
  return out;
}

double SquaredDistances(const geometry::Line2& line, const std::vector<Eigen::Vector2d>& points, size_t begin,
                        size_t end) {
  double sum = 0.0;
  for (size_t k = begin; k < end; ++k) sum += std::pow(line.SignedDistance(points[k]), 2);
  return sum;
}

}  // namespace

double FromRangeStart(double angle_rad, double from_rad) {
  double d = std::fmod(angle_rad - from_rad, 2 * std::numbers::pi);
  return d < 0 ? d + 2 * std::numbers::pi : d;
}

bool InAzimuthRange(double azimuth_rad, double from_deg, double to_deg) {
  return FromRangeStart(azimuth_rad, from_deg * kDegToRad) <= (to_deg - from_deg) * kDegToRad + 1e-12;  // ends included
}

std::string RegionOptions::Check() const {
  for (auto [from, to, name] : {std::tuple{left_from_deg, left_to_deg, "left"},
                                std::tuple{right_from_deg, right_to_deg, "right"},
                                std::tuple{front_from_deg, front_to_deg, "front"}}) {
    if (!(std::isfinite(from) && std::isfinite(to) && from < to && to - from < 360.0))
      return std::string(name) + " region: expected from < to, less than 360 degrees apart";
  }
  return {};
}

// (4.19), (4.22)
RegionSets SplitIntoRegions(const std::vector<EdgeFloorPoint>& points, const RegionOptions& options) {
  return {InRange(points, options.left_from_deg, options.left_to_deg),
          InRange(points, options.right_from_deg, options.right_to_deg),
          InRange(points, options.front_from_deg, options.front_to_deg)};
}

std::optional<CornerSplit> ClassifyCorner(const std::vector<Eigen::Vector2d>& points) {
  const size_t n = points.size();
  if (n < 4) return std::nullopt;
  CornerSplit best;
  best.error = std::numeric_limits<double>::infinity();
  // t runs over 2 .. n - 1 (1-based) = index 1 .. n - 2; P_t belongs to both halves (4.23).
  for (size_t t = 1; t + 1 < n; ++t) {
    const std::vector<Eigen::Vector2d> first(points.begin(), points.begin() + t + 1);
    const std::vector<Eigen::Vector2d> second(points.begin() + t, points.end());
    const auto line1 = geometry::FitLine(first);   // (4.24)
    const auto line2 = geometry::FitLine(second);  // (4.25)
    if (!line1 || !line2) continue;                // coincident points: no line
    const geometry::Line2 perpendicular_12 = line1->line.PerpendicularThrough(line2->mean);  // (4.26)
    const geometry::Line2 perpendicular_21 = line2->line.PerpendicularThrough(line1->mean);  // (4.27)
    // (4.28), (4.29)
    const double error1 = SquaredDistances(line1->line, points, 0, t + 1) + SquaredDistances(perpendicular_12, points, t, n);
    const double error2 = SquaredDistances(perpendicular_21, points, 0, t + 1) + SquaredDistances(line2->line, points, t, n);
    const double error = std::min(error1, error2);
    if (error < best.error) {  // (4.30)
      best.error = error;
      best.split_index = static_cast<int>(t);
      best.first_is_major = error1 <= error2;
    }
  }
  if (!std::isfinite(best.error)) return std::nullopt;
  best.has_corner = best.split_index != 1 && best.split_index != static_cast<int>(n) - 2;
  return best;
}

}  // namespace omnihouse::navigation
