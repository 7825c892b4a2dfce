// SPDX-License-Identifier: MIT
#include "omnihouse/layout/house_layout.h"
#include "omnihouse/layout/house_layout_internal.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

#include <opencv2/imgproc.hpp>

namespace omnihouse::layout {
namespace {

using camera::CameraId;

// The ceiling's edge as a change of colour alone (WallImage::chroma, over a window's mean): well
// above the cameras' colour noise there, below a tinted wall's step to a white ceiling (a pink
// wall of albedo (0.76, 0.52, 0.52), seen in 8 bits, is about 0.07 from grey).
constexpr double kMinCeilingChroma = 0.03;

double Median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  const size_t h = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + h, v.end());
  const double hi = v[h];
  if (v.size() % 2) return hi;
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + h));
}

// The median absolute deviation from the median, scaled to a normal sigma.
double RobustSigma(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = Median(v);
  std::vector<double> d;
  for (double x : v) d.push_back(std::abs(x - m));
  return 1.4826 * Median(d);
}

double Percentile(std::vector<float>& v, double q) {
  if (v.empty()) return std::nan("");
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

// A wall image read bottom-up: j = 0 is the lowest row.
struct Column {
  const WallImage* w;
  int c;
  int rows() const { return w->gray.rows; }
  float g(int j) const { return w->gray.at<float>(w->gray.rows - 1 - j, c); }
  bool valid(int j) const { return j >= 0 && j < rows() && !std::isnan(g(j)); }
  int stop(int j) const { return w->stop.at<int>(w->gray.rows - 1 - j, c); }
  float cm_per_px(int j) const { return w->cm_per_px.at<float>(w->gray.rows - 1 - j, c); }
  double center(int j) const { return w->z0_cm + (j + 0.5) * w->step_cm; }  // height of sample j
};

int IndexOfHeight(const WallImage& w, double z) { return static_cast<int>(std::floor((z - w.z0_cm) / w.step_cm)); }

// The strongest step of a column between samples j - 1 and j for j in [lo, hi] in `signal`: the
// grey level falling (bright below, dark above: a wall lit by the lamps under a ceiling in shade)
// or rising (the mopboard's top; a dark wall under a white ceiling), or the chromaticity changing
// (a pink wall under a white ceiling, lit alike: the grey level does not change), as far as the
// wall image has it. Returns the edge's height where the level that stepped (the grey, or the
// chromaticity along its change) crosses the middle of the two sides' means, and the contrast
// (the grey step over the bright side; the chromaticity's change), or nullopt. With one_stop, only
// where every sample either side came from one stop's image: the join of two images (their
// exposures differ, and so does the light they see on the ceiling from two places) is no edge.
struct Step {
  double z_cm, contrast;
};
enum class Signal { kFalling, kRising, kChroma };
std::optional<Step> StrongestStep(const Column& col, int lo, int hi, int window, Signal signal, bool one_stop,
                                  double gamma) {
  if (signal == Signal::kChroma && col.w->chroma.empty()) return std::nullopt;
  auto chroma = [&](int j) { return col.w->chroma.at<cv::Vec2f>(col.rows() - 1 - j, col.c); };
  // The light itself, the camera's gamma undone: the optics blur it, not its 8-bit encoding, so the
  // edge lies where it crosses the middle of its two sides (measured: the ceilings 0.2 cm lower
  // than by the encoded level, in plain and varied rooms alike).
  auto linear = [&](int j) { return std::pow(std::max(0.0f, col.g(j)) / 255.0, gamma); };
  double best_step = 0.0, best_contrast = 0.0, best_level = 0.0;
  int best_j = -1;
  cv::Vec2f best_direction(0, 0);
  for (int j = std::max(lo, window); j <= hi && j + window <= col.rows(); ++j) {
    double below = 0.0, above = 0.0;
    cv::Vec2f below_c(0, 0), above_c(0, 0);
    bool ok = true;
    for (int i = 1; i <= window && ok; ++i) {
      ok = col.valid(j - i) && col.valid(j + i - 1) && (!one_stop || (col.stop(j - i) == col.stop(j) && col.stop(j + i - 1) == col.stop(j)));
      if (!ok) break;
      if (signal == Signal::kChroma) below_c += chroma(j - i), above_c += chroma(j + i - 1);
      else below += col.g(j - i), above += col.g(j + i - 1);
    }
    if (!ok) continue;
    if (signal == Signal::kChroma) {
      const cv::Vec2f change = (above_c - below_c) / static_cast<float>(window);
      const double step = cv::norm(change);
      if (step > best_step) {
        best_step = best_contrast = step;
        best_j = j;
        best_direction = change / static_cast<float>(step);
        best_level = 0.5 * (below_c + above_c).dot(best_direction) / window;
      }
      continue;
    }
    below /= window;
    above /= window;
    const double step = signal == Signal::kFalling ? below - above : above - below;
    if (step > best_step) {
      // The middle level in the light, only for a new best (each sample's decoding costs a pow).
      double below_linear = 0.0, above_linear = 0.0;
      for (int i = 1; i <= window; ++i) below_linear += linear(j - i), above_linear += linear(j + i - 1);
      best_step = step;
      best_j = j;
      best_level = 0.5 * (below_linear + above_linear) / window;
      best_contrast = step / std::max(1.0, std::max(below, above));
    }
  }
  if (best_j < 0) return std::nullopt;
  // The crossing of the middle level nearest the step.
  auto level = [&](int j) { return signal == Signal::kChroma ? static_cast<double>(chroma(j).dot(best_direction)) : linear(j); };
  for (int d = 0; d <= window / 2; ++d) {
    for (const int j : {best_j - d, best_j + d}) {
      if (!col.valid(j - 1) || !col.valid(j)) continue;
      const double a = level(j - 1), b = level(j);
      if ((a - best_level) * (b - best_level) <= 0 && a != b)
        return Step{col.center(j - 1) + vision::ThresholdCrossing(a, b, best_level) * col.w->step_cm, best_contrast};
    }
  }
  return Step{col.center(best_j) - 0.5 * col.w->step_cm, best_contrast};
}

// Every column's edge (the ceiling's in the upper images, the mopboard's in the lower), first over
// [z_lo, z_hi], then again within +-15 cm of the first median; the median and its uncertainty.
EdgeHeight MedianEdge(const std::vector<WallImage>& walls, double z_lo, double z_hi, int window, Signal signal,
                      double min_contrast, double pose_sigma_cm, bool one_stop, double gamma) {
  EdgeHeight out;
  double around = std::nan("");
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<double> z;
    for (const WallImage& w : walls) {
      const double lo = pass == 0 ? z_lo : around - 15.0, hi = pass == 0 ? z_hi : around + 15.0;
      for (int c = 0; c < w.gray.cols; ++c) {
        const auto step =
            StrongestStep(Column{&w, c}, IndexOfHeight(w, lo), IndexOfHeight(w, hi), window, signal, one_stop, gamma);
        if (step && step->contrast >= min_contrast) z.push_back(step->z_cm);
      }
    }
    if (z.empty()) return out;
    around = Median(z);
    if (pass == 1) {
      out.z_cm = around;
      out.columns = static_cast<int>(z.size());
      // Neighbouring columns see the edge through the same pixels: about one in ten is independent.
      const double n_independent = std::max(1.0, z.size() / 10.0);
      out.spread_cm = RobustSigma(z);
      out.sigma_cm = std::hypot(*out.spread_cm / std::sqrt(n_independent), pose_sigma_cm);
    }
  }
  return out;
}

