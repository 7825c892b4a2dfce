// SPDX-License-Identifier: MIT
#include "omnihouse/eval/accuracy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include <spdlog/fmt/fmt.h>

#include "omnihouse/geometry/polygon.h"

namespace omnihouse::eval {
namespace {

using Eigen::Vector2d;

// The layout's length of wall j: its WallEstimate, or the corner distance when walls are missing.
double EstimatedLength(const layout::FloorLayout& layout, int j) {
  if (layout.walls.size() == layout.corners.size()) return layout.walls[j].length_cm;
  return (layout.corners[(j + 1) % layout.corners.size()] - layout.corners[j]).norm();
}

double Percent(double error, double real) { return real != 0.0 ? 100.0 * error / real : 0.0; }

// The rigid transform dst_from_src minimizing the summed squared distances of matched points
// (Umeyama 1991 without scaling, in its closed 2-D form: centroids, then the rotation angle from
// the summed cross and dot products of the centred points), and that sum.
struct Alignment {
  geometry::Pose2 dst_from_src;
  double cost_cm2 = 0.0;
};
Alignment Align(const std::vector<Vector2d>& src, const std::vector<Vector2d>& dst) {
  const size_t n = src.size();
  Vector2d src_mean = Vector2d::Zero(), dst_mean = Vector2d::Zero();
  for (size_t i = 0; i < n; ++i) {
    src_mean += src[i];
    dst_mean += dst[i];
  }
  src_mean /= static_cast<double>(n);
  dst_mean /= static_cast<double>(n);
  double dot = 0.0, cross = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Vector2d s = src[i] - src_mean, d = dst[i] - dst_mean;
    dot += s.dot(d);
    cross += s.x() * d.y() - s.y() * d.x();
  }
  Alignment a;
  a.dst_from_src.rotation_rad = std::atan2(cross, dot);
  a.dst_from_src.translation = dst_mean - a.dst_from_src.RotationMatrix() * src_mean;
  for (size_t i = 0; i < n; ++i) a.cost_cm2 += (a.dst_from_src(src[i]) - dst[i]).squaredNorm();
  return a;
}

// The sorted x where the horizontal line at y crosses the polygon's edges (half-open in y, so a
// vertex on the line counts once): consecutive pairs bound the inside (even-odd rule).
void RowCrossings(const std::vector<Vector2d>& polygon, double y, std::vector<double>* xs) {
  xs->clear();
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    const Vector2d& a = polygon[i];
    const Vector2d& b = polygon[(i + 1) % n];
    if ((a.y() <= y) != (b.y() <= y)) xs->push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
  }
  std::sort(xs->begin(), xs->end());
}

double IntervalsLength(const std::vector<double>& xs) {
  double length = 0.0;
  for (size_t i = 0; i + 1 < xs.size(); i += 2) length += xs[i + 1] - xs[i];
  return length;
}

// The length shared by two sorted interval lists [x0, x1], [x2, x3], ...
double OverlapLength(const std::vector<double>& a, const std::vector<double>& b) {
  double length = 0.0;
  size_t i = 0, j = 0;
  while (i + 1 < a.size() && j + 1 < b.size()) {
    length += std::max(0.0, std::min(a[i + 1], b[j + 1]) - std::max(a[i], b[j]));
    if (a[i + 1] < b[j + 1]) {
      i += 2;
    } else {
      j += 2;
    }
  }
  return length;
}

// error / sigma, or nullopt without a usable sigma.
std::optional<double> InSigmas(double error, std::optional<double> sigma) {
  if (!sigma || !(*sigma > 0)) return std::nullopt;
  return error / *sigma;
}

// num / den, and 1 for an empty denominator: nothing to find is all found, nothing claimed is
// nothing claimed wrongly (AccuracyReport::opening_recall).
double VacuousRatio(int num, int den) { return den > 0 ? static_cast<double>(num) / den : 1.0; }

// One estimated opening's errors against the true one it was matched to.
void SetOpeningErrors(const sim::Opening& real, const layout::OpeningEstimate& est, OpeningAccuracy* a) {
  a->type_correct = (est.type == layout::OpeningEstimate::Type::kDoor) == (real.type == sim::Opening::Type::kDoor);
  a->left_error_cm = est.offset_cm - real.offset_cm;
  a->right_error_cm = (est.offset_cm + est.width_cm) - (real.offset_cm + real.width_cm);
  a->bottom_error_cm = est.bottom_cm - real.bottom_cm;
  a->top_error_cm = est.top_cm - real.top_cm;
  a->width_error_cm = est.width_cm - real.width_cm;
  a->max_abs_edge_error_cm = std::max({std::abs(a->left_error_cm), std::abs(a->right_error_cm),
                                       std::abs(a->bottom_error_cm), std::abs(a->top_error_cm)});
  if (est.sigma) {
    a->offset_error_sigmas = InSigmas(a->left_error_cm, est.sigma->offset_cm);
    a->width_error_sigmas = InSigmas(a->width_error_cm, est.sigma->width_cm);
    a->bottom_error_sigmas = InSigmas(a->bottom_error_cm, est.sigma->bottom_cm);
    a->top_error_sigmas = InSigmas(a->top_error_cm, est.sigma->top_cm);
  }
}

