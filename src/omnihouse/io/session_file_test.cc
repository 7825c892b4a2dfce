// SPDX-License-Identifier: MIT
#include "omnihouse/io/session_file.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <functional>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "omnihouse/io/io_test_support.h"
#include "omnihouse/io/json_fields.h"
#include "omnihouse/io/recorded_session.h"
#include "omnihouse/sim/simulated_vehicle.h"
#include "omnihouse/testing/shared_rooms.h"

namespace omnihouse::io {
namespace {

using namespace testing;  // io_test_support.h
using navigation::CycleRecord;
using navigation::StopReason;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr StopReason kAllStops[] = {StopReason::kNone,          StopReason::kBackAtStart, StopReason::kCollision,
                                    StopReason::kCaptureFailed, StopReason::kWallLost,    StopReason::kCycleLimit,
                                    StopReason::kLooping,       StopReason::kBlocked};

cv::Mat NoiseImage(int width, int height, int type, std::uint64_t seed) {
  cv::Mat image(height, width, type);
  cv::RNG rng(seed);
  rng.fill(image, cv::RNG::UNIFORM, 0, 256);
  return image;
}

// A small grey pair, different for every cycle.
robot::ImagePair SamplePair(int cycle) {
  robot::ImagePair pair;
  pair.lower = NoiseImage(64, 48, CV_8UC1, 100 + cycle);
  pair.upper = NoiseImage(64, 48, CV_8UC1, 200 + cycle);
  return pair;
}

// A record with awkward numbers (thirds, negative angles), (cycle + 2) % 5 points, a pattern of
// set distances that covers none, all and mixed over cycles 0..5, and stop reason cycle % 6.
CycleRecord SampleRecord(int cycle) {
  CycleRecord r;
  r.cycle = cycle;
  r.capture_failures = cycle % 3;
  r.timestamp_s = 1.25 * cycle + 0.1;
  r.odometry = geometry::GcsFromVehicle(10.5 * cycle + 1.0 / 3.0, -3.25 * cycle, (20.0 * cycle - 170.0) * kDeg);
  r.pose = geometry::GcsFromVehicle(10.5 * cycle + 0.7, -3.25 * cycle - 0.1, (20.0 * cycle - 170.0 + 0.37) * kDeg);
  r.wall_index = cycle / 2;
  const int n = (cycle + 2) % 5;
  for (int i = 0; i < n; ++i) {
    navigation::FloorPoint p;
    p.edge.pixel = {100.25 + i / 3.0, 200.5 - i * 0.7};
    p.edge.integer_pixel = {100 + i, 200 - i};
    p.edge.azimuth_rad = (i * 7.3 - 30.0 + cycle) * kDeg;
    p.p_in_local = {-120.0 / 7.0 + i, 35.0 + i / 9.0};
    p.p_in_gcs = {1e-7 * i, -250.125 + cycle};
    r.points.push_back(p);
    if (i % 2 == 0) r.left_wall_points.push_back(i);
    if (i % 3 == 1) r.floor_edge_points.push_back(i);
  }
  const int pattern = (cycle * 5) % 16;
  if (pattern & 1) r.distances.left = 31.0 + cycle / 3.0;
  if (pattern & 2) r.distances.front = 150.5;
  if (pattern & 4) r.distances.right = 0.0;
  if (pattern & 8) r.distances.left_back = 29.75 + cycle;
  r.command.adjust_rad = (cycle - 2) * 1.5 * kDeg;
  r.command.forward_cm = cycle % 3 == 0 ? 0.0 : 12.5 * cycle + 0.1;
  r.command.turn_rad = cycle % 2 == 1 ? std::numbers::pi / 2 : (cycle == 4 ? -std::numbers::pi / 2 : 0.0);
  r.bumped = cycle == 5;
  r.stop = kAllStops[static_cast<size_t>(cycle) % std::size(kAllStops)];
  if (cycle >= 4) r.range_scale = 0.6875 + cycle / 1000.0;
  if (cycle % 3 == 1) r.parallax_ratio = 1.0 + cycle / 7.0;
  return r;
}

void ExpectPoseNear(const geometry::Pose2& a, const geometry::Pose2& b) {
  EXPECT_EQ(a.translation, b.translation);
  EXPECT_NEAR(geometry::NormalizeAngle(a.rotation_rad - b.rotation_rad), 0.0, 1e-14);
}

// Every field: numbers exactly, except angles (degrees in the file) to an ulp or so.
void ExpectSameRecord(const CycleRecord& a, const CycleRecord& b) {
  SCOPED_TRACE("cycle " + std::to_string(a.cycle));
  EXPECT_EQ(a.cycle, b.cycle);
  EXPECT_EQ(a.capture_failures, b.capture_failures);
  EXPECT_EQ(a.timestamp_s, b.timestamp_s);
  ExpectPoseNear(a.odometry, b.odometry);
  ExpectPoseNear(a.pose, b.pose);
  EXPECT_EQ(a.wall_index, b.wall_index);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].edge.pixel, b.points[i].edge.pixel);
    EXPECT_EQ(a.points[i].edge.integer_pixel, b.points[i].edge.integer_pixel);
    EXPECT_NEAR(a.points[i].edge.azimuth_rad, b.points[i].edge.azimuth_rad, 1e-15);
    EXPECT_EQ(a.points[i].p_in_local, b.points[i].p_in_local);
    EXPECT_EQ(a.points[i].p_in_gcs, b.points[i].p_in_gcs);
  }
  EXPECT_EQ(a.left_wall_points, b.left_wall_points);
  EXPECT_EQ(a.floor_edge_points, b.floor_edge_points);
  EXPECT_EQ(a.range_scale, b.range_scale);
  EXPECT_EQ(a.parallax_ratio, b.parallax_ratio);
  EXPECT_EQ(a.distances.left, b.distances.left);
  EXPECT_EQ(a.distances.front, b.distances.front);
  EXPECT_EQ(a.distances.right, b.distances.right);
  EXPECT_EQ(a.distances.left_back, b.distances.left_back);
  EXPECT_NEAR(a.command.adjust_rad, b.command.adjust_rad, 1e-15);
  EXPECT_EQ(a.command.forward_cm, b.command.forward_cm);
  EXPECT_NEAR(a.command.turn_rad, b.command.turn_rad, 1e-15);
  EXPECT_EQ(a.bumped, b.bumped);
  EXPECT_EQ(a.stop, b.stop);
}