// The reference_percentile of the valid (not NaN) values within +-half of each element of
// `line`: computed every few elements and linear in between; 0 where none is valid.
std::vector<float> WindowPercentiles(const std::vector<float>& line, int half, double q) {
  const int n = static_cast<int>(line.size());
  const int stride = 5;
  std::vector<float> at, buffer;
  for (int k = 0; k * stride < n + stride - 1; ++k) {
    const int i0 = std::min(k * stride, n - 1);
    buffer.clear();
    for (int i = std::max(0, i0 - half); i <= std::min(n - 1, i0 + half); ++i)
      if (!std::isnan(line[i])) buffer.push_back(line[i]);
    at.push_back(buffer.empty() ? 0.0f : static_cast<float>(Percentile(buffer, q)));
  }
  std::vector<float> out(n);
  for (int i = 0; i < n; ++i) {
    const size_t k = i / stride;
    const float t = static_cast<float>(i % stride) / stride;
    out[i] = k + 1 < at.size() ? at[k] + t * (at[k + 1] - at[k]) : at[k];
  }
  return out;
}

// The wall's own grey level near each sample of the matrix rows [r_top, r_bottom] of a wall
// image, whatever lies on it: the image cut into cells of kLevelCellCm (each its samples' median),
// each cell's level the median of the cells within +-half_width_cm, three times over, each time
// leaving out the cells darker than low or lighter than high times their level (the objects);
// then bilinear between the cells' centres. 0 where no cell near is seen. A dark door beside a
// window, or a window over half the wall's height, pulls a percentile of its row or column off
// the wall; the wall is what most of the 2 m around each point is.
constexpr double kLevelCellCm = 10.0;
cv::Mat WallLevel(const WallImage& w, const cv::Mat* exclude, int r_top, int r_bottom, double half_width_cm, double low,
                  double high) {
  const int rows = r_bottom - r_top + 1, cols = w.gray.cols;
  const int cell = std::max(1, static_cast<int>(std::lround(kLevelCellCm / w.step_cm)));
  const int cr = (rows + cell - 1) / cell, cc = (cols + cell - 1) / cell;
  cv::Mat value(cr, cc, CV_32F, cv::Scalar(std::nanf("")));
  std::vector<float> buffer;
  for (int i = 0; i < cr; ++i)
    for (int k = 0; k < cc; ++k) {
      buffer.clear();
      for (int r = r_top + i * cell; r < std::min(r_top + (i + 1) * cell, r_bottom + 1); ++r)
        for (int c = k * cell; c < std::min((k + 1) * cell, cols); ++c)
          if (const float g = w.gray.at<float>(r, c); !std::isnan(g) && !(exclude && exclude->at<uchar>(r, c)))
            buffer.push_back(g);
      if (2 * buffer.size() >= static_cast<size_t>(cell * cell))
        value.at<float>(i, k) = static_cast<float>(Percentile(buffer, 0.5));
    }
  const int half = std::max(1, static_cast<int>(half_width_cm / (cell * w.step_cm)));
  cv::Mat level(cr, cc, CV_32F, cv::Scalar(0));
  for (int pass = 0; pass < 3; ++pass) {
    cv::Mat next(cr, cc, CV_32F, cv::Scalar(0));
    for (int i = 0; i < cr; ++i)
      for (int k = 0; k < cc; ++k) {
        buffer.clear();
        for (int a = std::max(0, i - half); a <= std::min(cr - 1, i + half); ++a)
          for (int b = std::max(0, k - half); b <= std::min(cc - 1, k + half); ++b) {
            const float v = value.at<float>(a, b);
            if (std::isnan(v)) continue;
            const float l = level.at<float>(a, b);
            if (pass > 0 && l > 0.0f && (v < low * l || v > high * l)) continue;
            buffer.push_back(v);
          }
        if (!buffer.empty()) next.at<float>(i, k) = static_cast<float>(Percentile(buffer, 0.5));
        else if (pass > 0) next.at<float>(i, k) = level.at<float>(i, k);
      }
    level = next;
  }
  cv::Mat out(w.gray.rows, cols, CV_32F, cv::Scalar(0));
  for (int r = r_top; r <= r_bottom; ++r)
    for (int c = 0; c < cols; ++c) {
      // Bilinear between the centres of the four cells around the sample (clamped at the edges).
      const double y = (r - r_top + 0.5) / cell - 0.5, x = (c + 0.5) / cell - 0.5;
      const int i0 = std::clamp(static_cast<int>(std::floor(y)), 0, cr - 1);
      const int k0 = std::clamp(static_cast<int>(std::floor(x)), 0, cc - 1);
      const int i1 = std::min(i0 + 1, cr - 1), k1 = std::min(k0 + 1, cc - 1);
      const double ty = std::clamp(y - i0, 0.0, 1.0), tx = std::clamp(x - k0, 0.0, 1.0);
      double sum = 0.0, weight = 0.0;
      for (const auto& [i, k, f] : {std::tuple{i0, k0, (1 - ty) * (1 - tx)}, std::tuple{i0, k1, (1 - ty) * tx},
                                    std::tuple{i1, k0, ty * (1 - tx)}, std::tuple{i1, k1, ty * tx}})
        if (const float l = level.at<float>(i, k); l > 0.0f && f > 0.0) sum += f * l, weight += f;
      out.at<float>(r, c) = weight > 0.0 ? static_cast<float>(sum / weight) : 0.0f;
    }
  return out;
}

// The contrast across an edge between the mean grey levels inside and outside an object of this
// polarity: 1 - inside / outside for a darker one, 1 - outside / inside for a lighter one.
double Contrast(double inside, double outside, Polarity polarity) {
  return polarity == Polarity::kDarker ? 1.0 - inside / std::max(1.0, outside) : 1.0 - outside / std::max(1.0, inside);
}

