// SPDX-License-Identifier: MIT
#include "omnihouse/layout/floor_layout.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <limits>
#include <numbers>

#include <Eigen/Dense>

#include "omnihouse/geometry/line2.h"
#include "omnihouse/geometry/polygon.h"

namespace omnihouse::layout {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A wall's points as their mean and scatter matrix sum (p - mean)(p - mean)'.
struct Scatter {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  int n = 0;
  // The squared distances of the points to the line through the mean with this unit direction.
  double ErrorAlong(const Eigen::Vector2d& direction) const {
    const Eigen::Vector2d normal(-direction.y(), direction.x());
    return normal.dot(scatter * normal);
  }
};

Scatter ScatterOf(const std::vector<Eigen::Vector2d>& points) {
  Scatter s;
  s.n = static_cast<int>(points.size());
  for (const Eigen::Vector2d& p : points) s.mean += p;
  s.mean /= std::max(1, s.n);
  for (const Eigen::Vector2d& p : points) s.scatter += (p - s.mean) * (p - s.mean).transpose();
  return s;
}

Eigen::Vector2d Rotated(const Eigen::Vector2d& d, int quarter_turns) {
  Eigen::Vector2d r = d;
  for (int q = 0; q < ((quarter_turns % 4) + 4) % 4; ++q) r = Eigen::Vector2d(-r.y(), r.x());
  return r;
}

}  // namespace

std::string ThesisOptimizerOptions::Check() const {
  if (!(sweep_deg >= 0 && sweep_deg <= 45)) return "sweep_deg must be in [0, 45]";
  if (!(step_deg > 0 && step_deg <= 10)) return "step_deg must be in (0, 10]";
  return "";
}

std::optional<LineLayout> ThesisOptimize(const std::vector<std::vector<Eigen::Vector2d>>& walls,
                                         const ThesisOptimizerOptions& options) {
  const int n = static_cast<int>(walls.size());
  if (n < 4 || !options.Check().empty()) return std::nullopt;
  // Step 1: each wall's line and mean point.
  std::vector<Scatter> scatter;
  std::vector<Eigen::Vector2d> fitted;
  for (const auto& w : walls) {
    const auto fit = geometry::FitLine(w);
    if (!fit) return std::nullopt;
    scatter.push_back(ScatterOf(w));
    fitted.push_back(fit->line.Direction());
  }
  const int steps = static_cast<int>(std::lround(2.0 * options.sweep_deg / options.step_deg));
  LineLayout best;
  best.total_error_cm2 = std::numeric_limits<double>::infinity();
  // Step 2.1 / 2.7: every wall as the reference in turn.
  for (int k = 0; k < n; ++k) {
    const double theta_k = std::atan2(fitted[k].y(), fitted[k].x());
    // Steps 2.2-2.5: its direction adjusted from -sweep to +sweep.
    for (int s = 0; s <= steps; ++s) {
      const double epsilon = -options.sweep_deg + s * options.step_deg;
      const Eigen::Vector2d d(std::cos(theta_k + epsilon * kDeg), std::sin(theta_k + epsilon * kDeg));
      // Steps 2.3-2.4: every other wall's line perpendicular to its former one, through its mean:
      // wall k + i runs along d turned by i quarter turns.
      double total = 0.0;
      for (int i = 0; i < n; ++i) total += scatter[(k + i) % n].ErrorAlong(Rotated(d, i));
      // Steps 2.6, 2.8: the global minimum.
      if (total < best.total_error_cm2) {
        best.total_error_cm2 = total;
        best.reference_wall = k;
        best.adjustment_deg = epsilon;
        best.directions.assign(n, Eigen::Vector2d::Zero());
        for (int i = 0; i < n; ++i) best.directions[(k + i) % n] = Rotated(d, i);
      }
    }
  }
  for (const Scatter& s : scatter) best.means.push_back(s.mean);
  return best;
}

