// Errors that carry a place in an input file, formatted as the CLI contract
// demands: "error: FILE:LINE:COL: what is wrong".
#pragma once

#include <stdexcept>
#include <string>

namespace cl {

struct SourceLoc {
  std::string file;  // as the user named it; empty when the input has no file
  int line = 0;      // 1-based; 0 = unknown
  int col = 0;       // 1-based; 0 = unknown
};

// Bad user input: a file, a key, a value. Never thrown for programming errors.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLoc loc, const std::string& message);
  const SourceLoc& loc() const { return loc_; }
  const std::string& message() const { return message_; }
  // "error: FILE:LINE:COL: message" (missing parts are left out, never faked).
  std::string formatted() const;

 private:
  SourceLoc loc_;
  std::string message_;
};

// A simulation that left the stable region: "unstable: |error| exceeded X mm at t = Y s".
class UnstableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Raised by a long computation when its cancellation flag was set.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

// Converts a byte offset in `text` into a 1-based line and column.
SourceLoc locFromOffset(const std::string& file, const std::string& text, std::size_t offset);

}  // namespace cl
