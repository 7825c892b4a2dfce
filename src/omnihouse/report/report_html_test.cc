// SPDX-License-Identifier: MIT
#include "omnihouse/report/report_html.h"

#include <string>

#include <gtest/gtest.h>

namespace omnihouse::report {
namespace {

layout::FloorLayout Box() {
  layout::FloorLayout l;
  l.corners = {{0, 0}, {400, 0}, {400, 300}, {0, 300}};
  for (const double length : {400.0, 300.0, 400.0, 300.0}) l.walls.push_back({length, 0.4, 500, 0.3});
  l.ceiling_height_cm = 251.2;
  l.ceiling_sigma_cm = 0.7;
  l.mopboard_height_cm = 8.0;
  layout::OpeningEstimate door;
  door.type = layout::OpeningEstimate::Type::kDoor;
  door.wall = 2;
  door.offset_cm = 60.25;
  door.width_cm = 85.5;
  door.top_cm = 204.4;
  door.sigma = layout::OpeningEstimate::Sigma{0.6, 0.8, 0.0, 1.2};
  l.openings.push_back(door);
  l.perimeter_cm = 1400;
  l.area_cm2 = 120000;
  l.optimizer = "joint";
  return l;
}

TEST(ReportHtml, HoldsTheViewersContractTheTablesAndTheModel) {
  ReportInput in;
  in.title = "box <test>";
  in.layout = Box();
  in.layout_json = R"({"format": "omnihouse.layout/1"})";
  in.house_glb = std::string("glTF\x02\x00\x00\x00", 8);
  in.floorplan_svg = "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"><text>400.0</text></svg>";
  in.viewer_script = "window.viewerLoaded = true;";
  in.stops = {geometry::Pose2{{100, 50}, 0.0}, geometry::Pose2{{200, 50}, 0.0}};
  in.points = {{150, 0.5}, {250, -0.4}, {399.2, 150}, {200, 150}};
  ReportTable accuracy{"truth", {"", "real"}, {{"wall 1", "400.0 cm"}}};
  in.accuracy = accuracy;
  const std::string html = ReportHtml(in);
  for (const char* id : {"id=\"view3d\"", "id=\"view3d-info\"", "id=\"btn-perspective\"", "id=\"btn-top\"", "id=\"btn-walk\"",
                         "id=\"btn-ceiling\"", "<script id=\"omnihouse-layout\" type=\"application/json\">",
                         "<script id=\"omnihouse-glb\" type=\"text/plain\">", "id=\"table-walls\"", "id=\"table-openings\"",
                         "id=\"table-accuracy\"", "id=\"evidence-path\"", "id=\"evidence-residuals\""})
    EXPECT_NE(html.find(id), std::string::npos) << id;
  EXPECT_NE(html.find("<title>box &lt;test&gt; — omnihouse report</title>"), std::string::npos);
  EXPECT_NE(html.find("Z2xURgIAAAA="), std::string::npos);  // the glb's 8 bytes in base64
  EXPECT_NE(html.find("<script>window.viewerLoaded = true;</script>"), std::string::npos);
  EXPECT_EQ(html.find("<?xml"), std::string::npos);  // the plan inlined without its declaration
  EXPECT_NE(html.find("<text>400.0</text>"), std::string::npos);
  EXPECT_NE(html.find("default-src 'none'"), std::string::npos);  // nothing may leave the page
  // The numbers a house agent reads.
  for (const char* cell : {"<td>400.0 ± 0.4</td>", "<td>60.2 ± 0.6</td>", "<td>85.5 ± 0.8</td>", "<td>204.4 ± 1.2</td>",
                           "<td>251.2 ± 0.7 cm</td>", "<td>12.00 m²</td>", "<td>1400.0 cm</td>", "<td>door</td>"})
    EXPECT_NE(html.find(cell), std::string::npos) << cell;
}

TEST(ReportHtml, NoOpeningsTableWithoutOpeningsAndNoAccuracyWithoutTruth) {
  ReportInput in;
  in.layout = Box();
  in.layout.openings.clear();
  in.floorplan_svg = "<svg></svg>";
  const std::string html = ReportHtml(in);
  EXPECT_EQ(html.find("id=\"table-openings\""), std::string::npos);
  EXPECT_EQ(html.find("id=\"table-accuracy\""), std::string::npos);
}

// Issue 13 §6: a layout that failed its self-checks opens with a banner naming each problem; a
// reliable one has none.
TEST(ReportHtml, AnUnreliableLayoutOpensWithABanner) {
  ReportInput in;
  in.layout = Box();
  in.floorplan_svg = "<svg></svg>";
  EXPECT_EQ(ReportHtml(in).find("id=\"unreliable\""), std::string::npos);
  in.layout.problems = {"wall 1: seen along 7 % of its 300 cm (at least 25 %): its length is guessed", "a <b>"};
  const std::string html = ReportHtml(in);
  const size_t banner = html.find("<div class=\"unreliable\" id=\"unreliable\" role=\"alert\">");
  ASSERT_NE(banner, std::string::npos);
  EXPECT_LT(banner, html.find("id=\"view3d\""));  // before the model and the tables
  EXPECT_NE(html.find("<li>wall 1: seen along 7 % of its 300 cm (at least 25 %): its length is guessed</li>"), std::string::npos);
  EXPECT_NE(html.find("<li>a &lt;b&gt;</li>"), std::string::npos);
}

// Issue 13 §4: where the walls overrode the odometry the report says so, escaped, and the result
// is not marked unreliable for it.
TEST(ReportHtml, NotesAreListedWithoutTheBanner) {
  ReportInput in;
  in.layout = Box();
  in.floorplan_svg = "<svg></svg>";
  EXPECT_EQ(ReportHtml(in).find("id=\"notes\""), std::string::npos);
  in.layout.notes = {"cycle 4 to 5: the walls put the robot 15.0 cm & +0.1 deg away from its odometry"};
  const std::string html = ReportHtml(in);
  EXPECT_NE(html.find("<div class=\"notes\" id=\"notes\">"), std::string::npos);
  EXPECT_NE(html.find("<li>cycle 4 to 5: the walls put the robot 15.0 cm &amp; +0.1 deg away from its odometry</li>"),
            std::string::npos);
  EXPECT_EQ(html.find("id=\"unreliable\""), std::string::npos);
}

TEST(ReportHtml, LinksTheFilesBesideItByRelativePath) {
  ReportInput in;
  in.layout = Box();
  in.floorplan_svg = "<svg></svg>";
  EXPECT_EQ(ReportHtml(in).find("id=\"files\""), std::string::npos);  // none given, no section
  in.files = {{"house.obj", "the model for CAD tools"}, {"a&b.json", "escaped"}};
  const std::string html = ReportHtml(in);
  EXPECT_NE(html.find("<a href=\"house.obj\">house.obj</a>: the model for CAD tools"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"a&amp;b.json\">a&amp;b.json</a>: escaped"), std::string::npos);
}

TEST(AssignToWalls, NearestWallWithinTheGateAndTheSignedResidual) {
  const WallResiduals r = AssignToWalls(Box(), {{150, 0.5}, {250, -0.4}, {399.2, 150}, {200, 150}, {3, 2}}, 12.0);
  ASSERT_EQ(r.wall.size(), 5u);
  EXPECT_EQ(r.wall[0], 0);
  EXPECT_DOUBLE_EQ(r.residual_cm[0], 0.5);   // into the room
  EXPECT_EQ(r.wall[1], 0);
  EXPECT_DOUBLE_EQ(r.residual_cm[1], -0.4);  // behind the wall
  EXPECT_EQ(r.wall[2], 1);
  EXPECT_NEAR(r.residual_cm[2], 0.8, 1e-12);
  EXPECT_EQ(r.wall[3], -1);                  // the middle of the room: no wall within 12 cm
  EXPECT_EQ(r.wall[4], 0);                   // 2 cm from wall 0, 3 cm from wall 3
  EXPECT_DOUBLE_EQ(r.residual_cm[4], 2.0);
}

}  // namespace
}  // namespace omnihouse::report
