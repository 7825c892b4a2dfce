// SPDX-License-Identifier: MIT
#include "omnihouse/io/corners_file.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace omnihouse::io {
namespace {

// A fresh temporary folder per test, removed afterwards.
class CornersFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("omnihouse_corners_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path Write(const std::string& text) {
    const auto path = dir_ / "corners.json";
    std::ofstream(path) << text;
    return path;
  }

  // Reads `text` from a file and expects an error naming the file, `field` and `expected`.
  void ExpectError(const std::string& text, const std::string& field, const std::string& expected) {
    const auto path = Write(text);
    const CornersFileContents c = ReadCornersFile(path);
    ASSERT_FALSE(c.ok());
    EXPECT_TRUE(c.views.empty());
    EXPECT_NE(c.error.find(path.string()), std::string::npos) << c.error;
    EXPECT_NE(c.error.find(field), std::string::npos) << c.error;
    EXPECT_NE(c.error.find(expected), std::string::npos) << c.error;
  }

  std::filesystem::path dir_;
};

const char* kGood = R"({"note": "ignored",
  "images": [
    {"image": "a.jpg", "image_points_uv": [[1.5, 2.5], [3, 4]], "board_points_xyz_mm": [[0, 0, 0], [30, 0, 0]]},
    {"image": "b.jpg", "image_points_uv": [[5, 6]], "board_points_xyz_mm": [[0, 30, 0]]}
  ]})";

TEST_F(CornersFileTest, ReadsViewsInFileOrder) {
  const CornersFileContents c = ReadCornersFile(Write(kGood));
  ASSERT_TRUE(c.ok()) << c.error;
  ASSERT_EQ(c.views.size(), 2u);
  EXPECT_EQ(c.views[0].name, "a.jpg");
  EXPECT_EQ(c.views[1].name, "b.jpg");
  ASSERT_EQ(c.views[0].image_points_px.size(), 2u);
  EXPECT_EQ(c.views[0].image_points_px[0], Eigen::Vector2d(1.5, 2.5));
  EXPECT_EQ(c.views[0].board_points_mm[1], Eigen::Vector3d(30, 0, 0));
  EXPECT_EQ(c.views[1].board_points_mm[0], Eigen::Vector3d(0, 30, 0));
}

TEST_F(CornersFileTest, MissingFile) {
  const CornersFileContents c = ReadCornersFile(dir_ / "absent.json");
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error.find("absent.json"), std::string::npos) << c.error;
  EXPECT_NE(c.error.find("cannot open"), std::string::npos) << c.error;
}

TEST_F(CornersFileTest, BadJson) { ExpectError(R"({"images": [)", "(document)", "expected valid JSON"); }

TEST_F(CornersFileTest, NotAnObject) { ExpectError("[1, 2]", "(document)", "expected a JSON object"); }

TEST_F(CornersFileTest, MissingImages) { ExpectError(R"({"views": []})", "images", "key is missing"); }

TEST_F(CornersFileTest, ImagesNotAnArray) { ExpectError(R"({"images": 3})", "images", "expected an array"); }

TEST_F(CornersFileTest, NoImages) { ExpectError(R"({"images": []})", "images", "at least one image"); }

TEST_F(CornersFileTest, ImageNameMissing) {
  ExpectError(R"({"images": [{"image_points_uv": [[1, 2]], "board_points_xyz_mm": [[0, 0, 0]]}]})",
              "images[0].image", "expected a string");
}

TEST_F(CornersFileTest, PointListMissing) {
  ExpectError(R"({"images": [{"image": "a", "image_points_uv": [[1, 2]]}]})", "images[0].board_points_xyz_mm",
              "key is missing");
}

TEST_F(CornersFileTest, PixelWithOneCoordinate) {
  ExpectError(R"({"images": [{"image": "a", "image_points_uv": [[1, 2]], "board_points_xyz_mm": [[0, 0, 0]]},
                             {"image": "b", "image_points_uv": [[1, 2], [3]], "board_points_xyz_mm": [[0, 0, 0], [1, 0, 0]]}]})",
              "images[1].image_points_uv[1]", "expected an array of 2 finite numbers [u, v]");
}

TEST_F(CornersFileTest, PixelNotANumber) {
  ExpectError(R"({"images": [{"image": "a", "image_points_uv": [["x", 2]], "board_points_xyz_mm": [[0, 0, 0]]}]})",
              "images[0].image_points_uv[0]", "element 0 is not a number");
}

TEST_F(CornersFileTest, BoardPointOffThePlane) {
  ExpectError(R"({"images": [{"image": "a", "image_points_uv": [[1, 2]], "board_points_xyz_mm": [[0, 0, 5]]}]})",
              "images[0].board_points_xyz_mm[0]", "expected Z = 0");
}

TEST_F(CornersFileTest, UnequalLengths) {
  ExpectError(R"({"images": [{"image": "a", "image_points_uv": [[1, 2], [3, 4]], "board_points_xyz_mm": [[0, 0, 0]]}]})",
              "images[0]", "as many image_points_uv as board_points_xyz_mm");
}

TEST_F(CornersFileTest, EmptyPointLists) {
  ExpectError(R"({"images": [{"image": "a", "image_points_uv": [], "board_points_xyz_mm": []}]})",
              "images[0].image_points_uv", "at least one point");
}

TEST(CornersFile, ParseNamesTheSource) {
  const CornersFileContents c = ParseCorners("{", "from-memory");
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error.rfind("from-memory: ", 0), 0u) << c.error;
}

}  // namespace
}  // namespace omnihouse::io
