// SPDX-License-Identifier: MIT
#pragma once

// What the radial-scan detectors (mopboard_detector, floor_boundary) check alike: the scan range,
// the annulus, the mask and gamma of their options, the preconditions of their input, and how far
// a scan line can reach. Internal to vision/.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

namespace omnihouse::vision::internal {

// The first violated rule of the options every radial scan shares, or "".
inline std::string ScanOptionsProblem(double scan_start_deg, double scan_end_deg, double angular_step_deg,
                                      double inner_radius_px, double outer_radius_px, const cv::Mat& vehicle_mask,
                                      double gamma) {
  if (!std::isfinite(scan_start_deg) || !std::isfinite(scan_end_deg)) return "scan_start_deg and scan_end_deg must be finite";
  if (!(scan_end_deg > scan_start_deg)) return "scan_end_deg must be greater than scan_start_deg";
  if (scan_end_deg - scan_start_deg > 360.0) return "scan range (scan_end_deg - scan_start_deg) must be at most 360";
  if (!(angular_step_deg > 0.0 && angular_step_deg <= 90.0)) return "angular_step_deg must be in (0, 90]";
  if (!std::isfinite(inner_radius_px) || inner_radius_px < 0.0) return "inner_radius_px must be finite and >= 0";
  if (!(outer_radius_px > inner_radius_px)) return "outer_radius_px must be greater than inner_radius_px";
  if (!vehicle_mask.empty() && vehicle_mask.type() != CV_8UC1) return "vehicle_mask must be empty or CV_8UC1";
  if (!(gamma > 0.0 && gamma <= 10.0)) return "gamma must be in (0, 10]";
  return "";
}

// Broken preconditions are the caller's bug, not bad external input: throws std::invalid_argument
// "<who>: <rule>" unless the options are valid (`problem` empty), the image non-empty 8-bit with 1
// or 3 channels, the mask empty or of its size, and the centre finite.
inline void RequireScanInput(const char* who, const std::string& problem, const cv::Mat& image,
                             const cv::Mat& vehicle_mask, const Eigen::Vector2d& center_px) {
  auto require = [who](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument(std::string(who) + ": " + what);
  };
  require(problem.empty(), "invalid options: " + problem);
  require(!image.empty() && (image.type() == CV_8UC1 || image.type() == CV_8UC3), "image must be non-empty CV_8UC1 or CV_8UC3");
  require(vehicle_mask.empty() || vehicle_mask.size() == image.size(), "vehicle_mask must be empty or of the image's size");
  require(center_px.allFinite(), "center_px must be finite");
}

// The radius (px) beyond which no scan line from center_px is still inside an image of this size.
inline double FarthestCornerRadius(const cv::Size& size, const Eigen::Vector2d& center_px) {
  return std::hypot(std::max(center_px.x(), size.width - 1 - center_px.x()),
                    std::max(center_px.y(), size.height - 1 - center_px.y())) + 1.0;
}

}  // namespace omnihouse::vision::internal
