// SPDX-License-Identifier: MIT
#include "omnihouse/io/json_fields.h"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "omnihouse/io/io_test_support.h"

namespace omnihouse::io {
namespace {

std::string ParseError(std::string_view text) {
  Result<Json> r = ParseStrictJson(text, "doc.json");
  EXPECT_FALSE(r.ok()) << text;
  return r.error();
}

TEST(ParseStrictJson, ReadsValidJsonKeepingKeyOrder) {
  Result<Json> r = ParseStrictJson(R"({"z": 1, "a": [1.5, -2e3, "s", true, null], "m": {}})", "doc.json");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->begin().key(), "z");
  EXPECT_EQ((*r)["a"][1].get<double>(), -2000.0);
  EXPECT_TRUE((*r)["m"].is_object());
}

TEST(ParseStrictJson, TruncatedDocumentNamesLineColumnAndPath) {
  const std::string e = ParseError("{\n  \"cameras\": {\n    \"lower\": {\"a\": 1,\n");
  EXPECT_CONTAINS(e, "doc.json: line 4, column 1: invalid JSON");
  EXPECT_CONTAINS(e, "in cameras.lower");
}

TEST(ParseStrictJson, SyntaxErrorNamesItsLineAndColumn) {
  EXPECT_CONTAINS(ParseError("{\n  \"a\": 1,\n  \"b\": ]\n}"), "line 3, column 8");
  EXPECT_CONTAINS(ParseError("{\"a\": [1, 2,]}"), "line 1, column 13");
  EXPECT_CONTAINS(ParseError(""), "doc.json: line 1, column 1: invalid JSON");
}

TEST(ParseStrictJson, RejectsCommentsNaNAndTrailingGarbage) {
  ParseError("{\"a\": 1} // note");
  ParseError("{/* c */ \"a\": 1}");
  ParseError("{\"a\": NaN}");
  ParseError("{\"a\": 1} {}");
}

TEST(ParseStrictJson, OverflowingNumberNamesItsField) {
  const std::string e = ParseError("{\"m\": {\"focal_px\": 1e999}}");
  EXPECT_CONTAINS(e, "doc.json: m.focal_px: expected a finite number, got 1e999");
  EXPECT_CONTAINS(ParseError("{\"l\": [{\"p\": [1, -1e400]}]}"), "l[0].p[1]: expected a finite number");
}

TEST(ParseStrictJson, RejectsDuplicateKeys) {
  EXPECT_CONTAINS(ParseError("{\"v\": {\"a\": 1, \"a\": 2}}"), "doc.json: v.a: duplicate key \"a\"");
}

TEST(ParseStrictJson, RejectsDeepNesting) {
  EXPECT_CONTAINS(ParseError(std::string(1000, '[') + std::string(1000, ']')), "nesting deeper");
}

TEST(FormatJson, RoundTripsAndKeepsShortContainersOnOneLine) {
  Json j = Json::object();
  j["format"] = "x/1";
  j["size"] = {640, 480};
  j["a"] = 2.8;
  j["whole"] = 44.0;
  j["tiny"] = 1e-7;
  j["nested"] = {{"k", {1.0, 2.5}}, {"s", "q\"uote"}};
  Json long_list = Json::array();
  for (int i = 0; i < 100; ++i) long_list.push_back(i * 0.1);
  j["list"] = long_list;
  const std::string text = FormatJson(j);
  EXPECT_CONTAINS(text, "\"size\": [640, 480]");
  EXPECT_CONTAINS(text, "\"whole\": 44,");
  EXPECT_CONTAINS(text, "\"a\": 2.8,");
  for (size_t start = 0, end; (end = text.find('\n', start)) != std::string::npos; start = end + 1) {
    EXPECT_LE(end - start, 100u) << text.substr(start, end - start);
  }
  Result<Json> back = ParseStrictJson(text, "formatted");
  ASSERT_TRUE(back.ok()) << back.error() << "\n" << text;
  EXPECT_EQ(*back, j);
}

TEST(FormatJson, DoublesReadBackExactly) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  Json j = Json::array();
  for (int i = 0; i < 500; ++i) j.push_back(u(rng) * std::pow(10.0, static_cast<int>(i % 40) - 20));
  Result<Json> back = ParseStrictJson(FormatJson(j), "formatted");
  ASSERT_TRUE(back.ok()) << back.error();
  for (size_t i = 0; i < j.size(); ++i) EXPECT_EQ((*back)[i].get<double>(), j[i].get<double>());
}

TEST(FileDegrees, DecimalDegreesRoundTripExactlyAndReadWell) {
  EXPECT_EQ(FileDegreesFromRadians(RadiansFromFileDegrees(-65.0)), -65.0);
  EXPECT_EQ(FileDegreesFromRadians(RadiansFromFileDegrees(10.0)), 10.0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-89.0, 89.0);
  for (int i = 0; i < 1000; ++i) {
    const double rad = RadiansFromFileDegrees(u(rng));
    const double back = RadiansFromFileDegrees(FileDegreesFromRadians(rad));
    EXPECT_NEAR(back, rad, 4e-16 * std::max(1.0, std::abs(rad)));
  }
}