bool SameBytes(const cv::Mat& a, const cv::Mat& b) {
  if (a.type() != b.type() || a.size() != b.size()) return false;
  for (int row = 0; row < a.rows; ++row) {
    if (std::memcmp(a.ptr(row), b.ptr(row), a.cols * a.elemSize()) != 0) return false;
  }
  return true;
}

// Writes cycles 0..n-1 (SampleRecord, SamplePair) into a new session in `dir`.
void WriteSampleSession(const std::string& dir, int n) {
  Result<SessionWriter> writer = SessionWriter::Create(dir, RigFile{});
  ASSERT_TRUE(writer.ok()) << writer.error();
  for (int k = 0; k < n; ++k) {
    Result<bool> r = writer->Append(SampleRecord(k), SamplePair(k));
    ASSERT_TRUE(r.ok()) << r.error();
  }
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string JoinLines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  return text;
}

// ---------------------------------------------------------------------------------------------

TEST(StopReason, NamesRoundTrip) {
  for (StopReason r : kAllStops) {
    SCOPED_TRACE(navigation::StopReasonName(r));
    EXPECT_EQ(navigation::StopReasonFromName(navigation::StopReasonName(r)), r);
  }
  EXPECT_STREQ(navigation::StopReasonName(StopReason::kBackAtStart), "back_at_start");
  EXPECT_FALSE(navigation::StopReasonFromName("Back_At_Start").has_value());
  EXPECT_FALSE(navigation::StopReasonFromName("").has_value());
}

TEST(SessionFile, RoundTripsEveryField) {
  TempDir tmp;
  const std::string dir = tmp.File("session");
  const std::string simulation = R"({"room": "box.json", "seed": 7, "nested": {"z": [1, 2.5], "a": null}})";
  Result<SessionWriter> writer = SessionWriter::Create(dir, RigFile{}, simulation);
  ASSERT_TRUE(writer.ok()) << writer.error();
  std::vector<CycleRecord> written;
  for (int k = 0; k < 8; ++k) {
    ASSERT_EQ(writer->cycles(), k);
    written.push_back(SampleRecord(k));
    Result<bool> r = writer->Append(written.back(), SamplePair(k));
    ASSERT_TRUE(r.ok()) << r.error();
  }
  Result<Session> session = ReadSession(dir);
  ASSERT_TRUE(session.ok()) << session.error();
  EXPECT_EQ(session->dir, dir);
  EXPECT_FALSE(session->dropped_partial_line);
  ASSERT_TRUE(session->simulation_json.has_value());
  EXPECT_EQ(*session->simulation_json, ParseStrictJson(simulation, "x")->dump());  // keys in file order
  EXPECT_EQ(session->rig.rig.l_bias_cm, RigFile{}.rig.l_bias_cm);
  ASSERT_EQ(session->cycles.size(), written.size());
  for (size_t k = 0; k < written.size(); ++k) ExpectSameRecord(session->cycles[k], written[k]);
  EXPECT_EQ(session->cycles[3].lower_image, "images/cycle-0003.lower.png");
  EXPECT_EQ(session->cycles[3].upper_image, "images/cycle-0003.upper.png");
  // Every stop reason and every distance both set and unset went through.
  for (StopReason r : kAllStops) {
    EXPECT_TRUE(std::any_of(session->cycles.begin(), session->cycles.end(), [&](const CycleRecord& c) { return c.stop == r; }));
  }
  EXPECT_FALSE(session->cycles[0].distances.left || session->cycles[0].distances.front ||
               session->cycles[0].distances.right || session->cycles[0].distances.left_back);
  EXPECT_TRUE(session->cycles[3].distances.left && session->cycles[3].distances.front &&
              session->cycles[3].distances.right && session->cycles[3].distances.left_back);
}

// Sessions written before the boundary's height was measured have neither field: located on the floor.
TEST(SessionFile, ACycleWithoutARangeScaleWasLocatedOnTheFloor) {
  TempDir tmp;
  const std::string dir = tmp.File("s");
  ASSERT_NO_FATAL_FAILURE(WriteSampleSession(dir, 6));
  const std::string path = dir + "/cycles.jsonl";
  std::vector<std::string> lines = Lines(Slurp(path));
  Json j = *ParseStrictJson(lines[4], "line");
  ASSERT_TRUE(j.contains("range_scale"));
  j.erase("range_scale");
  j.erase("parallax_ratio");
  lines[4] = j.dump();
  Spit(path, JoinLines(lines));
  Result<Session> session = ReadSession(dir);
  ASSERT_TRUE(session.ok()) << session.error();
  EXPECT_EQ(session->cycles[4].range_scale, 1.0);
  EXPECT_FALSE(session->cycles[4].parallax_ratio);
  EXPECT_EQ(session->cycles[5].range_scale, 0.6925);
}

