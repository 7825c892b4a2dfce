// SPDX-License-Identifier: MIT
#include "omnihouse/report/report_html.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <spdlog/fmt/fmt.h>

#include "omnihouse/geometry/polygon.h"
#include "omnihouse/io/json_fields.h"
#include "omnihouse/report/floorplan_svg.h"

// TinyGLTF's base64 encoder (exported by Debian's libtinygltf; its header declares it only in the
// implementation part).
namespace tinygltf {
std::string base64_encode(unsigned char const* bytes, unsigned int len);
}

namespace omnihouse::report {
namespace {

using Eigen::Vector2d;
using layout::FloorLayout;
using layout::OpeningEstimate;

std::string Escape(std::string_view text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string Base64(std::string_view bytes) {
  return tinygltf::base64_encode(reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<unsigned int>(bytes.size()));
}

std::string Cm(double x) { return fmt::format("{:.1f}", x); }
std::string CmSigma(double x, const std::optional<double>& sigma) {
  return sigma ? fmt::format("{:.1f} ± {:.1f}", x, *sigma) : Cm(x);
}

// A colour per wall, cycling.
const char* WallColour(int k) {
  static constexpr std::array<const char*, 9> kColours = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                                          "#8c564b", "#e377c2", "#bcbd22", "#17becf"};
  return kColours[static_cast<size_t>(k) % kColours.size()];
}

std::string Table(const ReportTable& t, const std::string& id) {
  std::ostringstream s;
  s << "<table id=\"" << id << "\">";
  if (!t.caption.empty()) s << "<caption>" << Escape(t.caption) << "</caption>";
  if (std::any_of(t.header.begin(), t.header.end(), [](const std::string& h) { return !h.empty(); })) {
    s << "<thead><tr>";
    for (const std::string& h : t.header) s << "<th>" << Escape(h) << "</th>";
    s << "</tr></thead>";
  }
  s << "<tbody>";
  for (const auto& row : t.rows) {
    s << "<tr>";
    for (const std::string& cell : row) s << "<td>" << Escape(cell) << "</td>";
    s << "</tr>";
  }
  s << "</tbody></table>\n";
  return s.str();
}

ReportTable WallTable(const FloorLayout& l) {
  ReportTable t{"Walls (counter-clockwise from wall 1, the wall beside the start)", {"wall", "length cm", "points", "RMS cm"}, {}};
  for (size_t k = 0; k < l.walls.size(); ++k) {
    const layout::WallEstimate& w = l.walls[k];
    t.rows.push_back({std::to_string(k + 1), CmSigma(w.length_cm, w.sigma_cm), std::to_string(w.points), fmt::format("{:.2f}", w.rms_cm)});
  }
  return t;
}

ReportTable OpeningTable(const FloorLayout& l) {
  ReportTable t{"Doors and windows (offset from the wall's first corner)",
                {"", "type", "wall", "offset cm", "width cm", "bottom cm", "top cm"}, {}};
  for (size_t i = 0; i < l.openings.size(); ++i) {
    const OpeningEstimate& o = l.openings[i];
    const auto s = [&](double OpeningEstimate::Sigma::*field) -> std::optional<double> {
      if (!o.sigma) return std::nullopt;
      return (*o.sigma).*field;
    };
    t.rows.push_back({std::to_string(i + 1), o.type == OpeningEstimate::Type::kDoor ? "door" : "window", std::to_string(o.wall + 1),
                      CmSigma(o.offset_cm, s(&OpeningEstimate::Sigma::offset_cm)),
                      CmSigma(o.width_cm, s(&OpeningEstimate::Sigma::width_cm)),
                      CmSigma(o.bottom_cm, s(&OpeningEstimate::Sigma::bottom_cm)),
                      CmSigma(o.top_cm, s(&OpeningEstimate::Sigma::top_cm))});
  }
  return t;
}

ReportTable SummaryTable(const FloorLayout& l) {
  const int doors = layout::DoorCount(l);
  ReportTable t{"The room", {"", ""}, {}};
  t.rows.push_back({"floor area", fmt::format("{:.2f} m²", l.area_cm2 / 1e4)});
  t.rows.push_back({"perimeter", fmt::format("{:.1f} cm", l.perimeter_cm)});
  t.rows.push_back({"ceiling height", l.ceiling_height_cm ? CmSigma(*l.ceiling_height_cm, l.ceiling_sigma_cm) + " cm" : "not found"});
  t.rows.push_back({"mopboard height", l.mopboard_height_cm ? Cm(*l.mopboard_height_cm) + " cm" : "not found"});
  t.rows.push_back({"walls", std::to_string(l.walls.size())});
  t.rows.push_back({"doors, windows", fmt::format("{}, {}", doors, l.openings.size() - doors)});
  t.rows.push_back({"optimizer", l.optimizer});
  return t;
}

// Maps GCS cm to SVG pixels over a bounding box: turned by -turn (as the plan, walls square to the
// page), y up on the page.
struct Frame {
  double turn = 0, x0 = 0, y1 = 0, scale = 1;
  int width = 0, height = 0;
  Vector2d Turned(const Vector2d& p) const { return TurnedOntoPage(turn, p); }
  Vector2d At(const Vector2d& p) const {
    const Vector2d q = Turned(p);
    return {(q.x() - x0) * scale, (y1 - q.y()) * scale};
  }
  std::string P(const Vector2d& p) const {
    const Vector2d q = At(p);
    return fmt::format("{:.1f},{:.1f}", q.x(), q.y());
  }
};

Frame FrameOver(const std::vector<Vector2d>& points, double turn, int width_px) {
  Frame f;
  f.turn = turn;
  Vector2d lo = f.Turned(points.front()), hi = lo;
  for (const Vector2d& p : points) lo = lo.cwiseMin(f.Turned(p)), hi = hi.cwiseMax(f.Turned(p));
  const double margin = 30.0;
  lo -= Vector2d(margin, margin);
  hi += Vector2d(margin, margin);
  f.x0 = lo.x();
  f.y1 = hi.y();
  f.scale = width_px / std::max(1.0, hi.x() - lo.x());
  f.width = width_px;
  f.height = static_cast<int>(std::ceil((hi.y() - lo.y()) * f.scale));
  return f;
}

// Fig. 6.2-6.4: the path and its stops, every floor point coloured by its wall, the layout over them.
std::string EvidencePlot(const ReportInput& in, const WallResiduals& assigned) {
  std::vector<Vector2d> all = in.layout.corners;
  for (const geometry::Pose2& p : in.stops) all.push_back(p.translation);
  if (all.empty()) return "";
  const Frame f = FrameOver(all, FloorplanTurnRad(in.layout.corners), 760);
  std::ostringstream s;
  s << fmt::format("<svg id=\"evidence-path\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\">",
                   f.width, f.height, f.width, f.height);
  s << "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>";
  s << "<polygon fill=\"none\" stroke=\"#000\" stroke-width=\"0.6\" points=\"";
  for (const Vector2d& c : in.layout.corners) s << f.P(c) << " ";
  s << "\"/>";
  for (size_t i = 0; i < in.points.size(); ++i) {
    const int k = assigned.wall[i];
    const Vector2d q = f.At(in.points[i]);
    s << fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"1.4\" fill=\"{}\" fill-opacity=\"0.6\"/>", q.x(), q.y(),
                     k < 0 ? "#bbb" : WallColour(k));
  }
  if (!in.stops.empty()) {
    s << "<polyline fill=\"none\" stroke=\"#555\" stroke-width=\"0.8\" stroke-dasharray=\"3 2\" points=\"";
    for (const geometry::Pose2& p : in.stops) s << f.P(p.translation) << " ";
    s << "\"/>";
    for (const geometry::Pose2& p : in.stops)
      s << fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"2\" fill=\"#0645ad\"/>", f.At(p.translation).x(), f.At(p.translation).y());
    s << fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"5\" fill=\"none\" stroke=\"#d00\" stroke-width=\"2\"/>",
                     f.At(in.stops.front().translation).x(), f.At(in.stops.front().translation).y());
  }
  const int n = static_cast<int>(in.layout.corners.size());
  // Each wall's number just inside the room at its middle (left of the counter-clockwise walls),
  // clear of its points.
  for (int k = 0; k < n; ++k) {
    const Vector2d a = in.layout.corners[k], b = in.layout.corners[(k + 1) % n];
    const Vector2d d = (b - a).normalized();
    const Vector2d mid = f.At(0.5 * (a + b) + (16.0 / f.scale) * Vector2d(-d.y(), d.x()));
    s << fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"12\" fill=\"{}\" text-anchor=\"middle\" "
                     "dominant-baseline=\"middle\">{}</text>",
                     mid.x(), mid.y(), WallColour(k), k + 1);
  }
  s << "</svg>\n";
  return s.str();
}

