// SPDX-License-Identifier: MIT
#include "omnihouse/io/session_file.h"

#include <array>
#include <cerrno>
#include <cstdio>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <utility>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "omnihouse/geometry/pose2.h"
#include "omnihouse/io/json_fields.h"

namespace omnihouse::io {
namespace {

namespace fs = std::filesystem;
using navigation::CycleRecord;
using navigation::StopReason;

constexpr const char* kHeaderName = "session.json";
constexpr const char* kRigName = "rig.json";
constexpr const char* kCyclesName = "cycles.jsonl";
constexpr const char* kImagesDir = "images";

// The columns of a point in cycles.jsonl (docs/formats.md); ReadPoint and PointJson follow it.
constexpr std::string_view kPointWhat = "a point [u, v, u_int, v_int, azimuth_deg, x_local, y_local, x_gcs, y_gcs]";

// Every stop reason, for the message that lists the names.
constexpr std::array kStopReasons = {StopReason::kNone,          StopReason::kBackAtStart, StopReason::kCollision,
                                     StopReason::kCaptureFailed, StopReason::kWallLost,    StopReason::kCycleLimit,
                                     StopReason::kLooping,       StopReason::kBlocked};

// The distances of Alg. 4.4 by their keys in the file.
constexpr std::array<std::pair<const char*, std::optional<double> navigation::WallDistances::*>, 4> kDistanceKeys = {{
    {"left", &navigation::WallDistances::left},
    {"front", &navigation::WallDistances::front},
    {"right", &navigation::WallDistances::right},
    {"left_back", &navigation::WallDistances::left_back},
}};

std::string Join(const std::string& dir, const std::string& name) { return (fs::path(dir) / name).string(); }

std::string ImageName(int cycle, const char* camera) {
  char name[64];
  std::snprintf(name, sizeof name, "%s/cycle-%04d.%s.png", kImagesDir, cycle, camera);
  return name;
}

// ---------------------------------------------------------------------------------------------
// Reading one cycle line.

void ReadPose(ObjectFields& f, geometry::Pose2* out) {
  double x = 0, y = 0, heading_deg = 0;
  f.Number("x", &x);
  f.Number("y", &y);
  f.Number("heading_deg", &heading_deg);
  if (f.Finish()) *out = geometry::GcsFromVehicle(x, y, RadiansFromFileDegrees(heading_deg));
}

// One element of "points" (kPointWhat) at `path`.
bool ReadPoint(JsonReader& reader, const Json& value, const std::string& path, navigation::FloorPoint* out) {
  double c[9];
  if (!reader.Numbers(value, path, c, kPointWhat)) return false;
  int pixel[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    const Json& e = value[2 + i];
    if (!e.is_number_integer() || !reader.Int(e, ElementPath(path, 2 + i), &pixel[i])) {
      return reader.Fail(ElementPath(path, 2 + i), std::string("expected ") + (i == 0 ? "u_int" : "v_int") +
                                                       ", the integer pixel of the edge, got " + DescribeJson(e));
    }
  }
  out->edge.pixel = {c[0], c[1]};
  out->edge.integer_pixel = {pixel[0], pixel[1]};
  out->edge.azimuth_rad = RadiansFromFileDegrees(c[4]);
  out->p_in_local = {c[5], c[6]};
  out->p_in_gcs = {c[7], c[8]};
  return true;
}

void ReadPoints(ObjectFields& root, std::vector<navigation::FloorPoint>* out) {
  const Json* list = root.Array("points", "an array of points [u, v, u_int, v_int, azimuth_deg, x_local, y_local, x_gcs, y_gcs]");
  if (list == nullptr) return;
  out->resize(list->size());
  for (size_t k = 0; k < list->size(); ++k) {
    if (!ReadPoint(root.reader(), (*list)[k], ElementPath(root.PathOf("points"), k), &(*out)[k])) return;
  }
}

void ReadPointIndices(ObjectFields& root, std::string_view key, size_t point_count, std::vector<int>* out) {
  const Json* list = root.Array(key, "an array of indices into points");
  if (list == nullptr) return;
  JsonReader& reader = root.reader();
  for (size_t k = 0; k < list->size(); ++k) {
    const std::string path = ElementPath(root.PathOf(key), k);
    int index = 0;
    if (!reader.Int((*list)[k], path, &index)) return;
    if (index < 0 || static_cast<size_t>(index) >= point_count) {
      reader.Fail(path, "expected an index into points (0 to " + std::to_string(static_cast<long>(point_count) - 1) +
                            "), got " + std::to_string(index));
      return;
    }
    out->push_back(index);
  }
}

void ReadDistances(ObjectFields& f, navigation::WallDistances* out) {
  for (const auto& [key, member] : kDistanceKeys) {
    const Json* v = f.GetOptional(key);
    if (v == nullptr || v->is_null()) continue;  // that wall was not detected
    double d = 0;
    if (!v->is_number()) {
      f.Fail(key, "expected a distance in cm, or null when the wall was not detected, got " + DescribeJson(*v));
    } else if (f.reader().Number(*v, f.PathOf(key), &d)) {
      out->*member = d;
    }
  }
  f.Finish();
}

void ReadCommand(ObjectFields& f, navigation::Command* out) {
  double adjust_deg = 0, turn_deg = 0;
  if (f.Number("adjust_deg", &adjust_deg)) out->adjust_rad = RadiansFromFileDegrees(adjust_deg);
  if (f.Number("forward", &out->forward_cm) && !(out->forward_cm >= 0)) {
    f.Fail("forward", "expected a distance >= 0 in cm, got " + FormatNumber(out->forward_cm));
  }
  if (f.Number("turn_deg", &turn_deg)) out->turn_rad = RadiansFromFileDegrees(turn_deg);
  f.Finish();
}

// "ticks": {"adjust": [l, r], "forward": [l, r], "turn": [l, r]}, each wheel's encoder count in
// each part of the command.
void ReadTicks(ObjectFields& f, odometry::CycleTicks* out) {
  auto pair = [&](std::string_view key, std::int64_t* left, std::int64_t* right) {
    double v[2] = {0, 0};
    if (!f.Numbers(key, v, "[left, right] encoder ticks, integers")) return;
    for (const double x : v) {
      if (!(x == std::floor(x) && std::abs(x) <= 9.0e15)) {
        f.Fail(key, "expected [left, right] encoder ticks as integers, got " + FormatNumber(x));
        return;
      }
    }
    *left = static_cast<std::int64_t>(v[0]);
    *right = static_cast<std::int64_t>(v[1]);
  };
  pair("adjust", &out->adjust_left, &out->adjust_right);
  pair("forward", &out->forward_left, &out->forward_right);
  pair("turn", &out->turn_left, &out->turn_right);
  f.Finish();
}

void ReadBool(ObjectFields& f, std::string_view key, bool* out) {
  const Json* v = f.Get(key, "true or false");
  if (v == nullptr) return;
  if (!v->is_boolean()) {
    f.Fail(key, "expected true or false, got " + DescribeJson(*v));
    return;
  }
  *out = v->get<bool>();
}

void ReadStop(ObjectFields& f, StopReason* out) {
  const Json* v = f.Get("stop", "a stop reason");
  if (v == nullptr) return;
  if (v->is_string()) {
    if (const std::optional<StopReason> reason = navigation::StopReasonFromName(v->get<std::string>())) {
      *out = *reason;
      return;
    }
  }
  std::string list;
  for (StopReason r : kStopReasons) list += (list.empty() ? "\"" : ", \"") + std::string(navigation::StopReasonName(r)) + "\"";
  f.Fail("stop", "expected one of " + list + ", got " + DescribeJson(*v));
}

void ReadImageNames(ObjectFields& f, CycleRecord* r) {
  for (auto [key, name] : {std::pair{"lower_image", &r->lower_image}, std::pair{"upper_image", &r->upper_image}}) {
    if (f.OptionalString(key, name) && (name->empty() || fs::path(*name).is_absolute())) {
      f.Fail(key, "expected a file name relative to the session folder, got " + DescribeJson(Json(*name)));
    }
  }
  if (f.reader().ok() && r->lower_image.empty() != r->upper_image.empty()) {
    const char* missing = r->lower_image.empty() ? "lower_image" : "upper_image";
    f.Fail(missing, "expected a file name: a cycle names both images or neither (a failed capture), the key is missing");
  }
}

// The parser counts lines within the one line it is given: "<file>: line 7: line 1, column 5: ..."
// reads "<file>: line 7, column 5: ...", and "... (line 1, column 23)" reads "... (column 23)".
std::string SingleLineMessage(std::string message, const std::string& where) {
  if (const std::string inner = where + ": line 1, column "; message.rfind(inner, 0) == 0) {
    message = where + ", column " + message.substr(inner.size());
  }
  if (const size_t at = message.rfind(" (line 1, column "); at != std::string::npos) {
    message.replace(at, std::string_view(" (line 1, column ").size(), " (column ");
  }
  return message;
}

// Reads line `line_number` (1-based) of the cycles file `file`, which must hold cycle `expected_cycle`.
Result<CycleRecord> ParseCycleLine(std::string_view line, const std::string& file, int line_number, int expected_cycle) {
  using R = Result<CycleRecord>;
  const std::string where = file + ": line " + std::to_string(line_number);
  if (line.empty()) return R::Error(where + ": expected a cycle record (a JSON object), got an empty line");
  Result<Json> doc = ParseStrictJson(line, where);
  if (!doc) return R::Error(SingleLineMessage(doc.error(), where));
  std::string source = where;
  if (doc->is_object()) {
    if (const auto it = doc->find("cycle"); it != doc->end() && it->is_number_integer()) {
      source += " (cycle " + it->dump() + ")";
    }
  }
  JsonReader reader(source);
  ObjectFields root(reader, *doc, "");
  CycleRecord r;
  if (root.Int("cycle", &r.cycle) && r.cycle != expected_cycle) {
    root.Fail("cycle", "expected " + std::to_string(expected_cycle) +
                           " (cycles are numbered 0, 1, 2, ... in file order), got " + std::to_string(r.cycle));
  }
  if (root.Int("capture_failures", &r.capture_failures) && r.capture_failures < 0) {
    root.Fail("capture_failures", "expected a count >= 0, got " + std::to_string(r.capture_failures));
  }
  root.Number("timestamp_s", &r.timestamp_s);
  ObjectFields odometry = root.Object("odometry");
  ReadPose(odometry, &r.odometry);
  ObjectFields pose = root.Object("pose");
  ReadPose(pose, &r.pose);
  root.Int("wall_index", &r.wall_index);
  ReadPoints(root, &r.points);
  ReadPointIndices(root, "left_wall_points", r.points.size(), &r.left_wall_points);
  if (root.Has("floor_edge_points")) ReadPointIndices(root, "floor_edge_points", r.points.size(), &r.floor_edge_points);
  if (root.OptionalNumber("range_scale", &r.range_scale) && !(r.range_scale > 0 && r.range_scale <= 1))
    root.Fail("range_scale", "expected a number in (0, 1] (the floor points' range scale), got " + std::to_string(r.range_scale));
  if (double k = 0; root.OptionalNumber("parallax_ratio", &k)) r.parallax_ratio = k;
  ObjectFields distances = root.Object("distances");
  ReadDistances(distances, &r.distances);
  ObjectFields command = root.Object("command");
  ReadCommand(command, &r.command);
  ObjectFields ticks = root.Object("ticks");
  ReadTicks(ticks, &r.ticks);
  ReadBool(root, "bumped", &r.bumped);
  ReadStop(root, &r.stop);
  ReadImageNames(root, &r);
  root.Finish();
  if (!reader.ok()) return R::Error(reader.error());
  return r;
}

// Every complete line of a cycles file's text; *partial tells whether text after the last newline
// (the cycle in flight of an interrupted survey) was dropped. An empty string or the first error.
std::string ParseCycles(const std::string& text, const std::string& file, std::vector<CycleRecord>* cycles,
                        bool* partial) {
  size_t begin = 0;
  for (size_t end = text.find('\n'); end != std::string::npos; begin = end + 1, end = text.find('\n', begin)) {
    const int k = static_cast<int>(cycles->size());
    Result<CycleRecord> r = ParseCycleLine(std::string_view(text).substr(begin, end - begin), file, k + 1, k);
    if (!r) return r.error();
    cycles->push_back(std::move(*r));
  }
  *partial = begin < text.size();
  return "";
}

// ---------------------------------------------------------------------------------------------
// session.json

struct Header {
  std::string rig;     // the rig file, relative to the session folder
  std::string cycles;  // the cycles file, relative to the session folder
  std::optional<std::string> simulation_json;
  std::optional<navigation::EdgeDetector> detector;
};

Result<Header> ParseHeader(const Json& doc, const std::string& source) {
  JsonReader reader(source);
  ObjectFields root(reader, doc, "");
  Header h;
  if (!root.Tag("format", kSessionFormat)) return Result<Header>::Error(reader.error());
  for (auto [key, name] : {std::pair{"rig", &h.rig}, std::pair{"cycles", &h.cycles}}) {
    if (root.String(key, name) && name->empty()) root.Fail(key, "expected a file name relative to the session folder, got \"\"");
  }
  if (const Json* simulation = root.GetOptional("simulation")) {
    if (simulation->is_object()) {
      h.simulation_json = simulation->dump();
    } else {
      root.Fail("simulation", "expected an object (the simulation state the CLI stored), got " + DescribeJson(*simulation));
    }
  }
  if (root.Has("detector")) {
    std::string name;
    if (root.String("detector", &name)) {
      h.detector = navigation::EdgeDetectorFromName(name);
      if (!h.detector) root.Fail("detector", "expected one of \"otsu\", \"floor\", \"thesis\", got \"" + name + "\"");
    }
  }
  root.Finish();
  if (!reader.ok()) return Result<Header>::Error(reader.error());
  return h;
}

// ReadSession, also handing back the header and the cycles file's text (for Resume).
Result<Session> ReadSessionFiles(const std::string& dir, Header* header, std::string* cycles_text) {
  using R = Result<Session>;
  const std::string header_path = Join(dir, kHeaderName);
  Result<std::string> header_text = ReadTextFile(header_path);
  if (!header_text) return R::Error(header_text.error());
  Result<Header> h = ParseAndRead<Header>(*header_text, header_path, "session header", ParseHeader);
  if (!h) return R::Error(h.error());
  *header = std::move(*h);

  Session session;
  session.dir = dir;
  session.simulation_json = header->simulation_json;
  session.detector = header->detector;
  Result<RigFile> rig = ReadRigFile(Join(dir, header->rig));
  if (!rig) return R::Error(rig.error());
  session.rig = std::move(*rig);

  const std::string cycles_path = Join(dir, header->cycles);
  Result<std::string> text = ReadTextFile(cycles_path);
  if (!text) return R::Error(text.error());
  *cycles_text = std::move(*text);
  const std::string e = ParseCycles(*cycles_text, cycles_path, &session.cycles, &session.dropped_partial_line);
  if (!e.empty()) return R::Error(e);
  return session;
}

// ---------------------------------------------------------------------------------------------
// Writing one cycle line.

Json PoseJson(const geometry::Pose2& gcs_from_vcs) {
  Json j = Json::object();
  j["x"] = gcs_from_vcs.translation.x();
  j["y"] = gcs_from_vcs.translation.y();
  j["heading_deg"] = FileDegreesFromRadians(geometry::HeadingRad(gcs_from_vcs));
  return j;
}

Json PointJson(const navigation::FloorPoint& p) {
  return Json::array({p.edge.pixel.x(), p.edge.pixel.y(), p.edge.integer_pixel.x(), p.edge.integer_pixel.y(),
                      FileDegreesFromRadians(p.edge.azimuth_rad), p.p_in_local.x(), p.p_in_local.y(), p.p_in_gcs.x(),
                      p.p_in_gcs.y()});
}

// The record as one line; non-finite numbers become null, which the reader then refuses.
Json CycleJson(const CycleRecord& r) {
  Json j = Json::object();
  j["cycle"] = r.cycle;
  j["capture_failures"] = r.capture_failures;
  j["timestamp_s"] = r.timestamp_s;
  j["odometry"] = PoseJson(r.odometry);
  j["pose"] = PoseJson(r.pose);
  j["wall_index"] = r.wall_index;
  Json points = Json::array();
  for (const navigation::FloorPoint& p : r.points) points.push_back(PointJson(p));
  j["points"] = std::move(points);
  j["left_wall_points"] = r.left_wall_points;
  if (!r.floor_edge_points.empty()) j["floor_edge_points"] = r.floor_edge_points;
  j["range_scale"] = r.range_scale;
  if (r.parallax_ratio) j["parallax_ratio"] = *r.parallax_ratio;
  Json distances = Json::object();
  for (const auto& [key, member] : kDistanceKeys) {
    const std::optional<double>& d = r.distances.*member;
    distances[key] = d ? Json(*d) : Json(nullptr);
  }
  j["distances"] = std::move(distances);
  j["command"] = Json::object();
  j["command"]["adjust_deg"] = FileDegreesFromRadians(r.command.adjust_rad);
  j["command"]["forward"] = r.command.forward_cm;
  j["command"]["turn_deg"] = FileDegreesFromRadians(r.command.turn_rad);
  const odometry::CycleTicks& t = r.ticks;
  j["ticks"] = {{"adjust", {t.adjust_left, t.adjust_right}},
                {"forward", {t.forward_left, t.forward_right}},
                {"turn", {t.turn_left, t.turn_right}}};
  j["bumped"] = r.bumped;
  j["stop"] = navigation::StopReasonName(r.stop);
  if (!r.lower_image.empty()) j["lower_image"] = r.lower_image;
  if (!r.upper_image.empty()) j["upper_image"] = r.upper_image;
  return j;
}

// ---------------------------------------------------------------------------------------------
// Images.

// Empty when `image` is one the session holds (8-bit grey or BGR), else what it is.
std::string ImageTypeProblem(const cv::Mat& image) {
  if (image.depth() == CV_8U && (image.channels() == 1 || image.channels() == 3)) return "";
  return "is of type " + cv::typeToString(image.type()) + "; expected 8-bit grey or BGR (CV_8UC1 or CV_8UC3)";
}

// Whether the file ends with a PNG's IEND chunk: a PNG cut short by a crash does not. (libpng may
// decode a file cut after its image data; this check does not depend on it.)
bool HasPngEnd(const std::string& path) {
  static constexpr char kEnd[] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', '\xAE', '\x42', '\x60', '\x82'};
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in || in.tellg() < static_cast<std::streamoff>(sizeof kEnd)) return false;
  in.seekg(-static_cast<std::streamoff>(sizeof kEnd), std::ios::end);
  char tail[sizeof kEnd];
  in.read(tail, sizeof tail);
  return in && std::memcmp(tail, kEnd, sizeof kEnd) == 0;
}

Result<cv::Mat> LoadImage(const std::string& session_dir, int cycle, const char* camera, const std::string& name) {
  using R = Result<cv::Mat>;
  const std::string path = Join(session_dir, name);
  const std::string what = ": cycle " + std::to_string(cycle) + ": the " + camera + " image ";
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return R::Error(path + what + "is missing");
  if (fs::path(name).extension() == ".png" && !HasPngEnd(path)) {
    return R::Error(path + what + "is truncated or not a PNG (it does not end with a PNG's IEND chunk)");
  }
  cv::Mat image;
  try {
    image = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const std::exception& e) {
    return R::Error(path + what + "cannot be decoded (" + e.what() + ")");
  }
  if (image.empty()) return R::Error(path + what + "cannot be decoded (a corrupt image?)");
  if (const std::string problem = ImageTypeProblem(image); !problem.empty()) return R::Error(path + what + problem);
  return image;
}

std::string SizeText(const cv::Mat& image) { return std::to_string(image.cols) + "x" + std::to_string(image.rows); }

// Writes `image` as a PNG through a temporary sibling renamed into place, so that the file is
// either whole or absent. An empty string or "<path>: <reason>".
std::string WritePng(const std::string& path, const cv::Mat& image) {
  const std::string temporary = fs::path(path).replace_extension(".tmp.png").string();
  bool written = false;
  try {
    written = cv::imwrite(temporary, image);
  } catch (const std::exception& e) {
    return path + ": cannot write the image (" + e.what() + ")";
  }
  std::error_code ec;
  if (!written) {
    fs::remove(temporary, ec);
    return path + ": cannot write the image";
  }
  fs::rename(temporary, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    return path + ": cannot write the image (" + ec.message() + ")";
  }
  return "";
}

// Empty when the pair can be written (both empty, or both 8-bit grey or BGR of one size).
std::string ImagePairProblem(const robot::ImagePair& images) {
  if (images.lower.empty() && images.upper.empty()) return "";
  if (images.lower.empty() || images.upper.empty()) {
    return std::string("the ") + (images.lower.empty() ? "lower" : "upper") +
           " image is empty but the other is not; a pair is both images or none (a failed capture)";
  }
  if (std::string p = ImageTypeProblem(images.lower); !p.empty()) return "the lower image " + p;
  if (std::string p = ImageTypeProblem(images.upper); !p.empty()) return "the upper image " + p;
  if (images.lower.size() != images.upper.size()) {
    return "the lower image is " + SizeText(images.lower) + " px, the upper " + SizeText(images.upper) +
           "; expected one size";
  }
  return "";
}

}  // namespace