TEST(SessionFile, WithoutSimulationAndWithoutCycles) {
  TempDir tmp;
  const std::string dir = tmp.File("s");
  ASSERT_TRUE(SessionWriter::Create(dir, RigFile{}).ok());
  Result<Session> session = ReadSession(dir);
  ASSERT_TRUE(session.ok()) << session.error();
  EXPECT_FALSE(session->simulation_json.has_value());
  EXPECT_FALSE(session->detector.has_value());  // recorded before the session kept it
  EXPECT_TRUE(session->cycles.empty());
  EXPECT_FALSE(session->dropped_partial_line);
}

// The edge detector the survey used is kept, so that a replay uses the same one.
TEST(SessionFile, KeepsTheDetector) {
  TempDir tmp;
  const std::string dir = tmp.File("s");
  ASSERT_TRUE(
      SessionWriter::Create(dir, RigFile{}, std::nullopt, ExistingSession::kRefuse, navigation::EdgeDetector::kFloor).ok());
  EXPECT_CONTAINS(Slurp(dir + "/session.json"), "\"detector\": \"floor\"");
  Result<Session> session = ReadSession(dir);
  ASSERT_TRUE(session.ok()) << session.error();
  EXPECT_EQ(session->detector, navigation::EdgeDetector::kFloor);
}

TEST(SessionFile, FolderLayout) {
  TempDir tmp;
  const std::string dir = tmp.File("s");
  ASSERT_NO_FATAL_FAILURE(WriteSampleSession(dir, 2));
  for (const char* name : {"session.json", "rig.json", "cycles.jsonl", "images/cycle-0000.lower.png",
                           "images/cycle-0000.upper.png", "images/cycle-0001.lower.png", "images/cycle-0001.upper.png"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(std::filesystem::path(dir) / name)) << name;
  }
  const std::string text = Slurp(dir + "/cycles.jsonl");
  EXPECT_EQ(Lines(text).size(), 2u);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_CONTAINS(Slurp(dir + "/session.json"), "\"format\": \"omnihouse.session/2\"");
  // No temporary image left behind.
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(dir) / "images")) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

TEST(SessionFile, ImagesRoundTripByteExact) {
  TempDir tmp;
  const std::string dir = tmp.File("s");
  Result<SessionWriter> writer = SessionWriter::Create(dir, RigFile{});
  ASSERT_TRUE(writer.ok()) << writer.error();
  robot::ImagePair grey = SamplePair(0);
  robot::ImagePair colour;
  colour.lower = NoiseImage(33, 17, CV_8UC3, 5);
  colour.upper = NoiseImage(33, 17, CV_8UC3, 6);
  ASSERT_TRUE(writer->Append(SampleRecord(0), grey).ok());
  ASSERT_TRUE(writer->Append(SampleRecord(1), colour).ok());
  Result<Session> session = ReadSession(dir);
  ASSERT_TRUE(session.ok()) << session.error();
  for (int k = 0; k < 2; ++k) {
    const robot::ImagePair& expected = k == 0 ? grey : colour;
    Result<robot::ImagePair> loaded = LoadCycleImages(dir, session->cycles[k]);
    ASSERT_TRUE(loaded.ok()) << loaded.error();
    EXPECT_TRUE(SameBytes(loaded->lower, expected.lower));
    EXPECT_TRUE(SameBytes(loaded->upper, expected.upper));
    EXPECT_EQ(loaded->timestamp_s, session->cycles[k].timestamp_s);
  }
}

TEST(SessionFile, CycleWithoutImages) {
  // The last cycle of a survey whose capture failed for good has no pair.
  TempDir tmp;
  const std::string dir = tmp.File("s");
  Result<SessionWriter> writer = SessionWriter::Create(dir, RigFile{});
  ASSERT_TRUE(writer.ok()) << writer.error();
  CycleRecord record = SampleRecord(0);
  record.stop = StopReason::kCaptureFailed;
  ASSERT_TRUE(writer->Append(record, robot::ImagePair{}).ok());
  Result<Session> session = ReadSession(dir);
  ASSERT_TRUE(session.ok()) << session.error();
  EXPECT_TRUE(session->cycles[0].lower_image.empty());
  EXPECT_TRUE(session->cycles[0].upper_image.empty());
  Result<robot::ImagePair> loaded = LoadCycleImages(dir, session->cycles[0]);
  ASSERT_FALSE(loaded.ok());
  EXPECT_CONTAINS(loaded.error(), "cycle 0: the record names no images");
}

