// SPDX-License-Identifier: MIT
#include "omnihouse/sim/calibration_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>

#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>

#include "omnihouse/camera/mirror.h"
#include "omnihouse/geometry/frames.h"
#include "omnihouse/geometry/pose2.h"

namespace omnihouse::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

double WrapToPi(double a) {
  a = std::fmod(a, 2 * kPi);
  if (a > kPi) a -= 2 * kPi;
  if (a <= -kPi) a += 2 * kPi;
  return a;
}

// The marks of one ray (pole) behind one bounding box, so that a ray tests a handful of boxes
// rather than every sphere (the renderer scans its objects linearly).
class SphereCluster final : public Primitive {
 public:
  void Add(const Eigen::Vector3f& c, float r, float emission) {
    spheres_.emplace_back(c, r, 0.0f, emission);
    min_ = min_.cwiseMin(c - Eigen::Vector3f::Constant(r));
    max_ = max_.cwiseMax(c + Eigen::Vector3f::Constant(r));
  }
  bool empty() const { return spheres_.empty(); }
  bool Intersect(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float t_max, PrimitiveHit* hit) const override {
    float t0 = 0.0f, t1 = t_max;
    for (int k = 0; k < 3; ++k) {
      const float inv = 1.0f / d[k];
      float a = (min_[k] - o[k]) * inv, b = (max_[k] - o[k]) * inv;
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
      if (!(t0 <= t1)) return false;
    }
    bool any = false;
    float best = t_max;
    for (const Sphere& s : spheres_) {
      if (s.Intersect(o, d, best, hit)) {
        any = true;
        best = hit->t;
      }
    }
    return any;
  }

 private:
  std::vector<Sphere> spheres_;
  Eigen::Vector3f min_ = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f max_ = Eigen::Vector3f::Constant(-std::numeric_limits<float>::max());
};

Room DarkRoom(const CalibrationSceneOptions& options, const geometry::Pose2& pose_hint, double heading) {
  Room room;
  room.name = "calibration-scene";
  const double h = options.room_half_size_cm;
  room.corners = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
  room.ceiling_height_cm = options.layout.ceiling_height_cm;
  const Eigen::Vector3d a = Eigen::Vector3d::Constant(options.room_albedo);
  room.materials = {a, a, a, a, a, a};
  room.start = {pose_hint.translation.x(), pose_hint.translation.y(), heading};
  return room;
}

}  // namespace

CalibrationSceneOptions::CalibrationSceneOptions() {
  render.robot.visible = false;
  render.default_light_intensity = 0.0;
  render.samples_per_pixel = 9;
  // Shot at a locked exposure, as one calibrates a camera: metering a dark room with a few bright
  // marks would open the exposure until the marks saturate.
  render.auto_exposure = false;
}

