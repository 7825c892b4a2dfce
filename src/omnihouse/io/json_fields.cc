// SPDX-License-Identifier: MIT
#include "omnihouse/io/json_fields.h"

#include <algorithm>
#include <charconv>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

namespace omnihouse::io {
namespace {

constexpr int kMaxDepth = 200;

// Builds the document from nlohmann's SAX events, tracking the JSON path of the value being read
// so that errors can name it, and rejecting what nlohmann's own DOM parser lets through
// (duplicate keys silently overwrite there).
class StrictSax : public nlohmann::json_sax<Json> {
 public:
  StrictSax(std::string_view text, std::string_view source) : text_(text), source_(source) {}

  bool null() override { return Add(Json(nullptr)) != nullptr; }
  bool boolean(bool v) override { return Add(Json(v)) != nullptr; }
  bool number_integer(number_integer_t v) override { return Add(Json(v)) != nullptr; }
  bool number_unsigned(number_unsigned_t v) override { return Add(Json(v)) != nullptr; }
  bool number_float(number_float_t v, const string_t& /*text*/) override { return Add(Json(v)) != nullptr; }
  bool string(string_t& v) override { return Add(Json(std::move(v))) != nullptr; }
  bool binary(binary_t& /*v*/) override { return Fail(CurrentPath(), "binary values are not JSON"); }

  bool start_object(std::size_t /*size*/) override { return Push(Add(Json::object())); }
  bool key(string_t& k) override {
    Frame& top = stack_.back();
    if (top.node->contains(k)) {
      return Fail(KeyPath(PathOf(stack_.size() - 1), k), "duplicate key \"" + k + "\"; each key may appear once");
    }
    top.key = k;
    top.has_key = true;
    return true;
  }
  bool end_object() override { return Pop(); }
  bool start_array(std::size_t /*size*/) override { return Push(Add(Json::array())); }
  bool end_array() override { return Pop(); }

  bool parse_error(std::size_t position, const std::string& last_token, const nlohmann::detail::exception& ex) override {
    // nlohmann's syntax messages carry its line and column; the overflow one (406) carries none.
    auto [line, column] = LineAndColumn(position);
    if (const char* at = std::strstr(ex.what(), "at line "); at != nullptr) {
      int l = 0, c = 0;
      if (std::sscanf(at, "at line %d, column %d", &l, &c) == 2) line = l, column = c;
    }
    const std::string where = "line " + std::to_string(line) + ", column " + std::to_string(column);
    const std::string path = CurrentPath();
    if (ex.id == 406) {  // out_of_range: a number that does not fit a double
      return Fail(path.empty() ? where : path,
                  "expected a finite number, got " + last_token + " (" + where + ")");
    }
    // nlohmann's message reads "[json.exception.parse_error.101] parse error at line 3, column 5:
    // syntax error while parsing object - ..."; keep what follows the position.
    std::string what = ex.what();
    if (const size_t at = what.find("column "); at != std::string::npos) {
      if (const size_t colon = what.find(": ", at); colon != std::string::npos) what = what.substr(colon + 2);
    } else if (const size_t bracket = what.find("] "); bracket != std::string::npos) {
      what = what.substr(bracket + 2);
    }
    const std::string prefix = "syntax error while parsing ";
    if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
    return Fail("", where + ": invalid JSON (" + what + ")" + (path.empty() ? "" : ", in " + path));
  }

  Json& root() { return root_; }
  const std::string& error() const { return error_; }

 private:
  struct Frame {
    Json* node;
    std::string key;  // objects: the key being read
    bool has_key = false;
  };

  bool Fail(const std::string& path, const std::string& what) {
    if (error_.empty()) error_ = std::string(source_) + ": " + (path.empty() ? "" : path + ": ") + what;
    return false;
  }

  // The path of the value being read at stack level `level` (the open containers' children).
  std::string PathOf(size_t level) const {
    std::string path;
    for (size_t f = 0; f < level; ++f) {
      const Frame& frame = stack_[f];
      if (frame.node->is_array()) {
        // Below the top, the element being read is the container already appended.
        path = ElementPath(path, frame.node->size() - 1);
      } else if (frame.has_key) {
        path = KeyPath(path, frame.key);
      }
    }
    return path;
  }
  // The path of the next value at the top of the stack.
  std::string CurrentPath() const {
    if (stack_.empty()) return "";
    std::string path = PathOf(stack_.size() - 1);
    const Frame& top = stack_.back();
    if (top.node->is_array()) return ElementPath(path, top.node->size());
    return top.has_key ? KeyPath(path, top.key) : path;
  }

