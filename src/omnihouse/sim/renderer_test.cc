// SPDX-License-Identifier: MIT
#include "omnihouse/sim/renderer.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "omnihouse/testing/shared_rooms.h"
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "omnihouse/camera/mirror.h"
#include "omnihouse/geometry/frames.h"
#include "omnihouse/sim/simulated_vehicle.h"

namespace omnihouse::sim {
namespace {

using camera::CameraId;
using Eigen::Vector2d;
using Eigen::Vector3d;
constexpr double kDeg = std::numbers::pi / 180.0;

Room RectangleRoom(double width_cm, double depth_cm) {
  Room room;
  room.name = "rectangle";
  room.corners = {{0, 0}, {width_cm, 0}, {width_cm, depth_cm}, {0, depth_cm}};
  return room;
}

using omnihouse::testing::SharedBox;
using omnihouse::testing::SharedLRoom;
using omnihouse::testing::SharedThesisLab;

geometry::Pose2 StartPose(const Room& room) {
  return geometry::GcsFromVehicle(room.start.x_cm, room.start.y_cm, room.start.heading_rad);
}

// The vehicle pose that puts the mast (CCS_local origin) at `mast` facing heading_rad.
geometry::Pose2 PoseWithMastAt(const camera::Rig& rig, const Vector2d& mast, double heading_rad) {
  const Vector2d forward(std::cos(heading_rad), std::sin(heading_rad));
  const Vector2d v = mast - rig.options().l_bias_cm * forward;
  return geometry::GcsFromVehicle(v.x(), v.y(), heading_rad);
}

// The grey of a rendered 8-bit BGR image (in the grey scenes here every channel is the same).
cv::Mat Grey(const cv::Mat& bgr) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  return grey;
}
// The Rec. 709 luminance of a linear RGB image (CV_32FC3 -> CV_32FC1).
cv::Mat LinearLuminance(const cv::Mat& rgb) {
  cv::Mat out;
  cv::transform(rgb, out, cv::Matx13f(0.2126f, 0.7152f, 0.0722f));
  return out;
}

// Bilinear sample of an 8-bit grey image, linearized by the camera's gamma.
double LinearAt(const cv::Mat& image, const Vector2d& p, double gamma) {
  const int x0 = static_cast<int>(std::floor(p.x())), y0 = static_cast<int>(std::floor(p.y()));
  const double fx = p.x() - x0, fy = p.y() - y0;
  auto at = [&](int x, int y) { return std::pow(image.at<std::uint8_t>(y, x) / 255.0, gamma); };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) + fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

// (1) Emissive spheres (radius 1 % of their distance) in a black room, the robot hidden: each is
// found, by the intensity centroid, where HyperboloidalMirror::Project puts its centre.
TEST(Renderer, MarkersAppearWhereTheExactModelProjectsThem) {
  const camera::Rig rig{camera::RigOptions{}};  // the ideal unit's geometry
  RenderOptions options;
  options.samples_per_pixel = 9;
  options.noise = false;
  options.gamma = 1.0;
  options.auto_exposure = false;
  options.exposure = 1.0;
  options.robot.visible = false;
  const Renderer renderer(IdealHardware(), options);
  Room room = RectangleRoom(1200, 1200);
  for (Material* m : {&room.materials.floor, &room.materials.wall, &room.materials.ceiling, &room.materials.mopboard})
    m->albedo = Vector3d::Zero();
  const Vector2d mast(600, 600);
  const geometry::Pose2 pose = PoseWithMastAt(rig, mast, 30 * kDeg);
  const geometry::Pose2 room_from_local = geometry::GcsFromCcsLocalTransform(pose, rig.options().l_bias_cm);

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int measured[2] = {0, 0};
  double worst[2] = {0, 0}, sum2[2] = {0, 0};
  for (int round = 0; round < 5; ++round) {
    std::vector<Sphere> spheres;
    std::vector<Vector3d> centres_local;
    for (int k = 0; k < 12; ++k) {
      // One marker per 30 degrees of azimuth keeps their images apart.
      const double az = (30.0 * k + 20.0 * (unit(rng) - 0.5)) * kDeg;
      const double elevation = (-63.0 + 126.0 * unit(rng)) * kDeg;
      const bool for_lower = elevation < 0 || (elevation < 9 * kDeg && unit(rng) < 0.5);
      const double mh = rig.focal_height_cm(for_lower ? CameraId::kLower : CameraId::kUpper);
      // A distance that keeps the marker between floor and ceiling.
      double reach = 300.0;
      if (std::tan(elevation) < 0) reach = std::min(reach, (mh - 3.0) / -std::tan(elevation));
      if (std::tan(elevation) > 0) reach = std::min(reach, (247.0 - mh) / std::tan(elevation));
      const double d = std::max(15.0, reach * (0.3 + 0.7 * unit(rng)));
      const Vector3d p_local(d * std::cos(az), d * std::sin(az), mh + d * std::tan(elevation));
      centres_local.push_back(p_local);
      const Vector2d p_room = room_from_local(p_local.head<2>());
      spheres.emplace_back(Eigen::Vector3f(p_room.x(), p_room.y(), p_local.z()), static_cast<float>(0.01 * d), 0.0f,
                           0.8f);
    }
    std::vector<const Primitive*> objects;
    for (const Sphere& s : spheres) objects.push_back(&s);
    const RenderedPair pair = renderer.Render(room, pose, 1, objects);
    for (const CameraId id : {CameraId::kLower, CameraId::kUpper}) {
      const camera::HyperboloidalMirror mirror(IdealHardware().camera(id).TrueMirror());
      const cv::Mat image = Grey(pair.image(id));
      for (const Vector3d& p_local : centres_local) {
        const Vector3d p_ccs = rig.CcsFromLocal(id, p_local);
        const double rho = std::atan2(p_ccs.z(), p_ccs.head<2>().norm());
        // Whole markers only: 2 degrees clear of the ends of the camera's elevation range.
        if (rho < mirror.min_elevation_rad() + 2 * kDeg || rho > mirror.max_elevation_rad() - 2 * kDeg) continue;
        const auto expected = mirror.Project(p_ccs);
        ASSERT_TRUE(expected);
        const int cx = static_cast<int>(std::lround(expected->x())), cy = static_cast<int>(std::lround(expected->y()));
        double w = 0, wx = 0, wy = 0;
        for (int y = cy - 7; y <= cy + 7; ++y) {
          for (int x = cx - 7; x <= cx + 7; ++x) {
            const double v = image.at<std::uint8_t>(y, x);
            w += v;
            wx += v * x;
            wy += v * y;
          }
        }
        ASSERT_GT(w, 0.0) << CameraName(id) << " marker at elevation " << rho / kDeg << " not seen";
        const double error = (Vector2d(wx / w, wy / w) - *expected).norm();
        const int c = id == CameraId::kLower ? 0 : 1;
        EXPECT_LT(error, 0.5) << CameraName(id) << " marker at elevation " << rho / kDeg << " deg, "
                              << p_local.head<2>().norm() << " cm";
        worst[c] = std::max(worst[c], error);
        sum2[c] += error * error;
        ++measured[c];
      }
    }
  }
  for (int c = 0; c < 2; ++c) {
    std::printf("%s: %d markers, centroid error RMS %.3f px, max %.3f px\n", c == 0 ? "lower" : "upper", measured[c],
                std::sqrt(sum2[c] / std::max(1, measured[c])), worst[c]);
    EXPECT_GE(measured[c], 20);
  }
}

// The law of reflection at the exact surface sends every pixel's ray through the focus (the
// single viewpoint the renderer traces from).
TEST(Renderer, ReflectedRaysPassThroughTheFocus) {
  const camera::HyperboloidalMirror mirror{camera::MirrorOptions{}};
  const Vector3d pinhole(0, 0, -2 * mirror.options().c_cm);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> px(0, 640), py(0, 480);
  int hits = 0;
  for (int k = 0; k < 2000; ++k) {
    const auto hit = mirror.IntersectPixelRay({px(rng), py(rng)});
    if (!hit) continue;
    ++hits;
    const Vector3d in = (hit->point - pinhole).normalized();
    const Vector3d out = in - 2 * in.dot(hit->normal) * hit->normal;
    EXPECT_LT((out.normalized() - hit->point.normalized()).norm(), 1e-9);
  }
  EXPECT_GT(hits, 500);
}

// (2) Off the mirror every pixel is black; the blind centre shows the camera's housing and the
// ring around it the robot's body (the vehicle mask), which a hidden robot would not.
TEST(Renderer, OffMirrorIsBlackAndTheCentreShowsTheRobot) {
  const camera::Rig rig{camera::RigOptions{}};  // the ideal unit's geometry
  RenderOptions options;
  const Renderer with_robot(IdealHardware(), options);
  options.robot.visible = false;
  const Renderer without_robot(IdealHardware(), options);
  const Room room = SharedBox();
  const RenderedPair a = with_robot.Render(room, StartPose(room));
  const RenderedPair b = without_robot.Render(room, StartPose(room));
  for (const CameraId id : {CameraId::kLower, CameraId::kUpper}) {
    const camera::HyperboloidalMirror mirror(IdealHardware().camera(id).TrueMirror());
    ASSERT_EQ(a.image(id).type(), CV_8UC3);
    const cv::Mat image = Grey(a.image(id)), image_without = Grey(b.image(id));
    ASSERT_EQ(image.cols, 640);
    ASSERT_EQ(image.rows, 480);
    int outside = 0, centre = 0;
    double body_with = 0, body_without = 0;
    int body_n = 0;
    // The body's ring in the lower image: elevations -60 to -45 degrees see its top all round.
    const double r0 = *mirror.RadiusOfElevation(-60 * kDeg), r1 = *mirror.RadiusOfElevation(-45 * kDeg);
    for (int y = 0; y < image.rows; ++y) {
      for (int x = 0; x < image.cols; ++x) {
        const double r = (Vector2d(x, y) - mirror.options().center_px).norm();
        const int v = image.at<std::uint8_t>(y, x);
        if (r > mirror.rim_radius_px() + 1.5) {
          ++outside;
          ASSERT_EQ(v, 0) << CameraName(id) << " pixel " << x << "," << y << " off the mirror";
          ASSERT_EQ(with_robot.MirrorMask(id).at<std::uint8_t>(y, x), 0);
        } else if (r < mirror.inner_radius_px() - 1.5) {
          ++centre;
          EXPECT_GT(v, 0) << CameraName(id) << " blind centre " << x << "," << y;
        } else if (id == CameraId::kLower && r > r0 && r < r1) {
          body_with += v;
          body_without += image_without.at<std::uint8_t>(y, x);
          ++body_n;
        }
      }
    }
    EXPECT_GT(outside, 100000);
    EXPECT_GT(centre, 1000);
    if (id == CameraId::kLower) {
      ASSERT_GT(body_n, 1000);
      std::printf("lower ring -60..-45 deg: mean %.1f with the robot, %.1f without\n", body_with / body_n,
                  body_without / body_n);
      EXPECT_LT(body_with, 0.6 * body_without);  // the dark body hides the bright floor
    }
  }
  // The housing (black) replaces what the centre would otherwise see.
  const camera::HyperboloidalMirror lower(IdealHardware().camera(CameraId::kLower).TrueMirror());
  const cv::Point c(static_cast<int>(lower.options().center_px.x()), static_cast<int>(lower.options().center_px.y()));
  EXPECT_LT(Grey(a.lower).at<std::uint8_t>(c), Grey(b.lower).at<std::uint8_t>(c) / 2);
}

// (3) Facing a wall 100 cm from the mast, the lower image's floor/mopboard and mopboard/wall edges
// lie at the radii the exact model gives for the wall's foot and the mopboard's top.
TEST(Renderer, MopboardEdgesLieAtThePredictedRadii) {
  const camera::Rig rig{camera::RigOptions{}};  // the ideal unit's geometry
  RenderOptions options;
  options.noise = false;
  const Renderer sharp(IdealHardware(), options);
  // Symmetric blur softens the edges but must not move them.
  options.defocus_sigma_px = 1.0;
  options.motion_blur_sigma_px = 1.0;
  options.motion_blur_angle_rad = 30 * kDeg;
  const Renderer blurred(IdealHardware(), options);
  const Room room = RectangleRoom(400, 300);  // wall 2 at y = 300
  for (const auto& [heading_deg, renderer] : {std::pair<double, const Renderer*>{90.0, &sharp},
                                             {63.0, &sharp}, {90.0, &blurred}}) {
    const double heading = heading_deg * kDeg;
    // The mast 100 cm from wall 2 (y = 300), looking straight at it or obliquely.
    const geometry::Pose2 pose = PoseWithMastAt(rig, {200, 200}, heading);
    const cv::Mat lower = Grey(renderer->Render(room, pose).lower);
    const camera::HyperboloidalMirror mirror(IdealHardware().camera(CameraId::kLower).TrueMirror());
    const double mh = rig.focal_height_cm(CameraId::kLower);
    // The room's +y direction in CCS_local, and the wall's distance along it: 100 cm.
    const double toward_wall = std::numbers::pi - heading;  // room +y in CCS_local (theta = heading - 90 deg)
    auto pixel_of = [&](double height_cm) {
      const camera::Ray local{toward_wall, std::atan2(height_cm - mh, 100.0)};
      return *mirror.Project(rig.CcsRayFromLocal(CameraId::kLower, local));
    };
    const Vector2d c = mirror.options().center_px;
    const Vector2d foot = pixel_of(0.0), top = pixel_of(room.mopboard_height_cm);
    const Vector2d dir = (foot - c).normalized();
    const double r_foot = (foot - c).norm(), r_top = (top - c).norm();
    ASSERT_GT(r_top - r_foot, 8.0);  // the band is wide enough to measure
    auto at = [&](double r) { return LinearAt(lower, c + r * dir, options.gamma); };
    auto mean = [&](double a, double b) {
      double s = 0;
      int n = 0;
      for (double r = a; r <= b; r += 0.25, ++n) s += at(r);
      return s / n;
    };
    // A falling (floor -> mopboard) or rising (mopboard -> wall) crossing of the mid level.
    auto crossing = [&](double from, double to, double level) {
      for (double r = from; r < to; r += 0.02)
        if ((at(r) - level) * (at(from) - level) <= 0) return r;
      return -1.0;
    };
    const double floor_level = mean(r_foot - 9, r_foot - 3), band_level = mean(r_foot + 3, r_top - 3);
    const double wall_level = mean(r_top + 3, r_top + 9);
    ASSERT_GT(floor_level, 3 * band_level);
    ASSERT_GT(wall_level, 3 * band_level);
    const double found_foot = crossing(r_foot - 3, r_foot + 3, 0.5 * (floor_level + band_level));
    const double found_top = crossing(r_top - 3, r_top + 3, 0.5 * (wall_level + band_level));
    std::printf("heading %.0f deg%s: wall foot at r = %.2f px (predicted %.2f), mopboard top at %.2f (predicted %.2f)\n",
                heading_deg, renderer == &blurred ? ", blurred" : "", found_foot, r_foot, found_top, r_top);
    EXPECT_NEAR(found_foot, r_foot, 1.0);
    EXPECT_NEAR(found_top, r_top, 1.0);
  }
}

// Shading: a floor point lit by one light has albedo * (ambient + I cos / d^2); one that a wall
// of the L hides from it only the ambient term.
TEST(Renderer, LambertShadingAndHardShadows) {
  const camera::Rig rig{camera::RigOptions{}};  // the ideal unit's geometry
  RenderOptions options;
  options.noise = false;
  options.ambient = 0.2;
  options.auto_exposure = false;
  options.exposure = 1.0;
  options.robot.visible = false;
  const Vector3d light(400, 60, 249);
  options.lights = {PointLight{light, 3.0}};
  const Renderer renderer(IdealHardware(), options);
  const Room room = SharedLRoom();  // the notch x > 240, y > 250 is outside
  const Vector2d mast(200, 240);
  const geometry::Pose2 pose = PoseWithMastAt(rig, mast, 0.0);
  const geometry::Pose2 local_from_room =
      geometry::GcsFromCcsLocalTransform(pose, rig.options().l_bias_cm).Inverse();
  const cv::Mat lower_linear = LinearLuminance(renderer.RenderLinear(room, pose)[0]);
  const camera::HyperboloidalMirror mirror(IdealHardware().camera(CameraId::kLower).TrueMirror());
  const double albedo = 0.2126 * 0.8 + 0.7152 * 0.8 + 0.0722 * 0.8;
  struct Case {
    Vector2d floor;
    bool lit;
  };
  // Wall 3 (y = 250, x > 240) hides (230, 300) and (200, 450) from the light; (150, 200) and
  // (260, 180) see it.
  for (const Case& k : {Case{{150, 200}, true}, Case{{230, 300}, false}, Case{{200, 450}, false}, Case{{260, 180}, true}}) {
    const Vector2d local = local_from_room(k.floor);
    const Vector3d p_ccs = rig.CcsFromLocal(CameraId::kLower, Vector3d(local.x(), local.y(), 0.0));
    const auto pixel = mirror.Project(p_ccs);
    ASSERT_TRUE(pixel);
    const Vector3d v = light - Vector3d(k.floor.x(), k.floor.y(), 0.0);
    const double direct = 3.0 * 1e4 * v.z() / std::pow(v.norm(), 3);
    const double expected = albedo * (options.ambient + (k.lit ? direct : 0.0));
    const float got = lower_linear.at<float>(static_cast<int>(std::lround(pixel->y())), static_cast<int>(std::lround(pixel->x())));
    EXPECT_NEAR(got, expected, 0.02 * expected) << "floor point " << k.floor.transpose();
  }
}

// (4) The same seed gives the same bytes (whatever the thread count); another seed other noise.
TEST(Renderer, DeterministicPerSeed) {
  const camera::Rig rig{camera::RigOptions{}};  // the ideal unit's geometry
  RenderOptions options;
  options.threads = 2;
  const Renderer a(IdealHardware(), options);
  options.threads = 1;
  const Renderer b(IdealHardware(), options);
  options.seed = 2;
  const Renderer c(IdealHardware(), options);
  const Room room = SharedLRoom();
  const geometry::Pose2 pose = StartPose(room);
  auto same = [](const cv::Mat& x, const cv::Mat& y) {
    return x.size() == y.size() && x.type() == y.type() && std::memcmp(x.data, y.data, x.total() * x.elemSize()) == 0;
  };
  const RenderedPair pa = a.Render(room, pose), pa2 = a.Render(room, pose), pb = b.Render(room, pose);
  EXPECT_TRUE(same(pa.lower, pa2.lower) && same(pa.upper, pa2.upper));
  EXPECT_TRUE(same(pa.lower, pb.lower) && same(pa.upper, pb.upper));
  const RenderedPair pc = c.Render(room, pose), pn = a.Render(room, pose, 99);
  EXPECT_FALSE(same(pa.lower, pc.lower));
  EXPECT_FALSE(same(pa.upper, pn.upper));
  // Noise only: each channel's values differ by a few levels, not in content.
  EXPECT_LT(cv::norm(pa.lower, pn.lower, cv::NORM_L1) / (3.0 * cv::countNonZero(a.MirrorMask(CameraId::kLower))), 4.0);
}

// (5) Check() names the first violated rule.
TEST(RenderOptions, CheckNamesTheViolatedRule) {
  EXPECT_EQ(RenderOptions{}.Check(), "");
  auto message = [](auto edit) {
    RenderOptions o;
    edit(o);
    return o.Check();
  };
  EXPECT_NE(message([](RenderOptions& o) { o.samples_per_pixel = 0; }).find("samples_per_pixel"), std::string::npos);
  EXPECT_NE(message([](RenderOptions& o) { o.samples_per_pixel = 1000; }).find("samples_per_pixel"), std::string::npos);
  EXPECT_NE(message([](RenderOptions& o) { o.ambient = -1; }).find("ambient"), std::string::npos);
  EXPECT_NE(message([](RenderOptions& o) { o.gamma = 0; }).find("gamma"), std::string::npos);
  EXPECT_NE(message([](RenderOptions& o) { o.exposure = NAN; }).find("exposure"), std::string::npos);
  EXPECT_NE(message([](RenderOptions& o) { o.full_well_e = 0; }).find("full_well"), std::string::npos);
  EXPECT_NE(message([](RenderOptions& o) { o.read_noise_e = -1; }).find("read_noise"), std::string::npos);
  EXPECT_NE(message([](RenderOptions& o) { o.defocus_sigma_px = 30; }).find("defocus"), std::string::npos);
  EXPECT_NE(message([](RenderOptions& o) { o.motion_blur_sigma_px = -1; }).find("motion_blur"), std::string::npos);
  EXPECT_NE(message([](RenderOptions& o) { o.threads = -1; }).find("threads"), std::string::npos);
  EXPECT_NE(message([](RenderOptions& o) { o.robot.body_albedo = 1.5; }).find("body_albedo"), std::string::npos);
  EXPECT_NE(message([](RenderOptions& o) { o.lights = {PointLight{Vector3d(0, NAN, 0), 1}}; }).find("lights[0]"),
            std::string::npos);
  // Cross-field rules.
  EXPECT_NE(message([](RenderOptions& o) { o.robot.mast_radius_cm = 20; }).find("mast"), std::string::npos);
  EXPECT_NE(message([](RenderOptions& o) {
              o.ambient = 0;
              o.default_light_intensity = 0;
            }).find("no light"),
            std::string::npos);
  EXPECT_NE(message([](RenderOptions& o) {
              o.ambient = 0;
              o.lights = {PointLight{Vector3d(1, 1, 1), 0}};
            }).find("no light"),
            std::string::npos);
  EXPECT_EQ(message([](RenderOptions& o) {
              o.ambient = 0;
              o.lights = {PointLight{Vector3d(1, 1, 1), 1}};
            }),
            "");
}

TEST(DefaultLights, TwoToFourInsideTheRoomBelowTheCeiling) {
  for (const Room& room : {SharedBox(), SharedLRoom(), SharedThesisLab(), RectangleRoom(120, 100)}) {
    const std::vector<PointLight> lights = DefaultLights(room, RenderOptions{});
    EXPECT_GE(lights.size(), 2u) << room.name;
    EXPECT_LE(lights.size(), 4u) << room.name;
    for (const PointLight& l : lights) EXPECT_DOUBLE_EQ(l.position_cm.z(), room.ceiling_height_cm - 1.0);
  }
  EXPECT_EQ(DefaultLights(SharedBox(), RenderOptions{}).size(), 4u);
  EXPECT_EQ(DefaultLights(SharedLRoom(), RenderOptions{}).size(), 3u);  // one grid cell is outside the L
}

// Not a check: writes the shared rooms' images to /tmp for a look
// (--gtest_also_run_disabled_tests --gtest_filter=*WritesPngs*).
TEST(Renderer, DISABLED_WritesPngs) {
  const camera::Rig rig{camera::RigOptions{}};  // the ideal unit's geometry
  const Renderer renderer(IdealHardware(), RenderOptions{});
  for (const Room& room : {SharedBox(), SharedLRoom(), SharedThesisLab()}) {
    const RenderedPair pair = renderer.Render(room, StartPose(room));
    cv::imwrite("/tmp/render_" + room.name + "_lower.png", pair.lower);
    cv::imwrite("/tmp/render_" + room.name + "_upper.png", pair.upper);
  }
}

}  // namespace
}  // namespace omnihouse::sim