std::vector<SceneMark> CalibrationSceneLayout(const Hardware& hardware, camera::CameraId id,
                                              const CalibrationSceneOptions& options) {
  const camera::HyperboloidalMirror mirror(hardware.camera(id).TrueMirror());
  const Eigen::Isometry3d local_from_ccs = hardware.LocalFromCcs(id);
  const CalibrationObjectOptions& lay = options.layout;
  const double fh = local_from_ccs.translation().z();
  const double frac = options.mark_radius_fraction, clear = options.floor_clearance_cm;
  // The farthest distance from O_m of a mark on this CCS ray: the pole, or where the sphere
  // (radius frac * distance) would touch the floor or the ceiling; and whether it stands on the
  // floor (on its stand of floor_clearance_cm) rather than on the pole.
  struct Reach {
    double t;
    bool on_floor;
  };
  auto reach = [&](const camera::Ray& ray_in_ccs) {
    const Eigen::Vector3d d = local_from_ccs.linear() * camera::BearingFromRay(ray_in_ccs);
    const double horizontal = d.head<2>().norm();
    Reach r{lay.pole_distance_cm / horizontal, false};
    if (d.z() < 0) {
      const double floor = (fh - clear) / (-d.z() + frac);
      if (floor < r.t) r = {floor, true};
    }
    if (d.z() > 0) r.t = std::min(r.t, (lay.ceiling_height_cm - fh - clear) / (d.z() + frac));
    return r;
  };
  std::mt19937_64 rng(options.layout.seed * 2 + (id == camera::CameraId::kLower ? 0 : 1));
  auto tape = [&] {
    Eigen::Vector3d e;
    for (int k = 0; k < 3; ++k) e[k] = options.tape_error_cm * (2.0 * (static_cast<double>(rng() >> 11) * 0x1.0p-53) - 1.0);
    return e;
  };
  const Eigen::Vector3d object_offset = tape();
  // The user's view of a measured position: the nominal camera (mount only) at its nominal height.
  camera::RigOptions nominal_options;
  const camera::Rig nominal(nominal_options);
  // A mark standing on the floor is as high as its stand and its own radius, which its maker
  // knows to a tenth of a millimetre: the tape gives only where it stands.
  auto mark = [&](const std::string& name, const camera::Ray& ray_in_ccs, double fraction, int ray,
                  const Eigen::Vector3d& error) {
    const Reach r = reach(ray_in_ccs);
    SceneMark m;
    m.id = name;
    m.ray = ray;
    m.on_floor = r.on_floor && fraction == 1.0;
    m.p_true_in_local_cm = local_from_ccs * (fraction * r.t * camera::BearingFromRay(ray_in_ccs));
    m.p_measured_in_local_cm = m.p_true_in_local_cm + error;
    if (m.on_floor) m.p_measured_in_local_cm.z() = m.p_true_in_local_cm.z();
    m.p_in_ccs_cm = nominal.CcsFromLocal(id, m.p_measured_in_local_cm);
    return m;
  };
  std::vector<SceneMark> marks;
  const double lo = mirror.min_elevation_rad() + options.elevation_margin_deg * kDeg;
  const double hi = mirror.max_elevation_rad() - options.elevation_margin_deg * kDeg;
  // The focal pair on a ray halfway between two poles, each mark measured on its own.
  const camera::Ray pair_ray{0.0, lo + 0.5 * (hi - lo)};
  marks.push_back(mark("L0", pair_ray, 0.4, lay.poles, tape()));
  // Behind it on the ray from the true O_m (the CCS origin) through its true centre.
  marks.push_back(mark("L1", pair_ray, 1.0, lay.poles, tape()));
  for (int p = 0; p < lay.poles; ++p) {
    const double theta = (p + 0.5) * 2 * kPi / lay.poles;
    for (int m = 0; m < lay.marks_per_pole; ++m) {
      const double t = (m + (p % 2 == 0 ? 0.0 : 0.5)) / (lay.marks_per_pole - 0.5);
      const camera::Ray ray{theta, lo + std::min(t, 1.0) * (hi - lo)};
      marks.push_back(mark("L" + std::to_string(marks.size()), ray, 1.0, p, object_offset));
    }
  }
  return marks;
}

// An 8-bit image as grey: colour (BGR, as the cameras deliver) converted, grey as it is; empty for
// any other type.
namespace {
cv::Mat GreyOf(const cv::Mat& image8) {
  if (image8.type() == CV_8UC1) return image8;
  cv::Mat grey;
  if (image8.type() == CV_8UC3) cv::cvtColor(image8, grey, cv::COLOR_BGR2GRAY);
  return grey;
}
}  // namespace

std::optional<MirrorDisc> DetectMirrorDisc(const cv::Mat& colour_or_grey) {
  const cv::Mat image8 = GreyOf(colour_or_grey);
  if (image8.empty()) return std::nullopt;
  cv::Mat mask = image8 > 0;
  cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7}));
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return std::nullopt;
  const auto& c = *std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  if (c.size() < 20) return std::nullopt;
  // Kasa fit: x^2 + y^2 + D x + E y + F = 0 in least squares, about the points' mean.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const cv::Point& p : c) mean += Eigen::Vector2d(p.x, p.y);
  mean /= static_cast<double>(c.size());
  Eigen::MatrixXd a(c.size(), 3);
  Eigen::VectorXd b(c.size());
  for (size_t k = 0; k < c.size(); ++k) {
    const double x = c[k].x - mean.x(), y = c[k].y - mean.y();
    a.row(k) << x, y, 1.0;
    b(k) = -(x * x + y * y);
  }
  const Eigen::Vector3d s = a.colPivHouseholderQr().solve(b);
  MirrorDisc disc;
  disc.center_px = mean + Eigen::Vector2d(-s(0) / 2, -s(1) / 2);
  const double r2 = s(0) * s(0) / 4 + s(1) * s(1) / 4 - s(2);
  if (!(r2 > 0)) return std::nullopt;
  disc.radius_px = std::sqrt(r2);
  double sum2 = 0;
  for (const cv::Point& p : c) {
    const double e = (Eigen::Vector2d(p.x, p.y) - disc.center_px).norm() - disc.radius_px;
    sum2 += e * e;
  }
  disc.fit_rms_px = std::sqrt(sum2 / c.size());
  return disc;
}

