// SPDX-License-Identifier: MIT
#include "omnihouse/io/drift_table_file.h"

#include <gtest/gtest.h>

#include "omnihouse/io/io_test_support.h"

namespace omnihouse::io {
namespace {

TEST(DriftTableFile, RowsBecomeTheirMeans) {
  const auto r = ParseDriftTableFile(R"({"format": "omnihouse.drift_table/1", "units": "cm", "rows": [
      {"distance": 30, "deviations": [0.1, 0.3]},
      {"distance": 90, "deviations": [1.5]},
      {"distance": 150, "deviations": [3.0, 3.4, 3.5]}]})",
                                     "t.json");
  ASSERT_TRUE(r) << r.error();
  ASSERT_EQ(r->rows.size(), 3u);
  EXPECT_DOUBLE_EQ(r->rows[0].deviation_cm, 0.2);
  EXPECT_DOUBLE_EQ(r->rows[1].distance_cm, 90.0);
  EXPECT_NEAR(r->rows[2].deviation_cm, 3.3, 1e-12);
  EXPECT_TRUE(r->taped.empty());
}

TEST(DriftTableFile, TapedLengthsAreKeptPerTrial) {
  const auto r = ParseDriftTableFile(R"({"format": "omnihouse.drift_table/1", "units": "cm", "rows": [
      {"distance": 30, "deviations": [0.1], "travelled": [30.2]},
      {"distance": 90, "deviations": [1.5]},
      {"distance": 150, "deviations": [3.0], "travelled": [150.9, 151.1]}]})",
                                     "t.json");
  ASSERT_TRUE(r) << r.error();
  ASSERT_EQ(r->taped.size(), 3u);
  EXPECT_EQ(r->taped[0].commanded_cm, 30.0);
  EXPECT_EQ(r->taped[0].travelled_cm, 30.2);
  EXPECT_EQ(r->taped[2].commanded_cm, 150.0);
  EXPECT_EQ(r->taped[2].travelled_cm, 151.1);
}

TEST(DriftTableFile, ErrorsNameTheField) {
  auto error_of = [](const std::string& rows) {
    const auto r = ParseDriftTableFile(R"({"format": "omnihouse.drift_table/1", "units": "cm", "rows": )" + rows + "}", "t.json");
    return r ? std::string("accepted") : r.error();
  };
  EXPECT_CONTAINS(error_of(R"([{"distance": 30, "deviations": [0.1]}])"), "t.json: rows: expected at least 3 distances");
  EXPECT_CONTAINS(error_of(R"([{"distance": -3, "deviations": [0.1]}])"), "t.json: rows[0].distance: expected a distance in (0, 1000] cm, got -3");
  EXPECT_CONTAINS(error_of(R"([{"distance": 30, "deviations": []}])"), "rows[0].deviations: expected at least one");
  EXPECT_CONTAINS(error_of(R"([{"distance": 30, "deviations": [1]}, {"distance": 30, "deviations": [1]}])"),
                  "rows[1].distance: 30 cm is given twice");
  EXPECT_CONTAINS(error_of(R"([{"distance": 30, "deviation": [1]}])"), "rows[0]");
  EXPECT_CONTAINS(error_of(R"([{"distance": 30, "deviations": [1e300]}])"),
                  "rows[0].deviations: expected deviations within half the distance (15 cm), got 1e+300");
  EXPECT_CONTAINS(error_of(R"([{"distance": 1e200, "deviations": [1]}])"), "rows[0].distance: expected a distance in (0, 1000] cm");
  EXPECT_CONTAINS(error_of(R"([{"distance": 100, "deviations": [1], "travelled": [85]}])"),
                  "rows[0].travelled: expected taped lengths within 10 % of the distance (90 to 110 cm), got 85");
  EXPECT_CONTAINS(error_of(R"([{"distance": 100, "deviations": [1], "travelled": "100"}])"), "rows[0].travelled");
}

}  // namespace
}  // namespace omnihouse::io
