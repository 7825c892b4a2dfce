// SPDX-License-Identifier: MIT
#include "omnihouse/vision/checkerboard_corners.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace omnihouse::vision {
namespace {

// A 7 x 6-corner checkerboard of 24 px squares, turned by 20 degrees about (160, 120), drawn at 8x
// and averaged down (anti-aliased edges), lightly blurred, with noise: the true inner corners and
// the image.
struct Board {
  cv::Mat image;
  camera::CheckerboardView truth;
};

Board DrawBoard() {
  constexpr int kScale = 8, kW = 320, kH = 240;
  constexpr double kSquare = 24.0, kTurn = 20.0 * 3.14159265358979 / 180.0;
  const Eigen::Vector2d centre(160, 120);
  auto to_image = [&](double bx, double by) {  // board coordinates (squares) to pixels
    const Eigen::Vector2d b((bx - 4.0) * kSquare, (by - 3.5) * kSquare);
    return Eigen::Vector2d(centre.x() + std::cos(kTurn) * b.x() - std::sin(kTurn) * b.y(),
                           centre.y() + std::sin(kTurn) * b.x() + std::cos(kTurn) * b.y());
  };
  cv::Mat big(kH * kScale, kW * kScale, CV_8UC1, cv::Scalar(200));
  for (int by = 0; by < 7; ++by)
    for (int bx = 0; bx < 8; ++bx) {
      if ((bx + by) % 2) continue;
      std::vector<cv::Point> quad;
      for (const auto& [dx, dy] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
        // Pixel centres at integers: the big image's pixel (k + 0.5) / kScale - 0.5.
        const Eigen::Vector2d p = to_image(bx + dx, by + dy);
        quad.emplace_back(static_cast<int>(std::lround((p.x() + 0.5) * kScale - 0.5)),
                          static_cast<int>(std::lround((p.y() + 0.5) * kScale - 0.5)));
      }
      cv::fillConvexPoly(big, quad, cv::Scalar(40));
    }
  Board board;
  cv::resize(big, board.image, cv::Size(kW, kH), 0, 0, cv::INTER_AREA);
  cv::GaussianBlur(board.image, board.image, cv::Size(3, 3), 0.6);
  cv::Mat noise(board.image.size(), CV_16SC1);
  cv::randn(noise, 0, 3);
  cv::Mat noisy;
  board.image.convertTo(noisy, CV_16SC1);
  noisy += noise;
  noisy.convertTo(board.image, CV_8UC1);
  for (int by = 1; by < 7; ++by)
    for (int bx = 1; bx < 8; ++bx) {
      board.truth.board_points_mm.emplace_back(bx * 30.0, by * 30.0, 0.0);
      board.truth.image_points_px.push_back(to_image(bx, by));
    }
  return board;
}

TEST(RefineCorners, MovesEachCornerToItsSaddle) {
  const Board board = DrawBoard();
  camera::CheckerboardView start = board.truth;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> off(-2.5, 2.5);
  for (Eigen::Vector2d& p : start.image_points_px) p += Eigen::Vector2d(off(rng), off(rng));
  const CornerRefinement r = RefineCorners(board.image, start);
  ASSERT_EQ(r.corners.size(), start.image_points_px.size());
  EXPECT_EQ(r.rejected, 0);
  ASSERT_EQ(r.view.image_points_px.size(), board.truth.image_points_px.size());
  double worst = 0.0, worst_start = 0.0;
  for (size_t i = 0; i < r.view.image_points_px.size(); ++i) {
    worst = std::max(worst, (r.view.image_points_px[i] - board.truth.image_points_px[i]).norm());
    worst_start = std::max(worst_start, (start.image_points_px[i] - board.truth.image_points_px[i]).norm());
  }
  EXPECT_GT(worst_start, 2.5);
  EXPECT_LT(worst, 0.15) << "refined corners off their saddles";
  for (const RefinedCorner& c : r.corners) {
    EXPECT_GT(c.point_symmetry, 0.9);
    EXPECT_LT(c.quarter_symmetry, -0.8);
  }
}

TEST(RefineCorners, RejectsWhatIsNoCorner) {
  const Board board = DrawBoard();
  camera::CheckerboardView view;
  // Corner 0 true; corner 1 in the middle of a square; corners 2 and 3 two starts of one saddle;
  // corner 4 off the board, on the flat background; corner 5 at the image's border.
  const auto& t = board.truth.image_points_px;
  const Eigen::Vector2d mid_square = 0.5 * (t[0] + t[8]);  // corners (1, 1) and (2, 2)
  for (const Eigen::Vector2d& p : {t[0], mid_square, t[10], Eigen::Vector2d(t[10] + Eigen::Vector2d(1.5, -1.0)),
                                   Eigen::Vector2d(20, 220), Eigen::Vector2d(1, 120)}) {
    view.image_points_px.push_back(p);
    view.board_points_mm.emplace_back(0, 0, 0);
  }
  const CornerRefinement r = RefineCorners(board.image, view);
  ASSERT_EQ(r.corners.size(), 6u);
  EXPECT_TRUE(r.corners[0].kept) << r.corners[0].rejected_because;
  for (int i = 1; i < 6; ++i) {
    EXPECT_FALSE(r.corners[i].kept) << "corner " << i << " kept at " << r.corners[i].to_px.transpose();
    EXPECT_FALSE(r.corners[i].rejected_because.empty());
  }
  EXPECT_NE(r.corners[2].rejected_because.find("same saddle as corner 3"), std::string::npos) << r.corners[2].rejected_because;
  EXPECT_NE(r.corners[5].rejected_because.find("border"), std::string::npos) << r.corners[5].rejected_because;
  EXPECT_EQ(r.rejected, 5);
  ASSERT_EQ(r.view.image_points_px.size(), 1u);
}

TEST(RefineCorners, AStartThatWanderedOffDoesNotTakeItsNeighbourDown) {
  const Board board = DrawBoard();
  // Corner 0 true; corner 1 starts 1.8 px off it, and its search is made to count as wandered off
  // (it moves more than half its window). It ends on corner 0's saddle: corner 0 must stay.
  camera::CheckerboardView view;
  const auto& t = board.truth.image_points_px;
  for (const Eigen::Vector2d& p : {t[0], Eigen::Vector2d(t[0] + Eigen::Vector2d(1.5, -1.0))}) {
    view.image_points_px.push_back(p);
    view.board_points_mm.emplace_back(0, 0, 0);
  }
  CornerRefinementOptions o;
  o.move_share = 0.5;  // the second start's search counts as wandered off whatever it finds
  const CornerRefinement r = RefineCorners(board.image, view, o);
  ASSERT_EQ(r.corners.size(), 2u);
  EXPECT_TRUE(r.corners[0].kept) << r.corners[0].rejected_because;
  EXPECT_FALSE(r.corners[1].kept);
  // The case the rule is for: the second search did end on corner 0's saddle.
  EXPECT_LT((r.corners[1].to_px - r.corners[0].to_px).norm(), 1.0) << r.corners[1].to_px.transpose();
}

TEST(RefineCorners, ALoneOrNonFiniteCornerIsHandled) {
  const Board board = DrawBoard();
  camera::CheckerboardView one;
  one.image_points_px = {board.truth.image_points_px[10]};
  one.board_points_mm = {board.truth.board_points_mm[10]};
  const CornerRefinement r = RefineCorners(board.image, one);  // its nearest neighbour is at infinity
  ASSERT_EQ(r.corners.size(), 1u);
  EXPECT_TRUE(r.corners[0].kept) << r.corners[0].rejected_because;
  EXPECT_LT(r.corners[0].moved_px(), 0.2);
  camera::CheckerboardView nan = one;
  nan.image_points_px.emplace_back(std::nan(""), 5.0);
  nan.board_points_mm.emplace_back(0, 0, 0);
  const CornerRefinement rn = RefineCorners(board.image, nan);
  EXPECT_FALSE(rn.corners[1].kept);
  EXPECT_NE(rn.corners[1].rejected_because.find("finite"), std::string::npos);
}

TEST(RefineCorners, RefusesBadInput) {
  const Board board = DrawBoard();
  CornerRefinementOptions o;
  o.window_share = 0.8;
  EXPECT_NE(o.Check().find("window_share"), std::string::npos);
  EXPECT_THROW(RefineCorners(board.image, board.truth, o), std::invalid_argument);
  EXPECT_THROW(RefineCorners(cv::Mat(), board.truth), std::invalid_argument);
  camera::CheckerboardView unequal = board.truth;
  unequal.board_points_mm.pop_back();
  EXPECT_THROW(RefineCorners(board.image, unequal), std::invalid_argument);
  EXPECT_EQ(CornerRefinementOptions().Check(), "");
}

}  // namespace
}  // namespace omnihouse::vision
