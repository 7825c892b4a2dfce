// SPDX-License-Identifier: MIT
#include "omnihouse/camera/mirror.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace omnihouse::camera {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double AngleBetween(const Ray& a, const Ray& b) {
  auto dir = [](const Ray& r) {
    return Eigen::Vector3d(std::cos(r.elevation_rad) * std::cos(r.azimuth_rad),
                           std::cos(r.elevation_rad) * std::sin(r.azimuth_rad), std::sin(r.elevation_rad));
  };
  return std::atan2(dir(a).cross(dir(b)).norm(), dir(a).dot(dir(b)));  // exact for tiny angles
}

TEST(HyperboloidalMirror, DefaultsMatchTheDesign) {
  const MirrorOptions options;
  ASSERT_EQ(options.Check(), "");
  const HyperboloidalMirror mirror(options);
  // DESIGN.md: a mirror circle of about 230 px covering about -65 to +10 degrees.
  EXPECT_NEAR(mirror.rim_radius_px(), 230.0, 2.0);
  EXPECT_NEAR(mirror.max_elevation_rad() / kDeg, 10.0, 0.5);
  EXPECT_NEAR(mirror.min_elevation_rad() / kDeg, -65.0, 1e-12);
  EXPECT_GT(mirror.inner_radius_px(), 20.0);
  EXPECT_LT(mirror.inner_radius_px(), 80.0);
}

