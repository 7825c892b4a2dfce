// SPDX-License-Identifier: MIT
#include "omnihouse/viewer/viewer_bundle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <string>

namespace omnihouse::viewer {
namespace {

std::string Lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

TEST(ViewerBundle, EmbedsTheBuiltScriptByteForByte) {
  std::ifstream file(OMNIHOUSE_VIEWER_BUNDLE_FILE, std::ios::binary);
  ASSERT_TRUE(file) << OMNIHOUSE_VIEWER_BUNDLE_FILE;
  std::ostringstream bytes;
  bytes << file.rdbuf();
  // Compared without printing 650 KB on a mismatch.
  const std::string_view embedded = ViewerScript();
  const std::string built = bytes.str();
  ASSERT_EQ(embedded.size(), built.size());
  const auto [at, unused] = std::mismatch(embedded.begin(), embedded.end(), built.begin());
  EXPECT_TRUE(at == embedded.end()) << "first difference at byte " << (at - embedded.begin());
}

TEST(ViewerBundle, IsOneScriptThatSetsUpTheViewer) {
  const std::string_view script = ViewerScript();
  ASSERT_GT(script.size(), 100'000u);  // three.js is in it
  EXPECT_TRUE(script.starts_with("(()=>{")) << script.substr(0, 40);  // an IIFE, no imports left
  EXPECT_NE(script.find("omnihouseViewer"), std::string_view::npos);
  EXPECT_NE(script.find("omnihouse-glb"), std::string_view::npos);
  EXPECT_EQ(script.find("import "), std::string_view::npos);
}

TEST(ViewerBundle, CanBeInlinedInAScriptElement) {
  const std::string lower = Lower(ViewerScript());
  EXPECT_EQ(lower.find("</script"), std::string::npos);
  EXPECT_EQ(lower.find("<!--"), std::string::npos);
  EXPECT_TRUE(std::all_of(lower.begin(), lower.end(), [](unsigned char c) { return c < 0x80 && c != 0; }));
}

}  // namespace
}  // namespace omnihouse::viewer