std::vector<DetectedBlob> DetectMarks(const cv::Mat& colour_or_grey, double gamma, double relative_threshold) {
  std::vector<DetectedBlob> blobs;
  const cv::Mat image8 = GreyOf(colour_or_grey);
  if (image8.empty()) return blobs;
  cv::Mat lut(1, 256, CV_32FC1);
  for (int v = 0; v < 256; ++v) lut.at<float>(v) = static_cast<float>(std::pow(v / 255.0, gamma));
  cv::Mat linear;
  linear.create(image8.size(), CV_32FC1);
  for (int y = 0; y < image8.rows; ++y) {
    const std::uint8_t* in = image8.ptr<std::uint8_t>(y);
    float* out = linear.ptr<float>(y);
    for (int x = 0; x < image8.cols; ++x) out[x] = lut.at<float>(in[x]);
  }
  double max_value = 0;
  cv::minMaxLoc(linear, nullptr, &max_value);
  if (!(max_value > 0)) return blobs;
  const cv::Mat binary = linear > relative_threshold * max_value;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S);
  constexpr int kGrow = 2;
  constexpr int kMaxArea = 2000;  // larger bright regions are not marks
  for (int k = 1; k < n; ++k) {
    const int area = stats.at<int>(k, cv::CC_STAT_AREA);
    if (area > kMaxArea) continue;
    const int x0 = std::max(0, stats.at<int>(k, cv::CC_STAT_LEFT) - kGrow - 1);
    const int y0 = std::max(0, stats.at<int>(k, cv::CC_STAT_TOP) - kGrow - 1);
    const int x1 = std::min(image8.cols - 1, stats.at<int>(k, cv::CC_STAT_LEFT) + stats.at<int>(k, cv::CC_STAT_WIDTH) + kGrow);
    const int y1 = std::min(image8.rows - 1, stats.at<int>(k, cv::CC_STAT_TOP) + stats.at<int>(k, cv::CC_STAT_HEIGHT) + kGrow);
    // Local background: the mean of the window's border, away from other marks.
    double bg = 0;
    int bg_count = 0;
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        if (y != y0 && y != y1 && x != x0 && x != x1) continue;
        if (labels.at<int>(y, x) != 0) continue;
        bg += linear.at<float>(y, x);
        ++bg_count;
      }
    }
    bg = bg_count > 0 ? bg / bg_count : 0.0;
    double w = 0, wx = 0, wy = 0;
    for (int y = y0 + 1; y < y1; ++y) {
      for (int x = x0 + 1; x < x1; ++x) {
        const int label = labels.at<int>(y, x);
        if (label != 0 && label != k) continue;
        const double v = std::max(0.0, linear.at<float>(y, x) - bg);
        w += v;
        wx += v * x;
        wy += v * y;
      }
    }
    if (!(w > 0)) continue;
    blobs.push_back({Eigen::Vector2d(wx / w, wy / w), area, w});
  }
  return blobs;
}

