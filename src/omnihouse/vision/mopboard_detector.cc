// SPDX-License-Identifier: MIT
#include "omnihouse/vision/mopboard_detector.h"
#include "omnihouse/vision/scan_checks.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace omnihouse::vision {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The Alg. 4.1 scan of one line over the binary image (0 = black): the first black pixel p at
// radius >= r_begin followed by >= min_run black pixels, stopping at r_end. Pixels are visited
// once each in order of radius (the digital line of rounded positions); masked pixels are never
// black. With floor_first, p must follow an unmasked white (floor) pixel: a dark pixel right where
// the line leaves the vehicle mask is not an edge, since the floor before it is hidden.
struct ScanHit {
  Eigen::Vector2i pixel;
  double radius_px;
};
// std::lround, inlined (the libm call dominated the scan): half-way cases away from zero. For the
// scan's coordinates (|x| < 2^52) the integer conversion truncates exactly and x - trunc(x) is
// exact, so the result is std::lround's.
inline long RoundHalfAway(double x) {
  const double t = static_cast<double>(static_cast<long>(x));
  const double f = x - t;
  return static_cast<long>(f >= 0.5 ? t + 1.0 : (f <= -0.5 ? t - 1.0 : t));
}

std::optional<ScanHit> ScanLine(const cv::Mat& binary, const cv::Mat& mask, const Eigen::Vector2d& center,
                                const Eigen::Vector2d& dir, double r_begin, double r_end, int min_run,
                                bool floor_first) {
  std::optional<ScanHit> candidate;
  int run = 0;  // black pixels after the candidate
  bool armed = !floor_first;  // whether a black pixel may start a candidate
  Eigen::Vector2i last(-1, -1);
  const bool has_mask = !mask.empty();
  const int cols = binary.cols, rows = binary.rows;
  const std::uint8_t* const bin_data = binary.data;
  const size_t bin_step = binary.step[0];
  const std::uint8_t* const mask_data = has_mask ? mask.data : nullptr;
  const size_t mask_step = has_mask ? mask.step[0] : 0;
  for (double r = std::max(0.0, r_begin); r <= r_end; r += 0.5) {
    const Eigen::Vector2d q = center + r * dir;
    const Eigen::Vector2i p(static_cast<int>(RoundHalfAway(q.x())), static_cast<int>(RoundHalfAway(q.y())));
    if (p == last) continue;
    last = p;
    if (p.x() < 0 || p.y() < 0 || p.x() >= cols || p.y() >= rows) break;
    const bool masked = has_mask && mask_data[p.y() * mask_step + p.x()] != 0;
    const bool black = !masked && bin_data[p.y() * bin_step + p.x()] == 0;
    if (!black) {
      candidate.reset();
      run = 0;
      armed = !floor_first || !masked;
      continue;
    }
    if (!candidate) {
      if (!armed) continue;
      candidate = ScanHit{p, r};  // Alg. 4.1 Step 5.1: the first intersection black pixel p.
    } else if (++run >= min_run) {
      return candidate;  // Alg. 4.1 Step 5.2: p is followed by >= 10 consecutive black pixels.
    }
  }
  return std::nullopt;
}

// Bilinear sample at (u, v), clamped to the border, of the linear image lut[g] of an 8-bit image g
// (the linear values are looked up per sample instead of converting the whole image first).
float Bilinear(const cv::Mat& image, const std::array<float, 256>& lut, double u, double v) {
  u = std::clamp(u, 0.0, image.cols - 1.000001);
  v = std::clamp(v, 0.0, image.rows - 1.000001);
  const int x0 = static_cast<int>(u), y0 = static_cast<int>(v);
  const float fx = static_cast<float>(u - x0), fy = static_cast<float>(v - y0);
  const std::uint8_t* r0 = image.ptr<std::uint8_t>(y0);
  const std::uint8_t* r1 = image.ptr<std::uint8_t>(std::min(y0 + 1, image.rows - 1));
  const int x1 = std::min(x0 + 1, image.cols - 1);
  return (1 - fy) * ((1 - fx) * lut[r0[x0]] + fx * lut[r0[x1]]) + fy * ((1 - fx) * lut[r1[x0]] + fx * lut[r1[x1]]);
}

