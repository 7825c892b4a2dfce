// SPDX-License-Identifier: MIT
#include "omnihouse/navigation/floor_parallax.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace omnihouse::navigation {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The image's colour at a sub-pixel position, bilinear, each channel in [0, 1]; nullopt off the image.
std::optional<Eigen::Array3d> ColourAt(const cv::Mat& image, const Eigen::Vector2d& px) {
  const double x = px.x(), y = px.y();
  if (!(x >= 0.0 && y >= 0.0 && x < image.cols - 1 && y < image.rows - 1)) return std::nullopt;
  const int u = static_cast<int>(x), v = static_cast<int>(y);
  const double fx = x - u, fy = y - v;
  Eigen::Array3d c = Eigen::Array3d::Zero();
  for (int dv = 0; dv < 2; ++dv)
    for (int du = 0; du < 2; ++du) {
      const cv::Vec3b& b = image.at<cv::Vec3b>(v + dv, u + du);
      const double w = (du ? fx : 1.0 - fx) * (dv ? fy : 1.0 - fy);
      c += w * Eigen::Array3d(b[0], b[1], b[2]);
    }
  return c / 255.0;
}

}  // namespace

std::string FloorParallaxOptions::Check() const {
  if (!(min_baseline_cm > 0.0)) return "floor_parallax.min_baseline_cm: expected > 0";
  if (!(skip_deg >= 0.0 && step_deg > 0.0 && span_deg > skip_deg))
    return "floor_parallax: expected skip_deg >= 0, step_deg > 0 and span_deg > skip_deg";
  if (!(max_beyond_cm > 0.0)) return "floor_parallax.max_beyond_cm: expected > 0";
  if (min_samples < 1) return "floor_parallax.min_samples: expected >= 1";
  if (!(min_ratio >= 1.0 && min_difference >= 0.0)) return "floor_parallax: expected min_ratio >= 1 and min_difference >= 0";
  if (!(max_gain >= 1.0)) return "floor_parallax.max_gain: expected >= 1";
  if (!(max_side_cm > 0.0 && max_range_cm > 0.0)) return "floor_parallax: expected max_side_cm > 0 and max_range_cm > 0";
  if (min_run < 1 || !(max_gap_cm > 0.0) || !(grow_cm >= 0.0))
    return "floor_parallax: expected min_run >= 1, max_gap_cm > 0 and grow_cm >= 0";
  return {};
}