TEST(SessionWriter, CreateRefusesAnExistingSessionUnlessOverwriting) {
  TempDir tmp;
  const std::string dir = tmp.File("s");
  ASSERT_NO_FATAL_FAILURE(WriteSampleSession(dir, 3));
  const std::string before = Slurp(dir + "/cycles.jsonl");
  Result<SessionWriter> refused = SessionWriter::Create(dir, RigFile{});
  ASSERT_FALSE(refused.ok());
  EXPECT_CONTAINS(refused.error(), dir + ": already holds session files");
  EXPECT_EQ(Slurp(dir + "/cycles.jsonl"), before);

  // Someone's rig.json alone is protected too.
  const std::string other = tmp.File("other");
  std::filesystem::create_directories(other);
  Spit(other + "/rig.json", "mine");
  ASSERT_FALSE(SessionWriter::Create(other, RigFile{}).ok());
  EXPECT_EQ(Slurp(other + "/rig.json"), "mine");

  Result<SessionWriter> overwritten = SessionWriter::Create(dir, RigFile{}, std::nullopt, ExistingSession::kOverwrite);
  ASSERT_TRUE(overwritten.ok()) << overwritten.error();
  EXPECT_EQ(overwritten->cycles(), 0);
  EXPECT_TRUE(std::filesystem::is_empty(dir + "/images"));
  Result<Session> session = ReadSession(dir);
  ASSERT_TRUE(session.ok()) << session.error();
  EXPECT_TRUE(session->cycles.empty());
}

TEST(SessionWriter, CreateRefusesSimulationThatIsNotAnObject) {
  TempDir tmp;
  for (const char* text : {"[1, 2]", "{\"a\": ", "{\"a\": 1, \"a\": 2}"}) {
    SCOPED_TRACE(text);
    Result<SessionWriter> w = SessionWriter::Create(tmp.File("s"), RigFile{}, std::string(text));
    ASSERT_FALSE(w.ok());
    EXPECT_CONTAINS(w.error(), "simulation");
    EXPECT_FALSE(std::filesystem::exists(tmp.File("s")));
  }
}

TEST(SessionWriter, AppendRefusesWhatTheReaderWouldRefuse) {
  TempDir tmp;
  const std::string dir = tmp.File("s");
  Result<SessionWriter> writer = SessionWriter::Create(dir, RigFile{});
  ASSERT_TRUE(writer.ok()) << writer.error();
  ASSERT_TRUE(writer->Append(SampleRecord(0), SamplePair(0)).ok());
  const std::string cycles_path = dir + "/cycles.jsonl";
  const std::string before = Slurp(cycles_path);

  struct Case {
    std::string name;
    CycleRecord record;
    robot::ImagePair images;
    std::string expected;
  };
  std::vector<Case> cases;
  cases.push_back({"cycle out of order", SampleRecord(2), SamplePair(1), "cycle 2: expected cycle 1"});
  {
    CycleRecord r = SampleRecord(1);
    r.points[1].p_in_gcs.x() = std::nan("");
    cases.push_back({"nan", r, SamplePair(1), "(cycle 1): points[1][7]: expected a finite number, got null"});
  }
  {
    CycleRecord r = SampleRecord(1);
    r.left_wall_points.push_back(3);
    cases.push_back({"index", r, SamplePair(1), "left_wall_points[2]: expected an index into points (0 to 2), got 3"});
  }
  {
    CycleRecord r = SampleRecord(1);
    r.command.forward_cm = -1;
    cases.push_back({"backwards", r, SamplePair(1), "command.forward: expected a distance >= 0 in cm"});
  }
  {
    robot::ImagePair p = SamplePair(1);
    p.upper = NoiseImage(32, 48, CV_8UC1, 1);
    cases.push_back({"sizes", SampleRecord(1), p, "the lower image is 64x48 px, the upper 32x48"});
  }
  {
    robot::ImagePair p = SamplePair(1);
    p.lower.convertTo(p.lower, CV_16U);
    cases.push_back({"16-bit", SampleRecord(1), p, "the lower image is of type CV_16UC1"});
  }
  {
    robot::ImagePair p = SamplePair(1);
    p.upper = cv::Mat();
    cases.push_back({"half a pair", SampleRecord(1), p, "the upper image is empty but the other is not"});
  }
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    Result<bool> r = writer->Append(c.record, c.images);
    ASSERT_FALSE(r.ok());
    EXPECT_CONTAINS(r.error(), "cannot write " + cycles_path);
    EXPECT_CONTAINS(r.error(), c.expected);
    EXPECT_EQ(Slurp(cycles_path), before);
    EXPECT_FALSE(std::filesystem::exists(dir + "/images/cycle-0001.lower.png"));
    EXPECT_EQ(writer->cycles(), 1);
  }
  // The writer is still usable.
  ASSERT_TRUE(writer->Append(SampleRecord(1), SamplePair(1)).ok());
  ASSERT_TRUE(ReadSession(dir).ok());
}

TEST(SessionWriter, ResumeKeepsTheFirstCycles) {
  TempDir tmp;
  const std::string dir = tmp.File("s");
  ASSERT_NO_FATAL_FAILURE(WriteSampleSession(dir, 5));
  const std::vector<std::string> old_lines = Lines(Slurp(dir + "/cycles.jsonl"));

  Result<SessionWriter> writer = SessionWriter::Resume(dir, 3);
  ASSERT_TRUE(writer.ok()) << writer.error();
  EXPECT_EQ(writer->cycles(), 3);
  // The kept lines are untouched; new cycles 3 and 4 replace the old ones.
  CycleRecord new3 = SampleRecord(7);
  new3.cycle = 3;
  ASSERT_TRUE(writer->Append(new3, SamplePair(7)).ok());
  ASSERT_FALSE(writer->Append(SampleRecord(3), SamplePair(3)).ok());  // 3 again
  CycleRecord new4 = SampleRecord(4);
  ASSERT_TRUE(writer->Append(new4, SamplePair(4)).ok());

  Result<Session> session = ReadSession(dir);
  ASSERT_TRUE(session.ok()) << session.error();
  ASSERT_EQ(session->cycles.size(), 5u);
  const std::vector<std::string> new_lines = Lines(Slurp(dir + "/cycles.jsonl"));
  for (int k = 0; k < 3; ++k) EXPECT_EQ(new_lines[k], old_lines[k]);
  ExpectSameRecord(session->cycles[3], new3);
  ExpectSameRecord(session->cycles[4], new4);
  Result<robot::ImagePair> images = LoadCycleImages(dir, session->cycles[3]);
  ASSERT_TRUE(images.ok()) << images.error();
  EXPECT_TRUE(SameBytes(images->lower, SamplePair(7).lower));
}

