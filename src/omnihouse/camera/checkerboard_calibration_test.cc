// SPDX-License-Identifier: MIT
#include "omnihouse/camera/checkerboard_calibration.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <gtest/gtest.h>

#include "omnihouse/testing/shared_dir.h"
#include "omnihouse/vision/checkerboard_corners.h"
#include <opencv2/ccalib/omnidir.hpp>
#include <opencv2/core.hpp>

#include "omnihouse/io/corners_file.h"
#include "omnihouse/io/image_file.h"

namespace omnihouse::camera {
namespace {

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------
// Synthetic scene: a known camera, boards around the mirror, noisy pixels.

RadialCamera SyntheticCamera() {
  RadialCamera cam;
  cam.width_px = 1024;
  cam.height_px = 768;
  cam.center_px = {517.3, 381.6};
  cam.radial.rho_center_rad = -0.35;
  cam.radial.rho_scale_rad = 0.75;
  cam.radial.coeffs = {230.0, 150.0, -12.0, 6.0, -2.0, 1.0};
  cam.stretch << 1.004, 0.002, 0.002, 1.0;
  cam.min_elevation_rad = -1.1;
  cam.max_elevation_rad = 0.4;
  return cam;
}

Ray RayOf(const Eigen::Vector3d& p) { return {std::atan2(p.y(), p.x()), std::atan2(p.z(), std::hypot(p.x(), p.y()))}; }

// A 6 x 7 board of 30 mm squares (the VMR board) facing the mirror from a random direction.
CheckerboardView SyntheticView(const RadialCamera& cam, std::mt19937& rng, double noise_px, BoardPose* truth) {
  std::uniform_real_distribution<double> azimuth(-kPi, kPi), elevation(-0.9, 0.2), distance(250.0, 500.0),
      tilt(-0.4, 0.4), spin(-kPi, kPi);
  std::normal_distribution<double> noise(0.0, noise_px);
  for (;;) {
    const double az = azimuth(rng), el = elevation(rng), d = distance(rng);
    const Eigen::Vector3d center_dir = BearingFromRay({az, el});
    // Board z axis towards the mirror, then a random tilt and in-plane spin.
    const Eigen::Vector3d z = -center_dir;
    const Eigen::Vector3d x0 = z.cross(Eigen::Vector3d::UnitZ()).normalized();
    Eigen::Matrix3d r;
    r << x0, z.cross(x0), z;
    r = r * Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitX()).toRotationMatrix() *
        Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitY()).toRotationMatrix() *
        Eigen::AngleAxisd(spin(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    BoardPose pose = BoardPose::Identity();
    pose.linear() = r;
    pose.translation() = d * center_dir - r * Eigen::Vector3d(75.0, 90.0, 0.0);
    CheckerboardView view;
    bool inside = true;
    for (int j = 0; j < 7 && inside; ++j) {
      for (int i = 0; i < 6 && inside; ++i) {
        const Eigen::Vector3d x(30.0 * i, 30.0 * j, 0.0);
        const Ray ray = RayOf(pose * x);
        inside = ray.elevation_rad > cam.min_elevation_rad && ray.elevation_rad < cam.max_elevation_rad;
        const Eigen::Vector2d px = cam.Project(ray) + Eigen::Vector2d(noise(rng), noise(rng));
        inside = inside && px.x() > 0 && px.y() > 0 && px.x() < cam.width_px - 1 && px.y() < cam.height_px - 1;
        view.board_points_mm.push_back(x);
        view.image_points_px.push_back(px);
      }
    }
    if (!inside) continue;
    *truth = pose;
    return view;
  }
}

TEST(CheckerboardCalibration, OptionsCheckNamesTheViolation) {
  CheckerboardCalibrationOptions o;
  EXPECT_EQ(o.Check(), "");
  o.center_search_steps = 4;
  EXPECT_NE(o.Check().find("center_search_steps"), std::string::npos);
  o = {};
  o.linear_polynomial_degree = 9;
  EXPECT_NE(o.Check().find("linear_polynomial_degree"), std::string::npos);
}

TEST(CheckerboardCalibration, RejectsBadViews) {
  std::vector<CheckerboardView> views(3);
  const auto a = CalibrateFromCheckerboards(views, 1024, 768);
  EXPECT_FALSE(a.summary.success);
  EXPECT_NE(a.summary.message.find("needs at least"), std::string::npos) << a.summary.message;
  views.resize(1);
  const auto b = CalibrateFromCheckerboards(views, 1024, 768);
  EXPECT_NE(b.summary.message.find("at least 3 views"), std::string::npos) << b.summary.message;
}

TEST(CheckerboardCalibration, BoardPoseFromBearingsIsExactWithoutNoise) {
  std::mt19937 rng(7);
  const RadialCamera cam = SyntheticCamera();
  for (int trial = 0; trial < 100; ++trial) {
    BoardPose truth;
    const CheckerboardView view = SyntheticView(cam, rng, 0.0, &truth);
    std::vector<Eigen::Vector3d> bearings;
    for (const auto& x : view.board_points_mm) bearings.push_back((truth * x).normalized());
    const auto pose = BoardPoseFromBearings(view.board_points_mm, bearings);
    ASSERT_TRUE(pose.has_value());
    EXPECT_LT((pose->linear() - truth.linear()).norm(), 1e-9);
    EXPECT_LT((pose->translation() - truth.translation()).norm(), 1e-6);
  }
}

// Synthetic ground truth: 8 views with sigma = 0.3 px noise recover the centre and f_r.
TEST(CheckerboardCalibration, RecoversSyntheticCamera) {
  const RadialCamera truth = SyntheticCamera();
  double worst_center = 0.0, worst_radius = 0.0, worst_heldout = 0.0;
  for (int seed = 1; seed <= 5; ++seed) {
    std::mt19937 rng(seed);
    std::vector<CheckerboardView> train, test;
    BoardPose unused;
    for (int k = 0; k < 8; ++k) train.push_back(SyntheticView(truth, rng, 0.3, &unused));
    for (int k = 0; k < 2; ++k) test.push_back(SyntheticView(truth, rng, 0.3, &unused));
    // The radial model: the truth has no decentering (with it free the centre is less well
    // determined, see RecoversSyntheticDecentering).
    CheckerboardCalibrationOptions options;
    options.fit_tangential = false;
    const auto calib = CalibrateFromCheckerboards(train, truth.width_px, truth.height_px, options);
    ASSERT_TRUE(calib.summary.success) << calib.summary.BriefReport();
    EXPECT_LT(calib.summary.rms_px, 0.45) << calib.summary.BriefReport();  // 0.3 px per axis: 0.42 px 2-D
    const double center_error = (calib.camera.center_px - truth.center_px).norm();
    // f_r over the elevations the boards covered (the camera's range less its margin).
    double radius_error = 0.0;
    const double margin = CheckerboardCalibrationOptions{}.elevation_margin_rad;
    for (double el = calib.camera.min_elevation_rad + margin; el <= calib.camera.max_elevation_rad - margin;
         el += 0.005) {
      radius_error = std::max(radius_error, std::abs(calib.camera.radial.Evaluate(el) - truth.radial.Evaluate(el)));
    }
    const auto held = EstimateBoardPoses(calib.camera, test);
    ASSERT_TRUE(held.summary.success) << held.summary.BriefReport();
    std::printf("synthetic seed %d: train %s; centre error %.3f px; max |f_r - f_r true| %.3f px; "
                "held-out rms %.3f px\n",
                seed, calib.summary.BriefReport().c_str(), center_error, radius_error, held.summary.rms_px);
    worst_center = std::max(worst_center, center_error);
    worst_radius = std::max(worst_radius, radius_error);
    worst_heldout = std::max(worst_heldout, held.summary.rms_px);
  }
  // Measured over seeds 1-5: centre <= 0.52 px, |f_r error| <= 2.5 px (at the ends of the
  // covered range; <= 1.2 px for 4 of 5 seeds), held-out RMS <= 0.46 px (the noise alone is 0.42).
  EXPECT_LT(worst_center, 1.0);
  EXPECT_LT(worst_radius, 3.0);
  EXPECT_LT(worst_heldout, 0.5);
}

TEST(RadialCamera, ZeroDecenteringIsTheRadialModel) {
  const RadialCamera cam = SyntheticCamera();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> azimuth(-kPi, kPi), elevation(cam.min_elevation_rad, cam.max_elevation_rad);
  for (int trial = 0; trial < 1000; ++trial) {
    const Ray ray{azimuth(rng), elevation(rng)};
    const Eigen::Vector2d radial =
        cam.radial.Evaluate(ray.elevation_rad) * Eigen::Vector2d(std::cos(ray.azimuth_rad), std::sin(ray.azimuth_rad));
    EXPECT_EQ(cam.Project(ray), cam.center_px + cam.stretch * radial);
  }
}

// The synthetic camera with decentering: up to 5.4 px at the top of its elevation range.
RadialCamera DecentredCamera() {
  RadialCamera cam = SyntheticCamera();
  cam.tangential = {0.004, -0.003};
  cam.tangential_scale_px = 384.0;
  return cam;
}

TEST(RadialCamera, DecenteringRoundTripsThroughProjectAndUnproject) {
  const RadialCamera cam = DecentredCamera();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> azimuth(-kPi, kPi), elevation(cam.min_elevation_rad, cam.max_elevation_rad);
  double worst_shift = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    // Include the edges of the elevation range.
    const double el = trial == 0 ? cam.min_elevation_rad : trial == 1 ? cam.max_elevation_rad : elevation(rng);
    const Ray ray{azimuth(rng), el};
    const Eigen::Vector2d px = cam.Project(ray);
    RadialCamera radial_only = cam;
    radial_only.tangential.setZero();
    worst_shift = std::max(worst_shift, (px - radial_only.Project(ray)).norm());
    const auto back = UnprojectPixel(cam, px, cam.min_elevation_rad - 1e-9, cam.max_elevation_rad + 1e-9);
    ASSERT_TRUE(back.has_value()) << "trial " << trial;
    EXPECT_NEAR(std::remainder(back->azimuth_rad - ray.azimuth_rad, 2.0 * kPi), 0.0, 1e-10) << "trial " << trial;
    EXPECT_NEAR(back->elevation_rad, ray.elevation_rad, 1e-10) << "trial " << trial;
    EXPECT_LT((cam.Project(*back) - px).norm(), 1e-8) << "trial " << trial;
  }
  EXPECT_GT(worst_shift, 5.0);  // the terms matter at this size (5.4 px at most)
  // Far outside the model's range the decentering need not be invertible: no crash, an answer or nullopt.
  RadialCamera wild = cam;
  wild.tangential = {2.0, 2.0};
  const auto far = wild.RadialOffset(cam.center_px + Eigen::Vector2d(5000.0, -3000.0));
  if (far) {
    double q[2];
    DecenterPoint(wild.tangential.data(), far->x() / wild.tangential_scale_px, far->y() / wild.tangential_scale_px, q);
    const Eigen::Vector2d w = wild.stretch.inverse() * Eigen::Vector2d(5000.0, -3000.0);
    EXPECT_LT((wild.tangential_scale_px * Eigen::Vector2d(q[0], q[1]) - w).norm(), 1e-6);
  }
}

// Synthetic ground truth with decentering (DecentredCamera, up to 5.4 px), 8 training and 2
// held-out boards per seed. Without noise (seeds 1-3) the fit, which starts from p1 = p2 = 0,
// recovers the camera exactly. With sigma = 0.3 px it recovers p1, p2 to ~35 % (they trade off against the centre:
// measured over seeds 1-5, |dp| <= 0.0018 and centre error <= 2.3 px) and beats the radial fit on
// held-out boards (mean 0.416 vs 0.510 px).
TEST(CheckerboardCalibration, RecoversSyntheticDecentering) {
  const RadialCamera truth = DecentredCamera();
  CheckerboardCalibrationOptions with, without;
  with.fit_tangential = true;
  without.fit_tangential = false;
  for (const double noise_px : {0.0, 0.3}) {
    double worst_p = 0.0, worst_center = 0.0, worst_heldout = 0.0, sum_heldout = 0.0, sum_radial_heldout = 0.0;
    const int seeds = noise_px == 0.0 ? 3 : 5;  // the noise-free fits run long: keep them few
    for (int seed = 1; seed <= seeds; ++seed) {
      std::mt19937 rng(seed);
      std::vector<CheckerboardView> train, test;
      BoardPose unused;
      for (int k = 0; k < 8; ++k) train.push_back(SyntheticView(truth, rng, noise_px, &unused));
      for (int k = 0; k < 2; ++k) test.push_back(SyntheticView(truth, rng, noise_px, &unused));
      const auto calib = CalibrateFromCheckerboards(train, truth.width_px, truth.height_px, with);
      ASSERT_TRUE(calib.summary.success) << calib.summary.BriefReport();
      ASSERT_EQ(calib.camera.tangential_scale_px, truth.tangential_scale_px);  // half of min(1024, 768)
      const auto held = EstimateBoardPoses(calib.camera, test);
      ASSERT_TRUE(held.summary.success) << held.summary.BriefReport();
      const auto radial = CalibrateFromCheckerboards(train, truth.width_px, truth.height_px, without);
      ASSERT_TRUE(radial.summary.success) << radial.summary.BriefReport();
      const auto radial_held = EstimateBoardPoses(radial.camera, test);
      ASSERT_TRUE(radial_held.summary.success) << radial_held.summary.BriefReport();
      const double p_error = (calib.camera.tangential - truth.tangential).norm();
      const double center_error = (calib.camera.center_px - truth.center_px).norm();
      std::printf("decentred, noise %.1f px, seed %d: p (%.5f, %.5f), |dp| %.5f; centre error %.3f px; "
                  "held-out rms %.3f px, radial fit %.3f px\n",
                  noise_px, seed, calib.camera.tangential.x(), calib.camera.tangential.y(), p_error, center_error,
                  held.summary.rms_px, radial_held.summary.rms_px);
      worst_p = std::max(worst_p, p_error);
      worst_center = std::max(worst_center, center_error);
      worst_heldout = std::max(worst_heldout, held.summary.rms_px);
      sum_heldout += held.summary.rms_px;
      sum_radial_heldout += radial_held.summary.rms_px;
    }
    if (noise_px == 0.0) {
      EXPECT_LT(worst_p, 1e-7);
      EXPECT_LT(worst_center, 1e-4);
      EXPECT_LT(worst_heldout, 1e-4);
      EXPECT_GT(sum_radial_heldout / seeds, 0.1);  // the radial model cannot express it
    } else {
      EXPECT_LT(worst_p, 0.0025);
      EXPECT_LT(worst_center, 3.0);
      EXPECT_LT(worst_heldout, 0.5);
      EXPECT_LT(sum_heldout, sum_radial_heldout);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Real data: ours vs cv::omnidir (Mei's unified model) on the same corners and split.

using omnihouse::testing::SharedDir;

// Mei's unified projection as cv::omnidir implements it (Mei & Rives, ICRA 2007): unit sphere,
// shift by xi, pinhole, radial-tangential distortion (k1, k2, p1, p2), K with skew.
struct MeiIntrinsics {
  double fx, fy, skew, cx, cy, xi, k1, k2, p1, p2;
};

template <typename T>
void MeiProject(const MeiIntrinsics& m, const T* p, T* uv) {
  const T norm = ceres::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  const T zs = p[2] / norm + T(m.xi);
  const T x = p[0] / norm / zs, y = p[1] / norm / zs;
  const T r2 = x * x + y * y;
  const T radial = T(1.0) + T(m.k1) * r2 + T(m.k2) * r2 * r2;
  const T xd = x * radial + T(2.0 * m.p1) * x * y + T(m.p2) * (r2 + T(2.0) * x * x);
  const T yd = y * radial + T(m.p1) * (r2 + T(2.0) * y * y) + T(2.0 * m.p2) * x * y;
  uv[0] = T(m.fx) * xd + T(m.skew) * yd + T(m.cx);
  uv[1] = T(m.fy) * yd + T(m.cy);
}

// Pixel -> point on the unit sphere: invert K, undistort by fixed-point iteration, lift (Mei (6)).
Eigen::Vector3d MeiLift(const MeiIntrinsics& m, const Eigen::Vector2d& px) {
  const double yd = (px.y() - m.cy) / m.fy;
  const double xd = (px.x() - m.cx - m.skew * yd) / m.fx;
  double x = xd, y = yd;
  for (int it = 0; it < 50; ++it) {
    const double r2 = x * x + y * y;
    const double radial = 1.0 + m.k1 * r2 + m.k2 * r2 * r2;
    const double dx = 2.0 * m.p1 * x * y + m.p2 * (r2 + 2.0 * x * x);
    const double dy = m.p1 * (r2 + 2.0 * y * y) + 2.0 * m.p2 * x * y;
    x = (xd - dx) / radial;
    y = (yd - dy) / radial;
  }
  const double r2 = x * x + y * y;
  const double lambda = (m.xi + std::sqrt(1.0 + (1.0 - m.xi * m.xi) * r2)) / (1.0 + r2);
  return Eigen::Vector3d(lambda * x, lambda * y, lambda - m.xi).normalized();
}

struct MeiPoseCost {
  template <typename T>
  bool operator()(const T* rotation, const T* translation, T* residual) const {
    const T x[3] = {T(board.x()), T(board.y()), T(board.z())};
    T p[3];
    ceres::AngleAxisRotatePoint(rotation, x, p);
    for (int i = 0; i < 3; ++i) p[i] += translation[i];
    T uv[2];
    MeiProject(mei, p, uv);
    residual[0] = uv[0] - T(pixel.x());
    residual[1] = uv[1] - T(pixel.y());
    return true;
  }
  MeiIntrinsics mei;
  Eigen::Vector3d board;
  Eigen::Vector2d pixel;
};

struct HeldOut {
  double rms_px = 0.0, max_px = 0.0;
  std::vector<double> per_view_rms, per_view_max;
};

// The same held-out procedure as EstimateBoardPoses, with Mei's model: linear pose from the lifted
// bearings, then Ceres on the reprojection error with the intrinsics fixed.
HeldOut MeiHeldOut(const MeiIntrinsics& mei, const std::vector<CheckerboardView>& views) {
  HeldOut out;
  double sum_sq = 0.0;
  int n = 0;
  for (const auto& v : views) {
    std::vector<Eigen::Vector3d> bearings;
    for (const auto& px : v.image_points_px) bearings.push_back(MeiLift(mei, px));
    const auto pose = BoardPoseFromBearings(v.board_points_mm, bearings);
    EXPECT_TRUE(pose.has_value());
    if (!pose) return out;
    double rotation[3], translation[3];
    const Eigen::Matrix3d r = pose->linear();
    ceres::RotationMatrixToAngleAxis(r.data(), rotation);
    for (int i = 0; i < 3; ++i) translation[i] = pose->translation()(i);
    ceres::Problem problem;
    for (size_t i = 0; i < v.board_points_mm.size(); ++i) {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<MeiPoseCost, 2, 3, 3>(
                                   new MeiPoseCost{mei, v.board_points_mm[i], v.image_points_px[i]}),
                               nullptr, rotation, translation);
    }
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.max_num_iterations = 200;
    options.function_tolerance = 1e-12;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    double view_sq = 0.0, view_max = 0.0;
    for (size_t i = 0; i < v.board_points_mm.size(); ++i) {
      double res[2];
      MeiPoseCost{mei, v.board_points_mm[i], v.image_points_px[i]}(rotation, translation, res);
      const double d = std::hypot(res[0], res[1]);
      view_sq += d * d;
      view_max = std::max(view_max, d);
    }
    out.per_view_rms.push_back(std::sqrt(view_sq / v.board_points_mm.size()));
    out.per_view_max.push_back(view_max);
    out.max_px = std::max(out.max_px, view_max);
    sum_sq += view_sq;
    n += static_cast<int>(v.board_points_mm.size());
  }
  out.rms_px = std::sqrt(sum_sq / n);
  return out;
}

struct OmnidirResult {
  MeiIntrinsics mei{};
  int images_used = 0;
  std::string used;  // the training views cv::omnidir kept, e.g. "0 1 2 4"
  double train_rms_px = 0.0, train_max_px = 0.0;
};

// cv::omnidir::calibrate (Mei model) on the training views with the given CALIB_* flags.
OmnidirResult RunOmnidir(const std::vector<CheckerboardView>& train, int width, int height, int flags) {
  std::vector<cv::Mat> object_points, image_points;
  for (const auto& v : train) {
    cv::Mat obj(1, static_cast<int>(v.board_points_mm.size()), CV_64FC3);
    cv::Mat img(1, static_cast<int>(v.image_points_px.size()), CV_64FC2);
    for (size_t i = 0; i < v.board_points_mm.size(); ++i) {
      obj.at<cv::Vec3d>(0, i) = {v.board_points_mm[i].x(), v.board_points_mm[i].y(), v.board_points_mm[i].z()};
      img.at<cv::Vec2d>(0, i) = {v.image_points_px[i].x(), v.image_points_px[i].y()};
    }
    object_points.push_back(obj);
    image_points.push_back(img);
  }
  cv::Mat k, d, xi, idx;
  std::vector<cv::Mat> rvecs, tvecs;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 500, 1e-12);
  cv::omnidir::calibrate(object_points, image_points, cv::Size(width, height), k, xi, d, rvecs, tvecs,
                         flags, criteria, idx);
  OmnidirResult out;
  out.mei = {k.at<double>(0, 0), k.at<double>(1, 1), k.at<double>(0, 1), k.at<double>(0, 2), k.at<double>(1, 2),
             xi.at<double>(0),   d.at<double>(0),    d.at<double>(1),    d.at<double>(2),    d.at<double>(3)};
  out.images_used = static_cast<int>(idx.total());
  for (int j = 0; j < out.images_used; ++j) out.used += std::to_string(idx.at<int>(j)) + " ";
  // Training error with cv::omnidir::projectPoints, which also checks MeiProject against OpenCV.
  double sum_sq = 0.0;
  int n = 0;
  for (int j = 0; j < out.images_used; ++j) {
    const int view = idx.at<int>(j);
    cv::Mat projected;
    cv::omnidir::projectPoints(object_points[view], projected, rvecs[j], tvecs[j], k, xi.at<double>(0), d);
    double rotation[3] = {rvecs[j].at<double>(0), rvecs[j].at<double>(1), rvecs[j].at<double>(2)};
    double translation[3] = {tvecs[j].at<double>(0), tvecs[j].at<double>(1), tvecs[j].at<double>(2)};
    for (size_t i = 0; i < train[view].image_points_px.size(); ++i) {
      const cv::Vec2d p = projected.at<cv::Vec2d>(0, i);
      const double dist = std::hypot(p[0] - train[view].image_points_px[i].x(), p[1] - train[view].image_points_px[i].y());
      sum_sq += dist * dist;
      out.train_max_px = std::max(out.train_max_px, dist);
      ++n;
      double res[2];
      MeiPoseCost{out.mei, train[view].board_points_mm[i], train[view].image_points_px[i]}(rotation, translation, res);
      EXPECT_NEAR(res[0] + train[view].image_points_px[i].x(), p[0], 1e-6);
      EXPECT_NEAR(res[1] + train[view].image_points_px[i].y(), p[1], 1e-6);
    }
  }
  out.train_rms_px = std::sqrt(sum_sq / std::max(n, 1));
  return out;
}

void PrintOmnidir(const std::string& label, const OmnidirResult& omni, size_t train_views, const HeldOut& held,
                  const std::vector<CheckerboardView>& test) {
  std::printf("%s: %d of %zu images used (%s), fx %.3f fy %.3f c (%.3f, %.3f) xi %.5f k1 %.5f k2 %.5f p1 %.6f p2 %.6f; "
              "train rms %.3f max %.3f px\n",
              label.c_str(), omni.images_used, train_views, omni.used.c_str(), omni.mei.fx, omni.mei.fy, omni.mei.cx, omni.mei.cy,
              omni.mei.xi, omni.mei.k1, omni.mei.k2, omni.mei.p1, omni.mei.p2, omni.train_rms_px, omni.train_max_px);
  for (size_t k = 0; k < test.size(); ++k) {
    std::printf("%s held-out %-16s rms %.3f max %.3f px\n", label.c_str(), test[k].name.c_str(), held.per_view_rms[k],
                held.per_view_max[k]);
  }
  std::printf("%s held-out: rms %.3f max %.3f px\n", label.c_str(), held.rms_px, held.max_px);
}

struct OursResult {
  CheckerboardCalibration calib;
  BoardPoseEstimate held;
};

// Ours on the training views with the given options, then the held-out check; prints everything.
OursResult RunOurs(const std::string& label, const std::vector<CheckerboardView>& train,
                   const std::vector<CheckerboardView>& test, int width, int height,
                   const CheckerboardCalibrationOptions& options) {
  OursResult out;
  out.calib = CalibrateFromCheckerboards(train, width, height, options);
  EXPECT_TRUE(out.calib.summary.success) << out.calib.summary.BriefReport();
  if (!out.calib.summary.success) return out;
  out.held = EstimateBoardPoses(out.calib.camera, test);
  EXPECT_TRUE(out.held.summary.success) << out.held.summary.BriefReport();
  const char* l = label.c_str();
  const RadialCamera& c = out.calib.camera;
  std::printf("%s train: linear init rms %.3f px; %s\n", l, out.calib.summary.linear_init_rms_px,
              out.calib.summary.BriefReport().c_str());
  std::printf("%s: centre (%.3f, %.3f) px, stretch [%.5f %.5f; %.5f %.5f], elevation [%.4f, %.4f] rad\n", l,
              c.center_px.x(), c.center_px.y(), c.stretch(0, 0), c.stretch(0, 1), c.stretch(1, 0), c.stretch(1, 1),
              c.min_elevation_rad, c.max_elevation_rad);
  std::printf("%s: decentering p1 %.6f p2 %.6f over %.1f px\n", l, c.tangential.x(), c.tangential.y(),
              c.tangential_scale_px);
  std::printf("%s: f_r over s = (rho - %.5f) / %.5f: c = [%.4f %.4f %.4f %.4f %.4f %.4f]\n", l,
              c.radial.rho_center_rad, c.radial.rho_scale_rad, c.radial.coeffs[0], c.radial.coeffs[1],
              c.radial.coeffs[2], c.radial.coeffs[3], c.radial.coeffs[4], c.radial.coeffs[5]);
  const auto a = c.radial.ThesisCoefficients();
  std::printf("%s: (3.14) a_0..a_5 = %.6g %.6g %.6g %.6g %.6g %.6g\n", l, a[0], a[1], a[2], a[3], a[4], a[5]);
  for (const auto& v : out.calib.summary.per_view) {
    std::printf("%s train %-18s rms %.3f max %.3f px\n", l, v.name.c_str(), v.rms_px, v.max_px);
  }
  if (!out.held.summary.success) return out;
  for (const auto& v : out.held.summary.per_view) {
    std::printf("%s held-out %-15s rms %.3f max %.3f px\n", l, v.name.c_str(), v.rms_px, v.max_px);
  }
  std::printf("%s held-out: %s\n", l, out.held.summary.BriefReport().c_str());
  return out;
}

// Calibrate on the first 8 views of the file, hold out the last 2; ours vs cv::omnidir, like for
// like: our model with the decentering terms against cv's with p1, p2 free, and our radial model
// against cv's with p1 = p2 = 0. The same options on both sets.
void RunRealSet(const std::string& name, const std::filesystem::path& corners, int width, int height) {
  if (!std::filesystem::exists(corners)) GTEST_SKIP() << "skipped: real calibration data not present";
  const Result<std::vector<CheckerboardView>> file = io::ReadCornersFile(corners);
  ASSERT_TRUE(file.ok()) << file.error();
  const std::vector<CheckerboardView>& views = *file;
  ASSERT_EQ(views.size(), 10u);
  const std::vector<CheckerboardView> train(views.begin(), views.begin() + 8);
  const std::vector<CheckerboardView> test(views.end() - 2, views.end());

  CheckerboardCalibrationOptions decentred_options;
  decentred_options.fit_tangential = true;
  const OursResult ours = RunOurs("[" + name + "] ours", train, test, width, height, decentred_options);
  CheckerboardCalibrationOptions radial_options;
  radial_options.fit_tangential = false;
  const OursResult ours_radial = RunOurs("[" + name + "] ours p1=p2=0", train, test, width, height, radial_options);
  ASSERT_TRUE(ours.held.summary.success && ours_radial.held.summary.success);

  // cv::omnidir as its sample runs it (skew fixed, all else free), and without tangential terms.
  const OmnidirResult omni = RunOmnidir(train, width, height, cv::omnidir::CALIB_FIX_SKEW);
  const HeldOut omni_held = MeiHeldOut(omni.mei, test);
  PrintOmnidir("[" + name + "] omnidir", omni, train.size(), omni_held, test);
  const OmnidirResult radial = RunOmnidir(
      train, width, height, cv::omnidir::CALIB_FIX_SKEW | cv::omnidir::CALIB_FIX_P1 | cv::omnidir::CALIB_FIX_P2);
  const HeldOut radial_held = MeiHeldOut(radial.mei, test);
  PrintOmnidir("[" + name + "] omnidir p1=p2=0", radial, train.size(), radial_held, test);

  EXPECT_LE(ours.held.summary.rms_px, 0.5);
  EXPECT_LE(ours.held.summary.rms_px, omni_held.rms_px);
  EXPECT_LE(ours_radial.held.summary.rms_px, 0.5);
  EXPECT_LE(ours_radial.held.summary.rms_px, radial_held.rms_px);
}

// Five folds of 8 fitted / 2 held out (fold k holds out images 2k and 2k + 1), the corners as the
// file has them and refined from the images (issue 13 §3): every fold's held-out RMS, radial and
// with decentering. Returns per fold the held-out RMS as stored and refined (radial model) and
// refined with decentering. Rejected corners leave the held-out views too: a fold's refined figure
// is over the corners the images show as saddles.
struct Fold {
  double stored_px = 0.0, refined_px = 0.0, refined_decentred_px = 0.0;
};
std::vector<Fold> RunFolds(const std::string& name, const std::filesystem::path& corners, int width, int height) {
  std::vector<Fold> folds;
  const Result<std::vector<CheckerboardView>> file = io::ReadCornersFile(corners);
  EXPECT_TRUE(file.ok()) << file.error();
  if (!file.ok()) return folds;
  std::vector<CheckerboardView> stored = *file, refined;
  EXPECT_EQ(stored.size(), 10u);
  for (CheckerboardView& v : stored) {
    for (Eigen::Vector2d& p : v.image_points_px) p -= Eigen::Vector2d(1, 1);  // both files are 1-based
    const Result<cv::Mat> image = io::ReadGreyImage(corners.parent_path() / v.name);
    EXPECT_TRUE(image.ok()) << image.error();
    if (!image.ok()) return folds;
    const vision::CornerRefinement r = vision::RefineCorners(*image, v);
    std::printf("[%s] %s: %zu of %zu corners kept\n", name.c_str(), v.name.c_str(), r.view.image_points_px.size(),
                v.image_points_px.size());
    refined.push_back(r.view);
  }
  auto held_out = [&](const std::vector<CheckerboardView>& views, int k, bool decentred) {
    std::vector<CheckerboardView> train, test;
    for (int i = 0; i < static_cast<int>(views.size()); ++i) (i / 2 == k ? test : train).push_back(views[i]);
    CheckerboardCalibrationOptions options;
    options.fit_tangential = decentred;
    const CheckerboardCalibration c = CalibrateFromCheckerboards(train, width, height, options);
    EXPECT_TRUE(c.summary.success) << c.summary.BriefReport();
    const BoardPoseEstimate h = EstimateBoardPoses(c.camera, test, options);
    EXPECT_TRUE(h.summary.success) << h.summary.BriefReport();
    return h.summary.rms_px;
  };
  for (int k = 0; k < 5; ++k) {
    Fold f{held_out(stored, k, false), held_out(refined, k, false), held_out(refined, k, true)};
    std::printf("[%s] fold %d (holding out %s, %s): held-out RMS %.3f px as stored, %.3f refined, %.3f refined "
                "with decentering\n",
                name.c_str(), k, stored[2 * k].name.c_str(), stored[2 * k + 1].name.c_str(), f.stored_px, f.refined_px,
                f.refined_decentred_px);
    folds.push_back(f);
  }
  return folds;
}

TEST(CheckerboardCalibrationRealData, RefinedCornersHoldEveryFoldUnderHalfAPixel) {
  const std::filesystem::path mei = SharedDir() / "data/mei_paracatadioptric/corners_img_para.json";
  const std::filesystem::path vmr = SharedDir() / "data/ocamcalib_omni_samples/vmr/corners_VMRImage.json";
  if (!std::filesystem::exists(mei) || !std::filesystem::exists(vmr)) GTEST_SKIP() << "skipped: real calibration data not present";
  const std::vector<Fold> m = RunFolds("Mei", mei, 1280, 1024);
  const std::vector<Fold> v = RunFolds("VMR", vmr, 1024, 768);
  ASSERT_EQ(m.size(), 5u);
  ASSERT_EQ(v.size(), 5u);
  // As stored, the folds holding out img_para_004 and _008 (corners 2-7 px off their saddles) fail.
  EXPECT_GT(m[1].stored_px, 1.0);
  EXPECT_GT(m[3].stored_px, 1.0);
  for (int k = 0; k < 5; ++k) {
    EXPECT_LE(m[k].refined_px, 0.5) << "Mei fold " << k;
    EXPECT_LE(m[k].refined_decentred_px, 0.5) << "Mei fold " << k;
    EXPECT_LE(v[k].refined_px, 0.5) << "VMR fold " << k;
    EXPECT_LE(v[k].refined_decentred_px, 0.5) << "VMR fold " << k;
  }
}

TEST(CheckerboardCalibrationRealData, VmrHyperbolic) {
  RunRealSet("VMR", SharedDir() / "data/ocamcalib_omni_samples/vmr/corners_VMRImage.json", 1024, 768);
}

TEST(CheckerboardCalibrationRealData, MeiParacatadioptric) {
  RunRealSet("Mei", SharedDir() / "data/mei_paracatadioptric/corners_img_para.json", 1280, 1024);
}

}  // namespace
}  // namespace omnihouse::camera
