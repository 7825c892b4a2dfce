// SPDX-License-Identifier: MIT
#include "omnihouse/io/floorplan_svg.h"

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "omnihouse/io/io_test_support.h"

namespace omnihouse::io {
namespace {

layout::FloorLayout Box() {
  layout::FloorLayout l;
  l.corners = {{0, 0}, {400, 0}, {400, 300}, {0, 300}};
  for (const double len : {400.0, 300.0, 400.0, 300.0}) l.walls.push_back({len, 0.4, 100, 0.5});
  l.openings.push_back({layout::OpeningEstimate::Type::kDoor, 2, 60, 85, 0, 205, std::nullopt});
  l.openings.push_back({layout::OpeningEstimate::Type::kWindow, 1, 80, 120, 100, 180, std::nullopt});
  l.optimizer = "joint";
  return l;
}

int Count(const std::string& text, const std::string& part) {
  int n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(FloorplanSvg, DrawsThePlanToScaleWithEveryDimension) {
  const std::string svg = FloorplanSvg(Box());
  EXPECT_EQ(svg.rfind("<svg ", 0), 0u);
  EXPECT_CONTAINS(svg, "</svg>");
  // 1 unit = 1 cm with 80 cm margins: 560 x 460.
  EXPECT_CONTAINS(svg, R"(viewBox="0 0 560.0 460.0")");
  EXPECT_EQ(Count(svg, "400.0 ± 0.4 cm"), 2);
  EXPECT_EQ(Count(svg, "300.0 ± 0.4 cm"), 2);
  EXPECT_EQ(Count(svg, "class=\"door\""), 1);
  EXPECT_EQ(Count(svg, "class=\"window\""), 1);
  EXPECT_CONTAINS(svg, "door 85.0 cm, 0-205 cm high");
  EXPECT_CONTAINS(svg, "window 120.0 cm, 100-180 cm high");
  // North up: the GCS corner (0, 300) is at the page's top left inside the margin.
  EXPECT_CONTAINS(svg, "80.0,80.0 ");
  EXPECT_CONTAINS(svg, "80.0,380.0 ");
}

TEST(FloorplanSvg, TurnsATurnedLayoutSquareToThePage) {
  // The box turned by 4 degrees about the origin: drawn as the box itself.
  layout::FloorLayout turned = Box();
  const double a = 4.0 * std::numbers::pi / 180.0;
  for (Eigen::Vector2d& p : turned.corners) p = Eigen::Vector2d(std::cos(a) * p.x() - std::sin(a) * p.y(), std::sin(a) * p.x() + std::cos(a) * p.y());
  const std::string svg = FloorplanSvg(turned);
  EXPECT_CONTAINS(svg, R"(viewBox="0 0 560.0 460.0")");
  EXPECT_CONTAINS(svg, "80.0,380.0 480.0,380.0 480.0,80.0 80.0,80.0 ");
}

TEST(FloorplanSvg, DrawsTheTrueOutlineDashedWhenGiven) {
  EXPECT_EQ(Count(FloorplanSvg(Box()), "class=\"truth\""), 0);
  FloorplanOptions o;
  o.truth_outline = {{1, 0}, {401, 0}, {401, 300}, {1, 300}};
  const std::string svg = FloorplanSvg(Box(), o);
  EXPECT_EQ(Count(svg, "class=\"truth\""), 1);
  // The same page mapping as the plan: (1, 300) at (81, 80).
  EXPECT_CONTAINS(svg, "points=\"81.0,380.0 481.0,380.0 481.0,80.0 81.0,80.0 \"");
}

// Every door and window has its width and its offset from its wall's corner dimensioned inside
// the room, the width's line farther in than the offset's.
TEST(FloorplanSvg, DimensionsEveryOpeningsOffsetAndWidth) {
  layout::FloorLayout l = Box();
  l.openings[0].sigma = layout::OpeningEstimate::Sigma{1.5, 0.8, 0, 1};
  l.openings.push_back({layout::OpeningEstimate::Type::kWindow, 0, 0, 100, 90, 180, std::nullopt});  // in corner 0
  const std::string svg = FloorplanSvg(l);
  EXPECT_EQ(Count(svg, "class=\"dim opening\""), 3);
  EXPECT_EQ(Count(svg, "class=\"dim opening-offset\""), 2);  // none for the window in its corner
  EXPECT_CONTAINS(svg, "door 85.0 ± 0.8 cm, 0-205 cm high");
  EXPECT_CONTAINS(svg, ">60.0 ± 1.5 cm</text>");
  EXPECT_CONTAINS(svg, ">80.0 cm</text>");
  EXPECT_CONTAINS(svg, "window 100.0 cm, 90-180 cm high");
  // The door's offset: from its near edge (340, 300) to corner 2 (400, 300), 17.5 cm inside; the
  // width from the far edge (255, 300) to the near one, 38.5 cm inside (clear of the offset's label).
  EXPECT_CONTAINS(svg, R"(<g class="dim opening-offset"><line x1="420.0" y1="97.5" x2="480.0" y2="97.5"/>)");
  EXPECT_CONTAINS(svg, R"(<g class="dim opening"><line x1="335.0" y1="118.5" x2="420.0" y2="118.5"/>)");
  // The window on wall 1: from (400, 80) to corner 1 (400, 0).
  EXPECT_CONTAINS(svg, R"(<g class="dim opening-offset"><line x1="462.5" y1="300.0" x2="462.5" y2="380.0"/>)");
}

TEST(FloorplanSvg, WritesAndRefusesBrokenLayouts) {
  testing::TempDir tmp;
  const std::string path = (tmp.path() / "plan.svg").string();
  ASSERT_TRUE(WriteFloorplanSvg(path, Box()));
  const auto text = ReadTextFile(path);
  ASSERT_TRUE(text);
  EXPECT_EQ(*text, FloorplanSvg(Box()));
  layout::FloorLayout bad = Box();
  bad.corners[2].x() = std::nan("");
  const auto refused = WriteFloorplanSvg((tmp.path() / "bad.svg").string(), bad);
  ASSERT_FALSE(refused);
  EXPECT_CONTAINS(refused.error(), "corners[2]");
}

}  // namespace
}  // namespace omnihouse::io