// Doors and windows matched on the matched walls (layout wall (k + shift) mod n is room wall k):
// every pair on the same wall whose along-wall intervals overlap is a candidate; the largest
// overlaps are taken first, each opening at most once.
void CompareOpenings(const sim::Room& truth, const layout::FloorLayout& layout, int shift, double target_cm,
                     AccuracyReport* report) {
  const int n = truth.wall_count();
  struct Candidate {
    double overlap_cm;
    int real, est;
  };
  std::vector<Candidate> candidates;
  for (int i = 0; i < static_cast<int>(truth.openings.size()); ++i) {
    const sim::Opening& r = truth.openings[i];
    for (int j = 0; j < static_cast<int>(layout.openings.size()); ++j) {
      const layout::OpeningEstimate& e = layout.openings[j];
      if (e.wall < 0 || e.wall >= n || (e.wall - shift + n) % n != r.wall) continue;
      const double overlap = std::min(r.offset_cm + r.width_cm, e.offset_cm + e.width_cm) - std::max(r.offset_cm, e.offset_cm);
      if (overlap > 0) candidates.push_back({overlap, i, j});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.overlap_cm > b.overlap_cm; });

  report->openings.resize(truth.openings.size());
  for (size_t i = 0; i < truth.openings.size(); ++i) {
    report->openings[i].room_opening = static_cast<int>(i);
    report->openings[i].room_wall = truth.openings[i].wall;
    report->openings[i].type = truth.openings[i].type;
  }
  std::vector<bool> est_used(layout.openings.size(), false);
  for (const Candidate& c : candidates) {
    OpeningAccuracy& a = report->openings[c.real];
    if (a.layout_opening || est_used[c.est]) continue;
    est_used[c.est] = true;
    a.layout_opening = c.est;
    a.layout_wall = layout.openings[c.est].wall;
    a.overlap_cm = c.overlap_cm;
    SetOpeningErrors(truth.openings[c.real], layout.openings[c.est], &a);
  }
  for (size_t j = 0; j < est_used.size(); ++j) {
    if (!est_used[j]) report->unmatched_estimated.push_back(static_cast<int>(j));
  }

  double max_edge = -1.0;
  for (const OpeningAccuracy& a : report->openings) {
    if (!a.layout_opening) continue;
    ++report->openings_matched;
    if (a.type_correct) ++report->openings_typed_correctly;
    max_edge = std::max(max_edge, a.max_abs_edge_error_cm);
  }
  if (max_edge >= 0) report->opening_max_abs_edge_error_cm = max_edge;
  report->opening_recall = VacuousRatio(report->openings_typed_correctly, report->openings_real);
  report->opening_precision = VacuousRatio(report->openings_typed_correctly, report->openings_estimated);
  report->openings_target_met = *report->opening_recall == 1.0 && *report->opening_precision == 1.0 &&
                                report->opening_max_abs_edge_error_cm.value_or(0.0) <= target_cm;
}

}  // namespace

std::string EvaluateOptions::Check() const {
  if (!(iou_row_cm > 0 && std::isfinite(iou_row_cm))) return "iou_row_cm must be positive and finite";
  if (room_from_gcs_guess && !(room_from_gcs_guess->translation.allFinite() && std::isfinite(room_from_gcs_guess->rotation_rad)))
    return "room_from_gcs_guess must be finite";
  if (!(opening_edge_target_cm >= 0 && std::isfinite(opening_edge_target_cm)))
    return "opening_edge_target_cm must be non-negative and finite";
  return {};
}

double PolygonOverlap::Iou() const {
  const double uni = area_a + area_b - intersection;
  return uni > 0 ? intersection / uni : 0.0;
}

