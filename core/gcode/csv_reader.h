// Point lists in CSV: "x,y" or "x,y,z" per line, an optional header naming the
// columns (x, y, z in any order), '#' comments, blank lines ignored. The points
// become a polyline or one interpolating cubic B-spline.
#pragma once

#include <string>

#include "gcode/program.h"

namespace cl::gcode {

struct CsvOptions {
  bool spline = false;     // interpolating cubic B-spline instead of a polyline
  bool closed = false;     // return to the first point
  double mmPerUnit = 1.0;  // 25.4 for inch files
};

// Every bad cell is an InputError at its line and column.
Program readCsvPath(const std::string& path, const CsvOptions& options);
Program readCsvText(const std::string& text, const std::string& fileName, const CsvOptions& options);

}  // namespace cl::gcode
