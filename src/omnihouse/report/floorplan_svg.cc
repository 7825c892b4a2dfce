// SPDX-License-Identifier: MIT
#include "omnihouse/report/floorplan_svg.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <utility>

#include <Eigen/Geometry>

#include <spdlog/fmt/fmt.h>

#include "omnihouse/geometry/polygon.h"
#include "omnihouse/io/json_fields.h"

namespace omnihouse::report {
namespace {

using Eigen::Vector2d;
using Segment = std::array<Vector2d, 2>;

constexpr double kTickCm = 8.0;          // a dimension's end ticks at its usual offset
constexpr double kTextGapCm = 3.0;       // between a dimension line and its label
constexpr double kClearanceCm = 1.5;     // a label's least distance from anything not its own
constexpr double kExtensionGapCm = 5.0;  // between a wall and the extension lines of a dimension moved farther out
constexpr double kPagePadCm = 10.0;      // around the labels, where they reach past the margin
constexpr double kCharEm = 0.6;          // estimated width of a character of the sans-serif font
constexpr double kBaselineEm = 0.35;     // baseline below a text's middle: centres the digits on the box

std::string Label(double length_cm, const std::optional<double>& sigma_cm) {
  return sigma_cm ? fmt::format("{:.1f} ± {:.1f} cm", length_cm, *sigma_cm) : fmt::format("{:.1f} cm", length_cm);
}

int CodePoints(const std::string& utf8) {
  return static_cast<int>(std::count_if(utf8.begin(), utf8.end(), [](char ch) { return (ch & 0xC0) != 0x80; }));
}

Vector2d NormalizedOr(const Vector2d& v, const Vector2d& fallback) {
  const double n = v.norm();
  return n > 1e-9 ? Vector2d(v / n) : fallback;
}

// The room's walls as segments, wall k from corner k to corner k + 1.
std::vector<Segment> Walls(const std::vector<Vector2d>& corners) {
  std::vector<Segment> walls;
  for (size_t k = 0; k < corners.size(); ++k) walls.push_back({corners[k], corners[(k + 1) % corners.size()]});
  return walls;
}

// What one dimension measures, before it is placed.
struct DimensionRequest {
  Vector2d a, b;           // the measured ends, on the wall, in the order the line is drawn
  Vector2d out;            // unit normal of the wall, out of the room
  double home_side = 1.0;  // +1: usually outside the room (walls), -1: inside (openings)
  double offset_cm = 0.0;  // the line's usual distance from the wall
  double tier_cm = 0.0;    // how much farther out each next tier runs
  bool mirror_first = false;  // try the other side of the wall before the tiers (walls: inside the room)
  PlacedLabel label;       // text, class, font and box size; placing fills in the rest
};

// The dimension at distance `offset` on `side` (+1 outside the room) of its wall, its label slid
// `shift` along the line from the line's middle, on the line's side away from the wall.
PlacedLabel AtPlace(const DimensionRequest& r, double side, double offset, double shift) {
  PlacedLabel l = r.label;
  const Vector2d away = side * r.out;
  const Vector2d d = NormalizedOr(r.b - r.a, Vector2d(-away.y(), away.x()));
  const double length = (r.b - r.a).norm();
  const Vector2d la = r.a + offset * away, lb = r.b + offset * away;
  // Farther out than usual, the ticks become extension lines back to the wall (else which points a
  // far line measures would be unclear).
  const double tick = offset > r.offset_cm + 1e-6 ? std::max(kTickCm, offset - kExtensionGapCm) : std::min(kTickCm, offset);
  l.lines = {{la, lb}, {la - tick * away, la}, {lb - tick * away, lb}};
  l.direction_rad = std::atan2(d.y(), d.x());
  const double along = 0.5 * length + shift;  // the label's middle, from la
  l.center = la + along * d + (kTextGapCm + 0.5 * l.height_cm) * away;
  // A label slid along its line to make room reads as a leader: where it reaches past an end, the
  // line runs out under it. A centred one longer than its line stays without (a line longer than
  // the ticks would read as a larger span: a 90 cm door drawn as 3 m).
  if (shift != 0.0) {
    const double lo = along - 0.5 * l.length_cm, hi = along + 0.5 * l.length_cm;
    if (lo < 0) l.lines.push_back({la, la + lo * d});
    if (hi > length) l.lines.push_back({lb, la + hi * d});
  }
  return l;
}

// p in the frame of l's box: its centre at the origin, x along the label.
Vector2d InBoxFrame(const PlacedLabel& l, const Vector2d& p) {
  const Vector2d u(std::cos(l.direction_rad), std::sin(l.direction_rad)), q = p - l.center;
  return {q.dot(u), q.x() * -u.y() + q.y() * u.x()};
}

double BoxSegmentClearance(const PlacedLabel& l, const Segment& s) {
  return geometry::RectangleSegmentClearance(Vector2d(0.5 * l.length_cm, 0.5 * l.height_cm), InBoxFrame(l, s[0]),
                                             InBoxFrame(l, s[1]));
}

// Whether p's box comes within `gap` of q's (either one's edges near or in the other covers
// containment too).
bool BoxesNear(const PlacedLabel& p, const PlacedLabel& q, double gap) {
  for (const auto& [from, to] : {std::pair(&p, &q), std::pair(&q, &p)}) {
    const auto box = to->Box();
    for (int k = 0; k < 4; ++k)
      if (BoxSegmentClearance(*from, {box[k], box[(k + 1) % 4]}) < gap) return true;
  }
  return false;
}

// The segment less `cut` at each end: lines that meet at an end (a dimension's end on the next
// wall) do not count as crossing.
Segment Trimmed(const Segment& s, double cut) {
  const Vector2d d = s[1] - s[0];
  const double n = d.norm();
  if (n <= 2 * cut) return {s[0] + 0.5 * d, s[0] + 0.5 * d};
  return {s[0] + (cut / n) * d, s[1] - (cut / n) * d};
}

// A crossing well clear of both segments' ends: a tick or extension line along the next wall (which
// the layout's rounding leaves a hair off it) touches that wall rather than crossing it.
bool Cross(const Segment& s, const Segment& t) {
  const Segment a = Trimmed(s, 0.5), b = Trimmed(t, 0.5);
  if (!geometry::SegmentsProperlyCross(a[0], a[1], b[0], b[1])) return false;
  constexpr double kTouchCm = 0.25;
  return geometry::PointSegmentDistance(a[0], b[0], b[1]) > kTouchCm && geometry::PointSegmentDistance(a[1], b[0], b[1]) > kTouchCm &&
         geometry::PointSegmentDistance(b[0], a[0], a[1]) > kTouchCm && geometry::PointSegmentDistance(b[1], a[0], a[1]) > kTouchCm;
}

// Two parallel dimension lines side by side nearer than `apart_cm` (room for a label between them)
// leave no telling which label is whose; meeting end to end, as a chain of dimensions does, is fine.
bool RunAlong(const Segment& s, const Segment& t, double apart_cm) {
  const double length = (s[1] - s[0]).norm();
  if (length < 1e-9) return false;
  const Vector2d u = (s[1] - s[0]) / length, v = t[1] - t[0];
  if (std::abs(u.x() * v.y() - u.y() * v.x()) > 0.1 * v.norm()) return false;  // more than ~6 degrees apart
  const double p0 = (t[0] - s[0]).dot(u), p1 = (t[1] - s[0]).dot(u);
  const double side_by_side = std::min(length, std::max(p0, p1)) - std::max(0.0, std::min(p0, p1));
  const Vector2d m = 0.5 * (t[0] + t[1]) - s[0];
  return side_by_side > 1.0 && std::abs(u.x() * m.y() - u.y() * m.x()) < apart_cm;  // t's middle from s's line
}

// The dimension line and its run-outs (not the ticks or extension lines), by index into `lines`.
bool IsDimensionLine(size_t k) { return k == 0 || k >= 3; }

// Whether a line of a candidate crosses a wall or a placed line, or comes too near a placed label.
// `font_cm` > 0 for a dimension line (its label's font), 0 for a tick or extension line.
bool LineCollides(const Segment& line, double font_cm, const std::vector<const PlacedLabel*>& placed,
                  const std::vector<Segment>& walls) {
  for (const Segment& w : walls)
    if (Cross(line, w)) return true;
  for (const PlacedLabel* p : placed) {
    if (BoxSegmentClearance(*p, line) < kClearanceCm) return true;
    for (size_t k = 0; k < p->lines.size(); ++k) {
      if (Cross(line, p->lines[k])) return true;
      if (font_cm > 0 && IsDimensionLine(k) && RunAlong(line, p->lines[k], std::max(font_cm, p->font_cm) + kTextGapCm))
        return true;
    }
  }
  return false;
}

// Whether candidate c's box or lines come too near the walls or anything placed.
bool Collides(const PlacedLabel& c, const std::vector<const PlacedLabel*>& placed, const std::vector<Segment>& walls) {
  for (const Segment& w : walls)
    if (BoxSegmentClearance(c, w) < kClearanceCm) return true;
  for (const PlacedLabel* p : placed) {
    if (BoxesNear(c, *p, kClearanceCm)) return true;
    for (const Segment& theirs : p->lines)
      if (BoxSegmentClearance(c, theirs) < kClearanceCm) return true;
  }
  for (size_t k = 0; k < c.lines.size(); ++k)
    if (LineCollides(c.lines[k], IsDimensionLine(k) ? c.font_cm : 0.0, placed, walls)) return true;
  return false;
}

// A dimension moved farther out draws extension lines back to its wall; where one would run into
// something placed, it stops short of it (2 cm steps, never shorter than a tick).
void ShortenExtensions(PlacedLabel& c, const std::vector<const PlacedLabel*>& placed, const std::vector<Segment>& walls) {
  for (const int k : {1, 2}) {
    Segment& line = c.lines[k];  // from the wall's side to the dimension line
    for (double length = (line[1] - line[0]).norm(); length > kTickCm && LineCollides(line, 0.0, placed, walls);) {
      length = std::max(kTickCm, length - 2.0);
      line[0] = line[1] + length * (line[0] - line[1]).normalized();
    }
  }
}

// Slides along a line in order of distance from its middle, by `step`, up to and including `limit`.
std::vector<double> Shifts(double step, double limit) {
  std::vector<double> shifts = {0.0};
  double s = step;
  for (; s < limit - 1e-9; s += step) shifts.insert(shifts.end(), {s, -s});
  if (limit > 1e-9) shifts.insert(shifts.end(), {limit, -limit});
  return shifts;
}

// The first free place of r: first its usual side and offset, the other side (walls), and a few
// tiers out, each slid no farther than keeps the label over its line (or the line under its
// label); then any tier on either side, slid until the label just touches the line's end. Taken
// by the usual place when nothing is free, which a large enough tier always is.
PlacedLabel Place(const DimensionRequest& r, const std::vector<const PlacedLabel*>& placed,
                  const std::vector<Segment>& walls, int max_tiers) {
  const double length = (r.b - r.a).norm(), step = 0.5 * r.label.font_cm;
  std::vector<std::pair<double, double>> near;  // (side, offset)
  near.push_back({r.home_side, r.offset_cm});
  if (r.mirror_first) near.push_back({-r.home_side, r.offset_cm});
  for (int k = 1; k <= 4; ++k) near.push_back({r.home_side, r.offset_cm + k * r.tier_cm});
  for (const auto& [side, offset] : near)
    for (const double shift : Shifts(step, 0.5 * std::max(length, r.label.length_cm))) {
      PlacedLabel c = AtPlace(r, side, offset, shift);
      ShortenExtensions(c, placed, walls);
      if (!Collides(c, placed, walls)) return c;
    }
  for (int k = 0; k <= max_tiers; ++k)
    for (const double side : {r.home_side, -r.home_side})
      for (const double shift : Shifts(step, 0.5 * (length + r.label.length_cm))) {
        PlacedLabel c = AtPlace(r, side, r.offset_cm + k * r.tier_cm, shift);
        ShortenExtensions(c, placed, walls);
        if (!Collides(c, placed, walls)) return c;
      }
  PlacedLabel fallback = AtPlace(r, r.home_side, r.offset_cm, 0.0);
  fallback.clear = false;
  return fallback;
}

PlacedLabel Unplaced(std::string text, const char* css_class, double font_cm) {
  PlacedLabel l;
  l.length_cm = kCharEm * font_cm * CodePoints(text);
  l.height_cm = font_cm;
  l.text = std::move(text);
  l.css_class = css_class;
  l.font_cm = font_cm;
  return l;
}

// Every dimension of the plan in drawing order: the walls', then per opening its width's and its
// offset's. The room's outward normals follow its orientation (counter-clockwise as layout.json,
// but a clockwise one is drawn the same).
std::vector<DimensionRequest> DimensionRequests(const layout::FloorLayout& layout, const FloorplanOptions& o) {
  const auto& c = layout.corners;
  const int n = static_cast<int>(c.size());
  const double orientation = geometry::SignedArea(c) >= 0 ? 1.0 : -1.0;
  const auto out_of = [&](int k) {
    const Vector2d d = NormalizedOr(c[(k + 1) % n] - c[k], Vector2d(1, 0));
    return Vector2d(orientation * d.y(), -orientation * d.x());
  };
  std::vector<DimensionRequest> requests;
  for (int k = 0; k < n && k < static_cast<int>(layout.walls.size()); ++k)
    requests.push_back({c[k], c[(k + 1) % n], out_of(k), 1.0, o.dimension_offset_cm, 1.5 * o.font_cm + kTextGapCm, true,
                        Unplaced(Label(layout.walls[k].length_cm, layout.walls[k].sigma_cm), "dim", o.font_cm)});
  // Inside the room: the offset from corner k to the near edge, and farther in (clear of the offset's
  // label and the width's ticks) the width and the heights (each ± its sigma when the detector gives one).
  const double font = 0.8 * o.font_cm, near_cm = 0.5 * o.dimension_offset_cm;
  const double far_cm = near_cm + font + kTextGapCm + kTickCm + 2 * kClearanceCm;
  for (const layout::OpeningEstimate& w : layout.openings) {
    if (w.wall < 0 || w.wall >= n) continue;
    const Vector2d a = c[w.wall], d = NormalizedOr(c[(w.wall + 1) % n] - a, Vector2d(1, 0));
    const Vector2d s = a + w.offset_cm * d, e = a + (w.offset_cm + w.width_cm) * d;
    const bool door = w.type == layout::OpeningEstimate::Type::kDoor;
    std::optional<double> width_sigma, offset_sigma;
    if (w.sigma) width_sigma = w.sigma->width_cm, offset_sigma = w.sigma->offset_cm;
    requests.push_back({e, s, out_of(w.wall), -1.0, far_cm, 1.5 * font + kTextGapCm, false,
                        Unplaced(fmt::format("{} {}, {:.0f}-{:.0f} cm high", door ? "door" : "window",
                                             Label(w.width_cm, width_sigma), w.bottom_cm, w.top_cm),
                                 "dim opening", font)});
    if (w.offset_cm >= 0.05)  // an opening in its corner (offset 0.0) needs none
      requests.push_back({s, a, out_of(w.wall), -1.0, near_cm, 1.5 * font + kTextGapCm, false,
                          Unplaced(Label(w.offset_cm, offset_sigma), "dim opening-offset", font)});
  }
  return requests;
}

// The page around the room (with the margin), everything placed (with a pad) and the true outline.
FloorplanPage PageAround(const layout::FloorLayout& layout, const std::vector<PlacedLabel>& labels,
                         const FloorplanOptions& o) {
  FloorplanPage page;
  page.turn_rad = FloorplanTurnRad(layout.corners);
  Eigen::AlignedBox2d room, all;
  for (const Vector2d& p : layout.corners) room.extend(TurnedOntoPage(page.turn_rad, p));
  all.extend(room.min() - Vector2d::Constant(o.margin_cm));
  all.extend(room.max() + Vector2d::Constant(o.margin_cm));
  const auto extend_padded = [&](const Vector2d& p) {
    const Vector2d q = TurnedOntoPage(page.turn_rad, p);
    all.extend(q - Vector2d::Constant(kPagePadCm));
    all.extend(q + Vector2d::Constant(kPagePadCm));
  };
  for (const PlacedLabel& l : labels) {
    for (const Vector2d& p : l.Box()) extend_padded(p);
    for (const Segment& s : l.lines) extend_padded(s[0]), extend_padded(s[1]);
  }
  for (const Vector2d& p : o.truth_outline) all.extend(TurnedOntoPage(page.turn_rad, p));
  page.left_cm = all.min().x();
  page.top_cm = all.max().y();
  page.width_cm = all.sizes().x();
  page.height_cm = all.sizes().y();
  return page;
}

void DrawDimension(std::ostringstream& svg, const FloorplanPage& page, const PlacedLabel& l) {
  svg << fmt::format(R"(  <g class="{}">)", l.css_class);
  for (const Segment& s : l.lines) {
    const Vector2d a = page.ToPage(s[0]), b = page.ToPage(s[1]);
    svg << fmt::format(R"(<line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}"/>)", a.x(), a.y(), b.x(), b.y());
  }
  const Vector2d mid = page.ToPage(l.center);
  const Vector2d along = page.ToPage(l.center + Vector2d(std::cos(l.direction_rad), std::sin(l.direction_rad))) - mid;
  double angle = std::atan2(along.y(), along.x()) * 180.0 / std::numbers::pi;
  // Upright, and a vertical one read from the right, as architects do (the turn leaves it a hair off 90).
  if (angle > 89.5) angle -= 180.0;
  if (angle < -90.5) angle += 180.0;
  svg << fmt::format(R"svg(<text x="{:.1f}" y="{:.1f}" font-size="{:.1f}" text-anchor="middle" transform="rotate({:.1f} {:.1f} {:.1f})" dy="{}em">{}</text></g>)svg",
                     mid.x(), mid.y(), l.font_cm, angle, mid.x(), mid.y(), kBaselineEm, l.text)
      << "\n";
}

}  // namespace

Vector2d TurnedOntoPage(double turn_rad, const Vector2d& p) {
  const double c = std::cos(turn_rad), s = std::sin(turn_rad);
  return {c * p.x() + s * p.y(), -s * p.x() + c * p.y()};
}

double FloorplanTurnRad(const std::vector<Vector2d>& corners) {
  if (corners.size() < 2) return 0.0;
  const Vector2d d0 = corners[1 % corners.size()] - corners[0];
  const double quarter = std::numbers::pi / 2;
  const double angle = std::atan2(d0.y(), d0.x());
  return angle - quarter * std::floor((angle + quarter / 2) / quarter);
}

std::array<Eigen::Vector2d, 4> PlacedLabel::Box() const {
  return geometry::OrientedRectangle(center, direction_rad, length_cm, height_cm);
}

Eigen::Vector2d FloorplanPage::ToPage(const Eigen::Vector2d& p_in_layout) const {
  const Vector2d q = TurnedOntoPage(turn_rad, p_in_layout);
  return {q.x() - left_cm, top_cm - q.y()};
}

std::string FloorplanOptions::Check() const {
  if (!(margin_cm >= 0 && dimension_offset_cm > 0 && font_cm > 0)) return "need margin_cm >= 0, dimension_offset_cm > 0, font_cm > 0";
  return "";
}

FloorplanLabels PlaceFloorplanLabels(const layout::FloorLayout& layout, const FloorplanOptions& o) {
  const std::vector<DimensionRequest> requests = DimensionRequests(layout, o);
  const std::vector<Segment> walls = Walls(layout.corners);
  // Longest walls first (they have the most room and anchor the plan), then the openings' offsets
  // (nearest their walls), then their widths.
  const size_t n_walls = std::min(layout.corners.size(), layout.walls.size());
  const auto rank = [&](size_t k) {
    if (k < n_walls) return std::pair(0, -layout.walls[k].length_cm);
    return std::pair(requests[k].label.css_class == "dim opening-offset" ? 1 : 2, 0.0);
  };
  std::vector<size_t> order(requests.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](size_t i, size_t j) { return rank(i) < rank(j); });
  Eigen::AlignedBox2d room;
  for (const Vector2d& p : layout.corners) room.extend(p);
  const double diagonal = room.diagonal().norm();
  FloorplanLabels out;
  out.labels.resize(requests.size());
  std::vector<const PlacedLabel*> placed;
  for (const size_t k : order) {
    const DimensionRequest& r = requests[k];
    // Enough tiers to clear the room and every other label's tier.
    const int max_tiers = static_cast<int>(std::ceil(diagonal / r.tier_cm)) + static_cast<int>(requests.size()) + 1;
    out.labels[k] = Place(r, placed, walls, max_tiers);
    placed.push_back(&out.labels[k]);
  }
  out.page = PageAround(layout, out.labels, o);
  return out;
}

