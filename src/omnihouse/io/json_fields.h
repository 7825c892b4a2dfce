// SPDX-License-Identifier: MIT
#pragma once

// Strict JSON reading and tidy JSON writing for the io readers and writers (an io-internal helper:
// the public io headers do not include it, so nlohmann stays out of them).
//
// Reading is error-accumulating rather than throwing: a JsonReader keeps the first error, as
// "<source>: <field as a JSON path>: <what was expected>", and every accessor does nothing and
// returns false once an error is recorded. A reader therefore reads straight through and checks
// ok() where later steps need earlier values:
//
//   JsonReader reader("rig.json");
//   ObjectFields root(reader, doc, "");
//   ObjectFields mirror = root.Object("cameras").Object("lower").Object("mirror");
//   mirror.Number("focal_px", &options.focal_px);   // "rig.json: cameras.lower.mirror.focal_px: ..."
//   mirror.Finish();                                // unknown keys are errors
//   if (!reader.ok()) return Result<Foo>::Error(reader.error());

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "omnihouse/geometry/result.h"

namespace omnihouse::io {

// Documents keep their keys in file order (so free-form objects are kept as given).
using Json = nlohmann::ordered_json;

// A JSON value held opaquely, so that a public io header can pass one along without including
// nlohmann (it forward-declares JsonNode).
struct JsonNode {
  Json value;
};

// Degrees in files, radians in code: every reader converts with RadiansFromFileDegrees, and every
// writer with FileDegreesFromRadians, which picks the shortest decimal that converts back to
// exactly `rad` (so -65 degrees is written as -65 and round trips are exact) when one exists.
double RadiansFromFileDegrees(double deg);
double FileDegreesFromRadians(double rad);

// Parses strict JSON (RFC 8259: no comments, no trailing commas, no NaN) and also rejects
// duplicate keys, numbers that overflow a double and nesting deeper than 200. Syntax errors name
// the line and column (1-based) and the JSON path being read, e.g.
// "rig.json: line 12, column 1: invalid JSON (unexpected end of input; expected '}'), in cameras.upper".
// `source` names the input in messages. Never throws.
Result<Json> ParseStrictJson(std::string_view text, std::string_view source);
// As ParseStrictJson, from a file; `path` names it in messages (also when it cannot be read).
Result<Json> ReadStrictJsonFile(const std::string& path);

// Parses `text` strictly and hands the document to read(doc, source), which returns Result<T>.
// An allocation failure while reading becomes "<source>: cannot read the <what> (<reason>)":
// readers never throw.
template <typename T, typename ReadDocument>
Result<T> ParseAndRead(std::string_view text, std::string_view source, std::string_view what, ReadDocument&& read) {
  try {
    Result<Json> doc = ParseStrictJson(text, source);
    if (!doc) return Result<T>::Error(doc.error());
    return read(*doc, std::string(source));
  } catch (const std::exception& e) {  // allocation failure; nothing else throws here
    return Result<T>::Error(std::string(source) + ": cannot read the " + std::string(what) + " (" + e.what() + ")");
  }
}

// The text of a file, or "<path>: cannot read the file (<reason>)".
Result<std::string> ReadTextFile(const std::string& path);
// Writes `text` to `path` through a temporary sibling renamed into place, so that a reader never
// sees half a file. An empty string on success, else "<path>: <reason>".
std::string WriteTextFile(const std::string& path, const std::string& text);

// Writes `doc` (as FormatJson lays it out) to `path` once `reread(text, path)`, the file's own
// reader, accepts the text, so that every written file reads back; otherwise the reader's message
// as "cannot write <message>", and nothing is written.
template <typename T, typename Reread>
Result<bool> WriteReadableJson(const std::string& path, const Json& doc, Reread&& reread);

// Formats `value` for people: objects one key per line, any object or array that fits in
// `width` columns on one line, long arrays of numbers wrapped. Doubles are written as the
// shortest decimal that reads back exactly (integral ones without ".0"); non-finite ones as null.
std::string FormatJson(const Json& value, int width = 100);

// "a string \"abc\"", "an array of 3", "null", ...: how a value is described in messages.
std::string DescribeJson(const Json& value);
// The shortest decimal that reads back as `x`, for messages ("35", "2.8", "1e-07").
std::string FormatNumber(double x);
// "landmarks[7]": the path of element `index` of the array at `array_path`.
std::string ElementPath(std::string_view array_path, size_t index);
// "cameras.lower": the path of `key` in the object at `object_path` ("" is the document).
std::string KeyPath(std::string_view object_path, std::string_view key);

// Collects the first error of a read.
class JsonReader {
 public:
  // `source` (normally the file's path) heads every message.
  explicit JsonReader(std::string source) : source_(std::move(source)) {}

