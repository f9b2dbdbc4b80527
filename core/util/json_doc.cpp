#include "util/json_doc.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace cl {

std::string jsonPointerEscape(std::string_view key) {
  std::string out;
  out.reserve(key.size());
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

// ---------------------------------------------------------------- JsonDoc

namespace {

// Offset of the first '[' or '{' that opens a container deeper than `limit`, or
// npos. One pass over the text, skipping strings (with their escapes); the text may
// be invalid JSON (the parser reports that afterwards).
std::size_t tooDeep(const std::string& t, int limit) {
  int depth = 0;
  bool inString = false;
  for (std::size_t k = 0; k < t.size(); ++k) {
    char c = t[k];
    if (inString) {
      if (c == '\\') ++k;
      else if (c == '"') inString = false;
      continue;
    }
    switch (c) {
      case '"': inString = true; break;
      case '[':
      case '{':
        if (++depth > limit) return k;
        break;
      case ']':
      case '}':
        if (depth > 0) --depth;
        break;
      default: break;
    }
  }
  return std::string::npos;
}

}  // namespace

std::shared_ptr<JsonDoc> JsonDoc::parse(std::string text, std::string fileName) {
  auto doc = std::shared_ptr<JsonDoc>(new JsonDoc());
  doc->text_ = std::move(text);
  doc->fileName_ = std::move(fileName);
  // Refused before nlohmann sees it: its values nest by recursion (a deep document
  // overflows the stack when destroyed), and every value's position is kept under
  // its JSON pointer, whose length grows with the depth (quadratic memory).
  if (std::size_t off = tooDeep(doc->text_, kMaxJsonDepth); off != std::string::npos) {
    doc->buildLineStarts();
    throw InputError(doc->locOf(off), "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  }
  try {
    doc->json_ = Json::parse(doc->text_, nullptr, /*allow_exceptions=*/true,
                             /*ignore_comments=*/false);
  } catch (const Json::parse_error& e) {
    // e.byte is 1-based and points just past the offending character.
    std::size_t off = e.byte > 0 ? e.byte - 1 : 0;
    std::string what = e.what();
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error while parsing value - invalid literal; last read: '...'"
    auto p = what.find("syntax error");
    std::string msg = p != std::string::npos ? what.substr(p) : std::string("malformed JSON");
    doc->buildLineStarts();
    throw InputError(doc->locOf(off), "malformed JSON: " + msg);
  } catch (const Json::out_of_range& e) {
    // "number overflow parsing '1e999'": no position from the parser, so find the token.
    std::string what = e.what();
    auto a = what.find('\''), b = what.rfind('\'');
    std::string token = (a != std::string::npos && b > a) ? what.substr(a + 1, b - a - 1) : std::string();
    doc->buildLineStarts();
    std::size_t off = token.empty() ? std::string::npos : doc->text_.find(token);
    SourceLoc loc = off == std::string::npos ? SourceLoc{doc->fileName_, 0, 0} : doc->locOf(off);
    throw InputError(loc, "malformed JSON: number " + token + " is out of range for a double");
  }
  doc->indexPositions();
  return doc;
}

std::shared_ptr<JsonDoc> JsonDoc::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLoc{path, 0, 0}, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path);
}

std::shared_ptr<JsonDoc> JsonDoc::fromJson(Json value, std::string fileName) {
  auto doc = std::shared_ptr<JsonDoc>(new JsonDoc());
  doc->json_ = std::move(value);
  doc->fileName_ = std::move(fileName);
  return doc;
}

std::string JsonDoc::baseDir() const {
  if (fileName_.empty()) return {};
  return std::filesystem::path(fileName_).parent_path().string();
}

SourceLoc JsonDoc::locOf(std::size_t offset) const {
  if (lineStarts_.empty()) return SourceLoc{fileName_, 0, 0};
  auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
  std::size_t line = static_cast<std::size_t>(it - lineStarts_.begin());  // 1-based
  std::size_t col = offset - lineStarts_[line - 1] + 1;
  return SourceLoc{fileName_, static_cast<int>(line), static_cast<int>(col)};
}

SourceLoc JsonDoc::locOfValue(const std::string& pointer) const {
  const Pos p = find(pointer);
  if (p.value == std::string::npos) return SourceLoc{fileName_, 0, 0};
  return locOf(p.value);
}

SourceLoc JsonDoc::locOfKey(const std::string& pointer) const {
  const Pos p = find(pointer);
  if (p.value == std::string::npos && p.key == std::string::npos) return SourceLoc{fileName_, 0, 0};
  return locOf(p.key != std::string::npos ? p.key : p.value);
}

namespace {

// Walks valid JSON text and reports, for every value, its pointer and offsets.
class PositionScanner {
 public:
  explicit PositionScanner(const std::string& t) : text(t) {}
  const std::string& text;
  std::size_t i = 0;

  void ws() {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r')) ++i;
  }
  std::string readString() {  // at '"'; returns the decoded key (escapes kept simple)
    std::string out;
    ++i;
    while (i < text.size() && text[i] != '"') {
      if (text[i] == '\\' && i + 1 < text.size()) {
        char e = text[i + 1];
        switch (e) {
          case 'n': out += '\n'; break;
          case 't': out += '\t'; break;
          case 'r': out += '\r'; break;
          case 'b': out += '\b'; break;
          case 'f': out += '\f'; break;
          case 'u': {
            // Decode \uXXXX to UTF-8 (BMP only; surrogates are rare in keys).
            unsigned cp = 0;
            for (int k = 0; k < 4 && i + 2 + k < text.size(); ++k) {
              char h = text[i + 2 + k];
              cp = cp * 16 + static_cast<unsigned>(h <= '9' ? h - '0' : (h | 0x20) - 'a' + 10);
            }
            if (cp < 0x80) out += static_cast<char>(cp);
            else if (cp < 0x800) {
              out += static_cast<char>(0xC0 | (cp >> 6));
              out += static_cast<char>(0x80 | (cp & 0x3F));
            } else {
              out += static_cast<char>(0xE0 | (cp >> 12));
              out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
              out += static_cast<char>(0x80 | (cp & 0x3F));
            }
            i += 4;
            break;
          }
          default: out += e;
        }
        i += 2;
      } else {
        out += text[i++];
      }
    }
    ++i;  // closing quote
    return out;
  }
  void skipString() {  // at '"'
    ++i;
    while (i < text.size() && text[i] != '"') i += text[i] == '\\' ? 2 : 1;
    ++i;
  }
  // Skips one whole value starting at i (valid JSON), nested containers included.
  void skipValue() {
    int depth = 0;
    do {
      ws();
      if (i >= text.size()) return;
      const char c = text[i];
      if (c == '"') {
        skipString();
      } else if (c == '{' || c == '[') {
        ++depth;
        ++i;
      } else if (c == '}' || c == ']') {
        --depth;
        ++i;
      } else if (c == ',' || c == ':') {
        ++i;
      } else {
        while (i < text.size() && text[i] != ',' && text[i] != '}' && text[i] != ']' && text[i] != ' ' &&
               text[i] != '\n' && text[i] != '\r' && text[i] != '\t')
          ++i;
      }
    } while (depth > 0);
  }
};

// RFC 6901 token -> key.
std::string unescapePointerToken(std::string_view tok) {
  std::string key;
  for (std::size_t k = 0; k < tok.size(); ++k) {
    if (tok[k] == '~' && k + 1 < tok.size()) {
      key += tok[k + 1] == '1' ? '/' : '~';
      ++k;
    } else {
      key += tok[k];
    }
  }
  return key;
}

}  // namespace

// Values inside arrays are not indexed up front (a path of a million points would
// need millions of map entries): their place is found here, on demand, by walking
// the text from the nearest indexed ancestor. Only messages ask for places, so the
// cost (the bytes of that ancestor up to the value) is paid once per message.
JsonDoc::Pos JsonDoc::find(const std::string& pointer) const {
  if (auto it = pos_.find(pointer); it != pos_.end()) return it->second;
  if (text_.empty()) return Pos{};
  // Nearest indexed ancestor.
  std::size_t cut = pointer.size();
  Pos base;
  bool found = false;
  while (cut > 0) {
    cut = pointer.rfind('/', cut - 1);
    if (cut == std::string::npos) break;
    if (auto it = pos_.find(pointer.substr(0, cut)); it != pos_.end()) {
      base = it->second;
      found = true;
      break;
    }
    if (cut == 0) break;
  }
  if (!found || base.value == std::string::npos) return Pos{};
  PositionScanner sc(text_);
  sc.i = base.value;
  Pos at = base;
  std::size_t from = cut;  // pointer[from] == '/'
  while (from < pointer.size()) {
    std::size_t next = pointer.find('/', from + 1);
    if (next == std::string::npos) next = pointer.size();
    const std::string_view tok(pointer.data() + from + 1, next - from - 1);
    from = next;
    sc.ws();
    if (sc.i >= text_.size()) return Pos{};
    const char c = text_[sc.i];
    if (c == '[') {
      std::size_t n = 0;
      for (char d : tok) {
        if (d < '0' || d > '9') return Pos{};
        n = n * 10 + static_cast<std::size_t>(d - '0');
      }
      ++sc.i;
      for (std::size_t k = 0; k < n; ++k) {
        sc.ws();
        if (sc.i >= text_.size() || text_[sc.i] == ']') return Pos{};
        sc.skipValue();
        sc.ws();
        if (sc.i < text_.size() && text_[sc.i] == ',') ++sc.i;
      }
      sc.ws();
      if (sc.i >= text_.size() || text_[sc.i] == ']') return Pos{};
      at = Pos{std::string::npos, sc.i};
    } else if (c == '{') {
      const std::string key = unescapePointerToken(tok);
      ++sc.i;
      bool hit = false;
      while (!hit) {
        sc.ws();
        if (sc.i >= text_.size() || text_[sc.i] != '"') return Pos{};
        const std::size_t keyOff = sc.i;
        const std::string k = sc.readString();
        sc.ws();
        if (sc.i < text_.size() && text_[sc.i] == ':') ++sc.i;
        sc.ws();
        if (k == key) {
          at = Pos{keyOff, sc.i};
          hit = true;
        } else {
          sc.skipValue();
          sc.ws();
          if (sc.i < text_.size() && text_[sc.i] == ',') ++sc.i;
        }
      }
    } else {
      return Pos{};
    }
  }
  return at;
}

void JsonDoc::buildLineStarts() {
  lineStarts_.assign(1, 0);
  for (std::size_t k = 0; k < text_.size(); ++k)
    if (text_[k] == '\n') lineStarts_.push_back(k + 1);
}

void JsonDoc::indexPositions() {
  buildLineStarts();
  if (text_.empty()) return;

  PositionScanner sc(text_);
  // Iterative walk with an explicit stack of containers.
  // Only values outside arrays are indexed (see find() for the rest); inArray
  // counts the array frames on the stack.
  struct Frame {
    bool object;
    std::string pointer;
    std::size_t index = 0;
  };
  int inArray = 0;
  std::vector<Frame> stack;
  std::string pendingPointer;  // pointer of the value about to be read
  std::size_t pendingKey = std::string::npos;

  auto beginValue = [&](const std::string& ptr, std::size_t keyOff) {
    Pos p;
    p.key = keyOff;
    p.value = sc.i;
    pos_[ptr] = p;
  };

  sc.ws();
  pendingPointer = "";
  while (sc.i < text_.size()) {
    sc.ws();
    if (sc.i >= text_.size()) break;
    char c = text_[sc.i];
    // Inside an object, expecting a key or '}'.
    if (!stack.empty() && stack.back().object && pendingKey == std::string::npos && c != '}') {
      if (c == ',') { ++sc.i; continue; }
      if (c == '"') {
        std::size_t keyOff = sc.i;
        std::string key = sc.readString();
        sc.ws();
        if (sc.i < text_.size() && text_[sc.i] == ':') ++sc.i;
        sc.ws();
        if (inArray == 0) pendingPointer = stack.back().pointer + "/" + jsonPointerEscape(key);
        pendingKey = keyOff;
        continue;
      }
      ++sc.i;  // should not happen on valid JSON
      continue;
    }
    if (c == '}' || c == ']') {
      if (!stack.back().object) --inArray;
      stack.pop_back();
      ++sc.i;
      continue;
    }
    if (c == ',') {  // between array items
      ++sc.i;
      continue;
    }
    // A value starts here.
    std::string ptr;
    std::size_t keyOff = std::string::npos;
    if (stack.empty()) {
      ptr = "";
    } else if (stack.back().object) {
      ptr = pendingPointer;
      keyOff = pendingKey;
      pendingKey = std::string::npos;
    }
    if (inArray == 0) beginValue(ptr, keyOff);
    if (c == '{') {
      stack.push_back(Frame{true, ptr});
      ++sc.i;
    } else if (c == '[') {
      stack.push_back(Frame{false, ptr});
      ++inArray;
      ++sc.i;
    } else if (c == '"') {
      sc.readString();
    } else {
      while (sc.i < text_.size() && text_[sc.i] != ',' && text_[sc.i] != '}' && text_[sc.i] != ']' &&
             text_[sc.i] != ' ' && text_[sc.i] != '\n' && text_[sc.i] != '\r' && text_[sc.i] != '\t')
        ++sc.i;
    }
    if (stack.empty()) break;
  }
}

// ---------------------------------------------------------------- JsonNode

std::string JsonNode::name() const {
  // "/axes/x/plant" -> "axes.x.plant"; "/path/points/3" -> "path.points[3]"
  std::string out;
  std::size_t i = 0;
  const Json* cur = &doc_->json();
  while (i < pointer_.size()) {
    std::size_t j = pointer_.find('/', i + 1);
    std::string tok = pointer_.substr(i + 1, j == std::string::npos ? std::string::npos : j - i - 1);
    const std::string key = unescapePointerToken(tok);
    if (cur && cur->is_array()) {
      out += "[" + key + "]";
      std::size_t idx = std::stoul(key);
      cur = idx < cur->size() ? &(*cur)[idx] : nullptr;
    } else {
      if (!out.empty()) out += ".";
      out += key;
      cur = (cur && cur->is_object() && cur->contains(key)) ? &(*cur)[key] : nullptr;
    }
    if (j == std::string::npos) break;
    i = j;
  }
  return out.empty() ? std::string("(top level)") : out;
}

SourceLoc JsonNode::loc() const { return doc_->locOfValue(pointer_); }
SourceLoc JsonNode::keyLoc() const { return doc_->locOfKey(pointer_); }

bool JsonNode::has(const std::string& key) const {
  return value_->is_object() && value_->contains(key);
}

JsonNode JsonNode::at(const std::string& key) const {
  requireObject();
  auto it = value_->find(key);
  if (it == value_->end()) fail("missing key '" + key + "' in " + name());
  return JsonNode(doc_, &*it, pointer_ + "/" + jsonPointerEscape(key));
}

JsonNode JsonNode::at(std::size_t index) const {
  if (!value_->is_array() || index >= value_->size()) fail(name() + " has no item " + std::to_string(index));
  return JsonNode(doc_, &(*value_)[index], pointer_ + "/" + std::to_string(index));
}

std::vector<std::string> JsonNode::keys() const {
  std::vector<std::string> out;
  if (value_->is_object())
    for (auto it = value_->begin(); it != value_->end(); ++it) out.push_back(it.key());
  return out;
}

static const char* typeName(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array";
    case Json::value_t::string: return "a string";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

void JsonNode::requireObject() const {
  if (!value_->is_object()) fail(name() + " must be an object, not " + typeName(*value_));
}

void JsonNode::allowOnly(const std::vector<std::string_view>& allowed) const {
  requireObject();
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end()) {
      JsonNode child(doc_, &it.value(), pointer_ + "/" + jsonPointerEscape(it.key()));
      std::string where = pointer_.empty() ? std::string("at the top level") : "in " + name();
      std::string hint;
      if (!allowed.empty()) {
        hint = " (allowed:";
        for (auto a : allowed) hint += " " + std::string(a);
        hint += ")";
      }
      child.failKey("unknown key '" + it.key() + "' " + where + hint);
    }
  }
}

