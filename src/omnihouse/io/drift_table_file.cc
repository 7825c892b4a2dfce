// SPDX-License-Identifier: MIT
#include "omnihouse/io/drift_table_file.h"

#include <cmath>
#include <set>

#include "omnihouse/io/json_fields.h"

namespace omnihouse::io {
namespace {

Result<DriftTable> ParseDocument(const Json& doc, const std::string& source) {
  JsonReader reader(source);
  ObjectFields root(reader, doc, "");
  if (!root.Tag("format", kDriftTableFormat)) return Result<DriftTable>::Error(reader.error());
  root.Tag("units", "cm");
  DriftTable table;
  std::vector<odometry::DriftSample>& samples = table.rows;
  std::set<double> distances;
  if (const Json* rows = root.Array("rows", "rows of {\"distance\", \"deviations\"}")) {
    for (size_t k = 0; k < rows->size() && reader.ok(); ++k) {
      ObjectFields row(reader, (*rows)[k], ElementPath("rows", k));
      odometry::DriftSample s;
      std::vector<double> trials, travelled;
      row.Number("distance", &s.distance_cm);
      row.NumberList("deviations", &trials);
      if (row.Has("travelled")) row.NumberList("travelled", &travelled);
      if (!row.Finish()) break;
      if (!(s.distance_cm > 0 && s.distance_cm <= 1000))
        row.Fail("distance", "expected a distance in (0, 1000] cm, got " + FormatNumber(s.distance_cm));
      else if (!distances.insert(s.distance_cm).second)
        row.Fail("distance", FormatNumber(s.distance_cm) + " cm is given twice; put every trial of a distance in one row");
      else if (trials.empty()) row.Fail("deviations", "expected at least one measured deviation in cm");
      if (!reader.ok()) break;
      double sum = 0;
      for (const double t : trials) {
        if (!(std::abs(t) <= 0.5 * s.distance_cm)) {
          row.Fail("deviations", "expected deviations within half the distance (" + FormatNumber(0.5 * s.distance_cm) +
                                     " cm), got " + FormatNumber(t));
          break;
        }
        sum += t;
      }
      const double margin = 0.1 * s.distance_cm;  // a taped length within 10 % of the distance
      // The bounds as a person writes them (110, not 110.00000000000001).
      auto rounded = [](double cm) { return FormatNumber(std::round(cm * 1e4) / 1e4); };
      for (const double t : travelled) {
        if (!(std::abs(t - s.distance_cm) <= margin)) {
          row.Fail("travelled", "expected taped lengths within 10 % of the distance (" + rounded(s.distance_cm - margin) +
                                    " to " + rounded(s.distance_cm + margin) + " cm), got " + FormatNumber(t));
          break;
        }
        table.taped.push_back({s.distance_cm, t});
      }
      if (!reader.ok()) break;
      s.deviation_cm = sum / static_cast<double>(trials.size());
      samples.push_back(s);
    }
  }
  root.Finish();
  if (reader.ok() && samples.size() < 3)
    root.Fail("rows", "expected at least 3 distances to fit the drift curve, got " + std::to_string(samples.size()));
  if (!reader.ok()) return Result<DriftTable>::Error(reader.error());
  return table;
}

}  // namespace

Result<DriftTable> ParseDriftTableFile(std::string_view text, std::string_view source) {
  return ParseAndRead<DriftTable>(text, source, "drift table", ParseDocument);
}

Result<DriftTable> ReadDriftTableFile(const std::string& path) {
  Result<std::string> text = ReadTextFile(path);
  if (!text) return Result<DriftTable>::Error(text.error());
  return ParseDriftTableFile(*text, path);
}

}  // namespace omnihouse::io