// Each wall's points' distances from its line: one column per wall.
std::string ResidualPlot(const FloorLayout& l, const WallResiduals& assigned) {
  const int n = static_cast<int>(l.walls.size());
  if (n == 0) return "";
  double limit = 1.0;
  for (size_t i = 0; i < assigned.wall.size(); ++i)
    if (assigned.wall[i] >= 0) limit = std::max(limit, std::abs(assigned.residual_cm[i]));
  limit = std::ceil(std::min(limit, 12.0));
  const int column = 64, height = 220, left = 40;
  const int width = left + column * n + 10;
  const auto y = [&](double r) { return height / 2.0 - r / limit * (height / 2.0 - 10); };
  std::ostringstream s;
  s << fmt::format("<svg id=\"evidence-residuals\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\">", width, height + 20);
  s << "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>";
  for (const double r : {-limit, 0.0, limit})
    s << fmt::format("<line x1=\"{}\" x2=\"{}\" y1=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#ccc\"/><text x=\"2\" y=\"{:.1f}\" font-size=\"10\">{:+.0f} cm</text>",
                     left, width - 10, y(r), y(r), y(r) + 3, r);
  std::vector<int> seen(n, 0);
  for (size_t i = 0; i < assigned.wall.size(); ++i) {
    const int k = assigned.wall[i];
    if (k < 0) continue;
    const double jitter = (seen[k]++ * 7919 % 100) / 100.0;  // spread the dots across the column
    s << fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"1\" fill=\"{}\"/>", left + column * k + 5 + jitter * (column - 10),
                     y(std::clamp(assigned.residual_cm[i], -limit, limit)), WallColour(k));
  }
  for (int k = 0; k < n; ++k)
    s << fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"middle\">{} ({:.2f})</text>", left + column * k + column / 2,
                     height + 14, k + 1, l.walls[k].rms_cm);
  s << "</svg>\n";
  return s.str();
}