// ---------------------------------------------------------------------------------------------

Result<Session> ReadSession(const std::string& dir) {
  try {
    Header header;
    std::string text;
    return ReadSessionFiles(dir, &header, &text);
  } catch (const std::exception& e) {  // allocation failure
    return Result<Session>::Error(dir + ": cannot read the session (" + e.what() + ")");
  }
}

Result<robot::ImagePair> LoadCycleImages(const std::string& session_dir, const CycleRecord& record) {
  using R = Result<robot::ImagePair>;
  if (record.lower_image.empty() || record.upper_image.empty()) {
    return R::Error(Join(session_dir, kCyclesName) + ": cycle " + std::to_string(record.cycle) +
                    ": the record names no images (its capture failed)");
  }
  Result<cv::Mat> lower = LoadImage(session_dir, record.cycle, "lower", record.lower_image);
  if (!lower) return R::Error(lower.error());
  Result<cv::Mat> upper = LoadImage(session_dir, record.cycle, "upper", record.upper_image);
  if (!upper) return R::Error(upper.error());
  if (lower->size() != upper->size()) {
    return R::Error(Join(session_dir, record.upper_image) + ": cycle " + std::to_string(record.cycle) +
                    ": the upper image is " + SizeText(*upper) + " px, the lower one (" + record.lower_image + ") " +
                    SizeText(*lower) + "; expected one size");
  }
  robot::ImagePair pair;
  pair.lower = std::move(*lower);
  pair.upper = std::move(*upper);
  pair.timestamp_s = record.timestamp_s;
  return pair;
}

