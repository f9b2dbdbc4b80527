#include "util/error.h"

namespace cl {

InputError::InputError(SourceLoc loc, const std::string& message)
    : std::runtime_error(message), loc_(std::move(loc)), message_(message) {
  // what() repeats the formatted text so that a plain catch(std::exception&) still
  // shows the place.
  static_cast<std::runtime_error&>(*this) = std::runtime_error(formatted());
}

std::string InputError::formatted() const {
  std::string s = "error: ";
  if (!loc_.file.empty()) {
    s += loc_.file;
    if (loc_.line > 0) {
      s += ":" + std::to_string(loc_.line);
      if (loc_.col > 0) s += ":" + std::to_string(loc_.col);
    }
    s += ": ";
  }
  s += message_;
  return s;
}

SourceLoc locFromOffset(const std::string& file, const std::string& text, std::size_t offset) {
  SourceLoc loc{file, 1, 1};
  if (offset > text.size()) offset = text.size();
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++loc.line;
      loc.col = 1;
    } else {
      ++loc.col;
    }
  }
  return loc;
}

}  // namespace cl