// The object samples of one wall image within the band between the edges at z_bottom (the
// mopboard's top) and z_top (the ceiling's), less the margins: the threshold from the wall's
// brightness around each sample, then erosion and dilation (Alg. 4.1 Steps 2-4). "Black" is the
// thesis' word: with Polarity::kLighter the samples marked are those lighter than the wall.
struct Binarized {
  Polarity polarity = Polarity::kDarker;
  cv::Mat black;      // CV_8U, 1 an object's sample (darker or lighter), in the wall image's rows and columns
  cv::Mat threshold;  // CV_32F
  int j_lo = 0, j_hi = 0;  // band, bottom-up sample indices
  // Each column's band within [j_lo, j_hi]: clear of the edges by band_margin_px pixels of the
  // view each sample came from, where that is more than band_margin_cm.
  std::vector<int> column_lo, column_hi;
  // Whether the band's top is the ceiling's edge less the margins (else the wall image's top).
  bool top_at_ceiling = false;
};
// top_is_ceiling: z_top is the measured ceiling's edge (else the top of the upper wall images).
// The samples `exclude` marks (may be null) are left out of the wall's brightness, and so, for
// Polarity::kDarker, are those clipped at white (kClipped): a daylight window, or a lamp's glare,
// is not the wall a dark door is darker than.
constexpr float kClipped = 250.0f;
Binarized Binarize(const WallImage& w, double z_bottom, double z_top, bool top_is_ceiling, const HouseLayoutOptions& o,
                   Polarity polarity = Polarity::kDarker, const cv::Mat* exclude = nullptr) {
  Binarized b;
  b.polarity = polarity;
  // A sample of the darker objects' reference (NaN: left out).
  const auto sample = [&](int r, int c) {
    const float g = w.gray.at<float>(r, c);
    return (exclude && exclude->at<uchar>(r, c)) || g >= kClipped ? std::nanf("") : g;
  };
  const int rows = w.gray.rows, cols = w.gray.cols;
  b.j_lo = std::clamp(IndexOfHeight(w, z_bottom + o.band_margin_cm), 0, rows - 1);
  b.j_hi = std::clamp(IndexOfHeight(w, z_top - o.band_margin_cm), 0, rows - 1);
  b.top_at_ceiling = top_is_ceiling && IndexOfHeight(w, z_top - o.band_margin_cm) < rows;
  b.black = cv::Mat::zeros(rows, cols, CV_8U);
  b.threshold = cv::Mat(rows, cols, CV_32F, cv::Scalar(0));
  b.column_lo.assign(cols, b.j_lo);
  b.column_hi.assign(cols, b.j_hi);
  if (b.j_hi <= b.j_lo) return b;
  for (int c = 0; c < cols; ++c) {
    const Column col{&w, c};
    // A sample's blur reaches band_margin_px of its own view's pixels (0 where not seen).
    const auto blur_cm = [&](int j) {
      const double cm = o.band_margin_px * col.cm_per_px(j);
      return cm > o.band_margin_cm ? cm : 0.0;
    };
    int& lo = b.column_lo[c];
    int& hi = b.column_hi[c];
    while (hi > lo && col.center(hi) + blur_cm(hi) > z_top) --hi;
    while (lo < hi && col.center(lo) - blur_cm(lo) < z_bottom) ++lo;
  }
  const int r_top = rows - 1 - b.j_hi, r_bottom = rows - 1 - b.j_lo;  // matrix rows of the band
  if (polarity == Polarity::kLighter) {
    // Above lighter_threshold_ratio times the wall's own level.
    const cv::Mat level =
        WallLevel(w, exclude, r_top, r_bottom, o.reference_half_width_cm, o.threshold_fraction, o.lighter_threshold_ratio);
    for (int r = r_top; r <= r_bottom; ++r)
      for (int c = 0; c < cols; ++c) {
        const float g = w.gray.at<float>(r, c), l = level.at<float>(r, c);
        // Below white: on a wall lit to 232 or more, a window clipped at white is still lighter.
        const float t = std::min(static_cast<float>(o.lighter_threshold_ratio) * l, kClipped);
        b.threshold.at<float>(r, c) = t;
        if (!std::isnan(g) && l > 0.0f && l < kClipped && g > t) b.black.at<uchar>(r, c) = 1;
      }
  } else {
    // Below threshold_fraction of the reference along each column of the band (bottom-up) or
    // along each row, whichever is brighter.
    const int half = std::max(1, static_cast<int>(o.reference_half_width_cm / w.step_cm));
    cv::Mat column_ref(rows, cols, CV_32F, cv::Scalar(0));
    std::vector<float> line;
    for (int c = 0; c < cols; ++c) {
      line.clear();
      for (int r = r_top; r <= r_bottom; ++r) line.push_back(sample(r, c));
      const std::vector<float> ref = WindowPercentiles(line, half, o.reference_percentile);
      for (int r = r_top; r <= r_bottom; ++r) column_ref.at<float>(r, c) = ref[r - r_top];
    }
    for (int r = r_top; r <= r_bottom; ++r) {
      line.clear();
      for (int c = 0; c < cols; ++c) line.push_back(sample(r, c));
      const std::vector<float> row_ref = WindowPercentiles(line, half, o.reference_percentile);
      for (int c = 0; c < cols; ++c) {
        const float g = w.gray.at<float>(r, c);
        const float t = static_cast<float>(o.threshold_fraction) * std::max(row_ref[c], column_ref.at<float>(r, c));
        b.threshold.at<float>(r, c) = t;
        if (!std::isnan(g) && g < t) b.black.at<uchar>(r, c) = 1;
      }
    }
  }
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  cv::erode(b.black, b.black, kernel);
  cv::dilate(b.black, b.black, kernel);
  return b;
}

// One column's span of black samples in the band, bottom-up indices.
struct ColumnSpan {
  int first = 0, last = 0;
  bool touches_bottom = false, clipped_top = false;
  int stop = -1;
};

// The contrast (Contrast) across the boundary between samples j and j + step of a column (j
// inside, j + step outside), from the means of 3 samples each side beyond the two nearest (which
// the image's blur mixes); nullopt where a sample is not seen.
std::optional<double> StepContrast(const Column& col, int j, int step, Polarity polarity) {
  double inside = 0.0, outside = 0.0;
  for (int i = 1; i <= 3; ++i) {
    if (!col.valid(j - step * i) || !col.valid(j + step * (i + 1))) return std::nullopt;
    inside += col.g(j - step * i);
    outside += col.g(j + step * (i + 1));
  }
  return Contrast(inside, outside, polarity);
}

}  // namespace