SessionWriter::SessionWriter(std::string dir, std::string cycles_path, int cycles)
    : dir_(std::move(dir)), cycles_path_(std::move(cycles_path)), cycles_(cycles) {}

std::string SessionWriter::Open() {
  out_.open(cycles_path_, std::ios::binary | std::ios::app);
  if (!out_) return cycles_path_ + ": cannot open the file for appending (" + std::strerror(errno) + ")";
  return "";
}

Result<SessionWriter> SessionWriter::Create(const std::string& dir, const RigFile& rig,
                                            const std::optional<std::string>& simulation_json,
                                            ExistingSession existing, std::optional<navigation::EdgeDetector> detector) {
  using R = Result<SessionWriter>;
  try {
    std::error_code ec;
    if (existing == ExistingSession::kRefuse) {
      for (const char* name : {kHeaderName, kCyclesName, kRigName, kImagesDir}) {
        if (fs::exists(Join(dir, name), ec)) {
          return R::Error(dir + ": already holds session files (" + name +
                          "); refusing to overwrite them: choose another folder, resume the session or overwrite it");
        }
      }
    }
    Json header = Json::object();
    header["format"] = kSessionFormat;
    header["rig"] = kRigName;
    header["cycles"] = kCyclesName;
    if (simulation_json) {
      Result<Json> simulation = ParseStrictJson(*simulation_json, "simulation");
      if (!simulation) return R::Error("cannot create the session " + dir + ": " + simulation.error());
      if (!simulation->is_object()) {
        return R::Error("cannot create the session " + dir + ": simulation: expected a JSON object, got " +
                        DescribeJson(*simulation));
      }
      header["simulation"] = std::move(*simulation);
    }
    if (detector) header["detector"] = navigation::EdgeDetectorName(*detector);
    if (fs::create_directories(dir, ec); ec) return R::Error(dir + ": cannot create the folder (" + ec.message() + ")");
    // The rig first: WriteRigFile refuses a bad rig writing nothing, before an old session is touched.
    if (Result<bool> w = WriteRigFile(Join(dir, kRigName), rig, TableStorage::kSiblingFiles); !w) return R::Error(w.error());
    const std::string cycles_path = Join(dir, kCyclesName);
    if (std::string e = WriteTextFile(cycles_path, ""); !e.empty()) return R::Error(e);
    const std::string images = Join(dir, kImagesDir);
    if (fs::remove_all(images, ec); ec) return R::Error(images + ": cannot remove the old images (" + ec.message() + ")");
    if (fs::create_directories(images, ec); ec) return R::Error(images + ": cannot create the folder (" + ec.message() + ")");
    if (std::string e = WriteTextFile(Join(dir, kHeaderName), FormatJson(header)); !e.empty()) return R::Error(e);
    SessionWriter writer(dir, cycles_path, 0);
    if (std::string e = writer.Open(); !e.empty()) return R::Error(e);
    return writer;
  } catch (const std::exception& e) {
    return R::Error("cannot create the session " + dir + ": " + e.what());
  }
}