TEST(HyperboloidalMirror, ProjectUnprojectRoundTrip) {
  const HyperboloidalMirror mirror{MirrorOptions{}};
  std::mt19937 rng(20101);
  std::uniform_real_distribution<double> azimuth(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> elevation(mirror.min_elevation_rad(), mirror.max_elevation_rad());
  std::uniform_real_distribution<double> distance(5.0, 2000.0);
  double worst = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Ray ray{azimuth(rng), elevation(rng)};
    const double d = distance(rng);
    const Eigen::Vector3d p(d * std::cos(ray.elevation_rad) * std::cos(ray.azimuth_rad),
                            d * std::cos(ray.elevation_rad) * std::sin(ray.azimuth_rad), d * std::sin(ray.elevation_rad));
    const auto pixel = mirror.Project(p);
    ASSERT_TRUE(pixel) << "trial " << trial;
    const auto back = mirror.Unproject(*pixel);
    ASSERT_TRUE(back) << "trial " << trial;
    worst = std::max(worst, AngleBetween(ray, *back));
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(HyperboloidalMirror, OutsideTheFieldOfViewIsNullopt) {
  const HyperboloidalMirror mirror{MirrorOptions{}};
  EXPECT_FALSE(mirror.Project(Ray{0.3, mirror.max_elevation_rad() + 1e-6}));
  EXPECT_FALSE(mirror.Project(Ray{0.3, mirror.min_elevation_rad() - 1e-6}));
  EXPECT_FALSE(mirror.Project(Ray{0.3, 80 * kDeg}));  // above the asymptote: no mirror at all
  EXPECT_FALSE(mirror.Project(Eigen::Vector3d(0, 0, 0)));
  EXPECT_FALSE(mirror.Project(Eigen::Vector3d(0, 0, -100)));  // straight down: the camera itself
  const Eigen::Vector2d c = mirror.options().center_px;
  EXPECT_FALSE(mirror.Unproject(c));                                            // blind centre
  EXPECT_FALSE(mirror.Unproject(c + Eigen::Vector2d(mirror.rim_radius_px() + 0.01, 0)));  // beyond the rim
  EXPECT_FALSE(mirror.Unproject(Eigen::Vector2d(0, 0)));                       // image corner
  EXPECT_FALSE(mirror.Unproject(Eigen::Vector2d(std::nan(""), 1.0)));
}

TEST(HyperboloidalMirror, NonFiniteInputIsNullopt) {
  const HyperboloidalMirror mirror{MirrorOptions{}};
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double rho = 0.5 * (mirror.min_elevation_rad() + mirror.max_elevation_rad());
  for (double bad : {kNan, kInf, -kInf}) {
    EXPECT_FALSE(mirror.Project(Ray{bad, rho})) << bad;  // was a NaN pixel inside the optional
    EXPECT_FALSE(mirror.Project(Ray{0.3, bad})) << bad;
    EXPECT_FALSE(mirror.Project(Ray{bad, bad})) << bad;
    EXPECT_FALSE(mirror.Project(Eigen::Vector3d(bad, 1.0, 0.0))) << bad;
    EXPECT_FALSE(mirror.Project(Eigen::Vector3d(100.0, 0.0, bad))) << bad;
    EXPECT_FALSE(mirror.Unproject(Eigen::Vector2d(bad, 240.0))) << bad;
    EXPECT_FALSE(mirror.Unproject(Eigen::Vector2d(320.0, bad))) << bad;
    EXPECT_FALSE(mirror.IntersectPixelRay(Eigen::Vector2d(bad, 240.0))) << bad;
    EXPECT_FALSE(mirror.MirrorDistance(bad)) << bad;
    EXPECT_FALSE(mirror.RadiusOfElevation(bad)) << bad;
  }
  // Huge finite pixels are outside the image circle, even where |q|^2 overflows.
  EXPECT_FALSE(mirror.Unproject(Eigen::Vector2d(1e300, -1e300)));
  EXPECT_FALSE(mirror.Unproject(Eigen::Vector2d(1e154, 0.0)));
}

// Documented choice: a finite azimuth of any size is an ordinary ray, taken modulo the true 2 pi
// as std::cos and std::sin reduce it; the pixel lies on the ring of its elevation.
TEST(HyperboloidalMirror, HugeAzimuthsWrapModuloTwoPi) {
  const HyperboloidalMirror mirror{MirrorOptions{}};
  const double rho = 0.5 * (mirror.min_elevation_rad() + mirror.max_elevation_rad());
  const double ring_px = *mirror.RadiusOfElevation(rho);
  for (double az : {1e300, -1e300, std::numeric_limits<double>::max(), 1e17, 2 * std::numbers::pi * 1e6 + 0.3}) {
    const auto pixel = mirror.Project(Ray{az, rho});
    ASSERT_TRUE(pixel) << az;
    ASSERT_TRUE(pixel->allFinite()) << az;
    const Eigen::Vector2d d = *pixel - mirror.options().center_px;
    EXPECT_NEAR(d.norm(), ring_px, 1e-9) << az;
    EXPECT_NEAR(std::atan2(d.y(), d.x()), std::atan2(std::sin(az), std::cos(az)), 1e-12) << az;
    const auto back = mirror.Unproject(*pixel);
    ASSERT_TRUE(back) << az;
    EXPECT_NEAR(back->elevation_rad, rho, 1e-9) << az;
  }
}

TEST(HyperboloidalMirror, EdgeOfTheFieldOfView) {
  const HyperboloidalMirror mirror{MirrorOptions{}};
  for (double az : {0.0, 1.0, -2.5}) {
    const auto rim = mirror.Project(Ray{az, mirror.max_elevation_rad()});
    ASSERT_TRUE(rim);
    EXPECT_NEAR((*rim - mirror.options().center_px).norm(), mirror.rim_radius_px(), 1e-9);
    const auto inner = mirror.Project(Ray{az, mirror.min_elevation_rad()});
    ASSERT_TRUE(inner);
    EXPECT_NEAR((*inner - mirror.options().center_px).norm(), mirror.inner_radius_px(), 1e-9);
    // Just inside the rim the inverse still answers, just outside it does not.
    const Eigen::Vector2d dir(std::cos(az), std::sin(az));
    EXPECT_TRUE(mirror.Unproject(mirror.options().center_px + (mirror.rim_radius_px() - 1e-3) * dir));
    EXPECT_FALSE(mirror.Unproject(mirror.options().center_px + (mirror.rim_radius_px() + 1e-3) * dir));
  }
}

// The thesis' closed forms (3.3)-(3.6) and (3.10) agree with the ray-traced model. The thesis
// writes Z from the hyperboloid's centre, so its Z - c is the CCS height used here.
TEST(HyperboloidalMirror, AgreesWithThesisClosedForms) {
  const MirrorOptions o;
  const HyperboloidalMirror mirror(o);
  const double a = o.a_cm, b = o.b_cm, c = o.c_cm, f = o.focal_px;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> radius(mirror.inner_radius_px() + 0.1, mirror.rim_radius_px() - 0.1);
  std::uniform_real_distribution<double> azimuth(-std::numbers::pi, std::numbers::pi);
  for (int trial = 0; trial < 500; ++trial) {
    const double r = radius(rng), az = azimuth(rng);
    const auto ray = mirror.Unproject(o.center_px + r * Eigen::Vector2d(std::cos(az), std::sin(az)));
    ASSERT_TRUE(ray);
    const double sin_beta = f / std::sqrt(r * r + f * f), cos_beta = r / std::sqrt(r * r + f * f);  // (3.5)-(3.6)
    const double tan_alpha = ((b * b + c * c) * sin_beta - 2 * b * c) / ((b * b - c * c) * cos_beta);  // (3.3)
    EXPECT_NEAR(std::atan(tan_alpha), ray->elevation_rad, 1e-12);
    EXPECT_NEAR(std::remainder(ray->azimuth_rad - az, 2 * std::numbers::pi), 0.0, 1e-12);  // (3.8)-(3.9)
    // (3.10)-(3.11) for a point 300 cm out along the ray.
    const double X = 300 * std::cos(ray->elevation_rad) * std::cos(ray->azimuth_rad);
    const double Y = 300 * std::cos(ray->elevation_rad) * std::sin(ray->azimuth_rad);
    const double z = 300 * std::sin(ray->elevation_rad);
    const double den = (b * b + c * c) * z - 2 * b * c * std::sqrt(z * z + X * X + Y * Y);
    EXPECT_NEAR(X * f * (b * b - c * c) / den, r * std::cos(az), 1e-9);
    EXPECT_NEAR(Y * f * (b * b - c * c) / den, r * std::sin(az), 1e-9);
  }
  (void)a;
}

// Single viewpoint: the camera ray reflected at the mirror point passes through the focus.
TEST(HyperboloidalMirror, ReflectionPassesThroughTheFocus) {
  const MirrorOptions o;
  const HyperboloidalMirror mirror(o);
  const Eigen::Vector3d pinhole(0, 0, -2 * o.c_cm);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coord(-230, 230);
  int checked = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Vector2d pixel = o.center_px + Eigen::Vector2d(coord(rng), coord(rng));
    const auto hit = mirror.IntersectPixelRay(pixel);
    if (!hit) continue;
    const Eigen::Vector3d to_camera = (pinhole - hit->point).normalized();
    // Followed backwards, light from the camera reflects away from the focus, along focus -> mirror point.
    const Eigen::Vector3d from_camera = -to_camera;
    const Eigen::Vector3d reflected = from_camera - 2 * from_camera.dot(hit->normal) * hit->normal;
    EXPECT_NEAR(reflected.dot(hit->point.normalized()), 1.0, 1e-12);
    ++checked;
  }
  EXPECT_GT(checked, 500);
}

TEST(FocalPointHeight, RecoversTheFocusFromTwoLandmarksOnOneRay) {
  const double focus = 7.25;  // cm above the reference point O_w
  const double slope = std::tan(-0.4);
  const double d1 = 60, d2 = 140;
  const auto h = FocalPointHeight(d1, focus + d1 * slope, d2, focus + d2 * slope);
  ASSERT_TRUE(h);
  EXPECT_NEAR(*h, focus, 1e-12);
  EXPECT_FALSE(FocalPointHeight(50, 1, 50, 2));
}

TEST(MirrorOptions, CheckNamesTheViolatedConstraint) {
  MirrorOptions o;
  o.c_cm = 4.0;
  EXPECT_NE(o.Check().find("sqrt(a^2 + b^2)"), std::string::npos);
  o = MirrorOptions{};
  o.focal_px = -1;
  EXPECT_NE(o.Check().find("focal_px"), std::string::npos);
  o = MirrorOptions{};
  o.focal_px = 900;  // rim circle larger than the image
  EXPECT_NE(o.Check().find("inside the image"), std::string::npos);
  o = MirrorOptions{};
  o.min_elevation_deg = 20;
  EXPECT_NE(o.Check().find("min_elevation"), std::string::npos);
}

}  // namespace
}  // namespace omnihouse::camera
