// SPDX-License-Identifier: MIT
#include "omnihouse/report/served_files.h"

#include <fstream>

#include <gtest/gtest.h>

#include "omnihouse/io/io_test_support.h"

namespace omnihouse::report {
namespace {

namespace fs = std::filesystem;
using Status = ServedFile::Status;

TEST(ResolveServedFile, ServesOnlyRegularFilesInsideTheRoot) {
  const io::testing::TempDir tmp;
  const fs::path& base = tmp.path();
  fs::create_directories(base / "out" / "session");
  std::ofstream(base / "out" / "report.html") << "<html></html>";
  std::ofstream(base / "out" / "session" / "cycles.jsonl") << "{}";
  std::ofstream(base / "secret.txt") << "secret";
  fs::create_symlink(base / "secret.txt", base / "out" / "link.txt");
  fs::create_symlink(base / "out" / "report.html", base / "out" / "inside.html");
  const fs::path root = base / "out";

  EXPECT_EQ(ResolveServedFile(root, "/report.html").status, Status::kOk);
  EXPECT_EQ(ResolveServedFile(root, "/").path.filename(), "report.html");
  EXPECT_EQ(ResolveServedFile(root, "/session/cycles.jsonl").status, Status::kOk);
  EXPECT_EQ(ResolveServedFile(root, "/inside.html").status, Status::kOk);     // a symlink within
  EXPECT_EQ(ResolveServedFile(root, "/../secret.txt").status, Status::kForbidden);
  EXPECT_EQ(ResolveServedFile(root, "/session/../../secret.txt").status, Status::kForbidden);
  EXPECT_EQ(ResolveServedFile(root, "//etc/passwd").status, Status::kForbidden);
  EXPECT_EQ(ResolveServedFile(root, "/link.txt").status, Status::kForbidden);  // a symlink out
  EXPECT_EQ(ResolveServedFile(root, "/..\\secret.txt").status, Status::kForbidden);
  EXPECT_EQ(ResolveServedFile(root, "relative").status, Status::kForbidden);
  EXPECT_EQ(ResolveServedFile(root, "/missing.html").status, Status::kNotFound);
  EXPECT_EQ(ResolveServedFile(root, "/session").status, Status::kNotFound);   // a folder
  EXPECT_EQ(ContentTypeOf("a/house.glb"), "model/gltf-binary");
  EXPECT_EQ(ContentTypeOf("report.html"), "text/html; charset=utf-8");
}

}  // namespace
}  // namespace omnihouse::report
