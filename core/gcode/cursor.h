// A reading position inside one line of G-code. LinuxCNC ignores blanks and
// letter case everywhere outside comments ("g 1 x 1 0" is "G1X10"); the cursor
// does the same on the fly, without copying the line, and keeps byte columns for
// the located error messages.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "util/error.h"

namespace cl::gcode {

class Cursor {
 public:
  Cursor(std::string_view text, const std::string* file, int line)
      : text_(text), file_(file), line_(line) {}

  static bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
  static char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

  void skipBlanks() {
    while (pos_ < text_.size() && blank(text_[pos_])) ++pos_;
  }
  // The next significant character in lower case, '\0' at the end of the line.
  char peek() {
    skipBlanks();
    return pos_ < text_.size() ? lower(text_[pos_]) : '\0';
  }
  bool atEnd() { return peek() == '\0'; }
  void next() { ++pos_; }
  // Column (1-based) of the next significant character.
  int col() {
    skipBlanks();
    return static_cast<int>(pos_) + 1;
  }
  std::size_t pos() const { return pos_; }
  void setPos(std::size_t p) { pos_ = p; }
  std::string_view text() const { return text_; }
  char rawAt(std::size_t p) const { return p < text_.size() ? text_[p] : '\0'; }

  // Consumes `word` (lower case) if it comes next, blanks allowed inside.
  bool match(std::string_view word) {
    std::size_t save = pos_;
    for (char c : word) {
      if (peek() != c) {
        pos_ = save;
        return false;
      }
      next();
    }
    return true;
  }

  SourceLoc loc(int col) const { return SourceLoc{file_ ? *file_ : std::string(), line_, col}; }
  [[noreturn]] void fail(int col, const std::string& message) const { throw InputError(loc(col), message); }
  int lineNumber() const { return line_; }
  const std::string* file() const { return file_; }

 private:
  std::string_view text_;
  const std::string* file_;
  int line_;
  std::size_t pos_ = 0;
};

}  // namespace cl::gcode