TEST(SessionWriter, ResumeRefusesMoreCyclesThanComplete) {
  TempDir tmp;
  const std::string dir = tmp.File("s");
  ASSERT_NO_FATAL_FAILURE(WriteSampleSession(dir, 2));
  for (int keep : {-1, 3}) {
    Result<SessionWriter> w = SessionWriter::Resume(dir, keep);
    ASSERT_FALSE(w.ok());
    EXPECT_CONTAINS(w.error(), dir + "/cycles.jsonl: cannot resume after " + std::to_string(keep) +
                                   " cycles: the file holds 2 complete cycles");
  }
  Result<SessionWriter> none = SessionWriter::Resume(tmp.File("absent"), 0);
  ASSERT_FALSE(none.ok());
  EXPECT_CONTAINS(none.error(), tmp.File("absent") + "/session.json: cannot read the file");
  ASSERT_TRUE(SessionWriter::Resume(dir, 0).ok());
  EXPECT_EQ(Slurp(dir + "/cycles.jsonl"), "");
}

TEST(SessionFile, PartialLastLineIsTheCycleInFlight) {
  TempDir tmp;
  const std::string dir = tmp.File("s");
  ASSERT_NO_FATAL_FAILURE(WriteSampleSession(dir, 4));
  const std::string path = dir + "/cycles.jsonl";
  const std::string text = Slurp(path);
  const std::vector<std::string> lines = Lines(text);
  // A crash in the middle of the last line, and one just before its newline (the line is whole
  // JSON, but it was never finished).
  for (const std::string& partial : {lines[3].substr(0, lines[3].size() / 2), lines[3]}) {
    Spit(path, JoinLines({lines[0], lines[1], lines[2]}) + partial);
    Result<Session> session = ReadSession(dir);
    ASSERT_TRUE(session.ok()) << session.error();
    EXPECT_TRUE(session->dropped_partial_line);
    EXPECT_EQ(session->cycles.size(), 3u);
  }
  // Resuming after every complete cycle removes the partial line.
  Result<SessionWriter> writer = SessionWriter::Resume(dir, 3);
  ASSERT_TRUE(writer.ok()) << writer.error();
  ASSERT_TRUE(writer->Append(SampleRecord(3), SamplePair(3)).ok());
  Result<Session> session = ReadSession(dir);
  ASSERT_TRUE(session.ok()) << session.error();
  EXPECT_FALSE(session->dropped_partial_line);
  EXPECT_EQ(session->cycles.size(), 4u);
  EXPECT_EQ(Slurp(path), text);
}

