// SPDX-License-Identifier: MIT
#include "omnihouse/io/corners_file.h"

#include <string>

#include <gtest/gtest.h>

#include "omnihouse/io/io_test_support.h"

namespace omnihouse::io {
namespace {

using namespace testing;  // io_test_support.h

// A fresh temporary folder per test, removed afterwards.
class CornersFileTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) {
    const std::string path = dir_.File("corners.json");
    Spit(path, text);
    return path;
  }

  // Reads `text` from a file and expects an error naming the file, `field` and `expected`.
  void ExpectError(const std::string& text, const std::string& field, const std::string& expected) {
    const std::string path = Write(text);
    const Result<std::vector<camera::CheckerboardView>> c = ReadCornersFile(path);
    ASSERT_FALSE(c.ok());
    EXPECT_EQ(c.error().rfind(path + ": ", 0), 0u) << c.error();
    EXPECT_CONTAINS(c.error(), path + field);
    EXPECT_CONTAINS(c.error(), expected);
  }

  TempDir dir_;
};

const char* kGood = R"({"note": "ignored",
  "images": [
    {"image": "a.jpg", "image_points_uv": [[1.5, 2.5], [3, 4]], "board_points_xyz_mm": [[0, 0, 0], [30, 0, 0]]},
    {"image": "b.jpg", "image_points_uv": [[5, 6]], "board_points_xyz_mm": [[0, 30, 0]]}
  ]})";

TEST_F(CornersFileTest, ReadsViewsInFileOrder) {
  const Result<std::vector<camera::CheckerboardView>> c = ReadCornersFile(Write(kGood));
  ASSERT_TRUE(c.ok()) << c.error();
  const std::vector<camera::CheckerboardView>& views = *c;
  ASSERT_EQ(views.size(), 2u);
  EXPECT_EQ(views[0].name, "a.jpg");
  EXPECT_EQ(views[1].name, "b.jpg");
  ASSERT_EQ(views[0].image_points_px.size(), 2u);
  EXPECT_EQ(views[0].image_points_px[0], Eigen::Vector2d(1.5, 2.5));
  EXPECT_EQ(views[0].board_points_mm[1], Eigen::Vector3d(30, 0, 0));
  EXPECT_EQ(views[1].board_points_mm[0], Eigen::Vector3d(0, 30, 0));
}

TEST_F(CornersFileTest, NoteIsOptional) {
  const Result<std::vector<camera::CheckerboardView>> c =
      ReadCornersFile(Write(R"({"images": [{"image": "a", "image_points_uv": [[1, 2]], "board_points_xyz_mm": [[0, 0, 0]]}]})"));
  ASSERT_TRUE(c.ok()) << c.error();
  EXPECT_EQ(c->size(), 1u);
}

TEST_F(CornersFileTest, MissingFile) {
  const std::string path = dir_.File("absent.json");
  const Result<std::vector<camera::CheckerboardView>> c = ReadCornersFile(path);
  ASSERT_FALSE(c.ok());
  EXPECT_CONTAINS(c.error(), path + ": cannot read the file");
}

TEST_F(CornersFileTest, BadJson) { ExpectError(R"({"images": [)", ": line 1, column 13: ", "invalid JSON"); }

TEST_F(CornersFileTest, DuplicateKey) {
  ExpectError(R"({"images": [], "images": []})", ": images: ", "duplicate key \"images\"");
}

TEST_F(CornersFileTest, NotAnObject) { ExpectError("[1, 2]", ": expected an object", "got an array of 2 elements"); }

TEST_F(CornersFileTest, MissingImages) {
  ExpectError(R"({"views": []})", ": images: ", "expected an array of images, the key is missing");
}

TEST_F(CornersFileTest, UnknownTopLevelKey) {
  ExpectError(R"({"note": "n", "images": [{"image": "a", "image_points_uv": [[1, 2]], "board_points_xyz_mm": [[0, 0, 0]]}],
                  "board": "6x7"})",
              ": board: ", "unknown key; expected only note, images");
}

TEST_F(CornersFileTest, NoteNotAString) {
  ExpectError(R"({"note": 1, "images": []})", ": note: ", "expected a string, got the number 1");
}

TEST_F(CornersFileTest, ImagesNotAnArray) { ExpectError(R"({"images": 3})", ": images: ", "expected an array of images, got the number 3"); }

TEST_F(CornersFileTest, NoImages) { ExpectError(R"({"images": []})", ": images: ", "expected at least one image, got an empty array"); }

TEST_F(CornersFileTest, ImageNotAnObject) { ExpectError(R"({"images": ["a.jpg"]})", ": images[0]: ", "expected an object"); }

TEST_F(CornersFileTest, ImageNameMissing) {
  ExpectError(R"({"images": [{"image_points_uv": [[1, 2]], "board_points_xyz_mm": [[0, 0, 0]]}]})",
              ": images[0].image: ", "expected a string (the image's file name), the key is missing");
}

TEST_F(CornersFileTest, UnknownImageKey) {
  ExpectError(R"({"images": [{"image": "a", "image_points_uv": [[1, 2]], "board_points_xyz_mm": [[0, 0, 0]], "pose": 1}]})",
              ": images[0].pose: ", "unknown key; expected only image, image_points_uv, board_points_xyz_mm");
}

TEST_F(CornersFileTest, PointListMissing) {
  ExpectError(R"({"images": [{"image": "a", "image_points_uv": [[1, 2]]}]})", ": images[0].board_points_xyz_mm: ",
              "the key is missing");
}

TEST_F(CornersFileTest, PixelWithOneCoordinate) {
  ExpectError(R"({"images": [{"image": "a", "image_points_uv": [[1, 2]], "board_points_xyz_mm": [[0, 0, 0]]},
                             {"image": "b", "image_points_uv": [[1, 2], [3]], "board_points_xyz_mm": [[0, 0, 0], [1, 0, 0]]}]})",
              ": images[1].image_points_uv[1]: ",
              "expected the pixel [u, v] in px, an array of 2 finite numbers, got an array of 1 element");
}

TEST_F(CornersFileTest, PixelNotANumber) {
  ExpectError(R"({"images": [{"image": "a", "image_points_uv": [["x", 2]], "board_points_xyz_mm": [[0, 0, 0]]}]})",
              ": images[0].image_points_uv[0][0]: ", "expected a finite number, got a string \"x\"");
}

TEST_F(CornersFileTest, BoardPointOffThePlane) {
  ExpectError(R"({"images": [{"image": "a", "image_points_uv": [[1, 2]], "board_points_xyz_mm": [[0, 0, 5]]}]})",
              ": images[0].board_points_xyz_mm[0][2]: ", "expected Z = 0 (a planar board), got 5");
}

TEST_F(CornersFileTest, UnequalLengths) {
  ExpectError(R"({"images": [{"image": "a", "image_points_uv": [[1, 2], [3, 4]], "board_points_xyz_mm": [[0, 0, 0]]}]})",
              ": images[0]: ", "expected as many image_points_uv as board_points_xyz_mm, got 2 and 1");
}

TEST_F(CornersFileTest, EmptyPointLists) {
  ExpectError(R"({"images": [{"image": "a", "image_points_uv": [], "board_points_xyz_mm": []}]})",
              ": images[0].image_points_uv: ", "expected at least one point, got an empty array");
}

TEST(CornersFile, ParseNamesTheSource) {
  const Result<std::vector<camera::CheckerboardView>> c = ParseCorners("{", "from-memory");
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().rfind("from-memory: ", 0), 0u) << c.error();
}

}  // namespace
}  // namespace omnihouse::io