std::string ImageFigure(const ReportImage& image) {
  cv::Mat bgr;
  if (image.image.channels() == 1)
    cv::cvtColor(image.image, bgr, cv::COLOR_GRAY2BGR);
  else
    bgr = image.image.clone();
  for (const Vector2d& p : image.edge_px) cv::circle(bgr, {static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y()))}, 1, {0, 0, 255}, -1);
  for (const auto& outline : image.outlines_px) {
    std::vector<cv::Point> pts;
    for (const Vector2d& p : outline) pts.emplace_back(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
    if (pts.size() >= 2) cv::polylines(bgr, pts, false, {0, 220, 255}, 2);
  }
  std::vector<uchar> png;
  cv::imencode(".png", bgr, png);
  return fmt::format("<figure><img alt=\"{}\" src=\"data:image/png;base64,{}\"/><figcaption>{}</figcaption></figure>\n",
                     Escape(image.caption), Base64(std::string_view(reinterpret_cast<const char*>(png.data()), png.size())),
                     Escape(image.caption));
}

// The plan's own XML declaration cannot sit inside the page.
std::string InlineSvg(std::string_view svg) {
  const size_t start = svg.find("<svg");
  return start == std::string_view::npos ? std::string() : std::string(svg.substr(start));
}

constexpr std::string_view kStyle = R"(
body { font-family: system-ui, sans-serif; margin: 1.5em auto; max-width: 1100px; color: #222; }
h1 { margin-bottom: 0.1em; } .subtitle { color: #666; margin-top: 0; }
.unreliable { background: #fde8e8; border: 2px solid #c0392b; padding: 0.6em 1em; margin: 0.8em 0; }
.notes { background: #fdf6e3; border: 1px solid #c9a227; padding: 0.4em 1em; margin: 0.8em 0; }
section { margin: 2em 0; }
#view3d { width: 100%; height: 520px; border: 1px solid #ccc; background: #f2f2f2; }
#view3d-info { min-height: 1.5em; padding: 0.4em 0; color: #333; }
.buttons button { margin-right: 0.5em; padding: 0.3em 0.9em; }
table { border-collapse: collapse; margin: 0.8em 0; } caption { text-align: left; font-weight: bold; padding: 0.3em 0; }
th, td { border: 1px solid #ddd; padding: 0.25em 0.7em; text-align: right; } th { background: #f4f4f4; }
figure { display: inline-block; vertical-align: top; margin: 0.5em; max-width: calc(50% - 1.5em); }
figure img { width: 100%; height: auto; } figcaption { color: #555; font-size: 0.9em; }
@media print { .buttons, #view3d-info, .legend { display: none; } section { break-inside: avoid; } }
.plan svg { max-width: 100%; height: auto; border: 1px solid #eee; }
.legend { color: #555; font-size: 0.9em; }
)";

}  // namespace

WallResiduals AssignToWalls(const FloorLayout& layout, const std::vector<Vector2d>& points, double gate_cm) {
  WallResiduals out;
  const int n = static_cast<int>(layout.corners.size());
  for (const Vector2d& p : points) {
    int best = -1;
    double best_d = gate_cm, residual = 0.0;
    for (int k = 0; k < n; ++k) {
      const Vector2d a = layout.corners[k], b = layout.corners[(k + 1) % n];
      const Vector2d e = b - a;
      const double d = geometry::PointSegmentDistance(p, a, b);
      if (d <= best_d) {
        best_d = d;
        best = k;
        const Vector2d normal = Vector2d(-e.y(), e.x()).normalized();  // into the room (CCW)
        residual = (p - a).dot(normal);
      }
    }
    out.wall.push_back(best);
    out.residual_cm.push_back(residual);
  }
  return out;
}

std::string ReportHtml(const ReportInput& in) {
  const WallResiduals assigned = AssignToWalls(in.layout, in.points, 12.0);
  std::ostringstream s;
  s << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"/>"
    << "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data: blob:; "
       "style-src 'unsafe-inline'; script-src 'unsafe-inline'; connect-src data: blob:\"/>"
    << "<title>" << Escape(in.title) << " — omnihouse report</title><style>" << kStyle << "</style></head><body>\n";
  s << "<h1>" << Escape(in.title) << "</h1><p class=\"subtitle\">" << Escape(in.subtitle) << "</p>\n";
  if (!in.layout.problems.empty()) {
    // Issue 13 §6: a result that failed its self-checks says so before anything else.
    s << "<div class=\"unreliable\" id=\"unreliable\" role=\"alert\"><strong>Unreliable result.</strong> The layout "
         "failed its self-checks; check these measurements with a tape before using them:<ul>";
    for (const std::string& p : in.layout.problems) s << "<li>" << Escape(p) << "</li>";
    s << "</ul></div>\n";
  }
  if (!in.layout.notes.empty()) {
    s << "<div class=\"notes\" id=\"notes\"><strong>Notes.</strong><ul>";
    for (const std::string& n : in.layout.notes) s << "<li>" << Escape(n) << "</li>";
    s << "</ul></div>\n";
  }

  s << "<section id=\"model\"><h2>The room in 3-D</h2><div class=\"buttons\">"
    << "<button id=\"btn-perspective\">Perspective</button><button id=\"btn-top\">Top view</button>"
    << "<button id=\"btn-walk\">Walk around</button><button id=\"btn-ceiling\">Ceiling on/off</button></div>"
    << "<div id=\"view3d\"></div><div id=\"view3d-info\">Click a wall, a door or a window to see its dimensions.</div>"
    << "<p class=\"legend\">Drag to turn, right-drag to pan, scroll to zoom. Doors are green, windows yellow.</p></section>\n";

  s << "<section id=\"plan\"><h2>Floor plan</h2><div class=\"plan\">" << InlineSvg(in.floorplan_svg) << "</div>"
    << (in.floorplan_svg.find("class=\"truth\"") != std::string::npos
            ? "<p class=\"legend\">Dashed red: the room's true outline (simulation), placed by the best rigid fit.</p>"
            : "")
    << "</section>\n";
  s << "<section id=\"tables\"><h2>Measurements</h2>" << Table(SummaryTable(in.layout), "table-summary")
    << Table(WallTable(in.layout), "table-walls");
  if (!in.layout.openings.empty()) s << Table(OpeningTable(in.layout), "table-openings");
  s << "<p class=\"legend\">± is one standard deviation (1-σ).</p></section>\n";
  if (in.accuracy) s << "<section id=\"accuracy\"><h2>Accuracy against the room's truth</h2>" << Table(*in.accuracy, "table-accuracy") << "</section>\n";

  s << "<section id=\"evidence\"><h2>The evidence</h2>"
    << "<p class=\"legend\">The robot's path (dashed) and its stops (blue; the start circled red), every floor point of "
       "the mopboard it located, coloured by the wall it was fitted to (grey: none), and the fitted layout (black).</p>"
    << EvidencePlot(in, assigned)
    << "<p class=\"legend\">Each wall's points: their distance from the fitted wall, by wall (its RMS in cm in brackets).</p>"
    << ResidualPlot(in.layout, assigned);
  for (const ReportImage& image : in.images) s << ImageFigure(image);
  s << "</section>\n";
  if (!in.files.empty()) {
    s << "<section id=\"files\"><h2>Files</h2><p class=\"legend\">Beside this page, in its folder:</p><ul>";
    for (const auto& [path, what] : in.files)
      s << "<li><a href=\"" << Escape(path) << "\">" << Escape(path) << "</a>: " << Escape(what) << "</li>";
    s << "</ul></section>\n";
  }

  // The model and the layout for the viewer, then the viewer itself.
  s << "<script id=\"omnihouse-layout\" type=\"application/json\">" << in.layout_json << "</script>\n";
  s << "<script id=\"omnihouse-glb\" type=\"text/plain\">" << Base64(in.house_glb) << "</script>\n";
  s << "<script>" << in.viewer_script << "</script>\n</body></html>\n";
  return s.str();
}

Result<bool> WriteReportHtml(const std::string& path, const ReportInput& in) {
  if (const std::string e = io::WriteTextFile(path, ReportHtml(in)); !e.empty()) return Result<bool>::Error(e);
  return true;
}

}  // namespace omnihouse::report