double JsonNode::number() const {
  if (!value_->is_number()) fail(name() + " must be a number, not " + typeName(*value_));
  double v = value_->get<double>();
  if (!std::isfinite(v)) fail(name() + " must be finite");
  return v;
}

long long JsonNode::integer() const {
  if (value_->is_number_integer() || value_->is_number_unsigned()) return value_->get<long long>();
  if (value_->is_number_float()) {
    double v = value_->get<double>();
    if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 9e15) return static_cast<long long>(v);
  }
  fail(name() + " must be a whole number, not " + (value_->is_number() ? std::string("a fraction") : typeName(*value_)));
}

bool JsonNode::boolean() const {
  if (!value_->is_boolean()) fail(name() + " must be true or false, not " + typeName(*value_));
  return value_->get<bool>();
}

std::string JsonNode::string() const {
  if (!value_->is_string()) fail(name() + " must be a string, not " + typeName(*value_));
  return value_->get<std::string>();
}

std::vector<double> JsonNode::numbers() const {
  if (!value_->is_array()) fail(name() + " must be an array of numbers, not " + typeName(*value_));
  std::vector<double> out;
  out.reserve(value_->size());
  for (std::size_t k = 0; k < value_->size(); ++k) out.push_back(at(k).number());
  return out;
}

void JsonNode::fail(const std::string& message) const { throw InputError(loc(), message); }
void JsonNode::failKey(const std::string& message) const { throw InputError(keyLoc(), message); }

}  // namespace cl