// ---- room/2: what each feature changes in the images ---------------------------------------------

namespace omnihouse::sim {
namespace {

// Rec. 709 luminance of a linear RGB albedo, as the grey renderer takes it.
double Luminance(const Eigen::Vector3d& c) { return 0.2126 * c.x() + 0.7152 * c.y() + 0.0722 * c.z(); }

// The ideal unit standing with its mast at (200, 150) of a 400 x 300 box, facing +x; ambient light
// only (no lamps, so no shadows: a change is the feature itself), no noise, one centred sample.
struct Room2Fixture {
  Hardware unit = IdealHardware();
  RenderOptions options;
  geometry::Pose2 pose;
  Room2Fixture() {
    options.noise = false;
    options.jitter = false;
    options.samples_per_pixel = 1;
    options.auto_exposure = false;  // a feature must not move the rest of the image
    options.default_light_intensity = 0.0;
    options.robot.visible = false;
    pose = PoseWithMastAt(camera::Rig(camera::RigOptions{}), {200, 150}, 0.0);
  }
  static Room Box() {
    Room room = RectangleRoom(400, 300);
    room.start = {200, 150, 0.0};
    room.openings = {{Opening::Type::kDoor, 1, 60, 90, 0, 205, {}, 0.0, {}}, {Opening::Type::kWindow, 2, 150, 100, 100, 180, {}, 0.0, {}}};
    return room;
  }
  // The pixel of a room point in camera id's image, if it is in view.
  std::optional<Vector2d> Pixel(CameraId id, const Vector3d& p_room) const {
    const geometry::Pose2 local_from_room = geometry::GcsFromCcsLocalTransform(pose, unit.l_bias_cm).Inverse();
    const Vector2d xy = local_from_room(p_room.head<2>());
    const camera::HyperboloidalMirror mirror(unit.camera(id).TrueMirror());
    return mirror.Project(unit.LocalFromCcs(id).inverse() * Vector3d(xy.x(), xy.y(), p_room.z()));
  }
};

// The pixels that differ by more than 2 grey levels, and how many of them lie outside `box` (the
// feature's projected points' bounding box, grown by `margin` px).
struct Difference {
  int changed = 0, outside = 0;
};
Difference Compare(const cv::Mat& a_bgr, const cv::Mat& b_bgr, const cv::Rect& box, int margin) {
  Difference d;
  const cv::Mat a = Grey(a_bgr), b = Grey(b_bgr);
  const cv::Rect grown(box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin);
  for (int y = 0; y < a.rows; ++y)
    for (int x = 0; x < a.cols; ++x)
      if (std::abs(int(a.at<std::uint8_t>(y, x)) - int(b.at<std::uint8_t>(y, x))) > 2) {
        ++d.changed;
        d.outside += grown.contains({x, y}) ? 0 : 1;
      }
  return d;
}

// The bounding box of the points' pixels in camera id (those in view).
cv::Rect Box(const Room2Fixture& f, CameraId id, const std::vector<Vector3d>& points) {
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (const Vector3d& p : points)
    if (const auto px = f.Pixel(id, p)) {
      x0 = std::min(x0, px->x()), y0 = std::min(y0, px->y()), x1 = std::max(x1, px->x()), y1 = std::max(y1, px->y());
    }
  if (x1 < x0) return {};
  return cv::Rect(static_cast<int>(std::floor(x0)), static_cast<int>(std::floor(y0)), static_cast<int>(x1 - x0) + 2,
                  static_cast<int>(y1 - y0) + 2);
}

// Points filling a box's surface (the corners and a grid on each face), room frame.
std::vector<Vector3d> BoxPoints(const std::vector<Vector2d>& footprint, double z0, double z1) {
  std::vector<Vector3d> out;
  constexpr int kSteps = 60;  // fine enough that the part in view reaches the edge of the view
  for (size_t i = 0; i < footprint.size(); ++i)
    for (int s = 0; s <= kSteps; ++s)
      for (int t = 0; t <= kSteps; ++t) {
        const Vector2d p = footprint[i] + (1.0 * s / kSteps) * (footprint[(i + 1) % footprint.size()] - footprint[i]);
        out.emplace_back(p.x(), p.y(), z0 + (1.0 * t / kSteps) * (z1 - z0));
      }
  return out;
}

void ExpectChangedWhereExpected(const char* what, const Room2Fixture& f, const Room& base, const Room& with,
                                const std::vector<Vector3d>& feature) {
  const Renderer renderer(f.unit, f.options);
  const RenderedPair a = renderer.Render(base, f.pose), b = renderer.Render(with, f.pose);
  int changed = 0;
  for (const CameraId id : {CameraId::kLower, CameraId::kUpper}) {
    const cv::Rect box = Box(f, id, feature);
    const Difference d = Compare(a.image(id), b.image(id), box, 3);
    std::printf("%s, %s camera: %d pixels changed, %d outside the feature's projection\n", what, CameraName(id), d.changed,
                d.outside);
    EXPECT_EQ(d.outside, 0) << what << " " << CameraName(id);
    changed += d.changed;
  }
  EXPECT_GT(changed, 50) << what;
}

TEST(RendererRoom2, FurnitureShowsWhereItStands) {
  const Room2Fixture f;
  Room with = Room2Fixture::Box();
  Furniture sofa;
  sofa.x_cm = 300, sofa.y_cm = 70, sofa.width_cm = 80, sofa.depth_cm = 50, sofa.height_cm = 45, sofa.heading_rad = 0.3;
  sofa.material = Material(Vector3d(0.6, 0.2, 0.1));
  with.furniture = {sofa};
  ASSERT_FALSE(ValidateRoom(with));
  ExpectChangedWhereExpected("a sofa", f, Room2Fixture::Box(), with,
                             BoxPoints(OrientedRectangleCorners({300, 70}, 80, 50, 0.3), 0, 45));
  // On legs: the floor under the table top stays visible between them.
  Furniture table = sofa;
  table.legs = Furniture::Legs{40.0, 5.0};
  with.furniture = {table};
  ASSERT_FALSE(ValidateRoom(with));
  ExpectChangedWhereExpected("a table on legs", f, Room2Fixture::Box(), with,
                             BoxPoints(OrientedRectangleCorners({300, 70}, 80, 50, 0.3), 0, 45));
}

TEST(RendererRoom2, FramesAndAnOpenDoorShowAroundTheirOpening) {
  const Room2Fixture f;
  const Room base = Room2Fixture::Box();
  Room framed = base;
  framed.openings[0].frame = OpeningFrame{8.0, 2.0};
  framed.materials.frame = {0.3, 0.25, 0.2};  // a dark wooden architrave on the light wall
  ASSERT_FALSE(ValidateRoom(framed));
  // Wall 1 runs along x = 400 from y = 0 to 300: the door from y = 60 to 150.
  const auto slab = [](double y0, double y1, double z0, double z1, double depth) {
    return BoxPoints({{400 - depth, y0}, {400, y0}, {400, y1}, {400 - depth, y1}}, z0, z1);
  };
  ExpectChangedWhereExpected("a door frame", f, base, framed, slab(52, 158, 0, 213, 2));
  Room open = base;
  open.openings[0].open_deg = 60;
  ASSERT_FALSE(ValidateRoom(open));
  // The leaf swings into the room from its hinge at y = 60; the doorway goes dark.
  std::vector<Vector3d> swept = slab(60, 150, 0, 205, 90);
  ExpectChangedWhereExpected("a door open by 60 degrees", f, base, open, swept);
}

TEST(RendererRoom2, ADaylightWindowGlowsOnlyInItsOpening) {
  const Room2Fixture f;
  const Room base = Room2Fixture::Box();
  Room day = base;
  day.openings[1].daylight = 3.0;
  ASSERT_FALSE(ValidateRoom(day));
  // Wall 2 runs along y = 300 from x = 400 to 0: the window from x = 250 to 150, 100 to 180 cm up.
  ExpectChangedWhereExpected("a daylight window", f, base, day,
                             BoxPoints({{150, 300}, {250, 300}, {250, 300}, {150, 300}}, 100, 180));
  // Its radiance is three times a white wall's there: with a grey window under ambient light only,
  // the upper camera sees it 3 / albedo times brighter than the window was.
  const Renderer renderer(f.unit, f.options);
  const cv::Mat upper = LinearLuminance(renderer.RenderLinear(day, f.pose)[1]);
  const auto px = f.Pixel(CameraId::kUpper, {200, 300, 140});
  ASSERT_TRUE(px);
  const float v = upper.at<float>(static_cast<int>(std::lround(px->y())), static_cast<int>(std::lround(px->x())));
  EXPECT_NEAR(v, 3.0 * f.options.ambient * f.options.exposure, 0.02);
}

TEST(RendererRoom2, AMopboardProudOfTheWallCoversTheFloorInFrontOfIt) {
  const Room2Fixture f;
  const Room base = Room2Fixture::Box();
  Room deep = base;
  deep.mopboard_depth_cm = 2.5;
  ASSERT_FALSE(ValidateRoom(deep));
  const Renderer renderer(f.unit, f.options);
  const std::array<cv::Mat, 1> a{LinearLuminance(renderer.RenderLinear(base, f.pose)[0])};
  const std::array<cv::Mat, 1> b{LinearLuminance(renderer.RenderLinear(deep, f.pose)[0])};
  // Toward wall 0 (y = 0): the floor 1.2 cm in front of the wall is the mopboard's top now, the
  // floor 5 cm in front is still floor.
  const auto covered = f.Pixel(CameraId::kLower, {260, 1.2, 0}), clear = f.Pixel(CameraId::kLower, {260, 5, 0});
  ASSERT_TRUE(covered && clear);
  const auto at = [](const cv::Mat& m, const Vector2d& p) {
    return m.at<float>(static_cast<int>(std::lround(p.y())), static_cast<int>(std::lround(p.x())));
  };
  const double floor = Luminance(base.materials.floor.albedo), mopboard = Luminance(base.materials.mopboard.albedo);
  const double unit = f.options.ambient * f.options.exposure;
  EXPECT_NEAR(at(a[0], *covered), floor * unit, 0.01);
  EXPECT_NEAR(at(b[0], *covered), mopboard * unit, 0.01);
  EXPECT_NEAR(at(b[0], *clear), floor * unit, 0.01);
  // And the robot stops at the mopboard's face, not at the plaster.
  SimulatedVehicleOptions drive;
  drive.hardware = f.unit.vehicle;
  drive.slip = false;
  Room toward = deep;
  toward.start = {200, 150, -std::numbers::pi / 2};  // facing wall 0
  SimulatedVehicle v(toward, drive);
  EXPECT_TRUE(v.MoveForward(200).bumped);
  const double front = v.TruePose().translation.y() - 0.5 * drive.hardware.body_length_cm;
  EXPECT_GT(front, 2.5 - 1e-9);
  EXPECT_LT(front, 2.5 + 1.5);
}

// A leaning mast puts the cameras a few cm beside the mast's line: walls must be met from the
// camera, not from the mast (regression: a ray grazing a wall was cut off delta / sin(angle) away,
// sliding a window seen at 20 degrees by 14 cm along its wall).
TEST(RendererRoom2, ALeaningMastSeesAWindowWhereTheExactModelPutsIt) {
  Room2Fixture f;
  f.unit.mast_tilt_deg = 5.0;
  f.unit.mast_tilt_azimuth_deg = 0.0;  // toward CCS_local +x, the robot's right: toward wall 0
  f.pose = PoseWithMastAt(camera::Rig(camera::RigOptions{}), {200, 60}, 0.0);
  const Room base = Room2Fixture::Box();
  Room with = base;
  with.openings.push_back({Opening::Type::kWindow, 0, 330, 60, 100, 180, {}, 0.0, 3.0});  // wall 0 (y = 0), x 330..390
  ASSERT_FALSE(ValidateRoom(with));
  ExpectChangedWhereExpected("a window seen at a grazing angle from a leaning mast", f, base, with,
                             BoxPoints({{330, 0}, {390, 0}, {390, 0}, {330, 0}}, 100, 180));
  // Its edges where the exact model puts them: 3 cm inside the near edge the window shows, 3 cm
  // outside the wall does (the fault put both on the wrong side); at the far edge, seen more
  // obliquely, 3 cm is below a pixel: 9 cm inside and 6 cm outside.
  const Renderer renderer(f.unit, f.options);
  const cv::Mat a = Grey(renderer.Render(base, f.pose).upper), b = Grey(renderer.Render(with, f.pose).upper);
  const auto changed = [&](double x, double z) {
    const auto px = f.Pixel(CameraId::kUpper, {x, 0, z});
    EXPECT_TRUE(px);
    if (!px) return false;
    const cv::Point p(static_cast<int>(std::lround(px->x())), static_cast<int>(std::lround(px->y())));
    return std::abs(int(a.at<std::uint8_t>(p)) - int(b.at<std::uint8_t>(p))) > 2;
  };
  for (const double z : {110.0, 140.0, 170.0}) {
    EXPECT_FALSE(changed(327, z)) << "z " << z;
    EXPECT_TRUE(changed(333, z)) << "z " << z;
    EXPECT_TRUE(changed(381, z)) << "z " << z;
    EXPECT_FALSE(changed(396, z)) << "z " << z;
  }
}

TEST(RendererRoom2, TheRoomsOwnLampsLightIt) {
  Room room = Room2Fixture::Box();
  RenderOptions options;
  EXPECT_EQ(RoomLights(room, options).size(), DefaultLights(room, options).size());
  room.lights = {RoomLight{{100, 100, 240}, 3.0}};
  ASSERT_FALSE(ValidateRoom(room));
  const std::vector<PointLight> lights = RoomLights(room, options);
  ASSERT_EQ(lights.size(), 1u);
  EXPECT_EQ(lights[0].position_cm, Vector3d(100, 100, 240));
  EXPECT_EQ(lights[0].intensity, 3.0);
  options.lights = {PointLight{{50, 50, 200}, 1.0}};  // the options' own still win
  EXPECT_EQ(RoomLights(room, options)[0].position_cm, Vector3d(50, 50, 200));
}

// ---- Colour, textures, gloss, sun, lamps, the sensor -------------------------------------------

// The linear luminance at a room point's pixel in camera id (nearest pixel).
double LinearAtPoint(const Room2Fixture& f, const cv::Mat& linear_rgb, CameraId id, const Vector3d& p) {
  const auto px = f.Pixel(id, p);
  EXPECT_TRUE(px) << p.transpose();
  if (!px) return -1.0;
  const cv::Vec3f v = linear_rgb.at<cv::Vec3f>(static_cast<int>(std::lround(px->y())), static_cast<int>(std::lround(px->x())));
  return 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2];
}

TEST(RendererColour, AColouredFloorComesOutInItsColourInBgrOrder) {
  const Room2Fixture f;
  Room room = Room2Fixture::Box();
  room.materials.floor = Material(Vector3d(0.7, 0.2, 0.1));  // terracotta
  const RenderedPair pair = Renderer(f.unit, f.options).Render(room, f.pose);
  ASSERT_EQ(pair.lower.type(), CV_8UC3);
  const auto px = f.Pixel(CameraId::kLower, {250, 100, 0});
  ASSERT_TRUE(px);
  const cv::Vec3b bgr = pair.lower.at<cv::Vec3b>(static_cast<int>(std::lround(px->y())), static_cast<int>(std::lround(px->x())));
  EXPECT_GT(bgr[2], bgr[1] + 40);  // red above green above blue
  EXPECT_GT(bgr[1], bgr[0]);
}

// Tiles: the grout lines lie where the exact mirror projects the floor's lines x = 30 k; planks:
// the seams between boards where it projects y = 14 k.
TEST(RendererColour, TilesAndPlanksShowTheirLinesWhereTheMirrorProjectsThem) {
  Room2Fixture f;
  f.options.samples_per_pixel = 16;  // a 0.3 cm line covers part of a pixel: average it in
  f.options.jitter = true;
  const Renderer renderer(f.unit, f.options);
  Room tiles = Room2Fixture::Box();
  tiles.materials.floor.texture = Texture::kTiles;
  tiles.materials.floor.scale_cm = 30.0;
  tiles.materials.floor.contrast = 1.0;
  ASSERT_FALSE(ValidateRoom(tiles));
  // Near the mast (mast at (200, 150)), where a pixel is smaller than a grout line: the darkest of
  // the 3 x 3 pixels round a line point's projection against its tile's centre.
  const auto darkest = [&](const cv::Mat& linear, const Vector3d& p) {
    const auto px = f.Pixel(CameraId::kLower, p);
    EXPECT_TRUE(px);
    if (!px) return 1e9;
    const cv::Mat lum = LinearLuminance(linear);
    const int x = static_cast<int>(std::lround(px->x())), y = static_cast<int>(std::lround(px->y()));
    double lo = 1e9;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) lo = std::min(lo, static_cast<double>(lum.at<float>(y + dy, x + dx)));
    return lo;
  };
  const cv::Mat lower = renderer.RenderLinear(tiles, f.pose)[0];
  int darker = 0, n = 0;
  for (const double along : {125.0, 135.0, 165.0, 175.0}) {
    // On x = 240 (tile centres at x = 255) and on y = 180 (centres at y = 195).
    darker += darkest(lower, {240, along, 0}) < 0.9 * LinearAtPoint(f, lower, CameraId::kLower, {255, along, 0});
    darker += darkest(lower, {along + 90, 180, 0}) < 0.9 * LinearAtPoint(f, lower, CameraId::kLower, {along + 90, 195, 0});
    n += 2;
  }
  std::printf("tiles: %d of %d grout-line points darker than their tile's centre\n", darker, n);
  EXPECT_EQ(darker, n);
  Room planks = Room2Fixture::Box();
  planks.materials.floor.texture = Texture::kPlanks;
  planks.materials.floor.scale_cm = 14.0;
  planks.materials.floor.contrast = 0.5;
  const cv::Mat lower2 = renderer.RenderLinear(planks, f.pose)[0];
  darker = n = 0;
  for (const double y : {140.0, 168.0}) {  // seams between boards at y = 14 k
    for (const double x : {225.0, 235.0, 245.0, 255.0}) {
      darker += darkest(lower2, {x, y, 0}) < 0.9 * LinearAtPoint(f, lower2, CameraId::kLower, {x, y + 7, 0});
      ++n;
    }
  }
  std::printf("planks: %d of %d seam points darker than their board's middle\n", darker, n);
  EXPECT_EQ(darker, n);
}