// The sub-pixel edge radius near r0 (the integer edge's radius): the outermost half-way crossing
// of the linear intensity between the floor level (mean over [r0 - 6, r0 - 2]) and the mopboard
// level (mean over [r0 + 2, r0 + 6]) within [r0 - 2, r0 + 2], interpolated linearly between
// samples 0.25 px apart. nullopt when the levels do not show a falling edge.
std::optional<double> SubpixelRadius(const cv::Mat& gray, const std::array<float, 256>& lut,
                                     const Eigen::Vector2d& center, const Eigen::Vector2d& dir, double r0) {
  auto at = [&](double r) {
    const Eigen::Vector2d q = center + r * dir;
    return static_cast<double>(Bilinear(gray, lut, q.x(), q.y()));
  };
  auto mean = [&](double a, double b) {
    double s = 0;
    int n = 0;
    for (double r = a; r <= b + 1e-9; r += 0.5, ++n) s += at(r);
    return s / n;
  };
  const double floor_level = mean(r0 - 6, r0 - 2), band_level = mean(r0 + 2, r0 + 6);
  if (!(floor_level > band_level)) return std::nullopt;
  const double mid = 0.5 * (floor_level + band_level);
  constexpr double kStep = 0.25;
  double prev_r = r0 - 2, prev = at(prev_r) - mid;
  std::optional<double> found;
  for (double r = prev_r + kStep; r <= r0 + 2 + 1e-9; r += kStep) {
    const double cur = at(r) - mid;
    if (prev > 0 && cur <= 0) found = prev_r + kStep * prev / (prev - cur);  // falling crossing
    prev = cur;
    prev_r = r;
  }
  return found;
}

}  // namespace

std::string MopboardDetectorOptions::Check() const {
  if (threshold && (*threshold < 0 || *threshold > 255)) return "threshold must be in [0, 255]";
  if (morphology_kernel_px < 1 || morphology_kernel_px > 15 || morphology_kernel_px % 2 == 0)
    return "morphology_kernel_px must be odd and in [1, 15]";
  if (std::string p = internal::ScanOptionsProblem(scan_start_deg, scan_end_deg, angular_step_deg, inner_radius_px,
                                                   outer_radius_px, vehicle_mask, gamma);
      !p.empty())
    return p;
  if (min_black_run_px < 1 || min_black_run_px > 1000) return "min_black_run_px must be in [1, 1000]";
  if (thesis_mode && !threshold) return "thesis_mode needs a fixed threshold (Alg. 4.1 Step 2's T)";
  return "";
}

std::optional<int> OtsuThreshold(const cv::Mat& image, const cv::Mat& mask) {
  std::array<double, 256> hist{};
  double n = 0;
  for (int y = 0; y < image.rows; ++y) {
    const std::uint8_t* g = image.ptr<std::uint8_t>(y);
    const std::uint8_t* m = mask.empty() ? nullptr : mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < image.cols; ++x)
      if (!m || m[x]) ++hist[g[x]], ++n;
  }
  if (n == 0) return std::nullopt;
  double total = 0;
  for (int g = 0; g < 256; ++g) total += g * hist[g];
  // T splits {g < T} from {g >= T}; maximize w0 w1 (mu0 - mu1)^2.
  double w0 = 0, sum0 = 0, best = -1;
  int best_t = -1;
  for (int t = 1; t < 256; ++t) {
    w0 += hist[t - 1];
    sum0 += (t - 1) * hist[t - 1];
    const double w1 = n - w0;
    if (w0 == 0 || w1 == 0) continue;
    const double d = sum0 / w0 - (total - sum0) / w1;
    const double between = w0 * w1 * d * d;
    if (between > best) best = between, best_t = t;
  }
  if (best_t < 0) return std::nullopt;
  return best_t;
}

