// SPDX-License-Identifier: MIT
#pragma once

// What the io tests share: a temporary folder per test, whole-file reads and writes, and the
// table-driven "broken file" check of the readers. Header-only; for *_test.cc files only.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "omnihouse/io/json_fields.h"

// EXPECT_CONTAINS(text, part): the message names what it should (prints the whole text if not).
#define EXPECT_CONTAINS(text, part) EXPECT_NE(std::string(text).find(part), std::string::npos) << (text)

namespace omnihouse::io::testing {

// A fresh folder per test, named after the test and the process, removed afterwards. Construct it
// inside a test (or a fixture), where GoogleTest knows the current test.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() / ("omnihouse_io_test_" + std::string(info->test_suite_name()) + "_" +
                                                      std::string(info->name()) + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // The path of `name` inside the folder (the file need not exist).
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// The whole file as bytes ("" if it cannot be read).
inline std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes `text` to `path` as bytes, replacing the file.
inline void Spit(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// Replaces the first `from` in `text` by `to`; a failure if there is none.
inline void Replace(std::string& text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

// One broken variant of a valid file and what its message must name.
struct BrokenCase {
  std::string name;                                 // also the file name; "truncated" expects a syntax error
  std::function<void(Json&)> edit_json;             // applied to the valid document
  std::function<void(std::string&)> edit_text;      // then to its text (for what JSON cannot hold)
  std::vector<std::string> expected;                // substrings of the message; ":..." follows the file name
};

// Writes each case (the valid document edited, formatted) into `dir` and expects `read(path)` to
// fail with a message that starts with the path and contains every expected part. The case named
// "truncated" must also name the last line of its text and a column. Wrap the call in
// ASSERT_NO_FATAL_FAILURE to stop the test at the first fatal failure.
template <typename ReadFile>
void ExpectBrokenFilesFail(const TempDir& dir, const Json& valid, const std::vector<BrokenCase>& cases, ReadFile read) {
  for (const BrokenCase& c : cases) {
    SCOPED_TRACE(c.name);
    Json doc = valid;
    if (c.edit_json) c.edit_json(doc);
    std::string text = FormatJson(doc);
    if (c.edit_text) c.edit_text(text);
    const std::string path = dir.File(c.name + ".json");
    Spit(path, text);
    const auto r = read(path);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().rfind(path, 0), 0u) << r.error();
    for (const std::string& e : c.expected) EXPECT_CONTAINS(r.error(), e[0] == ':' ? path + e : e);
    if (c.name == "truncated") {
      EXPECT_CONTAINS(r.error(), ": line " + std::to_string(std::count(text.begin(), text.end(), '\n') + 1) + ", column");
    }
  }
}

}  // namespace omnihouse::io::testing