TEST(ObjectFields, NamesMissingWrongAndUnknownFields) {
  const Json doc = *ParseStrictJson(R"({"m": {"a": "x", "b": 2, "extra": 0}, "n": 3.5})", "f.json");
  {
    JsonReader reader("f.json");
    ObjectFields root(reader, doc, "");
    ObjectFields m = root.Object("m");
    double a = 0;
    EXPECT_FALSE(m.Number("a", &a));
    EXPECT_EQ(reader.error(), "f.json: m.a: expected a finite number, got a string \"x\"");
  }
  {
    JsonReader reader("f.json");
    ObjectFields root(reader, doc, "");
    double b = 0;
    root.Object("m").Number("zz", &b);
    EXPECT_EQ(reader.error(), "f.json: m.zz: expected a finite number, the key is missing");
  }
  {
    JsonReader reader("f.json");
    ObjectFields root(reader, doc, "");
    ObjectFields m = root.Object("m");
    double b = 0;
    std::string a;
    m.String("a", &a);
    m.Number("b", &b);
    EXPECT_FALSE(m.Finish());
    EXPECT_CONTAINS(reader.error(), "f.json: m.extra: unknown key; expected only a, b");
  }
  {
    JsonReader reader("f.json");
    ObjectFields root(reader, doc, "");
    int n = 0;
    root.Int("n", &n);
    EXPECT_EQ(reader.error(), "f.json: n: expected an integer, got the number 3.5");
  }
}

TEST(ObjectFields, FirstErrorWinsAndLaterReadsDoNothing) {
  const Json doc = *ParseStrictJson(R"({"a": true, "b": 1})", "f.json");
  JsonReader reader("f.json");
  ObjectFields root(reader, doc, "");
  double a = 0, b = 0;
  EXPECT_FALSE(root.Number("a", &a));
  EXPECT_FALSE(root.Number("b", &b));
  EXPECT_EQ(b, 0.0);
  EXPECT_EQ(reader.error(), "f.json: a: expected a finite number, got true");
}

TEST(ObjectFields, ChoiceImageSizeAndNumbers) {
  const Json doc = *ParseStrictJson(R"({"mount": "sideways", "size": [640, -1], "p": [1, 2, "3"]})", "f.json");
  {
    JsonReader reader("f.json");
    int k = 0;
    ObjectFields(reader, doc, "").Choice("mount", {"upright", "inverted"}, &k);
    EXPECT_EQ(reader.error(), "f.json: mount: expected one of \"upright\", \"inverted\", got a string \"sideways\"");
  }
  {
    JsonReader reader("f.json");
    int w = 0, h = 0;
    ObjectFields(reader, doc, "").ImageSize("size", &w, &h);
    EXPECT_CONTAINS(reader.error(), "f.json: size[1]: expected a positive integer (px), got the number -1");
  }
  {
    JsonReader reader("f.json");
    double p[3];
    ObjectFields(reader, doc, "").Numbers("p", p, "[x, y, z]");
    EXPECT_CONTAINS(reader.error(), "f.json: p[2]: expected a finite number, got a string \"3\"");
  }
  {
    JsonReader reader("f.json");
    double p[2];
    ObjectFields(reader, doc, "").Numbers("p", p, "[u, v]");
    EXPECT_CONTAINS(reader.error(), "f.json: p: expected [u, v], an array of 2 finite numbers, got an array of 3");
  }
}

TEST(ObjectFields, FailCheckNamesTheFieldTheMessageIsAbout) {
  const Json doc = *ParseStrictJson(R"({"rim_radius": 1, "min_elevation_deg": 2, "c": 3})", "f.json");
  const auto field_of = [&](std::string_view message) {
    JsonReader reader("f.json");
    ObjectFields f(reader, doc, "cam");
    double x;
    f.Number("rim_radius", &x);
    f.Number("min_elevation_deg", &x);
    f.Number("c", &x);
    f.FailCheck(message);
    return reader.error();
  };
  EXPECT_EQ(field_of("rim_radius is too large"), "f.json: cam.rim_radius: rim_radius is too large");
  EXPECT_EQ(field_of("min_elevation must be below"), "f.json: cam.min_elevation_deg: min_elevation must be below");
  EXPECT_EQ(field_of("c must equal"), "f.json: cam.c: c must equal");
  EXPECT_EQ(field_of("the rim must lie inside"), "f.json: cam: the rim must lie inside");
}

TEST(TextFiles, WriteThenReadAndMissingFile) {
  const testing::TempDir dir;
  const std::string path = dir.File("a.json");
  ASSERT_EQ(WriteTextFile(path, "{\"a\": 1}\n"), "");
  Result<Json> r = ReadStrictJsonFile(path);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ((*r)["a"], 1);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  Result<Json> missing = ReadStrictJsonFile(dir.File("nope.json"));
  EXPECT_CONTAINS(missing.error(), "nope.json: cannot read the file");
  EXPECT_CONTAINS(ReadStrictJsonFile(dir.path().string()).error(), "is a directory");
  EXPECT_NE(WriteTextFile(dir.File("no_such_dir/b.json"), "x"), "");
}

}  // namespace
}  // namespace omnihouse::io