  // Places a value in the open container (or as the root); returns where it went.
  Json* Add(Json value) {
    if (stack_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Frame& top = stack_.back();
    if (top.node->is_array()) {
      top.node->push_back(std::move(value));
      return &top.node->back();
    }
    Json& slot = (*top.node)[top.key];
    // A scalar completes the member; a container completes it when it closes (Pop).
    top.has_key = value.is_structured();
    slot = std::move(value);
    return &slot;
  }
  bool Pop() {
    stack_.pop_back();
    if (!stack_.empty()) stack_.back().has_key = false;
    return true;
  }
  bool Push(Json* node) {
    if (stack_.size() >= kMaxDepth) {
      return Fail(CurrentPath(), "nesting deeper than " + std::to_string(kMaxDepth) + " levels");
    }
    stack_.push_back({node, "", false});
    return true;
  }

  // 1-based line and column of the character at byte offset position - 1 (nlohmann's
  // chars_read_total counts the offending character).
  std::pair<int, int> LineAndColumn(size_t position) const {
    const size_t end = std::min(position, text_.size());
    int line = 1;
    size_t line_start = 0;
    for (size_t k = 0; k + 1 < end; ++k) {
      if (text_[k] == '\n') {
        ++line;
        line_start = k + 1;
      }
    }
    const int column = static_cast<int>(end > line_start ? end - line_start : 1);
    return {line, column};
  }

  std::string_view text_;
  std::string_view source_;
  Json root_;
  std::vector<Frame> stack_;
  std::string error_;
};

void AppendScalar(const Json& j, std::string* out) {
  switch (j.type()) {
    case Json::value_t::number_float: {
      const double x = j.get<double>();
      *out += std::isfinite(x) ? FormatNumber(x) : "null";
      return;
    }
    case Json::value_t::number_integer: *out += std::to_string(j.get<std::int64_t>()); return;
    case Json::value_t::number_unsigned: *out += std::to_string(j.get<std::uint64_t>()); return;
    case Json::value_t::string:
      // Replace invalid UTF-8 rather than throw: writers must not throw.
      *out += j.dump(-1, ' ', false, Json::error_handler_t::replace);
      return;
    case Json::value_t::boolean: *out += j.get<bool>() ? "true" : "false"; return;
    default: *out += "null"; return;
  }
}

void AppendKey(const std::string& key, std::string* out) { AppendScalar(Json(key), out); }

void AppendCompact(const Json& j, std::string* out) {
  if (j.is_object()) {
    *out += '{';
    bool first = true;
    for (const auto& [key, value] : j.items()) {
      if (!first) *out += ", ";
      first = false;
      AppendKey(key, out);
      *out += ": ";
      AppendCompact(value, out);
    }
    *out += '}';
  } else if (j.is_array()) {
    *out += '[';
    for (size_t i = 0; i < j.size(); ++i) {
      if (i > 0) *out += ", ";
      AppendCompact(j[i], out);
    }
    *out += ']';
  } else {
    AppendScalar(j, out);
  }
}

void AppendPretty(const Json& j, int indent, int column, int width, std::string* out) {
  std::string compact;
  AppendCompact(j, &compact);
  // +1 for a trailing comma.
  if (!j.is_structured() || j.empty() || column + static_cast<int>(compact.size()) + 1 <= width) {
    *out += compact;
    return;
  }
  const std::string pad(indent + 2, ' ');
  if (j.is_object()) {
    *out += "{\n";
    size_t k = 0;
    for (const auto& [key, value] : j.items()) {
      *out += pad;
      const size_t before = out->size();
      AppendKey(key, out);
      *out += ": ";
      AppendPretty(value, indent + 2, indent + 2 + static_cast<int>(out->size() - before), width, out);
      *out += ++k < j.size() ? ",\n" : "\n";
    }
  } else if (std::none_of(j.begin(), j.end(), [](const Json& e) { return e.is_structured(); })) {
    // Scalars: fill lines.
    *out += "[\n" + pad;
    int col = indent + 2;
    for (size_t i = 0; i < j.size(); ++i) {
      std::string item;
      AppendScalar(j[i], &item);
      if (i > 0) {
        if (col + 2 + static_cast<int>(item.size()) + 1 > width) {
          *out += ",\n" + pad;
          col = indent + 2;
        } else {
          *out += ", ";
          col += 2;
        }
      }
      *out += item;
      col += static_cast<int>(item.size());
    }
    *out += "\n";
  } else {
    *out += "[\n";
    for (size_t i = 0; i < j.size(); ++i) {
      *out += pad;
      AppendPretty(j[i], indent + 2, indent + 2, width, out);
      *out += i + 1 < j.size() ? ",\n" : "\n";
    }
  }
  *out += std::string(indent, ' ') + (j.is_object() ? "}" : "]");
}

}  // namespace

double RadiansFromFileDegrees(double deg) { return deg * (std::numbers::pi / 180.0); }

double FileDegreesFromRadians(double rad) {
  const double deg = rad * (180.0 / std::numbers::pi);
  if (!std::isfinite(deg)) return deg;
  char buf[64];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, deg);
    const double candidate = std::strtod(buf, nullptr);
    if (RadiansFromFileDegrees(candidate) == rad) return candidate;
  }
  return deg;
}