namespace internal {

// The longest run of object samples (1) in `line`, when at least min_run long: where the two-way
// scan's ends bound two objects (a window, and a speck of the upper table's resampling above it),
// whose samples between fail the black ratio, the bigger one.
std::optional<vision::ScanSpan> LongestRun(const std::vector<std::uint8_t>& line, int min_run) {
  int best_first = -1, best_length = 0;
  for (int i = 0; i < static_cast<int>(line.size());) {
    if (!line[i]) {
      ++i;
      continue;
    }
    int k = i;
    while (k < static_cast<int>(line.size()) && line[k]) ++k;
    if (k - i > best_length) best_length = k - i, best_first = i;
    i = k;
  }
  if (best_length < min_run) return std::nullopt;
  return vision::ScanSpan{best_first, best_first + best_length - 1, 1.0};
}

}  // namespace internal

namespace {

// The two-way scan of one column. Beyond the thesis, each end of the span must be an edge: an end
// the threshold put in a shading gradient (next to a lamp's bright patch the wall falls below the
// threshold with no edge, or a door's top near the lamp stays above it) moves to the strongest
// step within the span or edge_snap beyond the end, and a span with no such step at an end that
// is not the region's bottom or the end of the view or wall image is dropped. Where the two-way
// scan finds no object, the column's longest run of object samples is taken (LongestRun).
std::optional<ColumnSpan> ScanColumn(const WallImage& w, const Binarized& b, int c, const HouseLayoutOptions& o) {
  const Column col{&w, c};
  int lo = -1, hi = -1;
  for (int j = b.column_lo[c]; j <= b.column_hi[c]; ++j)
    if (col.valid(j)) {
      if (lo < 0) lo = j;
      hi = j;
    }
  if (lo < 0) return std::nullopt;
  std::vector<std::uint8_t> line;
  for (int j = lo; j <= hi; ++j) line.push_back(b.black.at<uchar>(w.gray.rows - 1 - j, c));
  std::optional<vision::ScanSpan> span = vision::TwoWayScan(line, o.scan);
  if (!span) span = internal::LongestRun(line, o.scan.min_run);
  if (!span) return std::nullopt;
  ColumnSpan s;
  s.first = lo + span->first;
  s.last = lo + span->last;
  s.touches_bottom = s.first <= lo + 1;
  s.clipped_top = s.last >= hi - 1 && hi < b.column_hi[c];
  // step +1: the top end (outside above), -1: the bottom end (outside below).
  for (const int step : {+1, -1}) {
    // A door or window ends below the ceiling: a span running into the band's top there is a
    // shadow or shading reaching the ceiling, not an object's top, and must find its edge.
    const bool at_region_end =
        step > 0 ? s.clipped_top || (s.last >= hi - 1 && !(b.top_at_ceiling && hi == b.column_hi[c])) : s.touches_bottom;
    if (at_region_end) continue;
    int& end = step > 0 ? s.last : s.first;
    if (StepContrast(col, end, step, b.polarity).value_or(0.0) >= o.min_column_edge_contrast) continue;
    int best_j = -1;
    double best = o.min_column_edge_contrast;
    // Within the span, or up to edge_snap samples beyond this end (where the threshold stopped short).
    const int from = step > 0 ? s.first + o.scan.min_run : std::max(lo, s.first - o.edge_snap);
    const int to = step > 0 ? std::min(hi, s.last + o.edge_snap) : s.last - o.scan.min_run;
    for (int j = from; j <= to; ++j)
      if (const auto contrast = StepContrast(col, j, step, b.polarity); contrast && *contrast >= best)
        best = *contrast, best_j = j;
    if (best_j < 0) return std::nullopt;
    end = best_j;
  }
  s.stop = col.stop((s.first + s.last) / 2);
  return s;
}

bool Overlap(int a0, int a1, int b0, int b1) { return std::min(a1, b1) >= std::max(a0, b0); }

struct Group {
  int first_column = 0;
  std::vector<ColumnSpan> spans;  // one per column from first_column
  int last_column() const { return first_column + static_cast<int>(spans.size()) - 1; }
};

// Columns a combined object may bridge between two parts: a column or two whose scan failed where
// two stops' images meet does not split a window.
constexpr int kMaxColumnGap = 3;

// Whether g starts where m ends (touching, or at most kMaxColumnGap columns after it) with its
// first span overlapping m's last in height.
bool Adjacent(const Group& m, const Group& g) {
  const ColumnSpan& a = m.spans.back();
  const ColumnSpan& s = g.spans.front();
  return m.last_column() + 1 + kMaxColumnGap >= g.first_column && Overlap(a.first, a.last, s.first, s.last);
}

// g's columns after m's, the columns between them (at most kMaxColumnGap) given m's last span.
void Append(Group& m, const Group& g) {
  while (m.last_column() + 1 < g.first_column) m.spans.push_back(m.spans.back());
  m.spans.insert(m.spans.end(), g.spans.begin(), g.spans.end());
}

}  // namespace

namespace internal {

// An edge to a fraction of a sample along a profile through it: at(i) is the grey level i samples
// from the coarse boundary the threshold gave (i < 0 outside the object, i >= 0 inside; NaN where
// not seen). The edge is snapped to the strongest step within +-snap samples (a threshold on a
// wall lit unevenly, or clipped at white, can stop short of the edge), or to a step nearly as
// strong a frame's width inside it, then placed where the level crosses half-way between the mean
// outside (4-6 samples out; the frame's, between the two steps) and inside (3-5 samples in).
// Returns its position in samples from the coarse boundary, positive inwards, and its contrast
// (Contrast), or nullopt. The step is the grey level falling inwards for a darker object, rising
// for a lighter one.
// A frame round an opening is 4-12 samples wide (architraves are 5-10 cm; 1 cm samples), and its
// inner step at least this fraction of the outer one (at half of it, a daylight window's own
// shading inside it was taken for its edge in one of the varied suite's rooms).
constexpr int kMinFrameSamples = 4, kMaxFrameSamples = 12;
constexpr double kInnerStepFraction = 0.8;
std::optional<Edge> EdgeOffset(const std::function<float(int)>& at, int snap, Polarity polarity) {
  const float sign = polarity == Polarity::kDarker ? 1.0f : -1.0f;
  int boundary = 0;
  double best = 0.0;
  for (int i = -snap; i <= snap; ++i) {
    const float a = at(i - 1), b = at(i);
    if (std::isnan(a) || std::isnan(b)) continue;
    if (sign * (a - b) > best) best = sign * (a - b), boundary = i;
  }
  if (!(best > 0.0)) return std::nullopt;
  // A frame between the wall and the object (a white frame round a daylight window: wall, frame,
  // glass, each lighter) makes two steps the same way; the opening's edge is the inner one.
  // The strongest such step 4-12 samples inside the outer one.
  int frame_from = 0, inner = -1;
  double inner_best = kInnerStepFraction * best;
  for (int i = boundary + kMinFrameSamples; i <= boundary + kMaxFrameSamples; ++i) {
    const float a = at(i - 1), b = at(i);
    if (std::isnan(a) || std::isnan(b)) break;
    if (sign * (a - b) >= inner_best) inner_best = sign * (a - b), inner = i;
  }
  if (inner >= 0) frame_from = boundary + 1, boundary = inner;
  double inside = 0.0;
  for (int i = 0; i < 3; ++i) {
    const float in = at(boundary + 3 + i);
    if (std::isnan(in)) return std::nullopt;
    inside += in / 3.0;
  }
  double outside = 0.0;
  if (frame_from > 0) {
    // Outside the inner step: the frame's own level, between the two steps.
    int n = 0;
    for (int i = frame_from + 1; i <= boundary - 2; ++i)
      if (const float o = at(i); !std::isnan(o)) outside += o, ++n;
    if (n == 0) return std::nullopt;
    outside /= n;
  } else {
    for (int i = 0; i < 3; ++i) {
      const float o = at(boundary - 4 - i);
      if (std::isnan(o)) return std::nullopt;
      outside += o / 3.0;
    }
  }
  const double level = 0.5 * (outside + inside);
  // The crossing nearest the snapped boundary (between samples boundary - 1 and boundary).
  for (const int d : {0, -1, 1, -2, 2, -3}) {
    const int i = boundary - 1 + d;
    const float a = at(i), b = at(i + 1);
    if (std::isnan(a) || std::isnan(b)) continue;
    if ((a - level) * (b - level) <= 0 && a != b)
      return Edge{i + 0.5 + vision::ThresholdCrossing(a, b, level), Contrast(inside, outside, polarity)};
  }
  return std::nullopt;
}

}  // namespace internal