Result<SessionWriter> SessionWriter::Resume(const std::string& dir, int keep_cycles) {
  using R = Result<SessionWriter>;
  try {
    Header header;
    std::string text;
    Result<Session> session = ReadSessionFiles(dir, &header, &text);
    if (!session) return R::Error("cannot resume the session: " + session.error());
    const std::string cycles_path = Join(dir, header.cycles);
    const int complete = static_cast<int>(session->cycles.size());
    if (keep_cycles < 0 || keep_cycles > complete) {
      return R::Error(cycles_path + ": cannot resume after " + std::to_string(keep_cycles) + " cycles: the file holds " +
                      std::to_string(complete) + " complete cycles (keep 0 to " + std::to_string(complete) + ")");
    }
    size_t cut = 0;
    for (int k = 0; k < keep_cycles; ++k) cut = text.find('\n', cut) + 1;
    if (cut != text.size()) {
      if (std::string e = WriteTextFile(cycles_path, text.substr(0, cut)); !e.empty()) return R::Error(e);
    }
    std::error_code ec;
    if (fs::create_directories(Join(dir, kImagesDir), ec); ec) {
      return R::Error(Join(dir, kImagesDir) + ": cannot create the folder (" + ec.message() + ")");
    }
    SessionWriter writer(dir, cycles_path, keep_cycles);
    if (std::string e = writer.Open(); !e.empty()) return R::Error(e);
    return writer;
  } catch (const std::exception& e) {
    return R::Error("cannot resume the session " + dir + ": " + e.what());
  }
}

