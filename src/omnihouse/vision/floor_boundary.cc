// SPDX-License-Identifier: MIT
#include "omnihouse/vision/floor_boundary.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "omnihouse/vision/scan_checks.h"

namespace omnihouse::vision {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
using Rgb = Eigen::Vector3f;

// The first steps along a scan line (sample indices), and whether each changed only the light.
constexpr int kChainSteps = 8;
// A linear colour channel this bright is the camera's 8-bit ceiling (250 of 255 at gamma 2.2 and
// above): the scene there is brighter than the camera shows, its colour unknown.
constexpr float kClippedLinear = 0.95f;
// The narrowest band beyond an edge that still locates it: the sub-pixel step reads the band's
// colour from 2 samples past the edge to 2 before the band's end.
constexpr int kMinMopboardBandPx = 4;
// Samples skipped past a clipped stretch at a line's start (its edge blurred by the optics and the
// median filter).
constexpr int kClippedStartMarginPx = 3;
// ... and the floor must show again within this many samples of the patch's end (its penumbra).
constexpr int kMaxPenumbraPx = 12;
// A line within this of the sure floor's azimuth (degrees) looks ahead of the robot: what stands at
// the end of a patch of light there is in its way (a door's leaf across a beam through the door).
constexpr double kAheadHalfWidthDeg = 60.0;
// Consecutive samples within the floor's own spread that show the floor again past a patch of light.
constexpr int kFloorRunPx = 3;
// ... and at least this many px per cm of its height: near the robot (about 1 m at most).
constexpr double kMinBandPxPerCm = 1.0;
struct Chain {
  std::array<int, kChainSteps> step{};
  std::array<bool, kChainSteps> light_only{};
  std::array<bool, kChainSteps> clipped{};  // the colour after the step saturates the camera
  std::array<bool, kChainSteps> floor{};    // the floor itself shows again after it (out of a clipped patch)
  int size = 0;
};

// One scan line's samples: linear RGB, median-filtered, over [start, end) of the strip's row.
struct Line {
  std::vector<Rgb> filtered;  // indexed by sample (all N; only [start, end) meaningful)
  int start = 0, end = 0;     // the floor-side scan: after the mask, before the mask or border again
  int unmasked = 0;           // where the line leaves the mask (start, unless a clipped patch began there)
  bool lit = false;           // it began on a clipped patch of light, skipped up to start
  bool usable() const { return end > start; }
};

// The q-quantile (q in [0, 1]) of a non-empty buffer (partially reorders it).
float Quantile(std::vector<float>& v, double q) {
  const auto at = v.begin() + static_cast<std::ptrdiff_t>(std::min(v.size() - 1, static_cast<size_t>(q * v.size())));
  std::nth_element(v.begin(), at, v.end());
  return *at;
}
float Median(std::vector<float>& v) { return Quantile(v, 0.5); }

// Bilinear sample of the linear colour at (u, v), clamped to the image.
Rgb BilinearLinear(const cv::Mat& bgr, const std::array<float, 256>& lut, double u, double v) {
  u = std::clamp(u, 0.0, bgr.cols - 1.000001);
  v = std::clamp(v, 0.0, bgr.rows - 1.000001);
  const int x0 = static_cast<int>(u), y0 = static_cast<int>(v);
  const int x1 = std::min(x0 + 1, bgr.cols - 1), y1 = std::min(y0 + 1, bgr.rows - 1);
  const float fx = static_cast<float>(u - x0), fy = static_cast<float>(v - y0);
  const auto* r0 = bgr.ptr<cv::Vec3b>(y0);
  const auto* r1 = bgr.ptr<cv::Vec3b>(y1);
  Rgb out;
  for (int c = 0; c < 3; ++c)  // BGR in, RGB out
    out[2 - c] = (1 - fy) * ((1 - fx) * lut[r0[x0][c]] + fx * lut[r0[x1][c]]) +
                 fy * ((1 - fx) * lut[r1[x0][c]] + fx * lut[r1[x1][c]]);
  return out;
}

// The sub-pixel radius of the step near r_edge: where the raw colour, projected on the step from
// `floor` to `band`, crosses half-way, searched over [r_edge - 3, r_edge + 2] at 0.25 px; the
// crossing nearest r_edge - 0.5 (the filtered profile flags the first sample past the step).
std::optional<double> SubpixelRadius(const cv::Mat& bgr, const std::array<float, 256>& lut, const Eigen::Vector2d& center,
                                     const Eigen::Vector2d& dir, double r_edge, const Rgb& floor, const Rgb& band) {
  const Rgb step = band - floor;
  const float step2 = step.squaredNorm();
  if (!(step2 > 1e-10f)) return std::nullopt;
  auto t_at = [&](double r) {
    const Eigen::Vector2d q = center + r * dir;
    return (BilinearLinear(bgr, lut, q.x(), q.y()) - floor).dot(step) / step2;
  };
  constexpr double kStep = 0.25;
  double prev_r = r_edge - 3.0;
  float prev = t_at(prev_r);
  std::optional<double> best;
  for (double r = prev_r + kStep; r <= r_edge + 2.0 + 1e-9; r += kStep) {
    const float cur = t_at(r);
    if (prev < 0.5f && cur >= 0.5f) {
      const double x = prev_r + kStep * (0.5 - prev) / (cur - prev);
      if (!best || std::abs(x - (r_edge - 0.5)) < std::abs(*best - (r_edge - 0.5))) best = x;
    }
    prev = cur;
    prev_r = r;
  }
  return best;
}

}  // namespace