namespace {

// Measures an object from its columns' spans: each edge where the grey level crosses the threshold,
// the median over the object's rows or columns.
WallObject Measure(const WallImage& w, const Group& g, const HouseLayoutOptions& o, Polarity polarity) {
  WallObject obj;
  obj.wall = w.wall;
  obj.camera = w.camera;
  obj.polarity = polarity;
  obj.first_column = g.first_column;
  obj.last_column = g.last_column();
  std::vector<double> firsts, lasts;
  for (const ColumnSpan& s : g.spans) {
    firsts.push_back(s.first);
    lasts.push_back(s.last);
    obj.touches_bottom |= s.touches_bottom;
    obj.clipped_top |= s.clipped_top;
    if (std::find(obj.stops.begin(), obj.stops.end(), s.stop) == obj.stops.end()) obj.stops.push_back(s.stop);
  }
  const int j_first = static_cast<int>(Median(firsts)), j_last = static_cast<int>(Median(lasts));
  // Touching or clipped in most columns, not in one.
  int touching = 0, clipped = 0;
  for (const ColumnSpan& s : g.spans) touching += s.touches_bottom, clipped += s.clipped_top;
  obj.touches_bottom = 2 * touching > static_cast<int>(g.spans.size());
  obj.clipped_top = 2 * clipped > static_cast<int>(g.spans.size());

  const auto gray = [&](int j, int c) { return w.gray.at<float>(w.gray.rows - 1 - j, c); };
  const auto res = [&](int j, int c) { return w.cm_per_px.at<float>(w.gray.rows - 1 - j, c); };
  const double step = w.step_cm;
  const int margin = 3;
  auto sigma = [&](const std::vector<double>& v, double cm_per_px) {
    const double stat = v.size() > 1 ? 1.2533 * RobustSigma(v) / std::sqrt(static_cast<double>(v.size())) : step;
    return std::sqrt(stat * stat + std::pow(o.edge_sigma_px * cm_per_px, 2) + o.pose_sigma_cm * o.pose_sigma_cm);
  };
  const auto valid = [&](int j, int c) { return j >= 0 && j < w.gray.rows && c >= 0 && c < w.gray.cols; };
  const auto gray_or_nan = [&](int j, int c) { return valid(j, c) ? gray(j, c) : std::nanf(""); };
  // Left and right: along the rows inside the object; `pos` is in samples from the boundary
  // between the object's outermost column and the next one out, positive inwards.
  for (const bool left : {true, false}) {
    const int c_in = left ? obj.first_column : obj.last_column;
    const int inward = left ? 1 : -1;
    std::vector<double> s, contrast;
    double resolution = 0.0;
    for (int j = j_first + margin; j <= j_last - margin; ++j) {
      const auto edge = internal::EdgeOffset([&](int i) { return gray_or_nan(j, c_in + inward * i); }, o.edge_snap, polarity);
      if (!edge) continue;
      s.push_back(w.S(c_in) - inward * 0.5 * step + inward * edge->position * step);
      contrast.push_back(edge->contrast);
      resolution = std::max(resolution, static_cast<double>(res(j, c_in)));
    }
    const double edge = s.empty() ? w.S(c_in) - inward * 0.5 * step : Median(s);
    (left ? obj.left_cm : obj.right_cm) = edge;
    (left ? obj.left_sigma_cm : obj.right_sigma_cm) = sigma(s, resolution);
    (left ? obj.left_contrast : obj.right_contrast) = contrast.empty() ? 0.0 : Median(contrast);
  }
  // Bottom and top: along the columns inside the object.
  for (const bool bottom : {true, false}) {
    const int inward = bottom ? 1 : -1;
    std::vector<double> z, contrast;
    double resolution = 0.0;
    for (size_t i = margin; i + margin < g.spans.size(); ++i) {
      const int c = g.first_column + static_cast<int>(i);
      const int j_in = bottom ? g.spans[i].first : g.spans[i].last;
      const auto edge = internal::EdgeOffset([&](int k) { return gray_or_nan(j_in + inward * k, c); }, o.edge_snap, polarity);
      if (!edge) continue;
      const Column col{&w, c};
      z.push_back(col.center(j_in) - inward * 0.5 * step + inward * edge->position * step);
      contrast.push_back(edge->contrast);
      resolution = std::max(resolution, static_cast<double>(res(j_in, c)));
    }
    const Column col{&w, obj.first_column};
    const double edge = z.empty() ? (bottom ? col.center(j_first) - 0.5 * step : col.center(j_last) + 0.5 * step) : Median(z);
    (bottom ? obj.bottom_cm : obj.top_cm) = edge;
    (bottom ? obj.bottom_sigma_cm : obj.top_sigma_cm) = sigma(z, resolution);
    (bottom ? obj.bottom_contrast : obj.top_contrast) = contrast.empty() ? 0.0 : Median(contrast);
  }
  // A top without contrast is no edge: the object went on where the region's samples ended.
  if (obj.top_contrast < o.min_edge_contrast) obj.clipped_top = true;
  return obj;
}

// Steps 3-4 on one wall image binarized for one polarity: its individual objects and combined ones.
void FindObjectsOf(const WallImage& w, const Binarized& b, const HouseLayoutOptions& o,
                   std::vector<WallObject>* individual, std::vector<WallObject>* combined) {
  const int max_jump = static_cast<int>(std::ceil(o.max_span_jump_cm / w.step_cm));
  std::vector<Group> singles;  // per image
  std::optional<ColumnSpan> previous;
  for (int c = 0; c < w.gray.cols; ++c) {
    const std::optional<ColumnSpan> s = ScanColumn(w, b, c, o);
    if (!s) {
      previous.reset();
      continue;
    }
    // A column continues the object of the one before when their spans overlap and neither end
    // jumps (a rectangle's ends are level; a shadow beside a door is not part of it).
    const bool continues = previous && Overlap(previous->first, previous->last, s->first, s->last) &&
                           std::abs(previous->first - s->first) <= max_jump && std::abs(previous->last - s->last) <= max_jump;
    if (!continues || previous->stop != s->stop) singles.push_back(Group{c, {}});
    singles.back().spans.push_back(*s);
    previous = s;
  }
  // Combining: consecutive individual objects that touch (or nearly: kMaxColumnGap) and overlap in
  // height are one.
  std::vector<Group> merged;
  for (const Group& g : singles) {
    if (!merged.empty()) {
      Group& m = merged.back();
      const ColumnSpan& a = m.spans.back();
      const ColumnSpan& s = g.spans.front();
      if (Adjacent(m, g) && std::abs(a.first - s.first) <= max_jump && std::abs(a.last - s.last) <= max_jump) {
        Append(m, g);
        continue;
      }
    }
    merged.push_back(g);
  }
  // Big enough, and with sharp sides: a shading gradient on an unevenly lit wall (a lamp near a
  // short wall, a corner's shadow) can fall below the threshold, but not with this contrast.
  const auto real = [&](const WallObject& obj) {
    const bool sharp = obj.left_contrast >= o.min_edge_contrast && obj.right_contrast >= o.min_edge_contrast;
    return sharp && obj.right_cm - obj.left_cm >= o.min_object_width_cm &&
           (obj.top_cm - obj.bottom_cm >= o.min_object_height_cm || obj.clipped_top || obj.touches_bottom);
  };
  for (const Group& g : singles)
    if (WallObject obj = Measure(w, g, o, b.polarity); real(obj)) individual->push_back(std::move(obj));
  // Split parts of one object rejoined: neighbours that touch, overlap in height, and meet
  // without an edge between them (a door whose top runs into a shading gradient over part of
  // its width was split where its spans jump); each object is then measured on its median span.
  std::vector<Group> joined;
  std::vector<WallObject> measured;  // measured[i] of joined[i]
  for (const Group& g : merged) {
    WallObject obj = Measure(w, g, o, b.polarity);
    if (!joined.empty()) {
      Group& m = joined.back();
      if (Adjacent(m, g) && measured.back().right_contrast < o.min_edge_contrast && obj.left_contrast < o.min_edge_contrast) {
        Append(m, g);
        measured.back() = Measure(w, m, o, b.polarity);
        continue;
      }
    }
    joined.push_back(g);
    measured.push_back(std::move(obj));
  }
  for (WallObject& obj : measured)
    if (real(obj)) combined->push_back(std::move(obj));
}

// Steps 3-4 on one camera's wall images, objects darker and lighter than the wall: the individual
// objects (one image each) and the combined ones.
void FindObjects(const std::vector<WallImage>& walls, double z_bottom, double z_top, bool top_is_ceiling,
                 const HouseLayoutOptions& o, std::vector<WallObject>* individual, std::vector<WallObject>* combined) {
  for (const WallImage& w : walls) {
    if (!o.find_lighter) {
      FindObjectsOf(w, Binarize(w, z_bottom, z_top, top_is_ceiling, o, Polarity::kDarker), o, individual, combined);
      continue;
    }
    if (w.camera == CameraId::kLower) {
      // The lower camera sees no window (they stand above the mopboard's 5-20 cm and its 60):
      // the darker objects as the thesis has them, then the lighter ones on the wall's level
      // without them (a dark door over half of a short wall would pass for the wall itself).
      const Binarized darker = Binarize(w, z_bottom, z_top, top_is_ceiling, o, Polarity::kDarker);
      FindObjectsOf(w, darker, o, individual, combined);
      FindObjectsOf(w, Binarize(w, z_bottom, z_top, top_is_ceiling, o, Polarity::kLighter, &darker.black), o, individual,
                    combined);
      continue;
    }
    // The upper camera sees the daylight windows, whose light pulls the darker objects'
    // reference up (the wall beside a window went dark): the lighter objects first, then the
    // darker ones with the confirmed lighter objects left out of the wall's brightness (those
    // with a top edge under the ceiling: a lamp lighting the wall up to it is no object).
    std::vector<WallObject> lighter_individual, lighter_combined;
    FindObjectsOf(w, Binarize(w, z_bottom, z_top, top_is_ceiling, o, Polarity::kLighter), o, &lighter_individual,
                  &lighter_combined);
    cv::Mat confirmed = cv::Mat::zeros(w.gray.rows, w.gray.cols, CV_8U);
    for (const WallObject& obj : lighter_combined) {
      if (obj.clipped_top) continue;
      const int grow = 3;  // samples: the edges' blur
      const int r0 = std::max(0, w.gray.rows - 1 - IndexOfHeight(w, obj.top_cm) - grow);
      const int r1 = std::min(w.gray.rows - 1, w.gray.rows - 1 - IndexOfHeight(w, obj.bottom_cm) + grow);
      const int c0 = std::max(0, obj.first_column - grow), c1 = std::min(w.gray.cols - 1, obj.last_column + grow);
      if (r1 >= r0 && c1 >= c0) confirmed(cv::Rect(c0, r0, c1 - c0 + 1, r1 - r0 + 1)).setTo(1);
    }
    FindObjectsOf(w, Binarize(w, z_bottom, z_top, top_is_ceiling, o, Polarity::kDarker, &confirmed), o, individual,
                  combined);
    individual->insert(individual->end(), lighter_individual.begin(), lighter_individual.end());
    combined->insert(combined->end(), lighter_combined.begin(), lighter_combined.end());
  }
}

double AlongOverlap(const WallObject& a, const WallObject& b) {
  const double overlap = std::min(a.right_cm, b.right_cm) - std::max(a.left_cm, b.left_cm);
  const double narrower = std::min(a.right_cm - a.left_cm, b.right_cm - b.left_cm);
  return narrower > 0 ? overlap / narrower : 0.0;
}

// Inverse-variance mean of two measurements of one edge.
std::pair<double, double> Fuse(double a, double sa, double b, double sb) {
  const double wa = 1.0 / (sa * sa), wb = 1.0 / (sb * sb);
  return {(wa * a + wb * b) / (wa + wb), std::sqrt(1.0 / (wa + wb))};
}

}  // namespace