PolygonOverlap PolygonOverlapAreas(const std::vector<Vector2d>& a, const std::vector<Vector2d>& b, double row_cm) {
  PolygonOverlap overlap;
  if (a.size() < 3 && b.size() < 3) return overlap;
  double y_min = std::numeric_limits<double>::infinity(), y_max = -y_min;
  for (const auto* polygon : {&a, &b}) {
    if (polygon->size() < 3) continue;
    for (const Vector2d& p : *polygon) {
      y_min = std::min(y_min, p.y());
      y_max = std::max(y_max, p.y());
    }
  }
  if (!(y_max > y_min)) return overlap;
  const long rows = std::max(1L, static_cast<long>(std::ceil((y_max - y_min) / row_cm)));
  const double dy = (y_max - y_min) / static_cast<double>(rows);
  std::vector<double> xa, xb;
  for (long r = 0; r < rows; ++r) {
    const double y = y_min + (static_cast<double>(r) + 0.5) * dy;
    if (a.size() >= 3) RowCrossings(a, y, &xa); else xa.clear();
    if (b.size() >= 3) RowCrossings(b, y, &xb); else xb.clear();
    overlap.area_a += IntervalsLength(xa);
    overlap.area_b += IntervalsLength(xb);
    overlap.intersection += OverlapLength(xa, xb);
  }
  // Each row's lengths stand for a strip dy high.
  overlap.area_a *= dy;
  overlap.area_b *= dy;
  overlap.intersection *= dy;
  return overlap;
}

double PolygonIou(const std::vector<Vector2d>& a, const std::vector<Vector2d>& b, double row_cm) {
  return PolygonOverlapAreas(a, b, row_cm).Iou();
}

AccuracyReport Evaluate(const sim::Room& truth, const layout::FloorLayout& layout, const EvaluateOptions& options) {
  if (const std::string e = options.Check(); !e.empty()) throw std::invalid_argument("eval::Evaluate: " + e);
  AccuracyReport report;
  const int n = truth.wall_count();
  const int m = static_cast<int>(layout.corners.size());
  report.room_walls = n;
  report.layout_walls = m;
  for (int k = 0; k < n; ++k) report.perimeter_real_cm += truth.WallLength(k);
  for (int j = 0; j < m; ++j) report.perimeter_estimated_cm += EstimatedLength(layout, j);
  report.perimeter_error_percent = Percent(report.perimeter_estimated_cm - report.perimeter_real_cm, report.perimeter_real_cm);
  report.area_real_cm2 = geometry::SignedArea(truth.corners);
  report.area_estimated_cm2 = m >= 3 ? geometry::SignedArea(layout.corners) : 0.0;
  report.area_error_percent = Percent(report.area_estimated_cm2 - report.area_real_cm2, report.area_real_cm2);

  const geometry::Pose2 guess = options.room_from_gcs_guess.value_or(
      geometry::GcsFromVehicle(truth.start.x_cm, truth.start.y_cm, truth.start.heading_rad));
  report.room_from_gcs = guess;
  report.walls_matched = n == m && n >= 3;
  if (report.walls_matched) {
    std::vector<Vector2d> src(n);
    std::vector<Alignment> by_shift(n);
    double best_cost = std::numeric_limits<double>::infinity();
    for (int s = 0; s < n; ++s) {
      for (int k = 0; k < n; ++k) src[k] = layout.corners[(k + s) % n];
      by_shift[s] = Align(src, truth.corners);
      best_cost = std::min(best_cost, by_shift[s].cost_cm2);
    }
    // Among the shifts as good as the best (a symmetric room), the alignment nearest the guess.
    const double tie = best_cost + 1e-9 * (1.0 + best_cost) + 1e-6;
    double best_distance = std::numeric_limits<double>::infinity();
    for (int s = 0; s < n; ++s) {
      if (by_shift[s].cost_cm2 > tie) continue;
      const geometry::Pose2& p = by_shift[s].dst_from_src;
      const double distance = std::abs(geometry::NormalizeAngle(p.rotation_rad - guess.rotation_rad)) * 1e6 +
                              (p.translation - guess.translation).norm();
      if (distance < best_distance) {
        best_distance = distance;
        report.shift = s;
      }
    }
    report.room_from_gcs = by_shift[report.shift].dst_from_src;
    report.aligned_by_corners = true;
    report.corner_rms_cm = std::sqrt(by_shift[report.shift].cost_cm2 / n);

    double sum_abs = 0.0, max_abs = -1.0;
    for (int k = 0; k < n; ++k) {
      WallAccuracy w;
      w.room_wall = k;
      w.layout_wall = (k + report.shift) % n;
      w.real_cm = truth.WallLength(k);
      w.estimated_cm = EstimatedLength(layout, w.layout_wall);
      w.error_cm = w.estimated_cm - w.real_cm;
      w.error_percent = Percent(w.error_cm, w.real_cm);
      w.sigma_cm = layout.walls[static_cast<size_t>(w.layout_wall)].sigma_cm;
      w.error_sigmas = InSigmas(w.error_cm, w.sigma_cm);
      sum_abs += std::abs(w.error_percent);
      if (std::abs(w.error_percent) > max_abs) {
        max_abs = std::abs(w.error_percent);
        report.worst_wall = k;
      }
      report.walls.push_back(w);
    }
    report.mean_abs_error_percent = sum_abs / n;
    report.max_abs_error_percent = max_abs;
  }

  std::vector<Vector2d> placed;
  placed.reserve(layout.corners.size());
  for (const Vector2d& p : layout.corners) placed.push_back(report.room_from_gcs(p));
  report.iou_row_cm = options.iou_row_cm;
  const PolygonOverlap floor = PolygonOverlapAreas(truth.corners, placed, options.iou_row_cm);
  report.iou_2d = floor.Iou();

  report.ceiling_real_cm = truth.ceiling_height_cm;
  if (layout.ceiling_height_cm) {
    report.ceiling_estimated_cm = *layout.ceiling_height_cm;
    report.ceiling_error_cm = *layout.ceiling_height_cm - truth.ceiling_height_cm;
    report.ceiling_error_percent = Percent(*report.ceiling_error_cm, truth.ceiling_height_cm);
    report.ceiling_error_sigmas = InSigmas(*report.ceiling_error_cm, layout.ceiling_sigma_cm);
    // Two prisms standing on the same floor share the overlap of their floors up to the lower ceiling.
    const double h_r = truth.ceiling_height_cm, h_e = *layout.ceiling_height_cm;
    const double shared = floor.intersection * std::min(h_r, h_e);
    const double uni = floor.area_a * h_r + floor.area_b * h_e - shared;
    report.iou_3d = uni > 0 ? shared / uni : 0.0;
  }
  report.ceiling_sigma_cm = layout.ceiling_sigma_cm;

  report.mopboard_real_cm = truth.mopboard_height_cm;
  if (layout.mopboard_height_cm) {
    report.mopboard_estimated_cm = *layout.mopboard_height_cm;
    report.mopboard_error_cm = *layout.mopboard_height_cm - truth.mopboard_height_cm;
    report.mopboard_error_percent = Percent(*report.mopboard_error_cm, truth.mopboard_height_cm);
  }

  report.openings_real = static_cast<int>(truth.openings.size());
  report.openings_estimated = static_cast<int>(layout.openings.size());
  report.opening_edge_target_cm = options.opening_edge_target_cm;
  report.openings_compared = report.walls_matched;
  if (report.openings_compared) CompareOpenings(truth, layout, report.shift, options.opening_edge_target_cm, &report);
  return report;
}