// Every texture on the floor changes floor pixels only (the pixels that a floor of another albedo
// changes), and the same room renders to the same bytes.
TEST(RendererColour, EachTextureChangesTheSurfaceItIsOnAndNothingElse) {
  const Room2Fixture f;
  const Renderer renderer(f.unit, f.options);
  const Room base = Room2Fixture::Box();
  Room other = base;
  other.materials.floor.albedo = Vector3d(0.3, 0.3, 0.3);
  const RenderedPair a = renderer.Render(base, f.pose), b = renderer.Render(other, f.pose);
  cv::Mat floor_pixels;
  cv::absdiff(Grey(a.lower), Grey(b.lower), floor_pixels);
  floor_pixels = floor_pixels > 2;
  cv::dilate(floor_pixels, floor_pixels, cv::Mat::ones(3, 3, CV_8U));
  for (const Texture t : {Texture::kPlanks, Texture::kTiles, Texture::kCarpet, Texture::kPlaster}) {
    Room textured = base;
    textured.materials.floor.texture = t;
    textured.materials.floor.contrast = 0.6;
    const RenderedPair c = renderer.Render(textured, f.pose);
    cv::Mat changed;
    cv::absdiff(Grey(a.lower), Grey(c.lower), changed);
    changed = changed > 2;
    const int all = cv::countNonZero(changed);
    cv::Mat outside = changed & ~floor_pixels;
    std::printf("%s floor: %d lower pixels changed, %d off the floor\n", std::string(TextureName(t)).c_str(), all,
                cv::countNonZero(outside));
    EXPECT_GT(all, 2000) << TextureName(t);
    EXPECT_EQ(cv::countNonZero(outside), 0) << TextureName(t);
    EXPECT_EQ(cv::norm(Grey(a.upper), Grey(c.upper), cv::NORM_INF), 0.0) << "the upper camera sees no floor";
    const RenderedPair again = renderer.Render(textured, f.pose);
    EXPECT_EQ(cv::norm(c.lower, again.lower, cv::NORM_INF), 0.0);
  }
}

