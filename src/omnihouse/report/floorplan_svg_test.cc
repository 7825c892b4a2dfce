// SPDX-License-Identifier: MIT
#include "omnihouse/report/floorplan_svg.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "omnihouse/geometry/polygon.h"
#include "omnihouse/io/io_test_support.h"
#include "omnihouse/sim/room_generator.h"

namespace omnihouse::report {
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
  // width from the far edge (255, 300) to the near one, 42.7 cm inside (its ticks clear of the
  // offset's label, which lies farther in than the offset's line).
  EXPECT_CONTAINS(svg, R"(<g class="dim opening-offset"><line x1="420.0" y1="97.5" x2="480.0" y2="97.5"/>)");
  EXPECT_CONTAINS(svg, R"(<g class="dim opening"><line x1="335.0" y1="122.7" x2="420.0" y2="122.7"/>)");
  // The window on wall 1: from (400, 80) to corner 1 (400, 0).
  EXPECT_CONTAINS(svg, R"(<g class="dim opening-offset"><line x1="462.5" y1="300.0" x2="462.5" y2="380.0"/>)");
}

// The thesis' 8-wall lab (its layout.json): a 61.5 cm wide notch pushed 150 cm into the room from
// its south side, walls 2, 3 and 4 of 150.3, 61.5 and 79.6 cm; a window on wall 0, a door on wall 7.
layout::FloorLayout ThesisLab() {
  layout::FloorLayout l;
  l.corners = {{-27.9583, 252.3339}, {-49.6494, -70.0821}, {178.8099, -85.4521}, {188.8970, 64.4827},
               {250.2906, 60.3523},  {244.9460, -19.0903}, {413.4408, -30.4261}, {430.3895, 221.4977}};
  const std::vector<std::pair<double, double>> walls = {{323.1448, 0.4777}, {228.9758, 0.3547}, {150.2737, 0.4797},
                                                        {61.5324, 0.6330},  {79.6222, 0.3383},  {168.8757, 0.0771},
                                                        {252.4933, 0.3335}, {459.3839, 0.6721}};
  for (const auto& [length, sigma] : walls) l.walls.push_back({length, sigma, 300, 0.23});
  l.openings.push_back({layout::OpeningEstimate::Type::kWindow, 0, 110.0546, 100.0028, 120.0882, 189.0526,
                        layout::OpeningEstimate::Sigma{1.4239, 2.0297, 0.8113, 1.5307}});
  l.openings.push_back({layout::OpeningEstimate::Type::kDoor, 7, 119.9690, 90.0498, 0, 198.9203,
                        layout::OpeningEstimate::Sigma{0.5368, 0.7569, 0, 1.6297}});
  l.optimizer = "joint";
  return l;
}

// A room from its counter-clockwise corners, turned by `turn_deg` about the origin, each wall's
// length taken from them, with the given openings.
layout::FloorLayout Room(std::vector<Eigen::Vector2d> corners, std::vector<layout::OpeningEstimate> openings,
                         double turn_deg = 0.0) {
  layout::FloorLayout l;
  const double a = turn_deg * std::numbers::pi / 180.0;
  for (Eigen::Vector2d& p : corners) p = Eigen::Vector2d(std::cos(a) * p.x() - std::sin(a) * p.y(), std::sin(a) * p.x() + std::cos(a) * p.y());
  l.corners = corners;
  for (size_t k = 0; k < corners.size(); ++k) l.walls.push_back({(corners[(k + 1) % corners.size()] - corners[k]).norm(), 0.5, 100, 0.2});
  l.openings = std::move(openings);
  return l;
}

layout::OpeningEstimate Door(int wall, double offset, double width) {
  return {layout::OpeningEstimate::Type::kDoor, wall, offset, width, 0, 200, layout::OpeningEstimate::Sigma{0.5, 0.8, 0, 1.6}};
}
layout::OpeningEstimate Window(int wall, double offset, double width) {
  return {layout::OpeningEstimate::Type::kWindow, wall, offset, width, 100, 180, layout::OpeningEstimate::Sigma{1.4, 2.0, 0.8, 1.5}};
}

// Overlap decided by edge crossings and containment alone (polygon.h), independently of the
// clearances the writer places by.
using Quad = std::array<Eigen::Vector2d, 4>;
bool SegmentHitsQuad(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Quad& q) {
  const std::vector<Eigen::Vector2d> polygon(q.begin(), q.end());
  if (geometry::PointInPolygon(a, polygon) || geometry::PointInPolygon(b, polygon)) return true;
  for (int k = 0; k < 4; ++k)
    if (geometry::SegmentsProperlyCross(a, b, q[k], q[(k + 1) % 4])) return true;
  return false;
}
bool QuadsOverlap(const Quad& p, const Quad& q) {
  for (int k = 0; k < 4; ++k)
    if (SegmentHitsQuad(p[k], p[(k + 1) % 4], q) || SegmentHitsQuad(q[k], q[(k + 1) % 4], p)) return true;
  return false;
}