Result<Json> ParseStrictJson(std::string_view text, std::string_view source) {
  StrictSax sax(text, source);
  bool parsed = false;
  try {
    parsed = Json::sax_parse(text.begin(), text.end(), &sax);
  } catch (const std::exception& e) {
    return Result<Json>::Error(std::string(source) + ": invalid JSON (" + e.what() + ")");
  }
  if (!parsed) {
    return Result<Json>::Error(sax.error().empty() ? std::string(source) + ": invalid JSON" : sax.error());
  }
  return std::move(sax.root());
}

Result<std::string> ReadTextFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return Result<std::string>::Error(path + ": cannot read the file (it is a directory)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Result<std::string>::Error(path + ": cannot read the file (" + std::strerror(errno) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Result<std::string>::Error(path + ": cannot read the file (read error)");
  return text.str();
}

Result<Json> ReadStrictJsonFile(const std::string& path) {
  Result<std::string> text = ReadTextFile(path);
  if (!text) return Result<Json>::Error(text.error());
  return ParseStrictJson(*text, path);
}

std::string WriteTextFile(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return path + ": cannot write the file (" + std::strerror(errno) + ")";
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      return path + ": cannot write the file (write error)";
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    return path + ": cannot write the file (" + ec.message() + ")";
  }
  return "";
}

std::string FormatJson(const Json& value, int width) {
  std::string out;
  AppendPretty(value, 0, 0, width, &out);
  out += '\n';
  return out;
}

std::string DescribeJson(const Json& value) {
  switch (value.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return value.get<bool>() ? "true" : "false";
    case Json::value_t::object: return "an object";
    case Json::value_t::array:
      return value.size() == 1 ? "an array of 1 element" : "an array of " + std::to_string(value.size()) + " elements";
    case Json::value_t::string: {
      std::string s = value.get<std::string>();
      if (s.size() > 40) s = s.substr(0, 37) + "...";
      return "a string " + Json(s).dump(-1, ' ', false, Json::error_handler_t::replace);
    }
    case Json::value_t::number_float:
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned: {
      std::string s;
      AppendScalar(value, &s);
      return "the number " + s;
    }
    default: return "a binary value";
  }
}

std::string FormatNumber(double x) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  if (ec != std::errc()) return std::to_string(x);
  return std::string(buf, end);
}

std::string ElementPath(std::string_view array_path, size_t index) {
  return std::string(array_path) + "[" + std::to_string(index) + "]";
}

std::string KeyPath(std::string_view object_path, std::string_view key) {
  return object_path.empty() ? std::string(key) : std::string(object_path) + "." + std::string(key);
}

bool JsonReader::Fail(std::string_view path, std::string_view what) {
  if (error_.empty()) error_ = source_ + ": " + (path.empty() ? "" : std::string(path) + ": ") + std::string(what);
  return false;
}

bool JsonReader::Number(const Json& value, const std::string& path, double* out) {
  if (!ok()) return false;
  if (!value.is_number()) return Fail(path, "expected a finite number, got " + DescribeJson(value));
  const double x = value.get<double>();
  if (!std::isfinite(x)) return Fail(path, "expected a finite number, got " + DescribeJson(value));
  *out = x;
  return true;
}