// A glossy floor mirrors the dark mopboard in front of the wall's foot: darker where the exact
// mirror projects the mopboard's mirror image below the floor, and changed on the floor only.
TEST(RendererColour, AGlossyFloorReflectsTheMopboardWhereTheImageMethodPutsIt) {
  const Room2Fixture f;
  const Renderer renderer(f.unit, f.options);
  const Room base = Room2Fixture::Box();
  Room glossy = base;
  glossy.materials.floor.gloss = 0.9;
  ASSERT_FALSE(ValidateRoom(glossy));
  const cv::Mat matte = renderer.RenderLinear(base, f.pose)[0], shiny = renderer.RenderLinear(glossy, f.pose)[0];
  // Wall 0 is y = 0; the mopboard's image (z = -4) and the white wall's image (z = -40) below it.
  int mopboard_darker = 0, wall_brighter = 0, n = 0;
  for (const double x : {120.0, 200.0, 280.0}) {
    const double m0 = LinearAtPoint(f, matte, CameraId::kLower, {x, 0, -4}), m1 = LinearAtPoint(f, shiny, CameraId::kLower, {x, 0, -4});
    const double w0 = LinearAtPoint(f, matte, CameraId::kLower, {x, 0, -40}), w1 = LinearAtPoint(f, shiny, CameraId::kLower, {x, 0, -40});
    std::printf("x = %.0f: floor at the mopboard's image %.4f -> %.4f, at the wall's image %.4f -> %.4f\n", x, m0, m1, w0, w1);
    mopboard_darker += m1 < m0 - 0.005;
    wall_brighter += w1 > w0;
    ++n;
  }
  EXPECT_EQ(mopboard_darker, n);
  EXPECT_EQ(wall_brighter, n);
  ExpectChangedWhereExpected("a glossy floor", f, base, glossy, BoxPoints({{1, 1}, {399, 1}, {399, 299}, {1, 299}}, 0, 0));
}