// Every label clear of every other label, every other dimension's lines and every wall; inside the
// SVG's page; each text in the SVG.
void ExpectLabelsClear(const layout::FloorLayout& l, const std::string& name) {
  SCOPED_TRACE(name);
  const FloorplanLabels placed = PlaceFloorplanLabels(l);
  const auto& labels = placed.labels;
  const std::string svg = FloorplanSvg(l);
  char view_box[64];
  std::snprintf(view_box, sizeof view_box, R"(viewBox="0 0 %.1f %.1f")", placed.page.width_cm, placed.page.height_cm);
  EXPECT_CONTAINS(svg, view_box);
  for (size_t i = 0; i < labels.size(); ++i) {
    const Quad box = labels[i].Box();
    EXPECT_CONTAINS(svg, ">" + labels[i].text + "</text>");
    for (size_t k = 0; k < l.corners.size(); ++k)
      EXPECT_FALSE(SegmentHitsQuad(l.corners[k], l.corners[(k + 1) % l.corners.size()], box)) << labels[i].text << " on wall " << k;
    for (const Eigen::Vector2d& p : box) {
      const Eigen::Vector2d q = placed.page.ToPage(p);
      EXPECT_TRUE(q.x() >= 0 && q.y() >= 0 && q.x() <= placed.page.width_cm && q.y() <= placed.page.height_cm)
          << labels[i].text << " off the page at " << q.transpose();
    }
    for (size_t j = 0; j < labels.size(); ++j) {
      if (j == i) continue;
      if (j > i) {
        EXPECT_FALSE(QuadsOverlap(box, labels[j].Box())) << labels[i].text << " over " << labels[j].text;
      }
      for (const auto& line : labels[j].lines)
        EXPECT_FALSE(SegmentHitsQuad(line[0], line[1], box)) << labels[i].text << " crossed by a line of " << labels[j].text;
    }
  }
}

TEST(FloorplanLabels, KeepTheThesisLabsNotchReadable) {
  const layout::FloorLayout lab = ThesisLab();
  ExpectLabelsClear(lab, "thesis lab");
  EXPECT_EQ(PlaceFloorplanLabels(lab).labels.size(), 8u + 2u + 2u);
}

TEST(FloorplanLabels, KeepHandMadeRectilinearRoomsReadable) {
  const std::vector<std::pair<std::string, layout::FloorLayout>> rooms = {
      {"U with a 60 cm slot",
       Room({{0, 0}, {400, 0}, {400, 300}, {230, 300}, {230, 100}, {170, 100}, {170, 300}, {0, 300}},
            {Door(0, 40, 90), Window(7, 30, 100), Window(3, 20, 40)})},
      {"L", Room({{0, 0}, {500, 0}, {500, 200}, {200, 200}, {200, 400}, {0, 400}}, {Door(3, 50, 90), Window(0, 300, 150)})},
      {"two narrow notches",
       Room({{0, 0}, {100, 0}, {100, 80}, {160, 80}, {160, 0}, {300, 0}, {300, 80}, {350, 80}, {350, 0}, {450, 0}, {450, 300}, {0, 300}},
            {Door(11, 20, 85), Window(10, 150, 120), Window(4, 20, 100)})},
      {"a 5 cm jog", Room({{0, 0}, {300, 0}, {300, 150}, {305, 150}, {305, 300}, {0, 300}}, {Door(4, 100, 80)})},
      {"the thesis lab turned", Room(ThesisLab().corners, ThesisLab().openings, 23.0)},
  };
  for (const auto& [name, room] : rooms) {
    ExpectLabelsClear(room, name);
    ExpectLabelsClear(Room(room.corners, room.openings, 7.0), name + ", turned 7 degrees");
  }
}

// The rooms the survey is tested on (sim::GenerateRoom with the surveyable options), 4 to 16 walls,
// with their doors and windows: every label finds a free place.
TEST(FloorplanLabels, KeepRoomsFromTheGeneratorReadable) {
  int rooms = 0;
  for (int walls = 4; walls <= 16; walls += 2) {
    for (unsigned seed = 1; seed <= 6; ++seed) {
      const Result<sim::Room> room = sim::GenerateRoom(seed, sim::SurveyableRoomOptions(walls));
      if (!room) continue;  // a seed without such a room (rare at 16 walls)
      std::vector<layout::OpeningEstimate> openings;
      for (const sim::Opening& o : room->openings)
        openings.push_back(o.type == sim::Opening::Type::kDoor ? Door(o.wall, o.offset_cm, o.width_cm)
                                                               : Window(o.wall, o.offset_cm, o.width_cm));
      const layout::FloorLayout l = Room(room->corners, openings);
      ExpectLabelsClear(l, room->name);
      for (const PlacedLabel& label : PlaceFloorplanLabels(l).labels) EXPECT_TRUE(label.clear) << room->name << ": " << label.text;
      ++rooms;
    }
  }
  EXPECT_GE(rooms, 40);
}

