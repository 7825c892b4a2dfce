// SPDX-License-Identifier: MIT
#include "omnihouse/layout/wall_images.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <opencv2/imgproc.hpp>

#include "omnihouse/geometry/frames.h"
#include "omnihouse/geometry/polygon.h"

namespace omnihouse::layout {
namespace {

using Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;


// Through `camera`'s calibrated table, the pixel that sees the point at horizontal position
// `local` (CCS_local, cm) and height z: nullopt when the ray's elevation from the focal point is
// above max_local_el or its CCS elevation outside [min_el, max_el] (radians), or the table does
// not cover it. The one projection of PixelOf and BuildWallImages.
std::optional<Vector2d> ProjectLocal(const camera::Rig& rig, const camera::PanoTable& table, camera::CameraId camera,
                                     const Vector2d& local, double z, double min_el, double max_el, double max_local_el) {
  const camera::Ray in_local{std::atan2(local.y(), local.x()), std::atan2(z - rig.focal_height_cm(camera), local.norm())};
  if (in_local.elevation_rad > max_local_el) return std::nullopt;
  const camera::Ray ray = rig.CcsRayFromLocal(camera, in_local);
  if (ray.elevation_rad < min_el || ray.elevation_rad > max_el) return std::nullopt;
  return table.Forward(ray);
}

// Bilinear grey level at a pixel (x right, y down, (0, 0) the centre of the top-left pixel).
float Bilinear(const cv::Mat& gray, const Vector2d& px) {
  const int x0 = static_cast<int>(std::floor(px.x())), y0 = static_cast<int>(std::floor(px.y()));
  const float fx = static_cast<float>(px.x() - x0), fy = static_cast<float>(px.y() - y0);
  const uchar* r0 = gray.ptr<uchar>(y0);
  const uchar* r1 = gray.ptr<uchar>(y0 + 1);
  const float top = r0[x0] + fx * (r0[x0 + 1] - r0[x0]);
  const float bottom = r1[x0] + fx * (r1[x0 + 1] - r1[x0]);
  return top + fy * (bottom - top);
}

// Bilinear chromaticity (WallImage::chroma) at a pixel of an 8-bit BGR image.
cv::Vec2f BilinearChroma(const cv::Mat& bgr, const Vector2d& px) {
  const int x0 = static_cast<int>(std::floor(px.x())), y0 = static_cast<int>(std::floor(px.y()));
  const float fx = static_cast<float>(px.x() - x0), fy = static_cast<float>(px.y() - y0);
  cv::Vec3f c(0, 0, 0);
  for (int dy = 0; dy <= 1; ++dy)
    for (int dx = 0; dx <= 1; ++dx) {
      const float weight = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy);
      const cv::Vec3b& v = bgr.at<cv::Vec3b>(y0 + dy, x0 + dx);
      c += weight * cv::Vec3f(v[0], v[1], v[2]);
    }
  const float sum = std::max(1.0f, c[0] + c[1] + c[2]);
  return {(c[2] - c[1]) / sum, (c[2] + c[1] - 2 * c[0]) / (2 * sum)};
}

cv::Mat Grey(const cv::Mat& image) {
  if (image.empty() || image.channels() == 1) return image;
  cv::Mat g;
  cv::cvtColor(image, g, cv::COLOR_BGR2GRAY);
  return g;
}

struct StopGeometry {
  Vector2d mast;          // CCS_local origin in the GCS
  Eigen::Matrix2d local_from_gcs;
  cv::Mat image;          // grey
  cv::Mat colour;         // BGR, or empty
};

}  // namespace

std::string WallImageOptions::Check() const {
  if (!(step_cm > 0)) return "step_cm: expected > 0";
  if (!(lower_z_max_cm > lower_z_min_cm)) return "lower_z_min_cm, lower_z_max_cm: expected min < max";
  if (!(upper_z_max_cm > upper_z_min_cm)) return "upper_z_min_cm, upper_z_max_cm: expected min < max";
  if (!(max_range_cm > 0)) return "max_range_cm: expected > 0";
  if (!(max_incidence_deg > 0 && max_incidence_deg < 90)) return "max_incidence_deg: expected in (0, 90)";
  if (!(elevation_margin_deg >= 0)) return "elevation_margin_deg: expected >= 0";
  if (!(max_elevation_deg > 0 && max_elevation_deg <= 90)) return "max_elevation_deg: expected in (0, 90]";
  return "";
}

