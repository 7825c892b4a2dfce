// SPDX-License-Identifier: MIT
#include "omnihouse/io/floorplan_svg.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

#include <spdlog/fmt/fmt.h>

#include "omnihouse/io/json_fields.h"

namespace omnihouse::io {
namespace {

using Eigen::Vector2d;

// The page's coordinates: the GCS turned by -turn (so that the walls are square to the page),
// then y flipped so that it points up the page.
struct Page {
  double turn = 0.0;
  double min_x = 0.0, max_y = 0.0, margin = 0.0;
  Vector2d Turned(const Vector2d& p) const {
    const double c = std::cos(turn), s = std::sin(turn);
    return {c * p.x() + s * p.y(), -s * p.x() + c * p.y()};
  }
  Vector2d operator()(const Vector2d& p) const {
    const Vector2d q = Turned(p);
    return {q.x() - min_x + margin, max_y - q.y() + margin};
  }
};

std::string Label(double length_cm, const std::optional<double>& sigma_cm) {
  return sigma_cm ? fmt::format("{:.1f} ± {:.1f} cm", length_cm, *sigma_cm) : fmt::format("{:.1f} cm", length_cm);
}

// A dimension: a line parallel to a-b, `offset` outside it (to the right of a->b, outside a
// counter-clockwise room), with end ticks and the label at its middle, turned along it.
void Dimension(std::ostringstream& svg, const Page& page, const Vector2d& a, const Vector2d& b, double offset,
               const std::string& label, double font, const char* css_class) {
  const Vector2d d = (b - a).normalized(), out(d.y(), -d.x());
  const Vector2d pa = page(a + offset * out), pb = page(b + offset * out);
  const Vector2d ta = page(a + (offset - 8) * out), tb = page(b + (offset - 8) * out);
  svg << fmt::format(R"(  <g class="{}"><line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}"/>)", css_class, pa.x(), pa.y(), pb.x(), pb.y());
  svg << fmt::format(R"(<line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}"/><line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}"/>)",
                     ta.x(), ta.y(), pa.x(), pa.y(), tb.x(), tb.y(), pb.x(), pb.y());
  const Vector2d mid = 0.5 * (pa + pb);
  double angle = std::atan2(pb.y() - pa.y(), pb.x() - pa.x()) * 180.0 / std::numbers::pi;
  if (angle > 90.0) angle -= 180.0;  // keep the text upright
  if (angle < -90.0) angle += 180.0;
  svg << fmt::format(R"svg(<text x="{:.1f}" y="{:.1f}" font-size="{:.1f}" text-anchor="middle" transform="rotate({:.1f} {:.1f} {:.1f})" dy="-3">{}</text></g>)svg",
                     mid.x(), mid.y(), font, angle, mid.x(), mid.y(), label)
      << "\n";
}

}  // namespace

std::string FloorplanOptions::Check() const {
  if (!(margin_cm >= 0 && dimension_offset_cm > 0 && font_cm > 0)) return "need margin_cm >= 0, dimension_offset_cm > 0, font_cm > 0";
  return "";
}