bool JsonReader::Int(const Json& value, const std::string& path, int* out) {
  if (!ok()) return false;
  if (!value.is_number_integer()) return Fail(path, "expected an integer, got " + DescribeJson(value));
  if (value.is_number_unsigned() ? value.get<std::uint64_t>() > static_cast<std::uint64_t>(INT_MAX)
                                 : (value.get<std::int64_t>() < INT_MIN || value.get<std::int64_t>() > INT_MAX)) {
    return Fail(path, "expected an integer in int range, got " + DescribeJson(value));
  }
  *out = value.get<int>();
  return true;
}

bool JsonReader::String(const Json& value, const std::string& path, std::string* out) {
  if (!ok()) return false;
  if (!value.is_string()) return Fail(path, "expected a string, got " + DescribeJson(value));
  *out = value.get<std::string>();
  return true;
}

bool JsonReader::Numbers(const Json& value, const std::string& path, std::span<double> out, std::string_view what) {
  if (!ok()) return false;
  if (!value.is_array() || value.size() != out.size()) {
    return Fail(path, "expected " + std::string(what) + ", an array of " + std::to_string(out.size()) +
                          " finite numbers, got " + DescribeJson(value));
  }
  std::vector<double> read(out.size());
  for (size_t i = 0; i < out.size(); ++i) {
    if (!Number(value[i], ElementPath(path, i), &read[i])) return false;
  }
  std::copy(read.begin(), read.end(), out.begin());
  return true;
}

bool JsonReader::NumberList(const Json& value, const std::string& path, std::vector<double>* out) {
  if (!ok()) return false;
  if (!value.is_array()) return Fail(path, "expected an array of finite numbers, got " + DescribeJson(value));
  std::vector<double> read(value.size());
  for (size_t i = 0; i < value.size(); ++i) {
    if (!Number(value[i], ElementPath(path, i), &read[i])) return false;
  }
  *out = std::move(read);
  return true;
}

const Json* JsonReader::Array(const Json& value, const std::string& path, std::string_view what) {
  if (!ok()) return nullptr;
  if (!value.is_array()) {
    Fail(path, "expected " + std::string(what) + ", got " + DescribeJson(value));
    return nullptr;
  }
  return &value;
}

ObjectFields::ObjectFields(JsonReader& reader, const Json* value, std::string path)
    : reader_(&reader), value_(value), path_(std::move(path)) {
  if (value_ != nullptr && !value_->is_object()) {
    reader_->Fail(path_, "expected an object, got " + DescribeJson(*value_));
    value_ = nullptr;
  }
}

bool ObjectFields::Has(std::string_view key) const {
  return value_ != nullptr && value_->contains(std::string(key));
}

void ObjectFields::MarkKnown(std::string_view key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
}

const Json* ObjectFields::GetOptional(std::string_view key) {
  MarkKnown(key);
  if (value_ == nullptr || !reader_->ok()) return nullptr;
  const auto it = value_->find(std::string(key));
  return it == value_->end() ? nullptr : &*it;
}

const Json* ObjectFields::Get(std::string_view key, std::string_view what) {
  MarkKnown(key);
  if (value_ == nullptr || !reader_->ok()) return nullptr;
  const Json* v = GetOptional(key);
  if (v == nullptr) Fail(key, "expected " + std::string(what) + ", the key is missing");
  return v;
}

bool ObjectFields::Number(std::string_view key, double* out) {
  const Json* v = Get(key, "a finite number");
  return v != nullptr && reader_->Number(*v, PathOf(key), out);
}

bool ObjectFields::OptionalNumber(std::string_view key, double* out) {
  const Json* v = GetOptional(key);
  return v != nullptr && reader_->Number(*v, PathOf(key), out);
}

bool ObjectFields::Int(std::string_view key, int* out) {
  const Json* v = Get(key, "an integer");
  return v != nullptr && reader_->Int(*v, PathOf(key), out);
}

bool ObjectFields::String(std::string_view key, std::string* out) {
  const Json* v = Get(key, "a string");
  return v != nullptr && reader_->String(*v, PathOf(key), out);
}

bool ObjectFields::OptionalString(std::string_view key, std::string* out) {
  const Json* v = GetOptional(key);
  return v != nullptr && reader_->String(*v, PathOf(key), out);
}