// Each case edits line `line` (1-based) of a 3-cycle session's cycles.jsonl; the message must
// name the file and line (and the cycle when the line says which) and the field.
TEST(SessionFile, BrokenCycleLinesNameFileLineCycleAndField) {
  TempDir tmp;
  const std::string dir = tmp.File("s");
  ASSERT_NO_FATAL_FAILURE(WriteSampleSession(dir, 3));
  const std::string path = dir + "/cycles.jsonl";
  const std::vector<std::string> valid = Lines(Slurp(path));
  struct Case {
    std::string name;
    int line;
    std::function<void(Json&)> edit_json;  // or, when empty, the line's new text:
    std::string text;
    std::string expected;  // after "<path>: line <line>"
  };
  const std::vector<Case> cases = {
      {"garbage", 2, nullptr, "{\"cycle\": 1, oops", ", column 14: invalid JSON"},
      {"not an object", 2, nullptr, "[1, 2]", ": expected an object, got an array of 2 elements"},
      {"empty line", 2, nullptr, "", ": expected a cycle record (a JSON object), got an empty line"},
      {"wrong type", 2, [](Json& j) { j["timestamp_s"] = "soon"; },
       "", " (cycle 1): timestamp_s: expected a finite number, got a string \"soon\""},
      {"unknown key", 2, [](Json& j) { j["colour"] = 1; }, "", " (cycle 1): colour: unknown key; expected only cycle,"},
      {"missing key", 2, [](Json& j) { j.erase("pose"); }, "", " (cycle 1): pose: expected an object, the key is missing"},
      {"out of order", 3, [](Json& j) { j["cycle"] = 5; },
       "", " (cycle 5): cycle: expected 2 (cycles are numbered 0, 1, 2, ... in file order), got 5"},
      {"repeated", 3, [](Json& j) { j["cycle"] = 1; }, "", " (cycle 1): cycle: expected 2"},
      {"short point", 2, [](Json& j) { j["points"][2].erase(8); },
       "", " (cycle 1): points[2]: expected a point [u, v, u_int, v_int, azimuth_deg, x_local, y_local, x_gcs, "
           "y_gcs], an array of 9 finite numbers, got an array of 8 elements"},
      {"fractional pixel", 2, [](Json& j) { j["points"][0][3] = 200.5; },
       "", " (cycle 1): points[0][3]: expected v_int, the integer pixel of the edge, got the number 200.5"},
      {"index out of range", 2, [](Json& j) { j["left_wall_points"][0] = -1; },
       "", " (cycle 1): left_wall_points[0]: expected an index into points (0 to 2), got -1"},
      {"floor edge index", 2, [](Json& j) { j["floor_edge_points"][0] = 3; },
       "", " (cycle 1): floor_edge_points[0]: expected an index into points (0 to 2), got 3"},
      {"distance type", 1, [](Json& j) { j["distances"]["front"] = "far"; },
       "", " (cycle 0): distances.front: expected a distance in cm, or null when the wall was not detected"},
      {"pose field", 1, [](Json& j) { j["odometry"].erase("heading_deg"); },
       "", " (cycle 0): odometry.heading_deg: expected a finite number, the key is missing"},
      {"stop", 3, [](Json& j) { j["stop"] = "tired"; },
       "", " (cycle 2): stop: expected one of \"none\", \"back_at_start\", \"collision\", \"capture_failed\", "
           "\"wall_lost\", \"cycle_limit\", \"looping\", \"blocked\", got a string \"tired\""},
      {"bumped", 1, [](Json& j) { j["bumped"] = 0; }, "", " (cycle 0): bumped: expected true or false, got the number 0"},
      {"one image", 1, [](Json& j) { j.erase("upper_image"); }, "", " (cycle 0): upper_image: expected a file name"},
      {"failures", 1, [](Json& j) { j["capture_failures"] = -2; }, "", " (cycle 0): capture_failures: expected a count >= 0"},
      {"range scale", 1, [](Json& j) { j["range_scale"] = 1.5; },
       "", " (cycle 0): range_scale: expected a number in (0, 1] (the floor points' range scale), got 1.5"},
      {"parallax ratio", 1, [](Json& j) { j["parallax_ratio"] = "fast"; },
       "", " (cycle 0): parallax_ratio: expected a finite number, got a string \"fast\""},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    std::vector<std::string> lines = valid;
    if (c.edit_json) {
      Json j = *ParseStrictJson(lines[c.line - 1], "line");
      c.edit_json(j);
      lines[c.line - 1] = j.dump();
    } else {
      lines[c.line - 1] = c.text;
    }
    Spit(path, JoinLines(lines));
    Result<Session> session = ReadSession(dir);
    ASSERT_FALSE(session.ok());
    EXPECT_EQ(session.error().rfind(path + ": line " + std::to_string(c.line), 0), 0u) << session.error();
    EXPECT_CONTAINS(session.error(), path + ": line " + std::to_string(c.line) + c.expected);
  }
  {  // A number too large for a double: the column is within the line.
    std::vector<std::string> lines = valid;
    Replace(lines[1], "\"timestamp_s\":1.35", "\"timestamp_s\":1e999");
    Spit(path, JoinLines(lines));
    Result<Session> session = ReadSession(dir);
    ASSERT_FALSE(session.ok());
    EXPECT_CONTAINS(session.error(), path + ": line 2: timestamp_s: expected a finite number, got 1e999 (column ");
  }
}

TEST(SessionFile, MissingOrBrokenHeaderAndRig) {
  TempDir tmp;
  const std::string dir = tmp.File("s");
  ASSERT_NO_FATAL_FAILURE(WriteSampleSession(dir, 1));
  const std::string header = Slurp(dir + "/session.json");
  const std::string rig = Slurp(dir + "/rig.json");
  const auto expect_error = [&](const std::string& expected) {
    Result<Session> session = ReadSession(dir);
    ASSERT_FALSE(session.ok());
    EXPECT_CONTAINS(session.error(), expected);
  };

  std::filesystem::remove(dir + "/session.json");
  expect_error(dir + "/session.json: cannot read the file");
  std::string text = header;
  Replace(text, "omnihouse.session/2", "omnihouse.session/1");
  Spit(dir + "/session.json", text);
  expect_error(dir + "/session.json: format: expected \"omnihouse.session/2\", got a string \"omnihouse.session/1\"");
  text = header;
  Replace(text, "\"cycles\": \"cycles.jsonl\"", "\"cycles\": \"cycles.jsonl\", \"extra\": 1");
  Spit(dir + "/session.json", text);
  expect_error(dir + "/session.json: extra: unknown key");
  text = header;
  Replace(text, "\"cycles\": \"cycles.jsonl\"", "\"cycles\": \"cycles.jsonl\", \"simulation\": [1]");
  Spit(dir + "/session.json", text);
  expect_error(dir + "/session.json: simulation: expected an object");
  text = header;
  Replace(text, "\"cycles\": \"cycles.jsonl\"", "\"cycles\": \"cycles.jsonl\", \"detector\": \"sobel\"");
  Spit(dir + "/session.json", text);
  expect_error(dir + "/session.json: detector: expected one of \"otsu\", \"floor\", \"thesis\", got \"sobel\"");
  Spit(dir + "/session.json", header.substr(0, header.size() / 2));
  expect_error(dir + "/session.json: line ");
  Spit(dir + "/session.json", header);

  std::filesystem::remove(dir + "/rig.json");
  expect_error(dir + "/rig.json: cannot read the file");
  text = rig;
  Replace(text, "\"focal_height\": 35", "\"focal_height\": \"35\"");
  Spit(dir + "/rig.json", text);
  expect_error(dir + "/rig.json: cameras.lower.focal_height: expected a finite number");
  Spit(dir + "/rig.json", rig);

  std::filesystem::remove(dir + "/cycles.jsonl");
  expect_error(dir + "/cycles.jsonl: cannot read the file");
}