Identification IdentifyMarks(const std::vector<DetectedBlob>& blobs, const Eigen::Vector2d& center,
                             const std::vector<SceneMark>& marks) {
  Identification out;
  int rays = 0;
  for (const SceneMark& m : marks) rays = std::max(rays, m.ray + 1);
  std::vector<double> azimuth(rays, std::numeric_limits<double>::quiet_NaN());
  std::vector<std::vector<int>> on_ray(rays);
  for (size_t k = 0; k < marks.size(); ++k) {
    on_ray[marks[k].ray].push_back(static_cast<int>(k));
    azimuth[marks[k].ray] = std::atan2(marks[k].p_in_ccs_cm.y(), marks[k].p_in_ccs_cm.x());
  }
  double gap = 2 * kPi;
  for (int i = 0; i < rays; ++i)
    for (int j = i + 1; j < rays; ++j)
      if (!on_ray[i].empty() && !on_ray[j].empty()) gap = std::min(gap, std::abs(WrapToPi(azimuth[i] - azimuth[j])));
  const double tolerance = 0.5 * gap;
  std::vector<std::vector<int>> blobs_on(rays);
  for (size_t b = 0; b < blobs.size(); ++b) {
    const Eigen::Vector2d d = blobs[b].pixel - center;
    const double phi = std::atan2(d.y(), d.x());
    int best = -1;
    double best_diff = tolerance;
    for (int i = 0; i < rays; ++i) {
      if (on_ray[i].empty()) continue;
      const double diff = std::abs(WrapToPi(phi - azimuth[i]));
      if (diff < best_diff) {
        best_diff = diff;
        best = i;
      }
    }
    if (best < 0) {
      ++out.unassigned_blobs;
    } else {
      blobs_on[best].push_back(static_cast<int>(b));
    }
  }
  auto elevation = [&](int k) {
    const Eigen::Vector3d& p = marks[k].p_in_ccs_cm;
    return std::atan2(p.z(), p.head<2>().norm());
  };
  for (int i = 0; i < rays; ++i) {
    std::vector<int>& ms = on_ray[i];
    std::vector<int>& bs = blobs_on[i];
    if (ms.size() != bs.size()) {
      for (int k : ms) out.missing.push_back(marks[k].id);
      out.unassigned_blobs += static_cast<int>(bs.size());
      continue;
    }
    std::sort(ms.begin(), ms.end(), [&](int a, int b) { return elevation(a) < elevation(b); });
    std::sort(bs.begin(), bs.end(), [&](int a, int b) {
      return (blobs[a].pixel - center).squaredNorm() < (blobs[b].pixel - center).squaredNorm();
    });
    for (size_t k = 0; k < ms.size(); ++k)
      out.landmarks.push_back({marks[ms[k]].id, marks[ms[k]].p_in_ccs_cm, blobs[bs[k]].pixel});
  }
  return out;
}

namespace {

CalibrationSceneObservation Observe(const Renderer& renderer, const Hardware& hardware, camera::CameraId id,
                                    const CalibrationSceneOptions& options) {
  const std::vector<SceneMark> marks = CalibrationSceneLayout(hardware, id, options);
  // The mast at the room's centre, the vehicle facing +y.
  const double heading = kPi / 2;
  const Eigen::Vector2d forward(std::cos(heading), std::sin(heading));
  const Eigen::Vector2d v = -hardware.l_bias_cm * forward;
  const geometry::Pose2 pose = geometry::GcsFromVehicle(v.x(), v.y(), heading);
  const geometry::Pose2 room_from_local = geometry::GcsFromCcsLocalTransform(pose, hardware.l_bias_cm);
  const Room room = DarkRoom(options, geometry::Pose2{v, 0.0}, heading);
  const Eigen::Vector3d focal_point = hardware.LocalFromCcs(id).translation();

  const int rays = options.layout.poles + 1;
  std::vector<SphereCluster> clusters(rays);
  SphereCluster far_cluster;
  for (size_t k = 0; k < marks.size(); ++k) {
    const SceneMark& m = marks[k];
    const Eigen::Vector3d& p_local = m.p_true_in_local_cm;
    const Eigen::Vector2d p_room = room_from_local(p_local.head<2>());
    const Eigen::Vector3f c(static_cast<float>(p_room.x()), static_cast<float>(p_room.y()),
                            static_cast<float>(p_local.z()));
    const float r = static_cast<float>(options.mark_radius_fraction * (p_local - focal_point).norm());
    (k == 1 ? far_cluster : clusters[m.ray]).Add(c, r, static_cast<float>(options.mark_emission));
  }
  std::vector<const Primitive*> objects;
  for (const SphereCluster& c : clusters)
    if (!c.empty()) objects.push_back(&c);
  const std::vector<const Primitive*> far_objects{&far_cluster};

  CalibrationSceneObservation result;
  const std::uint64_t seed = options.layout.seed * 4 + (id == camera::CameraId::kLower ? 0 : 2);
  result.image = renderer.Render(room, pose, seed, objects).image(id).clone();
  result.far_mark_image = renderer.Render(room, pose, seed + 1, far_objects).image(id).clone();

  // ---- From here on: the images and the measured layout only. ----
  camera::CameraSightings& sightings = result.sightings;
  sightings.camera = id;
  sightings.mount = camera::RigOptions{}.lower_mount;
  if (id == camera::CameraId::kUpper) sightings.mount = camera::RigOptions{}.upper_mount;
  sightings.width_px = result.image.cols;
  sightings.height_px = result.image.rows;
  const auto disc = DetectMirrorDisc(result.image);
  if (!disc) {
    for (const SceneMark& m : marks) result.missing.push_back(m.id);
    return result;
  }
  result.disc = *disc;
  sightings.center_guess_px = disc->center_px;
  const double gamma = options.render.gamma;  // the camera's, a sensor property
  std::vector<SceneMark> main_marks(marks.begin(), marks.end());
  main_marks.erase(main_marks.begin() + 1);  // L1 is not in the first render
  const Identification main =
      IdentifyMarks(DetectMarks(result.image, gamma, options.detection_threshold), disc->center_px, main_marks);
  const Identification far =
      IdentifyMarks(DetectMarks(result.far_mark_image, gamma, options.detection_threshold), disc->center_px,
                    {marks[1]});
  result.missing = main.missing;
  result.missing.insert(result.missing.end(), far.missing.begin(), far.missing.end());
  result.unassigned_blobs = main.unassigned_blobs + far.unassigned_blobs;

  auto measured = [&](const camera::Landmark& l) {
    const auto it = std::find_if(marks.begin(), marks.end(), [&](const SceneMark& m) { return m.id == l.id; });
    return camera::MarkSighting{l.id, it->p_measured_in_local_cm, l.pixel};
  };
  const auto l0 = std::find_if(main.landmarks.begin(), main.landmarks.end(), [](const auto& l) { return l.id == "L0"; });
  if (l0 != main.landmarks.end() && !far.landmarks.empty()) {
    sightings.marks.push_back(measured(*l0));
    sightings.marks.push_back(measured(far.landmarks.front()));
    result.focal_pair_separation_px = (l0->pixel - far.landmarks.front().pixel).norm();
  }
  for (const camera::Landmark& l : main.landmarks)
    if (l.id != "L0") sightings.marks.push_back(measured(l));
  return result;
}

}  // namespace