namespace internal {

// The upper objects with those that lie over one lower object touching the mopboard (a door's
// foot) joined into one: an open door's leaf, nearer than the wall, shows on the upper camera's
// wall image beside the doorway and higher, as pieces of its own. The joined object spans them
// all; its top is the widest piece's (the doorway's).
std::vector<WallObject> JoinedOverDoors(const std::vector<WallObject>& upper, const std::vector<WallObject>& lower) {
  std::vector<WallObject> out;
  std::vector<bool> taken(upper.size(), false);
  for (const WallObject& foot : lower) {
    if (!foot.touches_bottom) continue;
    std::vector<size_t> over;
    for (size_t i = 0; i < upper.size(); ++i) {
      const WallObject& u = upper[i];
      if (taken[i] || u.wall != foot.wall || u.polarity != foot.polarity) continue;
      const double overlap = std::min(u.right_cm, foot.right_cm) - std::max(u.left_cm, foot.left_cm);
      if (overlap >= 0.5 * (u.right_cm - u.left_cm)) over.push_back(i);
    }
    if (over.size() < 2) continue;
    size_t widest = over[0];
    for (const size_t i : over)
      if (upper[i].right_cm - upper[i].left_cm > upper[widest].right_cm - upper[widest].left_cm) widest = i;
    WallObject joined = upper[widest];
    for (const size_t i : over) {
      const WallObject& u = upper[i];
      taken[i] = true;
      if (u.left_cm < joined.left_cm) joined.left_cm = u.left_cm, joined.left_sigma_cm = u.left_sigma_cm;
      if (u.right_cm > joined.right_cm) joined.right_cm = u.right_cm, joined.right_sigma_cm = u.right_sigma_cm;
      joined.bottom_cm = std::min(joined.bottom_cm, u.bottom_cm);
      joined.touches_bottom |= u.touches_bottom;
      joined.first_column = std::min(joined.first_column, u.first_column);
      joined.last_column = std::max(joined.last_column, u.last_column);
    }
    out.push_back(joined);
  }
  for (size_t i = 0; i < upper.size(); ++i)
    if (!taken[i]) out.push_back(upper[i]);
  return out;
}

}  // namespace internal