TEST(SessionFile, BadImagesNameCycleAndFile) {
  TempDir tmp;
  const std::string dir = tmp.File("s");
  ASSERT_NO_FATAL_FAILURE(WriteSampleSession(dir, 2));
  Result<Session> session = ReadSession(dir);
  ASSERT_TRUE(session.ok()) << session.error();
  const CycleRecord& record = session->cycles[1];
  const std::string lower = dir + "/images/cycle-0001.lower.png";
  const std::string upper = dir + "/images/cycle-0001.upper.png";
  const std::string good_lower = Slurp(lower), good_upper = Slurp(upper);
  const auto expect_error = [&](const std::string& expected) {
    Result<robot::ImagePair> images = LoadCycleImages(dir, record);
    ASSERT_FALSE(images.ok());
    EXPECT_CONTAINS(images.error(), expected);
    Spit(lower, good_lower);
    Spit(upper, good_upper);
  };

  std::filesystem::remove(lower);
  expect_error(lower + ": cycle 1: the lower image is missing");
  Spit(upper, good_upper.substr(0, good_upper.size() / 2));
  expect_error(upper + ": cycle 1: the upper image is truncated");
  // Intact end, garbage inside: OpenCV cannot decode it.
  std::string corrupt = good_lower;
  for (size_t i = 8; i + 12 < corrupt.size(); ++i) corrupt[i] = static_cast<char>(i * 7);
  Spit(lower, corrupt);
  expect_error(lower + ": cycle 1: the lower image cannot be decoded");
  cv::Mat wide;
  SamplePair(1).upper.convertTo(wide, CV_16U, 256);
  ASSERT_TRUE(cv::imwrite(upper, wide));
  expect_error(upper + ": cycle 1: the upper image is of type CV_16UC1; expected 8-bit grey or BGR");
  ASSERT_TRUE(cv::imwrite(upper, NoiseImage(20, 10, CV_8UC1, 3)));
  expect_error(upper + ": cycle 1: the upper image is 20x10 px, the lower one (images/cycle-0001.lower.png) 64x48");
  Spit(lower, "");
  expect_error(lower + ": cycle 1: the lower image is truncated");

  Result<robot::ImagePair> images = LoadCycleImages(dir, record);
  ASSERT_TRUE(images.ok()) << images.error();
}

// ---------------------------------------------------------------------------------------------
// Replay.

// A small hand-made survey: commands with zero parts, capture failures, a bump on the last cycle.
std::vector<CycleRecord> HandMadeCycles() {
  std::vector<CycleRecord> cycles(4);
  for (int k = 0; k < 4; ++k) {
    cycles[k].cycle = k;
    cycles[k].timestamp_s = 10.0 + k;
  }
  cycles[0].command = {2.0 * kDeg, 30.0, 0.0};
  cycles[1].capture_failures = 2;
  cycles[1].command = {0.0, 25.5, -std::numbers::pi / 2};
  cycles[2].command = {-1.25 * kDeg, 0.0, std::numbers::pi / 2};
  cycles[3].command = {0.5 * kDeg, 40.0, 0.0};
  // What the encoders counted in each part (a bump cut the last move short).
  cycles[0].ticks = {-170, 171, 9624, 9627, 0, 0};
  cycles[1].ticks = {0, 0, 8181, 8180, 26650, -26655};
  cycles[2].ticks = {106, -107, 0, 0, -26652, 26649};
  cycles[3].ticks = {-42, 43, 4100, 4096, 0, 0};
  cycles[3].bumped = true;
  cycles[3].stop = StopReason::kCollision;
  return cycles;
}

// Writes `cycles` with SamplePair images and reads the session back.
Session WriteAndRead(const std::string& dir, const std::vector<CycleRecord>& cycles) {
  Result<SessionWriter> writer = SessionWriter::Create(dir, RigFile{});
  EXPECT_TRUE(writer.ok()) << writer.error();
  for (const CycleRecord& c : cycles) {
    Result<bool> r = writer->Append(c, SamplePair(c.cycle));
    EXPECT_TRUE(r.ok()) << r.error();
  }
  Result<Session> session = ReadSession(dir);
  EXPECT_TRUE(session.ok()) << session.error();
  return *session;
}

