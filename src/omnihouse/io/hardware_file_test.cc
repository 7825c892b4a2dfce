// SPDX-License-Identifier: MIT
#include "omnihouse/io/hardware_file.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "omnihouse/io/io_test_support.h"

namespace omnihouse::io {
namespace {

void ExpectSame(const sim::Hardware& a, const sim::Hardware& b) {
  EXPECT_EQ(a.name, b.name);
  for (const auto& [x, y] : {std::pair{&a.lower, &b.lower}, std::pair{&a.upper, &b.upper}}) {
    EXPECT_EQ(x->mirror.a_cm, y->mirror.a_cm);
    EXPECT_EQ(x->mirror.b_cm, y->mirror.b_cm);
    EXPECT_EQ(x->mirror.focal_px, y->mirror.focal_px);
    EXPECT_EQ(x->focal_height_cm, y->focal_height_cm);
    EXPECT_EQ(x->tilt_deg, y->tilt_deg);
    EXPECT_EQ(x->tilt_azimuth_deg, y->tilt_azimuth_deg);
    EXPECT_EQ(x->yaw_deg, y->yaw_deg);
    EXPECT_EQ(x->decentring_px, y->decentring_px);
    EXPECT_EQ(x->mount, y->mount);
  }
  EXPECT_EQ(a.mast_tilt_deg, b.mast_tilt_deg);
  EXPECT_EQ(a.l_bias_cm, b.l_bias_cm);
  EXPECT_EQ(a.vehicle.drift.coeffs, b.vehicle.drift.coeffs);
  EXPECT_EQ(a.vehicle.left_wheel_radius_error, b.vehicle.left_wheel_radius_error);
  EXPECT_EQ(a.vehicle.right_wheel_radius_error, b.vehicle.right_wheel_radius_error);
  EXPECT_EQ(a.vehicle.wheel_base_error, b.vehicle.wheel_base_error);
  EXPECT_EQ(a.vehicle.encoder_ticks_per_rev, b.vehicle.encoder_ticks_per_rev);
  EXPECT_EQ(a.vehicle.slip.turn_deg, b.vehicle.slip.turn_deg);
}

TEST(HardwareFile, RoundTripsDrawnUnitsExactly) {
  const testing::TempDir dir;
  for (const std::uint64_t seed : {1u, 2u, 77u}) {
    const sim::Hardware h = sim::DrawHardware(seed);
    const std::string path = dir.File("unit.json");
    ASSERT_TRUE(WriteHardwareFile(path, h));
    const auto back = ReadHardwareFile(path);
    ASSERT_TRUE(back) << back.error();
    ExpectSame(h, *back);
  }
}

TEST(HardwareFile, ErrorsNameTheFieldAndWhatWasExpected) {
  const std::string good = HardwareJson(sim::DefaultHardware());
  auto error_of = [](const std::string& text) {
    const auto r = ParseHardwareFile(text, "hw.json");
    return r ? std::string("accepted") : r.error();
  };
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  EXPECT_EQ(error_of(good), "accepted");
  EXPECT_NE(error_of(replaced("omnihouse.hardware/1", "omnihouse.rig/1")).find("hw.json: format"), std::string::npos);
  EXPECT_NE(error_of(replaced("\"mount\": \"upright\"", "\"mount\": \"sideways\"")).find("cameras.lower.mount"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("\"tilt_deg\"", "\"tilt\"")).find("cameras.lower.tilt"), std::string::npos);
  EXPECT_NE(error_of(replaced("\"encoder_ticks_per_rev\": 19150", "\"encoder_ticks_per_rev\": 1.5"))
                .find("vehicle.encoder_ticks_per_rev"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("\"wheel_base_error\": ", "\"wheel_base_error\": 0, \"x\": ")).find("vehicle.x: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("\"wheel_diameter\": 19", "\"wheel_diameter\": 1e-300"))
                .find("vehicle.wheel_diameter: expected a value in [5, 100], got 1e-300"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("\"encoder_ticks_per_rev\": 19150", "\"encoder_ticks_per_rev\": 2000000000"))
                .find("vehicle.encoder_ticks_per_rev: expected a value in [100, 1e+07], got 2e+09"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("\"focal_height\": ", "\"focal_height\": 1e9, \"y\": ")).find("cameras.lower"),
            std::string::npos);
}

}  // namespace
}  // namespace omnihouse::io