namespace {

OpeningEstimate FromObject(const WallObject& o, OpeningEstimate::Type type) {
  OpeningEstimate e;
  e.type = type;
  e.wall = o.wall;
  e.offset_cm = o.left_cm;
  e.width_cm = o.right_cm - o.left_cm;
  e.bottom_cm = o.bottom_cm;
  e.top_cm = o.top_cm;
  e.sigma = OpeningEstimate::Sigma{o.left_sigma_cm, std::hypot(o.left_sigma_cm, o.right_sigma_cm), o.bottom_sigma_cm,
                                   o.top_sigma_cm};
  return e;
}

}  // namespace

std::string HouseLayoutOptions::Check() const {
  if (const std::string e = images.Check(); !e.empty()) return "images." + e;
  if (const std::string e = scan.Check(); !e.empty()) return "scan." + e;
  if (!(threshold_fraction > 0 && threshold_fraction < 1)) return "threshold_fraction: expected in (0, 1)";
  if (!(reference_percentile > 0 && reference_percentile <= 1)) return "reference_percentile: expected in (0, 1]";
  if (!(reference_half_width_cm > 0)) return "reference_half_width_cm: expected > 0";
  if (!(lighter_threshold_ratio > 1)) return "lighter_threshold_ratio: expected > 1";
  if (!(mopboard_height_cm > 0)) return "mopboard_height_cm: expected > 0";
  if (mopboard_from_parallax_cm && !(*mopboard_from_parallax_cm > 0)) return "mopboard_from_parallax_cm: expected > 0";
  if (!(camera_gamma > 0 && camera_gamma <= 10)) return "camera_gamma: expected in (0, 10]";
  if (!(plaster_behind_face_cm >= 0 && std::isfinite(plaster_behind_face_cm)))
    return "plaster_behind_face_cm: expected a finite number >= 0";
  if (!(band_margin_cm >= 0)) return "band_margin_cm: expected >= 0";
  if (!(band_margin_px >= 0)) return "band_margin_px: expected >= 0";
  if (edge_window < 2) return "edge_window: expected >= 2";
  if (edge_snap < 0) return "edge_snap: expected >= 0";
  if (!(ceiling_systematic_sigma_cm >= 0)) return "ceiling_systematic_sigma_cm: expected >= 0";
  if (!(min_object_width_cm >= 0 && min_object_height_cm >= 0)) return "min_object_width_cm, min_object_height_cm: expected >= 0";
  if (!(max_span_jump_cm >= 0)) return "max_span_jump_cm: expected >= 0";
  if (!(min_opening_cm >= 0)) return "min_opening_cm: expected >= 0";
  if (!(min_edge_contrast >= 0 && min_edge_contrast < 1)) return "min_edge_contrast: expected in [0, 1)";
  if (!(min_column_edge_contrast >= 0 && min_column_edge_contrast < 1))
    return "min_column_edge_contrast: expected in [0, 1)";
  if (!(min_match_overlap > 0 && min_match_overlap <= 1)) return "min_match_overlap: expected in (0, 1]";
  if (!(edge_sigma_px >= 0 && pose_sigma_cm >= 0)) return "edge_sigma_px, pose_sigma_cm: expected >= 0";
  return "";
}

EdgeHeight FindCeilingEdge(const std::vector<WallImage>& upper, const HouseLayoutOptions& o) {
  const double ceiling_pose_sigma = std::hypot(o.pose_sigma_cm, o.ceiling_systematic_sigma_cm);
  std::vector<EdgeHeight> ways;
  for (const bool one_stop : {false, true})
    for (const auto& [signal, min_contrast] : {std::pair{Signal::kFalling, 0.1}, std::pair{Signal::kRising, 0.1},
                                               std::pair{Signal::kChroma, kMinCeilingChroma}})
      ways.push_back(MedianEdge(upper, o.ceiling_search_from_cm, o.images.upper_z_max_cm, o.edge_window, signal,
                                min_contrast, ceiling_pose_sigma, one_stop, o.camera_gamma));
  int most = 0;
  for (const EdgeHeight& e : ways) most = std::max(most, e.z_cm ? e.columns : 0);
  EdgeHeight ceiling = ways[0];
  for (const EdgeHeight& e : ways)
    if (e.z_cm && 3 * e.columns >= most && (!ceiling.z_cm || 3 * ceiling.columns < most || *e.spread_cm < *ceiling.spread_cm))
      ceiling = e;
  return ceiling;
}