std::string FloorBoundaryOptions::Check() const {
  if (std::string p = internal::ScanOptionsProblem(scan_start_deg, scan_end_deg, angular_step_deg, inner_radius_px,
                                                   outer_radius_px, vehicle_mask, gamma);
      !p.empty())
    return p;
  if (reference_px < 2 || reference_px > 100) return "reference_px must be in [2, 100]";
  if (pool_lines < 0 || pool_lines > 30) return "pool_lines must be in [0, 30]";
  if (median_px < 1 || median_px > 15 || median_px % 2 == 0) return "median_px must be odd and in [1, 15]";
  if (!(start_ratio > 1.0 && start_ratio <= 100.0)) return "start_ratio must be in (1, 100]";
  if (!(light_ratio > 1.0 && light_ratio <= 100.0)) return "light_ratio must be in (1, 100]";
  if (!(floor_chroma > 0.0 && std::isfinite(floor_chroma))) return "floor_chroma must be finite and > 0";
  if (!(log_offset > 0.0 && log_offset <= 1.0)) return "log_offset must be in (0, 1]";
  if (!(min_chroma > 0.0 && min_chroma <= 10.0)) return "min_chroma must be in (0, 10]";
  if (!(step_share > 0.0 && step_share <= 1.0)) return "step_share must be in (0, 1]";
  if (!(min_mopboard_cm >= 0.0 && max_mopboard_cm > min_mopboard_cm && std::isfinite(max_mopboard_cm)))
    return "min_mopboard_cm and max_mopboard_cm must be finite and 0 <= min < max";
  if (sure_floor_azimuth_rad && !std::isfinite(*sure_floor_azimuth_rad)) return "sure_floor_azimuth_rad must be finite";
  if (!(sure_floor_half_width_deg > 0.0 && sure_floor_half_width_deg <= 180.0)) return "sure_floor_half_width_deg must be in (0, 180]";
  if (min_mopboard_lines < 1) return "min_mopboard_lines must be >= 1";
  if (!(mopboard_tolerance_cm > 0.0 && std::isfinite(mopboard_tolerance_cm))) return "mopboard_tolerance_cm must be finite and > 0";
  if (min_band_px < 1 || min_band_px > 200) return "min_band_px must be in [1, 200]";
  if (neighbour_lines < 0 || neighbour_lines > 10) return "neighbour_lines must be in [0, 10]";
  if (settle_lines < 0 || settle_lines > 90) return "settle_lines must be in [0, 90]";
  if (!(neighbour_px_per_deg > 0.0 && std::isfinite(neighbour_px_per_deg))) return "neighbour_px_per_deg must be finite and > 0";
  if (min_run_px < 1 || min_run_px > 200) return "min_run_px must be in [1, 200]";
  if (!(k_brightness >= 1.0 && k_brightness <= 50.0)) return "k_brightness must be in [1, 50]";
  if (!(k_sigma >= 1.0 && k_sigma <= 50.0)) return "k_sigma must be in [1, 50]";
  if (!(min_contrast > 0.0 && min_contrast <= 10.0)) return "min_contrast must be in (0, 10]";
  return "";
}