// The sun through a daylight window lights the patch of floor the window's outline casts along
// the sun's direction, and nothing else (no glare here: the rest of the image must not move).
TEST(RendererColour, TheSunLightsThePatchTheWindowCasts) {
  Room2Fixture f;
  f.options.glare = 0.0;
  const Renderer renderer(f.unit, f.options);
  Room base = Room2Fixture::Box();
  base.openings[1].daylight = 3.0;  // wall 2 (y = 300), x 150..250, 100..180 cm up
  Room sunny = base;
  const double elevation = 40 * kDeg;
  sunny.sun = Sun{90 * kDeg, elevation, 20.0};  // from +y, beyond wall 2
  ASSERT_FALSE(ValidateRoom(sunny));
  // The window's outline cast onto the floor: y = 300 - z / tan(elevation).
  std::vector<Vector3d> patch;
  for (const double x : {150.0, 250.0})
    for (const double z : {100.0, 180.0}) patch.emplace_back(x, 300 - z / std::tan(elevation), 0);
  const cv::Mat a = renderer.RenderLinear(base, f.pose)[0], b = renderer.RenderLinear(sunny, f.pose)[0];
  const double y_mid = 300 - 140 / std::tan(elevation);
  const double in0 = LinearAtPoint(f, a, CameraId::kLower, {200, y_mid, 0}), in1 = LinearAtPoint(f, b, CameraId::kLower, {200, y_mid, 0});
  const double out0 = LinearAtPoint(f, a, CameraId::kLower, {200, 60, 0}), out1 = LinearAtPoint(f, b, CameraId::kLower, {200, 60, 0});
  std::printf("sun patch centre %.3f -> %.3f; floor outside it %.3f -> %.3f\n", in0, in1, out0, out1);
  EXPECT_GT(in1, 10 * in0);
  EXPECT_EQ(out1, out0);
  std::vector<Vector3d> filled;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j)
      filled.emplace_back(150 + 5.0 * i, 300 - (100 + 4.0 * j) / std::tan(elevation), 0);
  ExpectChangedWhereExpected("the sun through a window", f, base, sunny, filled);
}