HouseLayoutResult DetectHouseLayout(const FloorLayout& floor, const std::vector<StopImages>& stops, const RigViews& rig,
                                    const HouseLayoutOptions& o) {
  HouseLayoutResult out;
  const std::vector<WallImage> lower = BuildWallImages(floor, stops, rig, CameraId::kLower, o.images);
  const FloorLayout plaster = AtPlaster(floor, o.plaster_behind_face_cm, 0.0);
  const std::vector<WallImage> upper = BuildWallImages(plaster, stops, rig, CameraId::kUpper, o.images);

  // Step 2: the ceiling's edge in the upper images, the mopboard's top in the lower ones.
  const EdgeHeight ceiling = FindCeilingEdge(upper, o);
  out.ceiling_cm = ceiling.z_cm;
  out.ceiling_sigma_cm = ceiling.sigma_cm;
  out.ceiling_columns = ceiling.columns;
  out.ceiling_spread_cm = ceiling.spread_cm;
  double mopboard = o.mopboard_height_cm;
  if (o.mopboard_from_parallax_cm) {
    out.mopboard_cm = mopboard = *o.mopboard_from_parallax_cm;
  } else if (o.measure_mopboard) {
    const EdgeHeight m = MedianEdge(lower, 1.0, 30.0, 3, Signal::kRising, 0.3, 0.0, /*one_stop=*/false, o.camera_gamma);
    out.mopboard_cm = m.z_cm;
    out.mopboard_columns = m.columns;
    if (m.z_cm) mopboard = *m.z_cm;
  }

  // Steps 3-4 in the regions between the mopboard's top and the ceiling's edge.
  const double top = out.ceiling_cm.value_or(o.images.upper_z_max_cm);
  const bool top_is_ceiling = out.ceiling_cm.has_value();
  FindObjects(lower, mopboard, top, top_is_ceiling, o, &out.individual_lower, &out.combined_lower);
  FindObjects(upper, mopboard, top, top_is_ceiling, o, &out.individual_upper, &out.combined_upper);
  // The upper objects along the plaster's walls, placed along the face's as the lower ones are.
  for (std::vector<WallObject>* objects : {&out.individual_upper, &out.combined_upper})
    for (WallObject& w : *objects) {
      const double shift = PlasterShiftAlong(floor, plaster, static_cast<size_t>(w.wall));
      w.left_cm -= shift, w.right_cm -= shift;
    }

  // Step 5, Alg. 5.3 per wall.
  const std::vector<WallObject> upper_objects = internal::JoinedOverDoors(out.combined_upper, out.combined_lower);
  std::vector<bool> used(out.combined_lower.size(), false);
  for (const WallObject& o2 : upper_objects) {
    int match = -1;
    double best = o.min_match_overlap;
    for (size_t j = 0; j < out.combined_lower.size(); ++j) {
      const WallObject& o1 = out.combined_lower[j];
      if (used[j] || o1.wall != o2.wall || o1.polarity != o2.polarity) continue;
      if (const double overlap = AlongOverlap(o1, o2); overlap >= best) best = overlap, match = static_cast<int>(j);
    }
    if (match < 0) {
      out.openings.push_back(FromObject(o2, OpeningEstimate::Type::kWindow));
      continue;
    }
    used[match] = true;
    const WallObject& o1 = out.combined_lower[match];
    if (!o1.touches_bottom) {
      // A window seen by both cameras: its bottom from the lower, its top from the upper.
      OpeningEstimate e = FromObject(o2, OpeningEstimate::Type::kWindow);
      e.bottom_cm = o1.bottom_cm;
      e.sigma->bottom_cm = o1.bottom_sigma_cm;
      out.openings.push_back(e);
      continue;
    }
    // A door: its sides from both cameras, its top from the upper, its foot on the floor.
    const auto [left, left_sigma] = Fuse(o1.left_cm, o1.left_sigma_cm, o2.left_cm, o2.left_sigma_cm);
    const auto [right, right_sigma] = Fuse(o1.right_cm, o1.right_sigma_cm, o2.right_cm, o2.right_sigma_cm);
    OpeningEstimate e;
    e.type = OpeningEstimate::Type::kDoor;
    e.wall = o2.wall;
    e.offset_cm = left;
    e.width_cm = right - left;
    e.bottom_cm = 0.0;
    e.top_cm = o2.top_cm;
    e.sigma = OpeningEstimate::Sigma{left_sigma, std::hypot(left_sigma, right_sigma), 0.0, o2.top_sigma_cm};
    out.openings.push_back(e);
  }
  for (size_t j = 0; j < out.combined_lower.size(); ++j)
    if (!used[j]) out.openings.push_back(FromObject(out.combined_lower[j], OpeningEstimate::Type::kWindow));
  // No opening without an extent: a window whose fused bottom (lower camera) reaches its top (upper
  // camera) was two objects that do not belong together, not a window (layout.json requires top >
  // bottom and width > 0).
  std::erase_if(out.openings, [](const OpeningEstimate& e) { return !(e.top_cm > e.bottom_cm && e.width_cm > 0); });
  // Nor one smaller than any door or window: what is left of a door's frame, a picture, a patch of
  // light between two lamps.
  std::erase_if(out.openings, [&](const OpeningEstimate& e) {
    return e.width_cm < o.min_opening_cm || e.top_cm - e.bottom_cm < o.min_opening_cm;
  });
  std::stable_sort(out.openings.begin(), out.openings.end(), [](const OpeningEstimate& a, const OpeningEstimate& b) {
    return a.wall != b.wall ? a.wall < b.wall : a.offset_cm < b.offset_cm;
  });
  return out;
}

std::vector<StopImages> SurveyStopImages(const std::vector<navigation::CycleRecord>& cycles,
                                         const std::vector<geometry::Pose2>& poses,
                                         std::vector<robot::ImagePair> images, int wall_count) {
  std::vector<StopImages> stops;
  for (size_t i = 0; i < cycles.size(); ++i) {
    const int w = cycles[i].wall_index % wall_count;
    stops.push_back({poses.empty() ? cycles[i].pose : poses[i], std::move(images[i].lower), std::move(images[i].upper),
                     (wall_count - w) % wall_count});
  }
  return stops;
}

FloorLayout WithHouseLayout(FloorLayout floor, const HouseLayoutResult& house) {
  floor.ceiling_height_cm = house.ceiling_cm;
  floor.ceiling_sigma_cm = house.ceiling_sigma_cm;
  floor.mopboard_height_cm = house.mopboard_cm;
  floor.openings = house.openings;
  return floor;
}

}  // namespace omnihouse::layout