std::vector<CoverRange> CoverRanges(double length_cm, const std::vector<double>& along_cm) {
  const int m = static_cast<int>(along_cm.size());
  std::vector<int> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return along_cm[a] < along_cm[b]; });
  std::vector<CoverRange> out(m);
  for (int r = 0; r < m; ++r) {
    const int i = order[r];
    // Step 1: the midpoints of consecutive spots, projected (the spots are on the wall's line
    // already, so the projection of the midpoint is the mean of their positions).
    const double begin = r == 0 ? 0.0 : 0.5 * (along_cm[order[r - 1]] + along_cm[i]);
    const double end = r == m - 1 ? length_cm : 0.5 * (along_cm[i] + along_cm[order[r + 1]]);
    out[i] = {std::clamp(begin, 0.0, length_cm), std::clamp(end, 0.0, length_cm)};
  }
  return out;
}

std::optional<Eigen::Vector2d> PixelOf(const Eigen::Vector3d& p, const geometry::Pose2& pose, const RigViews& views,
                                       camera::CameraId camera, double elevation_margin_deg) {
  const camera::Rig rig(views.rig);
  const camera::PanoTable& table = camera == camera::CameraId::kLower ? views.lower_table : views.upper_table;
  const geometry::Pose2 gcs_from_local = geometry::GcsFromCcsLocalTransform(pose, views.rig.l_bias_cm);
  const Vector2d local = gcs_from_local.RotationMatrix().transpose() * (p.head<2>() - gcs_from_local.translation);
  const std::optional<Vector2d> px =
      ProjectLocal(rig, table, camera, local, p.z(), table.options().min_elevation_rad + elevation_margin_deg * kDeg,
                   table.options().max_elevation_rad - elevation_margin_deg * kDeg, std::numeric_limits<double>::infinity());
  if (!px || px->x() < 0 || px->y() < 0 || px->x() > table.width_px() - 1 || px->y() > table.height_px() - 1) return std::nullopt;
  return px;
}