std::vector<EdgePoint> DetectMopboardEdges(const cv::Mat& image, const Eigen::Vector2d& center_px,
                                           const MopboardDetectorOptions& options) {
  internal::RequireScanInput("DetectMopboardEdges", options.Check(), image, options.vehicle_mask, center_px);

  // Alg. 4.1 Step 1: transform I_k into a gray version I_G.
  cv::Mat gray;
  if (image.channels() == 3) cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  else gray = image;

  const bool thesis = options.thesis_mode;
  const double r_inner = thesis ? 0.0 : options.inner_radius_px;
  // Farthest image corner: no scan line gets beyond it.
  const double r_image = internal::FarthestCornerRadius(gray.size(), center_px);
  const double r_outer = std::min(options.outer_radius_px, r_image);

  // The region processed: the whole image (thesis) or the annulus' bounding box (improved).
  cv::Rect roi(0, 0, gray.cols, gray.rows);
  if (!thesis) {
    const int pad = options.morphology_kernel_px;
    const int x0 = std::max(0, static_cast<int>(std::floor(center_px.x() - r_outer)) - pad);
    const int y0 = std::max(0, static_cast<int>(std::floor(center_px.y() - r_outer)) - pad);
    const int x1 = std::min(gray.cols, static_cast<int>(std::ceil(center_px.x() + r_outer)) + pad + 1);
    const int y1 = std::min(gray.rows, static_cast<int>(std::ceil(center_px.y() + r_outer)) + pad + 1);
    if (x1 <= x0 || y1 <= y0) return {};
    roi = cv::Rect(x0, y0, x1 - x0, y1 - y0);
  }
  const cv::Mat gray_roi = gray(roi);
  const Eigen::Vector2d center_roi = center_px - Eigen::Vector2d(roi.x, roi.y);
  const cv::Mat mask_roi = options.vehicle_mask.empty() ? cv::Mat() : options.vehicle_mask(roi);

  // The annulus (improved mode): inner <= r <= outer, outside the vehicle mask.
  cv::Mat annulus;
  if (!thesis) {
    annulus = cv::Mat::zeros(gray_roi.size(), CV_8UC1);
    const double lo2 = r_inner * r_inner, hi2 = r_outer * r_outer;
    for (int y = 0; y < annulus.rows; ++y) {
      std::uint8_t* a = annulus.ptr<std::uint8_t>(y);
      const std::uint8_t* m = mask_roi.empty() ? nullptr : mask_roi.ptr<std::uint8_t>(y);
      const double dy = y - center_roi.y();
      for (int x = 0; x < annulus.cols; ++x) {
        const double dx = x - center_roi.x(), r2 = dx * dx + dy * dy;
        a[x] = (r2 >= lo2 && r2 <= hi2 && (!m || !m[x])) ? 255 : 0;
      }
    }
  }

  // Alg. 4.1 Step 2: g >= T white, else black (T given, or Otsu's inside the annulus).
  int threshold = 0;
  if (options.threshold) {
    threshold = *options.threshold;
  } else {
    const std::optional<int> otsu = OtsuThreshold(gray_roi, annulus);
    if (!otsu) return {};  // an empty or uniform annulus has no edge
    threshold = *otsu;
  }
  cv::Mat binary;
  cv::threshold(gray_roi, binary, threshold - 0.5, 255, cv::THRESH_BINARY);
  // Outside the annulus counts as white so that the robot's dark body and the black off-mirror
  // border do not grow into the floor by the morphology.
  if (!thesis) binary.setTo(255, annulus == 0);

  if (options.morphology_kernel_px > 1) {
    const cv::Mat kernel =
        cv::getStructuringElement(cv::MORPH_RECT, cv::Size(options.morphology_kernel_px, options.morphology_kernel_px));
    cv::Mat eroded;
    // Alg. 4.1 Step 3: erosion on I_G gives I_G' (erodes white, so isolated white specks vanish).
    cv::erode(binary, eroded, kernel, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
    // Alg. 4.1 Step 4: dilation on I_G' gives I_G''.
    cv::dilate(eroded, binary, kernel, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  }

  // The camera's linearization for the sub-pixel refinement, as a table over the 8-bit values.
  std::array<float, 256> lut{};
  const bool refine = options.subpixel && !thesis;
  if (refine)
    for (int g = 0; g < 256; ++g) lut[g] = static_cast<float>(std::pow(g / 255.0, options.gamma));

  std::vector<EdgePoint> edges;
  const int lines = static_cast<int>(std::ceil((options.scan_end_deg - options.scan_start_deg) / options.angular_step_deg - 1e-9));
  // Alg. 4.1 Steps 5 and 6: each scan line L_theta of the range, at the angular step, until the range is exhausted.
  for (int k = 0; k < lines; ++k) {
    const double theta = (options.scan_start_deg + k * options.angular_step_deg) * kDeg;
    const Eigen::Vector2d dir(std::cos(theta), std::sin(theta));
    const std::optional<ScanHit> hit =
        ScanLine(binary, mask_roi, center_roi, dir, r_inner, r_outer, options.min_black_run_px,
                 !thesis && options.floor_before_edge);
    if (!hit) continue;
    EdgePoint e;
    e.azimuth_rad = theta;
    e.integer_pixel = hit->pixel + Eigen::Vector2i(roi.x, roi.y);
    e.pixel = e.integer_pixel.cast<double>();
    if (refine) {
      // The edge lies within a pixel of p along the line: refine around p's radius.
      const double r0 = (hit->pixel.cast<double>() - center_roi).norm();
      if (const std::optional<double> r = SubpixelRadius(gray_roi, lut, center_roi, dir, r0))
        e.pixel = center_px + *r * dir;
    }
    edges.push_back(e);
  }
  return edges;
}

}  // namespace omnihouse::vision
