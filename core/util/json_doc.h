// A parsed JSON document that remembers where every key and value stands in the
// file, so that validation errors can say "error: FILE:LINE:COL: ...".
//
// nlohmann::json does the parsing; a small second pass over the (already valid)
// text records the byte offset of every value and key by JSON pointer, outside
// arrays; a place inside an array is found on demand (one walk per message).
#pragma once

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "util/error.h"

namespace cl {

using Json = nlohmann::json;

class JsonDoc;

// A value inside a JsonDoc together with its JSON pointer; cheap to copy.
class JsonNode {
 public:
  JsonNode(const JsonDoc* doc, const Json* value, std::string pointer)
      : doc_(doc), value_(value), pointer_(std::move(pointer)) {}

  const Json& json() const { return *value_; }
  const std::string& pointer() const { return pointer_; }
  // Human name of this value for messages: "axes.x.plant.time_constant_s", "path.points[3]".
  std::string name() const;
  SourceLoc loc() const;      // where the value starts
  SourceLoc keyLoc() const;   // where its key starts (value start for array items)
  const JsonDoc* doc() const { return doc_; }

  bool isObject() const { return value_->is_object(); }
  bool isArray() const { return value_->is_array(); }
  bool has(const std::string& key) const;
  JsonNode at(const std::string& key) const;  // throws "missing key" if absent
  JsonNode at(std::size_t index) const;
  std::size_t size() const { return value_->size(); }
  std::vector<std::string> keys() const;

  // Every key of this object must be in `allowed`; the first that is not is an
  // error naming it at its own place.
  void requireObject() const;
  void allowOnly(const std::vector<std::string_view>& allowed) const;

  // Typed reads; each throws InputError at this value's place on a wrong type.
  double number() const;           // finite number
  long long integer() const;
  bool boolean() const;
  std::string string() const;
  std::vector<double> numbers() const;  // array of finite numbers

  [[noreturn]] void fail(const std::string& message) const;     // at the value
  [[noreturn]] void failKey(const std::string& message) const;  // at the key

 private:
  const JsonDoc* doc_;
  const Json* value_;
  std::string pointer_;
};

// Deepest nesting of arrays and objects a document may have (a scenario needs
// about 6); deeper text is refused at the first bracket beyond it, in linear time.
constexpr int kMaxJsonDepth = 256;

class JsonDoc {
 public:
  // Parses `text`; a syntax error, or nesting deeper than kMaxJsonDepth, becomes
  // InputError at its line and column.
  static std::shared_ptr<JsonDoc> parse(std::string text, std::string fileName);
  // Reads and parses a file; an unreadable file is an InputError naming it.
  static std::shared_ptr<JsonDoc> load(const std::string& path);
  // Wraps an in-memory json (no positions: errors name keys only).
  static std::shared_ptr<JsonDoc> fromJson(Json value, std::string fileName);

  JsonNode root() const { return JsonNode(this, &json_, ""); }
  const Json& json() const { return json_; }
  const std::string& fileName() const { return fileName_; }
  const std::string& text() const { return text_; }
  // Folder of the file (for resolving relative paths); empty for in-memory docs.
  std::string baseDir() const;

  SourceLoc locOfValue(const std::string& pointer) const;
  SourceLoc locOfKey(const std::string& pointer) const;

 private:
  void indexPositions();
  void buildLineStarts();
  struct Pos;
  Pos find(const std::string& pointer) const;
  Json json_;
  std::string text_;
  std::string fileName_;
  struct Pos {
    std::size_t key = std::string::npos;
    std::size_t value = std::string::npos;
  };
  std::unordered_map<std::string, Pos> pos_;
  // Line starts for fast offset -> line/column conversion.
  std::vector<std::size_t> lineStarts_;
  SourceLoc locOf(std::size_t offset) const;
};

// Escapes a key for use inside a JSON pointer (RFC 6901).
std::string jsonPointerEscape(std::string_view key);

}  // namespace cl
