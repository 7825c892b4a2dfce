// SPDX-License-Identifier: MIT
#include "omnihouse/vision/checkerboard_corners.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace omnihouse::vision {
namespace {

// Normalised correlation of two patches of one size (0 when either is flat).
double Correlation(const cv::Mat& a, const cv::Mat& b) {
  const cv::Scalar ma = cv::mean(a), mb = cv::mean(b);
  const cv::Mat da = a - ma[0], db = b - mb[0];
  const double n = std::sqrt(da.dot(da) * db.dot(db));
  return n > 0 ? da.dot(db) / n : 0.0;
}

// A number with `digits` decimals, for messages.
std::string Fixed(double x, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, x);
  return buffer;
}

}  // namespace

std::string CornerRefinementOptions::Check() const {
  if (!(window_share > 0 && window_share <= 0.5)) return "window_share must be in (0, 0.5]";
  if (min_half_window_px < 1 || max_half_window_px > 20 || min_half_window_px > max_half_window_px)
    return "need 1 <= min_half_window_px <= max_half_window_px <= 20";
  if (!(move_share > 0 && move_share <= 3)) return "move_share must be in (0, 3]";
  if (!(min_point_symmetry >= -1 && min_point_symmetry <= 1)) return "min_point_symmetry must be in [-1, 1]";
  if (!(max_quarter_symmetry >= -1 && max_quarter_symmetry <= 1)) return "max_quarter_symmetry must be in [-1, 1]";
  if (!(merge_px >= 0 && std::isfinite(merge_px))) return "merge_px must be finite and >= 0";
  if (max_iterations < 1) return "max_iterations must be >= 1";
  if (!(epsilon_px > 0 && std::isfinite(epsilon_px))) return "epsilon_px must be finite and > 0";
  return "";
}

CornerRefinement RefineCorners(const cv::Mat& image, const camera::CheckerboardView& view,
                               const CornerRefinementOptions& options) {
  if (std::string e = options.Check(); !e.empty()) throw std::invalid_argument("RefineCorners: " + e);
  if (image.empty() || (image.type() != CV_8UC1 && image.type() != CV_8UC3))
    throw std::invalid_argument("RefineCorners: the image must be a non-empty CV_8UC1 or CV_8UC3");
  if (view.board_points_mm.size() != view.image_points_px.size())
    throw std::invalid_argument("RefineCorners: board and image point lists differ in length");
  cv::Mat grey;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else grey = image;
  cv::Mat grey_f;
  grey.convertTo(grey_f, CV_32F);

  const std::vector<Eigen::Vector2d>& in = view.image_points_px;
  const size_t n = in.size();
  CornerRefinement out;
  out.corners.resize(n);
  for (size_t i = 0; i < n; ++i) {
    RefinedCorner& c = out.corners[i];
    c.from_px = c.to_px = in[i];
    const Eigen::Vector2d& p = in[i];
    if (!p.allFinite()) {
      c.rejected_because = "not a finite pixel";
      continue;
    }
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < n; ++j)
      if (j != i && in[j].allFinite()) nearest = std::min(nearest, (in[j] - in[i]).norm());
    // Clamped in double: a lone corner's nearest neighbour is at infinity.
    const int w = static_cast<int>(std::floor(std::clamp(options.window_share * nearest,
                                                         static_cast<double>(options.min_half_window_px),
                                                         static_cast<double>(options.max_half_window_px))));
    // The search may wander a window's width: its window must stay inside the image there too.
    if (!(p.x() - 2 * w >= 0 && p.y() - 2 * w >= 0 && p.x() + 2 * w <= grey.cols - 1 && p.y() + 2 * w <= grey.rows - 1)) {
      c.rejected_because = "too near the image's border for its window";
      continue;
    }
    std::vector<cv::Point2f> pt{cv::Point2f(static_cast<float>(p.x()), static_cast<float>(p.y()))};
    try {
      cv::cornerSubPix(grey, pt, cv::Size(w, w), cv::Size(-1, -1),
                       cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, options.max_iterations,
                                        options.epsilon_px));
    } catch (const cv::Exception&) {
      c.rejected_because = "cornerSubPix could not search there";
      continue;
    }
    c.to_px = Eigen::Vector2d(pt[0].x, pt[0].y);
    if (!c.to_px.allFinite() || c.moved_px() > options.move_share * w) {
      c.rejected_because = "moved " + Fixed(c.moved_px(), 1) + " px, beyond its " + std::to_string(w) + " px window";
      continue;
    }
    cv::Mat patch, half_turn, quarter_turn;
    cv::getRectSubPix(grey_f, cv::Size(2 * w + 1, 2 * w + 1), pt[0], patch, CV_32F);
    cv::flip(patch, half_turn, -1);
    cv::rotate(patch, quarter_turn, cv::ROTATE_90_CLOCKWISE);
    c.point_symmetry = Correlation(patch, half_turn);
    c.quarter_symmetry = Correlation(patch, quarter_turn);
    if (c.point_symmetry < options.min_point_symmetry || c.quarter_symmetry > options.max_quarter_symmetry) {
      c.rejected_because = "no saddle there (symmetry " + Fixed(c.point_symmetry, 2) + " turned 180 deg, " +
                            Fixed(c.quarter_symmetry, 2) + " turned 90 deg)";
      continue;
    }
    c.kept = true;
  }
  // Two starts that found the same saddle: which corner it is cannot be told. Only corners whose
  // search stayed in its window and found a saddle compete (one that wandered off onto a
  // neighbour's saddle is already rejected and must not take the neighbour with it).
  std::vector<bool> on_saddle(n);
  for (size_t i = 0; i < n; ++i) on_saddle[i] = out.corners[i].kept;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      RefinedCorner &a = out.corners[i], &b = out.corners[j];
      if (!on_saddle[i] || !on_saddle[j] || (a.to_px - b.to_px).norm() > options.merge_px) continue;
      if (a.kept) a.rejected_because = "found the same saddle as corner " + std::to_string(j);
      if (b.kept) b.rejected_because = "found the same saddle as corner " + std::to_string(i);
      a.kept = b.kept = false;
    }
  out.view.name = view.name;
  for (size_t i = 0; i < n; ++i) {
    if (!out.corners[i].kept) {
      ++out.rejected;
      continue;
    }
    out.view.board_points_mm.push_back(view.board_points_mm[i]);
    out.view.image_points_px.push_back(out.corners[i].to_px);
  }
  return out;
}

}  // namespace omnihouse::vision