  const std::string& source() const { return source_; }
  bool ok() const { return error_.empty(); }
  // "<source>: <path>: <what>" ("<source>: <what>" for an empty path); empty while ok().
  const std::string& error() const { return error_; }
  // Records an error unless one is recorded already. Returns false, for `return reader.Fail(...)`.
  bool Fail(std::string_view path, std::string_view what);

  // Value readers for the value at `path`; each records "expected ..., got ..." on a mismatch and
  // leaves *out untouched unless it returns true.
  bool Number(const Json& value, const std::string& path, double* out);  // a finite number
  bool Int(const Json& value, const std::string& path, int* out);        // an integer in int range
  bool String(const Json& value, const std::string& path, std::string* out);
  // An array of exactly out.size() finite numbers; `what` describes it, e.g. "[u, v] in px".
  bool Numbers(const Json& value, const std::string& path, std::span<double> out, std::string_view what);
  // An array of any length of finite numbers.
  bool NumberList(const Json& value, const std::string& path, std::vector<double>* out);
  // The value itself if it is an array, else nullptr (and an error).
  const Json* Array(const Json& value, const std::string& path, std::string_view what);

 private:
  std::string source_;
  std::string error_;
};

// The fields of one JSON object, read by key. Every key read (present or not) counts as known;
// Finish() then rejects any other key, naming it and the known ones.
class ObjectFields {
 public:
  // Views `value` at `path` ("" for the document) as an object; records an error on `reader` if
  // it is not one. A view of nothing (`value` nullptr, after an earlier error) reads nothing.
  ObjectFields(JsonReader& reader, const Json* value, std::string path);
  ObjectFields(JsonReader& reader, const Json& value, std::string path) : ObjectFields(reader, &value, std::move(path)) {}

  JsonReader& reader() const { return *reader_; }
  const std::string& path() const { return path_; }
  std::string PathOf(std::string_view key) const { return KeyPath(path_, key); }
  // True if the object has `key` (does not mark it known).
  bool Has(std::string_view key) const;

  // Required fields record "<path.key>: expected <what>, the key is missing" when absent. Optional
  // ones return false without an error when absent. Both return false on a wrong type or value.
  const Json* Get(std::string_view key, std::string_view what);
  const Json* GetOptional(std::string_view key);
  bool Number(std::string_view key, double* out);
  bool OptionalNumber(std::string_view key, double* out);
  bool Int(std::string_view key, int* out);
  bool String(std::string_view key, std::string* out);
  bool OptionalString(std::string_view key, std::string* out);
  // A string that must be one of `allowed`; *index gets its position in the list.
  bool Choice(std::string_view key, std::initializer_list<std::string_view> allowed, int* index);
  bool Numbers(std::string_view key, std::span<double> out, std::string_view what);
  bool NumberList(std::string_view key, std::vector<double>* out);
  // "[width, height]" in px: two positive integers.
  bool ImageSize(std::string_view key, int* width_px, int* height_px);
  // A string that must equal `expected` exactly (format tags, units).
  bool Tag(std::string_view key, std::string_view expected);
  const Json* Array(std::string_view key, std::string_view what);
  // A nested object; a view of nothing when absent (error) or not an object (error).
  ObjectFields Object(std::string_view key);
  // As Object, but an absent key is no error and gives nullopt.
  std::optional<ObjectFields> OptionalObject(std::string_view key);

  // Rejects keys no accessor asked for. Returns reader().ok().
  bool Finish();

  // Records "<path.key>: <what>" ("<path>: <what>" for an empty key); returns false.
  bool Fail(std::string_view key, std::string_view what);
  // Records a message from an options struct's Check() at the field it is about: the key whose
  // name (or name without a _deg/_cm/_px unit suffix) the message starts with, else the object.
  bool FailCheck(std::string_view check_message);

 private:
  void MarkKnown(std::string_view key);

  JsonReader* reader_;
  const Json* value_;  // an object, or nullptr
  std::string path_;
  std::vector<std::string> known_;
};

template <typename T, typename Reread>
Result<bool> WriteReadableJson(const std::string& path, const Json& doc, Reread&& reread) {
  const std::string text = FormatJson(doc);
  Result<T> check = reread(text, path);
  if (!check) return Result<bool>::Error("cannot write " + check.error());
  if (const std::string e = WriteTextFile(path, text); !e.empty()) return Result<bool>::Error(e);
  return true;
}

}  // namespace omnihouse::io