BeyondTest WhatLiesBeyond(const Perception& perception, const cv::Mat& now, const cv::Mat& before,
                          const geometry::Pose2& before_from_now, const Eigen::Vector2d& p_in_local,
                          const FloorParallaxOptions& options) {
  BeyondTest test;
  const double height = perception.rig().options().lower_focal_height_cm;
  const double range = p_in_local.norm();
  if (!(range > 0.0) || now.type() != CV_8UC3 || before.type() != CV_8UC3) return test;
  const Eigen::Vector2d along = p_in_local / range;
  const Eigen::Vector2d foot_before = before_from_now(p_in_local);
  const double depression = std::atan2(height, range);
  std::vector<Eigen::Array3d> seen, floor, standing;
  for (double a = options.skip_deg; a <= options.span_deg + 1e-9; a += options.step_deg) {
    const double below = depression - a * kDeg;
    if (below <= 0.0) break;
    const double r = height / std::tan(below);  // the floor point of this sample's pixel
    if (r - range > options.max_beyond_cm) break;
    const Eigen::Vector2d floor_now = r * along;
    const std::optional<Eigen::Vector2d> px_now = perception.PixelOf(floor_now, 0.0);
    const std::optional<Eigen::Vector2d> px_floor = perception.PixelOf(before_from_now(floor_now), 0.0);
    const std::optional<Eigen::Vector2d> px_standing = perception.PixelOf(foot_before, height * (1.0 - range / r));
    if (!px_now || !px_floor || !px_standing) continue;
    const auto c_now = ColourAt(now, *px_now), c_floor = ColourAt(before, *px_floor),
               c_standing = ColourAt(before, *px_standing);
    if (!c_now || !c_floor || !c_standing) continue;
    seen.push_back(*c_now);
    floor.push_back(*c_floor);
    standing.push_back(*c_standing);
  }
  test.samples = static_cast<int>(seen.size());
  if (test.samples == 0) return test;
  auto mismatch = [&](const std::vector<Eigen::Array3d>& predicted) {
    double sum_seen = 0.0, sum_predicted = 0.0;
    for (size_t i = 0; i < seen.size(); ++i) sum_seen += seen[i].sum(), sum_predicted += predicted[i].sum();
    const double gain = sum_predicted > 0.0 ? std::clamp(sum_seen / sum_predicted, 1.0 / options.max_gain, options.max_gain) : 1.0;
    double sum = 0.0;
    for (size_t i = 0; i < seen.size(); ++i) sum += (seen[i] - gain * predicted[i]).abs().mean();
    return sum / static_cast<double>(seen.size());
  };
  test.floor_mismatch = mismatch(floor);
  test.standing_mismatch = mismatch(standing);
  if (test.samples < options.min_samples) return test;
  auto wins = [&](double winner, double loser) {
    return loser >= options.min_ratio * winner && loser - winner >= options.min_difference;
  };
  if (wins(test.floor_mismatch, test.standing_mismatch)) test.verdict = Beyond::kFloor;
  else if (wins(test.standing_mismatch, test.floor_mismatch)) test.verdict = Beyond::kStanding;
  return test;
}

std::vector<char> FloorRuns(const std::vector<Eigen::Vector2d>& ordered_points, const std::vector<Beyond>& verdicts,
                            const FloorParallaxOptions& options) {
  const size_t n = std::min(ordered_points.size(), verdicts.size());
  std::vector<char> runs(ordered_points.size(), 0);
  auto near = [&](size_t a, size_t b) { return (ordered_points[b] - ordered_points[a]).norm() <= options.max_gap_cm; };
  for (size_t begin = 0; begin < n;) {
    if (verdicts[begin] != Beyond::kFloor) {
      ++begin;
      continue;
    }
    size_t last = begin;  // the run's last point found on the floor
    int count = 1;
    for (;;) {
      const size_t next = last + 1;
      if (next < n && verdicts[next] == Beyond::kFloor && near(last, next)) {
        last = next, ++count;
      } else if (next + 1 < n && verdicts[next] == Beyond::kUnknown && verdicts[next + 1] == Beyond::kFloor &&
                 near(last, next) && near(next, next + 1)) {
        last = next + 1, ++count;
      } else {
        break;
      }
    }
    if (count >= options.min_run) {
      std::fill(runs.begin() + begin, runs.begin() + last + 1, 1);
      if (options.grow_cm > 0.0) {
        // The line through the run's points found on the floor (their principal direction).
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        for (size_t i = begin; i <= last; ++i)
          if (verdicts[i] == Beyond::kFloor) mean += ordered_points[i];
        mean /= count;
        Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
        for (size_t i = begin; i <= last; ++i)
          if (verdicts[i] == Beyond::kFloor) scatter += (ordered_points[i] - mean) * (ordered_points[i] - mean).transpose();
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(scatter);
        const Eigen::Vector2d normal = eigen.eigenvectors().col(0);  // the smaller eigenvalue's
        auto continues = [&](size_t from, size_t to) {
          return verdicts[to] == Beyond::kUnknown && near(from, to) &&
                 std::abs(normal.dot(ordered_points[to] - mean)) <= options.grow_cm;
        };
        for (size_t i = last; i + 1 < n && continues(i, i + 1); ++i) runs[i + 1] = 1, last = i + 1;
        for (size_t i = begin; i > 0 && continues(i, i - 1); --i) runs[i - 1] = 1;
      }
    }
    begin = last + 1;
  }
  return runs;
}

}  // namespace omnihouse::navigation