// A room's lamp is seen as a bulb where the mirror projects it, and saturates; its glare lifts the
// pixels around it, not the far ones.
TEST(RendererColour, ALampIsSeenWhereItHangsAndGlaresAroundIt) {
  Room2Fixture f;
  f.options.glare = 0.0;
  Room room = Room2Fixture::Box();
  room.lights = {RoomLight{{330, 150, 180}, 0.5}};  // dim enough to leave the walls round it unsaturated
  const Renderer no_glare(f.unit, f.options);
  f.options.glare = 0.2;
  const Renderer glare(f.unit, f.options);
  const auto px = f.Pixel(CameraId::kUpper, {330, 150, 180});
  ASSERT_TRUE(px);
  const cv::Mat a = Grey(no_glare.Render(room, f.pose).upper), b = Grey(glare.Render(room, f.pose).upper);
  const cv::Point c(static_cast<int>(std::lround(px->x())), static_cast<int>(std::lround(px->y())));
  EXPECT_EQ(a.at<std::uint8_t>(c), 255) << "the bulb saturates";
  // 6 to 10 px from the bulb's centre: brighter with glare; 150 px away: the same.
  int lifted = 0, ring = 0;
  for (int dy = -10; dy <= 10; ++dy)
    for (int dx = -10; dx <= 10; ++dx) {
      const double r = std::hypot(dx, dy);
      if (r < 7 || r > 10) continue;
      ++ring;
      lifted += b.at<std::uint8_t>(c.y + dy, c.x + dx) > a.at<std::uint8_t>(c.y + dy, c.x + dx);
    }
  std::printf("glare: %d of %d pixels 7..10 px from the bulb brighter\n", lifted, ring);
  EXPECT_GT(lifted, ring / 2);
  const cv::Point far(c.x > 320 ? c.x - 150 : c.x + 150, c.y);
  EXPECT_EQ(a.at<std::uint8_t>(far), b.at<std::uint8_t>(far));
}

