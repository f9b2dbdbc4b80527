// The RS-274/NGC reader (LinuxCNC dialect): G-code text in, a Program of moves
// in machine coordinates (mm) out. See docs/gcode.md for the dialect, and for
// what is a warning and what is an error.
#pragma once

#include <string>

#include "gcode/program.h"

namespace cl::gcode {

struct GcodeOptions {
  bool inch = false;          // start in G20 instead of G21
  bool blockDelete = true;    // skip lines that start with '/'
  // Loop iterations (while, do, repeat) allowed over the whole run before the
  // program is taken for a runaway loop.
  long long maxLoopIterations = 1'000'000;
  // Where "o<name> call" looks for name.ngc when the file has no such sub;
  // empty = the folder of the main file.
  std::string subroutineDir;
};

// `fileName` is used in messages (and to find subroutine files).
Program readGcode(std::string text, const std::string& fileName, const GcodeOptions& options = {});
// Reads the file; an unreadable file is an InputError naming it.
Program readGcodeFile(const std::string& path, const GcodeOptions& options = {});

}  // namespace cl::gcode