std::optional<FloorLayout> LayoutFromLines(const LineLayout& lines, const std::vector<std::vector<Eigen::Vector2d>>& walls,
                                           const std::string& optimizer) {
  const int n = static_cast<int>(lines.means.size());
  if (n < 3 || static_cast<int>(lines.directions.size()) != n || static_cast<int>(walls.size()) != n) return std::nullopt;
  FloorLayout out;
  out.optimizer = optimizer;
  for (int k = 0; k < n; ++k) {
    const int j = (k + n - 1) % n;
    // Corner k: where the lines of walls k - 1 and k meet (M_j + s d_j = M_k + t d_k).
    Eigen::Matrix2d a;
    a.col(0) = lines.directions[j];
    a.col(1) = -lines.directions[k];
    if (std::abs(a.determinant()) < 1e-9) return std::nullopt;
    const Eigen::Vector2d st = a.inverse() * (lines.means[k] - lines.means[j]);
    out.corners.push_back(lines.means[j] + st.x() * lines.directions[j]);
  }
  for (int k = 0; k < n; ++k) {
    WallEstimate w;
    w.length_cm = (out.corners[(k + 1) % n] - out.corners[k]).norm();
    w.points = static_cast<int>(walls[k].size());
    const Eigen::Vector2d normal(-lines.directions[k].y(), lines.directions[k].x());
    double sum2 = 0.0;
    for (const Eigen::Vector2d& p : walls[k]) sum2 += std::pow(normal.dot(p - lines.means[k]), 2);
    w.rms_cm = w.points ? std::sqrt(sum2 / w.points) : 0.0;
    out.walls.push_back(w);
    out.perimeter_cm += w.length_cm;
  }
  out.area_cm2 = std::abs(geometry::SignedArea(out.corners));
  return out;
}

FloorLayout AtPlaster(const FloorLayout& at_face, double depth_cm, double depth_sigma_cm) {
  const size_t n = at_face.corners.size();
  if (!(depth_cm > 0.0) || n < 3 || at_face.walls.size() != n) return at_face;
  // Each wall's line moved out: counter-clockwise, the room lies on its left (the line's normal),
  // the plaster on its right.
  std::vector<geometry::Line2> moved;
  for (size_t k = 0; k < n; ++k) {
    const std::optional<geometry::Line2> wall = geometry::Line2::ThroughPoints(at_face.corners[k], at_face.corners[(k + 1) % n]);
    if (!wall) return at_face;  // a wall of no length: no line to move
    moved.push_back(wall->ParallelThrough(at_face.corners[k] - depth_cm * wall->Normal()));
  }
  FloorLayout out = at_face;
  for (size_t k = 0; k < n; ++k) {
    const std::optional<Eigen::Vector2d> c = moved[(k + n - 1) % n].Intersect(moved[k], 1e-9);
    if (!c) return at_face;  // parallel neighbours: no corner to move
    out.corners[k] = *c;
  }
  out.perimeter_cm = 0.0;
  for (size_t k = 0; k < n; ++k) {
    WallEstimate& w = out.walls[k];
    const double before = w.length_cm;
    w.length_cm = (out.corners[(k + 1) % n] - out.corners[k]).norm();
    // The depth's own uncertainty, fully correlated between the wall's two ends.
    if (w.sigma_cm) w.sigma_cm = std::hypot(*w.sigma_cm, depth_sigma_cm * std::abs(w.length_cm - before) / depth_cm);
    out.perimeter_cm += w.length_cm;
  }
  for (OpeningEstimate& o : out.openings) {
    if (o.wall < 0 || o.wall >= static_cast<int>(n)) continue;
    o.offset_cm += PlasterShiftAlong(at_face, out, static_cast<size_t>(o.wall));
  }
  out.area_cm2 = std::abs(geometry::SignedArea(out.corners));
  return out;
}

double PlasterShiftAlong(const FloorLayout& at_face, const FloorLayout& at_plaster, size_t k) {
  const size_t n = at_face.corners.size();
  const Eigen::Vector2d along = (at_face.corners[(k + 1) % n] - at_face.corners[k]).normalized();
  return along.dot(at_face.corners[k] - at_plaster.corners[k]);
}