// Auto-exposure meters the image: a room of half the albedo gets twice the exposure (six 1/6
// stops) and so the same linear image; a bright daylight window pulls the exposure down.
TEST(RendererColour, AutoExposureMetersTheScene) {
  Room2Fixture f;
  f.options.auto_exposure = true;
  f.options.default_light_intensity = 2.0;
  const Renderer renderer(f.unit, f.options);
  const Room base = Room2Fixture::Box();
  Room dark = base;
  for (Material* m : {&dark.materials.floor, &dark.materials.wall, &dark.materials.ceiling, &dark.materials.mopboard,
                      &dark.materials.door, &dark.materials.window})
    m->albedo *= 0.5;
  const auto a = renderer.RenderLinear(base, f.pose), b = renderer.RenderLinear(dark, f.pose);
  for (int c = 0; c < 2; ++c) {
    const double diff = cv::norm(a[c], b[c], cv::NORM_INF), scale = cv::norm(a[c], cv::NORM_INF);
    std::printf("camera %d: half the albedo, max linear difference %.2g of %.3f\n", c, diff, scale);
    EXPECT_LT(diff, 1e-4 * scale);
  }
  Room day = base;
  day.openings[1].daylight = 30.0;
  const auto d = renderer.RenderLinear(day, f.pose);
  const double wall_before = LinearAtPoint(f, a[1], CameraId::kUpper, {200, 0, 140});
  const double wall_after = LinearAtPoint(f, d[1], CameraId::kUpper, {200, 0, 140});
  std::printf("the wall opposite a bright window: %.3f -> %.3f\n", wall_before, wall_after);
  EXPECT_LT(wall_after, 0.9 * wall_before);
}