TEST(RecordedSession, ReplaysCapturesAndMotionsInOrder) {
  TempDir tmp;
  const std::vector<CycleRecord> cycles = HandMadeCycles();
  const Session session = WriteAndRead(tmp.File("s"), cycles);
  RecordedCameraPair cameras(session);
  RecordedVehicle vehicle(session);
  // The encoders count, part by part, what the record logged.
  robot::WheelTicks expected;
  EXPECT_EQ(vehicle.Odometry(), expected);
  for (const CycleRecord& c : cycles) {
    SCOPED_TRACE("cycle " + std::to_string(c.cycle));
    for (int f = 0; f < c.capture_failures; ++f) EXPECT_FALSE(cameras.Capture().has_value());
    std::optional<robot::ImagePair> pair = cameras.Capture();
    ASSERT_TRUE(pair.has_value()) << cameras.problem();
    EXPECT_TRUE(SameBytes(pair->lower, SamplePair(c.cycle).lower));
    EXPECT_TRUE(SameBytes(pair->upper, SamplePair(c.cycle).upper));
    EXPECT_EQ(pair->timestamp_s, c.timestamp_s);
    // The survey loop: the command's non-zero parts in order, and a zero move it may issue.
    std::vector<robot::MotionStatus> status;
    const odometry::CycleTicks& t = c.ticks;
    if (c.command.adjust_rad != 0) {
      status.push_back(vehicle.Turn(c.command.adjust_rad));
      expected = {expected.left + t.adjust_left, expected.right + t.adjust_right};
      EXPECT_EQ(vehicle.Odometry(), expected);
    }
    if (c.command.forward_cm != 0) {
      status.push_back(vehicle.MoveForward(c.command.forward_cm));
      expected = {expected.left + t.forward_left, expected.right + t.forward_right};
      EXPECT_EQ(vehicle.Odometry(), expected);
    } else {
      EXPECT_FALSE(vehicle.MoveForward(0.0).bumped);
      EXPECT_EQ(vehicle.Odometry(), expected);  // a zero move counts nothing
    }
    if (c.command.turn_rad != 0) {
      status.push_back(vehicle.Turn(c.command.turn_rad));
      expected = {expected.left + t.turn_left, expected.right + t.turn_right};
    }
    for (size_t i = 0; i < status.size(); ++i) EXPECT_EQ(status[i].bumped, c.bumped && i + 1 == status.size()) << i;
    EXPECT_EQ(vehicle.Odometry(), expected);
  }
  EXPECT_TRUE(vehicle.problem().empty()) << vehicle.problem();
  EXPECT_TRUE(vehicle.finished());
  EXPECT_FALSE(cameras.Capture().has_value());
  EXPECT_TRUE(cameras.problem().empty()) << cameras.problem();
  EXPECT_EQ(cameras.next_cycle(), 4);
}

TEST(RecordedSession, DivergenceIsReportedAndStopsTheSurvey) {
  const std::vector<CycleRecord> cycles = HandMadeCycles();
  {
    RecordedVehicle vehicle(cycles);
    EXPECT_FALSE(vehicle.Turn(2.0 * kDeg).bumped);
    EXPECT_FALSE(vehicle.MoveForward(30.0 + 0.5e-9).bumped);  // within the tolerance
    const robot::WheelTicks before = vehicle.Odometry();
    EXPECT_TRUE(vehicle.MoveForward(25.4).bumped);
    EXPECT_EQ(vehicle.problem(), "cycle 1: expected MoveForward(25.5 cm) (the command's forward_cm), got MoveForward(25.4 cm)");
    EXPECT_TRUE(vehicle.MoveForward(25.5).bumped);  // stays stopped
    EXPECT_EQ(vehicle.Odometry(), before);
    EXPECT_CONTAINS(vehicle.problem(), "cycle 1:");
  }
  {
    RecordedVehicle vehicle(cycles);
    EXPECT_FALSE(vehicle.Turn(2.0 * kDeg).bumped);
    EXPECT_TRUE(vehicle.Turn(30.0).bumped);  // a turn where a move was logged
    EXPECT_CONTAINS(vehicle.problem(), "cycle 0: expected MoveForward(30 cm) (the command's forward_cm), got Turn(");
  }
  {
    RecordedVehicle vehicle(cycles);
    EXPECT_TRUE(vehicle.MoveForward(30.0).bumped);  // the adjustment was skipped
    EXPECT_CONTAINS(vehicle.problem(), "cycle 0: expected Turn(2 deg) (the command's adjust_rad)");
  }
  {
    RecordedVehicle vehicle(cycles);
    for (const CycleRecord& c : cycles) {
      if (c.command.adjust_rad != 0) vehicle.Turn(c.command.adjust_rad);
      if (c.command.forward_cm != 0) vehicle.MoveForward(c.command.forward_cm);
      if (c.command.turn_rad != 0) vehicle.Turn(c.command.turn_rad);
    }
    ASSERT_TRUE(vehicle.problem().empty()) << vehicle.problem();
    EXPECT_TRUE(vehicle.Turn(std::numbers::pi / 2).bumped);
    EXPECT_CONTAINS(vehicle.problem(), "after the last cycle (3): expected no more motion, got Turn(90 deg)");
  }
}

TEST(RecordedSession, CameraLoadErrorIsKept) {
  TempDir tmp;
  const std::string dir = tmp.File("s");
  const Session session = WriteAndRead(dir, HandMadeCycles());
  std::filesystem::remove(dir + "/images/cycle-0001.upper.png");
  RecordedCameraPair cameras(session);
  ASSERT_TRUE(cameras.Capture().has_value());
  EXPECT_FALSE(cameras.Capture().has_value());  // the two logged failures of cycle 1
  EXPECT_FALSE(cameras.Capture().has_value());
  EXPECT_TRUE(cameras.problem().empty());
  EXPECT_FALSE(cameras.Capture().has_value());
  EXPECT_CONTAINS(cameras.problem(), dir + "/images/cycle-0001.upper.png: cycle 1: the upper image is missing");
  EXPECT_FALSE(cameras.Capture().has_value());
  EXPECT_EQ(cameras.next_cycle(), 1);
}

}  // namespace
}  // namespace omnihouse::io