MergedWalls MergeWallsTurnedRoundNothing(const std::vector<std::vector<Eigen::Vector2d>>& survey_walls, int max_points,
                                         double max_offset_cm) {
  MergedWalls out;
  out.walls = survey_walls;
  std::vector<std::vector<int>> members;  // the survey walls each current wall holds
  for (int i = 0; i < static_cast<int>(survey_walls.size()); ++i) members.push_back({i});
  // Two walls one after the other along a line overlap little; the two faces of something thin
  // the robot went round (a U-turn) overlap along their whole length.
  auto overlap_share = [](const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b,
                          const Eigen::Vector2d& dir) {
    auto extent = [&](const std::vector<Eigen::Vector2d>& w) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const Eigen::Vector2d& p : w) lo = std::min(lo, p.dot(dir)), hi = std::max(hi, p.dot(dir));
      return std::pair{lo, hi};
    };
    const auto [a0, a1] = extent(a);
    const auto [b0, b1] = extent(b);
    const double shorter = std::max(1e-9, std::min(a1 - a0, b1 - b0));
    return std::max(0.0, std::min(a1, b1) - std::max(a0, b0)) / shorter;
  };
  const double min_cos = std::cos(10.0 * std::numbers::pi / 180.0);
  for (bool merged = true; merged && out.walls.size() >= 6;) {
    merged = false;
    const int n = static_cast<int>(out.walls.size());
    for (int k = 1; k < n && !merged; ++k) {  // wall 0, the start's, was seen
      const int a = (k + n - 1) % n, b = (k + 1) % n;
      if (static_cast<int>(out.walls[k].size()) >= max_points) continue;
      const auto fa = geometry::FitLine(out.walls[a]), fb = geometry::FitLine(out.walls[b]);
      if (!fa || !fb) continue;
      if (std::abs(fa->line.Direction().dot(fb->line.Direction())) < min_cos) continue;
      if (overlap_share(out.walls[a], out.walls[b], fa->line.Direction()) > 0.3) continue;
      if (std::abs(fa->line.SignedDistance(fb->mean)) > max_offset_cm) continue;
      // Into a (or into b when b is wall 0), the other two removed.
      const int keep = b == 0 ? b : a;
      std::vector<Eigen::Vector2d> joined = out.walls[a];
      joined.insert(joined.end(), out.walls[k].begin(), out.walls[k].end());
      joined.insert(joined.end(), out.walls[b].begin(), out.walls[b].end());
      std::vector<int> who = members[a];
      who.insert(who.end(), members[k].begin(), members[k].end());
      who.insert(who.end(), members[b].begin(), members[b].end());
      out.notes.push_back("survey walls " + std::to_string(members[a].front()) + " to " + std::to_string(members[b].back()) +
                          " are one wall: the robot turned off it and back onto it without seeing another (a false "
                          "corner, e.g. behind an open door's leaf)");
      out.walls[keep] = std::move(joined);
      members[keep] = std::move(who);
      std::vector<int> gone = {k, keep == a ? b : a};
      std::sort(gone.rbegin(), gone.rend());
      for (const int g : gone) {
        out.walls.erase(out.walls.begin() + g);
        members.erase(members.begin() + g);
      }
      merged = true;
    }
  }
  out.index.assign(survey_walls.size(), 0);
  for (int w = 0; w < static_cast<int>(members.size()); ++w)
    for (const int i : members[w]) out.index[static_cast<size_t>(i)] = w;
  return out;
}

std::optional<FloorLayout> ThesisFloorLayout(const std::vector<std::vector<Eigen::Vector2d>>& survey_walls,
                                             const ThesisOptimizerOptions& options) {
  // Counter-clockwise: the survey's wall 0, then its last wall, ..., its wall 1.
  std::vector<std::vector<Eigen::Vector2d>> walls;
  const int n = static_cast<int>(survey_walls.size());
  for (int i = 0; i < n; ++i) walls.push_back(survey_walls[(n - i) % n]);
  const std::optional<LineLayout> lines = ThesisOptimize(walls, options);
  if (!lines) return std::nullopt;
  return LayoutFromLines(*lines, walls, "thesis");
}

}  // namespace omnihouse::layout