// Problem 2 of the old plan: an opening's label sat between its dimension line and its wall, where
// the line's end ticks crossed it. Every label lies on the side of its line away from its wall.
TEST(FloorplanLabels, PutEveryLabelOnTheSideOfItsLineAwayFromItsWall) {
  layout::FloorLayout l = ThesisLab();
  for (const PlacedLabel& label : PlaceFloorplanLabels(l).labels) {
    ASSERT_GE(label.lines.size(), 3u);
    const Eigen::Vector2d to_wall = label.lines[1][0] - label.lines[1][1];  // a tick runs from the wall to the line
    EXPECT_LT((label.center - label.lines[0][0]).dot(to_wall), 0.0) << label.text;
    // Its box touches nothing of its own line: it starts a text gap past it.
    const Quad box = label.Box();
    EXPECT_FALSE(SegmentHitsQuad(label.lines[0][0], label.lines[0][1], box)) << label.text;
  }
}

// The SVG itself, read back: each <text>'s box (estimated as the writer does, 0.6 font per
// character by one font, centred 0.35 em above its baseline) clear of the others and of the room's
// walls, and on the page. Fails for the old plan, whose notch labels crossed each other and the walls.
TEST(FloorplanSvg, DrawsTheThesisLabsLabelsApartOnThePage) {
  const std::string svg = FloorplanSvg(ThesisLab());
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, std::regex(R"re(viewBox="0 0 ([0-9.]+) ([0-9.]+)")re")));
  const double width = std::stod(m[1]), height = std::stod(m[2]);
  ASSERT_TRUE(std::regex_search(svg, m, std::regex(R"re(<polygon class="floor" points="([^"]*)")re")));
  std::vector<Eigen::Vector2d> walls;
  const std::string points = m[1];
  const std::regex point(R"re(([-0-9.]+),([-0-9.]+))re");
  for (auto it = std::sregex_iterator(points.begin(), points.end(), point); it != std::sregex_iterator(); ++it)
    walls.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
  ASSERT_EQ(walls.size(), 8u);
  const std::regex text(
      R"re(<text x="([-0-9.]+)" y="([-0-9.]+)" font-size="([0-9.]+)" text-anchor="middle" transform="rotate\(([-0-9.]+) [^)]*\)" dy="([-0-9.]+)(em)?">([^<]*)</text>)re");
  std::vector<std::pair<std::string, Quad>> boxes;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text); it != std::sregex_iterator(); ++it) {
    const std::smatch& t = *it;
    const double font = std::stod(t[3]), angle = std::stod(t[4]) * std::numbers::pi / 180.0;
    const double dy = std::stod(t[5]) * (t[6].matched ? font : 1.0);
    const std::string label = t[7];
    const double chars = static_cast<double>(std::count_if(label.begin(), label.end(), [](char ch) { return (ch & 0xC0) != 0x80; }));
    const Eigen::Vector2d across(-std::sin(angle), std::cos(angle));  // the text's "down", page frame
    const Eigen::Vector2d center = Eigen::Vector2d(std::stod(t[1]), std::stod(t[2])) + (dy - 0.35 * font) * across;
    boxes.emplace_back(label, geometry::OrientedRectangle(center, angle, 0.6 * font * chars, font));
  }
  ASSERT_EQ(boxes.size(), 12u);
  for (size_t i = 0; i < boxes.size(); ++i) {
    for (const Eigen::Vector2d& p : boxes[i].second)
      EXPECT_TRUE(p.x() >= 0 && p.y() >= 0 && p.x() <= width && p.y() <= height) << boxes[i].first << " off the page";
    for (size_t k = 0; k < walls.size(); ++k)
      EXPECT_FALSE(SegmentHitsQuad(walls[k], walls[(k + 1) % walls.size()], boxes[i].second)) << boxes[i].first << " on wall " << k;
    for (size_t j = i + 1; j < boxes.size(); ++j)
      EXPECT_FALSE(QuadsOverlap(boxes[i].second, boxes[j].second)) << boxes[i].first << " over " << boxes[j].first;
  }
}

TEST(FloorplanSvg, WritesAndRefusesBrokenLayouts) {
  io::testing::TempDir tmp;
  const std::string path = (tmp.path() / "plan.svg").string();
  ASSERT_TRUE(WriteFloorplanSvg(path, Box()));
  const auto text = io::ReadTextFile(path);
  ASSERT_TRUE(text);
  EXPECT_EQ(*text, FloorplanSvg(Box()));
  layout::FloorLayout bad = Box();
  bad.corners[2].x() = std::nan("");
  const auto refused = WriteFloorplanSvg((tmp.path() / "bad.svg").string(), bad);
  ASSERT_FALSE(refused);
  EXPECT_CONTAINS(refused.error(), "corners[2]");
}

}  // namespace
}  // namespace omnihouse::report