std::vector<EdgePoint> DetectFloorBoundary(const cv::Mat& image, const Eigen::Vector2d& center_px,
                                           const FloorBoundaryOptions& options, std::vector<EdgePoint>* hidden_feet,
                                           std::vector<EdgePoint>* clear_ends) {
  if (hidden_feet) hidden_feet->clear();
  if (clear_ends) clear_ends->clear();
  internal::RequireScanInput("DetectFloorBoundary", options.Check(), image, options.vehicle_mask, center_px);

  cv::Mat bgr;
  if (image.channels() == 1) cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  else bgr = image;

  const double r_image = internal::FarthestCornerRadius(bgr.size(), center_px);
  const double r_in = options.inner_radius_px;
  const double r_out = std::min(options.outer_radius_px, r_image);
  if (!(r_out > r_in)) return {};
  const int n = static_cast<int>(std::floor(r_out - r_in)) + 1;
  const int lines = static_cast<int>(
      std::ceil((options.scan_end_deg - options.scan_start_deg) / options.angular_step_deg - 1e-9));
  const bool closed = options.scan_end_deg - options.scan_start_deg > 360.0 - 0.5 * options.angular_step_deg;
  auto azimuth_of = [&](int l) { return (options.scan_start_deg + l * options.angular_step_deg) * kDeg; };
  // Line j's index round a closed scan (may lie outside [0, lines) on an open one).
  auto wrap = [&](int j) { return closed ? ((j % lines) + lines) % lines : j; };

  // The polar strip: row = scan line, column = sample at r_in + column px.
  cv::Mat map_u(lines, n, CV_32F), map_v(lines, n, CV_32F);
  std::vector<Eigen::Vector2d> dirs(static_cast<size_t>(lines));
  for (int l = 0; l < lines; ++l) {
    dirs[static_cast<size_t>(l)] = Eigen::Vector2d(std::cos(azimuth_of(l)), std::sin(azimuth_of(l)));
    float* mu = map_u.ptr<float>(l);
    float* mv = map_v.ptr<float>(l);
    for (int k = 0; k < n; ++k) {
      mu[k] = static_cast<float>(center_px.x() + (r_in + k) * dirs[static_cast<size_t>(l)].x());
      mv[k] = static_cast<float>(center_px.y() + (r_in + k) * dirs[static_cast<size_t>(l)].y());
    }
  }
  cv::Mat strip, strip_mask;
  cv::remap(bgr, strip, map_u, map_v, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  // Outside the image counts as masked, as the body does.
  const cv::Mat mask = options.vehicle_mask.empty() ? cv::Mat::zeros(bgr.size(), CV_8UC1) : options.vehicle_mask;
  cv::remap(mask, strip_mask, map_u, map_v, cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(255));

  std::array<float, 256> lut{};
  for (int g = 0; g < 256; ++g) lut[static_cast<size_t>(g)] = static_cast<float>(std::pow(g / 255.0, options.gamma));

  // 1. Each line's linear, median-filtered profile over its floor-side stretch.
  std::vector<Line> profile(static_cast<size_t>(lines));
  const int half = options.median_px / 2;
  std::vector<float> window(static_cast<size_t>(options.median_px));
  std::vector<Rgb> raw(static_cast<size_t>(n));
  for (int l = 0; l < lines; ++l) {
    Line& line = profile[static_cast<size_t>(l)];
    const std::uint8_t* m = strip_mask.ptr<std::uint8_t>(l);
    int s = 0;
    while (s < n && m[s]) ++s;
    int e = s;
    while (e < n && !m[e]) ++e;
    line.start = line.unmasked = s;
    line.end = e;
    if (e - s < options.reference_px + options.min_run_px + 2) {
      line.end = line.start;  // too short to hold floor and a band
      continue;
    }
    const auto* px = strip.ptr<cv::Vec3b>(l);
    for (int k = s; k < e; ++k)
      raw[static_cast<size_t>(k)] = Rgb(lut[px[k][2]], lut[px[k][1]], lut[px[k][0]]);
    line.filtered.assign(static_cast<size_t>(n), Rgb::Zero());
    for (int k = s; k < e; ++k) {
      const int a = std::max(s, k - half), b = std::min(e - 1, k + half);
      for (int c = 0; c < 3; ++c) {
        window.clear();
        for (int j = a; j <= b; ++j) window.push_back(raw[static_cast<size_t>(j)][c]);
        line.filtered[static_cast<size_t>(k)][c] = Median(window);
      }
    }
    // A sunlit patch the robot stands in (or the sun on its own body, past the mask's edge): the
    // camera clips it, so it is no floor to learn from, nor a surface whose edge is a boundary.
    // The line starts past it (step 2 says where the floor shows again).
    int lit = line.start;
    while (lit < line.end && line.filtered[static_cast<size_t>(lit)].maxCoeff() >= kClippedLinear) ++lit;
    if (lit > line.start) {
      line.lit = true;
      line.start = lit;
      // Too little left past it to judge (a patch out to the annulus' end, or nearly): nothing.
      if (line.end - line.start < options.reference_px + options.min_run_px + 2) line.end = line.start;
    }
  }

  // 2. The floor's colour per line, pooled over its neighbours' reference samples. A line whose own
  // start does not look like the floor the image's lines start on mostly (the robot's sure floor)
  // starts on something else — a wall foot the body hides — and is not scanned.
  // The per-channel median of the reference samples of the usable lines within `half` of line l.
  std::vector<float> pool[3];
  auto reference_median = [&](int l, int half) {
    for (auto& p : pool) p.clear();
    for (int d = -half; d <= half; ++d) {
      const int j = wrap(l + d);
      if (j < 0 || j >= lines) continue;
      const Line& o = profile[static_cast<size_t>(j)];
      if (!o.usable()) continue;
      for (int k = o.start; k < o.start + options.reference_px; ++k)
        for (int c = 0; c < 3; ++c) pool[c].push_back(o.filtered[static_cast<size_t>(k)][c]);
    }
    Rgb m;
    for (int c = 0; c < 3; ++c) m[c] = Median(pool[c]);
    return m;
  };
  std::vector<Rgb> own(static_cast<size_t>(lines), Rgb::Zero());
  std::vector<char> started(static_cast<size_t>(lines), 0);  // own[l] measured
  for (int l = 0; l < lines; ++l)
    if (profile[static_cast<size_t>(l)].usable()) own[static_cast<size_t>(l)] = reference_median(l, 0), started[static_cast<size_t>(l)] = 1;
  // Lines that start on another material than the floor off the sure floor (below), or on the
  // image's mopboard (step 4): a wall stands there nearer than its foot can be seen; reported as
  // hidden feet where the line leaves the mask.
  std::vector<char> hidden(static_cast<size_t>(lines), 0);
  // Lines ahead of the robot (kAheadHalfWidthDeg) that start on a clipped patch with no floor
  // beyond it: the sample where the patch ends, or -1 (step 2).
  std::vector<int> beyond_light(static_cast<size_t>(lines), -1);
  // Lines whose steps were looked for from the floor (step 4): with none, the floor reaches their end.
  std::vector<char> scanned(static_cast<size_t>(lines), 0);
  // The point of line l at `radius` px from the centre (integer pixel rounded from it).
  auto point_on = [&](int l, double radius) {
    EdgePoint e;
    e.azimuth_rad = azimuth_of(l);
    e.pixel = center_px + radius * dirs[static_cast<size_t>(l)];
    e.integer_pixel = Eigen::Vector2i(static_cast<int>(std::lround(e.pixel.x())), static_cast<int>(std::lround(e.pixel.y())));
    return e;
  };
  auto report_hidden = [&]() {
    if (!hidden_feet) return;
    for (int l = 0; l < lines; ++l)
      if (hidden[static_cast<size_t>(l)]) hidden_feet->push_back(point_on(l, r_in + profile[static_cast<size_t>(l)].unmasked));
  };
  // Whether line l lies within half_width_deg of the sure floor's azimuth (false when none is given).
  auto near_sure_azimuth = [&](int l, double half_width_deg) {
    if (!options.sure_floor_azimuth_rad) return false;
    const double off = std::remainder(azimuth_of(l) - *options.sure_floor_azimuth_rad, 2.0 * std::numbers::pi);
    return std::abs(off) <= half_width_deg * kDeg;
  };
  auto on_sure_floor = [&](int l) { return near_sure_azimuth(l, options.sure_floor_half_width_deg); };
  auto ahead_of_robot = [&](int l) { return near_sure_azimuth(l, kAheadHalfWidthDeg); };
  Rgb global;  // the image's floor: the sure floor's lines' starts
  {
    // Not from lines that began on a clipped patch while others did not: their starts may lie in
    // its penumbra.
    bool any_unlit = false;
    for (const Line& line : profile) any_unlit = any_unlit || (line.usable() && !line.lit);
    auto pooled = [&](int l) { return profile[static_cast<size_t>(l)].usable() && !(any_unlit && profile[static_cast<size_t>(l)].lit); };
    for (auto& p : pool) p.clear();
    for (int l = 0; l < lines; ++l)
      if (pooled(l))
        for (int c = 0; c < 3; ++c) pool[c].push_back(own[static_cast<size_t>(l)][c]);
    if (pool[0].empty()) return {};
    // Only the sure floor's lines, when it is given (ahead of the robot).
    if (options.sure_floor_azimuth_rad) {
      std::array<std::vector<float>, 3> sure;
      for (int l = 0; l < lines; ++l) {
        if (!pooled(l) || !on_sure_floor(l)) continue;
        for (int c = 0; c < 3; ++c) sure[static_cast<size_t>(c)].push_back(own[static_cast<size_t>(l)][c]);
      }
      if (!sure[0].empty())
        for (int c = 0; c < 3; ++c) pool[c] = std::move(sure[static_cast<size_t>(c)]);
    }
    for (int c = 0; c < 3; ++c) global[c] = Median(pool[c]);
    const float global_mean = std::max(1e-4f, global.mean());
    // Chromaticity with the departure's offset (step 3): a dark floor's noise, a few levels of a
    // small value, would otherwise swing it past floor_chroma line to line.
    const float eps = static_cast<float>(options.log_offset);
    const Rgb global_chroma = (global.array() + eps).matrix() / (global.mean() + eps);
    auto chroma_off = [&](const Rgb& o) { return ((o.array() + eps).matrix() / (o.mean() + eps) - global_chroma).norm(); };
    auto unlike_floor = [&](const Rgb& o) {
      const double ratio = std::max(1e-4f, o.mean()) / global_mean;
      return ratio > options.start_ratio || ratio < 1.0 / options.start_ratio || chroma_off(o) > options.floor_chroma;
    };
    for (int l = 0; l < lines; ++l) {
      Line& line = profile[static_cast<size_t>(l)];
      if (!line.usable()) continue;
      // Past a clipped patch at its start, the line starts where the floor shows again, past the
      // patch's penumbra. Where it does not, something stands beyond the patch (a door's leaf
      // across a beam of sunlight, a sunlit wall).
      if (line.lit) {
        int k = line.start + kClippedStartMarginPx;
        for (; k <= line.start + kMaxPenumbraPx && k + options.reference_px + options.min_run_px + 2 <= line.end; ++k) {
          // Every reference sample like the floor: the line's floor is learnt from them.
          bool like = true;
          for (auto& p : pool) p.clear();
          for (int j = k; j < k + options.reference_px && like; ++j) {
            like = !unlike_floor(line.filtered[static_cast<size_t>(j)]);
            for (int c = 0; c < 3; ++c) pool[c].push_back(line.filtered[static_cast<size_t>(j)][c]);
          }
          if (like) {
            const Rgb m(Median(pool[0]), Median(pool[1]), Median(pool[2]));
            line.start = k;
            own[static_cast<size_t>(l)] = m;
            break;
          }
        }
        if (line.start != k) {
          // Ahead, where the robot never stands nearer than its safe range to a wall, the patch lies
          // on the floor and what stands at its end is an obstacle's foot: an edge there. Beside
          // the robot the patch may be a sunlit wall, its end too far for its foot.
          if (ahead_of_robot(l)) {
            beyond_light[static_cast<size_t>(l)] = line.start;
            started[static_cast<size_t>(l)] = 0;  // its start colour is the penumbra's: no mopboard test
          } else {
            hidden[static_cast<size_t>(l)] = 1;
          }
          line.end = line.start;
          continue;
        }
      }
      const Rgb& o = own[static_cast<size_t>(l)];
      const double chroma = chroma_off(o);
      if (unlike_floor(o)) {
        // Another material than the floor, off the sure floor: a wall's foot the body hides. (On
        // the sure floor it is the floor in another light: a sunlit patch differs in chromaticity
        // too. Only brighter or darker, it may be a lamp's shadow anywhere.)
        hidden[static_cast<size_t>(l)] = chroma > options.floor_chroma && !on_sure_floor(l);
        line.end = line.start;
      }
    }
  }
  // The floor of each line still usable: its reference samples pooled with its neighbours'.
  std::vector<Rgb> floor(static_cast<size_t>(lines), Rgb::Zero());
  for (int l = 0; l < lines; ++l)
    if (profile[static_cast<size_t>(l)].usable()) floor[static_cast<size_t>(l)] = reference_median(l, options.pool_lines);
  // Brightness and chromaticity apart: a textured floor varies in brightness plank to plank far
  // more than in hue, while a white mopboard on wood differs in hue and a dark one in brightness.
  const float eps = static_cast<float>(options.log_offset);
  auto log_brightness = [&](const Rgb& x) { return std::log(x.mean() + eps); };
  auto chroma = [&](const Rgb& x) -> Rgb { return (x.array() + eps).matrix() / (x.mean() + eps); };
  // The floor's spread in each: the median difference of every reference sample from its pooled floor.
  std::vector<float> spread_b, spread_c;
  for (int l = 0; l < lines; ++l) {
    const Line& line = profile[static_cast<size_t>(l)];
    if (!line.usable()) continue;
    const Rgb& f = floor[static_cast<size_t>(l)];
    // Only where the line's own start agrees with its neighbours' floor: a line at the edge of a
    // lamp's shadow, or starting on a plank unlike its neighbours, would measure the light or the
    // texture's steps, which the band test below deals with, not the floor's noise.
    const Rgb& o = own[static_cast<size_t>(l)];
    if (std::abs(log_brightness(o) - log_brightness(f)) > options.min_contrast) continue;
    for (int k = line.start; k < line.start + options.reference_px; ++k) {
      const Rgb& x = line.filtered[static_cast<size_t>(k)];
      spread_b.push_back(std::abs(log_brightness(x) - log_brightness(f)));
      spread_c.push_back((chroma(x) - chroma(f)).norm());
    }
  }
  if (spread_b.empty()) {
    report_hidden();
    return {};
  }
  const float t_b = static_cast<float>(std::max(options.k_brightness * Quantile(spread_b, 0.9), options.min_contrast));
  const float t_c = static_cast<float>(std::max(options.k_sigma * Median(spread_c), options.min_chroma));
  // A sample's departure from a colour, in thresholds: above 1 it is not that colour.
  auto departure = [&](const Rgb& x, const Rgb& f) {
    return std::max(std::abs(log_brightness(x) - log_brightness(f)) / t_b, (chroma(x) - chroma(f)).norm() / t_c);
  };
  constexpr float tau = 1.0f;

  // Where each line's scan for steps begins: its start, or past a sunlit patch's penumbra.
  std::vector<int> scan_from(static_cast<size_t>(lines), 0);
  // 3-5. The steps along each line, the boundary among them, refined.
  std::vector<Chain> chains(static_cast<size_t>(lines));
  std::vector<float> steps;  // next_step's local steps around a candidate
  for (int l = 0; l < lines; ++l) {
    const Line& line = profile[static_cast<size_t>(l)];
    if (!line.usable()) continue;
    const Rgb& f = floor[static_cast<size_t>(l)];
    auto at = [&](int k) -> const Rgb& { return line.filtered[static_cast<size_t>(k)]; };
    auto mean_of = [&](int a, int b) {  // mean over [a, b) clamped to the line; a < b after clamping
      a = std::max(a, line.start);
      b = std::min(b, line.end);
      Rgb m = Rgb::Zero();
      for (int j = a; j < b; ++j) m += at(j);
      return Rgb(m / static_cast<float>(std::max(1, b - a)));
    };
    // A boundary must follow floor: a line that does not start on it (a wall foot the body hides,
    // its mopboard seen first) gives nothing, whatever lies beyond.
    // One that began in a patch of sunlight starts where the floor itself shows, past the penumbra.
    int& first = scan_from[static_cast<size_t>(l)];
    first = line.start;
    const int last_first = line.lit ? std::min(line.start + kMaxPenumbraPx, line.end - options.min_run_px - 2) : line.start;
    while (first < last_first && (departure(at(first), f) > tau || departure(at(first + 1), f) > tau)) ++first;
    if (departure(at(first), f) > tau && departure(at(first + 1), f) > tau) continue;
    scanned[static_cast<size_t>(l)] = 1;
    // The next step at or after `from` away from the colour `ref` (the floor, or the floor in
    // another light): the first sample that departs from ref, with the run after it, and where the
    // colour steps against the samples just before it.
    auto next_step = [&](int from, const Rgb& ref) -> std::optional<int> {
      for (int k = std::max(from, line.start); k + options.min_run_px <= line.end; ++k) {
        if (departure(at(k), ref) <= tau) continue;
        int run = 1;
        while (run < options.min_run_px && departure(at(k + run), ref) > tau) ++run;
        if (run < options.min_run_px) {
          k += run - 1;  // the departure was short (a seam, a speck): floor again after it
          continue;
        }
        // The change happens here, as a step: the colour just after k departs from the colour just
        // before it, not only from the floor far behind (the floor's own shading drifts with
        // distance, a glossy floor darkens towards a dark mopboard's reflection).
        if (k - 4 >= line.start && departure(mean_of(k, k + 3), mean_of(k - 4, k)) <= tau) continue;
        // Where exactly: the first sample near k whose local step is comparable to the largest
        // there (a gradual darkening crosses the threshold a few samples before the mopboard's
        // sharp edge; the mopboard's own top edge, the next step out, is not taken unless it is
        // far stronger).
        auto local_step = [&](int j) { return departure(0.5f * (at(j) + at(j + 1)), 0.5f * (at(j - 2) + at(j - 1))); };
        const int w0 = std::max(line.start + 2, k - 1), w1 = std::min(line.end - 2, k + options.min_run_px);
        steps.clear();
        for (int j = w0; j <= w1; ++j) steps.push_back(local_step(j));
        const float largest = steps.empty() ? 0.0f : *std::max_element(steps.begin(), steps.end());
        for (size_t i = 0; i < steps.size(); ++i)
          if (steps[i] >= options.step_share * largest) return w0 + static_cast<int>(i);
        return k;
      }
      return std::nullopt;
    };
    // Is the colour a surface other than the floor, or only the floor in another light (a lamp's
    // shadow, its bright pool): the floor's chromaticity, its brightness within light_ratio?
    auto floor_in_other_light = [&](const Rgb& x) {
      const double ratio = std::exp(log_brightness(x) - log_brightness(f));
      return (chroma(x) - chroma(f)).norm() <= t_c && ratio <= options.light_ratio && ratio >= 1.0 / options.light_ratio;
    };
    // The line's first steps out from the floor, each marked whether only the light changed.
    Chain& chain = chains[static_cast<size_t>(l)];
    std::optional<int> step = next_step(first, f);
    bool out_of_clip = false;  // the floor was looked for past the line's first clipped band (once per line)
    while (step && chain.size < kChainSteps) {
      // The colour after the step, once the (optically blurred) transition has settled; the next
      // step is searched from there.
      const Rgb after = mean_of(*step + 2, *step + 5);
      chain.step[chain.size] = *step;
      chain.light_only[chain.size] = floor_in_other_light(after);
      chain.clipped[chain.size] = after.maxCoeff() >= kClippedLinear;
      ++chain.size;
      const bool leaving_clip = chain.size >= 2 && chain.clipped[chain.size - 2] && !chain.clipped[chain.size - 1];
      if (leaving_clip && !out_of_clip && chain.size < kChainSteps) {
        // Out of a patch of light the camera clips, its penumbra fades to the floor in a gradient
        // that steps against itself again and again: where the floor itself shows again (a run
        // of samples within its spread, near), that is the step, and the next is found from the floor.
        out_of_clip = true;
        const int last = std::min(*step + kMaxPenumbraPx, line.end - kFloorRunPx);
        std::optional<int> back;
        for (int k = *step + 2, run = 0; k < last + kFloorRunPx && !back; ++k) {
          run = departure(at(k), f) <= tau ? run + 1 : 0;
          if (run == kFloorRunPx) back = k - kFloorRunPx + 1;
        }
        if (back) {
          chain.step[chain.size] = *back;
          chain.light_only[chain.size] = true;
          chain.clipped[chain.size] = false;
          chain.floor[chain.size] = true;
          ++chain.size;
          step = next_step(*back + 1, f);
          continue;
        }
      }
      step = next_step(*step + 3, after);
    }
  }

  // The mopboard's height in this image, where it shows plainly: lines whose first step is to
  // another colour and whose next step, a mopboard's height up at most, is its top.
  auto band_of = [&](int l, int foot, int top) -> std::optional<double> {
    if (!options.band_height_cm) return std::nullopt;
    return options.band_height_cm(azimuth_of(l), r_in + foot, r_in + top);
  };
  // Its colour there too: the median of those bands' colours.
  std::optional<double> mopboard_cm;
  std::optional<Rgb> mopboard_colour;
  {
    std::vector<float> heights;
    std::array<std::vector<float>, 3> colours;
    for (int l = 0; l < lines; ++l) {
      const Chain& c = chains[static_cast<size_t>(l)];
      // Not a band the camera clips (a sunlit strip, a glint): its colour, and so its step, is lost.
      if (c.size < 2 || c.light_only[0] || c.clipped[0]) continue;
      const std::optional<double> b = band_of(l, c.step[0], c.step[1]);
      if (!(b && *b >= options.min_mopboard_cm && *b <= options.max_mopboard_cm)) continue;
      heights.push_back(static_cast<float>(*b));
      const Line& line = profile[static_cast<size_t>(l)];
      const int a = c.step[0] + 2, e = c.step[1] - 1;
      if (e <= a) continue;
      Rgb m = Rgb::Zero();
      for (int k = a; k < e; ++k) m += line.filtered[static_cast<size_t>(k)];
      m /= static_cast<float>(e - a);
      for (int ch = 0; ch < 3; ++ch) colours[static_cast<size_t>(ch)].push_back(m[ch]);
    }
    if (static_cast<int>(heights.size()) >= options.min_mopboard_lines) {
      mopboard_cm = Median(heights);
      if (static_cast<int>(colours[0].size()) >= options.min_mopboard_lines)
        mopboard_colour = Rgb(Median(colours[0]), Median(colours[1]), Median(colours[2]));
    }
  }
  // A line that starts on that mopboard (its own start unlike the image's floor, and less than half
  // as far from the mopboard's colour: a nearer mopboard is lit brighter) starts beside a wall
  // whose foot the body hides: what it steps to next is the mopboard's top, a wall seen too far by
  // the floor's geometry. It gives nothing.
  auto starts_on_mopboard = [&](int l) {
    // Not a line the mask left too short to scan: it has no start colour (zero, which is nearer a
    // dark mopboard than the floor).
    if (!mopboard_colour || !started[static_cast<size_t>(l)]) return false;
    const Rgb& o = own[static_cast<size_t>(l)];
    const float from_floor = departure(o, global);
    return from_floor > tau && 2.0f * departure(o, *mopboard_colour) < from_floor;
  };

  // Whether a band this tall (cm) is as tall as a mopboard: the image's, where it shows plainly;
  // else any from min_mopboard_cm to max_mopboard_cm.
  auto mopboard_height = [&](const std::optional<double>& band) {
    if (!band || *band < options.min_mopboard_cm) return false;
    if (mopboard_cm) return std::abs(*band - *mopboard_cm) <= std::max(options.mopboard_tolerance_cm, 0.2 * *mopboard_cm);
    return *band <= options.max_mopboard_cm;
  };
  std::array<std::vector<float>, 3> band_samples;  // floor_beyond's, per channel

  // Which step of each line is the floor's boundary. `hit` the step taken; `other`, when the line
  // alone cannot tell, the other reading (settled below by the neighbouring lines).
  std::vector<std::optional<int>> hits(static_cast<size_t>(lines)), others(static_cast<size_t>(lines));
  for (int l = 0; l < lines; ++l) {
    const Chain& chain = chains[static_cast<size_t>(l)];
    // Which step is the floor's boundary. A step to another colour is, unless the band after it
    // lies on the floor: the line then steps back to the floor's colour, or to a mopboard's foot,
    // and the band is not as tall as a mopboard (a sun patch, a rug, the light through a door).
    // A step of the light only is either a mopboard much like the floor, whose top is the next step
    // a mopboard's height up, or a change of light on the floor (a lamp's shadow cast by a corner,
    // a bright pool), with the mopboard farther out.
    auto mopboard_sized = [&](int foot, int top) { return mopboard_height(band_of(l, foot, top)); };
    const Line& line = profile[static_cast<size_t>(l)];
    // Where the band after step i ends: at the next step, or the line's end.
    auto band_end_after = [&](int i) { return std::min(i + 1 < chain.size ? chain.step[i + 1] : line.end, line.end); };
    // Whether the line is on the floor again after step i, past the blur of its edge: a sunlit
    // patch's edge is a wide penumbra, the floor there still brighter and warmer than the floor.
    // The band up to the next step is judged by its median colour, twice as loosely as the light
    // test; `exact`: as the floor itself, within its own spread.
    auto floor_beyond = [&](int i, bool exact) {
      const int a = chain.step[i] + 3, b = band_end_after(i);
      if (b - a < 3) return false;
      for (int c = 0; c < 3; ++c) {
        band_samples[static_cast<size_t>(c)].clear();
        for (int k = a; k < b; ++k) band_samples[static_cast<size_t>(c)].push_back(line.filtered[static_cast<size_t>(k)][c]);
      }
      const Rgb m(Median(band_samples[0]), Median(band_samples[1]), Median(band_samples[2]));
      const Rgb& f = floor[static_cast<size_t>(l)];
      if (exact) return departure(m, f) <= tau;
      const double ratio = std::exp(log_brightness(m) - log_brightness(f));
      return (chroma(m) - chroma(f)).norm() <= 2.0 * t_c && ratio <= options.light_ratio && ratio >= 1.0 / options.light_ratio;
    };
    // The mean colour of the band after step i (from 2 samples past it to the next step), if any.
    auto band_mean = [&](int i) -> std::optional<Rgb> {
      const int a = chain.step[i] + 2, b = band_end_after(i);
      if (b <= a) return std::nullopt;
      Rgb m = Rgb::Zero();
      for (int k = a; k < b; ++k) m += line.filtered[static_cast<size_t>(k)];
      return Rgb(m / static_cast<float>(b - a));
    };
    // Whether that band looks more like the floor than like the image's mopboard (a sunlit patch's
    // penumbra, as thin as a low mopboard); false when the mopboard's colour is unknown.
    auto nearer_floor = [&](int i) {
      const std::optional<Rgb> m = band_mean(i);
      return mopboard_colour && m && departure(*m, floor[static_cast<size_t>(l)]) < departure(*m, *mopboard_colour);
    };
    // Whether that band is brighter than the floor.
    auto brighter_band = [&](int i) {
      const std::optional<Rgb> m = band_mean(i);
      return m && log_brightness(*m) > log_brightness(floor[static_cast<size_t>(l)]);
    };
    // Whether a vertical face rising at sample k would show at least kMinBandPxPerCm px per cm of
    // its height (within about 1 m of the mast).
    auto near_robot = [&](int k) {
      const std::optional<double> cm = band_of(l, k, k + 10);
      return cm && *cm > 0.0 && 10.0 >= kMinBandPxPerCm * *cm;
    };
    std::optional<int>& hit = hits[static_cast<size_t>(l)];
    if (starts_on_mopboard(l)) {
      hidden[static_cast<size_t>(l)] = 1;
      continue;
    }
    for (int i = 0; i < chain.size; ++i) {
      // A band the camera clips that is no mopboard is a patch of light on the floor (the sun through
      // a window) when the floor shows again beyond it, past the penumbras on either side of its
      // edge (each a step or two of the light only, as thin as a low mopboard): on from there. Its
      // colour is lost, so it cannot be judged as another surface; a sunlit wall has no floor
      // beyond it, and a patch against a wall ends at the mopboard's foot. One as tall as a
      // mopboard (a white one in the sun) is a strip of light only when the floor itself follows,
      // past steps of the light only and its penumbra (a grazing beam through a window: 3-5 cm
      // wide; a patch's far edge, the sun's light fading over several cm).
      if (chain.clipped[i] && options.band_height_cm && i + 1 < chain.size) {
        const bool no_mopboard = !mopboard_sized(chain.step[i], chain.step[i + 1]);
        int j = i + 1;
        bool floor_again = false;
        for (; j < chain.size; ++j) {
          if ((floor_again = !chain.clipped[j] && (chain.floor[j] || floor_beyond(j, /*exact=*/!no_mopboard)))) break;
          // Past one as tall as a mopboard, only the floor in the sun's light (a brighter, warmer
          // penumbra) or in another light may lie before the floor itself shows.
          if (!no_mopboard && !chain.light_only[j] && !brighter_band(j)) break;
          // A band of the floor's colour in another light, then a step to another colour: a strip
          // of floor between a patch of sun and the mopboard's foot (the wall over a white
          // mopboard in the sun is not the floor's colour; where it is, nothing tells them apart).
          if (!no_mopboard && chain.light_only[j] && !chain.clipped[j] && j + 1 < chain.size &&
              !chain.light_only[j + 1] && !chain.clipped[j + 1] && chain.step[j + 1] - chain.step[j] >= kFloorRunPx + 2) {
            floor_again = true;
            break;
          }
          if (no_mopboard && !chain.light_only[j] && j + 1 < chain.size && mopboard_sized(chain.step[j], chain.step[j + 1]) &&
              !nearer_floor(j))
            break;  // the mopboard's foot: judged as a step
        }
        if (floor_again || (no_mopboard && j < chain.size)) {
          i = floor_again ? j : j - 1;
          continue;
        }
      }
      if (!chain.light_only[i] || !options.band_height_cm) {
        if (options.band_height_cm && i + 1 < chain.size && !mopboard_sized(chain.step[i], chain.step[i + 1])) {
          // The foot is next (of a mopboard like the floor, or another-coloured one): judged as a step.
          if (i + 2 < chain.size && mopboard_sized(chain.step[i + 1], chain.step[i + 2])) continue;
          if (chain.light_only[i + 1]) {
            ++i;  // a patch on the floor: on from the floor beyond it
            continue;
          }
        }
        hit = chain.step[i];
        break;
      }
      // A brightening just before a clipped band is its penumbra, not a mopboard.
      if (i + 1 < chain.size && chain.clipped[i + 1] && brighter_band(i)) continue;
      // A band whose colour is the floor's itself, within its spread, is the floor: a plank's shade
      // just past the threshold where the step began.
      if (!chain.clipped[i] && floor_beyond(i, /*exact=*/true)) continue;
      if (i + 1 == chain.size) {
        // Nothing beyond to tell a mopboard like the floor from a change of light: where the image
        // shows its mopboard plainly elsewhere, this is not it. Unless it is darker, near and on
        // the sure floor ahead, in the robot's way: the vertical face of something the floor's
        // colour (a door's leaf of the same wood) takes less light than the floor, and a shadow
        // taken for it costs a detour, not a collision.
        if (!mopboard_cm || (on_sure_floor(l) && !brighter_band(i) && near_robot(chain.step[i]))) hit = chain.step[i];
        break;
      }
      // A mopboard-sized band (as tall as the image's mopboard, when it shows plainly elsewhere) is
      // the mopboard, unless the next step is itself the foot of one: this step was then a change
      // of light just before the mopboard.
      const bool next_is_foot = i + 2 < chain.size && mopboard_sized(chain.step[i + 1], chain.step[i + 2]);
      // Nor is a band of the light only with the floor itself beyond it: a plank lighter than the
      // one the robot stands on, a stripe of light on the floor (a mopboard has a wall above it).
      if (!chain.clipped[i] && floor_beyond(i + 1, /*exact=*/true)) continue;
      if (mopboard_sized(chain.step[i], chain.step[i + 1]) && !next_is_foot) {
        hit = chain.step[i];
        // When the next step is to another colour and nothing beyond it shows whether its own band
        // is a mopboard (its top lies past the line's end), the line cannot tell a mopboard like
        // the floor below another-coloured wall from a lamp's shadow before another-coloured
        // mopboard: both readings are kept for the neighbouring lines to settle.
        if (i + 2 == chain.size && chain.size < kChainSteps && !chain.light_only[i + 1])
          others[static_cast<size_t>(l)] = chain.step[i + 1];
        break;
      }
    }
  }
  // A wall's foot runs on from line to line. An undecided line takes the reading nearer in radius
  // to the decided lines nearest it on either side (within options.settle_lines), interpolated,
  // and counts as decided from then on: a long undecided stretch is settled inwards from its ends.
  // With no decided line near, the line keeps its first reading.
  std::vector<std::optional<int>> settled = hits;
  std::vector<bool> decided(static_cast<size_t>(lines));
  for (int l = 0; l < lines; ++l) decided[static_cast<size_t>(l)] = hits[static_cast<size_t>(l)] && !others[static_cast<size_t>(l)];
  auto nearest_decided = [&](int l, int step) -> std::optional<std::pair<int, int>> {  // (distance, radius)
    for (int d = 1; d <= options.settle_lines; ++d) {
      const int j = wrap(l + step * d);
      if (j < 0 || j >= lines) return std::nullopt;
      if (decided[static_cast<size_t>(j)]) return std::pair{d, *settled[static_cast<size_t>(j)]};
    }
    return std::nullopt;
  };
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<std::pair<int, int>> now;  // (line, reading) settled in this pass
    for (int l = 0; l < lines; ++l) {
      const std::optional<int>& other = others[static_cast<size_t>(l)];
      if (!other || decided[static_cast<size_t>(l)]) continue;
      const auto before = nearest_decided(l, -1), after = nearest_decided(l, +1);
      if (!before && !after) continue;
      double expected;
      if (before && after)
        expected = (before->second * after->first + after->second * before->first) / double(before->first + after->first);
      else
        expected = (before ? before : after)->second;
      const int first = *hits[static_cast<size_t>(l)];
      now.emplace_back(l, std::abs(*other - expected) < std::abs(first - expected) ? *other : first);
    }
    for (const auto& [l, reading] : now) {
      settled[static_cast<size_t>(l)] = reading;
      decided[static_cast<size_t>(l)] = true;
      changed = true;
    }
  }

  std::vector<EdgePoint> edges;
  std::vector<int> line_of;  // each edge's line
  // The lines whose boundary was found but not given (its band too thin to locate it): the floor
  // they saw, up to it.
  std::vector<EdgePoint> floor_to;
  for (int l = 0; l < lines; ++l) {
    const Line& line = profile[static_cast<size_t>(l)];
    const Chain& chain = chains[static_cast<size_t>(l)];
    const std::optional<int>& hit = settled[static_cast<size_t>(l)];
    if (const int b = beyond_light[static_cast<size_t>(l)]; b >= 0) {
      edges.push_back(point_on(l, r_in + b));
      line_of.push_back(l);
      continue;
    }
    if (!hit) continue;
    // The band beyond the edge (up to the next step) must be wide enough to locate the edge in.
    int band_end = line.end;
    for (int i = 0; i < chain.size; ++i)
      if (chain.step[i] > *hit) {
        band_end = chain.step[i];
        break;
      }
    // A thinner band is kept when it is as tall as a mopboard and near: a low mopboard beside the
    // robot (5 cm at 70 cm is 7 px) is a wall's foot too. Far off a band is thin because it is far,
    // and its edge is located too coarsely (each px several cm of floor).
    if (band_end - *hit < options.min_band_px) {
      const std::optional<double> band = band_end - *hit >= kMinMopboardBandPx && band_end < line.end
                                             ? band_of(l, *hit, band_end)
                                             : std::nullopt;
      if (!(mopboard_height(band) && band_end - *hit >= kMinBandPxPerCm * *band)) {
        if (line.usable()) floor_to.push_back(point_on(l, r_in + *hit));
        continue;
      }
    }
    const Eigen::Vector2d& dir = dirs[static_cast<size_t>(l)];
    const double r_edge = r_in + *hit;
    EdgePoint e = point_on(l, r_edge);
    if (options.subpixel) {
      // The floor level before the step and the band's after it, from the filtered profile.
      // Not from before the step the line last took (a penumbra's fade): from after it, or the
      // line's floor when the floor there is too short to measure.
      int from = scan_from[static_cast<size_t>(l)];
      for (int i = 0; i < chain.size && chain.step[i] < *hit; ++i) from = chain.step[i] + 2;
      int fa = std::max(from, *hit - 7), fb = std::max(from, *hit - 3);
      if (fb - fa < 2) fa = from, fb = *hit - 1;
      const int ba = *hit + 2, bb = std::min(band_end - 2, *hit + 6);
      if (bb >= ba) {
        Rgb fl = floor[static_cast<size_t>(l)], bd = Rgb::Zero();
        if (fb > fa) {
          fl = Rgb::Zero();
          for (int k = fa; k < fb; ++k) fl += line.filtered[static_cast<size_t>(k)];
          fl /= static_cast<float>(fb - fa);
        }
        for (int k = ba; k <= bb; ++k) bd += line.filtered[static_cast<size_t>(k)];
        bd /= static_cast<float>(bb - ba + 1);
        if (const std::optional<double> r = SubpixelRadius(bgr, lut, center_px, dir, r_edge, fl, bd))
          e.pixel = center_px + *r * dir;
      }
    }
    edges.push_back(e);
    line_of.push_back(l);
  }
  report_hidden();
  if (clear_ends)
    for (int l = 0; l < lines; ++l) {
      const Line& line = profile[static_cast<size_t>(l)];
      if (scanned[static_cast<size_t>(l)] && !settled[static_cast<size_t>(l)] && !hidden[static_cast<size_t>(l)] &&
          beyond_light[static_cast<size_t>(l)] < 0 && line.usable())
        clear_ends->push_back(point_on(l, r_in + line.end - 1));
    }
  if (clear_ends) clear_ends->insert(clear_ends->end(), floor_to.begin(), floor_to.end());
  // A wall's boundary runs on from line to line; a lone point (a speck of noise on a dark floor, a
  // glint in a glossy one) has no neighbour near its radius and is dropped.
  if (options.neighbour_lines == 0) return edges;
  std::vector<double> radius(static_cast<size_t>(lines), -1.0);
  for (size_t i = 0; i < edges.size(); ++i)
    radius[static_cast<size_t>(line_of[i])] = (edges[i].pixel - center_px).norm();
  std::vector<EdgePoint> kept;
  kept.reserve(edges.size());
  for (size_t i = 0; i < edges.size(); ++i) {
    const int l = line_of[i];
    const double r = radius[static_cast<size_t>(l)];
    bool supported = false;
    for (int d = -options.neighbour_lines; d <= options.neighbour_lines && !supported; ++d) {
      if (d == 0) continue;
      const int j = wrap(l + d);
      if (j < 0 || j >= lines) continue;
      const double rj = radius[static_cast<size_t>(j)];
      supported = rj > 0.0 && std::abs(rj - r) <= options.neighbour_px_per_deg * options.angular_step_deg * std::abs(d);
    }
    if (supported) kept.push_back(edges[i]);
    else if (clear_ends) clear_ends->push_back(edges[i]);  // a lone point: the floor seen up to it
  }
  return kept;
}

}  // namespace omnihouse::vision