bool ObjectFields::Choice(std::string_view key, std::initializer_list<std::string_view> allowed, int* index) {
  std::string list;
  for (std::string_view a : allowed) list += (list.empty() ? "\"" : ", \"") + std::string(a) + "\"";
  const Json* v = Get(key, "one of " + list);
  if (v == nullptr) return false;
  if (v->is_string()) {
    const std::string s = v->get<std::string>();
    int k = 0;
    for (std::string_view a : allowed) {
      if (s == a) {
        *index = k;
        return true;
      }
      ++k;
    }
  }
  return Fail(key, "expected one of " + list + ", got " + DescribeJson(*v));
}

bool ObjectFields::Numbers(std::string_view key, std::span<double> out, std::string_view what) {
  const Json* v = Get(key, what);
  return v != nullptr && reader_->Numbers(*v, PathOf(key), out, what);
}

bool ObjectFields::NumberList(std::string_view key, std::vector<double>* out) {
  const Json* v = Get(key, "an array of finite numbers");
  return v != nullptr && reader_->NumberList(*v, PathOf(key), out);
}

bool ObjectFields::ImageSize(std::string_view key, int* width_px, int* height_px) {
  static constexpr std::string_view kWhat = "[width, height] in px, two positive integers";
  const Json* v = Get(key, kWhat);
  if (v == nullptr) return false;
  if (!v->is_array() || v->size() != 2) return Fail(key, "expected " + std::string(kWhat) + ", got " + DescribeJson(*v));
  int size[2];
  for (int i = 0; i < 2; ++i) {
    const Json& e = (*v)[i];
    if (!e.is_number_integer() || (e.is_number_unsigned() ? e.get<std::uint64_t>() > INT_MAX
                                                           : (e.get<std::int64_t>() <= 0 || e.get<std::int64_t>() > INT_MAX))) {
      return reader_->Fail(ElementPath(PathOf(key), i), "expected a positive integer (px), got " + DescribeJson(e));
    }
    size[i] = e.get<int>();
    if (size[i] <= 0) {
      return reader_->Fail(ElementPath(PathOf(key), i), "expected a positive integer (px), got " + DescribeJson(e));
    }
  }
  *width_px = size[0];
  *height_px = size[1];
  return true;
}

bool ObjectFields::Tag(std::string_view key, std::string_view expected) {
  // (Appending rather than `"\"" + ... + "\""` sidesteps a GCC 12 -Wrestrict false positive.)
  std::string quoted = "\"";
  quoted.append(expected).append("\"");
  const Json* v = Get(key, quoted);
  if (v == nullptr) return false;
  if (!v->is_string() || v->get<std::string>() != expected) {
    return Fail(key, "expected " + quoted + ", got " + DescribeJson(*v));
  }
  return true;
}

const Json* ObjectFields::Array(std::string_view key, std::string_view what) {
  const Json* v = Get(key, what);
  return v == nullptr ? nullptr : reader_->Array(*v, PathOf(key), what);
}

ObjectFields ObjectFields::Object(std::string_view key) { return ObjectFields(*reader_, Get(key, "an object"), PathOf(key)); }

std::optional<ObjectFields> ObjectFields::OptionalObject(std::string_view key) {
  const Json* v = GetOptional(key);
  if (v == nullptr) return std::nullopt;
  return ObjectFields(*reader_, v, PathOf(key));
}

bool ObjectFields::Finish() {
  if (value_ == nullptr || !reader_->ok()) return reader_->ok();
  for (const auto& [key, value] : value_->items()) {
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    std::string list;
    for (const std::string& k : known_) list += (list.empty() ? "" : ", ") + k;
    return Fail(key, "unknown key; expected only " + list);
  }
  return true;
}

bool ObjectFields::Fail(std::string_view key, std::string_view what) {
  return reader_->Fail(key.empty() ? path_ : PathOf(key), what);
}

bool ObjectFields::FailCheck(std::string_view check_message) {
  size_t n = 0;
  while (n < check_message.size() && (std::isalnum(static_cast<unsigned char>(check_message[n])) || check_message[n] == '_')) ++n;
  const std::string_view word = check_message.substr(0, n);
  if (!word.empty()) {
    for (const std::string& key : known_) {
      std::string_view stem = key;
      for (std::string_view suffix : {"_deg", "_cm", "_px", "_size"}) {
        if (stem.size() > suffix.size() && stem.ends_with(suffix)) {
          stem.remove_suffix(suffix.size());
          break;
        }
      }
      if (word == key || word == stem) return Fail(key, check_message);
    }
  }
  return Fail("", check_message);
}

}  // namespace omnihouse::io