Result<bool> SessionWriter::Append(CycleRecord record, const robot::ImagePair& images) {
  using R = Result<bool>;
  const std::string where = "cannot write " + cycles_path_ + ": cycle " + std::to_string(record.cycle) + ": ";
  if (broken_ || !out_.is_open()) return R::Error(where + "an earlier write failed; the session is closed");
  if (record.cycle != cycles_) {
    return R::Error(where + "expected cycle " + std::to_string(cycles_) + " (cycles are appended as 0, 1, 2, ...)");
  }
  if (const std::string p = ImagePairProblem(images); !p.empty()) return R::Error(where + p);
  try {
    const bool has_images = !images.lower.empty();
    record.lower_image = has_images ? ImageName(record.cycle, "lower") : "";
    record.upper_image = has_images ? ImageName(record.cycle, "upper") : "";
    const std::string line = CycleJson(record).dump();
    // Refuse what ReadSession would refuse, before anything is written.
    if (Result<CycleRecord> check = ParseCycleLine(line, cycles_path_, cycles_ + 1, cycles_); !check) {
      return R::Error("cannot write " + check.error());
    }
    if (has_images) {
      if (std::string e = WritePng(Join(dir_, record.lower_image), images.lower); !e.empty()) return R::Error(e);
      if (std::string e = WritePng(Join(dir_, record.upper_image), images.upper); !e.empty()) return R::Error(e);
    }
    out_ << line << '\n';
    out_.flush();
    if (!out_) {
      broken_ = true;
      return R::Error(where + "write error; the session is closed");
    }
    ++cycles_;
    return true;
  } catch (const std::exception& e) {
    return R::Error(where + e.what());
  }
}

}  // namespace omnihouse::io