std::vector<std::string> MissedTargets(const AccuracyReport& r, const AccuracyTargets& t) {
  std::vector<std::string> missed;
  if (!r.walls_matched || !r.mean_abs_error_percent || !r.max_abs_error_percent) {
    missed.push_back(fmt::format("walls not matched ({} in the room, {} in the layout)", r.room_walls, r.layout_walls));
  } else {
    // Written !(x <= target) throughout, so that a NaN figure counts as missed.
    if (!(*r.mean_abs_error_percent <= t.mean_wall_percent))
      missed.push_back(fmt::format("mean wall {:.3f} % > {:g} %", *r.mean_abs_error_percent, t.mean_wall_percent));
    if (!(*r.max_abs_error_percent <= t.worst_wall_percent))
      missed.push_back(fmt::format("worst wall {:.3f} % > {:g} %", *r.max_abs_error_percent, t.worst_wall_percent));
  }
  if (!(std::abs(r.perimeter_error_percent) <= t.perimeter_percent))
    missed.push_back(fmt::format("perimeter {:+.3f} % beyond {:g} %", r.perimeter_error_percent, t.perimeter_percent));
  if (!r.ceiling_error_percent) {
    missed.push_back("no ceiling height");
  } else if (!(std::abs(*r.ceiling_error_percent) <= t.ceiling_percent)) {
    missed.push_back(fmt::format("ceiling {:+.2f} % beyond {:g} %", *r.ceiling_error_percent, t.ceiling_percent));
  }
  if (r.openings_compared && !r.openings_target_met) {
    missed.push_back(fmt::format("openings: {} of {} typed right, {} extra, worst edge {}", r.openings_typed_correctly,
                                 r.openings_real, r.unmatched_estimated.size(),
                                 r.opening_max_abs_edge_error_cm ? fmt::format("{:.2f} cm", *r.opening_max_abs_edge_error_cm) : "—"));
  }
  return missed;
}

}  // namespace omnihouse::eval