std::string FloorplanSvg(const layout::FloorLayout& layout, const FloorplanOptions& o) {
  const auto& c = layout.corners;
  const FloorplanLabels placed = PlaceFloorplanLabels(layout, o);
  const FloorplanPage& page = placed.page;
  std::ostringstream svg;
  svg << fmt::format(R"(<svg xmlns="http://www.w3.org/2000/svg" width="{0:.0f}" height="{1:.0f}" viewBox="0 0 {0:.1f} {1:.1f}">)",
                     page.width_cm, page.height_cm)
      << "\n  <title>omnihouse floor plan (1 unit = 1 cm)</title>\n"
      << "  <style>.floor{fill:#f4f1ea;stroke:#222;stroke-width:3}.dim line{stroke:#555;stroke-width:1}"
         ".dim text,.opening text{fill:#222;font-family:sans-serif}.door line{stroke:#2e9e44;stroke-width:7}"
         ".window line{stroke:#e0b400;stroke-width:7}.truth{fill:none;stroke:#c00;stroke-width:1.5;stroke-dasharray:8 5}</style>\n";
  svg << "  <polygon class=\"floor\" points=\"";
  for (const Vector2d& p : c) {
    const Vector2d q = page.ToPage(p);
    svg << fmt::format("{:.1f},{:.1f} ", q.x(), q.y());
  }
  svg << "\"/>\n";
  const int n = static_cast<int>(c.size());
  const int n_walls = std::min(n, static_cast<int>(layout.walls.size()));
  for (int k = 0; k < n_walls; ++k) DrawDimension(svg, page, placed.labels[k]);
  size_t next = n_walls;
  for (const layout::OpeningEstimate& w : layout.openings) {
    if (w.wall < 0 || w.wall >= n) continue;
    const Vector2d a = c[w.wall], d = NormalizedOr(c[(w.wall + 1) % n] - a, Vector2d(1, 0));
    const Vector2d ps = page.ToPage(a + w.offset_cm * d), pe = page.ToPage(a + (w.offset_cm + w.width_cm) * d);
    const bool door = w.type == layout::OpeningEstimate::Type::kDoor;
    svg << fmt::format(R"(  <g class="{}"><line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}"/></g>)", door ? "door" : "window",
                       ps.x(), ps.y(), pe.x(), pe.y())
        << "\n";
    DrawDimension(svg, page, placed.labels[next++]);                     // width and heights
    if (w.offset_cm >= 0.05) DrawDimension(svg, page, placed.labels[next++]);  // offset (none in its corner)
  }
  if (o.truth_outline.size() >= 3) {
    svg << "  <polygon class=\"truth\" points=\"";
    for (const Vector2d& p : o.truth_outline) {
      const Vector2d q = page.ToPage(p);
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
  if (const std::string e = io::WriteTextFile(path, FloorplanSvg(layout, options)); !e.empty()) return Result<bool>::Error(e);
  return true;
}

}  // namespace omnihouse::report