// The unit's lens and sensor: vignetting darkens towards the rim as 1 - v (r / r_rim)^2, and each
// channel's gain scales that channel.
TEST(RendererColour, VignettingAndChannelGainsAreTheUnitsOwn) {
  const Room2Fixture f;
  Hardware imperfect = f.unit;
  imperfect.lower.vignetting = 0.4;
  imperfect.lower.channel_gain = Vector3d(1.05, 1.0, 0.95);
  const Room room = Room2Fixture::Box();
  const cv::Mat a = Renderer(f.unit, f.options).RenderLinear(room, f.pose)[0];
  const cv::Mat b = Renderer(imperfect, f.options).RenderLinear(room, f.pose)[0];
  const camera::HyperboloidalMirror mirror(f.unit.lower.TrueMirror());
  int checked = 0;
  for (const double r_frac : {0.4, 0.6, 0.8, 0.95}) {
    const Vector2d p = mirror.options().center_px + r_frac * mirror.rim_radius_px() * Vector2d(0.6, 0.8);
    const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
    const double r = (Vector2d(x, y) - mirror.options().center_px).norm() / mirror.rim_radius_px();
    const cv::Vec3f va = a.at<cv::Vec3f>(y, x), vb = b.at<cv::Vec3f>(y, x);
    if (!(va[1] > 0)) continue;
    const double fall = 1 - 0.4 * r * r;
    EXPECT_NEAR(vb[0] / va[0], 1.05 * fall, 1e-4);
    EXPECT_NEAR(vb[1] / va[1], fall, 1e-4);
    EXPECT_NEAR(vb[2] / va[2], 0.95 * fall, 1e-4);
    ++checked;
  }
  EXPECT_EQ(checked, 4);
}

// Everything at once renders to the same bytes for the same seed, whatever the thread count.
TEST(RendererColour, AFurnishedTexturedSunnyRoomIsDeterministic) {
  Room room = Room2Fixture::Box();
  room.materials.floor = Material(Vector3d(0.45, 0.3, 0.18));
  room.materials.floor.texture = Texture::kPlanks;
  room.materials.floor.gloss = 0.4;
  room.materials.wall.texture = Texture::kPlaster;
  room.openings[1].daylight = 3.0;
  room.sun = Sun{90 * kDeg, 35 * kDeg, 15.0};
  room.lights = {RoomLight{{100, 100, 230}, 2.0}};
  Furniture table;
  table.x_cm = 300, table.y_cm = 220, table.width_cm = 80, table.depth_cm = 60, table.height_cm = 75;
  table.legs = Furniture::Legs{70.0, 5.0};
  room.furniture = {table};
  ASSERT_FALSE(ValidateRoom(room));
  RenderOptions options;
  options.threads = 2;
  const Renderer two(DefaultHardware(), options);
  options.threads = 1;
  const Renderer one(DefaultHardware(), options);
  const geometry::Pose2 pose = StartPose(room);
  const RenderedPair a = two.Render(room, pose, 5), b = one.Render(room, pose, 5);
  EXPECT_EQ(cv::norm(a.lower, b.lower, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.upper, b.upper, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace omnihouse::sim