CalibrationSceneObservation ObserveCalibrationScene(const Hardware& hardware, camera::CameraId id,
                                                    const CalibrationSceneOptions& options) {
  const Renderer renderer(hardware, options.render);
  return Observe(renderer, hardware, id, options);
}

std::array<CalibrationSceneObservation, 2> ObserveCalibrationScenes(const Hardware& hardware,
                                                                    const CalibrationSceneOptions& options) {
  const Renderer renderer(hardware, options.render);
  return {Observe(renderer, hardware, camera::CameraId::kLower, options),
          Observe(renderer, hardware, camera::CameraId::kUpper, options)};
}

Room DriftCalibrationRoom() {
  Room room;
  room.name = "drift-calibration-hall";
  room.description = "A long straight wall for the odometer's drift calibration run (§3.3).";
  room.corners = {{0, 0}, {800, 0}, {800, 300}, {0, 300}};
  // 250 cm from the hall's end: with the end wall's corner in view (100 cm, as it was) the left
  // wall's line took in points of the corner and the 30 cm run measured 0.41 cm instead of 0.24.
  room.start = {250.0, 300.0 - 75.0, 0.0};
  return room;
}

Result<SceneCalibration> CalibrateInScene(const Hardware& hardware, const CalibrationSceneOptions& options,
                                          const camera::TableCoverage& coverage) {
  using R = Result<SceneCalibration>;
  SceneCalibration out;
  out.seen = ObserveCalibrationScenes(hardware, options);
  for (int k = 0; k < 2; ++k) {
    const CalibrationSceneObservation& view = out.seen[k];
    const char* name = camera::CameraName(view.sightings.camera);
    if (!view.missing.empty())
      return R::Error(std::string(name) + " camera: " + std::to_string(view.missing.size()) +
                      " marks not found or not identified (first: " + view.missing.front() + ")");
    auto calibrated = camera::CalibrateCameraFromSightings(view.sightings, camera::LandmarkCalibrationOptions{}, coverage);
    if (!calibrated) return R::Error(std::string(name) + " camera: " + calibrated.error());
    out.cameras[k] = std::move(*calibrated);
  }
  out.rig.lower_focal_height_cm = out.cameras[0].focal_height_cm;
  out.rig.upper_focal_height_cm = out.cameras[1].focal_height_cm;
  out.rig.lower_yaw_rad = out.cameras[0].yaw_rad;
  out.rig.upper_yaw_rad = out.cameras[1].yaw_rad;
  return out;
}

}  // namespace omnihouse::sim
