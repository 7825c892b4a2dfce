// SPDX-License-Identifier: MIT
#include "omnihouse/layout/reliability.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include <spdlog/fmt/fmt.h>

#include "omnihouse/geometry/frames.h"
#include "omnihouse/geometry/polygon.h"

namespace omnihouse::layout {

std::string ReliabilityOptions::Check() const {
  if (!(max_wall_rms_cm > 0.0 && std::isfinite(max_wall_rms_cm))) return "max_wall_rms_cm must be finite and > 0";
  if (!(min_wall_coverage >= 0.0 && min_wall_coverage <= 1.0)) return "min_wall_coverage must be in [0, 1]";
  if (!(max_far_share >= 0.0 && max_far_share <= 1.0)) return "max_far_share must be in [0, 1]";
  if (!(coverage_gate_cm > 0.0 && std::isfinite(coverage_gate_cm))) return "coverage_gate_cm must be finite and > 0";
  if (!(max_unseen_cm > 0.0 && std::isfinite(max_unseen_cm))) return "max_unseen_cm must be finite and > 0";
  if (!(unseen_end_margin_cm >= 0.0 && std::isfinite(unseen_end_margin_cm))) return "unseen_end_margin_cm must be finite and >= 0";
  if (!(max_optimizer_disagreement_percent > 0.0 && std::isfinite(max_optimizer_disagreement_percent)))
    return "max_optimizer_disagreement_percent must be finite and > 0";
  if (!(max_ceiling_spread_cm > 0.0 && std::isfinite(max_ceiling_spread_cm))) return "max_ceiling_spread_cm must be finite and > 0";
  if (!(min_ceiling_above_openings_cm >= 0.0 && std::isfinite(min_ceiling_above_openings_cm)))
    return "min_ceiling_above_openings_cm must be finite and >= 0";
  if (!(max_outside_share >= 0.0 && max_outside_share <= 1.0)) return "max_outside_share must be in [0, 1]";
  if (!(outside_gate_cm > 0.0 && std::isfinite(outside_gate_cm))) return "outside_gate_cm must be finite and > 0";
  if (!(sight_range_cm > 0.0 && std::isfinite(sight_range_cm))) return "sight_range_cm must be finite and > 0";
  if (!(unexplained_near_cm > 0.0 && unexplained_far_cm > unexplained_near_cm && std::isfinite(unexplained_far_cm)))
    return "need 0 < unexplained_near_cm < unexplained_far_cm, finite";
  if (!(unexplained_range_cm > 0.0 && unexplained_cell_cm > 0.0 && unexplained_max_extent_cm > 0.0 &&
        std::isfinite(unexplained_range_cm) && std::isfinite(unexplained_cell_cm) && std::isfinite(unexplained_max_extent_cm)))
    return "unexplained_range_cm, unexplained_cell_cm and unexplained_max_extent_cm must be finite and > 0";
  if (unexplained_min_stops < 1) return "unexplained_min_stops must be >= 1";
  if (!(beyond_range_cm > 0.0 && beyond_cell_cm > 0.0 && beyond_max_extent_cm > 0.0 && std::isfinite(beyond_range_cm) &&
        std::isfinite(beyond_cell_cm) && std::isfinite(beyond_max_extent_cm)))
    return "beyond_range_cm, beyond_cell_cm and beyond_max_extent_cm must be finite and > 0";
  if (beyond_min_stops < 1) return "beyond_min_stops must be >= 1";
  return "";
}

namespace {

using Cell = std::pair<long, long>;

Cell CellOf(const Eigen::Vector2d& g, double cell_cm) {
  return {std::lround(std::floor(g.x() / cell_cm)), std::lround(std::floor(g.y() / cell_cm))};
}

// The largest extent, along either axis (cm), of the cells seen from min_stops stops or more that
// touch (8-neighbours); 0 without any.
double LongestTouchingExtent(const std::map<Cell, std::set<int>>& stops_in, int min_stops, double cell_cm) {
  std::set<Cell> cells;
  for (const auto& [cell, stops] : stops_in)
    if (static_cast<int>(stops.size()) >= min_stops) cells.insert(cell);
  double longest = 0.0;
  std::set<Cell> done;
  for (const Cell& start : cells) {
    if (done.count(start)) continue;
    long x0 = start.first, x1 = start.first, y0 = start.second, y1 = start.second;
    std::vector<Cell> todo = {start};
    done.insert(start);
    while (!todo.empty()) {
      const auto [x, y] = todo.back();
      todo.pop_back();
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      for (long dx = -1; dx <= 1; ++dx)
        for (long dy = -1; dy <= 1; ++dy) {
          const Cell n{x + dx, y + dy};
          if (cells.count(n) && done.insert(n).second) todo.push_back(n);
        }
    }
    longest = std::max(longest, cell_cm * static_cast<double>(std::max(x1 - x0, y1 - y0) + 1));
  }
  return longest;
}

// Whether the segment from a to b crosses wall k of the layout (corners[k] to corners[k + 1])
// within one of its doors (offset to offset + width from corners[k]).
bool ThroughADoor(const FloorLayout& layout, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const size_t n = layout.corners.size();
  for (const OpeningEstimate& o : layout.openings) {
    if (o.type != OpeningEstimate::Type::kDoor || o.wall < 0 || static_cast<size_t>(o.wall) >= n) continue;
    const Eigen::Vector2d& p = layout.corners[static_cast<size_t>(o.wall)];
    const Eigen::Vector2d q = layout.corners[(static_cast<size_t>(o.wall) + 1) % n];
    // a + t (b - a) = p + s (q - p), t and s in [0, 1].
    const Eigen::Vector2d r = b - a, w = q - p;
    const double den = r.x() * w.y() - r.y() * w.x();
    if (std::abs(den) < 1e-12) continue;
    const Eigen::Vector2d ap = p - a;
    const double t = (ap.x() * w.y() - ap.y() * w.x()) / den;
    const double s = (ap.x() * r.y() - ap.y() * r.x()) / den;
    const double along = s * w.norm();
    if (t >= 0.0 && t <= 1.0 && along >= o.offset_cm && along <= o.offset_cm + o.width_cm) return true;
  }
  return false;
}

}  // namespace

std::vector<std::string> ReliabilityProblems(const FloorLayout& thesis, const FloorLayout& final_layout,
                                             const std::vector<std::vector<Eigen::Vector2d>>& wall_data,
                                             const ReliabilityOptions& options) {
  if (const std::string p = options.Check(); !p.empty()) throw std::invalid_argument("ReliabilityProblems: " + p);
  std::vector<std::string> problems;
  for (size_t k = 0; k < final_layout.walls.size(); ++k)
    if (final_layout.walls[k].rms_cm > options.max_wall_rms_cm)
      problems.push_back(fmt::format("wall {}: its points lie {:.1f} cm RMS about its line (at most {:.1f})", k,
                                     final_layout.walls[k].rms_cm, options.max_wall_rms_cm));
  const int n = static_cast<int>(thesis.walls.size());
  // Coverage: every WallData point goes to the nearest wall of Alg. 5.1's layout, within the gate;
  // a wall's coverage is the span of its points along it over its length.
  if (static_cast<int>(thesis.corners.size()) == n && n >= 3) {
    std::vector<std::vector<double>> along(n);  // each wall's points' positions along it
    int total = 0, far = 0;
    for (const auto& wall : wall_data)
      for (const Eigen::Vector2d& p : wall) {
        ++total;
        int best = -1;
        double best_d = options.coverage_gate_cm, best_t = 0.0;
        for (int k = 0; k < n; ++k) {
          const Eigen::Vector2d a = thesis.corners[k], b = thesis.corners[(k + 1) % n];
          const double len = (b - a).norm();
          if (len <= 0.0) continue;
          const Eigen::Vector2d u = (b - a) / len;
          const double t = std::clamp((p - a).dot(u), 0.0, len);
          const double d = (p - (a + t * u)).norm();
          if (d < best_d) best = k, best_d = d, best_t = t;
        }
        if (best < 0) {
          ++far;
          continue;
        }
        along[best].push_back(best_t);
      }
    if (total > 0 && far > options.max_far_share * total)
      problems.push_back(fmt::format("{:.0f} % of the wall points lie more than {:.0f} cm from every wall (at most {:.0f} "
                                     "%): a wall missed, two taken for one?",
                                     100.0 * far / total, options.coverage_gate_cm, 100.0 * options.max_far_share));
    for (int k = 0; k < n; ++k) {
      const double len = (thesis.corners[(k + 1) % n] - thesis.corners[k]).norm();
      std::vector<double>& seen = along[k];
      std::sort(seen.begin(), seen.end());
      const double coverage = len > 0.0 && !seen.empty() ? (seen.back() - seen.front()) / len : 0.0;
      if (coverage < options.min_wall_coverage)
        problems.push_back(fmt::format("wall {}: seen along {:.0f} % of its {:.0f} cm (at least {:.0f} %): its length "
                                       "is guessed",
                                       k, 100.0 * coverage, len, 100.0 * options.min_wall_coverage));
      // Between points clear of the wall's ends: near a corner the body hides the start's wall, and
      // the neighbouring wall's points are ambiguous.
      std::vector<double> t;  // sorted, as `seen` is
      for (const double x : seen)
        if (x >= options.unseen_end_margin_cm && x <= len - options.unseen_end_margin_cm) t.push_back(x);
      double gap = 0.0, gap_from = 0.0;
      for (size_t i = 0; i + 1 < t.size(); ++i)
        if (t[i + 1] - t[i] > gap) gap = t[i + 1] - t[i], gap_from = t[i];
      if (gap > options.max_unseen_cm)
        problems.push_back(fmt::format("wall {}: not seen over {:.0f} cm, from {:.0f} cm along it (at most {:.0f}): a "
                                       "passage or an alcove there is missing from the layout?",
                                       k, gap, gap_from, options.max_unseen_cm));
    }
  }
  if (thesis.perimeter_cm > 0.0) {
    const double disagreement = 100.0 * std::abs(final_layout.perimeter_cm - thesis.perimeter_cm) / thesis.perimeter_cm;
    if (disagreement > options.max_optimizer_disagreement_percent)
      problems.push_back(fmt::format("the optimizers disagree: perimeter {:.1f} cm ({}) against {:.1f} cm (Alg. 5.1), "
                                     "{:.2f} % apart (at most {:.1f} %)",
                                     final_layout.perimeter_cm, final_layout.optimizer, thesis.perimeter_cm, disagreement,
                                     options.max_optimizer_disagreement_percent));
  }
  return problems;
}

std::vector<std::string> SightProblems(const FloorLayout& thesis, const std::vector<navigation::CycleRecord>& cycles,
                                       const ReliabilityOptions& options) {
  if (const std::string p = options.Check(); !p.empty()) throw std::invalid_argument("SightProblems: " + p);
  int seen = 0, outside = 0;
  for (const navigation::CycleRecord& c : cycles)
    for (const navigation::FloorPoint& p : c.points) {
      if (p.p_in_local.norm() > options.sight_range_cm) continue;
      ++seen;
      outside += !geometry::PointInPolygon(p.p_in_gcs, thesis.corners) &&
                 geometry::DistanceToBoundary(p.p_in_gcs, thesis.corners) > options.outside_gate_cm;
    }
  std::vector<std::string> problems;
  if (seen > 0 && outside > options.max_outside_share * seen)
    problems.push_back(fmt::format("{:.0f} % of the floor points the camera saw within {:.0f} cm lie more than {:.0f} cm "
                                   "outside the layout (at most {:.0f} %): the survey went round something other than the "
                                   "room?",
                                   100.0 * outside / seen, options.sight_range_cm, options.outside_gate_cm,
                                   100.0 * options.max_outside_share));
  return problems;
}

namespace {

// The cells (cell_cm on a side) the floor points of every cycle within range_cm of the mast fall
// in, placed with `poses` (one per cycle) or, with none, at the records' own p_in_gcs, and the stops
// that saw each; only the points for which keep(point, mast), both GCS, is true.
std::map<Cell, std::set<int>> StopsInCells(const std::vector<navigation::CycleRecord>& cycles,
                                           const std::vector<geometry::Pose2>& poses, double l_bias_cm, double range_cm,
                                           double cell_cm,
                                           const std::function<bool(const Eigen::Vector2d&, const Eigen::Vector2d&)>& keep) {
  std::map<Cell, std::set<int>> stops_in;
  for (size_t k = 0; k < cycles.size(); ++k) {
    const geometry::Pose2 gcs_from_local =
        geometry::GcsFromCcsLocalTransform(poses.empty() ? cycles[k].pose : poses[k], l_bias_cm);
    for (const navigation::FloorPoint& p : cycles[k].points) {
      if (p.p_in_local.norm() > range_cm) continue;
      const Eigen::Vector2d g = poses.empty() ? p.p_in_gcs : gcs_from_local(p.p_in_local);
      if (keep(g, gcs_from_local.translation)) stops_in[CellOf(g, cell_cm)].insert(static_cast<int>(k));
    }
  }
  return stops_in;
}

}  // namespace

std::vector<std::string> UnexplainedProblems(const FloorLayout& layout, const std::vector<navigation::CycleRecord>& cycles,
                                             const std::vector<geometry::Pose2>& poses, double l_bias_cm,
                                             const ReliabilityOptions& o) {
  if (const std::string p = o.Check(); !p.empty()) throw std::invalid_argument("UnexplainedProblems: " + p);
  if (!poses.empty() && poses.size() != cycles.size())
    throw std::invalid_argument("UnexplainedProblems: poses must be empty or one per cycle");
  std::vector<std::string> problems;
  if (layout.corners.size() < 3) return problems;
  const std::map<Cell, std::set<int>> stops_in = StopsInCells(
      cycles, poses, l_bias_cm, o.unexplained_range_cm, o.unexplained_cell_cm,
      [&](const Eigen::Vector2d& g, const Eigen::Vector2d&) {
        const double d = geometry::DistanceToBoundary(g, layout.corners);
        return d > o.unexplained_near_cm && d < o.unexplained_far_cm;
      });
  const double longest = LongestTouchingExtent(stops_in, o.unexplained_min_stops, o.unexplained_cell_cm);
  if (longest > o.unexplained_max_extent_cm)
    problems.push_back(fmt::format("something {:.0f} cm long, seen from {} stops or more, lies {:.0f}-{:.0f} cm from the "
                                   "walls and the layout does not explain it (at most {:.0f} cm): a wall missed, or "
                                   "points of something else beside a wall?",
                                   longest, o.unexplained_min_stops, o.unexplained_near_cm, o.unexplained_far_cm,
                                   o.unexplained_max_extent_cm));
  return problems;
}

std::vector<std::string> BeyondProblems(const FloorLayout& layout, const std::vector<navigation::CycleRecord>& cycles,
                                        const std::vector<geometry::Pose2>& poses, double l_bias_cm,
                                        const ReliabilityOptions& o) {
  if (const std::string p = o.Check(); !p.empty()) throw std::invalid_argument("BeyondProblems: " + p);
  if (!poses.empty() && poses.size() != cycles.size())
    throw std::invalid_argument("BeyondProblems: poses must be empty or one per cycle");
  std::vector<std::string> problems;
  if (layout.corners.size() < 3) return problems;
  const std::map<Cell, std::set<int>> stops_in = StopsInCells(
      cycles, poses, l_bias_cm, o.beyond_range_cm, o.beyond_cell_cm,
      [&](const Eigen::Vector2d& g, const Eigen::Vector2d& mast) {
        return !geometry::PointInPolygon(g, layout.corners) &&
               geometry::DistanceToBoundary(g, layout.corners) > o.outside_gate_cm && !ThroughADoor(layout, mast, g);
      });
  const double longest = LongestTouchingExtent(stops_in, o.beyond_min_stops, o.beyond_cell_cm);
  if (longest > o.beyond_max_extent_cm)
    problems.push_back(fmt::format("something {:.0f} cm long, seen from {} stops or more, lies more than {:.0f} cm outside "
                                   "the layout (at most {:.0f} cm): a part of the room the survey passed by, an arm or an "
                                   "alcove whose mouth the layout closes?",
                                   longest, o.beyond_min_stops, o.outside_gate_cm, o.beyond_max_extent_cm));
  return problems;
}

std::vector<std::string> HouseProblems(const HouseLayoutResult& house, const ReliabilityOptions& options) {
  if (const std::string p = options.Check(); !p.empty()) throw std::invalid_argument("HouseProblems: " + p);
  std::vector<std::string> problems;
  if (house.ceiling_cm && house.ceiling_spread_cm && *house.ceiling_spread_cm > options.max_ceiling_spread_cm)
    problems.push_back(fmt::format("the ceiling's edge scatters {:.1f} cm between the {} columns that show it (at most "
                                   "{:.1f}): its height of {:.1f} cm is not measured",
                                   *house.ceiling_spread_cm, house.ceiling_columns, options.max_ceiling_spread_cm,
                                   *house.ceiling_cm));
  if (house.ceiling_cm) {
    const OpeningEstimate* highest = nullptr;
    for (const OpeningEstimate& o : house.openings)
      if (!highest || o.top_cm > highest->top_cm) highest = &o;
    if (highest && *house.ceiling_cm < highest->top_cm + options.min_ceiling_above_openings_cm)
      problems.push_back(fmt::format("the ceiling's edge at {:.1f} cm is not {:.0f} cm above the top of the {} found on "
                                     "wall {} ({:.1f} cm): it may be that opening's top, not the ceiling",
                                     *house.ceiling_cm, options.min_ceiling_above_openings_cm,
                                     highest->type == OpeningEstimate::Type::kDoor ? "door" : "window", highest->wall,
                                     highest->top_cm));
  }
  return problems;
}

}  // namespace omnihouse::layout