std::vector<WallImage> BuildWallImages(const FloorLayout& layout, const std::vector<StopImages>& stops,
                                       const RigViews& views, camera::CameraId camera,
                                       const WallImageOptions& options) {
  const camera::Rig rig(views.rig);
  const bool lower = camera == camera::CameraId::kLower;
  const camera::PanoTable& table = lower ? views.lower_table : views.upper_table;
  const double min_el = table.options().min_elevation_rad + options.elevation_margin_deg * kDeg;
  const double max_el = table.options().max_elevation_rad - options.elevation_margin_deg * kDeg;
  const double max_local_el = options.max_elevation_deg * kDeg;
  const double cos_max_incidence = std::cos(options.max_incidence_deg * kDeg);
  const double z_min = lower ? options.lower_z_min_cm : options.upper_z_min_cm;
  const double z_max = lower ? options.lower_z_max_cm : options.upper_z_max_cm;
  const int rows = static_cast<int>(std::ceil((z_max - z_min) / options.step_cm));

  std::vector<StopGeometry> geo(stops.size());
  for (size_t i = 0; i < stops.size(); ++i) {
    const geometry::Pose2 gcs_from_local = geometry::GcsFromCcsLocalTransform(stops[i].pose, views.rig.l_bias_cm);
    geo[i].mast = gcs_from_local.translation;
    geo[i].local_from_gcs = gcs_from_local.RotationMatrix().transpose();
    const cv::Mat& image = lower ? stops[i].lower : stops[i].upper;
    geo[i].image = Grey(image);
    if (image.type() == CV_8UC3) geo[i].colour = image;
  }

  // Only the ceiling's edge, in the upper camera's images, is looked for in colour.
  const bool colour = !lower && std::all_of(geo.begin(), geo.end(), [](const StopGeometry& g) { return g.image.empty() || !g.colour.empty(); });
  const int n = static_cast<int>(layout.corners.size());
  std::vector<WallImage> out;
  for (int k = 0; k < n; ++k) {
    const Vector2d a = layout.corners[k], b = layout.corners[(k + 1) % n];
    const double length = (b - a).norm();
    const Vector2d dir = (b - a) / length, normal(-dir.y(), dir.x());
    WallImage w;
    w.wall = k;
    w.camera = camera;
    w.z0_cm = z_min;
    w.step_cm = options.step_cm;
    w.length_cm = length;
    const int cols = std::max(1, static_cast<int>(std::floor(length / options.step_cm)));
    w.gray = cv::Mat(rows, cols, CV_32F, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
    w.stop = cv::Mat(rows, cols, CV_32S, cv::Scalar(-1));
    w.cm_per_px = cv::Mat(rows, cols, CV_32F, cv::Scalar(0));
    if (colour) w.chroma = cv::Mat(rows, cols, CV_32FC2, cv::Scalar::all(std::numeric_limits<float>::quiet_NaN()));

    // Alg. 5.2 Steps 1-2: the cover ranges of the wall's own spots.
    std::vector<int> own;
    std::vector<double> along;
    for (size_t i = 0; i < stops.size(); ++i) {
      if (stops[i].layout_wall != k) continue;
      own.push_back(static_cast<int>(i));
      along.push_back((geo[i].mast - a).dot(dir));
    }
    const std::vector<CoverRange> ranges = CoverRanges(length, along);

    std::vector<std::pair<double, int>> candidates;
    for (int c = 0; c < cols; ++c) {
      const double s = w.S(c);
      const Vector2d x = a + s * dir;
      int owner = -1;
      for (size_t r = 0; r < own.size(); ++r)
        if (s >= ranges[r].begin_cm && s < ranges[r].end_cm) owner = own[r];
      // The stops that can see this column: in front of the wall, near and square enough, with
      // no other wall in between; the cover range's spot first, the rest nearest first.
      candidates.clear();
      for (size_t i = 0; i < stops.size(); ++i) {
        if (geo[i].image.empty()) continue;
        const Vector2d v = x - geo[i].mast;
        const double range = v.norm();
        if (!(range > 1.0) || range > options.max_range_cm) continue;
        if (-v.dot(normal) < cos_max_incidence * range) continue;
        bool hidden = false;
        for (int j = 0; j < n && !hidden; ++j)
          if (j != k) hidden = geometry::SegmentsProperlyCross(geo[i].mast, x, layout.corners[j], layout.corners[(j + 1) % n]);
        if (hidden) continue;
        candidates.emplace_back(static_cast<int>(i) == owner ? -1.0 : range, static_cast<int>(i));
      }
      std::sort(candidates.begin(), candidates.end());
      for (int r = 0; r < rows; ++r) {
        const double z = w.Z(r);
        for (const auto& [unused, i] : candidates) {
          const StopGeometry& g = geo[i];
          const Vector2d local = g.local_from_gcs * (x - g.mast);
          const std::optional<Vector2d> px = ProjectLocal(rig, table, camera, local, z, min_el, max_el, max_local_el);
          if (!px || px->x() < 0 || px->y() < 0 || px->x() >= g.image.cols - 1 || px->y() >= g.image.rows - 1) continue;
          const int ix = static_cast<int>(std::lround(px->x())), iy = static_cast<int>(std::lround(px->y()));
          if (lower && !views.lower_mask.empty() && views.lower_mask.at<uchar>(iy, ix) != 0) continue;
          // The image's resolution on the wall here: how far one step up moves in the image.
          constexpr double kAny = std::numeric_limits<double>::infinity();
          const std::optional<Vector2d> px_up = ProjectLocal(rig, table, camera, local, z + options.step_cm, -kAny, kAny, kAny);
          w.gray.at<float>(r, c) = Bilinear(g.image, *px);
          if (colour) w.chroma.at<cv::Vec2f>(r, c) = BilinearChroma(g.colour, *px);
          w.stop.at<int>(r, c) = i;
          if (px_up) w.cm_per_px.at<float>(r, c) = static_cast<float>(options.step_cm / std::max(1e-3, (*px_up - *px).norm()));
          break;
        }
      }
    }
    out.push_back(std::move(w));
  }
  return out;
}

}  // namespace omnihouse::layout