std::string FloorplanSvg(const layout::FloorLayout& layout, const FloorplanOptions& o) {
  const auto& c = layout.corners;
  Page page;
  // Wall 0's direction modulo 90 degrees, in [-45, 45): the plan's walls come out square to the page.
  const Vector2d d0 = c[1 % c.size()] - c[0];
  const double quarter = std::numbers::pi / 2;
  const double angle = std::atan2(d0.y(), d0.x());
  page.turn = angle - quarter * std::floor((angle + quarter / 2) / quarter);
  double min_x = page.Turned(c[0]).x(), max_x = min_x, min_y = page.Turned(c[0]).y(), max_y = min_y;
  for (const Vector2d& corner : c) {
    const Vector2d p = page.Turned(corner);
    min_x = std::min(min_x, p.x()), max_x = std::max(max_x, p.x());
    min_y = std::min(min_y, p.y()), max_y = std::max(max_y, p.y());
  }
  page.min_x = min_x;
  page.max_y = max_y;
  page.margin = o.margin_cm;
  const double width = max_x - min_x + 2 * o.margin_cm, height = max_y - min_y + 2 * o.margin_cm;
  std::ostringstream svg;
  svg << fmt::format(R"(<svg xmlns="http://www.w3.org/2000/svg" width="{0:.0f}" height="{1:.0f}" viewBox="0 0 {0:.1f} {1:.1f}">)", width, height)
      << "\n  <title>omnihouse floor plan (1 unit = 1 cm)</title>\n"
      << "  <style>.floor{fill:#f4f1ea;stroke:#222;stroke-width:3}.dim line{stroke:#555;stroke-width:1}"
         ".dim text,.opening text{fill:#222;font-family:sans-serif}.door line{stroke:#2e9e44;stroke-width:7}"
         ".window line{stroke:#e0b400;stroke-width:7}.truth{fill:none;stroke:#c00;stroke-width:1.5;stroke-dasharray:8 5}</style>\n";
  svg << "  <polygon class=\"floor\" points=\"";
  for (const Vector2d& p : c) {
    const Vector2d q = page(p);
    svg << fmt::format("{:.1f},{:.1f} ", q.x(), q.y());
  }
  svg << "\"/>\n";
  const int n = static_cast<int>(c.size());
  for (int k = 0; k < n && k < static_cast<int>(layout.walls.size()); ++k)
    Dimension(svg, page, c[k], c[(k + 1) % n], o.dimension_offset_cm,
              Label(layout.walls[k].length_cm, layout.walls[k].sigma_cm), o.font_cm, "dim");
  for (const layout::OpeningEstimate& w : layout.openings) {
    if (w.wall < 0 || w.wall >= n) continue;
    const Vector2d a = c[w.wall], d = (c[(w.wall + 1) % n] - a).normalized();
    const Vector2d s = a + w.offset_cm * d, e = a + (w.offset_cm + w.width_cm) * d;
    const bool door = w.type == layout::OpeningEstimate::Type::kDoor;
    const Vector2d ps = page(s), pe = page(e);
    svg << fmt::format(R"(  <g class="{}"><line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}"/></g>)", door ? "door" : "window",
                       ps.x(), ps.y(), pe.x(), pe.y())
        << "\n";
    // Inside the room: the offset from corner k to the near edge, and farther in (so that the two
    // labels do not overlap) the width and the heights (each ± its sigma when the detector gives one).
    const std::optional<double> width_sigma = w.sigma ? std::optional(w.sigma->width_cm) : std::nullopt;
    const std::optional<double> offset_sigma = w.sigma ? std::optional(w.sigma->offset_cm) : std::nullopt;
    Dimension(svg, page, e, s, o.dimension_offset_cm * 1.1,
              fmt::format("{} {}, {:.0f}-{:.0f} cm high", door ? "door" : "window", Label(w.width_cm, width_sigma), w.bottom_cm, w.top_cm),
              o.font_cm * 0.8, "dim opening");
    if (w.offset_cm >= 0.05) {  // an opening in its corner (offset 0.0) needs none
      Dimension(svg, page, s, a, o.dimension_offset_cm * 0.5, Label(w.offset_cm, offset_sigma), o.font_cm * 0.8, "dim opening-offset");
    }
  }
  if (o.truth_outline.size() >= 3) {
    svg << "  <polygon class=\"truth\" points=\"";
    for (const Vector2d& p : o.truth_outline) {
      const Vector2d q = page(p);
      svg << fmt::format("{:.1f},{:.1f} ", q.x(), q.y());
    }
    svg << "\"><title>the room's true outline</title></polygon>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

Result<bool> WriteFloorplanSvg(const std::string& path, const layout::FloorLayout& layout, const FloorplanOptions& options) {
  if (const std::string e = options.Check(); !e.empty()) return Result<bool>::Error("cannot write " + path + ": " + e);
  if (layout.corners.size() < 3) return Result<bool>::Error("cannot write " + path + ": corners: expected at least 3");
  for (size_t k = 0; k < layout.corners.size(); ++k)
    if (!layout.corners[k].allFinite())
      return Result<bool>::Error(fmt::format("cannot write {}: corners[{}]: expected finite coordinates", path, k));
  if (const std::string e = WriteTextFile(path, FloorplanSvg(layout, options)); !e.empty()) return Result<bool>::Error(e);
  return true;
}

}  // namespace omnihouse::io
